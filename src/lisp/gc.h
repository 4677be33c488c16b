/* gc.h — the heap (gc.c): allocation of objects and of their raw data, and the precise,
 * non-moving mark-sweep collector. The rooting rule a builtin follows (GC_PROTECT) is in
 * lisp.h; this header is for the interpreter's own files.
 *
 * Conventions. Every allocation may collect, unless gc_inhibit is non-zero. A collection is
 * due when the bytes allocated since the last one (object cells, plus the raw data counted by
 * lisp_alloc_raw) exceed twice the live size of the last one (at least 8 MB). Objects never move: C pointers into them stay valid while they are reachable. */
#ifndef DESSIN_GC_H
#define DESSIN_GC_H

#include "lisp/lisp.h"

/* A new heap object of `size` bytes (header included), header initialised, rest zeroed. */
ObjHeader *lisp_alloc_object(ObjType type, size_t size);
/* malloc that counts toward the next collection and signals storage-condition on failure
 * (or at once for a request larger than the machine's memory). It never collects: callers
 * filling an object they are still building need not root it across this call. */
void *lisp_alloc_raw(size_t bytes);
size_t lisp_memory_limit(void);   /* bytes of physical memory: larger requests are refused */

extern int gc_inhibit;             /* > 0: no collection (start-up, interning) */
extern int gc_record;              /* while compiling: each new object is a root until done */

#endif
