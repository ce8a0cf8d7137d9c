/* The small-draw scene: what CAD viewers, gears and plots do -- many small
 * objects, each with its own matrix and material.  N objects of V
 * vertices (a cube's triangles for V = 36), each drawn inside
 * glPushMatrix / glTranslate / glRotate / glScale / glPopMatrix with a
 * glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE) of its own; two
 * directional specular lights, GL_NORMALIZE, depth test.  Three paths: a
 * glDrawArrays per object, glBegin/glEnd per object, and one display list
 * (glBegin/glEnd inside) called per object; each lit by litgl, lit by
 * Mesa (LITGL_BYPASS) and unlit by Mesa, interleaved in one run.
 *
 * Timed in CPU time of the drawing thread with llvmpipe's rasterizer
 * threads off (LP_NUM_THREADS=0, set by the driver before any context
 * exists), so that rasterization counts and the figure is one core's.
 * After the timings the last frame of litgl and of Mesa (lit) are compared
 * byte by byte. */
#define _POSIX_C_SOURCE 200809L

#include <GL/osmesa.h>

#include <GL/litgl.h>

#include <math.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench.h"

const char *const bench_small_path_names[SMALL_PATH_COUNT] = {"arrays", "immediate", "display list"};
const char *const bench_small_mode_names[SMALL_MODE_COUNT] = {"litgl lit", "Mesa lit", "Mesa unlit"};

typedef struct small_mesh {
    int count;
    float *pos, *nrm; /* 3 per vertex */
} small_mesh;

/* One face of the unit cube split into k x k quads, two triangles each:
 * face f has normal +-axis (f / 2, sign by f % 2). */
static void cube_face(small_mesh *m, int f, int k, int *at, int max)
{
    int axis = f / 2;
    float sign = f % 2 ? -1.0f : 1.0f;
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    static const int corner[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
    for (int i = 0; i < k; i++)
        for (int j = 0; j < k; j++)
            for (int c = 0; c < 6 && *at < max; c++) {
                int cu = corner[sign > 0 ? c : 5 - c][0], cv = corner[sign > 0 ? c : 5 - c][1];
                float *p = m->pos + 3 * *at, *n = m->nrm + 3 * *at;
                p[axis] = 0.5f * sign;
                p[u] = -0.5f + (float)(i + cu) / (float)k;
                p[v] = -0.5f + (float)(j + cv) / (float)k;
                n[0] = n[1] = n[2] = 0.0f;
                n[axis] = sign;
                ++*at;
            }
}

/* V vertices of a cube tessellated finely enough (V = 36: the plain
 * cube), cut at V. */
static int small_mesh_make(small_mesh *m, int vertices)
{
    int k = 1;
    while (36 * k * k < vertices)
        k++;
    m->count = vertices - vertices % 3;
    m->pos = malloc((size_t)m->count * 3 * sizeof(float));
    m->nrm = malloc((size_t)m->count * 3 * sizeof(float));
    if (!m->pos || !m->nrm)
        return -1;
    int at = 0;
    for (int f = 0; f < 6; f++)
        cube_face(m, f, k, &at, m->count);
    return 0;
}

typedef struct small_ctx {
    OSMesaContext ctx;
    unsigned char *pixels;
    GLuint list;
} small_ctx;

static void draw_object(const small_mesh *m, int path, GLuint list)
{
    if (path == SMALL_ARRAYS) {
        glDrawArrays(GL_TRIANGLES, 0, m->count);
    } else if (path == SMALL_IMMEDIATE) {
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < m->count; i++) {
            glNormal3fv(m->nrm + 3 * i);
            glVertex3fv(m->pos + 3 * i);
        }
        glEnd();
    } else {
        glCallList(list);
    }
}

static void small_state(int w, int h, bool lit)
{
    glViewport(0, 0, w, h);
    glClearColor(0, 0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);
    if (lit)
        glEnable(GL_LIGHTING);
    else
        glDisable(GL_LIGHTING);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static const GLfloat l0[4] = {0.5f, 0.8f, 1.0f, 0.0f}, l1[4] = {-0.7f, -0.2f, 0.6f, 0.0f};
    static const GLfloat white[4] = {1, 1, 1, 1}, warm[4] = {0.6f, 0.5f, 0.4f, 1}, grey[4] = {0.1f, 0.1f, 0.1f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, l0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT1, GL_POSITION, l1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_SPECULAR, warm);
    glLightfv(GL_LIGHT1, GL_AMBIENT, grey);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    static const GLfloat spec[4] = {0.7f, 0.7f, 0.7f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
    glColor3f(0.8f, 0.3f, 0.2f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* The objects on a grid in front of the eye, each turned and scaled its
 * own way, with a colour of its own. */
static void small_frame_draw(const small_mesh *m, int objects, int path, GLuint list)
{
    int side = (int)ceil(sqrt((double)objects));
    float cell = 16.0f / (float)side;
    for (int i = 0; i < objects; i++) {
        int gx = i % side, gy = i / side;
        GLfloat colour[4] = {0.3f + 0.7f * (float)(i % 7) / 6.0f, 0.3f + 0.7f * (float)(i % 5) / 4.0f,
                             0.3f + 0.7f * (float)(i % 3) / 2.0f, 1.0f};
        glPushMatrix();
        glTranslatef(-8.0f + cell * ((float)gx + 0.5f), -8.0f + cell * ((float)gy + 0.5f),
                     -20.0f - (float)(i % 4));
        glRotatef(17.0f * (float)i, 0.3f, 1.0f, 0.2f);
        glScalef(0.6f * cell, 0.6f * cell, 0.6f * cell);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, colour);
        draw_object(m, path, list);
        glPopMatrix();
    }
}

static int small_ctx_make(small_ctx *c, const small_mesh *m, int mode, int w, int h)
{
    c->pixels = malloc((size_t)w * h * 4);
    c->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!c->pixels || !c->ctx || !OSMesaMakeCurrent(c->ctx, c->pixels, GL_UNSIGNED_BYTE, w, h))
        return -1;
    if (mode != SMALL_LITGL)
        litglParameteri(LITGL_BYPASS, GL_TRUE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, m->pos);
    glNormalPointer(GL_FLOAT, 0, m->nrm);
    c->list = glGenLists(1);
    glNewList(c->list, GL_COMPILE);
    draw_object(m, SMALL_IMMEDIATE, 0);
    glEndList();
    return glGetError() == GL_NO_ERROR ? 0 : -1;
}

__attribute__((noinline)) static double small_frame(small_ctx *c, const small_mesh *m, int objects, int path, int mode, int w, int h)
{
    OSMesaMakeCurrent(c->ctx, c->pixels, GL_UNSIGNED_BYTE, w, h);
    double t0 = bench_cpu();
    small_state(w, h, mode != SMALL_MESA_UNLIT);
    small_frame_draw(m, objects, path, c->list);
    glFinish();
    return (bench_cpu() - t0) * 1e3;
}

/* Bytes that differ between litgl's and Mesa's last lit frame, and the
 * largest difference. */
static void small_compare(const small_ctx *a, const small_ctx *b, int w, int h, long *bytes, int *max)
{
    *bytes = 0;
    *max = 0;
    for (size_t i = 0; i < (size_t)w * h * 4; i++) {
        int d = abs((int)a->pixels[i] - (int)b->pixels[i]);
        *bytes += d != 0;
        *max = d > *max ? d : *max;
    }
}

/* LITGL_BENCH_SMALL_DUMP=FILE: the last frame of the one mode drawn
 * (LITGL_BENCH_SMALL_ONLY) written raw, RGBA, so that a change to litgl
 * can be checked to leave the image's bytes as they were. */
static void small_dump(const small_ctx *ctx, int only, int w, int h)
{
    const char *path = getenv("LITGL_BENCH_SMALL_DUMP");
    if (!path || only < 0 || only >= SMALL_MODE_COUNT)
        return;
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(ctx[only].pixels, 4, (size_t)w * h, f) != (size_t)w * h)
        fprintf(stderr, "litgl-bench: cannot write %s\n", path);
    if (f)
        fclose(f);
}

int bench_small(const bench_options *o, bench_small_results *r)
{
    int w = o->quick ? 64 : 256, h = w;
    int objects = o->small_objects > 0 ? o->small_objects : o->quick ? 50 : 5000;
    int vertices = o->small_vertices >= 3 ? o->small_vertices : 36;
#ifdef __GLIBC__
    mallopt(M_TRIM_THRESHOLD, 1 << 30); /* as frame.c's keep_freed_memory */
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
    small_mesh m;
    if (small_mesh_make(&m, vertices))
        return -1;
    r->objects = objects;
    r->vertices = m.count;
    small_ctx ctx[SMALL_MODE_COUNT];
    for (int k = 0; k < SMALL_MODE_COUNT; k++)
        if (small_ctx_make(&ctx[k], &m, k, w, h)) {
            fprintf(stderr, "litgl-bench: cannot set up an OSMesa context for the small-draw scene\n");
            return -1;
        }
    double *t = malloc((size_t)o->reps * SMALL_MODE_COUNT * sizeof *t);
    if (!t)
        return -1;
    /* For profiles: LITGL_BENCH_SMALL_ONLY=k draws mode k alone (0 litgl,
     * 1 Mesa lit, 2 Mesa unlit; the others read 0), and
     * LITGL_BENCH_SMALL_PATH=p path p alone (0 arrays, 1 immediate, 2 list). */
    const char *only_env = getenv("LITGL_BENCH_SMALL_ONLY"), *path_env = getenv("LITGL_BENCH_SMALL_PATH");
    int only = only_env ? atoi(only_env) : -1, only_path = path_env ? atoi(path_env) : -1;
    for (int p = 0; p < SMALL_PATH_COUNT; p++) {
        if (only_path >= 0 && p != only_path)
            continue;
        for (int k = 0; k < SMALL_MODE_COUNT; k++)
            if (only < 0 || only == k)
                small_frame(&ctx[k], &m, objects, p, k, w, h); /* warm-up */
        for (int rep = 0; rep < o->reps; rep++)
            for (int k = 0; k < SMALL_MODE_COUNT; k++)
                t[k * o->reps + rep] = only < 0 || only == k ? small_frame(&ctx[k], &m, objects, p, k, w, h) : 0;
        for (int k = 0; k < SMALL_MODE_COUNT; k++)
            r->ms[p][k] = bench_median(t + k * o->reps, o->reps);
        if (only >= 0)
            continue;
        small_frame(&ctx[SMALL_LITGL], &m, objects, p, SMALL_LITGL, w, h);
        small_frame(&ctx[SMALL_MESA_LIT], &m, objects, p, SMALL_MESA_LIT, w, h);
        small_compare(&ctx[SMALL_LITGL], &ctx[SMALL_MESA_LIT], w, h, &r->differing_bytes[p], &r->max_difference[p]);
    }
    free(t);
    small_dump(ctx, only, w, h);
    for (int k = 0; k < SMALL_MODE_COUNT; k++) {
        OSMesaMakeCurrent(ctx[k].ctx, ctx[k].pixels, GL_UNSIGNED_BYTE, w, h);
        glDeleteLists(ctx[k].list, 1);
        OSMesaDestroyContext(ctx[k].ctx);
        free(ctx[k].pixels);
    }
    free(m.pos);
    free(m.nrm);
    return 0;
}

/* llvmpipe reads LP_NUM_THREADS when the process's first context is
 * made, and the other frames want its rasterizer threads: so in a full run
 * the scene runs in a child process forked before any context exists. */
static int small_in_child(const bench_options *o, bench_small_results *r)
{
    int fd[2];
    if (pipe(fd) != 0)
        return -1;
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0)
        return -1;
    if (pid == 0) {
        close(fd[0]);
        setenv("LP_NUM_THREADS", "0", 0);
        int rc = bench_small(o, r);
        ssize_t n = rc == 0 ? write(fd[1], r, sizeof *r) : -1;
        _exit(n == (ssize_t)sizeof *r ? 0 : 1);
    }
    close(fd[1]);
    ssize_t got = 0;
    while (got < (ssize_t)sizeof *r) {
        ssize_t n = read(fd[0], (char *)r + got, sizeof *r - (size_t)got);
        if (n <= 0)
            break;
        got += n;
    }
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    return got == (ssize_t)sizeof *r && WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : -1;
}

int bench_small_section(const bench_options *o, bench_csv *csv, bench_small_results *r)
{
    memset(r, 0, sizeof *r);
    int rc;
    if (o->small_only) {
        setenv("LP_NUM_THREADS", "0", 0);
        rc = bench_small(o, r);
    } else {
        rc = small_in_child(o, r);
    }
    if (rc) {
        fprintf(stderr, "litgl-bench: the small-draw scene failed\n");
        return -1;
    }
    char subject[96];
    snprintf(subject, sizeof subject, "small draws, %d x %d vertices", r->objects, r->vertices);
    for (int p = 0; p < SMALL_PATH_COUNT; p++) {
        for (int k = 0; k < SMALL_MODE_COUNT; k++)
            bench_csv_row(csv, "small", subject, bench_small_mode_names[k], bench_small_path_names[p], "",
                          "frame_cpu_ms", r->ms[p][k]);
        bench_csv_row(csv, "small", subject, "litgl lit vs Mesa lit", bench_small_path_names[p], "",
                      "differing_bytes", (double)r->differing_bytes[p]);
    }
    return 0;
}

void bench_small_print(const bench_options *o, const bench_small_results *r)
{
    printf("\nSmall draws: %d objects of %d vertices, 256x256, LP_NUM_THREADS=%s, CPU ms per frame "
           "(median of %d, modes interleaved)\n",
           r->objects, r->vertices, getenv("LP_NUM_THREADS") && o->small_only ? getenv("LP_NUM_THREADS") : "0",
           o->reps);
    printf("| path | Mesa unlit | Mesa lit | litgl lit | litgl / Mesa lit | image: bytes differing (max) |\n"
           "| --- | --- | --- | --- | --- | --- |\n");
    for (int p = 0; p < SMALL_PATH_COUNT; p++)
        printf("| %s | %.2f | %.2f | %.2f | %.2f | %ld (%d) |\n", bench_small_path_names[p],
               r->ms[p][SMALL_MESA_UNLIT], r->ms[p][SMALL_MESA_LIT], r->ms[p][SMALL_LITGL],
               r->ms[p][SMALL_LITGL] / r->ms[p][SMALL_MESA_LIT], r->differing_bytes[p], r->max_difference[p]);
}
