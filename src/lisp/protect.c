/* protect — calling Lisp from C with every error caught, so the caller can restore its own
 * state and re-signal with context. Built on the handler frames handler-case uses. */
#include "lisp/control.h"
#include "lisp/core.h"

int lisp_funcall_catching(V fn, int argc, V *argv, V *result, V *condition)
{
    static V catch_all = UNBOUND;
    if (catch_all == UNBOUND) {
        catch_all = lisp_list(1, lisp_intern("ERROR"));
        gc_add_root(&catch_all);
    }
    ExitFrame f;
    frame_push(&f, FR_HANDLER, catch_all);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        *condition = f.result;
        return 1;
    }
    V r = lisp_funcall(fn, argc, argv);
    frame_pop(&f);
    *result = r;
    return 0;
}

const char *lisp_condition_type_name(V condition)
{
    if (!IS_PTR(condition) || OBJ(condition)->type != OT_CONDITION) return "ERROR";
    V t = COND(condition)->type;
    return IS_SYMBOL(t) ? STR(SYM(t)->name)->data : "ERROR";
}
