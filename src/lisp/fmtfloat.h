/* fmtfloat — the float directives of format (~F ~E ~G) with SBCL's exact digits: the
 * Burger–Dybvig generator with a rounding position, the field layout of CMUCL/SBCL, and
 * SBCL's scale-exponent. Pure C over doubles; format.c turns Lisp arguments into calls. */
#ifndef DESSIN_FMTFLOAT_H
#define DESSIN_FMTFLOAT_H

#include "lisp/lisp.h"

/* An absent directive parameter. */
#define FMT_NONE INT32_MIN

/* x finite. single != 0 treats x as an IEEE single (CL coerces rationals to single-float for
 * these directives), which changes the digits and the exponent marker. ovf and pad are
 * characters, ovf < 0 for none. Each writes the whole field to out. fmtfloat_fixed returns
 * non-zero when the field overflowed and was filled with ovf. */
int  fmtfloat_fixed(StrBuf *out, double x, int single, int w, int d, int k, int ovf, int pad,
                    int atsign);
void fmtfloat_exp(StrBuf *out, double x, int single, int w, int d, int e, int k, int ovf,
                  int pad, int marker, int atsign);
void fmtfloat_general(StrBuf *out, double x, int single, int w, int d, int e, int k, int ovf,
                      int pad, int marker, int atsign);

#endif
