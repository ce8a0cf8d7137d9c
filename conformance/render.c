/* render.c: a case through GL (litgl, or Mesa behind LITGL_BYPASS) in
 * GL_FEEDBACK mode, and the feedback turned back into per-vertex colours.
 *
 * Points carry their vertex index in a GL_PASS_THROUGH_TOKEN, so they are
 * identified exactly, even when some are clipped away.  Triangles are
 * matched to mesh vertices by window position (sweep meshes are grids
 * whose vertices are far apart on screen); the facing of the feedback
 * polygon (its signed area, counter-clockwise = front) says which colour
 * the rasterizer chose. */
#include <GL/litgl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "conf.h"

#define GL_DEPTH_CLAMP_LITGL_CONF 0x864F /* GL_DEPTH_CLAMP (GL 3.2), not in GL 1.x headers */

static char renderer[128]; /* GL_RENDERER of the first context */

typedef struct cf_ctx {
    OSMesaContext osmesa;
    unsigned char *pixels;
    int w, h;
} cf_ctx;

void *cf_context_open(int w, int h)
{
    cf_ctx *c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    c->w = w;
    c->h = h;
    c->osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    c->pixels = calloc((size_t)w * (size_t)h, 4);
    if (!c->osmesa || !c->pixels || !OSMesaMakeCurrent(c->osmesa, c->pixels, GL_UNSIGNED_BYTE, w, h)) {
        if (c->osmesa)
            OSMesaDestroyContext(c->osmesa);
        free(c->pixels);
        free(c);
        return NULL;
    }
    if (!renderer[0])
        snprintf(renderer, sizeof renderer, "%s", (const char *)glGetString(GL_RENDERER));
    return c;
}

unsigned char *cf_context_pixels(void *ctx)
{
    return ((cf_ctx *)ctx)->pixels;
}

void cf_context_close(void *ctx)
{
    cf_ctx *c = ctx;
    if (!c)
        return;
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(c->osmesa);
    free(c->pixels);
    free(c);
}

/* ---- the contexts renders run in ----------------------------------------- */

/* llvmpipe compiles its shaders per context, and that compilation was most
 * of a render's cost; so a process keeps a context lit by litgl and runs
 * each of litgl's renders between glPushAttrib(GL_ALL_ATTRIB_BITS) /
 * glPushClientAttrib and their pops, taken in the context's default state:
 * each render starts from GL's defaults, as in a fresh context (the
 * matrices, outside the attribute groups, are loaded by every render).
 * Mesa's renders get a fresh context each (cf_fresh_mesa): Mesa's answer
 * where it departs can depend on the calls before (sweep seed 216, colour
 * material on GL_BACK, differed after a pop), and its shaders are compiled
 * per lighting state anyway.  A caller may keep Mesa's context too
 * (kept[1], LITGL_BYPASS set once).  With cf_fresh_contexts every render
 * gets a new context: the same answers, checked by the meson test
 * conformance-contexts. */
bool cf_fresh_contexts, cf_fresh_mesa = true, cf_phong;
/* < 0: no --shading/--tolerance given, litgl's own setting (LITGL_SHADING) stands */
float cf_tolerance = -1;

static cf_ctx *kept[2]; /* [0] litgl, [1] Mesa */

void cf_render_release(void)
{
    for (int k = 0; k < 2; k++) {
        cf_context_close(kept[k]);
        kept[k] = NULL;
    }
}

static void set_lighter(enum cf_lighter who)
{
    static const GLint precision[] = {LITGL_FLOAT, LITGL_DOUBLE, LITGL_FAST};
    if (who == CF_MESA)
        litglParameteri(LITGL_BYPASS, GL_TRUE);
    else
        litglParameteri(LITGL_PRECISION, precision[who]);
    if (who != CF_MESA) /* every time: a kept context keeps the last model */
        litglParameteri(LITGL_SPECULAR, cf_phong ? LITGL_PHONG : LITGL_BLINN);
#ifdef LITGL_SHADING /* the refinement room's controls (issue 11), where built */
    if (who != CF_MESA && cf_tolerance >= 0) {
        litglParameteri(LITGL_SHADING, cf_tolerance > 0 ? LITGL_ADAPTIVE : LITGL_VERTEX);
        if (cf_tolerance > 0)
            litglParameterf(LITGL_TOLERANCE, cf_tolerance);
    }
#endif
}

void *cf_render_begin(enum cf_lighter who, int w, int h)
{
    if (cf_fresh_contexts || (who == CF_MESA && cf_fresh_mesa)) {
        cf_ctx *c = cf_context_open(w, h);
        if (c)
            set_lighter(who);
        return c;
    }
    int k = who == CF_MESA;
    if (kept[k] && (kept[k]->w != w || kept[k]->h != h)) {
        cf_context_close(kept[k]);
        kept[k] = NULL;
    }
    if (!kept[k]) {
        kept[k] = cf_context_open(w, h);
        if (!kept[k])
            return NULL;
        if (k)
            litglParameteri(LITGL_BYPASS, GL_TRUE);
    } else if (!OSMesaMakeCurrent(kept[k]->osmesa, kept[k]->pixels, GL_UNSIGNED_BYTE, kept[k]->w, kept[k]->h)) {
        return NULL;
    }
    if (!k)
        set_lighter(who);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; i++)
        ;
    return kept[k];
}

void cf_render_end(void *c)
{
    if (c != kept[0] && c != kept[1]) {
        cf_context_close(c);
        return;
    }
    glPopClientAttrib();
    glPopAttrib();
}

unsigned cf_driver_departures(void)
{
    return strstr(renderer, "softpipe") ? CF_DEP_ALL & ~(unsigned)CF_DEP_POW00 : CF_DEP_ALL;
}

const char *cf_renderer(void)
{
    return renderer;
}

const char *cf_lighter_name(enum cf_lighter l)
{
    static const char *names[] = {"litgl-float", "litgl-double", "litgl-fast", "mesa"};
    return names[l];
}

/* ---- the view ------------------------------------------------------------ */

typedef struct view {
    double l, r, b, t, n, f; /* glOrtho / glFrustum arguments */
} view;

static void eye_of(const float mv[16], const float p[4], double e[4])
{
    for (int r = 0; r < 4; r++)
        e[r] = (double)mv[r] * p[0] + (double)mv[4 + r] * p[1] + (double)mv[8 + r] * p[2] +
               (double)mv[12 + r] * p[3];
}

/* Orthographic: the eye-space bounding box of the finite vertices, with a
 * margin.  Perspective: a 90-degree frustum (the rows that use it keep
 * their vertices inside it). */
static void view_of(const cf_case *c, view *v)
{
    if (c->st.perspective) {
        *v = (view){-1, 1, -1, 1, 0.25, 1e4};
        return;
    }
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = 0; i < c->mesh.n; i++) {
        double e[4];
        eye_of(c->st.mv, c->mesh.pos + 4 * i, e);
        if (!(isfinite(e[0]) && isfinite(e[1]) && isfinite(e[2]) && isfinite(e[3])) || e[3] == 0)
            continue;
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], e[k] / e[3]);
            hi[k] = fmax(hi[k], e[k] / e[3]);
        }
    }
    if (!(lo[0] <= hi[0])) { /* no finite vertex */
        for (int k = 0; k < 3; k++) {
            lo[k] = -1;
            hi[k] = 1;
        }
    }
    double pad[3];
    double size = fmax(fmax(hi[0] - lo[0], hi[1] - lo[1]), hi[2] - lo[2]);
    if (!(size > 0))
        size = fmax(fabs(lo[0]) + fabs(lo[1]) + fabs(lo[2]), 1.0);
    for (int k = 0; k < 3; k++)
        pad[k] = 0.05 * size + 0.05 * (hi[k] - lo[k]);
    v->l = lo[0] - pad[0];
    v->r = hi[0] + pad[0];
    v->b = lo[1] - pad[1];
    v->t = hi[1] + pad[1];
    v->n = -(hi[2] + pad[2]);
    v->f = -(lo[2] - pad[2]);
}

static void window_of(const view *v, const double e[4], double w[2])
{
    double x = e[0] / e[3], y = e[1] / e[3];
    w[0] = (x - v->l) / (v->r - v->l) * CF_VIEWPORT;
    w[1] = (y - v->b) / (v->t - v->b) * CF_VIEWPORT;
}

/* ---- issuing the case ---------------------------------------------------- */

static void draw_point(const cf_case *c, size_t i)
{
    const cf_mesh *m = &c->mesh;
    glPassThrough((GLfloat)i);
    switch (c->path) {
    case CF_IMMEDIATE:
        glBegin(GL_POINTS);
        if (c->per_vertex_color)
            glColor4fv(m->col + 4 * i);
        glNormal3fv(m->nrm + 3 * i);
        glVertex4fv(m->pos + 4 * i);
        glEnd();
        break;
    case CF_ARRAYS: glDrawArrays(GL_POINTS, (GLint)i, 1); break;
    case CF_ELEMENTS: {
        GLuint one = (GLuint)i;
        glDrawElements(GL_POINTS, 1, GL_UNSIGNED_INT, &one);
        break;
    }
    }
}

/* A raster position lit like a vertex: its colour is fed back by an empty
 * bitmap (GL_BITMAP_TOKEN). */
static void draw_raster(const cf_case *c, size_t i)
{
    const cf_mesh *m = &c->mesh;
    glPassThrough((GLfloat)i);
    if (c->per_vertex_color)
        glColor4fv(m->col + 4 * i);
    glNormal3fv(m->nrm + 3 * i);
    glRasterPos4fv(m->pos + 4 * i);
    glBitmap(0, 0, 0, 0, 0, 0, NULL);
}

/* The vertex as the degenerate corner of an auto-normal patch. */
static void draw_pole(const cf_case *c, size_t i)
{
    const cf_mesh *m = &c->mesh;
    float cp[48];
    cf_pole_patch(m->pos + 4 * i, m->nrm + 3 * i, cp);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, cp);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glPassThrough((GLfloat)i);
    if (c->per_vertex_color)
        glColor4fv(m->col + 4 * i);
    glBegin(GL_POINTS);
    glEvalCoord2f(0.5f, 0.0f);
    glEnd();
}

/* Triangles: each one twice, once in each winding, so every vertex is
 * seen on a front-facing and on a back-facing polygon. */
static void draw_triangles(const cf_case *c)
{
    const cf_mesh *m = &c->mesh;
    size_t ni = 6 * m->ntri;
    unsigned *idx = malloc(ni * sizeof *idx);
    for (size_t t = 0; t < m->ntri; t++) {
        const unsigned *s = m->idx + 3 * t;
        unsigned *d = idx + 6 * t;
        d[0] = s[0], d[1] = s[1], d[2] = s[2];
        d[3] = s[0], d[4] = s[2], d[5] = s[1];
    }
    if (c->path == CF_IMMEDIATE) {
        glBegin(GL_TRIANGLES);
        for (size_t k = 0; k < ni; k++) {
            unsigned v = idx[k];
            if (c->per_vertex_color)
                glColor4fv(m->col + 4 * v);
            glNormal3fv(m->nrm + 3 * v);
            glVertex4fv(m->pos + 4 * v);
        }
        glEnd();
    } else if (c->path == CF_ELEMENTS) {
        glDrawElements(GL_TRIANGLES, (GLsizei)ni, GL_UNSIGNED_INT, idx);
    } else {
        /* De-indexed copies for glDrawArrays. */
        float *p = malloc(ni * 4 * sizeof(float)), *n = malloc(ni * 3 * sizeof(float));
        float *col = malloc(ni * 4 * sizeof(float));
        for (size_t k = 0; k < ni; k++) {
            memcpy(p + 4 * k, m->pos + 4 * idx[k], 4 * sizeof(float));
            memcpy(n + 3 * k, m->nrm + 3 * idx[k], 3 * sizeof(float));
            memcpy(col + 4 * k, m->col + 4 * idx[k], 4 * sizeof(float));
        }
        glVertexPointer(4, GL_FLOAT, 0, p);
        glNormalPointer(GL_FLOAT, 0, n);
        if (c->per_vertex_color)
            glColorPointer(4, GL_FLOAT, 0, col);
        glDrawArrays(GL_TRIANGLES, 0, (GLsizei)ni);
        free(p);
        free(n);
        free(col);
    }
    free(idx);
}

void (*cf_after_state_hook)(void *);
void *cf_after_state_arg;

void cf_apply_and_draw(const cf_case *c)
{
    const cf_state *s = &c->st;
    view v;
    view_of(c, &v);
    glViewport(0, 0, CF_VIEWPORT, CF_VIEWPORT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (s->perspective) {
        glFrustum(v.l, v.r, v.b, v.t, v.n, v.f);
        /* Points at infinity (w = 0) lie beyond any far plane: without
         * depth clamping the clipper drops them before feedback. */
        glEnable(GL_DEPTH_CLAMP_LITGL_CONF);
    }
    else
        glOrtho(v.l, v.r, v.b, v.t, v.n, v.f);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(s->light_mv);
    cf_state d;
    cf_state_defaults(&d);
    bool mini = c->minimal_calls;
    /* minimal_calls: a parameter equal to its default is not issued. */
    for (int i = 0; i < CF_LIGHTS; i++)
        ls_apply_light(i, &s->light[i], mini ? &d.light[i] : NULL);
    ls_apply_material(GL_FRONT, &s->material[0], mini ? &d.material[0] : NULL);
    ls_apply_material(GL_BACK, &s->material[1], mini ? &d.material[1] : NULL);
    if (!mini || memcmp(s->scene_ambient, d.scene_ambient, sizeof d.scene_ambient))
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s->scene_ambient);
    if (!mini || s->local_viewer)
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s->local_viewer);
    if (!mini || s->two_side)
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s->two_side);
    if (!mini || s->separate_specular)
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                      s->separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    if (s->color_material) {
        glColorMaterial(s->cm_face, s->cm_mode);
        glEnable(GL_COLOR_MATERIAL);
    }
    if (s->normalize)
        glEnable(GL_NORMALIZE);
    if (s->rescale)
        glEnable(GL_RESCALE_NORMAL);
    if (!mini) {
        glShadeModel(GL_SMOOTH);
        glDisable(GL_CULL_FACE);
    }
    glEnable(GL_LIGHTING);
    glLoadMatrixf(s->mv);
    if (cf_after_state_hook)
        cf_after_state_hook(cf_after_state_arg);

    const cf_mesh *m = &c->mesh;
    if (c->path != CF_IMMEDIATE) {
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glVertexPointer(4, GL_FLOAT, 0, m->pos);
        glNormalPointer(GL_FLOAT, 0, m->nrm);
        if (c->per_vertex_color) {
            glEnableClientState(GL_COLOR_ARRAY);
            glColorPointer(4, GL_FLOAT, 0, m->col);
        }
    }
    for (size_t i = 0; c->prim != CF_TRIANGLES && i < m->n; i++) {
        if (c->prim == CF_POINTS)
            draw_point(c, i);
        else if (c->prim == CF_RASTER)
            draw_raster(c, i);
        else
            draw_pole(c, i);
    }
    if (c->prim == CF_TRIANGLES)
        draw_triangles(c);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
}

/* ---- feedback back into colours ------------------------------------------ */

static bool finite_color(const cf_fbvert *v)
{
    return isfinite(v->r) && isfinite(v->g) && isfinite(v->b) && isfinite(v->a);
}

static void record(cf_colors *out, size_t vi, int face, const cf_fbvert *v)
{
    float rgba[4] = {v->r, v->g, v->b, v->a};
    if (!finite_color(v))
        out->nonfinite++;
    if (out->seen[vi][face]) {
        for (int k = 0; k < 4; k++)
            out->spread = fmax(out->spread, fabs((double)rgba[k] - out->rgba[vi][face][k]));
        return;
    }
    out->seen[vi][face] = 1;
    memcpy(out->rgba[vi][face], rgba, sizeof rgba);
}

static long nearest(const double (*win)[2], size_t n, const cf_fbvert *v)
{
    long best = -1;
    double bd = 0.5; /* pixels: sweep vertices are >= 10 pixels apart */
    for (size_t i = 0; i < n; i++) {
        double d = fabs(win[i][0] - v->x) + fabs(win[i][1] - v->y);
        if (d < bd) {
            bd = d;
            best = (long)i;
        }
    }
    return best;
}

static void parse(const cf_case *c, const GLfloat *fb, int len, cf_colors *out)
{
    double (*win)[2] = NULL;
    view v;
    if (c->prim == CF_TRIANGLES) {
        view_of(c, &v);
        win = malloc(c->mesh.n * sizeof *win);
        for (size_t i = 0; i < c->mesh.n; i++) {
            double e[4];
            eye_of(c->st.mv, c->mesh.pos + 4 * i, e);
            window_of(&v, e, win[i]);
        }
    }
    long tag = -1;
    cf_fbvert poly[64];
    for (int i = 0; i < len;) {
        int token = (int)fb[i++], nv;
        switch (token) {
        case GL_PASS_THROUGH_TOKEN: tag = (long)fb[i++]; continue;
        case GL_POINT_TOKEN: case GL_BITMAP_TOKEN: case GL_DRAW_PIXEL_TOKEN: case GL_COPY_PIXEL_TOKEN: nv = 1; break;
        case GL_LINE_TOKEN: case GL_LINE_RESET_TOKEN: nv = 2; break;
        case GL_POLYGON_TOKEN: nv = (int)fb[i++]; break;
        default: fprintf(stderr, "litgl-conform: bad feedback token %d\n", token); free(win); return;
        }
        int keep = nv < 64 ? nv : 64;
        for (int k = 0; k < nv; k++, i += 7)
            if (k < keep)
                memcpy(&poly[k], fb + i, sizeof(cf_fbvert));
        if (c->prim != CF_TRIANGLES) {
            GLenum want = c->prim == CF_RASTER ? GL_BITMAP_TOKEN : GL_POINT_TOKEN;
            if (token == (int)want && tag >= 0 && (size_t)tag < c->mesh.n)
                record(out, (size_t)tag, 0, &poly[0]);
            else
                out->unmatched++;
            continue;
        }
        if (token != GL_POLYGON_TOKEN || keep < 3) {
            out->unmatched += (size_t)keep;
            continue;
        }
        double area = 0;
        for (int k = 0; k < keep; k++) {
            const cf_fbvert *a = &poly[k], *b = &poly[(k + 1) % keep];
            area += (double)a->x * b->y - (double)b->x * a->y;
        }
        if (area == 0)
            continue; /* degenerate on screen: facing undefined */
        int face = area > 0 ? 0 : 1;
        for (int k = 0; k < keep; k++) {
            long vi = nearest((const double (*)[2])win, c->mesh.n, &poly[k]);
            if (vi < 0)
                out->unmatched++;
            else
                record(out, (size_t)vi, face, &poly[k]);
        }
    }
    free(win);
}

int cf_render_colors(const cf_case *c, enum cf_lighter who, cf_colors *out)
{
    memset(out, 0, sizeof *out);
    out->n = c->mesh.n;
    out->rgba = calloc(out->n + 1, sizeof *out->rgba);
    out->seen = calloc(out->n + 1, sizeof *out->seen);
    if (!out->rgba || !out->seen)
        return -1;
    cf_ctx *ctx = cf_render_begin(who, CF_VIEWPORT, CF_VIEWPORT);
    if (!ctx)
        return -1;
    size_t cap = c->prim != CF_TRIANGLES ? 12 * c->mesh.n + 64 : 2 * (6 * c->mesh.ntri) * 23 + 64;
    GLfloat *fb = malloc(cap * sizeof(GLfloat));
    glFeedbackBuffer((GLsizei)cap, GL_3D_COLOR, fb);
    glRenderMode(GL_FEEDBACK);
    cf_apply_and_draw(c);
    out->error = glGetError();
    int len = glRenderMode(GL_RENDER);
    if (len < 0) {
        fprintf(stderr, "litgl-conform: %s: feedback buffer overflow\n", c->name);
        len = 0;
    }
    parse(c, fb, len, out);
    free(fb);
    cf_render_end(ctx);
    return 0;
}

void cf_colors_free(cf_colors *c)
{
    free(c->rgba);
    free(c->seen);
    memset(c, 0, sizeof *c);
}

/* Each vertex as a one-pixel point in render mode: the pixel is the
 * rasterizer's colour sum, primary + secondary (separate specular), which
 * feedback does not show.  rgb[i] is vertex i's pixel (-1 when the point
 * fell outside the viewport). */
int cf_render_pixels(const cf_case *c, enum cf_lighter who, int (*rgb)[3])
{
    cf_case p = *c;
    p.prim = CF_POINTS;
    cf_ctx *ctx = cf_render_begin(who, CF_VIEWPORT, CF_VIEWPORT);
    if (!ctx)
        return -1;
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glPointSize(1);
    cf_apply_and_draw(&p);
    glFinish();
    view v;
    view_of(&p, &v);
    const unsigned char *px = cf_context_pixels(ctx);
    for (size_t i = 0; i < p.mesh.n; i++) {
        double e[4], w[2];
        eye_of(p.st.mv, p.mesh.pos + 4 * i, e);
        window_of(&v, e, w);
        /* The point's pixel: of the 3x3 around where it should land, the
         * one drawn (alpha > 0; the clear colour has alpha 0). */
        int x0 = (int)floor(w[0]), y0 = (int)floor(w[1]), best = 0;
        rgb[i][0] = rgb[i][1] = rgb[i][2] = -1;
        for (int y = y0 - 1; y <= y0 + 1; y++)
            for (int x = x0 - 1; x <= x0 + 1; x++) {
                if (x < 0 || y < 0 || x >= CF_VIEWPORT || y >= CF_VIEWPORT)
                    continue;
                const unsigned char *q = px + 4 * ((size_t)y * CF_VIEWPORT + (size_t)x);
                if (q[3] > best) {
                    best = q[3];
                    for (int k = 0; k < 3; k++)
                        rgb[i][k] = q[k];
                }
            }
    }
    cf_render_end(ctx);
    return 0;
}
