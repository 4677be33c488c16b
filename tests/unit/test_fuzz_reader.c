/* Reader and evaluator under bad input: random bytes and mutated Lisp text are read and
 * evaluated form by form; each form gives a value or a Lisp error of a known condition type,
 * the interpreter's stacks come back to where they were, and what was defined before survives. */
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>
#include <unistd.h>

#include "check.h"
#include "lisp/core.h"
#include "lisp/eval.h"
#include "lisp/reader.h"

/* A small deterministic generator, so the runs do not depend on the C library's rand(). */
static unsigned long long rng_state;
static void rng_seed(unsigned long long s) { rng_state = s * 6364136223846793005ULL + 1442695040888963407ULL; }
static unsigned rng(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (unsigned)(rng_state >> 16);
}
static unsigned rng_below(unsigned n) { return n ? rng() % n : 0; }

/* A guard against hangs: an evaluation still running after its budget is interrupted, as
 * Ctrl-C would, and counted as a hang. */
static volatile sig_atomic_t alarm_fired;
#ifdef STRESS_GC
/* a collection at every allocation makes each evaluation far slower: fewer texts, more time */
#define FUZZ_TEXTS 600
#define EVAL_BUDGET 120
#define DEEP "2000"        /* nesting of the forms built at run time */
#define SCALED(n) ((n) * FUZZ_TEXTS / 20000 * 3 / 4)   /* a smaller sample varies more */
#else
#define DEEP "100000"
#define SCALED(n) (n)
#define FUZZ_TEXTS 20000
#define EVAL_BUDGET 5
#endif
static void on_alarm(int sig) { (void)sig; alarm_fired = 1; lisp_interrupted = 1; }
static void arm(int seconds)
{
    struct itimerval it = { { 0, 0 }, { seconds, 0 } };
    alarm_fired = 0;
    setitimer(ITIMER_REAL, &it, NULL);
}
static void disarm(void)
{
    struct itimerval it = { { 0, 0 }, { 0, 0 } };
    setitimer(ITIMER_REAL, &it, NULL);
}

/* The types an error from bad input may have; anything else means a corrupt condition. */
static const char *const known_types[] = {
    "ERROR", "SIMPLE-ERROR", "TYPE-ERROR", "PROGRAM-ERROR", "ARITHMETIC-ERROR",
    "DIVISION-BY-ZERO", "FLOATING-POINT-OVERFLOW", "CELL-ERROR", "UNBOUND-VARIABLE",
    "UNDEFINED-FUNCTION", "FILE-ERROR", "READER-ERROR", "END-OF-FILE", "GEOMETRY-ERROR",
    "STORAGE-CONDITION", "CONTROL-ERROR", "STREAM-ERROR", "PACKAGE-ERROR", NULL
};

/* The global definitions before the fuzz. Mutated text may redefine a standard function
 * (as (defun 1+ ...) does); each text's definitions are undone so one text cannot change
 * what the next is tested against. The saved objects stay rooted in a Lisp vector. */
static V saved;
static size_t nsaved;
static int redefinitions;
static void count_sym(V sym, void *ctx) { (void)sym; (*(size_t *)ctx)++; }
static void save_sym(V sym, void *ctx)
{
    size_t *i = ctx;
    if (*i + 4 > VEC(saved)->len) return;
    VEC(saved)->items[(*i)++] = sym;
    VEC(saved)->items[(*i)++] = SYM(sym)->function;
    VEC(saved)->items[(*i)++] = SYM(sym)->value;
    VEC(saved)->items[(*i)++] = MAKE_FIXNUM(SYM(sym)->h.flags);
}
static void save_definitions(void)
{
    size_t n = 0;
    symbols_each(count_sym, &n);
    saved = lisp_make_vector(4 * n, NIL);
    GC_PROTECT(saved);   /* for the whole run */
    nsaved = 0;
    symbols_each(save_sym, &nsaved);
}
static void restore_definitions(void)
{
    V *it = VEC(saved)->items;
    for (size_t i = 0; i < nsaved; i += 4) {
        Symbol *s = SYM(it[i]);
        if (s->function != it[i + 1] || s->value != it[i + 2] || s->h.flags != FIXNUM_VAL(it[i + 3])) {
            redefinitions++;
            s->function = it[i + 1];
            s->value = it[i + 2];
            s->h.flags = (uint16_t)FIXNUM_VAL(it[i + 3]);
        }
    }
}

typedef struct {
    int forms, values, errors, read_errors, bad_conditions, hangs, state_leaks;
    char last_type[64], last_msg[256];
} Tally;

static void note_condition(Tally *t, V c)
{
    const char *ty = lisp_condition_type_name(c);
    int known = 0;
    for (int i = 0; ty && known_types[i]; i++) known |= !strcmp(ty, known_types[i]);
    V m = lisp_condition_message(c);
    if (!known || !IS_STRING(m) || STR(m)->len == 0) {
        if (t->bad_conditions++ < 3) printf("odd condition: %s\n", ty ? ty : "(null)");
    }
    snprintf(t->last_type, sizeof t->last_type, "%s", ty ? ty : "");
    snprintf(t->last_msg, sizeof t->last_msg, "%s", IS_STRING(m) ? STR(m)->data : "");
}

/* Read text form by form; evaluate each when eval is set and print its value. The first
 * reader error ends the text, as it ends a script. */
static void run_text(const char *text, size_t len, int eval, Tally *t)
{
    size_t roots = gc_root_top, specials = special_top;
    V *sp = vs_sp;
    int depth = call_depth;
    ExitFrame *top = exit_top;
    ReadSource src;
    reader_source_text(&src, "fuzz", text, len, 0);
    for (;;) {
        V form = NIL;
        ExitFrame f;
        arm(EVAL_BUDGET);
        frame_push(&f, FR_TOPLEVEL, NIL);
        if (setjmp(f.jb)) {
            frame_restore(&f);
            disarm();
            if (alarm_fired) t->hangs++;
            t->read_errors++;
            note_condition(t, last_condition);
            break;
        }
        int k = reader_read(&src, 0, &form);
        frame_pop(&f);
        if (k != READ_FORM) { disarm(); break; }
        t->forms++;
        if (!eval) { disarm(); continue; }
        GC_PROTECT(form);
        V r = NIL;
        int failed = lisp_run_toplevel_form(form, &r);
        disarm();
        if (alarm_fired) {
            t->hangs++;
            if (t->hangs < 3) printf("hang on: %.*s\n", (int)(len > 200 ? 200 : len), text);
        }
        if (failed) {
            t->errors++;
            note_condition(t, last_condition);
        } else {
            t->values++;
            StrBuf b;
            sb_init(&b);
            lisp_print_to(&b, r, 1);
            sb_free(&b);
        }
        GC_UNPROTECT(1);
    }
    if (saved) restore_definitions();
    if (gc_root_top != roots || special_top != specials || vs_sp != sp || call_depth != depth
        || exit_top != top) {
        if (t->state_leaks++ < 3) printf("state not restored after: %.*s\n", (int)(len > 200 ? 200 : len), text);
    }
}

static const char alphabet[] = "()()()'`,@#|\\\";.:0123456789+-/eEdD abcxyz\n\t#\\#|#(#'|#";

static void test_random_bytes(void)
{
    rng_seed(1);
    Tally t = { 0 };
    char buf[128];
    for (int iter = 0; iter < FUZZ_TEXTS; iter++) {
        size_t len = rng_below(sizeof buf);
        for (size_t i = 0; i < len; i++)
            buf[i] = rng_below(3) == 0 ? (char)rng_below(256) : alphabet[rng_below(sizeof alphabet - 1)];
        run_text(buf, len, 1, &t);
    }
    printf("random bytes: %d forms, %d values, %d errors, %d reader errors\n",
           t.forms, t.values, t.errors, t.read_errors);
    CHECK("random bytes: many forms read", t.forms > SCALED(5000));
    CHECK("random bytes: both values and evaluation errors", t.values > SCALED(1000) && t.errors > SCALED(1000));
    CHECK("random bytes: reader errors too", t.read_errors > SCALED(1000));
    CHECK_INT("random bytes: every error is a known condition with a message", 0, t.bad_conditions);
    CHECK_INT("random bytes: no hang", 0, t.hangs);
    CHECK_INT("random bytes: stacks restored after every text", 0, t.state_leaks);
}

/* Valid programs of the subset, pure (no files, no exit), with small literals so that
 * mutated loop counts stay small. */
static const char *const corpus[] = {
    "(defun fz-len (l) (if (null l) 0 (1+ (fz-len (cdr l))))) (fz-len '(a b c))",
    "(let ((s 0)) (dotimes (i 9) (incf s i)) s)",
    "(let ((r nil)) (dolist (x '(1 2 3) (nreverse r)) (push (list x (* x x)) r)))",
    "(format nil \"~a ~s ~d ~5,2f ~{~a~^, ~} ~%~~\" 'a \"b\" 42 3.14159 '(1 2 3))",
    "(let ((v #(1 2 3))) (setf (aref v 1) 'x) (list v (length v) (elt v 2)))",
    "`(a ,(+ 1 2) ,@(list 4 5) . 6)",
    "(handler-case (error \"boom ~a\" 1) (error (c) (format nil \"~a\" c)))",
    "(labels ((ev (n) (if (= n 0) t (od (1- n)))) (od (n) (if (= n 0) nil (ev (1- n))))) (ev 7))",
    "(flet ((sq (x) (* x x))) (mapcar #'sq '(1 2 3/4 1.5d0)))",
    "(multiple-value-bind (q r) (floor 7 2) (list q r (truncate -7 2) (round 5/2)))",
    "(destructuring-bind (a (b c) &key (d 4)) '(1 (2 3) :d 5) (list a b c d))",
    "(catch 'k (unwind-protect (throw 'k 1) (princ-to-string 2)))",
    "(block b (tagbody (go x) (return-from b 0) x (return-from b 1)))",
    "(typecase 1/2 (integer 'i) (ratio 'r) (t 'o))",
    "(case 'b ((a) 1) ((b c) 2) (otherwise 3))",
    "(let ((x (list 1 2 3))) (push 0 x) (pop x) (pushnew 9 x) (reverse x))",
    "(string-upcase (concatenate 'string \"ab\" \"cd\" (string #\\e)))",
    "#| block #| nested |# comment |# (list 1e3 1.5d0 -0.0 '|Mixed| :key #\\Space)",
    "(defmacro fz-twice (f) `(progn ,f ,f)) (let ((n 0)) (fz-twice (incf n)) n)",
    "(apply #'+ 10 (mapcan (lambda (x) (if (oddp x) nil (list x))) '(1 2 3 4 5 6)))",
    "(nth 1 '(a b c))  ; a comment\n(cons 'x 'y)",
    "(let ((f (lambda (&optional (a 1) &rest r) (list a r)))) (funcall f 2 3 4))",
    "(apply #'max 3 '(1 7 2)) (expt 2 10) (sqrt 16) (/ 1 3) (* 1.0 1/3)",
    "(read-from-string \"(a . b)\") (prin1-to-string '(\"s\" #\\a 1/2))",
    "(defvar *fz-v* 3) (let ((*fz-v* 4)) (symbol-value '*fz-v*))",
    "(ignore-errors (car 5)) (assert (= 1 1)) (values 1 2 3)",
};
#define NCORPUS ((int)(sizeof corpus / sizeof corpus[0]))

static size_t mutate(char *out, size_t cap, int seed_entry)
{
    const char *base = corpus[seed_entry];
    size_t len = strlen(base);
    if (len > cap) len = cap;
    memcpy(out, base, len);
    int edits = 1 + (int)rng_below(4);
    for (int e = 0; e < edits; e++) {
        size_t pos = len ? rng_below((unsigned)len) : 0;
        switch (rng_below(7)) {
        case 0: if (len) out[pos] = alphabet[rng_below(sizeof alphabet - 1)]; break;
        case 1: if (len) { memmove(out + pos, out + pos + 1, len - pos - 1); len--; } break;
        case 2: if (len < cap) { memmove(out + pos + 1, out + pos, len - pos); out[pos] = alphabet[rng_below(sizeof alphabet - 1)]; len++; } break;
        case 3: len = pos; break;                                   /* truncated */
        case 4: if (len) out[pos] = (char)rng_below(256); break;   /* any byte */
        case 5: {                                                   /* splice another program in */
            const char *o = corpus[rng_below(NCORPUS)];
            size_t ol = strlen(o), from = rng_below((unsigned)ol), n = rng_below((unsigned)(ol - from) + 1);
            if (len + n <= cap) { memmove(out + pos + n, out + pos, len - pos); memcpy(out + pos, o + from, n); len += n; }
            break;
        }
        default: {                                                  /* a paren or quote more or less */
            static const char pq[] = "()\"|";
            if (len < cap) { memmove(out + pos + 1, out + pos, len - pos); out[pos] = pq[rng_below(4)]; len++; }
            break;
        }
        }
    }
    return len;
}

static void test_mutations(void)
{
    Tally t = { 0 };
    for (int i = 0; i < NCORPUS; i++) run_text(corpus[i], strlen(corpus[i]), 1, &t);
    CHECK_INT("corpus: every program reads and runs without an error", 0, t.errors + t.read_errors);
    CHECK("corpus: the programs give values", t.values >= NCORPUS);

    rng_seed(2);
    memset(&t, 0, sizeof t);
    char buf[512];
    for (int iter = 0; iter < FUZZ_TEXTS; iter++) {
        size_t len = mutate(buf, sizeof buf, (int)rng_below(NCORPUS));
        run_text(buf, len, 1, &t);
    }
    printf("mutations: %d forms, %d values, %d errors, %d reader errors\n",
           t.forms, t.values, t.errors, t.read_errors);
    CHECK("mutations: most still read", t.forms > SCALED(14000));
    CHECK("mutations: values and errors", t.values > SCALED(5000) && t.errors > SCALED(2000) && t.read_errors > SCALED(2000));
    CHECK_INT("mutations: every error is a known condition with a message", 0, t.bad_conditions);
    CHECK_INT("mutations: no hang", 0, t.hangs);
    CHECK_INT("mutations: stacks restored", 0, t.state_leaks);
}

/* One text, its expected outcome: the condition type of the first error (or "" when every
 * form gives a value) and a piece of its message. */
static void expect(const char *name, const char *text, size_t len, const char *type, const char *msg_part)
{
    Tally t = { 0 };
    run_text(text, len, 1, &t);
    char label[160];
    snprintf(label, sizeof label, "%s: condition type", name);
    CHECK_STR(label, type, t.last_type);
    snprintf(label, sizeof label, "%s: message has \"%s\"", name, msg_part);
    if (strstr(t.last_msg, msg_part)) printf("PASS %s\n", label);
    else { printf("FAIL %s: got \"%s\"\n", label, t.last_msg); check_failures++; }
    snprintf(label, sizeof label, "%s: no hang, stacks restored", name);
    CHECK(label, t.hangs == 0 && t.state_leaks == 0 && t.bad_conditions == 0);
}
#define EXPECT(name, text, type, part) expect(name, text, sizeof text - 1, type, part)

static void test_specific(void)
{
    EXPECT("unbalanced close", "(+ 1 2))", "READER-ERROR", "unmatched close parenthesis");
    EXPECT("unbalanced open", "(+ 1 (2)", "END-OF-FILE", "");
    EXPECT("block comment without end", "1 #| never closed", "END-OF-FILE", "");
    EXPECT("string without end", "\"abc", "END-OF-FILE", "");
    EXPECT("ratio over zero", "1/0", "READER-ERROR", "division by zero");
    EXPECT("huge integer", "123456789012345678901234567890", "READER-ERROR", "too large");
    EXPECT("huge float", "1e400", "READER-ERROR", "too large");
    EXPECT("huge ratio", "1/123456789012345678901234567890", "READER-ERROR", "too large");
    EXPECT("dot alone", "(a . )", "READER-ERROR", "");
    EXPECT("comma outside backquote", ",x", "READER-ERROR", "comma");
    EXPECT("unknown character name", "#\\Nonsense", "READER-ERROR", "");
    EXPECT("division by zero at run time", "(/ 1 0)", "DIVISION-BY-ZERO", "");
    EXPECT("float overflow at run time", "(* 1d300 1d300)", "FLOATING-POINT-OVERFLOW", "");
    EXPECT("integer overflow", "(* most-positive-fixnum 2)", "ARITHMETIC-ERROR", "integer overflow");
    EXPECT("nthcdr past the end", "(assert (null (nthcdr 100000000000 '(1 2)))) (car 1)", "TYPE-ERROR", "CAR");
    EXPECT("remainders by -1", "(assert (eql 0 (mod most-negative-fixnum -1))) (assert (eql 0 (rem most-negative-fixnum -1))) (floor most-negative-fixnum -1)",
           "ARITHMETIC-ERROR", "overflow");
    EXPECT("runaway recursion", "(defun fz-down (n) (1+ (fz-down (1+ n)))) (fz-down 0)", "STORAGE-CONDITION", "stack overflow");

    /* 100000 open parentheses: the depth limit, not the C stack */
    size_t n = 100000;
    char *s = malloc(n + 1);
    memset(s, '(', n);
    expect("100000 open parentheses", s, n, "READER-ERROR", "nested more than");
    /* the same inside a string, a comment and after a quote */
    s[0] = '"';
    expect("100000 parentheses in an open string", s, n, "END-OF-FILE", "");
    memcpy(s, "#|", 2);
    expect("100000 parentheses in an open comment", s, n, "END-OF-FILE", "");
    for (size_t i = 0; i < n; i++) s[i] = "'("[i & 1];
    expect("quote and paren 50000 times", s, n, "READER-ERROR", "nested more than");
    free(s);

    /* forms nested deeper than the reader allows, built at run time and evaluated */
    EXPECT("evaluating a form " DEEP " deep",
           "(let ((f 0)) (dotimes (i " DEEP ") (setq f (list '1+ f))) (assert (= (eval f) " DEEP "))) (car 'x)",
           "TYPE-ERROR", "CAR");
    EXPECT("printing a list " DEEP " deep",
           "(let ((f nil)) (dotimes (i " DEEP ") (setq f (list f))) (length (prin1-to-string f))) (car 'x)",
           "TYPE-ERROR", "CAR");
}

/* What was defined before bad input is still there after it. */
static void test_state_survives(void)
{
    Tally t = { 0 };
    const char *def = "(defun fz-keep (x) (* x 10)) (defvar *fz-keep* 7)";
    run_text(def, strlen(def), 1, &t);
    rng_seed(3);
    char buf[256];
    for (int iter = 0; iter < 2000; iter++) {
        size_t len = mutate(buf, sizeof buf, (int)rng_below(NCORPUS));
        run_text(buf, len, 1, &t);
    }
    ExitFrame f;
    V r = NIL;
    frame_push(&f, FR_TOPLEVEL, NIL);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        r = NIL;
    } else {
        ReadSource src;
        const char *use = "(+ (fz-keep 4) *fz-keep*)";
        reader_source_text(&src, "use", use, strlen(use), 0);
        V form = NIL;
        GC_PROTECT(form);
        reader_read(&src, 0, &form);
        r = lisp_eval(form);
        GC_UNPROTECT(1);
        frame_pop(&f);
    }
    CHECK("a function and a variable defined before 2000 bad texts still work",
          IS_FIXNUM(r) && FIXNUM_VAL(r) == 47);
}

int main(int argc, char **argv)
{
    lisp_init(argc, argv);
    signal(SIGALRM, on_alarm);
    /* anything the fuzz writes lands in a fresh folder */
    const char *tmp = getenv("TMPDIR");
    char dir[512];
    snprintf(dir, sizeof dir, "%s/dessin-fuzz-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(dir) || chdir(dir) != 0) { printf("FAIL cannot make a scratch folder\n"); return 1; }
    save_definitions();
    test_random_bytes();
    test_mutations();
    test_specific();
    printf("standard definitions changed by fuzzed text and put back: %d\n", redefinitions);
    test_state_survives();
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (chdir("..") != 0 || system(cmd) != 0) printf("note: scratch folder %s left behind\n", dir);
    return check_status();
}
