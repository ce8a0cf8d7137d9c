/* glRasterPos lit by litgl (GL_CURRENT_RASTER_COLOR is the lit colour of
 * the raster position), glRect as a lit polygon, and lit geometry in
 * GL_SELECT mode; each against Mesa's own lighting. */
#define GL_GLEXT_PROTOTYPES 1
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sources_util.h"

static t_mesh mesh, empty;

static void set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

/* Lighting states that use every term: the scene's state is applied by
 * the harness (drawing no mesh), then the raster positions.  `departs`:
 * Mesa works in eye coordinates for this state (positional light, local
 * viewer) and then lights a raster position at its object coordinates
 * instead (and without dividing by w): litgl is checked against the
 * reference there, and Mesa's departure is counted. */
typedef struct raster_scene {
    t_scene scene;
    bool departs;
} raster_scene;

static raster_scene scenes[8];
static int nscenes;

static t_scene *add(const char *name, bool departs)
{
    raster_scene *r = &scenes[nscenes++];
    t_scene_defaults(&r->scene, name);
    r->departs = departs;
    return &r->scene;
}

static void build_scenes(void)
{
    t_scene *s = add("directional diffuse", false);
    s = add("directional specular, separate specular, two lights", false);
    set4(s->front.specular, 0.7f, 0.6f, 0.5f, 1);
    s->front.shininess = 30;
    set4(s->light[0].position, 1, 2, 1, 0);
    s->separate_specular = true;
    s->light[1].on = true;
    set4(s->light[1].diffuse, 0.2f, 0.5f, 0.9f, 1);
    set4(s->light[1].specular, 0.3f, 0.3f, 0.9f, 1);
    set4(s->light[1].position, -1, 0, 1, 0);
    s = add("colour material, two-sided (front used)", false);
    s->color_material = true;
    s->two_side = true;
    set4(s->back.diffuse, 0.9f, 0.1f, 0.1f, 1);
    s = add("local viewer, separate specular", true);
    set4(s->front.specular, 0.7f, 0.6f, 0.5f, 1);
    s->front.shininess = 30;
    set4(s->light[0].position, 1, 2, 1, 0);
    s->local_viewer = true;
    s->separate_specular = true;
    s = add("positional attenuated spot", true);
    set4(s->front.specular, 0.5f, 0.5f, 0.5f, 1);
    s->front.shininess = 12;
    set4(s->light[0].position, 0.5f, 1, -3, 1);
    s->light[0].attenuation[1] = 0.2f;
    s->light[0].spot_cutoff = 60;
    s->light[0].spot_exponent = 4;
    s->light[0].spot_direction[1] = -0.3f;
}

static const float raster_normals[][3] = {{0, 0, 1}, {0.6f, 0.8f, 0}, {-0.3f, 0.3f, 0.9f}, {0, 0, -1}, {1, 1, 1}};

/* What each raster position was given and what GL answered. */
typedef struct raster_query {
    double pos[4], normal[3], color[4];
    GLboolean valid;
    GLfloat raster[4], secondary[4];
} raster_query;

typedef struct raster_run {
    const t_scene *scene;
    raster_query q[32];
    float current[4];
    int n;
} raster_run;

/* Query after a raster position; an empty bitmap's feedback token carries
 * the raster colour too. */
static void query(raster_run *r, const float normal[3], const float color[4], double x, double y, double z,
                  double w)
{
    glBitmap(0, 0, 0, 0, 0, 0, NULL);
    if (r->n >= 32)
        return;
    raster_query *q = &r->q[r->n++];
    double p[4] = {x, y, z, w};
    memcpy(q->pos, p, sizeof p);
    for (int k = 0; k < 4; k++) {
        q->color[k] = color[k];
        if (k < 3)
            q->normal[k] = normal[k];
    }
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &q->valid);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, q->raster);
    glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, q->secondary);
}

static void s_raster(void *u)
{
    raster_run *r = u;
    r->n = 0;
    t_scene_draw(r->scene, &empty);
    float color[4] = {0.3f, 0.7f, 0.4f, 0.8f};
    for (size_t k = 0; k < sizeof raster_normals / sizeof raster_normals[0]; k++) {
        const float *n = raster_normals[k];
        glColor4fv(color);
        glNormal3fv(n);
        float x = -1.2f + 0.5f * (float)k, y = 0.3f * (float)k - 0.6f;
        GLfloat fv[4] = {x, y, 0.2f, 1};
        GLdouble dv[4] = {x + 0.1, y, -0.3, 1};
        GLint iv[4] = {(GLint)k - 1, 0, 0, 1};
        GLshort sv[4] = {1, (GLshort)(k - 2), 0, 2};
        glRasterPos2f(x, y);
        query(r, n, color, x, y, 0, 1);
        glRasterPos3fv(fv);
        query(r, n, color, fv[0], fv[1], fv[2], 1);
        glRasterPos4d(x * 2, y * 2, 0.4, 2);
        query(r, n, color, (float)(x * 2), (float)(y * 2), 0.4, 2);
        glRasterPos3dv(dv);
        query(r, n, color, (float)dv[0], (float)dv[1], (float)dv[2], 1);
        glRasterPos2iv(iv);
        query(r, n, color, iv[0], iv[1], 0, 1);
        glRasterPos4sv(sv);
        query(r, n, color, sv[0], sv[1], sv[2], sv[3]);
        set4(color, 0.9f, 0.2f * (float)k, 0.5f, 1);
    }
    glGetFloatv(GL_CURRENT_COLOR, r->current);
}

/* litgl's raster colours against the double reference; returns the
 * largest difference over the valid raster positions. */
static double against_reference(const t_scene *scene, const raster_run *r, int *valid)
{
    lgl_env env;
    t_scene_env(scene, &env);
    double worst = 0;
    *valid = 0;
    for (int i = 0; i < r->n; i++) {
        const raster_query *q = &r->q[i];
        if (!q->valid)
            continue;
        ++*valid;
        lgl_ref_result want;
        lgl_reference_light(&env, q->pos, q->normal, q->color, &want);
        for (int k = 0; k < 4; k++)
            worst = fmax(worst, fabs(q->raster[k] - want.front[k]));
        for (int k = 0; k < 3 && scene->separate_specular; k++)
            worst = fmax(worst, fabs(q->secondary[k] - want.front_secondary[k]));
    }
    return worst;
}

static double between(const raster_run *a, const raster_run *b)
{
    double worst = 0;
    for (int i = 0; i < a->n && i < b->n; i++)
        for (int k = 0; k < 4; k++) {
            worst = fmax(worst, fabs(a->q[i].raster[k] - b->q[i].raster[k]));
            worst = fmax(worst, fabs(a->q[i].secondary[k] - b->q[i].secondary[k]));
        }
    return a->n == b->n ? worst : 1e9;
}

static void check_raster_pos(void)
{
    for (int i = 0; i < nscenes; i++) {
        const t_scene *sc = &scenes[i].scene;
        raster_run mesa = {.scene = sc}, ours = {.scene = sc};
        char name[96];
        snprintf(name, sizeof name, "glRasterPos*: %s", sc->name);
        t_feedback fm, fl;
        t_feedback_run(s_raster, &mesa, true, &fm);
        long long before = t_lit_vertices();
        t_feedback_run(s_raster, &ours, false, &fl);
        long long lit = t_lit_vertices() - before;
        int valid_l, valid_m;
        double ref = against_reference(sc, &ours, &valid_l), mesa_ref = against_reference(sc, &mesa, &valid_m);
        double vs_mesa = between(&ours, &mesa), fb = t_feedback_compare(&fl, &fm);
        T_CHECK(fl.count == (size_t)valid_l && valid_l == valid_m && valid_l >= 20,
                "%s: %zu bitmap tokens for %d valid raster positions (Mesa %d)", name, fl.count, valid_l, valid_m);
        T_CHECK(ref <= TOL, "%s: raster colours vs the reference %.4f", name, ref);
        T_CHECK(lit == ours.n, "%s: litgl lit %lld of %d raster positions", name, lit, ours.n);
        T_CHECK(memcmp(ours.current, mesa.current, sizeof ours.current) == 0, "%s: GL_CURRENT_COLOR afterwards",
                name);
        if (scenes[i].departs) {
            T_CHECK(mesa_ref > TOL, "%s: Mesa no longer departs (%.4f from the reference)", name, mesa_ref);
            printf("  %-52s litgl vs reference %.2f/255; Mesa departs, %.0f/255 off (object coordinates)\n", name,
                   ref * 255, mesa_ref * 255);
        } else {
            T_CHECK(fb >= 0 && fb <= TOL && vs_mesa <= TOL, "%s: vs Mesa: bitmaps %.4f, raster colours %.4f", name,
                    fb, vs_mesa);
            printf("  %-52s max |litgl - Mesa| %.2f/255 (bitmaps %.2f), litgl vs reference %.2f/255\n", name,
                   vs_mesa * 255, fb * 255, ref * 255);
        }
        t_feedback_free(&fm);
        t_feedback_free(&fl);
    }
}

/* A raster position in a list uses the lighting of when the list runs. */
static void s_raster_list(void *u)
{
    (void)u;
    su_view();
    glNewList(2, GL_COMPILE);
    glNormal3f(0.3f, 0.5f, 0.8f);
    glRasterPos3f(0.5f, -0.5f, 0);
    static const GLubyte one = 0x80; /* Mesa cannot compile a NULL bitmap */
    glBitmap(1, 1, 0, 0, 0, 0, &one);
    glEndList();
    GLfloat orange[4] = {1, 0.5f, 0.1f, 1};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, orange);
    glCallList(2);
    glTranslatef(1, 1, 0);
    glCallList(2);
}

/* ---- glRect ---- */

static void s_rects(void *u)
{
    (void)u;
    su_view();
    glNormal3f(0.2f, 0.4f, 0.9f);
    glRectf(-2.5f, -2.5f, -1.5f, -1.5f);
    glNormal3f(-0.5f, 0.1f, 0.8f);
    glRectd(-1.2, -2.4, 0.1, -1.1);
    glRecti(0, -2, 1, -1);
    glRects(1, 1, 2, 2);
    GLfloat a[2] = {-2.4f, 0.2f}, b[2] = {-0.8f, 1.4f};
    glRectfv(a, b);
    GLdouble c[2] = {-0.5, 0.5}, d[2] = {0.5, 1.9};
    glRectdv(c, d);
    GLint e[2] = {1, -1}, f[2] = {2, 0};
    glRectiv(e, f);
    GLshort g[2] = {-2, 2}, h[2] = {-1, 3};
    glRectsv(g, h);
}

/* Clockwise rectangles are back faces: two-sided lighting colours them
 * with the back material; colour material from the current colour. */
static void s_rects_two_sided(void *u)
{
    (void)u;
    su_view();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    GLfloat back[4] = {0.9f, 0.2f, 0.2f, 1};
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    glNormal3f(0, 0, 1);
    glRectf(-2, -2, 0, 0);   /* counter-clockwise: front */
    glRectf(2, -2, 0.5f, 0); /* clockwise: back */
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.1f, 0.8f, 0.3f);
    glRectf(-2, 0.5f, 0, 2.5f);
    glRectf(2, 0.5f, 0.5f, 2.5f);
    glNewList(4, GL_COMPILE); /* in a list, lit when called */
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    glEndList();
    glColor3f(0.9f, 0.9f, 0.1f);
    glCallList(4);
}

/* ---- GL_SELECT ---- */

typedef struct selection {
    GLint hits;
    GLuint buf[256];
} selection;

static void select_scene(selection *out)
{
    su_view();
    glSelectBuffer(256, out->buf);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1);
    glBegin(GL_TRIANGLES);
    for (size_t k = 0; k < mesh.nindices; k++) {
        glNormal3fv(mesh.nrm + 3 * mesh.idx[k]);
        glVertex3fv(mesh.pos + 3 * mesh.idx[k]);
    }
    glEnd();
    glLoadName(2);
    glTranslatef(1.5f, 0, -1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.pos);
    glNormalPointer(GL_FLOAT, 0, mesh.nrm);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
    glLoadName(3);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glRectf(-2.8f, -2.8f, -2.0f, -2.0f);
    glLoadName(4);
    glTranslatef(0, 20, 0); /* off screen: no hit */
    glRectf(0, 0, 1, 1);
    glPopName();
    out->hits = glRenderMode(GL_RENDER);
}

static void check_select(void)
{
    selection ours, mesa;
    memset(&ours, 0, sizeof ours);
    memset(&mesa, 0, sizeof mesa);
    void *ctx = t_context_open(64, 64);
    litglParameteri(LITGL_BYPASS, GL_TRUE);
    select_scene(&mesa);
    t_context_close(ctx);
    ctx = t_context_open(64, 64);
    long long before = t_lit_vertices();
    select_scene(&ours);
    long long lit = t_lit_vertices() - before;
    t_context_close(ctx);
    T_CHECK(ours.hits == 3 && mesa.hits == 3, "GL_SELECT: %d hits, Mesa %d", ours.hits, mesa.hits);
    T_CHECK(memcmp(ours.buf, mesa.buf, sizeof ours.buf) == 0, "GL_SELECT: hit records differ from Mesa's");
    T_CHECK(lit > 0, "GL_SELECT: litgl did not light");
    printf("  GL_SELECT: %d hits (names 1, 2, 3), records identical to Mesa's, litgl lit %lld vertices\n",
           ours.hits, lit);
}

/* A lit glRect, reversed corners too, in feedback: Mesa draws it as
 * GL_QUADS, so its triangles come in the quad's order; litgl's must be
 * the same, vertex by vertex (fuzz seed 101: litgl drew a GL_POLYGON,
 * whose triangles start at another corner). */
static void s_rect_order(void *user)
{
    (void)user;
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glRectf(0.59f, 0.99f, -0.57f, 0.55f);
    glRectf(-0.5f, -0.5f, 0.25f, 0.1f);
}

static void check_rect_order(void)
{
    t_feedback fl, fm;
    t_feedback_run(s_rect_order, NULL, true, &fm);
    t_feedback_run(s_rect_order, NULL, false, &fl);
    T_CHECK(fl.count == fm.count && fm.count == 4, "glRect order: %zu triangles, Mesa %zu", fl.count, fm.count);
    float d = 0;
    for (size_t p = 0; p < fl.count && p < fm.count; p++)
        for (int v = 0; v < fl.prims[p].n && v < fm.prims[p].n; v++)
            d = fmaxf(d, fmaxf(fabsf(fl.prims[p].v[v].x - fm.prims[p].v[v].x),
                               fabsf(fl.prims[p].v[v].y - fm.prims[p].v[v].y)));
    T_CHECK(d < 1e-3f, "glRect order: triangles' vertices differ from Mesa's by %g", d);
    t_feedback_free(&fl);
    t_feedback_free(&fm);
}

int main(void)
{
    t_mesh_sphere(&mesh, 14, 10);
    check_rect_order();
    build_scenes();
    check_raster_pos();
    su_parity("glRasterPos in a list, light changed", s_raster_list, NULL);
    su_vertex_parity("glRect{s,i,f,d}{,v}", s_rects, NULL);
    su_vertex_parity("glRect two-sided, colour material, in a list", s_rects_two_sided, NULL);
    check_select();
    t_mesh_free(&mesh);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
