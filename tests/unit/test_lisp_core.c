/* test_lisp_core.c — the Lisp core alone: linked without the builtin layer (src/bind,
 * src/view; see the Makefile), started by lisp_start with no host libraries. It checks the
 * root registry (gc_add_root / gc_remove_root) and that the collector counts the real size
 * of large objects and of the data objects own. */
#include "check.h"
#include "lisp/core.h"

static int freed_count;
static void count_free(void *data) { (void)data; freed_count++; }
static const OpaqueType counted_type = { "COUNTED", NULL, NULL, count_free };

static V held_list, held_opaque;   /* C variables holding heap values across calls */

int main(void)
{
    lisp_start(0, NULL, NULL);
    CHECK("the core starts without the geometry builtins",
          SYM(lisp_intern("MAKE-PLATE"))->function == UNBOUND);
    CHECK("the core's libraries are there", SYM(lisp_intern("SORT"))->function != UNBOUND);

    /* a registered slot keeps its value alive across collections, and follows reassignment */
    gc_add_root(&held_list);
    gc_add_root(&held_opaque);
    held_list = NIL;
    for (int i = 0; i < 1000; i++) held_list = lisp_cons(MAKE_FIXNUM(i), held_list);
    held_opaque = lisp_make_opaque(&counted_type, &freed_count);
    for (int i = 0; i < 20000; i++) lisp_cons(NIL, NIL);   /* garbage */
    lisp_gc();
    intptr_t sum = 0;
    for (V l = held_list; IS_CONS(l); l = CDR(l)) sum += FIXNUM_VAL(CAR(l));
    CHECK_INT("registered list keeps its contents", 499500, sum);
    CHECK_INT("registered opaque object is not freed", 0, freed_count);
    held_opaque = lisp_make_opaque(&counted_type, &freed_count);   /* the slot, not the value, is the root */
    lisp_gc();
    CHECK_INT("the value a registered slot no longer holds is freed", 1, freed_count);
    gc_remove_root(&held_opaque);
    lisp_gc();
    CHECK_INT("a removed slot no longer roots its value", 2, freed_count);
    gc_remove_root(&held_list);
    held_list = held_opaque = NIL;

    /* the live size counts a vector's items and a string's bytes */
    lisp_gc();
    size_t base = gc_live_bytes();
    V big = lisp_make_vector(1000000, NIL);
    GC_PROTECT(big);
    lisp_gc();
    size_t with_vector = gc_live_bytes() - base;
    CHECK("a kept vector of 10^6 items counts its 8 MB", with_vector >= 8000000 && with_vector < 8100000);
    V text = lisp_make_string("", 0);
    GC_PROTECT(text);
    {
        static char chunk[5000000];
        memset(chunk, 'x', sizeof chunk);
        text = lisp_make_string(chunk, sizeof chunk);
    }
    lisp_gc();
    size_t with_string = gc_live_bytes() - base - with_vector;
    CHECK("a kept string of 5*10^6 bytes counts them", with_string >= 5000000 && with_string < 5100000);
    /* a large cell (over the small size classes) counts its allocated size */
    ObjHeader *cell = lisp_alloc_object(OT_INTERNAL, 100000);
    V cellv = (V)cell;
    GC_PROTECT(cellv);
    lisp_gc();
    size_t with_cell = gc_live_bytes() - base - with_vector - with_string;
    CHECK("a kept 100000-byte cell counts 100000 bytes", with_cell >= 100000 && with_cell < 110000);
    /* an opaque object counts the bytes its data declares */
    V op = lisp_make_opaque(&counted_type, &freed_count);
    lisp_opaque_bytes(op, 3000000);
    GC_PROTECT(op);
    lisp_gc();
    size_t with_opaque = gc_live_bytes() - base - with_vector - with_string - with_cell;
    CHECK("an opaque object counts its declared 3 MB", with_opaque >= 3000000 && with_opaque < 3010000);

#ifndef STRESS_GC
    /* with 16 MB live the next collection waits for 32 MB of new allocation: 12 MB of
     * conses (24 bytes each) cause none; when nothing is kept they cause at least one */
    size_t c0 = gc_collections();
    for (int i = 0; i < 500000; i++) lisp_cons(NIL, NIL);
    CHECK_INT("no collection while allocation stays below twice the live size", 0,
              gc_collections() - c0);
#endif
    GC_UNPROTECT(4);
    lisp_gc();
    CHECK("the live size falls when the large objects are dropped", gc_live_bytes() < base + 100000);
#ifndef STRESS_GC
    size_t c1 = gc_collections();
    for (int i = 0; i < 1000000; i++) lisp_cons(NIL, NIL);
    CHECK("with little live, 24 MB of conses collect (8 MB minimum threshold)",
          gc_collections() - c1 >= 2);
#endif
    return check_status();
}
