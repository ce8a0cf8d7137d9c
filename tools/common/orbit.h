/* orbit.h: the scene with its first light orbiting it, for the wobble
 * measure (litgl-bench's trade section, litgl-oracle --orbit): frame k of
 * n turns the light's offset from the scene's centre by 2 pi k / n about
 * the view axis (eye z), so that on the sphere the highlight travels a
 * circle on the visible side.  Header-only: both programs draw the very
 * same frames. */
#ifndef TC_ORBIT_H
#define TC_ORBIT_H

#include <GL/gl.h>
#include <math.h>

#include "scene.h"

/* The scene's rig with light 0 moved to frame k of n. */
static inline tc_rig tc_orbit_rig(tc_scene_kind kind, int k, int n)
{
    tc_rig r = *tc_scene_rig(kind);
    float *p = r.light[0].position;
    double a = 2 * 3.14159265358979323846 * k / (n > 0 ? n : 1), c = cos(a), s = sin(a);
    /* a positional light turns about the centre, a directional one about
     * the origin (its direction turns) */
    double cx = p[3] != 0 ? r.center[0] * p[3] : 0, cy = p[3] != 0 ? r.center[1] * p[3] : 0;
    double x = p[0] - cx, y = p[1] - cy;
    p[0] = (float)(cx + c * x - s * y);
    p[1] = (float)(cy + s * x + c * y);
    return r;
}

/* tc_scene_render with tc_orbit_rig's light. */
static inline void tc_orbit_render(const tc_scene *s, int width, int height, int k, int n)
{
    tc_rig r = tc_orbit_rig(s->kind, k, n);
    tc_scene_base_state(width, height);
    tc_scene_rig_apply(&r);
    tc_scene_projection(s->kind, width, height);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    tc_scene_draw(s, NULL, NULL);
}

#endif
