/* control.c — non-local exits, dynamic bindings and conditions: the chain of exit frames
 * (catch, block, tagbody, unwind-protect, handler-case, top level) that every longjmp goes
 * through, special-variable binding, the condition type hierarchy, error and signal. */
#include "lisp/core.h"
#include "lisp/eval.h"
#include "lisp/control.h"
#include <stdlib.h>
#include <string.h>

/* Under AddressSanitizer a jump out of a deep recursion skips more stack than it is willing
 * to clean by itself (64 MB), and the stale poison then gives false reports: clean the
 * skipped stack before jumping. */
#if defined(__SANITIZE_ADDRESS__)
static void unpoison_to(void *target)
{
    char here = 0;
    char *lo = &here;
    /* out of a caught stack overflow, the frames that ran below this one (signalling it)
     * were skipped too: clean from below the stack's limit, which they cannot pass by 1 MB */
    if (cstack_limit && (char *)target - &here > (32 << 20) && cstack_limit - (1 << 20) < lo)
        lo = cstack_limit - (1 << 20);
    if ((char *)target > lo) __asan_unpoison_memory_region(lo, (size_t)((char *)target - lo));
}
#else
static void unpoison_to(void *target) { (void)target; }
#endif

ExitFrame *exit_top;
V last_condition;
V handler_condition;
int call_depth;
char *cstack_limit;

/* ---- special bindings (shallow: the symbol's value cell holds the current value) ---- */
typedef struct { V sym, old; } SpecialBinding;
static SpecialBinding *specials;
static size_t special_cap;
size_t special_top;

void special_bind(V sym, V value)
{
    if (special_top == special_cap)
        specials = lisp_grow(specials, &special_cap, sizeof *specials, 1024);
    specials[special_top].sym = sym;
    specials[special_top].old = SYM(sym)->value;
    special_top++;
    SYM(sym)->value = value;
}

void special_unbind_to(size_t depth)
{
    while (special_top > depth) {
        special_top--;
        SYM(specials[special_top].sym)->value = specials[special_top].old;
    }
}

void gc_mark_frames(void)
{
    for (size_t i = 0; i < special_top; i++) {
        lisp_mark(specials[i].sym);
        lisp_mark(specials[i].old);
    }
    for (ExitFrame *f = exit_top; f; f = f->prev) {
        lisp_mark(f->tag);
        lisp_mark(f->result);
    }
    lisp_mark(last_condition);
    lisp_mark(handler_condition);
}

/* ---- exit frames ---- */
void frame_push(ExitFrame *f, FrameKind kind, V tag)
{
    f->prev = exit_top;
    f->kind = kind;
    f->tag = tag;
    f->sp = vs_sp;
    f->roots = gc_root_top;
    f->specials = special_top;
    f->cleanups = lisp_cleanup_top;
    f->depth = call_depth;
    f->inhibit = gc_inhibit;
    eval_compile_state(&f->clevel, &f->croots, &f->crecord);
    f->result = NIL;
    f->index = 0;
    f->target = NULL;
    exit_top = f;
}

void frame_pop(ExitFrame *f) { exit_top = f->prev; }

void frame_restore(ExitFrame *f)
{
    exit_top = f->prev;
    vs_sp = f->sp;
    gc_root_top = f->roots;
    special_unbind_to(f->specials);
    lisp_cleanup_unwind(f->cleanups);
    call_depth = f->depth;
    gc_inhibit = f->inhibit;
    eval_compile_unwind(f->clevel, f->croots, f->crecord);
}

_Noreturn void unwind_to(ExitFrame *target, V value)
{
    for (ExitFrame *f = exit_top; f && f != target; f = f->prev) {
        if (f->kind == FR_UNWIND) {
            f->target = target;
            f->result = value;
            unpoison_to(f);
            longjmp(f->jb, 1);
        }
    }
    target->result = value;
    unpoison_to(target);
    longjmp(target->jb, 1);
}

/* ---- the condition hierarchy: each type's parent (a symbol) or parents (a list, in
 * precedence order, as SIMPLE-ERROR's (SIMPLE-CONDITION ERROR)) are on its plist ---- */
static V S_PARENT;

static void deftype_condition(const char *name, const char *parent, const char *parent2)
{
    V s = lisp_intern(name);
    V p = parent ? lisp_intern(parent) : NIL;
    if (parent2) p = lisp_list(2, p, lisp_intern(parent2));
    SYM(s)->plist = lisp_cons(S_PARENT, lisp_cons(p, SYM(s)->plist));
}

static V condition_parent(V type)
{
    for (V p = SYM(type)->plist; IS_CONS(p) && IS_CONS(CDR(p)); p = CDR(CDR(p)))
        if (CAR(p) == S_PARENT) return CAR(CDR(p));
    return UNBOUND;
}

int condition_is_type(V sym) { return IS_SYMBOL(sym) && condition_parent(sym) != UNBOUND; }

/* the report of TYPE or of its first ancestor, depth first through the parents in order,
 * that has one; UNBOUND if none */
static V report_of(V type, V key, int depth)
{
    if (!IS_SYMBOL(type) || NILP(type) || depth > 100) return UNBOUND;
    for (V p = SYM(type)->plist; IS_CONS(p) && IS_CONS(CDR(p)); p = CDR(CDR(p)))
        if (CAR(p) == key) return CAR(CDR(p));
    V par = condition_parent(type);
    if (!IS_CONS(par)) return par == UNBOUND ? UNBOUND : report_of(par, key, depth + 1);
    for (; IS_CONS(par); par = CDR(par)) {
        V r = report_of(CAR(par), key, depth + 1);
        if (r != UNBOUND) return r;
    }
    return UNBOUND;
}

/* The :report of define-condition for TYPE or its nearest ancestor that has one (a string
 * or a function of the condition and a stream), or UNBOUND. */
V condition_report(V type) { return report_of(type, lisp_intern("%CONDITION-REPORT"), 0); }

static int subtype_of(V t, V want, int depth)
{
    if (!IS_SYMBOL(t) || NILP(t) || depth > 100) return 0;
    if (t == want) return 1;
    V p = condition_parent(t);
    if (p == UNBOUND) return 0;
    if (!IS_CONS(p)) return subtype_of(p, want, depth + 1);
    for (; IS_CONS(p); p = CDR(p))
        if (subtype_of(CAR(p), want, depth + 1)) return 1;
    return 0;
}

int condition_typep(V ctype, V want) { return want == T || subtype_of(ctype, want, 0); }

/* a handler-case clause binds its variable to this (the compiler writes the call) */
DEFUN("%HANDLER-CONDITION", handler_cond, 0, 0, "()", "The condition being handled.")
{
    (void)argc; (void)argv;
    return handler_condition;
}

void condition_init(void)
{
    S_PARENT = lisp_intern("%CONDITION-PARENT");
    static const char *const table[][3] = {
        {"CONDITION", NULL, NULL}, {"SERIOUS-CONDITION", "CONDITION", NULL},
        {"ERROR", "SERIOUS-CONDITION", NULL}, {"WARNING", "CONDITION", NULL},
        {"SIMPLE-CONDITION", "CONDITION", NULL},
        {"SIMPLE-WARNING", "SIMPLE-CONDITION", "WARNING"}, {"STYLE-WARNING", "WARNING", NULL},
        {"SIMPLE-ERROR", "SIMPLE-CONDITION", "ERROR"}, {"TYPE-ERROR", "ERROR", NULL},
        {"PROGRAM-ERROR", "ERROR", NULL}, {"CONTROL-ERROR", "ERROR", NULL},
        {"ARITHMETIC-ERROR", "ERROR", NULL}, {"DIVISION-BY-ZERO", "ARITHMETIC-ERROR", NULL},
        {"FLOATING-POINT-OVERFLOW", "ARITHMETIC-ERROR", NULL}, {"CELL-ERROR", "ERROR", NULL},
        {"UNBOUND-VARIABLE", "CELL-ERROR", NULL}, {"UNDEFINED-FUNCTION", "CELL-ERROR", NULL},
        {"FILE-ERROR", "ERROR", NULL}, {"STREAM-ERROR", "ERROR", NULL},
        {"END-OF-FILE", "STREAM-ERROR", NULL}, {"PARSE-ERROR", "ERROR", NULL},
        {"READER-ERROR", "ERROR", NULL}, {"GEOMETRY-ERROR", "ERROR", NULL},
        {"STORAGE-CONDITION", "SERIOUS-CONDITION", NULL},
        /* Ctrl-C, as SBCL's: serious, but not an ERROR, so handlers of errors (ignore-errors,
         * a test's checks) let it through to the top level */
        {"INTERACTIVE-INTERRUPT", "SERIOUS-CONDITION", NULL},
    };
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        deftype_condition(table[i][0], table[i][1], table[i][2]);
    handler_condition = NIL;
    REGISTER(handler_cond);
}

V lisp_make_condition(const char *ctype, V message)
{
    GC_PROTECT(message);
    V type = lisp_intern(ctype);
    Condition *c = (Condition *)lisp_alloc_object(OT_CONDITION, sizeof(Condition));
    c->type = type;
    c->message = message;
    c->initargs = NIL;
    GC_UNPROTECT(1);
    return (V)c;
}

V lisp_condition_message(V c)
{
    if (IS_PTR(c) && OBJ(c)->type == OT_CONDITION && IS_STRING(COND(c)->message))
        return COND(c)->message;
    if (IS_PTR(c) && OBJ(c)->type == OT_CONDITION) {
        StrBuf b;
        sb_init(&b);
        sb_printf(&b, "Condition of type %s was signalled.", STR(SYM(COND(c)->type)->name)->data);
        V s = lisp_make_string(b.data, b.len);
        sb_free(&b);
        return s;
    }
    return lisp_make_cstring("");
}

/* ---- backtrace: names of the closures active when an error was signalled ---- */
static char backtrace_text[512];
const char *condition_backtrace(void) { return backtrace_text; }

static void snapshot_backtrace(void)
{
    StrBuf b;
    sb_init(&b);
    int shown = 0;
    for (int i = call_depth - 1; i >= 0 && shown < 8; i--) {
        const char *nm = eval_function_name_cstr(eval_call_stack[i]);
        if (!nm) continue;
        if (shown) sb_puts(&b, " <- ");
        sb_puts(&b, nm);
        shown++;
    }
    if (shown && call_depth > shown) sb_puts(&b, " ...");
    size_t n = b.len < sizeof backtrace_text - 1 ? b.len : sizeof backtrace_text - 1;
    if (n) memcpy(backtrace_text, b.data, n);
    backtrace_text[n] = 0;
    sb_free(&b);
}

/* ---- signalling ---- */
static int clause_matches(V spec, V ctype)
{
    if (IS_SYMBOL(spec)) return condition_typep(ctype, spec);
    if (IS_CONS(spec) && IS_SYMBOL(CAR(spec)) && !strcmp(STR(SYM(CAR(spec))->name)->data, "OR")) {
        for (V l = CDR(spec); IS_CONS(l); l = CDR(l))
            if (clause_matches(CAR(l), ctype)) return 1;
    }
    return 0;
}

/* Hands c to the innermost handler-case clause that accepts it; returns if none does. */
void condition_signal_to_handlers(V c)
{
    V ctype = COND(c)->type;
    for (ExitFrame *f = exit_top; f; f = f->prev) {
        if (f->kind != FR_HANDLER) continue;
        int i = 0;
        for (V l = f->tag; IS_CONS(l); l = CDR(l), i++) {
            if (clause_matches(CAR(l), ctype)) {
                f->index = i;
                unwind_to(f, c);
            }
        }
    }
}

_Noreturn void lisp_signal_condition(V c)
{
    condition_signal_to_handlers(c);
    snapshot_backtrace();
    eval_snapshot_location();
    last_condition = c;
    for (ExitFrame *f = exit_top; f; f = f->prev)
        if (f->kind == FR_TOPLEVEL) unwind_to(f, c);
    V m = lisp_condition_message(c);
    fprintf(stderr, "dessin: unhandled error: %s\n", STR(m)->data);
    exit(1);
}

_Noreturn void lisp_error(const char *ctype, const char *fmt, ...)
{
    StrBuf b;
    sb_init(&b);
    va_list ap;
    va_start(ap, fmt);
    char tmp[1024];
    vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    gc_inhibit++;
    V msg = lisp_make_cstring(tmp);
    V c = lisp_make_condition(ctype, msg);
    gc_inhibit--;
    sb_free(&b);
    lisp_signal_condition(c);
}

_Noreturn void lisp_type_error(const char *fn, const char *arg, V got, const char *expected)
{
    GC_PROTECT(got);
    V s = lisp_print_to_string(got, 1);
    GC_PROTECT(s);
    StrBuf b;
    sb_init(&b);
    sb_printf(&b, "%s: argument %s: the value %s is not of type %s", fn, arg, STR(s)->data, expected);
    V msg = lisp_make_string(b.data, b.len);
    sb_free(&b);
    GC_PROTECT(msg);
    V c = lisp_make_condition("TYPE-ERROR", msg);
    GC_PROTECT(c);
    V ia = lisp_list(4, lisp_keyword("DATUM"), got, lisp_keyword("EXPECTED-TYPE"), lisp_intern(expected));
    COND(c)->initargs = ia;
    GC_UNPROTECT(4);
    lisp_signal_condition(c);
}

/* An error whose condition carries one initarg: KEY (a keyword name) is VALUE -- the :name
 * of a cell-error, the :operation of an arithmetic-error. */
_Noreturn void lisp_error_with(const char *ctype, const char *key, V value, const char *fmt, ...)
{
    GC_PROTECT(value);
    va_list ap;
    va_start(ap, fmt);
    char tmp[1024];
    vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    V msg = lisp_make_cstring(tmp);
    GC_PROTECT(msg);
    V c = lisp_make_condition(ctype, msg);
    GC_PROTECT(c);
    COND(c)->initargs = lisp_list(2, lisp_keyword(key), value);
    GC_UNPROTECT(3);
    lisp_signal_condition(c);
}

_Noreturn void lisp_stack_overflow(void)
{
    /* leave room for the handler to run: unwinding restores the depth */
    lisp_error("STORAGE-CONDITION", "stack overflow");
}

void lisp_check_interrupt(void)
{
    if (lisp_interrupted) {
        lisp_interrupted = 0;
        lisp_error("INTERACTIVE-INTERRUPT", "interrupted");
    }
}
