/* toplevel.h — running top-level forms (toplevel.c): load, scripts, -e/--eval strings, the
 * error report with the form's location and the backtrace, and the REPL's printing of
 * values. The entry points a host calls (lisp_run_script, lisp_run_string, ...) are in
 * lisp.h; these are the pieces the REPL (main.c) and load build on.
 *
 * Conventions. A top-level form runs under an FR_TOPLEVEL frame: an error unwinds to it,
 * is reported on stderr and the run function returns 1; the dynamic state is as before. */
#ifndef DESSIN_TOPLEVEL_H
#define DESSIN_TOPLEVEL_H

#include "lisp/lisp.h"

void toplevel_print_values(V r);   /* prin1 each value of the last form on its own line */
int toplevel_load_stream(FILE *fp, const char *name);
void init_toplevel(void);

#endif
