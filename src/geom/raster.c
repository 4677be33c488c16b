/* raster.c — the picture of a mesh: faces fan-triangulated and rasterized into a z-buffer
 * with exact integer edge functions (a top-left fill rule, so neighbouring triangles
 * neither overlap nor leave cracks), shading deferred to one pass per visible sample, then
 * lines, then a box filter down to pixels. The image is made in bands of rows, so memory
 * stays bounded at any size, and each band goes straight to the file. */
#include "geom/raster.h"
#include "geom/measure.h"
#include "geom/imagefile.h"
#include "geom/recycle.h"
#include "geom/vec3.h"
#include "base/interrupt.h"

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define SUB 256                     /* fixed point: 8 bits below a sample */
#define GUARD 2097152.0             /* samples outside the picture drawn without clipping */
#define BAND_SAMPLES (1L << 22)     /* samples held at once by default (21 bytes each) */
#define TILE_SAMPLES (1L << 17)     /* a picture's band at most: its buffers stay in cache */
#define ROUND_PIXELS (1L << 22)     /* pixels of finished rows held before they go out */
#define BACK_BIT (1 << 30)

typedef int (*RowSink)(void *ctx, const unsigned char *rgb);

static long band_limit = BAND_SAMPLES;

long render_set_band_limit(long samples)
{
    long old = band_limit;
    band_limit = samples > 0 ? samples : BAND_SAMPLES;
    return old;
}

/* A vertex as drawn: fixed-point sample position, depth key (larger = nearer, affine on the
 * screen) and perspective weight (scale/depth; 1 for orthographic), side by side so that a
 * triangle's corners take one cache line each. */
typedef struct VertexPos { int32_t X, Y; float K, Q; } VertexPos;

typedef struct Scene {
    const Mesh *m;
    const RenderOptions *o;
    Camera cam;
    int S, SW, SH;                  /* samples per pixel axis; the sample grid */
    double sf, scx, scy;            /* focal and centre on the sample grid */
    int depth_only;
    /* per vertex */
    VertexPos *pv;                  /* where each vertex is drawn */
    unsigned char *simple;          /* in front of the near plane and inside the guard band */
    unsigned char *unfan;           /* per face: may need more than a fan of triangles */
    int *ear, *etri;                /* per face -1 (fan), or its first triangle in etri (3
                                       vertices each); NULL when every face is a fan */
    float *N, *FN, *C;              /* vertex normals, face normals, vertex colours (linear) */
    double *acc, *fnd;              /* room for the sums of the vertex normals; face normals */
    /* the band */
    int band, nbands;               /* sample rows per band; bands in the picture */
    size_t *bstart;                 /* band b's faces: blist[bstart[b] .. bstart[b + 1]) */
    int *bins;                      /* per face its first and last band (while binning) */
    int *blist;
    int by0, by1;
    float *zb, *b1, *b2;
    int32_t *fid, *tri;
    unsigned char *line;
    /* shading */
    float L1[3], L2[3], H1[3];
    float bg[3], linec[5][3], linea[5];
    double bias;
} Scene;

static const double palette[8][3] = {
    {0.85, 0.68, 0.56}, {0.55, 0.70, 0.85}, {0.62, 0.80, 0.55}, {0.90, 0.80, 0.45},
    {0.80, 0.55, 0.70}, {0.50, 0.78, 0.76}, {0.88, 0.58, 0.45}, {0.70, 0.65, 0.88}};

static double srgb_to_linear(double c)
{
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

static double linear_to_srgb(double c)
{
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1 / 2.4) - 0.055;
}

static int64_t floor_div(int64_t a, int64_t b)
{
    int64_t q = a / b;
    return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

double render_depth_bias(const Camera *c)
{
    return 0.006 * c->scale;
}

/* ----- vertex data ---------------------------------------------------------------------- */

static void project_view(const Scene *s, const double v[3], double *sx, double *sy, float *k,
                         float *q)
{
    if (s->cam.ortho) {
        *sx = s->scx + s->sf * v[0];
        *sy = s->scy - s->sf * v[1];
        *k = (float)(-v[2] / s->cam.scale);
        *q = 1;
    } else {
        *sx = s->scx + s->sf * v[0] / v[2];
        *sy = s->scy - s->sf * v[1] / v[2];
        *k = *q = (float)(s->cam.scale / v[2]);
    }
}

static int32_t fixed(double x) { return (int32_t)floor(x * SUB + 0.5); }

static int inside_guard(const Scene *s, double sx, double sy)
{
    return sx >= -GUARD && sx <= s->SW + GUARD && sy >= -GUARD && sy <= s->SH + GUARD;
}

static void project_range(Scene *s, int lo, int hi)
{
    const Mesh *m = s->m;
    for (int v = lo; v < hi; v++) {
        double cv[3], sx, sy;
        camera_to_view(&s->cam, m->xyz + 3 * v, cv);
        s->simple[v] = 0;
        VertexPos *pv = s->pv + v;
        pv->X = pv->Y = 0;
        pv->K = pv->Q = 0;
        if (!s->cam.ortho && cv[2] < s->cam.near) continue;
        project_view(s, cv, &sx, &sy, &pv->K, &pv->Q);
        if (!inside_guard(s, sx, sy)) continue;
        pv->X = fixed(sx);
        pv->Y = fixed(sy);
        s->simple[v] = 1;
    }
}

/* Runs FN over [0, N) in render_threads pieces at once when N is large; each element's
 * result does not depend on the pieces. */
typedef void (*RangeFn)(Scene *s, int lo, int hi);
typedef struct RangeJob { Scene *s; RangeFn fn; int lo, hi; } RangeJob;

static void *range_main(void *arg)
{
    RangeJob *j = arg;
    j->fn(j->s, j->lo, j->hi);
    return NULL;
}

static int render_threads = 2;

static void parallel_range(Scene *s, RangeFn fn, int n)
{
    int k = n >= 65536 ? render_threads : 1;
    RangeJob job[RENDER_MAX_THREADS];
    pthread_t th[RENDER_MAX_THREADS];
    int started[RENDER_MAX_THREADS] = {0};
    for (int t = 0; t < k; t++)
        job[t] = (RangeJob){s, fn, (int)((long long)n * t / k), (int)((long long)n * (t + 1) / k)};
    for (int t = 1; t < k; t++) started[t] = pthread_create(&th[t], NULL, range_main, &job[t]) == 0;
    fn(s, job[0].lo, job[0].hi);
    for (int t = 1; t < k; t++) {
        if (started[t]) pthread_join(th[t], NULL);
        else fn(s, job[t].lo, job[t].hi);
    }
}

static void project_vertices(Scene *s)
{
    parallel_range(s, project_range, s->m->nv);
}

/* Vertex normals: the sum of the area-weighted (Newell) normals of every face around the
 * vertex, whatever part the faces belong to. A glued seam is one smooth surface, and its
 * vertices are shared by faces of both parts, so averaging across the seam is what keeps it
 * smooth; parts differ in colour only. The face normals are computed in pieces at once; the
 * sums are made in face order, one thread, so they are the same whatever the pieces. */
static void face_normal_range(Scene *s, int lo, int hi)
{
    const Mesh *m = s->m;
    /* in units of the framed size, so that products neither overflow nor underflow */
    const double sc = 1 / s->cam.scale;
    for (int f = lo; f < hi; f++) {
        const int *fv = MESH_FACE(m, f);
        int n = MESH_DEGREE(m, f);
        double *nrm = s->fnd + 3 * f;
        polygon_newell(m->xyz, fv, n, sc, nrm);
        double l = v3_len(nrm);
        float *fn = s->FN + 3 * f;
        if (l > 0) { fn[0] = (float)(nrm[0] / l); fn[1] = (float)(nrm[1] / l); fn[2] = (float)(nrm[2] / l); }
        else { fn[0] = (float)s->cam.back[0]; fn[1] = (float)s->cam.back[1]; fn[2] = (float)s->cam.back[2]; }
    }
}

static void vertex_normal_range(Scene *s, int lo, int hi)
{
    for (int v = lo; v < hi; v++) {
        const double *p = s->acc + 3 * v;
        double l = v3_len(p);
        float *n = s->N + 3 * v;
        if (l > 0) { n[0] = (float)(p[0] / l); n[1] = (float)(p[1] / l); n[2] = (float)(p[2] / l); }
        else { n[0] = (float)s->cam.back[0]; n[1] = (float)s->cam.back[1]; n[2] = (float)s->cam.back[2]; }
    }
}

static void compute_normals(Scene *s)
{
    const Mesh *m = s->m;
    double *acc = s->acc;
    memset(acc, 0, sizeof *acc * 3 * (size_t)m->nv);
    parallel_range(s, face_normal_range, m->nf);
    for (int f = 0; f < m->nf; f++) {
        const int *fv = MESH_FACE(m, f);
        int n = MESH_DEGREE(m, f);
        const double *nrm = s->fnd + 3 * f;
        double nx = nrm[0], ny = nrm[1], nz = nrm[2];
        for (int i = 0; i < n; i++) {
            double *p = acc + 3 * fv[i];
            p[0] += nx; p[1] += ny; p[2] += nz;
        }
    }
    parallel_range(s, vertex_normal_range, m->nv);
}

static void part_color(const RenderOptions *o, int p, double c[3])
{
    const double *src = o->color;
    if (o->part_colors && p < o->npart_colors) src = o->part_colors + 3 * p;
    else if (!o->part_colors && o->palette) src = palette[p % 8];
    for (int k = 0; k < 3; k++) c[k] = srgb_to_linear(src[k]);
}

/* Vertex colours from parts. A joint ring's vertices belong to no part; they take the mean
 * colour of their part neighbours, so the colour changes smoothly across a joint. */
static int compute_colors(Scene *s)
{
    const Mesh *m = s->m;
    const RenderOptions *o = s->o;
    double base[3], cache[64][3];
    int cached[64] = {0}, joints = 0;
    part_color(o, 0, base);
    for (int v = 0; v < m->nv; v++) {
        int p = m->vpart ? m->vpart[v] : 0;
        double c[3];
        if (p < 0) { joints = 1; c[0] = base[0]; c[1] = base[1]; c[2] = base[2]; }
        else if (p < 64) {
            if (!cached[p]) { part_color(o, p, cache[p]); cached[p] = 1; }
            memcpy(c, cache[p], sizeof c);
        } else part_color(o, p, c);
        for (int k = 0; k < 3; k++) s->C[3 * v + k] = (float)c[k];
    }
    if (!joints) return 0;
    double *acc = calloc((size_t)m->nv * 4, sizeof *acc);
    if (!acc) return GEOM_ENOMEM;
    for (int f = 0; f < m->nf; f++) {
        const int *fv = MESH_FACE(m, f);
        int n = MESH_DEGREE(m, f);
        for (int i = 0; i < n; i++) {
            if (m->vpart[fv[i]] >= 0) continue;
            for (int j = 0; j < n; j++) {
                if (m->vpart[fv[j]] < 0) continue;
                double *a = acc + 4 * fv[i];
                for (int k = 0; k < 3; k++) a[k] += s->C[3 * fv[j] + k];
                a[3] += 1;
            }
        }
    }
    for (int v = 0; v < m->nv; v++)
        if (m->vpart[v] < 0 && acc[4 * v + 3] > 0)
            for (int k = 0; k < 3; k++) s->C[3 * v + k] = (float)(acc[4 * v + k] / acc[4 * v + 3]);
    free(acc);
    return 0;
}

static void normalize3(float *v)
{
    float l = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l > 0) { v[0] /= l; v[1] /= l; v[2] /= l; }
}

/* Lights move with the camera, so every view is lit alike: a key light from the upper left
 * in front, a weaker fill from the right, the viewer far away for the highlight. */
static void setup_lights(Scene *s)
{
    const Camera *c = &s->cam;
    for (int k = 0; k < 3; k++) {
        s->L1[k] = (float)(-0.50 * c->right[k] + 0.60 * c->up[k] + 0.65 * c->back[k]);
        s->L2[k] = (float)(0.65 * c->right[k] - 0.10 * c->up[k] + 0.75 * c->back[k]);
    }
    normalize3(s->L1);
    normalize3(s->L2);
    for (int k = 0; k < 3; k++) s->H1[k] = s->L1[k] + (float)c->back[k];
    normalize3(s->H1);
    const RenderOptions *o = s->o;
    for (int k = 0; k < 3; k++) {
        s->bg[k] = (float)srgb_to_linear(o->background[k]);
        /* codes: 1 wire hidden, 2 overlay hidden, 3 wire visible, 4 overlay visible */
        s->linec[1][k] = s->linec[3][k] = (float)srgb_to_linear(o->line_color[k]);
        s->linec[2][k] = s->linec[4][k] = (float)srgb_to_linear(o->overlay_color[k]);
        s->linec[0][k] = 0;
    }
    s->linea[0] = 0;
    s->linea[1] = s->linea[2] = 0.28f;
    s->linea[3] = s->linea[4] = 1.0f;
}

/* ----- which triangles a face is made of ------------------------------------------------ */

/* Fan triangle K of face F, or its K-th ear-clipped triangle when a fan would not cover it. */
static inline void face_tri(const Scene *s, int f, int k, int vi[3])
{
    if (s->ear && s->ear[f] >= 0) {
        const int *t = s->etri + 3 * (s->ear[f] + k);
        vi[0] = t[0]; vi[1] = t[1]; vi[2] = t[2];
        return;
    }
    const int *fv = MESH_FACE(s->m, f);
    vi[0] = fv[0]; vi[1] = fv[k + 1]; vi[2] = fv[k + 2];
}

typedef struct { int n, cap; int *t; } TriList;

static int tri_push(TriList *l, int a, int b, int c)
{
    if (l->n + 3 > l->cap) {
        int cap = l->cap ? 2 * l->cap : 768;
        int *p = realloc(l->t, sizeof *p * (size_t)cap);
        if (!p) return GEOM_ENOMEM;
        l->t = p; l->cap = cap;
    }
    l->t[l->n++] = a; l->t[l->n++] = b; l->t[l->n++] = c;
    return 0;
}

/* Ear clipping in the face's Newell plane. A fan from the first corner covers a convex face
 * exactly but not a concave one (a merged connection face can be), where it would leave
 * holes and spill over its neighbours. Faces too degenerate to clip fall back to the fan. */
static int ear_clip(const Mesh *m, const int *fv, int n, double sc, TriList *out)
{
    double nrm[3];
    polygon_newell(m->xyz, fv, n, sc, nrm);
    double nx = nrm[0], ny = nrm[1], nz = nrm[2];
    int d = fabs(nx) >= fabs(ny) && fabs(nx) >= fabs(nz) ? 0 : fabs(ny) >= fabs(nz) ? 1 : 2;
    int ua = (d + 1) % 3, va = (d + 2) % 3;
    double sg = (d == 0 ? nx : d == 1 ? ny : nz) >= 0 ? 1 : -1;
    double u[256], v[256];
    int idx[256], cnt = n;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int i = 0; i < n; i++) {
        const double *p = m->xyz + 3 * fv[i];
        u[i] = p[ua] * sc;
        v[i] = p[va] * sc * sg;      /* mirrored when the face looks down the axis */
        idx[i] = i;
        lo = fmin(lo, fmin(u[i], v[i]));
        hi = fmax(hi, fmax(u[i], v[i]));
    }
    double eps = 1e-12 * (hi - lo) * (hi - lo);
    int convex = 1;
    for (int i = 0; i < n && convex; i++) {
        int p = (i + n - 1) % n, q = (i + 1) % n;
        double cr = (u[i] - u[p]) * (v[q] - v[i]) - (v[i] - v[p]) * (u[q] - u[i]);
        if (cr < -eps) convex = 0;
    }
    if (convex) return 1;        /* the fan is right */
    while (cnt > 3) {
        int found = 0;
        for (int i = 0; i < cnt && !found; i++) {
            int a = idx[(i + cnt - 1) % cnt], b = idx[i], c = idx[(i + 1) % cnt];
            double cr = (u[b] - u[a]) * (v[c] - v[b]) - (v[b] - v[a]) * (u[c] - u[b]);
            if (cr <= eps) continue;
            int blocked = 0;
            for (int j = 0; j < cnt && !blocked; j++) {
                int q = idx[j];
                if (q == a || q == b || q == c) continue;
                double w0 = (u[b] - u[a]) * (v[q] - v[a]) - (v[b] - v[a]) * (u[q] - u[a]);
                double w1 = (u[c] - u[b]) * (v[q] - v[b]) - (v[c] - v[b]) * (u[q] - u[b]);
                double w2 = (u[a] - u[c]) * (v[q] - v[c]) - (v[a] - v[c]) * (u[q] - u[c]);
                if (w0 >= -eps && w1 >= -eps && w2 >= -eps) blocked = 1;
            }
            if (blocked) continue;
            if (tri_push(out, fv[a], fv[b], fv[c])) return GEOM_ENOMEM;
            for (int j = i; j + 1 < cnt; j++) idx[j] = idx[j + 1];
            cnt--;
            found = 1;
        }
        if (!found) break;
    }
    for (int i = 1; i + 1 < cnt; i++)       /* the last ear, or the rest as a fan */
        if (tri_push(out, fv[idx[0]], fv[idx[i]], fv[idx[i + 1]])) return GEOM_ENOMEM;
    return 0;
}

/* Decides each face's triangles: a fan unless the face is concave. A quad needs only the
 * right diagonal: the one whose two triangles face the same way. */
/* a quad whose fan triangles face opposite ways: its other diagonal is the right one */
static int quad_folds(const Mesh *m, const int *fv, double sc)
{
    const double *a = m->xyz + 3 * fv[0], *b = m->xyz + 3 * fv[1];
    const double *c = m->xyz + 3 * fv[2], *d = m->xyz + 3 * fv[3];
    double ab[3], ac[3], ad[3], n1[3], n2[3];
    for (int k = 0; k < 3; k++) {
        ab[k] = (b[k] - a[k]) * sc;
        ac[k] = (c[k] - a[k]) * sc;
        ad[k] = (d[k] - a[k]) * sc;
    }
    v3_cross(n1, ab, ac);
    v3_cross(n2, ac, ad);
    return v3_dot(n1, n2) < 0;
}

/* which faces may need more than a fan: folded quads and faces over 4 corners (looked at
 * in pieces at once; the triangles are then made in face order by one thread) */
static void fan_check_range(Scene *s, int lo, int hi)
{
    const Mesh *m = s->m;
    const double sc = 1 / s->cam.scale;
    for (int f = lo; f < hi; f++) {
        int n = MESH_DEGREE(m, f);
        s->unfan[f] = n > 4 || (n == 4 && quad_folds(m, MESH_FACE(m, f), sc));
    }
}

static int triangulate_faces(Scene *s)
{
    const Mesh *m = s->m;
    const double sc = 1 / s->cam.scale;
    TriList l = {0, 0, NULL};
    parallel_range(s, fan_check_range, m->nf);
    for (int f = 0; f < m->nf; f++) {
        if (!s->unfan[f]) continue;
        const int *fv = MESH_FACE(m, f);
        int n = MESH_DEGREE(m, f), start = l.n / 3, e = 0, fan = 1;
        if (n == 4) {
            if (quad_folds(m, fv, sc)) {
                fan = 0;
                e = tri_push(&l, fv[1], fv[2], fv[3]);
                if (!e) e = tri_push(&l, fv[1], fv[3], fv[0]);
            }
        } else if (n > 4 && n <= 256) {
            int r = ear_clip(m, fv, n, sc, &l);
            if (r == GEOM_ENOMEM) e = r;
            fan = r == 1;
        }
        if (e) { free(l.t); return e; }
        if (fan) continue;
        if (!s->ear) {
            s->ear = malloc(sizeof *s->ear * (size_t)m->nf);
            if (!s->ear) { free(l.t); return GEOM_ENOMEM; }
            for (int g = 0; g < m->nf; g++) s->ear[g] = -1;
        }
        s->ear[f] = start;
    }
    s->etri = l.t;
    return 0;
}

/* ----- triangles ------------------------------------------------------------------------ */

/* Rasterizes one triangle of face FACE (fan triangle K) into the band. B, when given, maps
 * the triangle's corners to barycentric coordinates of the unclipped fan triangle. */
static void raster_tri(Scene *s, const int32_t *X, const int32_t *Y, const float *K,
                       const float *Q, int32_t face, int32_t k, const float (*B)[3])
{
    int64_t x0 = X[0], y0 = Y[0], x1 = X[1], y1 = Y[1], x2 = X[2], y2 = Y[2];
    int64_t area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
    if (area == 0) return;
    int64_t minx = x0 < x1 ? x0 : x1, maxx = x0 > x1 ? x0 : x1;
    int64_t miny = y0 < y1 ? y0 : y1, maxy = y0 > y1 ? y0 : y1;
    if (x2 < minx) minx = x2;
    if (x2 > maxx) maxx = x2;
    if (y2 < miny) miny = y2;
    if (y2 > maxy) maxy = y2;
    int64_t i0 = floor_div(minx - SUB / 2 + SUB - 1, SUB), i1 = floor_div(maxx - SUB / 2, SUB);
    int64_t j0 = floor_div(miny - SUB / 2 + SUB - 1, SUB), j1 = floor_div(maxy - SUB / 2, SUB);
    if (i0 < 0) i0 = 0;
    if (i1 > s->SW - 1) i1 = s->SW - 1;
    if (j0 < s->by0) j0 = s->by0;
    if (j1 > s->by1 - 1) j1 = s->by1 - 1;
    if (i0 > i1 || j0 > j1) return;

    /* w_i = A_i x + B_i y + C_i, the edge opposite corner i, equal to area at corner i */
    const int64_t xs[3] = {x0, x1, x2}, ys[3] = {y0, y1, y2};
    int64_t A[3], Bq[3], C[3];
    for (int e = 0; e < 3; e++) {
        int a = (e + 1) % 3, b = (e + 2) % 3;
        A[e] = ys[a] - ys[b];
        Bq[e] = xs[b] - xs[a];
        C[e] = ys[b] * xs[a] - xs[b] * ys[a];
    }
    /* a triangle seen from outside (counter-clockwise) has negative area on this y-down grid */
    int back = area > 0;
    if (area < 0) {
        area = -area;
        for (int e = 0; e < 3; e++) { A[e] = -A[e]; Bq[e] = -Bq[e]; C[e] = -C[e]; }
    }
    /* top-left rule: a sample on an edge belongs to the one triangle whose edge normal
     * points this way, so a shared edge is drawn exactly once */
    for (int e = 0; e < 3; e++)
        if (!(A[e] > 0 || (A[e] == 0 && Bq[e] > 0))) C[e] -= 1;

    const float inv = 1.0f / (float)area;
    const float k0 = K[0], dk1 = K[1] - K[0], dk2 = K[2] - K[0];
    const int32_t tk = k | (back ? BACK_BIT : 0);
    const int64_t px0 = i0 * SUB + SUB / 2;
    const int64_t s0 = A[0] * SUB, s1 = A[1] * SUB, s2 = A[2] * SUB;   /* one sample right */
    for (int64_t j = j0; j <= j1; j++) {
        int64_t py = j * SUB + SUB / 2;
        int64_t w0 = A[0] * px0 + Bq[0] * py + C[0];
        int64_t w1 = A[1] * px0 + Bq[1] * py + C[1];
        int64_t w2 = A[2] * px0 + Bq[2] * py + C[2];
        size_t row = (size_t)(j - s->by0) * (size_t)s->SW;
        for (int64_t i = i0; i <= i1; i++, w0 += s0, w1 += s1, w2 += s2) {
            if ((w0 | w1 | w2) < 0) continue;
            float l1 = (float)w1 * inv, l2 = (float)w2 * inv;
            float key = k0 + l1 * dk1 + l2 * dk2;
            size_t idx = row + (size_t)i;
            if (!(key > s->zb[idx])) continue;
            s->zb[idx] = key;
            if (s->depth_only) continue;
            float l0 = 1 - l1 - l2;
            float q0 = Q[0] * l0, q1 = Q[1] * l1, q2 = Q[2] * l2, qs = q0 + q1 + q2;
            float m0 = q0 / qs, m1 = q1 / qs, m2 = q2 / qs;
            if (B) {
                float n1 = m0 * B[0][1] + m1 * B[1][1] + m2 * B[2][1];
                float n2 = m0 * B[0][2] + m1 * B[1][2] + m2 * B[2][2];
                m1 = n1; m2 = n2;
            }
            s->fid[idx] = face;
            s->tri[idx] = tk;
            s->b1[idx] = m1;
            s->b2[idx] = m2;
        }
    }
}

/* A triangle with a corner behind the near plane or far outside the picture: clipped in
 * camera space against the near plane and the guard band, then drawn as a fan whose corners
 * remember where they lie in the original triangle. */
typedef struct { double v[3]; float b[3]; } ClipVert;

static int clip_plane(const ClipVert *in, int n, ClipVert *out, const double pl[4])
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        const ClipVert *a = &in[i], *b = &in[(i + 1) % n];
        double da = pl[0] * a->v[0] + pl[1] * a->v[1] + pl[2] * a->v[2] + pl[3];
        double db = pl[0] * b->v[0] + pl[1] * b->v[1] + pl[2] * b->v[2] + pl[3];
        if (da >= 0) out[m++] = *a;
        if ((da >= 0) != (db >= 0)) {
            double t = da / (da - db);
            ClipVert *c = &out[m++];
            for (int k = 0; k < 3; k++) {
                c->v[k] = a->v[k] + t * (b->v[k] - a->v[k]);
                c->b[k] = (float)(a->b[k] + t * (b->b[k] - a->b[k]));
            }
        }
    }
    return m;
}

static void clip_tri(Scene *s, const int *vi, int32_t face, int32_t k)
{
    ClipVert buf[2][16];
    int n = 3;
    for (int i = 0; i < 3; i++) {
        camera_to_view(&s->cam, s->m->xyz + 3 * vi[i], buf[0][i].v);
        for (int j = 0; j < 3; j++) buf[0][i].b[j] = i == j;
    }
    /* inside >= 0: near plane, then sx >= -G, sx <= SW+G, sy >= -G, sy <= SH+G */
    double planes[5][4];
    int np = 0;
    double g = GUARD * 0.5, f = s->sf;
    if (s->cam.ortho) {
        double px[4][4] = {{f, 0, 0, s->scx + g}, {-f, 0, 0, s->SW + g - s->scx},
                           {0, -f, 0, s->scy + g}, {0, f, 0, s->SH + g - s->scy}};
        memcpy(planes, px, sizeof px);
        np = 4;
    } else {
        double pp[5][4] = {{0, 0, 1, -s->cam.near}, {f, 0, s->scx + g, 0},
                           {-f, 0, s->SW + g - s->scx, 0}, {0, -f, s->scy + g, 0},
                           {0, f, s->SH + g - s->scy, 0}};
        memcpy(planes, pp, sizeof pp);
        np = 5;
    }
    int cur = 0;
    for (int p = 0; p < np && n >= 3; p++) {
        n = clip_plane(buf[cur], n, buf[1 - cur], planes[p]);
        cur = 1 - cur;
    }
    if (n < 3) return;
    int32_t X[16], Y[16];
    float Kv[16], Qv[16];
    for (int i = 0; i < n; i++) {
        double sx, sy;
        project_view(s, buf[cur][i].v, &sx, &sy, &Kv[i], &Qv[i]);
        if (!inside_guard(s, sx, sy)) return;     /* only where arithmetic has run out */
        X[i] = fixed(sx);
        Y[i] = fixed(sy);
    }
    for (int i = 1; i + 1 < n; i++) {
        int c[3] = {0, i, i + 1};
        int32_t tx[3], ty[3];
        float tkk[3], tq[3], tb[3][3];
        for (int j = 0; j < 3; j++) {
            tx[j] = X[c[j]]; ty[j] = Y[c[j]]; tkk[j] = Kv[c[j]]; tq[j] = Qv[c[j]];
            memcpy(tb[j], buf[cur][c[j]].b, sizeof tb[j]);
        }
        raster_tri(s, tx, ty, tkk, tq, face, k, (const float (*)[3])tb);
    }
}

/* Draws band B's faces, the band being rows by0 .. by1 of the scene. */
static void raster_faces(Scene *s, int b)
{
    const Mesh *m = s->m;
    int64_t band_lo = (int64_t)s->by0 * SUB - SUB, band_hi = (int64_t)s->by1 * SUB + SUB;
    for (size_t l = s->bstart[b]; l < s->bstart[b + 1]; l++) {
        if (!s->depth_only && interrupt_pending()) return;   /* Ctrl-C: render_run stops before its next row */
        int f = s->blist[l];
        int n = MESH_DEGREE(m, f);
        for (int k = 0; k + 2 < n; k++) {
            int vi[3];
            face_tri(s, f, k, vi);
            if (!(s->simple[vi[0]] && s->simple[vi[1]] && s->simple[vi[2]])) {
                clip_tri(s, vi, f, k);
                continue;
            }
            const VertexPos *p0 = s->pv + vi[0], *p1 = s->pv + vi[1], *p2 = s->pv + vi[2];
            int32_t X[3] = {p0->X, p1->X, p2->X};
            int32_t Y[3] = {p0->Y, p1->Y, p2->Y};
            if ((Y[0] < band_lo && Y[1] < band_lo && Y[2] < band_lo) ||
                (Y[0] > band_hi && Y[1] > band_hi && Y[2] > band_hi))
                continue;
            float K[3] = {p0->K, p1->K, p2->K};
            float Q[3] = {p0->Q, p1->Q, p2->Q};
            raster_tri(s, X, Y, K, Q, f, k, NULL);
        }
    }
}

/* ----- lines ---------------------------------------------------------------------------- */

static double key_depth(const Scene *s, double key)
{
    return s->cam.ortho ? -key * s->cam.scale : s->cam.scale / key;
}

static void plot(Scene *s, int64_t i, int64_t j, double key, unsigned char vis, unsigned char hid)
{
    if (i < 0 || i >= s->SW || j < s->by0 || j >= s->by1) return;
    size_t idx = (size_t)(j - s->by0) * (size_t)s->SW + (size_t)i;
    float z = s->zb[idx];
    unsigned char code = vis;
    if (z != -HUGE_VALF && key_depth(s, key) > key_depth(s, z) + s->bias) code = hid;
    if (code > s->line[idx]) s->line[idx] = code;
}

/* One segment between camera-space points, HW samples either side of its axis, with square
 * caps so that segments meet without notches. Which samples it covers and at what depth
 * follow from the whole segment, never from the part of it in the band, so the picture
 * does not depend on how it is cut into bands. */
static void draw_segment(Scene *s, const double *pa, const double *pb, double hw,
                         unsigned char vis, unsigned char hid)
{
    double a[3], b[3];
    memcpy(a, pa, sizeof a);
    memcpy(b, pb, sizeof b);
    if (!s->cam.ortho) {
        double nr = s->cam.near;
        if (a[2] < nr && b[2] < nr) return;
        if (a[2] < nr || b[2] < nr) {
            double t = (nr - a[2]) / (b[2] - a[2]);
            double c[3];
            for (int k = 0; k < 3; k++) c[k] = a[k] + t * (b[k] - a[k]);
            if (a[2] < nr) memcpy(a, c, sizeof a); else memcpy(b, c, sizeof b);
        }
    }
    double x0, y0, x1, y1;
    float fk0, fk1, q;
    project_view(s, a, &x0, &y0, &fk0, &q);
    project_view(s, b, &x1, &y1, &fk1, &q);
    double k0 = fk0, k1 = fk1;
    double dx = x1 - x0, dy = y1 - y0, len = hypot(dx, dy);
    double bx0 = -hw - 2, bx1 = s->SW + hw + 2, by0 = s->by0 - hw - 2, by1 = s->by1 + hw + 2;
    if ((x0 < bx0 && x1 < bx0) || (x0 > bx1 && x1 > bx1) || (y0 < by0 && y1 < by0) ||
        (y0 > by1 && y1 > by1))
        return;
    if (len < 1e-9) {
        for (int64_t j = (int64_t)ceil(y0 - hw - 0.5); j <= (int64_t)floor(y0 + hw - 0.5); j++)
            for (int64_t i = (int64_t)ceil(x0 - hw - 0.5); i <= (int64_t)floor(x0 + hw - 0.5); i++)
                plot(s, i, j, k0, vis, hid);
        return;
    }
    int xmajor = fabs(dx) >= fabs(dy);
    double ux = dx / len, uy = dy / len;
    double sx0 = x0 - hw * ux, sy0 = y0 - hw * uy, sx1 = x1 + hw * ux, sy1 = y1 + hw * uy;
    double ma0 = xmajor ? sx0 : sy0, ma1 = xmajor ? sx1 : sy1;
    double mi0 = xmajor ? sy0 : sx0, mi1 = xmajor ? sy1 : sx1;
    if (ma0 > ma1) {
        double t = ma0; ma0 = ma1; ma1 = t;
        t = mi0; mi0 = mi1; mi1 = t;
    }
    double slope = (mi1 - mi0) / (ma1 - ma0);     /* |slope| <= 1 */
    double hwm = hw * sqrt(1 + slope * slope);
    /* the major range that can reach the band: the picture's or band's extent along the
     * major axis, and where the minor coordinate lies within the other extent */
    double lo = ma0, hi = ma1;
    double mlo = xmajor ? by0 - hwm : bx0 - hwm, mhi = xmajor ? by1 + hwm : bx1 + hwm;
    double alo = xmajor ? bx0 : by0, ahi = xmajor ? bx1 : by1;
    if (lo < alo) lo = alo;
    if (hi > ahi) hi = ahi;
    if (slope != 0) {
        double c0 = ma0 + (mlo - mi0) / slope, c1 = ma0 + (mhi - mi0) / slope;
        if (c0 > c1) { double t = c0; c0 = c1; c1 = t; }
        if (lo < c0 - 2) lo = c0 - 2;
        if (hi > c1 + 2) hi = c1 + 2;
    } else if (mi0 < mlo || mi0 > mhi) return;
    if (lo > hi) return;
    int64_t lo_m = (int64_t)ceil(lo - 0.5), hi_m = (int64_t)floor(hi - 0.5);
    double seg = xmajor ? dx : dy, start = xmajor ? x0 : y0, kd = k1 - k0;
    for (int64_t u = lo_m; u <= hi_m; u++) {
        double c = u + 0.5;
        if (c < ma0 || c > ma1) continue;
        double mc = mi0 + slope * (c - ma0);
        double t = (c - start) / seg;
        if (t < 0) t = 0;
        if (t > 1) t = 1;
        double key = k0 + t * kd;
        int64_t v0 = (int64_t)ceil(mc - hwm - 0.5), v1 = (int64_t)floor(mc + hwm - 0.5);
        for (int64_t v = v0; v <= v1; v++) {
            if (xmajor) plot(s, u, v, key, vis, hid);
            else plot(s, v, u, key, vis, hid);
        }
    }
}

static void draw_edges(Scene *s, const Mesh *m, const double *cv, double hw, unsigned char vis,
                       unsigned char hid)
{
    for (int f = 0; f < m->nf; f++) {
        const int *fv = MESH_FACE(m, f);
        int n = MESH_DEGREE(m, f);
        for (int i = 0; i < n; i++) {
            int a = fv[i], b = fv[(i + 1) % n];
            /* each edge of a closed mesh is met twice: drawn both times from its lower
             * end it covers the same samples, and the line buffer keeps the maximum, so
             * the second draw changes nothing (and an open edge, met once, is drawn) */
            if (a > b) { int t = a; a = b; b = t; }
            draw_segment(s, cv + 3 * a, cv + 3 * b, hw, vis, hid);
        }
    }
}

/* ----- shading -------------------------------------------------------------------------- */

static inline void shade(const Scene *s, size_t idx, float out[3])
{
    int f = s->fid[idx], tk = s->tri[idx], k = tk & (BACK_BIT - 1);
    int vi[3];
    face_tri(s, f, k, vi);
    int a = vi[0], b = vi[1], c = vi[2];
    float m1 = s->b1[idx], m2 = s->b2[idx], m0 = 1 - m1 - m2;
    float n[3];
    if (s->o->flat) memcpy(n, s->FN + 3 * f, sizeof n);
    else {
        const float *na = s->N + 3 * a, *nb = s->N + 3 * b, *nc = s->N + 3 * c;
        for (int i = 0; i < 3; i++) n[i] = m0 * na[i] + m1 * nb[i] + m2 * nc[i];
        normalize3(n);
    }
    if (tk & BACK_BIT) { n[0] = -n[0]; n[1] = -n[1]; n[2] = -n[2]; }
    float d1 = n[0] * s->L1[0] + n[1] * s->L1[1] + n[2] * s->L1[2];
    float d2 = n[0] * s->L2[0] + n[1] * s->L2[1] + n[2] * s->L2[2];
    float h = n[0] * s->H1[0] + n[1] * s->H1[1] + n[2] * s->H1[2];
    if (d1 < 0) d1 = 0;
    if (d2 < 0) d2 = 0;
    if (h < 0) h = 0;
    float h2 = h * h, h4 = h2 * h2, h8 = h4 * h4, h16 = h8 * h8, h32 = h16 * h16;
    float light = 0.16f + 0.78f * d1 + 0.38f * d2, spec = 0.20f * h32;
    const float *ca = s->C + 3 * a, *cb = s->C + 3 * b, *cc = s->C + 3 * c;
    for (int i = 0; i < 3; i++)
        out[i] = (m0 * ca[i] + m1 * cb[i] + m2 * cc[i]) * light + spec;
}

/* ----- the pass over bands -------------------------------------------------------------- */

/* Memory kept between pictures. A picture writes tens of megabytes of per-sample buffers;
 * allocated afresh each time, every page of them costs a fault on first touch, and clearing
 * them costs a pass of its own. So the buffers stay allocated from one picture to the next,
 * and a band's samples are reset as the band is read out (only those that were drawn on
 * need writing), which leaves every kept band buffer clear for the next band or picture. */
typedef struct Buf { void *p; size_t cap; } Buf;

static void *buf_get(Buf *b, size_t bytes)
{
    if (bytes == 0) bytes = 1;
    if (b->cap < bytes) {
        free(b->p);
        b->p = malloc(bytes);
        b->cap = b->p ? bytes : 0;
        recycle_prefault(b->p, b->cap);
    }
    return b->p;
}

typedef struct BandBuf {
    Buf zb, b1, b2, fid, tri, line;
    size_t clean;                   /* samples from the start known clear */
} BandBuf;

typedef struct Cache {
    Buf pv, simple, unfan, N, FN, C, acc, fnd, bstart, blist, rgb, fill;
    BandBuf band[RENDER_MAX_THREADS];
} Cache;

static Cache kept_cache;
static pthread_mutex_t kept_lock = PTHREAD_MUTEX_INITIALIZER;
int render_set_threads(int n)
{
    int old = render_threads;
    render_threads = n < 1 ? 1 : n > RENDER_MAX_THREADS ? RENDER_MAX_THREADS : n;
    return old;
}

static void band_buf_free(BandBuf *b)
{
    free(b->zb.p); free(b->b1.p); free(b->b2.p); free(b->fid.p); free(b->tri.p); free(b->line.p);
    memset(b, 0, sizeof *b);
}

static void cache_free(Cache *c)
{
    Buf *all[] = {&c->pv, &c->simple, &c->unfan, &c->N, &c->FN, &c->C, &c->acc, &c->fnd,
                  &c->bstart, &c->blist, &c->rgb, &c->fill};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) free(all[i]->p);
    for (int t = 0; t < RENDER_MAX_THREADS; t++) band_buf_free(&c->band[t]);
    memset(c, 0, sizeof *c);
}

void render_release(void)
{
    pthread_mutex_lock(&kept_lock);
    cache_free(&kept_cache);
    pthread_mutex_unlock(&kept_lock);
}

/* The cache to use: the kept one when no other picture is being made, else a private one
 * that render_done frees. */
static Cache *cache_take(Cache *private_cache)
{
    if (pthread_mutex_trylock(&kept_lock) == 0) return &kept_cache;
    memset(private_cache, 0, sizeof *private_cache);
    return private_cache;
}

static void cache_give(Cache *c)
{
    if (c == &kept_cache) pthread_mutex_unlock(&kept_lock);
    else cache_free(c);
}

/* Points the scene's band buffers at B, big enough for N samples and clear. */
static int band_attach(Scene *s, BandBuf *b, size_t n)
{
    if (b->zb.cap < n * sizeof(float)) b->clean = 0;
    s->zb = buf_get(&b->zb, n * sizeof *s->zb);
    s->b1 = buf_get(&b->b1, n * sizeof *s->b1);
    s->b2 = buf_get(&b->b2, n * sizeof *s->b2);
    s->fid = buf_get(&b->fid, n * sizeof *s->fid);
    s->tri = buf_get(&b->tri, n * sizeof *s->tri);
    s->line = buf_get(&b->line, n);
    if (!s->zb || !s->b1 || !s->b2 || !s->fid || !s->tri || !s->line) {
        band_buf_free(b);
        return GEOM_ENOMEM;
    }
    if (b->clean < n) {
        for (size_t i = b->clean; i < n; i++) s->zb[i] = -HUGE_VALF;
        memset(s->fid + b->clean, 0xFF, (n - b->clean) * sizeof *s->fid);
        memset(s->line + b->clean, 0, n - b->clean);
        /* never read where fid < 0, but set so that no byte depends on memory's past */
        memset(s->tri + b->clean, 0, (n - b->clean) * sizeof *s->tri);
        memset(s->b1 + b->clean, 0, (n - b->clean) * sizeof *s->b1);
        memset(s->b2 + b->clean, 0, (n - b->clean) * sizeof *s->b2);
        b->clean = n;
    }
    return 0;
}

/* the first and last band each face may touch, in bins[2f], bins[2f + 1] (1, 0: none) */
static void band_range(Scene *s, int lo_f, int hi_f)
{
    const Mesh *m = s->m;
    int last = s->nbands - 1;
    for (int f = lo_f; f < hi_f; f++) {
        const int *fv = MESH_FACE(m, f);
        int n = MESH_DEGREE(m, f), simple = 1;
        int32_t lo = INT32_MAX, hi = INT32_MIN;
        for (int i = 0; i < n; i++) {
            int v = fv[i];
            if (!s->simple[v]) { simple = 0; break; }
            int32_t y = s->pv[v].Y;
            if (y < lo) lo = y;
            if (y > hi) hi = y;
        }
        int b0 = 0, b1 = last;
        if (simple) {
            int64_t r0 = floor_div(lo, SUB) - 1, r1 = floor_div(hi, SUB) + 1;
            int64_t q0 = r0 < 0 ? 0 : r0 / s->band, q1 = r1 < 0 ? -1 : r1 / s->band;
            if (q1 > last) q1 = last;
            if (q1 < q0) { b0 = 1; b1 = 0; }                   /* in no band */
            else { b0 = (int)q0; b1 = (int)q1; }
        }
        s->bins[2 * f] = b0;
        s->bins[2 * f + 1] = b1;
    }
}

/* Which bands each face may touch, as one list of faces per band (in face order, so a band
 * draws its faces in the order a single pass would): band b's faces are
 * blist[bstart[b] .. bstart[b + 1]). Made once per picture. */
static int bin_faces(Scene *s, Cache *c)
{
    const Mesh *m = s->m;
    int nb = s->nbands;
    int *fill = buf_get(&c->fill, sizeof(int) * 2 * ((size_t)m->nf + 1));
    s->bstart = buf_get(&c->bstart, sizeof(size_t) * ((size_t)nb + 1));
    if (!fill || !s->bstart) return GEOM_ENOMEM;
    s->bins = fill;
    parallel_range(s, band_range, m->nf);
    size_t *count = s->bstart;
    memset(count, 0, sizeof(size_t) * ((size_t)nb + 1));
    for (int f = 0; f < m->nf; f++)
        for (int b = fill[2 * f]; b <= fill[2 * f + 1]; b++) count[b + 1]++;
    for (int b = 0; b < nb; b++) count[b + 1] += count[b];
    s->blist = buf_get(&c->blist, sizeof(int) * (count[nb] + 1));
    if (!s->blist) return GEOM_ENOMEM;
    /* count[b] now is where band b's list starts; fill it and restore the starts after */
    for (int f = 0; f < m->nf; f++)
        for (int b = fill[2 * f]; b <= fill[2 * f + 1]; b++) s->blist[count[b]++] = f;
    for (int b = nb; b > 0; b--) count[b] = count[b - 1];
    count[0] = 0;
    return 0;
}

/* The band height, in sample rows: at most LIMIT samples, and for pictures (not depth maps)
 * small enough that a band's buffers stay in the processor's cache; a multiple of S. */
static int band_rows(long limit, int SW, int SH, int S)
{
    long rows = limit / SW;
    int band = rows > SH ? SH : (int)rows;
    band -= band % S;
    if (band < S) band = S;
    if (band > SH) band = SH;
    return band;
}

/* the arrays the scene owns itself (the rest are the cache's) */
static void scene_free(Scene *s)
{
    free(s->ear); free(s->etri);
    s->ear = NULL; s->etri = NULL;
}

static int scene_init(Scene *s, Cache *c, const Mesh *m, const RenderOptions *o,
                      const Camera *cam, int samples, int depth_only)
{
    memset(s, 0, sizeof *s);
    s->m = m;
    s->o = o;
    s->cam = *cam;
    s->S = samples;
    s->SW = cam->width * samples;
    s->SH = cam->height * samples;
    s->sf = cam->focal * samples;
    s->scx = cam->cx * samples;
    s->scy = cam->cy * samples;
    s->depth_only = depth_only;
    s->bias = render_depth_bias(cam);
    size_t nv = (size_t)m->nv + 1, nf = (size_t)m->nf + 1;
    s->pv = buf_get(&c->pv, nv * sizeof *s->pv);
    s->simple = buf_get(&c->simple, nv);
    s->unfan = buf_get(&c->unfan, nf);
    long limit = band_limit;
    if (!depth_only && limit > TILE_SAMPLES) limit = TILE_SAMPLES;
    int band = band_rows(limit, s->SW, s->SH, samples);
    int ok = s->pv && s->simple && s->unfan;
    if (!depth_only) {
        s->N = buf_get(&c->N, nv * 3 * sizeof *s->N);
        s->FN = buf_get(&c->FN, nf * 3 * sizeof *s->FN);
        s->C = buf_get(&c->C, nv * 3 * sizeof *s->C);
        s->acc = buf_get(&c->acc, nv * 3 * sizeof *s->acc);
        s->fnd = buf_get(&c->fnd, nf * 3 * sizeof *s->fnd);
        ok = ok && s->N && s->FN && s->C && s->acc && s->fnd;
    }
    if (!ok) {
        scene_free(s);
        return geom_fail(GEOM_ENOMEM, "out of memory for a %dx%d picture", cam->width,
                         cam->height);
    }
    s->band = band;
    s->nbands = (s->SH + band - 1) / band;
    project_vertices(s);
    if (triangulate_faces(s) || bin_faces(s, c)) {
        scene_free(s);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    if (!depth_only) {
        compute_normals(s);
        if (compute_colors(s)) {
            scene_free(s);
            return geom_fail(GEOM_ENOMEM, "out of memory");
        }
        setup_lights(s);
    }
    return 0;
}

static double *view_coords(const Camera *c, const Mesh *m)
{
    double *cv = malloc(((size_t)m->nv * 3 + 1) * sizeof *cv);
    if (cv)
        for (int v = 0; v < m->nv; v++) camera_to_view(c, m->xyz + 3 * v, cv + 3 * v);
    return cv;
}

/* linear light (16 bits) to sRGB bytes, the same table for every picture */
static unsigned char srgb_lut[65536];
static pthread_once_t srgb_once = PTHREAD_ONCE_INIT;

static void make_srgb_lut(void)
{
    for (int i = 0; i < 65536; i++) {
        double v = linear_to_srgb(i / 65535.0);
        srgb_lut[i] = (unsigned char)floor(v * 255 + 0.5);
    }
}

/* One band of a picture drawn by one thread into S (the thread's copy of the scene, with its
 * own band buffers): faces, lines, then each pixel shaded, filtered and written as sRGB to
 * RGB (the band's first pixel row), its samples reset on the way for the next band. */
typedef struct Pass {
    const Scene *scene;
    const double *wire_cv, *over_cv;
    double hw;
    unsigned char *rgb;             /* staging rows of the round */
    int round0, round1;             /* the round's bands */
    int next;                       /* the next band of the round nobody has taken */
    unsigned char *ready;           /* per band of the round: drawn */
    pthread_mutex_t lock;
    pthread_cond_t cond;
} Pass;

static void draw_band(Scene *s, const Pass *p, int b, unsigned char *rgb)
{
    const Mesh *m = s->m;
    const RenderOptions *o = s->o;
    int S = s->S, W = o->width;
    s->by0 = b * s->band;
    s->by1 = s->by0 + s->band < s->SH ? s->by0 + s->band : s->SH;
    raster_faces(s, b);
    if (p->wire_cv) draw_edges(s, m, p->wire_cv, p->hw, 3, 1);
    if (p->over_cv) draw_edges(s, o->overlay, p->over_cv, p->hw, 4, 2);
    const float inv = 1.0f / (float)(S * S);
    /* a pixel all of background: its bytes made once, by the very sums below */
    unsigned char bgpx[3];
    {
        float acc[3] = {0, 0, 0};
        for (int k = 0; k < S * S; k++) { acc[0] += s->bg[0]; acc[1] += s->bg[1]; acc[2] += s->bg[2]; }
        for (int k = 0; k < 3; k++) {
            float v = acc[k] * inv;
            int q = !(v > 0) ? 0 : v >= 1 ? 65535 : (int)(v * 65535.0f + 0.5f);
            bgpx[k] = srgb_lut[q];
        }
    }
    for (int y = s->by0 / S; y < s->by1 / S; y++) {
        unsigned char *row = rgb + (size_t)(y - s->by0 / S) * (size_t)W * 3;
        for (int x = 0; x < W; x++) {
            int empty = 1;
            for (int sy = 0; sy < S && empty; sy++) {
                size_t base = (size_t)(y * S + sy - s->by0) * (size_t)s->SW + (size_t)x * S;
                for (int sx = 0; sx < S; sx++)
                    if (s->fid[base + sx] >= 0 || s->line[base + sx]) { empty = 0; break; }
            }
            if (empty) {
                row[3 * x] = bgpx[0]; row[3 * x + 1] = bgpx[1]; row[3 * x + 2] = bgpx[2];
                continue;
            }
            float acc[3] = {0, 0, 0};
            for (int sy = 0; sy < S; sy++) {
                size_t base = (size_t)(y * S + sy - s->by0) * (size_t)s->SW + (size_t)x * S;
                for (int sx = 0; sx < S; sx++) {
                    size_t idx = base + (size_t)sx;
                    float c[3];
                    if (s->fid[idx] < 0) memcpy(c, s->bg, sizeof c);
                    else {
                        shade(s, idx, c);
                        s->fid[idx] = -1;
                        s->zb[idx] = -HUGE_VALF;
                    }
                    unsigned char lc = s->line[idx];
                    if (lc) {
                        float a = s->linea[lc];
                        for (int k = 0; k < 3; k++) c[k] += a * (s->linec[lc][k] - c[k]);
                        s->line[idx] = 0;
                    }
                    acc[0] += c[0]; acc[1] += c[1]; acc[2] += c[2];
                }
            }
            for (int k = 0; k < 3; k++) {
                float v = acc[k] * inv;
                int q = !(v > 0) ? 0 : v >= 1 ? 65535 : (int)(v * 65535.0f + 0.5f);
                row[3 * x + k] = srgb_lut[q];
            }
        }
    }
}

typedef struct Worker { Pass *pass; Scene s; } Worker;

/* Takes bands of the round until none is left; returns after the last one it drew. */
static void work_round(Worker *w)
{
    Pass *p = w->pass;
    size_t row_bytes = (size_t)w->s.o->width * 3 * (size_t)(w->s.band / w->s.S);
    for (;;) {
        pthread_mutex_lock(&p->lock);
        int b = p->next < p->round1 ? p->next++ : -1;
        pthread_mutex_unlock(&p->lock);
        if (b < 0) return;
        draw_band(&w->s, p, b, p->rgb + (size_t)(b - p->round0) * row_bytes);
        pthread_mutex_lock(&p->lock);
        p->ready[b - p->round0] = 1;
        pthread_cond_broadcast(&p->cond);
        pthread_mutex_unlock(&p->lock);
    }
}

static void *worker_main(void *arg)
{
    work_round(arg);
    return NULL;
}

static int render_run(const Mesh *m, const RenderOptions *o, RowSink sink, void *ctx)
{
    pthread_once(&srgb_once, make_srgb_lut);
    Camera cam;
    camera_fit(&cam, m, o);
    Cache own, *c = cache_take(&own);
    Scene s;
    int e = scene_init(&s, c, m, o, &cam, o->samples, 0);
    if (e) { cache_give(c); return e; }
    int S = s.S, W = o->width, nthreads = render_threads;
    if (nthreads > s.nbands) nthreads = s.nbands;
    /* a round: as many bands as fill about ROUND_PIXELS of staging rows */
    int band_px = s.band / S;
    long per_round = ROUND_PIXELS / ((long)W * band_px);
    if (per_round < nthreads) per_round = nthreads;
    if (per_round > s.nbands) per_round = s.nbands;
    Pass p;
    memset(&p, 0, sizeof p);
    p.scene = &s;
    p.wire_cv = o->wireframe ? view_coords(&cam, m) : NULL;
    p.over_cv = o->overlay ? view_coords(&cam, o->overlay) : NULL;
    double lw = o->line_width > 0 ? o->line_width : fmax(1.0, fmin(o->width, o->height) / 600.0);
    p.hw = 0.5 * lw * S;
    size_t row_bytes = (size_t)W * 3;
    p.rgb = buf_get(&c->rgb, row_bytes * (size_t)band_px * (size_t)per_round);
    p.ready = malloc((size_t)per_round);
    Worker w[RENDER_MAX_THREADS];
    int ok = (!o->wireframe || p.wire_cv) && (!o->overlay || p.over_cv) && p.rgb && p.ready;
    size_t band_samples = (size_t)s.band * (size_t)s.SW;
    for (int t = 0; t < nthreads && ok; t++) {
        w[t].pass = &p;
        w[t].s = s;
        if (band_attach(&w[t].s, &c->band[t], band_samples)) ok = 0;
    }
    if (!ok) {
        free((void *)p.wire_cv); free((void *)p.over_cv); free(p.ready);
        scene_free(&s);
        cache_give(c);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    pthread_mutex_init(&p.lock, NULL);
    pthread_cond_init(&p.cond, NULL);
    for (p.round0 = 0; p.round0 < s.nbands; p.round0 = p.round1) {
        p.round1 = p.round0 + (int)per_round < s.nbands ? p.round0 + (int)per_round : s.nbands;
        p.next = p.round0;
        memset(p.ready, 0, (size_t)per_round);
        pthread_t th[RENDER_MAX_THREADS];
        int started[RENDER_MAX_THREADS] = {0};
        for (int t = 1; t < nthreads; t++)
            started[t] = pthread_create(&th[t], NULL, worker_main, &w[t]) == 0;
        /* this thread draws bands too, and hands the rows to the sink in order as their
         * bands are done, so the file is written while the other threads still draw */
        int out = p.round0;
        while (out < p.round1) {
            if (!e && interrupt_pending()) e = geom_fail(GEOM_EINTR, "interrupted");
            pthread_mutex_lock(&p.lock);
            int have = p.ready[out - p.round0], left = p.next < p.round1;
            if (!have && !left) {
                while (!p.ready[out - p.round0]) pthread_cond_wait(&p.cond, &p.lock);
                have = 1;
            }
            pthread_mutex_unlock(&p.lock);
            if (!have) {
                int b;
                pthread_mutex_lock(&p.lock);
                b = p.next < p.round1 ? p.next++ : -1;
                pthread_mutex_unlock(&p.lock);
                if (b >= 0) {
                    draw_band(&w[0].s, &p, b, p.rgb + (size_t)(b - p.round0) * row_bytes * band_px);
                    pthread_mutex_lock(&p.lock);
                    p.ready[b - p.round0] = 1;
                    pthread_mutex_unlock(&p.lock);
                }
                continue;
            }
            int y0 = out * band_px, y1 = (out + 1) * band_px;
            if (y1 > o->height) y1 = o->height;
            const unsigned char *rows = p.rgb + (size_t)(out - p.round0) * row_bytes * band_px;
            for (int y = y0; y < y1 && !e; y++) e = sink(ctx, rows + (size_t)(y - y0) * row_bytes);
            out++;
        }
        for (int t = 1; t < nthreads; t++)
            if (started[t]) pthread_join(th[t], NULL);
        if (e) break;
    }
    pthread_mutex_destroy(&p.lock);
    pthread_cond_destroy(&p.cond);
    free((void *)p.wire_cv); free((void *)p.over_cv); free(p.ready);
    scene_free(&s);
    cache_give(c);
    return e;
}

/* ----- entry points --------------------------------------------------------------------- */

static int file_sink(void *ctx, const unsigned char *rgb) { return image_row(ctx, rgb); }

int render_file(const Mesh *m, const RenderOptions *o, const char *path)
{
    int e = render_check(m, o);
    if (e) return e;
    ImageFile *im;
    if ((e = image_begin(&im, path, o->width, o->height))) return e;
    e = render_run(m, o, file_sink, im);
    if (e) { image_abort(im); return e; }
    return image_end(im);
}

int render_apng(const Mesh *const *meshes, int n, const RenderOptions *o, double delay,
                const char *path)
{
    if (n < 1) return geom_fail(GEOM_EINVAL, "no solids to draw");
    if (!(delay >= 0 && delay <= 65.535))
        return geom_fail(GEOM_EINVAL, "the delay must be from 0 to 65.535 seconds, not %g", delay);
    for (int i = 0; i < n; i++) {
        int e = render_check(meshes[i], o);
        if (e) return e;
    }
    /* one camera for every frame: the box given, else the box of every frame's vertices */
    RenderOptions one = *o;
    if (!one.has_frame) {
        double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
        for (int i = 0; i <= n; i++) {
            const Mesh *m = i < n ? meshes[i] : o->overlay;
            if (!m) continue;
            for (int v = 0; v < m->nv; v++)
                for (int k = 0; k < 3; k++) {
                    double x = m->xyz[3 * v + k];
                    if (x < lo[k]) lo[k] = x;
                    if (x > hi[k]) hi[k] = x;
                }
        }
        if (lo[0] <= hi[0]) {
            one.has_frame = 1;
            memcpy(one.frame, lo, sizeof lo);
            memcpy(one.frame + 3, hi, sizeof hi);
        }
    }
    ImageFile *im;
    int ms = (int)floor(delay * 1000 + 0.5);
    int e = image_begin_apng(&im, path, o->width, o->height, n, ms, 1000);
    if (e) return e;
    for (int i = 0; i < n && !e; i++) e = render_run(meshes[i], &one, file_sink, im);
    if (e) { image_abort(im); return e; }
    return image_end(im);
}

typedef struct { unsigned char *p; size_t stride, row; } MemSink;

static int mem_sink(void *ctx, const unsigned char *rgb)
{
    MemSink *ms = ctx;
    memcpy(ms->p + ms->row++ * ms->stride, rgb, ms->stride);
    return 0;
}

int render_pixels(const Mesh *m, const RenderOptions *o, unsigned char **rgb)
{
    *rgb = NULL;
    int e = render_check(m, o);
    if (e) return e;
    MemSink ms = {malloc((size_t)o->width * o->height * 3), (size_t)o->width * 3, 0};
    if (!ms.p) return geom_fail(GEOM_ENOMEM, "out of memory");
    if ((e = render_run(m, o, mem_sink, &ms))) { free(ms.p); return e; }
    *rgb = ms.p;
    return 0;
}

/* The z-buffer of M seen by C, one pixel per pixel, handed band by band to ROWS as
 * depths (+infinity where there is no surface). */
typedef int (*DepthRows)(void *ctx, int y0, int y1, const float *depth);

static int depth_bands(const Mesh *m, const Camera *c, DepthRows rows, void *ctx)
{
    RenderOptions o;
    render_options_default(&o);
    Cache own, *cache = cache_take(&own);
    Scene s;
    int e = scene_init(&s, cache, m, &o, c, 1, 1);
    if (e) { cache_give(cache); return e; }
    int band = s.band;
    size_t bs = (size_t)band * (size_t)s.SW;
    float *d = malloc(bs * sizeof *d);
    s.zb = malloc(bs * sizeof *s.zb);
    if (!d || !s.zb) {
        free(d); free(s.zb); scene_free(&s); cache_give(cache);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    for (int b = 0; b < s.nbands && !e; b++) {
        s.by0 = b * band;
        s.by1 = s.by0 + band < s.SH ? s.by0 + band : s.SH;
        size_t cnt = (size_t)(s.by1 - s.by0) * (size_t)s.SW;
        for (size_t i = 0; i < cnt; i++) s.zb[i] = -HUGE_VALF;
        raster_faces(&s, b);
        for (size_t i = 0; i < cnt; i++) {
            float k = s.zb[i];
            d[i] = k == -HUGE_VALF ? HUGE_VALF : (float)key_depth(&s, k);
        }
        e = rows(ctx, s.by0, s.by1, d);
    }
    free(d);
    free(s.zb);
    scene_free(&s);
    cache_give(cache);
    return e;
}

typedef struct { float *map; int width; } FullMap;

static int copy_rows(void *ctx, int y0, int y1, const float *depth)
{
    FullMap *fm = ctx;
    memcpy(fm->map + (size_t)y0 * fm->width, depth, (size_t)(y1 - y0) * fm->width * sizeof *depth);
    return 0;
}

int render_depth_map(const Mesh *m, const Camera *c, float **depth)
{
    *depth = NULL;
    FullMap fm = {malloc((size_t)c->width * (size_t)c->height * sizeof(float)), c->width};
    if (!fm.map) return geom_fail(GEOM_ENOMEM, "out of memory");
    int e = depth_bands(m, c, copy_rows, &fm);
    if (e) { free(fm.map); return e; }
    *depth = fm.map;
    return 0;
}

/* pick's candidates: the vertices in the picture, bucketed by pixel row, each seen once a
 * band shows the surface at one of its 3x3 pixels not nearer than it */
typedef struct {
    int n, width, height;
    int *vertex, *px, *py;
    double *depth;
    unsigned char *seen;
    int *row_start, *by_row;     /* candidates of row r: by_row[row_start[r] .. row_start[r+1]) */
    double bias;
} PickSet;

static int pick_rows(void *ctx, int y0, int y1, const float *depth)
{
    PickSet *ps = ctx;
    int r0 = y0 > 0 ? y0 - 1 : 0, r1 = y1 < ps->height ? y1 : ps->height - 1;
    for (int r = r0; r <= r1; r++)
        for (int k = ps->row_start[r]; k < ps->row_start[r + 1]; k++) {
            int c = ps->by_row[k];
            if (ps->seen[c]) continue;
            for (int dj = -1; dj <= 1 && !ps->seen[c]; dj++) {
                int b = r + dj;
                if (b < y0 || b >= y1) continue;
                for (int di = -1; di <= 1; di++) {
                    int a = ps->px[c] + di;
                    if (a < 0 || a >= ps->width) continue;
                    float z = depth[(size_t)(b - y0) * ps->width + a];
                    if (z == HUGE_VALF || ps->depth[c] <= z + ps->bias) { ps->seen[c] = 1; break; }
                }
            }
        }
    return 0;
}

int render_pick(const Mesh *m, const RenderOptions *o, double x, double y, int *vertex)
{
    *vertex = -1;
    int e = render_check(m, o);
    if (e) return e;
    if (!isfinite(x) || !isfinite(y))
        return geom_fail(GEOM_EINVAL, "the pixel position is not finite");
    Camera cam;
    camera_fit(&cam, m, o);
    int W = o->width, H = o->height;
    PickSet ps = {0, W, H, NULL, NULL, NULL, NULL, NULL, NULL, NULL, render_depth_bias(&cam)};
    size_t nv = (size_t)m->nv + 1;
    ps.vertex = malloc(nv * sizeof *ps.vertex);
    ps.px = malloc(nv * sizeof *ps.px);
    ps.py = malloc(nv * sizeof *ps.py);
    ps.depth = malloc(nv * sizeof *ps.depth);
    ps.seen = calloc(nv, 1);
    ps.row_start = calloc((size_t)H + 2, sizeof *ps.row_start);
    ps.by_row = malloc(nv * sizeof *ps.by_row);
    double *fx = malloc(nv * sizeof *fx), *fy = malloc(nv * sizeof *fy);
    if (!ps.vertex || !ps.px || !ps.py || !ps.depth || !ps.seen || !ps.row_start || !ps.by_row || !fx || !fy) {
        e = geom_fail(GEOM_ENOMEM, "out of memory");
        goto done;
    }
    for (int v = 0; v < m->nv; v++) {
        double px, py, dv;
        if (!camera_project(&cam, m->xyz + 3 * v, &px, &py, &dv)) continue;
        if (!cam.ortho && dv < cam.near) continue;
        if (!(px >= 0 && px < W && py >= 0 && py < H)) continue;
        int c = ps.n++;
        ps.vertex[c] = v;
        ps.px[c] = (int)px;
        ps.py[c] = (int)py;
        ps.depth[c] = dv;
        fx[c] = px;
        fy[c] = py;
        ps.row_start[ps.py[c] + 1]++;
    }
    for (int r = 0; r < H; r++) ps.row_start[r + 1] += ps.row_start[r];
    {
        int *fill = calloc((size_t)H + 1, sizeof *fill);
        if (!fill) { e = geom_fail(GEOM_ENOMEM, "out of memory"); goto done; }
        for (int c = 0; c < ps.n; c++) ps.by_row[ps.row_start[ps.py[c]] + fill[ps.py[c]]++] = c;
        free(fill);
    }
    /* visible when the surface at some pixel around it is not nearer than the vertex: the
     * vertex lies on the surface, so its own pixel may show a neighbouring face */
    if (ps.n && (e = depth_bands(m, &cam, pick_rows, &ps))) goto done;
    double best = HUGE_VAL, best_depth = HUGE_VAL;
    for (int c = 0; c < ps.n; c++) {
        if (!ps.seen[c]) continue;
        double d2 = (fx[c] - x - 0.5) * (fx[c] - x - 0.5) + (fy[c] - y - 0.5) * (fy[c] - y - 0.5);
        if (d2 < best || (d2 == best && ps.depth[c] < best_depth)) {
            best = d2;
            best_depth = ps.depth[c];
            *vertex = ps.vertex[c];
        }
    }
done:
    free(ps.vertex); free(ps.px); free(ps.py); free(ps.depth); free(ps.seen);
    free(ps.row_start); free(ps.by_row); free(fx); free(fy);
    return e;
}
