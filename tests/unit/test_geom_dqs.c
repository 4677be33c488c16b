/* test_geom_dqs.c — dual-quaternion skinning: the dual-quaternion algebra against rigid
 * motions computed by hand, and pose_apply_dqs on the test arm beside pose_apply_lbs: one
 * joint at weight 1 is the exact rigid rotation, weights 1/2 about a common pivot give the
 * half-angle rotation, a twist keeps every vertex's distance to the axis (the candy wrapper
 * LBS collapses), angle 0 is the identity, bad weights are refused. */
#include "arm_model.h"
#include "check.h"
#include "geom/dqs.h"
#include "geom/pose.h"

#include <stdio.h>

static const double PI = 3.14159265358979323846;

/* rotation by deg about the unit axis (ax, ay, az), row-major (Rodrigues) */
static void rot(double ax, double ay, double az, double deg, double r[9])
{
    double a = deg * PI / 180, c = cos(a), s = sin(a), k = 1 - c;
    double m[9] = {c + ax * ax * k,      ax * ay * k - az * s, ax * az * k + ay * s,
                   ay * ax * k + az * s, c + ay * ay * k,      ay * az * k - ax * s,
                   az * ax * k - ay * s, az * ay * k + ax * s, c + az * az * k};
    memcpy(r, m, sizeof m);
}

static double dist3(const double a[3], const double b[3])
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

static void test_quaternions(void)
{
    /* angles that take each branch of the matrix-to-quaternion conversion, up to a half turn */
    static const double axes[][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.6, 0, 0.8}, {0.48, 0.6, 0.64}};
    static const double degs[] = {0, 30, 90, 135, 179, 180};
    double worst = 0, worst_q = 0;
    for (int a = 0; a < 5; a++)
        for (int d = 0; d < 6; d++) {
            double r[9], q[4], back[9];
            rot(axes[a][0], axes[a][1], axes[a][2], degs[d], r);
            quat_from_matrix(r, q);
            quat_to_matrix(q, back);
            for (int i = 0; i < 9; i++) worst = fmax(worst, fabs(back[i] - r[i]));
            /* the quaternion of angle t about n is (cos t/2, sin t/2 n) */
            double h = degs[d] * PI / 360;
            double e[4] = {cos(h), sin(h) * axes[a][0], sin(h) * axes[a][1], sin(h) * axes[a][2]};
            double sign = q[0] * e[0] + q[1] * e[1] + q[2] * e[2] + q[3] * e[3] < 0 ? -1 : 1;
            for (int i = 0; i < 4; i++) worst_q = fmax(worst_q, fabs(sign * q[i] - e[i]));
        }
    char name[160];
    snprintf(name, sizeof name, "matrix -> quaternion -> matrix, 30 rotations to 180 deg (worst %.1e)", worst);
    CHECK(name, worst < 1e-14);
    snprintf(name, sizeof name, "quaternion of angle t about n is (cos t/2, sin t/2 n) (worst %.1e)", worst_q);
    CHECK(name, worst_q < 1e-14);
    double q[4], id[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    quat_from_matrix(id, q);
    CHECK("identity matrix is the quaternion (1, 0, 0, 0) exactly", q[0] == 1 && q[1] == 0 && q[2] == 0 && q[3] == 0);
}

static void test_rigid(void)
{
    /* x -> R x + t: 90 degrees about z then (1, 2, 3): (1, 0, 0) -> (1, 3, 3), (0, 1, 0) ->
     * (0, 2, 3) */
    double r[9], t[3] = {1, 2, 3}, p[3], o[3];
    rot(0, 0, 1, 90, r);
    DualQuat q;
    dq_from_rigid(r, t, &q);
    p[0] = 1; p[1] = 0; p[2] = 0;
    dq_apply(&q, p, o);
    CHECK("rigid motion: (1,0,0) -> (1,3,3)", dist3(o, (double[3]){1, 3, 3}) < 1e-15);
    p[0] = 0; p[1] = 1;
    dq_apply(&q, p, o);
    CHECK("rigid motion: (0,1,0) -> (0,2,3)", dist3(o, (double[3]){0, 2, 3}) < 1e-15);
    double r2[9], t2[3], worst = 0;
    dq_to_rigid(&q, r2, t2);
    for (int i = 0; i < 9; i++) worst = fmax(worst, fabs(r2[i] - r[i]));
    for (int i = 0; i < 3; i++) worst = fmax(worst, fabs(t2[i] - t[i]));
    CHECK("dual quaternion -> (R, t) gives back R and t", worst < 1e-15);
    /* a general motion against the matrix */
    rot(0.48, 0.6, 0.64, 123, r);
    double t3[3] = {-4, 0.5, 7};
    dq_from_rigid(r, t3, &q);
    p[0] = 3; p[1] = -2; p[2] = 5;
    dq_apply(&q, p, o);
    double e[3];
    for (int i = 0; i < 3; i++) e[i] = r[3 * i] * p[0] + r[3 * i + 1] * p[1] + r[3 * i + 2] * p[2] + t3[i];
    CHECK("rigid motion of 123 deg about (0.48, 0.6, 0.64) plus a shift", dist3(o, e) < 1e-14);
    /* one dual quaternion at weight 1 is itself */
    DualQuat b;
    double one = 1;
    CHECK_INT("blend of one at weight 1", 0, dq_blend(1, &q, &one, &b));
    double o2[3];
    dq_apply(&b, p, o2);
    CHECK("blend of one at weight 1 is the same motion", dist3(o2, e) < 1e-14);
}

static void test_half_angle(void)
{
    /* identity and 90 degrees about z through the pivot (1, 2, 3), weights 1/2: the point
     * (4, 2, 3), 3 from the pivot, goes to pivot + 3 (cos 45, sin 45, 0); LBS's mean of
     * the two images, pivot + (1.5, 1.5, 0), is only 3 cos 45 from the pivot. */
    double id[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, zero[3] = {0, 0, 0}, r[9], t[3];
    double pv[3] = {1, 2, 3};
    rot(0, 0, 1, 90, r);
    for (int i = 0; i < 3; i++) t[i] = pv[i] - (r[3 * i] * pv[0] + r[3 * i + 1] * pv[1] + r[3 * i + 2] * pv[2]);
    DualQuat q[2], b;
    dq_from_rigid(id, zero, &q[0]);
    dq_from_rigid(r, t, &q[1]);
    double w[2] = {0.5, 0.5}, p[3] = {4, 2, 3}, o[3];
    CHECK_INT("blend 1/2, 1/2", 0, dq_blend(2, q, w, &b));
    dq_apply(&b, p, o);
    double h = sqrt(0.5), e[3] = {1 + 3 * h, 2 + 3 * h, 3};
    CHECK("half-angle: (4,2,3) -> (1 + 3/sqrt2, 2 + 3/sqrt2, 3)", dist3(o, e) < 1e-14);
    CHECK_NEAR("half-angle: distance to the pivot kept", 3, dist3(o, pv), 1e-14);
    double r2[9], t2[3], er[9];
    dq_to_rigid(&b, r2, t2);
    rot(0, 0, 1, 45, er);
    double worst = 0;
    for (int i = 0; i < 9; i++) worst = fmax(worst, fabs(r2[i] - er[i]));
    CHECK("half-angle: the blend is the 45 degree rotation", worst < 1e-15);
    CHECK_NEAR("half-angle: the pivot is fixed", 0, dist3((double[3]){r2[0] * 1 + r2[1] * 2 + r2[2] * 3 + t2[0],
                                                                       r2[3] * 1 + r2[4] * 2 + r2[5] * 3 + t2[1],
                                                                       r2[6] * 1 + r2[7] * 2 + r2[8] * 3 + t2[2]}, pv), 1e-14);
    /* weights 1/4, 3/4: the angle phi with tan(phi/2) = (3/4) sin 45 / (1/4 + (3/4) cos 45) */
    double w2[2] = {0.25, 0.75};
    CHECK_INT("blend 1/4, 3/4", 0, dq_blend(2, q, w2, &b));
    dq_to_rigid(&b, r2, t2);
    double phi = 2 * atan2(0.75 * sin(PI / 4), 0.25 + 0.75 * cos(PI / 4));
    CHECK_NEAR("blend 1/4, 3/4: the angle of the blended rotation", phi, atan2(r2[3], r2[0]), 1e-14);
    /* antipodality: -q is the same motion as q; unflipped, q and -q at 1/2 would cancel */
    DualQuat anti[2] = {q[1], q[1]};
    for (int i = 0; i < 4; i++) { anti[1].r[i] = -anti[1].r[i]; anti[1].d[i] = -anti[1].d[i]; }
    CHECK_INT("blend of q and -q", 0, dq_blend(2, anti, w, &b));
    dq_apply(&b, p, o);
    CHECK("blend of q and -q is q's motion: (4,2,3) -> (1, 5, 3)", dist3(o, (double[3]){1, 5, 3}) < 1e-14);
    double bad[2] = {0.5, -0.5};
    DualQuat same[2] = {q[0], q[0]};
    CHECK_INT("weights that cancel are refused", -1, dq_blend(2, same, bad, &b));
    double nanw[2] = {NAN, 0.5};
    CHECK_INT("a NaN weight is refused", -1, dq_blend(2, q, nanw, &b));
}

static void test_arm(void)
{
    Model m;
    arm_make(&m, 2);
    LbsWeights w;
    CHECK_INT("weights", GEOM_OK, lbs_weights(&m, 0, &w));
    int nv = m.mesh.nv;

    /* angle 0: the identity, exactly */
    CHECK_INT("dqs at rest", GEOM_OK, pose_apply_dqs(&m, &w));
    CHECK("dqs at angle 0 is the rest pose exactly", memcmp(m.mesh.xyz, m.rest, 3 * (size_t)nv * sizeof(double)) == 0);

    /* bent 90 about y (pivot (20, 0, 0)): a forearm vertex at weight 1 turns rigidly,
     * (40, 2, 0) -> (20, 2, -20); the upper arm at weight 0 stays */
    m.joints[0].angle[1] = 90;
    CHECK_INT("dqs bent 90", GEOM_OK, pose_apply_dqs(&m, &w));
    CHECK("weight 1: (40,2,0) -> (20,2,-20), the exact rigid rotation",
          dist3(m.mesh.xyz + 3 * 60, (double[3]){20, 2, -20}) < 1e-13);
    double worst = 0;
    for (int v = 0; v < nv; v++) {
        const double *p = m.rest + 3 * v, *o = m.mesh.xyz + 3 * v;
        if (w.w[v] == 1) worst = fmax(worst, dist3(o, (double[3]){20 + p[2], p[1], 20 - p[0]}));
        if (w.w[v] == 0) worst = fmax(worst, dist3(o, p));
    }
    CHECK("every vertex at weight 0 or 1 moves exactly rigidly", worst < 1e-13);
    /* the joint ring at weight 1/2: half the angle about the pivot, keeping its distance 2 */
    const double *o = m.mesh.xyz + 3 * 30;   /* (20, 2, 0) lies on the axis y: stays */
    CHECK("joint ring vertex on the bending axis stays", dist3(o, (double[3]){20, 2, 0}) < 1e-13);
    double worst_r = 0, worst_a = 0;
    for (int i = 0; i < 6; i++) {
        const double *p = m.rest + 3 * (30 + i);
        o = m.mesh.xyz + 3 * (30 + i);
        double h = PI / 4, c = cos(h), s = sin(h);
        /* Ry(45) about (20, 0, 0) */
        double e[3] = {20 + c * (p[0] - 20) + s * p[2], p[1], -s * (p[0] - 20) + c * p[2]};
        worst_a = fmax(worst_a, dist3(o, e));
        worst_r = fmax(worst_r, fabs(dist3(o, (double[3]){20, 0, 0}) - 2));
    }
    CHECK("weight 1/2: the joint ring turns by exactly half the angle", worst_a < 1e-13);
    CHECK("weight 1/2: the joint ring keeps its distance 2 from the pivot", worst_r < 1e-13);
    pose_apply_lbs(&m, &w);
    double lr = 0;
    for (int i = 0; i < 6; i++) lr = fmax(lr, fabs(dist3(m.mesh.xyz + 3 * (30 + i), (double[3]){20, 0, 0}) - 2));
    CHECK_NEAR("lbs bent 90: (20, 1, sqrt 3) goes to the mean (20 + sqrt3/2, 1, sqrt3/2), 2 - sqrt(5/2) nearer the pivot",
               2 - sqrt(1 + 3.0 / 2), lr, 1e-13);

    /* the candy wrapper: twist about the arm's own axis x. DQS keeps every vertex 2 from the
     * axis; LBS takes the joint ring to 2 cos(a/2): sqrt 2 at 90, 0 at 180 */
    m.joints[0].angle[1] = 0;
    const double twists[] = {90, 180};
    for (int k = 0; k < 2; k++) {
        double a = twists[k];
        m.joints[0].angle[0] = a;
        CHECK_INT("dqs twist", GEOM_OK, pose_apply_dqs(&m, &w));
        double wr = 0, wa = 0;
        for (int v = 0; v < nv; v++) {
            const double *p = m.rest + 3 * v;
            o = m.mesh.xyz + 3 * v;
            double rad = hypot(p[1], p[2]);
            if (rad < 1) continue;   /* the caps' centres, if any */
            wr = fmax(wr, fabs(hypot(o[1], o[2]) - 2));
            wr = fmax(wr, fabs(o[0] - p[0]));
        }
        for (int i = 0; i < 6; i++) {
            const double *p = m.rest + 3 * (30 + i);
            o = m.mesh.xyz + 3 * (30 + i);
            double h = a / 2 * PI / 180;
            double e[3] = {p[0], cos(h) * p[1] - sin(h) * p[2], sin(h) * p[1] + cos(h) * p[2]};
            wa = fmax(wa, dist3(o, e));
        }
        char name[160];
        snprintf(name, sizeof name, "dqs twist %g: every vertex stays exactly 2 from the axis, in its plane (worst %.1e)", a, wr);
        CHECK(name, wr < 1e-13);
        snprintf(name, sizeof name, "dqs twist %g: the joint ring turns by %g", a, a / 2);
        CHECK(name, wa < 1e-13);
        CHECK_INT("lbs twist", GEOM_OK, pose_apply_lbs(&m, &w));
        double lrad = hypot(m.mesh.xyz[3 * 30 + 1], m.mesh.xyz[3 * 30 + 2]);
        snprintf(name, sizeof name, "lbs twist %g: the joint ring collapses to 2 cos %g", a, a / 2);
        CHECK_NEAR(name, 2 * cos(a / 2 * PI / 180), lrad, 1e-13);
    }
    lbs_weights_free(&w);

    /* a wider band: the forearm's connection ring (x 24) has w = 27/32; twisted 90 it turns
     * by phi, tan(phi/2) = w sin 45 / (1 - w + w cos 45), and keeps radius 2 */
    CHECK_INT("weights falloff 16", GEOM_OK, lbs_weights(&m, 16, &w));
    m.joints[0].angle[0] = 90;
    CHECK_INT("dqs twist 90, falloff 16", GEOM_OK, pose_apply_dqs(&m, &w));
    double ww = 27.0 / 32, phi = 2 * atan2(ww * sin(PI / 4), 1 - ww + ww * cos(PI / 4));
    o = m.mesh.xyz + 3 * 36;   /* rest (24, 2, 0) */
    CHECK_NEAR("weight 27/32: the twist angle of the blend", phi, atan2(o[2], o[1]), 1e-13);
    CHECK_NEAR("weight 27/32: radius kept", 2, hypot(o[1], o[2]), 1e-13);

    /* bad weights leave the pose untouched */
    double *before = malloc(3 * (size_t)nv * sizeof(double));
    memcpy(before, m.mesh.xyz, 3 * (size_t)nv * sizeof(double));
    LbsWeights other = {5, w.joint, w.w};
    CHECK_INT("weights of another solid refused", GEOM_EINVAL, pose_apply_dqs(&m, &other));
    double keep = w.w[36];
    w.w[36] = NAN;
    CHECK_INT("a NaN weight refused", GEOM_EINVAL, pose_apply_dqs(&m, &w));
    CHECK("the message names the vertex, not the function", strncmp(geom_error_message(), "vertex 36's weight nan", 22) == 0);
    CHECK("a refused pose leaves the positions as they were",
          memcmp(before, m.mesh.xyz, 3 * (size_t)nv * sizeof(double)) == 0);
    w.w[36] = keep;
    free(before);
    lbs_weights_free(&w);

    /* NULL weights: the default band */
    m.joints[0].angle[0] = 0;
    m.joints[0].angle[1] = 90;
    CHECK_INT("dqs with default weights", GEOM_OK, pose_apply_dqs(&m, NULL));
    CHECK("default weights: (40,2,0) -> (20,2,-20)", dist3(m.mesh.xyz + 3 * 60, (double[3]){20, 2, -20}) < 1e-13);
    CHECK_INT("no solid refused", GEOM_EINVAL, pose_apply_dqs(NULL, NULL));
    model_free(&m);
}

int main(void)
{
    test_quaternions();
    test_rigid();
    test_half_angle();
    test_arm();
    return check_status();
}
