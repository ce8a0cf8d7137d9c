/* Matrix commands: tracked by litgl (the modelview places lights and
 * vertices in eye space) and forwarded as the program issued them, so the
 * backend computes its own matrices exactly as without litgl. */
#include "api.h"

static bool check(lgl_context *c, GLenum err) { return lgl_api_settle(c, err); }

void lgl_h_glMatrixMode(GLenum mode)
{
    lgl_context *c = lgl_cur();
    if (lgl_api_outside_begin(c) && check(c, lgl_state_matrix_mode(&c->st, mode)))
        c->gl.MatrixMode(mode);
}

void lgl_h_glActiveTexture(GLenum texture)
{
    lgl_context *c = lgl_cur();
    if (lgl_api_outside_begin(c) && check(c, lgl_state_active_texture(&c->st, texture)))
        c->gl.ActiveTexture(texture);
}

void lgl_h_glPushMatrix(void)
{
    lgl_context *c = lgl_cur();
    if (lgl_api_outside_begin(c) && check(c, lgl_state_push(&c->st)))
        c->gl.PushMatrix();
}

void lgl_h_glPopMatrix(void)
{
    lgl_context *c = lgl_cur();
    if (lgl_api_outside_begin(c) && check(c, lgl_state_pop(&c->st)))
        c->gl.PopMatrix();
}

static bool load(lgl_context *c, const double m[16])
{
    return lgl_api_outside_begin(c) && check(c, lgl_state_load(&c->st, m));
}

static bool mult(lgl_context *c, const double m[16])
{
    return lgl_api_outside_begin(c) && check(c, lgl_state_mult(&c->st, m));
}

static void from_floats(double m[16], const GLfloat *f, bool transpose)
{
    for (int i = 0; i < 16; i++)
        m[i] = f[transpose ? (i % 4) * 4 + i / 4 : i];
}

static void from_doubles(double m[16], const GLdouble *d, bool transpose)
{
    for (int i = 0; i < 16; i++)
        m[i] = d[transpose ? (i % 4) * 4 + i / 4 : i];
}

void lgl_h_glLoadIdentity(void)
{
    lgl_context *c = lgl_cur();
    double m[16];
    lgl_mat_identity(m);
    if (load(c, m))
        c->gl.LoadIdentity();
}

void lgl_h_glLoadMatrixf(const GLfloat *f)
{
    lgl_context *c = lgl_cur();
    double m[16];
    from_floats(m, f, false);
    if (load(c, m))
        c->gl.LoadMatrixf(f);
}

void lgl_h_glLoadMatrixd(const GLdouble *d)
{
    lgl_context *c = lgl_cur();
    double m[16];
    from_doubles(m, d, false);
    if (load(c, m))
        c->gl.LoadMatrixd(d);
}

void lgl_h_glMultMatrixf(const GLfloat *f)
{
    lgl_context *c = lgl_cur();
    double m[16];
    from_floats(m, f, false);
    if (mult(c, m))
        c->gl.MultMatrixf(f);
}

void lgl_h_glMultMatrixd(const GLdouble *d)
{
    lgl_context *c = lgl_cur();
    double m[16];
    from_doubles(m, d, false);
    if (mult(c, m))
        c->gl.MultMatrixd(d);
}

void lgl_h_glLoadTransposeMatrixf(const GLfloat f[16])
{
    lgl_context *c = lgl_cur();
    double m[16];
    from_floats(m, f, true);
    if (load(c, m))
        c->gl.LoadTransposeMatrixf(f);
}

void lgl_h_glLoadTransposeMatrixd(const GLdouble d[16])
{
    lgl_context *c = lgl_cur();
    double m[16];
    from_doubles(m, d, true);
    if (load(c, m))
        c->gl.LoadTransposeMatrixd(d);
}

void lgl_h_glMultTransposeMatrixf(const GLfloat f[16])
{
    lgl_context *c = lgl_cur();
    double m[16];
    from_floats(m, f, true);
    if (mult(c, m))
        c->gl.MultTransposeMatrixf(f);
}

void lgl_h_glMultTransposeMatrixd(const GLdouble d[16])
{
    lgl_context *c = lgl_cur();
    double m[16];
    from_doubles(m, d, true);
    if (mult(c, m))
        c->gl.MultTransposeMatrixd(d);
}

static bool rotate(lgl_context *c, double a, double x, double y, double z)
{
    double m[16];
    if (!lgl_api_outside_begin(c))
        return false;
    if (!lgl_mat_rotate(m, a, x, y, z))
        return true; /* a zero axis leaves the matrix alone (as Mesa) */
    return check(c, lgl_state_mult(&c->st, m));
}

void lgl_h_glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z)
{
    lgl_context *c = lgl_cur();
    if (rotate(c, a, x, y, z))
        c->gl.Rotatef(a, x, y, z);
}

void lgl_h_glRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z)
{
    lgl_context *c = lgl_cur();
    if (rotate(c, a, x, y, z))
        c->gl.Rotated(a, x, y, z);
}

void lgl_h_glTranslatef(GLfloat x, GLfloat y, GLfloat z)
{
    lgl_context *c = lgl_cur();
    double m[16];
    lgl_mat_translate(m, x, y, z);
    if (mult(c, m))
        c->gl.Translatef(x, y, z);
}

void lgl_h_glTranslated(GLdouble x, GLdouble y, GLdouble z)
{
    lgl_context *c = lgl_cur();
    double m[16];
    lgl_mat_translate(m, x, y, z);
    if (mult(c, m))
        c->gl.Translated(x, y, z);
}

void lgl_h_glScalef(GLfloat x, GLfloat y, GLfloat z)
{
    lgl_context *c = lgl_cur();
    double m[16];
    lgl_mat_scale(m, x, y, z);
    if (mult(c, m))
        c->gl.Scalef(x, y, z);
}

void lgl_h_glScaled(GLdouble x, GLdouble y, GLdouble z)
{
    lgl_context *c = lgl_cur();
    double m[16];
    lgl_mat_scale(m, x, y, z);
    if (mult(c, m))
        c->gl.Scaled(x, y, z);
}

void lgl_h_glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    lgl_context *c = lgl_cur();
    double m[16];
    if (!lgl_api_outside_begin(c))
        return;
    GLenum err = lgl_mat_frustum(m, l, r, b, t, n, f);
    if (err == GL_NO_ERROR)
        err = lgl_state_mult(&c->st, m);
    if (check(c, err))
        c->gl.Frustum(l, r, b, t, n, f);
}

void lgl_h_glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    lgl_context *c = lgl_cur();
    double m[16];
    if (!lgl_api_outside_begin(c))
        return;
    GLenum err = lgl_mat_ortho(m, l, r, b, t, n, f);
    if (err == GL_NO_ERROR)
        err = lgl_state_mult(&c->st, m);
    if (check(c, err))
        c->gl.Ortho(l, r, b, t, n, f);
}
