/* The reference evaluator: lighting.md for one vertex, in double precision.
 *
 * This is the oracle that every other path is tested against, so it is
 * written to be checked against the contract line by line, not to be fast.
 * Each step decided by the contract's "policy at the extremes" table, or by
 * a decision documented in README.md, is marked [policy].  The float kernel
 * (kernel.c) computes the same thing and must agree with it everywhere.
 */
#include <float.h>
#include <string.h>

#include "light_internal.h"

/* A unit direction that may be undefined (the direction of 0, or of NaN). */
struct direction {
    double v[3];
    bool ok;
};

/* The vertex in eye coordinates. */
struct eye_vertex {
    double V[4];        /* position, w >= 0; meaningful only when V_ok */
    bool V_ok;          /* false: position or modelview not finite */
    double n[3];        /* normal; zero when undefined */
    struct direction E; /* toward the eye */
};

/* One face's material after colour material, every colour sanitised. */
struct face_material {
    double emission[4], ambient[4], diffuse[4], specular[4];
    double shininess;
};

/* What a light's position gives for this vertex. */
struct light_geometry {
    bool positional;
    struct direction L; /* unit vector from V toward P */
    double d;           /* |V to P| (positional only); NaN when V is undefined */
};

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static bool finite3(const double a[3])
{
    return isfinite(a[0]) && isfinite(a[1]) && isfinite(a[2]);
}

static struct direction direction_of(const double a[3])
{
    struct direction d;
    d.ok = lgl_normalize3(a, d.v);
    return d;
}

/* ---- The vertex -------------------------------------------------------- */

/* V = modelview x p.  [policy] V is undefined when p or the modelview holds
 * NaN or Inf; every term that depends on V is then 0.  A negative w is
 * negated (the same homogeneous point) so that the homogeneous difference
 * P.xyz*V.w - V.xyz*P.w points from V toward P as GL 2.1 section 2.14.1
 * defines it through divided coordinates. */
static bool eye_position(const double mv[16], const double p[4], double V[4])
{
    bool ok = true;
    for (int r = 0; r < 4; r++) {
        V[r] = mv[r] * p[0] + mv[4 + r] * p[1] + mv[8 + r] * p[2] + mv[12 + r] * p[3];
        ok = ok && isfinite(V[r]);
    }
    if (V[3] < 0.0)
        for (int r = 0; r < 4; r++)
            V[r] = -V[r];
    return ok;
}

/* n = N x normal with N the inverse-transpose of the upper 3x3 modelview,
 * then GL_RESCALE_NORMAL, then GL_NORMALIZE (both may be on). */
static void eye_normal(const lgl_env *env, const double obj[3], double n[3])
{
    double N[3][3];
    double o[3] = {obj[0], obj[1], obj[2]};
    n[0] = n[1] = n[2] = 0.0;
    if (!finite3(o))
        return; /* [policy] NaN/Inf normal: no diffuse, no specular */
    if (!lgl_normal_matrix(env->modelview, N))
        return; /* [policy] singular modelview: no eye normal */
    if (env->normalize) {
        /* Only the direction survives normalization, so scale the input
         * to a largest component of 1 first: keeps N x o in range. */
        double m = fmax(fmax(fabs(o[0]), fabs(o[1])), fabs(o[2]));
        if (m > 0.0)
            for (int i = 0; i < 3; i++)
                o[i] /= m;
    }
    for (int r = 0; r < 3; r++)
        n[r] = N[r][0] * o[0] + N[r][1] * o[1] + N[r][2] * o[2];
    if (env->rescale_normal) {
        double f = lgl_rescale_factor(N);
        for (int r = 0; r < 3; r++)
            n[r] *= f;
    }
    if (env->normalize)
        lgl_normalize3(n, n); /* [policy] zero normal stays the zero vector */
}

/* E: (0,0,1) for the infinite viewer, normalize(-V) for the local one. */
static struct direction eye_direction(const lgl_env *env, const double V[4], bool V_ok)
{
    struct direction E = {{0.0, 0.0, 1.0}, true};
    if (!env->local_viewer)
        return E;
    if (!V_ok) {
        E.ok = false; /* [policy] position NaN: no specular for this vertex */
        return E;
    }
    if (V[0] == 0.0 && V[1] == 0.0 && V[2] == 0.0)
        return E; /* [policy] vertex at the eye: E = (0,0,1) */
    double toward_eye[3] = {-V[0], -V[1], -V[2]};
    return direction_of(toward_eye);
}

/* ---- One light --------------------------------------------------------- */

/* False when the light's position is not finite: [policy] then all of its
 * terms are 0. */
static bool light_geometry(const lgl_light_params *l, const struct eye_vertex *vx,
                           struct light_geometry *g)
{
    double P[4];
    if (!lgl_canonical_position(l->position, P))
        return false;
    g->positional = P[3] != 0.0;
    g->d = NAN;
    if (!g->positional) {
        g->L = direction_of(P); /* normalize(P.xyz) */
        return true;
    }
    if (!vx->V_ok) {
        g->L = direction_of((double[3]){NAN, NAN, NAN});
        return true;
    }
    const double *V = vx->V;
    /* The homogeneous difference; both w >= 0, so it points from V to P.
     * With w = 1e-30 it is P.xyz*V.w to first order: the directional limit. */
    double D[3];
    for (int i = 0; i < 3; i++)
        D[i] = P[i] * V[3] - V[i] * P[3];
    g->L = direction_of(D); /* [policy] d = 0: L undefined, no diffuse/specular */
    double len = lgl_length3(D);
    /* D = (P/P.w - V/V.w) P.w V.w, so this is the distance in divided
     * coordinates; +Inf for a vertex at infinity or a light whose w
     * underflowed, which the attenuation turns into its limit. */
    if (len == 0.0)
        g->d = 0.0;
    else
        g->d = V[3] == 0.0 ? INFINITY : len / P[3] / V[3];
    return true;
}

/* log2 att = -log2(k0 + k1 d + k2 d^2), 0 for a directional light.  The
 * factors of a term are multiplied as a sum of their logarithms (see
 * light_term), so att itself never under- or overflows: a far light's
 * tiny att still meets a huge specular factor. */
static double attenuation_log2(const lgl_light_params *l, const struct light_geometry *g)
{
    if (!g->positional)
        return 0.0;
    const double *k = l->attenuation;
    if (!isfinite(k[0]) || !isfinite(k[1]) || !isfinite(k[2]))
        return NAN; /* [policy] NaN/Inf coefficient: all the light's terms 0 */
    /* [policy] A zero coefficient contributes 0, never 0 x Inf (a light at
     * 1e20) or 0 x NaN.  (k2 d) d rather than k2 d^2: d^2 overflows first. */
    double d = g->d;
    double linear = k[1] == 0.0 ? 0.0 : k[1] * d;
    double quadratic = k[2] == 0.0 ? 0.0 : (k[2] * d) * d;
    /* [policy] den = 0: att = +Inf, "saturate" (see light_term) */
    return -log2(k[0] + linear + quadratic);
}

/* log2 of x^e for x >= 0: -Inf for x = 0 (the factor is exactly 0), and
 * [policy] 0 for e = 0 whatever x is, as IEEE pow(0, 0) = 1. */
static double power_log2(double x, double e)
{
    return e == 0.0 ? 0.0 : e * log2(x);
}

/* log2 spot_i of lighting.md (-Inf: spot_i = 0). */
static double spot_log2(const lgl_light_params *l, const struct direction *L)
{
    if (l->spot_cutoff == 180.0)
        return 0.0; /* no cone */
    if (!isfinite(l->spot_cutoff) || !isfinite(l->spot_exponent))
        return -INFINITY; /* [policy] NaN/Inf parameter: the light's terms are 0 */
    struct direction s = direction_of(l->spot_direction);
    /* [policy] A zero spot direction, or an undefined L (light at the
     * vertex), leaves the angle undefined: outside every cone. */
    if (!s.ok || !L->ok)
        return -INFINITY;
    double c = -dot3(L->v, s.v);
    if (c < lgl_spot_cos(l->spot_cutoff))
        return -INFINITY;
    return power_log2(fmax(c, 0.0), l->spot_exponent);
}

/* log2 max(r.E, 0) for Phong's r = 2(n.L)n - L, called with n.L > 0:
 * r.E = 2(n.L)(n.E) - L.E.  r is not renormalized: it is a unit vector
 * for a unit n, and for another n the factor uses n as given, as Blinn's
 * n.H does.  Where 2(n.L)(n.E) leaves double's range (a long normal
 * without GL_NORMALIZE) L.E, at most 1, is lost in it anyway: the
 * logarithm of the product is taken as a sum instead.  No NaN: a zero
 * normal never gets here (n.L = 0), and an undefined product is 0. */
static double reflection_log2(const double n[3], const double L[3], const double E[3])
{
    double ndl = dot3(n, L), nde = dot3(n, E);
    double product = 2.0 * ndl * nde;
    if (isfinite(product)) {
        double rv = product - dot3(L, E);
        return rv > 0.0 ? log2(rv) : -INFINITY;
    }
    return nde > 0.0 ? 1.0 + log2(ndl) + log2(nde) : -INFINITY;
}

/* log2 of f_i * max(n.H, 0)^shininess (-Inf: the factor is 0), or with
 * phong set f_i * max(r.E, 0)^shininess. */
static double specular_factor_log2(const double n[3], const struct direction *L, const struct direction *E,
                                   double shininess, bool phong)
{
    if (!L->ok || !(dot3(n, L->v) > 0.0))
        return -INFINITY; /* f_i = 0: diffuse squashes specular */
    if (!E->ok || !isfinite(shininess))
        return -INFINITY; /* [policy] undefined E; NaN/Inf shininess */
    if (phong) /* r.E is defined wherever L and E are: no H = 0 case */
        return shininess == 0.0 ? 0.0 : shininess * reflection_log2(n, L->v, E->v);
    double sum[3] = {L->v[0] + E->v[0], L->v[1] + E->v[1], L->v[2] + E->v[2]};
    struct direction H = direction_of(sum);
    if (!H.ok)
        return -INFINITY; /* [policy] H = 0 (L exactly opposite E): specular 0 */
    /* [policy] max(x,0)^0 = 1 as IEEE pow, so with shininess 0 the factor
     * is f_i itself (Mesa computes (n.L)^(n.L) there). */
    return power_log2(fmax(dot3(n, H.v), 0.0), shininess);
}

/* One term att x spot x factor x colour, given log2(att x spot x factor)
 * (the factors' logarithms summed, so that no partial product leaves
 * double's range: (n.H)^128 of a long normal overflows while spot^128
 * underflows, and their product is an ordinary number).
 * [policy] A zero factor (log -Inf) or colour stays 0, even for att = +Inf
 * (+Inf - Inf is NaN here: 0 too); NaN drops the term; att = +Inf
 * ("saturate") or an overflow gives +-LGL_LIGHT_BIG with the sign of the
 * colour, which the final clamp makes 1 or 0. */
static double light_term(double factor_log2, double colour)
{
    if (colour == 0.0 || isnan(factor_log2) || factor_log2 == -INFINITY)
        return 0.0;
    double f = exp2(factor_log2);
    double t = f * colour;
    if (!(f >= DBL_MIN && f <= DBL_MAX)) /* the factor alone is beyond double */
        t = copysign(exp2(factor_log2 + log2(fabs(colour))), colour);
    return fmin(fmax(t, -LGL_LIGHT_BIG), LGL_LIGHT_BIG);
}

/* sum += t, keeping in *carry what the rounding of the sum loses (Neumaier's
 * compensated summation): a finite term beside two huge ones that cancel
 * (light colours 3e38 and -3e38, each term clamped to +-BIG) survives. */
static void accumulate(double *sum, double *carry, double t)
{
    double s = *sum + t;
    *carry += fabs(*sum) >= fabs(t) ? (*sum - s) + t : (t - s) + *sum;
    *sum = s;
}

/* ---- One face ---------------------------------------------------------- */

static void copy_sanitised(double dst[4], const double src[4])
{
    for (int i = 0; i < 4; i++)
        dst[i] = lgl_finite_or_zero(src[i]); /* [policy] NaN/Inf colour: term 0 */
}

/* The material of face (0 front, 1 back), with the current colour in place
 * of the parameters that colour material selects for that face. */
static void face_material(const lgl_env *env, int face, const double color[4],
                          struct face_material *m)
{
    const lgl_material_params *src = &env->material[face];
    unsigned cm = lgl_cm_replaced(env, face);
    copy_sanitised(m->emission, (cm & LGL_CMP_EMISSION) ? color : src->emission);
    copy_sanitised(m->ambient, (cm & LGL_CMP_AMBIENT) ? color : src->ambient);
    copy_sanitised(m->diffuse, (cm & LGL_CMP_DIFFUSE) ? color : src->diffuse);
    copy_sanitised(m->specular, (cm & LGL_CMP_SPECULAR) ? color : src->specular);
    m->shininess = src->shininess;
}

static void light_face(const lgl_env *env, int face, const struct eye_vertex *vx,
                       const double color[4], double primary[4], double secondary[4])
{
    struct face_material m;
    face_material(env, face, color, &m);
    double sign = face == 0 ? 1.0 : -1.0; /* the back colour uses -n */
    double n[3] = {sign * vx->n[0], sign * vx->n[1], sign * vx->n[2]};
    double scene_ambient[4];
    copy_sanitised(scene_ambient, env->scene_ambient);

    /* [c]: the sums and their carries (accumulate) */
    double sum[3] = {0.0, 0.0, 0.0}, carry[3] = {0.0, 0.0, 0.0};
    double specular_sum[3] = {0.0, 0.0, 0.0}, specular_carry[3] = {0.0, 0.0, 0.0};
    for (int c = 0; c < 3; c++) {
        accumulate(&sum[c], &carry[c], light_term(0.0, m.emission[c]));
        accumulate(&sum[c], &carry[c], light_term(0.0, m.ambient[c] * scene_ambient[c]));
    }

    for (int i = 0; i < LGL_MAX_LIGHTS; i++) {
        const lgl_light_params *l = &env->light[i];
        struct light_geometry g;
        if (!l->enabled || !light_geometry(l, vx, &g))
            continue;
        double la[4], ld[4], ls[4];
        copy_sanitised(la, l->ambient);
        copy_sanitised(ld, l->diffuse);
        copy_sanitised(ls, l->specular);
        /* log2 of att x spot, then of each term's whole factor */
        double att_spot = attenuation_log2(l, &g) + spot_log2(l, &g.L);
        double diffuse = g.L.ok ? fmax(dot3(n, g.L.v), 0.0) : 0.0;
        double diffuse_log2 = att_spot + log2(diffuse);
        double specular_log2 = att_spot + specular_factor_log2(n, &g.L, &vx->E, m.shininess, env->phong);
        for (int c = 0; c < 3; c++) {
            accumulate(&sum[c], &carry[c], light_term(att_spot, m.ambient[c] * la[c]));
            accumulate(&sum[c], &carry[c], light_term(diffuse_log2, m.diffuse[c] * ld[c]));
            accumulate(&specular_sum[c], &specular_carry[c],
                       light_term(specular_log2, m.specular[c] * ls[c]));
        }
    }

    for (int c = 0; c < 3; c++) {
        sum[c] += carry[c];
        specular_sum[c] += specular_carry[c];
        if (env->separate_specular) {
            primary[c] = lgl_clamp01(sum[c]);
            secondary[c] = lgl_clamp01(specular_sum[c]);
        } else {
            primary[c] = lgl_clamp01(sum[c] + specular_sum[c]);
        }
    }
    primary[3] = lgl_clamp01(m.diffuse[3]); /* alpha: the diffuse alpha */
    secondary[3] = 0.0;
}

void lgl_reference_light(const lgl_env *env, const double obj_position[4],
                         const double obj_normal[3], const double color[4],
                         lgl_ref_result *out)
{
    static const double white[4] = {1.0, 1.0, 1.0, 1.0}; /* GL's initial colour */
    struct eye_vertex vx;
    memset(out, 0, sizeof *out);
    vx.V_ok = eye_position(env->modelview, obj_position, vx.V);
    eye_normal(env, obj_normal, vx.n);
    vx.E = eye_direction(env, vx.V, vx.V_ok);
    if (!color)
        color = white;
    light_face(env, 0, &vx, color, out->front, out->front_secondary);
    if (env->two_side)
        light_face(env, 1, &vx, color, out->back, out->back_secondary);
}
