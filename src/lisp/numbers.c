/* numbers.c — fixnums, ratios of fixnums and doubles: their constructors, generic arithmetic
 * with CL's float contagion, exact rational comparison, and every numeric builtin of the
 * language. No bignums: an integer result outside the fixnum range is an arithmetic-error,
 * and no NaN or infinity is ever made. */
#include "lisp/numbers.h"
#include "lisp/gc.h"

#include "base/numfmt.h"

#include <math.h>
#include <string.h>

typedef __int128 i128;

/* ---------------------------------------------------------------------------------------
 * Constructors
 * ------------------------------------------------------------------------------------- */

_Noreturn static void overflow(void)
{
    lisp_error("ARITHMETIC-ERROR", "integer overflow");
}

_Noreturn static void div_by_zero(const char *fn)
{
    lisp_error_with("DIVISION-BY-ZERO", "OPERATION", lisp_intern(fn), "%s: division by zero", fn);
}

V lisp_make_integer(intptr_t n)
{
    if (n < FIXNUM_MIN || n > FIXNUM_MAX) overflow();
    return MAKE_FIXNUM(n);
}

static V make_int128(i128 n)
{
    if (n < FIXNUM_MIN || n > FIXNUM_MAX) overflow();
    return MAKE_FIXNUM((intptr_t)n);
}

V lisp_make_double(double d)
{
    if (isnan(d)) lisp_error("ARITHMETIC-ERROR", "floating-point invalid operation");
    if (isinf(d)) lisp_error("FLOATING-POINT-OVERFLOW", "floating-point overflow");
    Double *o = (Double *)lisp_alloc_object(OT_DOUBLE, sizeof(Double));
    o->d = d;
    return (V)o;
}

static i128 gcd128(i128 a, i128 b)
{
    if (a < 0) a = -a;
    if (b < 0) b = -b;
    while (b != 0) { i128 t = a % b; a = b; b = t; }
    return a;
}

/* num/den with den != 0, both within +-2^126: reduced, sign on the numerator. */
static V make_ratio128(i128 num, i128 den)
{
    if (den == 0) div_by_zero("/");
    if (den < 0) { num = -num; den = -den; }
    i128 g = gcd128(num, den);
    if (g > 1) { num /= g; den /= g; }
    if (den == 1) return make_int128(num);
    if (num < FIXNUM_MIN || num > FIXNUM_MAX || den > FIXNUM_MAX) overflow();
    Ratio *r = (Ratio *)lisp_alloc_object(OT_RATIO, sizeof(Ratio));
    r->num = (intptr_t)num;
    r->den = (intptr_t)den;
    return (V)r;
}

V lisp_make_ratio(intptr_t num, intptr_t den)
{
    return make_ratio128(num, den);
}

/* ---------------------------------------------------------------------------------------
 * Access
 * ------------------------------------------------------------------------------------- */

static void check_number(const char *fn, V v)
{
    if (!IS_NUMBER(v)) lisp_type_error(fn, "NUMBER", v, "NUMBER");
}

static intptr_t check_integer(const char *fn, V v)
{
    if (!IS_FIXNUM(v)) lisp_type_error(fn, "INTEGER", v, "INTEGER");
    return FIXNUM_VAL(v);
}

static void check_rational(const char *fn, V v)
{
    if (!IS_RATIONAL(v)) lisp_type_error(fn, "RATIONAL", v, "RATIONAL");
}

/* numerator and denominator of a rational */
static inline void rat_parts(V v, intptr_t *n, intptr_t *d)
{
    if (IS_FIXNUM(v)) { *n = FIXNUM_VAL(v); *d = 1; }
    else { *n = RATIO(v)->num; *d = RATIO(v)->den; }
}

static double rat_to_double(intptr_t n, intptr_t d)
{
    if (d == 1) return (double)n;
    const intptr_t exact = (intptr_t)1 << 53;
    if (n > -exact && n < exact && d < exact) return (double)n / (double)d;   /* one rounding */
    return (double)((long double)n / (long double)d);
}

double num_to_double(V v)
{
    if (IS_FIXNUM(v)) return (double)FIXNUM_VAL(v);
    if (IS_DOUBLE(v)) return DBL(v);
    return rat_to_double(RATIO(v)->num, RATIO(v)->den);
}

/* ---------------------------------------------------------------------------------------
 * Arithmetic
 * ------------------------------------------------------------------------------------- */

enum { OP_ADD, OP_SUB, OP_MUL, OP_DIV };
static const char *const op_names[] = { "+", "-", "*", "/" };

static V arith(int op, V a, V b)
{
    const char *fn = op_names[op];
    if (IS_DOUBLE(a) && IS_DOUBLE(b) && op != OP_DIV) {   /* the float loops' case, first */
        double x = DBL(a), y = DBL(b);
        return lisp_make_double(op == OP_ADD ? x + y : op == OP_SUB ? x - y : x * y);
    }
    check_number(fn, a);
    check_number(fn, b);
    if (IS_DOUBLE(a) || IS_DOUBLE(b)) {
        double x = num_to_double(a), y = num_to_double(b), r;
        switch (op) {
        case OP_ADD: r = x + y; break;
        case OP_SUB: r = x - y; break;
        case OP_MUL: r = x * y; break;
        default:
            if (y == 0.0) div_by_zero(fn);
            r = x / y;
        }
        return lisp_make_double(r);
    }
    if (IS_FIXNUM(a) && IS_FIXNUM(b)) {
        i128 x = FIXNUM_VAL(a), y = FIXNUM_VAL(b);
        switch (op) {
        case OP_ADD: return make_int128(x + y);
        case OP_SUB: return make_int128(x - y);
        case OP_MUL: return make_int128(x * y);
        default:
            if (y == 0) div_by_zero(fn);
            return make_ratio128(x, y);
        }
    }
    intptr_t an, ad, bn, bd;
    rat_parts(a, &an, &ad);
    rat_parts(b, &bn, &bd);
    switch (op) {
    case OP_ADD: return make_ratio128((i128)an * bd + (i128)bn * ad, (i128)ad * bd);
    case OP_SUB: return make_ratio128((i128)an * bd - (i128)bn * ad, (i128)ad * bd);
    case OP_MUL: {
        /* cross-reduce first so the products stay within 126 bits */
        i128 g1 = gcd128(an, bd), g2 = gcd128(bn, ad);
        if (g1 == 0) g1 = 1;
        if (g2 == 0) g2 = 1;
        return make_ratio128((i128)(an / g1) * (bn / g2), (i128)(ad / g2) * (bd / g1));
    }
    default:
        if (bn == 0) div_by_zero(fn);
        return make_ratio128((i128)an * bd, (i128)ad * bn);
    }
}

V num_add(V a, V b) { return arith(OP_ADD, a, b); }
V num_sub(V a, V b) { return arith(OP_SUB, a, b); }
V num_mul(V a, V b) { return arith(OP_MUL, a, b); }
V num_div(V a, V b) { return arith(OP_DIV, a, b); }

V num_negate(V a)
{
    if (IS_FIXNUM(a)) return lisp_make_integer(-FIXNUM_VAL(a));
    check_number("-", a);
    if (IS_DOUBLE(a)) return lisp_make_double(-DBL(a));
    return make_ratio128(-(i128)RATIO(a)->num, RATIO(a)->den);
}

int num_zerop(V a)
{
    if (IS_FIXNUM(a)) return FIXNUM_VAL(a) == 0;
    if (IS_DOUBLE(a)) return DBL(a) == 0.0;
    return 0;   /* a ratio is never zero */
}

static int sign_of(V a)
{
    if (IS_FIXNUM(a)) return (FIXNUM_VAL(a) > 0) - (FIXNUM_VAL(a) < 0);
    if (IS_DOUBLE(a)) return (DBL(a) > 0) - (DBL(a) < 0);
    return RATIO(a)->num > 0 ? 1 : -1;
}

/* Sign of x - n/d (d > 0) computed exactly: x = m * 2^e with the integer m below 2^53. */
static int cmp_double_rat(double x, intptr_t n, intptr_t d)
{
    if (x == 0.0) return (n < 0) - (n > 0);
    int e;
    double f = frexp(x, &e);
    i128 m = (i128)(int64_t)ldexp(f, 53);
    e -= 53;
    i128 p = m * d;                          /* |p| < 2^115; compare p * 2^e with n */
    if (e >= 0) {
        if (e > 11) return m > 0 ? 1 : -1;  /* |x| >= 2^64 > |n/d| */
        p *= (i128)1 << e;
        return (p > n) - (p < n);
    }
    int k = -e;
    if (k >= 120) {                          /* |p / 2^k| < 1 */
        if (n >= 1) return -1;
        if (n <= -1) return 1;
        return m > 0 ? 1 : -1;
    }
    i128 q = p >> k;                         /* floor */
    i128 rem = p - q * ((i128)1 << k);
    if (q < n) return -1;
    if (q > n) return 1;
    return rem > 0;
}

int num_cmp(V a, V b)
{
    if (IS_FIXNUM(a) && IS_FIXNUM(b)) return (FIXNUM_VAL(a) > FIXNUM_VAL(b)) - (FIXNUM_VAL(a) < FIXNUM_VAL(b));
    if (IS_DOUBLE(a) && IS_DOUBLE(b)) return (DBL(a) > DBL(b)) - (DBL(a) < DBL(b));
    check_number("<", a);
    check_number("<", b);
    if (IS_DOUBLE(a) && IS_DOUBLE(b)) return (DBL(a) > DBL(b)) - (DBL(a) < DBL(b));
    intptr_t n, d;
    if (IS_DOUBLE(a)) { rat_parts(b, &n, &d); return cmp_double_rat(DBL(a), n, d); }
    if (IS_DOUBLE(b)) { rat_parts(a, &n, &d); return -cmp_double_rat(DBL(b), n, d); }
    intptr_t an, ad, bn, bd;
    rat_parts(a, &an, &ad);
    rat_parts(b, &bn, &bd);
    i128 l = (i128)an * bd, r = (i128)bn * ad;
    return (l > r) - (l < r);
}

int num_equal(V a, V b)
{
    if (!IS_NUMBER(a) || !IS_NUMBER(b)) return 0;
    return num_cmp(a, b) == 0;
}

int num_eql(V a, V b)
{
    if (a == b) return 1;
    if (IS_DOUBLE(a) && IS_DOUBLE(b)) {
        double x = DBL(a), y = DBL(b);
        return memcmp(&x, &y, sizeof x) == 0;
    }
    if (IS_RATIO(a) && IS_RATIO(b))
        return RATIO(a)->num == RATIO(b)->num && RATIO(a)->den == RATIO(b)->den;
    return 0;
}

/* ---------------------------------------------------------------------------------------
 * Printing
 * ------------------------------------------------------------------------------------- */

void num_print(StrBuf *out, V v)
{
    if (IS_FIXNUM(v)) sb_printf(out, "%ld", (long)FIXNUM_VAL(v));
    else if (IS_RATIO(v)) sb_printf(out, "%ld/%ld", (long)RATIO(v)->num, (long)RATIO(v)->den);
    else {
        char buf[NUMFMT_BUFSIZE];
        size_t n = numfmt_lisp(DBL(v), buf);
        sb_write(out, buf, n);
    }
}

/* ---------------------------------------------------------------------------------------
 * Division with rounding: truncate computed per type, floor, ceiling and round derived from
 * it exactly as SBCL does (number-theoretic adjustments on the remainder).
 * ------------------------------------------------------------------------------------- */

typedef enum { RM_TRUNC, RM_FLOOR, RM_CEIL, RM_ROUND } RoundMode;

static V fix_from_double(double q)
{
    if (!(q >= -4611686018427387904.0 && q < 4611686018427387904.0)) overflow();
    return MAKE_FIXNUM((intptr_t)q);
}

/* Quotient and remainder of x by y; results rooted by the caller through out[]. */
static void divide_q(const char *fn, RoundMode mode, V x, V y, V out[2], int want_q)
{
    if (!IS_NUMBER(x)) lisp_type_error(fn, "NUMBER", x, "REAL");
    if (!IS_NUMBER(y)) lisp_type_error(fn, "DIVISOR", y, "REAL");
    if (num_zerop(y)) div_by_zero(fn);
    V q;
    if (IS_FIXNUM(x) && IS_FIXNUM(y)) {
        intptr_t a = FIXNUM_VAL(x), b = FIXNUM_VAL(y);
        intptr_t tq = a / b, tr = a % b;
        if (tr != 0) {
            if (mode == RM_FLOOR && (tr < 0) != (b < 0)) { tq--; tr += b; }
            else if (mode == RM_CEIL && (tr < 0) == (b < 0)) { tq++; tr -= b; }
            else if (mode == RM_ROUND) {
                i128 twice = 2 * (i128)(tr < 0 ? -tr : tr), ab = b < 0 ? -(i128)b : b;
                if (twice > ab || (twice == ab && (tq & 1))) {
                    if ((tr < 0) == (b < 0)) { tq++; tr -= b; }
                    else { tq--; tr += b; }
                }
            }
        }
        out[0] = lisp_make_integer(tq);
        out[1] = MAKE_FIXNUM(tr);
        return;
    }
    if (IS_DOUBLE(x) || IS_DOUBLE(y)) {
        /* as SBCL: q = (truncate (/ a b)), r = a - q b, then moved by one for floor, ceiling
         * and round. All in doubles, so that a remainder is found even where the quotient
         * is too large for a fixnum (mod and rem never make it). */
        double a = num_to_double(x), b = num_to_double(y);
        double q = trunc(a / b) + 0.0;   /* an integer has no sign of zero */
        /* the quotient is an integer, so (* q divisor) has no sign of zero: (rem -0.0 5) is -0.0 */
        double rem = a - q * b;
        if (rem != 0.0) {
            int up = 0, down = 0;
            if (mode == RM_FLOOR) down = b < 0 ? a > 0 : a < 0;
            else if (mode == RM_CEIL) up = b < 0 ? a < 0 : a > 0;
            else if (mode == RM_ROUND) {
                double thresh = fabs(b) / 2;
                int odd = fmod(q, 2.0) != 0;
                if (rem > thresh || (rem == thresh && odd)) { if (b < 0) down = 1; else up = 1; }
                else if (rem < -thresh || (rem == -thresh && odd)) { if (b < 0) up = 1; else down = 1; }
            }
            if (up) { q += 1; rem -= b; }
            if (down) { q -= 1; rem += b; }
        }
        out[1] = lisp_make_double(rem);
        out[0] = want_q ? fix_from_double(q) : NIL;
        return;
    }
    /* rationals: x/y = (an*bd)/(ad*bn) */
    intptr_t an, ad, bn, bd;
    rat_parts(x, &an, &ad);
    rat_parts(y, &bn, &bd);
    i128 num = (i128)an * bd, den = (i128)ad * bn;
    if (den < 0) { num = -num; den = -den; }
    i128 tq = num / den, tr = num % den;    /* x/y = tq + tr/den */
    if (tr != 0) {
        if (mode == RM_FLOOR && tr < 0) tq--;
        else if (mode == RM_CEIL && tr > 0) tq++;
        else if (mode == RM_ROUND) {
            i128 twice = 2 * (tr < 0 ? -tr : tr);
            if (twice > den || (twice == den && (tq & 1))) tq += tr < 0 ? -1 : 1;
        }
    }
    q = make_int128(tq);
    out[0] = q;
    /* remainder x - q*y = (an*bd - q*bn*ad) / (ad*bd), bounded by |y| */
    out[1] = make_ratio128((i128)an * bd - tq * bn * ad, (i128)ad * bd);
}

static void divide(const char *fn, RoundMode mode, V x, V y, V out[2])
{
    divide_q(fn, mode, x, y, out, 1);
}

static V divide_builtin(const char *fn, RoundMode mode, int argc, V *argv)
{
    V out[2] = { NIL, NIL };
    GC_PROTECT2(out[0], out[1]);
    divide(fn, mode, argv[0], argc > 1 ? argv[1] : MAKE_FIXNUM(1), out);
    V r = lisp_values(2, out);
    GC_UNPROTECT(2);
    return r;
}

#define DIVIDE_FN(LN, CN, MODE, DOC) \
    DEFUN_MV(LN, CN, 1, 2, "(number &optional (divisor 1))", DOC) \
    { return divide_builtin(self->name, MODE, argc, argv); }

DIVIDE_FN("FLOOR", floor, RM_FLOOR,
          "Return the greatest integer not above NUMBER/DIVISOR, and the remainder.")
DIVIDE_FN("CEILING", ceiling, RM_CEIL,
          "Return the least integer not below NUMBER/DIVISOR, and the remainder.")
DIVIDE_FN("TRUNCATE", truncate, RM_TRUNC,
          "Return NUMBER/DIVISOR rounded toward zero, and the remainder.")
DIVIDE_FN("ROUND", round, RM_ROUND,
          "Return NUMBER/DIVISOR rounded to the nearest integer (halves to even), and the "
          "remainder.")

/* The remainder of NUMBER by DIVISOR once the quotient is rounded by mode (MOD, REM). */
static V remainder_of(const char *fn, RoundMode mode, V number, V divisor)
{
    /* the remainder by -1 is 0 even where the quotient (of the most negative fixnum)
     * would overflow */
    if (IS_FIXNUM(number) && divisor == MAKE_FIXNUM(-1)) return MAKE_FIXNUM(0);
    V out[2] = { NIL, NIL };
    GC_PROTECT2(out[0], out[1]);
    divide_q(fn, mode, number, divisor, out, 0);
    GC_UNPROTECT(2);
    return out[1];
}

DEFUN("MOD", mod, 2, 2, "(number divisor)",
      "Return the remainder of (floor NUMBER DIVISOR): it has the sign of DIVISOR.")
{ return remainder_of(self->name, RM_FLOOR, argv[0], argv[1]); }

DEFUN("REM", rem, 2, 2, "(number divisor)",
      "Return the remainder of (truncate NUMBER DIVISOR): it has the sign of NUMBER.")
{ return remainder_of(self->name, RM_TRUNC, argv[0], argv[1]); }

/* ---------------------------------------------------------------------------------------
 * Arithmetic builtins
 * ------------------------------------------------------------------------------------- */

/* argv[0] combined with argv[1], the result with argv[2], and so on, by step. */
static V fold_left(int argc, V *argv, V (*step)(V, V))
{
    V acc = argv[0];
    GC_PROTECT(acc);
    for (int i = 1; i < argc; i++) acc = step(acc, argv[i]);
    GC_UNPROTECT(1);
    return acc;
}

/* + and *: step on two arguments (the common case, inline), none for no argument, else the
 * first argument checked and the others folded in by step. */
static inline V sum_or_product(const char *fn, int argc, V *argv, V (*step)(V, V), V none)
{
    if (argc == 2) return step(argv[0], argv[1]);
    if (argc == 0) return none;
    check_number(fn, argv[0]);
    return fold_left(argc, argv, step);
}

DEFUN("+", plus, 0, -1, "(&rest numbers)", "Return the sum of NUMBERS (0 for none).")
{ return sum_or_product(self->name, argc, argv, num_add_fast, MAKE_FIXNUM(0)); }

DEFUN("-", minus, 1, -1, "(number &rest more-numbers)",
      "Return NUMBER minus the sum of MORE-NUMBERS, or the negation of NUMBER alone.")
{
    if (argc == 2) return num_sub_fast(argv[0], argv[1]);
    if (argc == 1) return num_negate(argv[0]);
    return fold_left(argc, argv, num_sub_fast);
}

DEFUN("*", times, 0, -1, "(&rest numbers)", "Return the product of NUMBERS (1 for none).")
{ return sum_or_product(self->name, argc, argv, num_mul_fast, MAKE_FIXNUM(1)); }

DEFUN("/", divide, 1, -1, "(number &rest more-numbers)",
      "Return NUMBER divided by each of MORE-NUMBERS, or the reciprocal of NUMBER alone. "
      "Integers divide exactly to ratios: (/ 1 3) is 1/3.")
{
    if (argc == 1) return num_div(MAKE_FIXNUM(1), argv[0]);
    return fold_left(argc, argv, num_div);
}

V num_one_plus(V a)
{
    check_number("1+", a);
    return num_add_fast(a, MAKE_FIXNUM(1));
}

V num_one_minus(V a)
{
    check_number("1-", a);
    return num_sub_fast(a, MAKE_FIXNUM(1));
}

DEFUN("1+", one_plus, 1, 1, "(number)", "Return NUMBER plus one.")
{ return num_inc_fast(argv[0]); }

DEFUN("1-", one_minus, 1, 1, "(number)", "Return NUMBER minus one.")
{ return num_dec_fast(argv[0]); }

DEFUN("ABS", abs, 1, 1, "(number)", "Return the absolute value of NUMBER.")
{
    V a = argv[0];
    check_number(self->name, a);
    if (IS_DOUBLE(a)) return signbit(DBL(a)) ? lisp_make_double(fabs(DBL(a))) : a;
    return sign_of(a) < 0 ? num_negate(a) : a;
}

static void check_reals(const char *fn, int argc, V *argv)
{
    for (int i = 0; i < argc; i++)
        if (!IS_NUMBER(argv[i])) lisp_type_error(fn, "NUMBER", argv[i], "REAL");
}

DEFUN("MAX", max, 1, -1, "(number &rest more-numbers)",
      "Return the greatest of the arguments (the first of equal ones).")
{
    check_reals(self->name, argc, argv);
    V best = argv[0];
    for (int i = 1; i < argc; i++) if (num_cmp(argv[i], best) > 0) best = argv[i];
    return best;
}

DEFUN("MIN", min, 1, -1, "(number &rest more-numbers)",
      "Return the least of the arguments (the first of equal ones).")
{
    check_reals(self->name, argc, argv);
    V best = argv[0];
    for (int i = 1; i < argc; i++) if (num_cmp(argv[i], best) < 0) best = argv[i];
    return best;
}

/* ---------------------------------------------------------------------------------------
 * Comparison
 * ------------------------------------------------------------------------------------- */

DEFUN("=", num_eq, 1, -1, "(number &rest more-numbers)", "True if all the arguments are numerically equal.")
{
    if (argc == 2 && IS_FIXNUM(argv[0]) && IS_FIXNUM(argv[1])) return BOOL(argv[0] == argv[1]);
    for (int i = 0; i < argc; i++) check_number(self->name, argv[i]);
    for (int i = 1; i < argc; i++) if (num_cmp(argv[0], argv[i]) != 0) return NIL;
    return T;
}

DEFUN("/=", num_ne, 1, -1, "(number &rest more-numbers)", "True if no two arguments are numerically equal.")
{
    for (int i = 0; i < argc; i++) check_number(self->name, argv[i]);
    for (int i = 0; i < argc; i++)
        for (int j = i + 1; j < argc; j++)
            if (num_cmp(argv[i], argv[j]) == 0) return NIL;
    return T;
}

#define DEFCMP(lname, cname, test, doc) \
    DEFUN(lname, cname, 1, -1, "(number &rest more-numbers)", doc) \
    { \
        if (argc == 2 && IS_FIXNUM(argv[0]) && IS_FIXNUM(argv[1])) { \
            int c = ((intptr_t)argv[0] > (intptr_t)argv[1]) - ((intptr_t)argv[0] < (intptr_t)argv[1]); \
            return BOOL(test); \
        } \
        check_reals(lname, argc, argv); \
        for (int i = 1; i < argc; i++) { int c = num_cmp(argv[i - 1], argv[i]); if (!(test)) return NIL; } \
        return T; \
    }
DEFCMP("<", num_lt, c < 0, "True if the arguments are in strictly increasing order.")
DEFCMP(">", num_gt, c > 0, "True if the arguments are in strictly decreasing order.")
DEFCMP("<=", num_le, c <= 0, "True if the arguments are in non-decreasing order.")
DEFCMP(">=", num_ge, c >= 0, "True if the arguments are in non-increasing order.")

/* ---------------------------------------------------------------------------------------
 * Predicates
 * ------------------------------------------------------------------------------------- */

DEFUN("ZEROP", zerop, 1, 1, "(number)", "True if NUMBER is zero.")
{ check_number(self->name, argv[0]); return BOOL(num_zerop(argv[0])); }

DEFUN("PLUSP", plusp, 1, 1, "(real)", "True if REAL is greater than zero.")
{
    if (!IS_NUMBER(argv[0])) lisp_type_error(self->name, "REAL", argv[0], "REAL");
    return BOOL(sign_of(argv[0]) > 0);
}

DEFUN("MINUSP", minusp, 1, 1, "(real)", "True if REAL is less than zero (-0.0 is not).")
{
    if (!IS_NUMBER(argv[0])) lisp_type_error(self->name, "REAL", argv[0], "REAL");
    return BOOL(sign_of(argv[0]) < 0);
}

DEFUN("EVENP", evenp, 1, 1, "(integer)", "True if INTEGER is even.")
{ return BOOL((check_integer(self->name, argv[0]) & 1) == 0); }

DEFUN("ODDP", oddp, 1, 1, "(integer)", "True if INTEGER is odd.")
{ return BOOL((check_integer(self->name, argv[0]) & 1) != 0); }

DEFUN("NUMBERP", numberp, 1, 1, "(object)", "True if OBJECT is a number.")
{ return BOOL(IS_NUMBER(argv[0])); }

DEFUN("INTEGERP", integerp, 1, 1, "(object)", "True if OBJECT is an integer.")
{ return BOOL(IS_FIXNUM(argv[0])); }

DEFUN("RATIONALP", rationalp, 1, 1, "(object)", "True if OBJECT is an integer or a ratio.")
{ return BOOL(IS_RATIONAL(argv[0])); }

DEFUN("FLOATP", floatp, 1, 1, "(object)", "True if OBJECT is a float (always a double here).")
{ return BOOL(IS_DOUBLE(argv[0])); }

DEFUN("REALP", realp, 1, 1, "(object)", "True if OBJECT is a real number (every number here).")
{ return BOOL(IS_NUMBER(argv[0])); }

/* ---------------------------------------------------------------------------------------
 * Integers and rationals
 * ------------------------------------------------------------------------------------- */

DEFUN("GCD", gcd, 0, -1, "(&rest integers)", "Return the greatest common divisor of INTEGERS (0 for none).")
{
    i128 g = 0;
    for (int i = 0; i < argc; i++) g = gcd128(g, check_integer(self->name, argv[i]));
    return make_int128(g);
}

DEFUN("LCM", lcm, 0, -1, "(&rest integers)", "Return the least common multiple of INTEGERS (1 for none).")
{
    i128 l = 1;
    for (int i = 0; i < argc; i++) {
        i128 n = check_integer(self->name, argv[i]);
        if (n < 0) n = -n;
        if (n == 0 || l == 0) { l = 0; continue; }
        l = l / gcd128(l, n) * n;
        if (l > FIXNUM_MAX) overflow();
    }
    return make_int128(l);
}

DEFUN("ISQRT", isqrt, 1, 1, "(natural)", "Return the greatest integer whose square is not above NATURAL.")
{
    intptr_t n = check_integer(self->name, argv[0]);
    if (n < 0) lisp_type_error(self->name, "NATURAL", argv[0], "(INTEGER 0)");
    i128 r = (i128)sqrt((double)n);
    while (r * r > n) r--;
    while ((r + 1) * (r + 1) <= n) r++;
    return MAKE_FIXNUM((intptr_t)r);
}

DEFUN("NUMERATOR", numerator, 1, 1, "(rational)", "Return the numerator of RATIONAL in lowest terms.")
{
    check_rational(self->name, argv[0]);
    return IS_FIXNUM(argv[0]) ? argv[0] : MAKE_FIXNUM(RATIO(argv[0])->num);
}

DEFUN("DENOMINATOR", denominator, 1, 1, "(rational)", "Return the positive denominator of RATIONAL in lowest terms.")
{
    check_rational(self->name, argv[0]);
    return IS_FIXNUM(argv[0]) ? MAKE_FIXNUM(1) : MAKE_FIXNUM(RATIO(argv[0])->den);
}

DEFUN("SIGNUM", signum, 1, 1, "(number)", "Return -1, 0 or 1 (of NUMBER's type) by NUMBER's sign.")
{
    V a = argv[0];
    check_number(self->name, a);
    if (IS_DOUBLE(a)) return DBL(a) == 0.0 ? a : lisp_make_double(DBL(a) > 0 ? 1.0 : -1.0);
    return MAKE_FIXNUM(sign_of(a));
}

DEFUN("FLOAT", float, 1, 2, "(number &optional prototype)",
      "Return NUMBER as a float. Every float is a double, so PROTOTYPE only has to be a float.")
{
    check_number(self->name, argv[0]);
    if (argc > 1 && !IS_DOUBLE(argv[1])) lisp_type_error(self->name, "PROTOTYPE", argv[1], "FLOAT");
    return IS_DOUBLE(argv[0]) ? argv[0] : lisp_make_double(num_to_double(argv[0]));
}

/* ---------------------------------------------------------------------------------------
 * Irrational functions. Results CL would make complex are errors: complexes are not in the
 * subset.
 * ------------------------------------------------------------------------------------- */

_Noreturn static void complex_result(const char *fn, V arg)
{
    StrBuf b;
    sb_init(&b);
    lisp_print_to(&b, arg, 1);
    char text[64];
    snprintf(text, sizeof text, "%s", b.data ? b.data : "");
    sb_free(&b);
    lisp_error("ARITHMETIC-ERROR", "%s: the result for %s would be a complex number, "
               "which is not supported", fn, text);
}

static double real_arg(const char *fn, V v)
{
    if (!IS_NUMBER(v)) lisp_type_error(fn, "NUMBER", v, "REAL");
    return num_to_double(v);
}

DEFUN("SQRT", sqrt, 1, 1, "(number)", "Return the square root of NUMBER as a float; NUMBER must not be negative.")
{
    double x = real_arg(self->name, argv[0]);
    if (x < 0) complex_result(self->name, argv[0]);
    return lisp_make_double(sqrt(x));
}

DEFUN("EXP", exp, 1, 1, "(number)", "Return e raised to the power NUMBER.")
{ return lisp_make_double(exp(real_arg(self->name, argv[0]))); }

static double log_of(V v)
{
    double x = real_arg("LOG", v);
    if (x == 0.0) div_by_zero("LOG");
    if (x < 0) complex_result("LOG", v);
    return log(x);
}

/* log2 of a positive rational, as SBCL takes it for (log integer integer) */
static double log2_of(V v)
{
    if (IS_FIXNUM(v)) return log2((double)FIXNUM_VAL(v));
    return log2(num_to_double(v));
}

DEFUN("LOG", log, 1, 2, "(number &optional base)",
      "Return the logarithm of NUMBER in BASE (natural logarithm when BASE is omitted).")
{
    if (argc == 1) return lisp_make_double(log_of(argv[0]));
    V n = argv[0], b = argv[1];
    double bx = real_arg(self->name, b);
    real_arg(self->name, n);
    if (bx == 0.0) return lisp_make_double(0.0);
    if (IS_FIXNUM(n) && IS_FIXNUM(b) && FIXNUM_VAL(n) > 0 && FIXNUM_VAL(b) > 0)
    {
        if (FIXNUM_VAL(b) == 1) div_by_zero(self->name);
        return lisp_make_double(log2_of(n) / log2_of(b));
    }
    double ln = log_of(n), lb = log_of(b);
    if (lb == 0.0) div_by_zero(self->name);
    return lisp_make_double(ln / lb);
}

/* A builtin that is a libm function of one real: (LN x) is CN(x), a double. */
#define REAL_FN(LN, CN, ARGS, DOC) \
    DEFUN(LN, CN, 1, 1, ARGS, DOC) { return lisp_make_double(CN(real_arg(self->name, argv[0]))); }

REAL_FN("SIN", sin, "(radians)", "Return the sine of RADIANS.")
REAL_FN("COS", cos, "(radians)", "Return the cosine of RADIANS.")
REAL_FN("TAN", tan, "(radians)", "Return the tangent of RADIANS.")
REAL_FN("SINH", sinh, "(number)", "Return the hyperbolic sine of NUMBER.")
REAL_FN("COSH", cosh, "(number)", "Return the hyperbolic cosine of NUMBER.")
REAL_FN("TANH", tanh, "(number)", "Return the hyperbolic tangent of NUMBER.")
REAL_FN("ASINH", asinh, "(number)", "Return the inverse hyperbolic sine of NUMBER.")

DEFUN("ACOSH", acosh, 1, 1, "(number)", "Return the inverse hyperbolic cosine of NUMBER, at least 1.")
{
    double x = real_arg(self->name, argv[0]);
    if (x < 1.0) complex_result(self->name, argv[0]);
    return lisp_make_double(acosh(x));
}

DEFUN("ATANH", atanh, 1, 1, "(number)", "Return the inverse hyperbolic tangent of NUMBER, in (-1, 1).")
{
    double x = real_arg(self->name, argv[0]);
    if (x < -1.0 || x > 1.0) complex_result(self->name, argv[0]);
    if (x == 1.0 || x == -1.0) div_by_zero(self->name);
    return lisp_make_double(atanh(x));
}

/* ---- integers as bits (two's complement, as CL sees them) ---- */

static intptr_t int_arg(const char *fn, const char *arg, V v)
{
    if (!IS_FIXNUM(v)) lisp_type_error(fn, arg, v, "INTEGER");
    return FIXNUM_VAL(v);
}

static V bit_op(const char *fn, int argc, V *argv, int op, intptr_t identity)
{
    intptr_t r = identity;
    for (int i = 0; i < argc; i++) {
        intptr_t x = int_arg(fn, "INTEGER", argv[i]);
        r = op == 0 ? (r & x) : op == 1 ? (r | x) : (r ^ x);
    }
    return MAKE_FIXNUM(r);   /* fixnums in, a fixnum out */
}

DEFUN("LOGAND", logand, 0, -1, "(&rest integers)", "Return the bitwise and of INTEGERS (-1 for none).")
{ return bit_op(self->name, argc, argv, 0, -1); }
DEFUN("LOGIOR", logior, 0, -1, "(&rest integers)", "Return the bitwise inclusive or of INTEGERS (0 for none).")
{ return bit_op(self->name, argc, argv, 1, 0); }
DEFUN("LOGXOR", logxor, 0, -1, "(&rest integers)", "Return the bitwise exclusive or of INTEGERS (0 for none).")
{ return bit_op(self->name, argc, argv, 2, 0); }
DEFUN("LOGNOT", lognot, 1, 1, "(integer)", "Return the bitwise complement of INTEGER.")
{ return MAKE_FIXNUM(~int_arg(self->name, "INTEGER", argv[0])); }

DEFUN("ASH", ash, 2, 2, "(integer count)",
      "Return INTEGER shifted left by COUNT bits (right when COUNT is negative, rounding down).")
{
    intptr_t x = int_arg(self->name, "INTEGER", argv[0]), n = int_arg(self->name, "COUNT", argv[1]);
    if (n <= 0) return MAKE_FIXNUM(n <= -64 ? (x < 0 ? -1 : 0) : x >> -n);
    if (x == 0) return MAKE_FIXNUM(0);
    if (n >= 63) lisp_error("ARITHMETIC-ERROR", "%s: integer overflow", self->name);
    return make_int128((i128)x * ((i128)1 << n));
}

DEFUN("INTEGER-LENGTH", integer_length, 1, 1, "(integer)",
      "Return the number of bits INTEGER needs in two's complement, without the sign bit.")
{
    intptr_t x = int_arg(self->name, "INTEGER", argv[0]);
    uint64_t u = (uint64_t)(x < 0 ? ~x : x);
    return MAKE_FIXNUM(u ? 64 - __builtin_clzll(u) : 0);
}

DEFUN("LOGCOUNT", logcount, 1, 1, "(integer)",
      "Return the number of one bits of a non-negative INTEGER (zero bits of a negative one).")
{
    intptr_t x = int_arg(self->name, "INTEGER", argv[0]);
    return MAKE_FIXNUM(__builtin_popcountll((uint64_t)(x < 0 ? ~x : x)));
}

DEFUN("LOGBITP", logbitp, 2, 2, "(index integer)", "True if bit INDEX of INTEGER is one.")
{
    intptr_t i = int_arg(self->name, "INDEX", argv[0]), x = int_arg(self->name, "INTEGER", argv[1]);
    if (i < 0) lisp_type_error(self->name, "INDEX", argv[0], "(INTEGER 0)");
    return BOOL(i >= 63 ? x < 0 : ((x >> i) & 1));
}

DEFUN("ASIN", asin, 1, 1, "(number)", "Return the arc sine of NUMBER, in [-pi/2, pi/2]; NUMBER in [-1, 1].")
{
    double x = real_arg(self->name, argv[0]);
    if (x < -1.0 || x > 1.0) complex_result(self->name, argv[0]);
    return lisp_make_double(asin(x));
}

DEFUN("ACOS", acos, 1, 1, "(number)", "Return the arc cosine of NUMBER, in [0, pi]; NUMBER in [-1, 1].")
{
    double x = real_arg(self->name, argv[0]);
    if (x < -1.0 || x > 1.0) complex_result(self->name, argv[0]);
    return lisp_make_double(acos(x));
}

DEFUN("ATAN", atan, 1, 2, "(y &optional (x 1))",
      "Return the arc tangent of Y, or with X the angle of the point (X, Y), in (-pi, pi].")
{
    double y = real_arg(self->name, argv[0]);
    if (argc == 1) return lisp_make_double(atan(y));
    return lisp_make_double(atan2(y, real_arg(self->name, argv[1])));
}

/* base^power for a rational base and an integer power, exactly. Unless |base| is 0 or 1, the
 * numerator or the denominator at least doubles with each factor, so more than 62 factors
 * always overflow and the plain product loop stays short. */
static V expt_exact(V base, intptr_t power)
{
    intptr_t bn, bd;
    rat_parts(base, &bn, &bd);
    if (power == 0) return MAKE_FIXNUM(1);
    if (power < 0) {
        if (bn == 0) div_by_zero("EXPT");
        intptr_t t = bn; bn = bd; bd = t;
        if (bd < 0) { bn = -bn; bd = -bd; }
        power = -power;
    }
    if (bd == 1 && (bn == 0 || bn == 1)) return MAKE_FIXNUM(bn);
    if (bd == 1 && bn == -1) return MAKE_FIXNUM(power & 1 ? -1 : 1);
    if (power > 62) overflow();
    i128 rn = 1, rd = 1;
    for (intptr_t i = 0; i < power; i++) {
        rn *= bn;
        rd *= bd;
        if (rn > FIXNUM_MAX || rn < FIXNUM_MIN || rd > FIXNUM_MAX) overflow();
    }
    return make_ratio128(rn, rd);
}

DEFUN("EXPT", expt, 2, 2, "(base power)",
      "Return BASE raised to POWER: exact for a rational BASE and an integer POWER, "
      "a float otherwise.")
{
    V b = argv[0], p = argv[1];
    check_number(self->name, b);
    check_number(self->name, p);
    if (IS_FIXNUM(p)) {
        if (IS_RATIONAL(b)) return expt_exact(b, FIXNUM_VAL(p));
        if (FIXNUM_VAL(p) == 0) return lisp_make_double(1.0);
    }
    double x = num_to_double(b), y = num_to_double(p);
    /* a zero base to a float zero power is undefined in CL; SBCL signals a domain error */
    if (y == 0.0 && x == 0.0)
        lisp_error("ARITHMETIC-ERROR", "%s: 0 to the power 0.0 is undefined (give an integer power for 1)", self->name);
    if (y == 0.0) return lisp_make_double(1.0);
    if (x == 0.0) {
        if (y < 0) div_by_zero(self->name);
        return lisp_make_double(0.0);
    }
    if (x < 0 && y != floor(y)) complex_result(self->name, b);
    return lisp_make_double(pow(x, y));
}

/* ---------------------------------------------------------------------------------------
 * parse-integer
 * ------------------------------------------------------------------------------------- */

static int is_space(int c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

static intptr_t bound_arg(const char *name, V v, intptr_t dflt, intptr_t len)
{
    if (v == UNBOUND || NILP(v)) return dflt;
    if (!IS_FIXNUM(v) || FIXNUM_VAL(v) < 0 || FIXNUM_VAL(v) > len)
        lisp_type_error("PARSE-INTEGER", name, v, "(INTEGER 0 length)");
    return FIXNUM_VAL(v);
}

DEFUN_MV("PARSE-INTEGER", parse_integer, 1, -1,
         "(string &key (start 0) end (radix 10) junk-allowed)",
         "Parse an integer in RADIX from STRING between START and END, surrounding whitespace "
         "allowed. Return it and the index where parsing stopped. With JUNK-ALLOWED, stop at "
         "the first non-digit (and return NIL when there is no digit) instead of signalling "
         "a parse-error.")
{
    V kv[4];
    if (!IS_STRING(argv[0])) lisp_type_error(self->name, "STRING", argv[0], "STRING");
    lisp_keys(self, argc, argv, 1, kv);
    const char *s = STR(argv[0])->data;
    intptr_t len = (intptr_t)STR(argv[0])->len;
    intptr_t end = bound_arg("END", kv[1], len, len);
    intptr_t start = bound_arg("START", kv[0], 0, end);
    intptr_t radix = 10;
    if (kv[2] != UNBOUND) {
        if (!IS_FIXNUM(kv[2]) || FIXNUM_VAL(kv[2]) < 2 || FIXNUM_VAL(kv[2]) > 36)
            lisp_type_error(self->name, "RADIX", kv[2], "(INTEGER 2 36)");
        radix = FIXNUM_VAL(kv[2]);
    }
    int junk = kv[3] != UNBOUND && !NILP(kv[3]);
    intptr_t i = start;
    while (i < end && is_space((unsigned char)s[i])) i++;
    int neg = 0;
    if (i < end && (s[i] == '+' || s[i] == '-')) { neg = s[i] == '-'; i++; }
    i128 n = 0;
    int digits = 0, overflowed = 0;
    for (; i < end; i++) {
        int c = (unsigned char)s[i], d;
        if (c >= '0' && c <= '9') d = c - '0';
        else if (c >= 'a' && c <= 'z') d = c - 'a' + 10;
        else if (c >= 'A' && c <= 'Z') d = c - 'A' + 10;
        else break;
        if (d >= radix) break;
        n = n * radix + d;
        if (n > (i128)FIXNUM_MAX + 1) { overflowed = 1; n = (i128)FIXNUM_MAX + 1; }
        digits++;
    }
    if (!junk) {
        intptr_t j = i;
        while (j < end && is_space((unsigned char)s[j])) j++;
        if (digits == 0 || j < end)
            lisp_error("PARSE-ERROR", "%s: junk in string \"%.*s\"", self->name,
                       (int)(end - start > 80 ? 80 : end - start), s + start);
        i = j;
    }
    V vals[2];
    vals[1] = MAKE_FIXNUM(i);
    if (digits == 0) vals[0] = NIL;
    else {
        if (overflowed) overflow();
        vals[0] = make_int128(neg ? -n : n);
    }
    return lisp_values(2, vals);
}

/* ---------------------------------------------------------------------------------------
 * Registration
 * ------------------------------------------------------------------------------------- */

void init_numbers(void)
{
    REGISTER(plus); REGISTER(minus); REGISTER(times); REGISTER(divide);
    REGISTER(one_plus); REGISTER(one_minus); REGISTER(abs); REGISTER(max); REGISTER(min);
    REGISTER(floor); REGISTER(ceiling); REGISTER(truncate); REGISTER(round);
    REGISTER(mod); REGISTER(rem);
    REGISTER(num_eq); REGISTER(num_ne); REGISTER(num_lt); REGISTER(num_gt);
    REGISTER(num_le); REGISTER(num_ge);
    REGISTER(zerop); REGISTER(plusp); REGISTER(minusp); REGISTER(evenp); REGISTER(oddp);
    REGISTER(numberp); REGISTER(integerp); REGISTER(rationalp); REGISTER(floatp); REGISTER(realp);
    REGISTER(gcd); REGISTER(lcm); REGISTER(isqrt); REGISTER(numerator); REGISTER(denominator);
    REGISTER(signum); REGISTER(float);
    REGISTER(sqrt); REGISTER(exp); REGISTER(log); REGISTER(sin); REGISTER(cos); REGISTER(tan);
    REGISTER(asin); REGISTER(acos); REGISTER(atan); REGISTER(expt);
    REGISTER(sinh); REGISTER(cosh); REGISTER(tanh); REGISTER(asinh); REGISTER(acosh); REGISTER(atanh);
    REGISTER(logand); REGISTER(logior); REGISTER(logxor); REGISTER(lognot); REGISTER(ash);
    REGISTER(integer_length); REGISTER(logcount); REGISTER(logbitp);
    REGISTER(parse_integer);

    V pi = lisp_intern("PI");
    SYM(pi)->value = lisp_make_double(3.141592653589793);
    SYM(pi)->h.flags |= SYM_SPECIAL | SYM_CONSTANT;
}
