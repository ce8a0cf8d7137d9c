/* The array vertex sources, each lit by litgl and compared per vertex
 * with Mesa's own lighting (GL_FEEDBACK): glInterleavedArrays in all 14
 * formats, glDrawRangeElements, glMultiDrawArrays, glMultiDrawElements,
 * draws between glLockArraysEXT and glUnlockArraysEXT, the
 * EXT_vertex_array pointer forms; buffer objects holding positions, normals,
 * colours and indices (glBufferData, glBufferSubData, glMapBuffer, in
 * display lists); errors against Mesa's answers. */
#define GL_GLEXT_PROTOTYPES 1
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/litgl.h>

#include "sources_util.h"

static t_mesh mesh;

/* ---- glInterleavedArrays ---- */

typedef struct layout {
    GLenum format;
    const char *name;
    int tex, color, vertex; /* components, 0 absent */
    bool normal, color_ub;
} layout;

static const layout layouts[] = {
    {GL_V2F, "GL_V2F", 0, 0, 2, false, false},
    {GL_V3F, "GL_V3F", 0, 0, 3, false, false},
    {GL_C4UB_V2F, "GL_C4UB_V2F", 0, 4, 2, false, true},
    {GL_C4UB_V3F, "GL_C4UB_V3F", 0, 4, 3, false, true},
    {GL_C3F_V3F, "GL_C3F_V3F", 0, 3, 3, false, false},
    {GL_N3F_V3F, "GL_N3F_V3F", 0, 0, 3, true, false},
    {GL_C4F_N3F_V3F, "GL_C4F_N3F_V3F", 0, 4, 3, true, false},
    {GL_T2F_V3F, "GL_T2F_V3F", 2, 0, 3, false, false},
    {GL_T4F_V4F, "GL_T4F_V4F", 4, 0, 4, false, false},
    {GL_T2F_C4UB_V3F, "GL_T2F_C4UB_V3F", 2, 4, 3, false, true},
    {GL_T2F_C3F_V3F, "GL_T2F_C3F_V3F", 2, 3, 3, false, false},
    {GL_T2F_N3F_V3F, "GL_T2F_N3F_V3F", 2, 0, 3, true, false},
    {GL_T2F_C4F_N3F_V3F, "GL_T2F_C4F_N3F_V3F", 2, 4, 3, true, false},
    {GL_T4F_C4F_N3F_V4F, "GL_T4F_C4F_N3F_V4F", 4, 4, 4, true, false},
};

typedef struct packed {
    const layout *l;
    unsigned char *data;
    GLsizei stride; /* 0: tightly packed (the format's own size) */
    size_t elem;    /* bytes per element as written */
} packed;

static void put_floats(unsigned char **p, const float *v, int n)
{
    memcpy(*p, v, (size_t)n * sizeof(float));
    *p += (size_t)n * sizeof(float);
}

/* The sphere in the layout's order: texture, colour, normal, vertex;
 * `pad` bytes after each element when an explicit stride is used. */
static void pack(packed *pk, const layout *l, size_t pad)
{
    size_t elem = (size_t)(l->tex + l->vertex + (l->normal ? 3 : 0)) * sizeof(float);
    elem += l->color_ub ? 4 : (size_t)l->color * sizeof(float);
    pk->l = l;
    pk->elem = elem + pad;
    pk->stride = pad ? (GLsizei)(elem + pad) : 0;
    pk->data = calloc(mesh.nverts, pk->elem);
    for (size_t v = 0; v < mesh.nverts; v++) {
        unsigned char *p = pk->data + v * pk->elem;
        const float *pos = mesh.pos + 3 * v, *col = mesh.col + 4 * v;
        float tex[4] = {pos[0], pos[1], 0.5f, 1}, p4[4] = {pos[0], pos[1], pos[2], 1};
        put_floats(&p, tex, l->tex);
        if (l->color_ub) {
            for (int k = 0; k < 4; k++)
                *p++ = (unsigned char)lrintf(col[k] * 255.0f);
        } else {
            put_floats(&p, col, l->color);
        }
        if (l->normal)
            put_floats(&p, mesh.nrm + 3 * v, 3);
        put_floats(&p, p4, l->vertex);
    }
}

static void s_interleaved(void *u)
{
    const packed *pk = u;
    su_view();
    su_color_material();
    glNormal3f(0.3f, 0.4f, 0.866f);
    glColor4f(0.9f, 0.5f, 0.2f, 1);
    /* Arrays the format must switch off: litgl must not keep reading them. */
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, mesh.col);
    glNormalPointer(GL_FLOAT, 0, mesh.pos);
    glInterleavedArrays(pk->l->format, pk->stride, pk->data);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
}

static void check_interleaved(void)
{
    for (size_t i = 0; i < sizeof layouts / sizeof layouts[0]; i++)
        for (size_t pad = 0; pad <= 8; pad += 8) {
            packed pk;
            pack(&pk, &layouts[i], pad);
            char name[64];
            snprintf(name, sizeof name, "glInterleavedArrays %s%s", layouts[i].name, pad ? " stride+8" : "");
            su_parity(name, s_interleaved, &pk);
            free(pk.data);
        }
}

/* ---- range and multi draws ---- */

static void sphere_arrays(bool color)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.pos);
    glNormalPointer(GL_FLOAT, 0, mesh.nrm);
    if (color) {
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(4, GL_FLOAT, 0, mesh.col);
    }
}

static void s_draw_range(void *u)
{
    (void)u;
    su_view();
    su_color_material();
    sphere_arrays(true);
    size_t half = mesh.nindices / 6 * 3;
    unsigned lo = UINT32_MAX, hi = 0;
    for (size_t k = 0; k < half; k++) {
        lo = mesh.idx[k] < lo ? mesh.idx[k] : lo;
        hi = mesh.idx[k] > hi ? mesh.idx[k] : hi;
    }
    glDrawRangeElements(GL_TRIANGLES, lo, hi, (GLsizei)half, GL_UNSIGNED_INT, mesh.idx);
    glTranslatef(0.4f, 0, 0);
    glDrawRangeElementsEXT(GL_TRIANGLES, 0, (GLuint)mesh.nverts - 1, (GLsizei)(mesh.nindices - half),
                           GL_UNSIGNED_INT, mesh.idx + half);
}

/* The sphere's rows as triangle strips, for the multi-draws. */
typedef struct strips {
    int rows;
    GLint *first;
    GLsizei *count;
    unsigned short *idx;
    const void **idx_ptr;
    float *pos, *nrm, *col;
} strips;

static void strips_build(strips *s, int slices, int stacks)
{
    memset(s, 0, sizeof *s);
    s->rows = stacks;
    size_t per = (size_t)(slices + 1) * 2, n = per * (size_t)stacks;
    s->first = calloc((size_t)stacks, sizeof *s->first);
    s->count = calloc((size_t)stacks, sizeof *s->count);
    s->idx = calloc(n, sizeof *s->idx);
    s->idx_ptr = calloc((size_t)stacks, sizeof *s->idx_ptr);
    s->pos = calloc(n * 3, sizeof(float));
    s->nrm = calloc(n * 3, sizeof(float));
    s->col = calloc(n * 4, sizeof(float));
    for (int j = 0; j < stacks; j++) {
        s->first[j] = (GLint)(per * (size_t)j);
        s->count[j] = (GLsizei)per;
        s->idx_ptr[j] = s->idx + per * (size_t)j;
        for (int i = 0; i <= slices; i++)
            for (int k = 0; k < 2; k++) {
                size_t at = per * (size_t)j + (size_t)(2 * i + k);
                unsigned v = (unsigned)((j + k) * (slices + 1) + i);
                s->idx[at] = (unsigned short)v;
                memcpy(s->pos + 3 * at, mesh.pos + 3 * v, 3 * sizeof(float));
                memcpy(s->nrm + 3 * at, mesh.nrm + 3 * v, 3 * sizeof(float));
                memcpy(s->col + 4 * at, mesh.col + 4 * v, 4 * sizeof(float));
            }
    }
}

static void strips_free(strips *s)
{
    free(s->first);
    free(s->count);
    free(s->idx);
    free(s->idx_ptr);
    free(s->pos);
    free(s->nrm);
    free(s->col);
}

static strips rows;

static void s_multi_draw_arrays(void *u)
{
    (void)u;
    su_view();
    su_color_material();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, rows.pos);
    glNormalPointer(GL_FLOAT, 0, rows.nrm);
    glColorPointer(4, GL_FLOAT, 0, rows.col);
    glMultiDrawArrays(GL_TRIANGLE_STRIP, rows.first, rows.count, rows.rows);
    glTranslatef(0.5f, 0.2f, 0);
    glMultiDrawArraysEXT(GL_TRIANGLE_STRIP, rows.first, rows.count, rows.rows / 2);
}

static void s_multi_draw_elements(void *u)
{
    (void)u;
    su_view();
    su_color_material();
    sphere_arrays(true);
    glMultiDrawElements(GL_TRIANGLE_STRIP, rows.count, GL_UNSIGNED_SHORT, rows.idx_ptr, rows.rows);
    glTranslatef(-0.5f, 0.2f, 0);
    glMultiDrawElementsEXT(GL_TRIANGLE_STRIP, rows.count, GL_UNSIGNED_SHORT, rows.idx_ptr + 2, rows.rows - 2);
}

/* Draws between glLockArraysEXT and glUnlockArraysEXT, with the
 * material changed between them. */
static void s_locked(void *u)
{
    (void)u;
    su_view();
    sphere_arrays(false);
    glLockArraysEXT(0, (GLsizei)mesh.nverts);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
    GLfloat green[4] = {0.1f, 0.8f, 0.3f, 1};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
    glTranslatef(0.7f, -0.3f, 0);
    glDrawArrays(GL_POINTS, 0, (GLsizei)mesh.nverts);
    glUnlockArraysEXT();
    glTranslatef(-1.4f, 0, 0);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
}

/* EXT_vertex_array's pointer forms set the same arrays. */
static void s_ext_pointers(void *u)
{
    (void)u;
    su_view();
    su_color_material();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    GLsizei n = (GLsizei)mesh.nverts;
    glVertexPointerEXT(3, GL_FLOAT, 0, n, mesh.pos);
    glNormalPointerEXT(GL_FLOAT, 0, n, mesh.nrm);
    glColorPointerEXT(4, GL_FLOAT, 0, n, mesh.col);
    glTexCoordPointerEXT(3, GL_FLOAT, 0, n, mesh.pos);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
}

/* The first triangles of the sphere whose indices all fit a byte, as
 * GL_UNSIGNED_BYTE indices and as GL_UNSIGNED_SHORT indices at an odd
 * address (GL asks no alignment of client indices; litgl reads them for
 * the range it lights and hands the backend). */
static void s_small_indices(void *u)
{
    (void)u;
    su_view();
    su_color_material();
    sphere_arrays(true);
    size_t n = 0;
    while (n + 3 <= mesh.nindices && mesh.idx[n] < 256 && mesh.idx[n + 1] < 256 && mesh.idx[n + 2] < 256)
        n += 3;
    size_t odd = n | 1; /* malloc's block is aligned: an odd offset is not */
    unsigned char *bytes = malloc(odd + 2 * n);
    for (size_t k = 0; k < n; k++) {
        bytes[k] = (unsigned char)mesh.idx[k];
        unsigned short v = (unsigned short)mesh.idx[k];
        memcpy(bytes + odd + 2 * k, &v, 2);
    }
    glDrawElements(GL_TRIANGLES, (GLsizei)n, GL_UNSIGNED_BYTE, bytes);
    glTranslatef(0.5f, -0.3f, 0);
    glDrawElements(GL_TRIANGLES, (GLsizei)n, GL_UNSIGNED_SHORT, bytes + odd);
    free(bytes);
}

static void check_draws(void)
{
    su_parity("byte indices, unaligned short indices", s_small_indices, NULL);
    su_parity("glDrawRangeElements(+EXT)", s_draw_range, NULL);
    su_parity("glMultiDrawArrays(+EXT), strips", s_multi_draw_arrays, NULL);
    su_parity("glMultiDrawElements(+EXT), strips", s_multi_draw_elements, NULL);
    su_parity("draws between glLock/UnlockArraysEXT", s_locked, NULL);
    su_parity("glVertex/Normal/ColorPointerEXT", s_ext_pointers, NULL);
}

/* ---- buffer objects ---- */

/* Positions, normals and colours in three buffers, indices in an element
 * buffer, colour material on. */
static void s_vbo_mesh(void *u)
{
    (void)u;
    su_view();
    su_color_material();
    GLuint b[4];
    glGenBuffers(4, b);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(mesh.nverts * 3 * sizeof(float)), mesh.pos, GL_STATIC_DRAW);
    glVertexPointer(3, GL_FLOAT, 0, NULL);
    glBindBuffer(GL_ARRAY_BUFFER, b[1]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(mesh.nverts * 3 * sizeof(float)), mesh.nrm, GL_STATIC_DRAW);
    glNormalPointer(GL_FLOAT, 0, NULL);
    glBindBuffer(GL_ARRAY_BUFFER, b[2]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(mesh.nverts * 4 * sizeof(float)), mesh.col, GL_STATIC_DRAW);
    glColorPointer(4, GL_FLOAT, 0, NULL);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[3]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(mesh.nindices * sizeof(unsigned)), mesh.idx,
                 GL_STATIC_DRAW);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, NULL);
    /* Half the mesh again, from an offset into the element buffer. */
    glTranslatef(0.6f, 0.3f, 0);
    size_t half = mesh.nindices / 6 * 3;
    glDrawRangeElements(GL_TRIANGLES, 0, (GLuint)mesh.nverts - 1, (GLsizei)half, GL_UNSIGNED_INT,
                        (const void *)(half * sizeof(unsigned)));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDeleteBuffers(4, b);
}

/* One interleaved buffer through glInterleavedArrays with an offset;
 * then glBufferSubData and a write through glMapBuffer change it. */
static void s_vbo_interleaved_updates(void *u)
{
    (void)u;
    su_view();
    su_color_material();
    packed pk;
    pack(&pk, &layouts[12], 0); /* GL_T2F_C4F_N3F_V3F */
    size_t bytes = mesh.nverts * pk.elem;
    GLuint b;
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(bytes + 64), NULL, GL_DYNAMIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 64, (GLsizeiptr)bytes, pk.data);
    glInterleavedArrays(GL_T2F_C4F_N3F_V3F, 0, (const void *)64);
    glDrawArrays(GL_POINTS, 0, (GLsizei)mesh.nverts);
    /* The colours of the first half of the vertices become one colour. */
    float red[4] = {0.9f, 0.1f, 0.1f, 1};
    for (size_t v = 0; v < mesh.nverts / 2; v++)
        glBufferSubData(GL_ARRAY_BUFFER, (GLintptr)(64 + v * pk.elem + 8), 16, red);
    glTranslatef(0.5f, 0, 0);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
    /* Normals rotated a quarter turn about z, written through a mapping. */
    unsigned char *m = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (m) {
        for (size_t v = 0; v < mesh.nverts; v++) {
            const float *n = mesh.nrm + 3 * v;
            float r[3] = {-n[1], n[0], n[2]};
            memcpy(m + 64 + v * pk.elem + 24, r, sizeof r);
        }
        glUnmapBuffer(GL_ARRAY_BUFFER);
    }
    glTranslatef(-1.0f, 0, 0);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &b);
    free(pk.data);
}

/* Arrays in buffers dereferenced when a list is compiled: what the list
 * draws is the data of compile time. */
static void s_vbo_display_list(void *u)
{
    (void)u;
    su_view();
    GLuint b[2];
    glGenBuffers(2, b);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(mesh.nverts * 6 * sizeof(float)), NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)(mesh.nverts * 3 * sizeof(float)), mesh.pos);
    glBufferSubData(GL_ARRAY_BUFFER, (GLintptr)(mesh.nverts * 3 * sizeof(float)),
                    (GLsizeiptr)(mesh.nverts * 3 * sizeof(float)), mesh.nrm);
    glVertexPointer(3, GL_FLOAT, 0, NULL);
    glNormalPointer(GL_FLOAT, 0, (const void *)(mesh.nverts * 3 * sizeof(float)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(mesh.nindices * sizeof(unsigned)), mesh.idx,
                 GL_STATIC_DRAW);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNewList(7, GL_COMPILE);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, NULL);
    glEndList();
    float *half = malloc(mesh.nverts * 3 * sizeof(float));
    for (size_t i = 0; i < mesh.nverts * 3; i++)
        half[i] = 0.5f * mesh.pos[i];
    glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)(mesh.nverts * 3 * sizeof(float)), half);
    free(half);
    glCallList(7);
    glTranslatef(0.8f, 0, 0);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, NULL); /* the new positions */
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDeleteBuffers(2, b);
}

/* Client-memory arrays drawn while a buffer is bound (their pointers were
 * given with none), and glArrayElement from a buffer; through the
 * ARB_vertex_buffer_object names. */
static void s_vbo_mixed(void *u)
{
    (void)u;
    su_view();
    su_color_material();
    sphere_arrays(false);
    GLuint b;
    glGenBuffersARB(1, &b);
    glBindBufferARB(GL_ARRAY_BUFFER, b);
    glBufferDataARB(GL_ARRAY_BUFFER, (GLsizeiptr)(mesh.nverts * 4 * sizeof(float)), NULL, GL_STATIC_DRAW);
    float *m = glMapBufferARB(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (m)
        memcpy(m, mesh.col, mesh.nverts * 4 * sizeof(float));
    glUnmapBufferARB(GL_ARRAY_BUFFER);
    glColorPointer(4, GL_FLOAT, 0, NULL);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
    glTranslatef(0.4f, -0.4f, 0);
    glBegin(GL_TRIANGLES);
    for (size_t k = 0; k < mesh.nindices; k++)
        glArrayElement((GLint)mesh.idx[k]);
    glEnd();
    glBindBufferARB(GL_ARRAY_BUFFER, 0);
    glDeleteBuffersARB(1, &b);
}

/* The program's bindings after lit draws from buffers. */
typedef struct bindings {
    GLint array, element, vertex, color;
} bindings;

static void vbo_bindings(void *u)
{
    bindings *out = u;
    su_view();
    GLuint b[3];
    glGenBuffers(3, b);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(mesh.nverts * 3 * sizeof(float)), mesh.pos, GL_STATIC_DRAW);
    glVertexPointer(3, GL_FLOAT, 0, NULL);
    glBindBuffer(GL_ARRAY_BUFFER, b[1]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(mesh.nverts * 4 * sizeof(float)), mesh.col, GL_STATIC_DRAW);
    glColorPointer(4, GL_FLOAT, 0, NULL);
    glBindBuffer(GL_ARRAY_BUFFER, b[2]);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_POINTS, 0, (GLsizei)mesh.nverts);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, 0);
    glEnd();
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &out->array);
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &out->element);
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &out->vertex);
    glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &out->color);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(3, b);
}

static void check_buffers(void)
{
    su_parity("VBO mesh: positions, normals, colours, indices", s_vbo_mesh, NULL);
    su_parity("VBO interleaved, glBufferSubData, glMapBuffer", s_vbo_interleaved_updates, NULL);
    su_parity("VBO arrays in a display list", s_vbo_display_list, NULL);
    su_parity("client arrays with a VBO bound; glArrayElement; ARB", s_vbo_mixed, NULL);
    bindings ours, mesa;
    t_feedback fb;
    t_feedback_run(vbo_bindings, &mesa, true, &fb);
    t_feedback_free(&fb);
    t_feedback_run(vbo_bindings, &ours, false, &fb);
    t_feedback_free(&fb);
    T_CHECK(memcmp(&ours, &mesa, sizeof ours) == 0 && ours.array == 3 && ours.vertex == 1 && ours.color == 2,
            "bindings after lit draws: array %d element %d vertex %d colour %d (Mesa %d %d %d %d)", ours.array,
            ours.element, ours.vertex, ours.color, mesa.array, mesa.element, mesa.vertex, mesa.color);
    printf("  buffer bindings after lit draws: the program's (array %d, vertex %d, colour %d)\n", ours.array,
           ours.vertex, ours.color);
}

/* ---- errors, litgl against Mesa ---- */

enum { NERR = 17 };

static void errors(GLenum *e)
{
    glInterleavedArrays(GL_RGBA, 0, mesh.pos);
    e[0] = glGetError();
    glInterleavedArrays(GL_V3F, -4, mesh.pos);
    e[1] = glGetError();
    glDrawRangeElements(GL_TRIANGLES, 5, 2, 3, GL_UNSIGNED_INT, mesh.idx);
    e[2] = glGetError();
    GLint first[1] = {0};
    GLsizei count[1] = {3};
    glMultiDrawArrays(GL_TRIANGLES, first, count, -1);
    e[3] = glGetError();
    glMultiDrawElements(GL_TRIANGLES, count, GL_FLOAT, (const void *const *)&mesh.idx, 1);
    e[4] = glGetError();
    glUnlockArraysEXT();
    e[5] = glGetError();
    glLockArraysEXT(0, 0);
    e[6] = glGetError();
    glBegin(GL_POINTS);
    glInterleavedArrays(GL_V3F, 0, mesh.pos);
    glEnd();
    e[7] = glGetError();
    glDrawArrays(GL_POINTS, 0, -2);
    e[8] = glGetError();
    /* Buffer objects. */
    glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_STATIC_DRAW); /* none bound */
    e[9] = glGetError();
    GLuint b;
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, -1, NULL, GL_STATIC_DRAW);
    e[10] = glGetError();
    glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_RED);
    e[11] = glGetError();
    glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 8, 16, mesh.pos);
    e[12] = glGetError();
    glBufferSubData(GL_ARRAY_BUFFER, -1, 4, mesh.pos);
    e[13] = glGetError();
    glDeleteBuffers(-1, &b);
    e[14] = glGetError();
    glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    glBufferSubData(GL_ARRAY_BUFFER, 0, 4, mesh.pos); /* while mapped */
    e[15] = glGetError();
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glBegin(GL_POINTS);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glEnd();
    e[16] = glGetError();
    glDeleteBuffers(1, &b);
}

static void check_errors(void)
{
    GLenum ours[NERR], mesa[NERR];
    void *ctx = t_context_open(8, 8);
    errors(ours);
    t_context_close(ctx);
    ctx = t_context_open(8, 8);
    litglParameteri(LITGL_BYPASS, GL_TRUE);
    errors(mesa);
    t_context_close(ctx);
    for (int i = 0; i < NERR; i++)
        T_CHECK(ours[i] == mesa[i] && ours[i] != GL_NO_ERROR, "error case %d: litgl 0x%x, Mesa 0x%x", i, ours[i],
                mesa[i]);
    printf("  %d error cases: litgl's errors are Mesa's\n", NERR);
}

int main(void)
{
    t_mesh_sphere(&mesh, 14, 10);
    strips_build(&rows, 14, 10);
    check_interleaved();
    check_draws();
    check_buffers();
    check_errors();
    strips_free(&rows);
    t_mesh_free(&mesh);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
