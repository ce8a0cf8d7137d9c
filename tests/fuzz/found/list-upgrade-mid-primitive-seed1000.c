/* fuzz seeds 1000 and 1028 (open): a list compiled with an attribute new
 * to its vertex format in the middle of a glBegin/glEnd block, called
 * between the program's glBegin and glEnd.  Mesa 22.3.6 cuts its vertex
 * store at the new attribute (vbo_save's upgrade_vertex -> wrap_buffers):
 * the first node begins the primitive and is refused inside glBegin
 * (GL_INVALID_OPERATION), the second continues it without a begin, is
 * drawn, and its end leaves Mesa outside glBegin.  litgl skips the whole
 * block and stays inside.  Mesa's answers also depend on where the cut
 * falls: with the block's vertices a whole number of triangles before
 * the normal (NORMAL_AT 3) Mesa raises nothing at all and the current
 * normal comes back (0, 0, 0); with a list call compiled after such a
 * block Mesa alone crashes in glEndList (see
 * mesa-crash-upgrade-after-calllist.c), and here Mesa alone crashes in
 * OSMesaDestroyContext at the end.  Build it with -lOSMesa and with
 * -llitgl -lOSMesa and diff what the two print. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#ifndef NORMAL_AT
#define NORMAL_AT 4
#endif
static unsigned char px[64 * 64 * 4];
int main(void)
{
    setvbuf(stdout, NULL, _IONBF, 0);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    OSMesaMakeCurrent(c, px, GL_UNSIGNED_BYTE, 64, 64);
    static const float v[6][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5f, 0.5f}, {0.2f, 0.5f}};
    glNewList(11, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 6; k++) {
        if (k == NORMAL_AT)
            glNormal3f(0, 0, 1); /* new to the list's vertex format */
        glVertex2fv(v[k]);
    }
    glEnd();
    glEndList();
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glCallList(11);
    printf("after the call: 0x%x\n", glGetError()); /* Mesa 0x502 (outside glBegin), litgl 0 */
    printf("after the call: 0x%x\n", glGetError());
    glEnd();
    printf("after glEnd: 0x%x\n", glGetError()); /* both 0x502: Mesa's glEnd outside, litgl's glGetError inside */
    OSMesaDestroyContext(c);
    return 0;
}
