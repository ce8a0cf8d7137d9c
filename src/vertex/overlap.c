/* Overlap: a large lit draw of independent primitives is drawn in pieces,
 * and a second thread lights the vertices of the pieces ahead while the
 * backend draws the current one (llvmpipe's vertex and setup work is on
 * the calling thread; its rasterizer threads leave the second core mostly
 * idle during such a draw).
 *
 * The pieces are drawn in the program's order, each a whole number of
 * primitives, so the backend sees the same primitives in the same order
 * as from the one draw.  Every vertex of the draw's range is lit once, as
 * on the serial path, by the same code (colours bit for bit the same), and
 * never written again once a piece that reads it may be drawn.  A piece is
 * drawn only after a mutex hand-over from whichever thread lit it, which
 * orders the writes before the backend's reads. */
#define _POSIX_C_SOURCE 200809L

#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

#include "backend.h"
#include "context.h"
#include "vertex_internal.h"

enum { DEFAULT_MIN_VERTICES = 65536, TARGET_PIECES = 64 };

static pthread_once_t settings_once = PTHREAD_ONCE_INIT;
static size_t min_count; /* 0: never */

/* LITGL_OVERLAP: 0 turns overlap off; N > 0 overlaps draws of at least N
 * vertices (or indices).  Off on a single core. */
static void read_settings(void)
{
    min_count = DEFAULT_MIN_VERTICES;
    const char *v = getenv("LITGL_OVERLAP");
    if (v && *v) {
        char *end;
        unsigned long long n = strtoull(v, &end, 10);
        if (*end == '\0')
            min_count = (size_t)n;
    }
    if (sysconf(_SC_NPROCESSORS_ONLN) < 2)
        min_count = 0;
}

static bool independent(GLenum mode)
{
    return mode == GL_POINTS || mode == GL_LINES || mode == GL_TRIANGLES || mode == GL_QUADS;
}

size_t lgl_overlap_piece_size(GLenum mode, size_t count)
{
    pthread_once(&settings_once, read_settings);
    if (min_count == 0 || count < min_count || !independent(mode))
        return 0;
    /* about TARGET_PIECES pieces, none under half the threshold, each a
     * multiple of 12 (whole points, lines, triangles and quads) */
    size_t size = count / TARGET_PIECES > min_count / 2 ? count / TARGET_PIECES : min_count / 2;
    size = (size + 11) / 12 * 12;
    return size < count ? size : 0;
}

typedef struct span {
    size_t from, to;
} span;

/* The pieces are lit in order, each by whichever thread claims it first:
 * the worker runs ahead, and the drawing thread lights a piece itself when
 * the worker has not reached it (a worker the system has not scheduled
 * then costs no more than the serial path).  A claim takes the vertices of
 * the piece not yet claimed -- at most a span below and a span above the
 * claimed interval -- so two claims never light the same vertex. */
typedef struct ahead {
    lgl_context *c;
    const lgl_lit_source *src;
    lgl_lit_batch out; /* out.front[0] is vertex `first` */
    size_t first;
    const lgl_piece *pieces;
    size_t npieces;
    pthread_mutex_t lock;
    pthread_cond_t lit;
    /* under lock: */
    size_t next;              /* the next piece to claim */
    size_t claimed_lo, claimed_end; /* vertices claimed: [claimed_lo, claimed_end) */
    size_t ready;             /* pieces 0 .. ready-1 are lit */
    bool done[LGL_MAX_PIECES];
} ahead;

static float *at(float *p, size_t k) { return p ? p + 4 * k : NULL; }

static void light_span(ahead *a, span v, float *soa)
{
    if (v.to <= v.from)
        return;
    size_t k = v.from - a->first;
    lgl_lit_batch o = {
        .front = at(a->out.front, k),
        .front_secondary = at(a->out.front_secondary, k),
        .back = at(a->out.back, k),
        .back_secondary = at(a->out.back_secondary, k),
    };
    lgl_light_range_soa(a->c, a->src, v.from, v.to - v.from, &o, soa);
}

/* Claim the next piece (lock held): its number, and the spans to light. */
static bool claim(ahead *a, size_t *p, span v[2])
{
    if (a->next == a->npieces)
        return false;
    *p = a->next++;
    const lgl_piece *q = &a->pieces[*p];
    if (a->claimed_lo == a->claimed_end)
        a->claimed_lo = a->claimed_end = q->lo;
    v[0] = (span){q->lo, q->lo < a->claimed_lo ? a->claimed_lo : q->lo};
    v[1] = (span){a->claimed_end, q->hi + 1 > a->claimed_end ? q->hi + 1 : a->claimed_end};
    a->claimed_lo = v[0].from < a->claimed_lo ? v[0].from : a->claimed_lo;
    a->claimed_end = v[1].to;
    return true;
}

/* Light a claimed piece (lock not held), then mark it lit. */
static void light_piece(ahead *a, size_t p, const span v[2], float *soa)
{
    light_span(a, v[0], soa);
    light_span(a, v[1], soa);
    pthread_mutex_lock(&a->lock);
    a->done[p] = true;
    while (a->ready < a->npieces && a->done[a->ready])
        a->ready++;
    pthread_cond_broadcast(&a->lit);
    pthread_mutex_unlock(&a->lock);
}

static void *light_ahead(void *arg)
{
    ahead *a = arg;
    float *soa = malloc(LGL_SOA_FLOATS * sizeof(float));
    for (;;) {
        size_t p;
        span v[2];
        pthread_mutex_lock(&a->lock);
        bool got = soa && claim(a, &p, v);
        pthread_mutex_unlock(&a->lock);
        if (!got)
            break;
        light_piece(a, p, v, soa);
    }
    free(soa);
    return NULL;
}

/* Wait until piece p is lit, lighting the pieces up to it that the worker
 * has not claimed. */
static void wait_lit(ahead *a, size_t p)
{
    pthread_mutex_lock(&a->lock);
    while (a->ready <= p) {
        size_t q;
        span v[2];
        if (a->next <= p && claim(a, &q, v)) {
            pthread_mutex_unlock(&a->lock);
            light_piece(a, q, v, a->c->scratch.soa);
            pthread_mutex_lock(&a->lock);
        } else {
            pthread_cond_wait(&a->lit, &a->lock);
        }
    }
    pthread_mutex_unlock(&a->lock);
}

bool lgl_draw_overlapped(lgl_context *c, const lgl_emit_call *e, const lgl_lit_source *src, size_t first,
                         const lgl_lit_batch *out, const lgl_piece *pieces, size_t npieces)
{
    if (npieces > LGL_MAX_PIECES)
        return false;
    ahead *a = calloc(1, sizeof *a);
    if (!a)
        return false;
    *a = (ahead){.c = c, .src = src, .out = *out, .first = first, .pieces = pieces, .npieces = npieces};
    if (pthread_mutex_init(&a->lock, NULL) != 0) {
        free(a);
        return false;
    }
    if (pthread_cond_init(&a->lit, NULL) != 0) {
        pthread_mutex_destroy(&a->lock);
        free(a);
        return false;
    }
    pthread_t worker;
    if (pthread_create(&worker, NULL, light_ahead, a) != 0) {
        pthread_cond_destroy(&a->lit);
        pthread_mutex_destroy(&a->lock);
        free(a);
        return false;
    }
    size_t index_size = e->type == GL_UNSIGNED_BYTE ? 1 : e->type == GL_UNSIGNED_SHORT ? 2 : 4;
    for (size_t p = 0; p < npieces; p++) {
        wait_lit(a, p);
        lgl_emit_call piece = *e;
        piece.count = (GLsizei)pieces[p].count;
        if (e->elements) {
            /* an offset into the element buffer, or a client pointer */
            piece.indices = (const void *)((uintptr_t)e->indices + pieces[p].at * index_size);
            piece.ranged = true;
            piece.start = (GLuint)pieces[p].lo;
            piece.end = (GLuint)pieces[p].hi;
        } else {
            piece.first = e->first + (GLint)pieces[p].at;
        }
        lgl_vertex_emit(c, &piece);
    }
    pthread_join(worker, NULL);
    pthread_cond_destroy(&a->lit);
    pthread_mutex_destroy(&a->lock);
    free(a);
    return true;
}
