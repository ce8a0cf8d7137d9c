/* Phong's specular model (lighting.md, "Specular model"; lgl_env.phong):
 * f_i (max(r.v, 0))^s with r = 2(n.L)n - L, v = normalize(-V) for the
 * local viewer and (0,0,1) for the infinite one.
 *
 * Mesa has no such mode, so the expected values are worked by hand below
 * (each case says how), and checked on every path: the reference, and the
 * kernels in double, float and fast, specialised and general, on every
 * instruction set this machine runs.  Then a seeded sweep of random states
 * with Phong on: every kernel against the reference (as test_sweep does
 * for Blinn) and every instruction set bit for bit against SSE2 (as
 * test_isa does).  LITGL_SEED, LITGL_SWEEP_STATES as there. */
#include "test_util.h"

#include "sweep_env.h"

#define SQRT1_2 0.70710678118654752440 /* 1/sqrt(2) */
#define COS_22_5 0.92387953251128675613 /* cos(pi/8) */

/* Every batch path on every instruction set, specialised and general,
 * against the hand value; the reference too. */
static void check_phong(const char *what, const lgl_env *env, const double p[4], const double n[3],
                        const double front[4], const double back[4])
{
    static const double white[4] = {1, 1, 1, 1};
    check_all_paths(what, env, p, n, white, front, NULL, back, NULL);
    char buf[160];
    for (int path = PATH_DOUBLE; path < PATH_COUNT; path++)
        for (int isa = LGL_ISA_SSE2; isa < LGL_ISA_COUNT; isa++) {
            if (!lgl_isa_supported((enum lgl_isa)isa))
                continue;
            for (int general = 0; general < 2; general++) {
                lgl_ref_result r;
                light_many_with(env, (enum path)path, (enum lgl_isa)isa, general, 1, p, n, white, &r);
                snprintf(buf, sizeof buf, "%.120s [%s%s]", what, lgl_isa_name((enum lgl_isa)isa),
                         general ? " general" : "");
                check_rgba(buf, (enum path)path, r.front, front);
                if (back)
                    check_rgba(buf, (enum path)path, r.back, back);
            }
        }
}

static void grey(double c[4], double v)
{
    set4(c, v, v, v, 1);
}

/* Black scene, material specular 1, shininess s, light 0 specular 1 only:
 * the output is the specular term alone. */
static void specular_only(lgl_env *e, double s, bool phong)
{
    env_black(e);
    e->phong = phong;
    grey(e->material[0].specular, 1);
    grey(e->material[1].specular, 1);
    e->material[0].shininess = e->material[1].shininess = s;
    e->light[0].enabled = true;
    grey(e->light[0].specular, 1);
}

/* Infinite viewer, directional light along (1,0,1), n = (0,0,1):
 * L = (1,0,1)/sqrt2, n.L = 1/sqrt2, r = 2(n.L)n - L = (-1,0,1)/sqrt2,
 * v = (0,0,1): r.v = 1/sqrt2.  Shininess 3: (1/sqrt2)^3 = 2^-1.5.
 * Light specular 0.8 x material specular 0.5 = 0.4: 0.4 x 2^-1.5.
 * Blinn: H = normalize(L + v) is halfway between the z axis and L, at
 * 22.5 degrees from n: (cos 22.5)^3 x 0.4. */
static void case_infinite(void)
{
    lgl_env e;
    double p[4] = {0.3, -0.2, -4, 1}, n[3] = {0, 0, 1};
    for (int phong = 0; phong < 2; phong++) {
        specular_only(&e, 3, phong);
        grey(e.material[0].specular, 0.5);
        grey(e.light[0].specular, 0.8);
        set4(e.light[0].position, 1, 0, 1, 0);
        double v = 0.4 * (phong ? pow(2, -1.5) : pow(COS_22_5, 3));
        double want[4] = {v, v, v, 1};
        check_phong(phong ? "phong, infinite viewer, directional" : "blinn, infinite viewer, directional", &e,
                    p, n, want, NULL);
    }
}

/* Local viewer, positional light with attenuation and a cone.  Vertex
 * V = (1,0,-1), n = (0,0,1), light at P = (1,0,1): P - V = (0,0,2), so
 * L = (0,0,1), d = 2, n.L = 1, r = 2n - L = (0,0,1).  Local v =
 * normalize(-V) = (-1,0,1)/sqrt2: r.v = 1/sqrt2; shininess 4: 1/4.
 * Infinite viewer instead: r.v = 1, factor 1.
 * Attenuation 1 + 0.5 d + 0.25 d^2 = 3: att = 1/3.
 * Cone: direction (1,0,-1)/sqrt2, -L.s = 1/sqrt2 = cos 45 degrees, inside
 * a 60-degree cutoff; exponent 2: spot = 1/2.  Outside a 30-degree one.
 * Local: 1/3 x 1/2 x 1/4 = 1/24; infinite: 1/3 x 1/2 x 1 = 1/6. */
static void case_local_attenuated_spot(void)
{
    lgl_env e;
    double p[4] = {1, 0, -1, 1}, n[3] = {0, 0, 1};
    for (int local = 0; local < 2; local++) {
        specular_only(&e, 4, true);
        e.local_viewer = local;
        lgl_light_params *l = &e.light[0];
        set4(l->position, 1, 0, 1, 1);
        l->attenuation[0] = 1, l->attenuation[1] = 0.5, l->attenuation[2] = 0.25;
        l->spot_direction[0] = 1, l->spot_direction[1] = 0, l->spot_direction[2] = -1;
        l->spot_cutoff = 60;
        l->spot_exponent = 2;
        double v = local ? 1.0 / 24 : 1.0 / 6;
        double want[4] = {v, v, v, 1};
        check_phong(local ? "phong, local viewer, attenuation, spot" : "phong, infinite viewer, attenuation, spot",
                    &e, p, n, want, NULL);
        l->spot_cutoff = 30; /* cos 30 = 0.866 > 1/sqrt2: outside */
        double none[4] = {0, 0, 0, 1};
        check_phong("phong, outside the cone", &e, p, n, none, NULL);
    }
    /* The same vertex with a homogeneous w = 2 and the light at w = 0.5:
     * the same points (1,0,-1) and (1,0,1), the same answer. */
    specular_only(&e, 4, true);
    e.local_viewer = true;
    set4(e.light[0].position, 0.5, 0, 0.5, 0.5);
    double q[4] = {2, 0, -2, 2}, want[4] = {0.25, 0.25, 0.25, 1};
    check_phong("phong, local viewer, homogeneous coordinates", &e, q, n, want, NULL);
}

/* f_i: n = (0,0,-1) facing away from the infinite viewer, light along
 * (1,0,1): n.L = -1/sqrt2 < 0, while r = 2(n.L)n - L = (-1,0,1)/sqrt2
 * gives r.v = 1/sqrt2 > 0.  The front specular is squashed: 0.  The back
 * face uses -n = (0,0,1): n.L > 0 and the same r (r does not change sign
 * with n), so the back colour is (1/sqrt2)^2 = 1/2.  Grazing, n.L = 0
 * exactly (light along x): squashed on both faces. */
static void case_squash(void)
{
    lgl_env e;
    double p[4] = {0, 0, -3, 1}, n[3] = {0, 0, -1}, none[4] = {0, 0, 0, 1}, half[4] = {0.5, 0.5, 0.5, 1};
    specular_only(&e, 2, true);
    e.two_side = true;
    set4(e.light[0].position, 1, 0, 1, 0);
    check_phong("phong, f_i squashes a positive r.v (front), back face lit", &e, p, n, none, half);
    set4(e.light[0].position, 1, 0, 0, 0);
    check_phong("phong, grazing light (n.L = 0)", &e, p, n, none, none);
    /* Shininess 0: the factor is f_i itself (IEEE pow(x, 0) = 1). */
    specular_only(&e, 0, true);
    e.two_side = true;
    set4(e.light[0].position, 1, 0, 1, 0);
    double one[4] = {1, 1, 1, 1};
    check_phong("phong, shininess 0: f_i", &e, p, n, none, one);
}

/* lighting.md's extremes with Phong: no NaN, the documented answers. */
static void case_extremes(void)
{
    lgl_env e;
    double p[4] = {0.5, 0.5, -2, 1}, none[4] = {0, 0, 0, 1}, one[4] = {1, 1, 1, 1};
    double unit_value = pow(2, -1.5); /* case_infinite's r.v^3, light specular 1 */
    double lit[4] = {unit_value, unit_value, unit_value, 1};
    specular_only(&e, 3, true);
    set4(e.light[0].position, 1, 0, 1, 0);
    /* Zero normal: n.L = 0, f_i = 0, although r.v = -L.v = -1/sqrt2
     * is defined; with GL_NORMALIZE it stays the zero vector. */
    double zero[3] = {0, 0, 0};
    check_phong("phong, zero normal", &e, p, zero, none, NULL);
    e.normalize = true;
    check_phong("phong, zero normal, GL_NORMALIZE", &e, p, zero, none, NULL);
    /* 1e30 and 1e-30 normals with GL_NORMALIZE: the unit normal. */
    double huge[3] = {0, 0, 1e30}, tiny[3] = {0, 0, 1e-30};
    check_phong("phong, 1e30 normal, GL_NORMALIZE", &e, p, huge, lit, NULL);
    check_phong("phong, 1e-30 normal, GL_NORMALIZE", &e, p, tiny, lit, NULL);
    /* Without GL_NORMALIZE the normal is used as given: r.v =
     * 2(n.L)(n.v) - L.v = 2 (1e30/sqrt2) 1e30 - 1/sqrt2 ~ 1.4e60, beyond
     * float; cubed, beyond double: the term saturates to 1.  With 1e-30,
     * r.v = 1.4e-60 - 1/sqrt2 < 0: 0. */
    e.normalize = false;
    check_phong("phong, 1e30 normal as given: saturates", &e, p, huge, one, NULL);
    check_phong("phong, 1e-30 normal as given: r.v < 0", &e, p, tiny, none, NULL);
    /* NaN normal: the zero normal. */
    double nan_n[3] = {NAN, 0, 1};
    check_phong("phong, NaN normal", &e, p, nan_n, none, NULL);
    /* L exactly opposite v (light straight behind the vertex, infinite
     * viewer): Blinn's H = 0 case.  Phong is defined there: n = (0,0,-1)
     * gives n.L = 1, r = 2(n.L)n - L = (0,0,-1), r.v = -1: 0. */
    set4(e.light[0].position, 0, 0, -1, 0);
    double back_n[3] = {0, 0, -1};
    check_phong("phong, L = -v", &e, p, back_n, none, NULL);
    /* Local viewer with the vertex at the eye: v = (0,0,1), the infinite
     * viewer's case_infinite answer. */
    e.local_viewer = true;
    set4(e.light[0].position, 1, 0, 1, 0);
    double eye[4] = {0, 0, 0, 1}, up[3] = {0, 0, 1};
    check_phong("phong, local viewer, vertex at the eye", &e, eye, up, lit, NULL);
    /* Light at the vertex: L undefined, no specular. */
    set4(e.light[0].position, 0.5, 0.5, -2, 1);
    check_phong("phong, light at the vertex", &e, p, up, none, NULL);
    /* NaN position: every term depending on V is 0. */
    double nan_p[4] = {NAN, 0, -2, 1};
    check_phong("phong, NaN position", &e, nan_p, up, none, NULL);
    /* k0 = k1 = k2 = 0: att = +Inf saturates a non-zero term. */
    set4(e.light[0].position, 0.5, 0.5, 0, 1); /* straight above the vertex: L = n, r = n */
    e.light[0].attenuation[0] = 0;
    double above[4] = {0.5, 0.5, -2, 1};
    check_phong("phong, zero attenuation saturates", &e, above, up, one, NULL);
}

/* The plan carries the model as its one bit. */
static void case_plan_bit(void)
{
    lgl_env e;
    lgl_plan plan;
    specular_only(&e, 3, false);
    lgl_plan_compile(&plan, &e, LGL_PRECISION_FLOAT);
    check_true(!(lgl_plan_bits(&plan) & LGL_PLAN_PHONG), "blinn: no LGL_PLAN_PHONG");
    e.phong = true;
    lgl_plan_compile(&plan, &e, LGL_PRECISION_FLOAT);
    check_true(lgl_plan_bits(&plan) & LGL_PLAN_PHONG, "phong: LGL_PLAN_PHONG");
    lgl_env d;
    lgl_env_defaults(&d);
    check_true(!d.phong, "GL's Blinn is the default");
}

#define BOUND_FLOAT_LEVELS 0.05 /* test_sweep's bounds */
#define BOUND_DOUBLE_LEVELS 0.001
#define ISA_FAST_TOLERANCE 5e-5 /* test_isa's */
#define N 96

static double max_abs_diff(const lgl_ref_result *a, const lgl_ref_result *b)
{
    return result_error(a, b) / 255;
}

/* Random states with Phong on, as test_sweep and test_isa. */
static void sweep(int states)
{
    static double p[4 * N], n[3 * N], col[4 * N];
    static lgl_ref_result ref[N], blinn[N], got[N], base[N];
    double worst[PATH_COUNT] = {0}, worst_general[PATH_COUNT] = {0}, worst_isa[LGL_ISA_COUNT][PATH_COUNT][2] = {{{0}}};
    long forgiven = 0, vertices = 0, differs = 0;
    for (int s = 0; s < states; s++) {
        lgl_env e;
        random_env(&e);
        for (int i = 0; i < N; i++)
            random_vertex(&e, p + 4 * i, n + 3 * i, col + 4 * i);
        light_many(&e, PATH_REFERENCE, N, p, n, col, blinn);
        e.phong = true;
        light_many(&e, PATH_REFERENCE, N, p, n, col, ref);
        vertices += N;
        for (int i = 0; i < N; i++)
            differs += result_error(&ref[i], &blinn[i]) > 1;
        for (int path = PATH_DOUBLE; path < PATH_COUNT; path++) {
            double bound = path == PATH_DOUBLE ? BOUND_DOUBLE_LEVELS : BOUND_FLOAT_LEVELS;
            light_many(&e, (enum path)path, N, p, n, col, got);
            for (int i = 0; i < N; i++) {
                double err = result_error(&ref[i], &got[i]);
                if (err > bound && near_discontinuity(&e, p + 4 * i, n + 3 * i, col + 4 * i, &got[i], bound)) {
                    forgiven++;
                    continue;
                }
                worst[path] = fmax(worst[path], err);
            }
            for (int general = 0; general < 2; general++) {
                light_many_with(&e, (enum path)path, LGL_ISA_SSE2, general, N, p, n, col, base);
                for (int i = 0; general && i < N; i++) {
                    double err = result_error(&ref[i], &base[i]);
                    if (err <= bound || !near_discontinuity(&e, p + 4 * i, n + 3 * i, col + 4 * i, &base[i], bound))
                        worst_general[path] = fmax(worst_general[path], err);
                }
                for (int isa = LGL_ISA_AVX2; isa < LGL_ISA_COUNT; isa++) {
                    if (!lgl_isa_supported((enum lgl_isa)isa))
                        continue;
                    light_many_with(&e, (enum path)path, (enum lgl_isa)isa, general, N, p, n, col, got);
                    for (int i = 0; i < N; i++)
                        worst_isa[isa][path][general] =
                            fmax(worst_isa[isa][path][general], max_abs_diff(&base[i], &got[i]));
                }
            }
        }
    }
    char what[200];
    for (int path = PATH_DOUBLE; path < PATH_COUNT; path++) {
        double bound = path == PATH_DOUBLE ? BOUND_DOUBLE_LEVELS : BOUND_FLOAT_LEVELS;
        snprintf(what, sizeof what, "phong sweep: %s vs reference, max %.4f levels (bound %g)", path_names[path],
                 worst[path], bound);
        printf("  %s\n", what);
        check_true(worst[path] <= bound, what);
        snprintf(what, sizeof what, "phong sweep: %s general path vs reference, max %.4f levels (bound %g)",
                 path_names[path], worst_general[path], bound);
        printf("  %s\n", what);
        check_true(worst_general[path] <= bound, what);
        for (int isa = LGL_ISA_AVX2; isa < LGL_ISA_COUNT; isa++) {
            if (!lgl_isa_supported((enum lgl_isa)isa))
                continue;
            for (int general = 0; general < 2; general++) {
                double tol = path == PATH_FAST ? ISA_FAST_TOLERANCE : 0.0;
                snprintf(what, sizeof what, "phong sweep: %s %s %s vs sse2, max %.3g (allowed %g)",
                         lgl_isa_name((enum lgl_isa)isa), path_names[path], general ? "general" : "specialised",
                         worst_isa[isa][path][general], tol);
                printf("  %s\n", what);
                check_true(worst_isa[isa][path][general] <= tol, what);
            }
        }
    }
    printf("  %ld vertices, %ld forgiven at a discontinuity, %ld differ from Blinn by more than a level\n",
           vertices, forgiven, differs);
    check_true(forgiven * 1000 <= vertices * 3, "at most 0.3% of vertices at a discontinuity");
    check_true(differs * 10 >= vertices, "the sweep exercises the model: >= 10% of vertices differ from Blinn");
}

int main(void)
{
    uint64_t seed = test_seed(0x9407);
    const char *st = getenv("LITGL_SWEEP_STATES");
    int states = st && *st ? atoi(st) : 400;
    case_infinite();
    case_local_attenuated_spot();
    case_squash();
    case_extremes();
    case_plan_bit();
    printf("phong sweep: %d states x %d vertices, seed %llu\n", states, N, (unsigned long long)seed);
    sweep(states);
    return test_finish("test_phong");
}
