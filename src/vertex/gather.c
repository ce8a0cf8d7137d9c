/* Reading vertex attributes of any GL type into float structure of arrays. */
#include <stdint.h>
#include <string.h>

#include "vertex.h"
#include "vertex_internal.h"

size_t lgl_type_size(GLenum type)
{
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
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
    default:
        return 0.0f;
    }
}

void lgl_gather(const lgl_client_array *a, size_t first, size_t count, int ncomp, const float defaults[4],
                bool normalized, float *const dst[])
{
    size_t tsize = lgl_type_size(a->type);
    size_t stride = a->stride ? (size_t)a->stride : tsize * (size_t)a->size;
    int have = a->size < ncomp ? a->size : ncomp;
    const unsigned char *base = (const unsigned char *)a->ptr + first * stride;
    if (a->type == GL_FLOAT && tsize) {
        for (size_t i = 0; i < count; i++) {
            const unsigned char *e = base + i * stride;
            for (int k = 0; k < have; k++)
                memcpy(&dst[k][i], e + 4 * (size_t)k, 4);
        }
    } else {
        for (size_t i = 0; i < count; i++) {
            const unsigned char *e = base + i * stride;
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
