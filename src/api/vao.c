/* Vertex array objects (issue 15).
 *
 * The client arrays litgl lights from (lgl_state's vertex, normal, colour,
 * secondary colour, texture coordinate, fog coordinate and edge flag
 * arrays, their enables, the buffers their pointers captured, and the
 * element array buffer) belong to the vertex array object bound, as
 * Mesa's do: glBindVertexArray puts the current set away under the name
 * it leaves and takes the set of the name it binds (GL's defaults for one
 * never bound).  The backend judges every call -- a name never generated,
 * a deleted one, glBegin/glEnd -- so litgl asks it which object is bound
 * afterwards and follows that.  The array buffer binding and the client
 * active texture are not object state and stay. */
#include <stdlib.h>
#include <string.h>

#include "api.h"

/* One object's share of lgl_state. */
typedef struct vao_arrays {
    lgl_client_array vertex, normal, color, secondary, texcoord[LGL_MAX_TEXTURE_UNITS];
    bool edge_flag, fog_coord, index;
    lgl_client_array fog_coord_pointer, edge_flag_pointer;
    struct lgl_buffer_bindings buffers; /* .array unused: the binding is global */
} vao_arrays;

typedef struct vao {
    GLuint name;
    vao_arrays arrays;
} vao;

struct lgl_vaos {
    GLuint bound;   /* the object whose set lgl_state holds */
    size_t count, cap;
    vao *v;         /* the sets of the objects not bound */
};

/* Between lgl_state and a kept set. */
static void take(vao_arrays *a, const lgl_state *s)
{
    a->vertex = s->vertex_array;
    a->normal = s->normal_array;
    a->color = s->color_array;
    a->secondary = s->secondary_array;
    memcpy(a->texcoord, s->texcoord_array, sizeof a->texcoord);
    a->edge_flag = s->edge_flag_array;
    a->fog_coord = s->fog_coord_array;
    a->index = s->index_array;
    a->fog_coord_pointer = s->fog_coord_pointer;
    a->edge_flag_pointer = s->edge_flag_pointer;
    a->buffers = s->buffer_binding;
}

static void give(const vao_arrays *a, lgl_state *s)
{
    s->vertex_array = a->vertex;
    s->normal_array = a->normal;
    s->color_array = a->color;
    s->secondary_array = a->secondary;
    memcpy(s->texcoord_array, a->texcoord, sizeof a->texcoord);
    s->edge_flag_array = a->edge_flag;
    s->fog_coord_array = a->fog_coord;
    s->index_array = a->index;
    s->fog_coord_pointer = a->fog_coord_pointer;
    s->edge_flag_pointer = a->edge_flag_pointer;
    GLuint array = s->buffer_binding.array;
    s->buffer_binding = a->buffers;
    s->buffer_binding.array = array;
}

/* A new object's set: GL's initial client-array state. */
static void defaults(vao_arrays *a)
{
    memset(a, 0, sizeof *a);
    lgl_client_array d = {.enabled = false, .size = 4, .type = GL_FLOAT, .stride = 0, .ptr = NULL};
    a->vertex = a->color = a->secondary = d;
    a->normal = d;
    a->normal.size = 3;
    a->secondary.size = 3;
    for (int u = 0; u < LGL_MAX_TEXTURE_UNITS; u++)
        a->texcoord[u] = d;
}

static vao *find(struct lgl_vaos *t, GLuint name)
{
    for (size_t i = 0; i < t->count; i++)
        if (t->v[i].name == name)
            return &t->v[i];
    return NULL;
}

static vao *find_or_add(struct lgl_vaos *t, GLuint name)
{
    vao *o = find(t, name);
    if (o)
        return o;
    if (t->count == t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 8;
        vao *v = realloc(t->v, cap * sizeof *v);
        if (!v)
            return NULL;
        t->v = v;
        t->cap = cap;
    }
    t->v[t->count].name = name;
    return &t->v[t->count++];
}

static void forget(struct lgl_vaos *t, GLuint name)
{
    vao *o = find(t, name);
    if (o)
        *o = t->v[--t->count];
}

static struct lgl_vaos *table(lgl_context *c)
{
    if (!c->vaos)
        c->vaos = calloc(1, sizeof *c->vaos);
    return c->vaos;
}

/* The object the backend has bound now. */
static GLuint backend_binding(lgl_context *c)
{
    GLint now = 0;
    c->gl.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &now);
    return (GLuint)now;
}

/* lgl_state takes the set of the object the backend has bound; the set it
 * held goes under its object's name unless that object is gone. */
static void follow(lgl_context *c, bool keep_old)
{
    struct lgl_vaos *t = table(c);
    if (!t)
        return;
    GLuint now = backend_binding(c);
    if (now == t->bound)
        return;
    if (keep_old) {
        vao *old = find_or_add(t, t->bound);
        if (!old) {
            lgl_state_error(&c->st, GL_OUT_OF_MEMORY);
            return;
        }
        take(&old->arrays, &c->st);
    }
    vao *next = find(t, now);
    vao_arrays fresh;
    if (!next)
        defaults(&fresh);
    give(next ? &next->arrays : &fresh, &c->st);
    t->bound = now;
}

void lgl_h_glBindVertexArray(GLuint array)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c) || !c->gl.BindVertexArray)
        return;
    c->gl.BindVertexArray(array);
    follow(c, true);
}

void lgl_h_glDeleteVertexArrays(GLsizei n, const GLuint *arrays)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c) || !c->gl.DeleteVertexArrays)
        return;
    c->gl.DeleteVertexArrays(n, arrays);
    struct lgl_vaos *t = table(c);
    if (!t || n <= 0 || !arrays)
        return;
    /* The bound object deleted: the backend binds 0, whose set is kept. */
    follow(c, false);
    for (GLsizei i = 0; i < n; i++)
        if (arrays[i] != 0 && arrays[i] != t->bound)
            forget(t, arrays[i]);
}

/* ---- lit draws while an object is bound ----
 *
 * litgl's lit arrays are client memory, which Mesa does not take for an
 * object other than 0 (GL_INVALID_OPERATION).  So such a draw is emitted
 * on object 0: the bound object's arrays are given to object 0 for it,
 * and object 0's own afterwards, with the object bound again. */

static void set_client(const lgl_gl_table *gl, GLenum cap, bool on)
{
    (on ? gl->EnableClientState : gl->DisableClientState)(cap);
}

/* The backend's current object takes the set a. */
static void load(const lgl_context *c, const vao_arrays *a)
{
    const lgl_gl_table *gl = &c->gl;
    gl->BindBuffer(GL_ARRAY_BUFFER, a->buffers.vertex);
    gl->VertexPointer(a->vertex.size, a->vertex.type, a->vertex.stride, a->vertex.ptr);
    set_client(gl, GL_VERTEX_ARRAY, a->vertex.enabled);
    gl->BindBuffer(GL_ARRAY_BUFFER, a->buffers.normal);
    gl->NormalPointer(a->normal.type, a->normal.stride, a->normal.ptr);
    set_client(gl, GL_NORMAL_ARRAY, a->normal.enabled);
    gl->BindBuffer(GL_ARRAY_BUFFER, a->buffers.color);
    gl->ColorPointer(a->color.size, a->color.type, a->color.stride, a->color.ptr);
    set_client(gl, GL_COLOR_ARRAY, a->color.enabled);
    gl->BindBuffer(GL_ARRAY_BUFFER, a->buffers.secondary);
    gl->SecondaryColorPointer(a->secondary.size, a->secondary.type, a->secondary.stride, a->secondary.ptr);
    set_client(gl, GL_SECONDARY_COLOR_ARRAY, a->secondary.enabled);
    for (int u = 0; u < c->st.limits.max_texture_coords && u < LGL_MAX_TEXTURE_UNITS; u++) {
        const lgl_client_array *t = &a->texcoord[u];
        gl->ClientActiveTexture(GL_TEXTURE0 + (GLenum)u);
        gl->BindBuffer(GL_ARRAY_BUFFER, a->buffers.texcoord[u]);
        gl->TexCoordPointer(t->size, t->type, t->stride, t->ptr);
        set_client(gl, GL_TEXTURE_COORD_ARRAY, t->enabled);
    }
    gl->ClientActiveTexture(GL_TEXTURE0 + (GLenum)c->st.client_active_texture);
    const lgl_client_array *f = &a->fog_coord_pointer, *e = &a->edge_flag_pointer;
    gl->BindBuffer(GL_ARRAY_BUFFER, a->buffers.fog_coord);
    gl->FogCoordPointer(f->type ? f->type : GL_FLOAT, f->stride, f->ptr);
    set_client(gl, GL_FOG_COORD_ARRAY, a->fog_coord);
    gl->BindBuffer(GL_ARRAY_BUFFER, a->buffers.edge_flag);
    gl->EdgeFlagPointer(e->stride, e->ptr);
    set_client(gl, GL_EDGE_FLAG_ARRAY, a->edge_flag);
    set_client(gl, GL_INDEX_ARRAY, a->index);
    gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, a->buffers.element);
    gl->BindBuffer(GL_ARRAY_BUFFER, c->st.buffer_binding.array);
}

bool lgl_vao_emit_begin(lgl_context *c)
{
    if (!c->vaos || c->vaos->bound == 0 || !c->gl.BindVertexArray)
        return false;
    vao_arrays bound;
    take(&bound, &c->st);
    c->gl.BindVertexArray(0);
    load(c, &bound);
    return true;
}

void lgl_vao_emit_end(lgl_context *c)
{
    vao *zero = find(c->vaos, 0);
    vao_arrays fresh;
    if (!zero)
        defaults(&fresh);
    load(c, zero ? &zero->arrays : &fresh);
    c->color_lent = false; /* object 0 has its own colour array back */
    c->gl.BindVertexArray(c->vaos->bound);
}

void lgl_vaos_free(lgl_context *c)
{
    if (c->vaos)
        free(c->vaos->v);
    free(c->vaos);
    c->vaos = NULL;
}
