/* reader.h — the Lisp reader: one form at a time from a text buffer or a FILE*, with the
 * file, line and column of every cons it reads, and an "incomplete" answer for the REPL. */
#ifndef DESSIN_READER_H
#define DESSIN_READER_H

#include "lisp/lisp.h"

/* Where the reader takes its characters from. Either text[pos..len) or fp (text NULL).
 * line and col (both from 1) follow pos, so a caller reading several forms in a row keeps
 * one ReadSource and gets correct positions for all of them. */
typedef struct ReadSource {
    const char *text;
    size_t len, pos;
    FILE *fp;
    int peeked;              /* a character taken from fp but not consumed, or -2 */
    const char *file;        /* the name in messages and locations, e.g. "body.lisp" */
    int line, col;
} ReadSource;

/* What reader_read found. */
enum { READ_FORM, READ_EOF, READ_INCOMPLETE };

/* Flags of reader_read. */
enum {
    READ_TRACK = 1,            /* a top-level read: record cons locations for reader_location */
    READ_ALLOW_INCOMPLETE = 2, /* end of input inside a form returns READ_INCOMPLETE and leaves
                                  the source where it was, instead of a reader-error */
    READ_PRESERVE_WHITESPACE = 4   /* do not consume the whitespace that ends the form */
};

void reader_source_text(ReadSource *s, const char *file, const char *text, size_t len, size_t pos);
void reader_source_file(ReadSource *s, const char *file, FILE *fp);

/* Read the next form into *out (READ_FORM), or report the end of input (READ_EOF: only
 * whitespace and comments were left) or an unfinished form. A syntax error signals
 * READER-ERROR with "FILE:LINE:COL: ..." in its message; the end of input inside a form (without
 * READ_ALLOW_INCOMPLETE) signals END-OF-FILE, as in SBCL. For a FILE* source, the character
 * after the form is left unread in the FILE. */
int reader_read(ReadSource *s, int flags, V *out);

/* Where a cons of the latest READ_TRACK read started. Returns 1 and sets the outputs when
 * FORM is one of its conses, 0 otherwise. *file stays valid until the next tracked read. */
int reader_location(V form, const char **file, int *line, int *col);

/* SBCL's name of a character code ("Space", "Newline", "Nul", ...), or NULL for a graphic one. */
const char *reader_char_name(int code);

void init_reader(void);

#endif
