/* LITGL_BYPASS with the backend's own display lists (issue 15): a list
 * compiled with GL_COMPILE changes no state, and calling it changes the
 * state it holds, so the queries answer as Mesa's do.  The expected values
 * are GL's defaults and the values the list sets (OpenGL 2.1, 5.4 and
 * table 6.x), not anything litgl computes.  Before, litgl took the
 * bypassed commands into its own state while Mesa compiled them, and
 * answered glIsEnabled, glGetLight* and glGetMaterial* from that state:
 * GL_NORMALIZE on after GL_COMPILE, off after the list's glDisable. */
#include <GL/litgl.h>
#include <stdio.h>

#include "harness.h"

static const GLfloat red[4] = {1, 0, 0, 1};

/* The list: state changes litgl keeps a copy of. */
static void compile_changes(GLuint list)
{
    glNewList(list, GL_COMPILE);
    glEnable(GL_NORMALIZE);
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_SUM);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_AMBIENT, red);
    glMateriali(GL_FRONT, GL_SHININESS, 64);
    glEndList();
}

static void compile_disables(GLuint list)
{
    glNewList(list, GL_COMPILE);
    glDisable(GL_NORMALIZE);
    glDisable(GL_LIGHTING);
    glEndList();
}

/* The state the list sets (changed) or GL's defaults. */
static void check_state(const char *when, bool changed)
{
    GLfloat v[4];
    GLint i[4];
    T_CHECK(glIsEnabled(GL_NORMALIZE) == changed, "%s: GL_NORMALIZE %d", when, glIsEnabled(GL_NORMALIZE));
    T_CHECK(glIsEnabled(GL_LIGHTING) == changed, "%s: GL_LIGHTING %d", when, glIsEnabled(GL_LIGHTING));
    T_CHECK(glIsEnabled(GL_COLOR_SUM) == changed, "%s: GL_COLOR_SUM %d", when, glIsEnabled(GL_COLOR_SUM));
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v);
    T_CHECK(v[0] == 1 && v[1] == (changed ? 0 : 1) && v[2] == (changed ? 0 : 1),
            "%s: light 0 diffuse %g %g %g", when, v[0], v[1], v[2]);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    float a = changed ? 1.0f : 0.2f, b = changed ? 0.0f : 0.2f;
    T_CHECK(v[0] == a && v[1] == b && v[2] == b, "%s: front ambient %g %g %g", when, v[0], v[1], v[2]);
    glGetMaterialiv(GL_FRONT, GL_SHININESS, i);
    T_CHECK(i[0] == (changed ? 64 : 0), "%s: front shininess %d", when, i[0]);
    T_CHECK(glGetError() == GL_NO_ERROR, "%s: an error", when);
}

int main(void)
{
    void *ctx = t_context_open(16, 16);
    litglParameteri(LITGL_BYPASS, GL_TRUE);
    compile_changes(1);
    check_state("after GL_COMPILE", false);
    glCallList(1);
    check_state("after glCallList", true);
    compile_disables(2);
    T_CHECK(glIsEnabled(GL_NORMALIZE) && glIsEnabled(GL_LIGHTING), "GL_COMPILE of the glDisables ran them");
    glCallList(2);
    T_CHECK(!glIsEnabled(GL_NORMALIZE) && !glIsEnabled(GL_LIGHTING), "the list's glDisables did not take");
    t_context_close(ctx);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
