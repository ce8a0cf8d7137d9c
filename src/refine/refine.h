/* Adaptive shading: error-driven, crack-free refinement of lit triangles.
 *
 * GL-free.  The caller (src/vertex/refine_draw.c) hands over the vertices
 * of one lit draw as channels of floats (position, normal, colour, then any
 * others, opaque here: texture coordinates, fog coordinate), their lit
 * colours and the triangles; lgl_refine appends the new vertices, lights
 * them through the same plan, and writes the refined triangles.
 *
 * Crack-free by construction: the points an edge is split at are a
 * function of that edge's two vertices alone (taken in a canonical order of
 * their data, so either triangle sharing the edge sees the same edge), and
 * each point's attributes are computed from the two canonical endpoints by
 * one formula, so both triangles get the same vertices bit for bit.  The
 * interior of each triangle is filled to match its edges (an inner grid
 * joined to the split edges by zippers, the outer/inner scheme of hardware
 * tessellation), so no T-junction is made.
 */
#ifndef LITGL_REFINE_H
#define LITGL_REFINE_H

#include <stdbool.h>
#include <stddef.h>

#include "light.h"

/* Channels: 0 position (4), 1 normal (3), 2 colour (4, read by lighting
 * only with colour material), then up to LGL_REFINE_MAX_CHANNELS - 3 more,
 * interpolated linearly.  One of those may be the vertices' own material
 * (material_channel). */
enum { LGL_REFINE_MAX_CHANNELS = 13, LGL_REFINE_POS = 0, LGL_REFINE_NRM = 1, LGL_REFINE_COL = 2 };

/* A material channel's floats: front then back, each emission, ambient,
 * diffuse, specular (4 each) and shininess. */
enum { LGL_REFINE_MATERIAL_WIDTH = 34 };

/* The per-edge cap: an edge is halved at most this many times (32 pieces),
 * and a triangle's inner grid is at most this fine. */
enum { LGL_REFINE_MAX_DEPTH = 5, LGL_REFINE_MAX_LEVEL = 32 };

typedef struct lgl_refine_tris {
    unsigned *v;
    size_t n, cap; /* triangles */
} lgl_refine_tris;

typedef struct lgl_refine_mesh {
    int nchannels;
    int width[LGL_REFINE_MAX_CHANNELS];
    float *data[LGL_REFINE_MAX_CHANNELS]; /* width floats per vertex */
    /* 0, or the channel (LGL_REFINE_MATERIAL_WIDTH wide) holding each
     * vertex's material where glMaterial changed between the vertices: new
     * vertices get it interpolated and are lit with it (the plan's own
     * material otherwise). */
    int material_channel;
    /* Lit colours, 4 per vertex: [0] front, [1] front secondary, [2] back,
     * [3] back secondary; an entry is used when has_lit[k]. */
    bool has_lit[4];
    float *lit[4];
    size_t nverts, cap;
    /* The output, 3 vertex indices per triangle: the triangles left as they
     * were, the refined ones' pieces, and the refined ones themselves
     * (their parents: what the original draw had there).  With
     * centres_only, a triangle that covers no pixel centre is in none. */
    lgl_refine_tris kept, pieces, parents;
} lgl_refine_mesh;

typedef struct lgl_refine_params {
    double tolerance;   /* 8-bit levels */
    size_t max_new;     /* the budget: vertices refinement may add */
    double mvp[16];     /* column-major projection * modelview */
    double viewport[4]; /* x, y, width, height */
    double min_pixels;  /* the screen-space floor: no piece shorter */
    /* Edges and triangles shorter than this (pixels; 0: none) reach the
     * screen only as their colour at the pixel centres they cover: those
     * points are tested too, and added where off (src/refine/samples.c). */
    double sample_pixels;
    /* The backend makes fragments at the pixel centres a triangle covers
     * only (no multisampling, no polygon smoothing): a triangle that covers
     * none is then not refined (src/refine/visible.c). */
    bool centres_only;
} lgl_refine_params;

/* Reusable memory of lgl_refine (edges, samples, staging). */
typedef struct lgl_refine_work lgl_refine_work;

/* Room for n vertices in every channel of m (width[] and nchannels set);
 * false when out of memory. */
bool lgl_refine_reserve(lgl_refine_mesh *m, size_t n);

/* Refine the ntris triangles tris (3 vertex indices of m each, counter-
 * clockwise as the program gave them) of the first m->nverts vertices of
 * m, lit by plan.  The triangles go to m->kept and m->pieces (with the
 * same winding), the refined ones also to m->parents; new vertices are
 * appended to m.  Returns the vertices added, or (size_t)-1 when out of
 * memory (the output is then not usable). */
size_t lgl_refine(lgl_refine_work **w, const lgl_plan *plan, const lgl_refine_params *p, lgl_refine_mesh *m,
                  const unsigned *tris, size_t ntris);

/* Material m (front and back) as a material channel's floats. */
void lgl_refine_material_pack(const lgl_material_params m[2], float *out);

void lgl_refine_mesh_free(lgl_refine_mesh *m);
/* Free the vertex buffers only (for a new channel layout), keeping the
 * layout and the triangle buffer. */
void lgl_refine_mesh_free_data(lgl_refine_mesh *m);
void lgl_refine_work_free(lgl_refine_work *w);

/* The vertices m->parents and m->pieces use, copied to sub (its layout
 * made m's) in order of first use, the parents' first, and those two lists
 * renumbered into sub->parents and sub->pieces; remap has room for
 * m->nverts.  *parent_vertices: how many the parents use.  False when out
 * of memory. */
bool lgl_refine_compact(const lgl_refine_mesh *m, lgl_refine_mesh *sub, unsigned *remap, size_t *parent_vertices);

/* The triangles GL draws for count vertices of mode (GL_TRIANGLES ..
 * GL_POLYGON numbered as GL numbers them: 4..9), as vertex positions
 * 0..count-1, each counter-clockwise as GL orients it.  Writes at most
 * lgl_refine_triangle_count(mode, count) triangles. */
size_t lgl_refine_triangle_count(unsigned mode, size_t count);
void lgl_refine_triangulate(unsigned mode, size_t count, unsigned *tris);

/* Vertex `at` of dst (same channels as src) at weights (summing to 1) of
 * nc vertices `corners` of src: every channel interpolated, the normal's
 * direction renormalized with its length interpolated (so unit normals stay
 * unit, as the per-pixel answer has them).  Exposed for the tests. */
void lgl_refine_interpolate(lgl_refine_mesh *dst, size_t at, const lgl_refine_mesh *src, const size_t *corners,
                            const float *weights, int nc);

#endif
