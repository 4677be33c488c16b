/* numfmt: shortest round-trip text, in SBCL's style and in C's. */
#include "check.h"
#include "base/numfmt.h"
#include <stdlib.h>

static const char *lisp(double x) { static char b[NUMFMT_BUFSIZE]; numfmt_lisp(x, b); return b; }
static const char *plain(double x) { static char b[NUMFMT_BUFSIZE]; numfmt_plain(x, b); return b; }

int main(void)
{
    CHECK_STR("lisp 1.0", "1.0", lisp(1.0));
    CHECK_STR("lisp 0.1", "0.1", lisp(0.1));
    CHECK_STR("lisp -0.0", "-0.0", lisp(-0.0));
    CHECK_STR("lisp 1e-7", "1.0e-7", lisp(1e-7));
    CHECK_STR("lisp 1.5e10", "1.5e10", lisp(1.5e10));
    CHECK_STR("lisp 1.2345678901234567e19", "1.2345678901234567e19", lisp(1.2345678901234567e19));
    CHECK_STR("lisp 123.456", "123.456", lisp(123.456));
    CHECK_STR("lisp 1234567.0", "1234567.0", lisp(1234567.0));
    CHECK_STR("lisp 1e7", "1.0e7", lisp(1e7));
    CHECK_STR("lisp 0.001", "0.001", lisp(0.001));
    CHECK_STR("lisp 1e-4", "1.0e-4", lisp(1e-4));
    CHECK_STR("lisp 1/3", "0.3333333333333333", lisp(1.0 / 3));
    CHECK_STR("lisp 0.1+0.2", "0.30000000000000004", lisp(0.1 + 0.2));
    CHECK_STR("lisp -2.5", "-2.5", lisp(-2.5));
    CHECK_STR("lisp 100.0", "100.0", lisp(100.0));
    CHECK_STR("plain 0.1", "0.1", plain(0.1));
    CHECK_STR("plain 2", "2", plain(2.0));
    CHECK_STR("plain -0.25", "-0.25", plain(-0.25));
    CHECK_STR("plain 1e-7", "1e-07", plain(1e-7));
    CHECK_STR("plain 1e20", "1e+20", plain(1e20));
    CHECK_STR("plain 0.001", "0.001", plain(0.001));
    /* exact ties between two 17-digit decimals round up, as SBCL prints them */
    CHECK_STR("lisp tie 31206290569411.5625", "3.1206290569411563e13", lisp(31206290569411.5625));
    CHECK_STR("lisp tie 1864168644624103.25", "1.8641686446241033e15", lisp(1864168644624103.25));
    CHECK_STR("plain tie rounds up too", "31206290569411.563", plain(31206290569411.5625));
    /* subnormals keep 53 bits of precision in SBCL's printer */
    CHECK_STR("lisp smallest subnormal", "4.9406564584124654e-324", lisp(4.9406564584124654e-324));
    CHECK_STR("lisp subnormal 1e-310", "9.99999999999997e-311", lisp(1e-310));
    CHECK_STR("lisp subnormal 2.5e-320", "2.4999721679567075e-320", lisp(2.5e-320));
    CHECK_STR("lisp smallest normal", "2.2250738585072014e-308", lisp(2.2250738585072014e-308));
    /* at a power of two the gap below is narrower: the shortest text may lie above */
    CHECK_STR("lisp 2^-1017", "7.120236347223045e-307", lisp(ldexp(1.0, -1017)));
    CHECK_STR("lisp subnormal 2^-1037", "6.790386531088872e-313", lisp(ldexp(1.0, -1037)));
    /* every text reads back to the same double */
    int ok = 1;
    srand(7);
    for (int i = 0; i < 20000; i++) {
        double x = ((double)rand() / RAND_MAX - 0.5) * pow(10.0, rand() % 40 - 20);
        if (i % 10 == 0) x = ldexp((double)rand(), -1074 + rand() % 60);   /* subnormals */
        char b[NUMFMT_BUFSIZE];
        numfmt_plain(x, b);
        if (strtod(b, NULL) != x) ok = 0;
        numfmt_lisp(x, b);
        for (char *c = b; *c; c++) if (*c == 'e') *c = 'e';
        if (strtod(b, NULL) != x) ok = 0;
    }
    CHECK("round trip of 20000 random doubles", ok);
    return check_status();
}
