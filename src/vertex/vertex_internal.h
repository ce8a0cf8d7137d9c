/* Private to src/vertex. */
#ifndef LITGL_VERTEX_INTERNAL_H
#define LITGL_VERTEX_INTERNAL_H

#include "state.h"
#include "vertex.h"

void lgl_gather(const lgl_client_array *a, size_t first, size_t count, int ncomp, const float defaults[4],
                bool normalized, float *const dst[]);
/* One element i of a client array, as n floats (missing ones 0,0,0,1). */
void lgl_fetch_element(const lgl_client_array *a, GLint i, int n, bool normalized, float out[4]);
void lgl_fill(size_t count, int ncomp, const float value[], float *const dst[]);
/* Bytes of one component of a GL type (0 for an unknown type). */
size_t lgl_type_size(GLenum type);
/* Bytes of one element of a (a packed 2_10_10_10 element is 4); 0 for an
 * unknown type. */
size_t lgl_element_size(const lgl_client_array *a);

/* The per-vertex attributes of imm_attribs.c inside immediate.c: room for
 * cap vertices, vertex i's values, the backend's current values brought up
 * to date at glEnd, freeing. */
bool lgl_imm_attribs_reserve(lgl_immediate *im, size_t cap);
void lgl_imm_attribs_store(struct lgl_context *c, size_t i);
void lgl_imm_attribs_end(struct lgl_context *c);
void lgl_imm_attribs_free(lgl_immediate *im);

/* Where litgl reads a client array: the array as given, or pointing into
 * the copy of the buffer object its gl*Pointer call captured.  False when
 * elements [0, count) are not all there to read (outside the buffer,
 * buffer mapped, no copy, NULL pointer): then litgl must not light from
 * it. */
bool lgl_array_source(struct lgl_context *c, const lgl_client_array *a, size_t count, lgl_client_array *out);
/* The same for `count` indices of type: a readable pointer, or NULL. */
const void *lgl_index_source(struct lgl_context *c, GLenum type, size_t count, const void *indices);
/* Element i of an enabled array through lgl_array_source; false when it
 * cannot be read. */
bool lgl_fetch_source_element(struct lgl_context *c, const lgl_client_array *a, GLint i, int n, bool normalized,
                              float out[4]);
/* lgl_fetch_source_element as Mesa's glArrayElement reads element i (its
 * type quirks: buffers.c). */
bool lgl_fetch_array_element(struct lgl_context *c, const lgl_client_array *a, GLint i, int n, bool normalized,
                             float out[4]);

/* Where a lit draw reads positions, normals and colours.  A disabled
 * normal or colour array means the current value. */
typedef struct lgl_lit_source {
    const lgl_client_array *vertex, *normal, *color;
} lgl_lit_source;

/* Light vertices [first, first+count) of src into out, which is indexed from
 * `first` (out->front[0] is vertex `first`). */
void lgl_light_range(struct lgl_context *c, const lgl_lit_source *src, size_t first, size_t count,
                     const lgl_lit_batch *out);
/* lgl_light_range with soa, LGL_SOA_FLOATS floats, as the staging area
 * instead of the context's (for a second thread; the plan must be
 * current: lgl_scratch_outputs makes it so). */
enum { LGL_SOA_FLOATS = 11 * 1024 };
void lgl_light_range_soa(struct lgl_context *c, const lgl_lit_source *src, size_t first, size_t count,
                         const lgl_lit_batch *out, float *soa);

/* Overlap (overlap.c).  A piece of a draw: indices (or, for glDrawArrays,
 * vertices from the draw's first) [at, at + count), reading vertices
 * [lo, hi]. */
typedef struct lgl_piece {
    size_t at, count, lo, hi;
} lgl_piece;
enum { LGL_MAX_PIECES = 80 };
/* The piece length for a lit draw of count vertices or indices in mode, or
 * 0 when it is drawn whole; at most LGL_MAX_PIECES pieces. */
size_t lgl_overlap_piece_size(GLenum mode, size_t count);
/* Light the vertices of out (indexed from first) piece by piece on a second
 * thread while this one emits e piece by piece.  False, with nothing done,
 * when the thread cannot be started. */
struct lgl_emit_call;
bool lgl_draw_overlapped(struct lgl_context *c, const struct lgl_emit_call *e, const lgl_lit_source *src,
                         size_t first, const lgl_lit_batch *out, const lgl_piece *pieces, size_t npieces);

/* Room for n lit vertices in the scratch outputs; false when out of memory
 * (GL_OUT_OF_MEMORY has been recorded). */
bool lgl_scratch_outputs(struct lgl_context *c, size_t n, lgl_lit_batch *out);

/* Sparse index ranges (sparse.c): true when `count` indices spanning
 * [lo, hi] are far fewer than the range.  lgl_sparse_draw lights and
 * draws only the referenced vertices; false, with nothing done, when some
 * enabled array cannot be read there (the caller goes on as for a dense
 * draw). */
bool lgl_sparse_range(size_t count, unsigned lo, unsigned hi);
bool lgl_sparse_draw(struct lgl_context *c, GLenum mode, size_t count, GLenum type, const void *indices,
                     unsigned hi);

#endif
