/* The triangles GL draws for each polygon primitive, with GL's winding
 * (OpenGL 2.1, 2.6.1): a strip's odd triangles reversed, fans and polygons
 * from their first vertex, quads and quad strips as two triangles each. */
#include "refine.h"

enum { TRIANGLES = 4, TRIANGLE_STRIP, TRIANGLE_FAN, QUADS, QUAD_STRIP, POLYGON };

size_t lgl_refine_triangle_count(unsigned mode, size_t count)
{
    switch (mode) {
    case TRIANGLES: return count / 3;
    case TRIANGLE_STRIP:
    case TRIANGLE_FAN:
    case POLYGON: return count >= 3 ? count - 2 : 0;
    case QUADS: return count / 4 * 2;
    case QUAD_STRIP: return count >= 4 ? (count / 2 - 1) * 2 : 0;
    default: return 0;
    }
}

static unsigned *put(unsigned *t, size_t a, size_t b, size_t c)
{
    t[0] = (unsigned)a;
    t[1] = (unsigned)b;
    t[2] = (unsigned)c;
    return t + 3;
}

void lgl_refine_triangulate(unsigned mode, size_t count, unsigned *t)
{
    size_t n = lgl_refine_triangle_count(mode, count);
    for (size_t i = 0; i < n; i++) {
        switch (mode) {
        case TRIANGLES: t = put(t, 3 * i, 3 * i + 1, 3 * i + 2); break;
        case TRIANGLE_STRIP: t = i % 2 ? put(t, i + 1, i, i + 2) : put(t, i, i + 1, i + 2); break;
        case TRIANGLE_FAN:
        case POLYGON: t = put(t, 0, i + 1, i + 2); break;
        case QUADS: {
            size_t q = 4 * (i / 2);
            t = i % 2 ? put(t, q, q + 2, q + 3) : put(t, q, q + 1, q + 2);
            break;
        }
        case QUAD_STRIP: {
            /* quad j: 2j, 2j+1, 2j+3, 2j+2 */
            size_t q = 2 * (i / 2);
            t = i % 2 ? put(t, q, q + 3, q + 2) : put(t, q, q + 1, q + 3);
            break;
        }
        }
    }
}
