/* demo.h: litgl-demo's settings and the keys that change them.
 *
 * Everything the window shows is a function of one demo_state.  A key is
 * a character: a real key press arrives through GLFW's character callback
 * and a scripted one (--keys) from the command line, and both go through
 * demo_key, so a script exercises exactly what a person would.  This part
 * needs no GL and no window (tests/demo drives it directly).
 */
#ifndef DEMO_H
#define DEMO_H

#include <stdbool.h>
#include <stddef.h>

#include "common/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Who lights the vertices. */
typedef enum demo_mode {
    DEMO_FAST,   /* litgl, LITGL_FAST */
    DEMO_FLOAT,  /* litgl, LITGL_FLOAT (litgl's default) */
    DEMO_DOUBLE, /* litgl, LITGL_DOUBLE */
    DEMO_MESA,   /* LITGL_BYPASS: Mesa's own fixed-function lighting */
    DEMO_MODE_COUNT
} demo_mode;

/* Shininess is the scene's, times 2^(shininess_step / 2), at most 128. */
#define DEMO_SHININESS_STEP_MIN (-8)
#define DEMO_SHININESS_STEP_MAX 8

/* Adaptive shading's tolerance range in the demo, levels. */
#define DEMO_TOLERANCE_MIN 0.125
#define DEMO_TOLERANCE_MAX 32.0

/* Degrees the light moves per orbit key, and per second while spinning. */
#define DEMO_ORBIT_STEP 15.0
#define DEMO_SPIN_RATE 60.0

typedef struct demo_state {
    tc_scene_kind scene;
    int tess; /* the scene's tessellation (tc_scene_options.tess) */
    demo_mode mode;

    /* The terms of the lighting equation (lighting.md).  Off for ambient,
     * diffuse and specular zeroes that colour of every light (ambient also
     * the scene ambient); on for emission gives every material a glow; on
     * for attenuation and spot makes each light positional, attenuated by
     * distance or confined to a cone aimed at the scene. */
    bool ambient, diffuse, specular, emission, attenuation, spot;

    bool two_side;          /* GL_LIGHT_MODEL_TWO_SIDE, with a bluish back material */
    bool local_viewer;      /* GL_LIGHT_MODEL_LOCAL_VIEWER */
    bool separate_specular; /* GL_SEPARATE_SPECULAR_COLOR */
    bool texture;           /* a checker texture (GL_MODULATE), where
                               separate specular shows what it is for */
    bool cut;               /* clip the front half away: shows the back faces */

    /* Adaptive shading (LITGL_SHADING): on, its tolerance in 8-bit levels
     * (halved and doubled by keys), and the refined triangles' edges drawn
     * over them (LITGL_SHOW_REFINEMENT). */
    bool adaptive;
    double tolerance;
    bool wireframe;

    int shininess_step;
    double orbit; /* degrees light 0 has turned about the scene's vertical axis */
    bool spinning;

    /* Requests for the loop, cleared by it. */
    bool reload;     /* scene or tess changed: load the scene again */
    bool screenshot; /* save this frame */
    bool quit;
} demo_state;

/* The state a scene opens in: the view litgl-render draws. */
void demo_state_init(demo_state *st, tc_scene_kind scene, demo_mode mode);

/* Apply one key.  Returns false (changing nothing) for a key that has no
 * meaning. */
bool demo_key(demo_state *st, unsigned int key);

/* Let `seconds` pass: the light turns while it is orbiting. */
void demo_tick(demo_state *st, double seconds);

/* Whether key means something (demo_key would return true). */
bool demo_key_known(unsigned int key);

/* The key list, as --help prints it: one line per key. */
void demo_keys_help(char *buf, size_t len);

/* Every key demo_key understands, as a string (for tests). */
const char *demo_keys_all(void);

/* Tessellation one rung up or down the scene's ladder (about sqrt 2 a rung);
 * the bunny has none and keeps 0. */
int demo_tess_up(tc_scene_kind scene, int tess);
int demo_tess_down(tc_scene_kind scene, int tess);

/* The scene's shininess scale for the current step: 2^(step/2). */
double demo_shininess_scale(const demo_state *st);

const char *demo_mode_name(demo_mode mode); /* "litgl fast", ..., "Mesa" */
const char *demo_mode_short(demo_mode mode); /* "fast", ..., "mesa" */
int demo_mode_parse(const char *name, demo_mode *out); /* short names */

/* One line of what is on: scene, mode, terms, model switches. */
void demo_describe(const demo_state *st, char *buf, size_t len);

#ifdef __cplusplus
}
#endif

#endif
