/* The interiors: each refined triangle gets an inner grid of level N (the
 * points whose barycentric coordinates are all at least 1/N, spaced 1/N)
 * joined to its split edges by one zipper per side.  Between a side and
 * the grid row parallel to it, a zipper that advances along both in order
 * makes triangles that never overlap, whatever the edge's points, so any
 * split of the edges is matched without a T-junction.  Level N comes from
 * the triangle's own samples (its centre, three points towards its corners
 * and three towards its sides' midpoints, against the interpolated corner
 * colours), and is at least the finest of its edges.  Triangles under the
 * sampling size are filled about their pixel centres instead (samples.c). */
#include <math.h>
#include <stdlib.h>

#include "refine_internal.h"

enum { SAMPLES = 7, CHUNK = 256, SMALL_PIXELS = 4 };

static const float sample_weights[SAMPLES][3] = {
    {1.0f / 3, 1.0f / 3, 1.0f / 3},
    {2.0f / 3, 1.0f / 6, 1.0f / 6},
    {1.0f / 6, 2.0f / 3, 1.0f / 6},
    {1.0f / 6, 1.0f / 6, 2.0f / 3},
    /* towards the sides: with the four above alone, highlights between
     * them on sphere-8's 60-pixel triangles stayed up to 9 levels off
     * (orbit frames 17 and 47 of the wobble) */
    {5.0f / 12, 5.0f / 12, 1.0f / 6},
    {1.0f / 6, 5.0f / 12, 5.0f / 12},
    {5.0f / 12, 1.0f / 6, 5.0f / 12},
};

static size_t inner_vertices(int n)
{
    if (n < 3)
        return 0;
    size_t k = (size_t)n - 3;
    return (k + 1) * (k + 2) / 2;
}

static bool distinct(const unsigned *t)
{
    return t[0] != t[1] && t[1] != t[2] && t[2] != t[0];
}

static double largest_side(const lgl_refine_work *w, size_t t)
{
    double px = 0;
    for (int k = 0; k < 3; k++) {
        double e = w->edges[w->tri_edge[3 * t + k]].pixels;
        px = e > px ? e : px;
    }
    return px;
}

static size_t finest_side(const lgl_refine_work *w, size_t t)
{
    size_t n = 0;
    for (int k = 0; k < 3; k++) {
        size_t e = w->edges[w->tri_edge[3 * t + k]].npts;
        n = e > n ? e : n;
    }
    return n;
}

/* The level each triangle's own samples ask for, within its floor and cap. */
static bool sample_levels(lgl_refine_work *w, const lgl_plan *plan, const lgl_refine_params *p,
                          lgl_refine_mesh *m, const unsigned *tris, size_t ntris)
{
    lgl_refine_mesh *st = &w->stage;
    if (!lgl_refine_reserve(st, SAMPLES * CHUNK))
        return false;
    size_t which[CHUNK], at[CHUNK];
    int count[CHUNK];
    for (size_t t0 = 0; t0 < ntris; t0 += CHUNK) {
        size_t n = 0;
        st->nverts = 0;
        for (size_t t = t0; t < ntris && t < t0 + CHUNK; t++) {
            w->level[t] = 1;
            if (!w->visible[t]) /* no sides found (visible.c) */
                continue;
            double px = largest_side(w, t);
            if (!distinct(tris + 3 * t) || !(px >= 2 * p->min_pixels) || refine_small(p, px))
                continue; /* small ones: their pixel centres instead (samples.c) */
            size_t c[3] = {tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]};
            /* triangles under the sampling size do not come here (samples.c
             * tests their pixel centres); the others get four samples (with
             * one under 8 pixels, the bunny's terminators were missed by up
             * to 10 levels); one under SMALL_PIXELS when sampling is off */
            int ns = px >= SMALL_PIXELS ? SAMPLES : 1;
            at[n] = st->nverts;
            count[n] = ns;
            for (int s = 0; s < ns; s++)
                lgl_refine_interpolate_lit(st, st->nverts++, m, c, sample_weights[s], 3);
            which[n++] = t;
        }
        refine_light(w, plan, st, 0, st->nverts);
        for (size_t i = 0; i < n; i++) {
            size_t t = which[i];
            double err = 0;
            for (int s = 0; s < count[i]; s++) {
                double e = refine_error(st, at[i] + (size_t)s, m, tris + 3 * t, sample_weights[s], 3);
                err = e > err ? e : err;
            }
            double tol = lgl_refine_threshold(p);
            double want = err > tol ? ceil(err / tol) : 1;
            double cap = floor(largest_side(w, t) / p->min_pixels);
            want = want < cap ? want : cap;
            want = want < LGL_REFINE_MAX_LEVEL ? want : LGL_REFINE_MAX_LEVEL;
            w->level[t] = want >= 2 ? (int)want : 1;
        }
    }
    for (size_t t = 0; t < ntris; t++) {
        size_t e = w->visible[t] ? finest_side(w, t) : 0; /* no pixel: left whole */
        w->split[t] = e > 0;
        if (!distinct(tris + 3 * t) || !w->visible[t])
            continue;
        int n = w->level[t];
        if (e > 0 && (size_t)n < e + 1)
            n = (int)(e + 1 < LGL_REFINE_MAX_LEVEL ? e + 1 : LGL_REFINE_MAX_LEVEL);
        if (e > 0 && n < 3)
            n = 3;
        w->level[t] = n == 2 ? 3 : n;
    }
    return true;
}

/* The level of triangle t under the cap `limit` (limit 0: only the
 * triangles with split edges, at their least). */
static int capped(const lgl_refine_work *w, size_t t, int limit)
{
    int n = w->level[t];
    bool split = w->split[t];
    if (n == 0) /* filled about its own pixel-centre points */
        return 0;
    if (limit == 0)
        return split ? 3 : 1;
    n = n < limit ? n : limit;
    return split && n < 3 ? 3 : n == 2 ? 3 : n;
}

static size_t cost(const lgl_refine_work *w, size_t ntris, int limit)
{
    size_t sum = 0;
    for (size_t t = 0; t < ntris; t++)
        sum += inner_vertices(capped(w, t, limit));
    return sum;
}

/* The finest cap the budget allows. */
static int budget_limit(const lgl_refine_work *w, size_t ntris, size_t budget)
{
    int limit = LGL_REFINE_MAX_LEVEL;
    size_t c;
    while ((c = cost(w, ntris, limit)) > budget && limit > 3)
        limit = limit > 8 ? limit * 3 / 4 : limit - 1;
    return c <= budget ? limit : 0;
}

typedef struct corner_point {
    unsigned v;
    double bary[3];
    double s; /* position along the side, 0 at its start */
} corner_point;

/* A triangle with the winding of its parent (positive area in the
 * parent's barycentric plane); a degenerate one is left out. */
static bool emit(lgl_refine_mesh *m, const corner_point *a, const corner_point *b, const corner_point *c)
{
    double d = (b->bary[1] - a->bary[1]) * (c->bary[2] - a->bary[2]) -
               (b->bary[2] - a->bary[2]) * (c->bary[1] - a->bary[1]);
    if (d > 0)
        return refine_push_triangle(&m->pieces, a->v, b->v, c->v);
    if (d < 0)
        return refine_push_triangle(&m->pieces, a->v, c->v, b->v);
    return true;
}

typedef struct triangle_fill {
    const unsigned *corner; /* the parent's three vertices */
    int n;                  /* inner level */
    unsigned base;          /* first inner vertex */
} triangle_fill;

static corner_point inner_point(const triangle_fill *f, int a, int b)
{
    int k = f->n - 3, c = k - a - b;
    /* row a holds k - a + 1 points */
    unsigned idx = f->base + (unsigned)(a * (k + 1) - a * (a - 1) / 2 + b);
    return (corner_point){.v = idx, .bary = {(1.0 + a) / f->n, (1.0 + b) / f->n, (1.0 + c) / f->n}};
}

/* Side `side` (0: corner 0 to 1, 1: 1 to 2, 2: 2 to 0): its points, with
 * the inner row parallel to it, zipped. */
static bool zip_side(const lgl_refine_work *w, lgl_refine_mesh *m, const triangle_fill *f, size_t t, int side)
{
    const refine_edge *e = &w->edges[w->tri_edge[3 * t + (size_t)side]];
    unsigned start = f->corner[side], end = f->corner[(side + 1) % 3];
    bool forward = e->a == start;
    int k = f->n - 3;
    size_t np = e->npts;
    int from = side, to = (side + 1) % 3;
    corner_point o0 = {.v = start, .s = 0}, o1;
    o0.bary[from] = 1;
    corner_point i0 = side == 0 ? inner_point(f, k, 0) : side == 1 ? inner_point(f, 0, k) : inner_point(f, 0, 0), i1;
    i0.s = 1.0 / (k + 2);
    size_t i = 0;
    int j = 0;
    while (i < np + 1 || j < k) {
        double so = 2, si = 2;
        if (i < np + 1) {
            if (i < np) {
                const refine_point *q = &w->sorted[e->first + (forward ? i : np - 1 - i)];
                so = forward ? q->t : 1 - q->t;
                o1 = (corner_point){.v = q->vertex, .s = so};
            } else {
                so = 1;
                o1 = (corner_point){.v = end, .s = 1};
            }
            o1.bary[from] = 1 - o1.s;
            o1.bary[to] = o1.s;
        }
        if (j < k) {
            int mm = j + 1;
            i1 = side == 0 ? inner_point(f, k - mm, mm) : side == 1 ? inner_point(f, 0, k - mm) : inner_point(f, mm, 0);
            si = i1.s = (1.0 + mm) / (k + 2);
        }
        if (so <= si) {
            if (!emit(m, &o0, &o1, &i0))
                return false;
            o0 = o1;
            i++;
        } else {
            if (!emit(m, &o0, &i1, &i0))
                return false;
            i0 = i1;
            j++;
        }
    }
    return true;
}

static bool fill_grid(lgl_refine_mesh *m, const triangle_fill *f)
{
    int k = f->n - 3;
    for (int a = 0; a < k; a++)
        for (int b = 0; a + b < k; b++) {
            corner_point p0 = inner_point(f, a, b), p1 = inner_point(f, a + 1, b), p2 = inner_point(f, a, b + 1);
            if (!emit(m, &p0, &p1, &p2))
                return false;
            if (a + b < k - 1) {
                corner_point p3 = inner_point(f, a + 1, b + 1);
                if (!emit(m, &p1, &p3, &p2))
                    return false;
            }
        }
    return true;
}

static bool fill_triangle(lgl_refine_work *w, lgl_refine_mesh *m, const unsigned *corner, size_t t, int n)
{
    triangle_fill f = {.corner = corner, .n = n, .base = (unsigned)m->nverts};
    int k = n - 3;
    if (!lgl_refine_reserve(m, m->nverts + inner_vertices(n)))
        return false;
    size_t c[3] = {corner[0], corner[1], corner[2]};
    for (int a = 0; a <= k; a++)
        for (int b = 0; a + b <= k; b++) {
            float wt[3] = {(float)((1.0 + a) / n), (float)((1.0 + b) / n), (float)((1.0 + k - a - b) / n)};
            lgl_refine_interpolate(m, m->nverts++, m, c, wt, 3);
        }
    for (int side = 0; side < 3; side++)
        if (!zip_side(w, m, &f, t, side))
            return false;
    return fill_grid(m, &f);
}

bool refine_fill(lgl_refine_work *w, const lgl_plan *plan, const lgl_refine_params *p, lgl_refine_mesh *m,
                 const unsigned *tris, size_t ntris, size_t budget)
{
    if (!refine_grow((void **)&w->level, &w->level_cap, ntris + 1, sizeof *w->level) ||
        !refine_grow((void **)&w->split, &w->split_cap, ntris + 1, sizeof *w->split) ||
        !sample_levels(w, plan, p, m, tris, ntris))
        return false;
    /* the least the split triangles need (a centre each) stays for them */
    size_t need = cost(w, ntris, 0), used = 0;
    if (!refine_sample_interiors(w, plan, p, m, tris, ntris, budget > need ? budget - need : 0, &used))
        return false;
    int limit = budget_limit(w, ntris, budget - used);
    size_t first = m->nverts;
    for (size_t t = 0; t < ntris; t++) {
        const unsigned *c = tris + 3 * t;
        int n = distinct(c) ? capped(w, t, limit) : 1;
        bool ok = n == 0    ? refine_fan_fill(w, p, m, c, t) && refine_push_triangle(&m->parents, c[0], c[1], c[2])
                  : n >= 3 ? fill_triangle(w, m, c, t, n) && refine_push_triangle(&m->parents, c[0], c[1], c[2])
                  : w->visible[t] ? refine_push_triangle(&m->kept, c[0], c[1], c[2])
                                  : true; /* it makes no fragment (visible.c): the backend need not see it */
        if (!ok)
            return false;
    }
    refine_light(w, plan, m, first, m->nverts - first);
    return true;
}
