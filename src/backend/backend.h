/* Emitting lit vertices to the GL underneath, with its lighting off, and
 * leaving everything the program can observe as the program left it. */
#ifndef LITGL_BACKEND_H
#define LITGL_BACKEND_H

#include <GL/gl.h>
#include <stdbool.h>

struct lgl_context;
struct lgl_immediate;

typedef struct lgl_emit_call {
    GLenum mode;
    bool elements;        /* glDrawElements form, else glDrawArrays */
    GLint first;          /* DrawArrays */
    GLsizei count;
    GLenum type;          /* DrawElements */
    const void *indices;  /* DrawElements */
    /* indices is litgl's memory, read with no element buffer bound */
    bool client_indices;
    /* DrawElements: when ranged, start and end are the smallest and largest
     * index, so the backend draws with glDrawRangeElements and need not scan
     * the indices again for the vertices to read (litgl has). */
    bool ranged;
    GLuint start, end;
    /* Lit colours, RGBA floats indexed like the vertices.  front_sec is set
     * for separate specular; back and back_sec for two-sided lighting. */
    const float *front, *front_sec, *back, *back_sec;
    /* Non-NULL: litgl's own immediate-mode arrays replace the program's. */
    const struct lgl_immediate *imm;
} lgl_emit_call;

void lgl_emit_lit(struct lgl_context *c, const lgl_emit_call *e);

/* Put the backend's owned enables (GL_LIGHTING, GL_COLOR_MATERIAL) and
 * material state in line with litgl's, for bypass on (lighting by the
 * backend) or off (litgl lights, backend lighting off). */
void lgl_backend_sync_bypass(struct lgl_context *c, bool bypass);

/* The backend's material (src/backend/material.c).  While litgl lights,
 * the backend's lighting is off and nothing draws with its material; only
 * the backend's own lighting (bypass) and programs (GLSL's gl_FrontMaterial,
 * ARB programs' state.material) read it.  So an accepted glMaterial is
 * forwarded only while one of those may read it (true); otherwise the
 * backend's copy is marked stale (false) and handed over whole by
 * lgl_backend_material_follow when a reader appears. */
bool lgl_backend_material_forward(struct lgl_context *c);
/* After anything that may start a reader (a program bound or enabled, an
 * attribute group popped, bypass on): the stale material handed over. */
void lgl_backend_material_follow(struct lgl_context *c);
/* Both faces' material handed to the backend now. */
void lgl_backend_material_sync(struct lgl_context *c);

#endif
