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

static void vertex(float x, float y, float z, float w) { lgl_vertex_vertex(lgl_cur(), x, y, z, w); }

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

/* ---- colours ---- */

/* The backend gets an attribute in the program's own size: Mesa's vertex
 * layout keeps each attribute's size, and an evaluator map that grows one
 * inside glBegin leaves the new components stale (read_back_evaluated in
 * src/vertex/immediate.c; seed 600025), which the four-component forms
 * hid. */
static void forward_color(lgl_context *c, int n, float r, float g, float b, float a)
{
    if (n == 3)
        c->gl.Color3f(r, g, b);
    else
        c->gl.Color4f(r, g, b, a);
}

static void color_sized(int n, float r, float g, float b, float a)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    s->color[0] = r;
    s->color[1] = g;
    s->color[2] = b;
    s->color[3] = a;
    if (s->in_begin && c->imm.buffering)
        return;
    lgl_current_forwarded(c);
    forward_color(c, n, r, g, b, a);
    if (s->color_material) {
        lgl_state_apply_color_material(s, s->color);
        if (!c->bypass)
            c->gl.Materialfv(s->cm_face, s->cm_mode, s->color);
    }
}

static void color3(float r, float g, float b) { color_sized(3, r, g, b, 1.0f); }
static void color(float r, float g, float b, float a) { color_sized(4, r, g, b, a); }

#define LGL_COLOR_FORMS(sfx, T, CONV)                                                                     \
    void lgl_h_glColor3##sfx(T r, T g, T b) { color3(CONV(r), CONV(g), CONV(b)); }             \
    void lgl_h_glColor4##sfx(T r, T g, T b, T a) { color(CONV(r), CONV(g), CONV(b), CONV(a)); } \
    void lgl_h_glColor3##sfx##v(const T *v) { color3(CONV(v[0]), CONV(v[1]), CONV(v[2])); }    \
    void lgl_h_glColor4##sfx##v(const T *v)                                                      \
    {                                                                                                     \
        color(CONV(v[0]), CONV(v[1]), CONV(v[2]), CONV(v[3]));                                            \
    }

#define LGL_AS_FLOAT(x) ((float)(x))
LGL_COLOR_FORMS(b, GLbyte, LGL_BYTE_TO_FLOAT)
LGL_COLOR_FORMS(ub, GLubyte, LGL_UBYTE_TO_FLOAT)
LGL_COLOR_FORMS(s, GLshort, LGL_SHORT_TO_FLOAT)
LGL_COLOR_FORMS(us, GLushort, LGL_USHORT_TO_FLOAT)
LGL_COLOR_FORMS(i, GLint, LGL_INT_TO_FLOAT)
LGL_COLOR_FORMS(ui, GLuint, LGL_UINT_TO_FLOAT)
LGL_COLOR_FORMS(f, GLfloat, LGL_AS_FLOAT)
LGL_COLOR_FORMS(d, GLdouble, LGL_AS_FLOAT)

/* ---- normals ---- */

static void normal(float x, float y, float z)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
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

static void texcoord(float s_, float t, float r, float q)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    float *tc = s->texcoord[0];
    tc[0] = s_;
    tc[1] = t;
    tc[2] = r;
    tc[3] = q;
    if (!(s->in_begin && c->imm.buffering)) {
        lgl_current_forwarded(c);
        c->gl.TexCoord4f(s_, t, r, q);
    }
}

#define LGL_TEXCOORD_FORMS(sfx, T)                                                                        \
    void lgl_h_glTexCoord1##sfx(T s) { texcoord((float)s, 0.0f, 0.0f, 1.0f); }                  \
    void lgl_h_glTexCoord2##sfx(T s, T t) { texcoord((float)s, (float)t, 0.0f, 1.0f); }         \
    void lgl_h_glTexCoord3##sfx(T s, T t, T r) { texcoord((float)s, (float)t, (float)r, 1.0f); } \
    void lgl_h_glTexCoord4##sfx(T s, T t, T r, T q)                                              \
    {                                                                                                     \
        texcoord((float)s, (float)t, (float)r, (float)q);                                                 \
    }                                                                                                     \
    void lgl_h_glTexCoord1##sfx##v(const T *v) { texcoord((float)v[0], 0.0f, 0.0f, 1.0f); }     \
    void lgl_h_glTexCoord2##sfx##v(const T *v) { texcoord((float)v[0], (float)v[1], 0.0f, 1.0f); } \
    void lgl_h_glTexCoord3##sfx##v(const T *v)                                                   \
    {                                                                                                     \
        texcoord((float)v[0], (float)v[1], (float)v[2], 1.0f);                                            \
    }                                                                                                     \
    void lgl_h_glTexCoord4##sfx##v(const T *v)                                                   \
    {                                                                                                     \
        texcoord((float)v[0], (float)v[1], (float)v[2], (float)v[3]);                                     \
    }

LGL_TEXCOORD_FORMS(s, GLshort)
LGL_TEXCOORD_FORMS(i, GLint)
LGL_TEXCOORD_FORMS(f, GLfloat)
LGL_TEXCOORD_FORMS(d, GLdouble)

/* ---- texture coordinates of any unit ---- */

/* Mesa takes the unit from the low three bits of target, unchecked, and
 * so does litgl. */
static void multitexcoord(GLenum target, float s_, float t, float r, float q)
{
    lgl_context *c = lgl_cur();
    lgl_state *s = &c->st;
    int unit = (int)(target & 7u);
    float v[4] = {s_, t, r, q};
    lgl_current_forwarded(c); /* unit 0's, unless it buffers below */
    if (unit >= s->limits.max_texture_coords) {
        LGL_FORWARD(c, MultiTexCoord4f, target, s_, t, r, q);
        return;
    }
    if (s->in_begin && c->imm.buffering) {
        lgl_vertex_texcoord(c, unit, v);
        return;
    }
    memcpy(s->texcoord[unit], v, sizeof v);
    LGL_FORWARD(c, MultiTexCoord4f, target, s_, t, r, q);
}

#define LGL_MULTITEXCOORD_FORMS(sfx, T)                                                                   \
    void lgl_h_glMultiTexCoord1##sfx(GLenum u, T s) { multitexcoord(u, (float)s, 0.0f, 0.0f, 1.0f); }     \
    void lgl_h_glMultiTexCoord2##sfx(GLenum u, T s, T t) { multitexcoord(u, (float)s, (float)t, 0.0f, 1.0f); } \
    void lgl_h_glMultiTexCoord3##sfx(GLenum u, T s, T t, T r)                                             \
    {                                                                                                     \
        multitexcoord(u, (float)s, (float)t, (float)r, 1.0f);                                             \
    }                                                                                                     \
    void lgl_h_glMultiTexCoord4##sfx(GLenum u, T s, T t, T r, T q)                                        \
    {                                                                                                     \
        multitexcoord(u, (float)s, (float)t, (float)r, (float)q);                                         \
    }                                                                                                     \
    void lgl_h_glMultiTexCoord1##sfx##v(GLenum u, const T *v) { multitexcoord(u, (float)v[0], 0.0f, 0.0f, 1.0f); } \
    void lgl_h_glMultiTexCoord2##sfx##v(GLenum u, const T *v)                                             \
    {                                                                                                     \
        multitexcoord(u, (float)v[0], (float)v[1], 0.0f, 1.0f);                                           \
    }                                                                                                     \
    void lgl_h_glMultiTexCoord3##sfx##v(GLenum u, const T *v)                                             \
    {                                                                                                     \
        multitexcoord(u, (float)v[0], (float)v[1], (float)v[2], 1.0f);                                    \
    }                                                                                                     \
    void lgl_h_glMultiTexCoord4##sfx##v(GLenum u, const T *v)                                             \
    {                                                                                                     \
        multitexcoord(u, (float)v[0], (float)v[1], (float)v[2], (float)v[3]);                             \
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
    if (c->st.in_begin && c->imm.buffering)
        lgl_vertex_edge_flag(c, flag);
    else
        c->gl.EdgeFlag(flag);
}

void lgl_h_glEdgeFlag(GLboolean flag) { edge_flag(flag); }
void lgl_h_glEdgeFlagv(const GLboolean *flag) { edge_flag(flag[0]); }
