/* Mesa 22.3.6 alone (softpipe and llvmpipe) crashes in glEndList when a
 * list call was compiled earlier in the list and, between glBegin and
 * glEnd, an attribute new to the list's vertex format (or a larger size
 * of one, glColor3f then glColor4f) comes while a primitive is unfinished.
 * Found by fuzz-run --mesa-failure 1, 6 and 7 (half the skipped sequences).
 *   cc -o crash mesa-crash-upgrade-after-calllist.c -lOSMesa
 *   for v in 0 1 2 3 4 5 6; do ./crash $v; echo "$v: $?"; done
 * 0..3 crash (139); 4 (a finished triangle first), 5 (the colour set
 * before glBegin) and 6 (no list call) do not. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
static unsigned char px[64 * 64 * 4];
int main(int argc, char **argv)
{
    int v = argc > 1 ? atoi(argv[1]) : 0;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    OSMesaMakeCurrent(ctx, px, GL_UNSIGNED_BYTE, 64, 64);
    glNewList(10, GL_COMPILE);
    if (v != 6)
        glCallList(3);
    if (v == 5)
        glColor3f(1, 1, 1);
    glBegin(v == 1 ? GL_LINE_STRIP : GL_TRIANGLES);
    glVertex2f(0, 0);
    if (v == 4) {
        glVertex2f(1, 0);
        glVertex2f(0, 1);
    }
    if (v == 2)
        glColor3f(1, 0, 0);
    if (v == 3)
        glMaterialf(GL_FRONT, GL_SHININESS, 3);
    glColor4f(1, 1, 1, 1);
    glVertex2f(1, 0);
    glVertex2f(0, 1);
    glEnd();
    glEndList();
    printf("ok %d\n", v);
    return 0;
}
