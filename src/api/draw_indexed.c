/* Lit indexed draws the plain path does not cover: the base-vertex draws,
 * and draws with primitive restart on.  Their indices are read (from
 * litgl's copy of an element buffer), offset by the base vertex, and cut
 * at each restart index into runs; each run is a plain lit glDrawElements
 * of client indices (a restart ends the primitive and begins another of
 * the same mode, OpenGL 3.1, 2.8.1: so do separate draws).  Also the
 * draws whose positions come from generic attribute array 0. */
#include <stdint.h>
#include <stdlib.h>

#include "api.h"
#include "forward.h"
#include "vertex_internal.h"

/* The backend's restart index for indices of `type` when primitive restart
 * is on (GL 3.1, NV_primitive_restart client state, or the fixed index of
 * GL 4.3); false when it is off or the backend has none.  Asked of the
 * backend, which keeps this state; an error a backend without it gives is
 * litgl's and is dropped, one the program had pending kept. */
bool lgl_restart_index(lgl_context *c, GLenum type, GLuint *index)
{
    const lgl_gl_table *gl = &c->gl;
    if (!gl->PrimitiveRestartIndex && !gl->PrimitiveRestartIndexNV)
        return false;
    /* Inside the backend's own glBegin (an unlit primitive) every query,
     * glGetError too, is GL_INVALID_OPERATION: nothing can be asked, and
     * the element is recorded as a vertex (piglit gl-1.0-beginend-coverage). */
    if (lgl_dl_backend_in_begin(c))
        return false;
    GLenum pending = gl->GetError();
    bool fixed = gl->IsEnabled(GL_PRIMITIVE_RESTART_FIXED_INDEX);
    bool on = fixed || gl->IsEnabled(GL_PRIMITIVE_RESTART) || gl->IsEnabled(GL_PRIMITIVE_RESTART_NV);
    GLint i = 0;
    if (on && !fixed)
        gl->GetIntegerv(GL_PRIMITIVE_RESTART_INDEX, &i);
    while (gl->GetError() != GL_NO_ERROR) {
    }
    if (pending != GL_NO_ERROR)
        lgl_state_error(&c->st, pending);
    if (fixed)
        *index = type == GL_UNSIGNED_BYTE ? 0xffu : type == GL_UNSIGNED_SHORT ? 0xffffu : 0xffffffffu;
    else
        *index = (GLuint)i;
    return on;
}

void lgl_restart_note(lgl_context *c, GLenum cap, bool on)
{
    if (on && (cap == GL_PRIMITIVE_RESTART || cap == GL_PRIMITIVE_RESTART_FIXED_INDEX ||
               cap == GL_PRIMITIVE_RESTART_NV))
        c->restart_seen = true;
}

/* Draw runs [from, to) of v, lit, as client indices. */
static void draw_run(lgl_context *c, GLenum mode, const GLuint *v, size_t from, size_t to)
{
    if (to > from)
        lgl_vertex_draw_elements(c, mode, (GLsizei)(to - from), GL_UNSIGNED_INT, v + from);
}

/* The indexed draw, lit, with indices offset by base and cut at restart. */
static void draw_rebased(lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices, GLint base,
                         bool restarting, GLuint restart)
{
    lgl_buffers_refresh(c, true);
    lgl_buffers_read_begin(c);
    const void *idx = lgl_index_source(c, type, (size_t)count, indices);
    GLuint *v = idx && count > 0 ? malloc((size_t)count * sizeof *v) : NULL;
    if (!v) {
        lgl_buffers_read_end(c);
        if (count > 0 && idx)
            lgl_state_error(&c->st, GL_OUT_OF_MEMORY);
        return;
    }
    /* The runs are client memory: no element buffer while they are drawn. */
    GLuint element = c->st.buffer_binding.element;
    if (element) {
        c->gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
        c->st.buffer_binding.element = 0;
    }
    size_t from = 0;
    for (size_t k = 0; k < (size_t)count; k++) {
        GLuint i = lgl_index_at(type, idx, k);
        if (restarting && i == restart) {
            draw_run(c, mode, v, from, k);
            from = k + 1;
        } else {
            v[k] = i + (GLuint)base;
        }
    }
    draw_run(c, mode, v, from, (size_t)count);
    if (element) {
        c->st.buffer_binding.element = element;
        c->gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, element);
    }
    lgl_buffers_read_end(c);
    free(v);
}

bool lgl_draw_indexed_special(lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices,
                              GLint base)
{
    GLuint restart = 0;
    bool restarting = c->restart_seen && lgl_restart_index(c, type, &restart);
    if (!restarting && base == 0)
        return false;
    draw_rebased(c, mode, count, type, indices, base, restarting, restart);
    return true;
}

/* ---- generic attribute 0: the vertex position in a compatibility
 * context (OpenGL 2.0, 2.7: with its array enabled it gives each vertex,
 * in place of the vertex array; Mesa lights such draws as any other) ---- */

void lgl_h_glEnableVertexAttribArray(GLuint index)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    if (index == 0)
        c->generic0_seen = true;
    LGL_FORWARD(c, EnableVertexAttribArray, index);
}

/* Attribute 0 read from a buffer through its vertex buffer binding
 * (ARB_vertex_attrib_binding, or glVertexAttribPointer, which sets both):
 * the binding's offset plus the attribute's relative offset, at the
 * binding's stride, as Mesa's draws read it. */
static void *bound_address(const lgl_gl_table *gl, GLint *stride)
{
    GLint binding = 0, relative = 0;
    GLint64 offset = 0;
    gl->GetVertexAttribiv(0, GL_VERTEX_ATTRIB_BINDING, &binding);
    gl->GetVertexAttribiv(0, GL_VERTEX_ATTRIB_RELATIVE_OFFSET, &relative);
    if (gl->GetInteger64i_v)
        gl->GetInteger64i_v(GL_VERTEX_BINDING_OFFSET, (GLuint)binding, &offset);
    gl->GetIntegeri_v(GL_VERTEX_BINDING_STRIDE, (GLuint)binding, stride);
    return (void *)((uintptr_t)offset + (uintptr_t)relative);
}

bool lgl_generic0_take(lgl_context *c)
{
    const lgl_gl_table *gl = &c->gl;
    if (!c->generic0_seen || !gl->GetVertexAttribiv || !gl->GetVertexAttribPointerv)
        return true;
    GLint on = 0, size = 4, type = GL_FLOAT, stride = 0, normalized = 0, integer = 0, buffer = 0;
    GLenum pending = gl->GetError();
    gl->GetVertexAttribiv(0, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &on);
    if (on) {
        gl->GetVertexAttribiv(0, GL_VERTEX_ATTRIB_ARRAY_SIZE, &size);
        gl->GetVertexAttribiv(0, GL_VERTEX_ATTRIB_ARRAY_TYPE, &type);
        gl->GetVertexAttribiv(0, GL_VERTEX_ATTRIB_ARRAY_STRIDE, &stride);
        gl->GetVertexAttribiv(0, GL_VERTEX_ATTRIB_ARRAY_NORMALIZED, &normalized);
        gl->GetVertexAttribiv(0, GL_VERTEX_ATTRIB_ARRAY_INTEGER, &integer);
        gl->GetVertexAttribiv(0, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &buffer);
    }
    void *ptr = NULL;
    if (on)
        gl->GetVertexAttribPointerv(0, GL_VERTEX_ATTRIB_ARRAY_POINTER, &ptr);
    if (on && buffer && gl->GetIntegeri_v)
        ptr = bound_address(gl, &stride);
    while (gl->GetError() != GL_NO_ERROR) {
    }
    if (pending != GL_NO_ERROR)
        lgl_state_error(&c->st, pending);
    if (!on)
        return true;
    /* Pure integers (glVertexAttribIPointer) are no position without a
     * program: Mesa draws nothing from them, and neither does litgl.  A
     * normalized integer array is read as Mesa's glArrayElement reads it:
     * GL 2.1's (2c + 1) / (2^b - 1), what litgl's normalized reads give. */
    if (integer || size < 2)
        return false;
    lgl_state *s = &c->st;
    c->generic0 = (struct lgl_generic0_swap){.active = true, .array = s->vertex_array,
                                             .buffer = s->buffer_binding.vertex};
    s->vertex_array = (lgl_client_array){.enabled = true, .size = size, .type = (GLenum)type, .stride = stride,
                                         .ptr = ptr, .normalized = normalized != 0};
    s->buffer_binding.vertex = (GLuint)buffer;
    return true;
}

void lgl_generic0_give_back(lgl_context *c)
{
    if (!c->generic0.active)
        return;
    c->st.vertex_array = c->generic0.array;
    c->st.buffer_binding.vertex = c->generic0.buffer;
    c->generic0.active = false;
}

/* ---- the base-vertex draws (GL 3.2), lit like glDrawElements ---- */

static bool lit_route(lgl_context *c, GLenum mode, GLsizei count, GLenum type)
{
    if (!lgl_valid_mode(mode) || count < 0 ||
        (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT))
        return false; /* the backend judges: its error, as without litgl */
    return lgl_vertex_lit(c) && lgl_generic0_take(c) && c->st.vertex_array.enabled;
}

static void draw_base_vertex(lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices,
                             GLint base)
{
    if (count > 0 && !lgl_draw_indexed_special(c, mode, count, type, indices, base)) {
        lgl_buffers_refresh(c, true);
        lgl_buffers_read_begin(c);
        lgl_vertex_draw_elements(c, mode, count, type, indices);
        lgl_buffers_read_end(c);
    }
}

void lgl_h_glDrawElementsBaseVertex(GLenum mode, GLsizei count, GLenum type, const void *indices, GLint basevertex)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    if (lit_route(c, mode, count, type))
        draw_base_vertex(c, mode, count, type, indices, basevertex);
    else
        LGL_FORWARD(c, DrawElementsBaseVertex, mode, count, type, indices, basevertex);
    lgl_generic0_give_back(c);
}

void lgl_h_glDrawRangeElementsBaseVertex(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                         const void *indices, GLint basevertex)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    if (end >= start && lit_route(c, mode, count, type))
        draw_base_vertex(c, mode, count, type, indices, basevertex);
    else
        LGL_FORWARD(c, DrawRangeElementsBaseVertex, mode, start, end, count, type, indices, basevertex);
    lgl_generic0_give_back(c);
}

void lgl_h_glMultiDrawElementsBaseVertex(GLenum mode, const GLsizei *count, GLenum type, const void *const *indices,
                                         GLsizei drawcount, const GLint *basevertex)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    bool lit = drawcount >= 0 && lit_route(c, mode, 0, type);
    for (GLsizei d = 0; lit && d < drawcount; d++)
        lit = count[d] >= 0;
    if (!lit)
        LGL_FORWARD(c, MultiDrawElementsBaseVertex, mode, count, type, indices, drawcount, basevertex);
    for (GLsizei d = 0; lit && d < drawcount; d++)
        draw_base_vertex(c, mode, count[d], type, indices[d], basevertex[d]);
    lgl_generic0_give_back(c);
}
