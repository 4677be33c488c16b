/* plate.c — plates: checking and building rings of points, regular polygons and ellipses,
 * the Newell normal, resampling to another point count, and the rigid transforms (rotation
 * matrices, plate and solid translate/scale/rotate). */
#include "geom/plate.h"
#include "geom/measure.h"
#include "geom/vec3.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define P(xyz, i) ((xyz) + 3 * (i))

/* Relative tolerance for "the same point" and "on one line": far below any modelling scale,
 * far above rounding noise. */
#define PLATE_EPS 1e-12
/* Lengths this close (relatively) are equal when resampling, so that the edges of a regular
 * polygon tie exactly and the tie rule, not rounding, picks the edge. */
#define LENGTH_TIE 1e-9

double points_perimeter(const double *xyz, int n)
{
    double s = 0;
    for (int i = 0; i < n; i++) s += v3_dist(P(xyz, i), P(xyz, (i + 1) % n));
    return s;
}

/* The power of two 2^k that brings coordinates of magnitude up to M near 1, or k = 0 when
 * squares and products of them can neither overflow nor underflow. Scaling by ldexp is
 * exact, subnormal coordinates included. */
static int safe_exponent(double M)
{
    if (M > 1e-100 && M < 1e100) return 0;
    return M > 0 && isfinite(M) ? -ilogb(M) : 0;
}

static double *scaled_copy(const double *xyz, int n, int k)
{
    double *q = malloc(sizeof(double) * 3 * (size_t)n);
    if (q) for (int i = 0; i < 3 * n; i++) q[i] = ldexp(xyz[i], k);
    return q;
}

static double max_abs_coord(const double *xyz, int n)
{
    double M = 0;
    for (int i = 0; i < 3 * n; i++)
        if (isfinite(xyz[i]) && fabs(xyz[i]) > M) M = fabs(xyz[i]);
    return M;
}

static int check_points(const char *fn, const double *xyz, int n);

/* The checks are relative to the ring's size, so they are made on a copy brought near unit
 * size: points 1e300 apart must not look repeated because their squared distance
 * overflows, nor points 1e-300 apart because it underflows. */
int plate_check_points(const char *fn, const double *xyz, int n)
{
    int k = n >= 3 && n <= PLATE_MAX_POINTS ? safe_exponent(max_abs_coord(xyz, n)) : 0;
    if (k == 0) return check_points(fn, xyz, n);
    double *q = scaled_copy(xyz, n, k);
    if (!q) return geom_fail(GEOM_ENOMEM, "out of memory for %d points", n);
    int rc = check_points(fn, q, n);
    free(q);
    return rc;
}

static int check_points(const char *fn, const double *xyz, int n)
{
    const char *sep = fn ? ": " : "";   /* fn: what is checked, or NULL */
    if (!fn) fn = "";
    if (n < 3) return geom_fail(GEOM_EINVAL, "%s%sa plate needs at least 3 points, got %d", fn, sep, n);
    if (n > PLATE_MAX_POINTS)
        return geom_fail(GEOM_EINVAL, "%s%s%d points is more than a plate may have (%d)", fn, sep, n, PLATE_MAX_POINTS);
    double lo[3], hi[3];
    for (int i = 0; i < n; i++) {
        const double *p = P(xyz, i);
        if (!v3_finite(p)) return geom_fail(GEOM_EINVAL, "%s%spoint %d has a non-finite coordinate", fn, sep, i);
        for (int k = 0; k < 3; k++) {
            if (i == 0 || p[k] < lo[k]) lo[k] = p[k];
            if (i == 0 || p[k] > hi[k]) hi[k] = p[k];
        }
    }
    double diag = v3_dist(lo, hi);
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        if (v3_dist(P(xyz, i), P(xyz, j)) <= PLATE_EPS * diag)
            return geom_fail(GEOM_EINVAL, "%s%spoint %d repeats point %d", fn, sep, j, i);
    }
    /* Collinear: every point within a relative hair of the line from point 0 to the point
     * farthest from it. */
    int far = 0;
    double dfar = 0;
    for (int i = 1; i < n; i++) {
        double d = v3_dist2(P(xyz, i), P(xyz, 0));
        if (d > dfar) dfar = d, far = i;
    }
    double axis[3], off = 0;
    v3_sub(axis, P(xyz, far), P(xyz, 0));
    double alen = v3_normalize(axis);
    for (int i = 1; i < n; i++) {
        double d[3], c[3];
        v3_sub(d, P(xyz, i), P(xyz, 0));
        v3_cross(c, d, axis);
        double h = v3_len(c);
        if (h > off) off = h;
    }
    if (off <= PLATE_EPS * alen) return geom_fail(GEOM_EINVAL, "%s%sall %d points are collinear", fn, sep, n);
    double nrm[3];
    polygon_newell(xyz, NULL, n, 1, nrm);
    if (v3_len(nrm) <= PLATE_EPS * diag * diag)
        return geom_fail(GEOM_EINVAL, "%s%sthe points enclose no area (their Newell normal is zero)", fn, sep);
    return GEOM_OK;
}

int plate_make(const double *xyz, int n, const double *center, int control, Plate *out)
{
    memset(out, 0, sizeof *out);
    int rc = plate_check_points("POINTS", xyz, n);
    if (rc) return rc;
    if (center && !v3_finite(center)) return geom_fail(GEOM_EINVAL, "the center is not finite");
    out->xyz = malloc(sizeof(double) * 3 * (size_t)n);
    if (!out->xyz) return geom_fail(GEOM_ENOMEM, "out of memory for %d points", n);
    memcpy(out->xyz, xyz, sizeof(double) * 3 * (size_t)n);
    out->n = n;
    out->control = control ? 1 : 0;
    if (center) v3_copy(out->center, center);
    else {
        double c[3] = {0, 0, 0};
        for (int i = 0; i < n; i++) v3_add(c, c, P(xyz, i));
        v3_scale(out->center, c, 1.0 / n);
        if (!v3_finite(out->center)) {
            /* the sum overflowed (points near the largest double): divide first */
            c[0] = c[1] = c[2] = 0;
            for (int i = 0; i < n; i++)
                for (int k = 0; k < 3; k++) c[k] += P(xyz, i)[k] / n;
            v3_copy(out->center, c);
        }
    }
    return GEOM_OK;
}

void plate_basis(const double normal[3], double u[3], double v[3])
{
    double a[3] = {1, 0, 0};
    if (fabs(normal[0]) > 0.9) v3_set(a, 0, 1, 0);
    v3_axpy(u, a, -v3_dot(a, normal), normal);
    v3_normalize(u);
    v3_cross(v, normal, u);
}

/* cos and sin of an angle in degrees, exact at multiples of 90. */
static void cos_sin_deg(double deg, double *c, double *s)
{
    double r = fmod(deg, 360.0);
    if (r < 0) r += 360.0;
    if (r == 0) { *c = 1; *s = 0; return; }
    if (r == 90) { *c = 0; *s = 1; return; }
    if (r == 180) { *c = -1; *s = 0; return; }
    if (r == 270) { *c = 0; *s = -1; return; }
    double a = r * (GEOM_PI / 180.0);
    *c = cos(a);
    *s = sin(a);
}

int plate_regular(int n, double radius, double radius_y, const double center[3],
                  const double normal[3], double start_deg, int control, Plate *out)
{
    memset(out, 0, sizeof *out);
    if (n < 3) return geom_fail(GEOM_EINVAL, "N must be at least 3, got %d", n);
    if (n > PLATE_MAX_POINTS) return geom_fail(GEOM_EINVAL, "N = %d is too large", n);
    if (!isfinite(radius) || radius <= 0)
        return geom_fail(GEOM_EINVAL, "RADIUS must be a positive finite number");
    if (!isfinite(radius_y)) return geom_fail(GEOM_EINVAL, "RADIUS-Y is not finite");
    if (radius_y <= 0) radius_y = radius;
    if (!isfinite(start_deg)) return geom_fail(GEOM_EINVAL, "START-ANGLE is not finite");
    if (!v3_finite(center)) return geom_fail(GEOM_EINVAL, "CENTER is not finite");
    double nrm[3];
    v3_copy(nrm, normal);
    if (!v3_finite(nrm) || v3_normalize(nrm) == 0)
        return geom_fail(GEOM_EINVAL, "NORMAL must be a finite non-zero direction");
    double u[3], v[3];
    plate_basis(nrm, u, v);
    double *xyz = malloc(sizeof(double) * 3 * (size_t)n);
    if (!xyz) return geom_fail(GEOM_ENOMEM, "out of memory");
    for (int k = 0; k < n; k++) {
        double c, s, p[3];
        cos_sin_deg(start_deg + 360.0 * k / n, &c, &s);
        v3_axpy(p, center, radius * c, u);
        v3_axpy(P(xyz, k), p, radius_y * s, v);
    }
    int rc = plate_check_points("the points", xyz, n);
    if (rc) { free(xyz); return rc; }
    out->n = n;
    out->xyz = xyz;
    v3_copy(out->center, center);
    out->control = control ? 1 : 0;
    return GEOM_OK;
}

void plate_free(Plate *p)
{
    free(p->xyz);
    memset(p, 0, sizeof *p);
}

size_t plate_bytes(const Plate *p)
{
    return p->xyz && p->n > 0 ? 3 * (size_t)p->n * sizeof(double) : 0;
}

int plate_copy(const Plate *src, Plate *dst)
{
    *dst = *src;
    dst->xyz = malloc(sizeof(double) * 3 * (size_t)src->n);
    if (!dst->xyz) { memset(dst, 0, sizeof *dst); return geom_fail(GEOM_ENOMEM, "out of memory"); }
    memcpy(dst->xyz, src->xyz, sizeof(double) * 3 * (size_t)src->n);
    return GEOM_OK;
}

void plate_normal(const Plate *p, double nrm[3])
{
    /* a ring so large (or small) that the products overflow (underflow): the same
     * direction from a copy brought near unit size */
    int k = safe_exponent(max_abs_coord(p->xyz, p->n));
    double *q = k ? scaled_copy(p->xyz, p->n, k) : NULL;
    polygon_newell(q ? q : p->xyz, NULL, p->n, 1, nrm);
    free(q);
    v3_normalize(nrm);
}

/* ----- resampling ------------------------------------------------------------------------ */

void resample_plan_free(ResamplePlan *plan)
{
    free(plan->insert);
    free(plan->removed);
    free(plan->kept);
    memset(plan, 0, sizeof *plan);
}

/* Distance of b from the line through a and c. */
static double chord_offset(const double *a, const double *b, const double *c)
{
    double ac[3], ab[3], x[3];
    v3_sub(ac, c, a);
    v3_sub(ab, b, a);
    double l = v3_len(ac);
    if (l == 0) return v3_len(ab);
    v3_cross(x, ab, ac);
    return v3_len(x) / l;
}

int resample_plan(const double *xyz, int m, int n, ResamplePlan *plan)
{
    memset(plan, 0, sizeof *plan);
    plan->m = m;
    plan->n = n;
    if (n > m) {
        plan->insert = calloc((size_t)m, sizeof(int));
        double *len = malloc(sizeof(double) * (size_t)m);
        if (!plan->insert || !len) { free(len); resample_plan_free(plan); return geom_fail(GEOM_ENOMEM, "out of memory"); }
        for (int e = 0; e < m; e++) len[e] = v3_dist(P(xyz, e), P(xyz, (e + 1) % m));
        /* Quadratic in the count, which stays small (a connection face has tens of points). */
        for (int k = 0; k < n - m; k++) {
            int best = 0;
            double bl = -1;
            for (int e = 0; e < m; e++) {
                double piece = len[e] / (plan->insert[e] + 1);
                if (piece > bl * (1 + LENGTH_TIE)) bl = piece, best = e;
            }
            plan->insert[best]++;
        }
        free(len);
    } else if (n < m) {
        int r = m - n;
        plan->removed = malloc(sizeof(int) * (size_t)r);
        plan->kept = malloc(sizeof(int) * (size_t)r);
        int *live = malloc(sizeof(int) * (size_t)m);
        if (!plan->removed || !plan->kept || !live) { free(live); resample_plan_free(plan); return geom_fail(GEOM_ENOMEM, "out of memory"); }
        for (int i = 0; i < m; i++) live[i] = i;
        int cur = m;
        for (int k = 0; k < r; k++) {
            int best = 0;
            double bl = INFINITY;
            for (int i = 0; i < cur; i++) {
                double l = v3_dist(P(xyz, live[i]), P(xyz, live[(i + 1) % cur]));
                if (l < bl * (1 - LENGTH_TIE)) bl = l, best = i;
            }
            int i0 = best, i1 = (best + 1) % cur;
            double o0 = chord_offset(P(xyz, live[(i0 + cur - 1) % cur]), P(xyz, live[i0]), P(xyz, live[i1]));
            double o1 = chord_offset(P(xyz, live[i0]), P(xyz, live[i1]), P(xyz, live[(i1 + 1) % cur]));
            int drop = o0 < o1 - LENGTH_TIE * bl ? i0 : i1, keep = drop == i0 ? i1 : i0;
            plan->removed[k] = live[drop];
            plan->kept[k] = live[keep];
            memmove(live + drop, live + drop + 1, sizeof(int) * (size_t)(cur - drop - 1));
            cur--;
        }
        free(live);
    }
    return GEOM_OK;
}

int plate_resample(const Plate *p, int n, Plate *out)
{
    memset(out, 0, sizeof *out);
    if (n < 3) return geom_fail(GEOM_EINVAL, "N must be at least 3, got %d", n);
    if (n > PLATE_MAX_POINTS) return geom_fail(GEOM_EINVAL, "N = %d is too large", n);
    ResamplePlan plan;
    int rc = resample_plan(p->xyz, p->n, n, &plan);
    if (rc) return rc;
    double *xyz = malloc(sizeof(double) * 3 * (size_t)n);
    if (!xyz) { resample_plan_free(&plan); return geom_fail(GEOM_ENOMEM, "out of memory"); }
    int m = p->n, k = 0;
    if (n >= m) {
        for (int e = 0; e < m; e++) {
            const double *a = P(p->xyz, e), *b = P(p->xyz, (e + 1) % m);
            v3_copy(P(xyz, k++), a);
            int c = plan.insert ? plan.insert[e] : 0;
            for (int j = 1; j <= c; j++) {
                double t = (double)j / (c + 1), d[3];
                v3_sub(d, b, a);
                v3_axpy(P(xyz, k++), a, t, d);
            }
        }
    } else {
        char *gone = calloc((size_t)m, 1);
        if (!gone) { free(xyz); resample_plan_free(&plan); return geom_fail(GEOM_ENOMEM, "out of memory"); }
        for (int i = 0; i < m - n; i++) gone[plan.removed[i]] = 1;
        for (int i = 0; i < m; i++)
            if (!gone[i]) v3_copy(P(xyz, k++), P(p->xyz, i));
        free(gone);
    }
    resample_plan_free(&plan);
    rc = plate_check_points("the result", xyz, n);
    if (rc) { free(xyz); return rc; }
    out->n = n;
    out->xyz = xyz;
    v3_copy(out->center, p->center);
    out->control = p->control;
    return GEOM_OK;
}

/* ----- rigid transforms ------------------------------------------------------------------ */

int geom_rotation(const double axis[3], double degrees, double r[9])
{
    double a[3];
    v3_copy(a, axis);
    if (!v3_finite(a) || v3_normalize(a) == 0)
        return geom_fail(GEOM_EINVAL, "the axis must be a finite non-zero direction");
    if (!isfinite(degrees)) return geom_fail(GEOM_EINVAL, "the angle is not finite");
    double c, s;
    cos_sin_deg(degrees, &c, &s);
    double t = 1 - c, x = a[0], y = a[1], z = a[2];
    r[0] = c + x * x * t;     r[1] = x * y * t - z * s; r[2] = x * z * t + y * s;
    r[3] = y * x * t + z * s; r[4] = c + y * y * t;     r[5] = y * z * t - x * s;
    r[6] = z * x * t - y * s; r[7] = z * y * t + x * s; r[8] = c + z * z * t;
    return GEOM_OK;
}

void points_rotate(double *xyz, int n, const double r[9], const double center[3])
{
    for (int i = 0; i < n; i++) {
        double *p = P(xyz, i), d[3];
        v3_sub(d, p, center);
        p[0] = center[0] + r[0] * d[0] + r[1] * d[1] + r[2] * d[2];
        p[1] = center[1] + r[3] * d[0] + r[4] * d[1] + r[5] * d[2];
        p[2] = center[2] + r[6] * d[0] + r[7] * d[1] + r[8] * d[2];
    }
}

void points_translate(double *xyz, int n, const double d[3])
{
    for (int i = 0; i < n; i++) v3_add(P(xyz, i), P(xyz, i), d);
}

void points_scale(double *xyz, int n, double s, const double center[3])
{
    for (int i = 0; i < n; i++) {
        double d[3];
        v3_sub(d, P(xyz, i), center);
        v3_axpy(P(xyz, i), center, s, d);
    }
}

/* After a transform: huge factors or offsets can overflow to infinity. */
static int check_result(const double *xyz, int n)
{
    for (int i = 0; i < n; i++)
        if (!v3_finite(xyz + 3 * i)) return geom_fail(GEOM_EINVAL, "the result has a non-finite coordinate");
    return GEOM_OK;
}

/* A huge offset or a tiny factor can also round distinct points onto one another (a unit
 * plate moved by 1e308): the result must still be a plate. */
static int check_plate_result(const Plate *p)
{
    int rc = check_result(p->xyz, p->n);
    if (!rc) rc = check_result(p->center, 1);
    if (!rc) rc = plate_check_points(NULL, p->xyz, p->n);
    return rc;
}

/* Face edges whose two ends are the same point, in xyz. */
static int collapsed_edges(const Mesh *m, const double *xyz)
{
    int n = 0;
    for (int f = 0; f < m->nf; f++) {
        const int *fv = MESH_FACE(m, f);
        int d = MESH_DEGREE(m, f);
        for (int i = 0; i < d; i++) {
            const double *a = xyz + 3 * fv[i], *b = xyz + 3 * fv[(i + 1) % d];
            n += a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
        }
    }
    return n;
}

/* before: collapsed_edges of the posed points before the transform */
static int check_model_result(const Model *m, int before)
{
    int rc = check_result(m->mesh.xyz, m->mesh.nv);
    if (!rc && m->rest) rc = check_result(m->rest, m->mesh.nv);
    for (int j = 0; !rc && j < m->njoints; j++) rc = check_result(m->joints[j].pivot, 1);
    if (!rc && collapsed_edges(&m->mesh, m->mesh.xyz) > before)
        rc = geom_fail(GEOM_EINVAL, "the result has edges of zero length (the transform is too large or too small for the solid)");
    return rc;
}

int plate_translate(Plate *p, const double d[3])
{
    if (!v3_finite(d)) return geom_fail(GEOM_EINVAL, "the offset is not finite");
    points_translate(p->xyz, p->n, d);
    points_translate(p->center, 1, d);
    return check_plate_result(p);
}

static int check_scale(double s, const double center[3])
{
    if (!isfinite(s) || s == 0) return geom_fail(GEOM_EINVAL, "the factor must be finite and non-zero");
    if (!v3_finite(center)) return geom_fail(GEOM_EINVAL, "the center is not finite");
    return GEOM_OK;
}

int plate_scale(Plate *p, double s, const double center[3])
{
    int rc = check_scale(s, center);
    if (rc) return rc;
    points_scale(p->xyz, p->n, s, center);
    points_scale(p->center, 1, s, center);
    return check_plate_result(p);
}

int plate_rotate(Plate *p, const double axis[3], double degrees, const double center[3])
{
    double r[9];
    int rc = geom_rotation(axis, degrees, r);
    if (rc) return rc;
    if (!v3_finite(center)) return geom_fail(GEOM_EINVAL, "the center is not finite");
    points_rotate(p->xyz, p->n, r, center);
    points_rotate(p->center, 1, r, center);
    return check_plate_result(p);
}

int model_translate(Model *m, const double d[3])
{
    int before = collapsed_edges(&m->mesh, m->mesh.xyz);
    if (!v3_finite(d)) return geom_fail(GEOM_EINVAL, "the offset is not finite");
    points_translate(m->mesh.xyz, m->mesh.nv, d);
    if (m->rest) points_translate(m->rest, m->mesh.nv, d);
    for (int j = 0; j < m->njoints; j++) points_translate(m->joints[j].pivot, 1, d);
    return check_model_result(m, before);
}

int model_scale(Model *m, double s, const double center[3])
{
    int before = collapsed_edges(&m->mesh, m->mesh.xyz);
    int rc = check_scale(s, center);
    if (rc) return rc;
    points_scale(m->mesh.xyz, m->mesh.nv, s, center);
    if (m->rest) points_scale(m->rest, m->mesh.nv, s, center);
    for (int j = 0; j < m->njoints; j++) {
        points_scale(m->joints[j].pivot, 1, s, center);
        points_scale(m->joints[j].shift, 1, s, (const double[3]){0, 0, 0});
        m->joints[j].muscle_scale *= fabs(s);
    }
    if (s < 0) {
        /* A point reflection turns the solid inside out; reversing each loop turns it back. */
        for (int f = 0; f < m->mesh.nf; f++) {
            int *v = MESH_FACE(&m->mesh, f), d = MESH_DEGREE(&m->mesh, f);
            for (int i = 1, j = d - 1; i < j; i++, j--) { int t = v[i]; v[i] = v[j]; v[j] = t; }
        }
    }
    return check_model_result(m, before);
}

int model_rotate(Model *m, const double axis[3], double degrees, const double center[3])
{
    int before = collapsed_edges(&m->mesh, m->mesh.xyz);
    double r[9];
    int rc = geom_rotation(axis, degrees, r);
    if (rc) return rc;
    if (!v3_finite(center)) return geom_fail(GEOM_EINVAL, "the center is not finite");
    points_rotate(m->mesh.xyz, m->mesh.nv, r, center);
    if (m->rest) points_rotate(m->rest, m->mesh.nv, r, center);
    for (int j = 0; j < m->njoints; j++) {
        points_rotate(m->joints[j].pivot, 1, r, center);
        points_rotate(m->joints[j].shift, 1, r, (const double[3]){0, 0, 0});
    }
    return check_model_result(m, before);
}
