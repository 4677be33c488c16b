/* vec3.h — the kernel's one vector type: three doubles in a plain array, with the few
 * operations every geometry file needs. Header-only so each use inlines. */
#ifndef DESSIN_VEC3_H
#define DESSIN_VEC3_H

#include <math.h>

#define GEOM_PI 3.14159265358979323846

static inline void v3_set(double r[3], double x, double y, double z) { r[0] = x; r[1] = y; r[2] = z; }
static inline void v3_copy(double r[3], const double a[3]) { r[0] = a[0]; r[1] = a[1]; r[2] = a[2]; }
static inline void v3_add(double r[3], const double a[3], const double b[3])
{ r[0] = a[0] + b[0]; r[1] = a[1] + b[1]; r[2] = a[2] + b[2]; }
static inline void v3_sub(double r[3], const double a[3], const double b[3])
{ r[0] = a[0] - b[0]; r[1] = a[1] - b[1]; r[2] = a[2] - b[2]; }
static inline void v3_scale(double r[3], const double a[3], double s)
{ r[0] = a[0] * s; r[1] = a[1] * s; r[2] = a[2] * s; }
/* r = a + s b */
static inline void v3_axpy(double r[3], const double a[3], double s, const double b[3])
{ r[0] = a[0] + s * b[0]; r[1] = a[1] + s * b[1]; r[2] = a[2] + s * b[2]; }
static inline double v3_dot(const double a[3], const double b[3])
{ return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static inline void v3_cross(double r[3], const double a[3], const double b[3])
{
    double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
    r[0] = x; r[1] = y; r[2] = z;
}
static inline double v3_len(const double a[3]) { return sqrt(v3_dot(a, a)); }
static inline double v3_dist2(const double a[3], const double b[3])
{
    double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return dx * dx + dy * dy + dz * dz;
}
static inline double v3_dist(const double a[3], const double b[3]) { return sqrt(v3_dist2(a, b)); }
static inline int v3_finite(const double a[3]) { return isfinite(a[0]) && isfinite(a[1]) && isfinite(a[2]); }
/* det(a, b, c) = a . (b x c) */
static inline double v3_det(const double a[3], const double b[3], const double c[3])
{
    return a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2])
         + a[2] * (b[0] * c[1] - b[1] * c[0]);
}
/* Normalises in place; returns the old length (0 leaves a unchanged). */
static inline double v3_normalize(double a[3])
{
    double l = v3_len(a);
    if (l > 0) { a[0] /= l; a[1] /= l; a[2] /= l; }
    return l;
}

#endif
