/* The lit draw: gather, light through the plan, emit. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "backend.h"
#include "context.h"
#include "vertex_internal.h"

/* The soa scratch holds one chunk of vertices at a time, so a lit range of
 * any length needs only a bounded staging area. */
enum { SOA_COMPONENTS = 11, CHUNK = LGL_SOA_FLOATS / SOA_COMPONENTS };

bool lgl_vertex_lit(const lgl_context *c)
{
    return !c->bypass && c->st.lighting && !c->st.vertex_program && c->st.glsl_program == 0;
}

void lgl_scratch_free(lgl_scratch *sc)
{
    free(sc->soa);
    free(sc->front);
    free(sc->front_sec);
    free(sc->back);
    free(sc->back_sec);
    memset(sc, 0, sizeof *sc);
}

static bool grow(float **p, size_t n)
{
    float *q = realloc(*p, n * sizeof(float));
    if (!q)
        return false;
    *p = q;
    return true;
}

static bool scratch_reserve(lgl_scratch *sc, size_t n)
{
    if (n <= sc->cap)
        return true;
    size_t cap = sc->cap ? sc->cap : 256;
    while (cap < n)
        cap *= 2;
    if ((!sc->soa && !grow(&sc->soa, (size_t)CHUNK * SOA_COMPONENTS)) || !grow(&sc->front, cap * 4) || !grow(&sc->front_sec, cap * 4) ||
        !grow(&sc->back, cap * 4) || !grow(&sc->back_sec, cap * 4))
        return false;
    sc->cap = cap;
    return true;
}

/* The plan follows the state: lgl_plan_update compares what it was built
 * from with the state and recomputes what changed (the one place a plan is
 * invalidated; no setter marks anything). */
static const lgl_plan *current_plan(lgl_context *c)
{
    lgl_state *s = &c->st;
    s->env.color_material = s->color_material;
    s->env.phong = c->phong; /* a litgl control, not GL state */
    memcpy(s->env.modelview, lgl_state_modelview(s), sizeof s->env.modelview);
    lgl_plan_update(&c->plan, &s->env, c->precision);
    return &c->plan;
}

bool lgl_scratch_outputs(lgl_context *c, size_t n, lgl_lit_batch *out)
{
    if (!scratch_reserve(&c->scratch, n)) {
        lgl_state_error(&c->st, GL_OUT_OF_MEMORY);
        return false;
    }
    const lgl_plan *p = current_plan(c);
    out->front = c->scratch.front;
    out->front_secondary = p->produces_secondary ? c->scratch.front_sec : NULL;
    out->back = p->produces_back ? c->scratch.back : NULL;
    out->back_secondary = p->produces_back && p->produces_secondary ? c->scratch.back_sec : NULL;
    return true;
}

void lgl_light_range(lgl_context *c, const lgl_lit_source *src, size_t first, size_t count,
                     const lgl_lit_batch *out)
{
    /* CHUNK * SOA_COMPONENTS, see lgl_scratch_outputs */
    current_plan(c);
    lgl_light_range_soa(c, src, first, count, out, c->scratch.soa);
}

/* The stride in floats (3 or 4) of a GL_FLOAT array of size 3 or 4 that
 * the kernel can read as it is (lgl_vertex_batch's packed input): 12 or
 * 16 bytes apart, float-aligned; 0 for any other. */
static int packed_stride(const lgl_client_array *a)
{
    if (a->type != GL_FLOAT || a->bgra || (a->size != 3 && a->size != 4) || ((uintptr_t)a->ptr & 3u))
        return 0;
    int stride = a->stride ? a->stride : a->size * 4;
    return stride == 12 || stride == 16 ? stride / 4 : 0;
}

void lgl_light_range_soa(lgl_context *c, const lgl_lit_source *src, size_t first, size_t count,
                         const lgl_lit_batch *out, float *soa)
{
    const lgl_plan *plan = &c->plan; /* current: read-only here, for a second thread too */
    const lgl_state *s = &c->st;
    float *pos[4] = {soa, soa + CHUNK, soa + 2 * CHUNK, soa + 3 * CHUNK};
    float *nrm[3] = {soa + 4 * CHUNK, soa + 5 * CHUNK, soa + 6 * CHUNK};
    float *col[4] = {soa + 7 * CHUNK, soa + 8 * CHUNK, soa + 9 * CHUNK, soa + 10 * CHUNK};
    static const float pos_default[4] = {0, 0, 0, 1};
    bool need_color = s->color_material;
    /* The kernel reads a packed position's w when its stride is 4 floats,
     * so positions go packed only tightly packed (size 3 or 4); normals
     * (size 3) 12 or 16 bytes apart. */
    int pos_stride = packed_stride(src->vertex) == src->vertex->size ? src->vertex->size : 0;
    bool normals = src->normal && src->normal->enabled;
    int nrm_stride = normals && src->normal->size == 3 ? packed_stride(src->normal) : 0;
    for (size_t done = 0; done < count; done += CHUNK) {
        size_t n = count - done < CHUNK ? count - done : CHUNK;
        size_t at = first + done;
        lgl_vertex_batch in = {.count = n, .x = pos[0], .y = pos[1], .z = pos[2], .w = pos[3],
                               .nx = nrm[0], .ny = nrm[1], .nz = nrm[2]};
        if (pos_stride) {
            in.xyz = (const float *)src->vertex->ptr + at * (size_t)pos_stride;
            in.xyz_stride = pos_stride;
        } else {
            lgl_gather(src->vertex, at, n, 4, pos_default, false, pos);
        }
        if (nrm_stride) {
            in.nxyz = (const float *)src->normal->ptr + at * (size_t)nrm_stride;
            in.nxyz_stride = nrm_stride;
        } else if (normals)
            lgl_gather(src->normal, at, n, 3, pos_default, true, nrm);
        else
            lgl_fill(n, 3, s->normal, nrm);
        if (need_color) {
            if (src->color && src->color->enabled)
                lgl_gather(src->color, at, n, 4, pos_default, true, col);
            else
                lgl_fill(n, 4, s->color, col);
        }
        if (need_color) {
            in.r = col[0];
            in.g = col[1];
            in.b = col[2];
            in.a = col[3];
        }
        lgl_lit_batch o = {
            .front = out->front + 4 * done,
            .front_secondary = out->front_secondary ? out->front_secondary + 4 * done : NULL,
            .back = out->back ? out->back + 4 * done : NULL,
            .back_secondary = out->back_secondary ? out->back_secondary + 4 * done : NULL,
        };
        lgl_light_batch(plan, &in, &o);
    }
    atomic_fetch_add(&lgl_statistics.lit_vertices, count);
}

/* Where litgl reads the program's arrays for vertices [0, count); false
 * when some enabled one cannot be read there. */
static bool program_source(lgl_context *c, size_t count, lgl_client_array arrays[3], lgl_lit_source *src)
{
    const lgl_state *s = &c->st;
    const lgl_client_array *given[3] = {&s->vertex_array, &s->normal_array, &s->color_array};
    for (int k = 0; k < 3; k++) {
        arrays[k] = *given[k];
        if (given[k]->enabled && !lgl_array_source(c, given[k], count, &arrays[k]))
            return false;
    }
    *src = (lgl_lit_source){.vertex = &arrays[0], .normal = &arrays[1], .color = &arrays[2]};
    return true;
}

/* An array indexed from vertex `first` seen as one indexed from 0; GL reads
 * it only at indices >= first. */
static const float *rebase(const float *p, size_t first)
{
    return p ? (const float *)((uintptr_t)p - first * 4 * sizeof(float)) : NULL;
}

/* Light vertices [first, first + count) and emit e, whole or (npieces >= 2,
 * one-sided lighting) in overlapped pieces. */
static void draw_range(lgl_context *c, lgl_emit_call *e, const lgl_lit_source *src, size_t first, size_t count,
                       const lgl_piece *pieces, size_t npieces)
{
    lgl_lit_batch out;
    if (!lgl_scratch_outputs(c, count, &out))
        return;
    e->front = rebase(out.front, first);
    e->front_sec = rebase(out.front_secondary, first);
    e->back = rebase(out.back, first);
    e->back_sec = rebase(out.back_secondary, first);
    /* unculled two-sided polygons may be drawn in two culled passes (emit.c),
     * which pieces would interleave: drawn whole */
    bool two_pass = out.back && e->mode >= GL_TRIANGLES && !c->st.cull_face;
    bool overlap = npieces >= 2 && !two_pass;
    if (!overlap || !lgl_draw_overlapped(c, e, src, first, &out, pieces, npieces)) {
        /* the plan is current (lgl_scratch_outputs): not compared again */
        lgl_light_range_soa(c, src, first, count, &out, c->scratch.soa);
        lgl_vertex_emit(c, e);
    }
    atomic_fetch_add(&lgl_statistics.lit_draws, 1);
}

/* What litgl cannot read, the backend draws as it would without litgl. */
static void unlit(lgl_context *c, const lgl_emit_call *e)
{
    atomic_fetch_add(&lgl_statistics.forwarded_draws, 1);
    lgl_arrays_settle(c);
    if (e->elements)
        c->gl.DrawElements(e->mode, e->count, e->type, e->indices);
    else
        c->gl.DrawArrays(e->mode, e->first, e->count);
}

void lgl_vertex_draw_arrays(lgl_context *c, GLenum mode, GLint first, GLsizei count)
{
    if (count == 0)
        return;
    lgl_emit_call e = {.mode = mode, .first = first, .count = count};
    lgl_client_array arrays[3];
    lgl_lit_source src;
    if (!program_source(c, (size_t)first + (size_t)count, arrays, &src)) {
        unlit(c, &e);
        return;
    }
    lgl_piece pieces[LGL_MAX_PIECES];
    size_t size = lgl_overlap_piece_size(mode, (size_t)count), npieces = 0;
    if (size && ((size_t)count + size - 1) / size > LGL_MAX_PIECES)
        size = 0;
    for (size_t at = 0; size && at < (size_t)count && npieces < LGL_MAX_PIECES; at += size, npieces++) {
        size_t n = (size_t)count - at < size ? (size_t)count - at : size;
        pieces[npieces] = (lgl_piece){.at = at, .count = n, .lo = (size_t)first + at, .hi = (size_t)first + at + n - 1};
    }
    draw_range(c, &e, &src, (size_t)first, (size_t)count, pieces, npieces);
}

void lgl_vertex_draw_elements(lgl_context *c, GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    lgl_emit_call e = {.mode = mode, .elements = true, .count = count, .type = type, .indices = indices};
    const void *idx = lgl_index_source(c, type, (size_t)count, indices);
    if (count == 0 || (!indices && !c->st.buffer_binding.element))
        return;
    if (!idx) {
        unlit(c, &e);
        return;
    }
    /* the range of each piece (a whole draw is one), and of them all */
    lgl_piece pieces[LGL_MAX_PIECES];
    size_t size = lgl_overlap_piece_size(mode, (size_t)count), npieces = 0;
    if (!size || ((size_t)count + size - 1) / size > LGL_MAX_PIECES)
        size = (size_t)count;
    size_t index_size = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
    unsigned lo = UINT32_MAX, hi = 0;
    for (size_t at = 0; at < (size_t)count && npieces < LGL_MAX_PIECES; at += size, npieces++) {
        size_t n = (size_t)count - at < size ? (size_t)count - at : size;
        unsigned l, h;
        lgl_index_range(type, (const unsigned char *)idx + at * index_size, n, &l, &h);
        pieces[npieces] = (lgl_piece){.at = at, .count = n, .lo = l, .hi = h};
        lo = l < lo ? l : lo;
        hi = h > hi ? h : hi;
    }
    if (lgl_sparse_range((size_t)count, lo, hi) && lgl_sparse_draw(c, mode, (size_t)count, type, idx, hi))
        return;
    e.ranged = true;
    e.start = lo;
    e.end = hi;
    lgl_client_array arrays[3];
    lgl_lit_source src;
    if (program_source(c, (size_t)hi + 1, arrays, &src))
        draw_range(c, &e, &src, lo, (size_t)hi - lo + 1, pieces, npieces);
    else
        unlit(c, &e);
}
