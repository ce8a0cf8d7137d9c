/* Batches: many sequences through one process of each executor (fuzz-exec
 * --count), each sequence in a context of its own.  A sequence whose
 * process died on it (either executor) or that left a sanitizer report is
 * judged again by fz_check, one process per executor as before, and that
 * verdict is the sequence's: a crash may be an earlier sequence's doing,
 * and a report must be the sequence's own.  Observations unlike Mesa's
 * are a difference as they stand, or judged again too with confirm (a
 * sequence about to be minimized, which the minimizer runs alone). */
#define _DEFAULT_SOURCE
#include "run.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

/* The executor's process for seeds first .. first+count-1; returns when
 * it has ended, however: true when it exited with status 0 and left no
 * sanitizer report of its own (a leak report comes at exit). */
static bool run_batch_process(const fz_runner *r, const char *exe, const char *dir, unsigned long long first,
                              size_t count, size_t calls)
{
    char seed_text[32], count_text[32], calls_text[32], timeout_text[32], err[PATH_MAX + 16];
    snprintf(seed_text, sizeof seed_text, "%llu", first);
    snprintf(count_text, sizeof count_text, "%zu", count);
    snprintf(calls_text, sizeof calls_text, "%zu", calls);
    snprintf(timeout_text, sizeof timeout_text, "%d", r->timeout);
    snprintf(err, sizeof err, "%s/process.err", dir);
    char *argv[] = {(char *)exe,   "--seed", seed_text,  "--calls",  calls_text, "--count",
                    count_text,    "--dir",  (char *)dir, "--timeout", timeout_text, NULL};
    int status = fz_spawn(argv, err, 0, true);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 && !fz_sanitizer_report(err);
}

/* Which seeds' sequences ran to their end (DIR/done, one seed a line). */
static void read_done(const char *dir, unsigned long long first, size_t count, bool *done)
{
    char path[PATH_MAX + 16];
    snprintf(path, sizeof path, "%s/done", dir);
    FILE *f = fopen(path, "r");
    if (!f)
        return;
    unsigned long long seed;
    while (fscanf(f, "%llu", &seed) == 1)
        if (seed >= first && seed - first < count)
            done[seed - first] = true;
    fclose(f);
}

/* Run the batch through one executor, a new process after each sequence
 * that ended its process; done[k]: sequence k ran to its end in a process
 * that ended well.  A process that failed after its last sequence (at
 * exit) leaves all of its sequences not done, to be judged alone. */
static void run_batch(const fz_runner *r, const char *exe, const char *dir, unsigned long long first, size_t count,
                      size_t calls, bool *done)
{
    size_t start = 0;
    while (start < count) {
        size_t process_first = start;
        bool ended_well = run_batch_process(r, exe, dir, first + start, count - start, calls);
        read_done(dir, first, count, done);
        while (start < count && done[start])
            start++;
        if (start == count && !ended_well)
            for (size_t k = process_first; k < count; k++)
                done[k] = false;
        start++; /* the sequence its process died on, if any */
    }
}

static void path_of(char *out, size_t size, const char *dir, unsigned long long seed, const char *ext)
{
    snprintf(out, size, "%s/%llu.%s", dir, seed, ext);
}

static void clear_dir(const char *dir, unsigned long long first, size_t count)
{
    char path[PATH_MAX + 64];
    for (size_t k = 0; k < count; k++) {
        path_of(path, sizeof path, dir, first + k, "obs");
        unlink(path);
        path_of(path, sizeof path, dir, first + k, "err");
        unlink(path);
    }
    snprintf(path, sizeof path, "%s/done", dir);
    unlink(path);
    snprintf(path, sizeof path, "%s/process.err", dir);
    unlink(path);
}

size_t fz_check_batch(const fz_runner *r, unsigned long long first, size_t count, size_t calls, bool confirm,
                      fz_result *out, bool *batch_only)
{
    char mdir[PATH_MAX + 16], ldir[PATH_MAX + 16];
    snprintf(mdir, sizeof mdir, "%s/batch-mesa", r->tmp);
    snprintf(ldir, sizeof ldir, "%s/batch-litgl", r->tmp);
    mkdir(mdir, 0777);
    mkdir(ldir, 0777);
    clear_dir(mdir, first, count);
    clear_dir(ldir, first, count);
    bool *mdone = calloc(count, sizeof *mdone), *ldone = calloc(count, sizeof *ldone);
    run_batch(r, r->mesa, mdir, first, count, calls, mdone);
    run_batch(r, r->litgl, ldir, first, count, calls, ldone);
    size_t again = 0;
    for (size_t k = 0; k < count; k++) {
        unsigned long long seed = first + k;
        char mobs[PATH_MAX + 64], lobs[PATH_MAX + 64], merr[PATH_MAX + 64], lerr[PATH_MAX + 64];
        path_of(mobs, sizeof mobs, mdir, seed, "obs");
        path_of(lobs, sizeof lobs, ldir, seed, "obs");
        path_of(merr, sizeof merr, mdir, seed, "err");
        path_of(lerr, sizeof lerr, ldir, seed, "err");
        fz_result res = {FZ_PASS, -1, ""};
        bool ran = mdone[k] && ldone[k] && !fz_sanitizer_report(merr) && !fz_sanitizer_report(lerr);
        if (ran && fz_compare_obs(mobs, lobs, &res))
            res.verdict = FZ_DIFFERENCE;
        batch_only[k] = false;
        if (ran && (res.verdict == FZ_PASS || !confirm)) {
            out[k] = res;
            continue;
        }
        again++;
        out[k] = fz_check(r, seed, calls, NULL, 0);
        batch_only[k] = out[k].verdict == FZ_PASS;
    }
    clear_dir(mdir, first, count);
    clear_dir(ldir, first, count);
    free(mdone);
    free(ldone);
    return again;
}
