/* lgl_plan_update against lgl_plan_compile: a plan kept up to date through
 * a random walk of state changes (translations, rotations, scales,
 * materials -- including ones that switch a light's specular term or its
 * whole contribution off and on --, light parameters, enables, the light
 * model, precision) must equal, bit for bit, the plan compiled from
 * scratch after every step: the same compiled numbers and shape, and the
 * same lit colours for a batch of vertices. */
#include "test_util.h"

enum { VERTS = 37 };

static float xs[VERTS], ys[VERTS], zs[VERTS], ws[VERTS], nxs[VERTS], nys[VERTS], nzs[VERTS];
static float rs[VERTS], gs[VERTS], bs[VERTS], as[VERTS];

static void make_vertices(void)
{
    for (int i = 0; i < VERTS; i++) {
        xs[i] = (float)rng_uniform(-2, 2), ys[i] = (float)rng_uniform(-2, 2), zs[i] = (float)rng_uniform(-2, 2);
        ws[i] = 1.0f;
        nxs[i] = (float)rng_uniform(-1, 1), nys[i] = (float)rng_uniform(-1, 1), nzs[i] = (float)rng_uniform(-1, 1);
        rs[i] = (float)rng_uniform(0, 1), gs[i] = (float)rng_uniform(0, 1), bs[i] = (float)rng_uniform(0, 1);
        as[i] = (float)rng_uniform(0, 1);
    }
}

static void light_all(const lgl_plan *p, float out[4][VERTS * 4])
{
    lgl_vertex_batch in = {.count = VERTS, .x = xs, .y = ys, .z = zs, .w = ws, .nx = nxs, .ny = nys, .nz = nzs,
                           .r = rs, .g = gs, .b = bs, .a = as};
    memset(out, 0, 4 * VERTS * 4 * sizeof(float));
    lgl_lit_batch o = {.front = out[0],
                       .front_secondary = p->produces_secondary ? out[1] : NULL,
                       .back = p->produces_back ? out[2] : NULL,
                       .back_secondary = p->produces_back && p->produces_secondary ? out[3] : NULL};
    lgl_light_batch(p, &in, &o);
}

static void mat_mult(double m[16], const double r[16])
{
    double t[16];
    for (int c = 0; c < 4; c++)
        for (int row = 0; row < 4; row++)
            t[c * 4 + row] = m[row] * r[c * 4] + m[4 + row] * r[c * 4 + 1] + m[8 + row] * r[c * 4 + 2] +
                             m[12 + row] * r[c * 4 + 3];
    memcpy(m, t, sizeof t);
}

static void random_colour(double c[4], bool maybe_zero)
{
    bool zero = maybe_zero && rng_int(3) == 0;
    for (int k = 0; k < 3; k++)
        c[k] = zero ? 0.0 : rng_uniform(0, 1);
    c[3] = rng_uniform(0, 1);
}

/* One random state change; returns its name. */
static const char *step(lgl_env *e, enum lgl_precision *prec)
{
    double m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    int i = rng_int(LGL_MAX_LIGHTS);
    switch (rng_int(14)) {
    case 0: case 1: case 2:
        m[12] = rng_uniform(-3, 3), m[13] = rng_uniform(-3, 3), m[14] = rng_uniform(-3, 3);
        mat_mult(e->modelview, m);
        return "translate";
    case 3: case 4: {
        double a = rng_uniform(0, 6.28), c = cos(a), s = sin(a);
        m[0] = c, m[1] = s, m[4] = -s, m[5] = c;
        mat_mult(e->modelview, m);
        return "rotate";
    }
    case 5:
        m[0] = rng_uniform(0.1, 3), m[5] = rng_uniform(0.1, 3), m[10] = rng_int(8) == 0 ? 0.0 : rng_uniform(0.1, 3);
        mat_mult(e->modelview, m);
        return "scale (sometimes singular)";
    case 6: case 7:
        random_colour(e->material[rng_int(2)].diffuse, true);
        random_colour(e->material[rng_int(2)].ambient, true);
        return "material ambient and diffuse";
    case 8:
        random_colour(e->material[rng_int(2)].specular, true);
        e->material[rng_int(2)].shininess = rng_int(3) == 0 ? 0.0 : rng_uniform(0, 128);
        random_colour(e->material[rng_int(2)].emission, true);
        return "material specular, shininess, emission";
    case 9:
        e->light[i].enabled = !e->light[i].enabled;
        return "light enable";
    case 10:
        random_colour(e->light[i].diffuse, true);
        random_colour(e->light[i].specular, true);
        random_colour(e->light[i].ambient, true);
        return "light colours";
    case 11:
        e->light[i].position[0] = rng_uniform(-5, 5), e->light[i].position[3] = rng_int(2);
        e->light[i].attenuation[rng_int(3)] = rng_uniform(0, 1);
        e->light[i].spot_cutoff = rng_int(2) ? 180.0 : rng_uniform(0, 90);
        return "light geometry";
    case 12:
        e->two_side = rng_int(2), e->local_viewer = rng_int(2), e->separate_specular = rng_int(2);
        e->normalize = rng_int(2), e->rescale_normal = rng_int(2);
        e->color_material = rng_int(2), e->cm_faces = 1 + rng_int(3), e->cm_mode = (enum lgl_cm_mode)rng_int(5);
        random_colour(e->scene_ambient, true);
        return "light model and enables";
    default:
        *prec = (enum lgl_precision)rng_int(3);
        return "precision";
    }
}

int main(void)
{
    rng_state = test_seed(0x5eed12);
    make_vertices();
    lgl_env e;
    lgl_env_defaults(&e);
    e.light[1].enabled = true;
    e.light[0].enabled = true;
    enum lgl_precision prec = LGL_PRECISION_FLOAT;
    static lgl_plan kept, fresh;
    memset(&kept, 0, sizeof kept);
    static float got[4][VERTS * 4], want[4][VERTS * 4];
    for (int n = 0; n < 4000; n++) {
        const char *what = step(&e, &prec);
        lgl_plan_update(&kept, &e, prec);
        lgl_plan_compile(&fresh, &e, prec);
        char msg[160];
        snprintf(msg, sizeof msg, "step %d (%s): the kept plan's numbers are the compiled plan's", n, what);
        check_true(memcmp(&kept.priv.f, &fresh.priv.f, sizeof fresh.priv.f) == 0 &&
                       memcmp(&kept.priv.d, &fresh.priv.d, sizeof fresh.priv.d) == 0,
                   msg);
        snprintf(msg, sizeof msg, "step %d (%s): the kept plan's shape is the compiled plan's", n, what);
        check_true(lgl_plan_bits(&kept) == lgl_plan_bits(&fresh) &&
                       lgl_plan_kernel_bits(&kept) == lgl_plan_kernel_bits(&fresh) &&
                       kept.priv.light_count == fresh.priv.light_count &&
                       kept.produces_back == fresh.produces_back &&
                       kept.produces_secondary == fresh.produces_secondary,
                   msg);
        for (int l = 0; l < LGL_MAX_LIGHTS; l++)
            check_true(lgl_plan_light_bits(&kept, l) == lgl_plan_light_bits(&fresh, l) &&
                           lgl_plan_light_variant(&kept, l) == lgl_plan_light_variant(&fresh, l),
                       "light bits and variant");
        light_all(&kept, got);
        light_all(&fresh, want);
        snprintf(msg, sizeof msg, "step %d (%s): the same lit colours", n, what);
        check_true(memcmp(got, want, sizeof got) == 0, msg);
        if (test_failures > 20)
            break;
    }
    return test_finish("plan_update");
}
