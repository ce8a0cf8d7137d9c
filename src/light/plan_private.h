/* The compiled lighting plan: private to src/light.
 *
 * This header exists only so that lgl_plan (light.h) is a complete type that
 * callers can hold by value.  Nothing outside src/light may read these
 * fields; they change whenever the kernels do.
 *
 * The plan holds the same numbers twice, once in float (what the float and
 * fast kernels read) and once in double (the double kernel), both derived
 * once per state change in double precision and already canonical: colours
 * sanitised, light positions scaled, light x material products and the
 * scene colour precomputed.  See plan.c for how each field is derived and
 * why, and kernel_body.h for how the kernels use them.
 */
#ifndef LITGL_LIGHT_PLAN_PRIVATE_H
#define LITGL_LIGHT_PLAN_PRIVATE_H

#include <stdbool.h>

#define LGL_PLAN_MAX_LIGHTS 8 /* == LGL_MAX_LIGHTS, checked in plan.c */

/* The three per-light terms of the equation, as array indices. */
enum { LGL_TERM_AMBIENT = 0, LGL_TERM_DIFFUSE = 1, LGL_TERM_SPECULAR = 2 };

/* Material parameters of one face that the current colour replaces. */
enum {
    LGL_CMP_EMISSION = 1u << 0,
    LGL_CMP_AMBIENT = 1u << 1,
    LGL_CMP_DIFFUSE = 1u << 2,
    LGL_CMP_SPECULAR = 1u << 3,
};

/* Which fast-path light kernel runs for a light (kernel_body.h), chosen
 * from its bits when the plan is compiled. */
enum lgl_plan_variant {
    LGL_VARIANT_DIRECTIONAL = 0,      /* + LGL_VARIANT_SPEC */
    LGL_VARIANT_POSITIONAL = 2,       /* + ATT + SPOT + SPEC */
    LGL_VARIANT_SPEC = 1,
    LGL_VARIANT_ATT = 4,
    LGL_VARIANT_SPOT = 8,
    LGL_VARIANT_COUNT = 16,
};

#define LGL_PLAN_FACE_FIELDS(R)                                                              \
    unsigned cm;        /* LGL_CMP_* replaced by the current colour */                       \
    R emission[3];      /* e_cm, used when the colour does not replace it */                 \
    R scene[3];         /* a_cm * a_cs, likewise */                                          \
    R base[3];          /* e_cm + a_cm * a_cs, when the colour replaces neither */           \
    R alpha;            /* d_cm alpha, clamped to [0,1] */                                   \
    R shininess;        /* s_rm */                                                           \
    R half_shininess;   /* s_rm / 2: the fast path raises (n.H)^2 / |H|^2 to it */           \
    bool shiny;         /* s_rm != 0: pow needed (else the factor is f_i) */

#define LGL_PLAN_LIGHT_FIELDS(R)                                                             \
    unsigned bits;          /* LGL_PLAN_LIGHT_* */                                            \
    int variant;            /* enum lgl_plan_variant */                                       \
    R position[4];          /* P / max|P_j|, then w >= 0 */                                   \
    R inv_w;                /* 1 / canonical w; may be +Inf (w underflowed) */                \
    R k1w, k2w;             /* k1 / w, k2 / w^2: d = |P.xyz - V.xyz w| / w folded in */        \
    R direction[3];         /* L, for a directional light */                                  \
    R half[3];              /* H, directional light + infinite viewer */                      \
    bool half_ok;           /* that H is defined (L != -E) */                                 \
    R spot_direction[3];    /* unit */                                                        \
    R spot_cos;             /* cos(cutoff), exactly 0 at 90 degrees */                        \
    R spot_exponent;                                                                          \
    R spot_const;           /* directional light with a cone: its (constant) spot factor */   \
    R k[3];                 /* attenuation coefficients */                                    \
    R att;                  /* constant 1/k0 when not attenuated (+Inf: saturate) */          \
    R product[2][3][3];     /* [face][term][rgb]: light x material colour */                  \
    R colour[3][3];         /* [term][rgb]: light colour, for replaced params */

struct lgl_plan_face_f { LGL_PLAN_FACE_FIELDS(float) };
struct lgl_plan_face_d { LGL_PLAN_FACE_FIELDS(double) };
struct lgl_plan_light_f { LGL_PLAN_LIGHT_FIELDS(float) };
struct lgl_plan_light_d { LGL_PLAN_LIGHT_FIELDS(double) };

#define LGL_PLAN_REAL_FIELDS(R, SUFFIX)                                                      \
    R modelview[16];       /* column-major */                                                \
    R normal_matrix[9];    /* row-major: n_eye = N n_obj */                                  \
    R scene_ambient[3];    /* a_cs, for a replaced ambient */                                \
    struct lgl_plan_face_##SUFFIX face[2];                                                   \
    struct lgl_plan_light_##SUFFIX light[LGL_PLAN_MAX_LIGHTS];

struct lgl_plan_real_f { LGL_PLAN_REAL_FIELDS(float, f) };
struct lgl_plan_real_d { LGL_PLAN_REAL_FIELDS(double, d) };

struct lgl_plan_private {
    bool valid;       /* compiled at least once (a zeroed plan is not) */
    /* Enabled lights dropped only because no term could be non-zero: a
     * material change may bring them back (bit i: GL light i). */
    unsigned colour_dropped;
    int light_index[LGL_PLAN_MAX_LIGHTS];     /* GL index of each packed light */
    /* The plan's shape, what selects the kernel's loops: bits, the
     * variant of each light (LGL_VARIANT_*), light_count, fast_path.  The
     * rest are its parameters.  lgl_plan_update recomputes the shape with
     * the parameters it depends on. */
    unsigned bits;                            /* LGL_PLAN_* */
    unsigned light_bits[LGL_PLAN_MAX_LIGHTS]; /* by GL light index */
    int light_count;                          /* active lights, packed */
    bool fast_path;   /* the checked fast path may run (plan.c: plan_fast_path) */
    struct lgl_plan_real_f f;
    struct lgl_plan_real_d d;
};

#endif
