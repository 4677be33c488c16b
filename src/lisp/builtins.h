/* builtins.h — the core's own builtins (builtins.c): eval and macroexpansion, symbols,
 * multiple values, types (typep, type-of), conditions, documentation and describe, load and
 * require, time, gc and quit; and the start-up steps before the libraries (the well-known
 * symbols, the condition types, the standard streams and variables). */
#ifndef DESSIN_BUILTINS_H
#define DESSIN_BUILTINS_H

#include "lisp/lisp.h"

int lisp_typep(V v, V type);              /* (typep v 'type); the C tests' name for it */
V builtins_type_of(V v);                      /* (type-of v) */
V builtins_function_doc(V fn);                /* a function's docstring, or NIL */
V builtins_function_arglist(V fn);            /* its lambda list as help prints it, or NIL */
void builtins_describe_function(V out, V sym);   /* what (describe 'sym) prints about its function */

void builtins_boot(void);                 /* after symbols_init and eval_init: see above */
void builtins_mark_standard(void);        /* every symbol there so far is the language's */
void init_builtins(void);

#endif
