/* Image commands compiled into a display list while a pixel-unpack buffer
 * is bound: GL reads the pixel data from the buffer when the list is
 * compiled, so the list draws what the buffer held then, whatever buffer
 * is bound (or what it holds) when the list is called.  Each command is
 * compiled from one buffer, the buffer is then rewritten and another one
 * bound, the list is called: the framebuffer, the texture, the stipple and
 * the errors are compared with Mesa's own lists (LITGL_BYPASS).
 *
 * Mesa's own lists do not read glCompressedTexImage* data from the buffer
 * (its list compiler copies from the offset as if it were an address, and
 * crashes): Mesa's reference there is the same command executed outside a
 * list, from the same buffer contents. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/litgl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

enum { W = 48, H = 32, IMAGE = 64, BITMAP = 1024, STIPPLE = 2048, TEXTURE = 2304, COMPRESSED = 2368, BYTES = 4096 };

typedef struct result {
    unsigned char pixels[W * H * 4];
    unsigned char texture[4 * 4 * 4], compressed[4 * 4 * 4];
    GLubyte stipple[128];
    GLenum errors[4];
} result;

static void *at(size_t bytes) { return (void *)(uintptr_t)bytes; }

/* The buffer's bytes: pattern `seed` everywhere, so two seeds differ at
 * every image the list reads. */
static void fill(unsigned char *d, int seed)
{
    for (int i = 0; i < BYTES; i++)
        d[i] = (unsigned char)(i * 7 + seed * 101 + (i >> 5) * 13);
    /* one DXT1 block: two colours, then the 2-bit indices */
    static const unsigned char block[2][8] = {{0x00, 0xf8, 0x1f, 0x00, 0x1b, 0xe4, 0x1b, 0xe4},
                                              {0xe0, 0x07, 0xff, 0xff, 0x55, 0xaa, 0x00, 0xff}};
    memcpy(d + COMPRESSED, block[seed & 1], 8);
}

static GLuint pixel_buffer(int seed)
{
    unsigned char *d = malloc(BYTES);
    fill(d, seed);
    GLuint name;
    glGenBuffers(1, &name);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, name);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, BYTES, d, GL_STATIC_DRAW);
    free(d);
    return name;
}

static void compressed(void)
{
    glCompressedTexImage2D(GL_TEXTURE_2D, 1, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, at(COMPRESSED));
}

static void compile(GLuint list, bool mesa)
{
    if (mesa)
        compressed();
    glNewList(list, GL_COMPILE);
    glRasterPos2i(2, 2);
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, at(IMAGE));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); /* executed now: client state, not compiled */
    glRasterPos2i(20, 2);
    glColor3f(1, 1, 0);
    glBitmap(16, 8, 0, 0, 0, 0, at(BITMAP));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPolygonStipple(at(STIPPLE));
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, at(TEXTURE));
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, at(IMAGE + 200));
    if (!mesa)
        compressed();
    glEndList();
}

static void run(bool mesa, result *r)
{
    void *ctx = t_context_open(W, H);
    litglParameteri(LITGL_BYPASS, mesa ? GL_TRUE : GL_FALSE);
    memset(r, 0, sizeof *r);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    GLuint first = pixel_buffer(1);
    GLuint list = glGenLists(2);
    compile(list, mesa);
    r->errors[0] = glGetError();
    /* The buffer changes and another one is bound before the call. */
    unsigned char *d = malloc(BYTES);
    fill(d, 2);
    glBufferSubData(GL_PIXEL_UNPACK_BUFFER, 0, BYTES, d);
    free(d);
    pixel_buffer(3);
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(list);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glEnable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glTexCoord2f(0, 0), glVertex2f(2, 12);
    glTexCoord2f(1, 0), glVertex2f(18, 12);
    glTexCoord2f(1, 1), glVertex2f(18, 28);
    glTexCoord2f(0, 1), glVertex2f(2, 28);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(0, 0.5f, 1);
    glRecti(24, 12, 46, 30);
    glDisable(GL_POLYGON_STIPPLE);
    r->errors[1] = glGetError();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, r->pixels);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, r->texture);
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, r->compressed);
    glGetPolygonStipple(r->stipple);
    /* Reading past the buffer's end while compiling. */
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, first);
    glNewList(list + 1, GL_COMPILE);
    glDrawPixels(64, 64, GL_RGBA, GL_UNSIGNED_BYTE, at(IMAGE));
    glEndList();
    r->errors[2] = glGetError();
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glCallList(list + 1);
    r->errors[3] = glGetError();
    litglParameteri(LITGL_BYPASS, GL_FALSE);
    t_context_close(ctx);
}

int main(void)
{
    static result mesa, ours;
    run(true, &mesa);
    run(false, &ours);
    int differ = 0;
    for (size_t i = 0; i < sizeof ours.pixels; i++)
        differ += ours.pixels[i] != mesa.pixels[i];
    T_CHECK(differ == 0, "the list's images: %d framebuffer bytes differ from Mesa's", differ);
    T_CHECK(memcmp(ours.texture, mesa.texture, sizeof ours.texture) == 0, "glTexImage2D/glTexSubImage2D texture");
    T_CHECK(memcmp(ours.compressed, mesa.compressed, sizeof ours.compressed) == 0, "glCompressedTexImage2D texture");
    T_CHECK(memcmp(ours.stipple, mesa.stipple, sizeof ours.stipple) == 0, "glPolygonStipple");
    for (int k = 0; k < 3; k++)
        T_CHECK(ours.errors[k] == mesa.errors[k], "error %d: litgl 0x%x, Mesa 0x%x", k, ours.errors[k],
                mesa.errors[k]);
    /* The command refused at compile time is not in the list.  Mesa records
     * it without its image and reports GL_OUT_OF_MEMORY when the list runs:
     * a departure (no memory ran out), not followed. */
    T_CHECK(ours.errors[2] == GL_INVALID_OPERATION && ours.errors[3] == GL_NO_ERROR,
            "past the buffer's end: litgl 0x%x at compile, 0x%x at the call", ours.errors[2], ours.errors[3]);
    /* The images must show up, or the comparison proves nothing. */
    int drawn = 0;
    for (size_t i = 0; i < sizeof mesa.pixels; i += 4)
        drawn += mesa.pixels[i] != 51 || mesa.pixels[i + 1] != 51 || mesa.pixels[i + 2] != 51;
    T_CHECK(drawn > 100, "Mesa drew only %d pixels of the list", drawn);
    printf("  list compiled from a pixel-unpack buffer: %d of %zu framebuffer bytes differ from Mesa (%d pixels "
           "drawn); errors Mesa 0x%x 0x%x 0x%x 0x%x\n",
           differ, sizeof ours.pixels, drawn, mesa.errors[0], mesa.errors[1], mesa.errors[2], mesa.errors[3]);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
