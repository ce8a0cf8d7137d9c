/* glPushAttrib / glPushClientAttrib: the part of each group litgl owns.
 * The backend keeps its own stacks for everything else (litgl forwards
 * the calls), so only litgl's copies are saved here. */
#ifndef LITGL_ATTRIB_H
#define LITGL_ATTRIB_H

#include "state.h"

#define LGL_MAX_ATTRIB_DEPTH 16

typedef struct lgl_attrib_level {
    GLbitfield mask;
    lgl_env env;
    bool lighting, color_material, cull_face, color_sum, vertex_program;
    GLenum cm_face, cm_mode, cull_mode, matrix_mode;
    float color[4], normal[3], secondary[4];
    float texcoord[LGL_MAX_TEXTURE_UNITS][4];
    int active_texture;
    unsigned texgen[LGL_MAX_TEXTURE_UNITS];
    GLuint list_base;
    double color_indexes[2][3];
} lgl_attrib_level;

/* GL_CLIENT_VERTEX_ARRAY_BIT as GL 1.5's table 6.8 has it: the arrays,
 * the client active texture, the array and element buffer bindings and
 * the buffer each array captured; with EXT_compiled_vertex_array's lock
 * (its state is in the same group).  The pixel-store group is all the
 * backend's. */
typedef struct lgl_client_level {
    GLbitfield mask;
    lgl_client_array vertex_array, normal_array, color_array, secondary_array;
    lgl_client_array texcoord_array[LGL_MAX_TEXTURE_UNITS];
    lgl_client_array fog_coord_pointer, edge_flag_pointer;
    bool edge_flag_array, fog_coord_array, index_array;
    int client_active_texture;
    struct lgl_buffer_bindings buffer_binding;
    struct lgl_array_lock array_lock;
} lgl_client_level;

typedef struct lgl_attrib_stacks {
    lgl_attrib_level server[LGL_MAX_ATTRIB_DEPTH];
    lgl_client_level client[LGL_MAX_ATTRIB_DEPTH];
    int server_depth, client_depth;
    int max_server, max_client; /* the backend's limits, at most LGL_MAX_ATTRIB_DEPTH */
} lgl_attrib_stacks;

/* list_base is litgl's glListBase, saved and restored with GL_LIST_BIT. */
GLenum lgl_attrib_push(lgl_attrib_stacks *a, const lgl_state *s, GLbitfield mask, GLuint list_base);
GLenum lgl_attrib_pop(lgl_attrib_stacks *a, lgl_state *s, GLuint *list_base);
GLenum lgl_client_attrib_push(lgl_attrib_stacks *a, const lgl_state *s, GLbitfield mask);
GLenum lgl_client_attrib_pop(lgl_attrib_stacks *a, lgl_state *s);

#endif
