/* symbols.h — the symbol tables (symbols.c) and the well-known symbols the core uses.
 *
 * Conventions. There is one package, CL-USER, and the keywords; lisp_intern (lisp.h) takes
 * the name as given, so callers pass upper case. Interned symbols are never collected (the
 * tables are roots). The S_* symbols are interned at start-up (builtins.c, io.c) before any
 * library starts. */
#ifndef DESSIN_SYMBOLS_H
#define DESSIN_SYMBOLS_H

#include "lisp/lisp.h"

V symbols_intern_n(const char *name, size_t n);
V symbols_keyword_n(const char *name, size_t n);
V lisp_make_symbol(V name);              /* uninterned; the caller sets SYM_UNINTERNED
                                            (the evaluator's name for it) */
size_t symbols_count(int keywords);      /* interned symbols (keywords: the keyword table) */
void symbols_each(void (*fn)(V sym, void *ctx), void *ctx);   /* every CL-USER symbol */
void symbols_mark(void);                 /* for the collector */
void symbols_init(void);                 /* NIL and T; first thing at start-up */

extern V S_QUOTE, S_FUNCTION, S_LAMBDA, S_AND_OPTIONAL, S_AND_REST, S_AND_KEY, S_AND_AUX,
    S_AND_BODY, S_AND_WHOLE, S_AND_ENVIRONMENT, S_AND_ALLOW, S_DECLARE, S_STDOUT_VAR,
    S_STDERR_VAR, S_ERROR, S_CONDITION, S_SETF, S_LIST, S_APPEND,
    S_LISTSTAR, S_STANDARD_INPUT, S_LOAD_PATHNAME, S_ARGS, S_STAR1, S_STAR2, S_STAR3,
    S_FORMAT, S_OTHERWISE, S_DOCUMENTATION;

#endif
