/* Being found under LD_PRELOAD: litgl's dlsym and dlopen, and the lookups
 * litgl itself makes of the GL underneath.
 *
 * Programs rarely call glLightfv by name: waffle (piglit), epoxy, SDL and
 * Python's ctypes dlopen libGL.so.1 or libOpenGL.so.0 and dlsym each
 * command.  A preloaded library is first in the global scope, but a lookup
 * through a library's handle searches only that library and its
 * dependencies, so it never sees litgl.  litgl's dlsym therefore answers a
 * lookup in a GL library's handle with litgl's own definition of every
 * name litgl exports, unless the one asking is litgl itself or the GL
 * implementation (glvnd, Mesa, a driver), which must get the real thing.
 *
 * glibc's dlsym and dlopen look at their caller's return address: dlsym
 * for RTLD_NEXT and RTLD_DEFAULT (the caller's scope), dlopen for the
 * caller's RPATH/RUNPATH and $ORIGIN.  A C wrapper that calls the real one
 * would make litgl the caller of every lookup and every load in the
 * process.  So on x86-64 the exported dlsym and dlopen are small assembly
 * trampolines: they ask a C router what to do and then either return
 * litgl's answer or *jump* to the real function, which then sees the
 * program's own return address.  Elsewhere dlsym is a C wrapper (lookups
 * relative to the caller become relative to litgl) and dlopen is not
 * interposed.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "context.h"
#include "interpose.h"

/* A sanitizer runtime resolves its interceptors with dlsym(RTLD_NEXT)
 * before it is initialised, and that dlsym is litgl's: the code on that
 * path must not be instrumented. */
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
#define LGL_NO_SANITIZE __attribute__((no_sanitize("thread", "address", "undefined")))
#else
#define LGL_NO_SANITIZE
#endif

/* ------------------------------------------------------------------ */
/* Debug trace                                                         */

LGL_NO_SANITIZE bool lgl_debug_enabled(void)
{
    static atomic_int state; /* 0 unknown, 1 off, 2 on */
    int s = atomic_load_explicit(&state, memory_order_relaxed);
    if (!s) {
        const char *v = getenv("LITGL_DEBUG");
        s = v && *v && strcmp(v, "0") != 0 ? 2 : 1;
        atomic_store_explicit(&state, s, memory_order_relaxed);
    }
    return s == 2;
}

void lgl_debug(const char *fmt, ...)
{
    if (!lgl_debug_enabled())
        return;
    char line[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    fprintf(stderr, "litgl: %s\n", line);
}

/* ------------------------------------------------------------------ */
/* The real dlsym and dlopen                                           */

typedef void *(*dlsym_fn)(void *, const char *);
typedef void *(*dlopen_fn)(const char *, int);


/* dlsym moved from libdl to libc in glibc 2.34 (version GLIBC_2.34); older
 * C libraries have only the architecture's base version.  dlvsym is not
 * interposed, so asking it for "dlsym" can never return litgl's. */
#if defined(__x86_64__)
#define BASE_GLIBC_VERSION "GLIBC_2.2.5"
#elif defined(__aarch64__)
#define BASE_GLIBC_VERSION "GLIBC_2.17"
#elif defined(__i386__)
#define BASE_GLIBC_VERSION "GLIBC_2.0"
#else
#define BASE_GLIBC_VERSION NULL
#endif

static _Atomic(dlsym_fn) real_dlsym_fn;

LGL_NO_SANITIZE static dlsym_fn real_dlsym(void)
{
    dlsym_fn f = atomic_load_explicit(&real_dlsym_fn, memory_order_acquire);
    if (f)
        return f;
    f = (dlsym_fn)dlvsym(RTLD_NEXT, "dlsym", "GLIBC_2.34");
    if (!f && BASE_GLIBC_VERSION)
        f = (dlsym_fn)dlvsym(RTLD_NEXT, "dlsym", BASE_GLIBC_VERSION);
    if (!f) {
        fprintf(stderr, "litgl: cannot find the C library's dlsym\n");
        return NULL;
    }
    atomic_store_explicit(&real_dlsym_fn, f, memory_order_release);
    return f;
}

void *lgl_real_dlsym(void *handle, const char *name)
{
    dlsym_fn f = real_dlsym();
    return f ? f(handle, name) : NULL;
}

static _Atomic(dlopen_fn) real_dlopen_fn;

LGL_NO_SANITIZE static dlopen_fn real_dlopen(void)
{
    dlopen_fn f = atomic_load_explicit(&real_dlopen_fn, memory_order_acquire);
    if (f)
        return f;
    dlsym_fn ds = real_dlsym();
    f = ds ? (dlopen_fn)ds(RTLD_NEXT, "dlopen") : NULL;
    if (f)
        atomic_store_explicit(&real_dlopen_fn, f, memory_order_release);
    return f;
}

/* ------------------------------------------------------------------ */
/* Which library is which                                              */

static const char *base_name(const char *path)
{
    const char *slash = path ? strrchr(path, '/') : NULL;
    return slash ? slash + 1 : path ? path : "";
}

LGL_NO_SANITIZE static bool starts_with(const char *s, const char *prefix) { return strncmp(s, prefix, strlen(prefix)) == 0; }

/* The kind of a GL library from its file name (0: not one). */
static unsigned library_kind(const char *path)
{
    const char *b = base_name(path);
    if (starts_with(b, "libOSMesa.so"))
        return LGL_LIB_OSMESA;
    if (starts_with(b, "libGL.so") || starts_with(b, "libOpenGL.so"))
        return LGL_LIB_GL;
    if (starts_with(b, "libEGL.so"))
        return LGL_LIB_EGL;
    if (starts_with(b, "libGLX.so"))
        return LGL_LIB_GLX;
    return 0;
}

/* The GL implementation's own files: glvnd, Mesa, drivers. */
static bool is_implementation_file(const char *path)
{
    static const char *const prefixes[] = {
        "libGL.so", "libGLX", "libGLdispatch", "libOpenGL", "libEGL", "libGLES",
        "libOSMesa", "libglapi", "libgallium", "libgbm", "libvulkan", "libnvidia-",
    };
    const char *b = base_name(path);
    for (size_t i = 0; i < sizeof prefixes / sizeof prefixes[0]; i++)
        if (starts_with(b, prefixes[i]))
            return true;
    return strstr(b, "_dri.so") != NULL;
}

bool lgl_caller_is_backend(const void *caller)
{
    Dl_info info;
    if (!caller || !dladdr(caller, &info))
        return false;
    return lgl_is_own_symbol(caller) || is_implementation_file(info.dli_fname);
}

/* The kind of the library a dlopen handle names (0: not a GL library). */
static unsigned handle_kind(void *handle)
{
    struct link_map *lm = NULL;
    if (dlinfo(handle, RTLD_DI_LINKMAP, &lm) != 0 || !lm) {
        dlerror();
        return 0;
    }
    return library_kind(lm->l_name);
}

/* ------------------------------------------------------------------ */
/* litgl's own symbols                                                 */

static _Atomic(void *) self_handle_cache;

static void *self_handle(void)
{
    void *h = atomic_load_explicit(&self_handle_cache, memory_order_acquire);
    if (h)
        return h;
    Dl_info info;
    struct link_map *lm = NULL;
    if (!dladdr1((void *)&self_handle, &info, (void **)&lm, RTLD_DL_LINKMAP))
        return NULL;
    dlopen_fn open = real_dlopen();
    h = open && info.dli_fname ? open(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD) : NULL;
    if (!h) {
        /* In glibc a handle is the object's link map. */
        dlerror();
        h = lm;
    }
    atomic_store_explicit(&self_handle_cache, h, memory_order_release);
    return h;
}

void *lgl_own_symbol(const char *name)
{
    void *self = self_handle();
    void *p = self && name ? lgl_real_dlsym(self, name) : NULL;
    dlerror(); /* a name litgl lacks must not leave an error for the program */
    return p && lgl_is_own_symbol(p) ? p : NULL;
}

/* ------------------------------------------------------------------ */
/* The loaded GL libraries                                             */

enum { MAX_GL_LIBS = 32 };

typedef struct gl_lib {
    unsigned kind;
    void *handle; /* opened RTLD_NOLOAD, so kept loaded while litgl looks */
    char *path;
} gl_lib;

static pthread_mutex_t libs_lock = PTHREAD_MUTEX_INITIALIZER;
static gl_lib libs[MAX_GL_LIBS];
static size_t nlibs;
static unsigned long long libs_adds = ~0ull, libs_subs = ~0ull;

typedef struct scan {
    unsigned long long adds, subs;
    size_t n;
    struct {
        unsigned kind;
        char path[4096];
    } found[MAX_GL_LIBS];
} scan;

static int scan_object(struct dl_phdr_info *info, size_t size, void *data)
{
    (void)size;
    scan *s = data;
    s->adds = info->dlpi_adds;
    s->subs = info->dlpi_subs;
    unsigned kind = info->dlpi_name ? library_kind(info->dlpi_name) : 0;
    if (kind && s->n < MAX_GL_LIBS && strlen(info->dlpi_name) < sizeof s->found[0].path) {
        s->found[s->n].kind = kind;
        strcpy(s->found[s->n].path, info->dlpi_name);
        s->n++;
    }
    return 0;
}

/* Bring libs[] up to date with the process (libs_lock held).  The loader's
 * add/remove counters say when anything was loaded since the last look. */
static void refresh_libs(void)
{
    static scan s; /* large; only ever used under libs_lock */
    s.n = 0;
    dl_iterate_phdr(scan_object, &s);
    if (s.adds == libs_adds && s.subs == libs_subs)
        return;
    libs_adds = s.adds;
    libs_subs = s.subs;
    dlopen_fn open = real_dlopen();
    for (size_t i = 0; i < s.n && open; i++) {
        bool known = false;
        for (size_t k = 0; k < nlibs && !known; k++)
            known = strcmp(libs[k].path, s.found[i].path) == 0;
        if (known || nlibs == MAX_GL_LIBS)
            continue;
        void *h = open(s.found[i].path, RTLD_LAZY | RTLD_NOLOAD);
        char *path = h ? strdup(s.found[i].path) : NULL;
        if (!path) {
            dlerror();
            continue;
        }
        libs[nlibs++] = (gl_lib){.kind = s.found[i].kind, .handle = h, .path = path};
        lgl_debug("backend library %s", path);
    }
}

void *lgl_library_symbol(unsigned kinds, const char *name)
{
    void *p = NULL;
    pthread_mutex_lock(&libs_lock);
    refresh_libs();
    for (size_t i = 0; i < nlibs && !p; i++) {
        if (!(libs[i].kind & kinds))
            continue;
        p = lgl_real_dlsym(libs[i].handle, name);
        if (lgl_is_own_symbol(p))
            p = NULL;
    }
    pthread_mutex_unlock(&libs_lock);
    dlerror();
    return p;
}

/* dlsym(RTLD_NEXT) from inside litgl: whatever follows litgl in the global
 * scope, if it is not litgl's own. */
static void *next_symbol(const char *name)
{
    void *p = lgl_real_dlsym(RTLD_NEXT, name);
    dlerror();
    return lgl_is_own_symbol(p) ? NULL : p;
}

void *lgl_next_symbol(const char *name)
{
    void *p = next_symbol(name);
    return p ? p : lgl_library_symbol(LGL_LIB_ANY, name);
}

/* OSMesa is litgl's default backend.  A program linked with -llitgl
 * -lOSMesa whose every OSMesa call litgl also defines loses libOSMesa to
 * the linker's --as-needed; litgl then loads it itself. */
static void load_osmesa(void)
{
    static const char *const names[] = {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"};
    static atomic_flag tried = ATOMIC_FLAG_INIT;
    if (atomic_flag_test_and_set(&tried))
        return;
    dlopen_fn open = real_dlopen();
    for (size_t i = 0; open && i < sizeof names / sizeof names[0]; i++)
        if (open(names[i], RTLD_LAZY | RTLD_LOCAL)) {
            lgl_debug("no OSMesa in the process: loaded %s", names[i]);
            return;
        }
    dlerror();
}

void *lgl_cached_symbol(lgl_symbol_slot *slot, unsigned kinds, const char *name)
{
    void *p = atomic_load_explicit(slot, memory_order_acquire);
    if (p)
        return p;
    p = next_symbol(name);
    if (!p)
        p = lgl_library_symbol(kinds, name);
    if (!p && (kinds & LGL_LIB_OSMESA)) {
        load_osmesa();
        p = lgl_library_symbol(kinds, name);
    }
    if (p)
        atomic_store_explicit(slot, p, memory_order_release);
    return p;
}

/* ------------------------------------------------------------------ */
/* Re-entrancy                                                         */

static _Thread_local int backend_depth;

void lgl_backend_enter(void) { backend_depth++; }
void lgl_backend_leave(void) { backend_depth--; }
bool lgl_in_backend(void) { return backend_depth > 0; }

/* ------------------------------------------------------------------ */
/* GetProcAddress                                                      */

void *lgl_proc_override(const char *name, const void *caller, const char *const *prefixes)
{
    if (!name || lgl_in_backend())
        return NULL;
    bool wanted = false;
    for (const char *const *p = prefixes; *p && !wanted; p++)
        wanted = starts_with(name, *p);
    if (!wanted || lgl_caller_is_backend(caller))
        return NULL;
    void *own = lgl_own_symbol(name);
    if (own)
        lgl_debug("GetProcAddress(%s) -> litgl", name);
    /* A buffer write litgl will not see?  litgl forwards such commands
     * (every GL 4.6 command is exported) without following them. */
    lgl_buffers_note_command(name);
    return own;
}

/* ------------------------------------------------------------------ */
/* dlsym and dlopen                                                    */

/* What the trampoline does: return `result`, or jump to `next` with the
 * original arguments.  Two pointers: returned in rax:rdx on x86-64. */
typedef struct lgl_route {
    void *result;
    void *next;
} lgl_route;

lgl_route lgl_route_dlsym(void *handle, const char *name, const void *caller);
lgl_route lgl_route_dlopen(const char *file, int flags, const void *caller);

LGL_NO_SANITIZE static bool gl_prefixed(const char *name)
{
    return starts_with(name, "gl") || starts_with(name, "egl") || starts_with(name, "OSMesa") ||
           starts_with(name, "litgl");
}

LGL_NO_SANITIZE __attribute__((used)) lgl_route lgl_route_dlsym(void *handle, const char *name,
                                                              const void *caller)
{
    dlsym_fn real = real_dlsym();
    lgl_route pass = {NULL, (void *)real};
    /* RTLD_DEFAULT already finds litgl first (it is preloaded); RTLD_NEXT
     * asks for whatever follows the caller, which is the caller's call. */
    if (!real || !name || handle == RTLD_DEFAULT || handle == RTLD_NEXT || !gl_prefixed(name))
        return pass;
    unsigned kind = handle_kind(handle);
    if (!kind || lgl_caller_is_backend(caller))
        return pass;
    void *own = lgl_own_symbol(name);
    lgl_buffers_note_command(name); /* exported or not, litgl does not follow it */
    /* Only names the library itself has: a program probing for a command
     * must see the library's answer, not litgl's. */
    void *theirs = own ? real(handle, name) : NULL;
    dlerror();
    if (!theirs)
        return pass;
    lgl_debug("dlsym(%s) in a GL library -> litgl", name);
    return (lgl_route){own, NULL};
}

LGL_NO_SANITIZE __attribute__((used)) lgl_route lgl_route_dlopen(const char *file, int flags,
                                                               const void *caller)
{
    (void)flags;
    if (file && library_kind(file) && lgl_debug_enabled() && !lgl_caller_is_backend(caller)) {
        Dl_info info;
        const char *who = caller && dladdr(caller, &info) && info.dli_fname ? info.dli_fname : "?";
        lgl_debug("dlopen(%s) from %s: its GL commands will be litgl's", file, who);
    }
    return (lgl_route){NULL, (void *)real_dlopen()};
}

#if defined(__x86_64__)
/* dlsym(handle, name) and dlopen(file, flags): keep the two arguments,
 * pass the return address as the router's third, then return its result
 * or restore the arguments and jump to the real function. */
#if defined(__CET__)
#define LGL_ENDBR "  endbr64\n"
#else
#define LGL_ENDBR ""
#endif
#define LGL_TRAMPOLINE(fn, router)                                                                 \
    __asm__(".pushsection .text\n"                                                                 \
            ".globl " #fn "\n"                                                                     \
            ".type " #fn ", @function\n"                                                           \
            ".p2align 4\n" #fn ":\n"                                                               \
            ".cfi_startproc\n" LGL_ENDBR                                                           \
            "  pushq %rdi\n"                                                                       \
            ".cfi_adjust_cfa_offset 8\n"                                                           \
            "  pushq %rsi\n"                                                                       \
            ".cfi_adjust_cfa_offset 8\n"                                                           \
            "  subq $8, %rsp\n"                                                                    \
            ".cfi_adjust_cfa_offset 8\n"                                                           \
            "  movq 24(%rsp), %rdx\n"                                                              \
            "  call " #router "\n"                                                                 \
            "  addq $8, %rsp\n"                                                                    \
            ".cfi_adjust_cfa_offset -8\n"                                                          \
            "  popq %rsi\n"                                                                        \
            ".cfi_adjust_cfa_offset -8\n"                                                          \
            "  popq %rdi\n"                                                                        \
            ".cfi_adjust_cfa_offset -8\n"                                                          \
            "  testq %rdx, %rdx\n"                                                                 \
            "  jz 1f\n"                                                                            \
            "  jmp *%rdx\n"                                                                        \
            "1:\n"                                                                                 \
            "  ret\n"                                                                              \
            ".cfi_endproc\n"                                                                       \
            ".size " #fn ", .-" #fn "\n"                                                           \
            ".popsection\n")

LGL_TRAMPOLINE(dlsym, lgl_route_dlsym);
LGL_TRAMPOLINE(dlopen, lgl_route_dlopen);
#else
LGL_EXPORT void *dlsym(void *handle, const char *name)
{
    lgl_route r = lgl_route_dlsym(handle, name, __builtin_return_address(0));
    return r.next ? ((dlsym_fn)r.next)(handle, name) : r.result;
}
#endif
