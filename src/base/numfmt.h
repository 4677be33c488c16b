/* numfmt — the one formatter of doubles: shortest decimal text that reads back to the same
 * double. The Lisp printer (SBCL style) and every mesh writer (C style) share it. */
#ifndef DESSIN_NUMFMT_H
#define DESSIN_NUMFMT_H
#include <stddef.h>

#define NUMFMT_BUFSIZE 40

/* Shortest digits of finite x != 0: writes n digits "d1..dn" (no sign, no point, NUL-ended)
 * such that |x| reads back from 0.d1..dn * 10^(*exp10). Returns n (1..17). */
int numfmt_digits(double x, char digits[20], int *exp10);

/* C-readable shortest text, as strtod reads it: "0.1", "-2", "1e-07", "1.2345e+20".
 * Returns the length. buf has NUMFMT_BUFSIZE bytes. x must be finite. */
size_t numfmt_plain(double x, char *buf);

/* The text SBCL prints for a double when *read-default-float-format* is double-float:
 * "1.0", "0.1", "-0.0", "1.0e-7", "1.2345678901234567e19". Fixed notation for
 * 1e-3 <= |x| < 1e7, exponent notation otherwise. x must be finite. */
size_t numfmt_lisp(double x, char *buf);

#endif
