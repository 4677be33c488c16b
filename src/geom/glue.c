/* glue.c — the joint solids (null solids), glue of solids along connection faces (resampling
 * the trunk side's loop, the band of quads, parts, rings and joints carried over and wired),
 * and connection: merging a disk of faces into one named connection face. */
#include "geom/glue.h"
#include "geom/measure.h"
#include "geom/topology.h"
#include "geom/vec3.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static char *copy_name(const char *s)
{
    size_t n = strlen(s) + 1;
    char *p = malloc(n);
    if (p) memcpy(p, s, n);
    return p;
}

static const double *rest_of(const Model *m) { return m->rest ? m->rest : m->mesh.xyz; }

void null_solid_defaults(JointSpec *s)
{
    memset(s, 0, sizeof *s);
    s->name = "joint";
    s->coefficient = 0.5;
    s->axes = AXIS_X | AXIS_Y | AXIS_Z;
    s->muscle_scale = 1;
}

int null_solid(const Plate *p, const JointSpec *spec, Model *out)
{
    memset(out, 0, sizeof *out);
    JointSpec def;
    if (!spec) null_solid_defaults(&def), spec = &def;
    if (!p || p->n < 3 || !p->xyz) return geom_fail(GEOM_EINVAL, "PLATE is not a plate");
    int bad = plate_check_points("PLATE", p->xyz, p->n);
    if (bad) return bad;
    if (!isfinite(spec->coefficient))
        return geom_fail(GEOM_EINVAL, "COEFFICIENT is not finite");
    if (spec->has_pivot && !v3_finite(spec->pivot)) return geom_fail(GEOM_EINVAL, "PIVOT is not finite");
    for (int k = 0; k < 3; k++)
        if (!isfinite(spec->limits[k][0]) || !isfinite(spec->limits[k][1]) || spec->limits[k][0] > spec->limits[k][1])
            return geom_fail(GEOM_EINVAL, "LIMITS on axis %c are not a range", "xyz"[k]);
    if (spec->volume_level < 0) return geom_fail(GEOM_EINVAL, "VOLUME-LEVEL must be >= 0");
    int n = p->n;
    Model m = {0};
    if (model_alloc(&m, n, 2, 2 * n)) goto nomem;
    m.rings = calloc(1, sizeof(Ring));
    m.named = calloc(2, sizeof(NamedFace));
    m.joints = calloc(1, sizeof(Joint));
    if (!m.rings || !m.named || !m.joints) goto nomem;
    m.nrings = 1;
    m.nnamed = 2;
    m.njoints = 1;
    memcpy(m.mesh.xyz, p->xyz, sizeof(double) * 3 * (size_t)n);
    memcpy(m.rest, p->xyz, sizeof(double) * 3 * (size_t)n);
    m.mesh.fstart[0] = 0;
    m.mesh.fstart[1] = n;
    m.mesh.fstart[2] = 2 * n;
    for (int i = 0; i < n; i++) {
        m.mesh.vpart[i] = -1;
        m.mesh.fv[i] = n - 1 - i;
        m.mesh.fv[n + i] = i;
    }
    Ring *r = &m.rings[0];
    r->role = RING_JOINT;
    r->owner = 0;
    r->seq = 0;
    r->n = n;
    if (!(r->v = malloc(sizeof(int) * (size_t)n))) goto nomem;
    for (int i = 0; i < n; i++) r->v[i] = i;
    m.named[0].face = 0;
    m.named[1].face = 1;
    if (!(m.named[0].name = copy_name("start")) || !(m.named[1].name = copy_name("end"))) goto nomem;
    Joint *j = &m.joints[0];
    if (!(j->name = copy_name(spec->name ? spec->name : "joint"))) goto nomem;
    j->ring = 0;
    j->parent_part = j->child_part = j->parent_ring = j->child_ring = -1;
    if (spec->has_pivot) v3_copy(j->pivot, spec->pivot);
    else v3_copy(j->pivot, p->center);
    j->coefficient = spec->coefficient;
    j->axes = spec->axes;
    memcpy(j->limits, spec->limits, sizeof j->limits);
    j->volume_level = spec->volume_level;
    j->level_given = spec->level_given;
    j->muscle_scale = spec->muscle_scale;
    *out = m;
    return GEOM_OK;
nomem:
    model_free(&m);
    return geom_fail(GEOM_ENOMEM, "out of memory");
}

int model_find_face(const Model *m, const char *name)
{
    for (int i = 0; i < m->nnamed; i++)
        if (strcasecmp(m->named[i].name, name) == 0) return m->named[i].face;
    return -1;
}

/* ----- resampling a face loop of a solid -------------------------------------------------- */

/* Replaces r's mesh faces, keeping everything else. */
static void set_faces(Model *r, int nf, int *fstart, int *fv)
{
    free(r->mesh.fstart);
    free(r->mesh.fv);
    r->mesh.nf = nf;
    r->mesh.fstart = fstart;
    r->mesh.fv = fv;
}

/* Grows face fa's loop of a (m vertices) to n: new vertices on its edges, in fa and in the
 * face across each edge, and in every ring running along those edges. */
static int grow_loop(Model *r, int fa, const ResamplePlan *plan)
{
    Mesh *me = &r->mesh;
    int m = MESH_DEGREE(me, fa), n = plan->n, nv = me->nv, nv2 = nv + (n - m);
    int *loop = malloc(sizeof(int) * (size_t)m), *pos = malloc(sizeof(int) * (size_t)nv);
    int *first = malloc(sizeof(int) * (size_t)m);
    double *xyz = realloc(me->xyz, sizeof(double) * 3 * (size_t)nv2);
    if (xyz) me->xyz = xyz;
    double *rest = r->rest ? realloc(r->rest, sizeof(double) * 3 * (size_t)nv2) : NULL;
    if (rest) r->rest = rest;
    int *vpart = me->vpart ? realloc(me->vpart, sizeof(int) * (size_t)nv2) : NULL;
    if (vpart) me->vpart = vpart;
    int rc = GEOM_OK;
    int *fstart = NULL, *fv = NULL;
    if (!loop || !pos || !first || !xyz || (r->rest && !rest) || (me->vpart && !vpart)) goto nomem;
    memcpy(loop, MESH_FACE(me, fa), sizeof(int) * (size_t)m);
    for (int v = 0; v < nv; v++) pos[v] = -1;
    for (int i = 0; i < m; i++) pos[loop[i]] = i;
    int k = nv;
    for (int e = 0; e < m; e++) {
        first[e] = k;
        int a = loop[e], b = loop[(e + 1) % m], c = plan->insert[e];
        for (int j = 1; j <= c; j++, k++) {
            double t = (double)j / (c + 1);
            for (int q = 0; q < 3; q++) {
                me->xyz[3 * k + q] = me->xyz[3 * a + q] + t * (me->xyz[3 * b + q] - me->xyz[3 * a + q]);
                if (rest) rest[3 * k + q] = rest[3 * a + q] + t * (rest[3 * b + q] - rest[3 * a + q]);
            }
            if (vpart) vpart[k] = vpart[a] >= 0 ? vpart[a] : vpart[b];
        }
    }
    me->nv = nv2;

    /* The new vertices of loop edge u-w, forward or backward, or none. */
#define EDGE_INSERT(u, w, out, cnt) do { \
        int pu_ = (u) < nv ? pos[u] : -1, pw_ = (w) < nv ? pos[w] : -1; \
        if (pu_ >= 0 && pw_ >= 0) { \
            if (pw_ == (pu_ + 1) % m) \
                for (int j_ = 0; j_ < plan->insert[pu_]; j_++) { if (out) (out)[cnt] = first[pu_] + j_; cnt++; } \
            else if (pu_ == (pw_ + 1) % m) \
                for (int j_ = plan->insert[pw_] - 1; j_ >= 0; j_--) { if (out) (out)[cnt] = first[pw_] + j_; cnt++; } \
        } \
    } while (0)

    int total = 0;
    for (int pass = 0; pass < 2; pass++) {
        if (pass) {
            fstart = malloc(sizeof(int) * (size_t)(me->nf + 1));
            fv = malloc(sizeof(int) * (size_t)total);
            if (!fstart || !fv) goto nomem;
        }
        int at = 0;
        for (int f = 0; f < me->nf; f++) {
            const int *v = MESH_FACE(me, f);
            int d = MESH_DEGREE(me, f);
            if (pass) fstart[f] = at;
            for (int i = 0; i < d; i++) {
                if (pass) fv[at] = v[i];
                at++;
                EDGE_INSERT(v[i], v[(i + 1) % d], pass ? fv : (int *)NULL, at);
            }
        }
        if (pass) fstart[me->nf] = at;
        total = at;
    }
    set_faces(r, me->nf, fstart, fv);
    fstart = fv = NULL;
    for (int ri = 0; ri < r->nrings; ri++) {
        Ring *g = &r->rings[ri];
        int cnt = 0;
        for (int i = 0; i < g->n; i++) {
            cnt++;
            EDGE_INSERT(g->v[i], g->v[(i + 1) % g->n], (int *)NULL, cnt);
        }
        if (cnt == g->n) continue;
        int *nvv = malloc(sizeof(int) * (size_t)cnt);
        if (!nvv) goto nomem;
        cnt = 0;
        for (int i = 0; i < g->n; i++) {
            nvv[cnt++] = g->v[i];
            EDGE_INSERT(g->v[i], g->v[(i + 1) % g->n], nvv, cnt);
        }
        free(g->v);
        g->v = nvv;
        g->n = cnt;
    }
#undef EDGE_INSERT
    goto done;
nomem:
    rc = geom_fail(GEOM_ENOMEM, "out of memory");
done:
    free(loop);
    free(pos);
    free(first);
    free(fstart);
    free(fv);
    return rc;
}

/* Shrinks face fa's loop: each removed loop vertex collapses into its kept neighbour, faces
 * follow (a face left with two vertices goes), and the removed vertices are compacted away.
 * *fa is updated. */
static int shrink_loop(Model *r, int *fa, const ResamplePlan *plan)
{
    Mesh *me = &r->mesh;
    int m = plan->m, nv = me->nv, rc = GEOM_OK;
    const int *loop = MESH_FACE(me, *fa);
    int *to = malloc(sizeof(int) * (size_t)nv), *newv = malloc(sizeof(int) * (size_t)nv);
    int *fmap = malloc(sizeof(int) * (size_t)me->nf);
    int *fstart = malloc(sizeof(int) * (size_t)(me->nf + 1)), *fv = malloc(sizeof(int) * (size_t)(me->fstart[me->nf] + 1));
    if (!to || !newv || !fmap || !fstart || !fv) { rc = geom_fail(GEOM_ENOMEM, "out of memory"); goto done; }
    for (int v = 0; v < nv; v++) to[v] = v;
    for (int k = 0; k < m - plan->n; k++) to[loop[plan->removed[k]]] = loop[plan->kept[k]];
    int nv2 = 0;
    for (int v = 0; v < nv; v++) newv[v] = to[v] == v ? nv2++ : -1;
    for (int v = 0; v < nv; v++) {
        int w = v;
        while (to[w] != w) w = to[w];
        newv[v] = newv[w];
    }
    int nf2 = 0, at = 0;
    for (int f = 0; f < me->nf; f++) {
        const int *v = MESH_FACE(me, f);
        int d = MESH_DEGREE(me, f), s = at;
        for (int i = 0; i < d; i++) {
            int x = newv[v[i]];
            if (at > s && fv[at - 1] == x) continue;
            fv[at++] = x;
        }
        while (at - s > 1 && fv[at - 1] == fv[s]) at--;
        if (at - s < 3) { at = s; fmap[f] = -1; continue; }
        for (int i = s; i < at; i++)
            for (int j = i + 1; j < at; j++)
                if (fv[i] == fv[j]) { rc = geom_fail(GEOM_EINVAL, "resampling the connection face pinches face %d", f); goto done; }
        fstart[nf2] = s;
        fmap[f] = nf2++;
    }
    fstart[nf2] = at;
    for (int i = 0; i < r->nnamed; i++) {
        int f = r->named[i].face;
        if (f >= 0 && f < me->nf && fmap[f] < 0) {
            rc = geom_fail(GEOM_EINVAL, "resampling the connection face removes the face named %s", r->named[i].name);
            goto done;
        }
    }
    for (int ri = 0; ri < r->nrings; ri++) {
        Ring *g = &r->rings[ri];
        int cnt = 0;
        for (int i = 0; i < g->n; i++) {
            int x = newv[g->v[i]];
            if (cnt > 0 && g->v[cnt - 1] == x) continue;
            g->v[cnt++] = x;
        }
        while (cnt > 1 && g->v[cnt - 1] == g->v[0]) cnt--;
        if (cnt < 3) { rc = geom_fail(GEOM_EINVAL, "resampling the connection face collapses ring %d", ri); goto done; }
        g->n = cnt;
    }
    for (int i = 0; i < r->nnamed; i++) r->named[i].face = fmap[r->named[i].face];
    *fa = fmap[*fa];
    for (int v = 0; v < nv; v++) {
        if (to[v] != v) continue;
        int k = newv[v];
        memmove(me->xyz + 3 * k, me->xyz + 3 * v, sizeof(double) * 3);
        if (r->rest) memmove(r->rest + 3 * k, r->rest + 3 * v, sizeof(double) * 3);
        if (me->vpart) me->vpart[k] = me->vpart[v];
    }
    me->nv = nv2;
    set_faces(r, nf2, fstart, fv);
    fstart = fv = NULL;
done:
    free(to);
    free(newv);
    free(fmap);
    free(fstart);
    free(fv);
    return rc;
}

/* A copy of a whose face fa has n vertices. */
static int resample_face(const Model *a, int fa, int n, Model *out, int *fa_out)
{
    int m = MESH_DEGREE(&a->mesh, fa);
    double *pts = malloc(sizeof(double) * 3 * (size_t)m);
    if (!pts) return geom_fail(GEOM_ENOMEM, "out of memory");
    const double *rest = rest_of(a);
    for (int i = 0; i < m; i++) v3_copy(pts + 3 * i, rest + 3 * MESH_FACE(&a->mesh, fa)[i]);
    ResamplePlan plan;
    int rc = resample_plan(pts, m, n, &plan);
    free(pts);
    if (rc) return rc;
    rc = model_copy(a, out);
    if (rc) { resample_plan_free(&plan); return rc; }
    *fa_out = fa;
    rc = n > m ? grow_loop(out, fa, &plan) : shrink_loop(out, fa_out, &plan);
    resample_plan_free(&plan);
    if (rc) model_free(out);
    return rc;
}

/* ----- which way a part runs ----------------------------------------------------------- */

static int is_null_solid(const Model *m)
{
    return m->nparts == 0 && m->njoints == 1 && m->mesh.nf == 2;
}

/* Face f at rest: its centroid, unit outward normal and mean radius. */
static void face_frame(const Model *m, int f, double c[3], double n[3], double *radius)
{
    const double *xyz = rest_of(m);
    const int *v = MESH_FACE(&m->mesh, f);
    int d = MESH_DEGREE(&m->mesh, f);
    c[0] = c[1] = c[2] = 0;
    for (int i = 0; i < d; i++) v3_add(c, c, xyz + 3 * v[i]);
    v3_scale(c, c, 1.0 / d);
    polygon_newell(xyz, v, d, 1, n);
    double len = v3_len(n);
    if (len > 0) v3_scale(n, n, 1 / len);
    double r = 0;
    for (int i = 0; i < d; i++) r += v3_dist(c, xyz + 3 * v[i]);
    *radius = r / d;
}

/* Whether gluing face fa of a to face fb of b makes a sound band: the faces look at each
 * other (outward normals opposed) and neither lies behind the other, up to a tenth of
 * their size. Otherwise the band runs back through one of the solids and the result is an
 * inside-out, self-crossing bottle. */
static int faces_meet(const Model *a, int fa, const Model *b, int fb)
{
    double ca[3], na[3], cb[3], nb[3], ra, rb, d[3];
    face_frame(a, fa, ca, na, &ra);
    face_frame(b, fb, cb, nb, &rb);
    v3_sub(d, cb, ca);
    double tol = 0.1 * (ra + rb);
    return v3_dot(na, nb) < 0 && v3_dot(d, na) >= -tol && v3_dot(d, nb) <= tol;
}

/* A single skinned part whose "start" and "end" faces can be exchanged. */
static int turnable(const Model *m)
{
    return m->nparts == 1 && m->njoints == 0 && model_find_face(m, "start") >= 0
        && model_find_face(m, "end") >= 0;
}

/* Turns a single part end for end: its "start" and "end" exchange names and its rings'
 * order along the part is reversed. */
static int turn_part(Model *m)
{
    int s = -1, e = -1, maxseq = -1;
    for (int i = 0; i < m->nnamed; i++) {
        if (strcasecmp(m->named[i].name, "start") == 0) s = i;
        else if (strcasecmp(m->named[i].name, "end") == 0) e = i;
    }
    if (s < 0 || e < 0) return geom_fail(GEOM_EINVAL, "a part to turn needs a start and an end");
    int t = m->named[s].face;
    m->named[s].face = m->named[e].face;
    m->named[e].face = t;
    for (int r = 0; r < m->nrings; r++)
        if (m->rings[r].seq > maxseq) maxseq = m->rings[r].seq;
    for (int r = 0; r < m->nrings; r++)
        if (m->rings[r].seq >= 0) m->rings[r].seq = maxseq - m->rings[r].seq;
    return GEOM_OK;
}

/* For gluing face fa of a (the result so far; its start may be used instead of fa when
 * may_turn_a) to b's start fb: which of the two to turn end for end so that the faces meet,
 * preferring to turn nothing, then b, then a, then both. No way is GEOM_EINVAL. */
static int choose_turn(const Model *a, int fa, int may_turn_a, const Model *b, int fb,
                       int *turn_a, int *turn_b, int step)
{
    *turn_a = *turn_b = 0;
    if (faces_meet(a, fa, b, fb)) return GEOM_OK;
    int a_ok = may_turn_a && turnable(a), b_ok = turnable(b);
    int sa = a_ok ? model_find_face(a, "start") : -1, eb = b_ok ? model_find_face(b, "end") : -1;
    if (b_ok && faces_meet(a, fa, b, eb)) { *turn_b = 1; return GEOM_OK; }
    if (a_ok && faces_meet(a, sa, b, fb)) { *turn_a = 1; return GEOM_OK; }
    if (a_ok && b_ok && faces_meet(a, sa, b, eb)) { *turn_a = *turn_b = 1; return GEOM_OK; }
    return geom_fail(GEOM_EINVAL, "solid %d's start face does not face the face it is glued to "
                     "(a part skinned the other way, or placed behind it): the band would turn the "
                     "solid inside out", step + 1);
}

/* ----- glue ------------------------------------------------------------------------------ */

/* The ring whose vertices are exactly the loop's, or -1. */
static int ring_on_loop(const Model *m, const int *loop, int n, char *mark)
{
    for (int i = 0; i < n; i++) mark[loop[i]] = 1;
    int found = -1;
    for (int ri = 0; ri < m->nrings && found < 0; ri++) {
        const Ring *g = &m->rings[ri];
        if (g->n != n) continue;
        int all = 1;
        for (int i = 0; i < n && all; i++) all = g->v[i] >= 0 && g->v[i] < m->mesh.nv && mark[g->v[i]];
        if (all) found = ri;
    }
    for (int i = 0; i < n; i++) mark[loop[i]] = 0;
    return found;
}

/* The part most of the loop's vertices belong to, or -1 (a joint ring). */
static int loop_part(const Model *m, const int *loop, int n)
{
    int best = -1, best_count = 0;
    if (!m->mesh.vpart) return m->nparts > 0 ? 0 : -1;
    for (int i = 0; i < n; i++) {
        int p = m->mesh.vpart[loop[i]], c = 0;
        if (p < 0) continue;
        for (int j = 0; j < n; j++) c += m->mesh.vpart[loop[j]] == p;
        if (c > best_count || (c == best_count && p < best)) best = p, best_count = c;
    }
    return best;
}

/* A name for A's face f, called `name` in A and in B too, that neither A's other faces,
 * B's faces (but the glued fa, fb) nor the first n names of r have: "PART-NAME" after the
 * part owning most of the face's vertices, then "PART-NAME-2" ... */
static char *unique_face_name(const Model *r, int n, const Model *a, int fa, const Model *b, int fb,
                              int f, const char *name)
{
    int part = loop_part(a, MESH_FACE(&a->mesh, f), MESH_DEGREE(&a->mesh, f));
    const char *pn = part >= 0 && part < a->nparts ? a->parts[part].name : "face";
    size_t len = strlen(pn) + strlen(name) + 24;
    char *out = malloc(len);
    if (!out) return NULL;
    for (int k = 1;; k++) {
        if (k == 1) snprintf(out, len, "%s-%s", pn, name);
        else snprintf(out, len, "%s-%s-%d", pn, name, k);
        int clash = 0;
        for (int i = 0; i < a->nnamed && !clash; i++)
            clash = a->named[i].face != fa && strcasecmp(a->named[i].name, out) == 0;
        for (int i = 0; i < b->nnamed && !clash; i++)
            clash = b->named[i].face != fb && strcasecmp(b->named[i].name, out) == 0;
        for (int i = 0; i < n && !clash; i++) clash = strcasecmp(r->named[i].name, out) == 0;
        if (!clash) return out;
    }
}

static int glue_pair(const Model *a0, int fa0, const Model *b, int fb, Model *out)
{
    memset(out, 0, sizeof *out);
    int n = MESH_DEGREE(&b->mesh, fb), rc;
    Model a;
    int fa = fa0;
    if (MESH_DEGREE(&a0->mesh, fa0) != n) rc = resample_face(a0, fa0, n, &a, &fa);
    else rc = model_copy(a0, &a), fa = fa0;
    if (rc) return rc;

    const Mesh *ma = &a.mesh, *mb = &b->mesh;
    const int *la = MESH_FACE(ma, fa), *lb = MESH_FACE(mb, fb);
    const double *ra = rest_of(&a), *rb = rest_of(b);
    int nva = ma->nv, nvb = mb->nv, nv = nva + nvb;
    int npa = a.nparts, nra = a.nrings, nja = a.njoints;
    Model r = {0};
    char *mark = calloc((size_t)(nva > nvb ? nva : nvb) + 1, 1);
    if (!mark) goto nomem;
    int ring_a = ring_on_loop(&a, la, n, mark), ring_b = ring_on_loop(b, lb, n, mark);
    free(mark);
    int joint_a = ring_a >= 0 && a.rings[ring_a].role == RING_JOINT;
    int joint_b = ring_b >= 0 && b->rings[ring_b].role == RING_JOINT;
    if (joint_a && joint_b) {
        model_free(&a);
        return geom_fail(GEOM_EINVAL, "two joint solids cannot be glued to each other directly");
    }
    int part_a = ring_a >= 0 && !joint_a ? a.rings[ring_a].owner : loop_part(&a, la, n);
    int part_b = ring_b >= 0 && !joint_b ? b->rings[ring_b].owner : loop_part(b, lb, n);

    /* Partners: a_i with b_(s - i); the offset with the least summed squared distance. */
    int s_best = 0;
    double best = INFINITY;
    for (int s = 0; s < n; s++) {
        double cost = 0;
        for (int i = 0; i < n; i++) cost += v3_dist2(ra + 3 * la[i], rb + 3 * lb[((s - i) % n + n) % n]);
        if (cost < best * (1 - 1e-12)) best = cost, s_best = s;
    }

    /* mesh */
    int nf = ma->nf - 1 + mb->nf - 1 + n;
    int nfv = ma->fstart[ma->nf] - n + mb->fstart[mb->nf] - n + 4 * n;
    if (model_alloc(&r, nv, nf, nfv)) goto nomem;
    memcpy(r.mesh.xyz, ma->xyz, sizeof(double) * 3 * (size_t)nva);
    memcpy(r.mesh.xyz + 3 * nva, mb->xyz, sizeof(double) * 3 * (size_t)nvb);
    memcpy(r.rest, ra, sizeof(double) * 3 * (size_t)nva);
    memcpy(r.rest + 3 * nva, rb, sizeof(double) * 3 * (size_t)nvb);
    for (int v = 0; v < nva; v++) r.mesh.vpart[v] = ma->vpart ? ma->vpart[v] : 0;
    for (int v = 0; v < nvb; v++) {
        int p = mb->vpart ? mb->vpart[v] : 0;
        r.mesh.vpart[nva + v] = p >= 0 ? p + npa : -1 - ((-1 - p) + nja);
    }
    int f2 = 0, at = 0;
    for (int f = 0; f < ma->nf; f++) {
        if (f == fa) continue;
        r.mesh.fstart[f2++] = at;
        for (int i = 0; i < MESH_DEGREE(ma, f); i++) r.mesh.fv[at++] = MESH_FACE(ma, f)[i];
    }
    for (int f = 0; f < mb->nf; f++) {
        if (f == fb) continue;
        r.mesh.fstart[f2++] = at;
        for (int i = 0; i < MESH_DEGREE(mb, f); i++) r.mesh.fv[at++] = nva + MESH_FACE(mb, f)[i];
    }
    for (int i = 0; i < n; i++) {
        r.mesh.fstart[f2++] = at;
        r.mesh.fv[at++] = la[i];
        r.mesh.fv[at++] = la[(i + 1) % n];
        r.mesh.fv[at++] = nva + lb[((s_best - i - 1) % n + n) % n];
        r.mesh.fv[at++] = nva + lb[((s_best - i) % n + n) % n];
    }
    r.mesh.fstart[f2] = at;

    /* parts */
    r.nparts = npa + b->nparts;
    if (r.nparts && !(r.parts = calloc((size_t)r.nparts, sizeof(Part)))) goto nomem_count;
    for (int i = 0; i < r.nparts; i++) {
        const Part *p = i < npa ? &a.parts[i] : &b->parts[i - npa];
        if (!(r.parts[i].name = copy_name(p->name))) goto nomem;
        r.parts[i].joint = p->joint < 0 ? -1 : p->joint + (i < npa ? 0 : nja);
    }
    /* rings */
    int new_ring_a = ring_a < 0, new_ring_b = ring_b < 0;
    int nr = nra + b->nrings + new_ring_a + new_ring_b;
    if (nr && !(r.rings = calloc((size_t)nr, sizeof(Ring)))) goto nomem_count;
    r.nrings = nr;
    for (int i = 0; i < nra + b->nrings; i++) {
        int from_b = i >= nra;
        const Ring *g = from_b ? &b->rings[i - nra] : &a.rings[i];
        Ring *h = &r.rings[i];
        *h = *g;
        h->v = NULL;
        if (from_b && g->owner >= 0) h->owner = g->owner + (g->role == RING_JOINT ? nja : npa);
        if (!(h->v = malloc(sizeof(int) * (size_t)g->n))) goto nomem;
        for (int k = 0; k < g->n; k++) h->v[k] = g->v[k] + (from_b ? nva : 0);
    }
    int conn_a = new_ring_a ? nra + b->nrings : ring_a;
    int conn_b = new_ring_b ? nra + b->nrings + new_ring_a : nra + ring_b;
    for (int side = 0; side < 2; side++) {
        int idx = side ? conn_b : conn_a, fresh = side ? new_ring_b : new_ring_a;
        Ring *h = &r.rings[idx];
        if (fresh) {
            h->role = RING_CONNECTION;
            h->owner = side ? (part_b >= 0 ? part_b + npa : -1) : part_a;
            h->seq = -1;
            h->n = n;
            if (!(h->v = malloc(sizeof(int) * (size_t)n))) goto nomem;
            for (int k = 0; k < n; k++) h->v[k] = side ? nva + lb[k] : la[k];
        } else if (h->role != RING_JOINT) {
            h->role = RING_CONNECTION;
        }
    }
    /* joints */
    r.njoints = nja + b->njoints;
    if (r.njoints && !(r.joints = calloc((size_t)r.njoints, sizeof(Joint)))) goto nomem_count;
    for (int i = 0; i < r.njoints; i++) {
        int from_b = i >= nja;
        const Joint *j = from_b ? &b->joints[i - nja] : &a.joints[i];
        Joint *k = &r.joints[i];
        *k = *j;
        k->name = NULL;
        if (!(k->name = copy_name(j->name))) goto nomem;
        if (from_b) {
            k->ring += nra;
            if (k->parent_part >= 0) k->parent_part += npa;
            if (k->child_part >= 0) k->child_part += npa;
            if (k->parent_ring >= 0) k->parent_ring += nra;
            if (k->child_ring >= 0) k->child_ring += nra;
        }
    }
    if (joint_b) {
        Joint *j = &r.joints[b->rings[ring_b].owner + nja];
        j->parent_part = part_a;
        j->parent_ring = conn_a;
    }
    if (joint_a) {
        int ji = a.rings[ring_a].owner;
        Joint *j = &r.joints[ji];
        j->child_part = part_b >= 0 ? part_b + npa : -1;
        j->child_ring = conn_b;
        for (int i = npa; i < r.nparts; i++)
            if (r.parts[i].joint < 0) r.parts[i].joint = ji;
    } else if (!joint_b && part_a >= 0) {
        /* glued directly: B's trunk-group parts move with the part they are glued to */
        int ji = r.parts[part_a].joint;
        for (int i = npa; i < r.nparts; i++)
            if (r.parts[i].joint < 0) r.parts[i].joint = ji;
    }
    /* named faces: B's keep their names; one of A's that B also uses (an "end" left by an
     * earlier chain) is renamed PART-NAME after the part owning it, so that every free face
     * keeps a name of its own */
    int nn = 0;
    if (!(r.named = calloc((size_t)(a.nnamed + b->nnamed + 1), sizeof(NamedFace)))) goto nomem_count;
    for (int i = 0; i < a.nnamed; i++) {
        int f = a.named[i].face;
        if (f == fa) continue;
        r.named[nn].face = f < fa ? f : f - 1;
        int taken = 0;
        for (int k = 0; k < b->nnamed; k++)
            if (b->named[k].face != fb && strcasecmp(b->named[k].name, a.named[i].name) == 0) taken = 1;
        r.named[nn].name = taken ? unique_face_name(&r, nn, &a, fa, b, fb, f, a.named[i].name)
                                 : copy_name(a.named[i].name);
        if (!r.named[nn].name) goto nomem_named;
        nn++;
    }
    for (int i = 0; i < b->nnamed; i++) {
        int f = b->named[i].face;
        if (f == fb) continue;
        r.named[nn].face = ma->nf - 1 + (f < fb ? f : f - 1);
        if (!(r.named[nn].name = copy_name(b->named[i].name))) goto nomem_named;
        nn++;
    }
    r.nnamed = nn;
    model_free(&a);
    *out = r;
    return GEOM_OK;
nomem_named:
    r.nnamed = nn;
    goto nomem;
nomem_count:
    /* an array failed before its count was meaningful */
    if (!r.parts) r.nparts = 0;
    if (!r.rings) r.nrings = 0;
    if (!r.joints) r.njoints = 0;
nomem:
    model_free(&r);
    model_free(&a);
    return geom_fail(GEOM_ENOMEM, "out of memory");
}

/* The Newell normal (not normalised) of face f at rest. */
static void face_normal_rest(const Model *m, int f, double nrm[3])
{
    polygon_newell(rest_of(m), MESH_FACE(&m->mesh, f), MESH_DEGREE(&m->mesh, f), 1, nrm);
}

/* A null solid's two faces are one plate seen from both sides, so either may be the one
 * glued: the one facing the face it meets (outward normals opposed) is. When its "start"
 * faces the same way as A's face, the copy in *swapped has the two names exchanged and the
 * function returns 1. */
static int orient_null_solid(const Model *a, int fa, const Model *b, int fb, Model *swapped, int *rc)
{
    *rc = GEOM_OK;
    if (b->nparts != 0 || b->njoints != 1 || b->mesh.nf != 2 || b->nnamed != 2) return 0;
    double na[3], nb[3];
    face_normal_rest(a, fa, na);
    face_normal_rest(b, fb, nb);
    if (v3_dot(na, nb) <= 0) return 0;
    if ((*rc = model_copy(b, swapped))) return 0;
    char *t = swapped->named[0].name;
    swapped->named[0].name = swapped->named[1].name;
    swapped->named[1].name = t;
    return 1;
}

int glue(const Model *const *solids, int ns, const char *at, Model *out)
{
    memset(out, 0, sizeof *out);
    if (ns < 2) return geom_fail(GEOM_EINVAL, "needs at least 2 solids, got %d", ns);
    for (int i = 0; i < ns; i++)
        if (!solids[i] || !solids[i]->mesh.fstart)
            return geom_fail(GEOM_EINVAL, "argument %d is not a solid", i + 1);
    Model cur;
    int rc = model_copy(solids[0], &cur);
    if (rc) return rc;
    for (int i = 1; i < ns; i++) {
        const char *face_name = i == 1 && at ? at : "end";
        int fa = model_find_face(&cur, face_name), fb = model_find_face(solids[i], "start");
        if (fa < 0) {
            model_free(&cur);
            if (i == 1) return geom_fail(GEOM_EINVAL, "solid 1 has no face named %s", face_name);
            return geom_fail(GEOM_EINVAL, "the solids glued before argument %d leave no face named end", i + 1);
        }
        if (fb < 0) {
            model_free(&cur);
            return geom_fail(GEOM_EINVAL, "solid %d has no face named start", i + 1);
        }
        Model next, flipped;
        int flip = orient_null_solid(&cur, fa, solids[i], fb, &flipped, &rc);
        if (rc) { model_free(&cur); return rc; }
        if (!flip && !is_null_solid(&cur) && !is_null_solid(solids[i])) {
            /* a part skinned the other way: turn it, or refuse */
            int turn_a = 0, turn_b = 0;
            rc = choose_turn(&cur, fa, i == 1 && !at, solids[i], fb, &turn_a, &turn_b, i);
            if (rc) { model_free(&cur); return rc; }
            if (turn_a) {
                if ((rc = turn_part(&cur))) { model_free(&cur); return rc; }
                fa = model_find_face(&cur, "end");
            }
            if (turn_b) {
                if ((rc = model_copy(solids[i], &flipped))) { model_free(&cur); return rc; }
                if ((rc = turn_part(&flipped))) { model_free(&flipped); model_free(&cur); return rc; }
                flip = 1;
            }
        }
        if (flip) {
            fb = model_find_face(&flipped, "start");
            rc = glue_pair(&cur, fa, &flipped, fb, &next);
            model_free(&flipped);
        } else {
            rc = glue_pair(&cur, fa, solids[i], fb, &next);
        }
        model_free(&cur);
        if (rc) return rc;
        cur = next;
    }
    /* Inputs that were not closed manifolds (a mesh read from a file) leave a result that is
     * not one either: say so here rather than in the first subdivision. */
    MeshCheck chk;
    rc = mesh_check(&cur.mesh, &chk);
    if (!rc && !mesh_check_ok(&chk)) {
        char what[200];
        mesh_check_describe(&chk, what, sizeof what);
        rc = geom_fail(GEOM_EINVAL, "the result is not a closed oriented manifold (%s)", what);
    }
    if (rc) { model_free(&cur); return rc; }
    *out = cur;
    return GEOM_OK;
}

/* ----- connection --------------------------------------------------------------------- */

typedef struct Edge2 { int a, b, f; } Edge2;   /* directed edge a->b of selected face f */

static int edge2_cmp(const void *x, const void *y)
{
    const Edge2 *p = x, *q = y;
    if (p->a != q->a) return p->a < q->a ? -1 : 1;
    return (p->b > q->b) - (p->b < q->b);
}

static int edge2_find(const Edge2 *e, int n, int a, int b)
{
    Edge2 key = {a, b, 0};
    const Edge2 *hit = bsearch(&key, e, (size_t)n, sizeof *e, edge2_cmp);
    return hit ? (int)(hit - e) : -1;
}

static int uf_root(int *p, int x)
{
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
}

int connection(const Model *m, const int *faces, int nsel, const char *name, Model *out)
{
    memset(out, 0, sizeof *out);
    const Mesh *me = &m->mesh;
    if (!name || !*name) return geom_fail(GEOM_EINVAL, "NAME must not be empty");
    if (nsel < 1) return geom_fail(GEOM_EINVAL, "FACES is empty");
    if (model_find_face(m, name) >= 0) return geom_fail(GEOM_EINVAL, "a face named %s exists already", name);
    int rc = GEOM_OK;
    char *sel = calloc((size_t)me->nf + 1, 1), *onb = calloc((size_t)me->nv + 1, 1), *used = calloc((size_t)me->nv + 1, 1);
    int *newv = malloc(sizeof(int) * ((size_t)me->nv + 1)), *uf = malloc(sizeof(int) * ((size_t)nsel + 1));
    int *next = malloc(sizeof(int) * ((size_t)me->nv + 1)), *loop = NULL;
    Edge2 *e = NULL;
    Model r = {0};
    if (!sel || !onb || !used || !newv || !uf || !next) goto nomem;
    int ne = 0;
    for (int i = 0; i < nsel; i++) {
        int f = faces[i];
        if (f < 0 || f >= me->nf) { rc = geom_fail(GEOM_EINVAL, "face %d is out of range (0 .. %d)", f, me->nf - 1); goto done; }
        if (sel[f]) { rc = geom_fail(GEOM_EINVAL, "face %d is listed twice", f); goto done; }
        sel[f] = 1;
        ne += MESH_DEGREE(me, f);
    }
    for (int i = 0; i < m->nnamed; i++)
        if (sel[m->named[i].face]) { rc = geom_fail(GEOM_EINVAL, "face %d is the named face %s", m->named[i].face, m->named[i].name); goto done; }
    if (!(e = malloc(sizeof(Edge2) * (size_t)ne))) goto nomem;
    int k = 0;
    for (int i = 0; i < nsel; i++) {
        const int *v = MESH_FACE(me, faces[i]);
        int d = MESH_DEGREE(me, faces[i]);
        for (int j = 0; j < d; j++) e[k++] = (Edge2){v[j], v[(j + 1) % d], i}, used[v[j]] = 1;
    }
    qsort(e, (size_t)ne, sizeof *e, edge2_cmp);
    for (int i = 1; i < ne; i++)
        if (e[i].a == e[i - 1].a && e[i].b == e[i - 1].b) { rc = geom_fail(GEOM_EINVAL, "the faces are not consistently oriented (edge %d-%d twice)", e[i].a, e[i].b); goto done; }
    /* connected across shared edges */
    for (int i = 0; i < nsel; i++) uf[i] = i;
    for (int i = 0; i < ne; i++) {
        int t = edge2_find(e, ne, e[i].b, e[i].a);
        if (t >= 0) { int x = uf_root(uf, e[i].f), y = uf_root(uf, e[t].f); uf[x] = y; }
    }
    for (int i = 1; i < nsel; i++)
        if (uf_root(uf, i) != uf_root(uf, 0)) { rc = geom_fail(GEOM_EINVAL, "the faces are not connected, so not a disk"); goto done; }
    /* boundary: directed edges without their reverse; one simple loop */
    int nb = 0, interior = 0, start = -1;
    for (int v = 0; v < me->nv; v++) next[v] = -1;
    for (int i = 0; i < ne; i++) {
        if (edge2_find(e, ne, e[i].b, e[i].a) >= 0) { interior++; continue; }
        if (next[e[i].a] >= 0) { rc = geom_fail(GEOM_EINVAL, "the faces meet at vertex %d only, so not a disk", e[i].a); goto done; }
        next[e[i].a] = e[i].b;
        onb[e[i].a] = 1;
        nb++;
        if (start < 0 || e[i].a < start) start = e[i].a;
    }
    if (nb < 3) { rc = geom_fail(GEOM_EINVAL, "the faces have no boundary, so not a disk"); goto done; }
    if (!(loop = malloc(sizeof(int) * (size_t)nb))) goto nomem;
    int len = 0, v = start;
    do {
        if (len == nb || v < 0) break;
        loop[len++] = v;
        v = next[v];
    } while (v != start);
    if (v != start) len = nb + 1;
    if (len != nb) { rc = geom_fail(GEOM_EINVAL, "the faces' boundary is %s loop, so not a disk", len < nb ? "more than one" : "not a"); goto done; }
    int nvs = 0;
    for (int v = 0; v < me->nv; v++) nvs += used[v];
    if (nvs - (interior / 2 + nb) + nsel != 1) { rc = geom_fail(GEOM_EINVAL, "the faces are not a disk (Euler characteristic %d)", nvs - (interior / 2 + nb) + nsel); goto done; }
    /* vertices inside the disk must be used by no other face */
    for (int f = 0; f < me->nf; f++) {
        if (sel[f]) continue;
        for (int i = 0; i < MESH_DEGREE(me, f); i++) {
            int v = MESH_FACE(me, f)[i];
            if (used[v] && !onb[v]) { rc = geom_fail(GEOM_EINVAL, "vertex %d inside the faces is used by face %d", v, f); goto done; }
        }
    }
    /* build */
    int nv2 = 0;
    for (int v = 0; v < me->nv; v++) newv[v] = used[v] && !onb[v] ? -1 : nv2++;
    int nf2 = me->nf - nsel + 1, nfv = me->fstart[me->nf] - ne + nb;
    if (model_alloc(&r, nv2, nf2, nfv)) goto nomem;
    for (int v = 0; v < me->nv; v++) {
        if (newv[v] < 0) continue;
        v3_copy(r.mesh.xyz + 3 * newv[v], me->xyz + 3 * v);
        v3_copy(r.rest + 3 * newv[v], rest_of(m) + 3 * v);
        r.mesh.vpart[newv[v]] = me->vpart ? me->vpart[v] : 0;
    }
    int f2 = 0, at = 0;
    int *facemap = malloc(sizeof(int) * (size_t)me->nf);
    if (!facemap) goto nomem;
    for (int f = 0; f < me->nf; f++) {
        if (sel[f]) { facemap[f] = -1; continue; }
        facemap[f] = f2;
        r.mesh.fstart[f2++] = at;
        for (int i = 0; i < MESH_DEGREE(me, f); i++) r.mesh.fv[at++] = newv[MESH_FACE(me, f)[i]];
    }
    r.mesh.fstart[f2++] = at;
    for (int i = 0; i < nb; i++) r.mesh.fv[at++] = newv[loop[i]];
    r.mesh.fstart[f2] = at;
    /* copy the rest of the model, then fix indices */
    r.nparts = m->nparts;
    if (m->nparts && !(r.parts = calloc((size_t)m->nparts, sizeof(Part)))) { r.nparts = 0; free(facemap); goto nomem; }
    for (int i = 0; i < m->nparts; i++) {
        r.parts[i].joint = m->parts[i].joint;
        if (!(r.parts[i].name = copy_name(m->parts[i].name))) { free(facemap); goto nomem; }
    }
    int *ringmap = malloc(sizeof(int) * ((size_t)m->nrings + 1));
    r.rings = calloc((size_t)m->nrings + 1, sizeof(Ring));
    if (!ringmap || !r.rings) { free(ringmap); free(facemap); goto nomem; }
    int nr = 0;
    for (int i = 0; i < m->nrings; i++) {
        const Ring *g = &m->rings[i];
        int cnt = 0;
        for (int q = 0; q < g->n; q++) cnt += newv[g->v[q]] >= 0;
        if (cnt < 3) { ringmap[i] = -1; continue; }
        Ring *h = &r.rings[nr];
        *h = *g;
        if (!(h->v = malloc(sizeof(int) * (size_t)cnt))) { r.nrings = nr; free(ringmap); free(facemap); goto nomem; }
        h->n = 0;
        for (int q = 0; q < g->n; q++)
            if (newv[g->v[q]] >= 0) h->v[h->n++] = newv[g->v[q]];
        ringmap[i] = nr++;
    }
    Ring *h = &r.rings[nr];
    h->role = RING_CONNECTION;
    h->owner = loop_part(m, loop, nb);
    h->seq = -1;
    h->n = nb;
    if (!(h->v = malloc(sizeof(int) * (size_t)nb))) { r.nrings = nr; free(ringmap); free(facemap); goto nomem; }
    for (int i = 0; i < nb; i++) h->v[i] = newv[loop[i]];
    r.nrings = nr + 1;
    r.njoints = m->njoints;
    if (m->njoints && !(r.joints = calloc((size_t)m->njoints, sizeof(Joint)))) { r.njoints = 0; free(ringmap); free(facemap); goto nomem; }
    for (int i = 0; i < m->njoints; i++) {
        Joint *j = &r.joints[i];
        *j = m->joints[i];
        j->name = NULL;
        if (!(j->name = copy_name(m->joints[i].name))) { free(ringmap); free(facemap); goto nomem; }
        if (ringmap[j->ring] < 0) {
            free(ringmap);
            free(facemap);
            rc = geom_fail(GEOM_EINVAL, "the faces swallow the ring of joint %s", j->name);
            goto done;
        }
        j->ring = ringmap[j->ring];
        if (j->parent_ring >= 0) j->parent_ring = ringmap[j->parent_ring];
        if (j->child_ring >= 0) j->child_ring = ringmap[j->child_ring];
    }
    free(ringmap);
    r.named = calloc((size_t)m->nnamed + 1, sizeof(NamedFace));
    if (!r.named) { free(facemap); goto nomem; }
    for (int i = 0; i < m->nnamed; i++) {
        r.named[i].face = facemap[m->named[i].face];
        if (!(r.named[i].name = copy_name(m->named[i].name))) { r.nnamed = i; free(facemap); goto nomem; }
        r.nnamed = i + 1;
    }
    free(facemap);
    r.named[r.nnamed].face = nf2 - 1;
    if (!(r.named[r.nnamed].name = copy_name(name))) goto nomem;
    r.nnamed++;
    *out = r;
    memset(&r, 0, sizeof r);
    goto done;
nomem:
    rc = geom_fail(GEOM_ENOMEM, "out of memory");
done:
    model_free(&r);
    free(sel);
    free(onb);
    free(used);
    free(newv);
    free(uf);
    free(next);
    free(loop);
    free(e);
    return rc;
}
