/* Tests of the self-crossing check: the exact orientation against 128-bit integer
 * determinants on nearly coplanar points, the crossing rule on hand-made triangle pairs
 * (crossing, touching at a vertex, along an edge, coplanar), and whole meshes: closed shapes
 * and a subdivided torus have none, a bar pushed through a cube's face has the 12 pairs
 * counted by hand, and the grid finds what an all-pairs search finds. */
#include "check.h"
#include "shapes.h"
#include "geom/selfcross.h"
#include "geom/subdiv.h"

#include <stdint.h>
#include <stdlib.h>

/* the box [lo, hi] as six outward quads */
static void sb_box(Builder *b, const double lo[3], const double hi[3])
{
    static const int faces[24] = {0, 4, 6, 2, 1, 3, 7, 5, 0, 1, 5, 4, 2, 6, 7, 3, 0, 2, 3, 1, 4, 5, 7, 6};
    int first = b->m.nv;
    for (int i = 0; i < 8; i++) sb_vertex(b, i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]);
    for (int f = 0; f < 6; f++) {
        int v[4];
        for (int k = 0; k < 4; k++) v[k] = first + faces[4 * f + k];
        sb_face(b, 4, v);
    }
}

static __int128 det128(const int64_t a[3], const int64_t b[3], const int64_t c[3], const int64_t d[3])
{
    __int128 u[3], v[3], w[3];
    for (int k = 0; k < 3; k++) u[k] = b[k] - a[k], v[k] = c[k] - a[k], w[k] = d[k] - a[k];
    return u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

static uint64_t rng = 88172645463325252ULL;
static int64_t rnd(int bits)
{
    rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
    return (int64_t)(rng >> (64 - bits)) - ((int64_t)1 << (bits - 1));
}

/* Points on a plane through big integer points, the fourth moved off it by -1, 0 or 1 unit:
 * the determinant is tiny beside its terms (2^120), which doubles cannot resolve. */
static void test_orient_exact(void)
{
    int wrong = 0, zeros = 0, naive_wrong = 0;
    for (int t = 0; t < 3000; t++) {
        int64_t a[3], u[3], v[3], d[3], b[3], c[3];
        for (int k = 0; k < 3; k++) a[k] = rnd(40), u[k] = rnd(20), v[k] = rnd(20);
        int64_t i = rnd(18), j = rnd(18);
        for (int k = 0; k < 3; k++) b[k] = a[k] + u[k], c[k] = a[k] + v[k], d[k] = a[k] + i * u[k] + j * v[k];
        d[t % 3] += (t / 3) % 3 - 1;
        __int128 e = det128(a, b, c, d);
        int want = (e > 0) - (e < 0);
        double A[3], B[3], C[3], D[3];
        for (int k = 0; k < 3; k++) A[k] = (double)a[k], B[k] = (double)b[k], C[k] = (double)c[k], D[k] = (double)d[k];
        if (orient3d_exact(A, B, C, D) != want) wrong++;
        if (want == 0) zeros++;
        double ux = B[0] - A[0], uy = B[1] - A[1], uz = B[2] - A[2], vx = C[0] - A[0], vy = C[1] - A[1], vz = C[2] - A[2];
        double wx = D[0] - A[0], wy = D[1] - A[1], wz = D[2] - A[2];
        double naive = ux * (vy * wz - vz * wy) + uy * (vz * wx - vx * wz) + uz * (vx * wy - vy * wx);
        if ((naive > 0) - (naive < 0) != want) naive_wrong++;
    }
    CHECK_INT("orient3d_exact agrees with 128-bit integers on 3000 nearly coplanar cases", 0, wrong);
    CHECK("the cases include exactly coplanar ones", zeros > 500);
    CHECK("and ones plain doubles get wrong (so the exact path is exercised)", naive_wrong > 100);
    double o[3] = {0, 0, 0}, x[3] = {1, 0, 0}, y[3] = {0, 1, 0}, up[3] = {0.3, 0.3, 1e-300};
    CHECK_INT("orient3d_exact: a point 1e-300 above the xy plane", 1, orient3d_exact(o, x, y, up));
    CHECK_INT("orient3d_exact: swapping two points flips the sign", -1, orient3d_exact(o, y, x, up));
}

static void test_triangle_pairs(void)
{
    double a[3] = {0, 0, 0}, b[3] = {4, 0, 0}, c[3] = {0, 4, 0};
    /* a triangle standing through the first one */
    double p[3] = {1, 1, -1}, q[3] = {1, 1, 1}, r[3] = {2, 1, 1};
    CHECK_INT("a triangle standing through another crosses it", 1, triangles_cross(a, b, c, p, q, r));
    CHECK_INT("the test is symmetric", 1, triangles_cross(p, q, r, a, b, c));
    /* the same one lifted so that only its vertex touches the first's interior */
    double p2[3] = {1, 1, 0}, q2[3] = {1, 1, 2}, r2[3] = {2, 1, 2};
    CHECK_INT("touching the other's interior at a vertex only is no crossing", 0, triangles_cross(a, b, c, p2, q2, r2));
    /* its lowest edge lying in the first's plane, inside it */
    double q3[3] = {2, 1, 0}, r3[3] = {1, 1, 2};
    CHECK_INT("an edge lying on the other triangle is no crossing", 0, triangles_cross(a, b, c, p2, q3, r3));
    /* coplanar and overlapping */
    double s1[3] = {1, 1, 0}, s2[3] = {5, 1, 0}, s3[3] = {1, 5, 0};
    CHECK_INT("coplanar overlapping triangles are touching, not crossing", 0, triangles_cross(a, b, c, s1, s2, s3));
    /* a vertex on the plane, the others on both sides: (+, -, 0) still passes through */
    double t1[3] = {1, 1, 0}, t2[3] = {1, 2, 1}, t3[3] = {1, 2, -1};
    CHECK_INT("a triangle through the plane with a vertex in it crosses", 1, triangles_cross(a, b, c, t1, t2, t3));
    /* the standing triangle moved off past the hypotenuse x + y = 4 */
    double u1[3] = {3, 3, -1}, u2[3] = {3, 3, 1}, u3[3] = {4, 3, 1};
    CHECK_INT("planes cross but the triangles miss each other", 0, triangles_cross(a, b, c, u1, u2, u3));
    /* each through the other's plane, meeting at one point only: on the hypotenuse at (3, 1) */
    double e1[3] = {3, 1, -1}, e2[3] = {3, 1, 1}, e3[3] = {3, 3, 1};
    CHECK_INT("meeting at one point of an edge is no crossing", 0, triangles_cross(a, b, c, e1, e2, e3));
    CHECK_INT("nor the other way round", 0, triangles_cross(e1, e2, e3, a, b, c));
    double f1[3] = {2, -1, -1}, f2[3] = {2, 3, 1}, f3[3] = {2, -3, 1};
    CHECK_INT("crossing the other's edge from inside to outside crosses", 1, triangles_cross(a, b, c, f1, f2, f3));
    double g1[3] = {0, 0, 1}, g2[3] = {1, 0, 1}, g3[3] = {0, 1, 1};
    CHECK_INT("parallel planes never cross", 0, triangles_cross(a, b, c, g1, g2, g3));
    double d1[3] = {1, 1, 0}, d2[3] = {2, 2, 0}, d3[3] = {3, 3, 0};
    CHECK_INT("a degenerate triangle never crosses", 0, triangles_cross(p, q, r, d1, d2, d3));
}

/* all pairs, no grid: the reference for mesh_self_crossings */
static long long brute_crossings(const Mesh *m)
{
    int n = m->fstart[m->nf];
    double *cen = calloc((size_t)m->nf * 3, sizeof(double));
    int (*tv)[3] = malloc(sizeof(int[3]) * (size_t)n);
    for (int f = 0; f < m->nf; f++) {
        int d = MESH_DEGREE(m, f);
        for (int i = 0; i < d; i++)
            for (int k = 0; k < 3; k++) cen[3 * f + k] += m->xyz[3 * MESH_FACE(m, f)[i] + k];
        for (int k = 0; k < 3; k++) cen[3 * f + k] *= 1.0 / d;
        for (int i = 0; i < d; i++)
            tv[m->fstart[f] + i][0] = m->nv + f, tv[m->fstart[f] + i][1] = MESH_FACE(m, f)[i],
            tv[m->fstart[f] + i][2] = MESH_FACE(m, f)[(i + 1) % d];
    }
    long long count = 0;
    for (int s = 0; s < n; s++)
        for (int t = s + 1; t < n; t++) {
            int shared = 0;
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) shared |= tv[s][i] == tv[t][j];
            if (shared) continue;
            const double *ps[3], *pt[3];
            for (int i = 0; i < 3; i++) {
                ps[i] = tv[s][i] >= m->nv ? cen + 3 * (tv[s][i] - m->nv) : m->xyz + 3 * tv[s][i];
                pt[i] = tv[t][i] >= m->nv ? cen + 3 * (tv[t][i] - m->nv) : m->xyz + 3 * tv[t][i];
            }
            count += triangles_cross(ps[0], ps[1], ps[2], pt[0], pt[1], pt[2]);
        }
    free(cen);
    free(tv);
    return count;
}

static void test_meshes(void)
{
    long long n = -1;
    int pairs[16], np = -1;
    Mesh cube = shape_cube(1);
    CHECK_INT("cube: runs", GEOM_OK, mesh_self_crossings(&cube, &n, pairs, 8, &np));
    CHECK_INT("a closed cube does not cross itself", 0, n);
    CHECK_INT("and lists no pair", 0, np);
    mesh_free(&cube);

    Mesh torus = shape_torus(12, 8, 3, 1), fine;
    CHECK_INT("torus level 2: subdivides", GEOM_OK, mesh_subdivide(&torus, 2, SUBDIV_DOO_SABIN, 1000000, &fine));
    CHECK_INT("torus level 2: runs", GEOM_OK, mesh_self_crossings(&fine, &n, NULL, 0, NULL));
    CHECK_INT("a torus subdivided twice does not cross itself", 0, n);
    mesh_free(&fine);
    mesh_free(&torus);

    /* A bar 1.8 long, of square section 0.4 x 0.4, pushed through the face x = 2 of the cube [0,2]^3,
     * inside the face's lowest fan triangle (z < y, z < 2 - y). Each of the bar's four long
     * faces fans into four triangles about its centroid at x = 2.3; three of them reach
     * back past x = 2 (the one on the far end edge, x in [2.3, 3.2], does not), and each
     * meets that one triangle of the cube's face in a segment inside it: 4 x 3 = 12. */
    Builder b = {0};
    double lo[3] = {0, 0, 0}, hi[3] = {2, 2, 2}, blo[3] = {1.4, 0.8, 0.2}, bhi[3] = {3.2, 1.2, 0.6};
    sb_box(&b, lo, hi);
    sb_box(&b, blo, bhi);
    Mesh bar = sb_done(&b);
    CHECK_INT("bar through a face: runs", GEOM_OK, mesh_self_crossings(&bar, &n, pairs, 8, &np));
    CHECK_INT("a bar pushed through a cube's face: 12 crossing triangle pairs", 12, n);
    CHECK_INT("in 4 pairs of faces", 4, np);
    /* the cube's face x = 2 is its face 1; the bar's long faces are 8 (y lo), 9 (y hi),
     * 10 (z lo), 11 (z hi) */
    int want[8] = {1, 8, 1, 9, 1, 10, 1, 11};
    CHECK("the pairs are the cube's x = 2 face with each long face of the bar, ascending",
          np == 4 && memcmp(pairs, want, sizeof want) == 0);
    CHECK_INT("the list stops at max_pairs", GEOM_OK, mesh_self_crossings(&bar, &n, pairs, 2, &np));
    CHECK("keeping the first two", np == 2 && n == 12 && pairs[1] == 8 && pairs[3] == 9);
    CHECK_INT("brute force agrees on the bar", 12, brute_crossings(&bar));
    bar.vpart = malloc(sizeof(int) * 16);
    for (int v = 0; v < 16; v++) bar.vpart[v] = v < 8 ? 0 : 1;
    long long byparts[4] = {-1, -1, -1, -1};
    CHECK_INT("by parts: runs", GEOM_OK, mesh_self_crossing_parts(&bar, 2, byparts, &n));
    CHECK("by parts: all 12 between the cube (part 0) and the bar (part 1)",
          n == 12 && byparts[1] == 12 && byparts[0] == 0 && byparts[3] == 0 && byparts[2] == 0);
    bar.vpart[1] = 1, bar.vpart[3] = 1, bar.vpart[5] = 1;   /* 3 of the face x = 2 (1, 3, 7, 5) */
    mesh_self_crossing_parts(&bar, 2, byparts, &n);
    CHECK("a face takes the part of most of its vertices: the cube's x = 2 face is now part 1",
          byparts[3] == 12 && byparts[1] == 0);
    CHECK_INT("no parts is refused", GEOM_EINVAL, mesh_self_crossing_parts(&bar, 0, byparts, &n));
    free(bar.vpart);
    bar.vpart = NULL;
    /* pulled back inside the cube: no crossing */
    for (int v = 8; v < 16; v++) bar.xyz[3 * v] -= 1.3;
    CHECK_INT("bar inside: runs", GEOM_OK, mesh_self_crossings(&bar, &n, NULL, 0, NULL));
    CHECK_INT("the bar pulled inside the cube crosses nothing", 0, n);
    /* its end face exactly on the cube's face (x = 2): touching, not crossing */
    for (int v = 8; v < 16; v++) bar.xyz[3 * v] += 0.1;
    CHECK_INT("bar end on the face: runs", GEOM_OK, mesh_self_crossings(&bar, &n, NULL, 0, NULL));
    CHECK_INT("a face lying on another face touches it: no crossing", 0, n);
    mesh_free(&bar);

    /* a torus whose vertices are jittered until it folds through itself: the grid finds
     * what the all-pairs search finds */
    Mesh crumpled = shape_torus(16, 10, 2, 0.8);
    for (int v = 0; v < crumpled.nv; v++)
        for (int k = 0; k < 3; k++) crumpled.xyz[3 * v + k] += (double)rnd(20) / (1 << 19) * 0.6;
    long long brute = brute_crossings(&crumpled);
    CHECK_INT("crumpled torus: runs", GEOM_OK, mesh_self_crossings(&crumpled, &n, NULL, 0, NULL));
    CHECK("the crumpled torus crosses itself", brute > 0);
    CHECK_INT("grid and all-pairs search find the same count", brute, n);
    Mesh cfine;
    mesh_subdivide(&crumpled, 1, SUBDIV_DOO_SABIN, 1000000, &cfine);
    brute = brute_crossings(&cfine);
    mesh_self_crossings(&cfine, &n, NULL, 0, NULL);
    CHECK_INT("and on it subdivided once", brute, n);
    /* moved far off and scaled: the same pairs */
    for (int v = 0; v < cfine.nv; v++)
        for (int k = 0; k < 3; k++) cfine.xyz[3 * v + k] = cfine.xyz[3 * v + k] * 8 + 1024;
    long long moved;
    mesh_self_crossings(&cfine, &moved, NULL, 0, NULL);
    CHECK_INT("scaled by 8 and moved by 1024: the same count", n, moved);
    mesh_free(&cfine);
    mesh_free(&crumpled);

    Mesh bad = shape_cube(0);
    bad.xyz[4] = NAN;
    CHECK_INT("a vertex that is not finite is refused", GEOM_EINVAL, mesh_self_crossings(&bad, &n, NULL, 0, NULL));
    mesh_free(&bad);
}

int main(void)
{
    test_orient_exact();
    test_triangle_pairs();
    test_meshes();
    return check_status();
}
