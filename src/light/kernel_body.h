/* The lighting kernel, written once for every instruction set and precision.
 *
 * kernel_isa.c includes this file three times per instruction set (float,
 * fast, double), with simd.h giving the vector width.  The includer defines
 *   REAL       float or double
 *   REAL_DOUBLE 0 or 1
 *   PREC_FAST  1 for LGL_PRECISION_FAST (lower-degree log2/exp2 in the fast path)
 *   KN(x)      the name x suffixed with the instruction set and precision
 *
 * Structure.  Vertices go through in blocks of BLOCK, structure of arrays,
 * a vector of VN lanes at a time.  Two paths compute the same equation:
 *
 * - The fast path does only what the plan needs: one specialised light
 *   kernel per light (fast_light, instantiated for each LGL_VARIANT_*:
 *   directional or positional, attenuated or not, cone or not, specular or
 *   not; shininess 0 and spot exponent 0 skip their pow), products, scene
 *   colour and constant half vectors from the plan, and no per-term clamp.
 *   It is *checked*: it holds only for ordinary vertices and plans (plan.c
 *   plan_fast_path: bounded attenuation, coefficients far below BIG; per
 *   vertex: finite eye position with w > 0 and |V| <= 2^60, eye normal of
 *   length^2 <= 1 + 2^-8, colours within +-4, light not at the vertex,
 *   H != 0, vertex not at the eye), and every lane where a check fails is
 *   recomputed by the general path.
 *
 * - The general path is the equation with every shortcut off: per-vertex
 *   attenuation from k0, k1, k2, the cone whenever there is one, pow always,
 *   per-vertex half vectors, every term through light_term (NaN -> 0,
 *   +-Inf -> +-BIG), directions normalized after dividing by their largest
 *   component, att x spot x (n.H)^s as one exp2 of summed logarithms (no
 *   partial product leaves the range), compensated sums.  It holds the extremes rows of lighting.md and is what the
 *   specialisations are tested against (lgl_light_batch_isa, general).
 *
 * The result of a lane never depends on its neighbours (the general path
 * is blended in lane by lane), so every vector width gives the same bits.
 */

#define VN ((int)(LGL_VBYTES / sizeof(REAL)))
#define BLOCK 128
#define NV (BLOCK / VN)
#define C(x) ((REAL)(x))
#define BIG_R ((REAL)LGL_LIGHT_BIG)

#if REAL_DOUBLE
#define V vd
#define VI vdi
#define VU vdu
#define v_sel vd_sel
#define v_sqrt vd_sqrt
#define v_max vd_max
#define v_min vd_min
#define vi_all vdi_all
#define vi_any vdi_any
#define REAL_MAX 1.7976931348623157e308
#define ABS_MASK ((int64_t)0x7fffffffffffffffLL)
#define PR struct lgl_plan_real_d
#define PLT struct lgl_plan_light_d
#define PFT struct lgl_plan_face_d
#define PLAN_REAL(p) (&(p)->d)
#else
#define V vf
#define VI vfi
#define VU vfu
#define v_sel vf_sel
#define v_sqrt vf_sqrt
#define v_max vf_max
#define v_min vf_min
#define vi_all vfi_all
#define vi_any vfi_any
#define REAL_MAX 3.4028234663852886e38f
#define ABS_MASK ((int32_t)0x7fffffff)
#define PR struct lgl_plan_real_f
#define PLT struct lgl_plan_light_f
#define PFT struct lgl_plan_face_f
#define PLAN_REAL(p) (&(p)->f)
#endif

#define VS(x) ((V){} + C(x)) /* a scalar in every lane */

/* Fast-path validity bounds (see the header comment). */
#define TINY2 C(7.888609052210118e-31)  /* 2^-100 */
#define HUGE2 C(1.2676506002282294e30)  /* 2^100 */
#define V_BOUND C(1.152921504606847e18) /* 2^60 */
#define W_MIN C(9.313225746154785e-10)  /* 2^-30 */
#define DEN_MAX C(1.152921504606847e18) /* 2^60: att >= 2^-60, not 0, for far lights */
#define N2_MAX C(1.00390625)            /* 1 + 2^-8 */
#define COLOUR_BOUND C(4)               /* plan.c FAST_COLOUR_BOUND */

struct KN(block) {
    int nv;  /* vectors in use */
    int nvp; /* nv rounded up to whole groups of PW (the pow stages) */
    /* the inputs, object coordinates, padded to whole vectors */
    V px[NV], py[NV], pz[NV], pw[NV], qx[NV], qy[NV], qz[NV];
    V col[4][NV]; /* current colour (colour material only), sanitised */
    /* fast path: eye position scaled to w = 1, eye normal, E */
    V vx[NV], vy[NV], vz[NV];
    V nx[NV], ny[NV], nz[NV];
    V ex[NV], ey[NV], ez[NV];
    VI vok[NV]; /* the vertex checks */
    V lo[NV];   /* smallest |D|^2 and |H|^2 over the lights */
    /* the sums, [face][rgb] */
    V sum[2][3][NV], spec[2][3][NV];
    /* one light's intermediate results, between the stages of fast_light */
    V tlx[NV], tly[NV], tlz[NV], ta[NV], tndl[NV], tq[2][NV];
};

/* ---- scalar-in-vector helpers -------------------------------------------- */

LGL_INLINE V KN(vabs)(V x) { return (V)((VI)x & ABS_MASK); }

LGL_INLINE VI KN(finite)(V x) { return KN(vabs)(x) <= C(REAL_MAX); } /* false for NaN, +-Inf */

LGL_INLINE V KN(max3)(V a, V b, V c) { return v_max(v_max(a, b), c); }

LGL_INLINE V KN(clamp01)(V x) { return v_sel(x > C(0), v_sel(x < C(1), x, VS(1)), VS(0)); } /* NaN -> 0 */

/* The reference's light_term: att x r, NaN -> 0, +-Inf -> +-BIG. */
LGL_INLINE V KN(light_term)(V att, V r)
{
    V t = att * r;
    t = v_sel(t == t, t, VS(0));
    t = v_sel(t > -BIG_R, t, VS(-BIG_R));
    return v_sel(t < BIG_R, t, VS(BIG_R));
}

/* Normalize in place, dividing by the largest component first (1e30 and
 * 1e-30 survive).  Returns the "defined" mask; an undefined vector (zero,
 * NaN, Inf) becomes 0.  *m_out: the largest |component|, *len_out: the
 * length after dividing by it (1 when undefined). */
LGL_INLINE VI KN(normalize3)(V *x, V *y, V *z, V *m_out, V *len_out)
{
    V m = KN(max3)(KN(vabs)(*x), KN(vabs)(*y), KN(vabs)(*z));
    V ms = v_sel(m > C(0), m, VS(1));
    V sx = *x / ms, sy = *y / ms, sz = *z / ms;
    V len2 = sx * sx + sy * sy + sz * sz;
    VI ok = len2 >= C(1); /* the largest component is exactly +-1 now */
    V len = v_sqrt(v_sel(ok, len2, VS(1)));
    V inv = C(1) / len;
    *x = v_sel(ok, sx * inv, VS(0));
    *y = v_sel(ok, sy * inv, VS(0));
    *z = v_sel(ok, sz * inv, VS(0));
    *m_out = m;
    *len_out = len;
    return ok;
}

/* ---- log2, exp2, pow ------------------------------------------------------
 * pow(x, e) = exp2(e log2 x), x >= 0.  log2 x = k + log2(1 + t) with
 * 1 + t in [sqrt(1/2), sqrt(2)) and log2(1 + t) = t Q(t): Q is a Chebyshev
 * interpolant (src/light/fit_poly.py), so the relative error of log2 is
 * that of Q, also near x = 1.  exp2 y = 2^n 2^f, f in [-1/2, 1/2].
 *
 * The error of pow in absolute terms (x <= 1, which is all the fast path
 * sees): with log2 relative error dl and exp2 relative error de,
 * |pow' - pow| <= 2^y (|y| dl ln 2 + de) <= dl / e + de, because
 * |y| 2^y ln 2 <= 1/e for y <= 0 -- whatever the exponent, 128 included.
 *   float: Q degree 7 (dl 1.9e-7), exp2 degree 5 (de 1.0e-7): ~2e-7 plus
 *          float rounding, about powf's accuracy.
 *   fast:  Q degree 4 (dl 5.6e-5), exp2 degree 4 (de 3.5e-6): <= 2.5e-5.
 *   double: log through atanh (series to s^23), exp2 Taylor to degree 13:
 *          ~1e-16. */

/* Each function works on PW vectors at once, statement by statement
 * (the k loops unroll), so that PW independent chains are interleaved in
 * the instruction stream: a pow is ~40 dependent operations, and one chain
 * alone would leave most of the pipelines idle. */
#define PW 2
#define EACH _Pragma("GCC unroll 8") for (int k = 0; k < PW; k++)
#define UNROLLED _Pragma("GCC unroll 16")

#if REAL_DOUBLE

LGL_INLINE void KN(log2)(const V x[PW], V r[PW])
{
    V m[PW], ef[PW], s[PW], s2[PW], q[PW];
    EACH {
        VI sub = x[k] < C(2.2250738585072014e-308);
        V xs = v_sel(sub, x[k] * C(18014398509481984.0), x[k]); /* 2^54 */
        VI bits = (VI)xs;
        VI e = (VI)(((VU)bits >> 52) & 0x7ff) - 1023 - (sub & 54);
        m[k] = (V)((bits & 0x000fffffffffffffLL) | 0x3ff0000000000000LL);
        VI big = m[k] > C(1.4142135623730951);
        m[k] = v_sel(big, m[k] * C(0.5), m[k]);
        e = e - big;
        /* e to double without a 64-bit conversion instruction (SSE2,
         * AVX2): 2^52 + (e + 2048) has e + 2048 as its low mantissa bits. */
        ef[k] = (V)((e + 2048) + (VI)VS(4503599627370496.0)) - C(4503599627370496.0 + 2048.0);
    }
    EACH s[k] = (m[k] - C(1)) / (m[k] + C(1));
    EACH s2[k] = s[k] * s[k];
    EACH q[k] = VS(1.0 / 23);
    UNROLLED for (int i = 21; i >= 1; i -= 2)
        EACH q[k] = q[k] * s2[k] + C(1.0 / i);
    EACH {
        V y = ef[k] + (C(2) * s[k]) * q[k] * C(1.4426950408889634); /* ln -> log2 */
        y = v_sel(x[k] == C(0), VS(-INFINITY), y);
        y = v_sel(x[k] > C(REAL_MAX), x[k], y);
        r[k] = v_sel(x[k] != x[k], x[k], y);
    }
}

LGL_INLINE void KN(exp2)(const V y[PW], V out[PW])
{
    static const double c[14] = {
        /* ln(2)^k / k! */
        1.0, 0.6931471805599453, 0.24022650695910072, 0.05550410866482158,
        0.009618129107628477, 0.0013333558146428443, 0.0001540353039338161,
        1.5252733804059841e-05, 1.321548679014431e-06, 1.01780860092397e-07,
        7.054911620801123e-09, 4.4455382718708116e-10, 2.5678435993488206e-11,
        1.3691488853904128e-12,
    };
    V f[PW], p[PW];
    VI n[PW];
    EACH {
        V yc = v_min(v_max(y[k], VS(-1100)), VS(1024));
        V shifted = yc + C(6755399441055744.0); /* 1.5 x 2^52: rounds to an integer */
        V r = shifted - C(6755399441055744.0);
        n[k] = (VI)shifted - (VI)VS(6755399441055744.0);
        f[k] = yc - r;
        p[k] = VS(c[13]);
    }
    UNROLLED for (int i = 12; i >= 0; i--)
        EACH p[k] = p[k] * f[k] + C(c[i]);
    EACH {
        VI n1 = (VI)((VU)(n[k] + 2048) >> 1) - 1024;
        VI n2 = n[k] - n1;
        V s1 = (V)((n1 + 1023) << 52), s2 = (V)((n2 + 1023) << 52);
        out[k] = v_sel(y[k] != y[k], y[k], (p[k] * s1) * s2);
    }
}

/* One vector (the general path). */
LGL_INLINE V KN(log2_general)(V x)
{
    V in[PW] = {x}, out[PW];
    KN(log2)(in, out);
    return out[0];
}
LGL_INLINE V KN(exp2_general)(V y)
{
    V in[PW] = {y}, out[PW];
    KN(exp2)(in, out);
    return out[0];
}

#else /* float */

/* The float precision's polynomials; the fast precision's fast path has
 * its own of lower degree, its general path uses these. */
static const float KN(log2_q_full)[] = {-0.14275973432823494f, 0.23265257880774415f, -0.24927182207952067f,
                                         0.28728888237577427f, -0.3602251824607826f, 0.48091670800016945f,
                                         -0.7213529313629773f, 1.4426949948930465f};
static const float KN(exp2_p_full)[] = {0.0013390863364616103f, 0.009676031918324871f, 0.05550357114219194f,
                                         0.24022107485308267f, 0.6931471880262287f, 1.0000000754548972f};
#if PREC_FAST
static const float KN(log2_q_fast)[] = {0.2502878469610105f, -0.3896752237917979f, 0.48573784244262197f,
                                    -0.7206292158599132f, 1.4426404642832154f};
static const float KN(exp2_p_fast)[] = {0.009666368515388303f, 0.05592197584225635f, 0.24022349038020302f,
                                    0.693121045203427f, 1.0f};
#define LOG2_Q log2_q_fast
#define EXP2_P exp2_p_fast
#else
#define LOG2_Q log2_q_full
#define EXP2_P exp2_p_full
#endif
#define TERMS(table) ((int)(sizeof KN(table) / sizeof KN(table)[0]))

/* log2 with the polynomial Q = q[0..nq) (highest degree first). */
LGL_INLINE void KN(log2_poly)(const V x[PW], V r[PW], const float *poly, int nq)
{
    V t[PW], q[PW], ef[PW];
    EACH {
        VI sub = x[k] < C(1.17549435e-38f);
        V xs = v_sel(sub, x[k] * C(16777216.0f), x[k]); /* 2^24 */
        VI bits = (VI)xs;
        VI e = (VI)(((VU)bits >> 23) & 0xff) - 127 - (sub & 24);
        V m = (V)((bits & 0x007fffff) | 0x3f800000);
        VI big = m > C(1.41421356f);
        m = v_sel(big, m * C(0.5f), m);
        e = e - big;
        t[k] = m - C(1);
        ef[k] = __builtin_convertvector(e, V);
        q[k] = VS(poly[0]);
    }
    UNROLLED for (int i = 1; i < nq; i++)
        EACH q[k] = q[k] * t[k] + C(poly[i]);
    EACH {
        V y = ef[k] + t[k] * q[k];
        y = v_sel(x[k] == C(0), VS(-INFINITY), y);
        y = v_sel(x[k] > C(REAL_MAX), x[k], y);
        r[k] = v_sel(x[k] != x[k], x[k], y);
    }
}

/* exp2 with the polynomial p[0..np) (highest degree first). */
LGL_INLINE void KN(exp2_poly)(const V y[PW], V out[PW], const float *poly, int np)
{
    V f[PW], p[PW];
    VI n[PW];
    EACH {
        V yc = v_min(v_max(y[k], VS(-160)), VS(128));
        V r = (yc + C(12582912.0f)) - C(12582912.0f); /* 1.5 x 2^23: round to an integer */
        f[k] = yc - r;
        n[k] = __builtin_convertvector(r, VI);
        p[k] = VS(poly[0]);
    }
    UNROLLED for (int i = 1; i < np; i++)
        EACH p[k] = p[k] * f[k] + C(poly[i]);
    EACH {
        VI n1 = n[k] >> 1, n2 = n[k] - n1; /* each in [-80, 64]: 2^n1, 2^n2 are normal */
        V s1 = (V)((n1 + 127) << 23), s2 = (V)((n2 + 127) << 23);
        out[k] = v_sel(y[k] != y[k], y[k], (p[k] * s1) * s2);
    }
}

/* The precision's own: the fast path's pow. */
LGL_INLINE void KN(log2)(const V x[PW], V r[PW]) { KN(log2_poly)(x, r, KN(LOG2_Q), TERMS(LOG2_Q)); }
LGL_INLINE void KN(exp2)(const V y[PW], V r[PW]) { KN(exp2_poly)(y, r, KN(EXP2_P), TERMS(EXP2_P)); }

/* One vector, with the float precision's polynomials (the general path). */
LGL_INLINE V KN(log2_general)(V x)
{
    V in[PW] = {x}, out[PW];
    KN(log2_poly)(in, out, KN(log2_q_full), TERMS(log2_q_full));
    return out[0];
}
LGL_INLINE V KN(exp2_general)(V y)
{
    V in[PW] = {y}, out[PW];
    KN(exp2_poly)(in, out, KN(exp2_p_full), TERMS(exp2_p_full));
    return out[0];
}

#undef LOG2_Q
#undef EXP2_P
#undef TERMS
#endif /* float */

/* max(x,0)^e for x >= 0 (or NaN, +Inf), PW vectors at once; e == 0 gives
 * 1, also for x = 0 (IEEE pow).  e is uniform across the lanes. */
LGL_INLINE void KN(pow_log_exp)(const V x[PW], REAL e, V r[PW])
{
    if (e == C(0)) {
        EACH r[k] = VS(1);
        return;
    }
    V y[PW];
    KN(log2)(x, y);
    EACH y[k] = C(e) * y[k];
    KN(exp2)(y, r);
}

/* The fast path's pow: an integer exponent (shininess 40, spot exponent 6:
 * what scenes mostly use) by binary powering -- at most 7 squarings and 7
 * multiplications instead of ~50 operations of log and exp.  Its relative
 * error grows with the exponent, (2 e - 1) x 2^-24 at most: 7.6e-6 of a
 * result <= 1 for e = 128, the absolute error that matters.  Other
 * exponents go through log and exp. */
LGL_INLINE void KN(pow_n)(const V x[PW], REAL e, V r[PW])
{
    /* The range first: converting an exponent outside int's range (the
     * light core takes any double from its caller) is undefined. */
    if (!(e >= C(1) && e <= C(128)) || (REAL)(int)e != e) {
        KN(pow_log_exp)(x, e, r);
        return;
    }
    int n = (int)e;
    V base[PW], acc[PW];
    EACH base[k] = x[k], acc[k] = VS(1);
    for (;;) {
        if (n & 1)
            EACH acc[k] = acc[k] * base[k];
        n >>= 1;
        if (!n)
            break;
        EACH base[k] = base[k] * base[k];
    }
    EACH r[k] = acc[k];
}

/* IEEE square root and division in every precision.  The fast precision
 * used the hardware estimates (rsqrt14/rcp14, 12-bit rsqrt/rcp) with one
 * Newton step; on the AVX-512 machine this was measured on (Zen 5, 8-light
 * kernel) that was slower than vsqrtps and vdivps, and a bare estimate is
 * too coarse once a pow of exponent up to 128 amplifies it. */
LGL_INLINE V KN(rsqrt)(V x) { return C(1) / v_sqrt(x); }
LGL_INLINE V KN(rcp)(V x) { return C(1) / x; }

/* ---- loading and storing a block ------------------------------------------ */

/* src[start .. start+n) into dst, then pad up to padded; whole vectors
 * of floats at a time (memcpy: the batch arrays have no alignment). */
static void KN(load_component)(REAL *dst, const float *src, size_t start, int n, int padded, REAL pad)
{
    /* The pad first, in whole vectors from the one holding value n on;
     * the values then overwrite its lanes below n. */
    for (int j = n / VN * VN; j < padded; j += VN)
        *(V *)&dst[j] = VS(pad);
    if (!src)
        return;
#if REAL_DOUBLE
    typedef float vhalf __attribute__((vector_size(LGL_VBYTES / 2)));
    int i = 0;
    for (; i + VN <= n; i += VN) {
        vhalf h;
        memcpy(&h, src + start + (size_t)i, sizeof h);
        *(V *)&dst[i] = __builtin_convertvector(h, V);
    }
    for (; i < n; i++)
        dst[i] = (REAL)src[start + (size_t)i];
#else
    memcpy(dst, src + start, (size_t)n * sizeof *dst);
#endif
}

/* The first ncomp components of n packed structures of `stride` floats
 * (3 or 4) into dst[0..ncomp), padded like load_component: the gather's
 * transpose done into the block.  Four structures at a time, a 4 x 4
 * transpose of 16-byte loads; with stride 3 the fourth load reads one
 * float past its structure, so the last four go one by one. */
LGL_INLINE void KN(load_packed)(REAL *const dst[], int ncomp, const float *src, int stride, int n, int padded,
                                const REAL pad[])
{
    UNROLLED for (int k = 0; k < ncomp; k++)
        for (int j = n / VN * VN; j < padded; j += VN)
            *(V *)&dst[k][j] = VS(pad[k]);
    int i = 0;
#if !REAL_DOUBLE
    typedef float v4 __attribute__((vector_size(16)));
    typedef int32_t v4i __attribute__((vector_size(16)));
    int whole = stride == 4 ? n : n - 1;
    size_t st = (size_t)stride;
    for (; i + 4 <= whole; i += 4) {
        const float *e = src + (size_t)i * st;
        v4 r0, r1, r2, r3;
        memcpy(&r0, e, sizeof r0);
        memcpy(&r1, e + st, sizeof r1);
        memcpy(&r2, e + 2 * st, sizeof r2);
        memcpy(&r3, e + 3 * st, sizeof r3);
        v4 t0 = __builtin_shuffle(r0, r1, (v4i){0, 4, 1, 5}), t1 = __builtin_shuffle(r2, r3, (v4i){0, 4, 1, 5});
        v4 t2 = __builtin_shuffle(r0, r1, (v4i){2, 6, 3, 7}), t3 = __builtin_shuffle(r2, r3, (v4i){2, 6, 3, 7});
        *(v4 *)&dst[0][i] = __builtin_shuffle(t0, t1, (v4i){0, 1, 4, 5});
        *(v4 *)&dst[1][i] = __builtin_shuffle(t0, t1, (v4i){2, 3, 6, 7});
        *(v4 *)&dst[2][i] = __builtin_shuffle(t2, t3, (v4i){0, 1, 4, 5});
        if (ncomp == 4)
            *(v4 *)&dst[3][i] = __builtin_shuffle(t2, t3, (v4i){2, 3, 6, 7});
    }
#endif
    for (; i < n; i++)
        UNROLLED for (int k = 0; k < ncomp; k++)
            dst[k][i] = (REAL)src[(size_t)i * (size_t)stride + (size_t)k];
}

static void KN(load_block)(const lgl_vertex_batch *in, size_t start, int n, bool colours, struct KN(block) *b)
{
    /* The per-vertex stages run over nv vectors; the pow stages take PW
     * at a time, over nvp (a batch of 36 is 5 vectors of 8, not 6). */
    b->nv = (n + VN - 1) / VN;
    b->nvp = (b->nv + PW - 1) / PW * PW;
    int padded = b->nvp * VN;
    /* The padding is an ordinary vertex, so the fast path accepts it. */
    static const REAL pos_pad[4] = {C(0), C(0), C(0), C(1)}, nrm_pad[3] = {C(0), C(0), C(1)};
    if (in->xyz) {
        REAL *const dst[4] = {(REAL *)b->px, (REAL *)b->py, (REAL *)b->pz, (REAL *)b->pw};
        const float *xyz = in->xyz + start * (size_t)in->xyz_stride;
        if (in->xyz_stride == 4) {
            KN(load_packed)(dst, 4, xyz, 4, n, padded, pos_pad);
        } else {
            KN(load_packed)(dst, 3, xyz, 3, n, padded, pos_pad);
            KN(load_component)((REAL *)b->pw, NULL, start, 0, padded, C(1));
        }
    } else {
        KN(load_component)((REAL *)b->px, in->x, start, n, padded, C(0));
        KN(load_component)((REAL *)b->py, in->y, start, n, padded, C(0));
        KN(load_component)((REAL *)b->pz, in->z, start, n, padded, C(0));
        KN(load_component)((REAL *)b->pw, in->w, start, in->w ? n : 0, padded, C(1));
    }
    if (in->nxyz) {
        REAL *const dst[3] = {(REAL *)b->qx, (REAL *)b->qy, (REAL *)b->qz};
        KN(load_packed)(dst, 3, in->nxyz + start * (size_t)in->nxyz_stride, in->nxyz_stride, n, padded, nrm_pad);
    } else {
        KN(load_component)((REAL *)b->qx, in->nx, start, n, padded, C(0));
        KN(load_component)((REAL *)b->qy, in->ny, start, n, padded, C(0));
        KN(load_component)((REAL *)b->qz, in->nz, start, n, padded, C(1));
    }
    if (!colours)
        return;
    const float *src[4] = {in->r, in->g, in->b, in->a};
    for (int c = 0; c < 4; c++) {
        /* NULL: GL's initial colour (1,1,1,1) */
        KN(load_component)((REAL *)b->col[c], src[c], start, src[c] ? n : 0, padded, C(1));
        for (int j = 0; j < b->nv; j++)
            b->col[c][j] = v_sel(KN(finite)(b->col[c][j]), b->col[c][j], VS(0));
    }
}

/* Four channels of n values into RGBA, 4 floats per vertex: 4 x 4
 * transposes of 16-byte vectors.  The channels are the 64-byte aligned
 * arrays of store_face; out has no alignment (memcpy). */
static void KN(interleave)(const REAL *r, const REAL *g, const REAL *b, const REAL *a, int n, float *out)
{
    typedef float v4 __attribute__((vector_size(16)));
    typedef int32_t v4i __attribute__((vector_size(16)));
    int i = 0;
#if !REAL_DOUBLE && (LGL_VBYTES == 32 || LGL_VBYTES == 64)
    /* VN vertices at a time in full-width registers: two rounds of
     * two-source permutes (r,g pairs and b,a pairs, then the quadruples). */
#if LGL_VBYTES == 64
    const VI pair_lo = {0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23};
    const VI quad_lo = {0, 1, 16, 17, 2, 3, 18, 19, 4, 5, 20, 21, 6, 7, 22, 23};
#else
    const VI pair_lo = {0, 8, 1, 9, 2, 10, 3, 11};
    const VI quad_lo = {0, 1, 8, 9, 2, 3, 10, 11};
#endif
    const VI pair_hi = pair_lo + VN / 2, quad_hi = quad_lo + VN / 2;
    for (; i + VN <= n; i += VN) {
        V R = *(const V *)&r[i], G = *(const V *)&g[i], B = *(const V *)&b[i], A = *(const V *)&a[i];
        V rg_lo = __builtin_shuffle(R, G, pair_lo), rg_hi = __builtin_shuffle(R, G, pair_hi);
        V ba_lo = __builtin_shuffle(B, A, pair_lo), ba_hi = __builtin_shuffle(B, A, pair_hi);
        V o[4] = {__builtin_shuffle(rg_lo, ba_lo, quad_lo), __builtin_shuffle(rg_lo, ba_lo, quad_hi),
                  __builtin_shuffle(rg_hi, ba_hi, quad_lo), __builtin_shuffle(rg_hi, ba_hi, quad_hi)};
        memcpy(out + 4 * i, o, sizeof o);
    }
#endif
    for (; i + 4 <= n; i += 4) {
#if REAL_DOUBLE
        typedef double v4d __attribute__((vector_size(32)));
        v4 R = __builtin_convertvector(*(const v4d *)&r[i], v4), G = __builtin_convertvector(*(const v4d *)&g[i], v4);
        v4 B = __builtin_convertvector(*(const v4d *)&b[i], v4), A = __builtin_convertvector(*(const v4d *)&a[i], v4);
#else
        v4 R = *(const v4 *)&r[i], G = *(const v4 *)&g[i], B = *(const v4 *)&b[i], A = *(const v4 *)&a[i];
#endif
        v4 rg_lo = __builtin_shuffle(R, G, (v4i){0, 4, 1, 5}), rg_hi = __builtin_shuffle(R, G, (v4i){2, 6, 3, 7});
        v4 ba_lo = __builtin_shuffle(B, A, (v4i){0, 4, 1, 5}), ba_hi = __builtin_shuffle(B, A, (v4i){2, 6, 3, 7});
        v4 o[4] = {
            __builtin_shuffle(rg_lo, ba_lo, (v4i){0, 1, 4, 5}), __builtin_shuffle(rg_lo, ba_lo, (v4i){2, 3, 6, 7}),
            __builtin_shuffle(rg_hi, ba_hi, (v4i){0, 1, 4, 5}), __builtin_shuffle(rg_hi, ba_hi, (v4i){2, 3, 6, 7}),
        };
        for (int q = 0; q < 4; q++)
            memcpy(out + 4 * (i + q), &o[q], sizeof o[q]);
    }
    for (; i < n; i++) {
        out[4 * i] = (float)r[i];
        out[4 * i + 1] = (float)g[i];
        out[4 * i + 2] = (float)b[i];
        out[4 * i + 3] = (float)a[i];
    }
}

/* The clamped outputs of one face, AoS. */
static void KN(store_face)(const struct lgl_plan_private *pp, int face, const struct KN(block) *b, int n,
                           float *primary, float *secondary)
{
    const PFT *f = &PLAN_REAL(pp)->face[face];
    bool separate = pp->bits & LGL_PLAN_SEPARATE_SPECULAR;
    _Alignas(64) REAL p[4][BLOCK], s[3][BLOCK];
    for (int j = 0; j < b->nv; j++) {
        for (int c = 0; c < 3; c++) {
            V sum = b->sum[face][c][j], spec = b->spec[face][c][j];
            *(V *)&p[c][j * VN] = KN(clamp01)(separate ? sum : sum + spec);
            *(V *)&s[c][j * VN] = KN(clamp01)(spec);
        }
        *(V *)&p[3][j * VN] = (f->cm & LGL_CMP_DIFFUSE) ? KN(clamp01)(b->col[3][j]) : VS(f->alpha);
    }
    KN(interleave)(p[0], p[1], p[2], p[3], n, primary);
    if (separate && secondary) {
        for (int j = 0; j < b->nv; j++)
            *(V *)&p[3][j * VN] = VS(0);
        KN(interleave)(s[0], s[1], s[2], p[3], n, secondary);
    }
}

/* ---- the general path: one vector, every light, nothing skipped ---------- */

/* One face's sums, each with the carry of its compensated summation. */
struct KN(gface) {
    V sum[3], spec[3];
    V sum_carry[3], spec_carry[3];
};

/* *sum += t, the rounding error kept in *carry (Neumaier): a finite term
 * beside two huge ones that cancel (light colours 3e38 and -3e38, each
 * term clamped to +-BIG) survives. */
LGL_INLINE void KN(accumulate)(V *sum, V *carry, V t)
{
    V s = *sum + t;
    *carry += v_sel(KN(vabs)(*sum) >= KN(vabs)(t), (*sum - s) + t, (t - s) + *sum);
    *sum = s;
}

static void KN(general_face_begin)(const PR *p, const PFT *f, const V col[4], struct KN(gface) *g)
{
    for (int c = 0; c < 3; c++) {
        g->spec[c] = g->spec_carry[c] = g->sum_carry[c] = VS(0);
        V e = (f->cm & LGL_CMP_EMISSION) ? KN(light_term)(VS(1), col[c]) : VS(f->emission[c]);
        V a = (f->cm & LGL_CMP_AMBIENT) ? KN(light_term)(VS(1), col[c] * C(p->scene_ambient[c]))
                                        : VS(f->scene[c]);
        g->sum[c] = e;
        KN(accumulate)(&g->sum[c], &g->sum_carry[c], a);
    }
}

/* The light's coefficient of term for face f: the plan's product, or the
 * current colour times the light colour where colour material replaces
 * the material parameter. */
LGL_INLINE V KN(coefficient)(const PLT *pl, const PFT *f, int face, int term, unsigned cm_bit, const V col[4],
                             int c)
{
    return (f->cm & cm_bit) ? col[c] * C(pl->colour[term][c]) : VS(pl->product[face][term][c]);
}

/* The general path's Phong factor, log2 max(r.E, 0) (the reference's
 * reflection_log2): where 2(n.L)(n.E) leaves the range (a long normal
 * without GL_NORMALIZE), its logarithm is summed from the factors'. */
LGL_INLINE V KN(reflection_log2)(V nx, V ny, V nz, V lx, V ly, V lz, V ex, V ey, V ez, V ndl)
{
    V nde = nx * ex + ny * ey + nz * ez, lde = lx * ex + ly * ey + lz * ez;
    V product = C(2) * ndl * nde;
    VI big = ~KN(finite)(product);
    V r = KN(log2_general)(v_max(product - lde, VS(0)));
    if (vi_any(big)) {
        V sum = C(1) + KN(log2_general)(v_max(ndl, VS(0))) + KN(log2_general)(v_max(nde, VS(0)));
        r = v_sel(big, v_sel(nde > C(0), sum, VS(-INFINITY)), r);
    }
    return r;
}

static void KN(general_vector)(const struct lgl_plan_private *pp, const struct KN(block) *b, int j,
                               struct KN(gface) g[2])
{
    const PR *p = PLAN_REAL(pp);
    const REAL *m = p->modelview, *N = p->normal_matrix;
    int faces = (pp->bits & LGL_PLAN_TWO_SIDE) ? 2 : 1;
    const V col[4] = {b->col[0][j], b->col[1][j], b->col[2][j], b->col[3][j]};
    bool phong = pp->bits & LGL_PLAN_PHONG;

    /* V = modelview x p; undefined (NaN) when not finite; w >= 0 */
    V x = b->px[j], y = b->py[j], z = b->pz[j], w = b->pw[j];
    V X = C(m[0]) * x + C(m[4]) * y + C(m[8]) * z + C(m[12]) * w;
    V Y = C(m[1]) * x + C(m[5]) * y + C(m[9]) * z + C(m[13]) * w;
    V Z = C(m[2]) * x + C(m[6]) * y + C(m[10]) * z + C(m[14]) * w;
    V W = C(m[3]) * x + C(m[7]) * y + C(m[11]) * z + C(m[15]) * w;
    VI vdef = KN(finite)(X) & KN(finite)(Y) & KN(finite)(Z) & KN(finite)(W);
    V sgn = v_sel(W < C(0), VS(-1), VS(1));
    V vx = v_sel(vdef, sgn * X, VS(NAN)), vy = v_sel(vdef, sgn * Y, VS(NAN));
    V vz = v_sel(vdef, sgn * Z, VS(NAN)), vw = v_sel(vdef, sgn * W, VS(NAN));

    /* the eye normal; NaN/Inf object normals are the zero normal */
    V ox = b->qx[j], oy = b->qy[j], oz = b->qz[j];
    VI odef = KN(finite)(ox) & KN(finite)(oy) & KN(finite)(oz);
    ox = v_sel(odef, ox, VS(0));
    oy = v_sel(odef, oy, VS(0));
    oz = v_sel(odef, oz, VS(0));
    V mm = VS(0), len = VS(1);
    if (pp->bits & LGL_PLAN_NORMALIZE) {
        mm = KN(max3)(KN(vabs)(ox), KN(vabs)(oy), KN(vabs)(oz));
        mm = v_sel(mm > C(0), mm, VS(1));
        ox = ox / mm;
        oy = oy / mm;
        oz = oz / mm;
    }
    V nx = C(N[0]) * ox + C(N[1]) * oy + C(N[2]) * oz;
    V ny = C(N[3]) * ox + C(N[4]) * oy + C(N[5]) * oz;
    V nz = C(N[6]) * ox + C(N[7]) * oy + C(N[8]) * oz;
    if (pp->bits & LGL_PLAN_NORMALIZE)
        KN(normalize3)(&nx, &ny, &nz, &mm, &len);

    /* E: normalize(-V), (0,0,1) at the eye, undefined with V */
    V ex = VS(0), ey = VS(0), ez = VS(1);
    VI eok = (VI)VS(0) == (VI)VS(0);
    if (pp->bits & LGL_PLAN_LOCAL_VIEWER) {
        ex = -vx, ey = -vy, ez = -vz;
        VI at_eye = (ex == C(0)) & (ey == C(0)) & (ez == C(0));
        VI ok = KN(normalize3)(&ex, &ey, &ez, &mm, &len);
        ex = v_sel(at_eye, VS(0), ex);
        ey = v_sel(at_eye, VS(0), ey);
        ez = v_sel(at_eye, VS(1), ez);
        eok = at_eye | ok;
    }

    for (int face = 0; face < faces; face++)
        KN(general_face_begin)(p, &p->face[face], col, &g[face]);

    for (int l = 0; l < pp->light_count; l++) {
        const PLT *pl = &p->light[l];
        V lx, ly, lz, att, la;
        VI lok;
        if (pl->bits & LGL_PLAN_LIGHT_POSITIONAL) {
            /* L = normalize(P.xyz V.w - V.xyz P.w), d = |D| / (P.w V.w) */
            REAL Px = pl->position[0], Py = pl->position[1], Pz = pl->position[2], Pw = pl->position[3];
            lx = C(Px) * vw - vx * C(Pw);
            ly = C(Py) * vw - vy * C(Pw);
            lz = C(Pz) * vw - vz * C(Pw);
            lok = KN(normalize3)(&lx, &ly, &lz, &mm, &len);
            V d = ((mm / v_sel(vw > C(0), vw, VS(1))) * C(pl->inv_w)) * len;
            d = v_sel(vw == C(0), VS(INFINITY), d); /* a vertex at infinity */
            d = v_sel(mm == C(0), VS(0), d);        /* NaN stays NaN: V undefined */
            /* att = 1/(k0 + k1 d + k2 d^2): zero coefficients contribute 0 */
            V lin = pl->k[1] == C(0) ? VS(0) : C(pl->k[1]) * d;
            V quad = pl->k[2] == C(0) ? VS(0) : (C(pl->k[2]) * d) * d;
            V den = C(pl->k[0]) + lin + quad;
            V inv = C(1) / v_sel(den == C(0), VS(1), den);
            att = v_sel(den == C(0), VS(INFINITY), inv);
            la = -KN(log2_general)(den); /* +Inf for den = 0, NaN for NaN */
        } else {
            lx = VS(pl->direction[0]), ly = VS(pl->direction[1]), lz = VS(pl->direction[2]);
            lok = eok | ~eok;
            att = VS(1);
            la = VS(0);
        }
        /* The factors of a term multiply as a sum of logarithms where one
         * may leave the range while the product does not: spot^128 below
         * it and (n.H)^128 of a long normal above.  ls = log2 spot, la =
         * log2 att, as = att x spot. */
        V ls = VS(0), as = att;
        if (pl->bits & LGL_PLAN_LIGHT_SPOT) {
            V c = -(lx * C(pl->spot_direction[0]) + ly * C(pl->spot_direction[1]) +
                    lz * C(pl->spot_direction[2]));
            VI inside = lok & (c >= C(pl->spot_cos));
            if (pl->spot_exponent != C(0)) /* else spot 1 inside, also at c = 0 */
                ls = C(pl->spot_exponent) * KN(log2_general)(v_max(c, VS(0)));
            ls = v_sel(inside, ls, VS(-INFINITY));
            as = KN(exp2_general)(la + ls);
        }
        V ndl = nx * lx + ny * ly + nz * lz;
        V hx = lx + ex, hy = ly + ey, hz = lz + ez;
        VI hok = eok & KN(normalize3)(&hx, &hy, &hz, &mm, &len);
        V ndh = nx * hx + ny * hy + nz * hz;
        V lrv = VS(0); /* Phong: log2 max(r.E, 0), the same for both faces */
        if (phong) {
            hok = eok;
            if (p->face[0].shininess != C(0) || p->face[1].shininess != C(0))
                lrv = KN(reflection_log2)(nx, ny, nz, lx, ly, lz, ex, ey, ez, ndl);
        }
        for (int face = 0; face < faces; face++) {
            const PFT *f = &p->face[face];
            struct KN(gface) *gf = &g[face];
            REAL sign = face == 0 ? C(1) : C(-1); /* the back colour uses -n */
            V dl = C(sign) * ndl;
            V diffuse = as * v_max(dl, VS(0));
            for (int c = 0; c < 3; c++) {
                V ka = KN(coefficient)(pl, f, face, LGL_TERM_AMBIENT, LGL_CMP_AMBIENT, col, c);
                V kd = KN(coefficient)(pl, f, face, LGL_TERM_DIFFUSE, LGL_CMP_DIFFUSE, col, c);
                KN(accumulate)(&gf->sum[c], &gf->sum_carry[c], KN(light_term)(as, ka));
                KN(accumulate)(&gf->sum[c], &gf->sum_carry[c], KN(light_term)(diffuse, kd));
            }
            unsigned spec_bit = face == 0 ? LGL_PLAN_LIGHT_SPECULAR_FRONT : LGL_PLAN_LIGHT_SPECULAR_BACK;
            if (!(pl->bits & spec_bit))
                continue; /* NaN/Inf shininess, or every specular product 0 */
            VI lit = (dl > C(0)) & hok;
            V factor = as; /* shininess 0: max(n.H, 0)^0 = 1 */
            if (f->shininess != C(0)) {
                V lh = C(f->shininess) * (phong ? lrv : KN(log2_general)(v_max(C(sign) * ndh, VS(0))));
                factor = KN(exp2_general)(la + ls + lh);
            }
            factor = v_sel(lit, factor, VS(0));
            for (int c = 0; c < 3; c++) {
                V ks = KN(coefficient)(pl, f, face, LGL_TERM_SPECULAR, LGL_CMP_SPECULAR, col, c);
                KN(accumulate)(&gf->spec[c], &gf->spec_carry[c], KN(light_term)(factor, ks));
            }
        }
    }
    for (int face = 0; face < faces; face++)
        for (int c = 0; c < 3; c++) {
            g[face].sum[c] += g[face].sum_carry[c];
            g[face].spec[c] += g[face].spec_carry[c];
        }
}

/* ---- the fast path -------------------------------------------------------- */

/* Eye positions, normals, E, the checks, and the scene colour. */
static void KN(fast_vertices)(const struct lgl_plan_private *pp, struct KN(block) *b)
{
    const PR *p = PLAN_REAL(pp);
    const REAL *m = p->modelview, *N = p->normal_matrix;
    bool normalize = pp->bits & LGL_PLAN_NORMALIZE, local = pp->bits & LGL_PLAN_LOCAL_VIEWER;
    bool colours = pp->bits & LGL_PLAN_COLOR_MATERIAL;
    int faces = (pp->bits & LGL_PLAN_TWO_SIDE) ? 2 : 1;
    /* The usual scene colour, one constant a face (colour material
     * replacing neither emission nor ambient), read once, not per vector. */
    bool constant[2];
    V base[2][3];
    for (int face = 0; face < 2; face++) {
        constant[face] = !(p->face[face].cm & (LGL_CMP_EMISSION | LGL_CMP_AMBIENT));
        for (int c = 0; c < 3; c++)
            base[face][c] = VS(p->face[face].base[c]);
    }
    for (int j = 0; j < b->nv; j++) {
        V x = b->px[j], y = b->py[j], z = b->pz[j], w = b->pw[j];
        V X = C(m[0]) * x + C(m[4]) * y + C(m[8]) * z + C(m[12]) * w;
        V Y = C(m[1]) * x + C(m[5]) * y + C(m[9]) * z + C(m[13]) * w;
        V Z = C(m[2]) * x + C(m[6]) * y + C(m[10]) * z + C(m[14]) * w;
        V W = C(m[3]) * x + C(m[7]) * y + C(m[11]) * z + C(m[15]) * w;
        VI ok = KN(finite)(X) & KN(finite)(Y) & KN(finite)(Z) & (W >= W_MIN) & (W <= C(REAL_MAX));
        if (!vi_all(W == C(1))) {
            /* The same point with w = 1: P.xyz V.w - V.xyz P.w is then
             * V.w (P.xyz - V'.xyz P.w), the same direction and d. */
            V r = C(1) / W;
            X = X * r;
            Y = Y * r;
            Z = Z * r;
        }
        ok &= KN(max3)(KN(vabs)(X), KN(vabs)(Y), KN(vabs)(Z)) <= V_BOUND;
        b->vx[j] = X, b->vy[j] = Y, b->vz[j] = Z;

        V ox = b->qx[j], oy = b->qy[j], oz = b->qz[j];
        V nx = C(N[0]) * ox + C(N[1]) * oy + C(N[2]) * oz;
        V ny = C(N[3]) * ox + C(N[4]) * oy + C(N[5]) * oz;
        V nz = C(N[6]) * ox + C(N[7]) * oy + C(N[8]) * oz;
        V n2 = nx * nx + ny * ny + nz * nz;
        if (normalize) {
            ok &= (n2 <= HUGE2) & (n2 >= TINY2); /* zero and tiny normals: general path */
            V inv = KN(rsqrt)(v_max(n2, VS(TINY2)));
            nx = nx * inv, ny = ny * inv, nz = nz * inv;
            n2 = nx * nx + ny * ny + nz * nz;
        }
        ok &= n2 <= N2_MAX; /* also false for NaN */
        b->nx[j] = nx, b->ny[j] = ny, b->nz[j] = nz;

        if (local) {
            V e2 = X * X + Y * Y + Z * Z;
            ok &= e2 >= TINY2;
            V inv = KN(rsqrt)(v_max(e2, VS(TINY2)));
            b->ex[j] = -X * inv, b->ey[j] = -Y * inv, b->ez[j] = -Z * inv;
        }
        if (colours)
            for (int c = 0; c < 4; c++)
                ok &= KN(vabs)(b->col[c][j]) <= COLOUR_BOUND;
        b->vok[j] = ok;
        b->lo[j] = VS(1);

        for (int face = 0; face < faces; face++) {
            const PFT *f = &p->face[face];
            UNROLLED for (int c = 0; c < 3; c++)
                b->spec[face][c][j] = VS(0);
            if (constant[face]) {
                UNROLLED for (int c = 0; c < 3; c++)
                    b->sum[face][c][j] = base[face][c];
                continue;
            }
            for (int c = 0; c < 3; c++) {
                V e = (f->cm & LGL_CMP_EMISSION) ? b->col[c][j] : VS(f->emission[c]);
                V a = (f->cm & LGL_CMP_AMBIENT) ? b->col[c][j] * C(p->scene_ambient[c]) : VS(f->scene[c]);
                b->sum[face][c][j] = e + a;
            }
        }
    }
}

/* A light's coefficients for one face, read from the plan once per light
 * rather than per vector (the block's stores may alias the plan, so the
 * compiler cannot hoist them): the light x material products, unless
 * colour material replaces a term by the vertex colour times the light
 * colour, which stays per vertex. */
struct KN(coef) {
    V k[3][3]; /* [LGL_TERM_*][channel] */
    unsigned cm;
};

LGL_INLINE void KN(coef_init)(const PLT *pl, const PFT *f, int face, struct KN(coef) *q)
{
    q->cm = f->cm;
    for (int t = 0; t < 3; t++)
        for (int c = 0; c < 3; c++)
            q->k[t][c] = VS(pl->product[face][t][c]);
}

/* The coefficient of term at vector j, as KN(coefficient) computes it. */
LGL_INLINE V KN(coef_at)(const struct KN(coef) *q, const PLT *pl, const struct KN(block) *b, int j, int term,
                         unsigned cm_bit, int c)
{
    return (q->cm & cm_bit) ? b->col[c][j] * C(pl->colour[term][c]) : q->k[term][c];
}

/* sum += a k_amb + diffuse k_dif for one face.  One test of the colour
 * material bits per vector, not one per coefficient: without colour
 * material every coefficient is the hoisted constant. */
LGL_INLINE void KN(fast_accumulate)(struct KN(block) *b, int j, const PLT *pl, const struct KN(coef) *q, int face,
                                    V a, V diffuse)
{
    if (!(q->cm & (LGL_CMP_AMBIENT | LGL_CMP_DIFFUSE))) {
        UNROLLED for (int c = 0; c < 3; c++)
            b->sum[face][c][j] += a * q->k[LGL_TERM_AMBIENT][c] + diffuse * q->k[LGL_TERM_DIFFUSE][c];
        return;
    }
    for (int c = 0; c < 3; c++) {
        V ka = KN(coef_at)(q, pl, b, j, LGL_TERM_AMBIENT, LGL_CMP_AMBIENT, c);
        V kd = KN(coef_at)(q, pl, b, j, LGL_TERM_DIFFUSE, LGL_CMP_DIFFUSE, c);
        b->sum[face][c][j] += a * ka + diffuse * kd;
    }
}

/* spec += specular k_spec for one face. */
LGL_INLINE void KN(fast_accumulate_specular)(struct KN(block) *b, int j, const PLT *pl, const struct KN(coef) *q,
                                             int face, V specular)
{
    if (!(q->cm & LGL_CMP_SPECULAR)) {
        UNROLLED for (int c = 0; c < 3; c++)
            b->spec[face][c][j] += specular * q->k[LGL_TERM_SPECULAR][c];
        return;
    }
    for (int c = 0; c < 3; c++)
        b->spec[face][c][j] += specular * KN(coef_at)(q, pl, b, j, LGL_TERM_SPECULAR, LGL_CMP_SPECULAR, c);
}

/* Phong's specular (lighting.md, "Specular model"; the reference's
 * reflection_log2): max(r.E, 0) with r = 2(n.L)n - L, that is
 * 2(n.L)(n.E) - L.E, no square root.  The back face's r is the same (-n
 * twice); only its f_i differs.  r.E is defined wherever L and E are, so
 * unlike H it adds no check.  For the normals the fast path accepts
 * (|n|^2 <= 1 + 2^-8) |r| <= 1.008 and (r.E)^128 <= 2.7, not Blinn's 1.3:
 * the plan's margin (plan_fast_path: 1.3 x coefficient <= BIG / 64) keeps
 * every term below BIG / 30, still far from it. */
LGL_INLINE V KN(reflection)(const struct KN(block) *b, int j, V nx, V ny, V nz, V lx, V ly, V lz, V ndl,
                            bool local)
{
    V ex = VS(0), ey = VS(0), ez = VS(1);
    if (local)
        ex = b->ex[j], ey = b->ey[j], ez = b->ez[j];
    V nde = nx * ex + ny * ey + nz * ez, lde = lx * ex + ly * ey + lz * ez;
    return v_max(C(2) * ndl * nde - lde, VS(0));
}

/* One light over the block.  POS, ATT, SPOT, SPEC are constants at every
 * call site, so each variant compiles to its own loops with only its work.
 * The work is split into stages, each a loop over the block with the
 * intermediate results in the block: each loop body is short and its
 * iterations independent, so the processor overlaps many of them instead
 * of waiting on one long chain of dependent operations (a pow is ~40
 * dependent operations). */
LGL_INLINE void KN(fast_light)(const struct lgl_plan_private *pp, const PLT *pl, struct KN(block) *b,
                               const bool POS, const bool ATT, const bool SPOT, const bool SPEC)
{
    const PR *p = PLAN_REAL(pp);
    const PFT *f0 = &p->face[0], *f1 = &p->face[1];
    bool two = pp->bits & LGL_PLAN_TWO_SIDE, local = pp->bits & LGL_PLAN_LOCAL_VIEWER;
    bool spec0 = SPEC && (pl->bits & LGL_PLAN_LIGHT_SPECULAR_FRONT);
    bool spec1 = SPEC && two && (pl->bits & LGL_PLAN_LIGHT_SPECULAR_BACK);
    bool half_const = !POS && !local;
    bool phong = pp->bits & LGL_PLAN_PHONG;
    if (half_const && !pl->half_ok && !phong)
        spec0 = spec1 = false; /* H undefined (L = -E): no specular */
    REAL Px = pl->position[0], Py = pl->position[1], Pz = pl->position[2], Pw = pl->position[3];
    REAL sx = -pl->spot_direction[0], sy = -pl->spot_direction[1], sz = -pl->spot_direction[2];
    int nv = b->nv;
    struct KN(coef) q[2];
    KN(coef_init)(pl, f0, 0, &q[0]);
    KN(coef_init)(pl, f1, 1, &q[1]); /* read only when two-sided */

    /* 1. L and the attenuation (positional lights) */
    for (int j = 0; POS && j < nv; j++) {
        V dx = C(Px) - b->vx[j] * C(Pw), dy = C(Py) - b->vy[j] * C(Pw), dz = C(Pz) - b->vz[j] * C(Pw);
        V len2 = dx * dx + dy * dy + dz * dz;
        b->lo[j] = v_min(b->lo[j], len2);
        V inv, att;
        if (ATT) {
            /* one division for both 1/|D| and 1/den */
            V len = v_sqrt(len2);
            V den = v_min(C(pl->k[0]) + C(pl->k1w) * len + C(pl->k2w) * len2, VS(DEN_MAX));
            V r = C(1) / (len * den);
            inv = r * den;
            att = r * len;
        } else {
            inv = KN(rsqrt)(len2);
            att = VS(pl->att);
        }
        b->tlx[j] = dx * inv, b->tly[j] = dy * inv, b->tlz[j] = dz * inv;
        b->ta[j] = att;
    }

    /* 2. the cone */
    for (int j = 0; POS && SPOT && j < b->nvp; j += PW) {
        V c[PW], x[PW], pw[PW];
        EACH {
            c[k] = b->tlx[j + k] * C(sx) + b->tly[j + k] * C(sy) + b->tlz[j + k] * C(sz);
            x[k] = v_max(c[k], VS(0));
        }
        KN(pow_n)(x, pl->spot_exponent, pw);
        EACH b->ta[j + k] = v_sel(c[k] >= C(pl->spot_cos), b->ta[j + k] * pw[k], VS(0));
    }

    /* 3. ambient and diffuse; what the specular pow needs */
    for (int j = 0; j < nv; j++) {
        V nx = b->nx[j], ny = b->ny[j], nz = b->nz[j];
        V lx = VS(pl->direction[0]), ly = VS(pl->direction[1]), lz = VS(pl->direction[2]);
        V a = VS(pl->spot_const);
        if (POS)
            lx = b->tlx[j], ly = b->tly[j], lz = b->tlz[j], a = b->ta[j];
        V ndl = nx * lx + ny * ly + nz * lz;
        KN(fast_accumulate)(b, j, pl, &q[0], 0, a, a * v_max(ndl, VS(0)));
        if (two)
            KN(fast_accumulate)(b, j, pl, &q[1], 1, a, a * v_max(-ndl, VS(0)));
        if (!SPEC)
            continue;
        b->tndl[j] = ndl;
        b->ta[j] = a;
        if (phong) {
            b->tq[0][j] = b->tq[1][j] = KN(reflection)(b, j, nx, ny, nz, lx, ly, lz, ndl, local);
        } else if (half_const) {
            V ndh = nx * C(pl->half[0]) + ny * C(pl->half[1]) + nz * C(pl->half[2]);
            b->tq[0][j] = v_max(ndh, VS(0));
            b->tq[1][j] = v_max(-ndh, VS(0));
        } else {
            /* (n.H / |H|)^s = ((n.H)^2 / |H|^2)^(s/2): no square root */
            V hx = lx, hy = ly, hz = lz + C(1);
            if (local)
                hx = lx + b->ex[j], hy = ly + b->ey[j], hz = lz + b->ez[j];
            V h2 = hx * hx + hy * hy + hz * hz;
            b->lo[j] = v_min(b->lo[j], h2);
            V r = KN(rcp)(h2);
            V nh = nx * hx + ny * hy + nz * hz;
            V q0 = v_max(nh, VS(0)), q1 = v_max(-nh, VS(0));
            b->tq[0][j] = (q0 * q0) * r;
            b->tq[1][j] = (q1 * q1) * r;
        }
    }

    /* 4. specular */
    for (int face = 0; face < 2; face++) {
        const PFT *f = face == 0 ? f0 : f1;
        if (!(face == 0 ? spec0 : spec1))
            continue;
        REAL e = half_const || phong ? f->shininess : f->half_shininess;
        REAL sign = face == 0 ? C(1) : C(-1);
        for (int j = 0; j < b->nvp; j += PW) {
            V sp[PW];
            if (f->shiny)
                KN(pow_n)(&b->tq[face][j], e, sp);
            else
                EACH sp[k] = VS(1);
            EACH {
                /* f_i: diffuse squashes specular */
                V s = v_sel(C(sign) * b->tndl[j + k] > C(0), b->ta[j + k] * sp[k], VS(0));
                KN(fast_accumulate_specular)(b, j + k, pl, &q[face], face, s);
            }
        }
    }
}

#define FAST_VARIANT(v) \
    KN(fast_light)(pp, pl, b, (v) & LGL_VARIANT_POSITIONAL, (v) & LGL_VARIANT_ATT, (v) & LGL_VARIANT_SPOT, \
                   (v) & LGL_VARIANT_SPEC)

/* The vectors the pow stages read past nv: a direction, attenuation and
 * n.L of 0, so that they compute nothing that is not 0 (never stored). */
static void KN(zero_pow_tail)(struct KN(block) *b)
{
    /* nvp - nv < PW = 2: at most one vector, stored directly (as a loop
     * over j it was compiled into a dozen memset calls per batch). */
    _Static_assert(PW == 2, "zero_pow_tail clears one vector");
    if (b->nv == b->nvp)
        return;
    int j = b->nv;
    b->tlx[j] = b->tly[j] = b->tlz[j] = b->ta[j] = b->tndl[j] = VS(0);
    b->tq[0][j] = b->tq[1][j] = VS(0);
    for (int face = 0; face < 2; face++)
        for (int c = 0; c < 3; c++)
            b->spec[face][c][j] = VS(0);
}

static void KN(fast_lights)(const struct lgl_plan_private *pp, struct KN(block) *b)
{
    const PR *p = PLAN_REAL(pp);
    KN(zero_pow_tail)(b);
    for (int l = 0; l < pp->light_count; l++) {
        const PLT *pl = &p->light[l];
        switch (pl->variant) {
        case 0: FAST_VARIANT(0); break;
        case 1: FAST_VARIANT(1); break;
        case 2: FAST_VARIANT(2); break;
        case 3: FAST_VARIANT(3); break;
        case 6: FAST_VARIANT(6); break;
        case 7: FAST_VARIANT(7); break;
        case 10: FAST_VARIANT(10); break;
        case 11: FAST_VARIANT(11); break;
        case 14: FAST_VARIANT(14); break;
        case 15: FAST_VARIANT(15); break;
        default: break; /* no other variant exists (plan.c light_variant) */
        }
    }
}

/* ---- the batch ------------------------------------------------------------ */

static void KN(general_blend)(const struct lgl_plan_private *pp, struct KN(block) *b, int j, VI use)
{
    struct KN(gface) g[2];
    int faces = (pp->bits & LGL_PLAN_TWO_SIDE) ? 2 : 1;
    KN(general_vector)(pp, b, j, g);
    for (int face = 0; face < faces; face++)
        for (int c = 0; c < 3; c++) {
            b->sum[face][c][j] = v_sel(use, g[face].sum[c], b->sum[face][c][j]);
            b->spec[face][c][j] = v_sel(use, g[face].spec[c], b->spec[face][c][j]);
        }
}

void KN(lgl_kernel)(const lgl_plan *plan, const lgl_vertex_batch *in, lgl_lit_batch *out, bool general)
{
    const struct lgl_plan_private *pp = &plan->priv;
    bool colours = pp->bits & LGL_PLAN_COLOR_MATERIAL;
    bool fast = pp->fast_path && !general;
    int faces = (pp->bits & LGL_PLAN_TWO_SIDE) ? 2 : 1;
    _Alignas(64) struct KN(block) b;
    VI all = (VI)VS(0) == (VI)VS(0);
    unsigned csr = _mm_getcsr();
    /* Without colour material the colours are never used (cm is 0), but
     * the general path reads them: 1, over the vectors the first (the
     * largest) block loads. */
    int used = in->count >= BLOCK ? NV : (int)(in->count + VN - 1) / VN;
    used = (used + PW - 1) / PW * PW;
    if (!colours)
        for (int j = 0; j < used; j++)
            for (int c = 0; c < 4; c++)
                b.col[c][j] = VS(1);
    for (size_t start = 0; start < in->count; start += BLOCK) {
        int n = in->count - start < BLOCK ? (int)(in->count - start) : BLOCK;
        KN(load_block)(in, start, n, colours, &b);
        if (fast) {
            /* Flush subnormal results to zero in the fast path: a pow of a
             * small base (x^40 of x < 0.1) underflows, and every operation
             * that produces a subnormal costs the processor a slow assist
             * (measured ~10-18% of the 8-light kernel).  What is flushed is
             * below 2^-126, invisible after the final clamp.  The general
             * path, which holds the subnormal extremes rows, runs with the
             * program's own MXCSR. */
            _mm_setcsr(csr | 0x8000); /* FTZ */
            KN(fast_vertices)(pp, &b);
            KN(fast_lights)(pp, &b);
            _mm_setcsr(csr);
            for (int j = 0; j < b.nv; j++) {
                VI ok = b.vok[j] & (b.lo[j] >= TINY2);
                if (!vi_all(ok))
                    KN(general_blend)(pp, &b, j, ~ok);
            }
        } else {
            for (int j = 0; j < b.nv; j++)
                KN(general_blend)(pp, &b, j, all);
        }
        KN(store_face)(pp, 0, &b, n, out->front + 4 * start,
                       out->front_secondary ? out->front_secondary + 4 * start : NULL);
        if (faces == 2 && out->back)
            KN(store_face)(pp, 1, &b, n, out->back + 4 * start,
                           out->back_secondary ? out->back_secondary + 4 * start : NULL);
    }
}

#undef V
#undef VI
#undef VU
#undef PR
#undef PLT
#undef PFT
#undef VN
#undef BLOCK
#undef NV
#undef C
#undef BIG_R
#undef v_sel
#undef v_sqrt
#undef v_max
#undef v_min
#undef vi_all
#undef vi_any
#undef REAL_MAX
#undef ABS_MASK
#undef PLAN_REAL
#undef VS
#undef TINY2
#undef HUGE2
#undef V_BOUND
#undef W_MIN
#undef DEN_MAX
#undef N2_MAX
#undef COLOUR_BOUND
#undef FAST_VARIANT
#undef PW
#undef EACH
#undef UNROLLED
