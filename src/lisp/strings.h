/* strings.h — characters, strings and the vector side of sequences (strings.c): comparison
 * with CL's mismatch-index results, case conversion and trimming, char predicates,
 * make-array/vector/aref/elt, concatenate, coerce and map with their result types, and
 * write-to-string. Strings are bytes (String in lisp.h); characters are codes 0-255. */
#ifndef DESSIN_STRINGS_H
#define DESSIN_STRINGS_H

void init_strings(void);

#endif
