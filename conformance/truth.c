/* truth.c: the lighting equation of shared/design/lighting.md, evaluated in
 * double precision for one vertex, straight from the application-level
 * state.  Written from the contract alone -- it shares no code with
 * src/light -- so that litgl's double reference is checked too.
 *
 * Float extremes (1e30 normals, 1e20 lights, w = 1e-30, modelviews scaled
 * 1e+-20) are ordinary numbers in double, so the naive formula already
 * gives their limits here.  The cases the contract leaves undefined
 * follow its policy table, each marked [policy].
 */
#include <math.h>
#include <string.h>

#include "conf.h"

#define BIG 1048576.0 /* a saturating term; only its sign survives the clamp */

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Normalize in place; false (and a zero vector) for a zero or non-finite
 * input. */
static bool unit(double v[3])
{
    double len = sqrt(dot3(v, v));
    if (!(len > 0) || !isfinite(len)) {
        v[0] = v[1] = v[2] = 0;
        return false;
    }
    for (int i = 0; i < 3; i++)
        v[i] /= len;
    return true;
}

static double fin(double x)
{
    return isfinite(x) ? x : 0.0; /* [policy] NaN/Inf input: that term is 0 */
}

static double clamp01(double x)
{
    return x < 0 ? 0 : x > 1 ? 1 : x;
}

/* Inverse of the upper 3x3 of a column-major 4x4, by cofactors: inv[r][c]. */
static bool inverse3(const float m[16], double inv[3][3])
{
    double a[3][3];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            a[r][c] = m[4 * c + r];
    double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                 a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                 a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    if (!(det != 0) || !isfinite(det))
        return false;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
            inv[r][c] = (a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1]) / det;
        }
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            if (!isfinite(inv[r][c]))
                return false;
    return true;
}

/* The eye normal: inverse-transpose of the upper 3x3, then rescale, then
 * normalize.  [policy] a non-finite input or a singular modelview gives the
 * zero normal (no diffuse, no specular). */
static void eye_normal(const cf_state *s, const float obj[3], double n[3])
{
    double inv[3][3];
    n[0] = n[1] = n[2] = 0;
    if (!isfinite(obj[0]) || !isfinite(obj[1]) || !isfinite(obj[2]) || !inverse3(s->mv, inv))
        return;
    /* n_eye = obj x M^-1 (a row vector), i.e. (M^-1)^T obj. */
    for (int c = 0; c < 3; c++)
        n[c] = inv[0][c] * obj[0] + inv[1][c] * obj[1] + inv[2][c] * obj[2];
    if (s->rescale) {
        double f = 1.0 / sqrt(inv[2][0] * inv[2][0] + inv[2][1] * inv[2][1] + inv[2][2] * inv[2][2]);
        for (int c = 0; c < 3; c++)
            n[c] *= f;
    }
    if (s->normalize)
        unit(n); /* [policy] the zero normal stays zero */
}

/* The exact cosine at the angles where it is a small rational. */
static double cos_degrees(double deg)
{
    if (deg == 0)
        return 1;
    if (deg == 60)
        return 0.5;
    if (deg == 90)
        return 0;
    return cos(deg * 3.14159265358979323846 / 180.0);
}

typedef struct face_mat {
    double e[4], a[4], d[4], s[4], shin;
} face_mat;

static void material_of(const cf_state *s, int face, const float col[4], face_mat *m)
{
    const cf_material *src = &s->material[face];
    bool cm = s->color_material &&
              (s->cm_face == GL_FRONT_AND_BACK || (face == 0 ? s->cm_face == GL_FRONT : s->cm_face == GL_BACK));
    GLenum mode = s->cm_mode;
    for (int k = 0; k < 4; k++) {
        double c = col[k];
        m->e[k] = fin(cm && mode == GL_EMISSION ? c : src->emission[k]);
        m->a[k] = fin(cm && (mode == GL_AMBIENT || mode == GL_AMBIENT_AND_DIFFUSE) ? c : src->ambient[k]);
        m->d[k] = fin(cm && (mode == GL_DIFFUSE || mode == GL_AMBIENT_AND_DIFFUSE) ? c : src->diffuse[k]);
        m->s[k] = fin(cm && mode == GL_SPECULAR ? c : src->specular[k]);
    }
    m->shin = src->shininess;
}

/* att * r, where att may be +Inf ("saturate"): [policy] a zero r stays 0,
 * a non-zero one becomes +-BIG; a NaN drops the term.  Finite terms are
 * summed exactly as they are: the contract clamps only the sum. */
static double term(double att, double r)
{
    if (r == 0 || isnan(r) || isnan(att))
        return 0;
    if (isinf(att))
        return r > 0 ? BIG : -BIG;
    double t = att * r;
    return isnan(t) ? 0 : t;
}

/* *sum += t with the rounding error gathered in *lost (Neumaier): terms of
 * 1e38 that cancel exactly leave the small terms beside them intact. */
static void add_exact(double *sum, double *lost, double t)
{
    double r = *sum + t;
    if (isfinite(r)) /* an infinite sum has nothing to recover */
        *lost += fabs(*sum) >= fabs(t) ? (*sum - r) + t : (t - r) + *sum;
    *sum = r;
}

typedef struct vert {
    double V[4]; /* eye position, w >= 0 */
    bool V_ok;
    double n[3];
    double E[3];
    bool E_ok;
} vert;

typedef struct lightgeo {
    double L[3];
    bool L_ok;
    double att;  /* may be +Inf */
    double spot; /* spot factor, NaN when undefined */
    double spot_margin;
} lightgeo;

static bool light_eye(const cf_state *s, int i, double P[4], double S[3])
{
    const cf_light *l = &s->light[i];
    const float *m = s->light_mv;
    bool ok = true;
    for (int r = 0; r < 4; r++) {
        P[r] = 0;
        for (int k = 0; k < 4; k++)
            P[r] += (double)m[4 * k + r] * l->position[k];
        ok = ok && isfinite(P[r]);
    }
    for (int r = 0; r < 3; r++) {
        S[r] = 0;
        for (int k = 0; k < 3; k++)
            S[r] += (double)m[4 * k + r] * l->spot_direction[k];
    }
    if (P[3] < 0)
        for (int r = 0; r < 4; r++)
            P[r] = -P[r]; /* the same homogeneous point, w >= 0 */
    return ok;
}

static void geometry(const cf_state *s, int i, const vert *vx, lightgeo *g, bool *usable)
{
    const cf_light *l = &s->light[i];
    double P[4], S[3];
    *usable = light_eye(s, i, P, S); /* [policy] non-finite position: no light */
    g->att = 1;
    g->spot = 1;
    g->spot_margin = INFINITY;
    g->L_ok = false;
    if (!*usable)
        return;
    double d = 0;
    if (P[3] == 0) {
        memcpy(g->L, P, sizeof g->L);
        g->L_ok = unit(g->L);
    } else if (vx->V_ok) {
        /* The homogeneous difference, from V toward P. */
        for (int k = 0; k < 3; k++)
            g->L[k] = P[k] * vx->V[3] - vx->V[k] * P[3];
        g->L_ok = unit(g->L); /* [policy] d = 0: L undefined */
        if (vx->V[3] == 0) {
            d = INFINITY; /* a vertex at infinity */
        } else {
            double q[3];
            for (int k = 0; k < 3; k++)
                q[k] = P[k] / P[3] - vx->V[k] / vx->V[3];
            d = sqrt(dot3(q, q));
        }
    } else {
        d = NAN;
    }
    if (P[3] != 0) {
        const float *k = l->attenuation;
        if (!isfinite(k[0]) || !isfinite(k[1]) || !isfinite(k[2])) {
            g->att = NAN; /* [policy] the light's terms are 0 */
        } else {
            /* [policy] a zero coefficient contributes 0, even times Inf. */
            double den = k[0] + (k[1] != 0 ? k[1] * d : 0) + (k[2] != 0 ? k[2] * d * d : 0);
            g->att = den == 0 ? INFINITY : 1.0 / den;
        }
    }
    if (l->spot_cutoff != 180) {
        double sd[3] = {S[0], S[1], S[2]};
        if (!isfinite(l->spot_exponent) || !isfinite(l->spot_cutoff) || !unit(sd) || !g->L_ok) {
            g->spot = 0; /* [policy] zero/NaN direction, undefined L: outside the cone */
        } else {
            double c = -dot3(g->L, sd), cc = cos_degrees(l->spot_cutoff);
            g->spot_margin = fabs(c - cc);
            g->spot = c < cc ? 0 : pow(fmax(c, 0), l->spot_exponent); /* pow(0,0) = 1 */
        }
    }
}

static void light_face(const cf_state *s, int face, const vert *vx, const float col[4], double prim[4],
                       double sec[4], double *margin, unsigned *departs)
{
    face_mat m;
    material_of(s, face, col, &m);
    double sign = face ? -1 : 1, n[3] = {sign * vx->n[0], sign * vx->n[1], sign * vx->n[2]};
    double sum[3] = {0, 0, 0}, spec[3] = {0, 0, 0};
    double sum_lost[3] = {0, 0, 0}, spec_lost[3] = {0, 0, 0}; /* compensated sums (add_exact) */
    double big[3] = {0, 0, 0}, neg[3] = {0, 0, 0}; /* largest |term|, largest negative one */
    for (int c = 0; c < 3; c++) {
        add_exact(&sum[c], &sum_lost[c], term(1, m.e[c]));
        add_exact(&sum[c], &sum_lost[c], term(1, m.a[c] * fin(s->scene_ambient[c])));
    }
    bool cm_back = s->color_material && s->cm_face == GL_BACK && s->cm_mode != GL_EMISSION && s->two_side;
    if (cm_back)
        *departs |= CF_DEP_CM_BACK;
    for (int i = 0; i < CF_LIGHTS; i++) {
        const cf_light *l = &s->light[i];
        if (!l->on)
            continue;
        lightgeo g;
        bool usable;
        geometry(s, i, vx, &g, &usable);
        if (!usable)
            continue;
        double ndl = g.L_ok ? dot3(n, g.L) : 0;
        double diffuse = fmax(ndl, 0);
        double specular = 0;
        bool has_spec = false;
        for (int c = 0; c < 3; c++)
            has_spec = has_spec || (m.s[c] != 0 && fin(l->specular[c]) != 0);
        if (has_spec && g.L_ok)
            *margin = fmin(*margin, fabs(ndl));
        if (l->spot_cutoff != 180 && g.spot_margin < *margin)
            *margin = g.spot_margin;
        if (g.spot_margin == 0)
            *departs |= CF_DEP_SPOT_EQUALITY;
        if (ndl > 0 && vx->E_ok && isfinite(m.shin) && s->phong) {
            /* Phong's model (lighting.md, "Specular model"): the light
             * direction reflected about n, r = 2(n.L)n - L, against E. */
            double r[3];
            for (int k = 0; k < 3; k++)
                r[k] = 2 * ndl * n[k] - g.L[k];
            specular = pow(fmax(dot3(r, vx->E), 0), m.shin); /* pow(0,0) = 1 */
        } else if (ndl > 0 && vx->E_ok && isfinite(m.shin)) { /* f_i: diffuse squashes specular */
            double H[3] = {g.L[0] + vx->E[0], g.L[1] + vx->E[1], g.L[2] + vx->E[2]};
            if (unit(H)) { /* [policy] H = 0: specular 0 */
                double ndh = dot3(n, H);
                specular = pow(fmax(ndh, 0), m.shin);
                /* A non-unit normal raised to a high shininess: beyond
                 * float, llvmpipe turns Inf x 0 into 1. */
                if (specular > 3.4e38)
                    *departs |= CF_DEP_INF_TIMES_ZERO;
                /* llvmpipe: 0^0 is 0 when the faces' shininesses differ. */
                if (m.shin == 0 && ndh <= 0 && has_spec && s->two_side &&
                    s->material[1 - face].shininess != 0)
                    *departs |= CF_DEP_POW00;
            }
        }
        /* Mesa: with shininess 0, a light that needs its attenuation
         * stage (attenuation coefficients not 1,0,0 on a positional light,
         * or any spot cone) gets (n.L)^(n.L) as its specular factor. */
        const float *k = l->attenuation;
        bool attenuated = s->light[i].position[3] != 0 && (k[0] != 1 || k[1] != 0 || k[2] != 0);
        if (m.shin == 0 && (attenuated || l->spot_cutoff != 180) && has_spec && ndl > 0 && g.spot != 0)
            *departs |= CF_DEP_SHININESS0_ATTEN;
        for (int c = 0; c < 3; c++) {
            double t[3] = {term(g.att, g.spot * (m.a[c] * fin(l->ambient[c]))),
                           term(g.att, g.spot * diffuse * (m.d[c] * fin(l->diffuse[c]))),
                           term(g.att, g.spot * specular * (m.s[c] * fin(l->specular[c])))};
            add_exact(&sum[c], &sum_lost[c], t[0]);
            add_exact(&sum[c], &sum_lost[c], t[1]);
            add_exact(&spec[c], &spec_lost[c], t[2]);
            for (int k = 0; k < 3; k++) {
                big[c] = fmax(big[c], fabs(t[k]));
                neg[c] = fmax(neg[c], -t[k]);
            }
        }
    }
    /* Terms beyond float's useful range that cancel against each other
     * (non-unit normals raised to a high shininess, negative colours):
     * float arithmetic cannot tell the sign of the sum.  Ill-conditioned. */
    for (int c = 0; c < 3; c++)
        if (big[c] > 1e6 && neg[c] > 0)
            *margin = 0;
    for (int c = 0; c < 3; c++) {
        if (isfinite(sum[c]))
            sum[c] += sum_lost[c];
        if (isfinite(spec[c]))
            spec[c] += spec_lost[c];
        if (s->separate_specular) {
            prim[c] = clamp01(sum[c]);
            sec[c] = clamp01(spec[c]);
        } else {
            prim[c] = clamp01(sum[c] + spec[c]);
            sec[c] = 0;
        }
    }
    prim[3] = clamp01(m.d[3]);
    sec[3] = 0;
}

void cf_truth_eval(const cf_state *s, const float pos[4], const float nrm[3], const float col[4], cf_truth *out)
{
    memset(out, 0, sizeof *out);
    vert vx;
    vx.V_ok = true;
    for (int r = 0; r < 4; r++) {
        vx.V[r] = (double)s->mv[r] * pos[0] + (double)s->mv[4 + r] * pos[1] + (double)s->mv[8 + r] * pos[2] +
                  (double)s->mv[12 + r] * pos[3];
        vx.V_ok = vx.V_ok && isfinite(vx.V[r]); /* [policy] else every V-dependent term is 0 */
    }
    if (vx.V[3] < 0)
        for (int r = 0; r < 4; r++)
            vx.V[r] = -vx.V[r];
    eye_normal(s, nrm, vx.n);
    vx.E[0] = vx.E[1] = 0;
    vx.E[2] = 1;
    vx.E_ok = true;
    if (s->local_viewer) {
        if (!vx.V_ok) {
            vx.E_ok = false;
        } else if (!(vx.V[0] == 0 && vx.V[1] == 0 && vx.V[2] == 0)) { /* [policy] at the eye: (0,0,1) */
            for (int k = 0; k < 3; k++)
                vx.E[k] = -vx.V[k];
            vx.E_ok = unit(vx.E);
        }
    }
    out->margin[0] = out->margin[1] = INFINITY;
    light_face(s, 0, &vx, col, out->front, out->front_sec, &out->margin[0], &out->departs[0]);
    if (s->two_side)
        light_face(s, 1, &vx, col, out->back, out->back_sec, &out->margin[1], &out->departs[1]);
    out->departs[0] &= ~(unsigned)CF_DEP_CM_BACK; /* the back-only colour material spoils the back only */
}
