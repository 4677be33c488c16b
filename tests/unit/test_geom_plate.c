/* Plates: construction, the in-plane basis, Newell normals, centroids, resampling, rejection
 * of degenerate rings, and the rigid transforms. */
#include "check.h"
#include "geom/measure.h"
#include "geom/plate.h"
#include "shapes.h"
#include <stdlib.h>

#define SQ3 1.7320508075688772

static int contains(const char *s, const char *w) { return s && strstr(s, w) != NULL; }

int main(void)
{
    const double o[3] = {0, 0, 0}, zn[3] = {0, 0, 1}, xn[3] = {1, 0, 0}, yn[3] = {0, 1, 0};
    Plate h, p, q;

    /* a regular hexagon of radius 1 in the xy plane, normal +z */
    CHECK_INT("hexagon builds", GEOM_OK, plate_regular(6, 1, 0, o, zn, 0, 0, &h));
    CHECK_INT("hexagon size", 6, plate_size(&h));
    CHECK_NEAR("hexagon p0 x", 1, h.xyz[0], 0);
    CHECK_NEAR("hexagon p1 x", 0.5, h.xyz[3], 1e-15);
    CHECK_NEAR("hexagon p1 y", SQ3 / 2, h.xyz[4], 1e-15);
    CHECK_NEAR("hexagon p3 x", -1, h.xyz[9], 1e-15);
    double n[3];
    plate_normal(&h, n);
    CHECK_NEAR("hexagon normal z", 1, n[2], 1e-15);
    CHECK_NEAR("hexagon normal x", 0, n[0], 1e-15);
    polygon_newell(h.xyz, NULL, 6, 1, n);
    CHECK_NEAR("hexagon Newell = twice area", 3 * SQ3, n[2], 1e-14);
    CHECK_NEAR("hexagon perimeter", 6, points_perimeter(h.xyz, 6), 1e-14);
    CHECK_INT("hexagon not control", 0, h.control);

    /* basis: normal +x starts at +y and turns toward +z; normal +y starts at +x toward -z */
    CHECK_INT("square x builds", GEOM_OK, plate_regular(4, 2, 0, o, xn, 0, 1, &p));
    CHECK_NEAR("normal x: p0 = +y", 2, p.xyz[1], 0);
    CHECK_NEAR("normal x: p1 = +z", 2, p.xyz[5], 0);
    CHECK_NEAR("normal x: p1 y", 0, p.xyz[4], 0);
    plate_normal(&p, n);
    CHECK_NEAR("normal x: Newell x", 1, n[0], 1e-15);
    CHECK_INT("control flag", 1, p.control);
    plate_free(&p);
    CHECK_INT("square y builds", GEOM_OK, plate_regular(4, 1, 0, o, yn, 0, 0, &p));
    CHECK_NEAR("normal y: p0 = +x", 1, p.xyz[0], 0);
    CHECK_NEAR("normal y: p1 = -z", -1, p.xyz[5], 0);
    plate_normal(&p, n);
    CHECK_NEAR("normal y: Newell y", 1, n[1], 1e-15);
    plate_free(&p);

    /* ellipse with start angle 90: p0 on +v, p1 on -u */
    const double c5[3] = {1, 2, 3};
    CHECK_INT("ellipse builds", GEOM_OK, plate_regular(4, 2, 1, c5, zn, 90, 0, &p));
    CHECK_NEAR("ellipse p0 x", 1, p.xyz[0], 0);
    CHECK_NEAR("ellipse p0 y", 3, p.xyz[1], 0);
    CHECK_NEAR("ellipse p1 x", -1, p.xyz[3], 0);
    CHECK_NEAR("ellipse p1 y", 2, p.xyz[4], 0);
    CHECK_NEAR("ellipse p0 z", 3, p.xyz[2], 0);
    CHECK_NEAR("ellipse center", 2, p.center[1], 0);
    plate_free(&p);

    /* from points: mean centroid, given centroid, clockwise points give -z */
    double tri[9] = {0, 0, 0, 3, 0, 0, 0, 3, 0};
    CHECK_INT("triangle builds", GEOM_OK, plate_make(tri, 3, NULL, 0, &p));
    CHECK_NEAR("triangle centroid x", 1, p.center[0], 1e-15);
    CHECK_NEAR("triangle centroid y", 1, p.center[1], 1e-15);
    plate_free(&p);
    double given[3] = {0.5, 0.5, 0};
    CHECK_INT("triangle with center", GEOM_OK, plate_make(tri, 3, given, 0, &p));
    CHECK_NEAR("given centroid kept", 0.5, p.center[0], 0);
    plate_free(&p);
    double cw[12] = {0, 0, 0, 0, 1, 0, 1, 1, 0, 1, 0, 0};
    CHECK_INT("clockwise square", GEOM_OK, plate_make(cw, 4, NULL, 0, &p));
    plate_normal(&p, n);
    CHECK_NEAR("clockwise normal -z", -1, n[2], 1e-15);
    plate_free(&p);

    /* degenerate plates */
    double two[6] = {0, 0, 0, 1, 0, 0};
    CHECK_INT("2 points rejected", GEOM_EINVAL, plate_make(two, 2, NULL, 0, &p));
    CHECK("2 points message", contains(geom_error_message(), "at least 3"));
    double rep[12] = {0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0};
    CHECK_INT("repeated point rejected", GEOM_EINVAL, plate_make(rep, 4, NULL, 0, &p));
    CHECK("repeated message", contains(geom_error_message(), "point 2 repeats point 1"));
    double wrap[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0};
    CHECK_INT("repeated last-first rejected", GEOM_EINVAL, plate_make(wrap, 4, NULL, 0, &p));
    double line[12] = {0, 0, 0, 1, 1, 1, 2, 2, 2, 5, 5, 5};
    CHECK_INT("collinear rejected", GEOM_EINVAL, plate_make(line, 4, NULL, 0, &p));
    CHECK("collinear message", contains(geom_error_message(), "collinear"));
    double bad[9] = {0, 0, 0, 1, 0, 0, 0, NAN, 0};
    CHECK_INT("NaN rejected", GEOM_EINVAL, plate_make(bad, 3, NULL, 0, &p));
    CHECK("NaN message", contains(geom_error_message(), "non-finite"));
    bad[7] = INFINITY;
    CHECK_INT("infinity rejected", GEOM_EINVAL, plate_make(bad, 3, NULL, 0, &p));
    CHECK_INT("regular N=2 rejected", GEOM_EINVAL, plate_regular(2, 1, 0, o, zn, 0, 0, &p));
    CHECK_INT("regular radius 0 rejected", GEOM_EINVAL, plate_regular(5, 0, 0, o, zn, 0, 0, &p));
    CHECK_INT("regular zero normal rejected", GEOM_EINVAL, plate_regular(5, 1, 0, o, o, 0, 0, &p));

    /* resampling: a hexagon to 8 puts midpoints on edges 0 and 1; back to 6 is the hexagon */
    CHECK_INT("hexagon to 8", GEOM_OK, plate_resample(&h, 8, &p));
    CHECK_INT("resampled size 8", 8, p.n);
    CHECK_NEAR("point 1 = midpoint of edge 0 x", 0.75, p.xyz[3], 1e-15);
    CHECK_NEAR("point 1 = midpoint of edge 0 y", SQ3 / 4, p.xyz[4], 1e-15);
    CHECK_NEAR("point 2 = hexagon point 1", h.xyz[3], p.xyz[6], 0);
    CHECK_NEAR("point 3 = midpoint of edge 1 x", 0, p.xyz[9], 1e-15);
    CHECK_NEAR("point 3 = midpoint of edge 1 y", SQ3 / 2, p.xyz[10], 1e-15);
    CHECK_NEAR("point 4 = hexagon point 2", -0.5, p.xyz[12], 1e-15);
    CHECK_NEAR("resampled centroid kept", 0, p.center[0], 0);
    CHECK_INT("8 back to 6", GEOM_OK, plate_resample(&p, 6, &q));
    int same = q.n == 6;
    for (int i = 0; same && i < 18; i++) same = q.xyz[i] == h.xyz[i];
    CHECK("8 back to 6 is the hexagon", same);
    plate_free(&q);
    plate_free(&p);
    /* a square to 12: two points on each edge, a third and two thirds along */
    double sq[12] = {0, 0, 0, 3, 0, 0, 3, 3, 0, 0, 3, 0};
    Plate s;
    plate_make(sq, 4, NULL, 0, &s);
    CHECK_INT("square to 12", GEOM_OK, plate_resample(&s, 12, &p));
    CHECK_NEAR("square p1 x", 1, p.xyz[3], 1e-15);
    CHECK_NEAR("square p2 x", 2, p.xyz[6], 1e-15);
    CHECK_NEAR("square p3 = corner 1", 3, p.xyz[9], 0);
    CHECK_NEAR("square p4 y", 1, p.xyz[13], 1e-15);
    plate_free(&p);
    /* a rectangle to 5: the longest edge (edge 0) gets the point */
    double rect[12] = {0, 0, 0, 4, 0, 0, 4, 1, 0, 0, 1, 0};
    Plate r;
    plate_make(rect, 4, NULL, 0, &r);
    CHECK_INT("rectangle to 5", GEOM_OK, plate_resample(&r, 5, &p));
    CHECK_NEAR("longest edge split", 2, p.xyz[3], 0);
    CHECK_NEAR("longest edge split y", 0, p.xyz[4], 0);
    plate_free(&p);
    /* a pentagon to 4: at the shortest edge the endpoint on its neighbours' chord goes */
    double pent[15] = {0, 0, 0, 1.9, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0};
    Plate t;
    plate_make(pent, 5, NULL, 0, &t);
    CHECK_INT("pentagon to 4", GEOM_OK, plate_resample(&t, 4, &p));
    CHECK_NEAR("(1.9,0) removed, (2,0) kept", 2, p.xyz[3], 0);
    CHECK_NEAR("then (2,2)", 2, p.xyz[7], 0);
    CHECK_INT("4 points left", 4, p.n);
    plate_free(&p);
    CHECK_INT("to 2 rejected", GEOM_EINVAL, plate_resample(&t, 2, &p));
    plate_free(&t);
    plate_free(&r);
    plate_free(&s);

    /* transforms: exact quarter turns, right-hand rule, about a centre */
    double rm[9];
    CHECK_INT("rotation z", GEOM_OK, geom_rotation(zn, 90, rm));
    double pt[3] = {1, 0, 0};
    points_rotate(pt, 1, rm, o);
    CHECK("z 90: x -> y exactly", pt[0] == 0 && pt[1] == 1 && pt[2] == 0);
    geom_rotation(xn, 90, rm);
    double py[3] = {0, 1, 0};
    points_rotate(py, 1, rm, o);
    CHECK("x 90: y -> z exactly", py[0] == 0 && py[1] == 0 && py[2] == 1);
    double dir[3] = {1, 1, 1};
    geom_rotation(dir, 120, rm);
    double px[3] = {1, 0, 0};
    points_rotate(px, 1, rm, o);
    CHECK_NEAR("(1,1,1) 120: x -> y", 1, px[1], 1e-15);
    CHECK_NEAR("(1,1,1) 120: x -> y (x 0)", 0, px[0], 1e-15);
    CHECK_INT("zero axis rejected", GEOM_EINVAL, geom_rotation(o, 10, rm));
    CHECK_INT("plate copy", GEOM_OK, plate_copy(&h, &p));
    const double about[3] = {1, 0, 0};
    CHECK_INT("plate rotate", GEOM_OK, plate_rotate(&p, zn, 180, about));
    CHECK_NEAR("rotated p0 about (1,0,0)", 1, p.xyz[0], 0);
    CHECK_NEAR("rotated p3 about (1,0,0)", 3, p.xyz[9], 1e-15);
    CHECK_NEAR("rotated centroid", 2, p.center[0], 0);
    const double d[3] = {0, 0, 5};
    plate_translate(&p, d);
    CHECK_NEAR("translated z", 5, p.xyz[2], 0);
    CHECK_NEAR("translated centroid z", 5, p.center[2], 0);
    CHECK_INT("plate scale", GEOM_OK, plate_scale(&p, 2, p.center));
    CHECK_NEAR("scaled p0 x", 0, p.xyz[0], 1e-15);
    CHECK_NEAR("scaled perimeter", 12, points_perimeter(p.xyz, 6), 1e-14);
    CHECK_INT("scale 0 rejected", GEOM_EINVAL, plate_scale(&p, 0, o));
    {
        Plate w;
        plate_copy(&h, &w);
        const double inf[3] = {INFINITY, 0, 0};
        CHECK_INT("infinite offset rejected", GEOM_EINVAL, plate_translate(&w, inf));
        CHECK_INT("overflowing scale rejected", GEOM_EINVAL, plate_scale(&w, 1e308, about));
        CHECK("overflow message", contains(geom_error_message(), "non-finite"));
        plate_free(&w);
    }
    {
        /* a huge offset or a tiny factor rounds the points of a unit plate onto one another */
        Plate w;
        plate_copy(&h, &w);
        const double far[3] = {1e308, 1e308, 1e308};
        CHECK_INT("offset that collapses the plate rejected", GEOM_EINVAL, plate_translate(&w, far));
        CHECK("collapse message names the repeat", !strcmp(geom_error_message(), "point 1 repeats point 0"));
        plate_free(&w);
        plate_copy(&h, &w);
        CHECK_INT("a plate 1e-200 across is a plate", GEOM_OK, plate_scale(&w, 1e-200, o));
        CHECK_INT("factor that collapses the plate rejected", GEOM_EINVAL, plate_scale(&w, 1e-200, o));
        CHECK("collapse by scale message", !strncmp(geom_error_message(), "point ", 6));
        plate_free(&w);
        plate_copy(&h, &w);
        const double big[3] = {1e6, -1e6, 3};
        CHECK_INT("a large offset that keeps the points apart is fine", GEOM_OK, plate_translate(&w, big));
        plate_free(&w);
    }
    {
        /* a solid squashed to a point the same way */
        Model m;
        memset(&m, 0, sizeof m);
        m.mesh = shape_cube(0);
        const double far[3] = {1e308, 1e308, 1e308};
        CHECK_INT("offset that collapses a solid rejected", GEOM_EINVAL, model_translate(&m, far));
        CHECK("solid collapse message", contains(geom_error_message(), "zero length"));
        model_free(&m);
        memset(&m, 0, sizeof m);
        m.mesh = shape_cube(0);
        CHECK_INT("a tiny factor is fine once", GEOM_OK, model_scale(&m, 1e-200, o));
        CHECK_INT("and collapses the solid the second time", GEOM_EINVAL, model_scale(&m, 1e-200, o));
        model_free(&m);
        memset(&m, 0, sizeof m);
        m.mesh = shape_cube(0);
        CHECK_INT("an ordinary solid offset is fine", GEOM_OK, model_translate(&m, d));
        CHECK_INT("an ordinary solid scale is fine", GEOM_OK, model_scale(&m, 1e-3, o));
        model_free(&m);
    }
    CHECK_NEAR("original untouched", 1, h.xyz[0], 0);
    plate_free(&p);
    plate_free(&h);
    return check_status();
}
