/* The refined triangles' own vertices, apart: the backend copies every
 * vertex in a draw's index range (client arrays are uploaded whole, from
 * the smallest index to the largest), so drawing the parents and their
 * pieces from the whole mesh copied the draw's vertices two more times;
 * the teapots' parents use a tenth of them. */
#include <string.h>

#include "refine_internal.h"

enum { UNMAPPED = 0xffffffffu };

/* Vertex v of m in sub, copied there at its first use. */
static bool map_vertex(const lgl_refine_mesh *m, lgl_refine_mesh *sub, unsigned *remap, unsigned v, unsigned *out)
{
    if (remap[v] == UNMAPPED) {
        if (!refine_append(sub, m, v))
            return false;
        remap[v] = (unsigned)(sub->nverts - 1);
    }
    *out = remap[v];
    return true;
}

static bool map_list(const lgl_refine_mesh *m, const lgl_refine_tris *from, lgl_refine_mesh *sub,
                     lgl_refine_tris *to, unsigned *remap)
{
    to->n = 0;
    for (size_t t = 0; t < from->n; t++) {
        unsigned v[3];
        for (int k = 0; k < 3; k++)
            if (!map_vertex(m, sub, remap, from->v[3 * t + (size_t)k], &v[k]))
                return false;
        if (!refine_push_triangle(to, v[0], v[1], v[2]))
            return false;
    }
    return true;
}

bool lgl_refine_compact(const lgl_refine_mesh *m, lgl_refine_mesh *sub, unsigned *remap, size_t *parent_vertices)
{
    if (sub->nchannels != m->nchannels || memcmp(sub->width, m->width, sizeof m->width) != 0) {
        lgl_refine_mesh_free_data(sub); /* another channel layout */
        sub->nchannels = m->nchannels;
        memcpy(sub->width, m->width, sizeof m->width);
    }
    memcpy(sub->has_lit, m->has_lit, sizeof m->has_lit);
    sub->material_channel = m->material_channel;
    sub->nverts = 0;
    memset(remap, 0xff, m->nverts * sizeof *remap);
    if (!map_list(m, &m->parents, sub, &sub->parents, remap))
        return false;
    *parent_vertices = sub->nverts;
    return map_list(m, &m->pieces, sub, &sub->pieces, remap);
}
