/* glFrustum and glOrtho through litgl against Mesa (LITGL_BYPASS): the
 * error each set of bounds raises and the modelview each leaves.  (Lit
 * points under a frustum modelview, eye-space w != 1, are not compared:
 * litgl lights them with the homogeneous difference of
 * design/lighting.md, which Mesa 22.3 does not; an open question.)
 * Found missing by the
 * mutation pass (tests/mutation): with glFrustum's n <= 0 test flipped,
 * every valid glFrustum was refused and every test still passed. */
#define GL_GLEXT_PROTOTYPES 1
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <GL/litgl.h>

#include "dlist_compare.h"

typedef struct bounds {
    double l, r, b, t, n, f;
} bounds;

static const bounds cases[] = {
    {-1, 1, -1, 1, 1, 10},  {-2, 3, -1, 4, 0.5, 7}, {-1, 1, -1, 1, 0, 10}, {-1, 1, -1, 1, -1, 10},
    {-1, 1, -1, 1, 1, 0},   {-1, 1, -1, 1, 1, -2},  {-1, 1, -1, 1, 2, 2},  {1, 1, -1, 1, 1, 10},
    {-1, 1, 3, 3, 1, 10},   {-1, 1, -1, 1, 10, 1},
};

/* The error of glFrustum (ortho false) or glOrtho, and the modelview it
 * leaves, on a modelview that was a translation. */
static GLenum apply(const bounds *c, bool ortho, double m[16])
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(0.5, -0.25, -2);
    while (glGetError() != GL_NO_ERROR)
        ;
    if (ortho)
        glOrtho(c->l, c->r, c->b, c->t, c->n, c->f);
    else
        glFrustum(c->l, c->r, c->b, c->t, c->n, c->f);
    GLenum e = glGetError();
    glGetDoublev(GL_MODELVIEW_MATRIX, m);
    return e;
}

static void check_errors_and_matrices(void)
{
    void *ctx = t_context_open(16, 16);
    for (int ortho = 0; ortho < 2; ortho++) {
        for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
            double lit[16], mesa[16];
            litglParameteri(LITGL_BYPASS, 0);
            GLenum e_lit = apply(&cases[k], ortho, lit);
            litglParameteri(LITGL_BYPASS, 1);
            GLenum e_mesa = apply(&cases[k], ortho, mesa);
            litglParameteri(LITGL_BYPASS, 0);
            const char *fn = ortho ? "glOrtho" : "glFrustum";
            T_CHECK(e_lit == e_mesa, "%s case %zu: litgl 0x%x, Mesa 0x%x", fn, k, e_lit, e_mesa);
            double d = 0;
            for (int i = 0; i < 16; i++)
                d = fmax(d, fabs(lit[i] - mesa[i]));
            T_CHECK(d < 1e-6, "%s case %zu: modelview differs from Mesa's by %g", fn, k, d);
        }
    }
    t_context_close(ctx);
}

/* Lit strips under a glOrtho modelview with near != 0 (its z scale is
 * -2 / (f - n): the normals' z, through the inverse transpose, and the
 * eye positions for the positional light and local viewer depend on it),
 * pixels against Mesa.  Found missing by the mutation pass: with the z
 * scale -2 / f, every test passed (matrix.c:95). */
static void s_ortho_lit(dc_result *r)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -6, 6);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    const GLfloat pos[4] = {0.4f, 0.3f, 1.5f, 1}, spec[4] = {1, 1, 1, 1}, diff[4] = {0.8f, 0.6f, 0.3f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diff);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 8);
    glOrtho(-1.2, 1.2, -1.2, 1.2, 0.5, 2.5); /* the modelview: z scale -1, not -0.8 */
    static const GLfloat v[8][3] = {{-1, -1, 0.5f}, {-0.1f, -1, -0.5f}, {-1, 1, 0}, {-0.1f, 1, 1},
                                    {0.1f, -1, 0}, {1, -1, 1}, {0.1f, 1, -1}, {1, 1, 0.5f}};
    static const GLfloat nrm[8][3] = {{0.3f, 0.2f, 0.9f}, {-0.5f, 0.1f, 0.8f}, {0.1f, -0.6f, 0.7f},
                                      {0.6f, 0.6f, 0.5f}, {0, 0.3f, 0.95f}, {-0.7f, -0.2f, 0.6f},
                                      {0.2f, 0.7f, -0.6f}, {0.4f, -0.4f, 0.8f}};
    glVertexPointer(3, GL_FLOAT, 0, v);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDrawArrays(GL_TRIANGLE_STRIP, 4, 4);
    dc_image(r, "lit under a glOrtho modelview");
    glEnable(GL_NORMALIZE);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDrawArrays(GL_TRIANGLE_STRIP, 4, 4);
    dc_image(r, "lit under a glOrtho modelview, GL_NORMALIZE");
    dc_error(r, "error");
}

int main(void)
{
    check_errors_and_matrices();
    t_failures += dc_compare("lit under glOrtho", s_ortho_lit);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
