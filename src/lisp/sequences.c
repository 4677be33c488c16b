/* sequences.c — the CL sequence library over lists, vectors and strings: searching,
 * removing, counting, reducing, sorting (SBCL's algorithms, so equal elements land where SBCL
 * puts them), subsequences and mapping predicates. The :test/:key machinery it shares with
 * the list functions (conses.c) is declared in sequences.h. */
#include "lisp/sequences.h"

#include <stdlib.h>
#include <string.h>

/* ---- sequence access ---------------------------------------------------------------- */

enum { SK_LIST, SK_VECTOR, SK_STRING };

static int seq_kind(const char *fn, V s)
{
    if (NILP(s) || IS_CONS(s)) return SK_LIST;
    if (IS_VECTOR(s)) return SK_VECTOR;
    if (IS_STRING(s)) return SK_STRING;
    lisp_type_error(fn, "SEQUENCE", s, "SEQUENCE");
}

static size_t seq_length(const char *fn, V s)
{
    switch (seq_kind(fn, s)) {
    case SK_VECTOR: return VEC(s)->len;
    case SK_STRING: return STR(s)->len;
    default: {
        intptr_t n = lisp_list_length(s);
        if (n < 0) lisp_type_error(fn, "SEQUENCE", s, "PROPER LIST");
        return (size_t)n;
    }
    }
}

/* element i of a vector or string */
static V vref(V s, size_t i)
{
    if (IS_STRING(s)) return MAKE_CHAR((unsigned char)STR(s)->data[i]);
    return VEC(s)->items[i];
}

static void vset(const char *fn, V s, size_t i, V x)
{
    if (IS_STRING(s)) {
        if (!IS_CHAR(x)) lisp_type_error(fn, "NEW-ELEMENT", x, "CHARACTER");
        STR(s)->data[i] = (char)CHAR_VAL(x);
    } else {
        VEC(s)->items[i] = x;
    }
}

/* a fresh sequence like s (vector or string) of length n */
static V make_like(V s, size_t n)
{
    if (IS_STRING(s)) {
        char *blank = n < lisp_memory_limit() ? malloc(n + 1) : NULL;
        if (!blank) lisp_error("STORAGE-CONDITION", "out of memory");
        memset(blank, ' ', n);
        V r = lisp_make_string(blank, n);
        free(blank);
        return r;
    }
    return lisp_make_vector(n, NIL);
}

/* Loops that walk a list the user gave may never end (a circular list): they poll for
 * Ctrl-C as the evaluator does. */
void seq_poll(size_t *n)
{
    if ((++*n & 0xffff) == 0 && lisp_interrupted) lisp_check_interrupt();
}

void seq_check_list(const char *fn, const char *arg, V l)
{
    if (!NILP(l) && !IS_CONS(l)) lisp_type_error(fn, arg, l, "LIST");
}

/* dotted list tails are a type-error, as in SBCL */
V seq_list_next(const char *fn, const char *arg, V l)
{
    l = CDR(l);
    if (!NILP(l) && !IS_CONS(l)) lisp_type_error(fn, arg, l, "LIST");
    return l;
}

/* :start / :end, checked against the length */
static void bounds(const char *fn, V vstart, V vend, size_t len, size_t *start, size_t *end)
{
    intptr_t s = 0, e = (intptr_t)len;
    if (vstart != UNBOUND && !NILP(vstart)) {
        if (!IS_FIXNUM(vstart) || FIXNUM_VAL(vstart) < 0)
            lisp_type_error(fn, "START", vstart, "(INTEGER 0)");
        s = FIXNUM_VAL(vstart);
    }
    if (vend != UNBOUND && !NILP(vend)) {
        if (!IS_FIXNUM(vend) || FIXNUM_VAL(vend) < 0)
            lisp_type_error(fn, "END", vend, "(OR NULL (INTEGER 0))");
        e = FIXNUM_VAL(vend);
    }
    if (s > e || e > (intptr_t)len)
        lisp_error("TYPE-ERROR", "%s: the bounding indices %ld and %ld are bad for a sequence "
                   "of length %lu", fn, (long)s, (long)e, (unsigned long)len);
    *start = (size_t)s;
    *end = (size_t)e;
}

size_t seq_size_arg(const char *fn, V size)
{
    if (!IS_FIXNUM(size) || FIXNUM_VAL(size) < 0)
        lisp_type_error(fn, "SIZE", size, "(INTEGER 0)");
    return (size_t)FIXNUM_VAL(size);
}

/* A list of n fresh conses that could not fit in the machine's memory is refused at once,
 * as an array of that size is, instead of consing until the system gives out. */
V seq_fresh_list(const char *fn, size_t n, V init)
{
    if (n > lisp_memory_limit() / sizeof(Cons))
        lisp_error("STORAGE-CONDITION", "%s: out of memory making a list of %zu elements", fn, n);
    V l = NIL;
    GC_PROTECT(l);
    for (size_t i = 0; i < n; i++) l = lisp_cons(init, l);
    GC_UNPROTECT(1);
    return l;
}

/* ---- tests and keys ----------------------------------------------------------------- */

static int seq_is_builtin_named(V f, const char *name)
{
    V sym = lisp_intern(name);
    return f == sym || f == SYM(sym)->function;
}

static V seq_norm_key(V key)
{
    if (key == UNBOUND || NILP(key) || seq_is_builtin_named(key, "IDENTITY")) return NIL;
    return key;
}

void seq_make_test(const char *fn, V test, V test_not, V key, SeqTest *t)
{
    if (test != UNBOUND && test_not != UNBOUND)
        lisp_error("PROGRAM-ERROR", "%s: both :TEST and :TEST-NOT were supplied", fn);
    t->negate = 0;
    if (test_not != UNBOUND) { test = test_not; t->negate = 1; }
    t->key = seq_norm_key(key);
    t->test = test;
    t->fast = TF_CALL;
    if (test == UNBOUND || seq_is_builtin_named(test, "EQL")) t->fast = TF_EQL;
    else if (seq_is_builtin_named(test, "EQ")) t->fast = TF_EQ;
    else if (seq_is_builtin_named(test, "EQUAL")) t->fast = TF_EQUAL;
    else if (seq_is_builtin_named(test, "EQUALP")) t->fast = TF_EQUALP;
}

V seq_apply_key(V key, V x) { return NILP(key) ? x : lisp_funcall1(key, x); }

/* (test item keyed) where keyed already has the key applied */
int seq_test2(SeqTest *t, V item, V keyed)
{
    int r;
    switch (t->fast) {
    case TF_EQ: r = item == keyed; break;
    case TF_EQL: r = lisp_eql(item, keyed); break;
    case TF_EQUAL: r = lisp_equal(item, keyed); break;
    case TF_EQUALP: r = lisp_equalp(item, keyed); break;
    default: r = !NILP(lisp_funcall2(t->test, item, keyed)); break;
    }
    return t->negate ? !r : r;
}

int seq_test_elt(SeqTest *t, V item, V elt) { return seq_test2(t, item, seq_apply_key(t->key, elt)); }

/* -if / -if-not predicates are a SeqTest whose item slot is unused */
void seq_make_pred(V pred, V key, int negate, SeqTest *t)
{
    t->test = pred;
    t->key = seq_norm_key(key);
    t->fast = TF_CALL;
    t->negate = negate;
}

static int seq_pred_elt(SeqTest *t, V elt)
{
    int r = !NILP(lisp_funcall1(t->test, seq_apply_key(t->key, elt)));
    return t->negate ? !r : r;
}

int seq_match(SeqMatch *m, V elt) { return m->is_pred ? seq_pred_elt(&m->t, elt) : seq_test_elt(&m->t, m->item, elt); }

/* The arguments of an item function (ITEM SEQUENCE &key from-end test test-not start end
 * [count] key, kind 0) or a predicate function (PREDICATE SEQUENCE &key from-end start end
 * [count] key, kind 1 -if, 2 -if-not): the matcher, the keywords in k[KI_*] (UNBOUND where
 * absent), and the sequence with its kind and the bounds :start and :end give. */
enum { KI_FROM_END, KI_TEST, KI_TEST_NOT, KI_START, KI_END, KI_COUNT, KI_KEY, KI_N };
typedef struct {
    SeqMatch m;
    V k[KI_N];
    V seq;
    int sk;
    size_t len, start, end;
} MatchCall;

/* Reads them from argv in that order (the keywords as self's arglist names them). */
static void parse_match(const struct BuiltinSpec *self, int argc, V *argv, int kind,
                        int with_count, MatchCall *c)
{
    const char *fn = self->name;
    SeqMatch *m = &c->m;
    V raw[KI_N], *k = c->k;
    int at = 0;
    for (int i = 0; i < KI_N; i++) k[i] = UNBOUND;
    lisp_keys_n(self, argc, argv, 2, raw, (size_t)((kind == 0 ? 6 : 4) + with_count));
    k[KI_FROM_END] = raw[at++];
    if (kind == 0) { k[KI_TEST] = raw[at++]; k[KI_TEST_NOT] = raw[at++]; }
    k[KI_START] = raw[at++];
    k[KI_END] = raw[at++];
    if (with_count) k[KI_COUNT] = raw[at++];
    k[KI_KEY] = raw[at];
    if (kind == 0) seq_make_test(fn, k[KI_TEST], k[KI_TEST_NOT], k[KI_KEY], &m->t);
    else seq_make_pred(argv[0], k[KI_KEY], kind == 2, &m->t);
    m->is_pred = kind != 0;
    m->item = kind == 0 ? argv[0] : NIL;
    c->seq = argv[1];
    c->sk = seq_kind(fn, c->seq);
    c->len = seq_length(fn, c->seq);
    bounds(fn, k[KI_START], k[KI_END], c->len, &c->start, &c->end);
}

static int truthy(V v) { return v != UNBOUND && !NILP(v); }

/* :count as a limit; NIL or absent = unlimited; negative counts as 0 */
static size_t count_limit(const char *fn, V c)
{
    if (c == UNBOUND || NILP(c)) return (size_t)-1;
    if (!IS_FIXNUM(c)) lisp_type_error(fn, "COUNT", c, "(OR NULL INTEGER)");
    return FIXNUM_VAL(c) < 0 ? 0 : (size_t)FIXNUM_VAL(c);
}

/* The elements start..end of a list, as a fresh vector (for from-end work). */
static V list_to_vector(V l, size_t start, size_t end)
{
    V v = lisp_make_vector(end - start, NIL);
    for (size_t i = 0; i < start; i++) l = CDR(l);
    for (size_t i = start; i < end; i++, l = CDR(l)) VEC(v)->items[i - start] = CAR(l);
    return v;
}

/* ---- find, position, count ---------------------------------------------------------- */

/* mode 0: find, 1: position, 2: count */
static V search_impl(const struct BuiltinSpec *self, int argc, V *argv, int kind, int mode)
{
    MatchCall c;
    parse_match(self, argc, argv, kind, 0, &c);
    SeqMatch *m = &c.m;
    V seq = c.seq;
    size_t start = c.start, end = c.end;
    int from_end = truthy(c.k[KI_FROM_END]);
    intptr_t found = -1, count = 0;
    V found_elt = NIL;
    if (c.sk == SK_LIST) {
        V l = seq;
        for (size_t i = 0; i < start; i++) l = CDR(l);
        for (size_t i = start; i < end; i++, l = CDR(l)) {
            if (seq_match(m, CAR(l))) {
                count++;
                found = (intptr_t)i;
                found_elt = CAR(l);
                if (!from_end && mode != 2) break;
            }
        }
    } else if (from_end && mode != 2) {
        for (size_t i = end; i > start; i--) {
            V x = vref(seq, i - 1);
            if (seq_match(m, x)) { found = (intptr_t)(i - 1); found_elt = x; break; }
        }
    } else {
        for (size_t i = start; i < end; i++) {
            V x = vref(seq, i);
            if (seq_match(m, x)) {
                count++;
                if (found < 0) { found = (intptr_t)i; found_elt = x; if (mode != 2) break; }
            }
        }
    }
    if (mode == 2) return MAKE_FIXNUM(count);
    if (found < 0) return NIL;
    return mode == 0 ? found_elt : MAKE_FIXNUM(found);
}

/* NAME (ITEM SEQUENCE &key ...), NAME-IF and NAME-IF-NOT (PREDICATE SEQUENCE &key ...),
 * calling IMPL(self, argc, argv, kind, MODE) with kind 0, 1 and 2; COUNT_KEY is " count" for
 * the functions that take :count. */
#define MATCH_FAMILY(LN, CN, IMPL, MODE, COUNT_KEY, DOC, DOC_IF, DOC_IF_NOT) \
    DEFUN(LN, CN, 2, -1, \
          "(item sequence &key from-end test test-not start end" COUNT_KEY " key)", DOC) \
    { return IMPL(self, argc, argv, 0, MODE); } \
    DEFUN(LN "-IF", CN##_if, 2, -1, \
          "(predicate sequence &key from-end start end" COUNT_KEY " key)", DOC_IF) \
    { return IMPL(self, argc, argv, 1, MODE); } \
    DEFUN(LN "-IF-NOT", CN##_if_not, 2, -1, \
          "(predicate sequence &key from-end start end" COUNT_KEY " key)", DOC_IF_NOT) \
    { return IMPL(self, argc, argv, 2, MODE); }

MATCH_FAMILY("FIND", find, search_impl, 0, "",
             "Return the first element of SEQUENCE satisfying the test against ITEM, or NIL.",
             "Return the first element of SEQUENCE satisfying PREDICATE, or NIL.",
             "Return the first element of SEQUENCE not satisfying PREDICATE, or NIL.")
MATCH_FAMILY("POSITION", position, search_impl, 1, "",
             "Return the index of the first element of SEQUENCE satisfying the test, or NIL.",
             "Return the index of the first element of SEQUENCE satisfying PREDICATE, or NIL.",
             "Return the index of the first element of SEQUENCE not satisfying PREDICATE, or NIL.")
MATCH_FAMILY("COUNT", count, search_impl, 2, "",
             "Return how many elements of SEQUENCE satisfy the test against ITEM.",
             "Return how many elements of SEQUENCE satisfy PREDICATE.",
             "Return how many elements of SEQUENCE do not satisfy PREDICATE.")

/* ---- remove, delete, substitute ----------------------------------------------------- */

/* n zero bytes in a Lisp string, so that the marks are reclaimed by the collector even when
 * a test function signals; the caller roots *holder. */
static unsigned char *byte_marks(size_t n, V *holder)
{
    char *zeros = calloc(n ? n : 1, 1);
    if (!zeros) lisp_error("STORAGE-CONDITION", "out of memory");
    *holder = lisp_make_string(zeros, n);
    free(zeros);
    return (unsigned char *)STR(*holder)->data;
}

/* Marks which of the elements start..end go: at most `limit`, the last ones if from_end.
 * The marks are a byte array indexed from start. */
static unsigned char *mark_matches(SeqMatch *m, V seq, int sk, size_t start, size_t end,
                                   size_t limit, int from_end, size_t *nmarked, V *holder)
{
    size_t n = end - start, hits = 0;
    unsigned char *mk = byte_marks(n, holder);
    if (sk == SK_LIST) {
        V l = seq;
        for (size_t i = 0; i < start; i++) l = CDR(l);
        for (size_t i = 0; i < n; i++, l = CDR(l))
            if (seq_match(m, CAR(l))) { mk[i] = 1; hits++; }
        if (hits > limit) {
            /* keep only the first (or last) `limit` marks */
            size_t keep = 0;
            if (from_end) {
                for (size_t i = n; i > 0; i--)
                    if (mk[i - 1]) { if (keep < limit) keep++; else mk[i - 1] = 0; }
            } else {
                for (size_t i = 0; i < n; i++)
                    if (mk[i]) { if (keep < limit) keep++; else mk[i] = 0; }
            }
            hits = limit;
        }
    } else if (from_end) {
        for (size_t i = n; i > 0 && hits < limit; i--)
            if (seq_match(m, vref(seq, start + i - 1))) { mk[i - 1] = 1; hits++; }
    } else {
        for (size_t i = 0; i < n && hits < limit; i++)
            if (seq_match(m, vref(seq, start + i))) { mk[i] = 1; hits++; }
    }
    *nmarked = hits;
    return mk;
}

/* parse_match for a function with :count, and the marks of the elements it changes (in
 * *holder, which the caller roots); *nmarked counts them. */
static unsigned char *match_marks(const struct BuiltinSpec *self, int argc, V *argv, int kind,
                                  MatchCall *c, size_t *nmarked, V *holder)
{
    parse_match(self, argc, argv, kind, 1, c);
    size_t limit = count_limit(self->name, c->k[KI_COUNT]);
    return mark_matches(&c->m, c->seq, c->sk, c->start, c->end, limit,
                        truthy(c->k[KI_FROM_END]), nmarked, holder);
}

static V remove_impl(const struct BuiltinSpec *self, int argc, V *argv, int kind, int destructive)
{
    const char *fn = self->name;
    MatchCall c;
    size_t nm;
    V marks = NIL;
    GC_PROTECT(marks);
    unsigned char *mk = match_marks(self, argc, argv, kind, &c, &nm, &marks);
    V seq = c.seq, result;
    size_t len = c.len, start = c.start, end = c.end;
    if (nm == 0 && destructive) { GC_UNPROTECT(1); return seq; }
    if (c.sk == SK_LIST) {
        if (destructive) {
            /* splice the marked cells out, keeping the others in place */
            V head = seq, prev = NIL, l = seq;
            for (size_t i = 0; l != NIL; i++) {
                V next = CDR(l);
                if (i >= start && i < end && mk[i - start]) {
                    if (NILP(prev)) head = next; else CDR(prev) = next;
                } else {
                    prev = l;
                }
                l = next;
            }
            result = head;
        } else {
            /* a fresh list, as SBCL's REMOVE never shares structure with its argument */
            V head = NIL, tail = NIL, l = seq;
            GC_PROTECT(head);
            for (size_t i = 0; !NILP(l); i++, l = CDR(l)) {
                if (i >= start && i < end && mk[i - start]) continue;
                V c = lisp_cons(CAR(l), NIL);
                if (NILP(head)) head = c; else CDR(tail) = c;
                tail = c;
            }
            if (NILP(head)) head = l; else CDR(tail) = l;
            GC_UNPROTECT(1);
            result = head;
        }
    } else {
        size_t rlen = len - nm, j = 0;
        if (destructive) {
            /* SBCL shifts the kept elements down in place, then returns a fresh shorter copy */
            for (size_t i = 0; i < len; i++)
                if (!(i >= start && i < end && mk[i - start])) {
                    vset(fn, seq, j, vref(seq, i));
                    j++;
                }
            result = make_like(seq, rlen);
            for (size_t i = 0; i < rlen; i++) vset(fn, result, i, vref(seq, i));
        } else {
            result = make_like(seq, rlen);
            for (size_t i = 0; i < len; i++)
                if (!(i >= start && i < end && mk[i - start])) vset(fn, result, j++, vref(seq, i));
        }
    }
    GC_UNPROTECT(1);
    return result;
}

MATCH_FAMILY("REMOVE", remove, remove_impl, 0, " count",
             "Return a copy of SEQUENCE without the elements satisfying the test against ITEM.",
             "Return a copy of SEQUENCE without the elements satisfying PREDICATE.",
             "Return a copy of SEQUENCE keeping only the elements satisfying PREDICATE.")
MATCH_FAMILY("DELETE", delete, remove_impl, 1, " count", "Like REMOVE, but may modify SEQUENCE.",
             "Like REMOVE-IF, but may modify SEQUENCE.",
             "Like REMOVE-IF-NOT, but may modify SEQUENCE.")

/* (substitute new old seq ...): argv[0] is NEW; matching is against argv[1]. */
static V substitute_impl(const struct BuiltinSpec *self, int argc, V *argv, int kind,
                         int destructive)
{
    const char *fn = self->name;
    MatchCall c;
    size_t nm;
    V marks = NIL, result = NIL;
    GC_PROTECT2(marks, result);
    unsigned char *mk = match_marks(self, argc - 1, argv + 1, kind, &c, &nm, &marks);
    V newv = argv[0], seq = c.seq;
    size_t len = c.len, start = c.start, end = c.end;
    result = seq;
    if (c.sk == SK_LIST) {
        if (destructive) {
            V l = seq;
            for (size_t i = 0; i < end; i++, l = CDR(l))
                if (i >= start && mk[i - start]) CAR(l) = newv;
        } else {
            V head = NIL, tail = NIL, l = seq;
            GC_PROTECT(head);
            for (size_t i = 0; !NILP(l); i++, l = CDR(l)) {
                V c = lisp_cons((i >= start && i < end && mk[i - start]) ? newv : CAR(l), NIL);
                if (NILP(head)) head = c; else CDR(tail) = c;
                tail = c;
            }
            GC_UNPROTECT(1);
            result = head;
        }
    } else {
        if (!destructive) {
            result = make_like(seq, len);
            for (size_t i = 0; i < len; i++) vset(fn, result, i, vref(seq, i));
        }
        for (size_t i = start; i < end; i++) if (mk[i - start]) vset(fn, result, i, newv);
    }
    GC_UNPROTECT(2);
    return result;
}

/* NAME (NEW OLD SEQUENCE &key ...) and NAME-IF (NEW PREDICATE SEQUENCE &key ...). */
#define SUBSTITUTE_FAMILY(LN, CN, DESTR, DOC, DOC_IF) \
    DEFUN(LN, CN, 3, -1, "(new old sequence &key from-end test test-not start end count key)", \
          DOC) \
    { return substitute_impl(self, argc, argv, 0, DESTR); } \
    DEFUN(LN "-IF", CN##_if, 3, -1, "(new predicate sequence &key from-end start end count key)", \
          DOC_IF) \
    { return substitute_impl(self, argc, argv, 1, DESTR); }

SUBSTITUTE_FAMILY("SUBSTITUTE", substitute, 0,
                  "Return a copy of SEQUENCE with the elements matching OLD replaced by NEW.",
                  "Return a copy of SEQUENCE with the elements satisfying PREDICATE replaced "
                  "by NEW.")
SUBSTITUTE_FAMILY("NSUBSTITUTE", nsubstitute, 1, "Like SUBSTITUTE, modifying SEQUENCE.",
                  "Like SUBSTITUTE-IF, modifying SEQUENCE.")

/* ---- remove-duplicates -------------------------------------------------------------- */

static V remdup_impl(const struct BuiltinSpec *self, int argc, V *argv, int destructive)
{
    const char *fn = self->name;
    V k[6];
    lisp_keys(self, argc, argv, 1, k);
    SeqTest t;
    seq_make_test(fn, k[1], k[2], k[5], &t);
    V seq = argv[0], elts = NIL, keyed = NIL, result = NIL, marks = NIL;
    int sk = seq_kind(fn, seq);
    size_t len = seq_length(fn, seq), start, end;
    bounds(fn, k[3], k[4], len, &start, &end);
    int from_end = truthy(k[0]);
    size_t n = end - start;
    GC_PROTECT4(elts, keyed, result, marks);
    elts = sk == SK_LIST ? list_to_vector(seq, start, end) : NIL;
    keyed = lisp_make_vector(n, NIL);
    for (size_t i = 0; i < n; i++) {
        V x = sk == SK_LIST ? VEC(elts)->items[i] : vref(seq, start + i);
        VEC(keyed)->items[i] = seq_apply_key(t.key, x);
    }
    unsigned char *drop = byte_marks(n, &marks);
    size_t ndrop = 0;
    V *kv = VEC(keyed)->items;
    for (size_t i = 0; i < n; i++) {
        if (from_end) {
            /* drop i if an earlier element matches it */
            for (size_t j = 0; j < i; j++)
                if (!drop[j] && seq_test2(&t, kv[j], kv[i])) { drop[i] = 1; ndrop++; break; }
        } else {
            /* drop i if a later element matches it */
            for (size_t j = i + 1; j < n; j++)
                if (seq_test2(&t, kv[i], kv[j])) { drop[i] = 1; ndrop++; break; }
        }
    }
    if (ndrop == 0 && destructive) { GC_UNPROTECT(4); return seq; }
    if (sk == SK_LIST) {
        V head = NIL, tail = NIL, l = seq;
        GC_PROTECT(head);
        if (destructive) {
            V prev = NIL;
            head = seq;
            for (size_t i = 0; l != NIL; i++) {
                V next = CDR(l);
                if (i >= start && i < end && drop[i - start]) {
                    if (NILP(prev)) head = next; else CDR(prev) = next;
                } else prev = l;
                l = next;
            }
        } else {
            for (size_t i = 0; !NILP(l); i++, l = CDR(l)) {
                if (i >= start && i < end && drop[i - start]) continue;
                V c = lisp_cons(CAR(l), NIL);
                if (NILP(head)) head = c; else CDR(tail) = c;
                tail = c;
            }
        }
        result = head;
        GC_UNPROTECT(1);
    } else {
        result = make_like(seq, len - ndrop);
        size_t j = 0;
        for (size_t i = 0; i < len; i++)
            if (!(i >= start && i < end && drop[i - start])) vset(fn, result, j++, vref(seq, i));
    }
    GC_UNPROTECT(4);
    return result;
}

#define REMDUP_ARGS "(sequence &key from-end test test-not start end key)"
DEFUN("REMOVE-DUPLICATES", remove_duplicates, 1, -1, REMDUP_ARGS,
      "Return a copy of SEQUENCE without duplicates; the last occurrence stays unless FROM-END.")
{ return remdup_impl(self, argc, argv, 0); }
DEFUN("DELETE-DUPLICATES", delete_duplicates, 1, -1, REMDUP_ARGS,
      "Like REMOVE-DUPLICATES, but may modify SEQUENCE.")
{ return remdup_impl(self, argc, argv, 1); }

/* ---- reduce ------------------------------------------------------------------------- */

DEFUN("REDUCE", reduce, 2, -1, "(function sequence &key key from-end start end initial-value)",
      "Combine the elements of SEQUENCE with FUNCTION, left to right (or right to left with "
      "FROM-END), starting from INITIAL-VALUE when given.")
{
    V k[5];
    lisp_keys(self, argc, argv, 2, k);
    V fn = argv[0], seq = argv[1], key = seq_norm_key(k[0]), acc = NIL, elts = NIL, x = NIL;
    int sk = seq_kind(self->name, seq);
    size_t len = seq_length(self->name, seq), start, end;
    bounds(self->name, k[2], k[3], len, &start, &end);
    int from_end = truthy(k[1]);
    size_t n = end - start;
    if (n == 0) return k[4] != UNBOUND ? k[4] : lisp_funcall(fn, 0, NULL);
    GC_PROTECT3(acc, elts, x);
    if (sk == SK_LIST && !from_end) {
        V l = seq;
        for (size_t i = 0; i < start; i++) l = CDR(l);
        size_t i = 0;
        if (k[4] != UNBOUND) acc = k[4];
        else { acc = seq_apply_key(key, CAR(l)); l = CDR(l); i = 1; }
        for (; i < n; i++, l = CDR(l)) {
            x = seq_apply_key(key, CAR(l));
            acc = lisp_funcall2(fn, acc, x);
        }
    } else {
        elts = sk == SK_LIST ? list_to_vector(seq, start, end) : seq;
        size_t off = sk == SK_LIST ? 0 : start;
        if (!from_end) {
            size_t i = 0;
            if (k[4] != UNBOUND) acc = k[4];
            else { acc = seq_apply_key(key, vref(elts, off)); i = 1; }
            for (; i < n; i++) {
                x = seq_apply_key(key, vref(elts, off + i));
                acc = lisp_funcall2(fn, acc, x);
            }
        } else {
            size_t i = n;
            if (k[4] != UNBOUND) acc = k[4];
            else { acc = seq_apply_key(key, vref(elts, off + n - 1)); i = n - 1; }
            for (; i > 0; i--) {
                x = seq_apply_key(key, vref(elts, off + i - 1));
                acc = lisp_funcall2(fn, x, acc);
            }
        }
    }
    GC_UNPROTECT(3);
    return acc;
}

/* ---- sort --------------------------------------------------------------------------- */

/* fast: 1 when the predicate is the builtin < and 2 when it is >, compared inline on fixnums */
typedef struct { V pred, key; int fast; } Order;

/* PRED, and the &key key of self (its only keyword) from argv[start..]. */
static void order_args(const struct BuiltinSpec *self, int argc, V *argv, int start, V pred,
                       Order *o)
{
    V k[1];
    lisp_keys(self, argc, argv, start, k);
    o->pred = pred;
    o->key = seq_norm_key(k[0]);
    o->fast = seq_is_builtin_named(pred, "<") ? 1 : seq_is_builtin_named(pred, ">") ? 2 : 0;
}

static int before(Order *o, V a, V b)
{
    if (NILP(o->key)) {
        if (o->fast && IS_FIXNUM(a) && IS_FIXNUM(b))
            return o->fast == 1 ? (intptr_t)a < (intptr_t)b : (intptr_t)a > (intptr_t)b;
        return !NILP(lisp_funcall2(o->pred, a, b));
    }
    V ka = NIL, kb = NIL;
    GC_PROTECT2(ka, kb);
    ka = lisp_funcall1(o->key, a);
    kb = lisp_funcall1(o->key, b);
    int r;
    if (o->fast && IS_FIXNUM(ka) && IS_FIXNUM(kb))
        r = o->fast == 1 ? (intptr_t)ka < (intptr_t)kb : (intptr_t)ka > (intptr_t)kb;
    else
        r = !NILP(lisp_funcall2(o->pred, ka, kb));
    GC_UNPROTECT(2);
    return r;
}

/* Destructive merge of two non-empty sorted lists; elements of l1 precede equal ones of l2.
 * The caller roots the heads of both lists; the unmerged remainders are rooted here. */
static V merge_lists(Order *o, V l1, V l2, V *tailp)
{
    Cons hdr;
    GC_PROTECT2(l1, l2);
    V tail = (V)&hdr;
    hdr.cdr = NIL;
    for (;;) {
        if (before(o, CAR(l2), CAR(l1))) {
            CDR(tail) = l2; tail = l2; l2 = CDR(l2);
            if (NILP(l2)) { CDR(tail) = l1; break; }
        } else {
            CDR(tail) = l1; tail = l1; l1 = CDR(l1);
            if (NILP(l1)) { CDR(tail) = l2; break; }
        }
    }
    GC_UNPROTECT(2);
    if (tailp) { while (!NILP(CDR(tail))) tail = CDR(tail); *tailp = tail; }
    return hdr.cdr;
}

/* The cells being sorted are cut into pieces that no Lisp value reaches; they are kept
 * alive by a rooted vector of all cells made before sorting starts. */
typedef struct { V list, tail, rest; } Run;

static Run sort_rec(Order *o, V list, size_t size)
{
    Run r;
    if (size == 1) {
        r.list = list; r.tail = list; r.rest = CDR(list); CDR(list) = NIL;
        return r;
    }
    if (size == 2) {
        V second = CDR(list);
        if (before(o, CAR(second), CAR(list))) { V t = CAR(list); CAR(list) = CAR(second); CAR(second) = t; }
        r.list = list; r.tail = second; r.rest = CDR(second); CDR(second) = NIL;
        return r;
    }
    if (size == 3) {
        V second = CDR(list), third = CDR(second);
        V x = CAR(list), y = CAR(second), z = CAR(third);
        if (before(o, y, x)) { V t = x; x = y; y = t; }
        if (before(o, z, y)) {
            if (before(o, z, x)) { V t = x; x = z; z = y; y = t; }   /* (rotatef x z y) */
            else { V t = z; z = y; y = t; }
        }
        CAR(list) = x; CAR(second) = y; CAR(third) = z;
        r.list = list; r.tail = third; r.rest = CDR(third); CDR(third) = NIL;
        return r;
    }
    size_t half = size >> 1;
    Run a = sort_rec(o, list, half);
    Run b = sort_rec(o, a.rest, size - half);
    if (size >= 8) {
        /* already in order, or wholly reversed: join in constant time */
        if (!before(o, CAR(b.list), CAR(a.tail))) {
            CDR(a.tail) = b.list;
            r.list = a.list; r.tail = b.tail; r.rest = b.rest;
            return r;
        }
        if (before(o, CAR(b.tail), CAR(a.list))) {
            CDR(b.tail) = a.list;
            r.list = b.list; r.tail = a.tail; r.rest = b.rest;
            return r;
        }
    }
    r.list = merge_lists(o, a.list, b.list, NULL);
    r.tail = NILP(CDR(a.tail)) ? a.tail : b.tail;
    r.rest = b.rest;
    return r;
}

static V sort_list(Order *o, V list, size_t len)
{
    if (NILP(list)) return NIL;
    V cells = lisp_make_vector(len, NIL);
    GC_PROTECT(cells);
    V l = list;
    for (size_t i = 0; i < len; i++, l = CDR(l)) VEC(cells)->items[i] = l;
    Run r = sort_rec(o, list, len);
    GC_UNPROTECT(1);
    return r.list;
}

/* SBCL's unstable vector sort: a 1-based heapsort. */
static void heapify(Order *o, V *a, size_t i, size_t size)
{
    for (;;) {
        size_t left = 2 * i;
        if (left > size) return;
        size_t large = before(o, a[i], a[left]) ? left : i;
        size_t right = left + 1, largest = large;
        if (right <= size && before(o, a[large], a[right])) largest = right;
        if (largest == i) return;
        V t = a[i]; a[i] = a[largest]; a[largest] = t;
        i = largest;
    }
}

static void heapsort_vec(Order *o, V vec, size_t n)
{
    V *a = VEC(vec)->items - 1;   /* 1-based view */
    for (size_t i = n / 2; i >= 1; i--) heapify(o, a, i, n);
    for (size_t size = n; size >= 2;) {
        V t = a[1]; a[1] = a[size]; a[size] = t;
        size--;
        heapify(o, a, 1, size);
    }
}

/* SBCL's stable vector sort: bottom-up merges back and forth with a temporary vector. */
static void merge_runs(Order *o, V *src, V *dst, size_t s1, size_t e1, size_t e2)
{
    size_t i = s1, j = e1, t = s1;
    while (i < e1 && j < e2) {
        if (before(o, src[j], src[i])) dst[t++] = src[j++];
        else dst[t++] = src[i++];
    }
    while (i < e1) dst[t++] = src[i++];
    while (j < e2) dst[t++] = src[j++];
}

static void stable_sort_vec(Order *o, V vec, size_t len)
{
    if (len < 2) return;
    V temp = lisp_make_vector(len, NIL);
    GC_PROTECT(temp);
    V *vv = VEC(vec)->items, *tv = VEC(temp)->items;
    int to_temp = 1;
    for (size_t n = 1;; n *= 2) {
        size_t s1 = 0;
        V *src = to_temp ? vv : tv, *dst = to_temp ? tv : vv;
        for (size_t unsorted = 0;;) {
            s1 = unsorted;
            size_t e1 = s1 + n;
            if (e1 < len) {
                size_t e2 = e1 + n > len ? len : e1 + n;
                unsorted = e2;
                merge_runs(o, src, dst, s1, e1, e2);
                if (unsorted == len) break;
            } else {
                for (size_t i = s1; i < len; i++) dst[i] = src[i];
                break;
            }
        }
        if (s1 == 0) {
            if (to_temp) memcpy(vv, tv, len * sizeof(V));
            break;
        }
        to_temp = !to_temp;
    }
    GC_UNPROTECT(1);
}

static V sort_impl(const struct BuiltinSpec *self, int argc, V *argv, int stable)
{
    const char *fn = self->name;
    Order o;
    order_args(self, argc, argv, 2, argv[1], &o);
    V seq = argv[0];
    int sk = seq_kind(fn, seq);
    size_t len = seq_length(fn, seq);
    if (sk == SK_LIST) return sort_list(&o, seq, len);
    if (sk == SK_STRING) {
        /* sort the characters as a vector, then write them back */
        V tmp = lisp_make_vector(len, NIL);
        GC_PROTECT(tmp);
        for (size_t i = 0; i < len; i++) VEC(tmp)->items[i] = vref(seq, i);
        if (stable) stable_sort_vec(&o, tmp, len); else heapsort_vec(&o, tmp, len);
        for (size_t i = 0; i < len && i < STR(seq)->len; i++)
            STR(seq)->data[i] = (char)CHAR_VAL(VEC(tmp)->items[i]);
        GC_UNPROTECT(1);
        return seq;
    }
    if (stable) stable_sort_vec(&o, seq, len); else heapsort_vec(&o, seq, len);
    return seq;
}

#define SORT_FN(LN, CN, STABLE, DOC) \
    DEFUN(LN, CN, 2, -1, "(sequence predicate &key key)", DOC) \
    { return sort_impl(self, argc, argv, STABLE); }

SORT_FN("SORT", sort, 0,
        "Sort SEQUENCE destructively by PREDICATE and return it; lists sort stably, vectors not.")
SORT_FN("STABLE-SORT", stable_sort, 1,
        "Sort SEQUENCE destructively by PREDICATE, keeping equal elements in their order.")

/* a fresh list of the elements of a sequence */
static V seq_to_list(const char *fn, V s)
{
    size_t n = seq_length(fn, s);
    V head = NIL, tail = NIL, l = s;
    GC_PROTECT(head);
    for (size_t i = 0; i < n; i++) {
        V x;
        if (IS_CONS(s)) { x = CAR(l); l = CDR(l); } else x = vref(s, i);
        V c = lisp_cons(x, NIL);
        if (NILP(head)) head = c; else CDR(tail) = c;
        tail = c;
    }
    GC_UNPROTECT(1);
    return head;
}

DEFUN("MERGE", merge, 4, -1, "(result-type sequence1 sequence2 predicate &key key)",
      "Merge two sorted sequences into one of RESULT-TYPE (LIST, VECTOR or STRING); lists "
      "merged into a list are reused.")
{
    Order o;
    order_args(self, argc, argv, 4, argv[3], &o);
    V rt = IS_CONS(argv[0]) ? CAR(argv[0]) : argv[0];
    const char *rtn = IS_SYMBOL(rt) ? STR(SYM(rt)->name)->data : "";
    int to_list = !strcmp(rtn, "LIST"), to_string = !strcmp(rtn, "STRING") ||
        !strcmp(rtn, "SIMPLE-STRING");
    int to_vector = !strcmp(rtn, "VECTOR") || !strcmp(rtn, "SIMPLE-VECTOR");
    if (!to_list && !to_string && !to_vector)
        lisp_type_error(self->name, "RESULT-TYPE", argv[0], "(MEMBER LIST VECTOR STRING)");
    V a = argv[1], b = argv[2], merged = NIL, result = NIL;
    seq_kind(self->name, a);
    seq_kind(self->name, b);
    GC_PROTECT4(a, b, merged, result);
    if (!(to_list && (NILP(a) || IS_CONS(a)) && (NILP(b) || IS_CONS(b)))) {
        a = seq_to_list(self->name, a);
        b = seq_to_list(self->name, b);
    } else {
        if (lisp_list_length(a) < 0) lisp_type_error(self->name, "SEQUENCE1", a, "PROPER LIST");
        if (lisp_list_length(b) < 0) lisp_type_error(self->name, "SEQUENCE2", b, "PROPER LIST");
    }
    merged = NILP(a) ? b : NILP(b) ? a : merge_lists(&o, a, b, NULL);
    if (to_list) {
        result = merged;
    } else {
        size_t n = (size_t)lisp_list_length(merged);
        result = to_string ? make_like(lisp_make_string("", 0), n) : lisp_make_vector(n, NIL);
        size_t i = 0;
        for (V l = merged; IS_CONS(l); l = CDR(l)) vset(self->name, result, i++, CAR(l));
    }
    GC_UNPROTECT(4);
    return result;
}

/* ---- subseq, copy-seq, fill, replace ------------------------------------------------ */

static V subseq(const char *fn, V seq, V vstart, V vend)
{
    int sk = seq_kind(fn, seq);
    size_t start, end;
    if (sk == SK_LIST) {
        /* count only as far as needed so that a long list is not walked twice */
        size_t len = seq_length(fn, seq);
        bounds(fn, vstart, vend, len, &start, &end);
        V l = seq, head = NIL, tail = NIL;
        for (size_t i = 0; i < start; i++) l = CDR(l);
        GC_PROTECT(head);
        for (size_t i = start; i < end; i++, l = CDR(l)) {
            V c = lisp_cons(CAR(l), NIL);
            if (NILP(head)) head = c; else CDR(tail) = c;
            tail = c;
        }
        GC_UNPROTECT(1);
        return head;
    }
    bounds(fn, vstart, vend, seq_length(fn, seq), &start, &end);
    if (sk == SK_STRING) return lisp_make_string(STR(seq)->data + start, end - start);
    V r = lisp_make_vector(end - start, NIL);
    for (size_t i = start; i < end; i++) VEC(r)->items[i - start] = VEC(seq)->items[i];
    return r;
}

DEFUN("SUBSEQ", subseq, 2, 3, "(sequence start &optional end)",
      "Return a fresh copy of the elements of SEQUENCE from START below END.")
{
    if (!IS_FIXNUM(argv[1])) lisp_type_error(self->name, "START", argv[1], "(INTEGER 0)");
    return subseq(self->name, argv[0], argv[1], argc > 2 ? argv[2] : NIL);
}

DEFUN("%SET-SUBSEQ", set_subseq, 3, 4, "(sequence start [end] new)",
      "Replace the elements of SEQUENCE from START with those of NEW; return NEW.")
{
    const char *fn = "SUBSEQ";   /* errors name the place the program wrote, (setf (subseq ..)) */
    V seq = argv[0], newv = argv[argc - 1];
    V vend = argc == 4 ? argv[2] : NIL;
    size_t len = seq_length(fn, seq), start, end;
    bounds(fn, argv[1], vend, len, &start, &end);
    size_t nlen = seq_length(fn, newv);
    int nk = seq_kind(fn, newv);
    V nl = newv, l = seq;
    if (IS_CONS(seq)) for (size_t i = 0; i < start; i++) l = CDR(l);
    for (size_t i = 0; i < nlen && start + i < end; i++) {
        V x;
        if (nk == SK_LIST) { x = CAR(nl); nl = CDR(nl); } else x = vref(newv, i);
        if (IS_CONS(seq)) { CAR(l) = x; l = CDR(l); } else vset(fn, seq, start + i, x);
    }
    return newv;
}

DEFUN("COPY-SEQ", copy_seq, 1, 1, "(sequence)", "Return a fresh copy of SEQUENCE.")
{ (void)argc; return subseq(self->name, argv[0], MAKE_FIXNUM(0), NIL); }

DEFUN("FILL", fill, 2, -1, "(sequence item &key start end)",
      "Set the elements of SEQUENCE from START below END to ITEM; return SEQUENCE.")
{
    V k[2];
    lisp_keys(self, argc, argv, 2, k);
    V seq = argv[0];
    int sk = seq_kind(self->name, seq);
    size_t start, end;
    bounds(self->name, k[0], k[1], seq_length(self->name, seq), &start, &end);
    if (sk == SK_LIST) {
        V l = seq;
        for (size_t i = 0; i < end; i++, l = CDR(l)) if (i >= start) CAR(l) = argv[1];
    } else {
        for (size_t i = start; i < end; i++) vset(self->name, seq, i, argv[1]);
    }
    return seq;
}

DEFUN("REPLACE", replace, 2, -1, "(sequence1 sequence2 &key start1 end1 start2 end2)",
      "Copy elements of SEQUENCE2 into SEQUENCE1; return SEQUENCE1.")
{
    V k[4], src = NIL;
    lisp_keys(self, argc, argv, 2, k);
    V s1 = argv[0], s2 = argv[1];
    size_t a0, a1, b0, b1;
    bounds(self->name, k[0], k[1], seq_length(self->name, s1), &a0, &a1);
    bounds(self->name, k[2], k[3], seq_length(self->name, s2), &b0, &b1);
    size_t n = a1 - a0 < b1 - b0 ? a1 - a0 : b1 - b0;
    GC_PROTECT(src);
    /* copy the source first so that overlapping ranges of one sequence work */
    src = seq_kind(self->name, s2) == SK_LIST
              ? list_to_vector(s2, b0, b0 + n)
              : subseq(self->name, s2, MAKE_FIXNUM(b0), MAKE_FIXNUM(b0 + n));
    if (seq_kind(self->name, s1) == SK_LIST) {
        V l = s1;
        for (size_t i = 0; i < a0; i++) l = CDR(l);
        for (size_t i = 0; i < n; i++, l = CDR(l)) CAR(l) = vref(src, i);
    } else {
        for (size_t i = 0; i < n; i++) vset(self->name, s1, a0 + i, vref(src, i));
    }
    GC_UNPROTECT(1);
    return s1;
}

/* ---- search, mismatch --------------------------------------------------------------- */

static V seq_as_vector(const char *fn, V s, size_t *len)
{
    *len = seq_length(fn, s);
    if (seq_kind(fn, s) == SK_LIST) return list_to_vector(s, 0, *len);
    return s;
}

/* The arguments SEARCH and MISMATCH share: &key from-end test test-not key start1 end1
 * start2 end2 (in k), the test, and the two sequences as vectors (a and b, which the caller
 * roots) with their bounds. */
typedef struct {
    V k[8];
    SeqTest t;
    V a, b;
    size_t a0, a1, b0, b1;
} TwoSeqs;

static void two_sequence_args(const struct BuiltinSpec *self, int argc, V *argv, TwoSeqs *c)
{
    const char *fn = self->name;
    size_t la, lb;
    lisp_keys(self, argc, argv, 2, c->k);
    seq_make_test(fn, c->k[1], c->k[2], c->k[3], &c->t);
    c->a = seq_as_vector(fn, argv[0], &la);
    c->b = seq_as_vector(fn, argv[1], &lb);
    bounds(fn, c->k[4], c->k[5], la, &c->a0, &c->a1);
    bounds(fn, c->k[6], c->k[7], lb, &c->b0, &c->b1);
}

/* Whether element ia of the first sequence matches element ib of the second. */
static int elements_match(TwoSeqs *c, size_t ia, size_t ib)
{
    V ka = NIL;
    GC_PROTECT(ka);
    ka = seq_apply_key(c->t.key, vref(c->a, ia));
    int ok = seq_test_elt(&c->t, ka, vref(c->b, ib));
    GC_UNPROTECT(1);
    return ok;
}

/* SEARCH: the index in the second sequence where the first matches, or NIL. */
static V search_of(TwoSeqs *c)
{
    size_t n = c->a1 - c->a0;
    intptr_t found = -1;
    for (size_t s = c->b0; s + n <= c->b1; s++) {
        size_t i = 0;
        while (i < n && elements_match(c, c->a0 + i, s + i)) i++;
        if (i == n) { found = (intptr_t)s; if (!truthy(c->k[0])) break; }
    }
    return found < 0 ? NIL : MAKE_FIXNUM(found);
}

/* MISMATCH: the index in the first sequence where the two differ, or NIL. */
static V mismatch_of(TwoSeqs *c)
{
    int from_end = truthy(c->k[0]);
    size_t a0 = c->a0, a1 = c->a1, b0 = c->b0, b1 = c->b1;
    size_t na = a1 - a0, nb = b1 - b0, n = na < nb ? na : nb, i;
    for (i = 0; i < n; i++) {
        size_t ia = from_end ? a1 - 1 - i : a0 + i, ib = from_end ? b1 - 1 - i : b0 + i;
        if (!elements_match(c, ia, ib)) break;
    }
    if (i < n || na != nb) return MAKE_FIXNUM(from_end ? a1 - i : a0 + i);
    return NIL;
}

static V two_sequences(const struct BuiltinSpec *self, int argc, V *argv, V (*op)(TwoSeqs *))
{
    TwoSeqs c;
    c.a = c.b = NIL;
    GC_PROTECT2(c.a, c.b);
    two_sequence_args(self, argc, argv, &c);
    V r = op(&c);
    GC_UNPROTECT(2);
    return r;
}

#define TWO_SEQUENCES_FN(LN, CN, OP, DOC) \
    DEFUN(LN, CN, 2, -1, \
          "(sequence1 sequence2 &key from-end test test-not key start1 end1 start2 end2)", DOC) \
    { return two_sequences(self, argc, argv, OP); }

TWO_SEQUENCES_FN("SEARCH", search, search_of,
                 "Return the index in SEQUENCE2 where a subsequence matching SEQUENCE1 starts, "
                 "or NIL.")
TWO_SEQUENCES_FN("MISMATCH", mismatch, mismatch_of,
                 "Return the index in SEQUENCE1 of the first place the sequences differ, or NIL.")

/* ---- every, some, notany, notevery -------------------------------------------------- */

/* mode: 0 every, 1 some, 2 notany, 3 notevery */
static V mapping_pred(const char *fn, int argc, V *argv, int mode)
{
    int ns = argc - 1;
    V pred = argv[0];
    size_t n = (size_t)-1;
    for (int s = 0; s < ns; s++) {
        size_t len = seq_length(fn, argv[1 + s]);
        if (len < n) n = len;
    }
    V args = lisp_make_vector((size_t)ns, NIL), cursors = NIL;
    GC_PROTECT2(args, cursors);
    cursors = lisp_make_vector((size_t)ns, NIL);
    for (int s = 0; s < ns; s++) VEC(cursors)->items[s] = argv[1 + s];
    V result = (mode == 0 || mode == 2) ? T : NIL;
    for (size_t i = 0; i < n; i++) {
        for (int s = 0; s < ns; s++) {
            V sq = argv[1 + s];
            if (NILP(sq) || IS_CONS(sq)) {
                V c = VEC(cursors)->items[s];
                VEC(args)->items[s] = CAR(c);
                VEC(cursors)->items[s] = CDR(c);
            } else {
                VEC(args)->items[s] = vref(sq, i);
            }
        }
        V r = lisp_funcall(pred, ns, VEC(args)->items);
        if (mode == 0 && NILP(r)) { result = NIL; break; }
        if (mode == 1 && !NILP(r)) { result = r; break; }
        if (mode == 2 && !NILP(r)) { result = NIL; break; }
        if (mode == 3 && NILP(r)) { result = T; break; }
    }
    GC_UNPROTECT(2);
    return result;
}

#define MAPPING_FN(LN, CN, MODE, DOC) \
    DEFUN(LN, CN, 2, -1, "(predicate sequence &rest sequences)", DOC) \
    { return mapping_pred(self->name, argc, argv, MODE); }

MAPPING_FN("EVERY", every, 0,
           "True if PREDICATE is true of every element (of every set of elements, taken in step).")
MAPPING_FN("SOME", some, 1, "The first true value of PREDICATE over the elements, or NIL.")
MAPPING_FN("NOTANY", notany, 2, "True if PREDICATE is false of every element.")
MAPPING_FN("NOTEVERY", notevery, 3, "True if PREDICATE is false of some element.")

DEFUN("MAKE-SEQUENCE", make_sequence, 2, -1, "(type size &key initial-element)",
      "A new sequence of TYPE (LIST, VECTOR or STRING) and SIZE.")
{
    V k[1];
    lisp_keys(self, argc, argv, 2, k);
    size_t n = seq_size_arg(self->name, argv[1]);
    V type = IS_CONS(argv[0]) ? CAR(argv[0]) : argv[0];
    const char *tn = IS_SYMBOL(type) ? STR(SYM(type)->name)->data : "";
    V init = k[0];
    if (!strcmp(tn, "LIST")) return seq_fresh_list(self->name, n, init == UNBOUND ? NIL : init);
    if (!strcmp(tn, "STRING") || !strcmp(tn, "SIMPLE-STRING")) {
        if (init != UNBOUND && !IS_CHAR(init))
            lisp_type_error(self->name, "INITIAL-ELEMENT", init, "CHARACTER");
        V r = make_like(lisp_make_string("", 0), n);
        if (init != UNBOUND) memset(STR(r)->data, CHAR_VAL(init), n);
        return r;
    }
    if (!strcmp(tn, "VECTOR") || !strcmp(tn, "SIMPLE-VECTOR") || !strcmp(tn, "ARRAY"))
        return lisp_make_vector(n, init == UNBOUND ? MAKE_FIXNUM(0) : init);
    lisp_type_error(self->name, "TYPE", argv[0], "(MEMBER LIST VECTOR STRING)");
}

void init_sequences(void)
{
    REGISTER(find); REGISTER(find_if); REGISTER(find_if_not);
    REGISTER(position); REGISTER(position_if); REGISTER(position_if_not);
    REGISTER(count); REGISTER(count_if); REGISTER(count_if_not);
    REGISTER(remove); REGISTER(remove_if); REGISTER(remove_if_not);
    REGISTER(delete); REGISTER(delete_if); REGISTER(delete_if_not);
    REGISTER(substitute); REGISTER(substitute_if); REGISTER(nsubstitute); REGISTER(nsubstitute_if);
    REGISTER(remove_duplicates); REGISTER(delete_duplicates);
    REGISTER(reduce); REGISTER(sort); REGISTER(stable_sort); REGISTER(merge);
    REGISTER(subseq); REGISTER(set_subseq); REGISTER(copy_seq); REGISTER(fill); REGISTER(replace);
    REGISTER(search); REGISTER(mismatch);
    REGISTER(every); REGISTER(some); REGISTER(notany); REGISTER(notevery);
    REGISTER(make_sequence);
}
