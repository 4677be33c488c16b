/* Posing solids built the way a script builds them -- regular plates skinned into parts, glued
 * through null solids: the elbow keeps the region's and the whole solid's volume at every
 * angle (LBS does not), :volume-level 3 keeps the level-3 surface's volume, and a shoulder on
 * a side connection face of a chest keeps its region with the chest's ring as R_A. */
#include "check.h"
#include "plates.h"
#include "geom/glue.h"
#include "geom/measure.h"
#include "geom/plate.h"
#include "geom/pose.h"
#include "geom/skin.h"
#include "geom/subdiv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double XN[3] = {1, 0, 0}, ZN[3] = {0, 0, 1};
static const double R2[8] = {2, 2, 2, 2, 2, 2, 2, 2};   /* the radius of every plate of a tube */

static int joint_solid(const char *name, double x, double r, const double *pivot, Model *out)
{
    Plate p;
    double c[3] = {x, 0, 0};
    if (plate_regular(6, r, 0, c, XN, 0, 0, &p)) return 1;
    JointSpec s;
    null_solid_defaults(&s);
    s.name = name;
    if (pivot) { s.has_pivot = 1; for (int k = 0; k < 3; k++) s.pivot[k] = pivot[k]; }
    int rc = null_solid(&p, &s, out);
    plate_free(&p);
    return rc;
}

/* upper: x 0, 4, 8, 12 (control), 16; elbow at 20; forearm: 24, 28 (control), 32, 36, 40 */
static int glued_arm(Model *arm, const double *pivot)
{
    static const double up[] = {0, 4, 8, 12, 16}, fo[] = {24, 28, 32, 36, 40};
    Model u, e, f;
    if (tube("upper", up, R2, 5, 3, &u) || joint_solid("elbow", 20, 2, pivot, &e) || tube("forearm", fo, R2, 5, 1, &f))
        return 1;
    const Model *s[3] = {&u, &e, &f};
    int rc = glue(s, 3, NULL, arm);
    model_free(&u); model_free(&e); model_free(&f);
    return rc;
}

static double level_volume(const Mesh *m, int levels)
{
    Mesh out;
    if (mesh_subdivide(m, levels, SUBDIV_DOO_SABIN, 20000000LL, &out)) return NAN;
    double v = mesh_volume(&out);
    mesh_free(&out);
    return v;
}

static double reld(double a, double b) { return fabs(a - b) / fabs(b); }

static void test_glued_elbow(const double *pivot, const char *label)
{
    Model m;
    char name[160];
    snprintf(name, sizeof name, "%s: skin + null solid + glue", label);
    CHECK_INT(name, GEOM_OK, glued_arm(&m, pivot));
    if (m.njoints != 1) { CHECK("one joint", 0); return; }
    const Joint *J = &m.joints[0];
    CHECK("glue wired the elbow", J->parent_part == 0 && J->child_part == 1 && m.parts[1].joint == 0);
    int ra, rb, nc;
    CHECK_INT("region rings", GEOM_OK, joint_region_rings(&m, 0, &ra, &rb, &nc));
    CHECK("R_A is upper's plate at x 8, R_B forearm's at x 32",
          m.rings[ra].owner == 0 && m.rings[ra].seq == 2 && m.rings[rb].owner == 1 && m.rings[rb].seq == 2 && nc == 2);
    double v0 = mesh_volume(&m.mesh), r0;
    joint_region_volume(&m, 0, 0, m.rest, &r0);
    Model lbs;
    model_copy(&m, &lbs);
    LbsWeights w;
    lbs_weights(&lbs, 16, &w);
    for (int a = 0; a <= 150; a += 30) {
        MuscleEffect e = {-0.5 * a / 90.0, 1.0 * a / 90.0, 1, 1, {0, 0, 0}, 0, {0, 0, 0}};
        m.joints[0].angle[1] = a;
        snprintf(name, sizeof name, "%s: pose elbow %d", label, a);
        CHECK_INT(name, GEOM_OK, pose_apply(&m, &e));
        double rv, wv = mesh_volume(&m.mesh);
        joint_region_volume(&m, 0, 0, NULL, &rv);
        snprintf(name, sizeof name, "%s: region volume at %d: rest %.12g posed %.12g", label, a, r0, rv);
        CHECK(name, reld(rv, r0) < 1e-9);
        snprintf(name, sizeof name, "%s: solid volume at %d: rest %.12g posed %.12g", label, a, v0, wv);
        CHECK(name, reld(wv, v0) < 1e-9);
        lbs.joints[0].angle[1] = a;
        pose_apply_lbs(&lbs, &w);
        double lv = mesh_volume(&lbs.mesh);
        snprintf(name, sizeof name, "%s: lbs volume at %d: rest %.12g posed %.12g (%+.2f %%)", label, a, v0, lv,
                 100 * (lv - v0) / v0);
        CHECK(name, a == 0 ? reld(lv, v0) < 1e-12 : reld(lv, v0) > 1e-3);
    }
    lbs_weights_free(&w);
    model_free(&lbs);

    /* :volume-level 3 holds the level-3 surface the user sees */
    pose_reset(&m);
    m.joints[0].volume_level = 3;
    double s0 = level_volume(&m.mesh, 3);
    for (int a = 45; a <= 135; a += 45) {
        m.joints[0].angle[1] = a;
        snprintf(name, sizeof name, "%s: pose at %d with volume level 3", label, a);
        CHECK_INT(name, GEOM_OK, pose_apply(&m, NULL));
        double s = level_volume(&m.mesh, 3);
        snprintf(name, sizeof name, "%s: level-3 surface volume at %d: rest %.12g posed %.12g", label, a, s0, s);
        CHECK(name, reld(s, s0) < 1e-6);
    }
    model_free(&m);
}

/* A chest of octagons along z with a side face "shoulder" (two quads merged into a hexagon
 * facing +x), the shoulder joint and an upper arm glued to it. */
static void test_side_shoulder(void)
{
    Plate p[4];
    const Plate *pp[4] = {0};
    for (int i = 0; i < 4; i++) {
        double c[3] = {0, 0, 4.0 * i};
        plate_regular(8, 4, 0, c, ZN, -22.5, 0, &p[i]);
        pp[i] = &p[i];
    }
    Model chest, face;
    CHECK_INT("chest skinned", GEOM_OK, skin(pp, 4, "chest", 1, 1, &chest));
    for (int i = 0; i < 4; i++) plate_free(&p[i]);
    /* the two band faces between plates 1 and 2 whose centroids lie furthest along +x */
    int faces[2], nfound = 0;
    double best[2] = {-1e9, -1e9};
    for (int f = 0; f < chest.mesh.nf; f++) {
        double c[3];
        face_centroid(&chest.mesh, f, c);
        if (MESH_DEGREE(&chest.mesh, f) != 4 || c[2] < 4.5 || c[2] > 7.5) continue;
        if (c[0] + 0.01 * c[1] > best[0]) { best[1] = best[0]; faces[1] = faces[0]; best[0] = c[0] + 0.01 * c[1]; faces[0] = f; nfound++; }
        else if (c[0] + 0.01 * c[1] > best[1]) { best[1] = c[0] + 0.01 * c[1]; faces[1] = f; nfound++; }
    }
    CHECK("two side faces found", nfound >= 2);
    CHECK_INT("connection face", GEOM_OK, connection(&chest, faces, 2, "shoulder", &face));
    /* the shoulder face's centroid, for the joint and the arm to line up with */
    int sf = model_find_face(&face, "shoulder");
    double c[3];
    face_centroid(&face.mesh, sf, c);
    Model joint, upper, body;
    Plate jp;
    double jc[3] = {c[0] + 2, c[1], c[2]};
    plate_regular(6, 1.8, 0, jc, XN, 0, 0, &jp);
    JointSpec s;
    null_solid_defaults(&s);
    s.name = "shoulder";
    null_solid(&jp, &s, &joint);
    plate_free(&jp);
    Plate up[4];
    const Plate *upp[4] = {0};
    for (int i = 0; i < 4; i++) {
        double uc[3] = {c[0] + 4 + 4 * i, c[1], c[2]};
        plate_regular(6, 1.8, 0, uc, XN, 0, i == 1, &up[i]);
        upp[i] = &up[i];
    }
    skin(upp, 4, "upper", 1, 1, &upper);
    for (int i = 0; i < 4; i++) plate_free(&up[i]);
    const Model *parts[3] = {&face, &joint, &upper};
    CHECK_INT("glue at the shoulder face", GEOM_OK, glue(parts, 3, "shoulder", &body));
    int ra, rb, nc;
    CHECK_INT("shoulder region rings", GEOM_OK, joint_region_rings(&body, 0, &ra, &rb, &nc));
    CHECK("side face: R_A is the chest's connection ring itself", ra == body.joints[0].parent_ring);
    CHECK("R_B is the upper arm's ring beyond its control plate", body.rings[rb].owner == 1 && body.rings[rb].seq == 2);
    CHECK_INT("one control plate serves the shoulder", 1, nc);
    double v0 = mesh_volume(&body.mesh), r0;
    joint_region_volume(&body, 0, 0, body.rest, &r0);
    for (int a = 30; a <= 90; a += 30) {
        body.joints[0].angle[1] = -a;       /* the arm swings down */
        body.joints[0].angle[2] = a / 3.0;
        /* A side ring is its region's end: a parent shift there would deform the chest
         * outside the region, so only the arm's plate moves here. */
        MuscleEffect e = {0, 0.5 * a / 90, 1, 1.1, {0, 0, 0}, 0, {0, 0, 0}};
        char name[160];
        snprintf(name, sizeof name, "pose shoulder %d", a);
        CHECK_INT(name, GEOM_OK, pose_apply(&body, &e));
        double rv, wv = mesh_volume(&body.mesh);
        joint_region_volume(&body, 0, 0, NULL, &rv);
        snprintf(name, sizeof name, "shoulder region volume at %d: rest %.12g posed %.12g", a, r0, rv);
        CHECK(name, reld(rv, r0) < 1e-9);
        snprintf(name, sizeof name, "chest and arm volume at %d: rest %.12g posed %.12g", a, v0, wv);
        CHECK(name, reld(wv, v0) < 1e-9);
    }
    /* the chest's ring moved toward the joint ring's centroid (its side-face axis) */
    body.joints[0].angle[1] = body.joints[0].angle[2] = 0;
    MuscleEffect e = {0.5, 0, 1, 1, {0, 0, 0}, 0, {0, 0, 0}};
    double before[3], after[3], jr[3];
    const Ring *g = &body.rings[body.joints[0].parent_ring], *jg = &body.rings[body.joints[0].ring];
    before[0] = before[1] = before[2] = after[0] = after[1] = after[2] = jr[0] = jr[1] = jr[2] = 0;
    for (int i = 0; i < g->n; i++)
        for (int k = 0; k < 3; k++) before[k] += body.rest[3 * g->v[i] + k] / g->n;
    for (int i = 0; i < jg->n; i++)
        for (int k = 0; k < 3; k++) jr[k] += body.rest[3 * jg->v[i] + k] / jg->n;
    CHECK_INT("side shift", GEOM_OK, pose_apply(&body, &e));
    for (int i = 0; i < g->n; i++)
        for (int k = 0; k < 3; k++) after[k] += body.mesh.xyz[3 * g->v[i] + k] / g->n;
    double d[3] = {jr[0] - before[0], jr[1] - before[1], jr[2] - before[2]}, l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    CHECK_NEAR("side ring shifted 0.5 toward the joint ring: x", before[0] + 0.5 * d[0] / l, after[0], 1e-12);
    CHECK_NEAR("side ring shifted 0.5 toward the joint ring: z", before[2] + 0.5 * d[2] / l, after[2], 1e-12);
    model_free(&chest); model_free(&face); model_free(&joint); model_free(&upper); model_free(&body);
}

/* A joint glued on one side only: the ring still turns by its coefficient; there is no
 * region to measure. */
static void test_half_glued(void)
{
    static const double up[] = {0, 4, 8};
    Model u, e, m;
    tube("upper", up, R2, 3, -1, &u);
    joint_solid("elbow", 12, 2, NULL, &e);
    const Model *s[2] = {&u, &e};
    CHECK_INT("glue upper + elbow", GEOM_OK, glue(s, 2, NULL, &m));
    CHECK("elbow has no child yet", m.njoints == 1 && m.joints[0].child_part == -1);
    CHECK_INT("half-glued joint poses", GEOM_OK, pose_rotate_joint(&m, 0, 2, 90, NULL));
    const Ring *g = &m.rings[m.joints[0].ring];
    const double *p = m.mesh.xyz + 3 * g->v[0], *q = m.rest + 3 * g->v[0];
    /* turned 45 degrees about z through (12, 0, 0) */
    double ex = 12 + sqrt(0.5) * (q[0] - 12) - sqrt(0.5) * q[1], ey = sqrt(0.5) * (q[0] - 12) + sqrt(0.5) * q[1];
    CHECK("its ring turns by the coefficient", fabs(p[0] - ex) < 1e-12 && fabs(p[1] - ey) < 1e-12);
    double v;
    CHECK_INT("no region without a child", GEOM_EINVAL, joint_region_volume(&m, 0, 0, NULL, &v));
    CHECK("message says why", strstr(geom_error_message(), "not glued") != NULL);
    model_free(&u); model_free(&e); model_free(&m);
}

/* The faces of the band between z0 and z1 whose centroids lie furthest along dir (two). */
#define PI 3.14159265358979323846

static int side_faces(const Model *m, double z0, double z1, const double dir[3], int faces[2])
{
    double best[2] = {-1e9, -1e9};
    int n = 0;
    for (int f = 0; f < m->mesh.nf; f++) {
        double c[3];
        face_centroid(&m->mesh, f, c);
        if (MESH_DEGREE(&m->mesh, f) != 4 || c[2] < z0 || c[2] > z1) continue;
        double k = c[0] * dir[0] + 0.01 * c[1];
        if (k > best[0]) { best[1] = best[0]; faces[1] = faces[0]; best[0] = k; faces[0] = f; n++; }
        else if (k > best[1]) { best[1] = k; faces[1] = f; n++; }
    }
    return n >= 2;
}

/* shoulder at c + 2d, upper c + d {4, 8 (control), 12, 16 (control), 20}, elbow c + 24d,
 * forearm c + d {28, 32 (control), 36, 40}: the upper arm's two control plates serve the
 * shoulder and the elbow, so the regions meet at the ring at 12 without overlapping */
static int glue_arm(const Model *trunk, const char *face, const char *side, double dx, Model *out)
{
    int f = model_find_face(trunk, face);
    double c[3], d[3] = {dx, 0, 0};
    face_centroid(&trunk->mesh, f, c);
    static const double ux[] = {4, 8, 12, 16, 20}, fx[] = {28, 32, 36, 40};
    Plate up[5], fp[4], sp, ep;
    const Plate *upp[5] = {0}, *fpp[4] = {0};
    for (int i = 0; i < 5; i++) {
        double q[3] = {c[0] + ux[i] * dx, c[1], c[2]};
        plate_regular(6, 1.8, 0, q, d, 0, i == 1 || i == 3, &up[i]);
        upp[i] = &up[i];
    }
    for (int i = 0; i < 4; i++) {
        double q[3] = {c[0] + fx[i] * dx, c[1], c[2]};
        plate_regular(6, 1.6, 0, q, d, 0, i == 1, &fp[i]);
        fpp[i] = &fp[i];
    }
    double sq[3] = {c[0] + 2 * dx, c[1], c[2]}, eq[3] = {c[0] + 24 * dx, c[1], c[2]};
    plate_regular(6, 1.8, 0, sq, d, 0, 0, &sp);
    plate_regular(6, 1.7, 0, eq, d, 0, 0, &ep);
    char sn[32], en[32], un[32], fn[32];
    snprintf(sn, sizeof sn, "%s-shoulder", side); snprintf(en, sizeof en, "%s-elbow", side);
    snprintf(un, sizeof un, "%s-upper", side);    snprintf(fn, sizeof fn, "%s-forearm", side);
    JointSpec js;
    null_solid_defaults(&js);
    Model sj, ej, ua, fa;
    js.name = sn;
    null_solid(&sp, &js, &sj);
    js.name = en;
    null_solid(&ep, &js, &ej);
    skin(upp, 5, un, 1, 1, &ua);
    skin(fpp, 4, fn, 1, 1, &fa);
    const Model *chain[5] = {trunk, &sj, &ua, &ej, &fa};
    int rc = glue(chain, 5, face, out);
    for (int i = 0; i < 5; i++) plate_free(&up[i]);
    for (int i = 0; i < 4; i++) plate_free(&fp[i]);
    plate_free(&sp); plate_free(&ep);
    model_free(&sj); model_free(&ej); model_free(&ua); model_free(&fa);
    return rc;
}

static int joint_named(const Model *m, const char *name)
{
    for (int j = 0; j < m->njoints; j++)
        if (strcmp(m->joints[j].name, name) == 0) return j;
    return -1;
}

/* A chest with a shoulder face on each side and two arms: the joint tree branches at the
 * chest; every region keeps its volume, so the whole body does; each elbow follows its own
 * shoulder only. */
static void test_two_arms(void)
{
    static const double XP[3] = {1, 0, 0}, XM[3] = {-1, 0, 0};
    Plate p[5];
    const Plate *pp[5] = {0};
    for (int i = 0; i < 5; i++) {
        double c[3] = {0, 0, 4.0 * i};
        plate_regular(8, 5, 0, c, ZN, -22.5, 0, &p[i]);
        pp[i] = &p[i];
    }
    Model chest, c1, c2, b1, body;
    skin(pp, 5, "chest", 1, 1, &chest);
    for (int i = 0; i < 5; i++) plate_free(&p[i]);
    int f[2];
    CHECK("right shoulder faces", side_faces(&chest, 8.5, 11.5, XP, f));
    CHECK_INT("right shoulder face", GEOM_OK, connection(&chest, f, 2, "right-shoulder", &c1));
    CHECK("left shoulder faces", side_faces(&c1, 8.5, 11.5, XM, f));
    CHECK_INT("left shoulder face", GEOM_OK, connection(&c1, f, 2, "left-shoulder", &c2));
    CHECK_INT("right arm glued", GEOM_OK, glue_arm(&c2, "right-shoulder", "right", 1, &b1));
    CHECK_INT("left arm glued", GEOM_OK, glue_arm(&b1, "left-shoulder", "left", -1, &body));
    int rs = joint_named(&body, "right-shoulder"), re = joint_named(&body, "right-elbow");
    int ls = joint_named(&body, "left-shoulder"), le = joint_named(&body, "left-elbow");
    CHECK("four joints", body.njoints == 4 && rs >= 0 && re >= 0 && ls >= 0 && le >= 0);
    if (body.njoints != 4 || rs < 0 || re < 0 || ls < 0 || le < 0) return;
    CHECK("both shoulders hang from the chest",
          body.joints[rs].parent_part == body.joints[ls].parent_part
          && body.parts[body.joints[rs].parent_part].joint == -1);
    CHECK("each elbow below its own shoulder",
          body.parts[body.joints[re].parent_part].joint == rs && body.parts[body.joints[le].parent_part].joint == ls);
    int ra, rb, nc;
    joint_region_rings(&body, re, &ra, &rb, &nc);
    CHECK("elbow region from the upper arm's middle ring", body.rings[ra].seq == 2 && nc == 2);
    joint_region_rings(&body, rs, &ra, &rb, &nc);
    CHECK("shoulder region to the same ring", body.rings[rb].seq == 2 && nc == 1);

    double r0[4], v0 = mesh_volume(&body.mesh);
    for (int j = 0; j < 4; j++) joint_region_volume(&body, j, 0, body.rest, &r0[j]);
    double elbow_rest[3];
    pose_joint_frame(&body, le, NULL, elbow_rest);
    body.joints[rs].angle[2] = 40;  body.joints[rs].angle[1] = -30;
    body.joints[re].angle[1] = 90;
    body.joints[ls].angle[0] = 20;  body.joints[ls].angle[2] = -50;
    body.joints[le].angle[1] = 60;
    MuscleEffect e[4];
    for (int j = 0; j < 4; j++) e[j] = muscle_effect_none();
    e[re] = (MuscleEffect){-0.4, 0.8, 1, 1, {0, 0, 0}, 0, {0, 0, 0}};
    e[le] = (MuscleEffect){-0.3, 0.5, 0.95, 1.05, {0, 0, 0}, 0, {0, 0, 0}};
    e[rs].child_shift = 0.3;
    CHECK_INT("pose both arms", GEOM_OK, pose_apply(&body, e));
    for (int j = 0; j < 4; j++) {
        double v;
        joint_region_volume(&body, j, 0, NULL, &v);
        char name[160];
        snprintf(name, sizeof name, "%s region: rest %.12g posed %.12g", body.joints[j].name, r0[j], v);
        CHECK(name, reld(v, r0[j]) < 1e-9);
    }
    char name[160];
    double v = mesh_volume(&body.mesh);
    snprintf(name, sizeof name, "two-armed body volume: rest %.12g posed %.12g", v0, v);
    CHECK(name, reld(v, v0) < 1e-9);
    /* the left elbow's pivot turned with the left shoulder alone: Rz(-50) Rx(20) about its pivot */
    double pl[3], r[9], sx = sin(20 * PI / 180), cx = cos(20 * PI / 180), sz = sin(-50 * PI / 180), cz = cos(-50 * PI / 180);
    pose_joint_frame(&body, le, r, pl);
    const double *sp = body.joints[ls].pivot;
    double d[3] = {elbow_rest[0] - sp[0], elbow_rest[1] - sp[1], elbow_rest[2] - sp[2]};
    double x1[3] = {d[0], cx * d[1] - sx * d[2], sx * d[1] + cx * d[2]};
    double x2[3] = {sp[0] + cz * x1[0] - sz * x1[1], sp[1] + sz * x1[0] + cz * x1[1], sp[2] + x1[2]};
    CHECK("left elbow pivot follows the left shoulder only",
          fabs(pl[0] - x2[0]) < 1e-12 && fabs(pl[1] - x2[1]) < 1e-12 && fabs(pl[2] - x2[2]) < 1e-12);
    /* At volume level K the whole level-K surface keeps its volume, though the shoulder's and
     * the elbow's zones meet in the upper arm and the shoulders sit on side faces of the
     * chest; even with a muscle that scales the chest's side face (which level 0 cannot
     * hold: it deforms the chest outside the region). */
    e[ls].parent_scale = 1.05;
    e[rs].parent_shift = 0.2;
    Mesh rest = body.mesh;
    rest.xyz = body.rest;
    for (int K = 1; K <= 3; K++) {
        for (int j = 0; j < 4; j++) body.joints[j].volume_level = K;
        double s0 = level_volume(&rest, K);
        snprintf(name, sizeof name, "two arms at volume level %d: posed", K);
        CHECK_INT(name, GEOM_OK, pose_apply(&body, e));
        double s = level_volume(&body.mesh, K);
        snprintf(name, sizeof name, "two arms, whole level-%d surface: rest %.12g posed %.12g", K, s0, s);
        CHECK(name, reld(s, s0) < 1e-9);
        for (int j = 0; j < 4; j++) {
            double z0, z;
            joint_region_volume(&body, j, K, body.rest, &z0);
            joint_region_volume(&body, j, K, NULL, &z);
            snprintf(name, sizeof name, "two arms, level %d: the %s zone keeps %.12g", K, body.joints[j].name, z0);
            CHECK(name, reld(z, z0) < 1e-9);
        }
    }
    /* A joint at rest in a chain that moves as a whole: the right shoulder alone turns, the
     * right elbow stays straight. The elbow's zone moves rigidly, so it keeps its volume
     * with its plates as they are (the solve is skipped): every vertex of the elbow's
     * child part keeps its rest distance to every other, and the zone its rest volume. */
    for (int K = 0; K <= 3; K += 3) {
        for (int j = 0; j < 4; j++) {
            body.joints[j].volume_level = K;
            body.joints[j].angle[0] = body.joints[j].angle[1] = body.joints[j].angle[2] = 0;
            e[j] = muscle_effect_none();
        }
        body.joints[rs].angle[2] = 35;
        body.joints[rs].angle[1] = -20;
        e[rs] = (MuscleEffect){-0.3, 0.6, 1, 1.05, {0, 0, 0}, 0, {0, 0, 0}};
        snprintf(name, sizeof name, "the right shoulder alone turns, volume level %d", K);
        CHECK_INT(name, GEOM_OK, pose_apply(&body, e));
        int fore = body.joints[re].child_part, far = 0;
        double worst = 0;
        for (int a = 0; a < body.mesh.nv; a++) {
            if (body.mesh.vpart[a] != fore) continue;
            far++;
            for (int b = 0; b < a; b++) {
                if (body.mesh.vpart[b] != fore) continue;
                double dr = 0, dp = 0;
                for (int q = 0; q < 3; q++) {
                    double x = body.rest[3 * a + q] - body.rest[3 * b + q];
                    double y = body.mesh.xyz[3 * a + q] - body.mesh.xyz[3 * b + q];
                    dr += x * x; dp += y * y;
                }
                worst = fmax(worst, fabs(sqrt(dp) - sqrt(dr)));
            }
        }
        snprintf(name, sizeof name, "level %d: the straight elbow's forearm (%d vertices) moves rigidly (%.1e)", K, far, worst);
        CHECK(name, far >= 12 && worst < 1e-12);
        double z0, z, zs0, zs;
        joint_region_volume(&body, re, K, body.rest, &z0);
        joint_region_volume(&body, re, K, NULL, &z);
        joint_region_volume(&body, rs, K, body.rest, &zs0);
        joint_region_volume(&body, rs, K, NULL, &zs);
        snprintf(name, sizeof name, "level %d: the straight elbow's zone keeps %.12g, the turned shoulder's %.12g", K, z0, zs0);
        CHECK(name, reld(z, z0) < 1e-9 && reld(zs, zs0) < 1e-9);
    }
    model_free(&chest); model_free(&c1); model_free(&c2); model_free(&b1); model_free(&body);
}

int main(void)
{
    test_two_arms();
    test_half_glued();
    test_glued_elbow(NULL, "centred pivot");
    const double inside[3] = {20, 0, -1.8};   /* near the surface on the inside of the bend */
    test_glued_elbow(inside, "off-centre pivot");
    test_side_shoulder();
    return check_status();
}
