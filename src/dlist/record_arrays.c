/* Array draws inside a display list: GL dereferences the arrays when the
 * list is compiled, so each element is recorded as the immediate-mode
 * calls it stands for (OpenGL 2.1, 2.8: "as if ArrayElement were called"),
 * reading arrays in buffer objects from litgl's copies, with the type
 * quirks of Mesa's glArrayElement (lgl_fetch_array_element).  An element equal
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

static void record_element(lgl_context *c, const lgl_generic_set *g, GLint i)
{
    const lgl_state *s = &c->st;
    float v[4];
    if (i < 0)
        return;
    lgl_generic_record(c, g, i, false);
    if (s->normal_array.enabled && lgl_fetch_array_element(c, &s->normal_array, i, 3, true, v))
        lgl_dl_rec_Normal3f(c, v[0], v[1], v[2]);
    if (s->color_array.enabled && lgl_fetch_array_element(c, &s->color_array, i, 4, true, v))
        lgl_dl_rec_Color4f(c, v[0], v[1], v[2], v[3]);
    if (s->secondary_array.enabled && lgl_fetch_array_element(c, &s->secondary_array, i, 3, true, v))
        lgl_dl_rec_SecondaryColor3f(c, v[0], v[1], v[2]);
    if (s->fog_coord_array && lgl_fetch_array_element(c, &s->fog_coord_pointer, i, 1, false, v))
        lgl_dl_rec_FogCoordf(c, v[0]);
    if (s->edge_flag_array && lgl_fetch_array_element(c, &s->edge_flag_pointer, i, 1, false, v))
        lgl_dl_rec_EdgeFlag(c, v[0] != 0.0f);
    for (int u = 0; u < s->limits.max_texture_coords; u++) {
        if (s->texcoord_array[u].enabled && lgl_fetch_array_element(c, &s->texcoord_array[u], i, 4, false, v))
            lgl_dl_rec_MultiTexCoord4f(c, GL_TEXTURE0 + (GLenum)u, v[0], v[1], v[2], v[3]);
    }
    if (lgl_generic_has_zero(g))
        lgl_generic_record(c, g, i, true);
    else if (s->vertex_array.enabled && lgl_fetch_array_element(c, &s->vertex_array, i, 4, false, v))
        lgl_dl_rec_Vertex4f(c, v[0], v[1], v[2], v[3]);
}

void lgl_dl_rec_ArrayElement(lgl_context *c, GLint i)
{
    GLuint restart;
    if (i >= 0 && lgl_restart_index(c, GL_UNSIGNED_INT, &restart) && (GLuint)i == restart)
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
    /* Errors are raised when the list runs (as Mesa's lists). */
    if (!lgl_valid_mode(mode)) {
        lgl_dl_rec_error(c, GL_INVALID_ENUM);
        return;
    }
    if (count < 0 || first < 0) {
        lgl_dl_rec_error(c, GL_INVALID_VALUE);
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

/* Mesa's lists judge the mode, then the index type, then the count; a bad
 * type is GL_INVALID_VALUE there except in glDrawRangeElements (measured). */
static void record_elements_as(lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices,
                               GLint basevertex, GLenum bad_type)
{
    GLenum err = !lgl_valid_mode(mode) ? GL_INVALID_ENUM
                 : type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT ? bad_type
                 : count < 0 ? GL_INVALID_VALUE : GL_NO_ERROR;
    if (err != GL_NO_ERROR) {
        lgl_dl_rec_error(c, err);
        return;
    }
    /* Indices in an element buffer are read from litgl's copy of it. */
    lgl_buffers_read_begin(c);
    const void *idx = lgl_index_source(c, type, (size_t)count, indices);
    GLuint restart = 0;
    bool restarting = lgl_restart_index(c, type, &restart);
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

static void record_elements(lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices,
                            GLint basevertex)
{
    record_elements_as(c, mode, count, type, indices, basevertex, GL_INVALID_VALUE);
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
        if (count[d] > 0) /* Mesa's lists skip the others unjudged */
            record_elements(c, mode, count[d], type, indices[d], basevertex[d]);
}

void lgl_dl_rec_DrawRangeElements(lgl_context *c, GLenum mode, GLuint start, GLuint end, GLsizei count,
                                  GLenum type, const void *indices)
{
    (void)start;
    (void)end;
    record_elements_as(c, mode, count, type, indices, 0, GL_INVALID_ENUM);
}

void lgl_dl_rec_MultiDrawArrays(lgl_context *c, GLenum mode, const GLint *first, const GLsizei *count,
                                GLsizei drawcount)
{
    /* Mesa's lists judge the mode and every count first, then record
     * the draws of some vertices only (measured). */
    GLenum err = lgl_valid_mode(mode) ? GL_NO_ERROR : GL_INVALID_ENUM;
    for (GLsizei d = 0; err == GL_NO_ERROR && d < drawcount; d++)
        if (count[d] < 0)
            err = GL_INVALID_VALUE;
    if (err != GL_NO_ERROR) {
        lgl_dl_rec_error(c, err);
        return;
    }
    for (GLsizei d = 0; d < drawcount; d++)
        if (count[d] > 0)
            lgl_dl_rec_DrawArrays(c, mode, first[d], count[d]);
}

void lgl_dl_rec_MultiDrawElements(lgl_context *c, GLenum mode, const GLsizei *count, GLenum type,
                                  const void *const *indices, GLsizei drawcount)
{
    for (GLsizei d = 0; d < drawcount; d++)
        if (count[d] > 0) /* Mesa's lists skip the others unjudged */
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
