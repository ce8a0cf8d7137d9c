/* Lighting state through the GL API: the defaults of lighting.md, the
 * validation errors (state left unchanged), glMaterial between glBegin and
 * glEnd, the matrix stack errors; each error case is also run with Mesa's
 * own implementation (LITGL_BYPASS) and the two answers compared. */
#include <GL/litgl.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "harness.h"

static bool near4(const float *a, float x, float y, float z, float w)
{
    return fabsf(a[0] - x) < 1e-6f && fabsf(a[1] - y) < 1e-6f && fabsf(a[2] - z) < 1e-6f && fabsf(a[3] - w) < 1e-6f;
}

static void check_defaults(void)
{
    float v[4];
    for (int i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + (GLenum)i;
        float one = i == 0 ? 1.0f : 0.0f;
        glGetLightfv(l, GL_AMBIENT, v);
        T_CHECK(near4(v, 0, 0, 0, 1), "light %d ambient default", i);
        glGetLightfv(l, GL_DIFFUSE, v);
        T_CHECK(near4(v, one, one, one, 1), "light %d diffuse default", i);
        glGetLightfv(l, GL_SPECULAR, v);
        T_CHECK(near4(v, one, one, one, 1), "light %d specular default", i);
        glGetLightfv(l, GL_POSITION, v);
        T_CHECK(near4(v, 0, 0, 1, 0), "light %d position default", i);
        v[3] = 7;
        glGetLightfv(l, GL_SPOT_DIRECTION, v);
        T_CHECK(near4(v, 0, 0, -1, 7), "light %d spot direction default (3 values)", i);
        glGetLightfv(l, GL_SPOT_EXPONENT, v);
        T_CHECK(v[0] == 0, "spot exponent default");
        glGetLightfv(l, GL_SPOT_CUTOFF, v);
        T_CHECK(v[0] == 180, "spot cutoff default");
        glGetLightfv(l, GL_CONSTANT_ATTENUATION, v);
        T_CHECK(v[0] == 1, "constant attenuation default");
        glGetLightfv(l, GL_LINEAR_ATTENUATION, v);
        T_CHECK(v[0] == 0, "linear attenuation default");
        glGetLightfv(l, GL_QUADRATIC_ATTENUATION, v);
        T_CHECK(v[0] == 0, "quadratic attenuation default");
        T_CHECK(!glIsEnabled(l), "light %d disabled by default", i);
    }
    GLenum faces[2] = {GL_FRONT, GL_BACK};
    for (int f = 0; f < 2; f++) {
        glGetMaterialfv(faces[f], GL_AMBIENT, v);
        T_CHECK(near4(v, 0.2f, 0.2f, 0.2f, 1), "material ambient default");
        glGetMaterialfv(faces[f], GL_DIFFUSE, v);
        T_CHECK(near4(v, 0.8f, 0.8f, 0.8f, 1), "material diffuse default");
        glGetMaterialfv(faces[f], GL_SPECULAR, v);
        T_CHECK(near4(v, 0, 0, 0, 1), "material specular default");
        glGetMaterialfv(faces[f], GL_EMISSION, v);
        T_CHECK(near4(v, 0, 0, 0, 1), "material emission default");
        glGetMaterialfv(faces[f], GL_SHININESS, v);
        T_CHECK(v[0] == 0, "shininess default");
    }
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    T_CHECK(near4(v, 0.2f, 0.2f, 0.2f, 1), "scene ambient default");
    T_CHECK(!glIsEnabled(GL_LIGHTING) && !glIsEnabled(GL_COLOR_MATERIAL) && !glIsEnabled(GL_NORMALIZE) &&
                !glIsEnabled(GL_RESCALE_NORMAL),
            "enables off by default");
    T_CHECK(glGetError() == GL_NO_ERROR, "no error after the default queries");
}

/* A call that must fail, the error GL gives, and a query showing the state
 * was left alone. */
typedef struct err_case {
    const char *name;
    void (*call)(void);
    GLenum expected;
    bool mesa_departs; /* Mesa accepts what the specification rejects */
} err_case;

static void c_spot_exponent_neg(void) { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1); }
static void c_spot_exponent_big(void) { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.5f); }
static void c_spot_cutoff_91(void) { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91); }
static void c_spot_cutoff_neg(void) { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -0.5f); }
static void c_spot_cutoff_179(void) { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 179); }
static void c_att_neg(void) { glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -0.1f); }
static void c_att_neg_v(void)
{
    GLfloat v[1] = {-2};
    glLightfv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, v);
}
static void c_shininess_big(void) { glMaterialf(GL_FRONT, GL_SHININESS, 129); }
static void c_shininess_neg(void) { glMateriali(GL_FRONT_AND_BACK, GL_SHININESS, -1); }
static void c_bad_light(void) { glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1); }
static void c_bad_light_pname(void) { glLightf(GL_LIGHT0, GL_SHININESS, 1); }
static void c_bad_face(void) { glMaterialf(GL_LEFT, GL_SHININESS, 1); }
static void c_bad_mat_pname(void) { glMaterialf(GL_FRONT, GL_POSITION, 1); }
static void c_model_bad(void) { glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_RED); }
static void c_model_pname(void) { glLightModelf(GL_SHININESS, 1); }
static void c_cm_face(void) { glColorMaterial(GL_LEFT, GL_DIFFUSE); }
static void c_cm_mode(void) { glColorMaterial(GL_FRONT, GL_POSITION); }
static void c_get_material_both(void)
{
    GLfloat v[4];
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v);
}
static void c_light_in_begin(void)
{
    glBegin(GL_POINTS);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3);
    glEnd();
}
static void c_enable_in_begin(void)
{
    glBegin(GL_TRIANGLES);
    glEnable(GL_LIGHT1);
    glEnd();
}
static void c_push_overflow(void)
{
    GLint depth;
    glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &depth);
    glMatrixMode(GL_MODELVIEW);
    for (int i = 0; i < depth; i++)
        glPushMatrix();
}
static void c_pop_underflow(void) { glPopMatrix(); }
static void c_projection_overflow(void)
{
    GLint depth;
    glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &depth);
    glMatrixMode(GL_PROJECTION);
    for (int i = 0; i < depth; i++)
        glPushMatrix();
}
static void c_frustum_near0(void) { glFrustum(-1, 1, -1, 1, 0, 10); }
static void c_ortho_flat(void) { glOrtho(1, 1, -1, 1, -1, 1); }
static void c_matrix_mode(void) { glMatrixMode(GL_LIGHT0); }
static void c_end_without_begin(void) { glEnd(); }
static void c_begin_bad_mode(void) { glBegin(0x20); }
static void c_draw_bad_mode(void) { glDrawArrays(0x20, 0, 3); }
static void c_draw_neg_count(void) { glDrawArrays(GL_TRIANGLES, 0, -1); }
static void c_elements_bad_type(void)
{
    static const GLint idx[3] = {0, 1, 2};
    glDrawElements(GL_TRIANGLES, 3, GL_INT, idx);
}
static void c_vertex_pointer_size(void) { glVertexPointer(5, GL_FLOAT, 0, NULL); }
static void c_color_pointer_type(void) { glColorPointer(4, GL_RED, 0, NULL); }

/* Two calls the specification rejects and Mesa accepts, NaN spot
 * exponent and glLightf on a vector parameter, are accepted by litgl as by
 * Mesa (README): test_leniency compares them with Mesa. */
static const err_case cases[] = {
    {"spot exponent -1", c_spot_exponent_neg, GL_INVALID_VALUE, false},
    {"spot exponent 128.5", c_spot_exponent_big, GL_INVALID_VALUE, false},
    {"spot cutoff 91", c_spot_cutoff_91, GL_INVALID_VALUE, false},
    {"spot cutoff -0.5", c_spot_cutoff_neg, GL_INVALID_VALUE, false},
    {"spot cutoff 179", c_spot_cutoff_179, GL_INVALID_VALUE, false},
    {"linear attenuation -0.1", c_att_neg, GL_INVALID_VALUE, false},
    {"quadratic attenuation -2 (fv)", c_att_neg_v, GL_INVALID_VALUE, false},
    {"shininess 129", c_shininess_big, GL_INVALID_VALUE, false},
    {"shininess -1", c_shininess_neg, GL_INVALID_VALUE, false},
    {"GL_LIGHT8", c_bad_light, GL_INVALID_ENUM, false},
    {"glLight pname", c_bad_light_pname, GL_INVALID_ENUM, false},
    {"glMaterial face", c_bad_face, GL_INVALID_ENUM, false},
    {"glMaterial pname", c_bad_mat_pname, GL_INVALID_ENUM, false},
    {"colour control value", c_model_bad, GL_INVALID_ENUM, false},
    {"glLightModel pname", c_model_pname, GL_INVALID_ENUM, false},
    {"glColorMaterial face", c_cm_face, GL_INVALID_ENUM, false},
    {"glColorMaterial mode", c_cm_mode, GL_INVALID_ENUM, false},
    {"glGetMaterial FRONT_AND_BACK", c_get_material_both, GL_INVALID_ENUM, false},
    {"glLight between Begin/End", c_light_in_begin, GL_INVALID_OPERATION, false},
    {"glEnable between Begin/End", c_enable_in_begin, GL_INVALID_OPERATION, false},
    {"modelview push overflow", c_push_overflow, GL_STACK_OVERFLOW, false},
    {"modelview pop underflow", c_pop_underflow, GL_STACK_UNDERFLOW, false},
    {"projection push overflow", c_projection_overflow, GL_STACK_OVERFLOW, false},
    {"glFrustum near 0", c_frustum_near0, GL_INVALID_VALUE, false},
    {"glOrtho left == right", c_ortho_flat, GL_INVALID_VALUE, false},
    {"glMatrixMode bad", c_matrix_mode, GL_INVALID_ENUM, false},
    {"glEnd without glBegin", c_end_without_begin, GL_INVALID_OPERATION, false},
    {"glBegin bad mode", c_begin_bad_mode, GL_INVALID_ENUM, false},
    {"glDrawArrays bad mode", c_draw_bad_mode, GL_INVALID_ENUM, false},
    {"glDrawArrays count -1", c_draw_neg_count, GL_INVALID_VALUE, false},
    {"glDrawElements GL_INT", c_elements_bad_type, GL_INVALID_ENUM, false},
    {"glVertexPointer size 5", c_vertex_pointer_size, GL_INVALID_VALUE, false},
    {"glColorPointer type", c_color_pointer_type, GL_INVALID_ENUM, false},
};

/* Everything a failed call could have touched, in one snapshot. */
typedef struct snapshot {
    float light[10][4], mat[2][5][4], model[4];
    GLint cm[2], depth[2];
} snapshot;

static void snap(snapshot *s)
{
    memset(s, 0, sizeof *s);
    static const GLenum lp[10] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION,
                                  GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
                                  GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION};
    for (int i = 0; i < 10; i++)
        glGetLightfv(GL_LIGHT0, lp[i], s->light[i]);
    static const GLenum mp[5] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS};
    for (int f = 0; f < 2; f++)
        for (int i = 0; i < 5; i++)
            glGetMaterialfv(f ? GL_BACK : GL_FRONT, mp[i], s->mat[f][i]);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, s->model);
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, &s->cm[0]);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &s->cm[1]);
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &s->depth[0]);
}

static GLenum run_case(const err_case *c, bool mesa, bool *unchanged)
{
    void *ctx = t_context_open(8, 8);
    if (mesa)
        litglParameteri(LITGL_BYPASS, GL_TRUE);
    snapshot before, after;
    snap(&before);
    c->call();
    GLenum e = glGetError();
    while (glGetError() != GL_NO_ERROR) {
    }
    snap(&after);
    /* The overflow cases legitimately pushed depth-1 times first. */
    after.depth[0] = before.depth[0];
    *unchanged = memcmp(&before, &after, sizeof before) == 0;
    t_context_close(ctx);
    return e;
}

static void check_errors(void)
{
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        bool same_l, same_m;
        GLenum ours = run_case(&cases[i], false, &same_l);
        GLenum mesa = run_case(&cases[i], true, &same_m);
        T_CHECK(ours == cases[i].expected, "%s: litgl gives 0x%x, the specification 0x%x", cases[i].name, ours,
                cases[i].expected);
        T_CHECK(same_l, "%s: litgl changed state on error", cases[i].name);
        T_CHECK(ours == mesa || cases[i].mesa_departs, "%s: litgl gives 0x%x, Mesa 0x%x", cases[i].name, ours, mesa);
        T_CHECK(!cases[i].mesa_departs || ours != mesa, "%s: Mesa no longer departs; update the list", cases[i].name);
        printf("  %-34s spec 0x%04x  litgl 0x%04x  mesa 0x%04x%s\n", cases[i].name, cases[i].expected, ours, mesa,
               cases[i].mesa_departs ? "  (Mesa departs)" : "");
    }
}

/* glMaterial between glBegin and glEnd is allowed and takes effect. */
static void check_material_in_begin(void)
{
    void *ctx = t_context_open(8, 8);
    glEnable(GL_LIGHTING);
    glBegin(GL_POINTS);
    glMaterialf(GL_FRONT, GL_SHININESS, 17);
    GLfloat d[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    glMaterialfv(GL_BACK, GL_DIFFUSE, d);
    glVertex3f(0, 0, 0);
    glEnd();
    T_CHECK(glGetError() == GL_NO_ERROR, "glMaterial between Begin/End gives no error");
    float v[4];
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
    T_CHECK(v[0] == 17, "shininess set between Begin/End: %g", v[0]);
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, v);
    T_CHECK(near4(v, 0.1f, 0.2f, 0.3f, 0.4f), "back diffuse set between Begin/End");
    t_context_close(ctx);
}

/* Colour material: the current colour is the material, and glGetMaterial
 * sees it. */
static void check_color_material_state(void)
{
    void *ctx = t_context_open(8, 8);
    glColor4f(0.3f, 0.4f, 0.5f, 0.6f);
    glColorMaterial(GL_BACK, GL_SPECULAR);
    glEnable(GL_COLOR_MATERIAL);
    float v[4];
    glGetMaterialfv(GL_BACK, GL_SPECULAR, v);
    T_CHECK(near4(v, 0.3f, 0.4f, 0.5f, 0.6f), "enabling colour material takes the current colour");
    glColor3f(0.9f, 0.8f, 0.7f);
    glGetMaterialfv(GL_BACK, GL_SPECULAR, v);
    T_CHECK(near4(v, 0.9f, 0.8f, 0.7f, 1.0f), "glColor updates the tracked material");
    glGetMaterialfv(GL_FRONT, GL_SPECULAR, v);
    T_CHECK(near4(v, 0, 0, 0, 1), "the other face is untouched");
    GLint face;
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, &face);
    T_CHECK(face == GL_BACK && glIsEnabled(GL_COLOR_MATERIAL), "colour material face/enable queries");
    t_context_close(ctx);
}

/* Positions and spot directions are stored in eye coordinates. */
static void check_eye_coordinates(void)
{
    void *ctx = t_context_open(8, 8);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1, 2, 3);
    glRotatef(90, 0, 0, 1);
    GLfloat p[4] = {1, 0, 0, 1}, d[3] = {1, 0, 0};
    glLightfv(GL_LIGHT2, GL_POSITION, p);
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, d);
    float v[4];
    glGetLightfv(GL_LIGHT2, GL_POSITION, v);
    T_CHECK(near4(v, 1, 3, 3, 1), "position in eye coordinates: %g %g %g %g", v[0], v[1], v[2], v[3]);
    v[3] = 0;
    glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, v);
    T_CHECK(fabsf(v[0]) < 1e-6f && fabsf(v[1] - 1) < 1e-6f && fabsf(v[2]) < 1e-6f,
            "spot direction by the upper 3x3 only: %g %g %g", v[0], v[1], v[2]);
    GLint iv[4];
    glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv);
    T_CHECK(iv[0] == 2147483647, "glGetLightiv maps 1.0 to the largest integer");
    t_context_close(ctx);
}

int main(void)
{
    void *ctx = t_context_open(8, 8);
    check_defaults();
    t_context_close(ctx);
    check_errors();
    check_material_in_begin();
    check_color_material_state();
    check_eye_coordinates();
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
