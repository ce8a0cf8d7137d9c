/* The enables litgl owns or must know about. */
#include "state.h"

static bool *flag_for(lgl_state *s, GLenum cap)
{
    switch (cap) {
    case GL_LIGHTING: return &s->lighting;
    case GL_COLOR_MATERIAL: return &s->color_material;
    case GL_NORMALIZE: return &s->env.normalize;
    case GL_RESCALE_NORMAL: return &s->env.rescale_normal;
    case GL_CULL_FACE: return &s->cull_face;
    case GL_COLOR_SUM: return &s->color_sum;
    case 0x8620 /* GL_VERTEX_PROGRAM_ARB */: return &s->vertex_program;
    default:
        if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + LGL_MAX_LIGHTS)
            return &s->env.light[cap - GL_LIGHT0].enabled;
        return NULL;
    }
}

bool lgl_state_set_enable(lgl_state *s, GLenum cap, bool on)
{
    bool *f = flag_for(s, cap);
    if (!f)
        return false;
    bool was = *f;
    *f = on;
    /* Enabling colour material makes the current colour the material at once. */
    if (cap == GL_COLOR_MATERIAL && on && !was)
        lgl_state_apply_color_material(s, s->color);
    return true;
}

bool lgl_state_is_enabled(const lgl_state *s, GLenum cap, bool *enabled)
{
    bool *f = flag_for((lgl_state *)s, cap);
    if (!f)
        return false;
    *enabled = *f;
    return true;
}
