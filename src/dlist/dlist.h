/* Display lists, owned by litgl.
 *
 * Lighting depends on the state when a list is *executed*, so litgl
 * records lists itself and replays them through its own entry points
 * (lgl_x_*), never through the backend's display lists.  The recorders
 * of most commands are generated (dlist_gen.c); the array draws, which GL
 * dereferences at compile time, are recorded here by hand. */
#ifndef LITGL_DLIST_H
#define LITGL_DLIST_H

#include <GL/gl.h>
#include <pthread.h>
#include <stdbool.h>
#include <stddef.h>

#include "cae_window.h"

struct lgl_context;

#define LGL_MAX_LIST_NESTING 64

/* One list: a sequence of records [u32 command][u32 bytes][payload]. */
typedef struct lgl_dlist {
    unsigned char *data;
    size_t size, cap;
    int refs; /* one for the name, one per replay in progress */
    struct lgl_dl_blocks *blocks; /* its glBegin/glEnd blocks (dlist_block.c) */
} lgl_dlist;

typedef struct lgl_dl_name {
    GLuint name;
    lgl_dlist *list;
} lgl_dl_name;

/* The list names of one context, or of a group of contexts that share. */
typedef struct lgl_dl_space {
    pthread_mutex_t lock;
    int refs;
    lgl_dl_name *names; /* sorted by name */
    size_t count, cap;
    GLuint max_name; /* the largest name ever given a list (deleting it does not lower this) */
} lgl_dl_space;

typedef struct lgl_dl_state {
    bool compiling;   /* between glNewList and glEndList */
    bool execute;     /* GL_COMPILE_AND_EXECUTE */
    GLuint name;      /* the list being compiled */
    lgl_dlist *building;
    int depth;        /* nesting of glCallList */
    GLuint base;      /* glListBase */
    lgl_dl_space *space;
    GLint saved_unpack_buffer; /* during a replayed image command */
    /* LITGL_BYPASS set while a list is compiled (by litgl or, bypassed, by
     * the backend) takes effect after glEndList: the list ends where it
     * began. */
    bool backend_compiling, bypass_pending, bypass_next;
    /* Bypassed, the backend's list is GL_COMPILE: its glBegin begins no
     * primitive litgl could be inside of. */
    bool backend_compile_only;
    /* The current attributes before a replayed array draw. */
    float saved_color[4], saved_normal[3], saved_secondary[4];
    float saved_texcoord[8][4];
    float saved_fog_coord; /* these two are kept by the backend alone */
    GLboolean saved_edge_flag;
    lgl_cae_model cae; /* Mesa's vertex store, for GL_COMPILE_AND_EXECUTE */
} lgl_dl_state;

/* litglParameteri(LITGL_BYPASS) while a list is compiled: kept for
 * glEndList (true), or false when no list is being compiled. */
bool lgl_dl_defer_bypass(struct lgl_context *c, bool on);

/* Records beyond the GL commands. */
enum {
    LGL_DL_UNPACK_PUSH = 0x10000, /* pixel-store state of the next command */
    LGL_DL_UNPACK_POP,
    LGL_DL_ERROR, /* a GL error GL raises when the list is executed */
    /* Around the records of one array draw: when the list is called, the
     * draw inside glBegin/glEnd is GL_INVALID_OPERATION and skipped, and
     * the current attributes are left as before the draw (as Mesa's
     * lists leave them). */
    LGL_DL_DRAW_BEGIN,
    LGL_DL_DRAW_END,
};

/* For the generated recorders: room for one record of `bytes` in the list
 * being compiled (8-byte aligned), or NULL (GL_OUT_OF_MEMORY recorded). */
unsigned char *lgl_dl_append(struct lgl_context *c, unsigned command, size_t bytes);
/* Bytes a COMPSIZE pointer parameter carries (SIZE_MAX: keep the pointer
 * itself). */
size_t lgl_dl_compsize(struct lgl_context *c, unsigned command, unsigned param, const long *args);
/* The pixel-store state around an image command. */
void lgl_dl_rec_unpack(struct lgl_context *c, bool push);
/* An image command compiled with a pixel-unpack buffer bound records the
 * data in the buffer (GL dereferences pixel data at compile time).
 * lgl_dl_unpack_buffer: the buffer bound (0: none), unbound in the backend
 * while the command is recorded, so the data's size is that of client
 * memory.  lgl_dl_unpack_read: *ptr (an offset into buffer) becomes a copy
 * of the `bytes` there (*copy, freed by lgl_dl_unpack_restore); false, with
 * the error GL gives and the buffer bound again, when they are not all in
 * the buffer (the command is then not recorded).  lgl_dl_unpack_restore
 * binds the buffer again. */
GLuint lgl_dl_unpack_buffer(struct lgl_context *c);
bool lgl_dl_unpack_read(struct lgl_context *c, GLuint buffer, const void **ptr, size_t bytes, void **copy);
void lgl_dl_unpack_restore(struct lgl_context *c, GLuint buffer, void *copy);
void lgl_dl_rec_error(struct lgl_context *c, GLenum error);
/* True while the backend itself is between glBegin and glEnd (a list
 * compiled and executed around an unlit glBegin): it refuses every query
 * then, so an image command recorded there (GL_INVALID_OPERATION when it
 * runs) reads no pixel-store state and keeps no data. */
bool lgl_dl_backend_in_begin(const struct lgl_context *c);
/* A generic attribute index below the backend's GL_MAX_VERTEX_ATTRIBS. */
bool lgl_dl_attrib_index_ok(struct lgl_context *c, GLuint index);

/* Record the start or the end of one array draw (LGL_DL_DRAW_BEGIN/END). */
void lgl_dl_rec_draw_mark(struct lgl_context *c, bool begin);
void lgl_dl_replay_special(struct lgl_context *c, unsigned command, const unsigned char *data);

/* Context life: a fresh space, or one shared with another context. */
void lgl_dl_init(lgl_dl_state *dl, lgl_dl_state *share_with);
void lgl_dl_fini(lgl_dl_state *dl);

#endif
