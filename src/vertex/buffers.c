/* Buffer objects as litgl reads them: a CPU copy of each buffer's data,
 * kept in step with glBufferData, glBufferSubData and glMapBuffer writes,
 * in a table shared by the contexts that share objects; and the client
 * arrays and indices that point into them. */
#define _POSIX_C_SOURCE 200809L /* pthread_rwlock_t */
#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "context.h"
#include "vertex_internal.h"

struct lgl_buffer_table {
    pthread_rwlock_t lock;
    int refs;          /* contexts sharing the table */
    lgl_buffer *items; /* sorted by name */
    size_t count, cap;
};

/* Index of the first item with name >= n. */
static size_t lower_bound(const lgl_buffer_table *t, GLuint n)
{
    size_t lo = 0, hi = t->count;
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        if (t->items[mid].name < n)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

lgl_buffer *lgl_buffer_find(lgl_buffer_table *t, GLuint name)
{
    size_t i = lower_bound(t, name);
    return name && i < t->count && t->items[i].name == name ? &t->items[i] : NULL;
}

static lgl_buffer *insert(lgl_buffer_table *t, GLuint name)
{
    size_t i = lower_bound(t, name);
    if (i < t->count && t->items[i].name == name)
        return &t->items[i];
    if (t->count == t->cap) {
        size_t cap = t->cap ? t->cap * 2 : 16;
        lgl_buffer *p = realloc(t->items, cap * sizeof *p);
        if (!p)
            return NULL;
        t->items = p;
        t->cap = cap;
    }
    memmove(&t->items[i + 1], &t->items[i], (t->count - i) * sizeof *t->items);
    t->count++;
    t->items[i] = (lgl_buffer){.name = name};
    return &t->items[i];
}

bool lgl_buffer_data(lgl_buffer_table *t, GLuint name, size_t size, const void *data)
{
    lgl_buffer *b = insert(t, name);
    unsigned char *copy = b ? malloc(size ? size : 1) : NULL;
    if (!copy) {
        lgl_buffer_delete(t, name);
        return false;
    }
    if (data)
        memcpy(copy, data, size);
    else
        memset(copy, 0, size);
    free(b->data);
    b->data = copy;
    b->size = size;
    b->mapped = NULL; /* glBufferData releases a mapping */
    b->map_writes = false;
    b->map_offset = b->map_length = 0;
    return true;
}

void lgl_buffer_delete(lgl_buffer_table *t, GLuint name)
{
    lgl_buffer *b = lgl_buffer_find(t, name);
    if (!b)
        return;
    free(b->data);
    size_t i = (size_t)(b - t->items);
    memmove(&t->items[i], &t->items[i + 1], (t->count - i - 1) * sizeof *t->items);
    t->count--;
}

lgl_buffer_table *lgl_buffer_table_new(void)
{
    lgl_buffer_table *t = calloc(1, sizeof *t);
    if (!t)
        return NULL;
    if (pthread_rwlock_init(&t->lock, NULL) != 0) {
        free(t);
        return NULL;
    }
    t->refs = 1;
    return t;
}

lgl_buffer_table *lgl_buffer_table_ref(lgl_buffer_table *t)
{
    if (t)
        __atomic_add_fetch(&t->refs, 1, __ATOMIC_ACQ_REL);
    return t;
}

void lgl_buffer_table_unref(lgl_buffer_table *t)
{
    if (!t || __atomic_sub_fetch(&t->refs, 1, __ATOMIC_ACQ_REL) != 0)
        return;
    for (size_t i = 0; i < t->count; i++)
        free(t->items[i].data);
    free(t->items);
    pthread_rwlock_destroy(&t->lock);
    free(t);
}

/* How deeply this thread holds its current context's read lock: a list
 * compiled with GL_COMPILE_AND_EXECUTE, or a multi-draw, reads inside a
 * read that is already under way.  A thread has one current context, so
 * one count serves. */
static _Thread_local int read_depth;

void lgl_buffers_read_begin(lgl_context *c)
{
    if (read_depth++ == 0)
        pthread_rwlock_rdlock(&c->imm.buffers->lock);
}

void lgl_buffers_read_end(lgl_context *c)
{
    if (--read_depth == 0)
        pthread_rwlock_unlock(&c->imm.buffers->lock);
}

lgl_buffer_table *lgl_buffers_write_begin(lgl_context *c)
{
    pthread_rwlock_wrlock(&c->imm.buffers->lock);
    return c->imm.buffers;
}

void lgl_buffers_write_end(lgl_context *c) { pthread_rwlock_unlock(&c->imm.buffers->lock); }

/* ---- writes litgl cannot follow ---- */

static atomic_bool untracked_writes;

/* Parts of the names of the commands that write a buffer object's data
 * and that litgl does not export (GL 3.0 to 4.6 and their EXT/ARB forms). */
static const char *const untracked_commands[] = {
    "BufferStorage", "NamedBuffer", "ClearBufferData", "ClearBufferSubData", "NamedCopyBufferSubData",
    "CopyNamedBufferSubData", "InvalidateBuffer", "BeginTransformFeedback", "BindBufferBase",
    "BindBufferRange", "BindBuffersBase", "BindBuffersRange", "DispatchCompute", "QueryBufferObject",
};

void lgl_buffers_note_command(const char *name)
{
    if (!name || atomic_load_explicit(&untracked_writes, memory_order_relaxed))
        return;
    for (size_t k = 0; k < sizeof untracked_commands / sizeof untracked_commands[0]; k++)
        if (strstr(name, untracked_commands[k])) {
            atomic_store(&untracked_writes, true);
            return;
        }
}

void lgl_buffers_note_target(GLenum target)
{
    switch (target) {
    case GL_PIXEL_PACK_BUFFER:
    case GL_TRANSFORM_FEEDBACK_BUFFER:
    case GL_SHADER_STORAGE_BUFFER:
    case GL_ATOMIC_COUNTER_BUFFER:
    case GL_QUERY_BUFFER:
        atomic_store(&untracked_writes, true);
        break;
    default:
        break;
    }
}

/* Buffer `name` read back whole from the backend through GL_ARRAY_BUFFER
 * (write lock held).  A buffer the backend has mapped loses its copy: it
 * cannot be drawn from until it is unmapped, and is read again then. */
static void refresh_one(lgl_context *c, lgl_buffer_table *t, GLuint name)
{
    const lgl_gl_table *gl = &c->gl;
    GLint size = 0, mapped = GL_FALSE;
    gl->BindBuffer(GL_ARRAY_BUFFER, name);
    gl->GetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
    gl->GetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &mapped);
    lgl_buffer *b = lgl_buffer_find(t, name);
    if (mapped) {
        if (b && !b->mapped)
            lgl_buffer_delete(t, name);
        return;
    }
    if (size < 0)
        return;
    if (!b || b->size != (size_t)size) {
        if (!lgl_buffer_data(t, name, (size_t)size, NULL))
            return;
        b = lgl_buffer_find(t, name);
    }
    if (size > 0)
        gl->GetBufferSubData(GL_ARRAY_BUFFER, 0, size, b->data);
}

void lgl_buffers_refresh(lgl_context *c, bool elements)
{
    if (!atomic_load_explicit(&untracked_writes, memory_order_relaxed))
        return;
    const lgl_gl_table *gl = &c->gl;
    if (!gl->BindBuffer || !gl->GetBufferParameteriv || !gl->GetBufferSubData || !gl->GetError)
        return;
    const lgl_state *s = &c->st;
    GLuint names[4] = {s->vertex_array.enabled ? s->buffer_binding.vertex : 0,
                       s->normal_array.enabled ? s->buffer_binding.normal : 0,
                       s->color_array.enabled ? s->buffer_binding.color : 0,
                       elements ? s->buffer_binding.element : 0};
    /* The queries must leave the program's pending error as it was. */
    GLenum pending = gl->GetError();
    lgl_buffer_table *t = lgl_buffers_write_begin(c);
    bool any = false;
    for (int k = 0; k < 4; k++) {
        bool seen = false;
        for (int j = 0; j < k; j++)
            seen |= names[j] == names[k];
        if (names[k] && !seen) {
            refresh_one(c, t, names[k]);
            any = true;
        }
    }
    lgl_buffers_write_end(c);
    if (any)
        gl->BindBuffer(GL_ARRAY_BUFFER, s->buffer_binding.array);
    while (gl->GetError() != GL_NO_ERROR) {
    }
    if (pending != GL_NO_ERROR)
        lgl_state_error(&c->st, pending);
}

/* The array buffer a client array of the state captured, 0 for litgl's own
 * arrays (immediate mode's) and for client memory. */
static GLuint captured_buffer(const lgl_state *s, const lgl_client_array *a)
{
    if (a == &s->vertex_array)
        return s->buffer_binding.vertex;
    if (a == &s->normal_array)
        return s->buffer_binding.normal;
    if (a == &s->color_array)
        return s->buffer_binding.color;
    if (a == &s->secondary_array)
        return s->buffer_binding.secondary;
    if (a == &s->fog_coord_pointer)
        return s->buffer_binding.fog_coord;
    if (a == &s->edge_flag_pointer)
        return s->buffer_binding.edge_flag;
    if (a >= s->texcoord_array && a < s->texcoord_array + LGL_MAX_TEXTURE_UNITS)
        return s->buffer_binding.texcoord[a - s->texcoord_array];
    return 0;
}

/* The readable bytes at offset `off` of buffer `name`, or NULL when
 * [off, off + bytes) is not all in litgl's copy (or the buffer is mapped:
 * GL forbids drawing from it then). */
static const unsigned char *buffer_bytes(lgl_context *c, GLuint name, uintptr_t off, size_t bytes)
{
    lgl_buffer *b = lgl_buffer_find(c->imm.buffers, name);
    if (!b || b->mapped || off > b->size || bytes > b->size - off)
        return NULL;
    return b->data + off;
}

/* lgl_array_source for a read from buffer `name` (0: client memory). */
static bool source_in(lgl_context *c, const lgl_client_array *a, GLuint name, size_t count, lgl_client_array *out)
{
    *out = *a;
    size_t elem = lgl_element_size(a);
    size_t stride = a->stride ? (size_t)a->stride : elem;
    if (count == 0)
        return true;
    if (!name)
        return a->ptr != NULL;
    /* read backwards from a buffer: Mesa alone crashes drawing such an
     * array, litgl reads none of it */
    if (a->stride < 0 || elem == 0 || (count - 1) > (SIZE_MAX - elem) / (stride ? stride : 1))
        return false;
    const unsigned char *p = buffer_bytes(c, name, (uintptr_t)a->ptr, (count - 1) * stride + elem);
    out->ptr = p;
    return p != NULL;
}

bool lgl_array_source(lgl_context *c, const lgl_client_array *a, size_t count, lgl_client_array *out)
{
    return source_in(c, a, captured_buffer(&c->st, a), count, out);
}

const void *lgl_index_source(lgl_context *c, GLenum type, size_t count, const void *indices)
{
    GLuint name = c->st.buffer_binding.element;
    size_t size = lgl_type_size(type);
    if (!name)
        return indices;
    if (count > SIZE_MAX / (size ? size : 1))
        return NULL;
    return buffer_bytes(c, name, (uintptr_t)indices, count * size);
}

bool lgl_fetch_source_element(lgl_context *c, const lgl_client_array *a, GLint i, int n, bool normalized,
                              float out[4])
{
    lgl_client_array src;
    lgl_buffers_read_begin(c);
    bool ok = i >= 0 && lgl_array_source(c, a, (size_t)i + 1, &src);
    if (ok)
        lgl_fetch_element(&src, i, n, normalized, out);
    lgl_buffers_read_end(c);
    return ok;
}

/* Mesa 22.3's glArrayElement picks its reader by the type's low three
 * bits (GL_DOUBLE apart), in the order GL_BYTE .. GL_FLOAT, GL_DOUBLE,
 * and ignores GL_BGRA: a half float is read as an unsigned short, a
 * GL_UNSIGNED_INT_2_10_10_10_REV element as four bytes, a
 * GL_INT_2_10_10_10_REV one as doubles.  The element stride stays the
 * array's own. */
static lgl_client_array array_element_view(const lgl_client_array *a)
{
    static const GLenum by_low_bits[8] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT,
                                          GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE};
    lgl_client_array v = *a;
    v.stride = a->stride ? a->stride : (GLsizei)lgl_element_size(a);
    v.type = a->type == GL_DOUBLE ? GL_DOUBLE : by_low_bits[a->type & 7];
    v.bgra = false;
    return v;
}

bool lgl_fetch_array_element(lgl_context *c, const lgl_client_array *a, GLint i, int n, bool normalized, float out[4])
{
    lgl_client_array view = array_element_view(a), src;
    lgl_buffers_read_begin(c);
    bool ok = i >= 0 && source_in(c, &view, captured_buffer(&c->st, a), (size_t)i + 1, &src);
    if (ok)
        lgl_fetch_element(&src, i, n, normalized, out);
    lgl_buffers_read_end(c);
    return ok;
}
