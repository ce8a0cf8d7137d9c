/* Hostile input that crashed litgl, hung it or made it drop work (issue
 * 13), each checked against what Mesa answers:
 * - glMap1f/glMap2f with an order above GL_MAX_EVAL_ORDER inside glNewList
 *   (an order of 2^26 over a 2-point array: the recorder must not copy
 *   order points), GL_INVALID_VALUE at compile time and again when the
 *   list runs, the map left as it was;
 * - litglParameteri(LITGL_BYPASS) between glNewList and glEndList, both
 *   ways: the list ends where it began, the bypass applies after glEndList
 *   and no later command is swallowed;
 * - glDeleteLists before any list exists (memmove on NULL: UBSan);
 * - out-of-range floats through glGetLightiv, glGetMaterialiv and
 *   glCallLists(GL_FLOAT): the values Mesa 22.3.6 (x86-64) answers, with
 *   no undefined conversion (-fsanitize=float-cast-overflow);
 * - glEvalMesh1/glEvalMesh2 with i2 or j2 = INT_MAX: the primitives up
 *   to INT_MAX, then the call returns (Mesa's own GLint loop never ends,
 *   so the expected counts are the specification's). */
#define GL_GLEXT_PROTOTYPES 1
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <GL/litgl.h>

#include "sources_util.h"

static GLenum error_now(void) { return glGetError(); }

/* ---- evaluator orders past GL_MAX_EVAL_ORDER in a list ---- */

static void check_map_order_in_list(void)
{
    void *ctx = t_context_open(16, 16);
    static const GLfloat pts[6] = {0, 0, 0, 1, 1, 0};
    GLint max = 0;
    glGetIntegerv(GL_MAX_EVAL_ORDER, &max);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, pts);
    glNewList(1, GL_COMPILE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 1 << 26, pts);
    T_CHECK(error_now() == GL_INVALID_VALUE, "glMap1f order 2^26 in a list: no GL_INVALID_VALUE at compile time");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, max + 1, pts);
    T_CHECK(error_now() == GL_INVALID_VALUE, "glMap1f order MAX+1 in a list: no GL_INVALID_VALUE");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 1 << 26, pts);
    T_CHECK(error_now() == GL_INVALID_VALUE, "glMap2f vorder 2^26 in a list: no GL_INVALID_VALUE");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 1 << 26, 0, 1, 6, 2, pts);
    T_CHECK(error_now() == GL_INVALID_VALUE, "glMap2f uorder 2^26 in a list: no GL_INVALID_VALUE");
    glEndList();
    T_CHECK(error_now() == GL_NO_ERROR, "glEndList after the bad maps");
    glCallList(1);
    T_CHECK(error_now() == GL_INVALID_VALUE, "the list's bad map: no GL_INVALID_VALUE at execution");
    GLint order = 0;
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
    T_CHECK(order == 2, "the list's bad map changed the order to %d", order);
    t_context_close(ctx);
}

/* ---- LITGL_BYPASS while a list is compiled ---- */

static void pixel(GLubyte out[4])
{
    glFinish();
    glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

static void check_bypass_in_list(bool start_bypassed)
{
    const char *way = start_bypassed ? "bypass on -> off" : "bypass off -> on";
    void *ctx = t_context_open(8, 8);
    litglParameteri(LITGL_BYPASS, start_bypassed);
    glNewList(7, GL_COMPILE);
    glColor4f(0.25f, 0.5f, 0.75f, 1);
    litglParameteri(LITGL_BYPASS, !start_bypassed);
    GLint now = -1;
    litglGetIntegerv(LITGL_BYPASS, &now);
    T_CHECK(now == start_bypassed, "%s: the bypass changed inside the list", way);
    glEndList();
    T_CHECK(error_now() == GL_NO_ERROR, "%s: glEndList raised an error", way);
    litglGetIntegerv(LITGL_BYPASS, &now);
    T_CHECK(now == !start_bypassed, "%s: the bypass did not apply after glEndList", way);
    GLint index = -1;
    glGetIntegerv(GL_LIST_INDEX, &index);
    T_CHECK(index == 0, "%s: still compiling list %d after glEndList", way, index);
    /* Commands after glEndList run at once, not into some list. */
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    GLubyte px[4];
    pixel(px);
    T_CHECK(px[0] == 0 && px[1] == 255 && px[2] == 0, "%s: glClear after glEndList swallowed (%d %d %d)", way,
            px[0], px[1], px[2]);
    /* The list holds what was compiled, in the room that compiled it. */
    litglParameteri(LITGL_BYPASS, start_bypassed);
    glColor4f(0, 0, 0, 1);
    glCallList(7);
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    T_CHECK(c[0] == 0.25f && c[1] == 0.5f && c[2] == 0.75f, "%s: the list lost its glColor (%g %g %g)", way, c[0],
            c[1], c[2]);
    T_CHECK(error_now() == GL_NO_ERROR, "%s: an error after the list", way);
    t_context_close(ctx);
}

static void check_bypass_in_list_both(void)
{
    check_bypass_in_list(false);
    check_bypass_in_list(true);
}

/* ---- glDeleteLists on an empty name space ---- */

static void check_delete_lists_first(void)
{
    void *ctx = t_context_open(8, 8);
    glDeleteLists(1, 5);
    glDeleteLists(0, 0);
    T_CHECK(error_now() == GL_NO_ERROR, "glDeleteLists before any list: an error");
    T_CHECK(!glIsList(1), "glIsList(1) after deleting nothing");
    t_context_close(ctx);
}

/* ---- out-of-range float-to-integer conversions ---- */

/* What Mesa 22.3.6 alone (llvmpipe, x86-64) returns for every value
 * below: its (GLint) casts compile to cvttss2si/cvttsd2si, INT_MIN for
 * NaN and out-of-range values (measured with a program linked to libOSMesa
 * only). */
#define MESA_OUT_OF_RANGE INT_MIN

static void check_ints(const char *what, const GLint *v, int n)
{
    for (int i = 0; i < n; i++)
        T_CHECK(v[i] == MESA_OUT_OF_RANGE, "%s[%d] = %d, Mesa answers %d", what, i, v[i], MESA_OUT_OF_RANGE);
}

static void check_float_to_int(void)
{
    void *ctx = t_context_open(8, 8);
    const GLfloat amb[4] = {2.0f, -2.0f, 1e30f, NAN};
    const GLfloat pos[4] = {1e20f, -1e20f, 3e9f, INFINITY};
    const GLfloat dir[3] = {-3e9f, 2.5e9f, NAN};
    const GLfloat mamb[4] = {1.5f, -1.5f, INFINITY, -INFINITY};
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1e20f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 3e9f);
    glMaterialfv(GL_FRONT, GL_AMBIENT, mamb);
    glMaterialfv(GL_FRONT, GL_EMISSION, amb);
    GLint iv[4];
    glGetLightiv(GL_LIGHT0, GL_AMBIENT, iv);
    check_ints("glGetLightiv(GL_AMBIENT)", iv, 4);
    glGetLightiv(GL_LIGHT0, GL_POSITION, iv);
    check_ints("glGetLightiv(GL_POSITION)", iv, 4);
    glGetLightiv(GL_LIGHT0, GL_SPOT_DIRECTION, iv);
    check_ints("glGetLightiv(GL_SPOT_DIRECTION)", iv, 3);
    glGetLightiv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, iv);
    check_ints("glGetLightiv(GL_CONSTANT_ATTENUATION)", iv, 1);
    glGetLightiv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, iv);
    check_ints("glGetLightiv(GL_QUADRATIC_ATTENUATION)", iv, 1);
    glGetMaterialiv(GL_FRONT, GL_AMBIENT, iv);
    check_ints("glGetMaterialiv(GL_AMBIENT)", iv, 4);
    glGetMaterialiv(GL_FRONT, GL_EMISSION, iv);
    check_ints("glGetMaterialiv(GL_EMISSION)", iv, 4);
    T_CHECK(error_now() == GL_NO_ERROR, "an error from the queries");

    /* glCallLists(GL_FLOAT): an out-of-range name is INT_MIN (list
     * 0x80000000), an in-range one truncates. */
    glNewList(0x80000000u, GL_COMPILE);
    glColor3f(0.25f, 0.5f, 0.75f);
    glEndList();
    glNewList(5, GL_COMPILE);
    glColor3f(1, 0, 0);
    glEndList();
    const GLfloat names[4] = {1e10f, NAN, -3e9f, 5.9f};
    const float expect_r[4] = {0.25f, 0.25f, 0.25f, 1.0f};
    for (int k = 0; k < 4; k++) {
        glColor3f(0, 0, 0);
        glCallLists(1, GL_FLOAT, &names[k]);
        GLfloat c[4];
        glGetFloatv(GL_CURRENT_COLOR, c);
        T_CHECK(c[0] == expect_r[k], "glCallLists(GL_FLOAT, %g) ran the wrong list (red %g, Mesa's %g)", names[k],
                c[0], expect_r[k]);
    }
    T_CHECK(error_now() == GL_NO_ERROR, "an error from glCallLists");
    t_context_close(ctx);
}

/* ---- glEvalMesh up to INT_MAX ---- */

static void on_alarm(int sig)
{
    (void)sig;
    static const char msg[] = "FAIL: glEvalMesh with INT_MAX did not return\n";
    if (write(2, msg, sizeof msg - 1) < 0)
        _exit(2);
    _exit(1);
}

/* The map is the line (u, u, 0) and the grid INT_MAX segments on [0, 1],
 * so grid point i is at u = i / INT_MAX: the last three are visible. */
static void s_mesh_to_int_max(void *u)
{
    int dims = *(const int *)u;
    su_view();
    static const GLfloat line[6] = {0, 0, 0, 1, 1, 0};
    static const GLfloat patch[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, line);
    glEnable(GL_MAP1_VERTEX_3);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, patch);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid1f(INT_MAX, 0, 1);
    glMapGrid2f(INT_MAX, 0, 1, INT_MAX, 0, 1);
    if (dims == 1)
        glEvalMesh1(GL_POINT, INT_MAX - 2, INT_MAX);
    else if (dims == 2)
        glEvalMesh2(GL_POINT, INT_MAX - 1, INT_MAX, INT_MAX - 1, INT_MAX);
    else
        glEvalMesh2(GL_LINE, INT_MAX - 1, INT_MAX, INT_MAX - 1, INT_MAX);
}

static void check_eval_mesh_int_max(void)
{
    signal(SIGALRM, on_alarm);
    static const struct {
        int dims;
        size_t prims;
        const char *name;
    } cases[] = {
        {1, 3, "glEvalMesh1(GL_POINT, INT_MAX-2, INT_MAX)"},
        {2, 4, "glEvalMesh2(GL_POINT, .., INT_MAX)"},
        {3, 4, "glEvalMesh2(GL_LINE, .., INT_MAX)"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        t_feedback ours;
        alarm(60);
        bool ok = t_feedback_run(s_mesh_to_int_max, (void *)&cases[k].dims, false, &ours);
        alarm(0);
        T_CHECK(ok && ours.count == cases[k].prims, "%s: %zu primitives, expected %zu", cases[k].name, ours.count,
                cases[k].prims);
        printf("  %-44s %zu primitives\n", cases[k].name, ours.count);
        t_feedback_free(&ours);
    }
}

/* Every check, or (for running one under a debugger) the one named. */
int main(int argc, char **argv)
{
    static const struct {
        const char *name;
        void (*fn)(void);
    } checks[] = {
        {"map-order", check_map_order_in_list},
        {"bypass-list", check_bypass_in_list_both},
        {"delete-lists", check_delete_lists_first},
        {"float-to-int", check_float_to_int},
        {"eval-mesh", check_eval_mesh_int_max},
    };
    for (size_t k = 0; k < sizeof checks / sizeof checks[0]; k++)
        if (argc < 2 || strcmp(argv[1], checks[k].name) == 0)
            checks[k].fn();
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
