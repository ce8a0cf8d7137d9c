/* The trade of adaptive shading (issue 11, item 4), tools/bench/trade.c
 * and trade_report.c: for each scene of the conformance run (spheres
 * 4/8/16/32, the teapots, the bunny), frame time and vertex count against
 * the per-pixel oracle's error (conformance/oracle.c, run as a program),
 * for vertex shading and for adaptive shading at each tolerance; and the
 * wobble: the light orbiting sphere-8, the error of every frame and its
 * spread across frames, vertex against adaptive.
 *
 * Adaptive shading is litgl's LITGL_SHADING control (src/refine); a build
 * without it measures vertex shading only and says so. */
#ifndef LITGL_BENCH_TRADE_H
#define LITGL_BENCH_TRADE_H

#include <stdbool.h>

#include "bench.h"

enum { TRADE_SCENES = 6, TRADE_TOLERANCES = 5, TRADE_MODES = 1 + TRADE_TOLERANCES, TRADE_ORBIT_MAX = 60 };
extern const double trade_tolerances[TRADE_TOLERANCES]; /* levels: 8, 4, 2, 1, 0.5 */
extern const char *const trade_scene_names[TRADE_SCENES];

/* One picture against the oracle, in 8-bit levels over the pixels either
 * covers (conformance/scene.c's compare). */
typedef struct trade_error {
    long covered;
    int max;
    double mean, within2; /* within2: percent of covered pixels */
} trade_error;

typedef struct trade_row {
    bool measured;
    double ms;                 /* median frame time */
    long long lit, refined;    /* vertices lit per frame; of them, added by refinement */
    trade_error err;
} trade_row;

typedef struct trade_results {
    bool adaptive;             /* the build has LITGL_SHADING */
    bool oracle;               /* the oracle ran */
    int width[TRADE_SCENES], height[TRADE_SCENES];
    trade_row row[TRADE_SCENES][TRADE_MODES]; /* [scene][0: vertex, 1..: tolerances] */
    int orbit_frames;
    double orbit_tolerance;
    trade_error orbit[2][TRADE_ORBIT_MAX];    /* [vertex, adaptive][frame] */
    long long orbit_lit[2];                   /* vertices per frame, mean */
} trade_results;

int bench_trade(const bench_options *o, bench_csv *csv, trade_results *t);
void bench_trade_print(const bench_options *o, const trade_results *t);
int bench_trade_plot(const bench_options *o, const trade_results *t);

/* Mode m's tolerance (0 for vertex shading) and name. */
double trade_mode_tolerance(int m);
const char *trade_mode_name(int m, char *buf, int size);

#endif
