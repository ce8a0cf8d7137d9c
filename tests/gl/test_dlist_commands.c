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

/* EXT_direct_state_access's texture image commands are compiled (Mesa's
 * lists hold them, their pixels copied at compile time), plain,
 * multi-texture, compressed and copied forms alike. */
static void s_dsa_texture_images(dc_result *r)
{
    PROC(PFNGLTEXTUREIMAGE2DEXTPROC, glTextureImage2DEXT);
    PROC(PFNGLTEXTURESUBIMAGE2DEXTPROC, glTextureSubImage2DEXT);
    PROC(PFNGLMULTITEXIMAGE2DEXTPROC, glMultiTexImage2DEXT);
    PROC(PFNGLCOPYTEXTURESUBIMAGE2DEXTPROC, glCopyTextureSubImage2DEXT);
    PROC(PFNGLCOMPRESSEDTEXTUREIMAGE2DEXTPROC, glCompressedTextureImage2DEXT);
    GLuint tex[3];
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glBindTexture(GL_TEXTURE_2D, 0);
    GLubyte px[4 * 4 * 4];
    for (int i = 0; i < (int)sizeof px; i++)
        px[i] = (GLubyte)(i * 7);
    /* One 4x4 DXT1 block (S3TC is advertised by llvmpipe): 8 bytes. */
    static const GLubyte dxt1[8] = {0x00, 0xf8, 0x1f, 0x00, 0x55, 0x55, 0x55, 0x55};
    glClearColor(0.2f, 0.4f, 0.6f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glNewList(1, GL_COMPILE);
    glTextureImage2DEXT_(tex[0], GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTextureSubImage2DEXT_(tex[0], GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px + 60);
    glMultiTexImage2DEXT_(GL_TEXTURE1, GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glCompressedTextureImage2DEXT_(tex[1], GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0,
                                   sizeof dxt1, dxt1);
    glCopyTextureSubImage2DEXT_(tex[0], GL_TEXTURE_2D, 0, 2, 2, 0, 0, 1, 1);
    glEndList();
    dc_error(r, "compile error");
    for (int i = 0; i < (int)sizeof px; i++)
        px[i] = 0; /* the list holds its own copy */
    GLint w = -1;
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    dc_put(r, "texture width after compile", w);
    glCallList(1);
    dc_error(r, "call error");
    GLubyte got[4 * 4 * 4];
    memset(got, 9, sizeof got);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got);
    for (int i = 0; i < (int)sizeof got; i++)
        dc_put(r, "texture texel after call", got[i]);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    GLint compressed = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &compressed);
    dc_put(r, "compressed after call", compressed);
    glActiveTexture(GL_TEXTURE1);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    dc_put(r, "unit 1 width after call", w);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDeleteTextures(3, tex);
    dc_error(r, "error");
}

/* glMultiDrawArraysIndirectCount and its elements form in a list. */
static void s_indirect_count(dc_result *r)
{
    PROC(PFNGLMULTIDRAWARRAYSINDIRECTCOUNTPROC, glMultiDrawArraysIndirectCount);
    PROC(PFNGLMULTIDRAWELEMENTSINDIRECTCOUNTPROC, glMultiDrawElementsIndirectCount);
    static const GLuint arrays_cmd[4] = {4, 1, 0, 0}, elements_cmd[5] = {4, 1, 0, 0, 0}, count[1] = {1};
    static const GLubyte idx[4] = {0, 1, 2, 3};
    GLuint b[4];
    glGenBuffers(4, b);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, b[0]);
    glBufferData(GL_DRAW_INDIRECT_BUFFER, sizeof arrays_cmd, arrays_cmd, GL_STATIC_DRAW);
    glBindBuffer(GL_PARAMETER_BUFFER, b[1]);
    glBufferData(GL_PARAMETER_BUFFER, sizeof count, count, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[2]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
    glVertexPointer(2, GL_FLOAT, 0, quad_verts);
    glEnableClientState(GL_VERTEX_ARRAY);
    glColor3f(1, 0.5f, 0);
    for (int pass = 0; pass < 2; pass++) {
        if (pass == 1) {
            glBindBuffer(GL_DRAW_INDIRECT_BUFFER, b[3]);
            glBufferData(GL_DRAW_INDIRECT_BUFFER, sizeof elements_cmd, elements_cmd, GL_STATIC_DRAW);
        }
        glClear(GL_COLOR_BUFFER_BIT);
        glNewList(1, GL_COMPILE);
        if (pass == 0)
            glMultiDrawArraysIndirectCount_(GL_TRIANGLE_FAN, NULL, 0, 1, 0);
        else
            glMultiDrawElementsIndirectCount_(GL_TRIANGLE_FAN, GL_UNSIGNED_BYTE, NULL, 0, 1, 0);
        glEndList();
        dc_error(r, "compile error");
        dc_pixel(r, "after compile", DC_W / 2, DC_H / 2);
        glClear(GL_COLOR_BUFFER_BIT);
        glCallList(1);
        dc_error(r, "call error");
        dc_pixel(r, "after call", DC_W / 2, DC_H / 2);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    glBindBuffer(GL_PARAMETER_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDeleteBuffers(4, b);
    dc_error(r, "error");
}

/* piglit !opengl 3.0@attribs: glVertexAttribI* in a list set the current
 * integer attribute when the list is called. */
static void s_integer_attribs(dc_result *r)
{
    PROC(PFNGLVERTEXATTRIBI4IPROC, glVertexAttribI4i);
    PROC(PFNGLVERTEXATTRIBI4UIVPROC, glVertexAttribI4uiv);
    PROC(PFNGLVERTEXATTRIBI2IPROC, glVertexAttribI2i);
    PROC(PFNGLGETVERTEXATTRIBIIVPROC, glGetVertexAttribIiv);
    PROC(PFNGLGETVERTEXATTRIBIUIVPROC, glGetVertexAttribIuiv);
    static const GLuint uv[4] = {4000000000u, 5, 6, 7};
    glNewList(1, GL_COMPILE);
    glVertexAttribI4i_(1, -1, 2, -3, 4);
    glVertexAttribI4uiv_(2, uv);
    glVertexAttribI2i_(3, 11, -12);
    glEndList();
    dc_error(r, "compile error");
    GLint iv[4] = {9, 9, 9, 9};
    glGetVertexAttribIiv_(1, GL_CURRENT_VERTEX_ATTRIB, iv);
    dc_put(r, "attrib 1 x after compile", iv[0]);
    glCallList(1);
    dc_error(r, "call error");
    glGetVertexAttribIiv_(1, GL_CURRENT_VERTEX_ATTRIB, iv);
    for (int k = 0; k < 4; k++)
        dc_put(r, "attrib 1 after call", iv[k]);
    GLuint u[4] = {9, 9, 9, 9};
    glGetVertexAttribIuiv_(2, GL_CURRENT_VERTEX_ATTRIB, u);
    for (int k = 0; k < 4; k++)
        dc_put(r, "attrib 2 after call", u[k]);
    glGetVertexAttribIiv_(3, GL_CURRENT_VERTEX_ATTRIB, iv);
    for (int k = 0; k < 4; k++)
        dc_put(r, "attrib 3 after call", iv[k]);
    dc_error(r, "error");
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
    bad += dc_compare("direct-state-access texture images", s_dsa_texture_images);
    bad += dc_compare("indirect count draws", s_indirect_count);
    bad += dc_compare("integer attributes", s_integer_attribs);
    return bad ? 1 : 0;
}
