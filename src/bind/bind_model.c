/* bind_model — save-model and load-model: a solid with its parts, rings, named faces,
 * joints and pose written as one readable Lisp form, and read back identical. Doubles are
 * written in the shortest text that reads back to the same double; muscle functions are
 * saved by name. */
#include "bind/bind_types.h"
#include "geom/atomic.h"
#include "geom/topology.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const role_names[] = { "PLATE", "CONTROL", "CONNECTION", "JOINT" };

static void put_string(StrBuf *b, const char *s)
{
    sb_putc(b, '"');
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') sb_putc(b, '\\');
        sb_putc(b, *s);
    }
    sb_putc(b, '"');
}

/* The name a muscle function is saved by, or NULL (then the caller signals). */
static const char *muscle_name(V muscle)
{
    if (IS_SYMBOL(muscle)) return STR(SYM(muscle)->name)->data;
    return NULL;
}

DEFUN("SAVE-MODEL", save_model, 2, 2, "(solid path)",
      "Write SOLID with its parts, rings, joints and pose to PATH as one Lisp form that\n"
      "LOAD-MODEL reads back identical (coordinates in the shortest text that reads back to\n"
      "the same double). Muscle functions are saved by name, so they must be given as symbols\n"
      "naming functions. The file is written atomically. Returns PATH.")
{
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    const char *path = bind_path(self->name, argv[1]);
    const Model *m = &s->m;
    for (int j = 0; j < m->njoints; j++) {
        V mu = VEC(s->muscles)->items[j];
        if (!NILP(mu) && !muscle_name(mu))
            lisp_error("GEOMETRY-ERROR", "%s: the muscle function of joint %s is not a symbol, so it cannot be saved by name", self->name, m->joints[j].name);
    }
    StrBuf b;
    sb_init(&b);
    sb_puts(&b, "(:dessin-model 1\n :name ");
    put_string(&b, s->name);
    sb_puts(&b, "\n :rest (");
    for (int v = 0; v < m->mesh.nv; v++) { if (v) sb_putc(&b, ' '); bind_put_point(&b, m->rest + 3 * v); }
    sb_puts(&b, ")\n :posed (");
    for (int v = 0; v < m->mesh.nv; v++) { if (v) sb_putc(&b, ' '); bind_put_point(&b, m->mesh.xyz + 3 * v); }
    sb_puts(&b, ")\n :faces (");
    for (int f = 0; f < m->mesh.nf; f++) {
        sb_puts(&b, f ? " (" : "(");
        for (int k = 0; k < MESH_DEGREE(&m->mesh, f); k++) sb_printf(&b, k ? " %d" : "%d", MESH_FACE(&m->mesh, f)[k]);
        sb_putc(&b, ')');
    }
    sb_puts(&b, ")\n :vertex-parts (");
    for (int v = 0; v < m->mesh.nv; v++) sb_printf(&b, v ? " %d" : "%d", m->mesh.vpart ? m->mesh.vpart[v] : 0);
    sb_puts(&b, ")\n :parts (");
    for (int i = 0; i < m->nparts; i++) {
        sb_puts(&b, i ? " (" : "(");
        put_string(&b, m->parts[i].name);
        sb_printf(&b, " %d)", m->parts[i].joint);
    }
    sb_puts(&b, ")\n :rings (");
    for (int i = 0; i < m->nrings; i++) {
        const Ring *r = &m->rings[i];
        sb_printf(&b, "%s(:%s %d %d (", i ? " " : "", role_names[r->role], r->owner, r->seq);
        for (int k = 0; k < r->n; k++) sb_printf(&b, k ? " %d" : "%d", r->v[k]);
        sb_puts(&b, "))");
    }
    sb_puts(&b, ")\n :named (");
    for (int i = 0; i < m->nnamed; i++) {
        sb_puts(&b, i ? " (" : "(");
        put_string(&b, m->named[i].name);
        sb_printf(&b, " %d)", m->named[i].face);
    }
    sb_puts(&b, ")\n :joints (");
    for (int j = 0; j < m->njoints; j++) {
        const Joint *J = &m->joints[j];
        sb_puts(&b, j ? "\n  (" : "(");
        put_string(&b, J->name);
        sb_printf(&b, " %d %d %d %d %d ", J->ring, J->parent_part, J->child_part, J->parent_ring, J->child_ring);
        bind_put_point(&b, J->pivot);
        sb_putc(&b, ' ');
        bind_put_double(&b, J->coefficient);
        sb_printf(&b, " %d (", J->axes);
        for (int a = 0; a < 3; a++) {
            sb_puts(&b, a ? " (" : "(");
            bind_put_double(&b, J->limits[a][0]);
            sb_putc(&b, ' ');
            bind_put_double(&b, J->limits[a][1]);
            sb_putc(&b, ')');
        }
        sb_puts(&b, ") ");
        bind_put_point(&b, J->angle);
        sb_printf(&b, " %d %d ", J->volume_level, s->level_given ? s->level_given[j] : 0);
        V mu = VEC(s->muscles)->items[j];
        if (NILP(mu)) sb_puts(&b, "nil");
        else lisp_print_to(&b, mu, 1);
        sb_putc(&b, ')');
    }
    sb_puts(&b, "))\n");
    AtomicFile af;
    int rc = atomic_open(&af, path, self->name);
    if (rc == 0) {
        rc = atomic_write(&af, b.data, b.len, self->name);
        if (rc) atomic_abort(&af);
        else rc = atomic_commit(&af, self->name);
    }
    sb_free(&b);
    if (rc) bind_geom_error(self->name, rc);
    return argv[1];
}

/* ----- reading ------------------------------------------------------------------------------ */

static const char *load_path;   /* for messages while reading */

_Noreturn static void bad(const char *what)
{
    lisp_error("FILE-ERROR", "LOAD-MODEL: %s: not a saved model (%s)", load_path, what);
}

static V plist_get(V form, const char *key)
{
    V k = lisp_keyword(key);
    for (V p = CDR(CDR(form)); IS_CONS(p) && IS_CONS(CDR(p)); p = CDR(CDR(p)))
        if (CAR(p) == k) return CAR(CDR(p));
    bad(key);
}

static int get_int(V v, const char *what, int lo, int hi)
{
    if (!IS_FIXNUM(v) || FIXNUM_VAL(v) < lo || FIXNUM_VAL(v) > hi) bad(what);
    return (int)FIXNUM_VAL(v);
}

static double get_real(V v, const char *what)
{
    if (!lisp_is_real(v)) bad(what);
    double d = lisp_to_double(v);
    if (!isfinite(d)) bad(what);
    return d;
}

static void get_point(V v, const char *what, double *p)
{
    for (int i = 0; i < 3; i++) {
        if (!IS_CONS(v)) bad(what);
        p[i] = get_real(CAR(v), what);
        v = CDR(v);
    }
    if (!NILP(v)) bad(what);
}

static intptr_t get_len(V v, const char *what)
{
    intptr_t n = lisp_list_length(v);
    if (n < 0 || n > (1 << 28)) bad(what);
    return n;
}

static char *get_string(V v, const char *what)
{
    if (!IS_STRING(v)) bad(what);
    char *s = strdup(STR(v)->data);
    if (!s) lisp_error("STORAGE-CONDITION", "LOAD-MODEL: out of memory");
    return s;
}

/* Fills m (zeroed, on the cleanup stack, so that a signal part-way frees what was built)
 * from the form. *given_out gets scratch memory of one byte per joint, 1 where the joint's
 * volume level was given; *muscles_out (rooted) the muscles. */
static void build_model(V form, Model *m, unsigned char **given_out, V *muscles_out)
{
    V rest = plist_get(form, "REST"), posed = plist_get(form, "POSED"), faces = plist_get(form, "FACES");
    V vparts = plist_get(form, "VERTEX-PARTS"), parts = plist_get(form, "PARTS");
    V rings = plist_get(form, "RINGS"), named = plist_get(form, "NAMED"), joints = plist_get(form, "JOINTS");
    int nv = (int)get_len(rest, "REST");
    if (get_len(posed, "POSED") != nv || get_len(vparts, "VERTEX-PARTS") != nv) bad("vertex counts");
    int nf = (int)get_len(faces, "FACES");
    int np = (int)get_len(parts, "PARTS"), nr = (int)get_len(rings, "RINGS");
    int nn = (int)get_len(named, "NAMED"), nj = (int)get_len(joints, "JOINTS");
    size_t corners = 0;
    for (V f = faces; IS_CONS(f); f = CDR(f)) corners += (size_t)get_len(CAR(f), "FACES");
    if (corners > INT_MAX) bad("FACES");
    int rc = model_alloc(m, nv, nf, (int)corners);
    m->parts = calloc((size_t)(np ? np : 1), sizeof(Part));
    m->rings = calloc((size_t)(nr ? nr : 1), sizeof(Ring));
    m->named = calloc((size_t)(nn ? nn : 1), sizeof(NamedFace));
    m->joints = calloc((size_t)(nj ? nj : 1), sizeof(Joint));
    if (rc || !m->parts || !m->rings || !m->named || !m->joints)
        lisp_error("STORAGE-CONDITION", "LOAD-MODEL: out of memory");
    unsigned char *given = *given_out = lisp_cleanup_alloc((size_t)nj, "LOAD-MODEL");
    int i = 0;
    for (V p = rest; IS_CONS(p); p = CDR(p), i++) get_point(CAR(p), "REST", m->rest + 3 * i);
    i = 0;
    for (V p = posed; IS_CONS(p); p = CDR(p), i++) get_point(CAR(p), "POSED", m->mesh.xyz + 3 * i);
    i = 0;
    for (V p = vparts; IS_CONS(p); p = CDR(p), i++) m->mesh.vpart[i] = get_int(CAR(p), "VERTEX-PARTS", -nj, np - 1);   /* -1 - j: joint j's ring */
    size_t c = 0;
    i = 0;
    for (V f = faces; IS_CONS(f); f = CDR(f), i++) {
        m->mesh.fstart[i] = (int)c;
        for (V k = CAR(f); IS_CONS(k); k = CDR(k)) m->mesh.fv[c++] = get_int(CAR(k), "FACES", 0, nv - 1);
    }
    m->mesh.fstart[nf] = (int)c;
    m->nparts = np;
    i = 0;
    for (V p = parts; IS_CONS(p); p = CDR(p), i++) {
        V e = CAR(p);
        if (get_len(e, "PARTS") != 2) bad("PARTS");
        m->parts[i].name = get_string(CAR(e), "PARTS");
        m->parts[i].joint = get_int(CAR(CDR(e)), "PARTS", -1, nj - 1);
    }
    m->nrings = nr;
    i = 0;
    for (V p = rings; IS_CONS(p); p = CDR(p), i++) {
        V e = CAR(p);
        if (get_len(e, "RINGS") != 4) bad("RINGS");
        int role = -1;
        for (int k = 0; k < 4; k++) if (CAR(e) == lisp_keyword(role_names[k])) role = k;
        if (role < 0) bad("ring role");
        Ring *r = &m->rings[i];
        r->role = role;
        r->owner = get_int(CAR(CDR(e)), "RINGS", -1, 1 << 28);
        r->seq = get_int(CAR(CDR(CDR(e))), "RINGS", -1, 1 << 28);
        V vs = CAR(CDR(CDR(CDR(e))));
        r->n = (int)get_len(vs, "RINGS");
        r->v = malloc(sizeof(int) * (size_t)(r->n ? r->n : 1));
        if (!r->v) lisp_error("STORAGE-CONDITION", "LOAD-MODEL: out of memory");
        int k = 0;
        for (V q = vs; IS_CONS(q); q = CDR(q)) r->v[k++] = get_int(CAR(q), "RINGS", 0, nv - 1);
    }
    m->nnamed = nn;
    i = 0;
    for (V p = named; IS_CONS(p); p = CDR(p), i++) {
        V e = CAR(p);
        if (get_len(e, "NAMED") != 2) bad("NAMED");
        m->named[i].name = get_string(CAR(e), "NAMED");
        m->named[i].face = get_int(CAR(CDR(e)), "NAMED", 0, nf - 1);
    }
    m->njoints = nj;
    V muscles = *muscles_out = lisp_make_vector((size_t)nj, NIL);
    i = 0;
    for (V p = joints; IS_CONS(p); p = CDR(p), i++) {
        V e = CAR(p);
        if (get_len(e, "JOINTS") != 14) bad("JOINTS");
        V f[14];
        int k = 0;
        for (V q = e; IS_CONS(q); q = CDR(q)) f[k++] = CAR(q);
        Joint *J = &m->joints[i];
        J->name = get_string(f[0], "joint name");
        J->ring = get_int(f[1], "joint ring", -1, nr - 1);
        J->parent_part = get_int(f[2], "joint parent", -1, np - 1);
        J->child_part = get_int(f[3], "joint child", -1, np - 1);
        J->parent_ring = get_int(f[4], "joint parent ring", -1, nr - 1);
        J->child_ring = get_int(f[5], "joint child ring", -1, nr - 1);
        get_point(f[6], "joint pivot", J->pivot);
        J->coefficient = get_real(f[7], "joint coefficient");
        J->axes = get_int(f[8], "joint axes", 0, 7);
        V lim = f[9];
        if (get_len(lim, "joint limits") != 3) bad("joint limits");
        for (int a = 0; a < 3; a++, lim = CDR(lim)) {
            V pair = CAR(lim);
            if (get_len(pair, "joint limits") != 2) bad("joint limits");
            J->limits[a][0] = get_real(CAR(pair), "joint limits");
            J->limits[a][1] = get_real(CAR(CDR(pair)), "joint limits");
        }
        get_point(f[10], "joint angles", J->angle);
        J->volume_level = get_int(f[11], "joint volume level", 0, POSE_MAX_VOLUME_LEVEL);
        given[i] = (unsigned char)get_int(f[12], "joint volume level", 0, 1);
        J->muscle = -1;
        if (!NILP(f[13]) && !IS_SYMBOL(f[13])) bad("joint muscle");
        VEC(muscles)->items[i] = f[13];
    }
    /* the mesh must be a closed oriented manifold, as every solid is */
    MeshCheck chk;
    if (mesh_check(&m->mesh, &chk) || !mesh_check_ok(&chk)) bad("the polyhedron is not closed and oriented");
}

DEFUN("LOAD-MODEL", load_model, 1, 1, "(path)",
      "Read a solid written by SAVE-MODEL: the same vertices, faces, parts, rings, joints,\n"
      "pose and muscle function names. A file that is not such a form is a file-error.")
{
    const char *path = bind_path(self->name, argv[0]);
    FILE *f = fopen(path, "rb");
    if (!f) lisp_error("FILE-ERROR", "%s: cannot open %s", self->name, path);
    StrBuf b;
    sb_init(&b);
    char chunk[65536];
    size_t n;
    while ((n = fread(chunk, 1, sizeof chunk, f)) > 0) sb_write(&b, chunk, n);
    int err = ferror(f);
    fclose(f);
    if (err) { sb_free(&b); lisp_error("FILE-ERROR", "%s: cannot read %s", self->name, path); }
    V text = lisp_make_string(b.data ? b.data : "", b.len);
    sb_free(&b);
    GC_PROTECT(text);
    V form = NIL, cond = NIL;
    GC_PROTECT2(form, cond);
    load_path = path;
    /* a reader error says "string:LINE:COL": say which file and which builtin instead */
    if (lisp_funcall_catching(lisp_intern("READ-FROM-STRING"), 1, &text, &form, &cond))
        bad(STR(lisp_condition_message(cond))->data);
    if (!IS_CONS(form) || CAR(form) != lisp_keyword("DESSIN-MODEL") || !IS_CONS(CDR(form)) ||
        CAR(CDR(form)) != MAKE_FIXNUM(1))
        bad("no (:dessin-model 1 ...) form");
    V name = plist_get(form, "NAME");
    if (!IS_STRING(name)) bad("NAME");
    /* the model under construction is on the cleanup stack so a signal frees nothing twice
     * and leaks nothing: its release is model_free */
    Model *m = bind_model_scratch(self->name);
    unsigned char *given = NULL;
    V muscles = NIL;
    GC_PROTECT(muscles);
    build_model(form, m, &given, &muscles);
    Model done = *m;
    memset(m, 0, sizeof *m);
    V r = bind_wrap_solid(&done, STR(name)->data, muscles);
    SolidObj *s = OPAQUE_DATA(r);
    if (s->level_given) memcpy(s->level_given, given, (size_t)done.njoints);
    GC_UNPROTECT(4);
    return r;
}

void init_bind_model(void)
{
    REGISTER(save_model);
    REGISTER(load_model);
}
