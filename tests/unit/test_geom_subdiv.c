/* Tests of subdivision: the Doo–Sabin cube worked by hand, counts and histograms on meshes
 * of face degree and valence 3 to 8, closedness and orientation at every level, the step's
 * points against a slow reference sum, the refined tables against freshly built ones,
 * planarity, volume convergence, Catmull–Clark, the face guard and refused inputs, every
 * entry of the scheme table through the same checks, and vertices only two faces share. */
#include "check.h"
#include "geom/subdiv.h"
#include "shapes.h"

#include <limits.h>
#include <stdio.h>

static char label[200];
#define L(...) (snprintf(label, sizeof label, __VA_ARGS__), label)

/* the reference: formula (1) summed directly with the library cosine, no tables */
static double reference_error(const Mesh *in, const Mesh *out)
{
    double worst = 0;
    for (int f = 0; f < in->nf; f++) {
        int n = MESH_DEGREE(in, f);
        const int *fv = MESH_FACE(in, f);
        for (int i = 0; i < n; i++) {
            double p[3] = {0, 0, 0};
            for (int j = 0; j < n; j++) {
                double w = i == j ? (n + 5.0) / (4.0 * n)
                                  : (3 + 2 * cos(2 * SHAPE_PI * (i - j) / n)) / (4.0 * n);
                for (int k = 0; k < 3; k++) p[k] += w * in->xyz[3 * fv[j] + k];
            }
            const double *q = out->xyz + 3 * (in->fstart[f] + i);
            for (int k = 0; k < 3; k++)
                if (fabs(p[k] - q[k]) > worst) worst = fabs(p[k] - q[k]);
        }
    }
    return worst;
}

static void histogram(const Mesh *m, long long h[16])
{
    memset(h, 0, 16 * sizeof h[0]);
    for (int f = 0; f < m->nf; f++) {
        int n = MESH_DEGREE(m, f);
        h[n < 15 ? n : 15]++;
    }
}

/* every corner's 2*edge + side and fan place, read through the accessors of topology.h */
static void corner_tables(const Mesh *m, const Topology *t, int *ce, int *fp)
{
    for (int f = 0; f < m->nf; f++)
        for (int c = m->fstart[f]; c < m->fstart[f + 1]; c++) {
            ce[c] = doosabin_level_cedge(t, f, c, c - m->fstart[f]);
            fp[c] = doosabin_level_fanpos(t, m->fv, f, c, c - m->fstart[f]);
        }
}

/* twin of each corner from its edge numbers */
static int *twins(const int *ce, int nc, int ne)
{
    int *ec = malloc(2 * (size_t)ne * sizeof(int)), *tw = malloc((size_t)nc * sizeof(int));
    for (int i = 0; i < 2 * ne; i++) ec[i] = -1;
    for (int c = 0; c < nc; c++) ec[ce[c]] = c;
    for (int c = 0; c < nc; c++) tw[c] = ec[ce[c] ^ 1];
    free(ec);
    return tw;
}

/* the tables doosabin_refine makes equal those topology_build finds, up to edge numbering
 * and the starting corner of each fan */
static int refined_table_errors(const Mesh *m, const Topology *r, const Topology *b)
{
    int bad = 0, nc = m->fstart[m->nf];
    int *ce = malloc((size_t)nc * sizeof(int)), *fp = malloc((size_t)nc * sizeof(int));
    int *ceb = malloc((size_t)nc * sizeof(int)), *fpb = malloc((size_t)nc * sizeof(int));
    corner_tables(m, r, ce, fp);
    corner_tables(m, b, ceb, fpb);
    int *tr = twins(ce, nc, r->ne), *tb = twins(ceb, nc, b->ne);
    for (int c = 0; c < nc; c++) bad += tr[c] != tb[c];
    int *fan = malloc((size_t)nc * sizeof(int));
    for (int c = 0; c < nc; c++) fan[c] = -1;
    for (int c = 0; c < nc; c++) fan[fp[c]] = c;
    for (int c = 0; c < nc; c++) bad += fan[c] < 0;     /* fan places are a permutation */
    for (int v = 0; v < m->nv; v++) {
        int n = TOPO_VALENCE(r, v);
        if (n != TOPO_VALENCE(b, v)) { bad++; continue; }
        int lo = r->vstart ? r->vstart[v] : 4 * v, k0 = -1;
        for (int k = 0; k < n; k++) if (fan[lo + k] == b->vfan[b->vstart[v]]) k0 = k;
        if (k0 < 0) { bad++; continue; }
        for (int k = 0; k < n; k++) bad += fan[lo + (k0 + k) % n] != b->vfan[b->vstart[v] + k];
    }
    free(fan); free(tr); free(tb); free(ce); free(fp); free(ceb); free(fpb);
    return bad;
}

/* What each output face is, checked from first principles: output vertex c is input corner
 * c. An F-face is its face's corners in order; an E-face holds the two corners at a and at b
 * of the two faces on an edge a-b; a V-face holds every corner at one vertex, once each.
 * Returns the number of faces that are not so. */
static int face_meaning_errors(const Mesh *in, const Mesh *out)
{
    int nc = in->fstart[in->nf], bad = 0;
    int *cf = malloc((size_t)nc * sizeof(int)), *count = calloc((size_t)in->nv, sizeof(int));
    for (int f = 0; f < in->nf; f++)
        for (int c = in->fstart[f]; c < in->fstart[f + 1]; c++) cf[c] = f;
    for (int c = 0; c < nc; c++) count[in->fv[c]]++;
    MeshCheck r;
    mesh_check(in, &r);
    for (int g = 0; g < out->nf; g++) {
        const int *v = MESH_FACE(out, g);
        int n = MESH_DEGREE(out, g);
        if (g < in->nf) {
            bad += n != MESH_DEGREE(in, g);
            for (int i = 0; i < n && i < MESH_DEGREE(in, g); i++) bad += v[i] != in->fstart[g] + i;
        } else if (g < in->nf + r.ne) {
            if (n != 4) { bad++; continue; }
            /* two faces, two vertices, each pair once; the vertices adjacent in both faces */
            int f1 = cf[v[0]], f2 = -1, a = in->fv[v[0]], b = -1, ok = 1;
            for (int i = 1; i < 4; i++) {
                if (cf[v[i]] != f1) { if (f2 < 0) f2 = cf[v[i]]; else ok &= cf[v[i]] == f2; }
                if (in->fv[v[i]] != a) { if (b < 0) b = in->fv[v[i]]; else ok &= in->fv[v[i]] == b; }
            }
            int seen = 0;
            for (int i = 0; i < 4; i++)
                seen |= 1 << ((cf[v[i]] == f1) * 2 + (in->fv[v[i]] == a));
            ok &= f2 >= 0 && f2 != f1 && b >= 0 && seen == 15;
            bad += !ok;
        } else {
            int x = in->fv[v[0]], ok = n == count[x];
            for (int i = 0; i < n; i++) {
                ok &= in->fv[v[i]] == x;
                for (int k = 0; k < i; k++) ok &= v[k] != v[i];
            }
            bad += !ok;
        }
    }
    free(cf);
    free(count);
    return bad;
}

/* closed, manifold, every edge used once each way, outward: returns its edge count or -1 */
static int sound(const Mesh *m, long long *euler)
{
    MeshCheck r;
    if (mesh_check(m, &r) || !mesh_check_ok(&r)) return -1;
    *euler = r.euler;
    return r.ne;
}

/* the same vertices, bit for bit, and the same faces */
static int same_mesh(const Mesh *a, const Mesh *b)
{
    return a->nv == b->nv && a->nf == b->nf &&
           memcmp(a->xyz, b->xyz, 3 * (size_t)b->nv * sizeof(double)) == 0 &&
           memcmp(a->fstart, b->fstart, ((size_t)b->nf + 1) * sizeof(int)) == 0 &&
           memcmp(a->fv, b->fv, (size_t)b->fstart[b->nf] * sizeof(int)) == 0;
}

static void doosabin_levels(const char *name, Mesh m, int levels)
{
    Mesh cur = m;
    double vol = shape_volume(&cur), dprev = -1;
    long long euler0 = 0;
    int ok = sound(&cur, &euler0) >= 0;
    CHECK(L("%s: input is sound", name), ok);
    Topology t = {0};
    topology_build(&cur, &t);
    for (int l = 1; l <= levels && ok; l++) {
        /* level 1 steps with built tables, later levels with the ones the step made */
        Topology tr, tb;
        MeshCheck r;
        mesh_check(&cur, &r);
        Mesh out;
        CHECK_INT(L("%s L%d: step ok", name, l), GEOM_OK, doosabin_refine(&cur, &t, &out, &tr));
        CHECK_INT(L("%s L%d: V' = 2E", name, l), 2LL * r.ne, out.nv);
        CHECK_INT(L("%s L%d: F' = F + E + V", name, l), (long long)r.nf + r.ne + r.nv, out.nf);
        long long e2 = 0;
        int ne2 = sound(&out, &e2);
        CHECK(L("%s L%d: closed, manifold, oriented", name, l), ne2 >= 0);
        CHECK_INT(L("%s L%d: E' = 4E", name, l), 4LL * r.ne, ne2);
        CHECK_INT(L("%s L%d: Euler characteristic kept", name, l), euler0, e2);

        long long h[16], h2[16];
        histogram(&cur, h);
        for (int v = 0; v < cur.nv; v++) {
            int n = TOPO_VALENCE(&t, v);
            h[n < 15 ? n : 15]++;
        }
        h[4] += r.ne;
        histogram(&out, h2);
        CHECK(L("%s L%d: degree histogram as predicted", name, l), memcmp(h, h2, sizeof h) == 0);
        CHECK(L("%s L%d: points match formula (1)", name, l), reference_error(&cur, &out) < 1e-13);
        CHECK_INT(L("%s L%d: F-, E- and V-faces hold the right corners", name, l), 0, face_meaning_errors(&cur, &out));

        CHECK_INT(L("%s L%d: rebuilt tables", name, l), GEOM_OK, topology_build(&out, &tb));
        CHECK_INT(L("%s L%d: refined tables agree", name, l), 0, refined_table_errors(&out, &tr, &tb));
        CHECK_INT(L("%s L%d: refined edge count", name, l), tb.ne, tr.ne);

        double v2 = shape_volume(&out);
        CHECK(L("%s L%d: volume positive and decreasing", name, l), v2 > 0 && v2 < vol);
        if (dprev > 0)
            CHECK(L("%s L%d: volume converging", name, l), vol - v2 < dprev);
        dprev = vol - v2;
        vol = v2;

        Mesh viaapi;
        CHECK_INT(L("%s L%d: mesh_subdivide ok", name, l), GEOM_OK,
                  mesh_subdivide(&m, l, SUBDIV_DOO_SABIN, 100000000, &viaapi));
        CHECK(L("%s L%d: mesh_subdivide gives the same mesh", name, l), same_mesh(&viaapi, &out));
        mesh_free(&viaapi);
        topology_free(&t);
        t = tr;
        topology_free(&tb);
        if (cur.xyz != m.xyz) mesh_free(&cur);
        cur = out;
    }
    topology_free(&t);
    if (cur.xyz != m.xyz) mesh_free(&cur);
    mesh_free(&m);
}

static void cube_by_hand(void)
{
    Mesh cube = shape_cube(0), out;
    CHECK_INT("cube: one step", GEOM_OK, mesh_subdivide(&cube, 1, SUBDIV_DOO_SABIN, 1000, &out));
    CHECK_INT("cube: 24 vertices", 24, out.nv);
    CHECK_INT("cube: 26 faces", 26, out.nf);
    int quads = 0, tris = 0;
    for (int f = 0; f < out.nf; f++) {
        int n = MESH_DEGREE(&out, f);
        if (f < 6 + 12) quads += n == 4;
        else tris += n == 3;
    }
    CHECK_INT("cube: 6 F-faces and 12 E-faces, all quads", 18, quads);
    CHECK_INT("cube: 8 V-faces, all triangles", 8, tris);
    /* corner (0,0,0) of the bottom face is corner 0 of face 0: 9/16 (0,0,0) + 3/16 (0,1,0)
     * + 1/16 (1,1,0) + 3/16 (1,0,0) */
    CHECK("cube: (1/4,1/4,0) exactly", out.xyz[0] == 0.25 && out.xyz[1] == 0.25 && out.xyz[2] == 0);
    int exact = 1;
    for (int v = 0; v < out.nv; v++)
        for (int k = 0; k < 3; k++) {
            double x = out.xyz[3 * v + k];
            exact &= x == 0 || x == 1 || x == 0.25 || x == 0.75;
        }
    CHECK("cube: every coordinate is 0, 1/4, 3/4 or 1", exact);
    /* The result is the cube cut by the 12 planes y+z = 1/4 (and their mirror images) and
     * the 8 planes x+y+z = 1/2. Per corner, in [0,1/2]^3, the cut is the tetrahedron
     * x+y+z < 1/2 (1/48) plus three wedge ends y+z < 1/4 outside it (1/64 - 1/96 each,
     * disjoint): 7/192. Eight corners remove 7/24. */
    double vol = shape_volume(&out);
    CHECK("cube: volume below 1", vol < 1);
    CHECK_NEAR("cube: volume 17/24", 17.0 / 24, vol, 1e-15);
    /* a V-face is a corner-cut triangle on the plane x + y + z = 1/2 */
    const int *vf = MESH_FACE(&out, 18);
    double s[3];
    for (int i = 0; i < 3; i++) s[i] = out.xyz[3 * vf[i]] + out.xyz[3 * vf[i] + 1] + out.xyz[3 * vf[i] + 2];
    CHECK("cube: the V-face of vertex 0 lies on x+y+z = 1/2", s[0] == 0.5 && s[1] == 0.5 && s[2] == 0.5);
    int part[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    cube.vpart = malloc(sizeof part);
    memcpy(cube.vpart, part, sizeof part);
    mesh_free(&out);
    mesh_subdivide(&cube, 1, SUBDIV_DOO_SABIN, 1000, &out);
    int inherit = out.vpart != NULL;
    for (int c = 0; inherit && c < 24; c++) inherit = out.vpart[c] == part[cube.fv[c]];
    CHECK("cube: new vertices keep the part of their vertex", inherit);
    /* and so on down the levels: vertex c of level L is corner c of level L-1 */
    for (int l = 2; l <= 4; l++) {
        Mesh next;
        mesh_subdivide(&cube, l, SUBDIV_DOO_SABIN, 100000, &next);
        int ok = next.vpart != NULL && next.nv == out.fstart[out.nf];
        for (int c = 0; ok && c < next.nv; c++) ok = next.vpart[c] == out.vpart[out.fv[c]];
        CHECK(L("cube L%d: parts inherited through every level", l), ok);
        mesh_free(&out);
        out = next;
    }
    mesh_free(&out);
    mesh_free(&cube);
}

static void weights(void)
{
    double w[8];
    doosabin_weights(4, w);
    CHECK("weights n=4: 9/16 3/16 1/16 3/16", w[0] == 9.0 / 16 && w[1] == 3.0 / 16 && w[2] == 1.0 / 16 && w[3] == 3.0 / 16);
    doosabin_weights(3, w);
    CHECK("weights n=3: 2/3 1/6 1/6", fabs(w[0] - 2.0 / 3) < 1e-16 && w[1] == 1.0 / 6 && w[2] == 1.0 / 6);
    for (int n = 3; n <= 8; n++) {
        double s = 0, ww[8];
        doosabin_weights(n, ww);
        for (int k = 0; k < n; k++) s += ww[k];
        CHECK_NEAR(L("weights n=%d sum to 1", n), 1.0, s, 1e-15);
    }
}

/* a big face (degree 20 > the table size) uses the O(n) sum: compare with formula (1) */
static void large_faces(void)
{
    Mesh p = shape_prism(20), out;
    Topology t;
    topology_build(&p, &t);
    doosabin_step(&p, &t, &out);
    CHECK("prism 20: points of the 20-gons match formula (1)", reference_error(&p, &out) < 1e-13);
    mesh_free(&out);
    topology_free(&t);
    mesh_free(&p);
}

static void planar_patch(void)
{
    /* a slab whose top is a 6 x 6 grid of unit squares at z = 1 */
    Builder b = {0};
    int n = 6, id[7][7][2];
    for (int k = 0; k < 2; k++)
        for (int i = 0; i <= n; i++)
            for (int j = 0; j <= n; j++) id[i][j][k] = sb_vertex(&b, i, j, k);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            sb_quad(&b, id[i][j][1], id[i + 1][j][1], id[i + 1][j + 1][1], id[i][j + 1][1]);
            sb_quad(&b, id[i][j][0], id[i][j + 1][0], id[i + 1][j + 1][0], id[i + 1][j][0]);
        }
    for (int i = 0; i < n; i++) {
        sb_quad(&b, id[i][0][0], id[i + 1][0][0], id[i + 1][0][1], id[i][0][1]);
        sb_quad(&b, id[i + 1][n][0], id[i][n][0], id[i][n][1], id[i + 1][n][1]);
        sb_quad(&b, id[0][i + 1][0], id[0][i][0], id[0][i][1], id[0][i + 1][1]);
        sb_quad(&b, id[n][i][0], id[n][i + 1][0], id[n][i + 1][1], id[n][i][1]);
    }
    Mesh slab = sb_done(&b);
    long long e;
    CHECK("slab: input is sound", sound(&slab, &e) >= 0);
    for (int l = 1; l <= 3; l++) {
        Mesh out;
        mesh_subdivide(&slab, l, SUBDIV_DOO_SABIN, 1000000, &out);
        int inside = 0, flat = 1;
        for (int v = 0; v < out.nv; v++) {
            const double *p = out.xyz + 3 * v;
            if (p[2] > 0.5 && p[0] > 1.5 && p[0] < n - 1.5 && p[1] > 1.5 && p[1] < n - 1.5) {
                inside++;
                flat &= fabs(p[2] - 1) < 1e-15;
            }
        }
        CHECK(L("slab L%d: the regular top patch stays planar (%d points)", l, inside), inside > 0 && flat);
        mesh_free(&out);
    }
    mesh_free(&slab);
}

static void catmull_clark(void)
{
    Mesh cube = shape_cube(0), out;
    CHECK_INT("cc cube: one step", GEOM_OK, mesh_subdivide(&cube, 1, SUBDIV_CATMULL_CLARK, 1000, &out));
    CHECK_INT("cc cube: V' = V + E + F = 26", 26, out.nv);
    CHECK_INT("cc cube: F' = sum of degrees = 24", 24, out.nf);
    CHECK_NEAR("cc cube: vertex point x = 2/9", 2.0 / 9, out.xyz[0], 1e-15);
    CHECK_NEAR("cc cube: vertex point z = 2/9", 2.0 / 9, out.xyz[2], 1e-15);
    long long e = 0;
    CHECK_INT("cc cube: E' = 2E + C = 48", 48, sound(&out, &e));
    CHECK_INT("cc cube: Euler characteristic kept", 2, e);
    /* the edge point of 0-2 (the first edge): (0,0,0)+(0,1,0)+(.5,.5,0)+(0,.5,.5) over 4 */
    Topology t;
    topology_build(&cube, &t);
    int ed = -1;
    for (int i = 0; i < t.ne; i++)
        if ((t.ev[2 * i] == 0 && t.ev[2 * i + 1] == 2) || (t.ev[2 * i] == 2 && t.ev[2 * i + 1] == 0)) ed = i;
    const double *p = out.xyz + 3 * (8 + ed);
    CHECK("cc cube: edge point of 0-2 is (1/8, 1/2, 1/8)", ed >= 0 && p[0] == 0.125 && p[1] == 0.5 && p[2] == 0.125);
    topology_free(&t);
    mesh_free(&out);

    const char *names[] = {"cc prism 5", "cc antiprism 7", "cc pyramid 8", "cc split cube"};
    Mesh shapes[] = {shape_prism(5), shape_antiprism(7), shape_pyramid(8), shape_cube(1)};
    for (int s = 0; s < 4; s++) {
        Mesh cur = shapes[s];
        double vol = shape_volume(&cur);
        for (int l = 1; l <= 3; l++) {
            MeshCheck r;
            mesh_check(&cur, &r);
            int corners = cur.fstart[cur.nf];
            Mesh next;
            mesh_subdivide(&cur, 1, SUBDIV_CATMULL_CLARK, 10000000, &next);
            CHECK_INT(L("%s L%d: V' = V + E + F", names[s], l), (long long)r.nv + r.ne + r.nf, next.nv);
            CHECK_INT(L("%s L%d: F' = sum of degrees", names[s], l), corners, next.nf);
            long long e2 = 0;
            CHECK_INT(L("%s L%d: E' = 2E + C, sound", names[s], l), 2LL * r.ne + corners, sound(&next, &e2));
            CHECK_INT(L("%s L%d: Euler characteristic kept", names[s], l), 2, e2);
            double v2 = shape_volume(&next);
            CHECK(L("%s L%d: volume positive and decreasing", names[s], l), v2 > 0 && v2 < vol);
            vol = v2;
            mesh_free(&cur);
            cur = next;
        }
        mesh_free(&cur);
    }
    mesh_free(&cube);
}

static void guard_and_refusals(void)
{
    Mesh cube = shape_cube(0), out;
    /* cube: F = 6, 26, 98, 386 after 0..3 steps */
    CHECK_INT("guard: 386 faces allowed at the limit 386", GEOM_OK,
              mesh_subdivide(&cube, 3, SUBDIV_DOO_SABIN, 386, &out));
    CHECK_INT("guard: level 3 has 386 faces", 386, out.nf);
    mesh_free(&out);
    CHECK_INT("guard: refused at the limit 385", GEOM_ETOOBIG,
              mesh_subdivide(&cube, 3, SUBDIV_DOO_SABIN, 385, &out));
    CHECK_STR("guard: message names the count",
              "3 levels would make 386 faces, over the limit of 385", geom_error_message());
    CHECK("guard: nothing allocated", out.xyz == NULL && out.fv == NULL && subdivide_peak_bytes() == 0);
    /* 25 levels would need about 10^16 faces: refused at once, without trying to allocate */
    CHECK_INT("guard: 25 levels under the largest limit refused", GEOM_ETOOBIG,
              mesh_subdivide(&cube, 25, SUBDIV_DOO_SABIN, LLONG_MAX, &out));
    CHECK("guard: index range named", strstr(geom_error_message(), "index range") != NULL);
    CHECK_INT("guard: catmull-clark 2 levels (96 faces) refused at 95", GEOM_ETOOBIG,
              mesh_subdivide(&cube, 2, SUBDIV_CATMULL_CLARK, 95, &out));
    CHECK_INT("levels 0 copies", GEOM_OK, mesh_subdivide(&cube, 0, SUBDIV_DOO_SABIN, 10, &out));
    CHECK("levels 0 copy is equal", out.nf == 6 && out.nv == 8 && out.xyz != cube.xyz &&
          memcmp(out.xyz, cube.xyz, 24 * sizeof(double)) == 0);
    mesh_free(&out);
    CHECK_INT("negative levels refused", GEOM_EINVAL, mesh_subdivide(&cube, -1, SUBDIV_DOO_SABIN, 10, &out));
    CHECK_INT("unknown scheme refused", GEOM_EINVAL, mesh_subdivide(&cube, 1, 7, 10, &out));

    cube.nf = 5;
    CHECK_INT("open mesh refused", GEOM_EINVAL, mesh_subdivide(&cube, 1, SUBDIV_DOO_SABIN, 1000, &out));
    CHECK_STR("open mesh: message names the count",
              "the mesh is not a closed oriented manifold: 4 boundary edges", geom_error_message());
    CHECK("open mesh: nothing returned", out.xyz == NULL && out.nf == 0);
    cube.nf = 6;
    mesh_free(&cube);

    /* a fin on the cube: a non-manifold edge and two boundary edges */
    Builder b = {0};
    Mesh c2 = shape_cube(0);
    for (int v = 0; v < 8; v++) sb_vertex(&b, c2.xyz[3 * v], c2.xyz[3 * v + 1], c2.xyz[3 * v + 2]);
    for (int f = 0; f < 6; f++) sb_face(&b, MESH_DEGREE(&c2, f), MESH_FACE(&c2, f));
    int fin = sb_vertex(&b, 0.5, -1, -1);
    sb_tri(&b, 0, 1, fin);
    Mesh finm = sb_done(&b);
    CHECK_INT("non-manifold mesh refused", GEOM_EINVAL, mesh_subdivide(&finm, 1, SUBDIV_CATMULL_CLARK, 1000, &out));
    CHECK_STR("non-manifold: message names the counts",
              "the mesh is not a closed oriented manifold: 2 boundary edges, 1 non-manifold edge",
              geom_error_message());
    mesh_free(&finm);
    mesh_free(&c2);
}

static void peak_memory(void)
{
    Mesh tor = shape_torus(40, 30, 3, 1), out;
    mesh_subdivide(&tor, 3, SUBDIV_DOO_SABIN, 100000000, &out);
    long long peak = subdivide_peak_bytes();
    CHECK(L("peak memory of 3 levels: %lld bytes for %d faces, under 100 per face", peak, out.nf),
          peak > 0 && peak < 100LL * out.nf);
    mesh_free(&out);
    mesh_free(&tor);
}

/* Doo–Sabin volume approaches its limit geometrically, each step taking off a quarter of
 * what the previous one did: the extrapolated limits v_L - d_L/3 agree */
static void volume_limit(const char *name, Mesh m)
{
    double v[7], lim[7];
    v[0] = shape_volume(&m);
    for (int l = 1; l <= 6; l++) {
        Mesh o;
        mesh_subdivide(&m, l, SUBDIV_DOO_SABIN, 100000000, &o);
        v[l] = shape_volume(&o);
        mesh_free(&o);
    }
    for (int l = 3; l <= 6; l++) {
        double ratio = (v[l - 1] - v[l]) / (v[l - 2] - v[l - 1]);
        CHECK(L("%s: volume step %d is a quarter of the one before (%.4f)", name, l, ratio),
              ratio > 0.24 && ratio < 0.26);
        lim[l] = v[l] - (v[l - 1] - v[l]) / 3;
    }
    CHECK(L("%s: extrapolated limits agree (%.9g, %.9g)", name, lim[5], lim[6]),
          fabs(lim[6] - lim[5]) < 1e-6 * fabs(lim[6]) && lim[6] < v[6]);
    mesh_free(&m);
}

static void threads_agree(void)
{
    Mesh tor = shape_torus(60, 50, 3, 1), one, two;
    tor.vpart = malloc((size_t)tor.nv * sizeof(int));
    for (int v = 0; v < tor.nv; v++) tor.vpart[v] = v % 3;
    subdivide_set_threads(1);
    mesh_subdivide(&tor, 3, SUBDIV_DOO_SABIN, 100000000, &one);
    subdivide_set_threads(2);
    mesh_subdivide(&tor, 3, SUBDIV_DOO_SABIN, 100000000, &two);
    CHECK(L("threads: 1 and 2 threads give the same %d faces", two.nf),
          one.nf == two.nf && one.nv == two.nv && two.nf > 100000 &&
          memcmp(one.xyz, two.xyz, 3 * (size_t)one.nv * sizeof(double)) == 0 &&
          memcmp(one.fstart, two.fstart, ((size_t)one.nf + 1) * sizeof(int)) == 0 &&
          memcmp(one.fv, two.fv, (size_t)one.fstart[one.nf] * sizeof(int)) == 0 &&
          memcmp(one.vpart, two.vpart, (size_t)one.nv * sizeof(int)) == 0);
    long long e = -1;
    /* 3000 quads have 6000 edges; E' = 4E three times */
    CHECK_INT("threads: the threaded result is sound, 384000 edges", 384000, sound(&two, &e));
    CHECK_INT("threads: torus Euler characteristic 0", 0, e);
    mesh_free(&one);
    mesh_free(&two);
    mesh_free(&tor);
}

/* Two hexagons back to back (a joint solid alone): every vertex has valence 2, whose
 * Doo-Sabin V-faces would have two sides. They are left out, at every level. */
static void two_sided_faces(void)
{
    Builder b = {0};
    for (int i = 0; i < 6; i++) sb_vertex(&b, cos(SHAPE_PI * i / 3), sin(SHAPE_PI * i / 3), 0);
    const int up[6] = {0, 1, 2, 3, 4, 5}, down[6] = {5, 4, 3, 2, 1, 0};
    sb_face(&b, 6, up);
    sb_face(&b, 6, down);
    Mesh m = sb_done(&b), one, two, again;
    CHECK_INT("pillow: one level", GEOM_OK, mesh_subdivide(&m, 1, SUBDIV_DOO_SABIN, 1000000, &one));
    CHECK_INT("pillow: 2 F-faces and 6 E-faces, no two-sided V-faces", 8, one.nf);
    int small = 0;
    for (int f = 0; f < one.nf; f++) small += MESH_DEGREE(&one, f) < 3;
    CHECK_INT("pillow: every face has 3 corners or more", 0, small);
    Topology t;
    CHECK_INT("pillow: the result is a closed manifold", GEOM_OK, topology_build(&one, &t));
    CHECK_INT("pillow: Euler characteristic 2", 2, one.nv - t.ne + one.nf);
    topology_free(&t);
    CHECK_INT("pillow: two levels at once", GEOM_OK, mesh_subdivide(&m, 2, SUBDIV_DOO_SABIN, 1000000, &two));
    CHECK_INT("pillow: one level twice", GEOM_OK, mesh_subdivide(&one, 1, SUBDIV_DOO_SABIN, 1000000, &again));
    CHECK("pillow: two levels at once are one level twice",
          two.nf == again.nf && two.nv == again.nv && two.fstart[two.nf] == again.fstart[again.nf]);
    mesh_free(&m);
    mesh_free(&one);
    mesh_free(&two);
    mesh_free(&again);
}

/* Every entry of the scheme table goes through the same checks: found by its name, one step
 * by its entry gives the counts its counts function predicts (vertices, edges, faces and
 * corners, on meshes of face degree and valence 3 to 6), a closed oriented manifold with the
 * same Euler characteristic, and the tables the step hands on (or, when it gives none, the
 * built ones) equal to those built afresh; mesh_subdivide by the index equals the entry's
 * step taken level after level. */
static void table_checks(const char *name, Mesh m, int levels)
{
    for (int i = 0; i < subdiv_nschemes; i++) {
        const SubdivScheme *sc = subdiv_scheme(i);
        CHECK(L("table %d: an entry", i), sc && sc == subdiv_schemes[i]);
        if (!sc) continue;
        CHECK_INT(L("table %d: found by its name %s", i, sc->name), i, subdiv_scheme_find(sc->name));
        Mesh cur = m;
        Topology t, t0;
        long long euler0 = 0;
        CHECK(L("%s %s: input is sound", sc->name, name), sound(&cur, &euler0) >= 0);
        topology_build(&cur, &t);
        topology_build(&m, &t0);
        for (int l = 1; l <= levels; l++) {
            SubdivCounts k = { cur.nv, t.ne, cur.nf, t.nc, 0 };
            for (int v = 0; v < t.nv; v++) k.nv2 += TOPO_VALENCE(&t, v) == 2;
            const SubdivCounts want = sc->counts(k);
            Mesh out;
            Topology tn = {0}, tb;
            CHECK_INT(L("%s %s L%d: step ok", sc->name, name, l), GEOM_OK, sc->step(&cur, &t, &out, &tn));
            long long e2 = 0;
            int ne2 = sound(&out, &e2);
            CHECK_INT(L("%s %s L%d: vertices as counted", sc->name, name, l), want.nv, out.nv);
            CHECK_INT(L("%s %s L%d: edges as counted", sc->name, name, l), want.ne, ne2);
            CHECK_INT(L("%s %s L%d: faces as counted", sc->name, name, l), want.nf, out.nf);
            CHECK_INT(L("%s %s L%d: corners as counted", sc->name, name, l), want.nc, out.fstart[out.nf]);
            CHECK_INT(L("%s %s L%d: Euler characteristic kept", sc->name, name, l), euler0, e2);
            CHECK_INT(L("%s %s L%d: tables build", sc->name, name, l), GEOM_OK, topology_build(&out, &tb));
            if (tn.cedge) {
                CHECK_INT(L("%s %s L%d: handed-on tables agree", sc->name, name, l), 0,
                          refined_table_errors(&out, &tn, &tb));
                topology_free(&tb);
            } else {
                tn = tb;
            }
            Mesh api;
            CHECK_INT(L("%s %s L%d: mesh_subdivide by index", sc->name, name, l), GEOM_OK,
                      mesh_subdivide(&m, l, i, 100000000, &api));
            CHECK(L("%s %s L%d: mesh_subdivide is the entry's steps", sc->name, name, l),
                  same_mesh(&api, &out));
            CHECK_INT(L("%s %s L%d: subdivide_face_count by the counts", sc->name, name, l),
                      api.nf, subdivide_face_count(&m, &t0, l, i, LLONG_MAX));
            mesh_free(&api);
            topology_free(&t);
            t = tn;
            if (cur.xyz != m.xyz) mesh_free(&cur);
            cur = out;
        }
        topology_free(&t);
        topology_free(&t0);
        if (cur.xyz != m.xyz) mesh_free(&cur);
    }
    mesh_free(&m);
}

/* doosabin_face_points, offered to posing's own refinement, gives the step's points to the
 * bit for degrees up to 16 and to rounding above (where the step uses an O(n) form). */
static void face_points_offered(const char *name, Mesh m)
{
    Topology t;
    Mesh out;
    topology_build(&m, &t);
    CHECK_INT(L("%s: step", name), GEOM_OK, doosabin_step(&m, &t, &out));
    int exact = 1;
    double worst = 0, w[64], p[3 * 64];
    for (int f = 0; f < m.nf; f++) {
        const int n = MESH_DEGREE(&m, f);
        doosabin_weights(n, w);
        doosabin_face_points(w, n, m.xyz, MESH_FACE(&m, f), p);
        const double *q = out.xyz + 3 * (size_t)m.fstart[f];
        if (n <= 16) exact &= memcmp(p, q, 3 * (size_t)n * sizeof(double)) == 0;
        else for (int i = 0; i < 3 * n; i++) worst = fmax(worst, fabs(p[i] - q[i]));
    }
    CHECK(L("%s: the step's points to the bit up to degree 16", name), exact);
    CHECK(L("%s: and to rounding above", name), worst < 1e-13);
    mesh_free(&out);
    topology_free(&t);
    mesh_free(&m);
}

static void scheme_table(void)
{
    CHECK("table: Doo-Sabin and Catmull-Clark at least", subdiv_nschemes >= 2);
    CHECK_STR("table: Doo-Sabin at its index", "doo-sabin", subdiv_scheme(SUBDIV_DOO_SABIN)->name);
    CHECK_STR("table: Catmull-Clark at its index", "catmull-clark", subdiv_scheme(SUBDIV_CATMULL_CLARK)->name);
    CHECK_INT("table: an unknown name", -1, subdiv_scheme_find("loop"));
    CHECK_INT("table: no name", -1, subdiv_scheme_find(NULL));
    CHECK("table: no entry below 0", subdiv_scheme(-1) == NULL);
    CHECK("table: no entry past the end", subdiv_scheme(subdiv_nschemes) == NULL);
    Mesh cube = shape_cube(0), out;
    CHECK_INT("table: mesh_subdivide refuses an index past the end", GEOM_EINVAL,
              mesh_subdivide(&cube, 1, subdiv_nschemes, 1000, &out));
    CHECK_INT("table: subdivide_face_count of no scheme", -1,
              subdivide_face_count(&cube, &(Topology){0}, 1, subdiv_nschemes, 1000));
    mesh_free(&cube);
    table_checks("cube", shape_cube(0), 3);
    table_checks("split cube", shape_cube(1), 2);
    table_checks("prism 5", shape_prism(5), 2);
    table_checks("antiprism 6", shape_antiprism(6), 2);
    table_checks("bipyramid 3", shape_bipyramid(3), 2);
    table_checks("torus", shape_torus(6, 5, 3, 1), 2);
    face_points_offered("prism 7", shape_prism(7));
    face_points_offered("bipyramid 6", shape_bipyramid(6));
    face_points_offered("torus", shape_torus(6, 5, 3, 1));
    face_points_offered("prism 16", shape_prism(16));
    face_points_offered("prism 40", shape_prism(40));
}

/* A vertex that only two faces share (valence 2: the two faces then share both its edges):
 * a cube with one vertex, or three in a row, put on one edge (its two faces become pentagons
 * or heptagons), and a triangle, a quad and a triangle where two vertices have valence 2.
 * Doo-Sabin gives every F-face, every E-face and the V-face of every vertex of valence 3 or
 * more -- only the two-sided V-faces are left out, so nothing around the vertex is lost --
 * with the points of formula (1), and a closed oriented manifold of the same Euler
 * characteristic at every level; Catmull-Clark gives a quad per corner. Non-manifold meshes
 * are refused. */
static Mesh cube_with_edge_vertices(int k)
{
    Mesh c = shape_cube(0);
    const int a = c.fv[0], b = c.fv[1];
    Builder B = {0};
    for (int v = 0; v < c.nv; v++) sb_vertex(&B, c.xyz[3 * v], c.xyz[3 * v + 1], c.xyz[3 * v + 2]);
    int mid[4];
    for (int j = 0; j < k; j++) {
        const double s = (j + 1.0) / (k + 1.0);
        mid[j] = sb_vertex(&B, c.xyz[3 * a] + s * (c.xyz[3 * b] - c.xyz[3 * a]),
                           c.xyz[3 * a + 1] + s * (c.xyz[3 * b + 1] - c.xyz[3 * a + 1]),
                           c.xyz[3 * a + 2] + s * (c.xyz[3 * b + 2] - c.xyz[3 * a + 2]));
    }
    for (int f = 0; f < c.nf; f++) {
        const int n = MESH_DEGREE(&c, f), *fv = MESH_FACE(&c, f);
        int out[8], m = 0;
        for (int i = 0; i < n; i++) {
            out[m++] = fv[i];
            const int nx = fv[(i + 1) % n];
            if (fv[i] == a && nx == b) for (int j = 0; j < k; j++) out[m++] = mid[j];
            if (fv[i] == b && nx == a) for (int j = k - 1; j >= 0; j--) out[m++] = mid[j];
        }
        sb_face(&B, m, out);
    }
    mesh_free(&c);
    return sb_done(&B);
}

static void valence_two_case(const char *name, Mesh m, int expect_two)
{
    Topology t;
    CHECK_INT(L("%s: a closed oriented manifold", name), GEOM_OK, topology_build(&m, &t));
    int two = 0, vfaces = 0;
    long long vcorners = 0;
    for (int v = 0; v < m.nv; v++) {
        int n = TOPO_VALENCE(&t, v);
        if (n == 2) two++;
        else { vfaces++; vcorners += n; }
    }
    CHECK_INT(L("%s: vertices of valence 2", name), expect_two, two);
    long long euler = m.nv - t.ne + m.nf;
    Mesh one;
    CHECK_INT(L("%s: Doo-Sabin subdivides", name), GEOM_OK, mesh_subdivide(&m, 1, SUBDIV_DOO_SABIN, 1000000, &one));
    CHECK_INT(L("%s: a vertex per corner", name), t.nc, one.nv);
    CHECK_INT(L("%s: F + E faces and a V-face per vertex of valence 3 or more", name),
              (long long)m.nf + t.ne + vfaces, one.nf);
    int fkept = 1, ekept = 1;
    for (int f = 0; f < m.nf; f++) fkept &= MESH_DEGREE(&one, f) == MESH_DEGREE(&m, f);
    for (int e = 0; e < t.ne; e++) ekept &= MESH_DEGREE(&one, m.nf + e) == 4;
    CHECK(L("%s: every F-face keeps its degree", name), fkept);
    CHECK(L("%s: every E-face is a quad", name), ekept);
    CHECK_INT(L("%s: the V-faces hold every corner of the vertices of valence 3 or more", name),
              vcorners, one.fstart[one.nf] - one.fstart[m.nf + t.ne]);
    CHECK(L("%s: points of formula (1)", name), reference_error(&m, &one) < 1e-13);
    long long e1 = 0;
    CHECK(L("%s: the result is a closed oriented manifold", name), sound(&one, &e1) >= 0);
    CHECK_INT(L("%s: Euler characteristic kept", name), euler, e1);
    Mesh three;
    CHECK_INT(L("%s: three levels", name), GEOM_OK, mesh_subdivide(&m, 3, SUBDIV_DOO_SABIN, 1000000, &three));
    CHECK(L("%s: three levels are a closed oriented manifold", name), sound(&three, &e1) >= 0);
    CHECK_INT(L("%s: the face count of one level is exact", name), one.nf,
              subdivide_face_count(&m, &t, 1, SUBDIV_DOO_SABIN, LLONG_MAX));
    CHECK_INT(L("%s: the face count of three levels is exact", name), three.nf,
              subdivide_face_count(&m, &t, 3, SUBDIV_DOO_SABIN, LLONG_MAX));
    Mesh capped;
    CHECK_INT(L("%s: a limit of exactly the faces made is met", name), GEOM_OK,
              mesh_subdivide(&m, 3, SUBDIV_DOO_SABIN, three.nf, &capped));
    mesh_free(&capped);
    CHECK_INT(L("%s: one face fewer is refused", name), GEOM_ETOOBIG,
              mesh_subdivide(&m, 3, SUBDIV_DOO_SABIN, three.nf - 1, &capped));
    CHECK_INT(L("%s: three levels keep the Euler characteristic", name), euler, e1);
    Mesh cc;
    CHECK_INT(L("%s: Catmull-Clark subdivides", name), GEOM_OK, mesh_subdivide(&m, 1, SUBDIV_CATMULL_CLARK, 1000000, &cc));
    CHECK_INT(L("%s: Catmull-Clark: a quad per corner", name), t.nc, cc.nf);
    CHECK(L("%s: Catmull-Clark: a closed oriented manifold", name), sound(&cc, &e1) >= 0 && e1 == euler);
    topology_free(&t);
    mesh_free(&one);
    mesh_free(&three);
    mesh_free(&cc);
    mesh_free(&m);
}

static void valence_two(void)
{
    valence_two_case("cube with an edge vertex", cube_with_edge_vertices(1), 1);
    valence_two_case("cube with three vertices along an edge", cube_with_edge_vertices(3), 3);
    Builder B = {0};
    const int u = sb_vertex(&B, 0, 0, 0), v = sb_vertex(&B, 1, 0, 0.2), w = sb_vertex(&B, 1, 1, 0),
              x = sb_vertex(&B, 0, 1, 0.3);
    sb_tri(&B, u, v, w);
    sb_quad(&B, w, v, u, x);
    sb_tri(&B, u, w, x);
    valence_two_case("two valence-2 vertices", sb_done(&B), 2);
    table_checks("cube with an edge vertex", cube_with_edge_vertices(1), 3);
    table_checks("cube with three vertices along an edge", cube_with_edge_vertices(3), 2);
    Builder P = {0};
    for (int i = 0; i < 5; i++) sb_vertex(&P, cos(2 * SHAPE_PI * i / 5), sin(2 * SHAPE_PI * i / 5), 0.1 * (i & 1));
    const int up[5] = {0, 1, 2, 3, 4}, down[5] = {4, 3, 2, 1, 0};
    sb_face(&P, 5, up);
    sb_face(&P, 5, down);
    table_checks("pentagon pillow", sb_done(&P), 3);

    /* two cubes sharing one vertex (it has two fans) and three faces on one edge */
    Builder T = {0};
    Mesh c = shape_cube(0);
    for (int v2 = 0; v2 < c.nv; v2++) sb_vertex(&T, c.xyz[3 * v2], c.xyz[3 * v2 + 1], c.xyz[3 * v2 + 2]);
    const int corner = c.fv[0];
    int map[8];
    for (int v2 = 0; v2 < 8; v2++)
        map[v2] = v2 == corner ? corner
                               : sb_vertex(&T, 2 * c.xyz[3 * corner] - c.xyz[3 * v2], 2 * c.xyz[3 * corner + 1] - c.xyz[3 * v2 + 1],
                                           2 * c.xyz[3 * corner + 2] - c.xyz[3 * v2 + 2]);
    for (int f = 0; f < c.nf; f++) {
        sb_face(&T, 4, MESH_FACE(&c, f));
        const int *fv = MESH_FACE(&c, f);
        /* the point reflection keeps orientation outward */
        int g[4] = { map[fv[0]], map[fv[1]], map[fv[2]], map[fv[3]] };
        sb_face(&T, 4, g);
    }
    Mesh bow = sb_done(&T), out;
    CHECK_INT("two cubes at one vertex: refused", GEOM_EINVAL, mesh_subdivide(&bow, 1, SUBDIV_DOO_SABIN, 1000000, &out));
    CHECK("two cubes at one vertex: the message says why",
          strstr(geom_error_message(), "1 non-manifold vertex") != NULL);
    CHECK_INT("two cubes at one vertex: Catmull-Clark refuses too", GEOM_EINVAL,
              mesh_subdivide(&bow, 1, SUBDIV_CATMULL_CLARK, 1000000, &out));
    mesh_free(&bow);
    Builder E = {0};
    for (int v2 = 0; v2 < c.nv; v2++) sb_vertex(&E, c.xyz[3 * v2], c.xyz[3 * v2 + 1], c.xyz[3 * v2 + 2]);
    for (int f = 0; f < c.nf; f++) sb_face(&E, 4, MESH_FACE(&c, f));
    const int fin = sb_vertex(&E, 5, 5, 5);
    sb_tri(&E, c.fv[0], c.fv[1], fin);
    Mesh book = sb_done(&E);
    CHECK_INT("a third face on an edge: refused", GEOM_EINVAL, mesh_subdivide(&book, 1, SUBDIV_DOO_SABIN, 1000000, &out));
    CHECK("a third face on an edge: the message says why",
          strstr(geom_error_message(), "non-manifold edge") != NULL);
    mesh_free(&book);
    mesh_free(&c);
}

int main(void)
{
    weights();
    cube_by_hand();
    for (int n = 3; n <= 8; n++) {
        char name[40];
        snprintf(name, sizeof name, "prism %d", n);
        doosabin_levels(name, shape_prism(n), n <= 4 ? 3 : 2);
        snprintf(name, sizeof name, "antiprism %d", n);
        doosabin_levels(name, shape_antiprism(n), 2);
        snprintf(name, sizeof name, "pyramid %d", n);
        doosabin_levels(name, shape_pyramid(n), 2);
        snprintf(name, sizeof name, "bipyramid %d", n);
        doosabin_levels(name, shape_bipyramid(n), 2);
    }
    doosabin_levels("octahedron", shape_bipyramid(4), 4);
    doosabin_levels("cube", shape_cube(0), 5);
    doosabin_levels("split cube", shape_cube(1), 3);
    doosabin_levels("torus", shape_torus(8, 6, 3, 1), 2);
    /* a 20-gon F-face and a valence-20 V-face at a level stepped with a step's tables */
    doosabin_levels("prism 20", shape_prism(20), 2);
    doosabin_levels("bipyramid 20", shape_bipyramid(20), 2);
    large_faces();
    planar_patch();
    catmull_clark();
    guard_and_refusals();
    peak_memory();
    threads_agree();
    two_sided_faces();
    scheme_table();
    valence_two();
    volume_limit("cube", shape_cube(0));
    volume_limit("trunk", shape_trunk(22, 7));
    return check_status();
}
