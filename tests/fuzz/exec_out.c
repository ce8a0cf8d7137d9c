/* The executor's frame: the context, the observations, the text of
 * arguments and the prelude and ending of a reproducer. */
#define _DEFAULT_SOURCE
#define GL_GLEXT_PROTOTYPES
#include "exec_internal.h"

#include <GL/osmesa.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* ---- observations ---- */

void fz_observe(fz_x *x, int kind, const double *v, int n)
{
    if (!x->obs)
        return;
    fz_obs_header h = {x->idx, kind, n, 0};
    fwrite(&h, sizeof h, 1, x->obs);
    fwrite(v, sizeof *v, (size_t)n, x->obs);
}

void fz_observe_error(fz_x *x, GLenum e)
{
    double v = e;
    fz_observe(x, FZ_OBS_ERROR, &v, 1);
}

void fz_observe_i(fz_x *x, const GLint *v, int n)
{
    double d[FZ_FEEDBACK_MAX];
    for (int k = 0; k < n; k++)
        d[k] = v[k];
    fz_observe(x, FZ_OBS_INT, d, n);
}

void fz_observe_f(fz_x *x, const GLfloat *v, int n)
{
    double d[FZ_FEEDBACK_MAX];
    for (int k = 0; k < n; k++)
        d[k] = v[k];
    fz_observe(x, FZ_OBS_FLOAT, d, n);
}

/* Query answers start as a pattern, so that the values a query leaves
 * alone compare too. */
void fz_fill_i(GLint v[16])
{
    for (int k = 0; k < 16; k++)
        v[k] = -12345 - k;
}

void fz_fill_f(GLfloat v[16])
{
    for (int k = 0; k < 16; k++)
        v[k] = -12345.0f - (float)k;
}

void fz_bools(GLint v[16], const GLboolean b[16])
{
    for (int k = 0; k < 16; k++)
        v[k] = b[k];
}

/* ---- argument text ---- */

static char *ring_buffer(void)
{
    static char text[16][1024];
    static int ring;
    return text[ring++ % 16];
}

const char *fz_i(const fz_call *c, int k)
{
    char *t = ring_buffer();
    snprintf(t, 1024, "%lld", (long long)c->i[k]);
    return t;
}

const char *fz_u(const fz_call *c, int k)
{
    char *t = ring_buffer();
    snprintf(t, 1024, "0x%llx", (unsigned long long)(uint32_t)c->i[k]);
    return t;
}

/* Exact text of a double (hex), NAN and INFINITY spelled as <math.h> does. */
static void double_text(char *t, size_t size, double v, const char *cast)
{
    if (isnan(v))
        snprintf(t, size, "%sNAN", cast);
    else if (isinf(v))
        snprintf(t, size, "%s%sINFINITY", cast, v < 0 ? "-" : "");
    else
        snprintf(t, size, "%s%a", cast, v);
}

const char *fz_f(const fz_call *c, int k)
{
    char *t = ring_buffer();
    double_text(t, 1024, c->f[k], "(float)");
    return t;
}

const char *fz_d(const fz_call *c, int k)
{
    char *t = ring_buffer();
    double_text(t, 1024, c->f[k], "");
    return t;
}

static const char *number_list(const fz_call *c, int k, int n, const char *cast)
{
    char *t = ring_buffer();
    size_t at = 0;
    for (int j = 0; j < n && at < 1000; j++) {
        char one[64];
        double_text(one, sizeof one, c->f[k + j], cast);
        at += (size_t)snprintf(t + at, 1024 - at, "%s%s", j ? ", " : "", one);
    }
    return t;
}

const char *fz_floats(const fz_call *c, int k, int n)
{
    return number_list(c, k, n, "(float)");
}

const char *fz_doubles(const fz_call *c, int k, int n)
{
    return number_list(c, k, n, "");
}

const char *fz_blob(const fz_x *x, const fz_call *c)
{
    char *t = ring_buffer();
    if (c->len)
        snprintf(t, 1024, "b%d", x->idx);
    else
        snprintf(t, 1024, "NULL");
    return t;
}

/* ---- the reproducer ---- */

static const char prelude[] =
    "/* A litgl fuzzer reproducer (tests/fuzz): build it twice and compare what\n"
    " * the two print:\n"
    " *   cc -o repro-mesa repro.c -lOSMesa -lm\n"
    " *   cc -o repro-litgl repro.c -Lbuild/src -llitgl -lOSMesa -lm\n"
    " *   diff <(./repro-mesa) <(LD_LIBRARY_PATH=build/src ./repro-litgl)\n"
    " */\n"
    "#define GL_GLEXT_PROTOTYPES\n"
    "#include <GL/gl.h>\n#include <GL/glext.h>\n#include <GL/osmesa.h>\n"
    "#include <math.h>\n#include <stdint.h>\n#include <stdio.h>\n#include <string.h>\n\n"
    "static GLfloat fz_feedback[%d];\nstatic GLuint fz_select[%d];\n"
    "static void fz_show_error(int at, GLenum e) { printf(\"%%d: error 0x%%x\\n\", at, e); }\n"
    "static void fz_show_int(int at, GLint v) { printf(\"%%d: %%d\\n\", at, v); }\n"
    "static void fz_show_i(int at, const GLint *v, int n)\n"
    "{ printf(\"%%d:\", at); for (int k = 0; k < n; k++) printf(\" %%d\", v[k]); printf(\"\\n\"); }\n"
    "static void fz_show_f(int at, const GLfloat *v, int n)\n"
    "{ printf(\"%%d:\", at); for (int k = 0; k < n; k++) printf(\" %%.6g\", v[k]); printf(\"\\n\"); }\n"
    "static void fz_fill_i(GLint v[16]) { for (int k = 0; k < 16; k++) v[k] = -12345 - k; }\n"
    "static void fz_fill_f(GLfloat v[16]) { for (int k = 0; k < 16; k++) v[k] = -12345.0f - (float)k; }\n"
    "static void fz_bools(GLint v[16], const GLboolean b[16]) { for (int k = 0; k < 16; k++) v[k] = b[k]; }\n"
    "static void fz_show_render_mode(int at, GLint n)\n"
    "{ fz_show_int(at, n); if (n) { fz_show_f(at, fz_feedback, %d); fz_show_i(at, (const GLint *)fz_select, %d); } }\n"
    "static unsigned char fz_pixels[%d * %d * 4];\n\n";

static void emit_blobs(FILE *out, const fz_seq *s, const unsigned char *keep)
{
    for (size_t k = 0; k < s->n; k++) {
        const fz_call *c = &s->call[k];
        if ((keep && !keep[k]) || !c->len)
            continue;
        fprintf(out, "static unsigned char b%zu[%zu] __attribute__((aligned(16))) = {", k, c->len);
        for (size_t j = 0; j < c->len; j++)
            fprintf(out, "%s%s%u", j ? "," : "", j % 24 ? "" : "\n    ", c->blob[j]);
        fprintf(out, "};\n");
    }
}

static void emit_program(FILE *out, const fz_seq *s, const unsigned char *keep)
{
    fprintf(out, prelude, FZ_FEEDBACK_MAX, FZ_SELECT_MAX, FZ_FEEDBACK_MAX, FZ_SELECT_MAX, FZ_W, FZ_H);
    emit_blobs(out, s, keep);
    fprintf(out,
            "\nint main(void)\n{\n"
            "    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);\n"
            "    if (!ctx || !OSMesaMakeCurrent(ctx, fz_pixels, GL_UNSIGNED_BYTE, %d, %d))\n"
            "        return 2;\n"
            "    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);\n",
            FZ_W, FZ_H);
    fz_x x = {NULL, out, 0};
    for (size_t k = 0; k < s->n; k++) {
        if (keep && !keep[k])
            continue;
        x.idx = (int)k;
        fz_run_call(&x, &s->call[k]);
    }
    fprintf(out,
            "    glEnd();\n    glEndList();\n    glRenderMode(GL_RENDER);\n    glFinish();\n"
            "    for (int k = 0; k < 8; k++) fz_show_error(-1, glGetError());\n"
            "    for (int y = 0; y < %d; y++) {\n        printf(\"row %%2d\", y);\n"
            "        for (int i = 0; i < %d * 4; i++) printf(\" %%02x\", fz_pixels[y * %d * 4 + i]);\n"
            "        printf(\"\\n\");\n    }\n"
            "    OSMesaDestroyContext(ctx);\n    return 0;\n}\n",
            FZ_H, FZ_W, FZ_W);
}

/* ---- a run ---- */

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void observe_end(fz_x *x, const unsigned char *pixels)
{
    x->idx = -1;
    glEnd();
    glEndList();
    glRenderMode(GL_RENDER);
    glFinish();
    for (int k = 0; k < 8; k++)
        fz_observe_error(x, glGetError());
    static double v[FZ_W * FZ_H * 4];
    for (int k = 0; k < FZ_W * FZ_H * 4; k++)
        v[k] = pixels[k];
    fz_observe(x, FZ_OBS_PIXELS, v, FZ_W * FZ_H * 4);
}

void fz_execute(const fz_seq *s, const unsigned char *keep, FILE *obs, FILE *emit)
{
    if (emit) {
        emit_program(emit, s, keep);
        return;
    }
    static unsigned char pixels[FZ_W * FZ_H * 4];
    /* As a fresh process has them, also for the second sequence of a
     * batch (the whole feedback and selection buffers are observed). */
    memset(pixels, 0, sizeof pixels);
    memset(fz_feedback, 0, sizeof fz_feedback);
    memset(fz_select, 0, sizeof fz_select);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, FZ_W, FZ_H)) {
        fprintf(stderr, "fuzz: no OSMesa context\n");
        exit(2);
    }
    /* GL leaves a new framebuffer's contents undefined, and Mesa's depth
     * buffer is heap memory it never clears: a depth-tested draw would
     * then compare against whatever the allocator left (zeros from fresh
     * pages, 0xbe under ASan's malloc fill). */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    fz_x x = {obs, NULL, 0};
    bool profile = getenv("FUZZ_PROFILE") != NULL, trace = getenv("FUZZ_TRACE") != NULL;
    static double spent[OP_COUNT];
    memset(spent, 0, sizeof spent);
    for (size_t k = 0; k < s->n; k++) {
        if (keep && !keep[k])
            continue;
        x.idx = (int)k;
        if (trace)
            fprintf(stderr, "trace: %zu %s\n", k, fz_op_name(s->call[k].op));
        double t0 = profile ? now() : 0;
        fz_run_call(&x, &s->call[k]);
        if (profile)
            spent[s->call[k].op] += now() - t0;
    }
    observe_end(&x, pixels);
    if (profile)
        for (int op = 0; op < OP_COUNT; op++)
            if (spent[op] > 0.01)
                fprintf(stderr, "profile: %-18s %.3f s\n", fz_op_name(op), spent[op]);
    if (obs)
        fflush(obs);
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
}
