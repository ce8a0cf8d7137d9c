/* fuzz-exec-litgl / fuzz-exec-mesa: generate the sequence of a seed and
 * run it (linked to litgl ahead of OSMesa, or to OSMesa alone), writing
 * the observations; or print it as a C program.
 *
 *   fuzz-exec-X --seed S --calls N [--keep FILE] [--obs FILE] [--emit FILE]
 *
 * --keep FILE: one byte per call, '1' to run it (the minimizer's subset). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"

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

int main(int argc, char **argv)
{
    unsigned long long seed = 1, calls = 1000;
    const char *keep_path = NULL, *obs_path = NULL, *emit_path = NULL;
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
        else {
            fprintf(stderr, "usage: %s --seed S --calls N [--keep FILE] [--obs FILE] [--emit FILE]\n", argv[0]);
            return 2;
        }
    }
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
