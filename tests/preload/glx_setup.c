/* A GLX window for the preload tests. */
#include "glx_setup.h"

#include <stdio.h>
#include <stdlib.h>

static Bool is_map_notify(Display *dpy, XEvent *e, XPointer window)
{
    (void)dpy;
    return e->type == MapNotify && e->xmap.window == (Window)window;
}

static Window make_window(Display *dpy, XVisualInfo *vi, int width, int height)
{
    Window root = RootWindow(dpy, vi->screen);
    XSetWindowAttributes wa = {
        .colormap = XCreateColormap(dpy, root, vi->visual, AllocNone),
        .event_mask = StructureNotifyMask,
    };
    Window w = XCreateWindow(dpy, root, 0, 0, (unsigned)width, (unsigned)height, 0, vi->depth, InputOutput,
                             vi->visual, CWColormap | CWEventMask | CWBorderPixel, &wa);
    XMapWindow(dpy, w);
    XEvent e;
    XIfEvent(dpy, &e, is_map_notify, (XPointer)w);
    return w;
}

bool glx_setup_window(const glx_fns *glx, glx_setup *s, int width, int height, bool context_current)
{
    *s = (glx_setup){0};
    s->dpy = XOpenDisplay(NULL);
    if (!s->dpy) {
        fprintf(stderr, "FAIL: cannot open the X display %s\n", getenv("DISPLAY") ? getenv("DISPLAY") : "(unset)");
        return false;
    }
    XVisualInfo *vi;
    GLXFBConfig config = NULL;
    if (context_current) {
        static const int attribs[] = {GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT,
                                      GLX_DOUBLEBUFFER, True, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
                                      GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 24, None};
        int n = 0;
        GLXFBConfig *configs = glx->ChooseFBConfig(s->dpy, DefaultScreen(s->dpy), attribs, &n);
        config = configs && n > 0 ? configs[0] : NULL;
        XFree(configs);
        vi = config ? glx->GetVisualFromFBConfig(s->dpy, config) : NULL;
    } else {
        int attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
                         GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 24, None};
        vi = glx->ChooseVisual(s->dpy, DefaultScreen(s->dpy), attribs);
    }
    if (!vi) {
        fprintf(stderr, "FAIL: no double-buffered RGB visual with depth\n");
        return false;
    }
    s->window = make_window(s->dpy, vi, width, height);
    s->drawable = s->window;
    if (context_current) {
        s->ctx = glx->CreateNewContext(s->dpy, config, GLX_RGBA_TYPE, NULL, True);
        s->drawable = s->ctx ? glx->CreateWindow(s->dpy, config, s->window, NULL) : 0;
    } else {
        s->ctx = glx->CreateContext(s->dpy, vi, NULL, True);
    }
    s->vi = vi;
    s->config = config;
    if (!s->ctx || !s->drawable) {
        fprintf(stderr, "FAIL: cannot create a GLX context\n");
        return false;
    }
    Bool ok = context_current ? glx->MakeContextCurrent(s->dpy, s->drawable, s->drawable, s->ctx)
                              : glx->MakeCurrent(s->dpy, s->drawable, s->ctx);
    if (!ok) {
        fprintf(stderr, "FAIL: cannot make the GLX context current\n");
        return false;
    }
    return true;
}

GLXContext glx_setup_share(const glx_fns *glx, glx_setup *s, bool context_current)
{
    GLXContext ctx = context_current ? glx->CreateNewContext(s->dpy, s->config, GLX_RGBA_TYPE, s->ctx, True)
                                     : glx->CreateContext(s->dpy, s->vi, s->ctx, True);
    if (!ctx)
        return NULL;
    Bool ok = context_current ? glx->MakeContextCurrent(s->dpy, s->drawable, s->drawable, ctx)
                              : glx->MakeCurrent(s->dpy, s->drawable, ctx);
    return ok ? ctx : NULL;
}

void glx_setup_close(const glx_fns *glx, glx_setup *s)
{
    glx->MakeCurrent(s->dpy, None, NULL);
    glx->DestroyContext(s->dpy, s->ctx);
    /* the GLXWindow of context_current holds Mesa's drawable and its
     * back buffer: left alive it is a leak (found by the sanitizer pass) */
    if (s->drawable != s->window)
        glx->DestroyWindow(s->dpy, s->drawable);
    XFree(s->vi);
    XDestroyWindow(s->dpy, s->window);
    XCloseDisplay(s->dpy);
}
