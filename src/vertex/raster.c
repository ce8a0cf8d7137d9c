/* glRasterPos with lighting on: the current raster colour is the lit front
 * colour of the raster position with the current normal and colour
 * (OpenGL 2.1, 2.13).  litgl lights that one vertex and lets the backend,
 * whose lighting is off, take the lit colour as its current colour while
 * it sets the raster position; the program's current colour is put back
 * after. */
#include "context.h"
#include "vertex_internal.h"

void lgl_vertex_raster_pos(lgl_context *c, float x, float y, float z, float w)
{
    const lgl_state *s = &c->st;
    lgl_lit_batch out;
    if (!lgl_scratch_outputs(c, 1, &out))
        return;
    float pos[4] = {x, y, z, w};
    lgl_client_array vertex = {.enabled = true, .size = 4, .type = GL_FLOAT, .ptr = pos};
    lgl_client_array current = {.enabled = false}; /* normal and colour: the current ones */
    lgl_lit_source src = {.vertex = &vertex, .normal = &current, .color = &current};
    lgl_light_range(c, &src, 0, 1, &out);
    /* The raster secondary colour is lighting's too: the specular term
     * with GL_SEPARATE_SPECULAR_COLOR, else zero. */
    float secondary[3] = {0, 0, 0};
    if (out.front_secondary)
        for (int k = 0; k < 3; k++)
            secondary[k] = out.front_secondary[k];
    bool has_secondary = c->gl.SecondaryColor3fv != NULL;
    c->gl.Color4fv(out.front);
    if (has_secondary)
        c->gl.SecondaryColor3fv(secondary);
    c->gl.RasterPos4f(x, y, z, w);
    c->gl.Color4fv(s->color);
    if (has_secondary)
        c->gl.SecondaryColor3fv(s->secondary);
}

/* glRect: "exactly equivalent" to a polygon of four vertices (OpenGL 2.1,
 * 2.10), buffered and lit as one; drawn as GL_QUADS, as Mesa draws it,
 * so that its triangles (in feedback, say) come in Mesa's order. */
void lgl_vertex_rect(lgl_context *c, float x1, float y1, float x2, float y2)
{
    lgl_vertex_begin(c, GL_QUADS);
    lgl_vertex_vertex(c, x1, y1, 0, 1);
    lgl_vertex_vertex(c, x2, y1, 0, 1);
    lgl_vertex_vertex(c, x2, y2, 0, 1);
    lgl_vertex_vertex(c, x1, y2, 0, 1);
    lgl_vertex_end(c);
}
