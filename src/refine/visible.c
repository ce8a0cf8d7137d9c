/* Triangles that reach no pixel.  Where the backend makes a fragment only
 * at a pixel centre a triangle covers (no multisampling, no polygon
 * smoothing), a triangle whose window box holds no pixel centre makes none,
 * whole or refined: most of the teapots' triangles are under a pixel.  Such
 * a triangle is not refined (no interior samples, no pieces, no parent
 * drawn for depth), and an edge only such triangles share is not split.
 * That leaves a T-junction only where it cannot show: a pixel centre near
 * the shared edge would lie in the unrefined triangle's box.  The box is
 * widened by a margin far above the backend's snapping (1/512 pixel) and
 * its float transform's rounding, so no pixel it could cover is missed. */
#include <math.h>

#include "refine_internal.h"

/* Pixels, and per pixel of distance from the origin (float rounding of
 * large window coordinates). */
#define BOX_MARGIN (1.0 / 64)
#define BOX_MARGIN_SCALE 1e-5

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

/* Whether [lo, hi] widened by the margin holds a pixel centre (k + 0.5). */
static bool span_holds_centre(double lo, double hi)
{
    double big = fabs(lo) > fabs(hi) ? fabs(lo) : fabs(hi);
    if (!(big < 1e8))
        return true; /* too far out to reason about: drawn */
    double margin = BOX_MARGIN + BOX_MARGIN_SCALE * big;
    return ceil_int(lo - 0.5 - margin) <= floor_int(hi - 0.5 + margin);
}

static bool box_holds_centre(const double *A, const double *B, const double *C)
{
    double x0 = A[0], x1 = A[0], y0 = A[1], y1 = A[1];
    const double *v[2] = {B, C};
    for (int k = 0; k < 2; k++) {
        x0 = v[k][0] < x0 ? v[k][0] : x0;
        x1 = v[k][0] > x1 ? v[k][0] : x1;
        y0 = v[k][1] < y0 ? v[k][1] : y0;
        y1 = v[k][1] > y1 ? v[k][1] : y1;
    }
    return span_holds_centre(x0, x1) && span_holds_centre(y0, y1);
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
        w->visible[t] = !p->centres_only || !measurable || box_holds_centre(A, B, C);
    }
    return true;
}
