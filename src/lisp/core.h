/* core.h — what the interpreter's own files share beyond lisp.h: the evaluator's data (the
 * value stack, compiled code nodes, closures) and its entry points for the other subsystems,
 * and the runtime headers almost every file needs (gc.h, control.h, symbols.h, streams.h, lists.h),
 * included here so a library file includes core.h and its own header. */
#ifndef DESSIN_CORE_H
#define DESSIN_CORE_H

#include "lisp/lisp.h"
#include "lisp/gc.h"
#include "lisp/control.h"
#include "lisp/symbols.h"
#include "lisp/streams.h"
#include "lisp/lists.h"

/* ---- the value stack: frames of compiled functions; scanned by the collector ---- */
extern V *vs_base, *vs_sp, *vs_limit;
extern V *call_stack;

/* ---- compiled code: a node is a heap object whose h.aux first slots are traced ---- */
typedef struct Node Node;
typedef V (*ExecFn)(Node *n, V *fp);
struct Node { ObjHeader h; ExecFn exec; V a[]; };
#define EXEC(node, fp) (((Node *)(node))->exec((Node *)(node), (fp)))
#define NODE(v) ((Node *)(v))

/* A closure: a compiled lambda (a Node of kind lambda) plus its captured boxes. */
typedef struct { ObjHeader h; V lambda; V env; V name; } Closure;
#define CLO(v) ((Closure *)(v))
enum { CLO_MACRO = 1 };

/* Internal heap objects (OT_INTERNAL) have their kind in h.flags. */
enum { IK_NODE = 1, IK_HASLOC = 2 /* has an entry in the location table */ };

/* ---- the evaluator (eval.c) ---- */
void eval_init(void);
void eval_record_alloc(V obj);
void eval_compile_state(int *level, size_t *nroots, int *record);
void eval_compile_unwind(int level, size_t nroots, int record);
void eval_mark_roots(void);
void eval_forget_location(void *node);
void eval_snapshot_location(void);
void eval_begin_toplevel(void);
int lisp_error_location(const char **file, int *line, int *col);
V lisp_macroexpand_1(V form, int *expanded);
V lisp_apply_list(V fn, V args);
int lisp_special_form_p(V sym);
const char *lisp_func_name_cstr(V fn);
V lisp_function_name(V fn);              /* a closure's or builtin's name symbol, or NIL */
V lisp_closure_lambda_list(V clo);

#endif
