/* litgl's own controls (include/GL/litgl.h). */
#include "GL/litgl.h"
#include "api.h"
#include "backend.h"

GLAPI void APIENTRY litglParameteri(GLenum pname, GLint value)
{
    lgl_context *c = lgl_cur();
    switch (pname) {
    case LITGL_PRECISION:
        switch (value) {
        case LITGL_FAST: c->precision = LGL_PRECISION_FAST; break;
        case LITGL_FLOAT: c->precision = LGL_PRECISION_FLOAT; break;
        case LITGL_DOUBLE: c->precision = LGL_PRECISION_DOUBLE; break;
        default: lgl_state_error(&c->st, GL_INVALID_ENUM); return;
        }
        return;
    case LITGL_BYPASS:
        if (c->st.in_begin) {
            lgl_state_error(&c->st, GL_INVALID_OPERATION);
            return;
        }
        c->bypass = value != 0;
        lgl_backend_sync_bypass(c, c->bypass);
        return;
    default:
        lgl_state_error(&c->st, GL_INVALID_ENUM);
    }
}

GLAPI void APIENTRY litglGetIntegerv(GLenum pname, GLint *value)
{
    lgl_context *c = lgl_cur();
    switch (pname) {
    case LITGL_PRECISION:
        *value = c->precision == LGL_PRECISION_FAST     ? LITGL_FAST
                 : c->precision == LGL_PRECISION_DOUBLE ? LITGL_DOUBLE
                                                        : LITGL_FLOAT;
        return;
    case LITGL_BYPASS:
        *value = c->bypass ? GL_TRUE : GL_FALSE;
        return;
    default:
        lgl_state_error(&c->st, GL_INVALID_ENUM);
    }
}

GLAPI void APIENTRY litglGetInteger64v(GLenum pname, long long *value)
{
    switch (pname) {
    case LITGL_LIT_VERTICES: *value = (long long)atomic_load(&lgl_statistics.lit_vertices); return;
    case LITGL_LIT_DRAWS: *value = (long long)atomic_load(&lgl_statistics.lit_draws); return;
    case LITGL_FORWARDED_DRAWS: *value = (long long)atomic_load(&lgl_statistics.forwarded_draws); return;
    default: lgl_state_error(&lgl_cur()->st, GL_INVALID_ENUM);
    }
}
