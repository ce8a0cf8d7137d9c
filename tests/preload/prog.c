/* Options, source checks and pictures for the preload test programs. */
#define _GNU_SOURCE
#include "prog.h"

#include "../../tools/common/options.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


static int usage_error(const char *what, const char *arg)
{
    fprintf(stderr, "%s '%s' (see the options in tests/preload/prog.h)\n", what, arg);
    return 2;
}

/* tools/common/options.c's integer rule, into an int. */
static bool parse_int(const char *s, int lo, int hi, int *out)
{
    long v;
    if (!tc_parse_long(s, lo, hi, &v))
        return false;
    *out = (int)v;
    return true;
}

int prog_parse(int argc, char **argv, prog_options *o, const char *usage_extra)
{
    *o = (prog_options){.width = 160, .height = 120, .frames = 1, .lookup = LOOKUP_DIRECT};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--help") == 0) {
            printf("usage: %s [--size WxH] [--frames N] [--variant N] [--out FILE.ppm]\n"
                   "       [--lookup direct|gpa|gpa-arb] [--expect-litgl] [--share]%s\n",
                   argv[0], usage_extra);
            return 0;
        } else if (strcmp(a, "--expect-litgl") == 0) {
            o->expect_litgl = true;
        } else if (strcmp(a, "--context-current") == 0) {
            o->context_current = true;
        } else if (strcmp(a, "--share") == 0) {
            o->share = true;
        } else if (strcmp(a, "--share-buffers") == 0) {
            o->share_buffers = true;
        } else if (!v) {
            return usage_error("unknown option or missing value:", a);
        } else if (strcmp(a, "--size") == 0) {
            char buf[32];
            snprintf(buf, sizeof buf, "%s", v);
            char *x = strchr(buf, 'x');
            if (!x)
                return usage_error("bad size", v);
            *x = '\0';
            if (!parse_int(buf, 1, 4096, &o->width) || !parse_int(x + 1, 1, 4096, &o->height))
                return usage_error("bad size", v);
            i++;
        } else if (strcmp(a, "--frames") == 0) {
            if (!parse_int(v, 1, 100000, &o->frames))
                return usage_error("bad frame count", v);
            i++;
        } else if (strcmp(a, "--variant") == 0) {
            if (!parse_int(v, 0, 1000, &o->variant))
                return usage_error("bad variant", v);
            i++;
        } else if (strcmp(a, "--out") == 0) {
            o->out = v;
            i++;
        } else if (strcmp(a, "--plugin") == 0) {
            o->plugin = v;
            i++;
        } else if (strcmp(a, "--api") == 0) {
            o->api = v;
            i++;
        } else if (strcmp(a, "--lookup") == 0) {
            if (strcmp(v, "direct") == 0)
                o->lookup = LOOKUP_DIRECT;
            else if (strcmp(v, "gpa") == 0)
                o->lookup = LOOKUP_GPA;
            else if (strcmp(v, "gpa-arb") == 0)
                o->lookup = LOOKUP_GPA_ARB;
            else
                return usage_error("bad lookup", v);
            i++;
        } else {
            return usage_error("unknown option", a);
        }
    }
    return -1;
}

GLuint prog_compile(const prog_options *o, const lit_gl *gl)
{
    if (!o->share)
        return 0;
    GLuint list = gl->GenLists(1);
    gl->NewList(list, GL_COMPILE);
    lit_scene_draw(gl, o->width, o->height, o->variant);
    gl->EndList();
    return list;
}

void prog_draw(const prog_options *o, const lit_gl *gl, GLuint list)
{
    if (list)
        gl->CallList(list);
    else
        lit_scene_draw(gl, o->width, o->height, o->variant);
}

static bool from_litgl(const void *fn, const char **where)
{
    Dl_info info;
    *where = "?";
    if (!fn || !dladdr(fn, &info) || !info.dli_fname)
        return false;
    *where = info.dli_fname;
    const char *base = strrchr(info.dli_fname, '/');
    base = base ? base + 1 : info.dli_fname;
    return strncmp(base, "liblitgl", 8) == 0 && strncmp(base, "liblitgl-capture", 16) != 0;
}

int prog_check_sources(const prog_options *o, const lit_gl *gl, const char *const *names,
                       void *const *fns, int n)
{
    int total = 0, litgl = 0, status = 0;
    const char *where;
    void *const *members = (void *const *)gl; /* a struct of function pointers only */
    for (unsigned i = 0; gl && lit_gl_name(i); i++, total++) {
        if (from_litgl(members[i], &where))
            litgl++;
        else if (o->expect_litgl) {
            fprintf(stderr, "FAIL: %s comes from %s, not litgl\n", lit_gl_name(i), where);
            status = 1;
        }
    }
    for (int i = 0; i < n; i++, total++) {
        if (from_litgl(fns[i], &where))
            litgl++;
        else if (o->expect_litgl) {
            fprintf(stderr, "FAIL: %s comes from %s, not litgl\n", names[i], where);
            status = 1;
        }
    }
    printf("functions from litgl: %d of %d\n", litgl, total);
    return status;
}

unsigned char *prog_read(const lit_gl *gl, int width, int height)
{
    unsigned char *pixels = malloc((size_t)width * (size_t)height * 4);
    if (!pixels)
        return NULL;
    gl->PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl->ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    GLenum e = gl->GetError();
    if (e != GL_NO_ERROR) {
        fprintf(stderr, "FAIL: GL error 0x%04x\n", e);
        free(pixels);
        return NULL;
    }
    return pixels;
}

/* Binary PPM, top row first: no image library in the test programs, whose
 * point is which libraries they load (OpenImageIO brings libGLX along). */
int prog_write(const prog_options *o, unsigned char *pixels)
{
    int status = 0;
    FILE *f = o->out ? fopen(o->out, "wb") : NULL;
    if (o->out && !f) {
        fprintf(stderr, "FAIL: cannot write %s\n", o->out);
        status = 1;
    }
    if (f) {
        fprintf(f, "P6\n%d %d\n255\n", o->width, o->height);
        for (int y = o->height - 1; y >= 0; y--)
            for (int x = 0; x < o->width; x++)
                fwrite(pixels + ((size_t)y * (size_t)o->width + (size_t)x) * 4, 1, 3, f);
        if (fclose(f) != 0) {
            fprintf(stderr, "FAIL: cannot write %s\n", o->out);
            status = 1;
        }
    }
    free(pixels);
    return status;
}
