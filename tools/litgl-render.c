#define _POSIX_C_SOURCE 200809L
/* litgl-render: draw a scene headlessly through litgl into OSMesa (or an
 * EGL pbuffer on the surfaceless platform) and write a PNG; with
 * --compare, draw it again with Mesa's own lighting (litgl bypassed) and
 * report how far the two pictures differ.
 *
 * Each picture gets a fresh context, so nothing carries over from one to
 * the other but the loaded meshes.
 */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

#include <GL/litgl.h>

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "common/image.h"
#include "common/options.h"
#include "common/scene.h"

#define DIFF_GAIN 64.0f /* a 1-level difference shows as 64 levels */
#define MAX_SIDE 16384

typedef enum backend { BACKEND_OSMESA, BACKEND_EGL } backend;

typedef struct options {
    tc_scene_kind scene;
    backend backend;
    int width, height;
    const char *out; /* NULL: <scene>.png */
    bool mesa, compare, strict, immediate;
    GLint precision; /* 0: litgl's default */
    const char *precision_name;
    GLint specular; /* LITGL_BLINN, LITGL_PHONG; 0: litgl's default */
    int tess; /* 0: the scene's default */
    GLint shading;       /* 0: litgl's default */
    float tolerance;     /* 0: litgl's default */
    float refine_budget; /* < 0: litgl's default */
    int time_frames;     /* --time N: frames timed after the picture */
    const char *data;
} options;

static void usage(FILE *f)
{
    fprintf(f,
        "usage: litgl-render [options]\n"
        "Render a lit scene headlessly (OSMesa or EGL) through litgl and write a PNG.\n"
        "\n"
        "  --scene teapots|sphere|bunny  what to draw (default teapots: the Red\n"
        "                                Book's 24 material teapots)\n"
        "  --backend osmesa|egl          the GL underneath: OSMesa (default), or\n"
        "                                EGL on Mesa's surfaceless platform with\n"
        "                                a pbuffer\n"
        "  --size WxH                    image size in pixels (default 500x600)\n"
        "  --out FILE                    output image (default <scene>.png)\n"
        "  --mesa                        bypass litgl: Mesa does the lighting\n"
        "  --precision fast|float|double litgl's lighting precision\n"
        "  --shading vertex|adaptive     litgl's shading (adaptive: triangles\n"
        "                                refined until within the tolerance)\n"
        "  --tolerance L                 adaptive shading's tolerance, 8-bit levels\n"
        "  --refine-budget M             adaptive shading's vertex budget, times\n"
        "                                each draw's own vertices\n"
        "  --time N                      draw N more frames and print the median\n"
        "                                frame time\n"
        "  --specular blinn|phong        litgl's specular model: GL's Blinn\n"
        "                                (n.h)^s or Phong's (r.v)^s (an extension)\n"
        "  --compare                     render with litgl into FILE and with Mesa\n"
        "                                into <stem>-mesa.png, write <stem>-diff.png\n"
        "                                (|litgl - mesa| x %g) and report the\n"
        "                                difference; the verdict's tolerance is: no\n"
        "                                pixel more than 2 levels apart and at least\n"
        "                                99.9%% within 1\n"
        "  --strict                      with --compare: exit 1 if the verdict fails\n"
        "  --immediate                   draw with glBegin/glEnd instead of vertex\n"
        "                                arrays and glDrawElements\n"
        "  --tess N                      teapots: subdivisions per patch side\n"
        "                                (default 14); sphere: stacks, with 2N\n"
        "                                slices (default 32); bunny: unused\n"
        "  --data DIR                    reference data directory (default\n"
        "                                $LITGL_DATA, else %s)\n"
        "  --help                        show this and exit\n"
        "\n"
        "Exit status: 0 on success, 1 on a failure (or a failed --strict\n"
        "comparison), 2 on a bad command line.\n",
        (double)DIFF_GAIN, tc_default_data_dir());
}

static int bad_usage(const char *fmt, const char *arg)
{
    return tc_usage_error("litgl-render", fmt, arg);
}

static bool parse_precision(const char *s, GLint *out)
{
    static const struct {
        const char *name;
        GLint value;
    } names[] = {{"fast", LITGL_FAST}, {"float", LITGL_FLOAT}, {"double", LITGL_DOUBLE}};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(s, names[i].name) == 0) {
            *out = names[i].value;
            return true;
        }
    return false;
}

/* Options that take a value accept "--opt VALUE" and "--opt=VALUE".
 * Returns -1 to go on, else the exit status. */
static int parse_args(int argc, char **argv, options *o)
{
    memset(o, 0, sizeof *o);
    o->scene = TC_SCENE_TEAPOTS;
    o->width = 500;
    o->height = 600;
    o->refine_budget = -1;
    static const char *const valued[] = {"--scene", "--size", "--out", "--precision", "--specular", "--shading",
                                         "--tolerance", "--refine-budget", "--time",
                                         "--tess", "--data", "--backend", NULL};
    tc_args args;
    tc_args_init(&args, "litgl-render", argc, argv, valued);
    int more;
    while ((more = tc_args_next(&args)) == 1) {
        const char *name = args.name, *value = args.value, *arg = args.arg;
        long n;
        if (strcmp(name, "--help") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(name, "--scene") == 0) {
            if (tc_scene_parse_kind(value, &o->scene))
                return bad_usage("unknown scene '%s' (teapots, sphere or bunny)", value);
        } else if (strcmp(name, "--backend") == 0) {
            if (strcmp(value, "osmesa") == 0)
                o->backend = BACKEND_OSMESA;
            else if (strcmp(value, "egl") == 0)
                o->backend = BACKEND_EGL;
            else
                return bad_usage("unknown backend '%s' (osmesa or egl)", value);
        } else if (strcmp(name, "--size") == 0) {
            if (!tc_parse_size(value, MAX_SIDE, &o->width, &o->height))
                return bad_usage("bad size '%s' (WxH, each 1..16384)", value);
        } else if (strcmp(name, "--out") == 0) {
            if (!*value)
                return bad_usage("empty output file name%s", "");
            o->out = value;
        } else if (strcmp(name, "--precision") == 0) {
            if (!parse_precision(value, &o->precision))
                return bad_usage("unknown precision '%s' (fast, float or double)", value);
            o->precision_name = value;
        } else if (strcmp(name, "--shading") == 0) {
            if (strcmp(value, "vertex") == 0)
                o->shading = LITGL_VERTEX;
            else if (strcmp(value, "adaptive") == 0)
                o->shading = LITGL_ADAPTIVE;
            else
                return bad_usage("unknown shading '%s' (vertex or adaptive)", value);
        } else if (strcmp(name, "--tolerance") == 0 || strcmp(name, "--refine-budget") == 0) {
            char *end;
            double d = strtod(value, &end);
            bool tol = strcmp(name, "--tolerance") == 0;
            if (end == value || *end || !(d >= 0) || d > 1e30 || (tol && d == 0))
                return bad_usage(tol ? "bad tolerance '%s' (a positive number)"
                                     : "bad budget '%s' (a non-negative number)", value);
            if (tol)
                o->tolerance = (float)d;
            else
                o->refine_budget = (float)d;
        } else if (strcmp(name, "--time") == 0) {
            if (!tc_parse_long(value, 1, 100000, &n))
                return bad_usage("bad frame count '%s' (an integer 1..100000)", value);
            o->time_frames = (int)n;
        } else if (strcmp(name, "--specular") == 0) {
            if (strcmp(value, "blinn") == 0)
                o->specular = LITGL_BLINN;
            else if (strcmp(value, "phong") == 0)
                o->specular = LITGL_PHONG;
            else
                return bad_usage("unknown specular model '%s' (blinn or phong)", value);
        } else if (strcmp(name, "--tess") == 0) {
            if (!tc_parse_long(value, 1, 8192, &n))
                return bad_usage("bad tessellation '%s' (an integer 1..8192)", value);
            o->tess = (int)n;
        } else if (strcmp(name, "--data") == 0) {
            if (!*value)
                return bad_usage("empty data directory%s", "");
            o->data = value;
        } else if (strcmp(name, "--mesa") == 0) {
            o->mesa = true;
        } else if (strcmp(name, "--compare") == 0) {
            o->compare = true;
        } else if (strcmp(name, "--strict") == 0) {
            o->strict = true;
        } else if (strcmp(name, "--immediate") == 0) {
            o->immediate = true;
        } else {
            return bad_usage("unknown option '%s'", arg);
        }
    }
    if (more)
        return more;
    if (o->mesa && o->compare)
        return bad_usage("--mesa and --compare do not go together (--compare "
                         "renders with both)%s", "");
    if (o->strict && !o->compare)
        return bad_usage("--strict needs --compare%s", "");
    return -1;
}

/* litgl's process-wide counters, to show which pipeline lit a picture. */
typedef struct litgl_counts {
    long long lit_vertices, lit_draws, forwarded_draws;
} litgl_counts;

static litgl_counts read_counts(void)
{
    litgl_counts c = {0, 0, 0};
    litglGetInteger64v(LITGL_LIT_VERTICES, &c.lit_vertices);
    litglGetInteger64v(LITGL_LIT_DRAWS, &c.lit_draws);
    litglGetInteger64v(LITGL_FORWARDED_DRAWS, &c.forwarded_draws);
    return c;
}

/* A fresh context to draw one picture in: OSMesa drawing into `pixels`,
 * or an EGL context and pbuffer read back into them. */
typedef struct surface {
    backend kind;
    int width, height;
    unsigned char *pixels; /* RGBA, bottom-up */
    OSMesaContext osmesa;
    EGLDisplay dpy;
    EGLContext egl;
    EGLSurface pbuffer;
} surface;

static void surface_close(surface *s)
{
    if (s->osmesa) {
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(s->osmesa);
    }
    if (s->dpy != EGL_NO_DISPLAY) {
        eglMakeCurrent(s->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (s->pbuffer != EGL_NO_SURFACE)
            eglDestroySurface(s->dpy, s->pbuffer);
        if (s->egl != EGL_NO_CONTEXT)
            eglDestroyContext(s->dpy, s->egl);
        eglTerminate(s->dpy);
    }
    free(s->pixels);
    memset(s, 0, sizeof *s);
}

static int open_osmesa(surface *s, tc_err *err)
{
    s->osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!s->osmesa)
        return tc_fail(err, "OSMesaCreateContextExt failed");
    if (!OSMesaMakeCurrent(s->osmesa, s->pixels, GL_UNSIGNED_BYTE, s->width, s->height))
        return tc_fail(err, "OSMesaMakeCurrent failed for %dx%d", s->width, s->height);
    return 0;
}

/* Mesa's surfaceless platform: no window system, no GPU needed. */
static int open_egl(surface *s, tc_err *err)
{
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get_display)
        return tc_fail(err, "EGL has no eglGetPlatformDisplayEXT");
    s->dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    EGLint major, minor, n = 0;
    if (s->dpy == EGL_NO_DISPLAY || !eglInitialize(s->dpy, &major, &minor))
        return tc_fail(err, "no EGL surfaceless display (EGL error 0x%x)", eglGetError());
    static const EGLint config_attribs[] = {
        EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
        EGL_DEPTH_SIZE, 24, EGL_NONE,
    };
    EGLConfig config;
    if (!eglBindAPI(EGL_OPENGL_API) || !eglChooseConfig(s->dpy, config_attribs, &config, 1, &n) || n < 1)
        return tc_fail(err, "no EGL config for OpenGL with an RGBA8 pbuffer and depth");
    /* No attributes: a compatibility context, which GL 1.x lighting needs. */
    s->egl = eglCreateContext(s->dpy, config, EGL_NO_CONTEXT, NULL);
    if (s->egl == EGL_NO_CONTEXT)
        return tc_fail(err, "eglCreateContext failed (EGL error 0x%x)", eglGetError());
    const EGLint pbuffer_attribs[] = {EGL_WIDTH, s->width, EGL_HEIGHT, s->height, EGL_NONE};
    s->pbuffer = eglCreatePbufferSurface(s->dpy, config, pbuffer_attribs);
    if (s->pbuffer == EGL_NO_SURFACE)
        return tc_fail(err, "eglCreatePbufferSurface %dx%d failed (EGL error 0x%x)", s->width, s->height,
                       eglGetError());
    if (!eglMakeCurrent(s->dpy, s->pbuffer, s->pbuffer, s->egl))
        return tc_fail(err, "eglMakeCurrent failed (EGL error 0x%x)", eglGetError());
    return 0;
}

static int surface_open(surface *s, const options *o, tc_err *err)
{
    *s = (surface){.kind = o->backend, .width = o->width, .height = o->height,
                   .dpy = EGL_NO_DISPLAY, .egl = EGL_NO_CONTEXT, .pbuffer = EGL_NO_SURFACE};
    s->pixels = malloc((size_t)o->width * (size_t)o->height * 4);
    if (!s->pixels)
        return tc_fail(err, "out of memory for a %dx%d image", o->width, o->height);
    int rc = s->kind == BACKEND_EGL ? open_egl(s, err) : open_osmesa(s, err);
    if (rc)
        surface_close(s);
    return rc;
}

/* After glFinish: the picture into s->pixels (OSMesa drew it there). */
static void surface_read(surface *s)
{
    if (s->kind == BACKEND_EGL) {
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, s->width, s->height, GL_RGBA, GL_UNSIGNED_BYTE, s->pixels);
    }
}

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* --time: the median of N frames drawn and finished, wall clock. */
static void print_frame_time(const tc_scene *scene, const options *o, bool bypass)
{
    double *ms = malloc((size_t)o->time_frames * sizeof *ms);
    if (!ms)
        return;
    long long v0 = 0, v1 = 0;
    litglGetInteger64v(LITGL_REFINED_VERTICES, &v0);
    for (int i = 0; i < o->time_frames; i++) {
        struct timespec a, b;
        clock_gettime(CLOCK_MONOTONIC, &a);
        tc_scene_render(scene, o->width, o->height);
        glFinish();
        clock_gettime(CLOCK_MONOTONIC, &b);
        ms[i] = (double)(b.tv_sec - a.tv_sec) * 1e3 + (double)(b.tv_nsec - a.tv_nsec) / 1e6;
    }
    litglGetInteger64v(LITGL_REFINED_VERTICES, &v1);
    qsort(ms, (size_t)o->time_frames, sizeof *ms, compare_doubles);
    printf("  %s: frame %.2f ms (median of %d), %lld refined vertices per frame\n", bypass ? "mesa" : "litgl",
           ms[o->time_frames / 2], o->time_frames, (v1 - v0) / o->time_frames);
    free(ms);
}

/* Render one picture in a fresh context into img (RGBA, bottom-up). */
static int render(const tc_scene *scene, const options *o, bool bypass,
                  tc_image *img, litgl_counts *used, tc_err *err)
{
    memset(img, 0, sizeof *img);
    surface s;
    if (surface_open(&s, o, err))
        return -1;
    if (bypass)
        litglParameteri(LITGL_BYPASS, GL_TRUE);
    if (o->precision)
        litglParameteri(LITGL_PRECISION, o->precision);
    if (o->shading)
        litglParameteri(LITGL_SHADING, o->shading);
    if (o->tolerance > 0)
        litglParameterf(LITGL_TOLERANCE, o->tolerance);
    if (o->refine_budget >= 0)
        litglParameterf(LITGL_REFINE_BUDGET, o->refine_budget);
    if (o->specular)
        litglParameteri(LITGL_SPECULAR, o->specular);
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        surface_close(&s);
        return tc_fail(err, "litgl rejected its settings (GL error 0x%04x)", e);
    }

    litgl_counts before = read_counts();
    tc_scene_render(scene, o->width, o->height);
    glFinish();
    if (o->time_frames > 0)
        print_frame_time(scene, o, bypass);
    surface_read(&s);
    e = glGetError();
    litgl_counts after = read_counts();
    used->lit_vertices = after.lit_vertices - before.lit_vertices;
    used->lit_draws = after.lit_draws - before.lit_draws;
    used->forwarded_draws = after.forwarded_draws - before.forwarded_draws;

    unsigned char *pixels = s.pixels;
    s.pixels = NULL;
    surface_close(&s);
    if (e != GL_NO_ERROR) {
        free(pixels);
        return tc_fail(err, "GL error 0x%04x while drawing", e);
    }
    *img = (tc_image){.width = o->width, .height = o->height, .channels = 4,
                      .bottom_up = true, .pixels = pixels};
    return 0;
}

static void print_counts(const char *who, const litgl_counts *c)
{
    printf("  %s: litgl lit %lld vertices in %lld draws; %lld draws forwarded\n",
           who, c->lit_vertices, c->lit_draws, c->forwarded_draws);
}

/* <out without its extension><suffix>, e.g. teapots.png -> teapots-mesa.png */
static int sibling_path(char *buf, size_t len, const char *out, const char *suffix)
{
    const char *slash = strrchr(out, '/');
    const char *dot = strrchr(out, '.');
    size_t stem = dot && (!slash || dot > slash + 1) ? (size_t)(dot - out) : strlen(out);
    int n = snprintf(buf, len, "%.*s%s", (int)stem, out, suffix);
    return n < 0 || (size_t)n >= len ? -1 : 0;
}

static double percent(size_t part, size_t whole)
{
    return whole ? 100.0 * (double)part / (double)whole : 0.0;
}

/* The picture and the verdict for --compare. */
static int compare(const tc_scene *scene, const options *o, const char *out)
{
    char mesa_path[4096], diff_path[4096];
    if (sibling_path(mesa_path, sizeof mesa_path, out, "-mesa.png") ||
        sibling_path(diff_path, sizeof diff_path, out, "-diff.png")) {
        fprintf(stderr, "litgl-render: output name too long: %s\n", out);
        return 1;
    }
    tc_err err;
    tc_image lit, mesa;
    litgl_counts lit_counts, mesa_counts;
    if (render(scene, o, false, &lit, &lit_counts, &err)) {
        fprintf(stderr, "litgl-render: litgl render: %s\n", err.msg);
        return 1;
    }
    if (render(scene, o, true, &mesa, &mesa_counts, &err)) {
        fprintf(stderr, "litgl-render: Mesa render: %s\n", err.msg);
        tc_image_free(&lit);
        return 1;
    }
    tc_image_stats st;
    int rc = tc_image_write(out, &lit, 3, &err) ||
             tc_image_write(mesa_path, &mesa, 3, &err) ||
             tc_image_compare(&lit, &mesa, 3, &st, &err) ||
             tc_image_write_diff(diff_path, &lit, &mesa, 3, DIFF_GAIN, &err);
    tc_image_free(&lit);
    tc_image_free(&mesa);
    if (rc) {
        fprintf(stderr, "litgl-render: %s\n", err.msg);
        return 1;
    }

    size_t within_one = st.pixels - st.beyond_one;
    bool pass = st.max_diff <= 2 && within_one * 1000 >= st.pixels * 999;
    printf("litgl-render: %s %dx%d on %s, litgl (%s, %s) vs Mesa\n",
           tc_scene_kind_name(o->scene), o->width, o->height,
           o->backend == BACKEND_EGL ? "EGL" : "OSMesa",
           o->precision_name ? o->precision_name : "default precision",
           o->immediate ? "immediate mode" : "vertex arrays");
    print_counts("litgl picture", &lit_counts);
    print_counts("Mesa picture ", &mesa_counts);
    printf("  wrote %s, %s, %s (|litgl - mesa| x %g)\n", out, mesa_path, diff_path,
           (double)DIFF_GAIN);
    printf("  max difference:   %d level%s (at x=%d, y=%d from the top)\n",
           st.max_diff, st.max_diff == 1 ? "" : "s", st.max_x, st.max_y);
    printf("  mean difference:  %.6f levels per channel value\n", st.mean_diff);
    printf("  differing pixels: %zu of %zu (%.3f%%)\n", st.differing, st.pixels,
           percent(st.differing, st.pixels));
    printf("  more than 1 apart: %zu (%.3f%%); within 1: %zu (%.3f%%)\n",
           st.beyond_one, percent(st.beyond_one, st.pixels), within_one,
           percent(within_one, st.pixels));
    printf("verdict: %s (tolerance: no pixel more than 2 levels apart and at "
           "least 99.9%% within 1)\n", pass ? "PASS" : "FAIL");
    return pass || !o->strict ? 0 : 1;
}

int main(int argc, char **argv)
{
    options o;
    int status = parse_args(argc, argv, &o);
    if (status >= 0)
        return status;
    if (o.tess && o.scene == TC_SCENE_BUNNY)
        fprintf(stderr, "litgl-render: note: --tess does not apply to the bunny\n");

    char default_out[64];
    snprintf(default_out, sizeof default_out, "%s.png", tc_scene_kind_name(o.scene));
    const char *out = o.out ? o.out : default_out;

    tc_scene scene;
    tc_err err;
    tc_scene_options so = {.kind = o.scene, .tess = o.tess, .immediate = o.immediate,
                           .data_dir = o.data};
    if (tc_scene_load(&scene, &so, &err)) {
        fprintf(stderr, "litgl-render: %s\n", err.msg);
        if (!o.data)
            fprintf(stderr, "litgl-render: (data directory %s; set --data DIR or "
                    "LITGL_DATA)\n", tc_data_dir(NULL));
        return 1;
    }

    if (o.compare) {
        status = compare(&scene, &o, out);
    } else {
        tc_image img;
        litgl_counts counts;
        status = render(&scene, &o, o.mesa, &img, &counts, &err) ||
                 tc_image_write(out, &img, 3, &err);
        tc_image_free(&img);
        if (status) {
            fprintf(stderr, "litgl-render: %s\n", err.msg);
        } else {
            printf("litgl-render: wrote %s (%s %dx%d on %s, %s lighting, %s)\n", out,
                   tc_scene_kind_name(o.scene), o.width, o.height,
                   o.backend == BACKEND_EGL ? "EGL" : "OSMesa",
                   o.mesa ? "Mesa" : "litgl",
                   o.immediate ? "immediate mode" : "vertex arrays");
            print_counts("picture", &counts);
        }
    }
    tc_scene_free(&scene);
    return status;
}
