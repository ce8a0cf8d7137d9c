#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
static unsigned char px[64*64*4];
int main(int argc, char **argv)
{
    int v = atoi(argv[1]);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    OSMesaMakeCurrent(ctx, px, GL_UNSIGNED_BYTE, 64, 64);
    glNewList(9, argc > 2 ? GL_COMPILE : GL_COMPILE_AND_EXECUTE);
    if (v & 1) { glBegin(GL_TRIANGLES); glVertex3f(0,0,0); glEnd(); }
    if (v & 2) { glBegin(GL_TRIANGLES); glEvalPoint2(4, 0); glEnd(); }
    if (v & 4) glCallList(12);
    if (v & 8) glRasterPos3f(0,0,0);
    glEndList();
    glFinish();
    printf("ok %d\n", v);
    return 0;
}
