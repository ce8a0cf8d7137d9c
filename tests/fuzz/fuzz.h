/* The GL front fuzzer: one seeded generator, one executor, compiled twice
 * (fuzz-exec-litgl linked to litgl ahead of OSMesa, fuzz-exec-mesa linked
 * to OSMesa alone), and a driver (fuzz-run) that runs both on the same
 * sequence and compares what they observe. */
#ifndef LITGL_FUZZ_H
#define LITGL_FUZZ_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stddef.h>

/* The framebuffer every sequence draws into. */
enum { FZ_W = 64, FZ_H = 64 };
/* The feedback and selection buffers are one static array each, so that
 * the executor can read back whichever the GL is writing into. */
enum { FZ_FEEDBACK_MAX = 1024, FZ_SELECT_MAX = 512 };

/* One GL call with its arguments: integers, doubles and one blob (an array
 * it points at, built by the generator and owned by the call). */
typedef struct fz_call {
    int op;
    int64_t i[10];
    double f[16];
    size_t len;
    unsigned char *blob;
} fz_call;

typedef struct fz_seq {
    fz_call *call;
    size_t n, cap;
} fz_seq;

/* The sequence of a seed: `calls` calls (a block is never cut, so there
 * can be a few more). */
void fz_generate(fz_seq *s, uint64_t seed, size_t calls);
void fz_seq_free(fz_seq *s);

/* What an executor observes, in order: an error code, a query's answer, a
 * feedback or selection buffer, the framebuffer.  Values are doubles; each
 * kind has its own comparison. */
enum fz_kind {
    FZ_OBS_ERROR = 1, /* exact */
    FZ_OBS_INT,       /* exact */
    FZ_OBS_FLOAT,     /* within the colour tolerance (lit colours differ) */
    FZ_OBS_PIXELS,    /* 8-bit levels, within FZ_PIXEL_TOLERANCE */
};
/* Per-vertex colours are within 2/255 of Mesa's (lighting.md); a pixel
 * interpolates them and rounds once more. */
#define FZ_PIXEL_TOLERANCE 3
#define FZ_COLOR_TOLERANCE (2.5 / 255.0)

typedef struct fz_obs_header {
    int32_t call, kind, n, pad;
} fz_obs_header;

/* Execute the calls whose keep[] flag is set (all if keep is NULL),
 * writing observations to obs (may be NULL), or, with emit set, write a
 * standalone C program doing the same to emit instead. */
void fz_execute(const fz_seq *s, const unsigned char *keep, FILE *obs, FILE *emit);

/* Names for messages and reproducers. */
const char *fz_op_name(int op);

#endif
