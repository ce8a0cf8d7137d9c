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
#include "forward.h"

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
    lgl_current_forwarded(c);
    c->gl.BindVertexArray(c->vaos->bound);
}

/* ---- commands that change an object's arrays in the backend without
 * litgl's pointer calls (direct state access, glPopClientAttrib,
 * EXT_direct_state_access's client defaults): the backend judges and
 * applies them, and litgl reads the object's arrays back from it ---- */

static GLint get_int(const lgl_gl_table *gl, GLenum pname)
{
    GLint v = 0;
    gl->GetIntegerv(pname, &v);
    return v;
}

static const void *get_pointer(const lgl_gl_table *gl, GLenum pname)
{
    void *p = NULL;
    gl->GetPointerv(pname, &p);
    return p;
}

/* One conventional array of the backend's bound object; the GLenums are
 * its enable, size (0: none), type, stride, pointer and buffer queries. */
static lgl_client_array read_array(const lgl_gl_table *gl, const GLenum q[6], GLint fixed_size, GLuint *buffer)
{
    lgl_client_array a = {.enabled = gl->IsEnabled(q[0]) != 0};
    GLint size = q[1] ? get_int(gl, q[1]) : fixed_size;
    a.bgra = size == GL_BGRA;
    a.size = a.bgra ? 4 : size;
    a.type = q[2] ? (GLenum)get_int(gl, q[2]) : GL_UNSIGNED_BYTE;
    a.stride = get_int(gl, q[3]);
    a.ptr = get_pointer(gl, q[4]);
    *buffer = (GLuint)get_int(gl, q[5]);
    return a;
}

#define ARRAY_QUERIES(P) {P, P##_SIZE, P##_TYPE, P##_STRIDE, P##_POINTER, P##_BUFFER_BINDING}

static void read_bound(const lgl_context *c, vao_arrays *a)
{
    const lgl_gl_table *gl = &c->gl;
    static const GLenum vq[6] = ARRAY_QUERIES(GL_VERTEX_ARRAY), cq[6] = ARRAY_QUERIES(GL_COLOR_ARRAY),
                        sq[6] = ARRAY_QUERIES(GL_SECONDARY_COLOR_ARRAY),
                        tq[6] = ARRAY_QUERIES(GL_TEXTURE_COORD_ARRAY),
                        nq[6] = {GL_NORMAL_ARRAY, 0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE,
                                 GL_NORMAL_ARRAY_POINTER, GL_NORMAL_ARRAY_BUFFER_BINDING},
                        fq[6] = {GL_FOG_COORD_ARRAY, 0, GL_FOG_COORD_ARRAY_TYPE, GL_FOG_COORD_ARRAY_STRIDE,
                                 GL_FOG_COORD_ARRAY_POINTER, GL_FOG_COORD_ARRAY_BUFFER_BINDING},
                        eq[6] = {GL_EDGE_FLAG_ARRAY, 0, 0, GL_EDGE_FLAG_ARRAY_STRIDE, GL_EDGE_FLAG_ARRAY_POINTER,
                                 GL_EDGE_FLAG_ARRAY_BUFFER_BINDING};
    defaults(a);
    a->vertex = read_array(gl, vq, 0, &a->buffers.vertex);
    a->normal = read_array(gl, nq, 3, &a->buffers.normal);
    a->color = read_array(gl, cq, 0, &a->buffers.color);
    a->secondary = read_array(gl, sq, 0, &a->buffers.secondary);
    GLint active = get_int(gl, GL_CLIENT_ACTIVE_TEXTURE);
    for (int u = 0; u < c->st.limits.max_texture_coords && u < LGL_MAX_TEXTURE_UNITS; u++) {
        gl->ClientActiveTexture(GL_TEXTURE0 + (GLenum)u);
        a->texcoord[u] = read_array(gl, tq, 0, &a->buffers.texcoord[u]);
    }
    gl->ClientActiveTexture((GLenum)active);
    a->fog_coord_pointer = read_array(gl, fq, 1, &a->buffers.fog_coord);
    a->fog_coord = a->fog_coord_pointer.enabled;
    a->edge_flag_pointer = read_array(gl, eq, 1, &a->buffers.edge_flag);
    a->edge_flag = a->edge_flag_pointer.enabled;
    a->index = gl->IsEnabled(GL_INDEX_ARRAY) != 0;
    a->buffers.element = (GLuint)get_int(gl, GL_ELEMENT_ARRAY_BUFFER_BINDING);
}

/* The backend's errors while litgl looks: the program's pending one is
 * kept (as litgl's), litgl's own dropped. */
static GLenum errors_aside(const lgl_gl_table *gl) { return gl->GetError(); }

static void errors_back(lgl_context *c, GLenum pending)
{
    while (c->gl.GetError() != GL_NO_ERROR) {
    }
    if (pending != GL_NO_ERROR)
        lgl_state_error(&c->st, pending);
}

/* Object `name`'s arrays as the backend has them now, into litgl's copy
 * (lgl_state for the object bound).  Another object is bound for the
 * reading and the bound one again after; a name the backend does not
 * know binds nothing and changes nothing. */
static void reread(lgl_context *c, GLuint name)
{
    struct lgl_vaos *t = table(c);
    const lgl_gl_table *gl = &c->gl;
    if (!t || c->st.in_begin || !gl->BindVertexArray)
        return;
    GLenum pending = errors_aside(gl);
    vao_arrays a;
    if (name == t->bound) {
        read_bound(c, &a);
        give(&a, &c->st);
    } else {
        gl->BindVertexArray(name);
        if (backend_binding(c) == name) {
            vao *o = find_or_add(t, name);
            read_bound(c, &a);
            if (o)
                o->arrays = a;
            else
                pending = pending ? pending : GL_OUT_OF_MEMORY;
        }
        gl->BindVertexArray(t->bound);
    }
    errors_back(c, pending);
}

void lgl_vao_stash(lgl_context *c)
{
    struct lgl_vaos *t = table(c);
    vao *o = t ? find_or_add(t, t->bound) : NULL;
    if (o)
        take(&o->arrays, &c->st);
}

/* After the backend's glPopClientAttrib, it may have bound the object of
 * the push again and put back its arrays, or (that object deleted since)
 * changed nothing: litgl follows what it did. */
void lgl_vao_follow_backend(lgl_context *c)
{
    struct lgl_vaos *t = table(c);
    if (!t || !c->gl.BindVertexArray)
        return;
    GLenum pending = errors_aside(&c->gl);
    t->bound = backend_binding(c);
    c->st.buffer_binding.array = (GLuint)get_int(&c->gl, GL_ARRAY_BUFFER_BINDING);
    c->st.client_active_texture = get_int(&c->gl, GL_CLIENT_ACTIVE_TEXTURE) - GL_TEXTURE0;
    errors_back(c, pending);
    reread(c, t->bound);
}

/* The object a command names, 0 standing for the one bound in the
 * EXT_direct_state_access commands that take none. */
static void after(lgl_context *c, GLuint vaobj) { reread(c, vaobj); }

static GLuint bound_now(lgl_context *c)
{
    struct lgl_vaos *t = table(c);
    return t ? t->bound : 0;
}

#define OFFSET_CMD(NAME, PARAMS, ...)                                                                     \
    void lgl_h_gl##NAME PARAMS                                                                            \
    {                                                                                                     \
        lgl_context *c = lgl_cur();                                                                       \
        LGL_FORWARD(c, NAME, vaobj, __VA_ARGS__);                                                         \
        after(c, vaobj);                                                                                  \
    }

OFFSET_CMD(VertexArrayVertexOffsetEXT, (GLuint vaobj, GLuint buffer, GLint size, GLenum type, GLsizei stride,
                                        GLintptr offset), buffer, size, type, stride, offset)
OFFSET_CMD(VertexArrayColorOffsetEXT, (GLuint vaobj, GLuint buffer, GLint size, GLenum type, GLsizei stride,
                                       GLintptr offset), buffer, size, type, stride, offset)
OFFSET_CMD(VertexArraySecondaryColorOffsetEXT, (GLuint vaobj, GLuint buffer, GLint size, GLenum type,
                                                GLsizei stride, GLintptr offset), buffer, size, type, stride, offset)
OFFSET_CMD(VertexArrayTexCoordOffsetEXT, (GLuint vaobj, GLuint buffer, GLint size, GLenum type, GLsizei stride,
                                          GLintptr offset), buffer, size, type, stride, offset)
OFFSET_CMD(VertexArrayMultiTexCoordOffsetEXT, (GLuint vaobj, GLuint buffer, GLenum texunit, GLint size,
                                               GLenum type, GLsizei stride, GLintptr offset),
           buffer, texunit, size, type, stride, offset)
OFFSET_CMD(VertexArrayNormalOffsetEXT, (GLuint vaobj, GLuint buffer, GLenum type, GLsizei stride, GLintptr offset),
           buffer, type, stride, offset)
OFFSET_CMD(VertexArrayFogCoordOffsetEXT, (GLuint vaobj, GLuint buffer, GLenum type, GLsizei stride,
                                          GLintptr offset), buffer, type, stride, offset)
OFFSET_CMD(VertexArrayEdgeFlagOffsetEXT, (GLuint vaobj, GLuint buffer, GLsizei stride, GLintptr offset),
           buffer, stride, offset)
OFFSET_CMD(EnableVertexArrayEXT, (GLuint vaobj, GLenum array), array)
OFFSET_CMD(DisableVertexArrayEXT, (GLuint vaobj, GLenum array), array)
OFFSET_CMD(VertexArrayElementBuffer, (GLuint vaobj, GLuint buffer), buffer)

/* Generic attribute 0 enabled in any object: lit draws ask the backend
 * for it from now on (draw_indexed.c). */
void lgl_h_glEnableVertexArrayAttrib(GLuint vaobj, GLuint index)
{
    lgl_context *c = lgl_cur();
    c->generic0_seen |= index == 0;
    LGL_FORWARD(c, EnableVertexArrayAttrib, vaobj, index);
}

void lgl_h_glEnableVertexArrayAttribEXT(GLuint vaobj, GLuint index)
{
    lgl_context *c = lgl_cur();
    c->generic0_seen |= index == 0;
    LGL_FORWARD(c, EnableVertexArrayAttribEXT, vaobj, index);
}

#define INDEXED_CMD(NAME)                                                                                 \
    void lgl_h_gl##NAME(GLenum array, GLuint index)                                                       \
    {                                                                                                     \
        lgl_context *c = lgl_cur();                                                                       \
        LGL_FORWARD(c, NAME, array, index);                                                               \
        after(c, bound_now(c));                                                                           \
    }

INDEXED_CMD(EnableClientStateIndexedEXT)
INDEXED_CMD(DisableClientStateIndexedEXT)
INDEXED_CMD(EnableClientStateiEXT)
INDEXED_CMD(DisableClientStateiEXT)

void lgl_h_glClientAttribDefaultEXT(GLbitfield mask)
{
    lgl_context *c = lgl_cur();
    lgl_vao_stash(c);
    LGL_FORWARD(c, ClientAttribDefaultEXT, mask);
    lgl_vao_follow_backend(c);
}

void lgl_vaos_free(lgl_context *c)
{
    if (c->vaos)
        free(c->vaos->v);
    free(c->vaos);
    c->vaos = NULL;
}
