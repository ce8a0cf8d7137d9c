/* sweep.c: seeded random combinations of every lighting feature (issue 5,
 * item 1), each on a grid of 110 vertices with random normals, drawn as
 * triangles in both windings so front and back colours are both seen.
 *
 * One seed fixes a whole case, so a failure is reproduced by its seed:
 *     litgl-conform sweep --seed N --count 1 --verbose
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "conf.h"

enum { GRID_X = 11, GRID_Y = 10 };

typedef struct tags {
    char *buf;
    size_t len, cap;
} tags;

static void tag(tags *t, const char *name)
{
    size_t n = strlen(name);
    if (t->len + n + 2 > t->cap)
        return;
    if (t->len)
        t->buf[t->len++] = ',';
    memcpy(t->buf + t->len, name, n + 1);
    t->len += n;
}

static float rf(cf_rng *r, double lo, double hi)
{
    return (float)cf_rng_range(r, lo, hi);
}

static void color(cf_rng *r, float c[4], double lo, double hi, bool outside)
{
    for (int k = 0; k < 3; k++)
        c[k] = outside ? rf(r, -0.5, 1.5) : rf(r, lo, hi);
    c[3] = rf(r, 0.2, 1.0);
}

static void random_unit(cf_rng *r, double v[3])
{
    double len;
    do {
        for (int k = 0; k < 3; k++)
            v[k] = cf_rng_range(r, -1, 1);
        len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    } while (len < 0.1 || len > 1);
    for (int k = 0; k < 3; k++)
        v[k] /= len;
}

/* A random rotation (axis-angle) and translation, column-major. */
static void random_rigid(cf_rng *r, float m[16])
{
    double a[3];
    random_unit(r, a);
    double th = cf_rng_range(r, -3.14159, 3.14159), c = cos(th), s = sin(th), t = 1 - c;
    double R[3][3] = {
        {t * a[0] * a[0] + c, t * a[0] * a[1] - s * a[2], t * a[0] * a[2] + s * a[1]},
        {t * a[0] * a[1] + s * a[2], t * a[1] * a[1] + c, t * a[1] * a[2] - s * a[0]},
        {t * a[0] * a[2] - s * a[1], t * a[1] * a[2] + s * a[0], t * a[2] * a[2] + c},
    };
    cf_identity(m);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m[4 * j + i] = (float)R[i][j];
    for (int i = 0; i < 3; i++)
        m[12 + i] = rf(r, -2, 2);
}

/* Express an eye-space point (w = 1) or direction (w = 0) in the space of
 * the rigid transform m (the inverse: R^T (p - t w)). */
static void to_light_space(const float m[16], const double eye[4], float out[4])
{
    double q[3];
    for (int i = 0; i < 3; i++)
        q[i] = eye[i] - m[12 + i] * eye[3];
    for (int j = 0; j < 3; j++)
        out[j] = (float)(m[4 * j + 0] * q[0] + m[4 * j + 1] * q[1] + m[4 * j + 2] * q[2]);
    out[3] = (float)eye[3];
}

static const double center[3] = {0, 0, -3}; /* the grid's centre in eye space */

static void random_light(cf_rng *r, cf_light *l, const float light_mv[16], bool outside, tags *t)
{
    l->on = true;
    color(r, l->ambient, 0, 0.3, outside);
    color(r, l->diffuse, 0, 1, outside);
    color(r, l->specular, 0, 1, outside);
    double dir[3], P[4];
    random_unit(r, dir);
    bool directional = cf_rng_chance(r, 0.4);
    if (directional) {
        double k = cf_rng_range(r, 0.5, 3);
        P[0] = dir[0] * k, P[1] = dir[1] * k, P[2] = dir[2] * k, P[3] = 0;
        tag(t, "directional");
    } else {
        double dist = cf_rng_range(r, 0.3, 6);
        for (int i = 0; i < 3; i++)
            P[i] = center[i] + dir[i] * dist;
        P[3] = 1;
        tag(t, "positional");
    }
    to_light_space(light_mv, P, l->position);
    if (!directional && cf_rng_chance(r, 0.2)) {
        float w = cf_rng_chance(r, 0.5) ? 2.0f : 0.5f; /* the same point, another w */
        for (int i = 0; i < 4; i++)
            l->position[i] *= w;
        tag(t, "light-w-not-1");
    }
    if (!directional && cf_rng_chance(r, 0.5)) {
        l->attenuation[0] = cf_rng_chance(r, 0.2) ? 0.0f : rf(r, 0.2, 2);
        l->attenuation[1] = cf_rng_chance(r, 0.5) ? 0.0f : rf(r, 0, 1);
        l->attenuation[2] = cf_rng_chance(r, 0.5) ? 0.0f : rf(r, 0, 0.5);
        if (l->attenuation[0] == 0 && l->attenuation[1] == 0 && l->attenuation[2] == 0)
            l->attenuation[2] = 0.1f;
        tag(t, l->attenuation[0] == 0 ? "attenuation-k0-0" : "attenuation");
    }
    if (cf_rng_chance(r, 0.5)) {
        int pick = cf_rng_int(r, 20);
        l->spot_cutoff = pick < 2 ? 0.0f : pick < 7 ? 90.0f : rf(r, 5, 89);
        static const float exps[3] = {0, 1, 128};
        int e = cf_rng_int(r, 4);
        l->spot_exponent = e < 3 ? exps[e] : rf(r, 0, 128);
        double s[4];
        if (directional) {
            random_unit(r, s);
        } else {
            double noise[3];
            random_unit(r, noise);
            for (int i = 0; i < 3; i++)
                s[i] = center[i] - P[i] + noise[i] * cf_rng_range(r, 0, 1.5);
        }
        s[3] = 0;
        float sl[4];
        to_light_space(light_mv, s, sl);
        memcpy(l->spot_direction, sl, sizeof l->spot_direction);
        tag(t, "spot");
        tag(t, l->spot_cutoff == 0 ? "spot-cutoff-0" : l->spot_cutoff == 90 ? "spot-cutoff-90" : "spot-cutoff-other");
        tag(t, e == 0 ? "spot-exp-0" : e == 1 ? "spot-exp-1" : e == 2 ? "spot-exp-128" : "spot-exp-other");
    }
}

static void random_material(cf_rng *r, cf_material *m, bool outside, tags *t, const char *face)
{
    color(r, m->emission, 0, 0.2, outside);
    color(r, m->ambient, 0, 1, outside);
    color(r, m->diffuse, 0, 1, outside);
    color(r, m->specular, 0, 1, outside);
    /* 0, 1 and 128 each, else anything in between.  Shininess 0 is rarer:
     * with a spot or attenuated light Mesa departs on it (shininess0-*),
     * and those vertices leave the Mesa comparison. */
    static const float shin[3] = {0, 1, 128};
    double u = cf_rng_unit(r);
    int k = u < 0.08 ? 0 : u < 0.3 ? 1 : u < 0.55 ? 2 : 3;
    m->shininess = k < 3 ? shin[k] : rf(r, 0, 128);
    char name[48];
    snprintf(name, sizeof name, "%s-shininess-%s", face, k == 0 ? "0" : k == 1 ? "1" : k == 2 ? "128" : "other");
    tag(t, name);
}

static void scale_mv(cf_rng *r, float mv[16], tags *t)
{
    float S[16], Rz[16], T[16], tmp[16];
    cf_identity(S);
    cf_identity(Rz);
    cf_identity(T);
    int kind = cf_rng_int(r, 10);
    if (kind < 4) {
        tag(t, "mv-unscaled");
    } else if (kind < 7) {
        float k = rf(r, 0.3, 3);
        S[0] = S[5] = S[10] = k;
        tag(t, "mv-uniform-scale");
    } else {
        S[0] = rf(r, 0.6, 1.8);
        S[5] = rf(r, 0.6, 1.8);
        S[10] = rf(r, 0.3, 3);
        tag(t, "mv-nonuniform-scale");
    }
    double th = cf_rng_range(r, -3.14159, 3.14159);
    Rz[0] = Rz[5] = (float)cos(th);
    Rz[1] = (float)sin(th);
    Rz[4] = -Rz[1];
    T[14] = -3;
    cf_mat_mul(tmp, Rz, S);
    cf_mat_mul(mv, T, tmp);
}

static void grid_mesh(cf_rng *r, cf_mesh *m, bool unnormalized, bool color_outside)
{
    cf_mesh_alloc(m, GRID_X * GRID_Y, 2 * (GRID_X - 1) * (GRID_Y - 1));
    for (int j = 0; j < GRID_Y; j++)
        for (int i = 0; i < GRID_X; i++) {
            size_t v = (size_t)(j * GRID_X + i);
            float *p = m->pos + 4 * v, *n = m->nrm + 3 * v, *c = m->col + 4 * v;
            p[0] = (float)((i - 5) * 0.2 + cf_rng_range(r, -0.03, 0.03));
            p[1] = (float)((j - 4.5) * 0.2 + cf_rng_range(r, -0.03, 0.03));
            p[2] = rf(r, -0.4, 0.4);
            p[3] = 1;
            double d[3];
            random_unit(r, d);
            double len = unnormalized ? cf_rng_range(r, 0.3, 3) : 1;
            for (int k = 0; k < 3; k++)
                n[k] = (float)(d[k] * len);
            for (int k = 0; k < 4; k++)
                c[k] = color_outside && k < 3 ? rf(r, -0.3, 1.3) : rf(r, 0, 1);
        }
    size_t t = 0;
    for (int j = 0; j + 1 < GRID_Y; j++)
        for (int i = 0; i + 1 < GRID_X; i++) {
            unsigned a = (unsigned)(j * GRID_X + i), b = a + 1, c = a + GRID_X, d = c + 1;
            unsigned tri[6] = {a, b, c, b, d, c};
            memcpy(m->idx + 3 * t, tri, sizeof tri);
            t += 2;
        }
}

void cf_sweep_case(uint64_t seed, cf_case *c, char *features, size_t flen)
{
    cf_rng r;
    cf_rng_seed(&r, seed);
    tags t = {features, 0, flen};
    features[0] = '\0';
    memset(c, 0, sizeof *c);
    snprintf(c->name, sizeof c->name, "sweep seed %llu", (unsigned long long)seed);
    cf_state *s = &c->st;
    cf_state_defaults(s);
    bool outside = cf_rng_chance(&r, 0.25);
    if (outside)
        tag(&t, "colors-outside-0-1");
    if (cf_rng_chance(&r, 0.5)) {
        random_rigid(&r, s->light_mv);
        tag(&t, "light-modelview");
    }
    int nl = 1 + cf_rng_int(&r, 8);
    char name[32];
    snprintf(name, sizeof name, "lights-%d", nl);
    tag(&t, name);
    int order[CF_LIGHTS];
    for (int i = 0; i < CF_LIGHTS; i++)
        order[i] = i;
    for (int i = CF_LIGHTS - 1; i > 0; i--) {
        int j = cf_rng_int(&r, i + 1), x = order[i];
        order[i] = order[j];
        order[j] = x;
    }
    for (int i = 0; i < CF_LIGHTS; i++)
        s->light[i].on = false;
    for (int i = 0; i < nl; i++)
        random_light(&r, &s->light[order[i]], s->light_mv, outside, &t);
    random_material(&r, &s->material[0], outside, &t, "front");
    random_material(&r, &s->material[1], outside, &t, "back");
    color(&r, s->scene_ambient, 0, 0.4, outside);
    s->local_viewer = cf_rng_chance(&r, 0.5);
    s->two_side = cf_rng_chance(&r, 0.5);
    s->separate_specular = cf_rng_chance(&r, 0.3);
    tag(&t, s->local_viewer ? "local-viewer" : "infinite-viewer");
    tag(&t, s->two_side ? "two-sided" : "one-sided");
    if (s->separate_specular)
        tag(&t, "separate-specular");
    if (cf_rng_chance(&r, 0.4)) {
        static const GLenum faces[3] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
        static const GLenum modes[5] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
        s->color_material = true;
        s->cm_face = faces[cf_rng_int(&r, 3)];
        s->cm_mode = modes[cf_rng_int(&r, 5)];
        snprintf(name, sizeof name, "cm-%s-%s", cf_enum_name(s->cm_mode) + 3, cf_enum_name(s->cm_face) + 3);
        tag(&t, "color-material");
        tag(&t, name);
    }
    c->per_vertex_color = s->color_material ? !cf_rng_chance(&r, 0.1) : cf_rng_chance(&r, 0.5);
    if (s->color_material && !c->per_vertex_color)
        tag(&t, "cm-without-vertex-colors");
    int nr = cf_rng_int(&r, 4);
    s->normalize = nr & 1;
    s->rescale = nr & 2;
    tag(&t, nr == 0 ? "raw-normals" : nr == 1 ? "normalize" : nr == 2 ? "rescale" : "normalize+rescale");
    scale_mv(&r, s->mv, &t);
    bool unnormalized = cf_rng_chance(&r, 0.3);
    bool vcolor_outside = c->per_vertex_color && cf_rng_chance(&r, 0.1);
    if (unnormalized)
        tag(&t, "non-unit-normals");
    if (vcolor_outside)
        tag(&t, "vertex-colors-outside-0-1");
    grid_mesh(&r, &c->mesh, unnormalized, vcolor_outside);
    c->path = (enum cf_path)cf_rng_int(&r, 3);
    static const char *paths[3] = {"path-elements", "path-arrays", "path-immediate"};
    tag(&t, paths[c->path]);
    c->prim = CF_TRIANGLES;
}

/* ---- the command --------------------------------------------------------- */

static void dump_vertices(const cf_case *c, const cf_colors *lit, const cf_colors *mesa)
{
    lgl_env env;
    cf_state_env(&c->st, &env);
    for (size_t i = 0; i < c->mesh.n; i++)
        for (int f = 0; f < 2; f++) {
            if (lit->seen[i][f] != mesa->seen[i][f])
                fprintf(stderr, "  vertex %3zu %s: seen by %s only\n", i, f ? "back " : "front",
                        lit->seen[i][f] ? "litgl" : "Mesa");
            if (!lit->seen[i][f] || !mesa->seen[i][f])
                continue;
            double d = 0;
            for (int k = 0; k < 4; k++)
                d = fmax(d, fabs((double)lit->rgba[i][f][k] - mesa->rgba[i][f][k]));
            if (d * 255 <= 1)
                continue;
            const float *col = c->per_vertex_color ? c->mesh.col + 4 * i : (const float[4]){1, 1, 1, 1};
            cf_truth t;
            cf_truth_eval(&c->st, c->mesh.pos + 4 * i, c->mesh.nrm + 3 * i, col, &t);
            const double *tw = f && c->st.two_side ? t.back : t.front;
            fprintf(stderr,
                    "  vertex %3zu %s: litgl %.4f %.4f %.4f %.4f  mesa %.4f %.4f %.4f %.4f  truth %.4f %.4f %.4f "
                    "%.4f  (margin %.2g, departs %u)\n",
                    i, f ? "back " : "front", lit->rgba[i][f][0], lit->rgba[i][f][1], lit->rgba[i][f][2],
                    lit->rgba[i][f][3], mesa->rgba[i][f][0], mesa->rgba[i][f][1], mesa->rgba[i][f][2],
                    mesa->rgba[i][f][3], tw[0], tw[1], tw[2], tw[3], t.margin[f && c->st.two_side],
                    t.departs[f && c->st.two_side]);
        }
}

/* One case with Phong's specular (--phong): Mesa has no such model, so
 * litgl (float and double) is compared with its double reference and with
 * the truth evaluator only, and the colour sum with the truth. */
static int phong_case(unsigned long long seed)
{
    cf_case c;
    char buf[2048];
    cf_sweep_case(seed, &c, buf, sizeof buf);
    c.st.phong = cf_phong = true;
    cf_colors lit, dbl;
    if (cf_render_colors(&c, CF_LITGL_FLOAT, &lit) || cf_render_colors(&c, CF_LITGL_DOUBLE, &dbl)) {
        fprintf(stderr, "litgl-conform: cannot render seed %llu\n", seed);
        return 1;
    }
    cf_stats s_ref, s_truth, s_dbl;
    cf_compare_ref(&c, &lit, CF_REF_LGL, false, &s_ref);
    cf_compare_ref(&c, &lit, CF_REF_TRUTH, false, &s_truth);
    cf_compare_ref(&c, &dbl, CF_REF_TRUTH, false, &s_dbl);
    printf("{\"kind\": \"sweep-phong\", \"seed\": %llu, \"vertices\": %zu, \"features\": ", seed, c.mesh.n);
    cf_json_string(stdout, buf);
    printf(", \"gl_error\": %u, \"nonfinite\": %zu, \"unmatched\": %zu, \"spread\": %.4f, ", lit.error,
           lit.nonfinite + dbl.nonfinite, lit.unmatched + dbl.unmatched, fmax(lit.spread, dbl.spread) * 255);
    cf_stats_json(stdout, "litgl_vs_reference", &s_ref);
    printf(", ");
    cf_stats_json(stdout, "litgl_vs_truth", &s_truth);
    printf(", ");
    cf_stats_json(stdout, "double_vs_truth", &s_dbl);
    if (c.st.separate_specular) {
        int (*pl)[3] = calloc(c.mesh.n, sizeof *pl);
        cf_stats s_px;
        cf_render_pixels(&c, CF_LITGL_FLOAT, pl);
        cf_compare_pixels(&c, pl, NULL, false, &s_px);
        printf(", ");
        cf_stats_json(stdout, "colorsum_vs_truth", &s_px);
        free(pl);
    }
    printf("}\n");
    fflush(stdout);
    cf_colors_free(&lit);
    cf_colors_free(&dbl);
    cf_mesh_free(&c.mesh);
    return 0;
}

int cf_cmd_sweep(int argc, char **argv)
{
    unsigned long long seed = 1, count = 1;
    bool verbose = false, with_double = true, mesa_first = false, phong = false;
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--seed") && i + 1 < argc)
            seed = strtoull(argv[++i], NULL, 10);
        else if (!strcmp(argv[i], "--count") && i + 1 < argc)
            count = strtoull(argv[++i], NULL, 10);
        else if (!strcmp(argv[i], "--verbose"))
            verbose = true;
        else if (!strcmp(argv[i], "--no-double"))
            with_double = false;
        else if (!strcmp(argv[i], "--mesa-first"))
            mesa_first = true;
        else if (!strcmp(argv[i], "--phong"))
            phong = true;
        else {
            fprintf(stderr, "litgl-conform sweep: unknown argument %s\n", argv[i]);
            return 2;
        }
    }
    for (unsigned long long k = 0; phong && k < count; k++) {
        if (phong_case(seed + k))
            return 1;
        cf_progress("sweep", (size_t)(k + 1), (size_t)count);
    }
    for (unsigned long long k = 0; !phong && k < count; k++) {
        char features[2048];
        cf_case c;
        cf_sweep_case(seed + k, &c, features, sizeof features);
        cf_colors lit, mesa, dbl;
        int bad = mesa_first ? cf_render_colors(&c, CF_MESA, &mesa) || cf_render_colors(&c, CF_LITGL_FLOAT, &lit)
                             : cf_render_colors(&c, CF_LITGL_FLOAT, &lit) || cf_render_colors(&c, CF_MESA, &mesa);
        if (bad) {
            fprintf(stderr, "litgl-conform: cannot render seed %llu\n", seed + k);
            return 1;
        }
        memset(&dbl, 0, sizeof dbl);
        if (with_double)
            cf_render_colors(&c, CF_LITGL_DOUBLE, &dbl);
        cf_stats s_mesa, s_mesa_all, s_ref, s_truth, s_mesa_truth, s_dbl;
        cf_compare_colors(&c, &lit, &mesa, true, &s_mesa);
        cf_compare_colors(&c, &lit, &mesa, false, &s_mesa_all);
        cf_compare_ref(&c, &lit, CF_REF_LGL, false, &s_ref);
        cf_compare_ref(&c, &lit, CF_REF_TRUTH, false, &s_truth);
        cf_compare_ref(&c, &mesa, CF_REF_TRUTH, false, &s_mesa_truth);
        printf("{\"kind\": \"sweep\", \"seed\": %llu, \"vertices\": %zu, \"features\": ", seed + k, c.mesh.n);
        cf_json_string(stdout, features);
        printf(", \"renderer\": ");
        cf_json_string(stdout, cf_renderer());
        printf(", \"gl_error\": %u, \"nonfinite\": %zu, \"mesa_nonfinite\": %zu, \"unmatched\": %zu, "
               "\"spread\": %.4f, \"mesa_spread\": %.4f, ",
               lit.error, lit.nonfinite + dbl.nonfinite, mesa.nonfinite, lit.unmatched + mesa.unmatched,
               fmax(lit.spread, dbl.spread) * 255, mesa.spread * 255);
        cf_stats_json(stdout, "litgl_vs_mesa", &s_mesa);
        printf(", ");
        cf_stats_json(stdout, "litgl_vs_mesa_all", &s_mesa_all);
        printf(", ");
        cf_stats_json(stdout, "litgl_vs_reference", &s_ref);
        printf(", ");
        cf_stats_json(stdout, "litgl_vs_truth", &s_truth);
        printf(", ");
        cf_stats_json(stdout, "mesa_vs_truth", &s_mesa_truth);
        if (with_double) {
            cf_compare_ref(&c, &dbl, CF_REF_TRUTH, false, &s_dbl);
            printf(", ");
            cf_stats_json(stdout, "double_vs_truth", &s_dbl);
        }
        if (c.st.separate_specular) {
            /* Feedback shows the primary colour only: the secondary is
             * checked in the colour sum of one-pixel points. */
            int (*pl)[3] = calloc(c.mesh.n, sizeof *pl), (*pm)[3] = calloc(c.mesh.n, sizeof *pm);
            cf_stats s_px_mesa, s_px_truth;
            cf_render_pixels(&c, CF_LITGL_FLOAT, pl);
            cf_render_pixels(&c, CF_MESA, pm);
            cf_compare_pixels(&c, pl, pm, true, &s_px_mesa);
            cf_compare_pixels(&c, pl, NULL, false, &s_px_truth);
            printf(", ");
            cf_stats_json(stdout, "colorsum_vs_mesa", &s_px_mesa);
            printf(", ");
            cf_stats_json(stdout, "colorsum_vs_truth", &s_px_truth);
            free(pl);
            free(pm);
        }
        printf("}\n");
        fflush(stdout);
        if (verbose) {
            fprintf(stderr, "seed %llu: %s\n", seed + k, features);
            dump_vertices(&c, &lit, &mesa);
        }
        cf_colors_free(&lit);
        cf_colors_free(&mesa);
        cf_colors_free(&dbl);
        cf_mesh_free(&c.mesh);
        cf_progress("sweep", (size_t)(k + 1), (size_t)count);
    }
    return 0;
}
