/* The backend's copy of the material: handed over only when something in
 * the backend can read it (backend.h).  A glMaterial per object is a
 * common pattern in legacy programs, and forwarding it costs Mesa a
 * vertex flush and a material update each time for a material its
 * disabled lighting never uses. */
#include "backend.h"
#include "context.h"

/* True when the backend may read its material now: its own lighting
 * (bypass), a GLSL program, an ARB vertex program, or an ARB fragment
 * program (tracked only as "enabled once": litgl does not follow that
 * enable through glPopAttrib, so it stays conservative). */
static bool backend_reads_material(const lgl_context *c)
{
    return c->bypass || c->st.glsl_program != 0 || c->st.vertex_program || c->fragment_program_seen;
}

bool lgl_backend_material_forward(lgl_context *c)
{
    if (backend_reads_material(c))
        return true;
    c->material_stale = true;
    return false;
}

static void face_to_backend(const lgl_gl_table *gl, GLenum face, const lgl_material_params *m)
{
    const double *v[4] = {m->emission, m->ambient, m->diffuse, m->specular};
    static const GLenum pname[4] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR};
    for (int k = 0; k < 4; k++) {
        GLfloat f[4] = {(GLfloat)v[k][0], (GLfloat)v[k][1], (GLfloat)v[k][2], (GLfloat)v[k][3]};
        gl->Materialfv(face, pname[k], f);
    }
    gl->Materialf(face, GL_SHININESS, (GLfloat)m->shininess);
}

void lgl_backend_material_sync(lgl_context *c)
{
    face_to_backend(&c->gl, GL_FRONT, &c->st.env.material[0]);
    face_to_backend(&c->gl, GL_BACK, &c->st.env.material[1]);
    c->material_stale = false;
}

void lgl_backend_material_follow(lgl_context *c)
{
    if (c->material_stale && backend_reads_material(c))
        lgl_backend_material_sync(c);
}
