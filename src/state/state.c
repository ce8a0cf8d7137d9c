/* lgl_state construction, defaults and the error latch. */
#include <stdlib.h>
#include <string.h>

#include "state.h"

static bool stack_init(lgl_mstack *st, int max_depth)
{
    st->m = calloc((size_t)max_depth, sizeof *st->m);
    if (!st->m)
        return false;
    st->depth = 1;
    st->max_depth = max_depth;
    lgl_mat_identity(st->m[0]);
    return true;
}

static int at_least(int v, int lo) { return v < lo ? lo : v; }

bool lgl_state_init(lgl_state *s, const lgl_limits *limits)
{
    memset(s, 0, sizeof *s);
    s->limits = *limits;
    /* The GL minimums, should a backend answer nonsense. */
    s->limits.max_modelview_depth = at_least(s->limits.max_modelview_depth, 32);
    s->limits.max_projection_depth = at_least(s->limits.max_projection_depth, 2);
    s->limits.max_texture_depth = at_least(s->limits.max_texture_depth, 2);
    s->limits.max_texture_coords = at_least(s->limits.max_texture_coords, 1);
    if (s->limits.max_texture_coords > LGL_MAX_TEXTURE_UNITS)
        s->limits.max_texture_coords = LGL_MAX_TEXTURE_UNITS;
    s->limits.max_texture_image_units = at_least(s->limits.max_texture_image_units, s->limits.max_texture_coords);

    lgl_env_defaults(&s->env);
    for (int f = 0; f < 2; f++) {
        s->color_indexes[f][0] = 0;
        s->color_indexes[f][1] = s->color_indexes[f][2] = 1;
    }
    s->cm_face = GL_FRONT_AND_BACK;
    s->cm_mode = GL_AMBIENT_AND_DIFFUSE;
    s->env.cm_faces = LGL_FACE_BOTH;
    s->env.cm_mode = LGL_CM_AMBIENT_AND_DIFFUSE;
    s->cull_mode = GL_BACK;
    s->matrix_mode = GL_MODELVIEW;

    bool ok = stack_init(&s->modelview, s->limits.max_modelview_depth) &&
              stack_init(&s->projection, s->limits.max_projection_depth);
    for (int u = 0; ok && u < LGL_MAX_TEXTURE_UNITS; u++)
        ok = stack_init(&s->texture[u], s->limits.max_texture_depth);
    if (!ok) {
        lgl_state_free(s);
        return false;
    }

    static const float white[4] = {1, 1, 1, 1};
    memcpy(s->color, white, sizeof white);
    s->normal[2] = 1.0f;
    s->secondary[3] = 1.0f;
    for (int u = 0; u < LGL_MAX_TEXTURE_UNITS; u++)
        s->texcoord[u][3] = 1.0f;

    lgl_client_array defaults = {.enabled = false, .size = 4, .type = GL_FLOAT, .stride = 0, .ptr = NULL};
    s->vertex_array = defaults;
    s->color_array = defaults;
    s->normal_array = defaults;
    s->normal_array.size = 3;
    s->secondary_array = defaults;
    s->secondary_array.size = 3;
    for (int u = 0; u < LGL_MAX_TEXTURE_UNITS; u++)
        s->texcoord_array[u] = defaults;
    s->error = GL_NO_ERROR;
    return true;
}

void lgl_state_free(lgl_state *s)
{
    free(s->modelview.m);
    free(s->projection.m);
    for (int u = 0; u < LGL_MAX_TEXTURE_UNITS; u++)
        free(s->texture[u].m);
    memset(s, 0, sizeof *s);
}

void lgl_state_error(lgl_state *s, GLenum error)
{
    if (s->error != GL_NO_ERROR)
        return;
    GLenum earlier = s->backend_error ? s->backend_error() : GL_NO_ERROR;
    s->error = earlier != GL_NO_ERROR ? earlier : error;
}
