/* Commands beyond GL 1.5 inside display lists, as Mesa's own lists have
 * them (piglit's dlist tests, each reduced to what it checks): compiled
 * commands are recorded and run when the list is called, not while it is
 * compiled; commands GL executes at once run at once; draws a list cannot
 * hold give Mesa's compile-time error.  Run with litgl's lists and with
 * Mesa's own (LITGL_BYPASS), compared value by value. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <string.h>

#include "dlist_compare.h"

/* Through OSMesaGetProcAddress, as a program reaches them (litgl answers
 * for the commands it exports); via void * for -Wcast-function-type. */
#define PROC(type, name) type name##_ = (type)(void *)OSMesaGetProcAddress(#name)

static GLuint program(const char *fs_text)
{
    GLuint fs = glCreateShader(GL_FRAGMENT_SHADER);
    glShaderSource(fs, 1, &fs_text, NULL);
    glCompileShader(fs);
    GLuint p = glCreateProgram();
    glAttachShader(p, fs);
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[1024] = "";
        glGetProgramInfoLog(p, sizeof log, NULL, log);
        fprintf(stderr, "link failed: %s\n", log);
    }
    return p;
}

/* piglit gl-3.0-dlist-uint-uniforms */
static void s_uint_uniforms(dc_result *r)
{
    PROC(PFNGLUNIFORM1UIPROC, glUniform1ui);
    PROC(PFNGLUNIFORM2UIVPROC, glUniform2uiv);
    PROC(PFNGLGETUNIFORMUIVPROC, glGetUniformuiv);
    GLuint p = program("#version 130\nuniform uint a; uniform uvec2 b;\n"
                       "void main() { gl_FragColor = vec4(float(a), float(b.x + b.y), 0.0, 1.0); }\n");
    glUseProgram(p);
    GLint la = glGetUniformLocation(p, "a"), lb = glGetUniformLocation(p, "b");
    glNewList(1, GL_COMPILE);
    glUniform1ui_(la, 7);
    const GLuint b[2] = {3, 4};
    glUniform2uiv_(lb, 1, b);
    glEndList();
    dc_error(r, "compile error");
    GLuint v[2] = {99, 99};
    glGetUniformuiv_(p, la, v);
    dc_put(r, "a after compile", v[0]);
    glCallList(1);
    glGetUniformuiv_(p, la, v);
    dc_put(r, "a after call", v[0]);
    glGetUniformuiv_(p, lb, v);
    dc_put(r, "b.x after call", v[0]);
    dc_put(r, "b.y after call", v[1]);
    dc_error(r, "call error");
}

/* piglit arb_gpu_shader_fp64-dlist-uniforms */
static void s_double_uniforms(dc_result *r)
{
    PROC(PFNGLUNIFORM1DPROC, glUniform1d);
    PROC(PFNGLUNIFORMMATRIX2DVPROC, glUniformMatrix2dv);
    PROC(PFNGLGETUNIFORMDVPROC, glGetUniformdv);
    GLuint p = program("#version 150\n#extension GL_ARB_gpu_shader_fp64 : require\n"
                       "uniform double a; uniform dmat2 m;\nout vec4 c;\n"
                       "void main() { c = vec4(float(a), float(m[1][0]), 0.0, 1.0); }\n");
    glUseProgram(p);
    GLint la = glGetUniformLocation(p, "a"), lm = glGetUniformLocation(p, "m");
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glUniform1d_(la, 0.25);
    const GLdouble m[4] = {1, 2, 3, 4};
    glUniformMatrix2dv_(lm, 1, GL_FALSE, m);
    glEndList();
    GLdouble v[4] = {0};
    glGetUniformdv_(p, la, v);
    dc_put(r, "a after compile-and-execute", v[0]);
    glUniform1d_(la, 0.5);
    glCallList(1);
    glGetUniformdv_(p, la, v);
    dc_put(r, "a after call", v[0]);
    glGetUniformdv_(p, lm, v);
    dc_put(r, "m[1][0] after call", v[2]);
    dc_error(r, "error");
}

/* piglit arb_uniform_buffer_object-dlist */
static void s_uniform_block_binding(dc_result *r)
{
    PROC(PFNGLUNIFORMBLOCKBINDINGPROC, glUniformBlockBinding);
    PROC(PFNGLGETUNIFORMBLOCKINDEXPROC, glGetUniformBlockIndex);
    PROC(PFNGLGETACTIVEUNIFORMBLOCKIVPROC, glGetActiveUniformBlockiv);
    GLuint p = program("#version 140\nuniform B { vec4 c; };\nvoid main() { gl_FragColor = c; }\n");
    GLuint block = glGetUniformBlockIndex_(p, "B");
    glNewList(1, GL_COMPILE);
    glUniformBlockBinding_(p, block, 3);
    glEndList();
    GLint binding = -1;
    glGetActiveUniformBlockiv_(p, block, GL_UNIFORM_BLOCK_BINDING, &binding);
    dc_put(r, "binding after compile", binding);
    glCallList(1);
    glGetActiveUniformBlockiv_(p, block, GL_UNIFORM_BLOCK_BINDING, &binding);
    dc_put(r, "binding after call", binding);
    dc_error(r, "error");
}

static void rect(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

/* piglit nv_conditional_render-dlist */
static void s_conditional_render(dc_result *r)
{
    PROC(PFNGLBEGINCONDITIONALRENDERNVPROC, glBeginConditionalRenderNV);
    PROC(PFNGLENDCONDITIONALRENDERNVPROC, glEndConditionalRenderNV);
    GLuint q;
    glGenQueries(1, &q);
    glNewList(1, GL_COMPILE);
    glColor3f(0, 1, 0);
    glBeginQuery(GL_SAMPLES_PASSED, q);
    rect(-1, -1, 1, 0);
    glEndQuery(GL_SAMPLES_PASSED);
    glBeginConditionalRenderNV_(q, GL_QUERY_WAIT_NV);
    rect(-1, 0, 1, 1);
    glEndConditionalRenderNV_();
    glBeginQuery(GL_SAMPLES_PASSED, q);
    glEndQuery(GL_SAMPLES_PASSED);
    glBeginConditionalRenderNV_(q, GL_QUERY_WAIT_NV);
    glColor3f(1, 0, 0);
    rect(-1, -1, 1, 1);
    glEndConditionalRenderNV_();
    glEndList();
    dc_error(r, "compile error");
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(1);
    dc_pixel(r, "lower half", DC_W / 2, DC_H / 4);
    dc_pixel(r, "upper half", DC_W / 2, 3 * DC_H / 4);
    dc_error(r, "call error");
    glDeleteQueries(1, &q);
}

/* piglit ext_polygon_offset_clamp-dlist */
static void s_polygon_offset_clamp(dc_result *r)
{
    PROC(PFNGLPOLYGONOFFSETCLAMPEXTPROC, glPolygonOffsetClampEXT);
    glNewList(1, GL_COMPILE);
    glPolygonOffsetClampEXT_(1, 2, 0.5f);
    glEndList();
    GLfloat clamp = -1;
    glGetFloatv(GL_POLYGON_OFFSET_CLAMP_EXT, &clamp);
    dc_put(r, "clamp after compile", clamp);
    glCallList(1);
    glGetFloatv(GL_POLYGON_OFFSET_CLAMP_EXT, &clamp);
    dc_put(r, "clamp after call", clamp);
    GLfloat units = -1;
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &units);
    dc_put(r, "units after call", units);
    dc_error(r, "error");
}

/* piglit arb_draw_instanced-dlist, arb_draw_elements_base_vertex-dlist
 * (which crashed: the draw ran at once on a NULL index pointer). */
static void s_instanced(dc_result *r)
{
    PROC(PFNGLDRAWARRAYSINSTANCEDARBPROC, glDrawArraysInstancedARB);
    PROC(PFNGLDRAWELEMENTSINSTANCEDARBPROC, glDrawElementsInstancedARB);
    PROC(PFNGLDRAWELEMENTSINSTANCEDBASEVERTEXPROC, glDrawElementsInstancedBaseVertex);
    static const GLuint idx[3] = {0, 0, 0};
    glNewList(1, GL_COMPILE);
    glDrawArraysInstancedARB_(GL_TRIANGLES, 0, 3, 2);
    dc_error(r, "glDrawArraysInstanced in a list");
    glDrawElementsInstancedARB_(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx, 2);
    dc_error(r, "glDrawElementsInstanced in a list");
    glDrawElementsInstancedBaseVertex_(GL_TRIANGLES, 2, GL_UNSIGNED_INT, NULL, 3, 0);
    dc_error(r, "glDrawElementsInstancedBaseVertex in a list");
    glEndList();
    glCallList(1);
    dc_error(r, "call error");
}

static const GLfloat quad_verts[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};

/* piglit gl-1.4-dlist-multidrawarrays */
static void s_multimode(dc_result *r)
{
    PROC(PFNGLMULTIMODEDRAWARRAYSIBMPROC, glMultiModeDrawArraysIBM);
    PROC(PFNGLMULTIMODEDRAWELEMENTSIBMPROC, glMultiModeDrawElementsIBM);
    static const GLenum modes[2] = {GL_QUADS, GL_POINTS};
    static const GLint first[2] = {0, 0};
    static const GLsizei count[2] = {4, 0};
    static const GLubyte idx[4] = {0, 1, 2, 3};
    const void *idxs[2] = {idx, idx};
    glVertexPointer(2, GL_FLOAT, 0, quad_verts);
    glEnableClientState(GL_VERTEX_ARRAY);
    for (int pass = 0; pass < 4; pass++) {
        GLenum mode = pass & 1 ? GL_COMPILE_AND_EXECUTE : GL_COMPILE;
        glClear(GL_COLOR_BUFFER_BIT);
        glNewList(1, mode);
        if (pass < 2)
            glMultiModeDrawArraysIBM_(modes, first, count, 2, sizeof(GLenum));
        else
            glMultiModeDrawElementsIBM_(modes, count, GL_UNSIGNED_BYTE, idxs, 2, sizeof(GLenum));
        glEndList();
        dc_pixel(r, "after compile", DC_W / 2, DC_H / 2);
        glClear(GL_COLOR_BUFFER_BIT);
        glCallList(1);
        dc_pixel(r, "after call", DC_W / 2, DC_H / 2);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    dc_error(r, "error");
}

/* piglit arb_copy_buffer-dlist: glCopyBufferSubData runs at once. */
static void s_copy_buffer(dc_result *r)
{
    PROC(PFNGLCOPYBUFFERSUBDATAPROC, glCopyBufferSubData);
    GLuint b[2];
    glGenBuffers(2, b);
    const GLubyte one[4] = {1, 2, 3, 4}, zero[4] = {0};
    glBindBuffer(GL_COPY_READ_BUFFER, b[0]);
    glBufferData(GL_COPY_READ_BUFFER, 4, one, GL_STATIC_DRAW);
    glBindBuffer(GL_COPY_WRITE_BUFFER, b[1]);
    glBufferData(GL_COPY_WRITE_BUFFER, 4, zero, GL_STATIC_DRAW);
    glNewList(1, GL_COMPILE);
    glCopyBufferSubData_(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0, 4);
    glEndList();
    GLubyte got[4] = {9, 9, 9, 9};
    glGetBufferSubData(GL_COPY_WRITE_BUFFER, 0, 4, got);
    dc_put(r, "byte 3 after compile", got[3]);
    glBufferData(GL_COPY_WRITE_BUFFER, 4, zero, GL_STATIC_DRAW);
    glCallList(1);
    glGetBufferSubData(GL_COPY_WRITE_BUFFER, 0, 4, got);
    dc_put(r, "byte 3 after call", got[3]);
    dc_error(r, "error");
    glDeleteBuffers(2, b);
}

int main(int argc, char **argv)
{
    dc_only = argc > 1 ? argv[1] : NULL;
    int bad = 0;
    bad += dc_compare("uint uniforms", s_uint_uniforms);
    bad += dc_compare("double uniforms", s_double_uniforms);
    bad += dc_compare("uniform block binding", s_uniform_block_binding);
    bad += dc_compare("conditional render", s_conditional_render);
    bad += dc_compare("polygon offset clamp", s_polygon_offset_clamp);
    bad += dc_compare("instanced draws", s_instanced);
    bad += dc_compare("multi-mode draws", s_multimode);
    bad += dc_compare("copy buffer", s_copy_buffer);
    return bad ? 1 : 0;
}
