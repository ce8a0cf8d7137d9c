/* bench-small: the small-draw scene (smalldraw.c) alone, one path and one
 * mode, for instruction counts under callgrind (litgl-bench links
 * libraries valgrind cannot run).  Usage:
 *   bench-small PATH MODE FRAMES [OBJECTS [VERTICES]]
 * PATH 0 arrays, 1 immediate, 2 display list; MODE 0 litgl lit, 1 Mesa
 * lit, 2 Mesa unlit.  It draws FRAMES + 1 frames (one warm-up); count
 * small_frame only and take the difference of two FRAMES:
 *   valgrind --tool=callgrind --toggle-collect=small_frame ...
 * LITGL_BENCH_SMALL_DUMP=FILE writes the last frame's RGBA bytes. */
#define _POSIX_C_SOURCE 200809L

#include <stdlib.h>
#include <time.h>

#include "bench.h"

double bench_cpu(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

double bench_median(double *v, int n)
{
    return n > 0 ? v[0] : 0.0; /* the figure is callgrind's, not this */
}

void bench_csv_row(bench_csv *csv, const char *section, const char *subject, const char *mode,
                   const char *precision, const char *isa, const char *metric, double value)
{
    (void)csv, (void)section, (void)subject, (void)mode, (void)precision, (void)isa, (void)metric, (void)value;
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: bench-small PATH MODE FRAMES [OBJECTS [VERTICES]]\n");
        return 2;
    }
    setenv("LP_NUM_THREADS", "0", 0);
    setenv("LITGL_BENCH_SMALL_PATH", argv[1], 1);
    setenv("LITGL_BENCH_SMALL_ONLY", argv[2], 1);
    bench_options o = {.reps = atoi(argv[3]), .small_only = true};
    o.small_objects = argc > 4 ? atoi(argv[4]) : 0;
    o.small_vertices = argc > 5 ? atoi(argv[5]) : 0;
    bench_small_results r;
    return bench_small(&o, &r) == 0 ? 0 : 1;
}
