/* Array types Mesa takes and litgl once refused (fuzz, issue 13):
 * GL_HALF_FLOAT for every array, GL_[UNSIGNED_]INT_2_10_10_10_REV,
 * size GL_BGRA for colours and secondary colours, secondary colours of
 * size 4.  Each is drawn lit by litgl (its gather converts them: GL's
 * normalization of the packed types, red and blue swapped back for
 * GL_BGRA) and by Mesa (LITGL_BYPASS): errors must match and pixels agree
 * within a level.  The draws go through glDrawArrays, glDrawElements,
 * glArrayElement between glBegin and glEnd, and a compiled list. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdint.h>

#include "dlist_compare.h"

/* Two quads side by side, as two triangle strips of four vertices. */
static const GLfloat verts[8][3] = {
    {-1, -1, 0}, {-0.1f, -1, 0}, {-1, 1, 0}, {-0.1f, 1, 0},
    {0.1f, -1, 0}, {1, -1, 0}, {0.1f, 1, 0}, {1, 1, 0},
};
/* IEEE halves of the same, and of normals turned so the light varies. */
static const uint16_t verts_half[8][3] = {
    {0xbc00, 0xbc00, 0}, {0xae66, 0xbc00, 0}, {0xbc00, 0x3c00, 0}, {0xae66, 0x3c00, 0},
    {0x2e66, 0xbc00, 0}, {0x3c00, 0xbc00, 0}, {0x2e66, 0x3c00, 0}, {0x3c00, 0x3c00, 0},
};
static const uint16_t normals_half[8][3] = {
    {0xba66, 0xae66, 0x38cd}, {0x3b33, 0, 0x3666}, {0, 0x3266, 0x3c00}, {0x2e66, 0x3b33, 0x34cd},
    {0x3800, 0xb800, 0x399a}, {0xb4cd, 0x2e66, 0x3c00}, {0x399a, 0x399a, 0x3266}, {0, 0xbb33, 0x3666},
};

static uint32_t pack(int x, int y, int z, int w)
{
    return ((uint32_t)x & 1023u) | (((uint32_t)y & 1023u) << 10) | (((uint32_t)z & 1023u) << 20) |
           (((uint32_t)w & 3u) << 30);
}

/* Signed packed normals (normalized: c / 511) and positions in units of
 * 1/4 (glScale), w = 1. */
static uint32_t normals_packed[8], normals_upacked[8];
/* Mesa's glArrayElement (and its list compiler) reads a signed packed
 * element as four doubles: room past the last one for that read. */
static uint32_t verts_packed[8 + 8], verts_upacked[8], colors_packed[8], colors_upacked[8];
static GLubyte colors_bgra[8][4];

static void make_arrays(void)
{
    static const int nrm[8][3] = {{-400, -50, 300}, {450, 0, 200}, {0, 100, 511}, {50, 450, 150},
                                  {250, -250, 350}, {-150, 50, 511}, {350, 350, 100}, {0, -450, 200}};
    for (int i = 0; i < 8; i++) {
        normals_packed[i] = pack(nrm[i][0], nrm[i][1], nrm[i][2], 0);
        /* unsigned: the same shapes moved into [0, 1023] (x, y >= 0 only) */
        normals_upacked[i] = pack(nrm[i][0] < 0 ? -nrm[i][0] : nrm[i][0], nrm[i][1] < 0 ? -nrm[i][1] : nrm[i][1],
                                  nrm[i][2], 1);
        int x = (int)(verts[i][0] * 4), y = (int)(verts[i][1] * 4);
        verts_packed[i] = pack(x, y, 0, 1);
        verts_upacked[i] = pack(x + 4, y + 4, 0, 1); /* drawn translated by -1 */
        colors_packed[i] = pack(100 * i - 300, 511 - 60 * i, 70 * i, i % 2 ? 1 : -2);
        colors_upacked[i] = pack(130 * i, 1023 - 120 * i, 300 + 90 * i, i % 4);
        colors_bgra[i][0] = (GLubyte)(30 * i);
        colors_bgra[i][1] = (GLubyte)(250 - 20 * i);
        colors_bgra[i][2] = (GLubyte)(200 - 25 * i);
        colors_bgra[i][3] = 255;
    }
}

/* Every other pixel of every other row: a quarter of the image, so that
 * each draw path gets an image of its own within DC_MAX values. */
static void sparse_image(dc_result *r, const char *what)
{
    for (int y = 0; y < DC_H; y += 2)
        for (int x = 0; x < DC_W; x += 2)
            dc_pixel(r, what, x, y);
    glClear(GL_COLOR_BUFFER_BIT);
}

/* Both strips by glDrawArrays and glDrawElements, then by glArrayElement
 * in glBegin/glEnd, then by a compiled list of each; an image after each
 * path. */
static void draw_all(dc_result *r, const char *what)
{
    static const GLubyte idx[4] = {4, 5, 6, 7};
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDrawElements(GL_TRIANGLE_STRIP, 4, GL_UNSIGNED_BYTE, idx);
    sparse_image(r, what);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 4; i++)
        glArrayElement(i);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 4; i < 8; i++)
        glArrayElement(i);
    glEnd();
    sparse_image(r, what);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDrawElements(GL_TRIANGLE_STRIP, 4, GL_UNSIGNED_BYTE, idx);
    glEndList();
    glCallList(list);
    glDeleteLists(list, 1);
    sparse_image(r, what);
    dc_error(r, what);
}

static void s_half(dc_result *r)
{
    t_lit_ortho(false);
    glVertexPointer(3, GL_HALF_FLOAT, 0, verts_half);
    dc_error(r, "glVertexPointer(GL_HALF_FLOAT)");
    glNormalPointer(GL_HALF_FLOAT, 0, normals_half);
    dc_error(r, "glNormalPointer(GL_HALF_FLOAT)");
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    draw_all(r, "half positions and normals");
    static const uint16_t colors_half[8][4] = {
        {0x3c00, 0, 0x3800, 0x3c00}, {0x3555, 0x3c00, 0, 0x3c00}, {0, 0x3800, 0x3c00, 0x3c00},
        {0x3800, 0x3800, 0x3555, 0x3c00}, {0x3c00, 0x3c00, 0, 0x3c00}, {0x2e66, 0x3b33, 0x3c00, 0x3c00},
        {0x3c00, 0x3555, 0x3555, 0x3c00}, {0, 0, 0x3c00, 0x3c00},
    };
    glEnable(GL_COLOR_MATERIAL);
    glColorPointer(4, GL_HALF_FLOAT, 0, colors_half);
    dc_error(r, "glColorPointer(GL_HALF_FLOAT)");
    glEnableClientState(GL_COLOR_ARRAY);
    draw_all(r, "half colours");
    glDisableClientState(GL_COLOR_ARRAY);
    glTexCoordPointer(2, GL_HALF_FLOAT, 0, verts_half);
    dc_error(r, "glTexCoordPointer(GL_HALF_FLOAT)");
    glFogCoordPointer(GL_HALF_FLOAT, 0, verts_half);
    dc_error(r, "glFogCoordPointer(GL_HALF_FLOAT)");
}

static void s_packed(dc_result *r)
{
    make_arrays();
    t_lit_ortho(false);
    glMatrixMode(GL_MODELVIEW);
    glScalef(0.25f, 0.25f, 1);
    glVertexPointer(4, GL_INT_2_10_10_10_REV, 0, verts_packed);
    dc_error(r, "glVertexPointer(GL_INT_2_10_10_10_REV)");
    glNormalPointer(GL_HALF_FLOAT, 0, normals_half);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    draw_all(r, "signed packed positions");
    glTranslatef(-4, -4, 0);
    glVertexPointer(4, GL_UNSIGNED_INT_2_10_10_10_REV, 0, verts_upacked);
    dc_error(r, "glVertexPointer(GL_UNSIGNED_INT_2_10_10_10_REV)");
    draw_all(r, "unsigned packed positions");
    /* Normals cannot be packed: glNormalPointer's size is 3. */
    glNormalPointer(GL_INT_2_10_10_10_REV, 0, normals_packed);
    dc_error(r, "glNormalPointer(GL_INT_2_10_10_10_REV)");
    glNormalPointer(GL_UNSIGNED_INT_2_10_10_10_REV, 0, normals_upacked);
    dc_error(r, "glNormalPointer(GL_UNSIGNED_INT_2_10_10_10_REV)");
    draw_all(r, "after the refused normals");
}

static void s_packed_colors(dc_result *r)
{
    make_arrays();
    t_lit_ortho(false);
    glVertexPointer(3, GL_FLOAT, 0, verts);
    glNormalPointer(GL_HALF_FLOAT, 0, normals_half);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnable(GL_COLOR_MATERIAL);
    glColorPointer(4, GL_UNSIGNED_INT_2_10_10_10_REV, 0, colors_upacked);
    dc_error(r, "glColorPointer(4, GL_UNSIGNED_INT_2_10_10_10_REV)");
    glEnableClientState(GL_COLOR_ARRAY);
    draw_all(r, "unsigned packed colours");
    glColorPointer(GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV, 0, colors_upacked);
    dc_error(r, "glColorPointer(GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV)");
    draw_all(r, "unsigned packed BGRA colours");
    /* A packed type takes size 4 (or GL_BGRA) only. */
    glColorPointer(3, GL_INT_2_10_10_10_REV, 0, colors_packed);
    dc_error(r, "glColorPointer(3, GL_INT_2_10_10_10_REV)");
    glVertexPointer(3, GL_UNSIGNED_INT_2_10_10_10_REV, 0, verts_upacked);
    dc_error(r, "glVertexPointer(3, GL_UNSIGNED_INT_2_10_10_10_REV)");
    glTexCoordPointer(4, GL_INT_2_10_10_10_REV, 0, verts_packed);
    dc_error(r, "glTexCoordPointer(4, GL_INT_2_10_10_10_REV)");
    draw_all(r, "after the refused pointers");
    /* Signed packed colours by the draws alone: glArrayElement and the
     * list compiler read them as doubles, colours far outside the range
     * where lighting.md promises parity. */
    static const GLubyte idx[4] = {4, 5, 6, 7};
    glColorPointer(4, GL_INT_2_10_10_10_REV, 0, colors_packed);
    dc_error(r, "glColorPointer(4, GL_INT_2_10_10_10_REV)");
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDrawElements(GL_TRIANGLE_STRIP, 4, GL_UNSIGNED_BYTE, idx);
    sparse_image(r, "signed packed colours");
    glColorPointer(GL_BGRA, GL_INT_2_10_10_10_REV, 0, colors_packed);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDrawElements(GL_TRIANGLE_STRIP, 4, GL_UNSIGNED_BYTE, idx);
    sparse_image(r, "signed packed BGRA colours");
    dc_error(r, "signed packed colours");
}

static void s_bgra(dc_result *r)
{
    make_arrays();
    t_lit_ortho(true);
    glVertexPointer(3, GL_FLOAT, 0, verts);
    glNormalPointer(GL_HALF_FLOAT, 0, normals_half);
    glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, colors_bgra);
    dc_error(r, "glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE)");
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    draw_all(r, "BGRA colours");
    /* GL_BGRA wants unsigned bytes or a packed type; a vertex array never
     * takes it. */
    glColorPointer(GL_BGRA, GL_FLOAT, 0, verts);
    dc_error(r, "glColorPointer(GL_BGRA, GL_FLOAT)");
    glVertexPointer(GL_BGRA, GL_FLOAT, 0, verts);
    dc_error(r, "glVertexPointer(GL_BGRA, GL_FLOAT)");
    glColorPointer(GL_BGRA, GL_DOUBLE, 0, verts);
    dc_error(r, "glColorPointer(GL_BGRA, GL_DOUBLE)");
    draw_all(r, "after the refused BGRA pointers");
    /* Secondary colours: size 4 and GL_BGRA, seen unlit with GL_COLOR_SUM. */
    glSecondaryColorPointer(4, GL_UNSIGNED_BYTE, 0, colors_bgra);
    dc_error(r, "glSecondaryColorPointer(4, GL_UNSIGNED_BYTE)");
    glSecondaryColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, colors_bgra);
    dc_error(r, "glSecondaryColorPointer(GL_BGRA, GL_UNSIGNED_BYTE)");
    glSecondaryColorPointer(GL_BGRA, GL_SHORT, 0, colors_bgra);
    dc_error(r, "glSecondaryColorPointer(GL_BGRA, GL_SHORT)");
    glSecondaryColorPointer(5, GL_UNSIGNED_BYTE, 0, colors_bgra);
    dc_error(r, "glSecondaryColorPointer(5, GL_UNSIGNED_BYTE)");
    glDisable(GL_LIGHTING);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.1f, 0.2f, 0.1f);
    glEnable(GL_COLOR_SUM);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    draw_all(r, "BGRA secondary colours, unlit");
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
}

int main(int argc, char **argv)
{
    dc_only = argc > 1 ? argv[1] : NULL;
    int bad = 0;
    bad += dc_compare("half floats", s_half);
    bad += dc_compare("packed 2_10_10_10 positions", s_packed);
    bad += dc_compare("packed 2_10_10_10 colours", s_packed_colors);
    bad += dc_compare("BGRA", s_bgra);
    return bad ? 1 : 0;
}
