/* lit_state.h: one light and one material as an application sets them,
 * issued through GL and translated for the light core (lgl_env).  Shared
 * by the conformance runner (conformance/case.c, render.c) and the GL test
 * harness (tests/gl/harness.c), which describe lit scenes the same way. */
#ifndef LIT_STATE_H
#define LIT_STATE_H

#include <GL/gl.h>
#include <stdbool.h>

#include "light.h"

typedef struct ls_light {
    bool on;
    float ambient[4], diffuse[4], specular[4];
    float position[4];       /* as passed to glLightfv */
    float spot_direction[3]; /* idem */
    float spot_exponent, spot_cutoff;
    float attenuation[3];
} ls_light;

typedef struct ls_material {
    float emission[4], ambient[4], diffuse[4], specular[4];
    float shininess;
} ls_material;

/* lighting.md "Defaults": light `index` (LIGHT0 is white), off. */
void ls_light_defaults(ls_light *l, int index);
void ls_material_defaults(ls_material *m);

/* Issue light `index` / one face's material.  With `dflt`, a parameter
 * equal to it is not issued (and a light that is off only disabled);
 * without, every parameter is. */
void ls_apply_light(int index, const ls_light *l, const ls_light *dflt);
void ls_apply_material(GLenum face, const ls_material *m, const ls_material *dflt);

/* For the light core: `mv` is the modelview current when the light was
 * specified (applied in double to its position and spot direction), NULL
 * when the light is given in eye coordinates. */
void ls_light_env(const ls_light *l, const float *mv, lgl_light_params *e);
void ls_material_env(const ls_material *m, lgl_material_params *e);
/* glColorMaterial's face and mode as the light core names them. */
enum lgl_cm_mode ls_cm_mode(GLenum mode);
int ls_cm_faces(GLenum face); /* LGL_FACE_* mask */

#endif
