/* random.h — random numbers (random.c): random, make-random-state, random-state-p and
 * *random-state*, drawing the numbers SBCL draws (MT19937 from its standard seed 5489), so a
 * fresh program prints the same "random" numbers as a fresh SBCL. */
#ifndef DESSIN_RANDOM_H
#define DESSIN_RANDOM_H

void init_random(void);

#endif
