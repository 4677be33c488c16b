/* A skinned and glued arm (upper arm, elbow null solid, forearm, control plates) posed by
 * the pose module: the modeller's structures carry what posing needs, and the region between
 * two rings measured here agrees with posing's own joint region. */
#include "check.h"
#include "geomcheck.h"
#include "geom/glue.h"
#include "geom/measure.h"
#include "geom/plate.h"
#include "geom/pose.h"
#include "geom/skin.h"
#include <stdlib.h>

static Plate section(int n, double r, double x, int control)
{
    Plate p;
    double c[3] = {x, 0, 0}, nx[3] = {1, 0, 0};
    if (plate_regular(n, r, 0, c, nx, 0, control, &p)) abort();
    return p;
}

int main(void)
{
    Plate u0 = section(8, 3, 0, 0), u1 = section(8, 3, 10, 1), u2 = section(8, 3, 20, 0);
    Plate f0 = section(8, 2.5, 24, 0), f1 = section(8, 2.5, 34, 1), f2 = section(8, 2.5, 44, 0);
    Plate e = section(8, 2.8, 22, 0);
    const Plate *up[3] = {&u0, &u1, &u2}, *fo[3] = {&f0, &f1, &f2};
    Model upper, fore, elbow, arm;
    CHECK_INT("upper arm skins", GEOM_OK, skin(up, 3, "upper-arm", 1, 1, &upper));
    CHECK_INT("forearm skins", GEOM_OK, skin(fo, 3, "forearm", 1, 1, &fore));
    JointSpec js;
    null_solid_defaults(&js);
    js.name = "elbow";
    CHECK_INT("elbow builds", GEOM_OK, null_solid(&e, &js, &elbow));
    const Model *chain[3] = {&upper, &elbow, &fore};
    CHECK_INT("arm glues", GEOM_OK, glue(chain, 3, NULL, &arm));
    CHECK("arm closed oriented", solid_ok(&arm.mesh));
    CHECK_INT("arm V", 56, arm.mesh.nv);
    CHECK_INT("arm F = 2 x (16 + 1) + 8 + 8", 50, arm.mesh.nf);
    CHECK_INT("arm rings", 7, arm.nrings);
    CHECK_INT("control ring of the upper arm", RING_CONTROL, arm.rings[1].role);
    CHECK_INT("control ring of the forearm", RING_CONTROL, arm.rings[5].role);

    int ra = -1, rb = -1, nc = -1;
    CHECK_INT("pose finds the joint region", GEOM_OK, joint_region_rings(&arm, 0, &ra, &rb, &nc));
    CHECK_INT("R_A = the upper arm's ring beyond its control plate", 0, ra);
    CHECK_INT("R_B = the forearm's ring beyond its control plate", 6, rb);
    CHECK_INT("two control plates serve the elbow", 2, nc);
    double mine, theirs;
    CHECK_INT("region here", GEOM_OK, model_region_volume(&arm, ra, rb, &mine));
    CHECK_INT("region in pose", GEOM_OK, joint_region_volume(&arm, 0, 0, NULL, &theirs));
    CHECK_NEAR("the two regions agree at rest", theirs, mine, 1e-9 * mine);
    double rest_total = mesh_volume(&arm.mesh);

    CHECK_INT("elbow bends 90 about y", GEOM_OK, pose_rotate_joint(&arm, 0, 1, 90, NULL));
    CHECK("posed arm closed oriented", solid_ok(&arm.mesh));
    CHECK_INT("posed region here", GEOM_OK, model_region_volume(&arm, ra, rb, &mine));
    CHECK_NEAR("posed region keeps its rest volume", theirs, mine, 1e-9 * theirs);
    CHECK_NEAR("posed arm keeps its volume", rest_total, mesh_volume(&arm.mesh), 1e-9 * rest_total);
    /* the forearm's far end turned about the pivot (22, 0, 0): x 44 -> z -22 below */
    double c[3] = {0, 0, 0};
    for (int i = 0; i < 8; i++) for (int k = 0; k < 3; k++) c[k] += arm.mesh.xyz[3 * arm.rings[6].v[i] + k] / 8;
    CHECK_NEAR("forearm end x after the bend", 22, c[0], 1e-9);
    CHECK_NEAR("forearm end z after the bend", -22, c[2], 1e-9);

    model_free(&arm);
    model_free(&upper);
    model_free(&fore);
    model_free(&elbow);
    Plate *all[7] = {&u0, &u1, &u2, &f0, &f1, &f2, &e};
    for (int i = 0; i < 7; i++) plate_free(all[i]);
    return check_status();
}
