/* Null solids, glue and connection: counts, volumes against closed forms, rings, parts and
 * joints wired across a null solid, a 6-gon face glued to an 8-gon face, and a disk of faces
 * merged into one named connection face. Every result is checked closed and oriented. */
#include "check.h"
#include "plates.h"
#include "geomcheck.h"
#include "geom/glue.h"
#include "geom/measure.h"
#include "geom/plate.h"
#include "geom/skin.h"
#include <stdlib.h>

#define SQ3 1.7320508075688772
#define HEX (1.5 * SQ3)   /* area of the regular hexagon of radius 1 */

/* a prism of n-gons of radius 1 from z0 to z1 */
static Model prism(int n, double z0, double z1, const char *name)
{
    Plate a = ngon(n, 1, z0, 0), b = ngon(n, 1, z1, 0);
    const Plate *ab[2] = {&a, &b};
    Model m;
    if (skin(ab, 2, name, 1, 1, &m)) abort();
    plate_free(&a);
    plate_free(&b);
    return m;
}

static int euler(const Mesh *m) { int e = -99; mesh_euler(m, &e); return e; }

static int has_vertex(const Mesh *m, int f, int v)
{
    for (int i = 0; i < MESH_DEGREE(m, f); i++) if (MESH_FACE(m, f)[i] == v) return 1;
    return 0;
}

int main(void)
{
    /* the null solid */
    Plate h = ngon(6, 1, 2.5, 0);
    JointSpec js;
    null_solid_defaults(&js);
    js.name = "elbow";
    Model n;
    CHECK_INT("null solid builds", GEOM_OK, null_solid(&h, &js, &n));
    CHECK_INT("null V", 6, n.mesh.nv);
    CHECK_INT("null F", 2, n.mesh.nf);
    CHECK("null closed oriented", solid_ok(&n.mesh));
    CHECK_INT("null E", 6, edge_count(&n.mesh));
    CHECK_INT("null euler", 2, euler(&n.mesh));
    CHECK_NEAR("null volume", 0, mesh_volume(&n.mesh), 1e-15);
    CHECK_NEAR("null area = both faces", 2 * HEX, mesh_area(&n.mesh), 1e-14);
    double nc[3];
    mesh_centroid(&n.mesh, nc);
    CHECK_NEAR("null centroid = vertex mean (no volume)", 2.5, nc[2], 1e-15);
    CHECK_INT("null parts", 0, n.nparts);
    CHECK_INT("null joints", 1, n.njoints);
    CHECK_STR("joint name", "elbow", n.joints[0].name);
    CHECK_INT("joint ring", 0, n.joints[0].ring);
    CHECK_INT("ring role joint", RING_JOINT, n.rings[0].role);
    CHECK_INT("ring owner joint 0", 0, n.rings[0].owner);
    CHECK_NEAR("pivot = centroid z", 2.5, n.joints[0].pivot[2], 0);
    CHECK_NEAR("coefficient 0.5", 0.5, n.joints[0].coefficient, 0);
    CHECK_INT("volume level a default", 0, n.joints[0].level_given);
    CHECK_INT("parent part unset", -1, n.joints[0].parent_part);
    CHECK_INT("vpart = -1 - joint", -1, n.mesh.vpart[3]);
    CHECK_INT("start face", 0, model_find_face(&n, "START"));
    CHECK_INT("end face", 1, model_find_face(&n, "end"));
    CHECK_INT("start reversed", 5, MESH_FACE(&n.mesh, 0)[0]);
    CHECK_INT("end in plate order", 1, MESH_FACE(&n.mesh, 1)[1]);
    js.has_pivot = 1;
    js.pivot[0] = 0.5; js.pivot[1] = -1; js.pivot[2] = 2.5;
    js.coefficient = 0.4;
    Model n2;
    CHECK_INT("null with pivot", GEOM_OK, null_solid(&h, &js, &n2));
    CHECK_NEAR("given pivot", -1, n2.joints[0].pivot[1], 0);
    CHECK_NEAR("given coefficient", 0.4, n2.joints[0].coefficient, 0);
    model_free(&n2);

    /* two coaxial hexagonal prisms, z 0..2 and 3..5: a hexagonal prism z 0..5 */
    Model a = prism(6, 0, 2, "upper"), c = prism(6, 3, 5, "fore"), g;
    const Model *ac[2] = {&a, &c};
    CHECK_INT("glue two prisms", GEOM_OK, glue(ac, 2, NULL, &g));
    CHECK_INT("glued V", 24, g.mesh.nv);
    CHECK_INT("glued F = 8 + 8 - 2 + 6", 20, g.mesh.nf);
    CHECK_INT("glued E", 42, edge_count(&g.mesh));
    CHECK_INT("glued euler", 2, euler(&g.mesh));
    CHECK("glued closed oriented", solid_ok(&g.mesh));
    CHECK_NEAR("glued volume = 5 x hexagon", 5 * HEX, mesh_volume(&g.mesh), 1e-13);
    CHECK_NEAR("glued area", 2 * HEX + 6 * 5, mesh_area(&g.mesh), 1e-12);
    double gc[3];
    mesh_centroid(&g.mesh, gc);
    CHECK_NEAR("glued volume centroid z", 2.5, gc[2], 1e-14);
    CHECK_NEAR("glued volume centroid x", 0, gc[0], 1e-14);
    CHECK_INT("glued parts", 2, g.nparts);
    CHECK_STR("part 1 name", "fore", g.parts[1].name);
    CHECK_INT("glued vpart of B", 1, g.mesh.vpart[13]);
    CHECK_INT("glued rings", 4, g.nrings);
    CHECK_INT("A's end ring is a connection", RING_CONNECTION, g.rings[1].role);
    CHECK_INT("B's start ring is a connection", RING_CONNECTION, g.rings[2].role);
    CHECK_INT("B's start ring owner", 1, g.rings[2].owner);
    CHECK_INT("B's ring vertex shifted", 12, g.rings[2].v[0]);
    CHECK_INT("A's start ring stays a plate", RING_PLATE, g.rings[0].role);
    CHECK_INT("glued named", 2, g.nnamed);
    int gs = model_find_face(&g, "start"), ge = model_find_face(&g, "end");
    CHECK_INT("start is A's cap", 6, gs);
    CHECK_INT("end is B's cap", 13, ge);
    CHECK("start cap on A's vertices", has_vertex(&g.mesh, gs, 0));
    CHECK("end cap on B's vertices", has_vertex(&g.mesh, ge, 18));
    /* band quad 0 joins A's top vertex 6 and 7 with their partners above: 18 + .. */
    CHECK_INT("band quad degree", 4, MESH_DEGREE(&g.mesh, 14));
    {
        const int *q = MESH_FACE(&g.mesh, 14);
        double dz = g.mesh.xyz[3 * q[3] + 2] - g.mesh.xyz[3 * q[0] + 2];
        double dx = g.mesh.xyz[3 * q[3]] - g.mesh.xyz[3 * q[0]], dy = g.mesh.xyz[3 * q[3] + 1] - g.mesh.xyz[3 * q[0] + 1];
        CHECK_NEAR("partners straight above (dz)", 1, dz, 1e-15);
        CHECK_NEAR("partners straight above (dx)", 0, dx, 1e-15);
        CHECK_NEAR("partners straight above (dy)", 0, dy, 1e-15);
    }
    double rv;
    CHECK_INT("region across the glue", GEOM_OK, model_region_volume(&g, 1, 2, &rv));
    CHECK_NEAR("region 2..3 volume", HEX, rv, 1e-14);
    model_free(&g);

    /* a rotated partner: B turned 60 degrees about z still pairs straight across */
    Model c60;
    model_copy(&c, &c60);
    const double zaxis[3] = {0, 0, 1}, o[3] = {0, 0, 0};
    model_rotate(&c60, zaxis, 60, o);
    const Model *ac60[2] = {&a, &c60};
    CHECK_INT("glue rotated", GEOM_OK, glue(ac60, 2, NULL, &g));
    CHECK_NEAR("rotated glue volume", 5 * HEX, mesh_volume(&g.mesh), 1e-13);
    CHECK("rotated glue closed oriented", solid_ok(&g.mesh));
    model_free(&g);
    model_free(&c60);

    /* through a null solid: A, elbow, C */
    const Model *anc[3] = {&a, &n, &c};
    CHECK_INT("glue through null", GEOM_OK, glue(anc, 3, NULL, &g));
    CHECK_INT("jointed V", 30, g.mesh.nv);
    CHECK_INT("jointed F = 6 + 1 + 6 + 6 + 6 + 1", 26, g.mesh.nf);
    CHECK_INT("jointed euler", 2, euler(&g.mesh));
    CHECK("jointed closed oriented", solid_ok(&g.mesh));
    CHECK_NEAR("jointed volume = 5 x hexagon", 5 * HEX, mesh_volume(&g.mesh), 1e-13);
    CHECK_INT("jointed parts", 2, g.nparts);
    CHECK_INT("jointed joints", 1, g.njoints);
    CHECK_INT("jointed rings", 5, g.nrings);
    Joint *j = &g.joints[0];
    CHECK_INT("joint ring index", 2, j->ring);
    CHECK_INT("joint ring role", RING_JOINT, g.rings[2].role);
    CHECK_INT("joint ring owner", 0, g.rings[2].owner);
    CHECK_INT("joint parent part", 0, j->parent_part);
    CHECK_INT("joint child part", 1, j->child_part);
    CHECK_INT("joint parent ring", 1, j->parent_ring);
    CHECK_INT("joint child ring", 3, j->child_ring);
    CHECK_INT("parent ring is a connection", RING_CONNECTION, g.rings[1].role);
    CHECK_INT("child ring is a connection", RING_CONNECTION, g.rings[3].role);
    CHECK_INT("child ring owner", 1, g.rings[3].owner);
    CHECK_INT("trunk part joint", -1, g.parts[0].joint);
    CHECK_INT("child part hangs below the joint", 0, g.parts[1].joint);
    CHECK_INT("joint vertices vpart", -1, g.mesh.vpart[12]);
    CHECK_INT("child vertices vpart", 1, g.mesh.vpart[18]);
    CHECK_STR("joint keeps its name", "elbow", j->name);
    CHECK_NEAR("joint pivot kept", 2.5, j->pivot[2], 0);
    CHECK_INT("jointed named", 2, g.nnamed);
    CHECK("jointed start = A's", has_vertex(&g.mesh, model_find_face(&g, "start"), 0));
    CHECK("jointed end = C's", has_vertex(&g.mesh, model_find_face(&g, "end"), 29));
    CHECK_INT("region parent..child ring", GEOM_OK, model_region_volume(&g, 1, 3, &rv));
    CHECK_NEAR("joint region volume 2..3", HEX, rv, 1e-14);
    CHECK_INT("region whole", GEOM_OK, model_region_volume(&g, 0, 4, &rv));
    CHECK_NEAR("region whole volume", 5 * HEX, rv, 1e-13);

    /* a second joint further out: (A N C) N' D -- D hangs below the new joint, C keeps its */
    Model d = prism(6, 6, 8, "hand"), n3, g2;
    Plate h2 = ngon(6, 1, 5.5, 0);
    js.name = "wrist";
    js.has_pivot = 0;
    null_solid(&h2, &js, &n3);
    const Model *chain[3] = {&g, &n3, &d};
    CHECK_INT("glue a second joint", GEOM_OK, glue(chain, 3, NULL, &g2));
    CHECK_INT("two joints", 2, g2.njoints);
    CHECK_INT("three parts", 3, g2.nparts);
    CHECK_INT("hand below wrist", 1, g2.parts[2].joint);
    CHECK_INT("forearm still below elbow", 0, g2.parts[1].joint);
    CHECK_INT("wrist parent = forearm", 1, g2.joints[1].parent_part);
    CHECK_INT("wrist child = hand", 2, g2.joints[1].child_part);
    CHECK_INT("wrist ring", 5, g2.joints[1].ring);
    CHECK_INT("wrist ring owner", 1, g2.rings[5].owner);
    CHECK_INT("hand vertices vpart", 2, g2.mesh.vpart[g2.mesh.nv - 1]);
    CHECK_INT("wrist ring vertices vpart", -2, g2.mesh.vpart[30]);
    CHECK_INT("elbow unchanged", 2, g2.joints[0].ring);
    CHECK("two-joint closed oriented", solid_ok(&g2.mesh));
    CHECK_NEAR("two-joint volume", 8 * HEX, mesh_volume(&g2.mesh), 1e-12);
    model_free(&g2);
    model_free(&n3);
    model_free(&d);
    plate_free(&h2);
    model_free(&g);

    /* a 6-gon face to an 8-gon face: A's loop grows to 8 (midpoints on its two first
     * edges, splitting A's side quads into pentagons), then a band of 8 quads */
    Model b8 = prism(8, 3, 5, "b8");
    const Model *a8[2] = {&a, &b8};
    CHECK_INT("glue 6 to 8", GEOM_OK, glue(a8, 2, NULL, &g));
    CHECK_INT("6-8 V = 12 + 2 + 16", 30, g.mesh.nv);
    CHECK_INT("6-8 F = 8 + 10 - 2 + 8", 24, g.mesh.nf);
    CHECK_INT("6-8 E", 52, edge_count(&g.mesh));
    CHECK_INT("6-8 euler", 2, euler(&g.mesh));
    CHECK("6-8 closed oriented", solid_ok(&g.mesh));
    int pent = 0;
    for (int f = 0; f < g.mesh.nf; f++) pent += MESH_DEGREE(&g.mesh, f) == 5;
    CHECK_INT("6-8 two pentagons in A", 2, pent);
    CHECK_NEAR("6-8 new vertex 12 is a midpoint (z)", 2, g.mesh.xyz[3 * 12 + 2], 0);
    CHECK_NEAR("6-8 new vertex 12 x", 0.75, g.mesh.xyz[3 * 12], 1e-15);
    CHECK_NEAR("6-8 new vertex 12 y", SQ3 / 4, g.mesh.xyz[3 * 12 + 1], 1e-15);
    CHECK_INT("6-8 A's end ring grew to 8", 8, g.rings[1].n);
    CHECK_INT("6-8 A's end ring has the new vertex", 12, g.rings[1].v[1]);
    CHECK_INT("6-8 A's start ring stays 6", 6, g.rings[0].n);
    /* the resampled A is still a prism of volume 2 x hexagon; B is 2 x octagon */
    double v = mesh_volume(&g.mesh);
    CHECK_NEAR("6-8 volume = sliced volume", sliced_volume(&g.mesh), v, 1e-12);
    CHECK_INT("6-8 region of A", GEOM_OK, model_region_volume(&g, 0, 1, &rv));
    CHECK_NEAR("6-8 A region = 2 x hexagon", 2 * HEX, rv, 1e-14);
    CHECK_INT("6-8 region of B", GEOM_OK, model_region_volume(&g, 2, 3, &rv));
    CHECK_NEAR("6-8 B region = 2 x octagon", 2 * 2 * sqrt(2.0), rv, 1e-14);
    model_free(&g);
    /* the other way: an 8-gon face to a 6-gon face: A's loop shrinks to 6 */
    Model a8b = prism(8, 0, 2, "a8"), c6 = prism(6, 3, 5, "c6");
    const Model *a86[2] = {&a8b, &c6};
    CHECK_INT("glue 8 to 6", GEOM_OK, glue(a86, 2, NULL, &g));
    CHECK_INT("8-6 V = 16 - 2 + 12", 26, g.mesh.nv);
    CHECK_INT("8-6 F = 10 + 8 - 2 + 6", 22, g.mesh.nf);
    CHECK_INT("8-6 euler", 2, euler(&g.mesh));
    CHECK("8-6 closed oriented", solid_ok(&g.mesh));
    CHECK_INT("8-6 A's end ring shrank", 6, g.rings[1].n);
    CHECK_NEAR("8-6 volume = sliced volume", sliced_volume(&g.mesh), mesh_volume(&g.mesh), 1e-12);
    model_free(&g);
    model_free(&a8b);
    model_free(&c6);
    model_free(&b8);

    /* shrinking a loop whose faces below are triangles: a 6-to-8 skin's octagon top glued to
     * a hexagonal prism loses two loop vertices, and the two triangles under the collapsed
     * edges go: A keeps 14 - 2 faces */
    {
        Plate p6 = ngon(6, 1, 0, 0), p8 = ngon(8, 1, 1, 0);
        const Plate *pp[2] = {&p6, &p8};
        Model t68, top = prism(6, 2, 3, "top");
        skin(pp, 2, "t68", 1, 1, &t68);
        const Model *tt[2] = {&t68, &top};
        CHECK_INT("glue 6-8 skin to a hexagon", GEOM_OK, glue(tt, 2, NULL, &g));
        CHECK_INT("collapse V = 14 - 2 + 12", 24, g.mesh.nv);
        CHECK_INT("collapse F = 12 - 1 + 8 - 1 + 6", 24, g.mesh.nf);
        CHECK_INT("collapse E", 46, edge_count(&g.mesh));
        CHECK_INT("collapse euler", 2, euler(&g.mesh));
        CHECK("collapse closed oriented", solid_ok(&g.mesh));
        CHECK_INT("collapse: A's top ring now 6", 6, g.rings[1].n);
        CHECK_INT("collapse: A's bottom ring still 6", 6, g.rings[0].n);
        CHECK_NEAR("collapse volume = sliced volume", sliced_volume(&g.mesh), mesh_volume(&g.mesh), 1e-12);
        CHECK_INT("collapse named", 2, g.nnamed);
        model_free(&g);
        model_free(&t68);
        model_free(&top);
        plate_free(&p6);
        plate_free(&p8);
    }

    /* a 6-gon joint ring before an 8-gon forearm: the chain so far (A + elbow) is the trunk
     * side, so the joint ring grows to 8, and the A-to-elbow band quads under the two split
     * edges become pentagons */
    {
        Model c8 = prism(8, 3, 5, "fore8");
        const Model *anc8[3] = {&a, &n, &c8};
        CHECK_INT("glue 6, joint 6, 8", GEOM_OK, glue(anc8, 3, NULL, &g));
        CHECK("6-joint-8 closed oriented", solid_ok(&g.mesh));
        CHECK_INT("6-joint-8 V = 12 + 6 + 2 + 16", 36, g.mesh.nv);
        CHECK_INT("6-joint-8 F = 7 + 6 + 9 + 8", 30, g.mesh.nf);
        CHECK_INT("6-joint-8 euler", 2, euler(&g.mesh));
        CHECK_INT("joint ring grew to 8", 8, g.rings[g.joints[0].ring].n);
        CHECK_INT("new joint ring vertices belong to the joint", -1, g.mesh.vpart[18]);
        int pent = 0;
        for (int f = 0; f < g.mesh.nf; f++) pent += MESH_DEGREE(&g.mesh, f) == 5;
        CHECK_INT("6-joint-8 two pentagons", 2, pent);
        CHECK_INT("6-joint-8 child part", 1, g.joints[0].child_part);
        CHECK_INT("6-joint-8 child ring size", 8, g.rings[g.joints[0].child_ring].n);
        CHECK_INT("6-joint-8 parent ring size", 6, g.rings[g.joints[0].parent_ring].n);
        CHECK_NEAR("6-joint-8 volume = sliced", sliced_volume(&g.mesh), mesh_volume(&g.mesh), 1e-12);
        model_free(&g);
        /* a joint solid first: glue(elbow, forearm) grows the joint ring in both its faces */
        const Model *n8[2] = {&n, &c8};
        CHECK_INT("glue joint 6 to 8", GEOM_OK, glue(n8, 2, NULL, &g));
        CHECK("joint-8 closed oriented", solid_ok(&g.mesh));
        CHECK_INT("joint-8 V", 24, g.mesh.nv);
        CHECK_INT("joint-8 F = 1 + 9 + 8", 18, g.mesh.nf);
        CHECK_INT("joint-8 start face has 8", 8, MESH_DEGREE(&g.mesh, model_find_face(&g, "start")));
        CHECK_INT("joint-8 no parent", -1, g.joints[0].parent_part);
        CHECK_INT("joint-8 child", 0, g.joints[0].child_part);
        CHECK_INT("joint-8 forearm below the joint", 0, g.parts[0].joint);
        model_free(&g);
        model_free(&c8);
    }

    /* glue at a named face, and errors */
    const Model *bad[2] = {&a, &c};
    CHECK_INT("glue at an unknown face", GEOM_EINVAL, glue(bad, 2, "nowhere", &g));
    CHECK("unknown face message", strstr(geom_error_message(), "nowhere") != NULL);
    /* at a's start (z = 0, facing down) a part skinned downward from z = -1 */
    Model below = prism(6, -1, -3, "below");
    const Model *ab[2] = {&a, &below};
    CHECK_INT("glue at start", GEOM_OK, glue(ab, 2, "start", &g));
    CHECK("glue at start closed oriented", solid_ok(&g.mesh));
    CHECK_NEAR("glue at start: volume of the two prisms and the band", 5 * mesh_volume(&a.mesh) / 2,
               mesh_volume(&g.mesh), 1e-12);
    CHECK_INT("glue at start: named faces (B's end, a's end)", 2, g.nnamed);
    CHECK_INT("glue at start: B's end kept", 1, model_find_face(&g, "end") >= 0);
    CHECK_INT("glue at start: a's end renamed after its part", 1, model_find_face(&g, "upper-end") >= 0);
    model_free(&g);
    model_free(&below);
    /* c lies above a (z 3..5): a's start cannot meet it, whichever way c is turned */
    CHECK_INT("glue at a face the other solid lies behind", GEOM_EINVAL, glue(bad, 2, "start", &g));
    CHECK("that message says the band would turn the solid inside out",
          strstr(geom_error_message(), "inside out") != NULL);
    const Model *nn[2] = {&n, &n};
    CHECK_INT("joint to joint rejected", GEOM_EINVAL, glue(nn, 2, NULL, &g));
    CHECK_INT("one solid rejected", GEOM_EINVAL, glue(bad, 1, NULL, &g));

    /* connection: a square prism with edge midpoints (8-point plates), 3 plates z 0,1,2;
     * the four coplanar quads around the vertex (1,0,1) become one face "shoulder" */
    double sq[24] = {1, -1, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 1, 0, -1, 0, 0, -1, -1, 0, 0, -1, 0};
    Plate s0, s1, s2;
    plate_make(sq, 8, NULL, 0, &s0);
    plate_copy(&s0, &s1);
    plate_copy(&s0, &s2);
    const double up1[3] = {0, 0, 1}, up2[3] = {0, 0, 2};
    plate_translate(&s1, up1);
    plate_translate(&s2, up2);
    const Plate *sp[3] = {&s0, &s1, &s2};
    Model box, con;
    CHECK_INT("box skins", GEOM_OK, skin(sp, 3, "chest", 1, 1, &box));
    CHECK_INT("box F", 18, box.mesh.nf);
    CHECK_NEAR("box volume 8", 8, mesh_volume(&box.mesh), 1e-14);
    /* faces with x = 1: band 0 faces 0 and 1, band 1 faces 8 and 9 (the plate starts at (1,-1)) */
    int disk[4] = {0, 1, 8, 9};
    int ok4 = 1;
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 4; k++) ok4 &= box.mesh.xyz[3 * MESH_FACE(&box.mesh, disk[i])[k]] == 1;
    CHECK("the four faces lie on x = 1", ok4);
    CHECK_INT("connection builds", GEOM_OK, connection(&box, disk, 4, "shoulder", &con));
    CHECK_INT("connection V", 23, con.mesh.nv);
    CHECK_INT("connection F", 15, con.mesh.nf);
    CHECK_INT("connection euler", 2, euler(&con.mesh));
    CHECK("connection closed oriented", solid_ok(&con.mesh));
    CHECK_NEAR("connection volume still 8", 8, mesh_volume(&con.mesh), 1e-14);
    int sf = model_find_face(&con, "shoulder");
    CHECK_INT("shoulder is the last face", 14, sf);
    CHECK_INT("shoulder degree 8", 8, MESH_DEGREE(&con.mesh, sf));
    CHECK_INT("connection ring", RING_CONNECTION, con.rings[con.nrings - 1].role);
    CHECK_INT("connection ring size", 8, con.rings[con.nrings - 1].n);
    CHECK_INT("connection ring owner", 0, con.rings[con.nrings - 1].owner);
    CHECK_INT("connection ring seq: a side face", -1, con.rings[con.nrings - 1].seq);
    CHECK_INT("middle plate ring lost the vertex", 7, con.rings[1].n);
    CHECK_INT("start and end kept", 1, model_find_face(&con, "start") >= 0 && model_find_face(&con, "end") >= 0);
    double fc[3];
    face_centroid(&con.mesh, sf, fc);
    CHECK_NEAR("shoulder centroid x", 1, fc[0], 0);
    CHECK_NEAR("shoulder centroid z", 1, fc[2], 1e-15);
    /* glue an arm on it: an octagon prism along x, its start face facing the box */
    {
        Plate p0, p1;
        const double ca[3] = {2, 0, 1}, cb[3] = {4, 0, 1}, nx[3] = {1, 0, 0};
        plate_regular(8, 0.5, 0, ca, nx, 0, 0, &p0);
        plate_regular(8, 0.5, 0, cb, nx, 0, 0, &p1);
        const Plate *pp[2] = {&p0, &p1};
        Model arm, body;
        skin(pp, 2, "arm", 1, 1, &arm);
        const Model *ba[2] = {&con, &arm};
        CHECK_INT("glue at shoulder", GEOM_OK, glue(ba, 2, "shoulder", &body));
        CHECK("body closed oriented", solid_ok(&body.mesh));
        CHECK_INT("body euler", 2, euler(&body.mesh));
        CHECK_INT("body F = 15 + 10 - 2 + 8", 31, body.mesh.nf);
        CHECK_INT("shoulder name consumed", -1, model_find_face(&body, "shoulder"));
        CHECK_INT("body end = arm's end (arm face 9, after 14 box faces, less the start)", 22, model_find_face(&body, "end"));
        CHECK_INT("body names: box's start and end, arm's end", 3, body.nnamed);
        CHECK("the box's end keeps a name of its own", model_find_face(&body, "chest-end") >= 0);
        CHECK_INT("body start = box's", 12, model_find_face(&body, "start"));
        CHECK_NEAR("body volume = sliced", sliced_volume(&body.mesh), mesh_volume(&body.mesh), 1e-12);
        model_free(&body);
        model_free(&arm);
        plate_free(&p0);
        plate_free(&p1);
    }
    model_free(&con);
    /* not disks */
    int apart[2] = {0, 4};
    CHECK_INT("disconnected rejected", GEOM_EINVAL, connection(&box, apart, 2, "x", &con));
    CHECK("disconnected message", strstr(geom_error_message(), "not connected") != NULL);
    int ring8[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    CHECK_INT("an annulus rejected", GEOM_EINVAL, connection(&box, ring8, 8, "x", &con));
    int named[1] = {16};
    CHECK_INT("named face rejected", GEOM_EINVAL, connection(&box, named, 1, "x", &con));
    int one[1] = {3};
    CHECK_INT("used name rejected", GEOM_EINVAL, connection(&box, one, 1, "END", &con));
    int dup[2] = {3, 3};
    CHECK_INT("repeated face rejected", GEOM_EINVAL, connection(&box, dup, 2, "x", &con));
    int oob[1] = {99};
    CHECK_INT("out of range rejected", GEOM_EINVAL, connection(&box, oob, 1, "x", &con));
    CHECK_INT("one face names it", GEOM_OK, connection(&box, one, 1, "neck", &con));
    CHECK_INT("one face: F unchanged", 18, con.mesh.nf);
    CHECK_INT("one face: named", 17, model_find_face(&con, "neck"));
    CHECK("one face closed oriented", solid_ok(&con.mesh));
    model_free(&con);
    model_free(&box);
    plate_free(&s0);
    plate_free(&s1);
    plate_free(&s2);

    model_free(&a);
    model_free(&c);
    model_free(&n);
    plate_free(&h);
    return check_status();
}
