/* test_geom_pose_set — setting a whole pose (pose.h "setting a pose") without the
 * interpreter: pose_set by each method and its rollback on failure, the default volume level
 * for the joints that were not given one, and the flag that says so carried by glue. */
#include "check.h"
#include "arm_model.h"
#include "plates.h"
#include "geom/glue.h"
#include "geom/measure.h"
#include "geom/pose.h"

#include <stdlib.h>
#include <string.h>

static int same(const double *a, const double *b, int n) { return memcmp(a, b, sizeof(double) * 3 * (size_t)n) == 0; }

static void test_pose_set_and_rollback(void)
{
    Model m;
    arm_make(&m, 1);
    int nv = m.mesh.nv;
    double angles[3] = {0, 40, 0};
    LbsWeights w = {0};
    CHECK_INT("plates: ok", GEOM_OK, pose_set(&m, angles, POSE_PLATES, NULL, &w));
    CHECK_NEAR("the angle is set", 40, m.joints[0].angle[1], 0);
    double *plates = malloc(sizeof(double) * 3 * (size_t)nv);
    memcpy(plates, m.mesh.xyz, sizeof(double) * 3 * (size_t)nv);
    /* the same as setting the angle and posing by hand */
    Model h;
    arm_make(&h, 1);
    CHECK_INT("by hand", GEOM_OK, pose_rotate_joint(&h, 0, 1, 40, NULL));
    CHECK("pose_set poses as pose_rotate_joint does", same(h.mesh.xyz, plates, nv));
    model_free(&h);
    CHECK("no weights made for the plates", w.nv == 0);
    /* a failing pose: a muscle scale of 0 is refused; angles and positions stay */
    double more[3] = {0, 70, 0};
    MuscleEffect zero = {0, 0, 0, 1, {0, 0, 0}, 0, {0, 0, 0}};
    CHECK_INT("a bad muscle effect fails", GEOM_EINVAL, pose_set(&m, more, POSE_PLATES, &zero, &w));
    CHECK_STR("its message names the joint, not a function",
              "joint elbow: the muscle effect needs finite shifts and positive scales", geom_error_message());
    CHECK_NEAR("the angle rolled back", 40, m.joints[0].angle[1], 0);
    CHECK("the positions rolled back", same(plates, m.mesh.xyz, nv));
    /* no plate scale in range keeps the volume: also rolled back */
    MuscleEffect huge = {0, 0, 5, 5, {0, 0, 0}, 0, {0, 0, 0}};
    CHECK_INT("no volume-keeping scale", GEOM_EINVAL, pose_set(&m, more, POSE_PLATES, &huge, &w));
    CHECK_NEAR("angle kept after the volume failure", 40, m.joints[0].angle[1], 0);
    CHECK("positions kept after the volume failure", same(plates, m.mesh.xyz, nv));
    /* skinning computes the weights once, for this solid */
    CHECK_INT("lbs: ok", GEOM_OK, pose_set(&m, more, POSE_LBS, NULL, &w));
    CHECK_INT("the weights were made for the solid", nv, w.nv);
    CHECK_NEAR("lbs set the angle", 70, m.joints[0].angle[1], 0);
    Model l;
    arm_make(&l, 1);
    l.joints[0].angle[1] = 70;
    CHECK_INT("lbs by hand", GEOM_OK, pose_apply_lbs(&l, NULL));
    CHECK("pose_set :lbs poses as pose_apply_lbs", same(l.mesh.xyz, m.mesh.xyz, nv));
    model_free(&l);
    int *kept = w.joint;
    CHECK_INT("dqs: ok", GEOM_OK, pose_set(&m, angles, POSE_DQS, NULL, &w));
    CHECK("the weights are reused", w.joint == kept);
    /* dqs: a NaN weight fails and rolls back */
    double *before = malloc(sizeof(double) * 3 * (size_t)nv);
    memcpy(before, m.mesh.xyz, sizeof(double) * 3 * (size_t)nv);
    int v = 0;
    while (w.joint[v] < 0) v++;
    w.w[v] = NAN;
    CHECK_INT("dqs with a NaN weight fails", GEOM_EINVAL, pose_set(&m, more, POSE_DQS, NULL, &w));
    CHECK_NEAR("dqs rolled back the angle", 40, m.joints[0].angle[1], 0);
    CHECK("dqs rolled back the positions", same(before, m.mesh.xyz, nv));
    free(before);
    /* weights of another vertex count are made again */
    lbs_weights_free(&w);
    w.nv = 3;
    w.joint = calloc(3, sizeof(int));
    w.w = calloc(3, sizeof(double));
    CHECK_INT("weights for another solid are replaced", GEOM_OK, pose_skin(&m, POSE_LBS, &w));
    CHECK_INT("now for this one", nv, w.nv);
    lbs_weights_free(&w);
    free(plates);
    model_free(&m);
}

static void test_default_volume_level(void)
{
    Model m;
    arm_make(&m, 1);
    m.joints[0].volume_level = 5;
    m.joints[0].level_given = 1;
    CHECK_INT("a level", GEOM_OK, pose_default_volume_level(&m, 2));
    CHECK_INT("a given level stays", 5, m.joints[0].volume_level);
    m.joints[0].level_given = 0;
    CHECK_INT("again", GEOM_OK, pose_default_volume_level(&m, 2));
    CHECK_INT("a default level follows", 2, m.joints[0].volume_level);
    CHECK_INT("a level out of range", GEOM_EINVAL, pose_default_volume_level(&m, POSE_MAX_VOLUME_LEVEL + 1));
    CHECK_STR("its message", "volume level 9 is not in 0..8", geom_error_message());
    CHECK_INT("nothing changed", 2, m.joints[0].volume_level);
    CHECK_INT("negative", GEOM_EINVAL, pose_default_volume_level(&m, -1));
    /* the level held changes the volume held: the region's at 0, the zone's at 1 */
    double v0, v1;
    CHECK_INT("level 0", GEOM_OK, pose_default_volume_level(&m, 0));
    CHECK_INT("volume at 0", GEOM_OK, joint_region_volume(&m, 0, -1, m.rest, &v0));
    CHECK_INT("level 1", GEOM_OK, pose_default_volume_level(&m, 1));
    CHECK_INT("volume at 1", GEOM_OK, joint_region_volume(&m, 0, -1, m.rest, &v1));
    CHECK("the two levels hold different volumes", v0 > 0 && v1 > 0 && v0 != v1);
    model_free(&m);
}

static void test_glue_keeps_the_flag(void)
{
    static const double xs[3] = {0, 1, 2}, rs[3] = {1, 1, 1}, xs2[3] = {4, 5, 6};
    Model a, b, j, out;
    CHECK_INT("upper", GEOM_OK, tube("upper", xs, rs, 3, 1, &a));
    CHECK_INT("fore", GEOM_OK, tube("fore", xs2, rs, 3, 1, &b));
    Plate p;
    double c[3] = {3, 0, 0}, nx[3] = {1, 0, 0};
    CHECK_INT("plate", GEOM_OK, plate_regular(6, 1, 0, c, nx, 0, 0, &p));
    JointSpec js;
    null_solid_defaults(&js);
    js.name = "elbow";
    js.volume_level = 3;
    js.level_given = 1;
    CHECK_INT("null solid", GEOM_OK, null_solid(&p, &js, &j));
    CHECK_INT("given on the null solid", 1, j.joints[0].level_given);
    const Model *chain[3] = {&a, &j, &b};
    CHECK_INT("glue", GEOM_OK, glue(chain, 3, NULL, &out));
    CHECK_INT("glue keeps the flag", 1, out.joints[0].level_given);
    CHECK_INT("and the level", 3, out.joints[0].volume_level);
    CHECK_INT("a default level does not replace it", GEOM_OK, pose_default_volume_level(&out, 0));
    CHECK_INT("still 3", 3, out.joints[0].volume_level);
    Model copy;
    CHECK_INT("copy", GEOM_OK, model_copy(&out, &copy));
    CHECK_INT("model_copy keeps the flag", 1, copy.joints[0].level_given);
    model_free(&copy);
    model_free(&out);
    model_free(&a); model_free(&b); model_free(&j);
    plate_free(&p);
}

int main(void)
{
    test_pose_set_and_rollback();
    test_default_volume_level();
    test_glue_keeps_the_flag();
    return check_status();
}
