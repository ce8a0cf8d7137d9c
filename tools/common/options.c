/* options.c: see options.h. */
#include "options.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void tc_args_init(tc_args *a, const char *prog, int argc, char **argv,
                  const char *const *valued)
{
    *a = (tc_args){.prog = prog, .argc = argc, .argv = argv, .next = 1, .valued = valued};
}

int tc_usage_error(const char *prog, const char *fmt, const char *arg)
{
    fprintf(stderr, "%s: ", prog);
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\nTry '%s --help'.\n", prog);
    return TC_EXIT_USAGE;
}

static bool takes_value(const tc_args *a, const char *name)
{
    for (const char *const *v = a->valued; v && *v; v++)
        if (strcmp(*v, name) == 0)
            return true;
    return false;
}

int tc_args_next(tc_args *a)
{
    if (a->next >= a->argc)
        return 0;
    const char *arg = a->argv[a->next++];
    const char *eq = strchr(arg, '=');
    size_t len = eq ? (size_t)(eq - arg) : strlen(arg);
    a->arg = arg;
    a->value = NULL;
    if (strncmp(arg, "--", 2) != 0 || len >= sizeof a->name)
        return tc_usage_error(a->prog, "unexpected argument '%s'", arg);
    memcpy(a->name, arg, len);
    a->name[len] = '\0';
    if (takes_value(a, a->name)) {
        if (eq)
            a->value = eq + 1;
        else if (a->next < a->argc)
            a->value = a->argv[a->next++];
        else
            return tc_usage_error(a->prog, "option %s needs a value", a->name);
    } else if (eq) {
        return tc_usage_error(a->prog, "option %s takes no value", a->name);
    }
    return 1;
}

bool tc_parse_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (end == s || *end || errno || v < lo || v > hi)
        return false;
    *out = v;
    return true;
}

bool tc_parse_size(const char *s, int max_side, int *w, int *h)
{
    char buf[64];
    long lw, lh;
    if (strlen(s) >= sizeof buf)
        return false;
    strcpy(buf, s);
    char *x = strpbrk(buf, "xX");
    if (!x)
        return false;
    *x = '\0';
    if (!tc_parse_long(buf, 1, max_side, &lw) || !tc_parse_long(x + 1, 1, max_side, &lh))
        return false;
    *w = (int)lw;
    *h = (int)lh;
    return true;
}
