/* conf.h: the conformance runner's cases, renderers, the truth evaluator
 * and the per-vertex comparison (issue 5).
 *
 * A case is a complete description of a lit draw: the lighting state as
 * the application issues it (cf_state), a mesh, a vertex path and a
 * primitive.  The same case is rendered through litgl (float or double
 * precision) and through Mesa's own lighting (LITGL_BYPASS) in GL_FEEDBACK
 * mode, and evaluated off-GL by litgl's double reference
 * (lgl_reference_light) and by the truth evaluator of truth.c, which is
 * written from lighting.md alone and shares no code with src/light.
 */
#ifndef CONF_H
#define CONF_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "light.h"
#include "lit_state.h"

enum { CF_LIGHTS = 8, CF_VIEWPORT = 256 };

/* A light (position and spot direction as passed to glLightfv, under
 * light_mv) and a material: lit_state.h, shared with tests/gl. */
typedef ls_light cf_light;
typedef ls_material cf_material;

typedef struct cf_state {
    cf_light light[CF_LIGHTS];
    cf_material material[2]; /* front, back */
    float scene_ambient[4];
    bool local_viewer, two_side, separate_specular;
    bool color_material;
    GLenum cm_face, cm_mode;
    bool normalize, rescale;
    float light_mv[16]; /* modelview current while the lights are specified */
    float mv[16];       /* modelview at draw time (column-major) */
    bool perspective;   /* glFrustum instead of glOrtho (w = 0 vertices) */
    bool phong;         /* litgl's Phong specular (LITGL_SPECULAR); Mesa has none */
} cf_state;

typedef struct cf_mesh {
    size_t n;       /* vertices */
    float *pos;     /* 4 per vertex (x, y, z, w) */
    float *nrm;     /* 3 per vertex */
    float *col;     /* 4 per vertex: the current colour */
    size_t ntri;
    unsigned *idx;  /* 3 per triangle */
} cf_mesh;

enum cf_path { CF_ELEMENTS, CF_ARRAYS, CF_IMMEDIATE };
/* CF_RASTER: each vertex as glRasterPos (its colour is the raster colour,
 * fed back by an empty glBitmap); CF_EVAL_POLE: each vertex as the
 * degenerate corner of a GL_AUTO_NORMAL evaluator patch whose limit
 * normal is the vertex's normal (cf_pole_patch), evaluated there. */
enum cf_prim { CF_TRIANGLES, CF_POINTS, CF_RASTER, CF_EVAL_POLE };

typedef struct cf_case {
    char name[128];
    cf_state st;
    cf_mesh mesh;
    enum cf_path path;
    enum cf_prim prim;       /* points carry a glPassThrough id each */
    bool per_vertex_color;   /* colour array / glColor per vertex */
    bool minimal_calls;      /* issue only the state that differs from GL's
                                defaults (else every parameter, explicitly):
                                Mesa's answer can depend on which */
} cf_case;

/* ---- case.c ------------------------------------------------------------ */
void cf_state_defaults(cf_state *s);
void cf_identity(float m[16]);
void cf_mat_mul(float out[16], const float a[16], const float b[16]);
int cf_mesh_alloc(cf_mesh *m, size_t n, size_t ntri);
void cf_mesh_free(cf_mesh *m);
void cf_mesh_copy(cf_mesh *dst, const cf_mesh *src);
/* The state as the light core sees it: eye-space light positions and spot
 * directions (light_mv applied in double), the draw-time modelview. */
void cf_state_env(const cf_state *s, lgl_env *env);
const char *cf_enum_name(GLenum e);
/* A bicubic patch (glMap2f GL_MAP2_VERTEX_3 layout: u stride 3, v stride
 * 12) that is the plane through pos perpendicular to the unit normal n,
 * with its row v = 0 collapsed into pos: du x dv = 0 there, the limit of
 * the normals around it is n.  The pole is at (u, v) = (0.5, 0). */
void cf_pole_patch(const float pos[4], const float n[3], float cp[48]);

/* ---- render.c ---------------------------------------------------------- */
/* Who lights: litgl in one of its precisions, or Mesa (LITGL_BYPASS). */
enum cf_lighter { CF_LITGL_FLOAT, CF_LITGL_DOUBLE, CF_LITGL_FAST, CF_MESA };
const char *cf_lighter_name(enum cf_lighter l);

typedef struct cf_fbvert {
    float x, y, z, r, g, b, a;
} cf_fbvert;

/* Per-vertex colours recovered from one feedback render: for every mesh
 * vertex, the colour it got on front-facing (face 0) and back-facing
 * (face 1) primitives; seen[] says which were observed. */
typedef struct cf_colors {
    size_t n;
    float (*rgba)[2][4];
    unsigned char (*seen)[2];
    double spread;        /* largest disagreement between occurrences */
    size_t unmatched;     /* feedback vertices matching no mesh vertex */
    size_t nonfinite;     /* feedback colours with a NaN or Inf */
    GLenum error;         /* first glGetError after the draw */
} cf_colors;

/* Each vertex as a one-pixel point in render mode; rgb[i] is the 8-bit
 * colour sum (primary + secondary) of vertex i, or -1s if off screen. */
int cf_render_pixels(const cf_case *c, enum cf_lighter who, int (*rgb)[3]);

/* litgl's renders run in a context kept for the process, each between
 * attribute pushes and pops so that it starts from GL's defaults; Mesa's
 * in a fresh context each unless cf_fresh_mesa is false (then in a kept
 * one too).  cf_fresh_contexts: a fresh context for every render
 * (--fresh-contexts). */
extern bool cf_fresh_contexts;
/* litgl's renders use Phong's specular model (LITGL_PHONG) when set, GL's
 * Blinn otherwise; Mesa's are Blinn always. */
extern bool cf_phong;
/* litgl's renders use adaptive shading at this tolerance (levels) when it
 * is > 0 (LITGL_SHADING = LITGL_ADAPTIVE), vertex shading otherwise. */
extern float cf_tolerance;
extern bool cf_fresh_mesa;
/* A w x h context lit by `who`, current and in GL's defaults, for one
 * render; cf_render_end after it.  NULL on failure. */
void *cf_render_begin(enum cf_lighter who, int w, int h);
void cf_render_end(void *ctx);
/* Destroy the kept contexts (main, after the command: at exit Mesa may be
 * torn down already). */
void cf_render_release(void);

/* Render the case in feedback mode, from GL's default state. */
int cf_render_colors(const cf_case *c, enum cf_lighter who, cf_colors *out);
void cf_colors_free(cf_colors *c);

/* Issue the case's state and draw it into the current context.  When set,
 * the hook runs after the state and before the draw. */
void cf_apply_and_draw(const cf_case *c);
extern void (*cf_after_state_hook)(void *);
extern void *cf_after_state_arg;

/* A fresh w x h RGBA context, made current; NULL on failure. */
void *cf_context_open(int w, int h);
unsigned char *cf_context_pixels(void *ctx);
void cf_context_close(void *ctx);

/* ---- truth.c ----------------------------------------------------------- */
enum {
    /* Departures of Mesa that a vertex can trigger (see departures.c). */
    CF_DEP_SHININESS0_ATTEN = 1u << 0, /* (n.L)^(n.L) instead of 1 */
    CF_DEP_SPOT_EQUALITY = 1u << 1,    /* c == cos(cutoff): Mesa 0 */
    CF_DEP_CM_BACK = 1u << 2,          /* colour material on GL_BACK only */
    CF_DEP_POW00 = 1u << 3,            /* llvmpipe: 0^0 = 0 (two-sided, shininess 0 on one face) */
    CF_DEP_CM_STALE = 1u << 4,         /* colour material enabled after glMaterial, no glColor since */
    CF_DEP_INF_TIMES_ZERO = 1u << 5,   /* a factor overflows float: Inf x 0 is 1 (llvmpipe), Inf is 0 (softpipe) */
    CF_DEP_ALL = 0x3f,
};

/* The departures the current Mesa driver has (GL_RENDERER of the first
 * Mesa render): softpipe computes 0^0 right. */
unsigned cf_driver_departures(void);
const char *cf_renderer(void); /* GL_RENDERER of the first context */

typedef struct cf_truth {
    double front[4], front_sec[4];
    double back[4], back_sec[4];
    /* Per face: the distance to the nearest discontinuity of the equation
     * (|n.L| where a specular term switches on, |c - cos cutoff| at a
     * cone's edge); below ~1e-4 float rounding may legitimately land on
     * either side, so such a vertex is "ill-conditioned". */
    double margin[2];
    unsigned departs[2]; /* CF_DEP_* active for this vertex, per face */
} cf_truth;

/* lighting.md, evaluated in double for one vertex (object coordinates),
 * from the application-level state. */
void cf_truth_eval(const cf_state *s, const float pos[4], const float nrm[3],
                   const float col[4], cf_truth *out);

/* ---- compare.c --------------------------------------------------------- */
typedef struct cf_stats {
    double max;        /* levels (x255) */
    double sum;        /* levels */
    size_t count;      /* compared values (vertex x face) */
    size_t within1;    /* <= 1 level */
    size_t excluded;   /* left out: ill-conditioned or a named departure */
    size_t departure;  /* of which: a named departure */
    /* Per departure bit (CF_DEP_*): the vertices it left out, and how many
     * of those the two renders really disagree on (> 2 levels): evidence
     * that the predicate is not broader than the departure. */
    size_t dep_excluded[8], dep_differs[8];
} cf_stats;

void cf_stats_add(cf_stats *s, double levels);
void cf_stats_merge(cf_stats *into, const cf_stats *from);
void cf_stats_json(FILE *f, const char *key, const cf_stats *s);

/* The colours one face of one vertex should have, per a reference. */
enum cf_ref { CF_REF_LGL, CF_REF_TRUTH };

/* Compare observed colours against another render (b) or an evaluator.
 * mask_departs: leave out vertices on which a named Mesa departure acts
 * (for comparisons that involve Mesa). */
void cf_compare_colors(const cf_case *c, const cf_colors *a, const cf_colors *b,
                       bool mask_departs, cf_stats *out);
void cf_compare_ref(const cf_case *c, const cf_colors *a, enum cf_ref ref, bool mask_departs,
                    cf_stats *out);
/* Colour-sum pixels (cf_render_pixels): a against b (b NULL: against the
 * truth, clamp(primary + secondary) in 8 bits). */
void cf_compare_pixels(const cf_case *c, int (*a)[3], int (*b)[3], bool mask_departs, cf_stats *out);

/* ---- util.c ------------------------------------------------------------ */
typedef struct cf_rng {
    uint64_t s;
} cf_rng;
void cf_rng_seed(cf_rng *r, uint64_t seed);
uint64_t cf_rng_next(cf_rng *r);
double cf_rng_unit(cf_rng *r);                 /* [0, 1) */
double cf_rng_range(cf_rng *r, double lo, double hi);
int cf_rng_int(cf_rng *r, int n);              /* [0, n) */
bool cf_rng_chance(cf_rng *r, double p);
void cf_json_string(FILE *f, const char *s);
void cf_progress(const char *what, size_t done, size_t total);

/* repro.c: the case as a standalone C program linking only OSMesa. */
void cf_write_repro(FILE *f, const cf_case *c, const char *title);

/* ---- the commands ------------------------------------------------------ */
int cf_cmd_sweep(int argc, char **argv);
int cf_cmd_extremes(int argc, char **argv);
int cf_cmd_departures(int argc, char **argv);
int cf_cmd_scene(int argc, char **argv);
int cf_cmd_compare(int argc, char **argv);
int cf_cmd_minimize(int argc, char **argv);

/* sweep.c: the random case of one seed (the mesh is allocated). */
void cf_sweep_case(uint64_t seed, cf_case *c, char *features, size_t flen);

#endif
