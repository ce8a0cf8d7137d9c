/* Array draws inside a display list: GL dereferences the arrays when the
 * list is compiled, so each element is recorded as the immediate-mode
 * calls it stands for (OpenGL 2.1, 2.8: "as if ArrayElement were called"),
 * reading arrays in buffer objects from litgl's copies.  An element equal
 * to the restart index, with primitive restart on, is recorded as
 * glPrimitiveRestartNV; a base vertex is added to every index.  A draw's
 * records are marked (lgl_dl_rec_draw_mark) for the glBegin/glEnd rule and
 * the current attributes at replay. */
#include <stddef.h>
#include <string.h>

#include "api.h"
#include "forward.h"
#include "record_generic.h"
#include "vertex_internal.h"

/* The backend's restart index for indices of `type` when primitive restart
 * is on (GL 3.1, NV_primitive_restart client state, or the fixed index of
 * GL 4.3); false when it is off or the backend has none.  Asked of the
 * backend, which keeps this state; an error a backend without it gives is
 * litgl's and is dropped, one the program had pending kept. */
static bool restart_index(lgl_context *c, GLenum type, GLuint *index)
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

static void record_element(lgl_context *c, const lgl_generic_set *g, GLint i)
{
    const lgl_state *s = &c->st;
    float v[4];
    if (i < 0)
        return;
    lgl_generic_record(c, g, i, false);
    if (s->normal_array.enabled && lgl_fetch_source_element(c, &s->normal_array, i, 3, true, v))
        lgl_dl_rec_Normal3f(c, v[0], v[1], v[2]);
    if (s->color_array.enabled && lgl_fetch_source_element(c, &s->color_array, i, 4, true, v))
        lgl_dl_rec_Color4f(c, v[0], v[1], v[2], v[3]);
    if (s->secondary_array.enabled && lgl_fetch_source_element(c, &s->secondary_array, i, 3, true, v))
        lgl_dl_rec_SecondaryColor3f(c, v[0], v[1], v[2]);
    if (s->fog_coord_array && lgl_fetch_source_element(c, &s->fog_coord_pointer, i, 1, false, v))
        lgl_dl_rec_FogCoordf(c, v[0]);
    if (s->edge_flag_array && lgl_fetch_source_element(c, &s->edge_flag_pointer, i, 1, false, v))
        lgl_dl_rec_EdgeFlag(c, v[0] != 0.0f);
    for (int u = 0; u < s->limits.max_texture_coords; u++) {
        if (s->texcoord_array[u].enabled && lgl_fetch_source_element(c, &s->texcoord_array[u], i, 4, false, v))
            lgl_dl_rec_MultiTexCoord4f(c, GL_TEXTURE0 + (GLenum)u, v[0], v[1], v[2], v[3]);
    }
    if (lgl_generic_has_zero(g))
        lgl_generic_record(c, g, i, true);
    else if (s->vertex_array.enabled && lgl_fetch_source_element(c, &s->vertex_array, i, 4, false, v))
        lgl_dl_rec_Vertex4f(c, v[0], v[1], v[2], v[3]);
}

void lgl_dl_rec_ArrayElement(lgl_context *c, GLint i)
{
    GLuint restart;
    if (i >= 0 && restart_index(c, GL_UNSIGNED_INT, &restart) && (GLuint)i == restart)
        lgl_dl_rec_PrimitiveRestartNV(c);
    else {
        lgl_generic_set g;
        lgl_generic_begin(c, &g);
        record_element(c, &g, i);
        lgl_generic_end(&g);
    }
}

void lgl_dl_rec_DrawArrays(lgl_context *c, GLenum mode, GLint first, GLsizei count)
{
    if (count < 0 || first < 0) {
        lgl_dl_rec_error(c, GL_INVALID_VALUE); /* raised when the list runs */
        return;
    }
    lgl_generic_set g;
    lgl_generic_begin(c, &g);
    lgl_dl_rec_draw_mark(c, true);
    lgl_dl_rec_Begin(c, mode);
    for (GLsizei k = 0; k < count; k++)
        record_element(c, &g, first + k);
    lgl_dl_rec_End(c);
    lgl_dl_rec_draw_mark(c, false);
    lgl_generic_end(&g);
}

static void record_elements(lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices,
                            GLint basevertex)
{
    if (count < 0) {
        lgl_dl_rec_error(c, GL_INVALID_VALUE);
        return;
    }
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT) {
        lgl_dl_rec_error(c, GL_INVALID_ENUM);
        return;
    }
    /* Indices in an element buffer are read from litgl's copy of it. */
    lgl_buffers_read_begin(c);
    const void *idx = lgl_index_source(c, type, (size_t)count, indices);
    GLuint restart = 0;
    bool restarting = restart_index(c, type, &restart);
    lgl_generic_set g;
    lgl_generic_begin(c, &g);
    lgl_dl_rec_draw_mark(c, true);
    lgl_dl_rec_Begin(c, mode);
    for (GLsizei k = 0; idx && k < count; k++) {
        GLuint i = lgl_index_at(type, idx, (size_t)k);
        if (restarting && i == restart)
            lgl_dl_rec_PrimitiveRestartNV(c);
        else
            record_element(c, &g, (GLint)(i + (GLuint)basevertex));
    }
    lgl_dl_rec_End(c);
    lgl_dl_rec_draw_mark(c, false);
    lgl_generic_end(&g);
    lgl_buffers_read_end(c);
}

void lgl_dl_rec_DrawElements(lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    record_elements(c, mode, count, type, indices, 0);
}

void lgl_dl_rec_DrawElementsBaseVertex(lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices,
                                       GLint basevertex)
{
    record_elements(c, mode, count, type, indices, basevertex);
}

void lgl_dl_rec_DrawRangeElementsBaseVertex(lgl_context *c, GLenum mode, GLuint start, GLuint end, GLsizei count,
                                            GLenum type, const void *indices, GLint basevertex)
{
    (void)start;
    (void)end;
    record_elements(c, mode, count, type, indices, basevertex);
}

void lgl_dl_rec_MultiDrawElementsBaseVertex(lgl_context *c, GLenum mode, const GLsizei *count, GLenum type,
                                            const void *const *indices, GLsizei drawcount, const GLint *basevertex)
{
    for (GLsizei d = 0; d < drawcount; d++)
        record_elements(c, mode, count[d], type, indices[d], basevertex[d]);
}

void lgl_dl_rec_DrawRangeElements(lgl_context *c, GLenum mode, GLuint start, GLuint end, GLsizei count,
                                  GLenum type, const void *indices)
{
    (void)start;
    (void)end;
    record_elements(c, mode, count, type, indices, 0);
}

void lgl_dl_rec_MultiDrawArrays(lgl_context *c, GLenum mode, const GLint *first, const GLsizei *count,
                                GLsizei drawcount)
{
    for (GLsizei d = 0; d < drawcount; d++)
        lgl_dl_rec_DrawArrays(c, mode, first[d], count[d]);
}

void lgl_dl_rec_MultiDrawElements(lgl_context *c, GLenum mode, const GLsizei *count, GLenum type,
                                  const void *const *indices, GLsizei drawcount)
{
    for (GLsizei d = 0; d < drawcount; d++)
        record_elements(c, mode, count[d], type, indices[d], 0);
}

/* glPrimitiveRestartNV: inside litgl's glBegin/glEnd the primitive ends
 * and another of the same mode begins; elsewhere the backend judges (it is
 * in its own glBegin when litgl passes immediate mode through, and gives
 * GL_INVALID_OPERATION outside one). */
void lgl_h_glPrimitiveRestartNV(void)
{
    lgl_context *c = lgl_cur();
    if (!c->bypass && c->st.in_begin && c->imm.buffering) {
        GLenum mode = c->imm.mode;
        lgl_h_glEnd();
        lgl_h_glBegin(mode);
        return;
    }
    LGL_FORWARD(c, PrimitiveRestartNV);
}

/* The IBM multi-mode draws are the glDrawArrays / glDrawElements calls
 * they stand for (each recorded while a list is compiled, as in Mesa);
 * a draw of no vertices is skipped. */
static GLenum mode_at(const GLenum *mode, GLsizei i, GLint stride)
{
    GLenum m;
    memcpy(&m, (const unsigned char *)mode + (ptrdiff_t)i * stride, sizeof m);
    return m;
}

void lgl_h_glMultiModeDrawArraysIBM(const GLenum *mode, const GLint *first, const GLsizei *count, GLsizei primcount,
                                    GLint modestride)
{
    lgl_context *c = lgl_cur();
    if (c->bypass) {
        LGL_FORWARD(c, MultiModeDrawArraysIBM, mode, first, count, primcount, modestride);
        return;
    }
    for (GLsizei i = 0; i < primcount; i++)
        if (count[i] > 0)
            glDrawArrays(mode_at(mode, i, modestride), first[i], count[i]);
}

void lgl_h_glMultiModeDrawElementsIBM(const GLenum *mode, const GLsizei *count, GLenum type,
                                      const void *const *indices, GLsizei primcount, GLint modestride)
{
    lgl_context *c = lgl_cur();
    if (c->bypass) {
        LGL_FORWARD(c, MultiModeDrawElementsIBM, mode, count, type, indices, primcount, modestride);
        return;
    }
    for (GLsizei i = 0; i < primcount; i++)
        if (count[i] > 0)
            glDrawElements(mode_at(mode, i, modestride), count[i], type, indices[i]);
}
