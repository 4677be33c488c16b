/* skeleton.c — the joint tree of a model for posing (skeleton.h): the model's checks, the
 * frames trunk outward, the rings ordered along parts. */
#include "geom/skeleton.h"
#include "geom/plate.h"
#include "geom/pose.h"
#include "geom/vec3.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ----- small vector and transform algebra ---------------------------------------------- */

const Xform xform_identity = {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0}};

void xform_point(const Xform *x, const double p[3], double out[3])
{
    double q[3];
    for (int i = 0; i < 3; i++)
        q[i] = x->r[3 * i] * p[0] + x->r[3 * i + 1] * p[1] + x->r[3 * i + 2] * p[2] + x->t[i];
    out[0] = q[0]; out[1] = q[1]; out[2] = q[2];
}

static void mat_mul(const double a[9], const double b[9], double out[9])
{
    double c[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
    memcpy(out, c, sizeof c);
}

/* a after b: x -> a(b(x)). */
static Xform xform_compose(const Xform *a, const Xform *b)
{
    Xform c;
    mat_mul(a->r, b->r, c.r);
    xform_point(a, b->t, c.t);
    return c;
}

/* R = Rz(k[2] az) Ry(k[1] ay) Rx(k[0] ax): x applied first. geom_rotation is exact at
 * multiples of 90 degrees, so quarter turns give the coordinates one computes by hand. */
static int joint_matrix(const double deg[3], const double k[3], double r[9])
{
    static const double ax[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    double rx[9], ry[9], rz[9], t[9];
    /* a huge coefficient times an angle overflows: no rotation */
    if (geom_rotation(ax[0], k[0] * deg[0], rx) || geom_rotation(ax[1], k[1] * deg[1], ry)
        || geom_rotation(ax[2], k[2] * deg[2], rz))
        return GEOM_EINVAL;
    mat_mul(ry, rx, t);
    mat_mul(rz, t, r);
    return GEOM_OK;
}

/* Rotation about pivot p: x -> p + R (x - p). */
static Xform xform_about(const double r[9], const double p[3])
{
    Xform x;
    memcpy(x.r, r, sizeof x.r);
    for (int i = 0; i < 3; i++) x.t[i] = p[i] - (r[3 * i] * p[0] + r[3 * i + 1] * p[1] + r[3 * i + 2] * p[2]);
    return x;
}

/* ----- the model, checked once per call ------------------------------------------------ */

const char *joint_label(const Model *m, int j)
{
    return m->joints[j].name ? m->joints[j].name : "(unnamed)";
}

int check_model(const Model *m)
{
    const Mesh *me = &m->mesh;
    if (me->nv < 0 || (me->nv > 0 && (!me->xyz || !m->rest)))
        return geom_fail(GEOM_EINVAL, "the solid has no positions");
    if (m->njoints > 0 && !me->vpart)
        return geom_fail(GEOM_EINVAL, "the solid has no part ids");
    if (m->nparts < 0 || m->nrings < 0 || m->njoints < 0 || (m->nparts && !m->parts)
        || (m->nrings && !m->rings) || (m->njoints && !m->joints))
        return geom_fail(GEOM_EINVAL, "malformed solid");
    for (int p = 0; p < m->nparts; p++)
        if (m->parts[p].joint < -1 || m->parts[p].joint >= m->njoints)
            return geom_fail(GEOM_EINVAL, "part %d names joint %d of %d", p,
                             m->parts[p].joint, m->njoints);
    if (me->vpart)
        for (int v = 0; v < me->nv; v++) {
            int q = me->vpart[v];
            if (q >= m->nparts || q < -m->njoints)
                return geom_fail(GEOM_EINVAL, "vertex %d has part id %d", v, q);
        }
    for (int r = 0; r < m->nrings; r++) {
        const Ring *g = &m->rings[r];
        int lim = g->role == RING_JOINT ? m->njoints : m->nparts;
        if (g->role < RING_PLATE || g->role > RING_JOINT || g->owner < 0 || g->owner >= lim
            || g->n < 1 || !g->v)
            return geom_fail(GEOM_EINVAL, "malformed ring %d", r);
        for (int i = 0; i < g->n; i++)
            if (g->v[i] < 0 || g->v[i] >= me->nv)
                return geom_fail(GEOM_EINVAL, "ring %d names vertex %d of %d", r,
                                 g->v[i], me->nv);
    }
    for (int j = 0; j < m->njoints; j++) {
        const Joint *J = &m->joints[j];
        const char *nm = joint_label(m, j);
        /* -1 on a side: a null solid not yet glued there (nothing to move or hold) */
        if (J->parent_part < -1 || J->parent_part >= m->nparts || J->child_part < -1
            || J->child_part >= m->nparts || (J->parent_part >= 0 && J->parent_part == J->child_part))
            return geom_fail(GEOM_EINVAL, "joint %s has bad parts %d and %d", nm,
                             J->parent_part, J->child_part);
        if (J->child_part >= 0 && m->parts[J->child_part].joint != j)
            return geom_fail(GEOM_EINVAL, "joint %s: its child part %s hangs below another joint", nm, m->parts[J->child_part].name ? m->parts[J->child_part].name : "?");
        if (J->ring < 0 || J->ring >= m->nrings || m->rings[J->ring].role != RING_JOINT
            || m->rings[J->ring].owner != j)
            return geom_fail(GEOM_EINVAL, "joint %s has no joint ring", nm);
        if (J->parent_part >= 0 && (J->parent_ring < 0 || J->parent_ring >= m->nrings
            || m->rings[J->parent_ring].role == RING_JOINT
            || m->rings[J->parent_ring].owner != J->parent_part))
            return geom_fail(GEOM_EINVAL, "joint %s: its parent connection ring is not a ring of its parent part", nm);
        if (J->child_part >= 0 && (J->child_ring < 0 || J->child_ring >= m->nrings
            || m->rings[J->child_ring].role == RING_JOINT
            || m->rings[J->child_ring].owner != J->child_part))
            return geom_fail(GEOM_EINVAL, "joint %s: its child connection ring is not a ring of its child part", nm);
        if (!v3_finite(J->pivot) || !isfinite(J->coefficient) || !v3_finite(J->angle) || !v3_finite(J->shift))
            return geom_fail(GEOM_EINVAL, "joint %s has a non-finite pivot, coefficient or angle", nm);
        if (!(J->muscle_scale > 0) || !isfinite(J->muscle_scale))
            return geom_fail(GEOM_EINVAL, "joint %s has a muscle scale that is not a positive number", nm);
        if (J->volume_level < 0 || J->volume_level > POSE_MAX_VOLUME_LEVEL)
            return geom_fail(GEOM_EINVAL, "joint %s: volume level %d is not in 0..%d", nm,
                             J->volume_level, POSE_MAX_VOLUME_LEVEL);
    }
    return GEOM_OK;
}

/* ----- frames: the transform of every part and joint ring, trunk outward ---------------- */


void frames_free(Frames *f)
{
    free(f->part); free(f->child); free(f->ring); free(f->order);
    memset(f, 0, sizeof *f);
}

int frames_compute(const Model *m, Frames *f)
{
    return frames_compute_turns(m, NULL, f);
}

int frames_compute_turns(const Model *m, const double *coefficients, Frames *f)
{
    memset(f, 0, sizeof *f);
    int np = m->nparts, nj = m->njoints;
    f->part = malloc(((size_t)np + 1) * sizeof(Xform));
    f->child = malloc(((size_t)nj + 1) * sizeof(Xform));
    f->ring = malloc(((size_t)nj + 1) * sizeof(Xform));
    f->order = malloc(((size_t)nj + 1) * sizeof(int));
    char *done = calloc((size_t)nj + 1, 1);
    if (!f->part || !f->child || !f->ring || !f->order || !done) {
        free(done);
        frames_free(f);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    /* A joint is ready once its parent part's joint is placed; each pass places at least one
     * joint unless the tree has a cycle. */
    int placed = 0;
    while (placed < nj) {
        int progress = 0;
        for (int j = 0; j < nj; j++) {
            if (done[j]) continue;
            const Joint *J = &m->joints[j];
            int pj = J->parent_part >= 0 ? m->parts[J->parent_part].joint : -1;
            if (pj >= 0 && !done[pj]) continue;
            const Xform *pa = pj >= 0 ? &f->child[pj] : &xform_identity;
            double r[9], pivot[3], one[3] = {1, 1, 1}, ring[3];
            for (int k = 0; k < 3; k++) {
                pivot[k] = J->pivot[k] + J->shift[k];
                ring[k] = coefficients ? coefficients[3 * j + k] : J->coefficient;
            }
            double rr[9];
            if (joint_matrix(J->angle, one, r) || joint_matrix(J->angle, ring, rr)) {
                free(done);
                frames_free(f);
                return geom_fail(GEOM_EINVAL, "joint %s: its ring's coefficient times the angle is not a finite angle", joint_label(m, j));
            }
            Xform local = xform_about(r, pivot);
            f->child[j] = xform_compose(pa, &local);
            local = xform_about(rr, pivot);
            f->ring[j] = xform_compose(pa, &local);
            done[j] = 1;
            f->order[placed++] = j;
            progress = 1;
        }
        if (!progress) {
            int j = 0;
            while (done[j]) j++;
            free(done);
            frames_free(f);
            return geom_fail(GEOM_EINVAL, "the joints form a cycle through joint %s",
                             joint_label(m, j));
        }
    }
    free(done);
    for (int p = 0; p < np; p++) {
        int j = m->parts[p].joint;
        f->part[p] = j >= 0 ? f->child[j] : xform_identity;
    }
    return GEOM_OK;
}

const Xform *vertex_xform(const Model *m, const Frames *f, int v)
{
    int q = m->mesh.vpart ? m->mesh.vpart[v] : 0;
    if (q >= 0) return m->nparts ? &f->part[q] : &xform_identity;
    return &f->ring[-1 - q];
}

/* ----- rings along parts --------------------------------------------------------------- */


void layout_free(Layout *L)
{
    free(L->pstart); free(L->plist); free(L->pos); free(L->center); free(L->serves);
    memset(L, 0, sizeof *L);
}

void ring_centroid(const Ring *g, const double *xyz, double c[3])
{
    c[0] = c[1] = c[2] = 0;
    for (int i = 0; i < g->n; i++)
        for (int k = 0; k < 3; k++) c[k] += xyz[3 * g->v[i] + k];
    for (int k = 0; k < 3; k++) c[k] /= g->n;
}


/* An end ring: the first or last of a part's ordered rings (seq >= 0; glue and connection
 * give a side face seq -1), the part having at least two. */
int is_end_ring(const Model *m, const Layout *L, int r)
{
    int p = m->rings[r].owner, n = part_count(L, p);
    return L->pos[r] >= 0 && n >= 2 && (L->pos[r] == 0 || L->pos[r] == n - 1);
}

typedef struct RingKey { int part, seq, ring; } RingKey;

static int ringkey_cmp(const void *a, const void *b)
{
    const RingKey *x = a, *y = b;
    if (x->part != y->part) return x->part < y->part ? -1 : 1;
    if (x->seq != y->seq) return x->seq < y->seq ? -1 : 1;
    return (x->ring > y->ring) - (x->ring < y->ring);
}

int layout_build(const Model *m, Layout *L)
{
    memset(L, 0, sizeof *L);
    int np = m->nparts, nr = m->nrings;
    L->pstart = calloc((size_t)np + 2, sizeof(int));
    L->plist = malloc(((size_t)nr + 1) * sizeof(int));
    L->pos = malloc(((size_t)nr + 1) * sizeof(int));
    L->center = malloc(3 * ((size_t)nr + 1) * sizeof(double));
    L->serves = malloc(((size_t)nr + 1) * sizeof(int));
    if (!L->pstart || !L->plist || !L->pos || !L->center || !L->serves) {
        layout_free(L);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    for (int r = 0; r < nr; r++) {
        L->pos[r] = -1;
        L->serves[r] = -1;
        ring_centroid(&m->rings[r], m->rest, L->center + 3 * r);
        if (m->rings[r].role != RING_JOINT && m->rings[r].seq >= 0) L->pstart[m->rings[r].owner + 1]++;
    }
    for (int p = 0; p < np; p++) L->pstart[p + 1] += L->pstart[p];
    /* sorted by (part, seq, ring index), so equal seqs keep ring order */
    RingKey *keys = malloc(((size_t)nr + 1) * sizeof *keys);
    if (!keys) { layout_free(L); return geom_fail(GEOM_ENOMEM, "out of memory"); }
    int nk = 0;
    for (int r = 0; r < nr; r++)
        if (m->rings[r].role != RING_JOINT && m->rings[r].seq >= 0)
            keys[nk++] = (RingKey){m->rings[r].owner, m->rings[r].seq, r};
    qsort(keys, (size_t)nk, sizeof *keys, ringkey_cmp);
    for (int k = 0; k < nk; k++) L->plist[k] = keys[k].ring;
    free(keys);
    for (int p = 0; p < np; p++)
        for (int k = L->pstart[p]; k < L->pstart[p + 1]; k++) L->pos[L->plist[k]] = k - L->pstart[p];

    /* Each control plate serves the nearest joint whose connection ring in its part is an
     * end ring (the part's rings are then ordered along that joint). */
    for (int r = 0; r < nr; r++) {
        if (m->rings[r].role != RING_CONTROL) continue;
        int p = m->rings[r].owner, best = -1;
        double bestd = 0;
        for (int j = 0; j < m->njoints; j++) {
            const Joint *J = &m->joints[j];
            int conn = J->parent_part == p ? J->parent_ring : J->child_part == p ? J->child_ring : -1;
            if (J->parent_part < 0 || J->child_part < 0) conn = -1;
            if (conn < 0 || !is_end_ring(m, L, conn)) continue;
            double d[3];
            v3_sub(d, L->center + 3 * r, L->center + 3 * J->ring);
            double dd = v3_dot(d, d);
            if (best < 0 || dd < bestd) { best = j; bestd = dd; }
        }
        L->serves[r] = best;
    }
    return GEOM_OK;
}

/* The unit direction in which a connection ring of part p moves "toward joint j": along the
 * part's axis for an end ring, toward the joint ring's centroid for a side ring. */
int toward_joint(const Model *m, const Layout *L, int r, int j, double d[3])
{
    int p = m->rings[r].owner, n = part_count(L, p);
    const int *list = L->plist + L->pstart[p];
    if (is_end_ring(m, L, r)) {
        int other = L->pos[r] == 0 ? list[n - 1] : list[0];
        v3_sub(d, L->center + 3 * r, L->center + 3 * other);
    } else {
        v3_sub(d, L->center + 3 * m->joints[j].ring, L->center + 3 * r);
    }
    return v3_normalize(d) > 0;
}
