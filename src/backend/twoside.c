/* Two-sided lighting through a pass-through vertex program.
 *
 * The backend must pick the front or the back colour of each polygon from
 * its own window-space facing.  Two culled passes do that, but they draw
 * the back faces after all the front faces: with polygon mode GL_LINE or
 * GL_POINT (shared edges drawn twice), with blending or with depth ties
 * the result then depends on the order.  An ARB vertex program with
 * GL_VERTEX_PROGRAM_TWO_SIDE_ARB keeps the program's order: it passes the
 * front colours as the vertex colours and the back colours as generic
 * attributes 6 and 7, keeps the fixed-function position (the
 * ARB_position_invariant option), texture matrices and fog coordinate.
 * Texture coordinate generation is not reproduced, so with texgen on the
 * emitter uses the two passes instead. */
#include <stdio.h>
#include <string.h>

#include "backend.h"
#include "context.h"
#include "twoside.h"

enum { ATTRIB_BACK = 6, ATTRIB_BACK_SECONDARY = 7 };

/* The program's text for `units` texture units and a fog source. */
static int program_text(char *out, size_t cap, int units, bool fog_from_coord)
{
    int n = snprintf(out, cap,
                     "!!ARBvp1.0\n"
                     "OPTION ARB_position_invariant;\n"
                     "TEMP t;\n"
                     "MOV result.color.front.primary, vertex.color;\n"
                     "MOV result.color.back.primary, vertex.attrib[%d];\n"
                     "MOV result.color.front.secondary, vertex.color.secondary;\n"
                     "MOV result.color.back.secondary, vertex.attrib[%d];\n",
                     ATTRIB_BACK, ATTRIB_BACK_SECONDARY);
    for (int u = 0; u < units && n > 0 && (size_t)n < cap; u++)
        n += snprintf(out + n, cap - (size_t)n,
                      "DP4 t.x, state.matrix.texture[%d].row[0], vertex.texcoord[%d];\n"
                      "DP4 t.y, state.matrix.texture[%d].row[1], vertex.texcoord[%d];\n"
                      "DP4 t.z, state.matrix.texture[%d].row[2], vertex.texcoord[%d];\n"
                      "DP4 t.w, state.matrix.texture[%d].row[3], vertex.texcoord[%d];\n"
                      "MOV result.texcoord[%d], t;\n",
                      u, u, u, u, u, u, u, u, u);
    if (n > 0 && (size_t)n < cap) {
        if (fog_from_coord)
            n += snprintf(out + n, cap - (size_t)n, "MOV result.fogcoord.x, vertex.fogcoord.x;\n");
        else /* fragment depth: the eye-space distance along z */
            n += snprintf(out + n, cap - (size_t)n,
                          "DP4 t.z, state.matrix.modelview.row[2], vertex.position;\n"
                          "ABS result.fogcoord.x, t.z;\n");
    }
    if (n > 0 && (size_t)n < cap)
        n += snprintf(out + n, cap - (size_t)n, "END\n");
    return n > 0 && (size_t)n < cap ? n : -1;
}

/* The queries come from the backend the way every command outside the
 * table does (lgl_context_proc). */
static void resolve_queries(lgl_context *c)
{
    lgl_twoside *t = &c->twoside;
    if (t->resolved)
        return;
    t->resolved = true;
    *(void **)&t->GetProgramiv = lgl_context_proc(c, "glGetProgramivARB");
    *(void **)&t->GetVertexAttribiv = lgl_context_proc(c, "glGetVertexAttribivARB");
    *(void **)&t->GetVertexAttribPointerv = lgl_context_proc(c, "glGetVertexAttribPointervARB");
    *(void **)&t->VertexAttribIPointer = lgl_context_proc(c, "glVertexAttribIPointer");
}

static bool have_entry_points(lgl_context *c)
{
    const lgl_gl_table *gl = &c->gl;
    resolve_queries(c);
    const lgl_twoside *t = &c->twoside;
    return gl->GenProgramsARB && gl->ProgramStringARB && gl->BindProgramARB && gl->VertexAttribPointerARB &&
           gl->EnableVertexAttribArrayARB && gl->DisableVertexAttribArrayARB && gl->IsEnabled && gl->BindBuffer &&
           t->GetProgramiv && t->GetVertexAttribiv && t->GetVertexAttribPointerv;
}

/* The vertex program the backend has bound (the program's binding: a
 * name litgl saw bound may have been refused or deleted since). */
static GLuint bound_program(const lgl_twoside *t)
{
    GLint name = 0;
    t->GetProgramiv(GL_VERTEX_PROGRAM_ARB, GL_PROGRAM_BINDING_ARB, &name);
    return (GLuint)name;
}

/* A generic attribute array as the program set it. */
typedef struct attrib_array {
    GLint enabled, size, stride, type, normalized, buffer, integer;
    void *pointer;
} attrib_array;

static void save_attrib(const lgl_twoside *t, GLuint index, attrib_array *a)
{
    *a = (attrib_array){0};
    t->GetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_ENABLED_ARB, &a->enabled);
    t->GetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_SIZE_ARB, &a->size);
    t->GetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_STRIDE_ARB, &a->stride);
    t->GetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_TYPE_ARB, &a->type);
    t->GetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_NORMALIZED_ARB, &a->normalized);
    t->GetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING_ARB, &a->buffer);
    if (t->VertexAttribIPointer)
        t->GetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_INTEGER, &a->integer);
    t->GetVertexAttribPointerv(index, GL_VERTEX_ATTRIB_ARRAY_POINTER_ARB, &a->pointer);
}

/* The emitter has GL_ARRAY_BUFFER at 0 during the draw; an array from a
 * buffer object is set back with that buffer bound, then 0 again. */
static void restore_attrib(const lgl_gl_table *gl, const lgl_twoside *t, GLuint index, const attrib_array *a)
{
    if (a->buffer)
        gl->BindBuffer(GL_ARRAY_BUFFER, (GLuint)a->buffer);
    if (a->integer)
        t->VertexAttribIPointer(index, a->size, (GLenum)a->type, a->stride, a->pointer);
    else
        gl->VertexAttribPointerARB(index, a->size, (GLenum)a->type, (GLboolean)a->normalized, a->stride,
                                   a->pointer);
    if (a->buffer)
        gl->BindBuffer(GL_ARRAY_BUFFER, 0);
    if (a->enabled)
        gl->EnableVertexAttribArrayARB(index);
    else
        gl->DisableVertexAttribArrayARB(index);
}

/* The program for this fog source, compiled on first use; 0 if the
 * backend cannot have it (then the two passes are used). */
static GLuint program_for(lgl_context *c, bool fog_from_coord)
{
    lgl_twoside *t = &c->twoside;
    const lgl_gl_table *gl = &c->gl;
    if (t->failed || !have_entry_points(c))
        return 0;
    GLuint *prog = &t->program[fog_from_coord];
    if (*prog)
        return *prog;
    char text[8192];
    int len = program_text(text, sizeof text, c->st.limits.max_texture_coords, fog_from_coord);
    if (len < 0) {
        t->failed = true;
        return 0;
    }
    /* Leave no error behind for the program to find. */
    GLenum pending = gl->GetError();
    GLuint theirs = bound_program(t);
    gl->GenProgramsARB(1, prog);
    gl->BindProgramARB(GL_VERTEX_PROGRAM_ARB, *prog);
    gl->ProgramStringARB(GL_VERTEX_PROGRAM_ARB, GL_PROGRAM_FORMAT_ASCII_ARB, len, text);
    if (gl->GetError() != GL_NO_ERROR) {
        t->failed = true;
        *prog = 0;
    }
    gl->BindProgramARB(GL_VERTEX_PROGRAM_ARB, theirs);
    if (pending != GL_NO_ERROR)
        lgl_state_error(&c->st, pending);
    return *prog;
}

static bool texgen_in_use(const lgl_state *s)
{
    for (int u = 0; u < LGL_MAX_TEXTURE_UNITS; u++)
        if (s->texgen[u])
            return true;
    return false;
}

bool lgl_twoside_program_draw(lgl_context *c, const lgl_emit_call *e, void (*draw)(const lgl_gl_table *, const lgl_emit_call *))
{
    const lgl_gl_table *gl = &c->gl;
    const lgl_state *s = &c->st;
    if (texgen_in_use(s))
        return false;
    GLint fog_src = GL_FRAGMENT_DEPTH;
    gl->GetIntegerv(GL_FOG_COORD_SRC, &fog_src);
    GLuint prog = program_for(c, fog_src == GL_FOG_COORD);
    if (!prog)
        return false;
    const lgl_twoside *t = &c->twoside;
    GLuint theirs = bound_program(t);
    GLboolean two_side = gl->IsEnabled(GL_VERTEX_PROGRAM_TWO_SIDE_ARB);
    attrib_array saved[2];
    save_attrib(t, ATTRIB_BACK, &saved[0]);
    if (e->front_sec)
        save_attrib(t, ATTRIB_BACK_SECONDARY, &saved[1]);
    gl->BindProgramARB(GL_VERTEX_PROGRAM_ARB, prog);
    gl->Enable(GL_VERTEX_PROGRAM_ARB);
    if (!two_side)
        gl->Enable(GL_VERTEX_PROGRAM_TWO_SIDE_ARB);
    gl->ColorPointer(4, GL_FLOAT, 0, e->front);
    gl->VertexAttribPointerARB(ATTRIB_BACK, 4, GL_FLOAT, GL_FALSE, 0, e->back);
    gl->EnableVertexAttribArrayARB(ATTRIB_BACK);
    if (e->front_sec) {
        gl->SecondaryColorPointer(3, GL_FLOAT, 4 * sizeof(float), e->front_sec);
        gl->VertexAttribPointerARB(ATTRIB_BACK_SECONDARY, 4, GL_FLOAT, GL_FALSE, 0, e->back_sec);
        gl->EnableVertexAttribArrayARB(ATTRIB_BACK_SECONDARY);
    }
    draw(gl, e);
    if (e->front_sec)
        restore_attrib(gl, t, ATTRIB_BACK_SECONDARY, &saved[1]);
    restore_attrib(gl, t, ATTRIB_BACK, &saved[0]);
    if (!two_side)
        gl->Disable(GL_VERTEX_PROGRAM_TWO_SIDE_ARB);
    gl->Disable(GL_VERTEX_PROGRAM_ARB); /* litgl lights only with it off */
    gl->BindProgramARB(GL_VERTEX_PROGRAM_ARB, theirs);
    return true;
}
