/* image_module.h: between image.c and the image module (image_oiio.cpp,
 * liblitgl-image.so).  OpenImageIO brings some 250 shared libraries,
 * about half a CPU-second of dynamic linking at every process start, so
 * the tools load it only when they first read, write or compare an image
 * (most runs of litgl-conform, litgl-bench and the tests' drivers never
 * do).  The module exports one table; image.c checks its version. */
#ifndef TC_IMAGE_MODULE_H
#define TC_IMAGE_MODULE_H

#include "image.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TC_IMAGE_OPS_VERSION 1
#define TC_IMAGE_OPS tc_image_module_ops
#define TC_IMAGE_OPS_NAME "tc_image_module_ops"
#define TC_IMAGE_MODULE_FILE "liblitgl-image.so"

/* The functions of image.h but tc_image_free, which is free(). */
typedef struct tc_image_ops {
    int version;
    int (*write)(const char *path, const tc_image *img, int write_channels, tc_err *err);
    int (*read_rgba8)(const char *path, tc_image *out, tc_err *err);
    int (*compare)(const tc_image *a, const tc_image *b, int channels,
                   tc_image_stats *out, tc_err *err);
    int (*write_diff)(const char *path, const tc_image *a, const tc_image *b,
                      int channels, float gain, tc_err *err);
} tc_image_ops;

#ifdef __cplusplus
}
#endif

#endif
