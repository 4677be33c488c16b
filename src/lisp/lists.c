/* lists.c — conses and the basic list functions (car/cdr family, list, append, reverse,
 * nth, mapcar ...), the type predicates and eq/eql/equal/equalp, and funcall/apply.
 * Searching and sorting of sequences live in sequences.c. */
#include "lisp/core.h"
#include "lisp/eval.h"
#include "lisp/lists.h"
#include <string.h>

static V check_list(const char *fn, V v)
{
    if (!NILP(v) && !IS_CONS(v)) lisp_type_error(fn, "LIST", v, "LIST");
    return v;
}
static V car_of(const char *fn, V v) { check_list(fn, v); return NILP(v) ? NIL : CAR(v); }
static V cdr_of(const char *fn, V v) { check_list(fn, v); return NILP(v) ? NIL : CDR(v); }

static intptr_t proper_length(const char *fn, V l)
{
    intptr_t n = lisp_list_length(l);
    if (n < 0) lisp_type_error(fn, "LIST", l, "PROPER-LIST");
    return n;
}

DEFUN("CONS", cons, 2, 2, "(car cdr)", "Return a new cons of CAR and CDR.")
{ return lisp_cons(argv[0], argv[1]); }
DEFUN("CAR", car, 1, 1, "(list)", "Return the first element of LIST (NIL for NIL).")
{ return car_of(self->name, argv[0]); }
DEFUN("CDR", cdr, 1, 1, "(list)", "Return LIST without its first element (NIL for NIL).")
{ return cdr_of(self->name, argv[0]); }
DEFUN("FIRST", first, 1, 1, "(list)", "Return the first element of LIST.")
{ return car_of(self->name, argv[0]); }
DEFUN("REST", rest, 1, 1, "(list)", "Return LIST without its first element.")
{ return cdr_of(self->name, argv[0]); }

/* c[ad]{2,3}r: the letters after C, applied right to left */
static V cxr(const char *name, V v)
{
    size_t n = strlen(name);
    for (size_t i = n - 2; i >= 1; i--) {
        v = name[i] == 'A' ? car_of(name, v) : cdr_of(name, v);
        if (i == 1) break;
    }
    return v;
}
#define CXR(lname, cname) \
    DEFUN(lname, cname, 1, 1, "(list)", "Return the " lname " of LIST: the composition of CAR and CDR its letters name.") \
    { return cxr(lname, argv[0]); }
CXR("CAAR", caar) CXR("CADR", cadr) CXR("CDAR", cdar) CXR("CDDR", cddr)
CXR("CAAAR", caaar) CXR("CAADR", caadr) CXR("CADAR", cadar) CXR("CADDR", caddr)
CXR("CDAAR", cdaar) CXR("CDADR", cdadr) CXR("CDDAR", cddar) CXR("CDDDR", cdddr)

static V nth_of(const char *fn, intptr_t n, V l)
{
    for (intptr_t i = 0; i < n && IS_CONS(l); i++) l = CDR(l);
    return car_of(fn, l);
}
DEFUN("SECOND", second, 1, 1, "(list)", "Return the second element of LIST.") { return nth_of(self->name, 1, argv[0]); }
DEFUN("THIRD", third, 1, 1, "(list)", "Return the third element of LIST.") { return nth_of(self->name, 2, argv[0]); }
DEFUN("FOURTH", fourth, 1, 1, "(list)", "Return the fourth element of LIST.") { return nth_of(self->name, 3, argv[0]); }
DEFUN("FIFTH", fifth, 1, 1, "(list)", "Return the fifth element of LIST.") { return nth_of(self->name, 4, argv[0]); }

static intptr_t index_arg(const char *fn, V v)
{
    if (!IS_FIXNUM(v) || FIXNUM_VAL(v) < 0) lisp_type_error(fn, "N", v, "(INTEGER 0)");
    return FIXNUM_VAL(v);
}
DEFUN("NTH", nth, 2, 2, "(n list)", "Return element N (from 0) of LIST, or NIL past its end.")
{ return nth_of(self->name, index_arg(self->name, argv[0]), check_list(self->name, argv[1])); }
DEFUN("NTHCDR", nthcdr, 2, 2, "(n list)", "Return LIST after N applications of CDR.")
{
    intptr_t n = index_arg(self->name, argv[0]);
    V l = argv[1];
    /* stop at the end: a huge N on a short list must not spin through NILs */
    for (intptr_t i = 0; i < n && !NILP(l); i++) l = cdr_of(self->name, l);
    return l;
}

DEFUN("LIST", list, 0, -1, "(&rest objects)", "Return a new list of OBJECTS.")
{
    V r = NIL;
    GC_PROTECT(r);
    for (int i = argc; i-- > 0;) r = lisp_cons(argv[i], r);
    GC_UNPROTECT(1);
    return r;
}
DEFUN("LIST*", list_star, 1, -1, "(object &rest objects)",
      "Return a list of the arguments whose last argument is the tail: (list* 1 2 '(3)) is (1 2 3).")
{
    V r = argv[argc - 1];
    GC_PROTECT(r);
    for (int i = argc - 1; i-- > 0;) r = lisp_cons(argv[i], r);
    GC_UNPROTECT(1);
    return r;
}

DEFUN("LENGTH", length, 1, 1, "(sequence)", "Return the number of elements of SEQUENCE.")
{
    V s = argv[0];
    if (IS_STRING(s)) return MAKE_FIXNUM((intptr_t)STR(s)->len);
    if (IS_VECTOR(s)) return MAKE_FIXNUM((intptr_t)VEC(s)->len);
    if (!NILP(s) && !IS_CONS(s)) lisp_type_error(self->name, "SEQUENCE", s, "SEQUENCE");
    return MAKE_FIXNUM(proper_length(self->name, s));
}

DEFUN("APPEND", append, 0, -1, "(&rest lists)",
      "Return a new list of the elements of LISTS in order; the last list is shared, not copied.")
{
    if (argc == 0) return NIL;
    V head = NIL, tail = NIL;
    GC_PROTECT2(head, tail);
    for (int i = 0; i < argc - 1; i++) {
        proper_length(self->name, argv[i]);
        for (V l = argv[i]; IS_CONS(l); l = CDR(l)) {
            V c = lisp_cons(CAR(l), NIL);
            if (NILP(head)) head = c; else CDR(tail) = c;
            tail = c;
        }
    }
    if (NILP(head)) head = argv[argc - 1]; else CDR(tail) = argv[argc - 1];
    GC_UNPROTECT(2);
    return head;
}

DEFUN("NCONC", nconc, 0, -1, "(&rest lists)", "Join LISTS destructively, changing the last cdr of each.")
{
    V head = NIL, tail = NIL;
    for (int i = 0; i < argc; i++) {
        V l = argv[i];
        if (NILP(l)) continue;
        if (i < argc - 1) check_list(self->name, l);
        if (NILP(head)) head = l; else CDR(tail) = l;
        if (!IS_CONS(l)) break;
        tail = l;
        while (IS_CONS(CDR(tail))) tail = CDR(tail);
    }
    return head;
}

DEFUN("REVERSE", reverse, 1, 1, "(sequence)", "Return a new sequence of SEQUENCE's elements in reverse order.")
{
    V s = argv[0];
    if (IS_STRING(s)) {
        V r = lisp_make_string(STR(s)->data, STR(s)->len);
        size_t n = STR(r)->len;
        for (size_t i = 0; i < n / 2; i++) {
            char c = STR(r)->data[i];
            STR(r)->data[i] = STR(r)->data[n - 1 - i];
            STR(r)->data[n - 1 - i] = c;
        }
        return r;
    }
    if (IS_VECTOR(s)) {
        size_t n = VEC(s)->len;
        V r = lisp_make_vector(n, NIL);
        for (size_t i = 0; i < n; i++) VEC(r)->items[i] = VEC(s)->items[n - 1 - i];
        return r;
    }
    proper_length(self->name, s);
    V r = NIL;
    GC_PROTECT(r);
    for (V l = s; IS_CONS(l); l = CDR(l)) r = lisp_cons(CAR(l), r);
    GC_UNPROTECT(1);
    return r;
}
DEFUN("NREVERSE", nreverse, 1, 1, "(sequence)", "Reverse SEQUENCE destructively and return it.")
{
    V s = argv[0];
    if (IS_STRING(s) || IS_VECTOR(s)) {
        size_t n = IS_STRING(s) ? STR(s)->len : VEC(s)->len;
        for (size_t i = 0; i < n / 2; i++) {
            if (IS_STRING(s)) { char c = STR(s)->data[i]; STR(s)->data[i] = STR(s)->data[n - 1 - i]; STR(s)->data[n - 1 - i] = c; }
            else { V c = VEC(s)->items[i]; VEC(s)->items[i] = VEC(s)->items[n - 1 - i]; VEC(s)->items[n - 1 - i] = c; }
        }
        return s;
    }
    proper_length(self->name, s);
    return list_reverse_in_place(s);
}

DEFUN("LAST", last, 1, 2, "(list &optional (n 1))", "Return the last N conses of LIST.")
{
    V l = check_list(self->name, argv[0]);
    intptr_t n = argc > 1 ? index_arg(self->name, argv[1]) : 1;
    V lead = l;
    for (intptr_t i = 0; i < n && IS_CONS(lead); i++) lead = CDR(lead);
    while (IS_CONS(lead)) { lead = CDR(lead); l = CDR(l); }
    return l;
}
DEFUN("BUTLAST", butlast, 1, 2, "(list &optional (n 1))", "Return a copy of LIST without its last N elements.")
{
    intptr_t len = proper_length(self->name, argv[0]);
    intptr_t n = argc > 1 ? index_arg(self->name, argv[1]) : 1;
    V head = NIL, tail = NIL;
    GC_PROTECT2(head, tail);
    V l = argv[0];
    for (intptr_t i = 0; i < len - n; i++, l = CDR(l)) {
        V c = lisp_cons(CAR(l), NIL);
        if (NILP(head)) head = c; else CDR(tail) = c;
        tail = c;
    }
    GC_UNPROTECT(2);
    return head;
}
DEFUN("COPY-LIST", copy_list, 1, 1, "(list)", "Return a copy of the conses of LIST's top level.")
{
    V head = NIL, tail = NIL, l = check_list(self->name, argv[0]);
    GC_PROTECT2(head, tail);
    for (; IS_CONS(l); l = CDR(l)) {
        V c = lisp_cons(CAR(l), NIL);
        if (NILP(head)) head = c; else CDR(tail) = c;
        tail = c;
    }
    if (NILP(head)) head = l; else CDR(tail) = l;
    GC_UNPROTECT(2);
    return head;
}
static V copy_tree(V t)
{
    if (!IS_CONS(t)) return t;
    CHECK_CSTACK();
    V a = copy_tree(CAR(t));
    GC_PROTECT(a);
    V d = copy_tree(CDR(t));
    GC_PROTECT(d);
    V r = lisp_cons(a, d);
    GC_UNPROTECT(2);
    return r;
}
DEFUN("COPY-TREE", copy_tree, 1, 1, "(tree)", "Return a copy of TREE: every cons copied, the leaves shared.")
{ return copy_tree(argv[0]); }

/* ---- mapping ---- */
/* Calls fn on the cars (or, with on_tails, the tails) of the lists; collects per mode.
 * MAP_NCONC joins the results as SBCL's MAPCAN function does: a NIL result is passed over,
 * any other becomes the cdr of the last cons collected so far (the head while there is none),
 * and a cons result's last cons is the next place; so an atom result is replaced by the next
 * non-NIL one, and kept only at the end. */
enum { MAP_LIST, MAP_NONE, MAP_NCONC };
static V map_lists(const char *name, int argc, V *argv, int on_tails, int mode)
{
    int nl = argc - 1;
    for (int i = 1; i < argc; i++) check_list(name, argv[i]);
    V head = NIL, tail = NIL, item = NIL;
    V *cur = vs_sp;
    for (int i = 0; i < nl; i++) *vs_sp++ = argv[1 + i];
    V *callargs = vs_sp;
    vs_sp += nl;
    for (int i = 0; i < nl; i++) callargs[i] = NIL;
    GC_PROTECT3(head, tail, item);
    for (;;) {
        int done = 0;
        for (int i = 0; i < nl; i++) {
            if (!IS_CONS(cur[i])) { done = 1; break; }
            callargs[i] = on_tails ? cur[i] : CAR(cur[i]);
        }
        if (done) break;
        for (int i = 0; i < nl; i++) cur[i] = CDR(cur[i]);
        item = lisp_funcall(argv[0], nl, callargs);
        if (mode == MAP_LIST) {
            V c = lisp_cons(item, NIL);
            if (NILP(head)) head = c; else CDR(tail) = c;
            tail = c;
        } else if (mode == MAP_NCONC && !NILP(item)) {
            if (NILP(tail)) head = item; else CDR(tail) = item;
            if (IS_CONS(item)) {
                tail = item;
                while (IS_CONS(CDR(tail))) tail = CDR(tail);
            }
        }
    }
    GC_UNPROTECT(3);
    vs_sp = cur;
    return mode == MAP_NONE ? argv[1] : head;
}
#define MAP_FN(LN, CN, ARGS, ON_TAILS, MODE, DOC) \
    DEFUN(LN, CN, 2, -1, ARGS, DOC) { return map_lists(self->name, argc, argv, ON_TAILS, MODE); }
#define MAP_ARGS "(function list &rest more-lists)"
MAP_FN("MAPCAR", mapcar, MAP_ARGS, 0, MAP_LIST,
       "Return the list of FUNCTION applied to successive elements of the lists, up to the "
       "shortest.")
MAP_FN("MAPC", mapc, MAP_ARGS, 0, MAP_NONE,
       "Apply FUNCTION to successive elements of the lists for effect; return the first list.")
MAP_FN("MAPCAN", mapcan, MAP_ARGS, 0, MAP_NCONC, "Like MAPCAR, but join the results with NCONC.")
MAP_FN("MAPLIST", maplist, MAP_ARGS, 1, MAP_LIST,
       "Return the list of FUNCTION applied to successive tails of the lists.")
MAP_FN("MAPL", mapl, MAP_ARGS, 1, MAP_NONE,
       "Apply FUNCTION to successive tails of the lists for effect; return the first list.")
MAP_FN("MAPCON", mapcon, "(function list &rest lists)", 1, MAP_NCONC,
       "Call FUNCTION on successive tails of the lists and NCONC the results.")

DEFUN_MV("FUNCALL", funcall, 1, -1, "(function &rest arguments)", "Call FUNCTION with ARGUMENTS.")
{
    /* argv sits on the value stack with argv[-1] free, so argv[1..] can be passed in place */
    return lisp_funcall(argv[0], argc - 1, argv + 1);
}
DEFUN_MV("APPLY", apply, 1, -1, "(function &rest arguments)",
      "Call FUNCTION with ARGUMENTS, the last of which is a list of further arguments.")
{
    V last = argv[argc - 1];
    proper_length(self->name, last);
    V *base = vs_sp;
    *vs_sp++ = argv[0];
    int n = 0;
    for (int i = 1; i < argc - 1; i++) { *vs_sp++ = argv[i]; n++; }
    for (V l = last; IS_CONS(l); l = CDR(l)) {
        if (vs_sp + 2 >= vs_limit) lisp_stack_overflow();
        *vs_sp++ = CAR(l);
        n++;
    }
    V r = lisp_funcall(argv[0], n, base + 1);
    vs_sp = base;
    return r;
}
DEFUN("IDENTITY", identity, 1, 1, "(object)", "Return OBJECT.") { return argv[0]; }

/* ---- predicates ---- */
DEFUN("NULL", null, 1, 1, "(object)", "True if OBJECT is NIL.") { return BOOL(NILP(argv[0])); }
DEFUN("NOT", not, 1, 1, "(object)", "True if OBJECT is NIL.") { return BOOL(NILP(argv[0])); }
DEFUN("ENDP", endp, 1, 1, "(list)", "True if LIST is empty; an error if it is not a list.")
{
    if (!NILP(argv[0]) && !IS_CONS(argv[0])) lisp_type_error(self->name, "LIST", argv[0], "LIST");
    return BOOL(NILP(argv[0]));
}
DEFUN("ATOM", atom, 1, 1, "(object)", "True if OBJECT is not a cons.") { return BOOL(!IS_CONS(argv[0])); }
DEFUN("CONSP", consp, 1, 1, "(object)", "True if OBJECT is a cons.") { return BOOL(IS_CONS(argv[0])); }
DEFUN("LISTP", listp, 1, 1, "(object)", "True if OBJECT is a cons or NIL.") { return BOOL(IS_CONS(argv[0]) || NILP(argv[0])); }
DEFUN("SYMBOLP", symbolp, 1, 1, "(object)", "True if OBJECT is a symbol.") { return BOOL(IS_SYMBOL(argv[0])); }
DEFUN("STRINGP", stringp, 1, 1, "(object)", "True if OBJECT is a string.") { return BOOL(IS_STRING(argv[0])); }
DEFUN("CHARACTERP", characterp, 1, 1, "(object)", "True if OBJECT is a character.") { return BOOL(IS_CHAR(argv[0])); }
DEFUN("FUNCTIONP", functionp, 1, 1, "(object)", "True if OBJECT is a function.")
{ return BOOL(IS_FUNCTION(argv[0]) && !(OBJ(argv[0])->flags & CLO_MACRO && OBJ(argv[0])->type == OT_CLOSURE)); }
DEFUN("VECTORP", vectorp, 1, 1, "(object)", "True if OBJECT is a vector (strings are vectors).")
{ return BOOL(IS_VECTOR(argv[0]) || IS_STRING(argv[0])); }
DEFUN("KEYWORDP", keywordp, 1, 1, "(object)", "True if OBJECT is a keyword.")
{ return BOOL(IS_SYMBOL(argv[0]) && (SYM(argv[0])->h.flags & SYM_KEYWORD)); }
DEFUN("EQ", eq, 2, 2, "(x y)", "True if X and Y are the same object.") { return BOOL(argv[0] == argv[1]); }
DEFUN("EQL", eql, 2, 2, "(x y)", "True if X and Y are EQ, or numbers of one type and value, or equal characters.")
{ return BOOL(lisp_eql(argv[0], argv[1])); }
DEFUN("EQUAL", equal, 2, 2, "(x y)", "True if X and Y are structurally alike: EQL atoms, equal conses, equal strings.")
{ return BOOL(lisp_equal(argv[0], argv[1])); }
DEFUN("EQUALP", equalp, 2, 2, "(x y)",
      "Like EQUAL but numbers compare with =, characters and strings ignore case, vectors and hash tables by content.")
{ return BOOL(lisp_equalp(argv[0], argv[1])); }

DEFUN("RPLACA", rplaca, 2, 2, "(cons object)", "Set the car of CONS to OBJECT; return CONS.")
{ if (!IS_CONS(argv[0])) lisp_type_error(self->name, "CONS", argv[0], "CONS"); CAR(argv[0]) = argv[1]; return argv[0]; }
DEFUN("RPLACD", rplacd, 2, 2, "(cons object)", "Set the cdr of CONS to OBJECT; return CONS.")
{ if (!IS_CONS(argv[0])) lisp_type_error(self->name, "CONS", argv[0], "CONS"); CDR(argv[0]) = argv[1]; return argv[0]; }

/* setf places of the list accessors: (%set-F args... value) */
static V set_car(const char *fn, V c, V v)
{ if (!IS_CONS(c)) lisp_type_error(fn, "LIST", c, "CONS"); CAR(c) = v; return v; }
static V set_cdr(const char *fn, V c, V v)
{ if (!IS_CONS(c)) lisp_type_error(fn, "LIST", c, "CONS"); CDR(c) = v; return v; }
DEFUN("%SET-CAR", set_car, 2, 2, "(list value)", "The setf expander of CAR.") { return set_car("(SETF CAR)", argv[0], argv[1]); }
DEFUN("%SET-CDR", set_cdr, 2, 2, "(list value)", "The setf expander of CDR.") { return set_cdr("(SETF CDR)", argv[0], argv[1]); }
DEFUN("%SET-FIRST", set_first, 2, 2, "(list value)", "The setf expander of FIRST.") { return set_car("(SETF FIRST)", argv[0], argv[1]); }
DEFUN("%SET-REST", set_rest, 2, 2, "(list value)", "The setf expander of REST.") { return set_cdr("(SETF REST)", argv[0], argv[1]); }
static V nthcons(const char *fn, intptr_t n, V l)
{
    for (intptr_t i = 0; i < n && IS_CONS(l); i++) l = CDR(l);
    if (!IS_CONS(l)) lisp_error("ERROR", "%s: the list is too short", fn);
    return l;
}
DEFUN("%SET-SECOND", set_second, 2, 2, "(list value)", "The setf expander of SECOND.") { return set_car("(SETF SECOND)", nthcons("(SETF SECOND)", 1, argv[0]), argv[1]); }
DEFUN("%SET-THIRD", set_third, 2, 2, "(list value)", "The setf expander of THIRD.") { return set_car("(SETF THIRD)", nthcons("(SETF THIRD)", 2, argv[0]), argv[1]); }
DEFUN("%SET-CADR", set_cadr, 2, 2, "(list value)", "The setf expander of CADR.") { return set_car("(SETF CADR)", nthcons("(SETF CADR)", 1, argv[0]), argv[1]); }
DEFUN("%SET-CDDR", set_cddr, 2, 2, "(list value)", "The setf expander of CDDR.") { return set_cdr("(SETF CDDR)", nthcons("(SETF CDDR)", 1, argv[0]), argv[1]); }
DEFUN("%SET-CAAR", set_caar, 2, 2, "(list value)", "The setf expander of CAAR.")
{ return set_car("(SETF CAAR)", car_of("(SETF CAAR)", argv[0]), argv[1]); }
DEFUN("%SET-CDAR", set_cdar, 2, 2, "(list value)", "The setf expander of CDAR.")
{ return set_cdr("(SETF CDAR)", car_of("(SETF CDAR)", argv[0]), argv[1]); }
DEFUN("%SET-NTH", set_nth, 3, 3, "(n list value)", "The setf expander of NTH.")
{ return set_car("(SETF NTH)", nthcons("(SETF NTH)", index_arg("(SETF NTH)", argv[0]), argv[1]), argv[2]); }

V list_reverse_in_place(V l)
{
    V r = NIL;
    while (IS_CONS(l)) { V next = CDR(l); CDR(l) = r; r = l; l = next; }
    return r;
}

void init_lists(void)
{
    REGISTER(cons); REGISTER(car); REGISTER(cdr); REGISTER(first); REGISTER(rest);
    REGISTER(caar); REGISTER(cadr); REGISTER(cdar); REGISTER(cddr);
    REGISTER(caaar); REGISTER(caadr); REGISTER(cadar); REGISTER(caddr);
    REGISTER(cdaar); REGISTER(cdadr); REGISTER(cddar); REGISTER(cdddr);
    REGISTER(second); REGISTER(third); REGISTER(fourth); REGISTER(fifth);
    REGISTER(nth); REGISTER(nthcdr); REGISTER(list); REGISTER(list_star); REGISTER(length);
    REGISTER(append); REGISTER(nconc); REGISTER(reverse); REGISTER(nreverse); REGISTER(last);
    REGISTER(butlast); REGISTER(copy_list); REGISTER(copy_tree);
    REGISTER(mapcar); REGISTER(mapc); REGISTER(mapcan); REGISTER(maplist); REGISTER(mapl);
    REGISTER(mapcon);
    REGISTER(funcall); REGISTER(apply); REGISTER(identity);
    REGISTER(null); REGISTER(not); REGISTER(endp); REGISTER(atom); REGISTER(consp); REGISTER(listp);
    REGISTER(symbolp); REGISTER(stringp); REGISTER(characterp); REGISTER(functionp);
    REGISTER(vectorp); REGISTER(keywordp); REGISTER(eq); REGISTER(eql); REGISTER(equal);
    REGISTER(equalp); REGISTER(rplaca); REGISTER(rplacd);
    REGISTER(set_car); REGISTER(set_cdr); REGISTER(set_first); REGISTER(set_rest);
    REGISTER(set_second); REGISTER(set_third); REGISTER(set_cadr); REGISTER(set_cddr);
    REGISTER(set_caar); REGISTER(set_cdar); REGISTER(set_nth);
}
