/* gc.h — the heap (gc.c): allocation of objects and of their raw data, and the precise,
 * non-moving mark-sweep collector. The rooting rules a builtin follows (GC_PROTECT, the
 * root registry gc_add_root / gc_remove_root) are in lisp.h; this header is for the
 * interpreter's own files.
 *
 * Conventions. Every allocation may collect, unless gc_inhibit is non-zero. A collection is
 * due when the bytes allocated since the last one (object cells, plus the raw data counted by
 * lisp_alloc_raw and lisp_opaque_bytes) exceed twice the live size of the last one (at least
 * 8 MB). The live size counts each object's cell and the data it owns: a string's bytes, a
 * vector's items, a hash table's slots, an opaque object's declared bytes, a stream's buffer.
 * Objects never move: C pointers into them stay valid while they are reachable. */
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

/* Statistics, for (%gc-statistics) and the tests: collections so far, and the live size in
 * bytes the latest one found (as counted for the trigger, see above). */
size_t gc_collections(void);
size_t gc_live_bytes(void);

#endif
