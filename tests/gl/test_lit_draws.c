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

int main(int argc, char **argv)
{
    dc_only = argc > 1 ? argv[1] : NULL;
    int bad = 0;
    bad += dc_compare("primitive restart", s_restart);
    bad += dc_compare("base vertex", s_base_vertex);
    bad += dc_compare("generic attribute 0", s_generic_zero);
    return bad ? 1 : 0;
}
