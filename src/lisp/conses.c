/* conses.c — the list functions that take :test and :key or walk whole lists and trees:
 * member, assoc and rassoc, property lists, list sets, subst and sublis, tree-equal,
 * make-list and the other list helpers. They match with the machinery of sequences.h. */
#include "lisp/sequences.h"

#include <string.h>

/* ---- member, assoc, rassoc ---------------------------------------------------------- */

/* The test of a builtin whose arglist ends in &key key test test-not (in that order), from
 * the keyword arguments at argv[start..]. */
static void test_keys(const struct BuiltinSpec *self, int argc, V *argv, int start, SeqTest *t)
{
    V k[3];
    lisp_keys(self, argc, argv, start, k);
    seq_make_test(self->name, k[1], k[2], k[0], t);
}

/* The predicate PRED of a builtin whose arglist ends in &key key, as a SeqTest (negate for
 * -if-not). */
static void pred_keys(const struct BuiltinSpec *self, int argc, V *argv, int start, V pred,
                      int negate, SeqTest *t)
{
    V k[1];
    lisp_keys(self, argc, argv, start, k);
    seq_make_pred(pred, k[0], negate, t);
}

/* ITEM LIST &key key test test-not (kind 0), or PREDICATE LIST &key key (kind 1: -if,
 * kind 2: -if-not), as member and assoc take them. */
static void match_args(const struct BuiltinSpec *self, int argc, V *argv, int kind, SeqMatch *m)
{
    if (kind == 0) test_keys(self, argc, argv, 2, &m->t);
    else pred_keys(self, argc, argv, 2, argv[0], kind == 2, &m->t);
    m->is_pred = kind != 0;
    m->item = argv[0];
}

/* What member, assoc and rassoc match in each element of their list: the element (member,
 * which returns the tail it heads), or the car or cdr of a pair (assoc and rassoc, which
 * return the pair and pass over NIL elements). */
enum { IN_TAIL, IN_CAR, IN_CDR };

static V list_find(const struct BuiltinSpec *self, int argc, V *argv, int kind, int part)
{
    const char *fn = self->name, *arg = part == IN_TAIL ? "LIST" : "ALIST";
    SeqMatch m;
    match_args(self, argc, argv, kind, &m);
    V l = argv[1];
    size_t polls = 0;
    seq_check_list(fn, arg, l);
    for (; !NILP(l); SEQ_LIST_NEXT(fn, arg, l)) {
        SEQ_POLL(polls);
        V x = CAR(l);
        if (part == IN_TAIL) {
            if (seq_match(&m, x)) return l;
            continue;
        }
        if (NILP(x)) continue;
        if (!IS_CONS(x)) lisp_type_error(fn, arg, x, "LIST");
        if (seq_match(&m, part == IN_CDR ? CDR(x) : CAR(x))) return x;
    }
    return NIL;
}

/* NAME (ITEM LIST-ARG &key key test test-not), NAME-IF and NAME-IF-NOT (PREDICATE LIST-ARG
 * &key key), matching PART of each element. */
#define FIND_FAMILY(LN, CN, LIST_ARG, PART, DOC, DOC_IF, DOC_IF_NOT) \
    DEFUN(LN, CN, 2, -1, "(item " LIST_ARG " &key key test test-not)", DOC) \
    { return list_find(self, argc, argv, 0, PART); } \
    DEFUN(LN "-IF", CN##_if, 2, -1, "(predicate " LIST_ARG " &key key)", DOC_IF) \
    { return list_find(self, argc, argv, 1, PART); } \
    DEFUN(LN "-IF-NOT", CN##_if_not, 2, -1, "(predicate " LIST_ARG " &key key)", DOC_IF_NOT) \
    { return list_find(self, argc, argv, 2, PART); }

FIND_FAMILY("MEMBER", member, "list", IN_TAIL,
            "Return the tail of LIST whose first element satisfies the test against ITEM, or NIL.",
            "Return the tail of LIST whose first element satisfies PREDICATE, or NIL.",
            "Return the tail of LIST whose first element does not satisfy PREDICATE, or NIL.")
FIND_FAMILY("ASSOC", assoc, "alist", IN_CAR,
            "Return the first pair of ALIST whose car satisfies the test against ITEM, or NIL.",
            "Return the first pair of ALIST whose car satisfies PREDICATE, or NIL.",
            "Return the first pair of ALIST whose car does not satisfy PREDICATE, or NIL.")
FIND_FAMILY("RASSOC", rassoc, "alist", IN_CDR,
            "Return the first pair of ALIST whose cdr satisfies the test against ITEM, or NIL.",
            "Return the first pair of ALIST whose cdr satisfies PREDICATE, or NIL.",
            "Return the first pair of ALIST whose cdr does not satisfy PREDICATE, or NIL.")

/* ---- property lists ----------------------------------------------------------------- */

static void plist_error(const char *fn, V plist)
{
    V s = lisp_print_to_string(plist, 1);
    lisp_error("TYPE-ERROR", "%s: malformed property list: %s", fn, STR(s)->data);
}

DEFUN("GETF", getf, 2, 3, "(plist indicator &optional default)",
      "The value after INDICATOR in the property list PLIST, or DEFAULT (NIL).")
{
    V l = argv[0];
    size_t polls = 0;
    for (; IS_CONS(l); l = CDR(CDR(l))) {
        SEQ_POLL(polls);
        if (!IS_CONS(CDR(l))) plist_error(self->name, argv[0]);
        if (CAR(l) == argv[1]) return CAR(CDR(l));
    }
    if (!NILP(l)) plist_error(self->name, argv[0]);
    return argc > 2 ? argv[2] : NIL;
}

DEFUN("%PUTF", putf, 3, 3, "(plist indicator value)",
      "Set INDICATOR's value in PLIST, destructively; return the plist (new if it grew).")
{
    (void)argc;
    const char *fn = "GETF";   /* errors name the place the program wrote, (setf (getf ..)) */
    V l = argv[0];
    size_t polls = 0;
    for (; IS_CONS(l); l = CDR(CDR(l))) {
        SEQ_POLL(polls);
        if (!IS_CONS(CDR(l))) plist_error(fn, argv[0]);
        if (CAR(l) == argv[1]) { CAR(CDR(l)) = argv[2]; return argv[0]; }
    }
    if (!NILP(l)) plist_error(fn, argv[0]);
    V tail = lisp_cons(argv[2], argv[0]);
    GC_PROTECT(tail);
    V r = lisp_cons(argv[1], tail);
    GC_UNPROTECT(1);
    return r;
}

DEFUN("%REMF", remf, 2, 2, "(plist indicator)",
      "Remove INDICATOR from PLIST destructively: (new-plist . removed-p), for REMF.")
{
    (void)argc;
    V l = argv[0], prev = NIL, result = argv[0];
    int found = 0;
    size_t polls = 0;
    for (; IS_CONS(l); prev = CDR(l), l = CDR(CDR(l))) {
        SEQ_POLL(polls);
        if (!IS_CONS(CDR(l))) plist_error("REMF", argv[0]);   /* the macro the program wrote */
        if (CAR(l) == argv[1]) {
            if (NILP(prev)) result = CDR(CDR(l)); else CDR(prev) = CDR(CDR(l));
            found = 1;
            break;
        }
    }
    return lisp_cons(result, BOOL(found));
}

static V expand_remf(int argc, V *argv)
{
    (void)argc;
    V form = argv[0];
    if (lisp_list_length(form) != 3) lisp_error("PROGRAM-ERROR", "REMF: wants a place and an indicator");
    V place = CAR(CDR(form)), ind = CAR(CDR(CDR(form)));
    V g = lisp_funcall(lisp_intern("GENSYM"), 0, NULL), a = NIL, b = NIL, c = NIL;
    GC_PROTECT4(g, a, b, c);
    a = lisp_list(3, lisp_intern("%REMF"), place, ind);       /* (%remf place ind) */
    a = lisp_list(1, lisp_list(2, g, a));                      /* ((g (%remf ...))) */
    b = lisp_list(2, lisp_intern("CAR"), g);
    b = lisp_list(3, lisp_intern("SETF"), place, b);           /* (setf place (car g)) */
    c = lisp_list(2, lisp_intern("CDR"), g);
    V r = lisp_list(4, lisp_intern("LET"), a, b, c);
    GC_UNPROTECT(4);
    return r;
}

DEFUN_MV("GET-PROPERTIES", get_properties, 2, 2, "(plist indicator-list)",
         "Find the first indicator of PLIST that is in INDICATOR-LIST: its indicator, value "
         "and tail.")
{
    (void)argc;
    V l = argv[0];
    size_t polls = 0;
    for (; IS_CONS(l) && IS_CONS(CDR(l)); l = CDR(CDR(l)), SEQ_POLL(polls))
        for (V i = argv[1]; IS_CONS(i); i = CDR(i))
            if (CAR(i) == CAR(l)) {
                V vals[3] = { CAR(l), CAR(CDR(l)), l };
                return lisp_values(3, vals);
            }
    V vals[3] = { NIL, NIL, NIL };
    return lisp_values(3, vals);
}

/* ---- list sets ---------------------------------------------------------------------- */

/* is (key x) in list under t (with t's key applied to list elements)? */
static int in_set(SeqTest *t, V kx, V list)
{
    size_t polls = 0;
    for (V l = list; IS_CONS(l); l = CDR(l)) {
        if (seq_test_elt(t, kx, CAR(l))) return 1;
        SEQ_POLL(polls);
    }
    return 0;
}

static void set_args(const struct BuiltinSpec *self, int argc, V *argv, SeqTest *t)
{
    const char *fn = self->name;
    test_keys(self, argc, argv, 2, t);
    seq_check_list(fn, "LIST1", argv[0]);
    seq_check_list(fn, "LIST2", argv[1]);
    if (lisp_list_length(argv[0]) < 0) lisp_type_error(fn, "LIST1", argv[0], "PROPER LIST");
    if (lisp_list_length(argv[1]) < 0) lisp_type_error(fn, "LIST2", argv[1], "PROPER LIST");
}

/* the elements of `from` not in (or in) `other`, pushed onto `acc` in order */
static V push_filtered(SeqTest *t, V from, V other, int want_in, V acc)
{
    V kx = NIL;
    GC_PROTECT2(acc, kx);
    for (V l = from; IS_CONS(l); l = CDR(l)) {
        kx = seq_apply_key(t->key, CAR(l));
        if (in_set(t, kx, other) == want_in) acc = lisp_cons(CAR(l), acc);
    }
    GC_UNPROTECT(2);
    return acc;
}

/* SBCL's union: the shorter list is the start, and the longer one's new elements are pushed
 * onto it (so a large union comes out in the same order as a small one). */
static V union_of(SeqTest *t, V list1, V list2)
{
    intptr_t n1 = lisp_list_length(list1), n2 = lisp_list_length(list2);
    V shorter = n1 < n2 ? list1 : list2, longer = n1 < n2 ? list2 : list1;
    /* elements pushed are tested against the original shorter list only */
    V acc = shorter, kx = NIL;
    GC_PROTECT2(acc, kx);
    for (V l = longer; IS_CONS(l); l = CDR(l)) {
        kx = seq_apply_key(t->key, CAR(l));
        if (!in_set(t, kx, shorter)) acc = lisp_cons(CAR(l), acc);
    }
    GC_UNPROTECT(2);
    return acc;
}

static int is_subset(SeqTest *t, V list1, V list2)
{
    V kx = NIL;
    GC_PROTECT(kx);
    for (V l = list1; IS_CONS(l); l = CDR(l)) {
        kx = seq_apply_key(t->key, CAR(l));
        if (!in_set(t, kx, list2)) { GC_UNPROTECT(1); return 0; }
    }
    GC_UNPROTECT(1);
    return 1;
}

/* The list-set functions, all (list1 list2 &key key test test-not). The destructive ones
 * (nunion, ...) do as the others do, and modify nothing. */
enum { SET_UNION, SET_INTERSECTION, SET_DIFFERENCE, SET_XOR, SET_SUBSETP };

static V set_op(const struct BuiltinSpec *self, int argc, V *argv, int op)
{
    SeqTest t;
    set_args(self, argc, argv, &t);
    V a = argv[0], b = argv[1], acc;
    switch (op) {
    case SET_UNION: return union_of(&t, a, b);
    case SET_INTERSECTION: return push_filtered(&t, a, b, 1, NIL);
    case SET_DIFFERENCE: return NILP(b) ? a : push_filtered(&t, a, b, 0, NIL);
    case SET_XOR:
        acc = push_filtered(&t, a, b, 0, NIL);
        GC_PROTECT(acc);
        acc = push_filtered(&t, b, a, 0, acc);
        GC_UNPROTECT(1);
        return acc;
    default: return BOOL(is_subset(&t, a, b));
    }
}

#define SET_FN(LN, CN, OP, DOC) \
    DEFUN(LN, CN, 2, -1, "(list1 list2 &key key test test-not)", DOC) \
    { return set_op(self, argc, argv, OP); }

SET_FN("UNION", union, SET_UNION, "A list of the elements in LIST1 or LIST2 (in SBCL's order).")
SET_FN("NUNION", nunion, SET_UNION, "Like UNION; may reuse the lists.")
SET_FN("INTERSECTION", intersection, SET_INTERSECTION,
       "A list of the elements of LIST1 that are in LIST2 (in SBCL's order: reversed).")
SET_FN("NINTERSECTION", nintersection, SET_INTERSECTION, "Like INTERSECTION; may reuse LIST1.")
SET_FN("SET-DIFFERENCE", set_difference, SET_DIFFERENCE,
       "A list of the elements of LIST1 that are not in LIST2.")
SET_FN("NSET-DIFFERENCE", nset_difference, SET_DIFFERENCE, "Like SET-DIFFERENCE; may reuse LIST1.")
SET_FN("SET-EXCLUSIVE-OR", set_exclusive_or, SET_XOR,
       "A list of the elements in exactly one of LIST1 and LIST2.")
SET_FN("SUBSETP", subsetp, SET_SUBSETP, "True if every element of LIST1 is in LIST2.")

DEFUN("ADJOIN", adjoin, 2, -1, "(item list &key key test test-not)",
      "LIST with ITEM consed on the front unless already a member.")
{
    V kx = NIL;
    SeqTest t;
    test_keys(self, argc, argv, 2, &t);
    seq_check_list(self->name, "LIST", argv[1]);
    GC_PROTECT(kx);
    kx = seq_apply_key(t.key, argv[0]);
    int present = in_set(&t, kx, argv[1]);
    GC_UNPROTECT(1);
    return present ? argv[1] : lisp_cons(argv[0], argv[1]);
}

DEFUN("ACONS", acons, 3, 3, "(key datum alist)", "Return ((KEY . DATUM) . ALIST).")
{
    (void)argc;
    V pair = lisp_cons(argv[0], argv[1]);
    GC_PROTECT(pair);
    V r = lisp_cons(pair, argv[2]);
    GC_UNPROTECT(1);
    return r;
}

DEFUN("PAIRLIS", pairlis, 2, 3, "(keys data &optional alist)",
      "Pair KEYS with DATA onto ALIST (the last key first, as SBCL does).")
{
    V acc = argc > 2 ? argv[2] : NIL, pair = NIL;
    V ks = argv[0], ds = argv[1];
    seq_check_list(self->name, "KEYS", ks);
    seq_check_list(self->name, "DATA", ds);
    if (lisp_list_length(ks) != lisp_list_length(ds) || lisp_list_length(ks) < 0)
        lisp_error("SIMPLE-ERROR", "%s: the lists of keys and data are of unequal length",
                   self->name);
    GC_PROTECT2(acc, pair);
    for (; IS_CONS(ks); ks = CDR(ks), ds = CDR(ds)) {
        pair = lisp_cons(CAR(ks), CAR(ds));
        acc = lisp_cons(pair, acc);
    }
    GC_UNPROTECT(2);
    return acc;
}

/* ---- list helpers ------------------------------------------------------------------ */

DEFUN("MAKE-LIST", make_list, 1, -1, "(size &key initial-element)",
      "A fresh list of SIZE elements, each INITIAL-ELEMENT (NIL).")
{
    V k[1];
    lisp_keys(self, argc, argv, 1, k);
    size_t n = seq_size_arg(self->name, argv[0]);
    return seq_fresh_list(self->name, n, k[0] == UNBOUND ? NIL : k[0]);
}

DEFUN("LIST-LENGTH", list_length, 1, 1, "(list)",
      "The length of LIST, or NIL if it is circular.")
{
    (void)argc;
    seq_check_list(self->name, "LIST", argv[0]);
    V slow = argv[0], fast = argv[0];
    intptr_t n = 0;
    for (;;) {
        if (NILP(fast)) return MAKE_FIXNUM(n);
        if (!IS_CONS(fast)) lisp_type_error(self->name, "LIST", argv[0], "PROPER LIST");
        fast = CDR(fast); n++;
        if (NILP(fast)) return MAKE_FIXNUM(n);
        if (!IS_CONS(fast)) lisp_type_error(self->name, "LIST", argv[0], "PROPER LIST");
        fast = CDR(fast); n++;
        slow = CDR(slow);
        if (fast == slow) return NIL;
    }
}

DEFUN("TAILP", tailp, 2, 2, "(object list)", "True if OBJECT is a tail of LIST (eql).")
{
    (void)argc;
    V l = argv[1];
    size_t polls = 0;
    for (; IS_CONS(l); l = CDR(l), SEQ_POLL(polls)) if (lisp_eql(l, argv[0])) return T;
    return BOOL(lisp_eql(l, argv[0]));
}

DEFUN("LDIFF", ldiff, 2, 2, "(list object)",
      "A fresh copy of LIST up to the tail OBJECT.")
{
    (void)argc;
    V head = NIL, tail = NIL, l = argv[0];
    GC_PROTECT(head);
    size_t polls = 0;
    for (; IS_CONS(l) && !lisp_eql(l, argv[1]); l = CDR(l), SEQ_POLL(polls)) {
        V c = lisp_cons(CAR(l), NIL);
        if (NILP(head)) head = c; else CDR(tail) = c;
        tail = c;
    }
    if (!NILP(tail) && !lisp_eql(l, argv[1])) CDR(tail) = l;
    GC_UNPROTECT(1);
    return head;
}

DEFUN("REVAPPEND", revappend, 2, 2, "(list tail)", "(append (reverse LIST) TAIL).")
{
    (void)argc;
    seq_check_list(self->name, "LIST", argv[0]);
    V acc = argv[1];
    GC_PROTECT(acc);
    size_t polls = 0;
    for (V l = argv[0]; IS_CONS(l); l = CDR(l), SEQ_POLL(polls)) acc = lisp_cons(CAR(l), acc);
    GC_UNPROTECT(1);
    return acc;
}

DEFUN("NRECONC", nreconc, 2, 2, "(list tail)", "(nconc (nreverse LIST) TAIL).")
{
    (void)argc;
    seq_check_list(self->name, "LIST", argv[0]);
    V acc = argv[1], l = argv[0];
    /* (reversing in place ends even on a circular list: the walk meets the reversed part) */
    while (IS_CONS(l)) { V n = CDR(l); CDR(l) = acc; acc = l; l = n; }
    return acc;
}

DEFUN("COPY-ALIST", copy_alist, 1, 1, "(alist)", "A copy of ALIST with fresh pairs.")
{
    (void)argc;
    seq_check_list(self->name, "ALIST", argv[0]);
    V head = NIL, tail = NIL, p = NIL;
    GC_PROTECT2(head, p);
    size_t polls = 0;
    for (V l = argv[0]; IS_CONS(l); l = CDR(l), SEQ_POLL(polls)) {
        p = IS_CONS(CAR(l)) ? lisp_cons(CAR(CAR(l)), CDR(CAR(l))) : CAR(l);
        V c = lisp_cons(p, NIL);
        if (NILP(head)) head = c; else CDR(tail) = c;
        tail = c;
    }
    GC_UNPROTECT(2);
    return head;
}

/* subst and friends: mode 0 subst (item test), 1 subst-if, 2 sublis. A tree too deep is
 * an error naming SUBST whichever of them walks it. */
static V subst_tree(SeqMatch *m, V newv, V alist, int mode, V tree, int destructive, int depth)
{
    if (depth > 100000) lisp_error("STORAGE-CONDITION", "SUBST: the tree is too deep");
    if (mode == 2) {
        V kt = NIL;
        GC_PROTECT(kt);
        kt = seq_apply_key(m->t.key, tree);
        for (V l = alist; IS_CONS(l); l = CDR(l))
            if (IS_CONS(CAR(l)) && seq_test2(&m->t, CAR(CAR(l)), kt)) { GC_UNPROTECT(1); return CDR(CAR(l)); }
        GC_UNPROTECT(1);
    } else if (seq_match(m, tree)) {
        return newv;
    }
    if (!IS_CONS(tree)) return tree;
    V a = NIL, d = NIL;
    GC_PROTECT3(tree, a, d);
    a = subst_tree(m, newv, alist, mode, CAR(tree), destructive, depth + 1);
    d = subst_tree(m, newv, alist, mode, CDR(tree), destructive, depth + 1);
    V r;
    if (destructive) { CAR(tree) = a; CDR(tree) = d; r = tree; }
    else r = (a == CAR(tree) && d == CDR(tree)) ? tree : lisp_cons(a, d);
    GC_UNPROTECT(3);
    return r;
}

static V subst_impl(const struct BuiltinSpec *self, int argc, V *argv, int mode, int destructive)
{
    SeqMatch m;
    if (mode == 1) pred_keys(self, argc, argv, 3, argv[1], 0, &m.t);
    else test_keys(self, argc, argv, mode == 2 ? 2 : 3, &m.t);
    m.is_pred = mode == 1;
    m.item = mode == 0 ? argv[1] : NIL;
    if (mode == 2) return subst_tree(&m, NIL, argv[0], 2, argv[1], destructive, 0);
    return subst_tree(&m, argv[0], NIL, mode, argv[2], destructive, 0);
}

#define SUBST_FN(LN, CN, MIN, ARGS, MODE, DESTRUCTIVE, DOC) \
    DEFUN(LN, CN, MIN, -1, ARGS, DOC) { return subst_impl(self, argc, argv, MODE, DESTRUCTIVE); }

SUBST_FN("SUBST", subst, 3, "(new old tree &key key test test-not)", 0, 0,
         "A copy of TREE with every subtree matching OLD replaced by NEW.")
SUBST_FN("SUBST-IF", subst_if, 3, "(new predicate tree &key key)", 1, 0,
         "A copy of TREE with every subtree satisfying PREDICATE replaced by NEW.")
SUBST_FN("NSUBST", nsubst, 3, "(new old tree &key key test test-not)", 0, 1,
         "Like SUBST, modifying TREE.")
SUBST_FN("SUBLIS", sublis, 2, "(alist tree &key key test test-not)", 2, 0,
         "A copy of TREE with each subtree that is a key of ALIST replaced by its value.")

static int tree_equal(const char *fn, SeqTest *t, V a, V b, int depth)
{
    if (depth > 100000) lisp_error("STORAGE-CONDITION", "%s: the tree is too deep", fn);
    if (IS_CONS(a) && IS_CONS(b))
        return tree_equal(fn, t, CAR(a), CAR(b), depth + 1) &&
               tree_equal(fn, t, CDR(a), CDR(b), depth + 1);
    if (IS_CONS(a) || IS_CONS(b)) return 0;
    return seq_test2(t, a, b);
}

DEFUN("TREE-EQUAL", tree_equal, 2, -1, "(tree1 tree2 &key test test-not)",
      "True if the trees have the same shape and their leaves match under TEST (EQL).")
{
    V k[2];
    SeqTest t;
    lisp_keys(self, argc, argv, 2, k);
    seq_make_test(self->name, k[0], k[1], UNBOUND, &t);
    return BOOL(tree_equal(self->name, &t, argv[0], argv[1], 0));
}

DEFUN("NBUTLAST", nbutlast, 1, 2, "(list &optional n)",
      "LIST without its last N (1) elements, cutting LIST itself.")
{
    seq_check_list(self->name, "LIST", argv[0]);
    intptr_t n = argc > 1 ? lisp_check_fixnum(self->name, "N", argv[1]) : 1;
    intptr_t len = lisp_list_length(argv[0]);
    if (len < 0) lisp_type_error(self->name, "LIST", argv[0], "PROPER LIST");
    if (n < 0) lisp_type_error(self->name, "N", argv[1], "(INTEGER 0)");
    if (n >= len) return NIL;
    V l = argv[0];
    for (intptr_t i = 1; i < len - n; i++) l = CDR(l);
    CDR(l) = NIL;
    return argv[0];
}

void init_conses(void)
{
    REGISTER(member); REGISTER(member_if); REGISTER(member_if_not);
    REGISTER(assoc); REGISTER(assoc_if); REGISTER(assoc_if_not);
    REGISTER(rassoc); REGISTER(rassoc_if); REGISTER(rassoc_if_not);
    REGISTER(getf); REGISTER(putf); REGISTER(remf);
    lisp_define_macro("REMF", expand_remf, "(place indicator)",
                      "Remove INDICATOR and its value from the property list in PLACE; true if "
                      "it was there.");
    REGISTER(get_properties);
    REGISTER(union); REGISTER(nunion); REGISTER(intersection); REGISTER(nintersection);
    REGISTER(set_difference); REGISTER(nset_difference); REGISTER(set_exclusive_or);
    REGISTER(subsetp); REGISTER(adjoin); REGISTER(acons); REGISTER(pairlis);
    REGISTER(make_list); REGISTER(list_length); REGISTER(tailp); REGISTER(ldiff);
    REGISTER(revappend); REGISTER(nreconc); REGISTER(copy_alist); REGISTER(subst);
    REGISTER(subst_if); REGISTER(nsubst); REGISTER(sublis); REGISTER(tree_equal);
    REGISTER(nbutlast);
}
