/* Skinning: counts, volumes and areas of prisms and frustums known in closed form, a 6-gon
 * to 8-gon band, twist alignment, winding repair, rings and named faces; and the measures
 * (centroid, bounds, Euler, proximity, the region between two rings). */
#include "check.h"
#include "plates.h"
#include "geomcheck.h"
#include "geom/measure.h"
#include "geom/plate.h"
#include "geom/skin.h"
#include "geom/subdiv.h"
#include <stdlib.h>

#define SQ3 1.7320508075688772

static int count_degree(const Mesh *m, int d)
{
    int c = 0;
    for (int f = 0; f < m->nf; f++) c += MESH_DEGREE(m, f) == d;
    return c;
}

/* The face f of a as a cyclic list of coordinates equals some face of b. */
static int same_faces(const Mesh *a, const Mesh *b)
{
    if (a->nf != b->nf) return 0;
    for (int f = 0; f < a->nf; f++) {
        int d = MESH_DEGREE(a, f), found = 0;
        for (int g = 0; g < b->nf && !found; g++) {
            if (MESH_DEGREE(b, g) != d) continue;
            for (int s = 0; s < d && !found; s++) {
                int ok = 1;
                for (int i = 0; i < d && ok; i++) {
                    const double *p = a->xyz + 3 * MESH_FACE(a, f)[i], *q = b->xyz + 3 * MESH_FACE(b, g)[(i + s) % d];
                    ok = fabs(p[0] - q[0]) < 1e-12 && fabs(p[1] - q[1]) < 1e-12 && fabs(p[2] - q[2]) < 1e-12;
                }
                found = ok;
            }
        }
        if (!found) return 0;
    }
    return 1;
}

int main(void)
{
    Model m;
    int chi;

    /* hexagonal prism, radius 1, height 2: volume 3 sqrt 3, area 3 sqrt 3 + 12 */
    Plate a = ngon(6, 1, 0, 0), b = ngon(6, 1, 2, 0);
    const Plate *ab[2] = {&a, &b};
    CHECK_INT("prism skins", GEOM_OK, skin(ab, 2, "upper-arm", 1, 1, &m));
    CHECK_INT("prism V", 12, m.mesh.nv);
    CHECK_INT("prism F", 8, m.mesh.nf);
    CHECK_INT("prism E", 18, edge_count(&m.mesh));
    CHECK_INT("prism euler ok", GEOM_OK, mesh_euler(&m.mesh, &chi));
    CHECK_INT("prism euler", 2, chi);
    CHECK_INT("prism quads", 6, count_degree(&m.mesh, 4));
    CHECK_INT("prism hexagons", 2, count_degree(&m.mesh, 6));
    CHECK("prism closed oriented", solid_ok(&m.mesh));
    CHECK_NEAR("prism volume 3 sqrt 3", 3 * SQ3, mesh_volume(&m.mesh), 1e-14);
    CHECK_NEAR("prism sliced volume", 3 * SQ3, sliced_volume(&m.mesh), 1e-13);
    CHECK_NEAR("prism area", 3 * SQ3 + 12, mesh_area(&m.mesh), 1e-13);
    double c[3], lo[3], hi[3];
    mesh_centroid(&m.mesh, c);
    CHECK_NEAR("prism centroid z", 1, c[2], 1e-15);
    CHECK_NEAR("prism centroid x", 0, c[0], 1e-15);
    mesh_bounds(&m.mesh, lo, hi);
    CHECK_NEAR("prism bounds xmin", -1, lo[0], 0);
    CHECK_NEAR("prism bounds ymax", SQ3 / 2, hi[1], 1e-15);
    CHECK_NEAR("prism bounds zmax", 2, hi[2], 0);
    CHECK_INT("one part", 1, m.nparts);
    CHECK_STR("part name", "upper-arm", m.parts[0].name);
    CHECK_INT("part joint", -1, m.parts[0].joint);
    CHECK_INT("two rings", 2, m.nrings);
    CHECK_INT("ring 1 role", RING_PLATE, m.rings[1].role);
    CHECK_INT("ring 1 seq", 1, m.rings[1].seq);
    CHECK_INT("ring 1 owner", 0, m.rings[1].owner);
    CHECK_INT("ring 1 vertex 0", 6, m.rings[1].v[0]);
    CHECK_INT("ring 1 vertex 5", 11, m.rings[1].v[5]);
    CHECK_INT("named faces", 2, m.nnamed);
    CHECK_STR("named start", "start", m.named[0].name);
    CHECK_INT("start face", 6, m.named[0].face);
    CHECK_STR("named end", "end", m.named[1].name);
    CHECK_INT("end face", 7, m.named[1].face);
    /* the start cap faces -z: its loop runs clockwise seen from +z */
    double nrm[3];
    {
        Plate cap;
        double pts[18];
        for (int i = 0; i < 6; i++) for (int k = 0; k < 3; k++) pts[3 * i + k] = m.mesh.xyz[3 * MESH_FACE(&m.mesh, 6)[i] + k];
        plate_make(pts, 6, NULL, 0, &cap);
        plate_normal(&cap, nrm);
        CHECK_NEAR("start cap faces -z", -1, nrm[2], 1e-15);
        plate_free(&cap);
    }
    CHECK_INT("rest copied", 1, m.rest && m.rest[3 * 7 + 2] == 2);
    CHECK_INT("vpart 0", 0, m.mesh.vpart[11]);
    /* proximity */
    double p[3] = {0, 0, 3};
    CHECK_INT("nearest vertex to (0,0,3) is on the top", 1, mesh_nearest_vertex(&m.mesh, p) >= 6);
    double q[3] = {1.2, 0, 1};
    int *near = NULL, nn = 0;
    CHECK_INT("faces near", GEOM_OK, mesh_faces_near(&m.mesh, q, 0.21, &near, &nn));
    CHECK_INT("two side faces meet at x = 1", 2, nn);
    free(near);
    CHECK_INT("faces near radius 0.1", GEOM_OK, mesh_faces_near(&m.mesh, q, 0.1, &near, &nn));
    CHECK_INT("none within 0.1", 0, nn);
    double q2[3] = {0, 0, 2.5};
    mesh_faces_near(&m.mesh, q2, 0.5, &near, &nn);
    CHECK_INT("top face at 0.5", 1, nn);
    CHECK_INT("top face is face 7", 7, nn ? near[0] : -1);
    free(near);
    Model unaligned;
    /* a rotated start vertex gives the same faces */
    Plate b2 = ngon(6, 1, 2, 120);
    const Plate *ab2[2] = {&a, &b2};
    CHECK_INT("rotated start skins", GEOM_OK, skin(ab2, 2, "x", 1, 1, &unaligned));
    CHECK("rotated start: same faces", same_faces(&m.mesh, &unaligned.mesh));
    CHECK_NEAR("rotated start: same volume", 3 * SQ3, mesh_volume(&unaligned.mesh), 1e-14);
    model_free(&unaligned);
    /* without align the twist stays: the side faces are not the prism's */
    CHECK_INT("no-align skins", GEOM_OK, skin(ab2, 2, "x", 1, 0, &unaligned));
    CHECK("no-align: twisted faces differ", !same_faces(&m.mesh, &unaligned.mesh));
    CHECK("no-align: closed oriented", solid_ok(&unaligned.mesh));
    model_free(&unaligned);
    plate_free(&b2);
    /* reversed winding fixed: a clockwise top plate */
    Plate rev;
    {
        double pts[18];
        for (int i = 0; i < 6; i++) for (int k = 0; k < 3; k++) pts[3 * i + k] = b.xyz[3 * ((6 - i) % 6) + k];
        plate_make(pts, 6, NULL, 0, &rev);
    }
    const Plate *arev[2] = {&a, &rev};
    CHECK_INT("reversed skins", GEOM_OK, skin(arev, 2, "x", 1, 1, &unaligned));
    CHECK("reversed: same faces", same_faces(&m.mesh, &unaligned.mesh));
    CHECK("reversed: closed oriented", solid_ok(&unaligned.mesh));
    CHECK_NEAR("reversed: volume", 3 * SQ3, mesh_volume(&unaligned.mesh), 1e-14);
    CHECK_INT("reversed: ring keeps plate order", 7, unaligned.rings[1].v[1]);
    model_free(&unaligned);
    /* both plates clockwise, without align: turned outward as a whole */
    Plate reva;
    {
        double pts[18];
        for (int i = 0; i < 6; i++) for (int k = 0; k < 3; k++) pts[3 * i + k] = a.xyz[3 * ((6 - i) % 6) + k];
        plate_make(pts, 6, NULL, 0, &reva);
    }
    const Plate *both[2] = {&reva, &rev};
    CHECK_INT("clockwise no-align skins", GEOM_OK, skin(both, 2, "x", 1, 0, &unaligned));
    CHECK_NEAR("clockwise no-align volume positive", 3 * SQ3, mesh_volume(&unaligned.mesh), 1e-14);
    CHECK("clockwise no-align closed oriented", solid_ok(&unaligned.mesh));
    model_free(&unaligned);
    /* plates in the opposite direction (from z = 2 down to 0) */
    const Plate *down[2] = {&b, &a};
    CHECK_INT("downward skins", GEOM_OK, skin(down, 2, "x", 1, 1, &unaligned));
    CHECK_NEAR("downward volume", 3 * SQ3, mesh_volume(&unaligned.mesh), 1e-14);
    CHECK("downward closed oriented", solid_ok(&unaligned.mesh));
    model_free(&unaligned);
    plate_free(&rev);
    plate_free(&reva);
    model_free(&m);

    /* open skin: no caps, boundary, no names */
    CHECK_INT("open skins", GEOM_OK, skin(ab, 2, "x", 0, 1, &m));
    CHECK_INT("open F", 6, m.mesh.nf);
    CHECK_INT("open named", 0, m.nnamed);
    CHECK("open is not closed", !solid_ok(&m.mesh));
    CHECK_INT("open euler", GEOM_OK, mesh_euler(&m.mesh, &chi));
    CHECK_INT("open euler 0", 0, chi);
    CHECK_NEAR("open area", 12, mesh_area(&m.mesh), 1e-13);
    double orv;
    CHECK_INT("open tube: region between its end rings", GEOM_OK, model_region_volume(&m, 0, 1, &orv));
    CHECK_NEAR("open tube region = the capped prism", 3 * SQ3, orv, 1e-14);
    model_free(&m);

    /* frustum: hexagons of radius 1 and 2, height 3: h/3 (A1 + A2 + sqrt(A1 A2)) = 10.5 sqrt 3 */
    Plate big = ngon(6, 2, 3, 0);
    const Plate *fr[2] = {&a, &big};
    CHECK_INT("frustum skins", GEOM_OK, skin(fr, 2, "x", 1, 1, &m));
    CHECK_NEAR("frustum volume", 10.5 * SQ3, mesh_volume(&m.mesh), 1e-13);
    CHECK_NEAR("frustum sliced volume", 10.5 * SQ3, sliced_volume(&m.mesh), 1e-12);
    /* slant height of a side trapezoid: sqrt(3^2 + (sqrt3/2)^2), parallel sides 1 and 2 */
    CHECK_NEAR("frustum area", 1.5 * SQ3 + 6 * SQ3 + 6 * 1.5 * sqrt(9 + 0.75), mesh_area(&m.mesh), 1e-12);
    CHECK("frustum closed oriented", solid_ok(&m.mesh));
    /* the volume centroid of a frustum of similar bases: h (A1 + 2 sqrt(A1 A2) + 3 A2) /
     * (4 (A1 + sqrt(A1 A2) + A2)) = 3 x 17 / 28, not the vertex mean 1.5 */
    mesh_centroid(&m.mesh, c);
    CHECK_NEAR("frustum volume centroid z", 51.0 / 28, c[2], 1e-14);
    mesh_vertex_mean(&m.mesh, c);
    CHECK_NEAR("frustum vertex mean z", 1.5, c[2], 1e-15);
    model_free(&m);

    /* three plates with a control plate in the middle */
    Plate mid = ngon(6, 1, 1, 0);
    mid.control = 1;
    const Plate *three[3] = {&a, &mid, &b};
    CHECK_INT("3-plate skins", GEOM_OK, skin(three, 3, "x", 1, 1, &m));
    CHECK_INT("3-plate F", 14, m.mesh.nf);
    CHECK_INT("3-plate V", 18, m.mesh.nv);
    CHECK_INT("control ring role", RING_CONTROL, m.rings[1].role);
    CHECK_INT("ring 2 seq", 2, m.rings[2].seq);
    CHECK_NEAR("3-plate volume", 3 * SQ3, mesh_volume(&m.mesh), 1e-14);
    model_free(&m);

    /* 6-gon to 8-gon: the walk by arc length gives quads where fractions agree (0 and 1/2),
     * triangles elsewhere: 2 quads + 10 triangles + 2 caps */
    Plate oct = ngon(8, 1, 1, 0);
    const Plate *h8[2] = {&a, &oct};
    CHECK_INT("6-8 skins", GEOM_OK, skin(h8, 2, "x", 1, 1, &m));
    CHECK_INT("6-8 V", 14, m.mesh.nv);
    CHECK_INT("6-8 F", 14, m.mesh.nf);
    CHECK_INT("6-8 triangles", 10, count_degree(&m.mesh, 3));
    CHECK_INT("6-8 quads", 2, count_degree(&m.mesh, 4));
    CHECK_INT("6-8 E", 26, edge_count(&m.mesh));
    CHECK_INT("6-8 euler ok", GEOM_OK, mesh_euler(&m.mesh, &chi));
    CHECK_INT("6-8 euler", 2, chi);
    CHECK("6-8 closed oriented", solid_ok(&m.mesh));
    /* first band face: hexagon 0 -> octagon 1 is a triangle (1/8 < 1/6) */
    CHECK_INT("6-8 face 0 degree", 3, MESH_DEGREE(&m.mesh, 0));
    CHECK_INT("6-8 face 0 = (h0, o1, o0)", 1, MESH_FACE(&m.mesh, 0)[0] == 0 && MESH_FACE(&m.mesh, 0)[1] == 7 && MESH_FACE(&m.mesh, 0)[2] == 6);
    double v68 = mesh_volume(&m.mesh);
    CHECK_NEAR("6-8 volume = sliced", sliced_volume(&m.mesh), v68, 1e-12);
    /* between the frustum-like bounds of the 6-gon and 8-gon prisms */
    double a6 = 1.5 * SQ3, a8 = 2 * sqrt(2.0);
    CHECK("6-8 volume within 3% of the frustum formula", fabs(v68 - (a6 + a8 + sqrt(a6 * a8)) / 3) < 0.03 * v68);
    CHECK("6-8 volume positive", v68 > a6 && v68 < a8);
    /* the octagon started one vertex later is the same point set: align finds the same band */
    Model m2;
    Plate oct45 = ngon(8, 1, 1, 45);
    const Plate *h845[2] = {&a, &oct45};
    CHECK_INT("6-8 rotated start skins", GEOM_OK, skin(h845, 2, "x", 1, 1, &m2));
    CHECK("6-8 rotated start: same faces", same_faces(&m.mesh, &m2.mesh));
    model_free(&m2);
    plate_free(&oct45);
    model_free(&m);
    plate_free(&oct);

    /* the region between two rings of a 4-plate prism */
    Plate z1 = ngon(6, 1, 1, 0), z3 = ngon(6, 1, 3, 0);
    const Plate *four[4] = {&a, &z1, &b, &z3};
    CHECK_INT("4-plate skins", GEOM_OK, skin(four, 4, "x", 1, 1, &m));
    Mesh reg;
    int *vmap = NULL;
    CHECK_INT("region 1-2", GEOM_OK, model_region(&m, 1, 2, &reg, &vmap));
    CHECK_INT("region 1-2 F", 8, reg.nf);
    CHECK_INT("region 1-2 V", 12, reg.nv);
    CHECK("region 1-2 closed oriented", solid_ok(&reg));
    CHECK_NEAR("region 1-2 volume", 1.5 * SQ3, mesh_volume(&reg), 1e-14);
    CHECK_INT("region vmap", 6, vmap[0]);
    CHECK_INT("region caps last: ring 1's cap", 6, MESH_DEGREE(&reg, 6));
    {
        /* the region is a standalone solid: one Doo-Sabin step gives V' = 2E, F' = F + E + V */
        Mesh sub;
        CHECK_INT("region subdivides", GEOM_OK, mesh_subdivide(&reg, 1, SUBDIV_DOO_SABIN, 1000000, &sub));
        CHECK_INT("region level 1 V", 36, sub.nv);
        CHECK_INT("region level 1 F", 38, sub.nf);
        CHECK("region level 1 closed", solid_ok(&sub));
        double vs = mesh_volume(&sub);
        CHECK("region level 1 volume shrinks", vs > 0 && vs < 1.5 * SQ3);
        mesh_free(&sub);
    }
    free(vmap);
    mesh_free(&reg);
    double rv;
    CHECK_INT("region 2-0", GEOM_OK, model_region_volume(&m, 2, 0, &rv));
    CHECK_NEAR("region 2-0 volume", 3 * SQ3, rv, 1e-14);
    CHECK_INT("region 0-3", GEOM_OK, model_region_volume(&m, 0, 3, &rv));
    CHECK_NEAR("region 0-3 volume = whole", mesh_volume(&m.mesh), rv, 1e-14);
    {
        /* a hole between rings 1 and 2 (face 6 gone) opens that region only */
        Model holed;
        model_copy(&m, &holed);
        int d6 = MESH_DEGREE(&holed.mesh, 6), s6 = holed.mesh.fstart[6];
        memmove(holed.mesh.fv + s6, holed.mesh.fv + s6 + d6, sizeof(int) * (size_t)(holed.mesh.fstart[holed.mesh.nf] - s6 - d6));
        for (int f = 6; f < holed.mesh.nf; f++) holed.mesh.fstart[f] = holed.mesh.fstart[f + 1] - d6;
        holed.mesh.nf--;
        CHECK_INT("holed region rejected", GEOM_EINVAL, model_region_volume(&holed, 1, 2, &rv));
        CHECK("holed region message", strstr(geom_error_message(), "not closed") != NULL);
        CHECK_INT("region away from the hole", GEOM_OK, model_region_volume(&holed, 2, 3, &rv));
        CHECK_NEAR("region away from the hole volume", 1.5 * SQ3, rv, 1e-14);
        model_free(&holed);
    }
    CHECK_INT("region same ring rejected", GEOM_EINVAL, model_region_volume(&m, 1, 1, &rv));
    CHECK_INT("region bad ring rejected", GEOM_EINVAL, model_region_volume(&m, 1, 9, &rv));
    model_free(&m);

    CHECK_INT("one plate rejected", GEOM_EINVAL, skin(ab, 1, "x", 1, 1, &m));
    {
        Plate broken;
        plate_copy(&b, &broken);
        broken.xyz[4] = NAN;
        const Plate *ab3[2] = {&a, &broken};
        CHECK_INT("a non-finite plate rejected", GEOM_EINVAL, skin(ab3, 2, "x", 1, 1, &m));
        CHECK_STR("its message names the plate, not its caller", "plate 1: point 1 has a non-finite coordinate", geom_error_message());
        plate_free(&broken);
    }
    plate_free(&a);
    plate_free(&b);
    plate_free(&z1);
    plate_free(&z3);
    plate_free(&mid);
    plate_free(&big);
    return check_status();
}
