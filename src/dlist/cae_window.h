/* What Mesa's own executor is inside while a list is compiled with
 * GL_COMPILE_AND_EXECUTE.
 *
 * Mesa 22.3.6 gathers a list's vertices in a store and executes the
 * store's primitives only when it compiles them into a list node: at the
 * next command that is not a vertex or an attribute, at glEndList, and
 * when an attribute grows the store's vertex format (a new attribute or
 * a larger size) while the store holds vertices.  A node cut in the
 * middle of a primitive ends with a glBegin and no glEnd, so from then on
 * until the next node is executed Mesa is inside glBegin/glEnd for every
 * command it executes at once: glGetError, glIsEnabled, glIsList,
 * glGenLists, glDeleteLists, glRenderMode, glFinish and (executed before
 * it is compiled) glShadeModel raise GL_INVALID_OPERATION there (measured on
 * Mesa alone: tests/fuzz/test_found.c, fuzz-found-mesa).  litgl executes the list's glBegin and glEnd
 * when they come, so it models Mesa's store to give the same errors.
 *
 * It also defers what the store holds: a record the store takes (the
 * list's glBegin/glEnd blocks, glRect, array draws) is not executed when
 * it is compiled but when the store is compiled, replayed from the list
 * then, so commands run at once (glGet*, glRenderMode, glFeedbackBuffer,
 * glGetError) see the state of before the blocks as Mesa's do, and an
 * attribute after the store's last vertex is not executed at all (Mesa's
 * loopback replays vertices).  While the list's own block is open litgl's
 * glBegin state says inside, as it did when the block ran at once, so
 * compiled commands GL refuses there are refused; after a cut inside a
 * primitive the rest of the primitive runs at once as before. */
#ifndef LITGL_CAE_WINDOW_H
#define LITGL_CAE_WINDOW_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stddef.h>

struct lgl_context;

enum { LGL_CAE_ATTRIBS = 26 };

/* A record the store took, to run when the store is compiled. */
typedef struct lgl_cae_held {
    size_t at;          /* its offset in the list */
    unsigned char role; /* a vertex, an attribute or another command */
} lgl_cae_held;

typedef struct lgl_cae_model {
    size_t scanned;                        /* bytes of the list already modelled */
    unsigned char size[LGL_CAE_ATTRIBS];   /* the store's vertex format */
    unsigned vertices;                     /* vertices in the store */
    bool used;                             /* the store holds a primitive or a vertex */
    bool in_prim;                          /* a glBegin compiled without its glEnd */
    bool inside;                           /* Mesa's executor is inside glBegin/glEnd */
    size_t begin_at;                       /* the record of the open glBegin (in_prim) */
    GLenum shade_model;                    /* what Mesa's list believes (list_forms.c) */
    bool shade_dropped;                    /* the last glShadeModel was not compiled */
    lgl_cae_held *deferred;                  /* the records the store holds, not run yet */
    size_t ndeferred, cap_deferred;
    bool last_deferred;                    /* the last record modelled went into the store */
    bool fake_begin;                       /* in_begin set for the list's deferred block */
    bool no_defer;                         /* cut inside a primitive: the rest runs at once */
    bool draw_in_prim;                     /* an array draw's records inside the block */
    bool in_draw;                          /* an array draw's records outside it */
    bool replaying;                        /* the store's records are being run */
    bool whole;                            /* all of them, or at glEndList: on the backend directly */
    bool ending;                           /* glEndList runs the store */
} lgl_cae_model;

/* glNewList: a fresh store. */
void lgl_cae_reset(struct lgl_context *c);
/* Before a record of `command` is appended to the list being compiled. */
void lgl_cae_before_record(struct lgl_context *c, unsigned command);
/* glEndList: the store is compiled and executed. */
void lgl_cae_end_list(struct lgl_context *c);
/* Context end: the model's memory. */
void lgl_cae_free(lgl_cae_model *m);
/* The error Mesa's list compiler records for a list's record (command, its
 * payload of bytes) without compiling its vertex store first (a glBegin of
 * a bad mode, a glMaterial of a bad face or name, litgl's error records),
 * or GL_NO_ERROR. */
GLenum lgl_cae_compile_error(unsigned command, const unsigned char *payload, size_t bytes);
/* Whether Mesa's list compiler cuts its vertex store before the command
 * inside a primitive, keeping the command as a node of its own (glCallList,
 * glCallLists, glEvalCoord, glEvalPoint). */
bool lgl_cae_cuts_primitive(unsigned command);
/* For the entry points of compiled commands: lgl_cae_mark before the
 * command is recorded, lgl_cae_deferred after: whether what it recorded
 * went into Mesa's vertex store, to run later (the command is then not
 * executed now). */
size_t lgl_cae_mark(const struct lgl_context *c);
bool lgl_cae_deferred(struct lgl_context *c, size_t mark);
/* Whether a command executed now finds Mesa inside glBegin/glEnd
 * (always false unless a list is compiled with GL_COMPILE_AND_EXECUTE). */
bool lgl_cae_backend_inside(struct lgl_context *c);
/* If so, the command's GL_INVALID_OPERATION is recorded and true returned:
 * the caller does nothing more. */
bool lgl_cae_refuse(struct lgl_context *c);
/* While a list is compiled: whether its own glBegin is open (a valid one
 * compiled without its glEnd yet: Mesa's vertex store is inside a
 * primitive), and the offset of that glBegin's record. */
bool lgl_cae_list_open(struct lgl_context *c, size_t *begin_at);
/* Around a command GL runs at once, called while a list is compiled:
 * inside a GL_COMPILE_AND_EXECUTE list's own glBegin, litgl's glBegin
 * state is set to Mesa's executor's for it (outside; the window is for
 * the handlers of the commands that check it, lgl_cae_refuse) and put
 * back after; lgl_cae_exec_begin returns what to put back. */
bool lgl_cae_exec_begin(struct lgl_context *c);
void lgl_cae_exec_end(struct lgl_context *c, bool was);
/* The record just appended, of `bytes`, was moved before the open glBegin
 * (list_forms.c). */
void lgl_cae_moved_before_block(struct lgl_context *c, size_t bytes);

#endif
