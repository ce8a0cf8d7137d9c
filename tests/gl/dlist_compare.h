/* Scenarios run twice, in fresh OSMesa contexts: with litgl's own display
 * lists and lighting, and with Mesa's (LITGL_BYPASS).  Each scenario
 * writes what it observed (errors, state read back, pixels) as numbered
 * values; the two runs must agree value by value, pixels within a level. */
#ifndef LITGL_TEST_DLIST_COMPARE_H
#define LITGL_TEST_DLIST_COMPARE_H

#include <GL/litgl.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>

#include "harness.h"

#define DC_MAX 16384
#define DC_W 32
#define DC_H 32

typedef struct dc_result {
    int n;
    double v[DC_MAX];
    bool pixel[DC_MAX];
    const char *what[DC_MAX];
} dc_result;

static inline void dc_put(dc_result *r, const char *what, double v)
{
    if (r->n < DC_MAX) {
        r->what[r->n] = what;
        r->pixel[r->n] = false;
        r->v[r->n++] = v;
    }
}

/* The pending GL error. */
static inline void dc_error(dc_result *r, const char *what) { dc_put(r, what, (double)glGetError()); }

/* The RGB of pixel (x, y), 0-255, compared within one level. */
static inline void dc_pixel(dc_result *r, const char *what, int x, int y)
{
    GLubyte p[4];
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    for (int k = 0; k < 3 && r->n < DC_MAX; k++) {
        r->what[r->n] = what;
        r->pixel[r->n] = true;
        r->v[r->n++] = p[k];
    }
}

/* Every pixel of the framebuffer (RGB), each compared within one level. */
static inline void dc_image(dc_result *r, const char *what)
{
    for (int y = 0; y < DC_H; y++)
        for (int x = 0; x < DC_W; x++)
            dc_pixel(r, what, x, y);
}

typedef void (*dc_scenario)(dc_result *r);

static inline void dc_run(dc_scenario fn, bool mesa, dc_result *r)
{
    void *ctx = t_context_open(DC_W, DC_H);
    litglParameteri(LITGL_BYPASS, mesa ? GL_TRUE : GL_FALSE);
    r->n = 0;
    fn(r);
    litglParameteri(LITGL_BYPASS, GL_FALSE);
    t_context_close(ctx);
}

/* A scenario's name given on the command line runs that one alone. */
static const char *dc_only;

/* Run fn both ways and compare; returns the failures. */
static inline int dc_compare(const char *name, dc_scenario fn)
{
    if (dc_only && strcmp(dc_only, name) != 0)
        return 0;
    static dc_result ours, mesa;
    dc_run(fn, false, &ours);
    dc_run(fn, true, &mesa);
    int bad = 0;
    /* DC_DUMP=1 lists every value of both runs (for a failure's story). */
    for (int i = 0; getenv("DC_DUMP") && i < ours.n && i < mesa.n; i++)
        printf("  %s [%d]: litgl %g, Mesa %g\n", ours.what[i], i, ours.v[i], mesa.v[i]);
    if (ours.n != mesa.n) {
        fprintf(stderr, "FAIL %s: %d values under litgl, %d with Mesa\n", name, ours.n, mesa.n);
        return 1;
    }
    for (int i = 0; i < ours.n; i++) {
        double d = ours.v[i] - mesa.v[i];
        bool ok = ours.pixel[i] ? d <= 1 && d >= -1 : d == 0;
        if (!ok && bad++ < 12)
            fprintf(stderr, "FAIL %s: %s [%d]: litgl %g, Mesa %g\n", name, ours.what[i], i, ours.v[i], mesa.v[i]);
    }
    if (!bad)
        printf("ok %s (%d values)\n", name, ours.n);
    else
        fprintf(stderr, "FAIL %s: %d of %d values differ\n", name, bad, ours.n);
    return bad ? 1 : 0;
}

#endif
