/* Plates and distance queries at the ends of the double range: rings 1e300 or 1e-300 across
 * are judged as a unit ring is (no overflow of squared distances into "repeated point"), and
 * the nearest vertex and the faces near a point are found on a solid 1e300 across. */
#include "check.h"
#include "geom/measure.h"
#include "geom/plate.h"
#include "shapes.h"

#include <float.h>

static int contains(const char *s, const char *w) { return s && strstr(s, w) != NULL; }

static void scaled_ring(double s, double *xyz)
{
    const double unit[9] = {1, 0, 0, -1, 0, 0, 0, 1, 0};
    for (int i = 0; i < 9; i++) xyz[i] = s * unit[i];
}

static void plates(void)
{
    static const double scales[] = {1, 1e300, 1e-300, 1e150, 1e-150, 8e307, 1e-310};
    for (size_t i = 0; i < sizeof scales / sizeof scales[0]; i++) {
        double xyz[9];
        scaled_ring(scales[i], xyz);
        char label[80];
        snprintf(label, sizeof label, "triangle %g across is a plate", scales[i]);
        CHECK_INT(label, GEOM_OK, plate_check_points("t", xyz, 3));
        Plate p;
        snprintf(label, sizeof label, "triangle %g across: made", scales[i]);
        CHECK_INT(label, GEOM_OK, plate_make(xyz, 3, NULL, 0, &p));
        double n[3];
        plate_normal(&p, n);
        snprintf(label, sizeof label, "triangle %g across: normal -z", scales[i]);
        CHECK(label, n[0] == 0 && n[1] == 0 && n[2] == -1);
        snprintf(label, sizeof label, "triangle %g across: centroid y", scales[i]);
        CHECK_NEAR(label, scales[i] / 3, p.center[1], scales[i] * 1e-15);
        plate_free(&p);
        /* and the same ring with a repeated point or in a line is still refused */
        xyz[3] = xyz[0];
        xyz[4] = xyz[1];
        xyz[5] = xyz[2];
        snprintf(label, sizeof label, "triangle %g across with a repeat refused", scales[i]);
        CHECK(label, plate_check_points("t", xyz, 3) == GEOM_EINVAL && contains(geom_error_message(), "point 1 repeats point 0"));
        scaled_ring(scales[i], xyz);
        xyz[7] = 0;
        xyz[6] = 0.5 * scales[i];
        snprintf(label, sizeof label, "collinear points %g across refused", scales[i]);
        CHECK(label, plate_check_points("t", xyz, 3) == GEOM_EINVAL && contains(geom_error_message(), "collinear"));
    }
    /* points near the largest double: their sum overflows, their mean does not */
    const double big[9] = {1e308, 0, 0, 1.5e308, 1, 0, 1e308, 1e308, 0};
    Plate p;
    CHECK_INT("plate near DBL_MAX: made", GEOM_OK, plate_make(big, 3, NULL, 0, &p));
    CHECK("plate near DBL_MAX: finite centroid", isfinite(p.center[0]) && isfinite(p.center[1]));
    CHECK_NEAR("plate near DBL_MAX: centroid x", 1e308 / 3 * 3.5, p.center[0], 1e294);
    plate_free(&p);
}

static void queries(void)
{
    Mesh cube = shape_cube(0);
    double lo = INFINITY;
    for (int i = 0; i < 3 * cube.nv; i++) if (cube.xyz[i] < lo) lo = cube.xyz[i];
    const double q[3] = {0.9, 0.8, 0.95};
    int v1 = mesh_nearest_vertex(&cube, q);
    int *f1 = NULL, n1 = 0;
    mesh_faces_near(&cube, q, 0.12, &f1, &n1);
    CHECK("unit cube: a nearest vertex and some near faces", v1 >= 0 && n1 > 0 && n1 < cube.nf);
    static const double scales[] = {1e300, 1e-300, 1e200};
    for (size_t s = 0; s < sizeof scales / sizeof scales[0]; s++) {
        Mesh m;
        mesh_copy(&cube, &m);
        for (int i = 0; i < 3 * m.nv; i++) m.xyz[i] *= scales[s];
        double sq[3] = {q[0] * scales[s], q[1] * scales[s], q[2] * scales[s]};
        char label[80];
        snprintf(label, sizeof label, "cube %g across: the same nearest vertex", scales[s]);
        CHECK_INT(label, v1, mesh_nearest_vertex(&m, sq));
        int *f = NULL, n = 0;
        snprintf(label, sizeof label, "cube %g across: the same faces near", scales[s]);
        CHECK(label, mesh_faces_near(&m, sq, 0.12 * scales[s], &f, &n) == GEOM_OK && n == n1
                     && memcmp(f, f1, sizeof(int) * (size_t)n) == 0);
        free(f);
        mesh_free(&m);
    }
    const double far[3] = {DBL_MAX, 0, 0};
    CHECK("a point at DBL_MAX still has a nearest vertex", mesh_nearest_vertex(&cube, far) >= 0);
    free(f1);
    mesh_free(&cube);
}

int main(void)
{
    plates();
    queries();
    return check_status();
}
