/* plate.h — plates (the paper's cross sections: an ordered ring of points and its centroid),
 * their construction, normal and resampling, and the rigid transforms shared by plates and
 * solids. */
#ifndef DESSIN_PLATE_H
#define DESSIN_PLATE_H

#include "geom/mesh.h"

/* A plate's points run counter-clockwise seen from the side its (Newell) normal points to. */
typedef struct Plate {
    int n;              /* number of points, >= 3 */
    double *xyz;        /* 3*n coordinates, in order */
    double center[3];   /* the centroid: the mean of the points unless given */
    int control;        /* 1 for a deformation-control plate */
} Plate;

/* Far beyond any cross section a modeller draws, and small enough that the quadratic steps
 * (twist alignment, resampling, partner search) stay well under a second. */
#define PLATE_MAX_POINTS 10000

/* Checks a ring of points for use as a plate: n >= 3, finite coordinates, no repeated
 * consecutive points (the last and first count as consecutive), not all collinear, and a
 * non-zero Newell normal. Returns GEOM_EINVAL otherwise, the message starting with fn, which
 * names what is checked ("POINTS", "plate 2"; NULL: nothing), never the caller. */
int plate_check_points(const char *fn, const double *xyz, int n);

/* A plate through the n points xyz (copied). center NULL: the mean of the points. */
int plate_make(const double *xyz, int n, const double *center, int control, Plate *out);

/* A regular n-gon, or an ellipse with semi-axes radius (along u) and radius_y (along v;
 * radius_y <= 0 means radius), in the plane through center perpendicular to normal:
 *   p_k = center + radius cos(a_k) u + radius_y sin(a_k) v,  a_k = start_deg + 360 k / n,
 * with the in-plane basis of plate_basis, so the points run counter-clockwise seen from the
 * side normal points to. The centroid is center. */
int plate_regular(int n, double radius, double radius_y, const double center[3],
                  const double normal[3], double start_deg, int control, Plate *out);

/* The deterministic in-plane basis for a unit normal N: u is the world x axis projected into
 * the plane (the world y axis when |N.x| > 0.9), normalised; v = N x u. So u x v = N; for
 * N = +z, u = +x and v = +y; for N = +x, u = +y and v = +z; for N = +y, u = +x, v = -z. */
void plate_basis(const double normal[3], double u[3], double v[3]);

void plate_free(Plate *p);
/* The bytes of memory p's points hold. */
size_t plate_bytes(const Plate *p);
int  plate_copy(const Plate *src, Plate *dst);

/* The plate's unit Newell normal. */
void plate_normal(const Plate *p, double normal[3]);
/* The plate's size: its number of points (plates of equal size skin by quads). */
static inline int plate_size(const Plate *p) { return p->n; }
/* The perimeter of the closed ring. */
double points_perimeter(const double *xyz, int n);

/* Resampling a closed ring of m points to n, as the paper matches connection faces of
 * different vertex counts.
 * Growing (n > m): new points go on the longest edges first -- each new point goes to the
 * edge whose pieces are currently longest (ties: the lowest edge index) and an edge's points
 * are spread evenly along it, so one point on an edge is its midpoint. insert[e] (m entries)
 * is the number of new points on edge e (from point e to point e+1).
 * Shrinking (n < m): points are removed at the currently shortest edge (ties: the lowest
 * position), taking the endpoint that lies closer to the chord of its two neighbours (ties:
 * the later endpoint); removed[k] is the k-th removed point and kept[k] the other endpoint of
 * that edge (the point that absorbs it), both in the original numbering, m - n entries each.
 * So a hexagon grown to 8 and shrunk back to 6 is the same hexagon. */
typedef struct ResamplePlan {
    int m, n;
    int *insert;        /* growing: m counts; else NULL */
    int *removed, *kept;/* shrinking: m - n indices each; else NULL */
} ResamplePlan;
int  resample_plan(const double *xyz, int m, int n, ResamplePlan *plan);
void resample_plan_free(ResamplePlan *plan);

/* The same outline with n points (see ResamplePlan); the centroid and control flag are kept.
 * n < 3, n > PLATE_MAX_POINTS or a degenerate result is GEOM_EINVAL. */
int plate_resample(const Plate *p, int n, Plate *out);

/* ----- rigid transforms -----------------------------------------------------------------
 * Angles in degrees, positive by the right-hand rule (counter-clockwise seen from the
 * positive end of the axis). Multiples of 90 degrees are exact. */

/* The rotation matrix (row-major) about a non-zero axis direction. */
int  geom_rotation(const double axis[3], double degrees, double r[9]);
/* p <- center + R (p - center) for n points. */
void points_rotate(double *xyz, int n, const double r[9], const double center[3]);
void points_translate(double *xyz, int n, const double d[3]);
void points_scale(double *xyz, int n, double s, const double center[3]);

/* In place (transform a copy to keep the original). The centroid moves with the points.
 * Scale s must be finite and non-zero. A result that overflows to infinity is GEOM_EINVAL
 * and leaves the object unusable, so callers transform a copy they can drop. */
int  plate_translate(Plate *p, const double d[3]);
int  plate_scale(Plate *p, double s, const double center[3]);
int  plate_rotate(Plate *p, const double axis[3], double degrees, const double center[3]);

/* In place, on rest and posed positions and joint pivots alike. A negative scale mirrors the
 * solid, so its faces are reversed to stay outward. */
int  model_translate(Model *m, const double d[3]);
int  model_scale(Model *m, double s, const double center[3]);
int  model_rotate(Model *m, const double axis[3], double degrees, const double center[3]);

#endif
