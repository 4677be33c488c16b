/* printer.h — prin1 and princ text of every value, as SBCL prints it. The entry points are
 * lisp_print_to and lisp_print_to_string of lisp.h; this header adds the pieces other
 * printers (format's ~s, error messages) reuse. */
#ifndef DESSIN_PRINTER_H
#define DESSIN_PRINTER_H

#include "lisp/lisp.h"

/* Objects nested deeper than this (through cars) print as "..." instead of risking the C stack. */
#define PRINT_DEPTH_LIMIT 10000

/* A symbol's name, with |...| escaping when prin1 needs it (no package prefix). */
void print_symbol_name(StrBuf *out, const char *name, size_t len, int escape);

/* A list or a vector as the printer writes it ('X and #'F for (QUOTE X) and (FUNCTION F),
 * a dotted tail after " . "), each element written by elt(out, x, arg, depth + 1): prin1
 * and princ (arg: escape) and FORMAT's numbers in a radix (arg: the radix) share it. */
typedef void (*PrintElement)(StrBuf *out, V x, int arg, int depth);
void print_compound(StrBuf *out, V v, PrintElement elt, int arg, int depth);

/* The printer defines no builtins (print, prin1, princ are written on lisp_print_to with the
 * streams); this keeps the start-up list of init functions uniform. */
void init_printer(void);

#endif
