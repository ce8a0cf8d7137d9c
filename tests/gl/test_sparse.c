/* Lit glDrawElements whose indices span far more vertices than they
 * reference: litgl must light only the referenced vertices (no read of the
 * vertices in between, no scratch for the whole range) and draw what Mesa
 * draws, compared per vertex in feedback with Mesa's own lighting.
 *
 * - {0, 1, 2, 0, 1, 5000} on arrays where only vertices 0-2 and 5000 are
 *   readable memory (the pages in between are PROT_NONE): reading the
 *   whole [0, 5000] range faults.
 * - an index of 0xffffffff: Mesa (llvmpipe) draws it (its byte offset
 *   wraps at 2^32 and an element that would cross 2^32 reads as zeros);
 *   asking for scratch for 2^32 vertices would drop the draw with
 *   GL_OUT_OF_MEMORY.
 * - the same through a triangle strip, unsigned short indices, colour
 *   material from a colour array and texture coordinates. */
#define _DEFAULT_SOURCE 1
#define GL_GLEXT_PROTOTYPES 1
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "sources_util.h"

enum { FAR = 5000, STRIDE = 40 }; /* position 3, normal 3, colour 4 floats */

/* Interleaved vertices 0-2 and FAR in an mmap'd block whose pages between
 * them cannot be read. */
static unsigned char *block;
static size_t block_size;

static void put_vertex(unsigned char *at, float x, float y, float nx, float ny, float nz, float r)
{
    float v[10] = {x, y, 0, nx, ny, nz, r, 0.5f, 1 - r, 1};
    memcpy(at, v, sizeof v);
}

static bool guarded_block(void)
{
    size_t page = (size_t)sysconf(_SC_PAGESIZE);
    size_t far_at = (size_t)FAR * STRIDE;
    block_size = (far_at / page + 2) * page;
    block = mmap(NULL, block_size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (block == MAP_FAILED)
        return false;
    put_vertex(block, -2, -2, 0, 0, 1, 0.1f);
    put_vertex(block + STRIDE, 2, -2, 0.6f, 0, 0.8f, 0.5f);
    put_vertex(block + 2 * STRIDE, 0, 2, 0, 0.6f, 0.8f, 0.9f);
    put_vertex(block + far_at, 1, 1.5f, -0.6f, 0, 0.8f, 0.3f);
    /* everything from the page after vertex 2 to the page before FAR */
    size_t lo = page, hi = far_at / page * page;
    return hi <= lo || mprotect(block + lo, hi - lo, PROT_NONE) == 0;
}

static void interleaved_arrays(bool normals, bool colors)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, STRIDE, block);
    if (normals) {
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, STRIDE, block + 12);
    }
    if (colors) {
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(4, GL_FLOAT, STRIDE, block + 24);
        su_color_material();
    }
}

static void s_guarded_triangles(void *u)
{
    (void)u;
    su_view();
    interleaved_arrays(true, true);
    static const GLuint idx[6] = {0, 1, 2, 0, 1, FAR};
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, idx);
}

static void s_guarded_strip_ushort(void *u)
{
    (void)u;
    su_view();
    interleaved_arrays(true, false);
    static const GLushort idx[4] = {FAR, 0, 1, 2};
    glDrawElements(GL_TRIANGLE_STRIP, 4, GL_UNSIGNED_SHORT, idx);
}

/* An index of 0xffffffff into an ordinary 3-vertex array. */
static const GLfloat small_pos[9] = {-2, -2, 0, 2, -2, 0, 0, 2, 0};
static const GLfloat small_nrm[9] = {0, 0, 1, 0.6f, 0, 0.8f, 0, 0.6f, 0.8f};
static const GLfloat small_tex[6] = {0, 0, 1, 0, 0.5f, 1};

static void s_index_max(void *u)
{
    bool with_arrays = u != NULL;
    su_view();
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, small_pos);
    if (with_arrays) {
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, 0, small_nrm);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, small_tex);
    }
    static const GLuint idx[6] = {0, 1, 2, 0, 1, 0xffffffffu};
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, idx);
}

/* su_parity, and litgl lit no more vertices than the draw references. */
static void sparse_parity(const char *name, void (*fn)(void *), void *user, long long referenced)
{
    long long before = t_lit_vertices();
    su_parity(name, fn, user);
    long long lit = t_lit_vertices() - before;
    T_CHECK(lit <= referenced, "%s: litgl lit %lld vertices for %lld indices", name, lit, referenced);
}

int main(void)
{
    if (!guarded_block()) {
        fprintf(stderr, "cannot map the guarded block\n");
        return 1;
    }
    sparse_parity("triangles {0,1,2,0,1,5000}, guarded pages", s_guarded_triangles, NULL, 6);
    sparse_parity("strip {5000,0,1,2} (ushort), guarded pages", s_guarded_strip_ushort, NULL, 4);
    sparse_parity("index 0xffffffff, vertex array only", s_index_max, NULL, 6);
    sparse_parity("index 0xffffffff, normal and texcoord arrays", s_index_max, (void *)1, 6);
    munmap(block, block_size);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
