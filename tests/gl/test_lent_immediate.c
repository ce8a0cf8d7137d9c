/* After a lit glBegin/glEnd (or a list holding one), the backend may still
 * hold litgl's immediate-mode arrays as its vertex, normal and unit 0
 * texture arrays (src/backend/emit.c lends them to the next lit block and
 * gives the program's back before anything else reaches the backend).
 * Every way the program can see those arrays must show its own: an unlit
 * draw from them (client memory and a buffer object), glArrayElement in an
 * unlit block, a lit array draw, the queries, glPushClientAttrib /
 * glPopClientAttrib, glInterleavedArrays, a disabled array, a list, a
 * second unit's coordinates in a lit block and the LITGL_BYPASS switch.
 * Each right after a lit block, in feedback, by litgl and by Mesa: the
 * same vertices and colours and the same answers. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/litgl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

static t_mesh mesh;
static float shifted[4096 * 3], texcoords[4096 * 2];

enum { QUERIES = 8, STAGES = 4 };

typedef struct answers {
    GLint q[STAGES][QUERIES];
    void *ptr[STAGES][2];
    GLenum error;
} answers;

static void query(answers *a, int stage)
{
    GLint *q = a->q[stage];
    q[0] = glIsEnabled(GL_VERTEX_ARRAY);
    q[1] = glIsEnabled(GL_NORMAL_ARRAY);
    q[2] = glIsEnabled(GL_TEXTURE_COORD_ARRAY);
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &q[3]);
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &q[4]);
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &q[5]);
    glGetIntegerv(GL_NORMAL_ARRAY_TYPE, &q[6]);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &q[7]);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &a->ptr[stage][0]);
    glGetPointerv(GL_NORMAL_ARRAY_POINTER, &a->ptr[stage][1]);
}

/* The lender: a lit block of the first triangles, with coordinates. */
static void lit_block(void)
{
    glEnable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    for (size_t i = 0; i < 48 && i < mesh.nindices; i++) {
        unsigned k = mesh.idx[i];
        glNormal3fv(mesh.nrm + 3 * k);
        glTexCoord2f((float)(i % 3), 0.5f);
        glVertex3fv(mesh.pos + 3 * k);
    }
    glEnd();
}

static void elements(bool lit)
{
    if (lit)
        glEnable(GL_LIGHTING);
    else
        glDisable(GL_LIGHTING);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
}

static void s_lent(void *u)
{
    answers *a = u;
    t_lit_view();
    for (size_t i = 0; i < mesh.nverts; i++) {
        shifted[3 * i] = mesh.pos[3 * i] * 0.5f + 0.4f;
        shifted[3 * i + 1] = mesh.pos[3 * i + 1] * 0.5f - 0.3f;
        shifted[3 * i + 2] = mesh.pos[3 * i + 2] * 0.5f;
        texcoords[2 * i] = (float)(i % 4) * 0.25f;
        texcoords[2 * i + 1] = 0.5f;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.pos);
    glNormalPointer(GL_FLOAT, 0, mesh.nrm);
    glColor3f(0.2f, 0.7f, 0.4f);

    lit_block(); /* 0: the queries */
    query(a, 0);
    lit_block(); /* an unlit draw from the program's arrays */
    elements(false);
    lit_block(); /* a lit one */
    elements(true);
    lit_block(); /* glArrayElement in an unlit block */
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 30; i++)
        glArrayElement((GLint)mesh.idx[i]);
    glEnd();
    lit_block(); /* the program's arrays from a buffer object */
    GLuint buf;
    glGenBuffers(1, &buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(mesh.nverts * 3 * sizeof(float)), shifted, GL_STATIC_DRAW);
    glVertexPointer(3, GL_FLOAT, 0, NULL);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    lit_block();
    query(a, 1);
    elements(false);
    lit_block();
    elements(true);
    glVertexPointer(3, GL_FLOAT, 0, mesh.pos);
    glDeleteBuffers(1, &buf);
    lit_block(); /* a texture coordinate array enabled by the program */
    glTexCoordPointer(2, GL_FLOAT, 0, texcoords);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    query(a, 2);
    elements(false);
    lit_block(); /* the vertex array disabled: nothing is drawn */
    glDisableClientState(GL_VERTEX_ARRAY);
    elements(false);
    glEnableClientState(GL_VERTEX_ARRAY);
    lit_block(); /* client attributes pushed and popped */
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glVertexPointer(3, GL_FLOAT, 0, shifted);
    elements(false);
    glPopClientAttrib();
    elements(false);
    GLuint list = glGenLists(1); /* a list holding a lit block, then unlit arrays */
    glNewList(list, GL_COMPILE);
    lit_block();
    glEndList();
    glCallList(list);
    glCallList(list);
    elements(false);
    lit_block(); /* a second unit's coordinates vary in a lit block */
    glEnable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 24; i++) {
        glMultiTexCoord2f(GL_TEXTURE1, (float)i, 1.0f);
        glVertex3fv(mesh.pos + 3 * mesh.idx[i]);
    }
    glEnd();
    elements(false);
    lit_block(); /* glInterleavedArrays */
    static float interleaved[4096 * 6];
    for (size_t i = 0; i < mesh.nverts; i++) {
        memcpy(interleaved + 6 * i, mesh.nrm + 3 * i, 3 * sizeof(float));
        memcpy(interleaved + 6 * i + 3, shifted + 3 * i, 3 * sizeof(float));
    }
    glInterleavedArrays(GL_N3F_V3F, 0, interleaved);
    elements(false);
    query(a, 3);
    glVertexPointer(3, GL_FLOAT, 0, mesh.pos);
    glNormalPointer(GL_FLOAT, 0, mesh.nrm);
    lit_block(); /* bypass switched on: Mesa draws the program's arrays */
    litglParameteri(LITGL_BYPASS, GL_TRUE);
    elements(false);
    glDeleteLists(list, 1);
    a->error = glGetError();
}

int main(void)
{
    t_mesh_sphere(&mesh, 12, 8);
    answers mesa_a, ours_a;
    memset(&mesa_a, 0, sizeof mesa_a);
    memset(&ours_a, 0, sizeof ours_a);
    t_feedback mesa, ours;
    bool ok = t_feedback_run(s_lent, &mesa_a, true, &mesa);
    ok = t_feedback_run(s_lent, &ours_a, false, &ours) && ok;
    T_CHECK(ok, "both runs rendered");
    T_CHECK(ours.count == mesa.count, "primitives: litgl %zu, Mesa %zu", ours.count, mesa.count);
    double d = t_feedback_compare(&ours, &mesa);
    T_CHECK(d >= 0 && d <= 2.0 / 255.0, "feedback: litgl vs Mesa %.4f", d);
    for (int s = 0; s < STAGES; s++) {
        for (int q = 0; q < QUERIES; q++)
            T_CHECK(ours_a.q[s][q] == mesa_a.q[s][q], "stage %d query %d: litgl %d, Mesa %d", s, q,
                    ours_a.q[s][q], mesa_a.q[s][q]);
        for (int p = 0; p < 2; p++)
            T_CHECK(ours_a.ptr[s][p] == mesa_a.ptr[s][p], "stage %d pointer %d: litgl %p, Mesa %p", s, p,
                    ours_a.ptr[s][p], mesa_a.ptr[s][p]);
    }
    T_CHECK(ours_a.error == mesa_a.error, "error: litgl 0x%x, Mesa 0x%x", ours_a.error, mesa_a.error);
    printf("  %zu primitives; max |litgl - Mesa| %.2f/255\n", ours.count, d * 255);
    t_feedback_free(&mesa);
    t_feedback_free(&ours);
    t_mesh_free(&mesh);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
