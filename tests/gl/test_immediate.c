/* Immediate mode's other per-vertex attributes inside a lit glBegin/glEnd:
 * glMultiTexCoord (units 0 and 1), glFogCoord, glEdgeFlag (also from
 * arrays through glArrayElement) and glSecondaryColor.  Each scene is lit
 * by litgl and compared with Mesa's own lighting: in feedback
 * (GL_4D_COLOR_TEXTURE for unit 0) or rendered (a texture on unit 1, fog,
 * edge flags in GL_LINE mode), and the current values after glEnd against
 * Mesa's. */
#define GL_GLEXT_PROTOTYPES 1
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sources_util.h"

static t_mesh mesh;

/* The sphere as lit triangles; attrib(v) gives each vertex its extra
 * attributes before its position. */
static void sphere(void (*attrib)(size_t v))
{
    glBegin(GL_TRIANGLES);
    for (size_t k = 0; k < mesh.nindices; k++) {
        unsigned v = mesh.idx[k];
        attrib(v);
        glNormal3fv(mesh.nrm + 3 * v);
        glVertex3fv(mesh.pos + 3 * v);
    }
    glEnd();
}

/* ---- texture coordinates in feedback (unit 0) ---- */

static void tex_unit0(size_t v)
{
    const float *p = mesh.pos + 3 * v;
    if (v % 2)
        glTexCoord2f(p[0], p[1]);
    else
        glMultiTexCoord3f(GL_TEXTURE0, p[1], p[2], p[0]);
}

static void s_texcoords_unit0(void *u)
{
    (void)u;
    su_view();
    sphere(tex_unit0);
}

/* Unit 0 constant through a glBegin/glEnd (litgl then gives the backend
 * no array for it): set before glBegin only, set inside to the value it
 * had, changed halfway, and with the program's own unit-0 array enabled
 * (off for litgl's draw, back on after). */
static void tex_none(size_t v) { (void)v; }
static void tex_same(size_t v) { (void)v; glTexCoord2f(0.125f, 0.875f); }
static void tex_late(size_t v)
{
    if (v > mesh.nverts / 2)
        glTexCoord3f(0.5f, 0.25f, (float)v / (float)mesh.nverts);
}

static void s_texcoords_constant(void *u)
{
    (void)u;
    static const GLfloat array_coords[4 * 64] = {0.75f, 0.5f};
    su_view();
    glTexCoord4f(0.25f, 0.5f, 0.75f, 2.0f);
    sphere(tex_none);
    glTexCoord2f(0.125f, 0.875f);
    sphere(tex_same);
    sphere(tex_late);
    glTexCoordPointer(2, GL_FLOAT, 0, array_coords);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoord2f(0.375f, 0.625f);
    sphere(tex_none);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glBegin(GL_POINTS); /* the current coordinates after the blocks */
    glVertex3f(0.1f, 0.2f, 0.3f);
    glEnd();
}

/* ---- texture unit 1, rendered ---- */

static void checker_on_unit1(void)
{
    static GLubyte texels[8 * 8 * 3];
    for (int i = 0; i < 64; i++) {
        bool on = ((i % 8) + (i / 8)) % 2;
        texels[3 * i] = on ? 255 : 40;
        texels[3 * i + 1] = on ? 255 : 200;
        texels[3 * i + 2] = on ? 255 : 60;
    }
    GLuint t;
    glGenTextures(1, &t);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
}

static void tex_unit1(size_t v)
{
    const float *p = mesh.pos + 3 * v;
    glMultiTexCoord2f(GL_TEXTURE1, 0.5f + 0.5f * p[0], 0.5f + 0.5f * p[1]);
}

static void tex_unit1_array(size_t v)
{
    glArrayElement((GLint)v); /* texture coordinates of unit 1 from an array */
}

static void s_unit1(void *u)
{
    (void)u;
    su_view();
    glScalef(2.5f, 2.5f, 2.5f);
    checker_on_unit1();
    sphere(tex_unit1);
}

static float unit1_coords[4096 * 2];

static void s_unit1_array(void *u)
{
    (void)u;
    su_view();
    glScalef(2.5f, 2.5f, 2.5f);
    checker_on_unit1();
    for (size_t v = 0; v < mesh.nverts; v++) {
        unit1_coords[2 * v] = 0.5f - 0.5f * mesh.pos[3 * v + 1];
        unit1_coords[2 * v + 1] = 0.5f + 0.5f * mesh.pos[3 * v];
    }
    glClientActiveTexture(GL_TEXTURE1);
    glTexCoordPointer(2, GL_FLOAT, 0, unit1_coords);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    sphere(tex_unit1_array);
}

/* Unit 1's coordinate set once before glBegin: every vertex has it. */
static void nothing(size_t v) { (void)v; }

static void s_unit1_constant(void *u)
{
    (void)u;
    su_view();
    glScalef(2.5f, 2.5f, 2.5f);
    checker_on_unit1();
    glMultiTexCoord2f(GL_TEXTURE1, 0.3f, 0.6f);
    sphere(nothing);
}

/* ---- fog coordinates, rendered ---- */

static void fog_per_vertex(size_t v) { glFogCoordf(0.5f + 0.5f * mesh.pos[3 * v]); }

static void s_fog(void *u)
{
    (void)u;
    su_view();
    glScalef(2.5f, 2.5f, 2.5f);
    GLfloat color[4] = {0.1f, 0.4f, 1, 1};
    glFogfv(GL_FOG_COLOR, color);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 1);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glEnable(GL_FOG);
    sphere(fog_per_vertex);
}

/* ---- edge flags, rendered ---- */

static void s_edge_flags(void *u)
{
    (void)u;
    su_view();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_QUADS);
    for (int i = 0; i < 6; i++) {
        float x = -2.5f + 0.8f * (float)i, y = -1.0f + 0.3f * (float)i;
        glNormal3f(0.2f * (float)i, 0.3f, 1);
        glEdgeFlag(i % 2 ? GL_FALSE : GL_TRUE);
        glVertex2f(x, y);
        glEdgeFlag(GL_TRUE);
        glVertex2f(x + 0.6f, y);
        GLboolean off = GL_FALSE;
        if (i % 3 == 0)
            glEdgeFlagv(&off);
        glVertex2f(x + 0.6f, y + 0.7f);
        glEdgeFlag(GL_TRUE);
        glVertex2f(x, y + 0.7f);
    }
    glEnd();
    /* From an edge-flag array through glArrayElement. */
    static const GLfloat quad[8] = {-1, 1.2f, 1, 1.2f, 1, 2.5f, -1, 2.5f};
    static const GLboolean flags[4] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE};
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glEdgeFlagPointer(0, flags);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glBegin(GL_POLYGON);
    for (int k = 0; k < 4; k++)
        glArrayElement(k);
    glEnd();
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    /* The edge flag current after glEnd is the last one given: false. */
    glEdgeFlag(GL_FALSE);
    glBegin(GL_TRIANGLES);
    glVertex2f(-2, -2.5f);
    glVertex2f(-1, -2.5f);
    glVertex2f(-1.5f, -1.8f);
    glEnd();
    glBegin(GL_TRIANGLES); /* no flag inside: the current one, false */
    glVertex2f(1, -2.5f);
    glVertex2f(2, -2.5f);
    glVertex2f(1.5f, -1.8f);
    glEnd();
}

/* ---- current values after a lit glBegin/glEnd ---- */

typedef struct currents {
    GLfloat tex1[4], secondary[4], fog;
    GLboolean edge;
} currents;

static void s_currents(void *u)
{
    currents *out = u;
    su_view();
    glBegin(GL_TRIANGLES);
    glMultiTexCoord4f(GL_TEXTURE1, 0.1f, 0.2f, 0.3f, 0.4f);
    glSecondaryColor3f(0.7f, 0.2f, 0.1f);
    glFogCoordf(0.25f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(0, 0);
    glVertex2f(1, 0);
    glMultiTexCoord2fARB(GL_TEXTURE1, 0.9f, 0.8f);
    glSecondaryColor3ubEXT(51, 102, 204);
    glFogCoordd(0.75);
    glVertex2f(0, 1);
    glEnd();
    glActiveTexture(GL_TEXTURE1);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, out->tex1);
    glActiveTexture(GL_TEXTURE0);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, out->secondary);
    glGetFloatv(GL_CURRENT_FOG_COORD, &out->fog);
    glGetBooleanv(GL_EDGE_FLAG, &out->edge);
}

/* The secondary colour given in a lit glBegin/glEnd is the current one
 * for a later unlit draw with colour sum. */
static void s_secondary_then_unlit(void *u)
{
    (void)u;
    su_view();
    glBegin(GL_TRIANGLES);
    glSecondaryColor3f(0.1f, 0.6f, 0.2f);
    glVertex2f(-2, -2);
    glSecondaryColor3f(0.0f, 0.3f, 0.7f);
    glVertex2f(-1, -2);
    glVertex2f(-1.5f, -1);
    glEnd();
    glDisable(GL_LIGHTING);
    glEnable(GL_COLOR_SUM);
    glColor3f(0.5f, 0.1f, 0.1f);
    glBegin(GL_QUADS);
    glVertex2f(0, 0);
    glVertex2f(2, 0);
    glVertex2f(2, 2);
    glVertex2f(0, 2);
    glEnd();
}

static void check_currents(void)
{
    currents ours, mesa;
    t_feedback fb;
    t_feedback_run(s_currents, &mesa, true, &fb);
    t_feedback_free(&fb);
    t_feedback_run(s_currents, &ours, false, &fb);
    t_feedback_free(&fb);
    bool same = memcmp(ours.tex1, mesa.tex1, sizeof ours.tex1) == 0 && ours.fog == mesa.fog && ours.edge == mesa.edge;
    for (int k = 0; k < 4; k++)
        same = same && fabsf(ours.secondary[k] - mesa.secondary[k]) < 1e-6f;
    T_CHECK(same && ours.tex1[0] == 0.9f && ours.fog == 0.75f && !ours.edge,
            "current values after glEnd: tex1 %g %g %g %g sec %g %g %g fog %g edge %d (Mesa %g %g %g %g, %g %g %g, "
            "%g, %d)",
            ours.tex1[0], ours.tex1[1], ours.tex1[2], ours.tex1[3], ours.secondary[0], ours.secondary[1],
            ours.secondary[2], ours.fog, ours.edge, mesa.tex1[0], mesa.tex1[1], mesa.tex1[2], mesa.tex1[3],
            mesa.secondary[0], mesa.secondary[1], mesa.secondary[2], mesa.fog, mesa.edge);
    printf("  current texcoord(unit 1), secondary colour, fog coordinate, edge flag after glEnd: Mesa's\n");
}

/* glMultiTexCoord and glFogCoord inside a list replay per vertex. */
static void s_in_list(void *u)
{
    (void)u;
    su_view();
    glScalef(2.5f, 2.5f, 2.5f);
    checker_on_unit1();
    GLfloat color[4] = {0.8f, 0.8f, 0.1f, 1};
    glFogfv(GL_FOG_COLOR, color);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 2);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glEnable(GL_FOG);
    glNewList(3, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    for (size_t k = 0; k < mesh.nindices; k++) {
        unsigned v = mesh.idx[k];
        tex_unit1(v);
        glFogCoordf(1.0f + mesh.pos[3 * v + 1]);
        glNormal3fv(mesh.nrm + 3 * v);
        glVertex3fv(mesh.pos + 3 * v);
    }
    glEnd();
    glEndList();
    glCallList(3);
}

int main(void)
{
    t_mesh_sphere(&mesh, 14, 10);
    su_texture_parity("glTexCoord/glMultiTexCoord(GL_TEXTURE0)", s_texcoords_unit0, NULL);
    su_texture_parity("unit 0 constant, same, changed halfway, program array on", s_texcoords_constant, NULL);
    su_render_parity("glMultiTexCoord(GL_TEXTURE1) per vertex", s_unit1, NULL, 3);
    su_render_parity("unit 1 from an array via glArrayElement", s_unit1_array, NULL, 3);
    su_render_parity("unit 1 set once before glBegin", s_unit1_constant, NULL, 3);
    su_render_parity("glFogCoord per vertex", s_fog, NULL, 3);
    su_render_parity("glMultiTexCoord, glFogCoord in a list", s_in_list, NULL, 3);
    su_render_parity("glSecondaryColor, then an unlit colour sum", s_secondary_then_unlit, NULL, 3);
    /* Rendered, not fed back: Mesa 22.3 gives no feedback and no selection
     * hits at all for polygons in GL_LINE mode with per-vertex edge flags
     * (immediate or array), though it renders them. */
    su_render_parity("glEdgeFlag(v), edge-flag array, GL_LINE", s_edge_flags, NULL, 3);
    check_currents();
    t_mesh_free(&mesh);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
