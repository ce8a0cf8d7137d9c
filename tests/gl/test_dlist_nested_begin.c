/* A display list holding a whole glBegin/glEnd block, called between the
 * program's own glBegin and glEnd (issue 15): the errors inside and after
 * the glEnd and the primitives that reach feedback are Mesa's, with
 * lighting on and off.  Run with litgl's lists and lighting and with
 * Mesa's (LITGL_BYPASS), compared value by value. */
#include <GL/gl.h>

#include "dlist_compare.h"

#define FB_SIZE 4096

static GLfloat feedback[FB_SIZE];

/* Three triangles of the list's block. */
static void triangles(void)
{
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < 3; t++) {
        float x = -0.9f + 0.6f * (float)t;
        glNormal3f(0, 0, 1);
        glColor3f(1, 0.5f, 0.25f);
        glVertex2f(x, -0.5f);
        glNormal3f(0.6f, 0, 0.8f);
        glVertex2f(x + 0.5f, -0.5f);
        glNormal3f(0, 0.6f, 0.8f);
        glVertex2f(x, 0.5f);
    }
    glEnd();
}

/* Two blocks with a state change between them (which cuts Mesa's vertex
 * node in two), an attribute before the first and one after the last. */
static bool enable_between;

static void compile_two_blocks(GLuint list)
{
    glNewList(list, GL_COMPILE);
    glColor3f(0, 1, 0);
    triangles();
    if (enable_between)
        glEnable(GL_NORMALIZE);
    glTranslatef(0.05f, 0, 0);
    triangles();
    glNormal3f(0.8f, 0, 0.6f);
    glEndList();
}

/* The list: three lit triangles in a glBegin/glEnd block of its own. */
static void compile_triangles(GLuint list)
{
    glNewList(list, GL_COMPILE);
    triangles();
    glEndList();
}

static void lights(bool on)
{
    if (!on) {
        glDisable(GL_LIGHTING);
        return;
    }
    static const GLfloat pos[4] = {0.3f, 0.4f, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHTING);
    /* Mesa 22.3 takes the current colour into the material at the next
     * glColor, not at glEnable(GL_COLOR_MATERIAL) as GL says and litgl
     * does (lighting.md): one glColor here keeps that apart. */
    glColor3f(0.9f, 0.8f, 0.7f);
}

/* Every value of the feedback buffer, tokens and vertices. */
static void put_feedback(dc_result *r, GLint n)
{
    dc_put(r, "feedback values", n);
    for (GLint i = 0; i < n; i++)
        dc_put(r, "feedback value", feedback[i]);
}

/* The program's triangle around the call: one vertex before, the list,
 * two after; then the same with a whole triangle on each side. */
static void program_begin(dc_result *r, GLuint list, int before, int after)
{
    glFeedbackBuffer(FB_SIZE, GL_3D_COLOR, feedback);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < before; i++)
        glVertex2f(-0.2f + 0.1f * (float)i, 0.8f);
    glCallList(list);
    dc_error(r, "glGetError inside the program's glBegin, after the call");
    for (int i = 0; i < after; i++)
        glVertex2f(0.2f + 0.1f * (float)i, -0.8f);
    glEnd();
    dc_error(r, "glGetError after the program's glEnd");
    GLfloat v[16];
    glGetFloatv(GL_CURRENT_COLOR, v);
    for (int k = 0; k < 4; k++)
        dc_put(r, "current colour after the program's glEnd", v[k]);
    glGetFloatv(GL_CURRENT_NORMAL, v);
    for (int k = 0; k < 3; k++)
        dc_put(r, "current normal after the program's glEnd", v[k]);
    glGetFloatv(GL_MODELVIEW_MATRIX, v);
    dc_put(r, "modelview x translation", v[12]);
    dc_put(r, "GL_NORMALIZE", glIsEnabled(GL_NORMALIZE));
    dc_error(r, "glGetError again");
    put_feedback(r, glRenderMode(GL_RENDER));
    dc_error(r, "glGetError after feedback");
}

static void scenario(dc_result *r, bool lit)
{
    lights(lit);
    compile_triangles(1);
    dc_error(r, "compile error");
    program_begin(r, 1, 1, 2);
    program_begin(r, 1, 3, 3);
    program_begin(r, 1, 0, 0);
    compile_two_blocks(2);
    program_begin(r, 2, 1, 2);
    program_begin(r, 2, 2, 4);
    /* Outside any glBegin the list draws its three triangles. */
    glFeedbackBuffer(FB_SIZE, GL_3D_COLOR, feedback);
    glRenderMode(GL_FEEDBACK);
    glCallList(1);
    put_feedback(r, glRenderMode(GL_RENDER));
    dc_error(r, "glGetError after the list alone");
}

static void s_lit(dc_result *r) { scenario(r, true); }
static void s_unlit(dc_result *r) { scenario(r, false); }
static void s_enable(dc_result *r)
{
    enable_between = true;
    scenario(r, true);
    enable_between = false;
}

int main(int argc, char **argv)
{
    dc_only = argc > 1 ? argv[1] : NULL;
    int bad = 0;
    bad += dc_compare("list's glBegin/glEnd inside the program's, lit", s_lit);
    bad += dc_compare("list's glBegin/glEnd inside the program's, unlit", s_unlit);
    /* Run by name (meson.build): a list's glEnable played inside the
     * program's glBegin is refused by Mesa 22.3.6 as by litgl (its list
     * replay goes through the glBegin/glEnd dispatch).  Under LITGL_BYPASS
     * glIsEnabled answered litgl's own state, which the bypassed
     * GL_COMPILE had changed: GL_NORMALIZE on where Mesa has it off. */
    if (dc_only)
        bad += dc_compare("glEnable in the list", s_enable);
    return bad ? 1 : 0;
}
