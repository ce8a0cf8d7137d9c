/* The generator's random numbers and its model of the GL state (gen.c,
 * gen_blocks.c). */
#ifndef LITGL_FUZZ_GEN_UTIL_H
#define LITGL_FUZZ_GEN_UTIL_H

#include <GL/gl.h>
#include <GL/glext.h>
#include <stdbool.h>
#include <stdint.h>

#include "fuzz.h"
#include "ops.h"

enum { FZ_TEX_UNITS = 4, FZ_SLOTS = FZ_A_COUNT + FZ_TEX_UNITS, FZ_BUFFERS = 4, FZ_ELEMENT_BUFFER = 5,
       FZ_LISTS = 12, FZ_CLIENT_STACK = 16 };

/* What the generator knows of the GL state: enough to keep every array a
 * draw reads inside its storage (a draw past it reads memory the program
 * does not own, in Mesa alone as well), no more. */
typedef struct fz_client {
    int array_buffer;            /* GL_ARRAY_BUFFER binding */
    bool dangling[FZ_SLOTS];     /* the pointer names a deleted buffer */
    int source[FZ_SLOTS];        /* the buffer each pointer reads (0: client memory) */
    int client_unit;
} fz_client;

typedef struct fz_gen {
    uint64_t rng;
    fz_seq *s;
    int cap;                  /* vertices every array holds */
    size_t buffer_bytes;      /* the least size of a filled buffer */
    bool filled[FZ_BUFFERS + 2];
    fz_client cl;
    fz_client stack[FZ_CLIENT_STACK];
    int depth;
    bool maybe_begin;         /* between glBegin and glEnd, or perhaps */
    bool maybe_list;          /* compiling a list, or perhaps */
    bool lists_exist;         /* some list has been made */
    int in_list_body;         /* the generator is inside a glNewList block */
    int list_name;            /* the name of that block's list */
    int body_calls;           /* list calls made in that body */
    bool in_feedback;         /* inside a feedback or selection block */
    bool list_called;         /* a list call may have been compiled into the list being compiled */
} fz_gen;

uint64_t fz_rand(fz_gen *g);
int fz_below(fz_gen *g, int n);          /* [0, n) */
bool fz_chance(fz_gen *g, int percent);
double fz_unit(fz_gen *g);               /* [0, 1) */
double fz_range(fz_gen *g, double lo, double hi);
double fz_normalish(fz_gen *g);          /* ±[0.3, 1]: fine as a position, normal, colour or coordinate */
double fz_hostile_float(fz_gen *g);      /* NaN, Inf, huge, tiny, zero, ordinary */
int64_t fz_hostile_int(fz_gen *g);       /* negative, zero, huge, ordinary */
GLenum fz_enum(fz_gen *g, const GLenum *valid, int n); /* mostly one of valid, sometimes wrong */
#define FZ_ENUM(g, list) fz_enum(g, list, (int)(sizeof list / sizeof list[0]))

fz_call *fz_push(fz_gen *g, int op);
unsigned char *fz_alloc_blob(fz_call *c, size_t len);
int fz_type_size(GLenum type);
bool fz_arrays_drawable(const fz_gen *g);

/* gen.c: single calls */
void fz_gen_single(fz_gen *g);
void fz_gen_matrix(fz_gen *g);
void fz_gen_other_matrix(fz_gen *g);
void fz_gen_query(fz_gen *g);
void fz_gen_attribute(fz_gen *g);
void fz_gen_vertex(fz_gen *g);
bool fz_is_vertex(int op);

/* gen_arrays.c: arrays, draws, buffer objects */
void fz_gen_pointer(fz_gen *g, int kind, bool tame);
void fz_gen_draw(fz_gen *g);
void fz_gen_client_state(fz_gen *g);
void fz_gen_buffer(fz_gen *g);

/* gen_blocks.c */
void fz_gen_any(fz_gen *g);
void fz_gen_prologue(fz_gen *g);

#endif
