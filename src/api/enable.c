/* glEnable/glDisable/glIsEnabled, the glGet* litgl answers, glGetError,
 * glCullFace. */
#include "api.h"
#include "backend.h"

/* GL_LIGHTING and GL_COLOR_MATERIAL belong to litgl: the backend keeps them
 * off (unless bypassed), so that a lit draw is an unlit draw to it. */
static bool owned_by_litgl(GLenum cap) { return cap == GL_LIGHTING || cap == GL_COLOR_MATERIAL; }

/* The client arrays Mesa's compatibility context also takes through
 * glEnable/glDisable/glIsEnabled, as glEnableClientState would (README:
 * leniency kept).  litgl's own arrays must follow, or such a draw would
 * reach the backend unlit. */
static bool is_client_array(GLenum cap)
{
    switch (cap) {
    case GL_VERTEX_ARRAY: case GL_NORMAL_ARRAY: case GL_COLOR_ARRAY: case GL_INDEX_ARRAY:
    case GL_TEXTURE_COORD_ARRAY: case GL_EDGE_FLAG_ARRAY: case GL_FOG_COORD_ARRAY:
    case GL_SECONDARY_COLOR_ARRAY:
        return true;
    default:
        return false;
    }
}

static void set_enable(GLenum cap, bool on)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    if (is_client_array(cap))
        lgl_state_client_state(&c->st, cap, on);
    lgl_restart_note(c, cap, on);
    if (cap >= GL_TEXTURE_GEN_S && cap <= GL_TEXTURE_GEN_Q) {
        /* litgl's two-sided pass-through program cannot do texgen: it
         * needs to know when the program uses it. */
        unsigned bit = 1u << (cap - GL_TEXTURE_GEN_S);
        unsigned *t = &c->st.texgen[c->st.active_texture < LGL_MAX_TEXTURE_UNITS ? c->st.active_texture : 0];
        *t = on ? *t | bit : *t & ~bit;
    }
    bool tracked = lgl_state_set_enable(&c->st, cap, on);
    if (tracked && owned_by_litgl(cap)) {
        if (c->bypass)
            (on ? c->gl.Enable : c->gl.Disable)(cap);
        else if (cap == GL_COLOR_MATERIAL && on)
            c->gl.Materialfv(c->st.cm_face, c->st.cm_mode, c->st.color);
        return;
    }
    (on ? c->gl.Enable : c->gl.Disable)(cap);
    if (on && (cap == GL_VERTEX_PROGRAM_ARB || cap == GL_FRAGMENT_PROGRAM_ARB)) {
        c->fragment_program_seen = c->fragment_program_seen || cap == GL_FRAGMENT_PROGRAM_ARB;
        lgl_backend_material_follow(c);
    }
}

void lgl_h_glEnable(GLenum cap) { set_enable(cap, true); }
void lgl_h_glDisable(GLenum cap) { set_enable(cap, false); }

GLboolean lgl_h_glIsEnabled(GLenum cap)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c) || lgl_cae_refuse(c))
        return GL_FALSE;
    /* Bypassed, the backend's own lists run without litgl seeing them:
     * its answer is the one that holds. */
    bool on;
    if (!c->bypass && lgl_state_is_enabled(&c->st, cap, &on))
        return on ? GL_TRUE : GL_FALSE;
    return c->gl.IsEnabled(cap);
}

void lgl_h_glCullFace(GLenum mode)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) {
        if (lgl_api_settle(c, GL_INVALID_ENUM))
            c->gl.CullFace(mode);
        return;
    }
    c->st.cull_mode = mode;
    c->gl.CullFace(mode);
}

/* The glGet answers the backend cannot give: litgl's owned enables and
 * its display lists. */
static bool own_answer(lgl_context *c, GLenum pname, double *v)
{
    bool on;
    if (c->bypass)
        return false;
    switch (pname) {
    case GL_LIST_INDEX: *v = c->dl.compiling ? c->dl.name : 0; return true;
    case GL_LIST_MODE: *v = c->dl.compiling ? (c->dl.execute ? GL_COMPILE_AND_EXECUTE : GL_COMPILE) : 0; return true;
    case GL_LIST_BASE: *v = c->dl.base; return true;
    case GL_MAX_LIST_NESTING: *v = LGL_MAX_LIST_NESTING; return true;
    default: break;
    }
    if (!owned_by_litgl(pname) || !lgl_state_is_enabled(&c->st, pname, &on))
        return false;
    *v = on ? 1.0 : 0.0;
    return true;
}

void lgl_h_glGetBooleanv(GLenum pname, GLboolean *data)
{
    lgl_context *c = lgl_cur();
    double v;
    if (!lgl_api_outside_begin(c))
        return;
    if (own_answer(c, pname, &v))
        data[0] = v != 0.0 ? GL_TRUE : GL_FALSE;
    else
        c->gl.GetBooleanv(pname, data);
}

void lgl_h_glGetIntegerv(GLenum pname, GLint *data)
{
    lgl_context *c = lgl_cur();
    double v;
    if (!lgl_api_outside_begin(c))
        return;
    if (own_answer(c, pname, &v)) /* unsigned state (glListBase) keeps its bits, as Mesa */
        data[0] = v >= 2147483648.0 && v < 4294967296.0 ? (GLint)(GLuint)v : lgl_trunc_to_int(v);
    else
        c->gl.GetIntegerv(pname, data);
}

void lgl_h_glGetFloatv(GLenum pname, GLfloat *data)
{
    lgl_context *c = lgl_cur();
    double v;
    if (!lgl_api_outside_begin(c))
        return;
    if (own_answer(c, pname, &v))
        data[0] = (GLfloat)v;
    else
        c->gl.GetFloatv(pname, data);
}

void lgl_h_glGetDoublev(GLenum pname, GLdouble *data)
{
    lgl_context *c = lgl_cur();
    double v;
    if (!lgl_api_outside_begin(c))
        return;
    if (own_answer(c, pname, &v))
        data[0] = v;
    else
        c->gl.GetDoublev(pname, data);
}

/* litgl's latched error first, then the backend's.  Between glBegin and
 * glEnd it is Mesa's: 0, with GL_INVALID_OPERATION recorded for after
 * glEnd unless an error is pending already (which stays the first). */
GLenum lgl_h_glGetError(void)
{
    lgl_context *c = lgl_cur();
    if (c->st.in_begin && !c->bypass) {
        if (c->st.error != GL_NO_ERROR)
            return GL_NO_ERROR;
        if (!c->imm.buffering)
            return c->gl.GetError(); /* the backend is inside its glBegin too */
        GLenum pending = c->gl.GetError();
        lgl_state_error(&c->st, pending != GL_NO_ERROR ? pending : GL_INVALID_OPERATION);
        return GL_NO_ERROR;
    }
    if (lgl_cae_refuse(c)) /* Mesa inside its glBegin: 0, the error kept (cae_window.h) */
        return GL_NO_ERROR;
    GLenum e = c->st.error;
    if (e != GL_NO_ERROR) {
        /* The latch holds the first error: what the backend recorded
         * since is dropped, as GL drops every error after the first. */
        c->st.error = GL_NO_ERROR;
        c->gl.GetError();
        return e;
    }
    return c->gl.GetError();
}
