/* pose.c — posing a solid (README "Posing"): the child subtree and the joint ring turned about
 * the pivot in the joint frames (skeleton.h), the muscle effect on the connection plates, the
 * volumes held by the control plates (region.h), and linear blend and dual-quaternion
 * skinning on the same solid for comparison. Always recomputed from the rest positions. */
#include "geom/pose.h"
#include "geom/dqs.h"
#include "geom/region.h"
#include "geom/skeleton.h"
#include "geom/vec3.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ----- muscle effect ------------------------------------------------------------------- */

MuscleEffect muscle_effect_none(void)
{
    MuscleEffect e = {0, 0, 1, 1, {0, 0, 0}, 0, {0, 0, 0}};
    return e;
}

void muscle_effect_add(MuscleEffect *sum, const MuscleEffect *axis)
{
    sum->parent_shift += axis->parent_shift;
    sum->child_shift += axis->child_shift;
    sum->parent_scale += axis->parent_scale - 1;
    sum->child_scale += axis->child_scale - 1;
    for (int k = 0; k < 3; k++) {
        sum->pivot_shift[k] += axis->pivot_shift[k];
        if (axis->coefficient_axes & (1 << k)) {
            sum->coefficient[k] = axis->coefficient[k];
            sum->coefficient_axes |= 1 << k;
        }
    }
}

/* Every joint's shift: the effects' pivot shifts (NULL: none), saved to `old` (3 per joint)
 * when old is not NULL, so that a failed pose can put them back. */
static void set_shifts(Model *m, const MuscleEffect *effects, double *old)
{
    for (int j = 0; j < m->njoints; j++) {
        double *s = m->joints[j].shift;
        if (old) memcpy(old + 3 * j, s, 3 * sizeof(double));
        for (int k = 0; k < 3; k++) s[k] = effects ? m->joints[j].muscle_scale * effects[j].pivot_shift[k] : 0;
    }
}

static void restore_shifts(Model *m, const double *old)
{
    for (int j = 0; j < m->njoints; j++) memcpy(m->joints[j].shift, old + 3 * j, 3 * sizeof(double));
}

/* Moves ring r by `shift` along d and scales it about its centroid by s, in place on local
 * (rest-frame) positions. */
static void ring_shift_scale(const Ring *g, double *xyz, const double d[3], double shift, double s)
{
    double c[3];
    ring_centroid(g, xyz, c);
    for (int i = 0; i < g->n; i++) {
        double *p = xyz + 3 * g->v[i];
        for (int k = 0; k < 3; k++) p[k] = c[k] + shift * d[k] + s * (p[k] - c[k]);
    }
}

static int apply_muscles(const Model *m, const Layout *L,
                         const MuscleEffect *effects, double *local)
{
    if (!effects) return GEOM_OK;
    for (int j = 0; j < m->njoints; j++) {
        const MuscleEffect *e = &effects[j];
        const Joint *J = &m->joints[j];
        if (!isfinite(e->parent_shift) || !isfinite(e->child_shift) || !isfinite(e->parent_scale)
            || !isfinite(e->child_scale) || e->parent_scale <= 0 || e->child_scale <= 0)
            return geom_fail(GEOM_EINVAL, "joint %s: the muscle effect needs finite shifts and positive scales", joint_label(m, j));
        double d[3];
        int side[2] = {J->parent_ring, J->child_ring};
        double shift[2] = {J->muscle_scale * e->parent_shift, J->muscle_scale * e->child_shift};
        double scale[2] = {e->parent_scale, e->child_scale};
        for (int k = 0; k < 2; k++) {
            if ((shift[k] == 0 && scale[k] == 1) || (k ? J->child_part : J->parent_part) < 0) continue;
            if (!toward_joint(m, L, side[k], j, d)) {
                if (shift[k] != 0)
                    return geom_fail(GEOM_EINVAL, "joint %s: the %s part has no axis to shift along", joint_label(m, j), k ? "child" : "parent");
                d[0] = d[1] = d[2] = 0;
            }
            ring_shift_scale(&m->rings[side[k]], local, d, shift[k], scale[k]);
        }
    }
    return GEOM_OK;
}

/* ----- posing -------------------------------------------------------------------------- */

static int check_finite(const double *xyz, int nv)
{
    for (int i = 0; i < 3 * nv; i++)
        if (!isfinite(xyz[i]))
            return geom_fail(GEOM_EINVAL, "the pose leaves vertex %d at a non-finite position", i / 3);
    return GEOM_OK;
}

static int pose_compute(const Model *m, const MuscleEffect *effects, double *out)
{
    int rc = check_model(m);
    if (rc) return rc;
    int nv = m->mesh.nv;
    Layout L;
    Frames F;
    double *turns = NULL;
    if (effects) {
        if (!(turns = malloc(3 * ((size_t)m->njoints + 1) * sizeof(double))))
            return geom_fail(GEOM_ENOMEM, "out of memory");
        for (int j = 0; j < m->njoints; j++)
            for (int k = 0; k < 3; k++)
                turns[3 * j + k] = effects[j].coefficient_axes & (1 << k) ? effects[j].coefficient[k] : m->joints[j].coefficient;
    }
    if ((rc = layout_build(m, &L))) { free(turns); return rc; }
    rc = frames_compute_turns(m, turns, &F);
    free(turns);
    if (rc) { layout_free(&L); return rc; }
    double *local = malloc(3 * ((size_t)nv + 1) * sizeof(double));
    if (!local) { rc = geom_fail(GEOM_ENOMEM, "out of memory"); goto done; }
    memcpy(local, m->rest, 3 * (size_t)nv * sizeof(double));
    if ((rc = apply_muscles(m, &L, effects, local))) goto done;
    for (int v = 0; v < nv; v++) xform_point(vertex_xform(m, &F, v), local + 3 * v, out + 3 * v);
    if ((rc = check_finite(out, nv))) goto done;

    if ((rc = pose_hold_volumes(m, &L, &F, out))) goto done;
    if ((rc = check_finite(out, nv))) goto done;
done:
    free(local);
    frames_free(&F);
    layout_free(&L);
    return rc;
}

int pose_apply(Model *m, const MuscleEffect *effects)
{
    if (!m) return geom_fail(GEOM_EINVAL, "no solid");
    if (effects)
        for (int j = 0; j < m->njoints; j++)
            if (!v3_finite(effects[j].pivot_shift) || !v3_finite(effects[j].coefficient))
                return geom_fail(GEOM_EINVAL, "joint %s: the muscle effect's pivot shift or coefficient is not finite", joint_label(m, j));
    double *out = malloc(3 * ((size_t)(m->mesh.nv > 0 ? m->mesh.nv : 0) + 1) * sizeof(double));
    double *old = malloc(3 * ((size_t)m->njoints + 1) * sizeof(double));
    if (!out || !old) { free(out); free(old); return geom_fail(GEOM_ENOMEM, "out of memory"); }
    set_shifts(m, effects, old);
    int rc = pose_compute(m, effects, out);
    if (!rc) memcpy(m->mesh.xyz, out, 3 * (size_t)m->mesh.nv * sizeof(double));
    else restore_shifts(m, old);
    free(out);
    free(old);
    return rc;
}

int pose_check_angle(const Model *m, int joint, int axis, double degrees)
{
    static const char names[] = "xyz";
    if (!m || joint < 0 || joint >= m->njoints)
        return geom_fail(GEOM_EINVAL, "no joint %d", joint);
    const Joint *J = &m->joints[joint];
    if (axis < 0 || axis > 2)
        return geom_fail(GEOM_EINVAL, "axis %d is not 0 (x), 1 (y) or 2 (z)", axis);
    if (!isfinite(degrees))
        return geom_fail(GEOM_EINVAL, "joint %s: the angle is not finite", joint_label(m, joint));
    if (J->axes && !(J->axes & (1 << axis)))
        return geom_fail(GEOM_EINVAL, "joint %s does not turn about %c",
                         joint_label(m, joint), names[axis]);
    const double *lim = J->limits[axis];
    if (lim[0] < lim[1] && (degrees < lim[0] || degrees > lim[1]))
        return geom_fail(GEOM_EINVAL, "joint %s: %g degrees about %c is outside [%g, %g]",
                         joint_label(m, joint), degrees, names[axis], lim[0], lim[1]);
    return GEOM_OK;
}

int pose_set_angle(Model *m, int joint, int axis, double degrees)
{
    int rc = pose_check_angle(m, joint, axis, degrees);
    if (!rc) m->joints[joint].angle[axis] = degrees;
    return rc;
}

int pose_rotate_joint(Model *m, int joint, int axis, double degrees, const MuscleEffect *effects)
{
    if (!m || joint < 0 || joint >= m->njoints)
        return geom_fail(GEOM_EINVAL, "no joint %d", joint);
    double old = axis >= 0 && axis <= 2 ? m->joints[joint].angle[axis] : 0;
    int rc = pose_set_angle(m, joint, axis, degrees);
    if (rc) return rc;
    rc = pose_apply(m, effects);
    if (rc) m->joints[joint].angle[axis] = old;
    return rc;
}

void pose_reset(Model *m)
{
    if (!m) return;
    for (int j = 0; j < m->njoints; j++)
        m->joints[j].angle[0] = m->joints[j].angle[1] = m->joints[j].angle[2] = 0;
    set_shifts(m, NULL, NULL);
    if (m->mesh.nv > 0 && m->mesh.xyz && m->rest)
        memcpy(m->mesh.xyz, m->rest, 3 * (size_t)m->mesh.nv * sizeof(double));
}

int pose_move_vertex(Model *m, int index, const double d[3], const MuscleEffect *effects)
{
    if (!m || index < 0 || index >= m->mesh.nv)
        return geom_fail(GEOM_EINVAL, "no vertex %d", index);
    if (!d || !v3_finite(d))
        return geom_fail(GEOM_EINVAL, "the displacement is not finite");
    double *p = m->rest + 3 * index, old[3] = {p[0], p[1], p[2]};
    for (int k = 0; k < 3; k++) p[k] += d[k];
    int rc = v3_finite(p) ? pose_apply(m, effects)
                          : geom_fail(GEOM_EINVAL, "vertex %d would leave the finite range", index);
    if (rc) memcpy(p, old, sizeof old);
    return rc;
}

int pose_joint_frame(const Model *m, int joint, double r[9], double pivot[3])
{
    if (!m || joint < 0 || joint >= m->njoints)
        return geom_fail(GEOM_EINVAL, "no joint %d", joint);
    int rc = check_model(m);
    Frames F;
    if (rc || (rc = frames_compute(m, &F))) return rc;
    int pp = m->joints[joint].parent_part;
    const Xform *pa = pp >= 0 ? &F.part[pp] : &xform_identity;
    if (r) memcpy(r, pa->r, sizeof pa->r);
    if (pivot) {
        const Joint *J = &m->joints[joint];
        double p[3] = {J->pivot[0] + J->shift[0], J->pivot[1] + J->shift[1], J->pivot[2] + J->shift[2]};
        xform_point(pa, p, pivot);
    }
    frames_free(&F);
    return GEOM_OK;
}

/* ----- linear blend skinning ----------------------------------------------------------- */

void lbs_weights_free(LbsWeights *w)
{
    if (!w) return;
    free(w->joint);
    free(w->w);
    memset(w, 0, sizeof *w);
}

size_t lbs_weights_bytes(const LbsWeights *w)
{
    size_t nv = w->nv > 0 ? (size_t)w->nv : 0;
    return (w->joint ? nv * sizeof(int) : 0) + (w->w ? nv * sizeof(double) : 0);
}

int lbs_weights(const Model *m, double falloff, LbsWeights *out)
{
    if (!m || !out) return geom_fail(GEOM_EINVAL, "no solid");
    if (!isfinite(falloff)) return geom_fail(GEOM_EINVAL, "falloff is not finite");
    int rc = check_model(m);
    if (rc) return rc;
    Layout L;
    if ((rc = layout_build(m, &L))) return rc;
    int nv = m->mesh.nv;
    LbsWeights W = {nv, malloc(((size_t)nv + 1) * sizeof(int)), malloc(((size_t)nv + 1) * sizeof(double))};
    double *axis = malloc(3 * ((size_t)m->njoints + 1) * sizeof(double));
    double *width = malloc(((size_t)m->njoints + 1) * sizeof(double));
    if (!W.joint || !W.w || !axis || !width) {
        lbs_weights_free(&W); free(axis); free(width); layout_free(&L);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    for (int j = 0; j < m->njoints; j++) {
        const Joint *J = &m->joints[j];
        double *d = axis + 3 * j;
        /* into B: the opposite of "toward the joint" for B's connection ring */
        if (J->child_part < 0 || !toward_joint(m, &L, J->child_ring, j, d)) d[0] = d[1] = d[2] = 0;
        for (int k = 0; k < 3; k++) d[k] = -d[k];
        double g[3];
        if (J->parent_part >= 0 && J->child_part >= 0)
            v3_sub(g, L.center + 3 * J->child_ring, L.center + 3 * J->parent_ring);
        else
            g[0] = g[1] = g[2] = 0;
        width[j] = falloff > 0 ? falloff : sqrt(v3_dot(g, g));
    }
    for (int v = 0; v < nv; v++) {
        const double *p = m->rest + 3 * v;
        int q = m->mesh.vpart ? m->mesh.vpart[v] : 0, best = -1;
        double bestd = 0;
        if (q < 0) best = -1 - q;
        else
            for (int j = 0; j < m->njoints; j++) {
                const Joint *J = &m->joints[j];
                if ((J->parent_part != q && J->child_part != q) || J->parent_part < 0 || J->child_part < 0)
                    continue;
                double d[3];
                v3_sub(d, p, L.center + 3 * J->ring);
                double dd = v3_dot(d, d);
                if (best < 0 || dd < bestd) { best = j; bestd = dd; }
            }
        W.joint[v] = best;
        W.w[v] = 0;
        if (best < 0) continue;
        double d[3];
        v3_sub(d, p, L.center + 3 * m->joints[best].ring);
        double t = width[best] > 0 ? v3_dot(d, axis + 3 * best) / width[best] + 0.5 : (v3_dot(d, axis + 3 * best) > 0);
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        W.w[v] = t * t * (3 - 2 * t);
    }
    free(axis); free(width);
    layout_free(&L);
    *out = W;
    return GEOM_OK;
}

/* What both skinnings start from: the model checked, the weights (w, or lbs_weights(m, 0)
 * into *own when w is NULL) and the frames. On failure nothing is left to free. */
static int skinning_begin(Model *m, const LbsWeights **w, LbsWeights *own, Frames *F)
{
    if (!m) return geom_fail(GEOM_EINVAL, "no solid");
    int rc = check_model(m);
    if (rc) return rc;
    if (!*w) {
        if ((rc = lbs_weights(m, 0, own))) return rc;
        *w = own;
    }
    if ((*w)->nv != m->mesh.nv) {
        lbs_weights_free(own);
        return geom_fail(GEOM_EINVAL, "the weights are for %d vertices, the solid has %d", (*w)->nv, m->mesh.nv);
    }
    /* skinning turns the bones about their own pivots: no muscle moves them */
    set_shifts(m, NULL, NULL);
    if ((rc = frames_compute(m, F))) { lbs_weights_free(own); return rc; }
    return GEOM_OK;
}

/* Vertex v of a skinning: a vertex that follows no joint moves with its part (or joint ring)
 * into o and gives -1; else the joint it follows. */
static int skinned_joint(const Model *m, const Frames *F, const LbsWeights *w, int v, double *o)
{
    int j = w->joint[v];
    if (j >= 0 && j < m->njoints) return j;
    xform_point(vertex_xform(m, F, v), m->rest + 3 * v, o);
    return -1;
}

int pose_apply_lbs(Model *m, const LbsWeights *w)
{
    LbsWeights own = {0};
    Frames F;
    int rc = skinning_begin(m, &w, &own, &F);
    if (rc) return rc;
    for (int v = 0; v < m->mesh.nv; v++) {
        const double *p = m->rest + 3 * v;
        double *o = m->mesh.xyz + 3 * v;
        int j = skinned_joint(m, &F, w, v, o);
        if (j < 0) continue;
        double a[3], b[3], t = w->w[v];
        int pp = m->joints[j].parent_part;
        xform_point(pp >= 0 ? &F.part[pp] : &xform_identity, p, a);
        xform_point(&F.child[j], p, b);
        for (int k = 0; k < 3; k++) o[k] = (1 - t) * a[k] + t * b[k];
    }
    frames_free(&F);
    lbs_weights_free(&own);
    return GEOM_OK;
}

/* ----- dual-quaternion skinning --------------------------------------------------------- */

int pose_apply_dqs(Model *m, const LbsWeights *w)
{
    LbsWeights own = {0};
    Frames F;
    int rc = skinning_begin(m, &w, &own, &F);
    if (rc) return rc;
    /* per joint: the parent side's and the child side's dual quaternions */
    int nj = m->njoints;
    DualQuat *dq = malloc(2 * ((size_t)nj + 1) * sizeof *dq);
    if (!dq) {
        frames_free(&F);
        lbs_weights_free(&own);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    for (int j = 0; j < nj; j++) {
        int pp = m->joints[j].parent_part;
        const Xform *pa = pp >= 0 ? &F.part[pp] : &xform_identity;
        dq_from_rigid(pa->r, pa->t, &dq[2 * j]);
        dq_from_rigid(F.child[j].r, F.child[j].t, &dq[2 * j + 1]);
    }
    double *out = malloc(3 * ((size_t)m->mesh.nv + 1) * sizeof(double));
    if (!out) rc = geom_fail(GEOM_ENOMEM, "out of memory");
    for (int v = 0; v < m->mesh.nv && !rc; v++) {
        const double *p = m->rest + 3 * v;
        double *o = out + 3 * v;
        int j = skinned_joint(m, &F, w, v, o);
        if (j < 0) continue;
        double t = w->w[v], ws[2] = {1 - t, t};
        DualQuat b;
        if (!isfinite(t) || dq_blend(2, &dq[2 * j], ws, &b))
            rc = geom_fail(GEOM_EINVAL, "vertex %d's weight %g for joint %s gives no rotation", v, t, joint_label(m, j));
        else
            dq_apply(&b, p, o);
    }
    if (!rc) memcpy(m->mesh.xyz, out, 3 * (size_t)m->mesh.nv * sizeof(double));
    free(out);
    free(dq);
    frames_free(&F);
    lbs_weights_free(&own);
    return rc;
}

/* ----- setting a pose ------------------------------------------------------------------------ */

int pose_default_volume_level(Model *m, int level)
{
    if (level < 0 || level > POSE_MAX_VOLUME_LEVEL)
        return geom_fail(GEOM_EINVAL, "volume level %d is not in 0..%d", level, POSE_MAX_VOLUME_LEVEL);
    for (int j = 0; j < m->njoints; j++)
        if (!m->joints[j].level_given) m->joints[j].volume_level = level;
    return GEOM_OK;
}

int pose_skin(Model *m, int method, LbsWeights *w)
{
    int rc = 0;
    if (w->nv != m->mesh.nv) {
        lbs_weights_free(w);
        rc = lbs_weights(m, 0, w);
    }
    if (rc == 0) rc = method == POSE_DQS ? pose_apply_dqs(m, w) : pose_apply_lbs(m, w);
    return rc;
}

int pose_set(Model *m, const double *angles, int method, const MuscleEffect *effects, LbsWeights *w)
{
    int nj = m->njoints;
    double *old = malloc(sizeof(double) * 6 * (size_t)(nj ? nj : 1));
    if (!old) return geom_fail(GEOM_ENOMEM, "out of memory");
    double *old_shift = old + 3 * (size_t)nj;
    for (int j = 0; j < nj; j++) memcpy(old + 3 * j, m->joints[j].angle, sizeof(double) * 3);
    for (int j = 0; j < nj; j++) memcpy(m->joints[j].angle, angles + 3 * j, sizeof(double) * 3);
    for (int j = 0; j < nj; j++) memcpy(old_shift + 3 * j, m->joints[j].shift, sizeof(double) * 3);
    int rc = method == POSE_PLATES ? pose_apply(m, effects) : pose_skin(m, method, w);
    if (rc) {
        for (int j = 0; j < nj; j++) memcpy(m->joints[j].angle, old + 3 * j, sizeof(double) * 3);
        restore_shifts(m, old_shift);
    }
    free(old);
    return rc;
}
