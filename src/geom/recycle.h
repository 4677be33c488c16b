/* recycle.h — large arrays kept for reuse. A large subdivision writes hundreds of megabytes
 * of fresh memory, and fresh memory costs a page fault per 4 KiB page, which on a virtual
 * machine takes longer than computing what goes in it. So the kernel keeps the large
 * blocks that mesh_free and topology_free release (up to a limit) and hands them to the
 * next large allocation of the subdivision step: repeated subdivision (posing, animation,
 * a benchmark loop) then writes into memory that is already mapped.
 *
 * The blocks are ordinary malloc blocks: a block from recycle_alloc may be freed with free
 * or resized with realloc like any other. Blocks under 1 MiB are never kept. Where the C
 * library cannot tell a block's size (anything but glibc), nothing is kept. */
#ifndef DESSIN_RECYCLE_H
#define DESSIN_RECYCLE_H

#include <stddef.h>

/* A block of at least `bytes`: the smallest kept block that is big enough and at most twice
 * as big, or else a new one from malloc. NULL when out of memory. *reused (if not NULL)
 * says whether the block was a kept one, its pages already mapped. */
void  *recycle_alloc(size_t bytes, int *reused);

/* Releases p (NULL is fine): kept if it is large and the limit allows, else freed. When the
 * kept blocks would pass the limit, the oldest go first. */
void   recycle_free(void *p);

/* Maps the pages of a fresh large block at once (MADV_POPULATE_WRITE where the kernel has
 * it), which costs about a fifth of taking their faults one by one on first touch; the
 * contents are unchanged. Small blocks are left alone. */
void   recycle_prefault(void *p, size_t bytes);

/* Bytes kept now; the limit on them (default 1 GiB; 0 keeps nothing and frees what is
 * kept); freeing everything kept. */
size_t recycle_kept(void);
void   recycle_set_limit(size_t bytes);
void   recycle_trim(void);

#endif
