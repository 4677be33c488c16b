/* boot.h — the prelude (boot.c): the macros of the language easiest to say in Lisp (when,
 * cond, case, dolist, dotimes, do, setf, incf, push, defstruct, ...), read and compiled once
 * at start-up, after the core's builtins and before the libraries that use them. */
#ifndef DESSIN_BOOT_H
#define DESSIN_BOOT_H

void boot_load_prelude(void);

#endif
