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

static unsigned char b1815[4] __attribute__((aligned(16))) = {
    10,0,0,0};

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, fz_pixels, GL_UNSIGNED_BYTE, 64, 64))
        return 2;
    glNewList(3, 0x1301);
    glBegin(0x5);
    glCallLists(1, 0x1405, b1815);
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
