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

int main(void)
{
    test_triangulate();
    test_shared_edge(2, 100000, "highlight", true);
    test_shared_edge(0.25, 100000, "highlight, tolerance 1/4", true);
    test_shared_edge(2, 40, "highlight, budget 40", true);
    test_shared_edge(2, 0, "budget 0", false);
    test_shared_edge(2, 100000, "linear lighting", false);
    if (failures)
        fprintf(stderr, "%d failure(s)\n", failures);
    return failures != 0;
}
