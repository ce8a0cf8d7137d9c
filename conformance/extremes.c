/* extremes.c: the extremes suite (issue 5, item 5).  Every row of the
 * policy table in lighting.md and beyond, each a small set of points lit
 * through litgl (GL_FEEDBACK, float and double precision) and through the
 * light core directly (lgl_light_batch, float and double plans), against
 * the truth evaluator; the count of NaN or Inf outputs must be 0.  Mesa's
 * answer (this process's driver) is recorded beside it.
 *
 * Inputs the GL validates (glMaterial GL_SHININESS, the spot parameters,
 * attenuation) may be rejected with GL_INVALID_VALUE: the row then expects
 * the state left as it was, and says which happened.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "conf.h"

#define TOL 2.0 /* levels */

typedef struct row {
    char name[96];
    char policy[200];
    cf_case c;
    const char *known_bug; /* a litgl defect already reported: shown, not counted */
    bool validated; /* a parameter GL may reject: see apply_validation */
    int v_light;    /* which light / face / parameter was sent out of range */
    int v_what;     /* 0 shininess (face v_light), 1 exponent, 2 cutoff, 3 k0, 4 k1, 5 k2 */
    float v_value;
} row;

static void set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a, d[1] = b, d[2] = c, d[3] = e;
}

/* The base: 26 points on a sphere of radius 0.8 about (0,0,-3), normals
 * outward; a white directional light and a coloured positional one;
 * a specular material. */
static void base(row *r, const char *name, const char *policy)
{
    memset(r, 0, sizeof *r);
    snprintf(r->name, sizeof r->name, "%s", name);
    snprintf(r->policy, sizeof r->policy, "%s", policy);
    cf_case *c = &r->c;
    snprintf(c->name, sizeof c->name, "extreme: %s", name);
    cf_state_defaults(&c->st);
    cf_state *s = &c->st;
    s->light[0].on = true;
    set4(s->light[0].position, 1, 1, 1, 0);
    s->light[1].on = true;
    set4(s->light[1].position, 2, 2, 0, 1);
    set4(s->light[1].diffuse, 0.6f, 0.4f, 0.3f, 1);
    set4(s->light[1].specular, 0.5f, 0.5f, 0.5f, 1);
    set4(s->light[1].ambient, 0.1f, 0.1f, 0.1f, 1);
    for (int f = 0; f < 2; f++) {
        set4(s->material[f].specular, 0.5f, 0.5f, 0.5f, 1);
        s->material[f].shininess = 20;
    }
    cf_mesh_alloc(&c->mesh, 26, 0);
    size_t k = 0;
    for (int x = -1; x <= 1; x++)
        for (int y = -1; y <= 1; y++)
            for (int z = -1; z <= 1; z++) {
                if (!x && !y && !z)
                    continue;
                double len = sqrt((double)(x * x + y * y + z * z));
                float n[3] = {(float)(x / len), (float)(y / len), (float)(z / len)};
                memcpy(c->mesh.nrm + 3 * k, n, sizeof n);
                set4(c->mesh.pos + 4 * k, 0.8f * n[0], 0.8f * n[1], -3 + 0.8f * n[2], 1);
                set4(c->mesh.col + 4 * k, 0.5f + 0.4f * n[0], 0.5f + 0.4f * n[1], 0.5f - 0.4f * n[2], 1);
                k++;
            }
    c->prim = CF_POINTS;
    c->path = CF_IMMEDIATE;
}

static void scale_normals(cf_case *c, float k)
{
    for (size_t i = 0; i < 3 * c->mesh.n; i++)
        c->mesh.nrm[i] *= k;
}

/* Scale the modelview about the origin and move the points so that their
 * eye positions stay where they were: lighting then changes only through
 * the normal transform, the case being checked. */
static void scale_mv(cf_case *c, float sx, float sy, float sz)
{
    c->st.mv[0] = sx, c->st.mv[5] = sy, c->st.mv[10] = sz;
    for (size_t i = 0; i < c->mesh.n; i++) {
        c->mesh.pos[4 * i] /= sx;
        c->mesh.pos[4 * i + 1] /= sy;
        c->mesh.pos[4 * i + 2] /= sz;
    }
}

/* ---- the rows -------------------------------------------------------------- */

enum { MAX_ROWS = 160 };

static int build_rows(row *rows)
{
    int n = 0;
    row *r;
    char name[96];

    static const struct {
        float k;
        bool normalize;
        const char *label, *policy;
    } normals[] = {
        {1e30f, true, "normals x1e30, GL_NORMALIZE", "the unit normal (scale before normalizing)"},
        {1e-30f, true, "normals x1e-30, GL_NORMALIZE", "the unit normal"},
        {1e-40f, true, "denormal normals (x1e-40), GL_NORMALIZE", "the unit normal"},
        {1e30f, false, "normals x1e30, no normalize", "the equation as written: saturated terms"},
        {1e-40f, false, "denormal normals, no normalize", "the equation as written: diffuse and specular ~0"},
        {0.0f, true, "zero normal, GL_NORMALIZE", "zero vector: no diffuse, no specular"},
        {0.0f, false, "zero normal, no normalize", "zero vector: no diffuse, no specular"},
    };
    for (size_t i = 0; i < sizeof normals / sizeof normals[0]; i++) {
        r = &rows[n++];
        base(r, normals[i].label, normals[i].policy);
        r->c.st.normalize = normals[i].normalize;
        scale_normals(&r->c, normals[i].k);
    }

    static const struct {
        float k;
        int mode; /* 0 none, 1 normalize, 2 rescale */
    } scales[] = {{1e20f, 1}, {1e-20f, 1}, {1e19f, 2}, {1e-19f, 2}, {1e6f, 0}, {1e6f, 1}, {1e6f, 2},
                  {1e-6f, 0}, {1e-6f, 1}, {1e-6f, 2}};
    static const char *modes[3] = {"no normalize", "GL_NORMALIZE", "GL_RESCALE_NORMAL"};
    for (size_t i = 0; i < sizeof scales / sizeof scales[0]; i++) {
        r = &rows[n++];
        snprintf(name, sizeof name, "modelview x%g, %s", (double)scales[i].k, modes[scales[i].mode]);
        base(r, name, scales[i].mode ? "the unit normal" : "the equation as written (normal scaled by 1/k)");
        r->c.st.normalize = scales[i].mode == 1;
        r->c.st.rescale = scales[i].mode == 2;
        scale_mv(&r->c, scales[i].k, scales[i].k, scales[i].k);
    }
    static const float nonuniform[3][3] = {{1, 1e3f, 1e-3f}, {1e6f, 1, 1}, {1e-20f, 1e20f, 1}};
    for (int i = 0; i < 3; i++)
        for (int mode = 0; mode < 3; mode++) {
            r = &rows[n++];
            snprintf(name, sizeof name, "non-uniform modelview (%g, %g, %g), %s", (double)nonuniform[i][0],
                     (double)nonuniform[i][1], (double)nonuniform[i][2], modes[mode]);
            base(r, name, "inverse-transpose normal, then rescale / normalize");
            r->c.st.normalize = mode == 1;
            r->c.st.rescale = mode == 2;
            scale_mv(&r->c, nonuniform[i][0], nonuniform[i][1], nonuniform[i][2]);
        }

    static const struct {
        float pos[4], k[3];
        const char *label, *policy;
    } far[] = {
        {{1e20f, 1e20f, 1e20f, 1}, {1, 0, 0}, "positional light at 1e20", "the limit: a directional light"},
        {{1e20f, 1e20f, 1e20f, 1}, {1, 0, 0.01f}, "light at 1e20, quadratic attenuation", "att -> 0: the light contributes 0"},
        {{1e20f, 1e20f, 1e20f, 1}, {0.5f, 1e-30f, 0}, "light at 1e20, linear attenuation 1e-30", "att from d without overflow"},
        {{3e38f, 3e38f, -3e38f, 1}, {1, 0, 0}, "light at 3e38 (float max)", "the limit: a directional light"},
        {{1, 1, 1, 1e-30f}, {1, 0, 0}, "light w = 1e-30", "the limit: directional"},
        {{1, 1, 1, 1e-45f}, {1, 0, 0}, "light w = 1e-45 (denormal)", "the limit: directional"},
        {{1, 1, 1, -1}, {1, 0, 0}, "light w = -1", "the same point as w = 1"},
    };
    for (size_t i = 0; i < sizeof far / sizeof far[0]; i++) {
        r = &rows[n++];
        base(r, far[i].label, far[i].policy);
        memcpy(r->c.st.light[0].position, far[i].pos, sizeof far[i].pos);
        memcpy(r->c.st.light[0].attenuation, far[i].k, sizeof far[i].k);
        set4(r->c.st.light[0].ambient, 0.2f, 0.2f, 0.2f, 1);
    }

    r = &rows[n++];
    base(r, "H = 0 (L opposite E)", "specular 0");
    r->c.st.light[1].on = false;
    set4(r->c.st.light[0].position, 0, 0, -1, 0);
    for (size_t i = 0; i < r->c.mesh.n; i++) {
        float *nn = r->c.mesh.nrm + 3 * i;
        nn[0] = 0, nn[1] = 0, nn[2] = -1;
    }

    r = &rows[n++];
    base(r, "light exactly at the vertex (d = 0)", "L undefined: diffuse and specular 0, ambient kept");
    set4(r->c.st.light[1].position, 0, 0, -3, 1);
    for (size_t i = 0; i < r->c.mesh.n; i++)
        set4(r->c.mesh.pos + 4 * i, 0, 0, -3, 1);

    r = &rows[n++];
    base(r, "local viewer, vertex at the eye", "E taken as (0,0,1)");
    r->c.st.local_viewer = true;
    for (size_t i = 0; i < r->c.mesh.n; i++)
        set4(r->c.mesh.pos + 4 * i, 0, 0, 0, 1);

    r = &rows[n++];
    base(r, "attenuation 0, 0, 0", "att = +Inf: each non-zero term saturates, zero terms stay 0");
    r->c.st.light[1].attenuation[0] = 0;

    r = &rows[n++];
    base(r, "shininess 0, n.H = 0 exactly", "max(0,0)^0 = 1: the full specular");
    r->c.st.light[1].on = false;
    set4(r->c.st.light[0].position, 1, 0, 0, 0);
    r->c.st.material[0].shininess = 0;
    for (size_t i = 0; i < r->c.mesh.n; i++) {
        float *nn = r->c.mesh.nrm + 3 * i;
        nn[0] = 1, nn[1] = 0, nn[2] = -1; /* H = (1,0,1)/sqrt2 */
    }

    r = &rows[n++];
    base(r, "spot exponent 0 at cutoff 90, vertex at 90 degrees", "c = cos(90) = 0: inside the cone, 0^0 = 1");
    r->c.st.light[0].on = false;
    set4(r->c.st.light[1].position, 0, 0, -3, 1);
    r->c.st.light[1].spot_cutoff = 90;
    r->c.st.light[1].spot_direction[0] = 0, r->c.st.light[1].spot_direction[1] = 0;
    r->c.st.light[1].spot_direction[2] = -1;
    for (size_t i = 0; i < r->c.mesh.n; i++)
        r->c.mesh.pos[4 * i + 2] = -3; /* all in the plane of the light: 90 degrees off axis */

    r = &rows[n++];
    base(r, "spot exponent 128 at cutoff 90", "max(c,0)^128 inside the hemisphere, 0 outside");
    r->c.st.light[0].on = false;
    set4(r->c.st.light[1].position, 0, 0, -2, 1);
    r->c.st.light[1].spot_cutoff = 90;
    r->c.st.light[1].spot_exponent = 128;
    r->c.st.light[1].spot_direction[2] = -1;

    r = &rows[n++];
    base(r, "spot direction zero, cutoff 45", "spot 0 (no cone is defined)");
    r->c.st.light[1].spot_cutoff = 45;
    memset(r->c.st.light[1].spot_direction, 0, sizeof r->c.st.light[1].spot_direction);
    r = &rows[n++];
    base(r, "spot direction zero, cutoff 180", "spot 1 (no cone)");
    memset(r->c.st.light[1].spot_direction, 0, sizeof r->c.st.light[1].spot_direction);

    r = &rows[n++];
    base(r, "eight saturating lights", "every channel clamps to 1; no overflow");
    for (int i = 0; i < CF_LIGHTS; i++) {
        cf_light *l = &r->c.st.light[i];
        l->on = true;
        set4(l->diffuse, 50, 50, 50, 1);
        set4(l->specular, 50, 50, 50, 1);
        set4(l->ambient, 50, 50, 50, 1);
        set4(l->position, (float)(i % 3) - 1, (float)(i % 2), 1, i % 2 ? 1.0f : 0.0f);
    }
    r = &rows[n++];
    base(r, "huge opposite light colours (3e38, -3e38)", "the exact sum: the two cancel, the scene ambient beside them stays; never Inf - Inf = NaN");
    set4(r->c.st.light[0].diffuse, 3e38f, 3e38f, 3e38f, 1);
    r->c.st.light[1].on = true;
    set4(r->c.st.light[1].position, 1, 1, 1, 0);
    set4(r->c.st.light[1].diffuse, -3e38f, -3e38f, -3e38f, 1);
    set4(r->c.st.light[1].specular, 1, 1, 1, 1);
    set4(r->c.st.light[1].ambient, 0, 0, 0, 1);
    r = &rows[n++];
    base(r, "specular factor beyond float (normal length 3, shininess 128)",
         "the limit: a huge positive term saturates the channel to 1");
    r->c.st.light[1].on = false;
    set4(r->c.st.light[0].position, 0, 0, 1, 0);
    r->c.st.material[0].shininess = 128;
    set4(r->c.st.material[0].diffuse, 0, 0, 0, 1);
    set4(r->c.st.material[0].ambient, 0, 0, 0, 1);
    for (size_t i = 0; i < r->c.mesh.n; i++) {
        float *nn = r->c.mesh.nrm + 3 * i;
        nn[0] = 0, nn[1] = 0, nn[2] = 3; /* n.H = 3: 3^128 = 1e61 */
    }
    /* Sweep seed 792, minimized (litgl-conform minimize --litgl --seed 792). */
    r = &rows[n++];
    base(r, "spot^128 underflows while (n.H)^128 overflows (non-unit normal)",
         "the product is finite: its value (here it saturates the channel to 1)");
    {
        cf_state *s = &r->c.st;
        s->light[1].on = false;
        set4(s->light[0].diffuse, 0, 0, 0, 1);
        set4(s->light[0].specular, 0.69f, 0.43f, 0.66f, 0.29f);
        set4(s->light[0].position, -0.09f, 0.09f, -2.55f, 1);
        s->light[0].spot_direction[0] = 0.18f, s->light[0].spot_direction[1] = 0.5f;
        s->light[0].spot_direction[2] = -0.45f;
        s->light[0].spot_exponent = 128;
        s->light[0].spot_cutoff = 78;
        for (int f = 0; f < 2; f++) {
            set4(s->material[f].ambient, 0, 0, 0, 1);
            set4(s->material[f].diffuse, 0, 0, 0, 1);
        }
        set4(s->material[0].specular, 0.82f, 0.26f, 0.05f, 0.96f);
        s->material[0].shininess = 128;
        s->material[1].shininess = 20;
        set4(s->scene_ambient, 0, 0, 0, 1);
        s->rescale = true;
        static const float mv[16] = {-0.605118454f, 0.337669313f, 0, 0, -0.691016734f, -1.23833275f, 0, 0,
                                     0, 0, 1.39018488f, 0, 0, 0, -3, 1};
        memcpy(s->mv, mv, sizeof mv);
        cf_mesh_free(&r->c.mesh);
        cf_mesh_alloc(&r->c.mesh, 1, 0);
        set4(r->c.mesh.pos, -0.82f, -0.33f, 0.25f, 1);
        r->c.mesh.nrm[0] = 1.44f, r->c.mesh.nrm[1] = 1.36f, r->c.mesh.nrm[2] = 0.87f;
        r->c.minimal_calls = true;
    }
    r = &rows[n++];
    base(r, "denormal colours and positions", "results as the equation, ~0 terms");
    set4(r->c.st.light[0].diffuse, 1e-40f, 1e-40f, 1e-40f, 1);
    set4(r->c.st.material[0].emission, 1e-41f, 0, 0, 1);
    set4(r->c.st.light[1].position, 1e-40f, 1e-40f, 1e-39f, 1);

    r = &rows[n++];
    base(r, "w = 0 vertices (points at infinity)", "homogeneous L and E; d = Inf: att 1/k0, or 0 with k1, k2");
    r->c.st.perspective = true;
    r->c.st.local_viewer = true;
    set4(r->c.st.light[1].position, 0.5f, 0.5f, -2, 1);
    for (size_t i = 0; i < r->c.mesh.n; i++) {
        float *p = r->c.mesh.pos + 4 * i;
        p[0] *= 0.3f, p[1] *= 0.3f, p[2] = -1, p[3] = 0;
    }
    r = &rows[n++];
    base(r, "w = 0 vertices, attenuated light", "d = Inf: att 0, the light contributes 0");
    r->c.st.perspective = true;
    r->c.st.light[1].attenuation[1] = 0.5f;
    for (size_t i = 0; i < r->c.mesh.n; i++) {
        float *p = r->c.mesh.pos + 4 * i;
        p[0] *= 0.3f, p[1] *= 0.3f, p[2] = -1, p[3] = 0;
    }

    /* NaN and Inf in every input. */
    static const float bad[2] = {NAN, INFINITY};
    static const char *badname[2] = {"NaN", "Inf"};
    for (int b = 0; b < 2; b++) {
        float x = bad[b];
        const char *nm = badname[b];
#define ROW(label, policy) \
    do { \
        r = &rows[n++]; \
        snprintf(name, sizeof name, label, nm); \
        base(r, name, policy); \
    } while (0)
        ROW("%s in a vertex position", "that vertex's position-dependent terms 0; others unaffected");
        r->c.mesh.pos[0] = x, r->c.mesh.pos[4 * 5 + 1] = -x, r->c.mesh.pos[4 * 9 + 3] = x;
        ROW("%s in a normal", "that normal is zero: no diffuse, no specular");
        r->c.mesh.nrm[0] = x, r->c.mesh.nrm[3 * 7 + 2] = -x;
        ROW("%s in a normal, GL_NORMALIZE", "that normal is zero: no diffuse, no specular");
        r->c.st.normalize = true;
        r->c.mesh.nrm[0] = x, r->c.mesh.nrm[3 * 7 + 2] = -x;
        ROW("%s in the current colour (colour material)", "that component's terms 0");
        r->c.st.color_material = true;
        r->c.per_vertex_color = true;
        r->c.mesh.col[0] = x, r->c.mesh.col[4 * 3 + 1] = x, r->c.mesh.col[4 * 6 + 3] = x;
        static const char *mats[4] = {"emission", "ambient", "diffuse", "specular"};
        for (int m = 0; m < 4; m++) {
            r = &rows[n++];
            snprintf(name, sizeof name, "%s in the material %s", nm, mats[m]);
            base(r, name, "that component's terms 0");
            cf_material *mm = &r->c.st.material[0];
            float *v = m == 0 ? mm->emission : m == 1 ? mm->ambient : m == 2 ? mm->diffuse : mm->specular;
            v[1] = x;
        }
        static const char *lights[3] = {"ambient", "diffuse", "specular"};
        for (int m = 0; m < 3; m++) {
            r = &rows[n++];
            snprintf(name, sizeof name, "%s in the light %s", nm, lights[m]);
            base(r, name, "that component's terms 0; other lights unaffected");
            cf_light *l = &r->c.st.light[1];
            float *v = m == 0 ? l->ambient : m == 1 ? l->diffuse : l->specular;
            v[0] = x;
        }
        ROW("%s in a light position", "that light contributes 0; other lights unaffected");
        r->c.st.light[1].position[1] = x;
        ROW("%s in a light position w", "that light contributes 0; other lights unaffected");
        r->c.st.light[1].position[3] = x;
        ROW("%s in a spot direction", "spot 0 (cone undefined)");
        r->c.st.light[1].spot_cutoff = 60;
        r->c.st.light[1].spot_direction[0] = x;
        ROW("%s in the scene ambient", "that component's term 0");
        r->c.st.scene_ambient[2] = x;
        ROW("%s in the modelview", "every vertex undefined: position-dependent terms and normals 0");
        r->c.st.mv[4] = x;
        ROW("%s in the light's modelview", "the lights specified under it contribute 0");
        r->c.st.light_mv[1] = x;
        static const char *params[6] = {"shininess", "spot exponent", "spot cutoff", "constant attenuation",
                                        "linear attenuation", "quadratic attenuation"};
        for (int m = 0; m < 6; m++) {
            r = &rows[n++];
            snprintf(name, sizeof name, "%s %s", nm, params[m]);
            base(r, name, "rejected (GL_INVALID_VALUE, state unchanged), or accepted and the terms it scales are 0");
            r->validated = true;
            r->v_light = 1;
            r->v_what = m;
            r->v_value = x;
            if (m == 1 || m == 2)
                r->c.st.light[1].spot_cutoff = m == 1 ? 60 : r->c.st.light[1].spot_cutoff;
        }
#undef ROW
    }
    return n;
}

/* ---- evaluation ------------------------------------------------------------ */

/* The state after GL validation: a rejected value leaves the parameter as
 * it was (GL's error latch says which), an accepted one is used. */
static void apply_validation(row *r, cf_state *st, bool rejected)
{
    if (!r->validated || rejected)
        return;
    cf_light *l = &st->light[r->v_light];
    switch (r->v_what) {
    case 0: st->material[0].shininess = r->v_value; break;
    case 1: l->spot_exponent = r->v_value; break;
    case 2: l->spot_cutoff = r->v_value; break;
    default: l->attenuation[r->v_what - 3] = r->v_value; break;
    }
}

/* The validated parameter, issued after the state (apply_and_draw sets the
 * valid state; this call then tries the bad value). */
static void send_validated(const row *r)
{
    GLenum id = GL_LIGHT0 + (GLenum)r->v_light;
    static const GLenum pn[6] = {GL_SHININESS, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
                                 GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION};
    if (r->v_what == 0)
        glMaterialf(GL_FRONT, GL_SHININESS, r->v_value);
    else
        glLightf(id, pn[r->v_what], r->v_value);
}

static void send_validated_hook(void *arg)
{
    send_validated(arg);
}

typedef struct result {
    double gl_max, core_max;
    size_t gl_points, gl_nonfinite, core_nonfinite;
    size_t core_overrun; /* floats written past `count` vertices */
    bool rejected;
} result;

static double diff4(const float *got, const double *want)
{
    double d = 0;
    for (int k = 0; k < 4; k++) {
        double x = fabs((double)got[k] - want[k]);
        d = fmax(d, isnan(x) ? 255 : x * 255);
    }
    return d;
}

static const float white[4] = {1, 1, 1, 1};

/* Through GL: the row's points in feedback, lit by `who`. */
static void run_gl(row *r, enum cf_lighter who, result *out)
{
    cf_colors got;
    cf_case c = r->c;
    /* The out-of-range value is sent after the rest of the state. */
    if (r->validated) {
        cf_after_state_hook = send_validated_hook;
        cf_after_state_arg = r;
    }
    cf_render_colors(&c, who, &got);
    cf_after_state_hook = NULL;
    out->rejected = got.error == GL_INVALID_VALUE;
    cf_state eff = r->c.st;
    apply_validation(r, &eff, out->rejected);
    out->gl_max = 0;
    out->gl_points = 0;
    out->gl_nonfinite = got.nonfinite;
    for (size_t i = 0; i < c.mesh.n; i++) {
        if (!got.seen[i][0])
            continue;
        out->gl_points++;
        cf_truth t;
        cf_truth_eval(&eff, c.mesh.pos + 4 * i, c.mesh.nrm + 3 * i, c.per_vertex_color ? c.mesh.col + 4 * i : white,
                      &t);
        out->gl_max = fmax(out->gl_max, diff4(got.rgba[i][0], t.front));
    }
    cf_colors_free(&got);
}

/* Through the light core: every output the plan produces. */
static void run_core(row *r, enum lgl_precision prec, bool rejected, result *out)
{
    cf_state eff = r->c.st;
    apply_validation(r, &eff, rejected);
    lgl_env env;
    cf_state_env(&eff, &env);
    lgl_plan *plan = malloc(sizeof *plan);
    lgl_plan_compile(plan, &env, prec);
    const cf_mesh *m = &r->c.mesh;
    size_t n = m->n;
    float *soa = calloc(11 * n, sizeof(float));
    float *x = soa, *y = x + n, *z = y + n, *w = z + n, *nx = w + n, *ny = nx + n, *nz = ny + n;
    float *cr = nz + n, *cg = cr + n, *cb = cg + n, *ca = cb + n;
    for (size_t i = 0; i < n; i++) {
        x[i] = m->pos[4 * i], y[i] = m->pos[4 * i + 1], z[i] = m->pos[4 * i + 2], w[i] = m->pos[4 * i + 3];
        nx[i] = m->nrm[3 * i], ny[i] = m->nrm[3 * i + 1], nz[i] = m->nrm[3 * i + 2];
        const float *col = r->c.per_vertex_color ? m->col + 4 * i : white;
        cr[i] = col[0], cg[i] = col[1], cb[i] = col[2], ca[i] = col[3];
    }
    lgl_vertex_batch in = {.count = n, .x = x, .y = y, .z = z, .w = w, .nx = nx, .ny = ny, .nz = nz,
                           .r = cr, .g = cg, .b = cb, .a = ca};
    /* Each output gets its 4n floats and a guard band after it: the core
     * must write exactly `count` vertices (light.h). */
    enum { GUARD = 256 };
    size_t stride = 4 * n + GUARD;
    float *outs = malloc(4 * stride * sizeof(float));
    for (size_t i = 0; i < 4 * stride; i++)
        outs[i] = -12345.0f;
    lgl_lit_batch lit = {outs, plan->produces_secondary ? outs + stride : NULL,
                         plan->produces_back ? outs + 2 * stride : NULL,
                         plan->produces_back && plan->produces_secondary ? outs + 3 * stride : NULL};
    lgl_light_batch(plan, &in, &lit);
    out->core_max = 0;
    out->core_nonfinite = 0;
    float *regions[4] = {lit.front, lit.front_secondary, lit.back, lit.back_secondary};
    for (int k = 0; k < 4; k++) {
        if (!regions[k])
            continue;
        for (size_t i = 0; i < 4 * n; i++)
            out->core_nonfinite += !isfinite(regions[k][i]);
        for (size_t i = 4 * n; i < stride; i++)
            out->core_overrun += regions[k][i] != -12345.0f;
    }
    for (size_t i = 0; i < n; i++) {
        cf_truth t;
        cf_truth_eval(&eff, m->pos + 4 * i, m->nrm + 3 * i, r->c.per_vertex_color ? m->col + 4 * i : white, &t);
        out->core_max = fmax(out->core_max, diff4(lit.front + 4 * i, t.front));
        if (lit.front_secondary)
            out->core_max = fmax(out->core_max, diff4(lit.front_secondary + 4 * i, t.front_sec));
        if (lit.back)
            out->core_max = fmax(out->core_max, diff4(lit.back + 4 * i, t.back));
        if (lit.back_secondary)
            out->core_max = fmax(out->core_max, diff4(lit.back_secondary + 4 * i, t.back_sec));
    }
    free(outs);
    free(soa);
    free(plan);
}

static void result_json(const char *key, const result *r)
{
    printf("\"%s\": {\"gl_max\": %.3f, \"gl_points\": %zu, \"gl_nonfinite\": %zu, \"core_max\": %.3f, "
           "\"core_nonfinite\": %zu, \"core_overrun\": %zu, \"rejected\": %s}",
           key, r->gl_max, r->gl_points, r->gl_nonfinite, r->core_max, r->core_nonfinite, r->core_overrun,
           r->rejected ? "true" : "false");
}

int cf_cmd_extremes(int argc, char **argv)
{
    bool mesa_only = false, core_only = false; /* --core-only: the light core alone (debugging) */
    int every = 1;                              /* --every K: rows 0, K, 2K, ... */
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--mesa-only"))
            mesa_only = true;
        else if (!strcmp(argv[i], "--core-only"))
            core_only = true;
        else if (!strcmp(argv[i], "--every") && i + 1 < argc && atoi(argv[i + 1]) > 0)
            every = atoi(argv[++i]);
        else {
            fprintf(stderr, "litgl-conform extremes: unknown argument %s\n", argv[i]);
            return 2;
        }
    }
    /* Mesa's answers here are recorded, not compared, and the rows share
     * their lighting state: one Mesa context serves them all (the answers
     * are those of fresh contexts, checked by conformance-contexts). */
    cf_fresh_mesa = false;
    row *rows = calloc(MAX_ROWS, sizeof *rows);
    int n = build_rows(rows);
    for (int i = 0; i < n; i += every) {
        row *r = &rows[i];
        result f = {0}, d = {0}, m = {0};
        if (core_only) {
            run_core(r, LGL_PRECISION_FLOAT, false, &f);
            run_core(r, LGL_PRECISION_DOUBLE, false, &d);
        } else {
            run_gl(r, CF_MESA, &m);
        }
        if (!mesa_only && !core_only) {
            run_gl(r, CF_LITGL_FLOAT, &f);
            run_core(r, LGL_PRECISION_FLOAT, f.rejected, &f);
            run_gl(r, CF_LITGL_DOUBLE, &d);
            run_core(r, LGL_PRECISION_DOUBLE, d.rejected, &d);
        }
        bool right = f.gl_max <= TOL && f.core_max <= TOL && d.gl_max <= TOL && d.core_max <= TOL &&
                     f.gl_nonfinite + f.core_nonfinite + d.gl_nonfinite + d.core_nonfinite == 0 &&
                     f.core_overrun + d.core_overrun == 0;
        printf("{\"kind\": \"extreme\", \"index\": %d, \"name\": ", i);
        cf_json_string(stdout, r->name);
        printf(", \"policy\": ");
        cf_json_string(stdout, r->policy);
        printf(", \"renderer\": ");
        cf_json_string(stdout, cf_renderer());
        printf(", \"points\": %zu, \"right\": %s, \"known_bug\": ", r->c.mesh.n, mesa_only || right ? "true" : "false");
        cf_json_string(stdout, r->known_bug ? r->known_bug : "");
        printf(", ");
        result_json("float", &f);
        printf(", ");
        result_json("double", &d);
        printf(", ");
        result_json("mesa", &m);
        printf("}\n");
        fflush(stdout);
        cf_progress("extremes", (size_t)i + 1, (size_t)n);
    }
    for (int i = 0; i < n; i++)
        cf_mesh_free(&rows[i].c.mesh);
    free(rows);
    return 0;
}
