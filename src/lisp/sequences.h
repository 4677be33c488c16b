/* sequences.h — the sequence library (sequences.c: find, remove, sort, subseq, ...) and the
 * list library that matches like it (conses.c: member, assoc, property lists, list sets,
 * subst, ...), and the :test / :key machinery both share.
 *
 * Conventions. A SeqTest is what :test, :test-not and :key became: the four standard
 * equality tests are run inline (no Lisp call), any other function is called. :key NIL or
 * IDENTITY means no key. Functions that walk a list the user gave check each tail (a dotted
 * tail is a type-error naming the function and the argument, as in SBCL) and poll for Ctrl-C
 * every 65536 steps, since a circular list would never end. */
#ifndef DESSIN_SEQUENCES_H
#define DESSIN_SEQUENCES_H

#include "lisp/core.h"

enum { TF_CALL, TF_EQL, TF_EQ, TF_EQUAL, TF_EQUALP };

typedef struct {
    V test;        /* function designator, when fast == TF_CALL */
    V key;         /* NIL: identity */
    int fast;
    int negate;    /* :test-not */
} SeqTest;

/* One matcher for the item/-if/-if-not families. */
typedef struct { SeqTest t; int is_pred; V item; } SeqMatch;

/* :test / :test-not / :key of function fn (UNBOUND when absent); both tests is a
 * program-error. */
void seq_make_test(const char *fn, V test, V test_not, V key, SeqTest *t);
/* A -if / -if-not predicate as a SeqTest (negate for -if-not). */
void seq_make_pred(V pred, V key, int negate, SeqTest *t);
V seq_apply_key(V key, V x);
int seq_test2(SeqTest *t, V item, V keyed);     /* (test item keyed), key already applied */
int seq_test_elt(SeqTest *t, V item, V elt);    /* (test item (key elt)) */
int seq_match(SeqMatch *m, V elt);

/* List walking: arg is a list (NIL or a cons), the next tail of a list, the Ctrl-C poll. */
void seq_check_list(const char *fn, const char *arg, V l);
V seq_list_next(const char *fn, const char *arg, V l);
#define SEQ_LIST_NEXT(fn, arg, l) ((l) = seq_list_next(fn, arg, l))
void seq_poll(size_t *n);
#define SEQ_POLL(n) seq_poll(&(n))
/* The SIZE argument of a make- function: a non-negative fixnum (else a type-error naming fn
 * and SIZE) as a count. */
size_t seq_size_arg(const char *fn, V size);
/* A fresh list of n elements, each init; a list that cannot fit in memory is a
 * storage-condition naming fn. */
V seq_fresh_list(const char *fn, size_t n, V init);

void init_sequences(void);
void init_conses(void);

#endif
