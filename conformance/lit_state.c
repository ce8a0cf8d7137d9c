/* lit_state.c: see lit_state.h. */
#include "lit_state.h"

#include <string.h>

static void set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

void ls_light_defaults(ls_light *l, int index)
{
    memset(l, 0, sizeof *l);
    float v = index == 0 ? 1.0f : 0.0f;
    set4(l->ambient, 0, 0, 0, 1);
    set4(l->diffuse, v, v, v, 1);
    set4(l->specular, v, v, v, 1);
    set4(l->position, 0, 0, 1, 0);
    l->spot_direction[2] = -1;
    l->spot_cutoff = 180;
    l->attenuation[0] = 1;
}

void ls_material_defaults(ls_material *m)
{
    memset(m, 0, sizeof *m);
    set4(m->emission, 0, 0, 0, 1);
    set4(m->ambient, 0.2f, 0.2f, 0.2f, 1);
    set4(m->diffuse, 0.8f, 0.8f, 0.8f, 1);
    set4(m->specular, 0, 0, 0, 1);
}

/* Bitwise: -0 and NaN parameters are issued as given. */
static bool differs(const float *v, const float *dflt, int n)
{
    return !dflt || memcmp(v, dflt, (size_t)n * sizeof(float)) != 0;
}

static void lightv(GLenum id, GLenum pname, const float *v, const float *dflt, int n)
{
    if (differs(v, dflt, n))
        glLightfv(id, pname, v);
}

static void lightf(GLenum id, GLenum pname, const float *v, const float *dflt)
{
    if (differs(v, dflt, 1))
        glLightf(id, pname, *v);
}

void ls_apply_light(int index, const ls_light *l, const ls_light *dflt)
{
    GLenum id = GL_LIGHT0 + (GLenum)index;
    if (dflt && !l->on) {
        glDisable(id);
        return;
    }
    const ls_light *d = dflt;
    lightv(id, GL_AMBIENT, l->ambient, d ? d->ambient : NULL, 4);
    lightv(id, GL_DIFFUSE, l->diffuse, d ? d->diffuse : NULL, 4);
    lightv(id, GL_SPECULAR, l->specular, d ? d->specular : NULL, 4);
    lightv(id, GL_POSITION, l->position, d ? d->position : NULL, 4);
    lightv(id, GL_SPOT_DIRECTION, l->spot_direction, d ? d->spot_direction : NULL, 3);
    lightf(id, GL_SPOT_EXPONENT, &l->spot_exponent, d ? &d->spot_exponent : NULL);
    lightf(id, GL_SPOT_CUTOFF, &l->spot_cutoff, d ? &d->spot_cutoff : NULL);
    lightf(id, GL_CONSTANT_ATTENUATION, &l->attenuation[0], d ? &d->attenuation[0] : NULL);
    lightf(id, GL_LINEAR_ATTENUATION, &l->attenuation[1], d ? &d->attenuation[1] : NULL);
    lightf(id, GL_QUADRATIC_ATTENUATION, &l->attenuation[2], d ? &d->attenuation[2] : NULL);
    if (l->on)
        glEnable(id);
    else
        glDisable(id);
}

void ls_apply_material(GLenum face, const ls_material *m, const ls_material *dflt)
{
    const ls_material *d = dflt;
    if (differs(m->emission, d ? d->emission : NULL, 4))
        glMaterialfv(face, GL_EMISSION, m->emission);
    if (differs(m->ambient, d ? d->ambient : NULL, 4))
        glMaterialfv(face, GL_AMBIENT, m->ambient);
    if (differs(m->diffuse, d ? d->diffuse : NULL, 4))
        glMaterialfv(face, GL_DIFFUSE, m->diffuse);
    if (differs(m->specular, d ? d->specular : NULL, 4))
        glMaterialfv(face, GL_SPECULAR, m->specular);
    if (!d || m->shininess != d->shininess)
        glMaterialf(face, GL_SHININESS, m->shininess);
}

static void copy4(double d[4], const float s[4])
{
    for (int i = 0; i < 4; i++)
        d[i] = s[i];
}

void ls_light_env(const ls_light *l, const float *mv, lgl_light_params *e)
{
    e->enabled = l->on;
    copy4(e->ambient, l->ambient);
    copy4(e->diffuse, l->diffuse);
    copy4(e->specular, l->specular);
    for (int r = 0; r < 4; r++) {
        e->position[r] = mv ? 0 : l->position[r];
        for (int k = 0; mv && k < 4; k++)
            e->position[r] += (double)mv[4 * k + r] * l->position[k];
    }
    for (int r = 0; r < 3; r++) {
        e->spot_direction[r] = mv ? 0 : l->spot_direction[r];
        for (int k = 0; mv && k < 3; k++)
            e->spot_direction[r] += (double)mv[4 * k + r] * l->spot_direction[k];
        e->attenuation[r] = l->attenuation[r];
    }
    e->spot_exponent = l->spot_exponent;
    e->spot_cutoff = l->spot_cutoff;
}

void ls_material_env(const ls_material *m, lgl_material_params *e)
{
    copy4(e->emission, m->emission);
    copy4(e->ambient, m->ambient);
    copy4(e->diffuse, m->diffuse);
    copy4(e->specular, m->specular);
    e->shininess = m->shininess;
}

enum lgl_cm_mode ls_cm_mode(GLenum mode)
{
    switch (mode) {
    case GL_EMISSION: return LGL_CM_EMISSION;
    case GL_AMBIENT: return LGL_CM_AMBIENT;
    case GL_DIFFUSE: return LGL_CM_DIFFUSE;
    case GL_SPECULAR: return LGL_CM_SPECULAR;
    default: return LGL_CM_AMBIENT_AND_DIFFUSE;
    }
}

int ls_cm_faces(GLenum face)
{
    return face == GL_FRONT ? LGL_FACE_FRONT : face == GL_BACK ? LGL_FACE_BACK : LGL_FACE_BOTH;
}
