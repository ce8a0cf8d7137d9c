/* Array draws compiled into display lists keep their meaning, and litgl's
 * lists give the pixels Mesa's own lists give: primitive restart, base
 * vertex, the glBegin/glEnd rule when the list is called, the quad split
 * of a list, and the current attributes a list of array draws leaves.
 * Run with litgl's lists and lighting and with Mesa's (LITGL_BYPASS),
 * compared value by value, pixels within one level. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "dlist_compare.h"

/* Through OSMesaGetProcAddress, as a program reaches them (litgl answers
 * for the commands it exports); via void * for -Wcast-function-type. */
#define PROC(type, name) type name##_ = (type)(void *)OSMesaGetProcAddress(#name)

/* piglit nv_primitive_restart-dlist (which crashed: the restart index was
 * read as a vertex index). */
static const float strip_verts[10 * 2] = {
    -1.0f, -1.0f, -0.5f, -1.0f, 0.0f, -1.0f, -1.0f, -0.5f, -0.5f, -0.5f,
    0.0f, -0.5f, -1.0f, 0.0f, -0.5f, 0.0f, 0.0f, 0.0f, -1.0f, -0.5f,
};
static const float strip_colors[10 * 3] = {
    0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 1, 0, 1,
};
static const GLuint strip_elts[13] = {3, 0, 4, 1, 5, 2, 9, 6, 3, 7, 4, 8, 5};

static void strip_arrays(void)
{
    glVertexPointer(2, GL_FLOAT, 0, strip_verts);
    glColorPointer(3, GL_FLOAT, 0, strip_colors);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
}

static void s_restart(dc_result *r)
{
    PROC(PFNGLPRIMITIVERESTARTINDEXNVPROC, glPrimitiveRestartIndexNV);
    PROC(PFNGLPRIMITIVERESTARTNVPROC, glPrimitiveRestartNV);
    PROC(PFNGLPRIMITIVERESTARTINDEXPROC, glPrimitiveRestartIndex);
    strip_arrays();
    /* glDrawElements with NV restart on while compiled. */
    glEnableClientState(GL_PRIMITIVE_RESTART_NV);
    glPrimitiveRestartIndexNV_(9);
    glNewList(1, GL_COMPILE);
    glDrawElements(GL_TRIANGLE_STRIP, 13, GL_UNSIGNED_INT, strip_elts);
    glEndList();
    glPrimitiveRestartIndexNV_(0);
    /* glArrayElement of the restart index inside glBegin/glEnd. */
    glNewList(2, GL_COMPILE);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 13; i++)
        glArrayElement(strip_elts[i] == 9 ? 0 : (GLint)strip_elts[i]);
    glEnd();
    glEndList();
    glDisableClientState(GL_PRIMITIVE_RESTART_NV);
    /* glPrimitiveRestartNV inside glBegin/glEnd. */
    glNewList(3, GL_COMPILE);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 13; i++) {
        if (strip_elts[i] == 9)
            glPrimitiveRestartNV_();
        else
            glArrayElement((GLint)strip_elts[i]);
    }
    glEnd();
    glEndList();
    /* GL 3.1 restart, an index of the short type. */
    static const GLushort short_elts[13] = {3, 0, 4, 1, 5, 2, 0xfff0, 6, 3, 7, 4, 8, 5};
    glEnable(GL_PRIMITIVE_RESTART);
    glPrimitiveRestartIndex_(0xfff0);
    glNewList(4, GL_COMPILE);
    glDrawElements(GL_TRIANGLE_STRIP, 13, GL_UNSIGNED_SHORT, short_elts);
    glEndList();
    glDisable(GL_PRIMITIVE_RESTART);
    dc_error(r, "compile error");
    for (GLuint l = 1; l <= 4; l++) {
        glClearColor(0.5f, 0.5f, 0.5f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glLoadIdentity();
        glTranslatef(0.5f, 0.5f, 0);
        glCallList(l);
        dc_image(r, "strip");
    }
    dc_error(r, "call error");
}

/* piglit gl-1.0-dlist-beginend: a list's glDrawArrays called between the
 * program's glBegin and glEnd is GL_INVALID_OPERATION and draws nothing. */
static const GLfloat quad_verts[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};

static void s_begin_end_rule(dc_result *r)
{
    glVertexPointer(2, GL_FLOAT, 0, quad_verts);
    glEnableClientState(GL_VERTEX_ARRAY);
    glNewList(1, GL_COMPILE);
    glColor3f(0, 1, 0);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glColor3f(1, 0, 0);
    glDrawArrays(GL_QUADS, 0, 4);
    glEndList();
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glCallList(1);
    glEnd();
    dc_error(r, "glDrawArrays list inside glBegin");
    dc_pixel(r, "centre", DC_W / 2, DC_H / 2);
    glDisableClientState(GL_VERTEX_ARRAY);
    glNewList(2, GL_COMPILE);
    glDrawArrays(GL_QUADS, 0, 4);
    glEndList();
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 0, 0);
    glBegin(GL_QUADS);
    glCallList(2);
    glEnd();
    dc_error(r, "glDrawArrays list (no arrays) inside glBegin");
    dc_pixel(r, "centre", DC_W / 2, DC_H / 2);
}

/* piglit gl-1.0-dlist-beginend "separate glBegin-glVertex-glEnd lists":
 * a list holding only an open glBegin, called between the program's
 * glBegin and glEnd, is GL_INVALID_OPERATION (Mesa's list keeps a node
 * for an open primitive, while it keeps none for an empty closed block),
 * and the vertices of the next list still draw the program's quad. */
static void s_open_begin_list(dc_result *r)
{
    glNewList(1, GL_COMPILE);
    glBegin(GL_QUADS);
    glEndList();
    glNewList(2, GL_COMPILE);
    glColor3f(0, 1, 0);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEndList();
    glNewList(3, GL_COMPILE);
    glEnd();
    glEndList();
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glCallList(1);
    glCallList(2);
    glCallList(3);
    dc_error(r, "open glBegin list inside glBegin");
    dc_pixel(r, "centre", DC_W / 2, DC_H / 2);
}

/* A list's closed block called between the program's glBegin and glEnd
 * is GL_INVALID_OPERATION whatever it holds: an empty block, one with an
 * attribute only (litgl raised nothing for those: it took a block
 * without a vertex for no node of Mesa's).  An error Mesa's list
 * compiler records without compiling its vertex store first (a glBegin of
 * a bad mode, a glMaterial of a bad name, not a glLight's bad value) comes
 * ahead of the block's node: it is the error GL keeps. */
static void s_blocks_in_begin(dc_result *r)
{
    PROC(PFNGLVERTEXATTRIB2FPROC, glVertexAttrib2f);
    glNewList(1, GL_COMPILE);
    glBegin(GL_POINTS);
    glVertexAttrib2f_(1, 0.5f, 0.5f);
    glEnd();
    glEndList();
    glNewList(2, GL_COMPILE);
    glBegin(GL_POINTS);
    glVertexAttrib2f_(0, 0.5f, 0.5f);
    glEnd();
    glEndList();
    glBegin(GL_POINTS);
    glCallList(1);
    glEnd();
    dc_error(r, "attribute 1 block inside glBegin");
    glBegin(GL_POINTS);
    glCallList(2);
    glEnd();
    dc_error(r, "attribute 0 block inside glBegin");
    glNewList(3, GL_COMPILE);
    glBegin(GL_POINTS);
    glColor3f(1, 0, 0);
    glEnd();
    glEndList();
    glBegin(GL_POINTS);
    glCallList(3);
    glEnd();
    dc_error(r, "colour block inside glBegin");
    glNewList(4, GL_COMPILE);
    glBegin(GL_POINTS);
    glEnd();
    glEndList();
    glBegin(GL_POINTS);
    glCallList(4);
    glEnd();
    dc_error(r, "empty block inside glBegin");
    glNewList(5, GL_COMPILE);
    glBegin(GL_LINE_STRIP);
    glEnd();
    glEndList();
    glBegin(GL_QUADS);
    glCallList(5);
    glEnd();
    dc_error(r, "empty line strip block inside glBegin");
    glNewList(6, GL_COMPILE);
    glBegin(GL_LINE_STRIP);
    glEnd();
    glBegin(GL_TEXTURE_2D);
    glVertex2i(2, 1);
    glEnd();
    glEndList();
    glBegin(GL_QUADS);
    glCallList(6);
    glEnd();
    dc_error(r, "empty line strip block, bad begin inside glBegin");
    glNewList(7, GL_COMPILE);
    glBegin(GL_LINE_STRIP);
    glEnd();
    glColor3f(1, 1, 1);
    glEndList();
    glBegin(GL_QUADS);
    glCallList(7);
    glEnd();
    dc_error(r, "empty line strip block, colour");
    static const GLfloat v[4] = {0.1f, 0.8f, 0.2f, 0.1f};
    glNewList(8, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glEnd();
    glMaterialfv(GL_BACK, 0x68, v);
    glEndList();
    glBegin(GL_QUADS);
    glCallList(8);
    glEnd();
    dc_error(r, "block, bad glMaterial");
    glNewList(9, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glEnd();
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1);
    glEndList();
    glBegin(GL_QUADS);
    glCallList(9);
    glEnd();
    dc_error(r, "block, bad glLight");
    glNewList(10, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glMaterialfv(GL_BACK, 0x68, v);
    glVertex2f(1, 0);
    glEnd();
    glEndList();
    glBegin(GL_QUADS);
    glCallList(10);
    glEnd();
    dc_error(r, "bad glMaterial inside the block");
}

/* Base vertex: the indices are offset before the arrays are read. */
static void s_base_vertex(dc_result *r)
{
    PROC(PFNGLDRAWELEMENTSBASEVERTEXPROC, glDrawElementsBaseVertex);
    PROC(PFNGLDRAWRANGEELEMENTSBASEVERTEXPROC, glDrawRangeElementsBaseVertex);
    PROC(PFNGLMULTIDRAWELEMENTSBASEVERTEXPROC, glMultiDrawElementsBaseVertex);
    static const GLfloat verts[8][2] = {{0, 0}, {0, 0}, {0, 0}, {0, 0},
                                        {-1, -1}, {0, -1}, {0, 0}, {-1, 0}};
    static const GLubyte idx[4] = {0, 1, 2, 3};
    glVertexPointer(2, GL_FLOAT, 0, verts);
    glEnableClientState(GL_VERTEX_ARRAY);
    glNewList(1, GL_COMPILE);
    glColor3f(1, 1, 0);
    glDrawElementsBaseVertex_(GL_QUADS, 4, GL_UNSIGNED_BYTE, idx, 4);
    glTranslatef(1, 0, 0);
    glColor3f(0, 1, 1);
    glDrawRangeElementsBaseVertex_(GL_QUADS, 0, 3, 4, GL_UNSIGNED_BYTE, idx, 4);
    glTranslatef(0, 1, 0);
    const GLsizei count[1] = {4};
    const void *idxs[1] = {idx};
    const GLint base[1] = {4};
    glColor3f(1, 0, 1);
    glMultiDrawElementsBaseVertex_(GL_QUADS, count, GL_UNSIGNED_BYTE, idxs, 1, base);
    glEndList();
    dc_error(r, "compile error");
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(1);
    dc_image(r, "base vertex");
    dc_error(r, "call error");
}

/* Lit quads in a list: Mesa splits a list's quad along another diagonal
 * than an immediate-mode one; the lit colours show which. */
static void lit_view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat pos[4] = {0.3f, 0.2f, 1, 0}, spec[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10);
}

static const GLfloat quad_normals[4][3] = {{-0.8f, -0.1f, 0.6f}, {0.9f, 0, 0.4f}, {0, 0.2f, 1}, {0.1f, 0.9f, 0.3f}};

static void lit_quad_immediate(void)
{
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        glNormal3fv(quad_normals[i]);
        glVertex2fv(quad_verts[i]);
    }
    glEnd();
}

static void s_lit_quads(dc_result *r)
{
    lit_view();
    glNewList(1, GL_COMPILE);
    lit_quad_immediate();
    glEndList();
    glVertexPointer(2, GL_FLOAT, 0, quad_verts);
    glNormalPointer(GL_FLOAT, 0, quad_normals);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNewList(2, GL_COMPILE);
    glDrawArrays(GL_QUADS, 0, 4);
    glEndList();
    glNewList(3, GL_COMPILE);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 4; i++)
        glArrayElement(i ^ (i >> 1));
    glEnd();
    glEndList();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    for (GLuint l = 1; l <= 3; l++) {
        glClear(GL_COLOR_BUFFER_BIT);
        glCallList(l);
        dc_image(r, "lit quad from a list");
    }
    /* Immediate mode, for reference: litgl already agrees there. */
    glClear(GL_COLOR_BUFFER_BIT);
    lit_quad_immediate();
    dc_image(r, "lit quad, immediate");
    dc_error(r, "error");
}

/* The same split for unlit quads (drawn by the backend, with per-vertex
 * colours), from glBegin/glEnd and from glDrawArrays in a list. */
static void s_unlit_quads(dc_result *r)
{
    static const GLfloat c[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    glNewList(1, GL_COMPILE);
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        glColor3fv(c[i]);
        glVertex2fv(quad_verts[i]);
    }
    glEnd();
    glEndList();
    glVertexPointer(2, GL_FLOAT, 0, quad_verts);
    glColorPointer(3, GL_FLOAT, 0, c);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glNewList(2, GL_COMPILE);
    glDrawArrays(GL_QUADS, 0, 4);
    glEndList();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    for (GLuint l = 1; l <= 2; l++) {
        glClear(GL_COLOR_BUFFER_BIT);
        glCallList(l);
        dc_image(r, "unlit quad from a list");
        GLfloat cur[4];
        glGetFloatv(GL_CURRENT_COLOR, cur);
        dc_put(r, "current red after the list", cur[0]);
    }
    dc_error(r, "error");
}

/* A list compiled from glDrawArrays leaves the current normal as it was;
 * a lit line without a normal of its own then uses that normal. */
static void s_current_after_arrays(dc_result *r)
{
    lit_view();
    static const GLfloat n[3][3] = {{0, 0, -1}, {0, 0, -1}, {0, 0, -1}};
    static const GLfloat c[3][4] = {{1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}};
    static const GLfloat v[3][2] = {{-1, -1}, {-0.5f, -1}, {-1, -0.5f}};
    glNormal3f(0, 0, 1);
    glColor4f(0.2f, 0.9f, 0.3f, 1);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glNormalPointer(GL_FLOAT, 0, n);
    glColorPointer(4, GL_FLOAT, 0, c);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glNewList(1, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(1);
    GLfloat cur[4];
    glGetFloatv(GL_CURRENT_NORMAL, cur);
    dc_put(r, "current normal z", cur[2]);
    glGetFloatv(GL_CURRENT_COLOR, cur);
    dc_put(r, "current colour g", cur[1]);
    glEnable(GL_COLOR_MATERIAL);
    glBegin(GL_LINES);
    glVertex2f(-1, 0.5f);
    glVertex2f(1, 0.5f);
    glEnd();
    dc_image(r, "lit line after the list");
    /* A list of immediate-mode calls does leave its last values current. */
    glNewList(2, GL_COMPILE);
    glBegin(GL_POINTS);
    glNormal3f(0, 1, 0);
    glVertex2f(5, 5);
    glEnd();
    glEndList();
    glCallList(2);
    glGetFloatv(GL_CURRENT_NORMAL, cur);
    dc_put(r, "current normal y after an immediate list", cur[1]);
    dc_error(r, "error");
}

/* piglit ext_polygon_offset_clamp-dlist draws from generic attribute 0 in
 * a buffer object: a list of glDrawArrays records the generic arrays too
 * (attribute 1 from client memory here). */
static GLuint generic_program(void)
{
    static const char *vs = "#version 120\nattribute vec4 pos; attribute vec4 col; varying vec4 c;\n"
                            "void main() { gl_Position = pos; c = col; }\n";
    static const char *fs = "#version 120\nvarying vec4 c;\nvoid main() { gl_FragColor = c; }\n";
    GLuint p = glCreateProgram();
    const char *src[2] = {vs, fs};
    GLenum kind[2] = {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER};
    for (int k = 0; k < 2; k++) {
        GLuint sh = glCreateShader(kind[k]);
        glShaderSource(sh, 1, &src[k], NULL);
        glCompileShader(sh);
        glAttachShader(p, sh);
    }
    glBindAttribLocation(p, 0, "pos");
    glBindAttribLocation(p, 1, "col");
    glLinkProgram(p);
    return p;
}

static void s_generic_attributes(dc_result *r)
{
    static const GLfloat pos[4][4] = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {-1, 1, 0, 1}, {1, 1, 0, 1}};
    static const GLubyte col[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
    GLuint p = generic_program(), bo;
    glUseProgram(p);
    glGenBuffers(1, &bo);
    glBindBuffer(GL_ARRAY_BUFFER, bo);
    glBufferData(GL_ARRAY_BUFFER, sizeof pos, pos, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 0, NULL);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, col);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glNewList(1, GL_COMPILE);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glEndList();
    glDisableVertexAttribArray(0);
    glDisableVertexAttribArray(1);
    dc_error(r, "compile error");
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(1);
    dc_image(r, "generic attributes");
    dc_error(r, "call error");
    glUseProgram(0);
    glDeleteBuffers(1, &bo);
}

/* The fog coordinate and the edge flag too: a list of glDrawArrays with
 * fog-coordinate and edge-flag arrays leaves both as they were; then an
 * unlit, fogged triangle of the current fog coordinate drawn in GL_LINE
 * mode shows both. */
static void s_fog_edge_after_arrays(dc_result *r)
{
    static const GLfloat v[3][2] = {{-1, -1}, {1, -1}, {-1, 1}};
    static const GLfloat fog[3] = {0.9f, 0.9f, 0.9f};
    static const GLboolean edge[3] = {GL_FALSE, GL_FALSE, GL_FALSE};
    glFogCoordf(0.25f);
    glEdgeFlag(GL_TRUE);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glFogCoordPointer(GL_FLOAT, 0, fog);
    glEdgeFlagPointer(0, edge);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_FOG_COORD_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glNewList(1, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList();
    glDisableClientState(GL_FOG_COORD_ARRAY);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glCallList(1);
    GLfloat f = -1;
    glGetFloatv(GL_CURRENT_FOG_COORD, &f);
    dc_put(r, "current fog coordinate", f);
    GLboolean e = 7;
    glGetBooleanv(GL_EDGE_FLAG, &e);
    dc_put(r, "current edge flag", e);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 1);
    glEnable(GL_FOG);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.9f, -0.9f);
    glVertex2f(0.9f, -0.9f);
    glVertex2f(-0.9f, 0.9f);
    glEnd();
    dc_image(r, "fogged outline after the list");
    dc_error(r, "error");
}

int main(int argc, char **argv)
{
    dc_only = argc > 1 ? argv[1] : NULL;
    int bad = 0;
    bad += dc_compare("primitive restart", s_restart);
    bad += dc_compare("glBegin/glEnd rule at the call", s_begin_end_rule);
    bad += dc_compare("open glBegin list inside glBegin", s_open_begin_list);
    bad += dc_compare("list blocks inside glBegin", s_blocks_in_begin);
    bad += dc_compare("base vertex", s_base_vertex);
    bad += dc_compare("lit quads", s_lit_quads);
    bad += dc_compare("current attributes after a list of arrays", s_current_after_arrays);
    bad += dc_compare("generic attribute arrays", s_generic_attributes);
    bad += dc_compare("unlit quads", s_unlit_quads);
    bad += dc_compare("fog coordinate and edge flag after a list of arrays", s_fog_edge_after_arrays);
    return bad ? 1 : 0;
}
