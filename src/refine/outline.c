/* The draw's outline keeps the pixels of its original triangles.
 *
 * The rasterizer snaps every vertex to its sub-pixel grid before it tests
 * pixel centres.  A point refinement puts on an edge lies on the exact
 * line of the edge's ends, but its snapped position is up to half a grid
 * step off the line through their snapped positions: a pixel centre closer
 * to the edge than that may fall on the other side of a piece's edge than
 * of the original's.  Inside the draw that only moves the pixel from one
 * side's pieces to the other's (both sides share the points); on the
 * outline (an edge with one triangle, or two on the same side of it, a
 * silhouette) it adds a pixel the original triangles did not cover, or
 * loses one they did (the wobble's orbit frames 13 and 43 of sphere-8: a
 * background pixel 0.0006 px inside the exact silhouette, outside the
 * snapped one, took the pieces' colour, 16 levels off the oracle).
 *
 * So on outline edges the snapped polyline of the edge's points is checked
 * against the snapped edge at every pixel centre near it, and a point that
 * puts one on the other side is taken off the edge (the rest then follow
 * the edge's line as before).  The grid is the backend's: llvmpipe snaps
 * window coordinates, less the half-pixel centre offset, to 1/256 pixel
 * and samples at the integer points of that frame.  The decision uses the
 * edge's own data only, so both triangles sharing the edge see the same
 * points. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "refine_internal.h"

/* llvmpipe's sub-pixel grid (8 bits) */
#define GRID 256.0
/* Sub-pixel units: pixel centres farther from the snapped edge than this
 * are on the same side of every piece (the points are on the exact line,
 * within half a step of the snapped one; a step in either direction). */
#define NEAR_LINE 2.0

enum { MAX_OUTLINE_POINTS = 128 };

typedef struct gpt {
    int64_t x, y;
} gpt;

static gpt snap(double x, double y)
{
    return (gpt){(int64_t)llrint((x - 0.5) * GRID), (int64_t)llrint((y - 0.5) * GRID)};
}

static int64_t cross(gpt o, gpt a, gpt b)
{
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

static int sign64(int64_t v)
{
    return (v > 0) - (v < 0);
}

int refine_facing(const lgl_refine_work *w, const unsigned *t)
{
    const double *A = w->win + 4 * (size_t)t[0], *B = w->win + 4 * (size_t)t[1], *C = w->win + 4 * (size_t)t[2];
    if (A[2] == 0 || B[2] == 0 || C[2] == 0)
        return 0; /* not measurable */
    double area = (B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]);
    return (area > 0) - (area < 0);
}

void refine_note_side(lgl_refine_work *w, unsigned ei, unsigned from, int facing)
{
    refine_edge *e = &w->edges[ei];
    /* the side of the canonical edge a -> b the triangle lies on */
    int side = from == e->a ? facing : -facing;
    if (facing == 0 || (side > 0 ? e->left : e->right) != 0) {
        e->outline = true; /* degenerate, or a second triangle on one side */
        return;
    }
    if (side > 0)
        e->left = (signed char)facing;
    else
        e->right = (signed char)facing;
}

/* Inside the draw: one triangle on each side, facing the same way (with
 * culling on, a pair of opposite facings would show one of them only). */
static bool on_outline(const refine_edge *e)
{
    return e->outline || e->left == 0 || e->right == 0 || e->left != e->right;
}

typedef struct polyline {
    gpt q[MAX_OUTLINE_POINTS + 2]; /* a, the points in order of t, b */
    double u[MAX_OUTLINE_POINTS + 2];
    size_t n; /* vertices, ends included */
} polyline;

static bool build_polyline(const lgl_refine_work *w, const lgl_refine_params *p, const lgl_refine_mesh *m,
                           const refine_edge *e, polyline *pl)
{
    const double *A = w->win + 4 * (size_t)e->a, *B = w->win + 4 * (size_t)e->b;
    pl->q[0] = snap(A[0], A[1]);
    gpt b = snap(B[0], B[1]);
    pl->n = 1;
    for (size_t i = 0; i < e->npts; i++) {
        double o[3];
        if (!refine_project(p, m->data[LGL_REFINE_POS] + 4 * (size_t)w->sorted[e->first + i].vertex, o))
            return false;
        pl->q[pl->n++] = snap(o[0], o[1]);
    }
    pl->q[pl->n++] = b;
    double dx = (double)(b.x - pl->q[0].x), dy = (double)(b.y - pl->q[0].y), len2 = dx * dx + dy * dy;
    for (size_t i = 0; i < pl->n; i++)
        pl->u[i] = ((double)(pl->q[i].x - pl->q[0].x) * dx + (double)(pl->q[i].y - pl->q[0].y) * dy) / len2;
    return true;
}

/* The point to take off for pixel centre c (on the snapped edge's
 * stretch, near it): where a piece's edge next to c has c on another side
 * than the snapped edge, that piece's interior end nearest c, else -1. */
static long conflict_at(const polyline *pl, gpt c, double uc, double ulen)
{
    int want = sign64(cross(pl->q[0], pl->q[pl->n - 1], c));
    for (size_t s = 0; s + 1 < pl->n; s++) {
        /* the segments whose stretch holds c, widened by a grid step for
         * the snapping of their ends */
        double lo = fmin(pl->u[s], pl->u[s + 1]) - NEAR_LINE / ulen, hi = fmax(pl->u[s], pl->u[s + 1]) + NEAR_LINE / ulen;
        if (uc < lo || uc > hi)
            continue;
        if (sign64(cross(pl->q[s], pl->q[s + 1], c)) == want)
            continue;
        bool first_inner = s >= 1, second_inner = s + 2 < pl->n;
        if (first_inner && (!second_inner || fabs(uc - pl->u[s]) <= fabs(uc - pl->u[s + 1])))
            return (long)s - 1;
        if (second_inner)
            return (long)s;
    }
    return -1;
}

/* The first conflict along the edge (pixel centres within NEAR_LINE of the
 * snapped edge, strictly between its ends), or -1. */
static long first_conflict(const polyline *pl)
{
    gpt a = pl->q[0], b = pl->q[pl->n - 1];
    double dx = (double)(b.x - a.x), dy = (double)(b.y - a.y), ulen = sqrt(dx * dx + dy * dy);
    if (!(ulen > 0))
        return -1;
    bool xmajor = fabs(dx) >= fabs(dy);
    double from = xmajor ? fmin(a.x, b.x) : fmin(a.y, b.y), to = xmajor ? fmax(a.x, b.x) : fmax(a.y, b.y);
    for (double g = ceil(from / GRID) * GRID; g <= to; g += GRID) {
        /* the edge's other coordinate at this column (row), and the pixel
         * centre nearest it */
        double other = xmajor ? a.y + (g - a.x) * dy / dx : a.x + (g - a.y) * dx / dy;
        double near = floor(other / GRID + 0.5) * GRID;
        gpt c = xmajor ? (gpt){(int64_t)g, (int64_t)near} : (gpt){(int64_t)near, (int64_t)g};
        double dist = fabs((double)cross(a, b, c)) / ulen;
        if (dist > NEAR_LINE)
            continue;
        double uc = ((double)(c.x - a.x) * dx + (double)(c.y - a.y) * dy) / (ulen * ulen);
        if (!(uc > 0 && uc < 1))
            continue;
        long k = conflict_at(pl, c, uc, ulen);
        if (k >= 0)
            return k;
    }
    return -1;
}

static void take_off(lgl_refine_work *w, refine_edge *e, size_t k)
{
    for (size_t i = e->first + k; i + 1 < e->first + e->npts; i++)
        w->sorted[i] = w->sorted[i + 1];
    e->npts--;
}

void refine_keep_outline(lgl_refine_work *w, const lgl_refine_params *p, const lgl_refine_mesh *m)
{
    for (size_t i = 0; i < w->nedges; i++) {
        refine_edge *e = &w->edges[i];
        if (e->npts == 0 || !on_outline(e) || !isfinite(e->pixels))
            continue;
        polyline pl;
        while (e->npts > MAX_OUTLINE_POINTS)
            take_off(w, e, e->npts - 1); /* not reached: the cap and the samples stay far below */
        long k;
        while (e->npts > 0 && build_polyline(w, p, m, e, &pl) && (k = first_conflict(&pl)) >= 0)
            take_off(w, e, (size_t)k);
    }
}
