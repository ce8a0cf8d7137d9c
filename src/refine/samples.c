/* Refinement at the pixel grid.  An edge or triangle a few pixels long
 * reaches the screen only as its colour at the pixel centres it covers
 * (the rasterizer samples there and nowhere else), and halving it down to
 * a floor of half a pixel still leaves a sample between the new points:
 * the teapots' lid knobs have sub-pixel edges whose highlight lies between
 * their ends, 73 levels off the per-pixel answer with no split allowed.
 * So below the sampling size the pixel centres themselves are tested too
 * (after the halving), and where one is off by more than the threshold,
 * every pixel centre of that edge or triangle becomes a vertex (a vertex
 * at one changes the interpolation at the others): their colour is then
 * the per-pixel colour exactly.
 *
 * A pixel centre within SAMPLE_MARGIN of an edge is the edge's: it goes on
 * the edge, from the edge's own two vertices (in canonical order) and
 * their window coordinates, so both triangles sharing the edge get the
 * same point.  The others, strictly inside a triangle, are its own, and
 * the triangle is then a fan about them (refine_fan_fill, fan.c). */
#include <math.h>
#include <stdlib.h>

#include "refine_internal.h"

enum { STAGE_CHUNK = 1024, SUSPECT_CHUNK = 256 };

bool refine_small(const lgl_refine_params *p, double pixels)
{
    return p->sample_pixels > 0 && pixels < p->sample_pixels;
}

static double length(double dx, double dy)
{
    return sqrt(dx * dx + dy * dy);
}

static const double *win_of(const lgl_refine_work *w, unsigned v)
{
    return w->win + 4 * (size_t)v;
}

/* The pixel-centre rows or columns [lo, hi] a span of window coordinates
 * (widened by the margin) can hold. */
static double min3(double a, double b, double c)
{
    double m = a < b ? a : b; /* finite here: fmin's care for NaN is a call */
    return m < c ? m : c;
}

static double max3(double a, double b, double c)
{
    double m = a > b ? a : b;
    return m > c ? m : c;
}

/* floor and ceil of window coordinates (finite, far inside the range of
 * int) without libm's calls: a tenth of the edge tests' time */
static int floor_int(double v)
{
    int i = (int)v;
    return i > v ? i - 1 : i;
}

static int ceil_int(double v)
{
    int i = (int)v;
    return i < v ? i + 1 : i;
}

static void centre_range(double a, double b, double c, int *lo, int *hi)
{
    *lo = floor_int(min3(a, b, c) - 0.5 - SAMPLE_MARGIN);
    *hi = ceil_int(max3(a, b, c) - 0.5 + SAMPLE_MARGIN);
}

/* The rows or columns whose pixel centre lies within the span widened by
 * the margin: none when *lo > *hi. */
static void tight_range(double a, double b, double c, int *lo, int *hi)
{
    *lo = ceil_int(min3(a, b, c) - 0.5 - SAMPLE_MARGIN);
    *hi = floor_int(max3(a, b, c) - 0.5 + SAMPLE_MARGIN);
}

/* Pixel centre (x, y) for edge e from A, direction (dx, dy) of length
 * len: appended to w->cand when it is within the margin of the edge and
 * not at its ends. */
static bool edge_candidate(lgl_refine_work *w, unsigned ei, const double *A, const double *B, double dx, double dy,
                           double len, int x, int y, size_t *n)
{
    double cx = x + 0.5 - A[0], cy = y + 0.5 - A[1];
    double along = (cx * dx + cy * dy) / len, off = fabs(cx * dy - cy * dx) / len;
    if (off >= SAMPLE_MARGIN || along < SAMPLE_MARGIN || along > len - SAMPLE_MARGIN)
        return true;
    double ts = along / len; /* in the window; in object space: */
    double t = ts / B[3] / ((1 - ts) / A[3] + ts / B[3]);
    if (!(t > 0 && t < 1))
        return true;
    if (!refine_grow((void **)&w->cand, &w->cand_cap, *n + 1, sizeof *w->cand))
        return false;
    w->cand[(*n)++] = (refine_sample){.owner = ei, .wt = {(float)(1 - t), (float)t, 0}, .t = t};
    return true;
}

enum { MAX_LINE_CELLS = 64 };

/* The pixel centres on edge e (index ei), appended to w->cand from n, in
 * rows from the lowest, each from the left.  Only the centre nearest the
 * line in each column (row, for a steep edge) can be within the margin, so
 * only those are tested: testing the whole box of every small edge was a
 * tenth of the refinement's time on the teapots. */
static bool edge_candidates(lgl_refine_work *w, const lgl_refine_params *p, unsigned ei, size_t *n)
{
    const refine_edge *e = &w->edges[ei];
    if (e->a == e->b || !refine_small(p, e->pixels))
        return true;
    const double *A = win_of(w, e->a), *B = win_of(w, e->b);
    double dx = B[0] - A[0], dy = B[1] - A[1], len = length(dx, dy);
    if (!(len > 2 * SAMPLE_MARGIN))
        return true;
    /* only centres within the margin of the edge's box can be within the
     * margin of the edge: most small edges' boxes hold none */
    int x0, x1, y0, y1;
    tight_range(A[0], B[0], B[0], &x0, &x1);
    tight_range(A[1], B[1], B[1], &y0, &y1);
    if (x0 > x1 || y0 > y1)
        return true;
    bool shallow = fabs(dx) >= fabs(dy);
    int lo = shallow ? x0 : y0, hi = shallow ? x1 : y1;
    if (hi - lo >= MAX_LINE_CELLS) { /* not reached below the sampling size: the whole box */
        for (int y = y0; y <= y1; y++)
            for (int x = x0; x <= x1; x++)
                if (!edge_candidate(w, ei, A, B, dx, dy, len, x, y, n))
                    return false;
        return true;
    }
    int cell[MAX_LINE_CELLS][2], nc = 0;
    double major = shallow ? fabs(dx) : fabs(dy), slope = shallow ? dy / dx : dx / dy;
    for (int g = lo; g <= hi; g++) {
        /* the line at this column's (row's) centre, and the nearest centre
         * across: the one whose distance along the other axis is under half
         * a pixel, farther than the margin from the line for any other */
        double c = g + 0.5 - (shallow ? A[0] : A[1]);
        double across = (shallow ? A[1] : A[0]) + c * slope - 0.5;
        int r = floor_int(across + 0.5);
        if (r < (shallow ? y0 : x0) || r > (shallow ? y1 : x1))
            continue;
        /* its distance from the line, with slack for rounding: the exact
         * test follows for the few this near */
        if (fabs(r - across) * major > SAMPLE_MARGIN * len * (1 + 1e-6) + 1e-9)
            continue;
        int k = nc++;
        cell[k][0] = shallow ? g : r;
        cell[k][1] = shallow ? r : g;
        /* rows from the lowest, then columns: insertion by (y, x) */
        while (k > 0 && (cell[k - 1][1] > cell[k][1] || (cell[k - 1][1] == cell[k][1] && cell[k - 1][0] > cell[k][0]))) {
            int tx = cell[k][0], ty = cell[k][1];
            cell[k][0] = cell[k - 1][0], cell[k][1] = cell[k - 1][1];
            cell[k - 1][0] = tx, cell[k - 1][1] = ty;
            k--;
        }
    }
    for (int k = 0; k < nc; k++)
        if (!edge_candidate(w, ei, A, B, dx, dy, len, cell[k][0], cell[k][1], n))
            return false;
    return true;
}

/* Light candidates [0, n) on the stage: w->cand's weights over the
 * vertices `owner_vertices` gives for each. */
typedef void (*owner_vertices_fn)(const lgl_refine_work *w, const void *ctx, unsigned owner, size_t *v);

static bool stage_candidates(lgl_refine_work *w, const lgl_plan *plan, const lgl_refine_mesh *m, size_t from,
                             size_t n, int nc, owner_vertices_fn fn, const void *ctx)
{
    lgl_refine_mesh *st = &w->stage;
    st->nverts = 0;
    if (!lgl_refine_reserve(st, n))
        return false;
    for (size_t i = 0; i < n; i++) {
        size_t v[3];
        fn(w, ctx, w->cand[from + i].owner, v);
        lgl_refine_interpolate_lit(st, st->nverts++, m, v, w->cand[from + i].wt, nc);
    }
    refine_light(w, plan, st, 0, n);
    return true;
}

static void edge_vertices(const lgl_refine_work *w, const void *ctx, unsigned owner, size_t *v)
{
    (void)ctx;
    v[0] = w->edges[owner].a;
    v[1] = w->edges[owner].b;
}

static void triangle_vertices(const lgl_refine_work *w, const void *ctx, unsigned owner, size_t *v)
{
    (void)w;
    const unsigned *tris = ctx;
    for (int k = 0; k < 3; k++)
        v[k] = tris[3 * (size_t)owner + (size_t)k];
}

/* How the candidates of one kind are kept: their owner's vertices, and
 * what a kept one records. */
typedef struct sample_kind {
    int nc;
    owner_vertices_fn vertices;
    const void *ctx;
    /* an owner refined already (a triangle with points on its sides) */
    bool (*refined)(const lgl_refine_work *w, unsigned owner);
    bool (*record)(lgl_refine_work *w, const refine_sample *c, unsigned vertex);
} sample_kind;

/* Candidates [i, j) of one owner, lit on the stage: all kept when one is
 * off by more than the threshold (or the owner is refined anyway), since
 * a vertex at one pixel centre changes the interpolation at the others;
 * so they are made exact too.  Within *budget. */
static bool keep_group(lgl_refine_work *w, const lgl_refine_params *p, lgl_refine_mesh *m, size_t i, size_t j,
                       const sample_kind *k, size_t *budget)
{
    const refine_sample *c = &w->cand[i];
    size_t v[3];
    k->vertices(w, k->ctx, c->owner, v);
    unsigned vi[3] = {(unsigned)v[0], (unsigned)v[1], k->nc == 3 ? (unsigned)v[2] : 0};
    bool off = k->refined && k->refined(w, c->owner);
    for (size_t s = i; s < j && !off; s++)
        off = refine_error(&w->stage, s, m, vi, w->cand[s].wt, k->nc) > lgl_refine_threshold(p);
    if (!off || j - i > *budget)
        return true;
    for (size_t s = i; s < j; s++) {
        if (!refine_append(m, &w->stage, s))
            return false;
        if (m->nchannels > 3)
            refine_interpolate_rest(m, m->nverts - 1, v, w->cand[s].wt, k->nc);
        if (!k->record(w, &w->cand[s], (unsigned)(m->nverts - 1)))
            return false;
    }
    *budget -= j - i;
    return true;
}

static bool keep_groups(lgl_refine_work *w, const lgl_refine_params *p, lgl_refine_mesh *m, size_t n,
                        const sample_kind *k, size_t *budget)
{
    for (size_t i = 0, j; i < n; i = j) {
        for (j = i + 1; j < n && w->cand[j].owner == w->cand[i].owner; j++)
            ;
        if (!keep_group(w, p, m, i, j, k, budget))
            return false;
    }
    return true;
}

static bool record_edge_point(lgl_refine_work *w, const refine_sample *c, unsigned vertex)
{
    if (!refine_grow((void **)&w->pts, &w->pts_cap, w->npts + 1, sizeof *w->pts))
        return false;
    w->pts[w->npts++] = (refine_point){.t = c->t, .vertex = vertex, .edge = c->owner};
    return true;
}

bool refine_sample_edges(lgl_refine_work *w, const lgl_plan *plan, const lgl_refine_params *p, lgl_refine_mesh *m,
                         size_t *budget)
{
    if (p->sample_pixels <= 0)
        return true;
    const sample_kind kind = {.nc = 2, .vertices = edge_vertices, .record = record_edge_point};
    for (size_t e0 = 0; e0 < w->nedges && *budget > 0;) {
        size_t n = 0;
        for (; e0 < w->nedges && n < STAGE_CHUNK; e0++)
            if (!edge_candidates(w, p, (unsigned)e0, &n))
                return false;
        if (!stage_candidates(w, plan, m, 0, n, 2, edge_vertices, NULL) || !keep_groups(w, p, m, n, &kind, budget))
            return false;
    }
    return true;
}

static double largest_side(const lgl_refine_work *w, size_t t)
{
    double px = 0;
    for (int k = 0; k < 3; k++) {
        double e = w->edges[w->tri_edge[3 * t + (size_t)k]].pixels;
        px = e > px ? e : px; /* no NaN: unmeasurable edges are +Inf */
    }
    return px;
}

/* The pixel centres strictly inside small triangle t (farther than the
 * margin from each side), appended to w->cand from n. */
static bool small_triangle(const lgl_refine_work *w, const lgl_refine_params *p, const unsigned *c, size_t t)
{
    return c[0] != c[1] && c[1] != c[2] && c[2] != c[0] && refine_small(p, largest_side(w, t));
}

static bool triangle_candidates(lgl_refine_work *w, const unsigned *c, size_t t, size_t *n)
{
    const double *A = win_of(w, c[0]), *B = win_of(w, c[1]), *C = win_of(w, c[2]);
    double d = (B[0] - A[0]) * (C[1] - A[1]) - (C[0] - A[0]) * (B[1] - A[1]);
    if (!(fabs(d) > 1e-12))
        return true;
    double side[3] = {length(C[0] - B[0], C[1] - B[1]), length(C[0] - A[0], C[1] - A[1]),
                      length(B[0] - A[0], B[1] - A[1])}; /* opposite corner k */
    int x0, x1, y0, y1;
    centre_range(A[0], B[0], C[0], &x0, &x1);
    centre_range(A[1], B[1], C[1], &y0, &y1);
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++) {
            double px = x + 0.5 - A[0], py = y + 0.5 - A[1];
            double l[3];
            l[1] = (px * (C[1] - A[1]) - (C[0] - A[0]) * py) / d;
            l[2] = ((B[0] - A[0]) * py - px * (B[1] - A[1])) / d;
            l[0] = 1 - l[1] - l[2];
            bool inside = true;
            for (int k = 0; k < 3; k++) /* l[k] |d| / side[k]: the distance to side k */
                inside = inside && l[k] * fabs(d) >= SAMPLE_MARGIN * side[k];
            if (!inside)
                continue;
            double q[3], sum = 0;
            const double *win[3] = {A, B, C};
            for (int k = 0; k < 3; k++)
                sum += q[k] = l[k] / win[k][3];
            if (!refine_grow((void **)&w->cand, &w->cand_cap, *n + 1, sizeof *w->cand))
                return false;
            w->cand[(*n)++] = (refine_sample){
                .owner = (unsigned)t, .wt = {(float)(q[0] / sum), (float)(q[1] / sum), (float)(q[2] / sum)}};
        }
    return true;
}

/* Whether small triangle t can hold a pixel centre farther than the margin
 * from its sides (triangle_candidates' test, with a little slack so that
 * it never says no where that finds one): most of the teapots' small
 * triangles are under a pixel and hold none, and their centre samples
 * were half the cost of the pixel-centre tests. */
static bool holds_a_centre(const lgl_refine_work *w, const unsigned *c)
{
    const double *A = win_of(w, c[0]), *B = win_of(w, c[1]), *C = win_of(w, c[2]);
    int x0, x1, y0, y1;
    tight_range(A[0], B[0], C[0], &x0, &x1);
    tight_range(A[1], B[1], C[1], &y0, &y1);
    if (x0 > x1 || y0 > y1)
        return false;
    double d = (B[0] - A[0]) * (C[1] - A[1]) - (C[0] - A[0]) * (B[1] - A[1]);
    if (!(fabs(d) > 1e-12))
        return false;
    double sgn = d > 0 ? 1 : -1, slack = 1e-6;
    double side[3] = {length(C[0] - B[0], C[1] - B[1]), length(C[0] - A[0], C[1] - A[1]),
                      length(B[0] - A[0], B[1] - A[1])};
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++) {
            double px = x + 0.5 - A[0], py = y + 0.5 - A[1];
            double e1 = px * (C[1] - A[1]) - (C[0] - A[0]) * py, e2 = (B[0] - A[0]) * py - px * (B[1] - A[1]);
            double e[3] = {d - e1 - e2, e1, e2}; /* l[k] d */
            bool inside = true;
            for (int k = 0; k < 3; k++)
                inside = inside && e[k] * sgn >= (SAMPLE_MARGIN - slack) * side[k];
            if (inside)
                return true;
        }
    return false;
}

static bool sides_split(const lgl_refine_work *w, unsigned t)
{
    for (int k = 0; k < 3; k++)
        if (w->edges[w->tri_edge[3 * (size_t)t + (size_t)k]].npts)
            return true;
    return false;
}

static bool record_inner_point(lgl_refine_work *w, const refine_sample *c, unsigned vertex)
{
    if (!refine_grow((void **)&w->inner, &w->inner_cap, w->ninner + 1, sizeof *w->inner))
        return false;
    w->inner[w->ninner++] = (refine_inner){.tri = c->owner, .vertex = vertex};
    w->level[c->owner] = 0;
    return true;
}

/* Which of triangles [t0, t0 + n) are worth their pixel centres: those
 * with points on their sides, and those whose centre is off by more than a
 * quarter of the threshold (a quadratic error that vanishes at the corners
 * is about half its largest there; the lower trigger leaves room for a
 * highlight off the centre).  One sample a triangle instead of every
 * pixel centre: the teapots' frame went 1.8x -> 2.5x of vertex shading
 * with all of them tested. */
static bool suspects(lgl_refine_work *w, const lgl_plan *plan, const lgl_refine_params *p, lgl_refine_mesh *m,
                     const unsigned *tris, size_t t0, size_t n, bool *out)
{
    bool skip[SUSPECT_CHUNK];
    static const float centre[3] = {1.0f / 3, 1.0f / 3, 1.0f / 3};
    lgl_refine_mesh *st = &w->stage;
    st->nverts = 0;
    if (!lgl_refine_reserve(st, n))
        return false;
    for (size_t i = 0; i < n; i++) {
        size_t t = t0 + i;
        out[i] = false;
        if (!w->visible[t] || !small_triangle(w, p, tris + 3 * t, t) || !holds_a_centre(w, tris + 3 * t)) {
            skip[i] = true;
            continue;
        }
        skip[i] = false;
        if (sides_split(w, (unsigned)t)) {
            out[i] = true;
            continue;
        }
        size_t c[3] = {tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]};
        lgl_refine_interpolate_lit(st, st->nverts++, m, c, centre, 3);
    }
    refine_light(w, plan, st, 0, st->nverts);
    for (size_t i = 0, s = 0; i < n; i++) {
        size_t t = t0 + i;
        if (out[i] || skip[i])
            continue;
        out[i] = refine_error(st, s++, m, tris + 3 * t, centre, 3) > lgl_refine_threshold(p) / 4;
    }
    return true;
}

bool refine_sample_interiors(lgl_refine_work *w, const lgl_plan *plan, const lgl_refine_params *p,
                             lgl_refine_mesh *m, const unsigned *tris, size_t ntris, size_t budget, size_t *used)
{
    *used = 0;
    w->ninner = 0;
    if (p->sample_pixels <= 0)
        return true;
    const sample_kind kind = {
        .nc = 3, .vertices = triangle_vertices, .ctx = tris, .refined = sides_split, .record = record_inner_point};
    size_t left = budget;
    bool suspect[SUSPECT_CHUNK];
    for (size_t t0 = 0; t0 < ntris && left > 0; t0 += SUSPECT_CHUNK) {
        size_t count = ntris - t0 < SUSPECT_CHUNK ? ntris - t0 : SUSPECT_CHUNK, n = 0;
        if (!suspects(w, plan, p, m, tris, t0, count, suspect))
            return false;
        for (size_t i = 0; i < count; i++)
            if (suspect[i] && !triangle_candidates(w, tris + 3 * (t0 + i), t0 + i, &n))
                return false;
        if (!stage_candidates(w, plan, m, 0, n, 3, triangle_vertices, tris) || !keep_groups(w, p, m, n, &kind, &left))
            return false;
    }
    *used = budget - left;
    return true;
}
