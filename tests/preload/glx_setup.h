/* A double-buffered GLX window, shared by glx.c and dlopen.c; the GLX
 * functions come through a table so that dlopen.c can dlsym them. */
#ifndef PRELOAD_GLX_SETUP_H
#define PRELOAD_GLX_SETUP_H

#include <GL/glx.h>
#include <stdbool.h>

typedef struct glx_fns {
    XVisualInfo *(*ChooseVisual)(Display *, int, int *);
    GLXContext (*CreateContext)(Display *, XVisualInfo *, GLXContext, Bool);
    Bool (*MakeCurrent)(Display *, GLXDrawable, GLXContext);
    GLXFBConfig *(*ChooseFBConfig)(Display *, int, const int *, int *);
    XVisualInfo *(*GetVisualFromFBConfig)(Display *, GLXFBConfig);
    GLXContext (*CreateNewContext)(Display *, GLXFBConfig, int, GLXContext, Bool);
    GLXWindow (*CreateWindow)(Display *, GLXFBConfig, Window, const int *);
    Bool (*MakeContextCurrent)(Display *, GLXDrawable, GLXDrawable, GLXContext);
    void (*SwapBuffers)(Display *, GLXDrawable);
    void (*DestroyContext)(Display *, GLXContext);
    void (*DestroyWindow)(Display *, GLXWindow);
} glx_fns;

typedef struct glx_setup {
    Display *dpy;
    XVisualInfo *vi;      /* the context's visual */
    GLXFBConfig config;   /* with context_current */
    Window window;
    GLXDrawable drawable; /* the window, or its GLXWindow */
    GLXContext ctx;
} glx_setup;

/* Open $DISPLAY, map a width x height window and make a context current
 * on it: glXCreateContext + glXMakeCurrent, or with context_current
 * glXCreateNewContext + glXCreateWindow + glXMakeContextCurrent.  False
 * with a message on stderr. */
bool glx_setup_window(const glx_fns *glx, glx_setup *s, int width, int height, bool context_current);
/* A second context sharing with s->ctx, made current on s->drawable the
 * way glx_setup_window did; NULL on failure. */
GLXContext glx_setup_share(const glx_fns *glx, glx_setup *s, bool context_current);
void glx_setup_close(const glx_fns *glx, glx_setup *s);

#endif
