/* strings.c — characters, strings and the vector side of sequences: comparison with CL's
 * mismatch-index results, case conversion and trimming, char predicates, make-array/vector/
 * aref/elt, concatenate, coerce and map with their result types, and write-to-string. */
#include "lisp/pprint.h"
#include "lisp/strings.h"
#include "lisp/core.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

/* ---- string designators ------------------------------------------------------------------ */

typedef struct { const char *s; size_t len; char one; } StrView;

/* A string designator (string, symbol, character) as bytes; sv must outlive the use. */
static void designator(const char *fn, const char *arg, V v, StrView *sv)
{
    if (IS_STRING(v)) { sv->s = STR(v)->data; sv->len = STR(v)->len; return; }
    if (IS_SYMBOL(v)) { V n = SYM(v)->name; sv->s = STR(n)->data; sv->len = STR(n)->len; return; }
    if (IS_CHAR(v)) { sv->one = (char)CHAR_VAL(v); sv->s = &sv->one; sv->len = 1; return; }
    lisp_type_error(fn, arg, v, "(OR STRING SYMBOL CHARACTER)");
}

static _Noreturn void bad_bounds(const char *fn, V seq, intptr_t start, intptr_t end, size_t len)
{
    V s = lisp_print_to_string(seq, 1);
    lisp_error("TYPE-ERROR", "%s: the bounding indices %ld and %ld are bad for a sequence of "
               "length %zu: %.100s", fn, (long)start, (long)end, len, STR(s)->data);
}

/* :start/:end values (UNBOUND or NIL for the defaults) checked against len. */
static void bounds(const char *fn, V seq, V vstart, V vend, size_t len, size_t *start, size_t *end)
{
    intptr_t s = 0, e = (intptr_t)len;
    if (vstart != UNBOUND && !NILP(vstart)) s = lisp_check_fixnum(fn, "START", vstart);
    if (vend != UNBOUND && !NILP(vend)) e = lisp_check_fixnum(fn, "END", vend);
    if (s < 0 || e < s || e > (intptr_t)len) bad_bounds(fn, seq, s, e, len);
    *start = (size_t)s;
    *end = (size_t)e;
}

static V string_copy_of(StrView *sv) { return lisp_make_string(sv->s, sv->len); }

/* ---- comparison -------------------------------------------------------------------------- */

enum { CMP_EQ, CMP_NE, CMP_LT, CMP_GT, CMP_LE, CMP_GE };

static V string_compare(const struct BuiltinSpec *self, int argc, V *argv, int op, int fold)
{
    const char *fn = self->name;
    StrView a, b;
    designator(fn, "STRING1", argv[0], &a);
    designator(fn, "STRING2", argv[1], &b);
    V k[4];
    lisp_keys(self, argc, argv, 2, k);
    size_t s1, e1, s2, e2;
    bounds(fn, argv[0], k[0], k[1], a.len, &s1, &e1);
    bounds(fn, argv[1], k[2], k[3], b.len, &s2, &e2);
    size_t i = s1, j = s2;
    int c = 0;
    for (; i < e1 && j < e2; i++, j++) {
        int x = (unsigned char)a.s[i], y = (unsigned char)b.s[j];
        if (fold) { x = tolower(x); y = tolower(y); }   /* as char-lessp: to lower case */
        if (x != y) { c = x < y ? -1 : 1; break; }
    }
    if (c == 0) {
        if (i == e1 && j < e2) c = -1;
        else if (i < e1 && j == e2) c = 1;
    }
    V idx = MAKE_FIXNUM((intptr_t)i);
    switch (op) {
    case CMP_EQ: return BOOL(c == 0);
    case CMP_NE: return c != 0 ? idx : NIL;
    case CMP_LT: return c < 0 ? idx : NIL;
    case CMP_GT: return c > 0 ? idx : NIL;
    case CMP_LE: return c <= 0 ? idx : NIL;
    default:     return c >= 0 ? idx : NIL;
    }
}

#define STRCMP_DOC " Arguments are string designators; :start1 :end1 :start2 :end2 select substrings."
#define DEF_STRCMP(lname, cname, op, fold, doc) \
    DEFUN(lname, cname, 2, -1, "(string1 string2 &key start1 end1 start2 end2)", doc STRCMP_DOC) \
    { return string_compare(self, argc, argv, op, fold); }

DEF_STRCMP("STRING=", string_eq, CMP_EQ, 0, "True when the strings are the same, case counting.")
DEF_STRCMP("STRING/=", string_ne, CMP_NE, 0, "The index in STRING1 of the first difference, or NIL when equal.")
DEF_STRCMP("STRING<", string_lt, CMP_LT, 0, "The mismatch index when STRING1 sorts before STRING2, else NIL.")
DEF_STRCMP("STRING>", string_gt, CMP_GT, 0, "The mismatch index when STRING1 sorts after STRING2, else NIL.")
DEF_STRCMP("STRING<=", string_le, CMP_LE, 0, "The mismatch index when STRING1 sorts before or equals STRING2, else NIL.")
DEF_STRCMP("STRING>=", string_ge, CMP_GE, 0, "The mismatch index when STRING1 sorts after or equals STRING2, else NIL.")
DEF_STRCMP("STRING-EQUAL", string_equal, CMP_EQ, 1, "True when the strings are the same, ignoring case.")
DEF_STRCMP("STRING-NOT-EQUAL", string_not_equal, CMP_NE, 1, "Like STRING/=, ignoring case.")
DEF_STRCMP("STRING-LESSP", string_lessp, CMP_LT, 1, "Like STRING<, ignoring case.")
DEF_STRCMP("STRING-GREATERP", string_greaterp, CMP_GT, 1, "Like STRING>, ignoring case.")
DEF_STRCMP("STRING-NOT-GREATERP", string_not_greaterp, CMP_LE, 1, "Like STRING<=, ignoring case.")
DEF_STRCMP("STRING-NOT-LESSP", string_not_lessp, CMP_GE, 1, "Like STRING>=, ignoring case.")

/* ---- case and trimming ------------------------------------------------------------------- */

enum { CASE_UP, CASE_DOWN, CASE_CAP };
static V string_case(const struct BuiltinSpec *self, int argc, V *argv, int mode)
{
    const char *fn = self->name;
    StrView sv;
    designator(fn, "STRING", argv[0], &sv);
    V k[2];
    lisp_keys(self, argc, argv, 1, k);
    size_t s, e;
    bounds(fn, argv[0], k[0], k[1], sv.len, &s, &e);
    V r = string_copy_of(&sv);
    char *d = STR(r)->data;
    int prev_alnum = 0;
    for (size_t i = s; i < e; i++) {
        unsigned char c = (unsigned char)d[i];
        if (mode == CASE_UP) d[i] = (char)toupper(c);
        else if (mode == CASE_DOWN) d[i] = (char)tolower(c);
        else {
            int al = isalnum(c);
            if (al) d[i] = (char)(prev_alnum ? tolower(c) : toupper(c));
            prev_alnum = al;
        }
    }
    return r;
}

DEFUN("STRING-UPCASE", string_upcase, 1, -1, "(string &key start end)",
      "A new string like STRING (a string designator) with the letters in START..END upper-cased.")
{ return string_case(self, argc, argv, CASE_UP); }
DEFUN("STRING-DOWNCASE", string_downcase, 1, -1, "(string &key start end)",
      "A new string like STRING (a string designator) with the letters in START..END lower-cased.")
{ return string_case(self, argc, argv, CASE_DOWN); }
DEFUN("STRING-CAPITALIZE", string_capitalize, 1, -1, "(string &key start end)",
      "A new string like STRING with each word's first letter upper-cased and the rest lower-cased.")
{ return string_case(self, argc, argv, CASE_CAP); }

/* Is byte c in the character bag (a string, list or vector of characters)? */
static int in_bag(const char *fn, V bag, int c)
{
    if (IS_STRING(bag)) return memchr(STR(bag)->data, c, STR(bag)->len) != NULL;
    if (IS_VECTOR(bag)) {
        for (size_t i = 0; i < VEC(bag)->len; i++)
            if (VEC(bag)->items[i] == MAKE_CHAR(c)) return 1;
        return 0;
    }
    V l = bag;
    for (; IS_CONS(l); l = CDR(l))
        if (CAR(l) == MAKE_CHAR(c)) return 1;
    if (!NILP(l)) lisp_type_error(fn, "CHARACTER-BAG", bag, "SEQUENCE");
    return 0;
}

static V string_trim(const char *fn, V bag, V str, int left, int right)
{
    StrView sv;
    designator(fn, "STRING", str, &sv);
    if (!IS_STRING(bag) && !IS_VECTOR(bag) && !IS_CONS(bag) && !NILP(bag))
        lisp_type_error(fn, "CHARACTER-BAG", bag, "SEQUENCE");
    size_t s = 0, e = sv.len;
    if (left) while (s < e && in_bag(fn, bag, (unsigned char)sv.s[s])) s++;
    if (right) while (e > s && in_bag(fn, bag, (unsigned char)sv.s[e - 1])) e--;
    return lisp_make_string(sv.s + s, e - s);
}

DEFUN("STRING-TRIM", string_trim, 2, 2, "(character-bag string)",
      "A new string: STRING without the leading and trailing characters found in CHARACTER-BAG.")
{ return string_trim(self->name, argv[0], argv[1], 1, 1); }
DEFUN("STRING-LEFT-TRIM", string_left_trim, 2, 2, "(character-bag string)",
      "A new string: STRING without the leading characters found in CHARACTER-BAG.")
{ return string_trim(self->name, argv[0], argv[1], 1, 0); }
DEFUN("STRING-RIGHT-TRIM", string_right_trim, 2, 2, "(character-bag string)",
      "A new string: STRING without the trailing characters found in CHARACTER-BAG.")
{ return string_trim(self->name, argv[0], argv[1], 0, 1); }

/* ---- making and indexing strings --------------------------------------------------------- */

/* A new string of n copies of byte c. */
static V filled_string(size_t n, int c)
{
    char *tmp = n < lisp_memory_limit() ? malloc(n + 1) : NULL;
    if (!tmp) lisp_error("STORAGE-CONDITION", "out of memory making a string of %zu characters", n);
    memset(tmp, c, n);
    V r = lisp_make_string(tmp, n);
    free(tmp);
    return r;
}

DEFUN("MAKE-STRING", make_string, 1, -1, "(size &key initial-element element-type)",
      "A new string of SIZE characters, each INITIAL-ELEMENT (default the character of code 0).")
{
    V k[2];
    lisp_keys(self, argc, argv, 1, k);
    if (!IS_FIXNUM(argv[0]) || FIXNUM_VAL(argv[0]) < 0)
        lisp_type_error(self->name, "SIZE", argv[0], "(INTEGER 0)");
    int c = 0;
    if (k[0] != UNBOUND) {
        if (!IS_CHAR(k[0])) lisp_type_error(self->name, "INITIAL-ELEMENT", k[0], "CHARACTER");
        c = CHAR_VAL(k[0]);
    }
    return filled_string((size_t)FIXNUM_VAL(argv[0]), c);
}

static size_t check_index(const char *fn, V seq, V idx, size_t len)
{
    if (!IS_FIXNUM(idx) || FIXNUM_VAL(idx) < 0)
        lisp_type_error(fn, "INDEX", idx, "(INTEGER 0)");
    intptr_t i = FIXNUM_VAL(idx);
    if ((size_t)i >= len) {
        V s = lisp_print_to_string(seq, 1);
        lisp_error("TYPE-ERROR", "%s: index %ld is out of range for a sequence of length %zu: %.100s",
                   fn, (long)i, len, STR(s)->data);
    }
    return (size_t)i;
}

DEFUN("CHAR", char, 2, 2, "(string index)", "The character at INDEX of STRING.")
{
    if (!IS_STRING(argv[0])) lisp_type_error(self->name, "STRING", argv[0], "STRING");
    size_t i = check_index(self->name, argv[0], argv[1], STR(argv[0])->len);
    return MAKE_CHAR((unsigned char)STR(argv[0])->data[i]);
}

DEFUN("SCHAR", schar, 2, 2, "(string index)", "The character at INDEX of STRING.")
{
    if (!IS_STRING(argv[0])) lisp_type_error(self->name, "STRING", argv[0], "STRING");
    size_t i = check_index(self->name, argv[0], argv[1], STR(argv[0])->len);
    return MAKE_CHAR((unsigned char)STR(argv[0])->data[i]);
}

static V set_char(const char *fn, V str, V idx, V ch)
{
    if (!IS_STRING(str)) lisp_type_error(fn, "STRING", str, "STRING");
    size_t i = check_index(fn, str, idx, STR(str)->len);
    if (!IS_CHAR(ch)) lisp_type_error(fn, "NEW-VALUE", ch, "CHARACTER");
    STR(str)->data[i] = (char)CHAR_VAL(ch);
    return ch;
}

DEFUN("%SET-CHAR", set_char, 3, 3, "(string index new-value)",
      "Store NEW-VALUE at INDEX of STRING: the expansion of (setf (char string index) new-value).")
{ return set_char("(SETF CHAR)", argv[0], argv[1], argv[2]); }

DEFUN("STRING", string, 1, 1, "(x)",
      "X as a string: a string itself, a symbol's name, or a one-character string.")
{
    if (IS_STRING(argv[0])) return argv[0];
    StrView sv;
    designator(self->name, "X", argv[0], &sv);
    return string_copy_of(&sv);
}

/* ---- characters ------------------------------------------------------------------------- */

static int check_char(const char *fn, V v)
{
    if (!IS_CHAR(v)) lisp_type_error(fn, "CHARACTER", v, "CHARACTER");
    return CHAR_VAL(v);
}

DEFUN("CHAR-CODE", char_code, 1, 1, "(character)", "The code of CHARACTER.")
{ return MAKE_FIXNUM(check_char(self->name, argv[0])); }

DEFUN("CHAR-INT", char_int, 1, 1, "(character)", "The code of CHARACTER.")
{ return MAKE_FIXNUM(check_char(self->name, argv[0])); }

#define CHAR_CODE_LIMIT 1114112
DEFUN("CODE-CHAR", code_char, 1, 1, "(code)", "The character whose code is CODE.")
{
    if (!IS_FIXNUM(argv[0]) || FIXNUM_VAL(argv[0]) < 0 || FIXNUM_VAL(argv[0]) >= CHAR_CODE_LIMIT)
        lisp_type_error(self->name, "CODE", argv[0], "(INTEGER 0 (1114112))");
    return MAKE_CHAR(FIXNUM_VAL(argv[0]));
}

/* Case-insensitive comparisons fold to lower case, as SBCL's do: "_" sorts before "a"
 * and "A" alike. */
static int fold(int c) { return c < 128 ? tolower(c) : c; }

static V char_compare(const char *fn, int argc, V *argv, int op, int ci)
{
    for (int i = 0; i < argc; i++) check_char(fn, argv[i]);
    if (op == CMP_NE) {      /* all pairwise different */
        for (int i = 0; i < argc; i++)
            for (int j = i + 1; j < argc; j++) {
                int a = CHAR_VAL(argv[i]), b = CHAR_VAL(argv[j]);
                if (ci) { a = fold(a); b = fold(b); }
                if (a == b) return NIL;
            }
        return T;
    }
    for (int i = 0; i + 1 < argc; i++) {
        int a = CHAR_VAL(argv[i]), b = CHAR_VAL(argv[i + 1]);
        if (ci) { a = fold(a); b = fold(b); }
        int ok = op == CMP_EQ ? a == b : op == CMP_LT ? a < b : op == CMP_GT ? a > b
               : op == CMP_LE ? a <= b : a >= b;
        if (!ok) return NIL;
    }
    return T;
}

#define DEF_CHARCMP(lname, cname, op, ci, doc) \
    DEFUN(lname, cname, 1, -1, "(character &rest characters)", doc) \
    { return char_compare(lname, argc, argv, op, ci); }

DEF_CHARCMP("CHAR=", char_eq, CMP_EQ, 0, "True when all the characters are the same.")
DEF_CHARCMP("CHAR/=", char_ne, CMP_NE, 0, "True when no two of the characters are the same.")
DEF_CHARCMP("CHAR<", char_lt, CMP_LT, 0, "True when the character codes strictly increase.")
DEF_CHARCMP("CHAR>", char_gt, CMP_GT, 0, "True when the character codes strictly decrease.")
DEF_CHARCMP("CHAR<=", char_le, CMP_LE, 0, "True when the character codes never decrease.")
DEF_CHARCMP("CHAR>=", char_ge, CMP_GE, 0, "True when the character codes never increase.")
DEF_CHARCMP("CHAR-EQUAL", char_equal, CMP_EQ, 1, "Like CHAR=, ignoring case.")
DEF_CHARCMP("CHAR-NOT-EQUAL", char_not_equal, CMP_NE, 1, "Like CHAR/=, ignoring case.")
DEF_CHARCMP("CHAR-LESSP", char_lessp, CMP_LT, 1, "Like CHAR<, ignoring case.")
DEF_CHARCMP("CHAR-GREATERP", char_greaterp, CMP_GT, 1, "Like CHAR>, ignoring case.")
DEF_CHARCMP("CHAR-NOT-GREATERP", char_not_greaterp, CMP_LE, 1, "Like CHAR<=, ignoring case.")
DEF_CHARCMP("CHAR-NOT-LESSP", char_not_lessp, CMP_GE, 1, "Like CHAR>=, ignoring case.")

DEFUN("CHAR-UPCASE", char_upcase, 1, 1, "(character)", "The upper-case form of CHARACTER.")
{ int c = check_char(self->name, argv[0]); return MAKE_CHAR(c < 128 ? toupper(c) : c); }
DEFUN("CHAR-DOWNCASE", char_downcase, 1, 1, "(character)", "The lower-case form of CHARACTER.")
{ int c = check_char(self->name, argv[0]); return MAKE_CHAR(c < 128 ? tolower(c) : c); }

static int check_radix(const char *fn, int argc, V *argv, int i)
{
    if (argc <= i) return 10;
    if (!IS_FIXNUM(argv[i]) || FIXNUM_VAL(argv[i]) < 2 || FIXNUM_VAL(argv[i]) > 36)
        lisp_type_error(fn, "RADIX", argv[i], "(INTEGER 2 36)");
    return (int)FIXNUM_VAL(argv[i]);
}

DEFUN("DIGIT-CHAR-P", digit_char_p, 1, 2, "(character &optional (radix 10))",
      "The weight of CHARACTER as a digit of RADIX, or NIL when it is not one.")
{
    int c = check_char(self->name, argv[0]);
    int radix = check_radix(self->name, argc, argv, 1);
    int w = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'z' ? c - 'a' + 10
          : c >= 'A' && c <= 'Z' ? c - 'A' + 10 : 99;
    return w < radix ? MAKE_FIXNUM(w) : NIL;
}

DEFUN("DIGIT-CHAR", digit_char, 1, 2, "(weight &optional (radix 10))",
      "The character (upper case) for digit WEIGHT of RADIX, or NIL when WEIGHT >= RADIX.")
{
    if (!IS_FIXNUM(argv[0]) || FIXNUM_VAL(argv[0]) < 0)
        lisp_type_error(self->name, "WEIGHT", argv[0], "(INTEGER 0)");
    int radix = check_radix(self->name, argc, argv, 1);
    intptr_t w = FIXNUM_VAL(argv[0]);
    if (w >= radix) return NIL;
    return MAKE_CHAR(w < 10 ? '0' + w : 'A' + w - 10);
}

#define DEF_CHARP(lname, cname, test, doc) \
    DEFUN(lname, cname, 1, 1, "(character)", doc) \
    { int c = check_char(lname, argv[0]); return BOOL(c < 128 && (test)); }

DEF_CHARP("ALPHA-CHAR-P", alpha_char_p, isalpha(c), "True when CHARACTER is a letter.")
DEF_CHARP("ALPHANUMERICP", alphanumericp, isalnum(c), "True when CHARACTER is a letter or a digit.")
DEF_CHARP("UPPER-CASE-P", upper_case_p, isupper(c), "True when CHARACTER is an upper-case letter.")
DEF_CHARP("LOWER-CASE-P", lower_case_p, islower(c), "True when CHARACTER is a lower-case letter.")
DEF_CHARP("BOTH-CASE-P", both_case_p, isalpha(c), "True when CHARACTER has an upper and a lower case.")
DEF_CHARP("GRAPHIC-CHAR-P", graphic_char_p, c >= 32 && c < 127, "True when CHARACTER prints as itself.")

/* ---- printing to strings ----------------------------------------------------------------- */

DEFUN("WRITE-TO-STRING", write_to_string, 1, -1, "(object &key (escape t) pretty)",
      "The text WRITE would write for OBJECT, as a string: like PRIN1-TO-STRING, or "
      "PRINC-TO-STRING when :escape is NIL; :pretty (default *print-pretty*) chooses whether "
      "long forms are broken across lines.")
{
    V k[2];
    lisp_keys(self, argc, argv, 1, k);
    StrBuf b;
    sb_init(&b);
    pp_print_mode(&b, argv[0], k[0] == UNBOUND || !NILP(k[0]), 0,
                  k[1] == UNBOUND ? pp_enabled() : !NILP(k[1]));
    return sb_take_string(&b);
}

/* ---- sequences: a uniform view of lists, vectors and strings ------------------------------ */

static intptr_t seq_length(const char *fn, const char *arg, V s)
{
    if (IS_STRING(s)) return (intptr_t)STR(s)->len;
    if (IS_VECTOR(s)) return (intptr_t)VEC(s)->len;
    if (IS_CONS(s) || NILP(s)) {
        intptr_t n = lisp_list_length(s);
        if (n < 0) lisp_type_error(fn, arg, s, "PROPER-LIST");
        return n;
    }
    lisp_type_error(fn, arg, s, "SEQUENCE");
}

/* A cursor over a sequence: lists advance a cons, vectors and strings an index. */
typedef struct { V seq; V cell; size_t i; } Cursor;

static void cursor_init(Cursor *c, V seq) { c->seq = seq; c->cell = seq; c->i = 0; }

static V cursor_next(Cursor *c)
{
    V s = c->seq;
    if (IS_STRING(s)) return MAKE_CHAR((unsigned char)STR(s)->data[c->i++]);
    if (IS_VECTOR(s)) return VEC(s)->items[c->i++];
    V v = CAR(c->cell);
    c->cell = CDR(c->cell);
    return v;
}

enum { RT_LIST, RT_VECTOR, RT_STRING, RT_NIL };

/* A sequence result type: LIST, VECTOR, STRING and their CL synonyms. */
static int result_type(const char *fn, V type, int allow_nil)
{
    if (NILP(type)) {
        if (allow_nil) return RT_NIL;
        lisp_type_error(fn, "RESULT-TYPE", type, "SEQUENCE TYPE SPECIFIER");
    }
    V name = type;
    if (IS_CONS(type)) name = CAR(type);     /* (vector t), (simple-array character (*)) */
    if (IS_SYMBOL(name)) {
        const char *s = STR(SYM(name)->name)->data;
        if (!strcmp(s, "LIST") || !strcmp(s, "CONS")) return RT_LIST;
        if (!strcmp(s, "STRING") || !strcmp(s, "SIMPLE-STRING") || !strcmp(s, "BASE-STRING") ||
            !strcmp(s, "SIMPLE-BASE-STRING")) return RT_STRING;
        if (!strcmp(s, "VECTOR") || !strcmp(s, "SIMPLE-VECTOR") || !strcmp(s, "ARRAY") ||
            !strcmp(s, "SIMPLE-ARRAY")) {
            if (IS_CONS(type) && IS_CONS(CDR(type)) && IS_SYMBOL(CAR(CDR(type)))) {
                const char *et = STR(SYM(CAR(CDR(type)))->name)->data;
                if (!strcmp(et, "CHARACTER") || !strcmp(et, "BASE-CHAR")) return RT_STRING;
            }
            return RT_VECTOR;
        }
    }
    lisp_type_error(fn, "RESULT-TYPE", type, "(MEMBER LIST VECTOR STRING)");
}

/* A result being filled element by element. out is rooted by the caller. */
typedef struct { int type; V out; V tail; size_t i; const char *fn; } Builder;

static void builder_start(Builder *b, const char *fn, int type, size_t n)
{
    b->fn = fn; b->type = type; b->i = 0; b->tail = NIL;
    if (type == RT_VECTOR) b->out = lisp_make_vector(n, NIL);
    else if (type == RT_STRING) {
        b->out = filled_string(n, ' ');
    } else b->out = NIL;
}

/* Adds v; for lists b->out must be rooted, and v is rooted across the cons here. */
static void builder_add(Builder *b, V v)
{
    if (b->type == RT_VECTOR) VEC(b->out)->items[b->i++] = v;
    else if (b->type == RT_STRING) {
        if (!IS_CHAR(v)) lisp_type_error(b->fn, "element", v, "CHARACTER");
        STR(b->out)->data[b->i++] = (char)CHAR_VAL(v);
    } else if (b->type == RT_LIST) {
        V cell = lisp_cons(v, NIL);
        if (NILP(b->out)) b->out = cell; else CDR(b->tail) = cell;
        b->tail = cell;
    }
}

DEFUN("CONCATENATE", concatenate, 1, -1, "(result-type &rest sequences)",
      "A new sequence of RESULT-TYPE (list, vector or string) holding the elements of "
      "SEQUENCES in order.")
{
    int type = result_type(self->name, argv[0], 0);
    size_t total = 0;
    for (int i = 1; i < argc; i++) total += (size_t)seq_length(self->name, "SEQUENCE", argv[i]);
    Builder b;
    b.out = NIL;
    GC_PROTECT(b.out);
    builder_start(&b, "CONCATENATE", type, total);
    for (int i = 1; i < argc; i++) {
        intptr_t n = seq_length(self->name, "SEQUENCE", argv[i]);
        Cursor c;
        cursor_init(&c, argv[i]);
        for (intptr_t j = 0; j < n; j++) builder_add(&b, cursor_next(&c));
    }
    GC_UNPROTECT(1);
    return b.out;
}

DEFUN("MAP", map, 3, -1, "(result-type function sequence &rest sequences)",
      "Call FUNCTION on the first elements of the SEQUENCES, then the second ones, ... up to "
      "the shortest, collecting the values into a RESULT-TYPE (list, vector, string, or NIL "
      "for none).")
{
    enum { MAX_SEQS = 32 };
    int type = result_type(self->name, argv[0], 1);
    int nseq = argc - 2;
    if (nseq > MAX_SEQS) lisp_error("PROGRAM-ERROR", "%s: at most %d sequences", self->name, MAX_SEQS);
    intptr_t n = -1;
    for (int i = 0; i < nseq; i++) {
        intptr_t l = seq_length(self->name, "SEQUENCE", argv[2 + i]);
        if (n < 0 || l < n) n = l;
    }
    Cursor cur[MAX_SEQS];
    V args[MAX_SEQS];
    for (int i = 0; i < nseq; i++) { cursor_init(&cur[i], argv[2 + i]); args[i] = NIL; }
    Builder b;
    b.out = NIL;
    GC_PROTECT(b.out);
    builder_start(&b, "MAP", type, (size_t)n);
    for (intptr_t j = 0; j < n; j++) {
        /* elements stay reachable from the sequences in argv */
        for (int i = 0; i < nseq; i++) args[i] = cursor_next(&cur[i]);
        V r = lisp_funcall(argv[1], nseq, args);
        if (type != RT_NIL) {
            GC_PROTECT(r);
            builder_add(&b, r);
            GC_UNPROTECT(1);
        }
    }
    GC_UNPROTECT(1);
    return type == RT_NIL ? NIL : b.out;
}

static int type_named(V type, const char *name)
{
    return IS_SYMBOL(type) && !strcmp(STR(SYM(type)->name)->data, name);
}

DEFUN("COERCE", coerce, 2, 2, "(object result-type)",
      "OBJECT converted to RESULT-TYPE: between lists, vectors and strings; a real to FLOAT "
      "or DOUBLE-FLOAT (dessin has only doubles); a one-character string or symbol to "
      "CHARACTER; a symbol to FUNCTION; T leaves it as it is.")
{
    V x = argv[0], type = argv[1];
    if (type == T) return x;
    if (type_named(type, "FLOAT") || type_named(type, "DOUBLE-FLOAT") ||
        type_named(type, "SINGLE-FLOAT") || type_named(type, "SHORT-FLOAT") ||
        type_named(type, "LONG-FLOAT") || type_named(type, "REAL") || type_named(type, "NUMBER")) {
        if (!lisp_is_real(x)) lisp_type_error(self->name, "OBJECT", x, "REAL");
        if (type_named(type, "REAL") || type_named(type, "NUMBER") || IS_DOUBLE(x)) return x;
        return lisp_make_double(lisp_to_double(x));
    }
    if (type_named(type, "INTEGER") || type_named(type, "FIXNUM") || type_named(type, "RATIONAL")) {
        if (IS_FIXNUM(x) || (IS_RATIO(x) && type_named(type, "RATIONAL"))) return x;
        lisp_type_error(self->name, "OBJECT", x, STR(SYM(type)->name)->data);
    }
    if (type_named(type, "CHARACTER")) {
        if (IS_CHAR(x)) return x;
        if ((IS_STRING(x) || IS_SYMBOL(x))) {
            StrView sv;
            designator(self->name, "OBJECT", x, &sv);
            if (sv.len == 1) return MAKE_CHAR((unsigned char)sv.s[0]);
        }
        lisp_type_error(self->name, "OBJECT", x, "CHARACTER");
    }
    if (type_named(type, "FUNCTION")) {
        if (IS_FUNCTION(x)) return x;
        if (IS_SYMBOL(x) && SYM(x)->function != UNBOUND && !(SYM(x)->h.flags & SYM_MACRO))
            return SYM(x)->function;
        lisp_type_error(self->name, "OBJECT", x, "FUNCTION");
    }
    if (type_named(type, "SEQUENCE")) {
        seq_length(self->name, "OBJECT", x);
        return x;
    }
    int rt = result_type(self->name, type, 0);
    if (!IS_STRING(x) && !IS_VECTOR(x) && !IS_CONS(x) && !NILP(x))
        lisp_type_error(self->name, "OBJECT", x, "SEQUENCE");
    if ((rt == RT_LIST && (IS_CONS(x) || NILP(x))) || (rt == RT_STRING && IS_STRING(x)) ||
        (rt == RT_VECTOR && (IS_VECTOR(x) || IS_STRING(x))))
        return x;
    intptr_t n = seq_length(self->name, "OBJECT", x);
    Builder b;
    b.out = NIL;
    GC_PROTECT(b.out);
    builder_start(&b, "COERCE", rt, (size_t)n);
    Cursor c;
    cursor_init(&c, x);
    for (intptr_t j = 0; j < n; j++) builder_add(&b, cursor_next(&c));
    GC_UNPROTECT(1);
    return b.out;
}

/* ---- arrays ------------------------------------------------------------------------------ */

/* The arrays of the subset are one-dimensional: vectors and strings. */
static intptr_t array_length(const char *fn, V a)
{
    if (IS_VECTOR(a)) return (intptr_t)VEC(a)->len;
    if (IS_STRING(a)) return (intptr_t)STR(a)->len;
    lisp_type_error(fn, "ARRAY", a, "ARRAY");
}
DEFUN("ARRAY-DIMENSIONS", array_dimensions, 1, 1, "(array)", "Return the list of ARRAY's dimensions.")
{ return lisp_cons(MAKE_FIXNUM(array_length(self->name, argv[0])), NIL); }
DEFUN("ARRAY-DIMENSION", array_dimension, 2, 2, "(array axis)", "Return ARRAY's dimension AXIS (0).")
{
    intptr_t n = array_length(self->name, argv[0]);
    if (argv[1] != MAKE_FIXNUM(0)) lisp_type_error(self->name, "AXIS", argv[1], "(INTEGER 0 0)");
    return MAKE_FIXNUM(n);
}
DEFUN("ARRAY-RANK", array_rank, 1, 1, "(array)", "Return the number of ARRAY's dimensions (1).")
{ array_length(self->name, argv[0]); return MAKE_FIXNUM(1); }
DEFUN("ARRAY-TOTAL-SIZE", array_total_size, 1, 1, "(array)", "Return the number of ARRAY's elements.")
{ return MAKE_FIXNUM(array_length(self->name, argv[0])); }

DEFUN("MAKE-ARRAY", make_array, 1, -1,
      "(dimension &key initial-element initial-contents element-type adjustable fill-pointer)",
      "A new one-dimensional array of DIMENSION elements (an integer or a list of one), each "
      "INITIAL-ELEMENT (default 0) or taken from the sequence INITIAL-CONTENTS. With "
      ":element-type character it is a string.")
{
    V k[5];
    lisp_keys(self, argc, argv, 1, k);
    V dim = argv[0];
    if (IS_CONS(dim)) {
        if (!NILP(CDR(dim)))
            lisp_error("ERROR", "%s: only one-dimensional arrays are supported", self->name);
        dim = CAR(dim);
    }
    if (!IS_FIXNUM(dim) || FIXNUM_VAL(dim) < 0)
        lisp_type_error(self->name, "DIMENSION", argv[0], "(INTEGER 0)");
    if ((k[3] != UNBOUND && !NILP(k[3])) || (k[4] != UNBOUND && !NILP(k[4])))
        lisp_error("ERROR", "%s: adjustable arrays and fill pointers are not supported", self->name);
    size_t n = (size_t)FIXNUM_VAL(dim);
    int is_string = 0;
    if (k[2] != UNBOUND && (type_named(k[2], "CHARACTER") || type_named(k[2], "BASE-CHAR") ||
                            type_named(k[2], "STANDARD-CHAR")))
        is_string = 1;
    if (k[0] != UNBOUND && k[1] != UNBOUND)
        lisp_error("ERROR", "%s: both :initial-element and :initial-contents given", self->name);
    Builder b;
    b.out = NIL;
    GC_PROTECT(b.out);
    builder_start(&b, "MAKE-ARRAY", is_string ? RT_STRING : RT_VECTOR, n);
    if (k[1] != UNBOUND) {
        intptr_t m = seq_length(self->name, "INITIAL-CONTENTS", k[1]);
        if ((size_t)m != n)
            lisp_error("ERROR", "%s: :initial-contents has %ld elements, not %zu", self->name,
                       (long)m, n);
        Cursor c;
        cursor_init(&c, k[1]);
        for (size_t j = 0; j < n; j++) builder_add(&b, cursor_next(&c));
    } else {
        V init = k[0] != UNBOUND ? k[0] : is_string ? MAKE_CHAR(0) : MAKE_FIXNUM(0);
        for (size_t j = 0; j < n; j++) builder_add(&b, init);
    }
    GC_UNPROTECT(1);
    return b.out;
}

DEFUN("VECTOR", vector, 0, -1, "(&rest objects)", "A new vector holding OBJECTS.")
{
    V v = lisp_make_vector((size_t)argc, NIL);
    for (int i = 0; i < argc; i++) VEC(v)->items[i] = argv[i];
    return v;
}

static V vector_ref(const char *fn, V a, V idx)
{
    if (IS_STRING(a)) return MAKE_CHAR((unsigned char)STR(a)->data[check_index(fn, a, idx, STR(a)->len)]);
    if (IS_VECTOR(a)) return VEC(a)->items[check_index(fn, a, idx, VEC(a)->len)];
    lisp_type_error(fn, "ARRAY", a, "VECTOR");
}

static V vector_set(const char *fn, V a, V idx, V v)
{
    if (IS_STRING(a)) return set_char(fn, a, idx, v);
    if (IS_VECTOR(a)) { VEC(a)->items[check_index(fn, a, idx, VEC(a)->len)] = v; return v; }
    lisp_type_error(fn, "ARRAY", a, "VECTOR");
}

DEFUN("AREF", aref, 2, 2, "(array index)", "The element at INDEX of the vector or string ARRAY.")
{ return vector_ref(self->name, argv[0], argv[1]); }

DEFUN("SVREF", svref, 2, 2, "(vector index)", "The element at INDEX of VECTOR.")
{
    if (!IS_VECTOR(argv[0])) lisp_type_error(self->name, "VECTOR", argv[0], "SIMPLE-VECTOR");
    return vector_ref(self->name, argv[0], argv[1]);
}

DEFUN("%SET-AREF", set_aref, 3, 3, "(array index new-value)",
      "Store NEW-VALUE at INDEX of ARRAY: the expansion of (setf (aref array index) new-value).")
{ return vector_set("(SETF AREF)", argv[0], argv[1], argv[2]); }

static V list_cell_at(const char *fn, V seq, V idx)
{
    if (!IS_FIXNUM(idx) || FIXNUM_VAL(idx) < 0) lisp_type_error(fn, "INDEX", idx, "(INTEGER 0)");
    intptr_t i = FIXNUM_VAL(idx);
    V l = seq;
    for (intptr_t j = 0; j < i && IS_CONS(l); j++) l = CDR(l);
    if (!IS_CONS(l)) {
        V s = lisp_print_to_string(seq, 1);
        lisp_error("TYPE-ERROR", "%s: index %ld is out of range for the list %.100s", fn,
                   (long)i, STR(s)->data);
    }
    return l;
}

DEFUN("ELT", elt, 2, 2, "(sequence index)", "The element at INDEX of the list, vector or string SEQUENCE.")
{
    V s = argv[0];
    if (IS_CONS(s) || NILP(s)) return CAR(list_cell_at(self->name, s, argv[1]));
    if (IS_STRING(s) || IS_VECTOR(s)) return vector_ref(self->name, s, argv[1]);
    lisp_type_error(self->name, "SEQUENCE", s, "SEQUENCE");
}

DEFUN("%SET-ELT", set_elt, 3, 3, "(sequence index new-value)",
      "Store NEW-VALUE at INDEX of SEQUENCE: the expansion of (setf (elt sequence index) new-value).")
{
    V s = argv[0];
    if (IS_CONS(s) || NILP(s)) { CAR(list_cell_at("(SETF ELT)", s, argv[1])) = argv[2]; return argv[2]; }
    return vector_set("(SETF ELT)", s, argv[1], argv[2]);
}

void init_strings(void)
{
    REGISTER(string_eq); REGISTER(string_ne); REGISTER(string_lt); REGISTER(string_gt);
    REGISTER(string_le); REGISTER(string_ge); REGISTER(string_equal); REGISTER(string_not_equal);
    REGISTER(string_lessp); REGISTER(string_greaterp); REGISTER(string_not_greaterp);
    REGISTER(string_not_lessp);
    REGISTER(string_upcase); REGISTER(string_downcase); REGISTER(string_capitalize);
    REGISTER(string_trim); REGISTER(string_left_trim); REGISTER(string_right_trim);
    REGISTER(make_string); REGISTER(char); REGISTER(schar); REGISTER(set_char); REGISTER(string);
    REGISTER(char_code); REGISTER(char_int); REGISTER(code_char);
    REGISTER(char_eq); REGISTER(char_ne); REGISTER(char_lt); REGISTER(char_gt); REGISTER(char_le);
    REGISTER(char_ge); REGISTER(char_equal); REGISTER(char_not_equal); REGISTER(char_lessp);
    REGISTER(char_greaterp); REGISTER(char_not_greaterp); REGISTER(char_not_lessp);
    REGISTER(char_upcase); REGISTER(char_downcase); REGISTER(digit_char_p); REGISTER(digit_char);
    REGISTER(alpha_char_p); REGISTER(alphanumericp); REGISTER(upper_case_p);
    REGISTER(lower_case_p); REGISTER(both_case_p); REGISTER(graphic_char_p);
    REGISTER(write_to_string);
    REGISTER(concatenate); REGISTER(map); REGISTER(coerce);
    REGISTER(make_array); REGISTER(vector); REGISTER(aref); REGISTER(svref); REGISTER(set_aref);
    REGISTER(array_dimensions); REGISTER(array_dimension); REGISTER(array_rank); REGISTER(array_total_size);
    REGISTER(elt); REGISTER(set_elt);
}
