/* Attribute stacks, glGet answers after lit draws, and stepping aside for
 * GLSL programs — each compared with Mesa's own answers (LITGL_BYPASS). */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/litgl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

#define TOL (2.0 / 255.0)

static t_mesh mesh;

static void draw_sphere(void)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.pos);
    glNormalPointer(GL_FLOAT, 0, mesh.nrm);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
}

static void base_state(void)
{
    t_lit_view();
    GLfloat d[4] = {0.9f, 0.6f, 0.3f, 1};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, d);
}

/* Push the lighting, enable and current groups, change everything, pop,
 * draw: the draw must be lit by the state as it was before the push. */
static void s_push_pop(void *u)
{
    (void)u;
    base_state();
    glColor3f(0.2f, 0.5f, 0.9f);
    glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT | GL_CURRENT_BIT | GL_TRANSFORM_BIT);
    GLfloat g[4] = {0, 1, 0, 1}, pos[4] = {0, 2, 1, 1};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, g);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glColor3f(1, 0, 0);
    glEnable(GL_LIGHT3);
    glDisable(GL_LIGHT0);
    glMaterialf(GL_FRONT, GL_SHININESS, 90);
    glMatrixMode(GL_TEXTURE);
    glPopAttrib();
    draw_sphere();
    /* and a second level: only the enable group */
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_LIGHTING);
    glPopAttrib();
    glTranslatef(0.5f, 0, 0);
    draw_sphere();
}

/* glPushClientAttrib: the arrays come back and the draw uses them. */
static void s_client_push_pop(void *u)
{
    (void)u;
    base_state();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.pos);
    glNormalPointer(GL_FLOAT, 0, mesh.nrm);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    static const float junk[3] = {0, 0, 0};
    glNormalPointer(GL_FLOAT, 0, junk);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopClientAttrib();
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
}

static void check_push_pop_parity(void)
{
    void (*fns[2])(void *) = {s_push_pop, s_client_push_pop};
    const char *names[2] = {"glPushAttrib/glPopAttrib then draw", "glPushClientAttrib/glPopClientAttrib then draw"};
    for (int i = 0; i < 2; i++) {
        t_feedback mesa, ours;
        bool ok = t_feedback_run(fns[i], NULL, true, &mesa);
        long long before = t_lit_vertices();
        ok = t_feedback_run(fns[i], NULL, false, &ours) && ok;
        double d = t_feedback_compare(&ours, &mesa);
        T_CHECK(ok && t_lit_vertices() > before, "%s: not lit by litgl", names[i]);
        T_CHECK(d >= 0 && d <= TOL, "%s: litgl vs Mesa %.4f", names[i], d);
        printf("  %-48s max |litgl - Mesa| %.2f/255\n", names[i], d * 255);
        t_feedback_free(&mesa);
        t_feedback_free(&ours);
    }
}

/* The answers a program can read back, after lit draws of every kind. */
typedef struct readback {
    GLenum errors[6];
    GLfloat f[64];
    GLint i[48];
    GLboolean b[16];
    GLdouble d[4];
    const void *p[4];
} readback;

static void sequence(readback *r)
{
    memset(r, 0, sizeof *r);
    base_state();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glEnable(GL_COLOR_SUM);
    GLfloat spec[4] = {1, 1, 1, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.3f, 0.4f, 0.5f, 0.6f);
    glNormal3f(0, 1, 0);
    glCullFace(GL_FRONT);
    static float colors[4096 * 4];
    for (size_t k = 0; k < 4 * mesh.nverts; k++)
        colors[k] = 0.25f;
    glColorPointer(4, GL_FLOAT, 0, colors);
    draw_sphere();
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 30);
    glDisableClientState(GL_COLOR_ARRAY);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.1f, 0.2f);
    glNormal3f(0, 0, 1);
    glVertex3f(0, 0, 0);
    glVertex3f(1, 0, 0);
    glTexCoord2f(0.5f, 0.25f);
    glVertex3f(0, 1, 0);
    glEnd();
    r->errors[0] = glGetError();
    int nf = 0, ni = 0, nb = 0;
    glGetFloatv(GL_CURRENT_COLOR, r->f + nf), nf += 4;
    glGetFloatv(GL_CURRENT_NORMAL, r->f + nf), nf += 3;
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, r->f + nf), nf += 4;
    glGetFloatv(GL_MODELVIEW_MATRIX, r->f + nf), nf += 16;
    glGetFloatv(GL_PROJECTION_MATRIX, r->f + nf), nf += 16;
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, r->f + nf), nf += 4;
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, r->f + nf), nf += 4;
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, r->f + nf), nf += 4;
    glGetDoublev(GL_CURRENT_COLOR, r->d);
    static const GLenum ints[] = {
        GL_MATRIX_MODE, GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_LIGHT_MODEL_TWO_SIDE,
        GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_COLOR_CONTROL, GL_COLOR_MATERIAL_FACE,
        GL_COLOR_MATERIAL_PARAMETER, GL_SHADE_MODEL, GL_MAX_LIGHTS, GL_CULL_FACE_MODE, GL_FRONT_FACE,
        GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE, GL_NORMAL_ARRAY_TYPE,
        GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE, GL_CLIENT_ACTIVE_TEXTURE,
        GL_ACTIVE_TEXTURE, GL_LIGHTING, GL_COLOR_MATERIAL, GL_MAX_ATTRIB_STACK_DEPTH,
    };
    for (size_t k = 0; k < sizeof ints / sizeof ints[0]; k++)
        glGetIntegerv(ints[k], r->i + ni++);
    static const GLenum caps[] = {
        GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_CULL_FACE,
        GL_COLOR_SUM, GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY,
        GL_TEXTURE_COORD_ARRAY, GL_DEPTH_TEST,
    };
    for (size_t k = 0; k < sizeof caps / sizeof caps[0]; k++)
        r->b[nb++] = glIsEnabled(caps[k]);
    GLboolean lb = 9;
    glGetBooleanv(GL_LIGHTING, &lb);
    r->b[nb++] = lb;
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, (void **)&r->p[0]);
    glGetPointerv(GL_NORMAL_ARRAY_POINTER, (void **)&r->p[1]);
    glGetPointerv(GL_COLOR_ARRAY_POINTER, (void **)&r->p[2]);
    r->errors[1] = glGetError();
    /* stack errors */
    GLint depth = 0;
    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &depth);
    for (int k = 0; k <= depth; k++)
        glPushAttrib(GL_LIGHTING_BIT);
    r->errors[2] = glGetError();
    for (int k = 0; k <= depth; k++)
        glPopAttrib();
    r->errors[3] = glGetError();
    glPopClientAttrib();
    r->errors[4] = glGetError();
    glBegin(GL_POINTS);
    glPushAttrib(GL_ENABLE_BIT);
    glEnd();
    r->errors[5] = glGetError();
}

static void check_readback(void)
{
    readback ours, mesa;
    void *ctx = t_context_open(8, 8);
    sequence(&ours);
    t_context_close(ctx);
    ctx = t_context_open(8, 8);
    litglParameteri(LITGL_BYPASS, GL_TRUE);
    sequence(&mesa);
    t_context_close(ctx);
    for (int k = 0; k < 6; k++)
        T_CHECK(ours.errors[k] == mesa.errors[k], "error %d: litgl 0x%x, Mesa 0x%x", k, ours.errors[k],
                mesa.errors[k]);
    T_CHECK(ours.errors[2] == GL_STACK_OVERFLOW && ours.errors[3] == GL_STACK_UNDERFLOW &&
                ours.errors[4] == GL_STACK_UNDERFLOW && ours.errors[5] == GL_INVALID_OPERATION,
            "attribute stack errors");
    for (int k = 0; k < 64; k++)
        T_CHECK(fabsf(ours.f[k] - mesa.f[k]) < 1e-6f, "float answer %d: litgl %g, Mesa %g", k, ours.f[k],
                mesa.f[k]);
    for (int k = 0; k < 48; k++)
        T_CHECK(ours.i[k] == mesa.i[k], "integer answer %d: litgl %d, Mesa %d", k, ours.i[k], mesa.i[k]);
    for (int k = 0; k < 16; k++)
        T_CHECK(ours.b[k] == mesa.b[k], "boolean answer %d: litgl %d, Mesa %d", k, ours.b[k], mesa.b[k]);
    for (int k = 0; k < 4; k++)
        T_CHECK(ours.d[k] == mesa.d[k] && ours.p[k] == mesa.p[k], "double/pointer answer %d", k);
    printf("  glGet answers after lit draws: %s\n", t_failures ? "differ" : "all equal to Mesa's");
}

/* A GLSL program bound: litgl forwards the draw (no lighting work), and
 * the built-ins see the lighting state the program set. */
static const char *vs_src =
    "#version 120\n"
    "void main() {\n"
    "  gl_Position = ftransform();\n"
    "  gl_FrontColor = gl_FrontMaterial.diffuse * gl_LightSource[0].diffuse\n"
    "                + gl_LightModel.ambient * 0.5 + gl_FrontMaterial.emission;\n"
    "}\n";

static void s_glsl(void *u)
{
    long long *lit = u;
    base_state();
    GLfloat dif[4] = {0.5f, 0.25f, 1, 1}, amb[4] = {0.2f, 0.4f, 0.0f, 1}, em[4] = {0.1f, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_EMISSION, em);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.8f, 0.6f, 0.4f);
    GLuint p = t_vertex_program(vs_src);
    glUseProgram(p);
    long long before = t_lit_vertices();
    draw_sphere();
    *lit = t_lit_vertices() - before;
    glUseProgram(0);
}

static void check_glsl(void)
{
    long long lit_m = 0, lit_l = 0;
    t_feedback mesa, ours;
    bool ok = t_feedback_run(s_glsl, &lit_m, true, &mesa);
    ok = t_feedback_run(s_glsl, &lit_l, false, &ours) && ok;
    double d = t_feedback_compare(&ours, &mesa);
    T_CHECK(ok, "GLSL scene rendered");
    T_CHECK(lit_l == 0, "litgl lit %lld vertices under a GLSL program", lit_l);
    T_CHECK(d >= 0 && d <= TOL, "GLSL built-ins: litgl vs Mesa %.4f", d);
    printf("  GLSL program bound: litgl lit %lld vertices; built-ins max |litgl - Mesa| %.2f/255\n", lit_l,
           d * 255);
    t_feedback_free(&mesa);
    t_feedback_free(&ours);
}

/* An ARB vertex program enabled: fixed-function lighting does not apply. */
static const char *arb_vp =
    "!!ARBvp1.0\n"
    "OPTION ARB_position_invariant;\n"
    "MUL result.color, state.material.diffuse, state.light[0].diffuse;\n"
    "END\n";

static void s_arb_vp(void *u)
{
    long long *lit = u;
    base_state();
    GLuint p;
    glGenProgramsARB(1, &p);
    glBindProgramARB(GL_VERTEX_PROGRAM_ARB, p);
    glProgramStringARB(GL_VERTEX_PROGRAM_ARB, GL_PROGRAM_FORMAT_ASCII_ARB, (GLsizei)strlen(arb_vp), arb_vp);
    glEnable(GL_VERTEX_PROGRAM_ARB);
    long long before = t_lit_vertices();
    draw_sphere();
    *lit = t_lit_vertices() - before;
    glDisable(GL_VERTEX_PROGRAM_ARB);
}

static void check_arb_vp(void)
{
    long long lit_m = 0, lit_l = 0;
    t_feedback mesa, ours;
    bool ok = t_feedback_run(s_arb_vp, &lit_m, true, &mesa);
    ok = t_feedback_run(s_arb_vp, &lit_l, false, &ours) && ok;
    double d = t_feedback_compare(&ours, &mesa);
    T_CHECK(ok && lit_l == 0, "ARB vertex program: litgl lit %lld vertices", lit_l);
    T_CHECK(d >= 0 && d <= TOL, "ARB vertex program: litgl vs Mesa %.4f", d);
    printf("  ARB vertex program enabled: litgl lit %lld vertices; max |litgl - Mesa| %.2f/255\n", lit_l, d * 255);
    t_feedback_free(&mesa);
    t_feedback_free(&ours);
}

int main(void)
{
    t_mesh_sphere(&mesh, 12, 8);
    check_push_pop_parity();
    check_readback();
    check_glsl();
    check_arb_vp();
    t_mesh_free(&mesh);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
