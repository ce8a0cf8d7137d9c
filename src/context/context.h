/* litgl contexts: one per backend context, the current one per thread. */
#ifndef LITGL_CONTEXT_H
#define LITGL_CONTEXT_H

#include <stdatomic.h>
#include <stdbool.h>

#include "attrib.h"
#include "dlist.h"
#include "gl_table.h"
#include "light.h"
#include "state.h"
#include "twoside.h"
#include "vertex.h"

/* The window system that made a context: contexts are keyed by (winsys,
 * handle), so an OSMesa and an EGL handle never meet. */
enum lgl_winsys {
    LGL_WINSYS_DEFAULT, /* the process default context */
    LGL_WINSYS_OSMESA,
    LGL_WINSYS_EGL,
    LGL_WINSYS_GLX,
};

typedef void *(*lgl_lookup_fn)(void *user, const char *name);

typedef struct lgl_context {
    void *key;        /* the backend's context handle (OSMesaContext, ...) */
    enum lgl_winsys winsys;
    void *display;    /* EGLDisplay / X Display *, NULL for OSMesa */
    /* How gl was resolved, kept for backend commands outside the table
     * (lgl_context_proc).  user must outlive the context (NULL so far). */
    lgl_lookup_fn lookup;
    void *lookup_user;
    /* The backend's functions, never litgl's own.  One exception: with
     * LITGL_CAPTURE set, an OSMesa context's Finish is litgl's capture hook
     * (osmesa.c), which calls the backend's glFinish and then takes the
     * frame; real_finish is that backend glFinish. */
    lgl_gl_table gl;
    void (*real_finish)(void);
    int binds;            /* threads this context is current in */
    bool doomed;          /* destroyed while current: freed when released */
    bool ready;       /* limits queried and state initialised */
    bool bypass;      /* forward everything untouched */
    bool restart_seen; /* primitive restart enabled once: lit indexed draws ask the backend */
    bool generic0_seen; /* generic attribute array 0 enabled once: lit draws ask the backend */
    struct lgl_generic0_swap { /* the vertex array, while generic array 0 stands in for it */
        bool active;
        lgl_client_array array;
        GLuint buffer;
    } generic0;
    enum lgl_precision precision;
    bool phong;       /* LITGL_SPECULAR: Phong's specular model (lgl_env.phong) */
    /* The backend's colour array is litgl's, lent from one lit draw to the
     * next (src/backend/emit.c); lgl_arrays_settle gives the program's
     * back before anything else reaches the backend. */
    bool color_lent;
    const float *lent_color; /* while color_lent: the colour pointer the backend has, or NULL */
    /* Also lent, after a lit glBegin/glEnd of vertices, normals and unit
     * 0's coordinates only: litgl's immediate-mode arrays as the vertex,
     * normal and (tex0_constant false) unit 0 arrays, these pointers;
     * color_lent is set with it, and the same settle gives them back. */
    struct lgl_imm_lent {
        bool active, tex0_constant;
        const float *pos, *nrm, *tex;
    } imm_lent;
    /* The current colour, normal and unit 0 coordinates litgl last gave
     * the backend after a lit glBegin/glEnd (src/vertex/immediate.c).
     * valid only while the arrays stay lent, and until a current value
     * or a backend list reaches the backend (lgl_current_forwarded): any
     * other command that could change them ends the lending first. */
    struct lgl_sent_current {
        bool valid;
        float color[4], normal[3], tex0[4];
    } sent_current;
    /* glMaterial is not forwarded while nothing in the backend reads its
     * material (src/backend/material.c): stale says the backend's may
     * differ from litgl's; fragment_program_seen, GL_FRAGMENT_PROGRAM_ARB
     * (its programs read state.material) was enabled once. */
    bool material_stale, fragment_program_seen;
    lgl_state st;
    lgl_immediate imm;
    lgl_scratch scratch;
    lgl_dl_state dl;
    lgl_attrib_stacks attrib;
    lgl_twoside twoside;
    lgl_plan plan;
    /* Adaptive shading (LITGL_SHADING, LITGL_TOLERANCE, LITGL_REFINE_BUDGET)
     * and its scratch (src/vertex/refine_draw.c). */
    bool adaptive, show_refinement;
    float tolerance, refine_budget;
    lgl_refine_scratch refine;
    struct lgl_vaos *vaos; /* the array sets of the vertex array objects not bound (src/api/vao.c) */
    struct lgl_context *next;
} lgl_context;

/* The kept array sets of the vertex array objects, freed (src/api/vao.c). */
void lgl_vaos_free(lgl_context *c);
/* Around a lit draw's emission: with an object other than 0 bound, the
 * draw goes to object 0 with the bound object's arrays (true), and
 * object 0 gets its own back after (src/api/vao.c). */
bool lgl_vao_emit_begin(lgl_context *c);
void lgl_vao_emit_end(lgl_context *c);
/* Around a command that may change which object is bound and its arrays
 * in ways litgl does not compute (glPopClientAttrib, the client-default
 * commands): the arrays of the object bound put away before, and after,
 * the binding and the bound object's arrays read back from the backend. */
void lgl_vao_stash(lgl_context *c);
void lgl_vao_follow_backend(lgl_context *c);

/* The current context of this thread; when the program never bound one
 * through an interposed MakeCurrent, a process default context backed by
 * whatever GL comes next in symbol order.  Never NULL. */
extern _Thread_local lgl_context *lgl_tls_current __attribute__((tls_model("initial-exec")));
lgl_context *lgl_cur_default(void);
/* Inline: every GL call asks for it, twice for a handler behind the
 * generated entry point (glVertex, glNormal per vertex). */
static inline lgl_context *lgl_cur(void)
{
    lgl_context *c = lgl_tls_current;
    return __builtin_expect(c != NULL, 1) ? c : lgl_cur_default();
}

/* The program's colour array back in the backend when litgl's is lent
 * (emit.c): called by every executor but the few that cannot see it
 * (tools/gen_api.py, LENT_ARRAYS_BLIND) and by every forwarded draw. */
void lgl_backend_return_arrays(lgl_context *c);
/* A current value, or a list of the backend's, went to the backend. */
static inline void lgl_current_forwarded(lgl_context *c) { c->sent_current.valid = false; }

static inline void lgl_arrays_settle(lgl_context *c)
{
    if (__builtin_expect(c->color_lent, 0))
        lgl_backend_return_arrays(c);
}

/* Binding (context.c).  lgl_context_bind(NULL) unbinds the thread.
 * lgl_context_for is lgl_context_for_ws(LGL_WINSYS_OSMESA, NULL, ...). */
lgl_context *lgl_context_for(void *key, void *(*lookup)(void *user, const char *name), void *user);
void lgl_context_bind(lgl_context *c);
void lgl_context_destroy(void *key);
/* c (just created) shares display lists and buffer objects (litgl's
 * copies of them) with `with`: the Create
 * interposers (OSMesaCreateContext*, eglCreateContext, glXCreate*Context)
 * call it for a context made with a share context. */
void lgl_context_share_lists(lgl_context *c, lgl_context *with);

/* The litgl context of a backend context, created on first sight with its
 * table resolved through lookup.  display: the EGLDisplay or X Display. */
lgl_context *lgl_context_for_ws(enum lgl_winsys ws, void *display, void *key, lgl_lookup_fn lookup,
                                void *user);
/* The same, with prepare(c) run once on a new context before anyone can
 * see it (the contexts lock is held: prepare must not bind or create). */
lgl_context *lgl_context_for_ws_prepared(enum lgl_winsys ws, void *display, void *key,
                                         lgl_lookup_fn lookup, void *user,
                                         void (*prepare)(lgl_context *c));
/* Destroy the litgl context of (ws, key).  A context current in a thread
 * stays usable there until that thread binds another one (EGL and GLX
 * defer destruction of a current context the same way); unbind_here first
 * releases it from the calling thread (OSMesa frees at once). */
void lgl_context_destroy_ws(enum lgl_winsys ws, void *key, bool unbind_here);
/* Every context of a display (eglTerminate), deferred as above. */
void lgl_context_destroy_display(enum lgl_winsys ws, void *display);
/* The thread's bound context, NULL when none was bound (lgl_cur would
 * give the default context). */
lgl_context *lgl_context_bound(void);

/* A backend command outside lgl_gl_table (glBindFramebuffer, ...) through
 * the lookup the context was resolved with; never litgl's own. */
void *lgl_context_proc(const lgl_context *c, const char *name);

/* Process-wide statistics. */
typedef struct lgl_stats {
    atomic_ullong lit_vertices, lit_draws, forwarded_draws;
    atomic_ullong refined_vertices; /* vertices adaptive shading added */
} lgl_stats;
extern lgl_stats lgl_statistics;

/* Resolve a symbol of the GL underneath, skipping litgl's own: whatever
 * follows litgl in symbol order, else the loaded GL libraries (a library
 * the program dlopened RTLD_LOCAL is not in symbol order). */
void *lgl_next_symbol(const char *name);
/* True if p points into liblitgl itself. */
bool lgl_is_own_symbol(const void *p);

#endif
