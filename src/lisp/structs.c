/* structs.c — the objects of defstruct: each structure type is an opaque type of its own
 * (so typep, type-of and typecase know it by name) whose objects hold their slots, printed
 * #S(NAME :SLOT value ...) as SBCL prints them. The defstruct macro itself is in the
 * prelude (boot.c); it calls these %STRUCT- builtins. */
#include "lisp/structs.h"
#include "lisp/lisp.h"

#include <stdlib.h>
#include <string.h>

#define MAX_STRUCT_TYPES 4096

typedef struct StructType {
    OpaqueType ot;        /* first: an object's type pointer is the StructType's */
    V name;               /* the type's symbol; its plist holds %STRUCT-SLOTS (the slot names) */
    int nslots;
} StructType;

typedef struct StructObj {
    const StructType *type;
    int n;
    V slots[];
} StructObj;

static StructType *types[MAX_STRUCT_TYPES];
static int ntypes;

static V slot_names(const StructType *t)
{
    V key = lisp_intern("%STRUCT-SLOTS");
    for (V p = SYM(t->name)->plist; IS_CONS(p) && IS_CONS(CDR(p)); p = CDR(CDR(p)))
        if (CAR(p) == key) return CAR(CDR(p));
    return NIL;
}

static void struct_print(V obj, StrBuf *out)
{
    const StructObj *s = OPAQUE_DATA(obj);
    sb_puts(out, "#S(");
    lisp_print_to(out, s->type->name, 1);
    V names = slot_names(s->type);
    for (int i = 0; i < s->n; i++, names = IS_CONS(names) ? CDR(names) : NIL) {
        sb_puts(out, " :");
        if (IS_CONS(names)) sb_puts(out, STR(SYM(CAR(names))->name)->data);
        sb_putc(out, ' ');
        lisp_print_to(out, s->slots[i], 1);
    }
    sb_putc(out, ')');
}

static void struct_mark(void *data)
{
    StructObj *s = data;
    lisp_mark(s->type->name);
    for (int i = 0; i < s->n; i++) lisp_mark(s->slots[i]);
}

static void struct_free(void *data) { free(data); }

/* The structure type named by the symbol NAME (made by %DEFSTRUCT-TYPE), or NULL. */
static StructType *type_of_name(V name)
{
    for (int i = 0; i < ntypes; i++)
        if (types[i]->name == name) return types[i];
    return NULL;
}

static StructType *type_arg(const char *fn, V name)
{
    StructType *t = IS_SYMBOL(name) ? type_of_name(name) : NULL;
    if (!t) lisp_type_error(fn, "TYPE", name, "the name of a structure type");
    return t;
}

DEFUN("%DEFSTRUCT-TYPE", defstruct_type, 2, 2, "(name slot-names)",
      "Make NAME a structure type with the slots SLOT-NAMES (again for a redefinition).")
{
    V name = argv[0];
    if (!IS_SYMBOL(name) || NILP(name)) lisp_type_error("DEFSTRUCT", "NAME", name, "SYMBOL");
    int n = (int)lisp_list_length(argv[1]);
    if (n < 0) lisp_type_error("DEFSTRUCT", "SLOTS", argv[1], "LIST");
    StructType *t = type_of_name(name);
    if (!t) {
        if (ntypes == MAX_STRUCT_TYPES) lisp_error("STORAGE-CONDITION", "DEFSTRUCT: too many structure types");
        t = calloc(1, sizeof *t);
        char *tn = t ? strdup(STR(SYM(name)->name)->data) : NULL;
        if (!t || !tn) { free(t); lisp_error("STORAGE-CONDITION", "DEFSTRUCT: out of memory"); }
        t->ot = (OpaqueType){ tn, struct_print, struct_mark, struct_free };
        t->name = name;
        types[ntypes++] = t;
    }
    t->nslots = n;
    return name;
}

DEFUN("%MAKE-STRUCT", make_struct, 1, -1, "(name &rest slot-values)",
      "A new structure of the type NAME holding SLOT-VALUES.")
{
    StructType *t = type_arg(self->name, argv[0]);
    int n = argc - 1;
    StructObj *s = malloc(sizeof *s + (size_t)(n ? n : 1) * sizeof(V));
    if (!s) lisp_error("STORAGE-CONDITION", "out of memory for a structure");
    s->type = t;
    s->n = n;
    for (int i = 0; i < n; i++) s->slots[i] = argv[i + 1];
    /* the values stay reachable from argv while the object is made */
    V obj = lisp_make_opaque(&t->ot, s);
    lisp_opaque_bytes(obj, sizeof *s + (size_t)(n ? n : 1) * sizeof(V));
    return obj;
}

static StructObj *struct_arg(V obj, const StructType *t, V fn)
{
    if (!IS_OPAQUE_OF(obj, &t->ot)) {
        const char *f = IS_SYMBOL(fn) ? STR(SYM(fn)->name)->data : "%STRUCT-REF";
        lisp_type_error(f, "OBJECT", obj, t->ot.name);
    }
    return OPAQUE_DATA(obj);
}

static int index_arg(V i, const StructObj *s)
{
    if (!IS_FIXNUM(i) || FIXNUM_VAL(i) < 0 || FIXNUM_VAL(i) >= s->n)
        lisp_type_error("%STRUCT-REF", "INDEX", i, "a slot index");
    return (int)FIXNUM_VAL(i);
}

DEFUN("%STRUCT-REF", struct_ref, 4, 4, "(object name index accessor)",
      "Slot INDEX of OBJECT, a structure of type NAME (ACCESSOR names the function in errors).")
{
    StructObj *s = struct_arg(argv[0], type_arg(self->name, argv[1]), argv[3]);
    return s->slots[index_arg(argv[2], s)];
}

DEFUN("%STRUCT-SET", struct_set, 5, 5, "(object name index value accessor)",
      "Set slot INDEX of OBJECT, a structure of type NAME, to VALUE; return VALUE.")
{
    StructObj *s = struct_arg(argv[0], type_arg(self->name, argv[1]), argv[4]);
    s->slots[index_arg(argv[2], s)] = argv[3];
    return argv[3];
}

DEFUN("%STRUCT-P", struct_p, 2, 2, "(object name)", "True if OBJECT is a structure of type NAME.")
{
    return IS_OPAQUE_OF(argv[0], &type_arg(self->name, argv[1])->ot) ? T : NIL;
}

DEFUN("%STRUCT-COPY", struct_copy, 3, 3, "(object name copier)",
      "A new structure of type NAME with the slots of OBJECT.")
{
    StructType *t = type_arg(self->name, argv[1]);
    StructObj *s = struct_arg(argv[0], t, argv[2]);
    StructObj *c = malloc(sizeof *c + (size_t)(s->n ? s->n : 1) * sizeof(V));
    if (!c) lisp_error("STORAGE-CONDITION", "out of memory for a structure");
    memcpy(c, s, sizeof *c + (size_t)s->n * sizeof(V));
    V obj = lisp_make_opaque(&t->ot, c);
    lisp_opaque_bytes(obj, sizeof *c + (size_t)(c->n ? c->n : 1) * sizeof(V));
    return obj;
}

int struct_view(V obj, V *type_name, V *names, const V **slots, int *n)
{
    if (!IS_OPAQUE(obj) || !((Opaque *)obj)->type || ((Opaque *)obj)->type->print != struct_print)
        return 0;
    const StructObj *s = OPAQUE_DATA(obj);
    *type_name = s->type->name;
    *names = slot_names(s->type);
    *slots = s->slots;
    *n = s->n;
    return 1;
}

void init_structs(void)
{
    REGISTER(defstruct_type);
    REGISTER(make_struct);
    REGISTER(struct_ref);
    REGISTER(struct_set);
    REGISTER(struct_p);
    REGISTER(struct_copy);
}
