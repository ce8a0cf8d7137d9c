/* fuzz-run's pieces (fuzz_run.c, minimize.c). */
#ifndef LITGL_FUZZ_RUN_H
#define LITGL_FUZZ_RUN_H

#include <limits.h>
#include <stdbool.h>
#include <stddef.h>

enum fz_verdict { FZ_PASS, FZ_SKIP, FZ_CRASH, FZ_SANITIZER, FZ_TIMEOUT, FZ_DIFFERENCE };

typedef struct fz_runner {
    char litgl[PATH_MAX], mesa[PATH_MAX]; /* the two executors */
    char tmp[PATH_MAX];                   /* scratch directory */
    int timeout;                          /* seconds per process */
} fz_runner;

typedef struct fz_result {
    enum fz_verdict verdict;
    int call;          /* the first differing observation's call (-1: the end) */
    char message[1024];
} fz_result;

/* Run the sequence of seed (calls, the keep subset or all) on Mesa alone
 * and through litgl and judge. */
fz_result fz_check(const fz_runner *r, unsigned long long seed, size_t calls, const unsigned char *keep, size_t n);
const char *fz_verdict_name(enum fz_verdict v);

/* Shrink a failing sequence (delta debugging over its calls) while it
 * fails the same way, for at most `seconds`; write the C reproducer to
 * out_c.  Returns the calls kept. */
size_t fz_minimize(const fz_runner *r, unsigned long long seed, size_t calls, size_t n, const fz_result *failure,
                   int seconds, const char *out_c);

#endif
