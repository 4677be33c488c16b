/* interrupt — the one flag a Ctrl-C raises. A signal handler sets it; every long loop of
 * the program (the evaluator, the kernel's subdivision, rasterizer and volume solve, the file
 * writers) polls it and stops with "interrupted", leaving no partial result. Plain C with no
 * Lisp in it, so the kernel may poll it too. Who clears it: the one who reports the stop. */
#ifndef DESSIN_INTERRUPT_H
#define DESSIN_INTERRUPT_H
#include <signal.h>

extern volatile sig_atomic_t interrupt_flag;

static inline int interrupt_pending(void) { return interrupt_flag != 0; }
static inline void interrupt_raise(void) { interrupt_flag = 1; }
static inline void interrupt_clear(void) { interrupt_flag = 0; }

#endif
