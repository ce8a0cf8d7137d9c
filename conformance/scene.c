/* scene.c: the image scenes of tools/common (the 24 teapots, the bunny,
 * spheres at any tessellation) through litgl and through Mesa:
 *
 *   - per-vertex: GL_FEEDBACK of the whole scene, litgl (float) against
 *     Mesa and against litgl's double reference (LITGL_DOUBLE, which runs
 *     lgl_reference_light for every vertex), primitive by primitive;
 *   - images: PNGs written through OpenImageIO (tools/common/image.h),
 *     compared by `litgl-conform compare`.
 *
 *   litgl-conform scene --kind teapots|bunny|sphere [--tess N] --out DIR
 *                       [--size WxH] [--mesa-only] [--specular phong] [--orbit K N]
 *
 * --specular phong: litgl with Phong's specular model (LITGL_PHONG).  Mesa
 * has no such model, so Mesa is not drawn: litgl's feedback is compared
 * with its double reference, and litgl.png goes to `compare` against the
 * oracle drawn with --specular phong.
 *
 * --shading adaptive --tolerance L: litgl's images with adaptive shading
 * (LITGL_SHADING); exit status 3 where this build has no such control.
 */
#include <GL/litgl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "common/image.h"
#include "common/orbit.h"
#include "common/scene.h"
#include "conf.h"

typedef struct prim {
    int n;
    cf_fbvert v[3];
} prim;

typedef struct fb {
    size_t count;
    prim *p;
    size_t nonfinite;
} fb;

/* --orbit K N: every render with light 0 at frame K of the N-frame orbit
 * (tools/common/orbit.h, litgl-bench's wobble), N 0: the scene's own rig. */
static int orbit_frame, orbit_frames;

static void draw_scene(const tc_scene *sc, int w, int h)
{
    if (orbit_frames > 0)
        tc_orbit_render(sc, w, h, orbit_frame, orbit_frames);
    else
        tc_scene_render(sc, w, h);
}

static void parse_triangles(const GLfloat *buf, int len, fb *out)
{
    out->p = malloc(((size_t)len / 23 + 1) * sizeof *out->p);
    out->count = 0;
    out->nonfinite = 0;
    for (int i = 0; i < len;) {
        int token = (int)buf[i++], nv;
        if (token == GL_PASS_THROUGH_TOKEN) {
            i++;
            continue;
        }
        nv = token == GL_POLYGON_TOKEN ? (int)buf[i++] : token == GL_LINE_TOKEN || token == GL_LINE_RESET_TOKEN ? 2 : 1;
        prim *p = &out->p[out->count];
        p->n = nv < 3 ? nv : 3;
        for (int k = 0; k < nv; k++, i += 7) {
            const cf_fbvert *v = (const cf_fbvert *)(buf + i);
            if (!(isfinite(v->r) && isfinite(v->g) && isfinite(v->b) && isfinite(v->a)))
                out->nonfinite++;
            if (k < 3)
                p->v[k] = *v;
        }
        /* a polygon the clipper cut (more vertices) is compared by its
         * first three, as both streams clip the same positions alike */
        if (nv >= 3)
            out->count++;
    }
}

static int render_feedback(const tc_scene *sc, int w, int h, enum cf_lighter who, fb *out)
{
    void *ctx = cf_render_begin(who, w, h);
    if (!ctx)
        return -1;
    size_t cap = sc->mesh.triangle_count * 3 * 23 * (sc->kind == TC_SCENE_TEAPOTS ? 24 : 1) / 3 + 4096;
    GLfloat *buf = malloc(cap * sizeof(GLfloat));
    glFeedbackBuffer((GLsizei)cap, GL_3D_COLOR, buf);
    glRenderMode(GL_FEEDBACK);
    draw_scene(sc, w, h);
    int len = glRenderMode(GL_RENDER);
    if (len < 0)
        fprintf(stderr, "litgl-conform scene: feedback overflow\n");
    parse_triangles(buf, len < 0 ? 0 : len, out);
    free(buf);
    cf_render_end(ctx);
    return len < 0 ? -1 : 0;
}

static int cmp_vert(const cf_fbvert *a, const cf_fbvert *b)
{
    if (a->x != b->x)
        return a->x < b->x ? -1 : 1;
    if (a->y != b->y)
        return a->y < b->y ? -1 : 1;
    if (a->z != b->z)
        return a->z < b->z ? -1 : 1;
    return 0;
}

static int cmp_prim(const void *pa, const void *pb)
{
    const prim *a = pa, *b = pb;
    for (int k = 0; k < 3; k++) {
        int c = cmp_vert(&a->v[k], &b->v[k]);
        if (c)
            return c;
    }
    return 0;
}

static int cmp_vert_q(const void *a, const void *b)
{
    return cmp_vert(a, b);
}

static void sort_prims(fb *f)
{
    for (size_t i = 0; i < f->count; i++)
        qsort(f->p[i].v, 3, sizeof(cf_fbvert), cmp_vert_q);
    qsort(f->p, f->count, sizeof(prim), cmp_prim);
}

static bool same_positions(const prim *a, const prim *b)
{
    for (int k = 0; k < 3; k++)
        if (fabsf(a->v[k].x - b->v[k].x) > 1e-2f || fabsf(a->v[k].y - b->v[k].y) > 1e-2f)
            return false;
    return true;
}

/* Vertex by vertex, in draw order when the two streams line up (they do:
 * one-sided scenes draw identically), else after sorting both. */
static int compare_fb(fb *a, fb *b, cf_stats *out)
{
    memset(out, 0, sizeof *out);
    if (a->count != b->count)
        return -1;
    bool ordered = true;
    for (size_t i = 0; i < a->count && ordered; i++)
        ordered = same_positions(&a->p[i], &b->p[i]);
    if (!ordered) {
        sort_prims(a);
        sort_prims(b);
    }
    for (size_t i = 0; i < a->count; i++) {
        if (!same_positions(&a->p[i], &b->p[i]))
            return -1;
        for (int k = 0; k < 3; k++) {
            const cf_fbvert *x = &a->p[i].v[k], *y = &b->p[i].v[k];
            double d = fmax(fmax(fabs(x->r - y->r), fabs(x->g - y->g)), fmax(fabs(x->b - y->b), fabs(x->a - y->a)));
            cf_stats_add(out, isnan(d) ? 255 : d * 255);
        }
    }
    return 0;
}

static int render_image(const tc_scene *sc, int w, int h, enum cf_lighter who, const char *path)
{
    void *ctx = cf_render_begin(who, w, h);
    if (!ctx)
        return -1;
    draw_scene(sc, w, h);
    glFinish();
    tc_image img = {w, h, 4, true, cf_context_pixels(ctx)};
    tc_err err;
    int rc = tc_image_write(path, &img, 0, &err);
    if (rc)
        fprintf(stderr, "litgl-conform scene: %s\n", err.msg);
    cf_render_end(ctx);
    return rc;
}

static const char *driver_name(void)
{
    return strstr(cf_renderer(), "softpipe") ? "softpipe" : "llvmpipe";
}

int cf_cmd_scene(int argc, char **argv)
{
    tc_scene_options opt = {TC_SCENE_SPHERE, 0, false, NULL};
    const char *outdir = ".";
    int w = 0, h = 0;
    bool mesa_only = false;
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--kind") && i + 1 < argc) {
            if (tc_scene_parse_kind(argv[++i], &opt.kind))
                return 2;
        } else if (!strcmp(argv[i], "--tess") && i + 1 < argc) {
            opt.tess = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--out") && i + 1 < argc) {
            outdir = argv[++i];
        } else if (!strcmp(argv[i], "--size") && i + 1 < argc) {
            if (sscanf(argv[++i], "%dx%d", &w, &h) != 2)
                return 2;
        } else if (!strcmp(argv[i], "--orbit") && i + 2 < argc) {
            orbit_frame = atoi(argv[++i]);
            orbit_frames = atoi(argv[++i]);
            if (orbit_frames < 1 || orbit_frames > 1000 || orbit_frame < 0 || orbit_frame >= orbit_frames)
                return 2;
        } else if (!strcmp(argv[i], "--mesa-only")) {
            mesa_only = true;
        } else if (!strcmp(argv[i], "--shading") && i + 1 < argc) {
            if (strcmp(argv[++i], "adaptive") == 0) {
#ifndef LITGL_SHADING
                fprintf(stderr, "litgl-conform scene: this litgl has no adaptive shading (no such control)\n");
                return 3;
#endif
                if (cf_tolerance <= 0)
                    cf_tolerance = 2;
            } else if (strcmp(argv[i], "vertex") == 0) {
                cf_tolerance = 0;
            } else {
                return 2;
            }
        } else if (!strcmp(argv[i], "--tolerance") && i + 1 < argc) {
            cf_tolerance = (float)atof(argv[++i]);
        } else if (!strcmp(argv[i], "--specular") && i + 1 < argc) {
            cf_phong = !strcmp(argv[++i], "phong");
            if (!cf_phong && strcmp(argv[i], "blinn"))
                return 2;
        } else {
            fprintf(stderr, "litgl-conform scene: unknown argument %s\n", argv[i]);
            return 2;
        }
    }
    if (w <= 0 || h <= 0) {
        w = opt.kind == TC_SCENE_TEAPOTS ? 500 : 480;
        h = opt.kind == TC_SCENE_TEAPOTS ? 600 : 480;
    }
    tc_scene sc;
    tc_err err;
    if (tc_scene_load(&sc, &opt, &err)) {
        fprintf(stderr, "litgl-conform scene: %s\n", err.msg);
        return 1;
    }
    char path[4096];
    fb lit = {0}, mesa = {0}, dbl = {0};
    if (!cf_phong) {
        render_feedback(&sc, w, h, CF_MESA, &mesa);
        snprintf(path, sizeof path, "%s/mesa-%s.png", outdir, driver_name());
        render_image(&sc, w, h, CF_MESA, path);
    }
    cf_progress("scene", 1, 4);
    cf_stats s_mesa = {0}, s_dbl = {0};
    int ok_mesa = 0, ok_dbl = 0;
    if (!mesa_only) {
        render_feedback(&sc, w, h, CF_LITGL_FLOAT, &lit);
        cf_progress("scene", 2, 4);
        render_feedback(&sc, w, h, CF_LITGL_DOUBLE, &dbl);
        cf_progress("scene", 3, 4);
        snprintf(path, sizeof path, "%s/litgl.png", outdir);
        render_image(&sc, w, h, CF_LITGL_FLOAT, path);
        ok_mesa = cf_phong ? 0 : compare_fb(&lit, &mesa, &s_mesa);
        /* compare_fb may have sorted lit; sort dbl the same way if needed. */
        ok_dbl = compare_fb(&lit, &dbl, &s_dbl);
    }
    cf_progress("scene", 4, 4);
    printf("{\"kind\": \"scene\", \"scene\": \"%s\", \"tess\": %d, \"width\": %d, \"height\": %d, "
           "\"triangles\": %zu, \"renderer\": ",
           tc_scene_kind_name(opt.kind), sc.tess, w, h, cf_phong ? lit.count : mesa.count);
    cf_json_string(stdout, cf_renderer());
    printf(", \"specular\": \"%s\"", cf_phong ? "phong" : "blinn");
    printf(", \"driver\": \"%s\", \"mesa_only\": %s, \"matched\": %s, \"nonfinite\": %zu, ", driver_name(),
           mesa_only ? "true" : "false", ok_mesa == 0 && ok_dbl == 0 ? "true" : "false", lit.nonfinite + dbl.nonfinite);
    cf_stats_json(stdout, "litgl_vs_mesa", &s_mesa);
    printf(", ");
    cf_stats_json(stdout, "litgl_vs_reference", &s_dbl);
    printf("}\n");
    free(lit.p);
    free(mesa.p);
    free(dbl.p);
    tc_scene_free(&sc);
    return 0;
}

/* One comparison: image statistics over the pixels either image covers
 * (alpha > 0), and OpenImageIO's whole-image comparison. */
static int compare_one(const char *pa, const char *pb, const char *pdiff, float gain)
{
    tc_image a, b;
    tc_err err;
    if (tc_image_read_rgba8(pa, &a, &err) || tc_image_read_rgba8(pb, &b, &err)) {
        fprintf(stderr, "litgl-conform compare: %s\n", err.msg);
        return 1;
    }
    tc_image_stats st;
    if (tc_image_compare(&a, &b, 3, &st, &err) || tc_image_write_diff(pdiff, &a, &b, 3, gain, &err)) {
        fprintf(stderr, "litgl-conform compare: %s\n", err.msg);
        return 1;
    }
    size_t covered = 0, within1 = 0, within2 = 0;
    double sum = 0;
    int max = 0;
    for (size_t i = 0; i < (size_t)a.width * (size_t)a.height; i++) {
        const unsigned char *p = a.pixels + 4 * i, *q = b.pixels + 4 * i;
        if (p[3] == 0 && q[3] == 0)
            continue;
        int d = 0;
        for (int k = 0; k < 3; k++)
            d = abs(p[k] - q[k]) > d ? abs(p[k] - q[k]) : d;
        covered++;
        sum += d;
        within1 += d <= 1;
        within2 += d <= 2;
        max = d > max ? d : max;
    }
    printf("{\"kind\": \"compare\", \"a\": ");
    cf_json_string(stdout, pa);
    printf(", \"b\": ");
    cf_json_string(stdout, pb);
    printf(", \"covered\": %zu, \"max\": %d, \"mean\": %.4f, \"within1\": %zu, \"within2\": %zu, "
           "\"oiio_max\": %d, \"oiio_mean\": %.5f, \"oiio_differing\": %zu, \"oiio_beyond_two\": %zu}\n",
           covered, max, covered ? sum / (double)covered : 0.0, within1, within2, st.max_diff, st.mean_diff,
           st.differing, st.beyond_two);
    fflush(stdout);
    tc_image_free(&a);
    tc_image_free(&b);
    return 0;
}

/* compare A B DIFF [--gain G] [A B DIFF [--gain G]]...: one JSON line per
 * comparison, in order (one process loads OpenImageIO once for all). */
int cf_cmd_compare(int argc, char **argv)
{
    if (argc < 3)
        return 2;
    int rc = 0;
    for (int i = 0; i + 2 < argc;) {
        float gain = 16.0f;
        const char *a = argv[i], *b = argv[i + 1], *diff = argv[i + 2];
        i += 3;
        if (i + 1 < argc && !strcmp(argv[i], "--gain")) {
            gain = (float)atof(argv[i + 1]);
            i += 2;
        }
        rc |= compare_one(a, b, diff, gain);
    }
    return rc;
}
