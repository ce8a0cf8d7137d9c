/* scene.c: the teapots, sphere and bunny scenes in GL 1.x. */
#include "scene.h"

#include <GL/gl.h>
#include <string.h>

#include "teapot.h"

static const char *const kind_names[] = {"teapots", "sphere", "bunny"};

int tc_scene_parse_kind(const char *name, tc_scene_kind *out)
{
    for (int k = 0; k < 3; k++)
        if (name && strcmp(name, kind_names[k]) == 0) {
            *out = (tc_scene_kind)k;
            return 0;
        }
    return -1;
}

const char *tc_scene_kind_name(tc_scene_kind kind)
{
    return (unsigned)kind < 3 ? kind_names[kind] : "?";
}

int tc_scene_default_tess(tc_scene_kind kind)
{
    switch (kind) {
    case TC_SCENE_TEAPOTS: return 14;
    case TC_SCENE_SPHERE: return 32;
    default: return 0;
    }
}

/* ---- loading ---------------------------------------------------------- */

static int data_file(char *path, size_t len, const tc_scene_options *opt,
                     const char *name, tc_err *err)
{
    return tc_path_join(path, len, tc_data_dir(opt->data_dir), name, err);
}

static void measure(tc_scene *s)
{
    float lo[3], hi[3];
    tc_mesh_bounds(&s->mesh, lo, hi);
    s->half_extent = 0.0f;
    for (int k = 0; k < 3; k++) {
        s->center[k] = 0.5f * (lo[k] + hi[k]);
        float half = 0.5f * (hi[k] - lo[k]);
        s->half_extent = half > s->half_extent ? half : s->half_extent;
    }
    if (!(s->half_extent > 0.0f))
        s->half_extent = 1.0f;
}

int tc_scene_load(tc_scene *s, const tc_scene_options *opt, tc_err *err)
{
    memset(s, 0, sizeof *s);
    s->kind = opt->kind;
    s->immediate = opt->immediate;
    s->tess = opt->tess > 0 ? opt->tess : tc_scene_default_tess(opt->kind);
    char path[4096];
    int rc = 0;
    switch (opt->kind) {
    case TC_SCENE_TEAPOTS:
        rc = data_file(path, sizeof path, opt, "teapot.bpt", err) ||
             tc_teapot_load(path, s->tess, &s->mesh, err) ||
             data_file(path, sizeof path, opt, "redbook-materials.csv", err) ||
             tc_materials_load(path, &s->materials, err);
        if (!rc && s->materials.count != 24)
            rc = tc_fail(err, "%s: %zu materials, the teapots scene needs 24",
                         path, s->materials.count);
        break;
    case TC_SCENE_SPHERE:
        rc = tc_mesh_sphere(2 * s->tess, s->tess, 1.0f, &s->mesh, err);
        break;
    case TC_SCENE_BUNNY:
        rc = data_file(path, sizeof path, opt, "bunny.ply", err) ||
             tc_mesh_load_ply(path, &s->mesh, err);
        break;
    default:
        rc = tc_fail(err, "unknown scene %d", (int)opt->kind);
    }
    if (rc) {
        tc_scene_free(s);
        return -1;
    }
    measure(s);
    return 0;
}

void tc_scene_free(tc_scene *s)
{
    if (!s)
        return;
    tc_mesh_free(&s->mesh);
    tc_materials_free(&s->materials);
}

/* ---- drawing ---------------------------------------------------------- */

void tc_mesh_draw(const tc_mesh *m, bool immediate)
{
    size_t n = 3 * m->triangle_count;
    if (immediate) {
        glBegin(GL_TRIANGLES);
        for (size_t i = 0; i < n; i++) {
            unsigned int v = m->indices[i];
            glNormal3fv(&m->normals[3 * v]);
            glVertex3fv(&m->positions[3 * v]);
        }
        glEnd();
        return;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, m->positions);
    glNormalPointer(GL_FLOAT, 0, m->normals);
    glDrawElements(GL_TRIANGLES, (GLsizei)n, GL_UNSIGNED_INT, m->indices);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

/* ---- the rigs: lights and light model, eye coordinates --------------- */

static const tc_rig rigs[3] = {
    /* teapots.c's light: white, directional, from above and in front. */
    [TC_SCENE_TEAPOTS] = {
        .count = 1,
        .light = {{.ambient = {0.0f, 0.0f, 0.0f, 1.0f},
                   .diffuse = {1.0f, 1.0f, 1.0f, 1.0f},
                   .specular = {1.0f, 1.0f, 1.0f, 1.0f},
                   .position = {0.0f, 3.0f, 3.0f, 0.0f}}},
        .model_ambient = {0.2f, 0.2f, 0.2f, 1.0f},
        .center = {8.0f, 9.5f, 0.0f}, /* the middle of the 4 x 6 grid */
    },
    /* A white positional light above, right and in front of the sphere;
     * local viewer on, so the highlight follows the light's true
     * direction. */
    [TC_SCENE_SPHERE] = {
        .count = 1,
        .light = {{.ambient = {0.05f, 0.05f, 0.05f, 1.0f},
                   .diffuse = {1.0f, 1.0f, 1.0f, 1.0f},
                   .specular = {1.0f, 1.0f, 1.0f, 1.0f},
                   .position = {2.0f, 2.5f, 1.0f, 1.0f}}},
        .model_ambient = {0.2f, 0.2f, 0.2f, 1.0f},
        .local_viewer = true,
        .center = {0.0f, 0.0f, -3.0f},
    },
    /* A warm directional key light with specular from the upper right
     * front, and a dim bluish positional fill from the lower left,
     * diffuse only. */
    [TC_SCENE_BUNNY] = {
        .count = 2,
        .light = {{.ambient = {0.0f, 0.0f, 0.0f, 1.0f},
                   .diffuse = {0.9f, 0.88f, 0.82f, 1.0f},
                   .specular = {0.6f, 0.6f, 0.6f, 1.0f},
                   .position = {1.0f, 1.0f, 1.5f, 0.0f}},
                  {.ambient = {0.0f, 0.0f, 0.0f, 1.0f},
                   .diffuse = {0.25f, 0.3f, 0.45f, 1.0f},
                   .specular = {0.0f, 0.0f, 0.0f, 1.0f},
                   .position = {-3.0f, -1.5f, 2.0f, 1.0f}}},
        .model_ambient = {0.2f, 0.2f, 0.2f, 1.0f},
        .center = {0.0f, 0.0f, 0.0f},
    },
};

const tc_rig *tc_scene_rig(tc_scene_kind kind)
{
    return &rigs[(unsigned)kind < 3 ? kind : TC_SCENE_TEAPOTS];
}

void tc_scene_base_state(int width, int height)
{
    for (int i = 0; i < 8; i++)
        glDisable((GLenum)(GL_LIGHT0 + i));
    glDisable(GL_COLOR_MATERIAL);
    glFrontFace(GL_CCW);
    glViewport(0, 0, width, height);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void tc_scene_rig_apply(const tc_rig *r)
{
    static const GLfloat down[3] = {0.0f, 0.0f, -1.0f};
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    for (int i = 0; i < 8; i++)
        glDisable((GLenum)(GL_LIGHT0 + i));
    for (int i = 0; i < r->count; i++) {
        const tc_rig_light *l = &r->light[i];
        GLenum light = (GLenum)(GL_LIGHT0 + i);
        glLightfv(light, GL_AMBIENT, l->ambient);
        glLightfv(light, GL_DIFFUSE, l->diffuse);
        glLightfv(light, GL_SPECULAR, l->specular);
        glLightfv(light, GL_POSITION, l->position);
        glLightf(light, GL_CONSTANT_ATTENUATION, 1.0f);
        glLightf(light, GL_LINEAR_ATTENUATION, 0.0f);
        glLightf(light, GL_QUADRATIC_ATTENUATION, 0.0f);
        glLightfv(light, GL_SPOT_DIRECTION, down);
        glLightf(light, GL_SPOT_CUTOFF, 180.0f);
        glLightf(light, GL_SPOT_EXPONENT, 0.0f);
        glEnable(light);
    }
    glPopMatrix();
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, r->model_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, r->local_viewer ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
}

/* ---- projections ------------------------------------------------------ */

/* teapots.c's reshape(): the 16-unit-wide grid, aspect kept. */
static void teapots_projection(int w, int h)
{
    if (w <= h)
        glOrtho(0.0, 16.0, 0.0, 16.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(0.0, 16.0 * (GLfloat)w / (GLfloat)h, 0.0, 16.0, -10.0, 10.0);
}

/* The sphere's angular radius from 3 units is asin(1/3), whose tangent
 * is 0.354: a frustum filling about 85% of the smaller side with it. */
static void sphere_projection(int w, int h)
{
    double half_near = 0.354 / 0.85, aspect = (double)w / (double)h;
    double x = aspect >= 1.0 ? half_near * aspect : half_near;
    double y = aspect >= 1.0 ? half_near : half_near / aspect;
    glFrustum(-x, x, -y, y, 1.0, 10.0);
}

/* The bunny is mapped into the cube [-1, 1]^3; a 5% margin. */
static void bunny_projection(int w, int h)
{
    double aspect = (double)w / (double)h, m = 1.05;
    if (aspect >= 1.0)
        glOrtho(-m * aspect, m * aspect, -m, m, -10.0, 10.0);
    else
        glOrtho(-m, m, -m / aspect, m / aspect, -10.0, 10.0);
}

void tc_scene_projection(tc_scene_kind kind, int width, int height)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    switch (kind) {
    case TC_SCENE_SPHERE: sphere_projection(width, height); break;
    case TC_SCENE_BUNNY: bunny_projection(width, height); break;
    default: teapots_projection(width, height); break;
    }
    glMatrixMode(GL_MODELVIEW);
}

/* ---- the objects ------------------------------------------------------ */

static void front_material(void *user, const float ambient[4], const float diffuse[4],
                           const float specular[4], float shininess)
{
    (void)user;
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

/* teapots.c's display() with renderTeapot().  glFrontFace(GL_CW) is not
 * copied: teapots.c needs it for the winding of glutSolidTeapot's
 * evaluator mesh, while this mesh is wound counter-clockwise seen from
 * outside, GL's default.  (With culling and two-sided lighting off it
 * would not change a pixel either way.) */
static long long draw_teapots(const tc_scene *s, tc_material_fn material, void *user)
{
    static const GLfloat column_x[4] = {2.0f, 6.0f, 10.0f, 14.0f};
    static const GLfloat row_y[6] = {17.0f, 14.0f, 11.0f, 8.0f, 5.0f, 2.0f};
    long long vertices = 0;
    for (size_t i = 0; i < 24 && i < s->materials.count; i++) {
        const tc_material *m = &s->materials.items[i];
        glPushMatrix();
        glTranslatef(column_x[i / 6], row_y[i % 6], 0.0f);
        material(user, m->ambient, m->diffuse, m->specular, m->shininess);
        /* glutSolidTeapot(1.0): Z-up data to Y-up, half size, centred. */
        glPushMatrix();
        glRotatef(270.0f, 1.0f, 0.0f, 0.0f);
        glScalef(0.5f, 0.5f, 0.5f);
        glTranslatef(0.0f, 0.0f, -1.5f);
        tc_mesh_draw(&s->mesh, s->immediate);
        glPopMatrix();
        glPopMatrix();
        vertices += 3 * (long long)s->mesh.triangle_count;
    }
    return vertices;
}

/* A red plastic sphere 3 units in front of the eye. */
static long long draw_sphere(const tc_scene *s, tc_material_fn material, void *user)
{
    static const GLfloat ambient[] = {0.25f, 0.06f, 0.05f, 1.0f};
    static const GLfloat diffuse[] = {0.8f, 0.18f, 0.12f, 1.0f};
    static const GLfloat specular[] = {0.7f, 0.7f, 0.7f, 1.0f};
    material(user, ambient, diffuse, specular, 40.0f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    tc_mesh_draw(&s->mesh, s->immediate);
    return 3 * (long long)s->mesh.triangle_count;
}

/* The bunny seen from +z (its side), scaled to fill the view. */
static long long draw_bunny(const tc_scene *s, tc_material_fn material, void *user)
{
    static const GLfloat ambient[] = {0.2f, 0.18f, 0.15f, 1.0f};
    static const GLfloat diffuse[] = {0.8f, 0.72f, 0.6f, 1.0f};
    static const GLfloat specular[] = {0.35f, 0.35f, 0.35f, 1.0f};
    material(user, ambient, diffuse, specular, 24.0f);
    float k = 1.0f / s->half_extent;
    glScalef(k, k, k); /* GL_NORMALIZE undoes this for the normals */
    glTranslatef(-s->center[0], -s->center[1], -s->center[2]);
    tc_mesh_draw(&s->mesh, s->immediate);
    return 3 * (long long)s->mesh.triangle_count;
}

long long tc_scene_draw(const tc_scene *s, tc_material_fn material, void *user)
{
    if (!material)
        material = front_material;
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    switch (s->kind) {
    case TC_SCENE_SPHERE: return draw_sphere(s, material, user);
    case TC_SCENE_BUNNY: return draw_bunny(s, material, user);
    default: return draw_teapots(s, material, user);
    }
}

void tc_scene_render(const tc_scene *s, int width, int height)
{
    tc_scene_base_state(width, height);
    tc_scene_rig_apply(tc_scene_rig(s->kind));
    tc_scene_projection(s->kind, width, height);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    tc_scene_draw(s, NULL, NULL);
}
