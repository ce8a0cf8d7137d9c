/* lgl_plan_compile: everything that depends only on the state, computed once
 * per state change in double precision, so that the per-vertex kernels
 * (kernel_body.h) do only per-vertex work.
 *
 * The plan is built in double (struct lgl_plan_real_d, what the double
 * kernel reads) and then rounded once to float (struct lgl_plan_real_f, the
 * float and fast kernels).  Canonicalisation done here is what lets the
 * float kernel hold the extremes rows of lighting.md: light positions
 * scaled to a largest component of 1, GL_NORMALIZE / GL_RESCALE_NORMAL
 * folded into an O(1) normal matrix, NaN and Inf inputs replaced by the 0
 * they would make of their terms, and lights that cannot contribute dropped.
 *
 * The plan also decides which specialised light kernel runs for each light
 * (its variant) and whether the checked fast path may run at all
 * (plan_fast_path below).
 */
#include <float.h>
#include <stddef.h>
#include <string.h>

#include "light_internal.h"

_Static_assert(LGL_PLAN_MAX_LIGHTS == LGL_MAX_LIGHTS, "plan_private.h light count");

/* double -> float without the undefined behaviour of an out-of-range
 * conversion: beyond FLT_MAX the value is +-Inf, which the kernel treats
 * as the overflow it is (saturation). */
static float to_float(double x)
{
    if (x > FLT_MAX)
        return INFINITY;
    if (x < -FLT_MAX)
        return -INFINITY;
    return (float)x;
}

/* Two doubles at a time (one SSE2 register), for the plan update a
 * program may make per object (GCC vector extensions; the compiler does
 * not vectorize the scalar loops at -O2). */
typedef double v2d __attribute__((vector_size(16)));
typedef float v2f __attribute__((vector_size(8)));
typedef long long v2l __attribute__((vector_size(16)));

static v2d v2d_load(const double *p)
{
    v2d x;
    memcpy(&x, p, sizeof x);
    return x;
}

static v2d v2d_abs(v2d x) { return (v2d)((v2l)x & 0x7fffffffffffffffLL); }

/* A term that is fixed by the state: clamped like light_term in the
 * reference (NaN -> 0, +-Inf -> +-BIG). */
static double fixed_term(double t)
{
    if (isnan(t))
        return 0.0;
    /* fmin(fmax(t, -BIG), BIG) for t not NaN, as comparisons (fmin and
     * fmax are libm calls here) */
    return t < -LGL_LIGHT_BIG ? -LGL_LIGHT_BIG : t > LGL_LIGHT_BIG ? LGL_LIGHT_BIG : t;
}

static void compile_normal_matrix(const lgl_env *env, struct lgl_plan_private *p)
{
    double N[3][3];
    struct lgl_plan_real_d *d = &p->d;
    if (!lgl_normal_matrix(env->modelview, N)) {
        /* A zero matrix gives the zero normal for every vertex, which is
         * the policy for an undefined eye normal. */
        memset(d->normal_matrix, 0, sizeof d->normal_matrix);
        p->bits |= LGL_PLAN_NORMALS_ZERO;
        return;
    }
    double scale = 1.0;
    if (env->normalize) {
        /* Normalization discards the length, so scale N to a largest
         * entry of 1: the float product stays in range for modelviews
         * scaled by 1e+-20 and beyond.  Any rescale factor is a positive
         * scalar and is discarded with it. */
        double m = 0.0;
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                m = fabs(N[r][c]) > m ? fabs(N[r][c]) : m; /* fmax, NaN skipped */
        scale = 1.0 / m;
    } else if (env->rescale_normal) {
        /* Folded in double: for a modelview scaled by s, N ~ 1/s and the
         * factor ~ s, so the product is O(1) even where N alone is not. */
        scale = lgl_rescale_factor(N);
    }
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            d->normal_matrix[r * 3 + c] = N[r][c] * scale;
}

static void compile_face(const lgl_env *env, int face, struct lgl_plan_face_d *f)
{
    const lgl_material_params *m = &env->material[face];
    f->cm = lgl_cm_replaced(env, face);
    for (int c = 0; c < 3; c++) {
        f->emission[c] = fixed_term(lgl_finite_or_zero(m->emission[c]));
        f->scene[c] = fixed_term(lgl_finite_or_zero(m->ambient[c]) *
                                 lgl_finite_or_zero(env->scene_ambient[c]));
        f->base[c] = f->emission[c] + f->scene[c];
    }
    f->alpha = lgl_clamp01(lgl_finite_or_zero(m->diffuse[3]));
    f->shininess = m->shininess; /* outside [0,128] is the caller's error */
    f->half_shininess = 0.5 * m->shininess;
    f->shiny = m->shininess != 0.0;
}

/* True when the light can contribute, with its canonical geometry in *pl. */
static bool compile_light_geometry(const lgl_light_params *l, struct lgl_plan_light_d *pl)
{
    double P[4];
    if (!lgl_canonical_position(l->position, P))
        return false; /* NaN/Inf position: every term of the light is 0 */
    for (int i = 0; i < 4; i++)
        pl->position[i] = P[i];
    if (P[3] != 0.0) {
        pl->bits |= LGL_PLAN_LIGHT_POSITIONAL;
        /* Canonical w is in (0,1], so 1/w >= 1. */
        pl->inv_w = 1.0 / P[3];
        const double *k = l->attenuation;
        if (!isfinite(k[0]) || !isfinite(k[1]) || !isfinite(k[2]))
            return false;
        for (int i = 0; i < 3; i++)
            pl->k[i] = k[i] == 0.0 ? 0.0 : k[i]; /* -0 -> +0 */
        /* The fast path measures |D| = |P.xyz - V.xyz P.w| = d P.w; a
         * zero coefficient stays exactly 0 (never 0 x Inf). */
        pl->k1w = pl->k[1] == 0.0 ? 0.0 : pl->k[1] * pl->inv_w;
        pl->k2w = pl->k[2] == 0.0 ? 0.0 : (pl->k[2] * pl->inv_w) * pl->inv_w;
        if (k[1] != 0.0 || k[2] != 0.0)
            pl->bits |= LGL_PLAN_LIGHT_ATTENUATED;
        else
            pl->att = k[0] == 0.0 ? INFINITY : 1.0 / k[0];
    } else {
        double L[3], H[3];
        bool l_ok = lgl_normalize3(P, L);
        /* A directional light at (0,0,0,0) has no L: no diffuse or
         * specular (L = 0 gives n.L = 0), and no spot either, so with a
         * cone it cannot contribute at all.  The kernel can then treat
         * every directional L as defined. */
        if (!l_ok && l->spot_cutoff != 180.0)
            return false;
        double sum[3] = {L[0], L[1], L[2] + 1.0}; /* L + E, infinite viewer */
        pl->half_ok = l_ok && lgl_normalize3(sum, H);
        for (int i = 0; i < 3; i++) {
            pl->direction[i] = L[i];
            pl->half[i] = pl->half_ok ? H[i] : 0.0;
        }
        pl->k[0] = 1.0; /* att = 1 for the general path's formula */
        pl->att = 1.0;
    }
    pl->spot_const = 1.0;
    if (l->spot_cutoff != 180.0) {
        double s[3];
        if (!isfinite(l->spot_cutoff) || !isfinite(l->spot_exponent))
            return false;
        if (!lgl_normalize3(l->spot_direction, s))
            return false; /* zero spot direction: spot_i = 0 everywhere */
        pl->bits |= LGL_PLAN_LIGHT_SPOT;
        for (int i = 0; i < 3; i++)
            pl->spot_direction[i] = s[i];
        pl->spot_cos = lgl_spot_cos(l->spot_cutoff);
        pl->spot_exponent = l->spot_exponent;
        if (!(pl->bits & LGL_PLAN_LIGHT_POSITIONAL)) {
            /* L is constant, so is the spot factor. */
            double c = -(pl->direction[0] * s[0] + pl->direction[1] * s[1] + pl->direction[2] * s[2]);
            pl->spot_const = c >= pl->spot_cos ? pow(fmax(c, 0.0), l->spot_exponent) : 0.0;
        }
    }
    return true;
}

static const double *light_colour(const lgl_light_params *l, int term)
{
    return term == LGL_TERM_AMBIENT ? l->ambient : term == LGL_TERM_DIFFUSE ? l->diffuse : l->specular;
}

static const double *material_colour(const lgl_material_params *m, int term)
{
    return term == LGL_TERM_AMBIENT ? m->ambient : term == LGL_TERM_DIFFUSE ? m->diffuse : m->specular;
}

static unsigned cm_bit(int term)
{
    return term == LGL_TERM_AMBIENT ? LGL_CMP_AMBIENT
           : term == LGL_TERM_DIFFUSE ? LGL_CMP_DIFFUSE
                                      : LGL_CMP_SPECULAR;
}

/* The light x material products of the terms in `terms` (bit per
 * LGL_TERM_*), of the faces lit: the back face's only when two-sided
 * (nothing reads them otherwise; left 0, as lgl_plan_compile's memset
 * leaves them, so a kept plan stays equal to a fresh one). */
static void light_products(const lgl_env *env, const lgl_light_params *l, struct lgl_plan_light_d *pl,
                           unsigned terms)
{
    for (int term = 0; term < 3; term++) {
        if (!(terms & (1u << term)))
            continue;
        const double *light = light_colour(l, term);
        for (int c = 0; c < 3; c++)
            pl->colour[term][c] = lgl_finite_or_zero(light[c]);
        for (int face = 0; face < (env->two_side ? 2 : 1); face++) {
            const double *material = material_colour(&env->material[face], term);
            for (int c = 0; c < 3; c++)
                pl->product[face][term][c] = pl->colour[term][c] * lgl_finite_or_zero(material[c]);
        }
    }
}

static bool nonzero3(const double *v) { return v[0] != 0.0 || v[1] != 0.0 || v[2] != 0.0; }

/* Whether any term of the light can be non-zero on the faces lit, and its
 * specular bits, from its products and colours. */
static bool light_contributes(const lgl_env *env, const struct lgl_plan_real_d *p, struct lgl_plan_light_d *pl)
{
    bool any = false;
    int faces = env->two_side ? 2 : 1;
    for (int face = 0; face < faces; face++) {
        for (int term = 0; term < 3; term++) {
            bool replaced = (p->face[face].cm & cm_bit(term)) != 0;
            bool nonzero = nonzero3(replaced ? pl->colour[term] : pl->product[face][term]);
            any = any || nonzero;
            if (term == LGL_TERM_SPECULAR && nonzero && isfinite(env->material[face].shininess))
                pl->bits |= face == 0 ? LGL_PLAN_LIGHT_SPECULAR_FRONT : LGL_PLAN_LIGHT_SPECULAR_BACK;
        }
    }
    return any;
}

static void compile_bits(const lgl_env *env, struct lgl_plan_private *p)
{
    if (env->local_viewer)
        p->bits |= LGL_PLAN_LOCAL_VIEWER;
    if (env->two_side)
        p->bits |= LGL_PLAN_TWO_SIDE;
    if (env->separate_specular)
        p->bits |= LGL_PLAN_SEPARATE_SPECULAR;
    if (env->color_material)
        p->bits |= LGL_PLAN_COLOR_MATERIAL;
    if (env->normalize)
        p->bits |= LGL_PLAN_NORMALIZE;
    else if (env->rescale_normal)
        p->bits |= LGL_PLAN_RESCALE;
    if (p->d.face[0].shiny)
        p->bits |= LGL_PLAN_SHINY_FRONT;
    if (p->d.face[1].shiny)
        p->bits |= LGL_PLAN_SHINY_BACK;
    /* The specular model: the kernels read this bit, nothing else here
     * depends on it (kernel_body.h, "Phong's specular"). */
    if (env->phong)
        p->bits |= LGL_PLAN_PHONG;
}

static int light_variant(unsigned bits)
{
    int v = (bits & LGL_PLAN_LIGHT_POSITIONAL) ? LGL_VARIANT_POSITIONAL : LGL_VARIANT_DIRECTIONAL;
    if (bits & (LGL_PLAN_LIGHT_SPECULAR_FRONT | LGL_PLAN_LIGHT_SPECULAR_BACK))
        v |= LGL_VARIANT_SPEC;
    if (bits & LGL_PLAN_LIGHT_POSITIONAL) {
        if (bits & LGL_PLAN_LIGHT_ATTENUATED)
            v |= LGL_VARIANT_ATT;
        if (bits & LGL_PLAN_LIGHT_SPOT)
            v |= LGL_VARIANT_SPOT;
    }
    return v;
}

/* The bounds the checked fast path relies on (kernel_body.h, "the fast
 * path"): it drops the per-term clamp to +-BIG, so it may run only when no
 * term can reach BIG.  A term is att x spot x factor x coefficient with
 * spot <= 1 and, for the vertices the fast path accepts (eye normal of
 * length^2 <= 1 + 2^-8, colours within +-4), diffuse factor <= 1.002 and
 * specular factor <= 1.002^128 < 1.3.  So: every light's attenuation must
 * be bounded (k0 > 0: att <= 1/k0), and 1.3 x att_max x the largest
 * coefficient must stay far below BIG. */
#define FAST_COLOUR_BOUND 4.0

/* fmax(m, |v[i]|) over v, written as a comparison (fmax is a libm call
 * here): m is never NaN, and a NaN |v[i]| compares false and is skipped,
 * as fmax skips it. */
static inline double max_abs(const double *v, int n)
{
    /* two lanes of the same comparison, then across them */
    v2d m = {0.0, 0.0};
    int i = 0;
    _Pragma("GCC unroll 9") for (; i + 2 <= n; i += 2)
    {
        v2d a = v2d_abs(v2d_load(v + i));
        v2l gt = a > m; /* false for NaN: skipped */
        m = (v2d)(((v2l)a & gt) | ((v2l)m & ~gt));
    }
    double r = m[0] > m[1] ? m[0] : m[1];
    for (; i < n; i++)
        r = fabs(v[i]) > r ? fabs(v[i]) : r;
    return r;
}

/* fmax(m, x) for m never NaN, as a comparison (a NaN x is skipped, as
 * fmax skips it). */
static double max_of(double m, double x)
{
    return x > m ? x : m;
}

static bool plan_fast_path(const struct lgl_plan_private *p)
{
    const struct lgl_plan_real_d *d = &p->d;
    double coefficient = 0.0;
    for (int face = 0; face < 2; face++)
        if (d->face[face].cm & LGL_CMP_AMBIENT)
            coefficient = max_of(coefficient, FAST_COLOUR_BOUND * max_abs(d->scene_ambient, 3));
    for (int i = 0; i < p->light_count; i++) {
        const struct lgl_plan_light_d *pl = &d->light[i];
        double att = 1.0;
        if (pl->bits & LGL_PLAN_LIGHT_POSITIONAL) {
            if (!(pl->k[0] > 0.0))
                return false; /* att may be +Inf: saturation needs the clamp */
            att = 1.0 / pl->k[0];
        }
        /* the faces lit: [face][term][rgb], 9 a face */
        double products = (p->bits & LGL_PLAN_TWO_SIDE) ? max_abs(&pl->product[0][0][0], 18)
                                                        : max_abs(&pl->product[0][0][0], 9);
        double k = max_of(products, FAST_COLOUR_BOUND * max_abs(&pl->colour[0][0], 9));
        coefficient = max_of(coefficient, att * k);
    }
    return 1.3 * coefficient <= LGL_LIGHT_BIG / 64.0;
}

/* ---- the float copy ----------------------------------------------------- */

/* to_float of n values, two at a time and without a branch per pair:
 * values beyond +-FLT_MAX are converted as 0, then replaced by +-Inf, so
 * no conversion leaves float's range.  Inline: it is called with a
 * constant n at each site of the per-object plan update. */
typedef int v2i __attribute__((vector_size(8)));

static inline v2f to_float2(v2d x)
{
    v2l hi = x > FLT_MAX, lo = x < -FLT_MAX; /* false for NaN: it converts as itself */
    v2f f = __builtin_convertvector((v2d)((v2l)x & ~(hi | lo)), v2f);
    v2i hi32 = __builtin_convertvector(hi, v2i), lo32 = __builtin_convertvector(lo, v2i);
    const v2i inf = {0x7f800000, 0x7f800000}, ninf = {(int)0xff800000u, (int)0xff800000u};
    return (v2f)(((v2i)f & ~(hi32 | lo32)) | (hi32 & inf) | (lo32 & ninf));
}

static inline void to_float_n(float *dst, const double *src, int n)
{
    int i = 0;
    _Pragma("GCC unroll 9") for (; i + 2 <= n; i += 2)
    {
        v2f f = to_float2(v2d_load(src + i));
        memcpy(dst + i, &f, sizeof f);
    }
    if (i < n)
        dst[i] = to_float(src[i]);
}

static void round_face(struct lgl_plan_face_f *f, const struct lgl_plan_face_d *d)
{
    f->cm = d->cm;
    to_float_n(f->emission, d->emission, 3);
    to_float_n(f->scene, d->scene, 3);
    for (int c = 0; c < 3; c++)
        f->base[c] = f->emission[c] + f->scene[c]; /* float sum, as the kernel's */
    f->alpha = to_float(d->alpha);
    f->shininess = to_float(d->shininess);
    f->half_shininess = to_float(d->half_shininess);
    f->shiny = d->shiny;
}

static void round_light(struct lgl_plan_light_f *f, const struct lgl_plan_light_d *d)
{
    f->bits = d->bits;
    f->variant = d->variant;
    to_float_n(f->position, d->position, 4);
    /* 1/w of the float w, so that w underflowing float gives +Inf (the
     * far-light limit), as it would for the float kernel's own division. */
    f->inv_w = f->position[3] != 0.0f ? to_float(1.0 / (double)f->position[3]) : INFINITY;
    f->k1w = to_float(d->k1w);
    f->k2w = to_float(d->k2w);
    to_float_n(f->direction, d->direction, 3);
    to_float_n(f->half, d->half, 3);
    f->half_ok = d->half_ok;
    to_float_n(f->spot_direction, d->spot_direction, 3);
    f->spot_cos = to_float(d->spot_cos);
    f->spot_exponent = to_float(d->spot_exponent);
    f->spot_const = to_float(d->spot_const);
    to_float_n(f->k, d->k, 3);
    f->att = to_float(d->att);
    to_float_n(&f->product[0][0][0], &d->product[0][0][0], 18);
    to_float_n(&f->colour[0][0], &d->colour[0][0], 9);
}

static void round_plan(struct lgl_plan_private *p)
{
    to_float_n(p->f.modelview, p->d.modelview, 16);
    to_float_n(p->f.normal_matrix, p->d.normal_matrix, 9);
    to_float_n(p->f.scene_ambient, p->d.scene_ambient, 3);
    for (int face = 0; face < 2; face++)
        round_face(&p->f.face[face], &p->d.face[face]);
    for (int i = 0; i < p->light_count; i++)
        round_light(&p->f.light[i], &p->d.light[i]);
}

void lgl_plan_compile(lgl_plan *plan, const lgl_env *env, enum lgl_precision precision)
{
    memset(plan, 0, sizeof *plan);
    plan->precision = precision;
    plan->produces_secondary = env->separate_specular;
    plan->produces_back = env->two_side;
    plan->env = *env;

    struct lgl_plan_private *p = &plan->priv;
    struct lgl_plan_real_d *d = &p->d;
    for (int i = 0; i < 16; i++)
        d->modelview[i] = env->modelview[i];
    compile_normal_matrix(env, p);
    for (int c = 0; c < 3; c++)
        d->scene_ambient[c] = lgl_finite_or_zero(env->scene_ambient[c]);
    compile_face(env, 0, &d->face[0]);
    compile_face(env, 1, &d->face[1]);
    compile_bits(env, p);

    for (int i = 0; i < LGL_MAX_LIGHTS; i++) {
        const lgl_light_params *l = &env->light[i];
        struct lgl_plan_light_d *pl = &d->light[p->light_count];
        memset(pl, 0, sizeof *pl);
        if (!l->enabled || !compile_light_geometry(l, pl))
            continue;
        light_products(env, l, pl, 7u); /* every term */
        if (!light_contributes(env, d, pl)) {
            p->colour_dropped |= 1u << i;
            continue;
        }
        pl->bits |= LGL_PLAN_LIGHT_ACTIVE;
        pl->variant = light_variant(pl->bits);
        p->light_bits[i] = pl->bits;
        p->light_index[p->light_count] = i;
        p->light_count++;
    }
    p->fast_path = plan_fast_path(p);
    round_plan(p);
    p->valid = true;
}

/* ---- following the state: what each part of it feeds ------------------- */

/* Bitwise equality of n doubles: a value that changes at all (NaN, -0)
 * counts as changed. */
static bool same(const double *a, const double *b, size_t n)
{
    return memcmp(a, b, n * sizeof(double)) == 0;
}

/* A light's numbers, ambient to attenuation, are 24 contiguous doubles
 * (checked below); a light disabled in both is not compiled (lgl_plan_compile
 * skips it), so its numbers cannot change the plan. */
enum { LIGHT_NUMBERS = 24 };
_Static_assert(offsetof(lgl_light_params, attenuation) + 3 * sizeof(double) ==
                   offsetof(lgl_light_params, ambient) + LIGHT_NUMBERS * sizeof(double),
               "lgl_light_params' numbers are not contiguous from ambient to attenuation");

static bool same_light(const lgl_light_params *a, const lgl_light_params *b)
{
    if (a->enabled != b->enabled)
        return false;
    return !a->enabled || same(a->ambient, b->ambient, LIGHT_NUMBERS);
}

static bool same_material(const lgl_material_params *a, const lgl_material_params *b)
{
    /* all 17 doubles of it (the size check below) */
    return same(a->emission, b->emission, sizeof *a / sizeof(double));
}

/* Everything but the modelview and the materials: what, changed, compiles
 * the plan again.  Every field of lgl_env is compared here or below; the
 * size check makes a new field fail to build until it is. */
_Static_assert(sizeof(lgl_light_params) == 25 * sizeof(double) && sizeof(lgl_material_params) == 17 * sizeof(double) &&
                   offsetof(lgl_env, modelview) == offsetof(lgl_env, scene_ambient) + 6 * sizeof(double) &&
                   sizeof(lgl_env) == offsetof(lgl_env, modelview) + 16 * sizeof(double),
               "lgl_env has a field that plan.c's comparisons (same_light, same_material, same_shape_inputs) do not read");

static bool same_shape_inputs(const lgl_env *a, const lgl_env *b)
{
    for (int i = 0; i < LGL_MAX_LIGHTS; i++)
        if (!same_light(&a->light[i], &b->light[i]))
            return false;
    return same(a->scene_ambient, b->scene_ambient, 4) && a->local_viewer == b->local_viewer &&
           a->two_side == b->two_side && a->separate_specular == b->separate_specular &&
           a->color_material == b->color_material && a->cm_faces == b->cm_faces && a->cm_mode == b->cm_mode &&
           a->normalize == b->normalize && a->rescale_normal == b->rescale_normal && a->phong == b->phong;
}

/* The upper 3x3 of a column-major 4x4: what the normal matrix reads. */
static bool same_upper3x3(const double *a, const double *b)
{
    return same(a, b, 3) && same(a + 4, b + 4, 3) && same(a + 8, b + 8, 3);
}

static void update_modelview(lgl_plan *plan, const lgl_env *env)
{
    struct lgl_plan_private *p = &plan->priv;
    if (!same_upper3x3(env->modelview, plan->env.modelview)) {
        p->bits &= ~(unsigned)LGL_PLAN_NORMALS_ZERO;
        compile_normal_matrix(env, p);
        to_float_n(p->f.normal_matrix, p->d.normal_matrix, 9);
    }
    memcpy(plan->env.modelview, env->modelview, sizeof plan->env.modelview);
    memcpy(p->d.modelview, env->modelview, sizeof p->d.modelview);
    to_float_n(p->f.modelview, p->d.modelview, 16);
}

/* The terms (bit per LGL_TERM_*) whose material colour differs; the
 * products of the others, light and material unchanged, stay. */
static unsigned changed_terms(const lgl_material_params *a, const lgl_material_params *b)
{
    return (same(a->ambient, b->ambient, 3) ? 0u : 1u << LGL_TERM_AMBIENT) |
           (same(a->diffuse, b->diffuse, 3) ? 0u : 1u << LGL_TERM_DIFFUSE) |
           (same(a->specular, b->specular, 3) ? 0u : 1u << LGL_TERM_SPECULAR);
}

/* New materials: the faces, the light x material products and with them
 * the specular bits, variants and the fast path.  False when the set of
 * contributing lights changes: then the plan is compiled whole. */
static bool update_materials(lgl_plan *plan, const lgl_env *env)
{
    struct lgl_plan_private *p = &plan->priv;
    struct lgl_plan_real_d *d = &p->d;
    if (p->colour_dropped)
        return false;
    unsigned terms = changed_terms(&env->material[0], &plan->env.material[0]) |
                     changed_terms(&env->material[1], &plan->env.material[1]);
    compile_face(env, 0, &d->face[0]);
    compile_face(env, 1, &d->face[1]);
    p->bits &= LGL_PLAN_NORMALS_ZERO;
    compile_bits(env, p);
    for (int k = 0; k < p->light_count; k++) {
        struct lgl_plan_light_d *pl = &d->light[k];
        int i = p->light_index[k];
        pl->bits &= ~(unsigned)(LGL_PLAN_LIGHT_SPECULAR_FRONT | LGL_PLAN_LIGHT_SPECULAR_BACK);
        light_products(env, &env->light[i], pl, terms);
        if (!light_contributes(env, d, pl))
            return false;
        pl->variant = light_variant(pl->bits);
        p->light_bits[i] = pl->bits;
    }
    p->fast_path = plan_fast_path(p);
    for (int face = 0; face < 2; face++)
        round_face(&p->f.face[face], &d->face[face]);
    /* of a light, only its bits, variant and the changed terms' products
     * (from the first changed term to the last) read the material */
    int lo = terms ? __builtin_ctz(terms) : 0, n = terms ? 3 * (32 - __builtin_clz(terms) - lo) : 0;
    for (int k = 0; k < p->light_count; k++) {
        struct lgl_plan_light_f *f = &p->f.light[k];
        f->bits = d->light[k].bits;
        f->variant = d->light[k].variant;
        for (int face = 0; face < (env->two_side ? 2 : 1); face++)
            to_float_n(f->product[face][lo], d->light[k].product[face][lo], n);
    }
    memcpy(plan->env.material, env->material, sizeof plan->env.material);
    return true;
}

void lgl_plan_update(lgl_plan *plan, const lgl_env *env, enum lgl_precision precision)
{
    if (!plan->priv.valid || plan->precision != precision || !same_shape_inputs(env, &plan->env)) {
        lgl_plan_compile(plan, env, precision);
        return;
    }
    if (!same_material(&env->material[0], &plan->env.material[0]) ||
        !same_material(&env->material[1], &plan->env.material[1])) {
        if (!update_materials(plan, env)) {
            lgl_plan_compile(plan, env, precision);
            return;
        }
    }
    if (!same(env->modelview, plan->env.modelview, 16))
        update_modelview(plan, env);
}

unsigned lgl_plan_bits(const lgl_plan *plan)
{
    return plan->priv.bits;
}

unsigned lgl_plan_light_bits(const lgl_plan *plan, int light)
{
    if (light < 0 || light >= LGL_MAX_LIGHTS)
        return 0;
    return plan->priv.light_bits[light];
}

unsigned lgl_plan_kernel_bits(const lgl_plan *plan)
{
    const struct lgl_plan_private *p = &plan->priv;
    unsigned bits = p->fast_path ? LGL_KERNEL_FAST_PATH : 0;
    for (int i = 0; i < p->light_count; i++) {
        const struct lgl_plan_light_d *pl = &p->d.light[i];
        if (pl->variant & LGL_VARIANT_SPEC)
            bits |= LGL_KERNEL_SPECULAR;
        if ((pl->bits & LGL_PLAN_LIGHT_SPOT) && pl->spot_exponent != 0.0)
            bits |= LGL_KERNEL_SPOT_POW;
    }
    return bits;
}

int lgl_plan_light_variant(const lgl_plan *plan, int light)
{
    const struct lgl_plan_private *p = &plan->priv;
    if (light < 0 || light >= LGL_MAX_LIGHTS || !p->light_bits[light])
        return -1;
    int packed = 0;
    for (int i = 0; i < light; i++)
        packed += p->light_bits[i] != 0;
    return p->d.light[packed].variant;
}
