/* The generator's structure: glBegin/glEnd blocks (and their misuse),
 * display lists (nested, self-calling, self-deleting), evaluators,
 * feedback and selection, attribute stacks, and the sequence itself. */
#include "gen_util.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

static const GLenum prim_modes[] = {GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
                                    GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};

static void gen_call_list(fz_gen *g);
static void gen_eval_point(fz_gen *g);

/* A call that is an error between glBegin and glEnd (and one that must
 * not change what the generator knows when it fails). */
static void gen_misplaced(fz_gen *g)
{
    static const int ops[] = {OP_ENABLE, OP_LIGHTMODELI, OP_COLORMATERIAL, OP_LIGHTF, OP_MATRIXMODE, OP_ROTATEF,
                              OP_PUSHATTRIB, OP_GETERROR, OP_GETINTEGER, OP_BEGIN, OP_SHADEMODEL, OP_POINTSIZE,
                              OP_EVALMESH1, OP_GENLISTS, OP_ISENABLED, OP_LIGHTMODELFV};
    int op = ops[fz_below(g, (int)(sizeof ops / sizeof ops[0]))];
    if (op == OP_ROTATEF || op == OP_MATRIXMODE) {
        fz_gen_matrix(g);
        return;
    }
    if (op == OP_GETINTEGER || op == OP_ISENABLED) {
        fz_gen_query(g);
        return;
    }
    fz_call *c = fz_push(g, op);
    switch (op) {
    case OP_ENABLE:
        c->i[0] = GL_LIGHTING;
        break;
    case OP_LIGHTMODELI:
        c->i[0] = GL_LIGHT_MODEL_TWO_SIDE;
        c->i[1] = fz_below(g, 2);
        break;
    case OP_LIGHTMODELFV:
        c->i[0] = GL_LIGHT_MODEL_AMBIENT;
        c->f[0] = c->f[1] = c->f[2] = fz_unit(g);
        c->f[3] = 1;
        break;
    case OP_COLORMATERIAL:
        c->i[0] = GL_FRONT_AND_BACK;
        c->i[1] = GL_DIFFUSE;
        break;
    case OP_LIGHTF:
        c->i[0] = GL_LIGHT0;
        c->i[1] = GL_SPOT_EXPONENT;
        c->f[0] = fz_range(g, 0, 100);
        break;
    case OP_PUSHATTRIB:
        c->i[0] = GL_LIGHTING_BIT;
        break;
    case OP_BEGIN:
        c->i[0] = GL_TRIANGLES;
        break;
    case OP_SHADEMODEL:
        c->i[0] = GL_FLAT;
        break;
    case OP_POINTSIZE:
        c->f[0] = 2;
        break;
    case OP_EVALMESH1:
        c->i[0] = GL_LINE;
        c->i[2] = 4;
        break;
    case OP_GENLISTS:
        c->i[0] = 1;
        break;
    }
}

/* Whether `vertices` vertices leave a primitive of the mode unfinished
 * (Mesa's list compiler then carries some over when the vertex format
 * grows); any mode GL rejects counts as unfinished. */
static bool mid_primitive(GLenum mode, int vertices)
{
    switch (mode) {
    case GL_POINTS:
        return false;
    case GL_LINES:
        return vertices % 2 != 0;
    case GL_TRIANGLES:
        return vertices % 3 != 0;
    case GL_QUADS:
        return vertices % 4 != 0;
    default:
        return vertices > 0;
    }
}

/* The components a vertex command gives the position. */
static int vertex_size(int op)
{
    switch (op) {
    case OP_VERTEX2F:
    case OP_VERTEX2I:
        return 2;
    case OP_VERTEX4F:
        return 4;
    default:
        return 3;
    }
}

/* A vertex command of `size` components, in the form of `op`'s type where
 * there is one. */
static int vertex_of_size(int op, int size)
{
    if (size == 2)
        return op == OP_VERTEX2I ? OP_VERTEX2I : OP_VERTEX2F;
    if (size == 3)
        return op == OP_VERTEX3D || op == OP_VERTEX3S ? op : OP_VERTEX3F;
    return OP_VERTEX4F;
}

/* glBegin, at most 40 vertices and attributes (a glBegin/glEnd without
 * bound is excluded: issue 13 item 1, immediate mode buffers the whole
 * primitive, fixed on branch i13-fix), glEnd. */
static void gen_begin_block(fz_gen *g)
{
    fz_call *c = fz_push(g, OP_BEGIN);
    /* c goes stale at the next push (the calls array grows). */
    const GLenum mode = (GLenum)(c->i[0] = FZ_ENUM(g, prim_modes));
    g->maybe_begin = true;
    int n = fz_chance(g, 20) ? fz_below(g, 4) : fz_below(g, 41);
    int vertices = 0;
    /* the attribute commands a list's block had before its first vertex */
    uint64_t before_first[(OP_COUNT + 63) / 64] = {0};
    int position_size = 0; /* the most components a vertex of a list's block had */
    bool material = false; /* a glMaterial in this block */
    for (int k = 0; k < n; k++) {
        int r = fz_below(g, 100);
        if (g->maybe_list) {
            /* Only attributes between glBegin and glEnd in a list: Mesa
             * answers queries and glGetError there in a
             * GL_COMPILE_AND_EXECUTE list, litgl raises
             * GL_INVALID_OPERATION (fuzz-run seeds 2 and 20, reported). */
            fz_gen_attribute(g);
            fz_call *last = &g->s->call[g->s->n - 1];
            if (!fz_is_vertex(last->op) && g->list_called && mid_primitive(mode, vertices)) {
                /* Mesa 22.3.6 alone crashes in glEndList when a list call
                 * was compiled earlier in the list and an attribute new to
                 * the list's vertex format comes in the middle of a
                 * primitive (found/mesa-crash-upgrade-after-calllist.c):
                 * a vertex instead there. */
                g->s->n--;
                fz_gen_vertex(g);
            } else if (!fz_is_vertex(last->op) && vertices > 0 &&
                       !(before_first[last->op / 64] & (1ull << (last->op % 64)))) {
                /* An attribute new to the list's vertex format after a
                 * vertex of the block: Mesa 22.3.6 cuts its store there
                 * and then corrupts memory (crashes in glEndList or
                 * OSMesaDestroyContext, a current normal of 0) or leaves
                 * its executor outside glBegin when the list is called
                 * inside glBegin (found/list-upgrade-mid-primitive-seed1000.c):
                 * a vertex instead. */
                g->s->n--;
                fz_gen_vertex(g);
            } else if (!fz_is_vertex(last->op) && vertices == 0) {
                before_first[last->op / 64] |= 1ull << (last->op % 64);
            }
            last = &g->s->call[g->s->n - 1];
            if (fz_is_vertex(last->op) && vertices > 0 && vertex_size(last->op) > position_size)
                /* A position grown after the block's first vertex is the
                 * same cut of Mesa's vertex store (upgrade_vertex): Mesa
                 * alone then answers no error at all, glEnd and glEndList
                 * outside glBegin and a list included
                 * (found/list-vertex-grow-mid-primitive-seed1.c): the
                 * vertex keeps the block's size instead. */
                last->op = vertex_of_size(last->op, position_size);
            if (fz_is_vertex(last->op) && vertex_size(last->op) > position_size)
                position_size = vertex_size(last->op);
            vertices += fz_is_vertex(g->s->call[g->s->n - 1].op);
            continue;
        }
        if (r < 75) {
            fz_gen_attribute(g);
            int op = g->s->call[g->s->n - 1].op;
            material = material || op == OP_MATERIALF || op == OP_MATERIALFV;
        } else if (r < 83 && fz_arrays_drawable(g)) {
            c = fz_push(g, OP_ARRAYELEMENT);
            c->i[0] = fz_chance(g, 97) ? fz_below(g, g->cap) : -1;
        } else if (r < 88 && !g->maybe_list && !g->in_feedback) {
            /* Mesa 22.3.6 alone crashes in glEndList on a list holding
             * glEvalPoint between glBegin and glEnd, then a glCallList
             * (fuzz-run --mesa-failure 4): none there in lists. */
            gen_eval_point(g);
            /* After a glMaterial in the block, Mesa's glEvalCoord copies
             * its saved vertex back in a grown layout and a material value
             * lands in the current texture coordinates
             * (found/eval-after-material-seed4.c): none there either, the
             * random stream left as it was (the seeds keep their
             * sequences otherwise). */
            if (material)
                g->s->n--;
        }
        else if (r < 90 && !g->maybe_list)
            /* Mesa 22.3.6 alone crashes in glEndList after a list call
             * between glBegin and glEnd compiled with GL_COMPILE_AND_EXECUTE
             * (fuzz-run --mesa-failure 3): no list calls there then. */
            gen_call_list(g);
        else if (r < 93 && fz_arrays_drawable(g))
            fz_gen_draw(g);
        else
            gen_misplaced(g);
    }
    if (fz_chance(g, 97)) {
        fz_push(g, OP_END);
        g->maybe_begin = false;
    }
}

/* ---- display lists ---- */

static int list_name(fz_gen *g)
{
    return fz_chance(g, 95) ? 1 + fz_below(g, FZ_LISTS) : fz_chance(g, 50) ? 0 : INT_MAX;
}

static void put_list_names(fz_gen *g, unsigned char *b, int n, GLenum type)
{
    for (int k = 0; k < n; k++) {
        int v = fz_below(g, FZ_LISTS + 3);
        switch (type) {
        case GL_BYTE:
        case GL_UNSIGNED_BYTE:
            b[k] = (unsigned char)v;
            break;
        case GL_SHORT:
        case GL_UNSIGNED_SHORT: {
            uint16_t s = (uint16_t)v;
            memcpy(b + 2 * k, &s, 2);
            break;
        }
        case GL_2_BYTES:
        case GL_3_BYTES:
        case GL_4_BYTES: {
            int w = type == GL_2_BYTES ? 2 : type == GL_3_BYTES ? 3 : 4;
            for (int j = 0; j < w; j++) /* big-endian: the last byte counts most here */
                b[w * k + j] = (unsigned char)(j == w - 1 ? v : fz_chance(g, 90) ? 0 : 1);
            break;
        }
        case GL_FLOAT: {
            /* Whole, small, finite names only: a NaN, Inf, negative or
             * huge GL_FLOAT name is converted with undefined behaviour
             * (issue 13 item 1, float-cast conversions, fixed on branch
             * i13-fix). */
            float f = (float)v;
            memcpy(b + 4 * k, &f, 4);
            break;
        }
        default: {
            int32_t i = v;
            memcpy(b + 4 * k, &i, 4);
            break;
        }
        }
    }
}

/* One list call.  While a list may be compiling only one call is made
 * into it, and glCallLists names at most one list there: a list that
 * calls two lists (itself, say) would be run 2^64 times at the nesting
 * limit. */
static void gen_call_list(fz_gen *g)
{
    if (g->maybe_list) {
        if (g->body_calls++)
            return;
        g->list_called = true;
    }
    if (fz_chance(g, 55)) {
        fz_call *c = fz_push(g, OP_CALLLIST);
        c->i[0] = g->in_list_body && fz_chance(g, 15) ? g->list_name : list_name(g);
        return;
    }
    static const GLenum types[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                                   GL_UNSIGNED_INT, GL_FLOAT, GL_2_BYTES, GL_3_BYTES, GL_4_BYTES};
    fz_call *c = fz_push(g, OP_CALLLISTS);
    int n = g->maybe_list ? fz_below(g, 2) : fz_below(g, 17);
    if (fz_chance(g, 5))
        n = fz_chance(g, 50) ? -1 : INT_MIN;
    GLenum type = FZ_ENUM(g, types);
    int width = type == GL_2_BYTES ? 2 : type == GL_3_BYTES ? 3 : type == GL_4_BYTES ? 4 : fz_type_size(type);
    int m = n > 0 ? n : 0;
    c->i[0] = n;
    c->i[1] = type;
    put_list_names(g, fz_alloc_blob(c, (size_t)(m * width)), m, type);
}

static void gen_list_op(fz_gen *g)
{
    fz_call *c;
    switch (fz_below(g, 6)) {
    case 0:
    case 1:
    case 2:
        gen_call_list(g);
        break;
    case 3:
        c = fz_push(g, OP_LISTBASE);
        c->i[0] = fz_chance(g, 80) ? fz_below(g, 4) : fz_chance(g, 50) ? (int64_t)0xFFFFFFF0u : INT_MAX;
        break;
    case 4:
        c = fz_push(g, OP_GENLISTS);
        c->i[0] = fz_chance(g, 90) ? fz_below(g, 6) : -1;
        break;
    default:
        /* Before any list exists glDeleteLists does memmove(NULL, NULL, 0)
         * (issue 13 item 1, glDeleteLists on empty, fixed on branch
         * i13-fix): only once a list has been made. */
        if (!g->lists_exist)
            break;
        c = fz_push(g, OP_DELETELISTS);
        c->i[0] = fz_below(g, FZ_LISTS + 2);
        c->i[1] = fz_chance(g, 90) ? fz_below(g, 5) : fz_chance(g, 50) ? -1 : 1000;
        break;
    }
}

static void gen_body_op(fz_gen *g);

static void gen_list_block(fz_gen *g)
{
    static const GLenum modes[] = {GL_COMPILE, GL_COMPILE_AND_EXECUTE};
    fz_call *c = fz_push(g, OP_NEWLIST);
    int name = list_name(g);
    c->i[0] = name;
    c->i[1] = FZ_ENUM(g, modes);
    bool valid = name != 0 && (c->i[1] == GL_COMPILE || c->i[1] == GL_COMPILE_AND_EXECUTE) && !g->maybe_begin &&
                 !g->maybe_list;
    if (!g->maybe_list)
        g->body_calls = 0; /* a new list: its own budget of one call */
    g->maybe_list = true;
    int saved_name = g->list_name;
    g->in_list_body++;
    g->list_name = name;
    int n = 1 + fz_below(g, 10);
    for (int k = 0; k < n; k++)
        gen_body_op(g);
    if (g->lists_exist && fz_chance(g, 8)) { /* the list deletes its own name while compiled */
        c = fz_push(g, OP_DELETELISTS);
        c->i[0] = name;
        c->i[1] = 1;
    }
    g->in_list_body--;
    g->list_name = saved_name;
    fz_push(g, OP_ENDLIST);
    if (!g->maybe_begin && !g->in_list_body)
        g->maybe_list = g->list_called = false;
    if (valid)
        g->lists_exist = true;
}

/* ---- evaluators ---- */

typedef struct map_target {
    GLenum target;
    int k;    /* values per point */
    int kind; /* FZ_A_VERTEX, NORMAL, COLOR, TEXCOORD */
} map_target;

static const map_target map1[] = {
    {GL_MAP1_VERTEX_3, 3, FZ_A_VERTEX}, {GL_MAP1_VERTEX_4, 4, FZ_A_VERTEX}, {GL_MAP1_NORMAL, 3, FZ_A_NORMAL},
    {GL_MAP1_COLOR_4, 4, FZ_A_COLOR}, {GL_MAP1_TEXTURE_COORD_1, 1, FZ_A_TEXCOORD},
    {GL_MAP1_TEXTURE_COORD_2, 2, FZ_A_TEXCOORD}, {GL_MAP1_TEXTURE_COORD_4, 4, FZ_A_TEXCOORD}};
static const map_target map2[] = {
    {GL_MAP2_VERTEX_3, 3, FZ_A_VERTEX}, {GL_MAP2_VERTEX_4, 4, FZ_A_VERTEX}, {GL_MAP2_NORMAL, 3, FZ_A_NORMAL},
    {GL_MAP2_COLOR_4, 4, FZ_A_COLOR}, {GL_MAP2_TEXTURE_COORD_2, 2, FZ_A_TEXCOORD},
    {GL_MAP2_TEXTURE_COORD_3, 3, FZ_A_TEXCOORD}};

static double control_value(fz_gen *g, const map_target *t, int j)
{
    switch (t->kind) {
    case FZ_A_VERTEX:
        return j == 3 ? fz_range(g, 0.5, 2) : fz_range(g, -1.5, 1.5);
    case FZ_A_NORMAL:
        return fz_normalish(g);
    case FZ_A_COLOR:
        return fz_unit(g);
    default:
        return fz_range(g, -2, 2);
    }
}

/* An order: 1..8, or (outside lists) one GL rejects.  Inside glNewList a
 * hostile order makes the recorder copy a size computed from it (issue 13
 * item 1, glMap order in lists, fixed on branch i13-fix). */
static int map_order(fz_gen *g, int least)
{
    static const int bad[] = {0, -1, 31, 33, 1000, INT_MAX, INT_MIN};
    if (!g->maybe_list && fz_chance(g, 8))
        return bad[fz_below(g, 7)];
    return least + fz_below(g, 9 - least);
}

static void fill_controls(fz_gen *g, fz_call *c, const map_target *t, size_t values, bool dbl)
{
    unsigned char *b = fz_alloc_blob(c, values * (dbl ? 8 : 4));
    for (size_t v = 0; v < values; v++) {
        double d = control_value(g, t, (int)(v % (size_t)t->k));
        float f = (float)d;
        memcpy(b + v * (dbl ? 8 : 4), dbl ? (void *)&d : (void *)&f, dbl ? 8 : 4);
    }
}

static void gen_map(fz_gen *g, bool two)
{
    const map_target *t = two ? &map2[fz_below(g, 6)] : &map1[fz_below(g, 7)];
    fz_call *c = fz_push(g, two ? OP_MAP2 : OP_MAP1);
    bool dbl = fz_chance(g, 30);
    c->i[0] = fz_chance(g, 95) ? t->target : GL_MAP1_VERTEX_3 + 100;
    c->i[5] = dbl;
    c->f[0] = fz_range(g, -1, 1);
    c->f[1] = fz_chance(g, 95) ? c->f[0] + fz_range(g, 0.5, 2) : c->f[0];
    c->f[2] = fz_range(g, -1, 1);
    c->f[3] = fz_chance(g, 95) ? c->f[2] + fz_range(g, 0.5, 2) : c->f[2];
    int vorder = map_order(g, 2), uorder = map_order(g, two ? 2 : 1);
    int vstride = fz_chance(g, 95) ? t->k + fz_below(g, 2) : t->k - 1;
    /* vorder * vstride in 64 bits: a hostile order overflowed int (UBSan) */
    int64_t across = (int64_t)vorder * vstride;
    int row = across > INT_MAX - 1 ? INT_MAX - 1 : across < INT_MIN ? INT_MIN : (int)across;
    int ustride = fz_chance(g, 95) ? (two ? row : t->k) + fz_below(g, 2) : t->k - 1;
    bool ok = uorder >= 1 && uorder <= 30 && ustride >= t->k && (!two || (vorder >= 1 && vorder <= 30 && vstride >= t->k));
    size_t values = 8;
    if (ok)
        values = (size_t)(uorder - 1) * (size_t)ustride + (two ? (size_t)(vorder - 1) * (size_t)vstride : 0) +
                 (size_t)t->k;
    c->i[1] = ustride;
    c->i[2] = uorder;
    c->i[3] = vstride;
    c->i[4] = vorder;
    fill_controls(g, c, t, values, dbl);
    if (fz_chance(g, 70)) {
        c = fz_push(g, OP_ENABLE);
        c->i[0] = t->target;
    }
}

static void gen_eval_point(fz_gen *g)
{
    fz_call *c;
    switch (fz_below(g, 4)) {
    case 0:
        c = fz_push(g, OP_EVALCOORD1);
        c->f[0] = fz_range(g, -1, 2);
        break;
    case 1:
        c = fz_push(g, OP_EVALCOORD2);
        c->f[0] = fz_range(g, -1, 2);
        c->f[1] = fz_range(g, -1, 2);
        break;
    case 2:
        c = fz_push(g, OP_EVALPOINT1);
        c->i[0] = fz_below(g, 20) - 2;
        break;
    default:
        c = fz_push(g, OP_EVALPOINT2);
        c->i[0] = fz_below(g, 20) - 2;
        c->i[1] = fz_below(g, 20) - 2;
        break;
    }
}

/* A mesh range: small, reversed or empty.  glEvalMesh with an end of
 * INT_MAX never returns (issue 13 item 1, fixed on branch i13-fix; Mesa
 * alone loops as long). */
static void mesh_range(fz_gen *g, int64_t *lo, int64_t *hi)
{
    *lo = fz_below(g, 10) - 2;
    *hi = *lo + fz_below(g, 18) - 2;
}

static void gen_eval(fz_gen *g)
{
    static const GLenum mesh1[] = {GL_POINT, GL_LINE};
    static const GLenum mesh2[] = {GL_POINT, GL_LINE, GL_FILL};
    fz_call *c;
    switch (fz_below(g, 6)) {
    case 0:
    case 1:
        gen_map(g, fz_chance(g, 50));
        break;
    case 2:
        c = fz_push(g, fz_chance(g, 50) ? OP_MAPGRID1 : OP_MAPGRID2);
        c->i[0] = fz_chance(g, 92) ? 1 + fz_below(g, 16) : fz_chance(g, 50) ? 0 : -1;
        c->i[1] = fz_chance(g, 92) ? 1 + fz_below(g, 16) : -1;
        c->f[0] = fz_range(g, -1, 1);
        c->f[1] = c->f[0] + fz_range(g, -2, 2);
        c->f[2] = fz_range(g, -1, 1);
        c->f[3] = c->f[2] + fz_range(g, -2, 2);
        break;
    case 3:
    case 4:
        c = fz_push(g, OP_EVALMESH2);
        c->i[0] = FZ_ENUM(g, mesh2);
        mesh_range(g, &c->i[1], &c->i[2]);
        mesh_range(g, &c->i[3], &c->i[4]);
        break;
    default:
        c = fz_push(g, OP_EVALMESH1);
        c->i[0] = FZ_ENUM(g, mesh1);
        mesh_range(g, &c->i[1], &c->i[2]);
        break;
    }
}

/* ---- feedback and selection ---- */

static void gen_draw_something(fz_gen *g)
{
    switch (fz_below(g, 4)) {
    case 0:
        gen_begin_block(g);
        break;
    case 1:
        fz_gen_draw(g);
        break;
    default:
        /* No evaluators in feedback or selection: litgl's feedback of
         * evaluated points and meshes differs from Mesa's (fuzz-run seeds
         * 6, 14 and 19, reported). */
        fz_gen_single(g);
        break;
    }
}

static void gen_feedback_block(fz_gen *g)
{
    static const GLenum types[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE};
    if (g->maybe_list) {
        /* Mesa 22.3.6 runs a GL_COMPILE_AND_EXECUTE list's glBegin/glEnd
         * blocks at the next compiled command or glEndList, after any
         * glRenderMode (not compiled) made between, litgl at glEnd
         * (found/cae-deferred-block.c, open): none while compiling. */
        fz_gen_single(g);
        return;
    }
    bool select = fz_chance(g, 40);
    fz_call *c = fz_push(g, select ? OP_SELECTBUFFER : OP_FEEDBACKBUFFER);
    int max = select ? FZ_SELECT_MAX : FZ_FEEDBACK_MAX;
    c->i[0] = fz_chance(g, 93) ? fz_below(g, max + 1) : -1;
    c->i[1] = FZ_ENUM(g, types);
    c = fz_push(g, OP_RENDERMODE);
    c->i[0] = select ? GL_SELECT : GL_FEEDBACK;
    if (select)
        fz_push(g, OP_INITNAMES);
    bool was = g->in_feedback;
    g->in_feedback = true;
    int n = 1 + fz_below(g, 4);
    for (int k = 0; k < n; k++) {
        if (select && fz_chance(g, 40)) {
            int op = (int[]){OP_PUSHNAME, OP_LOADNAME, OP_POPNAME}[fz_below(g, 3)];
            c = fz_push(g, op);
            c->i[0] = fz_below(g, 100);
        } else if (!select && fz_chance(g, 20)) {
            c = fz_push(g, OP_PASSTHROUGH);
            c->f[0] = fz_chance(g, 70) ? fz_below(g, 100) : fz_hostile_float(g);
        }
        gen_draw_something(g);
    }
    g->in_feedback = was;
    c = fz_push(g, OP_RENDERMODE);
    c->i[0] = fz_chance(g, 95) ? GL_RENDER : GL_FEEDBACK + 50;
}

static void gen_attrib(fz_gen *g)
{
    static const int64_t masks[] = {GL_ALL_ATTRIB_BITS, GL_LIGHTING_BIT, GL_ENABLE_BIT, GL_TRANSFORM_BIT,
                                    GL_CURRENT_BIT, GL_EVAL_BIT, GL_LIST_BIT, GL_POLYGON_BIT | GL_VIEWPORT_BIT,
                                    GL_LIGHTING_BIT | GL_CURRENT_BIT, 0};
    if (fz_chance(g, 50)) {
        fz_call *c = fz_push(g, OP_PUSHATTRIB);
        c->i[0] = fz_chance(g, 95) ? masks[fz_below(g, 10)] : (int64_t)(fz_rand(g) & 0xFFFFFFFF);
    } else {
        fz_push(g, OP_POPATTRIB);
    }
}

/* A stray glBegin, glEnd, glNewList, glEndList or glRenderMode.  No list
 * may record an unmatched glBegin or glEnd (the generator could no longer
 * tell where it is), so a stray glBegin is made only outside lists and a
 * stray glEndList only outside glBegin/glEnd. */
static void gen_stray(fz_gen *g)
{
    static const GLenum rmodes[] = {GL_RENDER, GL_SELECT, GL_FEEDBACK};
    fz_call *c;
    switch (fz_below(g, 5)) {
    case 0:
        if (g->maybe_list)
            break;
        c = fz_push(g, OP_BEGIN);
        c->i[0] = FZ_ENUM(g, prim_modes);
        g->maybe_begin = true;
        break;
    case 1:
        fz_push(g, OP_END);
        if (!g->maybe_list)
            g->maybe_begin = false;
        break;
    case 2:
        if (g->in_list_body)
            break;
        c = fz_push(g, OP_NEWLIST);
        c->i[0] = list_name(g);
        c->i[1] = GL_COMPILE;
        if (!g->maybe_list)
            g->body_calls = 0;
        g->maybe_list = true;
        break;
    case 3:
        if (g->maybe_begin || g->in_list_body)
            break;
        fz_push(g, OP_ENDLIST);
        g->maybe_list = g->list_called = false;
        break;
    default:
        c = fz_push(g, OP_RENDERMODE);
        c->i[0] = FZ_ENUM(g, rmodes);
        break;
    }
}

/* What a list body holds: anything but another list block and the
 * matrix blocks of gen_other_matrix. */
static void gen_body_op(fz_gen *g)
{
    int r = fz_below(g, 100);
    if (r < 30)
        fz_gen_single(g);
    else if (r < 40)
        fz_push(g, OP_GETERROR);
    else if (r < 58)
        gen_begin_block(g);
    else if (r < 70)
        fz_gen_draw(g);
    else if (r < 76)
        fz_gen_client_state(g);
    else if (r < 82)
        gen_list_op(g);
    else if (r < 90)
        gen_eval(g);
    else if (r < 94)
        gen_attrib(g);
    else if (r < 96)
        gen_feedback_block(g);
    else if (r < 98)
        gen_list_block(g); /* glNewList inside glNewList: GL_INVALID_OPERATION */
    else
        gen_stray(g);
}

void fz_gen_any(fz_gen *g)
{
    if (g->maybe_begin && !g->maybe_list && fz_chance(g, 30)) {
        fz_push(g, OP_END);
        g->maybe_begin = false;
        return;
    }
    if (g->maybe_list && !g->maybe_begin && !g->in_list_body && fz_chance(g, 10)) {
        fz_push(g, OP_ENDLIST);
        g->maybe_list = g->list_called = false;
        return;
    }
    int r = fz_below(g, 100);
    if (r < 28)
        fz_gen_single(g);
    else if (r < 42)
        fz_push(g, OP_GETERROR);
    else if (r < 54)
        gen_begin_block(g);
    else if (r < 64)
        fz_gen_draw(g);
    else if (r < 71) {
        if (!g->maybe_begin)
            fz_gen_client_state(g);
    } else if (r < 76) {
        if (!g->maybe_begin)
            fz_gen_buffer(g);
    } else if (r < 81)
        gen_list_block(g);
    else if (r < 86)
        gen_list_op(g);
    else if (r < 90)
        gen_eval(g);
    else if (r < 93)
        gen_feedback_block(g);
    else if (r < 95) {
        if (!g->maybe_list && !g->maybe_begin)
            fz_gen_other_matrix(g);
    } else if (r < 98)
        gen_attrib(g);
    else
        gen_stray(g);
}

/* Every array pointer set (a draw through a never-set pointer reads
 * address 0 in Mesa too), a shininess of at least 1, a view. */
void fz_gen_prologue(fz_gen *g)
{
    for (int kind = 0; kind < FZ_A_COUNT; kind++)
        if (kind != FZ_A_TEXCOORD)
            fz_gen_pointer(g, kind, true);
    for (int unit = FZ_TEX_UNITS - 1; unit >= 0; unit--) {
        fz_call *c = fz_push(g, OP_CLIENTACTIVETEX);
        c->i[0] = GL_TEXTURE0 + unit;
        g->cl.client_unit = unit;
        fz_gen_pointer(g, FZ_A_TEXCOORD, true);
    }
    fz_call *c = fz_push(g, OP_MATERIALF);
    c->i[0] = GL_FRONT_AND_BACK;
    c->i[1] = GL_SHININESS;
    c->f[0] = fz_range(g, 1, 128);
    c = fz_push(g, OP_MATRIXMODE);
    c->i[0] = GL_PROJECTION;
    c = fz_push(g, OP_ORTHO);
    double v[6] = {-2, 2, -2, 2, -20, 20};
    memcpy(c->f, v, sizeof v);
    c = fz_push(g, OP_MATRIXMODE);
    c->i[0] = GL_MODELVIEW;
    if (fz_chance(g, 80)) {
        c = fz_push(g, OP_ENABLE);
        c->i[0] = GL_LIGHTING;
        c = fz_push(g, OP_ENABLE);
        c->i[0] = GL_LIGHT0;
    }
    c = fz_push(g, OP_ENABLECLIENT);
    c->i[0] = GL_VERTEX_ARRAY;
}

void fz_generate(fz_seq *s, uint64_t seed, size_t calls)
{
    fz_gen g;
    memset(&g, 0, sizeof g);
    memset(s, 0, sizeof *s);
    g.rng = seed * 0x2545F4914F6CDD1Dull + 1;
    g.s = s;
    g.cap = 4 + fz_below(&g, 253);
    g.buffer_bytes = (size_t)g.cap * 32 + 64;
    for (int k = 0; k < FZ_SLOTS; k++)
        g.cl.dangling[k] = true;
    fz_gen_prologue(&g);
    while (s->n < calls)
        fz_gen_any(&g);
}

void fz_seq_free(fz_seq *s)
{
    for (size_t k = 0; k < s->n; k++)
        free(s->call[k].blob);
    free(s->call);
    memset(s, 0, sizeof *s);
}
