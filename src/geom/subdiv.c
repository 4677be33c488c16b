/* subdiv.c — the levels of a subdivision: mesh_subdivide checks the mesh once, counts every
 * level's faces through its scheme's counts (subdiv.h) before allocating anything, then runs
 * the scheme's step level after level, handing each step's output tables to the next (or
 * building them when a step gives none). Nothing here knows a particular scheme: those are
 * the entries of the table (subdiv_schemes.c). Also the helpers every step shares. */
#include "geom/subdiv.h"
#include "geom/recycle.h"
#include "base/interrupt.h"

#include <limits.h>
#include <string.h>

/* ----- memory accounting for the benchmark -------------------------------------------- */

static _Thread_local long long peak_bytes;

long long subdivide_peak_bytes(void) { return peak_bytes; }

static long long topo_bytes(const Topology *t)
{
    if (!t || !t->cedge) return 0;
    long long n = t->refined ? 2LL * t->rf_nc : 2LL * t->nc + t->nv + 1;
    if (t->vfan) n += t->nc + 6LL * t->ne;
    return n * (long long)sizeof(int);
}

/* ----- what every step shares ---------------------------------------------------------- */

int subdiv_alloc_mesh(Mesh *m, long long nv, long long nf, long long nc, int parts,
                      int reused[4])
{
    int r[4] = {0, 0, 0, 0};
    memset(m, 0, sizeof *m);
    if (reused) memset(reused, 0, 4 * sizeof *reused);
    if (nv > INT_MAX || nf >= INT_MAX || nc > INT_MAX)
        return geom_fail(GEOM_ETOOBIG, "%lld faces / %lld corners exceed the index range", nf, nc);
    m->xyz = recycle_alloc((size_t)(3 * nv + 1) * sizeof(double), &r[0]);
    m->fstart = recycle_alloc((size_t)(nf + 1) * sizeof(int), &r[1]);
    m->fv = recycle_alloc((size_t)(nc + 1) * sizeof(int), &r[2]);
    m->vpart = parts ? recycle_alloc((size_t)(nv + 1) * sizeof(int), &r[3]) : NULL;
    if (reused) memcpy(reused, r, sizeof r);
    if (!m->xyz || !m->fstart || !m->fv || (parts && !m->vpart)) {
        mesh_free(m);
        return geom_fail(GEOM_ENOMEM, "out of memory for %lld faces", nf);
    }
    m->nv = (int)nv;
    m->nf = (int)nf;
    return GEOM_OK;
}

/* ----- several levels ------------------------------------------------------------------ */

/* Counts after each level; returns 0, or -1 when faces pass cap or corners pass cmax. */
static int count_levels(const Mesh *in, const Topology *t, int levels, const SubdivScheme *sc,
                        long long cap, long long cmax, long long *faces)
{
    SubdivCounts k = { in->nv, t->ne, in->nf, t->nc, 0 };
    for (int v = 0; v < t->nv; v++) k.nv2 += TOPO_VALENCE(t, v) == 2;
    *faces = k.nf;
    for (int l = 0; l < levels; l++) {
        k = sc->counts(k);
        if (k.nf > cap || k.nc > cmax) return -1;
    }
    *faces = k.nf;
    return 0;
}

long long subdivide_face_count(const Mesh *in, const Topology *t, int levels, int scheme,
                               long long cap)
{
    const SubdivScheme *sc = subdiv_scheme(scheme);
    long long f;
    if (!sc) return -1;
    if (cap > LLONG_MAX / 64) cap = LLONG_MAX / 64;
    return count_levels(in, t, levels, sc, cap, LLONG_MAX / 32, &f) ? -1 : f;
}

int mesh_subdivide(const Mesh *in, int levels, int scheme, long long max_faces, Mesh *out)
{
    if (!out) return geom_fail(GEOM_EINVAL, "no output mesh");
    memset(out, 0, sizeof *out);
    if (!in) return geom_fail(GEOM_EINVAL, "no input mesh");
    if (levels < 0) return geom_fail(GEOM_EINVAL, "levels must be >= 0, not %d", levels);
    const SubdivScheme *sc = subdiv_scheme(scheme);
    if (!sc)
        return geom_fail(GEOM_EINVAL, "unknown scheme %d", scheme);
    if (max_faces < 0) max_faces = 0;
    peak_bytes = 0;

    Topology t;
    int rc = topology_build(in, &t);
    if (rc) return rc;
    long long faces = subdivide_face_count(in, &t, levels, scheme, max_faces);
    if (faces < 0) {
        long long want = subdivide_face_count(in, &t, levels, scheme, LLONG_MAX);
        topology_free(&t);
        if (want < 0)
            return geom_fail(GEOM_ETOOBIG, "%d levels would make more faces than can be counted (limit %lld)", levels, max_faces);
        return geom_fail(GEOM_ETOOBIG, "%d levels would make %lld faces, over the limit of %lld", levels, want, max_faces);
    }
    /* indices are int: every level's corner count must fit */
    long long fits;
    if (count_levels(in, &t, levels, sc, INT_MAX - 1, INT_MAX - 1, &fits)) {
        topology_free(&t);
        return geom_fail(GEOM_ETOOBIG, "%d levels would make %lld faces, beyond the kernel's index range", levels, faces);
    }
    if (levels == 0) {
        topology_free(&t);
        return mesh_copy(in, out);
    }

    Mesh cur = *in;      /* borrowed at level 0, owned after */
    int owned = 0;
    long long held = topo_bytes(&t);
    for (int l = 0; l < levels; l++) {
        if (interrupt_pending()) { rc = geom_fail(GEOM_EINTR, "interrupted"); break; }
        const int last = l == levels - 1;
        Mesh next;
        Topology tn = {0};
        rc = sc->step(&cur, &t, &next, last ? NULL : &tn);
        if (!rc) {
            long long now = held + (long long)mesh_bytes(&next) + topo_bytes(&tn);
            if (now > peak_bytes) peak_bytes = now;
        }
        topology_free(&t);
        if (owned) mesh_free(&cur);
        if (rc) return rc;
        cur = next;
        owned = 1;
        /* a step that does not derive its output's tables leaves them to be built */
        if (!last && !tn.cedge) {
            topology_free(&tn);
            rc = topology_build(&cur, &tn);
            if (rc) { mesh_free(&cur); return rc; }
        }
        t = tn;
        held = (long long)mesh_bytes(&cur) + topo_bytes(&t);
        if (held > peak_bytes) peak_bytes = held;
    }
    topology_free(&t);
    if (rc) { if (owned) mesh_free(&cur); return rc; }
    *out = cur;
    return GEOM_OK;
}

/* ----- the table ------------------------------------------------------------------------ */

const SubdivScheme *subdiv_scheme(int index)
{
    return index >= 0 && index < subdiv_nschemes ? subdiv_schemes[index] : NULL;
}

int subdiv_scheme_find(const char *name)
{
    for (int i = 0; name && i < subdiv_nschemes; i++)
        if (strcmp(subdiv_schemes[i]->name, name) == 0) return i;
    return -1;
}
