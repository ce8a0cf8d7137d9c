/* Mesa's vertex store during GL_COMPILE_AND_EXECUTE (see cae_window.h):
 * the records of the list being compiled are read as Mesa's list compiler
 * would take them, to know when Mesa's executor is left inside a glBegin. */
#include "cae_window.h"

#include <pthread.h>
#include <stdint.h>
#include <string.h>

#include "api.h"
#include "dlist.h"

/* The store's attributes: position, normal, two colours, fog, edge flag,
 * eight texture units, then the material's six values for each face. */
enum { A_POS, A_NORMAL, A_COLOR0, A_COLOR1, A_FOG, A_EDGE, A_TEX0, A_MAT0 = A_TEX0 + 8 };

/* How a command enters the store. */
enum kind { K_FLUSH, K_NEUTRAL, K_BEGIN, K_END, K_VERTEX, K_ATTRIB, K_MULTITEX, K_MATERIAL, K_RECT, K_SHADE,
            K_FLUSH_IN_BEGIN };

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
    if (!strncmp(name, "glIndex", 7) || !strncmp(name, "glVertexAttrib", 14) || !strcmp(name, "glArrayElement") ||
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
    if (command >= LGL_GL_COMMAND_COUNT)
        return (cmd_class){K_NEUTRAL, 0, 0}; /* litgl's own records */
    pthread_once(&classes_once, classify_all);
    return classes[command];
}

/* The store becomes a list node, which Mesa executes at once: its last
 * primitive still open leaves the executor inside glBegin. */
static void compile_node(lgl_cae_model *m, bool execute)
{
    if (m->used && execute)
        m->inside = m->in_prim;
    m->used = m->in_prim; /* the open primitive goes on in the next node */
    m->vertices = 0;
}

static void flush(lgl_cae_model *m, bool execute)
{
    compile_node(m, execute);
    memset(m->size, 0, sizeof m->size);
}

/* An attribute of `size` values: a larger format while the store holds
 * vertices cuts the store into a node there. */
static void attribute(lgl_cae_model *m, unsigned attr, unsigned size, bool execute)
{
    if (attr >= LGL_CAE_ATTRIBS || size <= m->size[attr])
        return;
    if (m->vertices > 0) {
        bool open = m->in_prim;
        compile_node(m, execute);
        m->vertices = open ? 1 : 0; /* the vertices carried over, at least one */
    }
    m->size[attr] = (unsigned char)size;
}

static void vertex(lgl_cae_model *m, unsigned size, bool execute)
{
    attribute(m, A_POS, size, execute);
    m->vertices++;
    m->used = true;
}

static bool valid_mode(GLenum mode)
{
    return mode <= GL_TRIANGLE_STRIP_ADJACENCY;
}

static void material(lgl_cae_model *m, GLenum face, GLenum pname, bool execute)
{
    static const GLenum params[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_COLOR_INDEXES};
    static const unsigned char sizes[] = {4, 4, 4, 4, 1, 3};
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
        return;
    for (unsigned f = 0; f < 2; f++) {
        if ((f == 0 && face == GL_BACK) || (f == 1 && face == GL_FRONT))
            continue;
        for (unsigned p = 0; p < 6; p++) {
            bool hit = pname == params[p] || (pname == GL_AMBIENT_AND_DIFFUSE && p < 2);
            if (hit)
                attribute(m, A_MAT0 + f * 6 + p, sizes[p], execute);
        }
    }
}

/* Whether a command of kind k compiles the store before it.  One not
 * allowed between glBegin and glEnd, inside the list's primitive, is
 * refused by Mesa's list compiler before anything else: no flush. */
static bool flushes(const lgl_cae_model *m, enum kind k)
{
    return k == K_FLUSH_IN_BEGIN || (k == K_FLUSH && !m->in_prim);
}

static void model_record(lgl_cae_model *m, unsigned command, const unsigned char *payload, bool execute)
{
    cmd_class k = class_of(command);
    GLenum first = 0, second = 0;
    memcpy(&first, payload, sizeof first);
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
        vertex(m, k.size, execute);
        break;
    case K_ATTRIB:
        attribute(m, k.attr, k.size, execute);
        break;
    case K_MULTITEX:
        attribute(m, A_TEX0 + (first & 7), k.size, execute); /* Mesa takes the unit from the low bits */
        break;
    case K_MATERIAL:
        memcpy(&second, payload + sizeof first, sizeof second);
        material(m, first, second, execute);
        break;
    case K_RECT: /* Mesa compiles glRect as a quad in the store */
        if (m->in_prim)
            break;
        m->in_prim = m->used = true;
        for (int v = 0; v < 4; v++)
            vertex(m, 2, execute);
        m->in_prim = false;
        break;
    case K_NEUTRAL:
    case K_SHADE: /* flushed after it runs: lgl_h_glShadeModel */
        break;
    default:
        if (flushes(m, k.kind))
            flush(m, execute);
        break;
    }
}

/* Model every record appended since the last look (all complete now). */
static void catch_up(lgl_context *c)
{
    lgl_dlist *l = c->dl.building;
    lgl_cae_model *m = &c->dl.cae;
    if (!l)
        return;
    while (m->scanned + 8 <= l->size) {
        uint32_t head[2];
        memcpy(head, l->data + m->scanned, sizeof head);
        unsigned char payload[8] = {0};
        memcpy(payload, l->data + m->scanned + 8, head[1] < 8 ? head[1] : 8);
        bool was_open = m->in_prim;
        model_record(m, head[0], payload, c->dl.execute);
        if (m->in_prim && !was_open)
            m->begin_at = m->scanned;
        m->scanned += 8 + ((head[1] + 7) & ~(size_t)7);
    }
}

void lgl_cae_reset(lgl_context *c)
{
    memset(&c->dl.cae, 0, sizeof c->dl.cae);
}

void lgl_cae_before_record(lgl_context *c, unsigned command)
{
    catch_up(c);
    /* Mesa compiles the store before the command runs; glShadeModel runs
     * first (lgl_h_glShadeModel flushes after it). */
    if (flushes(&c->dl.cae, class_of(command).kind))
        flush(&c->dl.cae, c->dl.execute);
}

void lgl_cae_end_list(lgl_context *c)
{
    lgl_cae_reset(c);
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
    c->dl.cae.begin_at += bytes;
    c->dl.cae.scanned = c->dl.building ? c->dl.building->size : 0;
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
    if (c->dl.compiling && !c->dl.cae.shade_dropped)
        flush(&c->dl.cae, c->dl.execute);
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
