/* After a lit glBegin/glEnd the backend's current colour, normal and unit
 * 0 coordinates become the program's last ones; litgl does not give them
 * again when the backend still has them from the block before
 * (src/vertex/immediate.c, give_current).  Whatever changed the backend's
 * current values in between must make it give them again: a glColor
 * between the blocks, glPopAttrib(GL_CURRENT_BIT), a list's glColor, a
 * lit block between, glArrayElement in an unlit one.  Each case ends two
 * lit blocks with the same colour and then draws an unlit triangle in the
 * current colour, in feedback, by litgl and by Mesa: the same colours. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "harness.h"

static const GLfloat A[4] = {0.2f, 0.7f, 0.4f, 1}, B[4] = {0.9f, 0.1f, 0.3f, 1}, C[4] = {0.1f, 0.25f, 0.9f, 1};

/* A lit block whose last command is glColor(C): the program's current
 * colour is C after it.  Lighting is switched on before the first block
 * of a pair only: glEnable reaches the backend, which makes litgl give
 * the values again whatever it kept. */
static bool lighting;

static void lit_block(float x)
{
    if (!lighting)
        glEnable(GL_LIGHTING);
    lighting = true;
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glVertex3f(x - 0.1f, -0.8f, 0);
    glVertex3f(x + 0.1f, -0.8f, 0);
    glVertex3f(x, -0.6f, 0);
    glColor4fv(C);
    glEnd();
}

/* An unlit triangle in the backend's current colour. */
static void unlit_triangle(float x)
{
    glDisable(GL_LIGHTING);
    lighting = false;
    glBegin(GL_TRIANGLES);
    glVertex3f(x - 0.1f, 0.6f, 0);
    glVertex3f(x + 0.1f, 0.6f, 0);
    glVertex3f(x, 0.8f, 0);
    glEnd();
}

static void s_current(void *u)
{
    GLenum *error = u;
    t_lit_view();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor4fv(A);
    static const GLfloat pos[] = {0, 0, 0, 0.1f, 0, 0, 0.05f, 0.1f, 0};
    glVertexPointer(3, GL_FLOAT, 0, pos);
    static const GLfloat colours[] = {0.5f, 0.5f, 0.1f, 1, 0.3f, 0.8f, 0.8f, 1, 0.6f, 0.2f, 0.7f, 1};
    glColorPointer(4, GL_FLOAT, 0, colours);

    lit_block(-0.9f); /* a glColor between the blocks */
    glColor4fv(B);
    lit_block(-0.7f);
    unlit_triangle(-0.8f);

    glColor4fv(B); /* glPopAttrib brings B back to both */
    glPushAttrib(GL_CURRENT_BIT);
    lit_block(-0.5f);
    glPopAttrib();
    lit_block(-0.3f);
    unlit_triangle(-0.4f);

    GLuint list = glGenLists(1); /* a list's glColor */
    glNewList(list, GL_COMPILE);
    glColor4fv(B);
    glEndList();
    lit_block(-0.1f);
    glCallList(list);
    lit_block(0.1f);
    unlit_triangle(0.0f);

    lit_block(0.3f); /* a lit block in between, its last colour B */
    glBegin(GL_TRIANGLES);
    glVertex3f(0.3f, 0, 0);
    glVertex3f(0.4f, 0, 0);
    glVertex3f(0.35f, 0.1f, 0);
    glColor4fv(B);
    glEnd();
    lit_block(0.5f);
    unlit_triangle(0.4f);

    lit_block(0.7f); /* glArrayElement sets the colour from the array */
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDisable(GL_LIGHTING);
    lighting = false;
    glBegin(GL_POINTS);
    glArrayElement(1);
    glEnd();
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    lit_block(0.9f);
    unlit_triangle(0.8f);

    glDeleteLists(list, 1);
    *error = glGetError();
}

int main(void)
{
    GLenum mesa_error = 0, ours_error = 0;
    t_feedback mesa, ours;
    bool ok = t_feedback_run(s_current, &mesa_error, true, &mesa);
    ok = t_feedback_run(s_current, &ours_error, false, &ours) && ok;
    T_CHECK(ok, "both runs rendered");
    T_CHECK(ours.count == mesa.count, "primitives: litgl %zu, Mesa %zu", ours.count, mesa.count);
    double d = t_feedback_compare(&ours, &mesa);
    T_CHECK(d >= 0 && d <= 2.0 / 255.0, "feedback: litgl vs Mesa %.4f", d);
    T_CHECK(ours_error == mesa_error, "error: litgl 0x%x, Mesa 0x%x", ours_error, mesa_error);
    printf("  %zu primitives; max |litgl - Mesa| %.2f/255\n", ours.count, d * 255);
    t_feedback_free(&mesa);
    t_feedback_free(&ours);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
