/* builtins.c — the builtins of the core (builtins.h): eval and macroexpansion, symbols,
 * multiple values, types (typep, type-of), conditions, documentation and help, load and
 * require, time and quit; and the start-up steps before the libraries (linit.c runs them). */
#include "lisp/builtins.h"
#include "lisp/core.h"
#include "lisp/eval.h"
#include "lisp/toplevel.h"
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/resource.h>
#include <sys/stat.h>

V S_QUOTE, S_FUNCTION, S_LAMBDA, S_AND_OPTIONAL, S_AND_REST, S_AND_KEY, S_AND_AUX,
    S_AND_BODY, S_AND_WHOLE, S_AND_ENVIRONMENT, S_AND_ALLOW, S_DECLARE, S_ERROR, S_CONDITION,
    S_SETF, S_LIST, S_APPEND, S_LISTSTAR, S_LOAD_PATHNAME, S_ARGS, S_STAR1, S_STAR2, S_STAR3,
    S_FORMAT, S_OTHERWISE, S_DOCUMENTATION;


/* ---- library folder ---- */
static const char *library_dir_default = "lisp";
void lisp_set_library_dir(const char *dir) { library_dir_default = dir; }
const char *lisp_library_dir(void)
{
    const char *e = getenv("DESSIN_LISPDIR");
    return e && *e ? e : library_dir_default;
}

/* ---- eval and macros ---- */
DEFUN_MV("EVAL", eval, 1, 1, "(form)", "Evaluate FORM in the global environment and return its values.")
{
    V r = lisp_eval(argv[0]);
    return r;
}
DEFUN_MV("MACROEXPAND-1", macroexpand_1, 1, 2, "(form &optional env)",
         "Expand FORM once if it is a macro call; return the expansion and whether it expanded.")
{
    int ex;
    V r = eval_macroexpand_1(argv[0], &ex);
    V vals[2] = { r, BOOL(ex) };
    return lisp_values(2, vals);
}
DEFUN_MV("MACROEXPAND", macroexpand, 1, 2, "(form &optional env)",
         "Expand FORM until it is no longer a macro call; return the expansion and whether it expanded.")
{
    V form = argv[0];
    int any = 0, ex;
    GC_PROTECT(form);
    do { form = eval_macroexpand_1(form, &ex); any |= ex; } while (ex);
    GC_UNPROTECT(1);
    V vals[2] = { form, BOOL(any) };
    return lisp_values(2, vals);
}
DEFUN("MACRO-FUNCTION", macro_function, 1, 2, "(symbol &optional env)",
      "Return SYMBOL's macro expander, or NIL if it names no macro.")
{
    if (!IS_SYMBOL(argv[0])) lisp_type_error(self->name, "SYMBOL", argv[0], "SYMBOL");
    return (SYM(argv[0])->h.flags & SYM_MACRO) ? SYM(argv[0])->function : NIL;
}
DEFUN("SPECIAL-OPERATOR-P", special_operator_p, 1, 1, "(symbol)", "True if SYMBOL names a special operator.")
{ return BOOL(eval_special_form_p(argv[0])); }

/* More values than the limit would be dropped silently: refused instead, as the subset's
 * rule for what it cannot do. */
static void check_value_count(const char *fn, intptr_t n)
{
    if (n > MV_LIMIT)
        lisp_error("PROGRAM-ERROR", "%s: %ld values are more than MULTIPLE-VALUES-LIMIT (%d)",
                   fn, (long)n, MV_LIMIT);
}

DEFUN_MV("VALUES", values, 0, -1, "(&rest objects)", "Return OBJECTS as multiple values.")
{
    check_value_count(self->name, argc);
    return lisp_values(argc, argv);
}
DEFUN_MV("VALUES-LIST", values_list, 1, 1, "(list)", "Return the elements of LIST as multiple values.")
{
    V vals[MV_LIMIT];
    int n = 0;
    intptr_t len = lisp_list_length(argv[0]);
    if (len < 0) lisp_type_error(self->name, "LIST", argv[0], "LIST");
    check_value_count(self->name, len);
    for (V l = argv[0]; IS_CONS(l) && n < MV_LIMIT; l = CDR(l)) vals[n++] = CAR(l);
    return lisp_values(n, vals);
}

/* ---- symbols ---- */
static V check_symbol(const char *fn, V v)
{
    if (!IS_SYMBOL(v)) lisp_type_error(fn, "SYMBOL", v, "SYMBOL");
    return v;
}
DEFUN("SYMBOL-NAME", symbol_name, 1, 1, "(symbol)", "Return the name of SYMBOL, a string.")
{ return SYM(check_symbol(self->name, argv[0]))->name; }
DEFUN("SYMBOL-VALUE", symbol_value, 1, 1, "(symbol)", "Return the global (dynamic) value of SYMBOL.")
{
    V v = SYM(check_symbol(self->name, argv[0]))->value;
    if (v == UNBOUND) lisp_error_with("UNBOUND-VARIABLE", "NAME", argv[0], "the variable %s is unbound", STR(SYM(argv[0])->name)->data);
    return v;
}
static V set_symbol_value(const char *fn, V sym, V v)
{
    check_symbol(fn, sym);
    if (SYM(sym)->h.flags & SYM_CONSTANT) lisp_error("ERROR", "%s: %s is a constant", fn, STR(SYM(sym)->name)->data);
    SYM(sym)->value = v;
    return v;
}
DEFUN("SET", set, 2, 2, "(symbol value)", "Set the dynamic value of SYMBOL to VALUE.")
{ return set_symbol_value(self->name, argv[0], argv[1]); }
DEFUN("%SET-SYMBOL-VALUE", set_symbol_value, 2, 2, "(symbol value)", "The setf expander of SYMBOL-VALUE.")
{ return set_symbol_value("(SETF SYMBOL-VALUE)", argv[0], argv[1]); }
DEFUN("BOUNDP", boundp, 1, 1, "(symbol)", "True if SYMBOL has a global value.")
{ return BOOL(SYM(check_symbol(self->name, argv[0]))->value != UNBOUND); }
DEFUN("MAKUNBOUND", makunbound, 1, 1, "(symbol)", "Remove SYMBOL's global value; return SYMBOL.")
{
    check_symbol(self->name, argv[0]);
    if (SYM(argv[0])->h.flags & SYM_CONSTANT) lisp_error("ERROR", "%s: %s is a constant", self->name, STR(SYM(argv[0])->name)->data);
    SYM(argv[0])->value = UNBOUND;
    return argv[0];
}
DEFUN("FBOUNDP", fboundp, 1, 1, "(symbol)", "True if SYMBOL names a function, macro or special operator.")
{
    check_symbol(self->name, argv[0]);
    /* as SBCL: the function itself for a function (a true value that prints as one) */
    V f = SYM(argv[0])->function;
    if (f != UNBOUND && IS_FUNCTION(f) && !(SYM(argv[0])->h.flags & SYM_MACRO) &&
        !(OBJ(f)->type == OT_CLOSURE && (OBJ(f)->flags & CLO_MACRO)))
        return f;
    return BOOL(f != UNBOUND || eval_special_form_p(argv[0]));
}
DEFUN("FMAKUNBOUND", fmakunbound, 1, 1, "(symbol)", "Remove SYMBOL's function definition; return SYMBOL.")
{
    check_symbol(self->name, argv[0]);
    SYM(argv[0])->function = UNBOUND;
    SYM(argv[0])->h.flags &= (uint16_t)~SYM_MACRO;
    return argv[0];
}
DEFUN("SYMBOL-FUNCTION", symbol_function, 1, 1, "(symbol)", "Return the global function named SYMBOL.")
{
    check_symbol(self->name, argv[0]);
    V f = SYM(argv[0])->function;
    if (f == UNBOUND) lisp_error_with("UNDEFINED-FUNCTION", "NAME", argv[0], "undefined function %s", STR(SYM(argv[0])->name)->data);
    return f;
}
DEFUN("FDEFINITION", fdefinition, 1, 1, "(symbol)", "Return the global function named SYMBOL.")
{ return bi_symbol_function(argc, argv); }
DEFUN("%SET-SYMBOL-FUNCTION", set_symbol_function, 2, 2, "(symbol function)", "The setf expander of SYMBOL-FUNCTION.")
{
    check_symbol("(SETF SYMBOL-FUNCTION)", argv[0]);
    if (!IS_FUNCTION(argv[1])) lisp_type_error("(SETF SYMBOL-FUNCTION)", "FUNCTION", argv[1], "FUNCTION");
    SYM(argv[0])->function = argv[1];
    SYM(argv[0])->h.flags &= (uint16_t)~SYM_MACRO;
    return argv[1];
}
DEFUN("%SET-FDEFINITION", set_fdefinition, 2, 2, "(symbol function)", "The setf expander of FDEFINITION.")
{ return bi_set_symbol_function(argc, argv); }
DEFUN("SYMBOL-PLIST", symbol_plist, 1, 1, "(symbol)", "Return the property list of SYMBOL.")
{ return SYM(check_symbol(self->name, argv[0]))->plist; }
DEFUN("GET", get, 2, 3, "(symbol indicator &optional default)",
      "Return SYMBOL's property INDICATOR, or DEFAULT if it has none.")
{
    for (V p = SYM(check_symbol(self->name, argv[0]))->plist; IS_CONS(p) && IS_CONS(CDR(p)); p = CDR(CDR(p)))
        if (CAR(p) == argv[1]) return CAR(CDR(p));
    return argc > 2 ? argv[2] : NIL;
}
DEFUN("%SET-GET", set_get, 3, 4, "(symbol indicator [default] value)", "The setf expander of GET.")
{
    V sym = check_symbol("(SETF GET)", argv[0]), ind = argv[1], val = argv[argc - 1];
    for (V p = SYM(sym)->plist; IS_CONS(p) && IS_CONS(CDR(p)); p = CDR(CDR(p)))
        if (CAR(p) == ind) { CAR(CDR(p)) = val; return val; }
    V cell = lisp_cons(val, SYM(sym)->plist);
    SYM(sym)->plist = lisp_cons(ind, cell);
    return val;
}
static intptr_t gensym_counter = 1;
DEFUN("GENSYM", gensym, 0, 1, "(&optional prefix)", "Return a new uninterned symbol named PREFIX (default G) and a number.")
{
    const char *prefix = "G";
    if (argc && IS_STRING(argv[0])) prefix = STR(argv[0])->data;
    char buf[256];
    snprintf(buf, sizeof buf, "%s%ld", prefix, (long)gensym_counter++);
    V s = lisp_make_symbol(lisp_make_cstring(buf));
    SYM(s)->plist = NIL;
    SYM(s)->doc_var = NIL;
    SYM(s)->h.flags |= SYM_UNINTERNED;
    return s;
}
DEFUN("MAKE-SYMBOL", make_symbol, 1, 1, "(name)", "Return a new uninterned symbol named NAME.")
{
    lisp_check_string(self->name, "NAME", argv[0]);
    V s = lisp_make_symbol(lisp_make_string(STR(argv[0])->data, STR(argv[0])->len));
    SYM(s)->plist = NIL;
    SYM(s)->doc_var = NIL;
    SYM(s)->h.flags |= SYM_UNINTERNED;
    return s;
}
static void mark_standard(V sym, void *ctx) { (void)ctx; SYM(sym)->h.flags |= SYM_STANDARD; }

DEFUN_MV("INTERN", intern, 1, 2, "(name &optional package)",
         "Return the symbol named NAME, creating it if needed, and its status as in CL: NIL when\n"
         "it is new, :INHERITED for one of the language's own, :INTERNAL for one of the program's\n"
         "(:EXTERNAL for an existing keyword).")
{
    lisp_check_string(self->name, "NAME", argv[0]);
    const char *name = STR(argv[0])->data;
    size_t len = STR(argv[0])->len;
    int keyword = argc > 1 && lisp_designator_name(argv[1]) && !strcmp(lisp_designator_name(argv[1]), "KEYWORD");
    size_t before = symbols_count(keyword);
    V sym = keyword ? symbols_keyword_n(name, len) : symbols_intern_n(name, len);
    V status = symbols_count(keyword) != before ? NIL
             : keyword ? lisp_keyword("EXTERNAL")
             : SYM(sym)->h.flags & SYM_STANDARD ? lisp_keyword("INHERITED") : lisp_keyword("INTERNAL");
    V vals[2] = { sym, status };
    return lisp_values(2, vals);
}
DEFUN("CONSTANTP", constantp, 1, 2, "(form &optional env)", "True if FORM always evaluates to the same value.")
{
    V f = argv[0];
    if (IS_SYMBOL(f)) return BOOL(SYM(f)->h.flags & SYM_CONSTANT);
    if (IS_CONS(f)) return BOOL(CAR(f) == S_QUOTE);
    return T;
}

/* ---- types ---- */

static int name_is(V sym, const char *name)
{
    return IS_SYMBOL(sym) && !strcmp(STR(SYM(sym)->name)->data, name);
}

int lisp_typep(V v, V type)
{
    if (type == T) return 1;
    if (NILP(type)) return 0;
    if (IS_CONS(type)) {
        V op = CAR(type);
        if (name_is(op, "OR")) { for (V l = CDR(type); IS_CONS(l); l = CDR(l)) if (lisp_typep(v, CAR(l))) return 1; return 0; }
        if (name_is(op, "AND")) { for (V l = CDR(type); IS_CONS(l); l = CDR(l)) if (!lisp_typep(v, CAR(l))) return 0; return 1; }
        if (name_is(op, "NOT")) return IS_CONS(CDR(type)) && !lisp_typep(v, CAR(CDR(type)));
        if (name_is(op, "MEMBER")) { for (V l = CDR(type); IS_CONS(l); l = CDR(l)) if (lisp_eql(v, CAR(l))) return 1; return 0; }
        if (name_is(op, "EQL")) return IS_CONS(CDR(type)) && lisp_eql(v, CAR(CDR(type)));
        if (name_is(op, "SATISFIES")) return IS_CONS(CDR(type)) && !NILP(lisp_funcall1(CAR(CDR(type)), v));
        if (name_is(op, "INTEGER") || name_is(op, "REAL") || name_is(op, "FLOAT") || name_is(op, "DOUBLE-FLOAT")
            || name_is(op, "RATIONAL") || name_is(op, "NUMBER")) {
            if (!lisp_typep(v, op)) return 0;
            V lo = IS_CONS(CDR(type)) ? CAR(CDR(type)) : NIL;
            V hi = IS_CONS(CDR(type)) && IS_CONS(CDR(CDR(type))) ? CAR(CDR(CDR(type))) : NIL;
            double x = lisp_to_double(v);
            if (lisp_is_real(lo) && x < lisp_to_double(lo)) return 0;
            if (IS_CONS(lo) && lisp_is_real(CAR(lo)) && x <= lisp_to_double(CAR(lo))) return 0;
            if (lisp_is_real(hi) && x > lisp_to_double(hi)) return 0;
            if (IS_CONS(hi) && lisp_is_real(CAR(hi)) && x >= lisp_to_double(CAR(hi))) return 0;
            return 1;
        }
        if (name_is(op, "VECTOR") || name_is(op, "SIMPLE-VECTOR") || name_is(op, "ARRAY") || name_is(op, "SIMPLE-ARRAY"))
            return lisp_typep(v, op);
        if (name_is(op, "STRING") || name_is(op, "SIMPLE-STRING")) return IS_STRING(v);
        if (name_is(op, "CONS")) return IS_CONS(v);
        V s = lisp_print_to_string(type, 1);
        lisp_error("ERROR", "TYPEP: unknown type specifier %s", STR(s)->data);
    }
    if (!IS_SYMBOL(type)) {
        V s = lisp_print_to_string(type, 1);
        lisp_error("ERROR", "TYPEP: bad type specifier %s", STR(s)->data);
    }
    const char *n = STR(SYM(type)->name)->data;
    int num = lisp_is_real(v);
    switch (n[0]) {
    case 'A':
        if (!strcmp(n, "ATOM")) return !IS_CONS(v);
        if (!strcmp(n, "ARRAY")) return IS_VECTOR(v) || IS_STRING(v);
        break;
    case 'B':
        if (!strcmp(n, "BOOLEAN")) return v == T || NILP(v);
        if (!strcmp(n, "BASE-CHAR")) return IS_CHAR(v);
        if (!strcmp(n, "BUILT-IN-FUNCTION")) return IS_PTR(v) && OBJ(v)->type == OT_BUILTIN;
        if (!strcmp(n, "BIT")) return v == MAKE_FIXNUM(0) || v == MAKE_FIXNUM(1);
        break;
    case 'C':
        if (!strcmp(n, "CONS")) return IS_CONS(v);
        if (!strcmp(n, "CHARACTER")) return IS_CHAR(v);
        if (!strcmp(n, "COMPILED-FUNCTION")) return IS_FUNCTION(v);
        break;
    case 'D':
        if (!strcmp(n, "DOUBLE-FLOAT")) return IS_DOUBLE(v);
        break;
    case 'F':
        if (!strcmp(n, "FIXNUM")) return IS_FIXNUM(v);
        if (!strcmp(n, "FLOAT")) return IS_DOUBLE(v);
        if (!strcmp(n, "FUNCTION")) return IS_FUNCTION(v) && !(OBJ(v)->type == OT_CLOSURE && (OBJ(v)->flags & CLO_MACRO));
        break;
    case 'H':
        if (!strcmp(n, "HASH-TABLE")) return IS_HASHTABLE(v);
        break;
    case 'I':
        if (!strcmp(n, "INTEGER")) return IS_FIXNUM(v);
        break;
    case 'K':
        if (!strcmp(n, "KEYWORD")) return IS_SYMBOL(v) && (SYM(v)->h.flags & SYM_KEYWORD);
        break;
    case 'L':
        if (!strcmp(n, "LIST")) return IS_CONS(v) || NILP(v);
        if (!strcmp(n, "LONG-FLOAT")) return IS_DOUBLE(v);
        break;
    case 'N':
        if (!strcmp(n, "NULL")) return NILP(v);
        if (!strcmp(n, "NUMBER")) return num;
        break;
    case 'R':
        if (!strcmp(n, "RATIO")) return IS_RATIO(v);
        if (!strcmp(n, "RATIONAL")) return IS_FIXNUM(v) || IS_RATIO(v);
        if (!strcmp(n, "REAL")) return num;
        break;
    case 'S':
        if (!strcmp(n, "SYMBOL")) return IS_SYMBOL(v);
        if (!strcmp(n, "STRING") || !strcmp(n, "SIMPLE-STRING")) return IS_STRING(v);
        if (!strcmp(n, "SEQUENCE")) return IS_CONS(v) || NILP(v) || IS_VECTOR(v) || IS_STRING(v);
        if (!strcmp(n, "SIMPLE-VECTOR")) return IS_VECTOR(v);
        if (!strcmp(n, "SINGLE-FLOAT") || !strcmp(n, "SHORT-FLOAT")) return IS_DOUBLE(v);
        if (!strcmp(n, "STANDARD-CHAR")) return IS_CHAR(v);
        if (!strcmp(n, "STREAM")) return IS_STREAM(v);
        if (!strcmp(n, "SIMPLE-ARRAY")) return IS_VECTOR(v) || IS_STRING(v);
        break;
    case 'U':
        if (!strcmp(n, "UNSIGNED-BYTE")) return IS_FIXNUM(v) && FIXNUM_VAL(v) >= 0;
        break;
    case 'V':
        if (!strcmp(n, "VECTOR")) return IS_VECTOR(v) || IS_STRING(v);
        break;
    }
    if (condition_is_type(type))
        return IS_PTR(v) && OBJ(v)->type == OT_CONDITION && condition_typep(COND(v)->type, type);
    if (IS_OPAQUE(v) && ((Opaque *)v)->type && !strcmp(((Opaque *)v)->type->name, n)) return 1;
    if (!strcmp(n, "STRUCTURE-OBJECT") || !strcmp(n, "STANDARD-OBJECT")) return 0;
    return 0;
}

V builtins_type_of(V v)
{
    if (IS_FIXNUM(v)) {
        if (FIXNUM_VAL(v) == 0 || FIXNUM_VAL(v) == 1) return lisp_intern("BIT");   /* as SBCL */
        if (FIXNUM_VAL(v) >= 0)
            return lisp_list(3, lisp_intern("INTEGER"), MAKE_FIXNUM(0), MAKE_FIXNUM(FIXNUM_MAX));
        return lisp_intern("FIXNUM");
    }
    if (IS_CHAR(v)) {
        int c = CHAR_VAL(v);
        return lisp_intern((c >= 32 && c < 127) || c == '\n' ? "STANDARD-CHAR" : "CHARACTER");
    }
    switch (OBJ_TYPE(v)) {
    case OT_CONS: return lisp_intern("CONS");
    case OT_SYMBOL:
        if (NILP(v)) return lisp_intern("NULL");
        if (v == T) return lisp_intern("BOOLEAN");
        return lisp_intern((SYM(v)->h.flags & SYM_KEYWORD) ? "KEYWORD" : "SYMBOL");
    case OT_STRING:
        return lisp_list(3, lisp_intern("SIMPLE-ARRAY"), lisp_intern("CHARACTER"),
                         lisp_list(1, MAKE_FIXNUM((intptr_t)STR(v)->len)));
    case OT_DOUBLE: return lisp_intern("DOUBLE-FLOAT");
    case OT_RATIO: return lisp_intern("RATIO");
    case OT_VECTOR: return lisp_list(2, lisp_intern("SIMPLE-VECTOR"), MAKE_FIXNUM((intptr_t)VEC(v)->len));
    case OT_BUILTIN: case OT_CLOSURE: return lisp_intern("COMPILED-FUNCTION");
    case OT_HASHTABLE: return lisp_intern("HASH-TABLE");
    case OT_STREAM: return lisp_intern(OBJ(v)->flags == ST_STRING_OUT ? "SB-IMPL::STRING-OUTPUT-STREAM" : "SB-SYS:FD-STREAM");
    case OT_CONDITION: return COND(v)->type;
    case OT_OPAQUE: return lisp_intern(((Opaque *)v)->type ? ((Opaque *)v)->type->name : "OPAQUE");
    default: return lisp_intern("T");
    }
}

DEFUN("TYPEP", typep, 2, 3, "(object type &optional env)", "True if OBJECT is of TYPE.")
{ return BOOL(lisp_typep(argv[0], argv[1])); }
DEFUN("TYPE-OF", type_of, 1, 1, "(object)", "Return a type specifier naming the type of OBJECT.")
{ return builtins_type_of(argv[0]); }

/* ---- conditions ---- */
static V S_FORMAT_CONTROL, S_FORMAT_ARGUMENTS, K_FORMAT_CONTROL, K_FORMAT_ARGUMENTS, K_DATUM, K_EXPECTED;

/* The arguments go on the value stack, as many as it has room for: a circular list of them
 * would otherwise run past its end. */
static V format_message(const char *fn, V control, V args)
{
    V *base = vs_sp;
    *vs_sp++ = S_FORMAT;
    V *a = vs_sp;
    *vs_sp++ = NIL;
    *vs_sp++ = control;
    int n = 2;
    for (V l = args; IS_CONS(l); l = CDR(l)) {
        if (vs_sp + 8 >= vs_limit) {
            vs_sp = base;
            lisp_error("ERROR", "%s: the :format-arguments are a circular list or too long "
                       "(more than %d)", fn, n - 2);
        }
        *vs_sp++ = CAR(l);
        n++;
    }
    V r = lisp_funcall(S_FORMAT, n, a);
    vs_sp = base;
    return r;
}

static V plist_get(V plist, V key)
{
    for (V p = plist; IS_CONS(p) && IS_CONS(CDR(p)); p = CDR(CDR(p)))
        if (CAR(p) == key) return CAR(CDR(p));
    return UNBOUND;
}

/* a condition of type TYPE from initargs ARGS (a list) */

static V make_condition_from(const char *fn, V type, V args)
{
    if (!condition_is_type(type)) {
        V s = lisp_print_to_string(type, 1);
        lisp_error("TYPE-ERROR", "%s: %s does not name a condition type", fn, STR(s)->data);
    }
    if (lisp_list_length(args) % 2) lisp_error("PROGRAM-ERROR", "%s: odd number of initargs", fn);
    GC_PROTECT(args);
    V c = lisp_make_condition(STR(SYM(type)->name)->data, NIL);
    GC_PROTECT(c);
    COND(c)->initargs = args;
    V ctl = plist_get(args, K_FORMAT_CONTROL);
    V msg = NIL;
    if (ctl != UNBOUND) {
        V fa = plist_get(args, K_FORMAT_ARGUMENTS);
        msg = IS_STRING(ctl) ? format_message(fn, ctl, fa == UNBOUND ? NIL : fa) : lisp_print_to_string(ctl, 0);
    } else if (condition_typep(type, lisp_intern("TYPE-ERROR")) && plist_get(args, K_DATUM) != UNBOUND) {
        V d = lisp_print_to_string(plist_get(args, K_DATUM), 1);
        GC_PROTECT(d);
        V e = plist_get(args, K_EXPECTED);
        V es = lisp_print_to_string(e == UNBOUND ? T : e, 1);
        StrBuf b;
        sb_init(&b);
        sb_printf(&b, "The value %s is not of type %s", STR(d)->data, STR(es)->data);
        msg = lisp_make_string(b.data, b.len);
        sb_free(&b);
        GC_UNPROTECT(1);
    }
    COND(c)->message = msg;
    /* a :report of define-condition writes the message, once the slots are there */
    V rep = condition_report(type);
    if (IS_STRING(rep)) COND(c)->message = rep;
    else if (rep != UNBOUND && !NILP(rep)) {
        V out = lisp_funcall(lisp_intern("MAKE-STRING-OUTPUT-STREAM"), 0, NULL);
        GC_PROTECT(out);
        V av[2] = { c, out };
        lisp_funcall(rep, 2, av);
        COND(c)->message = lisp_funcall(lisp_intern("GET-OUTPUT-STREAM-STRING"), 1, &out);
        GC_UNPROTECT(1);
    }
    GC_UNPROTECT(2);
    return c;
}

static V args_list(int argc, V *argv, int from)
{
    V r = NIL;
    GC_PROTECT(r);
    for (int i = argc; i-- > from;) r = lisp_cons(argv[i], r);
    GC_UNPROTECT(1);
    return r;
}

/* the condition designated by (datum . args), with default type for a format control */
static V coerce_condition(const char *fn, const char *deftype, int argc, V *argv)
{
    V d = argv[0];
    if (IS_PTR(d) && OBJ(d)->type == OT_CONDITION) return d;
    V rest = args_list(argc, argv, 1);
    GC_PROTECT(rest);
    V c;
    if (IS_STRING(d)) {
        V ia = lisp_list(4, K_FORMAT_CONTROL, d, K_FORMAT_ARGUMENTS, rest);
        c = make_condition_from(fn, lisp_intern(deftype), ia);
    } else if (IS_SYMBOL(d)) c = make_condition_from(fn, d, rest);
    else {
        V s = lisp_print_to_string(d, 1);
        lisp_error("TYPE-ERROR", "%s: bad condition designator %s", fn, STR(s)->data);
    }
    GC_UNPROTECT(1);
    return c;
}

DEFUN("ERROR", error, 1, -1, "(datum &rest arguments)",
      "Signal an error: DATUM is a format control (with ARGUMENTS), a condition type (with initargs) or a condition.")
{
    V c = coerce_condition(self->name, "SIMPLE-ERROR", argc, argv);
    lisp_signal_condition(c);
}
DEFUN("SIGNAL", signal, 1, -1, "(datum &rest arguments)",
      "Signal a condition; return NIL if no handler takes it.")
{
    V c = coerce_condition(self->name, "SIMPLE-CONDITION", argc, argv);
    condition_signal_to_handlers(c);
    return NIL;
}
DEFUN("WARN", warn, 1, -1, "(datum &rest arguments)",
      "Signal a warning; if no handler takes it, print \"WARNING: message\" on *error-output*. Return NIL.")
{
    V c = coerce_condition(self->name, "SIMPLE-WARNING", argc, argv);
    GC_PROTECT(c);
    condition_signal_to_handlers(c);
    V m = lisp_condition_message(c);
    V es = SYM(S_STDERR_VAR)->value;
    fflush(stdout);
    if (IS_STREAM(es)) {
        lisp_stream_write(es, "WARNING: ", 9);
        lisp_stream_write(es, STR(m)->data, STR(m)->len);
        lisp_stream_write(es, "\n", 1);
    }
    GC_UNPROTECT(1);
    return NIL;
}
DEFUN("MAKE-CONDITION", make_condition, 1, -1, "(type &rest initargs)", "Return a new condition of TYPE.")
{
    V rest = args_list(argc, argv, 1);
    return make_condition_from(self->name, check_symbol(self->name, argv[0]), rest);
}
static V check_condition(const char *fn, V c)
{
    if (!IS_PTR(c) || OBJ(c)->type != OT_CONDITION) lisp_type_error(fn, "CONDITION", c, "CONDITION");
    return c;
}
static V initarg(const char *fn, V c, V key)
{
    V v = plist_get(COND(check_condition(fn, c))->initargs, key);
    return v == UNBOUND ? NIL : v;
}
DEFUN("SIMPLE-CONDITION-FORMAT-CONTROL", simple_condition_format_control, 1, 1, "(condition)",
      "Return the format control of CONDITION.")
{ return initarg(self->name, argv[0], K_FORMAT_CONTROL); }
DEFUN("SIMPLE-CONDITION-FORMAT-ARGUMENTS", simple_condition_format_arguments, 1, 1, "(condition)",
      "Return the format arguments of CONDITION.")
{ return initarg(self->name, argv[0], K_FORMAT_ARGUMENTS); }
DEFUN("TYPE-ERROR-DATUM", type_error_datum, 1, 1, "(condition)", "Return the offending value of a type-error.")
{ return initarg(self->name, argv[0], K_DATUM); }
DEFUN("TYPE-ERROR-EXPECTED-TYPE", type_error_expected_type, 1, 1, "(condition)", "Return the type a type-error expected.")
{ return initarg(self->name, argv[0], K_EXPECTED); }
DEFUN("%CONDITION-SLOT", condition_slot, 3, 3, "(condition initarg default-function)",
      "The value CONDITION was made with for INITARG, else what DEFAULT-FUNCTION returns\n"
      "(the readers define-condition makes).")
{
    V v = plist_get(COND(check_condition(self->name, argv[0]))->initargs, argv[1]);
    if (v != UNBOUND) return v;
    return NILP(argv[2]) ? NIL : lisp_funcall(argv[2], 0, NULL);
}
DEFUN("%CONDITION-SET-SLOT", condition_set_slot, 3, 3, "(condition initarg value)",
      "Make VALUE the value of CONDITION's slot of INITARG and return it (the accessors and\n"
      "writers define-condition makes).")
{
    Condition *c = COND(check_condition(self->name, argv[0]));
    for (V p = c->initargs; IS_CONS(p) && IS_CONS(CDR(p)); p = CDR(CDR(p)))
        if (CAR(p) == argv[1]) { CAR(CDR(p)) = argv[2]; return argv[2]; }
    c->initargs = lisp_cons(argv[1], lisp_cons(argv[2], c->initargs));
    return argv[2];
}
DEFUN("CELL-ERROR-NAME", cell_error_name, 1, 1, "(condition)",
      "Return the name of the unbound variable or undefined function of a cell-error.")
{ return initarg(self->name, argv[0], lisp_keyword("NAME")); }
DEFUN("ARITHMETIC-ERROR-OPERATION", arithmetic_error_operation, 1, 1, "(condition)",
      "Return the function whose arithmetic failed (NIL when not known).")
{ return initarg(self->name, argv[0], lisp_keyword("OPERATION")); }
DEFUN("ARITHMETIC-ERROR-OPERANDS", arithmetic_error_operands, 1, 1, "(condition)",
      "Return the arguments of the failed arithmetic, as given to MAKE-CONDITION (else NIL).")
{ return initarg(self->name, argv[0], lisp_keyword("OPERANDS")); }
DEFUN("CONDITION-MESSAGE", condition_message, 1, 1, "(condition)",
      "Return the message of CONDITION, the text (format nil \"~a\" condition) gives.")
{ return lisp_condition_message(check_condition(self->name, argv[0])); }

/* ---- documentation ---- */
V builtins_function_doc(V fn)
{
    if (IS_PTR(fn) && OBJ(fn)->type == OT_BUILTIN && ((Builtin *)fn)->doc)
        return lisp_make_cstring(((Builtin *)fn)->doc);
    if (IS_PTR(fn) && OBJ(fn)->type == OT_CLOSURE) {
        V d = eval_closure_doc(fn);
        return IS_STRING(d) ? d : NIL;
    }
    return NIL;
}
V builtins_function_arglist(V fn)
{
    if (IS_PTR(fn) && OBJ(fn)->type == OT_BUILTIN)
        return lisp_make_cstring(((Builtin *)fn)->arglist ? ((Builtin *)fn)->arglist : "()");
    if (IS_PTR(fn) && OBJ(fn)->type == OT_CLOSURE) {
        V ll = eval_closure_lambda_list(fn);
        if (NILP(ll)) return lisp_make_cstring("()");
        V s = lisp_print_to_string(ll, 0);
        /* lower case, as the builtins' argument lists are written */
        for (size_t i = 0; i < STR(s)->len; i++) {
            char c = STR(s)->data[i];
            if (c >= 'A' && c <= 'Z') STR(s)->data[i] = (char)(c + 32);
        }
        return s;
    }
    return lisp_make_cstring("()");
}

DEFUN("DOCUMENTATION", documentation, 2, 2, "(name doc-type)",
      "Return the docstring of NAME: DOC-TYPE FUNCTION for its function, VARIABLE for its variable.")
{
    V x = argv[0], kind = argv[1];
    if (IS_FUNCTION(x)) return builtins_function_doc(x);
    check_symbol(self->name, x);
    if (name_is(kind, "VARIABLE")) return SYM(x)->doc_var;
    if (SYM(x)->function == UNBOUND) return NIL;
    return builtins_function_doc(SYM(x)->function);
}
DEFUN("%SET-DOCUMENTATION", set_documentation, 3, 3, "(name doc-type string)", "The setf expander of DOCUMENTATION.")
{
    check_symbol("(SETF DOCUMENTATION)", argv[0]);
    if (name_is(argv[1], "VARIABLE")) SYM(argv[0])->doc_var = argv[2];
    return argv[2];
}

void builtins_describe_function(V out, V sym)
{
    StrBuf b;
    sb_init(&b);
    V fn = SYM(sym)->function;
    V al = builtins_function_arglist(fn);
    GC_PROTECT(al);
    V doc = builtins_function_doc(fn);
    GC_UNPROTECT(1);
    const char *nm = STR(SYM(sym)->name)->data;
    const char *a = STR(al)->data;
    /* "(name args...)": the arglist string is itself parenthesised */
    sb_putc(&b, '(');
    for (const char *p = nm; *p; p++) sb_putc(&b, (char)((*p >= 'A' && *p <= 'Z') ? *p + 32 : *p));
    if (a[0] == '(' && a[1] != ')') { sb_putc(&b, ' '); sb_write(&b, a + 1, strlen(a) - 1); }
    else sb_putc(&b, ')');
    if (SYM(sym)->h.flags & SYM_MACRO) sb_puts(&b, "   [macro]");
    sb_putc(&b, '\n');
    if (IS_STRING(doc)) { sb_puts(&b, "  "); sb_puts(&b, STR(doc)->data); sb_putc(&b, '\n'); }
    else sb_puts(&b, "  (no documentation)\n");
    lisp_stream_write(out, b.data, b.len);
    sb_free(&b);
}

/* ---- load and require ---- */
DEFUN("LOAD", load, 1, -1, "(filespec &key verbose print if-does-not-exist)",
      "Read and evaluate the forms of the file FILESPEC one at a time; return T.")
{
    const char *path = lisp_designator_name(argv[0]);
    if (!IS_STRING(argv[0])) lisp_type_error(self->name, "FILESPEC", argv[0], "STRING");
    if (strlen(STR(argv[0])->data) != STR(argv[0])->len)
        lisp_error("FILE-ERROR", "%s: the pathname holds a NUL character", self->name);
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
        lisp_error("FILE-ERROR", "%s: cannot load %s: Is a directory", self->name, path);
    lisp_load_file(path);
    return T;
}
static V S_MODULES;
DEFUN("REQUIRE", require, 1, 2, "(module &optional pathname)",
      "Load the library file MODULE.lisp from the library folder, unless it was already required.")
{
    const char *nm = lisp_designator_name(argv[0]);
    if (!nm) lisp_type_error(self->name, "MODULE", argv[0], "STRING-DESIGNATOR");
    char low[256];
    size_t n = strlen(nm);
    if (n >= sizeof low - 8) lisp_error("FILE-ERROR", "%s: module name too long", self->name);
    for (size_t i = 0; i <= n; i++) low[i] = (char)((nm[i] >= 'A' && nm[i] <= 'Z') ? nm[i] + 32 : nm[i]);
    for (V l = SYM(S_MODULES)->value; IS_CONS(l); l = CDR(l))
        if (IS_STRING(CAR(l)) && !strcmp(STR(CAR(l))->data, low)) return NIL;
    StrBuf b;
    sb_init(&b);
    if (argc > 1 && IS_STRING(argv[1])) sb_puts(&b, STR(argv[1])->data);
    else sb_printf(&b, "%s/%s.lisp", lisp_library_dir(), low);
    FILE *f = fopen(b.data, "r");
    if (!f) {
        V msg = lisp_make_cstring(b.data);
        sb_free(&b);
        lisp_error("FILE-ERROR", "%s: cannot find the module %s (looked for %s)", self->name, nm, STR(msg)->data);
    }
    fclose(f);
    struct stat st;
    if (stat(b.data, &st) == 0 && S_ISDIR(st.st_mode)) {
        V msg = lisp_make_cstring(b.data);
        sb_free(&b);
        lisp_error("FILE-ERROR", "%s: cannot load %s: Is a directory", self->name, STR(msg)->data);
    }
    V name = lisp_make_cstring(low);
    SYM(S_MODULES)->value = lisp_cons(name, SYM(S_MODULES)->value);
    V path = lisp_make_cstring(b.data);
    sb_free(&b);
    GC_PROTECT(path);
    lisp_load_file(STR(path)->data);
    GC_UNPROTECT(1);
    return T;
}

/* ---- time and exit ---- */
static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}
static double start_time;
DEFUN("GET-INTERNAL-REAL-TIME", get_internal_real_time, 0, 0, "()",
      "Return the elapsed real time in internal time units (microseconds) since start-up.")
{ return MAKE_FIXNUM((intptr_t)((now_seconds() - start_time) * 1e6)); }
DEFUN("GET-INTERNAL-RUN-TIME", get_internal_run_time, 0, 0, "()",
      "Return the processor time used, in internal time units (microseconds).")
{ return MAKE_FIXNUM((intptr_t)((double)clock() * 1e6 / CLOCKS_PER_SEC)); }
DEFUN("%TIME-REPORT", time_report, 1, 1, "(start)", "Print the time since START (internal units) on *trace-output*.")
{
    double el = ((now_seconds() - start_time) * 1e6 - (double)FIXNUM_VAL(argv[0])) / 1e6;
    fflush(stdout);
    V es = SYM(S_STDERR_VAR)->value;
    char buf[128];
    int n = snprintf(buf, sizeof buf, "Evaluation took:\n  %.6f seconds of real time\n", el);
    if (IS_STREAM(es)) lisp_stream_write(es, buf, (size_t)n);
    return NIL;
}
DEFUN("QUIT", quit, 0, 1, "(&optional (code 0))", "Leave dessin with exit status CODE.")
{
    int code = argc ? (int)lisp_check_fixnum(self->name, "CODE", argv[0]) : 0;
    fflush(stdout);
    fflush(stderr);
    exit(code);
}
DEFUN("EXIT", exit, 0, -1, "(&key code)", "Leave dessin with exit status CODE (default 0).")
{
    int code = 0;
    if (argc == 1 && IS_FIXNUM(argv[0])) code = (int)FIXNUM_VAL(argv[0]);
    else if (argc >= 2) code = (int)lisp_check_fixnum(self->name, "CODE", argv[1]);
    fflush(stdout);
    fflush(stderr);
    exit(code);
}
DEFUN("GC", gc, 0, 0, "()", "Run the garbage collector; return NIL.") { lisp_gc(); return NIL; }
DEFUN("%ROOM", room, 0, 0, "()", "Return the peak resident memory of the process in kilobytes (VmHWM).")
{
    FILE *f = fopen("/proc/self/status", "r");
    long kb = -1;
    if (f) {
        char line[256];
        while (fgets(line, sizeof line, f))
            if (!strncmp(line, "VmHWM:", 6)) { kb = atol(line + 6); break; }
        fclose(f);
    }
    if (kb < 0) {
        struct rusage ru;
        getrusage(RUSAGE_SELF, &ru);
        kb = ru.ru_maxrss;
    }
    return MAKE_FIXNUM(kb);
}

DEFUN_MV("%GC-STATISTICS", gc_statistics, 0, 0, "()",
         "Return the number of garbage collections so far and the live heap size in bytes the\n"
         "latest one found: each object's cell and the data it owns (a string's bytes, a\n"
         "vector's items, ...), the size the next collection waits to double.")
{
    V vals[2] = { lisp_make_integer((intptr_t)gc_collections()),
                  lisp_make_integer((intptr_t)gc_live_bytes()) };
    return lisp_values(2, vals);
}

DEFUN("%SETF-FUNCTION-NAME", setf_function_name, 1, 1, "(symbol)",
      "The name of the function that (setf (SYMBOL ...) value) calls: %SET-SYMBOL.")
{
    check_symbol("SETF", argv[0]);
    StrBuf b;
    sb_init(&b);
    sb_puts(&b, "%SET-");
    sb_puts(&b, STR(SYM(argv[0])->name)->data);
    V s = symbols_intern_n(b.data, b.len);
    sb_free(&b);
    return s;
}
DEFUN("PROCLAIM", proclaim, 1, 1, "(declaration)", "Make a global declaration: (special var...) takes effect; others are ignored.")
{
    V d = argv[0];
    if (IS_CONS(d) && name_is(CAR(d), "SPECIAL"))
        for (V l = CDR(d); IS_CONS(l); l = CDR(l))
            if (IS_SYMBOL(CAR(l))) SYM(CAR(l))->h.flags |= SYM_SPECIAL;
    return NIL;
}

void lisp_define_macro(const char *name, BuiltinFn expander, const char *arglist, const char *doc)
{
    V sym = lisp_intern(name);
    GC_PROTECT(sym);
    V fn = lisp_make_builtin(name, expander, 1, 2, arglist, doc, 0);
    SYM(sym)->function = fn;
    SYM(sym)->h.flags |= SYM_MACRO;
    GC_UNPROTECT(1);
}

static void defconst(const char *name, V value)
{
    V s = lisp_intern(name);
    SYM(s)->value = value;
    SYM(s)->h.flags |= SYM_SPECIAL | SYM_CONSTANT;
}
static V defvar_c(const char *name, V value)
{
    V s = lisp_intern(name);
    SYM(s)->value = value;
    SYM(s)->h.flags |= SYM_SPECIAL;
    return s;
}

void builtins_boot(void)
{
    start_time = now_seconds();
    S_QUOTE = lisp_intern("QUOTE");
    S_FUNCTION = lisp_intern("FUNCTION");
    S_LAMBDA = lisp_intern("LAMBDA");
    S_AND_OPTIONAL = lisp_intern("&OPTIONAL");
    S_AND_REST = lisp_intern("&REST");
    S_AND_KEY = lisp_intern("&KEY");
    S_AND_AUX = lisp_intern("&AUX");
    S_AND_BODY = lisp_intern("&BODY");
    S_AND_WHOLE = lisp_intern("&WHOLE");
    S_AND_ENVIRONMENT = lisp_intern("&ENVIRONMENT");
    S_AND_ALLOW = lisp_intern("&ALLOW-OTHER-KEYS");
    S_DECLARE = lisp_intern("DECLARE");
    S_ERROR = lisp_intern("ERROR");
    S_CONDITION = lisp_intern("CONDITION");
    S_SETF = lisp_intern("SETF");
    S_LIST = lisp_intern("LIST");
    S_APPEND = lisp_intern("APPEND");
    S_LISTSTAR = lisp_intern("LIST*");
    S_FORMAT = lisp_intern("FORMAT");
    S_OTHERWISE = lisp_intern("OTHERWISE");
    S_DOCUMENTATION = lisp_intern("DOCUMENTATION");
    S_FORMAT_CONTROL = lisp_intern("FORMAT-CONTROL");
    S_FORMAT_ARGUMENTS = lisp_intern("FORMAT-ARGUMENTS");
    K_FORMAT_CONTROL = lisp_keyword("FORMAT-CONTROL");
    K_FORMAT_ARGUMENTS = lisp_keyword("FORMAT-ARGUMENTS");
    K_DATUM = lisp_keyword("DATUM");
    K_EXPECTED = lisp_keyword("EXPECTED-TYPE");
    last_condition = NIL;
    condition_init();
    stream_init();
    S_LOAD_PATHNAME = defvar_c("*LOAD-PATHNAME*", NIL);
    defvar_c("*LOAD-TRUENAME*", NIL);
    S_ARGS = defvar_c("*ARGS*", NIL);
    S_STAR1 = defvar_c("*", NIL);
    S_STAR2 = defvar_c("**", NIL);
    S_STAR3 = defvar_c("***", NIL);
    S_MODULES = defvar_c("*MODULES*", NIL);
    defvar_c("*FEATURES*", lisp_list(2, lisp_keyword("DESSIN"), lisp_keyword("COMMON-LISP")));
    defvar_c("*PACKAGE*", lisp_make_cstring("COMMON-LISP-USER"));
    defconst("INTERNAL-TIME-UNITS-PER-SECOND", MAKE_FIXNUM(1000000));
    defconst("MOST-POSITIVE-FIXNUM", MAKE_FIXNUM(FIXNUM_MAX));
    defconst("MOST-NEGATIVE-FIXNUM", MAKE_FIXNUM(FIXNUM_MIN));
    defconst("LAMBDA-LIST-KEYWORDS", lisp_list(8, S_AND_OPTIONAL, S_AND_REST, S_AND_KEY, S_AND_AUX,
                                               S_AND_BODY, S_AND_WHOLE, S_AND_ENVIRONMENT, S_AND_ALLOW));
    defconst("CALL-ARGUMENTS-LIMIT", MAKE_FIXNUM(1 << 20));
    defconst("MULTIPLE-VALUES-LIMIT", MAKE_FIXNUM(MV_LIMIT));
}

void builtins_mark_standard(void) { symbols_each(mark_standard, NULL); }

void init_builtins(void)
{
    REGISTER(eval); REGISTER(macroexpand_1); REGISTER(macroexpand); REGISTER(macro_function);
    REGISTER(special_operator_p); REGISTER(values); REGISTER(values_list);
    REGISTER(symbol_name); REGISTER(symbol_value); REGISTER(set); REGISTER(set_symbol_value);
    REGISTER(boundp); REGISTER(makunbound); REGISTER(fboundp); REGISTER(fmakunbound);
    REGISTER(symbol_function); REGISTER(fdefinition); REGISTER(set_symbol_function);
    REGISTER(set_fdefinition); REGISTER(symbol_plist); REGISTER(get); REGISTER(set_get);
    REGISTER(gensym); REGISTER(make_symbol); REGISTER(intern); REGISTER(constantp);
    REGISTER(typep); REGISTER(type_of);
    REGISTER(error); REGISTER(signal); REGISTER(warn); REGISTER(make_condition);
    REGISTER(simple_condition_format_control); REGISTER(simple_condition_format_arguments);
    REGISTER(type_error_datum); REGISTER(type_error_expected_type); REGISTER(condition_message);
    REGISTER(condition_slot); REGISTER(condition_set_slot); REGISTER(cell_error_name); REGISTER(arithmetic_error_operation);
    REGISTER(arithmetic_error_operands);
    REGISTER(documentation); REGISTER(set_documentation);
    REGISTER(load); REGISTER(require);
    REGISTER(get_internal_real_time); REGISTER(get_internal_run_time); REGISTER(time_report);
    REGISTER(quit); REGISTER(exit); REGISTER(gc); REGISTER(room); REGISTER(gc_statistics);
    REGISTER(setf_function_name); REGISTER(proclaim);
}
