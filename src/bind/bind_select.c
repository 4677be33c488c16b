/* bind_select — FACES-BETWEEN-RINGS, the kernel's selection of faces by rings (geom/select.h),
 * so that a Lisp model picks the faces of a strip without matching coordinates. */
#include "bind/bind_types.h"
#include "geom/select.h"

#include <stdlib.h>
#include <strings.h>

/* A ring position: a fixnum, negative counting from the ring's end. */
static int position_arg(const char *fn, const char *arg, V v)
{
    if (!IS_FIXNUM(v) || FIXNUM_VAL(v) < -1000000 || FIXNUM_VAL(v) > 1000000)
        lisp_type_error(fn, arg, v, "INTEGER");
    return (int)FIXNUM_VAL(v);
}

DEFUN("FACES-BETWEEN-RINGS", faces_between_rings, 4, -1, "(solid part first last &key from to)",
      "Return the indices, ascending, of SOLID's faces all of whose vertices lie on the rings\n"
      "of PART (a part name) from its ring FIRST to its ring LAST (the plates it was skinned\n"
      "through, counted from 0 at its :start end, control plates included): the bands between\n"
      "those plates, and a cap whose plate is FIRST or LAST. FROM and TO keep only the\n"
      "positions FROM to TO of each ring (the plate's points in order, running on past the\n"
      "last to the first when TO < FROM; a negative position counts from the ring's end, -1 the\n"
      "last), giving a strip, as CONNECTION merges into one face. Both or neither must be given.")
{
    const char *fn = self->name;
    V kv[2];
    lisp_keys(self, argc, argv, 4, kv);
    const SolidObj *s = bind_solid_arg(fn, "SOLID", argv[0]);
    const char *name = bind_name_text(fn, "PART", argv[1]);
    RingSpan sp = { -1, 0, 0, 0, 0, 1 };
    for (int p = 0; p < s->m.nparts && sp.part < 0; p++)
        if (strcasecmp(s->m.parts[p].name, name) == 0) sp.part = p;
    if (sp.part < 0) lisp_error("GEOMETRY-ERROR", "%s: %s has no part named %s", fn, s->name, name);
    sp.first = bind_count(fn, "FIRST", argv[2], 1000000);
    sp.last = bind_count(fn, "LAST", argv[3], 1000000);
    if ((kv[0] == UNBOUND) != (kv[1] == UNBOUND))
        lisp_error("PROGRAM-ERROR", "%s: give both FROM and TO, or neither", fn);
    if (kv[0] != UNBOUND) {
        sp.all_positions = 0;
        sp.from = position_arg(fn, "FROM", kv[0]);
        sp.to = position_arg(fn, "TO", kv[1]);
    }
    int *faces = NULL, n = 0;
    BIND_CHECK(fn, model_faces_between_rings(&s->m, &sp, &faces, &n));
    V list = bind_index_list(faces, n);
    free(faces);
    return list;
}

void init_bind_select(void)
{
    REGISTER(faces_between_rings);
}
