/* litgl state: what a GL context remembers that litgl owns or must know.
 *
 * The lighting part is kept in the light core's own form (lgl_env, double
 * precision, eye coordinates), so a plan can be compiled from it directly.
 * Functions here validate and apply; they return a GL error enum (GL_NO_ERROR
 * on success) and leave the state unchanged on error.  They never call the
 * GL underneath: forwarding is the api room's job.
 */
#ifndef LITGL_STATE_H
#define LITGL_STATE_H

#include "attr_sizes.h"
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdbool.h>
#include <stdint.h>

#include "light.h"

#define LGL_MAX_TEXTURE_UNITS 8

/* A matrix stack; depth 1 means only the top-level matrix. */
typedef struct lgl_mstack {
    double (*m)[16]; /* column-major, m[depth-1] is the top */
    int depth;
    int max_depth;
} lgl_mstack;

/* A client vertex array as the program specified it. */
typedef struct lgl_client_array {
    bool enabled;
    GLint size;     /* 4 for GL_BGRA (then bgra is set) */
    GLenum type;
    GLsizei stride; /* as given (0 = tightly packed) */
    const void *ptr;
    bool bgra; /* size GL_BGRA: components stored blue, green, red, alpha */
    /* Integer components read normalized whatever the reader asks: generic
     * attribute 0 given with normalized GL_TRUE standing in for the
     * vertex array (api/draw_indexed.c). */
    bool normalized;
} lgl_client_array;

typedef struct lgl_limits {
    int max_modelview_depth, max_projection_depth, max_texture_depth;
    int max_texture_coords;      /* units with a texture matrix and coordinates */
    int max_texture_image_units; /* valid glActiveTexture units */
} lgl_limits;

typedef struct lgl_state {
    lgl_env env; /* env.modelview is filled from the stack at draw time */
    bool lighting;
    bool color_material;
    GLenum cm_face, cm_mode; /* glColorMaterial, GL enums */
    bool cull_face;
    GLenum cull_mode;
    bool color_sum;
    bool vertex_program; /* GL_VERTEX_PROGRAM_ARB enabled */
    GLuint glsl_program; /* glUseProgram */

    GLenum matrix_mode;
    lgl_mstack modelview, projection, texture[LGL_MAX_TEXTURE_UNITS];
    int active_texture; /* 0-based */
    int client_active_texture;

    float color[4], normal[3], secondary[4];
    float texcoord[LGL_MAX_TEXTURE_UNITS][4];
    lgl_attr_sizes sizes; /* Mesa's vertex sizes behind color and texcoord */

    lgl_client_array vertex_array, normal_array, color_array, secondary_array;
    lgl_client_array texcoord_array[LGL_MAX_TEXTURE_UNITS];
    bool edge_flag_array, fog_coord_array, index_array;

    bool in_begin;
    GLenum error; /* the latched error, GL_NO_ERROR when none */
    /* The backend's glGetError: GL keeps one error, the first, so an error
     * the backend already holds goes into the latch ahead of litgl's. */
    GLenum (*backend_error)(void);
    lgl_limits limits;
    unsigned texgen[LGL_MAX_TEXTURE_UNITS]; /* GL_TEXTURE_GEN_S..Q enables, bits 0..3 */
    double color_indexes[2][3]; /* glMaterial GL_COLOR_INDEXES, front and back: kept, unused in RGBA */

    /* glLockArraysEXT (src/api/arrays.c): litgl's emitter unlocks the
     * backend's arrays around the pointers it changes. */
    struct lgl_array_lock {
        bool locked;
        GLint first;
        GLsizei count;
    } array_lock;

    /* Buffer objects (src/api/buffers.c): the GL_ARRAY_BUFFER and
     * GL_ELEMENT_ARRAY_BUFFER bindings, and the array buffer each
     * gl*Pointer call captured (its pointer is then an offset into that
     * buffer).  All of it is client vertex-array state (glPushClientAttrib). */
    struct lgl_buffer_bindings {
        GLuint array, element;
        GLuint vertex, normal, color, secondary, fog_coord, edge_flag;
        GLuint texcoord[LGL_MAX_TEXTURE_UNITS];
    } buffer_binding;
    /* glFogCoordPointer and glEdgeFlagPointer, read by litgl for
     * glArrayElement and list compilation; `enabled` is unused (the enables
     * are fog_coord_array and edge_flag_array). */
    lgl_client_array fog_coord_pointer, edge_flag_pointer;
} lgl_state;

/* Construction with the GL defaults; limits come from the backend. */
bool lgl_state_init(lgl_state *s, const lgl_limits *limits);
void lgl_state_free(lgl_state *s);

/* The error latch: the first error is kept until glGetError reads it. */
void lgl_state_error(lgl_state *s, GLenum error);

/* Lighting (state/lighting.c). params holds four values; a single-value
 * call (glLightf, ...) passes (param, 0, 0, 0) for any pname, as Mesa
 * does. */
GLenum lgl_state_light(lgl_state *s, GLenum light, GLenum pname, const double *params);
GLenum lgl_state_light_model(lgl_state *s, GLenum pname, const double *params);
GLenum lgl_state_material(lgl_state *s, GLenum face, GLenum pname, const double *params);
GLenum lgl_state_color_material(lgl_state *s, GLenum face, GLenum mode);
/* Validation only, for glMaterial recorded between glBegin and glEnd. */
GLenum lgl_state_material_check(GLenum face, GLenum pname, const double *params);
GLenum lgl_state_get_light(const lgl_state *s, GLenum light, GLenum pname, double *out, int *n);
GLenum lgl_state_get_material(const lgl_state *s, GLenum face, GLenum pname, double *out, int *n);
/* The current colour becomes the colour-material parameter(s). */
void lgl_state_apply_color_material(lgl_state *s, const float color[4]);
/* How many values a light / light-model / material pname takes (0: unknown). */
int lgl_light_pname_size(GLenum pname);
int lgl_material_pname_size(GLenum pname);

/* Enables litgl tracks (state/enable.c).  Returns true if cap is one of
 * them (then *enabled or the state was updated). */
bool lgl_state_set_enable(lgl_state *s, GLenum cap, bool on);
bool lgl_state_is_enabled(const lgl_state *s, GLenum cap, bool *enabled);

/* Matrices (state/matrix.c).  m is column-major. */
lgl_mstack *lgl_state_current_stack(lgl_state *s, GLenum *err);
GLenum lgl_state_matrix_mode(lgl_state *s, GLenum mode);
GLenum lgl_state_load(lgl_state *s, const double m[16]);
GLenum lgl_state_mult(lgl_state *s, const double m[16]);
GLenum lgl_state_push(lgl_state *s);
GLenum lgl_state_pop(lgl_state *s);
GLenum lgl_state_active_texture(lgl_state *s, GLenum texture);
const double *lgl_state_modelview(const lgl_state *s);

void lgl_mat_identity(double m[16]);
void lgl_mat_mul(double out[16], const double a[16], const double b[16]);
void lgl_mat_transpose(double out[16], const double m[16]);
bool lgl_mat_rotate(double out[16], double angle_deg, double x, double y, double z);
void lgl_mat_translate(double out[16], double x, double y, double z);
void lgl_mat_scale(double out[16], double x, double y, double z);
GLenum lgl_mat_frustum(double out[16], double l, double r, double b, double t, double n, double f);
GLenum lgl_mat_ortho(double out[16], double l, double r, double b, double t, double n, double f);

/* Client arrays (state/arrays.c). */
lgl_client_array *lgl_state_array_for(lgl_state *s, GLenum cap);
GLenum lgl_state_client_state(lgl_state *s, GLenum cap, bool on);

#endif
