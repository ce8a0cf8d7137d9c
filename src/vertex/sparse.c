/* A lit glDrawElements whose indices span far more vertices than they
 * reference ({0, 1, 5000}, or one index of 0xffffffff).  Lighting the
 * whole [min, max] range would read memory the program never pointed GL
 * at and ask for scratch for every vertex in between; instead each index
 * is expanded into a vertex of its own, as glArrayElement would give it,
 * and the expanded vertices go to the backend as one glDrawArrays through
 * the immediate-mode emitter.  The same vertices in the same order: the
 * backend rasterizes the same primitives.
 *
 * An element is read where llvmpipe reads it: the byte offset index *
 * stride wraps at 2^32, and an element that would cross 2^32 reads as
 * zeros (so 0xffffffff on a tightly packed float array is the vertex
 * (0, 0, 0, 1), as Mesa draws it, and no address past 4 GiB is touched). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "backend.h"
#include "context.h"
#include "vertex_internal.h"

/* Sparse: the range holds more than RATIO vertices per index, and is
 * larger than a range any dense draw would light anyway. */
enum { SPARSE_MIN_RANGE = 4096, SPARSE_RATIO = 4 };

bool lgl_sparse_range(size_t count, unsigned lo, unsigned hi)
{
    size_t range = (size_t)hi - lo + 1;
    return range > SPARSE_MIN_RANGE && range / SPARSE_RATIO > count;
}

static void read_element(const lgl_client_array *a, unsigned i, int n, bool normalized, float out[4])
{
    lgl_client_array at = *a;
    at.type = a->type ? a->type : GL_FLOAT;
    size_t elem = lgl_element_size(&at);
    size_t stride = a->stride ? (size_t)a->stride : elem;
    uint32_t off = (uint32_t)((uint64_t)i * stride);
    /* a negative stride (Mesa alone crashes drawing it) reads as zeros */
    if ((uint64_t)off + elem > UINT32_MAX || a->stride < 0) {
        static const float defaults[4] = {0, 0, 0, 1};
        memcpy(out, defaults, sizeof defaults);
        for (int k = 0; k < n && k < a->size; k++)
            out[k] = 0;
        return;
    }
    at.ptr = (const unsigned char *)a->ptr + off;
    lgl_fetch_element(&at, 0, n, normalized, out);
}

/* The arrays of the expanded vertices, in lgl_immediate's layout. */
static bool expanded_alloc(lgl_immediate *im, const lgl_state *s, size_t n)
{
    memset(im, 0, sizeof *im);
    im->pos = malloc(n * 4 * sizeof(float));
    im->nrm = malloc(n * 3 * sizeof(float));
    im->col = malloc(n * 4 * sizeof(float));
    im->tex = malloc(n * 4 * sizeof(float));
    bool ok = im->pos && im->nrm && im->col && im->tex;
    for (int u = 1; u < s->limits.max_texture_coords && u < LGL_MAX_TEXTURE_UNITS; u++)
        if (s->texcoord_array[u].enabled) {
            im->varied |= 1u << u;
            ok = ok && (im->texn[u] = malloc(n * 4 * sizeof(float)));
        }
    if (s->fog_coord_array) {
        im->varied |= LGL_VARIED_FOG;
        ok = ok && (im->fog = malloc(n * sizeof(float)));
    }
    if (s->edge_flag_array) {
        im->varied |= LGL_VARIED_EDGE;
        ok = ok && (im->edge = malloc(n * sizeof(GLboolean)));
    }
    return ok;
}

static void expanded_free(lgl_immediate *im)
{
    free(im->pos);
    free(im->nrm);
    free(im->col);
    free(im->tex);
    lgl_imm_attribs_free(im);
}

/* An enabled array (or NULL) where litgl reads it for indices <= hi. */
static const lgl_client_array *source(lgl_context *c, const lgl_client_array *a, bool enabled, unsigned hi,
                                      lgl_client_array *out, bool *ok)
{
    if (!enabled)
        return NULL;
    *ok = *ok && lgl_array_source(c, a, (size_t)hi + 1, out);
    return out;
}

/* Vertex k of the expansion: element `i` of every enabled array, the
 * current value for the others. */
typedef struct sources {
    const lgl_client_array *vertex, *normal, *color, *tex[LGL_MAX_TEXTURE_UNITS], *fog, *edge;
} sources;

static void expand_vertex(const lgl_state *s, const sources *a, lgl_immediate *im, size_t k, unsigned i)
{
    float v[4];
    read_element(a->vertex, i, 4, false, im->pos + 4 * k);
    if (a->normal)
        read_element(a->normal, i, 3, true, v);
    memcpy(im->nrm + 3 * k, a->normal ? v : s->normal, 3 * sizeof(float));
    if (a->color)
        read_element(a->color, i, 4, true, im->col + 4 * k);
    else
        memcpy(im->col + 4 * k, s->color, 4 * sizeof(float));
    if (a->tex[0])
        read_element(a->tex[0], i, 4, false, im->tex + 4 * k);
    else
        memcpy(im->tex + 4 * k, s->texcoord[0], 4 * sizeof(float));
    for (int u = 1; u < LGL_MAX_TEXTURE_UNITS; u++)
        if (im->varied & (1u << u))
            read_element(a->tex[u], i, 4, false, im->texn[u] + 4 * k);
    if (a->fog) {
        read_element(a->fog, i, 1, false, v);
        im->fog[k] = v[0];
    }
    if (a->edge) {
        read_element(a->edge, i, 1, false, v);
        im->edge[k] = v[0] != 0.0f;
    }
}

static bool gather_sources(lgl_context *c, unsigned hi, lgl_client_array arrays[], sources *a)
{
    const lgl_state *s = &c->st;
    bool ok = true;
    memset(a, 0, sizeof *a);
    a->vertex = source(c, &s->vertex_array, true, hi, &arrays[0], &ok);
    a->normal = source(c, &s->normal_array, s->normal_array.enabled, hi, &arrays[1], &ok);
    a->color = source(c, &s->color_array, s->color_array.enabled, hi, &arrays[2], &ok);
    a->fog = source(c, &s->fog_coord_pointer, s->fog_coord_array, hi, &arrays[3], &ok);
    a->edge = source(c, &s->edge_flag_pointer, s->edge_flag_array, hi, &arrays[4], &ok);
    for (int u = 0; u < s->limits.max_texture_coords && u < LGL_MAX_TEXTURE_UNITS; u++)
        a->tex[u] = source(c, &s->texcoord_array[u], s->texcoord_array[u].enabled, hi, &arrays[5 + u], &ok);
    return ok;
}

bool lgl_sparse_draw(lgl_context *c, GLenum mode, size_t count, GLenum type, const void *indices, unsigned hi)
{
    lgl_client_array arrays[5 + LGL_MAX_TEXTURE_UNITS];
    sources a;
    if (!c->st.vertex_array.enabled || !gather_sources(c, hi, arrays, &a))
        return false;
    lgl_immediate im;
    if (!expanded_alloc(&im, &c->st, count)) {
        expanded_free(&im);
        lgl_state_error(&c->st, GL_OUT_OF_MEMORY);
        return true;
    }
    for (size_t k = 0; k < count; k++)
        expand_vertex(&c->st, &a, &im, k, lgl_index_at(type, indices, k));
    lgl_lit_batch out;
    if (lgl_scratch_outputs(c, count, &out)) {
        lgl_client_array pos = {.enabled = true, .size = 4, .type = GL_FLOAT, .ptr = im.pos};
        lgl_client_array nrm = {.enabled = true, .size = 3, .type = GL_FLOAT, .ptr = im.nrm};
        lgl_client_array col = {.enabled = true, .size = 4, .type = GL_FLOAT, .ptr = im.col};
        lgl_lit_source src = {.vertex = &pos, .normal = &nrm, .color = &col};
        lgl_light_range(c, &src, 0, count, &out);
        lgl_emit_call e = {.mode = mode, .count = (GLsizei)count, .imm = &im, .front = out.front,
                           .front_sec = out.front_secondary, .back = out.back, .back_sec = out.back_secondary};
        lgl_emit_lit(c, &e);
        atomic_fetch_add(&lgl_statistics.lit_draws, 1);
    }
    expanded_free(&im);
    return true;
}
