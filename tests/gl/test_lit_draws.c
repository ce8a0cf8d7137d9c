/* Lit array draws outside display lists that litgl once handed to the
 * backend unlit: glDrawElements with primitive restart on (GL 3.1's index
 * and the fixed index), the base-vertex draws, and draws whose positions
 * come from generic attribute 0 (which aliases the vertex position in
 * Mesa's compatibility context).  Each is drawn lit, with normals per
 * vertex, by litgl and by Mesa (LITGL_BYPASS): the pixels must agree
 * within a level, and litgl must have lit the draw itself (its
 * statistics: every draw lit, none forwarded). */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <math.h>

#include "dlist_compare.h"

#define PROC(type, name) type name##_ = (type)(void *)OSMesaGetProcAddress(#name)

/* Eight vertices: two quads side by side (a strip each), normals turned
 * so the lit colour varies across them; four unused vertices in front
 * for the base vertex. */
static const GLfloat verts[12][3] = {
    {9, 9, 0}, {9, 9, 0}, {9, 9, 0}, {9, 9, 0},
    {-1, -1, 0}, {-0.1f, -1, 0}, {-1, 1, 0}, {-0.1f, 1, 0},
    {0.1f, -1, 0}, {1, -1, 0}, {0.1f, 1, 0}, {1, 1, 0},
};
static const GLfloat normals[12][3] = {
    {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1},
    {-0.8f, -0.1f, 0.6f}, {0.9f, 0, 0.4f}, {0, 0.2f, 1}, {0.1f, 0.9f, 0.3f},
    {0.5f, -0.5f, 0.7f}, {-0.3f, 0.1f, 1}, {0.7f, 0.7f, 0.2f}, {0, -0.9f, 0.4f},
};

static void arrays(bool positions)
{
    if (positions) {
        glVertexPointer(3, GL_FLOAT, 0, verts);
        glEnableClientState(GL_VERTEX_ARRAY);
    }
    glNormalPointer(GL_FLOAT, 0, normals);
    glEnableClientState(GL_NORMAL_ARRAY);
}

/* litgl's statistics since the last call: lit and forwarded draws. */
static void draws_since(dc_result *r, bool mesa, long long *lit0, long long *fwd0)
{
    long long lit = 0, fwd = 0;
    litglGetInteger64v(LITGL_LIT_DRAWS, &lit);
    litglGetInteger64v(LITGL_FORWARDED_DRAWS, &fwd);
    /* Under bypass litgl lights nothing: only litgl's own run is asked. */
    dc_put(r, "draws litgl lit", mesa ? 1 : (double)(lit - *lit0 > 0));
    dc_put(r, "draws forwarded unlit", mesa ? 0 : (double)(fwd - *fwd0));
    *lit0 = lit;
    *fwd0 = fwd;
}

/* True in the run with Mesa's lighting. */
static bool bypassed(void)
{
    GLint on = 0;
    litglGetIntegerv(LITGL_BYPASS, &on);
    return on != 0;
}

static void stats_begin(long long *lit, long long *fwd)
{
    litglGetInteger64v(LITGL_LIT_DRAWS, lit);
    litglGetInteger64v(LITGL_FORWARDED_DRAWS, fwd);
}

static void s_restart(dc_result *r)
{
    long long lit, fwd;
    t_lit_ortho(false);
    arrays(true);
    static const GLushort idx[9] = {4, 5, 6, 7, 0xffff, 8, 9, 10, 11};
    static const GLuint idx_fixed[9] = {4, 5, 6, 7, 0xffffffffu, 8, 9, 10, 11};
    glEnable(GL_PRIMITIVE_RESTART);
    glPrimitiveRestartIndex(0xffff);
    stats_begin(&lit, &fwd);
    glDrawElements(GL_TRIANGLE_STRIP, 9, GL_UNSIGNED_SHORT, idx);
    draws_since(r, bypassed(), &lit, &fwd);
    dc_image(r, "GL 3.1 restart index");
    glDisable(GL_PRIMITIVE_RESTART);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
    glDrawRangeElements(GL_TRIANGLE_STRIP, 4, 11, 9, GL_UNSIGNED_INT, idx_fixed);
    draws_since(r, bypassed(), &lit, &fwd);
    dc_image(r, "fixed restart index");
    glDisable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
    dc_error(r, "error");
}

static void s_base_vertex(dc_result *r)
{
    PROC(PFNGLDRAWELEMENTSBASEVERTEXPROC, glDrawElementsBaseVertex);
    PROC(PFNGLDRAWRANGEELEMENTSBASEVERTEXPROC, glDrawRangeElementsBaseVertex);
    PROC(PFNGLMULTIDRAWELEMENTSBASEVERTEXPROC, glMultiDrawElementsBaseVertex);
    long long lit, fwd;
    t_lit_ortho(false);
    arrays(true);
    static const GLubyte idx[4] = {0, 1, 2, 3};
    stats_begin(&lit, &fwd);
    glDrawElementsBaseVertex_(GL_TRIANGLE_STRIP, 4, GL_UNSIGNED_BYTE, idx, 4);
    draws_since(r, bypassed(), &lit, &fwd);
    dc_image(r, "glDrawElementsBaseVertex");
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawRangeElementsBaseVertex_(GL_TRIANGLE_STRIP, 0, 3, 4, GL_UNSIGNED_BYTE, idx, 8);
    draws_since(r, bypassed(), &lit, &fwd);
    dc_image(r, "glDrawRangeElementsBaseVertex");
    glClear(GL_COLOR_BUFFER_BIT);
    const GLsizei count[2] = {4, 4};
    const void *idxs[2] = {idx, idx};
    const GLint base[2] = {4, 8};
    glMultiDrawElementsBaseVertex_(GL_TRIANGLE_STRIP, count, GL_UNSIGNED_BYTE, idxs, 2, base);
    draws_since(r, bypassed(), &lit, &fwd);
    dc_image(r, "glMultiDrawElementsBaseVertex");
    dc_error(r, "error");
}

static void s_generic_zero(dc_result *r)
{
    long long lit, fwd;
    t_lit_ortho(false);
    arrays(false);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, verts);
    glEnableVertexAttribArray(0);
    stats_begin(&lit, &fwd);
    glDrawArrays(GL_TRIANGLE_STRIP, 4, 4);
    draws_since(r, bypassed(), &lit, &fwd);
    dc_image(r, "glDrawArrays from generic attribute 0");
    glClear(GL_COLOR_BUFFER_BIT);
    static const GLuint idx[4] = {8, 9, 10, 11};
    glDrawElements(GL_TRIANGLE_STRIP, 4, GL_UNSIGNED_INT, idx);
    draws_since(r, bypassed(), &lit, &fwd);
    dc_image(r, "glDrawElements from generic attribute 0");
    /* With the vertex array on too, generic attribute 0 gives the
     * positions (the vertex array's are off screen). */
    static const GLfloat away[12][3] = {{5, 5, 5}};
    glVertexPointer(3, GL_FLOAT, 0, away);
    glEnableClientState(GL_VERTEX_ARRAY);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLE_STRIP, 8, 4);
    draws_since(r, bypassed(), &lit, &fwd);
    dc_image(r, "generic attribute 0 over the vertex array");
    glDisableVertexAttribArray(0);
    glDisableClientState(GL_VERTEX_ARRAY);
    dc_error(r, "error");
}

/* Generic attribute 0 of a normalized integer type (glVertexAttribPointer
 * with normalized GL_TRUE): Mesa lights it as any other position.  A
 * positional light makes the lit colour depend on where each vertex is;
 * feedback of one glArrayElement point shows the value litgl read. */
static const GLenum norm_types[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT,
                                    GL_INT, GL_UNSIGNED_INT, GL_INT_2_10_10_10_REV};

/* verts as type, normalized: unsigned types take [0, 1] (the upper right
 * quarter of the view); three components, or four packed in 32 bits. */
static void norm_array(GLenum type, void *out)
{
    bool uns = type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
    double max = type == GL_BYTE ? 127 : type == GL_UNSIGNED_BYTE ? 255 : type == GL_SHORT ? 32767
               : type == GL_UNSIGNED_SHORT ? 65535 : type == GL_INT ? 2147483647.0
               : type == GL_UNSIGNED_INT ? 4294967295.0 : 511;
    for (int i = 0; i < 12; i++)
        for (int k = 0; k < 3; k++) {
            double v = uns ? (verts[i][k] + 1) / 2 : verts[i][k];
            double q = v * max + (v < 0 ? -0.5 : 0.5);
            /* verts reach past [-1, 1]: clamped to the type's range (a
             * conversion out of it is undefined; UBSan's float-cast-overflow) */
            double lo = uns ? 0 : type == GL_INT_2_10_10_10_REV ? -512 : -max - 1;
            q = q < lo ? lo : q > max ? max : q;
            int n = i * 3 + k;
            switch (type) {
            case GL_BYTE: ((GLbyte *)out)[n] = (GLbyte)q; break;
            case GL_UNSIGNED_BYTE: ((GLubyte *)out)[n] = (GLubyte)q; break;
            case GL_SHORT: ((GLshort *)out)[n] = (GLshort)q; break;
            case GL_UNSIGNED_SHORT: ((GLushort *)out)[n] = (GLushort)q; break;
            case GL_INT: ((GLint *)out)[n] = (GLint)q; break;
            case GL_UNSIGNED_INT: ((GLuint *)out)[n] = (GLuint)q; break;
            default: ((GLuint *)out)[i] = (k ? ((GLuint *)out)[i] : 1u << 30) | (((GLuint)(GLint)q & 0x3ffu) << (10 * k));
            }
        }
}

/* Every other pixel of every other row: seven types' images fit. */
static void half_image(dc_result *r, const char *what)
{
    for (int y = 0; y < DC_H; y += 2)
        for (int x = 0; x < DC_W; x += 2)
            dc_pixel(r, what, x, y);
}

static void s_generic_zero_normalized(dc_result *r)
{
    long long lit, fwd;
    static GLuint data[12 * 3];
    for (size_t t = 0; t < sizeof norm_types / sizeof norm_types[0]; t++) {
        GLenum type = norm_types[t];
        t_lit_ortho(false);
        const GLfloat local[4] = {0.2f, -0.3f, 0.6f, 1};
        glLightfv(GL_LIGHT0, GL_POSITION, local);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
        arrays(false);
        norm_array(type, data);
        glVertexAttribPointer(0, type == GL_INT_2_10_10_10_REV ? 4 : 3, type, GL_TRUE, 0, data);
        glEnableVertexAttribArray(0);
        stats_begin(&lit, &fwd);
        glDrawArrays(GL_TRIANGLE_STRIP, 4, 4);
        static const GLuint idx[4] = {8, 9, 10, 11};
        glDrawElements(GL_TRIANGLE_STRIP, 4, GL_UNSIGNED_INT, idx);
        draws_since(r, bypassed(), &lit, &fwd);
        half_image(r, "glDrawArrays, glDrawElements, normalized generic attribute 0");
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 4; i < 8; i++)
            glArrayElement(i);
        glEnd();
        /* glVertex's own positions, with the array enabled all the same */
        glDisableClientState(GL_NORMAL_ARRAY);
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 8; i < 12; i++) {
            glNormal3fv(normals[i]);
            glVertex3fv(verts[i]);
        }
        glEnd();
        glEnableClientState(GL_NORMAL_ARRAY);
        half_image(r, "glArrayElement and glVertex, normalized generic attribute 0");
        GLfloat fb[64];
        glFeedbackBuffer(64, GL_3D, fb);
        glRenderMode(GL_FEEDBACK);
        glBegin(GL_POINTS);
        glArrayElement(5);
        glEnd();
        GLint n = glRenderMode(GL_RENDER);
        dc_put(r, "feedback values", n);
        /* to 1/64 pixel: float rounding apart, (2c + 1) / 255 and c / 127
         * are told apart */
        for (int i = 0; i < n && i < 4; i++)
            dc_put(r, "feedback point (1/64)", floor(fb[i] * 64 + 0.5));
        glDisableVertexAttribArray(0);
        glDisableClientState(GL_NORMAL_ARRAY);
        dc_error(r, "error");
    }
}

int main(int argc, char **argv)
{
    dc_only = argc > 1 ? argv[1] : NULL;
    int bad = 0;
    bad += dc_compare("primitive restart", s_restart);
    bad += dc_compare("base vertex", s_base_vertex);
    bad += dc_compare("generic attribute 0", s_generic_zero);
    bad += dc_compare("normalized generic attribute 0", s_generic_zero_normalized);
    return bad ? 1 : 0;
}
