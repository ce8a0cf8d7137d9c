/* Shared by the hand-written entry points. */
#ifndef LITGL_API_H
#define LITGL_API_H

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdint.h>

#include "api_gen.h"
#include "context.h"

/* Decide what happens to a call whose validation gave err: true when it is
 * to be forwarded.  In bypass the GL underneath judges every call itself. */
static inline bool lgl_api_settle(lgl_context *c, GLenum err)
{
    if (err == GL_NO_ERROR || c->bypass)
        return true;
    lgl_state_error(&c->st, err);
    return false;
}

/* For commands not allowed between glBegin and glEnd: false (and the
 * error GL gives) when inside. */
static inline bool lgl_api_outside_begin(lgl_context *c)
{
    if (!c->st.in_begin)
        return true;
    lgl_state_error(&c->st, GL_INVALID_OPERATION);
    return false;
}

/* Primitive restart and base vertex in lit indexed draws (draw_indexed.c):
 * the backend's restart index when restart is on for `type`; a glEnable
 * of a restart cap noted (until then no draw asks); a lit draw with a
 * base vertex or restart drawn in runs of offset indices (true), or
 * nothing done (false: the plain path draws it). */
bool lgl_restart_index(lgl_context *c, GLenum type, GLuint *index);
void lgl_restart_note(lgl_context *c, GLenum cap, bool on);
bool lgl_draw_indexed_special(lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices,
                              GLint base);

/* Generic attribute array 0, when the backend has it enabled, stands in
 * for the vertex array while a lit draw reads positions (take: false when
 * litgl cannot read its form; give back after the draw). */
bool lgl_generic0_take(lgl_context *c);
void lgl_generic0_give_back(lgl_context *c);

/* Primitive modes: GL 1.x's ten, and the adjacency modes and GL_PATCHES a
 * compatibility backend also draws (GL_PATCHES only with a tessellation
 * program: the backend judges). */
static inline bool lgl_valid_mode(GLenum mode)
{
    return mode <= GL_POLYGON || (mode >= GL_LINES_ADJACENCY && mode <= GL_TRIANGLE_STRIP_ADJACENCY) ||
           mode == GL_PATCHES;
}

/* GL's conversions of integer colour and normal components. */
#define LGL_BYTE_TO_FLOAT(b) ((2.0f * (float)(b) + 1.0f) / 255.0f)
#define LGL_UBYTE_TO_FLOAT(b) ((float)(b) / 255.0f)
#define LGL_SHORT_TO_FLOAT(s) ((2.0f * (float)(s) + 1.0f) / 65535.0f)
#define LGL_USHORT_TO_FLOAT(s) ((float)(s) / 65535.0f)
#define LGL_INT_TO_FLOAT(i) ((float)((2.0 * (double)(i) + 1.0) / 4294967295.0))
#define LGL_UINT_TO_FLOAT(i) ((float)((double)(i) / 4294967295.0))
/* A float-to-integer cast as Mesa's compiled one answers on x86-64
 * (cvttsd2si): truncation in range, INT_MIN for NaN and out-of-range
 * values, where a C cast is undefined. */
static inline GLint lgl_trunc_to_int(double x)
{
    return x >= -2147483648.0 && x < 2147483648.0 ? (GLint)x : INT32_MIN;
}
#define LGL_FLOAT_TO_INT(x) lgl_trunc_to_int(2147483647.0 * (x))

#endif
