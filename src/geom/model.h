/* model.h — whole-solid operations the modeller's builtins are made of that are neither
 * construction (skin, glue) nor posing: subdividing a solid's polyhedron with its parts, and
 * renaming a connection face. A Model is as mesh.h describes it; results are new (inputs are
 * never changed). Failures return a GEOM_* code with a message that names no function. */
#ifndef DESSIN_MODEL_H
#define DESSIN_MODEL_H

#include "geom/mesh.h"

/* LEVELS steps of the scheme (SUBDIV_DOO_SABIN or SUBDIV_CATMULL_CLARK, subdiv.h) of m's
 * posed polyhedron into out, at most max_faces faces (GEOM_ETOOBIG before any memory is
 * taken). Every new vertex keeps the part of the vertex it comes from, and the vertices of a
 * joint's ring (part -1 - j) are given to the joint's child part, or its parent part when it
 * has no child, or part 0 for a joint glued on neither side: out->vpart holds part indices
 * only, so the result is a solid of m's parts without joints, rings or named faces. */
int model_subdivide(const Model *m, int levels, int scheme, long long max_faces, Mesh *out);

/* A copy of m in which the named face OLD (compared without case) is named NEW. OLD must be
 * a named face of m and NEW not another face's name (it may be OLD's own in another case).
 * out is untouched on failure. */
int model_rename_face(const Model *m, const char *old_name, const char *new_name, Model *out);

#endif
