/* src/refine without GL: triangulation, and the crack-free property on
 * two triangles sharing an edge, refined in separate calls with the edge
 * numbered and oriented differently (the two draws of a mesh): their
 * boundary pieces along the shared edge must be the same segments, their
 * pieces must tile each parent with its winding, the budget must hold,
 * and lighting that is linear must refine nothing. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "light.h"
#include "refine.h"

static int failures;
#define CHECK(c, ...)                                                                                              \
    do {                                                                                                           \
        if (!(c)) {                                                                                                \
            failures++;                                                                                            \
            fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__);                                                   \
            fprintf(stderr, __VA_ARGS__);                                                                          \
            fprintf(stderr, "\n");                                                                                 \
        }                                                                                                          \
    } while (0)

static void test_triangulate(void)
{
    unsigned t[3 * 8];
    CHECK(lgl_refine_triangle_count(5, 6) == 4, "strip of 6: 4 triangles");
    lgl_refine_triangulate(5, 6, t);
    CHECK(t[3] == 2 && t[4] == 1 && t[5] == 3, "a strip's odd triangle is reversed: %u %u %u", t[3], t[4], t[5]);
    CHECK(lgl_refine_triangle_count(8, 6) == 4, "quad strip of 6: 2 quads");
    lgl_refine_triangulate(8, 6, t);
    CHECK(t[0] == 0 && t[1] == 1 && t[2] == 3 && t[3] == 0 && t[4] == 3 && t[5] == 2, "quad strip winding");
    CHECK(lgl_refine_triangle_count(7, 9) == 4 && lgl_refine_triangle_count(9, 5) == 3, "quads, polygon counts");
}

typedef struct v3 {
    float x, y;
} v3;

static void setup(lgl_refine_mesh *m, const v3 *p, size_t n)
{
    memset(m, 0, sizeof *m);
    static const int width[4] = {4, 3, 4, 4};
    m->nchannels = 4;
    memcpy(m->width, width, sizeof width);
    lgl_refine_reserve(m, n);
    for (size_t i = 0; i < n; i++) {
        float pos[4] = {p[i].x, p[i].y, 0, 1}, nrm[3] = {0, 0, 1}, col[4] = {1, 1, 1, 1}, tex[4] = {p[i].x, 0, 0, 1};
        memcpy(m->data[0] + 4 * i, pos, sizeof pos);
        memcpy(m->data[1] + 3 * i, nrm, sizeof nrm);
        memcpy(m->data[2] + 4 * i, col, sizeof col);
        memcpy(m->data[3] + 4 * i, tex, sizeof tex);
    }
    m->nverts = n;
    m->has_lit[0] = true;
}

static void light_originals(const lgl_plan *plan, lgl_refine_mesh *m)
{
    float x[8], y[8], z[8], w[8], nx[8], ny[8], nz[8];
    for (size_t i = 0; i < m->nverts; i++) {
        x[i] = m->data[0][4 * i], y[i] = m->data[0][4 * i + 1], z[i] = 0, w[i] = 1;
        nx[i] = 0, ny[i] = 0, nz[i] = 1;
    }
    lgl_vertex_batch in = {.count = m->nverts, .x = x, .y = y, .z = z, .w = w, .nx = nx, .ny = ny, .nz = nz};
    lgl_lit_batch out = {.front = m->lit[0]};
    lgl_light_batch(plan, &in, &out);
}

static double cross(const float *a, const float *b, const float *c)
{
    return ((double)b[0] - a[0]) * ((double)c[1] - a[1]) - ((double)b[1] - a[1]) * ((double)c[0] - a[0]);
}

/* The pieces' edges on segment a-b that no other piece shares: the
 * triangle's boundary there, as a sorted list of positions along x. */
static size_t boundary_on(const lgl_refine_mesh *m, float ax, float bx, float y, double *xs)
{
    size_t n = 0;
    for (size_t t = 0; t < m->pieces.n; t++)
        for (int k = 0; k < 3; k++) {
            const float *p = m->data[0] + 4 * m->pieces.v[3 * t + (size_t)k];
            const float *q = m->data[0] + 4 * m->pieces.v[3 * t + (size_t)(k + 1) % 3];
            if (p[1] == y && q[1] == y && p[0] >= ax && p[0] <= bx && q[0] >= ax && q[0] <= bx)
                xs[n++] = p[0], xs[n++] = q[0]; /* both ends: the two sides run opposite ways */
        }
    for (size_t i = 1; i < n; i++)
        for (size_t j = i; j > 0 && xs[j - 1] > xs[j]; j--) {
            double s = xs[j];
            xs[j] = xs[j - 1];
            xs[j - 1] = s;
        }
    return n;
}

static void test_shared_edge(double tolerance, size_t budget, const char *what, bool expect_refined)
{
    lgl_env env;
    lgl_env_defaults(&env);
    env.light[0].enabled = true;
    env.light[0].position[0] = 0.1, env.light[0].position[1] = 0.05, env.light[0].position[2] = 0.3;
    env.light[0].position[3] = 1;
    env.material[0].specular[0] = env.material[0].specular[1] = env.material[0].specular[2] = 1;
    env.material[0].shininess = expect_refined ? 60 : 0;
    if (!expect_refined) /* ambient and emission only: linear */
        env.light[0].diffuse[0] = env.light[0].diffuse[1] = env.light[0].diffuse[2] = 0,
        env.light[0].specular[0] = env.light[0].specular[1] = env.light[0].specular[2] = 0;
    env.local_viewer = true;
    lgl_plan plan;
    lgl_plan_compile(&plan, &env, LGL_PRECISION_FLOAT);
    lgl_refine_params p = {.tolerance = tolerance, .max_new = budget, .viewport = {0, 0, 1000, 1000},
                           .min_pixels = 0.5};
    for (int i = 0; i < 16; i++)
        p.mvp[i] = i % 5 == 0;
    /* the shared edge y = 0 from x -0.5 to 0.5, numbered differently */
    v3 up[3] = {{-0.5f, 0}, {0.5f, 0}, {0, 0.6f}}, down[3] = {{0.5f, 0}, {0, -0.6f}, {-0.5f, 0}};
    unsigned tri_up[3] = {0, 1, 2}, tri_down[3] = {2, 1, 0}; /* (-0.5,0) (0,-0.6) (0.5,0): ccw */
    lgl_refine_mesh a, b;
    lgl_refine_work *w = NULL;
    setup(&a, up, 3);
    setup(&b, down, 3);
    light_originals(&plan, &a);
    light_originals(&plan, &b);
    size_t na = lgl_refine(&w, &plan, &p, &a, tri_up, 1), nb = lgl_refine(&w, &plan, &p, &b, tri_down, 1);
    CHECK(na <= budget && nb <= budget, "%s: budget %zu, added %zu and %zu", what, budget, na, nb);
    CHECK(expect_refined ? na > 0 && nb > 0 : na == 0 && nb == 0, "%s: added %zu and %zu", what, na, nb);
    /* each parent tiled with its own winding */
    const lgl_refine_mesh *ms[2] = {&a, &b};
    for (int k = 0; k < 2; k++) {
        double area = 0;
        bool positive = true;
        for (size_t t = 0; t < ms[k]->pieces.n; t++) {
            const unsigned *v = ms[k]->pieces.v + 3 * t;
            double c = cross(ms[k]->data[0] + 4 * v[0], ms[k]->data[0] + 4 * v[1], ms[k]->data[0] + 4 * v[2]);
            area += c / 2;
            positive = positive && c > 0;
        }
        if (ms[k]->pieces.n)
            CHECK(positive && fabs(area - 0.3) < 1e-5, "%s: pieces of %d cover %.7f (0.3), all ccw %d", what, k,
                  area, positive);
    }
    if (a.pieces.n && b.pieces.n) {
        static double xa[8192], xb[8192];
        size_t ka = boundary_on(&a, -0.5f, 0.5f, 0, xa), kb = boundary_on(&b, -0.5f, 0.5f, 0, xb);
        bool same = ka == kb;
        for (size_t i = 0; same && i < ka; i++)
            same = xa[i] == xb[i];
        CHECK(same && ka > 2, "%s: the shared edge is split into %zu and %zu pieces, not the same", what, ka / 2,
              kb / 2);
        printf("%s: %zu and %zu vertices added, the shared edge in %zu pieces on both sides\n", what, na, nb, ka / 2);
    }
    lgl_refine_mesh_free(&a);
    lgl_refine_mesh_free(&b);
    lgl_refine_work_free(w);
}

/* The per-pixel colour at a point: the lit colour with the normal
 * interpolated and renormalized (the oracle's Phong shading), through
 * src/light. */
static void per_pixel(const lgl_plan *plan, const float *pos, const float *nrm, float *out)
{
    double l = sqrt((double)nrm[0] * nrm[0] + (double)nrm[1] * nrm[1] + (double)nrm[2] * nrm[2]);
    float x = pos[0], y = pos[1], z = pos[2], w = pos[3];
    float nx = (float)(nrm[0] / l), ny = (float)(nrm[1] / l), nz = (float)(nrm[2] / l);
    lgl_vertex_batch in = {.count = 1, .x = &x, .y = &y, .z = &z, .w = &w, .nx = &nx, .ny = &ny, .nz = &nz};
    lgl_lit_batch o = {.front = out};
    lgl_light_batch(plan, &in, &o);
}

/* Triangles of a few pixels, their normals 60 degrees apart and the
 * highlight between their vertices (the teapots' lid knobs): what reaches
 * the screen is the colour at the pixel centres, so every pixel centre the
 * two parents cover, drawn as the rasterizer would (the piece holding it,
 * its vertices' lit colours interpolated), must be within the tolerance of
 * the per-pixel colour there.  The shared edge runs along a row of pixel
 * centres.  At the half-pixel floor alone it was 11.9 levels off. */
static void test_pixel_centres(void)
{
    lgl_env env;
    lgl_env_defaults(&env);
    env.light[0].enabled = true; /* directional, infinite viewer: h = (0, 0, 1) */
    env.material[0].specular[0] = env.material[0].specular[1] = env.material[0].specular[2] = 1;
    env.material[0].shininess = 60;
    lgl_plan plan;
    lgl_plan_compile(&plan, &env, LGL_PRECISION_FLOAT);
    /* identity matrices, a 1000x1000 viewport: window = (ndc + 1) * 500 */
    lgl_refine_params p = {.tolerance = 2, .max_new = 100000, .viewport = {0, 0, 1000, 1000}, .min_pixels = 0.5,
                           .sample_pixels = 4};
    for (int i = 0; i < 16; i++)
        p.mvp[i] = i % 5 == 0;
    static const double win[4][2] = {{498.1, 500.5}, {501.3, 500.5}, {499.7, 502.9}, {499.7, 498.2}};
    static const float nrm[4][3] = {{-0.5f, 0, 0.866f}, {0.5f, 0, 0.866f}, {0, 0.5f, 0.866f}, {0, -0.5f, 0.866f}};
    lgl_refine_mesh m;
    memset(&m, 0, sizeof m);
    static const int width[3] = {4, 3, 4};
    m.nchannels = 3;
    memcpy(m.width, width, sizeof width);
    lgl_refine_reserve(&m, 4);
    for (size_t i = 0; i < 4; i++) {
        float pos[4] = {(float)(win[i][0] / 500 - 1), (float)(win[i][1] / 500 - 1), 0, 1}, col[4] = {1, 1, 1, 1};
        memcpy(m.data[0] + 4 * i, pos, sizeof pos);
        memcpy(m.data[1] + 3 * i, nrm[i], sizeof nrm[i]);
        memcpy(m.data[2] + 4 * i, col, sizeof col);
        per_pixel(&plan, pos, nrm[i], m.lit[0] + 4 * i);
    }
    m.nverts = 4;
    m.has_lit[0] = true;
    unsigned tris[6] = {0, 1, 2, 1, 0, 3};
    lgl_refine_work *w = NULL;
    size_t added = lgl_refine(&w, &plan, &p, &m, tris, 2);
    CHECK(added != (size_t)-1 && added > 0, "pixel centres: added %zu", added);
    int centres = 0;
    double worst = 0;
    for (int y = 497; y <= 503; y++)
        for (int x = 497; x <= 502; x++) {
            double px = x + 0.5, py = y + 0.5;
            const lgl_refine_tris *lists[2] = {&m.kept, &m.pieces};
            for (int l = 0; l < 2; l++)
                for (size_t t = 0; t < lists[l]->n; t++) {
                    const unsigned *v = lists[l]->v + 3 * t;
                    double X[3], Y[3];
                    for (int k = 0; k < 3; k++)
                        X[k] = (m.data[0][4 * v[k]] + 1.0) * 500, Y[k] = (m.data[0][4 * v[k] + 1] + 1.0) * 500;
                    double d = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
                    double b1 = ((px - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (py - Y[0])) / d;
                    double b2 = ((X[1] - X[0]) * (py - Y[0]) - (px - X[0]) * (Y[1] - Y[0])) / d, b0 = 1 - b1 - b2;
                    if (!(d != 0 && b0 >= -1e-9 && b1 >= -1e-9 && b2 >= -1e-9))
                        continue;
                    float pos[4] = {(float)(px / 500 - 1), (float)(py / 500 - 1), 0, 1}, n[3], want[4];
                    for (int k = 0; k < 3; k++) /* the parents' normal there, the per-pixel answer */
                        n[k] = 0;
                    const unsigned *par = py >= 500.5 ? tris : tris + 3;
                    double P[3][2] = {{win[par[0]][0], win[par[0]][1]}, {win[par[1]][0], win[par[1]][1]},
                                      {win[par[2]][0], win[par[2]][1]}};
                    double dp = (P[1][0] - P[0][0]) * (P[2][1] - P[0][1]) - (P[2][0] - P[0][0]) * (P[1][1] - P[0][1]);
                    double q1 = ((px - P[0][0]) * (P[2][1] - P[0][1]) - (P[2][0] - P[0][0]) * (py - P[0][1])) / dp;
                    double q2 = ((P[1][0] - P[0][0]) * (py - P[0][1]) - (px - P[0][0]) * (P[1][1] - P[0][1])) / dp;
                    double q[3] = {1 - q1 - q2, q1, q2};
                    for (int c = 0; c < 3; c++)
                        for (int k = 0; k < 3; k++)
                            n[k] += (float)(q[c] * nrm[par[c]][k]);
                    per_pixel(&plan, pos, n, want);
                    double got = b0 * m.lit[0][4 * v[0]] + b1 * m.lit[0][4 * v[1]] + b2 * m.lit[0][4 * v[2]];
                    worst = fmax(worst, fabs(got - want[0]) * 255);
                    centres++;
                    l = 2; /* the first piece holding it, as a rasterizer takes one */
                    break;
                }
        }
    CHECK(centres >= 8, "pixel centres: only %d covered", centres);
    CHECK(worst <= 2, "pixel centres: %d covered, the worst %.1f levels off the per-pixel colour (tolerance 2)",
          centres, worst);
    printf("pixel centres: %zu vertices added, %d pixel centres, the worst %.2f levels off\n", added, centres, worst);
    lgl_refine_mesh_free(&m);
    lgl_refine_work_free(w);
}

/* Whether pixel centre (px, py) lies in the closed triangle X, Y, or
 * within `slack` pixels of it. */
static bool holds_centre(const double *X, const double *Y, double px, double py, double slack)
{
    double d = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (d == 0)
        return false;
    for (int k = 0; k < 3; k++) {
        int a = k, b = (k + 1) % 3;
        double len = hypot(X[b] - X[a], Y[b] - Y[a]);
        double side = ((X[b] - X[a]) * (py - Y[a]) - (Y[b] - Y[a]) * (px - X[a])) * (d > 0 ? 1 : -1);
        if (side < -slack * len)
            return false;
    }
    return true;
}

/* With centres_only, the triangles refinement leaves out of every list
 * (src/refine/visible.c) must be ones no pixel centre is in: sub-pixel
 * triangles at random, under a highlight so that the others are refined,
 * each checked against every pixel centre near it.  Without it, none is
 * left out. */
static void test_unseen_triangles(void)
{
    lgl_env env;
    lgl_env_defaults(&env);
    env.light[0].enabled = true;
    env.material[0].specular[0] = env.material[0].specular[1] = env.material[0].specular[2] = 1;
    env.material[0].shininess = 60;
    lgl_plan plan;
    lgl_plan_compile(&plan, &env, LGL_PRECISION_FLOAT);
    enum { NTRI = 600 };
    static double X[3 * NTRI], Y[3 * NTRI];
    unsigned seed = 12345;
    for (int t = 0; t < NTRI; t++) {
        double cx = 480, cy = 480, size = 0.2 + 1.8 * (t % 7) / 6.0;
        for (int k = 0; k < 3; k++) {
            seed = seed * 1103515245u + 12345u;
            double u = (seed >> 8 & 0xffff) / 65536.0;
            seed = seed * 1103515245u + 12345u;
            double v = (seed >> 8 & 0xffff) / 65536.0;
            if (k == 0)
                cx += 40 * u, cy += 40 * v;
            X[3 * t + k] = cx + size * (u - 0.5), Y[3 * t + k] = cy + size * (v - 0.5);
        }
    }
    /* a centre exactly on a side, one exactly at a corner, one two steps of
     * llvmpipe's 1/256-pixel grid outside a side (snapping may bring it in) */
    double fixed[3][6] = {{600.2, 600.8, 600.5, 600.5, 600.5, 600.9},
                          {610.5, 610.9, 610.7, 610.5, 610.6, 610.95},
                          {620.2, 620.8, 620.5, 620.5 + 2.0 / 256, 620.5 + 2.0 / 256, 620.9}};
    for (int f = 0; f < 3; f++)
        for (int k = 0; k < 3; k++)
            X[3 * f + k] = fixed[f][k], Y[3 * f + k] = fixed[f][3 + k];
    for (int centres_only = 0; centres_only < 2; centres_only++) {
        lgl_refine_params p = {.tolerance = 2, .max_new = 100000, .viewport = {0, 0, 1000, 1000},
                               .min_pixels = 0.5, .sample_pixels = 4, .centres_only = centres_only};
        for (int i = 0; i < 16; i++)
            p.mvp[i] = i % 5 == 0;
        lgl_refine_mesh m;
        memset(&m, 0, sizeof m);
        static const int width[3] = {4, 3, 4};
        m.nchannels = 3;
        memcpy(m.width, width, sizeof width);
        lgl_refine_reserve(&m, 3 * NTRI);
        static unsigned tris[3 * NTRI];
        for (size_t i = 0; i < 3 * NTRI; i++) {
            float pos[4] = {(float)(X[i] / 500 - 1), (float)(Y[i] / 500 - 1), 0, 1}, col[4] = {1, 1, 1, 1};
            float nrm[3] = {(float)((X[i] - 500) / 60), (float)((Y[i] - 500) / 60), 1};
            memcpy(m.data[0] + 4 * i, pos, sizeof pos);
            memcpy(m.data[1] + 3 * i, nrm, sizeof nrm);
            memcpy(m.data[2] + 4 * i, col, sizeof col);
            per_pixel(&plan, pos, nrm, m.lit[0] + 4 * i);
            tris[i] = (unsigned)i;
        }
        m.nverts = 3 * NTRI;
        m.has_lit[0] = true;
        lgl_refine_work *w = NULL;
        size_t added = lgl_refine(&w, &plan, &p, &m, tris, NTRI);
        CHECK(added != (size_t)-1 && added > 0, "unseen triangles: added %zu", added);
        static bool listed[NTRI];
        memset(listed, 0, sizeof listed);
        const lgl_refine_tris *lists[2] = {&m.kept, &m.parents};
        for (int l = 0; l < 2; l++)
            for (size_t i = 0; i < lists[l]->n; i++)
                listed[lists[l]->v[3 * i] / 3] = true; /* each triangle has its own three vertices */
        int left_out = 0, wrong = 0;
        for (int t = 0; t < NTRI; t++) {
            if (listed[t])
                continue;
            left_out++;
            const double *tx = X + 3 * t, *ty = Y + 3 * t;
            for (int y = (int)fmin(fmin(ty[0], ty[1]), ty[2]) - 1; y <= (int)fmax(fmax(ty[0], ty[1]), ty[2]) + 1; y++)
                for (int x = (int)fmin(fmin(tx[0], tx[1]), tx[2]) - 1; x <= (int)fmax(fmax(tx[0], tx[1]), tx[2]) + 1;
                     x++)
                    if (holds_centre(tx, ty, x + 0.5, y + 0.5, 1.0 / 256)) { /* two steps of llvmpipe's grid */
                        if (wrong++ < 5)
                            fprintf(stderr, "  triangle %d left out holds pixel centre (%d.5, %d.5)\n", t, x, y);
                    }
        }
        CHECK(wrong == 0, "unseen triangles: %d pixel centres in triangles left out", wrong);
        CHECK(centres_only ? left_out > NTRI / 10 : left_out == 0, "unseen triangles: %d of %d left out (centres_only %d)",
              left_out, NTRI, centres_only);
        CHECK(listed[0] && listed[1] && listed[2], "unseen triangles: a centre on a side, at a corner, just outside: seen %d %d %d",
              listed[0], listed[1], listed[2]);
        printf("unseen triangles (centres_only %d): %d of %d left out, %zu vertices added\n", centres_only, left_out,
               NTRI, added);
        lgl_refine_mesh_free(&m);
        lgl_refine_work_free(w);
    }
}

int main(void)
{
    test_triangulate();
    test_shared_edge(2, 100000, "highlight", true);
    test_shared_edge(0.25, 100000, "highlight, tolerance 1/4", true);
    test_shared_edge(2, 40, "highlight, budget 40", true);
    test_shared_edge(2, 0, "budget 0", false);
    test_shared_edge(2, 100000, "linear lighting", false);
    test_pixel_centres();
    test_unseen_triangles();
    if (failures)
        fprintf(stderr, "%d failure(s)\n", failures);
    return failures != 0;
}
