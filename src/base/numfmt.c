/* numfmt — shortest round-trip digits by searching the precision at which the correctly
 * rounded decimal (printf's %.*e) reads back to x; round-tripping is monotone in the
 * precision, so a search over 1..17 digits (16 and 15 tried first, as most computed
 * values need that many) finds the shortest. Exact ties round up
 * and subnormals keep 53 bits of precision, as SBCL's free-format printer does. */
#include "base/numfmt.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The next p-digit decimal above the one in buf ("d.ddde+XX", as %e writes it). */
static void next_decimal(char *buf)
{
    char *e = strchr(buf, 'e');
    int exp10 = atoi(e + 1);
    char *q = e - 1;
    while (q >= buf && (*q == '9' || *q == '.')) { if (*q == '9') *q = '0'; q--; }
    if (q >= buf) (*q)++;
    else { buf[0] = '1'; exp10++; }   /* 9.99e5 -> 1.00e6: the digits are already zeros */
    sprintf(e, "e%+03d", exp10);
}

/* At a power of two the gap to the double below is half the gap above, so the nearest
 * p-digit decimal may miss on the narrow side while the next one up still reads back:
 * the free-format algorithm (and SBCL) takes that one. */
static int accepts(double x, int p, char *buf, int (*ok)(double, const char *))
{
    snprintf(buf, NUMFMT_BUFSIZE, "%.*e", p - 1, x);
    if (ok(x, buf)) return 1;
    int e;
    if (frexp(x, &e) != 0.5 || strtold(buf, NULL) >= (long double)x) return 0;
    next_decimal(buf);
    return ok(x, buf);
}

static int reads_back(double x, const char *text)
{
    return strtod(text, NULL) == x;
}

/* For a subnormal x, SBCL (and the free-format algorithm it uses) treats x as if it kept a
 * full 53-bit significand: the digits must identify x within half of 2^(e-53), not within
 * the much wider gap between subnormals. long double holds those bounds exactly. */
static int within_full_precision(double x, const char *text)
{
    int e;
    double f = frexp(x, &e);
    long double half = ldexpl(1.0L, e - 54);
    long double d = strtold(text, NULL);
    if (d < (long double)x && f == 0.5) half /= 2;   /* a power of two: the gap below is half */
    return fabsl(d - (long double)x) <= half;
}

/* Has the exact decimal expansion of x (> 0) exactly p+1 significant digits, the last a 5?
 * Then x is halfway between two p-digit decimals: printf rounded it to even, while the
 * free-format algorithm rounds up. Below 16 digits both neighbours are far more than an ulp
 * from x, so no tie can be the shortest round trip. */
static int is_tie(double x, int p)
{
    if (p < 16) return 0;
    int e;
    double f = frexp(x, &e);
    unsigned long long m = (unsigned long long)ldexp(f, 53);
    int q = e - 53;
    while ((m & 1) == 0) { m >>= 1; q++; }
    unsigned __int128 d;                    /* x = d (q >= 0) or d * 10^q (q < 0) */
    if (q < 0) {
        if (q < -30) return 0;              /* m * 5^-q has more than 21 digits */
        d = m;
        for (int i = 0; i < -q; i++) d *= 5;
    } else {
        if (q > 10) {                       /* beyond 2^64: print all the digits */
            char buf[400];
            snprintf(buf, sizeof buf, "%.0f", x);
            size_t n = strlen(buf);
            while (n > 1 && buf[n - 1] == '0') n--;
            return (int)n == p + 1 && buf[n - 1] == '5';
        }
        d = (unsigned __int128)m << q;
        while (d % 10 == 0) d /= 10;
    }
    if (d % 10 != 5) return 0;
    int digits = 0;
    for (unsigned __int128 t = d; t; t /= 10) digits++;
    return digits == p + 1;
}

int numfmt_digits(double x, char digits[20], int *exp10)
{
    char buf[NUMFMT_BUFSIZE];
    int lo = 1, hi = 17;
    if (x < 0) x = -x;
    int (*ok)(double, const char *) =
        x < DBL_MIN && LDBL_MANT_DIG >= 64 ? within_full_precision : reads_back;
    /* computed coordinates mostly need 16 or 17 digits: try those first */
    if (!accepts(x, 16, buf, ok)) lo = 17;
    else if (!accepts(x, 15, buf, ok)) lo = hi = 16;
    else hi = 15;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (accepts(x, mid, buf, ok)) hi = mid;
        else lo = mid + 1;
    }
    accepts(x, lo, buf, ok);
    /* buf is "d.ddde+XX" or "de+XX" */
    int n = 0;
    const char *s = buf;
    for (; *s && *s != 'e'; s++)
        if (*s >= '0' && *s <= '9') digits[n++] = *s;
    *exp10 = atoi(s + 1) + 1;
    if (ok == reads_back && is_tie(x, lo)) {
        /* take the upper neighbour: truncate the exact digits and add one in the last place */
        char exact[NUMFMT_BUFSIZE + 24];
        snprintf(exact, sizeof exact, "%.*e", lo + 20, x);
        n = 0;
        for (const char *q = exact; n < lo && *q != 'e'; q++)
            if (*q >= '0' && *q <= '9') digits[n++] = *q;
        *exp10 = atoi(strchr(exact, 'e') + 1) + 1;
        int i = n - 1;
        while (i >= 0 && digits[i] == '9') digits[i--] = '0';
        if (i >= 0) digits[i]++;
        else { memmove(digits + 1, digits, (size_t)n); digits[0] = '1'; (*exp10)++; }
    }
    while (n > 1 && digits[n - 1] == '0') n--;
    digits[n] = 0;
    return n;
}

/* The start of numfmt_plain and numfmt_lisp: a zero is written whole (its sign kept); another
 * number's digits go in digits (n of them, the point after the e-th) and its sign in buf,
 * and the rest is written where the returned pointer is. */
static size_t put_zero(char *buf, const char *zero)
{
    strcpy(buf, zero);
    return strlen(buf);
}

static char *sign_and_digits(double x, char *buf, char *digits, int *n, int *e)
{
    *n = numfmt_digits(x, digits, e);
    if (x < 0) *buf++ = '-';
    return buf;
}

size_t numfmt_plain(double x, char *buf)
{
    if (x == 0) return put_zero(buf, signbit(x) ? "-0" : "0");
    char digits[20];
    int e, n;
    char *p = sign_and_digits(x, buf, digits, &n, &e);
    if (e > 0 && e <= 17 && n <= e) {            /* integer: digits then zeros */
        memcpy(p, digits, n); p += n;
        for (int i = n; i < e; i++) *p++ = '0';
    } else if (e > 0 && e <= 17) {               /* ddd.ddd */
        memcpy(p, digits, e); p += e; *p++ = '.';
        memcpy(p, digits + e, n - e); p += n - e;
    } else if (e <= 0 && e > -5) {               /* 0.000ddd */
        *p++ = '0'; *p++ = '.';
        for (int i = e; i < 0; i++) *p++ = '0';
        memcpy(p, digits, n); p += n;
    } else {                                     /* d.ddde+XX */
        *p++ = digits[0];
        if (n > 1) { *p++ = '.'; memcpy(p, digits + 1, n - 1); p += n - 1; }
        p += sprintf(p, "e%+03d", e - 1);
    }
    *p = 0;
    return (size_t)(p - buf);
}

size_t numfmt_lisp(double x, char *buf)
{
    if (x == 0) return put_zero(buf, signbit(x) ? "-0.0" : "0.0");
    char digits[20];
    int e, n;
    char *p = sign_and_digits(x, buf, digits, &n, &e);
    double ax = fabs(x);
    if (ax >= 1e-3 && ax < 1e7) {
        if (e > 0) {
            int ip = e < n ? e : n;
            memcpy(p, digits, ip); p += ip;
            for (int i = n; i < e; i++) *p++ = '0';
            *p++ = '.';
            if (n > e) { memcpy(p, digits + e, n - e); p += n - e; }
            else *p++ = '0';
        } else {
            *p++ = '0'; *p++ = '.';
            for (int i = e; i < 0; i++) *p++ = '0';
            memcpy(p, digits, n); p += n;
        }
    } else {
        *p++ = digits[0]; *p++ = '.';
        if (n > 1) { memcpy(p, digits + 1, n - 1); p += n - 1; }
        else *p++ = '0';
        p += sprintf(p, "e%d", e - 1);
    }
    *p = 0;
    return (size_t)(p - buf);
}
