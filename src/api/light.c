/* glLight*, glLightModel*, glMaterial*, glColorMaterial and their queries.
 * litgl keeps the state and also forwards every accepted call, so the
 * backend's own view (glGet, GLSL built-ins) stays the program's -- but
 * glMaterial only while the backend can read it (backend.h,
 * lgl_backend_material_forward); the queries are litgl's own. */
#include <math.h>

#include "api.h"
#include "backend.h"

static void to_doubles_f(int n, const GLfloat *p, double *v)
{
    for (int i = 0; i < 4; i++)
        v[i] = i < n ? p[i] : 0.0;
}

static bool is_light_color(GLenum pname)
{
    return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR || pname == GL_EMISSION ||
           pname == GL_AMBIENT_AND_DIFFUSE || pname == GL_LIGHT_MODEL_AMBIENT;
}

/* Integer forms: colours map to [-1,1]; everything else converts as is. */
static void to_doubles_i(GLenum pname, int n, const GLint *p, double *v)
{
    for (int i = 0; i < 4; i++)
        v[i] = i >= n ? 0.0 : is_light_color(pname) ? LGL_INT_TO_FLOAT(p[i]) : (double)p[i];
}

/* True when the call is valid (or bypassed) and is to be forwarded.
 *
 * The single-value forms (glLightf, glLighti, glLightModelf/i,
 * glMaterialf/i) take any parameter, as Mesa's do: a vector parameter is
 * set to (param, 0, 0, 0), the integer forms converted as their vector
 * forms convert (glMateriali not at all, as in Mesa). */
static bool light(lgl_context *c, GLenum l, GLenum pname, const double *v)
{
    if (!lgl_api_outside_begin(c))
        return false;
    return lgl_api_settle(c, lgl_state_light(&c->st, l, pname, v));
}

void lgl_h_glLightfv(GLenum l, GLenum pname, const GLfloat *params)
{
    lgl_context *c = lgl_cur();
    double v[4];
    to_doubles_f(params ? lgl_light_pname_size(pname) : 0, params, v);
    if (light(c, l, pname, v))
        c->gl.Lightfv(l, pname, params);
}

void lgl_h_glLightiv(GLenum l, GLenum pname, const GLint *params)
{
    lgl_context *c = lgl_cur();
    double v[4];
    to_doubles_i(pname, params ? lgl_light_pname_size(pname) : 0, params, v);
    if (light(c, l, pname, v))
        c->gl.Lightiv(l, pname, params);
}

void lgl_h_glLightf(GLenum l, GLenum pname, GLfloat param)
{
    lgl_context *c = lgl_cur();
    double v[4] = {param, 0, 0, 0};
    if (light(c, l, pname, v))
        c->gl.Lightf(l, pname, param);
}

void lgl_h_glLighti(GLenum l, GLenum pname, GLint param)
{
    lgl_context *c = lgl_cur();
    const GLint iv[4] = {param, 0, 0, 0};
    double v[4];
    to_doubles_i(pname, 4, iv, v);
    if (light(c, l, pname, v))
        c->gl.Lighti(l, pname, param);
}

/* ---- light model ---- */

static bool light_model(lgl_context *c, GLenum pname, const double *v)
{
    if (!lgl_api_outside_begin(c))
        return false;
    return lgl_api_settle(c, lgl_state_light_model(&c->st, pname, v));
}

void lgl_h_glLightModelfv(GLenum pname, const GLfloat *params)
{
    lgl_context *c = lgl_cur();
    double v[4];
    to_doubles_f(params ? lgl_light_pname_size(pname) : 0, params, v);
    if (light_model(c, pname, v))
        c->gl.LightModelfv(pname, params);
}

void lgl_h_glLightModeliv(GLenum pname, const GLint *params)
{
    lgl_context *c = lgl_cur();
    double v[4];
    to_doubles_i(pname, params ? lgl_light_pname_size(pname) : 0, params, v);
    if (light_model(c, pname, v))
        c->gl.LightModeliv(pname, params);
}

void lgl_h_glLightModelf(GLenum pname, GLfloat param)
{
    lgl_context *c = lgl_cur();
    double v[4] = {param, 0, 0, 0};
    if (light_model(c, pname, v))
        c->gl.LightModelf(pname, param);
}

void lgl_h_glLightModeli(GLenum pname, GLint param)
{
    lgl_context *c = lgl_cur();
    const GLint iv[4] = {param, 0, 0, 0};
    double v[4];
    to_doubles_i(pname, 4, iv, v);
    if (light_model(c, pname, v))
        c->gl.LightModeli(pname, param);
}

/* ---- material: allowed between glBegin and glEnd ---- */

/* Returns true when the call is to be forwarded now. */
static bool material(lgl_context *c, GLenum face, GLenum pname, const double *v)
{
    lgl_state *s = &c->st;
    if (s->in_begin && c->imm.buffering) {
        GLenum err = lgl_state_material_check(face, pname, v);
        if (err != GL_NO_ERROR)
            lgl_state_error(s, err);
        else
            lgl_vertex_material_event(c, face, pname, v, lgl_material_pname_size(pname));
        return false; /* forwarded when the primitive is drawn */
    }
    GLenum err = lgl_state_material(s, face, pname, v);
    if (err != GL_NO_ERROR)
        return lgl_api_settle(c, err);
    bool backend_reads = lgl_backend_material_forward(c);
    /* Inside an unlit glBegin the backend builds the vertices, and a
     * glMaterial is one of their attributes: without it Mesa's
     * glEvalCoord, which copies a saved vertex back in a grown layout,
     * put another attribute into the texture coordinates (seed 4). */
    return backend_reads || s->in_begin;
}

void lgl_h_glMaterialfv(GLenum face, GLenum pname, const GLfloat *params)
{
    lgl_context *c = lgl_cur();
    double v[4];
    to_doubles_f(params ? lgl_material_pname_size(pname) : 0, params, v);
    if (material(c, face, pname, v))
        c->gl.Materialfv(face, pname, params);
}

void lgl_h_glMaterialiv(GLenum face, GLenum pname, const GLint *params)
{
    lgl_context *c = lgl_cur();
    double v[4];
    to_doubles_i(pname, params ? lgl_material_pname_size(pname) : 0, params, v);
    if (material(c, face, pname, v))
        c->gl.Materialiv(face, pname, params);
}

/* Mesa's glMaterialf/i read the three values after param from its stack
 * (uninitialised) for a vector parameter; litgl takes 0 and hands the
 * backend the same four values, so both keep one material. */
void lgl_h_glMaterialf(GLenum face, GLenum pname, GLfloat param)
{
    lgl_context *c = lgl_cur();
    double v[4] = {param, 0, 0, 0};
    const GLfloat fv[4] = {param, 0, 0, 0};
    if (material(c, face, pname, v)) {
        if (c->bypass)
            c->gl.Materialf(face, pname, param);
        else
            c->gl.Materialfv(face, pname, fv);
    }
}

void lgl_h_glMateriali(GLenum face, GLenum pname, GLint param)
{
    lgl_context *c = lgl_cur();
    double v[4] = {param, 0, 0, 0};
    const GLfloat fv[4] = {(GLfloat)param, 0, 0, 0};
    if (material(c, face, pname, v)) {
        if (c->bypass)
            c->gl.Materiali(face, pname, param);
        else
            c->gl.Materialfv(face, pname, fv);
    }
}

void lgl_h_glColorMaterial(GLenum face, GLenum mode)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    if (!lgl_api_settle(c, lgl_state_color_material(&c->st, face, mode)))
        return;
    c->gl.ColorMaterial(face, mode);
    /* The backend's colour material is off: hand it the updated material. */
    if (c->st.color_material && !c->bypass)
        c->gl.Materialfv(face, mode, c->st.color);
}

/* ---- queries ---- */

/* The values of a light or material parameter; false (and the error) when
 * the query is not allowed or not valid. */
static bool query(bool material, GLenum which, GLenum pname, double v[4], int *n)
{
    lgl_context *c = lgl_cur();
    *n = 0;
    if (!lgl_api_outside_begin(c))
        return false;
    GLenum err = material ? lgl_state_get_material(&c->st, which, pname, v, n)
                          : lgl_state_get_light(&c->st, which, pname, v, n);
    if (err != GL_NO_ERROR)
        lgl_state_error(&c->st, err);
    return err == GL_NO_ERROR;
}

/* Bypassed, the backend answers the queries: its own lists change its
 * lights and materials without litgl seeing them. */
static bool backend_answers(void) { return lgl_cur()->bypass; }

void lgl_h_glGetLightfv(GLenum l, GLenum pname, GLfloat *params)
{
    if (backend_answers()) {
        lgl_cur()->gl.GetLightfv(l, pname, params);
        return;
    }
    double v[4];
    int n;
    if (query(false, l, pname, v, &n))
        for (int i = 0; i < n; i++)
            params[i] = (GLfloat)v[i];
}

void lgl_h_glGetLightiv(GLenum l, GLenum pname, GLint *params)
{
    if (backend_answers()) {
        lgl_cur()->gl.GetLightiv(l, pname, params);
        return;
    }
    double v[4];
    int n;
    if (query(false, l, pname, v, &n))
        for (int i = 0; i < n; i++)
            params[i] = is_light_color(pname) ? LGL_FLOAT_TO_INT(v[i]) : lgl_trunc_to_int(v[i]);
}

void lgl_h_glGetMaterialfv(GLenum face, GLenum pname, GLfloat *params)
{
    if (backend_answers()) {
        lgl_cur()->gl.GetMaterialfv(face, pname, params);
        return;
    }
    double v[4];
    int n;
    if (query(true, face, pname, v, &n))
        for (int i = 0; i < n; i++)
            params[i] = (GLfloat)v[i];
}

void lgl_h_glGetMaterialiv(GLenum face, GLenum pname, GLint *params)
{
    if (backend_answers()) {
        lgl_cur()->gl.GetMaterialiv(face, pname, params);
        return;
    }
    double v[4];
    int n;
    if (query(true, face, pname, v, &n))
        for (int i = 0; i < n; i++)
            params[i] = is_light_color(pname) ? LGL_FLOAT_TO_INT(v[i]) : (GLint)lround(v[i]);
}
