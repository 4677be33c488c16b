/* Tests of posing (README "Posing") on hand-built hexagonal arms: rotations about the pivot with
 * hand-computed coordinates, the joint ring's coefficient, frames that move with the parent,
 * reproducible poses, muscle shifts, volume kept by the control plates, and LBS beside it. */
#include "check.h"
#include "arm_model.h"
#include "geom/measure.h"
#include "geom/plate.h"
#include "geom/pose.h"

#include <stdio.h>

static void ring_center(const Model *m, int r, double c[3])
{
    const Ring *g = &m->rings[r];
    c[0] = c[1] = c[2] = 0;
    for (int i = 0; i < g->n; i++)
        for (int k = 0; k < 3; k++) c[k] += m->mesh.xyz[3 * g->v[i] + k] / g->n;
}

static int same_points(const double *a, const double *b, int n, double tol)
{
    for (int i = 0; i < 3 * n; i++)
        if (!(fabs(a[i] - b[i]) <= tol)) return 0;
    return 1;
}

static double reld(double a, double b) { return fabs(a - b) / fabs(b); }

/* Parts "a" (x -8 to -4) and "b" (1 to 5) of hexagons of radius 1 through joint "j", its
 * ring and pivot at the origin. */
static void two_part_arm(Model *m)
{
    enum { P = RING_PLATE, N = RING_CONNECTION, J = RING_JOINT };
    const RingSpec rs[] = {{-8, 1, 0, P}, {-4, 1, 0, N}, {0, 1, 0, J}, {1, 1, 1, N}, {5, 1, 1, P}};
    static const char *const parts[] = {"a", "b"};
    static const char *const joints[] = {"j"};
    arm_build(m, rs, 5, 6, parts, 2, joints, 1);
}

static void test_quarter_turn_about_origin(void)
{
    Model m;
    two_part_arm(&m);
    CHECK_INT("rotate-joint z 90 ok", GEOM_OK, pose_rotate_joint(&m, 0, 2, 90, NULL));
    double c[3];
    ring_center(&m, 3, c);
    CHECK_NEAR("child centroid (1,0,0) -> x 0", 0, c[0], 1e-15);
    CHECK_NEAR("child centroid (1,0,0) -> y 1", 1, c[1], 1e-15);
    CHECK_NEAR("child centroid (1,0,0) -> z 0", 0, c[2], 1e-15);
    const double *v = m.mesh.xyz + 3 * (3 * 6 + 0);     /* rest (1, 1, 0) */
    CHECK("child vertex (1,1,0) -> (-1,1,0)", v[0] == -1 && v[1] == 1 && v[2] == 0);
    v = m.mesh.xyz + 3 * (4 * 6 + 0);                   /* rest (5, 1, 0) */
    CHECK("child vertex (5,1,0) -> (-1,5,0)", v[0] == -1 && v[1] == 5 && v[2] == 0);
    CHECK("parent part does not move", same_points(m.mesh.xyz, m.rest, 12, 0));
    /* the joint ring turns by 0.5 x 90 = 45 degrees: (0, 1, 0) -> (-sin 45, cos 45, 0) */
    v = m.mesh.xyz + 3 * (2 * 6 + 0);
    CHECK_NEAR("joint ring vertex x at 45", -sqrt(0.5), v[0], 1e-15);
    CHECK_NEAR("joint ring vertex y at 45", sqrt(0.5), v[1], 1e-15);
    /* x applied first: x 90 then z 90 takes (5,1,0) -> (5,0,1) -> (0,5,1) */
    CHECK_INT("set x 90", GEOM_OK, pose_rotate_joint(&m, 0, 0, 90, NULL));
    v = m.mesh.xyz + 3 * (4 * 6 + 0);
    CHECK_NEAR("R = Rz Ry Rx: x", 0, v[0], 1e-15);
    CHECK_NEAR("R = Rz Ry Rx: y", 5, v[1], 1e-15);
    CHECK_NEAR("R = Rz Ry Rx: z", 1, v[2], 1e-15);
    model_free(&m);
}

static void test_frame_moves_with_parent(void)
{
    enum { P = RING_PLATE, N = RING_CONNECTION, J = RING_JOINT };
    const RingSpec rs[] = {
        {-8, 2, 0, P}, {-4, 2, 0, N}, {0, 2, 0, J},
        {4, 2, 1, N}, {8, 2, 1, P}, {12, 2, 1, P}, {16, 2, 1, N}, {20, 2, 1, J},
        {24, 2, 2, N}, {28, 2, 2, P}, {32, 2, 2, P},
    };
    static const char *const parts[] = {"chest", "upper", "forearm"};
    static const char *const joints[] = {"shoulder", "elbow"};
    Model m;
    arm_build(&m, rs, 11, 6, parts, 3, joints, 2);
    CHECK_INT("shoulder z 90", GEOM_OK, pose_rotate_joint(&m, 0, 2, 90, NULL));
    CHECK_INT("elbow y 90", GEOM_OK, pose_rotate_joint(&m, 1, 1, 90, NULL));
    double r[9], p[3], c[3];
    CHECK_INT("elbow frame", GEOM_OK, pose_joint_frame(&m, 1, r, p));
    CHECK("elbow pivot follows the shoulder: (20,0,0) -> (0,20,0)", p[0] == 0 && p[1] == 20 && p[2] == 0);
    CHECK("elbow frame turned with the shoulder (Rz 90)",
          r[0] == 0 && r[1] == -1 && r[2] == 0 && r[3] == 1 && r[4] == 0 && r[5] == 0 && r[8] == 1);
    ring_center(&m, 8, c);
    /* (24,0,0): elbow Ry 90 about (20,0,0) -> (20,0,-4); shoulder Rz 90 -> (0,20,-4) */
    CHECK_NEAR("forearm centroid x", 0, c[0], 1e-14);
    CHECK_NEAR("forearm centroid y", 20, c[1], 1e-14);
    CHECK_NEAR("forearm centroid z", -4, c[2], 1e-14);
    ring_center(&m, 6, c);
    CHECK_NEAR("upper end centroid (16,0,0) -> (0,16,0)", 0, fabs(c[0]) + fabs(c[1] - 16) + fabs(c[2]), 1e-14);
    CHECK("chest stays", same_points(m.mesh.xyz, m.rest, 12, 0));
    double a1;
    CHECK("joint angles kept", m.joints[1].angle[1] == 90 && m.joints[0].angle[2] == 90);
    /* elbow alone: the pivot is at rest */
    m.joints[0].angle[2] = 0;
    CHECK_INT("shoulder back to 0", GEOM_OK, pose_apply(&m, NULL));
    CHECK_INT("elbow frame at rest", GEOM_OK, pose_joint_frame(&m, 1, NULL, p));
    CHECK("elbow pivot at rest", p[0] == 20 && p[1] == 0 && p[2] == 0);
    ring_center(&m, 8, c);
    a1 = c[2];
    CHECK_NEAR("forearm centroid after elbow alone z", -4, a1, 1e-14);
    model_free(&m);
}

static void test_joint_ring_coefficient(void)
{
    Model m;
    arm_make(&m, 2);
    for (int t = 0; t < 2; t++) {
        double coef = t ? 0.25 : 0.5, ang = t ? 80 : 60, a = coef * ang * 3.14159265358979323846 / 180;
        m.joints[0].coefficient = coef;
        CHECK_INT("elbow y ok", GEOM_OK, pose_rotate_joint(&m, 0, 1, ang, NULL));
        double worst = 0;
        for (int i = 0; i < 6; i++) {
            int v = 5 * 6 + i;
            const double *q = m.rest + 3 * v, *p = m.mesh.xyz + 3 * v;
            double dx = q[0] - 20, e[3] = {20 + cos(a) * dx + sin(a) * q[2], q[1], -sin(a) * dx + cos(a) * q[2]};
            for (int k = 0; k < 3; k++) worst = fmax(worst, fabs(p[k] - e[k]));
        }
        char name[80];
        snprintf(name, sizeof name, "joint ring turns by %g x %g = %g degrees", coef, ang, coef * ang);
        CHECK_NEAR(name, 0, worst, 1e-13);
    }
    model_free(&m);
}

static void test_child_turns_and_regions(void)
{
    Model m;
    arm_make(&m, 2);
    int ra, rb, nc;
    CHECK_INT("region rings ok", GEOM_OK, joint_region_rings(&m, 0, &ra, &rb, &nc));
    CHECK_INT("R_A is the ring beyond the upper control plate (x = 8)", 2, ra);
    CHECK_INT("R_B is the ring beyond the forearm control plate (x = 32)", 8, rb);
    CHECK_INT("two control plates serve the elbow", 2, nc);
    CHECK_INT("elbow y 90", GEOM_OK, pose_rotate_joint(&m, 0, 1, 90, NULL));
    double c[3];
    ring_center(&m, 10, c);
    CHECK_NEAR("forearm end (40,0,0) -> (20,0,-20): x", 20, c[0], 1e-13);
    CHECK_NEAR("forearm end (40,0,0) -> (20,0,-20): z", -20, c[2], 1e-13);
    const double *v = m.mesh.xyz + 3 * (10 * 6 + 1), *q = m.rest + 3 * (10 * 6 + 1);
    CHECK_NEAR("forearm vertex: x' = 20 + z", 20 + q[2], v[0], 1e-13);
    CHECK_NEAR("forearm vertex: z' = -(x - 20)", -(q[0] - 20), v[2], 1e-13);
    CHECK("upper plates outside the region stay", same_points(m.mesh.xyz, m.rest, 18, 0));
    CHECK("upper connection ring stays", same_points(m.mesh.xyz + 3 * 24, m.rest + 3 * 24, 6, 0));
    double r0 = hypot(m.rest[3 * 18 + 1], m.rest[3 * 18 + 2]), r1 = hypot(m.mesh.xyz[3 * 18 + 1], m.mesh.xyz[3 * 18 + 2]);
    printf("PASS control plate radius at 90: rest %.6f posed %.6f\n", r0, r1);
    CHECK("upper control plate scaled up to keep volume", r1 > r0 * 1.001);
    model_free(&m);
}

static void test_reproducible(void)
{
    Model m;
    arm_make(&m, 2);
    int nv = m.mesh.nv;
    MuscleEffect e1 = {0.3, 0.7, 1.1, 0.9, {0, 0, 0}, 0, {0, 0, 0}}, e2 = {-1.0, 1.5, 0.95, 1.05, {0, 0, 0}, 0, {0, 0, 0}};
    double *direct = malloc(3 * (size_t)nv * sizeof(double));
    m.joints[0].angle[1] = 120;
    m.joints[0].angle[0] = 10;
    CHECK_INT("pose b", GEOM_OK, pose_apply(&m, &e2));
    memcpy(direct, m.mesh.xyz, 3 * (size_t)nv * sizeof(double));
    pose_reset(&m);
    CHECK("reset gives the rest positions", same_points(m.mesh.xyz, m.rest, nv, 0));
    CHECK("reset zeroes the angles", m.joints[0].angle[0] == 0 && m.joints[0].angle[1] == 0);
    m.joints[0].angle[1] = 45;
    CHECK_INT("pose a", GEOM_OK, pose_apply(&m, &e1));
    CHECK("pose a differs from pose b", !same_points(m.mesh.xyz, direct, nv, 1e-6));
    m.joints[0].angle[1] = 120;
    m.joints[0].angle[0] = 10;
    CHECK_INT("pose b after a", GEOM_OK, pose_apply(&m, &e2));
    CHECK("pose(a) then pose(b) == pose(b)", memcmp(m.mesh.xyz, direct, 3 * (size_t)nv * sizeof(double)) == 0);
    free(direct);
    model_free(&m);
}

static void test_muscle_shifts(void)
{
    Model m;
    arm_make(&m, 2);
    MuscleEffect e = {1.5, 2.0, 1.2, 1.0, {0, 0, 0}, 0, {0, 0, 0}};
    CHECK_INT("muscle at 0 degrees", GEOM_OK, pose_apply(&m, &e));
    double c[3];
    ring_center(&m, 4, c);
    CHECK_NEAR("parent plate moves +1.5 toward the joint (x 16 -> 17.5)", 17.5, c[0], 1e-13);
    ring_center(&m, 6, c);
    CHECK_NEAR("child plate moves 2 toward the joint (x 24 -> 22)", 22, c[0], 1e-13);
    const double *v = m.mesh.xyz + 3 * (4 * 6);
    CHECK("parent plate scaled 1.2 about its centroid: (16,2,0) -> (17.5,2.4,0)",
          fabs(v[0] - 17.5) < 1e-13 && fabs(v[1] - 2.4) < 1e-13 && fabs(v[2]) < 1e-13);
    v = m.mesh.xyz + 3 * (6 * 6);
    CHECK("child plate keeps its size: (24,2,0) -> (22,2,0)",
          fabs(v[0] - 22) < 1e-13 && fabs(v[1] - 2) < 1e-13);
    CHECK("other plates do not shift", same_points(m.mesh.xyz, m.rest, 18, 0)
          && same_points(m.mesh.xyz + 3 * 48, m.rest + 3 * 48, 18, 0));
    CHECK("joint ring does not shift", same_points(m.mesh.xyz + 3 * 30, m.rest + 3 * 30, 6, 0));

    /* bent 90 about y: the child's axis turns with it */
    m.joints[0].angle[1] = 90;
    CHECK_INT("muscle at 90 degrees", GEOM_OK, pose_apply(&m, &e));
    ring_center(&m, 4, c);
    CHECK_NEAR("parent plate still at x 17.5", 17.5, c[0], 1e-13);
    ring_center(&m, 6, c);
    CHECK("child plate (22,0,0) turned: (20,0,-2)", fabs(c[0] - 20) < 1e-13 && fabs(c[1]) < 1e-13 && fabs(c[2] + 2) < 1e-13);

    /* sums over axes */
    MuscleEffect s = muscle_effect_none(), ax = {0.5, -0.25, 1.1, 0.8, {0, 0, 0}, 0, {0, 0, 0}};
    muscle_effect_add(&s, &ax);
    muscle_effect_add(&s, &ax);
    CHECK("effects summed over axes",
          s.parent_shift == 1.0 && s.child_shift == -0.5 && fabs(s.parent_scale - 1.2) < 1e-15 && fabs(s.child_scale - 0.6) < 1e-15);
    model_free(&m);
}

/* A muscle's pivot shift: the joint turns about pivot + shift, which moves nothing at angle
 * 0; the shift is kept with the joint while posed, reported by the joint frame, put back by a
 * failed pose and cleared by reset and by skinning. */
static void test_pivot_shift(void)
{
    Model m;
    two_part_arm(&m);
    MuscleEffect e = muscle_effect_none();
    e.pivot_shift[0] = 1;
    CHECK_INT("a shift at angle 0", GEOM_OK, pose_apply(&m, &e));
    CHECK("at angle 0 nothing moves", same_points(m.mesh.xyz, m.rest, m.mesh.nv, 0));
    m.joints[0].angle[2] = 90;
    CHECK_INT("z 90 about (1,0,0)", GEOM_OK, pose_apply(&m, &e));
    /* (5,1,0) - (1,0,0) = (4,1,0) -> Rz 90 (-1,4,0) -> + (1,0,0) = (0,4,0) */
    const double *v = m.mesh.xyz + 3 * (4 * 6 + 0);
    CHECK("child vertex (5,1,0) -> (0,4,0)", v[0] == 0 && v[1] == 4 && v[2] == 0);
    v = m.mesh.xyz + 3 * (3 * 6 + 0);                   /* rest (1, 1, 0) -> (0,0,0) */
    CHECK("child vertex (1,1,0) -> (0,0,0)", v[0] == 0 && v[1] == 0 && v[2] == 0);
    /* the joint ring turns 45 about the moved pivot: (0,1,0) -> (1 - sqrt 2, 0, 0) */
    v = m.mesh.xyz + 3 * (2 * 6 + 0);
    CHECK_NEAR("joint ring x", 1 - sqrt(2), v[0], 1e-15);
    CHECK_NEAR("joint ring y", 0, v[1], 1e-15);
    CHECK("parent part does not move", same_points(m.mesh.xyz, m.rest, 12, 0));
    double p[3];
    CHECK_INT("joint frame", GEOM_OK, pose_joint_frame(&m, 0, NULL, p));
    CHECK("the frame's pivot is the moved one", p[0] == 1 && p[1] == 0 && p[2] == 0);
    CHECK("the shift is kept with the joint", m.joints[0].shift[0] == 1 && m.joints[0].shift[1] == 0);
    /* a failed pose keeps the shift and the positions */
    double before[3 * 30];
    memcpy(before, m.mesh.xyz, sizeof before);
    MuscleEffect bad = e;
    bad.pivot_shift[1] = NAN;
    CHECK_INT("a non-finite shift fails", GEOM_EINVAL, pose_apply(&m, &bad));
    CHECK("the shift stays", m.joints[0].shift[0] == 1 && m.joints[0].shift[1] == 0);
    CHECK("the pose stays", same_points(m.mesh.xyz, before, 30, 0));
    bad = e;
    bad.child_scale = -1;
    CHECK_INT("a bad scale fails after the shift is set", GEOM_EINVAL, pose_apply(&m, &bad));
    CHECK("the shift is put back", m.joints[0].shift[0] == 1);
    /* summed over axes as vectors */
    MuscleEffect s = muscle_effect_none();
    muscle_effect_add(&s, &e);
    muscle_effect_add(&s, &e);
    CHECK("pivot shifts add", s.pivot_shift[0] == 2 && s.pivot_shift[1] == 0 && s.pivot_shift[2] == 0);
    /* skinning turns about the joint's own pivot: (5,1,0) about the origin -> (-1,5,0) */
    LbsWeights w = {0};
    CHECK_INT("LBS weights", GEOM_OK, lbs_weights(&m, 0, &w));
    CHECK_INT("LBS pose", GEOM_OK, pose_apply_lbs(&m, &w));
    CHECK("skinning clears the shift", m.joints[0].shift[0] == 0);
    v = m.mesh.xyz + 3 * (4 * 6 + 0);
    CHECK_NEAR("LBS: far child vertex about the pivot, x", -1, v[0], 1e-12);
    CHECK_NEAR("LBS: far child vertex about the pivot, y", 5, v[1], 1e-12);
    lbs_weights_free(&w);
    CHECK_INT("shifted again", GEOM_OK, pose_apply(&m, &e));
    pose_reset(&m);
    CHECK("reset clears the shift", m.joints[0].shift[0] == 0);
    /* the muscle scale multiplies the muscle's lengths: the pivot (0,0,0) + 2 x (1,0,0) */
    m.joints[0].muscle_scale = 2;
    m.joints[0].angle[2] = 90;
    CHECK_INT("z 90 about (2,0,0)", GEOM_OK, pose_apply(&m, &e));
    v = m.mesh.xyz + 3 * (4 * 6 + 0);                   /* (3,1,0) -> (-1,3,0) -> (1,3,0) */
    CHECK("muscle scale 2: (5,1,0) -> (1,3,0)", v[0] == 1 && v[1] == 3 && v[2] == 0);
    CHECK("the kept shift is scaled", m.joints[0].shift[0] == 2);
    /* scaling the solid scales the muscle scale, the pivot and the kept shift */
    CHECK_INT("scale by 3", GEOM_OK, model_scale(&m, 3, (const double[3]){0, 0, 0}));
    CHECK("muscle scale 6", m.joints[0].muscle_scale == 6 && m.joints[0].shift[0] == 6);
    CHECK_INT("posed again", GEOM_OK, pose_apply(&m, &e));
    v = m.mesh.xyz + 3 * (4 * 6 + 0);
    CHECK("the scaled solid bends as the solid did, scaled", v[0] == 3 && v[1] == 9 && v[2] == 0);
    /* a coefficient for z from the muscle: the ring turns 90 x 1 = 90 about the moved pivot
     * (6,0,0) instead of 45: (0,3,0) - (6,0,0) = (-6,3,0) -> (-3,-6,0) -> (3,-6,0) */
    MuscleEffect ez = e, c = muscle_effect_none();
    ez.coefficient_axes = AXIS_Z;
    ez.coefficient[2] = 1;
    muscle_effect_add(&c, &ez);
    CHECK("a coefficient given replaces the sum's", c.coefficient_axes == AXIS_Z && c.coefficient[2] == 1);
    CHECK_INT("ring coefficient 1 about z", GEOM_OK, pose_apply(&m, &ez));
    v = m.mesh.xyz + 3 * (2 * 6 + 0);
    CHECK_NEAR("the ring turned 90: x", 3, v[0], 1e-13);
    CHECK_NEAR("the ring turned 90: y", -6, v[1], 1e-13);
    ez.coefficient_axes = AXIS_X;                       /* given for x only: z keeps 0.5 */
    CHECK_INT("a coefficient for another axis", GEOM_OK, pose_apply(&m, &ez));
    v = m.mesh.xyz + 3 * (2 * 6 + 0);
    CHECK_NEAR("z keeps the joint's coefficient: (-6,3,0) turned 45, x", 6 - 9 * sqrt(0.5), v[0], 1e-13);
    CHECK_NEAR("z keeps the joint's coefficient: (-6,3,0) turned 45, y", -3 * sqrt(0.5), v[1], 1e-13);
    ez.coefficient[0] = INFINITY;
    CHECK_INT("a non-finite coefficient is refused", GEOM_EINVAL, pose_apply(&m, &ez));
    m.joints[0].muscle_scale = 0;
    CHECK_INT("a muscle scale of 0 is refused", GEOM_EINVAL, pose_apply(&m, &e));
    model_free(&m);
}

static void test_volume_kept(void)
{
    Model m, lbs;
    arm_make(&m, 2);
    arm_make(&lbs, 2);
    double vrest = mesh_volume(&m.mesh), rrest;
    CHECK_INT("rest region volume", GEOM_OK, joint_region_volume(&m, 0, 0, m.rest, &rrest));
    printf("PASS arm rest volume %.12g, elbow region %.12g\n", vrest, rrest);
    LbsWeights w;
    CHECK_INT("lbs weights", GEOM_OK, lbs_weights(&lbs, 0, &w));
    for (int a = 0; a <= 150; a += 30) {
        /* a muscle as in the paper: the upper plate moves away, the forearm's toward */
        MuscleEffect e = {-0.5 * a / 90.0, 1.0 * a / 90.0, 1, 1, {0, 0, 0}, 0, {0, 0, 0}};
        m.joints[0].angle[1] = a;
        char name[120];
        snprintf(name, sizeof name, "pose elbow %d", a);
        CHECK_INT(name, GEOM_OK, pose_apply(&m, &e));
        double rv, wv = mesh_volume(&m.mesh);
        joint_region_volume(&m, 0, 0, NULL, &rv);
        snprintf(name, sizeof name, "region volume at %d: rest %.12g posed %.12g", a, rrest, rv);
        CHECK(name, reld(rv, rrest) < 1e-9);
        snprintf(name, sizeof name, "solid volume at %d: rest %.12g posed %.12g", a, vrest, wv);
        CHECK(name, reld(wv, vrest) < 1e-9);
        lbs.joints[0].angle[1] = a;
        CHECK_INT("lbs pose", GEOM_OK, pose_apply_lbs(&lbs, &w));
        double lv = mesh_volume(&lbs.mesh);
        snprintf(name, sizeof name, "lbs volume at %d: rest %.12g posed %.12g (%+.3f %%)", a, vrest, lv,
                 100 * (lv - vrest) / vrest);
        CHECK(name, a == 0 ? reld(lv, vrest) < 1e-12 : reld(lv, vrest) > 1e-3);
    }
    lbs_weights_free(&w);
    model_free(&lbs);
    model_free(&m);
}

static void test_no_control_plates(void)
{
    Model m;
    arm_make(&m, 2);
    m.rings[3].role = RING_PLATE;
    m.rings[7].role = RING_PLATE;
    int ra, rb, nc;
    CHECK_INT("region rings ok", GEOM_OK, joint_region_rings(&m, 0, &ra, &rb, &nc));
    CHECK("no control plate: the region runs to the far end rings", ra == 0 && rb == 10 && nc == 0);
    double v0 = mesh_volume(&m.mesh);
    m.joints[0].angle[1] = 90;
    CHECK_INT("pose without control plates", GEOM_OK, pose_apply(&m, NULL));
    double v1 = mesh_volume(&m.mesh);
    char name[120];
    snprintf(name, sizeof name, "no control plate keeps no volume: rest %.9g posed %.9g", v0, v1);
    CHECK(name, reld(v1, v0) > 1e-3);
    model_free(&m);
}

static void test_volume_level(void)
{
    Model m;
    arm_make(&m, 2);
    m.joints[0].volume_level = 3;
    double rest3;
    CHECK_INT("rest level-3 region volume", GEOM_OK, joint_region_volume(&m, 0, 3, m.rest, &rest3));
    for (int a = 45; a <= 135; a += 45) {
        m.joints[0].angle[1] = a;
        CHECK_INT("pose with volume level 3", GEOM_OK, pose_apply(&m, NULL));
        double v3;
        joint_region_volume(&m, 0, -1, NULL, &v3);
        char name[120];
        snprintf(name, sizeof name, "level-3 region volume at %d: rest %.12g posed %.12g", a, rest3, v3);
        CHECK(name, reld(v3, rest3) < 1e-9);
    }
    model_free(&m);
}

static void test_lbs_weights(void)
{
    Model m;
    arm_make(&m, 2);
    LbsWeights w;
    CHECK_INT("lbs weights", GEOM_OK, lbs_weights(&m, 0, &w));
    CHECK("far upper vertex follows the parent", w.joint[0] == 0 && w.w[0] == 0);
    CHECK("far forearm vertex follows the child", w.joint[60] == 0 && w.w[60] == 1);
    CHECK_NEAR("joint ring vertex halfway", 0.5, w.w[30], 1e-15);
    lbs_weights_free(&w);
    CHECK_INT("lbs weights falloff 16", GEOM_OK, lbs_weights(&m, 16, &w));
    /* connection ring of the forearm at x 24: t = 4/16 + 1/2 = 3/4, smoothstep = 27/32 */
    CHECK_NEAR("falloff 16: forearm connection ring weight", 27.0 / 32, w.w[36], 1e-15);
    CHECK_NEAR("falloff 16: upper connection ring weight", 5.0 / 32, w.w[24], 1e-15);
    m.joints[0].angle[1] = 90;
    CHECK_INT("lbs pose", GEOM_OK, pose_apply_lbs(&m, &w));
    const double *v = m.mesh.xyz + 3 * 60, *q = m.rest + 3 * 60;
    CHECK("lbs: a far forearm vertex turns rigidly", fabs(v[0] - (20 + q[2])) < 1e-13 && fabs(v[2] + (q[0] - 20)) < 1e-13);
    v = m.mesh.xyz + 3 * 30;   /* joint ring vertex (20, 2, 0) at w = 1/2 stays (20, 2, 0) */
    CHECK("lbs: joint ring vertex is the mean of both transforms", fabs(v[0] - 20) < 1e-13 && fabs(v[1] - 2) < 1e-13);
    LbsWeights bad = {5, w.joint, w.w};
    CHECK_INT("lbs weights of another solid refused", GEOM_EINVAL, pose_apply_lbs(&m, &bad));
    lbs_weights_free(&w);
    model_free(&m);
}

static void test_errors(void)
{
    Model m;
    arm_make(&m, 2);
    int nv = m.mesh.nv;
    CHECK_INT("unknown joint", GEOM_EINVAL, pose_rotate_joint(&m, 3, 1, 10, NULL));
    CHECK_INT("axis 3", GEOM_EINVAL, pose_set_angle(&m, 0, 3, 10));
    CHECK_INT("NaN angle", GEOM_EINVAL, pose_set_angle(&m, 0, 1, NAN));
    m.joints[0].axes = AXIS_Y;
    CHECK_INT("axis not allowed", GEOM_EINVAL, pose_set_angle(&m, 0, 0, 10));
    CHECK("message names the joint", strstr(geom_error_message(), "elbow") != NULL);
    m.joints[0].limits[1][0] = 0;
    m.joints[0].limits[1][1] = 150;
    CHECK_INT("outside the limits", GEOM_EINVAL, pose_set_angle(&m, 0, 1, 160));
    CHECK_INT("inside the limits", GEOM_OK, pose_rotate_joint(&m, 0, 1, 30, NULL));
    double *before = malloc(3 * (size_t)nv * sizeof(double));
    memcpy(before, m.mesh.xyz, 3 * (size_t)nv * sizeof(double));
    MuscleEffect zero = {0, 0, 0, 1, {0, 0, 0}, 0, {0, 0, 0}};
    CHECK_INT("zero muscle scale", GEOM_EINVAL, pose_rotate_joint(&m, 0, 1, 60, &zero));
    CHECK("failed pose leaves the pose and the angle", memcmp(before, m.mesh.xyz, 3 * (size_t)nv * sizeof(double)) == 0
          && m.joints[0].angle[1] == 30);
    MuscleEffect huge = {0, 0, 5, 5, {0, 0, 0}, 0, {0, 0, 0}};
    int rc = pose_rotate_joint(&m, 0, 1, 60, &huge);
    CHECK_INT("no volume-keeping scale in range", GEOM_EINVAL, rc);
    CHECK("its message names the joint", strstr(geom_error_message(), "elbow") != NULL);
    printf("PASS message: %s\n", geom_error_message());
    CHECK("and leaves the pose", memcmp(before, m.mesh.xyz, 3 * (size_t)nv * sizeof(double)) == 0);
    m.parts[0].joint = 0;     /* the upper arm below its own elbow */
    CHECK_INT("cycle in the joint tree", GEOM_EINVAL, pose_apply(&m, NULL));
    CHECK("cycle message", strstr(geom_error_message(), "cycle") != NULL);
    m.parts[0].joint = -1;
    m.joints[0].volume_level = -1;
    CHECK_INT("negative volume level", GEOM_EINVAL, pose_apply(&m, NULL));
    m.joints[0].volume_level = 0;
    double d[3] = {0, 0, 1};
    CHECK_INT("move-vertex bad index", GEOM_EINVAL, pose_move_vertex(&m, nv, d, NULL));
    CHECK_INT("move-vertex", GEOM_OK, pose_move_vertex(&m, 60, d, NULL));
    CHECK_NEAR("move-vertex edits the rest position", m.rest[3 * 60 + 2] - 1, 0, 1e-15);
    /* posed at 30 about y: a rest move of +z turns into (sin 30, 0, cos 30) */
    CHECK_NEAR("move-vertex reposes: x", before[3 * 60] + 0.5, m.mesh.xyz[3 * 60], 1e-12);
    CHECK_NEAR("move-vertex reposes: z", before[3 * 60 + 2] + sqrt(0.75), m.mesh.xyz[3 * 60 + 2], 1e-12);
    double far[3] = {0, 0, 1.5e308};
    CHECK_INT("move-vertex far", GEOM_OK, pose_move_vertex(&m, 60, far, NULL));
    double keep = m.rest[3 * 60 + 2];
    CHECK_INT("move-vertex to infinity refused", GEOM_EINVAL, pose_move_vertex(&m, 60, far, NULL));
    CHECK("and the rest position kept", m.rest[3 * 60 + 2] == keep);
    m.joints[0].pivot[0] = 1.7e308;      /* at 150 degrees p - R p = 1.87 p overflows */
    m.joints[0].angle[1] = 150;
    CHECK_INT("a pose that overflows is refused", GEOM_EINVAL, pose_apply(&m, NULL));
    CHECK("overflow message", strstr(geom_error_message(), "non-finite") != NULL);
    free(before);
    model_free(&m);
}

/* The elbow has no control plate in the forearm, so its region runs over the forearm and
 * contains the wrist's control plate: the two solves are coupled and must hold together. */
static void test_coupled_regions(void)
{
    enum { P = RING_PLATE, C = RING_CONTROL, N = RING_CONNECTION, J = RING_JOINT };
    const RingSpec rs[] = {
        {0, 2, 0, P}, {4, 2, 0, C}, {8, 2, 0, N}, {12, 2, 0, J},
        {16, 2, 1, N}, {20, 2, 1, P}, {24, 2, 1, C}, {28, 2, 1, N}, {32, 2, 1, J},
        {36, 2, 2, N}, {40, 2, 2, C}, {44, 2, 2, P},
    };
    static const char *const parts[] = {"upper", "forearm", "hand"};
    static const char *const joints[] = {"elbow", "wrist"};
    Model m;
    arm_build(&m, rs, 12, 6, parts, 3, joints, 2);
    int ra, rb, nc;
    joint_region_rings(&m, 0, &ra, &rb, &nc);
    CHECK("elbow region runs to the forearm's far end", ra == 0 && rb == 7 && nc == 1);
    joint_region_rings(&m, 1, &ra, &rb, &nc);
    CHECK("wrist region from the forearm plate beyond its control plate", ra == 5 && rb == 11 && nc == 2);
    double r0[2];
    joint_region_volume(&m, 0, 0, m.rest, &r0[0]);
    joint_region_volume(&m, 1, 0, m.rest, &r0[1]);
    m.joints[0].angle[1] = 100;
    m.joints[1].angle[1] = 60;
    m.joints[1].angle[0] = 20;
    MuscleEffect e[2] = {{-0.5, 1, 1, 1, {0, 0, 0}, 0, {0, 0, 0}}, {0.3, 0.6, 1, 0.9, {0, 0, 0}, 0, {0, 0, 0}}};
    CHECK_INT("coupled pose", GEOM_OK, pose_apply(&m, e));
    for (int j = 0; j < 2; j++) {
        double v;
        joint_region_volume(&m, j, 0, NULL, &v);
        char name[120];
        snprintf(name, sizeof name, "coupled %s region: rest %.12g posed %.12g", joints[j], r0[j], v);
        CHECK(name, reld(v, r0[j]) < 1e-9);
    }
    model_free(&m);
}

/* A malformed solid is refused with a message, never walked into. */
static void test_malformed(void)
{
    Model m;
    arm_make(&m, 2);
    m.joints[0].parent_ring = 99;
    CHECK_INT("parent ring out of range", GEOM_EINVAL, pose_apply(&m, NULL));
    m.joints[0].parent_ring = 7;          /* a forearm ring */
    CHECK_INT("parent ring of the wrong part", GEOM_EINVAL, pose_apply(&m, NULL));
    CHECK("names the joint", strstr(geom_error_message(), "elbow") != NULL);
    m.joints[0].parent_ring = 4;
    m.rings[2].v[0] = 1000;
    CHECK_INT("ring vertex out of range", GEOM_EINVAL, pose_apply(&m, NULL));
    m.rings[2].v[0] = 12;
    m.mesh.vpart[3] = 5;
    CHECK_INT("part id out of range", GEOM_EINVAL, pose_apply(&m, NULL));
    m.mesh.vpart[3] = 0;
    m.joints[0].ring = 4;                 /* not a joint ring */
    CHECK_INT("joint ring of the wrong role", GEOM_EINVAL, joint_region_volume(&m, 0, 0, NULL, &(double){0}));
    m.joints[0].ring = 5;
    m.joints[0].angle[1] = INFINITY;
    CHECK_INT("infinite angle", GEOM_EINVAL, pose_apply(&m, NULL));
    m.joints[0].angle[1] = 0;
    CHECK_INT("region level too deep", GEOM_EINVAL, joint_region_volume(&m, 0, POSE_MAX_VOLUME_LEVEL + 1, NULL, &(double){0}));
    CHECK_INT("no joint 1", GEOM_EINVAL, joint_region_rings(&m, 1, NULL, NULL, NULL));
    CHECK_INT("repaired solid poses", GEOM_OK, pose_apply(&m, NULL));
    CHECK("and sits at rest", memcmp(m.mesh.xyz, m.rest, 3 * (size_t)m.mesh.nv * sizeof(double)) == 0);
    model_free(&m);
}

int main(void)
{
    test_malformed();
    test_coupled_regions();
    test_quarter_turn_about_origin();
    test_frame_moves_with_parent();
    test_joint_ring_coefficient();
    test_child_turns_and_regions();
    test_reproducible();
    test_muscle_shifts();
    test_pivot_shift();
    test_volume_kept();
    test_no_control_plates();
    test_volume_level();
    test_lbs_weights();
    test_errors();
    return check_status();
}
