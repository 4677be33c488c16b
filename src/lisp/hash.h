/* hash.h — hash tables (hash.c): make-hash-table with eq, eql, equal and equalp tests,
 * gethash, remhash, maphash, clrhash, ... The entries are kept in insertion order (as SBCL
 * keeps its pairs, so maphash visits them in SBCL's order, freed slots reused last-freed
 * first) with an open-addressing index over them; HashTable itself is in lisp.h. */
#ifndef DESSIN_HASH_H
#define DESSIN_HASH_H

void init_hash(void);

#endif
