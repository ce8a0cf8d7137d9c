/* A program linked to no GL library at all: like waffle (piglit), epoxy or
 * Python's ctypes it dlopens the GL libraries RTLD_LOCAL and dlsyms every
 * function, window system and GL alike, through the library's handle.
 *
 *   --api osmesa  libOSMesa.so.8
 *   --api egl     libEGL.so.1 and libOpenGL.so.0 (surfaceless pbuffer)
 *   --api glx     libGL.so.1 (a window on $DISPLAY)
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>

#include "egl_setup.h"
#include "glx_setup.h"
#include "prog.h"

static void *open_lib(const char *name)
{
    void *h = dlopen(name, RTLD_LAZY | RTLD_LOCAL);
    if (!h)
        fprintf(stderr, "FAIL: dlopen(%s): %s\n", name, dlerror());
    return h;
}

static void *sym_lookup(void *handle, const char *name) { return dlsym(handle, name); }

/* dlsym every name into fns; false if one is missing. */
static bool sym_all(void *handle, const char *const *names, void **fns, int n)
{
    bool ok = true;
    for (int i = 0; i < n; i++) {
        fns[i] = dlsym(handle, names[i]);
        if (!fns[i]) {
            fprintf(stderr, "FAIL: dlsym(%s): %s\n", names[i], dlerror());
            ok = false;
        }
    }
    return ok;
}

typedef OSMesaContext (*create_ext_fn)(GLenum, GLint, GLint, GLint, OSMesaContext);
typedef GLboolean (*make_current_fn)(OSMesaContext, void *, GLenum, GLsizei, GLsizei);
typedef void (*destroy_fn)(OSMesaContext);

static int run_osmesa(const prog_options *o)
{
    void *h = open_lib("libOSMesa.so.8");
    static const char *const names[] = {"OSMesaCreateContextExt", "OSMesaMakeCurrent", "OSMesaDestroyContext",
                                        "OSMesaGetProcAddress"};
    void *fns[4];
    if (!h || !sym_all(h, names, fns, 4))
        return 1;
    unsigned char *buffer = malloc((size_t)o->width * (size_t)o->height * 4);
    OSMesaContext ctx = ((create_ext_fn)fns[0])(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!buffer || !ctx || !((make_current_fn)fns[1])(ctx, buffer, GL_UNSIGNED_BYTE, o->width, o->height)) {
        fprintf(stderr, "FAIL: cannot make an OSMesa context current\n");
        return 1;
    }
    lit_gl gl;
    if (!lit_gl_load(&gl, sym_lookup, h))
        return 1;
    /* The interposed ones must be litgl's; OSMesaCreateContextExt too. */
    int status = prog_check_sources(o, &gl, names, fns, 4);
    for (int f = 0; f < o->frames; f++) {
        prog_draw(o, &gl, 0);
        gl.Finish();
    }
    unsigned char *pixels = prog_read(&gl, o->width, o->height);
    status |= pixels ? prog_write(o, pixels) : 1;
    ((make_current_fn)fns[1])(NULL, NULL, 0, 0, 0);
    ((destroy_fn)fns[2])(ctx);
    free(buffer);
    return status;
}

static int run_egl(const prog_options *o)
{
    void *egl_lib = open_lib("libEGL.so.1"), *gl_lib = open_lib("libOpenGL.so.0");
    static const char *const names[] = {
        "eglGetProcAddress", "eglInitialize", "eglBindAPI", "eglChooseConfig", "eglCreateContext",
        "eglCreatePbufferSurface", "eglMakeCurrent", "eglSwapBuffers", "eglDestroySurface",
        "eglDestroyContext", "eglTerminate", "eglGetError",
    };
    egl_fns egl;
    _Static_assert(sizeof egl == sizeof names / sizeof names[0] * sizeof(void *), "one name per member");
    if (!egl_lib || !gl_lib || !sym_all(egl_lib, names, (void **)&egl, 12))
        return 1;
    egl_setup s;
    EGLContext ctx;
    EGLSurface surface;
    if (!egl_setup_display(&egl, &s) || !egl_setup_context(&egl, &s, EGL_NO_CONTEXT, o->width, o->height, &ctx, &surface))
        return 1;
    if (!egl.MakeCurrent(s.dpy, surface, surface, ctx)) {
        fprintf(stderr, "FAIL: eglMakeCurrent\n");
        return 1;
    }
    lit_gl gl;
    if (!lit_gl_load(&gl, sym_lookup, gl_lib))
        return 1;
    const char *checked[] = {"eglMakeCurrent", "eglGetProcAddress", "eglSwapBuffers", "eglCreateContext"};
    void *fns[] = {(void *)egl.MakeCurrent, (void *)egl.GetProcAddress, (void *)egl.SwapBuffers,
                   (void *)egl.CreateContext};
    int status = prog_check_sources(o, &gl, checked, fns, 4);
    unsigned char *pixels = NULL;
    for (int f = 0; f < o->frames; f++) {
        prog_draw(o, &gl, 0);
        if (f == o->frames - 1)
            pixels = prog_read(&gl, o->width, o->height);
        egl.SwapBuffers(s.dpy, surface);
    }
    status |= pixels ? prog_write(o, pixels) : 1;
    egl.MakeCurrent(s.dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    egl.DestroySurface(s.dpy, surface);
    egl.DestroyContext(s.dpy, ctx);
    egl.Terminate(s.dpy);
    return status;
}

static int run_glx(const prog_options *o)
{
    void *h = open_lib("libGL.so.1");
    static const char *const names[] = {
        "glXChooseVisual", "glXCreateContext", "glXMakeCurrent", "glXChooseFBConfig",
        "glXGetVisualFromFBConfig", "glXCreateNewContext", "glXCreateWindow", "glXMakeContextCurrent",
        "glXSwapBuffers", "glXDestroyContext", "glXDestroyWindow",
    };
    glx_fns glx;
    _Static_assert(sizeof glx == sizeof names / sizeof names[0] * sizeof(void *), "one name per member");
    if (!h || !sym_all(h, names, (void **)&glx, 11))
        return 1;
    glx_setup s;
    if (!glx_setup_window(&glx, &s, o->width, o->height, o->context_current))
        return 1;
    lit_gl gl;
    if (!lit_gl_load(&gl, sym_lookup, h))
        return 1;
    const char *checked[] = {"glXMakeCurrent", "glXMakeContextCurrent", "glXSwapBuffers", "glXCreateContext"};
    void *fns[] = {(void *)glx.MakeCurrent, (void *)glx.MakeContextCurrent, (void *)glx.SwapBuffers,
                   (void *)glx.CreateContext};
    int status = prog_check_sources(o, &gl, checked, fns, 4);
    unsigned char *pixels = NULL;
    for (int f = 0; f < o->frames; f++) {
        prog_draw(o, &gl, 0);
        if (f == o->frames - 1) {
            gl.ReadBuffer(GL_BACK);
            pixels = prog_read(&gl, o->width, o->height);
        }
        glx.SwapBuffers(s.dpy, s.drawable);
    }
    status |= pixels ? prog_write(o, pixels) : 1;
    glx_setup_close(&glx, &s);
    return status;
}

/* glibc's dlsym and dlopen depend on who calls them: RTLD_NEXT means
 * "after the caller", and dlopen searches the caller's RUNPATH.  litgl's
 * dlsym and dlopen must keep the program the caller. */
static int check_caller_kept(const prog_options *o)
{
    int status = 0;
    if (o->plugin) {
        /* Found only through this program's RUNPATH ($ORIGIN). */
        void *h = dlopen(o->plugin, RTLD_NOW | RTLD_LOCAL);
        int (*answer)(void) = h ? (int (*)(void))dlsym(h, "preload_plugin_answer") : NULL;
        if (!answer || answer() != 42) {
            fprintf(stderr, "FAIL: dlopen(%s) through the program's RUNPATH: %s\n", o->plugin,
                    h ? "no preload_plugin_answer" : dlerror());
            status = 1;
        } else {
            printf("dlopen(%s) found it through the program's RUNPATH\n", o->plugin);
        }
    }
    /* The program is first in symbol order; under LD_PRELOAD litgl comes
     * next: both lookups must find litgl's entry point. */
    const char *names[] = {"dlsym(RTLD_NEXT, glLightfv)", "dlsym(RTLD_DEFAULT, glLightfv)"};
    void *fns[] = {dlsym(RTLD_NEXT, "glLightfv"), dlsym(RTLD_DEFAULT, "glLightfv")};
    return status | prog_check_sources(o, NULL, names, fns, 2);
}

int main(int argc, char **argv)
{
    prog_options o;
    int status = prog_parse(argc, argv, &o, " --api osmesa|egl|glx [--context-current] [--plugin NAME]");
    if (status >= 0)
        return status;
    if (check_caller_kept(&o))
        return 1;
    if (o.api && strcmp(o.api, "osmesa") == 0)
        return run_osmesa(&o);
    if (o.api && strcmp(o.api, "egl") == 0)
        return run_egl(&o);
    if (o.api && strcmp(o.api, "glx") == 0)
        return run_glx(&o);
    fprintf(stderr, "dlopen: --api osmesa, egl or glx\n");
    return 2;
}
