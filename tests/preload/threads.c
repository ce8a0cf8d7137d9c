/* preload-threads: two threads, each with its own context, draw different
 * lit pictures at the same time, again and again; every picture must be
 * the one its thread draws alone.  Run under ThreadSanitizer (a TSan build
 * of litgl and of this program) it also shows the two never share mutable
 * state.
 *
 *   preload-threads --api osmesa|egl [--frames N] [--size WxH] [--share-buffers]
 *
 * --share-buffers (OSMesa): both threads' contexts share objects with a
 * third one, which made a buffer object holding a sphere; every picture
 * also has that sphere, which each thread first writes into the shared
 * buffer again (the same bytes) with glBufferSubData.  The threads then
 * read and write litgl's one copy of the buffer at the same time: under
 * ThreadSanitizer this shows the copy is locked (with the lock taken out,
 * TSan reports the race between glBufferSubData and the lit draw).
 *
 * litgl must be in the process (linked, or LD_PRELOAD): the program asks
 * it for its statistics and fails if litgl lit nothing. */
#define _GNU_SOURCE
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>
#include <dlfcn.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "egl_setup.h"
#include "prog.h"

enum { THREADS = 2 };

/* The buffer object of --share-buffers: a sphere of N x N quads as
 * triangles, positions that are also the normals. */
enum { SPHERE_N = 48, SPHERE_VERTICES = SPHERE_N * SPHERE_N * 6 };
static float sphere[SPHERE_VERTICES * 3];

static void make_sphere(void)
{
    static const int corner[6][2] = {{0, 0}, {1, 1}, {1, 0}, {0, 0}, {0, 1}, {1, 1}};
    int k = 0;
    for (int i = 0; i < SPHERE_N; i++)
        for (int j = 0; j < SPHERE_N; j++)
            for (int c = 0; c < 6; c++, k++) {
                double t = M_PI * (i + corner[c][0]) / SPHERE_N, p = 2 * M_PI * (j + corner[c][1]) / SPHERE_N;
                sphere[k * 3 + 0] = (float)(0.4 * sin(t) * cos(p));
                sphere[k * 3 + 1] = (float)(0.4 * cos(t));
                sphere[k * 3 + 2] = (float)(0.4 * sin(t) * sin(p));
            }
}

/* Rewrite the shared buffer and draw it lit, over the scene just drawn;
 * one-sided, so that litgl may light it on a second thread while the
 * backend draws (LITGL_OVERLAP, src/vertex/overlap.c). */
static void draw_shared_sphere(const lit_gl *gl, GLuint buffer)
{
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof sphere, sphere);
    gl->LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    gl->Enable(GL_LIGHTING);
    gl->EnableClientState(GL_VERTEX_ARRAY);
    gl->EnableClientState(GL_NORMAL_ARRAY);
    gl->VertexPointer(3, GL_FLOAT, 0, NULL);
    gl->NormalPointer(GL_FLOAT, 0, NULL);
    gl->DrawArrays(GL_TRIANGLES, 0, SPHERE_VERTICES);
    gl->DisableClientState(GL_NORMAL_ARRAY);
    gl->DisableClientState(GL_VERTEX_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    gl->Disable(GL_LIGHTING);
}

typedef struct job {
    const char *api;
    const egl_fns *egl;
    const egl_setup *es;
    int width, height, variant, iterations;
    const unsigned char *expected; /* NULL: produce it */
    unsigned char *picture;        /* the last picture drawn */
    int mismatches;
    bool failed;
    pthread_barrier_t *start;
    OSMesaContext share; /* --share-buffers: the context with the buffer */
    GLuint buffer;
} job;

typedef struct binding {
    OSMesaContext osmesa;
    unsigned char *buffer;
    EGLContext egl_ctx;
    EGLSurface egl_surface;
} binding;

static bool bind_context(job *j, binding *b)
{
    memset(b, 0, sizeof *b);
    if (strcmp(j->api, "osmesa") == 0) {
        b->buffer = malloc((size_t)j->width * (size_t)j->height * 4);
        b->osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, j->share);
        return b->buffer && b->osmesa && OSMesaMakeCurrent(b->osmesa, b->buffer, GL_UNSIGNED_BYTE, j->width, j->height);
    }
    return egl_setup_context(j->egl, j->es, EGL_NO_CONTEXT, j->width, j->height, &b->egl_ctx, &b->egl_surface) &&
           j->egl->MakeCurrent(j->es->dpy, b->egl_surface, b->egl_surface, b->egl_ctx);
}

static void unbind_context(job *j, binding *b)
{
    if (strcmp(j->api, "osmesa") == 0) {
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        if (b->osmesa)
            OSMesaDestroyContext(b->osmesa);
        free(b->buffer);
        return;
    }
    j->egl->MakeCurrent(j->es->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    j->egl->DestroySurface(j->es->dpy, b->egl_surface);
    j->egl->DestroyContext(j->es->dpy, b->egl_ctx);
}

static void *run(void *arg)
{
    job *j = arg;
    binding b;
    lit_gl gl;
    if (!bind_context(j, &b) || !lit_gl_load(&gl, prog_direct_lookup, NULL)) {
        fprintf(stderr, "FAIL: thread for variant %d cannot bind a context\n", j->variant);
        j->failed = true;
    }
    if (j->start)
        pthread_barrier_wait(j->start);
    size_t bytes = (size_t)j->width * (size_t)j->height * 4;
    for (int i = 0; i < j->iterations && !j->failed; i++) {
        lit_scene_draw(&gl, j->width, j->height, j->variant);
        if (j->buffer)
            draw_shared_sphere(&gl, j->buffer);
        free(j->picture);
        j->picture = prog_read(&gl, j->width, j->height);
        if (!j->picture)
            j->failed = true;
        else if (j->expected && memcmp(j->picture, j->expected, bytes) != 0)
            j->mismatches++;
    }
    unbind_context(j, &b);
    return NULL;
}

static long long lit_vertices(void)
{
    void (*get)(GLenum, long long *) = (void (*)(GLenum, long long *))dlsym(RTLD_DEFAULT, "litglGetInteger64v");
    long long v = -1;
    if (get)
        get(0x1F9020 /* LITGL_LIT_VERTICES */, &v);
    return v;
}

int main(int argc, char **argv)
{
    prog_options o;
    int status = prog_parse(argc, argv, &o, " --api osmesa|egl [--frames ITERATIONS]");
    if (status >= 0)
        return status;
    status = 0;
    if (!o.api || (strcmp(o.api, "osmesa") != 0 && strcmp(o.api, "egl") != 0)) {
        fprintf(stderr, "preload-threads: --api osmesa or egl\n");
        return 2;
    }
    if (lit_vertices() < 0) {
        fprintf(stderr, "FAIL: litgl is not in the process (link it or LD_PRELOAD it)\n");
        return 1;
    }
    const egl_fns egl = {
        eglGetProcAddress, eglInitialize, eglBindAPI, eglChooseConfig, eglCreateContext, eglCreatePbufferSurface,
        eglMakeCurrent, eglSwapBuffers, eglDestroySurface, eglDestroyContext, eglTerminate, eglGetError,
    };
    egl_setup es = {0};
    if (strcmp(o.api, "egl") == 0 && !egl_setup_display(&egl, &es))
        return 1;
    OSMesaContext owner = NULL;
    unsigned char owner_pixels[4];
    GLuint buffer = 0;
    if (o.share_buffers) {
        if (strcmp(o.api, "osmesa") != 0) {
            fprintf(stderr, "preload-threads: --share-buffers is for --api osmesa\n");
            return 2;
        }
        make_sphere();
        owner = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
        if (!owner || !OSMesaMakeCurrent(owner, owner_pixels, GL_UNSIGNED_BYTE, 1, 1)) {
            fprintf(stderr, "FAIL: cannot make the buffer's OSMesa context current\n");
            return 1;
        }
        glGenBuffers(1, &buffer);
        glBindBuffer(GL_ARRAY_BUFFER, buffer);
        glBufferData(GL_ARRAY_BUFFER, sizeof sphere, sphere, GL_DYNAMIC_DRAW);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    }

    /* Alone first: the picture each thread must keep drawing. */
    job jobs[THREADS];
    for (int t = 0; t < THREADS; t++) {
        jobs[t] = (job){.api = o.api, .egl = &egl, .es = &es, .width = o.width, .height = o.height,
                        .variant = t + 1, .iterations = 1, .share = owner, .buffer = buffer};
        run(&jobs[t]);
        if (jobs[t].failed)
            return 1;
    }
    if (memcmp(jobs[0].picture, jobs[1].picture, (size_t)o.width * (size_t)o.height * 4) == 0) {
        fprintf(stderr, "FAIL: the two variants draw the same picture; the test would prove nothing\n");
        return 1;
    }
    long long before = lit_vertices();

    pthread_barrier_t start;
    pthread_barrier_init(&start, NULL, THREADS);
    pthread_t threads[THREADS];
    for (int t = 0; t < THREADS; t++) {
        jobs[t].expected = jobs[t].picture;
        jobs[t].picture = NULL;
        jobs[t].iterations = o.frames;
        jobs[t].start = &start;
        if (pthread_create(&threads[t], NULL, run, &jobs[t]) != 0) {
            fprintf(stderr, "FAIL: pthread_create\n");
            return 1;
        }
    }
    for (int t = 0; t < THREADS; t++)
        pthread_join(threads[t], NULL);
    pthread_barrier_destroy(&start);
    long long lit = lit_vertices() - before;

    for (int t = 0; t < THREADS; t++) {
        printf("thread %d (variant %d): %d pictures, %d differ from the picture drawn alone%s\n", t,
               jobs[t].variant, o.frames, jobs[t].mismatches, jobs[t].failed ? " (FAILED)" : "");
        if (jobs[t].failed || jobs[t].mismatches)
            status = 1;
        free((void *)jobs[t].expected);
        free(jobs[t].picture);
    }
    printf("litgl lit %lld vertices in the threads\n", lit);
    if (owner)
        OSMesaDestroyContext(owner);
    if (lit <= 0) {
        fprintf(stderr, "FAIL: litgl lit nothing\n");
        status = 1;
    }
    /* No eglTerminate: it unloads the DRI driver, and ThreadSanitizer stops
     * the process when a library it was told to ignore goes away. */
    printf("%s\n", status ? "FAIL" : "PASS");
    return status ? 1 : 0;
}
