/* Tests of the adjacency tables and of mesh_check: edge table, fans in cyclic order,
 * valence, Euler characteristic, and every defect counted. */
#include "check.h"
#include "geom/topology.h"
#include "shapes.h"

#include <stdio.h>

static int next_corner(const Mesh *m, int f, int c)
{
    return c + 1 < m->fstart[f + 1] ? c + 1 : m->fstart[f];
}

static int prev_corner(const Mesh *m, int f, int c)
{
    return c > m->fstart[f] ? c - 1 : m->fstart[f + 1] - 1;
}

static int face_of(const Mesh *m, int c)
{
    int f = 0;
    while (m->fstart[f + 1] <= c) f++;
    return f;
}

/* every table agrees with the mesh: returns the number of disagreements */
static int table_errors(const Mesh *m, const Topology *t)
{
    int bad = 0;
    for (int e = 0; e < t->ne; e++) {
        for (int s = 0; s < 2; s++) {
            int f = t->ef[2 * e + s], c = m->fstart[f] + t->efi[2 * e + s];
            int a = m->fv[c], b = m->fv[next_corner(m, f, c)];
            if (t->cedge[c] != 2 * e + s) bad++;
            if (s == 0 && (a != t->ev[2 * e] || b != t->ev[2 * e + 1])) bad++;
            if (s == 1 && (b != t->ev[2 * e] || a != t->ev[2 * e + 1])) bad++;
        }
    }
    for (int v = 0; v < m->nv; v++) {
        int lo = t->vstart[v], n = TOPO_VALENCE(t, v);
        for (int k = 0; k < n; k++) {
            int c = t->vfan[lo + k], c2 = t->vfan[lo + (k + 1) % n];
            if (m->fv[c] != v || t->fanpos[c] != lo + k) bad++;
            /* the next corner around v is across the edge coming into v */
            int p = prev_corner(m, face_of(m, c), c);
            if (topology_twin(m, t, p) != c2) bad++;
        }
    }
    return bad;
}

static void check_shape(const char *name, Mesh m, int ne, int valence_lo, int valence_hi, int euler)
{
    char label[160];
    Topology t;
    int rc = topology_build(&m, &t);
    snprintf(label, sizeof label, "%s: topology builds", name);
    CHECK_INT(label, GEOM_OK, rc);
    if (rc) { printf("  %s\n", geom_error_message()); mesh_free(&m); return; }
    snprintf(label, sizeof label, "%s: edge count", name);
    CHECK_INT(label, ne, t.ne);
    snprintf(label, sizeof label, "%s: corner count", name);
    CHECK_INT(label, 2 * ne, t.nc);
    snprintf(label, sizeof label, "%s: tables agree with the mesh", name);
    CHECK_INT(label, 0, table_errors(&m, &t));
    int lo = 1 << 30, hi = 0;
    for (int v = 0; v < m.nv; v++) {
        int n = TOPO_VALENCE(&t, v);
        if (n < lo) lo = n;
        if (n > hi) hi = n;
    }
    snprintf(label, sizeof label, "%s: smallest valence", name);
    CHECK_INT(label, valence_lo, lo);
    snprintf(label, sizeof label, "%s: largest valence", name);
    CHECK_INT(label, valence_hi, hi);
    MeshCheck r;
    mesh_check(&m, &r);
    snprintf(label, sizeof label, "%s: check finds no defect", name);
    CHECK(label, mesh_check_ok(&r));
    snprintf(label, sizeof label, "%s: Euler characteristic", name);
    CHECK_INT(label, euler, r.euler);
    topology_free(&t);
    mesh_free(&m);
}

static void check_defect(const char *name, Mesh *m, size_t field, int expected, const char *text)
{
    char label[160], why[400];
    MeshCheck r;
    Topology t;
    CHECK_INT(name, GEOM_OK, mesh_check(m, &r));
    snprintf(label, sizeof label, "%s: count", name);
    CHECK_INT(label, expected, *(int *)((char *)&r + field));
    snprintf(label, sizeof label, "%s: not ok", name);
    CHECK(label, !mesh_check_ok(&r));
    mesh_check_describe(&r, why, sizeof why);
    snprintf(label, sizeof label, "%s: described", name);
    CHECK_STR(label, text, why);
    snprintf(label, sizeof label, "%s: topology refused", name);
    CHECK_INT(label, GEOM_EINVAL, topology_build(m, &t));
    snprintf(label, sizeof label, "%s: refusal names the count", name);
    CHECK(label, strstr(geom_error_message(), text) != NULL);
}

int main(void)
{
    check_shape("cube", shape_cube(0), 12, 3, 3, 2);
    check_shape("split cube", shape_cube(1), 13, 3, 4, 2);
    check_shape("octahedron", shape_bipyramid(4), 12, 4, 4, 2);
    check_shape("prism 7", shape_prism(7), 21, 3, 3, 2);
    check_shape("antiprism 5", shape_antiprism(5), 20, 4, 4, 2);
    check_shape("pyramid 8", shape_pyramid(8), 16, 3, 8, 2);
    check_shape("bipyramid 6", shape_bipyramid(6), 18, 4, 6, 2);
    check_shape("torus", shape_torus(6, 4, 3, 1), 48, 4, 4, 0);

    /* the first face of a cube, with its corners, in the tables */
    Mesh cube = shape_cube(0);
    Topology t;
    topology_build(&cube, &t);
    int e = t.cedge[0] >> 1;   /* edge 0 -> 2 of the bottom face */
    CHECK("cube: edge of corner 0 runs 0-2",
          (t.ev[2 * e] == 0 && t.ev[2 * e + 1] == 2) || (t.ev[2 * e] == 2 && t.ev[2 * e + 1] == 0));
    CHECK("cube: edge 0-2 lies on the bottom and x=0 faces",
          (t.ef[2 * e] == 0 && t.ef[2 * e + 1] == 4) || (t.ef[2 * e] == 4 && t.ef[2 * e + 1] == 0));
    topology_free(&t);
    mesh_free(&cube);

    /* defects, each with its count */
    Mesh open = shape_cube(0);
    open.nf = 5;                          /* drop the x = 1 face */
    check_defect("open cube", &open, offsetof(MeshCheck, boundary_edges), 4, "4 boundary edges");
    open.nf = 6;
    int saved[4];
    memcpy(saved, MESH_FACE(&open, 1), sizeof saved);
    int *top = open.fv + open.fstart[1];
    top[0] = saved[3]; top[1] = saved[2]; top[2] = saved[1]; top[3] = saved[0];
    check_defect("flipped face", &open, offsetof(MeshCheck, misoriented_edges), 4, "4 inconsistently oriented edges");
    memcpy(top, saved, sizeof saved);
    top[2] = top[0];
    MeshCheck r;
    mesh_check(&open, &r);
    CHECK_INT("face repeating a vertex", 1, r.repeated_vertex_faces);
    memcpy(top, saved, sizeof saved);
    top[1] = 99;
    mesh_check(&open, &r);
    CHECK_INT("index out of range", 1, r.bad_index_faces);
    memcpy(top, saved, sizeof saved);
    open.xyz[4] = NAN;
    open.xyz[9] = INFINITY;
    check_defect("non-finite", &open, offsetof(MeshCheck, nonfinite_vertices), 2, "2 vertices with a non-finite coordinate");
    mesh_free(&open);

    /* a fin: a third face on an edge */
    Builder b = {0};
    Mesh c2 = shape_cube(0);
    for (int v = 0; v < 8; v++) sb_vertex(&b, c2.xyz[3 * v], c2.xyz[3 * v + 1], c2.xyz[3 * v + 2]);
    for (int f = 0; f < 6; f++) sb_face(&b, MESH_DEGREE(&c2, f), MESH_FACE(&c2, f));
    int fin = sb_vertex(&b, 0.5, -1, -1);
    sb_tri(&b, 0, 1, fin);
    Mesh finm = sb_done(&b);
    mesh_check(&finm, &r);
    CHECK_INT("fin: non-manifold edges", 1, r.nonmanifold_edges);
    CHECK_INT("fin: boundary edges", 2, r.boundary_edges);
    /* its directed edges: 24 of the cube and 3 of the fin, the fin's 0 -> 1 after the cube's */
    int nde = 0;
    DirEdge *de = dir_edges_build(&finm, &nde);
    CHECK_INT("fin: directed edges", 27, nde);
    int ok = de != NULL;
    for (int k = 1; ok && k < nde; k++)
        ok = de[k - 1].a < de[k].a || (de[k - 1].a == de[k].a && de[k - 1].b <= de[k].b);
    CHECK("fin: directed edges sorted by (from, to)", ok);
    int k01 = dir_edge_find(de, nde, 0, 1);
    CHECK("fin: edge 0 -> 1 twice, the cube's face first", k01 >= 0 && k01 + 1 < nde && de[k01].a == 0
          && de[k01].b == 1 && de[k01 + 1].a == 0 && de[k01 + 1].b == 1 && de[k01].f < 6 && de[k01 + 1].f == 6);
    CHECK_INT("fin: the face of edge 0 -> 1 is the lowest", de[k01].f, dir_edge_face(de, nde, 0, 1));
    CHECK_INT("fin: the face of edge 1 -> fin", 6, dir_edge_face(de, nde, 1, fin));
    CHECK_INT("fin: no edge fin -> 1", -1, dir_edge_face(de, nde, fin, 1));
    CHECK_INT("fin: no edge 0 -> 7", -1, dir_edge_find(de, nde, 0, 7));
    free(de);
    mesh_free(&finm);

    /* an unused vertex and a two-vertex face */
    Builder b2 = {0};
    for (int v = 0; v < 8; v++) sb_vertex(&b2, c2.xyz[3 * v], c2.xyz[3 * v + 1], c2.xyz[3 * v + 2]);
    for (int f = 0; f < 6; f++) sb_face(&b2, MESH_DEGREE(&c2, f), MESH_FACE(&c2, f));
    sb_vertex(&b2, 5, 5, 5);
    Mesh extra = sb_done(&b2);
    check_defect("unused vertex", &extra, offsetof(MeshCheck, unused_vertices), 1, "1 vertex in no face");
    int two[2] = {0, 1};
    mesh_free(&extra);

    /* two cubes touching at one vertex: every edge fine, the vertex pinched */
    Builder b4 = {0};
    for (int v = 0; v < 8; v++) sb_vertex(&b4, c2.xyz[3 * v], c2.xyz[3 * v + 1], c2.xyz[3 * v + 2]);
    for (int v = 1; v < 8; v++) sb_vertex(&b4, c2.xyz[3 * v] + 1, c2.xyz[3 * v + 1] + 1, c2.xyz[3 * v + 2] + 1);
    for (int f = 0; f < 6; f++) sb_face(&b4, MESH_DEGREE(&c2, f), MESH_FACE(&c2, f));
    for (int f = 0; f < 6; f++) {
        int v[4];
        for (int i = 0; i < 4; i++) {
            int w = MESH_FACE(&c2, f)[i];
            v[i] = w == 0 ? 7 : 7 + w;   /* second cube's corner 0 is the first cube's 7 */
        }
        sb_face(&b4, 4, v);
    }
    Mesh pinched = sb_done(&b4);
    check_defect("pinched vertex", &pinched, offsetof(MeshCheck, nonmanifold_vertices), 1, "1 non-manifold vertex");
    mesh_free(&pinched);

    Builder b5 = {0};
    for (int v = 0; v < 8; v++) sb_vertex(&b5, c2.xyz[3 * v], c2.xyz[3 * v + 1], c2.xyz[3 * v + 2]);
    for (int f = 0; f < 6; f++) sb_face(&b5, MESH_DEGREE(&c2, f), MESH_FACE(&c2, f));
    sb_face(&b5, 2, two);
    Mesh small = sb_done(&b5);
    mesh_check(&small, &r);
    CHECK_INT("two-vertex face counted", 1, r.small_faces);
    mesh_free(&small);
    mesh_free(&c2);

    Mesh bad = shape_cube(0);
    bad.fstart[0] = 1;
    CHECK_INT("malformed fstart refused", GEOM_EINVAL, mesh_check(&bad, &r));
    bad.fstart[0] = 0;
    mesh_free(&bad);
    return check_status();
}
