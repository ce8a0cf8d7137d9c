/* Tests written to fail when one piece of the lighting is wrong in a way
 * the other tests could not see (issue 13's surviving mutations), each
 * lit by litgl and compared per vertex with Mesa's own lighting:
 * - the spot direction is transformed by the upper 3x3 of the modelview
 *   (not its inverse-transpose): set under sheared, non-uniformly scaled
 *   modelviews, where the two differ;
 * - GL_RESCALE_NORMAL's factor is 1 / |row 3 of the inverse of the upper
 *   3x3| (not column 3): a rotation times a non-uniform scale, where the
 *   two differ;
 * - glMaterial between glBegin and glEnd applies from its own vertex on
 *   (not hoisted before the first vertex): a different material before
 *   every vertex;
 * - every lighting command that GL forbids between glBegin and glEnd
 *   raises GL_INVALID_OPERATION there and changes nothing, also while
 *   litgl buffers the primitive (Mesa never sees the glBegin then). */
#define GL_GLEXT_PROTOTYPES 1
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sources_util.h"

static t_mesh mesh;

static void sphere_arrays(void)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.pos);
    glNormalPointer(GL_FLOAT, 0, mesh.nrm);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
}

static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3, 3, -3, 3, -20, 20);
    glMatrixMode(GL_MODELVIEW);
}

/* ---- the spot direction under non-rigid modelviews ---- */

/* Column-major modelviews with shear and non-uniform scale (no
 * translation: the light sits at the eye-space origin). */
static const GLfloat nonrigid[3][16] = {
    {2, 0.3f, 0, 0, 0.5f, 0.7f, 0.2f, 0, 0.1f, -0.4f, 1.5f, 0, 0, 0, 0, 1},
    {0.4f, 0, 0, 0, 0, 3, 0, 0, 0.8f, 0.6f, 0.5f, 0, 0, 0, 0, 1},
    {1, 1.2f, -0.3f, 0, 0, 1, 0, 0, 0, 0.9f, 0.25f, 0, 0, 0, 0, 1},
};

/* x with M x = e for the upper 3x3 of column-major M (Cramer's rule), so
 * the direction ends up as e in eye space when GL transforms it by M. */
static void solve3(const GLfloat *m, const float e[3], float x[3])
{
    double a[3][3];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            a[r][c] = m[c * 4 + r];
    double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                 a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    for (int k = 0; k < 3; k++) {
        double b[3][3];
        memcpy(b, a, sizeof b);
        for (int r = 0; r < 3; r++)
            b[r][k] = e[r];
        double dk = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1]) -
                    b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0]) + b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
        x[k] = (float)(dk / det);
    }
}

typedef struct spot_case {
    int matrix;
    float cutoff, exponent;
} spot_case;

static void s_spot_nonrigid(void *u)
{
    const spot_case *sc = u;
    ortho();
    glLoadMatrixf(nonrigid[sc->matrix]);
    static const GLfloat at_eye[4] = {0, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, at_eye);
    /* aimed (through M) a little off the sphere's centre at (0, 0, -5) */
    static const float aim[3] = {0.12f, -0.08f, -1};
    float d[3];
    solve3(nonrigid[sc->matrix], aim, d);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, sc->cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, sc->exponent);
    glLoadIdentity();
    glTranslatef(0, 0, -5);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat spec[4] = {0.5f, 0.5f, 0.5f, 1};
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 16);
    sphere_arrays();
}

static void check_spot(void)
{
    static const spot_case cases[] = {{0, 90, 12}, {1, 90, 30}, {2, 9, 4}, {0, 8, 0}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char name[96];
        snprintf(name, sizeof name, "spot under non-rigid M%d, cutoff %g, exp %g", cases[k].matrix,
                 cases[k].cutoff, cases[k].exponent);
        su_parity(name, s_spot_nonrigid, (void *)&cases[k]);
    }
}

/* ---- GL_RESCALE_NORMAL under a non-uniform scale ---- */

typedef struct rescale_case {
    float angle, axis[3], scale[3];
} rescale_case;

static void s_rescale(void *u)
{
    const rescale_case *rc = u;
    su_view();
    glRotatef(rc->angle, rc->axis[0], rc->axis[1], rc->axis[2]);
    glScalef(rc->scale[0], rc->scale[1], rc->scale[2]);
    glEnable(GL_RESCALE_NORMAL);
    sphere_arrays();
}

static void check_rescale(void)
{
    static const rescale_case cases[] = {
        {40, {1, 0, 0}, {1, 2, 0.5f}},
        {-65, {0.3f, 1, 0.2f}, {0.6f, 1.1f, 1.7f}},
        {25, {0, 0, 1}, {1.5f, 0.5f, 0.8f}},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char name[96];
        snprintf(name, sizeof name, "rescale normal, rotate %g, scale %g %g %g", cases[k].angle, cases[k].scale[0],
                 cases[k].scale[1], cases[k].scale[2]);
        su_parity(name, s_rescale, (void *)&cases[k]);
    }
}

/* ---- glMaterial at its own vertex ---- */

static void material_for(unsigned v)
{
    GLfloat dif[4] = {(float)(v % 5) / 4, (float)(v % 3) / 2, (float)(v % 7) / 6, 1};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    if (v % 4 == 0) {
        GLfloat emi[4] = {0.2f * (float)(v % 2), 0.1f, 0, 1};
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emi);
    }
    glMaterialf(GL_FRONT, GL_SHININESS, (float)(4 + v % 50));
}

static void s_material_per_vertex(void *u)
{
    GLenum mode = *(const GLenum *)u;
    su_view();
    glBegin(mode);
    for (size_t k = 0; k < mesh.nindices; k++) {
        unsigned v = mesh.idx[k];
        material_for(v + (unsigned)k);
        glNormal3fv(mesh.nrm + 3 * v);
        glVertex3fv(mesh.pos + 3 * v);
    }
    /* after the last vertex: the state the next primitive sees */
    static const GLfloat after[4] = {0.9f, 0.1f, 0.4f, 1};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, after);
    glEnd();
    glBegin(GL_TRIANGLES);
    for (size_t k = 0; k < 30; k++) {
        unsigned v = mesh.idx[k];
        glNormal3fv(mesh.nrm + 3 * v);
        glVertex3f(mesh.pos[3 * v] * 0.5f, mesh.pos[3 * v + 1] * 0.5f + 2, mesh.pos[3 * v + 2]);
    }
    glEnd();
}

static void check_material_per_vertex(void)
{
    static const GLenum modes[] = {GL_TRIANGLES, GL_POINTS};
    su_parity("glMaterial before every vertex, triangles", s_material_per_vertex, (void *)&modes[0]);
    su_parity("glMaterial before every vertex, points", s_material_per_vertex, (void *)&modes[1]);
}

/* ---- lighting commands forbidden between glBegin and glEnd ---- */

static void call_forbidden(int k)
{
    static const GLfloat v4[4] = {0.7f, 0.2f, 0.1f, 1};
    static const GLint i4[4] = {1 << 30, 0, 1 << 29, 1 << 30};
    GLfloat f[4];
    GLint iv[4];
    switch (k) {
    case 0: glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 20); break;
    case 1: glLightfv(GL_LIGHT0, GL_DIFFUSE, v4); break;
    case 2: glLighti(GL_LIGHT0, GL_SPOT_EXPONENT, 40); break;
    case 3: glLightiv(GL_LIGHT0, GL_AMBIENT, i4); break;
    case 4: glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1); break;
    case 5: glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v4); break;
    case 6: glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1); break;
    case 7: glLightModeliv(GL_LIGHT_MODEL_AMBIENT, i4); break;
    case 8: glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR); break;
    case 9: glColorMaterial(GL_FRONT, GL_EMISSION); break;
    case 10: glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f); break;
    case 11: glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv); break;
    case 12: glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f); break;
    case 13: glGetMaterialiv(GL_FRONT, GL_DIFFUSE, iv); break;
    case 14: glEnable(GL_COLOR_MATERIAL); break;
    case 15: glDisable(GL_LIGHT0); break;
    case 16: glEnable(GL_LIGHT1); break;
    case 17: glDisable(GL_LIGHTING); break;
    case 18: glEnable(GL_NORMALIZE); break;
    case 19: glEnable(GL_RESCALE_NORMAL); break;
    case 20: glShadeModel(GL_FLAT); break;
    case 21: glPushAttrib(GL_LIGHTING_BIT); break;
    case 22: glPopAttrib(); break;
    default: break;
    }
}

static const char *const forbidden_names[] = {
    "glLightf", "glLightfv", "glLighti", "glLightiv", "glLightModelf", "glLightModelfv",
    "glLightModeli", "glLightModeliv", "glLightModeli(COLOR_CONTROL)", "glColorMaterial",
    "glGetLightfv", "glGetLightiv", "glGetMaterialfv", "glGetMaterialiv", "glEnable(GL_COLOR_MATERIAL)",
    "glDisable(GL_LIGHT0)", "glEnable(GL_LIGHT1)", "glDisable(GL_LIGHTING)", "glEnable(GL_NORMALIZE)",
    "glEnable(GL_RESCALE_NORMAL)", "glShadeModel", "glPushAttrib(GL_LIGHTING_BIT)", "glPopAttrib",
};
enum { FORBIDDEN = sizeof forbidden_names / sizeof forbidden_names[0] };

static GLenum seen[2];
static int run;

/* The command inside a lit glBegin/glEnd, then the sphere lit by whatever
 * state it left. */
static void s_forbidden(void *u)
{
    int k = *(const int *)u;
    su_view();
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45);
    glPushAttrib(GL_LIGHTING_BIT);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glVertex3f(-2.9f, -2.9f, 0);
    call_forbidden(k);
    glVertex3f(-2.5f, -2.9f, 0);
    glVertex3f(-2.7f, -2.5f, 0);
    glEnd();
    seen[run++ % 2] = glGetError();
    sphere_arrays();
    glPopAttrib();
}

static void check_forbidden(void)
{
    for (int k = 0; k < FORBIDDEN; k++) {
        char name[96];
        snprintf(name, sizeof name, "%s inside a lit glBegin/glEnd", forbidden_names[k]);
        run = 0;
        su_parity(name, s_forbidden, &k);
        T_CHECK(seen[0] == GL_INVALID_OPERATION && seen[1] == seen[0],
                "%s: litgl raised 0x%x, Mesa 0x%x (GL_INVALID_OPERATION expected)", name, seen[1], seen[0]);
    }
}

int main(void)
{
    t_mesh_sphere(&mesh, 24, 16);
    check_spot();
    check_rescale();
    check_material_per_vertex();
    check_forbidden();
    t_mesh_free(&mesh);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
