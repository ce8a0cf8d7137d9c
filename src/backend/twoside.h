/* Two-sided lighting through litgl's pass-through vertex program. */
#ifndef LITGL_TWOSIDE_H
#define LITGL_TWOSIDE_H

#include <GL/gl.h>
#include <stdbool.h>

#include "gl_table.h"

struct lgl_context;
struct lgl_emit_call;

typedef struct lgl_twoside {
    GLuint program[2]; /* [fog from the fog coordinate] */
    bool failed;       /* the backend has no ARB vertex programs */
    /* The backend's queries of the state the draw changes, outside litgl's
     * table: looked up once (resolved); the draw is not used without them. */
    bool resolved;
    void(APIENTRY *GetProgramiv)(GLenum target, GLenum pname, GLint *params);
    void(APIENTRY *GetVertexAttribiv)(GLuint index, GLenum pname, GLint *params);
    void(APIENTRY *GetVertexAttribPointerv)(GLuint index, GLenum pname, void **pointer);
    /* GL 3.0, NULL before: an integer attribute array is set back with it */
    void(APIENTRY *VertexAttribIPointer)(GLuint index, GLint size, GLenum type, GLsizei stride,
                                         const void *pointer);
} lgl_twoside;

/* Draw e with the backend choosing front or back colours per polygon;
 * false (nothing drawn) when the program cannot be used, e.g. with texture
 * coordinate generation on.  The program's own vertex-program state is as
 * it was afterwards: GL_VERTEX_PROGRAM_TWO_SIDE_ARB, the bound program,
 * generic attribute arrays 6 and 7 (env and local parameters and the
 * current attributes are never touched). */
bool lgl_twoside_program_draw(struct lgl_context *c, const struct lgl_emit_call *e,
                              void (*draw)(const lgl_gl_table *, const struct lgl_emit_call *));

#endif
