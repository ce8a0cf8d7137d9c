/* Emission of a lit draw.  The backend keeps GL_LIGHTING off (litgl owns
 * it), so a lit draw is an ordinary coloured draw: litgl's colours go in
 * as a colour array, separate specular as the secondary colour with colour
 * sum, and two-sided lighting as two culled passes, so that facing is
 * decided by the backend's own rasterizer exactly as GL decides it.
 * litgl's arrays are client memory, so they are given with buffer 0 bound;
 * the program's pointers, bindings and lock are put back afterwards -- all
 * but the colour array, which stays litgl's from one lit draw to the next
 * (a per-object program changes the backend's vertex arrays twice per
 * object otherwise) and is given back by lgl_backend_return_arrays the
 * moment anything else reaches the backend (context.h, lgl_arrays_settle).
 * After a plain lit glBegin/glEnd the immediate-mode vertex, normal and
 * texture arrays stay lent the same way (imm_lendable), so that the next
 * object's glBegin/glEnd or glCallList need not set them up again. */
#include "backend.h"
#include "context.h"

static bool is_polygon(GLenum mode)
{
    return mode >= GL_TRIANGLES && mode <= GL_POLYGON;
}

static void draw(const lgl_gl_table *gl, const lgl_emit_call *e)
{
    if (e->elements && e->ranged && gl->DrawRangeElements)
        gl->DrawRangeElements(e->mode, e->start, e->end, e->count, e->type, e->indices);
    else if (e->elements)
        gl->DrawElements(e->mode, e->count, e->type, e->indices);
    else
        gl->DrawArrays(e->mode, e->first, e->count);
}

/* The colour array set only when it points elsewhere than the lent one
 * already does: a per-object program lights every object into the same
 * scratch, and each glColorPointer makes the backend validate its vertex
 * arrays again at the next draw. */
static void pass(lgl_context *c, const lgl_emit_call *e, const float *color, const float *secondary)
{
    const lgl_gl_table *gl = &c->gl;
    if (c->lent_color != color) {
        gl->ColorPointer(4, GL_FLOAT, 0, color);
        c->lent_color = color;
    }
    if (secondary)
        gl->SecondaryColorPointer(3, GL_FLOAT, 4 * sizeof(float), secondary);
    draw(gl, e);
}

static void set_client(const lgl_gl_table *gl, GLenum cap, bool on)
{
    if (on)
        gl->EnableClientState(cap);
    else
        gl->DisableClientState(cap);
}

static void set_cap(const lgl_gl_table *gl, GLenum cap, bool on)
{
    if (on)
        gl->Enable(cap);
    else
        gl->Disable(cap);
}

/* The backend's GL_ARRAY_BUFFER binding while litgl emits: a pointer to
 * litgl's memory is set with buffer 0 bound, a pointer of the program's
 * with the buffer its gl*Pointer call captured. */
typedef struct binder {
    const lgl_gl_table *gl;
    GLuint bound;
} binder;

static void bind_to(binder *b, GLuint name)
{
    if (b->bound != name) {
        b->gl->BindBuffer(GL_ARRAY_BUFFER, name);
        b->bound = name;
    }
}

static void restore_array(binder *b, GLenum cap, const lgl_client_array *a, GLuint buffer,
                          void (APIENTRY *set)(GLint, GLenum, GLsizei, const void *))
{
    bind_to(b, buffer);
    set(a->bgra ? GL_BGRA : a->size, a->type, a->stride, a->ptr);
    set_client(b->gl, cap, a->enabled);
}

/* Immediate mode: litgl's buffers become the vertex arrays, and every other
 * array the program enabled is switched off for the draw.  A texture
 * unit, fog coordinate or edge flag litgl has no array for (unchanged
 * since glBegin) comes from the backend's current value. */
static bool imm_texcoords(bool tex0_constant, unsigned varied, int u)
{
    return (u == 0 && !tex0_constant) || (varied & (1u << u));
}

static void bind_immediate(const lgl_gl_table *gl, const lgl_state *s, const lgl_immediate *im)
{
    gl->VertexPointer(4, GL_FLOAT, 0, im->pos);
    gl->NormalPointer(GL_FLOAT, 0, im->nrm);
    set_client(gl, GL_VERTEX_ARRAY, true);
    set_client(gl, GL_NORMAL_ARRAY, true);
    for (int u = 0; u < s->limits.max_texture_coords; u++) {
        bool ours = imm_texcoords(im->tex0_constant, im->varied, u);
        if (!ours && !s->texcoord_array[u].enabled)
            continue;
        gl->ClientActiveTexture(GL_TEXTURE0 + u);
        if (ours)
            gl->TexCoordPointer(4, GL_FLOAT, 0, u == 0 ? im->tex : im->texn[u]);
        set_client(gl, GL_TEXTURE_COORD_ARRAY, ours);
    }
    if (im->varied & LGL_VARIED_FOG)
        gl->FogCoordPointer(GL_FLOAT, 0, im->fog);
    if (s->fog_coord_array || (im->varied & LGL_VARIED_FOG))
        set_client(gl, GL_FOG_COORD_ARRAY, im->varied & LGL_VARIED_FOG);
    if (im->varied & LGL_VARIED_EDGE)
        gl->EdgeFlagPointer(0, im->edge);
    if (s->edge_flag_array || (im->varied & LGL_VARIED_EDGE))
        set_client(gl, GL_EDGE_FLAG_ARRAY, im->varied & LGL_VARIED_EDGE);
    if (s->index_array)
        set_client(gl, GL_INDEX_ARRAY, false);
}

static void unbind_immediate(binder *b, const lgl_state *s, bool tex0_constant, unsigned varied)
{
    const lgl_gl_table *gl = b->gl;
    restore_array(b, GL_VERTEX_ARRAY, &s->vertex_array, s->buffer_binding.vertex, gl->VertexPointer);
    bind_to(b, s->buffer_binding.normal);
    gl->NormalPointer(s->normal_array.type, s->normal_array.stride, s->normal_array.ptr);
    set_client(gl, GL_NORMAL_ARRAY, s->normal_array.enabled);
    for (int u = 0; u < s->limits.max_texture_coords; u++) {
        if (!imm_texcoords(tex0_constant, varied, u) && !s->texcoord_array[u].enabled)
            continue;
        gl->ClientActiveTexture(GL_TEXTURE0 + u);
        restore_array(b, GL_TEXTURE_COORD_ARRAY, &s->texcoord_array[u], s->buffer_binding.texcoord[u],
                      gl->TexCoordPointer);
    }
    gl->ClientActiveTexture(GL_TEXTURE0 + s->client_active_texture);
    if (varied & LGL_VARIED_FOG) {
        const lgl_client_array *f = &s->fog_coord_pointer;
        bind_to(b, s->buffer_binding.fog_coord);
        gl->FogCoordPointer(f->type ? f->type : GL_FLOAT, f->stride, f->ptr);
    }
    if (s->fog_coord_array || (varied & LGL_VARIED_FOG))
        set_client(gl, GL_FOG_COORD_ARRAY, s->fog_coord_array);
    if (varied & LGL_VARIED_EDGE) {
        bind_to(b, s->buffer_binding.edge_flag);
        gl->EdgeFlagPointer(s->edge_flag_pointer.stride, s->edge_flag_pointer.ptr);
    }
    if (s->edge_flag_array || (varied & LGL_VARIED_EDGE))
        set_client(gl, GL_EDGE_FLAG_ARRAY, s->edge_flag_array);
    if (s->index_array)
        set_client(gl, GL_INDEX_ARRAY, true);
}

/* Two-sided lighting: the front colours on front faces and the back colours
 * on back faces, with the program's own culling still in force.  The
 * pass-through program keeps the draw order (twoside.c); without it, two
 * culled passes. */
static void two_sided(lgl_context *c, const lgl_emit_call *e)
{
    const lgl_gl_table *gl = &c->gl;
    const lgl_state *s = &c->st;
    if (s->cull_face) {
        if (s->cull_mode == GL_FRONT)
            pass(c, e, e->back, e->back_sec);
        else
            pass(c, e, e->front, e->front_sec); /* GL_BACK; FRONT_AND_BACK draws no polygon */
        return;
    }
    c->lent_color = NULL; /* the pass-through program sets the colour array itself */
    if (lgl_twoside_program_draw(c, e, draw))
        return;
    gl->Enable(GL_CULL_FACE);
    gl->CullFace(GL_BACK);
    pass(c, e, e->front, e->front_sec);
    gl->CullFace(GL_FRONT);
    pass(c, e, e->back, e->back_sec);
    gl->CullFace(s->cull_mode);
    gl->Disable(GL_CULL_FACE);
}

/* Immediate-mode arrays may stay lent after the draw when they are the
 * plain set (no varied unit, fog or edge flag), one pass draws them, and
 * no lock could cache them. */
static bool imm_lendable(const lgl_state *s, const lgl_emit_call *e)
{
    return e->imm && e->imm->varied == 0 && !e->back && !s->array_lock.locked;
}

/* True when the backend already has exactly these immediate arrays. */
static bool imm_already_lent(const lgl_context *c, const lgl_immediate *im)
{
    const struct lgl_imm_lent *l = &c->imm_lent;
    return l->active && im->varied == 0 && l->tex0_constant == im->tex0_constant && l->pos == im->pos &&
           l->nrm == im->nrm && (im->tex0_constant || l->tex == im->tex);
}

static void give_back_immediate(lgl_context *c, binder *b)
{
    unbind_immediate(b, &c->st, c->imm_lent.tex0_constant, 0);
    c->imm_lent.active = false;
}

/* Whether some array of the program's has a negative stride.  Mesa takes
 * such a pointer and raises GL_INVALID_VALUE, again each time litgl hands
 * it back after a draw: an error that is not the program's then. */
static bool backwards_arrays(const lgl_state *s)
{
    /* one sign bit of all the strides ORed: no branch per array, every draw asks */
    GLsizei any = s->vertex_array.stride | s->normal_array.stride | s->color_array.stride |
                  s->secondary_array.stride | s->fog_coord_pointer.stride | s->edge_flag_pointer.stride;
    for (int u = 0; u < LGL_MAX_TEXTURE_UNITS; u++)
        any |= s->texcoord_array[u].stride;
    return any < 0;
}

/* Around a hand-back with such arrays: the backend's pending error is kept
 * (as litgl's, so it stays the first) and what the hand-back raised is
 * dropped. */
static GLenum quiet_begin(lgl_context *c, bool quiet) { return quiet ? c->gl.GetError() : GL_NO_ERROR; }

static void quiet_end(lgl_context *c, bool quiet, GLenum pending)
{
    if (!quiet)
        return;
    while (c->gl.GetError() != GL_NO_ERROR) {
    }
    if (pending != GL_NO_ERROR)
        lgl_state_error(&c->st, pending);
}

/* With generic attribute 0's array enabled, the backend's compatibility
 * context takes positions from it in place of the vertex array: litgl's
 * own positions (immediate mode, compacted draws) need it off for the
 * draw.  True when it was on. */
static bool generic0_off(const lgl_context *c, const lgl_emit_call *e)
{
    const lgl_gl_table *gl = &c->gl;
    if (!e->imm || !c->generic0_seen || !gl->GetVertexAttribiv || !gl->DisableVertexAttribArray)
        return false;
    GLint on = 0;
    gl->GetVertexAttribiv(0, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &on);
    if (on)
        gl->DisableVertexAttribArray(0);
    return on != 0;
}

static void emit_lit(lgl_context *c, const lgl_emit_call *e)
{
    const lgl_gl_table *gl = &c->gl;
    const lgl_state *s = &c->st;
    bool separate = e->front_sec != NULL;
    bool on_object0 = lgl_vao_emit_begin(c); /* litgl's client arrays need object 0 */
    bool generic0 = generic0_off(c, e);

    /* Locked arrays may be cached by the backend: litgl's pointer changes
     * must not happen under the lock. */
    if (s->array_lock.locked)
        gl->UnlockArraysEXT();
    binder b = {.gl = gl, .bound = s->buffer_binding.array};
    bind_to(&b, 0);
    bool unbind_elements = e->client_indices && s->buffer_binding.element;
    if (unbind_elements)
        gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    bool reuse = e->imm && imm_already_lent(c, e->imm);
    if (c->imm_lent.active && !reuse) {
        give_back_immediate(c, &b);
        bind_to(&b, 0);
    }
    if (e->imm && !reuse)
        bind_immediate(gl, s, e->imm);
    if (!c->color_lent) {
        set_client(gl, GL_COLOR_ARRAY, true);
        c->lent_color = NULL; /* the backend's colour pointer is the program's */
    }
    c->color_lent = true;
    /* With lighting on, colour sum always applies and the secondary colour
     * is lighting's: the specular sum, or zero. */
    if (separate)
        set_client(gl, GL_SECONDARY_COLOR_ARRAY, true);
    else if (s->secondary_array.enabled)
        set_client(gl, GL_SECONDARY_COLOR_ARRAY, false);
    if (separate != s->color_sum)
        set_cap(gl, GL_COLOR_SUM, separate);

    if (e->back && is_polygon(e->mode))
        two_sided(c, e);
    else
        pass(c, e, e->front, e->front_sec);

    if (separate != s->color_sum)
        set_cap(gl, GL_COLOR_SUM, s->color_sum);
    if (separate || s->secondary_array.enabled)
        restore_array(&b, GL_SECONDARY_COLOR_ARRAY, &s->secondary_array, s->buffer_binding.secondary,
                      gl->SecondaryColorPointer);
    if (imm_lendable(s, e)) {
        c->imm_lent = (struct lgl_imm_lent){.active = true, .tex0_constant = e->imm->tex0_constant,
                                            .pos = e->imm->pos, .nrm = e->imm->nrm, .tex = e->imm->tex};
    } else if (e->imm) {
        unbind_immediate(&b, s, e->imm->tex0_constant, e->imm->varied);
    }
    bind_to(&b, s->buffer_binding.array);
    if (unbind_elements)
        gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, s->buffer_binding.element);
    if (s->array_lock.locked)
        gl->LockArraysEXT(s->array_lock.first, s->array_lock.count);
    if (generic0)
        gl->EnableVertexAttribArray(0);
    if (on_object0)
        lgl_vao_emit_end(c);
}

void lgl_emit_lit(lgl_context *c, const lgl_emit_call *e)
{
    bool quiet = backwards_arrays(&c->st);
    GLenum pending = quiet_begin(c, quiet);
    emit_lit(c, e);
    quiet_end(c, quiet, pending);
}

static void return_arrays(lgl_context *c)
{
    const lgl_gl_table *gl = &c->gl;
    const lgl_state *s = &c->st;
    c->color_lent = false;
    lgl_current_forwarded(c); /* what follows may change them */
    if (s->array_lock.locked)
        gl->UnlockArraysEXT();
    binder b = {.gl = gl, .bound = s->buffer_binding.array};
    if (c->imm_lent.active)
        give_back_immediate(c, &b);
    restore_array(&b, GL_COLOR_ARRAY, &s->color_array, s->buffer_binding.color, gl->ColorPointer);
    bind_to(&b, s->buffer_binding.array);
    if (s->array_lock.locked)
        gl->LockArraysEXT(s->array_lock.first, s->array_lock.count);
}

void lgl_backend_return_arrays(lgl_context *c)
{
    bool quiet = backwards_arrays(&c->st);
    GLenum pending = quiet_begin(c, quiet);
    return_arrays(c);
    quiet_end(c, quiet, pending);
}

void lgl_backend_sync_bypass(lgl_context *c, bool bypass)
{
    const lgl_gl_table *gl = &c->gl;
    const lgl_state *s = &c->st;
    lgl_arrays_settle(c); /* bypassed draws are the backend's own */
    /* Materials first: with colour material on in the backend, the
     * backend would overwrite them from its current colour anyway. */
    lgl_backend_material_sync(c);
    set_cap(gl, GL_LIGHTING, bypass && s->lighting);
    set_cap(gl, GL_COLOR_MATERIAL, bypass && s->color_material);
}
