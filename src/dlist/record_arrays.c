/* Array draws inside a display list: GL dereferences the arrays when the
 * list is compiled, so each element is recorded as the immediate-mode
 * calls it stands for (OpenGL 2.1, 2.8: "as if ArrayElement were called"),
 * reading arrays in buffer objects from litgl's copies. */
#include "api.h"
#include "vertex_internal.h"

static void record_element(lgl_context *c, GLint i)
{
    const lgl_state *s = &c->st;
    float v[4];
    if (i < 0)
        return;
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
    if (s->vertex_array.enabled && lgl_fetch_source_element(c, &s->vertex_array, i, 4, false, v))
        lgl_dl_rec_Vertex4f(c, v[0], v[1], v[2], v[3]);
}

void lgl_dl_rec_ArrayElement(lgl_context *c, GLint i) { record_element(c, i); }

void lgl_dl_rec_DrawArrays(lgl_context *c, GLenum mode, GLint first, GLsizei count)
{
    if (count < 0 || first < 0) {
        lgl_dl_rec_error(c, GL_INVALID_VALUE); /* raised when the list runs */
        return;
    }
    lgl_dl_rec_Begin(c, mode);
    for (GLsizei k = 0; k < count; k++)
        record_element(c, first + k);
    lgl_dl_rec_End(c);
}

static void record_elements(lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices)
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
    lgl_dl_rec_Begin(c, mode);
    if (idx)
        for (GLsizei k = 0; k < count; k++)
            record_element(c, (GLint)lgl_index_at(type, idx, (size_t)k));
    lgl_dl_rec_End(c);
    lgl_buffers_read_end(c);
}

void lgl_dl_rec_DrawElements(lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    record_elements(c, mode, count, type, indices);
}

void lgl_dl_rec_DrawRangeElements(lgl_context *c, GLenum mode, GLuint start, GLuint end, GLsizei count,
                                  GLenum type, const void *indices)
{
    (void)start;
    (void)end;
    record_elements(c, mode, count, type, indices);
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
        record_elements(c, mode, count[d], type, indices[d]);
}
