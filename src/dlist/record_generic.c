/* Generic vertex attribute arrays (glVertexAttribPointer) in an array draw
 * compiled into a display list.  litgl does not keep their state (the
 * backend does), so the recorder asks the backend for it once per draw
 * and reads a buffer object's data back from it; each element is then
 * recorded as glVertexAttrib calls, attribute 0 last since it provokes
 * the vertex in a compatibility context (as Mesa's lists record it). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "api.h"
#include "record_generic.h"
#include "vertex_internal.h"

/* Whole buffer `name` read back from the backend (GL_ARRAY_BUFFER is bound
 * to it for the read, then put back); NULL with *size 0 when empty. */
static unsigned char *read_buffer(const lgl_gl_table *gl, GLuint name, size_t *size)
{
    GLint was = 0, n = 0;
    gl->GetIntegerv(GL_ARRAY_BUFFER_BINDING, &was);
    gl->BindBuffer(GL_ARRAY_BUFFER, name);
    gl->GetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &n);
    unsigned char *p = n > 0 ? malloc((size_t)n) : NULL;
    if (p)
        gl->GetBufferSubData(GL_ARRAY_BUFFER, 0, n, p);
    gl->BindBuffer(GL_ARRAY_BUFFER, (GLuint)was);
    *size = p ? (size_t)n : 0;
    return p;
}

static void query_one(const lgl_gl_table *gl, GLuint i, lgl_generic_attrib *g)
{
    GLint size = 4, type = GL_FLOAT, stride = 0, normalized = 0, integer = 0, buffer = 0;
    void *ptr = NULL;
    gl->GetVertexAttribiv(i, GL_VERTEX_ATTRIB_ARRAY_SIZE, &size);
    gl->GetVertexAttribiv(i, GL_VERTEX_ATTRIB_ARRAY_TYPE, &type);
    gl->GetVertexAttribiv(i, GL_VERTEX_ATTRIB_ARRAY_STRIDE, &stride);
    gl->GetVertexAttribiv(i, GL_VERTEX_ATTRIB_ARRAY_NORMALIZED, &normalized);
    gl->GetVertexAttribiv(i, GL_VERTEX_ATTRIB_ARRAY_INTEGER, &integer);
    gl->GetVertexAttribiv(i, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &buffer);
    gl->GetVertexAttribPointerv(i, GL_VERTEX_ATTRIB_ARRAY_POINTER, &ptr);
    g->index = i;
    g->integer = integer != 0;
    g->normalized = normalized != 0;
    g->array = (lgl_client_array){.enabled = true, .size = size == GL_BGRA ? 4 : size, .type = (GLenum)type, .bgra = size == GL_BGRA,
                                  .stride = stride, .ptr = ptr};
    g->copy = NULL;
    g->bytes = SIZE_MAX; /* client memory: the program vouches for it */
    if (buffer) {
        g->copy = read_buffer(gl, (GLuint)buffer, &g->bytes);
        uintptr_t off = (uintptr_t)ptr;
        g->array.ptr = g->copy ? g->copy + off : NULL;
        g->bytes = off <= g->bytes ? g->bytes - off : 0;
    }
}

void lgl_generic_begin(lgl_context *c, lgl_generic_set *set)
{
    const lgl_gl_table *gl = &c->gl;
    set->n = 0;
    if (!gl->GetVertexAttribiv || !gl->GetVertexAttribPointerv || !gl->GetBufferSubData)
        return;
    /* Inside the backend's own glBegin every query (glGetError too) is
     * GL_INVALID_OPERATION: nothing can be read there, so no generic array
     * is recorded (piglit gl-1.0-beginend-coverage, glArrayElement). */
    if (lgl_dl_backend_in_begin(c))
        return;
    /* An error the queries give (a backend without generic attributes) is
     * litgl's; one the program had pending is kept. */
    GLenum pending = gl->GetError();
    GLint max = 0;
    gl->GetIntegerv(GL_MAX_VERTEX_ATTRIBS, &max);
    if (max > LGL_MAX_GENERIC)
        max = LGL_MAX_GENERIC;
    for (GLint i = 0; i < max; i++) {
        GLint on = 0;
        gl->GetVertexAttribiv((GLuint)i, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &on);
        if (on)
            query_one(gl, (GLuint)i, &set->at[set->n++]);
    }
    while (gl->GetError() != GL_NO_ERROR) {
    }
    if (pending != GL_NO_ERROR)
        lgl_state_error(&c->st, pending);
}

void lgl_generic_end(lgl_generic_set *set)
{
    for (int k = 0; k < set->n; k++)
        free(set->at[k].copy);
    set->n = 0;
}

bool lgl_generic_has_zero(const lgl_generic_set *set) { return set->n > 0 && set->at[0].index == 0; }

/* Element i as four integers, for an integer attribute. */
static bool fetch_integer(const lgl_generic_attrib *g, GLint i, GLint out[4])
{
    size_t comp = lgl_type_size(g->array.type);
    size_t elem = comp * (size_t)g->array.size;
    size_t stride = g->array.stride ? (size_t)g->array.stride : elem;
    size_t at = (size_t)i * stride;
    if (!comp || !g->array.ptr || at > g->bytes || elem > g->bytes - at)
        return false;
    const unsigned char *p = (const unsigned char *)g->array.ptr + at;
    out[0] = out[1] = out[2] = 0;
    out[3] = 1;
    for (GLint k = 0; k < g->array.size && k < 4; k++) {
        switch (g->array.type) {
        case GL_BYTE: out[k] = ((const GLbyte *)p)[k]; break;
        case GL_UNSIGNED_BYTE: out[k] = p[k]; break;
        case GL_SHORT: { GLshort v; memcpy(&v, p + 2 * k, 2); out[k] = v; break; }
        case GL_UNSIGNED_SHORT: { GLushort v; memcpy(&v, p + 2 * k, 2); out[k] = v; break; }
        default: memcpy(&out[k], p + 4 * k, 4); break; /* GL_INT, GL_UNSIGNED_INT */
        }
    }
    return true;
}

static bool fetch_float(const lgl_generic_attrib *g, GLint i, float out[4])
{
    size_t elem = lgl_element_size(&g->array);
    size_t stride = g->array.stride ? (size_t)g->array.stride : elem;
    size_t at = (size_t)i * stride;
    if (!elem || !g->array.ptr || at > g->bytes || elem > g->bytes - at)
        return false;
    lgl_fetch_element(&g->array, i, 4, g->normalized, out);
    return true;
}

static void record_one(lgl_context *c, const lgl_generic_attrib *g, GLint i)
{
    if (g->integer) {
        GLint v[4];
        if (fetch_integer(g, i, v))
            lgl_dl_rec_VertexAttribI4iv(c, g->index, v);
        return;
    }
    float v[4];
    if (fetch_float(g, i, v))
        lgl_dl_rec_VertexAttrib4fv(c, g->index, v);
}

void lgl_generic_record(lgl_context *c, const lgl_generic_set *set, GLint i, bool zero)
{
    for (int k = 0; k < set->n; k++)
        if ((set->at[k].index == 0) == zero)
            record_one(c, &set->at[k], i);
}
