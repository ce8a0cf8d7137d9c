/* The minimizer: delta debugging (complements only) over the calls of a
 * failing sequence, then the C reproducer of what is left. */
#define _DEFAULT_SOURCE
#include "run.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "fuzz.h"

/* A difference must stay at its call (the observation headers carry the
 * original call numbers): else the minimizer drifts to whichever other
 * difference the cut sequence shows and the reproducer shows another bug. */
static bool same_failure(const fz_result *a, const fz_result *b)
{
    return a->verdict == b->verdict && (a->verdict != FZ_DIFFERENCE || a->call == b->call);
}

static bool fails(const fz_runner *r, unsigned long long seed, size_t calls, const size_t *idx, size_t m, size_t n,
                  const fz_result *failure)
{
    unsigned char *keep = calloc(n, 1);
    for (size_t k = 0; k < m; k++)
        keep[idx[k]] = 1;
    fz_result res = fz_check(r, seed, calls, keep, n);
    free(keep);
    return same_failure(&res, failure);
}

static void emit_reproducer(const fz_runner *r, unsigned long long seed, size_t calls, const size_t *idx, size_t m,
                            size_t n, const char *out_c)
{
    unsigned char *keep = calloc(n, 1);
    for (size_t k = 0; k < m; k++)
        keep[idx[k]] = 1;
    char keep_path[PATH_MAX + 16];
    snprintf(keep_path, sizeof keep_path, "%s/keep", r->tmp);
    FILE *f = fopen(keep_path, "wb");
    if (!f)
        return;
    for (size_t k = 0; k < n; k++)
        fputc(keep[k] ? '1' : '0', f);
    fclose(f);
    free(keep);
    char seed_text[32], calls_text[32];
    snprintf(seed_text, sizeof seed_text, "%llu", seed);
    snprintf(calls_text, sizeof calls_text, "%zu", calls);
    pid_t pid = fork();
    if (pid == 0) {
        char *argv[] = {(char *)r->mesa, "--seed", seed_text, "--calls", calls_text, "--keep", keep_path,
                        "--emit", (char *)out_c, NULL};
        execv(r->mesa, argv);
        _exit(127);
    }
    int status;
    waitpid(pid, &status, 0);
}

size_t fz_minimize(const fz_runner *r, unsigned long long seed, size_t calls, size_t n, const fz_result *failure,
                   int seconds, const char *out_c)
{
    time_t end = time(NULL) + seconds;
    size_t *idx = calloc(n + 1, sizeof *idx), *trial = calloc(n + 1, sizeof *trial);
    size_t m = 0;
    /* A difference shows at its call: nothing after it is needed. */
    size_t last = failure->verdict == FZ_DIFFERENCE && failure->call >= 0 ? (size_t)failure->call + 1 : n;
    for (size_t k = 0; k < last && k < n; k++)
        idx[m++] = k;
    if (!fails(r, seed, calls, idx, m, n, failure)) {
        m = 0;
        for (size_t k = 0; k < n; k++)
            idx[m++] = k;
    }
    size_t parts = 2;
    while (m >= 2 && time(NULL) < end) {
        size_t chunk = (m + parts - 1) / parts;
        bool reduced = false;
        for (size_t p = 0; p < parts && time(NULL) < end; p++) {
            size_t lo = p * chunk, hi = lo + chunk < m ? lo + chunk : m, t = 0;
            if (lo >= m)
                break;
            for (size_t k = 0; k < m; k++)
                if (k < lo || k >= hi)
                    trial[t++] = idx[k];
            if (fails(r, seed, calls, trial, t, n, failure)) {
                memcpy(idx, trial, t * sizeof *idx);
                m = t;
                parts = parts > 2 ? parts - 1 : 2;
                reduced = true;
                break;
            }
        }
        if (!reduced) {
            if (parts >= m)
                break;
            parts = parts * 2 < m ? parts * 2 : m;
        }
    }
    emit_reproducer(r, seed, calls, idx, m, n, out_c);
    free(idx);
    free(trial);
    return m;
}
