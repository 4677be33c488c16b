/* region.h — the volume posing holds (the rule in pose.h, "joint regions"): for each joint
 * with a control plate, its region (level 0) or zone of the level-K surface (level K > 0),
 * and the common scale of the control plates serving it that keeps that volume at its rest
 * value. The regions, zone tables and rest volumes depend only on the rest model; they are
 * built once and kept, per thread, for the last model posed (compared in full, not hashed),
 * and rebuilt on any difference. joint_region_volume, joint_region_rings and
 * joint_control_rings (declared in pose.h) live here too.
 *
 * Conventions as in skeleton.h: positions are 3 doubles per vertex; a failure returns a
 * GEOM_* code with a message naming the joint, and leaves `out` partly scaled (the caller
 * works on a copy). */
#ifndef DESSIN_REGION_H
#define DESSIN_REGION_H

#include "geom/skeleton.h"

/* Scales the control plates in `out` (the posed positions before volume keeping, for the
 * frames F of the model's current angles) so that every joint region holds its rest volume;
 * coupled regions (one holding another joint's plates) are swept until all hold together. */
int pose_hold_volumes(const Model *m, const Layout *L, const Frames *F, double *out);

#endif
