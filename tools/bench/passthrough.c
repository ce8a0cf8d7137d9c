/* passthrough.c: the pass-through probe.  Draws a scene with GL_LIGHTING
 * off for N frames into OSMesa; built twice (tools/meson.build), linked to
 * litgl and linked to OSMesa alone, so that passthrough.sh can count the
 * instructions each spends per frame under callgrind -- a count that the
 * machine's load does not disturb, unlike the frame times of litgl-bench.
 *
 *     bench-passthrough[-mesa] [teapots|sphere|bunny [TESS [FRAMES]]]
 */
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdio.h>
#include <stdlib.h>

#include "common/options.h"
#include "common/scene.h"

enum { SIDE = 512 };

int main(int argc, char **argv)
{
    tc_scene_options opt = {.kind = TC_SCENE_TEAPOTS};
    long tess = 0, frames = 3;
    if ((argc > 1 && tc_scene_parse_kind(argv[1], &opt.kind)) ||
        (argc > 2 && !tc_parse_long(argv[2], 0, 8192, &tess)) ||
        (argc > 3 && !tc_parse_long(argv[3], 1, 100000, &frames)) || argc > 4) {
        fprintf(stderr, "usage: %s [teapots|sphere|bunny [TESS [FRAMES]]]\n", argv[0]);
        return TC_EXIT_USAGE;
    }
    opt.tess = (int)tess;
    tc_scene scene;
    tc_err err;
    if (tc_scene_load(&scene, &opt, &err)) {
        fprintf(stderr, "%s: %s\n", argv[0], err.msg);
        return 1;
    }
    static unsigned char pixels[SIDE * SIDE * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, SIDE, SIDE)) {
        fprintf(stderr, "%s: no OSMesa context\n", argv[0]);
        return 1;
    }
    for (long f = 0; f < frames; f++) {
        tc_scene_base_state(SIDE, SIDE);
        tc_scene_rig_apply(tc_scene_rig(scene.kind));
        tc_scene_projection(scene.kind, SIDE, SIDE);
        glDisable(GL_LIGHTING);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        tc_scene_draw(&scene, NULL, NULL);
        glFinish();
    }
    GLenum e = glGetError();
    OSMesaDestroyContext(ctx);
    tc_scene_free(&scene);
    if (e != GL_NO_ERROR) {
        fprintf(stderr, "%s: GL error 0x%x\n", argv[0], e);
        return 1;
    }
    return 0;
}
