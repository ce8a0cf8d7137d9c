/* State commands GL refuses between glBegin and glEnd, called inside a lit
 * glBegin (which litgl buffers: the backend is not inside a primitive of
 * its own).  Their names begin like those of commands that are allowed
 * there (glColor..., glIndex..., glVertexAttrib..., glVertex...), and
 * each must be refused as Mesa refuses it: GL_INVALID_OPERATION for after
 * glEnd, and the state unchanged.  Mesa's answers come from the same
 * calls under LITGL_BYPASS (litgl forwards every call). */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <string.h>

#include "GL/litgl.h"
#include "harness.h"

enum { VALUES = 16 };

typedef struct answers {
    GLenum inside, after;
    GLint values[VALUES];
} answers;

/* Every command under test, inside one lit glBegin each, then the state
 * they would have changed. */
static void run(bool mesa, answers out[6])
{
    void *ctx = t_context_open(16, 16);
    if (mesa)
        litglParameteri(LITGL_BYPASS, GL_TRUE);
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    glEnable(GL_LIGHTING);
    for (int k = 0; k < 6; k++) {
        glBegin(GL_TRIANGLES);
        switch (k) {
        case 0: glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE); break;
        case 1: glIndexMask(0x5); break;
        case 2: glVertexAttribDivisor(1, 3); break;
        case 3: glVertexAttribFormat(2, 3, GL_SHORT, GL_TRUE, 4); break;
        case 4: glVertexBindingDivisor(3, 5); break;
        default: glVertexArrayAttribBinding(vao, 1, 2); break;
        }
        out[k].inside = glGetError();
        glVertex3f(0, 0, 0);
        glEnd();
        out[k].after = glGetError();
    }
    answers *a = &out[0];
    GLboolean mask[4];
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    for (int i = 0; i < 4; i++)
        a->values[i] = mask[i];
    glGetIntegerv(GL_INDEX_WRITEMASK, &a->values[4]);
    glGetVertexAttribiv(1, GL_VERTEX_ATTRIB_ARRAY_DIVISOR, &a->values[5]);
    glGetVertexAttribiv(2, GL_VERTEX_ATTRIB_ARRAY_SIZE, &a->values[6]);
    glGetVertexAttribiv(2, GL_VERTEX_ATTRIB_ARRAY_TYPE, &a->values[7]);
    glGetIntegeri_v(GL_VERTEX_BINDING_DIVISOR, 3, &a->values[8]);
    glBindVertexArray(vao);
    glGetVertexAttribiv(1, GL_VERTEX_ATTRIB_BINDING, &a->values[9]);
    glBindVertexArray(0);
    a->values[10] = (GLint)glGetError();
    t_context_close(ctx);
}

int main(void)
{
    static const char *const names[6] = {"glColorMask", "glIndexMask", "glVertexAttribDivisor",
                                         "glVertexAttribFormat", "glVertexBindingDivisor",
                                         "glVertexArrayAttribBinding"};
    answers litgl[6], mesa[6];
    memset(litgl, 0, sizeof litgl);
    memset(mesa, 0, sizeof mesa);
    run(false, litgl);
    run(true, mesa);
    for (int k = 0; k < 6; k++) {
        printf("%-28s inside 0x%04x after 0x%04x (Mesa 0x%04x 0x%04x)\n", names[k], litgl[k].inside,
               litgl[k].after, mesa[k].inside, mesa[k].after);
        T_CHECK(litgl[k].inside == mesa[k].inside && litgl[k].after == mesa[k].after,
                "%s inside a lit glBegin: errors 0x%x then 0x%x, Mesa 0x%x then 0x%x", names[k], litgl[k].inside,
                litgl[k].after, mesa[k].inside, mesa[k].after);
    }
    T_CHECK(mesa[0].after == GL_INVALID_OPERATION, "Mesa accepted glColorMask inside glBegin: the case tests nothing");
    for (int i = 0; i <= 10; i++)
        T_CHECK(litgl[0].values[i] == mesa[0].values[i], "state value %d after the refused calls: %d, Mesa %d", i,
                litgl[0].values[i], mesa[0].values[i]);
    printf("%d failures\n", t_failures);
    return t_failures ? 1 : 0;
}
