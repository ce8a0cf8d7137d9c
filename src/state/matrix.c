/* Matrix stacks and the matrices GL 1.x builds (column-major, double). */
#include <math.h>
#include <string.h>

#include "state.h"

void lgl_mat_identity(double m[16])
{
    memset(m, 0, 16 * sizeof(double));
    m[0] = m[5] = m[10] = m[15] = 1.0;
}

void lgl_mat_mul(double out[16], const double a[16], const double b[16])
{
    double r[16];
    for (int c = 0; c < 4; c++)
        for (int row = 0; row < 4; row++)
            r[c * 4 + row] = a[row] * b[c * 4] + a[4 + row] * b[c * 4 + 1] + a[8 + row] * b[c * 4 + 2] +
                             a[12 + row] * b[c * 4 + 3];
    memcpy(out, r, sizeof(r));
}

void lgl_mat_transpose(double out[16], const double m[16])
{
    double r[16];
    for (int c = 0; c < 4; c++)
        for (int row = 0; row < 4; row++)
            r[c * 4 + row] = m[row * 4 + c];
    memcpy(out, r, sizeof(r));
}

/* The rotation of glRotate (OpenGL 2.1, 2.11.2).  Like Mesa, an axis of
 * (near) zero length leaves the matrix alone: returns false then. */
bool lgl_mat_rotate(double out[16], double angle_deg, double x, double y, double z)
{
    double len = sqrt(x * x + y * y + z * z);
    if (!(len > 1.0e-4))
        return false;
    x /= len;
    y /= len;
    z /= len;
    double a = angle_deg * (3.14159265358979323846 / 180.0);
    double c = cos(a), s = sin(a), t = 1.0 - c;
    lgl_mat_identity(out);
    out[0] = x * x * t + c;
    out[1] = y * x * t + z * s;
    out[2] = x * z * t - y * s;
    out[4] = x * y * t - z * s;
    out[5] = y * y * t + c;
    out[6] = y * z * t + x * s;
    out[8] = x * z * t + y * s;
    out[9] = y * z * t - x * s;
    out[10] = z * z * t + c;
    return true;
}

void lgl_mat_translate(double out[16], double x, double y, double z)
{
    lgl_mat_identity(out);
    out[12] = x;
    out[13] = y;
    out[14] = z;
}

void lgl_mat_scale(double out[16], double x, double y, double z)
{
    lgl_mat_identity(out);
    out[0] = x;
    out[5] = y;
    out[10] = z;
}

GLenum lgl_mat_frustum(double out[16], double l, double r, double b, double t, double n, double f)
{
    if (n <= 0.0 || f <= 0.0 || n == f || l == r || b == t)
        return GL_INVALID_VALUE;
    memset(out, 0, 16 * sizeof(double));
    out[0] = 2.0 * n / (r - l);
    out[5] = 2.0 * n / (t - b);
    out[8] = (r + l) / (r - l);
    out[9] = (t + b) / (t - b);
    out[10] = -(f + n) / (f - n);
    out[11] = -1.0;
    out[14] = -2.0 * f * n / (f - n);
    return GL_NO_ERROR;
}

GLenum lgl_mat_ortho(double out[16], double l, double r, double b, double t, double n, double f)
{
    if (l == r || b == t || n == f)
        return GL_INVALID_VALUE;
    lgl_mat_identity(out);
    out[0] = 2.0 / (r - l);
    out[5] = 2.0 / (t - b);
    out[10] = -2.0 / (f - n);
    out[12] = -(r + l) / (r - l);
    out[13] = -(t + b) / (t - b);
    out[14] = -(f + n) / (f - n);
    return GL_NO_ERROR;
}

lgl_mstack *lgl_state_current_stack(lgl_state *s, GLenum *err)
{
    *err = GL_NO_ERROR;
    switch (s->matrix_mode) {
    case GL_MODELVIEW:
        return &s->modelview;
    case GL_PROJECTION:
        return &s->projection;
    default:
        /* GL_TEXTURE: units past the coordinate units have no matrix. */
        if (s->active_texture >= s->limits.max_texture_coords) {
            *err = GL_INVALID_OPERATION;
            return NULL;
        }
        return &s->texture[s->active_texture];
    }
}

GLenum lgl_state_matrix_mode(lgl_state *s, GLenum mode)
{
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)
        return GL_INVALID_ENUM;
    s->matrix_mode = mode;
    return GL_NO_ERROR;
}

GLenum lgl_state_load(lgl_state *s, const double m[16])
{
    GLenum err;
    lgl_mstack *st = lgl_state_current_stack(s, &err);
    if (!st)
        return err;
    memcpy(st->m[st->depth - 1], m, 16 * sizeof(double));
    return GL_NO_ERROR;
}

GLenum lgl_state_mult(lgl_state *s, const double m[16])
{
    GLenum err;
    lgl_mstack *st = lgl_state_current_stack(s, &err);
    if (!st)
        return err;
    double *top = st->m[st->depth - 1];
    lgl_mat_mul(top, top, m);
    return GL_NO_ERROR;
}

GLenum lgl_state_push(lgl_state *s)
{
    GLenum err;
    lgl_mstack *st = lgl_state_current_stack(s, &err);
    if (!st)
        return err;
    if (st->depth >= st->max_depth)
        return GL_STACK_OVERFLOW;
    memcpy(st->m[st->depth], st->m[st->depth - 1], 16 * sizeof(double));
    st->depth++;
    return GL_NO_ERROR;
}

GLenum lgl_state_pop(lgl_state *s)
{
    GLenum err;
    lgl_mstack *st = lgl_state_current_stack(s, &err);
    if (!st)
        return err;
    if (st->depth <= 1)
        return GL_STACK_UNDERFLOW;
    st->depth--;
    return GL_NO_ERROR;
}

GLenum lgl_state_active_texture(lgl_state *s, GLenum texture)
{
    if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + (GLenum)s->limits.max_texture_image_units)
        return GL_INVALID_ENUM;
    s->active_texture = (int)(texture - GL_TEXTURE0);
    return GL_NO_ERROR;
}

const double *lgl_state_modelview(const lgl_state *s)
{
    return s->modelview.m[s->modelview.depth - 1];
}
