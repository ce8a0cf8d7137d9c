/* glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib:
 * litgl saves and restores the state it owns and forwards the call, so
 * the backend does the same for the rest of each group. */
#include "api.h"
#include "backend.h"

static void limits(lgl_context *c)
{
    lgl_attrib_stacks *a = &c->attrib;
    if (a->max_server)
        return;
    GLint server = 0, client = 0;
    c->gl.GetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &server);
    c->gl.GetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &client);
    a->max_server = server < 16 ? 16 : server > LGL_MAX_ATTRIB_DEPTH ? LGL_MAX_ATTRIB_DEPTH : server;
    a->max_client = client < 16 ? 16 : client > LGL_MAX_ATTRIB_DEPTH ? LGL_MAX_ATTRIB_DEPTH : client;
}

void lgl_h_glPushAttrib(GLbitfield mask)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    limits(c);
    if (lgl_api_settle(c, lgl_attrib_push(&c->attrib, &c->st, mask, c->dl.base)))
        c->gl.PushAttrib(mask);
}

void lgl_h_glPopAttrib(void)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    limits(c);
    if (lgl_api_settle(c, lgl_attrib_pop(&c->attrib, &c->st, &c->dl.base))) {
        c->gl.PopAttrib();
        /* The backend's pushed material may be older than litgl's. */
        c->material_stale = true;
        lgl_backend_material_follow(c);
    }
}

void lgl_h_glPushClientAttrib(GLbitfield mask)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    limits(c);
    if (lgl_api_settle(c, lgl_client_attrib_push(&c->attrib, &c->st, mask)))
        c->gl.PushClientAttrib(mask);
}

/* The vertex array object bound, and its arrays, are the backend's to
 * put back (vao.c): litgl follows. */
void lgl_h_glPopClientAttrib(void)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    limits(c);
    lgl_vao_stash(c);
    if (lgl_api_settle(c, lgl_client_attrib_pop(&c->attrib, &c->st))) {
        c->gl.PopClientAttrib();
        lgl_vao_follow_backend(c);
    }
}

/* EXT_direct_state_access: glPushClientAttrib, then GL's defaults. */
void lgl_h_glPushClientAttribDefaultEXT(GLbitfield mask)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    limits(c);
    if (!lgl_api_settle(c, lgl_client_attrib_push(&c->attrib, &c->st, mask)) || !c->gl.PushClientAttribDefaultEXT)
        return;
    lgl_vao_stash(c);
    c->gl.PushClientAttribDefaultEXT(mask);
    lgl_vao_follow_backend(c);
}

/* A GLSL program or an ARB vertex program replaces fixed-function
 * lighting: litgl then forwards the draws (see lgl_vertex_lit). */
void lgl_h_glUseProgram(GLuint program)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    c->gl.UseProgram(program);
    /* The backend judges the name: only an accepted call changes litgl's view. */
    GLint current = 0;
    c->gl.GetIntegerv(GL_CURRENT_PROGRAM, &current);
    c->st.glsl_program = (GLuint)current;
    lgl_backend_material_follow(c);
}

void lgl_h_glBindProgramARB(GLenum target, GLuint program)
{
    lgl_context *c = lgl_cur();
    if (!lgl_api_outside_begin(c))
        return;
    /* The backend keeps the binding: litgl's two-sided draws ask it (a
     * refused or deleted name is not bound). */
    c->gl.BindProgramARB(target, program);
}
