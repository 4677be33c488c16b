/* dqs.h — unit dual quaternions for dual-quaternion skinning (Kavan, Collins, Zara and
 * O'Sullivan, 2007-2008), the second skinning baseline beside linear blend skinning.
 *
 * Conventions. A quaternion is (w, x, y, z), w the scalar part. A rigid motion x -> R x + t
 * (R a row-major rotation matrix, r[3 * i + j] = R_ij) is the unit dual quaternion
 * q = q_r + e q_d with q_r the rotation's unit quaternion (sign chosen with w >= 0) and
 * q_d = 1/2 (0, t) q_r. Blending (dual linear blending, DLB): b = sum_i w_i s_i q_i with
 * s_i = -1 when q_i's real part has a negative dot product with q_0's (antipodality: q and -q
 * are the same motion; the flip takes the shorter way), then normalised by |b_r|, both parts.
 * Applying c = c_r + e c_d, c_r = (s, v), c_d = (s_d, v_d), to a point p:
 *     p' = p + 2 v x (v x p + s p) + 2 (s v_d - s_d v + v x v_d)
 * which is a rigid motion for any c_r != 0 (the component of c_d along c_r, which a blend
 * may leave, is ignored). So a blend of rigid motions is a rigid motion: unlike LBS, DQS
 * never shrinks a ring toward its axis (no candy wrapper), but it does not hold volume
 * either (it bulges where LBS collapses). */
#ifndef DESSIN_DQS_H
#define DESSIN_DQS_H

typedef struct DualQuat { double r[4], d[4]; } DualQuat;

/* The unit quaternion (w >= 0) of the rotation matrix r (Shepperd's method: from the largest
 * of the trace and the diagonal, so every angle up to 180 degrees is accurate), normalised,
 * so a nearly orthogonal matrix gives its nearest rotation's quaternion closely. */
void quat_from_matrix(const double r[9], double q[4]);

/* The rotation matrix of a quaternion, which need not be unit (it is normalised first);
 * the zero quaternion gives the identity. */
void quat_to_matrix(const double q[4], double r[9]);

/* The unit dual quaternion of x -> R x + t. */
void dq_from_rigid(const double r[9], const double t[3], DualQuat *out);

/* The rigid motion (R, t) of a dual quaternion whose real part is not zero (after the
 * normalisation dq_blend does): R from c_r, t = 2 (s v_d - s_d v + v x v_d) / |c_r|^2. */
void dq_to_rigid(const DualQuat *q, double r[9], double t[3]);

/* Dual linear blending of n >= 1 unit dual quaternions with weights w (any reals): the
 * antipodality flip against q[0], the weighted sum, and the normalisation. Returns 0, or -1
 * when the blended real part has no length (or is not finite) and out is untouched. */
int dq_blend(int n, const DualQuat *q, const double *w, DualQuat *out);

/* Applies a normalised dual quaternion (dq_from_rigid's or dq_blend's) to p; out may be p. */
void dq_apply(const DualQuat *q, const double p[3], double out[3]);

#endif
