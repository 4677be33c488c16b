/* selfcross.c — exact orientation of four points (a floating-point filter backed by
 * expansion arithmetic), the crossing test of two triangles built on it, and the search for
 * the crossing triangle pairs of a mesh over a uniform grid of triangle bounding boxes. */
#include "geom/selfcross.h"
#include "geom/vec3.h"

#include <float.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

/* ----- expansion arithmetic -----------------------------------------------------------------
 * A number held exactly as a sum of doubles, nonoverlapping and in increasing magnitude, zeros
 * left out (the representation of Priest and Shewchuk). Its sign is that of its largest
 * component. Products come from fma, which rounds once, so a*b = p + fma(a, b, -p). */

static void two_sum(double a, double b, double *s, double *err)
{
    double x = a + b, bv = x - a, av = x - bv;
    *s = x;
    *err = (a - av) + (b - bv);
}

static void fast_two_sum(double a, double b, double *s, double *err)   /* |a| >= |b| */
{
    double x = a + b;
    *s = x;
    *err = b - (x - a);
}

/* h = e + b; h may be e (the write index never passes the read index). Returns h's length. */
static int grow_expansion(int n, const double *e, double b, double *h)
{
    double q = b;
    int k = 0;
    for (int i = 0; i < n; i++) {
        double s, err;
        two_sum(q, e[i], &s, &err);
        if (err != 0) h[k++] = err;
        q = s;
    }
    if (q != 0 || k == 0) h[k++] = q;
    return k;
}

/* h += f, in place; h has room for its length plus m. */
static int add_expansion(int n, double *h, int m, const double *f)
{
    for (int j = 0; j < m; j++) n = grow_expansion(n, h, f[j], h);
    return n;
}

/* h = e * b (h has room for 2n; h is not e). */
static int scale_expansion(int n, const double *e, double b, double *h)
{
    double q = e[0] * b, err = fma(e[0], b, -q);
    int k = 0;
    if (err != 0) h[k++] = err;
    for (int i = 1; i < n; i++) {
        double p1 = e[i] * b, p0 = fma(e[i], b, -p1), s, t;
        two_sum(q, p0, &s, &err);
        if (err != 0) h[k++] = err;
        fast_two_sum(p1, s, &q, &t);
        if (t != 0) h[k++] = t;
    }
    if (q != 0 || k == 0) h[k++] = q;
    return k;
}

/* h = e * f (h has room for 2nm, and is neither). */
static int mul_expansion(int n, const double *e, int m, const double *f, double *h)
{
    double part[64];
    int k = 0;
    for (int j = 0; j < m; j++) {
        int p = scale_expansion(n, e, f[j], part);
        if (j == 0) memcpy(h, part, sizeof(double) * (size_t)p), k = p;
        else k = add_expansion(k, h, p, part);
    }
    return k;
}

static int expansion_sign(int n, const double *e)
{
    double top = e[n - 1];
    return (top > 0) - (top < 0);
}

/* The exact difference b - a as an expansion of at most two components. */
static int difference(double b, double a, double *h)
{
    double s, err;
    two_sum(b, -a, &s, &err);
    int k = 0;
    if (err != 0) h[k++] = err;
    h[k++] = s;
    return k;
}

/* x * (y * z - w * t) for 2-component expansions, added to acc. */
static int add_term(int nacc, double *acc, const double *x, int nx, const double *y, int ny,
                    const double *z, int nz, const double *w, int nw, const double *t, int nt)
{
    double yz[8], wt[8], minor[16], r[64];
    int a = mul_expansion(ny, y, nz, z, yz);
    int b = mul_expansion(nw, w, nt, t, wt);
    for (int i = 0; i < b; i++) wt[i] = -wt[i];
    memcpy(minor, yz, sizeof(double) * (size_t)a);
    int c = add_expansion(a, minor, b, wt);
    int d = mul_expansion(c, minor, nx, x, r);
    return add_expansion(nacc, acc, d, r);
}

static int orient3d_slow(const double a[3], const double b[3], const double c[3], const double d[3])
{
    double u[3][2], v[3][2], w[3][2];
    int nu[3], nv[3], nw[3];
    for (int k = 0; k < 3; k++) {
        nu[k] = difference(b[k], a[k], u[k]);
        nv[k] = difference(c[k], a[k], v[k]);
        nw[k] = difference(d[k], a[k], w[k]);
    }
    double acc[256];
    acc[0] = 0;
    int n = 1;
    n = add_term(n, acc, u[0], nu[0], v[1], nv[1], w[2], nw[2], v[2], nv[2], w[1], nw[1]);
    n = add_term(n, acc, u[1], nu[1], v[2], nv[2], w[0], nw[0], v[0], nv[0], w[2], nw[2]);
    n = add_term(n, acc, u[2], nu[2], v[0], nv[0], w[1], nw[1], v[1], nv[1], w[0], nw[0]);
    return expansion_sign(n, acc);
}

int orient3d_exact(const double a[3], const double b[3], const double c[3], const double d[3])
{
    double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
    double m1 = vy * wz - vz * wy, m2 = vz * wx - vx * wz, m3 = vx * wy - vy * wx;
    double det = ux * m1 + uy * m2 + uz * m3;
    double perm = fabs(ux) * (fabs(vy * wz) + fabs(vz * wy)) + fabs(uy) * (fabs(vz * wx) + fabs(vx * wz))
                + fabs(uz) * (fabs(vx * wy) + fabs(vy * wx));
    /* the rounding of this evaluation, differences included, is below 7.000001 eps * perm */
    double bound = 8 * DBL_EPSILON / 2 * perm;
    if (det > bound) return 1;
    if (det < -bound) return -1;
    if (perm == 0) return 0;
    return orient3d_slow(a, b, c, d);
}

/* ----- two triangles --------------------------------------------------------------------------- */

/* The ends of the segment in which a triangle t with vertex signs s (relative to the other's
 * plane; one +, one - at least) meets that plane, each as a directed edge (from, to) of t
 * running from the + side to the - side whose line meets the plane there. */
static void segment_ends(const int s[3], int from[2], int to[2])
{
    int k = 0;
    for (int i = 0; i < 3; i++)          /* each edge from a + vertex to a - vertex */
        for (int j = 0; j < 3; j++)
            if (s[i] > 0 && s[j] < 0) from[k] = i, to[k] = j, k++;
    for (int i = 0; i < 3; i++)          /* a vertex on the plane, by any edge to a - vertex */
        if (s[i] == 0)
            for (int j = 0; j < 3; j++)
                if (s[j] < 0) { from[k] = i, to[k] = j, k++; break; }
}

static int straddles(const int s[3])
{
    return (s[0] > 0 || s[1] > 0 || s[2] > 0) && (s[0] < 0 || s[1] < 0 || s[2] < 0);
}

int triangles_cross(const double *p0, const double *p1, const double *p2,
                    const double *q0, const double *q1, const double *q2)
{
    const double *p[3] = {p0, p1, p2}, *q[3] = {q0, q1, q2};
    int sp[3], sq[3];
    for (int i = 0; i < 3; i++) sp[i] = orient3d_exact(q0, q1, q2, p[i]);
    if (!straddles(sp)) return 0;
    for (int i = 0; i < 3; i++) sq[i] = orient3d_exact(p0, p1, p2, q[i]);
    if (!straddles(sq)) return 0;
    int pf[2], pt[2], qf[2], qt[2];
    segment_ends(sp, pf, pt);
    segment_ends(sq, qf, qt);
    /* The sign of det(v - u, x - u, y - u) for P's end on edge u->v and Q's end on edge x->y
     * is the sign of the step from P's end to Q's along n_P x n_Q: both edges run from + to
     * -, so (e_P . n_Q)(e_Q . n_P) > 0 and det = step (e_P . n_Q)(e_Q . n_P). The segments
     * overlap in more than a point when some step is forward and some backward. */
    int ahead = 0, behind = 0;
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) {
            int o = orient3d_exact(p[pf[a]], p[pt[a]], q[qf[b]], q[qt[b]]);
            if (o > 0) ahead = 1;
            if (o < 0) behind = 1;
        }
    return ahead && behind;
}

/* ----- the mesh --------------------------------------------------------------------------------- */

typedef struct Tri {
    int v[3];            /* vertex ids: mesh vertices, nv + f for face f's centroid */
    int face;
    float lo[3], hi[3];  /* bounding box, rounded outward */
} Tri;

static int pair_cmp(const void *x, const void *y)
{
    const int *a = x, *b = y;
    if (a[0] != b[0]) return a[0] < b[0] ? -1 : 1;
    return (a[1] > b[1]) - (a[1] < b[1]);
}

/* Sorts the n face pairs of buf, drops repeats, keeps at most max; returns the count. */
static int compact_pairs(int *buf, int n, int max)
{
    qsort(buf, (size_t)n, 2 * sizeof(int), pair_cmp);
    int k = 0;
    for (int i = 0; i < n; i++) {
        if (k && buf[2 * k - 2] == buf[2 * i] && buf[2 * k - 1] == buf[2 * i + 1]) continue;
        if (k == max) break;
        buf[2 * k] = buf[2 * i], buf[2 * k + 1] = buf[2 * i + 1], k++;
    }
    return k;
}

static int cell_of(double x, double lo, double h, int n)
{
    double t = (x - lo) / h;
    int c = t < 0 ? 0 : t >= n ? n - 1 : (int)t;
    return c;
}

/* The part of face f: the part most of its vertices belong to (ties: the lower id). */
static int face_part(const Mesh *m, int f, int nparts)
{
    const int *fv = MESH_FACE(m, f);
    int d = MESH_DEGREE(m, f), best = 0, bestn = 0;
    for (int i = 0; i < d; i++) {
        int p = m->vpart[fv[i]], n = 0;
        if (p < 0 || p >= nparts) continue;
        for (int k = 0; k < d; k++) n += m->vpart[fv[k]] == p;
        if (n > bestn || (n == bestn && p < best)) best = p, bestn = n;
    }
    return best;
}

static int crossings(const Mesh *m, long long *count, int *pairs, int max_pairs, int *npairs,
                     long long *part_counts, int nparts)
{
    *count = 0;
    if (npairs) *npairs = 0;
    int ntri = m->fstart[m->nf];
    for (int v = 0; v < m->nv; v++)
        if (!v3_finite(m->xyz + 3 * v)) return geom_fail(GEOM_EINVAL, "vertex %d is not finite", v);
    if (ntri == 0) return GEOM_OK;

    double *cen = malloc(sizeof(double) * 3 * (size_t)m->nf);
    Tri *tri = malloc(sizeof(Tri) * (size_t)ntri);
    long long *cellstart = NULL;
    int *cellitem = NULL, *buf = NULL;
    int rc = GEOM_OK, nbuf = 0, kept = 0, bufcap = max_pairs > 1024 ? 4 * max_pairs : 4096;
    int *fpart = NULL;
    if (!cen || !tri) { rc = geom_fail(GEOM_ENOMEM, "out of memory"); goto done; }
    if (part_counts) {
        memset(part_counts, 0, sizeof(long long) * (size_t)nparts * (size_t)nparts);
        if (!(fpart = malloc(sizeof(int) * ((size_t)m->nf + 1)))) { rc = geom_fail(GEOM_ENOMEM, "out of memory"); goto done; }
        for (int f = 0; f < m->nf; f++) fpart[f] = m->vpart ? face_part(m, f, nparts) : 0;
    }
    if (pairs && max_pairs > 0 && !(buf = malloc(sizeof(int) * 2 * (size_t)bufcap))) {
        rc = geom_fail(GEOM_ENOMEM, "out of memory");
        goto done;
    }

    double glo[3] = {INFINITY, INFINITY, INFINITY}, ghi[3] = {-INFINITY, -INFINITY, -INFINITY}, ext = 0;
    for (int f = 0; f < m->nf; f++) {
        const int *fv = MESH_FACE(m, f);
        int d = MESH_DEGREE(m, f);
        double *c = cen + 3 * f;
        c[0] = c[1] = c[2] = 0;
        for (int i = 0; i < d; i++) v3_add(c, c, m->xyz + 3 * fv[i]);
        v3_scale(c, c, 1.0 / d);
        for (int i = 0; i < d; i++) {
            Tri *t = &tri[m->fstart[f] + i];
            t->v[0] = m->nv + f, t->v[1] = fv[i], t->v[2] = fv[(i + 1) % d];
            t->face = f;
            const double *x[3] = {c, m->xyz + 3 * fv[i], m->xyz + 3 * fv[(i + 1) % d]};
            for (int k = 0; k < 3; k++) {
                double lo = fmin(x[0][k], fmin(x[1][k], x[2][k])), hi = fmax(x[0][k], fmax(x[1][k], x[2][k]));
                t->lo[k] = (float)lo, t->hi[k] = (float)hi;
                if (t->lo[k] > lo) t->lo[k] = nextafterf(t->lo[k], -INFINITY);
                if (t->hi[k] < hi) t->hi[k] = nextafterf(t->hi[k], INFINITY);
                if (lo < glo[k]) glo[k] = lo;
                if (hi > ghi[k]) ghi[k] = hi;
                ext += hi - lo;
            }
        }
    }

    /* cells about twice a triangle's mean extent, at most about 4 per triangle */
    double h = 2 * ext / (3.0 * ntri), size[3];
    int dim[3];
    for (;;) {
        if (!(h > 0)) h = 1;
        double cells = 1;
        for (int k = 0; k < 3; k++) {
            size[k] = ghi[k] - glo[k];
            double n = floor(size[k] / h) + 1;
            dim[k] = n > 1e6 ? 1000000 : (int)n;
            cells *= dim[k];
        }
        if (cells <= 4.0 * ntri + 64) break;
        h *= 1.5;
    }
    long long ncell = (long long)dim[0] * dim[1] * dim[2];
    cellstart = calloc((size_t)ncell + 1, sizeof(long long));
    if (!cellstart) { rc = geom_fail(GEOM_ENOMEM, "out of memory"); goto done; }
    long long nitems = 0;
    for (int pass = 0; pass < 2; pass++) {
        for (int i = 0; i < ntri; i++) {
            int c0[3], c1[3];
            for (int k = 0; k < 3; k++) c0[k] = cell_of(tri[i].lo[k], glo[k], h, dim[k]), c1[k] = cell_of(tri[i].hi[k], glo[k], h, dim[k]);
            for (int z = c0[2]; z <= c1[2]; z++)
                for (int y = c0[1]; y <= c1[1]; y++)
                    for (int x = c0[0]; x <= c1[0]; x++) {
                        long long c = ((long long)z * dim[1] + y) * dim[0] + x;
                        if (pass == 0) cellstart[c + 1]++;
                        else cellitem[cellstart[c]++] = i;
                    }
        }
        if (pass == 0) {
            for (long long c = 0; c < ncell; c++) cellstart[c + 1] += cellstart[c];
            nitems = cellstart[ncell];
            if (nitems > INT_MAX || !(cellitem = malloc(sizeof(int) * (size_t)(nitems ? nitems : 1)))) {
                rc = geom_fail(GEOM_ENOMEM, "out of memory");
                goto done;
            }
        } else {
            for (long long c = ncell; c > 0; c--) cellstart[c] = cellstart[c - 1];
            cellstart[0] = 0;
        }
    }

    long long found = 0;
    for (int z = 0; z < dim[2]; z++)
        for (int y = 0; y < dim[1]; y++)
            for (int x = 0; x < dim[0]; x++) {
                long long c = ((long long)z * dim[1] + y) * dim[0] + x;
                int here[3] = {x, y, z};
                for (long long a = cellstart[c]; a < cellstart[c + 1]; a++) {
                    const Tri *s = &tri[cellitem[a]];
                    for (long long b = a + 1; b < cellstart[c + 1]; b++) {
                        const Tri *t = &tri[cellitem[b]];
                        int apart = 0, first = 1;
                        for (int k = 0; k < 3 && !apart; k++) {
                            if (s->lo[k] > t->hi[k] || t->lo[k] > s->hi[k]) apart = 1;
                            /* the pair is tested in the cell of its boxes' common low corner */
                            else if (cell_of(fmax(s->lo[k], t->lo[k]), glo[k], h, dim[k]) != here[k]) first = 0;
                        }
                        if (apart || !first) continue;
                        int shared = 0;
                        for (int i = 0; i < 3; i++)
                            for (int j = 0; j < 3; j++) shared |= s->v[i] == t->v[j];
                        if (shared) continue;
                        const double *ps[3], *pt[3];
                        for (int i = 0; i < 3; i++) {
                            ps[i] = s->v[i] >= m->nv ? cen + 3 * (s->v[i] - m->nv) : m->xyz + 3 * s->v[i];
                            pt[i] = t->v[i] >= m->nv ? cen + 3 * (t->v[i] - m->nv) : m->xyz + 3 * t->v[i];
                        }
                        if (!triangles_cross(ps[0], ps[1], ps[2], pt[0], pt[1], pt[2])) continue;
                        found++;
                        if (fpart) {
                            int pa = fpart[s->face], pb = fpart[t->face];
                            part_counts[(size_t)(pa < pb ? pa : pb) * nparts + (pa < pb ? pb : pa)]++;
                        }
                        if (!buf) continue;
                        if (nbuf == bufcap) nbuf = kept = compact_pairs(buf, nbuf, max_pairs);
                        int fa = s->face < t->face ? s->face : t->face, fb = s->face ^ t->face ^ fa;
                        buf[2 * nbuf] = fa, buf[2 * nbuf + 1] = fb, nbuf++;
                    }
                }
            }
    *count = found;
    if (buf) {
        kept = compact_pairs(buf, nbuf, max_pairs);
        memcpy(pairs, buf, sizeof(int) * 2 * (size_t)kept);
        *npairs = kept;
    }

done:
    free(cen);
    free(tri);
    free(cellstart);
    free(cellitem);
    free(buf);
    free(fpart);
    return rc;
}

int mesh_self_crossings(const Mesh *m, long long *count, int *pairs, int max_pairs, int *npairs)
{
    return crossings(m, count, pairs, max_pairs, npairs, NULL, 0);
}

int mesh_self_crossing_parts(const Mesh *m, int nparts, long long *counts, long long *count)
{
    if (nparts < 1) return geom_fail(GEOM_EINVAL, "no parts");
    return crossings(m, count, NULL, 0, NULL, counts, nparts);
}
