/* fuzz seeds 400016 and 400042 (open; glRenderMode excluded from list
 * bodies in the generator): Mesa 22.3.6 runs the glBegin/glEnd blocks of
 * a GL_COMPILE_AND_EXECUTE list when the vertex list holding them is
 * closed (vbo_save's compile_vertex_list loops them back), that is at the
 * next compiled command that is not a vertex attribute, at glEndList, or
 * when its vertex store wraps; commands that are not compiled
 * (glRenderMode, glFeedbackBuffer, glGet*, glGetError) run before.
 * litgl runs each block at its glEnd.  So Mesa feeds back the points drawn
 * before glRenderMode(GL_FEEDBACK) (count 6 here, litgl 0), and the
 * current colour read after the block is still the one before it (Mesa
 * 1 1 1, litgl 1 0 0).  Build it with -lOSMesa and with -llitgl -lOSMesa
 * and diff what the two print. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
static unsigned char px[64 * 64 * 4];
static GLfloat fb[256];
int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    OSMesaMakeCurrent(c, px, GL_UNSIGNED_BYTE, 64, 64);
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    glColor3f(1, 0, 0);
    glVertex2f(0.1f, 0.2f);
    glVertex2f(0.3f, 0.4f);
    glEnd();
    GLfloat col[4];
    glGetFloatv(GL_CURRENT_COLOR, col);
    printf("current colour after the block: %g %g %g\n", col[0], col[1], col[2]);
    glFeedbackBuffer(256, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glShadeModel(GL_FLAT); /* compiled: Mesa runs the block now */
    glEndList();
    printf("feedback values: %d\n", glRenderMode(GL_RENDER));
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(c);
    return 0;
}
