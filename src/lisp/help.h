/* help.h — self-help for the command line and the REPL (help.c): the library's functions
 * known before their file is loaded, the names Tab completes, `dessin --doc NAME...`. */
#ifndef DESSIN_HELP_H
#define DESSIN_HELP_H
#include <stddef.h>

/* ADD gets the upper-case name of every function, macro, special operator and variable
 * starting with PREFIX (N bytes, any case), the library's unloaded ones too; a name may
 * come more than once. */
void help_complete(const char *prefix, size_t n, void (*add)(void *ctx, const char *name), void *ctx);
/* Prints the reference of each of the N names (any case); 0, or 1 when one is unknown. */
int help_doc_names(int n, char **names);
/* "0.1": what --version and lisp-implementation-version say. */
const char *help_version(void);
void init_help(void);   /* help, apropos, describe ...; started by init_toplevel */
#endif
