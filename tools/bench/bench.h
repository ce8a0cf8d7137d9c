/* litgl-bench's pieces (tools/litgl-bench.c is the driver).
 *
 * kernel.c: the light core alone (lgl_light_batch on SoA batches) --
 *   throughput per precision, light configuration and instruction set, and
 *   the per-vertex error against the double reference.
 * frame.c: whole frames through OSMesa -- the same scene lit by litgl, lit
 *   by Mesa (litgl bypassed), unlit by Mesa (the floor) and unlit through
 *   litgl (pass-through); the per-pixel (Phong) oracle of the 8-light
 *   sphere; the overlap prototype.
 * Every timing is a median of repetitions; frame modes are interleaved
 * (A B C A B C ...) so that the noise of a shared machine falls on all of
 * them alike, and figures are compared as ratios taken in one run.
 */
#ifndef LITGL_BENCH_H
#define LITGL_BENCH_H

#include <stdbool.h>
#include <stdio.h>

#include "light.h"

typedef struct bench_options {
    bool quick;      /* tiny sizes: the smoke test */
    bool kernel_only; /* --kernel: the kernel section alone, no frames, no plot */
    int reps;        /* repetitions per timing (median) */
    int width, height;
    const char *out; /* directory for CSV, PNG, the gnuplot script */
    const char *data;
    bool small_only;    /* --small: the small-draw scene alone */
    int small_objects;  /* --objects N (0: default 5000) */
    int small_vertices; /* --vertices V (0: default 36) */
} bench_options;

/* One CSV row: section, subject, mode, precision, isa, metric, value. */
typedef struct bench_csv {
    FILE *f;
} bench_csv;
void bench_csv_row(bench_csv *csv, const char *section, const char *subject, const char *mode,
                   const char *precision, const char *isa, const char *metric, double value);

double bench_wall(void);       /* seconds, monotonic */
double bench_cpu(void);        /* this thread's CPU seconds */
double bench_median(double *v, int n);

/* The three light configurations of the kernel table. */
enum { CONFIG_DIRECTIONAL, CONFIG_POSITIONAL, CONFIG_EIGHT, CONFIG_COUNT };
extern const char *const bench_config_names[CONFIG_COUNT];
int bench_config_lights(int config);
/* GL defaults plus the configuration's lights and material (eye-space
 * light positions, identity modelview, GL_NORMALIZE). */
void bench_config_env(lgl_env *e, int config);

/* Results shared between the sections, for the tables and the plots. */
typedef struct bench_results {
    double kernel[CONFIG_COUNT][3];        /* G vertex.lights/s, [config][precision], best isa */
    double kernel_isa[LGL_ISA_COUNT][3];   /* eight lights, per isa and precision (0: not run) */
    double vertex_error_max[3], vertex_error_mean[3]; /* levels, vs the reference */
    double ns_per_vertex_light[3];         /* eight lights, best isa */
    /* frames: [scene][mode], milliseconds */
    double frame_ms[3][6];
    long scene_vertices[3];
    /* per-image error of the 8-light sphere vs the Phong oracle, [mode] */
    double image_error_mean[6], image_error_max[6];
    double overlap_serial_ms, overlap_threaded_ms;
} bench_results;

/* Frame modes. */
enum {
    MODE_LITGL_FAST,
    MODE_LITGL_FLOAT,
    MODE_LITGL_DOUBLE,
    MODE_MESA_LIT,
    MODE_MESA_UNLIT,
    MODE_LITGL_UNLIT,
    MODE_COUNT
};
extern const char *const bench_mode_names[MODE_COUNT];
enum { SCENE_SPHERE8, SCENE_TEAPOTS, SCENE_BUNNY, SCENE_COUNT };
extern const char *const bench_scene_names[SCENE_COUNT];
/* One scene in one mode, FRAMES frames after a warm-up (bench-frame). */
int bench_frame_probe(const bench_options *o, int scene, int mode, int frames);

/* The small-draw scene (smalldraw.c): paths x modes, CPU ms per frame. */
enum { SMALL_ARRAYS, SMALL_IMMEDIATE, SMALL_LIST, SMALL_PATH_COUNT };
enum { SMALL_LITGL, SMALL_MESA_LIT, SMALL_MESA_UNLIT, SMALL_MODE_COUNT };
extern const char *const bench_small_path_names[SMALL_PATH_COUNT];
extern const char *const bench_small_mode_names[SMALL_MODE_COUNT];
typedef struct bench_small_results {
    int objects, vertices;
    double ms[SMALL_PATH_COUNT][SMALL_MODE_COUNT];
    long differing_bytes[SMALL_PATH_COUNT]; /* litgl lit against Mesa lit, last frame */
    int max_difference[SMALL_PATH_COUNT];
} bench_small_results;
/* Needs LP_NUM_THREADS=0 set before the process's first OSMesa context. */
int bench_small(const bench_options *o, bench_small_results *r);
/* The scene measured (in a child process unless --small), CSV rows written. */
int bench_small_section(const bench_options *o, bench_csv *csv, bench_small_results *r);
void bench_small_print(const bench_options *o, const bench_small_results *r);

int bench_kernels(const bench_options *o, bench_csv *csv, bench_results *r);
int bench_frames(const bench_options *o, bench_csv *csv, bench_results *r);

#endif
