/* node.h — the contract between the compiler (compile.c) and the executor (exec.c): the
 * layout of compiled code, the exec function each kind of node is built with, and what each
 * side calls in the other. The compiler builds every node with its exec function; the only
 * later change is a variable reference turning into a box access (exec_lref -> exec_bref,
 * exec_lset -> exec_bset) when the scope ends and a closure turned out to capture it.
 * Besides those two files only the collector looks inside a node (it traces the slots). */
#ifndef DESSIN_NODE_H
#define DESSIN_NODE_H

#include "lisp/core.h"
#include "lisp/eval.h"

/* A node: a heap object (OT_INTERNAL) holding its exec function and h.aux slots a[], all
 * traced by the collector (values, sub-nodes, small integers as fixnums). h.flags belong to
 * the exec function: a frame slot (flags >> 1), a boxed bit, a kind. A node runs against
 * FP, its function's frame on the value stack; fp[-1] is the closure running. */
typedef struct Node Node;
typedef V (*ExecFn)(Node *n, V *fp);
struct Node { ObjHeader h; ExecFn exec; V a[]; };
#define EXEC(node, fp) (((Node *)(node))->exec((Node *)(node), (fp)))
#define NODE(v) ((Node *)(v))
#define NI(n, i) FIXNUM_VAL((n)->a[i])   /* a small integer slot */

#define VS_NEED(n) do { if (vs_sp + (n) >= vs_limit) lisp_stack_overflow(); } while (0)

/* A call node (exec_callg, exec_callf, an open-coded primitive) ends with CALL_LOC_SLOTS
 * slots saying where the reader found its form: the file's number (compile_file_name) and
 * line << 31 | column, both fixnums, or NIL when the form was not read from a file. */
enum { CALL_LOC_SLOTS = 2 };

/* A compiled lambda: a data node (exec_data) that exec_closure turns into closures. */
typedef struct {
    ObjHeader h;            /* flags: LF_* */
    ExecFn exec;
    V body;                 /* the node of the body */
    V name, doc, arglist;   /* name symbol or NIL, docstring or NIL, lambda list as written */
    V params;               /* parameter records (below), NIL for a simple lambda list */
    V boxed;                /* frame slots of captured parameters, to box on entry */
    V freesrc;              /* vector: where each captured box comes from, or NIL */
    V nreq, nslots;         /* required parameters, frame size (fixnums) */
} LambdaNode;
#define LAMBDA_FIELDS 9
_Static_assert(sizeof(LambdaNode) == sizeof(Node) + LAMBDA_FIELDS * sizeof(V),
               "LAMBDA_FIELDS counts the slots of a LambdaNode");
enum { LF_SIMPLE = 1 /* required parameters only, none special */, LF_ALLOW_OTHER = 2 };
#define LN(v) ((LambdaNode *)(v))

/* A parameter record: a data node of PR_N slots, one per parameter of a lambda list or
 * destructuring pattern. PR_KIND is a P_*; PR_SVAR the supplied-p slot or -1; PR_BOXED and
 * PR_SVBOXED are T when a closure captures the variable; PR_SUB a nested pattern's records
 * and PR_LFLAGS its LF_* flags; PR_SPECIAL the symbol when the variable is special. */
enum { P_REQ, P_OPT, P_REST, P_KEY, P_AUX, P_WHOLE };
enum { PR_KIND, PR_SLOT, PR_INIT, PR_SVAR, PR_KEYSYM, PR_BOXED, PR_SVBOXED, PR_SUB, PR_SPECIAL,
       PR_LFLAGS, PR_N };

/* ---- exec functions (exec.c); the layout of each node is written beside its function ---- */
V exec_data(Node *n, V *fp);     /* a data node (lambda, parameter record): never run as code */
V exec_const(Node *n, V *fp);
V exec_lref(Node *n, V *fp);
V exec_bref(Node *n, V *fp);
V exec_fref(Node *n, V *fp);
V exec_gref(Node *n, V *fp);
V exec_lset(Node *n, V *fp);
V exec_bset(Node *n, V *fp);
V exec_fset(Node *n, V *fp);
V exec_gset(Node *n, V *fp);
V exec_sv(Node *n, V *fp);
V exec_if(Node *n, V *fp);
V exec_progn(Node *n, V *fp);
V exec_and(Node *n, V *fp);
V exec_or(Node *n, V *fp);
V exec_let(Node *n, V *fp);
V exec_letstar(Node *n, V *fp);
V exec_closure(Node *n, V *fp);
V exec_callg(Node *n, V *fp);
V exec_callf(Node *n, V *fp);
V exec_gfunction(Node *n, V *fp);
V exec_block(Node *n, V *fp);
V exec_return_from(Node *n, V *fp);
V exec_tagbody(Node *n, V *fp);
V exec_go(Node *n, V *fp);
V exec_catch(Node *n, V *fp);
V exec_throw(Node *n, V *fp);
V exec_unwind_protect(Node *n, V *fp);
V exec_handler_case(Node *n, V *fp);
V exec_mvlist(Node *n, V *fp);
V exec_mvcall(Node *n, V *fp);
V exec_mvprog1(Node *n, V *fp);
V exec_mvbind(Node *n, V *fp);
V exec_loop(Node *n, V *fp);
V exec_defun(Node *n, V *fp);
V exec_defmacro(Node *n, V *fp);
V exec_defvar(Node *n, V *fp);
V exec_destructure(Node *n, V *fp);

/* ---- what the compiler asks of the executor (exec.c) ---- */
ExecFn exec_open_coded(const char *name, int argc);   /* NULL: not open-coded */
V exec_apply_closure(V clo, int argc, V *args);       /* args on the value stack, args[-1] free */

/* ---- what the executor asks of the compiler (compile.c) ---- */
V compile_toplevel(V form, int *nslots);   /* the code of FORM, and its frame size */
void compile_init(void);                   /* the special forms' symbols */
void compile_mark_roots(void);             /* the values a running compile holds */
const char *compile_file_name(int id);     /* a call node's file, by number */

#endif
