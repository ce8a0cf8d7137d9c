/* Every lighting state setter reaches the lit output.  litgl keeps its
 * lighting plan from one draw to the next and recomputes only what
 * changed (lgl_plan_update); a plan that missed a change would light the
 * next draw with the old state.  Each case draws, makes one change, and
 * draws again (new vertices, glBegin/glEnd and glDrawArrays); the feedback
 * colours must be Mesa's for the same calls.  Each case is also run
 * without its change, and Mesa's colours must then differ: the change is
 * visible, so a stale plan fails the case. */
#define GL_GLEXT_PROTOTYPES 1
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sources_util.h"

/* Small triangles on a grid, normals spread over the sphere; odd ones
 * wound clockwise (back-facing), so back materials and two-sided lighting
 * show.  shift moves the second draw's vertices (object coordinates). */
enum { TRIS = 24 };
static GLfloat pos[TRIS * 9], nrm[TRIS * 9];

static void make_triangles(float shift)
{
    for (int t = 0; t < TRIS; t++) {
        float cx = -2.4f + 0.4f * (float)(t % 12) + shift, cy = t < 12 ? 1.2f : -1.2f;
        static const float dx[3] = {0, 0.3f, 0}, dy[3] = {0, 0, 0.3f};
        for (int k = 0; k < 3; k++) {
            int v = t % 2 ? 2 - k : k;
            GLfloat *p = pos + 9 * t + 3 * v, *n = nrm + 9 * t + 3 * v;
            p[0] = cx + dx[k], p[1] = cy + dy[k] + (shift != 0 ? -0.6f : 0), p[2] = 0.1f * (float)k;
            float a = 0.7f * (float)t + 0.9f * (float)k, b = 0.35f * (float)t;
            n[0] = 0.8f * cosf(a) * sinf(b + 0.4f), n[1] = 0.8f * sinf(a) * sinf(b + 0.4f), n[2] = cosf(b + 0.4f);
        }
    }
}

static void draw_both(void)
{
    glBegin(GL_TRIANGLES);
    for (int v = 0; v < TRIS * 3; v++) {
        glNormal3fv(nrm + 3 * v);
        glVertex3fv(pos + 3 * v);
    }
    glEnd();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glPushMatrix();
    glTranslatef(0, 0, 0.5f); /* the same triangles, in front */
    glDrawArrays(GL_TRIANGLES, 0, TRIS * 3);
    glPopMatrix();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
}

/* Two lights: 0 directional, 1 positional with attenuation and a cone;
 * specular materials, different front and back; two-sided lighting on. */
static void base_state(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3, 3, -3, 3, -20, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    GLfloat p0[4] = {1, 1, 2, 0}, p1[4] = {0, 0, 2.5f, 1}, d1[3] = {0, 0, -1};
    GLfloat d0[4] = {0.6f, 0.6f, 0.5f, 1}, c1[4] = {0.4f, 0.5f, 0.6f, 1}, a1[4] = {0.1f, 0.05f, 0, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, d0);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, c1);
    glLightfv(GL_LIGHT1, GL_SPECULAR, c1);
    glLightfv(GL_LIGHT1, GL_AMBIENT, a1);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, d1);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 60);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 2);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
    GLfloat spec[4] = {0.5f, 0.5f, 0.5f, 1}, back[4] = {0.2f, 0.6f, 0.3f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glTranslatef(0, 0, -5);
}

static void c_light_ambient(void) { GLfloat v[4] = {0.3f, 0.1f, 0.2f, 1}; glLightfv(GL_LIGHT0, GL_AMBIENT, v); }
static void c_light_diffuse(void) { GLfloat v[4] = {0.1f, 0.9f, 0.2f, 1}; glLightfv(GL_LIGHT0, GL_DIFFUSE, v); }
static void c_light_specular(void) { GLfloat v[4] = {0.9f, 0.2f, 0.2f, 1}; glLightfv(GL_LIGHT0, GL_SPECULAR, v); }
static void c_light_position(void) { GLfloat v[4] = {-1, 0.5f, 1, 0}; glLightfv(GL_LIGHT0, GL_POSITION, v); }
static void c_light_position_matrix(void)
{
    GLfloat v[4] = {1, 1, 2, 0}; /* the same values, under another modelview */
    glPushMatrix();
    glRotatef(70, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, v);
    glPopMatrix();
}
static void c_light_positional_move(void) { GLfloat v[4] = {1.5f, -1, 2, 1}; glLightfv(GL_LIGHT1, GL_POSITION, v); }
static void c_spot_direction(void) { GLfloat v[3] = {0.3f, 0.2f, -1}; glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, v); }
static void c_spot_exponent(void) { glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 30); }
static void c_spot_cutoff(void) { glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 12); }
static void c_constant_att(void) { glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 2.5f); }
static void c_linear_att(void) { GLfloat v = 0.6f; glLightfv(GL_LIGHT1, GL_LINEAR_ATTENUATION, &v); }
static void c_quadratic_att(void) { glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.2f); }
static void c_enable_light(void)
{
    GLfloat v[4] = {0.8f, 0.1f, 0.6f, 1}, p[4] = {-1, -1, 1, 0};
    glLightfv(GL_LIGHT3, GL_DIFFUSE, v);
    glLightfv(GL_LIGHT3, GL_POSITION, p);
    glEnable(GL_LIGHT3);
}
static void c_disable_light(void) { glDisable(GL_LIGHT0); }
static void c_model_ambient(void) { GLfloat v[4] = {0.6f, 0.1f, 0.5f, 1}; glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v); }
static void c_local_viewer(void) { glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE); }
static void c_one_side(void) { glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0); }
static void c_mat_ambient(void) { GLfloat v[4] = {0.9f, 0.9f, 0.1f, 1}; glMaterialfv(GL_FRONT, GL_AMBIENT, v); }
static void c_mat_diffuse(void) { GLfloat v[4] = {0.1f, 0.3f, 0.9f, 1}; glMaterialfv(GL_FRONT, GL_DIFFUSE, v); }
static void c_mat_specular(void) { GLfloat v[4] = {0, 0, 0, 1}; glMaterialfv(GL_FRONT, GL_SPECULAR, v); }
static void c_mat_emission(void) { GLfloat v[4] = {0.3f, 0, 0.2f, 1}; glMaterialfv(GL_FRONT, GL_EMISSION, v); }
static void c_mat_shininess(void) { glMateriali(GL_FRONT_AND_BACK, GL_SHININESS, 90); }
static void c_mat_ambient_diffuse(void)
{
    GLfloat v[4] = {0.7f, 0.2f, 0.1f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, v);
}
static void c_mat_back(void) { GLfloat v[4] = {0.9f, 0.1f, 0.9f, 1}; glMaterialfv(GL_BACK, GL_DIFFUSE, v); }
static void c_color_material(void)
{
    glColor3f(0.1f, 0.9f, 0.9f);
    glEnable(GL_COLOR_MATERIAL);
}
static void c_color_material_mode(void)
{
    glColor3f(0.9f, 0.9f, 0.1f);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_EMISSION);
}
static void c_color_under_cm(void)
{
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.2f, 0.8f, 0.3f);
}
static void c_normalize(void)
{
    glScalef(0.5f, 0.5f, 0.5f); /* shorter normals, scaled back up */
    glEnable(GL_NORMALIZE);
}
static void c_rescale(void)
{
    glScalef(0.5f, 0.5f, 0.5f);
    glEnable(GL_RESCALE_NORMAL);
}
static void c_scale(void) { glScalef(0.5f, 0.7f, 0.5f); }
static void c_rotate(void) { glRotatef(40, 1, 0.3f, 0); }
static void c_translate_local_viewer(void) { glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE); }
static void c_load_matrix(void)
{
    GLfloat m[16] = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1};
    glLoadMatrixf(m);
}
static void c_mult_matrix(void)
{
    GLdouble m[16] = {1, 0, 0, 0, 0, 0.6, 0.8, 0, 0, -0.8, 0.6, 0, 0, 0, 0, 1};
    glMultMatrixd(m);
}
static void c_pop_matrix(void)
{
    glPopMatrix(); /* pushed by the case's set-up, with a rotation */
}
static void c_pop_attrib(void)
{
    glPopAttrib(); /* GL_LIGHTING_BIT, pushed before a change of diffuse */
}
static void c_list(void)
{
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    GLfloat v[4] = {0.2f, 0.2f, 0.9f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30);
    glEndList();
    glCallList(l);
    glDeleteLists(l, 1);
}
static void c_material_in_begin(void)
{
    GLfloat v[4] = {0.9f, 0.5f, 0.1f, 1};
    glBegin(GL_POINTS);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v);
    glEnd();
}

/* Set-ups a case needs before its first draw. */
static void s_none(void) {}
static void s_push_rotated(void)
{
    glPushMatrix();
    glRotatef(50, 0, 0, 1);
}
static void s_push_lighting(void)
{
    glPushAttrib(GL_LIGHTING_BIT);
    GLfloat v[4] = {0.9f, 0.1f, 0.1f, 1};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, v);
}
static void s_local_viewer(void) { glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE); }
static void s_translate(void) { glTranslatef(1.5f, 0, 0); }

typedef struct setter_case {
    const char *name;
    void (*setup)(void), (*change)(void);
} setter_case;

static const setter_case cases[] = {
    {"glLightfv GL_AMBIENT", s_none, c_light_ambient},
    {"glLightfv GL_DIFFUSE", s_none, c_light_diffuse},
    {"glLightfv GL_SPECULAR", s_none, c_light_specular},
    {"glLightfv GL_POSITION (directional)", s_none, c_light_position},
    {"glLightfv GL_POSITION under another modelview", s_none, c_light_position_matrix},
    {"glLightfv GL_POSITION (positional)", s_none, c_light_positional_move},
    {"glLightfv GL_SPOT_DIRECTION", s_none, c_spot_direction},
    {"glLightf GL_SPOT_EXPONENT", s_none, c_spot_exponent},
    {"glLighti GL_SPOT_CUTOFF", s_none, c_spot_cutoff},
    {"glLightf GL_CONSTANT_ATTENUATION", s_none, c_constant_att},
    {"glLightfv GL_LINEAR_ATTENUATION", s_none, c_linear_att},
    {"glLightf GL_QUADRATIC_ATTENUATION", s_none, c_quadratic_att},
    {"glEnable GL_LIGHT3", s_none, c_enable_light},
    {"glDisable GL_LIGHT0", s_none, c_disable_light},
    {"glLightModelfv GL_LIGHT_MODEL_AMBIENT", s_none, c_model_ambient},
    {"glLightModeli GL_LIGHT_MODEL_LOCAL_VIEWER", s_none, c_local_viewer},
    {"glLightModelf GL_LIGHT_MODEL_TWO_SIDE off", s_none, c_one_side},
    {"glMaterialfv GL_FRONT GL_AMBIENT", s_none, c_mat_ambient},
    {"glMaterialfv GL_FRONT GL_DIFFUSE", s_none, c_mat_diffuse},
    {"glMaterialfv GL_FRONT GL_SPECULAR", s_none, c_mat_specular},
    {"glMaterialfv GL_FRONT GL_EMISSION", s_none, c_mat_emission},
    {"glMateriali GL_SHININESS", s_none, c_mat_shininess},
    {"glMaterialfv GL_AMBIENT_AND_DIFFUSE", s_none, c_mat_ambient_diffuse},
    {"glMaterialfv GL_BACK GL_DIFFUSE", s_none, c_mat_back},
    {"glEnable GL_COLOR_MATERIAL", s_none, c_color_material},
    {"glColorMaterial GL_FRONT GL_EMISSION", s_none, c_color_material_mode},
    {"glColor3f under colour material", s_none, c_color_under_cm},
    {"glEnable GL_NORMALIZE", s_none, c_normalize},
    {"glEnable GL_RESCALE_NORMAL", s_none, c_rescale},
    {"glScalef", s_none, c_scale},
    {"glRotatef", s_none, c_rotate},
    {"glTranslatef, local viewer", s_local_viewer, s_translate},
    {"glLightModeli GL_LIGHT_MODEL_LOCAL_VIEWER after a translation", s_translate, c_translate_local_viewer},
    {"glTranslatef, positional light", s_none, s_translate},
    {"glLoadMatrixf", s_none, c_load_matrix},
    {"glMultMatrixd", s_none, c_mult_matrix},
    {"glPopMatrix", s_push_rotated, c_pop_matrix},
    {"glPopAttrib GL_LIGHTING_BIT", s_push_lighting, c_pop_attrib},
    {"glCallList (glMaterialfv, glLightf)", s_none, c_list},
    {"glMaterialfv between glBegin and glEnd", s_none, c_material_in_begin},
};

static const setter_case *current;
static bool with_change;

static void run_case(void *u)
{
    (void)u;
    base_state();
    current->setup();
    make_triangles(0);
    draw_both();
    if (with_change)
        current->change();
    make_triangles(0.2f);
    draw_both();
}

static bool feedback(bool mesa, bool change, t_feedback *out)
{
    with_change = change;
    return t_feedback_run(run_case, NULL, mesa, out);
}

int main(void)
{
    int n = (int)(sizeof cases / sizeof cases[0]);
    for (int i = 0; i < n; i++) {
        current = &cases[i];
        t_feedback litgl, mesa, mesa_unchanged;
        bool ok = feedback(false, true, &litgl) && feedback(true, true, &mesa) && feedback(true, false, &mesa_unchanged);
        T_CHECK(ok, "%s: feedback", current->name);
        if (!ok)
            continue;
        double parity = t_feedback_compare(&litgl, &mesa);
        double visible = t_feedback_compare(&mesa, &mesa_unchanged);
        printf("%-58s litgl vs Mesa %.4f, Mesa with vs without the change %.4f\n", current->name, parity, visible);
        T_CHECK(parity >= 0 && parity <= TOL, "%s: litgl's colours after the change are not Mesa's (%.4f)",
                current->name, parity);
        /* a matrix change moves the vertices: visible (-1), and the
         * parity above compares the colours at the new places */
        T_CHECK(visible < 0 || visible > 4.0 / 255.0, "%s: the change does not show in Mesa's colours (%.4f): the case tests nothing",
                current->name, visible);
        t_feedback_free(&litgl);
        t_feedback_free(&mesa);
        t_feedback_free(&mesa_unchanged);
    }
    printf("%d setters, %d failures\n", n, t_failures);
    return t_failures ? 1 : 0;
}
