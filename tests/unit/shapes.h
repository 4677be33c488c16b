/* shapes.h — closed, outward-oriented test meshes built by hand (prisms, antiprisms,
 * pyramids, bipyramids, cubes (unit and centred), a torus, a capped trunk) and a reference volume, for the
 * kernel's unit tests and benchmarks. */
#ifndef DESSIN_TEST_SHAPES_H
#define DESSIN_TEST_SHAPES_H

#include "geom/mesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SHAPE_PI 3.14159265358979323846

typedef struct Builder { Mesh m; int vcap, fcap, ccap; } Builder;

static inline int sb_vertex(Builder *b, double x, double y, double z)
{
    if (b->m.nv == b->vcap) {
        b->vcap = b->vcap ? 2 * b->vcap : 16;
        b->m.xyz = realloc(b->m.xyz, 3 * (size_t)b->vcap * sizeof(double));
    }
    double *p = b->m.xyz + 3 * (size_t)b->m.nv;
    p[0] = x; p[1] = y; p[2] = z;
    return b->m.nv++;
}

static inline void sb_face(Builder *b, int n, const int *v)
{
    if (b->m.nf + 2 > b->fcap) {
        b->fcap = b->fcap ? 2 * b->fcap : 16;
        b->m.fstart = realloc(b->m.fstart, (size_t)b->fcap * sizeof(int));
    }
    int used = b->m.nf ? b->m.fstart[b->m.nf] : 0;
    while (used + n > b->ccap) {
        b->ccap = b->ccap ? 2 * b->ccap : 64;
        b->m.fv = realloc(b->m.fv, (size_t)b->ccap * sizeof(int));
    }
    b->m.fstart[0] = 0;
    memcpy(b->m.fv + used, v, (size_t)n * sizeof(int));
    b->m.fstart[++b->m.nf] = used + n;
}

static inline void sb_quad(Builder *b, int a, int c, int d, int e) { int v[4] = {a, c, d, e}; sb_face(b, 4, v); }
static inline void sb_tri(Builder *b, int a, int c, int d) { int v[3] = {a, c, d}; sb_face(b, 3, v); }

static inline Mesh sb_done(Builder *b)
{
    if (!b->m.fstart) { b->m.fstart = malloc(sizeof(int)); b->m.fstart[0] = 0; }
    return b->m;
}

/* a ring of n points at height z, radii rx, ry, starting at angle phase (in steps of 2pi/n) */
static inline int sb_ring(Builder *b, int n, double rx, double ry, double z, double phase)
{
    int first = b->m.nv;
    for (int i = 0; i < n; i++) {
        double t = 2 * SHAPE_PI * (i + phase) / n;
        sb_vertex(b, rx * cos(t), ry * sin(t), z);
    }
    return first;
}

/* the loop of ring r reversed (a bottom cap seen from below) */
static inline void sb_cap(Builder *b, int r, int n, int reversed)
{
    int *v = malloc((size_t)n * sizeof(int));
    for (int i = 0; i < n; i++) v[i] = reversed ? r + n - 1 - i : r + i;
    sb_face(b, n, v);
    free(v);
}

static inline Mesh shape_prism(int n)
{
    Builder b = {0};
    int lo = sb_ring(&b, n, 1, 1, 0, 0), hi = sb_ring(&b, n, 1, 1, 1, 0);
    sb_cap(&b, lo, n, 1);
    sb_cap(&b, hi, n, 0);
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        sb_quad(&b, lo + i, lo + j, hi + j, hi + i);
    }
    return sb_done(&b);
}

static inline Mesh shape_antiprism(int n)
{
    Builder b = {0};
    int lo = sb_ring(&b, n, 1, 1, 0, 0), hi = sb_ring(&b, n, 1, 1, 1, 0.5);
    sb_cap(&b, lo, n, 1);
    sb_cap(&b, hi, n, 0);
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        sb_tri(&b, lo + i, lo + j, hi + i);
        sb_tri(&b, hi + i, lo + j, hi + j);
    }
    return sb_done(&b);
}

static inline Mesh shape_pyramid(int n)
{
    Builder b = {0};
    int lo = sb_ring(&b, n, 1, 1, 0, 0), apex = sb_vertex(&b, 0, 0, 1);
    sb_cap(&b, lo, n, 1);
    for (int i = 0; i < n; i++) sb_tri(&b, lo + i, lo + (i + 1) % n, apex);
    return sb_done(&b);
}

static inline Mesh shape_bipyramid(int n)
{
    Builder b = {0};
    int r = sb_ring(&b, n, 1, 1, 0, 0), top = sb_vertex(&b, 0, 0, 1), bot = sb_vertex(&b, 0, 0, -1);
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        sb_tri(&b, r + i, r + j, top);
        sb_tri(&b, r + j, r + i, bot);
    }
    return sb_done(&b);
}

/* the unit cube [0,1]^3; split_top cuts its top face into two triangles */
static inline Mesh shape_cube(int split_top)
{
    Builder b = {0};
    for (int i = 0; i < 8; i++) sb_vertex(&b, i & 1, (i >> 1) & 1, (i >> 2) & 1);
    sb_quad(&b, 0, 2, 3, 1);    /* z = 0 */
    if (split_top) { sb_tri(&b, 4, 5, 7); sb_tri(&b, 4, 7, 6); }
    else sb_quad(&b, 4, 5, 7, 6);
    sb_quad(&b, 0, 1, 5, 4);    /* y = 0 */
    sb_quad(&b, 2, 6, 7, 3);    /* y = 1 */
    sb_quad(&b, 0, 4, 6, 2);    /* x = 0 */
    sb_quad(&b, 1, 3, 7, 5);    /* x = 1 */
    return sb_done(&b);
}

/* the cube [-s,s]^3: vertex i has x = bit 0, y = bit 1, z = bit 2 of i (0 gives -s, 1 gives
 * +s), every vertex in part 0 */
static inline Mesh shape_centred_cube(double s)
{
    static const int faces[24] = {0, 4, 6, 2, 1, 3, 7, 5, 0, 1, 5, 4, 2, 6, 7, 3, 0, 2, 3, 1, 4, 5, 7, 6};
    Builder b = {0};
    for (int i = 0; i < 8; i++) sb_vertex(&b, i & 1 ? s : -s, i & 2 ? s : -s, i & 4 ? s : -s);
    for (int f = 0; f < 6; f++) sb_face(&b, 4, faces + 4 * f);
    b.m.vpart = calloc(8, sizeof(int));
    return sb_done(&b);
}

/* a torus of nu x nv quads (major radius R, minor r) */
static inline Mesh shape_torus(int nu, int nv, double R, double r)
{
    Builder b = {0};
    for (int i = 0; i < nu; i++)
        for (int j = 0; j < nv; j++) {
            double u = 2 * SHAPE_PI * i / nu, v = 2 * SHAPE_PI * j / nv;
            sb_vertex(&b, (R + r * cos(v)) * cos(u), (R + r * cos(v)) * sin(u), r * sin(v));
        }
    for (int i = 0; i < nu; i++)
        for (int j = 0; j < nv; j++) {
            int i1 = (i + 1) % nu, j1 = (j + 1) % nv;
            sb_quad(&b, i * nv + j, i1 * nv + j, i1 * nv + j1, i * nv + j1);
        }
    return sb_done(&b);
}

/* a trunk: `rings` elliptic cross sections of n points along z, radii swelling and narrowing
 * like a torso, capped at both ends by n-gons */
static inline Mesh shape_trunk(int rings, int n)
{
    Builder b = {0};
    for (int k = 0; k < rings; k++) {
        double t = (double)k / (rings - 1);
        double s = 0.6 + 0.4 * sin(SHAPE_PI * t) + 0.1 * sin(3 * SHAPE_PI * t);
        sb_ring(&b, n, 16 * s, 10 * s, 60 * t, 0.25 * (k & 1));
    }
    sb_cap(&b, 0, n, 1);
    sb_cap(&b, (rings - 1) * n, n, 0);
    for (int k = 0; k + 1 < rings; k++)
        for (int i = 0; i < n; i++) {
            int a = k * n, c = (k + 1) * n, j = (i + 1) % n;
            sb_quad(&b, a + i, a + j, c + j, c + i);
        }
    return sb_done(&b);
}

/* signed volume as the kernel defines it (measure.h): per face, fan from the face centroid */
static inline double shape_volume(const Mesh *m)
{
    double vol = 0;
    for (int f = 0; f < m->nf; f++) {
        const int *fv = MESH_FACE(m, f);
        int n = MESH_DEGREE(m, f);
        double c[3] = {0, 0, 0};
        for (int i = 0; i < n; i++)
            for (int k = 0; k < 3; k++) c[k] += m->xyz[3 * fv[i] + k] / n;
        for (int i = 0; i < n; i++) {
            const double *a = m->xyz + 3 * fv[i], *d = m->xyz + 3 * fv[(i + 1) % n];
            vol += (c[0] * (a[1] * d[2] - a[2] * d[1]) - c[1] * (a[0] * d[2] - a[2] * d[0]) +
                    c[2] * (a[0] * d[1] - a[1] * d[0])) / 6;
        }
    }
    return vol;
}

#endif
