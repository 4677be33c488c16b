/* bind_solid — the solid builtins (README "Modelling", "Subdivision"): skin, null-solid, glue, connection,
 * subdivide, and the solid-* queries. Construction returns new solids; inputs are untouched. */
#include "bind/bind_types.h"
#include "bind/bind_init.h"
#include "geom/measure.h"
#include "geom/model.h"
#include "geom/skin.h"
#include "geom/glue.h"
#include "geom/selfcross.h"
#include "geom/subdiv.h"

#include <ctype.h>
#include <math.h>

#include <stdio.h>

#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* A NAME argument as a malloc'd copy; DFLT when it is absent or NIL. */
static char *name_arg(const char *fn, V v, const char *dflt)
{
    if (v != UNBOUND && !NILP(v)) return bind_name(fn, "NAME", v);
    char *copy = strdup(dflt);
    if (!copy) lisp_error("STORAGE-CONDITION", "%s: out of memory", fn);
    return copy;
}

DEFUN("SKIN", skin, 1, -1, "(plates &key name (caps t) (align t))",
      "Return the cylinder-like solid skinned through PLATES (a list of at least two plates)\n"
      "in order: quads between plates of equal size, a band of quads and triangles matched by\n"
      "arc length between plates of different sizes. With ALIGN each plate starts at the\n"
      "vertex of least twist and plates winding against the skin direction are reversed.\n"
      "With CAPS the first and last plates close the ends as the faces :start and :end (its\n"
      "connection faces). The solid has one part, NAME (default \"solid\"); every plate leaves a\n"
      "ring in it, control plates as control rings.")
{
    V kv[3];
    lisp_keys(self, argc, argv, 1, kv);
    intptr_t np = lisp_list_length(argv[0]);
    if (np < 0) lisp_type_error(self->name, "PLATES", argv[0], "LIST of plates");
    if (np < 2) lisp_error("GEOMETRY-ERROR", "%s: PLATES has %ld plates; skinning needs at least 2", self->name, (long)np);
    for (V p = argv[0]; IS_CONS(p); p = CDR(p))
        if (!IS_OPAQUE_OF(CAR(p), &plate_type)) lisp_type_error(self->name, "PLATES", CAR(p), "PLATE");
    char *name = name_arg(self->name, kv[0], "solid");
    const Plate **plates = malloc(sizeof *plates * (size_t)np);
    if (!plates) { free(name); lisp_error("STORAGE-CONDITION", "%s: out of memory", self->name); }
    int i = 0;
    for (V p = argv[0]; IS_CONS(p); p = CDR(p)) plates[i++] = OPAQUE_DATA(CAR(p));
    Model m;
    int rc = skin((const Plate *const *)plates, (int)np, name, bind_flag(kv[1], 1), bind_flag(kv[2], 1), &m);
    free(plates);
    if (rc) { free(name); bind_geom_error(self->name, rc); }
    V muscles = NIL, r;
    GC_PROTECT(muscles);
    muscles = lisp_make_vector(0, NIL);   /* a skinned solid has no joints */
    r = bind_wrap_solid(&m, name, muscles);
    GC_UNPROTECT(1);
    free(name);
    return r;
}


/* The bit of one axis of NULL-SOLID's :axes. */
static int allowed_axis(const char *fn, V v)
{
    int k = bind_axis_keyword(v);
    if (k < 0) lisp_type_error(fn, "AXES", v, "axis :X, :Y or :Z");
    return 1 << k;
}

DEFUN("NULL-SOLID", null_solid, 1, -1,
      "(plate &key name pivot (coefficient 0.5) muscle axes limits volume-level (muscle-scale 1))",
      "Return the joint solid on PLATE: a zero-thickness polyhedron of two faces (:start\n"
      "and :end) on one ring, carrying a joint named NAME. PIVOT is the rotation origin\n"
      "(default the plate's centroid); the ring turns by COEFFICIENT times the joint angle;\n"
      "MUSCLE is a function of (axis degrees) returning a property list (:parent-shift m1\n"
      ":child-shift m2 :parent-scale s1 :child-scale s2 :pivot-shift (dx dy dz) :coefficient c):\n"
      "the shifts move the connection plates along their parts, the scales grow them, the pivot\n"
      "shift moves the point the joint turns about, and c turns the ring by c times this axis's\n"
      "angle instead of COEFFICIENT (see the README's Posing); AXES a list of the allowed axes\n"
      "(:x :y :z; default all); LIMITS a list of (axis min max) in degrees; VOLUME-LEVEL K\n"
      "holds the volume of the joint region after K subdivision steps (default\n"
      "*volume-level*, read when the solid is posed). A joint keeps its region's volume only\n"
      "if a control plate lies on at least one side of it. MUSCLE-SCALE, a positive real,\n"
      "multiplies the lengths the muscle gives (its shifts), so that one muscle function\n"
      "serves figures of any size; scaling the solid scales it too.")
{
    V kv[8];
    lisp_keys(self, argc, argv, 1, kv);
    const Plate *p = bind_plate_arg(self->name, "PLATE", argv[0]);
    JointSpec spec;
    null_solid_defaults(&spec);
    if (kv[1] != UNBOUND && !NILP(kv[1])) { bind_point(self->name, "PIVOT", kv[1], spec.pivot); spec.has_pivot = 1; }
    if (kv[2] != UNBOUND) spec.coefficient = bind_real(self->name, "COEFFICIENT", kv[2]);
    if (kv[3] != UNBOUND && !NILP(kv[3]) && !IS_FUNCTION(kv[3]) && !IS_SYMBOL(kv[3]))
        lisp_type_error(self->name, "MUSCLE", kv[3], "FUNCTION or SYMBOL");
    if (kv[4] != UNBOUND && !NILP(kv[4])) {
        V axes = kv[4];
        if (IS_SYMBOL(axes)) spec.axes = allowed_axis(self->name, axes);   /* one axis given alone */
        else {
            if (lisp_list_length(axes) < 0) lisp_type_error(self->name, "AXES", axes, "LIST of :X :Y :Z");
            spec.axes = 0;
            for (V a = axes; IS_CONS(a); a = CDR(a)) spec.axes |= allowed_axis(self->name, CAR(a));
        }
    }
    if (kv[5] != UNBOUND && !NILP(kv[5])) {
        if (lisp_list_length(kv[5]) < 0) lisp_type_error(self->name, "LIMITS", kv[5], "LIST of (axis min max)");
        for (V l = kv[5]; IS_CONS(l); l = CDR(l)) {
            V e = CAR(l);
            if (lisp_list_length(e) != 3) lisp_type_error(self->name, "LIMITS", e, "(axis min max)");
            int k = bind_axis_keyword(CAR(e));
            if (k < 0) lisp_type_error(self->name, "LIMITS", CAR(e), "axis :X, :Y or :Z");
            double lo = bind_real(self->name, "LIMITS", CAR(CDR(e)));
            double hi = bind_real(self->name, "LIMITS", CAR(CDR(CDR(e))));
            if (lo > hi) lisp_error("GEOMETRY-ERROR", "%s: LIMITS for an axis has min %g above max %g", self->name, lo, hi);
            spec.limits[k][0] = lo;
            spec.limits[k][1] = hi;
        }
    }
    if (kv[7] != UNBOUND) {
        spec.muscle_scale = bind_real(self->name, "MUSCLE-SCALE", kv[7]);
        if (!(spec.muscle_scale > 0) || !isfinite(spec.muscle_scale))
            lisp_type_error(self->name, "MUSCLE-SCALE", kv[7], "(REAL (0))");
    }
    spec.level_given = kv[6] != UNBOUND && !NILP(kv[6]);
    if (spec.level_given) spec.volume_level = bind_count(self->name, "VOLUME-LEVEL", kv[6], POSE_MAX_VOLUME_LEVEL);
    char *name = name_arg(self->name, kv[0], "joint");
    spec.name = name;
    Model m;
    int rc = null_solid(p, &spec, &m);
    if (rc) { free(name); bind_geom_error(self->name, rc); }
    V muscles = NIL, r;
    GC_PROTECT(muscles);
    muscles = lisp_make_vector(1, kv[3] == UNBOUND ? NIL : kv[3]);
    r = bind_wrap_solid(&m, name, muscles);
    GC_UNPROTECT(1);
    free(name);
    return r;
}

DEFUN("GLUE", glue, 2, -1, "(a b &rest more &key at)",
      "Return one solid joining A, B and MORE in order: A's :end face (or the face named AT)\n"
      "to B's :start, B's :end to the next solid's :start, and so on. Both faces go and each\n"
      "vertex of one loop is joined to its partner on the other by a band of quads (the\n"
      "cyclic offset of least summed squared distance); when the loops differ in size the\n"
      "trunk-side loop is resampled to match. Gluing through a null solid leaves its ring\n"
      "as a joint between the two parts, the later solid's parts its children.")
{
    int n = 0;
    V at = UNBOUND;
    for (int i = 0; i < argc; i++) {
        if (argv[i] == lisp_keyword("AT")) {
            if (i + 1 >= argc) lisp_error("PROGRAM-ERROR", "%s: :AT needs a value", self->name);
            at = argv[++i];
            continue;
        }
        if (IS_SYMBOL(argv[i]) && (SYM(argv[i])->h.flags & SYM_KEYWORD))
            lisp_error("PROGRAM-ERROR", "%s: unknown keyword %s", self->name, STR(SYM(argv[i])->name)->data);
        bind_solid_arg(self->name, n == 0 ? "A" : n == 1 ? "B" : "MORE", argv[i]);
        for (int k = 0, m = 0; k < i; k++) {
            if (argv[k] == lisp_keyword("AT")) { k++; continue; }
            if (argv[k] == argv[i])
                lisp_error("GEOMETRY-ERROR", "%s: solid %d is solid %d again: a solid cannot be glued to itself", self->name, n + 1, m + 1);
            m++;
        }
        n++;
    }
    if (n < 2) lisp_error("PROGRAM-ERROR", "%s: needs at least two solids", self->name);
    char *atname = at == UNBOUND || NILP(at) ? NULL : bind_name(self->name, "AT", at);
    const Model **models = malloc(sizeof *models * (size_t)n);
    const SolidObj **objs = malloc(sizeof *objs * (size_t)n);
    if (!models || !objs) {
        free(models); free(objs); free(atname);
        lisp_error("STORAGE-CONDITION", "%s: out of memory", self->name);
    }
    int k = 0, njoints = 0;
    for (int i = 0; i < argc; i++) {
        if (argv[i] == lisp_keyword("AT")) { i++; continue; }
        objs[k] = OPAQUE_DATA(argv[i]);
        models[k] = &objs[k]->m;
        njoints += models[k]->njoints;
        k++;
    }
    /* faces the glue needs and the solids lack: name the ones they have */
    int posed = 0, lbs = 0;
    for (int i = 0; i < n; i++) {
        const char *want = i == 0 ? (atname ? atname : "end") : "start";
        if (model_find_face(models[i], want) < 0) {
            char what[256];
            snprintf(what, sizeof what, "%s", want);
            free(models); free(atname);
            const SolidObj *o = objs[i];
            free(objs);
            bind_unknown_name(self->name, o, "face", what);
        }
        for (int q = 0; q < models[i]->njoints; q++)
            for (int a = 0; a < 3; a++) posed |= models[i]->joints[q].angle[a] != 0;
        lbs |= objs[i]->lbs_posed;
    }
    Model m;
    int rc = glue(models, n, atname, &m);
    free(atname);
    if (rc) { free(models); free(objs); bind_geom_error(self->name, rc); }
    /* the joints were concatenated in argument order: so are their muscles */
    V muscles = NIL, r = NIL;
    GC_PROTECT2(muscles, r);
    muscles = lisp_make_vector((size_t)njoints, NIL);
    int j = 0;
    for (int i = 0; i < n; i++)
        for (int q = 0; q < models[i]->njoints; q++, j++)
            VEC(muscles)->items[j] = VEC(objs[i]->muscles)->items[q];
    r = bind_wrap_solid(&m, objs[0]->name, muscles);
    SolidObj *s = OPAQUE_DATA(r);
    /* joints this glue completed (a part now on each side) that no control plate serves */
    char *warn = lisp_cleanup_alloc((size_t)(njoints ? njoints : 1), self->name);
    j = 0;
    for (int i = 0; i < n; i++)
        for (int q = 0; q < models[i]->njoints; q++, j++) {
            const Joint *before = &models[i]->joints[q], *after = &s->m.joints[j];
            int ncontrol = 0;
            warn[j] = (before->parent_part < 0 || before->child_part < 0)
                && after->parent_part >= 0 && after->child_part >= 0
                && joint_region_rings(&s->m, j, NULL, NULL, &ncontrol) == 0 && ncontrol == 0;
        }
    free(models);
    free(objs);
    /* posed solids were put together at their rest positions: pose the whole for its angles,
     * so that the new parts follow the joints they now hang below */
    if (posed) { bind_repose(self->name, s, lbs); bind_count_solid(r); }
    for (j = 0; j < njoints; j++) {
        if (!warn[j]) continue;
        V args[2] = { NIL, NIL };
        GC_PROTECT2(args[0], args[1]);
        args[0] = lisp_make_cstring("joint ~a keeps no volume: no control plate serves it");
        args[1] = lisp_make_cstring(s->m.joints[j].name);
        lisp_funcall(lisp_intern("WARN"), 2, args);
        GC_UNPROTECT(2);
    }
    GC_UNPROTECT(2);
    return r;
}

DEFUN("CONNECTION", connection, 2, -1, "(solid faces &key name)",
      "Return a new solid in which the faces FACES of SOLID (a list of face indices forming\n"
      "a disk) are one face named NAME (default \"connection\"), to be glued like :end. This is\n"
      "how a chest gets its shoulder and neck connection faces.")
{
    V kv[1];
    lisp_keys(self, argc, argv, 2, kv);
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    intptr_t nf = lisp_list_length(argv[1]);
    if (nf < 1) lisp_type_error(self->name, "FACES", argv[1], "non-empty LIST of face indices");
    for (V l = argv[1]; IS_CONS(l); l = CDR(l)) {
        if (!IS_FIXNUM(CAR(l)) || FIXNUM_VAL(CAR(l)) < 0 || FIXNUM_VAL(CAR(l)) >= s->m.mesh.nf)
            lisp_type_error(self->name, "FACES", CAR(l), "face index of the solid");
    }
    char *name = name_arg(self->name, kv[0], "connection");
    int *faces = malloc(sizeof(int) * (size_t)nf);
    if (!faces) { free(name); lisp_error("STORAGE-CONDITION", "%s: out of memory", self->name); }
    int i = 0;
    for (V l = argv[1]; IS_CONS(l); l = CDR(l)) faces[i++] = (int)FIXNUM_VAL(CAR(l));
    Model m;
    int rc = connection(&s->m, faces, (int)nf, name, &m);
    free(faces);
    free(name);
    if (rc) bind_geom_error(self->name, rc);
    return bind_wrap_solid_like(&m, s);
}

DEFUN("SUBDIVIDE", subdivide, 1, -1, "(solid &optional (levels 1) &key (scheme :doo-sabin))",
      "Return a new solid: LEVELS steps of Doo-Sabin refinement of SOLID's posed polyhedron\n"
      "(SCHEME :catmull-clark for the bicubic scheme). Each face of degree n gives new\n"
      "vertices v'_i = sum_j W_ij v_j, W_ii = (n+5)/4n, W_ij = (3 + 2cos(2pi(i-j)/n))/4n, and\n"
      "F-, E- and V-faces; V' = 2E, E' = 4E, F' = F + E + V. New vertices keep their part.\n"
      "The result has SOLID's parts but no joints, rings or connection faces. Boundaries and\n"
      "non-manifold edges are a geometry-error; a result over *max-faces* faces is refused\n"
      "with a storage-condition before any memory is taken.")
{
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    int levels = 1, first_key = 1;
    if (argc >= 2 && !(IS_SYMBOL(argv[1]) && (SYM(argv[1])->h.flags & SYM_KEYWORD))) {
        levels = bind_count(self->name, "LEVELS", argv[1], 64);
        first_key = 2;
    }
    V kv[1];
    lisp_keys(self, argc, argv, first_key, kv);
    int scheme = SUBDIV_DOO_SABIN;
    if (kv[0] != UNBOUND) {
        /* the schemes of the table (subdiv.h), each the keyword of its name in upper case */
        char key[64], expected[512] = "(MEMBER";
        for (scheme = 0; scheme < subdiv_nschemes; scheme++) {
            const char *name = subdiv_schemes[scheme]->name;
            size_t k = 0;
            for (; name[k] && k + 1 < sizeof key; k++) key[k] = (char)toupper((unsigned char)name[k]);
            key[k] = 0;
            if (kv[0] == lisp_keyword(key)) break;
        }
        if (scheme == subdiv_nschemes) {
            for (int i = 0; i < subdiv_nschemes; i++)
                for (const char *c = subdiv_schemes[i]->name, *sp = " :"; *c; c++, sp = "")
                    snprintf(expected + strlen(expected), sizeof expected - strlen(expected), "%s%c",
                             sp, toupper((unsigned char)*c));
            lisp_type_error(self->name, "SCHEME", kv[0], strcat(expected, ")"));
        }
    }
    long long max_faces = bind_max_faces(self->name);
    /* made before the mesh, which nothing would free if this signalled */
    const char *const *names = bind_part_names(self->name, s);
    /* about 52 bytes per output face (rest positions included); each step multiplies the
     * faces by about 4 */
    double guess = 52.0 * s->m.mesh.nf * pow(4.0, levels);
    bind_make_room(guess > 1e15 ? (size_t)1e15 : (size_t)guess);
    Mesh out;
    BIND_CHECK(self->name, model_subdivide(&s->m, levels, scheme, max_faces, &out));
    return bind_wrap_mesh(self->name, &out, s->name, names, s->m.nparts);
}

DEFUN("RENAME-FACE", rename_face, 3, 3, "(solid old new)",
      "Return a new solid in which SOLID's connection face named OLD is named NEW. GLUE joins\n"
      "A's :end (or :at) face to B's :start, so renaming lets any face of B be the one glued:\n"
      "e.g. a pelvis skinned from side to side gets its top face renamed to \"start\".")
{
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    const char *old = bind_name_text(self->name, "OLD", argv[1]);
    const char *new_text = bind_name_text(self->name, "NEW", argv[2]);
    int from = model_find_face(&s->m, old), clash = model_find_face(&s->m, new_text);
    if (from < 0)
        bind_unknown_name(self->name, s, "face", old);
    if (clash >= 0 && clash != from)
        lisp_error("GEOMETRY-ERROR", "%s: %s already has a face named %s", self->name, s->name, new_text);
    char *nw = bind_name(self->name, "NEW", argv[2]);
    Model m;
    int rc = model_rename_face(&s->m, old, nw, &m);
    free(nw);
    if (rc) bind_geom_error(self->name, rc);
    return bind_wrap_solid_like(&m, s);
}

/* ----- queries ------------------------------------------------------------------------------ */

typedef struct NameArray { char *const *names; size_t stride; } NameArray;

static V name_item(const void *ctx, int i)
{
    const NameArray *a = ctx;
    return lisp_make_cstring(*(char *const *)((const char *)a->names + a->stride * (size_t)i));
}

/* The strings names[0], names[stride], ... (n of them): the name fields of an array of structs. */
static V name_list(int n, char *const *names, size_t stride)
{
    NameArray a = { names, stride };
    return bind_list(n, name_item, &a);
}

DEFUN("SOLID-PARTS", solid_parts, 1, 1, "(solid)",
      "Return the names of SOLID's parts, trunk first, as strings (a symbol given as a name\n"
      "gives its name in lower case).")
{
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    if (s->m.nparts == 0) return NIL;
    return name_list(s->m.nparts, &s->m.parts[0].name, sizeof(Part));
}

DEFUN("SOLID-JOINTS", solid_joints, 1, 1, "(solid)",
      "Return the names of SOLID's joints, in the order they were glued, as strings.")
{
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    if (s->m.njoints == 0) return NIL;
    return name_list(s->m.njoints, &s->m.joints[0].name, sizeof(Joint));
}

DEFUN("SOLID-FACE-NAMES", solid_face_names, 1, 1, "(solid)",
      "Return the names of SOLID's connection faces still free (e.g. \"start\" \"end\").")
{
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    if (s->m.nnamed == 0) return NIL;
    return name_list(s->m.nnamed, &s->m.named[0].name, sizeof(NamedFace));
}

DEFUN("SOLID-VERTEX-COUNT", solid_vertex_count, 1, 1, "(solid)", "Return the number of SOLID's vertices.")
{
    return MAKE_FIXNUM(bind_solid_arg(self->name, "SOLID", argv[0])->m.mesh.nv);
}

DEFUN("SOLID-FACE-COUNT", solid_face_count, 1, 1, "(solid)", "Return the number of SOLID's faces.")
{
    return MAKE_FIXNUM(bind_solid_arg(self->name, "SOLID", argv[0])->m.mesh.nf);
}

DEFUN("SOLID-EULER", solid_euler, 1, 1, "(solid)",
      "Return SOLID's Euler characteristic V - E + F (2 for a closed solid without holes).")
{
    int e;
    BIND_CHECK(self->name, mesh_euler(&bind_solid_arg(self->name, "SOLID", argv[0])->m.mesh, &e));
    return MAKE_FIXNUM(e);
}

DEFUN("SOLID-EDGE-COUNT", solid_edge_count, 1, 1, "(solid)", "Return the number of SOLID's edges.")
{
    const Mesh *m = &bind_solid_arg(self->name, "SOLID", argv[0])->m.mesh;
    int e;
    BIND_CHECK(self->name, mesh_euler(m, &e));
    return MAKE_FIXNUM(m->nv + m->nf - e);
}

DEFUN("SOLID-VERTICES", solid_vertices, 1, 1, "(solid)",
      "Return SOLID's posed vertices as a list of points (x y z), in vertex-index order.")
{
    const Mesh *m = &bind_solid_arg(self->name, "SOLID", argv[0])->m.mesh;
    return bind_point_list(m->xyz, m->nv);
}

static V face_item(const void *mesh, int f)
{
    const Mesh *m = mesh;
    return bind_index_list(MESH_FACE(m, f), MESH_DEGREE(m, f));
}

DEFUN("SOLID-FACES", solid_faces, 1, 1, "(solid)",
      "Return SOLID's faces as lists of vertex indices, each counter-clockwise seen from outside.")
{
    const Mesh *m = &bind_solid_arg(self->name, "SOLID", argv[0])->m.mesh;
    return bind_list(m->nf, face_item, m);
}

DEFUN("SOLID-VOLUME", solid_volume, 1, 1, "(solid)",
      "Return the signed volume of SOLID's posed polyhedron, face by face from each face's\n"
      "centroid c: the sum of det(c, v_i, v_i+1) / 6 (exact for planar faces).")
{
    return lisp_make_double(mesh_volume(&bind_solid_arg(self->name, "SOLID", argv[0])->m.mesh));
}

DEFUN("SOLID-AREA", solid_area, 1, 1, "(solid)",
      "Return the surface area of SOLID's posed polyhedron: the sum over faces and edges of\n"
      "|(v_i - c) x (v_i+1 - c)| / 2, c the face centroid.")
{
    return lisp_make_double(mesh_area(&bind_solid_arg(self->name, "SOLID", argv[0])->m.mesh));
}

DEFUN("SOLID-CENTROID", solid_centroid, 1, 1, "(solid)",
      "Return the centroid (x y z) of the region SOLID encloses (the vertex mean for a solid\n"
      "of no volume, such as a null solid).")
{
    double c[3];
    mesh_centroid(&bind_solid_arg(self->name, "SOLID", argv[0])->m.mesh, c);
    return bind_make_point(c);
}

DEFUN("SOLID-BOUNDS", solid_bounds, 1, 1, "(solid)",
      "Return the corners ((xmin ymin zmin) (xmax ymax zmax)) of SOLID's bounding box.")
{
    double lo[3], hi[3];
    mesh_bounds(&bind_solid_arg(self->name, "SOLID", argv[0])->m.mesh, lo, hi);
    V a = NIL, b = NIL;
    GC_PROTECT2(a, b);
    a = bind_make_point(lo);
    b = bind_make_point(hi);
    V r = lisp_list(2, a, b);
    GC_UNPROTECT(2);
    return r;
}

DEFUN("FACES-NEAR", faces_near, 3, 3, "(solid point radius)",
      "Return the indices of SOLID's faces that come within RADIUS of POINT, ascending.")
{
    const Mesh *m = &bind_solid_arg(self->name, "SOLID", argv[0])->m.mesh;
    double p[3];
    bind_point(self->name, "POINT", argv[1], p);
    double r = bind_real(self->name, "RADIUS", argv[2]);
    if (r < 0) lisp_error("GEOMETRY-ERROR", "%s: RADIUS must not be negative", self->name);
    int *faces = NULL, n = 0;
    BIND_CHECK(self->name, mesh_faces_near(m, p, r, &faces, &n));
    V list = bind_index_list(faces, n);
    free(faces);
    return list;
}

DEFUN("NEAREST-VERTEX", nearest_vertex, 2, 2, "(solid point)",
      "Return the index of SOLID's vertex nearest POINT (the lowest index on a tie).")
{
    const Mesh *m = &bind_solid_arg(self->name, "SOLID", argv[0])->m.mesh;
    double p[3];
    bind_point(self->name, "POINT", argv[1], p);
    int v = mesh_nearest_vertex(m, p);
    return v < 0 ? NIL : MAKE_FIXNUM(v);
}


/* ----- the subdivided surface: self-crossings and sections ------------------------------------ */

/* S's level-LEVEL surface, scratch (freed when the builtin returns). */
static const Mesh *surface_arg(const char *fn, const SolidObj *s, V level_arg, int dflt)
{
    int level = level_arg == UNBOUND || NILP(level_arg) ? dflt : bind_count(fn, "LEVEL", level_arg, 16);
    long long max_faces = bind_max_faces(fn);
    Model *m = bind_model_scratch(fn);
    BIND_CHECK(fn, model_surface(&s->m, level, max_faces, &m->mesh));
    return &m->mesh;
}

/* The pair (a b) of face indices i in pairs[2i], pairs[2i+1]. */
static V pair_item(const void *pairs, int i)
{
    const int *p = (const int *)pairs + 2 * i;
    return lisp_list(2, MAKE_FIXNUM(p[0]), MAKE_FIXNUM(p[1]));
}

DEFUN("SELF-CROSSINGS", self_crossings, 1, -1, "(solid &key (level 0) list)",
      "Return the number of pairs of triangles of SOLID's surface, subdivided LEVEL times\n"
      "(Doo-Sabin, posed), that share no vertex and pass through each other. Each face of\n"
      "degree n is fanned about its centroid into n triangles. Two triangles cross when each\n"
      "has vertices strictly on both sides of the other's plane and they meet along a segment,\n"
      "not a point; touching (coplanar triangles, a vertex or an edge lying on the other\n"
      "triangle, edges meeting in a point) does not count. The test is exact. With LIST true,\n"
      "return instead the list of the distinct (face-a face-b) pairs of faces of that surface\n"
      "(face-a < face-b, ascending) whose triangles cross, at most the first 1000.")
{
    V kv[2];
    lisp_keys(self, argc, argv, 1, kv);
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    int want_list = bind_flag(kv[1], 0);
    enum { MAX_LISTED = 1000 };
    const Mesh *mesh = surface_arg(self->name, s, kv[0], 0);
    int *pairs = NULL, np = 0;
    if (want_list) pairs = lisp_cleanup_alloc(sizeof(int) * 2 * MAX_LISTED, self->name);
    long long count;
    BIND_CHECK(self->name, mesh_self_crossings(mesh, &count, pairs, MAX_LISTED, &np));
    return want_list ? bind_list(np, pair_item, pairs) : lisp_make_integer(count);
}

typedef struct PartPairCount { int a, b; long long n; } PartPairCount;

static int part_pair_cmp(const void *x, const void *y)
{
    const PartPairCount *p = x, *q = y;
    if (p->n != q->n) return p->n > q->n ? -1 : 1;
    if (p->a != q->a) return p->a < q->a ? -1 : 1;
    return (p->b > q->b) - (p->b < q->b);
}

DEFUN("CROSSING-PARTS", crossing_parts, 1, -1, "(solid &key (level 0))",
      "Return where SOLID's level-LEVEL surface crosses itself, by parts: a list of\n"
      "(part-a part-b count), COUNT the crossing triangle pairs (as SELF-CROSSINGS counts them)\n"
      "between a face of PART-A and a face of PART-B (PART-A first in SOLID-PARTS order; the\n"
      "same part twice for a part crossing itself), most crossings first. A face's part is the\n"
      "part of most of its vertices. NIL when the surface does not cross itself.")
{
    V kv[1];
    lisp_keys(self, argc, argv, 1, kv);
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    int np = s->m.nparts > 0 ? s->m.nparts : 1;
    V list = NIL, item = NIL, name_a = NIL, name_b = NIL;
    GC_PROTECT4(list, item, name_a, name_b);
    long long *counts = lisp_cleanup_alloc(sizeof(long long) * (size_t)np * (size_t)np
                              + sizeof(PartPairCount) * (size_t)np * (size_t)np, self->name);
    PartPairCount *rows = (PartPairCount *)(counts + (size_t)np * (size_t)np);
    const Mesh *mesh = surface_arg(self->name, s, kv[0], 0);
    long long total;
    BIND_CHECK(self->name, mesh_self_crossing_parts(mesh, np, counts, &total));
    int nrows = 0;
    for (int a = 0; a < np; a++)
        for (int b = a; b < np; b++)
            if (counts[(size_t)a * np + b]) rows[nrows++] = (PartPairCount){a, b, counts[(size_t)a * np + b]};
    qsort(rows, (size_t)nrows, sizeof *rows, part_pair_cmp);
    for (int i = nrows - 1; i >= 0; i--) {
        name_a = lisp_make_cstring(s->m.nparts ? s->m.parts[rows[i].a].name : s->name);
        name_b = lisp_make_cstring(s->m.nparts ? s->m.parts[rows[i].b].name : s->name);
        item = lisp_make_integer((intptr_t)rows[i].n);
        item = lisp_list(3, name_a, name_b, item);
        list = lisp_cons(item, list);
    }
    GC_UNPROTECT(4);
    return list;
}

/* The PART argument of the section functions: NIL (every part), a name or a list of names,
 * as a per-part mask in scratch memory; NULL for every part. */
static const unsigned char *part_mask_arg(const char *fn, const SolidObj *s, V v)
{
    if (v == UNBOUND || NILP(v)) return NULL;
    unsigned char *use = lisp_cleanup_alloc((size_t)(s->m.nparts ? s->m.nparts : 1), fn);
    int single = !IS_CONS(v);
    if (!single && lisp_list_length(v) < 0) lisp_type_error(fn, "PART", v, "part name or LIST of part names");
    for (V l = v; single || IS_CONS(l); l = CDR(l)) {
        const char *name = bind_name_text(fn, "PART", single ? v : CAR(l));
        int found = -1;
        for (int p = 0; p < s->m.nparts && found < 0; p++)
            if (strcasecmp(s->m.parts[p].name, name) == 0) found = p;
        if (found < 0) lisp_error("GEOMETRY-ERROR", "%s: %s has no part named %s", fn, s->name, name);
        use[found] = 1;
        if (single) break;
    }
    return use;
}

/* The section of argv[0]'s surface at argv[1] by the keys LEVEL PART AXIS. */
static void section_args(const struct BuiltinSpec *self, int argc, V *argv, Section *sec)
{
    const char *fn = self->name;
    V kv[3];
    lisp_keys(self, argc, argv, 2, kv);
    const SolidObj *s = bind_solid_arg(fn, "SOLID", argv[0]);
    double at = bind_real(fn, "AT", argv[1]);
    int axis = 2;
    if (kv[2] != UNBOUND && (axis = bind_axis_keyword(kv[2])) < 0) lisp_type_error(fn, "AXIS", kv[2], "(MEMBER :X :Y :Z)");
    const unsigned char *mask = part_mask_arg(fn, s, kv[1]);
    const Mesh *mesh = surface_arg(fn, s, kv[0], 2);
    BIND_CHECK(fn, mesh_section(mesh, axis, at, mask, s->m.nparts, sec));
}

DEFUN("SECTION-GIRTH", section_girth, 2, -1, "(solid at &key (level 2) part (axis :z))",
      "Return the girth of SOLID's level-LEVEL surface (Doo-Sabin, posed) in the plane\n"
      "AXIS = AT, as a tape measures it: the perimeter of the convex hull of the points where\n"
      "the surface meets the plane (faces fanned about their centroids). PART, a part name or a\n"
      "list of them, keeps only the faces whose vertices all belong to those parts, so that one\n"
      "thigh is measured apart from the other. 0 when the plane misses the surface. LEVEL 0\n"
      "measures SOLID's own polyhedron (pass a subdivided solid and level 0 to measure many\n"
      "planes without subdividing each time).")
{
    Section sec;
    section_args(self, argc, argv, &sec);
    return lisp_make_double(sec.girth);
}

DEFUN("SECTION-EXTENT", section_extent, 2, -1, "(solid at &key (level 2) part (axis :z))",
      "Return (breadth depth), the extents of the section SECTION-GIRTH measures along the\n"
      "plane's two other axes in order: for AXIS :z (the default) the x extent (left-right)\n"
      "and the y extent (back-front); for :y, x and z; for :x, y and z. (0 0) when the plane\n"
      "misses the surface.")
{
    Section sec;
    section_args(self, argc, argv, &sec);
    V a = NIL, b = NIL;
    GC_PROTECT2(a, b);
    a = lisp_make_double(sec.hi[0] - sec.lo[0]);
    b = lisp_make_double(sec.hi[1] - sec.lo[1]);
    V r = lisp_list(2, a, b);
    GC_UNPROTECT(2);
    return r;
}

/* A ring of a solid as JOINT-INFO gives it: (PART SEQ (x y z)), the rest centroid. */
static V ring_entry(const Model *m, int r)
{
    const Ring *g = &m->rings[r];
    double c[3] = {0, 0, 0};
    const double *xyz = m->rest ? m->rest : m->mesh.xyz;
    for (int i = 0; i < g->n; i++)
        for (int k = 0; k < 3; k++) c[k] += xyz[3 * g->v[i] + k] / g->n;
    V name = NIL, pt = NIL;
    GC_PROTECT2(name, pt);
    if (g->role == RING_JOINT) name = lisp_make_cstring(m->joints[g->owner].name);
    else if (g->owner >= 0 && g->owner < m->nparts) name = lisp_make_cstring(m->parts[g->owner].name);
    pt = bind_make_point(c);
    V e = lisp_list(3, name, MAKE_FIXNUM(g->seq), pt);
    GC_UNPROTECT(2);
    return e;
}

DEFUN("JOINT-INFO", joint_info, 2, 2, "(solid joint)",
      "Return what SOLID knows of JOINT (a name or an index) as a property list:\n"
      ":name, :pivot (x y z) at rest, :coefficient, :axes (the allowed axes), :limits (a list of\n"
      "(axis min max) for the limited axes), :angles (x y z) now, :muscle-scale, :pivot-shift\n"
      "(dx dy dz: how far the muscle has moved the pivot for the angles now), :parent and :child (the parts\n"
      "on either side, NIL until glued), :region-rings (the two rings that bound the region\n"
      "whose volume posing keeps) and :control-plates (the control plates that keep it; NIL:\n"
      "the joint keeps no volume). A ring is (PART SEQ (x y z)): its part (the joint for a\n"
      "joint ring), its place along the part (-1 for a side face) and its centroid at rest.")
{
    SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    int j = bind_joint_arg(self->name, s, argv[1]);
    const Model *m = &s->m;
    const Joint *J = &m->joints[j];
    static const char *const axis_kw[3] = { "X", "Y", "Z" };
    V out = NIL, tmp = NIL, item = NIL;
    GC_PROTECT3(out, tmp, item);
#define PUT(key, value) do { item = (value); out = lisp_cons(lisp_keyword(key), out); out = lisp_cons(item, out); } while (0)
    /* (consed value on key, so that the list turned at the end reads key, value, ...) */
    PUT("NAME", lisp_make_cstring(J->name));
    PUT("PIVOT", bind_make_point(J->pivot));
    PUT("COEFFICIENT", lisp_make_double(J->coefficient));
    tmp = NIL;
    for (int a = 2; a >= 0; a--)
        if (J->axes & (1 << a)) tmp = lisp_cons(lisp_keyword(axis_kw[a]), tmp);
    PUT("AXES", tmp);
    tmp = NIL;
    for (int a = 2; a >= 0; a--) {
        if (J->limits[a][0] == J->limits[a][1]) continue;
        V lo = NIL, hi = NIL;
        GC_PROTECT2(lo, hi);
        lo = lisp_make_double(J->limits[a][0]);
        hi = lisp_make_double(J->limits[a][1]);
        lo = lisp_list(3, lisp_keyword(axis_kw[a]), lo, hi);
        tmp = lisp_cons(lo, tmp);
        GC_UNPROTECT(2);
    }
    PUT("LIMITS", tmp);
    PUT("ANGLES", bind_make_point(J->angle));
    PUT("MUSCLE-SCALE", lisp_make_double(J->muscle_scale));
    PUT("PIVOT-SHIFT", bind_make_point(J->shift));
    PUT("PARENT", J->parent_part >= 0 ? lisp_make_cstring(m->parts[J->parent_part].name) : NIL);
    PUT("CHILD", J->child_part >= 0 ? lisp_make_cstring(m->parts[J->child_part].name) : NIL);
    int ra = -1, rb = -1, nctrl = 0;
    tmp = NIL;
    if (J->parent_part >= 0 && J->child_part >= 0 && joint_region_rings(m, j, &ra, &rb, NULL) == 0) {
        tmp = ring_entry(m, rb);
        tmp = lisp_cons(tmp, NIL);
        item = ring_entry(m, ra);
        tmp = lisp_cons(item, tmp);
    }
    PUT("REGION-RINGS", tmp);
    tmp = NIL;
    if (J->parent_part >= 0 && J->child_part >= 0) {
        int *rings = lisp_cleanup_alloc(sizeof(int) * (size_t)(m->nrings + 1), self->name);
        if (joint_control_rings(m, j, rings, m->nrings, &nctrl) == 0)
            for (int i = (nctrl < m->nrings ? nctrl : m->nrings) - 1; i >= 0; i--) {
                item = ring_entry(m, rings[i]);
                tmp = lisp_cons(item, tmp);
            }
        lisp_cleanup_done(rings);
    }
    PUT("CONTROL-PLATES", tmp);
#undef PUT
    V rev = NIL;   /* the list was built backwards: turn it in place */
    while (IS_CONS(out)) { V next = CDR(out); CDR(out) = rev; rev = out; out = next; }
    GC_UNPROTECT(3);
    return rev;
}

void init_bind_solid(void)
{
    REGISTER(joint_info);
    REGISTER(skin);
    REGISTER(null_solid);
    REGISTER(glue);
    REGISTER(connection);
    REGISTER(rename_face);
    REGISTER(subdivide);
    bind_define_special("*MAX-FACES*", MAKE_FIXNUM(GEOM_MAX_FACES),
                        "The largest face count SUBDIVIDE will make; more is a storage-condition.");
    REGISTER(solid_parts);
    REGISTER(solid_joints);
    REGISTER(solid_face_names);
    REGISTER(solid_vertex_count);
    REGISTER(solid_face_count);
    REGISTER(solid_edge_count);
    REGISTER(solid_euler);
    REGISTER(solid_vertices);
    REGISTER(solid_faces);
    REGISTER(solid_volume);
    REGISTER(solid_area);
    REGISTER(solid_centroid);
    REGISTER(solid_bounds);
    REGISTER(faces_near);
    REGISTER(nearest_vertex);
    REGISTER(self_crossings);
    REGISTER(crossing_parts);
    REGISTER(section_girth);
    REGISTER(section_extent);
}
