/* Adaptive shading's place in the draw path: every lit draw reaches the
 * backend through lgl_vertex_emit, which, when adaptive shading is on and
 * applies, gathers the draw's vertices with every attribute, has src/refine
 * refine its triangles, and emits the refined triangles instead. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "backend.h"
#include "context.h"
#include "vertex_internal.h"

enum { GATHER_CHUNK = 1024 };

/* The screen-space floor: no refined piece shorter than this, in pixels,
 * after projection with litgl's matrices and the backend's viewport. */
#define LGL_REFINE_MIN_PIXELS 0.5
/* Edges and triangles shorter than this are refined at the pixel centres
 * they cover (src/refine/samples.c) instead of halved: the teapots' 2-4
 * pixel triangles missed the per-pixel answer by up to 73 levels at the
 * half-pixel floor. */
#define LGL_REFINE_SAMPLE_PIXELS 4.0

static bool parse_positive(const char *name, const char *v, bool zero_ok, float *out)
{
    char *end;
    double d = strtod(v, &end);
    if (end == v || *end || !isfinite(d) || d < 0 || (d == 0 && !zero_ok) || d > 1e30) {
        fprintf(stderr, "litgl: %s=%s is not a %s number; using %g\n", name, v, zero_ok ? "non-negative" : "positive",
                *out);
        return false;
    }
    *out = (float)d;
    return true;
}

void lgl_refine_controls_from_env(bool *adaptive, float *tolerance, float *budget)
{
    *adaptive = false;
    *tolerance = LGL_DEFAULT_TOLERANCE;
    *budget = LGL_DEFAULT_REFINE_BUDGET;
    const char *v = getenv("LITGL_SHADING");
    if (v && *v) {
        if (strcmp(v, "adaptive") == 0)
            *adaptive = true;
        else if (strcmp(v, "vertex") != 0)
            fprintf(stderr, "litgl: LITGL_SHADING=%s is not vertex or adaptive; using vertex\n", v);
    }
    if ((v = getenv("LITGL_TOLERANCE")) && *v)
        parse_positive("LITGL_TOLERANCE", v, false, tolerance);
    if ((v = getenv("LITGL_REFINE_BUDGET")) && *v)
        parse_positive("LITGL_REFINE_BUDGET", v, true, budget);
}

void lgl_refine_scratch_free(lgl_refine_scratch *r)
{
    lgl_refine_mesh_free(&r->mesh);
    lgl_refine_mesh_free(&r->sub);
    free(r->remap);
    lgl_refine_work_free(r->work);
    free(r->tris);
    free(r->white);
    memset(r, 0, sizeof *r);
}

/* Refinement steps aside where it would change what the program observes
 * (feedback and selection, polygon modes other than fill, whose edges and
 * points would multiply), where it has nothing to do (flat shading), and
 * where the draw is a later pass over depth laid down before (GL_EQUAL: the
 * original triangles match that depth, refined ones only to rounding).
 * Where glMaterial changed between the vertices, new vertices get the
 * material interpolated (a channel of the mesh), unless the materials
 * could not be noted (no memory). */
static bool refinement_applies(lgl_context *c, const lgl_emit_call *e)
{
    if (!c->adaptive || e->mode < GL_TRIANGLES || e->mode > GL_POLYGON ||
        (e->imm && e->imm->nevents > 0 && e->imm->nseg == 0))
        return false;
    const lgl_gl_table *gl = &c->gl;
    GLint v[2] = {0, 0};
    gl->GetIntegerv(GL_RENDER_MODE, v);
    if (v[0] != GL_RENDER)
        return false;
    gl->GetIntegerv(GL_SHADE_MODEL, v);
    if (v[0] == GL_FLAT)
        return false;
    gl->GetIntegerv(GL_POLYGON_MODE, v);
    if (v[0] != GL_FILL || v[1] != GL_FILL)
        return false;
    if (gl->IsEnabled(GL_DEPTH_TEST)) {
        gl->GetIntegerv(GL_DEPTH_FUNC, v);
        if (v[0] == GL_EQUAL)
            return false;
    }
    return true;
}

/* The channels of the refinement mesh: position, normal, colour, texture
 * unit 0, the other units that vary, the fog coordinate when it varies. */
typedef struct layout {
    int unit_channel[LGL_MAX_TEXTURE_UNITS]; /* 0: not a channel */
    int fog_channel;
} layout;

static void set_layout(lgl_context *c, const lgl_emit_call *e, lgl_refine_mesh *m, layout *l)
{
    const lgl_state *s = &c->st;
    static const int base[4] = {4, 3, 4, 4};
    m->nchannels = 4;
    for (int k = 0; k < 4; k++)
        m->width[k] = base[k];
    memset(l, 0, sizeof *l);
    l->unit_channel[0] = 3;
    for (int u = 1; u < s->limits.max_texture_coords && u < LGL_MAX_TEXTURE_UNITS; u++) {
        bool varies = e->imm ? (e->imm->varied & (1u << u)) != 0 : s->texcoord_array[u].enabled;
        if (varies) {
            l->unit_channel[u] = m->nchannels;
            m->width[m->nchannels++] = 4;
        }
    }
    bool fog = e->imm ? (e->imm->varied & LGL_VARIED_FOG) != 0 : s->fog_coord_array;
    if (fog) {
        l->fog_channel = m->nchannels;
        m->width[m->nchannels++] = 1;
    }
    m->material_channel = 0;
    if (e->imm && e->imm->nevents > 0) {
        m->material_channel = m->nchannels;
        m->width[m->nchannels++] = LGL_REFINE_MATERIAL_WIDTH;
    }
    for (int k = m->nchannels; k < LGL_REFINE_MAX_CHANNELS; k++)
        m->width[k] = 0;
}

/* Vertices [first, first + n) of a client array (or the current value
 * when the array is off) into channel k of m from vertex 0. */
static bool gather_channel(lgl_context *c, lgl_refine_mesh *m, int k, const lgl_client_array *a, bool on,
                           bool normalized, const float *current, size_t first, size_t n)
{
    int wd = m->width[k];
    float *dst = m->data[k];
    if (!on) {
        for (size_t i = 0; i < n; i++)
            memcpy(dst + i * (size_t)wd, current, (size_t)wd * sizeof(float));
        return true;
    }
    lgl_client_array src;
    /* lgl_array_source knows the state's arrays by their address */
    if (!lgl_array_source(c, a, first + n, &src) || lgl_type_size(src.type) == 0 || src.size < 1)
        return false;
    static const float defaults[4] = {0, 0, 0, 1};
    float tmp[4][GATHER_CHUNK];
    float *soa[4] = {tmp[0], tmp[1], tmp[2], tmp[3]};
    for (size_t done = 0; done < n; done += GATHER_CHUNK) {
        size_t cnt = n - done < GATHER_CHUNK ? n - done : GATHER_CHUNK;
        lgl_gather(&src, first + done, cnt, wd, defaults, normalized, soa);
        for (size_t i = 0; i < cnt; i++)
            for (int j = 0; j < wd; j++)
                dst[(done + i) * (size_t)wd + (size_t)j] = tmp[j][i];
    }
    return true;
}

static bool gather_arrays(lgl_context *c, lgl_refine_mesh *m, const layout *l, size_t first, size_t n)
{
    const lgl_state *s = &c->st;
    static const float zero[4] = {0, 0, 0, 1};
    bool ok = gather_channel(c, m, LGL_REFINE_POS, &s->vertex_array, s->vertex_array.enabled, false, zero, first, n) &&
              gather_channel(c, m, LGL_REFINE_NRM, &s->normal_array, s->normal_array.enabled, true, s->normal, first,
                             n) &&
              gather_channel(c, m, LGL_REFINE_COL, &s->color_array, s->color_array.enabled, true, s->color, first, n);
    for (int u = 0; ok && u < LGL_MAX_TEXTURE_UNITS; u++)
        if (l->unit_channel[u])
            ok = gather_channel(c, m, l->unit_channel[u], &s->texcoord_array[u], s->texcoord_array[u].enabled, false,
                                s->texcoord[u], first, n);
    if (ok && l->fog_channel)
        ok = gather_channel(c, m, l->fog_channel, &s->fog_coord_pointer, true, false, zero, first, n);
    return ok;
}

static void gather_immediate(const lgl_immediate *im, lgl_refine_mesh *m, const layout *l)
{
    size_t n = im->count;
    memcpy(m->data[LGL_REFINE_POS], im->pos, 4 * n * sizeof(float));
    memcpy(m->data[LGL_REFINE_NRM], im->nrm, 3 * n * sizeof(float));
    memcpy(m->data[LGL_REFINE_COL], im->col, 4 * n * sizeof(float));
    memcpy(m->data[3], im->tex, 4 * n * sizeof(float));
    for (int u = 1; u < LGL_MAX_TEXTURE_UNITS; u++)
        if (l->unit_channel[u])
            memcpy(m->data[l->unit_channel[u]], im->texn[u], 4 * n * sizeof(float));
    if (l->fog_channel)
        memcpy(m->data[l->fog_channel], im->fog, n * sizeof(float));
    if (m->material_channel) { /* each vertex's material, as it was lit */
        float *out = m->data[m->material_channel];
        for (size_t k = 0; k < im->nseg; k++) {
            size_t end = k + 1 < im->nseg ? im->seg_first[k + 1] : n;
            for (size_t i = im->seg_first[k]; i < end; i++)
                lgl_refine_material_pack(im->seg_material[k], out + i * LGL_REFINE_MATERIAL_WIDTH);
        }
    }
}

static void copy_lit(lgl_refine_mesh *m, const lgl_emit_call *e, size_t first, size_t n)
{
    const float *src[4] = {e->front, e->front_sec, e->back, e->back_sec};
    for (int k = 0; k < 4; k++) {
        m->has_lit[k] = src[k] != NULL;
        if (src[k])
            memcpy(m->lit[k], src[k] + 4 * first, 4 * n * sizeof(float));
    }
}

static bool refine_grow_floats(float **p, size_t *cap, size_t n)
{
    if (n <= *cap)
        return true;
    float *q = realloc(*p, n * sizeof *q);
    if (!q)
        return false;
    *p = q;
    *cap = n;
    return true;
}

static bool refine_grow_tris(lgl_refine_scratch *r, size_t n)
{
    if (n <= r->tri_cap)
        return true;
    size_t cap = r->tri_cap ? r->tri_cap : 1024;
    while (cap < n)
        cap *= 2;
    unsigned *t = realloc(r->tris, cap * sizeof *t);
    if (!t)
        return false;
    r->tris = t;
    r->tri_cap = cap;
    return true;
}

/* The draw's triangles as indices from its first vertex. */
static bool draw_triangles(lgl_context *c, const lgl_emit_call *e, size_t first, size_t *ntris)
{
    lgl_refine_scratch *r = &c->refine;
    size_t count = (size_t)e->count;
    *ntris = lgl_refine_triangle_count(e->mode, count);
    if (!refine_grow_tris(r, 3 * *ntris))
        return false;
    lgl_refine_triangulate(e->mode, count, r->tris);
    if (!e->elements)
        return true;
    const void *idx = lgl_index_source(c, e->type, count, e->indices);
    if (!idx)
        return false;
    for (size_t i = 0; i < 3 * *ntris; i++) {
        unsigned v = lgl_index_at(e->type, idx, r->tris[i]);
        if (v < first || v - first > (size_t)e->end - first)
            return false;
        r->tris[i] = (unsigned)(v - first);
    }
    return true;
}

/* Whether the backend makes a fragment only where a triangle covers a
 * pixel centre: not with multisampling or polygon smoothing on. */
static bool fragments_at_centres(lgl_context *c)
{
    const lgl_gl_table *gl = &c->gl;
    GLint buffers = 0;
    if (gl->IsEnabled(GL_POLYGON_SMOOTH))
        return false;
    gl->GetIntegerv(GL_SAMPLE_BUFFERS, &buffers);
    return buffers == 0 || !gl->IsEnabled(GL_MULTISAMPLE);
}

static void refine_params(lgl_context *c, const lgl_emit_call *e, lgl_refine_params *p)
{
    const lgl_state *s = &c->st;
    lgl_mat_mul(p->mvp, s->projection.m[s->projection.depth - 1], lgl_state_modelview(s));
    GLint vp[4] = {0, 0, 0, 0};
    c->gl.GetIntegerv(GL_VIEWPORT, vp);
    for (int k = 0; k < 4; k++)
        p->viewport[k] = vp[k];
    p->tolerance = c->tolerance;
    p->min_pixels = LGL_REFINE_MIN_PIXELS;
    p->sample_pixels = LGL_REFINE_SAMPLE_PIXELS;
    p->centres_only = fragments_at_centres(c);
    double budget = (double)c->refine_budget * (double)e->count;
    p->max_new = budget < (double)(UINT32_MAX / 4) ? (size_t)budget : UINT32_MAX / 4;
}

/* A program that draws the same geometry again with glDepthFunc(GL_EQUAL)
 * (multipass: lit, then textured or blended unlit) needs the depth of the
 * original triangles: refined ones match it only to rounding (a third of
 * a sphere's pixels lost in tests/gl/test_adaptive.c).  So where the draw
 * writes depth with GL_LESS or GL_LEQUAL, the original triangles lay the
 * depth (colour writes off), and the refined ones then draw the colour
 * over it with GL_LEQUAL, a small polygon offset towards the eye and depth
 * writes off.  Not with stencil (each fragment's stencil operation would
 * run twice) or a polygon offset of the program's own. */
static bool depth_from_original(lgl_context *c, GLint *func)
{
    const lgl_gl_table *gl = &c->gl;
    GLboolean mask = GL_FALSE;
    if (!gl->IsEnabled(GL_DEPTH_TEST) || gl->IsEnabled(GL_STENCIL_TEST) || gl->IsEnabled(GL_POLYGON_OFFSET_FILL))
        return false;
    gl->GetBooleanv(GL_DEPTH_WRITEMASK, &mask);
    gl->GetIntegerv(GL_DEPTH_FUNC, func);
    return mask && (*func == GL_LESS || *func == GL_LEQUAL);
}

/* The triangles of list l, drawn from the refined mesh's vertices. */
static lgl_emit_call mesh_call(const lgl_refine_mesh *m, const lgl_refine_tris *l, const lgl_immediate *im,
                               size_t end)
{
    return (lgl_emit_call){.mode = GL_TRIANGLES, .elements = true, .count = (GLsizei)(3 * l->n),
                           .type = GL_UNSIGNED_INT, .indices = l->v, .client_indices = true, .ranged = true,
                           .start = 0, .end = (GLuint)end, .imm = im,
                           .front = m->lit[0], .front_sec = m->has_lit[1] ? m->lit[1] : NULL,
                           .back = m->has_lit[2] ? m->lit[2] : NULL, .back_sec = m->has_lit[3] ? m->lit[3] : NULL};
}

/* The kept triangles and the parents use the draw's own vertices only
 * (im->count of them): the backend need not transform the new ones. */
static void emit_list(lgl_context *c, const lgl_refine_mesh *m, const lgl_refine_tris *l, const lgl_immediate *im)
{
    if (l->n == 0)
        return;
    lgl_emit_call e = mesh_call(m, l, im, l == &m->pieces ? m->nverts - 1 : im->count - 1);
    lgl_emit_lit(c, &e);
}

/* The triangles left whole as they are (from m); the refined ones'
 * parents lay the depth, their pieces draw the colour over it (from sub,
 * their own vertices). */
static void emit_over_original_depth(lgl_context *c, const lgl_refine_mesh *m, const lgl_immediate *im,
                                     const lgl_refine_mesh *sub, const lgl_immediate *sub_im, GLint func)
{
    const lgl_gl_table *gl = &c->gl;
    GLboolean cm[4];
    GLfloat factor = 0, units = 0;
    emit_list(c, m, &m->kept, im);
    gl->GetBooleanv(GL_COLOR_WRITEMASK, cm);
    gl->GetFloatv(GL_POLYGON_OFFSET_FACTOR, &factor);
    gl->GetFloatv(GL_POLYGON_OFFSET_UNITS, &units);
    gl->ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    emit_list(c, sub, &sub->parents, sub_im);
    gl->ColorMask(cm[0], cm[1], cm[2], cm[3]);
    gl->DepthMask(GL_FALSE);
    gl->DepthFunc(GL_LEQUAL);
    gl->Enable(GL_POLYGON_OFFSET_FILL);
    /* Rounding moves refined depth most where the slope is steep: without
     * a slope term, silhouette pixels of a sphere-4 were lost (18 of
     * 110 000); a large one lets the far side through at silhouettes and
     * clip edges (up to 57 of 7112 pixels at factor -1).  At -0.05 none was
     * lost, and at most 5 of 6281 pixels showed the far side (test_adaptive);
     * but the pixel-centre pieces of the teapots' handles are slivers steep
     * enough that -0.05 let the handle's far side through (242 levels off
     * the oracle), and -0.02 still did; at -0.01 neither the teapots, the
     * bunny nor the spheres lose or leak a pixel against the oracle. */
    gl->PolygonOffset(-0.01f, -4);
    emit_list(c, sub, &sub->pieces, sub_im);
    gl->PolygonOffset(factor, units);
    gl->Disable(GL_POLYGON_OFFSET_FILL);
    gl->DepthFunc((GLenum)func);
    gl->DepthMask(GL_TRUE);
}

/* LITGL_SHOW_REFINEMENT: the pieces' edges in white over the shaded
 * pieces, pulled towards the eye so that they win over their own fill
 * (and still lose to nearer surfaces). */
static void emit_wireframe(lgl_context *c, lgl_refine_mesh *m, const lgl_immediate *im)
{
    lgl_refine_scratch *r = &c->refine;
    if (!refine_grow_floats(&r->white, &r->white_cap, 4 * m->nverts))
        return;
    for (size_t i = 0; i < 4 * m->nverts; i++)
        r->white[i] = 1.0f;
    lgl_emit_call e = mesh_call(m, &m->pieces, im, m->nverts - 1);
    e.front = e.back = r->white;
    e.front_sec = e.front_sec ? r->white : NULL;
    e.back_sec = e.back_sec ? r->white : NULL;
    const lgl_gl_table *gl = &c->gl;
    GLint func = GL_LESS;
    GLfloat factor = 0, units = 0;
    gl->GetIntegerv(GL_DEPTH_FUNC, &func);
    gl->GetFloatv(GL_POLYGON_OFFSET_FACTOR, &factor);
    gl->GetFloatv(GL_POLYGON_OFFSET_UNITS, &units);
    bool offset_line = gl->IsEnabled(GL_POLYGON_OFFSET_LINE);
    gl->PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    gl->DepthFunc(GL_LEQUAL);
    gl->Enable(GL_POLYGON_OFFSET_LINE);
    gl->PolygonOffset(-1, -16);
    lgl_emit_lit(c, &e);
    gl->PolygonOffset(factor, units);
    if (!offset_line)
        gl->Disable(GL_POLYGON_OFFSET_LINE);
    gl->DepthFunc((GLenum)func);
    gl->PolygonMode(GL_FRONT_AND_BACK, GL_FILL); /* refinement runs in GL_FILL only */
}

static bool refine_grow_remap(lgl_refine_scratch *r, size_t n)
{
    if (n <= r->remap_cap)
        return true;
    unsigned *q = realloc(r->remap, n * sizeof *q);
    if (!q)
        return false;
    r->remap = q;
    r->remap_cap = n;
    return true;
}

/* Vertex arrays over m's channels; count: the vertices its kept triangles
 * or parents use (the first count). */
static lgl_immediate mesh_immediate(const lgl_refine_mesh *m, const layout *l, size_t count)
{
    lgl_immediate im = {.mode = GL_TRIANGLES, .count = count, .pos = m->data[LGL_REFINE_POS],
                        .nrm = m->data[LGL_REFINE_NRM], .col = m->data[LGL_REFINE_COL], .tex = m->data[3]};
    for (int u = 1; u < LGL_MAX_TEXTURE_UNITS; u++)
        if (l->unit_channel[u]) {
            im.texn[u] = m->data[l->unit_channel[u]];
            im.varied |= 1u << u;
        }
    if (l->fog_channel) {
        im.fog = m->data[l->fog_channel];
        im.varied |= LGL_VARIED_FOG;
    }
    return im;
}

/* Refine e and emit the result; false, with nothing emitted, when it
 * cannot be done (unreadable source, out of memory) or added nothing. */
static bool emit_refined(lgl_context *c, const lgl_emit_call *e)
{
    lgl_refine_scratch *r = &c->refine;
    lgl_refine_mesh *m = &r->mesh;
    size_t first = e->imm ? 0 : e->elements ? e->start : (size_t)e->first;
    size_t n = e->imm ? e->imm->count : e->elements ? (size_t)e->end - e->start + 1 : (size_t)e->count;
    layout l;
    int old_layout[LGL_REFINE_MAX_CHANNELS];
    memcpy(old_layout, m->width, sizeof old_layout);
    set_layout(c, e, m, &l);
    if (memcmp(old_layout, m->width, sizeof old_layout) != 0) {
        /* channel widths changed: the buffers are reallocated for them */
        lgl_refine_mesh_free_data(m);
    }
    size_t ntris;
    if (!lgl_refine_reserve(m, n) || !draw_triangles(c, e, first, &ntris))
        return false;
    if (e->imm)
        gather_immediate(e->imm, m, &l);
    else if (!gather_arrays(c, m, &l, first, n))
        return false;
    m->nverts = n;
    copy_lit(m, e, first, n);
    lgl_refine_params p;
    refine_params(c, e, &p);
    size_t added = lgl_refine(&r->work, &c->plan, &p, m, r->tris, ntris);
    if (added == (size_t)-1 || added == 0)
        return false;
    atomic_fetch_add(&lgl_statistics.refined_vertices, added);

    size_t parent_vertices;
    if (!refine_grow_remap(r, m->nverts) || !lgl_refine_compact(m, &r->sub, r->remap, &parent_vertices))
        return false;
    lgl_immediate im = mesh_immediate(m, &l, n), sub = mesh_immediate(&r->sub, &l, parent_vertices);
    GLint func;
    if (depth_from_original(c, &func)) {
        emit_over_original_depth(c, m, &im, &r->sub, &sub, func);
    } else {
        emit_list(c, m, &m->kept, &im);
        emit_list(c, &r->sub, &r->sub.pieces, &sub);
    }
    if (c->show_refinement)
        emit_wireframe(c, m, &im);
    return true;
}

void lgl_vertex_emit(lgl_context *c, const lgl_emit_call *e)
{
    if (refinement_applies(c, e)) {
        lgl_buffers_read_begin(c);
        bool done = emit_refined(c, e);
        lgl_buffers_read_end(c);
        if (done)
            return;
    }
    lgl_emit_lit(c, e);
}
