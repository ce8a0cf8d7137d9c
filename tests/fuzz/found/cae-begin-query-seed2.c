/* A litgl fuzzer reproducer (tests/fuzz): build it twice and compare what
 * the two print:
 *   cc -o repro-mesa repro.c -lOSMesa -lm
 *   cc -o repro-litgl repro.c -Lbuild/src -llitgl -lOSMesa -lm
 *   diff <(./repro-mesa) <(LD_LIBRARY_PATH=build/src ./repro-litgl)
 */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static GLfloat fz_feedback[1024];
static GLuint fz_select[512];
static void fz_show_error(int at, GLenum e) { printf("%d: error 0x%x\n", at, e); }
static void fz_show_int(int at, GLint v) { printf("%d: %d\n", at, v); }
static void fz_show_i(int at, const GLint *v, int n)
{ printf("%d:", at); for (int k = 0; k < n; k++) printf(" %d", v[k]); printf("\n"); }
static void fz_show_f(int at, const GLfloat *v, int n)
{ printf("%d:", at); for (int k = 0; k < n; k++) printf(" %.6g", v[k]); printf("\n"); }
static void fz_fill_i(GLint v[16]) { for (int k = 0; k < 16; k++) v[k] = -12345 - k; }
static void fz_fill_f(GLfloat v[16]) { for (int k = 0; k < 16; k++) v[k] = -12345.0f - (float)k; }
static void fz_bools(GLint v[16], const GLboolean b[16]) { for (int k = 0; k < 16; k++) v[k] = b[k]; }
static void fz_show_render_mode(int at, GLint n)
{ fz_show_int(at, n); if (n) { fz_show_f(at, fz_feedback, 1024); fz_show_i(at, (const GLint *)fz_select, 512); } }
static unsigned char fz_pixels[64 * 64 * 4];


int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, fz_pixels, GL_UNSIGNED_BYTE, 64, 64))
        return 2;
    glTexCoord2f((float)0x1.91926bdbb4fccp+1, (float)-0x1.53851c26e792p+0);
    glVertex4f((float)-0x1.842b8818ff15cp-1, (float)0x1.c5ad15e6b7f88p-1, (float)0x1.2d0474626fbfcp-1, (float)0x1.01f5a83fd76fap+0);
    glVertex3s(2, -2, 0);
    glPointSize((float)0x1p+1);
    glNormal3b(-30, -57, 120);
    glColor3f((float)0x1.ab6e8192418fcp-2, (float)0x1.1c00fda06297cp-1, (float)0x1.2ad7934640bp-5);
    glCallList(3);
    glColor4ub(26423, 9566, 63243, 37342);
    glEvalCoord2f((float)-0x1.3ade636910da8p-4, (float)0x1.c5e4cbfa988cep+0);
    glVertex3d(0x1.36feae39025ecp+0, 0x1.b88f8a2992bdp-1, -0x1.74ff6c21c7e99p-1);
    glEnd();
    fz_show_error(179, glGetError());
    glBegin(0x8);
    glVertex3f((float)0x1.2a126ae504896p+0, (float)0x1.c3edd162e5f2p-1, (float)0x1.176aea49deb3ap+0);
    glColor3us(3484, 963, 16714);
    glEnd();
    glLighti(0x4000, 0x1205, 12);
    glNewList(7, 0x1301);
    glBegin(0x5);
    glNormal3f((float)-0x1.d66a94077b134p-2, (float)0x1.ad3b1651405aap-1, (float)-0x1.e0980ad4fc57dp-2);
    glNormal3s(3766, -20848, 27362);
    glMultiTexCoord2f(0x84c2, (float)-0x1p+0, (float)0x1.e587a90c8bfbap-1);
    glVertex2i(1, -1);
    glVertex3s(2, -2, 1);
    glLightf(0x4000, 0x1205, (float)0x1.409d816e1afd6p+3);
    glFogCoordf((float)0x1.4003cf9c02c5cp-2);
    glPushMatrix();
    glVertex3f((float)-0x1.35d39d87d17c8p+0, (float)-0x1.ae57009291182p-1, (float)-0x1.745fab5c07c32p+0);
    glColor4ub(1520, 21470, 34993, 20673);
    glNormal3f((float)0x1.1a9970cdae2b4p-1, (float)-0x1.38480114abc24p-2, (float)0x1.856b603a5391p-1);
    glLightf(0x4000, 0x1205, (float)0x1.5dc6668a0cc34p+4);
    glEnd();
    { GLboolean b[16]; GLint v[16]; memset(b, 7, sizeof b); glGetBooleanv(0xba6, b); fz_bools(v, b); fz_show_i(200, v, 16); };
    glRasterPos3f((float)-0x1.aaac09e965f4p-4, (float)-0x1.e86fef151f68p-2, (float)0x1.138f3508ffd18p+12);
    { GLfloat v[16]; fz_fill_f(v); glGetLightfv(0x4002, 0x1203, v); fz_show_f(202, v, 16); };
    glBegin(0x6);
    glVertex2f((float)-0x1.86de0bde91c87p-1, (float)0x1.bc9eb095618b8p-2);
    glSecondaryColor3f((float)0x1.4396eca74a6dcp-2, (float)0x1.7cdb13a577e86p-2, (float)0x1.1531ccc29f3d4p-1);
    glNormal3b(115, 70, -67);
    { static const GLfloat v[4] = {(float)0x1.6984fd624686ap-2, (float)0x1.e0fdbf078e723p-1, (float)0x1.55b47a8028614p-3, (float)0x1.77da6612c3886p-2}; glMaterialfv(0x404, 0x1602, v); };
    glVertex2f((float)0x1.a01c24c2c869p-1, (float)0x1.92c8f47ef3d1p-2);
    fz_show_int(209, (GLint)glGenLists(1));
    glVertex3f((float)0x1.7e2bb4e0355p-3, (float)-0x1.a28fa8fffe9ep-2, (float)-0x1.990a1c5ae2218p-2);
    glVertex2f((float)0x1.fb142a8d3fa88p-1, (float)-0x1.1877b293d7a94p+0);
    glNormal3b(80, -45, -1);
    glNormal3f((float)-0x1.38d8e330386b1p-2, (float)-0x1.30a7da3ed1ff2p-1, (float)-0x1.7993d217e7b24p-2);
    glVertex4f((float)-0x1.73891c84a8769p+0, (float)-0x1.5ffc90e343477p+0, (float)-0x1.4250202ea0cb3p+0, (float)0x1.b66035828899p+0);
    glNormal3f((float)0x1.2655ebeac80cep-1, (float)-0x1.6c2f0d4ea8ab2p-1, (float)-0x1.201ad7e5270bcp-2);
    glNormal3s(-695, 13989, 173);
    glVertex4f((float)-0x1.08f128b3db70dp+0, (float)0x1.1ab052c588dfcp+0, (float)0x1.4d65b38950f7p-3, (float)0x1.c68b82ffc7137p+0);
    glColorMaterial(0x408, 0x1201);
    glNormal3b(-120, 118, -105);
    { static const GLfloat m[16] = {(float)-0x1.10b09e583ff0bp-1, (float)-0x1.9069bf8b4dc6dp-4, (float)-0x1.585ffddae13b5p-2, (float)0x0p+0, (float)-0x1.139d0894c0751p-3, (float)0x1.8d8208688a1e4p-1, (float)-0x1.9b563b4ebc92ep-7, (float)0x0p+0, (float)-0x1.d51b6a5c61ffap-1, (float)-0x1.13e99fd97ba63p-3, (float)0x1.7d7baed400cb7p+0, (float)0x0p+0, (float)-0x1.12ac6f72e9b6p-4, (float)-0x1.a452597965adp-3, (float)-0x1.4885c85291284p-1, (float)0x1p+0}; glLoadMatrixf(m); };
    glNormal3s(32397, -31984, 30099);
    { GLint v[16]; fz_fill_i(v); glGetIntegerv(0xdd3, v); fz_show_i(222, v, 16); };
    glEnd();
    glEndList();
    glRenderMode(GL_RENDER);
    glFinish();
    for (int k = 0; k < 8; k++) fz_show_error(-1, glGetError());
    for (int y = 0; y < 64; y++) {
        printf("row %2d", y);
        for (int i = 0; i < 64 * 4; i++) printf(" %02x", fz_pixels[y * 64 * 4 + i]);
        printf("\n");
    }
    OSMesaDestroyContext(ctx);
    return 0;
}
