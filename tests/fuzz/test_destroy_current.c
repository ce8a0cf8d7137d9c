/* A context destroyed while it is current, after drawing (what most
 * OSMesa programs do at their end).  litgl lends its immediate-mode
 * arrays to the backend after a glBegin/glEnd; it freed them before
 * OSMesaDestroyContext handed the context to Mesa, which then crashed
 * (found while reducing fuzz seed 400016; the fuzzer's executor unbound
 * its context first).  Mesa alone crashes there too after a plain
 * glBegin/glEnd (its vertex store not flushed); litgl's lists and lit
 * draws led it there where Mesa alone does not go.  Built twice: linked
 * to litgl and to OSMesa alone (MESA_ALONE: without the two cases Mesa
 * crashes on).  Each case runs in a context of its own; a crash fails the test. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>

static unsigned char pixels[16 * 16 * 4];

static void immediate(void)
{
    glBegin(GL_POINTS);
    glColor3f(1, 0, 0);
    glVertex2f(0.1f, 0.2f);
    glEnd();
}

#ifndef MESA_ALONE
static void lit_immediate(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(0, 1);
    glEnd();
}
#endif

static void compile_and_execute(void)
{
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    glNormal3f(1, 0, 0);
    glVertex2f(0.1f, 0.2f);
    glEnd();
    glEndList();
}

static void called_list(void)
{
    glNewList(1, GL_COMPILE);
    immediate();
    glEndList();
    glCallList(1);
}

int main(void)
{
    setvbuf(stdout, NULL, _IONBF, 0);
    static const struct {
        const char *name;
        void (*draw)(void);
    } cases[] = {
#ifndef MESA_ALONE /* Mesa 22.3.6 alone crashes on these two */
        {"immediate", immediate},
        {"lit immediate", lit_immediate},
#endif
                 {"compile and execute", compile_and_execute},
                 {"called list", called_list}};
    int bad = 0;
    for (unsigned k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
        if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 16, 16)) {
            fprintf(stderr, "no OSMesa context\n");
            return 1;
        }
        cases[k].draw();
        GLenum e = glGetError();
        OSMesaDestroyContext(ctx); /* still current */
        if (e != GL_NO_ERROR) {
            fprintf(stderr, "FAIL %s: error 0x%x\n", cases[k].name, e);
            bad++;
        } else {
            printf("ok %s\n", cases[k].name);
        }
    }
    return bad ? 1 : 0;
}
