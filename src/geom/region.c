/* region.c — holding the volume of each joint region while posing (pose.h "joint regions"):
 * the regions cut at level 0 and the zones of the level-K surface, the one-factor solve of
 * the control plates' scale, and the regions kept between calls for the last model posed. */
#include "geom/region.h"
#include "geom/doosabin.h"
#include "geom/measure.h"
#include "geom/plate.h"
#include "geom/pose.h"
#include "geom/subdiv.h"
#include "geom/topology.h"
#include "geom/vec3.h"
#include "base/interrupt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ----- joint regions ------------------------------------------------------------------- */

typedef struct Region {
    int ring_a, ring_b;        /* R_A and R_B (as at level 0) */
    int cut_a, cut_b;          /* the rings the region is cut at (one further at level > 0) */
    int level;
    int nctrl; int *ctrl;      /* the control rings serving the joint */
    Mesh mesh;                 /* the closed region, caps included (model_region) */
    int *vmap;                 /* region vertex -> model vertex */
    /* level > 0: the zone of the joint in the region's level-K surface (see zone_build) */
    int zoned;
    int nzf, *zf;              /* the zone's faces */
    int nzb, *zb;              /* 3 per boundary edge: its level-K vertices a -> b and the
                                  zone across, sorted by that zone */
    double rest_volume;        /* the zone's closed volume at rest */
    const double *gc;          /* the rigid groups' cap centres (group_centres) */
    /* level > 0, kept stencils (region_fast_build): lv[0] is `mesh`, lv[k] its level-k
     * refinement made once at rest, so a pose rewrites only the positions, level by level,
     * by the Doo-Sabin face stencil; lv[level] is the surface measured. fast 0: every
     * surface is a new mesh_subdivide. */
    int fast;
    Mesh *lv;                  /* level + 1 meshes; lv[0] shares `mesh`'s arrays */
    double *s1, *ds;           /* 3 * lv[level].nv each: the solve's scratch */
    double w[153];             /* Doo-Sabin weights of degrees 3..16, n(n-1)/2 + k */
} Region;

static void region_free(Region *R)
{
    for (int k = 1; R->lv && k <= R->level; k++) mesh_free(&R->lv[k]);
    free(R->lv); free(R->s1); free(R->ds);
    free(R->ctrl);
    free(R->vmap);
    free(R->zf);
    free(R->zb);
    mesh_free(&R->mesh);
    memset(R, 0, sizeof *R);
}

/* One side of joint j, the connection ring conn in its part: the ring just beyond the
 * farthest control plate serving j counting away from j (the far end ring without one),
 * and the ring one further for level > 0 (when the part has one). A side ring (not an end
 * ring of its part) is its own end. The side's control plates are appended to ctrl. */
static void side_end(const Model *m, const Layout *L, int j, int conn, int *end, int *cut,
                     int *ctrl, int *nctrl)
{
    int p = m->rings[conn].owner, n = part_count(L, p);
    const int *list = L->plist + L->pstart[p];
    int at = L->pos[conn];
    if (!is_end_ring(m, L, conn)) {
        *end = *cut = conn;
        return;
    }
    int away = at == 0 ? 1 : -1, maxs = away > 0 ? n - 1 - at : at, far = -1;
    for (int s = 0; s <= maxs; s++) {
        int r = list[at + away * s];
        if (m->rings[r].role == RING_CONTROL && L->serves[r] == j) {
            far = s;
            ctrl[(*nctrl)++] = r;
        }
    }
    int steps = far >= 0 ? (far + 1 < maxs ? far + 1 : maxs) : maxs;
    *end = list[at + away * steps];
    *cut = list[at + away * (steps < maxs ? steps + 1 : steps)];
}

/* model_region on the faces whose vertices all lie on the region's rings: the same region
 * when every region face has its vertices on rings (as skin and glue leave them), at the cost
 * of the region rather than of the solid. Anything else falls back to the whole solid. */
static int region_cut(const Model *m, const Layout *L, int j, Region *R)
{
    const Mesh *me = &m->mesh;
    const Joint *J = &m->joints[j];
    char *mark = calloc((size_t)me->nv + 1, 1);
    int *fstart = malloc(((size_t)me->nf + 1) * sizeof(int));
    int *fv = malloc(((size_t)(me->nf ? me->fstart[me->nf] : 0) + 1) * sizeof(int));
    int rc = -1;
    if (mark && fstart && fv) {
        int side[2][2] = {{J->parent_ring, R->cut_a}, {J->child_ring, R->cut_b}};
        for (int k = 0; k < 2; k++) {
            int p = m->rings[side[k][0]].owner, a = L->pos[side[k][0]], b = L->pos[side[k][1]];
            if (a > b) { int t = a; a = b; b = t; }
            for (int q = a; q <= b; q++) {
                /* a side ring (pos -1) is its own end: mark just that ring */
                const Ring *g = &m->rings[q < 0 ? side[k][0] : L->plist[L->pstart[p] + q]];
                for (int i = 0; i < g->n; i++) mark[g->v[i]] = 1;
            }
        }
        const Ring *g = &m->rings[J->ring];
        for (int i = 0; i < g->n; i++) mark[g->v[i]] = 1;
        int nf = 0, w = 0;
        for (int f = 0; f < me->nf; f++) {
            const int *v = MESH_FACE(me, f);
            int d = MESH_DEGREE(me, f), in = 1;
            for (int i = 0; i < d && in; i++) in = mark[v[i]];
            if (!in) continue;
            fstart[nf++] = w;
            for (int i = 0; i < d; i++) fv[w++] = v[i];
        }
        fstart[nf] = w;
        Model sub = *m;
        sub.mesh.nf = nf;
        sub.mesh.fstart = fstart;
        sub.mesh.fv = fv;
        rc = model_region(&sub, R->cut_a, R->cut_b, &R->mesh, &R->vmap);
    }
    free(mark); free(fstart); free(fv);
    if (rc) rc = model_region(m, R->cut_a, R->cut_b, &R->mesh, &R->vmap);
    return rc;
}


/* ----- zones: the volume rule on the level-K surface ------------------------------------
 * Holding each capped region's level-K volume does not hold the whole surface's once two
 * regions share faces (the elbow's region reaches the shoulder's control plate), and a
 * region cannot be cut at rings where a branched part (the chest) has none. So at level
 * K > 0 the held quantity is a zone's: the level-K surface is split into disjoint zones, each
 * closed by caps fanned from the mean of the boundary it shares with each neighbour zone
 * (the same point from both sides, so the caps cancel), and the closed volumes of all zones
 * sum to the whole surface's volume in any pose.
 *
 * Labels. Every control vertex gets a zone: joint j's zone holds j's ring, on each side the
 * rings from the connection ring to R_A / R_B (a side connection ring alone), and every
 * vertex sharing a face with j's ring, its connection rings or its control plates; joints
 * claim in index order, a vertex keeping its first claim. Every other vertex is in the rigid
 * zone of its part's joint (-2 - joint, -1 for the trunk). A level-K face is in the lowest
 * joint zone among its vertices' ancestors (subdivision hands each new vertex its corner's
 * label), else in the rigid zone of its vertices. Doo-Sabin's level-K faces in the lineage
 * of a control vertex, edge or face depend only on the faces around those control vertices,
 * and no rigid-zone vertex shares a face with a vertex that moves otherwise than its part,
 * so every rigid zone moves rigidly: its closed volume never changes. Holding each joint
 * zone's closed volume therefore holds the whole level-K surface's volume (for joints with
 * control plates; a joint without keeps none, as at level 0).
 *
 * The zone is measured on a region: the control faces with a vertex in the zone plus every
 * face sharing a vertex with those (the faces the zone's level-K faces depend on), its
 * boundary loops closed by flat caps (grown by another layer of faces while a boundary
 * touches itself), subdivided K times. */

/* What every zone of one pose shares: the labels, the control mesh's directed edges, the
 * rigid groups' cap centres at rest. */
typedef struct ZoneShared { int *label; DirEdge *e; double *gc_rest; } ZoneShared;

/* Marks with j every unclaimed vertex of ring r (label >= 0 is a claim). */
static void claim_ring(const Ring *g, int j, int *label)
{
    for (int i = 0; i < g->n; i++)
        if (label[g->v[i]] < 0) label[g->v[i]] = j;
}

/* The zone labels of every control vertex (see above); *out malloc'd. */
static int zone_labels(const Model *m, const Layout *L, int **out)
{
    const Mesh *me = &m->mesh;
    int nv = me->nv;
    int *label = malloc(sizeof(int) * ((size_t)nv + 1));
    char *moving = malloc((size_t)nv + 1);
    if (!label || !moving) { free(label); free(moving); return GEOM_ENOMEM; }
    for (int v = 0; v < nv; v++) {
        int q = me->vpart ? me->vpart[v] : 0;
        label[v] = q >= 0 ? -2 - (m->nparts ? m->parts[q].joint : -1) : -1;   /* joint rings: below */
    }
    for (int j = 0; j < m->njoints; j++) {
        const Joint *J = &m->joints[j];
        memset(moving, 0, (size_t)nv);
        const Ring *g = &m->rings[J->ring];
        for (int i = 0; i < g->n; i++) moving[g->v[i]] = 1;
        claim_ring(g, j, label);
        int conn[2] = {J->parent_part >= 0 ? J->parent_ring : -1, J->child_part >= 0 ? J->child_ring : -1};
        for (int k = 0; k < 2; k++) {
            if (conn[k] < 0) continue;
            const Ring *c = &m->rings[conn[k]];
            for (int i = 0; i < c->n; i++) moving[c->v[i]] = 1;
            claim_ring(c, j, label);
            if (!is_end_ring(m, L, conn[k])) continue;
            int ctrl[64], nctrl = 0, end, cut, p = c->owner;
            int *many = m->nrings > 64 ? malloc(sizeof(int) * (size_t)m->nrings) : ctrl;
            if (!many) { free(label); free(moving); return GEOM_ENOMEM; }
            side_end(m, L, j, conn[k], &end, &cut, many, &nctrl);
            for (int q = 0; q < nctrl; q++) {
                const Ring *cr = &m->rings[many[q]];
                for (int i = 0; i < cr->n; i++) moving[cr->v[i]] = 1;
            }
            if (many != ctrl) free(many);
            int a = L->pos[conn[k]], b = L->pos[end], step = a <= b ? 1 : -1;
            for (int q = a;; q += step) {
                claim_ring(&m->rings[L->plist[L->pstart[p] + q]], j, label);
                if (q == b) break;
            }
        }
        /* the faces touching a moving vertex: their vertices join the zone */
        for (int f = 0; f < me->nf; f++) {
            const int *v = MESH_FACE(me, f);
            int d = MESH_DEGREE(me, f), touch = 0;
            for (int i = 0; i < d && !touch; i++) touch = moving[v[i]];
            if (touch)
                for (int i = 0; i < d; i++)
                    if (label[v[i]] < 0) label[v[i]] = j;
        }
    }
    /* a joint ring vertex unclaimed (impossible: its joint claims it) would be -1: trunk */
    free(moving);
    *out = label;
    return GEOM_OK;
}

/* The zone of a level-K face from its vertices' labels. */
static int face_zone(const Mesh *s, int f)
{
    const int *v = MESH_FACE(s, f);
    int d = MESH_DEGREE(s, f), z = s->vpart[v[0]];
    for (int i = 0; i < d; i++) {
        int l = s->vpart[v[i]];
        if (l >= 0 && (z < 0 || l < z)) z = l;
    }
    return z;
}

/* The closed volume of the zone in the level-K surface s (R's zone tables). */
static double region_measure(const Region *R, const Mesh *s)
{
    if (!R->zoned) return mesh_volume(s);
    double vol = 0;
    for (int k = 0; k < R->nzf; k++) {
        int f = R->zf[k];
        const int *fv = MESH_FACE(s, f);
        int d = MESH_DEGREE(s, f);
        double c[3];
        face_centroid(s, f, c);
        for (int i = 0; i < d; i++) vol += v3_det(c, s->xyz + 3 * fv[i], s->xyz + 3 * fv[(i + 1) % d]);
    }
    /* the caps, per neighbour zone: a rigid zone's from its group's centre (it moves with
     * the group, so the rigid zone closed by it keeps its volume), a joint zone's from the
     * mean of both ends of the shared edges (the same point seen from either side) */
    for (int k0 = 0; k0 < R->nzb;) {
        int z = R->zb[3 * k0 + 2], k1 = k0;
        double c[3] = {0, 0, 0};
        while (k1 < R->nzb && R->zb[3 * k1 + 2] == z) k1++;
        if (z < 0) v3_copy(c, R->gc + 3 * (-2 - z + 1));
        else {
            for (int k = k0; k < k1; k++) {
                v3_add(c, c, s->xyz + 3 * R->zb[3 * k]);
                v3_add(c, c, s->xyz + 3 * R->zb[3 * k + 1]);
            }
            v3_scale(c, c, 0.5 / (k1 - k0));
        }
        for (int k = k0; k < k1; k++) vol += v3_det(c, s->xyz + 3 * R->zb[3 * k + 1], s->xyz + 3 * R->zb[3 * k]);
        k0 = k1;
    }
    return vol / 6;
}

/* The cap centre of every rigid group (index group + 1, group -1 the trunk): the mean of
 * the rest positions of its parts' vertices, carried by the group's motion when F is given
 * (NULL: at rest). 3 * (njoints + 1) doubles, malloc'd. */
static double *group_centres(const Model *m, const Frames *F)
{
    int ng = m->njoints + 1;
    double *c = calloc(3 * (size_t)ng, sizeof(double));
    int *n = calloc((size_t)ng, sizeof(int));
    if (!c || !n) { free(c); free(n); return NULL; }
    for (int v = 0; v < m->mesh.nv; v++) {
        int q = m->mesh.vpart ? m->mesh.vpart[v] : 0;
        if (q < 0) continue;
        int g = (m->nparts ? m->parts[q].joint : -1) + 1;
        v3_add(c + 3 * g, c + 3 * g, m->rest + 3 * v);
        n[g]++;
    }
    for (int g = 0; g < ng; g++) {
        if (n[g]) v3_scale(c + 3 * g, c + 3 * g, 1.0 / n[g]);
        if (F && g > 0) xform_point(&F->child[g - 1], c + 3 * g, c + 3 * g);
    }
    free(n);
    return c;
}

static int zb_cmp(const void *x, const void *y)
{
    const int *a = x, *b = y;
    if (a[2] != b[2]) return a[2] < b[2] ? -1 : 1;
    if (a[0] != b[0]) return a[0] < b[0] ? -1 : 1;
    return (a[1] > b[1]) - (a[1] < b[1]);
}

/* The capped region of faces `inreg` as R->mesh (labels in vpart) and R->vmap. Returns 1 if
 * a boundary touches itself (the caller grows the region), 0 done, < 0 out of memory. */
static int region_from_faces(const Model *m, const DirEdge *e, const char *inreg, const int *label, Region *R)
{
    const Mesh *me = &m->mesh;
    int nv = me->nv, ne = me->fstart[me->nf];
    int *next = malloc(sizeof(int) * ((size_t)nv + 1)), *newv = malloc(sizeof(int) * ((size_t)nv + 1));
    char *seen = calloc((size_t)nv + 1, 1);
    int rc = -1;
    if (!next || !newv || !seen) goto done;
    for (int v = 0; v < nv; v++) next[v] = -1, newv[v] = -1;
    int nf = 0, ncorner = 0, nb = 0;
    for (int f = 0; f < me->nf; f++) {
        if (!inreg[f]) continue;
        const int *v = MESH_FACE(me, f);
        int d = MESH_DEGREE(me, f);
        nf++, ncorner += d;
        for (int i = 0; i < d; i++) {
            int a = v[i], b = v[(i + 1) % d], g = dir_edge_face(e, ne, b, a);
            newv[a] = 0;
            if (g >= 0 && inreg[g]) continue;
            if (next[a] >= 0) { rc = 1; goto done; }     /* two boundary edges leave a */
            next[a] = b, nb++;
        }
    }
    int nloops = 0;
    for (int v = 0; v < nv; v++) {
        if (next[v] < 0 || seen[v]) continue;
        int len = 0;
        for (int w = v; !seen[w]; w = next[w]) {
            seen[w] = 1, len++;
            if (next[w] < 0) { rc = 1; goto done; }
        }
        if (len < 3) { rc = 1; goto done; }
        nloops++;
    }
    ncorner += nb;
    nf += nloops;
    int nverts = 0;
    for (int v = 0; v < nv; v++)
        if (newv[v] == 0) newv[v] = nverts++;
    Mesh *r = &R->mesh;
    r->xyz = malloc(sizeof(double) * 3 * ((size_t)nverts + 1));
    r->vpart = malloc(sizeof(int) * ((size_t)nverts + 1));
    r->fstart = malloc(sizeof(int) * ((size_t)nf + 1));
    r->fv = malloc(sizeof(int) * ((size_t)ncorner + 1));
    R->vmap = malloc(sizeof(int) * ((size_t)nverts + 1));
    if (!r->xyz || !r->vpart || !r->fstart || !r->fv || !R->vmap) goto done;
    r->nv = nverts, r->nf = nf;
    for (int v = 0; v < nv; v++)
        if (newv[v] >= 0) {
            int k = newv[v];
            R->vmap[k] = v;
            r->vpart[k] = label[v];
            v3_copy(r->xyz + 3 * k, me->xyz + 3 * v);
        }
    int at = 0, f2 = 0;
    for (int f = 0; f < me->nf; f++) {
        if (!inreg[f]) continue;
        r->fstart[f2++] = at;
        for (int i = 0; i < MESH_DEGREE(me, f); i++) r->fv[at++] = newv[MESH_FACE(me, f)[i]];
    }
    /* each loop's cap runs against the boundary: a -> next[a] becomes next[a] -> a */
    memset(seen, 0, (size_t)nv + 1);
    for (int v = 0; v < nv; v++) {
        if (next[v] < 0 || seen[v]) continue;
        int len = 0;
        for (int w = v; !seen[w]; w = next[w]) seen[w] = 1, len++;
        r->fstart[f2++] = at;
        /* the loop v, next v, ... reversed */
        int *loop = r->fv + at, k = 0;
        for (int w = v; k < len; w = next[w]) loop[len - 1 - k++] = newv[w];
        at += len;
    }
    r->fstart[f2] = at;
    rc = 0;
done:
    free(next); free(newv); free(seen);
    return rc;
}

/* The level-(k+1) positions of `in` (corner c's new point, subdiv.h) by the Doo-Sabin
 * face stencil, written as the kernel writes it (quads spelled out, the others by table). */
static void ds_positions(const Region *R, const Mesh *in, double *out)
{
    for (int f = 0; f < in->nf; f++) {
        int n = MESH_DEGREE(in, f);
        double big[256];
        const double *w = R->w + n * (n - 1) / 2;
        if (n > 16) { doosabin_weights(n, big); w = big; }
        doosabin_face_points(w, n, in->xyz, MESH_FACE(in, f), out + 3 * (size_t)in->fstart[f]);
    }
}

/* R->lv[level].xyz from R->mesh.xyz through the kept levels. */
static void region_refine(Region *R)
{
    for (int k = 0; k < R->level; k++) ds_positions(R, &R->lv[k], R->lv[k + 1].xyz);
}

/* Keeps the levels of R->mesh (at rest positions) for region_refine: each level the kernel's
 * own Doo-Sabin step of the one before, and the stencil's points checked against the
 * kernel's to rounding. Anything else (a face of more than 256 sides, no memory) leaves
 * R->fast 0 and posing subdivides afresh. */
static void region_fast_build(Region *R)
{
    int K = R->level, ok = 1;
    if (K < 1 || !(R->lv = calloc((size_t)K + 1, sizeof(Mesh)))) return;
    for (int n = 3; n <= 16; n++) doosabin_weights(n, R->w + n * (n - 1) / 2);
    R->lv[0] = R->mesh;
    for (int k = 0; k < K && ok; k++) {
        for (int f = 0; ok && f < R->lv[k].nf; f++)
            ok = MESH_DEGREE(&R->lv[k], f) >= 3 && MESH_DEGREE(&R->lv[k], f) <= 256;
        ok = ok && !mesh_subdivide(&R->lv[k], 1, SUBDIV_DOO_SABIN, GEOM_MAX_FACES, &R->lv[k + 1]);
        ok = ok && R->lv[k + 1].nv == R->lv[k].fstart[R->lv[k].nf];
    }
    const Mesh *t = &R->lv[K];
    if (ok) {
        ok = (R->s1 = malloc(sizeof(double) * 3 * ((size_t)t->nv + 1))) != NULL;
        ok = ok && (R->ds = malloc(sizeof(double) * 3 * ((size_t)t->nv + 1))) != NULL;
    }
    if (ok) {
        memcpy(R->s1, t->xyz, sizeof(double) * 3 * (size_t)t->nv);
        region_refine(R);
        double big = 0, err = 0;
        for (int i = 0; i < 3 * t->nv; i++) {
            big = fmax(big, fabs(R->s1[i]));
            err = fmax(err, fabs(t->xyz[i] - R->s1[i]));
        }
        ok = err <= 1e-12 * (1 + big);
        memcpy(t->xyz, R->s1, sizeof(double) * 3 * (size_t)t->nv);
    }
    if (!ok) {
        for (int k = 1; k <= K; k++) mesh_free(&R->lv[k]);
        free(R->lv); free(R->s1); free(R->ds);
        R->lv = NULL; R->s1 = R->ds = NULL;
        return;
    }
    R->fast = 1;
}

static void zone_shared_free(ZoneShared *Z)
{
    free(Z->label); free(Z->e); free(Z->gc_rest);
    memset(Z, 0, sizeof *Z);
}

static int zone_shared_build(const Model *m, const Layout *L, ZoneShared *Z)
{
    memset(Z, 0, sizeof *Z);
    if (zone_labels(m, L, &Z->label) || !(Z->e = dir_edges_build(&m->mesh, NULL)) || !(Z->gc_rest = group_centres(m, NULL))) {
        zone_shared_free(Z);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    return GEOM_OK;
}

static int zone_build(const Model *m, const Layout *L, int j, const ZoneShared *Z, Region *R)
{
    const Mesh *me = &m->mesh;
    const int *label = Z->label;
    const DirEdge *e = Z->e;
    const double *gc_rest = Z->gc_rest;
    int rc = GEOM_OK;
    char *inreg = NULL, *near = NULL;
    Mesh s = {0};
    (void)L;
    inreg = calloc((size_t)me->nf + 1, 1);
    near = calloc((size_t)me->nv + 1, 1);
    if (!inreg || !near) goto nomem;
    for (int v = 0; v < me->nv; v++) near[v] = label[v] == j;
    /* grow: the faces touching marked vertices, then their vertices marked; at least twice
     * (the zone's faces, then the faces around them) */
    for (int round = 0;; round++) {
        int all = 1;
        for (int f = 0; f < me->nf; f++) {
            const int *v = MESH_FACE(me, f);
            int d = MESH_DEGREE(me, f);
            for (int i = 0; i < d && !inreg[f]; i++) inreg[f] = near[v[i]];
            all &= inreg[f];
        }
        for (int f = 0; f < me->nf; f++)
            if (inreg[f])
                for (int i = 0; i < MESH_DEGREE(me, f); i++) near[MESH_FACE(me, f)[i]] = 1;
        if (round == 0) continue;
        if (all) {   /* the whole solid: no caps */
            mesh_free(&R->mesh);
            free(R->vmap);
            R->vmap = NULL;
            if (mesh_copy(me, &R->mesh)) goto nomem;
            if (!(R->vmap = malloc(sizeof(int) * ((size_t)me->nv + 1)))) goto nomem;
            for (int v = 0; v < me->nv; v++) R->vmap[v] = v, R->mesh.vpart[v] = label[v];
            break;
        }
        int got = region_from_faces(m, e, inreg, label, R);
        if (got < 0) goto nomem;
        if (got == 0) {
            /* a cap that Doo-Sabin cannot refine (a boundary through a vertex twice) grows too */
            MeshCheck chk;
            if (mesh_check(&R->mesh, &chk) == GEOM_OK && mesh_check_ok(&chk)) break;
        }
        mesh_free(&R->mesh);
        free(R->vmap);
        R->vmap = NULL;
    }
    /* the zone's faces and boundary in the level-K surface, from the labels */
    for (int k = 0; k < R->mesh.nv; k++) v3_copy(R->mesh.xyz + 3 * k, m->rest + 3 * R->vmap[k]);
    region_fast_build(R);
    if (R->fast) {
        /* the kept top level is the surface (the zone tables index it) */
        if ((rc = mesh_copy(&R->lv[R->level], &s))) goto done;
    } else if ((rc = mesh_subdivide(&R->mesh, R->level, SUBDIV_DOO_SABIN, GEOM_MAX_FACES, &s))) goto done;
    int nc = s.fstart[s.nf];
    /* the faces at each vertex (CSR), to find the face across an edge b -> a among b's */
    int *vfs = calloc((size_t)s.nv + 2, sizeof(int)), *vfl = malloc(sizeof(int) * ((size_t)nc + 1));
    R->zf = malloc(sizeof(int) * ((size_t)s.nf + 1));
    R->zb = malloc(sizeof(int) * 3 * ((size_t)nc + 1));
    int *zone = malloc(sizeof(int) * ((size_t)s.nf + 1));
    if (!vfs || !vfl || !R->zf || !R->zb || !zone) { free(zone); free(vfs); free(vfl); goto nomem; }
    for (int c = 0; c < nc; c++) vfs[s.fv[c] + 2]++;
    for (int v = 0; v < s.nv; v++) vfs[v + 2] += vfs[v + 1];
    for (int f = 0; f < s.nf; f++)
        for (int c = s.fstart[f]; c < s.fstart[f + 1]; c++) vfl[vfs[s.fv[c] + 1]++] = f;
    for (int f = 0; f < s.nf; f++) zone[f] = face_zone(&s, f);
    R->nzf = R->nzb = 0;
    for (int f = 0; f < s.nf; f++) {
        if (zone[f] != j) continue;
        R->zf[R->nzf++] = f;
        const int *v = MESH_FACE(&s, f);
        int d = MESH_DEGREE(&s, f);
        for (int i = 0; i < d; i++) {
            int a = v[i], b = v[(i + 1) % d], g = -1;
            for (int q = vfs[b]; q < vfs[b + 1] && g < 0; q++) {
                int h = vfl[q], hd = MESH_DEGREE(&s, h);
                const int *hv = MESH_FACE(&s, h);
                for (int t = 0; t < hd; t++)
                    if (hv[t] == b && hv[(t + 1) % hd] == a) { g = h; break; }
            }
            if (g < 0) { free(zone); free(vfs); free(vfl); rc = geom_fail(GEOM_EINVAL, "the region's surface is open"); goto done; }
            if (zone[g] == j) continue;
            int *z = R->zb + 3 * R->nzb++;
            z[0] = a, z[1] = b, z[2] = zone[g];
        }
    }
    free(zone);
    free(vfs);
    free(vfl);
    qsort(R->zb, (size_t)R->nzb, 3 * sizeof(int), zb_cmp);
    R->zoned = 1;
    R->gc = gc_rest;
    R->rest_volume = region_measure(R, &s);
    goto done;
nomem:
    rc = geom_fail(GEOM_ENOMEM, "out of memory");
done:
    mesh_free(&s);
    free(inreg); free(near);
    return rc;
}

/* need_mesh 0 stops before cutting the region when no control plate serves the joint
 * (posing then has nothing to solve). */
static int region_build(const Model *m, const Layout *L, int j, int level,
                        int need_mesh, const ZoneShared *Z, Region *R)
{
    memset(R, 0, sizeof *R);
    const Joint *J = &m->joints[j];
    R->level = level;
    R->ctrl = malloc(((size_t)m->nrings + 1) * sizeof(int));
    if (!R->ctrl) return geom_fail(GEOM_ENOMEM, "out of memory");
    if (J->parent_part < 0 || J->child_part < 0) {
        R->ring_a = R->ring_b = R->cut_a = R->cut_b = -1;
        if (!need_mesh) return GEOM_OK;
        region_free(R);
        return geom_fail(GEOM_EINVAL, "joint %s is not glued on both sides, so it has no region", joint_label(m, j));
    }
    side_end(m, L, j, J->parent_ring, &R->ring_a, &R->cut_a, R->ctrl, &R->nctrl);
    side_end(m, L, j, J->child_ring, &R->ring_b, &R->cut_b, R->ctrl, &R->nctrl);
    if (level == 0) { R->cut_a = R->ring_a; R->cut_b = R->ring_b; }
    if (!need_mesh && R->nctrl == 0) return GEOM_OK;
    int rc = level > 0 ? zone_build(m, L, j, Z, R) : region_cut(m, L, j, R);
    if (rc) {
        char why[256];
        snprintf(why, sizeof why, "%s", geom_error_message());
        region_free(R);
        return geom_fail(rc, "joint %s: no joint region (%s)", joint_label(m, j), why);
    }
    return GEOM_OK;
}

/* The region's surface for model positions xyz: the region itself at level 0, else its
 * level-K Doo-Sabin refinement (a new mesh either way). */
static int region_surface(Region *R, const double *xyz, Mesh *out)
{
    for (int k = 0; k < R->mesh.nv; k++) v3_copy(R->mesh.xyz + 3 * k, xyz + 3 * R->vmap[k]);
    return R->level == 0 ? mesh_copy(&R->mesh, out) : mesh_subdivide(&R->mesh, R->level, SUBDIV_DOO_SABIN, GEOM_MAX_FACES, out);
}

/* R->fast: the kept level-K surface's positions for model positions xyz. */
static void region_positions(Region *R, const double *xyz)
{
    for (int k = 0; k < R->mesh.nv; k++) v3_copy(R->mesh.xyz + 3 * k, xyz + 3 * R->vmap[k]);
    region_refine(R);
}

static int region_volume(Region *R, const double *xyz, double *vol)
{
    if (R->level == 0) {
        for (int k = 0; k < R->mesh.nv; k++) v3_copy(R->mesh.xyz + 3 * k, xyz + 3 * R->vmap[k]);
        *vol = mesh_volume(&R->mesh);
        return GEOM_OK;
    }
    if (R->fast) {
        region_positions(R, xyz);
        *vol = region_measure(R, &R->lv[R->level]);
        return GEOM_OK;
    }
    Mesh out = {0};
    int rc = region_surface(R, xyz, &out);
    if (rc) return rc;
    *vol = region_measure(R, &out);
    mesh_free(&out);
    return GEOM_OK;
}

/* ----- the volume solve ----------------------------------------------------------------
 * Subdivision is linear in the positions and the control vertices are affine in the factor
 * s, so the region's surface at any s is S(1) + (s - 1) (S(2) - S(1)): two refinements per
 * solve, and each trial is one volume sum. */

typedef struct ScaleProblem {
    const Model *m;
    Region *R;
    double *xyz;          /* model positions; set_controls rewrites the control rings */
    double *base;         /* the control vertices' positions at factor 1 */
    double *center;       /* 3 per control ring */
    Mesh surf;            /* the region's surface, positions rewritten per trial */
    double *s1, *ds;      /* its positions at factor 1 and their change per unit factor */
    double target;
    double cubic[4];      /* zoned: the zone's volume at factor 1 + t, q0 + q1 t + q2 t^2 + q3 t^3 */
} ScaleProblem;

static void set_controls(ScaleProblem *P, double s)
{
    int b = 0;
    for (int k = 0; k < P->R->nctrl; k++) {
        const Ring *g = &P->m->rings[P->R->ctrl[k]];
        const double *c = P->center + 3 * k;
        for (int i = 0; i < g->n; i++, b++)
            for (int q = 0; q < 3; q++)
                P->xyz[3 * g->v[i] + q] = c[q] + s * (P->base[3 * b + q] - c[q]);
    }
}

/* Adds to n0, n1, n2 the cross product a x b as a quadratic in t, a = a0 + t a1 and
 * b = b0 + t b1. */
static inline void cross_quadratic(const double a0[3], const double a1[3], const double b0[3], const double b1[3],
                            double n0[3], double n1[3], double n2[3])
{
    double x[3];
    v3_cross(x, a0, b0); v3_add(n0, n0, x);
    v3_cross(x, a0, b1); v3_add(n1, n1, x);
    v3_cross(x, a1, b0); v3_add(n1, n1, x);
    v3_cross(x, a1, b1); v3_add(n2, n2, x);
}

/* c . n as a cubic in t added to q, c = c0 + t c1, n = n0 + t n1 + t^2 n2. */
static inline void dot_cubic(const double c0[3], const double c1[3], const double n0[3], const double n1[3],
                      const double n2[3], double q[4])
{
    q[0] += v3_dot(c0, n0);
    q[1] += v3_dot(c1, n0) + v3_dot(c0, n1);
    q[2] += v3_dot(c1, n1) + v3_dot(c0, n2);
    q[3] += v3_dot(c1, n2);
}

/* The zone's closed volume (region_measure) on the surface s1 + t ds as a cubic in t: every
 * point of the sum (vertices, face centroids, joint caps' centres) is affine in t and a rigid
 * cap's centre is fixed, so each term det(c, a, b) = c . (a x b) is a cubic and so is the
 * sum. A fan about one centre c sums its cross products first: c . sum(a x b). */
static void zone_cubic(const Region *R, const Mesh *s, const double *s1, const double *ds, double q[4])
{
    static const double zero[3] = {0, 0, 0};
    q[0] = q[1] = q[2] = q[3] = 0;
    for (int k = 0; k < R->nzf; k++) {
        int f = R->zf[k];
        const int *fv = MESH_FACE(s, f);
        int d = MESH_DEGREE(s, f);
        double c0[3] = {0, 0, 0}, c1[3] = {0, 0, 0};
        double n0[3] = {0, 0, 0}, n1[3] = {0, 0, 0}, n2[3] = {0, 0, 0};
        int moves = 0;
        for (int i = 0; i < d; i++) {
            const double *e = ds + 3 * fv[i];
            v3_add(c0, c0, s1 + 3 * fv[i]);
            v3_add(c1, c1, e);
            moves |= e[0] != 0 || e[1] != 0 || e[2] != 0;
        }
        v3_scale(c0, c0, 1.0 / d);
        v3_scale(c1, c1, 1.0 / d);
        if (!moves) {   /* a face the plates do not reach: its constant term only */
            double x[3];
            for (int i = 0; i < d; i++) {
                v3_cross(x, s1 + 3 * fv[i], s1 + 3 * fv[(i + 1) % d]);
                v3_add(n0, n0, x);
            }
            q[0] += v3_dot(c0, n0);
            continue;
        }
        for (int i = 0; i < d; i++) {
            int a = fv[i], b = fv[(i + 1) % d];
            cross_quadratic(s1 + 3 * a, ds + 3 * a, s1 + 3 * b, ds + 3 * b, n0, n1, n2);
        }
        dot_cubic(c0, c1, n0, n1, n2, q);
    }
    for (int k0 = 0; k0 < R->nzb;) {
        int z = R->zb[3 * k0 + 2], k1 = k0;
        double c0[3] = {0, 0, 0}, c1[3] = {0, 0, 0};
        double n0[3] = {0, 0, 0}, n1[3] = {0, 0, 0}, n2[3] = {0, 0, 0};
        const double *cc1 = zero;
        while (k1 < R->nzb && R->zb[3 * k1 + 2] == z) k1++;
        if (z < 0) v3_copy(c0, R->gc + 3 * (-2 - z + 1));
        else {
            for (int k = k0; k < k1; k++)
                for (int e = 0; e < 2; e++) {
                    v3_add(c0, c0, s1 + 3 * R->zb[3 * k + e]);
                    v3_add(c1, c1, ds + 3 * R->zb[3 * k + e]);
                }
            v3_scale(c0, c0, 0.5 / (k1 - k0));
            v3_scale(c1, c1, 0.5 / (k1 - k0));
            cc1 = c1;
        }
        for (int k = k0; k < k1; k++) {
            int a = R->zb[3 * k + 1], b = R->zb[3 * k];
            cross_quadratic(s1 + 3 * a, ds + 3 * a, s1 + 3 * b, ds + 3 * b, n0, n1, n2);
        }
        dot_cubic(c0, cc1, n0, n1, n2, q);
        k0 = k1;
    }
    for (int i = 0; i < 4; i++) q[i] /= 6;
}

static double scale_residual(ScaleProblem *P, double s)
{
    if (P->R->zoned) {
        /* the exact cubic of the zone's volume in the factor: one pass over the zone, then
         * each trial is four multiply-adds */
        double t = s - 1, *q = P->cubic;
        return ((q[3] * t + q[2]) * t + q[1]) * t + q[0] - P->target;
    }
    for (int i = 0; i < 3 * P->surf.nv; i++) P->surf.xyz[i] = P->s1[i] + (s - 1) * P->ds[i];
    return region_measure(P->R, &P->surf) - P->target;
}

/* Brent's method on a bracket [a, b] with f(a), f(b) of opposite signs. */
static double brent(ScaleProblem *P, double a, double b, double fa, double fb, double ftol)
{
    double c = a, fc = fa, d = b - a, e = d;
    for (int it = 0; it < 200; it++) {
        if ((fb > 0) == (fc > 0)) { c = a; fc = fa; d = e = b - a; }
        if (fabs(fc) < fabs(fb)) { a = b; b = c; c = a; fa = fb; fb = fc; fc = fa; }
        double tol = 2e-16 * fabs(b) + 1e-16, xm = 0.5 * (c - b);
        if (fabs(fb) <= ftol || fabs(xm) <= tol) return b;
        if (fabs(e) >= tol && fabs(fa) > fabs(fb)) {
            double s = fb / fa, p, q, r;
            if (a == c) { p = 2 * xm * s; q = 1 - s; }
            else {
                q = fa / fc; r = fb / fc;
                p = s * (2 * xm * q * (q - r) - (b - a) * (r - 1));
                q = (q - 1) * (r - 1) * (s - 1);
            }
            if (p > 0) q = -q;
            p = fabs(p);
            if (2 * p < fmin(3 * xm * q - fabs(tol * q), fabs(e * q))) { e = d; d = p / q; }
            else { d = xm; e = d; }
        } else { d = xm; e = d; }
        a = b; fa = fb;
        b += fabs(d) > tol ? d : (xm > 0 ? tol : -tol);
        fb = scale_residual(P, b);
    }
    return b;
}

/* Finds the factor nearest 1 in [POSE_SCALE_MIN, POSE_SCALE_MAX] and leaves the control
 * rings of R scaled by it in xyz. */
static int solve_scale(const Model *m, int j, Region *R,
                       double target, double *xyz, double *factor)
{
    int nb = 0, rc = GEOM_OK;
    for (int k = 0; k < R->nctrl; k++) nb += m->rings[R->ctrl[k]].n;
    ScaleProblem P = {m, R, xyz, malloc(3 * ((size_t)nb + 1) * sizeof(double)),
                      malloc(3 * ((size_t)R->nctrl + 1) * sizeof(double)), {0}, NULL, NULL, target, {0, 0, 0, 0}};
    Mesh two = {0};
    if (!P.base || !P.center) goto nomem;
    int b = 0;
    for (int k = 0; k < R->nctrl; k++) {
        const Ring *g = &m->rings[R->ctrl[k]];
        ring_centroid(g, xyz, P.center + 3 * k);
        for (int i = 0; i < g->n; i++, b++) v3_copy(P.base + 3 * b, xyz + 3 * g->v[i]);
    }
    if (R->zoned && R->fast) {
        /* the kept levels: positions only, into the region's own buffers */
        const Mesh *t = &R->lv[R->level];
        int n3 = 3 * t->nv;
        set_controls(&P, 2);
        region_positions(R, xyz);
        memcpy(R->ds, t->xyz, sizeof(double) * (size_t)n3);
        set_controls(&P, 1);
        region_positions(R, xyz);
        for (int i = 0; i < n3; i++) {
            R->s1[i] = t->xyz[i];
            R->ds[i] -= t->xyz[i];
        }
        zone_cubic(R, t, R->s1, R->ds, P.cubic);
    } else {
        set_controls(&P, 2);
        if ((rc = region_surface(R, xyz, &two))) goto done;
        set_controls(&P, 1);
        if ((rc = region_surface(R, xyz, &P.surf))) goto done;
        P.s1 = malloc(3 * ((size_t)P.surf.nv + 1) * sizeof(double));
        P.ds = malloc(3 * ((size_t)P.surf.nv + 1) * sizeof(double));
        if (!P.s1 || !P.ds) goto nomem;
        for (int i = 0; i < 3 * P.surf.nv; i++) {
            P.s1[i] = P.surf.xyz[i];
            P.ds[i] = two.xyz[i] - P.surf.xyz[i];
        }
        if (R->zoned) zone_cubic(R, &P.surf, P.s1, P.ds, P.cubic);
    }

    double ftol = 1e-14 * fabs(target), s = 1, f1 = scale_residual(&P, 1);
    int found = fabs(f1) <= ftol;
    /* Bracket by steps growing away from 1, first in the direction that should help
     * (a lost volume wants larger plates), then the other. */
    static const double steps[] = {1.02, 1.05, 1.1, 1.2, 1.4, 1.7, 2.1, 2.6, 3.3, 4.2, 5.0};
    int nsteps = (int)(sizeof steps / sizeof steps[0]);
    for (int pass = 0; pass < 2 && !found; pass++) {
        int up = (f1 < 0) == (pass == 0);
        double prev = 1, fprev = f1;
        for (int k = 0; k < nsteps && !found; k++) {
            double t = up ? steps[k] : 1 / steps[k];
            if (t > POSE_SCALE_MAX) t = POSE_SCALE_MAX;
            if (t < POSE_SCALE_MIN) t = POSE_SCALE_MIN;
            double ft = scale_residual(&P, t);
            if (fabs(ft) <= ftol) { s = t; found = 1; }
            else if ((ft > 0) != (fprev > 0)) { s = brent(&P, prev, t, fprev, ft, ftol); found = 1; }
            prev = t; fprev = ft;
        }
    }
    /* the answer is checked on the region's surface (by linearity of the refinement, the
     * kept levels' surface at s is s1 + (s - 1) ds), not on the cubic */
    set_controls(&P, found ? s : 1);
    double vol = 0;
    if (found && R->zoned && R->fast) {
        Mesh *t = &R->lv[R->level];
        for (int i = 0; i < 3 * t->nv; i++) t->xyz[i] = R->s1[i] + (s - 1) * R->ds[i];
        vol = region_measure(R, t);
    } else if (found && (rc = region_volume(R, xyz, &vol))) goto done;
    if (!found || !(fabs(vol - target) <= 1e-10 * fabs(target))) {
        rc = geom_fail(GEOM_EINVAL, "joint %s: no control-plate scale in [%g, %g] keeps the joint region's volume", joint_label(m, j), POSE_SCALE_MIN, POSE_SCALE_MAX);
        goto done;
    }
    *factor = s;
    goto done;
nomem:
    rc = geom_fail(GEOM_ENOMEM, "out of memory");
done:
    free(P.base); free(P.center); free(P.s1); free(P.ds);
    mesh_free(&P.surf);
    mesh_free(&two);
    return rc;
}

/* ----- what posing keeps between calls ------------------------------------------------
 * The regions, the zones' tables and rest volumes, the labels and the targets depend only on
 * the rest model (its polyhedron, rest positions, part ids, rings, joint tree and volume
 * levels), not on the angles or the muscles. They are built once and kept, per thread, for
 * the last model posed; the next call compares the rest model in full (a byte key of all of
 * it, not a hash) and rebuilds on any difference, so a changed, copied or freed model never
 * sees another's regions. */

typedef struct PoseRegions {
    int njoints;
    Region *regions;      /* njoints, as region_build leaves them (gc set per pose) */
    double *target;       /* njoints: the rest volume each joint holds */
    int coupled;          /* some region holds another joint's control plate */
    int *astart, *alist;  /* CSR per joint i: the joints whose regions hold i's control plates */
    int transient;        /* too large to keep: freed after the pose */
    ZoneShared Z;
} PoseRegions;

#define POSE_KEEP_BYTES (256LL << 20)

static _Thread_local struct { unsigned char *key; size_t nkey; PoseRegions *pr; } pose_kept;

static void pose_regions_free(PoseRegions *pr)
{
    if (!pr) return;
    for (int j = 0; pr->regions && j < pr->njoints; j++) region_free(&pr->regions[j]);
    free(pr->regions); free(pr->target); free(pr->astart); free(pr->alist);
    zone_shared_free(&pr->Z);
    free(pr);
}

typedef struct KeyBuf { unsigned char *b; size_t n; } KeyBuf;

static void key_put(KeyBuf *k, const void *p, size_t n)
{
    if (k->b && n) memcpy(k->b + k->n, p, n);
    k->n += n;
}

static void key_int(KeyBuf *k, int v) { key_put(k, &v, sizeof v); }

/* Everything the kept regions are built from; k->b NULL only counts the bytes. */
static void key_fill(const Model *m, KeyBuf *k)
{
    const Mesh *me = &m->mesh;
    k->n = 0;
    key_int(k, me->nv); key_int(k, me->nf); key_int(k, me->vpart != NULL);
    key_put(k, me->fstart, sizeof(int) * ((size_t)me->nf + 1));
    key_put(k, me->fv, sizeof(int) * (size_t)me->fstart[me->nf]);
    if (me->vpart) key_put(k, me->vpart, sizeof(int) * (size_t)me->nv);
    key_put(k, m->rest, sizeof(double) * 3 * (size_t)me->nv);
    key_int(k, m->nparts);
    for (int p = 0; p < m->nparts; p++) key_int(k, m->parts[p].joint);
    key_int(k, m->nrings);
    for (int r = 0; r < m->nrings; r++) {
        const Ring *g = &m->rings[r];
        int h[4] = {g->role, g->owner, g->seq, g->n};
        key_put(k, h, sizeof h);
        key_put(k, g->v, sizeof(int) * (size_t)g->n);
    }
    key_int(k, m->njoints);
    for (int j = 0; j < m->njoints; j++) {
        const Joint *J = &m->joints[j];
        int h[6] = {J->ring, J->parent_part, J->child_part, J->parent_ring, J->child_ring, J->volume_level};
        key_put(k, h, sizeof h);
    }
}

static int pose_regions_build(const Model *m, const Layout *L, const Frames *F,
                              PoseRegions **out)
{
    int nv = m->mesh.nv, rc = GEOM_OK, zoned = 0;
    PoseRegions *pr = calloc(1, sizeof *pr);
    int *owner = malloc(((size_t)nv + 1) * sizeof(int));
    if (!pr || !owner) { free(pr); free(owner); return geom_fail(GEOM_ENOMEM, "out of memory"); }
    pr->njoints = m->njoints;
    pr->regions = calloc((size_t)m->njoints + 1, sizeof(Region));
    pr->target = calloc((size_t)m->njoints + 1, sizeof(double));
    if (!pr->regions || !pr->target) { rc = geom_fail(GEOM_ENOMEM, "out of memory"); goto done; }
    for (int j = 0; j < m->njoints; j++) zoned |= m->joints[j].volume_level > 0;
    if (zoned && (rc = zone_shared_build(m, L, &pr->Z))) goto done;
    for (int v = 0; v < nv; v++) owner[v] = -1;
    for (int r = 0; r < m->nrings; r++)
        if (m->rings[r].role == RING_CONTROL && L->serves[r] >= 0)
            for (int i = 0; i < m->rings[r].n; i++) owner[m->rings[r].v[i]] = L->serves[r];
    for (int k = 0; k < m->njoints; k++) {
        if (interrupt_pending()) { rc = geom_fail(GEOM_EINTR, "interrupted"); goto done; }
        int j = F->order[k];
        int level = m->joints[j].volume_level;
        Region *R = &pr->regions[j];
        if ((rc = region_build(m, L, j, level, 0, &pr->Z, R))) goto done;
        if (R->nctrl == 0) continue;
        if (R->zoned) pr->target[j] = R->rest_volume;
        else if ((rc = region_volume(R, m->rest, &pr->target[j]))) goto done;
        for (int i = 0; i < R->mesh.nv; i++) {
            int o = owner[R->vmap[i]];
            if (o >= 0 && o != j) pr->coupled = 1;
        }
    }
    /* who must look again after joint i's plates move: the joints whose regions hold them */
    int nj = m->njoints;
    char *hit = calloc((size_t)nj * nj + 1, 1);
    pr->astart = calloc((size_t)nj + 1, sizeof(int));
    pr->alist = malloc(sizeof(int) * ((size_t)nj * nj + 1));
    if (!hit || !pr->astart || !pr->alist) { free(hit); rc = geom_fail(GEOM_ENOMEM, "out of memory"); goto done; }
    for (int j = 0; j < nj; j++) {
        const Region *R = &pr->regions[j];
        if (R->nctrl == 0) continue;
        for (int i = 0; i < R->mesh.nv; i++) {
            int o = owner[R->vmap[i]];
            if (o >= 0 && o != j) hit[(size_t)o * nj + j] = 1;
        }
    }
    for (int i = 0, n = 0; i < nj; i++) {
        for (int j = 0; j < nj; j++)
            if (hit[(size_t)i * nj + j]) pr->alist[n++] = j;
        pr->astart[i + 1] = n;
    }
    free(hit);
done:
    free(owner);
    if (rc) { pose_regions_free(pr); return rc; }
    *out = pr;
    return GEOM_OK;
}

/* The kept regions of m, built when m's rest model is not the one kept. */
static int pose_regions_get(const Model *m, const Layout *L, const Frames *F,
                            PoseRegions **out)
{
    KeyBuf k = {NULL, 0};
    key_fill(m, &k);
    size_t n = k.n;
    if (!(k.b = malloc(n + 1))) return geom_fail(GEOM_ENOMEM, "out of memory");
    key_fill(m, &k);
    if (pose_kept.pr && pose_kept.nkey == n && !memcmp(pose_kept.key, k.b, n)) {
        free(k.b);
        *out = pose_kept.pr;
        return GEOM_OK;
    }
    PoseRegions *pr = NULL;
    int rc = pose_regions_build(m, L, F, &pr);
    if (rc) { free(k.b); return rc; }
    pose_regions_free(pose_kept.pr);
    free(pose_kept.key);
    pose_kept.pr = NULL, pose_kept.key = NULL, pose_kept.nkey = 0;
    /* regions refined so far that keeping them would hold more than POSE_KEEP_BYTES serve
     * this pose only (the caller frees them) */
    long long bytes = 0;
    for (int j = 0; j < pr->njoints; j++)
        for (int lv = 1; pr->regions[j].lv && lv <= pr->regions[j].level; lv++) {
            const Mesh *t = &pr->regions[j].lv[lv];
            bytes += (long long)t->nv * (3 * (long long)sizeof(double) + (long long)sizeof(int))
                     + ((long long)t->nf + 1 + t->fstart[t->nf]) * (long long)sizeof(int);
        }
    if (bytes > POSE_KEEP_BYTES) {
        free(k.b);
        pr->transient = 1;
    } else
        pose_kept.pr = pr, pose_kept.key = k.b, pose_kept.nkey = n;
    *out = pr;
    return GEOM_OK;
}

/* ----- holding the volumes of a pose -------------------------------------------------- */

/* Whether every point region R measures has moved by the one rigid motion T from rest: its
 * vertices (within 1e-12 of their size) and the centres of the rigid caps it closes with. A
 * rigid motion keeps the volume of every level's surface, so such a region keeps its rest
 * volume with its plates as they are, and the solve is skipped: a joint at rest inside a
 * part that moves as a whole (a finger while the arm swings) costs a scan of its vertices. */
static int region_moves_rigidly(const Model *m, const Frames *F, const Region *R, const Xform *T,
                                const double *xyz)
{
    for (int k = 0; k < R->mesh.nv; k++) {
        int v = R->vmap[k];
        double p[3];
        xform_point(T, m->rest + 3 * v, p);
        for (int q = 0; q < 3; q++)
            if (!(fabs(p[q] - xyz[3 * v + q]) <= 1e-12 * (1 + fabs(p[q])))) return 0;
    }
    for (int k = 0; k < R->nzb; k++) {
        int z = R->zb[3 * k + 2];
        if (z >= 0) continue;
        int g = -2 - z + 1;   /* the cap's rigid group: 0 the root, g > 0 joint g - 1's child */
        static const Xform identity = {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0}};
        const Xform *G = g > 0 ? &F->child[g - 1] : &identity;
        for (int q = 0; q < 9; q++) if (!(fabs(G->r[q] - T->r[q]) <= 1e-12)) return 0;
        for (int q = 0; q < 3; q++) if (!(fabs(G->t[q] - T->t[q]) <= 1e-12 * (1 + fabs(T->t[q])))) return 0;
    }
    return 1;
}

int pose_hold_volumes(const Model *m, const Layout *L, const Frames *F, double *out)
{
    int rc = GEOM_OK;
    double *gc_pose = group_centres(m, F);
    char *dirty = NULL;
    PoseRegions *pr = NULL;
    if (!gc_pose) { rc = geom_fail(GEOM_ENOMEM, "out of memory"); goto done; }
    /* Volume: each joint with control plates, trunk outward. Regions that contain another
     * joint's control plates couple the solves; then sweep until all hold together. */
    if ((rc = pose_regions_get(m, L, F, &pr))) goto done;
    Region *regions = pr->regions;
    const double *target = pr->target;
    for (int j = 0; j < m->njoints; j++) regions[j].gc = gc_pose;
    /* A sweep after the first looks again only at the joints whose regions hold plates that
     * moved since their own solve: nothing else in their regions has changed. */
    if (!(dirty = calloc((size_t)m->njoints + 1, 1))) { rc = geom_fail(GEOM_ENOMEM, "out of memory"); goto done; }
    for (int sweep = 0; sweep < (pr->coupled ? 50 : 1); sweep++) {
        int moved = 0;
        for (int k = 0; k < m->njoints; k++) {
            if (interrupt_pending()) { rc = geom_fail(GEOM_EINTR, "interrupted"); goto done; }
            int j = F->order[k];
            if (regions[j].nctrl == 0) continue;
            if (sweep > 0) {
                if (!dirty[j]) continue;
                double vol;
                if ((rc = region_volume(&regions[j], out, &vol))) goto done;
                dirty[j] = 0;
                if (fabs(vol - target[j]) <= 1e-13 * fabs(target[j])) continue;
            }
            /* (a rest volume that overflowed, from a vertex moved out of range, is left to the
             * solve, which refuses it) */
            if (sweep == 0 && isfinite(target[j])
                && region_moves_rigidly(m, F, &regions[j], &F->child[j], out)) continue;
            double s;
            if ((rc = solve_scale(m, j, &regions[j], target[j], out, &s))) goto done;
            dirty[j] = 0;
            for (int q = pr->astart[j]; q < pr->astart[j + 1]; q++) dirty[pr->alist[q]] = 1;
            moved = 1;
        }
        if (!moved) break;
    }
done:
    if (pr && pr->transient) pose_regions_free(pr);
    free(gc_pose); free(dirty);
    return rc;
}

/* ----- the regions asked about ----------------------------------------------------------- */

int joint_region_volume(const Model *m, int joint, int level, const double *xyz, double *volume)
{
    if (!m || joint < 0 || joint >= m->njoints)
        return geom_fail(GEOM_EINVAL, "no joint %d", joint);
    if (level < 0) level = m->joints[joint].volume_level;
    if (level > POSE_MAX_VOLUME_LEVEL)
        return geom_fail(GEOM_EINVAL, "level %d is not in 0..%d", level, POSE_MAX_VOLUME_LEVEL);
    int rc = check_model(m);
    if (rc) return rc;
    Layout L;
    Region R;
    if ((rc = layout_build(m, &L))) return rc;
    Frames F;
    int at_rest = xyz == m->rest;
    if ((rc = frames_compute(m, &F))) { layout_free(&L); return rc; }
    double *gc = group_centres(m, at_rest ? NULL : &F);
    ZoneShared Z = {0};
    if (!gc) rc = geom_fail(GEOM_ENOMEM, "out of memory");
    else if (level > 0 && (rc = zone_shared_build(m, &L, &Z))) {}
    else if (!(rc = region_build(m, &L, joint, level, 1, &Z, &R))) {
        R.gc = gc;
        rc = region_volume(&R, xyz ? xyz : m->mesh.xyz, volume);
        region_free(&R);
    }
    zone_shared_free(&Z);
    free(gc);
    frames_free(&F);
    layout_free(&L);
    return rc;
}

/* The level-0 region of the joint without its mesh: its end rings and control plates. */
static int region_sides(const Model *m, int joint, Region *R)
{
    if (!m || joint < 0 || joint >= m->njoints)
        return geom_fail(GEOM_EINVAL, "no joint %d", joint);
    int rc = check_model(m);
    if (rc) return rc;
    Layout L;
    if ((rc = layout_build(m, &L))) return rc;
    rc = region_build(m, &L, joint, 0, 0, NULL, R);
    layout_free(&L);
    return rc;
}

int joint_region_rings(const Model *m, int joint, int *ring_a, int *ring_b, int *ncontrol)
{
    Region R;
    int rc = region_sides(m, joint, &R);
    if (rc) return rc;
    if (ring_a) *ring_a = R.ring_a;
    if (ring_b) *ring_b = R.ring_b;
    if (ncontrol) *ncontrol = R.nctrl;
    region_free(&R);
    return GEOM_OK;
}

int joint_control_rings(const Model *m, int joint, int *rings, int max, int *n)
{
    Region R;
    *n = 0;
    int rc = region_sides(m, joint, &R);
    if (rc) return rc;
    for (int i = 0; i < R.nctrl && i < max; i++) rings[i] = R.ctrl[i];
    *n = R.nctrl;
    region_free(&R);
    return GEOM_OK;
}
