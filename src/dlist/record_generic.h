/* Generic vertex attribute arrays of an array draw being compiled into a
 * display list (record_generic.c). */
#ifndef LITGL_DLIST_RECORD_GENERIC_H
#define LITGL_DLIST_RECORD_GENERIC_H

#include <stdbool.h>
#include <stddef.h>

#include "state.h"

struct lgl_context;

#define LGL_MAX_GENERIC 16

typedef struct lgl_generic_attrib {
    GLuint index;
    bool integer, normalized;
    lgl_client_array array; /* pointing into copy for a buffer's data */
    unsigned char *copy;    /* the buffer read back, or NULL */
    size_t bytes;           /* readable from array.ptr (SIZE_MAX: client memory) */
} lgl_generic_attrib;

typedef struct lgl_generic_set {
    int n;
    lgl_generic_attrib at[LGL_MAX_GENERIC]; /* enabled ones, by index */
} lgl_generic_set;

/* The enabled generic arrays, as the backend has them now. */
void lgl_generic_begin(struct lgl_context *c, lgl_generic_set *set);
void lgl_generic_end(lgl_generic_set *set);
/* Attribute 0's array is enabled: it, not the vertex array, provokes. */
bool lgl_generic_has_zero(const lgl_generic_set *set);
/* Record element i of attribute 0 (zero) or of every other one. */
void lgl_generic_record(struct lgl_context *c, const lgl_generic_set *set, GLint i, bool zero);

#endif
