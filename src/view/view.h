/* view.h — the live session's entry points outside the server: the command line options
 * (--port N, --watch FILE [ARG...]), the banner of the open pages, and the array and JSON text
 * helpers shared by the binding (bind_view.c) and the watcher (watch.c). */
#ifndef DESSIN_VIEW_VIEW_H
#define DESSIN_VIEW_VIEW_H

#include "lisp/lisp.h"

/* The port the viewer asks for first: --port N, else $DESSIN_PORT, else 7345. */
void view_set_port(int port);
int view_port_wanted(void);

/* main.c: takes a leading "--port N" off the command line (argv[0] stays). Returns 0, or
 * 2 after printing why the option is wrong. */
int view_cli_options(int *argc, char ***argv);
/* main.c: `dessin --watch FILE [ARG...]` (argv[first] is FILE). The exit status. */
int view_watch_main(int argc, char **argv, int first);

/* Shows TEXT as an error banner on every open page (NULL takes it away). */
void view_set_banner(const char *text);

/* An array of *cap items of SIZE bytes with room for item n: ITEMS itself while n < *cap, else
 * ITEMS grown (FIRST items, then twice as many each time) and *cap updated. NULL when memory
 * runs out, ITEMS and *cap then as they were. */
void *view_grow(void *items, int *cap, int n, size_t size, int first);
/* Appends S as a JSON string (quoted, escaped). */
void view_json_string(StrBuf *b, const char *s);
/* Appends a JSON number (finite; non-finite gives 0). */
void view_json_number(StrBuf *b, double d);

#endif
