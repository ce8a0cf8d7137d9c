/* glLight, glLightModel, glMaterial, glColorMaterial and their queries:
 * validation (lighting.md, "Validation") and application to the lgl_env. */
#include <math.h>
#include <string.h>

#include "state.h"

static void copy4(double dst[4], const double src[4]) { memcpy(dst, src, 4 * sizeof(double)); }

/* Points transform by the whole modelview; directions by its upper 3x3. */
static void transform_point(double out[4], const double m[16], const double p[4])
{
    for (int r = 0; r < 4; r++)
        out[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r] * p[3];
}

static void transform_direction(double out[3], const double m[16], const double d[3])
{
    for (int r = 0; r < 3; r++)
        out[r] = m[r] * d[0] + m[4 + r] * d[1] + m[8 + r] * d[2];
}

int lgl_light_pname_size(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION:
        return 4;
    case GL_SPOT_DIRECTION:
        return 3;
    case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF: case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION:
        return 1;
    case GL_LIGHT_MODEL_AMBIENT:
        return 4;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: case GL_LIGHT_MODEL_TWO_SIDE: case GL_LIGHT_MODEL_COLOR_CONTROL:
        return 1;
    default:
        return 0;
    }
}

int lgl_material_pname_size(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION: case GL_AMBIENT_AND_DIFFUSE:
        return 4;
    case GL_SHININESS:
        return 1;
    case GL_COLOR_INDEXES:
        return 3;
    default:
        return 0;
    }
}

/* "outside [lo,hi]" as Mesa writes it (v < lo || v > hi): NaN is not
 * outside, so Mesa accepts it, and so does litgl (README, leniency). */
static bool within(double v, double lo, double hi) { return !(v < lo || v > hi); }

static lgl_light_params *light_for(lgl_state *s, GLenum light)
{
    if (light < GL_LIGHT0 || light >= GL_LIGHT0 + LGL_MAX_LIGHTS)
        return NULL;
    return &s->env.light[light - GL_LIGHT0];
}

GLenum lgl_state_light(lgl_state *s, GLenum light, GLenum pname, const double *p)
{
    lgl_light_params *l = light_for(s, light);
    if (!l)
        return GL_INVALID_ENUM;
    int n = lgl_light_pname_size(pname);
    if (n == 0 || pname == GL_LIGHT_MODEL_AMBIENT || pname == GL_LIGHT_MODEL_LOCAL_VIEWER ||
        pname == GL_LIGHT_MODEL_TWO_SIDE || pname == GL_LIGHT_MODEL_COLOR_CONTROL)
        return GL_INVALID_ENUM;
    const double *mv = lgl_state_modelview(s);
    switch (pname) {
    case GL_AMBIENT: copy4(l->ambient, p); break;
    case GL_DIFFUSE: copy4(l->diffuse, p); break;
    case GL_SPECULAR: copy4(l->specular, p); break;
    case GL_POSITION: transform_point(l->position, mv, p); break;
    case GL_SPOT_DIRECTION: transform_direction(l->spot_direction, mv, p); break;
    case GL_SPOT_EXPONENT:
        if (!within(p[0], 0.0, 128.0))
            return GL_INVALID_VALUE;
        l->spot_exponent = p[0];
        break;
    case GL_SPOT_CUTOFF:
        if (!within(p[0], 0.0, 90.0) && p[0] != 180.0)
            return GL_INVALID_VALUE;
        l->spot_cutoff = p[0];
        break;
    case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION:
        if (p[0] < 0.0)
            return GL_INVALID_VALUE;
        l->attenuation[pname - GL_CONSTANT_ATTENUATION] = p[0];
        break;
    }
    return GL_NO_ERROR;
}

GLenum lgl_state_light_model(lgl_state *s, GLenum pname, const double *p)
{
    switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
        copy4(s->env.scene_ambient, p);
        break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
        s->env.local_viewer = p[0] != 0.0;
        break;
    case GL_LIGHT_MODEL_TWO_SIDE:
        s->env.two_side = p[0] != 0.0;
        break;
    case GL_LIGHT_MODEL_COLOR_CONTROL:
        if (p[0] == (double)GL_SINGLE_COLOR)
            s->env.separate_specular = false;
        else if (p[0] == (double)GL_SEPARATE_SPECULAR_COLOR)
            s->env.separate_specular = true;
        else
            return GL_INVALID_ENUM;
        break;
    default:
        return GL_INVALID_ENUM;
    }
    return GL_NO_ERROR;
}

static int face_mask(GLenum face)
{
    switch (face) {
    case GL_FRONT: return LGL_FACE_FRONT;
    case GL_BACK: return LGL_FACE_BACK;
    case GL_FRONT_AND_BACK: return LGL_FACE_BOTH;
    default: return 0;
    }
}

/* Which material parameters (bit per lgl_cm_mode-like slot) colour material
 * currently owns for the given face. */
enum { MAT_EMISSION = 1, MAT_AMBIENT = 2, MAT_DIFFUSE = 4, MAT_SPECULAR = 8 };

static unsigned cm_params(GLenum mode)
{
    switch (mode) {
    case GL_EMISSION: return MAT_EMISSION;
    case GL_AMBIENT: return MAT_AMBIENT;
    case GL_DIFFUSE: return MAT_DIFFUSE;
    case GL_SPECULAR: return MAT_SPECULAR;
    case GL_AMBIENT_AND_DIFFUSE: return MAT_AMBIENT | MAT_DIFFUSE;
    default: return 0;
    }
}

static unsigned material_params(GLenum pname)
{
    return pname == GL_SHININESS || pname == GL_COLOR_INDEXES ? 0 : cm_params(pname);
}

static void set_material(lgl_material_params *m, unsigned params, const double v[4])
{
    if (params & MAT_EMISSION) copy4(m->emission, v);
    if (params & MAT_AMBIENT) copy4(m->ambient, v);
    if (params & MAT_DIFFUSE) copy4(m->diffuse, v);
    if (params & MAT_SPECULAR) copy4(m->specular, v);
}

GLenum lgl_state_material(lgl_state *s, GLenum face, GLenum pname, const double *p)
{
    int faces = face_mask(face);
    int n = lgl_material_pname_size(pname);
    if (!faces || n == 0)
        return GL_INVALID_ENUM;
    if (pname == GL_SHININESS && !within(p[0], 0.0, 128.0))
        return GL_INVALID_VALUE;
    if (pname == GL_COLOR_INDEXES) {
        /* colour-index lighting: no effect in RGBA, but kept and answered
         * as Mesa 22.3.6 does (fuzz seed 9) */
        for (int f = 0; f < 2; f++)
            if (faces & (1 << f))
                memcpy(s->color_indexes[f], p, sizeof s->color_indexes[f]);
        return GL_NO_ERROR;
    }
    unsigned params = material_params(pname);
    /* As Mesa does: while colour material is on, the parameters it tracks
     * belong to the current colour and glMaterial leaves them alone. */
    unsigned owned = s->color_material ? cm_params(s->cm_mode) : 0;
    int owned_faces = s->color_material ? face_mask(s->cm_face) : 0;
    for (int f = 0; f < 2; f++) {
        if (!(faces & (1 << f)))
            continue;
        lgl_material_params *m = &s->env.material[f];
        if (pname == GL_SHININESS) {
            m->shininess = p[0];
            continue;
        }
        unsigned apply = params;
        if (owned_faces & (1 << f))
            apply &= ~owned;
        set_material(m, apply, p);
    }
    return GL_NO_ERROR;
}

static enum lgl_cm_mode cm_mode_of(GLenum mode)
{
    switch (mode) {
    case GL_EMISSION: return LGL_CM_EMISSION;
    case GL_AMBIENT: return LGL_CM_AMBIENT;
    case GL_DIFFUSE: return LGL_CM_DIFFUSE;
    case GL_SPECULAR: return LGL_CM_SPECULAR;
    default: return LGL_CM_AMBIENT_AND_DIFFUSE;
    }
}

void lgl_state_apply_color_material(lgl_state *s, const float color[4])
{
    double v[4] = {color[0], color[1], color[2], color[3]};
    unsigned params = cm_params(s->cm_mode);
    int faces = face_mask(s->cm_face);
    for (int f = 0; f < 2; f++)
        if (faces & (1 << f))
            set_material(&s->env.material[f], params, v);
}

GLenum lgl_state_color_material(lgl_state *s, GLenum face, GLenum mode)
{
    if (!face_mask(face) || !cm_params(mode))
        return GL_INVALID_ENUM;
    s->cm_face = face;
    s->cm_mode = mode;
    s->env.cm_faces = face_mask(face);
    s->env.cm_mode = cm_mode_of(mode);
    if (s->color_material)
        lgl_state_apply_color_material(s, s->color);
    return GL_NO_ERROR;
}

GLenum lgl_state_get_light(const lgl_state *s, GLenum light, GLenum pname, double *out, int *n)
{
    if (light < GL_LIGHT0 || light >= GL_LIGHT0 + LGL_MAX_LIGHTS)
        return GL_INVALID_ENUM;
    const lgl_light_params *l = &s->env.light[light - GL_LIGHT0];
    switch (pname) {
    case GL_AMBIENT: copy4(out, l->ambient); *n = 4; break;
    case GL_DIFFUSE: copy4(out, l->diffuse); *n = 4; break;
    case GL_SPECULAR: copy4(out, l->specular); *n = 4; break;
    case GL_POSITION: copy4(out, l->position); *n = 4; break;
    case GL_SPOT_DIRECTION: memcpy(out, l->spot_direction, 3 * sizeof(double)); *n = 3; break;
    case GL_SPOT_EXPONENT: out[0] = l->spot_exponent; *n = 1; break;
    case GL_SPOT_CUTOFF: out[0] = l->spot_cutoff; *n = 1; break;
    case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION:
        out[0] = l->attenuation[pname - GL_CONSTANT_ATTENUATION];
        *n = 1;
        break;
    default:
        return GL_INVALID_ENUM;
    }
    return GL_NO_ERROR;
}

GLenum lgl_state_get_material(const lgl_state *s, GLenum face, GLenum pname, double *out, int *n)
{
    if (face != GL_FRONT && face != GL_BACK)
        return GL_INVALID_ENUM;
    const lgl_material_params *m = &s->env.material[face == GL_BACK];
    switch (pname) {
    case GL_AMBIENT: copy4(out, m->ambient); *n = 4; break;
    case GL_DIFFUSE: copy4(out, m->diffuse); *n = 4; break;
    case GL_SPECULAR: copy4(out, m->specular); *n = 4; break;
    case GL_EMISSION: copy4(out, m->emission); *n = 4; break;
    case GL_SHININESS: out[0] = m->shininess; *n = 1; break;
    case GL_COLOR_INDEXES: memcpy(out, s->color_indexes[face == GL_BACK], 3 * sizeof *out); *n = 3; break;
    default:
        return GL_INVALID_ENUM;
    }
    return GL_NO_ERROR;
}

GLenum lgl_state_material_check(GLenum face, GLenum pname, const double *p)
{
    int n = lgl_material_pname_size(pname);
    if (!face_mask(face) || n == 0)
        return GL_INVALID_ENUM;
    if (pname == GL_SHININESS && !within(p[0], 0.0, 128.0))
        return GL_INVALID_VALUE;
    return GL_NO_ERROR;
}
