/* structs.h — the objects of defstruct (structs.c): each structure type is an opaque type of
 * its own (so typep, type-of and typecase know it by name) whose objects hold their slots,
 * printed #S(NAME :SLOT value ...) as SBCL prints them. The defstruct macro is in the
 * prelude (boot.h); it calls the %STRUCT- builtins. */
#ifndef DESSIN_STRUCTS_H
#define DESSIN_STRUCTS_H

#include "lisp/lisp.h"

/* A structure made by defstruct: its type's symbol, the list of its slot names and its
 * slots; 0 when OBJ is no structure. */
int struct_view(V obj, V *type_name, V *slot_names, const V **slots, int *n);
void init_structs(void);

#endif
