/* Contexts: creation on first sight of a backend context, the per-thread
 * current one, the default context, and the process statistics. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "context.h"
#include "interpose.h"

lgl_stats lgl_statistics;

/* initial-exec: every GL call reads it, and the general-dynamic model
 * costs a __tls_get_addr call each time (Mesa's own dispatch pointer is
 * initial-exec for the same reason; glibc keeps static TLS room for
 * libraries loaded later). */
_Thread_local lgl_context *lgl_tls_current __attribute__((tls_model("initial-exec")));
/* Guards the lists below and every context's winsys bookkeeping (binds,
 * doomed, ready).  Binding takes it, so a context handed from
 * one thread to another is seen whole by the second. */
static pthread_mutex_t contexts_lock = PTHREAD_MUTEX_INITIALIZER;
static lgl_context *contexts;        /* every context with a backend key */
static lgl_context *default_context; /* key NULL: whatever GL follows litgl */

/* A thread that exits with a context bound releases it (thread_release). */
static pthread_key_t release_key;
static pthread_once_t release_once = PTHREAD_ONCE_INIT;

bool lgl_is_own_symbol(const void *p)
{
    static _Atomic(void *) own_base;
    Dl_info theirs;
    void *base = atomic_load_explicit(&own_base, memory_order_relaxed);
    if (!base) {
        Dl_info mine;
        if (!dladdr((void *)&lgl_is_own_symbol, &mine))
            return false;
        base = mine.dli_fbase;
        atomic_store_explicit(&own_base, base, memory_order_relaxed);
    }
    if (!p || !dladdr(p, &theirs))
        return false;
    return base == theirs.dli_fbase;
}

static void *next_lookup(void *user, const char *name)
{
    (void)user;
    return lgl_next_symbol(name);
}

static void query_limits(lgl_context *c, lgl_limits *lim)
{
    memset(lim, 0, sizeof *lim);
    if (!c->gl.GetIntegerv)
        return;
    c->gl.GetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &lim->max_modelview_depth);
    c->gl.GetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &lim->max_projection_depth);
    c->gl.GetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &lim->max_texture_depth);
    c->gl.GetIntegerv(GL_MAX_TEXTURE_COORDS, &lim->max_texture_coords);
    c->gl.GetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &lim->max_texture_image_units);
    /* The queries above must not leave errors for the program to find. */
    if (c->gl.GetError)
        while (c->gl.GetError() != GL_NO_ERROR) {
        }
}

static enum lgl_precision precision_from_env(void)
{
    enum lgl_precision p = LGL_PRECISION_FLOAT;
    const char *v = getenv("LITGL_PRECISION");
    if (v && *v && !lgl_precision_parse(v, &p)) {
        fprintf(stderr, "litgl: LITGL_PRECISION=%s is not fast, float or double; using float\n", v);
        p = LGL_PRECISION_FLOAT;
    }
    return p;
}

/* LITGL_SPECULAR=blinn|phong: GL's specular model (the default) or
 * Phong's (lighting.md, "Specular model"). */
static bool phong_from_env(void)
{
    const char *v = getenv("LITGL_SPECULAR");
    if (!v || !*v || strcmp(v, "blinn") == 0)
        return false;
    if (strcmp(v, "phong") == 0)
        return true;
    fprintf(stderr, "litgl: LITGL_SPECULAR=%s is not blinn or phong; using blinn\n", v);
    return false;
}

static bool env_flag(const char *name)
{
    const char *v = getenv(name);
    return v && *v && strcmp(v, "0") != 0;
}

/* State needs the backend's limits, so it is set up on first binding
 * (contexts_lock held). */
static void make_ready(lgl_context *c)
{
    if (c->ready)
        return;
    lgl_limits lim;
    query_limits(c, &lim);
    if (!lgl_state_init(&c->st, &lim)) {
        fprintf(stderr, "litgl: out of memory creating a context\n");
        abort();
    }
    c->st.backend_error = c->gl.GetError;
    c->precision = precision_from_env();
    c->phong = phong_from_env();
    c->bypass = env_flag("LITGL_BYPASS");
    lgl_refine_controls_from_env(&c->adaptive, &c->tolerance, &c->refine_budget);
    c->plan.priv.valid = false; /* compiled at the first lit draw */
    c->ready = true;
}

static lgl_context **find_context(enum lgl_winsys ws, void *key)
{
    lgl_context **c = &contexts;
    while (*c && ((*c)->winsys != ws || (*c)->key != key))
        c = &(*c)->next;
    return c;
}

static lgl_context *context_new(enum lgl_winsys ws, void *display, void *key, lgl_lookup_fn lookup,
                                void *user)
{
    lgl_context *c = calloc(1, sizeof *c);
    if (!c) {
        fprintf(stderr, "litgl: out of memory creating a context\n");
        abort();
    }
    c->key = key;
    c->winsys = ws;
    c->display = display;
    c->lookup = lookup;
    c->lookup_user = user;
    lgl_gl_table_resolve(&c->gl, lookup, user);
    lgl_dl_init(&c->dl, NULL);
    c->imm.buffers = lgl_buffer_table_new();
    if (!c->imm.buffers) {
        fprintf(stderr, "litgl: out of memory creating a context\n");
        abort();
    }
    return c;
}

lgl_context *lgl_context_for_ws_prepared(enum lgl_winsys ws, void *display, void *key,
                                         lgl_lookup_fn lookup, void *user,
                                         void (*prepare)(lgl_context *c))
{
    pthread_mutex_lock(&contexts_lock);
    lgl_context *c = *find_context(ws, key);
    if (!c) {
        c = context_new(ws, display, key, lookup, user);
        if (prepare)
            prepare(c);
        c->next = contexts;
        contexts = c;
    }
    pthread_mutex_unlock(&contexts_lock);
    return c;
}

void lgl_context_share_lists(lgl_context *c, lgl_context *with)
{
    if (!c || !with || c == with)
        return;
    /* A context shares from its creation, before it has lists or buffer
     * objects of its own. */
    lgl_dl_fini(&c->dl);
    lgl_dl_init(&c->dl, &with->dl);
    lgl_buffer_table_unref(c->imm.buffers);
    c->imm.buffers = lgl_buffer_table_ref(with->imm.buffers);
}

lgl_context *lgl_context_for_ws(enum lgl_winsys ws, void *display, void *key, lgl_lookup_fn lookup,
                                void *user)
{
    return lgl_context_for_ws_prepared(ws, display, key, lookup, user, NULL);
}

lgl_context *lgl_context_for(void *key, void *(*lookup)(void *, const char *), void *user)
{
    return lgl_context_for_ws(LGL_WINSYS_OSMESA, NULL, key, lookup, user);
}

static void context_free(lgl_context *c);

static void thread_release(void *bound)
{
    (void)bound;
    lgl_context_bind(NULL);
}

static void make_release_key(void)
{
    if (pthread_key_create(&release_key, thread_release) != 0)
        fprintf(stderr, "litgl: no thread-exit hook; contexts bound at thread exit stay allocated\n");
}

/* c was released by a thread (contexts_lock held): true when it is to be
 * freed now. */
static bool release_locked(lgl_context *c)
{
    c->binds--;
    return c->doomed && c->binds == 0;
}

void lgl_context_bind(lgl_context *c)
{
    pthread_once(&release_once, make_release_key);
    lgl_context *old = lgl_tls_current, *dead = NULL;
    pthread_mutex_lock(&contexts_lock);
    if (old != c) {
        if (old && release_locked(old))
            dead = old;
        if (c)
            c->binds++;
    }
    if (c)
        make_ready(c);
    pthread_mutex_unlock(&contexts_lock);
    lgl_tls_current = c;
    pthread_setspecific(release_key, c);
    if (dead)
        context_free(dead);
}

lgl_context *lgl_context_bound(void) { return lgl_tls_current; }

void *lgl_context_proc(const lgl_context *c, const char *name)
{
    void *p = c->lookup ? c->lookup(c->lookup_user, name) : lgl_next_symbol(name);
    return lgl_is_own_symbol(p) ? NULL : p;
}

static void context_free(lgl_context *c)
{
    if (c->ready)
        lgl_state_free(&c->st);
    lgl_dl_fini(&c->dl);
    lgl_immediate_free(&c->imm);
    lgl_scratch_free(&c->scratch);
    lgl_refine_scratch_free(&c->refine);
    lgl_vaos_free(c);
    free(c);
}

/* Unlink c (contexts_lock held); true when it can be freed now, false
 * when a thread still has it current. */
static bool doom_locked(lgl_context *c)
{
    if (c->binds > 0) {
        c->doomed = true;
        return false;
    }
    return true;
}

void lgl_context_destroy_ws(enum lgl_winsys ws, void *key, bool unbind_here)
{
    pthread_mutex_lock(&contexts_lock);
    lgl_context **link = find_context(ws, key);
    lgl_context *c = *link;
    if (c) {
        *link = c->next;
        if (unbind_here && lgl_tls_current == c) {
            lgl_tls_current = NULL;
            pthread_setspecific(release_key, NULL);
            c->binds--;
        }
        if (!doom_locked(c))
            c = NULL;
    }
    pthread_mutex_unlock(&contexts_lock);
    if (c)
        context_free(c);
}

void lgl_context_destroy(void *key) { lgl_context_destroy_ws(LGL_WINSYS_OSMESA, key, true); }

void lgl_context_destroy_display(enum lgl_winsys ws, void *display)
{
    lgl_context *dead = NULL;
    pthread_mutex_lock(&contexts_lock);
    for (lgl_context **link = &contexts; *link;) {
        lgl_context *c = *link;
        if (c->winsys != ws || c->display != display) {
            link = &c->next;
            continue;
        }
        *link = c->next;
        if (doom_locked(c)) {
            c->next = dead;
            dead = c;
        }
    }
    pthread_mutex_unlock(&contexts_lock);
    while (dead) {
        lgl_context *next = dead->next;
        context_free(dead);
        dead = next;
    }
}

static _Atomic(lgl_context *) default_ready; /* default_context once ready */

static lgl_context *get_default(void)
{
    lgl_context *d = atomic_load_explicit(&default_ready, memory_order_acquire);
    if (d)
        return d;
    pthread_mutex_lock(&contexts_lock);
    if (!default_context)
        default_context = context_new(LGL_WINSYS_DEFAULT, NULL, NULL, next_lookup, NULL);
    lgl_context *c = default_context;
    make_ready(c);
    atomic_store_explicit(&default_ready, c, memory_order_release);
    pthread_mutex_unlock(&contexts_lock);
    return c;
}

lgl_context *lgl_cur_default(void) { return get_default(); }

const lgl_gl_table *lgl_forward_table(void) { return &lgl_cur()->gl; }

static void print_stats(void)
{
    fprintf(stderr, "litgl stats: lit_vertices=%llu lit_draws=%llu forwarded_draws=%llu refined_vertices=%llu\n",
            (unsigned long long)atomic_load(&lgl_statistics.lit_vertices),
            (unsigned long long)atomic_load(&lgl_statistics.lit_draws),
            (unsigned long long)atomic_load(&lgl_statistics.forwarded_draws),
            (unsigned long long)atomic_load(&lgl_statistics.refined_vertices));
}

__attribute__((constructor)) static void register_stats(void)
{
    if (env_flag("LITGL_STATS"))
        atexit(print_stats);
}
