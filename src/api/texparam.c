/* glTexParameterf, glTexParameteri, glTexParameteriv as Mesa's
 * compatibility context has them.
 *
 * Called at once they are the backend's own (glTexParameterf/i on a vector
 * parameter such as GL_TEXTURE_BORDER_COLOR is GL_INVALID_ENUM there).  In
 * a display list Mesa records all three as glTexParameterfv of
 * (param, 0, 0, 0) -- of glTexParameteriv only the first value,
 * unconverted -- and executes that form while a list is compiled with
 * GL_COMPILE_AND_EXECUTE, so there a vector parameter is accepted
 * (README: leniency kept).  litgl records and executes them the same way. */
#include "api.h"

/* Mesa's list form of a single value. */
static void list_form(GLfloat v[4], GLfloat first)
{
    v[0] = first;
    v[1] = v[2] = v[3] = 0.0f;
}

void lgl_dl_rec_TexParameterf(lgl_context *lgl_c, GLenum target, GLenum pname, GLfloat param)
{
    GLfloat v[4];
    list_form(v, param);
    lgl_dl_rec_TexParameterfv(lgl_c, target, pname, v);
}

void lgl_dl_rec_TexParameteri(lgl_context *lgl_c, GLenum target, GLenum pname, GLint param)
{
    GLfloat v[4];
    list_form(v, (GLfloat)param);
    lgl_dl_rec_TexParameterfv(lgl_c, target, pname, v);
}

void lgl_dl_rec_TexParameteriv(lgl_context *lgl_c, GLenum target, GLenum pname, const GLint *params)
{
    GLfloat v[4];
    list_form(v, params ? (GLfloat)params[0] : 0.0f);
    lgl_dl_rec_TexParameterfv(lgl_c, target, pname, v);
}

/* Executed now: the list form while a list is being compiled (this runs
 * then only for GL_COMPILE_AND_EXECUTE), the backend's call otherwise.
 * Returns true when the backend's own call is to be made. */
static bool executed_as_list_form(lgl_context *c, GLenum target, GLenum pname, GLfloat first)
{
    if (!lgl_api_outside_begin(c))
        return false;
    if (!c->dl.compiling)
        return true;
    GLfloat v[4];
    list_form(v, first);
    c->gl.TexParameterfv(target, pname, v);
    return false;
}

void lgl_h_glTexParameterf(GLenum target, GLenum pname, GLfloat param)
{
    lgl_context *c = lgl_cur();
    if (executed_as_list_form(c, target, pname, param))
        c->gl.TexParameterf(target, pname, param);
}

void lgl_h_glTexParameteri(GLenum target, GLenum pname, GLint param)
{
    lgl_context *c = lgl_cur();
    if (executed_as_list_form(c, target, pname, (GLfloat)param))
        c->gl.TexParameteri(target, pname, param);
}

void lgl_h_glTexParameteriv(GLenum target, GLenum pname, const GLint *params)
{
    lgl_context *c = lgl_cur();
    if (executed_as_list_form(c, target, pname, params ? (GLfloat)params[0] : 0.0f))
        c->gl.TexParameteriv(target, pname, params);
}
