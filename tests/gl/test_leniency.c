/* Errors and leniency as the backend's (Mesa 22.3): every case runs once
 * through litgl and once with Mesa's own implementation (LITGL_BYPASS);
 * the errors must be the same, and so must the state or the lit colours
 * the call leaves.  The cases are piglit's geterror-inside-begin,
 * gl-1.0-beginend-coverage, gl-1.1-color-material-array and
 * normal3b3s-invariance, reduced. */
#include <GL/litgl.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "harness.h"

/* What a case leaves: the errors it reads, in order, and some floats. */
typedef struct outcome {
    GLenum err[4];
    float v[16];
} outcome;

typedef void (*case_fn)(outcome *o);

static void run(case_fn fn, bool mesa, outcome *o)
{
    memset(o, 0, sizeof *o);
    void *ctx = t_context_open(16, 16);
    if (mesa)
        litglParameteri(LITGL_BYPASS, GL_TRUE);
    fn(o);
    t_context_close(ctx);
}

/* Runs both; the errors must match, and the first nv floats. */
static void compare(const char *name, case_fn fn, int nv)
{
    outcome l, m;
    run(fn, false, &l);
    run(fn, true, &m);
    for (int i = 0; i < 4; i++)
        T_CHECK(l.err[i] == m.err[i], "%s: error %d is 0x%x under litgl, 0x%x on Mesa", name, i, l.err[i],
                m.err[i]);
    for (int i = 0; i < nv; i++)
        T_CHECK(l.v[i] == m.v[i] || (isnan(l.v[i]) && isnan(m.v[i])), "%s: value %d is %.9g under litgl, %.9g on Mesa",
                name, i, l.v[i], m.v[i]);
    printf("  %-44s errors 0x%x 0x%x 0x%x (Mesa 0x%x 0x%x 0x%x)\n", name, l.err[0], l.err[1], l.err[2], m.err[0],
           m.err[1], m.err[2]);
}

/* ---- glGetError between glBegin and glEnd: 0, and GL_INVALID_OPERATION
 * recorded for after glEnd unless an error is already pending ---- */

static void geterror_in_begin(outcome *o)
{
    glBegin(GL_POINTS);
    o->err[0] = glGetError();
    glEnd();
    o->err[1] = glGetError();
    o->err[2] = glGetError();
}

static void geterror_in_lit_begin(outcome *o)
{
    t_lit_view();
    geterror_in_begin(o);
}

static void geterror_in_begin_pending(outcome *o)
{
    glLightf(GL_LIGHT0 + 9, GL_SPOT_EXPONENT, 1); /* GL_INVALID_ENUM, pending */
    glBegin(GL_POINTS);
    o->err[0] = glGetError();
    glEnd();
    o->err[1] = glGetError();
    o->err[2] = glGetError();
}

static void geterror_in_lit_begin_pending(outcome *o)
{
    t_lit_view();
    geterror_in_begin_pending(o);
}

/* ---- single-value calls on vector parameters: Mesa takes (param, 0, 0, 0) ---- */

static void lightmodelf_ambient(outcome *o)
{
    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.25f);
    o->err[0] = glGetError();
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, o->v);
}

static void lightmodeli_ambient(outcome *o)
{
    glLightModeli(GL_LIGHT_MODEL_AMBIENT, 1 << 30);
    o->err[0] = glGetError();
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, o->v);
}

static void lightf_position(outcome *o)
{
    glTranslatef(1, 2, 3);
    glLightf(GL_LIGHT1, GL_POSITION, 3);
    o->err[0] = glGetError();
    glGetLightfv(GL_LIGHT1, GL_POSITION, o->v);
}

static void lighti_diffuse(outcome *o)
{
    glLighti(GL_LIGHT1, GL_DIFFUSE, 1 << 30);
    o->err[0] = glGetError();
    glGetLightfv(GL_LIGHT1, GL_DIFFUSE, o->v);
    glLightf(GL_LIGHT1, GL_SPOT_DIRECTION, 2);
    o->err[1] = glGetError();
    glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, o->v + 4);
}

/* Mesa's glMaterialf leaves the other three components uninitialised
 * (they are whatever its stack held), so only the first is compared;
 * glMateriali takes the integer unconverted. */
static void materialf_ambient(outcome *o)
{
    glMaterialf(GL_FRONT, GL_AMBIENT, 0.5f);
    o->err[0] = glGetError();
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, o->v);
    glMateriali(GL_BACK, GL_DIFFUSE, 3);
    o->err[1] = glGetError();
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, o->v + 1);
}

static void material_in_begin(outcome *o)
{
    t_lit_view();
    glBegin(GL_POINTS);
    glMaterialf(GL_FRONT, GL_AMBIENT, 0.5f);
    glMateriali(GL_FRONT, GL_SPECULAR, 1);
    glVertex3f(0, 0, 0);
    glEnd();
    o->err[0] = glGetError();
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, o->v);
    glGetMaterialfv(GL_FRONT, GL_SPECULAR, o->v + 1);
}

/* NaN passes Mesa's range checks (they are written "x < lo || x > hi"). */
static void nan_values(outcome *o)
{
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, NAN);
    o->err[0] = glGetError();
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, NAN);
    o->err[1] = glGetError();
    glMaterialf(GL_FRONT, GL_SHININESS, NAN);
    o->err[2] = glGetError();
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, NAN);
    o->err[3] = glGetError();
}

/* Lit with the NaN values accepted: litgl's colours stay finite
 * (lighting.md: the affected term is 0). */
static void lit_after_nan(void *user)
{
    (void)user;
    t_lit_view();
    glLightf(GL_LIGHT0, GL_POSITION, 0); /* (0, 0, 0, 0) */
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, NAN);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, NAN);
    glMaterialf(GL_FRONT, GL_SHININESS, NAN);
    static const GLfloat spec[4] = {1, 1, 1, 1};
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glNormal3f(0, 0, 1);
    glBegin(GL_TRIANGLES);
    glVertex3f(-1, -1, 0);
    glVertex3f(1, -1, 0);
    glVertex3f(0, 1, 0);
    glEnd();
}

static void check_lit_nan(void)
{
    t_feedback l;
    bool ok = t_feedback_run(lit_after_nan, NULL, false, &l);
    T_CHECK(ok && l.count == 1, "NaN values: feedback of one triangle");
    bool finite = true;
    for (size_t p = 0; ok && p < l.count; p++)
        for (int k = 0; k < l.prims[p].n; k++) {
            const t_fbvert *v = &l.prims[p].v[k];
            finite = finite && isfinite(v->r) && isfinite(v->g) && isfinite(v->b) && isfinite(v->a);
        }
    T_CHECK(finite, "NaN values: litgl's lit colours are finite");
    t_feedback_free(&l);
}

/* The lit colours a single-value call leaves: the same as Mesa's. */
static void draw_lit_quad(void)
{
    glNormal3f(0, 0, 1);
    glBegin(GL_TRIANGLES);
    glVertex3f(-1, -1, 0);
    glVertex3f(1, -1, 0);
    glVertex3f(0, 1, 0);
    glEnd();
}

static void lit_after_single_values(void *user)
{
    (void)user;
    t_lit_view();
    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.5f);
    glLighti(GL_LIGHT0, GL_DIFFUSE, 1 << 30);
    glLightf(GL_LIGHT0, GL_SPECULAR, 0.75f);
    glMateriali(GL_FRONT, GL_SPECULAR, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 10);
    draw_lit_quad();
}

static void check_lit_single_values(void)
{
    t_feedback l, m;
    bool ok = t_feedback_run(lit_after_single_values, NULL, false, &l) &&
              t_feedback_run(lit_after_single_values, NULL, true, &m);
    T_CHECK(ok, "single values: feedback");
    double d = ok ? t_feedback_compare(&l, &m) : -1;
    T_CHECK(d >= 0 && d <= 1.0 / 255, "single values: lit colours differ from Mesa's by %g", d);
    printf("  %-44s max colour difference %g\n", "lit after single-value calls", d);
    t_feedback_free(&l);
    t_feedback_free(&m);
}

/* ---- glTexParameterf/i on a vector parameter: GL_INVALID_ENUM at once,
 * accepted in a list, where Mesa records them as glTexParameterfv with
 * (param, 0, 0, 0) ---- */

static void texparameter_vector(outcome *o)
{
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 0.5f);
    o->err[0] = glGetError();
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 0.5f);
    glEndList();
    o->err[1] = glGetError();
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, o->v);
    static const GLfloat zero[4] = {0, 0, 0, 0};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, zero);
    glCallList(list);
    o->err[2] = glGetError();
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, o->v + 4);
    static const GLint iv[4] = {5, 6, 7, 8};
    glNewList(list, GL_COMPILE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 2);
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (const GLint[]){GL_CLAMP});
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, iv);
    glEndList();
    glCallList(list);
    o->err[3] = glGetError();
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, o->v + 8);
    GLint wrap;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &wrap);
    o->v[12] = (float)wrap;
}

/* ---- a list holding a pixel command, called inside glBegin/glEnd: one
 * GL_INVALID_OPERATION and nothing else ---- */

static GLubyte pixels[64 * 4];

static void pixel_list_in_begin(outcome *o, void (*command)(void))
{
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    command();
    glEndList();
    o->err[0] = glGetError();
    glBegin(GL_POINTS);
    glCallList(list);
    glEnd();
    o->err[1] = glGetError();
    o->err[2] = glGetError();
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    glEnd();
    command();
    glEndList();
    o->err[3] = glGetError();
    /* Compiled and executed inside glBegin/glEnd: one error now, one when
     * the list is called. */
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    command();
    glEnd();
    glEndList();
    o->v[0] = (float)glGetError();
    o->v[1] = (float)glGetError();
    glCallList(list);
    o->v[2] = (float)glGetError();
    o->v[3] = (float)glGetError();
}

/* Checked against Mesa's own answer as measured with Mesa 22.3.6 alone
 * (no litgl loaded), which is also the specification's: under
 * LITGL_BYPASS litgl's glBegin still marks a GL_COMPILE list's primitive
 * as begun, so bypass is no reference for lists here. */
static void check_pixel_list(const char *name, case_fn fn)
{
    outcome l;
    run(fn, false, &l);
    static const GLenum want[4] = {GL_NO_ERROR, GL_INVALID_OPERATION, GL_NO_ERROR, GL_NO_ERROR};
    static const float want_v[4] = {GL_INVALID_OPERATION, GL_NO_ERROR, GL_INVALID_OPERATION, GL_NO_ERROR};
    for (int i = 0; i < 4; i++) {
        T_CHECK(l.err[i] == want[i], "%s: error %d is 0x%x, Mesa's 0x%x", name, i, l.err[i], want[i]);
        T_CHECK(l.v[i] == want_v[i], "%s: error %d compiled inside glBegin is 0x%x, Mesa's 0x%x", name, i,
                (unsigned)l.v[i], (unsigned)want_v[i]);
    }
    printf("  %-44s errors 0x%x 0x%x 0x%x 0x%x, inside: 0x%x 0x%x 0x%x 0x%x\n", name, l.err[0], l.err[1], l.err[2],
           l.err[3], (unsigned)l.v[0], (unsigned)l.v[1], (unsigned)l.v[2], (unsigned)l.v[3]);
}

static void c_bitmap(void) { glBitmap(1, 1, 0, 0, 0, 0, pixels); }
static void c_drawpixels(void) { glDrawPixels(1, 1, GL_RGBA, GL_FLOAT, pixels); }
static void c_stipple(void) { glPolygonStipple(pixels); }
static void c_teximage2d(void) { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_FLOAT, NULL); }
static void c_teximage1d(void) { glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 1, 0, GL_RGBA, GL_FLOAT, NULL); }
static void bitmap_list(outcome *o) { pixel_list_in_begin(o, c_bitmap); }
static void drawpixels_list(outcome *o) { pixel_list_in_begin(o, c_drawpixels); }
static void stipple_list(outcome *o) { pixel_list_in_begin(o, c_stipple); }
static void teximage2d_list(outcome *o) { pixel_list_in_begin(o, c_teximage2d); }
static void teximage1d_list(outcome *o) { pixel_list_in_begin(o, c_teximage1d); }

/* ---- glArrayElement compiled and executed inside an unlit glBegin/glEnd
 * (piglit gl-1.0-beginend-coverage): allowed there, no error at all, with
 * and without an enabled vertex array.  Checked against Mesa 22.3.6 alone
 * (no litgl loaded), as the pixel lists above: it gave 0, 0 both times
 * (a program linked to OSMesa alone). ---- */
static const GLfloat one_vertex[3] = {0, 0, 0};

static void array_element_list(outcome *o)
{
    for (int en = 0; en < 2; en++) {
        if (en) {
            glVertexPointer(3, GL_FLOAT, 0, one_vertex);
            glEnableClientState(GL_VERTEX_ARRAY);
        }
        GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE_AND_EXECUTE);
        glBegin(GL_POINTS);
        glArrayElement(0);
        glEnd();
        glEndList();
        o->err[2 * en] = glGetError();
        glCallList(list);
        o->err[2 * en + 1] = glGetError();
        glDeleteLists(list, 1);
    }
}

static void check_array_element_list(void)
{
    outcome l;
    run(array_element_list, false, &l);
    for (int i = 0; i < 4; i++)
        T_CHECK(l.err[i] == GL_NO_ERROR, "glArrayElement in a GL_COMPILE_AND_EXECUTE glBegin: error %d is 0x%x, "
                "Mesa's 0", i, l.err[i]);
    printf("  %-44s errors 0x%x 0x%x 0x%x 0x%x\n", "array element compiled and executed in glBegin", l.err[0],
           l.err[1], l.err[2], l.err[3]);
}

/* ---- GL_PATCHES is a primitive mode of the backend's context (GL 4):
 * without a tessellation program Mesa refuses the draw with
 * GL_INVALID_OPERATION, not GL_INVALID_ENUM (piglit's tessellation tests
 * draw GL_PATCHES) ---- */

static void patches(outcome *o)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, (const GLfloat[9]){0});
    glDrawArrays(0x000E /* GL_PATCHES */, 0, 3);
    o->err[0] = glGetError();
    glBegin(0x000E);
    glEnd();
    o->err[1] = glGetError();
    t_lit_view();
    glDrawArrays(0x000E, 0, 3);
    o->err[2] = glGetError();
}

/* ---- glEnable/glDisable/glIsEnabled of a client array: Mesa takes them
 * as glEnableClientState/glDisableClientState ---- */

static const GLfloat tri[9] = {-1, -1, 0, 1, -1, 0, 0, 1, 0};
static const GLfloat tri_normals[9] = {0, 0, 1, 0.6f, 0, 0.8f, 0, 0.6f, 0.8f};
static const GLfloat tri_colors[12] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1};

static void enabled_arrays(outcome *o)
{
    glEnable(GL_VERTEX_ARRAY);
    glEnable(GL_NORMAL_ARRAY);
    glEnable(GL_COLOR_ARRAY);
    o->err[0] = glGetError();
    o->v[0] = glIsEnabled(GL_VERTEX_ARRAY);
    o->v[1] = glIsEnabled(GL_NORMAL_ARRAY);
    glDisable(GL_NORMAL_ARRAY);
    o->v[2] = glIsEnabled(GL_NORMAL_ARRAY);
    GLboolean b;
    glGetBooleanv(GL_COLOR_ARRAY, &b);
    o->v[3] = b;
    o->err[1] = glGetError();
}

static void draw_enabled_arrays(void *user)
{
    bool in_list = user != NULL;
    t_lit_view();
    glEnable(GL_COLOR_MATERIAL);
    glVertexPointer(3, GL_FLOAT, 0, tri);
    glNormalPointer(GL_FLOAT, 0, tri_normals);
    glColorPointer(4, GL_FLOAT, 0, tri_colors);
    GLuint list = 0;
    if (in_list) {
        /* glEnable is compiled; replaying it changes the client state. */
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
    }
    glEnable(GL_VERTEX_ARRAY);
    glEnable(GL_NORMAL_ARRAY);
    glEnable(GL_COLOR_ARRAY);
    if (in_list) {
        glEndList();
        glCallList(list);
    }
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_COLOR_ARRAY);
    glColor3f(0.2f, 0.3f, 0.9f);
    glTranslatef(0.5f, 0, 0);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

static void check_enabled_arrays_lit(bool in_list)
{
    const char *name = in_list ? "glEnable(client array) in a list, draw" : "glEnable(client array), draw";
    static int in_list_flag;
    void *user = in_list ? &in_list_flag : NULL;
    t_feedback l, m;
    long long before = t_lit_vertices();
    bool ok = t_feedback_run(draw_enabled_arrays, user, false, &l);
    long long lit = t_lit_vertices() - before;
    ok = ok && t_feedback_run(draw_enabled_arrays, user, true, &m);
    T_CHECK(ok, "%s: feedback", name);
    T_CHECK(lit >= 6, "%s: litgl lit %lld vertices, not the 6 drawn", name, lit);
    double d = ok ? t_feedback_compare(&l, &m) : -1;
    T_CHECK(d >= 0 && d <= 1.0 / 255, "%s: lit colours differ from Mesa's by %g", name, d);
    printf("  %-44s lit %lld, max colour difference %g\n", name, lit, d);
    t_feedback_free(&l);
    t_feedback_free(&m);
}

int main(void)
{
    compare("glGetError inside glBegin/glEnd", geterror_in_begin, 0);
    compare("glGetError inside a lit glBegin/glEnd", geterror_in_lit_begin, 0);
    compare("glGetError inside glBegin/glEnd, error pending", geterror_in_begin_pending, 0);
    compare("glGetError inside lit glBegin/glEnd, pending", geterror_in_lit_begin_pending, 0);
    outcome o;
    run(geterror_in_begin, false, &o);
    T_CHECK(o.err[0] == GL_NO_ERROR && o.err[1] == GL_INVALID_OPERATION && o.err[2] == GL_NO_ERROR,
            "glGetError inside glBegin/glEnd: 0, then GL_INVALID_OPERATION after glEnd");

    compare("glLightModelf(GL_LIGHT_MODEL_AMBIENT)", lightmodelf_ambient, 4);
    compare("glLightModeli(GL_LIGHT_MODEL_AMBIENT)", lightmodeli_ambient, 4);
    compare("glLightf(GL_POSITION)", lightf_position, 4);
    compare("glLighti(GL_DIFFUSE), glLightf(GL_SPOT_DIRECTION)", lighti_diffuse, 7);
    compare("glMaterialf(GL_AMBIENT), glMateriali(GL_DIFFUSE)", materialf_ambient, 2);
    run(materialf_ambient, false, &o);
    T_CHECK(o.v[1] == 3 && o.v[2] == 0 && o.v[3] == 0 && o.v[4] == 0, "glMateriali(GL_DIFFUSE, 3) is (3, 0, 0, 0)");
    compare("glMaterialf/i between glBegin and glEnd", material_in_begin, 2);
    compare("NaN spot exponent, cutoff, shininess, attenuation", nan_values, 0);
    check_lit_single_values();
    check_lit_nan();

    compare("glTexParameterf/i on GL_TEXTURE_BORDER_COLOR", texparameter_vector, 13);

    check_pixel_list("list of glBitmap inside glBegin/glEnd", bitmap_list);
    check_pixel_list("list of glDrawPixels inside glBegin/glEnd", drawpixels_list);
    check_pixel_list("list of glPolygonStipple inside glBegin/glEnd", stipple_list);
    check_pixel_list("list of glTexImage2D inside glBegin/glEnd", teximage2d_list);
    check_pixel_list("list of glTexImage1D inside glBegin/glEnd", teximage1d_list);
    check_array_element_list();

    compare("glDrawArrays(GL_PATCHES), glBegin(GL_PATCHES)", patches, 0);
    compare("glEnable/glIsEnabled(client arrays)", enabled_arrays, 4);
    check_enabled_arrays_lit(false);
    check_enabled_arrays_lit(true);

    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
