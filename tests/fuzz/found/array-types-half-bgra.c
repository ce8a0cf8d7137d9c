/* Array pointers Mesa 22.3.6 accepts and litgl refuses (fuzz seeds 1027
 * and others): GL_HALF_FLOAT for every array, GL_INT_2_10_10_10_REV
 * vertices, GL_BGRA colours and secondary colours of unsigned bytes,
 * secondary colours of size 4 (and GL_INVALID_OPERATION for GL_BGRA of
 * floats).  litgl's gather reads none of these, so accepting them needs
 * the conversions in src/vertex/gather.c first.  Build it with -lOSMesa
 * and with -llitgl -lOSMesa and diff what the two print. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdio.h>
static unsigned char px[64 * 64 * 4];
static float buf[64];
#define E(tag) printf("%s: 0x%x\n", tag, glGetError())
int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    OSMesaMakeCurrent(c, px, GL_UNSIGNED_BYTE, 64, 64);
    glSecondaryColorPointer(4, GL_INT, 0, buf); E("secondary size 4");
    glSecondaryColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, buf); E("secondary bgra");
    glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, buf); E("colour bgra");
    glColorPointer(GL_BGRA, GL_FLOAT, 0, buf); E("colour bgra float");
    glVertexPointer(3, GL_HALF_FLOAT, 0, buf); E("vertex half");
    glVertexPointer(4, GL_INT_2_10_10_10_REV, 0, buf); E("vertex 2_10_10_10");
    glNormalPointer(GL_HALF_FLOAT, 0, buf); E("normal half");
    glTexCoordPointer(2, GL_HALF_FLOAT, 0, buf); E("texcoord half");
    glFogCoordPointer(GL_HALF_FLOAT, 0, buf); E("fog half");
    glColorPointer(3, GL_HALF_FLOAT, 0, buf); E("colour half");
    return 0;
}
