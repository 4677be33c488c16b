/* skin.c — skinning plates into one part: winding and twist alignment of the plates, bands
 * of quads (equal sizes) or of quads and triangles matched by arc length (different sizes),
 * end caps named "start" and "end", and the rings the plates leave. */
#include "geom/skin.h"
#include "geom/measure.h"
#include "geom/vec3.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FRACTION_TOL 1e-9

/* Arc-length fractions of a loop of points in walk order ord[0..n-1]: f[0] = 0. */
static void loop_fractions(const double *xyz, const int *ord, int n, double *f)
{
    double total = 0;
    f[0] = 0;
    for (int k = 1; k < n; k++) {
        total += v3_dist(xyz + 3 * ord[k - 1], xyz + 3 * ord[k]);
        f[k] = total;
    }
    total += v3_dist(xyz + 3 * ord[n - 1], xyz + 3 * ord[0]);
    for (int k = 1; k < n; k++) f[k] = total > 0 ? f[k] / total : (double)k / n;
}

/* The point at arc fraction t of a walked loop, relative to centre c. *k is where to start
 * looking (and is left at the segment found), so increasing fractions scan the loop once. */
static void point_at_fraction(const Plate *p, const int *ord, const double *f, double t,
                              const double c[3], double out[3], int *at)
{
    int n = p->n, k = *at;
    while (k + 1 < n && f[k + 1] <= t) k++;
    *at = k;
    double f1 = k + 1 < n ? f[k + 1] : 1.0, s = f1 > f[k] ? (t - f[k]) / (f1 - f[k]) : 0;
    const double *a = p->xyz + 3 * ord[k], *b = p->xyz + 3 * ord[(k + 1) % n];
    double d[3];
    v3_sub(d, b, a);
    v3_axpy(out, a, s, d);
    v3_sub(out, out, c);
}

static void walk_order(int n, int start, int reversed, int *ord)
{
    for (int k = 0; k < n; k++) ord[k] = reversed ? ((start - k) % n + n) % n : (start + k) % n;
}

/* The start of plate cur (walked reversed or not) that best matches the walked plate prev. */
static int best_start(const Plate *prev, const int *prev_ord, const Plate *cur, int reversed,
                      int *ord, double *f, double *fprev)
{
    int n = cur->n, best = 0;
    double best_cost = INFINITY;
    loop_fractions(prev->xyz, prev_ord, prev->n, fprev);
    for (int s = 0; s < n; s++) {
        walk_order(n, s, reversed, ord);
        double cost = 0;
        if (n == prev->n) {
            for (int k = 0; k < n; k++) {
                double a[3], b[3];
                v3_sub(a, cur->xyz + 3 * ord[k], cur->center);
                v3_sub(b, prev->xyz + 3 * prev_ord[k], prev->center);
                cost += v3_dist2(a, b);
            }
        } else {
            loop_fractions(cur->xyz, ord, n, f);
            int at = 0;
            for (int k = 0; k < n; k++) {
                double a[3], b[3];
                v3_sub(a, cur->xyz + 3 * ord[k], cur->center);
                point_at_fraction(prev, prev_ord, fprev, f[k], prev->center, b, &at);
                cost += v3_dist2(a, b);
            }
        }
        if (cost < best_cost) best_cost = cost, best = s;
    }
    walk_order(n, best, reversed, ord);
    return best;
}

/* Whether b's points are a's (in any order and start), so that the band between them
 * would be flat faces of no area. */
static int same_points(const Plate *a, const Plate *b)
{
    if (a->n != b->n) return 0;
    for (int i = 0; i < b->n; i++) {
        int found = 0;
        for (int j = 0; j < a->n && !found; j++)
            found = a->xyz[3 * j] == b->xyz[3 * i] && a->xyz[3 * j + 1] == b->xyz[3 * i + 1] &&
                    a->xyz[3 * j + 2] == b->xyz[3 * i + 2];
        if (!found) return 0;
    }
    return 1;
}

static char *copy_name(const char *s)
{
    size_t n = strlen(s) + 1;
    char *p = malloc(n);
    if (p) memcpy(p, s, n);
    return p;
}

int skin(const Plate *const *plates, int np, const char *name, int caps, int align, Model *out)
{
    memset(out, 0, sizeof *out);
    if (np < 2) return geom_fail(GEOM_EINVAL, "PLATES needs at least 2 plates, got %d", np);
    if (!name) name = "part";
    int nv = 0, maxn = 0;
    for (int i = 0; i < np; i++) {
        if (!plates[i] || plates[i]->n < 3 || !plates[i]->xyz) return geom_fail(GEOM_EINVAL, "plate %d is not a plate", i);
        char who[40];
        snprintf(who, sizeof who, "plate %d", i);
        int bad = plate_check_points(who, plates[i]->xyz, plates[i]->n);
        if (bad) return bad;
        if (!v3_finite(plates[i]->center)) return geom_fail(GEOM_EINVAL, "plate %d has a non-finite centroid", i);
        nv += plates[i]->n;
        if (plates[i]->n > maxn) maxn = plates[i]->n;
        if (i > 0 && same_points(plates[i - 1], plates[i]))
            return geom_fail(GEOM_EINVAL, "plates %d and %d are the same points; a band between "
                             "them would enclose nothing", i - 1, i);
    }
    int rc = GEOM_OK;
    int **ord = calloc((size_t)np, sizeof(int *));
    int *base = malloc(sizeof(int) * (size_t)np);
    double *f = malloc(sizeof(double) * (size_t)maxn), *fprev = malloc(sizeof(double) * (size_t)maxn);
    Model m = {0};
    if (!ord || !base || !f || !fprev) goto nomem;
    for (int i = 0; i < np; i++) {
        base[i] = i ? base[i - 1] + plates[i - 1]->n : 0;
        if (!(ord[i] = malloc(sizeof(int) * (size_t)plates[i]->n))) goto nomem;
    }

    /* Winding: the skin direction at plate i is the chord through its neighbours' centroids. */
    int flip = 0;
    for (int i = 0; i < np; i++) {
        const Plate *p = plates[i];
        double t[3], nrm[3];
        v3_sub(t, plates[i + 1 < np ? i + 1 : i]->center, plates[i > 0 ? i - 1 : i]->center);
        if (v3_len(t) == 0) v3_sub(t, plates[np - 1]->center, plates[0]->center);
        plate_normal(p, nrm);
        int backward = v3_dot(nrm, t) < 0;
        if (!align) {
            if (i == 0) flip = backward;
            walk_order(p->n, 0, 0, ord[i]);
        } else if (i == 0) {
            walk_order(p->n, 0, backward, ord[i]);
        } else {
            best_start(plates[i - 1], ord[i - 1], p, backward, ord[i], f, fprev);
        }
    }

    /* Count faces: a band between loops of sizes a and b has a + b - q faces, q its quads. */
    int nf = 0, nfv = 0;
    for (int pass = 0; pass < 2; pass++) {
        if (pass == 1) {
            int extra = caps ? plates[0]->n + plates[np - 1]->n : 0;
            m.mesh.fstart = malloc(sizeof(int) * (size_t)(nf + (caps ? 2 : 0) + 1));
            m.mesh.fv = malloc(sizeof(int) * (size_t)(nfv + extra));
            if (!m.mesh.fstart || !m.mesh.fv) goto nomem;
            nf = nfv = 0;
        }
        int *fs = m.mesh.fstart, *fv = m.mesh.fv;
#define EMIT(deg, ...) do { \
            int v_[] = {__VA_ARGS__}; \
            if (pass) { fs[nf] = nfv; for (int q_ = 0; q_ < (deg); q_++) fv[nfv + q_] = v_[flip ? (deg) - 1 - q_ : q_]; } \
            nf++; nfv += (deg); \
        } while (0)
        for (int i = 0; i + 1 < np; i++) {
            int na = plates[i]->n, nb = plates[i + 1]->n;
            const int *oa = ord[i], *ob = ord[i + 1];
            int ba = base[i], bb = base[i + 1];
            if (na == nb) {
                for (int k = 0; k < na; k++)
                    EMIT(4, ba + oa[k], ba + oa[(k + 1) % na], bb + ob[(k + 1) % na], bb + ob[k]);
                continue;
            }
            double *fa = f, *fb = fprev;
            loop_fractions(plates[i]->xyz, oa, na, fa);
            loop_fractions(plates[i + 1]->xyz, ob, nb, fb);
            int a = 0, b = 0;
            while (a < na || b < nb) {
                double ta = a + 1 < na ? fa[a + 1] : 1.0, tb = b + 1 < nb ? fb[b + 1] : 1.0;
                int a0 = ba + oa[a % na], a1 = ba + oa[(a + 1) % na];
                int b0 = bb + ob[b % nb], b1 = bb + ob[(b + 1) % nb];
                if (a < na && b < nb && fabs(ta - tb) <= FRACTION_TOL) {
                    EMIT(4, a0, a1, b1, b0);
                    a++, b++;
                } else if (b >= nb || (a < na && ta < tb)) {
                    EMIT(3, a0, a1, b0);
                    a++;
                } else {
                    EMIT(3, a0, b1, b0);
                    b++;
                }
            }
        }
        if (caps && pass) {
            int n0 = plates[0]->n, nl = plates[np - 1]->n;
            fs[nf] = nfv;
            for (int k = 0; k < n0; k++) fv[nfv++] = base[0] + ord[0][flip ? k : n0 - 1 - k];
            nf++;
            fs[nf] = nfv;
            for (int k = 0; k < nl; k++) fv[nfv++] = base[np - 1] + ord[np - 1][flip ? nl - 1 - k : k];
            nf++;
        }
#undef EMIT
        if (pass) fs[nf] = nfv;
    }
    m.mesh.nf = nf;
    m.mesh.nv = nv;
    m.mesh.xyz = malloc(sizeof(double) * 3 * (size_t)nv);
    m.mesh.vpart = calloc((size_t)nv, sizeof(int));
    m.rest = malloc(sizeof(double) * 3 * (size_t)nv);
    if (!m.mesh.xyz || !m.mesh.vpart || !m.rest) goto nomem;
    for (int i = 0; i < np; i++)
        memcpy(m.mesh.xyz + 3 * base[i], plates[i]->xyz, sizeof(double) * 3 * (size_t)plates[i]->n);
    memcpy(m.rest, m.mesh.xyz, sizeof(double) * 3 * (size_t)nv);

    if (caps && mesh_volume(&m.mesh) < 0) {
        /* Plates that fold back on themselves can still leave the solid inside out. */
        for (int fi = 0; fi < m.mesh.nf; fi++) {
            int *v = MESH_FACE(&m.mesh, fi), d = MESH_DEGREE(&m.mesh, fi);
            for (int a = 1, b = d - 1; a < b; a++, b--) { int t = v[a]; v[a] = v[b]; v[b] = t; }
        }
    }

    if (!(m.parts = calloc(1, sizeof(Part)))) goto nomem;
    m.nparts = 1;
    m.parts[0].joint = -1;
    if (!(m.parts[0].name = copy_name(name))) goto nomem;
    if (!(m.rings = calloc((size_t)np, sizeof(Ring)))) goto nomem;
    m.nrings = np;
    for (int i = 0; i < np; i++) {
        Ring *r = &m.rings[i];
        r->role = plates[i]->control ? RING_CONTROL : RING_PLATE;
        r->owner = 0;
        r->seq = i;
        r->n = plates[i]->n;
        if (!(r->v = malloc(sizeof(int) * (size_t)r->n))) goto nomem;
        for (int k = 0; k < r->n; k++) r->v[k] = base[i] + k;
    }
    if (caps) {
        if (!(m.named = calloc(2, sizeof(NamedFace)))) goto nomem;
        m.nnamed = 2;
        m.named[0].face = nf - 2;
        m.named[1].face = nf - 1;
        if (!(m.named[0].name = copy_name("start")) || !(m.named[1].name = copy_name("end"))) goto nomem;
    }
    *out = m;
    goto done;
nomem:
    model_free(&m);
    rc = geom_fail(GEOM_ENOMEM, "out of memory");
done:
    if (ord) for (int i = 0; i < np; i++) free(ord[i]);
    free(ord);
    free(base);
    free(f);
    free(fprev);
    return rc;
}
