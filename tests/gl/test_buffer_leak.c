/* litgl keeps a copy of every buffer object's data (to light from it);
 * destroying the context must free every copy.  Found missing by the
 * mutation pass: with the first buffer's copy never freed
 * (src/vertex/buffers.c, lgl_buffer_table_unref) every test passed, the
 * leak only LeakSanitizer would see.  Here the heap itself is weighed
 * (glibc's mallinfo2, mmapped blocks included) around a context whose
 * buffers hold 8 MiB: less than 1 MiB may stay.  Under a sanitizer's
 * allocator mallinfo2 sees nothing: the test skips, and LeakSanitizer
 * does the weighing there. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>

#include "harness.h"

static size_t heap_bytes(void)
{
    struct mallinfo2 m = mallinfo2();
    return m.uordblks + m.hblkhd;
}

/* A context with two buffers of 4 MiB each (litgl copies both), then
 * destroyed. */
static void buffers_in_a_context(void)
{
    void *ctx = t_context_open(16, 16);
    GLuint b[2];
    glGenBuffers(2, b);
    size_t n = 4u << 20;
    unsigned char *data = calloc(1, n);
    for (int k = 0; k < 2; k++) {
        glBindBuffer(GL_ARRAY_BUFFER, b[k]);
        glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)n, data, GL_STATIC_DRAW);
    }
    free(data);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    t_context_close(ctx);
}

int main(void)
{
    buffers_in_a_context(); /* Mesa's and litgl's one-time allocations */
    size_t before = heap_bytes();
    if (before == 0) {
        printf("SKIP: mallinfo2 does not see this allocator\n");
        return 77;
    }
    buffers_in_a_context();
    size_t after = heap_bytes();
    long long kept = (long long)after - (long long)before;
    printf("heap %zu -> %zu bytes (%lld kept)\n", before, after, kept);
    if (kept >= (1 << 20)) {
        fprintf(stderr, "FAIL: %lld bytes stay allocated after the context is destroyed\n", kept);
        return 1;
    }
    printf("ok\n");
    return 0;
}
