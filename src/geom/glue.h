/* glue.h — null solids (the joint solids), gluing solids into one along their connection
 * faces, and merging a disk of faces into one named connection face. */
#ifndef DESSIN_GLUE_H
#define DESSIN_GLUE_H

#include "geom/mesh.h"
#include "geom/plate.h"

/* What a null solid's joint starts with; null_solid_defaults fills the defaults. */
typedef struct JointSpec {
    const char *name;        /* the joint's name (default "joint") */
    int has_pivot;           /* 0: the pivot is the plate's centroid */
    double pivot[3];
    double coefficient;      /* 0.5 */
    int axes;                /* AXIS_X | AXIS_Y | AXIS_Z */
    double limits[3][2];     /* [axis][min, max] degrees; min == max (the default 0, 0): no limit */
    int volume_level;        /* 0: hold the control polyhedron's region volume */
    int level_given;         /* 0: volume_level is a default that posing may replace */
    double muscle_scale;     /* 1: the muscle effect's shifts as the muscle gives them */
} JointSpec;

void null_solid_defaults(JointSpec *spec);

/* The joint solid on plate p: a zero-thickness polyhedron of the plate's n vertices (in plate
 * order) and two faces on them, "start" (face 0, the plate reversed, facing against the
 * plate's normal) and "end" (face 1, the plate's order). No part; one Joint (index 0) with
 * ring 0, a RING_JOINT ring (owner 0, seq 0) of the plate's vertices, parent and child parts
 * and rings -1 until glued, angles 0; every vertex has vpart = -1 - 0. V = n, F = 2, E = n,
 * volume 0. */
int null_solid(const Plate *p, const JointSpec *spec, Model *out);

/* The face named name (compared without case), or -1. */
int model_find_face(const Model *m, const char *name);

/* Glues solids[0], solids[1], ... into one: solids[0]'s "end" face (or the face named at) to
 * solids[1]'s "start", then the result's "end" (solids[1]'s) to solids[2]'s "start", and so
 * on. At each step, with A the result so far and B the next solid:
 *  - when the two faces' loops differ in size, A's loop (the trunk side) is resampled to B's
 *    size by the rule of resample_plan: new vertices on A's longest loop edges, inserted into
 *    the face of A across each edge as well; or loop vertices collapsed into their neighbour at
 *    the shortest edges, the faces around them following and faces left with two vertices
 *    dropped. A's rings follow the change;
 *  - both faces are removed and loop vertex a_i joined to b_(s - i) by a band of n quads,
 *    s the cyclic offset that minimises the summed squared distance between partners (rest
 *    positions). The loops run opposite ways seen from outside, so the band keeps the result
 *    consistently oriented;
 *  - vertices, faces and rings of A come first, then B's, then the band's quads. Parts, rings
 *    and joints are concatenated with B's indices shifted;
 *  - the ring on each glued loop becomes RING_CONNECTION (a joint ring stays RING_JOINT); a
 *    glued face that was no ring's loop leaves a new RING_CONNECTION ring (seq -1: a
 *    side face, not one of the part's ordered rings);
 *  - a glued joint ring wires its joint: gluing A to a null solid's start sets the joint's
 *    parent_part (the part owning A's face) and parent_ring; gluing a null solid's end to B
 *    sets child_part and child_ring, and every part of B with joint -1 now hangs below it;
 *  - named faces: the two glued faces lose their names; the rest keep theirs with indices
 *    fixed, and where B's name equals one of A's (so "end"), B's face takes it.
 * The result is closed, oriented and manifold when the inputs are. A missing face name is
 * GEOM_EINVAL naming the solid; gluing a joint ring directly to another is GEOM_EINVAL. */
int glue(const Model *const *solids, int nsolids, const char *at, Model *out);

/* A new model in which faces[0 .. nfaces-1] of m, which must form a disk (connected, one
 * boundary loop, Euler characteristic 1, no vertex inside it used by another face), are one
 * face named name: the disk's boundary loop, oriented as the faces were, starting at its
 * lowest vertex index. The other faces keep their order; the new face is the last. Vertices
 * inside the disk are removed and indices compacted; rings lose the removed vertices (a ring
 * left with fewer than 3 is dropped); the boundary loop becomes a RING_CONNECTION ring, the
 * last ring: owner the part of most of its vertices, seq -1 -- a side face, not one of the
 * rings ordered along the part (posing moves it toward its joint rather than along the part's
 * axis). A named face in the set, or a name already used, is GEOM_EINVAL. */
int connection(const Model *m, const int *faces, int nfaces, const char *name, Model *out);

#endif
