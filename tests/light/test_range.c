/* Terms whose factors leave the precision's range while the term does not,
 * and huge terms that cancel beside small ones, in every path (the
 * reference, lgl_light_batch in double, float and fast).
 *
 * lighting.md: where a mathematical value exists, return it.  A specular
 * term is att x spot x (n.H)^s x colour; with a non-unit normal (no
 * GL_NORMALIZE) (n.H)^128 can overflow while spot^128 underflows, and the
 * product of the two is an ordinary number (sweep seed 792 of the
 * conformance run, its extremes row "spot^128 underflows while (n.H)^128
 * overflows").  And two light colours of 3e38 and -3e38 cancel exactly,
 * so the scene ambient beside them is the answer (extremes row "huge
 * opposite light colours").  Every expected value is worked out here from
 * the equation. */
#include <immintrin.h>

#include "test_util.h"

static const double WHITE[4] = {1, 1, 1, 1};
static const double ORIGIN[4] = {0, 0, 0, 1};
static const double UP[3] = {0, 0, 1};

/* A positional light at the eye lighting the vertex (0,0,-1): L = E = H =
 * (0,0,1).  Its cone (cutoff 90, exponent 128) has the axis (24,0,-7)/25,
 * so c = -L.s = 0.28 and spot = 0.28^128 ~ 1e-71, below float's range.
 * Only the specular term is non-zero (material and light specular white,
 * shininess 128). */
static const double BELOW[4] = {0, 0, -1, 1};
#define CONE_COS 0.28

static void spot_scene(lgl_env *e)
{
    env_black(e);
    e->light[0].enabled = true;
    set4(e->light[0].position, 0, 0, 0, 1);
    set4(e->light[0].specular, 1, 1, 1, 1);
    e->light[0].spot_direction[0] = 24;
    e->light[0].spot_direction[1] = 0;
    e->light[0].spot_direction[2] = -7;
    e->light[0].spot_cutoff = 90;
    e->light[0].spot_exponent = 128;
    set4(e->material[0].specular, 1, 1, 1, 1);
    e->material[0].shininess = 128;
}

static void grey(double out[4], double v)
{
    set4(out, v, v, v, 1);
}

static void float_range_products(void)
{
    lgl_env e;
    double want[4];
    spot_scene(&e);
    /* |n| = 3.5: (n.H)^128 = 3.5^128 ~ 1e69 overflows float; the product
     * is (0.28 x 3.5)^128 = 0.98^128. */
    const double n35[3] = {0, 0, 3.5};
    grey(want, pow(CONE_COS * 3.5, 128));
    check_all_paths("spot^128 below float, (n.H)^128 above: 0.98^128", &e, BELOW, n35, WHITE, want, NULL, NULL,
                    NULL);
    /* |n| = 4: 1.12^128 ~ 2e6, a term that saturates with its sign; a zero
     * colour stays 0. */
    const double n4[3] = {0, 0, 4};
    set4(e.light[0].specular, 1, 0, -1, 1);
    set4(want, 1, 0, 0, 1);
    check_all_paths("spot^128 below float, (n.H)^128 above: saturates", &e, BELOW, n4, WHITE, want, NULL, NULL,
                    NULL);
    /* The attenuation as a third factor: k0 = 2^-100 gives att = 2^100, and
     * |n| = 2 gives (n.H)^128 = 2^128, just beyond float. */
    set4(e.light[0].specular, 1, 1, 1, 1);
    e.light[0].attenuation[0] = 0x1p-100;
    const double n2[3] = {0, 0, 2};
    grey(want, 0x1p100 * pow(CONE_COS, 128) * 0x1p128);
    check_all_paths("att 2^100 x spot^128 (below float) x 2^128 (above)", &e, BELOW, n2, WHITE, want, NULL,
                    NULL, NULL);
    /* Outside the cone the term stays 0 however large (n.H)^128 is. */
    e.light[0].spot_cutoff = 60;
    grey(want, 0);
    check_all_paths("outside the cone, (n.H)^128 above float: 0", &e, BELOW, n4, WHITE, want, NULL, NULL, NULL);
}

/* The same beyond double's range: |n| = 500 gives (n.H)^128 ~ 1e345, and
 * c = 0.002 gives spot^128 ~ 1e-345; the product is (500 c)^128.  Float
 * and fast take 128 log2(0.002) = -1148 through their log polynomials, so
 * the relative error of the product is ~1148 times that of log2: they are
 * checked only to that precision (the term must not be dropped). */
static void double_range_products(void)
{
    lgl_env e;
    spot_scene(&e);
    double s[3] = {0.999998, 0, -0.002};
    memcpy(e.light[0].spot_direction, s, sizeof s);
    double c = 0.002 / sqrt(s[0] * s[0] + s[2] * s[2]);
    set4(e.light[0].specular, 0.25, 0.5, 0.75, 1);
    const double n[3] = {0, 0, 500};
    double product = pow(500 * c, 128);
    const double relative[PATH_COUNT] = {1e-11, 1e-6, 1e-3, 0.1};
    for (int path = 0; path < PATH_COUNT; path++) {
        lgl_ref_result r;
        light_vertex(&e, (enum path)path, BELOW, n, WHITE, &r);
        for (int ch = 0; ch < 3; ch++) {
            char what[160];
            double want = product * e.light[0].specular[ch];
            snprintf(what, sizeof what, "spot^128 below double, (n.H)^128 above [%s] channel %d",
                     path_names[path], ch);
            check_close(what, r.front[ch], want, relative[path] * want);
        }
    }
}

/* Light colours 3e38 and -3e38 from the same direction: their terms cancel
 * exactly (2.4e38 n.L each way), and the scene ambient 0.2 x 0.2 = 0.04
 * beside them is the whole answer. */
static void cancelling_huge_terms(void)
{
    lgl_env e;
    double want[4], sec[4];
    lgl_env_defaults(&e);
    for (int i = 0; i < 2; i++) {
        e.light[i].enabled = true;
        set4(e.light[i].position, 0, 0, 1, 0);
        double d = i == 0 ? 3e38 : -3e38;
        set4(e.light[i].diffuse, d, d, d, 1);
    }
    grey(want, 0.04);
    check_all_paths("diffuse 3e38 and -3e38 cancel: the scene ambient stays", &e, ORIGIN, UP, WHITE, want, NULL,
                    NULL, NULL);
    /* The same in the specular sum (separate specular): light 2 adds 0.25
     * (n.H = 1) beside two cancelling specular colours. */
    e.separate_specular = true;
    set4(e.material[0].specular, 1, 1, 1, 1);
    e.material[0].shininess = 10;
    for (int i = 0; i < 2; i++) {
        double s = i == 0 ? 3e38 : -3e38;
        set4(e.light[i].specular, s, s, s, 1);
    }
    e.light[2].enabled = true;
    set4(e.light[2].position, 0, 0, 1, 0);
    set4(e.light[2].specular, 0.25, 0.25, 0.25, 1);
    set4(sec, 0.25, 0.25, 0.25, 0);
    check_all_paths("specular 3e38 and -3e38 cancel beside 0.25", &e, ORIGIN, UP, WHITE, want, sec, NULL, NULL);
}

/* The fast path flushes subnormal results to zero (MXCSR FTZ) while it
 * runs; the caller's MXCSR must be as it was afterwards, whatever it was. */
static void mxcsr_kept(void)
{
    lgl_env e;
    spot_scene(&e);
    e.normalize = true;
    const double n[3] = {0, 0, 1};
    unsigned saved = _mm_getcsr();
    const unsigned modes[2] = {saved & ~0x8040u, saved | 0x8000u}; /* FTZ and DAZ off; FTZ on */
    for (int m = 0; m < 2; m++)
        for (int path = PATH_DOUBLE; path < PATH_COUNT; path++) {
            lgl_ref_result r;
            _mm_setcsr(modes[m]);
            light_vertex(&e, (enum path)path, BELOW, n, WHITE, &r);
            unsigned after = _mm_getcsr() & ~0x3fu; /* without the exception flags */
            _mm_setcsr(saved);
            char what[96];
            snprintf(what, sizeof what, "MXCSR %#x kept by lgl_light_batch [%s]", modes[m], path_names[path]);
            check_true(after == (modes[m] & ~0x3fu), what);
        }
}

int main(void)
{
    printf("terms whose factors leave the range, and cancelling huge terms, in the reference and in\n"
           "lgl_light_batch double, float and fast\n");
    float_range_products();
    double_range_products();
    cancelling_huge_terms();
    mxcsr_kept();
    return test_finish("test_range");
}
