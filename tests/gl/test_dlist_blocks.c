/* A display list's glBegin/glEnd blocks, which litgl keeps as ready
 * vertex arrays after their first lit call (src/dlist/dlist_block.c): every
 * scenario calls its lists several times, under changing state, so that
 * the later calls go through the kept vertices; feedback and the current
 * attributes after each scenario must agree with Mesa's own lists. */
#include <GL/litgl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>

#include "harness.h"

#define TOL (2.0 / 255.0)

/* The current attributes a scenario leaves, [0] litgl, [1] Mesa. */
static int side;
static GLfloat current[2][12];
static GLenum errors[2][4];

static void keep_current(void)
{
    glGetFloatv(GL_CURRENT_NORMAL, current[side]);
    glGetFloatv(GL_CURRENT_COLOR, current[side] + 3);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, current[side] + 7);
}

static void material(float r, float g, float b)
{
    GLfloat c[4] = {r, g, b, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, c);
}

static void specular(void)
{
    GLfloat spec[4] = {0.6f, 0.6f, 0.6f, 1};
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
}

/* A cube's six faces as triangles, a normal per face. */
static void cube_triangles(void)
{
    static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    glBegin(GL_TRIANGLES);
    for (int f = 0; f < 6; f++) {
        int a = f / 2, u = (a + 1) % 3, v = (a + 2) % 3;
        float s = n[f][a];
        static const float c[6][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
        glNormal3fv(n[f]);
        for (int k = 0; k < 6; k++) {
            float p[3];
            p[a] = 0.5f * s;
            p[u] = 0.5f * c[s > 0 ? k : 5 - k][0];
            p[v] = 0.5f * c[s > 0 ? k : 5 - k][1];
            glVertex3fv(p);
        }
    }
    glEnd();
}

/* The small-draw scene's pattern: one list, called per object with a
 * matrix and a material of its own. */
static void s_objects(void *u)
{
    (void)u;
    t_lit_view();
    specular();
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    cube_triangles();
    glEndList();
    for (int i = 0; i < 6; i++) {
        glPushMatrix();
        glTranslatef(-1.4f + 0.55f * (float)i, 0.3f * (float)(i % 3) - 0.3f, 0);
        glRotatef(23.0f * (float)i, 0.3f, 1.0f, 0.2f);
        glScalef(0.4f, 0.4f, 0.4f);
        material(0.2f + 0.13f * (float)i, 0.9f - 0.1f * (float)i, 0.5f);
        glCallList(l);
        glPopMatrix();
    }
    keep_current();
    glDeleteLists(l, 1);
}

/* Vertices before an attribute's first command in the block take its
 * current value at the call: a different one each call. */
static void s_current_before_first(void *u)
{
    (void)u;
    t_lit_view();
    glEnable(GL_COLOR_MATERIAL);
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glVertex3f(-1, -1, 0);
    glVertex3f(0, -1, 0.2f);
    glNormal3f(0.3f, 0.2f, 0.93f);
    glVertex3f(-0.5f, 0, 0);
    glColor3ub(200, 40, 90);
    glVertex3f(0, 0, 0);
    glVertex3f(1, 0, 0.1f);
    glNormal3s(-9000, 3000, 30000);
    glVertex3f(0.5f, 1, 0);
    glEnd();
    glEndList();
    static const float nrm[4][3] = {{0, 0, 1}, {0.6f, 0, 0.8f}, {0, -0.6f, 0.8f}, {0.3f, 0.3f, 0.9f}};
    for (int i = 0; i < 4; i++) {
        glNormal3fv(nrm[i]);
        glColor3f(0.2f * (float)i, 0.9f, 0.3f);
        glPushMatrix();
        glTranslatef(0, 0.2f * (float)i, 0);
        glCallList(l);
        glPopMatrix();
    }
    glDisable(GL_COLOR_MATERIAL);
    keep_current();
    glDeleteLists(l, 1);
}

/* A list's quads split along Mesa's list diagonal, call after call. */
static void s_quads(void *u)
{
    (void)u;
    t_lit_view();
    specular();
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex3f(-1, -1, 0);
    glNormal3f(0.5f, 0, 0.86f);
    glVertex3f(0.2f, -0.9f, 0);
    glNormal3f(0, 0.5f, 0.86f);
    glVertex3f(1, 0.8f, 0);
    glNormal3f(-0.5f, 0, 0.86f);
    glVertex3f(-0.7f, 0.5f, 0);
    glEnd();
    glEndList();
    for (int i = 0; i < 3; i++) {
        glPushMatrix();
        glRotatef(30.0f * (float)i, 0, 0, 1);
        material(0.3f * (float)i, 0.5f, 0.7f);
        glCallList(l);
        glPopMatrix();
    }
    keep_current();
    glDeleteLists(l, 1);
}

/* Lighting off for one call (the backend draws the records), on again;
 * texture coordinates, colours and a strip in the block. */
static void s_lighting_toggled(void *u)
{
    (void)u;
    t_lit_view();
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 8; i++) {
        glTexCoord2f(0.1f * (float)i, 1.0f - 0.1f * (float)i);
        glColor4f(0.1f * (float)i, 0.5f, 1.0f - 0.1f * (float)i, 1);
        glNormal3d(0.1 * i, 0.2, 1.0);
        glVertex2f(-1.5f + 0.4f * (float)i, (float)(i % 2) - 0.5f);
    }
    glEnd();
    glEndList();
    for (int i = 0; i < 5; i++) {
        if (i == 2)
            glDisable(GL_LIGHTING);
        if (i == 3)
            glEnable(GL_LIGHTING);
        if (i == 4)
            glEnable(GL_COLOR_MATERIAL);
        glPushMatrix();
        glTranslatef(0, 0.3f * (float)i - 0.6f, 0);
        glCallList(l);
        glPopMatrix();
    }
    glDisable(GL_COLOR_MATERIAL);
    keep_current();
    glDeleteLists(l, 1);
}

/* A list nested in another, a list compiled with GL_COMPILE_AND_EXECUTE,
 * and the program's own glBegin/glEnd between calls. */
static void s_nested(void *u)
{
    (void)u;
    t_lit_view();
    GLuint l = glGenLists(2);
    glNewList(l, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0.6f, 0.8f);
    glVertex3f(-1, -1, 0);
    glVertex3f(1, -1, 0);
    glVertex3f(0, 1, 0);
    glEnd();
    glEndList();
    glNewList(l + 1, GL_COMPILE);
    glCallList(l);
    glTranslatef(0.3f, 0, 0);
    glCallList(l);
    glEndList();
    glCallList(l + 1);
    glCallList(l + 1);
    glBegin(GL_TRIANGLES);
    glNormal3f(1, 0, 0);
    glVertex3f(-1, 1, 0);
    glVertex3f(-1, 0, 0);
    glVertex3f(0, 1, 0);
    glEnd();
    glCallList(l);
    errors[side][0] = glGetError();
    keep_current();
    glDeleteLists(l, 2);
}

typedef struct scenario {
    const char *name;
    void (*fn)(void *);
} scenario;

static const scenario scenarios[] = {
    {"one list called per object", s_objects},
    {"vertices before an attribute's first command", s_current_before_first},
    {"a list's quads, called again", s_quads},
    {"lighting off for one call, texcoords, a strip", s_lighting_toggled},
    {"nested, compile and execute", s_nested},
};

int main(void)
{
    for (size_t i = 0; i < sizeof scenarios / sizeof scenarios[0]; i++) {
        t_feedback mesa, ours;
        memset(current, 0, sizeof current);
        memset(errors, 0, sizeof errors);
        side = 1;
        bool ok_m = t_feedback_run(scenarios[i].fn, NULL, true, &mesa);
        side = 0;
        long long before = t_lit_vertices();
        bool ok_l = t_feedback_run(scenarios[i].fn, NULL, false, &ours);
        long long lit = t_lit_vertices() - before;
        double d = t_feedback_compare(&ours, &mesa);
        T_CHECK(ok_m && ok_l, "%s: feedback failed", scenarios[i].name);
        T_CHECK(lit > 0, "%s: litgl did not light", scenarios[i].name);
        T_CHECK(ours.count == mesa.count, "%s: %zu primitives, Mesa %zu", scenarios[i].name, ours.count,
                mesa.count);
        T_CHECK(d >= 0 && d <= TOL, "%s: litgl vs Mesa %.4f", scenarios[i].name, d);
        for (int k = 0; k < 11; k++)
            T_CHECK(current[0][k] == current[1][k], "%s: current attribute %d after the lists: litgl %g, Mesa %g",
                    scenarios[i].name, k, current[0][k], current[1][k]);
        for (int k = 0; k < 4; k++)
            T_CHECK(errors[0][k] == errors[1][k], "%s: error %d: litgl 0x%x, Mesa 0x%x", scenarios[i].name, k,
                    errors[0][k], errors[1][k]);
        printf("  %-48s %4zu primitives, max |litgl - Mesa| %.2f/255, litgl lit %lld vertices\n",
               scenarios[i].name, ours.count, d < 0 ? -1 : d * 255, lit);
        t_feedback_free(&mesa);
        t_feedback_free(&ours);
    }
    if (t_failures)
        fprintf(stderr, "%d failures\n", t_failures);
    return t_failures ? 1 : 0;
}
