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

/* Judge the sequences of seeds first .. first+count-1 (calls each) with
 * one process per executor for all of them (batch.c); out[k] is seed
 * first+k's verdict: fz_check's for a crash, timeout or sanitizer report
 * in the batch (and for a difference with confirm), and batch_only[k] says
 * the batch failed a sequence that passes on its own.  Returns how many
 * were judged again. */
size_t fz_check_batch(const fz_runner *r, unsigned long long first, size_t count, size_t calls, bool confirm,
                      fz_result *out, bool *batch_only);
/* Run argv[0] with argv, its stderr into err_path, killed by SIGALRM after
 * alarm_s seconds (0: never), and with glibc's malloc perturb byte set when
 * perturb; returns its wait status once it has ended. */
int fz_spawn(char *const argv[], const char *err_path, unsigned alarm_s, bool perturb);
/* An executor's stderr holds a sanitizer report. */
bool fz_sanitizer_report(const char *err_path);
/* 0 when the observation files agree, else 1 with res's call and message. */
int fz_compare_obs(const char *mesa_path, const char *litgl_path, fz_result *res);

/* Shrink a failing sequence (delta debugging over its calls) while it
 * fails the same way, for at most `seconds`; write the C reproducer to
 * out_c.  Returns the calls kept. */
size_t fz_minimize(const fz_runner *r, unsigned long long seed, size_t calls, size_t n, const fz_result *failure,
                   int seconds, const char *out_c);

#endif
