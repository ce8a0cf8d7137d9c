/* The sizes the registry leaves to a GL rule (len="COMPSIZE(...)"): values
 * per pname, glCallLists names, evaluator control points, pixel images
 * under the unpack pixel-store state. */
#include <stdint.h>

#include "api.h"
#include "dlist.h"

static size_t values_per_pname(unsigned command, long pname)
{
    switch (command) {
    case LGL_GL_Lightfv: case LGL_GL_Lightiv: case LGL_GL_LightModelfv: case LGL_GL_LightModeliv: {
        int n = lgl_light_pname_size((GLenum)pname);
        return n ? (size_t)n : 1;
    }
    case LGL_GL_Materialfv: case LGL_GL_Materialiv: {
        int n = lgl_material_pname_size((GLenum)pname);
        return n ? (size_t)n : 1;
    }
    case LGL_GL_Fogfv: case LGL_GL_Fogiv:
        return pname == GL_FOG_COLOR ? 4 : 1;
    case LGL_GL_TexEnvfv: case LGL_GL_TexEnviv:
        return pname == GL_TEXTURE_ENV_COLOR ? 4 : 1;
    case LGL_GL_TexGendv: case LGL_GL_TexGenfv: case LGL_GL_TexGeniv:
        return pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE ? 4 : 1;
    case LGL_GL_TexParameterfv: case LGL_GL_TexParameteriv:
        return pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_SWIZZLE_RGBA ? 4 : 1;
    case LGL_GL_PointParameterfv: case LGL_GL_PointParameteriv:
        return pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1;
    case LGL_GL_TexParameterIiv: case LGL_GL_TexParameterIuiv:
    case LGL_GL_SamplerParameteriv: case LGL_GL_SamplerParameterfv:
    case LGL_GL_SamplerParameterIiv: case LGL_GL_SamplerParameterIuiv:
    case LGL_GL_TextureParameterfvEXT: case LGL_GL_TextureParameterivEXT:
    case LGL_GL_TextureParameterIivEXT: case LGL_GL_TextureParameterIuivEXT:
    case LGL_GL_MultiTexParameterfvEXT: case LGL_GL_MultiTexParameterivEXT:
    case LGL_GL_MultiTexParameterIivEXT: case LGL_GL_MultiTexParameterIuivEXT:
        return pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_SWIZZLE_RGBA ? 4 : 1;
    case LGL_GL_MultiTexEnvfvEXT: case LGL_GL_MultiTexEnvivEXT:
        return pname == GL_TEXTURE_ENV_COLOR ? 4 : 1;
    case LGL_GL_ClearBufferiv: case LGL_GL_ClearBufferuiv: case LGL_GL_ClearBufferfv:
        return pname == GL_COLOR ? 4 : 1; /* args[0] is the buffer */
    case LGL_GL_PatchParameterfv:
        return pname == GL_PATCH_DEFAULT_OUTER_LEVEL ? 4 : 2;
    default:
        return 1;
    }
}

static size_t element_size(unsigned command)
{
    switch (command) {
    case LGL_GL_TexGendv: case LGL_GL_Map1d: case LGL_GL_Map2d: return sizeof(GLdouble);
    default: return 4; /* GLfloat or GLint */
    }
}

static size_t list_name_size(long type)
{
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: return 2;
    case GL_3_BYTES: return 3;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: return 4;
    default: return 0;
    }
}

/* Values per control point of an evaluator target. */
static size_t map_components(long target)
{
    switch (target) {
    case GL_MAP1_INDEX: case GL_MAP2_INDEX: case GL_MAP1_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_1: return 1;
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: return 2;
    case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: case GL_MAP1_NORMAL: case GL_MAP2_NORMAL:
    case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3: return 3;
    case GL_MAP1_VERTEX_4: case GL_MAP2_VERTEX_4: case GL_MAP1_COLOR_4: case GL_MAP2_COLOR_4:
    case GL_MAP1_TEXTURE_COORD_4: case GL_MAP2_TEXTURE_COORD_4: return 4;
    default: return 0;
    }
}

static size_t format_components(long format)
{
    switch (format) {
    case GL_RG: case GL_RG_INTEGER: case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: case GL_BGR: case GL_RGB_INTEGER: case GL_BGR_INTEGER: return 3;
    case GL_RGBA: case GL_BGRA: case GL_RGBA_INTEGER: case GL_BGRA_INTEGER: return 4;
    default: return 1; /* index, stencil, depth, one channel, luminance */
    }
}

/* Bytes of one element, and whether it packs a whole pixel. */
static size_t type_size(long type, bool *packed)
{
    *packed = true;
    switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV:
        return 2;
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2:
    case GL_UNSIGNED_INT_2_10_10_10_REV: case GL_UNSIGNED_INT_24_8: case GL_UNSIGNED_INT_10F_11F_11F_REV:
    case GL_UNSIGNED_INT_5_9_9_9_REV:
        return 4;
    default:
        break;
    }
    *packed = false;
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_HALF_FLOAT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    default: return 0;
    }
}

/* The bytes an image of w x h x d occupies in client memory under the
 * current unpack state (OpenGL 2.1, 3.6.4 "Unpacking"). */
static size_t image_bytes(lgl_context *c, long format, long type, long w, long h, long d)
{
    if (w <= 0 || h <= 0 || d <= 0 || lgl_dl_backend_in_begin(c))
        return 0;
    /* An unpack buffer is unbound while the command is recorded (the data
     * is read from it into client memory: lgl_dl_unpack_read). */
    GLint row_length = 0, skip_rows = 0, skip_pixels = 0, alignment = 4, image_height = 0, skip_images = 0;
    const lgl_gl_table *gl = &c->gl;
    gl->GetIntegerv(GL_UNPACK_ROW_LENGTH, &row_length);
    gl->GetIntegerv(GL_UNPACK_SKIP_ROWS, &skip_rows);
    gl->GetIntegerv(GL_UNPACK_SKIP_PIXELS, &skip_pixels);
    gl->GetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
    gl->GetIntegerv(GL_UNPACK_IMAGE_HEIGHT, &image_height);
    gl->GetIntegerv(GL_UNPACK_SKIP_IMAGES, &skip_images);
    size_t a = alignment > 0 ? (size_t)alignment : 1;
    size_t l = row_length > 0 ? (size_t)row_length : (size_t)w;
    size_t rows = (size_t)(image_height > 0 ? image_height : h);
    if (type == GL_BITMAP) {
        size_t row_bytes = ((l + 7) / 8 + a - 1) / a * a;
        return ((size_t)skip_rows + (size_t)h - 1) * row_bytes + ((size_t)skip_pixels + (size_t)w + 7) / 8;
    }
    bool packed;
    size_t s = type_size(type, &packed);
    if (s == 0)
        return 0;
    size_t n = packed ? 1 : format_components(format);
    size_t row_bytes = s >= a ? n * l * s : (s * n * l + a - 1) / a * a;
    size_t image = rows * row_bytes;
    return ((size_t)skip_images + (size_t)d - 1) * image + ((size_t)skip_rows + (size_t)h - 1) * row_bytes +
           ((size_t)skip_pixels + (size_t)w) * n * s;
}

/* An evaluator order above GL_MAX_EVAL_ORDER: GL_INVALID_VALUE at once,
 * while the list is compiled, since copying `order` control points from
 * an array sized for a valid map would read past it (Mesa alone does and
 * crashes).  The command is still recorded, with no points, and raises
 * the error again when the list is executed, as GL does for a bad order. */
static bool order_too_high(lgl_context *c, long order)
{
    GLint max = 0;
    c->gl.GetIntegerv(GL_MAX_EVAL_ORDER, &max);
    if (max <= 0 || order <= max)
        return false;
    lgl_state_error(&c->st, GL_INVALID_VALUE);
    return true;
}

size_t lgl_dl_compsize(lgl_context *c, unsigned command, unsigned param, const long *a)
{
    (void)param;
    switch (command) {
    case LGL_GL_CallLists:
        return a[0] > 0 ? (size_t)a[0] * list_name_size(a[1]) : 0;
    case LGL_GL_Map1d: case LGL_GL_Map1f: {
        size_t k = map_components(a[0]);
        if (!k || a[1] < (long)k || a[2] < 1 || order_too_high(c, a[2]))
            return 0; /* an error at execution: nothing to copy */
        return ((size_t)(a[2] - 1) * (size_t)a[1] + k) * element_size(command);
    }
    case LGL_GL_Map2d: case LGL_GL_Map2f: {
        size_t k = map_components(a[0]);
        if (!k || a[1] < (long)k || a[3] < (long)k || a[2] < 1 || a[4] < 1 || order_too_high(c, a[2]) ||
            order_too_high(c, a[4]))
            return 0;
        return ((size_t)(a[2] - 1) * (size_t)a[1] + (size_t)(a[4] - 1) * (size_t)a[3] + k) * element_size(command);
    }
    case LGL_GL_TexImage1D: case LGL_GL_TexSubImage1D:
    case LGL_GL_TextureImage1DEXT: case LGL_GL_TextureSubImage1DEXT:
    case LGL_GL_MultiTexImage1DEXT: case LGL_GL_MultiTexSubImage1DEXT:
        return image_bytes(c, a[0], a[1], a[2], 1, 1);
    case LGL_GL_TexImage2D: case LGL_GL_TexSubImage2D: case LGL_GL_DrawPixels:
    case LGL_GL_TextureImage2DEXT: case LGL_GL_TextureSubImage2DEXT:
    case LGL_GL_MultiTexImage2DEXT: case LGL_GL_MultiTexSubImage2DEXT:
        return image_bytes(c, a[0], a[1], a[2], a[3], 1);
    case LGL_GL_TexImage3D: case LGL_GL_TexSubImage3D:
    case LGL_GL_TextureImage3DEXT: case LGL_GL_TextureSubImage3DEXT:
    case LGL_GL_MultiTexImage3DEXT: case LGL_GL_MultiTexSubImage3DEXT:
        return image_bytes(c, a[0], a[1], a[2], a[3], a[4]);
    case LGL_GL_Bitmap:
        return image_bytes(c, GL_COLOR_INDEX, GL_BITMAP, a[0], a[1], 1);
    case LGL_GL_PolygonStipple:
        return image_bytes(c, GL_COLOR_INDEX, GL_BITMAP, 32, 32, 1);
    case LGL_GL_ViewportArrayv: case LGL_GL_ScissorArrayv: /* count rectangles */
        return a[0] > 0 ? (size_t)a[0] * 4 * 4 : 0;
    case LGL_GL_DepthRangeArrayv: /* count pairs of doubles */
        return a[0] > 0 ? (size_t)a[0] * 2 * sizeof(GLdouble) : 0;
    default:
        return values_per_pname(command, a[0]) * element_size(command);
    }
}
