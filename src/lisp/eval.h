/* eval.h — the evaluator as the rest of the interpreter sees it: the value stack and the
 * call stack it runs on, the compile state every exit frame saves and restores, the location
 * of the call an error came from, macroexpansion and the special operators. compile.c (the
 * pre-pass) and exec.c (the executor) implement it; node.h is the contract between those
 * two. Functions are eval_*; the value stack keeps its vs_ names. */
#ifndef DESSIN_EVAL_H
#define DESSIN_EVAL_H

#include "lisp/lisp.h"

/* The value stack: the frames of compiled functions, scanned by the collector. */
extern V *vs_base, *vs_sp, *vs_limit;
/* The closures being called, innermost at call_depth - 1 (for backtraces). */
extern V *eval_call_stack;

void eval_init(void);          /* the stacks and the special forms, before any evaluation */
void eval_mark_roots(void);    /* for the collector: the call stack and the compiler's values */

/* While compiling, every new object is recorded as a root (gc_record) until the code is
 * done; an exit frame saves the compile state and restores it, which frees what the
 * compiles abandoned by the jump held. */
void eval_record_alloc(V obj);
void eval_compile_state(int *level, size_t *nroots, int *record);
void eval_compile_unwind(int level, size_t nroots, int record);

/* Where an error came from: the innermost call running that the reader located. */
void eval_begin_toplevel(void);        /* a new top-level form: forget earlier calls */
void eval_snapshot_location(void);     /* an error is signalled: keep its call's location */
int eval_error_location(const char **file, int *line, int *col);   /* 0 when unknown */

V eval_macroexpand_1(V form, int *expanded);
int eval_special_form_p(V sym);
const char *eval_function_name_cstr(V fn);   /* a closure's or builtin's name, or NULL */
V eval_closure_lambda_list(V clo);           /* as written (a macro's as in defmacro) */
V eval_closure_doc(V clo);                   /* its docstring, or NIL */

#endif
