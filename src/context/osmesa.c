/* OSMesa binding: litgl sees every OSMesaMakeCurrent and OSMesaDestroyContext
 * of the program and keeps one litgl context per OSMesa context; a context
 * created with a share list shares litgl's display lists too;
 * OSMesaGetProcAddress hands out litgl's entry points; with LITGL_CAPTURE,
 * glFinish ends a frame.  OSMesa's own functions come from the loaded
 * libOSMesa, which litgl loads itself if the linker dropped it
 * (lgl_cached_symbol). */
#define _GNU_SOURCE
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <stdio.h>

#include "capture/capture.h"
#include "context.h"
#include "interpose.h"

typedef GLboolean (*make_current_fn)(OSMesaContext, void *, GLenum, GLsizei, GLsizei);
typedef void (*destroy_fn)(OSMesaContext);
typedef OSMESAproc (*get_proc_fn)(const char *);
typedef void (*get_integerv_fn)(GLint, GLint *);
typedef OSMesaContext (*create_fn)(GLenum, OSMesaContext);
typedef OSMesaContext (*create_ext_fn)(GLenum, GLint, GLint, GLint, OSMesaContext);
typedef OSMesaContext (*create_attribs_fn)(const int *, OSMesaContext);

static lgl_symbol_slot real_make_current, real_destroy, real_get_proc, real_get_integerv,
    real_create, real_create_ext, real_create_attribs;

#define REAL(type, slot, name) ((type)lgl_cached_symbol(&(slot), LGL_LIB_OSMESA, (name)))

/* OSMesa's own dispatch first (it is bound to OSMesa's current context
 * whatever else is loaded), then the next definition in symbol order. */
static void *osmesa_lookup(void *user, const char *name)
{
    (void)user;
    get_proc_fn gp = REAL(get_proc_fn, real_get_proc, "OSMesaGetProcAddress");
    void *p = gp ? (void *)gp(name) : NULL;
    if (!p || lgl_is_own_symbol(p))
        p = lgl_next_symbol(name);
    if (lgl_is_own_symbol(p))
        p = NULL;
    return p;
}

/* glFinish ends a frame for capture: the backend's glFinish, then the
 * current OSMesa buffer is read back. */
static void capture_finish(void)
{
    lgl_context *c = lgl_cur();
    if (c->real_finish)
        c->real_finish();
    GLint w = 0, h = 0;
    get_integerv_fn gi = REAL(get_integerv_fn, real_get_integerv, "OSMesaGetIntegerv");
    if (gi) {
        gi(OSMESA_WIDTH, &w);
        gi(OSMESA_HEIGHT, &h);
    }
    lgl_capture_frame(c, w, h);
}

static void prepare(lgl_context *c)
{
    if (lgl_capture_active() && c->gl.Finish) {
        c->real_finish = c->gl.Finish;
        c->gl.Finish = capture_finish;
    }
}

static lgl_context *osmesa_context(OSMesaContext ctx)
{
    return lgl_context_for_ws_prepared(LGL_WINSYS_OSMESA, NULL, ctx, osmesa_lookup, NULL, prepare);
}

GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type, GLsizei width,
                                              GLsizei height)
{
    make_current_fn real = REAL(make_current_fn, real_make_current, "OSMesaMakeCurrent");
    if (!real) {
        fprintf(stderr, "litgl: OSMesaMakeCurrent called but no OSMesa library is loaded\n");
        return GL_FALSE;
    }
    if (lgl_in_backend())
        return real(ctx, buffer, type, width, height);
    lgl_backend_enter();
    GLboolean ok = real(ctx, buffer, type, width, height);
    lgl_backend_leave();
    if (ok)
        lgl_context_bind(ctx ? osmesa_context(ctx) : NULL);
    return ok;
}

/* Mesa 22.3.6 crashes destroying its current context while vertices of
 * a glBegin/glEnd wait in its vertex store.  litgl draws through the
 * backend's glBegin/glEnd where a program's own commands would not leave
 * vertices waiting there (a display list's blocks), and it frees the
 * arrays it lends the backend: so before the context goes, litgl gives
 * its arrays back and flushes, if the context is current here. */
static void settle_current(OSMesaContext ctx)
{
    lgl_context *c = lgl_cur();
    if (c->winsys != LGL_WINSYS_OSMESA || c->key != (void *)ctx || !c->ready)
        return;
    lgl_arrays_settle(c);
    if (c->gl.Flush)
        c->gl.Flush();
}

GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx)
{
    destroy_fn real = REAL(destroy_fn, real_destroy, "OSMesaDestroyContext");
    if (!lgl_in_backend()) {
        settle_current(ctx);
        lgl_context_destroy_ws(LGL_WINSYS_OSMESA, ctx, true);
    }
    if (real)
        real(ctx);
}

/* Context creation: a context made with a share list shares litgl's
 * display lists too. */
static OSMesaContext shared(OSMesaContext ctx, OSMesaContext sharelist)
{
    if (ctx && sharelist && !lgl_in_backend())
        lgl_context_share_lists(osmesa_context(ctx), osmesa_context(sharelist));
    return ctx;
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist)
{
    create_fn real = REAL(create_fn, real_create, "OSMesaCreateContext");
    return real ? shared(real(format, sharelist), sharelist) : NULL;
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                      GLint accumBits, OSMesaContext sharelist)
{
    create_ext_fn real = REAL(create_ext_fn, real_create_ext, "OSMesaCreateContextExt");
    return real ? shared(real(format, depthBits, stencilBits, accumBits, sharelist), sharelist) : NULL;
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int *attribList, OSMesaContext sharelist)
{
    create_attribs_fn real = REAL(create_attribs_fn, real_create_attribs, "OSMesaCreateContextAttribs");
    return real ? shared(real(attribList, sharelist), sharelist) : NULL;
}

GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *funcName)
{
    static const char *const prefixes[] = {"gl", "OSMesa", "litgl", NULL};
    void *own = lgl_proc_override(funcName, __builtin_return_address(0), prefixes);
    if (own)
        return (OSMESAproc)own;
    get_proc_fn real = REAL(get_proc_fn, real_get_proc, "OSMesaGetProcAddress");
    return real ? real(funcName) : NULL;
}
