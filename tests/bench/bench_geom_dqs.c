/* bench_geom_dqs.c — the time of one pose by dual-quaternion skinning beside linear blend
 * skinning, on a body-sized chain of tubes (the volume table itself is volume-table.lsp). */
#include "arm_model.h"
#include "geom/measure.h"
#include "geom/pose.h"

#include <stdio.h>
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* nparts tubes of 15 rings (12-gons, 2 apart) joined by joint rings: about a body's vertices */
static void chain_make(Model *m, int nparts, int rings_per_part, int sides)
{
    int n = nparts * rings_per_part + (nparts - 1);
    RingSpec *rs = malloc((size_t)n * sizeof *rs);
    char **pn = malloc((size_t)nparts * sizeof *pn), **jn = malloc((size_t)nparts * sizeof *jn);
    int k = 0;
    double x = 0;
    for (int p = 0; p < nparts; p++) {
        for (int i = 0; i < rings_per_part; i++, x += 2) {
            int role = i == 0 || i == rings_per_part - 1 ? RING_CONNECTION : RING_PLATE;
            rs[k++] = (RingSpec){x, 3 + 0.5 * sin(x / 7), p, role};
        }
        if (p + 1 < nparts) { rs[k++] = (RingSpec){x, 3, p, RING_JOINT}; x += 2; }
        pn[p] = malloc(16); snprintf(pn[p], 16, "part%d", p);
        jn[p] = malloc(16); snprintf(jn[p], 16, "joint%d", p);
    }
    arm_build(m, rs, n, sides, (const char *const *)pn, nparts, (const char *const *)jn, nparts - 1);
    for (int p = 0; p < nparts; p++) { free(pn[p]); free(jn[p]); }
    free(pn); free(jn); free(rs);
}

int main(void)
{
    (void)arm_make;   /* the header's small arm is not used here */
    Model m;
    chain_make(&m, 10, 15, 12);
    for (int j = 0; j < m.njoints; j++) {
        m.joints[j].angle[0] = 20;
        m.joints[j].angle[1] = 30 + 5 * (j % 3);
        m.joints[j].angle[2] = 10;
    }
    LbsWeights w;
    if (lbs_weights(&m, 0, &w)) { printf("lbs_weights failed: %s\n", geom_error_message()); return 1; }
    const int reps = 200;
    double v0 = mesh_volume(&m.mesh), t0 = now();
    for (int r = 0; r < reps; r++) pose_apply_lbs(&m, &w);
    double lbs = (now() - t0) / reps * 1e6, vl = mesh_volume(&m.mesh);
    t0 = now();
    int rc = 0;
    for (int r = 0; r < reps && !rc; r++) rc = pose_apply_dqs(&m, &w);
    if (rc) { printf("pose_apply_dqs failed: %s\n", geom_error_message()); return 1; }
    double dqs = (now() - t0) / reps * 1e6, vd = mesh_volume(&m.mesh);
    printf("skinning a body-sized chain (%d vertices, %d joints, all bent and twisted):\n"
           "  pose_apply_lbs %.0f us (control polyhedron volume %+.2f %%)\n"
           "  pose_apply_dqs %.0f us (control polyhedron volume %+.2f %%)\n",
           m.mesh.nv, m.njoints, lbs, 100 * (vl - v0) / v0, dqs, 100 * (vd - v0) / v0);
    lbs_weights_free(&w);
    model_free(&m);
    return 0;
}
