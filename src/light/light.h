/* litgl lighting core: the fixed-function lighting equation, GL-free.
 *
 * Contract: ../shared/design/lighting.md.  Everything here is plain C11 with
 * no OpenGL dependency, so it is built and tested on its own.
 *
 * The caller (src/state) describes the lighting state in an lgl_env, in
 * double precision and in eye coordinates where the contract says so.  A
 * plan is compiled from it whenever the state changes; batches of vertices
 * (structure of arrays, object coordinates) are then lit through the plan.
 * lgl_reference_light() is the scalar double-precision oracle: written for
 * reading, it is what the tests compare every other path against.
 */
#ifndef LITGL_LIGHT_H
#define LITGL_LIGHT_H

#include <stdbool.h>
#include <stddef.h>

#include "plan_private.h" /* struct lgl_plan_private: the compiled plan */

#define LGL_MAX_LIGHTS 8

/* The finite stand-in for +Inf attenuation ("saturate", lighting.md): a
 * light whose attenuation denominator is 0 contributes +-LGL_LIGHT_BIG for
 * each of its non-zero terms, so the final clamp gives 1 or 0.  Every term
 * is also clamped to [-BIG, BIG], so that overflow never reaches a sum as
 * Inf (Inf - Inf would be NaN).  2^20: far above any colour that the final
 * clamp can distinguish, far below float overflow even summed over 26 terms. */
#define LGL_LIGHT_BIG 1048576.0

/* The error bound of LGL_PRECISION_FAST: every output value within 1/255
 * of the double reference on ordinary inputs (lighting.md's precision
 * table; kernel_body.h derives it, tests/light/test_fast.c checks it over
 * sweeps with shininess and spot exponent 128). */
#define LGL_FAST_BOUND (1.0 / 255.0)

enum lgl_precision {
    LGL_PRECISION_FAST = 0,
    LGL_PRECISION_FLOAT = 1,  /* default: Mesa parity */
    LGL_PRECISION_DOUBLE = 2, /* the reference evaluator itself */
};

/* Colour-material mode: which material parameter the current colour is. */
enum lgl_cm_mode {
    LGL_CM_EMISSION = 0,
    LGL_CM_AMBIENT,
    LGL_CM_DIFFUSE,
    LGL_CM_SPECULAR,
    LGL_CM_AMBIENT_AND_DIFFUSE,
};

/* Faces, as a bit mask (colour material face selection). */
enum { LGL_FACE_FRONT = 1, LGL_FACE_BACK = 2, LGL_FACE_BOTH = 3 };

typedef struct lgl_light_params {
    bool enabled;
    double ambient[4], diffuse[4], specular[4];
    double position[4];       /* eye coordinates (modelview at glLight time) */
    double spot_direction[3]; /* eye coordinates (upper 3x3 at glLight time) */
    double spot_exponent;     /* [0,128], validated by the caller */
    double spot_cutoff;       /* degrees: [0,90] or 180 */
    double attenuation[3];    /* constant, linear, quadratic; >= 0 */
} lgl_light_params;

typedef struct lgl_material_params {
    double emission[4], ambient[4], diffuse[4], specular[4];
    double shininess; /* [0,128] */
} lgl_material_params;

typedef struct lgl_env {
    lgl_light_params light[LGL_MAX_LIGHTS];
    lgl_material_params material[2]; /* [0] front, [1] back */
    double scene_ambient[4];
    bool local_viewer;
    bool two_side;
    bool separate_specular;
    bool color_material;         /* GL_COLOR_MATERIAL enabled */
    int cm_faces;                /* LGL_FACE_* mask */
    enum lgl_cm_mode cm_mode;
    bool normalize;              /* GL_NORMALIZE */
    bool rescale_normal;         /* GL_RESCALE_NORMAL */
    /* litgl's extension (lighting.md, "Specular model"): Phong's
     * f_i (max(r.v, 0))^s, r = 2(n.L)n - L, instead of GL's Blinn
     * f_i (max(n.H, 0))^s.  False (GL's) by default. */
    bool phong;
    double modelview[16];        /* column-major, current at draw time */
} lgl_env;

/* Fill *env with the GL defaults of lighting.md (identity modelview, all
 * lights disabled). */
void lgl_env_defaults(lgl_env *env);

/* One batch of vertices in object coordinates, structure of arrays.  All
 * pointers hold `count` floats.  r,g,b,a are the per-vertex current colour;
 * they are read only when env->color_material is set and may be NULL
 * otherwise. */
typedef struct lgl_vertex_batch {
    size_t count;
    const float *x, *y, *z, *w;
    const float *nx, *ny, *nz;
    const float *r, *g, *b, *a;
    /* Or, where non-NULL (x..w, nx..nz then unread): packed structures,
     * `count` positions of xyz_stride floats (3: x y z, w = 1; 4: x y z w)
     * and normals of nxyz_stride floats (3 or 4: nx ny nz, the fourth
     * unread), read straight into the kernel's blocks with no staging
     * copy (litgl's own vertex stores, the program's packed float arrays). */
    const float *xyz, *nxyz;
    int xyz_stride, nxyz_stride;
} lgl_vertex_batch;

/* Lit colours, array of structures (RGBA, 4 floats per vertex), each
 * component clamped to [0,1] and never NaN.  front is always written.
 * front_secondary is written only when separate specular is on (alpha 0);
 * back and back_secondary only when two-sided lighting is on.  The caller
 * passes NULL for the ones the plan does not produce. */
typedef struct lgl_lit_batch {
    float *front;
    float *front_secondary;
    float *back;
    float *back_secondary;
} lgl_lit_batch;

/* What one plan needs: a compiled, specialized view of an lgl_env.  The
 * contents of priv are private to src/light (defined in plan_private.h only
 * so that the type is complete); callers keep plans by value and read the
 * three public fields. */
typedef struct lgl_plan {
    enum lgl_precision precision;
    bool produces_secondary; /* separate specular */
    bool produces_back;      /* two-sided */
    lgl_env env;             /* copy of the state the plan was built from */
    struct lgl_plan_private priv; /* private to src/light (plan_private.h) */
} lgl_plan;

/* Compile a plan from the state.  Call on state change, never per vertex. */
void lgl_plan_compile(lgl_plan *plan, const lgl_env *env, enum lgl_precision precision);

/* Bring a plan up to date with the state: the one place where a plan
 * follows its state.  The state is compared, part by part, with the copy
 * the plan was built from, and only what depends on a changed part is
 * computed again: a modelview whose upper 3x3 is unchanged (a translation)
 * is copied, a changed 3x3 (a rotation, a scale) gives a new normal matrix
 * only, a material change the light x material products and the scene
 * colour; anything else (lights, light model, enables, precision)
 * compiles the plan again.  A zeroed plan is compiled.  Cheap when nothing
 * changed (a comparison): call before every lit draw.  Same result,
 * bit for bit, as lgl_plan_compile. */
void lgl_plan_update(lgl_plan *plan, const lgl_env *env, enum lgl_precision precision);

/* Light a batch through a plan. */
void lgl_light_batch(const lgl_plan *plan, const lgl_vertex_batch *in, lgl_lit_batch *out);

/* The reference evaluator: one vertex, double precision, straight from
 * lighting.md.  color is the current colour (used only with colour
 * material).  Outputs are clamped RGBA; secondary colours are zero unless
 * separate specular is on, back colours zero unless two-sided. */
typedef struct lgl_ref_result {
    double front[4], front_secondary[4];
    double back[4], back_secondary[4];
} lgl_ref_result;

void lgl_reference_light(const lgl_env *env, const double obj_position[4],
                         const double obj_normal[3], const double color[4],
                         lgl_ref_result *out);

/* Introspection, for tests and debugging: which specialisation the plan
 * chose.  lgl_plan_bits() describes the whole plan, lgl_plan_light_bits()
 * light i (by GL index; 0 when the light is disabled or cannot contribute).
 * Plans compiled for LGL_PRECISION_DOUBLE carry the same bits, though the
 * double path does not use them. */
enum lgl_plan_bit {
    LGL_PLAN_LOCAL_VIEWER = 1u << 0,
    LGL_PLAN_TWO_SIDE = 1u << 1,
    LGL_PLAN_SEPARATE_SPECULAR = 1u << 2,
    LGL_PLAN_COLOR_MATERIAL = 1u << 3,
    LGL_PLAN_NORMALIZE = 1u << 4,      /* GL_NORMALIZE (rescale then irrelevant) */
    LGL_PLAN_RESCALE = 1u << 5,        /* GL_RESCALE_NORMAL folded into the matrix */
    LGL_PLAN_NORMALS_ZERO = 1u << 6,   /* singular / non-finite modelview */
    LGL_PLAN_SHINY_FRONT = 1u << 7,    /* front shininess != 0: pow needed */
    LGL_PLAN_SHINY_BACK = 1u << 8,
    LGL_PLAN_PHONG = 1u << 9,          /* Phong's specular (lgl_env.phong) */
};
enum lgl_plan_light_bit {
    LGL_PLAN_LIGHT_ACTIVE = 1u << 0,         /* enabled and able to contribute */
    LGL_PLAN_LIGHT_POSITIONAL = 1u << 1,     /* w != 0 (else directional) */
    LGL_PLAN_LIGHT_ATTENUATED = 1u << 2,     /* k1 or k2 != 0: att per vertex */
    LGL_PLAN_LIGHT_SPOT = 1u << 3,           /* cutoff != 180 */
    LGL_PLAN_LIGHT_SPECULAR_FRONT = 1u << 4, /* a front specular term can be != 0 */
    LGL_PLAN_LIGHT_SPECULAR_BACK = 1u << 5,
};
unsigned lgl_plan_bits(const lgl_plan *plan);
unsigned lgl_plan_light_bits(const lgl_plan *plan, int light);

/* What the kernels do with the plan (kernel_body.h): whether the checked
 * fast path may run (every light's attenuation bounded, no term able to
 * reach LGL_LIGHT_BIG), whether any pow is needed at all, and which
 * specialised light kernel each light runs (LGL_VARIANT_* of
 * plan_private.h; -1 for a light not in the plan). */
enum lgl_plan_kernel_bit {
    LGL_KERNEL_FAST_PATH = 1u << 0,
    LGL_KERNEL_SPECULAR = 1u << 1, /* some light has a specular term */
    LGL_KERNEL_SPOT_POW = 1u << 2, /* some cone has an exponent != 0 */
};
unsigned lgl_plan_kernel_bits(const lgl_plan *plan);
int lgl_plan_light_variant(const lgl_plan *plan, int light);

/* Instruction sets the kernels are built for; lgl_light_batch runs the
 * best one the CPU supports (LITGL_ISA=sse2|avx2|avx512 in the
 * environment caps it, for measurements).  Results are bit-for-bit the
 * same on every one, in every precision. */
enum lgl_isa {
    LGL_ISA_BEST = 0, /* what lgl_light_batch uses */
    LGL_ISA_SSE2 = 1,
    LGL_ISA_AVX2 = 2,
    LGL_ISA_AVX512 = 3,
};
#define LGL_ISA_COUNT 4
bool lgl_isa_supported(enum lgl_isa isa);
enum lgl_isa lgl_isa_selected(void); /* what LGL_ISA_BEST resolves to */
const char *lgl_isa_name(enum lgl_isa isa);

/* lgl_light_batch on a chosen instruction set; with general set, the
 * general path only (every shortcut of the plan off: per-vertex
 * attenuation, cones, pow and half vectors, every term clamped), which is
 * what the specialised kernels are tested against.  An unsupported isa
 * falls back to the best supported one. */
void lgl_light_batch_isa(const lgl_plan *plan, const lgl_vertex_batch *in, lgl_lit_batch *out,
                         enum lgl_isa isa, bool general);

/* Parse "fast" / "float" / "double"; returns false on anything else. */
bool lgl_precision_parse(const char *name, enum lgl_precision *out);
const char *lgl_precision_name(enum lgl_precision p);

#endif
