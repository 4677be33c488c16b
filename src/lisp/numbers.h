/* numbers.h — the numeric tower: fixnums, ratios of fixnums and doubles. Generic arithmetic
 * and comparison for the evaluator and the library, with inline fixnum fast paths (the hot
 * path of every benchmark); every integer result is checked for overflow. */
#ifndef DESSIN_NUMBERS_H
#define DESSIN_NUMBERS_H

#include "lisp/lisp.h"

#define IS_NUMBER(v) (IS_FIXNUM(v) || IS_DOUBLE(v) || IS_RATIO(v))
#define IS_RATIONAL(v) (IS_FIXNUM(v) || IS_RATIO(v))
#define RATIO(v) ((Ratio *)(v))

/* Generic operations on numbers. The operands must be numbers (reals); a non-number signals
 * a type-error naming the Lisp function (+, -, *, /, <). */
V num_add(V a, V b);
V num_sub(V a, V b);
V num_mul(V a, V b);
V num_div(V a, V b);
V num_negate(V a);
int num_cmp(V a, V b);          /* -1, 0, 1 by exact value: (< 1/3 0.3333333333333333) */
int num_zerop(V a);
int num_eql(V a, V b);          /* eql on numbers: same type and value, 0.0 and -0.0 differ */
int num_equal(V a, V b);        /* = on numbers: (= 1 1.0) is true; 0 if either is not a number */
double num_to_double(V v);      /* v a real */

/* Fast paths: fixnum operands are added on their tagged form; (2x+1) + 2y = 2(x+y)+1 and the
 * machine overflow of that sum is exactly the overflow of the 63-bit result. */
static inline V num_add_fast(V a, V b)
{
    intptr_t r;
    if (IS_FIXNUM(a) && IS_FIXNUM(b) && !__builtin_add_overflow((intptr_t)a, (intptr_t)b - 1, &r))
        return (V)r;
    return num_add(a, b);
}

static inline V num_sub_fast(V a, V b)
{
    intptr_t r;
    if (IS_FIXNUM(a) && IS_FIXNUM(b) && !__builtin_sub_overflow((intptr_t)a, (intptr_t)b - 1, &r))
        return (V)r;
    return num_sub(a, b);
}

static inline V num_mul_fast(V a, V b)
{
    intptr_t r;
    if (IS_FIXNUM(a) && IS_FIXNUM(b)
        && !__builtin_mul_overflow(FIXNUM_VAL(a), (intptr_t)b - 1, &r))
        return (V)r | 1;
    return num_mul(a, b);
}

/* 1+ and 1-: the fast paths of + and -, with errors that name the function called. */
V num_one_plus(V a);
V num_one_minus(V a);

static inline V num_inc_fast(V a)
{
    if (IS_FIXNUM(a) && a != MAKE_FIXNUM(FIXNUM_MAX)) return a + 2;
    return num_one_plus(a);
}

static inline V num_dec_fast(V a)
{
    if (IS_FIXNUM(a) && a != MAKE_FIXNUM(FIXNUM_MIN)) return a - 2;
    return num_one_minus(a);
}

/* Tagged fixnums order like their values. */
static inline int num_lt_fast(V a, V b)
{
    if (IS_FIXNUM(a) && IS_FIXNUM(b)) return (intptr_t)a < (intptr_t)b;
    return num_cmp(a, b) < 0;
}

static inline int num_eq_fast(V a, V b)
{
    if (IS_FIXNUM(a) && IS_FIXNUM(b)) return a == b;
    return num_cmp(a, b) == 0;
}

/* Text of numbers, shared by the printer: fixnum, ratio or double (SBCL's form). */
void num_print(StrBuf *out, V v);

void init_numbers(void);

#endif
