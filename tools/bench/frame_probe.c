/* bench-frame: one of litgl-bench's frames (frame.c) in one mode, in a
 * process of its own, for whole-process CPU figures of litgl against
 * Mesa lit (time two frame counts and subtract: the set-up cancels).
 * Usage:
 *   bench-frame SCENE MODE FRAMES [WxH]
 * SCENE 0 the 8-light sphere, 1 the teapots, 2 the bunny; MODE as
 * bench.h's (1 litgl float, 3 Mesa lit); default size 512x512. */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>

#include "bench.h"

void bench_csv_row(bench_csv *csv, const char *section, const char *subject, const char *mode,
                   const char *precision, const char *isa, const char *metric, double value)
{
    (void)csv, (void)section, (void)subject, (void)mode, (void)precision, (void)isa, (void)metric, (void)value;
}

int main(int argc, char **argv)
{
    bench_options o = {.reps = 1, .width = 512, .height = 512}; /* data: $LITGL_DATA or the default */
    if (argc < 4 || (argc > 4 && sscanf(argv[4], "%dx%d", &o.width, &o.height) != 2)) {
        fprintf(stderr, "usage: bench-frame SCENE MODE FRAMES [WxH]\n");
        return 2;
    }
    int scene = atoi(argv[1]), mode = atoi(argv[2]), frames = atoi(argv[3]);
    if (scene < 0 || scene >= SCENE_COUNT || mode < 0 || mode >= MODE_COUNT || frames < 0)
        return 2;
    return bench_frame_probe(&o, scene, mode, frames) == 0 ? 0 : 1;
}
