/* Commands Mesa 22.3.6's display lists hold in another form than the call
 * (issue 15).  While a list is compiled the entry points hand them here
 * (tools/gen_api.py, LIST_FORMS), and each records Mesa's form through the
 * generated recorders, so that replaying litgl's list does what replaying
 * Mesa's does: the same errors, the same state.  Measured on Mesa alone
 * (tests/gl/compile_probe.c, tests/gl/test_list_forms.c).
 *
 * Inside the list's own glBegin/glEnd (a glBegin compiled without its
 * glEnd yet) Mesa records an error in place of most of them; litgl records
 * the call, and its replay there raises the same GL_INVALID_OPERATION. */
#include <stdlib.h>
#include <string.h>

#include "api.h"
#include "cae_window.h"
#include "dlist.h"

/* glProgram{Env,Local}Parameters4fvEXT: Mesa records `count` single
 * parameter commands, every one for `index` (not index + i): the last
 * vector is the one left, no other parameter is set and no range error is
 * raised; a count of 0 or less records nothing. */
static const GLfloat *last_vector(GLsizei count, const GLfloat *params)
{
    return count > 0 && params ? params + 4 * (size_t)(count - 1) : NULL;
}

void lgl_dl_form_ProgramEnvParameters4fvEXT(lgl_context *c, GLenum target, GLuint index, GLsizei count,
                                            const GLfloat *params)
{
    if (lgl_cae_list_open(c, NULL))
        lgl_dl_rec_ProgramEnvParameters4fvEXT(c, target, index, count, params);
    else if (last_vector(count, params))
        lgl_dl_rec_ProgramEnvParameter4fvARB(c, target, index, last_vector(count, params));
}

void lgl_dl_form_ProgramLocalParameters4fvEXT(lgl_context *c, GLenum target, GLuint index, GLsizei count,
                                              const GLfloat *params)
{
    if (lgl_cae_list_open(c, NULL))
        lgl_dl_rec_ProgramLocalParameters4fvEXT(c, target, index, count, params);
    else if (last_vector(count, params))
        lgl_dl_rec_ProgramLocalParameter4fvARB(c, target, index, last_vector(count, params));
}

/* glPrioritizeTextures: a record a texture, so n <= 0 records nothing
 * (the call itself would be GL_INVALID_VALUE for n < 0).  n single
 * records do what one record of n textures does. */
void lgl_dl_form_PrioritizeTextures(lgl_context *c, GLsizei n, const GLuint *textures, const GLfloat *priorities)
{
    if (n > 0 || lgl_cae_list_open(c, NULL))
        lgl_dl_rec_PrioritizeTextures(c, n, textures, priorities);
}

void lgl_dl_form_PrioritizeTexturesEXT(lgl_context *c, GLsizei n, const GLuint *textures,
                                       const GLclampf *priorities)
{
    if (n > 0 || lgl_cae_list_open(c, NULL))
        lgl_dl_rec_PrioritizeTexturesEXT(c, n, textures, priorities);
}

/* glShadeModel: Mesa drops one equal to the mode it believes current in
 * the list, which is 0 at glNewList and after a compiled glCallList or
 * glCallLists, else the last one it recorded (a glPopAttrib between does
 * not change that belief).  So glShadeModel(0) first raises nothing, and
 * FLAT, glPushAttrib, SMOOTH, glPopAttrib, SMOOTH leaves FLAT. */
void lgl_dl_form_ShadeModel(lgl_context *c, GLenum mode)
{
    lgl_cae_model *m = &c->dl.cae;
    m->shade_dropped = false;
    if (lgl_cae_list_open(c, NULL)) {
        lgl_dl_rec_ShadeModel(c, mode);
        return;
    }
    if (m->shade_model == mode) {
        m->shade_dropped = true; /* nor does Mesa's vertex store flush */
        return;
    }
    m->shade_model = mode;
    lgl_dl_rec_ShadeModel(c, mode);
}

void lgl_dl_form_CallList(lgl_context *c, GLuint list)
{
    c->dl.cae.shade_model = 0;
    lgl_dl_rec_CallList(c, list);
}

void lgl_dl_form_CallLists(lgl_context *c, GLsizei n, GLenum type, const void *lists)
{
    c->dl.cae.shade_model = 0;
    lgl_dl_rec_CallLists(c, n, type, lists);
}

/* The record just appended from `from` on, moved to `to` (the glBegin of
 * the list's open block): Mesa's vertex store does not flush inside a
 * primitive, so a command compiled there with no glBegin/glEnd check goes
 * into the list before the primitive's vertices and runs, at replay,
 * outside glBegin/glEnd. */
static void move_before_block(lgl_context *c, size_t from, size_t to)
{
    lgl_dlist *l = c->dl.building;
    size_t bytes = l->size - from;
    unsigned char *rec = malloc(bytes);
    if (!rec) {
        lgl_state_error(&c->st, GL_OUT_OF_MEMORY);
        return;
    }
    memcpy(rec, l->data + from, bytes);
    memmove(l->data + to + bytes, l->data + to, from - to);
    memcpy(l->data + to, rec, bytes);
    free(rec);
    lgl_cae_moved_before_block(c, bytes);
}

/* ATI_fragment_shader's two compiled commands: Mesa checks neither for
 * glBegin/glEnd while compiling. */
void lgl_dl_form_BindFragmentShaderATI(lgl_context *c, GLuint id)
{
    size_t begin_at, from = c->dl.building ? c->dl.building->size : 0;
    bool open = lgl_cae_list_open(c, &begin_at);
    lgl_dl_rec_BindFragmentShaderATI(c, id);
    if (open && c->dl.building && c->dl.building->size > from)
        move_before_block(c, from, begin_at);
}

void lgl_dl_form_SetFragmentShaderConstantATI(lgl_context *c, GLuint dst, const GLfloat *value)
{
    size_t begin_at, from = c->dl.building ? c->dl.building->size : 0;
    bool open = lgl_cae_list_open(c, &begin_at);
    lgl_dl_rec_SetFragmentShaderConstantATI(c, dst, value);
    if (open && c->dl.building && c->dl.building->size > from)
        move_before_block(c, from, begin_at);
}
