/* The generator's arrays, draws and buffer objects.  Every pointer the
 * GL may read through holds `cap` vertices and every index and range stays
 * below cap: the hostility is in the enums, sizes, strides, counts and the
 * mix of client memory and buffers, never in reads past an array (Mesa
 * alone would read garbage or crash there too). */
#include "gen_util.h"

#include <limits.h>
#include <math.h>
#include <string.h>

/* GL_INT_2_10_10_10_REV is left out: Mesa's glArrayElement and list
 * compiler read its elements as four doubles, past the end of an array. */
static const GLenum types[] = {GL_FLOAT, GL_FLOAT, GL_DOUBLE, GL_SHORT, GL_INT, GL_BYTE, GL_UNSIGNED_BYTE,
                               GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_HALF_FLOAT, GL_UNSIGNED_INT_2_10_10_10_REV};
static const GLenum modes[] = {GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
                               GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};

bool fz_arrays_drawable(const fz_gen *g)
{
    for (int k = 0; k < FZ_SLOTS; k++)
        if (g->cl.dangling[k])
            return false;
    return true;
}

/* One component of an array element of the given kind and type, written
 * at p: positions near the view, normals of length >= 0.3, colours. */
static void put_component(fz_gen *g, unsigned char *p, int kind, GLenum type)
{
    double v = kind == FZ_A_NORMAL ? fz_normalish(g)
             : kind == FZ_A_VERTEX ? fz_range(g, -1.5, 1.5)
             : kind == FZ_A_EDGE   ? fz_below(g, 2)
                                   : fz_unit(g);
    switch (type) {
    case GL_FLOAT: {
        float f = (float)v;
        memcpy(p, &f, 4);
        break;
    }
    case GL_DOUBLE:
        memcpy(p, &v, 8);
        break;
    case GL_HALF_FLOAT: {
        static const uint16_t halves[] = {0x3C00, 0x3800, 0xBC00, 0x3555, 0xB800};
        memcpy(p, &halves[fz_below(g, 5)], 2);
        break;
    }
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
        *p = (unsigned char)(kind == FZ_A_VERTEX ? (signed char)(fz_below(g, 5) - 2) : (signed char)(v * 127));
        break;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT: {
        int16_t s = (int16_t)(kind == FZ_A_VERTEX ? fz_below(g, 5) - 2 : v * 32767);
        memcpy(p, &s, 2);
        break;
    }
    default: {
        int32_t i = (int32_t)(kind == FZ_A_VERTEX ? fz_below(g, 5) - 2 : v * 2147483000.0);
        memcpy(p, &i, 4);
        break;
    }
    }
}

/* One GL_UNSIGNED_INT_2_10_10_10_REV element at p: positions of small
 * integers (w 1), any bits for the rest. */
static void put_packed(fz_gen *g, unsigned char *p, int kind)
{
    uint32_t v = kind == FZ_A_VERTEX ? (uint32_t)fz_below(g, 3) | (uint32_t)fz_below(g, 3) << 10 |
                                           (uint32_t)fz_below(g, 3) << 20 | 1u << 30
                                     : (uint32_t)fz_rand(g);
    memcpy(p, &v, 4);
}

/* A fresh array pointer (client memory or an offset into the bound
 * buffer), its size, type and stride valid or not. */
void fz_gen_pointer(fz_gen *g, int kind, bool tame)
{
    static const int sizes[] = {2, 3, 4, 3, 4, 1, 0, 5, GL_BGRA};
    fz_call *c = fz_push(g, OP_POINTER);
    int size = kind == FZ_A_NORMAL || kind == FZ_A_SECCOLOR ? 3 : kind == FZ_A_FOG || kind == FZ_A_EDGE ? 1 : 4;
    if (tame || fz_chance(g, 80))
        size = kind == FZ_A_VERTEX ? 2 + fz_below(g, 3) : kind == FZ_A_TEXCOORD ? 1 + fz_below(g, 4) : size;
    else
        size = sizes[fz_below(g, 9)];
    GLenum type = kind == FZ_A_EDGE ? GL_UNSIGNED_BYTE : tame ? GL_FLOAT : FZ_ENUM(g, types);
    if (size == GL_BGRA && fz_chance(g, 70))
        type = fz_chance(g, 80) ? GL_UNSIGNED_BYTE : GL_UNSIGNED_INT_2_10_10_10_REV;
    bool packed = type == GL_UNSIGNED_INT_2_10_10_10_REV;
    if (packed && size != GL_BGRA && fz_chance(g, 80))
        size = 4; /* mostly the one size it takes */
    int comps = size == GL_BGRA ? 4 : size < 1 ? 1 : size > 4 ? 4 : size;
    int elem = packed ? 4 : comps * fz_type_size(type);
    int stride = fz_chance(g, 50) ? 0 : elem + 4 * fz_below(g, 3);
    if (stride > 32)
        stride = 0;
    bool bad_stride = !tame && fz_chance(g, 4);
    c->i[0] = kind;
    c->i[1] = size;
    c->i[2] = type;
    c->i[3] = bad_stride ? -4 : stride;
    int step = stride ? stride : elem;
    int slot = kind == FZ_A_TEXCOORD ? FZ_A_COUNT + g->cl.client_unit : kind;
    int ab = g->cl.array_buffer;
    if (ab && g->filled[ab] && elem <= 32) {
        c->i[4] = 1;
        c->i[5] = 4 * fz_below(g, 4);
    } else if (!ab) {
        size_t len = (size_t)(g->cap - 1) * (size_t)step + (size_t)elem;
        unsigned char *b = fz_alloc_blob(c, len);
        for (size_t k = 0; k + 1 < len; k++)
            b[k] = (unsigned char)fz_rand(g);
        for (int v = 0; v < g->cap && packed; v++)
            put_packed(g, b + (size_t)v * (size_t)step, kind);
        for (int v = 0; v < g->cap && !packed; v++)
            for (int j = 0; j < comps; j++)
                put_component(g, b + (size_t)v * (size_t)step + (size_t)j * (size_t)fz_type_size(type), kind, type);
    } else {
        /* a buffer bound but not (surely) filled: an offset of 0 into it
         * would be read past its end; make it an error instead */
        c->i[3] = -4;
        bad_stride = true;
    }
    /* An invalid size or type leaves the pointer as it was.  A negative
     * stride is an error too, yet Mesa 22.3.6 sets a pointer of a good
     * format (litgl as well): read backwards from the start of the array,
     * before it, and Mesa's draws crash on it, so nothing draws from it. */
    bool valid = (size == GL_BGRA ? kind == FZ_A_COLOR || kind == FZ_A_SECCOLOR : size >= 1 && size <= 4) &&
                 (!packed || size == 4 || size == GL_BGRA);
    if (valid) {
        g->cl.dangling[slot] = bad_stride;
        g->cl.source[slot] = c->i[4] ? ab : 0;
    }
}

static int interleaved_stride(GLenum format)
{
    switch (format) {
    case GL_V2F: return 8;
    case GL_V3F: return 12;
    case GL_C4UB_V2F: return 12;
    case GL_C4UB_V3F: return 16;
    case GL_C3F_V3F: return 24;
    case GL_N3F_V3F: return 24;
    case GL_C4F_N3F_V3F: return 40;
    case GL_T2F_V3F: return 20;
    case GL_T4F_V4F: return 32;
    case GL_T2F_C4UB_V3F: return 24;
    case GL_T2F_C3F_V3F: return 32;
    case GL_T2F_N3F_V3F: return 32;
    case GL_T2F_C4F_N3F_V3F: return 48;
    case GL_T4F_C4F_N3F_V4F: return 60;
    default: return 0;
    }
}

static void gen_interleaved(fz_gen *g)
{
    static const GLenum formats[] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F,
                                     GL_C4F_N3F_V3F, GL_T2F_V3F, GL_T4F_V4F, GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F,
                                     GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};
    if (g->cl.array_buffer)
        return; /* the pointer would be an offset into the buffer */
    fz_call *c = fz_push(g, OP_INTERLEAVED);
    GLenum format = FZ_ENUM(g, formats);
    int fs = interleaved_stride(format);
    int stride = fz_chance(g, 60) ? 0 : fz_chance(g, 90) ? fs + 4 * fz_below(g, 3) : -8;
    c->i[0] = format;
    c->i[1] = stride;
    int step = stride > 0 ? stride : fs ? fs : 8;
    size_t len = (size_t)g->cap * (size_t)step;
    unsigned char *b = fz_alloc_blob(c, len);
    for (size_t k = 0; k + 4 <= len; k += 4) {
        float f = (float)fz_normalish(g);
        memcpy(b + k, &f, 4);
    }
    if (fs && stride >= 0) {
        int slots[] = {FZ_A_VERTEX, FZ_A_NORMAL, FZ_A_COLOR, FZ_A_COUNT + g->cl.client_unit};
        for (int k = 0; k < 4; k++) {
            g->cl.dangling[slots[k]] = false;
            g->cl.source[slots[k]] = 0;
        }
    }
}

/* count indices of the given type below cap, into blob at b. */
static void put_indices(fz_gen *g, unsigned char *b, int count, GLenum type)
{
    int ts = fz_type_size(type);
    int limit = type == GL_UNSIGNED_BYTE && g->cap > 256 ? 256 : g->cap;
    int base = fz_below(g, limit);
    for (int k = 0; k < count; k++) {
        /* mostly near each other, sometimes anywhere below cap */
        uint32_t v = (uint32_t)(fz_chance(g, 80) ? (base + fz_below(g, 8)) % limit : fz_below(g, limit));
        if (ts == 1)
            b[k] = (unsigned char)v;
        else if (ts == 2) {
            uint16_t s = (uint16_t)v;
            memcpy(b + 2 * k, &s, 2);
        } else
            memcpy(b + 4 * k, &v, 4);
    }
}

static int draw_count(fz_gen *g)
{
    if (fz_chance(g, 5))
        return fz_chance(g, 50) ? -1 : INT_MIN;
    int n = fz_chance(g, 80) ? fz_below(g, 13) : fz_below(g, g->cap + 1);
    return n > g->cap ? g->cap : n;
}

static void gen_element_draw(fz_gen *g)
{
    static const GLenum itypes[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT};
    GLenum type = FZ_ENUM(g, itypes);
    int count = draw_count(g);
    int n = count > 0 ? count : 0;
    int ts = fz_type_size(type);
    int which = fz_below(g, 4);
    if (which == 0 && n > 0) { /* from an element buffer, which is unbound after */
        fz_call *c = fz_push(g, OP_BINDBUFFER);
        c->i[0] = GL_ELEMENT_ARRAY_BUFFER;
        c->i[1] = FZ_ELEMENT_BUFFER;
        c = fz_push(g, OP_BUFFERDATA);
        c->i[0] = GL_ELEMENT_ARRAY_BUFFER;
        c->i[1] = n * ts;
        c->i[2] = GL_STATIC_DRAW;
        put_indices(g, fz_alloc_blob(c, (size_t)(n * ts)), n, type);
        c = fz_push(g, OP_DRAWELEMENTS);
        c->i[0] = FZ_ENUM(g, modes);
        c->i[1] = count;
        c->i[2] = type;
        c->i[3] = 1;
        c = fz_push(g, OP_BINDBUFFER);
        c->i[0] = GL_ELEMENT_ARRAY_BUFFER;
        c->i[1] = 0;
        return;
    }
    fz_call *c = fz_push(g, which == 1 ? OP_DRAWRANGE : OP_DRAWELEMENTS);
    put_indices(g, fz_alloc_blob(c, (size_t)(n * ts)), n, type);
    c->i[0] = FZ_ENUM(g, modes);
    if (which != 1) {
        c->i[1] = count;
        c->i[2] = type;
        return;
    }
    /* glDrawRangeElements: the true range (a false one is undefined), or
     * end < start (GL_INVALID_VALUE) */
    uint32_t lo = UINT32_MAX, hi = 0;
    for (int k = 0; k < n; k++) {
        uint32_t v = 0;
        memcpy(&v, c->blob + k * ts, (size_t)ts);
        lo = v < lo ? v : lo;
        hi = v > hi ? v : hi;
    }
    c->i[1] = n ? lo : 0;
    c->i[2] = n ? hi : 0;
    if (fz_chance(g, 5)) {
        c->i[1] = 5;
        c->i[2] = 2;
    }
    c->i[3] = count;
    c->i[4] = type;
}

static void gen_multidraw(fz_gen *g)
{
    int pc = fz_chance(g, 90) ? fz_below(g, 5) : -1;
    int n = pc > 0 ? pc : 0;
    if (fz_chance(g, 50)) {
        fz_call *c = fz_push(g, OP_MULTIDRAWARRAYS);
        c->i[0] = FZ_ENUM(g, modes);
        c->i[1] = pc;
        GLint *v = (GLint *)fz_alloc_blob(c, (size_t)(2 * n) * sizeof(GLint));
        for (int k = 0; k < n; k++) {
            int count = draw_count(g);
            v[n + k] = count;
            v[k] = count > 0 ? fz_below(g, g->cap - count + 1) : 0;
        }
        return;
    }
    static const GLenum itypes[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT};
    fz_call *c = fz_push(g, OP_MULTIDRAWELEMENTS);
    GLenum type = FZ_ENUM(g, itypes);
    int ts = fz_type_size(type);
    int counts[4] = {0};
    size_t len = 16, at[4];
    for (int k = 0; k < n; k++) {
        counts[k] = draw_count(g);
        at[k] = len;
        len += (size_t)(counts[k] > 0 ? counts[k] : 0) * (size_t)ts;
        len = (len + 3) & ~(size_t)3;
    }
    unsigned char *b = fz_alloc_blob(c, len);
    memcpy(b, counts, sizeof counts);
    for (int k = 0; k < n; k++) {
        put_indices(g, b + at[k], counts[k] > 0 ? counts[k] : 0, type);
        c->i[3 + k] = (int64_t)at[k];
    }
    c->i[0] = FZ_ENUM(g, modes);
    c->i[1] = type;
    c->i[2] = pc;
}

void fz_gen_draw(fz_gen *g)
{
    if (!fz_arrays_drawable(g))
        return;
    fz_call *c;
    switch (fz_below(g, 6)) {
    case 0:
    case 1: {
        c = fz_push(g, OP_DRAWARRAYS);
        int count = draw_count(g);
        c->i[0] = FZ_ENUM(g, modes);
        c->i[1] = count > 0 ? fz_below(g, g->cap - count + 1) : fz_below(g, 3);
        c->i[2] = count;
        break;
    }
    case 2:
    case 3:
        gen_element_draw(g);
        break;
    case 4:
        gen_multidraw(g);
        break;
    default:
        c = fz_push(g, OP_LOCKARRAYS);
        c->i[0] = fz_chance(g, 80) ? 0 : fz_hostile_int(g);
        c->i[1] = fz_chance(g, 80) ? g->cap : fz_hostile_int(g);
        if (fz_chance(g, 50))
            fz_push(g, OP_UNLOCKARRAYS);
        break;
    }
}

static const GLenum client_arrays[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                                       GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY, GL_EDGE_FLAG_ARRAY};

void fz_gen_client_state(fz_gen *g)
{
    fz_call *c;
    switch (fz_below(g, 8)) {
    case 0:
    case 1:
    case 2:
        fz_gen_pointer(g, fz_below(g, FZ_A_COUNT), false);
        break;
    case 3:
    case 4:
        c = fz_push(g, fz_chance(g, 70) ? OP_ENABLECLIENT : OP_DISABLECLIENT);
        c->i[0] = FZ_ENUM(g, client_arrays);
        break;
    case 5: {
        c = fz_push(g, OP_CLIENTACTIVETEX);
        int unit = fz_below(g, FZ_TEX_UNITS);
        bool bad = fz_chance(g, 10);
        c->i[0] = bad ? GL_TEXTURE0 + 40 : GL_TEXTURE0 + unit;
        if (!bad)
            g->cl.client_unit = unit;
        break;
    }
    case 6:
        gen_interleaved(g);
        break;
    default:
        if (fz_chance(g, 50)) {
            c = fz_push(g, OP_PUSHCLIENTATTRIB);
            c->i[0] = fz_chance(g, 90) ? (int64_t)GL_CLIENT_ALL_ATTRIB_BITS : (int64_t)GL_CLIENT_VERTEX_ARRAY_BIT;
            if (g->depth < FZ_CLIENT_STACK)
                g->stack[g->depth++] = g->cl;
        } else {
            fz_push(g, OP_POPCLIENTATTRIB);
            if (g->depth > 0)
                g->cl = g->stack[--g->depth];
        }
        break;
    }
}

/* Buffer objects 1..4 for arrays (5 is the element buffer of
 * gen_element_draw).  Data is always given: a buffer made from NULL has
 * undefined contents. Every float written is "normalish", aligned to 4. */
static void fill_floats(fz_gen *g, unsigned char *b, size_t len)
{
    for (size_t k = 0; k + 4 <= len; k += 4) {
        float f = (float)fz_normalish(g);
        memcpy(b + k, &f, 4);
    }
}

static void delete_buffer_name(fz_gen *g, int name)
{
    if (name < 1 || name > FZ_BUFFERS + 1)
        return;
    g->filled[name] = false;
    if (g->cl.array_buffer == name)
        g->cl.array_buffer = 0;
    for (int k = 0; k < FZ_SLOTS; k++)
        if (g->cl.source[k] == name)
            g->cl.dangling[k] = true;
}

void fz_gen_buffer(fz_gen *g)
{
    static const GLenum usages[] = {GL_STATIC_DRAW, GL_DYNAMIC_DRAW, GL_STREAM_DRAW, GL_STATIC_READ};
    static const GLenum targets[] = {GL_ARRAY_BUFFER};
    fz_call *c;
    int ab = g->cl.array_buffer;
    switch (fz_below(g, 9)) {
    case 0: {
        c = fz_push(g, OP_GENBUFFERS);
        c->i[0] = fz_chance(g, 90) ? fz_below(g, 9) : -1;
        break;
    }
    case 1:
    case 2: {
        c = fz_push(g, OP_BINDBUFFER);
        c->i[0] = FZ_ENUM(g, targets);
        c->i[1] = fz_below(g, FZ_BUFFERS + 1);
        if (c->i[0] == GL_ARRAY_BUFFER)
            g->cl.array_buffer = (int)c->i[1];
        break;
    }
    case 3:
    case 4: {
        c = fz_push(g, OP_BUFFERDATA);
        c->i[0] = FZ_ENUM(g, targets);
        bool bad = fz_chance(g, 8);
        size_t size = g->buffer_bytes + 4 * (size_t)fz_below(g, (int)g->buffer_bytes / 4);
        c->i[1] = bad ? (fz_chance(g, 50) ? -1 : (int64_t)1 << 62) : (int64_t)size;
        c->i[2] = FZ_ENUM(g, usages);
        if (!bad)
            fill_floats(g, fz_alloc_blob(c, size), size);
        bool valid = !bad && c->i[0] == GL_ARRAY_BUFFER &&
                     (c->i[2] == GL_STATIC_DRAW || c->i[2] == GL_DYNAMIC_DRAW || c->i[2] == GL_STREAM_DRAW ||
                      c->i[2] == GL_STATIC_READ);
        if (valid && ab)
            g->filled[ab] = true;
        if (ab && c->i[0] == GL_ARRAY_BUFFER && c->i[1] > ((int64_t)1 << 40)) {
            /* out of memory: the store may be gone, arrays in it too */
            g->filled[ab] = false;
            for (int k = 0; k < FZ_SLOTS; k++)
                if (g->cl.source[k] == ab)
                    g->cl.dangling[k] = true;
        }
        break;
    }
    case 5: {
        c = fz_push(g, OP_BUFFERSUBDATA);
        c->i[0] = FZ_ENUM(g, targets);
        int64_t off = 4 * fz_below(g, (int)g->buffer_bytes / 4 + 8);
        int64_t size = 4 * fz_below(g, (int)g->buffer_bytes / 4 + 8);
        if (fz_chance(g, 8))
            off = fz_chance(g, 50) ? -4 : INT_MAX;
        c->i[1] = off;
        c->i[2] = size;
        fill_floats(g, fz_alloc_blob(c, (size_t)size), (size_t)size);
        break;
    }
    case 6: {
        c = fz_push(g, OP_DELETEBUFFERS);
        int n = fz_chance(g, 95) ? 1 + fz_below(g, 2) : -1;
        c->i[0] = n;
        GLuint *names = (GLuint *)fz_alloc_blob(c, (size_t)(n > 0 ? n : 1) * sizeof(GLuint));
        for (int k = 0; k < n; k++) {
            names[k] = (GLuint)fz_below(g, FZ_BUFFERS + 2);
            delete_buffer_name(g, (int)names[k]);
        }
        break;
    }
    case 7: {
        static const GLenum access[] = {GL_WRITE_ONLY, GL_READ_WRITE, GL_READ_ONLY};
        c = fz_push(g, OP_MAPWRITE);
        c->i[0] = FZ_ENUM(g, targets);
        c->i[1] = FZ_ENUM(g, access);
        size_t len = 4 * (size_t)fz_below(g, (int)g->buffer_bytes / 2);
        fill_floats(g, fz_alloc_blob(c, len), len);
        break;
    }
    default: {
        c = fz_push(g, fz_chance(g, 70) ? OP_MAPRANGE : OP_COPYBUFFERSUB);
        int64_t off = 4 * fz_below(g, (int)g->buffer_bytes / 8), len = 4 * fz_below(g, (int)g->buffer_bytes / 8);
        if (c->op == OP_COPYBUFFERSUB) {
            c->i[0] = FZ_ENUM(g, targets);
            c->i[1] = FZ_ENUM(g, targets);
            c->i[2] = off;
            c->i[3] = 4 * fz_below(g, (int)g->buffer_bytes / 8);
            c->i[4] = fz_chance(g, 90) ? len : -4;
            break;
        }
        /* Never GL_MAP_INVALIDATE_* with a write: the contents become
         * undefined.  With a read it is GL_INVALID_OPERATION. */
        static const int64_t bits[] = {GL_MAP_WRITE_BIT, GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT,
                                       GL_MAP_READ_BIT, GL_MAP_READ_BIT | GL_MAP_INVALIDATE_RANGE_BIT,
                                       GL_MAP_WRITE_BIT | GL_MAP_UNSYNCHRONIZED_BIT, 0, 0x10000};
        c->i[0] = FZ_ENUM(g, targets);
        c->i[1] = fz_chance(g, 92) ? off : -4;
        c->i[2] = fz_chance(g, 92) ? len : (int64_t)1 << 40;
        c->i[3] = bits[fz_below(g, 7)];
        c->i[4] = 4 * fz_below(g, 8) - 4;
        c->i[5] = 4 * fz_below(g, 8);
        size_t blen = c->i[2] > 0 && c->i[2] < (int64_t)g->buffer_bytes ? (size_t)c->i[2] : 0;
        fill_floats(g, fz_alloc_blob(c, blen), blen);
        break;
    }
    }
}
