/* A program linked to libGL (GLX): draws lit_scene into a double-buffered
 * window, ending each frame with glXSwapBuffers.  --lookup gpa / gpa-arb
 * take the GL functions from glXGetProcAddress / glXGetProcAddressARB;
 * --context-current binds with glXMakeContextCurrent. */
#include <stdio.h>

#include "glx_setup.h"
#include "prog.h"

static void *gpa_lookup(void *user, const char *name)
{
    (void)user;
    return (void *)glXGetProcAddress((const GLubyte *)name);
}

static void *gpa_arb_lookup(void *user, const char *name)
{
    (void)user;
    return (void *)glXGetProcAddressARB((const GLubyte *)name);
}

int main(int argc, char **argv)
{
    prog_options o;
    int status = prog_parse(argc, argv, &o, " [--context-current]");
    if (status >= 0)
        return status;
    const glx_fns glx = {
        glXChooseVisual, glXCreateContext, glXMakeCurrent, glXChooseFBConfig, glXGetVisualFromFBConfig,
        glXCreateNewContext, glXCreateWindow, glXMakeContextCurrent, glXSwapBuffers, glXDestroyContext,
        glXDestroyWindow,
    };
    glx_setup s;
    if (!glx_setup_window(&glx, &s, o.width, o.height, o.context_current))
        return 1;
    lit_gl gl;
    void *(*lookup)(void *, const char *) = o.lookup == LOOKUP_GPA       ? gpa_lookup
                                            : o.lookup == LOOKUP_GPA_ARB ? gpa_arb_lookup
                                                                         : prog_direct_lookup;
    if (!lit_gl_load(&gl, lookup, NULL))
        return 1;
    const char *names[] = {"glXMakeCurrent", "glXMakeContextCurrent", "glXSwapBuffers", "glXGetProcAddressARB"};
    void *fns[] = {(void *)glXMakeCurrent, (void *)glXMakeContextCurrent, (void *)glXSwapBuffers,
                   (void *)glXGetProcAddressARB};
    status = prog_check_sources(&o, &gl, names, fns, 4);

    /* --share: the list is compiled in the first context and called from a
     * second one created with it as its share list. */
    GLuint list = prog_compile(&o, &gl);
    GLXContext first = s.ctx;
    if (o.share) {
        s.ctx = glx_setup_share(&glx, &s, o.context_current);
        if (!s.ctx) {
            fprintf(stderr, "FAIL: cannot make a sharing GLX context current\n");
            return 1;
        }
    }
    unsigned char *pixels = NULL;
    for (int f = 0; f < o.frames; f++) {
        prog_draw(&o, &gl, list);
        if (f == o.frames - 1) {
            gl.ReadBuffer(GL_BACK);
            pixels = prog_read(&gl, o.width, o.height);
        }
        glx.SwapBuffers(s.dpy, s.drawable);
    }
    status |= pixels ? prog_write(&o, pixels) : 1;
    if (s.ctx != first)
        glx.DestroyContext(s.dpy, first);
    glx_setup_close(&glx, &s);
    return status;
}
