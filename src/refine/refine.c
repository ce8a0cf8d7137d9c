/* Refinement of a draw's edges: every edge halved, breadth first, where the
 * lit colour at its midpoint departs from the mean of its ends by more
 * than the tolerance, down to the screen-space floor and the per-edge cap,
 * within the budget.  The interiors follow in fill.c. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "refine_internal.h"

enum { SOA_CHUNK = 1024 };

bool refine_grow(void **p, size_t *cap, size_t need, size_t size)
{
    if (need <= *cap)
        return true;
    size_t n = *cap ? *cap : 64;
    while (n < need)
        n *= 2;
    void *q = realloc(*p, n * size);
    if (!q)
        return false;
    *p = q;
    *cap = n;
    return true;
}

bool lgl_refine_reserve(lgl_refine_mesh *m, size_t n)
{
    if (n <= m->cap)
        return true;
    size_t cap = m->cap ? m->cap : 256;
    while (cap < n)
        cap *= 2;
    for (int k = 0; k < m->nchannels; k++) {
        float *q = realloc(m->data[k], cap * (size_t)m->width[k] * sizeof(float));
        if (!q)
            return false;
        m->data[k] = q;
    }
    for (int k = 0; k < 4; k++) {
        float *q = realloc(m->lit[k], cap * 4 * sizeof(float));
        if (!q)
            return false;
        m->lit[k] = q;
    }
    m->cap = cap;
    return true;
}

void lgl_refine_mesh_free(lgl_refine_mesh *m)
{
    for (int k = 0; k < LGL_REFINE_MAX_CHANNELS; k++)
        free(m->data[k]);
    for (int k = 0; k < 4; k++)
        free(m->lit[k]);
    free(m->kept.v);
    free(m->pieces.v);
    free(m->parents.v);
    memset(m, 0, sizeof *m);
}

void lgl_refine_mesh_free_data(lgl_refine_mesh *m)
{
    for (int k = 0; k < LGL_REFINE_MAX_CHANNELS; k++) {
        free(m->data[k]);
        m->data[k] = NULL;
    }
    for (int k = 0; k < 4; k++) {
        free(m->lit[k]);
        m->lit[k] = NULL;
    }
    m->cap = 0;
    m->nverts = 0;
}

void lgl_refine_work_free(lgl_refine_work *w)
{
    if (!w)
        return;
    free(w->keys);
    free(w->slot_edge);
    free(w->edges);
    free(w->tri_edge);
    free(w->pts);
    free(w->sorted);
    free(w->seg);
    free(w->next);
    free(w->win);
    free(w->level);
    free(w->split);
    free(w->visible);
    free(w->soa);
    free(w->cand);
    free(w->inner);
    lgl_refine_mesh_free(&w->stage);
    free(w->own_plan);
    free(w);
}

/* out = the weighted sum of the nc rows s, wd floats each, corner 0 first
 * (one fixed order of operations, so equal inputs give equal vertices bit
 * for bit); inlined with the lit channels' constant widths */
static inline void blend(float *restrict out, const float *s0, const float *s1, const float *s2, const float *wt,
                         int nc, size_t wd)
{
    if (nc == 2) {
        for (size_t j = 0; j < wd; j++)
            out[j] = wt[0] * s0[j] + wt[1] * s1[j];
    } else {
        for (size_t j = 0; j < wd; j++)
            out[j] = wt[0] * s0[j] + wt[1] * s1[j] + wt[2] * s2[j];
    }
}

static inline void blend_channel(lgl_refine_mesh *dst, size_t at, const lgl_refine_mesh *src, const size_t *corners,
                                 const float *weights, int nc, int k, size_t wd)
{
    const float *d = src->data[k];
    blend(dst->data[k] + at * wd, d + corners[0] * wd, d + corners[1] * wd, nc == 3 ? d + corners[2] * wd : NULL,
          weights, nc, wd);
}

static void interpolate(lgl_refine_mesh *dst, size_t at, const lgl_refine_mesh *src, const size_t *corners,
                        const float *weights, int nc, int nchannels)
{
    /* position, normal and colour at their widths (refine.h), as
     * constants: the samples' staging was a sixth of the refinement's
     * instructions on the teapots with the widths read per channel */
    if (src->width[0] == 4 && src->width[1] == 3 && src->width[2] == 4) {
        blend_channel(dst, at, src, corners, weights, nc, 0, 4);
        blend_channel(dst, at, src, corners, weights, nc, 1, 3);
        blend_channel(dst, at, src, corners, weights, nc, 2, 4);
    } else {
        for (int k = 0; k < 3 && k < nchannels; k++)
            blend_channel(dst, at, src, corners, weights, nc, k, (size_t)src->width[k]);
    }
    for (int k = 3; k < nchannels; k++)
        blend_channel(dst, at, src, corners, weights, nc, k, (size_t)src->width[k]);
    /* the normal: the direction interpolated and renormalized, scaled to
     * the interpolated length */
    float len = 0;
    for (int i = 0; i < nc; i++) {
        const float *n = src->data[LGL_REFINE_NRM] + corners[i] * 3;
        len += weights[i] * sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    }
    float *d = dst->data[LGL_REFINE_NRM] + at * 3;
    float dl = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (dl > 0 && isfinite(dl) && isfinite(len)) {
        float s = len / dl;
        for (int j = 0; j < 3; j++)
            d[j] *= s;
    }
}

void lgl_refine_interpolate(lgl_refine_mesh *dst, size_t at, const lgl_refine_mesh *src, const size_t *corners,
                            const float *weights, int nc)
{
    interpolate(dst, at, src, corners, weights, nc, src->nchannels);
}

void refine_interpolate_rest(lgl_refine_mesh *m, size_t at, const size_t *corners, const float *weights, int nc)
{
    for (int k = 3; k < m->nchannels; k++)
        blend_channel(m, at, m, corners, weights, nc, k, (size_t)m->width[k]);
}

void lgl_refine_interpolate_lit(lgl_refine_mesh *dst, size_t at, const lgl_refine_mesh *src, const size_t *corners,
                                const float *weights, int nc)
{
    interpolate(dst, at, src, corners, weights, nc, 3);
    if (src->material_channel) /* lighting reads it too */
        blend_channel(dst, at, src, corners, weights, nc, src->material_channel, LGL_REFINE_MATERIAL_WIDTH);
}

void lgl_refine_material_pack(const lgl_material_params m[2], float *out)
{
    for (int f = 0; f < 2; f++) {
        const double *part[4] = {m[f].emission, m[f].ambient, m[f].diffuse, m[f].specular};
        for (int k = 0; k < 4; k++)
            for (int j = 0; j < 4; j++)
                *out++ = (float)part[k][j];
        *out++ = (float)m[f].shininess;
    }
}

static void material_unpack(const float *in, lgl_material_params m[2])
{
    for (int f = 0; f < 2; f++) {
        double *part[4] = {m[f].emission, m[f].ambient, m[f].diffuse, m[f].specular};
        for (int k = 0; k < 4; k++)
            for (int j = 0; j < 4; j++)
                part[k][j] = *in++;
        m[f].shininess = *in++;
    }
}

bool refine_append(lgl_refine_mesh *dst, const lgl_refine_mesh *src, size_t s)
{
    if (!lgl_refine_reserve(dst, dst->nverts + 1))
        return false;
    size_t at = dst->nverts++;
    for (int k = 0; k < src->nchannels; k++)
        memcpy(dst->data[k] + at * (size_t)src->width[k], src->data[k] + s * (size_t)src->width[k],
               (size_t)src->width[k] * sizeof(float));
    for (int k = 0; k < 4; k++)
        if (src->has_lit[k])
            memcpy(dst->lit[k] + 4 * at, src->lit[k] + 4 * s, 4 * sizeof(float));
    return true;
}

bool refine_push_triangle(lgl_refine_tris *l, unsigned a, unsigned b, unsigned c)
{
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 1024;
        unsigned *v = realloc(l->v, 3 * cap * sizeof *v);
        if (!v)
            return false;
        l->v = v;
        l->cap = cap;
    }
    unsigned *t = l->v + 3 * l->n++;
    t[0] = a;
    t[1] = b;
    t[2] = c;
    return true;
}

static void light_through(lgl_refine_work *w, const lgl_plan *plan, lgl_refine_mesh *m, size_t from, size_t n);

/* Vertices with a material of their own (material_channel): each run of
 * vertices with the same material lit through the plan brought up to date
 * with it (lgl_plan_update: the light x material products again). */
static void light_own_materials(lgl_refine_work *w, const lgl_plan *plan, lgl_refine_mesh *m, size_t from, size_t n)
{
    if (!w->own_plan && !(w->own_plan = malloc(sizeof *w->own_plan))) {
        light_through(w, plan, m, from, n); /* no memory: the draw's material */
        return;
    }
    *w->own_plan = *plan;
    lgl_env env = plan->env;
    const float *mat = m->data[m->material_channel];
    for (size_t i = 0, j; i < n; i = j) {
        const float *own = mat + (from + i) * LGL_REFINE_MATERIAL_WIDTH;
        for (j = i + 1; j < n && memcmp(mat + (from + j) * LGL_REFINE_MATERIAL_WIDTH, own,
                                        LGL_REFINE_MATERIAL_WIDTH * sizeof(float)) == 0;
             j++)
            ;
        material_unpack(own, env.material);
        lgl_plan_update(w->own_plan, &env, plan->precision);
        light_through(w, w->own_plan, m, from + i, j - i);
    }
}

void refine_light(lgl_refine_work *w, const lgl_plan *plan, lgl_refine_mesh *m, size_t from, size_t n)
{
    if (m->material_channel)
        light_own_materials(w, plan, m, from, n);
    else
        light_through(w, plan, m, from, n);
}

static void light_through(lgl_refine_work *w, const lgl_plan *plan, lgl_refine_mesh *m, size_t from, size_t n)
{
    float *s = w->soa;
    for (size_t done = 0; done < n; done += SOA_CHUNK) {
        size_t cnt = n - done < SOA_CHUNK ? n - done : SOA_CHUNK;
        const float *pos = m->data[LGL_REFINE_POS] + 4 * (from + done);
        const float *nrm = m->data[LGL_REFINE_NRM] + 3 * (from + done);
        const float *col = m->data[LGL_REFINE_COL] + 4 * (from + done);
        for (size_t i = 0; i < cnt; i++) {
            for (int j = 0; j < 4; j++) {
                s[j * SOA_CHUNK + i] = pos[4 * i + (size_t)j];
                s[(7 + j) * SOA_CHUNK + i] = col[4 * i + (size_t)j];
            }
            for (int j = 0; j < 3; j++)
                s[(4 + j) * SOA_CHUNK + i] = nrm[3 * i + (size_t)j];
        }
        lgl_vertex_batch in = {.count = cnt, .x = s, .y = s + SOA_CHUNK, .z = s + 2 * SOA_CHUNK,
                               .w = s + 3 * SOA_CHUNK, .nx = s + 4 * SOA_CHUNK, .ny = s + 5 * SOA_CHUNK,
                               .nz = s + 6 * SOA_CHUNK, .r = s + 7 * SOA_CHUNK, .g = s + 8 * SOA_CHUNK,
                               .b = s + 9 * SOA_CHUNK, .a = s + 10 * SOA_CHUNK};
        size_t at = 4 * (from + done);
        lgl_lit_batch out = {
            .front = m->lit[0] + at,
            .front_secondary = m->has_lit[1] ? m->lit[1] + at : NULL,
            .back = m->has_lit[2] ? m->lit[2] + at : NULL,
            .back_secondary = m->has_lit[3] ? m->lit[3] + at : NULL,
        };
        lgl_light_batch(plan, &in, &out);
    }
}

double refine_error(const lgl_refine_mesh *stage, size_t s, const lgl_refine_mesh *m, const unsigned *v,
                    const float *weights, int nc)
{
    double worst = 0;
    for (int k = 0; k < 4; k++) {
        if (!m->has_lit[k])
            continue;
        for (int j = 0; j < 4; j++) {
            double mean = 0;
            for (int i = 0; i < nc; i++)
                mean += (double)weights[i] * m->lit[k][4 * (size_t)v[i] + (size_t)j];
            double e = fabs(stage->lit[k][4 * s + (size_t)j] - mean);
            if (e > worst)
                worst = e;
        }
    }
    return worst * 255.0;
}

/* Canonical order of two vertices: by their data, channel by channel, so
 * that it does not depend on which triangle or index names them. */
static bool vertex_before(const lgl_refine_mesh *m, unsigned i, unsigned j)
{
    for (int k = 0; k < m->nchannels; k++) {
        const float *a = m->data[k] + (size_t)i * (size_t)m->width[k];
        const float *b = m->data[k] + (size_t)j * (size_t)m->width[k];
        for (int c = 0; c < m->width[k]; c++)
            if (a[c] != b[c])
                return a[c] < b[c];
    }
    return i < j; /* the same data: either order gives the same points */
}

bool refine_project(const lgl_refine_params *p, const float *v, double out[3])
{
    const double *M = p->mvp;
    double c[4];
    for (int r = 0; r < 4; r++)
        c[r] = M[r] * v[0] + M[4 + r] * v[1] + M[8 + r] * v[2] + M[12 + r] * v[3];
    out[0] = p->viewport[0] + (c[0] / c[3] * 0.5 + 0.5) * p->viewport[2];
    out[1] = p->viewport[1] + (c[1] / c[3] * 0.5 + 0.5) * p->viewport[3];
    out[2] = c[3];
    return c[3] > 1e-6 && isfinite(c[0]) && isfinite(c[1]);
}

static void window_coords(lgl_refine_work *w, const lgl_refine_params *p, const lgl_refine_mesh *m)
{
    for (size_t i = 0; i < m->nverts; i++) {
        double o[3];
        bool valid = refine_project(p, m->data[LGL_REFINE_POS] + 4 * i, o);
        double *out = w->win + 4 * i;
        out[0] = o[0], out[1] = o[1], out[2] = valid, out[3] = o[2];
    }
}

static double edge_pixels(const lgl_refine_work *w, unsigned a, unsigned b)
{
    const double *pa = w->win + 4 * (size_t)a, *pb = w->win + 4 * (size_t)b;
    if (pa[2] == 0 || pb[2] == 0)
        return INFINITY; /* through or behind the eye: the cap bounds it */
    double dx = pa[0] - pb[0], dy = pa[1] - pb[1];
    return sqrt(dx * dx + dy * dy); /* hypot's care for overflow costs, and window coordinates are bounded */
}

/* The edge of vertices a and b: found, or made. */
static bool edge_of(lgl_refine_work *w, const lgl_refine_mesh *m, unsigned a, unsigned b, unsigned *out)
{
    unsigned lo = a < b ? a : b, hi = a < b ? b : a;
    uint64_t key = ((uint64_t)lo << 32 | hi) + 1;
    size_t mask = w->slots - 1;
    size_t h = (size_t)((key * 0x9E3779B97F4A7C15ull) >> 20) & mask;
    while (w->keys[h] && w->keys[h] != key)
        h = (h + 1) & mask;
    if (w->keys[h]) {
        *out = w->slot_edge[h];
        return true;
    }
    if (!refine_grow((void **)&w->edges, &w->edge_cap, w->nedges + 1, sizeof *w->edges))
        return false;
    bool ab = vertex_before(m, a, b);
    refine_edge *e = &w->edges[w->nedges];
    *e = (refine_edge){.a = ab ? a : b, .b = ab ? b : a, .pixels = edge_pixels(w, a, b), .slot = (unsigned)h};
    w->keys[h] = key;
    w->slot_edge[h] = (unsigned)w->nedges;
    *out = (unsigned)w->nedges++;
    return true;
}

static bool find_edges(lgl_refine_work *w, const lgl_refine_mesh *m, const unsigned *tris, size_t ntris)
{
    size_t slots = 64;
    while (slots < 6 * ntris)
        slots *= 2;
    if (slots > w->slots) {
        free(w->keys);
        free(w->slot_edge);
        w->keys = calloc(slots, sizeof *w->keys);
        w->slot_edge = malloc(slots * sizeof *w->slot_edge);
        w->slots = w->keys && w->slot_edge ? slots : 0;
        if (!w->slots)
            return false;
    }
    w->nedges = 0;
    if (!refine_grow((void **)&w->tri_edge, &w->tri_edge_cap, 3 * ntris, sizeof(unsigned)))
        return false;
    bool ok = true;
    for (size_t t = 0; t < ntris && ok; t++) {
        if (!w->visible[t]) /* no pixel: its sides are no one's business but a visible neighbour's */
            continue;
        int facing = refine_facing(w, tris + 3 * t);
        for (int k = 0; k < 3 && ok; k++) {
            unsigned from = tris[3 * t + k], to = tris[3 * t + (k + 1) % 3];
            ok = edge_of(w, m, from, to, &w->tri_edge[3 * t + k]);
            if (ok)
                refine_note_side(w, w->tri_edge[3 * t + k], from, facing);
        }
    }
    /* the slots used emptied again: clearing the whole table each draw
     * cost more than the hashing (1 MB a draw for the teapots) */
    for (size_t i = 0; i < w->nedges; i++)
        w->keys[w->edges[i].slot] = 0;
    return ok;
}

/* A segment may be halved while both halves stay above the floor and the
 * edge under its cap. */
static bool may_halve(const refine_edge *e, const refine_segment *s, const lgl_refine_params *p)
{
    double part = s->t1 - s->t0;
    return part > 1.0 / (1 << LGL_REFINE_MAX_DEPTH) * 1.5 && e->pixels * part >= 2 * p->min_pixels &&
           e->a != e->b;
}

/* One level of the breadth-first halving: the midpoints of w->seg[0..n)
 * lit on the stage, the ones off by more than the tolerance kept (while
 * the budget lasts) and their halves queued.  Returns the segments queued
 * in w->next, or (size_t)-1 when out of memory. */
static size_t halve_level(lgl_refine_work *w, const lgl_plan *plan, const lgl_refine_params *p, lgl_refine_mesh *m,
                          size_t n, size_t *budget)
{
    lgl_refine_mesh *st = &w->stage;
    st->nverts = 0;
    if (!lgl_refine_reserve(st, n))
        return (size_t)-1;
    for (size_t i = 0; i < n; i++) {
        const refine_segment *s = &w->seg[i];
        const refine_edge *e = &w->edges[s->edge];
        double tm = 0.5 * (s->t0 + s->t1);
        size_t ends[2] = {e->a, e->b};
        float wt[2] = {(float)(1.0 - tm), (float)tm}; /* dyadic: exact */
        lgl_refine_interpolate_lit(st, st->nverts++, m, ends, wt, 2);
    }
    refine_light(w, plan, st, 0, n);
    size_t queued = 0;
    static const float half[2] = {0.5f, 0.5f};
    for (size_t i = 0; i < n && *budget > 0; i++) {
        refine_segment s = w->seg[i];
        unsigned ends[2] = {s.v0, s.v1};
        if (!(refine_error(st, i, m, ends, half, 2) > lgl_refine_threshold(p)))
            continue;
        if (!refine_append(m, st, i) ||
            !refine_grow((void **)&w->pts, &w->pts_cap, w->npts + 1, sizeof *w->pts))
            return (size_t)-1;
        unsigned vm = (unsigned)(m->nverts - 1);
        double tm = 0.5 * (s.t0 + s.t1);
        if (m->nchannels > 3) { /* the other channels, now that it is kept */
            const refine_edge *e = &w->edges[s.edge];
            size_t ends[2] = {e->a, e->b};
            float wt[2] = {(float)(1.0 - tm), (float)tm};
            refine_interpolate_rest(m, vm, ends, wt, 2);
        }
        w->pts[w->npts++] = (refine_point){.t = tm, .vertex = vm, .edge = s.edge};
        (*budget)--;
        refine_segment lo = {.edge = s.edge, .v0 = s.v0, .v1 = vm, .t0 = s.t0, .t1 = tm};
        refine_segment hi = {.edge = s.edge, .v0 = vm, .v1 = s.v1, .t0 = tm, .t1 = s.t1};
        const refine_edge *e = &w->edges[s.edge];
        if (!refine_grow((void **)&w->next, &w->next_cap, queued + 2, sizeof *w->next))
            return (size_t)-1;
        if (may_halve(e, &lo, p))
            w->next[queued++] = lo;
        if (may_halve(e, &hi, p))
            w->next[queued++] = hi;
    }
    return queued;
}

static bool split_edges(lgl_refine_work *w, const lgl_plan *plan, const lgl_refine_params *p, lgl_refine_mesh *m,
                        size_t *budget)
{
    w->npts = 0;
    if (!refine_grow((void **)&w->seg, &w->seg_cap, w->nedges + 1, sizeof *w->seg))
        return false;
    size_t n = 0;
    for (size_t i = 0; i < w->nedges; i++) {
        refine_segment s = {.edge = (unsigned)i, .v0 = w->edges[i].a, .v1 = w->edges[i].b, .t0 = 0, .t1 = 1};
        if (may_halve(&w->edges[i], &s, p))
            w->seg[n++] = s;
    }
    while (n > 0 && *budget > 0) {
        size_t q = halve_level(w, plan, p, m, n, budget);
        if (q == (size_t)-1)
            return false;
        refine_segment *t = w->seg;
        w->seg = w->next;
        w->next = t;
        size_t c = w->seg_cap;
        w->seg_cap = w->next_cap;
        w->next_cap = c;
        n = q;
    }
    return true;
}

/* Each edge's points in order of t. */
static bool sort_points(lgl_refine_work *w)
{
    if (!refine_grow((void **)&w->sorted, &w->sorted_cap, w->npts + 1, sizeof *w->sorted))
        return false;
    for (size_t i = 0; i < w->nedges; i++)
        w->edges[i].npts = 0;
    for (size_t i = 0; i < w->npts; i++)
        w->edges[w->pts[i].edge].npts++;
    size_t at = 0;
    for (size_t i = 0; i < w->nedges; i++) {
        w->edges[i].first = at;
        at += w->edges[i].npts;
        w->edges[i].npts = 0;
    }
    for (size_t i = 0; i < w->npts; i++) {
        refine_edge *e = &w->edges[w->pts[i].edge];
        size_t j = e->first + e->npts++;
        while (j > e->first && w->sorted[j - 1].t > w->pts[i].t) {
            w->sorted[j] = w->sorted[j - 1];
            j--;
        }
        w->sorted[j] = w->pts[i];
    }
    return true;
}

static bool prepare_work(lgl_refine_work **wp, const lgl_refine_mesh *m)
{
    if (!*wp) {
        *wp = calloc(1, sizeof **wp);
        if (!*wp)
            return false;
    }
    lgl_refine_work *w = *wp;
    if (!w->soa && !(w->soa = malloc(11 * SOA_CHUNK * sizeof(float))))
        return false;
    w->stage.nchannels = m->nchannels;
    w->stage.material_channel = m->material_channel;
    for (int k = 0; k < m->nchannels; k++) {
        if (w->stage.width[k] != m->width[k]) { /* a different layout: reallocated */
            free(w->stage.data[k]);
            w->stage.data[k] = NULL;
            w->stage.cap = 0;
        }
        w->stage.width[k] = m->width[k];
    }
    for (int k = 0; k < 4; k++)
        w->stage.has_lit[k] = m->has_lit[k];
    return refine_grow((void **)&w->win, &w->win_cap, 4 * m->nverts, sizeof(double));
}

size_t lgl_refine(lgl_refine_work **wp, const lgl_plan *plan, const lgl_refine_params *p, lgl_refine_mesh *m,
                  const unsigned *tris, size_t ntris)
{
    m->kept.n = m->pieces.n = m->parents.n = 0;
    size_t before = m->nverts;
    if (!prepare_work(wp, m))
        return (size_t)-1;
    lgl_refine_work *w = *wp;
    window_coords(w, p, m);
    if (!refine_mark_visible(w, p, tris, ntris) || !find_edges(w, m, tris, ntris))
        return (size_t)-1;
    /* every triangle with a split edge needs at least its centre point:
     * the edges may use only what that leaves */
    size_t reserve = ntris < p->max_new ? ntris : p->max_new;
    size_t edge_budget = p->max_new - reserve;
    if (!split_edges(w, plan, p, m, &edge_budget) || !refine_sample_edges(w, plan, p, m, &edge_budget) ||
        !sort_points(w))
        return (size_t)-1;
    refine_keep_outline(w, p, m);
    size_t left = p->max_new - (m->nverts - before);
    if (!refine_fill(w, plan, p, m, tris, ntris, left))
        return (size_t)-1;
    return m->nverts - before;
}
