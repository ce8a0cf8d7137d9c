/* GL_COMPILE_AND_EXECUTE lists: Mesa 22.3.6 executes a list's
 * glBegin/glEnd blocks only when its vertex store is compiled into a list
 * node (vbo_save's compile_vertex_list loops the node back): at the next
 * compiled command that does not go into the store, at glEndList.  A
 * second block, a glRect, glColor inside a block go into the store; a
 * glColor, glNormal, glVertex outside a block, a stray glEnd, glShadeModel,
 * glEnable close it.  Commands run at once without being compiled (glGet*,
 * glFeedbackBuffer, glRenderMode, glGetError) see the state of before the
 * blocks, and attributes set after a store's last vertex never reach the
 * executor.  Found by fuzz seeds 400016, 400042 and fuzz-open's seed 10
 * (tests/fuzz/found/cae-deferred-block.c, rendermode-count-seed10.c).
 * Built twice: linked to litgl (fuzz-cae-defer) and to OSMesa alone
 * (fuzz-cae-defer-mesa, which shows the expected values are Mesa's); each
 * case runs unlit and lit (litgl lights lit blocks itself). */
#define _POSIX_C_SOURCE 200809L
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned char pixels[16 * 16 * 4];
static GLfloat feedback[256];
static int failures, lit;

typedef struct seen {
    int n;
    float v[16];
} seen;

static seen *now;

static void note(float v)
{
    if (now->n < 16)
        now->v[now->n++] = v;
}

static void colour(void)
{
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    note(c[0]), note(c[1]), note(c[2]);
}

static void feed(void)
{
    glFeedbackBuffer(256, GL_2D, feedback);
    glRenderMode(GL_FEEDBACK);
}

static void fed_back(void) { note((float)glRenderMode(GL_RENDER)); }

static void block(void)
{
    glBegin(GL_POINTS);
    glColor3f(0, 1, 0);
    glVertex2f(0.1f, 0.2f);
    glEnd();
}

static void check(const char *name, void (*fn)(void), const float *expected, int n)
{
    seen got = {0, {0}};
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "no OSMesa context\n");
        failures++;
        return;
    }
    if (lit) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_COLOR_MATERIAL);
    }
    now = &got;
    fn();
    note((float)glGetError());
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    int bad = got.n != n;
    for (int k = 0; !bad && k < n; k++)
        bad = fabsf(got.v[k] - expected[k]) > 1e-6f;
    printf("%s %s%s\n", bad ? "FAIL" : "ok", name, lit ? " (lit)" : "");
    if (!bad)
        return;
    failures++;
    fprintf(stderr, "  expected");
    for (int k = 0; k < n; k++)
        fprintf(stderr, " %g", expected[k]);
    fprintf(stderr, ", got");
    for (int k = 0; k < got.n; k++)
        fprintf(stderr, " %g", got.v[k]);
    fprintf(stderr, "\n");
}

/* The block runs at glShadeModel (compiled): after glRenderMode, so fed
 * back; the current colour read before is the one of before the block. */
static void feedback_after_block(void)
{
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    block();
    colour();
    feed();
    glShadeModel(GL_FLAT);
    glEndList();
    fed_back();
}

/* Two blocks and a glRect in one store, run at glEndList. */
static void two_blocks_and_rect(void)
{
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    block();
    block();
    feed();
    glRectf(0, 0, 0.5f, 0.5f);
    glEndList();
    fed_back();
}

/* An attribute outside the block closes the store: nothing fed back. */
static void attribute_closes(void)
{
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    block();
    glNormal3f(0, 0, 1);
    feed();
    glEndList();
    fed_back();
}

/* A stray glEnd closes it too, and is GL_INVALID_OPERATION at once. */
static void stray_end_closes(void)
{
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    block();
    glEnd();
    note((float)glGetError());
    feed();
    glEndList();
    fed_back();
}

/* A glBegin with a bad mode or inside the block: the error at once, the
 * store left open. */
static void bad_begin_keeps_store(void)
{
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    block();
    glBegin(0x999);
    note((float)glGetError());
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glBegin(GL_LINES);
    note((float)glGetError());
    feed();
    glVertex2f(0.5f, 0);
    glEnd();
    glEndList();
    fed_back();
}

/* A colour after the store's last vertex never reaches the executor; one
 * before a later vertex of the store does. */
static void trailing_colour(void)
{
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    glColor3f(0, 1, 0);
    glVertex2f(0.1f, 0.2f);
    glColor3f(0, 0, 1);
    glEnd();
    colour();
    glEndList();
    colour();
    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    glColor3f(0, 0, 1); /* before the first vertex: no cut of the store */
    glVertex2f(0, 0);
    glColor3f(1, 0, 0);
    glEnd();
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glEnd();
    glEndList();
    colour();
}

/* glEndList inside the list's own block (fuzz-open seed 6): Mesa ends
 * the list without an error and runs its store, leaving its executor
 * inside the block (glGetError answers 0 and keeps its own error), which
 * the program's glEnd ends. */
static void end_list_in_block_mode(GLenum mode)
{
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(mode);
    glEndList();
    note((float)glGetError());
    glEnd();
    note((float)glGetError());
    glEndList();
}

static void end_list_in_block(void)
{
    end_list_in_block_mode(GL_LINE_LOOP);
}

/* The same with GL_POINTS (piglit gl-1.0-beginend-coverage's glEndList
 * case; it also runs glIndexMask there, a state command). */
static void end_list_in_points(void)
{
    end_list_in_block_mode(GL_POINTS);
}

/* glEndList inside a block with no vertex, and no glGetError before the
 * program's glEnd: Mesa's executor is outside glBegin, so that glEnd is
 * GL_INVALID_OPERATION (piglit gl-1.0-beginend-coverage; litgl answered
 * 0, having left the backend inside the replayed glBegin). */
static void end_list_then_end(void)
{
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    glEndList();
    glEnd();
    note((float)glGetError());
    glEndList();
}

/* glEndList inside a block with no vertex (seed 600050): Mesa's executor
 * is inside the block with GL_INVALID_OPERATION pending: a query there is
 * refused (nothing written), glGetError answers 0, the program's glEnd
 * ends the block and glGetError then answers the error (litgl, outside,
 * answered the query). */
static void end_list_then_query(void)
{
    GLfloat v[4] = {-1, -1, -1, -1};
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_TRIANGLE_FAN);
    glEndList();
    glGetLightfv(GL_LIGHT2, GL_SPOT_CUTOFF, v);
    note(v[0]);
    note((float)glGetError());
    glEnd();
    note((float)glGetError());
    note((float)glGetError());
    glGetLightfv(GL_LIGHT2, GL_SPOT_CUTOFF, v);
    note(v[0]);
}

/* glIndexMask inside a C&E list's block: not a colour index, a state
 * command refused between glBegin and glEnd (piglit
 * gl-1.0-beginend-coverage; the store's model took it for glIndex). */
static void index_mask_in_block(void)
{
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    glIndexMask(0xff);
    glEnd();
    glEndList();
    note((float)glGetError());
}

int main(void)
{
    static const float feedback_after[] = {1, 1, 1, 3, 0};
    static const float store[] = {22, 0};
    static const float closed[] = {0, 0};
    static const float stray[] = {GL_INVALID_OPERATION, 0, 0};
    static const float kept[] = {GL_INVALID_ENUM, GL_INVALID_OPERATION, 9, 0};
    static const float trailing[] = {1, 1, 1, 0, 1, 0, 1, 0, 0, 0};
    static const float ended[] = {0, GL_INVALID_OPERATION, GL_INVALID_OPERATION};
    static const float refused[] = {GL_INVALID_OPERATION, 0};
    static const float queried[] = {-1, 0, GL_INVALID_OPERATION, 0, 180, 0};
    /* Mesa 22.3.6 alone crashes on the lit feedback case with the LLVM
     * draw module on softpipe (not on llvmpipe, not without it). */
    setenv("DRAW_USE_LLVM", "0", 0);
    setvbuf(stdout, NULL, _IONBF, 0);
    for (lit = 0; lit < 2; lit++) {
        check("cae-defer-feedback-after-block", feedback_after_block, feedback_after, 5);
        check("cae-defer-two-blocks-and-rect", two_blocks_and_rect, store, 2);
        check("cae-defer-attribute-closes", attribute_closes, closed, 2);
        check("cae-defer-stray-end-closes", stray_end_closes, stray, 3);
        check("cae-defer-bad-begin-keeps-store", bad_begin_keeps_store, kept, 4);
        check("cae-defer-trailing-colour", trailing_colour, trailing, 10);
        check("cae-defer-end-list-in-block", end_list_in_block, ended, 3);
        check("cae-defer-end-list-in-points", end_list_in_points, ended, 3);
        check("cae-defer-index-mask-in-block", index_mask_in_block, refused, 2);
        check("cae-defer-end-list-then-end", end_list_then_end, ended + 1, 2);
        check("cae-defer-end-list-then-query", end_list_then_query, queried, 6);
    }
    return failures != 0;
}
