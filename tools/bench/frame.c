/* Whole frames through OSMesa: litgl lit (fast, float, double), Mesa lit
 * and unlit (litgl bypassed: every call forwarded untouched), and litgl
 * forwarding an unlit scene; the Phong oracle of the 8-light sphere; the
 * overlap prototype.  GL calls bind to litgl (linked ahead of OSMesa). */
#define _POSIX_C_SOURCE 200809L

#include <GL/osmesa.h>

#include <GL/litgl.h>

#include <math.h>
#include <pthread.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "common/image.h"
#include "common/scene.h"

const char *const bench_mode_names[MODE_COUNT] = {
    "litgl fast", "litgl float", "litgl double", "Mesa lit", "Mesa unlit", "litgl unlit",
};
const char *const bench_scene_names[SCENE_COUNT] = {"sphere, 8 lights", "teapots", "bunny"};

#define HALF_NEAR 0.42 /* the sphere scene's frustum half-height at z = -1 */

typedef struct frame_ctx {
    OSMesaContext ctx;
    unsigned char *pixels;
} frame_ctx;

static void light_from_env(GLenum light, const lgl_light_params *l)
{
    GLfloat v[4];
#define PUT4(pname, src)                                                                            \
    do {                                                                                            \
        for (int k = 0; k < 4; k++)                                                                 \
            v[k] = (GLfloat)(src)[k];                                                               \
        glLightfv(light, pname, v);                                                                 \
    } while (0)
    PUT4(GL_AMBIENT, l->ambient);
    PUT4(GL_DIFFUSE, l->diffuse);
    PUT4(GL_SPECULAR, l->specular);
    PUT4(GL_POSITION, l->position);
#undef PUT4
    GLfloat s[3] = {(GLfloat)l->spot_direction[0], (GLfloat)l->spot_direction[1], (GLfloat)l->spot_direction[2]};
    glLightfv(light, GL_SPOT_DIRECTION, s);
    glLightf(light, GL_SPOT_CUTOFF, (GLfloat)l->spot_cutoff);
    glLightf(light, GL_SPOT_EXPONENT, (GLfloat)l->spot_exponent);
    glLightf(light, GL_CONSTANT_ATTENUATION, (GLfloat)l->attenuation[0]);
    glLightf(light, GL_LINEAR_ATTENUATION, (GLfloat)l->attenuation[1]);
    glLightf(light, GL_QUADRATIC_ATTENUATION, (GLfloat)l->attenuation[2]);
    glEnable(light);
}

static void material(const float *a, const float *d, const float *s, float shininess)
{
    glMaterialfv(GL_FRONT, GL_AMBIENT, a);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
    glMaterialfv(GL_FRONT, GL_SPECULAR, s);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

static void common_state(int w, int h, bool lit)
{
    for (int i = 0; i < 8; i++)
        glDisable((GLenum)(GL_LIGHT0 + i));
    glViewport(0, 0, w, h);
    glClearColor(0, 0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);
    if (lit)
        glEnable(GL_LIGHTING);
    else
        glDisable(GL_LIGHTING);
    glColor3f(0.8f, 0.3f, 0.2f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* The 8-light sphere: bench_config_env(CONFIG_EIGHT) in GL. */
static void draw_sphere8(const tc_mesh *m, int w, int h, bool lit, bool draw)
{
    lgl_env e;
    bench_config_env(&e, CONFIG_EIGHT);
    common_state(w, h, lit);
    double aspect = (double)w / h;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-HALF_NEAR * aspect, HALF_NEAR * aspect, -HALF_NEAR, HALF_NEAR, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    for (int i = 0; i < 8; i++)
        light_from_env((GLenum)(GL_LIGHT0 + i), &e.light[i]);
    const lgl_material_params *mp = &e.material[0];
    float a[4], d[4], s[4];
    for (int k = 0; k < 4; k++)
        a[k] = (float)mp->ambient[k], d[k] = (float)mp->diffuse[k], s[k] = (float)mp->specular[k];
    material(a, d, s, (float)mp->shininess);
    glTranslatef(0, 0, -3);
    if (draw)
        tc_mesh_draw(m, false);
}

/* The teapots and the bunny: tools/common/scene.c's lights, projection
 * and objects, litgl-render's pictures. */
static void draw_scene(const tc_scene *sc, int w, int h, bool lit)
{
    common_state(w, h, lit);
    tc_scene_rig_apply(tc_scene_rig(sc->kind));
    tc_scene_projection(sc->kind, w, h);
    tc_scene_draw(sc, NULL, NULL);
}

static int make_ctx(frame_ctx *f, int mode, int w, int h)
{
    f->pixels = malloc((size_t)w * h * 4);
    f->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!f->pixels || !f->ctx || !OSMesaMakeCurrent(f->ctx, f->pixels, GL_UNSIGNED_BYTE, w, h))
        return -1;
    if (mode == MODE_MESA_LIT || mode == MODE_MESA_UNLIT)
        litglParameteri(LITGL_BYPASS, GL_TRUE);
    static const GLint precision[3] = {LITGL_FAST, LITGL_FLOAT, LITGL_DOUBLE};
    if (mode <= MODE_LITGL_DOUBLE)
        litglParameteri(LITGL_PRECISION, precision[mode]);
    return glGetError() == GL_NO_ERROR ? 0 : -1;
}

typedef struct scenes {
    tc_mesh sphere;
    tc_scene teapots, bunny;
} scenes;

static double frame(frame_ctx *f, const scenes *s, int scene, int mode, int w, int h)
{
    OSMesaMakeCurrent(f->ctx, f->pixels, GL_UNSIGNED_BYTE, w, h);
    bool lit = mode != MODE_MESA_UNLIT && mode != MODE_LITGL_UNLIT;
    double t0 = bench_wall();
    if (scene == SCENE_SPHERE8)
        draw_sphere8(&s->sphere, w, h, lit, true);
    else
        draw_scene(scene == SCENE_TEAPOTS ? &s->teapots : &s->bunny, w, h, lit);
    glFinish();
    return (bench_wall() - t0) * 1e3;
}

/* ---- the per-pixel oracle --------------------------------------------- */

/* The 8-light sphere evaluated per pixel: the exact surface point and
 * normal under each pixel centre, lit by the double reference (Phong
 * shading).  Compared on the pixels whose centre hits a sphere of radius
 * 0.98, so that the silhouette's rasterization does not count. */
static void image_error(const unsigned char *px, int w, int h, double *mean, double *max)
{
    lgl_env e;
    bench_config_env(&e, CONFIG_EIGHT);
    double aspect = (double)w / h, sum = 0, worst = 0;
    long count = 0;
    for (int j = 0; j < h; j++) {
        for (int i = 0; i < w; i++) {
            double d[3] = {((i + 0.5) / w * 2 - 1) * HALF_NEAR * aspect, ((j + 0.5) / h * 2 - 1) * HALF_NEAR, -1};
            double a = d[0] * d[0] + d[1] * d[1] + 1, b = -2 * (-3 * d[2]);
            if (b * b - 4 * a * (9 - 0.98 * 0.98) < 0)
                continue;
            double t = (-b - sqrt(b * b - 4 * a * 8)) / (2 * a);
            double obj[4] = {t * d[0], t * d[1], t * d[2] + 3, 1}, n[3] = {obj[0], obj[1], obj[2]};
            lgl_ref_result r;
            lgl_reference_light(&e, obj, n, NULL, &r);
            const unsigned char *p = px + 4 * ((size_t)j * w + i); /* OSMesa rows are bottom-up */
            for (int c = 0; c < 3; c++) {
                double diff = fabs(r.front[c] * 255 - p[c]);
                sum += diff;
                worst = fmax(worst, diff);
            }
            count++;
        }
    }
    *mean = count ? sum / (3.0 * count) : 0;
    *max = worst;
}

/* ---- the overlap prototype --------------------------------------------- */

/* The 8-light sphere drawn the way litgl draws it -- light a range of
 * vertices through lgl_light_batch, hand Mesa the colours with lighting off
 * -- in chunks of triangles, serially and with the next chunk lit on a
 * second thread while Mesa draws the current one. */
typedef struct overlap_job {
    const lgl_plan *plan;
    const float *soa; /* x y z nx ny nz, vertex_count each */
    size_t count, v0, v1;
    float *colours;
} overlap_job;

static void *light_job(void *arg)
{
    overlap_job *j = arg;
    const float *s = j->soa;
    size_t n = j->count, v0 = j->v0;
    lgl_vertex_batch in = {.count = j->v1 - j->v0, .x = s + v0, .y = s + n + v0, .z = s + 2 * n + v0,
                           .nx = s + 3 * n + v0, .ny = s + 4 * n + v0, .nz = s + 5 * n + v0};
    lgl_lit_batch out = {.front = j->colours + 4 * v0};
    lgl_light_batch(j->plan, &in, &out);
    return NULL;
}

static double overlap_frame(frame_ctx *f, const tc_mesh *m, const lgl_plan *plan, const float *soa,
                            float *colours[2], const size_t *chunk_t, const size_t *chunk_v, int chunks,
                            bool threaded, int w, int h)
{
    OSMesaMakeCurrent(f->ctx, f->pixels, GL_UNSIGNED_BYTE, w, h);
    double t0 = bench_wall();
    draw_sphere8(m, w, h, false, false); /* the state, unlit: litgl's emission path */
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, m->positions);
    overlap_job jobs[2];
    pthread_t worker;
    jobs[0] = (overlap_job){plan, soa, m->vertex_count, chunk_v[0], chunk_v[1], colours[0]};
    light_job(&jobs[0]);
    for (int c = 0; c < chunks; c++) {
        bool next = c + 1 < chunks, started = false;
        overlap_job *j = &jobs[(c + 1) % 2];
        if (next) {
            *j = (overlap_job){plan, soa, m->vertex_count, chunk_v[2 * c + 2], chunk_v[2 * c + 3],
                               colours[(c + 1) % 2]};
            started = threaded && pthread_create(&worker, NULL, light_job, j) == 0;
        }
        /* chunk c, lit already, while chunk c + 1 is lit beside it */
        glColorPointer(4, GL_FLOAT, 0, colours[c % 2]);
        glDrawElements(GL_TRIANGLES, (GLsizei)(3 * (chunk_t[c + 1] - chunk_t[c])), GL_UNSIGNED_INT,
                       m->indices + 3 * chunk_t[c]);
        if (started)
            pthread_join(worker, NULL);
        else if (next)
            light_job(j);
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glFinish();
    return (bench_wall() - t0) * 1e3;
}

static void overlap(const bench_options *o, bench_csv *csv, bench_results *r, frame_ctx *f, const tc_mesh *m)
{
    static lgl_plan plan;
    lgl_env e;
    bench_config_env(&e, CONFIG_EIGHT);
    e.modelview[14] = -3;
    lgl_plan_compile(&plan, &e, LGL_PRECISION_FLOAT);
    size_t n = m->vertex_count, tris = m->triangle_count;
    float *soa = malloc(n * 6 * sizeof(float));
    float *colours[2] = {malloc(n * 4 * sizeof(float)), malloc(n * 4 * sizeof(float))};
    size_t per = o->quick ? 256 : 32768; /* triangles per chunk */
    int chunks = (int)((tris + per - 1) / per);
    size_t *chunk_t = malloc((size_t)(chunks + 1) * sizeof *chunk_t);
    size_t *chunk_v = malloc((size_t)chunks * 2 * sizeof *chunk_v);
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < 3; k++) {
            soa[k * n + i] = m->positions[3 * i + k];
            soa[(3 + k) * n + i] = m->normals[3 * i + k];
        }
    for (int c = 0; c <= chunks; c++)
        chunk_t[c] = (size_t)c * per < tris ? (size_t)c * per : tris;
    for (int c = 0; c < chunks; c++) {
        size_t lo = n, hi = 0;
        for (size_t t = 3 * chunk_t[c]; t < 3 * chunk_t[c + 1]; t++) {
            lo = m->indices[t] < lo ? m->indices[t] : lo;
            hi = m->indices[t] > hi ? m->indices[t] : hi;
        }
        chunk_v[2 * c] = lo, chunk_v[2 * c + 1] = hi + 1;
    }
    double *ts = malloc((size_t)o->reps * sizeof *ts), *tt = malloc((size_t)o->reps * sizeof *tt);
    for (int k = 0; k < o->reps; k++) {
        ts[k] = overlap_frame(f, m, &plan, soa, colours, chunk_t, chunk_v, chunks, false, o->width, o->height);
        tt[k] = overlap_frame(f, m, &plan, soa, colours, chunk_t, chunk_v, chunks, true, o->width, o->height);
    }
    r->overlap_serial_ms = bench_median(ts, o->reps);
    r->overlap_threaded_ms = bench_median(tt, o->reps);
    bench_csv_row(csv, "overlap", bench_scene_names[SCENE_SPHERE8], "prototype serial", "float", "", "frame_ms",
                  r->overlap_serial_ms);
    bench_csv_row(csv, "overlap", bench_scene_names[SCENE_SPHERE8], "prototype overlapped", "float", "",
                  "frame_ms", r->overlap_threaded_ms);
    free(ts), free(tt), free(soa), free(colours[0]), free(colours[1]), free(chunk_t), free(chunk_v);
}

/* ---- the frames --------------------------------------------------------- */

/* llvmpipe bins each frame's triangles into blocks it frees when the frame
 * is done; glibc then hands the top of its heap back to the kernel, and the
 * next frame faults it in again page by page -- up to a fifth of a
 * 1.2 M-vertex frame, falling on whichever mode's allocations happen to sit
 * below the top of the heap, not on the work a mode does.  The frames are
 * measured with freed memory kept (no trimming, blocks up to 32 MiB from
 * the heap), the same for every mode. */
static void keep_freed_memory(void)
{
#ifdef __GLIBC__
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
}

/* One scene in one mode, FRAMES frames after a warm-up, nothing else: for
 * whole-process CPU figures of litgl against Mesa (bench-frame,
 * frame_probe.c), each mode in a process of its own. */
int bench_frame_probe(const bench_options *o, int scene, int mode, int frames)
{
    keep_freed_memory();
    scenes s = {0};
    tc_err err;
    tc_scene_options to = {.kind = scene == SCENE_TEAPOTS ? TC_SCENE_TEAPOTS : TC_SCENE_BUNNY, .data_dir = o->data};
    int rc = scene == SCENE_SPHERE8 ? tc_mesh_sphere(2 * 775, 775, 1.0f, &s.sphere, &err)
                                    : tc_scene_load(scene == SCENE_TEAPOTS ? &s.teapots : &s.bunny, &to, &err);
    frame_ctx f;
    if (rc || make_ctx(&f, mode, o->width, o->height)) {
        fprintf(stderr, "bench-frame: %s\n", rc ? err.msg : "cannot set up an OSMesa context");
        return -1;
    }
    for (int k = 0; k <= frames; k++)
        frame(&f, &s, scene, mode, o->width, o->height);
    OSMesaDestroyContext(f.ctx);
    free(f.pixels);
    if (scene == SCENE_SPHERE8)
        tc_mesh_free(&s.sphere);
    else
        tc_scene_free(scene == SCENE_TEAPOTS ? &s.teapots : &s.bunny);
    return 0;
}

int bench_frames(const bench_options *o, bench_csv *csv, bench_results *r)
{
    keep_freed_memory();
    scenes s;
    tc_err err;
    int stacks = o->quick ? 24 : 775; /* 2 x 775 x 774 = 1.2 M vertices */
    tc_scene_options to = {.kind = TC_SCENE_TEAPOTS, .tess = o->quick ? 4 : 0, .data_dir = o->data};
    tc_scene_options bo = {.kind = TC_SCENE_BUNNY, .data_dir = o->data};
    if (tc_mesh_sphere(2 * stacks, stacks, 1.0f, &s.sphere, &err) || tc_scene_load(&s.teapots, &to, &err) ||
        tc_scene_load(&s.bunny, &bo, &err)) {
        fprintf(stderr, "litgl-bench: %s\n", err.msg);
        return -1;
    }
    r->scene_vertices[SCENE_SPHERE8] = (long)s.sphere.vertex_count;
    r->scene_vertices[SCENE_TEAPOTS] = 24 * (long)s.teapots.mesh.vertex_count;
    r->scene_vertices[SCENE_BUNNY] = (long)s.bunny.mesh.vertex_count;
    frame_ctx ctx[MODE_COUNT];
    for (int m = 0; m < MODE_COUNT; m++)
        if (make_ctx(&ctx[m], m, o->width, o->height)) {
            fprintf(stderr, "litgl-bench: cannot set up an OSMesa context for %s\n", bench_mode_names[m]);
            return -1;
        }
    double *t = malloc((size_t)o->reps * MODE_COUNT * sizeof *t);
    for (int sc = 0; sc < SCENE_COUNT; sc++) {
        for (int m = 0; m < MODE_COUNT; m++)
            frame(&ctx[m], &s, sc, m, o->width, o->height); /* warm-up: plans, caches, JIT */
        for (int k = 0; k < o->reps; k++)
            for (int m = 0; m < MODE_COUNT; m++)
                t[m * o->reps + k] = frame(&ctx[m], &s, sc, m, o->width, o->height);
        for (int m = 0; m < MODE_COUNT; m++) {
            r->frame_ms[sc][m] = bench_median(t + m * o->reps, o->reps);
            bench_csv_row(csv, "frame", bench_scene_names[sc], bench_mode_names[m], "", "", "frame_ms",
                          r->frame_ms[sc][m]);
        }
        if (sc != SCENE_SPHERE8)
            continue;
        /* the image of the last frame of each mode against the oracle */
        char path[4096];
        for (int m = 0; m < MODE_COUNT; m++) {
            if (m == MODE_MESA_UNLIT || m == MODE_LITGL_UNLIT)
                continue;
            frame(&ctx[m], &s, sc, m, o->width, o->height);
            image_error(ctx[m].pixels, o->width, o->height, &r->image_error_mean[m], &r->image_error_max[m]);
            bench_csv_row(csv, "trade", bench_scene_names[sc], bench_mode_names[m], "", "",
                          "image_error_mean_levels", r->image_error_mean[m]);
            bench_csv_row(csv, "trade", bench_scene_names[sc], bench_mode_names[m], "", "",
                          "image_error_max_levels", r->image_error_max[m]);
            if (m == MODE_LITGL_FLOAT || m == MODE_MESA_LIT) {
                tc_image img = {o->width, o->height, 4, true, ctx[m].pixels};
                snprintf(path, sizeof path, "%s/bench-sphere8-%s.png", o->out,
                         m == MODE_MESA_LIT ? "mesa" : "litgl");
                if (tc_image_write(path, &img, 3, &err))
                    fprintf(stderr, "litgl-bench: %s\n", err.msg);
            }
        }
    }
    overlap(o, csv, r, &ctx[MODE_MESA_UNLIT], &s.sphere);
    free(t);
    for (int m = 0; m < MODE_COUNT; m++) {
        OSMesaDestroyContext(ctx[m].ctx);
        free(ctx[m].pixels);
    }
    tc_mesh_free(&s.sphere);
    tc_scene_free(&s.teapots);
    tc_scene_free(&s.bunny);
    return 0;
}
