/* test_core.c — the interpreter's C interface as builtins and the binding layer use it:
 * rooting across collections, opaque objects' mark and free hooks, C macros, calling,
 * and the error path. */
#include "check.h"
#include "lisp/core.h"
#include "lisp/builtins.h"

#include <string.h>

static int freed_count;
static V held_value;   /* what the holding opaque type keeps alive through its mark hook */

static void count_free(void *data) { (void)data; freed_count++; }
static void mark_held(void *data) { (void)data; lisp_mark(held_value); }
static const OpaqueType counted_type = { "COUNTED", NULL, NULL, count_free };
static const OpaqueType holding_type = { "HOLDING", NULL, mark_held, NULL };

/* (twice FORM) => (progn FORM FORM), written in C */
static V expand_twice(int argc, V *argv)
{
    (void)argc;
    V form = CAR(CDR(argv[0]));
    return lisp_list(3, lisp_intern("PROGN"), form, form);
}

static V form2(const char *op, V a, V b) { return lisp_list(3, lisp_intern(op), a, b); }

int main(void)
{
    lisp_init(0, NULL);

    /* a protected list survives collections; its contents are intact */
    V list = NIL;
    GC_PROTECT(list);
    for (int i = 0; i < 10000; i++) list = lisp_cons(MAKE_FIXNUM(i), list);
    for (int i = 0; i < 100000; i++) lisp_cons(MAKE_FIXNUM(i), NIL);   /* garbage */
    lisp_gc();
    intptr_t sum = 0;
    for (V l = list; IS_CONS(l); l = CDR(l)) sum += FIXNUM_VAL(CAR(l));
    CHECK_INT("protected list keeps its length", 10000, lisp_list_length(list));
    CHECK_INT("protected list keeps its contents", 49995000, sum);
    GC_UNPROTECT(1);

    /* an unreachable opaque object is freed once; a reachable one is not */
    V keep = lisp_make_opaque(&counted_type, &freed_count);
    GC_PROTECT(keep);
    lisp_make_opaque(&counted_type, &freed_count);
    lisp_gc();
    CHECK_INT("unreachable opaque object freed once", 1, freed_count);
    lisp_gc();
    CHECK_INT("reachable opaque object kept", 1, freed_count);
    GC_UNPROTECT(1);
    lisp_gc();
    CHECK_INT("opaque object freed after unprotecting", 2, freed_count);

    /* an opaque object's mark hook keeps the Lisp values it holds alive */
    V holder = lisp_make_opaque(&holding_type, &held_value);
    GC_PROTECT(holder);
    held_value = lisp_make_cstring("held by C data");
    lisp_gc();
    for (int i = 0; i < 50000; i++) lisp_cons(NIL, NIL);
    lisp_gc();
    CHECK("mark hook keeps a held string",
          IS_STRING(held_value) && !strcmp(STR(held_value)->data, "held by C data"));
    CHECK("typep sees the opaque type's name", lisp_typep(holder, lisp_intern("HOLDING")));
    GC_UNPROTECT(1);

    /* evaluation of forms built in C; calling builtins by symbol */
    CHECK_INT("eval (+ 40 2)", 42, FIXNUM_VAL(lisp_eval(form2("+", MAKE_FIXNUM(40), MAKE_FIXNUM(2)))));
    V args[2] = { MAKE_FIXNUM(1), NIL };
    V c = lisp_funcall(lisp_intern("CONS"), 2, args);
    CHECK("funcall CONS by symbol", IS_CONS(c) && CAR(c) == MAKE_FIXNUM(1) && NILP(CDR(c)));

    /* a macro whose expander is C */
    lisp_define_macro("TWICE", expand_twice, "(form)", "Evaluate FORM twice.");
    V counter = lisp_intern("*TWICE-COUNT*");
    SYM(counter)->h.flags |= SYM_SPECIAL;
    SYM(counter)->value = MAKE_FIXNUM(0);
    V incr = lisp_list(3, lisp_intern("SETQ"), counter, form2("+", counter, MAKE_FIXNUM(1)));
    lisp_eval(lisp_list(2, lisp_intern("TWICE"), incr));
    CHECK_INT("C macro expands (twice (setq n (+ n 1)))", 2, FIXNUM_VAL(SYM(counter)->value));

    /* errors reach the top-level catch as conditions of the right type */
    V bad = lisp_list(2, lisp_intern("CAR"), MAKE_FIXNUM(5));
    int rc = lisp_run_toplevel_form(bad, NULL);
    CHECK_INT("(car 5) is an error at the top level", 1, rc);
    CHECK("(car 5) signals type-error",
          OBJ_TYPE(last_condition) == OT_CONDITION && COND(last_condition)->type == lisp_intern("TYPE-ERROR"));
    V msg = lisp_condition_message(last_condition);
    CHECK("the message names the function and the argument",
          strstr(STR(msg)->data, "CAR") && strstr(STR(msg)->data, "LIST"));
    V after = NIL;
    rc = lisp_run_toplevel_form(form2("*", MAKE_FIXNUM(6), MAKE_FIXNUM(7)), &after);
    CHECK("evaluation works again after an error", rc == 0 && after == MAKE_FIXNUM(42));
    CHECK_INT("the root stack is back where it was", 0, (long)gc_root_top);

    return check_status();
}
