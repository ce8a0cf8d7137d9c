/* Mesa's vertex store during GL_COMPILE_AND_EXECUTE (see cae_window.h):
 * the records of the list being compiled are read as Mesa's list compiler
 * would take them, to know when Mesa's executor is left inside a glBegin. */
#include "cae_window.h"

#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "api.h"
#include "dlist.h"
#include "vertex.h"

/* The store's attributes: position, normal, two colours, fog, edge flag,
 * eight texture units, then the material's six values for each face. */
enum { A_POS, A_NORMAL, A_COLOR0, A_COLOR1, A_FOG, A_EDGE, A_TEX0, A_MAT0 = A_TEX0 + 8 };

/* How a command enters the store. */
enum kind { K_FLUSH, K_NEUTRAL, K_BEGIN, K_END, K_VERTEX, K_ATTRIB, K_MULTITEX, K_MATERIAL, K_RECT, K_SHADE,
            K_FLUSH_IN_BEGIN, K_DRAW_MARK, K_UNPACK, K_OWN };

typedef struct cmd_class {
    unsigned char kind, attr, size;
} cmd_class;

static cmd_class classes[LGL_GL_COMMAND_COUNT];
static pthread_once_t classes_once = PTHREAD_ONCE_INIT;

/* The component count right after `prefix` in `name` ("glColor3fv": 3),
 * or 0 when the name is not prefix, digit, type. */
static int count_after(const char *name, const char *prefix)
{
    size_t n = strlen(prefix);
    if (strncmp(name, prefix, n) != 0 || name[n] < '1' || name[n] > '4')
        return 0;
    const char *t = name + n + 1; /* a type suffix, nothing more */
    return strspn(t, "bsifdvu") == strlen(t) && *t ? name[n] - '0' : 0;
}

/* Whether name is prefix then one or more type letters of `types`. */
static bool typed(const char *name, const char *prefix, const char *types)
{
    size_t n = strlen(prefix), len = strlen(name);
    return len > n && strncmp(name, prefix, n) == 0 && strspn(name + n, types) == len - n;
}

/* A colour index or generic attribute command (glIndexf, glVertexAttrib4Nubv,
 * glVertexAttribI2i, ...): not glIndexMask, glVertexAttribFormat, ...,
 * which share the prefix and are state commands. */
static bool index_or_generic(const char *name)
{
    if (typed(name, "glIndex", "sifdubv"))
        return true;
    if (strncmp(name, "glVertexAttrib", 14) != 0)
        return false;
    const char *t = name + 14;
    if (*t == 'I' || *t == 'L' || *t == 'P')
        t++;
    return *t >= '1' && *t <= '4';
}

static cmd_class classify(const char *name)
{
    static const struct { const char *prefix; unsigned char attr; } attribs[] = {
        {"glColor", A_COLOR0}, {"glSecondaryColor", A_COLOR1}, {"glNormal", A_NORMAL}, {"glTexCoord", A_TEX0}};
    int n;
    if (!strcmp(name, "glBegin"))
        return (cmd_class){K_BEGIN, 0, 0};
    if (!strcmp(name, "glEnd"))
        return (cmd_class){K_END, 0, 0};
    if (!strcmp(name, "glShadeModel"))
        return (cmd_class){K_SHADE, 0, 0};
    if ((n = count_after(name, "glVertex")) > 0)
        return (cmd_class){K_VERTEX, A_POS, (unsigned char)n};
    /* Mesa's glColor3 of another type than float is its glColor4f: four
     * values in the store. */
    if (count_after(name, "glColor") == 3 && strcmp(name, "glColor3f") != 0 && strcmp(name, "glColor3fv") != 0)
        return (cmd_class){K_ATTRIB, A_COLOR0, 4};
    for (size_t k = 0; k < sizeof attribs / sizeof attribs[0]; k++)
        if ((n = count_after(name, attribs[k].prefix)) > 0)
            return (cmd_class){K_ATTRIB, attribs[k].attr, (unsigned char)n};
    if ((n = count_after(name, "glMultiTexCoord")) > 0)
        return (cmd_class){K_MULTITEX, A_TEX0, (unsigned char)n};
    if (typed(name, "glFogCoord", "fdv"))
        return (cmd_class){K_ATTRIB, A_FOG, 1};
    if (!strcmp(name, "glEdgeFlag") || !strcmp(name, "glEdgeFlagv"))
        return (cmd_class){K_ATTRIB, A_EDGE, 1};
    if (typed(name, "glMaterial", "fiv"))
        return (cmd_class){K_MATERIAL, 0, 0};
    if (typed(name, "glRect", "sifdv"))
        return (cmd_class){K_RECT, 0, 0};
    /* Allowed between glBegin and glEnd and not kept in the store: Mesa
     * compiles the store before them there too. */
    if (!strncmp(name, "glCallList", 10) || !strncmp(name, "glEvalCoord", 11) || !strncmp(name, "glEvalPoint", 11))
        return (cmd_class){K_FLUSH_IN_BEGIN, 0, 0};
    /* Other per-vertex commands Mesa keeps in the store without a flush
     * (not modelled as attributes: colour index, generic attributes). */
    if (index_or_generic(name) || !strcmp(name, "glArrayElement") ||
        !strcmp(name, "glPrimitiveRestartNV"))
        return (cmd_class){K_NEUTRAL, 0, 0};
    return (cmd_class){K_FLUSH, 0, 0};
}

static void classify_all(void)
{
    for (unsigned k = 0; k < LGL_GL_COMMAND_COUNT; k++)
        classes[k] = classify(lgl_gl_command_names[k]);
}

static cmd_class class_of(unsigned command)
{
    if (command == LGL_DL_DRAW_BEGIN || command == LGL_DL_DRAW_END)
        return (cmd_class){K_DRAW_MARK, 0, 0};
    if (command == LGL_DL_UNPACK_PUSH || command == LGL_DL_UNPACK_POP)
        return (cmd_class){K_UNPACK, 0, 0}; /* around an image command */
    if (command >= LGL_GL_COMMAND_COUNT)
        return (cmd_class){K_OWN, 0, 0}; /* litgl's error records */
    pthread_once(&classes_once, classify_all);
    return classes[command];
}

/* What a record is to the store it goes into. */
enum role { R_OTHER, R_VERTEX, R_ATTRIB };

static bool deferring(const lgl_context *c)
{
    const lgl_cae_model *m = &c->dl.cae;
    return c->dl.execute && !c->bypass && !m->no_defer && !m->replaying;
}

/* The store's records run now, as Mesa's loopback runs a compiled node.
 * When the store closes outside a primitive, the attributes after its
 * last vertex are left out: they are in no vertex, and Mesa's executor
 * never sees them.  A store cut inside a primitive keeps them (they go
 * on into the next node's vertices). */
static void run_store(lgl_context *c)
{
    lgl_cae_model *m = &c->dl.cae;
    const lgl_dlist *l = c->dl.building;
    if (!m->ndeferred || !l)
        return;
    size_t last_vertex = m->ndeferred, n = m->ndeferred;
    for (size_t k = 0; k < n; k++)
        if (m->deferred[k].role == R_VERTEX)
            last_vertex = k;
    bool drop_trailing = !m->in_prim;
    /* glEndList inside the block, with or without a vertex in it: Mesa's
     * executor is left inside the block's glBegin (a query there is
     * refused; glIsList, glGenLists too) and GL_INVALID_OPERATION is
     * recorded, unless an error is already: the program's glEnd ends the
     * block and glGetError then answers it (piglit
     * gl-1.0-beginend-coverage's glEndList case; fuzz seeds 600008,
     * 600050). */
    if (m->in_prim && m->ending)
        lgl_state_error(&c->st, GL_INVALID_OPERATION);
    m->replaying = true;
    m->whole = drop_trailing || m->ending; /* the backend may stay inside after glEndList */
    if (m->fake_begin) { /* the replayed glBegin is the real one */
        c->st.in_begin = false;
        m->fake_begin = false;
    }
    for (size_t k = 0; k < n; k++) {
        const lgl_cae_held *h = &m->deferred[k];
        if (drop_trailing && h->role == R_ATTRIB && (last_vertex == n || k > last_vertex))
            continue;
        uint32_t command;
        memcpy(&command, l->data + h->at, sizeof command);
        lgl_dl_replay_record(c, command, l->data + h->at + 8);
    }
    m->ndeferred = 0;
    m->replaying = m->whole = false;
}

/* The store becomes a list node, which Mesa executes at once: its last
 * primitive still open leaves the executor inside glBegin. */
static void compile_node(lgl_context *c)
{
    lgl_cae_model *m = &c->dl.cae;
    bool execute = c->dl.execute;
    if (m->used && execute)
        m->inside = m->in_prim;
    if (execute && !m->replaying) {
        run_store(c);
        /* The rest of a primitive cut here runs at once (litgl is inside
         * its glBegin now, as Mesa's executor). */
        m->no_defer = m->in_prim;
    }
    m->used = m->in_prim; /* the open primitive goes on in the next node */
    m->vertices = 0;
}

static void flush(lgl_context *c)
{
    compile_node(c);
    memset(c->dl.cae.size, 0, sizeof c->dl.cae.size);
}

/* An attribute of `size` values: a larger format while the store holds
 * vertices cuts the store into a node there. */
static void attribute(lgl_context *c, unsigned attr, unsigned size)
{
    lgl_cae_model *m = &c->dl.cae;
    if (attr >= LGL_CAE_ATTRIBS || size <= m->size[attr])
        return;
    if (m->vertices > 0) {
        bool open = m->in_prim;
        compile_node(c);
        m->vertices = open ? 1 : 0; /* the vertices carried over, at least one */
    }
    m->size[attr] = (unsigned char)size;
}

static void vertex(lgl_context *c, unsigned size)
{
    attribute(c, A_POS, size);
    c->dl.cae.vertices++;
    c->dl.cae.used = true;
}

static bool valid_mode(GLenum mode)
{
    return mode <= GL_TRIANGLE_STRIP_ADJACENCY;
}

static const GLenum material_params[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_COLOR_INDEXES};

static void material(lgl_context *c, GLenum face, GLenum pname)
{
    static const unsigned char sizes[] = {4, 4, 4, 4, 1, 3};
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
        return;
    for (unsigned f = 0; f < 2; f++) {
        if ((f == 0 && face == GL_BACK) || (f == 1 && face == GL_FRONT))
            continue;
        for (unsigned p = 0; p < 6; p++) {
            bool hit = pname == material_params[p] || (pname == GL_AMBIENT_AND_DIFFUSE && p < 2);
            if (hit)
                attribute(c, A_MAT0 + f * 6 + p, sizes[p]);
        }
    }
}

static bool material_named(const unsigned char *payload);

/* Whether Mesa's list compiler takes this glMaterial into the store: a
 * bad face or name, or a shininess outside [0, 128], is its compile error
 * instead (raised at once; the command is not stored). */
static bool material_named(const unsigned char *payload)
{
    GLenum face, pname;
    memcpy(&face, payload, sizeof face);
    memcpy(&pname, payload + 4, sizeof pname);
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
        return false;
    bool known = pname == GL_AMBIENT_AND_DIFFUSE;
    for (unsigned p = 0; p < 6; p++)
        known |= pname == material_params[p];
    return known;
}

static bool material_stored(unsigned command, const unsigned char *payload)
{
    GLenum pname;
    memcpy(&pname, payload + 4, sizeof pname);
    if (!material_named(payload))
        return false;
    if (pname != GL_SHININESS)
        return true;
    const char *name = lgl_gl_command_names[command];
    float v = 0;
    bool ints = name[strlen(name) - 1] == 'i' || !strcmp(name, "glMaterialiv");
    if (!strcmp(name, "glMaterialf") || !strcmp(name, "glMateriali")) {
        int32_t i;
        memcpy(&v, payload + 8, sizeof v);
        memcpy(&i, payload + 8, sizeof i);
        v = ints ? (float)i : v;
    } else {
        size_t off;
        memcpy(&off, payload + 16, sizeof off);
        if (off == SIZE_MAX)
            return true; /* no values kept: judged when run */
        int32_t i;
        memcpy(&v, payload + off, sizeof v);
        memcpy(&i, payload + off, sizeof i);
        v = ints ? (float)i : v;
    }
    return v >= 0 && v <= 128;
}

bool lgl_cae_cuts_primitive(unsigned command)
{
    return command < LGL_GL_COMMAND_COUNT && class_of(command).kind == K_FLUSH_IN_BEGIN;
}

GLenum lgl_cae_compile_error(unsigned command, const unsigned char *payload, size_t bytes)
{
    unsigned char padded[16] = {0};
    memcpy(padded, payload, bytes < sizeof padded ? bytes : sizeof padded);
    GLenum first;
    memcpy(&first, padded, sizeof first);
    if (command == LGL_DL_ERROR)
        return first;
    if (command >= LGL_GL_COMMAND_COUNT)
        return GL_NO_ERROR;
    cmd_class k = class_of(command);
    if (k.kind == K_BEGIN && !valid_mode(first))
        return GL_INVALID_ENUM;
    if (k.kind == K_MATERIAL && !material_named(padded))
        return GL_INVALID_ENUM;
    return GL_NO_ERROR;
}

/* Whether a command of kind k compiles the store before it.  One not
 * allowed between glBegin and glEnd, inside the list's primitive, is
 * refused by Mesa's list compiler before anything else: no flush.  Outside
 * the list's primitive a vertex, an attribute or a glMaterial is compiled
 * as a command of its own, which flushes too. */
static bool flushes(const lgl_cae_model *m, enum kind k)
{
    if (k == K_FLUSH_IN_BEGIN)
        return true;
    if (m->in_prim)
        return false;
    return k == K_FLUSH || k == K_END || k == K_VERTEX || k == K_ATTRIB || k == K_MULTITEX || k == K_NEUTRAL ||
           k == K_UNPACK; /* a glMaterial: model_record, which sees its arguments */
}

/* A glVertexAttrib* of a value (its first argument the index), not a
 * glVertexAttribFormat or the like: those are K_FLUSH. */
static bool generic_attribute(unsigned command)
{
    return class_of(command).kind == K_NEUTRAL && !strncmp(lgl_gl_command_names[command], "glVertexAttrib", 14);
}

/* The record's role in the store, or -1 when the store does not take it
 * (judged on the model as it is before the record). */
static int store_role(const lgl_context *c, unsigned command, const unsigned char *payload)
{
    const lgl_cae_model *m = &c->dl.cae;
    cmd_class k = class_of(command);
    GLenum first;
    memcpy(&first, payload, sizeof first);
    if (m->draw_in_prim)
        return -1;
    switch (k.kind) {
    case K_BEGIN:
        return !m->in_prim && valid_mode(first) ? R_OTHER : -1;
    case K_END:
        return m->in_prim ? R_OTHER : -1;
    case K_RECT:
        return m->in_prim ? -1 : R_VERTEX;
    case K_VERTEX:
        return m->in_prim ? R_VERTEX : -1;
    case K_ATTRIB:
    case K_MULTITEX:
        return m->in_prim ? R_ATTRIB : -1;
    case K_MATERIAL:
        return m->in_prim && material_stored(command, payload) ? R_ATTRIB : -1;
    case K_NEUTRAL:
        if (!m->in_prim)
            return -1;
        if (generic_attribute(command))
            return first >= 16 ? -1 : first == 0 ? R_VERTEX : R_ATTRIB;
        return !strncmp(lgl_gl_command_names[command], "glIndex", 7) ? R_ATTRIB : R_OTHER;
    case K_DRAW_MARK: /* an array draw outside the block goes into the store */
        return m->in_prim ? -1 : R_OTHER;
    default:
        return -1;
    }
}

static void model_record(lgl_context *c, unsigned command, const unsigned char *payload)
{
    lgl_cae_model *m = &c->dl.cae;
    cmd_class k = class_of(command);
    GLenum first = 0, second = 0;
    memcpy(&first, payload, sizeof first);
    if (m->draw_in_prim) { /* Mesa refuses an array draw there: not the store's */
        m->draw_in_prim = command != LGL_DL_DRAW_END;
        return;
    }
    if (flushes(m, k.kind)) {
        flush(c);
        return;
    }
    switch (k.kind) {
    case K_BEGIN:
        if (!m->in_prim && valid_mode(first)) {
            m->in_prim = true;
            m->used = true;
        }
        break;
    case K_END:
        m->in_prim = false;
        break;
    case K_VERTEX:
        vertex(c, k.size);
        break;
    case K_ATTRIB:
        attribute(c, k.attr, k.size);
        break;
    case K_MULTITEX:
        attribute(c, A_TEX0 + (first & 7), k.size); /* Mesa takes the unit from the low bits */
        break;
    case K_MATERIAL:
        if (!m->in_prim) {
            /* Outside a block Mesa's list compiler refuses a bad face or
             * name before it flushes (fuzz seed 600004). */
            if (material_named(payload))
                flush(c);
            break;
        }
        memcpy(&second, payload + sizeof first, sizeof second);
        material(c, first, second);
        break;
    case K_RECT: /* Mesa compiles glRect as a quad in the store */
        if (m->in_prim)
            break;
        m->in_prim = m->used = true;
        for (int v = 0; v < 4; v++)
            vertex(c, 2);
        m->in_prim = false;
        break;
    case K_DRAW_MARK:
        m->draw_in_prim = m->in_prim && command == LGL_DL_DRAW_BEGIN;
        m->in_draw = !m->in_prim && command == LGL_DL_DRAW_BEGIN;
        break;
    default: /* K_NEUTRAL inside the block, K_SHADE (flushed after it runs:
              * lgl_h_glShadeModel), litgl's error records */
        break;
    }
}

/* The record at `at` goes into the store's held records; litgl's glBegin
 * state follows the list's deferred block. */
static void hold(lgl_context *c, size_t at, int role, unsigned command)
{
    lgl_cae_model *m = &c->dl.cae;
    if (m->ndeferred == m->cap_deferred) {
        size_t cap = m->cap_deferred ? 2 * m->cap_deferred : 64;
        lgl_cae_held *d = realloc(m->deferred, cap * sizeof *d);
        if (!d) { /* run it now rather than lose it */
            m->last_deferred = false;
            return;
        }
        m->deferred = d;
        m->cap_deferred = cap;
    }
    m->deferred[m->ndeferred++] = (lgl_cae_held){at, (unsigned char)role};
    m->last_deferred = true;
    cmd_class k = class_of(command);
    if (k.kind == K_BEGIN && !c->st.in_begin && !m->in_draw) { /* an array draw's is not the program's block */
        c->st.in_begin = true;
        m->fake_begin = true;
        c->imm.buffering = lgl_vertex_lit(c); /* as a real glBegin leaves it */
    } else if (k.kind == K_END && m->fake_begin) {
        c->st.in_begin = false;
        m->fake_begin = false;
    }
}

/* Model every record appended since the last look (all complete now). */
static void catch_up(lgl_context *c)
{
    lgl_dlist *l = c->dl.building;
    lgl_cae_model *m = &c->dl.cae;
    if (!l || m->replaying)
        return;
    while (m->scanned + 8 <= l->size) {
        uint32_t head[2];
        memcpy(head, l->data + m->scanned, sizeof head);
        const unsigned char *payload = l->data + m->scanned + 8;
        /* The model reads a record's first arguments whatever its command:
         * a short record (glEnd, a draw mark) is read zero-padded, not
         * past the list's end. */
        unsigned char padded[16] = {0};
        if (head[1] < sizeof padded) {
            memcpy(padded, payload, head[1]);
            payload = padded;
        }
        bool was_open = m->in_prim;
        int role = store_role(c, head[0], payload);
        model_record(c, head[0], payload);
        if (role >= 0 && deferring(c))
            hold(c, m->scanned, role, head[0]);
        else
            m->last_deferred = false;
        if (was_open && !m->in_prim)
            m->no_defer = false; /* a fallback is for the rest of one primitive */
        if (m->in_prim && !was_open)
            m->begin_at = m->scanned;
        m->scanned += 8 + ((head[1] + 7) & ~(size_t)7);
    }
}

void lgl_cae_free(lgl_cae_model *m)
{
    free(m->deferred);
    memset(m, 0, sizeof *m);
}

void lgl_cae_reset(lgl_context *c)
{
    lgl_cae_model *m = &c->dl.cae;
    lgl_cae_held *keep = m->deferred;
    size_t cap = m->cap_deferred;
    if (m->fake_begin)
        c->st.in_begin = false;
    memset(m, 0, sizeof *m);
    m->deferred = keep;
    m->cap_deferred = cap;
}

void lgl_cae_before_record(lgl_context *c, unsigned command)
{
    if (c->dl.cae.replaying)
        return;
    catch_up(c);
    /* Mesa compiles the store before the command runs; glShadeModel runs
     * first (lgl_h_glShadeModel flushes after it). */
    if (flushes(&c->dl.cae, class_of(command).kind))
        flush(c);
}

void lgl_cae_end_list(lgl_context *c)
{
    catch_up(c);
    c->dl.cae.ending = true;
    flush(c); /* Mesa's glEndList compiles and runs the store */
    lgl_cae_reset(c);
}

size_t lgl_cae_mark(const lgl_context *c) { return c->dl.building ? c->dl.building->size : 0; }

bool lgl_cae_deferred(lgl_context *c, size_t mark)
{
    if (!c->dl.building || c->dl.building->size == mark || !deferring(c))
        return false;
    catch_up(c);
    return c->dl.cae.last_deferred;
}

bool lgl_cae_backend_inside(lgl_context *c)
{
    if (!c->dl.compiling || !c->dl.execute || c->bypass)
        return false;
    catch_up(c);
    return c->dl.cae.inside;
}

bool lgl_cae_list_open(lgl_context *c, size_t *begin_at)
{
    if (!c->dl.compiling)
        return false;
    catch_up(c);
    if (begin_at)
        *begin_at = c->dl.cae.begin_at;
    return c->dl.cae.in_prim;
}

void lgl_cae_moved_before_block(lgl_context *c, size_t bytes)
{
    /* The moved record is left unmodelled: in Mesa's store it flushes
     * nothing, inside a primitive. */
    lgl_cae_model *m = &c->dl.cae;
    for (size_t k = 0; k < m->ndeferred; k++)
        if (m->deferred[k].at >= m->begin_at)
            m->deferred[k].at += bytes;
    m->begin_at += bytes;
    m->scanned = c->dl.building ? c->dl.building->size : 0;
    m->last_deferred = false; /* the moved command runs now */
}

bool lgl_cae_refuse(lgl_context *c)
{
    if (!lgl_cae_backend_inside(c))
        return false;
    lgl_state_error(&c->st, GL_INVALID_OPERATION);
    return true;
}

bool lgl_cae_exec_begin(lgl_context *c)
{
    /* Mesa's executor is outside but in the window, where only the
     * commands that check it themselves refuse (the glGet*v do not): their
     * handlers ask lgl_cae_refuse. */
    bool was = c->st.in_begin;
    if (c->dl.execute && !c->bypass)
        c->st.in_begin = false;
    return was;
}

void lgl_cae_exec_end(lgl_context *c, bool was) { c->st.in_begin = was; }

/* ---- the executed commands Mesa refuses inside its glBegin ---- */

void lgl_h_glShadeModel(GLenum mode)
{
    lgl_context *c = lgl_cur();
    if (c->st.in_begin && !c->bypass) { /* as the forwarder does */
        lgl_state_error(&c->st, GL_INVALID_OPERATION);
        return;
    }
    bool refused = lgl_cae_refuse(c);
    /* Mesa compiles its store after running glShadeModel, unless its list
     * dropped the command (list_forms.c). */
    if (c->dl.compiling && !c->dl.cae.shade_dropped) {
        catch_up(c);
        flush(c);
    }
    c->dl.cae.shade_dropped = false;
    if (refused || !c->gl.ShadeModel)
        return;
    c->gl.ShadeModel(mode);
}

GLint lgl_h_glRenderMode(GLenum mode)
{
    lgl_context *c = lgl_cur();
    if (c->st.in_begin) {
        lgl_state_error(&c->st, GL_INVALID_OPERATION);
        return 0;
    }
    if (lgl_cae_refuse(c) || !c->gl.RenderMode)
        return 0;
    return c->gl.RenderMode(mode);
}

void lgl_h_glFinish(void)
{
    lgl_context *c = lgl_cur();
    if (c->st.in_begin) {
        lgl_state_error(&c->st, GL_INVALID_OPERATION);
        return;
    }
    if (lgl_cae_refuse(c) || !c->gl.Finish)
        return;
    c->gl.Finish();
}
