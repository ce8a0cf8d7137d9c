/* What batching objects across matrix changes could save in the backend:
 * Mesa unlit (litgl's view of a lit draw: positions and a colour array),
 * N cubes drawn one glDrawArrays each under their own modelview, or the
 * same cubes transformed on the CPU into one array drawn once with an
 * identity modelview.  Count frame() under callgrind.
 *   bench-batch MODE FRAMES N   (MODE 0 per object, 1 batched, 2 per object
 *   with the positions in a buffer object: what a list replayed from a
 *   backend vertex buffer would give llvmpipe)
 * (README, "Small draws": the measurement behind not batching yet). */
#define _POSIX_C_SOURCE 200809L
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static float cube[36 * 3];
static float *pos, *col;

static void make_cube(void)
{
    int at = 0;
    static const int corner[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
    for (int f = 0; f < 6; f++) {
        int axis = f / 2, u = (axis + 1) % 3, v = (axis + 2) % 3;
        float sign = f % 2 ? -1.0f : 1.0f;
        for (int c = 0; c < 6; c++, at++) {
            float *p = cube + 3 * at;
            int k = sign > 0 ? c : 5 - c;
            p[axis] = 0.5f * sign;
            p[u] = -0.5f + (float)corner[k][0];
            p[v] = -0.5f + (float)corner[k][1];
        }
    }
}

static void object_matrix(int i, int n, float m[16])
{
    int side = (int)ceil(sqrt((double)n));
    float cell = 16.0f / (float)side;
    glPushMatrix();
    glLoadIdentity();
    glTranslatef(-8.0f + cell * ((float)(i % side) + 0.5f), -8.0f + cell * ((float)(i / side) + 0.5f),
                 -20.0f - (float)(i % 4));
    glRotatef(17.0f * (float)i, 0.3f, 1.0f, 0.2f);
    glScalef(0.6f * cell, 0.6f * cell, 0.6f * cell);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    glPopMatrix();
}

static float mats[20000][16];

__attribute__((noinline)) static void frame(int mode, int n)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (mode == 2) {
        static GLuint buffer; /* the cube's positions, once */
        if (!buffer) {
            glGenBuffers(1, &buffer);
            glBindBuffer(GL_ARRAY_BUFFER, buffer);
            glBufferData(GL_ARRAY_BUFFER, sizeof cube, cube, GL_STATIC_DRAW);
            glVertexPointer(3, GL_FLOAT, 0, NULL);
            glBindBuffer(GL_ARRAY_BUFFER, 0);
        }
    }
    if (mode == 0 || mode == 2) {
        if (mode == 0)
            glVertexPointer(3, GL_FLOAT, 0, cube);
        for (int i = 0; i < n; i++) {
            glPushMatrix();
            glMultMatrixf(mats[i]);
            glColorPointer(4, GL_FLOAT, 0, col + 4 * 36 * i);
            glDrawArrays(GL_TRIANGLES, 0, 36);
            glPopMatrix();
        }
    } else {
        for (int i = 0; i < n; i++) /* the transform litgl would do */
            for (int v = 0; v < 36; v++) {
                const float *m = mats[i], *p = cube + 3 * v;
                float *o = pos + 3 * (36 * i + v);
                for (int r = 0; r < 3; r++)
                    o[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
            }
        glVertexPointer(3, GL_FLOAT, 0, pos);
        glColorPointer(4, GL_FLOAT, 0, col);
        glDrawArrays(GL_TRIANGLES, 0, 36 * n);
    }
    glFinish();
}

int main(int argc, char **argv)
{
    if (argc < 4)
        return 2;
    setenv("LP_NUM_THREADS", "0", 0);
    int mode = atoi(argv[1]), frames = atoi(argv[2]), n = atoi(argv[3]);
    if (n > 20000)
        return 2;
    static unsigned char pixels[256 * 256 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 256, 256))
        return 1;
    make_cube();
    pos = malloc((size_t)n * 36 * 3 * sizeof(float));
    col = malloc((size_t)n * 36 * 4 * sizeof(float));
    for (int i = 0; i < n * 36; i++)
        for (int c = 0; c < 4; c++)
            col[4 * i + c] = 0.3f + 0.1f * (float)((i / 36 + c) % 7);
    glViewport(0, 0, 256, 256);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    for (int i = 0; i < n; i++)
        object_matrix(i, n, mats[i]);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    for (int f = 0; f <= frames; f++)
        frame(mode, n);
    OSMesaDestroyContext(ctx);
    return 0;
}
