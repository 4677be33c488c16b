/* bind_types.h — the PLATE and SOLID object types of the Lisp interface. */
#ifndef DESSIN_BIND_TYPES_H
#define DESSIN_BIND_TYPES_H

#include "bind/bind.h"
#include "geom/plate.h"
#include "geom/pose.h"

/* A solid: the kernel model plus what only Lisp knows — its name and the muscle function of
 * each joint (a vector of function designators or NIL, one per joint, in joint order) — and
 * the LBS weights once computed. */
typedef struct SolidObj {
    Model m;
    char *name;
    V muscles;
    LbsWeights lbs;              /* skin-weights, once computed (lbs.nv == 0 before) */
    int lbs_posed;               /* the current pose's skinning: 1 :method :lbs, 2 :dqs, 0 plates */
} SolidObj;

extern const OpaqueType plate_type, solid_type;

Plate *bind_plate_arg(const char *fn, const char *arg, V v);
SolidObj *bind_solid_arg(const char *fn, const char *arg, V v);
/* Wrap kernel structs in new Lisp objects; the object takes ownership (the struct is
 * moved, not copied). */
V bind_wrap_plate(Plate *p);
V bind_wrap_solid(Model *m, const char *name, V muscles);
/* Declares to the collector the bytes solid OBJ holds now (its model, name and LBS weights):
 * bind_wrap_solid does it, and a builtin that computed a solid's LBS weights again. */
void bind_count_solid(V obj);
/* A solid without joints around MESH (moved into it, MESH zeroed): rest = posed positions,
 * parts named PART_NAMES (vpart all 0 when the mesh has none). */
V bind_wrap_mesh(const char *fn, Mesh *mesh, const char *name, const char *const *part_names, int nparts);
/* Before making a result of about BYTES: when it is large and solids or plates were made
 * since the last collection, collect garbage first, so that the memory of solids no longer reachable
 * is back in the kernel's kept blocks (recycle.h) for the result to reuse. */
void bind_make_room(size_t bytes);
/* A new solid object for model m that keeps LIKE's name and muscles
 * (m has LIKE's joints, in the same order). */
V bind_wrap_solid_like(Model *m, const SolidObj *like);
/* The index of the joint named by v (a string or symbol, without regard to case, or an
 * index), or a geometry-error naming fn. */
int bind_joint_arg(const char *fn, const SolidObj *s, V v);
/* The geometry-error for a joint, part or face (KIND "joint", "part" or "face") that S does
 * not have, listing the ones it has: "upper has no joint named elbo (joints: elbow, wrist)". */
_Noreturn void bind_unknown_name(const char *fn, const SolidObj *s, const char *kind, const char *name);
/* Poses S again for its joints' current angles (after GLUE put posed solids together at
 * their rest positions), by linear blend skinning when lbs, else by the plates. */
void bind_repose(const char *fn, SolidObj *s, int lbs);
/* Scratch memory is lisp_cleanup_alloc's (lisp.h): freed when the builtin returns or an
 * error passes it, unless lisp_cleanup_keep hands it to the caller. */
/* The part names of S as a C array (pointers borrowed from S: keep S rooted), scratch. */
const char *const *bind_part_names(const char *fn, const SolidObj *s);
/* A zeroed Model on the cleanup stack, released with model_free. */
Model *bind_model_scratch(const char *fn);
/* The value of a special variable the binding defines (*max-faces*, *volume-level*). */
V bind_special(const char *name);
void bind_define_special(const char *name, V value, const char *doc);

#endif
