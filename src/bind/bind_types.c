/* bind_types — the Lisp object types PLATE and SOLID: each wraps the kernel struct it owns,
 * prints itself, and frees the kernel memory when the collector frees the object. */
#include "bind/bind_types.h"
#include "geom/recycle.h"

#include <stdlib.h>
#include <string.h>
#include <strings.h>

static void plate_print(V obj, StrBuf *out)
{
    const Plate *p = OPAQUE_DATA(obj);
    sb_printf(out, "#<plate %d%s center ", p->n, p->control ? " control" : "");
    bind_put_point(out, p->center);   /* text only: printing makes no Lisp object */
    sb_putc(out, '>');
}

static void plate_free_data(void *data)
{
    plate_free(data);
    free(data);
}

const OpaqueType plate_type = { "PLATE", plate_print, NULL, plate_free_data };

static void solid_print(V obj, StrBuf *out)
{
    const SolidObj *s = OPAQUE_DATA(obj);
    sb_printf(out, "#<solid %s parts:%d faces:%d>", s->name, s->m.nparts, s->m.mesh.nf);
}

static void solid_mark(void *data)
{
    SolidObj *s = data;
    lisp_mark(s->muscles);
}

/* Each solid declares its bytes to the collector (bind_count_solid), so a program making
 * large solids in a loop (posing, animation) collects in time instead of piling up garbage
 * the collector cannot see; bind_make_room asks it whether any were made since. */
void bind_make_room(size_t bytes)
{
    /* only for results large enough that fresh memory costs more than a collection (about
     * 0.2 ms with the body library loaded), and only when solids or plates were made since
     * the last */
    if (bytes < ((size_t)8 << 20) || lisp_opaque_bytes_since_gc() == 0) return;
    lisp_gc();
}

static void solid_free_data(void *data)
{
    SolidObj *s = data;
    /* large arrays go back to the kernel's kept blocks for the next large result */
    recycle_free(s->m.rest);
    s->m.rest = NULL;
    model_free(&s->m);
    free(s->name);
    lbs_weights_free(&s->lbs);
    free(s);
}

const OpaqueType solid_type = { "SOLID", solid_print, solid_mark, solid_free_data };

Plate *bind_plate_arg(const char *fn, const char *arg, V v)
{
    if (!IS_OPAQUE_OF(v, &plate_type)) lisp_type_error(fn, arg, v, "PLATE");
    return OPAQUE_DATA(v);
}

SolidObj *bind_solid_arg(const char *fn, const char *arg, V v)
{
    if (!IS_OPAQUE_OF(v, &solid_type)) lisp_type_error(fn, arg, v, "SOLID");
    return OPAQUE_DATA(v);
}

V bind_wrap_plate(Plate *p)
{
    Plate *box = malloc(sizeof *box);
    if (!box) {
        plate_free(p);
        lisp_error("STORAGE-CONDITION", "out of memory for a plate");
    }
    *box = *p;
    V obj = lisp_make_opaque(&plate_type, box);
    lisp_opaque_bytes(obj, sizeof *box + plate_bytes(box));
    return obj;
}

V bind_wrap_solid(Model *m, const char *name, V muscles)
{
    SolidObj *s = calloc(1, sizeof *s);
    char *nm = strdup(name ? name : "solid");
    if (!s || !nm) {
        free(s); free(nm);
        model_free(m);
        lisp_error("STORAGE-CONDITION", "out of memory for a solid");
    }
    s->m = *m;
    s->name = nm;
    s->muscles = muscles;
    GC_PROTECT(muscles);
    V obj = lisp_make_opaque(&solid_type, s);
    GC_UNPROTECT(1);
    bind_count_solid(obj);
    return obj;
}

void bind_count_solid(V obj)
{
    const SolidObj *s = OPAQUE_DATA(obj);
    lisp_opaque_bytes(obj, sizeof *s + model_bytes(&s->m) + strlen(s->name) + 1 + lbs_weights_bytes(&s->lbs));
}

V bind_special(const char *name)
{
    V sym = lisp_intern(name);
    return SYM(sym)->value;
}

void bind_define_special(const char *name, V value, const char *doc)
{
    V sym = lisp_intern(name);
    SYM(sym)->h.flags |= SYM_SPECIAL;
    if (SYM(sym)->value == UNBOUND) SYM(sym)->value = value;
    if (doc) SYM(sym)->doc_var = lisp_make_cstring(doc);
}

V bind_wrap_solid_like(Model *m, const SolidObj *like)
{
    V muscles = like->muscles;
    return bind_wrap_solid(m, like->name, muscles);
}

int bind_joint_arg(const char *fn, const SolidObj *s, V v)
{
    if (IS_FIXNUM(v)) {
        intptr_t j = FIXNUM_VAL(v);
        if (j < 0 || j >= s->m.njoints)
            lisp_error("GEOMETRY-ERROR", "%s: %s has no joint %ld", fn, s->name, (long)j);
        return (int)j;
    }
    const char *name = bind_name_text(fn, "JOINT", v);
    for (int j = 0; j < s->m.njoints; j++)
        if (strcasecmp(s->m.joints[j].name, name) == 0) return j;
    bind_unknown_name(fn, s, "joint", name);
}

void bind_unknown_name(const char *fn, const SolidObj *s, const char *kind, const char *name)
{
    const Model *m = &s->m;
    int n = !strcmp(kind, "joint") ? m->njoints : !strcmp(kind, "part") ? m->nparts : m->nnamed;
    StrBuf b;
    sb_init(&b);
    for (int i = 0; i < n; i++) {
        const char *nm = !strcmp(kind, "joint") ? m->joints[i].name
                       : !strcmp(kind, "part") ? m->parts[i].name : m->named[i].name;
        sb_puts(&b, i ? ", " : "");
        sb_puts(&b, nm);
    }
    /* the list is copied into the message before the buffer goes */
    char list[2048];
    snprintf(list, sizeof list, "%s", b.len ? b.data : "");
    sb_free(&b);
    if (n == 0)
        lisp_error("GEOMETRY-ERROR", "%s: %s has no %s named %s (it has no %ss)", fn, s->name, kind, name, kind);
    lisp_error("GEOMETRY-ERROR", "%s: %s has no %s named %s (%ss: %s)", fn, s->name, kind, name, kind, list);
}

const char *const *bind_part_names(const char *fn, const SolidObj *s)
{
    const char **a = lisp_cleanup_alloc(sizeof(char *) * (size_t)s->m.nparts, fn);
    for (int i = 0; i < s->m.nparts; i++) a[i] = s->m.parts[i].name;
    return a;
}

static void model_scratch_free(void *data)
{
    model_free(data);
    free(data);
}

Model *bind_model_scratch(const char *fn)
{
    Model *m = calloc(1, sizeof *m);
    if (!m) lisp_error("STORAGE-CONDITION", "%s: out of memory", fn);
    return lisp_cleanup_push(model_scratch_free, m);
}

V bind_wrap_mesh(const char *fn, Mesh *mesh, const char *name, const char *const *part_names, int nparts)
{
    Model m;
    memset(&m, 0, sizeof m);
    m.mesh = *mesh;
    memset(mesh, 0, sizeof *mesh);
    size_t bytes = sizeof(double) * 3 * (size_t)m.mesh.nv;
    int mapped = 0;
    m.rest = recycle_alloc(bytes ? bytes : 1, &mapped);
    if (!mapped) recycle_prefault(m.rest, bytes);
    if (!m.mesh.vpart) m.mesh.vpart = calloc((size_t)(m.mesh.nv ? m.mesh.nv : 1), sizeof(int));
    m.parts = calloc((size_t)(nparts ? nparts : 1), sizeof(Part));
    int ok = m.rest && m.mesh.vpart && m.parts;
    if (ok) {
        memcpy(m.rest, m.mesh.xyz, bytes);
        m.nparts = nparts;
        for (int i = 0; i < nparts && ok; i++) {
            m.parts[i].name = strdup(part_names[i]);
            m.parts[i].joint = -1;
            if (!m.parts[i].name) ok = 0;
        }
    }
    if (!ok) {
        model_free(&m);
        lisp_error("STORAGE-CONDITION", "%s: out of memory", fn);
    }
    V muscles = NIL, r;
    GC_PROTECT(muscles);
    muscles = lisp_make_vector(0, NIL);
    r = bind_wrap_solid(&m, name, muscles);
    GC_UNPROTECT(1);
    return r;
}
