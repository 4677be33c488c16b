/* Tiny check macros for the C unit tests: each check prints "PASS name" or
 * "FAIL name: why", which tests/run.sh counts. main() returns check_status(). */
#ifndef DESSIN_CHECK_H
#define DESSIN_CHECK_H
#include <math.h>
#include <stdio.h>
#include <string.h>

static int check_failures;

#define CHECK(name, cond) do { \
    if (cond) printf("PASS %s\n", name); \
    else { printf("FAIL %s: %s (%s:%d)\n", name, #cond, __FILE__, __LINE__); check_failures++; } \
} while (0)

#define CHECK_INT(name, expected, got) do { \
    long long e_ = (long long)(expected), g_ = (long long)(got); \
    if (e_ == g_) printf("PASS %s\n", name); \
    else { printf("FAIL %s: expected %lld, got %lld (%s:%d)\n", name, e_, g_, __FILE__, __LINE__); check_failures++; } \
} while (0)

#define CHECK_NEAR(name, expected, got, tol) do { \
    double e_ = (expected), g_ = (got); \
    if (fabs(e_ - g_) <= (tol)) printf("PASS %s\n", name); \
    else { printf("FAIL %s: expected %.17g, got %.17g (tol %g) (%s:%d)\n", name, e_, g_, (double)(tol), __FILE__, __LINE__); check_failures++; } \
} while (0)

#define CHECK_STR(name, expected, got) do { \
    const char *e_ = (expected), *g_ = (got); \
    if (g_ && strcmp(e_, g_) == 0) printf("PASS %s\n", name); \
    else { printf("FAIL %s: expected \"%s\", got \"%s\" (%s:%d)\n", name, e_, g_ ? g_ : "(null)", __FILE__, __LINE__); check_failures++; } \
} while (0)

static inline int check_status(void) { return check_failures ? 1 : 0; }

#endif
