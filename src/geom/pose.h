/* pose.h — posing a solid (README "Posing"): joint rotations from the trunk outward, the joint ring
 * turned by its coefficient, the muscle effect on the connection plates, control plates that
 * keep each joint region's volume, and linear blend skinning on the same solid for comparison.
 *
 * Posing never accumulates: every call recomputes m->mesh.xyz from m->rest and the joints'
 * absolute angles, so pose(a) then pose(b) is exactly pose(b).
 *
 * Conventions. Angles are degrees about the joint frame's x, y, z axes, positive by the
 * right-hand rule; with several axes R = Rz * Ry * Rx (x applied first). At rest the joint
 * frame is parallel to the world with its origin at the pivot; it moves with the parent part.
 * The joint tree: a joint's parent joint is parts[joint.parent_part].joint (-1 at the trunk).
 *
 * The rule, for each joint J between parent part A and child part B:
 *  1. every vertex of a part hanging below J (B and all beyond) turns by R_J about the pivot,
 *     composed with A's own motion;
 *  2. J's ring turns about the pivot by R(coefficient x angles), composed with A's motion
 *     (per axis, the muscle effect's coefficient where it gives one: a ring may turn with a
 *     rising arm and not with a lowered one).
 *     The pivot of steps 1 and 2 is J.pivot moved by the muscle effect's pivot_shift (a
 *     vector in A's rest frame; 0 without a muscle), kept in J.shift while posed: turning
 *     about a moved pivot is the turn about J.pivot followed by a translation
 *     (I - R)(pivot_shift), so it moves nothing at angle 0, and a pivot_shift that grows
 *     with the angle moves the joint's centre as the joint turns (a shoulder girdle that
 *     carries the arm up and in as the arm rises);
 *  3. the muscle effect: A's connection ring (J.parent_ring) moves by parent_shift along A's
 *     axis and B's (J.child_ring) by child_shift along B's axis, positive toward the joint,
 *     each then scaled about its centroid by parent_scale / child_scale. A part's axis is the
 *     line through the centroids of its end rings (lowest and highest seq), at rest. A
 *     connection ring that is not an end ring of its part (a side face such as a chest's
 *     shoulder) moves along the line from its centroid to the centroid of J's ring instead;
 *  4. volume: see joint_region_volume. The control plates serving J are scaled about their
 *     centroids by one common factor in [POSE_SCALE_MIN, POSE_SCALE_MAX] chosen so that J's
 *     region (volume level 0) or zone (level K > 0) keeps its rest volume (relative error
 *     below 1e-9; the solve aims at 1e-13). A joint with no control plate on either side keeps
 *     no volume.
 * Everything outside the regions moves rigidly, so at level 0, while regions do not overlap,
 * the whole solid's volume does not change with the pose; at level K > 0 the whole level-K
 * surface's volume does not, overlapping or not. (A side connection ring is its region's end:
 * a parent shift or scale there deforms the part outside the region, whose volume is then
 * not kept; the region's is.) A joint glued on one side only (parent or child part -1) turns
 * its ring and anything below it, has no muscle effect on the missing side and no region.
 *
 * The code: pose.c poses and skins, region.c holds the volumes (region.h), both over the
 * joint frames and ring layout of skeleton.c (skeleton.h). */
#ifndef DESSIN_POSE_H
#define DESSIN_POSE_H

#include "geom/mesh.h"

#define POSE_SCALE_MIN 0.2
#define POSE_SCALE_MAX 5.0
#define POSE_MAX_VOLUME_LEVEL 8

/* The summed effect of a joint's muscle function over its non-zero axes. */
typedef struct MuscleEffect {
    double parent_shift, child_shift;   /* along the part axes, positive toward the joint */
    double parent_scale, child_scale;   /* about the ring centroids; 1 = unchanged */
    double pivot_shift[3];              /* the joint turns about pivot + pivot_shift */
    int coefficient_axes;               /* AXIS_* mask: axes whose ring coefficient is given */
    double coefficient[3];              /* for those axes, the ring's coefficient instead of
                                           the joint's (per axis, for this pose) */
} MuscleEffect;

/* The effect of no muscle: shifts 0, scales 1. */
MuscleEffect muscle_effect_none(void);
/* Adds one axis's effect to a sum started at muscle_effect_none(): shifts add (the pivot
 * shifts as vectors), scales add their departures from 1 (scale = 1 + sum(s_axis - 1)), and
 * a ring coefficient given for an axis replaces the sum's for that axis. */
void muscle_effect_add(MuscleEffect *sum, const MuscleEffect *axis);

/* Recomputes m->mesh.xyz from m->rest and every joint's angle[] by the rule above.
 * effects: njoints entries (the effect for each joint's current angles), or NULL for none.
 * On failure (bad model, bad effect, no volume-keeping scale) m->mesh.xyz is untouched and
 * the message names the joint. */
int pose_apply(Model *m, const MuscleEffect *effects);

/* Checks and sets one angle (axis 0 = x, 1 = y, 2 = z) without reposing. A joint whose
 * axes mask is 0 allows every axis; limits[axis] with min < max bound the angle (equal
 * bounds mean no limit). */
int pose_set_angle(Model *m, int joint, int axis, double degrees);
/* The same checks without setting (to check a whole pose before changing anything). */
int pose_check_angle(const Model *m, int joint, int axis, double degrees);

/* pose_set_angle then pose_apply; on failure the angle and the pose are as before. */
int pose_rotate_joint(Model *m, int joint, int axis, double degrees, const MuscleEffect *effects);

/* Every angle 0 and the posed positions equal to the rest positions. */
void pose_reset(Model *m);

/* Moves rest position INDEX by d and reposes; on failure nothing changes. */
int pose_move_vertex(Model *m, int index, const double d[3], const MuscleEffect *effects);

/* The joint's frame as posed now: its rotation (the parent part's, row-major, without the
 * joint's own angles) and its pivot's posed position (pivot + shift carried by the parent
 * part's motion). Either output may be NULL. */
int pose_joint_frame(const Model *m, int joint, double r[9], double pivot[3]);

/* ----- joint regions -----------------------------------------------------------------------
 * A control plate (RING_CONTROL) serves the nearest joint of its part: among the joints whose
 * connection ring in that part is one of the part's end rings, the one whose ring centroid is
 * closest to the plate's centroid at rest (ties: the lower joint index). Counting along A's
 * rings (seq order) away from J, R_A is the ring just beyond the farthest control plate of A
 * serving J, or A's far end ring when A has none; R_B likewise in B. When J's connection ring
 * is not an end ring of A (a side face: the rings of A are not ordered along J), R_A is that
 * connection ring itself and no control plate of A serves J.
 *
 * The region of J is the closed polyhedron of the mesh faces between the rings R_A .. A's
 * connection ring, J's ring, B's connection ring .. R_B, capped flat at its two end rings:
 * what volume level 0 (the paper's rule) holds.
 *
 * At level K > 0 the held quantity is J's zone of the whole level-K surface instead. Every
 * control vertex is labelled: J's zone takes J's ring, on each side the rings from the
 * connection ring to R_A / R_B (a side connection ring alone), and every vertex sharing a face
 * with J's ring, its connection rings or its control plates (joints claim in index order, the
 * first claim stays); every other vertex is in the rigid zone of its part's joint. A level-K
 * face belongs to the lowest joint zone among its vertices' ancestors (each new vertex takes
 * its corner's label), else to the rigid zone of its vertices. A zone's volume is that of its
 * faces closed by caps fanned, per neighbouring zone, from one point: for a rigid neighbour the
 * mean of its group's rest vertices carried by the group's motion, for a joint neighbour the
 * mean of the ends of the shared edges. The caps cancel between neighbours, so the zones'
 * volumes sum to the whole level-K surface's in any pose; a rigid zone (its faces depend only
 * on vertices that move with its part) keeps its volume. So holding every joint zone's volume
 * holds the whole level-K surface's, whether or not the regions share faces, for every joint
 * with a control plate (a joint without keeps none). The zone is measured on the faces with a
 * vertex in it and the faces around those, capped where they end, refined K times.
 *
 * The held volume for the positions xyz (NULL: the posed m->mesh.xyz; m->rest gives the rest
 * volume) at subdivision level `level` (< 0: the joint's own volume_level): the region's at
 * level 0, the zone's at level > 0. */
int joint_region_volume(const Model *m, int joint, int level, const double *xyz, double *volume);

/* The region's end rings R_A and R_B (ring indices) and the number of control plates serving
 * the joint. Outputs may be NULL. */
int joint_region_rings(const Model *m, int joint, int *ring_a, int *ring_b, int *ncontrol);
/* The control rings serving the joint (at most max of them into rings; their number in
 * *n), for joint-info. */
int joint_control_rings(const Model *m, int joint, int *rings, int max, int *n);

/* ----- linear blend skinning ---------------------------------------------------------------
 * Each vertex follows one joint J (the nearest, by J's ring centroid at rest, among the joints
 * of the vertex's part; a joint ring's vertices follow their joint) with weight w for J's
 * child transform and 1 - w for its parent's:
 *     x' = (1 - w) T_A x + w T_B x,   w = smoothstep(t / falloff + 1/2)
 * where t is the vertex's distance from J's ring centroid along B's axis, positive into B.
 * So the band is falloff wide, centred on the joint ring. falloff <= 0 takes, per joint, the
 * distance between the centroids of its two connection rings (the band spans the glue bands
 * on both sides of the joint ring). A vertex of a part with no joint has w = 0, joint -1. */
typedef struct LbsWeights {
    int nv;
    int *joint;      /* nv: the joint each vertex follows, or -1 */
    double *w;       /* nv: the child transform's weight */
} LbsWeights;

int  lbs_weights(const Model *m, double falloff, LbsWeights *out);
void lbs_weights_free(LbsWeights *w);
/* The bytes of memory w's arrays hold. */
size_t lbs_weights_bytes(const LbsWeights *w);

/* Poses by linear blend skinning from the rest positions and the joints' angles: no joint
 * ring coefficient, no muscles, no volume keeping. w NULL: lbs_weights(m, 0). */
int pose_apply_lbs(Model *m, const LbsWeights *w);

/* ----- dual-quaternion skinning ------------------------------------------------------------
 * The same weights as LBS (each vertex's joint J and w), but the two rigid motions are
 * blended as unit dual quaternions (dqs.h): q = normalise((1 - w) q_A + w s q_B), s = -1 when
 * q_B's real part points away from q_A's, and x' = q(x). So every vertex moves rigidly (a
 * joint ring's radius about a twisting axis is kept) and a half-way vertex turns by half the
 * joint's angle about the pivot. No coefficient, no muscles, no volume holding. A joint turned
 * past 180 degrees blends the shorter way round. w NULL: lbs_weights(m, 0). */
int pose_apply_dqs(Model *m, const LbsWeights *w);

/* ----- setting a pose ---------------------------------------------------------------------- */

/* The volume-level policy: every joint whose level was not chosen for it (level_given 0)
 * holds its volume at `level` (0 .. POSE_MAX_VOLUME_LEVEL, else GEOM_EINVAL and nothing
 * changes). The binding passes the level its *volume-level* names before posing. */
int pose_default_volume_level(Model *m, int level);

/* How a pose is made: the plates (pose_apply), or skinning by the weights (pose_apply_lbs,
 * pose_apply_dqs). */
enum PoseMethod { POSE_PLATES, POSE_LBS, POSE_DQS };

/* Poses m by skinning (POSE_LBS or POSE_DQS) for its current angles; the weights in *w are
 * computed first (lbs_weights(m, 0)) when they are not for m's vertex count. */
int pose_skin(Model *m, int method, LbsWeights *w);

/* Sets every joint's angles to angles[3 j .. 3 j + 2] and poses m by `method`: the plates with
 * `effects` (as pose_apply; the muscle effects for these angles, or NULL), or skinning with
 * the weights *w (as pose_skin). The angles are not checked against the joints' axes and
 * limits (pose_check_angle does that first). On failure the angles and the posed positions
 * are as they were before the call. */
int pose_set(Model *m, const double *angles, int method, const MuscleEffect *effects, LbsWeights *w);

#endif
