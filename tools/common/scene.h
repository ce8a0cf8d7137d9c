/* scene.h: the renderer's scenes, drawn with GL 1.x calls only, so the
 * same code runs with litgl's lighting or with the GL underneath.
 *
 * Loading (files, tessellation) and drawing are separate: tc_scene_load
 * touches no GL; tc_scene_render needs a current context and sets every
 * piece of state it relies on, so it draws the same picture in a fresh
 * context each time.  scene.c needs the gl* symbols at link time (litgl
 * or the GL underneath); the rest of tools/common does not.
 */
#ifndef TC_SCENE_H
#define TC_SCENE_H

#include <stdbool.h>

#include "materials.h"
#include "mesh.h"
#include "util.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum tc_scene_kind {
    TC_SCENE_TEAPOTS, /* the Red Book's 24 teapots (teapots.c) */
    TC_SCENE_SPHERE,  /* one sphere, a positional light with specular */
    TC_SCENE_BUNNY,   /* the Stanford bunny under two lights */
} tc_scene_kind;

typedef struct tc_scene_options {
    tc_scene_kind kind;
    int tess;             /* 0: the scene's default (tc_scene_default_tess) */
    bool immediate;       /* glBegin/glEnd instead of vertex arrays */
    const char *data_dir; /* NULL: tc_data_dir(NULL) */
} tc_scene_options;

typedef struct tc_scene {
    tc_scene_kind kind;
    bool immediate;
    int tess;
    tc_mesh mesh;
    tc_materials materials; /* teapots only */
    float center[3];        /* the mesh's bounding-box centre */
    float half_extent;      /* half its largest bounding-box side */
} tc_scene;

/* "teapots" / "sphere" / "bunny"; -1 for anything else. */
int tc_scene_parse_kind(const char *name, tc_scene_kind *out);
const char *tc_scene_kind_name(tc_scene_kind kind);

/* Teapots: subdivisions per patch side (14, as glutSolidTeapot); sphere:
 * stacks, with twice as many slices (32); bunny: not used (0). */
int tc_scene_default_tess(tc_scene_kind kind);

/* Read and build what the scene draws.  Names the missing file on error. */
int tc_scene_load(tc_scene *s, const tc_scene_options *opt, tc_err *err);
void tc_scene_free(tc_scene *s);

/* Viewport, projection, lights, materials, clear, draw; glFinish is left
 * to the caller.  It is the pieces below in order: tc_scene_base_state,
 * the rig's lights (tc_scene_rig_apply), tc_scene_projection, a clear,
 * and tc_scene_draw with the scene's own materials. */
void tc_scene_render(const tc_scene *s, int width, int height);

/* ---- the pieces, for programs that change the lighting in between ---- */

/* One light as a scene sets it, with the modelview at identity (so the
 * position is in eye coordinates). */
typedef struct tc_rig_light {
    float ambient[4], diffuse[4], specular[4], position[4];
} tc_rig_light;

/* A scene's lights and light model. */
typedef struct tc_rig {
    int count; /* lights 0 .. count-1 are on */
    tc_rig_light light[2];
    float model_ambient[4];
    bool local_viewer;
    float center[3]; /* the scene's middle in eye coordinates */
} tc_rig;

const tc_rig *tc_scene_rig(tc_scene_kind kind);

/* Every piece of state the scenes rely on other than lights, materials and
 * projection, at its GL default or the scenes' value: lights off, depth
 * test, smooth shading, GL_NORMALIZE, lighting on, the viewport, the
 * clear values, modelview selected and at identity. */
void tc_scene_base_state(int width, int height);

/* Lights 0..7 off, then the rig's lights set (modelview at identity) and
 * enabled, and the light model (two-sided off, single colour). */
void tc_scene_rig_apply(const tc_rig *r);

/* The scene's projection matrix; leaves GL_MODELVIEW selected. */
void tc_scene_projection(tc_scene_kind kind, int width, int height);

/* Called before each object with its front material; NULL in
 * tc_scene_draw means glMaterial on GL_FRONT. */
typedef void (*tc_material_fn)(void *user, const float ambient[4], const float diffuse[4],
                               const float specular[4], float shininess);

/* The objects: modelview loaded from identity, each object's material
 * through `material`, then its mesh.  Returns the vertices submitted. */
long long tc_scene_draw(const tc_scene *s, tc_material_fn material, void *user);

/* Draw a mesh with the current state: client vertex arrays and
 * glDrawElements(GL_TRIANGLES, GL_UNSIGNED_INT), or glBegin/glEnd. */
void tc_mesh_draw(const tc_mesh *m, bool immediate);

#ifdef __cplusplus
}
#endif

#endif
