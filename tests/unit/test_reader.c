/* Reader and printer from C: random bytes never crash or hang the reader, printed forms read
 * back to the same text, the REPL's "incomplete" answer, cons locations, and the exact
 * comparison and overflow checks of the numeric tower. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "lisp/core.h"
#include "lisp/numbers.h"
#include "lisp/printer.h"
#include "lisp/reader.h"

/* Read every form of text; returns forms read, or -1 after a Lisp error (kind in *err). */
static int read_all(const char *text, size_t len, int flags, int *status, char *err, size_t errlen)
{
    ExitFrame f;
    int volatile n = 0;
    frame_push(&f, FR_TOPLEVEL, NIL);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        if (err) snprintf(err, errlen, "%s", STR(SYM(COND(f.result)->type)->name)->data);
        return -1;
    }
    ReadSource src;
    reader_source_text(&src, "fuzz", text, len, 0);
    V form = NIL;
    GC_PROTECT(form);
    for (;;) {
        int k = reader_read(&src, flags, &form);
        if (status) *status = k;
        if (k != READ_FORM) break;
        n++;
    }
    GC_UNPROTECT(1);
    frame_pop(&f);
    return n;
}

/* Read the first form of text and print it with prin1 into out; 0 on error or no form. */
static int read_print(const char *text, size_t len, StrBuf *out)
{
    ExitFrame f;
    frame_push(&f, FR_TOPLEVEL, NIL);
    if (setjmp(f.jb)) { frame_restore(&f); return 0; }
    ReadSource src;
    reader_source_text(&src, "fuzz", text, len, 0);
    V form = NIL;
    GC_PROTECT(form);
    int k = reader_read(&src, 0, &form);
    if (k == READ_FORM) lisp_print_to(out, form, 1);
    GC_UNPROTECT(1);
    frame_pop(&f);
    return k == READ_FORM;
}

static const char alphabet[] = "()()'`,@#|\\\";.:0123456789+-/eEdD abcXYZ\n\t(#\\#|#(#x";

static void test_fuzz(void)
{
    srand(12345);
    char buf[96];
    int forms = 0, errors = 0, roundtrip_bad = 0, roundtrip_checked = 0;
#ifdef STRESS_GC
    const int iterations = 5000;   /* a collection at every allocation makes each one slow */
#else
    const int iterations = 40000;
#endif
    for (int iter = 0; iter < iterations; iter++) {
        size_t len = (size_t)(rand() % (int)sizeof buf);
        for (size_t i = 0; i < len; i++)
            buf[i] = (rand() % 4 == 0) ? (char)(rand() % 256)
                                       : alphabet[rand() % (int)(sizeof alphabet - 1)];
        int n = read_all(buf, len, 0, NULL, NULL, 0);
        if (n < 0) errors++;
        else forms += n;
        /* what prints must read back to the same printed text */
        StrBuf a, b;
        sb_init(&a);
        sb_init(&b);
        if (read_print(buf, len, &a)) {
            roundtrip_checked++;
            if (!read_print(a.data, a.len, &b) || b.len != a.len || memcmp(a.data, b.data, a.len) != 0) {
                if (roundtrip_bad++ < 3)
                    printf("round trip: %.*s -> %.*s\n", (int)a.len, a.data, (int)b.len, b.data ? b.data : "");
            }
        }
        sb_free(&a);
        sb_free(&b);
    }
    CHECK("fuzz: random bytes give values and errors, never a crash",
          forms > iterations / 40 && errors > iterations / 40);
    CHECK("fuzz: printed forms read back to the same text",
          roundtrip_checked > iterations / 40 && roundtrip_bad == 0);
}

static void test_deep_nesting(void)
{
    size_t n = 200000;
    char *s = malloc(2 * n);
    memset(s, '(', n);
    memset(s + n, ')', n);
    char err[64] = "";
    CHECK_INT("200000 open parentheses: an error, not a stack overflow", -1, read_all(s, 2 * n, 0, NULL, err, sizeof err));
    CHECK_STR("deep nesting is a reader-error", err, "READER-ERROR");
    free(s);
    CHECK_INT("20 levels read", 1, read_all("((((((((((((((((((((x))))))))))))))))))))", 41, 0, NULL, NULL, 0));
}

static void test_deep_printing(void)
{
    V x = NIL;
    GC_PROTECT(x);
#ifdef STRESS_GC
    const int depth = PRINT_DEPTH_LIMIT + 2000;   /* each cons is a whole collection there */
#else
    const int depth = 100000;
#endif
    for (int i = 0; i < depth; i++) x = lisp_cons(x, NIL);
    StrBuf b;
    sb_init(&b);
    lisp_print_to(&b, x, 1);
    CHECK("a list nested deeper than the limit prints, cut at the limit",
          b.len > 2 * PRINT_DEPTH_LIMIT && b.len < 3 * PRINT_DEPTH_LIMIT && strstr(b.data, "(...)"));
    sb_free(&b);
    GC_UNPROTECT(1);
}

static void test_incomplete(void)
{
    const char *text = "(defun f (x) \"doc\" #| c |# (list 'a `(b ,x) #\\) #(1 2)))";
    size_t len = strlen(text);
    int bad = 0;
    for (size_t i = 1; i < len; i++) {
        int status = -1;
        int n = read_all(text, i, READ_ALLOW_INCOMPLETE, &status, NULL, 0);
        if (n != 0 || status != READ_INCOMPLETE) bad++;
    }
    CHECK_INT("every proper prefix of a form is incomplete", 0, bad);
    int status = -1;
    CHECK_INT("the whole form reads", 1, read_all(text, len, READ_ALLOW_INCOMPLETE, &status, NULL, 0));
    CHECK_INT("then the end of input", READ_EOF, status);
    CHECK_INT("two forms on a line", 2, read_all("1 2 (3", 6, READ_ALLOW_INCOMPLETE, &status, NULL, 0));
    CHECK_INT("the third is incomplete", READ_INCOMPLETE, status);
    char err[64] = "";
    CHECK_INT("without the flag an open form is an error", -1, read_all("(a", 2, 0, NULL, err, sizeof err));
    CHECK_STR("and that error is end-of-file", err, "END-OF-FILE");
    CHECK_INT("comments only: end of input", 0, read_all("; x\n#| y |#  ", 13, READ_ALLOW_INCOMPLETE, &status, NULL, 0));
    CHECK_INT("comments only: READ_EOF", READ_EOF, status);
}

static void test_locations(void)
{
    const char *text = "\n  (a\n   (b c)\n 'd)";
    ReadSource src;
    reader_source_text(&src, "loc.lisp", text, strlen(text), 0);
    V form = NIL;
    GC_PROTECT(form);
    CHECK_INT("located form reads", READ_FORM, reader_read(&src, READ_TRACK, &form));
    const char *file = NULL;
    int line = 0, col = 0;
    CHECK("the outer list has a location", reader_location(form, &file, &line, &col));
    CHECK_STR("its file", file, "loc.lisp");
    CHECK_INT("its line", 2, line);
    CHECK_INT("its column", 3, col);
    V inner = CAR(CDR(form));
    CHECK("the inner list has a location", reader_location(inner, &file, &line, &col));
    CHECK_INT("inner line", 3, line);
    CHECK_INT("inner column", 4, col);
    V quoted = CAR(CDR(CDR(form)));
    CHECK("the quote form has a location", reader_location(quoted, &file, &line, &col));
    CHECK_INT("quote line", 4, line);
    CHECK_INT("quote column", 2, col);
    lisp_gc();
    CHECK("locations survive a collection", reader_location(inner, NULL, &line, NULL) && line == 3);
    V other = lisp_cons(NIL, NIL);
    CHECK("a cons not read has no location", !reader_location(other, NULL, NULL, NULL));
    CHECK_INT("the source is past the form", 4, src.line);
    GC_UNPROTECT(1);

    /* a file source leaves the rest in the FILE */
    FILE *fp = tmpfile();
    fputs("(x y) rest", fp);
    rewind(fp);
    reader_source_file(&src, "tmp", fp);
    CHECK_INT("file source reads", READ_FORM, reader_read(&src, 0, &form));
    char rest[16] = "";
    CHECK("the FILE keeps the rest", fgets(rest, sizeof rest, fp) && strcmp(rest, "rest") == 0);
    fclose(fp);
}

static V num(const char *text)
{
    ReadSource src;
    reader_source_text(&src, "num", text, strlen(text), 0);
    V v = NIL;
    reader_read(&src, 0, &v);
    return v;
}

static const char *error_of(V (*op)(V, V), V a, V b)
{
    static char kind[64];
    ExitFrame f;
    frame_push(&f, FR_TOPLEVEL, NIL);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        snprintf(kind, sizeof kind, "%s", STR(SYM(COND(f.result)->type)->name)->data);
        return kind;
    }
    op(a, b);
    frame_pop(&f);
    return "none";
}

static void test_numbers(void)
{
    V big = MAKE_FIXNUM(FIXNUM_MAX), one = MAKE_FIXNUM(1), two = MAKE_FIXNUM(2);
    CHECK_INT("fixnum fast add", 42, FIXNUM_VAL(num_add_fast(MAKE_FIXNUM(40), two)));
    CHECK_INT("fixnum fast sub", 38, FIXNUM_VAL(num_sub_fast(MAKE_FIXNUM(40), two)));
    CHECK_INT("fixnum fast mul", -42, FIXNUM_VAL(num_mul_fast(MAKE_FIXNUM(-21), two)));
    CHECK("fixnum fast lt", num_lt_fast(MAKE_FIXNUM(-3), two) && !num_lt_fast(two, two));
    CHECK_STR("add overflow", error_of(num_add_fast, big, one), "ARITHMETIC-ERROR");
    CHECK_STR("sub overflow", error_of(num_sub_fast, MAKE_FIXNUM(FIXNUM_MIN), one), "ARITHMETIC-ERROR");
    CHECK_STR("mul overflow", error_of(num_mul_fast, big, two), "ARITHMETIC-ERROR");
    CHECK_STR("mul overflow by min", error_of(num_mul_fast, MAKE_FIXNUM(FIXNUM_MIN), MAKE_FIXNUM(-1)), "ARITHMETIC-ERROR");
    CHECK_STR("divide by zero", error_of(num_div, one, MAKE_FIXNUM(0)), "DIVISION-BY-ZERO");
    CHECK_STR("type error", error_of(num_add, one, NIL), "TYPE-ERROR");
    CHECK_INT("max + min", -1, FIXNUM_VAL(num_add_fast(big, MAKE_FIXNUM(FIXNUM_MIN))));
    V third = NIL, d = NIL;
    GC_PROTECT2(third, d);
    third = num("1/3");
    d = num("0.3333333333333333");
    CHECK_INT("1/3 > its nearest double", 1, num_cmp(third, d));
    d = num("0.33333333333333337");
    CHECK_INT("1/3 < the next double", -1, num_cmp(third, d));
    d = num("4.611686018427387904e18");
    CHECK_INT("most-positive-fixnum < 2^62 as a double", -1, num_cmp(big, d));
    d = num("1e-300");
    CHECK_INT("tiny double > 0", 1, num_cmp(d, MAKE_FIXNUM(0)));
    CHECK_INT("tiny double < 1/4611686018427387903", -1, num_cmp(d, lisp_make_ratio(1, FIXNUM_MAX)));
    CHECK("= 1 1.0", num_equal(one, num("1.0")) && !num_eql(one, num("1.0")));
    third = num("0.0");
    d = num("-0.0");
    CHECK("eql 0.0 -0.0 is false, = is true", !num_eql(third, d) && num_equal(third, d));
    third = lisp_make_ratio(6, -4);
    CHECK("6/-4 normalises to -3/2", IS_RATIO(third) && RATIO(third)->num == -3 && RATIO(third)->den == 2);
    CHECK("4/2 is the fixnum 2", lisp_make_ratio(4, 2) == two);
    GC_UNPROTECT(2);
}

int main(int argc, char **argv)
{
    lisp_init(argc, argv);
    test_fuzz();
    test_deep_nesting();
    test_deep_printing();
    test_incomplete();
    test_locations();
    test_numbers();
    return check_status();
}
