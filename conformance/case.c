/* case.c: the GL defaults of a case, matrices, meshes, and the case's
 * state translated for the light core (lgl_env). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "conf.h"

static void set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

void cf_identity(float m[16])
{
    for (int i = 0; i < 16; i++)
        m[i] = (i % 5 == 0) ? 1.0f : 0.0f;
}

/* out = a x b, column-major; out may alias neither. */
void cf_mat_mul(float out[16], const float a[16], const float b[16])
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            double s = 0;
            for (int k = 0; k < 4; k++)
                s += (double)a[4 * k + r] * b[4 * c + k];
            out[4 * c + r] = (float)s;
        }
}

/* lighting.md "Defaults". */
void cf_state_defaults(cf_state *s)
{
    memset(s, 0, sizeof *s);
    for (int i = 0; i < CF_LIGHTS; i++)
        ls_light_defaults(&s->light[i], i);
    for (int f = 0; f < 2; f++)
        ls_material_defaults(&s->material[f]);
    set4(s->scene_ambient, 0.2f, 0.2f, 0.2f, 1);
    s->cm_face = GL_FRONT_AND_BACK;
    s->cm_mode = GL_AMBIENT_AND_DIFFUSE;
    cf_identity(s->light_mv);
    cf_identity(s->mv);
}

int cf_mesh_alloc(cf_mesh *m, size_t n, size_t ntri)
{
    memset(m, 0, sizeof *m);
    m->n = n;
    m->ntri = ntri;
    m->pos = calloc(4 * n + 1, sizeof(float));
    m->nrm = calloc(3 * n + 1, sizeof(float));
    m->col = calloc(4 * n + 1, sizeof(float));
    m->idx = calloc(3 * ntri + 1, sizeof(unsigned));
    if (!m->pos || !m->nrm || !m->col || !m->idx) {
        cf_mesh_free(m);
        return -1;
    }
    for (size_t i = 0; i < n; i++) {
        m->pos[4 * i + 3] = 1.0f;
        set4(m->col + 4 * i, 1, 1, 1, 1);
    }
    return 0;
}

void cf_mesh_free(cf_mesh *m)
{
    free(m->pos);
    free(m->nrm);
    free(m->col);
    free(m->idx);
    memset(m, 0, sizeof *m);
}

void cf_mesh_copy(cf_mesh *dst, const cf_mesh *src)
{
    cf_mesh_alloc(dst, src->n, src->ntri);
    memcpy(dst->pos, src->pos, 4 * src->n * sizeof(float));
    memcpy(dst->nrm, src->nrm, 3 * src->n * sizeof(float));
    memcpy(dst->col, src->col, 4 * src->n * sizeof(float));
    memcpy(dst->idx, src->idx, 3 * src->ntri * sizeof(unsigned));
}

static void copy4(double d[4], const float s[4])
{
    for (int i = 0; i < 4; i++)
        d[i] = s[i];
}

void cf_state_env(const cf_state *s, lgl_env *env)
{
    lgl_env_defaults(env);
    for (int i = 0; i < CF_LIGHTS; i++)
        ls_light_env(&s->light[i], s->light_mv, &env->light[i]);
    for (int f = 0; f < 2; f++)
        ls_material_env(&s->material[f], &env->material[f]);
    copy4(env->scene_ambient, s->scene_ambient);
    env->local_viewer = s->local_viewer;
    env->two_side = s->two_side;
    env->separate_specular = s->separate_specular;
    env->color_material = s->color_material;
    env->cm_faces = ls_cm_faces(s->cm_face);
    env->cm_mode = ls_cm_mode(s->cm_mode);
    env->normalize = s->normalize;
    env->rescale_normal = s->rescale;
    env->phong = s->phong;
    for (int i = 0; i < 16; i++)
        env->modelview[i] = s->mv[i];
}

const char *cf_enum_name(GLenum e)
{
    switch (e) {
    case GL_FRONT: return "GL_FRONT";
    case GL_BACK: return "GL_BACK";
    case GL_FRONT_AND_BACK: return "GL_FRONT_AND_BACK";
    case GL_EMISSION: return "GL_EMISSION";
    case GL_AMBIENT: return "GL_AMBIENT";
    case GL_DIFFUSE: return "GL_DIFFUSE";
    case GL_SPECULAR: return "GL_SPECULAR";
    case GL_AMBIENT_AND_DIFFUSE: return "GL_AMBIENT_AND_DIFFUSE";
    default: return "?";
    }
}

/* P(u, v) = pos + v (k (2u - 1) t1 + k t2) with t1 x t2 = n: bilinear, so
 * exact as a bicubic; du x dv = 2 v k^2 n, zero on the row v = 0. */
void cf_pole_patch(const float pos[4], const float n[3], float cp[48])
{
    double a[3] = {1, 0, 0};
    if (fabs(n[0]) > 0.9)
        a[0] = 0, a[1] = 1;
    double t1[3] = {a[1] * n[2] - a[2] * n[1], a[2] * n[0] - a[0] * n[2], a[0] * n[1] - a[1] * n[0]};
    double len = sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
    for (int k = 0; k < 3; k++)
        t1[k] /= len;
    double t2[3] = {n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]};
    const double k = 0.2;
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++)
            for (int c = 0; c < 3; c++) {
                double v = j / 3.0, u = i / 3.0;
                cp[12 * j + 3 * i + c] = (float)(pos[c] / pos[3] + v * (k * (2 * u - 1) * t1[c] + k * t2[c]));
            }
}
