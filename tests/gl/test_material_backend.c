/* The backend's copy of the material (src/backend/material.c): litgl does
 * not forward glMaterial while nothing in the backend reads it, and hands
 * it over when a reader appears -- a GLSL program bound, an ARB vertex or
 * fragment program enabled (also by glPopAttrib), bypass switched on.
 * Each case sets materials while litgl lights, then draws with a reader
 * that shows the backend's material in the pixels; the image is compared
 * with Mesa's own (LITGL_BYPASS from the start).  Only reader draws are in
 * the compared image (cleared before them), so litgl's lighting enters the
 * comparison only in the fragment program's case (within 2 levels). */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/litgl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

enum { W = 32, H = 32 };

static t_mesh mesh;

static void draw_sphere(void)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.pos);
    glNormalPointer(GL_FLOAT, 0, mesh.nrm);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.nindices, GL_UNSIGNED_INT, mesh.idx);
}

static void clear(void) { glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); }

static void material(GLenum face, float r, float g, float b)
{
    GLfloat d[4] = {r, g, b, 1}, e[4] = {b * 0.5f, r * 0.5f, g * 0.5f, 1};
    glMaterialfv(face, GL_DIFFUSE, d);
    glMaterialfv(face, GL_EMISSION, e);
}

/* Front diffuse + emission, back diffuse: every part the cases set. */
static const char *vs_src = "#version 120\n"
                            "void main() {\n"
                            "  gl_Position = ftransform();\n"
                            "  gl_FrontColor = 0.5 * gl_FrontMaterial.diffuse + gl_FrontMaterial.emission\n"
                            "                + 0.25 * gl_BackMaterial.diffuse;\n"
                            "}\n";

static GLuint arb_program(GLenum target, const char *src)
{
    GLuint p;
    glGenProgramsARB(1, &p);
    glBindProgramARB(target, p);
    glProgramStringARB(target, GL_PROGRAM_FORMAT_ASCII_ARB, (GLsizei)strlen(src), src);
    return p;
}

static const char *arb_vp = "!!ARBvp1.0\n"
                            "OPTION ARB_position_invariant;\n"
                            "ADD result.color, state.material.diffuse, state.material.emission;\n"
                            "END\n";
static const char *arb_fp = "!!ARBfp1.0\n"
                            "ADD result.color, state.material.front.diffuse, fragment.color;\n"
                            "END\n";

/* Materials set with no reader, then a GLSL program bound. */
static void s_glsl_bound_after(void)
{
    GLuint p = t_vertex_program(vs_src);
    draw_sphere();
    material(GL_FRONT_AND_BACK, 0.8f, 0.2f, 0.4f);
    draw_sphere();
    material(GL_FRONT, 0.1f, 0.9f, 0.3f);
    clear();
    glUseProgram(p);
    draw_sphere();
    glUseProgram(0);
}

/* Bound, unbound, a new material while litgl lights, bound again. */
static void s_glsl_rebound(void)
{
    GLuint p = t_vertex_program(vs_src);
    glUseProgram(p);
    material(GL_FRONT, 0.3f, 0.3f, 0.9f);
    draw_sphere();
    glUseProgram(0);
    material(GL_BACK, 0.7f, 0.1f, 0.1f);
    draw_sphere();
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    material(GL_FRONT, 0.6f, 0.5f, 0.0f);
    clear();
    glUseProgram(p);
    draw_sphere();
    glUseProgram(0);
}

/* An ARB vertex program enabled again by glPopAttrib. */
static void s_vp_popped_on(void)
{
    arb_program(GL_VERTEX_PROGRAM_ARB, arb_vp);
    glEnable(GL_VERTEX_PROGRAM_ARB);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_VERTEX_PROGRAM_ARB);
    material(GL_FRONT, 0.2f, 0.6f, 0.6f);
    draw_sphere();
    glPopAttrib();
    clear();
    draw_sphere();
    glDisable(GL_VERTEX_PROGRAM_ARB);
}

/* A material pushed by the lighting group while stale, changed and handed
 * over, then popped: the backend's pushed copy is the old one. */
static void s_lighting_popped(void)
{
    arb_program(GL_VERTEX_PROGRAM_ARB, arb_vp);
    material(GL_FRONT, 0.9f, 0.4f, 0.1f);
    draw_sphere();
    glPushAttrib(GL_LIGHTING_BIT);
    material(GL_FRONT, 0.1f, 0.2f, 0.3f);
    glEnable(GL_VERTEX_PROGRAM_ARB);
    draw_sphere();
    glDisable(GL_VERTEX_PROGRAM_ARB);
    glPopAttrib();
    clear();
    glEnable(GL_VERTEX_PROGRAM_ARB);
    draw_sphere();
    glDisable(GL_VERTEX_PROGRAM_ARB);
}

/* An ARB fragment program over litgl's lighting reads the material. */
static void s_fragment_program(void)
{
    arb_program(GL_FRAGMENT_PROGRAM_ARB, arb_fp);
    material(GL_FRONT, 0.4f, 0.1f, 0.5f);
    draw_sphere();
    material(GL_FRONT, 0.0f, 0.3f, 0.2f);
    clear();
    glEnable(GL_FRAGMENT_PROGRAM_ARB);
    draw_sphere();
    material(GL_FRONT, 0.5f, 0.0f, 0.0f);
    glTranslatef(0.6f, 0, 0);
    draw_sphere();
    glDisable(GL_FRAGMENT_PROGRAM_ARB);
}

/* Bypass switched on after materials set while litgl lit. */
static void s_bypass_on(void)
{
    material(GL_FRONT_AND_BACK, 0.5f, 0.7f, 0.2f);
    draw_sphere();
    material(GL_FRONT, 0.9f, 0.1f, 0.6f);
    clear();
    litglParameteri(LITGL_BYPASS, GL_TRUE);
    draw_sphere();
}

/* Renders fn into rgba, lit by Mesa from the start (mesa) or by litgl. */
static bool render(void (*fn)(void), bool mesa, unsigned char *rgba)
{
    void *ctx = t_context_open(W, H);
    if (mesa)
        litglParameteri(LITGL_BYPASS, GL_TRUE);
    t_lit_view();
    glEnable(GL_DEPTH_TEST);
    clear();
    fn();
    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    GLenum err = glGetError();
    t_context_close(ctx);
    return err == GL_NO_ERROR;
}

static void check(const char *name, void (*fn)(void))
{
    static unsigned char mesa[W * H * 4], ours[W * H * 4];
    bool ok = render(fn, true, mesa);
    ok = render(fn, false, ours) && ok;
    int differing = 0, lit = 0;
    for (int i = 0; i < W * H * 4; i++) {
        differing += abs(mesa[i] - ours[i]) > 2; /* litgl's and Mesa's lighting may differ by a level */
        lit += i % 4 != 3 && mesa[i] != 0;
    }
    T_CHECK(ok, "%s: no GL error", name);
    T_CHECK(lit > 100, "%s: the reader draw is on screen (%d lit bytes)", name, lit);
    T_CHECK(differing == 0, "%s: %d bytes differ from Mesa's image by more than 2", name, differing);
    printf("  %-24s %d bytes differ from Mesa by more than 2 (%d lit)\n", name, differing, lit);
}

int main(void)
{
    t_mesh_sphere(&mesh, 12, 8);
    check("GLSL bound after", s_glsl_bound_after);
    check("GLSL bound again", s_glsl_rebound);
    check("vertex program popped on", s_vp_popped_on);
    check("lighting group popped", s_lighting_popped);
    check("fragment program", s_fragment_program);
    check("bypass switched on", s_bypass_on);
    t_mesh_free(&mesh);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
