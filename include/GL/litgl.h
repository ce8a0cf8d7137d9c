/* litgl.h: litgl's own controls, as GL-style entry points and enums.
 *
 * litgl is a libGL-style library: a program includes <GL/gl.h> as usual and
 * needs this header only to steer litgl itself (precision, bypass,
 * statistics).  Every name here starts with litgl / LITGL_.  The enums live
 * in a range the Khronos registry does not use.
 */
#ifndef LITGL_H
#define LITGL_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

/* litglParameteri / litglGetIntegerv parameters (per current context). */
#define LITGL_PRECISION 0x1F9001 /* LITGL_FAST, LITGL_FLOAT (default), LITGL_DOUBLE */
#define LITGL_BYPASS 0x1F9002    /* GL_TRUE: forward every call untouched, so the
                                    GL underneath lights (Mesa's own lighting) */

#define LITGL_SHADING 0x1F9003   /* LITGL_VERTEX (default: Mesa parity) or
                                    LITGL_ADAPTIVE (triangles refined, crack-free,
                                    until interpolation is within the tolerance) */
#define LITGL_TOLERANCE 0x1F9004 /* float, 8-bit levels, > 0; default 2 */
#define LITGL_REFINE_BUDGET 0x1F9005 /* float >= 0: vertices refinement may add to
                                        a draw, as a multiple of the draw's own;
                                        default 64 */

#define LITGL_FAST 0x1F9010
#define LITGL_FLOAT 0x1F9011
#define LITGL_DOUBLE 0x1F9012
#define LITGL_VERTEX 0x1F9013
#define LITGL_ADAPTIVE 0x1F9014

/* The specular model, a litgl extension (README, "Specular model"):
 * GL's Blinn f_i (n.h)^s, or Phong's f_i (r.v)^s with r the reflection of
 * the light direction about n.  Environment: LITGL_SPECULAR=blinn|phong. */
#define LITGL_SPECULAR 0x1F9006 /* LITGL_BLINN (default), LITGL_PHONG */
#define LITGL_BLINN 0x1F9015
#define LITGL_PHONG 0x1F9016

/* litglGetInteger64v statistics (process-wide totals since start). */
#define LITGL_LIT_VERTICES 0x1F9020    /* vertices lit by litgl's pipeline */
#define LITGL_LIT_DRAWS 0x1F9021       /* draws whose vertices litgl lit */
#define LITGL_FORWARDED_DRAWS 0x1F9022 /* draws forwarded unlit (lighting off,
                                          bypass, or a shader bound) */
#define LITGL_REFINED_VERTICES 0x1F9023 /* vertices adaptive shading added */

/* Set a control of the current context.  An unknown pname or value sets
 * GL_INVALID_ENUM, reported by glGetError like any GL error. */
GLAPI void APIENTRY litglParameteri(GLenum pname, GLint value);
GLAPI void APIENTRY litglGetIntegerv(GLenum pname, GLint *value);
GLAPI void APIENTRY litglGetInteger64v(GLenum pname, long long *value);
/* The float controls (LITGL_TOLERANCE, LITGL_REFINE_BUDGET; the others as
 * their enum values).  A value out of range sets GL_INVALID_VALUE and
 * changes nothing. */
GLAPI void APIENTRY litglParameterf(GLenum pname, GLfloat value);
GLAPI void APIENTRY litglGetFloatv(GLenum pname, GLfloat *value);

#ifdef __cplusplus
}
#endif

#endif
