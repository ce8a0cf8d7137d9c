/* Adaptive shading (LITGL_SHADING=adaptive) through OSMesa: the controls,
 * crack-freeness (a closed sphere drawn with stencil increment, culling and
 * depth off, must count every pixel exactly as vertex shading does) from
 * every source and triangle primitive, the attributes of new vertices
 * (texture coordinates, colour material, fog coordinate, two-sided,
 * glMaterial inside glBegin/glEnd), the
 * budget, the cases where refinement steps aside, and GL_EQUAL multipass. */
#define _GNU_SOURCE
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "GL/litgl.h"
#include "harness.h"

enum { W = 128, H = 128, STACKS = 6, SLICES = 8 };

static long long refined(void)
{
    long long v = 0;
    litglGetInteger64v(LITGL_REFINED_VERTICES, &v);
    return v;
}

typedef struct ctx {
    OSMesaContext osmesa;
    unsigned char *buffer;
} ctx;

static ctx open_ctx(void)
{
    ctx c = {OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL), calloc(W * H, 4)};
    if (!c.osmesa || !OSMesaMakeCurrent(c.osmesa, c.buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "cannot create an OSMesa context\n");
        exit(2);
    }
    return c;
}

static void close_ctx(ctx *c)
{
    OSMesaDestroyContext(c->osmesa);
    free(c->buffer);
}

/* The unit sphere's grid vertex (stack i, slice j): position = normal. */
typedef struct vert {
    float p[3], t[2], fog;
    float c[4];
} vert;

static vert grid(int i, int j)
{
    double th = M_PI * i / STACKS, ph = 2 * M_PI * (j % SLICES) / SLICES;
    vert v = {{(float)(sin(th) * cos(ph)), (float)cos(th), (float)(sin(th) * sin(ph))},
              {(float)j / SLICES, (float)i / STACKS},
              (float)i / STACKS,
              {0.2f + 0.6f * (float)j / SLICES, 0.3f + 0.5f * (float)i / STACKS, 0.5f, 1}};
    return v;
}

static void put(const vert *v)
{
    glTexCoord2fv(v->t);
    glMultiTexCoord2f(GL_TEXTURE1, v->t[1], v->t[0]);
    glFogCoordf(v->fog);
    glColor4fv(v->c);
    glNormal3fv(v->p);
    glVertex3fv(v->p);
}

/* A shiny red highlight (refinement has work) over a lit scene. */
static void lit_view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.3, 1.3, -1.3, 1.3, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(20, 1, 0, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat pos[4] = {0.3f, 0.4f, 1, 0}, spec[4] = {1, 1, 1, 1}, red[4] = {1, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, red);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
}

/* The whole closed sphere, the stacks drawn as `mode` (the poles as fans,
 * or as a GL_POLYGON lid for GL_POLYGON). */
static void sphere_immediate(GLenum mode)
{
    for (int i = 0; i < STACKS; i++) {
        bool cap = i == 0 || i == STACKS - 1;
        if (cap) {
            int ring = i == 0 ? 1 : STACKS - 1, pole = i == 0 ? 0 : STACKS;
            if (mode == GL_POLYGON) {
                /* the pole as a fan with the ring as a polygon underneath would overlap: the cap
                 * is a polygon through the ring, and the pole left out on both caps */
                glBegin(GL_POLYGON);
                for (int j = 0; j < SLICES; j++) {
                    vert v = grid(ring, i == 0 ? j : SLICES - j);
                    put(&v);
                }
                glEnd();
                continue;
            }
            glBegin(GL_TRIANGLE_FAN);
            vert p = grid(pole, 0);
            put(&p);
            for (int j = 0; j <= SLICES; j++) {
                vert v = grid(ring, i == 0 ? j : SLICES - j);
                put(&v);
            }
            glEnd();
            continue;
        }
        GLenum m = mode == GL_POLYGON ? GL_QUAD_STRIP : mode;
        glBegin(m);
        for (int j = 0; j <= SLICES; j++) {
            vert a = grid(i, j), b = grid(i + 1, j);
            if (m == GL_TRIANGLES || m == GL_QUADS) {
                if (j == SLICES)
                    break;
                vert c = grid(i + 1, j + 1), d = grid(i, j + 1);
                if (m == GL_QUADS) {
                    put(&a), put(&b), put(&c), put(&d);
                } else {
                    put(&a), put(&b), put(&c), put(&a), put(&c), put(&d);
                }
            } else {
                put(&a), put(&b); /* strips and quad strips alike */
            }
        }
        glEnd();
    }
}

/* The same closed sphere from arrays: the middle stacks as one indexed
 * GL_TRIANGLES draw (client indices, or element and array buffers), the
 * caps as fans by glDrawArrays. */
static vert verts[(STACKS + 1) * (SLICES + 1)];
static unsigned idx[STACKS * SLICES * 6];

static size_t build_arrays(void)
{
    for (int i = 0; i <= STACKS; i++)
        for (int j = 0; j <= SLICES; j++)
            verts[i * (SLICES + 1) + j] = grid(i, j);
    size_t n = 0;
    for (int i = 0; i < STACKS; i++)
        for (int j = 0; j < SLICES; j++) {
            unsigned a = (unsigned)(i * (SLICES + 1) + j), b = a + SLICES + 1;
            unsigned q[6] = {a, b, b + 1, a, b + 1, a + 1};
            memcpy(idx + n, q, sizeof q);
            n += 6;
        }
    return n;
}

static void sphere_arrays(bool buffers)
{
    size_t n = build_arrays();
    GLuint bo[2] = {0, 0};
    const char *base = (const char *)verts;
    const void *ind = idx;
    if (buffers) {
        glGenBuffers(2, bo);
        glBindBuffer(GL_ARRAY_BUFFER, bo[0]);
        glBufferData(GL_ARRAY_BUFFER, sizeof verts, verts, GL_STATIC_DRAW);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bo[1]);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, n * sizeof(unsigned), idx, GL_STATIC_DRAW);
        base = NULL;
        ind = NULL;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_FOG_COORD_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof(vert), base + offsetof(vert, p));
    glNormalPointer(GL_FLOAT, sizeof(vert), base + offsetof(vert, p));
    glColorPointer(4, GL_FLOAT, sizeof(vert), base + offsetof(vert, c));
    glTexCoordPointer(2, GL_FLOAT, sizeof(vert), base + offsetof(vert, t));
    glFogCoordPointer(GL_FLOAT, sizeof(vert), base + offsetof(vert, fog));
    glDrawElements(GL_TRIANGLES, (GLsizei)n, GL_UNSIGNED_INT, ind);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_FOG_COORD_ARRAY);
    if (buffers) {
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
        glDeleteBuffers(2, bo);
    }
    /* the caps (the index mesh above already closes them: its first and
     * last stacks meet at the poles, degenerate quads included) */
}

enum source { IMMEDIATE, ARRAYS, BUFFERS, LIST, EVALUATOR };

static void draw_source(enum source s, GLenum mode)
{
    switch (s) {
    case IMMEDIATE: sphere_immediate(mode); break;
    case ARRAYS: sphere_arrays(false); break;
    case BUFFERS: sphere_arrays(true); break;
    case LIST: {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        sphere_immediate(mode);
        glEndList();
        glCallList(l);
        glDeleteLists(l, 1);
        break;
    }
    case EVALUATOR: {
        /* a bilinear patch folded into a closed-looking sheet is not
         * closed; the crack test uses a flat 2D map, drawn twice (front
         * and back of the same sheet), whose silhouette is the square */
        static const GLfloat pts[2][2][3] = {{{-1, -1, 0}, {1, -1, 0}}, {{-1, 1, 0}, {1, 1, 0}}};
        glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &pts[0][0][0]);
        glEnable(GL_MAP2_VERTEX_3);
        glNormal3f(0, 0, 1);
        glMapGrid2f(7, 0, 1, 5, 0, 1);
        glEvalMesh2(GL_FILL, 0, 7, 0, 5);
        glDisable(GL_MAP2_VERTEX_3);
        break;
    }
    }
}

/* The stencil counts of the sphere drawn with increment (no culling, no
 * depth test): twice inside the silhouette, once at nowhere on a closed
 * mesh.  Returns the refined vertices the draw added. */
static long long stencil_counts(bool adaptive, enum source s, GLenum mode, float budget, unsigned char *out)
{
    ctx c = open_ctx();
    litglParameteri(LITGL_SHADING, adaptive ? LITGL_ADAPTIVE : LITGL_VERTEX);
    litglParameterf(LITGL_REFINE_BUDGET, budget);
    lit_view();
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);
    long long before = refined();
    draw_source(s, mode);
    long long added = refined() - before;
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out);
    T_CHECK(glGetError() == GL_NO_ERROR, "GL error in the stencil scene");
    close_ctx(&c);
    return added;
}

static void test_crack_free(enum source s, GLenum mode, const char *name, float budget)
{
    static unsigned char a[W * H], b[W * H];
    stencil_counts(false, s, mode, budget, a);
    long long added = stencil_counts(true, s, mode, budget, b);
    int differ = 0, inside = 0;
    for (int i = 0; i < W * H; i++) {
        differ += a[i] != b[i];
        inside += a[i] != 0;
    }
    T_CHECK(added > 0, "%s: nothing was refined", name);
    T_CHECK(inside > W * H / 4, "%s: the sphere covers %d pixels", name, inside);
    T_CHECK(differ == 0, "%s: %d of %d pixels counted differently (cracks or overlaps)", name, differ, inside);
    printf("crack-free %-24s budget %-4g refined %6lld, %d pixels inside, %d differ\n", name, budget, added, inside,
           differ);
}

/* glGet and the errors of the controls. */
static void test_controls(void)
{
    ctx c = open_ctx();
    GLint v = 0;
    GLfloat f = 0;
    litglGetIntegerv(LITGL_SHADING, &v);
    T_CHECK(v == LITGL_VERTEX, "default shading %#x", v);
    litglGetFloatv(LITGL_TOLERANCE, &f);
    T_CHECK(f == 2.0f, "default tolerance %g", f);
    litglGetFloatv(LITGL_REFINE_BUDGET, &f);
    T_CHECK(f == 64.0f, "default budget %g", f);
    litglParameteri(LITGL_SHADING, LITGL_ADAPTIVE);
    litglGetIntegerv(LITGL_SHADING, &v);
    T_CHECK(v == LITGL_ADAPTIVE && glGetError() == GL_NO_ERROR, "shading set to adaptive: %#x", v);
    litglParameteri(LITGL_SHADING, LITGL_FAST);
    T_CHECK(glGetError() == GL_INVALID_ENUM, "a bad shading is GL_INVALID_ENUM");
    litglGetIntegerv(LITGL_SHADING, &v);
    T_CHECK(v == LITGL_ADAPTIVE, "a bad shading changed the state");
    litglParameterf(LITGL_TOLERANCE, 0.5f);
    litglGetFloatv(LITGL_TOLERANCE, &f);
    T_CHECK(f == 0.5f && glGetError() == GL_NO_ERROR, "tolerance set: %g", f);
    float bad[] = {0, -1, NAN, INFINITY};
    for (int k = 0; k < 4; k++) {
        litglParameterf(LITGL_TOLERANCE, bad[k]);
        T_CHECK(glGetError() == GL_INVALID_VALUE, "tolerance %g is GL_INVALID_VALUE", bad[k]);
    }
    litglGetFloatv(LITGL_TOLERANCE, &f);
    T_CHECK(f == 0.5f, "a bad tolerance changed it to %g", f);
    litglParameterf(LITGL_REFINE_BUDGET, 0);
    T_CHECK(glGetError() == GL_NO_ERROR, "a budget of 0 is allowed");
    litglParameterf(LITGL_REFINE_BUDGET, -1);
    T_CHECK(glGetError() == GL_INVALID_VALUE, "a negative budget is GL_INVALID_VALUE");
    litglParameteri(LITGL_REFINE_BUDGET, 8);
    litglGetFloatv(LITGL_REFINE_BUDGET, &f);
    T_CHECK(f == 8.0f, "litglParameteri sets the budget: %g", f);
    /* an enum control given a float no enum is (the conversion would be
     * undefined: the sanitizer pass checks float-cast-overflow) */
    float not_enum[] = {NAN, 1e30f, -1e30f};
    for (int k = 0; k < 3; k++) {
        litglParameterf(LITGL_SHADING, not_enum[k]);
        T_CHECK(glGetError() == GL_INVALID_ENUM, "shading %g is GL_INVALID_ENUM", not_enum[k]);
    }
    litglGetIntegerv(LITGL_SHADING, &v);
    T_CHECK(v == LITGL_ADAPTIVE, "a float shading changed the state");
    litglParameterf(0x1F90FF, 1);
    T_CHECK(glGetError() == GL_INVALID_ENUM, "an unknown pname is GL_INVALID_ENUM");
    litglGetFloatv(0x1F90FF, &f);
    T_CHECK(glGetError() == GL_INVALID_ENUM, "an unknown pname is GL_INVALID_ENUM (get)");
    close_ctx(&c);
}

/* The image of a scene (RGBA) in a fresh context with depth. */
static void render(bool adaptive, void (*scene)(void), unsigned char *out, long long *added)
{
    ctx c = open_ctx();
    litglParameteri(LITGL_SHADING, adaptive ? LITGL_ADAPTIVE : LITGL_VERTEX);
    lit_view();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    long long before = refined();
    scene();
    if (added)
        *added = refined() - before;
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out);
    T_CHECK(glGetError() == GL_NO_ERROR, "GL error in a scene");
    close_ctx(&c);
}

/* Lighting that is not linear in red only (a red highlight), so the
 * sphere is refined, while green and blue are linear in the attribute
 * under test: they must come out as vertex shading has them. */
static void red_highlight_only(void)
{
    GLfloat zero[4] = {0, 0, 0, 1}, red[4] = {1, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, zero);
    glLightfv(GL_LIGHT0, GL_SPECULAR, red);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, zero);
}

static void scene_color_material(void)
{
    red_highlight_only();
    glColorMaterial(GL_FRONT_AND_BACK, GL_EMISSION);
    glEnable(GL_COLOR_MATERIAL);
    sphere_arrays(false); /* colours (0.2..0.8, 0.3..0.8, 0.5): red masked by the highlight test */
}

static void scene_textured(void)
{
    red_highlight_only();
    GLfloat cyan[4] = {0, 1, 1, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, cyan);
    static unsigned char tex[16][16][4];
    for (int i = 0; i < 16; i++)
        for (int j = 0; j < 16; j++) {
            tex[i][j][0] = 255;
            tex[i][j][1] = (unsigned char)(i * 16);
            tex[i][j][2] = (unsigned char)(255 - j * 16);
            tex[i][j][3] = 255;
        }
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    sphere_immediate(GL_QUAD_STRIP); /* unit 0 from glTexCoord, unit 1 from glMultiTexCoord */
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &t);
}

static void scene_fog(void)
{
    red_highlight_only();
    GLfloat em[4] = {0, 0.2f, 0.9f, 1}, fog[4] = {0, 1, 0, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, em);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 1);
    glFogfv(GL_FOG_COLOR, fog);
    glEnable(GL_FOG);
    sphere_arrays(true); /* fog coordinates from a buffer object */
    glDisable(GL_FOG);
}

/* The front half clipped away: the inside (back faces) shows. */
static void scene_two_sided(void)
{
    red_highlight_only();
    GLfloat front[4] = {0, 0.6f, 0.2f, 1}, back[4] = {0, 0.2f, 0.7f, 1};
    glMaterialfv(GL_FRONT, GL_EMISSION, front);
    glMaterialfv(GL_BACK, GL_EMISSION, back);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    GLdouble plane[4] = {1, 0, -1, 0.2};
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    sphere_arrays(false);
    glDisable(GL_CLIP_PLANE0);
}

/* glMaterial between the vertices inside glBegin/glEnd: an emission of
 * each vertex's own in green and blue (linear: new vertices must get it
 * interpolated), the red highlight refined. */
static void emit_with_material(const vert *v)
{
    GLfloat e[4] = {0, v->c[1], v->c[0], 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, e);
    put(v);
}

static void scene_material(void)
{
    red_highlight_only();
    for (int i = 0; i < STACKS; i++) {
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= SLICES; j++) {
            vert a = grid(i, j), b = grid(i + 1, j);
            emit_with_material(&a), emit_with_material(&b);
        }
        glEnd();
    }
}

static void compare_green_blue(void (*scene)(void), const char *name)
{
    static unsigned char a[W * H * 4], b[W * H * 4];
    long long added = 0;
    render(false, scene, a, NULL);
    render(true, scene, b, &added);
    int covered = 0, over = 0, worst = 0, red_differs = 0;
    for (int i = 0; i < W * H; i++) {
        if (a[4 * i + 3] == 0 && b[4 * i + 3] == 0)
            continue;
        covered++;
        red_differs += abs(a[4 * i] - b[4 * i]) > 2;
        int d = abs(a[4 * i + 1] - b[4 * i + 1]), e = abs(a[4 * i + 2] - b[4 * i + 2]);
        d = d > e ? d : e;
        worst = d > worst ? d : worst;
        over += d > 2;
    }
    T_CHECK(added > 0, "%s: not refined (%lld vertices, %d red pixels differ)", name, added, red_differs);
    T_CHECK(covered > W * H / 8, "%s: only %d pixels drawn", name, covered);
    /* a refined draw's colour goes over the original's depth with a small
     * offset (refine_draw.c), which lets a few silhouette or clip-edge
     * pixels show the far side: at most 0.5% of the pixels may differ */
    T_CHECK(over * 200 <= covered, "%s: green/blue off vertex shading by > 2 at %d of %d pixels, max %d", name, over,
            covered, worst);
    printf("attributes %-16s refined %6lld: red differs at %d px, green/blue > 2 at %d of %d px, max %d\n", name,
           added, red_differs, over, covered, worst);
}

static void test_attributes(void)
{
    compare_green_blue(scene_color_material, "colour material");
    compare_green_blue(scene_textured, "textured");
    compare_green_blue(scene_fog, "fog coordinate");
    compare_green_blue(scene_two_sided, "two-sided");
    compare_green_blue(scene_material, "glMaterial");
}

/* Refinement steps aside: nothing refined, and the same output. */
static void aside_flat(void) { glShadeModel(GL_FLAT); sphere_arrays(false); }
static void aside_line(void) { glPolygonMode(GL_BACK, GL_LINE); sphere_arrays(false); }
static void aside_points(void) { glPolygonMode(GL_FRONT_AND_BACK, GL_POINT); sphere_immediate(GL_QUADS); }
static void aside_equal(void) { glDepthFunc(GL_EQUAL); sphere_arrays(false); }
static void aside_lines(void)
{
    build_arrays();
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < (STACKS + 1) * (SLICES + 1); i++)
        put(&verts[i]);
    glEnd();
    glBegin(GL_POINTS);
    for (int i = 0; i < (STACKS + 1) * (SLICES + 1); i++)
        put(&verts[i]);
    glEnd();
}

static void check_aside(void (*scene)(void), const char *name)
{
    static unsigned char a[W * H * 4], b[W * H * 4];
    long long added = -1;
    render(false, scene, a, NULL);
    render(true, scene, b, &added);
    T_CHECK(added == 0, "%s: refinement did not step aside (%lld vertices)", name, added);
    T_CHECK(memcmp(a, b, sizeof a) == 0, "%s: the image is not vertex shading's", name);
}

static void feedback_counts(bool adaptive, GLenum render_mode, GLint *values, long long *added)
{
    ctx c = open_ctx();
    litglParameteri(LITGL_SHADING, adaptive ? LITGL_ADAPTIVE : LITGL_VERTEX);
    lit_view();
    static GLfloat fb[1 << 18];
    static GLuint sel[1024];
    glFeedbackBuffer(1 << 18, GL_3D_COLOR, fb);
    glSelectBuffer(1024, sel);
    glRenderMode(render_mode);
    glInitNames();
    glPushName(7);
    long long before = refined();
    sphere_arrays(false);
    *added = refined() - before;
    *values = glRenderMode(GL_RENDER);
    close_ctx(&c);
}

static void test_step_aside(void)
{
    check_aside(aside_flat, "GL_FLAT");
    check_aside(aside_line, "back faces GL_LINE");
    check_aside(aside_points, "GL_POINT");
    check_aside(aside_lines, "lines and points");
    check_aside(aside_equal, "GL_EQUAL");
    GLenum modes[2] = {GL_FEEDBACK, GL_SELECT};
    for (int k = 0; k < 2; k++) {
        GLint va, vb;
        long long added;
        feedback_counts(false, modes[k], &va, &added);
        feedback_counts(true, modes[k], &vb, &added);
        T_CHECK(added == 0 && va == vb && va > 0, "%s: refined %lld, %d values against %d",
                k ? "selection" : "feedback", added, vb, va);
    }
}

/* Multipass: a lit pass, then the same geometry again with
 * glDepthFunc(GL_EQUAL).  Returns the pixels the second pass drew. */
static int second_pass_pixels(bool adaptive, bool lit_first)
{
    ctx c = open_ctx();
    litglParameteri(LITGL_SHADING, adaptive ? LITGL_ADAPTIVE : LITGL_VERTEX);
    lit_view();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    if (!lit_first)
        glDisable(GL_LIGHTING); /* a depth (and base colour) pass first, then the lit one */
    glColor4f(0, 0, 0, 1);
    sphere_arrays(false);
    glDepthFunc(GL_EQUAL);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    if (lit_first) {
        glDisable(GL_LIGHTING);
        glColor4f(0, 0, 1, 1);
    } else {
        glEnable(GL_LIGHTING);
        GLfloat blue[4] = {0, 0, 1, 1};
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, blue);
    }
    glDisableClientState(GL_COLOR_ARRAY);
    build_arrays();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof(vert), &verts[0].p);
    glNormalPointer(GL_FLOAT, sizeof(vert), &verts[0].p);
    glDrawElements(GL_TRIANGLES, STACKS * SLICES * 6, GL_UNSIGNED_INT, idx);
    static unsigned char px[W * H * 4];
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int n = 0;
    for (int i = 0; i < W * H; i++)
        n += px[4 * i + 2] >= 250;
    close_ctx(&c);
    return n;
}

static void test_equal_multipass(void)
{
    for (int lit_first = 0; lit_first < 2; lit_first++) {
        int v = second_pass_pixels(false, lit_first), a = second_pass_pixels(true, lit_first);
        printf("GL_EQUAL second pass (%s): vertex %d pixels, adaptive %d\n",
               lit_first ? "lit, then unlit" : "unlit, then lit", v, a);
        T_CHECK(v > W * H / 4 && a == v, "GL_EQUAL (%s): the second pass drew %d pixels, vertex shading %d",
                lit_first ? "lit, then unlit" : "unlit, then lit", a, v);
    }
}

int main(void)
{
    test_controls();
    static const GLenum modes[] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
    static const char *names[] = {"immediate triangles", "immediate strips", "immediate quads",
                                  "immediate quad strips", "immediate polygon+fans"};
    for (int k = 0; k < 5; k++)
        test_crack_free(IMMEDIATE, modes[k], names[k], 64);
    test_crack_free(ARRAYS, GL_TRIANGLES, "client arrays", 64);
    test_crack_free(BUFFERS, GL_TRIANGLES, "buffer objects", 64);
    test_crack_free(LIST, GL_QUAD_STRIP, "display list", 64);
    /* the budget is per draw: within one draw, fewer splits stay crack-free
     * (across draws that ran out differently, they need not: README) */
    test_crack_free(ARRAYS, GL_TRIANGLES, "arrays, budget 0.5", 0.5f);
    test_crack_free(ARRAYS, GL_TRIANGLES, "arrays, budget 2", 2);
    test_crack_free(BUFFERS, GL_TRIANGLES, "buffers, budget 8", 8);
    test_attributes();
    test_step_aside();
    test_equal_multipass();
    if (t_failures)
        fprintf(stderr, "%d failure(s)\n", t_failures);
    return t_failures ? 1 : 0;
}
