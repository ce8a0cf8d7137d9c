/* Client vertex arrays, glInterleavedArrays and the array draws. */
#include <stdint.h>

#include "api.h"
#include "forward.h"

static bool valid_type(GLenum type, const GLenum *ok)
{
    for (; *ok; ok++)
        if (*ok == type)
            return true;
    return false;
}

/* The types each pointer call takes, as Mesa 22.3's varray.c (with
 * ARB_half_float_vertex and ARB_vertex_type_2_10_10_10_rev). */
static const GLenum position_types[] = {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE, GL_HALF_FLOAT,
                                        GL_INT_2_10_10_10_REV, GL_UNSIGNED_INT_2_10_10_10_REV, 0};
static const GLenum normal_types[] = {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE, GL_HALF_FLOAT,
                                      GL_INT_2_10_10_10_REV, GL_UNSIGNED_INT_2_10_10_10_REV, 0};
static const GLenum color_types[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT,
                                     GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE, GL_HALF_FLOAT,
                                     GL_INT_2_10_10_10_REV, GL_UNSIGNED_INT_2_10_10_10_REV, 0};

/* A max_size of BGRA_OR_4 also takes size GL_BGRA (colours, secondary
 * colours: EXT_vertex_array_bgra). */
enum { BGRA_OR_4 = 5 };

static bool packed(GLenum type) { return type == GL_INT_2_10_10_10_REV || type == GL_UNSIGNED_INT_2_10_10_10_REV; }

/* The format checks in Mesa's order: the type, GL_BGRA's type, the size,
 * then a packed type's size (always 4). */
static GLenum format_error(GLint size, GLint min_size, GLint max_size, GLenum type, const GLenum *types)
{
    if (!valid_type(type, types))
        return GL_INVALID_ENUM;
    if (max_size == BGRA_OR_4 && size == GL_BGRA)
        return type == GL_UNSIGNED_BYTE || packed(type) ? GL_NO_ERROR : GL_INVALID_OPERATION;
    if (size < min_size || size > (max_size > 4 ? 4 : max_size))
        return GL_INVALID_VALUE;
    if (packed(type) && size != 4)
        return GL_INVALID_OPERATION;
    return GL_NO_ERROR;
}

/* Validate and record one pointer call; true when it is to be forwarded.
 * The array buffer bound now goes with the pointer (*buffer). */
static bool pointer(lgl_context *c, lgl_client_array *a, GLuint *buffer, GLint size, GLint min_size, GLint max_size,
                    GLenum type, const GLenum *types, GLsizei stride, const void *ptr)
{
    /* In Mesa's order: the stride, then the format.  A negative stride is
     * GL_INVALID_VALUE, yet Mesa 22.3.6 sets a pointer of a good format
     * all the same (the stride check's answer is not looked at): so does
     * litgl, and the backend, which takes the call, raises the error. */
    GLenum format = format_error(size, min_size, max_size, type, types);
    GLenum err = stride < 0 ? GL_INVALID_VALUE : format;
    if (format == GL_NO_ERROR) {
        a->bgra = size == GL_BGRA;
        a->size = a->bgra ? 4 : size;
        a->type = type;
        a->stride = stride;
        a->ptr = ptr;
        *buffer = c->st.buffer_binding.array;
    }
    return format == GL_NO_ERROR || lgl_api_settle(c, err);
}

void lgl_h_glVertexPointer(GLint size, GLenum type, GLsizei stride, const void *ptr)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    if (lgl_api_outside_begin(c) &&
        pointer(c, &s->vertex_array, &s->buffer_binding.vertex, size, 2, 4, type, position_types, stride, ptr))
        c->gl.VertexPointer(size, type, stride, ptr);
}

void lgl_h_glNormalPointer(GLenum type, GLsizei stride, const void *ptr)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    if (lgl_api_outside_begin(c) &&
        pointer(c, &s->normal_array, &s->buffer_binding.normal, 3, 3, 3, type, normal_types, stride, ptr))
        c->gl.NormalPointer(type, stride, ptr);
}

void lgl_h_glColorPointer(GLint size, GLenum type, GLsizei stride, const void *ptr)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    if (lgl_api_outside_begin(c) &&
        pointer(c, &s->color_array, &s->buffer_binding.color, size, 3, BGRA_OR_4, type, color_types, stride, ptr))
        c->gl.ColorPointer(size, type, stride, ptr);
}

void lgl_h_glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const void *ptr)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    if (lgl_api_outside_begin(c) &&
        pointer(c, &s->secondary_array, &s->buffer_binding.secondary, size, 3, BGRA_OR_4, type, color_types,
                stride, ptr))
        c->gl.SecondaryColorPointer(size, type, stride, ptr);
}

void lgl_h_glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void *ptr)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    int u = s->client_active_texture;
    if (lgl_api_outside_begin(c) && pointer(c, &s->texcoord_array[u], &s->buffer_binding.texcoord[u], size, 1, 4,
                                            type, position_types, stride, ptr))
        c->gl.TexCoordPointer(size, type, stride, ptr);
}

static const GLenum fog_types[] = {GL_FLOAT, GL_DOUBLE, GL_HALF_FLOAT, 0};
static const GLenum edge_types[] = {GL_UNSIGNED_BYTE, 0};

void lgl_h_glFogCoordPointer(GLenum type, GLsizei stride, const void *ptr)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    if (lgl_api_outside_begin(c) &&
        pointer(c, &s->fog_coord_pointer, &s->buffer_binding.fog_coord, 1, 1, 1, type, fog_types, stride, ptr))
        LGL_FORWARD(c, FogCoordPointer, type, stride, ptr);
}

/* Edge flags are GLboolean, read as unsigned bytes. */
void lgl_h_glEdgeFlagPointer(GLsizei stride, const void *ptr)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    if (lgl_api_outside_begin(c) && pointer(c, &s->edge_flag_pointer, &s->buffer_binding.edge_flag, 1, 1, 1,
                                            GL_UNSIGNED_BYTE, edge_types, stride, ptr))
        c->gl.EdgeFlagPointer(stride, ptr);
}

static void client_state(GLenum cap, bool on)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    /* NV_primitive_restart's client state is the backend's alone: litgl's
     * display lists ask it when they record an indexed draw. */
    if (cap == GL_PRIMITIVE_RESTART_NV) {
        lgl_restart_note(c, cap, on);
        (on ? c->gl.EnableClientState : c->gl.DisableClientState)(cap);
        return;
    }
    if (lgl_api_settle(c, lgl_state_client_state(&c->st, cap, on)))
        (on ? c->gl.EnableClientState : c->gl.DisableClientState)(cap);
}

void lgl_h_glEnableClientState(GLenum cap) { client_state(cap, true); }
void lgl_h_glDisableClientState(GLenum cap) { client_state(cap, false); }

void lgl_h_glClientActiveTexture(GLenum texture)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c)) /* before the enum, as Mesa */
        return;
    GLenum err = GL_NO_ERROR;
    if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + (GLenum)c->st.limits.max_texture_coords)
        err = GL_INVALID_ENUM;
    else
        c->st.client_active_texture = (int)(texture - GL_TEXTURE0);
    if (lgl_api_settle(c, err))
        c->gl.ClientActiveTexture(texture);
}

/* ---- glInterleavedArrays (OpenGL 2.1, 2.8, table 2.5) ---- */

/* One format: sizes (0: array not used), colour type and byte offsets of
 * the colour, normal and vertex in an element of `size` bytes. */
typedef struct interleaved {
    unsigned char tex, color, vertex;
    bool normal;
    GLenum color_type;
    unsigned char pc, pn, pv, size;
} interleaved;

/* Indexed by format - GL_V2F: the formats are consecutive enums. */
static const interleaved formats[] = {
    {0, 0, 2, false, 0, 0, 0, 0, 8},                    /* GL_V2F */
    {0, 0, 3, false, 0, 0, 0, 0, 12},                   /* GL_V3F */
    {0, 4, 2, false, GL_UNSIGNED_BYTE, 0, 0, 4, 12},    /* GL_C4UB_V2F */
    {0, 4, 3, false, GL_UNSIGNED_BYTE, 0, 0, 4, 16},    /* GL_C4UB_V3F */
    {0, 3, 3, false, GL_FLOAT, 0, 0, 12, 24},           /* GL_C3F_V3F */
    {0, 0, 3, true, 0, 0, 0, 12, 24},                   /* GL_N3F_V3F */
    {0, 4, 3, true, GL_FLOAT, 0, 16, 28, 40},           /* GL_C4F_N3F_V3F */
    {2, 0, 3, false, 0, 0, 0, 8, 20},                   /* GL_T2F_V3F */
    {4, 0, 4, false, 0, 0, 0, 16, 32},                  /* GL_T4F_V4F */
    {2, 4, 3, false, GL_UNSIGNED_BYTE, 8, 0, 12, 24},   /* GL_T2F_C4UB_V3F */
    {2, 3, 3, false, GL_FLOAT, 8, 0, 20, 32},           /* GL_T2F_C3F_V3F */
    {2, 0, 3, true, 0, 0, 8, 20, 32},                   /* GL_T2F_N3F_V3F */
    {2, 4, 3, true, GL_FLOAT, 8, 24, 36, 48},           /* GL_T2F_C4F_N3F_V3F */
    {4, 4, 4, true, GL_FLOAT, 16, 32, 44, 60},          /* GL_T4F_C4F_N3F_V4F */
};

/* A pointer plus a byte offset; the pointer may be an offset into a
 * buffer object, so no arithmetic on it as an object pointer. */
static const void *advance(const void *p, size_t bytes) { return (const void *)((uintptr_t)p + bytes); }

static void set_array(lgl_state *s, lgl_client_array *a, GLuint *buffer, bool on, GLint size, GLenum type,
                      GLsizei stride, const void *ptr)
{
    a->enabled = on;
    if (!on)
        return;
    a->bgra = false;
    a->size = size;
    a->type = type;
    a->stride = stride;
    a->ptr = ptr;
    *buffer = s->buffer_binding.array;
}

/* litgl's state takes the effect the specification gives as a sequence
 * of calls; the backend does the same sequence itself. */
void lgl_h_glInterleavedArrays(GLenum format, GLsizei stride, const void *pointer)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    GLenum err = GL_NO_ERROR;
    if (stride < 0)
        err = GL_INVALID_VALUE;
    else if (format < GL_V2F || format > GL_T4F_C4F_N3F_V4F)
        err = GL_INVALID_ENUM;
    if (!lgl_api_settle(c, err))
        return;
    if (err == GL_NO_ERROR) {
        lgl_state *s = &c->st;
        const interleaved *f = &formats[format - GL_V2F];
        GLsizei str = stride ? stride : f->size;
        s->edge_flag_array = false;
        s->index_array = false;
        int u = s->client_active_texture;
        lgl_client_array *t = &s->texcoord_array[u];
        set_array(s, t, &s->buffer_binding.texcoord[u], f->tex != 0, f->tex, GL_FLOAT, str, pointer);
        set_array(s, &s->color_array, &s->buffer_binding.color, f->color != 0, f->color, f->color_type, str,
                  advance(pointer, f->pc));
        set_array(s, &s->normal_array, &s->buffer_binding.normal, f->normal, 3, GL_FLOAT, str,
                  advance(pointer, f->pn));
        set_array(s, &s->vertex_array, &s->buffer_binding.vertex, true, f->vertex, GL_FLOAT, str,
                  advance(pointer, f->pv));
    }
    c->gl.InterleavedArrays(format, stride, pointer);
}

/* ---- EXT_vertex_array's pointer forms: `count` is only a hint ---- */

void lgl_h_glVertexPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const void *pointer)
{
    (void)count;
    lgl_h_glVertexPointer(size, type, stride, pointer);
}

void lgl_h_glNormalPointerEXT(GLenum type, GLsizei stride, GLsizei count, const void *pointer)
{
    (void)count;
    lgl_h_glNormalPointer(type, stride, pointer);
}

void lgl_h_glColorPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const void *pointer)
{
    (void)count;
    lgl_h_glColorPointer(size, type, stride, pointer);
}

void lgl_h_glTexCoordPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const void *pointer)
{
    (void)count;
    lgl_h_glTexCoordPointer(size, type, stride, pointer);
}

void lgl_h_glEdgeFlagPointerEXT(GLsizei stride, GLsizei count, const GLboolean *pointer)
{
    (void)count;
    lgl_h_glEdgeFlagPointer(stride, pointer);
}

/* ---- the draws ---- */

static bool valid_index_type(GLenum type)
{
    return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
}

/* A lit draw reads litgl's copies of buffer objects, which a context
 * sharing them may change from another thread meanwhile; first they are
 * read back if the program may write them where litgl cannot see. */
static void locked_draw_arrays(lgl_context *c, GLenum mode, GLint first, GLsizei count)
{
    lgl_buffers_refresh(c, false);
    lgl_buffers_read_begin(c);
    lgl_vertex_draw_arrays(c, mode, first, count);
    lgl_buffers_read_end(c);
}

static void locked_draw_elements(lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    lgl_buffers_refresh(c, true);
    lgl_buffers_read_begin(c);
    lgl_vertex_draw_elements(c, mode, count, type, indices);
    lgl_buffers_read_end(c);
}

/* Common validation of the draws: GL_NO_ERROR, or the error GL gives. */
static GLenum draw_error(lgl_context *c, GLenum mode, GLsizei count)
{
    if (c->st.in_begin)
        return GL_INVALID_OPERATION;
    if (!lgl_valid_mode(mode))
        return GL_INVALID_ENUM;
    if (count < 0)
        return GL_INVALID_VALUE;
    return GL_NO_ERROR;
}

/* After validation gave err: true when litgl lights the draw; else
 * *forward says whether the backend draws it. */
static bool draw_route(lgl_context *c, GLenum err, bool *forward)
{
    *forward = false;
    if (err != GL_NO_ERROR) {
        *forward = lgl_api_settle(c, err);
        lgl_arrays_settle(c);
        return false;
    }
    if (lgl_vertex_lit(c) && lgl_generic0_take(c) && c->st.vertex_array.enabled)
        return true;
    lgl_generic0_give_back(c);
    *forward = true;
    lgl_arrays_settle(c); /* the backend draws with the program's arrays */
    atomic_fetch_add(&lgl_statistics.forwarded_draws, 1);
    return false;
}

void lgl_h_glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    lgl_context *c = lgl_cur();
    bool forward;
    /* A negative first is no error in GL 1.x (Mesa agrees) but reads
     * before the arrays: litgl reads nothing there, the backend decides. */
    if (draw_route(c, draw_error(c, mode, count), &forward)) {
        forward = first < 0;
        if (!forward)
            locked_draw_arrays(c, mode, first, count);
    }
    if (forward) {
        lgl_arrays_settle(c);
        c->gl.DrawArrays(mode, first, count);
    }
    lgl_generic0_give_back(c);
}

static GLenum elements_error(lgl_context *c, GLenum mode, GLsizei count, GLenum type)
{
    GLenum err = draw_error(c, mode, count);
    if (err == GL_NO_ERROR && !valid_index_type(type))
        err = GL_INVALID_ENUM;
    return err;
}

void lgl_h_glDrawElements(GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    lgl_context *c = lgl_cur();
    bool forward;
    if (draw_route(c, elements_error(c, mode, count, type), &forward)) {
        if (!lgl_draw_indexed_special(c, mode, count, type, indices, 0))
            locked_draw_elements(c, mode, count, type, indices);
    } else if (forward) {
        c->gl.DrawElements(mode, count, type, indices);
    }
    lgl_generic0_give_back(c);
}

/* The range is a promise about the indices; litgl reads them anyway, so a
 * broken promise costs nothing but time. */
void lgl_h_glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                               const void *indices)
{
    lgl_context *c = lgl_cur();
    bool forward;
    GLenum err = c->st.in_begin ? GL_INVALID_OPERATION : end < start ? GL_INVALID_VALUE : GL_NO_ERROR;
    if (err == GL_NO_ERROR)
        err = elements_error(c, mode, count, type);
    if (draw_route(c, err, &forward)) {
        if (!lgl_draw_indexed_special(c, mode, count, type, indices, 0))
            locked_draw_elements(c, mode, count, type, indices);
    } else if (forward) {
        LGL_FORWARD(c, DrawRangeElements, mode, start, end, count, type, indices);
    }
    lgl_generic0_give_back(c);
}

/* The multi-draws are their draws in order (OpenGL 2.1, 2.8). */
void lgl_h_glMultiDrawArrays(GLenum mode, const GLint *first, const GLsizei *count, GLsizei drawcount)
{
    lgl_context *c = lgl_cur();
    bool forward;
    GLenum err = draw_error(c, mode, drawcount);
    bool negative_first = false;
    for (GLsizei d = 0; err == GL_NO_ERROR && d < drawcount; d++) {
        if (count[d] < 0)
            err = GL_INVALID_VALUE;
        negative_first |= first[d] < 0;
    }
    if (draw_route(c, err, &forward)) {
        forward = negative_first; /* as in glDrawArrays */
        for (GLsizei d = 0; d < drawcount && !forward; d++)
            locked_draw_arrays(c, mode, first[d], count[d]);
    }
    if (forward)
        LGL_FORWARD(c, MultiDrawArrays, mode, first, count, drawcount);
    lgl_generic0_give_back(c);
}

void lgl_h_glMultiDrawElements(GLenum mode, const GLsizei *count, GLenum type, const void *const *indices,
                               GLsizei drawcount)
{
    lgl_context *c = lgl_cur();
    bool forward;
    GLenum err = elements_error(c, mode, drawcount, type);
    for (GLsizei d = 0; err == GL_NO_ERROR && d < drawcount; d++)
        if (count[d] < 0)
            err = GL_INVALID_VALUE;
    if (!draw_route(c, err, &forward)) {
        if (forward)
            LGL_FORWARD(c, MultiDrawElements, mode, count, type, indices, drawcount);
        return;
    }
    for (GLsizei d = 0; d < drawcount; d++)
        if (!lgl_draw_indexed_special(c, mode, count[d], type, indices[d], 0))
            locked_draw_elements(c, mode, count[d], type, indices[d]);
    lgl_generic0_give_back(c);
}

/* With generic attribute 0's array enabled, Mesa takes the position from
 * it (draw_indexed.c): so does a vertex litgl buffers. */
void lgl_h_glArrayElement(GLint i)
{
    lgl_context *c = lgl_cur();
    bool swapped = c->generic0_seen && c->st.in_begin && c->imm.buffering && lgl_generic0_take(c);
    lgl_vertex_array_element(c, i);
    if (swapped)
        lgl_generic0_give_back(c);
}

/* ---- EXT_compiled_vertex_array: the backend judges; litgl only needs to
 * know whether the arrays are locked ---- */

void lgl_h_glLockArraysEXT(GLint first, GLsizei count)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    if (!c->gl.LockArraysEXT)
        return; /* no EXT_compiled_vertex_array underneath: nothing is locked */
    if (first >= 0 && count > 0 && !c->st.array_lock.locked) {
        c->st.array_lock.locked = true;
        c->st.array_lock.first = first;
        c->st.array_lock.count = count;
    }
    c->gl.LockArraysEXT(first, count);
}

void lgl_h_glUnlockArraysEXT(void)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    c->st.array_lock.locked = false;
    if (c->gl.UnlockArraysEXT)
        c->gl.UnlockArraysEXT();
}
