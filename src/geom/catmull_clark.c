/* catmull_clark.c — the Catmull–Clark scheme (for comparison with Doo–Sabin): its step over
 * flat arrays and its entry in the scheme table (subdiv.h). The output's tables are built
 * afresh by the driver (topology_build), since the step does not derive them. */
#include "geom/catmull_clark.h"
#include "geom/subdiv.h"

#include <string.h>

int catmull_clark_step(const Mesh *in, const Topology *t, Mesh *out)
{
    const int nv = in->nv, nf = in->nf, nc = t->nc, ne = t->ne;
    const long long onv = (long long)nv + ne + nf;
    int rc = subdiv_alloc_mesh(out, onv, nc, 4LL * nc, in->vpart != NULL, NULL);
    if (rc) return rc;
    const int *fs = in->fstart, *fv = in->fv, *cedge = t->cedge;
    const double *xyz = in->xyz;
    double *vp = out->xyz, *ep = out->xyz + 3 * (size_t)nv, *fp = out->xyz + 3 * ((size_t)nv + ne);
    memset(out->xyz, 0, 3 * (size_t)(nv + ne) * sizeof(double));

    /* vertex slots first gather sum(face points) + sum(edge neighbours) */
    for (int f = 0; f < nf; f++) {
        const int base = fs[f], n = fs[f + 1] - base;
        double c[3] = {0, 0, 0};
        for (int i = 0; i < n; i++)
            for (int k = 0; k < 3; k++) c[k] += xyz[3 * (size_t)fv[base + i] + k];
        for (int k = 0; k < 3; k++) fp[3 * (size_t)f + k] = c[k] /= n;
        for (int i = 0; i < n; i++) {
            const int a = fv[base + i], b = fv[base + (i + 1 < n ? i + 1 : 0)];
            const int e = cedge[base + i] >> 1;
            for (int k = 0; k < 3; k++) {
                vp[3 * (size_t)a + k] += c[k] + xyz[3 * (size_t)b + k];
                ep[3 * (size_t)e + k] += 0.25 * (xyz[3 * (size_t)a + k] + c[k]);
            }
        }
    }
    /* v' = (n-2)/n v + (sum face points + sum neighbours) / n^2 */
    for (int v = 0; v < nv; v++) {
        const double n = TOPO_VALENCE(t, v);
        for (int k = 0; k < 3; k++)
            vp[3 * (size_t)v + k] = (n - 2) / n * xyz[3 * (size_t)v + k] + vp[3 * (size_t)v + k] / (n * n);
    }
    int *ofv = out->fv;
    for (int f = 0; f < nf; f++) {
        const int base = fs[f], n = fs[f + 1] - base;
        for (int i = 0; i < n; i++) {
            const int c = base + i, p = i ? c - 1 : base + n - 1;
            out->fstart[c] = 4 * c;
            ofv[4 * c] = fv[c];
            ofv[4 * c + 1] = nv + (cedge[c] >> 1);
            ofv[4 * c + 2] = nv + ne + f;
            ofv[4 * c + 3] = nv + (cedge[p] >> 1);
        }
    }
    out->fstart[nc] = 4 * nc;
    if (out->vpart) {
        int *ovp = out->vpart;
        memcpy(ovp, in->vpart, (size_t)nv * sizeof(int));
        for (int e = 0; e < ne; e++) ovp[nv + e] = in->vpart[t->ev[2 * e]];
        for (int f = 0; f < nf; f++) ovp[nv + ne + f] = in->vpart[fv[fs[f]]];
    }
    return GEOM_OK;
}


/* ----- the scheme's entry (subdiv.h) ---------------------------------------------------- */

static SubdivCounts cc_counts(SubdivCounts k)
{
    /* a vertex of valence 2 keeps it (its two faces become two quads each) */
    return (SubdivCounts){ k.nv + k.ne + k.nf, 2 * k.ne + k.nc, k.nc, 4 * k.nc, k.nv2 };
}

/* The output's tables are not derived: tout stays zeroed, for mesh_subdivide to build. */
static int cc_scheme_step(const Mesh *in, const Topology *t, Mesh *out, Topology *tout)
{
    if (tout) memset(tout, 0, sizeof *tout);
    return catmull_clark_step(in, t, out);
}

const SubdivScheme subdiv_scheme_catmull_clark = { "catmull-clark", cc_counts, cc_scheme_step };
