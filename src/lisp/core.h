/* core.h — what the interpreter's own files share beyond lisp.h: the dynamic state saved by
 * every non-local exit point, closures, and the well-known symbols. The evaluator's own
 * interface is eval.h, the layout of compiled code node.h. Library files (lists, streams,
 * ...) may use it too. */
#ifndef DESSIN_CORE_H
#define DESSIN_CORE_H

#include "lisp.h"
#include <setjmp.h>

/* A closure: a compiled lambda (a LambdaNode, node.h) plus its captured boxes. */
typedef struct { ObjHeader h; V lambda; V env; V name; } Closure;
#define CLO(v) ((Closure *)(v))
enum { CLO_MACRO = 1 };

/* ---- dynamic state and non-local exits ---- */
typedef enum { FR_CATCH, FR_BLOCK, FR_TAGBODY, FR_UNWIND, FR_HANDLER, FR_TOPLEVEL } FrameKind;
typedef struct ExitFrame {
    jmp_buf jb;
    struct ExitFrame *prev;
    FrameKind kind;
    V tag;                 /* catch tag, block/tagbody identity, handler-case clause types */
    V *sp;                 /* saved value-stack top */
    size_t roots;          /* saved gc_root_top */
    size_t specials;       /* saved special-binding depth */
    size_t cleanups;       /* saved cleanup-stack depth (lisp.h): a jump here runs those above */
    int depth;             /* saved call depth */
    int inhibit;           /* saved gc inhibit count */
    V result;              /* value carried by the jump */
    int index;             /* tagbody: tag index; handler: clause index */
    struct ExitFrame *target;   /* unwind-protect: where the interrupted jump was going */
    V trace;               /* saved backtrace list */
    int clevel;            /* saved compile nesting, compile roots and recording (eval.h) */
    size_t croots;
    int crecord;
} ExitFrame;
extern ExitFrame *exit_top;
void frame_push(ExitFrame *f, FrameKind kind, V tag);
void frame_pop(ExitFrame *f);
/* After setjmp returned non-zero: restore the state saved in f (also pops frames above). */
void frame_restore(ExitFrame *f);
_Noreturn void unwind_to(ExitFrame *target, V value);
extern V last_condition;   /* the condition that reached an FR_TOPLEVEL or handler frame */
extern V handler_condition;   /* the condition a handler-case clause is running for */

/* special bindings */
void special_bind(V sym, V value);
void special_unbind_to(size_t depth);
extern size_t special_top;

/* call depth and C stack guard */
extern int call_depth;
extern char *cstack_limit;
_Noreturn void lisp_stack_overflow(void);
#define CHECK_CSTACK() do { char probe_; if (&probe_ < cstack_limit) lisp_stack_overflow(); } while (0)

/* the one Ctrl-C flag of the program (base/interrupt.h), which the kernel polls too */
#include "base/interrupt.h"
#define lisp_interrupted interrupt_flag
void lisp_check_interrupt(void);

/* GC internals */
size_t lisp_memory_limit(void);   /* bytes of physical memory: larger requests are refused */
extern int gc_inhibit;
extern int gc_record;              /* while compiling: each new object is a root until done */
void gc_mark_frames(void);

/* ---- symbols the core uses ---- */
extern V S_QUOTE, S_FUNCTION, S_LAMBDA, S_AND_OPTIONAL, S_AND_REST, S_AND_KEY, S_AND_AUX,
    S_AND_BODY, S_AND_WHOLE, S_AND_ENVIRONMENT, S_AND_ALLOW, S_DECLARE, S_STDOUT_VAR,
    S_STDERR_VAR, S_ERROR, S_CONDITION, S_BACKQUOTE_DUMMY, S_SETF, S_LIST, S_APPEND,
    S_LISTSTAR, S_STANDARD_INPUT, S_LOAD_PATHNAME, S_ARGS, S_STAR1, S_STAR2, S_STAR3,
    S_FORMAT, S_OTHERWISE, S_KEY_INITIAL, S_DOCUMENTATION;
V sym_of(const char *name);     /* intern, cached at init */

/* ---- streams ---- */
enum { ST_FILE_OUT = 1, ST_FILE_IN, ST_STRING_OUT, ST_STRING_IN };
typedef struct {
    ObjHeader h;           /* flags: stream kind */
    FILE *fp;              /* file streams */
    StrBuf buf;            /* string output buffer, or string input text */
    size_t pos;            /* input position in buf */
    int column;            /* output column, for fresh-line */
    int owns_fp;           /* close fp when collected or closed */
    V name;                /* file name string, or NIL */
} Stream;
#define STREAM(v) ((Stream *)(v))
#define IS_STREAM(v) (IS_PTR(v) && OBJ(v)->type == OT_STREAM)
void files_stream_freed(Stream *s);   /* an unclosed WITH-OPEN-FILE stream: drop its temporary */

/* ---- conditions ---- */
typedef struct { ObjHeader h; V type; V message; V initargs; } Condition;
#define COND(v) ((Condition *)(v))
int condition_typep(V ctype_sym, V want_sym);   /* subtype test on the condition hierarchy */

/* ---- misc shared helpers ---- */
V list_reverse_in_place(V l);
int lisp_typep(V v, V type);
V lisp_type_of(V v);
void io_init_streams(void);
void backtrace_push(V name);
extern V backtrace_list;
int lisp_run_toplevel_form(V form, V *result);
void lisp_print_values(V r);   /* prin1 each value of the last form on its own line */

#endif
