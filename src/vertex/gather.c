/* Reading vertex attributes of any GL type into float structure of arrays. */
#include <stdint.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "vertex.h"
#include "vertex_internal.h"

size_t lgl_type_size(GLenum type)
{
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_HALF_FLOAT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
    }
}

static bool packed_type(GLenum type)
{
    return type == GL_INT_2_10_10_10_REV || type == GL_UNSIGNED_INT_2_10_10_10_REV;
}

size_t lgl_element_size(const lgl_client_array *a)
{
    return packed_type(a->type) ? 4 : lgl_type_size(a->type) * (size_t)a->size;
}

/* IEEE half to float, denormals, infinities and NaNs kept (as Mesa's
 * vertex fetch does). */
static float half_to_float(uint16_t h)
{
    uint32_t sign = (uint32_t)(h & 0x8000u) << 16, exp = (h >> 10) & 0x1fu, man = h & 0x3ffu, bits;
    if (exp == 0x1f) {
        bits = sign | 0x7f800000u | (man << 13);
    } else if (exp != 0) {
        bits = sign | ((exp + 112u) << 23) | (man << 13);
    } else {
        float f = (float)man * (1.0f / 16777216.0f); /* man * 2^-24, exact */
        memcpy(&bits, &f, 4);
        bits |= sign;
    }
    float f;
    memcpy(&f, &bits, 4);
    return f;
}

/* One GL_[UNSIGNED_]INT_2_10_10_10_REV element: x in the low ten bits, w
 * in the top two.  Normalized as Mesa's draw path does (GL 4.2's rule):
 * unsigned c / (2^b - 1), signed max(c / (2^(b-1) - 1), -1). */
static void read_packed(const unsigned char *p, GLenum type, bool normalized, float out[4])
{
    uint32_t v;
    memcpy(&v, p, 4);
    static const int bits[4] = {10, 10, 10, 2};
    for (int k = 0, shift = 0; k < 4; shift += bits[k], k++) {
        uint32_t u = (v >> shift) & ((1u << bits[k]) - 1u);
        if (type == GL_UNSIGNED_INT_2_10_10_10_REV) {
            out[k] = normalized ? (float)u / (float)((1u << bits[k]) - 1u) : (float)u;
            continue;
        }
        int32_t half = 1 << (bits[k] - 1);
        int32_t c = (int32_t)u >= half ? (int32_t)u - 2 * half : (int32_t)u;
        float f = normalized ? (float)c / (float)(half - 1) : (float)c;
        out[k] = f < -1.0f && normalized ? -1.0f : f;
    }
}

/* GL's integer-to-float rules for normalized attributes (colours, normals):
 * unsigned c maps to c/(2^b-1), signed c to (2c+1)/(2^b-1), as Mesa's
 * fixed-function attribute conversion does. */
static float read_component(const unsigned char *p, GLenum type, bool normalized)
{
    switch (type) {
    case GL_BYTE: {
        int8_t v;
        memcpy(&v, p, 1);
        return normalized ? (2.0f * v + 1.0f) / 255.0f : v;
    }
    case GL_UNSIGNED_BYTE:
        return normalized ? p[0] / 255.0f : p[0];
    case GL_SHORT: {
        int16_t v;
        memcpy(&v, p, 2);
        return normalized ? (2.0f * v + 1.0f) / 65535.0f : v;
    }
    case GL_UNSIGNED_SHORT: {
        uint16_t v;
        memcpy(&v, p, 2);
        return normalized ? v / 65535.0f : v;
    }
    case GL_INT: {
        int32_t v;
        memcpy(&v, p, 4);
        return normalized ? (float)((2.0 * v + 1.0) / 4294967295.0) : (float)v;
    }
    case GL_UNSIGNED_INT: {
        uint32_t v;
        memcpy(&v, p, 4);
        return normalized ? (float)(v / 4294967295.0) : (float)v;
    }
    case GL_FLOAT: {
        float v;
        memcpy(&v, p, 4);
        return v;
    }
    case GL_DOUBLE: {
        double v;
        memcpy(&v, p, 8);
        return (float)v;
    }
    case GL_HALF_FLOAT: {
        uint16_t v;
        memcpy(&v, p, 2);
        return half_to_float(v);
    }
    default:
        return 0.0f;
    }
}

#ifdef __SSE2__
/* Float arrays of 3 or 4 components into structure of arrays, four
 * vertices at a time: the common case of every lit draw (positions,
 * normals, colours).  A copy, so the values are the scalar loop's bit for
 * bit.  Packed three-component arrays (12-byte stride) load four vertices
 * as three vectors and deinterleave with shuffles; any stride of at least
 * 16 bytes loads each vertex as one vector (the fourth float read is still
 * inside the vertex's stride, except for the last vertex of the array,
 * left to the scalar loop).  Returns how many vertices it did. */
static size_t gather_float_sse(const unsigned char *base, size_t stride, size_t count, int have,
                               float *const dst[])
{
    size_t i = 0;
    if (have == 3 && stride == 12) {
        for (; i + 4 <= count; i += 4) {
            const float *p = (const float *)(const void *)(base + i * 12);
            __m128 a = _mm_loadu_ps(p), b = _mm_loadu_ps(p + 4), c = _mm_loadu_ps(p + 8);
            /* a = x0 y0 z0 x1, b = y1 z1 x2 y2, c = z2 x3 y3 z3 */
            __m128 u = _mm_shuffle_ps(b, c, _MM_SHUFFLE(1, 1, 2, 2));
            __m128 x = _mm_shuffle_ps(a, u, _MM_SHUFFLE(2, 0, 3, 0));
            __m128 v = _mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 1, 1));
            __m128 w = _mm_shuffle_ps(b, c, _MM_SHUFFLE(2, 2, 3, 3));
            __m128 y = _mm_shuffle_ps(v, w, _MM_SHUFFLE(2, 0, 2, 0));
            __m128 q = _mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2));
            __m128 r = _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 3, 0, 0));
            __m128 z = _mm_shuffle_ps(q, r, _MM_SHUFFLE(2, 0, 2, 0));
            _mm_storeu_ps(dst[0] + i, x);
            _mm_storeu_ps(dst[1] + i, y);
            _mm_storeu_ps(dst[2] + i, z);
        }
        return i;
    }
    if ((have != 3 && have != 4) || stride < 16 || count == 0)
        return 0;
    for (; i + 4 <= count - 1; i += 4) {
        __m128 r0 = _mm_loadu_ps((const float *)(const void *)(base + i * stride));
        __m128 r1 = _mm_loadu_ps((const float *)(const void *)(base + (i + 1) * stride));
        __m128 r2 = _mm_loadu_ps((const float *)(const void *)(base + (i + 2) * stride));
        __m128 r3 = _mm_loadu_ps((const float *)(const void *)(base + (i + 3) * stride));
        _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
        _mm_storeu_ps(dst[0] + i, r0);
        _mm_storeu_ps(dst[1] + i, r1);
        _mm_storeu_ps(dst[2] + i, r2);
        if (have == 4)
            _mm_storeu_ps(dst[3] + i, r3);
    }
    return i;
}
#endif

/* Element i of an array at base, stride bytes apart.  A stride may be
 * negative (Mesa takes such a pointer, see api/arrays.c): unsigned
 * address arithmetic, which wraps as the address does. */
static const unsigned char *element_at(const unsigned char *base, ptrdiff_t stride, size_t i)
{
    return (const unsigned char *)((uintptr_t)base + (uintptr_t)((ptrdiff_t)i * stride));
}

/* Packed and GL_BGRA elements, one at a time: four components decoded,
 * red and blue swapped back for GL_BGRA. */
static void gather_reordered(const lgl_client_array *a, const unsigned char *base, ptrdiff_t stride, size_t count,
                             int have, bool normalized, float *const dst[])
{
    size_t tsize = lgl_type_size(a->type);
    for (size_t i = 0; i < count; i++) {
        const unsigned char *e = element_at(base, stride, i);
        float v[4];
        if (packed_type(a->type))
            read_packed(e, a->type, normalized, v);
        else
            for (int k = 0; k < 4; k++)
                v[k] = read_component(e + tsize * (size_t)k, a->type, normalized);
        if (a->bgra) {
            float b = v[0];
            v[0] = v[2];
            v[2] = b;
        }
        for (int k = 0; k < have; k++)
            dst[k][i] = v[k];
    }
}

void lgl_gather(const lgl_client_array *a, size_t first, size_t count, int ncomp, const float defaults[4],
                bool normalized, float *const dst[])
{
    size_t tsize = lgl_type_size(a->type);
    ptrdiff_t stride = a->stride ? (ptrdiff_t)a->stride : (ptrdiff_t)lgl_element_size(a);
    normalized |= a->normalized;
    int have = a->size < ncomp ? a->size : ncomp;
    const unsigned char *base = element_at((const unsigned char *)a->ptr, stride, first);
    if (packed_type(a->type) || a->bgra) {
        gather_reordered(a, base, stride, count, have, normalized, dst);
    } else if (a->type == GL_FLOAT && tsize) {
        size_t i = 0;
#ifdef __SSE2__
        /* the last vertex of the whole array may end after 4 * size bytes */
        if (stride > 0 && (have == a->size || stride >= 16))
            i = gather_float_sse(base, (size_t)stride, count, have, dst);
#endif
        for (; i < count; i++) {
            const unsigned char *e = element_at(base, stride, i);
            for (int k = 0; k < have; k++)
                memcpy(&dst[k][i], e + 4 * (size_t)k, 4);
        }
    } else {
        for (size_t i = 0; i < count; i++) {
            const unsigned char *e = element_at(base, stride, i);
            for (int k = 0; k < have; k++)
                dst[k][i] = read_component(e + tsize * (size_t)k, a->type, normalized);
        }
    }
    for (int k = have; k < ncomp; k++)
        for (size_t i = 0; i < count; i++)
            dst[k][i] = defaults[k];
}

void lgl_fetch_element(const lgl_client_array *a, GLint i, int n, bool normalized, float out[4])
{
    static const float defaults[4] = {0, 0, 0, 1};
    float *dst[4] = {&out[0], &out[1], &out[2], &out[3]};
    lgl_gather(a, (size_t)i, 1, n, defaults, normalized, dst);
}

void lgl_fill(size_t count, int ncomp, const float value[], float *const dst[])
{
    for (int k = 0; k < ncomp; k++)
        for (size_t i = 0; i < count; i++)
            dst[k][i] = value[k];
}

unsigned lgl_index_at(GLenum type, const void *indices, size_t i)
{
    switch (type) {
    case GL_UNSIGNED_BYTE:
        return ((const uint8_t *)indices)[i];
    case GL_UNSIGNED_SHORT: {
        uint16_t v;
        memcpy(&v, (const unsigned char *)indices + 2 * i, 2);
        return v;
    }
    default: {
        uint32_t v;
        memcpy(&v, (const unsigned char *)indices + 4 * i, 4);
        return v;
    }
    }
}

/* The range of a lit glDrawElements: every index is read once, 16 bytes
 * at a time in vectors (GCC/Clang vector extensions, SSE2 on x86-64), and
 * the range goes on to the backend, which then need not scan again.  The
 * loads are memcpy's: GL asks no alignment of client indices. */
#define INDEX_RANGE(T, LANES)                                                                          \
    do {                                                                                               \
        typedef T vec __attribute__((vector_size(16)));                                                \
        const unsigned char *p = indices;                                                              \
        size_t i = 0;                                                                                  \
        T l, h;                                                                                        \
        memcpy(&l, p, sizeof l);                                                                       \
        h = l;                                                                                         \
        if (count >= LANES) {                                                                          \
            vec vl, vh;                                                                                \
            memcpy(&vl, p, sizeof vl);                                                                 \
            vh = vl;                                                                                   \
            for (i = LANES; i + LANES <= count; i += LANES) {                                          \
                vec v;                                                                                 \
                memcpy(&v, p + i * sizeof(T), sizeof v);                                               \
                vec lt = (vec)(v < vl), gt = (vec)(v > vh);                                            \
                vl = (v & lt) | (vl & ~lt);                                                            \
                vh = (v & gt) | (vh & ~gt);                                                            \
            }                                                                                          \
            for (int k = 0; k < LANES; k++) {                                                          \
                l = vl[k] < l ? vl[k] : l;                                                             \
                h = vh[k] > h ? vh[k] : h;                                                             \
            }                                                                                          \
        }                                                                                              \
        for (; i < count; i++) {                                                                       \
            T v;                                                                                       \
            memcpy(&v, p + i * sizeof(T), sizeof v);                                                   \
            l = v < l ? v : l;                                                                         \
            h = v > h ? v : h;                                                                         \
        }                                                                                              \
        *lo = l;                                                                                       \
        *hi = h;                                                                                       \
    } while (0)

void lgl_index_range(GLenum type, const void *indices, size_t count, unsigned *lo, unsigned *hi)
{
    if (count == 0) {
        *lo = 1;
        *hi = 0;
    } else if (type == GL_UNSIGNED_BYTE) {
        INDEX_RANGE(uint8_t, 16);
    } else if (type == GL_UNSIGNED_SHORT) {
        INDEX_RANGE(uint16_t, 8);
    } else {
        INDEX_RANGE(uint32_t, 4);
    }
}
