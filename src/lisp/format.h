/* format.h — FORMAT (format.c): the directives of CL's format with SBCL's output, the
 * float directives through fmtfloat.h and ~< ~:> ~_ ~I through the pretty printer. */
#ifndef DESSIN_FORMAT_H
#define DESSIN_FORMAT_H

#include "lisp/lisp.h"

/* The text of control (len bytes) with argv as its arguments, for output that starts at
 * column (for ~& ~T and the pretty printer); errors name FORMAT. */
void format_at(StrBuf *out, int column, const char *control, size_t len, int argc, V *argv);
void format_to(StrBuf *out, const char *control, int argc, V *argv);   /* at column 0 */
void init_format(void);

#endif
