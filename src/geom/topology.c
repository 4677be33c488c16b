/* topology.c — one pass over a mesh that both checks it (closed, manifold, consistently
 * oriented, well-formed faces, finite coordinates) and, when it is sound, builds the flat
 * adjacency tables of topology.h. Edges are found by bucketing corners by their lower
 * endpoint and sorting each bucket, so no input, however odd, costs more than n log n. */
#include "geom/topology.h"
#include "geom/recycle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void topology_free(Topology *t)
{
    if (!t) return;
    int *const tables[] = { t->fanpos, t->vstart, t->vfan, t->ev, t->ef, t->efi };
    recycle_free(t->cedge);   /* a step's output tables may be a kept block */
    for (size_t i = 0; i < sizeof tables / sizeof tables[0]; i++) free(tables[i]);
    memset(t, 0, sizeof *t);
}

static int cmp_u64(const void *a, const void *b)
{
    unsigned long long x = *(const unsigned long long *)a, y = *(const unsigned long long *)b;
    return (x > y) - (x < y);
}

static void sort_u64(unsigned long long *a, int n)
{
    if (n > 24) {
        qsort(a, (size_t)n, sizeof *a, cmp_u64);
        return;
    }
    for (int i = 1; i < n; i++) {
        unsigned long long x = a[i];
        int j = i - 1;
        while (j >= 0 && a[j] > x) { a[j + 1] = a[j]; j--; }
        a[j + 1] = x;
    }
}

/* Checks m into *r; when t is given and the mesh is sound, also fills t. */
static int analyse(const Mesh *m, MeshCheck *r, Topology *t)
{
    memset(r, 0, sizeof *r);
    if (!m || m->nv < 0 || m->nf < 0 || (m->nf > 0 && (!m->fstart || !m->fv)) ||
        (m->nv > 0 && !m->xyz))
        return geom_fail(GEOM_EINVAL, "bad mesh argument");
    const int nv = m->nv, nf = m->nf;
    if (nf > 0 && m->fstart[0] != 0)
        return geom_fail(GEOM_EINVAL, "fstart[0] is %d, not 0", m->fstart[0]);
    for (int f = 0; f < nf; f++)
        if (m->fstart[f + 1] < m->fstart[f])
            return geom_fail(GEOM_EINVAL, "face %d has a negative degree", f);
    const int nc = nf > 0 ? m->fstart[nf] : 0;
    const int *fs = m->fstart, *fv = m->fv;
    r->nv = nv;
    r->nf = nf;

    for (int v = 0; v < nv; v++) {
        const double *p = m->xyz + 3 * (size_t)v;
        if (!isfinite(p[0]) || !isfinite(p[1]) || !isfinite(p[2])) r->nonfinite_vertices++;
    }

    int *stamp = calloc((size_t)nv + 1, sizeof *stamp);
    int *cface = malloc(((size_t)nc + 1) * sizeof *cface);
    if (!stamp || !cface) { free(stamp); free(cface); return geom_fail(GEOM_ENOMEM, "out of memory"); }
    for (int f = 0; f < nf; f++) {
        int n = fs[f + 1] - fs[f], bad = 0, rep = 0;
        if (n < 3) r->small_faces++;
        for (int c = fs[f]; c < fs[f + 1]; c++) {
            cface[c] = f;
            int v = fv[c];
            if (v < 0 || v >= nv) { bad = 1; continue; }
            if (stamp[v] == f + 1) rep = 1;
            stamp[v] = f + 1;
        }
        r->bad_index_faces += bad;
        r->repeated_vertex_faces += rep && !bad;
    }
    if (r->bad_index_faces) { free(stamp); free(cface); return GEOM_OK; }

    /* Bucket every corner by the lower endpoint of its edge; sort a bucket by
     * (upper endpoint, corner) so the corners of one edge are adjacent, lowest first. */
    int *bstart = stamp;   /* reuse: nv+1 counters */
    memset(bstart, 0, ((size_t)nv + 1) * sizeof *bstart);
    unsigned long long *key = malloc(((size_t)nc + 1) * sizeof *key);
    if (!key) { free(stamp); free(cface); return geom_fail(GEOM_ENOMEM, "out of memory"); }
#define NEXT(c) ((c) + 1 < fs[cface[c] + 1] ? (c) + 1 : fs[cface[c]])
#define PREV(c) ((c) > fs[cface[c]] ? (c) - 1 : fs[cface[c] + 1] - 1)
    for (int c = 0; c < nc; c++) {
        int a = fv[c], b = fv[NEXT(c)];
        bstart[(a < b ? a : b) + 1]++;
    }
    for (int v = 0; v < nv; v++) bstart[v + 1] += bstart[v];
    for (int c = 0; c < nc; c++) {
        int a = fv[c], b = fv[NEXT(c)];
        int lo = a < b ? a : b, hi = a < b ? b : a;
        key[bstart[lo]++] = (unsigned long long)hi << 32 | (unsigned)c;
    }
    for (int v = nv; v > 0; v--) bstart[v] = bstart[v - 1];
    bstart[0] = 0;

    int ne = 0, good = 0;
    for (int v = 0; v < nv; v++) {
        int lo = bstart[v], hi = bstart[v + 1];
        sort_u64(key + lo, hi - lo);
        for (int i = lo; i < hi;) {
            int j = i + 1;
            while (j < hi && key[j] >> 32 == key[i] >> 32) j++;
            int run = j - i;
            ne++;
            if ((int)(key[i] >> 32) == v) {
                /* an edge from v to itself: its face is already counted as repeating v */
            } else if (run == 1) {
                r->boundary_edges++;
            } else if (run > 2) {
                r->nonmanifold_edges++;
            } else {
                int c0 = (int)(key[i] & 0xffffffffu), c1 = (int)(key[i + 1] & 0xffffffffu);
                if (fv[c0] == fv[c1]) r->misoriented_edges++;
                else good++;
            }
            i = j;
        }
    }
    r->ne = ne;
    r->euler = (long long)nv - ne + nf;

    int sound_edges = !r->small_faces && !r->repeated_vertex_faces && !r->boundary_edges &&
                      !r->nonmanifold_edges && !r->misoriented_edges;
    if (!sound_edges) { free(stamp); free(key); free(cface); return GEOM_OK; }

    Topology T = {0};
    T.nv = nv; T.nf = nf; T.nc = nc; T.ne = ne;
    T.cedge = malloc(((size_t)nc + 1) * sizeof(int));
    T.fanpos = malloc(((size_t)nc + 1) * sizeof(int));
    T.vstart = malloc(((size_t)nv + 1) * sizeof(int));
    T.vfan = malloc(((size_t)nc + 1) * sizeof(int));
    T.ev = malloc(2 * ((size_t)ne + 1) * sizeof(int));
    T.ef = malloc(2 * ((size_t)ne + 1) * sizeof(int));
    T.efi = malloc(2 * ((size_t)ne + 1) * sizeof(int));
    if (!T.cedge || !T.fanpos || !T.vstart || !T.vfan || !T.ev || !T.ef || !T.efi) {
        topology_free(&T); free(stamp); free(key); free(cface);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    /* every run is now a pair of corners in opposite directions */
    for (int e = 0, i = 0; e < ne; e++, i += 2) {
        int c0 = (int)(key[i] & 0xffffffffu), c1 = (int)(key[i + 1] & 0xffffffffu);
        T.cedge[c0] = 2 * e;
        T.cedge[c1] = 2 * e + 1;
        T.ev[2 * e] = fv[c0];
        T.ev[2 * e + 1] = fv[c1];
        T.ef[2 * e] = cface[c0];
        T.ef[2 * e + 1] = cface[c1];
        T.efi[2 * e] = c0 - fs[cface[c0]];
        T.efi[2 * e + 1] = c1 - fs[cface[c1]];
    }
    /* key[] is free again: use it as edge -> corners for the fan walks */
    int *ec = (int *)key;
    for (int c = 0; c < nc; c++) ec[T.cedge[c]] = c;

    memset(T.vstart, 0, ((size_t)nv + 1) * sizeof(int));
    for (int c = 0; c < nc; c++) T.vstart[fv[c] + 1]++;
    for (int v = 0; v < nv; v++) {
        if (T.vstart[v + 1] == 0) r->unused_vertices++;
        T.vstart[v + 1] += T.vstart[v];
    }
    int *first = stamp;   /* first corner at each vertex */
    for (int v = 0; v < nv; v++) first[v] = -1;
    for (int c = nc - 1; c >= 0; c--) first[fv[c]] = c;
    for (int v = 0; v < nv; v++) {
        int c0 = first[v], k = T.vstart[v];
        if (c0 < 0) continue;
        int c = c0;
        do {
            T.vfan[k] = c;
            T.fanpos[c] = k++;
            c = ec[T.cedge[PREV(c)] ^ 1];
        } while (c != c0 && k < T.vstart[v + 1]);
        if (c != c0 || k != T.vstart[v + 1]) r->nonmanifold_vertices++;
    }
#undef NEXT
#undef PREV
    free(stamp);
    free(key);
    free(cface);
    if (t && mesh_check_ok(r)) *t = T;
    else topology_free(&T);
    return GEOM_OK;
}

int mesh_check(const Mesh *m, MeshCheck *r)
{
    return analyse(m, r, NULL);
}

int mesh_check_ok(const MeshCheck *r)
{
    return !r->bad_index_faces && !r->small_faces && !r->repeated_vertex_faces &&
           !r->nonfinite_vertices && !r->boundary_edges && !r->nonmanifold_edges &&
           !r->misoriented_edges && !r->nonmanifold_vertices && !r->unused_vertices;
}

int mesh_check_describe(const MeshCheck *r, char *buf, size_t size)
{
    static const struct { size_t off; const char *one, *many; } what[] = {
        { offsetof(MeshCheck, bad_index_faces), "face with a vertex index out of range", "faces with a vertex index out of range" },
        { offsetof(MeshCheck, small_faces), "face of fewer than 3 vertices", "faces of fewer than 3 vertices" },
        { offsetof(MeshCheck, repeated_vertex_faces), "face repeating a vertex", "faces repeating a vertex" },
        { offsetof(MeshCheck, nonfinite_vertices), "vertex with a non-finite coordinate", "vertices with a non-finite coordinate" },
        { offsetof(MeshCheck, boundary_edges), "boundary edge", "boundary edges" },
        { offsetof(MeshCheck, nonmanifold_edges), "non-manifold edge", "non-manifold edges" },
        { offsetof(MeshCheck, misoriented_edges), "inconsistently oriented edge", "inconsistently oriented edges" },
        { offsetof(MeshCheck, nonmanifold_vertices), "non-manifold vertex", "non-manifold vertices" },
        { offsetof(MeshCheck, unused_vertices), "vertex in no face", "vertices in no face" },
    };
    size_t len = 0;
    if (size) buf[0] = 0;
    for (size_t i = 0; i < sizeof what / sizeof what[0]; i++) {
        int n = *(const int *)((const char *)r + what[i].off);
        if (!n) continue;
        int k = snprintf(buf + len, len < size ? size - len : 0, "%s%d %s", len ? ", " : "", n,
                         n == 1 ? what[i].one : what[i].many);
        if (k > 0) len += (size_t)k;
        if (len >= size) len = size ? size - 1 : 0;
    }
    if (!len) len = (size_t)snprintf(buf, size, "no defects");
    return (int)len;
}

int topology_build(const Mesh *m, Topology *t)
{
    MeshCheck r;
    memset(t, 0, sizeof *t);
    int rc = analyse(m, &r, t);
    if (rc == GEOM_EINVAL) {
        char why[300];
        snprintf(why, sizeof why, "%s", geom_error_message());
        return geom_fail(rc, "%s", why);
    }
    if (rc) return rc;
    if (!mesh_check_ok(&r)) {
        char why[400];
        mesh_check_describe(&r, why, sizeof why);
        return geom_fail(GEOM_EINVAL, "the mesh is not a closed oriented manifold: %s", why);
    }
    return GEOM_OK;
}

/* ----- directed edges (topology.h) ------------------------------------------------------- */

static int dir_edge_cmp(const void *x, const void *y)
{
    const DirEdge *p = x, *q = y;
    if (p->a != q->a) return p->a < q->a ? -1 : 1;
    if (p->b != q->b) return p->b < q->b ? -1 : 1;
    return (p->f > q->f) - (p->f < q->f);
}

DirEdge *dir_edges_build(const Mesh *m, int *count)
{
    int ne = m->fstart[m->nf];
    DirEdge *e = malloc(sizeof(DirEdge) * (size_t)(ne ? ne : 1));
    if (!e) return NULL;
    int k = 0;
    for (int f = 0; f < m->nf; f++) {
        const int *fv = MESH_FACE(m, f);
        int d = MESH_DEGREE(m, f);
        for (int i = 0; i < d; i++) e[k++] = (DirEdge){fv[i], fv[(i + 1) % d], f};
    }
    qsort(e, (size_t)ne, sizeof *e, dir_edge_cmp);
    if (count) *count = ne;
    return e;
}

int dir_edge_find(const DirEdge *e, int ne, int a, int b)
{
    int lo = 0, hi = ne;
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2;
        if (e[mid].a < a || (e[mid].a == a && e[mid].b < b)) lo = mid + 1;
        else hi = mid;
    }
    return lo < ne && e[lo].a == a && e[lo].b == b ? lo : -1;
}

int dir_edge_face(const DirEdge *e, int ne, int a, int b)
{
    int k = dir_edge_find(e, ne, a, b);
    return k < 0 ? -1 : e[k].f;
}
