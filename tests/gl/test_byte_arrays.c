/* Signed normalized arrays (GL_BYTE colours): a named departure from Mesa
 * (issue 13, tests/fuzz/README.md "Named departures").  Mesa 22.3.6's draw
 * path converts a signed byte c as c/127 (the later GL rule); the GL 1.x-2.x
 * rule, which litgl's lighting follows, is (2c+1)/255.  An unlit colour
 * array never reaches litgl's conversion: its pixels are Mesa's.  A lit
 * colour-material array is a lighting input: litgl's pixels follow GL's
 * rule and Mesa's its own, so both are checked against their formula.
 * The scene: lighting on, no light, scene ambient 1, colour material on
 * GL_AMBIENT_AND_DIFFUSE, so the lit colour is the array's colour. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>

#include "dlist_compare.h"

/* Red of the four vertices (one colour over the whole quad each time). */
static const GLbyte reds[] = {0, 10, 50, 127};
static const GLfloat quad[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};

static int draw_red(GLbyte red, bool lit)
{
    GLbyte colors[4][4];
    for (int i = 0; i < 4; i++) {
        colors[i][0] = red;
        colors[i][1] = colors[i][2] = 0;
        colors[i][3] = 127;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glColorPointer(4, GL_BYTE, 0, colors);
    if (lit) {
        static const GLfloat one[4] = {1, 1, 1, 1};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, one);
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
        glEnable(GL_LIGHTING);
    }
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_QUADS, 0, 4);
    GLubyte p[4];
    glReadPixels(DC_W / 2, DC_H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    return p[0];
}

static int level(double v) { return (int)lround(255.0 * (v < 0 ? 0 : v > 1 ? 1 : v)); }

/* Red of one draw by litgl (mesa false) or by Mesa (LITGL_BYPASS). */
static int red_of(GLbyte red, bool lit, bool mesa)
{
    void *ctx = t_context_open(DC_W, DC_H);
    litglParameteri(LITGL_BYPASS, mesa ? GL_TRUE : GL_FALSE);
    int r = draw_red(red, lit);
    litglParameteri(LITGL_BYPASS, GL_FALSE);
    t_context_close(ctx);
    return r;
}

int main(void)
{
    int bad = 0, departed = 0;
    for (unsigned k = 0; k < sizeof reds; k++) {
        GLbyte c = reds[k];
        int unlit_ours = red_of(c, false, false), unlit_mesa = red_of(c, false, true);
        int lit_ours = red_of(c, true, false), lit_mesa = red_of(c, true, true);
        int gl_rule = level((2.0 * c + 1.0) / 255.0), mesa_rule = level(c / 127.0);
        /* the rasterizer may round a level either way */
        bool ok = unlit_ours == unlit_mesa && lit_ours == gl_rule && abs(lit_mesa - mesa_rule) <= 1;
        departed += lit_ours != lit_mesa;
        printf("%s red %d: unlit litgl %d Mesa %d; lit litgl %d (GL's (2c+1)/255: %d), Mesa %d (c/127: %d)\n",
               ok ? "ok" : "FAIL", c, unlit_ours, unlit_mesa, lit_ours, gl_rule, lit_mesa, mesa_rule);
        bad += !ok;
    }
    /* the departure must show somewhere, or this test pins nothing */
    if (departed == 0) {
        printf("FAIL no value where litgl's lit colour and Mesa's differ\n");
        bad++;
    }
    return bad ? 1 : 0;
}
