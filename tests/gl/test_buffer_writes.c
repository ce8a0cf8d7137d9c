/* Every way a program can write a buffer object's data, followed by a lit
 * draw from it: litgl lights from its copy of the buffer, which must hold
 * what the backend holds, so each draw is compared with Mesa's per vertex.
 *
 * The buffer starts with the sphere's positions and wrong normals (all
 * +z); each case writes the right ones (or others) a different way:
 * glMapBufferRange (invalidating the range, and with an explicit flush),
 * glCopyBufferSubData from another buffer, and two writes litgl never sees
 * as commands: glClearBufferSubData (GL 4.3, looked up through
 * OSMesaGetProcAddress) and glReadPixels into the buffer bound as the
 * pixel-pack buffer.  The cases litgl handles run first: the two others
 * make litgl read buffers back before every lit draw from then on. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/litgl.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

#define TOL (2.0 / 255.0)

static t_mesh mesh;

static const void *at(size_t bytes) { return (const void *)(uintptr_t)bytes; }
static size_t normals_at(void) { return mesh.nverts * 3 * sizeof(float); }

/* The buffer, bound to GL_ARRAY_BUFFER: positions, then +z normals. */
static GLuint sphere_buffer(void)
{
    size_t n = mesh.nverts;
    float *d = malloc((n * 6 + 1) * sizeof(float));
    memcpy(d, mesh.pos, n * 3 * sizeof(float));
    for (size_t v = 0; v < n; v++)
        t_set4(d + 3 * n + 3 * v, 0, 0, 1, 0); /* writes a 4th float: d has room past the last */
    GLuint name;
    glGenBuffers(1, &name);
    glBindBuffer(GL_ARRAY_BUFFER, name);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)((n * 6 + 1) * sizeof(float)), d, GL_DYNAMIC_DRAW);
    free(d);
    return name;
}

static void draw(void)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, at(0));
    glNormalPointer(GL_FLOAT, 0, at(normals_at()));
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
}

static void lit_view(void)
{
    t_lit_view();
    GLfloat pos[4] = {1, 2, 3, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
}

static void s_map_range(void *u)
{
    bool explicit_flush = u != NULL;
    lit_view();
    sphere_buffer();
    GLbitfield access = GL_MAP_WRITE_BIT | (explicit_flush ? GL_MAP_FLUSH_EXPLICIT_BIT : GL_MAP_INVALIDATE_RANGE_BIT);
    GLsizeiptr bytes = (GLsizeiptr)normals_at();
    float *p = glMapBufferRange(GL_ARRAY_BUFFER, (GLintptr)normals_at(), bytes, access);
    if (p) {
        memcpy(p, mesh.nrm, (size_t)bytes);
        if (explicit_flush)
            glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, bytes);
        glUnmapBuffer(GL_ARRAY_BUFFER);
    }
    draw();
}

static void s_copy(void *u)
{
    (void)u;
    lit_view();
    GLuint target = sphere_buffer(), source;
    glGenBuffers(1, &source);
    glBindBuffer(GL_COPY_READ_BUFFER, source);
    glBufferData(GL_COPY_READ_BUFFER, (GLsizeiptr)normals_at(), mesh.nrm, GL_STATIC_DRAW);
    glBindBuffer(GL_COPY_WRITE_BUFFER, target);
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, (GLintptr)normals_at(),
                        (GLsizeiptr)normals_at());
    glBindBuffer(GL_ARRAY_BUFFER, target);
    draw();
}

static void s_clear(void *u)
{
    (void)u;
    lit_view();
    sphere_buffer();
    PFNGLCLEARBUFFERSUBDATAPROC clear = (PFNGLCLEARBUFFERSUBDATAPROC)OSMesaGetProcAddress("glClearBufferSubData");
    static const float component = 0.6f; /* every normal of the first half becomes (0.6, 0.6, 0.6) */
    T_CHECK(clear != NULL, "the backend has no glClearBufferSubData");
    if (clear)
        clear(GL_ARRAY_BUFFER, GL_R32F, (GLintptr)normals_at(), (GLsizeiptr)(3 * sizeof(float) * (mesh.nverts / 2)),
              GL_RED, GL_FLOAT, &component);
    draw();
}

/* The first row of the framebuffer, cleared to a colour, read as float
 * RGB into the normals of the first vertices. */
static void s_pack(void *u)
{
    (void)u;
    lit_view();
    GLuint name = sphere_buffer();
    glClearColor(0, 0.6f, 0.8f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, name);
    glReadPixels(0, 0, 64, 1, GL_RGB, GL_FLOAT, (void *)(uintptr_t)normals_at());
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glClearColor(0, 0, 0, 0);
    draw();
}

static void check(const char *name, void (*fn)(void *), void *u)
{
    t_feedback mesa, ours;
    bool ok = t_feedback_run(fn, u, true, &mesa);
    long long before = t_lit_vertices();
    ok = t_feedback_run(fn, u, false, &ours) && ok;
    T_CHECK(ok && t_lit_vertices() > before, "%s: not lit by litgl", name);
    double d = t_feedback_compare(&ours, &mesa);
    T_CHECK(d >= 0 && d <= TOL, "%s: litgl vs Mesa %.4f", name, d);
    printf("  %-56s max |litgl - Mesa| %.2f/255\n", name, d * 255);
    t_feedback_free(&mesa);
    t_feedback_free(&ours);
}

int main(void)
{
    t_mesh_sphere(&mesh, 12, 8);
    T_CHECK(mesh.nverts >= 64, "the pack case writes 64 normals: the mesh has %zu vertices", mesh.nverts);
    static int explicit_flush;
    check("glMapBufferRange (invalidate range) then draw", s_map_range, NULL);
    check("glMapBufferRange (explicit flush) then draw", s_map_range, &explicit_flush);
    check("glCopyBufferSubData then draw", s_copy, NULL);
    /* litgl sees neither of these as commands */
    check("glClearBufferSubData (through GetProcAddress) then draw", s_clear, NULL);
    check("glReadPixels into a pixel-pack buffer then draw", s_pack, NULL);
    t_mesh_free(&mesh);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
