/* fuzz-exec-litgl / fuzz-exec-mesa: generate the sequence of a seed and
 * run it (linked to litgl ahead of OSMesa, or to OSMesa alone), writing
 * the observations; or print it as a C program.
 *
 *   fuzz-exec-X --seed S --calls N [--keep FILE] [--obs FILE] [--emit FILE]
 *   fuzz-exec-X --seed S --calls N --count K --dir DIR [--timeout T]
 *
 * --keep FILE: one byte per call, '1' to run it (the minimizer's subset).
 * --count K: a batch, seeds S .. S+K-1 one after another in this process,
 * each in a context of its own (see batch_run). */
#define _DEFAULT_SOURCE
#include <fcntl.h>
#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz.h"

/* Present when the executor is built with AddressSanitizer. */
extern int __lsan_do_recoverable_leak_check(void) __attribute__((weak));

static unsigned char *read_keep(const char *path, size_t n)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        perror(path);
        exit(2);
    }
    unsigned char *keep = calloc(n ? n : 1, 1);
    for (size_t k = 0; k < n; k++) {
        int ch = fgetc(f);
        keep[k] = ch == '1';
    }
    fclose(f);
    return keep;
}

static void redirect_stderr(const char *path)
{
    fflush(stderr);
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fd < 0 || dup2(fd, 2) < 0) {
        perror(path);
        exit(2);
    }
    close(fd);
}

/* A batch: sequence k has seed + k, its observations in DIR/SEED.obs and
 * its stderr (sanitizer reports) in DIR/SEED.err; each one done is a line
 * of DIR/done, so a driver that finds this process dead knows which seed
 * killed it (the first not listed) and goes on after it.  Starting a
 * process costs more than a sequence of 1000 calls: OSMesa's dynamic
 * linking, and softpipe's context creation faulting in fresh pages for
 * its 768 texture tile caches (about 200 MB) where a later context reuses
 * the freed heap.  Observations are fully buffered: a sequence that does
 * not end cleanly here is run again in a process of its own. */
static int batch_run(unsigned long long seed, unsigned long long count, size_t calls, const char *dir,
                     int timeout)
{
    /* Keep the contexts' big blocks in the heap once freed (glibc would
     * map and unmap each of them again for every context). */
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    char done_path[4096];
    snprintf(done_path, sizeof done_path, "%s/done", dir);
    int done = open(done_path, O_WRONLY | O_CREAT | O_APPEND, 0666);
    if (done < 0) {
        perror(done_path);
        return 2;
    }
    for (unsigned long long k = 0; k < count; k++) {
        char path[4096], line[32];
        snprintf(path, sizeof path, "%s/%llu.err", dir, seed + k);
        redirect_stderr(path);
        snprintf(path, sizeof path, "%s/%llu.obs", dir, seed + k);
        FILE *obs = fopen(path, "wb");
        if (!obs) {
            perror(path);
            return 2;
        }
        alarm((unsigned)timeout);
        fz_seq s;
        fz_generate(&s, seed + k, calls);
        fz_execute(&s, NULL, obs, NULL);
        fz_seq_free(&s);
        fclose(obs);
        /* A leak is this sequence's, not the batch's. */
        if (__lsan_do_recoverable_leak_check)
            __lsan_do_recoverable_leak_check();
        alarm(0);
        int len = snprintf(line, sizeof line, "%llu\n", seed + k);
        if (write(done, line, (size_t)len) != len) {
            perror(done_path);
            return 2;
        }
    }
    close(done);
    return 0;
}

int main(int argc, char **argv)
{
    unsigned long long seed = 1, calls = 1000, count = 0;
    int timeout = 60;
    const char *keep_path = NULL, *obs_path = NULL, *emit_path = NULL, *dir = NULL;
    for (int k = 1; k + 1 < argc; k += 2) {
        if (!strcmp(argv[k], "--seed"))
            seed = strtoull(argv[k + 1], NULL, 0);
        else if (!strcmp(argv[k], "--calls"))
            calls = strtoull(argv[k + 1], NULL, 0);
        else if (!strcmp(argv[k], "--keep"))
            keep_path = argv[k + 1];
        else if (!strcmp(argv[k], "--obs"))
            obs_path = argv[k + 1];
        else if (!strcmp(argv[k], "--emit"))
            emit_path = argv[k + 1];
        else if (!strcmp(argv[k], "--count"))
            count = strtoull(argv[k + 1], NULL, 0);
        else if (!strcmp(argv[k], "--dir"))
            dir = argv[k + 1];
        else if (!strcmp(argv[k], "--timeout"))
            timeout = atoi(argv[k + 1]);
        else {
            fprintf(stderr,
                    "usage: %s --seed S --calls N [--keep FILE] [--obs FILE] [--emit FILE]\n"
                    "       %s --seed S --calls N --count K --dir DIR [--timeout T]\n",
                    argv[0], argv[0]);
            return 2;
        }
    }
    if (count && dir)
        return batch_run(seed, count, (size_t)calls, dir, timeout);
    fz_seq s;
    fz_generate(&s, seed, (size_t)calls);
    unsigned char *keep = keep_path ? read_keep(keep_path, s.n) : NULL;
    FILE *obs = obs_path ? fopen(obs_path, "wb") : NULL;
    FILE *emit = emit_path ? fopen(emit_path, "w") : NULL;
    if ((obs_path && !obs) || (emit_path && !emit)) {
        perror("fuzz-exec");
        return 2;
    }
    /* A crash must leave the observations so far behind it. */
    if (obs)
        setvbuf(obs, NULL, _IOLBF, 0);
    fz_execute(&s, keep, obs, emit);
    if (obs)
        fclose(obs);
    if (emit)
        fclose(emit);
    free(keep);
    fz_seq_free(&s);
    return 0;
}
