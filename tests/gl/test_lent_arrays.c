/* After a lit draw, the backend may still hold litgl's colour array
 * (src/backend/emit.c lends it from one lit draw to the next and gives the
 * program's back before anything else reaches the backend).  Every way the
 * program can see the backend's colour-array state must show its own:
 * glIsEnabled, glGetIntegerv, glGetPointerv, an unlit draw with the array
 * disabled (the current colour) or enabled (its colours, from client
 * memory or a buffer object), glPushClientAttrib/glPopClientAttrib,
 * glBegin/glEnd, glInterleavedArrays, glCallList and the LITGL_BYPASS
 * switch.  Each is done right after a lit draw, in feedback, by litgl and
 * by Mesa: the same vertices and colours, and the same answers. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/litgl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

static t_mesh mesh;
static float program_colours[4096 * 4];

enum { QUERIES = 6, STAGES = 8 };

typedef struct answers {
    GLint q[STAGES][QUERIES];
    void *ptr[STAGES];
    GLenum error;
} answers;

static void query(answers *a, int stage)
{
    GLint *q = a->q[stage];
    q[0] = glIsEnabled(GL_COLOR_ARRAY);
    glGetIntegerv(GL_COLOR_ARRAY_SIZE, &q[1]);
    glGetIntegerv(GL_COLOR_ARRAY_TYPE, &q[2]);
    glGetIntegerv(GL_COLOR_ARRAY_STRIDE, &q[3]);
    glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &q[4]);
    GLboolean b = GL_FALSE;
    glGetBooleanv(GL_COLOR_ARRAY, &b);
    q[5] = b;
    glGetPointerv(GL_COLOR_ARRAY_POINTER, &a->ptr[stage]);
}

static void lit_draw(void)
{
    glEnable(GL_LIGHTING);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
}

static void unlit_draw(void)
{
    glDisable(GL_LIGHTING);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
}

static void s_lent(void *u)
{
    answers *a = u;
    t_lit_view();
    for (size_t i = 0; i < mesh.nverts; i++)
        t_set4(program_colours + 4 * i, 0.1f + 0.8f * (float)(i % 5) / 4.0f, 0.3f, 0.9f - 0.1f * (float)(i % 7), 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.pos);
    glNormalPointer(GL_FLOAT, 0, mesh.nrm);
    /* the program's colour array: set, disabled, stride 16 of size 3 */
    glColorPointer(3, GL_FLOAT, 16, program_colours);
    glColor3f(0.2f, 0.7f, 0.4f);

    lit_draw(); /* 0: the queries */
    query(a, 0);
    lit_draw(); /* 1: an unlit draw with the array disabled: the current colour */
    unlit_draw();
    query(a, 1);
    lit_draw(); /* 2: the program enables its array, then draws unlit */
    glEnableClientState(GL_COLOR_ARRAY);
    unlit_draw();
    glDisableClientState(GL_COLOR_ARRAY);
    query(a, 2);
    lit_draw(); /* 3: pushed and popped around an enabled array */
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, program_colours);
    unlit_draw();
    lit_draw();
    glPopClientAttrib();
    unlit_draw();
    query(a, 3);
    lit_draw(); /* 4: glBegin/glEnd, unlit, after a lit draw */
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, 0);
    glVertex3f(0.5f, -0.5f, 0);
    glVertex3f(0, 0.5f, 0);
    glEnd();
    query(a, 4);
    /* 5: colours from a buffer object, enabled for an unlit draw */
    GLuint buffer;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(mesh.nverts * 4 * sizeof(float)), program_colours, GL_STATIC_DRAW);
    glColorPointer(4, GL_FLOAT, 0, (const void *)(uintptr_t)0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    lit_draw();
    glEnableClientState(GL_COLOR_ARRAY);
    unlit_draw();
    query(a, 5);
    glDisableClientState(GL_COLOR_ARRAY);
    /* 6: a list with an unlit draw, called after a lit draw */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDisable(GL_LIGHTING);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
    glEndList();
    lit_draw();
    glCallList(list);
    query(a, 6);
    /* 7: glInterleavedArrays replaces the pointers (and disables colour
     * for GL_N3F_V3F); then the bypass switch and a Mesa-lit draw */
    lit_draw();
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, NULL);
    glInterleavedArrays(GL_N3F_V3F, 0, NULL);
    glVertexPointer(3, GL_FLOAT, 0, mesh.pos);
    glNormalPointer(GL_FLOAT, 0, mesh.nrm);
    lit_draw();
    litglParameteri(LITGL_BYPASS, GL_TRUE);
    lit_draw();
    litglParameteri(LITGL_BYPASS, GL_FALSE);
    query(a, 7);
    glDeleteLists(list, 1);
    glDeleteBuffers(1, &buffer);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    a->error = glGetError();
}

int main(void)
{
    t_mesh_sphere(&mesh, 12, 8);
    answers mesa, ours;
    memset(&mesa, 0, sizeof mesa);
    memset(&ours, 0, sizeof ours);
    t_feedback fm, fo;
    bool ok = t_feedback_run(s_lent, &mesa, true, &fm);
    long long before = t_lit_vertices();
    ok = t_feedback_run(s_lent, &ours, false, &fo) && ok;
    T_CHECK(ok && t_lit_vertices() > before, "the draws were not lit by litgl");
    double d = t_feedback_compare(&fo, &fm);
    T_CHECK(d >= 0 && d <= 2.0 / 255.0, "lit and unlit draws: litgl vs Mesa %.4f", d);
    T_CHECK(fo.count == fm.count, "litgl drew %zu primitives, Mesa %zu", fo.count, fm.count);
    for (int s = 0; s < STAGES; s++) {
        for (int k = 0; k < QUERIES; k++)
            T_CHECK(ours.q[s][k] == mesa.q[s][k], "stage %d, query %d: litgl %d, Mesa %d", s, k, ours.q[s][k],
                    mesa.q[s][k]);
        T_CHECK(ours.ptr[s] == mesa.ptr[s], "stage %d: GL_COLOR_ARRAY_POINTER litgl %p, Mesa %p", s, ours.ptr[s],
                mesa.ptr[s]);
    }
    T_CHECK(ours.q[0][0] == 0 && ours.q[0][1] == 3 && ours.ptr[0] == (void *)program_colours,
            "the colour array after a lit draw is not the program's (enabled %d, size %d)", ours.q[0][0],
            ours.q[0][1]);
    T_CHECK(ours.error == GL_NO_ERROR && mesa.error == GL_NO_ERROR, "GL errors: litgl 0x%x, Mesa 0x%x", ours.error,
            mesa.error);
    printf("  %zu primitives in feedback, max |litgl - Mesa| %.2f/255\n", fo.count, d * 255);
    t_feedback_free(&fm);
    t_feedback_free(&fo);
    t_mesh_free(&mesh);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
