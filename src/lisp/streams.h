/* streams.h — streams and the printing builtins (io.c): file and string streams,
 * *standard-output* and its friends, prin1/princ/print/write/terpri/fresh-line and the
 * to-string functions. Opening files and reading are in files.c (files.h).
 *
 * Conventions. NIL and T as an output designator mean *standard-output*. A stream knows the
 * column its output is at (for fresh-line and the pretty printer). A string output stream
 * collects its text in buf; a string input stream reads buf from pos. */
#ifndef DESSIN_STREAMS_H
#define DESSIN_STREAMS_H

#include "lisp/lisp.h"

enum { ST_FILE_OUT = 1, ST_FILE_IN, ST_STRING_OUT, ST_STRING_IN };
typedef struct {
    ObjHeader h;           /* flags: stream kind */
    FILE *fp;              /* file streams */
    StrBuf buf;            /* string output buffer, or string input text */
    size_t pos;            /* input position in buf */
    int column;            /* output column, for fresh-line */
    int owns_fp;           /* close fp when collected or closed */
    V name;                /* file name string, or NIL */
} Stream;
#define STREAM(v) ((Stream *)(v))
#define IS_STREAM(v) (IS_PTR(v) && OBJ(v)->type == OT_STREAM)

V stream_make(int kind, FILE *fp, V name, int owns_fp);
/* The stream an output designator names; a non-output stream is a type-error naming fn. */
V stream_output(const char *fn, V designator);
void stream_init(void);   /* the standard streams and the printing builtins */

#endif
