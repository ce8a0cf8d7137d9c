/* A display list's glBegin/glEnd blocks of plain vertex attributes,
 * replayed as ready vertex arrays once lit (dlist_block.c). */
#ifndef LITGL_DLIST_BLOCK_H
#define LITGL_DLIST_BLOCK_H

#include <stdbool.h>
#include <stddef.h>

struct lgl_context;
struct lgl_dlist;
typedef struct lgl_dl_block lgl_dl_block;
typedef struct lgl_dl_blocks lgl_dl_blocks;

/* At glEndList: the list's blocks (l->blocks; NULL when none). */
void lgl_dl_blocks_scan(struct lgl_dlist *l);
void lgl_dl_blocks_free(lgl_dl_blocks *bs);
/* The block whose glBegin record is at offset `at`, or NULL; *cursor
 * (start at 0) walks the blocks as replay walks the records. */
lgl_dl_block *lgl_dl_block_at(lgl_dl_blocks *bs, size_t *cursor, size_t at);
/* Replay the block (through its kept vertices, or its records, keeping
 * them) and return true; false: replay its records as any others. */
bool lgl_dl_block_run(struct lgl_context *c, const struct lgl_dlist *l, lgl_dl_block *b);
/* The offset of the block's glEnd record. */
size_t lgl_dl_block_last(const lgl_dl_block *b);

#endif
