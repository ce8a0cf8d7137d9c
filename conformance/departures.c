/* departures.c: where Mesa departs from the specification, one named entry
 * each (issue 5, item 4): a minimal case, the specification's answer (the
 * truth evaluator), Mesa's answer under this process's driver, litgl's in
 * float and double precision, and the reproducer as a standalone program.
 * conformance/run runs this under llvmpipe and under softpipe and puts the
 * answers side by side.
 *
 * The test: litgl gives the specification's answer (within 2 levels) in
 * both precisions.  Whether Mesa still departs is recorded, not required:
 * a Mesa upgrade that fixes one shows as "no longer departs".
 */
#define _POSIX_C_SOURCE 200809L /* open_memstream */
#include <GL/litgl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "conf.h"

#define TOL 2.0

typedef struct departure {
    const char *id, *title, *spec;
    const char *found; /* where it came from */
    cf_case c;
    int face;          /* which colour of vertex 0 to report: 0 front, 1 back */
    int api;           /* 0: a colour; 1, 2, 3: an API check (see api_check) */
} departure;

static void set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a, d[1] = b, d[2] = c, d[3] = e;
}

/* One point at the origin facing +z... lit by LIGHT0 alone, everything
 * else black, so each answer is one term. */
static void point(departure *d, float nx, float ny, float nz)
{
    cf_case *c = &d->c;
    memset(c, 0, sizeof *c);
    snprintf(c->name, sizeof c->name, "departure %s", d->id);
    cf_state_defaults(&c->st);
    cf_state *s = &c->st;
    s->light[0].on = true;
    for (int f = 0; f < 2; f++) {
        set4(s->material[f].ambient, 0, 0, 0, 1);
        set4(s->material[f].diffuse, 0, 0, 0, 1);
    }
    set4(s->scene_ambient, 0, 0, 0, 1);
    cf_mesh_alloc(&c->mesh, 1, 0);
    float n[3] = {nx, ny, nz};
    memcpy(c->mesh.nrm, n, sizeof n);
    set4(c->mesh.pos, 0, 0, -1, 1);
    c->prim = CF_POINTS;
    c->path = CF_IMMEDIATE;
    c->minimal_calls = true; /* exactly the reproducer's calls */
}

static void specular_only(cf_state *s, float shininess)
{
    set4(s->material[0].specular, 1, 1, 1, 1);
    s->material[0].shininess = shininess;
}

static void diffuse_only(cf_state *s)
{
    set4(s->material[0].diffuse, 1, 1, 1, 1);
}

static int build(departure *d)
{
    int n = 0;
    departure *x;
#define NEW(ID, TITLE, SPEC, FOUND) \
    do { \
        x = &d[n++]; \
        x->id = ID, x->title = TITLE, x->spec = SPEC, x->found = FOUND; \
    } while (0)

    NEW("shininess0-attenuation", "Shininess 0 with attenuation",
        "max(n.H,0)^0 = 1: the specular term is att * s_cm * s_cli", "lighting.md; test_departures");
    point(x, 0, 0.6f, 0.8f);
    specular_only(&x->c.st, 0);
    set4(x->c.st.light[0].position, 0, 0, 0, 1);
    x->c.st.light[0].attenuation[0] = 2;

    NEW("shininess0-spot", "Shininess 0 with a spot cone (no attenuation)",
        "max(n.H,0)^0 = 1: the specular term is spot * s_cm * s_cli", "the sweep (minimized from seed 5)");
    point(x, 0, 0.6f, 0.8f);
    specular_only(&x->c.st, 0);
    set4(x->c.st.light[0].position, 0, 0, 0, 1);
    x->c.st.light[0].spot_cutoff = 60;

    NEW("spot-cutoff-equality", "Spot cutoff comparison at the cone's edge (cutoff 0, vertex on the axis)",
        "spot = 0 only when (-L).s < cos(cutoff); on the edge (equal) the vertex is lit", "issue 5");
    point(x, 0, 0, 1);
    diffuse_only(&x->c.st);
    set4(x->c.st.light[0].position, 0, 0, 0, 1);
    x->c.st.light[0].spot_cutoff = 0;

    NEW("spot-cutoff-90-edge", "Spot cutoff 90 with the vertex exactly at 90 degrees",
        "cos(90) = 0 and (-L).s = 0 is not below it: lit, 0^0 = 1", "issue 5");
    point(x, -1, 0, 0);
    diffuse_only(&x->c.st);
    set4(x->c.mesh.pos, 1, 0, 0, 1);
    set4(x->c.st.light[0].position, 0, 0, 0, 1);
    x->c.st.light[0].spot_cutoff = 90;

    static const struct {
        const char *id, *title;
        float k;
    } normals[2] = {{"normals-1e30-normalize", "Normals of length 1e30 with GL_NORMALIZE", 1e30f},
                    {"normals-1e-30-normalize", "Normals of length 1e-30 with GL_NORMALIZE", 1e-30f}};
    for (int i = 0; i < 2; i++) {
        NEW(normals[i].id, normals[i].title, "the unit normal: the vertex lit as with a unit normal", "lighting.md");
        point(x, 0, 0.6f * normals[i].k, 0.8f * normals[i].k);
        diffuse_only(&x->c.st);
        x->c.st.normalize = true;
    }

    static const struct {
        const char *id, *title;
        float k;
        bool rescale;
    } mv[3] = {{"modelview-1e20-normalize", "Modelview scaled by 1e20 with GL_NORMALIZE", 1e20f, false},
               {"modelview-1e-20-normalize", "Modelview scaled by 1e-20 with GL_NORMALIZE", 1e-20f, false},
               {"modelview-1e19-rescale", "Modelview scaled by 1e19 with GL_RESCALE_NORMAL", 1e19f, true}};
    for (int i = 0; i < 3; i++) {
        NEW(mv[i].id, mv[i].title, "the unit normal: as with an unscaled modelview", "lighting.md");
        point(x, 0, 0.6f, 0.8f);
        diffuse_only(&x->c.st);
        x->c.st.normalize = !mv[i].rescale;
        x->c.st.rescale = mv[i].rescale;
        x->c.st.mv[0] = x->c.st.mv[5] = x->c.st.mv[10] = mv[i].k;
    }

    NEW("far-light-1e20", "Positional light at 1e20", "the limit: a directional light toward (1,1,1)",
        "lighting.md");
    point(x, 0, 0.6f, 0.8f);
    diffuse_only(&x->c.st);
    set4(x->c.st.light[0].position, 1e20f, 1e20f, 1e20f, 1);

    NEW("light-w-1e-30", "Light with w = 1e-30", "the limit: a directional light toward (1,1,1)", "lighting.md");
    point(x, 0, 0.6f, 0.8f);
    diffuse_only(&x->c.st);
    set4(x->c.st.light[0].position, 1, 1, 1, 1e-30f);

    NEW("attenuation-000", "Attenuation k0 = k1 = k2 = 0",
        "att = +Inf, saturate: each non-zero term clamps to 1, zero terms stay 0", "lighting.md");
    point(x, 0, 0, 1);
    diffuse_only(&x->c.st);
    set4(x->c.st.material[0].diffuse, 0.5f, 0, 0.25f, 1);
    set4(x->c.st.light[0].position, 0, 0, 1, 1);
    x->c.st.light[0].attenuation[0] = 0;

    NEW("local-viewer-at-eye", "Local viewer with the vertex at the eye", "E = (0,0,1): the specular term kept",
        "lighting.md");
    point(x, 0, 0, 1);
    specular_only(&x->c.st, 5);
    set4(x->c.mesh.pos, 0, 0, 0, 1);
    x->c.st.local_viewer = true;

    NEW("inf-times-zero", "Inf light colour times a zero material component",
        "NaN/Inf input: the affected term is 0 (here: black)", "lighting.md");
    point(x, 0, 0, 1);
    set4(x->c.st.material[0].diffuse, 0.5f, 0, 0.5f, 1);
    set4(x->c.st.light[0].diffuse, INFINITY, INFINITY, INFINITY, 1);

    NEW("color-material-back-only", "Colour material on GL_BACK only, two-sided lighting (back colour)",
        "the back material's diffuse is the current colour; the front material unchanged", "test_departures");
    point(x, 0, 0, 1);
    {
        cf_case *c = &x->c;
        cf_mesh_free(&c->mesh);
        cf_mesh_alloc(&c->mesh, 3, 1);
        for (int v = 0; v < 3; v++) {
            set4(c->mesh.pos + 4 * v, v == 1 ? 0.5f : 0, v == 2 ? 0.5f : 0, -1, 1);
            float nn[3] = {0, 0, -1}; /* facing away: the back colour is lit */
            memcpy(c->mesh.nrm + 3 * v, nn, sizeof nn);
            set4(c->mesh.col + 4 * v, 0.2f, 0.6f, 0.9f, 1);
            c->mesh.idx[v] = (unsigned)v;
        }
        c->prim = CF_TRIANGLES;
        c->per_vertex_color = true;
        c->st.two_side = true;
        c->st.color_material = true;
        c->st.cm_face = GL_BACK;
        c->st.cm_mode = GL_DIFFUSE;
        set4(c->st.light[0].position, 0, 0, 1, 0); /* lights the back face (-n) */
        set4(c->st.material[0].diffuse, 0.8f, 0.8f, 0.8f, 1);
        x->face = 1;
    }

    /* The sweep's minimized case, as found (seed 173). */
    NEW("pow-0-0-two-sided", "Shininess 0 with n.H <= 0 < n.L, two-sided, the other face's shininess not 0",
        "max(n.H,0)^0 = 1: the full specular (f_i = 1 since n.L > 0)", "the sweep (minimized from seeds 173, 30, 12)");
    point(x, -1.19f, -2.52f, -1.05f);
    set4(x->c.mesh.pos, 0.63f, 0.48f, -0.15f, 1);
    set4(x->c.st.light[0].position, -0.15f, 0.33f, -1.62f, 1);
    set4(x->c.st.material[0].specular, 0.41f, -0.5f, 0.77f, 0.38f);
    x->c.st.material[1].shininess = 73;
    x->c.st.two_side = true;
    {
        static const float mv[16] = {-0.866778731f, 0.49869296f, 0, 0, -0.49869296f, -0.866778731f, 0, 0,
                                     0, 0, 1, 0, 0, 0, -3, 1};
        memcpy(x->c.st.mv, mv, sizeof mv);
    }

    NEW("color-material-enable-keeps-material",
        "glEnable(GL_COLOR_MATERIAL) after glMaterial of the tracked parameter, no glColor since",
        "while enabled the tracked material is the current colour (here the default white)",
        "the sweep (minimized from seed 12)");
    point(x, 0, 0, 1);
    /* Not the default, so that the reproducer issues it too (a call of
     * the default value, which litgl's bypass sync makes, does the same). */
    set4(x->c.st.material[0].specular, 0.1f, 0.1f, 0.1f, 1);
    x->c.st.material[0].shininess = 0;
    x->c.st.color_material = true;
    x->c.st.cm_face = GL_FRONT_AND_BACK;
    x->c.st.cm_mode = GL_SPECULAR;
    set4(x->c.st.light[0].specular, 0.25f, 0.5f, 0.75f, 1);

    /* The sweep's minimized case, as found (seed 271). */
    NEW("specular-beyond-float", "A non-unit normal raised to shininess 75: the factor overflows float",
        "the exact product: (n.H)^75 x 0 = 0 (light and material specular are zero: black)",
        "the sweep (minimized from seeds 271, 284, 24)");
    point(x, -0.11f, -1.01f, 2.76f);
    set4(x->c.mesh.pos, -0.6f, 0.53f, 0.13f, 1);
    set4(x->c.st.light[0].position, -2.52f, -0.32f, 0.47f, 0);
    set4(x->c.st.light[0].diffuse, 0, 0, 0, 1);
    set4(x->c.st.light[0].specular, 0, 0, 0, 1);
    x->c.st.material[0].shininess = 75;
    {
        static const float mv[16] = {0.880530596f, 0.395273358f, 0, 0, -0.471841991f, 1.0510987f, 0, 0,
                                     0, 0, 0.572640777f, 0, 0, 0, -3, 1};
        memcpy(x->c.st.mv, mv, sizeof mv);
    }

    NEW("w0-vertex", "A vertex at infinity (w = 0), positional light, local viewer",
        "the homogeneous difference: L = normalize(P.xyz*V.w - V.xyz*P.w) = -V.xyz direction, d = Inf, E = -V.xyz",
        "the extremes suite");
    point(x, 0, 0, 1);
    set4(x->c.st.material[0].diffuse, 0.8f, 0.8f, 0.8f, 1);
    set4(x->c.st.material[0].specular, 0.5f, 0.5f, 0.5f, 1);
    x->c.st.material[0].shininess = 20;
    set4(x->c.mesh.pos, 0.2f, 0.1f, -1, 0);
    set4(x->c.st.light[0].position, 0.5f, 0.5f, -2, 1);
    x->c.st.local_viewer = true;
    x->c.st.perspective = true;

    NEW("raster-pos-object-coordinates-positional",
        "glRasterPos with a positional light and a modelview that moves the point",
        "the raster position is lit as a vertex, in eye coordinates: L from the eye-space position (0.5, 0, -2)",
        "test_raster");
    point(x, 0, 0, 1);
    diffuse_only(&x->c.st);
    x->c.prim = CF_RASTER;
    set4(x->c.mesh.pos, 0.5f, 0, 0, 1);
    set4(x->c.st.light[0].position, 0, 0, 0, 1); /* the eye */
    x->c.st.mv[14] = -2;

    NEW("raster-pos-object-coordinates-local-viewer", "glRasterPos with a local viewer",
        "the raster position is lit as a vertex, in eye coordinates: E toward the eye from (0.5, 0, -1)",
        "test_raster");
    point(x, 0, 0, 1);
    specular_only(&x->c.st, 20);
    x->c.prim = CF_RASTER;
    set4(x->c.mesh.pos, 0.5f, 0, 0, 1);
    x->c.st.local_viewer = true;
    x->c.st.mv[14] = -1;

    NEW("eval-auto-normal-pole", "GL_AUTO_NORMAL at a patch's degenerate edge (as at the teapot's poles)",
        "n = du x dv normalized, which is 0 there; lighting.md: where a limit exists, return it: the limit of the "
        "normals around the pole, (0, 0, 1)",
        "test_eval");
    point(x, 0, 0, 1);
    diffuse_only(&x->c.st);
    x->c.prim = CF_EVAL_POLE;

    NEW("nan-spot-exponent-accepted", "glLightf(GL_SPOT_EXPONENT, NaN)",
        "GL_INVALID_VALUE (NaN is not in [0,128]); the state unchanged", "test_departures");
    x->api = 1;
    NEW("lightf-vector-pname-accepted", "glLightf(GL_LIGHT0, GL_POSITION, 1)",
        "GL_INVALID_ENUM: GL_POSITION is not a scalar parameter", "test_departures");
    x->api = 2;
    NEW("edge-flags-line-mode-feedback", "GL_LINE polygons with per-vertex edge flags in GL_FEEDBACK",
        "a triangle with edge flags (true, true, false): its two flagged edges fed back as line tokens, 30 values; "
        "litgl hands the polygon to Mesa, so it inherits Mesa's answer",
        "test_immediate");
    x->api = 3;
    NEW("byte-color-array-lit", "A lit GL_BYTE colour array (colour material, red 10 of 127)",
        "GL 1.x-2.x: a signed byte c is (2c+1)/255, red 21/255, the lit colour here (no light, scene ambient 1); "
        "Mesa's draw path takes c/127 (20 levels); an unlit array is Mesa's in litgl too",
        "the fuzzer; test_byte_arrays");
    x->api = 4;
#undef NEW
    return n;
}

/* The API entries' answers: the error each GL raises (1, 2), or how many
 * values the feedback of a GL_LINE triangle with edge flags has (3), or
 * the red level of a lit GL_BYTE colour array (4). */
static int api_check(int api, bool mesa)
{
    void *ctx = cf_context_open(16, 16);
    if (mesa)
        litglParameteri(LITGL_BYPASS, GL_TRUE);
    while (glGetError() != GL_NO_ERROR)
        ;
    int answer;
    if (api == 4) {
        static const GLfloat quad[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        static const GLbyte red[4][4] = {{10, 0, 0, 127}, {10, 0, 0, 127}, {10, 0, 0, 127}, {10, 0, 0, 127}};
        static const GLfloat one[4] = {1, 1, 1, 1};
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(2, GL_FLOAT, 0, quad);
        glColorPointer(4, GL_BYTE, 0, red);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, one);
        glEnable(GL_COLOR_MATERIAL);
        glEnable(GL_LIGHTING);
        glClear(GL_COLOR_BUFFER_BIT);
        glDrawArrays(GL_QUADS, 0, 4);
        GLubyte p[4];
        glReadPixels(8, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
        answer = p[0];
    } else if (api == 3) {
        static GLfloat fb[256];
        glFeedbackBuffer(256, GL_3D_COLOR, fb);
        glRenderMode(GL_FEEDBACK);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glBegin(GL_TRIANGLES);
        glNormal3f(0, 0, 1);
        glEdgeFlag(GL_TRUE);
        glVertex2f(-0.5f, -0.5f);
        glVertex2f(0.5f, -0.5f);
        glEdgeFlag(GL_FALSE);
        glVertex2f(0, 0.5f);
        glEnd();
        answer = glRenderMode(GL_RENDER);
    } else {
        if (api == 1)
            glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, NAN);
        else
            glLightf(GL_LIGHT0, GL_POSITION, 1.0f);
        answer = (int)glGetError();
    }
    cf_context_close(ctx);
    return answer;
}

static const char *api_text(int api, int answer, char *buf, size_t len)
{
    if (api == 3 || api == 4) {
        snprintf(buf, len, api == 3 ? "%d feedback values" : "red %d of 255", answer);
        return buf;
    }
    switch ((GLenum)answer) {
    case GL_NO_ERROR: return "GL_NO_ERROR (accepted)";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    default: return "another error";
    }
}

static const char *api_repro[5] = {
    NULL,
    "glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, NAN);\nprintf(\"0x%x\\n\", glGetError());\n",
    "glLightf(GL_LIGHT0, GL_POSITION, 1.0f);\nprintf(\"0x%x\\n\", glGetError());\n",
    "GLfloat fb[256];\nglFeedbackBuffer(256, GL_3D_COLOR, fb);\nglRenderMode(GL_FEEDBACK);\n"
    "glEnable(GL_LIGHTING);\nglEnable(GL_LIGHT0);\nglPolygonMode(GL_FRONT_AND_BACK, GL_LINE);\n"
    "glBegin(GL_TRIANGLES);\nglNormal3f(0, 0, 1);\nglEdgeFlag(GL_TRUE);\nglVertex2f(-0.5f, -0.5f);\n"
    "glVertex2f(0.5f, -0.5f);\nglEdgeFlag(GL_FALSE);\nglVertex2f(0, 0.5f);\nglEnd();\n"
    "printf(\"%d\\n\", glRenderMode(GL_RENDER)); /* 30: two line tokens of two vertices */\n",
    "static const GLfloat quad[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};\n"
    "static const GLbyte red[4][4] = {{10, 0, 0, 127}, {10, 0, 0, 127}, {10, 0, 0, 127}, {10, 0, 0, 127}};\n"
    "static const GLfloat one[4] = {1, 1, 1, 1};\nglEnableClientState(GL_VERTEX_ARRAY);\n"
    "glEnableClientState(GL_COLOR_ARRAY);\nglVertexPointer(2, GL_FLOAT, 0, quad);\n"
    "glColorPointer(4, GL_BYTE, 0, red);\nglLightModelfv(GL_LIGHT_MODEL_AMBIENT, one);\n"
    "glEnable(GL_COLOR_MATERIAL);\nglEnable(GL_LIGHTING);\nglDrawArrays(GL_QUADS, 0, 4);\n"
    "GLubyte p[4];\nglReadPixels(8, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);\n"
    "printf(\"%d\\n\", p[0]); /* GL 1.x: 21 = 255 * (2 * 10 + 1) / 255; c/127: 20 */\n",
};

static void color_json(const char *key, const double c[4])
{
    printf("\"%s\": [", key);
    for (int k = 0; k < 4; k++)
        printf(isnan(c[k]) ? "%sNaN" : "%s%.4f", k ? ", " : "", c[k]); /* NaN: the vertex was lost */
    printf("]");
}

static double error_levels(const double a[4], const double b[4])
{
    double d = 0;
    for (int k = 0; k < 4; k++)
        d = fmax(d, isnan(a[k] - b[k]) ? 255 : fabs(a[k] - b[k]) * 255);
    return d;
}

/* The colour the case gets at vertex 0, `face`, from `who`; NaN if lost. */
static void answer(const departure *d, enum cf_lighter who, double out[4])
{
    cf_colors got;
    for (int k = 0; k < 4; k++)
        out[k] = NAN;
    if (cf_render_colors(&d->c, who, &got))
        return;
    if (got.seen[0][d->face])
        for (int k = 0; k < 4; k++)
            out[k] = got.rgba[0][d->face][k];
    cf_colors_free(&got);
}

static void run_one(const departure *d)
{
    printf("{\"kind\": \"departure\", \"id\": \"%s\", \"title\": ", d->id);
    cf_json_string(stdout, d->title);
    printf(", \"spec\": ");
    cf_json_string(stdout, d->spec);
    printf(", \"found\": ");
    cf_json_string(stdout, d->found);
    if (d->api) {
        /* 30: two GL_LINE(_RESET)_TOKENs of two GL_3D_COLOR vertices.
         * litgl gives Mesa's answer on purpose for all three: the edge
         * flags are Mesa's rasterization, the two calls Mesa accepts are
         * accepted by litgl too (README, leniency: litgl never rejects a
         * call its backend accepts), so each is "inherited".  The fourth,
         * a lit GL_BYTE colour array, litgl answers by GL's rule (21). */
        static const int want[5] = {0, GL_INVALID_VALUE, GL_INVALID_ENUM, 2 * (1 + 2 * 7), 21};
        int m = api_check(d->api, true), l = api_check(d->api, false);
        char bt[32], bm[32], bl[32];
        printf(", \"renderer\": ");
        cf_json_string(stdout, cf_renderer());
        printf(", \"api\": true, \"truth_text\": \"%s\", \"mesa_text\": \"%s\", \"litgl_text\": \"%s\", "
               "\"mesa_departs\": %s, \"litgl_right\": %s, \"inherited\": %s",
               api_text(d->api, want[d->api], bt, sizeof bt), api_text(d->api, m, bm, sizeof bm),
               api_text(d->api, l, bl, sizeof bl), m != want[d->api] ? "true" : "false",
               l == want[d->api] ? "true" : "false", l == m ? "true" : "false");
        printf(", \"repro\": ");
        cf_json_string(stdout, api_repro[d->api]);
        printf("}\n");
        return;
    }
    static const float white[4] = {1, 1, 1, 1};
    const cf_case *c = &d->c;
    cf_truth t;
    cf_truth_eval(&c->st, c->mesh.pos, c->mesh.nrm, c->per_vertex_color ? c->mesh.col : white, &t);
    const double *spec = d->face && c->st.two_side ? t.back : t.front;
    double mesa[4], lf[4], ld[4];
    answer(d, CF_MESA, mesa);
    answer(d, CF_LITGL_FLOAT, lf);
    answer(d, CF_LITGL_DOUBLE, ld);
    double em = error_levels(mesa, spec), ef = error_levels(lf, spec), ed = error_levels(ld, spec);
    printf(", \"renderer\": ");
    cf_json_string(stdout, cf_renderer());
    printf(", \"api\": false, \"face\": %d, ", d->face);
    color_json("truth", spec);
    printf(", ");
    color_json("mesa", mesa);
    printf(", ");
    color_json("litgl_float", lf);
    printf(", ");
    color_json("litgl_double", ld);
    printf(", \"mesa_error\": %.2f, \"litgl_float_error\": %.2f, \"litgl_double_error\": %.2f, "
           "\"mesa_departs\": %s, \"litgl_right\": %s",
           em, ef, ed, em > TOL ? "true" : "false", ef <= TOL && ed <= TOL ? "true" : "false");
    char *buf = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&buf, &len);
    cf_write_repro(mem, c, d->title);
    fclose(mem);
    printf(", \"repro\": ");
    cf_json_string(stdout, buf);
    free(buf);
    printf("}\n");
    fflush(stdout);
}

int cf_cmd_departures(int argc, char **argv)
{
    const char *only = argc >= 2 && !strcmp(argv[0], "--only") ? argv[1] : NULL;
    departure *d = calloc(40, sizeof *d);
    int n = build(d);
    for (int i = 0; i < n; i++) {
        if (!only || !strcmp(only, d[i].id))
            run_one(&d[i]);
        cf_progress("departures", (size_t)i + 1, (size_t)n);
    }
    for (int i = 0; i < n; i++)
        cf_mesh_free(&d[i].c.mesh);
    free(d);
    return 0;
}
