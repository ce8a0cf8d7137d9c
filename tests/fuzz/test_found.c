/* Bugs the fuzzer found in litgl's GL front, each as the call sequence
 * fuzz-run's minimizer reduced it to, in a fresh OSMesa context.  This
 * file is built twice: linked to litgl (fuzz-found) and to OSMesa alone
 * (fuzz-found-mesa, which shows the expected answers are Mesa 22.3.6's).
 * LITGL_BYPASS is no such reference: litgl still tracks glBegin/glEnd
 * and answers glGetError itself there. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

enum { MAX_ERRORS = 16 };

typedef struct errors {
    int n;
    GLenum e[MAX_ERRORS];
} errors;

static errors *now;
static int failures;

static void get_error(void)
{
    if (now->n < MAX_ERRORS)
        now->e[now->n++] = glGetError();
}

static errors run(void (*fn)(void))
{
    static unsigned char pixels[16 * 16 * 4];
    errors out = {0, {0}};
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "no OSMesa context\n");
        failures++;
        return out;
    }
    now = &out;
    fn();
    glEnd();
    glFinish();
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return out;
}

static void check(const char *name, void (*fn)(void), const GLenum *expected, int n)
{
    errors got = run(fn);
    int bad = got.n != n;
    for (int k = 0; !bad && k < n; k++)
        bad = got.e[k] != expected[k];
    if (!bad) {
        printf("ok %s\n", name);
        return;
    }
    failures++;
    fprintf(stderr, "FAIL %s: expected", name);
    for (int k = 0; k < n; k++)
        fprintf(stderr, " 0x%x", expected[k]);
    fprintf(stderr, ", got");
    for (int k = 0; k < got.n; k++)
        fprintf(stderr, " 0x%x", got.e[k]);
    fprintf(stderr, "\n");
}

/* fuzz-run seed 1: glGetError between glBegin and glEnd is itself the
 * error: it returns 0 and records GL_INVALID_OPERATION, which the next
 * glGetError after glEnd returns. */
static void get_error_in_begin(void)
{
    glBegin(GL_TRIANGLES);
    get_error();
    get_error();
    glEnd();
    get_error();
    get_error();
}

/* fuzz-run seeds 2 and 6: GL keeps one error, the first, until
 * glGetError reads it; litgl kept its own (here glEndList outside a list)
 * besides the backend's (glViewport with a negative size), and answered
 * both. */
static void backend_error_first(void)
{
    glViewport(0, 0, -1, -1);
    glEndList();
    get_error();
    get_error();
}

static void litgl_error_first(void)
{
    glEndList();
    glViewport(0, 0, -1, -1);
    get_error();
    get_error();
    glBegin(GL_LINES); /* between glBegin and glEnd, both again */
    glEndList();
    glEnd();
    glViewport(0, 0, -1, -1);
    get_error();
    get_error();
}

/* fuzz-run seeds 8, 10, 16: glGenLists answers one past the largest
 * name ever used (Mesa's hash keeps its largest key; deleting a list does
 * not lower it); litgl answered the first free name. */
static GLuint names[4];

static void gen_lists_after_largest(void)
{
    glNewList(9, GL_COMPILE);
    glEndList();
    names[0] = glGenLists(1);
    glDeleteLists(9, 2);
    names[1] = glGenLists(2);
    names[2] = glGenLists(1);
    get_error();
}

/* fuzz-run seeds 1001, 1019: in a list compiled with
 * GL_COMPILE_AND_EXECUTE, Mesa executes its gathered vertices when an
 * attribute grows the vertex format in the middle of a primitive (here the
 * texture coordinate after the first vertex): that part ends in glBegin
 * without glEnd, and Mesa's executor stays inside glBegin until the next
 * compiled command or glEndList.  glGetError there answers 0 and keeps
 * the error (the stray glEnd's); a command Mesa runs at once without
 * compiling it is GL_INVALID_OPERATION (src/dlist/cae_window.h). */
static int window_command;

static void grow_format_mid_primitive(void)
{
    glBegin(GL_LINE_STRIP);
    glNormal3f(0, 0, 1);
    glVertex4f(0.25f, 0.5f, 0, 1);
    glTexCoord2f(1, 0);
    glVertex2f(0, 0);
    glEnd();
}

static void cae_window_get_error(void)
{
    glEnd();
    glNewList(9, GL_COMPILE_AND_EXECUTE);
    grow_format_mid_primitive();
    get_error();
    glEndList();
    get_error();
    get_error();
}

static void cae_window_command(void)
{
    static GLfloat feedback[16];
    glNewList(5, GL_COMPILE);
    glEndList();
    glNewList(9, GL_COMPILE_AND_EXECUTE);
    grow_format_mid_primitive();
    switch (window_command) {
    case 0: glIsEnabled(GL_LIGHTING); break;
    case 1: glIsList(5); break;
    case 2: names[0] = glGenLists(1); break;
    case 3: glDeleteLists(5, 1); break;
    case 4: glFeedbackBuffer(16, GL_2D, feedback); glRenderMode(GL_FEEDBACK); break;
    case 5: glFinish(); break;
    case 6: glShadeModel(GL_FLAT); break;
    case 7: glEnable(GL_LIGHTING); glIsEnabled(GL_LIGHTING); break; /* compiled first: the window closes */
    case 8: glGetIntegerv(GL_LIST_MODE, (GLint *)names); break;     /* Mesa does not check */
    }
    glEndList();
    get_error();
    names[1] = glIsList(5);
    names[2] = (GLuint)glRenderMode(GL_RENDER);
}

/* No window: the format grows before the first vertex, outside a
 * primitive, or in a list that is only compiled. */
static int quiet_case;

static void cae_no_window(void)
{
    glNewList(9, quiet_case == 2 ? GL_COMPILE : GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    if (quiet_case == 0)
        glColor3f(1, 0, 0);
    glVertex2f(0, 0);
    if (quiet_case != 0) {
        glEnd();
        glColor4f(1, 0, 0, 1);
        if (quiet_case == 2)
            glBegin(GL_POINTS), glVertex2f(0, 0), glNormal3f(0, 0, 1);
        glBegin(GL_POINTS);
    }
    glEnd();
    get_error();
    glIsEnabled(GL_LIGHTING);
    glEndList();
    get_error();
}

static void check_cae_window(void)
{
    static const GLenum pending_kept[] = {GL_NO_ERROR, GL_INVALID_OPERATION, GL_NO_ERROR};
    check("cae-window-get-error", cae_window_get_error, pending_kept, 3);
    static const char *const what[] = {"is-enabled", "is-list", "gen-lists", "delete-lists", "render-mode",
                                       "finish", "shade-model", "compiled-first", "get-integer"};
    for (window_command = 0; window_command < 9; window_command++) {
        static const GLenum refused[] = {GL_INVALID_OPERATION}, answered[] = {GL_NO_ERROR};
        char name[64];
        snprintf(name, sizeof name, "cae-window-%s", what[window_command]);
        names[0] = 77;
        check(name, cae_window_command, window_command >= 7 ? answered : refused, 1);
        /* glDeleteLists refused: list 5 is still there; glRenderMode
         * refused: still GL_RENDER, so the last glRenderMode answers 0;
         * glGenLists refused answers 0. */
        if (names[1] != GL_TRUE || names[2] != 0 || (window_command == 2 && names[0] != 0)) {
            failures++;
            fprintf(stderr, "FAIL %s: glIsList %u, glRenderMode %u, glGenLists %u\n", name, names[1], names[2],
                    names[0]);
        }
    }
    static const GLenum quiet[] = {GL_NO_ERROR, GL_NO_ERROR};
    for (quiet_case = 0; quiet_case < 3; quiet_case++) {
        char name[64];
        snprintf(name, sizeof name, "cae-no-window-%d", quiet_case);
        check(name, cae_no_window, quiet, 2);
    }
}

/* fuzz-run seed 5: glBufferData with no buffer bound is
 * GL_INVALID_OPERATION before its size or usage is looked at. */
static void buffer_data_unbound_first(void)
{
    glBufferData(GL_ARRAY_BUFFER, -1, NULL, GL_STATIC_DRAW);
    get_error();
    glBufferData(GL_ARRAY_BUFFER, 4, NULL, 0x1234);
    get_error();
    GLuint b;
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, -1, NULL, 0x1234);
    get_error();
    glBufferData(GL_ARRAY_BUFFER, 4, NULL, 0x1234);
    get_error();
}

/* fuzz-run seed 1027: an array pointer with a wrong size and a wrong
 * type is GL_INVALID_ENUM (Mesa checks the stride, then the type, then
 * the size). */
static void pointer_type_before_size(void)
{
    static float data[16];
    glVertexPointer(1, 0x1234, 0, data);
    get_error();
    glColorPointer(2, 0x1234, 0, data);
    get_error();
    glTexCoordPointer(5, 0x1234, 0, data);
    get_error();
    glVertexPointer(1, 0x1234, -1, data);
    get_error();
}

/* fuzz long run (UBSan, seeds 100000+): glGetIntegerv(GL_LIST_BASE)
 * after glListBase(0xfffffff0) converted 4.29e9 to int (undefined);
 * Mesa answers the bits, -16. */
static GLint list_base;

static void list_base_bits(void)
{
    glListBase(0xfffffff0u);
    glGetIntegerv(GL_LIST_BASE, &list_base);
    get_error();
}

/* fuzz-run seed 400009: the program's glCallList(0) is GL_INVALID_VALUE,
 * executed or in a GL_COMPILE_AND_EXECUTE list or between glBegin and
 * glEnd; compiled it raises nothing, nor when the list holding it runs,
 * nor glCallLists naming list 0. */
static void call_list_zero(void)
{
    glCallList(0);
    get_error();
    glListBase(3);
    glCallList(0);
    get_error();
    glListBase(0);
    GLuint zero = 0;
    glCallLists(1, GL_UNSIGNED_INT, &zero);
    get_error();
    glNewList(1, GL_COMPILE);
    glCallList(0);
    glEndList();
    get_error();
    glCallList(1);
    get_error();
    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glCallList(0);
    glEndList();
    get_error();
    glBegin(GL_POINTS);
    glCallList(0);
    glEnd();
    get_error();
}

/* fuzz-run seed 9: glMaterial(GL_COLOR_INDEXES) is kept per face and
 * answered (Mesa 22.3.6; litgl answered the defaults 0, 1, 1), also when
 * set between glBegin and glEnd and across glPushAttrib/glPopAttrib. */
static GLfloat indexes[4][2][3];

static void color_indexes(void)
{
    static const GLfloat a[3] = {0.5f, 0.25f, 0.125f}, b[3] = {3, 4, 5};
    glMaterialfv(GL_FRONT_AND_BACK, GL_COLOR_INDEXES, a);
    glMaterialfv(GL_BACK, GL_COLOR_INDEXES, b);
    glGetMaterialfv(GL_FRONT, GL_COLOR_INDEXES, indexes[0][0]);
    glGetMaterialfv(GL_BACK, GL_COLOR_INDEXES, indexes[0][1]);
    glPushAttrib(GL_LIGHTING_BIT);
    glBegin(GL_POINTS);
    glMaterialfv(GL_FRONT, GL_COLOR_INDEXES, b);
    glVertex2f(0, 0);
    glEnd();
    glGetMaterialfv(GL_FRONT, GL_COLOR_INDEXES, indexes[1][0]);
    glGetMaterialfv(GL_BACK, GL_COLOR_INDEXES, indexes[1][1]);
    glPopAttrib();
    glGetMaterialfv(GL_FRONT, GL_COLOR_INDEXES, indexes[2][0]);
    glGetMaterialfv(GL_BACK, GL_COLOR_INDEXES, indexes[2][1]);
    get_error();
}

static void check_color_indexes(void)
{
    static const GLenum none[] = {GL_NO_ERROR};
    check("color-indexes", color_indexes, none, 1);
    static const GLfloat want[3][2][3] = {{{0.5f, 0.25f, 0.125f}, {3, 4, 5}},
                                          {{3, 4, 5}, {3, 4, 5}},
                                          {{0.5f, 0.25f, 0.125f}, {3, 4, 5}}};
    if (memcmp(indexes, want, sizeof want) != 0) {
        failures++;
        fprintf(stderr, "FAIL color-indexes: front %g %g %g back %g %g %g after the first set\n", indexes[0][0][0],
                indexes[0][0][1], indexes[0][0][2], indexes[0][1][0], indexes[0][1][1], indexes[0][1][2]);
    }
}

/* fuzz-open seed 10: a list's glBegin with a bad mode is the error Mesa
 * compiled in its place, not a block: called inside the program's
 * glBegin, the list's stray glEnd after it ends the program's primitive
 * (litgl skipped to that glEnd as the end of the list's block, and stayed
 * inside: glGetError answered 0).  The list's empty block is a node of
 * Mesa's, but the bad glBegin's GL_INVALID_ENUM, compiled ahead of it, is
 * the error GL keeps (dlist.c's raise_errors_ahead_of_node). */
static void list_bad_begin_in_begin(void)
{
    glNewList(10, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_LINE_STRIP);
    glEnd();
    glBegin(GL_TEXTURE_2D);
    glVertex2i(2, 1);
    glEnd();
    glEndList();
    get_error();
    glBegin(GL_QUADS);
    glCallList(10);
    get_error();
    glEnd();
    get_error();
}

/* fuzz seed 600004: a glMaterial with a bad name after a GL_COMPILE_AND_
 * EXECUTE list's block is Mesa's compile error, raised before its vertex
 * store would flush: the store stays, and the executor Mesa left inside
 * the block cut at its glNormal (a new attribute after the glRect's
 * vertices) is still inside when glGenLists runs (0, and glGetError
 * answers 0 there). */
static GLuint gen_in_window;

static void material_error_keeps_store(void)
{
    static const GLfloat v[4] = {0.1f, 0.8f, 0.2f, 0.1f};
    glNewList(11, GL_COMPILE_AND_EXECUTE);
    glRectf(0.25f, 1.2f, -1.2f, 0.1f);
    glBegin(GL_TRIANGLE_STRIP);
    glNormal3s(-24726, -12513, 3169);
    glEnd();
    glMaterialfv(GL_BACK, 0x68, v);
    gen_in_window = glGenLists(3);
    get_error();
    glEndList();
    get_error();
}

/* fuzz seeds 600004, 600014, 600051: an error the backend holds from
 * before an unlit glBegin stays the first when litgl refuses a command
 * inside the block (glScalef, glColorMaterial): litgl asked the backend
 * for it inside its glBegin, where Mesa answers 0, and latched its own
 * GL_INVALID_OPERATION ahead of it. */
static void backend_error_kept_in_begin(void)
{
    static GLfloat buffer[8];
    glFeedbackBuffer(8, 0x68, buffer);
    glBegin(GL_TRIANGLES);
    glScalef(2, 2, 2);
    glEnd();
    get_error();
    get_error();
    glViewport(0, 0, -1, -1);
    glBegin(GL_LINE_LOOP);
    glColorMaterial(GL_FRONT, GL_AMBIENT);
    glEnd();
    get_error();
    get_error();
}

/* fuzz seed 600029: a list's block cut by a glEvalPoint (Mesa compiles
 * its vertex store before the command, which it keeps as a node of its
 * own), called inside the program's glBegin: the first node begins a
 * primitive and is refused, the glEvalPoint runs, and the rest of the
 * block, a node that does not begin, runs inside the program's primitive
 * and its glEnd ends it.  litgl skipped the whole block and stayed
 * inside (glGetError answered 0; Mesa's glEnd after it raises). */
static void list_cut_block_in_begin(void)
{
    glNewList(5, GL_COMPILE);
    glBegin(GL_POINTS);
    glVertex2f(0.1f, 0.1f);
    glEvalPoint1(0);
    glNormal3f(0, 0, 1);
    glVertex2f(0.2f, 0.2f);
    glEnd();
    glEndList();
    get_error();
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glCallList(5);
    get_error();
    glVertex2f(0.5f, 0);
    glEnd();
    get_error();
    get_error();
}

/* fuzz seed 600008: glEndList inside a GL_COMPILE_AND_EXECUTE list's own
 * block, with no vertex in it (and with one): Mesa's executor is left
 * inside the block's glBegin, so glIsList of the list just made answers 0
 * and glGetError 0, and GL_INVALID_OPERATION is recorded: the glEnd that
 * follows is followed by it.  litgl left the empty block outside (glIsList
 * answered 1) and recorded no error after one with a vertex. */
static int end_list_is_list[2], end_list_vertex;

static void end_list_in_block(void)
{
    glNewList(6, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_LINES);
    if (end_list_vertex)
        glVertex2f(0, 0);
    glEndList();
    get_error();
    end_list_is_list[end_list_vertex] = glIsList(6);
    glEnd();
    get_error();
    glNewList(7, GL_COMPILE_AND_EXECUTE); /* glEnd at once: the error is glEndList's */
    glBegin(GL_LINES);
    if (end_list_vertex)
        glVertex2f(0, 0);
    glEndList();
    glEnd();
    get_error();
    get_error();
}

int main(void)
{
    static const GLenum none[] = {GL_NO_ERROR};
    check("list-base-bits", list_base_bits, none, 1);
    if (list_base != -16) {
        failures++;
        fprintf(stderr, "FAIL list-base-bits: %d, expected -16\n", list_base);
    }
    static const GLenum type_first[] = {GL_INVALID_ENUM, GL_INVALID_ENUM, GL_INVALID_ENUM, GL_INVALID_VALUE};
    check("pointer-type-before-size", pointer_type_before_size, type_first, 4);
    static const GLenum unbound_first[] = {GL_INVALID_OPERATION, GL_INVALID_OPERATION, GL_INVALID_VALUE,
                                           GL_INVALID_ENUM};
    check("buffer-data-unbound-first", buffer_data_unbound_first, unbound_first, 4);
    check_cae_window();
    static const GLenum no_error[] = {GL_NO_ERROR};
    check("gen-lists-after-largest", gen_lists_after_largest, no_error, 1);
    if (names[0] != 10 || names[1] != 11 || names[2] != 13) {
        failures++;
        fprintf(stderr, "FAIL gen-lists-after-largest: names %u %u %u, expected 10 11 13\n", names[0], names[1],
                names[2]);
    }
    static const GLenum backend_first[] = {GL_INVALID_VALUE, GL_NO_ERROR};
    static const GLenum litgl_first[] = {GL_INVALID_OPERATION, GL_NO_ERROR, GL_INVALID_OPERATION, GL_NO_ERROR};
    check("backend-error-first", backend_error_first, backend_first, 2);
    check("litgl-error-first", litgl_error_first, litgl_first, 4);
    static const GLenum in_begin[] = {GL_NO_ERROR, GL_NO_ERROR, GL_INVALID_OPERATION, GL_NO_ERROR};
    check("get-error-in-begin", get_error_in_begin, in_begin, 4);
    static const GLenum zero[] = {GL_INVALID_VALUE, GL_INVALID_VALUE, GL_NO_ERROR, GL_NO_ERROR,
                                  GL_NO_ERROR,      GL_INVALID_VALUE, GL_INVALID_VALUE};
    check("call-list-zero", call_list_zero, zero, 7);
    static const GLenum bad_begin[] = {GL_INVALID_ENUM, GL_INVALID_ENUM, GL_INVALID_OPERATION};
    check("list-bad-begin-in-begin", list_bad_begin_in_begin, bad_begin, 3);
    static const GLenum material_kept[] = {GL_NO_ERROR, GL_INVALID_ENUM};
    check("material-error-keeps-store", material_error_keeps_store, material_kept, 2);
    if (gen_in_window != 0) {
        failures++;
        fprintf(stderr, "FAIL material-error-keeps-store: glGenLists answered %u, expected 0\n", gen_in_window);
    }
    static const GLenum kept[] = {GL_INVALID_ENUM, GL_NO_ERROR, GL_INVALID_VALUE, GL_NO_ERROR};
    check("backend-error-kept-in-begin", backend_error_kept_in_begin, kept, 4);
    static const GLenum cut_block[] = {GL_NO_ERROR, GL_INVALID_OPERATION, GL_INVALID_OPERATION, GL_NO_ERROR};
    check("list-cut-block-in-begin", list_cut_block_in_begin, cut_block, 4);
    static const GLenum end_list[] = {GL_NO_ERROR, GL_INVALID_OPERATION, GL_INVALID_OPERATION, GL_NO_ERROR};
    for (end_list_vertex = 0; end_list_vertex < 2; end_list_vertex++)
        check(end_list_vertex ? "end-list-in-block vertex" : "end-list-in-block empty", end_list_in_block, end_list,
              4);
    if (end_list_is_list[0] || end_list_is_list[1]) {
        failures++;
        fprintf(stderr, "FAIL end-list-in-block: glIsList answered %d %d, expected 0 0\n", end_list_is_list[0],
                end_list_is_list[1]);
    }
    check_color_indexes();
    return failures ? 1 : 0;
}
