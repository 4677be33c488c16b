/* control.h — the dynamic state and non-local exits (control.c, protect.c): exit frames
 * (catch, block, tagbody, unwind-protect, handlers, the top level), special bindings, the call
 * depth and the C stack guard, Ctrl-C, and conditions with their type hierarchy. The error
 * functions a builtin calls (lisp_error, lisp_type_error, ...) are in lisp.h.
 *
 * Conventions. Every non-local exit is a longjmp to an ExitFrame pushed by frame_push on the
 * C stack of its owner. The frame saves what a jump must restore: the value-stack top, the C
 * root stack top (gc_root_top), the special-binding depth, the cleanup-stack depth, the call depth, gc_inhibit, the
 * backtrace and the compiler's state; frame_restore puts them back after setjmp returned
 * non-zero. An unwind-protect frame on the way runs its cleanup and resumes the jump
 * (f->target). Conditions are OT_CONDITION objects whose type is a symbol; the hierarchy is
 * the symbols' %CONDITION-PARENT chain. */
#ifndef DESSIN_CONTROL_H
#define DESSIN_CONTROL_H

#include "lisp/lisp.h"
#include <setjmp.h>

/* ---- exit frames ---- */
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
void gc_mark_frames(void); /* for the collector: the values the frames and bindings hold */

/* ---- special bindings ---- */
void special_bind(V sym, V value);
void special_unbind_to(size_t depth);
extern size_t special_top;

/* ---- call depth and C stack guard ---- */
extern int call_depth;
extern char *cstack_limit;
_Noreturn void lisp_stack_overflow(void);
#define CHECK_CSTACK() do { char probe_; if (&probe_ < cstack_limit) lisp_stack_overflow(); } while (0)

/* the one Ctrl-C flag of the program (base/interrupt.h), which the kernel polls too */
#include "base/interrupt.h"
#define lisp_interrupted interrupt_flag
void lisp_check_interrupt(void);   /* signals the "interrupted" condition if the flag is up */

/* ---- conditions ---- */
typedef struct { ObjHeader h; V type; V message; V initargs; } Condition;
#define COND(v) ((Condition *)(v))
void condition_init(void);                      /* the standard condition types */
int condition_is_type(V sym);                   /* sym names a condition type */
int condition_typep(V ctype_sym, V want_sym);   /* subtype test on the condition hierarchy */
V condition_report(V type);                     /* the type's :report function, or NIL */
void condition_signal_to_handlers(V c);         /* run handler-bind handlers for c */
const char *condition_backtrace(void);          /* the current backtrace, as printed */

#if defined(__SANITIZE_ADDRESS__)
/* the one entry point of the sanitizer's runtime control.c needs, declared here rather than
 * taken from its header, so the sources include nothing beyond libc */
void __asan_unpoison_memory_region(void const volatile *addr, size_t size);
#endif

#endif
