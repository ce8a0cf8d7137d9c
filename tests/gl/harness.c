/* GL-level test harness (see harness.h). */
#define GL_GLEXT_PROTOTYPES 1
#include "harness.h"

#include <GL/litgl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { T_VIEWPORT = 64 };

int t_failures;
GLint t_precision;

void t_lit_view(void)
{
    glMatrixMode(GL_PROJECTION);
    glOrtho(-2, 2, -2, 2, -20, 20);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -5);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
}

void t_set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

void t_scene_defaults(t_scene *s, const char *name)
{
    memset(s, 0, sizeof *s);
    s->name = name;
    for (int i = 0; i < 8; i++)
        ls_light_defaults(&s->light[i], i);
    s->light[0].on = true;
    ls_material_defaults(&s->front);
    ls_material_defaults(&s->back);
    t_set4(s->scene_ambient, 0.2f, 0.2f, 0.2f, 1);
    s->cm_face = GL_FRONT_AND_BACK;
    s->cm_mode = GL_AMBIENT_AND_DIFFUSE;
    for (int i = 0; i < 16; i++)
        s->modelview[i] = (i % 5 == 0) ? 1.0f : 0.0f;
    s->modelview[14] = -5.0f; /* the sphere in front of the eye */
    s->path = T_ELEMENTS;
    s->primitive = GL_TRIANGLES;
    s->shade_model = GL_SMOOTH;
    s->view_scale = 1.5;
}

static void copy4d(double d[4], const float s[4])
{
    for (int i = 0; i < 4; i++)
        d[i] = s[i];
}

void t_scene_env(const t_scene *s, lgl_env *env)
{
    lgl_env_defaults(env);
    for (int i = 0; i < 8; i++)
        ls_light_env(&s->light[i], NULL, &env->light[i]);
    ls_material_env(&s->front, &env->material[0]);
    ls_material_env(&s->back, &env->material[1]);
    copy4d(env->scene_ambient, s->scene_ambient);
    env->local_viewer = s->local_viewer;
    env->two_side = s->two_side;
    env->separate_specular = s->separate_specular;
    env->color_material = s->color_material;
    env->cm_faces = ls_cm_faces(s->cm_face);
    env->cm_mode = ls_cm_mode(s->cm_mode);
    env->normalize = s->normalize;
    env->rescale_normal = s->rescale;
    for (int i = 0; i < 16; i++)
        env->modelview[i] = s->modelview[i];
}

void t_mesh_sphere(t_mesh *m, int slices, int stacks)
{
    m->nverts = (size_t)(slices + 1) * (size_t)(stacks + 1);
    m->nindices = (size_t)slices * (size_t)stacks * 6;
    m->pos = malloc(m->nverts * 3 * sizeof(float));
    m->nrm = malloc(m->nverts * 3 * sizeof(float));
    m->col = malloc(m->nverts * 4 * sizeof(float));
    m->idx = malloc(m->nindices * sizeof(unsigned));
    size_t v = 0;
    for (int j = 0; j <= stacks; j++) {
        double phi = 3.14159265358979 * (0.02 + 0.96 * j / stacks); /* skip the exact poles */
        for (int i = 0; i <= slices; i++, v++) {
            double th = 2 * 3.14159265358979 * i / slices;
            float p[3] = {(float)(sin(phi) * cos(th)), (float)cos(phi), (float)(sin(phi) * sin(th))};
            memcpy(m->pos + 3 * v, p, sizeof p);
            memcpy(m->nrm + 3 * v, p, sizeof p);
            float *c = m->col + 4 * v;
            t_set4(c, 0.5f + 0.5f * p[0], 0.5f + 0.5f * p[1], 0.5f - 0.5f * p[2], 0.6f + 0.4f * p[0]);
        }
    }
    size_t k = 0;
    for (int j = 0; j < stacks; j++)
        for (int i = 0; i < slices; i++) {
            unsigned a = (unsigned)(j * (slices + 1) + i), b = a + 1, c = a + (unsigned)slices + 1, d = c + 1;
            unsigned t[6] = {a, c, b, b, c, d};
            memcpy(m->idx + k, t, sizeof t);
            k += 6;
        }
}

void t_mesh_free(t_mesh *m)
{
    free(m->pos);
    free(m->nrm);
    free(m->col);
    free(m->idx);
    memset(m, 0, sizeof *m);
}

typedef struct t_ctx {
    OSMesaContext osmesa;
    unsigned char *buffer;
} t_ctx;

void *t_context_open(int w, int h)
{
    t_ctx *c = calloc(1, sizeof *c);
    c->osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    c->buffer = calloc((size_t)w * (size_t)h, 4);
    if (!c->osmesa || !OSMesaMakeCurrent(c->osmesa, c->buffer, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "cannot create an OSMesa context\n");
        exit(2);
    }
    return c;
}

void t_context_close(void *ctx)
{
    t_ctx *c = ctx;
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(c->osmesa);
    free(c->buffer);
    free(c);
}

static void draw_mesh(const t_scene *s, const t_mesh *m)
{
    bool points = s->primitive == GL_POINTS;
    if (s->path == T_IMMEDIATE) {
        glBegin(s->primitive);
        size_t n = points ? m->nverts : m->nindices;
        for (size_t k = 0; k < n; k++) {
            size_t v = points ? k : m->idx[k];
            if (s->per_vertex_color)
                glColor4fv(m->col + 4 * v);
            glNormal3fv(m->nrm + 3 * v);
            glVertex3fv(m->pos + 3 * v);
        }
        glEnd();
        return;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, m->pos);
    glNormalPointer(GL_FLOAT, 0, m->nrm);
    if (s->per_vertex_color) {
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(4, GL_FLOAT, 0, m->col);
    }
    if (points || s->path == T_ARRAYS) {
        if (points) {
            glDrawArrays(GL_POINTS, 0, (GLsizei)m->nverts);
        } else {
            /* De-index into a flat array for glDrawArrays. */
            float *p = malloc(m->nindices * 3 * sizeof(float)), *nn = malloc(m->nindices * 3 * sizeof(float));
            float *c = malloc(m->nindices * 4 * sizeof(float));
            for (size_t k = 0; k < m->nindices; k++) {
                memcpy(p + 3 * k, m->pos + 3 * m->idx[k], 3 * sizeof(float));
                memcpy(nn + 3 * k, m->nrm + 3 * m->idx[k], 3 * sizeof(float));
                memcpy(c + 4 * k, m->col + 4 * m->idx[k], 4 * sizeof(float));
            }
            glVertexPointer(3, GL_FLOAT, 0, p);
            glNormalPointer(GL_FLOAT, 0, nn);
            if (s->per_vertex_color)
                glColorPointer(4, GL_FLOAT, 0, c);
            glDrawArrays(GL_TRIANGLES, 0, (GLsizei)m->nindices);
            free(p);
            free(nn);
            free(c);
        }
    } else if (s->path == T_ELEMENTS) {
        glDrawElements(GL_TRIANGLES, (GLsizei)m->nindices, GL_UNSIGNED_INT, m->idx);
    } else {
        /* Narrower index types (the mesh must be small enough for bytes). */
        bool bytes = s->path == T_ELEMENTS_UBYTE;
        size_t size = bytes ? 1 : 2;
        unsigned char *idx = malloc(m->nindices * size);
        for (size_t k = 0; k < m->nindices; k++) {
            if (bytes) {
                idx[k] = (unsigned char)m->idx[k];
            } else {
                unsigned short v = (unsigned short)m->idx[k];
                memcpy(idx + 2 * k, &v, 2);
            }
        }
        glDrawElements(GL_TRIANGLES, (GLsizei)m->nindices, bytes ? GL_UNSIGNED_BYTE : GL_UNSIGNED_SHORT, idx);
        free(idx);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
}

void t_scene_draw(const t_scene *s, const t_mesh *m)
{
    double v = s->view_scale;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-v, v, -v, v, -20.0 * v, 20.0 * v);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < 8; i++)
        ls_apply_light(i, &s->light[i], NULL);
    ls_apply_material(GL_FRONT, &s->front, NULL);
    ls_apply_material(GL_BACK, &s->back, NULL);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s->scene_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s->local_viewer);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s->two_side);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, s->separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    if (s->color_material) {
        glColorMaterial(s->cm_face, s->cm_mode);
        glEnable(GL_COLOR_MATERIAL);
    }
    if (s->normalize)
        glEnable(GL_NORMALIZE);
    if (s->rescale)
        glEnable(GL_RESCALE_NORMAL);
    glShadeModel(s->shade_model);
    glEnable(GL_LIGHTING);
    glLoadMatrixf(s->modelview);
    draw_mesh(s, m);
}

static void parse_feedback(const GLfloat *fb, int n, t_feedback *out)
{
    out->prims = calloc((size_t)n / 8 + 1, sizeof *out->prims);
    out->count = 0;
    for (int i = 0; i < n;) {
        int token = (int)fb[i++], nv;
        switch (token) {
        case GL_POINT_TOKEN: case GL_BITMAP_TOKEN: case GL_DRAW_PIXEL_TOKEN: case GL_COPY_PIXEL_TOKEN: nv = 1; break;
        case GL_LINE_TOKEN: case GL_LINE_RESET_TOKEN: nv = 2; break;
        case GL_POLYGON_TOKEN: nv = (int)fb[i++]; break;
        case GL_PASS_THROUGH_TOKEN: i++; continue;
        default: fprintf(stderr, "bad feedback token %d\n", token); return;
        }
        t_fbprim *p = &out->prims[out->count++];
        p->n = nv > 12 ? 12 : nv;
        for (int k = 0; k < nv; k++, i += 7)
            if (k < 12)
                memcpy(&p->v[k], fb + i, sizeof(t_fbvert));
    }
}

struct scene_call {
    const t_scene *s;
    const t_mesh *m;
};

static void draw_scene_call(void *p)
{
    const struct scene_call *sc = p;
    t_scene_draw(sc->s, sc->m);
}

bool t_feedback_scene(const t_scene *s, const t_mesh *m, bool mesa, t_feedback *out)
{
    struct scene_call sc = {s, m};
    bool ok = t_feedback_run(draw_scene_call, &sc, mesa, out);
    if (!ok)
        fprintf(stderr, "%s: feedback failed\n", s->name);
    return ok;
}

bool t_feedback_run(void (*fn)(void *), void *user, bool mesa, t_feedback *out)
{
    void *ctx = t_context_open(T_VIEWPORT, T_VIEWPORT);
    if (mesa)
        litglParameteri(LITGL_BYPASS, GL_TRUE);
    else if (t_precision)
        litglParameteri(LITGL_PRECISION, t_precision);
    int cap = 1 << 21;
    GLfloat *fb = malloc((size_t)cap * sizeof(GLfloat));
    glFeedbackBuffer(cap, GL_3D_COLOR, fb);
    glRenderMode(GL_FEEDBACK);
    fn(user);
    int n = glRenderMode(GL_RENDER);
    GLenum err = glGetError();
    if (err != GL_NO_ERROR)
        fprintf(stderr, "GL error 0x%x\n", err);
    parse_feedback(fb, n < 0 ? 0 : n, out);
    free(fb);
    t_context_close(ctx);
    return n > 0 && err == GL_NO_ERROR;
}

void t_feedback_free(t_feedback *f)
{
    free(f->prims);
    memset(f, 0, sizeof *f);
}

static int cmp_vert_pos(const t_fbvert *a, const t_fbvert *b)
{
    const float pa[3] = {a->x, a->y, a->z}, pb[3] = {b->x, b->y, b->z};
    for (int k = 0; k < 3; k++)
        if (pa[k] != pb[k])
            return pa[k] < pb[k] ? -1 : 1;
    return 0;
}

static int cmp_vert_qsort(const void *a, const void *b) { return cmp_vert_pos(a, b); }

/* A primitive's key: its vertices sorted by position. */
static void prim_key(const t_fbprim *p, t_fbprim *key)
{
    *key = *p;
    qsort(key->v, (size_t)key->n, sizeof(t_fbvert), cmp_vert_qsort);
}

static int cmp_prim(const void *a, const void *b)
{
    const t_fbprim *x = a, *y = b;
    if (x->n != y->n)
        return x->n - y->n;
    for (int k = 0; k < x->n; k++) {
        int c = cmp_vert_pos(&x->v[k], &y->v[k]);
        if (c)
            return c;
    }
    /* Same geometry (a two-sided pair): order by colour. */
    return x->v[0].r < y->v[0].r ? -1 : x->v[0].r > y->v[0].r;
}

static double color_diff(const t_fbvert *a, const t_fbvert *b)
{
    double d = fabs(a->r - b->r);
    d = fmax(d, fabs(a->g - b->g));
    d = fmax(d, fabs(a->b - b->b));
    return fmax(d, fabs(a->a - b->a));
}

double t_feedback_compare(const t_feedback *a, const t_feedback *b)
{
    if (a->count != b->count) {
        fprintf(stderr, "  primitive count %zu vs %zu\n", a->count, b->count);
        return -1;
    }
    t_fbprim *ka = malloc(a->count * sizeof *ka), *kb = malloc(b->count * sizeof *kb);
    for (size_t i = 0; i < a->count; i++) {
        prim_key(&a->prims[i], &ka[i]);
        prim_key(&b->prims[i], &kb[i]);
    }
    qsort(ka, a->count, sizeof *ka, cmp_prim);
    qsort(kb, b->count, sizeof *kb, cmp_prim);
    double worst = 0;
    for (size_t i = 0; i < a->count && worst >= 0; i++) {
        if (ka[i].n != kb[i].n) {
            worst = -1;
            break;
        }
        for (int k = 0; k < ka[i].n; k++) {
            if (fabsf(ka[i].v[k].x - kb[i].v[k].x) > 1e-3f || fabsf(ka[i].v[k].y - kb[i].v[k].y) > 1e-3f) {
                fprintf(stderr, "  geometry differs at primitive %zu\n", i);
                worst = -1;
                break;
            }
            worst = fmax(worst, color_diff(&ka[i].v[k], &kb[i].v[k]));
        }
    }
    free(ka);
    free(kb);
    return worst;
}

double t_reference_points(const t_scene *scene, const t_mesh *m, bool mesa)
{
    t_scene s = *scene;
    s.primitive = GL_POINTS;
    if (s.path == T_ELEMENTS)
        s.path = T_ARRAYS;
    t_feedback fb;
    if (!t_feedback_scene(&s, m, mesa, &fb) || fb.count != m->nverts) {
        fprintf(stderr, "  %s: %zu points for %zu vertices\n", s.name, fb.count, m->nverts);
        t_feedback_free(&fb);
        return -1;
    }
    lgl_env env;
    t_scene_env(&s, &env);
    double worst = 0;
    for (size_t i = 0; i < m->nverts; i++) {
        double p[4] = {m->pos[3 * i], m->pos[3 * i + 1], m->pos[3 * i + 2], 1};
        double n[3] = {m->nrm[3 * i], m->nrm[3 * i + 1], m->nrm[3 * i + 2]};
        double c[4] = {1, 1, 1, 1};
        if (s.per_vertex_color)
            for (int k = 0; k < 4; k++)
                c[k] = m->col[4 * i + k];
        lgl_ref_result r;
        lgl_reference_light(&env, p, n, c, &r);
        t_fbvert want = {0, 0, 0, (float)r.front[0], (float)r.front[1], (float)r.front[2], (float)r.front[3]};
        worst = fmax(worst, color_diff(&fb.prims[i].v[0], &want));
    }
    t_feedback_free(&fb);
    return worst;
}

long long t_lit_vertices(void)
{
    long long n = 0;
    litglGetInteger64v(LITGL_LIT_VERTICES, &n);
    return n;
}

/* Window coordinates of a mesh vertex, as GL computes them for the scene. */
static void window_of(const t_scene *s, const float p[3], double w[3])
{
    const float *m = s->modelview;
    double e[4];
    for (int r = 0; r < 4; r++)
        e[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
    double v = s->view_scale, n = -20.0 * v, f = 20.0 * v;
    double ndc[3] = {e[0] / v / e[3], e[1] / v / e[3], (-2.0 / (f - n) * e[2] - (f + n) / (f - n)) / e[3]};
    w[0] = (ndc[0] + 1) * 0.5 * T_VIEWPORT;
    w[1] = (ndc[1] + 1) * 0.5 * T_VIEWPORT;
    w[2] = (ndc[2] + 1) * 0.5;
}

static long nearest_vertex(const double (*win)[3], size_t n, const t_fbvert *v)
{
    long best = -1;
    double bd = 1e-2;
    for (size_t i = 0; i < n; i++) {
        double d = fabs(win[i][0] - v->x) + fabs(win[i][1] - v->y) + fabs(win[i][2] - v->z);
        if (d < bd) {
            bd = d;
            best = (long)i;
        }
    }
    return best;
}

double t_reference_triangles(const t_scene *scene, const t_mesh *m, bool mesa)
{
    t_scene s = *scene;
    s.primitive = GL_TRIANGLES;
    t_feedback fb;
    if (!t_feedback_scene(&s, m, mesa, &fb)) {
        t_feedback_free(&fb);
        return -1;
    }
    double (*win)[3] = malloc(m->nverts * sizeof *win);
    for (size_t i = 0; i < m->nverts; i++)
        window_of(&s, m->pos + 3 * i, win[i]);
    lgl_env env;
    t_scene_env(&s, &env);
    double worst = 0;
    for (size_t p = 0; p < fb.count && worst >= 0; p++) {
        const t_fbprim *pr = &fb.prims[p];
        if (pr->n < 3)
            continue;
        double area = 0;
        for (int k = 0; k < pr->n; k++) {
            const t_fbvert *a = &pr->v[k], *b = &pr->v[(k + 1) % pr->n];
            area += (double)a->x * b->y - (double)b->x * a->y;
        }
        if (area == 0)
            continue; /* degenerate: facing undefined */
        bool back = s.two_side && area < 0;
        for (int k = 0; k < pr->n; k++) {
            long i = nearest_vertex((const double (*)[3])win, m->nverts, &pr->v[k]);
            if (i < 0) {
                worst = -1;
                break;
            }
            double op[4] = {m->pos[3 * i], m->pos[3 * i + 1], m->pos[3 * i + 2], 1};
            double on[3] = {m->nrm[3 * i], m->nrm[3 * i + 1], m->nrm[3 * i + 2]};
            double oc[4] = {1, 1, 1, 1};
            if (s.per_vertex_color)
                for (int c = 0; c < 4; c++)
                    oc[c] = m->col[4 * i + c];
            lgl_ref_result r;
            lgl_reference_light(&env, op, on, oc, &r);
            const double *want = back ? r.back : r.front;
            t_fbvert w = {0, 0, 0, (float)want[0], (float)want[1], (float)want[2], (float)want[3]};
            if (s.shade_model == GL_FLAT)
                continue; /* the provoking vertex's colour: checked against Mesa instead */
            worst = fmax(worst, color_diff(&pr->v[k], &w));
        }
    }
    free(win);
    t_feedback_free(&fb);
    return worst;
}

GLuint t_vertex_program(const char *vs_src)
{
    GLuint vs = glCreateShader(GL_VERTEX_SHADER);
    glShaderSource(vs, 1, &vs_src, NULL);
    glCompileShader(vs);
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    T_CHECK(ok, "GLSL program links");
    return p;
}

void t_lit_ortho(bool color_material)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat pos[4] = {0.3f, 0.2f, 1, 0}, spec[4] = {1, 1, 1, 1}, diff[4] = {0.8f, 0.5f, 0.2f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diff);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10);
    if (color_material)
        glEnable(GL_COLOR_MATERIAL);
    glClear(GL_COLOR_BUFFER_BIT);
}
