/* glBegin/glEnd and the per-vertex attribute commands in their common forms.
 * Attributes update litgl's current values; outside a lit glBegin/glEnd
 * they are also forwarded, so the backend's current values stay the
 * program's. */
#include <string.h>

#include "api.h"
#include "forward.h"

/* glBegin(GL_PATCHES) is valid only with a tessellation program bound:
 * the backend judges, and keeps its error (after one already pending). */
static bool backend_begins_patches(lgl_context *c)
{
    GLenum pending = c->gl.GetError();
    c->gl.Begin(GL_PATCHES);
    GLenum e = c->gl.GetError();
    if (pending != GL_NO_ERROR || e != GL_NO_ERROR)
        lgl_state_error(&c->st, pending != GL_NO_ERROR ? pending : e);
    if (e != GL_NO_ERROR)
        return false;
    c->gl.End(); /* lgl_vertex_begin begins it again, lit or not */
    return true;
}

/* Bypassed, while the backend compiles a GL_COMPILE list: glBegin and
 * glEnd are the backend's alone, recorded into its list and judged by it;
 * nothing begins for litgl (Mesa executes nothing of them either). */
static bool backend_compiles_only(const lgl_context *c)
{
    return c->bypass && c->dl.backend_compile_only;
}

void lgl_h_glBegin(GLenum mode)
{
    lgl_context *c = lgl_cur();
    /* Blind to lent arrays (tools/gen_api.py): every way but a lit block
     * to the backend settles here or in lgl_vertex_begin. */
    if (backend_compiles_only(c)) {
        lgl_arrays_settle(c);
        c->gl.Begin(mode);
        return;
    }
    if (!lgl_api_outside_begin(c))
        return;
    if (!lgl_valid_mode(mode)) {
        lgl_arrays_settle(c);
        if (lgl_api_settle(c, GL_INVALID_ENUM))
            c->gl.Begin(mode);
        return;
    }
    if (mode == GL_PATCHES)
        lgl_arrays_settle(c);
    if (mode == GL_PATCHES && !c->bypass && !backend_begins_patches(c))
        return;
    lgl_sizes_begin(&c->st.sizes);
    lgl_vertex_begin(c, mode);
}

void lgl_h_glEnd(void)
{
    lgl_context *c = lgl_cur();
    if (!c->st.in_begin)
        lgl_arrays_settle(c); /* blind to lent arrays (tools/gen_api.py) */
    if (backend_compiles_only(c) && !c->st.in_begin) {
        c->gl.End();
        return;
    }
    if (!c->st.in_begin) {
        if (lgl_api_settle(c, GL_INVALID_OPERATION))
            c->gl.End();
        return;
    }
    lgl_vertex_end(c);
}

/* ---- vertices ---- */

static void vertex(float x, float y, float z, float w)
{
    lgl_context *c = lgl_cur();
    if (c->dl.compiling || c->dl.depth > 0 || c->bypass)
        lgl_sizes_flush(&c->st.sizes);
    else
        lgl_sizes_vertex(&c->st.sizes, c->st.in_begin);
    lgl_vertex_vertex(c, x, y, z, w);
}

#define LGL_VERTEX_FORMS(sfx, T)                                                                          \
    void lgl_h_glVertex2##sfx(T x, T y) { vertex((float)x, (float)y, 0.0f, 1.0f); }             \
    void lgl_h_glVertex3##sfx(T x, T y, T z) { vertex((float)x, (float)y, (float)z, 1.0f); }    \
    void lgl_h_glVertex4##sfx(T x, T y, T z, T w) { vertex((float)x, (float)y, (float)z, (float)w); } \
    void lgl_h_glVertex2##sfx##v(const T *v) { vertex((float)v[0], (float)v[1], 0.0f, 1.0f); }  \
    void lgl_h_glVertex3##sfx##v(const T *v) { vertex((float)v[0], (float)v[1], (float)v[2], 1.0f); } \
    void lgl_h_glVertex4##sfx##v(const T *v)                                                     \
    {                                                                                                     \
        vertex((float)v[0], (float)v[1], (float)v[2], (float)v[3]);                                       \
    }

LGL_VERTEX_FORMS(s, GLshort)
LGL_VERTEX_FORMS(i, GLint)
LGL_VERTEX_FORMS(f, GLfloat)
LGL_VERTEX_FORMS(d, GLdouble)

/* ---- Mesa's attribute sizes (src/state/attr_sizes.h) ---- */

/* cur becomes the current value after an attribute call of n values v:
 * Mesa's, by its vertex's sizes, for the program's own calls; GL's while
 * a list is compiled or replayed (Mesa's lists keep their own vertices),
 * which resets the model. */
static void current_attr(lgl_context *c, unsigned a, int n, const float v[4], float cur[4])
{
    if (c->dl.compiling || c->dl.depth > 0 || c->bypass) {
        lgl_sizes_flush(&c->st.sizes);
        memcpy(cur, v, 4 * sizeof(float));
        return;
    }
    lgl_sizes_attr(&c->st.sizes, c->st.in_begin, a, n, v, cur);
}

static void touch_attr(lgl_context *c, unsigned a, int n)
{
    if (c->dl.compiling || c->dl.depth > 0 || c->bypass)
        lgl_sizes_flush(&c->st.sizes);
    else
        lgl_sizes_touch(&c->st.sizes, c->st.in_begin, a, n);
}

/* ---- colours ---- */

/* n: the components Mesa's vertex takes from the call, 3 for glColor3f
 * and glColor3fv (its other glColor3 are its glColor4f with alpha 1), 4
 * for the rest.  The backend gets the same form: Mesa's current colour
 * depends on it (tests/fuzz/test_attrib_forms.c), and an evaluator map
 * that grows the colour inside glBegin leaves the new components stale
 * (read_back_evaluated in src/vertex/immediate.c; seed 600025). */
static void color(float r, float g, float b, float a, int n)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    current_attr(c, LGL_SZ_COLOR, n, (const float[4]){r, g, b, a}, s->color);
    if (s->in_begin && c->imm.buffering)
        return;
    lgl_current_forwarded(c);
    if (n == 3)
        c->gl.Color3f(r, g, b);
    else
        c->gl.Color4f(r, g, b, a);
    if (s->color_material) {
        lgl_state_apply_color_material(s, s->color);
        if (!c->bypass)
            c->gl.Materialfv(s->cm_face, s->cm_mode, s->color);
    }
}

#define LGL_COLOR_FORMS(sfx, T, CONV, N3)                                                                 \
    void lgl_h_glColor3##sfx(T r, T g, T b) { color(CONV(r), CONV(g), CONV(b), 1.0f, N3); }    \
    void lgl_h_glColor4##sfx(T r, T g, T b, T a) { color(CONV(r), CONV(g), CONV(b), CONV(a), 4); } \
    void lgl_h_glColor3##sfx##v(const T *v) { color(CONV(v[0]), CONV(v[1]), CONV(v[2]), 1.0f, N3); } \
    void lgl_h_glColor4##sfx##v(const T *v)                                                      \
    {                                                                                                     \
        color(CONV(v[0]), CONV(v[1]), CONV(v[2]), CONV(v[3]), 4);                                         \
    }

#define LGL_AS_FLOAT(x) ((float)(x))
LGL_COLOR_FORMS(b, GLbyte, LGL_BYTE_TO_FLOAT, 4)
LGL_COLOR_FORMS(ub, GLubyte, LGL_UBYTE_TO_FLOAT, 4)
LGL_COLOR_FORMS(s, GLshort, LGL_SHORT_TO_FLOAT, 4)
LGL_COLOR_FORMS(us, GLushort, LGL_USHORT_TO_FLOAT, 4)
LGL_COLOR_FORMS(i, GLint, LGL_INT_TO_FLOAT, 4)
LGL_COLOR_FORMS(ui, GLuint, LGL_UINT_TO_FLOAT, 4)
LGL_COLOR_FORMS(f, GLfloat, LGL_AS_FLOAT, 3)
LGL_COLOR_FORMS(d, GLdouble, LGL_AS_FLOAT, 4)

/* ---- normals ---- */

static void normal(float x, float y, float z)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    touch_attr(c, LGL_SZ_NORMAL, 3);
    s->normal[0] = x;
    s->normal[1] = y;
    s->normal[2] = z;
    if (!(s->in_begin && c->imm.buffering)) {
        lgl_current_forwarded(c);
        c->gl.Normal3f(x, y, z);
    }
}

#define LGL_NORMAL_FORMS(sfx, T, CONV)                                                                    \
    void lgl_h_glNormal3##sfx(T x, T y, T z) { normal(CONV(x), CONV(y), CONV(z)); }             \
    void lgl_h_glNormal3##sfx##v(const T *v) { normal(CONV(v[0]), CONV(v[1]), CONV(v[2])); }

LGL_NORMAL_FORMS(b, GLbyte, LGL_BYTE_TO_FLOAT)
LGL_NORMAL_FORMS(s, GLshort, LGL_SHORT_TO_FLOAT)
LGL_NORMAL_FORMS(i, GLint, LGL_INT_TO_FLOAT)
LGL_NORMAL_FORMS(f, GLfloat, LGL_AS_FLOAT)
LGL_NORMAL_FORMS(d, GLdouble, LGL_AS_FLOAT)

/* ---- texture coordinates (unit 0) ---- */

/* The backend's texture coordinates in the call's form: Mesa's current
 * coordinates depend on the number of components given (as the colour's). */
static void forward_texcoord(lgl_context *c, GLenum target, const float *v, int n)
{
    if (target == 0) { /* unit 0 by glTexCoord */
        if (n == 1)
            c->gl.TexCoord1f(v[0]);
        else if (n == 2)
            c->gl.TexCoord2f(v[0], v[1]);
        else if (n == 3)
            c->gl.TexCoord3f(v[0], v[1], v[2]);
        else
            c->gl.TexCoord4f(v[0], v[1], v[2], v[3]);
    } else if (n == 1) {
        LGL_FORWARD(c, MultiTexCoord1f, target, v[0]);
    } else if (n == 2) {
        LGL_FORWARD(c, MultiTexCoord2f, target, v[0], v[1]);
    } else if (n == 3) {
        LGL_FORWARD(c, MultiTexCoord3f, target, v[0], v[1], v[2]);
    } else {
        LGL_FORWARD(c, MultiTexCoord4f, target, v[0], v[1], v[2], v[3]);
    }
}

static void texcoord(float s_, float t, float r, float q, int n)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    float *tc = s->texcoord[0];
    current_attr(c, LGL_SZ_TEX0, n, (const float[4]){s_, t, r, q}, tc);
    if (!(s->in_begin && c->imm.buffering)) {
        lgl_current_forwarded(c);
        forward_texcoord(c, 0, tc, n);
    }
}

#define LGL_TEXCOORD_FORMS(sfx, T)                                                                        \
    void lgl_h_glTexCoord1##sfx(T s) { texcoord((float)s, 0.0f, 0.0f, 1.0f, 1); }               \
    void lgl_h_glTexCoord2##sfx(T s, T t) { texcoord((float)s, (float)t, 0.0f, 1.0f, 2); }      \
    void lgl_h_glTexCoord3##sfx(T s, T t, T r) { texcoord((float)s, (float)t, (float)r, 1.0f, 3); } \
    void lgl_h_glTexCoord4##sfx(T s, T t, T r, T q)                                              \
    {                                                                                                     \
        texcoord((float)s, (float)t, (float)r, (float)q, 4);                                              \
    }                                                                                                     \
    void lgl_h_glTexCoord1##sfx##v(const T *v) { texcoord((float)v[0], 0.0f, 0.0f, 1.0f, 1); }  \
    void lgl_h_glTexCoord2##sfx##v(const T *v) { texcoord((float)v[0], (float)v[1], 0.0f, 1.0f, 2); } \
    void lgl_h_glTexCoord3##sfx##v(const T *v)                                                   \
    {                                                                                                     \
        texcoord((float)v[0], (float)v[1], (float)v[2], 1.0f, 3);                                         \
    }                                                                                                     \
    void lgl_h_glTexCoord4##sfx##v(const T *v)                                                   \
    {                                                                                                     \
        texcoord((float)v[0], (float)v[1], (float)v[2], (float)v[3], 4);                                  \
    }

LGL_TEXCOORD_FORMS(s, GLshort)
LGL_TEXCOORD_FORMS(i, GLint)
LGL_TEXCOORD_FORMS(f, GLfloat)
LGL_TEXCOORD_FORMS(d, GLdouble)

/* ---- texture coordinates of any unit ---- */

/* Mesa takes the unit from the low three bits of target, unchecked, and
 * so does litgl. */
static void multitexcoord(GLenum target, float s_, float t, float r, float q, int n)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    int unit = (int)(target & 7u);
    float v[4] = {s_, t, r, q};
    lgl_current_forwarded(c); /* unit 0's, unless it buffers below */
    if (unit >= s->limits.max_texture_coords) {
        forward_texcoord(c, target, v, n);
        return;
    }
    float now[4];
    memcpy(now, s->texcoord[unit], sizeof now);
    current_attr(c, LGL_SZ_TEX0 + (unsigned)unit, n, v, now);
    if (s->in_begin && c->imm.buffering) {
        lgl_vertex_texcoord(c, unit, now);
        return;
    }
    memcpy(s->texcoord[unit], now, sizeof now);
    forward_texcoord(c, target, v, n);
}

#define LGL_MULTITEXCOORD_FORMS(sfx, T)                                                                   \
    void lgl_h_glMultiTexCoord1##sfx(GLenum u, T s) { multitexcoord(u, (float)s, 0.0f, 0.0f, 1.0f, 1); }     \
    void lgl_h_glMultiTexCoord2##sfx(GLenum u, T s, T t) { multitexcoord(u, (float)s, (float)t, 0.0f, 1.0f, 2); } \
    void lgl_h_glMultiTexCoord3##sfx(GLenum u, T s, T t, T r)                                             \
    {                                                                                                     \
        multitexcoord(u, (float)s, (float)t, (float)r, 1.0f, 3);                                             \
    }                                                                                                     \
    void lgl_h_glMultiTexCoord4##sfx(GLenum u, T s, T t, T r, T q)                                        \
    {                                                                                                     \
        multitexcoord(u, (float)s, (float)t, (float)r, (float)q, 4);                                         \
    }                                                                                                     \
    void lgl_h_glMultiTexCoord1##sfx##v(GLenum u, const T *v) { multitexcoord(u, (float)v[0], 0.0f, 0.0f, 1.0f, 1); } \
    void lgl_h_glMultiTexCoord2##sfx##v(GLenum u, const T *v)                                             \
    {                                                                                                     \
        multitexcoord(u, (float)v[0], (float)v[1], 0.0f, 1.0f, 2);                                           \
    }                                                                                                     \
    void lgl_h_glMultiTexCoord3##sfx##v(GLenum u, const T *v)                                             \
    {                                                                                                     \
        multitexcoord(u, (float)v[0], (float)v[1], (float)v[2], 1.0f, 3);                                    \
    }                                                                                                     \
    void lgl_h_glMultiTexCoord4##sfx##v(GLenum u, const T *v)                                             \
    {                                                                                                     \
        multitexcoord(u, (float)v[0], (float)v[1], (float)v[2], (float)v[3], 4);                             \
    }

LGL_MULTITEXCOORD_FORMS(s, GLshort)
LGL_MULTITEXCOORD_FORMS(i, GLint)
LGL_MULTITEXCOORD_FORMS(f, GLfloat)
LGL_MULTITEXCOORD_FORMS(d, GLdouble)

/* ---- secondary colour, fog coordinate, edge flag ---- */

static void secondary(float r, float g, float b)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    float v[3] = {r, g, b};
    touch_attr(c, LGL_SZ_OTHER, 3);
    if (s->in_begin && c->imm.buffering) {
        lgl_vertex_secondary_color(c, v);
        return;
    }
    memcpy(s->secondary, v, sizeof v);
    s->secondary[3] = 1.0f;
    LGL_FORWARD(c, SecondaryColor3f, r, g, b);
}

#define LGL_SECONDARY_FORMS(sfx, T, CONV)                                                                 \
    void lgl_h_glSecondaryColor3##sfx(T r, T g, T b) { secondary(CONV(r), CONV(g), CONV(b)); }            \
    void lgl_h_glSecondaryColor3##sfx##v(const T *v) { secondary(CONV(v[0]), CONV(v[1]), CONV(v[2])); }

LGL_SECONDARY_FORMS(b, GLbyte, LGL_BYTE_TO_FLOAT)
LGL_SECONDARY_FORMS(ub, GLubyte, LGL_UBYTE_TO_FLOAT)
LGL_SECONDARY_FORMS(s, GLshort, LGL_SHORT_TO_FLOAT)
LGL_SECONDARY_FORMS(us, GLushort, LGL_USHORT_TO_FLOAT)
LGL_SECONDARY_FORMS(i, GLint, LGL_INT_TO_FLOAT)
LGL_SECONDARY_FORMS(ui, GLuint, LGL_UINT_TO_FLOAT)
LGL_SECONDARY_FORMS(f, GLfloat, LGL_AS_FLOAT)
LGL_SECONDARY_FORMS(d, GLdouble, LGL_AS_FLOAT)

static void fog_coord(float f)
{
    lgl_context *c = lgl_cur();
    if (!c->gl.FogCoordf)
        return; /* a GL 1.3 backend: no fog coordinates */
    touch_attr(c, LGL_SZ_OTHER + 1, 1);
    if (c->st.in_begin && c->imm.buffering)
        lgl_vertex_fog_coord(c, f);
    else
        c->gl.FogCoordf(f);
}

void lgl_h_glFogCoordf(GLfloat coord) { fog_coord(coord); }
void lgl_h_glFogCoordfv(const GLfloat *coord) { fog_coord(coord[0]); }
void lgl_h_glFogCoordd(GLdouble coord) { fog_coord((float)coord); }
void lgl_h_glFogCoorddv(const GLdouble *coord) { fog_coord((float)coord[0]); }

static void edge_flag(GLboolean flag)
{
    lgl_context *c = lgl_cur();
    touch_attr(c, LGL_SZ_OTHER + 2, 1);
    if (c->st.in_begin && c->imm.buffering)
        lgl_vertex_edge_flag(c, flag);
    else
        c->gl.EdgeFlag(flag);
}

void lgl_h_glEdgeFlag(GLboolean flag) { edge_flag(flag); }
void lgl_h_glEdgeFlagv(const GLboolean *flag) { edge_flag(flag[0]); }
