/* install-prog: a program a user builds against an installed litgl with
 * `pkg-config --cflags --libs litgl` and nothing else (tests/install/
 * check_install.py builds and runs it).  It draws one lit quad through
 * OSMesa and checks the centre pixel against the lighting equation worked
 * by hand, and that litgl (not Mesa) lit it.  Exit 0 when both hold. */
#include <GL/litgl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

enum { SIZE = 32 };

/* A directional light straight down the normal, white diffuse, no
 * ambient anywhere: the colour is the material's diffuse, (0.5, 0.25,
 * 0.75), i.e. 8-bit (127.5, 63.75, 191.25) rounded by the GL. */
static const int expected[3] = {128, 64, 191};

static void draw_lit_quad(void)
{
    static const GLfloat black[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1};
    static const GLfloat toward_viewer[4] = {0, 0, 1, 0};
    static const GLfloat diffuse[4] = {0.5f, 0.25f, 0.75f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, black);
    glLightfv(GL_LIGHT0, GL_POSITION, toward_viewer);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glClear(GL_COLOR_BUFFER_BIT);
    glNormal3f(0, 0, 1);
    glBegin(GL_QUADS);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEnd();
    glFinish();
}

int main(void)
{
    static unsigned char pixels[SIZE * SIZE * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, SIZE, SIZE)) {
        fprintf(stderr, "install-prog: no OSMesa context\n");
        return 1;
    }
    draw_lit_quad();
    const unsigned char *p = pixels + 4 * (SIZE / 2 * SIZE + SIZE / 2);
    long long lit = 0;
    litglGetInteger64v(LITGL_LIT_VERTICES, &lit);
    int ok = lit > 0;
    for (int c = 0; c < 3; c++)
        ok = ok && abs(p[c] - expected[c]) <= 1;
    printf("install-prog: centre pixel %d %d %d (expected %d %d %d, within 1); litgl lit %lld "
           "vertices: %s\n", p[0], p[1], p[2], expected[0], expected[1], expected[2], lit,
           ok ? "ok" : "FAILED");
    OSMesaDestroyContext(ctx);
    return ok ? 0 : 1;
}
