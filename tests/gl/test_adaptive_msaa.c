/* Adaptive shading leaves out triangles that cover no pixel centre
 * (src/refine/visible.c): without multisampling they make no fragment.
 * Into a multisampled framebuffer they do, at the samples they cover, so
 * there every triangle must reach the backend.  One lit triangle in each
 * pixel's lower-left corner, covering a sample or two but not the centre:
 * resolved, adaptive shading must give vertex shading's picture, and that
 * picture must show them.  Two large triangles with a sharp highlight in
 * the same draw (the upper half) make it one that refinement takes. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "GL/litgl.h"
#include "harness.h"

enum { W = 64, H = 64, SAMPLES = 4, CORNERS = W * (H / 2) * 3, VERTS = CORNERS + 6 };

static GLfloat pos[VERTS][3], nrm[VERTS][3];

/* Pixel (x, y)'s triangle: corners at 0.02 and 0.6 of the pixel, so its
 * hypotenuse passes below the centre (0.5, 0.5); normals tilted across the
 * image so that the specular highlight varies. */
static void build(void)
{
    static const float corner[3][2] = {{0.02f, 0.02f}, {0.6f, 0.02f}, {0.02f, 0.6f}};
    int v = 0;
    for (int y = 0; y < H / 2; y++)
        for (int x = 0; x < W; x++)
            for (int k = 0; k < 3; k++, v++) {
                pos[v][0] = (float)x + corner[k][0];
                pos[v][1] = (float)y + corner[k][1];
                pos[v][2] = 0;
                nrm[v][0] = 0.8f * ((float)x / W - 0.5f);
                nrm[v][1] = 0.8f * ((float)y / H - 0.5f);
                nrm[v][2] = 1;
            }
    /* the upper half: normals far apart, the highlight between them */
    static const float big[6][2] = {{0, H / 2}, {W, H / 2}, {0, H}, {W, H / 2}, {W, H}, {0, H}};
    for (int k = 0; k < 6; k++, v++) {
        pos[v][0] = big[k][0], pos[v][1] = big[k][1], pos[v][2] = 0;
        nrm[v][0] = big[k][0] == 0 ? -0.7f : 0.7f;
        nrm[v][1] = big[k][1] == H ? 0.7f : -0.7f;
        nrm[v][2] = 0.5f;
    }
}

static void lit_scene(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLfloat dir[4] = {0.3f, 0.2f, 1, 0}, white[4] = {1, 1, 1, 1}, grey[4] = {0.6f, 0.5f, 0.4f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, grey);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
}

/* The resolved picture of the scene, shaded adaptively or per vertex. */
static long long refined;

static void render(bool adaptive, unsigned char *out)
{
    void *ctx = t_context_open(W, H);
    GLuint fb[2], rb[2];
    glGenFramebuffers(2, fb);
    glGenRenderbuffers(2, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, SAMPLES, GL_RGBA8, W, H);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, W, H);
    for (int k = 0; k < 2; k++) {
        glBindFramebuffer(GL_FRAMEBUFFER, fb[k]);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[k]);
        T_CHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "framebuffer %d incomplete", k);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fb[0]);
    GLint buffers = 0;
    glGetIntegerv(GL_SAMPLE_BUFFERS, &buffers);
    T_CHECK(buffers == 1, "the multisampled framebuffer has %d sample buffers", buffers);
    glViewport(0, 0, W, H);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    litglParameteri(LITGL_SHADING, adaptive ? LITGL_ADAPTIVE : LITGL_VERTEX);
    lit_scene();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    long long before = 0, after = 0;
    litglGetInteger64v(LITGL_REFINED_VERTICES, &before);
    glDrawArrays(GL_TRIANGLES, 0, VERTS);
    litglGetInteger64v(LITGL_REFINED_VERTICES, &after);
    if (adaptive)
        refined = after - before;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fb[0]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fb[1]);
    glBlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fb[1]);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out);
    T_CHECK(glGetError() == GL_NO_ERROR, "GL error in the multisampled scene");
    litglParameteri(LITGL_SHADING, LITGL_VERTEX);
    t_context_close(ctx);
}

int main(void)
{
    static unsigned char vertex[W * H * 4], adaptive[W * H * 4];
    build();
    render(false, vertex);
    render(true, adaptive);
    int shown = 0, off = 0, worst = 0;
    for (int p = 0; p < W * H / 2; p++) {
        shown += vertex[4 * p] > 8;
        for (int k = 0; k < 3; k++) {
            int d = abs(vertex[4 * p + k] - adaptive[4 * p + k]);
            worst = d > worst ? d : worst;
            off += k == 0 && d > 2;
        }
    }
    printf("multisampled corner triangles: %d of %d pixels show them; adaptive off vertex shading by > 2 at %d, "
           "max %d; %lld vertices refined\n", shown, W * H / 2, off, worst, refined);
    T_CHECK(shown > W * H / 2 * 9 / 10, "vertex shading shows the corner triangles at %d of %d pixels only: the case "
            "tests nothing", shown, W * H / 2);
    T_CHECK(refined > 0, "adaptive shading refined nothing: the case tests nothing");
    T_CHECK(off * 100 <= W * H / 2, "adaptive shading loses the corner triangles: %d of %d pixels off by > 2 (max %d)",
            off, W * H / 2, worst);
    return t_failures ? 1 : 0;
}
