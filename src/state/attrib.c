/* Attribute stacks: what each GL_*_BIT group means for litgl's state
 * (OpenGL 2.1, table 6.x "Attribute"), saved on push, restored on pop. */
#include <string.h>

#include "attrib.h"

GLenum lgl_attrib_push(lgl_attrib_stacks *a, const lgl_state *s, GLbitfield mask, GLuint list_base)
{
    if (a->server_depth >= a->max_server)
        return GL_STACK_OVERFLOW;
    lgl_attrib_level *l = &a->server[a->server_depth++];
    l->mask = mask;
    l->env = s->env;
    l->lighting = s->lighting;
    l->color_material = s->color_material;
    l->cull_face = s->cull_face;
    l->color_sum = s->color_sum;
    l->vertex_program = s->vertex_program;
    l->cm_face = s->cm_face;
    l->cm_mode = s->cm_mode;
    l->cull_mode = s->cull_mode;
    l->matrix_mode = s->matrix_mode;
    memcpy(l->color, s->color, sizeof l->color);
    memcpy(l->normal, s->normal, sizeof l->normal);
    memcpy(l->secondary, s->secondary, sizeof l->secondary);
    memcpy(l->texcoord, s->texcoord, sizeof l->texcoord);
    l->active_texture = s->active_texture;
    memcpy(l->texgen, s->texgen, sizeof l->texgen);
    l->list_base = list_base;
    memcpy(l->color_indexes, s->color_indexes, sizeof l->color_indexes);
    return GL_NO_ERROR;
}

static void restore_lighting(lgl_state *s, const lgl_attrib_level *l)
{
    /* Everything of the lighting group, the light enables included. */
    lgl_env keep = s->env;
    s->env = l->env;
    s->env.normalize = keep.normalize;
    s->env.rescale_normal = keep.rescale_normal;
    memcpy(s->env.modelview, keep.modelview, sizeof keep.modelview);
    s->lighting = l->lighting;
    s->color_material = l->color_material;
    s->cm_face = l->cm_face;
    s->cm_mode = l->cm_mode;
    memcpy(s->color_indexes, l->color_indexes, sizeof s->color_indexes);
}

static void restore_enables(lgl_state *s, const lgl_attrib_level *l)
{
    s->lighting = l->lighting;
    s->color_material = l->color_material;
    for (int i = 0; i < LGL_MAX_LIGHTS; i++)
        s->env.light[i].enabled = l->env.light[i].enabled;
    s->env.normalize = l->env.normalize;
    s->env.rescale_normal = l->env.rescale_normal;
    s->cull_face = l->cull_face;
    s->color_sum = l->color_sum;
    s->vertex_program = l->vertex_program;
}

GLenum lgl_attrib_pop(lgl_attrib_stacks *a, lgl_state *s, GLuint *list_base)
{
    if (a->server_depth <= 0)
        return GL_STACK_UNDERFLOW;
    const lgl_attrib_level *l = &a->server[--a->server_depth];
    GLbitfield m = l->mask;
    if (m & GL_LIGHTING_BIT)
        restore_lighting(s, l);
    if (m & GL_ENABLE_BIT)
        restore_enables(s, l);
    if (m & GL_TRANSFORM_BIT) {
        s->matrix_mode = l->matrix_mode;
        s->env.normalize = l->env.normalize;
        s->env.rescale_normal = l->env.rescale_normal;
    }
    if (m & GL_CURRENT_BIT) {
        memcpy(s->color, l->color, sizeof l->color);
        memcpy(s->normal, l->normal, sizeof l->normal);
        memcpy(s->secondary, l->secondary, sizeof l->secondary);
        memcpy(s->texcoord, l->texcoord, sizeof l->texcoord);
    }
    if (m & GL_POLYGON_BIT) {
        s->cull_face = l->cull_face;
        s->cull_mode = l->cull_mode;
    }
    if (m & GL_TEXTURE_BIT)
        s->active_texture = l->active_texture;
    if (m & (GL_TEXTURE_BIT | GL_ENABLE_BIT))
        memcpy(s->texgen, l->texgen, sizeof s->texgen);
    if (m & GL_LIST_BIT)
        *list_base = l->list_base;
    return GL_NO_ERROR;
}

GLenum lgl_client_attrib_push(lgl_attrib_stacks *a, const lgl_state *s, GLbitfield mask)
{
    if (a->client_depth >= a->max_client)
        return GL_STACK_OVERFLOW;
    lgl_client_level *l = &a->client[a->client_depth++];
    l->mask = mask;
    l->vertex_array = s->vertex_array;
    l->normal_array = s->normal_array;
    l->color_array = s->color_array;
    l->secondary_array = s->secondary_array;
    memcpy(l->texcoord_array, s->texcoord_array, sizeof l->texcoord_array);
    l->fog_coord_pointer = s->fog_coord_pointer;
    l->edge_flag_pointer = s->edge_flag_pointer;
    l->edge_flag_array = s->edge_flag_array;
    l->fog_coord_array = s->fog_coord_array;
    l->index_array = s->index_array;
    l->client_active_texture = s->client_active_texture;
    l->buffer_binding = s->buffer_binding;
    l->array_lock = s->array_lock;
    return GL_NO_ERROR;
}

GLenum lgl_client_attrib_pop(lgl_attrib_stacks *a, lgl_state *s)
{
    if (a->client_depth <= 0)
        return GL_STACK_UNDERFLOW;
    const lgl_client_level *l = &a->client[--a->client_depth];
    if (l->mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
        s->vertex_array = l->vertex_array;
        s->normal_array = l->normal_array;
        s->color_array = l->color_array;
        s->secondary_array = l->secondary_array;
        memcpy(s->texcoord_array, l->texcoord_array, sizeof l->texcoord_array);
        s->fog_coord_pointer = l->fog_coord_pointer;
        s->edge_flag_pointer = l->edge_flag_pointer;
        s->edge_flag_array = l->edge_flag_array;
        s->fog_coord_array = l->fog_coord_array;
        s->index_array = l->index_array;
        s->client_active_texture = l->client_active_texture;
        s->buffer_binding = l->buffer_binding;
        s->array_lock = l->array_lock;
    }
    return GL_NO_ERROR;
}
