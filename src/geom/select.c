/* select.c — the faces of a part between two of its rings (select.h). */
#include "geom/select.h"

#include <stdlib.h>

/* The position `pos` of a ring of n vertices as an index 0..n-1 (negative counts from the
 * end), or -1 when the ring has no such position. */
static int ring_index(int pos, int n)
{
    if (pos < 0) pos += n;
    return pos >= 0 && pos < n ? pos : -1;
}

/* Marks in take[] the vertices ring g contributes to the span; GEOM_EINVAL when the span's
 * positions are not on it. */
static int take_ring(const Model *m, const Ring *g, const RingSpan *sp, unsigned char *take)
{
    if (sp->all_positions) {
        for (int i = 0; i < g->n; i++) take[g->v[i]] = 1;
        return GEOM_OK;
    }
    int a = ring_index(sp->from, g->n), b = ring_index(sp->to, g->n);
    if (a < 0 || b < 0)
        return geom_fail(GEOM_EINVAL, "ring %d of part %s has %d vertices: no position %d",
                         g->seq, m->parts[sp->part].name, g->n, a < 0 ? sp->from : sp->to);
    for (int i = a;; i = (i + 1) % g->n) {
        take[g->v[i]] = 1;
        if (i == b) break;
    }
    return GEOM_OK;
}

int model_faces_between_rings(const Model *m, const RingSpan *sp, int **faces, int *count)
{
    *faces = NULL;
    *count = 0;
    if (sp->part < 0 || sp->part >= m->nparts)
        return geom_fail(GEOM_EINVAL, "no part %d (the solid has %d)", sp->part, m->nparts);
    const char *name = m->parts[sp->part].name;
    if (sp->first < 0 || sp->first > sp->last)
        return geom_fail(GEOM_EINVAL, "rings %d to %d of part %s: the first must be 0 or more and no more than the last",
                         sp->first, sp->last, name);
    int has_first = 0, has_last = 0;
    for (int r = 0; r < m->nrings; r++) {
        const Ring *g = &m->rings[r];
        if (g->role == RING_JOINT || g->owner != sp->part) continue;
        has_first |= g->seq == sp->first;
        has_last |= g->seq == sp->last;
    }
    if (!has_first || !has_last)
        return geom_fail(GEOM_EINVAL, "part %s has no ring %d", name, has_first ? sp->last : sp->first);

    const Mesh *me = &m->mesh;
    unsigned char *take = calloc((size_t)me->nv + 1, 1);
    if (!take) return GEOM_ENOMEM;
    int rc = GEOM_OK;
    for (int r = 0; r < m->nrings && !rc; r++) {
        const Ring *g = &m->rings[r];
        if (g->role != RING_JOINT && g->owner == sp->part && g->seq >= sp->first && g->seq <= sp->last)
            rc = take_ring(m, g, sp, take);
    }
    int n = 0;
    int *out = NULL;
    if (!rc) {
        out = malloc(((size_t)me->nf + 1) * sizeof(int));
        if (!out) rc = GEOM_ENOMEM;
    }
    for (int f = 0; !rc && f < me->nf; f++) {
        const int *fv = MESH_FACE(me, f);
        int all = 1;
        for (int k = 0; k < MESH_DEGREE(me, f) && all; k++) all = take[fv[k]];
        if (all) out[n++] = f;
    }
    free(take);
    if (rc || n == 0) {
        free(out);
        return rc;
    }
    *faces = out;
    *count = n;
    return GEOM_OK;
}
