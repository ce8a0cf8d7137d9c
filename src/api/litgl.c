/* litgl's own controls (include/GL/litgl.h). */
#include "GL/litgl.h"
#include "api.h"
#include "backend.h"

#include <math.h>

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
    case LITGL_SPECULAR:
        if (value != LITGL_BLINN && value != LITGL_PHONG) {
            lgl_state_error(&c->st, GL_INVALID_ENUM);
            return;
        }
        c->phong = value == LITGL_PHONG;
        return;
    case LITGL_BYPASS:
        if (c->st.in_begin) {
            lgl_state_error(&c->st, GL_INVALID_OPERATION);
            return;
        }
        if (lgl_dl_defer_bypass(c, value != 0))
            return;
        c->bypass = value != 0;
        lgl_backend_sync_bypass(c, c->bypass);
        return;
    case LITGL_SHADING:
        if (value != LITGL_VERTEX && value != LITGL_ADAPTIVE) {
            lgl_state_error(&c->st, GL_INVALID_ENUM);
            return;
        }
        c->adaptive = value == LITGL_ADAPTIVE;
        return;
    case LITGL_TOLERANCE:
    case LITGL_REFINE_BUDGET:
        litglParameterf(pname, (GLfloat)value);
        return;
    case LITGL_SHOW_REFINEMENT:
        c->show_refinement = value != 0;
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
    case LITGL_SPECULAR:
        *value = c->phong ? LITGL_PHONG : LITGL_BLINN;
        return;
    case LITGL_BYPASS:
        *value = c->bypass ? GL_TRUE : GL_FALSE;
        return;
    case LITGL_SHADING:
        *value = c->adaptive ? LITGL_ADAPTIVE : LITGL_VERTEX;
        return;
    case LITGL_SHOW_REFINEMENT:
        *value = c->show_refinement ? GL_TRUE : GL_FALSE;
        return;
    case LITGL_TOLERANCE:
        *value = (GLint)lroundf(c->tolerance);
        return;
    case LITGL_REFINE_BUDGET:
        *value = (GLint)lroundf(c->refine_budget);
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
    case LITGL_REFINED_VERTICES: *value = (long long)atomic_load(&lgl_statistics.refined_vertices); return;
    default: lgl_state_error(&lgl_cur()->st, GL_INVALID_ENUM);
    }
}

/* The tolerance must be positive, the budget not negative; both finite. */
GLAPI void APIENTRY litglParameterf(GLenum pname, GLfloat value)
{
    lgl_context *c = lgl_cur();
    switch (pname) {
    case LITGL_TOLERANCE:
        if (!isfinite(value) || !(value > 0)) {
            lgl_state_error(&c->st, GL_INVALID_VALUE);
            return;
        }
        c->tolerance = value;
        return;
    case LITGL_REFINE_BUDGET:
        if (!isfinite(value) || !(value >= 0)) {
            lgl_state_error(&c->st, GL_INVALID_VALUE);
            return;
        }
        c->refine_budget = value;
        return;
    case LITGL_PRECISION:
    case LITGL_BYPASS:
    case LITGL_SHADING:
    case LITGL_SPECULAR:
        /* every valid value is an enum or GL_TRUE/GL_FALSE: a float outside
         * int's range (or NaN) is none, and converting it is undefined */
        if (!(value >= -2147483648.0f && value < 2147483648.0f)) {
            lgl_state_error(&c->st, GL_INVALID_ENUM);
            return;
        }
        litglParameteri(pname, (GLint)value);
        return;
    default:
        lgl_state_error(&c->st, GL_INVALID_ENUM);
    }
}

GLAPI void APIENTRY litglGetFloatv(GLenum pname, GLfloat *value)
{
    lgl_context *c = lgl_cur();
    switch (pname) {
    case LITGL_TOLERANCE: *value = c->tolerance; return;
    case LITGL_REFINE_BUDGET: *value = c->refine_budget; return;
    case LITGL_PRECISION:
    case LITGL_BYPASS:
    case LITGL_SHADING:
    case LITGL_SPECULAR: {
        GLint v = 0;
        litglGetIntegerv(pname, &v);
        *value = (GLfloat)v;
        return;
    }
    default:
        lgl_state_error(&c->st, GL_INVALID_ENUM);
    }
}
