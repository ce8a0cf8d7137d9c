/* Vertex sources to lit batches: immediate mode and client arrays.
 *
 * Every lit draw goes the same way: gather the attributes the lighting
 * needs into structure-of-arrays scratch, light them through the context's
 * plan, and hand the colours to the backend emitter together with the
 * primitive as the program issued it. */
#ifndef LITGL_VERTEX_H
#define LITGL_VERTEX_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stddef.h>

#include "light.h"
#include "refine.h"
#include "state.h"

struct lgl_context;

/* A glMaterial issued between glBegin and glEnd, applied before vertex `at`. */
typedef struct lgl_mat_event {
    size_t at;
    GLenum face, pname;
    double v[4];
} lgl_mat_event;

/* A buffer object's CPU copy: litgl reads vertex attributes and indices
 * from it (the backend keeps its own). */
typedef struct lgl_buffer {
    GLuint name;
    size_t size;
    unsigned char *data;
    void *mapped;    /* the backend's mapping, while mapped */
    bool map_writes; /* mapped for writing: copied back at glUnmapBuffer */
    /* The mapped bytes [map_offset, map_offset + map_length) (glMapBuffer:
     * all of them; GL_MAP_INVALIDATE_BUFFER_BIT: all are read back). */
    size_t map_offset, map_length;
} lgl_buffer;

/* The buffer objects of one context, or of a group of contexts that share
 * (the way display-list spaces are shared).  Contexts that share may be
 * current in different threads, so the table has a lock: a draw reads the
 * copies under the read lock, the commands that change them take the
 * write lock (lgl_buffers_read_begin and friends).  Private to buffers.c. */
typedef struct lgl_buffer_table lgl_buffer_table;

/* Evaluator maps read from the backend (eval.c). */
typedef struct lgl_eval_maps lgl_eval_maps;

/* glBegin/glEnd being buffered for lighting.  Attributes are stored as
 * arrays of structures, so the same buffers feed the backend as vertex
 * arrays.
 *
 * The context keeps one lgl_immediate and frees it with
 * lgl_immediate_free, so the vertex room's other per-context data lives
 * here too: the buffer objects' copies (a reference to a table that may be
 * shared), the evaluator maps. */
typedef struct lgl_immediate {
    GLenum mode;
    bool buffering;  /* lit: litgl collects; else calls pass straight through */
    bool evaluated;  /* unlit: an evaluation was handed to the backend inside the block */
    size_t count, cap;
    float *pos; /* 4 per vertex */
    float *nrm; /* 3 per vertex */
    float *col; /* 4 per vertex */
    float *tex; /* 4 per vertex, texture unit 0 */
    /* Unit 0's coordinates at glBegin (the backend's current ones while
     * litgl buffers); tex0_constant: every vertex has them, so the backend
     * draws them from its current value and needs no array. */
    float tex0_begin[4];
    bool tex0_constant;
    /* Set by a replayed list block that never sets unit 0 (its rows then
     * hold tex0_begin, or are not written): tex0_constant without a check. */
    bool tex0_known_constant;
    /* Attributes kept per vertex only once they change inside this
     * glBegin/glEnd (bit u of `varied` for texture unit u >= 1, and
     * LGL_VARIED_FOG, LGL_VARIED_EDGE): until then every vertex has the
     * value current at glBegin, which is also the backend's current one. */
    unsigned varied;
    float *texn[LGL_MAX_TEXTURE_UNITS]; /* 4 per vertex; [0] unused (tex) */
    float *fog;                         /* 1 per vertex */
    GLboolean *edge;                    /* 1 per vertex */
    float fog_now;                      /* current values, once varied */
    GLboolean edge_now;
    bool secondary_set; /* the backend's current secondary colour is behind */
    lgl_mat_event *events;
    size_t nevents, cap_events;
    /* While the draw is lit: the material each run of vertices was lit
     * with, from vertex seg_first[k] on (adaptive shading interpolates it
     * on new vertices); nseg 0 when it could not be kept. */
    lgl_material_params (*seg_material)[2];
    size_t *seg_first;
    size_t nseg, seg_cap;
    lgl_buffer_table *buffers;
    lgl_eval_maps *eval;
    /* glBegin replayed from a display list: GL_QUADS are drawn as Mesa
     * draws a list's quads, indexed (its split of a quad into triangles
     * differs from immediate mode's), with the indices 0..count-1 in seq. */
    bool from_list;
    GLuint *seq;
    size_t seq_cap;
    /* Unlit quads replayed from a list go through a display list of the
     * backend's own (compiled, then called at glEnd), for the same split. */
    GLuint backend_list;
    bool in_backend_list;
    bool backend_list_executes; /* compiled with GL_COMPILE_AND_EXECUTE */
} lgl_immediate;

/* Reusable buffers for one lit draw. */
typedef struct lgl_scratch {
    size_t cap;
    float *soa;                           /* 11 arrays of cap: x y z w nx ny nz r g b a */
    float *front, *front_sec, *back, *back_sec; /* 4 per vertex each */
} lgl_scratch;

enum { LGL_VARIED_FOG = 1u << 16, LGL_VARIED_EDGE = 1u << 17 };

/* Adaptive shading's memory for one context (refine_draw.c). */
typedef struct lgl_refine_scratch {
    lgl_refine_mesh mesh;
    lgl_refine_work *work;
    unsigned *tris;
    size_t tri_cap;
    float *white; /* LITGL_SHOW_REFINEMENT's colours */
    size_t white_cap;
    lgl_refine_mesh sub; /* the refined triangles' own vertices (lgl_refine_compact) */
    unsigned *remap;
    size_t remap_cap;
} lgl_refine_scratch;
void lgl_refine_scratch_free(lgl_refine_scratch *r);
/* The controls' defaults, then LITGL_SHADING, LITGL_TOLERANCE and
 * LITGL_REFINE_BUDGET from the environment (a bad value is reported and
 * the default kept). */
enum { LGL_DEFAULT_TOLERANCE = 2, LGL_DEFAULT_REFINE_BUDGET = 64 };
void lgl_refine_controls_from_env(bool *adaptive, float *tolerance, float *budget);
/* Where every lit draw reaches the backend: lgl_emit_lit, after adaptive
 * shading has refined it when it applies (refine_draw.c). */
struct lgl_emit_call;
void lgl_vertex_emit(struct lgl_context *c, const struct lgl_emit_call *e);

void lgl_immediate_free(lgl_immediate *im);
void lgl_scratch_free(lgl_scratch *sc);

/* True when litgl lights the next draw (lighting on, no bypass, no shader). */
bool lgl_vertex_lit(const struct lgl_context *c);

void lgl_vertex_begin(struct lgl_context *c, GLenum mode);
void lgl_vertex_vertex(struct lgl_context *c, float x, float y, float z, float w);
void lgl_vertex_material_event(struct lgl_context *c, GLenum face, GLenum pname, const double *v, int n);
/* Attributes set while litgl buffers a glBegin/glEnd (imm_attribs.c); they
 * become litgl's current values and go with the vertices that follow. */
void lgl_vertex_texcoord(struct lgl_context *c, int unit, const float v[4]);
void lgl_vertex_fog_coord(struct lgl_context *c, float f);
void lgl_vertex_edge_flag(struct lgl_context *c, GLboolean flag);
void lgl_vertex_secondary_color(struct lgl_context *c, const float v[3]);
void lgl_vertex_end(struct lgl_context *c);
/* A display list's glBegin/glEnd block of plain attributes, kept ready
 * (src/dlist/dlist_block.c): count vertices of 4 position, 3 normal, 4
 * colour and 4 texcoord floats.  Vertices before from[k] (k: normal,
 * colour, texcoord) take that attribute's current value; where set[k],
 * the block leaves it current as normal, color, texcoord. */
enum { LGL_VERTEX_BLOCK_MAX = 4096 };
typedef struct lgl_vertex_block {
    GLenum mode;
    size_t count;
    const float *pos, *nrm, *col, *tex;
    size_t from[3];
    bool set[3];
    float normal[3], color[4], texcoord[4];
} lgl_vertex_block;
/* glBegin(b->mode), the block's vertices and glEnd, lit: the caller has
 * checked that litgl lights and that no glBegin is open. */
void lgl_vertex_replay_block(struct lgl_context *c, const lgl_vertex_block *b);
/* glArrayElement: the enabled arrays' element i becomes the current
 * attributes, then the vertex (OpenGL 2.1, 2.8). */
void lgl_vertex_array_element(struct lgl_context *c, GLint i);

/* Evaluators (eval.c), when litgl lights: dims 1 or 2.  glEvalCoord and
 * glEvalPoint inside a buffered glBegin/glEnd; glEvalMesh outside one
 * (mode already validated). */
void lgl_vertex_eval_coord(struct lgl_context *c, int dims, float u, float v);
void lgl_vertex_eval_point(struct lgl_context *c, int dims, GLint i, GLint j);
void lgl_vertex_eval_mesh(struct lgl_context *c, int dims, GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2);
void lgl_eval_free(lgl_eval_maps *e);
/* The maps may change outside glBegin/glEnd: read them again next time. */
void lgl_eval_invalidate(lgl_eval_maps *e);

/* glRasterPos and glRect with litgl lighting (raster.c). */
void lgl_vertex_raster_pos(struct lgl_context *c, float x, float y, float z, float w);
void lgl_vertex_rect(struct lgl_context *c, float x1, float y1, float x2, float y2);

void lgl_vertex_draw_arrays(struct lgl_context *c, GLenum mode, GLint first, GLsizei count);
void lgl_vertex_draw_elements(struct lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices);

/* Index i of an index array (any GL index type). */
unsigned lgl_index_at(GLenum type, const void *indices, size_t i);
/* The smallest and largest of `count` indices; lo > hi when count is 0. */
void lgl_index_range(GLenum type, const void *indices, size_t count, unsigned *lo, unsigned *hi);

/* Buffer objects' copies (buffers.c).  lgl_buffer_find: NULL when litgl
 * has no copy of `name`.  lgl_buffer_data replaces the contents (zeros
 * for NULL data); false when out of memory, and then litgl keeps no copy,
 * so draws from the buffer go to the backend unlit. */
lgl_buffer *lgl_buffer_find(lgl_buffer_table *t, GLuint name);
bool lgl_buffer_data(lgl_buffer_table *t, GLuint name, size_t size, const void *data);
void lgl_buffer_delete(lgl_buffer_table *t, GLuint name);
/* A new table (NULL when out of memory), another reference to one (a
 * context made to share), and dropping a reference (the last frees it). */
lgl_buffer_table *lgl_buffer_table_new(void);
lgl_buffer_table *lgl_buffer_table_ref(lgl_buffer_table *t);
void lgl_buffer_table_unref(lgl_buffer_table *t);
/* The context's table locked for reading while a draw (or a list being
 * compiled) reads the copies; nested pairs in one thread lock once.  The
 * write lock around every change of the table; never taken by a thread
 * that holds the read lock. */
void lgl_buffers_read_begin(struct lgl_context *c);
void lgl_buffers_read_end(struct lgl_context *c);
lgl_buffer_table *lgl_buffers_write_begin(struct lgl_context *c);
void lgl_buffers_write_end(struct lgl_context *c);

/* Writes litgl cannot follow.  Its copies follow every write through a
 * command it handles (glBufferData, glBufferSubData, glMapBuffer,
 * glMapBufferRange, glCopyBufferSubData).  Others write buffers behind its
 * back: commands it does not export (glBufferStorage, glClearBufferData,
 * the named-buffer commands, ...), which a program reaches only by
 * looking them up, and writes by the GL itself into buffers bound to the
 * pixel-pack, transform-feedback, shader-storage, atomic-counter or query
 * targets.  Once a program has looked such a command up or bound such a
 * target (lgl_buffers_note_command/_target; process-wide, since lookups
 * have no context), every lit draw first reads the buffers it lights from
 * back from the backend (lgl_buffers_refresh: the arrays litgl reads, and
 * the element buffer when `elements`), before taking the read lock. */
void lgl_buffers_note_command(const char *name);
void lgl_buffers_note_target(GLenum target);
void lgl_buffers_refresh(struct lgl_context *c, bool elements);

#endif
