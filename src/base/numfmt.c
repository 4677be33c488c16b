/* numfmt — shortest round-trip digits by searching the precision at which the correctly
 * rounded decimal (printf's %.*e) reads back to x; round-tripping is monotone in the
 * precision, so a binary search over 1..17 digits finds the shortest. */
#include "base/numfmt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* x printed with p significant digits reads back as x? Leaves the text in buf. */
static int round_trips(double x, int p, char *buf)
{
    snprintf(buf, NUMFMT_BUFSIZE, "%.*e", p - 1, x);
    return strtod(buf, NULL) == x;
}

int numfmt_digits(double x, char digits[20], int *exp10)
{
    char buf[NUMFMT_BUFSIZE];
    int lo = 1, hi = 17;
    if (x < 0) x = -x;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (round_trips(x, mid, buf)) hi = mid;
        else lo = mid + 1;
    }
    round_trips(x, lo, buf);
    /* buf is "d.ddde+XX" or "de+XX" */
    int n = 0;
    const char *s = buf;
    for (; *s && *s != 'e'; s++)
        if (*s >= '0' && *s <= '9') digits[n++] = *s;
    while (n > 1 && digits[n - 1] == '0') n--;
    digits[n] = 0;
    *exp10 = atoi(s + 1) + 1;
    return n;
}

size_t numfmt_plain(double x, char *buf)
{
    char digits[20];
    int e, n;
    char *p = buf;
    if (x == 0) {
        strcpy(buf, signbit(x) ? "-0" : "0");
        return strlen(buf);
    }
    n = numfmt_digits(x, digits, &e);
    if (x < 0) *p++ = '-';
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
    char digits[20];
    int e, n;
    char *p = buf;
    if (x == 0) {
        strcpy(buf, signbit(x) ? "-0.0" : "0.0");
        return strlen(buf);
    }
    n = numfmt_digits(x, digits, &e);
    if (x < 0) *p++ = '-';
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
