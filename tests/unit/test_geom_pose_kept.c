/* test_geom_pose_kept.c — posing keeps each joint's regions and zones between calls, built
 * from the rest model: a pose must be the same whichever model was posed before, and any
 * change of the rest model (positions, volume level) must be seen by the next pose. */
#include "check.h"
#include "arm_model.h"
#include "geom/measure.h"
#include "geom/pose.h"

#include <stdio.h>
#include <stdlib.h>

static double reld(double a, double b) { return fabs(a - b) / fabs(b); }

/* The elbow's held volume at its level, posed against rest. */
static double held_error(const Model *m)
{
    double rest, posed;
    if (joint_region_volume(m, 0, -1, m->rest, &rest) || joint_region_volume(m, 0, -1, NULL, &posed))
        return INFINITY;
    return reld(posed, rest);
}

static int same_bits(const double *a, const double *b, int n)
{
    return memcmp(a, b, sizeof(double) * 3 * (size_t)n) == 0;
}

static void bend(Model *m, int level, double deg)
{
    m->joints[0].volume_level = level;
    m->joints[0].angle[1] = deg;
}

int main(void)
{
    MuscleEffect e = {-0.4, 0.6, 1, 1.1, {0, 0, 0}, 0, {0, 0, 0}};
    Model a, b, c;
    arm_make(&a, 2);
    arm_make(&b, 3);
    bend(&a, 3, 70);
    bend(&b, 3, 70);
    CHECK_INT("pose arm a at level 3", GEOM_OK, pose_apply(&a, &e));
    double *first = malloc(sizeof(double) * 3 * (size_t)a.mesh.nv);
    memcpy(first, a.mesh.xyz, sizeof(double) * 3 * (size_t)a.mesh.nv);
    CHECK("arm a holds its level-3 zone", held_error(&a) < 1e-12);

    /* another model in between, then a again: the same bits */
    CHECK_INT("pose arm b (thicker) at level 3", GEOM_OK, pose_apply(&b, &e));
    CHECK("arm b holds its own level-3 zone", held_error(&b) < 1e-12);
    CHECK_INT("pose arm a again", GEOM_OK, pose_apply(&a, &e));
    CHECK("arm a posed after b: the same positions, bit for bit", same_bits(first, a.mesh.xyz, a.mesh.nv));

    /* a copy (other arrays, same content) poses to the same bits */
    CHECK_INT("copy arm a", GEOM_OK, model_copy(&a, &c));
    CHECK_INT("pose the copy", GEOM_OK, pose_apply(&c, &e));
    CHECK("the copy poses as the original", same_bits(first, c.mesh.xyz, c.mesh.nv));
    model_free(&c);

    /* moving a rest vertex of the forearm's connection ring changes the zone's rest volume:
     * the next pose holds the new one, not the kept one */
    double before, after;
    CHECK_INT("rest zone volume before the move", GEOM_OK, joint_region_volume(&a, 0, 3, a.rest, &before));
    int v = a.rings[a.joints[0].child_ring].v[0];
    double d[3] = {0, 0.8, 0.3};
    CHECK_INT("move a connection-ring vertex", GEOM_OK, pose_move_vertex(&a, v, d, &e));
    CHECK_INT("rest zone volume after the move", GEOM_OK, joint_region_volume(&a, 0, 3, a.rest, &after));
    char name[160];
    snprintf(name, sizeof name, "the move changes the rest zone (%.9g -> %.9g)", before, after);
    CHECK(name, reld(after, before) > 1e-4);
    snprintf(name, sizeof name, "after the move the pose holds the new rest zone (error %.2g)", held_error(&a));
    CHECK(name, held_error(&a) < 1e-12);

    /* a changed volume level is a changed model: level 2's zone is held, then level 0's region */
    bend(&a, 2, 70);
    CHECK_INT("pose at level 2", GEOM_OK, pose_apply(&a, &e));
    snprintf(name, sizeof name, "level 2 after level 3: its zone held (error %.2g)", held_error(&a));
    CHECK(name, held_error(&a) < 1e-12);
    bend(&a, 0, 70);
    CHECK_INT("pose at level 0", GEOM_OK, pose_apply(&a, &e));
    snprintf(name, sizeof name, "level 0 after level 2: its region held (error %.2g)", held_error(&a));
    CHECK(name, held_error(&a) < 1e-12);

    /* other angles reuse the kept zones and still hold */
    for (int deg = 20; deg <= 140; deg += 40) {
        bend(&a, 3, deg);
        CHECK_INT("pose at level 3, another angle", GEOM_OK, pose_apply(&a, &e));
        snprintf(name, sizeof name, "level 3 at %d degrees: zone held (error %.2g)", deg, held_error(&a));
        CHECK(name, held_error(&a) < 1e-12);
    }
    free(first);
    model_free(&a);
    model_free(&b);
    return check_status();
}
