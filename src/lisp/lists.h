/* lists.h — conses and the basic list functions (lists.c): the car/cdr family, list, append,
 * reverse, nth, mapcar, the type predicates, eq/eql/equal/equalp, funcall and apply. The list
 * functions that match with :test/:key are in conses.c (sequences.h). */
#ifndef DESSIN_LISTS_H
#define DESSIN_LISTS_H

#include "lisp/lisp.h"

V list_reverse_in_place(V l);   /* nreverse of a proper list */
void init_lists(void);

#endif
