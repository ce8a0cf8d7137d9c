/* Display-list names, storage, the list commands and replay. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "api.h"
#include "backend.h"
#include "dlist.h"
#include "dlist_block.h"

/* ---- spaces of names ---- */

static lgl_dl_space *space_new(void)
{
    lgl_dl_space *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    pthread_mutex_init(&s->lock, NULL);
    s->refs = 1;
    return s;
}

static void list_unref(lgl_dlist *l)
{
    if (l && __atomic_sub_fetch(&l->refs, 1, __ATOMIC_ACQ_REL) == 0) {
        lgl_dl_blocks_free(l->blocks);
        free(l->data);
        free(l);
    }
}

static void space_unref(lgl_dl_space *s)
{
    if (!s || __atomic_sub_fetch(&s->refs, 1, __ATOMIC_ACQ_REL) != 0)
        return;
    for (size_t i = 0; i < s->count; i++)
        list_unref(s->names[i].list);
    free(s->names);
    pthread_mutex_destroy(&s->lock);
    free(s);
}

void lgl_dl_init(lgl_dl_state *dl, lgl_dl_state *share_with)
{
    memset(dl, 0, sizeof *dl);
    if (share_with && share_with->space) {
        dl->space = share_with->space;
        __atomic_add_fetch(&dl->space->refs, 1, __ATOMIC_ACQ_REL);
    } else {
        dl->space = space_new();
    }
}

void lgl_dl_fini(lgl_dl_state *dl)
{
    list_unref(dl->building);
    lgl_cae_free(&dl->cae);
    space_unref(dl->space);
    memset(dl, 0, sizeof *dl);
}

/* Index of the first entry with name >= n (caller holds the lock). */
static size_t lower_bound(const lgl_dl_space *s, GLuint n)
{
    size_t lo = 0, hi = s->count;
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        if (s->names[mid].name < n)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

static lgl_dl_name *find(lgl_dl_space *s, GLuint n)
{
    size_t i = lower_bound(s, n);
    return i < s->count && s->names[i].name == n ? &s->names[i] : NULL;
}

static lgl_dl_name *insert(lgl_dl_space *s, GLuint n)
{
    size_t i = lower_bound(s, n);
    if (i < s->count && s->names[i].name == n)
        return &s->names[i];
    if (s->count == s->cap) {
        size_t cap = s->cap ? s->cap * 2 : 16;
        lgl_dl_name *p = realloc(s->names, cap * sizeof *p);
        if (!p)
            return NULL;
        s->names = p;
        s->cap = cap;
    }
    memmove(&s->names[i + 1], &s->names[i], (s->count - i) * sizeof *s->names);
    s->count++;
    s->names[i] = (lgl_dl_name){.name = n, .list = NULL};
    if (n > s->max_name)
        s->max_name = n;
    return &s->names[i];
}

/* The list named n with a reference for the caller, or NULL. */
static lgl_dlist *acquire(lgl_dl_space *s, GLuint n)
{
    pthread_mutex_lock(&s->lock);
    lgl_dl_name *e = find(s, n);
    lgl_dlist *l = e ? e->list : NULL;
    if (l)
        __atomic_add_fetch(&l->refs, 1, __ATOMIC_ACQ_REL);
    pthread_mutex_unlock(&s->lock);
    return l;
}

/* ---- recording ---- */

unsigned char *lgl_dl_append(lgl_context *c, unsigned command, size_t bytes)
{
    lgl_dlist *l = c->dl.building;
    size_t need = 8 + ((bytes + 7) & ~(size_t)7);
    if (!l || bytes > UINT32_MAX)
        return NULL;
    lgl_cae_before_record(c, command);
    if (l->size + need > l->cap) {
        size_t cap = l->cap ? l->cap : 256;
        while (cap < l->size + need)
            cap *= 2;
        unsigned char *d = realloc(l->data, cap);
        if (!d) {
            lgl_state_error(&c->st, GL_OUT_OF_MEMORY);
            return NULL;
        }
        l->data = d;
        l->cap = cap;
    }
    uint32_t head[2] = {command, (uint32_t)bytes};
    memcpy(l->data + l->size, head, sizeof head);
    unsigned char *payload = l->data + l->size + 8;
    memset(payload, 0, need - 8);
    l->size += need;
    return payload;
}

/* ---- replay ---- */

static size_t next_record(const lgl_dlist *l, size_t at)
{
    uint32_t head[2];
    memcpy(head, l->data + at, sizeof head);
    return at + 8 + ((head[1] + 7) & ~(size_t)7);
}

/* The offset of the first glEnd record after `at`, or l->size. */
static size_t block_end(const lgl_dlist *l, size_t at)
{
    for (; at < l->size; at = next_record(l, at)) {
        uint32_t command;
        memcpy(&command, l->data + at, sizeof command);
        if (command == LGL_GL_End)
            return at;
    }
    return l->size;
}

/* The first record in [at, end) before which Mesa's list compiler cuts
 * its vertex store inside a primitive (lgl_cae_cuts_primitive: glCallList,
 * glCallLists, glEvalCoord, glEvalPoint), or end. */
static size_t block_cut(const lgl_dlist *l, size_t at, size_t end)
{
    for (; at < end; at = next_record(l, at)) {
        uint32_t command;
        memcpy(&command, l->data + at, sizeof command);
        if (lgl_cae_cuts_primitive(command))
            return at;
    }
    return end;
}

static bool begin_mode_valid(const lgl_dlist *l, size_t at)
{
    GLenum mode;
    memcpy(&mode, l->data + at + 8, sizeof mode);
    return lgl_valid_mode(mode);
}

/* The compile errors (lgl_cae_compile_error) of the records in [at, end):
 * those of a block Mesa's list holds ahead of the block's node. */
static void raise_compile_errors(lgl_context *c, const lgl_dlist *l, size_t at, size_t end)
{
    for (; at < end; at = next_record(l, at)) {
        uint32_t head[2];
        memcpy(head, l->data + at, sizeof head);
        GLenum error = lgl_cae_compile_error(head[0], l->data + at + 8, head[1]);
        if (error != GL_NO_ERROR)
            lgl_state_error(&c->st, error);
    }
}

/* The errors of the records from `at` on that Mesa's list holds ahead of
 * the vertex node they follow: its list compiler records a compile error
 * (lgl_cae_compile_error) without compiling the vertex store first, which
 * goes on through later glBegin/glEnd blocks.
 * Raised before the node's own error, they are the one GL keeps. */
static void raise_errors_ahead_of_node(lgl_context *c, const lgl_dlist *l, size_t at)
{
    for (; at < l->size; at = next_record(l, at)) {
        uint32_t head[2];
        memcpy(head, l->data + at, sizeof head);
        GLenum error = lgl_cae_compile_error(head[0], l->data + at + 8, head[1]);
        if (error != GL_NO_ERROR) {
            lgl_state_error(&c->st, error);
        } else if (head[0] == LGL_GL_Begin) {
            at = block_end(l, at); /* a block of the same node */
            if (at >= l->size)
                return;
        } else {
            return;
        }
    }
}

static void replay(lgl_context *c, lgl_dlist *l)
{
    size_t block = 0;
    bool opened = false; /* inside a glBegin of this list's own */
    for (size_t at = 0; at < l->size; at = next_record(l, at)) {
        uint32_t head[2];
        memcpy(head, l->data + at, sizeof head);
        lgl_dl_block *b = head[0] == LGL_GL_Begin ? lgl_dl_block_at(l->blocks, &block, at) : NULL;
        if (b && lgl_dl_block_run(c, l, b)) {
            at = lgl_dl_block_last(b); /* its glEnd record: the loop steps past it */
            continue;
        }
        if (head[0] == LGL_GL_Begin && !begin_mode_valid(l, at)) {
            /* Mesa's list holds the error glBegin(mode) raised when it was
             * compiled, not a glBegin: GL_INVALID_ENUM wherever the list
             * is called, and no block (fuzz-open seed 10: a list's stray
             * glEnd after it ends the program's glBegin). */
            lgl_state_error(&c->st, GL_INVALID_ENUM);
            continue;
        }
        if (head[0] == LGL_GL_Begin && c->st.in_begin && !opened) {
            /* The list's own glBegin/glEnd block called between the
             * program's glBegin and glEnd: Mesa's list holds the block
             * as a vertex node that begins a primitive, and such a node
             * played inside glBegin is GL_INVALID_OPERATION and is
             * skipped whole, its vertices and attributes with it; the
             * program's primitive goes on.  A second glBegin inside the
             * list's own block is not this: Mesa compiled it as an error
             * and the list's glEnd still ends the block. */
            size_t end = block_end(l, at), cut = block_cut(l, at, end);
            /* Any block is a node, an empty one or one with attributes
             * only too (test_dlist_draws), as is a primitive still open
             * at glEndList (piglit gl-1.0-dlist-beginend's separate
             * glBegin list) and the part of a primitive before a cut
             * (fuzz seed 600029).  Errors Mesa compiled ahead of that
             * node come first. */
            raise_compile_errors(c, l, next_record(l, at), cut);
            if (cut == end && end < l->size)
                raise_errors_ahead_of_node(c, l, next_record(l, end));
            lgl_state_error(&c->st, GL_INVALID_OPERATION);
            if (cut < end) {
                /* The nodes after the cut do not begin a primitive: they
                 * run inside the program's, and the block's glEnd ends it. */
                at = cut;
                memcpy(head, l->data + at, sizeof head);
            } else {
                at = end;
                if (at >= l->size)
                    break;
                continue;
            }
        }
        if (head[0] == LGL_DL_DRAW_BEGIN && c->st.in_begin) {
            /* An array draw between the program's glBegin and glEnd. */
            lgl_state_error(&c->st, GL_INVALID_OPERATION);
            while (at < l->size && head[0] != LGL_DL_DRAW_END) {
                at = next_record(l, at);
                if (at < l->size)
                    memcpy(head, l->data + at, sizeof head);
            }
            if (at >= l->size)
                break;
            continue;
        }
        bool was_in_begin = c->st.in_begin;
        lgl_dl_replay_record(c, head[0], l->data + at + 8);
        if (head[0] == LGL_GL_Begin && !was_in_begin)
            opened = c->st.in_begin;
        else if (head[0] == LGL_GL_End)
            opened = false;
    }
}

static void call_list(lgl_context *c, GLuint name)
{
    /* Past GL_MAX_LIST_NESTING a call does nothing (OpenGL 2.1, 5.4). */
    if (c->dl.depth >= LGL_MAX_LIST_NESTING)
        return;
    lgl_dlist *l = acquire(c->dl.space, name);
    if (!l)
        return;
    c->dl.depth++;
    replay(c, l);
    c->dl.depth--;
    list_unref(l); /* a list deleted while it ran goes now */
}

/* ---- the list commands ---- */

bool lgl_dl_defer_bypass(lgl_context *c, bool on)
{
    if (!c->dl.compiling && !(c->bypass && c->dl.backend_compiling))
        return false;
    c->dl.bypass_pending = true;
    c->dl.bypass_next = on;
    return true;
}

/* The list is complete: a bypass change made while it was compiled
 * applies now. */
static void end_bypass_deferral(lgl_context *c)
{
    c->dl.backend_compiling = false;
    c->dl.backend_compile_only = false;
    if (!c->dl.bypass_pending)
        return;
    c->dl.bypass_pending = false;
    c->bypass = c->dl.bypass_next;
    lgl_backend_sync_bypass(c, c->bypass);
}

void lgl_h_glNewList(GLuint list, GLenum mode)
{
    lgl_context *c = lgl_cur();
    if (c->bypass) {
        c->gl.NewList(list, mode);
        GLint compiling = 0;
        c->gl.GetIntegerv(GL_LIST_INDEX, &compiling);
        c->dl.backend_compiling = compiling != 0;
        c->dl.backend_compile_only = compiling != 0 && mode == GL_COMPILE;
        return;
    }
    GLenum err = GL_NO_ERROR;
    if (c->st.in_begin || c->dl.compiling)
        err = GL_INVALID_OPERATION;
    else if (list == 0)
        err = GL_INVALID_VALUE;
    else if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE)
        err = GL_INVALID_ENUM;
    if (err != GL_NO_ERROR) {
        lgl_state_error(&c->st, err);
        return;
    }
    lgl_dlist *l = calloc(1, sizeof *l);
    if (!l) {
        lgl_state_error(&c->st, GL_OUT_OF_MEMORY);
        return;
    }
    l->refs = 1;
    c->dl.building = l;
    c->dl.name = list;
    c->dl.compiling = true;
    c->dl.execute = mode == GL_COMPILE_AND_EXECUTE;
    lgl_cae_reset(c);
}

void lgl_h_glEndList(void)
{
    lgl_context *c = lgl_cur();
    if (c->bypass) {
        c->gl.EndList();
        GLint compiling = 0;
        c->gl.GetIntegerv(GL_LIST_INDEX, &compiling);
        if (compiling == 0)
            end_bypass_deferral(c);
        return;
    }
    /* Inside the list's own glBegin (litgl's glBegin state follows the
     * block Mesa's store defers, cae_window.h) Mesa ends the list all the
     * same, and runs the store: its executor is left inside the block. */
    if (!c->dl.compiling || (c->st.in_begin && !c->dl.cae.fake_begin)) {
        lgl_state_error(&c->st, GL_INVALID_OPERATION);
        return;
    }
    lgl_cae_end_list(c);
    lgl_dl_space *s = c->dl.space;
    lgl_dlist *l = c->dl.building, *old = NULL;
    lgl_dl_blocks_scan(l);
    c->dl.building = NULL;
    c->dl.compiling = false;
    c->dl.execute = false;
    pthread_mutex_lock(&s->lock);
    lgl_dl_name *e = insert(s, c->dl.name);
    if (e) {
        old = e->list;
        e->list = l;
    }
    pthread_mutex_unlock(&s->lock);
    if (!e) {
        lgl_state_error(&c->st, GL_OUT_OF_MEMORY);
        list_unref(l);
    }
    list_unref(old);
    end_bypass_deferral(c);
}

void lgl_h_glCallList(GLuint list)
{
    lgl_context *c = lgl_cur();
    if (c->bypass) {
        lgl_arrays_settle(c); /* blind to lent arrays (tools/gen_api.py) */
        c->gl.CallList(list);
        return;
    }
    /* The program's glCallList(0) is GL_INVALID_VALUE in Mesa 22.3.6 (in
     * glBegin and GL_COMPILE_AND_EXECUTE too); a list's own call of list
     * 0, and glCallLists naming 0, do nothing. */
    if (list == 0 && c->dl.depth == 0) {
        lgl_state_error(&c->st, GL_INVALID_VALUE);
        return;
    }
    call_list(c, list);
}

/* The n-th name of glCallLists' array, before glListBase is added. */
static bool list_offset(GLenum type, const void *lists, GLsizei i, GLuint *out)
{
    const unsigned char *b = lists;
    size_t k = (size_t)i;
    switch (type) {
    case GL_BYTE: *out = (GLuint)(GLint)((const GLbyte *)lists)[k]; return true;
    case GL_UNSIGNED_BYTE: *out = b[k]; return true;
    case GL_SHORT: { GLshort v; memcpy(&v, b + 2 * k, 2); *out = (GLuint)(GLint)v; return true; }
    case GL_UNSIGNED_SHORT: { GLushort v; memcpy(&v, b + 2 * k, 2); *out = v; return true; }
    case GL_INT: { GLint v; memcpy(&v, b + 4 * k, 4); *out = (GLuint)v; return true; }
    case GL_UNSIGNED_INT: { GLuint v; memcpy(&v, b + 4 * k, 4); *out = v; return true; }
    case GL_FLOAT: { GLfloat v; memcpy(&v, b + 4 * k, 4); *out = (GLuint)lgl_trunc_to_int(v); return true; }
    case GL_2_BYTES: *out = (GLuint)b[2 * k] << 8 | b[2 * k + 1]; return true;
    case GL_3_BYTES: *out = (GLuint)b[3 * k] << 16 | (GLuint)b[3 * k + 1] << 8 | b[3 * k + 2]; return true;
    case GL_4_BYTES:
        *out = (GLuint)b[4 * k] << 24 | (GLuint)b[4 * k + 1] << 16 | (GLuint)b[4 * k + 2] << 8 | b[4 * k + 3];
        return true;
    default: return false;
    }
}

void lgl_h_glCallLists(GLsizei n, GLenum type, const void *lists)
{
    lgl_context *c = lgl_cur();
    if (c->bypass) {
        lgl_arrays_settle(c); /* blind to lent arrays (tools/gen_api.py) */
        c->gl.CallLists(n, type, lists);
        return;
    }
    GLuint dummy;
    if (n < 0) {
        lgl_state_error(&c->st, GL_INVALID_VALUE);
        return;
    }
    if (!list_offset(type, "\0\0\0\0", 0, &dummy)) {
        lgl_state_error(&c->st, GL_INVALID_ENUM);
        return;
    }
    for (GLsizei i = 0; i < n && lists; i++) {
        GLuint off;
        list_offset(type, lists, i, &off);
        /* glListBase may change inside a list: read it for every name. */
        call_list(c, c->dl.base + off);
    }
}

void lgl_h_glListBase(GLuint base)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    c->dl.base = base;
    c->gl.ListBase(base);
}

GLuint lgl_h_glGenLists(GLsizei range)
{
    lgl_context *c = lgl_cur();
    if (c->bypass)
        return c->gl.GenLists(range);
    if (!lgl_api_outside_begin(c) || lgl_cae_refuse(c))
        return 0;
    if (range < 0) {
        lgl_state_error(&c->st, GL_INVALID_VALUE);
        return 0;
    }
    if (range == 0)
        return 0;
    lgl_dl_space *s = c->dl.space;
    pthread_mutex_lock(&s->lock);
    /* As Mesa: the names after the largest ever used while they fit,
     * else the first gap of `range` free names after 0. */
    GLuint first = s->max_name + 1;
    if (UINT32_MAX - 1 - (GLuint)range <= s->max_name) {
        first = 1;
        for (size_t i = lower_bound(s, 1); i < s->count; i++) {
            if (s->names[i].name - first >= (GLuint)range)
                break;
            first = s->names[i].name + 1;
        }
    }
    /* GL creates an empty list for each name (glIsList is true). */
    bool ok = first != 0 && (GLuint)range - 1 <= UINT32_MAX - first;
    for (GLsizei k = 0; ok && k < range; k++) {
        lgl_dl_name *e = insert(s, first + (GLuint)k);
        lgl_dlist *l = e ? calloc(1, sizeof *l) : NULL;
        ok = l != NULL;
        if (ok) {
            l->refs = 1;
            e->list = l;
        }
    }
    pthread_mutex_unlock(&s->lock);
    if (!ok) {
        lgl_state_error(&c->st, GL_OUT_OF_MEMORY);
        return 0;
    }
    return first;
}

void lgl_h_glDeleteLists(GLuint list, GLsizei range)
{
    lgl_context *c = lgl_cur();
    if (c->bypass) {
        c->gl.DeleteLists(list, range);
        return;
    }
    if (!lgl_api_outside_begin(c) || lgl_cae_refuse(c))
        return;
    if (range < 0) {
        lgl_state_error(&c->st, GL_INVALID_VALUE);
        return;
    }
    lgl_dl_space *s = c->dl.space;
    pthread_mutex_lock(&s->lock);
    size_t i = lower_bound(s, list), j = i;
    uint64_t end = (uint64_t)list + (uint64_t)range;
    while (j < s->count && s->names[j].name < end) {
        list_unref(s->names[j].list);
        j++;
    }
    if (j > i) /* names may still be NULL: memmove wants valid pointers even for 0 bytes */
        memmove(&s->names[i], &s->names[j], (s->count - j) * sizeof *s->names);
    s->count -= j - i;
    pthread_mutex_unlock(&s->lock);
}

GLboolean lgl_h_glIsList(GLuint list)
{
    lgl_context *c = lgl_cur();
    if (c->bypass)
        return c->gl.IsList(list);
    if (!lgl_api_outside_begin(c) || lgl_cae_refuse(c))
        return GL_FALSE;
    lgl_dlist *l = acquire(c->dl.space, list);
    list_unref(l);
    return l ? GL_TRUE : GL_FALSE;
}

/* ---- image commands: the unpack state goes with the data ---- */

static const GLenum unpack_pnames[] = {
    GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS,
    GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES,
};
enum { UNPACK_COUNT = sizeof unpack_pnames / sizeof unpack_pnames[0] };

bool lgl_dl_backend_in_begin(const lgl_context *c) { return c->st.in_begin && !c->imm.buffering; }

void lgl_dl_rec_unpack(lgl_context *c, bool push)
{
    if (lgl_dl_backend_in_begin(c))
        return;
    if (!push) {
        lgl_dl_append(c, LGL_DL_UNPACK_POP, 0);
        return;
    }
    /* The last slot: a pixel buffer was bound, so the command keeps its
     * offset and replay reads the buffer bound then. */
    GLint v[UNPACK_COUNT + 1];
    for (int i = 0; i < UNPACK_COUNT; i++)
        c->gl.GetIntegerv(unpack_pnames[i], &v[i]);
    c->gl.GetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &v[UNPACK_COUNT]);
    unsigned char *p = lgl_dl_append(c, LGL_DL_UNPACK_PUSH, sizeof v);
    if (p)
        memcpy(p, v, sizeof v);
}

GLuint lgl_dl_unpack_buffer(lgl_context *c)
{
    const lgl_gl_table *gl = &c->gl;
    if (!gl->BindBuffer || !gl->GetBufferSubData || !gl->GetBufferParameteriv || lgl_dl_backend_in_begin(c))
        return 0; /* no buffer objects underneath, or no query allowed */
    /* A backend without pixel buffers refuses the query: that error is
     * litgl's, an error the program had pending is kept. */
    GLenum pending = gl->GetError();
    GLint buffer = 0;
    gl->GetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &buffer);
    while (gl->GetError() != GL_NO_ERROR) {
    }
    if (pending != GL_NO_ERROR)
        lgl_state_error(&c->st, pending);
    if (buffer)
        gl->BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    return (GLuint)buffer;
}

bool lgl_dl_unpack_read(lgl_context *c, GLuint buffer, const void **ptr, size_t bytes, void **copy)
{
    const lgl_gl_table *gl = &c->gl;
    uintptr_t offset = (uintptr_t)*ptr;
    *copy = NULL;
    gl->BindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer);
    GLint size = 0, mapped = GL_FALSE;
    gl->GetBufferParameteriv(GL_PIXEL_UNPACK_BUFFER, GL_BUFFER_SIZE, &size);
    gl->GetBufferParameteriv(GL_PIXEL_UNPACK_BUFFER, GL_BUFFER_MAPPED, &mapped);
    /* GL: reading past the buffer's end, or from a mapped buffer, is
     * GL_INVALID_OPERATION. */
    if (mapped || size < 0 || offset > (size_t)size || bytes > (size_t)size - offset) {
        lgl_state_error(&c->st, GL_INVALID_OPERATION);
        return false;
    }
    if (bytes > 0) {
        *copy = malloc(bytes);
        if (!*copy) {
            lgl_state_error(&c->st, GL_OUT_OF_MEMORY);
            return false;
        }
        gl->GetBufferSubData(GL_PIXEL_UNPACK_BUFFER, (GLintptr)offset, (GLsizeiptr)bytes, *copy);
    }
    gl->BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    *ptr = *copy;
    return true;
}

void lgl_dl_unpack_restore(lgl_context *c, GLuint buffer, void *copy)
{
    free(copy);
    c->gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer);
}

void lgl_dl_rec_error(lgl_context *c, GLenum error)
{
    unsigned char *p = lgl_dl_append(c, LGL_DL_ERROR, sizeof error);
    if (p)
        memcpy(p, &error, sizeof error);
}

bool lgl_dl_attrib_index_ok(lgl_context *c, GLuint index)
{
    GLint max = 16;
    if (!lgl_dl_backend_in_begin(c))
        c->gl.GetIntegerv(GL_MAX_VERTEX_ATTRIBS, &max);
    return index < (GLuint)max;
}

void lgl_dl_rec_draw_mark(lgl_context *c, bool begin)
{
    lgl_dl_append(c, begin ? LGL_DL_DRAW_BEGIN : LGL_DL_DRAW_END, 0);
}

/* Mesa's list of an array draw does not update the current attributes:
 * they are put back as they were before the draw. */
static void save_current(lgl_context *c)
{
    lgl_dl_state *d = &c->dl;
    const lgl_state *s = &c->st;
    memcpy(d->saved_color, s->color, sizeof d->saved_color);
    memcpy(d->saved_normal, s->normal, sizeof d->saved_normal);
    memcpy(d->saved_secondary, s->secondary, sizeof d->saved_secondary);
    int units = s->limits.max_texture_coords < 8 ? s->limits.max_texture_coords : 8;
    for (int u = 0; u < units; u++)
        memcpy(d->saved_texcoord[u], s->texcoord[u], sizeof d->saved_texcoord[u]);
    /* The backend is outside any glBegin here (a draw inside one is
     * refused before this), so it can be asked. */
    d->saved_fog_coord = 0.0f;
    if (c->gl.FogCoordf)
        c->gl.GetFloatv(GL_CURRENT_FOG_COORD, &d->saved_fog_coord);
    d->saved_edge_flag = GL_TRUE;
    c->gl.GetBooleanv(GL_EDGE_FLAG, &d->saved_edge_flag);
}

static void restore_current(lgl_context *c)
{
    lgl_dl_state *d = &c->dl;
    lgl_x_Color4fv(c, d->saved_color);
    lgl_x_Normal3fv(c, d->saved_normal);
    lgl_x_SecondaryColor3fv(c, d->saved_secondary);
    int units = c->st.limits.max_texture_coords < 8 ? c->st.limits.max_texture_coords : 8;
    for (int u = 0; u < units; u++)
        lgl_x_MultiTexCoord4fv(c, GL_TEXTURE0 + (GLenum)u, d->saved_texcoord[u]);
    if (c->gl.FogCoordf)
        lgl_x_FogCoordf(c, d->saved_fog_coord);
    lgl_x_EdgeFlag(c, d->saved_edge_flag);
}

void lgl_dl_replay_special(lgl_context *c, unsigned command, const unsigned char *data)
{
    const lgl_gl_table *gl = &c->gl;
    if (command == LGL_DL_DRAW_BEGIN) {
        save_current(c);
    } else if (command == LGL_DL_DRAW_END) {
        restore_current(c);
    } else if (command == LGL_DL_ERROR) {
        GLenum e;
        memcpy(&e, data, sizeof e);
        lgl_state_error(&c->st, e);
    } else if (c->st.in_begin) {
        /* The image command between push and pop is not allowed here and
         * raises GL_INVALID_OPERATION alone; a backend inside its own
         * glBegin would raise more errors for the pixel-store calls. */
        return;
    } else if (command == LGL_DL_UNPACK_PUSH) {
        GLint v[UNPACK_COUNT + 1];
        memcpy(v, data, sizeof v);
        gl->PushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
        for (int i = 0; i < UNPACK_COUNT; i++)
            gl->PixelStorei(unpack_pnames[i], v[i]);
        /* Data copied into the list is client memory: no pixel buffer
         * may be bound while it is read. */
        c->dl.saved_unpack_buffer = 0;
        if (!v[UNPACK_COUNT]) {
            gl->GetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &c->dl.saved_unpack_buffer);
            if (c->dl.saved_unpack_buffer)
                gl->BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
        }
    } else if (command == LGL_DL_UNPACK_POP) {
        if (c->dl.saved_unpack_buffer)
            gl->BindBuffer(GL_PIXEL_UNPACK_BUFFER, (GLuint)c->dl.saved_unpack_buffer);
        gl->PopClientAttrib();
    }
}
