/* plates.h — plates and skinned tubes the kernel's tests build solids from: a regular n-gon
 * across the z axis, and a part of hexagons along the x axis, as a script would skin it. */
#ifndef DESSIN_TEST_PLATES_H
#define DESSIN_TEST_PLATES_H

#include "geom/plate.h"
#include "geom/skin.h"

#include <stdlib.h>

/* A regular n-gon of radius r in the plane z, its normal +z, first point START degrees from x. */
static inline Plate ngon(int n, double r, double z, double start)
{
    Plate p;
    double c[3] = {0, 0, z}, nz[3] = {0, 0, 1};
    if (plate_regular(n, r, 0, c, nz, start, 0, &p)) abort();
    return p;
}

/* A part skinned (caps and alignment on) through n <= 8 hexagons across +x at the x
 * positions xs, of radii rs; the plate at index control (or none, when -1) is a control plate. */
static inline int tube(const char *name, const double *xs, const double *rs, int n, int control, Model *out)
{
    static const double xn[3] = {1, 0, 0};
    Plate p[8];
    const Plate *pp[8] = {0};
    for (int i = 0; i < n; i++) {
        double c[3] = {xs[i], 0, 0};
        if (plate_regular(6, rs[i], 0, c, xn, 0, i == control, &p[i])) return 1;
        pp[i] = &p[i];
    }
    int rc = skin(pp, n, name, 1, 1, out);
    for (int i = 0; i < n; i++) plate_free(&p[i]);
    return rc;
}

#endif
