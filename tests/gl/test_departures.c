/* Where Mesa departs from the specification (lighting.md), litgl follows
 * the specification: each case is checked against the double reference,
 * in float and in double precision, through GL and feedback; Mesa's own
 * distance from the reference is printed beside it for the record. */
#include <GL/litgl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

#define TOL (2.0 / 255.0)

static void shiny(t_scene *s, float shininess)
{
    t_set4(s->front.specular, 0.8f, 0.7f, 0.6f, 1);
    s->front.shininess = shininess;
}

static void scale_normals(t_mesh *m, float k)
{
    for (size_t i = 0; i < 3 * m->nverts; i++)
        m->nrm[i] *= k;
}

static void scale_modelview(t_scene *s, float k)
{
    for (int i = 0; i < 3; i++)
        s->modelview[5 * i] = k;
    s->modelview[14] = -5.0f * k;
    s->view_scale = 1.5 * k;
}

typedef struct dep_case {
    const char *name;
    t_scene scene;
    float normal_scale;
    bool triangles; /* check back colours too (two-sided) */
} dep_case;

static int run(const dep_case *c, const t_mesh *base)
{
    t_mesh m = *base;
    m.nrm = malloc(3 * m.nverts * sizeof(float));
    memcpy(m.nrm, base->nrm, 3 * m.nverts * sizeof(float));
    if (c->normal_scale != 0)
        scale_normals(&m, c->normal_scale);
    double (*check)(const t_scene *, const t_mesh *, bool) = c->triangles ? t_reference_triangles : t_reference_points;
    double mesa = check(&c->scene, &m, true);
    double worst[2];
    static const GLint prec[2] = {LITGL_FLOAT, LITGL_DOUBLE};
    for (int p = 0; p < 2; p++) {
        t_precision = prec[p];
        long long before = t_lit_vertices();
        worst[p] = check(&c->scene, &m, false);
        T_CHECK(t_lit_vertices() > before, "%s: litgl did not light", c->name);
        T_CHECK(worst[p] >= 0 && worst[p] <= TOL, "%s (%s): litgl vs reference %.4f", c->name,
                p ? "double" : "float", worst[p]);
    }
    t_precision = 0;
    printf("  %-36s litgl float %6.2f/255  double %6.2f/255   Mesa %s%.2f/255\n", c->name, worst[0] * 255,
           worst[1] * 255, mesa < 0 ? "(points lost) " : "", mesa < 0 ? 0 : mesa * 255);
    free(m.nrm);
    return 0;
}

/* A glMaterial given after a GL_COMPILE_AND_EXECUTE list's block, outside
 * any block, does not light that block: GL executes the list's commands
 * as they are compiled.  Mesa 22.3 runs the glMaterial at once but the
 * block only when its vertex store is compiled after it, and lights the
 * block with the later material (a call of the list afterwards is right:
 * the store's node comes before the material there).  Returns the centre
 * pixel's red and green. */
static void cae_block_then_material(bool mesa, int rg[2])
{
    void *ctx = t_context_open(16, 16);
    litglParameteri(LITGL_BYPASS, mesa ? GL_TRUE : GL_FALSE);
    static const GLfloat green[4] = {0, 1, 0, 1}, red[4] = {1, 0, 0, 1};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
    glClear(GL_COLOR_BUFFER_BIT);
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEnd();
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glEndList();
    GLubyte px[4];
    glReadPixels(8, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    rg[0] = px[0];
    rg[1] = px[1];
    litglParameteri(LITGL_BYPASS, GL_FALSE);
    t_context_close(ctx);
}

static void cae_material_order(void)
{
    int ours[2], mesa[2];
    cae_block_then_material(false, ours);
    cae_block_then_material(true, mesa);
    /* green diffuse 0.8 x light 1 plus ambient 0.2 x 0.2 on red */
    T_CHECK(ours[1] >= 250 && ours[0] <= 12, "C&E block then glMaterial: litgl red %d green %d, expected green", ours[0],
            ours[1]);
    printf("  %-36s litgl red %3d green %3d   Mesa red %3d green %3d\n", "C&E block, then glMaterial", ours[0],
           ours[1], mesa[0], mesa[1]);
}

int main(void)
{
    t_mesh mesh;
    t_mesh_sphere(&mesh, 12, 9);
    static dep_case cases[24];
    int n = 0;
    dep_case *c;

    c = &cases[n++];
    c->name = "shininess 0 with attenuation";
    t_scene_defaults(&c->scene, c->name);
    shiny(&c->scene, 0);
    t_set4(c->scene.light[0].position, 1, 2, 1, 1);
    c->scene.light[0].attenuation[1] = 0.3f;

    c = &cases[n++];
    c->name = "normals 1e30 with GL_NORMALIZE";
    t_scene_defaults(&c->scene, c->name);
    shiny(&c->scene, 20);
    c->scene.normalize = true;
    c->normal_scale = 1e30f;

    c = &cases[n++];
    c->name = "normals 1e-30 with GL_NORMALIZE";
    t_scene_defaults(&c->scene, c->name);
    shiny(&c->scene, 20);
    c->scene.normalize = true;
    c->normal_scale = 1e-30f;

    c = &cases[n++];
    c->name = "modelview x1e20 with GL_NORMALIZE";
    t_scene_defaults(&c->scene, c->name);
    c->scene.normalize = true;
    scale_modelview(&c->scene, 1e20f);

    c = &cases[n++];
    c->name = "modelview x1e-20 with GL_NORMALIZE";
    t_scene_defaults(&c->scene, c->name);
    c->scene.normalize = true;
    scale_modelview(&c->scene, 1e-20f);

    c = &cases[n++];
    c->name = "modelview x1e19 with GL_RESCALE_NORMAL";
    t_scene_defaults(&c->scene, c->name);
    c->scene.rescale = true;
    scale_modelview(&c->scene, 1e19f);

    c = &cases[n++];
    c->name = "modelview x1e-19 with GL_RESCALE_NORMAL";
    t_scene_defaults(&c->scene, c->name);
    c->scene.rescale = true;
    scale_modelview(&c->scene, 1e-19f);

    c = &cases[n++];
    c->name = "positional light at 1e20";
    t_scene_defaults(&c->scene, c->name);
    shiny(&c->scene, 10);
    t_set4(c->scene.light[0].position, 1e20f, 1e20f, 1e20f, 1);

    c = &cases[n++];
    c->name = "light at 1e20, quadratic attenuation";
    t_scene_defaults(&c->scene, c->name);
    t_set4(c->scene.light[0].position, 1e20f, 1e20f, 1e20f, 1);
    c->scene.light[0].attenuation[2] = 0.01f;
    t_set4(c->scene.light[0].ambient, 0.3f, 0.3f, 0.3f, 1);

    c = &cases[n++];
    c->name = "light w = 1e-30";
    t_scene_defaults(&c->scene, c->name);
    shiny(&c->scene, 10);
    t_set4(c->scene.light[0].position, 1, 1, 1, 1e-30f);

    c = &cases[n++];
    c->name = "attenuation 0,0,0 (saturate)";
    t_scene_defaults(&c->scene, c->name);
    t_set4(c->scene.light[0].position, 0, 2, 0, 1);
    c->scene.light[0].attenuation[0] = 0;

    c = &cases[n++];
    c->name = "spot cutoff 0";
    t_scene_defaults(&c->scene, c->name);
    t_set4(c->scene.light[0].position, 0, 0, 0, 1);
    c->scene.light[0].spot_cutoff = 0;

    static const GLenum cm_modes[4] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
    static const char *cm_names[4] = {"colour material GL_BACK, GL_AMBIENT", "colour material GL_BACK, GL_DIFFUSE",
                                      "colour material GL_BACK, GL_SPECULAR",
                                      "colour material GL_BACK, AMBIENT_AND_DIFFUSE"};
    for (int k = 0; k < 4; k++) {
        c = &cases[n++];
        c->name = cm_names[k];
        t_scene_defaults(&c->scene, c->name);
        shiny(&c->scene, 20);
        c->scene.two_side = true;
        c->scene.color_material = true;
        c->scene.cm_face = GL_BACK;
        c->scene.cm_mode = cm_modes[k];
        c->scene.per_vertex_color = true;
        c->triangles = true;
    }

    for (int i = 0; i < n; i++)
        run(&cases[i], &mesh);

    /* The local viewer with a vertex at the eye: points, one at the origin. */
    t_mesh eye = mesh;
    eye.pos = malloc(3 * mesh.nverts * sizeof(float));
    memcpy(eye.pos, mesh.pos, 3 * mesh.nverts * sizeof(float));
    memset(eye.pos, 0, 3 * sizeof(float));
    eye.nrm = malloc(3 * mesh.nverts * sizeof(float));
    memcpy(eye.nrm, mesh.nrm, 3 * mesh.nverts * sizeof(float));
    eye.nrm[0] = 0; /* facing the light and the viewer: specular shows */
    eye.nrm[1] = 0;
    eye.nrm[2] = 1;
    dep_case at_eye = {.name = "local viewer, vertex at the eye"};
    t_scene_defaults(&at_eye.scene, at_eye.name);
    shiny(&at_eye.scene, 5);
    at_eye.scene.local_viewer = true;
    for (int i = 0; i < 16; i++)
        at_eye.scene.modelview[i] = (i % 5 == 0) ? 1.0f : 0.0f;
    run(&at_eye, &eye);
    free(eye.pos);
    free(eye.nrm);

    cae_material_order();

    t_mesh_free(&mesh);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
