/* pprint.h — the pretty printer: the layout of lists and vectors under *print-pretty*, with
 * lines broken and indented as SBCL's pretty printer does for a given right margin and
 * starting column. */
#ifndef DESSIN_PPRINT_H
#define DESSIN_PPRINT_H

#include "lisp/lisp.h"

/* Whether *print-pretty* is true now. */
int pp_enabled(void);

/* The text prin1 (escape) or princ writes for v on a stream whose column is column: pretty
 * printed when *print-pretty* is true and v can break, flat as lisp_print_to otherwise. */
void pp_print_at(StrBuf *out, V v, int escape, int column);

/* Whether the text of v depends on the column it starts at (so a caller must know it). */
int pp_needs_column(V v);

/* As pp_print_at, with the pretty printing chosen by pretty (as WRITE's :pretty). */
void pp_print_mode(StrBuf *out, V v, int escape, int column, int pretty);

/* Defines *print-pretty*, *print-right-margin* and *print-miser-width*. */
void init_pprint(void);

#endif
