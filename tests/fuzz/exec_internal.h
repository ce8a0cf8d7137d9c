/* Shared by the executor's files (exec*.c). */
#ifndef LITGL_FUZZ_EXEC_INTERNAL_H
#define LITGL_FUZZ_EXEC_INTERNAL_H

#include <GL/gl.h>
#include <GL/glext.h>

#include "fuzz.h"
#include "ops.h"

/* The executor: observations go to obs, or the program is printed to emit. */
typedef struct fz_x {
    FILE *obs, *emit;
    int idx; /* the call's index in the whole sequence */
} fz_x;

extern GLfloat fz_feedback[FZ_FEEDBACK_MAX];
extern GLuint fz_select[FZ_SELECT_MAX];

void fz_run_call(fz_x *x, const fz_call *c);
void fz_run_arrays(fz_x *x, const fz_call *c);
void fz_run_lists_eval(fz_x *x, const fz_call *c);

void fz_observe(fz_x *x, int kind, const double *v, int n);
void fz_observe_error(fz_x *x, GLenum e);
void fz_observe_i(fz_x *x, const GLint *v, int n);
void fz_observe_f(fz_x *x, const GLfloat *v, int n);
void fz_fill_i(GLint v[16]);
void fz_fill_f(GLfloat v[16]);
void fz_bools(GLint v[16], const GLboolean b[16]);

/* C text of an argument (for the reproducer); each returns one of a ring
 * of static buffers, so a few can be used in one printf. */
const char *fz_i(const fz_call *c, int k);
const char *fz_u(const fz_call *c, int k);
const char *fz_f(const fz_call *c, int k);
const char *fz_d(const fz_call *c, int k);
const char *fz_floats(const fz_call *c, int k, int n);
const char *fz_doubles(const fz_call *c, int k, int n);
/* The blob of the call at x->idx as a C expression (NULL when empty). */
const char *fz_blob(const fz_x *x, const fz_call *c);

/* Argument accessors for the call c in scope. */
#define I(k) ((GLint)c->i[k])
#define U(k) ((GLenum)c->i[k])
#define F(k) ((GLfloat)c->f[k])
#define D(k) (c->f[k])
#define PTR (c->len ? (const void *)c->blob : NULL)
#define RUN(code, ...)                                                                                   \
    do {                                                                                                 \
        if (x->emit) {                                                                                   \
            fprintf(x->emit, "    ");                                                                    \
            fprintf(x->emit, __VA_ARGS__);                                                               \
            fprintf(x->emit, ";\n");                                                                     \
        } else {                                                                                         \
            code;                                                                                        \
        }                                                                                                \
    } while (0)

#endif
