/* Evaluators lit by litgl: glEvalCoord, glEvalPoint and glEvalMesh
 * evaluate the enabled maps here (de Casteljau, in double) and hand the
 * vertices to immediate mode, so they are lit like any other.
 *
 * The maps, the grids and their enables are forwarded to the backend and
 * read back from it (glGetMap, glIsEnabled, glGet) when an evaluation
 * needs them: the backend's copy is then the only one, and glGetMap,
 * glPushAttrib(GL_EVAL_BIT) and display lists that set maps need nothing
 * more from litgl.  They cannot change between glBegin and glEnd, so one
 * reading serves a whole primitive.
 *
 * As in GL (and Mesa), an evaluation changes no current value, and makes
 * no vertex without a vertex map. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "context.h"
#include "vertex_internal.h"

enum { MAX_ORDER = 64 };

typedef struct eval_map {
    bool on;
    int comps;          /* values per control point */
    int uorder, vorder; /* vorder 1 for a curve */
    float u1, u2, v1, v2;
    float *pts; /* uorder * vorder * comps, u-major (as glGetMap gives them) */
    size_t cap;
} eval_map;

/* The maps for one kind of attribute, [0] curves, [1] surfaces. */
struct lgl_eval_maps {
    bool valid;     /* read for the current glBegin/glEnd */
    bool keep;      /* glEvalMesh: valid across its primitives */
    bool auto_normal;
    eval_map vertex[2], normal[2], color[2], texcoord[2];
    float grid1[2], grid2[4]; /* glMapGrid domains */
    GLint segments1, segments2[2];
};

void lgl_eval_free(lgl_eval_maps *e)
{
    if (!e)
        return;
    eval_map *all[] = {&e->vertex[0], &e->vertex[1], &e->normal[0], &e->normal[1],
                       &e->color[0],  &e->color[1],  &e->texcoord[0], &e->texcoord[1]};
    for (size_t k = 0; k < sizeof all / sizeof all[0]; k++)
        free(all[k]->pts);
    free(e);
}

void lgl_eval_invalidate(lgl_eval_maps *e)
{
    if (e && !e->keep)
        e->valid = false;
}

/* ---- reading the backend's maps ---- */

static bool read_map(lgl_context *c, GLenum target, int dims, int comps, eval_map *m)
{
    const lgl_gl_table *gl = &c->gl;
    GLint order[2] = {1, 1};
    GLfloat dom[4] = {0, 1, 0, 1};
    gl->GetMapiv(target, GL_ORDER, order);
    gl->GetMapfv(target, GL_DOMAIN, dom);
    if (dims == 1)
        order[1] = 1;
    if (order[0] < 1 || order[1] < 1 || order[0] > MAX_ORDER || order[1] > MAX_ORDER)
        return false;
    size_t n = (size_t)order[0] * (size_t)order[1] * (size_t)comps;
    if (n > m->cap) {
        float *p = realloc(m->pts, n * sizeof(float));
        if (!p)
            return false;
        m->pts = p;
        m->cap = n;
    }
    gl->GetMapfv(target, GL_COEFF, m->pts);
    m->on = true;
    m->comps = comps;
    m->uorder = order[0];
    m->vorder = order[1];
    m->u1 = dom[0];
    m->u2 = dom[1];
    m->v1 = dims == 2 ? dom[2] : 0;
    m->v2 = dims == 2 ? dom[3] : 1;
    return true;
}

/* The first enabled of targets (highest dimension first, as GL picks). */
static void pick(lgl_context *c, const GLenum *targets, const int *comps, int n, int dims, eval_map *m)
{
    m->on = false;
    for (int k = 0; k < n; k++)
        if (c->gl.IsEnabled(targets[k])) {
            read_map(c, targets[k], dims, comps[k], m);
            return;
        }
}

static void read_maps(lgl_context *c, lgl_eval_maps *e)
{
    static const GLenum v1[] = {GL_MAP1_VERTEX_4, GL_MAP1_VERTEX_3}, v2[] = {GL_MAP2_VERTEX_4, GL_MAP2_VERTEX_3};
    static const int vc[] = {4, 3};
    static const GLenum t1[] = {GL_MAP1_TEXTURE_COORD_4, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_2,
                                GL_MAP1_TEXTURE_COORD_1};
    static const GLenum t2[] = {GL_MAP2_TEXTURE_COORD_4, GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_2,
                                GL_MAP2_TEXTURE_COORD_1};
    static const int tc[] = {4, 3, 2, 1};
    static const GLenum n1[] = {GL_MAP1_NORMAL}, n2[] = {GL_MAP2_NORMAL};
    static const GLenum c1[] = {GL_MAP1_COLOR_4}, c2[] = {GL_MAP2_COLOR_4};
    static const int three[] = {3}, four[] = {4};
    pick(c, v1, vc, 2, 1, &e->vertex[0]);
    pick(c, v2, vc, 2, 2, &e->vertex[1]);
    pick(c, t1, tc, 4, 1, &e->texcoord[0]);
    pick(c, t2, tc, 4, 2, &e->texcoord[1]);
    pick(c, n1, three, 1, 1, &e->normal[0]);
    pick(c, n2, three, 1, 2, &e->normal[1]);
    pick(c, c1, four, 1, 1, &e->color[0]);
    pick(c, c2, four, 1, 2, &e->color[1]);
    e->auto_normal = c->gl.IsEnabled(GL_AUTO_NORMAL);
    c->gl.GetFloatv(GL_MAP1_GRID_DOMAIN, e->grid1);
    c->gl.GetIntegerv(GL_MAP1_GRID_SEGMENTS, &e->segments1);
    c->gl.GetFloatv(GL_MAP2_GRID_DOMAIN, e->grid2);
    c->gl.GetIntegerv(GL_MAP2_GRID_SEGMENTS, e->segments2);
    e->valid = true;
}

static lgl_eval_maps *maps(lgl_context *c)
{
    lgl_immediate *im = &c->imm;
    if (!im->eval) {
        im->eval = calloc(1, sizeof *im->eval);
        if (!im->eval) {
            lgl_state_error(&c->st, GL_OUT_OF_MEMORY);
            return NULL;
        }
    }
    if (!im->eval->valid)
        read_maps(c, im->eval);
    return im->eval;
}

/* ---- Bernstein polynomials by de Casteljau ---- */

/* The curve of n control points of `comps` values, `stride` values apart,
 * at t: its value and, if d is not NULL, its derivative in t. */
static void casteljau(const double *p, int n, int comps, int stride, double t, double *value, double *d)
{
    double w[MAX_ORDER * 4];
    for (int i = 0; i < n; i++)
        for (int k = 0; k < comps; k++)
            w[i * comps + k] = p[i * stride + k];
    for (int level = n - 1; level > 0; level--) {
        if (level == 1 && d)
            for (int k = 0; k < comps; k++)
                d[k] = (double)(n - 1) * (w[comps + k] - w[k]);
        for (int i = 0; i < level; i++)
            for (int k = 0; k < comps; k++)
                w[i * comps + k] = (1 - t) * w[i * comps + k] + t * w[(i + 1) * comps + k];
    }
    if (n == 1 && d)
        for (int k = 0; k < comps; k++)
            d[k] = 0;
    memcpy(value, w, (size_t)comps * sizeof(double));
}

/* A map at normalized (s, t): the value, and for surfaces the partial
 * derivatives in s and t (du, dv may be NULL). */
static void evaluate(const eval_map *m, double s, double t, double *value, double *du, double *dv)
{
    int comps = m->comps;
    double rows[MAX_ORDER * 4], rows_dv[MAX_ORDER * 4], ctrl[MAX_ORDER * 4];
    for (int i = 0; i < m->uorder; i++) {
        const float *row = m->pts + (size_t)i * (size_t)m->vorder * (size_t)comps;
        for (int j = 0; j < m->vorder * comps; j++)
            ctrl[j] = row[j];
        casteljau(ctrl, m->vorder, comps, comps, t, rows + i * comps, rows_dv + i * comps);
    }
    casteljau(rows, m->uorder, comps, comps, s, value, du);
    if (dv)
        casteljau(rows_dv, m->uorder, comps, comps, s, dv, NULL);
}

static void cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* du x dv of the vertex map at (s, t), for a rational map of the
 * projected surface (x/w, y/w, z/w), scaled by w^4 > 0. */
static void surface_normal(const eval_map *m, double s, double t, double n[3], double *scale)
{
    double p[4] = {0, 0, 0, 1}, du[4] = {0}, dv[4] = {0};
    evaluate(m, s, t, p, du, dv);
    if (m->comps == 4)
        for (int k = 0; k < 3; k++) {
            du[k] = du[k] * p[3] - du[3] * p[k];
            dv[k] = dv[k] * p[3] - dv[3] * p[k];
        }
    cross(du, dv, n);
    *scale = dot3(du, du) * dot3(dv, dv);
}

/* GL_AUTO_NORMAL: the normalized du x dv.  Where the surface is degenerate
 * (a row of equal control points, as at the teapot's poles) du x dv
 * vanishes and the normal has no value; litgl takes it from a point a
 * little inside the patch, which is the limit of the normals around it.
 * Derivatives are in the map's own u and v, so a reversed domain turns the
 * normal round. */
static void auto_normal(const eval_map *m, double s, double t, double out[3])
{
    double n[3], scale;
    surface_normal(m, s, t, n, &scale);
    if (dot3(n, n) <= 1e-24 * scale) {
        const double step = 1e-5;
        surface_normal(m, s < 0.5 ? s + step : s - step, t < 0.5 ? t + step : t - step, n, &scale);
    }
    double len = sqrt(dot3(n, n));
    double sign = ((m->u2 - m->u1) * (m->v2 - m->v1) < 0) ? -1.0 : 1.0;
    for (int k = 0; k < 3; k++)
        out[k] = len > 0 ? sign * n[k] / len : 0;
}

/* ---- evaluation into immediate mode ---- */

static void to_float(const double *d, int n, float *f)
{
    for (int k = 0; k < n; k++)
        f[k] = (float)d[k];
}

static double normalized(float x, float a, float b) { return ((double)x - a) / ((double)b - a); }

/* Evaluate every enabled map of dimension dims at (u, v) and emit the
 * vertex with those attributes, the current values staying as they were. */
static void eval_vertex(lgl_context *c, int dims, float u, float v)
{
    lgl_eval_maps *e = maps(c);
    int d = dims - 1;
    if (!e || !e->vertex[d].on)
        return;
    lgl_state *s = &c->st;
    float normal[3], color[4], tex[4];
    memcpy(normal, s->normal, sizeof normal);
    memcpy(color, s->color, sizeof color);
    memcpy(tex, s->texcoord[0], sizeof tex);

    const eval_map *vm = &e->vertex[d];
    double ps = normalized(u, vm->u1, vm->u2), pt = dims == 2 ? normalized(v, vm->v1, vm->v2) : 0;
    double pos[4] = {0, 0, 0, 1};
    evaluate(vm, ps, pt, pos, NULL, NULL);
    const eval_map *maps_of[3] = {&e->normal[d], &e->color[d], &e->texcoord[d]};
    float *current[3] = {s->normal, s->color, s->texcoord[0]};
    for (int k = 0; k < 3; k++) {
        const eval_map *m = maps_of[k];
        if (!m->on)
            continue;
        double val[4] = {0, 0, 0, 1};
        evaluate(m, normalized(u, m->u1, m->u2), dims == 2 ? normalized(v, m->v1, m->v2) : 0, val, NULL, NULL);
        to_float(val, k == 0 ? 3 : 4, current[k]);
    }
    if (dims == 2 && e->auto_normal) {
        double n[3];
        auto_normal(vm, ps, pt, n);
        to_float(n, 3, s->normal);
    }
    lgl_vertex_vertex(c, (float)pos[0], (float)pos[1], (float)pos[2], (float)pos[3]);
    memcpy(s->normal, normal, sizeof normal);
    memcpy(s->color, color, sizeof color);
    memcpy(s->texcoord[0], tex, sizeof tex);
}

void lgl_vertex_eval_coord(lgl_context *c, int dims, float u, float v) { eval_vertex(c, dims, u, v); }

/* Grid point i of n on [a, b]: i * (b - a) / n + a, and b itself at i = n
 * (the one exact value GL requires). */
static float grid_value(GLint i, GLint n, float a, float b)
{
    if (i == n)
        return b;
    return a + (float)i * ((b - a) / (float)n);
}

void lgl_vertex_eval_point(lgl_context *c, int dims, GLint i, GLint j)
{
    lgl_eval_maps *e = maps(c);
    if (!e)
        return;
    if (dims == 1)
        eval_vertex(c, 1, grid_value(i, e->segments1, e->grid1[0], e->grid1[1]), 0);
    else
        eval_vertex(c, 2, grid_value(i, e->segments2[0], e->grid2[0], e->grid2[1]),
                    grid_value(j, e->segments2[1], e->grid2[2], e->grid2[3]));
}

/* glEvalMesh as the specification writes it out (OpenGL 2.1, 5.1): point,
 * line strips along the grid, or (FILL) a quad strip per row.  The loops
 * count in 64 bits: i2 or j2 = INT_MAX ends there (Mesa's own GLint loop
 * never ends). */
void lgl_vertex_eval_mesh(lgl_context *c, int dims, GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2)
{
    /* Outside glBegin/glEnd the maps, grids and enables may have changed
     * since the last block read them (seed 14: a surface map enabled after
     * a block that evaluated a curve made no mesh). */
    if (c->imm.eval)
        c->imm.eval->valid = false;
    lgl_eval_maps *e = maps(c);
    if (!e)
        return;
    if (!e->vertex[dims - 1].on) {
        e->valid = false;
        return;
    }
    e->keep = true;
    if (dims == 1) {
        lgl_vertex_begin(c, mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
        for (int64_t i = i1; i <= i2; i++)
            lgl_vertex_eval_point(c, 1, (GLint)i, 0);
        lgl_vertex_end(c);
    } else if (mode == GL_POINT) {
        lgl_vertex_begin(c, GL_POINTS);
        for (int64_t j = j1; j <= j2; j++)
            for (int64_t i = i1; i <= i2; i++)
                lgl_vertex_eval_point(c, 2, (GLint)i, (GLint)j);
        lgl_vertex_end(c);
    } else if (mode == GL_LINE) {
        for (int64_t j = j1; j <= j2; j++) {
            lgl_vertex_begin(c, GL_LINE_STRIP);
            for (int64_t i = i1; i <= i2; i++)
                lgl_vertex_eval_point(c, 2, (GLint)i, (GLint)j);
            lgl_vertex_end(c);
        }
        for (int64_t i = i1; i <= i2; i++) {
            lgl_vertex_begin(c, GL_LINE_STRIP);
            for (int64_t j = j1; j <= j2; j++)
                lgl_vertex_eval_point(c, 2, (GLint)i, (GLint)j);
            lgl_vertex_end(c);
        }
    } else {
        for (int64_t j = j1; j < j2; j++) {
            lgl_vertex_begin(c, GL_QUAD_STRIP);
            for (int64_t i = i1; i <= i2; i++) {
                lgl_vertex_eval_point(c, 2, (GLint)i, (GLint)j);
                lgl_vertex_eval_point(c, 2, (GLint)i, (GLint)(j + 1));
            }
            lgl_vertex_end(c);
        }
    }
    e->keep = false;
    e->valid = false;
}
