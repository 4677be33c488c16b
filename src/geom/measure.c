/* measure.c — volume, area, centroid, bounds and Euler characteristic of meshes; faces near
 * a point and the nearest vertex; the closed region between two rings of a solid, whose
 * volume posing holds; a solid's subdivided surface and its sections as a tape measures. */
#include "geom/measure.h"
#include "geom/model.h"
#include "geom/subdiv.h"
#include "geom/topology.h"
#include "geom/vec3.h"

#include <float.h>
#include <stdlib.h>
#include <string.h>

#define XYZ(m, v) ((m)->xyz + 3 * (v))

void face_centroid(const Mesh *m, int f, double c[3])
{
    const int *fv = MESH_FACE(m, f);
    int d = MESH_DEGREE(m, f);
    c[0] = c[1] = c[2] = 0;
    for (int i = 0; i < d; i++) v3_add(c, c, XYZ(m, fv[i]));
    v3_scale(c, c, 1.0 / d);
}

void polygon_newell(const double *xyz, const int *corner, int n, double scale, double nrm[3])
{
    nrm[0] = nrm[1] = nrm[2] = 0;
    for (int i = 0; i < n; i++) {
        const double *p = xyz + 3 * (corner ? corner[i] : i);
        const double *q = xyz + 3 * (corner ? corner[(i + 1) % n] : (i + 1) % n);
        double a[3] = {p[0] * scale, p[1] * scale, p[2] * scale};
        double b[3] = {q[0] * scale, q[1] * scale, q[2] * scale};
        nrm[0] += (a[1] - b[1]) * (a[2] + b[2]);
        nrm[1] += (a[2] - b[2]) * (a[0] + b[0]);
        nrm[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
}

double mesh_volume(const Mesh *m)
{
    double vol = 0;
    for (int f = 0; f < m->nf; f++) {
        const int *fv = MESH_FACE(m, f);
        int d = MESH_DEGREE(m, f);
        double c[3], s = 0;
        face_centroid(m, f, c);
        for (int i = 0; i < d; i++) s += v3_det(c, XYZ(m, fv[i]), XYZ(m, fv[(i + 1) % d]));
        vol += s;
    }
    return vol / 6;
}

double mesh_area(const Mesh *m)
{
    double area = 0;
    for (int f = 0; f < m->nf; f++) {
        const int *fv = MESH_FACE(m, f);
        int d = MESH_DEGREE(m, f);
        double c[3];
        face_centroid(m, f, c);
        for (int i = 0; i < d; i++) {
            double a[3], b[3], x[3];
            v3_sub(a, XYZ(m, fv[i]), c);
            v3_sub(b, XYZ(m, fv[(i + 1) % d]), c);
            v3_cross(x, a, b);
            area += v3_len(x);
        }
    }
    return area / 2;
}

void mesh_vertex_mean(const Mesh *m, double c[3])
{
    c[0] = c[1] = c[2] = 0;
    if (m->nv == 0) return;
    for (int v = 0; v < m->nv; v++) v3_add(c, c, XYZ(m, v));
    v3_scale(c, c, 1.0 / m->nv);
}

void mesh_bounds(const Mesh *m, double lo[3], double hi[3])
{
    lo[0] = lo[1] = lo[2] = hi[0] = hi[1] = hi[2] = 0;
    for (int v = 0; v < m->nv; v++)
        for (int k = 0; k < 3; k++) {
            double x = XYZ(m, v)[k];
            if (v == 0 || x < lo[k]) lo[k] = x;
            if (v == 0 || x > hi[k]) hi[k] = x;
        }
}

void mesh_centroid(const Mesh *m, double c[3])
{
    double o[3], lo[3], hi[3], acc[3] = {0, 0, 0}, vol = 0;
    mesh_vertex_mean(m, o);
    mesh_bounds(m, lo, hi);
    for (int f = 0; f < m->nf; f++) {
        const int *fv = MESH_FACE(m, f);
        int d = MESH_DEGREE(m, f);
        double fc[3];
        face_centroid(m, f, fc);
        v3_sub(fc, fc, o);
        for (int i = 0; i < d; i++) {
            double a[3], b[3];
            v3_sub(a, XYZ(m, fv[i]), o);
            v3_sub(b, XYZ(m, fv[(i + 1) % d]), o);
            double t = v3_det(fc, a, b);       /* 6 x the tetrahedron (o, fc, a, b) */
            vol += t;
            for (int k = 0; k < 3; k++) acc[k] += t * (fc[k] + a[k] + b[k]);
        }
    }
    double box = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
    if (!(fabs(vol) / 6 > 1e-12 * box) || vol == 0) { v3_copy(c, o); return; }
    for (int k = 0; k < 3; k++) c[k] = o[k] + acc[k] / (4 * vol);
}

int mesh_euler(const Mesh *m, int *euler)
{
    MeshCheck r;
    int rc = mesh_check(m, &r);
    if (rc) return rc;
    *euler = (int)r.euler;
    return GEOM_OK;
}

/* ----- proximity --------------------------------------------------------------------------- */

/* Squared distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5). */
static double point_triangle_dist2(const double p[3], const double a[3], const double b[3], const double c[3])
{
    double ab[3], ac[3], ap[3], bp[3], cp[3], q[3];
    v3_sub(ab, b, a); v3_sub(ac, c, a); v3_sub(ap, p, a);
    double d1 = v3_dot(ab, ap), d2 = v3_dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return v3_dist2(p, a);
    v3_sub(bp, p, b);
    double d3 = v3_dot(ab, bp), d4 = v3_dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return v3_dist2(p, b);
    double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) { v3_axpy(q, a, d1 / (d1 - d3), ab); return v3_dist2(p, q); }
    v3_sub(cp, p, c);
    double d5 = v3_dot(ab, cp), d6 = v3_dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return v3_dist2(p, c);
    double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) { v3_axpy(q, a, d2 / (d2 - d6), ac); return v3_dist2(p, q); }
    double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        double bc[3];
        v3_sub(bc, c, b);
        v3_axpy(q, b, (d4 - d3) / ((d4 - d3) + (d5 - d6)), bc);
        return v3_dist2(p, q);
    }
    double den = va + vb + vc;
    if (den == 0) {   /* a degenerate triangle: the nearest of its edges' ends suffices */
        double d = v3_dist2(p, a);
        if (v3_dist2(p, b) < d) d = v3_dist2(p, b);
        if (v3_dist2(p, c) < d) d = v3_dist2(p, c);
        return d;
    }
    double v = vb / den, w = vc / den;
    v3_axpy(q, a, v, ab);
    v3_axpy(q, q, w, ac);
    return v3_dist2(p, q);
}

/* The power of two 2^k that brings coordinates of magnitude up to M near 1, or k = 0 when
 * their squares can neither overflow nor underflow: distances of points 1e300 apart are
 * then found as they are for points 1 apart (ldexp scales exactly). */
static int safe_exponent(double M)
{
    if (M > 1e-100 && M < 1e100) return 0;
    return M > 0 && isfinite(M) ? -ilogb(M) : 0;
}

static double max_abs(const double *a, double M)
{
    for (int k = 0; k < 3; k++) if (fabs(a[k]) > M) M = fabs(a[k]);
    return M;
}

double face_distance(const Mesh *m, int f, const double p[3])
{
    const int *fv = MESH_FACE(m, f);
    int d = MESH_DEGREE(m, f);
    double c[3], best = INFINITY;
    face_centroid(m, f, c);
    double M = max_abs(p, max_abs(c, 0));
    for (int i = 0; i < d; i++) M = max_abs(XYZ(m, fv[i]), M);
    int e = safe_exponent(M);
    double sp[3], sc[3], sa[3], sb[3];
    for (int k = 0; k < 3; k++) sp[k] = ldexp(p[k], e), sc[k] = ldexp(c[k], e);
    for (int i = 0; i < d; i++) {
        const double *a = XYZ(m, fv[i]), *b = XYZ(m, fv[(i + 1) % d]);
        for (int k = 0; k < 3; k++) sa[k] = ldexp(a[k], e), sb[k] = ldexp(b[k], e);
        double t = point_triangle_dist2(sp, sc, sa, sb);
        if (t < best) best = t;
    }
    return ldexp(sqrt(best), -e);
}

int mesh_faces_near(const Mesh *m, const double p[3], double r, int **faces, int *count)
{
    *faces = NULL;
    *count = 0;
    if (!v3_finite(p)) return geom_fail(GEOM_EINVAL, "POINT is not finite");
    if (!isfinite(r) || r < 0) return geom_fail(GEOM_EINVAL, "RADIUS must be finite and >= 0");
    int n = 0, *out = NULL;
    for (int f = 0; f < m->nf; f++) {
        if (face_distance(m, f, p) > r) continue;
        if (!out) {
            out = malloc(sizeof(int) * (size_t)m->nf);
            if (!out) return geom_fail(GEOM_ENOMEM, "out of memory");
        }
        out[n++] = f;
    }
    *faces = out;
    *count = n;
    return GEOM_OK;
}

int mesh_nearest_vertex(const Mesh *m, const double p[3])
{
    int best = -1;
    double bd = INFINITY;
    double M = max_abs(p, 0);
    for (int v = 0; v < m->nv; v++) M = max_abs(XYZ(m, v), M);
    int e = safe_exponent(M);
    double sp[3] = {ldexp(p[0], e), ldexp(p[1], e), ldexp(p[2], e)};
    for (int v = 0; v < m->nv; v++) {
        const double *q = XYZ(m, v);
        double sq[3] = {ldexp(q[0], e), ldexp(q[1], e), ldexp(q[2], e)};
        double d = v3_dist2(sq, sp);
        if (d < bd) bd = d, best = v;
    }
    return best;
}

/* ----- the region between two rings ------------------------------------------------------- */

static int find_root(int *parent, int x)
{
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

int model_region(const Model *model, int ring_a, int ring_b, Mesh *region, int **vmap)
{
    const Mesh *m = &model->mesh;
    memset(region, 0, sizeof *region);
    if (vmap) *vmap = NULL;
    if (ring_a < 0 || ring_a >= model->nrings || ring_b < 0 || ring_b >= model->nrings)
        return geom_fail(GEOM_EINVAL, "ring index out of range (%d, %d of %d)", ring_a, ring_b, model->nrings);
    if (ring_a == ring_b) return geom_fail(GEOM_EINVAL, "the two rings are the same ring %d", ring_a);
    const Ring *ring[2] = {&model->rings[ring_a], &model->rings[ring_b]};
    int ringno[2] = {ring_a, ring_b};

    int ne = 0, rc = GEOM_OK;
    DirEdge *e = dir_edges_build(m, &ne);
    int *parent = malloc(sizeof(int) * (size_t)(m->nf ? m->nf : 1));
    char *cut = calloc((size_t)(ne ? ne : 1), 1);           /* per directed-edge record */
    char *onring = calloc((size_t)(m->nv ? m->nv : 1), 1);
    int *newv = malloc(sizeof(int) * (size_t)(m->nv ? m->nv : 1));
    char *inreg = NULL, *open_face = calloc((size_t)(m->nf ? m->nf : 1), 1);
    if (!e || !parent || !cut || !onring || !newv || !open_face) { rc = geom_fail(GEOM_ENOMEM, "out of memory"); goto done; }

    for (int r = 0; r < 2; r++) {
        if (ring[r]->n < 3) { rc = geom_fail(GEOM_EINVAL, "ring %d has %d vertices", ringno[r], ring[r]->n); goto done; }
        for (int i = 0; i < ring[r]->n; i++) {
            int v = ring[r]->v[i];
            if (v < 0 || v >= m->nv) { rc = geom_fail(GEOM_EINVAL, "ring %d has a bad vertex %d", ringno[r], v); goto done; }
            if (onring[v]) { rc = geom_fail(GEOM_EINVAL, "vertex %d is on both rings (or twice on one)", v); goto done; }
            onring[v] = (char)(r + 1);
        }
        for (int i = 0; i < ring[r]->n; i++) {
            int u = ring[r]->v[i], w = ring[r]->v[(i + 1) % ring[r]->n], hit = 0;
            for (int dir = 0; dir < 2; dir++) {
                int a = dir ? w : u, b = dir ? u : w;
                for (int k = dir_edge_find(e, ne, a, b); k >= 0 && k < ne && e[k].a == a && e[k].b == b; k++) cut[k] = 1, hit = 1;
            }
            if (!hit) { rc = geom_fail(GEOM_EINVAL, "ring %d is not a loop of edges (%d-%d is no edge)", ringno[r], u, w); goto done; }
        }
    }

    /* Faces connected across uncut edges form the pieces of the cut surface. */
    for (int f = 0; f < m->nf; f++) parent[f] = f;
    for (int k = 0; k < ne; k++) {
        if (cut[k]) continue;
        int t = dir_edge_find(e, ne, e[k].b, e[k].a);
        if (t < 0) {
            /* an open edge matters only if it ends up inside the region */
            open_face[e[k].f] = 1;
            continue;
        }
        int x = find_root(parent, e[k].f), y = find_root(parent, e[t].f);
        if (x != y) parent[x] = y;
    }
    /* The piece that borders both rings. */
    char *touch = calloc((size_t)(m->nf ? m->nf : 1), 1);   /* per root: bit 1 ring a, 2 ring b */
    if (!touch) { rc = geom_fail(GEOM_ENOMEM, "out of memory"); goto done; }
    for (int k = 0; k < ne; k++)
        if (cut[k]) touch[find_root(parent, e[k].f)] |= (char)onring[e[k].a];
    int piece = -1, pieces = 0;
    for (int f = 0; f < m->nf; f++)
        if (parent[f] == f && touch[f] == 3) piece = f, pieces++;
    free(touch);
    if (pieces != 1) {
        rc = geom_fail(GEOM_EINVAL, pieces ? "rings %d and %d do not bound one region"
                                           : "no region lies between rings %d and %d", ring_a, ring_b);
        goto done;
    }

    inreg = calloc((size_t)(m->nf ? m->nf : 1), 1);
    if (!inreg) { rc = geom_fail(GEOM_ENOMEM, "out of memory"); goto done; }
    int nf = 0, nfv = 0;
    for (int f = 0; f < m->nf; f++)
        if (find_root(parent, f) == piece) {
            if (open_face[f]) { rc = geom_fail(GEOM_EINVAL, "the region between rings %d and %d is not closed (face %d has an edge with no face across)", ring_a, ring_b, f); goto done; }
            inreg[f] = 1, nf++, nfv += MESH_DEGREE(m, f);
        }

    /* Each loop edge must be used by the region on exactly one side, all the same way round;
     * the cap runs against that way. */
    int capdir[2];
    for (int r = 0; r < 2; r++) {
        int n = ring[r]->n, fwd = 0, back = 0;
        for (int i = 0; i < n; i++) {
            int u = ring[r]->v[i], w = ring[r]->v[(i + 1) % n];
            int kf = dir_edge_find(e, ne, u, w), kb = dir_edge_find(e, ne, w, u);
            int uf = kf >= 0 && inreg[e[kf].f], ub = kb >= 0 && inreg[e[kb].f];
            if (uf == ub) { rc = geom_fail(GEOM_EINVAL, "rings %d and %d do not bound one region", ring_a, ring_b); goto done; }
            if (uf) fwd++; else back++;
        }
        if (fwd && back) { rc = geom_fail(GEOM_EINVAL, "the region's faces are not consistently oriented at ring %d", ringno[r]); goto done; }
        capdir[r] = fwd ? -1 : 1;
        nf++;
        nfv += n;
    }

    for (int v = 0; v < m->nv; v++) newv[v] = -1;
    for (int f = 0; f < m->nf; f++)
        if (inreg[f])
            for (int i = 0; i < MESH_DEGREE(m, f); i++) newv[MESH_FACE(m, f)[i]] = 0;
    int nv = 0;
    for (int v = 0; v < m->nv; v++)
        if (newv[v] == 0) newv[v] = nv++;

    region->xyz = malloc(sizeof(double) * 3 * (size_t)nv);
    region->fstart = malloc(sizeof(int) * (size_t)(nf + 1));
    region->fv = malloc(sizeof(int) * (size_t)nfv);
    if (m->vpart) region->vpart = malloc(sizeof(int) * (size_t)nv);
    int *map = vmap ? malloc(sizeof(int) * (size_t)nv) : NULL;
    if (!region->xyz || !region->fstart || !region->fv || (m->vpart && !region->vpart) || (vmap && !map)) {
        free(map);
        mesh_free(region);
        rc = geom_fail(GEOM_ENOMEM, "out of memory");
        goto done;
    }
    region->nv = nv;
    region->nf = nf;
    for (int v = 0; v < m->nv; v++) {
        int k = newv[v];
        if (k < 0) continue;
        v3_copy(region->xyz + 3 * k, XYZ(m, v));
        if (region->vpart) region->vpart[k] = m->vpart[v];
        if (map) map[k] = v;
    }
    int f2 = 0, at = 0;
    for (int f = 0; f < m->nf; f++) {
        if (!inreg[f]) continue;
        region->fstart[f2++] = at;
        for (int i = 0; i < MESH_DEGREE(m, f); i++) region->fv[at++] = newv[MESH_FACE(m, f)[i]];
    }
    for (int r = 0; r < 2; r++) {
        int n = ring[r]->n;
        region->fstart[f2++] = at;
        for (int i = 0; i < n; i++)
            region->fv[at++] = newv[ring[r]->v[capdir[r] > 0 ? i : n - 1 - i]];
    }
    region->fstart[f2] = at;
    if (vmap) *vmap = map;

done:
    free(e);
    free(parent);
    free(cut);
    free(onring);
    free(newv);
    free(inreg);
    free(open_face);
    return rc;
}

int model_region_volume(const Model *m, int ring_a, int ring_b, double *volume)
{
    Mesh region;
    int rc = model_region(m, ring_a, ring_b, &region, NULL);
    if (rc) return rc;
    *volume = mesh_volume(&region);
    mesh_free(&region);
    return GEOM_OK;
}

/* ----- the surface and its sections ----------------------------------------------------------- */

int model_surface(const Model *m, int level, long long max_faces, Mesh *out)
{
    return model_subdivide(m, level, SUBDIV_DOO_SABIN, max_faces, out);
}

typedef struct Point2 { double u, v; } Point2;

static int point2_cmp(const void *x, const void *y)
{
    const Point2 *a = x, *b = y;
    if (a->u != b->u) return a->u < b->u ? -1 : 1;
    return (a->v > b->v) - (a->v < b->v);
}

static double cross2(Point2 o, Point2 a, Point2 b)
{
    return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u);
}

/* Andrew's monotone chain over the sorted points p (n >= 1, repeats allowed); the hull's
 * corners go to h (room for n + 1), counter-clockwise, collinear points left out. */
static int convex_hull(const Point2 *p, int n, Point2 *h)
{
    int k = 0;
    for (int i = 0; i < n; i++) {
        while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) k--;
        h[k++] = p[i];
    }
    for (int i = n - 2, low = k + 1; i >= 0; i--) {
        while (k >= low && cross2(h[k - 2], h[k - 1], p[i]) <= 0) k--;
        h[k++] = p[i];
    }
    if (k > 1) k--;              /* the last point is the first again */
    if (k == 2 && h[0].u == h[1].u && h[0].v == h[1].v) k = 1;
    return k;
}

int mesh_section(const Mesh *m, int axis, double at, const unsigned char *use_part, int nparts,
                 Section *out)
{
    static const int plane[3][2] = {{1, 2}, {0, 2}, {0, 1}};
    memset(out, 0, sizeof *out);
    if (axis < 0 || axis > 2 || !isfinite(at)) return geom_fail(GEOM_EINVAL, "bad plane");
    int iu = plane[axis][0], iv = plane[axis][1], cap = 0, n = 0;
    Point2 *pts = NULL;
    for (int f = 0; f < m->nf; f++) {
        const int *fv = MESH_FACE(m, f);
        int d = MESH_DEGREE(m, f), skip = 0;
        if (use_part)
            for (int i = 0; i < d && !skip; i++) {
                int p = m->vpart ? m->vpart[fv[i]] : 0;
                skip = p < 0 || p >= nparts || !use_part[p];
            }
        if (skip) continue;
        double c[3];
        face_centroid(m, f, c);
        /* the fan's edges: the loop's, then the spokes from the centroid */
        for (int e = 0; e < 2 * d; e++) {
            const double *a = e < d ? XYZ(m, fv[e]) : c;
            const double *b = e < d ? XYZ(m, fv[(e + 1) % d]) : XYZ(m, fv[e - d]);
            double da = a[axis] - at, db = b[axis] - at;
            Point2 q[2];
            int nq = 0;
            if (da == 0 && e >= d) q[nq++] = (Point2){a[iu], a[iv]};   /* the centroid, once per spoke */
            if (db == 0) q[nq++] = (Point2){b[iu], b[iv]};
            if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
                double t = da / (da - db);
                q[nq++] = (Point2){a[iu] + t * (b[iu] - a[iu]), a[iv] + t * (b[iv] - a[iv])};
            }
            for (int i = 0; i < nq; i++) {
                if (n == cap) {
                    cap = cap ? 2 * cap : 256;
                    Point2 *grown = realloc(pts, sizeof(Point2) * (size_t)cap);
                    if (!grown) { free(pts); return geom_fail(GEOM_ENOMEM, "out of memory"); }
                    pts = grown;
                }
                pts[n++] = q[i];
            }
        }
    }
    out->npoints = n;
    if (n == 0) return GEOM_OK;
    Point2 *hull = malloc(sizeof(Point2) * (size_t)(n + 1));
    if (!hull) { free(pts); return geom_fail(GEOM_ENOMEM, "out of memory"); }
    qsort(pts, (size_t)n, sizeof *pts, point2_cmp);
    out->lo[0] = out->hi[0] = pts[0].u;
    out->lo[1] = out->hi[1] = pts[0].v;
    for (int i = 0; i < n; i++) {
        if (pts[i].u < out->lo[0]) out->lo[0] = pts[i].u;
        if (pts[i].u > out->hi[0]) out->hi[0] = pts[i].u;
        if (pts[i].v < out->lo[1]) out->lo[1] = pts[i].v;
        if (pts[i].v > out->hi[1]) out->hi[1] = pts[i].v;
    }
    int k = convex_hull(pts, n, hull);
    double girth = 0;
    for (int i = 0; k > 1 && i < k; i++)
        girth += hypot(hull[(i + 1) % k].u - hull[i].u, hull[(i + 1) % k].v - hull[i].v);
    out->nhull = k;
    out->girth = girth;
    free(hull);
    free(pts);
    return GEOM_OK;
}
