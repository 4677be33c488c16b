/* doosabin.c — the Doo–Sabin scheme (README "Subdivision"): its stencil, its refinement step
 * over flat arrays and its entry in the scheme table (subdiv.h). The step is a single pass
 * over the faces that scatters each corner's new point and its place in the F-, E- and
 * V-faces; the tables of the next level follow from the construction (doosabin.h), so edges
 * are searched for only once, at level 0. The stencil (doosabin_weights) is kept apart from
 * the topology so it can be read against the paper's formula (1).
 *
 * A large step is bound by memory, not arithmetic: what it costs is mapping fresh pages
 * (prefault below, and the kept blocks of recycle.h, which skip it) and the writes that land
 * out of order (prefetched ahead in ds_faces_refined). */
#define _DEFAULT_SOURCE 1   /* madvise: prefaulting the output (see prefault) */
#include "geom/doosabin.h"
#include "geom/subdiv.h"
#include "geom/recycle.h"
#include "geom/vec3.h"
#include "base/interrupt.h"

#include <pthread.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>


/* ----- the stencil --------------------------------------------------------------------- */

static double snapped_cos(long long k, long long n)
{
    /* cos(2 pi k / n) with the exact values a dyadic mesh needs to come out exact */
    k %= n;
    if (k == 0) return 1.0;
    if (4 * k == n || 4 * k == 3 * n) return 0.0;
    if (2 * k == n) return -1.0;
    if (6 * k == n || 6 * k == 5 * n) return 0.5;
    if (3 * k == n || 3 * k == 2 * n) return -0.5;
    return cos(2.0 * GEOM_PI * (double)k / (double)n);
}

void doosabin_weights(int n, double *w)
{
    w[0] = (n + 5.0) / (4.0 * n);
    for (int k = 1; k < n; k++) w[k] = (3.0 + 2.0 * snapped_cos(k, n)) / (4.0 * n);
}

/* Weight tables for the small degrees, w + table_off(n) holding n weights; larger faces use
 * the O(n) form of the same sum (see face_points_large). */
#define DS_TABLE_MAX 16
#define DS_MAX_THREADS 8
#define TABLE_OFF(n) ((n) * ((n) - 1) / 2)
typedef struct Stencil { double w[TABLE_OFF(DS_TABLE_MAX + 1)]; } Stencil;

static void stencil_init(Stencil *s)
{
    for (int n = 3; n <= DS_TABLE_MAX; n++) doosabin_weights(n, s->w + TABLE_OFF(n));
}

/* v'_i = sum_j W_ij v_j written out for a quad: W = 9/16, 3/16, 1/16, 3/16. */
static inline void face_points_quad(const double *w, const double *xyz, const int *f, double *out)
{
    const double *p0 = xyz + 3 * (size_t)f[0], *p1 = xyz + 3 * (size_t)f[1];
    const double *p2 = xyz + 3 * (size_t)f[2], *p3 = xyz + 3 * (size_t)f[3];
    const double a = w[0], b = w[1], c = w[2];
    for (int k = 0; k < 3; k++) {
        double x0 = p0[k], x1 = p1[k], x2 = p2[k], x3 = p3[k];
        out[0 + k] = a * x0 + b * (x1 + x3) + c * x2;
        out[3 + k] = a * x1 + b * (x2 + x0) + c * x3;
        out[6 + k] = a * x2 + b * (x3 + x1) + c * x0;
        out[9 + k] = a * x3 + b * (x0 + x2) + c * x1;
    }
}

static inline void face_points_table(const double *w, int n, const double *xyz, const int *f,
                                     double *out)
{
    for (int i = 0; i < n; i++) {
        double x = 0, y = 0, z = 0;
        for (int j = 0; j < n; j++) {
            int k = i - j < 0 ? i - j + n : i - j;
            const double *p = xyz + 3 * (size_t)f[j];
            x += w[k] * p[0];
            y += w[k] * p[1];
            z += w[k] * p[2];
        }
        out[3 * i] = x;
        out[3 * i + 1] = y;
        out[3 * i + 2] = z;
    }
}

void doosabin_face_points(const double *w, int n, const double *xyz, const int *face,
                          double *out)
{
    if (n == 4) face_points_quad(w, xyz, face, out);
    else face_points_table(w, n, xyz, face, out);
}

/* The same sum for large n in O(n): since cos t(i-j) = cos ti cos tj + sin ti sin tj,
 * v'_i = v_i/4 + 3/4 centroid + (cos ti C + sin ti S) / 2n, with C = sum cos tj v_j and
 * S = sum sin tj v_j. */
static void face_points_large(int n, const double *xyz, const int *f, double *out)
{
    double c[3] = {0, 0, 0}, C[3] = {0, 0, 0}, S[3] = {0, 0, 0};
    for (int j = 0; j < n; j++) {
        const double *p = xyz + 3 * (size_t)f[j];
        double cj = snapped_cos(j, n), sj = snapped_cos(4LL * j + 3LL * n, 4LL * n);  /* sin = cos(t - pi/2) */
        for (int k = 0; k < 3; k++) {
            c[k] += p[k];
            C[k] += cj * p[k];
            S[k] += sj * p[k];
        }
    }
    for (int i = 0; i < n; i++) {
        const double *p = xyz + 3 * (size_t)f[i];
        double ci = snapped_cos(i, n), si = snapped_cos(4LL * i + 3LL * n, 4LL * n);
        for (int k = 0; k < 3; k++)
            out[3 * i + k] = 0.25 * p[k] + 0.75 * c[k] / n + (ci * C[k] + si * S[k]) / (2.0 * n);
    }
}

/* ----- prefaulting ----------------------------------------------------------------------
 * A large step writes every page of its output once, and taking the page faults one at a
 * time can cost more than the step's arithmetic (make bench's cold figures are that cost).
 * Asking the kernel to map a whole range at once (MADV_POPULATE_WRITE) costs less per page,
 * and the threads of a step map their shares side by side before computing. Contents are not changed. Where the
 * kernel lacks it, a write per page does the same. Small outputs, and blocks kept from an
 * earlier mesh (recycle.h), whose pages are mapped already, are left alone. */
#define PREFAULT_MIN_BYTES (1 << 20)
enum { DS_NREGION = 5 };
typedef struct Region { void *p; size_t bytes; long page; } Region;

static void prefault_share(const Region *r, int k, int nj)
{
    const uintptr_t page = (uintptr_t)r->page, mask = page - 1;
    if (!r->p || r->bytes < PREFAULT_MIN_BYTES) return;
    uintptr_t a = (uintptr_t)r->p, b = a + r->bytes;
    uintptr_t lo = (a + (uintptr_t)((r->bytes / (size_t)nj) * (size_t)k) + mask) & ~mask;
    uintptr_t hi = k == nj - 1 ? b & ~mask : (a + (r->bytes / (size_t)nj) * (size_t)(k + 1) + mask) & ~mask;
    if (hi <= lo) return;
#ifdef MADV_POPULATE_WRITE
    if (madvise((void *)lo, hi - lo, MADV_POPULATE_WRITE) == 0) return;
#endif
    /* the output is not written yet: a zero per page is harmless */
    for (uintptr_t q = lo; q < hi; q += page) *(volatile char *)q = 0;
}

/* One share of a step: faces [f0, f1) and slices of the face-start and fan-start tables.
 * Every output slot is written by exactly one input corner, so shares never collide.
 * In round 0 share k of nj prefaults its slice of every output region; in round 1 it
 * computes. */
typedef struct DsJob {
    const Mesh *in;
    const Topology *t;
    Mesh *out;
    int *cedge2;
    const Stencil *st;
    int f0, f1, e0, e1, v0, v1;
    int k, nj, round;
    const Region *regions;
} DsJob;

/* The new points of one face of degree n, into op (3n doubles). */
static inline void ds_points(const double *w, const double *xyz, const int *face, int n, double *op)
{
    if (n == 4) face_points_quad(w + TABLE_OFF(4), xyz, face, op);
    else if (n <= DS_TABLE_MAX) face_points_table(w + TABLE_OFF(n), n, xyz, face, op);
    else face_points_large(n, xyz, face, op);
}

/* A step with tables built from a mesh (topology_build): every corner's edge and fan place
 * come from the tables. */
static void ds_faces(const DsJob *j)
{
    const Mesh *in = j->in;
    const Topology *t = j->t;
    const int nf = in->nf, nc = t->nc, ne = t->ne;
    const int *fs = in->fstart, *fv = in->fv, *cedge = t->cedge, *fanpos = t->fanpos;
    const int *vpart = in->vpart;
    const double *xyz = in->xyz, *w = j->st->w;
    double *oxyz = j->out->xyz;
    int *ofs = j->out->fstart, *ofv = j->out->fv, *ovp = j->out->vpart;
    int *cedge2 = j->cedge2;
    const int ebase = nc, vbase = nc + 4 * ne;

    /* face starts: F-faces keep the input's, then the quads, then the fans */
    if (j->f1 > j->f0) memcpy(ofs + j->f0, fs + j->f0, (size_t)(j->f1 - j->f0) * sizeof(int));
    for (int e = j->e0; e < j->e1; e++) ofs[nf + e] = ebase + 4 * e;
    for (int v = j->v0; v < j->v1; v++) ofs[nf + ne + v] = vbase + t->vstart[v];

    for (int f = j->f0; f < j->f1; f++) {
        if ((f & 0x3fff) == 0 && interrupt_pending()) return;   /* Ctrl-C: the output is dropped */
        const int base = fs[f], n = fs[f + 1] - base;
        const int *face = fv + base;
        ds_points(w, xyz, face, n, oxyz + 3 * (size_t)base);
        int pce = cedge[base + n - 1];
        for (int i = 0; i < n; i++) {
            const int c = base + i, next = i + 1 < n ? c + 1 : base;
            const int ce = cedge[c], e = ce >> 1, s = ce & 1;
            const int eq = ebase + 4 * e + 2 * s;     /* this side's half of the E-face */
            const int fp = fanpos[c];
            ofv[c] = c;
            ofv[eq] = next;
            ofv[eq + 1] = c;
            ofv[vbase + fp] = c;                      /* this corner's place in its V-face */
            if (ovp) ovp[c] = vpart[face[i]];
            if (cedge2) {
                /* The output's edges are numbered by their E-face corner (side 0); the F-
                 * or V-face corner across is side 1: F(c) faces E-corner 2s of c's edge,
                 * V(c) faces E-corner 2(1-ps)+1 of prev's edge. Only the F- and V-corners
                 * are stored (topology.h). */
                const int pe = pce >> 1, ps = pce & 1;
                cedge2[c] = 2 * (4 * e + 2 * s) + 1;
                cedge2[nc + fp] = 2 * (4 * pe + 2 * (1 - ps) + 1) + 1;
            }
            pce = ce;
        }
    }
}

/* The same for tables made by a previous step (t->refined): the faces come in three runs,
 * F-, E- and V-faces (topology.h). The E-faces have a loop of their own; the F- and V-faces
 * share one, given the table of their corners' edges and their slot in the fans. The
 * corner's edge and fan place are written out (the same formulas as above with the refined
 * layout), so the loops hold no test per corner. The writes that land out of order -- the E-face halves of
 * the F- and V-corners, the V-face places of the E- and V-corners -- and the V-faces'
 * scattered points are prefetched DS_AHEAD faces ahead. */
#define DS_AHEAD 6

typedef struct RefCtx {
    const int *fs, *fv, *cedge, *ced, *vpart;
    const double *xyz, *w;
    double *oxyz;
    int *ofv, *ev, *vv, *ovp, *cedge2;
    int nc;
} RefCtx;

/* F-faces or V-faces [lo, hi) of a run ending at end. A corner's edge is in the table ced
 * (the F-corners' from cedge, the V-corners' shifted down by 4 rne); its place in the fan
 * of its vertex is 4 fv[c] + slot: slot 0 for an F-corner, 2 for a V-corner. */
static inline void ref_fv_faces(const RefCtx *x, int lo, int hi, int end, const int *ced, int slot)
{
    const int *fs = x->fs, *fv = x->fv, *vpart = x->vpart;
    const double *xyz = x->xyz;
    int *ofv = x->ofv, *ev = x->ev, *vv = x->vv, *ovp = x->ovp, *cedge2 = x->cedge2;
    const int nc = x->nc;
    for (int f = lo; f < hi; f++) {
        const int base = fs[f], n = fs[f + 1] - base;
        const int *face = fv + base;
        if (f + DS_AHEAD < end)
            for (int c = fs[f + DS_AHEAD]; c < fs[f + DS_AHEAD + 1]; c++) {
                __builtin_prefetch(ev + 4 * (ced[c] >> 1), 1);
                if (slot) {   /* an F-face's points and fan places are in order already */
                    __builtin_prefetch(xyz + 3 * (size_t)fv[c], 0);
                    __builtin_prefetch(vv + 4 * fv[c], 1);
                }
            }
        ds_points(x->w, xyz, face, n, x->oxyz + 3 * (size_t)base);
        for (int i = 0; i < n; i++) {
            const int c = base + i, next = i + 1 < n ? c + 1 : base;
            const int ce = ced[c], q = 4 * (ce >> 1) + 2 * (ce & 1);
            ofv[c] = c;
            ev[q] = next;
            ev[q + 1] = c;
            vv[4 * face[i] + slot] = c;
        }
        if (ovp) for (int i = 0; i < n; i++) ovp[base + i] = vpart[face[i]];
        if (cedge2) {
            int pce = ced[base + n - 1];
            for (int i = 0; i < n; i++) {
                const int c = base + i, ce = ced[c];
                cedge2[c] = 2 * (4 * (ce >> 1) + 2 * (ce & 1)) + 1;
                cedge2[nc + 4 * face[i] + slot] = 2 * (4 * (pce >> 1) + 2 * (1 - (pce & 1)) + 1) + 1;
                pce = ce;
            }
        }
    }
}

/* E-faces [lo, hi) (the run starts at face rnf): quads whose corner i is side 0 of edge
 * 4 (f - rnf) + i; fan places 1 and 3 */
static inline void ref_e_faces(const RefCtx *x, int lo, int hi, int end, int rnf)
{
    const int *fs = x->fs, *fv = x->fv, *vpart = x->vpart;
    const double *xyz = x->xyz;
    int *ofv = x->ofv, *ev = x->ev, *vv = x->vv, *ovp = x->ovp, *cedge2 = x->cedge2;
    const int nc = x->nc;
    for (int f = lo; f < hi; f++) {
        const int base = fs[f], ed = 4 * (f - rnf);
        const int *face = fv + base;
        if (f + DS_AHEAD < end)
            for (int i = 0; i < 4; i++) {
                const int v = face[4 * DS_AHEAD + i];
                __builtin_prefetch(xyz + 3 * (size_t)v, 0);
                __builtin_prefetch(vv + 4 * v, 1);
            }
        face_points_quad(x->w + TABLE_OFF(4), xyz, face, x->oxyz + 3 * (size_t)base);
        int *q = ev + 4 * ed;
        for (int i = 0; i < 4; i++) {
            const int c = base + i;
            ofv[c] = c;
            q[4 * i] = i < 3 ? c + 1 : base;
            q[4 * i + 1] = c;
        }
        vv[4 * face[0] + 1] = base;
        vv[4 * face[1] + 3] = base + 1;
        vv[4 * face[2] + 1] = base + 2;
        vv[4 * face[3] + 3] = base + 3;
        if (ovp) for (int i = 0; i < 4; i++) ovp[base + i] = vpart[face[i]];
        if (cedge2) {
            for (int i = 0; i < 4; i++) {
                const int c = base + i, pe = ed + (i + 3) % 4;
                cedge2[c] = 2 * (4 * (ed + i)) + 1;
                cedge2[nc + 4 * face[i] + (i & 1 ? 3 : 1)] = 2 * (4 * pe + 2 + 1) + 1;
            }
        }
    }
}

/* The three runs go side by side, a chunk of each in turn: the F-face, E-face and V-face
 * that sit at the same fraction of their runs come from neighbouring parts of the mesh
 * before (each run is a copy of the level before, in its order), so they write to the same
 * neighbourhoods of the E- and V-face arrays, which then stay in the cache between the
 * runs' visits instead of being read from memory three times. Share k of nj takes chunks
 * [K k / nj, K (k+1) / nj). */
#define DS_CHUNK_FACES 512

static void ds_faces_refined(const DsJob *j)
{
    const Mesh *in = j->in;
    const Topology *t = j->t;
    const int nf = in->nf, nc = t->nc, ne = t->ne;
    const int rnf = t->rf_nf, rne = t->rf_ne, rnv = nf - rnf - rne;
    int *ofs = j->out->fstart, *ofv = j->out->fv;
    const int ebase = nc, vbase = nc + 4 * ne;
    const RefCtx x = { in->fstart, in->fv, t->cedge, t->cedge - 4 * rne, in->vpart, in->xyz,
                       j->st->w, j->out->xyz, ofv, ofv + ebase, ofv + vbase, j->out->vpart,
                       j->cedge2, nc };

    if (j->f1 > j->f0) memcpy(ofs + j->f0, in->fstart + j->f0, (size_t)(j->f1 - j->f0) * sizeof(int));
    for (int e = j->e0; e < j->e1; e++) ofs[nf + e] = ebase + 4 * e;
    for (int v = j->v0; v < j->v1; v++) ofs[nf + ne + v] = vbase + 4 * v;

    const long long K = rnf / DS_CHUNK_FACES + 1;
    const long long k0 = K * j->k / j->nj, k1 = K * (j->k + 1) / j->nj;
    for (long long k = k0; k < k1; k++) {
        if (interrupt_pending()) return;   /* Ctrl-C: doosabin_refine drops the output */
        ref_fv_faces(&x, (int)(rnf * k / K), (int)(rnf * (k + 1) / K), rnf, x.cedge, 0);
        ref_e_faces(&x, rnf + (int)(rne * k / K), rnf + (int)(rne * (k + 1) / K), rnf + rne, rnf);
        ref_fv_faces(&x, rnf + rne + (int)(rnv * k / K), rnf + rne + (int)(rnv * (k + 1) / K), nf,
                     x.ced, 2);
    }
}

static void ds_share(const DsJob *j)
{
    if (j->round == 0)
        for (int r = 0; r < DS_NREGION; r++) prefault_share(&j->regions[r], j->k, j->nj);
    else if (j->t->refined)
        ds_faces_refined(j);
    else
        ds_faces(j);
}

static void *ds_thread(void *job)
{
    ds_share(job);
    return NULL;
}

/* Threads a large step may use (1 = none). Two let the mapping of fresh pages and the
 * scattered writes of the E- and V-faces, which wait on memory, run side by side; small
 * steps are not worth a thread. make bench prints the step with 1 thread and with 2. */
static int step_threads = 2;
#define THREAD_MIN_CORNERS (1 << 17)

void subdivide_set_threads(int n)
{
    step_threads = n < 1 ? 1 : n > DS_MAX_THREADS ? DS_MAX_THREADS : n;
}

int doosabin_refine(const Mesh *in, const Topology *t, Mesh *out, Topology *tout)
{
    const int nv = in->nv, nf = in->nf, nc = t->nc, ne = t->ne;
    const long long onc = 2LL * nc + 4LL * ne;
    int reused[5] = {0};
    int rc = subdiv_alloc_mesh(out, nc, (long long)nf + ne + nv, onc, in->vpart != NULL, reused);
    if (rc) return rc;
    int *cedge2 = NULL;
    if (tout) {
        memset(tout, 0, sizeof *tout);
        cedge2 = recycle_alloc(2 * ((size_t)nc + 1) * sizeof(int), &reused[4]);
        if (!cedge2) {
            mesh_free(out);
            return geom_fail(GEOM_ENOMEM, "out of memory");
        }
    }
    Stencil st;
    stencil_init(&st);
    const long page = sysconf(_SC_PAGESIZE) > 0 ? sysconf(_SC_PAGESIZE) : 4096;
    Region regions[DS_NREGION] = {
        { out->xyz, 3 * (size_t)nc * sizeof(double), page },
        { out->fstart, ((size_t)out->nf + 1) * sizeof(int), page },
        { out->fv, (size_t)onc * sizeof(int), page },
        { out->vpart, out->vpart ? (size_t)nc * sizeof(int) : 0, page },
        { cedge2, cedge2 ? 2 * (size_t)nc * sizeof(int) : 0, page },
    };
    for (int r = 0; r < DS_NREGION; r++)
        if (reused[r]) regions[r].bytes = 0;

    int nj = nc >= THREAD_MIN_CORNERS ? step_threads : 1;
    DsJob job[DS_MAX_THREADS];
    for (int k = 0, f = 0; k < nj; k++) {
        /* cut the faces where the corners reach the next share */
        long long goal = (long long)nc * (k + 1) / nj;
        int lo = f, hi = nf;
        while (lo < hi) {
            int mid = lo + (hi - lo) / 2;
            if (in->fstart[mid] < goal) lo = mid + 1; else hi = mid;
        }
        if (k == nj - 1) lo = nf;
        job[k] = (DsJob){ in, t, out, cedge2, &st, f, lo,
                          (int)((long long)ne * k / nj), (int)((long long)ne * (k + 1) / nj),
                          (int)((long long)(nv + 1) * k / nj), (int)((long long)(nv + 1) * (k + 1) / nj),
                          k, nj, 0, regions };
        f = lo;
    }
    /* two rounds, each joined before the next: first every share maps its slice of the
     * output, then every share computes */
    for (int round = 0; round < 2; round++) {
        if (interrupt_pending()) break;   /* Ctrl-C: dropped below */
        for (int k = 0; k < nj; k++) job[k].round = round;
        pthread_t th[DS_MAX_THREADS];
        int started[DS_MAX_THREADS] = {0};
        for (int k = 1; k < nj; k++) started[k] = pthread_create(&th[k], NULL, ds_thread, &job[k]) == 0;
        ds_share(&job[0]);
        for (int k = 1; k < nj; k++) {
            if (started[k]) pthread_join(th[k], NULL);
            else ds_share(&job[k]);
        }
    }
    if (interrupt_pending()) {   /* a share stopped early on Ctrl-C: nothing half-made is kept */
        mesh_free(out);
        recycle_free(cedge2);
        return geom_fail(GEOM_EINTR, "interrupted");
    }
    if (tout) {
        tout->nv = nc;
        tout->nf = out->nf;
        tout->nc = (int)onc;
        tout->ne = 4 * ne;
        tout->cedge = cedge2;
        tout->refined = 1;
        tout->rf_nf = nf;
        tout->rf_ne = ne;
        tout->rf_nc = nc;
    }
    return GEOM_OK;
}

int doosabin_step(const Mesh *in, const Topology *t, Mesh *out)
{
    return doosabin_refine(in, t, out, NULL);
}

/* ----- the scheme's entry (subdiv.h) ---------------------------------------------------- */

/* A vertex of valence 2 (the ring of a null solid alone, a pillow read from a file) gives a
 * two-sided V-face. It bounds nothing: without it its two neighbours share the edge it
 * stood on, so the mesh stays a closed oriented manifold with the same Euler
 * characteristic (one edge and one face fewer), and every face has 3 corners or more. */
static int has_valence_two(const Topology *t)
{
    for (int v = 0; v < t->nv; v++)
        if (TOPO_VALENCE(t, v) == 2) return 1;
    return 0;
}

static int drop_two_sided_faces(Mesh *m)
{
    int nf = 0, used = 0, before = m->nf;
    for (int f = 0; f < m->nf; f++) {
        int s = m->fstart[f], d = m->fstart[f + 1] - s;
        if (d < 3) continue;
        memmove(m->fv + used, m->fv + s, sizeof(int) * (size_t)d);
        m->fstart[nf++] = used;
        used += d;
    }
    m->fstart[nf] = used;
    m->nf = nf;
    return nf != before;
}


/* V' = C, E' = 4E, F' = F + E + V, C' = 2C + 4E; each two-sided V-face left out takes one
 * face, one edge (its two sides become one) and its two corners; no new vertex has valence
 * 2 (4, or 3 beside a face left out). */
static SubdivCounts ds_counts(SubdivCounts k)
{
    return (SubdivCounts){ k.nc, 4 * k.ne - k.nv2, k.nf + k.ne + k.nv - k.nv2,
                           2 * k.nc + 4 * k.ne - 2 * k.nv2, 0 };
}

/* A step as mesh_subdivide takes it: two-sided V-faces left out, at every level, so that two
 * steps give what one step twice gives; the tables carried over no longer fit then, and are
 * left for mesh_subdivide to build. Two-sided V-faces come only from vertices of valence 2,
 * which a step never makes (its vertices have valence 4), so only a table set built from a
 * mesh can have them. */
static int ds_scheme_step(const Mesh *in, const Topology *t, Mesh *out, Topology *tout)
{
    const int may_drop = !t->refined && has_valence_two(t);
    int rc = doosabin_refine(in, t, out, tout);
    if (!rc && may_drop && drop_two_sided_faces(out) && tout) topology_free(tout);
    return rc;
}

const SubdivScheme subdiv_scheme_doo_sabin = { "doo-sabin", ds_counts, ds_scheme_step };
