/* GL-level test harness: OSMesa contexts, scene descriptions applied both
 * through GL and to the light core's lgl_env, feedback capture and
 * comparison. */
#ifndef LITGL_TEST_HARNESS_H
#define LITGL_TEST_HARNESS_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stddef.h>

#include "light.h"
#include "lit_state.h"

/* A light (position and spot direction in eye coordinates: set with an
 * identity modelview) and a material: conformance/lit_state.h. */
typedef ls_light t_light;
typedef ls_material t_material;

/* How the mesh is drawn: glDrawElements (unsigned int, short, byte indices),
 * glDrawArrays, glBegin/glEnd. */
enum t_path { T_ELEMENTS, T_ARRAYS, T_IMMEDIATE, T_ELEMENTS_USHORT, T_ELEMENTS_UBYTE };

typedef struct t_scene {
    const char *name;
    t_light light[8];
    t_material front, back;
    float scene_ambient[4];
    bool local_viewer, two_side, separate_specular;
    bool color_material;
    GLenum cm_face, cm_mode;
    bool normalize, rescale;
    float modelview[16]; /* column-major, loaded before drawing */
    bool per_vertex_color; /* colour array / glColor per vertex */
    enum t_path path;
    GLenum primitive;      /* GL_POINTS or GL_TRIANGLES */
    GLenum shade_model;
    double view_scale;     /* half-size of the orthographic view volume */
    bool mesa_departs;     /* a known Mesa departure: compared with the reference only */
} t_scene;

/* The GL defaults plus a view that puts the unit sphere mesh on screen. */
void t_scene_defaults(t_scene *s, const char *name);
/* The same state as the light core sees it (modelview included). */
void t_scene_env(const t_scene *s, lgl_env *env);

/* A test mesh: the unit sphere, with a colour per vertex. */
typedef struct t_mesh {
    size_t nverts, nindices;
    float *pos, *nrm, *col;
    unsigned *idx;
} t_mesh;
void t_mesh_sphere(t_mesh *m, int slices, int stacks);
void t_mesh_free(t_mesh *m);

/* One vertex of feedback (GL_3D_COLOR). */
typedef struct t_fbvert {
    float x, y, z, r, g, b, a;
} t_fbvert;
typedef struct t_fbprim {
    int n; /* vertices (clipping can add some) */
    t_fbvert v[12];
} t_fbprim;
typedef struct t_feedback {
    size_t count;
    t_fbprim *prims;
} t_feedback;

/* A fresh OSMesa context of w x h, made current. */
void *t_context_open(int w, int h);
void t_context_close(void *ctx);

/* Apply the scene's state through GL and draw the mesh. */
void t_scene_draw(const t_scene *s, const t_mesh *m);
/* Render the scene in a fresh context in feedback mode, lit by litgl
 * (mesa=false) or by Mesa (mesa=true, LITGL_BYPASS). */
bool t_feedback_scene(const t_scene *s, const t_mesh *m, bool mesa, t_feedback *out);
void t_feedback_free(t_feedback *f);
/* Run fn in a fresh context in feedback mode, lit by litgl or by Mesa. */
bool t_feedback_run(void (*fn)(void *), void *user, bool mesa, t_feedback *out);

/* Compare two feedbacks primitive by primitive (matched by position).
 * Returns the maximum colour difference, or a negative value when the
 * primitives do not match up. */
double t_feedback_compare(const t_feedback *a, const t_feedback *b);

/* Render the scene as GL_POINTS in feedback (one point per mesh vertex,
 * in order) and compare each point's colour with the double reference.
 * Returns the maximum difference (negative if points went missing). */
double t_reference_points(const t_scene *s, const t_mesh *m, bool mesa);

/* Render the scene's triangles in feedback and compare every vertex with
 * the double reference: each feedback vertex is matched to its mesh vertex
 * by window position, and its primitive's facing (counter-clockwise is
 * front) picks the front or back colour.  Negative when matching fails. */
double t_reference_triangles(const t_scene *s, const t_mesh *m, bool mesa);

/* litgl's precision for the litgl runs (LITGL_FLOAT, ...); 0 = default. */
extern GLint t_precision;

/* Lit vertices reported by litgl so far. */
long long t_lit_vertices(void);

/* The view the attribute tests draw the unit sphere in (orthographic,
 * modelview 5 units back) with lighting and GL_LIGHT0 on. */
void t_lit_view(void);

/* An orthographic view of [-1, 1]^2 lit by one white directional light
 * (GL_LIGHT0) on a specular, orange material, the colour buffer cleared;
 * with color_material, ambient and diffuse from the current colour. */
void t_lit_ortho(bool color_material);

/* A GLSL program of one vertex shader (source vs); a failed link counts
 * as a failure (T_CHECK). */
GLuint t_vertex_program(const char *vs);

/* d = (a, b, c, e). */
void t_set4(float d[4], float a, float b, float c, float e);

/* Simple checks. */
extern int t_failures;
#define T_CHECK(cond, ...)                                                                               \
    do {                                                                                                 \
        if (!(cond)) {                                                                                   \
            t_failures++;                                                                                \
            fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__);                                        \
            fprintf(stderr, __VA_ARGS__);                                                                \
            fprintf(stderr, "\n");                                                                       \
        }                                                                                                \
    } while (0)

#endif
