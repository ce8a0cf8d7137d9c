/* glEvalCoord, glEvalPoint, glEvalMesh: evaluated by litgl when it lights
 * (so the evaluated vertices are lit by litgl), else by the backend.
 * glMap*, glMapGrid* and the map enables are forwarded: the backend keeps
 * them and litgl reads them back (src/vertex/eval.c). */
#include "api.h"

static bool buffering(const lgl_context *c) { return c->st.in_begin && c->imm.buffering; }

/* An evaluation the backend runs inside an unlit block: its current
 * values are read back at glEnd (lgl_vertex_end). */
static void forwarded(lgl_context *c) { c->imm.evaluated = c->imm.evaluated || c->st.in_begin; }

void lgl_h_glEvalCoord1f(GLfloat u)
{
    lgl_context *c = lgl_cur();
    if (buffering(c))
        lgl_vertex_eval_coord(c, 1, u, 0);
    else {
        c->gl.EvalCoord1f(u);
        forwarded(c);
    }
}

void lgl_h_glEvalCoord1d(GLdouble u) { lgl_h_glEvalCoord1f((GLfloat)u); }
void lgl_h_glEvalCoord1fv(const GLfloat *u) { lgl_h_glEvalCoord1f(u[0]); }
void lgl_h_glEvalCoord1dv(const GLdouble *u) { lgl_h_glEvalCoord1f((GLfloat)u[0]); }

void lgl_h_glEvalCoord2f(GLfloat u, GLfloat v)
{
    lgl_context *c = lgl_cur();
    if (buffering(c))
        lgl_vertex_eval_coord(c, 2, u, v);
    else {
        c->gl.EvalCoord2f(u, v);
        forwarded(c);
    }
}

void lgl_h_glEvalCoord2d(GLdouble u, GLdouble v) { lgl_h_glEvalCoord2f((GLfloat)u, (GLfloat)v); }
void lgl_h_glEvalCoord2fv(const GLfloat *u) { lgl_h_glEvalCoord2f(u[0], u[1]); }
void lgl_h_glEvalCoord2dv(const GLdouble *u) { lgl_h_glEvalCoord2f((GLfloat)u[0], (GLfloat)u[1]); }

void lgl_h_glEvalPoint1(GLint i)
{
    lgl_context *c = lgl_cur();
    if (buffering(c))
        lgl_vertex_eval_point(c, 1, i, 0);
    else {
        c->gl.EvalPoint1(i);
        forwarded(c);
    }
}

void lgl_h_glEvalPoint2(GLint i, GLint j)
{
    lgl_context *c = lgl_cur();
    if (buffering(c))
        lgl_vertex_eval_point(c, 2, i, j);
    else {
        c->gl.EvalPoint2(i, j);
        forwarded(c);
    }
}

/* Validation as glEvalMesh's own; true when litgl evaluates the mesh. */
static bool mesh_check(lgl_context *c, bool valid_mode, bool *forward)
{
    *forward = false;
    if (!lgl_api_outside_begin(c))
        return false;
    if (!valid_mode) {
        *forward = lgl_api_settle(c, GL_INVALID_ENUM);
        return false;
    }
    if (lgl_vertex_lit(c))
        return true;
    *forward = true;
    return false;
}

void lgl_h_glEvalMesh1(GLenum mode, GLint i1, GLint i2)
{
    lgl_context *c = lgl_cur();
    bool forward;
    if (mesh_check(c, mode == GL_POINT || mode == GL_LINE, &forward))
        lgl_vertex_eval_mesh(c, 1, mode, i1, i2, 0, 0);
    else if (forward)
        c->gl.EvalMesh1(mode, i1, i2);
}

void lgl_h_glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2)
{
    lgl_context *c = lgl_cur();
    bool forward;
    if (mesh_check(c, mode == GL_POINT || mode == GL_LINE || mode == GL_FILL, &forward))
        lgl_vertex_eval_mesh(c, 2, mode, i1, i2, j1, j2);
    else if (forward)
        c->gl.EvalMesh2(mode, i1, i2, j1, j2);
}
