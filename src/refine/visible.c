/* Triangles that reach no pixel.  Where the backend makes a fragment only
 * at a pixel centre a triangle covers (no multisampling, no polygon
 * smoothing), a triangle with no pixel centre in it or near it makes none,
 * whole or refined: most of the teapots' triangles are under a pixel.  Such
 * a triangle is not refined (no interior samples, no pieces, no parent
 * drawn for depth), and an edge only such triangles share is not split.
 * That leaves a T-junction only where it cannot show: a pixel centre near
 * the shared edge would be near the unrefined triangle.  "Near" is within
 * a margin far above the backend's snapping (1/512 pixel: every point of
 * the snapped triangle is that close to the exact one) and its float
 * transform's rounding, so no pixel it could cover is missed. */
#include <math.h>

#include "refine_internal.h"

/* Pixels, and per pixel of distance from the origin (float rounding of
 * large window coordinates). */
#define BOX_MARGIN (1.0 / 64)
#define BOX_MARGIN_SCALE 1e-5

enum { MAX_BOX_CENTRES = 16 };

static int ceil_int(double v)
{
    int i = (int)v;
    return i < v ? i + 1 : i;
}

static int floor_int(double v)
{
    int i = (int)v;
    return i > v ? i - 1 : i;
}

static double margin_at(double lo, double hi)
{
    double big = fabs(lo) > fabs(hi) ? fabs(lo) : fabs(hi);
    return BOX_MARGIN + BOX_MARGIN_SCALE * big;
}

/* The pixel-centre columns (rows) k, centre k + 0.5, within the margin of
 * [lo, hi]: none when *k0 > *k1. */
static void centres_in(double lo, double hi, double margin, int *k0, int *k1)
{
    *k0 = ceil_int(lo - 0.5 - margin);
    *k1 = floor_int(hi - 0.5 + margin);
}

/* Whether pixel centre (x, y) is within `margin` of triangle A B C (its
 * signed area d): no farther than that outside any side. */
static bool near_triangle(const double *A, const double *B, const double *C, double d, double margin, double x,
                          double y)
{
    const double *v[3] = {A, B, C};
    double s = d > 0 ? 1 : -1;
    for (int k = 0; k < 3; k++) {
        const double *a = v[k], *b = v[(k + 1) % 3];
        double ex = b[0] - a[0], ey = b[1] - a[1];
        double side = s * (ex * (y - a[1]) - ey * (x - a[0])); /* distance times the side's length */
        if (side < 0 && side * side > margin * margin * (ex * ex + ey * ey))
            return false;
    }
    return true;
}

/* Whether triangle A B C can cover a pixel centre: one within the margin
 * of it.  Its box is tested first; a box with many centres is a triangle
 * larger than those this is for, and taken as covering one. */
static bool holds_centre(const double *A, const double *B, const double *C)
{
    double x0 = A[0], x1 = A[0], y0 = A[1], y1 = A[1];
    const double *v[2] = {B, C};
    for (int k = 0; k < 2; k++) {
        x0 = v[k][0] < x0 ? v[k][0] : x0;
        x1 = v[k][0] > x1 ? v[k][0] : x1;
        y0 = v[k][1] < y0 ? v[k][1] : y0;
        y1 = v[k][1] > y1 ? v[k][1] : y1;
    }
    if (!(x1 - x0 < 1e8 && y1 - y0 < 1e8 && fabs(x0) + fabs(x1) + fabs(y0) + fabs(y1) < 1e8))
        return true; /* too far out to reason about: drawn */
    double mx = margin_at(x0, x1), my = margin_at(y0, y1), margin = mx > my ? mx : my;
    int i0, i1, j0, j1;
    centres_in(x0, x1, margin, &i0, &i1);
    centres_in(y0, y1, margin, &j0, &j1);
    if (i0 > i1 || j0 > j1)
        return false;
    if ((i1 - i0 + 1) * (j1 - j0 + 1) > MAX_BOX_CENTRES)
        return true;
    double d = (B[0] - A[0]) * (C[1] - A[1]) - (C[0] - A[0]) * (B[1] - A[1]);
    if (d == 0)
        return true; /* a line: snapping may give it area, so its box decides */
    for (int j = j0; j <= j1; j++)
        for (int i = i0; i <= i1; i++)
            if (near_triangle(A, B, C, d, margin, i + 0.5, j + 0.5))
                return true;
    return false;
}

bool refine_mark_visible(lgl_refine_work *w, const lgl_refine_params *p, const unsigned *tris, size_t ntris)
{
    if (!refine_grow((void **)&w->visible, &w->visible_cap, ntris + 1, sizeof *w->visible))
        return false;
    for (size_t t = 0; t < ntris; t++) {
        const double *A = w->win + 4 * (size_t)tris[3 * t], *B = w->win + 4 * (size_t)tris[3 * t + 1],
                     *C = w->win + 4 * (size_t)tris[3 * t + 2];
        /* through or behind the eye: the box says nothing */
        bool measurable = A[2] != 0 && B[2] != 0 && C[2] != 0;
        w->visible[t] = !p->centres_only || !measurable || holds_centre(A, B, C);
    }
    return true;
}
