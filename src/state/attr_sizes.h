/* The sizes Mesa 22.3.6's immediate-mode vertex keeps per attribute, for
 * the current values that depend on them (tests/fuzz/test_attrib_forms.c).
 *
 * Mesa's vertex holds each attribute at a size (the largest given since
 * the vertex was last reset) and remembers the size last given.  A call
 * with more values than the size held grows it; one with fewer than the
 * last fills the rest with 0, 0, 1; one between the two fills nothing, so
 * glColor4f, glColor3f, glColor4f(alpha .3), glColor3f leaves alpha .3
 * where GL says 1.  The vertex is reset (every size 0) by a state command
 * that flushes it, by glBegin while it holds no position, and by a new
 * attribute outside glBegin after more than 8 vertices.  litgl follows
 * this for the colour and the texture coordinates it keeps (they light
 * the vertices of lit blocks); it resets on more commands than Mesa does
 * (any state command and query), which only gives GL's values where
 * Mesa's vertex would have kept its sizes. */
#ifndef LITGL_ATTR_SIZES_H
#define LITGL_ATTR_SIZES_H

#include <stdbool.h>

enum {
    LGL_SZ_COLOR = 0,
    LGL_SZ_TEX0 = 1, /* + unit, 8 units */
    LGL_SZ_NORMAL = 9,
    LGL_SZ_OTHER = 10, /* secondary colour, fog, edge flag, materials: first uses only */
    LGL_SZ_COUNT = 10 + 24
};

typedef struct lgl_attr_sizes {
    bool valid;                         /* false: reset, every size 0 */
    bool position;                      /* the vertex holds a position */
    unsigned vertices;                  /* vertices since the last flush or growth */
    unsigned char size[LGL_SZ_COUNT];   /* held */
    unsigned char active[LGL_SZ_COUNT]; /* last given */
} lgl_attr_sizes;

/* A state command flushed Mesa's vertex. */
static inline void lgl_sizes_flush(lgl_attr_sizes *z) { z->valid = false; }

/* An attribute call of n values v (the rest GL's defaults) for attribute
 * a: cur becomes what Mesa's current value is after it. */
void lgl_sizes_attr(lgl_attr_sizes *z, bool in_begin, unsigned a, int n, const float v[4], float cur[4]);
/* An attribute only counted (its values are GL's either way). */
void lgl_sizes_touch(lgl_attr_sizes *z, bool in_begin, unsigned a, int n);
void lgl_sizes_vertex(lgl_attr_sizes *z, bool in_begin);
void lgl_sizes_begin(lgl_attr_sizes *z);

#endif
