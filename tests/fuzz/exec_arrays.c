/* The executor's array, buffer-object, display-list, evaluator and
 * feedback/selection operations (see exec.c). */
#define GL_GLEXT_PROTOTYPES
#include "exec_internal.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* A pointer argument: an offset into the bound buffer (use set) or the
 * call's blob. */
static const void *pointer_arg(const fz_call *c, int use, int offset)
{
    return c->i[use] ? (const void *)(uintptr_t)c->i[offset] : PTR;
}

static const char *pointer_text(const fz_x *x, const fz_call *c, int use, int offset)
{
    static char text[4][64];
    static int ring;
    char *t = text[ring++ % 4];
    if (c->i[use])
        snprintf(t, 64, "(const void *)(uintptr_t)%lld", (long long)c->i[offset]);
    else
        snprintf(t, 64, "%s", fz_blob(x, c));
    return t;
}

static void run_pointer(fz_x *x, const fz_call *c)
{
    const void *p = pointer_arg(c, 4, 5);
    const char *pt = pointer_text(x, c, 4, 5);
    switch (c->i[0]) {
    case FZ_A_VERTEX:
        RUN(glVertexPointer(I(1), U(2), I(3), p), "glVertexPointer(%s, %s, %s, %s)", fz_i(c, 1), fz_u(c, 2),
            fz_i(c, 3), pt);
        break;
    case FZ_A_NORMAL:
        RUN(glNormalPointer(U(2), I(3), p), "glNormalPointer(%s, %s, %s)", fz_u(c, 2), fz_i(c, 3), pt);
        break;
    case FZ_A_COLOR:
        RUN(glColorPointer(I(1), U(2), I(3), p), "glColorPointer(%s, %s, %s, %s)", fz_i(c, 1), fz_u(c, 2),
            fz_i(c, 3), pt);
        break;
    case FZ_A_TEXCOORD:
        RUN(glTexCoordPointer(I(1), U(2), I(3), p), "glTexCoordPointer(%s, %s, %s, %s)", fz_i(c, 1), fz_u(c, 2),
            fz_i(c, 3), pt);
        break;
    case FZ_A_SECCOLOR:
        RUN(glSecondaryColorPointer(I(1), U(2), I(3), p), "glSecondaryColorPointer(%s, %s, %s, %s)", fz_i(c, 1),
            fz_u(c, 2), fz_i(c, 3), pt);
        break;
    case FZ_A_FOG:
        RUN(glFogCoordPointer(U(2), I(3), p), "glFogCoordPointer(%s, %s, %s)", fz_u(c, 2), fz_i(c, 3), pt);
        break;
    case FZ_A_EDGE:
        RUN(glEdgeFlagPointer(I(3), p), "glEdgeFlagPointer(%s, %s)", fz_i(c, 3), pt);
        break;
    }
}

/* MULTIDRAWELEMENTS' blob: primcount counts, then each index list at the
 * offsets that follow them (i[3 + k]). */
static void run_multidraw_elements(fz_x *x, const fz_call *c)
{
    int pc = I(2) > 0 ? I(2) : 0;
    const GLsizei *counts = (const GLsizei *)c->blob;
    const void *lists[4] = {0};
    for (int k = 0; k < pc && k < 4; k++)
        lists[k] = c->blob + c->i[3 + k];
    if (!x->emit) {
        glMultiDrawElements(U(0), pc ? counts : NULL, U(1), pc ? lists : NULL, I(2));
        return;
    }
    fprintf(x->emit, "    { const GLvoid *lists[4] = {0};");
    for (int k = 0; k < pc && k < 4; k++)
        fprintf(x->emit, " lists[%d] = %s + %lld;", k, fz_blob(x, c), (long long)c->i[3 + k]);
    fprintf(x->emit, " glMultiDrawElements(%s, (const GLsizei *)%s, %s, lists, %s); }\n", fz_u(c, 0),
            fz_blob(x, c), fz_u(c, 1), fz_i(c, 2));
}

/* glMapBuffer, a write of the blob (only into a mapping that allows it:
 * writing into a read-only one is the program's error), glUnmapBuffer. */
static void run_map_write(fz_x *x, const fz_call *c)
{
    if (x->emit) {
        fprintf(x->emit,
                "    { void *p = glMapBuffer(%s, %s); GLint size = 0; if (p && %s != GL_READ_ONLY) {"
                " glGetBufferParameteriv(%s, GL_BUFFER_SIZE, &size);"
                " memcpy(p, %s, (size_t)size < %zu ? (size_t)size : %zu); }"
                " fz_show_int(%d, p != NULL); fz_show_int(%d, glUnmapBuffer(%s)); }\n",
                fz_u(c, 0), fz_u(c, 1), fz_u(c, 1), fz_u(c, 0), fz_blob(x, c), c->len, c->len, x->idx, x->idx,
                fz_u(c, 0));
        return;
    }
    void *p = glMapBuffer(U(0), U(1));
    if (p && U(1) != GL_READ_ONLY) {
        GLint size = 0;
        glGetBufferParameteriv(U(0), GL_BUFFER_SIZE, &size);
        memcpy(p, c->blob, (size_t)size < c->len ? (size_t)size : c->len);
    }
    GLint v[2] = {p != NULL, 0};
    v[1] = glUnmapBuffer(U(0));
    fz_observe_i(x, v, 2);
}

/* glMapBufferRange (i: target, offset, length, access), a write of the
 * blob when the access allows it, glFlushMappedBufferRange(i[4], i[5]) when
 * it is explicit, glUnmapBuffer. */
static void run_map_range(fz_x *x, const fz_call *c)
{
    if (x->emit) {
        fprintf(x->emit,
                "    { void *p = glMapBufferRange(%s, %s, %s, %s); if (p && (%s & GL_MAP_WRITE_BIT))"
                " memcpy(p, %s, %lld < %zu ? (size_t)%lld : %zu);"
                " if (%s & GL_MAP_FLUSH_EXPLICIT_BIT) glFlushMappedBufferRange(%s, %s, %s);"
                " fz_show_int(%d, p != NULL); fz_show_int(%d, glUnmapBuffer(%s)); }\n",
                fz_u(c, 0), fz_i(c, 1), fz_i(c, 2), fz_u(c, 3), fz_u(c, 3), fz_blob(x, c), (long long)c->i[2],
                c->len, (long long)c->i[2], c->len, fz_u(c, 3), fz_u(c, 0), fz_i(c, 4), fz_i(c, 5), x->idx,
                x->idx, fz_u(c, 0));
        return;
    }
    void *p = glMapBufferRange(U(0), (GLintptr)c->i[1], (GLsizeiptr)c->i[2], (GLbitfield)c->i[3]);
    if (p && (c->i[3] & GL_MAP_WRITE_BIT))
        memcpy(p, c->blob, (size_t)c->i[2] < c->len ? (size_t)c->i[2] : c->len);
    if (c->i[3] & GL_MAP_FLUSH_EXPLICIT_BIT)
        glFlushMappedBufferRange(U(0), (GLintptr)c->i[4], (GLsizeiptr)c->i[5]);
    GLint v[2] = {p != NULL, 0};
    v[1] = glUnmapBuffer(U(0));
    fz_observe_i(x, v, 2);
}

void fz_run_arrays(fz_x *x, const fz_call *c)
{
    switch (c->op) {
    case OP_POINTER:
        run_pointer(x, c);
        break;
    case OP_ENABLECLIENT:
        RUN(glEnableClientState(U(0)), "glEnableClientState(%s)", fz_u(c, 0));
        break;
    case OP_DISABLECLIENT:
        RUN(glDisableClientState(U(0)), "glDisableClientState(%s)", fz_u(c, 0));
        break;
    case OP_CLIENTACTIVETEX:
        RUN(glClientActiveTexture(U(0)), "glClientActiveTexture(%s)", fz_u(c, 0));
        break;
    case OP_INTERLEAVED:
        RUN(glInterleavedArrays(U(0), I(1), PTR), "glInterleavedArrays(%s, %s, %s)", fz_u(c, 0), fz_i(c, 1),
            fz_blob(x, c));
        break;
    case OP_DRAWARRAYS:
        RUN(glDrawArrays(U(0), I(1), I(2)), "glDrawArrays(%s, %s, %s)", fz_u(c, 0), fz_i(c, 1), fz_i(c, 2));
        break;
    case OP_DRAWELEMENTS:
        RUN(glDrawElements(U(0), I(1), U(2), pointer_arg(c, 3, 4)), "glDrawElements(%s, %s, %s, %s)", fz_u(c, 0),
            fz_i(c, 1), fz_u(c, 2), pointer_text(x, c, 3, 4));
        break;
    case OP_DRAWRANGE:
        RUN(glDrawRangeElements(U(0), (GLuint)I(1), (GLuint)I(2), I(3), U(4), PTR),
            "glDrawRangeElements(%s, %s, %s, %s, %s, %s)", fz_u(c, 0), fz_i(c, 1), fz_i(c, 2), fz_i(c, 3),
            fz_u(c, 4), fz_blob(x, c));
        break;
    case OP_MULTIDRAWARRAYS: {
        int pc = I(1) > 0 ? I(1) : 0;
        const GLint *first = (const GLint *)c->blob;
        const GLsizei *count = first + pc;
        RUN(glMultiDrawArrays(U(0), pc ? first : NULL, pc ? count : NULL, I(1)),
            "glMultiDrawArrays(%s, (const GLint *)%s, (const GLsizei *)%s + %d, %s)", fz_u(c, 0), fz_blob(x, c),
            fz_blob(x, c), pc, fz_i(c, 1));
        break;
    }
    case OP_MULTIDRAWELEMENTS:
        run_multidraw_elements(x, c);
        break;
    case OP_ARRAYELEMENT:
        RUN(glArrayElement(I(0)), "glArrayElement(%s)", fz_i(c, 0));
        break;
    case OP_LOCKARRAYS:
        RUN(glLockArraysEXT(I(0), I(1)), "glLockArraysEXT(%s, %s)", fz_i(c, 0), fz_i(c, 1));
        break;
    case OP_UNLOCKARRAYS:
        RUN(glUnlockArraysEXT(), "glUnlockArraysEXT()");
        break;
    case OP_PUSHCLIENTATTRIB:
        RUN(glPushClientAttrib((GLbitfield)c->i[0]), "glPushClientAttrib(%s)", fz_u(c, 0));
        break;
    case OP_POPCLIENTATTRIB:
        RUN(glPopClientAttrib(), "glPopClientAttrib()");
        break;
    case OP_PUSHATTRIB:
        RUN(glPushAttrib((GLbitfield)c->i[0]), "glPushAttrib(%s)", fz_u(c, 0));
        break;
    case OP_POPATTRIB:
        RUN(glPopAttrib(), "glPopAttrib()");
        break;
    case OP_GENBUFFERS: {
        GLuint names[8] = {0};
        GLint v[8];
        RUN((glGenBuffers(I(0), names), memcpy(v, names, sizeof v), fz_observe_i(x, v, 8)),
            "{ GLuint names[8] = {0}; glGenBuffers(%s, names); fz_show_i(%d, (const GLint *)names, 8); }",
            fz_i(c, 0), x->idx);
        break;
    }
    case OP_BINDBUFFER:
        RUN(glBindBuffer(U(0), (GLuint)I(1)), "glBindBuffer(%s, %s)", fz_u(c, 0), fz_i(c, 1));
        break;
    case OP_BUFFERDATA:
        RUN(glBufferData(U(0), (GLsizeiptr)c->i[1], PTR, U(2)), "glBufferData(%s, %s, %s, %s)", fz_u(c, 0),
            fz_i(c, 1), fz_blob(x, c), fz_u(c, 2));
        break;
    case OP_BUFFERSUBDATA:
        RUN(glBufferSubData(U(0), (GLintptr)c->i[1], (GLsizeiptr)c->i[2], PTR), "glBufferSubData(%s, %s, %s, %s)",
            fz_u(c, 0), fz_i(c, 1), fz_i(c, 2), fz_blob(x, c));
        break;
    case OP_DELETEBUFFERS:
        RUN(glDeleteBuffers(I(0), (const GLuint *)PTR), "glDeleteBuffers(%s, (const GLuint *)%s)", fz_i(c, 0),
            fz_blob(x, c));
        break;
    case OP_MAPWRITE:
        run_map_write(x, c);
        break;
    case OP_MAPRANGE:
        run_map_range(x, c);
        break;
    case OP_COPYBUFFERSUB:
        RUN(glCopyBufferSubData(U(0), U(1), (GLintptr)c->i[2], (GLintptr)c->i[3], (GLsizeiptr)c->i[4]),
            "glCopyBufferSubData(%s, %s, %s, %s, %s)", fz_u(c, 0), fz_u(c, 1), fz_i(c, 2), fz_i(c, 3), fz_i(c, 4));
        break;
    }
}

static void run_map(fz_x *x, const fz_call *c)
{
    const char *cast = c->i[5] ? "(const GLdouble *)" : "(const GLfloat *)";
    if (c->op == OP_MAP1 && c->i[5])
        RUN(glMap1d(U(0), D(0), D(1), I(1), I(2), (const GLdouble *)PTR), "glMap1d(%s, %s, %s, %s, %s, %s%s)",
            fz_u(c, 0), fz_d(c, 0), fz_d(c, 1), fz_i(c, 1), fz_i(c, 2), cast, fz_blob(x, c));
    else if (c->op == OP_MAP1)
        RUN(glMap1f(U(0), F(0), F(1), I(1), I(2), (const GLfloat *)PTR), "glMap1f(%s, %s, %s, %s, %s, %s%s)",
            fz_u(c, 0), fz_f(c, 0), fz_f(c, 1), fz_i(c, 1), fz_i(c, 2), cast, fz_blob(x, c));
    else if (c->i[5])
        RUN(glMap2d(U(0), D(0), D(1), I(1), I(2), D(2), D(3), I(3), I(4), (const GLdouble *)PTR),
            "glMap2d(%s, %s, %s, %s, %s, %s, %s, %s, %s, %s%s)", fz_u(c, 0), fz_d(c, 0), fz_d(c, 1), fz_i(c, 1),
            fz_i(c, 2), fz_d(c, 2), fz_d(c, 3), fz_i(c, 3), fz_i(c, 4), cast, fz_blob(x, c));
    else
        RUN(glMap2f(U(0), F(0), F(1), I(1), I(2), F(2), F(3), I(3), I(4), (const GLfloat *)PTR),
            "glMap2f(%s, %s, %s, %s, %s, %s, %s, %s, %s, %s%s)", fz_u(c, 0), fz_f(c, 0), fz_f(c, 1), fz_i(c, 1),
            fz_i(c, 2), fz_f(c, 2), fz_f(c, 3), fz_i(c, 3), fz_i(c, 4), cast, fz_blob(x, c));
}

/* glRenderMode's answer, then (when something was written) the feedback
 * and selection buffers. */
static void run_render_mode(fz_x *x, const fz_call *c)
{
    if (x->emit) {
        fprintf(x->emit, "    fz_show_render_mode(%d, glRenderMode(%s));\n", x->idx, fz_u(c, 0));
        return;
    }
    GLint n = glRenderMode(U(0));
    fz_observe_i(x, &n, 1);
    if (n != 0) {
        fz_observe_f(x, fz_feedback, FZ_FEEDBACK_MAX);
        fz_observe_i(x, (const GLint *)fz_select, FZ_SELECT_MAX);
    }
}

void fz_run_lists_eval(fz_x *x, const fz_call *c)
{
    switch (c->op) {
    case OP_NEWLIST:
        RUN(glNewList((GLuint)I(0), U(1)), "glNewList(%s, %s)", fz_i(c, 0), fz_u(c, 1));
        break;
    case OP_ENDLIST:
        RUN(glEndList(), "glEndList()");
        break;
    case OP_CALLLIST:
        RUN(glCallList((GLuint)I(0)), "glCallList(%s)", fz_i(c, 0));
        break;
    case OP_CALLLISTS:
        RUN(glCallLists(I(0), U(1), PTR), "glCallLists(%s, %s, %s)", fz_i(c, 0), fz_u(c, 1), fz_blob(x, c));
        break;
    case OP_LISTBASE:
        RUN(glListBase((GLuint)I(0)), "glListBase(%s)", fz_i(c, 0));
        break;
    case OP_GENLISTS: {
        GLint v;
        RUN((v = (GLint)glGenLists(I(0)), fz_observe_i(x, &v, 1)), "fz_show_int(%d, (GLint)glGenLists(%s))", x->idx,
            fz_i(c, 0));
        break;
    }
    case OP_DELETELISTS:
        RUN(glDeleteLists((GLuint)I(0), I(1)), "glDeleteLists(%s, %s)", fz_i(c, 0), fz_i(c, 1));
        break;
    case OP_MAP1:
    case OP_MAP2:
        run_map(x, c);
        break;
    case OP_MAPGRID1:
        RUN(glMapGrid1f(I(0), F(0), F(1)), "glMapGrid1f(%s, %s, %s)", fz_i(c, 0), fz_f(c, 0), fz_f(c, 1));
        break;
    case OP_MAPGRID2:
        RUN(glMapGrid2f(I(0), F(0), F(1), I(1), F(2), F(3)), "glMapGrid2f(%s, %s, %s, %s, %s, %s)", fz_i(c, 0),
            fz_f(c, 0), fz_f(c, 1), fz_i(c, 1), fz_f(c, 2), fz_f(c, 3));
        break;
    case OP_EVALCOORD1:
        RUN(glEvalCoord1f(F(0)), "glEvalCoord1f(%s)", fz_f(c, 0));
        break;
    case OP_EVALCOORD2:
        RUN(glEvalCoord2f(F(0), F(1)), "glEvalCoord2f(%s)", fz_floats(c, 0, 2));
        break;
    case OP_EVALPOINT1:
        RUN(glEvalPoint1(I(0)), "glEvalPoint1(%s)", fz_i(c, 0));
        break;
    case OP_EVALPOINT2:
        RUN(glEvalPoint2(I(0), I(1)), "glEvalPoint2(%s, %s)", fz_i(c, 0), fz_i(c, 1));
        break;
    case OP_EVALMESH1:
        RUN(glEvalMesh1(U(0), I(1), I(2)), "glEvalMesh1(%s, %s, %s)", fz_u(c, 0), fz_i(c, 1), fz_i(c, 2));
        break;
    case OP_EVALMESH2:
        RUN(glEvalMesh2(U(0), I(1), I(2), I(3), I(4)), "glEvalMesh2(%s, %s, %s, %s, %s)", fz_u(c, 0), fz_i(c, 1),
            fz_i(c, 2), fz_i(c, 3), fz_i(c, 4));
        break;
    case OP_FEEDBACKBUFFER:
        RUN(glFeedbackBuffer(I(0), U(1), fz_feedback), "glFeedbackBuffer(%s, %s, fz_feedback)", fz_i(c, 0),
            fz_u(c, 1));
        break;
    case OP_SELECTBUFFER:
        RUN(glSelectBuffer(I(0), fz_select), "glSelectBuffer(%s, fz_select)", fz_i(c, 0));
        break;
    case OP_RENDERMODE:
        run_render_mode(x, c);
        break;
    case OP_INITNAMES:
        RUN(glInitNames(), "glInitNames()");
        break;
    case OP_PUSHNAME:
        RUN(glPushName((GLuint)I(0)), "glPushName(%s)", fz_i(c, 0));
        break;
    case OP_POPNAME:
        RUN(glPopName(), "glPopName()");
        break;
    case OP_LOADNAME:
        RUN(glLoadName((GLuint)I(0)), "glLoadName(%s)", fz_i(c, 0));
        break;
    case OP_PASSTHROUGH:
        RUN(glPassThrough(F(0)), "glPassThrough(%s)", fz_f(c, 0));
        break;
    }
}
