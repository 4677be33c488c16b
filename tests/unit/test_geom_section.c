/* Tests of measuring on the surface as a tape measures: a box's section girth is 2(a + b)
 * and its extents a and b, also in a plane holding a face; a regular prism's is the
 * polygon's perimeter, near 2 pi r; parts measured apart; a plane that misses; the other
 * axes; and model_surface's parts for joint rings. */
#include "check.h"
#include "shapes.h"
#include "geom/measure.h"
#include "geom/subdiv.h"

#include <stdlib.h>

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

static void test_box(void)
{
    Builder b = {0};
    double lo[3] = {-1.5, 2, 0}, hi[3] = {3.5, 5, 7};   /* a = 5, b = 3 */
    sb_box(&b, lo, hi);
    Mesh box = sb_done(&b);
    Section s;
    CHECK_INT("box: section at z = 2.5", GEOM_OK, mesh_section(&box, 2, 2.5, NULL, 0, &s));
    CHECK_NEAR("box girth = 2 (a + b) = 16", 16.0, s.girth, 1e-12);
    CHECK_INT("its hull is the rectangle", 4, s.nhull);
    CHECK_NEAR("breadth (x extent) 5", 5.0, s.hi[0] - s.lo[0], 1e-12);
    CHECK_NEAR("depth (y extent) 3", 3.0, s.hi[1] - s.lo[1], 1e-12);
    CHECK_NEAR("x from -1.5", -1.5, s.lo[0], 1e-12);
    CHECK_INT("in the plane of the bottom face", GEOM_OK, mesh_section(&box, 2, 0, NULL, 0, &s));
    CHECK_NEAR("the bottom face's outline: 16", 16.0, s.girth, 1e-12);
    CHECK_INT("plane x = 0", GEOM_OK, mesh_section(&box, 0, 0, NULL, 0, &s));
    CHECK_NEAR("section by x = 0: 2 (3 + 7) = 20", 20.0, s.girth, 1e-12);
    CHECK_NEAR("its u is y: extent 3", 3.0, s.hi[0] - s.lo[0], 1e-12);
    CHECK_NEAR("its v is z: extent 7", 7.0, s.hi[1] - s.lo[1], 1e-12);
    CHECK_INT("plane y = 4", GEOM_OK, mesh_section(&box, 1, 4, NULL, 0, &s));
    CHECK_NEAR("section by y = 4: 2 (5 + 7) = 24", 24.0, s.girth, 1e-12);
    CHECK_INT("a plane above the box", GEOM_OK, mesh_section(&box, 2, 7.5, NULL, 0, &s));
    CHECK("misses: no points, girth 0, extents 0", s.npoints == 0 && s.girth == 0 && s.hi[0] - s.lo[0] == 0);
    CHECK_INT("a plane that is not finite is refused", GEOM_EINVAL, mesh_section(&box, 2, NAN, NULL, 0, &s));
    mesh_free(&box);
}

static void test_parts(void)
{
    /* two boxes side by side, 2 apart: parts 0 and 1 */
    Builder b = {0};
    double lo0[3] = {0, 0, 0}, hi0[3] = {1, 2, 3}, lo1[3] = {3, 0, 0}, hi1[3] = {4, 2, 3};
    sb_box(&b, lo0, hi0);
    sb_box(&b, lo1, hi1);
    Mesh two = sb_done(&b);
    two.vpart = malloc(sizeof(int) * 16);
    for (int v = 0; v < 16; v++) two.vpart[v] = v >= 8;
    Section s;
    mesh_section(&two, 2, 1, NULL, 2, &s);
    CHECK_NEAR("both boxes: the hull around both, 2 (4 + 2) = 12", 12.0, s.girth, 1e-12);
    unsigned char second[2] = {0, 1};
    mesh_section(&two, 2, 1, second, 2, &s);
    CHECK_NEAR("part 1 alone: 2 (1 + 2) = 6", 6.0, s.girth, 1e-12);
    CHECK_NEAR("part 1 alone starts at x = 3", 3.0, s.lo[0], 1e-12);
    /* one vertex of box 1 given to part 0: the faces using it no longer count */
    two.vpart[15] = 0;
    mesh_section(&two, 2, 1, second, 2, &s);
    CHECK_NEAR("faces with a vertex outside the parts are left out: one corner goes", 1 + 2 + sqrt(5.0), s.girth, 1e-12);
    mesh_free(&two);
}

static void test_prism(void)
{
    int n = 96;
    Mesh prism = shape_prism(n);
    for (int v = 0; v < prism.nv; v++)
        for (int k = 0; k < 3; k++) prism.xyz[3 * v + k] *= 10;   /* radius 10, height 10 */
    Section s;
    mesh_section(&prism, 2, 5, NULL, 0, &s);
    CHECK_NEAR("a regular 96-gon prism: girth 2 n r sin(pi / n)", 2 * n * 10 * sin(SHAPE_PI / n), s.girth, 1e-9);
    CHECK_NEAR("within 0.02 % of 2 pi r", 2 * SHAPE_PI * 10, s.girth, 2 * SHAPE_PI * 10 * 2e-4);
    CHECK_NEAR("breadth 2r", 20.0, s.hi[0] - s.lo[0], 1e-9);
    Mesh fine;
    mesh_subdivide(&prism, 2, SUBDIV_DOO_SABIN, 1000000, &fine);
    mesh_section(&fine, 2, 5, NULL, 0, &s);
    /* Doo-Sabin pulls the side in by about a quarter of the chord's sagitta per step: tiny */
    CHECK_NEAR("subdivided twice, mid-height: still within 0.1 % of 2 pi r", 2 * SHAPE_PI * 10, s.girth, 2 * SHAPE_PI * 10 * 1e-3);
    mesh_free(&fine);
    mesh_free(&prism);
}

static void test_model_surface(void)
{
    /* a cube whose top four vertices form the ring of joint 0 (parent part 0, child part 1) */
    Model m = {0};
    Mesh cube = shape_centred_cube(1);
    m.mesh = cube;
    for (int v = 4; v < 8; v++) m.mesh.vpart[v] = -1;
    Joint j = {0};
    j.parent_part = 0, j.child_part = 1;
    m.joints = &j;
    m.njoints = 1;
    Mesh s;
    CHECK_INT("model_surface level 1", GEOM_OK, model_surface(&m, 1, 1000, &s));
    int neg = 0, ones = 0;
    for (int v = 0; v < s.nv; v++) neg += s.vpart[v] < 0, ones += s.vpart[v] == 1;
    CHECK_INT("no vertex is left in a joint ring", 0, neg);
    CHECK_INT("the ring's 4 x 3 corners go to the child part", 12, ones);
    mesh_free(&s);
    j.child_part = -1;
    model_surface(&m, 0, 1000, &s);
    ones = 0;
    for (int v = 0; v < s.nv; v++) ones += s.vpart[v] == 0;
    CHECK_INT("with no child part, to the parent part", 8, ones);
    mesh_free(&s);
    CHECK_INT("over max_faces: refused", GEOM_ETOOBIG, model_surface(&m, 3, 100, &s));
    mesh_free(&m.mesh);
}

int main(void)
{
    test_box();
    test_parts();
    test_prism();
    test_model_surface();
    return check_status();
}
