/* Mesa's immediate-mode attribute sizes (attr_sizes.h). */
#include "attr_sizes.h"

#include <string.h>

static void ensure_valid(lgl_attr_sizes *z)
{
    if (z->valid)
        return;
    memset(z, 0, sizeof *z);
    z->valid = true;
}

/* Mesa grows the attribute to n: after more than 8 vertices, outside
 * glBegin, a new attribute first resets the whole vertex. */
static void grow(lgl_attr_sizes *z, bool in_begin, unsigned a, int n)
{
    if (!in_begin && z->size[a] == 0 && z->vertices > 8)
        memset(z, 0, sizeof *z), z->valid = true;
    z->size[a] = z->active[a] = (unsigned char)n;
    z->vertices = 0;
}

void lgl_sizes_touch(lgl_attr_sizes *z, bool in_begin, unsigned a, int n)
{
    ensure_valid(z);
    if (a < LGL_SZ_COUNT && n > z->size[a])
        grow(z, in_begin, a, n);
}

void lgl_sizes_attr(lgl_attr_sizes *z, bool in_begin, unsigned a, int n, const float v[4], float cur[4])
{
    static const float defaults[4] = {0, 0, 0, 1};
    ensure_valid(z);
    int keep_to = n; /* cur[n .. keep_to - 1] keep their values */
    if (n > z->size[a])
        grow(z, in_begin, a, n);
    else if (n < z->active[a])
        z->active[a] = (unsigned char)n; /* filled with the defaults */
    else
        keep_to = z->size[a]; /* Mesa fills nothing: the last values stay */
    for (int k = 0; k < 4; k++)
        cur[k] = k < n ? v[k] : k < keep_to ? cur[k] : defaults[k];
}

void lgl_sizes_vertex(lgl_attr_sizes *z, bool in_begin)
{
    ensure_valid(z);
    if (!z->position) { /* the vertex grows by a position */
        if (!in_begin && z->vertices > 8)
            memset(z, 0, sizeof *z), z->valid = true;
        z->position = true;
        z->vertices = 0;
    }
    z->vertices++;
}

void lgl_sizes_begin(lgl_attr_sizes *z)
{
    if (z->valid && !z->position)
        z->valid = false; /* Mesa flushes the attributes given outside glBegin */
}
