/* image.c: tools/common/image.h, handed to the image module (OpenImageIO,
 * image_oiio.cpp), which is loaded on first use: see image_module.h.
 *
 * The module is looked for, in order, at $LITGL_IMAGE_MODULE, where the
 * install puts it relative to the running program (<libdir>/litgl/, for
 * an installed or staged tool), and in the build tree (for a tool run
 * from it).  Loading happens once per process, under pthread_once. */
#define _GNU_SOURCE
#include "image_module.h"

#include <dlfcn.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef TC_IMAGE_MODULE_INSTALLED
#error "meson defines TC_IMAGE_MODULE_INSTALLED (the module relative to bindir, or absolute)"
#endif
#ifndef TC_IMAGE_MODULE_BUILT
#error "meson defines TC_IMAGE_MODULE_BUILT (the module in the build tree)"
#endif

static pthread_once_t module_once = PTHREAD_ONCE_INIT;
static const tc_image_ops *module_ops;
static char module_why[sizeof ((tc_err *)0)->msg];

/* The table of the module at path, or NULL with the reason appended to
 * module_why. */
static const tc_image_ops *open_module(const char *path)
{
    size_t used = strlen(module_why);
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        snprintf(module_why + used, sizeof module_why - used, "; %s", dlerror());
        return NULL;
    }
    const tc_image_ops *ops = (const tc_image_ops *)dlsym(h, TC_IMAGE_OPS_NAME);
    if (!ops || ops->version != TC_IMAGE_OPS_VERSION) {
        snprintf(module_why + used, sizeof module_why - used, "; %s: %s", path,
                 ops ? "another version of the module" : "not litgl's image module");
        dlclose(h);
        return NULL;
    }
    return ops;  /* kept loaded to the end of the process */
}

/* The folder of the running program, or "" when /proc does not say. */
static void program_dir(char *dir, size_t n)
{
    ssize_t len = readlink("/proc/self/exe", dir, n - 1);
    dir[len > 0 ? len : 0] = '\0';
    char *slash = strrchr(dir, '/');
    if (slash)
        *slash = '\0';
    else
        dir[0] = '\0';
}

/* The table of the first installed module found: TC_IMAGE_MODULE_INSTALLED
 * lists candidates, ':' between them, each absolute or relative to the
 * program's folder. */
static const tc_image_ops *open_installed(void)
{
    char dir[PATH_MAX], path[PATH_MAX * 2];
    program_dir(dir, sizeof dir);
    for (const char *c = TC_IMAGE_MODULE_INSTALLED; *c;) {
        int len = (int)strcspn(c, ":");
        if (c[0] == '/')
            snprintf(path, sizeof path, "%.*s", len, c);
        else
            snprintf(path, sizeof path, "%s/%.*s", dir, len, c);
        if ((c[0] == '/' || dir[0]) && access(path, F_OK) == 0)
            return open_module(path);
        c += len + (c[len] == ':');
    }
    return NULL;
}

static void load_module(void)
{
    snprintf(module_why, sizeof module_why, "cannot load litgl's image module (OpenImageIO)");
    const char *env = getenv("LITGL_IMAGE_MODULE");
    if (env && *env) {
        module_ops = open_module(env);  /* named: no other is tried */
        return;
    }
    module_ops = open_installed();
    if (!module_ops)
        module_ops = open_module(TC_IMAGE_MODULE_BUILT);
}

/* The module's table, or NULL with *err saying why. */
static const tc_image_ops *ops(tc_err *err)
{
    pthread_once(&module_once, load_module);
    if (!module_ops)
        tc_fail(err, "%s", module_why);
    return module_ops;
}

int tc_image_write(const char *path, const tc_image *img, int write_channels, tc_err *err)
{
    const tc_image_ops *m = ops(err);
    return m ? m->write(path, img, write_channels, err) : -1;
}

int tc_image_read_rgba8(const char *path, tc_image *out, tc_err *err)
{
    if (out)
        memset(out, 0, sizeof *out);
    const tc_image_ops *m = ops(err);
    return m ? m->read_rgba8(path, out, err) : -1;
}

void tc_image_free(tc_image *img)
{
    if (!img)
        return;
    free(img->pixels);  /* the module allocates with malloc */
    memset(img, 0, sizeof *img);
}

int tc_image_compare(const tc_image *a, const tc_image *b, int channels, tc_image_stats *out,
                     tc_err *err)
{
    const tc_image_ops *m = ops(err);
    return m ? m->compare(a, b, channels, out, err) : -1;
}

int tc_image_write_diff(const char *path, const tc_image *a, const tc_image *b, int channels,
                        float gain, tc_err *err)
{
    const tc_image_ops *m = ops(err);
    return m ? m->write_diff(path, a, b, channels, gain, err) : -1;
}
