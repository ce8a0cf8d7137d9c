/* A triangle filled about its own pixel-centre points (samples.c keeps
 * them): a fan from the first point to the triangle's boundary (its
 * corners and its sides' points, so the edges' split is matched), each
 * other point inserted into the piece that holds it, or onto the inner
 * side it lies on. */
#include <math.h>

#include "refine_internal.h"

enum { MAX_FAN = 256 };

static double length(double dx, double dy)
{
    return sqrt(dx * dx + dy * dy);
}

typedef struct fan_point {
    unsigned v;
    double x, y;
} fan_point;

typedef struct fan {
    fan_point tri[MAX_FAN][3];
    int n;
} fan;

static double orient(const fan_point *a, const fan_point *b, const fan_point *c)
{
    return (b->x - a->x) * (c->y - a->y) - (c->x - a->x) * (b->y - a->y);
}

static bool fan_push(fan *f, fan_point a, fan_point b, fan_point c)
{
    if (f->n == MAX_FAN)
        return false;
    f->tri[f->n][0] = a, f->tri[f->n][1] = b, f->tri[f->n][2] = c;
    f->n++;
    return true;
}

/* The distances of q from piece t's three sides, positive inside. */
static void side_distances(const fan_point *t, const fan_point *q, double sign, double *d)
{
    for (int k = 0; k < 3; k++) {
        const fan_point *a = &t[k], *b = &t[(k + 1) % 3];
        double len = length(b->x - a->x, b->y - a->y);
        d[k] = len > 0 ? sign * orient(a, b, q) / len : -1;
    }
}

/* The piece other than `not` with side b -> a; -1 when none. */
static int piece_across(const fan *f, int not, unsigned a, unsigned b, int *side)
{
    for (int i = 0; i < f->n; i++)
        for (int k = 0; k < 3 && i != not; k++)
            if (f->tri[i][k].v == b && f->tri[i][(k + 1) % 3].v == a) {
                *side = k;
                return i;
            }
    return -1;
}

/* Piece i's side k split at q: (a, b, c) becomes (a, q, c) and (q, b, c). */
static void split_side(fan *f, int i, int k, fan_point q)
{
    fan_point a = f->tri[i][k], b = f->tri[i][(k + 1) % 3], c = f->tri[i][(k + 2) % 3];
    f->tri[i][0] = a, f->tri[i][1] = q, f->tri[i][2] = c;
    fan_push(f, q, b, c);
}

/* q into the piece holding it farther than the margin from each side, as
 * three pieces of the same winding; or, when it is that near one inner
 * side only (pixel centres in a row with the fan's centre), onto that
 * side, splitting the two pieces along it.  False when neither applies
 * (near a vertex, or no room): the point is then left out. */
static bool fan_insert(fan *f, fan_point q, double sign)
{
    if (f->n + 2 > MAX_FAN)
        return false;
    for (int i = 0; i < f->n; i++) {
        double d[3];
        side_distances(f->tri[i], &q, sign, d);
        if (d[0] >= SAMPLE_MARGIN && d[1] >= SAMPLE_MARGIN && d[2] >= SAMPLE_MARGIN) {
            fan_point *t = f->tri[i];
            fan_point a = t[0], b = t[1], c = t[2];
            t[2] = q;
            fan_push(f, b, c, q);
            fan_push(f, c, a, q);
            return true;
        }
    }
    for (int i = 0; i < f->n; i++) {
        double d[3];
        side_distances(f->tri[i], &q, sign, d);
        int near = -1, count = 0;
        for (int k = 0; k < 3; k++) {
            if (d[k] < -SAMPLE_MARGIN)
                count = 9;
            else if (d[k] < SAMPLE_MARGIN)
                near = k, count++;
        }
        if (count != 1)
            continue;
        int k2, j = piece_across(f, i, f->tri[i][near].v, f->tri[i][(near + 1) % 3].v, &k2);
        if (j < 0) /* a side of the parent: interior points are not that near one */
            return false;
        split_side(f, i, near, q);
        split_side(f, j, k2, q);
        return true;
    }
    return false;
}

static fan_point fan_point_of(const lgl_refine_params *p, const lgl_refine_mesh *m, unsigned v)
{
    double o[3];
    refine_project(p, m->data[LGL_REFINE_POS] + 4 * (size_t)v, o);
    return (fan_point){.v = v, .x = o[0], .y = o[1]};
}

/* The boundary of triangle t in its own order: each corner, then its
 * side's points from that corner on. */
static int boundary(const lgl_refine_work *w, const lgl_refine_params *p, const lgl_refine_mesh *m,
                    const unsigned *corner, size_t t, fan_point *out, int room)
{
    int n = 0;
    for (int side = 0; side < 3; side++) {
        const refine_edge *e = &w->edges[w->tri_edge[3 * t + (size_t)side]];
        bool forward = e->a == corner[side];
        if (n + 1 + (int)e->npts > room)
            return -1;
        out[n++] = fan_point_of(p, m, corner[side]);
        for (size_t i = 0; i < e->npts; i++)
            out[n++] = fan_point_of(p, m, w->sorted[e->first + (forward ? i : e->npts - 1 - i)].vertex);
    }
    return n;
}

bool refine_fan_fill(lgl_refine_work *w, const lgl_refine_params *p, lgl_refine_mesh *m, const unsigned *corner,
                     size_t t)
{
    static _Thread_local fan f;
    fan_point ring[MAX_FAN];
    int nb = boundary(w, p, m, corner, t, ring, MAX_FAN);
    /* the triangle's interior points: contiguous in w->inner, found by
     * bisection (they were kept in triangle order) */
    size_t lo = 0, hi = w->ninner;
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        if (w->inner[mid].tri < t)
            lo = mid + 1;
        else
            hi = mid;
    }
    if (nb < 3 || lo == w->ninner || w->inner[lo].tri != t) /* not made so (level 0 has both) */
        return refine_push_triangle(&m->pieces, corner[0], corner[1], corner[2]);
    fan_point c0 = fan_point_of(p, m, corner[0]), c1 = fan_point_of(p, m, corner[1]),
              c2 = fan_point_of(p, m, corner[2]);
    double sign = orient(&c0, &c1, &c2) > 0 ? 1 : -1;
    fan_point centre = fan_point_of(p, m, w->inner[lo].vertex);
    f.n = 0;
    for (int i = 0; i < nb; i++)
        fan_push(&f, centre, ring[i], ring[(i + 1) % nb]);
    for (size_t i = lo + 1; i < w->ninner && w->inner[i].tri == t; i++)
        fan_insert(&f, fan_point_of(p, m, w->inner[i].vertex), sign); /* a point no piece holds stays unused */
    for (int i = 0; i < f.n; i++) {
        const fan_point *q = f.tri[i];
        if (orient(&q[0], &q[1], &q[2]) == 0)
            continue;
        if (!refine_push_triangle(&m->pieces, q[0].v, q[1].v, q[2].v))
            return false;
    }
    return true;
}
