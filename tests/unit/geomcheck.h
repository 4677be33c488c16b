/* Test helpers for the geometry kernel: an independent check that a mesh is closed,
 * manifold and consistently oriented, and an independent volume by slicing. */
#ifndef DESSIN_GEOMCHECK_H
#define DESSIN_GEOMCHECK_H
#include "geom/mesh.h"
#include "geom/topology.h"
#include <math.h>
#include <stdlib.h>

/* 1 when every directed edge occurs once and its reverse once, and no face repeats a
 * vertex: closed, manifold at edges, consistently oriented. Quadratic, for small meshes. */
static inline int closed_oriented(const Mesh *m)
{
    int ne = m->fstart[m->nf];
    int *a = malloc(sizeof(int) * (size_t)ne), *b = malloc(sizeof(int) * (size_t)ne), k = 0, ok = 1;
    for (int f = 0; f < m->nf; f++) {
        int d = MESH_DEGREE(m, f);
        const int *v = MESH_FACE(m, f);
        if (d < 3) ok = 0;
        for (int i = 0; i < d; i++) {
            for (int j = i + 1; j < d; j++) if (v[i] == v[j]) ok = 0;
            if (v[i] < 0 || v[i] >= m->nv) ok = 0;
            a[k] = v[i], b[k] = v[(i + 1) % d], k++;
        }
    }
    for (int i = 0; i < ne && ok; i++) {
        int same = 0, rev = 0;
        for (int j = 0; j < ne; j++) {
            if (a[j] == a[i] && b[j] == b[i]) same++;
            if (a[j] == b[i] && b[j] == a[i]) rev++;
        }
        if (same != 1 || rev != 1) ok = 0;
    }
    free(a);
    free(b);
    return ok;
}

/* closed_oriented, and mesh_check (which also looks at vertex fans) agrees. */
static inline int solid_ok(const Mesh *m)
{
    MeshCheck r;
    return closed_oriented(m) && mesh_check(m, &r) == GEOM_OK && mesh_check_ok(&r);
}

static inline int edge_count(const Mesh *m)
{
    return m->fstart[m->nf] / 2;   /* closed: every edge twice */
}

/* Signed area at height z of the solid's section, faces fanned about their centroids. */
static inline double section_area(const Mesh *m, double z)
{
    double area = 0;
    for (int f = 0; f < m->nf; f++) {
        int d = MESH_DEGREE(m, f);
        const int *v = MESH_FACE(m, f);
        double c[3] = {0, 0, 0};
        for (int i = 0; i < d; i++) for (int k = 0; k < 3; k++) c[k] += m->xyz[3 * v[i] + k] / d;
        for (int i = 0; i < d; i++) {
            const double *t[3] = {c, m->xyz + 3 * v[i], m->xyz + 3 * v[(i + 1) % d]};
            double p[2][2];
            int np = 0;
            for (int e = 0; e < 3; e++) {
                const double *s = t[e], *u = t[(e + 1) % 3];
                if ((s[2] < z) != (u[2] < z)) {
                    double w = (z - s[2]) / (u[2] - s[2]);
                    if (np < 2) { p[np][0] = s[0] + w * (u[0] - s[0]); p[np][1] = s[1] + w * (u[1] - s[1]); }
                    np++;
                }
            }
            if (np != 2) continue;
            double e1[3], e2[3], n[3];
            for (int k = 0; k < 3; k++) e1[k] = t[1][k] - t[0][k], e2[k] = t[2][k] - t[0][k];
            n[0] = e1[1] * e2[2] - e1[2] * e2[1];
            n[1] = e1[2] * e2[0] - e1[0] * e2[2];
            /* the section's boundary runs along z x n */
            double dx = p[1][0] - p[0][0], dy = p[1][1] - p[0][1];
            double s = dx * -n[1] + dy * n[0] >= 0 ? 1 : -1;
            area += s * (p[0][0] * p[1][1] - p[1][0] * p[0][1]) / 2;
        }
    }
    return area;
}

static inline int dbl_cmp(const void *x, const void *y)
{
    double a = *(const double *)x, b = *(const double *)y;
    return (a > b) - (a < b);
}

/* Volume by integrating section areas over z: between consecutive heights of vertices and
 * face centroids the area is quadratic, so two-point Gauss is exact there. Independent of
 * the kernel's divergence-theorem formula. */
static inline double sliced_volume(const Mesh *m)
{
    double *zs = malloc(sizeof(double) * (size_t)(m->nv + m->nf));
    int n = 0;
    for (int v = 0; v < m->nv; v++) zs[n++] = m->xyz[3 * v + 2];
    for (int f = 0; f < m->nf; f++) {
        double z = 0;
        for (int i = 0; i < MESH_DEGREE(m, f); i++) z += m->xyz[3 * MESH_FACE(m, f)[i] + 2];
        zs[n++] = z / MESH_DEGREE(m, f);
    }
    qsort(zs, (size_t)n, sizeof *zs, dbl_cmp);
    double vol = 0, g = 0.5 / sqrt(3.0);
    for (int i = 0; i + 1 < n; i++) {
        double h = zs[i + 1] - zs[i];
        if (h < 1e-12) continue;
        double mid = (zs[i] + zs[i + 1]) / 2;
        vol += h / 2 * (section_area(m, mid - g * h) + section_area(m, mid + g * h));
    }
    free(zs);
    return vol;
}
#endif
