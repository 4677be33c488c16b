/* loop.h — the LOOP macro (loop.c), expanded in C into block, let* and tagbody with the
 * shape SBCL's loop has, so variables hold the values SBCL gives them (also in FINALLY). */
#ifndef DESSIN_LOOP_H
#define DESSIN_LOOP_H

void init_loop(void);

#endif
