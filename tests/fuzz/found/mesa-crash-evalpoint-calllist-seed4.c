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
    glVertex4f((float)-0x1.5f0793cd19d2fp-1, (float)0x1.913513d09444cp-2, (float)-0x1.2e37f57e8e348p-2, (float)0x1.93177150fe50cp+0);
    glColor4f((float)0x1.fa22a84760c7ap-2, (float)0x1.351ce5bd9a3dcp-1, (float)0x1.74a2834c73963p-1, (float)0x1.7e03fd22e7df5p-1);
    glFogCoordf((float)0x1.5c56aa6f93d9p+0);
    glEvalPoint2(14, -1);
    glLightModeli(0xb52, 1);
    glColor3f((float)0x1.9bfe8c062cdf9p-1, (float)0x1.fc9735355cabp-4, (float)0x1.368035ecd67c8p-4);
    glColor4b(46844, 53786, 46632, 58823);
    glNormal3s(14248, 22358, -5612);
    glVertex3f((float)0x1.ed6dd4e00db08p-1, (float)0x1.a8ce91f670c9p-2, (float)-0x1.053c8ea247b91p+0);
    glVertex3f((float)-0x1.c4e05a6dce778p-2, (float)0x1.34368a412addp-4, (float)0x1.dd7233c88307p-3);
    glEvalPoint1(1);
    glEvalCoord2f((float)0x1.640693267a5b6p-1, (float)0x1.10155c34577f8p+0);
    glColor4ub(60189, 54086, 57289, 28898);
    glVertex2f((float)0x1.bfa1f88f0d4d4p-1, (float)0x1.07339de3cbc64p+0);
    glMultiTexCoord2f(0x84c1, (float)-0x1.fffffep+127, (float)-0x1.8319a9e69153p-1);
    glEnd();
    fz_show_error(1969, glGetError());
    glNewList(9, 0x1301);
    glBegin(0x4);
    glVertex3f((float)-0x1.644fc5f21ab16p-1, (float)0x1.6be90d4896796p+0, (float)-0x1.2abc97fd189ep-2);
    glVertex3f((float)0x1.0b3ee146ef458p-1, (float)0x1.82508769e0f18p-3, (float)0x1.5824f6e03b98p+0);
    glEvalPoint2(4, 0);
    glEdgeFlag(1);
    glLightModeli(0xb52, 0);
    glNormal3b(69, 70, 13);
    glVertex3d(-0x1.743ad6f1c7f08p+0, -0x1.0e370fd76e0a6p+0, -0x1.b3fdc8edcd8cp-2);
    glFogCoordf((float)0x1.d38383d2ac0b1p-1);
    fz_show_int(1980, (GLint)glGenLists(1));
    glColor3us(12792, 49236, 12033);
    glFogCoordf((float)0x1p+16);
    glEvalPoint2(4, 11);
    glNormal3f((float)-0x1.e128013ecf25p-1, (float)0x1.f2f506cb63208p-3, (float)-0x1.f91e4bb9a3c8p-1);
    glColor4b(22649, 25838, 63612, 9051);
    glVertex3f((float)0x1.ece23c2dd868cp-2, (float)0x1.6f42317359a4p-5, (float)0x1.e241decf2d808p-1);
    glShadeModel(0x1d00);
    glTexCoord2f((float)-0x1.5fe38982c75dp-3, (float)-0x1.48575aa70201ap+0);
    glMultiTexCoord2f(0x84c0, (float)-INFINITY, (float)-0x1.a91dafc7d19ecp-1);
    glColor3f((float)0x1.55a1183e72b42p-1, (float)0x1.bd29b6e09aaa8p-2, (float)0x1.aa508e29c89dep-2);
    glVertex4f((float)0x1.a4f4eb31d2adp-3, (float)0x1.822fb6af7430cp-1, (float)0x1.6590f6dd201a4p+0, (float)0x1.95f0eb301933cp-1);
    glVertex3f((float)0x1.70db238ae78c8p-1, (float)0x1.1c2030e52bd4p-1, (float)0x1.36547a167371cp-1);
    { static const GLfloat v[4] = {(float)0x1.85a62d9e7afc7p+3, (float)0x1.ca53999a3c42dp-1, (float)0x1.f82b185129c97p-1, (float)0x1.9d3921bdd7398p-4}; glMaterialfv(0x404, 0x1601, v); };
    glVertex4f((float)-0x1.3dcddfe5fe8ccp-2, (float)0x1.768c409fa5664p-2, (float)0x1.67812e6b85154p+0, (float)0x1.777f96ef0e003p+0);
    glVertex3f((float)-0x1.2666c61a552c1p-1, (float)0x1.525dc7ad0b4p-1, (float)0x1.44cc1fdf645d4p-1);
    glVertex3f((float)0x1.e627f5f58f25p-1, (float)0x1.126673e3aaa18p-1, (float)-0x1.41cfa099ef2fap-1);
    glColor3us(59918, 59221, 18789);
    glPushAttrib(0x40);
    glVertex2i(-1, 0);
    glEvalPoint1(15);
    glColor4ub(45496, 47201, 63582, 34035);
    glColor4b(19418, 41351, 19683, 43857);
    glTexCoord2f((float)-0x1.a26aa33df573cp+0, (float)-0x1.e623928675c6cp+0);
    glEnd();
    glBegin(0x6);
    glSecondaryColor3f((float)0x1.d3c90aa0594ebp-1, (float)0x1.4edbd6618d88cp-2, (float)0x1.3f41888d28e6cp-3);
    glEvalCoord2f((float)-0x1.4d07b27550d66p-1, (float)-0x1.13287d5744bdp-2);
    glVertex4f((float)-0x1.233ae16092834p-2, (float)-0x1.2b14a925e258p-4, (float)-0x1.13549e6499p-7, (float)0x1.a3f9b0f1af50ep+0);
    glVertex4f((float)0x1.6866ea607d8ccp+0, (float)0x1.bbfea36881f9p-1, (float)0x1.5706688fa5f68p+0, (float)0x1.1027dbeaa61d4p+0);
    fz_show_error(2010, glGetError());
    glVertex3f((float)0x1.67991be30be28p+0, (float)-0x1.92319c4c40c1p-2, (float)-0x1.1eae1f51e8b19p-1);
    glFogCoordf((float)0x1.bc9e7c6a8285p-5);
    glVertex3f((float)0x1.6a5b8d2a30aaap+0, (float)0x1.53fee03d4e038p-2, (float)0x1.6f7571ee6e26cp-1);
    glTexCoord2f((float)-0x1.5d2ace755955p-1, (float)0x1.2fdc79860818cp+0);
    glVertex3f((float)-0x1.8deaae422f36p-5, (float)0x1.412da3eb7175ap+12, (float)-0x1.168fab5cdfb2p-3);
    glVertex3d(-0x1.2bd396cd90149p+0, 0x1.08c2d2b31d582p+0, -0x1.0aebd42aca4b6p-1);
    glNormal3f((float)0x1.601c7a5f482fp-1, (float)0x1.32555333bce44p-2, (float)-0x1.cb3a98c7d9f7ap-2);
    glColor3f((float)0x1.b78644fe2e7dep-1, (float)0x1.8dec02f9aebfap-2, (float)0x1.6f268ec0cc845p-1);
    { GLboolean b[16]; GLint v[16]; memset(b, 7, sizeof b); glGetBooleanv(0xd70, b); fz_bools(v, b); fz_show_i(2019, v, 16); };
    glNormal3f((float)0x1.bcc00b91c7ae8p-2, (float)-0x1.7c3c29d2394p-2, (float)-0x1.6046b8c827b93p-1);
    glMultiTexCoord2f(0x84c2, (float)-INFINITY, (float)-0x1.94e6619bbb9d4p-2);
    glEdgeFlag(1);
    glSecondaryColor3f((float)0x1.ed9833123c44p-6, (float)0x1.6e6bebebb60bp-1, (float)0x1.b8a4a0c2802d1p-1);
    glFogCoordf((float)0x1.a7f48de37678bp-1);
    glMultiTexCoord2f(0x84c0, (float)0x1.93e5939a08ceap+99, (float)-0x1.089b8ed0972ap-5);
    glVertex3f((float)-0x1.c6f91ab17c617p-1, (float)-0x1.69ffb8d7ae0cp-5, (float)0x1.8364714d1d76p-3);
    glColor3us(43359, 3012, 8133);
    glVertex3f((float)0x1.5e013cc31cc8p+0, (float)-0x1.dec35ff6ff165p-1, (float)0x1.4229478e9d11p-3);
    glEvalPoint2(17, 6);
    glEvalPoint2(13, 8);
    glColor4ub(59078, 20448, 45765, 46809);
    glVertex2f((float)0x1.c4ca9c589fc6cp-1, (float)0x1.55d3b8cca72ep-1);
    glColor4f((float)0x1.0a0e5b9f2be2cp-1, (float)0x1.8a08809df7c74p-2, (float)0x1.e1a4ccb19c21dp-1, (float)0x1.f1f8e9a140d68p-2);
    { static const GLfloat v[4] = {(float)0x1.996202fac1d72p-2, (float)0x1.4efb26ddc27e2p-2, (float)0x1.2f3975cf8b0e8p-1, (float)0x1.7175ac0b64dfcp-2}; glMaterialfv(0x404, 0x1603, v); };
    fz_show_int(2035, glIsList(3));
    glColor3us(18151, 24248, 35160);
    glVertex2f((float)-0x1.65f7b5ab64a8p-2, (float)0x1.514f7558c476ap+0);
    glColor4ub(42459, 20323, 24886, 30135);
    glVertex2f((float)-0x1.550af3a3062f9p+0, (float)0x1.2c79a589b0686p+0);
    glVertex2i(2, 2);
    glVertex4f((float)0x1.502ed8932b5fp+0, (float)0x1.9163db5c5e2dp-2, (float)-0x1.014ce84b8c4d4p-1, (float)0x1.9b5ec36b71089p+0);
    glTexCoord2f((float)-0x1.b622d67f90c7ep+0, (float)0x1.47a5506f24084p+0);
    glEnd();
    glRasterPos3f((float)0x1.3ec4a5728acd8p-1, (float)0x1.ebeeee617ecfcp-1, (float)0x1.305d3bfecf6c2p+0);
    { GLint v[16]; fz_fill_i(v); glGetIntegerv(0x84e1, v); fz_show_i(2045, v, 16); };
    glCallList(12);
    glRasterPos3f((float)-0x1.78cd13ad73bb8p-1, (float)0x1.4cea59f678d34p-1, (float)0x1.083480a85554ep+0);
    glEndList();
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
