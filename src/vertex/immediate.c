/* glBegin/glEnd.  Lit: litgl collects the vertices with their current
 * attributes and lights them at glEnd, with the glMaterial calls made in
 * between applied at the vertex they precede.  Unlit: the calls pass
 * straight through to the backend. */
#include <stdlib.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "backend.h"
#include "context.h"
#include "vertex_internal.h"

void lgl_immediate_free(lgl_immediate *im)
{
    free(im->pos);
    free(im->nrm);
    free(im->col);
    free(im->tex);
    free(im->events);
    free(im->seg_material);
    free(im->seg_first);
    free(im->seq);
    lgl_imm_attribs_free(im);
    lgl_buffer_table_unref(im->buffers);
    lgl_eval_free(im->eval);
    memset(im, 0, sizeof *im);
}

static bool reserve(lgl_immediate *im, size_t n)
{
    if (n <= im->cap)
        return true;
    size_t cap = im->cap ? im->cap * 2 : 64;
    float *p = realloc(im->pos, cap * 4 * sizeof(float));
    if (p)
        im->pos = p;
    float *q = realloc(im->nrm, cap * 3 * sizeof(float));
    if (q)
        im->nrm = q;
    float *r = realloc(im->col, cap * 4 * sizeof(float));
    if (r)
        im->col = r;
    float *t = realloc(im->tex, cap * 4 * sizeof(float));
    if (t)
        im->tex = t;
    if (!p || !q || !r || !t || !lgl_imm_attribs_reserve(im, cap))
        return false;
    im->cap = cap;
    return true;
}

/* A glBegin/glEnd of independent primitives is lit and drawn in pieces of
 * IMM_PIECE vertices (flush_full_piece). */
enum { IMM_PIECE = 12 * 4096 };
static void flush_full_piece(lgl_context *c);
/* An unlit glBegin(GL_QUADS) replayed from one of litgl's lists: the
 * backend draws it as it draws its own list's quads when the vertices go
 * into a list of its own (a name it hands out, in a namespace the program
 * does not reach while litgl owns lists). */
static void backend_list_begin(lgl_context *c, bool execute)
{
    lgl_immediate *im = &c->imm;
    const lgl_gl_table *gl = &c->gl;
    if (!im->backend_list)
        im->backend_list = gl->GenLists(1);
    if (!im->backend_list)
        return;
    gl->NewList(im->backend_list, execute ? GL_COMPILE_AND_EXECUTE : GL_COMPILE);
    im->in_backend_list = true;
    im->backend_list_executes = execute;
}

/* Inside its glBegin the backend answers every glGetError with 0: an
 * error it holds from before the block goes into litgl's latch first, to
 * stay the first when litgl refuses a command in the block (seeds
 * 600004, 600014, 600051: glScalef there answered GL_INVALID_OPERATION
 * ahead of an earlier GL_INVALID_ENUM). */
static void take_backend_error(lgl_context *c)
{
    if (c->st.error == GL_NO_ERROR && !c->bypass && c->gl.GetError) /* bypassed, the backend answers */
        c->st.error = c->gl.GetError();
}

void lgl_vertex_begin(lgl_context *c, GLenum mode)
{
    lgl_immediate *im = &c->imm;
    im->mode = mode;
    im->buffering = lgl_vertex_lit(c);
    im->evaluated = false;
    im->count = 0;
    im->nevents = 0;
    im->varied = 0;
    im->secondary_set = false;
    im->tex0_known_constant = false;
    im->from_list = c->dl.depth > 0;
    memcpy(im->tex0_begin, c->st.texcoord[0], sizeof im->tex0_begin);
    lgl_eval_invalidate(im->eval);
    c->st.in_begin = true;
    if (!im->buffering) {
        lgl_arrays_settle(c); /* glBegin is blind to lent arrays: the backend draws this block */
        /* And an unlit block of a list being compiled with
         * GL_COMPILE_AND_EXECUTE: Mesa runs the list's primitive only when
         * it compiles it, and meanwhile its executor is outside glBegin for
         * the commands run at once (src/dlist/cae_window.h); compiling the
         * block into a list of its own keeps the backend outside too.
         * Not when litgl runs a store of such blocks whole: that is when
         * Mesa runs them, and a list of litgl's would leave the backend's
         * current values as its own playback does (the last vertex's).
         * The program's own block goes into a backend list compiled with
         * GL_COMPILE_AND_EXECUTE, which runs it as Mesa runs the
         * program's (cae_current_values); so does a line loop of a store
         * run whole, which leaves Mesa's current values at its first
         * vertex (Mesa draws it as a strip ending there), unless the
         * store ends in an open primitive (glEndList inside the block). */
        bool loop = mode == GL_LINE_LOOP && !c->dl.cae.in_prim;
        bool cae = c->dl.compiling && c->dl.execute && !c->bypass && (!c->dl.cae.whole || loop);
        if ((im->from_list && mode == GL_QUADS) || cae)
            backend_list_begin(c, cae && !im->from_list);
        else
            take_backend_error(c);
        c->gl.Begin(mode);
    }
}

void lgl_vertex_vertex(lgl_context *c, float x, float y, float z, float w)
{
    lgl_immediate *im = &c->imm;
    if (!c->st.in_begin || !im->buffering) {
        c->gl.Vertex4f(x, y, z, w);
        return;
    }
    /* Called once per vertex: the common case (room left, no attribute
     * beyond the four, no piece full) takes no call. */
    if (__builtin_expect(im->count >= im->cap, 0) && !reserve(im, im->count + 1)) {
        lgl_state_error(&c->st, GL_OUT_OF_MEMORY);
        return;
    }
    const lgl_state *s = &c->st;
    size_t i = im->count++;
    float *p = im->pos + 4 * i;
    p[0] = x;
    p[1] = y;
    p[2] = z;
    p[3] = w;
    memcpy(im->nrm + 3 * i, s->normal, 3 * sizeof(float));
    memcpy(im->col + 4 * i, s->color, 4 * sizeof(float));
    memcpy(im->tex + 4 * i, s->texcoord[0], 4 * sizeof(float));
    if (__builtin_expect(im->varied != 0, 0))
        lgl_imm_attribs_store(c, i);
    if (__builtin_expect(im->count >= IMM_PIECE, 0))
        flush_full_piece(c);
}

void lgl_vertex_material_event(lgl_context *c, GLenum face, GLenum pname, const double *v, int n)
{
    lgl_immediate *im = &c->imm;
    if (im->nevents == im->cap_events) {
        size_t cap = im->cap_events ? im->cap_events * 2 : 8;
        lgl_mat_event *e = realloc(im->events, cap * sizeof *e);
        if (!e) {
            lgl_state_error(&c->st, GL_OUT_OF_MEMORY);
            return;
        }
        im->events = e;
        im->cap_events = cap;
    }
    lgl_mat_event *e = &im->events[im->nevents++];
    e->at = im->count;
    e->face = face;
    e->pname = pname;
    memset(e->v, 0, sizeof e->v);
    memcpy(e->v, v, (size_t)n * sizeof(double));
}

/* A recorded glMaterial takes effect in litgl's state and in the backend's
 * mirror of it. */
static void apply_event(lgl_context *c, const lgl_mat_event *e)
{
    lgl_state_material(&c->st, e->face, e->pname, e->v);
    GLfloat f[4] = {(GLfloat)e->v[0], (GLfloat)e->v[1], (GLfloat)e->v[2], (GLfloat)e->v[3]};
    c->gl.Materialfv(e->face, e->pname, f);
}

/* A list's quads as Mesa's list draws them: glDrawElements over the
 * vertices in order (llvmpipe splits an indexed quad along the other
 * diagonal).  Without memory for the indices they stay glDrawArrays. */
static void list_quads(lgl_immediate *im, lgl_emit_call *e)
{
    if (im->seq_cap < im->count) {
        GLuint *p = realloc(im->seq, im->count * sizeof *p);
        if (!p)
            return;
        for (size_t i = im->seq_cap; i < im->count; i++)
            p[i] = (GLuint)i;
        im->seq = p;
        im->seq_cap = im->count;
    }
    e->elements = true;
    e->type = GL_UNSIGNED_INT;
    e->indices = im->seq;
    e->ranged = true;
    e->start = 0;
    e->end = (GLuint)(im->count - 1);
}

/* True when every buffered vertex has unit 0's coordinates of glBegin:
 * the usual glBegin/glEnd without glTexCoord, where binding an array of
 * copies costs the backend more than the draw reads from it. */
static bool tex0_constant(const lgl_immediate *im)
{
    size_t i = 0;
#ifdef __SSE2__
    /* The same bitwise comparison, one vertex per 16-byte load, the
     * lanes' equality accumulated and looked at every 8 vertices. */
    __m128i begin = _mm_loadu_si128((const __m128i *)(const void *)im->tex0_begin);
    for (; i + 8 <= im->count; i += 8) {
        __m128i all = _mm_set1_epi32(-1);
        for (size_t k = 0; k < 8; k++) {
            __m128i t = _mm_loadu_si128((const __m128i *)(const void *)(im->tex + 4 * (i + k)));
            all = _mm_and_si128(all, _mm_cmpeq_epi32(t, begin));
        }
        if (_mm_movemask_epi8(all) != 0xffff)
            return false;
    }
#endif
    for (; i < im->count; i++)
        if (memcmp(im->tex + 4 * i, im->tex0_begin, sizeof im->tex0_begin) != 0)
            return false;
    return true;
}

/* The material vertices from `first` on are lit with, noted for adaptive
 * shading; without memory the notes stop (nseg 0: it steps aside). */
static void note_material(lgl_context *c, size_t first, bool *ok)
{
    lgl_immediate *im = &c->imm;
    if (!*ok)
        return;
    if (im->nseg == im->seg_cap) {
        size_t cap = im->seg_cap ? 2 * im->seg_cap : 8;
        lgl_material_params(*m)[2] = realloc(im->seg_material, cap * sizeof *m);
        if (m)
            im->seg_material = m;
        size_t *f = m ? realloc(im->seg_first, cap * sizeof *f) : NULL;
        if (!f) {
            *ok = false;
            im->nseg = 0;
            return;
        }
        im->seg_first = f;
        im->seg_cap = cap;
    }
    memcpy(im->seg_material[im->nseg], c->st.env.material, sizeof c->st.env.material);
    im->seg_first[im->nseg++] = first;
}

static void light_and_emit(lgl_context *c)
{
    lgl_immediate *im = &c->imm;
    im->tex0_constant = im->tex0_known_constant || tex0_constant(im);
    lgl_lit_batch out;
    if (!lgl_scratch_outputs(c, im->count, &out))
        return;
    lgl_client_array pos = {.enabled = true, .size = 4, .type = GL_FLOAT, .ptr = im->pos};
    lgl_client_array nrm = {.enabled = true, .size = 3, .type = GL_FLOAT, .ptr = im->nrm};
    lgl_client_array col = {.enabled = true, .size = 4, .type = GL_FLOAT, .ptr = im->col};
    lgl_lit_source src = {.vertex = &pos, .normal = &nrm, .color = &col};
    size_t ev = 0;
    bool noted = true;
    im->nseg = 0;
    bool plan_current = true; /* lgl_scratch_outputs brought it up to date */
    for (size_t start = 0; start < im->count;) {
        for (; ev < im->nevents && im->events[ev].at <= start; ev++) {
            apply_event(c, &im->events[ev]);
            plan_current = false;
        }
        size_t stop = ev < im->nevents ? im->events[ev].at : im->count;
        if (im->nevents > 0)
            note_material(c, start, &noted);
        lgl_lit_batch seg = {
            .front = out.front + 4 * start,
            .front_secondary = out.front_secondary ? out.front_secondary + 4 * start : NULL,
            .back = out.back ? out.back + 4 * start : NULL,
            .back_secondary = out.back_secondary ? out.back_secondary + 4 * start : NULL,
        };
        /* only a glMaterial applied since can have changed the plan */
        if (plan_current)
            lgl_light_range_soa(c, &src, start, stop - start, &seg, c->scratch.soa);
        else
            lgl_light_range(c, &src, start, stop - start, &seg);
        plan_current = true;
        start = stop;
    }
    while (ev < im->nevents)
        apply_event(c, &im->events[ev++]);
    lgl_emit_call e = {.mode = im->mode, .first = 0, .count = (GLsizei)im->count, .imm = im,
                       .front = out.front, .front_sec = out.front_secondary,
                       .back = out.back, .back_sec = out.back_secondary};
    if (im->from_list && im->mode == GL_QUADS)
        list_quads(im, &e);
    lgl_vertex_emit(c, &e);
    atomic_fetch_add(&lgl_statistics.lit_draws, 1);
}

/* A glBegin/glEnd of independent primitives is lit and drawn in pieces of
 * IMM_PIECE vertices (a multiple of 1, 2, 3 and 4: whole primitives), so
 * its buffers stay bounded however long it runs; the pieces are the same
 * primitives in the same order, with each glMaterial applied at its
 * vertex.  Strips, loops, fans and polygons stay whole: a boundary would
 * break their connectivity and restart their line stipple. */

static void flush_full_piece(lgl_context *c)
{
    lgl_immediate *im = &c->imm;
    GLenum m = im->mode;
    if (im->count < IMM_PIECE || !(m == GL_POINTS || m == GL_LINES || m == GL_TRIANGLES || m == GL_QUADS))
        return;
    light_and_emit(c);
    im->count = 0;
    im->nevents = 0;
}

/* The backend's current attributes become the last ones the program gave
 * (the lit draw went through arrays and did not touch them); not given
 * again while the backend has them from the last block, which a
 * per-object program's blocks mostly end with (same last normal). */
static void give_current(lgl_context *c)
{
    const lgl_state *s = &c->st;
    struct lgl_sent_current *k = &c->sent_current;
    if (k->valid && c->color_lent && memcmp(k->color, s->color, sizeof k->color) == 0 &&
        memcmp(k->normal, s->normal, sizeof k->normal) == 0 && memcmp(k->tex0, s->texcoord[0], sizeof k->tex0) == 0)
        return;
    c->gl.Color4fv(s->color);
    c->gl.Normal3fv(s->normal);
    c->gl.TexCoord4fv(s->texcoord[0]);
    memcpy(k->color, s->color, sizeof k->color);
    memcpy(k->normal, s->normal, sizeof k->normal);
    memcpy(k->tex0, s->texcoord[0], sizeof k->tex0);
    k->valid = c->color_lent;
}

/* Mesa runs a GL_COMPILE_AND_EXECUTE list's glBegin/glEnd block by
 * replaying the vertices it stored (vbo loopback), so the current values
 * it leaves are those of the last vertex it replays: the block's last
 * vertex, an attribute given after it being stored but not replayed, and
 * for GL_LINE_LOOP the first, which Mesa appends to draw the loop as a
 * strip (seed 400042; fuzz-feedback-found cae-*).  GL would leave the
 * last values given, as the same list does when called later.  A lit
 * block's rows hold each vertex's values. */
static void cae_current_values(lgl_context *c)
{
    lgl_immediate *im = &c->imm;
    lgl_state *s = &c->st;
    size_t i = im->mode == GL_LINE_LOOP ? 0 : im->count - 1;
    memcpy(s->normal, im->nrm + 3 * i, 3 * sizeof(float));
    memcpy(s->color, im->col + 4 * i, 4 * sizeof(float));
    memcpy(s->texcoord[0], im->tex + 4 * i, 4 * sizeof(float));
    for (int u = 1; u < LGL_MAX_TEXTURE_UNITS; u++)
        if ((im->varied & (1u << u)) && im->texn[u])
            memcpy(s->texcoord[u], im->texn[u] + 4 * i, 4 * sizeof(float));
}

/* An unlit block the backend ran from a list of its own compiled with
 * GL_COMPILE_AND_EXECUTE: litgl's copies of the current values follow
 * what that left (they light the next lit vertices). */
static void read_back_current(lgl_context *c)
{
    lgl_state *s = &c->st;
    c->gl.GetFloatv(GL_CURRENT_NORMAL, s->normal);
    c->gl.GetFloatv(GL_CURRENT_COLOR, s->color);
    c->gl.GetFloatv(GL_CURRENT_TEXTURE_COORDS, s->texcoord[s->active_texture]);
}

/* After an unlit block in which the backend evaluated a map: Mesa grows
 * the map's attribute in its current vertex without writing the new
 * components (they keep the value of the attribute after it in its
 * layout), and its evaluation copies that vertex back; the block leaves
 * it as the current value where GL leaves the program's (seed 600025: a
 * glColor3f, a glNormal3b, GL_MAP1_COLOR_4, alpha = the normal's x).
 * litgl hands the backend colours in the program's size (src/api/
 * immediate.c) and takes the current colour back from it.  Texture
 * coordinates still go as four (Mesa also keeps a stale r or q when a
 * glTexCoord2f follows a glTexCoord3f in a block). */
static void read_back_evaluated(lgl_context *c)
{
    lgl_state *s = &c->st;
    c->gl.GetFloatv(GL_CURRENT_COLOR, s->color);
}

void lgl_vertex_end(lgl_context *c)
{
    lgl_immediate *im = &c->imm;
    lgl_state *s = &c->st;
    s->in_begin = false;
    if (!im->buffering) {
        lgl_arrays_settle(c);
        c->gl.End();
        lgl_current_forwarded(c); /* the block's own current values */
        if (im->evaluated && !im->in_backend_list && !im->from_list)
            read_back_evaluated(c);
        if (im->in_backend_list) {
            c->gl.EndList();
            if (im->backend_list_executes)
                read_back_current(c);
            else
                c->gl.CallList(im->backend_list);
            im->in_backend_list = false;
        }
        atomic_fetch_add(&lgl_statistics.forwarded_draws, 1);
        return;
    }
    im->buffering = false;
    if (im->count > 0) {
        light_and_emit(c);
        /* A store litgl replays as Mesa runs it leaves the last replayed
         * vertex's values by itself, but for a line loop's first. */
        if (c->dl.compiling && c->dl.execute && !c->bypass && !im->from_list &&
            (!c->dl.cae.replaying || im->mode == GL_LINE_LOOP))
            cae_current_values(c);
    } else {
        for (size_t ev = 0; ev < im->nevents; ev++)
            apply_event(c, &im->events[ev]);
    }
    give_current(c);
    lgl_imm_attribs_end(c);
    if (s->color_material) {
        lgl_state_apply_color_material(s, s->color);
        c->gl.Materialfv(s->cm_face, s->cm_mode, s->color);
    }
}

/* Rows [from, n) of a block's attribute, the rows before it the current
 * value. */
static void fill_rows(float *dst, const float *src, const float *current, size_t from, size_t n, size_t width)
{
    if (from > n)
        from = n;
    for (size_t i = 0; i < from; i++)
        memcpy(dst + width * i, current, width * sizeof(float));
    memcpy(dst + width * from, src + width * from, (n - from) * width * sizeof(float));
}

void lgl_vertex_replay_block(lgl_context *c, const lgl_vertex_block *b)
{
    lgl_immediate *im = &c->imm;
    lgl_state *s = &c->st;
    lgl_vertex_begin(c, b->mode);
    size_t n = b->count;
    if (!reserve(im, n)) {
        lgl_state_error(s, GL_OUT_OF_MEMORY);
    } else {
        memcpy(im->pos, b->pos, n * 4 * sizeof(float));
        fill_rows(im->nrm, b->nrm, s->normal, b->from[0], n, 3);
        /* Colours are read by the kernel for colour material only, unit
         * 0's rows by the emission only when they vary; adaptive
         * shading reads both.  A block that never sets unit 0 has its
         * glBegin value throughout, which then needs no check. */
        if (s->color_material || c->adaptive)
            fill_rows(im->col, b->col, s->color, b->from[1], n, 4);
        if (b->set[2] || c->adaptive)
            fill_rows(im->tex, b->tex, s->texcoord[0], b->from[2], n, 4);
        im->tex0_known_constant = !b->set[2];
        im->count = n;
    }
    if (b->set[0])
        memcpy(s->normal, b->normal, sizeof b->normal);
    if (b->set[1])
        memcpy(s->color, b->color, sizeof b->color);
    if (b->set[2])
        memcpy(s->texcoord[0], b->texcoord, sizeof b->texcoord);
    lgl_vertex_end(c);
}

void lgl_vertex_array_element(lgl_context *c, GLint i)
{
    lgl_state *s = &c->st;
    bool buffering = s->in_begin && c->imm.buffering;
    if (!buffering)
        c->gl.ArrayElement(i); /* the backend reads the same arrays */
    if (i < 0)
        return;
    float v[4];
    if (s->normal_array.enabled && lgl_fetch_array_element(c, &s->normal_array, i, 3, true, v))
        memcpy(s->normal, v, 3 * sizeof(float));
    if (s->color_array.enabled && lgl_fetch_array_element(c, &s->color_array, i, 4, true, v))
        memcpy(s->color, v, 4 * sizeof(float));
    if (s->secondary_array.enabled && lgl_fetch_array_element(c, &s->secondary_array, i, 3, true, v)) {
        if (buffering)
            lgl_vertex_secondary_color(c, v);
        else
            memcpy(s->secondary, v, 3 * sizeof(float));
    }
    for (int u = 0; u < s->limits.max_texture_coords; u++) {
        if (!s->texcoord_array[u].enabled || !lgl_fetch_array_element(c, &s->texcoord_array[u], i, 4, false, v))
            continue;
        if (buffering)
            lgl_vertex_texcoord(c, u, v);
        else
            memcpy(s->texcoord[u], v, 4 * sizeof(float));
    }
    if (!buffering)
        return;
    /* The backend's current fog coordinate and edge flag are its own;
     * litgl needs them only for the vertices it buffers. */
    if (s->fog_coord_array && lgl_fetch_array_element(c, &s->fog_coord_pointer, i, 1, false, v))
        lgl_vertex_fog_coord(c, v[0]);
    if (s->edge_flag_array && lgl_fetch_array_element(c, &s->edge_flag_pointer, i, 1, false, v))
        lgl_vertex_edge_flag(c, v[0] != 0.0f);
    if (s->vertex_array.enabled && lgl_fetch_array_element(c, &s->vertex_array, i, 4, false, v))
        lgl_vertex_vertex(c, v[0], v[1], v[2], v[3]);
}
