/* glPushClientAttrib/glPopClientAttrib with buffer objects: every piece of
 * the client vertex-array group litgl keeps (GL 1.5, table 6.8: the array
 * and element buffer bindings, each array's buffer, pointer and enable,
 * the client active texture; and EXT_compiled_vertex_array's lock) is put
 * back, so lit draws after the pop read what Mesa's draws read, and Mesa's
 * glGet answers after the pop are the same with litgl in front.  Lit draws
 * follow the pop, because litgl's own copy of the state is only seen
 * through them. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/litgl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

#define TOL (2.0 / 255.0)

static t_mesh mesh;

typedef struct answers {
    GLint i[32];
    void *p[12];
    GLboolean b[12];
    GLenum error;
} answers;

static const void *at(size_t bytes) { return (const void *)(uintptr_t)bytes; }

/* Two array buffers: positions, normals, texture coordinates and fog
 * coordinates; the second one's normals point inwards. */
static void array_buffer(GLuint name, float sign)
{
    size_t n = mesh.nverts;
    float *d = malloc(n * 9 * sizeof(float));
    for (size_t v = 0; v < n; v++) {
        memcpy(d + 3 * v, mesh.pos + 3 * v, 3 * sizeof(float));
        for (int k = 0; k < 3; k++)
            d[3 * n + 3 * v + k] = sign * mesh.nrm[3 * v + k];
        d[6 * n + 2 * v] = mesh.pos[3 * v];
        d[6 * n + 2 * v + 1] = sign;
        d[8 * n + v] = sign;
    }
    glBindBuffer(GL_ARRAY_BUFFER, name);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(n * 9 * sizeof(float)), d, GL_STATIC_DRAW);
    free(d);
}

/* The arrays from the array buffer bound now. */
static void point_arrays(void)
{
    size_t n = mesh.nverts * sizeof(float);
    glVertexPointer(3, GL_FLOAT, 0, at(0));
    glNormalPointer(GL_FLOAT, 0, at(3 * n));
    glSecondaryColorPointer(3, GL_FLOAT, 0, at(3 * n));
    glTexCoordPointer(2, GL_FLOAT, 0, at(6 * n));
    glFogCoordPointer(GL_FLOAT, 0, at(8 * n));
}

static void read_answers(answers *a)
{
    static const GLenum ints[] = {
        GL_ARRAY_BUFFER_BINDING, GL_ELEMENT_ARRAY_BUFFER_BINDING, GL_VERTEX_ARRAY_BUFFER_BINDING,
        GL_NORMAL_ARRAY_BUFFER_BINDING, GL_COLOR_ARRAY_BUFFER_BINDING, GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING,
        GL_FOG_COORD_ARRAY_BUFFER_BINDING, GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, GL_CLIENT_ACTIVE_TEXTURE,
        GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, GL_TEXTURE_COORD_ARRAY_SIZE, GL_NORMAL_ARRAY_STRIDE,
        GL_FOG_COORD_ARRAY_TYPE, GL_EDGE_FLAG_ARRAY_STRIDE, GL_SECONDARY_COLOR_ARRAY_SIZE,
        GL_ARRAY_ELEMENT_LOCK_FIRST_EXT, GL_ARRAY_ELEMENT_LOCK_COUNT_EXT,
    };
    static const GLenum ptrs[] = {
        GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER, GL_SECONDARY_COLOR_ARRAY_POINTER,
        GL_FOG_COORD_ARRAY_POINTER, GL_EDGE_FLAG_ARRAY_POINTER, GL_TEXTURE_COORD_ARRAY_POINTER,
    };
    static const GLenum caps[] = {
        GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY,
        GL_EDGE_FLAG_ARRAY, GL_TEXTURE_COORD_ARRAY,
    };
    size_t ni = sizeof ints / sizeof ints[0], np = sizeof ptrs / sizeof ptrs[0];
    for (size_t k = 0; k < ni; k++)
        glGetIntegerv(ints[k], &a->i[k]);
    for (size_t k = 0; k < np; k++)
        glGetPointerv(ptrs[k], &a->p[k]);
    for (size_t k = 0; k < sizeof caps / sizeof caps[0]; k++)
        a->b[k] = glIsEnabled(caps[k]);
    /* the other texture unit's array */
    GLint unit = GL_TEXTURE0;
    glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &unit);
    glClientActiveTexture(unit == GL_TEXTURE0 ? GL_TEXTURE1 : GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, &a->i[ni]);
    glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &a->p[np]);
    a->b[6] = glIsEnabled(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture((GLenum)unit);
}

/* Set everything up with buffer A, push, change it all to buffer B (and
 * lock the arrays), pop, read back, draw lit. */
static void s_client_buffers(void *u)
{
    answers *a = u;
    t_lit_view();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    GLuint b[4];
    glGenBuffers(4, b);
    array_buffer(b[0], 1);
    array_buffer(b[1], -1);
    GLsizeiptr index_bytes = (GLsizeiptr)(mesh.nindices * sizeof(GLuint));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[3]);
    GLuint *zeros = calloc(mesh.nindices, sizeof(GLuint));
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, index_bytes, zeros, GL_STATIC_DRAW);
    free(zeros);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[2]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, index_bytes, mesh.idx, GL_STATIC_DRAW);

    static const GLboolean edges[3] = {1, 0, 1};
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    glClientActiveTexture(GL_TEXTURE1);
    point_arrays();
    glEdgeFlagPointer(1, edges);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);

    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glBindBuffer(GL_ARRAY_BUFFER, b[1]);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[3]);
    glClientActiveTexture(GL_TEXTURE0);
    point_arrays();
    glEdgeFlagPointer(3, edges);
    glEnableClientState(GL_FOG_COORD_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glLockArraysEXT(0, 3);
    glPopClientAttrib();

    read_answers(a);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, at(0));
    glTranslatef(0.5f, 0, 0);
    glBegin(GL_TRIANGLES);
    for (size_t k = 0; k < mesh.nindices; k++)
        glArrayElement((GLint)mesh.idx[k]);
    glEnd();
    glTranslatef(0, 0.5f, 0);
    glDrawArrays(GL_POINTS, 0, (GLsizei)mesh.nverts);
    /* after lit draws the lock is still what the pop left */
    glGetIntegerv(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT, &a->i[31]);
    a->error = glGetError();
}

int main(void)
{
    t_mesh_sphere(&mesh, 12, 8);
    answers mesa, ours;
    memset(&mesa, 0, sizeof mesa);
    memset(&ours, 0, sizeof ours);
    t_feedback fm, fo;
    bool ok = t_feedback_run(s_client_buffers, &mesa, true, &fm);
    long long before = t_lit_vertices();
    ok = t_feedback_run(s_client_buffers, &ours, false, &fo) && ok;
    T_CHECK(ok && t_lit_vertices() > before, "not lit by litgl");
    double d = t_feedback_compare(&fo, &fm);
    T_CHECK(d >= 0 && d <= TOL, "lit draws after glPopClientAttrib: litgl vs Mesa %.4f", d);
    printf("  draws after glPopClientAttrib with buffer objects: max |litgl - Mesa| %.2f/255\n", d * 255);
    for (int k = 0; k < 32; k++)
        T_CHECK(ours.i[k] == mesa.i[k], "integer answer %d: litgl %d, Mesa %d", k, ours.i[k], mesa.i[k]);
    for (int k = 0; k < 12; k++)
        T_CHECK(ours.p[k] == mesa.p[k], "pointer answer %d: litgl %p, Mesa %p", k, ours.p[k], mesa.p[k]);
    for (int k = 0; k < 12; k++)
        T_CHECK(ours.b[k] == mesa.b[k], "enable answer %d: litgl %d, Mesa %d", k, ours.b[k], mesa.b[k]);
    T_CHECK(ours.error == mesa.error, "error: litgl 0x%x, Mesa 0x%x", ours.error, mesa.error);
    /* the pop must have restored something for the test to mean anything */
    T_CHECK(mesa.i[9] != mesa.i[17] && mesa.i[0] != 0 && mesa.i[1] != 0,
            "Mesa's answers show no buffer bindings: the scene is wrong");
    printf("  Mesa after the pop: array buffer %d, element buffer %d, lock count %d (after draws %d)\n",
           mesa.i[0], mesa.i[1], mesa.i[16], mesa.i[31]);
    t_feedback_free(&fm);
    t_feedback_free(&fo);
    t_mesh_free(&mesh);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
