/* repro.c: a case written out as a standalone C program that links only
 * OSMesa: it issues the case's non-default state, draws the case's
 * vertices in feedback mode and prints each one's colour beside the
 * specification's answer.  Run it under each driver to see Mesa's answer:
 *     cc repro.c -lOSMesa -lm && ./a.out
 *     GALLIUM_DRIVER=softpipe DRAW_USE_LLVM=0 ./a.out
 */
#include <math.h>
#include <string.h>

#include "conf.h"

static void flt(FILE *f, float x)
{
    if (isnan(x))
        fputs("NAN", f);
    else if (isinf(x))
        fputs(x > 0 ? "INFINITY" : "-INFINITY", f);
    else if (fabsf(x) < 1e6f && x == (float)(int)x) /* the range first: (int)6e29 is undefined */
        fprintf(f, "%d.0f", (int)x);
    else
        fprintf(f, "%.9gf", (double)x);
}

static void vec(FILE *f, const float *v, int n)
{
    fputs("(const GLfloat[]){", f);
    for (int i = 0; i < n; i++) {
        if (i)
            fputs(", ", f);
        flt(f, v[i]);
    }
    fputs("}", f);
}

static bool same(const float *a, const float *b, int n)
{
    return memcmp(a, b, (size_t)n * sizeof(float)) == 0;
}

static bool is_identity(const float m[16])
{
    float id[16];
    cf_identity(id);
    return same(m, id, 16);
}

static bool minimal; /* the case's minimal_calls: issue what apply_and_draw issues */

static void lightv(FILE *f, int i, const char *pname, const float *v, const float *dflt, int n)
{
    if (minimal && same(v, dflt, n))
        return;
    fprintf(f, "    glLightfv(GL_LIGHT%d, %s, ", i, pname);
    vec(f, v, n);
    fputs(");\n", f);
}

static void lightf(FILE *f, int i, const char *pname, float v, float dflt)
{
    if (minimal && memcmp(&v, &dflt, sizeof v) == 0)
        return;
    fprintf(f, "    glLightf(GL_LIGHT%d, %s, ", i, pname);
    flt(f, v);
    fputs(");\n", f);
}

static void materialv(FILE *f, const char *face, const char *pname, const float *v, const float *dflt)
{
    if (minimal && same(v, dflt, 4))
        return;
    fprintf(f, "    glMaterialfv(%s, %s, ", face, pname);
    vec(f, v, 4);
    fputs(");\n", f);
}

static void ortho_of(const cf_case *c, double o[6])
{
    /* The same bounding box render.c uses, recomputed simply: the
     * reproducer only needs every vertex inside the view volume. */
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (size_t i = 0; i < c->mesh.n; i++) {
        const float *p = c->mesh.pos + 4 * i;
        double e[4];
        for (int r = 0; r < 4; r++)
            e[r] = (double)c->st.mv[r] * p[0] + (double)c->st.mv[4 + r] * p[1] + (double)c->st.mv[8 + r] * p[2] +
                   (double)c->st.mv[12 + r] * p[3];
        if (!(e[3] != 0) || !isfinite(e[0] + e[1] + e[2] + e[3]))
            continue;
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], e[k] / e[3]);
            hi[k] = fmax(hi[k], e[k] / e[3]);
        }
    }
    if (lo[0] > hi[0])
        for (int k = 0; k < 3; k++)
            lo[k] = -1, hi[k] = 1;
    for (int k = 0; k < 3; k++) {
        double pad = 0.1 * (hi[k] - lo[k]) + 0.1 * (fabs(lo[k]) + fabs(hi[k])) + 1e-3;
        lo[k] -= pad;
        hi[k] += pad;
    }
    o[0] = lo[0], o[1] = hi[0], o[2] = lo[1], o[3] = hi[1], o[4] = -hi[2], o[5] = -lo[2];
}

/* The k-th vertex issued: points in order; triangle t as given, then
 * reversed. */
static size_t vertex_at(const cf_case *c, size_t k)
{
    if (c->prim != CF_TRIANGLES)
        return k;
    size_t t = k / 6, j = k % 6;
    static const int order[6] = {0, 1, 2, 0, 2, 1};
    return c->mesh.idx[3 * t + (size_t)order[j]];
}

/* Points, or triangles in both windings as the case draws them (the
 * second copy shows the other face's colour), in glBegin/glEnd. */
static void write_vertices(FILE *f, const cf_case *c)
{
    bool tris = c->prim == CF_TRIANGLES;
    fprintf(f, "    glBegin(%s);\n", tris ? "GL_TRIANGLES" : "GL_POINTS");
    size_t nv = tris ? 6 * c->mesh.ntri : c->mesh.n;
    for (size_t k = 0; k < nv; k++) {
        size_t i = vertex_at(c, k);
        if (c->per_vertex_color) {
            fputs("    glColor4fv(", f);
            vec(f, c->mesh.col + 4 * i, 4);
            fputs(");\n", f);
        }
        fputs("    glNormal3fv(", f);
        vec(f, c->mesh.nrm + 3 * i, 3);
        fputs(");\n    glVertex4fv(", f);
        vec(f, c->mesh.pos + 4 * i, 4);
        fputs(");\n", f);
    }
    fputs("    glEnd();\n", f);
}

/* Raster positions (their colour fed back by an empty bitmap) and
 * auto-normal patch poles, as render.c draws them. */
static void write_special(FILE *f, const cf_case *c)
{
    for (size_t i = 0; i < c->mesh.n; i++) {
        if (c->prim == CF_EVAL_POLE) {
            float cp[48];
            cf_pole_patch(c->mesh.pos + 4 * i, c->mesh.nrm + 3 * i, cp);
            fputs("    /* A patch whose row v = 0 is one point: du x dv = 0 there. */\n", f);
            fputs("    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, ", f);
            vec(f, cp, 48);
            fputs(");\n    glEnable(GL_MAP2_VERTEX_3);\n    glEnable(GL_AUTO_NORMAL);\n", f);
        }
        if (c->per_vertex_color) {
            fputs("    glColor4fv(", f);
            vec(f, c->mesh.col + 4 * i, 4);
            fputs(");\n", f);
        }
        if (c->prim == CF_RASTER) {
            fputs("    glNormal3fv(", f);
            vec(f, c->mesh.nrm + 3 * i, 3);
            fputs(");\n    glRasterPos4fv(", f);
            vec(f, c->mesh.pos + 4 * i, 4);
            fputs(");\n    glBitmap(0, 0, 0, 0, 0, 0, NULL); /* feeds back the raster colour */\n", f);
        } else {
            fputs("    glBegin(GL_POINTS);\n    glEvalCoord2f(0.5f, 0.0f);\n    glEnd();\n", f);
        }
    }
}

void cf_write_repro(FILE *f, const cf_case *c, const char *title)
{
    cf_state d;
    cf_state_defaults(&d);
    const cf_state *s = &c->st;
    minimal = c->minimal_calls;
    fprintf(f, "/* Reproducer: %s\n * Generated by litgl-conform from case \"%s\".\n", title, c->name);
    fputs(" * Build and run: cc repro.c -lOSMesa -lm && ./a.out\n"
          " * softpipe:      GALLIUM_DRIVER=softpipe DRAW_USE_LLVM=0 ./a.out */\n",
          f);
    fputs("#include <GL/osmesa.h>\n#include <GL/gl.h>\n#include <math.h>\n#include <stdio.h>\n\n", f);
    fputs("int main(void)\n{\n", f);
    fputs("    static unsigned char pixels[64 * 64 * 4];\n    static GLfloat fb[4096];\n", f);
    fputs("    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);\n", f);
    fputs("    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 64, 64))\n        return 1;\n", f);
    fputs("    printf(\"%s\\n\", (const char *)glGetString(GL_RENDERER));\n", f);
    fputs("    glFeedbackBuffer(4096, GL_3D_COLOR, fb);\n    glRenderMode(GL_FEEDBACK);\n", f);
    double o[6];
    ortho_of(c, o);
    if (s->perspective)
        fputs("    glMatrixMode(GL_PROJECTION);\n    glFrustum(-1, 1, -1, 1, 0.25, 1e4);\n"
              "    glEnable(0x864F); /* GL_DEPTH_CLAMP: keep points at infinity */\n", f);
    else
        fprintf(f, "    glMatrixMode(GL_PROJECTION);\n    glOrtho(%.9g, %.9g, %.9g, %.9g, %.9g, %.9g);\n", o[0], o[1],
                o[2], o[3], o[4], o[5]);
    fputs("    glMatrixMode(GL_MODELVIEW);\n", f);
    if (!is_identity(s->light_mv)) {
        fputs("    glLoadMatrixf(", f);
        vec(f, s->light_mv, 16);
        fputs(");\n", f);
    }
    for (int i = 0; i < CF_LIGHTS; i++) {
        const cf_light *l = &s->light[i], *dl = &d.light[i];
        if (!l->on && minimal) {
            if (i == 0)
                fputs("    glDisable(GL_LIGHT0);\n", f);
            continue;
        }
        lightv(f, i, "GL_AMBIENT", l->ambient, dl->ambient, 4);
        lightv(f, i, "GL_DIFFUSE", l->diffuse, dl->diffuse, 4);
        lightv(f, i, "GL_SPECULAR", l->specular, dl->specular, 4);
        lightv(f, i, "GL_POSITION", l->position, dl->position, 4);
        lightv(f, i, "GL_SPOT_DIRECTION", l->spot_direction, dl->spot_direction, 3);
        lightf(f, i, "GL_SPOT_EXPONENT", l->spot_exponent, dl->spot_exponent);
        lightf(f, i, "GL_SPOT_CUTOFF", l->spot_cutoff, dl->spot_cutoff);
        lightf(f, i, "GL_CONSTANT_ATTENUATION", l->attenuation[0], dl->attenuation[0]);
        lightf(f, i, "GL_LINEAR_ATTENUATION", l->attenuation[1], dl->attenuation[1]);
        lightf(f, i, "GL_QUADRATIC_ATTENUATION", l->attenuation[2], dl->attenuation[2]);
        fprintf(f, l->on ? "    glEnable(GL_LIGHT%d);\n" : "    glDisable(GL_LIGHT%d);\n", i);
    }
    static const char *faces[2] = {"GL_FRONT", "GL_BACK"};
    for (int k = 0; k < 2; k++) {
        const cf_material *m = &s->material[k], *dm = &d.material[k];
        materialv(f, faces[k], "GL_EMISSION", m->emission, dm->emission);
        materialv(f, faces[k], "GL_AMBIENT", m->ambient, dm->ambient);
        materialv(f, faces[k], "GL_DIFFUSE", m->diffuse, dm->diffuse);
        materialv(f, faces[k], "GL_SPECULAR", m->specular, dm->specular);
        if (!minimal || m->shininess != dm->shininess) {
            fprintf(f, "    glMaterialf(%s, GL_SHININESS, ", faces[k]);
            flt(f, m->shininess);
            fputs(");\n", f);
        }
    }
    if (!minimal || !same(s->scene_ambient, d.scene_ambient, 4)) {
        fputs("    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ", f);
        vec(f, s->scene_ambient, 4);
        fputs(");\n", f);
    }
    if (!minimal || s->local_viewer)
        fprintf(f, "    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, %s);\n", s->local_viewer ? "GL_TRUE" : "GL_FALSE");
    if (!minimal || s->two_side)
        fprintf(f, "    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, %s);\n", s->two_side ? "GL_TRUE" : "GL_FALSE");
    if (!minimal || s->separate_specular)
        fprintf(f, "    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, %s);\n",
                s->separate_specular ? "GL_SEPARATE_SPECULAR_COLOR" : "GL_SINGLE_COLOR");
    if (s->color_material)
        fprintf(f, "    glColorMaterial(%s, %s);\n    glEnable(GL_COLOR_MATERIAL);\n", cf_enum_name(s->cm_face),
                cf_enum_name(s->cm_mode));
    if (s->normalize)
        fputs("    glEnable(GL_NORMALIZE);\n", f);
    if (s->rescale)
        fputs("    glEnable(GL_RESCALE_NORMAL);\n", f);
    if (!minimal)
        fputs("    glShadeModel(GL_SMOOTH);\n    glDisable(GL_CULL_FACE);\n", f);
    fputs("    glEnable(GL_LIGHTING);\n", f);
    if (!same(s->mv, s->light_mv, 16)) {
        fputs("    glLoadMatrixf(", f);
        vec(f, s->mv, 16);
        fputs(");\n", f);
    }
    if (c->prim == CF_RASTER || c->prim == CF_EVAL_POLE)
        write_special(f, c);
    else
        write_vertices(f, c);
    size_t nv = c->prim == CF_TRIANGLES ? 6 * c->mesh.ntri : c->mesh.n;
    fputs("    int n = glRenderMode(GL_RENDER);\n", f);
    /* The specification's answers, from the truth evaluator: front and
     * (two-sided lighting) back colour of each vertex, in issue order. */
    fputs("    static const double spec[][8] = {\n", f);
    for (size_t k = 0; k < nv; k++) {
        size_t i = vertex_at(c, k);
        static const float white[4] = {1, 1, 1, 1};
        cf_truth t;
        cf_truth_eval(s, c->mesh.pos + 4 * i, c->mesh.nrm + 3 * i, c->per_vertex_color ? c->mesh.col + 4 * i : white,
                      &t);
        const double *b = s->two_side ? t.back : t.front;
        fprintf(f, "        {%.6f, %.6f, %.6f, %.6f, %.6f, %.6f, %.6f, %.6f},\n", t.front[0], t.front[1], t.front[2],
                t.front[3], b[0], b[1], b[2], b[3]);
    }
    fputs("    };\n", f);
    fprintf(f, "    const int nspec = %zu;\n", nv);
    fputs("    /* Feedback: GL_POLYGON_TOKEN n v..., or GL_POINT_TOKEN v; each v is x y z r g b a.\n"
          "     * A back-facing triangle (clockwise on screen) shows the back colour. */\n"
          "    for (int i = 0, v = 0; i < n;) {\n"
          "        int token = (int)fb[i++], count = token == GL_POLYGON_TOKEN ? (int)fb[i++] : 1;\n"
          "        const GLfloat *p = fb + i;\n"
          "        double area = 0;\n"
          "        for (int k = 0; k < count; k++)\n"
          "            area += p[7 * k] * p[7 * ((k + 1) % count) + 1] - p[7 * ((k + 1) % count)] * p[7 * k + 1];\n"
          "        for (int k = 0; k < count; k++, v++, i += 7) {\n"
          "            const double *want = spec[v % nspec] + (area < 0 ? 4 : 0);\n"
          "            printf(\"vertex %d (%s): got %.6f %.6f %.6f %.6f   specification %.6f %.6f %.6f %.6f\\n\", v,\n"
          "                   area < 0 ? \"back-facing\" : \"front-facing\", fb[i + 3], fb[i + 4], fb[i + 5],\n"
          "                   fb[i + 6], want[0], want[1], want[2], want[3]);\n"
          "        }\n"
          "    }\n",
          f);
    fputs("    OSMesaDestroyContext(ctx);\n    return 0;\n}\n", f);
}
