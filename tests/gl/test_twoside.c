/* Two-sided lighting draws through litgl's pass-through ARB vertex program
 * (src/backend/twoside.c).  Whatever of the program's state that touches
 * must be as the program left it: GL_VERTEX_PROGRAM_TWO_SIDE_ARB, the
 * bound vertex program, its env and local parameters, generic attribute
 * arrays 6 and 7 (with a buffer object behind one of them) and their
 * current values.  Each is set to a value other than the default, the
 * sphere is drawn two-sided lit by litgl, and everything is read back:
 * equal to what it was before, and to Mesa's answers after the same draw. */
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

enum { ATTRIB_PNAMES = 7 };

typedef struct snapshot {
    GLint ints[8];
    GLint attrib[2][ATTRIB_PNAMES];
    void *attrib_ptr[2];
    GLfloat attrib_current[2][4];
    GLfloat env[3][4], local[2][4];
    GLboolean two_side, vertex_program;
    GLenum error;
} snapshot;

static GLuint program_name, attrib_buffer;

static void take(snapshot *s)
{
    memset(s, 0, sizeof *s);
    s->two_side = glIsEnabled(GL_VERTEX_PROGRAM_TWO_SIDE_ARB);
    s->vertex_program = glIsEnabled(GL_VERTEX_PROGRAM_ARB);
    glGetProgramivARB(GL_VERTEX_PROGRAM_ARB, GL_PROGRAM_BINDING_ARB, &s->ints[0]);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &s->ints[1]);
    glGetIntegerv(GL_COLOR_ARRAY_SIZE, &s->ints[2]);
    glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &s->ints[3]);
    s->ints[4] = glIsEnabled(GL_COLOR_ARRAY);
    s->ints[5] = glIsEnabled(GL_SECONDARY_COLOR_ARRAY);
    glGetIntegerv(GL_CULL_FACE, &s->ints[6]);
    static const GLenum pnames[ATTRIB_PNAMES] = {
        GL_VERTEX_ATTRIB_ARRAY_ENABLED_ARB, GL_VERTEX_ATTRIB_ARRAY_SIZE_ARB, GL_VERTEX_ATTRIB_ARRAY_STRIDE_ARB,
        GL_VERTEX_ATTRIB_ARRAY_TYPE_ARB, GL_VERTEX_ATTRIB_ARRAY_NORMALIZED_ARB,
        GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING_ARB, GL_VERTEX_ATTRIB_ARRAY_INTEGER,
    };
    for (int a = 0; a < 2; a++) {
        for (int k = 0; k < ATTRIB_PNAMES; k++)
            glGetVertexAttribivARB((GLuint)(6 + a), pnames[k], &s->attrib[a][k]);
        glGetVertexAttribPointervARB((GLuint)(6 + a), GL_VERTEX_ATTRIB_ARRAY_POINTER_ARB, &s->attrib_ptr[a]);
        glGetVertexAttribfvARB((GLuint)(6 + a), GL_CURRENT_VERTEX_ATTRIB_ARB, s->attrib_current[a]);
    }
    for (int k = 0; k < 3; k++)
        glGetProgramEnvParameterfvARB(GL_VERTEX_PROGRAM_ARB, (GLuint)k, s->env[k]);
    for (int k = 0; k < 2; k++)
        glGetProgramLocalParameterfvARB(GL_VERTEX_PROGRAM_ARB, (GLuint)k, s->local[k]);
    s->error = glGetError();
}

static const char *program_text = "!!ARBvp1.0\n"
                                  "PARAM c = program.local[1];\n"
                                  "MOV result.position, vertex.position;\n"
                                  "MOV result.color, c;\n"
                                  "END\n";

/* The program's own vertex-program state, none of it the default. */
static void program_state(void)
{
    glGenProgramsARB(1, &program_name);
    glBindProgramARB(GL_VERTEX_PROGRAM_ARB, program_name);
    glProgramStringARB(GL_VERTEX_PROGRAM_ARB, GL_PROGRAM_FORMAT_ASCII_ARB, (GLsizei)strlen(program_text),
                       program_text);
    glEnable(GL_VERTEX_PROGRAM_TWO_SIDE_ARB);
    for (int k = 0; k < 3; k++)
        glProgramEnvParameter4fARB(GL_VERTEX_PROGRAM_ARB, (GLuint)k, 0.5f + k, -1, 2, 0.25f * k);
    glProgramLocalParameter4fARB(GL_VERTEX_PROGRAM_ARB, 0, 7, 8, 9, 10);
    glProgramLocalParameter4fARB(GL_VERTEX_PROGRAM_ARB, 1, 0.1f, 0.2f, 0.3f, 0.4f);
    /* attribute 6 from a buffer object, enabled; 7 from client memory,
     * disabled, with current values for both */
    glGenBuffers(1, &attrib_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, attrib_buffer);
    size_t bytes = (mesh.nverts + 1) * 10;
    void *zeros = calloc(1, bytes);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)bytes, zeros, GL_STATIC_DRAW);
    free(zeros);
    glVertexAttribPointerARB(6, 3, GL_SHORT, GL_TRUE, 10, (const void *)(uintptr_t)4);
    glEnableVertexAttribArrayARB(6);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    static float seven[4096 * 3];
    glVertexAttribPointerARB(7, 2, GL_FLOAT, GL_FALSE, 12, seven);
    glVertexAttrib4fARB(6, 0.6f, 0.5f, 0.4f, 0.3f);
    glVertexAttrib4fARB(7, -1, -2, -3, -4);
}

static void s_twoside(void *u)
{
    snapshot *before_after = u; /* [0] before, [1] after, [2] after the program was deleted */
    t_lit_view();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    GLfloat back[4] = {0.1f, 0.9f, 0.2f, 1}, spec[4] = {1, 1, 1, 1};
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    program_state();
    take(&before_after[0]);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.pos);
    glNormalPointer(GL_FLOAT, 0, mesh.nrm);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glVertex3f(0, 0, 0);
    glVertex3f(0, 1, 0);
    glVertex3f(1, 0, 0);
    glEnd();
    take(&before_after[1]);
    /* Deleting the bound program unbinds it: the next draw leaves none
     * bound (binding the old name again would make a new program). */
    glDeleteProgramsARB(1, &program_name);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    take(&before_after[2]);
    before_after[2].ints[7] = glIsProgramARB(program_name);
}

static int compare(const snapshot *a, const snapshot *b, const char *what)
{
    int bad = 0;
#define SAME(field, fmt)                                                                                 \
    do {                                                                                                 \
        if (memcmp(&a->field, &b->field, sizeof a->field) != 0) {                                        \
            bad++;                                                                                       \
            T_CHECK(false, "%s: " #field " differs", what);                                             \
        }                                                                                                \
    } while (0)
    SAME(two_side, "%d");
    SAME(vertex_program, "%d");
    SAME(ints, "");
    SAME(attrib, "");
    SAME(attrib_ptr, "");
    SAME(attrib_current, "");
    SAME(env, "");
    SAME(local, "");
    SAME(error, "");
#undef SAME
    return bad;
}

int main(void)
{
    t_mesh_sphere(&mesh, 12, 8);
    snapshot mesa[3], ours[3];
    t_feedback fm, fo;
    bool ok = t_feedback_run(s_twoside, mesa, true, &fm);
    long long before = t_lit_vertices();
    ok = t_feedback_run(s_twoside, ours, false, &fo) && ok;
    T_CHECK(ok && t_lit_vertices() > before, "the two-sided draw was not lit by litgl");
    double d = t_feedback_compare(&fo, &fm);
    T_CHECK(d >= 0 && d <= 2.0 / 255.0, "two-sided draw: litgl vs Mesa %.4f", d);
    T_CHECK(ours[0].two_side && ours[0].ints[0] == (GLint)program_name && ours[0].attrib[0][0] == 1 &&
                ours[0].attrib[0][5] != 0 && ours[0].error == GL_NO_ERROR,
            "the state before the draw is not what the test set");
    int changed = compare(&ours[0], &ours[1], "litgl: after the draw vs before");
    int vs_mesa = compare(&ours[1], &mesa[1], "after the draw: litgl vs Mesa");
    vs_mesa += compare(&ours[2], &mesa[2], "after a draw with the bound program deleted: litgl vs Mesa");
    printf("  two-sided draw: max |litgl - Mesa| %.2f/255; vertex-program state changed by the draw: %d "
           "groups, differing from Mesa's: %d\n",
           d * 255, changed, vs_mesa);
    t_feedback_free(&fm);
    t_feedback_free(&fo);
    t_mesh_free(&mesh);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
