/* Buffer objects (GL 1.5, ARB_vertex_buffer_object).  The backend keeps
 * the buffers; litgl tracks the vertex-array and element bindings and
 * keeps a copy of every buffer's data, because it reads positions,
 * normals, colours and indices itself when it lights a draw. */
#include <string.h>

#include "api.h"
#include "forward.h"

/* litgl's binding for target, or NULL for the targets it does not track
 * (their binding is asked of the backend when data is written). */
static GLuint *tracked_binding(lgl_state *s, GLenum target)
{
    switch (target) {
    case GL_ARRAY_BUFFER: return &s->buffer_binding.array;
    case GL_ELEMENT_ARRAY_BUFFER: return &s->buffer_binding.element;
    default: return NULL;
    }
}

/* The binding query of the other targets a GL 1.5+ backend may have. */
static GLenum binding_pname(GLenum target)
{
    switch (target) {
    case GL_PIXEL_PACK_BUFFER: return GL_PIXEL_PACK_BUFFER_BINDING;
    case GL_PIXEL_UNPACK_BUFFER: return GL_PIXEL_UNPACK_BUFFER_BINDING;
    case GL_COPY_READ_BUFFER: return GL_COPY_READ_BUFFER_BINDING;
    case GL_COPY_WRITE_BUFFER: return GL_COPY_WRITE_BUFFER_BINDING;
    case GL_TEXTURE_BUFFER: return GL_TEXTURE_BUFFER_BINDING;
    case GL_UNIFORM_BUFFER: return GL_UNIFORM_BUFFER_BINDING;
    case GL_TRANSFORM_FEEDBACK_BUFFER: return GL_TRANSFORM_FEEDBACK_BUFFER_BINDING;
    case GL_DRAW_INDIRECT_BUFFER: return GL_DRAW_INDIRECT_BUFFER_BINDING;
    default: return 0;
    }
}

/* The buffer bound to target (0: none, or a target GL does not know). */
static GLuint bound_buffer(lgl_context *c, GLenum target)
{
    GLuint *b = tracked_binding(&c->st, target);
    if (b)
        return *b;
    GLenum pname = binding_pname(target);
    GLint name = 0;
    if (pname && c->gl.GetIntegerv && c->gl.GetError) {
        /* A backend without the target raises an error, which is not the
         * program's; an error the program had pending is kept. */
        GLenum pending = c->gl.GetError();
        c->gl.GetIntegerv(pname, &name);
        while (c->gl.GetError() != GL_NO_ERROR) {
        }
        if (pending != GL_NO_ERROR)
            lgl_state_error(&c->st, pending);
    }
    return (GLuint)name;
}

static bool valid_usage(GLenum usage)
{
    switch (usage) {
    case GL_STREAM_DRAW: case GL_STREAM_READ: case GL_STREAM_COPY:
    case GL_STATIC_DRAW: case GL_STATIC_READ: case GL_STATIC_COPY:
    case GL_DYNAMIC_DRAW: case GL_DYNAMIC_READ: case GL_DYNAMIC_COPY:
        return true;
    default:
        return false;
    }
}

void lgl_h_glBindBuffer(GLenum target, GLuint buffer)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    GLuint *b = tracked_binding(&c->st, target);
    if (b)
        *b = buffer;
    else if (buffer)
        lgl_buffers_note_target(target); /* the GL itself may write it */
    LGL_FORWARD(c, BindBuffer, target, buffer);
}

/* GL unbinds a deleted buffer from every binding of this context. */
static void unbind_everywhere(lgl_state *s, GLuint name)
{
    GLuint *all[] = {&s->buffer_binding.array, &s->buffer_binding.element, &s->buffer_binding.vertex,
                     &s->buffer_binding.normal, &s->buffer_binding.color, &s->buffer_binding.secondary,
                     &s->buffer_binding.fog_coord, &s->buffer_binding.edge_flag};
    for (size_t k = 0; k < sizeof all / sizeof all[0]; k++)
        if (*all[k] == name)
            *all[k] = 0;
    for (int u = 0; u < LGL_MAX_TEXTURE_UNITS; u++)
        if (s->buffer_binding.texcoord[u] == name)
            s->buffer_binding.texcoord[u] = 0;
}

void lgl_h_glDeleteBuffers(GLsizei n, const GLuint *buffers)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    if (!lgl_api_settle(c, n < 0 ? GL_INVALID_VALUE : GL_NO_ERROR))
        return;
    lgl_buffer_table *t = lgl_buffers_write_begin(c);
    for (GLsizei i = 0; i < n && buffers; i++) {
        if (buffers[i] == 0)
            continue;
        lgl_buffer_delete(t, buffers[i]);
        unbind_everywhere(&c->st, buffers[i]);
    }
    lgl_buffers_write_end(c);
    LGL_FORWARD(c, DeleteBuffers, n, buffers);
}

void lgl_h_glBufferData(GLenum target, GLsizeiptr size, const void *data, GLenum usage)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    GLuint name = bound_buffer(c, target);
    GLenum err = GL_NO_ERROR;
    if (tracked_binding(&c->st, target)) { /* Mesa's order: the binding, then size and usage */
        if (name == 0)
            err = GL_INVALID_OPERATION;
        else if (size < 0)
            err = GL_INVALID_VALUE;
        else if (!valid_usage(usage))
            err = GL_INVALID_ENUM;
    }
    if (!lgl_api_settle(c, err))
        return;
    /* The copy and the backend's buffer change together, as one step for
     * a sharing context in another thread.  With no copy, draws from the
     * buffer are the backend's, unlit. */
    lgl_buffer_table *t = lgl_buffers_write_begin(c);
    if (err == GL_NO_ERROR && name && size >= 0 && valid_usage(usage))
        lgl_buffer_data(t, name, (size_t)size, data);
    LGL_FORWARD(c, BufferData, target, size, data, usage);
    lgl_buffers_write_end(c);
}

void lgl_h_glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void *data)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    GLuint name = bound_buffer(c, target);
    lgl_buffer *b = lgl_buffer_find(lgl_buffers_write_begin(c), name);
    GLenum err = GL_NO_ERROR;
    if (tracked_binding(&c->st, target)) {
        if (name == 0)
            err = GL_INVALID_OPERATION;
        else if (size < 0 || offset < 0 || (b && (size_t)offset + (size_t)size > b->size))
            err = GL_INVALID_VALUE;
        else if (b && b->mapped)
            err = GL_INVALID_OPERATION;
    }
    if (b && err == GL_NO_ERROR && data && offset >= 0 && size >= 0 && (size_t)offset <= b->size &&
        (size_t)size <= b->size - (size_t)offset && !b->mapped)
        memcpy(b->data + offset, data, (size_t)size);
    if (lgl_api_settle(c, err))
        LGL_FORWARD(c, BufferSubData, target, offset, size, data);
    lgl_buffers_write_end(c);
}

/* Map bookkeeping (write lock held): the copy is not read while mapped,
 * and a mapping for writing is read back at glUnmapBuffer. */
static void note_mapping(lgl_buffer *b, void *p, size_t offset, size_t length, bool writes, bool whole)
{
    b->mapped = p;
    b->map_writes = writes;
    b->map_offset = whole ? 0 : offset;
    b->map_length = whole ? b->size : length;
}

void *lgl_h_glMapBuffer(GLenum target, GLenum access)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return NULL;
    void *p = c->gl.MapBuffer ? c->gl.MapBuffer(target, access) : NULL;
    GLuint name = bound_buffer(c, target);
    lgl_buffer *b = lgl_buffer_find(lgl_buffers_write_begin(c), name);
    if (p && b)
        note_mapping(b, p, 0, b->size, access != GL_READ_ONLY, true);
    lgl_buffers_write_end(c);
    return p;
}

/* GL 3.0: the backend judges the range and the access bits; a mapping it
 * gives is of [offset, offset + length) of the buffer bound to target. */
void *lgl_h_glMapBufferRange(GLenum target, GLintptr offset, GLsizeiptr length, GLbitfield access)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return NULL;
    void *p = c->gl.MapBufferRange ? c->gl.MapBufferRange(target, offset, length, access) : NULL;
    GLuint name = bound_buffer(c, target);
    lgl_buffer_table *t = lgl_buffers_write_begin(c);
    lgl_buffer *b = lgl_buffer_find(t, name);
    if (p && b && offset >= 0 && length >= 0 && (size_t)offset <= b->size &&
        (size_t)length <= b->size - (size_t)offset)
        note_mapping(b, p, (size_t)offset, (size_t)length, (access & GL_MAP_WRITE_BIT) != 0,
                     (access & GL_MAP_INVALIDATE_BUFFER_BIT) != 0);
    else if (p && b) /* a range the copy does not have: litgl keeps none */
        lgl_buffer_delete(t, name);
    lgl_buffers_write_end(c);
    return p;
}

/* Flushed bytes are read back with the rest of the mapped range at
 * glUnmapBuffer (the bytes not flushed are undefined in GL: the backend's
 * are the ones it draws). */
void lgl_h_glFlushMappedBufferRange(GLenum target, GLintptr offset, GLsizeiptr length)
{
    lgl_context *c = lgl_cur();
    if (lgl_api_outside_begin(c))
        LGL_FORWARD(c, FlushMappedBufferRange, target, offset, length);
}

/* What the program wrote through the mapping becomes litgl's copy: read
 * back from the backend once it has the data (a write-only mapping need
 * not show the bytes the program left alone), else from the mapping. */
GLboolean lgl_h_glUnmapBuffer(GLenum target)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return GL_FALSE;
    GLuint name = bound_buffer(c, target);
    lgl_buffer *b = lgl_buffer_find(lgl_buffers_write_begin(c), name);
    bool write_back = b && b->mapped && b->map_writes;
    size_t off = b ? b->map_offset : 0, len = b ? b->map_length : 0;
    if (write_back && !c->gl.GetBufferSubData)
        memcpy(b->data + off, b->mapped, len);
    if (b)
        b->mapped = NULL;
    GLboolean ok = c->gl.UnmapBuffer ? c->gl.UnmapBuffer(target) : GL_FALSE;
    if (write_back && c->gl.GetBufferSubData && len > 0)
        c->gl.GetBufferSubData(target, (GLintptr)off, (GLsizeiptr)len, b->data + off);
    lgl_buffers_write_end(c);
    return ok;
}

/* GL 3.1.  The backend judges the copy; litgl then reads the written
 * range back, right whether the copy was made or refused. */
void lgl_h_glCopyBufferSubData(GLenum read_target, GLenum write_target, GLintptr read_offset,
                               GLintptr write_offset, GLsizeiptr size)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c) || !c->gl.CopyBufferSubData)
        return;
    GLuint name = bound_buffer(c, write_target);
    lgl_buffer_table *t = lgl_buffers_write_begin(c);
    c->gl.CopyBufferSubData(read_target, write_target, read_offset, write_offset, size);
    lgl_buffer *b = lgl_buffer_find(t, name);
    if (b && !b->mapped && c->gl.GetBufferSubData && write_offset >= 0 && size > 0 &&
        (size_t)write_offset <= b->size && (size_t)size <= b->size - (size_t)write_offset) {
        /* A refused copy (a bad range, a mapped source) leaves an error
         * for the program; the read back must add none. */
        GLenum pending = c->gl.GetError ? c->gl.GetError() : GL_NO_ERROR;
        c->gl.GetBufferSubData(write_target, write_offset, size, b->data + write_offset);
        if (c->gl.GetError)
            while (c->gl.GetError() != GL_NO_ERROR) {
            }
        if (pending != GL_NO_ERROR)
            lgl_state_error(&c->st, pending);
    }
    lgl_buffers_write_end(c);
}
