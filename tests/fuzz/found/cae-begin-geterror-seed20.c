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
    glEnd();
    glRectf((float)0x1.b09ec376572f4p-1, (float)0x1.09181df728e3cp-1, (float)-0x1.520cb6cd72d3p-1, (float)0x1.07497e244fb04p+0);
    fz_show_error(31, glGetError());
    { static const GLfloat m[16] = {(float)-0x1.32f1e59533561p-1, (float)-0x1.c1e9e67bc4ffbp-10, (float)0x1.e8e3250f68c82p-2, (float)0x0p+0, (float)0x1.0e352694896e3p+0, (float)0x1.8375bf7a561bbp-2, (float)0x1.53a506fe8eb66p+0, (float)0x0p+0, (float)-0x1.384383d5edd65p-3, (float)0x1.153f59590956cp+0, (float)-0x1.8021e99b805bdp-3, (float)0x0p+0, (float)0x1.a18700df84d36p-1, (float)-0x1.286f929dd59ecp-1, (float)-0x1.7fb44303ff596p-1, (float)0x1p+0}; glLoadMatrixf(m); };
    glEvalMesh2(0x1b01, 4, 3, 7, 16);
    glNewList(5, 0xde1);
    glNewList(9, 0x1301);
    glBegin(0x3);
    glTexCoord2f((float)-0x1.d929caaf2b6fp-2, (float)NAN);
    glBegin(0x7);
    glTexCoord2f((float)0x1.9a58e974d3da8p+0, (float)0x1.962be9233c014p-1);
    { static const GLfloat v[4] = {(float)0x1.ff9770755854p-1, (float)0x1.bf42cb595c99p-3, (float)0x1.6e23a3e5db28bp-1, (float)0x1.4054efade3f02p-1}; glMaterialfv(0x405, 0x1201, v); };
    glTexCoord2f((float)0x1.4abfd90f05c1ep+0, (float)-0x1.653130ad76d58p+1);
    glNormal3f((float)0x1.34bb28b722276p-1, (float)0x1.e64abe637dde8p-1, (float)0x1.dbc9c2279419cp-1);
    glColor3f((float)0x1.0ae2a1df6a2b2p-2, (float)0x1.883e9d0ffe96bp-1, (float)0x1.ba61381448632p-2);
    glShadeModel(0x1d00);
    glNormal3b(-63, -27, 70);
    glVertex3d(0x1.df1e185bd7a8cp-1, 0x1.350e348877c5ep+0, 0x1.5dbd8d3e05858p+0);
    glLightModeli(0xb52, 1);
    glNormal3b(60, 23, 76);
    glVertex3f((float)-0x1.80b8d046bf952p-1, (float)0x1.b09cff6558bb4p-1, (float)0x1.11013a725afep-4);
    glTranslatef((float)0x1.1603eb8a8f58p-4, (float)-0x1.63b795ed854ep-3, (float)-0x1.d5d5016933e8ap-1);
    glEnd();
    glListBase(0);
    glTranslatef((float)-0x1.9fe90d8ec9d9p-3, (float)0x1.232d373b82c2cp-2, (float)-0x1.b809537df8e3p-1);
    glBegin(0x7);
    glColor3us(38574, 56255, 5169);
    glPointSize((float)0x1p+1);
    fz_show_error(57, glGetError());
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
