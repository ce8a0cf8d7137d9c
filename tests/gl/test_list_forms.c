/* Commands Mesa 22.3.6's lists hold in another form than the call (issue
 * 15, src/dlist/list_forms.c): glProgram{Env,Local}Parameters4fvEXT as
 * single commands for the same index, glPrioritizeTextures a texture at a
 * time, glShadeModel dropped when equal to what the list believes current,
 * the ATI fragment-shader commands moved before the list's glBegin.  Run
 * with litgl's lists and with Mesa's (LITGL_BYPASS), compared value by
 * value: errors, the state left, feedback. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "dlist_compare.h"

static const GLfloat vecs[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};

typedef void (*params_fn)(GLenum, GLuint, GLsizei, const GLfloat *);
typedef void (*get_fn)(GLenum, GLuint, GLfloat *);

static void put_params(dc_result *r, get_fn get, GLuint first, GLuint n)
{
    for (GLuint i = first; i < first + n; i++) {
        GLfloat v[4];
        get(GL_VERTEX_PROGRAM_ARB, i, v);
        for (int k = 0; k < 4; k++)
            dc_put(r, "program parameter", v[k]);
    }
}

/* One of the two commands: in lists of count 3, of a range past the last
 * parameter, of count 0 called inside the program's glBegin, of count -1. */
static void parameters(dc_result *r, params_fn set, get_fn get)
{
    GLint max = 0;
    glGetProgramivARB(GL_VERTEX_PROGRAM_ARB, GL_MAX_PROGRAM_ENV_PARAMETERS_ARB, &max);
    glNewList(1, GL_COMPILE);
    set(GL_VERTEX_PROGRAM_ARB, 3, 3, vecs);
    glEndList();
    dc_error(r, "compile");
    glCallList(1);
    dc_error(r, "count 3");
    put_params(r, get, 2, 5);
    glNewList(2, GL_COMPILE);
    set(GL_VERTEX_PROGRAM_ARB, (GLuint)max - 1, 2, vecs);
    glEndList();
    glCallList(2);
    dc_error(r, "past the last");
    put_params(r, get, (GLuint)max - 1, 1);
    glNewList(3, GL_COMPILE);
    set(GL_VERTEX_PROGRAM_ARB, 0, 0, vecs);
    glEndList();
    glBegin(GL_POINTS);
    glCallList(3);
    glEnd();
    dc_error(r, "count 0 inside glBegin");
    glNewList(4, GL_COMPILE);
    set(GL_VERTEX_PROGRAM_ARB, 0, -1, vecs);
    set(0, 0, 0, vecs);
    glEndList();
    dc_error(r, "compile count -1");
    glCallList(4);
    dc_error(r, "count -1, target 0");
    glNewList(5, GL_COMPILE);
    glBegin(GL_POINTS);
    set(GL_VERTEX_PROGRAM_ARB, 0, 0, vecs);
    glEnd();
    glEndList();
    glCallList(5);
    dc_error(r, "inside the list's glBegin");
}

static void env_params(dc_result *r)
{
    parameters(r, glProgramEnvParameters4fvEXT, glGetProgramEnvParameterfvARB);
}

static void local_params(dc_result *r)
{
    parameters(r, glProgramLocalParameters4fvEXT, glGetProgramLocalParameterfvARB);
}

static void priorities(dc_result *r)
{
    GLuint tex[2];
    glGenTextures(2, tex);
    for (int i = 0; i < 2; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, "\1\2\3\4");
    }
    const GLfloat prio[2] = {0.25f, 0.75f};
    glNewList(1, GL_COMPILE);
    glPrioritizeTextures(2, tex, prio);
    glEndList();
    glCallList(1);
    dc_error(r, "two textures");
    for (int i = 0; i < 2; i++) {
        GLfloat p;
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &p);
        dc_put(r, "priority", p);
    }
    glNewList(2, GL_COMPILE);
    glPrioritizeTextures(0, tex, prio);
    glPrioritizeTextures(-1, tex, prio);
    glEndList();
    dc_error(r, "compile n 0, -1");
    glBegin(GL_POINTS);
    glCallList(2);
    glEnd();
    dc_error(r, "n 0 and -1 inside glBegin");
    glCallList(2);
    dc_error(r, "n 0 and -1");
}

/* A list of glShadeModel calls around other commands: the error at the
 * call and the shade model left, from SMOOTH. */
static void shade_case(dc_result *r, int k, GLenum mode)
{
    glNewList(10, GL_COMPILE);
    glEndList();
    glNewList(1, mode);
    switch (k) {
    case 0: glShadeModel(0); break;
    case 1: glCallList(10); glShadeModel(0); break;
    case 2: glShadeModel(GL_FLAT); glShadeModel(0); break;
    case 3: glShadeModel(GL_FLAT); glCallList(10); glShadeModel(0); break;
    case 4: { GLuint l = 10; glShadeModel(GL_FLAT); glCallLists(1, GL_UNSIGNED_INT, &l); glShadeModel(0); } break;
    case 5: glShadeModel(GL_FLAT); glBegin(GL_POINTS); glEnd(); glShadeModel(0); break;
    case 6: glShadeModel(5); glShadeModel(5); break;
    case 7: glShadeModel(GL_FLAT); glShadeModel(GL_SMOOTH); glShadeModel(0); break;
    case 8:
        glShadeModel(GL_FLAT);
        glPushAttrib(GL_LIGHTING_BIT);
        glShadeModel(GL_SMOOTH);
        glPopAttrib();
        glShadeModel(GL_SMOOTH);
        break;
    default: glBegin(GL_POINTS); glShadeModel(GL_FLAT); glEnd(); glShadeModel(0); break;
    }
    glEndList();
    dc_error(r, "glShadeModel list compiled");
    glShadeModel(GL_SMOOTH);
    glCallList(1);
    dc_error(r, "glShadeModel list called");
    GLint sm = 0;
    glGetIntegerv(GL_SHADE_MODEL, &sm);
    dc_put(r, "shade model", sm);
}

static void shade_models(dc_result *r)
{
    for (int k = 0; k < 10; k++) {
        shade_case(r, k, GL_COMPILE);
        shade_case(r, k, GL_COMPILE_AND_EXECUTE);
    }
}

/* The ATI commands inside a list's glBegin/glEnd: run before the
 * primitive, which is drawn whole. */
static void ati_in_block(dc_result *r)
{
    static GLfloat fb[1024];
    GLuint id = glGenFragmentShadersATI(1);
    const GLfloat k[4] = {0.5f, 0.5f, 0.5f, 1};
    glNewList(1, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.5f, -0.5f);
    glBindFragmentShaderATI(id);
    glVertex2f(0.5f, -0.5f);
    glSetFragmentShaderConstantATI(GL_CON_0_ATI, k);
    glSetFragmentShaderConstantATI(0, k);
    glVertex2f(0, 0.5f);
    glEnd();
    glEndList();
    dc_error(r, "ATI list compiled");
    glFeedbackBuffer(1024, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glCallList(1);
    dc_error(r, "ATI list called");
    GLint n = glRenderMode(GL_RENDER);
    dc_put(r, "feedback values", n);
    for (GLint i = 0; i < n; i++)
        dc_put(r, "feedback value", fb[i]);
    glBegin(GL_POINTS);
    glCallList(1);
    glEnd();
    dc_error(r, "ATI list inside glBegin");
}

int main(int argc, char **argv)
{
    dc_only = argc > 1 ? argv[1] : NULL;
    int bad = 0;
    bad += dc_compare("glProgramEnvParameters4fvEXT", env_params);
    bad += dc_compare("glProgramLocalParameters4fvEXT", local_params);
    bad += dc_compare("glPrioritizeTextures", priorities);
    bad += dc_compare("glShadeModel", shade_models);
    bad += dc_compare("ATI_fragment_shader in the list's glBegin", ati_in_block);
    return bad ? 1 : 0;
}
