/* libFuzzer target: sequences of geometry calls. The bytes are read as a little program over
 * four plate slots and four solid slots: each byte picks an operation, the next bytes its
 * slots and small numbers. The program is written out as Lisp forms (one per operation) and
 * run through the harness, so every call goes through the same checks of its arguments a
 * user's call does; the slots are put back after each input. */
#include "harness.h"

typedef struct { char *s; size_t len, cap; } Text;
static void put(Text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
#include <stdarg.h>
static void put(Text *t, const char *fmt, ...)
{
    va_list ap;
    for (;;) {
        va_start(ap, fmt);
        int n = vsnprintf(t->s + t->len, t->cap - t->len, fmt, ap);
        va_end(ap);
        if (n < 0) abort();
        if ((size_t)n < t->cap - t->len) { t->len += (size_t)n; return; }
        t->cap = t->cap * 2 + (size_t)n + 64;
        t->s = realloc(t->s, t->cap);
        if (!t->s) abort();
    }
}

static const char *axis(unsigned b) { static const char *a[] = { ":x", ":y", ":z", ":w" }; return a[b & 3]; }
static const char *face(unsigned b) { static const char *f[] = { ":start", ":end", "\"end\"", "\"nope\"" }; return f[b & 3]; }
static const char *joint(unsigned b) { static const char *j[] = { "\"j0\"", "\"j1\"", "\"j2\"", "\"nope\"" }; return j[b & 3]; }
static double num(unsigned b) { return ((int)(b & 0xff) - 64) / 8.0; }

/* The slots, made afresh for every input (posing and move-vertex change a solid in place,
 * so one input must not see another's); *max-faces* kept small, as a solid near the default
 * 20 million faces takes the kernel longer than the budget to measure (its loops do not
 * look at the interrupt flag). */
static const char slots[] =
    "(setq p0 (regular-plate 6 1.0 :center '(0 0 0)))"
    "(setq p1 (regular-plate 6 1.0 :center '(0 0 1) :control t))"
    "(setq p2 (regular-plate 8 1.2 :center '(0 0 2)))"
    "(setq p3 (regular-plate 4 0.8 :center '(0 0 3)))"
    "(setq s0 (skin (list p0 p1 p2) :name \"a\"))"
    "(setq s1 (skin (list p2 p3) :name \"b\"))"
    "(setq s2 (null-solid p3 :name \"j0\"))"
    "(setq s3 s0)";

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc; (void)argv;
    fz_init_with("(defvar p0) (defvar p1) (defvar p2) (defvar p3) (defvar s0) (defvar s1) (defvar s2) (defvar s3)"
                 "(setq *max-faces* 200000)"
                 /* a muscle that moves the pivot and turns the ring by its own coefficient */
                 "(defun fz-muscle (axis degrees) (declare (ignore axis))"
                 "  (list :child-shift (* 0.01 degrees) :pivot-shift (list (* 0.02 degrees) 0 (* -0.01 degrees))"
                 "        :coefficient (if (< degrees 0) 0.3 0)))");
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n)
{
    static Text t;
    t.len = 0;
    put(&t, "%s", slots);
    size_t i = 0;
#define B() (i < n ? d[i++] : 0u)
    for (int ops = 0; i < n && ops < 24; ops++) {
        unsigned op = B() % 20, a = B() & 3, b = B() & 3, c = B();
        unsigned x = B(), y = B(), z = B();
        switch (op) {
        case 0: put(&t, "(setq p%u (regular-plate %u %g :center '(%g %g %g)))", a, 3 + (c & 7), 0.25 + (b + 1) / 2.0, num(x), num(y), num(z)); break;
        case 1: put(&t, "(setq p%u (translate p%u %g %g %g))", a, b, num(c), num(x), num(y)); break;
        case 2: put(&t, "(setq p%u (rotate p%u %s %d))", a, b, axis(c), (int)x * 3); break;
        case 3: put(&t, "(setq p%u (scale p%u %g))", a, b, num(c)); break;
        case 4: put(&t, "(setq p%u (resample-plate p%u %u))", a, b, c & 15); break;
        case 5: put(&t, "(setq s%u (skin (list p%u p%u) :name \"k%u\"))", a, b, c & 3, a); break;
        case 6: put(&t, "(setq s%u (skin (list p%u p%u p%u) :caps %s :align %s))", a, b, c & 3, (c >> 2) & 3, c & 16 ? "t" : "nil", c & 32 ? "t" : "nil"); break;
        case 7:
            if (c & 4)
                put(&t, "(setq s%u (null-solid p%u :name %s :muscle 'fz-muscle :muscle-scale %g))", a, b, joint(c), num(x));
            else
                put(&t, "(setq s%u (null-solid p%u :name %s :coefficient %g))", a, b, joint(c), num(x));
            break;
        case 8: put(&t, "(setq s%u (glue s%u s%u))", a, b, c & 3); break;
        case 9: put(&t, "(setq s%u (glue s%u s%u s%u))", a, b, c & 3, (c >> 2) & 3); break;
        case 10: put(&t, "(setq s%u (glue s%u s%u :at %s))", a, b, c & 3, face(x)); break;
        case 11: put(&t, "(setq s%u (subdivide s%u %u))", a, b, c % 3); break;
        case 12: put(&t, "(setq s%u (rotate-joint s%u %s %s %d))", a, b, joint(c), axis(c >> 2), (int)(int8_t)x); break;
        case 13: put(&t, "(reset-pose s%u)", a); break;
        case 14: put(&t, "(setq s%u (connection s%u (list %s) :name %s))", a, b, face(c), face(x)); break;
        case 15: put(&t, "(setq s%u (rename-face s%u %s %s))", a, b, face(c), face(x)); break;
        case 16: put(&t, "(list (solid-volume s%u) (solid-area s%u) (solid-euler s%u) (solid-bounds s%u) (solid-parts s%u) (solid-joints s%u) (solid-face-names s%u))", a, a, a, a, a, a, a); break;
        case 17: put(&t, "(setq s%u (move-vertex s%u %u %g %g %g))", a, b, c, num(x), num(y), num(z)); break;
        case 18: put(&t, "(setq s%u (translate s%u %g %g %g))", a, b, num(c), num(x), num(y)); break;
        default: put(&t, "(setq s%u (pose s%u '((%s %s %d))))", a, b, joint(c), axis(c >> 2), (int)(int8_t)x); break;
        }
    }
#undef B
    fz_run_text(t.s, t.len);
    return 0;
}
