/* Commands GL runs at once (never compiled), called between the glBegin
 * and glEnd of a list being compiled with GL_COMPILE_AND_EXECUTE (issue
 * 15; the fuzzer's found/cae-begin-query-seed2.c and
 * cae-begin-geterror-seed20.c).  Mesa 22.3.6 runs the list's primitive
 * only when it compiles it into a list node, so its executor is outside
 * glBegin/glEnd there: queries answer, glGetError returns the pending
 * error, state commands take effect, and nothing is an error after.
 * (Inside Mesa's window of a primitive cut in two, src/dlist/cae_window.h,
 * they are refused: tests/fuzz/test_found.c.)  Built twice: linked to
 * litgl (cae_begin) and to OSMesa alone (cae_begin-mesa, which shows the
 * expected answers are Mesa's). */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdbool.h>
#include <stdio.h>

static unsigned char pixels[16 * 16 * 4];
static float array[16];

/* The command of case k, run inside the list's glBegin; its answer. */
static long command(int k)
{
    GLint iv[4] = {-7, -7, -7, -7};
    GLfloat fv[4] = {-7, -7, -7, -7};
    GLboolean bv[4] = {7, 7, 7, 7};
    void *p = NULL;
    switch (k) {
    case 0: return (long)glGetError();
    case 1: glGetIntegerv(GL_MATRIX_MODE, iv); return iv[0];
    case 2: glGetBooleanv(GL_LIGHTING, bv); return bv[0];
    case 3: return glIsEnabled(GL_LIGHTING);
    case 4: return glIsList(5);
    case 5: return (long)glGenLists(1);
    case 6: glGetLightfv(GL_LIGHT0, GL_DIFFUSE, fv); return (long)(fv[0] * 10);
    case 7: glGetMaterialfv(GL_FRONT, GL_DIFFUSE, fv); return (long)(fv[0] * 10);
    case 8: glGetFloatv(GL_CURRENT_NORMAL, fv); return (long)(fv[2] * 10);
    case 9: glDeleteLists(5, 1); return glIsList(5);
    case 10: glClientActiveTexture(GL_TEXTURE1); glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, iv); return iv[0];
    case 11: glVertexPointer(3, GL_FLOAT, 0, array); glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p); return p == array;
    case 12: glEnableClientState(GL_NORMAL_ARRAY); return glIsEnabled(GL_NORMAL_ARRAY);
    case 13: glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv); return iv[0];
    case 14: glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, iv); return iv[0];
    case 15: glInterleavedArrays(GL_V2F, 0, array); return glIsEnabled(GL_VERTEX_ARRAY);
    case 16: glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv); return iv[0] != -7;
    default: return -99;
    }
}

/* Mesa's answers (measured on OSMesa alone). */
static const long expected[] = {0, GL_MODELVIEW, 1, 1, 1, 6, 10, 8, 10, 0, GL_TEXTURE1, 1, 1,
                                GL_MODULATE, GL_EYE_LINEAR, 1, 1};
enum { CASES = sizeof expected / sizeof expected[0] };

static int failures;

static void expect(const char *what, int k, long got, long want)
{
    if (got == want)
        return;
    failures++;
    fprintf(stderr, "FAIL case %d %s: got %ld (0x%lx), Mesa %ld (0x%lx)\n", k, what, got, (unsigned long)got, want,
            (unsigned long)want);
}

static OSMesaContext open_context(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "no OSMesa context\n");
        failures++;
        return NULL;
    }
    return ctx;
}

static void close_context(OSMesaContext ctx)
{
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
}

/* Case k in a fresh context: list 5 exists, lighting on (litgl buffers
 * the list's vertices) or off (the backend draws them); with `pending`,
 * an error (a glNewList of a bad mode) waits to be read. */
static void run(int k, bool pending, bool lit)
{
    OSMesaContext ctx = open_context();
    if (!ctx)
        return;
    glNewList(5, GL_COMPILE);
    glEndList();
    if (lit)
        glEnable(GL_LIGHTING);
    if (pending)
        glNewList(6, GL_TEXTURE_2D); /* GL_INVALID_ENUM, no list begun */
    glNewList(9, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    long got = command(k);
    if (!pending)
        expect("answer", k, got, !lit && (k == 2 || k == 3) ? 0 : expected[k]);
    expect("error inside", k, (long)glGetError(), pending && k != 0 ? GL_INVALID_ENUM : GL_NO_ERROR);
    glEnd();
    expect("error after glEnd", k, (long)glGetError(), GL_NO_ERROR);
    glEndList();
    expect("error after glEndList", k, (long)glGetError(), GL_NO_ERROR);
    if (pending && k == 0)
        expect("pending error read inside", k, got, GL_INVALID_ENUM);
    close_context(ctx);
}

/* The fuzzer's seed 20: a command not allowed between glBegin and glEnd
 * (glPointSize) inside the list's primitive is refused by Mesa's list
 * compiler before anything else; its vertex store is not cut there, so
 * its executor stays outside and glGetError answers the pending error. */
static void refused_no_window(bool lit)
{
    OSMesaContext ctx = open_context();
    if (!ctx)
        return;
    if (lit)
        glEnable(GL_LIGHTING);
    glNewList(6, GL_TEXTURE_2D);
    glNewList(9, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_QUADS);
    glColor3us(38574, 56255, 5169);
    glPointSize(2);
    expect("refused, no window: glGetError", 100, (long)glGetError(), GL_INVALID_ENUM);
    glEnd();
    glEndList();
    expect("refused, no window: after", 100, (long)glGetError(), GL_NO_ERROR);
    close_context(ctx);
}

/* The fuzzer's seed 2: in Mesa's window (an attribute new to the store
 * after the primitive's first vertex, cae_window.h) glGetIntegerv, which
 * does not check for glBegin/glEnd, answers, and glGetError answers 0
 * with the error kept for after glEndList. */
static void window_get_integer(bool lit)
{
    OSMesaContext ctx = open_context();
    if (!ctx)
        return;
    if (lit)
        glEnable(GL_LIGHTING);
    glNewList(9, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(0, 0);
    glSecondaryColor3f(0.2f, 0.3f, 0.4f);
    glVertex2f(1, 0);
    GLint g[2] = {-1, -1};
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, g);
    expect("window: glGetIntegerv", 101, g[0], 1);
    expect("window: glGetError", 101, (long)glGetError(), GL_NO_ERROR);
    glEnd();
    glEndList();
    expect("window: after glEndList", 101, (long)glGetError(), GL_INVALID_OPERATION);
    close_context(ctx);
}

/* Mesa's glColor3 of any type but float is its glColor4f (alpha 1): a
 * four-value colour, new to a store whose colour had three, cuts it
 * there, in the list's second primitive too (the window). */
static void color3_is_four(bool lit)
{
    OSMesaContext ctx = open_context();
    if (!ctx)
        return;
    if (lit)
        glEnable(GL_LIGHTING);
    glNewList(9, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 0, 0);
    glVertex2f(0, 0);
    glVertex2f(1, 0);
    glEnd();
    glBegin(GL_QUADS);
    glColor3us(38574, 56255, 5169);
    expect("glColor3us: glGetError", 102, (long)glGetError(), GL_NO_ERROR);
    glEnd();
    glEndList();
    expect("glColor3us: after glEndList", 102, (long)glGetError(), GL_INVALID_OPERATION);
    close_context(ctx);
}

int main(void)
{
    int runs = 0;
    for (int lit = 0; lit < 2; lit++) {
        for (int k = 0; k < CASES; k++, runs++)
            run(k, false, lit);
        run(0, true, lit);
        run(1, true, lit);
        refused_no_window(lit);
        window_get_integer(lit);
        color3_is_four(lit);
        runs += 5;
    }
    if (!failures)
        printf("ok %d cases\n", runs);
    return failures ? 1 : 0;
}
