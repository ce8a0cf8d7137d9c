/* Private to src/refine. */
#ifndef LITGL_REFINE_INTERNAL_H
#define LITGL_REFINE_INTERNAL_H

#include <stdint.h>

#include "refine.h"

/* An edge of the draw, its vertices in canonical order (a before b by their
 * data), and the points it is split at: pts[first .. first + npts), sorted
 * by t (measured from a). */
typedef struct refine_edge {
    unsigned a, b;
    size_t first, npts;
    double pixels; /* projected length; +Inf when not measurable */
    /* outline.c: the facing (+1, -1) of the triangle left and right of
     * a -> b in the window, 0 none; outline when that cannot say */
    signed char left, right;
    bool outline;
    unsigned slot; /* its slot in the edge hash, cleared after use */
} refine_edge;

typedef struct refine_point {
    double t;
    unsigned vertex;
    unsigned edge;
} refine_point;

/* A piece of an edge still being examined. */
typedef struct refine_segment {
    unsigned edge, v0, v1;
    double t0, t1;
} refine_segment;

/* Pixels: a pixel centre nearer an edge than this is on it (the
 * rasterizer's snapping and float rounding could otherwise put it on
 * either side of a piece's edge); an end this near is its vertex
 * (samples.c, fan.c). */
#define SAMPLE_MARGIN (1.0 / 64)

/* A pixel centre a small edge or triangle covers (samples.c): its owner
 * (edge or triangle), its weights over the owner's vertices (object
 * space, so perspective-correct) and, for an edge, the parameter from a. */
typedef struct refine_sample {
    unsigned owner;
    float wt[3];
    double t;
} refine_sample;

/* A pixel centre kept inside triangle tri, as vertex `vertex`. */
typedef struct refine_inner {
    size_t tri;
    unsigned vertex;
} refine_inner;

struct lgl_refine_work {
    uint64_t *keys; /* edge hash: (lo << 32 | hi) + 1, 0 empty; all empty between draws */
    unsigned *slot_edge;
    size_t slots;
    refine_edge *edges;
    size_t nedges, edge_cap;
    unsigned *tri_edge; /* 3 per triangle: edges of sides ab, bc, ca */
    size_t tri_edge_cap;
    refine_point *pts, *sorted;
    size_t npts, pts_cap, sorted_cap;
    refine_segment *seg, *next;
    size_t seg_cap, next_cap;
    double *win; /* 4 per vertex: window x, y, valid, clip w */
    size_t win_cap;
    int *level; /* per triangle: the inner level */
    size_t level_cap;
    bool *split; /* per triangle: a side has points (fill.c) */
    size_t split_cap;
    bool *visible; /* per triangle: can reach a pixel (visible.c) */
    size_t visible_cap;
    refine_sample *cand; /* pixel-centre candidates (samples.c) */
    size_t cand_cap;
    refine_inner *inner; /* kept interior pixel-centre points, by triangle */
    size_t ninner, inner_cap;
    lgl_refine_mesh stage; /* candidate vertices, lit before they are kept */
    lgl_plan *own_plan;    /* the plan with a vertex's own material (refine.c) */
    float *soa;            /* lighting staging */
};

/* What a sample may miss by before its piece is split: half the
 * tolerance.  A sample sees a piece's error where it is about largest,
 * while the image has errors everywhere in between and adds its own 8-bit
 * rounding; at the full tolerance the sphere-8 image's mean error was 0.76
 * levels for tolerance 2, at half of it 0.31 (conformance oracle). */
static inline double lgl_refine_threshold(const lgl_refine_params *p)
{
    return p->tolerance * 0.5;
}

/* lgl_refine_interpolate of the channels lighting reads only (position,
 * normal, colour): for samples, which are kept only if they are needed. */
void lgl_refine_interpolate_lit(lgl_refine_mesh *dst, size_t at, const lgl_refine_mesh *src, const size_t *corners,
                                const float *weights, int nc);

/* The other channels (texture coordinates, fog) of vertex `at` of m, whose
 * lit channels came from the stage with the same corners and weights. */
void refine_interpolate_rest(lgl_refine_mesh *m, size_t at, const size_t *corners, const float *weights, int nc);

/* Light vertices [from, from + n) of m through plan into m->lit. */
void refine_light(lgl_refine_work *w, const lgl_plan *plan, lgl_refine_mesh *m, size_t from, size_t n);
/* The largest difference, in 8-bit levels, between the lit colour of
 * vertex s of stage and the weighted sum of the lit colours of vertices
 * v[0..nc) of m. */
double refine_error(const lgl_refine_mesh *stage, size_t s, const lgl_refine_mesh *m, const unsigned *v,
                    const float *weights, int nc);
bool refine_push_triangle(lgl_refine_tris *l, unsigned a, unsigned b, unsigned c);
/* Copy vertex s of src (channels and lit colours) to the end of dst. */
bool refine_append(lgl_refine_mesh *dst, const lgl_refine_mesh *src, size_t s);
bool refine_grow(void **p, size_t *cap, size_t need, size_t size);

/* Window x, y and clip w of object-space position v (4 floats); false
 * when it is not in front of the eye or not finite. */
bool refine_project(const lgl_refine_params *p, const float *v, double out[3]);

/* Below the sampling size (samples.c): the pixel centres an edge passes
 * through, and those inside a triangle, where the lit colour is off. */
bool refine_small(const lgl_refine_params *p, double pixels);
bool refine_sample_edges(lgl_refine_work *w, const lgl_plan *plan, const lgl_refine_params *p, lgl_refine_mesh *m,
                         size_t *budget);
/* Marks the triangles given interior points with level 0; returns false
 * when out of memory, the points added in *used. */
bool refine_sample_interiors(lgl_refine_work *w, const lgl_plan *plan, const lgl_refine_params *p,
                             lgl_refine_mesh *m, const unsigned *tris, size_t ntris, size_t budget, size_t *used);
/* Triangle t (level 0) as a fan about its first interior point, the others
 * inserted in the piece holding them; its edges' points on its boundary
 * (fan.c). */
bool refine_fan_fill(lgl_refine_work *w, const lgl_refine_params *p, lgl_refine_mesh *m, const unsigned *corner,
                     size_t t);

/* Which triangles can make a fragment (visible.c): w->visible[t], from
 * w->win; all of them unless p->centres_only.  False when out of memory. */
bool refine_mark_visible(lgl_refine_work *w, const lgl_refine_params *p, const unsigned *tris, size_t ntris);

/* The outline (outline.c): a triangle's facing in the window (+1
 * counter-clockwise, -1, 0 degenerate or not measurable), from w->win;
 * its side from vertex `from` noted on edge ei; then, once each edge's
 * points are sorted, the points of outline edges that would move a pixel
 * centre across the snapped edge taken off it. */
int refine_facing(const lgl_refine_work *w, const unsigned *t);
void refine_note_side(lgl_refine_work *w, unsigned ei, unsigned from, int facing);
void refine_keep_outline(lgl_refine_work *w, const lgl_refine_params *p, const lgl_refine_mesh *m);

/* The interiors (fill.c): choose each triangle's inner level within the
 * budget left, then write the triangles of every one; false when out of
 * memory. */
bool refine_fill(lgl_refine_work *w, const lgl_plan *plan, const lgl_refine_params *p, lgl_refine_mesh *m,
                 const unsigned *tris, size_t ntris, size_t budget);

#endif
