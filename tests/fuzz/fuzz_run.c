/* fuzz-run: run seeded GL call sequences through litgl and through Mesa
 * alone, compare, and minimize what differs.
 *
 *   fuzz-run [--seed S] [--calls N] [--per-sequence M] [--out DIR]
 *            [--timeout SECONDS] [--minimize-seconds T] [--no-minimize]
 *            [--batch B]
 *   fuzz-run --mesa-failure SEED [--per-sequence M] [--out DIR]
 *
 * Sequence k (0, 1, ...) has seed S + k and M calls, until N calls have
 * run.  A sequence Mesa alone crashes on (or takes past the timeout) is
 * skipped and counted; litgl crashing, a sanitizer report, a timeout, or
 * an error code, query, feedback buffer or framebuffer unlike Mesa's is a
 * failure: its reproducer goes to DIR/fuzz-SEED.c.  --mesa-failure
 * minimizes what Mesa alone fails on instead (DIR/mesa-SEED.c).  B
 * sequences (25; 1: each alone) run in one process of each executor
 * (batch.c); a crash, timeout or sanitizer report there, and a difference
 * to minimize, is judged again alone.  The
 * children run on softpipe without LLVM unless GALLIUM_DRIVER or
 * DRAW_USE_LLVM say otherwise. */
#define _DEFAULT_SOURCE
#include "run.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "fuzz.h"

/* The most sequences one batch runs (--batch). */
enum { BATCH_LIMIT = 256 };

const char *fz_verdict_name(enum fz_verdict v)
{
    static const char *names[] = {"pass", "skip", "crash", "sanitizer report", "timeout", "difference"};
    return names[v];
}

/* The sanitizers' options for the children: a report ends the process
 * (UBSan would go on), an absurd allocation returns NULL as malloc does
 * without ASan (the GL answers GL_OUT_OF_MEMORY), and libOSMesa's own
 * memcpy overflow is suppressed (tests/asan.supp, FUZZ_ASAN_SUPP). */
static void sanitizer_environment(void)
{
    const char *add[][2] = {{"ASAN_OPTIONS", "allocator_may_return_null=1:detect_leaks=1"
#ifdef FUZZ_ASAN_SUPP
                                             ":suppressions=" FUZZ_ASAN_SUPP
#endif
                            },
                            {"UBSAN_OPTIONS", "halt_on_error=1:print_stacktrace=1"}};
    for (int k = 0; k < 2; k++) {
        const char *old = getenv(add[k][0]);
        char value[2048];
        snprintf(value, sizeof value, "%s%s%s", old ? old : "", old && *old ? ":" : "", add[k][1]);
        setenv(add[k][0], value, 1);
    }
    /* softpipe without LLVM unless told otherwise: llvmpipe spends three
     * quarters of a fuzz run compiling shader variants for the state
     * changes, softpipe none, and both are Mesa. */
    setenv("GALLIUM_DRIVER", getenv("GALLIUM_DRIVER") ? getenv("GALLIUM_DRIVER") : "softpipe", 1);
    setenv("DRAW_USE_LLVM", getenv("DRAW_USE_LLVM") ? getenv("DRAW_USE_LLVM") : "0", 1);
    /* litgl itself, never its bypass, is what is compared with Mesa. */
    unsetenv("LITGL_BYPASS");
}

static bool file_mentions(const char *path, const char *const *needles, int n)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return false;
    char line[4096];
    bool found = false;
    while (!found && fgets(line, sizeof line, f))
        for (int k = 0; k < n; k++)
            if (strstr(line, needles[k]))
                found = true;
    fclose(f);
    return found;
}

static void write_keep(const char *path, const unsigned char *keep, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        exit(2);
    }
    for (size_t k = 0; k < n; k++)
        fputc(keep[k] ? '1' : '0', f);
    fclose(f);
}

bool fz_sanitizer_report(const char *err_path)
{
    /* Reports, not ASan's warning that an absurd allocation failed (with
     * allocator_may_return_null the GL answers GL_OUT_OF_MEMORY). */
    static const char *const reports[] = {"ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:",
                                          "UndefinedBehaviorSanitizer"};
    return file_mentions(err_path, reports, 4);
}

int fz_spawn(char *const argv[], const char *err_path, unsigned alarm_s, bool perturb)
{
    pid_t pid = fork();
    if (pid < 0) {
        perror("fork");
        exit(2);
    }
    if (pid == 0) {
        if (!freopen(err_path, "w", stderr))
            _exit(126);
        if (perturb) {
            /* A fresh process's malloc mostly hands out fresh zero pages, a
             * batch's the blocks the sequences before it freed: what Mesa or
             * litgl read uninitialized there would differ by batch (seed
             * 600005, a feedback value of -3e23).  glibc's perturb byte 0xff
             * zeroes every block malloc returns. */
            const char *old = getenv("GLIBC_TUNABLES");
            char tunables[1024];
            snprintf(tunables, sizeof tunables, "%s%sglibc.malloc.perturb=255", old ? old : "",
                     old && *old ? ":" : "");
            setenv("GLIBC_TUNABLES", tunables, 1);
        }
        if (alarm_s)
            alarm(alarm_s); /* kept across exec */
        execv(argv[0], argv);
        _exit(127);
    }
    int status;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
        ;
    return status;
}

/* Run one executor; returns its verdict on its own (pass, crash,
 * sanitizer report, timeout). */
static enum fz_verdict run_one(const fz_runner *r, const char *exe, unsigned long long seed, size_t calls,
                               const char *keep, const char *obs, const char *err, char *why, size_t why_size)
{
    char seed_text[32], calls_text[32];
    snprintf(seed_text, sizeof seed_text, "%llu", seed);
    snprintf(calls_text, sizeof calls_text, "%zu", calls);
    char *argv[] = {(char *)exe, "--seed", seed_text, "--calls", calls_text, "--obs", (char *)obs,
                    keep ? "--keep" : NULL, (char *)keep, NULL};
    int status = fz_spawn(argv, err, (unsigned)r->timeout, false);
    if (fz_sanitizer_report(err)) {
        snprintf(why, why_size, "sanitizer report (see %s)", err);
        return FZ_SANITIZER;
    }
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM) {
        snprintf(why, why_size, "no end after %d s", r->timeout);
        return FZ_TIMEOUT;
    }
    if (WIFSIGNALED(status)) {
        snprintf(why, why_size, "killed by signal %d", WTERMSIG(status));
        return FZ_CRASH;
    }
    if (WEXITSTATUS(status) != 0) {
        snprintf(why, why_size, "exit status %d (see %s)", WEXITSTATUS(status), err);
        return FZ_CRASH;
    }
    return FZ_PASS;
}

typedef struct obs_file {
    FILE *f;
    fz_obs_header h;
    double *v;
} obs_file;

static bool next_obs(obs_file *o)
{
    if (fread(&o->h, sizeof o->h, 1, o->f) != 1)
        return false;
    free(o->v);
    o->v = malloc((size_t)(o->h.n > 0 ? o->h.n : 1) * sizeof *o->v);
    return o->v && fread(o->v, sizeof *o->v, (size_t)o->h.n, o->f) == (size_t)o->h.n;
}

static bool values_match(int kind, double a, double b)
{
    if (isnan(a) || isnan(b))
        return isnan(a) && isnan(b);
    switch (kind) {
    case FZ_OBS_PIXELS:
        return fabs(a - b) <= FZ_PIXEL_TOLERANCE;
    case FZ_OBS_FLOAT:
        return a == b || fabs(a - b) <= FZ_COLOR_TOLERANCE + 1e-6 * fmax(fabs(a), fabs(b));
    default:
        return a == b;
    }
}

int fz_compare_obs(const char *mesa_path, const char *litgl_path, fz_result *res)
{
    obs_file m = {fopen(mesa_path, "rb"), {0}, NULL}, l = {fopen(litgl_path, "rb"), {0}, NULL};
    int differ = 0;
    if (!m.f || !l.f) {
        snprintf(res->message, sizeof res->message, "missing observations");
        differ = 1;
    }
    while (!differ) {
        bool hm = next_obs(&m), hl = next_obs(&l);
        if (!hm && !hl)
            break;
        if (hm != hl || m.h.call != l.h.call || m.h.kind != l.h.kind || m.h.n != l.h.n) {
            res->call = hm ? m.h.call : l.h.call;
            snprintf(res->message, sizeof res->message,
                     "observations out of step at call %d (Mesa: call %d kind %d, litgl: call %d kind %d)",
                     res->call, hm ? m.h.call : -2, hm ? m.h.kind : 0, hl ? l.h.call : -2, hl ? l.h.kind : 0);
            differ = 1;
            break;
        }
        for (int k = 0; k < m.h.n && !differ; k++)
            if (!values_match(m.h.kind, m.v[k], l.v[k])) {
                res->call = m.h.call;
                snprintf(res->message, sizeof res->message, "call %d: value %d of kind %d: Mesa %.9g, litgl %.9g",
                         m.h.call, k, m.h.kind, m.v[k], l.v[k]);
                differ = 1;
            }
    }
    if (m.f)
        fclose(m.f);
    if (l.f)
        fclose(l.f);
    free(m.v);
    free(l.v);
    return differ;
}

fz_result fz_check(const fz_runner *r, unsigned long long seed, size_t calls, const unsigned char *keep, size_t n)
{
    fz_result res = {FZ_PASS, -1, ""};
    char keep_path[PATH_MAX + 16], mobs[PATH_MAX + 16], lobs[PATH_MAX + 16], merr[PATH_MAX + 16],
        lerr[PATH_MAX + 16];
    snprintf(keep_path, sizeof keep_path, "%s/keep", r->tmp);
    snprintf(mobs, sizeof mobs, "%s/mesa.obs", r->tmp);
    snprintf(lobs, sizeof lobs, "%s/litgl.obs", r->tmp);
    snprintf(merr, sizeof merr, "%s/mesa.err", r->tmp);
    snprintf(lerr, sizeof lerr, "%s/litgl.err", r->tmp);
    if (keep)
        write_keep(keep_path, keep, n);
    char why[512];
    if (run_one(r, r->mesa, seed, calls, keep ? keep_path : NULL, mobs, merr, why, sizeof why) != FZ_PASS) {
        res.verdict = FZ_SKIP;
        snprintf(res.message, sizeof res.message, "Mesa alone: %s", why);
        return res;
    }
    res.verdict = run_one(r, r->litgl, seed, calls, keep ? keep_path : NULL, lobs, lerr, why, sizeof why);
    if (res.verdict != FZ_PASS) {
        snprintf(res.message, sizeof res.message, "litgl: %s", why);
        return res;
    }
    if (fz_compare_obs(mobs, lobs, &res))
        res.verdict = FZ_DIFFERENCE;
    return res;
}

static void show_file_head(const char *path, int lines)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return;
    char line[1024];
    while (lines-- > 0 && fgets(line, sizeof line, f))
        fprintf(stderr, "    %s", line);
    fclose(f);
}

static void find_executors(fz_runner *r, const char *argv0)
{
    char self[PATH_MAX];
    ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
    if (len <= 0) {
        snprintf(self, sizeof self, "%s", argv0);
        len = (ssize_t)strlen(self);
    }
    self[len] = 0;
    char *slash = strrchr(self, '/');
    if (slash)
        *slash = 0;
    const char *executor = getenv("LITGL_FUZZ_EXECUTOR");
    if (executor && *executor)
        snprintf(r->litgl, sizeof r->litgl, "%s", executor);
    else
        snprintf(r->litgl, sizeof r->litgl, "%s/fuzz-exec-litgl", self);
    /* The reference may come from another build: under the sanitizers,
     * Mesa alone reports its own heap errors on almost every sequence (the
     * interceptors see them), which would make every sequence a skip. */
    const char *reference = getenv("LITGL_FUZZ_REFERENCE");
    if (reference && *reference)
        snprintf(r->mesa, sizeof r->mesa, "%s", reference);
    else
        snprintf(r->mesa, sizeof r->mesa, "%s/fuzz-exec-mesa", self);
}

/* Count and report a sequence's verdict; minimize a failure. */
static void judge(const fz_runner *r, unsigned long long s, size_t calls, const fz_result *res, const char *out,
                  int minimize_seconds, unsigned long long *skipped, unsigned long long *failures,
                  unsigned long long *differences)
{
    if (res->verdict == FZ_SKIP) {
        (*skipped)++;
        fprintf(stderr, "fuzz-run: seed %llu skipped: %s\n", s, res->message);
        return;
    }
    if (res->verdict == FZ_PASS)
        return;
    (*failures)++;
    *differences += res->verdict == FZ_DIFFERENCE;
    fprintf(stderr, "fuzz-run: seed %llu (%zu calls): %s: %s\n", s, calls, fz_verdict_name(res->verdict),
            res->message);
    char err[PATH_MAX + 16];
    snprintf(err, sizeof err, "%s/litgl.err", r->tmp);
    show_file_head(err, 40);
    mkdir(out, 0777);
    char repro[PATH_MAX + 64];
    snprintf(repro, sizeof repro, "%s/fuzz-%llu.c", out, s);
    if (minimize_seconds > 0) {
        fz_seq seq;
        fz_generate(&seq, s, calls);
        size_t kept = fz_minimize(r, s, calls, seq.n, res, minimize_seconds, repro);
        fprintf(stderr, "fuzz-run: seed %llu minimized to %zu of %zu calls: %s\n", s, kept, seq.n, repro);
        fz_seq_free(&seq);
    }
}

int main(int argc, char **argv)
{
    unsigned long long seed = 1, total = 100000, per = 4000, batch = 25;
    const char *out = "fuzz-failures";
    int minimize_seconds = 600;
    bool expect_differences = false;
    long long mesa_failure_seed = -1;
    fz_runner r = {.timeout = 60};
    find_executors(&r, argv[0]);
    for (int k = 1; k < argc; k++) {
        const char *a = argv[k], *v = k + 1 < argc ? argv[k + 1] : NULL;
        if (!strcmp(a, "--no-minimize")) {
            minimize_seconds = 0;
            continue;
        }
        if (!strcmp(a, "--expect-differences")) {
            expect_differences = true;
            continue;
        }
        if (!v) {
            fprintf(stderr, "fuzz-run: %s needs a value\n", a);
            return 2;
        }
        k++;
        if (!strcmp(a, "--seed"))
            seed = strtoull(v, NULL, 0);
        else if (!strcmp(a, "--calls"))
            total = strtoull(v, NULL, 0);
        else if (!strcmp(a, "--per-sequence"))
            per = strtoull(v, NULL, 0);
        else if (!strcmp(a, "--out"))
            out = v;
        else if (!strcmp(a, "--timeout"))
            r.timeout = atoi(v);
        else if (!strcmp(a, "--mesa-failure"))
            mesa_failure_seed = strtoll(v, NULL, 0);
        else if (!strcmp(a, "--batch"))
            batch = strtoull(v, NULL, 0) < BATCH_LIMIT ? strtoull(v, NULL, 0) : BATCH_LIMIT;
        else if (!strcmp(a, "--minimize-seconds"))
            minimize_seconds = atoi(v);
        else {
            fprintf(stderr, "usage: fuzz-run [--seed S] [--calls N] [--per-sequence M] [--out DIR] "
                            "[--timeout SECONDS] [--minimize-seconds T] [--no-minimize] [--batch B] "
                            "[--expect-differences]\n");
            return 2;
        }
    }
    const char *tmpdir = getenv("TMPDIR");
    snprintf(r.tmp, sizeof r.tmp, "%s/fuzz-run-XXXXXX", tmpdir && *tmpdir ? tmpdir : "/tmp");
    if (!mkdtemp(r.tmp)) {
        perror("mkdtemp");
        return 2;
    }
    sanitizer_environment();
    if (mesa_failure_seed >= 0) {
        /* What Mesa alone fails on, minimized (to keep it out of the
         * generator): the sequence of one seed and --per-sequence calls. */
        fz_seq seq;
        fz_generate(&seq, (unsigned long long)mesa_failure_seed, (size_t)per);
        fz_result skip = {FZ_SKIP, -1, ""};
        mkdir(out, 0777);
        char repro[PATH_MAX + 64];
        snprintf(repro, sizeof repro, "%s/mesa-%lld.c", out, mesa_failure_seed);
        size_t kept = fz_minimize(&r, (unsigned long long)mesa_failure_seed, (size_t)per, seq.n, &skip,
                                  minimize_seconds, repro);
        printf("fuzz-run: Mesa alone fails on %zu of %zu calls: %s\n", kept, seq.n, repro);
        fz_seq_free(&seq);
        return 0;
    }
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    unsigned long long done = 0, sequences = 0, skipped = 0, failures = 0, differences = 0, batch_only = 0;
    fz_result results[BATCH_LIMIT];
    bool only[BATCH_LIMIT];
    for (unsigned long long s = seed; done < total;) {
        size_t calls = (size_t)(total - done < per ? total - done : per), count = 1;
        if (batch > 1 && calls == per) {
            unsigned long long whole = (total - done) / per;
            count = (size_t)(whole < batch ? whole : batch);
            fz_check_batch(&r, s, count, calls, minimize_seconds > 0, results, only);
        } else {
            results[0] = fz_check(&r, s, calls, NULL, 0);
            only[0] = false;
        }
        for (size_t k = 0; k < count; k++, s++) {
            sequences++;
            done += calls;
            if (only[k]) {
                batch_only++;
                fprintf(stderr, "fuzz-run: seed %llu failed in a batch only (passes in processes of its own)\n", s);
            }
            judge(&r, s, calls, &results[k], out, minimize_seconds, &skipped, &failures, &differences);
        }
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double secs = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    printf("fuzz-run: seeds %llu..%llu, %llu sequences, %llu calls, %llu skipped (Mesa alone failed), "
           "%llu failures, %.1f s\n",
           seed, seed + sequences - 1, sequences, done, skipped, failures, secs);
    if (batch_only)
        printf("fuzz-run: %llu sequences failed in a batch only\n", batch_only);
    char cmd[PATH_MAX + 32];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", r.tmp);
    if (system(cmd) != 0)
        fprintf(stderr, "fuzz-run: could not remove %s\n", r.tmp);
    if (skipped == sequences) {
        /* Nothing was compared: a run that cannot fail is no pass. */
        fprintf(stderr, "fuzz-run: every sequence was skipped (Mesa alone failed on each); nothing compared\n");
        return 1;
    }
    if (expect_differences) {
        /* A run known to differ from Mesa still fails on a crash, a
         * sanitizer report or a timeout, and once nothing differs (it is
         * then an ordinary fixed-seed run). */
        if (failures > differences) {
            printf("fuzz-run: %llu failures are not differences\n", failures - differences);
            return 1;
        }
        if (!differences) {
            printf("fuzz-run: no difference left: drop --expect-differences\n");
            return 1;
        }
        return 0;
    }
    return failures ? 1 : 0;
}
