/* view.c: the demo's scenes in GL 1.x, tc_scene_render's pictures with
 * the demo's controls on the lighting state.
 *
 * The scenes' lights, projections and objects are scene.c's own pieces
 * (tc_scene_rig, tc_scene_projection, tc_scene_draw); the demo changes
 * the lights and materials between them.  tests/demo checks that the
 * default picture matches litgl-render's.
 */
#include "view.h"

#include <GL/gl.h>
#include <GL/litgl.h>

#include <math.h>
#include <string.h>

#define CHECKER_SIDE 64 /* texels */
#define CHECKER_CELL 8  /* texels per square */
#define PI 3.14159265358979323846 /* M_PI is not C11 */

/* Where the demo's changes aim, per scene: how far from the centre a
 * directional light is put when attenuation or spot needs a position,
 * and the cone. */
typedef struct aim {
    GLfloat reach;
    GLfloat spot_cutoff; /* degrees */
    GLfloat spot_exponent;
} aim;

static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
static const GLfloat glow[4] = {0.3f, 0.18f, 0.05f, 1.0f};

static const aim aims[3] = {
    [TC_SCENE_TEAPOTS] = {.reach = 14.0f, .spot_cutoff = 30.0f, .spot_exponent = 4.0f},
    /* The sphere is 11.3 degrees wide seen from its light. */
    [TC_SCENE_SPHERE] = {.reach = 5.0f, .spot_cutoff = 8.0f, .spot_exponent = 4.0f},
    [TC_SCENE_BUNNY] = {.reach = 3.0f, .spot_cutoff = 20.0f, .spot_exponent = 4.0f},
};

static const aim *aim_for(tc_scene_kind kind)
{
    return &aims[(unsigned)kind < 3 ? kind : TC_SCENE_TEAPOTS];
}

/* ---- texture ---------------------------------------------------------- */

void demo_view_init(demo_view *v)
{
    static GLubyte texels[CHECKER_SIDE * CHECKER_SIDE * 3];
    for (int y = 0; y < CHECKER_SIDE; y++)
        for (int x = 0; x < CHECKER_SIDE; x++) {
            bool light = ((x / CHECKER_CELL) + (y / CHECKER_CELL)) % 2 == 0;
            GLubyte *t = &texels[3 * (y * CHECKER_SIDE + x)];
            t[0] = light ? 255 : 60;
            t[1] = light ? 255 : 80;
            t[2] = light ? 255 : 120;
        }
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, CHECKER_SIDE, CHECKER_SIDE, 0, GL_RGB,
                 GL_UNSIGNED_BYTE, texels);
    glBindTexture(GL_TEXTURE_2D, 0);
    v->checker = tex;
}

void demo_view_free(demo_view *v)
{
    GLuint tex = v->checker;
    if (tex)
        glDeleteTextures(1, &tex);
    v->checker = 0;
}

/* Object-linear coordinates, six squares across half the model. */
static void texture_state(const demo_view *v, const tc_scene *s, bool on)
{
    if (!on) {
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
        return;
    }
    GLfloat f = 6.0f * CHECKER_CELL / CHECKER_SIDE / s->half_extent;
    const GLfloat s_plane[4] = {f, 0.0f, 0.0f, 0.0f};
    const GLfloat t_plane[4] = {0.0f, 0.7f * f, 0.7f * f, 0.0f};
    glBindTexture(GL_TEXTURE_2D, v->checker);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, t_plane);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_2D);
}

/* ---- lights ----------------------------------------------------------- */

/* Light i's position: turned about the vertical axis through the centre
 * (light 0 only), then, if attenuation or spot needs one, a directional
 * light becomes a point at the rig's reach in the same direction. */
static void light_position(const tc_rig *r, const aim *a, int i, const demo_state *st,
                           GLfloat out[4])
{
    const GLfloat *p = r->light[i].position;
    double rel[3];
    for (int k = 0; k < 3; k++)
        rel[k] = p[3] == 0.0f ? p[k] : p[k] - r->center[k];
    if (i == 0 && st->orbit != 0.0) {
        double ang = st->orbit * PI / 180.0, c = cos(ang), s = sin(ang);
        double x = rel[0] * c + rel[2] * s, z = -rel[0] * s + rel[2] * c;
        rel[0] = x;
        rel[2] = z;
    }
    if (p[3] != 0.0f) {
        for (int k = 0; k < 3; k++)
            out[k] = (GLfloat)(rel[k] + r->center[k]);
        out[3] = p[3];
        if (i != 0 || st->orbit == 0.0)
            memcpy(out, p, 4 * sizeof *out); /* the scene's own numbers, exactly */
        return;
    }
    if (!(st->attenuation || st->spot)) {
        for (int k = 0; k < 3; k++)
            out[k] = (GLfloat)rel[k];
        out[3] = 0.0f;
        return;
    }
    double len = sqrt(rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2]);
    for (int k = 0; k < 3; k++)
        out[k] = (GLfloat)(r->center[k] + rel[k] / len * a->reach);
    out[3] = 1.0f;
}

static double distance_to_center(const tc_rig *r, const GLfloat pos[4])
{
    double d2 = 0.0;
    for (int k = 0; k < 3; k++) {
        double d = pos[k] - r->center[k];
        d2 += d * d;
    }
    return sqrt(d2);
}

/* Attenuation 1 at the scene's centre, rising to 1/0.2 at the light and
 * falling off with the square of the distance beyond. */
static void light_attenuation(GLenum light, const tc_rig *r, const GLfloat pos[4], bool on)
{
    GLfloat k0 = 1.0f, k1 = 0.0f, k2 = 0.0f;
    if (on && pos[3] != 0.0f) {
        double d = distance_to_center(r, pos);
        k0 = 0.2f;
        k2 = (GLfloat)(0.8 / (d * d));
    }
    glLightf(light, GL_CONSTANT_ATTENUATION, k0);
    glLightf(light, GL_LINEAR_ATTENUATION, k1);
    glLightf(light, GL_QUADRATIC_ATTENUATION, k2);
}

static void light_spot(GLenum light, const tc_rig *r, const aim *a, const GLfloat pos[4],
                       bool on)
{
    GLfloat dir[3] = {0.0f, 0.0f, -1.0f};
    GLfloat cutoff = 180.0f, exponent = 0.0f;
    if (on && pos[3] != 0.0f) {
        double d = distance_to_center(r, pos);
        for (int k = 0; k < 3; k++)
            dir[k] = (GLfloat)((r->center[k] - pos[k]) / d);
        cutoff = a->spot_cutoff;
        exponent = a->spot_exponent;
    }
    glLightfv(light, GL_SPOT_DIRECTION, dir);
    glLightf(light, GL_SPOT_CUTOFF, cutoff);
    glLightf(light, GL_SPOT_EXPONENT, exponent);
}

/* With the modelview at identity, so every position is in eye space. */
static void lights(const tc_rig *r, const aim *a, const demo_state *st)
{
    for (int i = 0; i < 8; i++)
        glDisable((GLenum)(GL_LIGHT0 + i));
    for (int i = 0; i < r->count; i++) {
        const tc_rig_light *l = &r->light[i];
        GLenum light = (GLenum)(GL_LIGHT0 + i);
        GLfloat pos[4];
        light_position(r, a, i, st, pos);
        glLightfv(light, GL_AMBIENT, st->ambient ? l->ambient : black);
        glLightfv(light, GL_DIFFUSE, st->diffuse ? l->diffuse : black);
        glLightfv(light, GL_SPECULAR, st->specular ? l->specular : black);
        glLightfv(light, GL_POSITION, pos);
        light_attenuation(light, r, pos, st->attenuation);
        light_spot(light, r, a, pos, st->spot);
        glEnable(light);
    }
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, st->ambient ? r->model_ambient : black);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, st->local_viewer ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, st->two_side ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                  st->separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
}

/* ---- materials -------------------------------------------------------- */

static GLfloat shininess(const demo_state *st, float base)
{
    double v = base * demo_shininess_scale(st);
    return (GLfloat)(v < 128.0 ? v : 128.0);
}

/* tc_scene_draw's material hook: the scene's front material with the
 * demo's shininess scale. */
static void front_material(void *user, const float ambient[4], const float diffuse[4],
                           const float specular[4], float shin)
{
    const demo_state *st = user;
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess(st, shin));
}

/* What the back faces show under two-sided lighting: a bluish grey, so
 * the inside of a cut-open model reads at a glance.  One-sided lighting
 * never uses it. */
static void back_material(const demo_state *st)
{
    static const GLfloat ambient[4] = {0.1f, 0.12f, 0.2f, 1.0f};
    static const GLfloat diffuse[4] = {0.35f, 0.42f, 0.7f, 1.0f};
    static const GLfloat specular[4] = {0.3f, 0.3f, 0.3f, 1.0f};
    glMaterialfv(GL_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_BACK, GL_SHININESS, shininess(st, 20.0f));
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, st->emission ? glow : black);
}

/* ---- the frame -------------------------------------------------------- */

/* Keep the half of the scene behind its centre (eye space). */
static void cut_state(const tc_rig *r, bool on)
{
    if (!on) {
        glDisable(GL_CLIP_PLANE0);
        return;
    }
    const GLdouble plane[4] = {0.0, 0.0, -1.0, r->center[2]};
    glClipPlane(GL_CLIP_PLANE0, plane); /* modelview is identity */
    glEnable(GL_CLIP_PLANE0);
}

unsigned int demo_view_set_mode(demo_mode mode)
{
    static const GLint precision[] = {LITGL_FAST, LITGL_FLOAT, LITGL_DOUBLE};
    while (glGetError() != GL_NO_ERROR) {
    }
    litglParameteri(LITGL_BYPASS, mode == DEMO_MESA ? GL_TRUE : GL_FALSE);
    if (mode != DEMO_MESA)
        litglParameteri(LITGL_PRECISION, precision[mode]);
    return glGetError();
}

long long demo_view_render(const demo_view *v, const tc_scene *s, const demo_state *st,
                           int width, int height)
{
    const tc_rig *r = tc_scene_rig(s->kind);
    tc_scene_base_state(width, height);
    lights(r, aim_for(s->kind), st);
    back_material(st);
    texture_state(v, s, st->texture);
    cut_state(r, st->cut);
    tc_scene_projection(s->kind, width, height);
    litglParameteri(LITGL_SHADING, st->adaptive ? LITGL_ADAPTIVE : LITGL_VERTEX);
    litglParameterf(LITGL_TOLERANCE, (GLfloat)st->tolerance);
    litglParameteri(LITGL_SHOW_REFINEMENT, st->wireframe ? GL_TRUE : GL_FALSE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* demo_state is read only; the hook's user pointer is not const. */
    return tc_scene_draw(s, front_material, (void *)st);
}
