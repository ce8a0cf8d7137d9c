/* A negative stride (issue 13): Mesa 22.3.6 raises GL_INVALID_VALUE for
 * it and still sets the pointer when the size and type are good (its
 * varray.c checks the stride in a function whose answer is not looked
 * at).  Its glArrayElement and its list compiler then read the array
 * backwards from the pointer; its glDrawArrays and glDrawElements crash.
 * litgl follows Mesa in all but the crash: every scenario here is run
 * under litgl and with Mesa (LITGL_BYPASS) and must agree, and a lit
 * glDrawArrays of normals and colours read backwards (litgl's to read;
 * Mesa alone crashes) must give the picture glArrayElement gives.  Mesa
 * reads positions itself under litgl: a lit draw of positions read
 * backwards crashes there as it does in Mesa alone. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdint.h>

#include "dlist_compare.h"

/* A triangle strip of four vertices, stored last vertex first with room
 * for a second layout: the pointer is the last element, the stride minus
 * one element, so element i is vertex i. */
static GLfloat verts[4][4];
static GLfloat normals[4][3];
static GLubyte colors[4][4];
static GLfloat texcoords[4][2];

static void make_arrays(void)
{
    static const GLfloat v[4][2] = {{-0.9f, -0.9f}, {0.9f, -0.9f}, {-0.9f, 0.9f}, {0.9f, 0.8f}};
    static const GLfloat n[4][3] = {{0.3f, 0.1f, 0.95f}, {-0.4f, 0.2f, 0.9f}, {0, -0.5f, 0.85f}, {0.6f, 0.6f, 0.5f}};
    for (int i = 0; i < 4; i++) {
        int at = 3 - i;
        verts[at][0] = v[i][0];
        verts[at][1] = v[i][1];
        verts[at][2] = 0;
        verts[at][3] = 1;
        memcpy(normals[at], n[i], sizeof n[i]);
        colors[at][0] = (GLubyte)(60 * i);
        colors[at][1] = (GLubyte)(250 - 50 * i);
        colors[at][2] = (GLubyte)(40 + 70 * i);
        colors[at][3] = 255;
        texcoords[at][0] = 0.25f * (GLfloat)i;
        texcoords[at][1] = 1 - 0.25f * (GLfloat)i;
    }
}

/* The stride and how far (in bytes) the pointer is from `base`. */
static void pointer_state(dc_result *r, const char *what, GLenum stride_name, GLenum pointer_name, const void *base)
{
    GLint stride = -12345;
    glGetIntegerv(stride_name, &stride);
    dc_put(r, what, stride);
    void *p = NULL;
    glGetPointerv(pointer_name, &p);
    dc_put(r, what, (double)((intptr_t)p - (intptr_t)base));
}

static void set_backwards(void)
{
    glVertexPointer(4, GL_FLOAT, -16, verts[3]);
    glNormalPointer(GL_FLOAT, -12, normals[3]);
    glColorPointer(4, GL_UNSIGNED_BYTE, -4, colors[3]);
    glTexCoordPointer(2, GL_FLOAT, -8, texcoords[3]);
}

static void enable_arrays(void)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
}

/* Each pointer call with a negative stride: the error, then what the
 * queries answer; with a bad type as well, the pointer stays. */
static void s_pointers(dc_result *r)
{
    static GLfloat other[4];
    set_backwards();
    dc_error(r, "four pointers backwards");
    pointer_state(r, "vertex", GL_VERTEX_ARRAY_STRIDE, GL_VERTEX_ARRAY_POINTER, verts);
    pointer_state(r, "normal", GL_NORMAL_ARRAY_STRIDE, GL_NORMAL_ARRAY_POINTER, normals);
    pointer_state(r, "color", GL_COLOR_ARRAY_STRIDE, GL_COLOR_ARRAY_POINTER, colors);
    pointer_state(r, "texcoord", GL_TEXTURE_COORD_ARRAY_STRIDE, GL_TEXTURE_COORD_ARRAY_POINTER, texcoords);
    glSecondaryColorPointer(3, GL_FLOAT, -12, other);
    dc_error(r, "secondary colour");
    pointer_state(r, "secondary colour", GL_SECONDARY_COLOR_ARRAY_STRIDE, GL_SECONDARY_COLOR_ARRAY_POINTER, other);
    glFogCoordPointer(GL_FLOAT, -4, other);
    dc_error(r, "fog coordinate");
    pointer_state(r, "fog coordinate", GL_FOG_COORD_ARRAY_STRIDE, GL_FOG_COORD_ARRAY_POINTER, other);
    glEdgeFlagPointer(-1, other);
    dc_error(r, "edge flag");
    pointer_state(r, "edge flag", GL_EDGE_FLAG_ARRAY_STRIDE, GL_EDGE_FLAG_ARRAY_POINTER, other);
    /* the stride is checked first: its error is the one kept */
    glVertexPointer(4, GL_FLOAT + 100, -8, other);
    dc_error(r, "bad type too");
    pointer_state(r, "vertex kept", GL_VERTEX_ARRAY_STRIDE, GL_VERTEX_ARRAY_POINTER, verts);
    glColorPointer(7, GL_UNSIGNED_BYTE, -8, other);
    dc_error(r, "bad size too");
    pointer_state(r, "color kept", GL_COLOR_ARRAY_STRIDE, GL_COLOR_ARRAY_POINTER, colors);
    glInterleavedArrays(GL_V3F, -12, other);
    dc_error(r, "interleaved");
    pointer_state(r, "interleaved leaves the vertex", GL_VERTEX_ARRAY_STRIDE, GL_VERTEX_ARRAY_POINTER, verts);
}

static void light_up(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat pos[4] = {0.3f, 0.5f, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_COLOR_MATERIAL);
}

static void by_elements(void)
{
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 4; i++)
        glArrayElement(i);
    glEnd();
}

/* glArrayElement reads element i at pointer + i * stride. */
static void s_elements(dc_result *r)
{
    set_backwards();
    enable_arrays();
    dc_error(r, "pointers");
    glClear(GL_COLOR_BUFFER_BIT);
    by_elements();
    dc_error(r, "unlit elements");
    dc_image(r, "unlit elements");
    light_up();
    glClear(GL_COLOR_BUFFER_BIT);
    by_elements();
    dc_error(r, "lit elements");
    dc_image(r, "lit elements");
    /* litgl handing its own arrays back to the backend after the lit
     * block raises nothing and leaves the program's arrays as they were */
    pointer_state(r, "vertex after", GL_VERTEX_ARRAY_STRIDE, GL_VERTEX_ARRAY_POINTER, verts);
    pointer_state(r, "normal after", GL_NORMAL_ARRAY_STRIDE, GL_NORMAL_ARRAY_POINTER, normals);
    pointer_state(r, "texcoord after", GL_TEXTURE_COORD_ARRAY_STRIDE, GL_TEXTURE_COORD_ARRAY_POINTER, texcoords);
    dc_error(r, "queries");
}

/* A compiled glDrawArrays reads the arrays as glArrayElement does. */
static void s_list(dc_result *r)
{
    set_backwards();
    enable_arrays();
    glNewList(1, GL_COMPILE);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glEndList();
    dc_error(r, "compiled");
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(1);
    dc_image(r, "unlit list");
    light_up();
    glNewList(2, GL_COMPILE);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glEndList();
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(2);
    dc_error(r, "lit list");
    dc_image(r, "lit list");
}

/* The lit glDrawArrays Mesa alone crashes on: litgl draws what
 * glArrayElement draws (its own comparison, litgl only). */
static int lit_draw_arrays(void)
{
    static dc_result drawn, elements;
    dc_result *r[2] = {&drawn, &elements};
    for (int k = 0; k < 2; k++) {
        void *ctx = t_context_open(DC_W, DC_H);
        r[k]->n = 0;
        set_backwards();
        enable_arrays();
        /* positions and texture coordinates the backend reads from the
         * program's arrays itself (and would crash on, as Mesa alone):
         * forwards here; litgl reads the normals and colours */
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
        static GLfloat forwards[4][4];
        for (int i = 0; i < 4; i++)
            memcpy(forwards[i], verts[3 - i], sizeof forwards[i]);
        glVertexPointer(4, GL_FLOAT, 0, forwards);
        light_up();
        glGetError();
        glClear(GL_COLOR_BUFFER_BIT);
        if (k == 0)
            glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        else
            by_elements();
        dc_error(r[k], "draw");
        dc_image(r[k], "image");
        t_context_close(ctx);
    }
    int bad = 0, lit = 0;
    for (int i = 0; i < drawn.n; i++) {
        double d = drawn.v[i] - elements.v[i];
        bad += d > 1 || d < -1;
        lit += elements.v[i] > 0;
    }
    if (bad || drawn.n != elements.n || lit == 0) {
        fprintf(stderr, "FAIL lit glDrawArrays backwards: %d values differ from glArrayElement's (%d lit)\n", bad,
                lit);
        return 1;
    }
    printf("ok lit glDrawArrays backwards (%d values)\n", drawn.n);
    return 0;
}

int main(int argc, char **argv)
{
    dc_only = argc > 1 ? argv[1] : NULL;
    make_arrays();
    int bad = 0;
    bad += dc_compare("pointers", s_pointers);
    bad += dc_compare("elements", s_elements);
    bad += dc_compare("list", s_list);
    if (!dc_only)
        bad += lit_draw_arrays();
    return bad ? 1 : 0;
}
