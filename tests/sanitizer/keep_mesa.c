/* Preloaded after the sanitizer runtimes into the programs of the sanitizer
 * pass of tools/dev test (LITGL_SANITIZER_PRELOAD), never into a program of
 * the plain pass or an installed litgl.
 *
 * Mesa's GLX and EGL vendor libraries (libGLX_mesa, libEGL_mesa, loaded by
 * libglvnd) dlclose the DRI driver swrast_dri.so when a display is
 * terminated, and libglvnd closes them in turn.  What those libraries still
 * point at from their own globals becomes unreachable once they are
 * unmapped: two linked 56-byte blocks that one function of swrast_dri.so
 * callocs when the screen is made (+0xb8edaf and +0xb8edd3 in Mesa 22.3.6's
 * driver), and the names libglapi strdups for every dispatch entry added by
 * glXGetProcAddress (255 of them when the capture module is loaded).
 * LeakSanitizer checks at exit, after the unmapping, so it reports those
 * blocks against an "<unknown module>" (or against whatever library was
 * mapped at that address later: liblitgl, libubsan), which no suppression
 * can name without also covering litgl's own code.
 *
 * So Mesa's libraries stay mapped: a dlclose of one of them is not passed
 * on.  Its memory is then reachable exactly as in a program that never
 * terminates its display, and everything else (litgl's allocations, the
 * program's, other libraries') is checked as before. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <stddef.h>
#include <string.h>

typedef int (*dlclose_fn)(void *);

static int ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);
    return n >= m && strcmp(s + n - m, tail) == 0;
}

/* Mesa's DRI drivers (…/dri/NAME_dri.so) and its GLX and EGL vendor
 * libraries, which hold libglapi. */
static int is_mesa_library(const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    return (strstr(path, "/dri/") && ends_with(base, "_dri.so")) || strncmp(base, "libGLX_mesa.so", 14) == 0 ||
           strncmp(base, "libEGL_mesa.so", 14) == 0 || strncmp(base, "libglapi.so", 11) == 0;
}

int dlclose(void *handle)
{
    struct link_map *map = NULL;
    if (dlinfo(handle, RTLD_DI_LINKMAP, &map) == 0 && map && map->l_name &&
        is_mesa_library(map->l_name))
        return 0;
    dlclose_fn real = (dlclose_fn)dlsym(RTLD_NEXT, "dlclose");
    return real ? real(handle) : -1;
}
