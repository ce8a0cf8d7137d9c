/* Frame capture: numbering, the range, reading a frame back without
 * disturbing the program, and handing it to the capture module. */
#define _GNU_SOURCE
#include "capture.h"

#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "context.h"
#include "interpose.h"
#include "png.h"

#define MODULE_NAME "liblitgl-capture.so"

static struct {
    bool active;
    char dir[PATH_MAX];
    unsigned long first, last; /* inclusive; last 0: no end */
    char module_dir[PATH_MAX]; /* where liblitgl.so is, for the module */
} cfg;
static pthread_once_t cfg_once = PTHREAD_ONCE_INIT;
static atomic_ulong frames; /* frames ended so far */
static atomic_flag complained = ATOMIC_FLAG_INIT;

/* One message per process: a program that swaps 60 times a second must
 * not fill the terminal. */
static void complain(const char *fmt, const char *what)
{
    if (atomic_flag_test_and_set(&complained))
        return;
    fprintf(stderr, "litgl: capture: ");
    fprintf(stderr, fmt, what);
    fprintf(stderr, " (no more capture messages)\n");
}

/* A frame number: decimal digits only, at least 1. */
static bool parse_frame(const char *s, const char *end, unsigned long *out)
{
    unsigned long v = 0;
    if (s == end)
        return false;
    for (const char *p = s; p < end; p++) {
        if (*p < '0' || *p > '9')
            return false;
        unsigned d = (unsigned)(*p - '0');
        if (v > (ULONG_MAX - d) / 10)
            return false;
        v = v * 10 + d;
    }
    *out = v;
    return v > 0;
}

bool lgl_capture_parse_frames(const char *s, unsigned long *first, unsigned long *last)
{
    if (!s)
        return false;
    const char *end = s + strlen(s), *dash = strchr(s, '-');
    unsigned long a = 1, b = 0;
    if (!dash) {
        if (!parse_frame(s, end, &a))
            return false;
        b = a;
    } else {
        if (dash == s && dash + 1 == end)
            return false; /* "-" alone */
        if (dash > s && !parse_frame(s, dash, &a))
            return false;
        if (dash + 1 < end && (!parse_frame(dash + 1, end, &b) || b < a))
            return false;
    }
    *first = a;
    *last = b;
    return true;
}

static void read_config(void)
{
    const char *dir = getenv("LITGL_CAPTURE");
    if (!dir || !*dir)
        return;
    if (strlen(dir) >= sizeof cfg.dir - 32) {
        fprintf(stderr, "litgl: LITGL_CAPTURE is too long; no capture\n");
        return;
    }
    strcpy(cfg.dir, dir);
    cfg.first = 1;
    cfg.last = 0;
    const char *range = getenv("LITGL_CAPTURE_FRAMES");
    if (range && *range && !lgl_capture_parse_frames(range, &cfg.first, &cfg.last)) {
        fprintf(stderr, "litgl: LITGL_CAPTURE_FRAMES=%s is not A-B, A-, -B or A (frames from 1); "
                        "capturing every frame\n", range);
        cfg.first = 1;
        cfg.last = 0;
    }
    Dl_info info;
    char real[PATH_MAX];
    if (dladdr((void *)&lgl_capture_frame, &info) && info.dli_fname && realpath(info.dli_fname, real)) {
        char *slash = strrchr(real, '/');
        if (slash) {
            *slash = '\0';
            snprintf(cfg.module_dir, sizeof cfg.module_dir, "%s", real);
        }
    }
    cfg.active = true;
}

/* Before main: the program may chdir before its first frame, and a
 * relative LD_PRELOAD path would then name nothing. */
__attribute__((constructor)) static void capture_init(void) { pthread_once(&cfg_once, read_config); }

bool lgl_capture_active(void)
{
    pthread_once(&cfg_once, read_config);
    return cfg.active;
}

static bool make_dirs(const char *path)
{
    char p[PATH_MAX];
    snprintf(p, sizeof p, "%s", path);
    for (char *s = p + 1; *s; s++) {
        if (*s != '/')
            continue;
        *s = '\0';
        if (mkdir(p, 0777) != 0 && errno != EEXIST)
            return false;
        *s = '/';
    }
    return mkdir(p, 0777) == 0 || errno == EEXIST;
}

static lgl_capture_write_png_fn load_module(void)
{
    static _Atomic(lgl_capture_write_png_fn) writer;
    static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
    lgl_capture_write_png_fn w = atomic_load_explicit(&writer, memory_order_acquire);
    if (w)
        return w;
    pthread_mutex_lock(&lock);
    w = atomic_load_explicit(&writer, memory_order_acquire);
    char tried[4][PATH_MAX + 32];
    int n = 0;
    const char *env = getenv("LITGL_CAPTURE_MODULE");
    if (env && *env)
        snprintf(tried[n++], sizeof tried[0], "%s", env);
    if (cfg.module_dir[0]) {
        snprintf(tried[n++], sizeof tried[0], "%s/%s", cfg.module_dir, MODULE_NAME);
        snprintf(tried[n++], sizeof tried[0], "%s/capture/%s", cfg.module_dir, MODULE_NAME);
        /* meson install puts it in litgl's own folder below libdir */
        snprintf(tried[n++], sizeof tried[0], "%s/litgl/%s", cfg.module_dir, MODULE_NAME);
    }
    for (int i = 0; i < n && !w; i++) {
        void *h = dlopen(tried[i], RTLD_NOW | RTLD_LOCAL);
        if (h)
            w = (lgl_capture_write_png_fn)lgl_real_dlsym(h, LGL_CAPTURE_WRITE_PNG);
        lgl_debug("capture module %s: %s", tried[i], w ? "loaded" : dlerror());
    }
    if (!w) {
        void *h = dlopen(MODULE_NAME, RTLD_NOW | RTLD_LOCAL);
        if (h)
            w = (lgl_capture_write_png_fn)lgl_real_dlsym(h, LGL_CAPTURE_WRITE_PNG);
    }
    if (w)
        atomic_store_explicit(&writer, w, memory_order_release);
    pthread_mutex_unlock(&lock);
    if (!w)
        complain("cannot load %s (set LITGL_CAPTURE_MODULE to its path)", MODULE_NAME);
    return w;
}

/* ------------------------------------------------------------------ */
/* Reading a frame back                                                */

typedef void (*bind_framebuffer_fn)(GLenum, GLuint);

static const GLenum pack_params[] = {
    GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS,
    GL_PACK_SKIP_PIXELS, GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST,
};
enum { NPACK = sizeof pack_params / sizeof pack_params[0] };

/* The default framebuffer's colour, as it would be presented, into rgba
 * (width x height RGBA8, bottom-up).  Every binding and pack parameter it
 * changes is restored; an error the program had not read yet is kept for
 * it in litgl's error latch. */
static void read_frame(lgl_context *c, int width, int height, unsigned char *rgba)
{
    const lgl_gl_table *gl = &c->gl;
    GLenum pending = gl->GetError();
    bind_framebuffer_fn bind_fb = (bind_framebuffer_fn)lgl_context_proc(c, "glBindFramebuffer");

    GLint pack[NPACK], pack_buffer = 0, read_fb = 0, draw_fb = 0, read_buffer = 0, draw_buffer = 0;
    for (int i = 0; i < NPACK; i++)
        gl->GetIntegerv(pack_params[i], &pack[i]);
    gl->GetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &pack_buffer);
    if (bind_fb) {
        gl->GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fb);
        gl->GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fb);
        bind_fb(GL_READ_FRAMEBUFFER, 0);
        bind_fb(GL_DRAW_FRAMEBUFFER, 0);
    }
    /* The buffer the program draws into is the one that is presented. */
    gl->GetIntegerv(GL_READ_BUFFER, &read_buffer);
    gl->GetIntegerv(GL_DRAW_BUFFER, &draw_buffer);
    if (draw_buffer != read_buffer && draw_buffer != GL_NONE)
        gl->ReadBuffer((GLenum)draw_buffer);
    if (pack_buffer)
        gl->BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    for (int i = 0; i < NPACK; i++)
        gl->PixelStorei(pack_params[i], pack_params[i] == GL_PACK_ALIGNMENT ? 1 : 0);

    gl->ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);

    for (int i = 0; i < NPACK; i++)
        gl->PixelStorei(pack_params[i], pack[i]);
    if (pack_buffer)
        gl->BindBuffer(GL_PIXEL_PACK_BUFFER, (GLuint)pack_buffer);
    if (draw_buffer != read_buffer && draw_buffer != GL_NONE)
        gl->ReadBuffer((GLenum)read_buffer);
    if (bind_fb) {
        bind_fb(GL_READ_FRAMEBUFFER, (GLuint)read_fb);
        bind_fb(GL_DRAW_FRAMEBUFFER, (GLuint)draw_fb);
    }
    /* Drop what the queries above may have raised (a context without
     * framebuffer objects, say); keep the program's own error. */
    while (gl->GetError() != GL_NO_ERROR) {
    }
    if (pending != GL_NO_ERROR)
        lgl_state_error(&c->st, pending);
}

void lgl_capture_frame(lgl_context *c, int width, int height)
{
    if (!lgl_capture_active())
        return;
    unsigned long frame = atomic_fetch_add(&frames, 1) + 1;
    if (frame < cfg.first || (cfg.last && frame > cfg.last))
        return;
    if (!c || width <= 0 || height <= 0 || !c->gl.ReadPixels || !c->gl.GetIntegerv) {
        lgl_debug("capture: frame %lu has no readable framebuffer", frame);
        return;
    }
    lgl_capture_write_png_fn write_png = load_module();
    if (!write_png)
        return;
    if (!make_dirs(cfg.dir)) {
        complain("cannot create %s", cfg.dir);
        return;
    }
    unsigned char *rgba = malloc((size_t)width * (size_t)height * 4);
    if (!rgba) {
        complain("out of memory for a frame%s", "");
        return;
    }
    read_frame(c, width, height, rgba);
    char path[PATH_MAX + 32], err[512];
    snprintf(path, sizeof path, "%s/frame-%06lu.png", cfg.dir, frame);
    if (write_png(path, width, height, rgba, err, sizeof err) != 0)
        complain("%s", err);
    else
        lgl_debug("capture: wrote %s (%dx%d)", path, width, height);
    free(rgba);
}
