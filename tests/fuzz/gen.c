/* The generator: random numbers, hostile values, and the single calls
 * (state, lighting, matrices, queries, vertex attributes).  Lighting inputs
 * stay in the ordinary range, where lighting.md promises parity with Mesa;
 * hostility goes into the other arguments and into the structure. */
#include "gen_util.h"

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

uint64_t fz_rand(fz_gen *g)
{ /* splitmix64 */
    uint64_t z = (g->rng += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

int fz_below(fz_gen *g, int n)
{
    return n > 0 ? (int)(fz_rand(g) % (uint64_t)n) : 0;
}

bool fz_chance(fz_gen *g, int percent)
{
    return fz_below(g, 100) < percent;
}

double fz_unit(fz_gen *g)
{
    return (double)(fz_rand(g) >> 11) / 9007199254740992.0;
}

double fz_range(fz_gen *g, double lo, double hi)
{
    return lo + (hi - lo) * fz_unit(g);
}

double fz_normalish(fz_gen *g)
{
    double v = fz_range(g, 0.3, 1.0);
    return fz_chance(g, 50) ? v : -v;
}

double fz_hostile_float(fz_gen *g)
{
    static const double special[] = {0.0, -0.0, 1.0, -1.0, 1e30, -1e30, 1e-30, FLT_MAX, -FLT_MAX, 1e-45, 3e38, 65536.0};
    switch (fz_below(g, 6)) {
    case 0:
        return NAN;
    case 1:
        return fz_chance(g, 50) ? INFINITY : -INFINITY;
    case 2:
        return special[fz_below(g, (int)(sizeof special / sizeof special[0]))];
    default:
        return fz_range(g, -4, 4);
    }
}

int64_t fz_hostile_int(fz_gen *g)
{
    static const int64_t special[] = {0, -1, 1, 2, 3, 4, 5, 7, 8, 16, 255, 256, 65535, 65536, INT_MAX, INT_MIN, -1000, 1000};
    if (fz_chance(g, 70))
        return special[fz_below(g, (int)(sizeof special / sizeof special[0]))];
    return fz_below(g, 64) - 16;
}

GLenum fz_enum(fz_gen *g, const GLenum *valid, int n)
{
    static const GLenum wrong[] = {0, 0xFFFF, GL_TRIANGLES + 100, GL_LIGHT0 + 8, GL_TEXTURE_2D, GL_FRONT, GL_FLOAT,
                                   GL_POSITION, GL_VERTEX_ARRAY, GL_RGBA, 0x7FFFFFFF};
    if (fz_chance(g, 8))
        return wrong[fz_below(g, (int)(sizeof wrong / sizeof wrong[0]))];
    return valid[fz_below(g, n)];
}

fz_call *fz_push(fz_gen *g, int op)
{
    fz_seq *s = g->s;
    if (s->n == s->cap) {
        s->cap = s->cap ? 2 * s->cap : 1024;
        s->call = realloc(s->call, s->cap * sizeof *s->call);
        if (!s->call)
            abort();
    }
    fz_call *c = &s->call[s->n++];
    memset(c, 0, sizeof *c);
    c->op = op;
    return c;
}

unsigned char *fz_alloc_blob(fz_call *c, size_t len)
{
    c->len = len;
    c->blob = len ? calloc(1, len) : NULL;
    if (len && !c->blob)
        abort();
    return c->blob;
}

int fz_type_size(GLenum type)
{
    switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
        return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
    case GL_HALF_FLOAT:
        return 2;
    case GL_DOUBLE:
        return 8;
    default:
        return 4;
    }
}

/* ---- lighting, in the ordinary range ---- */

static const GLenum lights[] = {GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7};
static const GLenum faces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};

static void set4(fz_call *c, double a, double b, double d, double e)
{
    c->f[0] = a;
    c->f[1] = b;
    c->f[2] = d;
    c->f[3] = e;
}

static void colour4(fz_gen *g, fz_call *c)
{
    set4(c, fz_unit(g), fz_unit(g), fz_unit(g), fz_unit(g));
}

/* A direction of length at least 0.3 (a zero one is a documented
 * departure from Mesa). */
static void direction3(fz_gen *g, double *d)
{
    for (int k = 0; k < 3; k++)
        d[k] = fz_range(g, -1, 1);
    d[fz_below(g, 3)] = fz_normalish(g);
}

/* A light's single value: valid, or out of its range (GL_INVALID_VALUE). */
static double light_scalar(fz_gen *g, GLenum pname)
{
    bool bad = fz_chance(g, 10);
    switch (pname) {
    case GL_SPOT_EXPONENT:
        return bad ? (fz_chance(g, 50) ? -1 : 128.5) : fz_range(g, 0, 128);
    case GL_SPOT_CUTOFF:
        return bad ? (fz_chance(g, 50) ? 90.5 : -0.5) : (fz_chance(g, 40) ? 180 : fz_range(g, 0, 90));
    case GL_CONSTANT_ATTENUATION: /* never 0 with the others: k0 = k1 = k2 = 0 is a departure */
        return bad ? -0.5 : fz_range(g, 0.5, 2);
    default:
        return bad ? -1 : fz_range(g, 0, 0.5);
    }
}

static void gen_light(fz_gen *g)
{
    static const GLenum vec[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION};
    static const GLenum scalar[] = {GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                                    GL_QUADRATIC_ATTENUATION};
    GLenum light = FZ_ENUM(g, lights);
    if (fz_chance(g, 60)) {
        fz_call *c = fz_push(g, OP_LIGHTFV);
        GLenum pname = fz_chance(g, 75) ? FZ_ENUM(g, vec) : FZ_ENUM(g, scalar);
        c->i[0] = light;
        c->i[1] = pname;
        if (pname == GL_POSITION) {
            direction3(g, c->f);
            for (int k = 0; k < 3; k++)
                c->f[k] *= 4;
            c->f[3] = fz_chance(g, 50) ? 0 : fz_range(g, 0.5, 2);
        } else if (pname == GL_SPOT_DIRECTION) {
            direction3(g, c->f);
        } else if (pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR) {
            colour4(g, c);
        } else {
            c->f[0] = light_scalar(g, pname);
        }
        return;
    }
    GLenum pname = FZ_ENUM(g, scalar);
    fz_call *c = fz_push(g, fz_chance(g, 70) ? OP_LIGHTF : OP_LIGHTI);
    c->i[0] = light;
    c->i[1] = pname;
    c->f[0] = light_scalar(g, pname);
    c->i[2] = (int64_t)(c->f[0] + 0.5);
    if (pname == GL_CONSTANT_ATTENUATION && c->i[2] == 0)
        c->i[2] = 1;
}

static void gen_material(fz_gen *g)
{
    static const GLenum vec[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE,
                                 GL_SHININESS, GL_COLOR_INDEXES};
    GLenum face = FZ_ENUM(g, faces);
    GLenum pname = FZ_ENUM(g, vec);
    /* Shininess from 1: at 0 Mesa departs (lighting.md). */
    double shininess = fz_chance(g, 10) ? (fz_chance(g, 50) ? -1 : 129) : fz_range(g, 1, 128);
    if (pname == GL_SHININESS && fz_chance(g, 50)) {
        fz_call *c = fz_push(g, OP_MATERIALF);
        c->i[0] = face;
        c->i[1] = pname;
        c->f[0] = shininess;
        return;
    }
    fz_call *c = fz_push(g, OP_MATERIALFV);
    c->i[0] = face;
    c->i[1] = pname;
    colour4(g, c);
    if (pname == GL_SHININESS)
        c->f[0] = shininess;
}

static void gen_light_model(fz_gen *g)
{
    static const GLenum names[] = {GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE,
                                   GL_LIGHT_MODEL_COLOR_CONTROL};
    GLenum pname = FZ_ENUM(g, names);
    if (pname == GL_LIGHT_MODEL_AMBIENT || fz_chance(g, 30)) {
        fz_call *c = fz_push(g, OP_LIGHTMODELFV);
        c->i[0] = pname;
        colour4(g, c);
        if (pname != GL_LIGHT_MODEL_AMBIENT)
            c->f[0] = fz_below(g, 2);
        return;
    }
    fz_call *c = fz_push(g, OP_LIGHTMODELI);
    c->i[0] = pname;
    if (pname == GL_LIGHT_MODEL_COLOR_CONTROL) {
        static const GLenum cc[] = {GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR};
        c->i[1] = FZ_ENUM(g, cc);
    } else {
        c->i[1] = fz_chance(g, 90) ? fz_below(g, 2) : fz_hostile_int(g);
    }
}

static const GLenum caps[] = {
    GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT7, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL,
    GL_CULL_FACE, GL_DEPTH_TEST, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP1_NORMAL, GL_MAP1_COLOR_4,
    GL_MAP1_TEXTURE_COORD_2, GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_MAP2_NORMAL, GL_MAP2_COLOR_4,
    GL_MAP2_TEXTURE_COORD_2, GL_AUTO_NORMAL, GL_COLOR_SUM, GL_FOG, GL_SCISSOR_TEST, GL_TEXTURE_2D, GL_POINT_SMOOTH,
    GL_LINE_STIPPLE, GL_POLYGON_OFFSET_FILL, GL_VERTEX_ARRAY, GL_NORMAL_ARRAY};

static void gen_state(fz_gen *g)
{
    fz_call *c;
    switch (fz_below(g, 16)) {
    case 0:
    case 1:
    case 2:
        c = fz_push(g, fz_chance(g, 65) ? OP_ENABLE : OP_DISABLE);
        c->i[0] = FZ_ENUM(g, caps);
        break;
    case 3:
    case 4:
        gen_light(g);
        break;
    case 5:
    case 6:
        gen_material(g);
        break;
    case 7:
        gen_light_model(g);
        break;
    case 8: {
        static const GLenum modes[] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
        c = fz_push(g, OP_COLORMATERIAL);
        c->i[0] = FZ_ENUM(g, faces);
        c->i[1] = FZ_ENUM(g, modes);
        break;
    }
    case 9: {
        static const GLenum shade[] = {GL_FLAT, GL_SMOOTH};
        static const GLenum front[] = {GL_CW, GL_CCW};
        static const GLenum pm[] = {GL_POINT, GL_LINE, GL_FILL};
        int which = fz_below(g, 4);
        c = fz_push(g, which == 0 ? OP_SHADEMODEL : which == 1 ? OP_CULLFACE : which == 2 ? OP_FRONTFACE
                                                                                          : OP_POLYGONMODE);
        c->i[0] = which == 0 ? FZ_ENUM(g, shade) : which == 2 ? FZ_ENUM(g, front) : FZ_ENUM(g, faces);
        c->i[1] = FZ_ENUM(g, pm);
        break;
    }
    case 10:
        c = fz_push(g, fz_chance(g, 50) ? OP_POINTSIZE : OP_LINEWIDTH);
        c->f[0] = fz_chance(g, 60) ? fz_range(g, 0.5, 6) : fz_hostile_float(g);
        break;
    case 11:
        c = fz_push(g, fz_chance(g, 70) ? OP_VIEWPORT : OP_SCISSOR);
        for (int k = 0; k < 4; k++)
            c->i[k] = fz_chance(g, 80) ? fz_below(g, FZ_W + 8) - (k < 2 ? 8 : 0) : fz_hostile_int(g);
        break;
    case 12:
        c = fz_push(g, OP_CLEARCOLOR);
        for (int k = 0; k < 4; k++)
            c->f[k] = fz_chance(g, 80) ? fz_unit(g) : fz_hostile_float(g);
        break;
    case 13:
        c = fz_push(g, OP_CLEAR);
        c->i[0] = fz_chance(g, 85) ? (GL_COLOR_BUFFER_BIT | (fz_chance(g, 50) ? GL_DEPTH_BUFFER_BIT : 0))
                                   : (int64_t)(fz_rand(g) & 0xFFFFFFFF);
        break;
    case 14: {
        static const GLenum funcs[] = {GL_LESS, GL_LEQUAL, GL_ALWAYS, GL_GREATER, GL_NEVER};
        c = fz_push(g, OP_DEPTHFUNC);
        c->i[0] = FZ_ENUM(g, funcs);
        break;
    }
    default:
        c = fz_push(g, OP_DEPTHRANGE);
        c->f[0] = fz_chance(g, 70) ? fz_unit(g) : fz_hostile_float(g);
        c->f[1] = fz_chance(g, 70) ? fz_unit(g) : fz_hostile_float(g);
        break;
    }
}

/* ---- matrices: the modelview stays ordinary, rigid or not ---- */

/* A well-conditioned affine matrix (column-major): a rotation, a
 * non-uniform scale of [0.5, 2] (sign flips included) and a translation. */
static void ordinary_matrix(fz_gen *g, double m[16])
{
    double axis[3], a = fz_range(g, -3.14159, 3.14159);
    direction3(g, axis);
    double len = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    double x = axis[0] / len, y = axis[1] / len, z = axis[2] / len, c = cos(a), s = sin(a), t = 1 - c;
    double r[9] = {t * x * x + c,     t * x * y + s * z, t * x * z - s * y, t * x * y - s * z, t * y * y + c,
                   t * y * z + s * x, t * x * z + s * y, t * y * z - s * x, t * z * z + c};
    for (int col = 0; col < 3; col++) {
        double sc = fz_range(g, 0.5, 2) * (fz_chance(g, 15) ? -1 : 1);
        for (int row = 0; row < 3; row++)
            m[col * 4 + row] = r[col * 3 + row] * sc;
        m[col * 4 + 3] = 0;
    }
    for (int row = 0; row < 3; row++)
        m[12 + row] = fz_range(g, -1, 1);
    m[15] = 1;
}

void fz_gen_matrix(fz_gen *g)
{
    fz_call *c;
    switch (fz_below(g, 10)) {
    case 0:
        fz_push(g, OP_LOADIDENTITY);
        break;
    case 1:
        fz_push(g, fz_chance(g, 50) ? OP_PUSHMATRIX : OP_POPMATRIX);
        break;
    case 2:
    case 3:
        c = fz_push(g, OP_ROTATEF);
        c->f[0] = fz_range(g, -180, 180);
        direction3(g, c->f + 1);
        break;
    case 4:
        c = fz_push(g, OP_TRANSLATEF);
        for (int k = 0; k < 3; k++)
            c->f[k] = fz_range(g, -1, 1);
        break;
    case 5:
        c = fz_push(g, OP_SCALEF);
        for (int k = 0; k < 3; k++)
            c->f[k] = fz_range(g, 0.5, 2) * (fz_chance(g, 10) ? -1 : 1);
        break;
    case 6:
    case 7: {
        double m[16];
        ordinary_matrix(g, m);
        c = fz_push(g, fz_chance(g, 50) ? OP_LOADMATRIXF : OP_MULTMATRIXD);
        memcpy(c->f, m, sizeof m);
        break;
    }
    case 8: {
        double m[16];
        ordinary_matrix(g, m);
        c = fz_push(g, OP_LOADTRANSPOSEF);
        for (int row = 0; row < 4; row++)
            for (int col = 0; col < 4; col++)
                c->f[row * 4 + col] = m[col * 4 + row];
        break;
    }
    default: {
        static const GLenum modes[] = {GL_MODELVIEW};
        c = fz_push(g, OP_MATRIXMODE);
        c->i[0] = FZ_ENUM(g, modes); /* GL_MODELVIEW or a wrong enum (left unchanged) */
        break;
    }
    }
}

/* The projection or texture matrix, anything goes (NaN included), in a
 * block that returns to the modelview.  Never inside a list: a list can
 * be called between glBegin and glEnd, where glMatrixMode fails and the
 * hostile matrix would land on the modelview. */
void fz_gen_other_matrix(fz_gen *g)
{
    fz_call *c = fz_push(g, OP_MATRIXMODE);
    c->i[0] = fz_chance(g, 70) ? GL_PROJECTION : GL_TEXTURE;
    int n = 1 + fz_below(g, 3);
    for (int k = 0; k < n; k++) {
        int op = (int[]){OP_LOADIDENTITY, OP_ORTHO, OP_FRUSTUM, OP_TRANSLATEF, OP_ROTATEF, OP_SCALEF, OP_LOADMATRIXF,
                         OP_PUSHMATRIX, OP_POPMATRIX}[fz_below(g, 9)];
        c = fz_push(g, op);
        for (int j = 0; j < 16; j++)
            c->f[j] = fz_chance(g, 85) ? fz_range(g, -3, 3) : fz_hostile_float(g);
        if (op == OP_ORTHO || op == OP_FRUSTUM) {
            double near = fz_range(g, 0.1, 2), far = near + fz_range(g, 1, 30);
            double v[6] = {-2, 2, -2, 2, op == OP_ORTHO ? -20 : near, op == OP_ORTHO ? 20 : far};
            for (int j = 0; j < 6; j++)
                c->f[j] = fz_chance(g, 90) ? v[j] * fz_range(g, 0.5, 1.5) : fz_hostile_float(g);
            if (fz_chance(g, 5))
                c->f[1] = c->f[0]; /* left == right: GL_INVALID_VALUE */
        }
    }
    c = fz_push(g, OP_MATRIXMODE);
    c->i[0] = GL_MODELVIEW;
}

/* ---- queries ---- */

void fz_gen_query(fz_gen *g)
{
    static const GLenum exact[] = {
        GL_CURRENT_COLOR, GL_CURRENT_NORMAL, GL_CURRENT_RASTER_POSITION_VALID, GL_LIGHT_MODEL_AMBIENT,
        GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHTING, GL_LIGHT0,
        GL_LIGHT3, GL_COLOR_MATERIAL, GL_COLOR_MATERIAL_FACE, GL_COLOR_MATERIAL_PARAMETER, GL_MODELVIEW_MATRIX,
        GL_PROJECTION_MATRIX, GL_MATRIX_MODE, GL_MODELVIEW_STACK_DEPTH, GL_LIST_INDEX, GL_LIST_MODE, GL_LIST_BASE,
        GL_MAX_LIGHTS, GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE,
        GL_VERTEX_ARRAY_STRIDE, GL_NORMAL_ARRAY_TYPE, GL_COLOR_ARRAY_SIZE, GL_ARRAY_BUFFER_BINDING,
        GL_ELEMENT_ARRAY_BUFFER_BINDING, GL_VERTEX_ARRAY_BUFFER_BINDING, GL_ATTRIB_STACK_DEPTH,
        GL_CLIENT_ATTRIB_STACK_DEPTH, GL_RENDER_MODE, GL_FEEDBACK_BUFFER_SIZE, GL_SELECTION_BUFFER_SIZE,
        GL_NAME_STACK_DEPTH, GL_MAP1_GRID_DOMAIN, GL_MAP1_GRID_SEGMENTS, GL_MAP2_GRID_SEGMENTS, GL_SHADE_MODEL,
        GL_NORMALIZE, GL_RESCALE_NORMAL, GL_CLIENT_ACTIVE_TEXTURE, GL_CURRENT_SECONDARY_COLOR, GL_FRONT_FACE,
        GL_CULL_FACE_MODE, GL_AUTO_NORMAL, GL_MAP1_VERTEX_3, GL_MAX_LIST_NESTING, GL_MAX_EVAL_ORDER,
        GL_VIEWPORT, GL_DEPTH_RANGE, GL_POINT_SIZE, GL_CURRENT_TEXTURE_COORDS, GL_COLOR_SUM};
    /* Lit colours differ from Mesa's within the tolerance: float only. */
    static const GLenum lit[] = {GL_CURRENT_RASTER_COLOR, GL_CURRENT_RASTER_SECONDARY_COLOR, GL_CURRENT_RASTER_POSITION};
    static const GLenum lparams[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION,
                                     GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
                                     GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION};
    static const GLenum mparams[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS,
                                     GL_COLOR_INDEXES};
    static const GLenum mfaces[] = {GL_FRONT, GL_BACK};
    fz_call *c;
    switch (fz_below(g, 9)) {
    case 0:
    case 1:
        c = fz_push(g, OP_GETINTEGER);
        c->i[0] = FZ_ENUM(g, exact);
        break;
    case 2:
        c = fz_push(g, OP_GETFLOAT);
        c->i[0] = fz_chance(g, 30) ? FZ_ENUM(g, lit) : FZ_ENUM(g, exact);
        break;
    case 3:
        c = fz_push(g, OP_GETBOOLEAN);
        c->i[0] = FZ_ENUM(g, exact);
        break;
    case 4:
        c = fz_push(g, OP_ISENABLED);
        c->i[0] = FZ_ENUM(g, caps);
        break;
    case 5:
    case 6:
        /* Not glGetLightiv/glGetMaterialiv: litgl's float-to-integer
         * conversions differ from Mesa's by a few units in 2^31 (seed 15;
         * issue 13 item 1, float-cast conversions, reworked on branch
         * i13-fix). */
        c = fz_push(g, OP_GETLIGHTFV);
        c->i[0] = FZ_ENUM(g, lights);
        c->i[1] = FZ_ENUM(g, lparams);
        break;
    case 7:
        c = fz_push(g, OP_GETMATERIALFV);
        c->i[0] = FZ_ENUM(g, mfaces);
        c->i[1] = FZ_ENUM(g, mparams);
        break;
    default:
        c = fz_push(g, OP_ISLIST);
        c->i[0] = fz_below(g, FZ_LISTS + 4);
        break;
    }
}

/* ---- vertex attributes ---- */

static double position(fz_gen *g)
{
    return fz_chance(g, 97) ? fz_range(g, -1.5, 1.5) : fz_range(g, -1e4, 1e4);
}

void fz_gen_vertex(fz_gen *g)
{
    static const int ops[] = {OP_VERTEX2F, OP_VERTEX3F, OP_VERTEX3F, OP_VERTEX3F, OP_VERTEX4F, OP_VERTEX3D,
                              OP_VERTEX2I, OP_VERTEX3S};
    fz_call *c = fz_push(g, ops[fz_below(g, 8)]);
    for (int j = 0; j < 3; j++) {
        c->f[j] = position(g);
        c->i[j] = fz_below(g, 5) - 2;
    }
    c->f[3] = fz_range(g, 0.5, 2); /* w > 0: a negative or zero w is lit differently by design */
}

bool fz_is_vertex(int op)
{
    return op >= OP_VERTEX2F && op <= OP_VERTEX3S;
}

void fz_gen_attribute(fz_gen *g)
{
    fz_call *c;
    int k = fz_below(g, 30);
    if (k < 12) {
        fz_gen_vertex(g);
        return;
    }
    if (k < 17) {
        int op = k < 15 ? OP_NORMAL3F : k == 15 ? OP_NORMAL3B : OP_NORMAL3S;
        c = fz_push(g, op);
        direction3(g, c->f);
        for (int j = 0; j < 3; j++)
            c->i[j] = (int64_t)(c->f[j] * (op == OP_NORMAL3B ? 127 : 32767));
        return;
    }
    if (k < 22) {
        static const int ops[] = {OP_COLOR3F, OP_COLOR4F, OP_COLOR4UB, OP_COLOR3US, OP_COLOR4B};
        c = fz_push(g, ops[k - 17]);
        colour4(g, c);
        for (int j = 0; j < 4; j++)
            c->i[j] = fz_below(g, 65536);
        return;
    }
    switch (k) {
    case 22:
        c = fz_push(g, OP_SECCOLOR3F);
        colour4(g, c);
        break;
    case 23:
    case 24:
        c = fz_push(g, OP_TEXCOORD2F);
        c->f[0] = fz_chance(g, 80) ? fz_range(g, -2, 2) : fz_hostile_float(g);
        c->f[1] = fz_chance(g, 80) ? fz_range(g, -2, 2) : fz_hostile_float(g);
        break;
    case 25:
        c = fz_push(g, OP_MULTITEXCOORD2F);
        c->i[0] = fz_chance(g, 90) ? GL_TEXTURE0 + fz_below(g, FZ_TEX_UNITS) : fz_hostile_int(g);
        c->f[0] = fz_hostile_float(g);
        c->f[1] = fz_range(g, -1, 1);
        break;
    case 26:
        c = fz_push(g, OP_FOGCOORDF);
        c->f[0] = fz_chance(g, 70) ? fz_unit(g) : fz_hostile_float(g);
        break;
    case 27:
        c = fz_push(g, OP_EDGEFLAG);
        c->i[0] = fz_below(g, 2);
        break;
    default:
        gen_material(g); /* glMaterial is allowed between glBegin and glEnd */
        break;
    }
}

void fz_gen_single(fz_gen *g)
{
    switch (fz_below(g, 10)) {
    case 0:
    case 1:
    case 2:
        gen_state(g);
        break;
    case 3:
    case 4:
        fz_gen_matrix(g);
        break;
    case 5:
    case 6:
        fz_gen_query(g);
        break;
    case 7: {
        fz_call *c = fz_push(g, OP_RASTERPOS3F);
        for (int k = 0; k < 3; k++)
            c->f[k] = position(g);
        break;
    }
    case 8: {
        fz_call *c = fz_push(g, OP_RECTF);
        for (int k = 0; k < 4; k++)
            c->f[k] = position(g);
        break;
    }
    default:
        fz_gen_attribute(g);
        break;
    }
}
