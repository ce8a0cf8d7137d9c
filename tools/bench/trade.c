/* The trade of adaptive shading: what each tolerance costs in frame time
 * and vertices, and what it buys against the per-pixel oracle (trade.h).
 *
 * Every mode (vertex shading, adaptive at each tolerance) has its own
 * OSMesa context with its controls set once; a scene's modes are
 * interleaved frame by frame (A B C ... A B C) so that the noise of a
 * shared machine falls on all of them alike, and the median is kept.  The
 * pictures are the conformance run's: tools/common's scenes at their
 * default sizes, and the oracle is conformance/oracle.c's program
 * (litgl-oracle, no litgl in it), run once per scene and once for the
 * whole orbit.  Both pictures go through PNG files, so they are read back
 * the same way (tc_image_read_rgba8) and compared as `litgl-conform
 * compare` compares them. */
#define _POSIX_C_SOURCE 200809L

#include <GL/osmesa.h>

#include <GL/litgl.h>

#include <stdlib.h>
#include <string.h>

#include "common/image.h"
#include "common/orbit.h"
#include "common/scene.h"
#include "trade.h"

#ifndef LITGL_BENCH_ORACLE
#define LITGL_BENCH_ORACLE "litgl-oracle"
#endif

const double trade_tolerances[TRADE_TOLERANCES] = {8, 4, 2, 1, 0.5};
const char *const trade_scene_names[TRADE_SCENES] = {"sphere-4", "sphere-8", "sphere-16",
                                                     "sphere-32", "teapots", "bunny"};
static const tc_scene_kind scene_kinds[TRADE_SCENES] = {TC_SCENE_SPHERE, TC_SCENE_SPHERE, TC_SCENE_SPHERE,
                                                        TC_SCENE_SPHERE, TC_SCENE_TEAPOTS, TC_SCENE_BUNNY};
static const int scene_tess[TRADE_SCENES] = {4, 8, 16, 32, 14, 0};

double trade_mode_tolerance(int m)
{
    return m > 0 && m <= TRADE_TOLERANCES ? trade_tolerances[m - 1] : 0;
}

const char *trade_mode_name(int m, char *buf, int size)
{
    if (m == 0)
        snprintf(buf, (size_t)size, "vertex");
    else
        snprintf(buf, (size_t)size, "adaptive %g", trade_mode_tolerance(m));
    return buf;
}

typedef struct trade_ctx {
    OSMesaContext ctx;
    unsigned char *pixels;
    int w, h;
} trade_ctx;

/* A context for shading at tolerance tol (0: vertex shading). */
static int ctx_open(trade_ctx *c, double tol, int w, int h)
{
    c->w = w, c->h = h;
    c->pixels = malloc((size_t)w * h * 4);
    c->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!c->pixels || !c->ctx || !OSMesaMakeCurrent(c->ctx, c->pixels, GL_UNSIGNED_BYTE, w, h))
        return -1;
#ifdef LITGL_SHADING
    litglParameteri(LITGL_SHADING, tol > 0 ? LITGL_ADAPTIVE : LITGL_VERTEX);
    if (tol > 0)
        litglParameterf(LITGL_TOLERANCE, (GLfloat)tol);
#else
    if (tol > 0)
        return -1;
#endif
    return glGetError() == GL_NO_ERROR ? 0 : -1;
}

static void ctx_close(trade_ctx *c)
{
    if (c->ctx)
        OSMesaDestroyContext(c->ctx);
    free(c->pixels);
    memset(c, 0, sizeof *c);
}

static long long statistic(GLenum which)
{
    long long v = 0;
    litglGetInteger64v(which, &v);
    return v;
}

static long long refined_so_far(void)
{
#ifdef LITGL_REFINED_VERTICES
    return statistic(LITGL_REFINED_VERTICES);
#else
    return 0;
#endif
}

/* One frame: orbit frame k of n, or the scene's own light (n = 0).  The
 * milliseconds; the vertices lit and refined added to *lit, *refined. */
static double frame(trade_ctx *c, const tc_scene *sc, int k, int n, long long *lit, long long *refined)
{
    OSMesaMakeCurrent(c->ctx, c->pixels, GL_UNSIGNED_BYTE, c->w, c->h);
    long long l0 = statistic(LITGL_LIT_VERTICES), r0 = refined_so_far();
    double t0 = bench_wall();
    if (n > 0)
        tc_orbit_render(sc, c->w, c->h, k, n);
    else
        tc_scene_render(sc, c->w, c->h);
    glFinish();
    double ms = (bench_wall() - t0) * 1e3;
    *lit += statistic(LITGL_LIT_VERTICES) - l0;
    *refined += refined_so_far() - r0;
    return ms;
}

/* The oracle's picture(s) of the scene (orbit > 0: that many frames,
 * PATH-000.png ...), through the oracle program. */
static int run_oracle(const char *kind, int tess, int w, int h, int orbit, const char *path)
{
    const char *prog = getenv("LITGL_ORACLE");
    char cmd[8192], extra[64] = "";
    if (orbit)
        snprintf(extra, sizeof extra, " --orbit %d", orbit);
    snprintf(cmd, sizeof cmd, "'%s' --kind %s --tess %d --size %dx%d --out '%s'%s > /dev/null",
             prog && *prog ? prog : LITGL_BENCH_ORACLE, kind, tess, w, h, path, extra);
    int rc = system(cmd);
    if (rc != 0)
        fprintf(stderr, "litgl-bench: the oracle failed (%d): %s\n", rc, cmd);
    return rc != 0 ? -1 : 0;
}

/* The picture of context c written to path, then read back beside the
 * oracle's and compared. */
static int compare_with_oracle(const trade_ctx *c, const char *path, const char *oracle_path, trade_error *e)
{
    tc_err err;
    tc_image img = {c->w, c->h, 4, true, c->pixels}, a, b;
    memset(e, 0, sizeof *e);
    if (tc_image_write(path, &img, 0, &err) || tc_image_read_rgba8(oracle_path, &a, &err)) {
        fprintf(stderr, "litgl-bench: %s\n", err.msg);
        return -1;
    }
    if (tc_image_read_rgba8(path, &b, &err) || a.width != b.width || a.height != b.height) {
        fprintf(stderr, "litgl-bench: cannot compare %s with %s\n", path, oracle_path);
        tc_image_free(&a);
        return -1;
    }
    double sum = 0;
    long within2 = 0;
    for (size_t i = 0; i < (size_t)a.width * (size_t)a.height; i++) {
        const unsigned char *p = a.pixels + 4 * i, *q = b.pixels + 4 * i;
        if (p[3] == 0 && q[3] == 0)
            continue; /* neither covers it: background */
        int d = 0;
        for (int k = 0; k < 3; k++)
            d = abs(p[k] - q[k]) > d ? abs(p[k] - q[k]) : d;
        e->covered++;
        sum += d;
        within2 += d <= 2;
        e->max = d > e->max ? d : e->max;
    }
    e->mean = e->covered ? sum / (double)e->covered : 0;
    e->within2 = e->covered ? 100.0 * (double)within2 / (double)e->covered : 0;
    tc_image_free(&a);
    tc_image_free(&b);
    return 0;
}

static void csv_row(bench_csv *csv, const char *scene, int m, const char *metric, double v)
{
    char name[32];
    bench_csv_row(csv, "trade_adaptive", scene, trade_mode_name(m, name, sizeof name), "float", "", metric, v);
}

static int measure_scene(const bench_options *o, bench_csv *csv, trade_results *t, int s, int modes)
{
    tc_scene sc;
    tc_err err;
    tc_scene_options so = {.kind = scene_kinds[s], .tess = scene_tess[s], .data_dir = o->data};
    if (tc_scene_load(&sc, &so, &err)) {
        fprintf(stderr, "litgl-bench: %s\n", err.msg);
        return -1;
    }
    int w = t->width[s], h = t->height[s];
    trade_ctx c[TRADE_MODES];
    memset(c, 0, sizeof c);
    int rc = 0;
    for (int m = 0; m < modes && !rc; m++)
        rc = ctx_open(&c[m], trade_mode_tolerance(m), w, h);
    double *ms = malloc(sizeof *ms * (size_t)o->reps * TRADE_MODES);
    long long lit[TRADE_MODES] = {0}, refined[TRADE_MODES] = {0}, skip = 0;
    for (int m = 0; m < modes && !rc; m++)
        frame(&c[m], &sc, 0, 0, &skip, &skip); /* warm-up: plans, caches, llvmpipe's shaders */
    for (int k = 0; k < o->reps && !rc; k++)
        for (int m = 0; m < modes; m++)
            ms[m * o->reps + k] = frame(&c[m], &sc, 0, 0, &lit[m], &refined[m]);
    char oracle[4096], path[4096];
    snprintf(oracle, sizeof oracle, "%s/trade-%s-oracle.png", o->out, trade_scene_names[s]);
    bool have_oracle = !rc && run_oracle(tc_scene_kind_name(so.kind), sc.tess, w, h, 0, oracle) == 0;
    t->oracle = t->oracle || have_oracle;
    for (int m = 0; m < modes && !rc; m++) {
        trade_row *r = &t->row[s][m];
        char name[32];
        r->measured = true;
        r->ms = bench_median(ms + m * o->reps, o->reps);
        r->lit = lit[m] / o->reps;
        r->refined = refined[m] / o->reps;
        csv_row(csv, trade_scene_names[s], m, "frame_ms", r->ms);
        csv_row(csv, trade_scene_names[s], m, "lit_vertices", (double)r->lit);
        csv_row(csv, trade_scene_names[s], m, "refined_vertices", (double)r->refined);
        if (!have_oracle)
            continue;
        trade_mode_name(m, name, sizeof name);
        snprintf(path, sizeof path, "%s/trade-%s-%s.png", o->out, trade_scene_names[s], m ? name + 9 : "vertex");
        if (compare_with_oracle(&c[m], path, oracle, &r->err))
            continue;
        csv_row(csv, trade_scene_names[s], m, "oracle_mean_levels", r->err.mean);
        csv_row(csv, trade_scene_names[s], m, "oracle_max_levels", r->err.max);
        csv_row(csv, trade_scene_names[s], m, "oracle_within2_percent", r->err.within2);
    }
    if (rc)
        fprintf(stderr, "litgl-bench: cannot set up the contexts of the trade (%s)\n", trade_scene_names[s]);
    free(ms);
    for (int m = 0; m < TRADE_MODES; m++)
        ctx_close(&c[m]);
    tc_scene_free(&sc);
    return rc;
}

/* The wobble: sphere-8 with its light orbiting, every frame against the
 * oracle's frame, vertex shading and adaptive at t->orbit_tolerance. */
static int measure_orbit(const bench_options *o, bench_csv *csv, trade_results *t, bool adaptive)
{
    tc_scene sc;
    tc_err err;
    tc_scene_options so = {.kind = TC_SCENE_SPHERE, .tess = 8, .data_dir = o->data};
    if (tc_scene_load(&sc, &so, &err)) {
        fprintf(stderr, "litgl-bench: %s\n", err.msg);
        return -1;
    }
    int n = t->orbit_frames, w = t->width[1], h = t->height[1];
    char oracle[4096], path[4096], frame_oracle[4200];
    snprintf(oracle, sizeof oracle, "%s/trade-orbit-oracle.png", o->out);
    int rc = run_oracle("sphere", 8, w, h, n, oracle);
    for (int a = 0; a < (adaptive ? 2 : 1) && !rc; a++) {
        trade_ctx c = {0};
        if (ctx_open(&c, a ? t->orbit_tolerance : 0, w, h)) {
            ctx_close(&c);
            rc = -1;
            break;
        }
        long long lit = 0, refined = 0;
        for (int k = 0; k < n && !rc; k++) {
            frame(&c, &sc, k, n, &lit, &refined);
            snprintf(path, sizeof path, "%s/trade-orbit-%s-%03d.png", o->out, a ? "adaptive" : "vertex", k);
            snprintf(frame_oracle, sizeof frame_oracle, "%s/trade-orbit-oracle-%03d.png", o->out, k);
            rc = compare_with_oracle(&c, path, frame_oracle, &t->orbit[a][k]);
            char subject[32];
            snprintf(subject, sizeof subject, "orbit frame %d", k);
            bench_csv_row(csv, "trade_wobble", subject, a ? "adaptive" : "vertex", "float", "", "oracle_mean_levels",
                          t->orbit[a][k].mean);
            bench_csv_row(csv, "trade_wobble", subject, a ? "adaptive" : "vertex", "float", "", "oracle_max_levels",
                          t->orbit[a][k].max);
        }
        t->orbit_lit[a] = lit / (n > 0 ? n : 1);
        ctx_close(&c);
    }
    tc_scene_free(&sc);
    return rc;
}

int bench_trade(const bench_options *o, bench_csv *csv, trade_results *t)
{
    memset(t, 0, sizeof *t);
#ifdef LITGL_SHADING
    t->adaptive = true;
#endif
    int modes = t->adaptive ? TRADE_MODES : 1;
    for (int s = 0; s < TRADE_SCENES; s++) {
        bool teapots = scene_kinds[s] == TC_SCENE_TEAPOTS;
        /* the conformance run's sizes; a small fixed one for the smoke test */
        t->width[s] = o->quick ? 64 : teapots ? 500 : 480;
        t->height[s] = o->quick ? 64 : teapots ? 600 : 480;
        if (o->quick && s > 1)
            continue; /* the smoke test: two spheres and a short orbit */
        if (measure_scene(o, csv, t, s, modes))
            return -1;
        fflush(stdout);
    }
    t->orbit_frames = o->quick ? 3 : TRADE_ORBIT_MAX;
    t->orbit_tolerance = 2;
    if (t->oracle && measure_orbit(o, csv, t, t->adaptive))
        return -1;
    return 0;
}
