/* Feedback differences the fuzzer found (tests/fuzz/README.md), each as a
 * short scenario with what GL and Mesa 22.3.6 feed back.  Built twice:
 * linked to litgl (fuzz-feedback-found) and to OSMesa alone
 * (fuzz-feedback-found-mesa, which shows the expected values are Mesa's). */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

enum { FEEDBACK_MAX = 512 };

static GLfloat feedback[FEEDBACK_MAX];
static int failures;

typedef void (*scenario)(void);

/* The scenario in a fresh 16x16 context, feeding back with type (0: none,
 * the scenario does); returns glRenderMode's count. */
static GLint run(scenario fn, GLenum type)
{
    static unsigned char pixels[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "no OSMesa context\n");
        failures++;
        return -2;
    }
    memset(feedback, 0, sizeof feedback);
    if (type) {
        glFeedbackBuffer(FEEDBACK_MAX, type, feedback);
        glRenderMode(GL_FEEDBACK);
    }
    fn();
    GLint n = glRenderMode(GL_RENDER);
    GLenum e = glGetError();
    if (e) {
        fprintf(stderr, "  error 0x%x\n", e);
        n = -3;
    }
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return n;
}

static void expect(const char *name, bool ok, const char *what)
{
    if (ok) {
        printf("ok %s\n", name);
        return;
    }
    failures++;
    fprintf(stderr, "FAIL %s: %s\n", name, what);
}

/* ---- evaluator meshes after a block (seed 14) ---- */

/* Lit (litgl evaluates), a glBegin/glEnd that evaluates a curve, then a
 * surface map enabled (its initial map: one control point at the origin)
 * and a new grid: glEvalMesh2 makes a point per grid point.  litgl kept
 * the maps it had read for the block and made none. */
static void mesh2_after_block(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_MAP1_VERTEX_3);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEnd();
    glDisable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(2, 0, 1, 1, 0, 1);
    glEvalMesh2(GL_POINT, 0, 2, 0, 1);
}

/* The curve's grid changed after a block: 4 segments, u = 0, 1/4, .. 1
 * over a line from x = -1 to 1. */
static const GLfloat line[2][3] = {{-1, 0, 0}, {1, 0, 0}};
static void mesh1_new_grid(void)
{
    glEnable(GL_LIGHTING);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &line[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glMapGrid1f(2, 0, 1);
    glBegin(GL_POINTS);
    glEvalPoint1(1);
    glEnd();
    glMapGrid1f(4, 0, 1);
    glEvalMesh1(GL_POINT, 0, 4);
}

static void check_eval_meshes(void)
{
    /* 1 point from the block, 6 from the mesh: token and x, y, z each. */
    GLint n = run(mesh2_after_block, GL_3D);
    expect("mesh2-after-block", n == 7 * 4, "expected 28 values");
    if (n != 7 * 4)
        fprintf(stderr, "  got %d\n", n);
    n = run(mesh1_new_grid, GL_3D);
    /* 1 + 5 points, the mesh's at window x = 16 u for u = 0, 1/4, .. 1 */
    bool ok = n == 6 * 4;
    for (int k = 0; ok && k < 5; k++)
        ok = feedback[4 + 4 * k] == GL_POINT_TOKEN && fabsf(feedback[4 + 4 * k + 1] - 4.0f * (float)k) < 1e-3f;
    expect("mesh1-new-grid", ok, "expected 6 points, the mesh's at x = 0, 4, 8, 12, 16");
    if (!ok) {
        fprintf(stderr, "  got %d:", n);
        for (int k = 0; k < n && k < 32; k++)
            fprintf(stderr, " %g", feedback[k]);
        fprintf(stderr, "\n");
    }
}

/* ---- current values after a GL_COMPILE_AND_EXECUTE block (seed 400042) ---- */

/* Mesa runs a GL_COMPILE_AND_EXECUTE list's block by replaying its stored
 * vertices when it closes the vertex list (vbo loopback), so afterwards
 * the current attributes are those of the last vertex it replays: the
 * block's last vertex (an attribute after it, before glEnd, is not
 * replayed), and for GL_LINE_LOOP the first one, which Mesa appends to
 * draw the loop as a strip.  (Called later, the list sets the last values
 * given.)  The point fed back after the list carries the current texture
 * coordinates. */
static GLfloat after_color[4], after_tex[4], point_tex[4];
static GLint fed;
static bool lit;

static void after_list(void)
{
    glGetFloatv(GL_CURRENT_COLOR, after_color);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, after_tex);
    memset(feedback, 0, sizeof feedback);
    glFeedbackBuffer(FEEDBACK_MAX, GL_3D_COLOR_TEXTURE, feedback);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glEnd();
    fed = glRenderMode(GL_RENDER);
    /* token, x y z, r g b a, s t r q */
    memcpy(point_tex, feedback + 8, sizeof point_tex);
}

static void start(void)
{
    if (lit) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
    }
    glColor3f(0, 0, 0);
    glTexCoord2f(9, 9);
}

static void line_loop_cae(void)
{
    start();
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 0, 0);
    glTexCoord2f(1, 1);
    glVertex2f(0, 0);
    glColor3f(0, 1, 0);
    glTexCoord2f(2, 2);
    glVertex2f(1, 0);
    glColor3f(0, 0, 1);
    glTexCoord2f(3, 3);
    glVertex2f(1, 1);
    glEnd();
    glEndList();
    after_list();
}

static void trailing_cae(void)
{
    start();
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_LINES);
    glColor3f(1, 0, 0);
    glTexCoord2f(1, 1);
    glVertex2f(0, 0);
    glColor3f(0, 1, 0);
    glTexCoord2f(2, 2);
    glVertex2f(1, 0);
    glColor3f(1, 1, 0);
    glTexCoord2f(3, 3);
    glEnd();
    glEndList();
    after_list();
}

/* The same loop compiled, then called: the last values given. */
static void line_loop_called(void)
{
    start();
    glNewList(1, GL_COMPILE);
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 0, 0);
    glTexCoord2f(1, 1);
    glVertex2f(0, 0);
    glColor3f(0, 0, 1);
    glTexCoord2f(3, 3);
    glVertex2f(1, 1);
    glEnd();
    glEndList();
    glCallList(1);
    after_list();
}

static void check_current(const char *name, scenario fn, const GLfloat color[3], GLfloat s)
{
    char full[96];
    snprintf(full, sizeof full, "%s-%s", name, lit ? "lit" : "unlit");
    GLint n = run(fn, 0);
    bool ok = n >= 0 && fed == 12 && after_tex[0] == s && after_tex[1] == s && point_tex[0] == s &&
              after_color[0] == color[0] && after_color[1] == color[1] && after_color[2] == color[2];
    expect(full, ok, "current colour, texture coordinates and the fed back point's s unlike Mesa's");
    if (!ok)
        fprintf(stderr, "  got colour %g %g %g, s %g %g, fed %d s %g (expected %g %g %g, s %g)\n", after_color[0],
                after_color[1], after_color[2], after_tex[0], after_tex[1], fed, point_tex[0], color[0], color[1],
                color[2], s);
}

static void check_cae_current(void)
{
    static const GLfloat red[3] = {1, 0, 0}, green[3] = {0, 1, 0}, blue[3] = {0, 0, 1};
    for (int l = 0; l < 2; l++) {
        lit = l;
        check_current("cae-line-loop", line_loop_cae, red, 1);
        check_current("cae-trailing-attribute", trailing_cae, green, 2);
        check_current("called-line-loop", line_loop_called, blue, 3);
    }
}

/* ---- an evaluation inside an unlit glBegin after a glMaterial (seed 4) ---- */

/* An evaluation changes no current value.  Mesa's glEvalCoord saves the
 * current vertex, evaluates (a map new to the vertex grows its layout)
 * and copies the saved vertex back in the new layout: what lands in the
 * texture coordinates depends on the attributes the block has, and a
 * glMaterial is one of them.  litgl kept glMaterial from the backend
 * (which does not light), so there the fog coordinate came back as the
 * texture coordinate. */
static GLfloat eval_tex[4];
static void eval_after_material(void)
{
    glFogCoordf(0.25f);
    glEnable(GL_MAP1_TEXTURE_COORD_1);
    glBegin(GL_LINE_STRIP);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 91);
    glEvalCoord1f(0.5f);
    glNormal3b(-94, 4, -112);
    glEnd();
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, eval_tex);
}

static void check_eval_in_begin(void)
{
    run(eval_after_material, 0);
    bool ok = eval_tex[0] == 0 && eval_tex[1] == 0 && eval_tex[2] == 0 && eval_tex[3] == 1;
    expect("eval-after-material", ok, "expected texture coordinates 0 0 0 1");
    if (!ok)
        fprintf(stderr, "  got %g %g %g %g\n", eval_tex[0], eval_tex[1], eval_tex[2], eval_tex[3]);
}

/* Seed 600025: an unlit block with a 3-component colour, then a normal
 * (after the colour in Mesa's vertex layout), then an evaluation with
 * GL_MAP1_COLOR_4 on.  Mesa grows the colour to the map's 4 components
 * and moves the normal right, but the current vertex's new alpha keeps
 * what was there, the normal's x ((2*100+1)/255 as Mesa converts a
 * byte); its evaluation then copies that vertex back, and the block
 * leaves it as the current colour (GL's is alpha 1).  litgl answered 1:
 * it now takes the backend's current values after such a block. */
static GLfloat grown_colour[4];

static void eval_grows_colour(void)
{
    glEnable(GL_MAP1_COLOR_4);
    glBegin(GL_POINTS);
    glColor3f(0.5f, 0.25f, 0.125f);
    glNormal3b(100, 80, 94);
    glEvalCoord1f(0.5f);
    glVertex2f(0, 0);
    glEnd();
    glGetFloatv(GL_CURRENT_COLOR, grown_colour);
}

static void check_eval_grows(void)
{
    run(eval_grows_colour, 0);
    bool ok = grown_colour[0] == 0.5f && grown_colour[1] == 0.25f && grown_colour[2] == 0.125f &&
              fabsf(grown_colour[3] - 201.0f / 255) < 1e-6f;
    expect("eval-grows-colour", ok, "expected the current colour 0.5 0.25 0.125 201/255");
    if (!ok)
        fprintf(stderr, "  got %g %g %g %g\n", grown_colour[0], grown_colour[1], grown_colour[2], grown_colour[3]);
}

int main(void)
{
    check_eval_meshes();
    check_cae_current();
    check_eval_in_begin();
    check_eval_grows();
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}
