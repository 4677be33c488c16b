/* bench_geom_pose.c — what each posing method keeps: the volume change of the level-3
 * Doo-Sabin surface of a bent hexagonal arm for the paper's rule (control plates hold the
 * control polyhedron's volume), control plates holding the level-3 volume, and linear blend
 * skinning; then the time of one pose of a body-sized solid. */
#include "arm_model.h"
#include "geom/measure.h"
#include "geom/pose.h"
#include "geom/subdiv.h"

#include <stdio.h>
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static double surface_volume(const Mesh *m, int levels)
{
    Mesh out;
    if (mesh_subdivide(m, levels, SUBDIV_DOO_SABIN, 20000000LL, &out)) {
        fprintf(stderr, "bench_geom_pose: %s\n", geom_error_message());
        return NAN;
    }
    double v = mesh_volume(&out);
    mesh_free(&out);
    return v;
}

enum { PLATES_0, PLATES_3, LBS, NMETHODS };

/* A chain of nparts tubes (sides-gons, rings 2 apart) joined by joint rings, two control
 * plates per part (one for each neighbouring joint): about as many vertices as a body. */
static void body_make(Model *m, int nparts, int rings_per_part, int sides)
{
    int n = nparts * rings_per_part + (nparts - 1);
    RingSpec *rs = malloc((size_t)n * sizeof *rs);
    char **pn = malloc((size_t)nparts * sizeof *pn), **jn = malloc((size_t)nparts * sizeof *jn);
    int k = 0;
    double x = 0;
    for (int p = 0; p < nparts; p++) {
        for (int i = 0; i < rings_per_part; i++, x += 2) {
            int role = i == 0 || i == rings_per_part - 1 ? RING_CONNECTION : RING_PLATE;
            if ((p > 0 && i == 2) || (p + 1 < nparts && i == rings_per_part - 3)) role = RING_CONTROL;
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

static void time_body(int level)
{
    Model m;
    body_make(&m, 10, 15, 12);
    MuscleEffect *e = malloc((size_t)m.njoints * sizeof *e);
    for (int j = 0; j < m.njoints; j++) {
        m.joints[j].angle[1] = 30 + 5 * (j % 3);
        m.joints[j].angle[2] = 10;
        m.joints[j].volume_level = level;
        e[j] = (MuscleEffect){-0.2, 0.3, 1, 1.05, {0, 0, 0}, 0, {0, 0, 0}};
    }
    double v0 = mesh_volume(&m.mesh);
    int reps = level ? 3 : 200, rc = 0;
    double t0 = now();
    for (int r = 0; r < reps && !rc; r++) rc = pose_apply(&m, e);
    double us = (now() - t0) / reps * 1e6;
    if (rc) printf("pose_apply failed: %s\n", geom_error_message());
    else
        printf("pose_apply, body-sized solid (%d vertices, %d faces, %d joints, volume level %d): %.0f us"
               " (solid volume change %+.1e)\n",
               m.mesh.nv, m.mesh.nf, m.njoints, level, us, (mesh_volume(&m.mesh) - v0) / v0);
    LbsWeights w;
    if (!level && !lbs_weights(&m, 0, &w)) {
        t0 = now();
        for (int r = 0; r < reps; r++) pose_apply_lbs(&m, &w);
        printf("pose_apply_lbs, same solid: %.0f us\n", (now() - t0) / reps * 1e6);
        lbs_weights_free(&w);
    }
    free(e);
    model_free(&m);
}

static void arm_table(double pivot_z)
{
    static const char *names[NMETHODS] = {"plates, paper's rule (volume level 0)",
                                          "plates, volume level 3",
                                          "LBS, smoothstep band (default width)"};
    const int angles[3] = {45, 90, 135};
    double change[NMETHODS][3], level0[NMETHODS][3];
    Model m;
    arm_make(&m, 2);
    m.joints[0].pivot[2] = pivot_z;
    double rest0 = mesh_volume(&m.mesh), rest3 = surface_volume(&m.mesh, 3);
    for (int meth = 0; meth < NMETHODS; meth++) {
        LbsWeights w = {0};
        if (meth == LBS) lbs_weights(&m, 0, &w);
        m.joints[0].volume_level = meth == PLATES_3 ? 3 : 0;
        for (int a = 0; a < 3; a++) {
            m.joints[0].angle[1] = angles[a];
            int rc = meth == LBS ? pose_apply_lbs(&m, &w) : pose_apply(&m, NULL);
            if (rc) { printf("pose failed: %s\n", geom_error_message()); exit(1); }
            change[meth][a] = (surface_volume(&m.mesh, 3) - rest3) / rest3;
            level0[meth][a] = (mesh_volume(&m.mesh) - rest0) / rest0;
        }
        lbs_weights_free(&w);
        pose_reset(&m);
    }
    printf("pivot at (20, 0, %g)%s:\n", pivot_z, pivot_z == 0 ? " (the elbow ring's centroid)" : " (inside of the bend)");
    printf("  %-40s %19s %19s %19s\n", "method", "45 deg", "90 deg", "135 deg");
    for (int meth = 0; meth < NMETHODS; meth++) {
        printf("  %-40s", names[meth]);
        for (int a = 0; a < 3; a++) {
            double c = change[meth][a];
            /* a kept volume shows its residue rather than a signed zero */
            if (fabs(c) < 5e-6) printf("  %9.0e (%+6.2f%%)", c, 100 * level0[meth][a]);
            else printf("  %+8.3f%% (%+6.2f%%)", 100 * c, 100 * level0[meth][a]);
        }
        printf("\n");
    }
    double worst = 0;
    for (int a = 0; a < 3; a++) worst = fmax(worst, fabs(change[PLATES_3][a]));
    printf("  volume level 3: largest level-3 change %.1e (target 1e-6)\n", worst);
    model_free(&m);
}

int main(void)
{
    printf("pose: an arm of hexagons (radius 2, plates 4 apart, one control plate per part, no\n"
           "muscle), bent at the elbow about y: relative volume change of the level-3 Doo-Sabin\n"
           "surface (of the control polyhedron in brackets)\n");
    arm_table(0);
    arm_table(-2);
    time_body(0);
    time_body(3);
    return 0;
}
