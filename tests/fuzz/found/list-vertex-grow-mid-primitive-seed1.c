/* fuzz seed 1 (excluded from the generator): a list whose glBegin/glEnd
 * block grows the position (glVertex3s, then glVertex4f) after its first
 * vertex, called between the program's glBegin and glEnd.  The growth is
 * the cut of Mesa's vertex store that list-upgrade-mid-primitive-seed1000.c
 * shows for a new attribute (vbo_save's upgrade_vertex; with the edge
 * flag set before the first vertex): afterwards Mesa 22.3.6 alone stays
 * inside a glBegin no glEnd ends, glGetError answers 0 after glEnd, a
 * second glEnd and a glEndList, and glEnable(GL_LIGHTING) is refused,
 * until a glBegin/glEnd of the program's own (litgl: 0x502 for each, and
 * the glEnable taken).  Build it with -lOSMesa and with -llitgl -lOSMesa
 * and diff what the two print. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
static unsigned char px[64 * 64 * 4];
int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    OSMesaMakeCurrent(c, px, GL_UNSIGNED_BYTE, 64, 64);
    glNewList(10, GL_COMPILE);
    glBegin(GL_LINES);
    glEdgeFlag(GL_FALSE);
    glVertex3s(2, -1, 2);
    glVertex4f(0.5f, 0.6f, -0.5f, 2.0f); /* the position grows mid-primitive */
    glEnd();
    glEndList();
    glBegin(GL_LINE_LOOP);
    glCallList(10);
    glEnd();
    printf("after glEnd: 0x%x\n", glGetError());
    glEnd();
    printf("after a second glEnd: 0x%x\n", glGetError()); /* GL: 0x502 */
    glEndList();
    printf("after glEndList: 0x%x\n", glGetError()); /* GL: 0x502 */
    glEnable(GL_LIGHTING);
    printf("lighting %d, error 0x%x\n", glIsEnabled(GL_LIGHTING), glGetError()); /* Mesa 0 */
    glBegin(GL_POINTS);
    glEnd();
    printf("after a glBegin/glEnd: 0x%x\n", glGetError()); /* Mesa 0x502 */
    OSMesaDestroyContext(c);
    return 0;
}
