/* A display list's glBegin/glEnd blocks replayed as ready vertex arrays.
 *
 * Replayed record by record, a block of N vertices costs N dispatches of
 * each attribute command and N buffered vertices, every time the list is
 * called, although the list fixes every value in it.  So at glEndList the
 * blocks made only of glBegin, vertex attribute commands (glVertex,
 * glNormal, glColor, glTexCoord in their common forms) and glEnd are
 * found; the first lit replay of one runs its records as always and keeps
 * the buffered vertices (what litgl's own conversions made of the list's
 * values); later lit replays hand those vertices to the glBegin/glEnd path
 * in one step (lgl_vertex_replay_block), which lights and draws them as the
 * records would have: same vertices, same mode, the list's quads still
 * drawn indexed.
 *
 * What the list does not fix comes from the state at replay: vertices
 * before an attribute's first command in the block take its current value
 * then.  A block not lit (lighting off, bypass, a program), or called
 * inside the program's glBegin, replays its records. */
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "api.h"
#include "dlist.h"
#include "dlist_block.h"

enum { ATTR_OTHER, ATTR_VERTEX, ATTR_NORMAL, ATTR_COLOR, ATTR_TEXCOORD };

#define LGL_FORMS(name, t) case LGL_GL_##name##t: case LGL_GL_##name##t##v:
#define LGL_SIFD(name) LGL_FORMS(name, s) LGL_FORMS(name, i) LGL_FORMS(name, f) LGL_FORMS(name, d)
#define LGL_COLOR_TYPES(name)                                                                            \
    LGL_FORMS(name, b) LGL_FORMS(name, ub) LGL_FORMS(name, s) LGL_FORMS(name, us) LGL_FORMS(name, i)     \
    LGL_FORMS(name, ui) LGL_FORMS(name, f) LGL_FORMS(name, d)

/* Which current attribute a command sets (the forms litgl handles in
 * src/api/immediate.c, each of which only sets its value there while a
 * lit glBegin/glEnd buffers), or ATTR_OTHER. */
static int attr_of(unsigned command)
{
    switch (command) {
    LGL_SIFD(Vertex2)
    LGL_SIFD(Vertex3)
    LGL_SIFD(Vertex4)
        return ATTR_VERTEX;
    LGL_FORMS(Normal3, b)
    LGL_FORMS(Normal3, s)
    LGL_FORMS(Normal3, i)
    LGL_FORMS(Normal3, f)
    LGL_FORMS(Normal3, d)
        return ATTR_NORMAL;
    LGL_COLOR_TYPES(Color3)
    LGL_COLOR_TYPES(Color4)
        return ATTR_COLOR;
    LGL_SIFD(TexCoord1)
    LGL_SIFD(TexCoord2)
    LGL_SIFD(TexCoord3)
    LGL_SIFD(TexCoord4)
        return ATTR_TEXCOORD;
    default:
        return ATTR_OTHER;
    }
}

/* The vertices of one block, kept at its first lit replay. */
typedef struct block_data {
    lgl_vertex_block v;
    float *arrays; /* pos, nrm, col, tex: one allocation */
} block_data;

typedef struct lgl_dl_block {
    size_t begin_at, end_rec, end_at; /* the glBegin record, the glEnd record, just past it */
    size_t vertices;          /* glVertex records */
    size_t from[3];           /* normal, colour, texcoord: glVertex records before the first set */
    bool set[3];              /* set at all in the block */
    _Atomic(block_data *) data;
    atomic_bool refused;      /* its first lit replay did not buffer as expected */
} lgl_dl_block;

struct lgl_dl_blocks {
    size_t count;
    lgl_dl_block b[];
};

static uint32_t record_command(const lgl_dlist *l, size_t at)
{
    uint32_t head[2];
    memcpy(head, l->data + at, sizeof head);
    return head[0];
}

static size_t record_next(const lgl_dlist *l, size_t at)
{
    uint32_t head[2];
    memcpy(head, l->data + at, sizeof head);
    return at + 8 + ((head[1] + 7) & ~(size_t)7);
}

/* The block starting with the glBegin record at `at`, if it is one of
 * plain attribute commands closed by glEnd; *b filled, true. */
static bool scan_block(const lgl_dlist *l, size_t at, lgl_dl_block *b)
{
    memset(b, 0, sizeof *b);
    b->begin_at = at;
    for (int k = 0; k < 3; k++)
        b->from[k] = SIZE_MAX;
    for (at = record_next(l, at); at < l->size; at = record_next(l, at)) {
        uint32_t cmd = record_command(l, at);
        if (cmd == LGL_GL_End) {
            b->end_rec = at;
            b->end_at = record_next(l, at);
            for (int k = 0; k < 3; k++)
                if (!b->set[k])
                    b->from[k] = b->vertices;
            return b->vertices > 0 && b->vertices < LGL_VERTEX_BLOCK_MAX;
        }
        int a = attr_of(cmd);
        if (a == ATTR_OTHER)
            return false;
        if (a == ATTR_VERTEX) {
            b->vertices++;
        } else if (!b->set[a - ATTR_NORMAL]) {
            b->set[a - ATTR_NORMAL] = true;
            b->from[a - ATTR_NORMAL] = b->vertices;
        }
    }
    return false;
}

void lgl_dl_blocks_scan(lgl_dlist *l)
{
    size_t n = 0, cap = 0;
    lgl_dl_blocks *bs = NULL;
    size_t at = 0;
    while (at < l->size) {
        lgl_dl_block b;
        if (record_command(l, at) != LGL_GL_Begin || !scan_block(l, at, &b)) {
            at = record_next(l, at);
            continue;
        }
        if (n == cap) {
            cap = cap ? 2 * cap : 4;
            lgl_dl_blocks *p = realloc(bs, sizeof *bs + cap * sizeof bs->b[0]);
            if (!p)
                break; /* without memory the remaining blocks replay their records */
            bs = p;
        }
        bs->b[n] = b;
        atomic_init(&bs->b[n].data, NULL);
        atomic_init(&bs->b[n].refused, false);
        n++;
        at = b.end_at;
    }
    if (bs)
        bs->count = n;
    l->blocks = bs;
}

void lgl_dl_blocks_free(lgl_dl_blocks *bs)
{
    if (!bs)
        return;
    for (size_t i = 0; i < bs->count; i++) {
        block_data *d = atomic_load_explicit(&bs->b[i].data, memory_order_acquire);
        if (d)
            free(d->arrays);
        free(d);
    }
    free(bs);
}

lgl_dl_block *lgl_dl_block_at(lgl_dl_blocks *bs, size_t *cursor, size_t at)
{
    while (bs && *cursor < bs->count && bs->b[*cursor].begin_at < at)
        ++*cursor;
    return bs && *cursor < bs->count && bs->b[*cursor].begin_at == at ? &bs->b[*cursor] : NULL;
}

/* The buffered vertices of a block just replayed up to its glEnd, with
 * the current attributes its commands left; NULL when the buffer is not
 * the block's plain vertices (a piece flushed, a glMaterial or another
 * attribute in between: not expected from the scan, but then the records
 * stay the way to replay it). */
static block_data *keep(const lgl_context *c, const lgl_dl_block *b)
{
    const lgl_immediate *im = &c->imm;
    const lgl_state *s = &c->st;
    size_t n = im->count;
    if (!s->in_begin || !im->buffering || im->mode == GL_PATCHES || n != b->vertices || im->nevents || im->varied || im->secondary_set)
        return NULL;
    block_data *d = calloc(1, sizeof *d);
    float *a = d ? malloc(n * 15 * sizeof(float)) : NULL;
    if (!a) {
        free(d);
        return NULL;
    }
    memcpy(a, im->pos, n * 4 * sizeof(float));
    memcpy(a + 4 * n, im->nrm, n * 3 * sizeof(float));
    memcpy(a + 7 * n, im->col, n * 4 * sizeof(float));
    memcpy(a + 11 * n, im->tex, n * 4 * sizeof(float));
    d->arrays = a;
    lgl_vertex_block *v = &d->v;
    v->mode = im->mode;
    v->count = n;
    v->pos = a;
    v->nrm = a + 4 * n;
    v->col = a + 7 * n;
    v->tex = a + 11 * n;
    memcpy(v->from, b->from, sizeof v->from);
    memcpy(v->set, b->set, sizeof v->set);
    memcpy(v->normal, s->normal, sizeof v->normal);
    memcpy(v->color, s->color, sizeof v->color);
    memcpy(v->texcoord, s->texcoord[0], sizeof v->texcoord);
    return d;
}

/* The block's records, as replay() runs them, keeping its vertices when
 * they are the block's alone. */
static void replay_keeping(lgl_context *c, const lgl_dlist *l, lgl_dl_block *b)
{
    size_t at = b->begin_at, end = 0;
    for (; at < b->end_at; at = record_next(l, at)) {
        uint32_t cmd = record_command(l, at);
        if (cmd == LGL_GL_End)
            end = at;
        else
            lgl_dl_replay_record(c, cmd, l->data + at + 8);
    }
    block_data *d = keep(c, b), *none = NULL;
    if (!d)
        atomic_store_explicit(&b->refused, true, memory_order_relaxed);
    else if (!atomic_compare_exchange_strong_explicit(&b->data, &none, d, memory_order_acq_rel,
                                                      memory_order_acquire)) {
        free(d->arrays); /* another thread replaying the same list kept it first */
        free(d);
    }
    lgl_dl_replay_record(c, LGL_GL_End, l->data + end + 8);
}

size_t lgl_dl_block_last(const lgl_dl_block *b) { return b->end_rec; }

bool lgl_dl_block_run(lgl_context *c, const lgl_dlist *l, lgl_dl_block *b)
{
    if (c->st.in_begin || !lgl_vertex_lit(c) || atomic_load_explicit(&b->refused, memory_order_relaxed))
        return false;
    block_data *d = atomic_load_explicit(&b->data, memory_order_acquire);
    if (d && !lgl_valid_mode(d->v.mode))
        return false;
    if (d)
        lgl_vertex_replay_block(c, &d->v);
    else
        replay_keeping(c, l, b);
    return true;
}
