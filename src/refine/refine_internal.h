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

struct lgl_refine_work {
    uint64_t *keys; /* edge hash: (lo << 32 | hi) + 1, 0 empty */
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
    double *win; /* 3 per vertex: window x, y, valid */
    size_t win_cap;
    int *level; /* per triangle: the inner level */
    size_t level_cap;
    lgl_refine_mesh stage; /* candidate vertices, lit before they are kept */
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

/* Light vertices [from, from + n) of m through plan into m->lit. */
void refine_light(lgl_refine_work *w, const lgl_plan *plan, lgl_refine_mesh *m, size_t from, size_t n);
/* The largest difference, in 8-bit levels, between the lit colour of
 * vertex s of stage and the weighted sum of the lit colours of vertices
 * v[0..nc) of m. */
double refine_error(const lgl_refine_mesh *stage, size_t s, const lgl_refine_mesh *m, const unsigned *v,
                    const float *weights, int nc);
bool refine_push_triangle(lgl_refine_mesh *m, unsigned a, unsigned b, unsigned c);
/* Copy vertex s of src (channels and lit colours) to the end of dst. */
bool refine_append(lgl_refine_mesh *dst, const lgl_refine_mesh *src, size_t s);
bool refine_grow(void **p, size_t *cap, size_t need, size_t size);

/* The interiors (fill.c): choose each triangle's inner level within the
 * budget left, then write the triangles of every one; false when out of
 * memory. */
bool refine_fill(lgl_refine_work *w, const lgl_plan *plan, const lgl_refine_params *p, lgl_refine_mesh *m,
                 const unsigned *tris, size_t ntris, size_t budget);

#endif
