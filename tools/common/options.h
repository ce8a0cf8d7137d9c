/* options.h: the command-line conventions the tools share.
 *
 * Long options only: "--name", and for the names a tool lists as taking a
 * value, "--name VALUE" or "--name=VALUE".  A usage error prints
 * "PROG: message" and "Try 'PROG --help'." on stderr and gives exit
 * status 2 (TC_EXIT_USAGE).  No GL here.
 */
#ifndef TC_OPTIONS_H
#define TC_OPTIONS_H

#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

#define TC_EXIT_USAGE 2

typedef struct tc_args {
    const char *prog;
    int argc;
    char **argv;
    int next;                  /* the next argv index to read */
    const char *const *valued; /* NULL-terminated: the names taking a value */
    char name[32];             /* the option just read, "--name" */
    const char *value;         /* its value, or NULL */
    const char *arg;           /* the argument as given */
} tc_args;

void tc_args_init(tc_args *a, const char *prog, int argc, char **argv,
                  const char *const *valued);

/* 1: an option is in a->name (and a->value); 0: none left; TC_EXIT_USAGE:
 * a bad argument, already reported. */
int tc_args_next(tc_args *a);

/* Print the usage error (fmt has one %s, for arg); returns TC_EXIT_USAGE. */
int tc_usage_error(const char *prog, const char *fmt, const char *arg);

/* A whole decimal integer in [lo, hi]. */
bool tc_parse_long(const char *s, long lo, long hi, long *out);

/* "WxH" (or "WXH"), each side in [1, max_side]. */
bool tc_parse_size(const char *s, int max_side, int *w, int *h);

#ifdef __cplusplus
}
#endif

#endif
