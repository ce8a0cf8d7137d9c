/* bench-refine: one scene through litgl into OSMesa, vertex or adaptive
 * shading, for instruction counts under callgrind (litgl-render and
 * litgl-bench link OpenImageIO, whose libhwy valgrind 3.19 cannot run).
 * Usage:
 *   bench-refine SCENE vertex|adaptive FRAMES [TESS]
 * It draws FRAMES + 1 frames (the first warms llvmpipe's shader cache up)
 * and prints a hash of the last frame's pixels, so that a change meant to
 * keep the image can be checked bit for bit.  Count probe_frame only and
 * take the difference of two FRAMES:
 *   valgrind --tool=callgrind --toggle-collect=probe_frame ... */
#define _POSIX_C_SOURCE 200809L

#include <GL/osmesa.h>

#include <GL/litgl.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/scene.h"

enum { WIDTH = 500, HEIGHT = 600 };

/* Not inlined: callgrind's --toggle-collect names it. */
__attribute__((noinline)) void probe_frame(const tc_scene *s);

void probe_frame(const tc_scene *s)
{
    tc_scene_render(s, WIDTH, HEIGHT);
    glFinish();
}

static uint64_t fnv1a(const unsigned char *p, size_t n)
{
    uint64_t h = 1469598103934665603ull;
    for (size_t i = 0; i < n; i++)
        h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

int main(int argc, char **argv)
{
    tc_scene_options so = {0};
    if (argc < 4 || tc_scene_parse_kind(argv[1], &so.kind) ||
        (strcmp(argv[2], "vertex") != 0 && strcmp(argv[2], "adaptive") != 0)) {
        fprintf(stderr, "usage: bench-refine teapots|sphere|bunny vertex|adaptive FRAMES [TESS]\n");
        return 2;
    }
    setenv("LP_NUM_THREADS", "0", 0);
    int frames = atoi(argv[3]);
    so.tess = argc > 4 ? atoi(argv[4]) : 0;
    tc_scene scene;
    tc_err err;
    if (tc_scene_load(&scene, &so, &err)) {
        fprintf(stderr, "bench-refine: %s\n", err.msg);
        return 1;
    }
    unsigned char *pixels = calloc((size_t)WIDTH * HEIGHT, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!pixels || !ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "bench-refine: no OSMesa context\n");
        return 1;
    }
    litglParameteri(LITGL_SHADING, strcmp(argv[2], "adaptive") == 0 ? LITGL_ADAPTIVE : LITGL_VERTEX);
    long long v0 = 0, v1 = 0;
    for (int i = 0; i <= frames; i++) {
        if (i == 1)
            litglGetInteger64v(LITGL_REFINED_VERTICES, &v0);
        probe_frame(&scene);
    }
    litglGetInteger64v(LITGL_REFINED_VERTICES, &v1);
    printf("bench-refine: %s %s, %d frames, %lld refined vertices per frame, pixels %016llx\n", argv[1], argv[2],
           frames, frames ? (v1 - v0) / frames : 0, (unsigned long long)fnv1a(pixels, (size_t)WIDTH * HEIGHT * 4));
    OSMesaDestroyContext(ctx);
    free(pixels);
    tc_scene_free(&scene);
    return 0;
}
