/* Tests of the mesh life cycle: deep copies of meshes and models are independent of their
 * source, a new model's arrays are allocated whole, the error path keeps the message it was
 * given, and the one face normal (polygon_newell) of a known face. */
#include "check.h"
#include "geom/measure.h"
#include "geom/mesh.h"

#include <stdlib.h>
#include <string.h>

static char *str(const char *s) { char *p = malloc(strlen(s) + 1); strcpy(p, s); return p; }

static void test_model_alloc(void)
{
    Model m = {0};
    CHECK_INT("model_alloc 4 vertices, 2 faces, 6 corners", GEOM_OK, model_alloc(&m, 4, 2, 6));
    CHECK("model_alloc sets the counts", m.mesh.nv == 4 && m.mesh.nf == 2);
    CHECK("model_alloc makes every polyhedron array",
          m.mesh.xyz && m.rest && m.mesh.vpart && m.mesh.fstart && m.mesh.fv);
    /* the last element of each array, so that a memory checker sees a short allocation */
    m.mesh.xyz[11] = m.rest[11] = 1;
    m.mesh.fstart[2] = m.mesh.fv[5] = 6;
    m.mesh.vpart[3] = 0;
    model_free(&m);
    CHECK("model_free after model_alloc zeroes", m.mesh.nv == 0 && !m.rest && !m.mesh.xyz);
    CHECK_INT("model_alloc of an empty polyhedron", GEOM_OK, model_alloc(&m, 0, 0, 0));
    CHECK("an empty polyhedron still has its arrays", m.mesh.xyz && m.rest && m.mesh.fstart && m.mesh.fv);
    model_free(&m);
}

/* the unit square in z = 0 seen from +z through corners 3, 1, 0, 2 of a table out of order */
static void test_polygon_newell(void)
{
    double xyz[12] = {1, 1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0};
    const int corner[4] = {3, 2, 0, 1};
    double n[3];
    polygon_newell(xyz, corner, 4, 1, n);
    CHECK("square Newell normal = twice its area along +z", n[0] == 0 && n[1] == 0 && n[2] == 2);
    polygon_newell(xyz, corner, 4, 0.5, n);
    CHECK("coordinates scaled by 1/2 first: a quarter of it", n[0] == 0 && n[1] == 0 && n[2] == 0.5);
    double tri[9] = {0, 0, 0, 0, 0, 3, 0, 4, 0};
    polygon_newell(tri, NULL, 3, 1, n);
    CHECK("triangle in x = 0 in table order: normal -x, twice its area 6", n[0] == -12 && n[1] == 0 && n[2] == 0);
}

int main(void)
{
    test_model_alloc();
    test_polygon_newell();
    double xyz[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    int fstart[5] = {0, 3, 6, 9, 12};
    int fv[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    int vpart[4] = {0, 0, 1, 1};
    Mesh src = {4, 4, xyz, fstart, fv, vpart}, dst;

    CHECK_INT("mesh_copy returns ok", GEOM_OK, mesh_copy(&src, &dst));
    CHECK_INT("mesh_bytes: 12 doubles, 5 offsets, 12 corners, 4 part ids",
              (int)(sizeof xyz + sizeof fstart + sizeof fv + sizeof vpart), (int)mesh_bytes(&dst));
    CHECK("mesh_copy new arrays", dst.xyz != xyz && dst.fv != fv && dst.fstart != fstart && dst.vpart != vpart);
    CHECK("mesh_copy same coordinates", memcmp(dst.xyz, xyz, sizeof xyz) == 0);
    CHECK("mesh_copy same faces", memcmp(dst.fv, fv, sizeof fv) == 0 && memcmp(dst.fstart, fstart, sizeof fstart) == 0);
    CHECK("mesh_copy same parts", memcmp(dst.vpart, vpart, sizeof vpart) == 0);
    dst.xyz[0] = 5;
    CHECK("mesh_copy independent", xyz[0] == 0);
    mesh_free(&dst);
    CHECK("mesh_free zeroes", dst.nv == 0 && dst.nf == 0 && !dst.xyz && !dst.fv && !dst.fstart && !dst.vpart);

    Mesh novp = {4, 4, xyz, fstart, fv, NULL};
    CHECK_INT("mesh_bytes without part ids", (int)(sizeof xyz + sizeof fstart + sizeof fv), (int)mesh_bytes(&novp));
    CHECK_INT("mesh_copy without parts", GEOM_OK, mesh_copy(&novp, &dst));
    CHECK("mesh_copy keeps NULL vpart", dst.vpart == NULL && dst.nf == 4);
    mesh_free(&dst);

    Model m = {0}, c;
    CHECK_INT("mesh_copy into model", GEOM_OK, mesh_copy(&src, &m.mesh));
    m.rest = malloc(sizeof xyz); memcpy(m.rest, xyz, sizeof xyz);
    m.nparts = 2; m.parts = calloc(2, sizeof(Part));
    m.parts[0].name = str("trunk"); m.parts[0].joint = -1;
    m.parts[1].name = str("arm");   m.parts[1].joint = 0;
    m.nrings = 1; m.rings = calloc(1, sizeof(Ring));
    m.rings[0].role = RING_JOINT; m.rings[0].n = 3; m.rings[0].v = malloc(3 * sizeof(int));
    m.rings[0].v[0] = 0; m.rings[0].v[1] = 1; m.rings[0].v[2] = 2;
    m.nnamed = 1; m.named = calloc(1, sizeof(NamedFace));
    m.named[0].name = str("end"); m.named[0].face = 3;
    m.njoints = 1; m.joints = calloc(1, sizeof(Joint));
    m.joints[0].name = str("elbow"); m.joints[0].coefficient = 0.5; m.joints[0].muscle_scale = 1;

    CHECK_INT("model_copy returns ok", GEOM_OK, model_copy(&m, &c));
    CHECK_STR("model_copy part name", "arm", c.parts[1].name);
    CHECK("model_copy part name is new", c.parts[1].name != m.parts[1].name);
    CHECK_INT("model_copy part joint", 0, c.parts[1].joint);
    CHECK("model_copy ring is new", c.rings[0].v != m.rings[0].v && c.rings[0].v[2] == 2 && c.rings[0].n == 3);
    CHECK_STR("model_copy named face", "end", c.named[0].name);
    CHECK_INT("model_copy named face index", 3, c.named[0].face);
    CHECK_STR("model_copy joint name", "elbow", c.joints[0].name);
    CHECK_NEAR("model_copy joint coefficient", 0.5, c.joints[0].coefficient, 0);
    CHECK("model_copy rest is new", c.rest != m.rest && c.rest[3] == 1);
    m.parts[1].name[0] = 'X';
    CHECK_STR("model_copy independent", "arm", c.parts[1].name);
    model_free(&m);
    model_free(&c);
    CHECK("model_free zeroes", c.nparts == 0 && !c.parts && !c.mesh.xyz);

    CHECK_INT("geom_fail returns its code", GEOM_EINVAL, geom_fail(GEOM_EINVAL, "f: %d bad", 3));
    CHECK_STR("geom_fail message", "f: 3 bad", geom_error_message());
    return check_status();
}
