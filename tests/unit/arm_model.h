/* arm_model.h — hand-built test solids for the posing tests and benchmark: a chain of
 * hexagonal rings along +x (parts and joint rings), with caps at both ends, as skin and glue
 * would leave it. Only mesh.h types; the solid owns heap memory freed by model_free. */
#ifndef DESSIN_ARM_MODEL_H
#define DESSIN_ARM_MODEL_H

#include "geom/mesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* One ring of the chain: at x, radius r; owner is a part index, or a joint index for
 * RING_JOINT. */
typedef struct RingSpec { double x, r; int owner, role; } RingSpec;

static char *arm_strdup(const char *s)
{
    char *p = malloc(strlen(s) + 1);
    strcpy(p, s);
    return p;
}

/* Ring k's vertex i sits at (x, r cos(60 i), r sin(60 i)) (sides = 6). Each joint's pivot is
 * its ring's centroid, coefficient 0.5. Part p hangs below the joint ring just before its
 * first ring, if any. */
static void arm_build(Model *m, const RingSpec *rs, int nrings, int sides,
                      const char *const *part_names, int nparts,
                      const char *const *joint_names, int njoints)
{
    memset(m, 0, sizeof *m);
    int nv = nrings * sides, nf = 2 + (nrings - 1) * sides;
    Mesh *me = &m->mesh;
    me->nv = nv;
    me->nf = nf;
    me->xyz = malloc(3 * (size_t)nv * sizeof(double));
    me->vpart = malloc((size_t)nv * sizeof(int));
    me->fstart = malloc(((size_t)nf + 1) * sizeof(int));
    me->fv = malloc((2 * (size_t)sides + 4 * (size_t)(nrings - 1) * sides) * sizeof(int));
    for (int k = 0; k < nrings; k++)
        for (int i = 0; i < sides; i++) {
            double a = 2 * 3.14159265358979323846 * i / sides;
            double *p = me->xyz + 3 * (k * sides + i);
            p[0] = rs[k].x; p[1] = rs[k].r * cos(a); p[2] = rs[k].r * sin(a);
            me->vpart[k * sides + i] = rs[k].role == RING_JOINT ? -1 - rs[k].owner : rs[k].owner;
        }
    int f = 0, w = 0;
    me->fstart[f++] = w;                                   /* start cap, facing -x */
    for (int i = sides - 1; i >= 0; i--) me->fv[w++] = i;
    for (int k = 0; k + 1 < nrings; k++)
        for (int i = 0; i < sides; i++) {
            me->fstart[f++] = w;
            int j = (i + 1) % sides;
            me->fv[w++] = k * sides + i; me->fv[w++] = k * sides + j;
            me->fv[w++] = (k + 1) * sides + j; me->fv[w++] = (k + 1) * sides + i;
        }
    me->fstart[f++] = w;                                   /* end cap, facing +x */
    for (int i = 0; i < sides; i++) me->fv[w++] = (nrings - 1) * sides + i;
    me->fstart[f] = w;
    m->rest = malloc(3 * (size_t)nv * sizeof(double));
    memcpy(m->rest, me->xyz, 3 * (size_t)nv * sizeof(double));

    m->nparts = nparts;
    m->parts = calloc((size_t)nparts, sizeof(Part));
    for (int p = 0; p < nparts; p++) { m->parts[p].name = arm_strdup(part_names[p]); m->parts[p].joint = -1; }
    m->njoints = njoints;
    m->joints = calloc((size_t)njoints, sizeof(Joint));
    m->nrings = nrings;
    m->rings = calloc((size_t)nrings, sizeof(Ring));
    int *seq = calloc((size_t)nparts, sizeof(int));
    for (int k = 0; k < nrings; k++) {
        Ring *g = &m->rings[k];
        g->role = rs[k].role;
        g->owner = rs[k].owner;
        g->seq = rs[k].role == RING_JOINT ? 0 : seq[rs[k].owner]++;
        g->n = sides;
        g->v = malloc((size_t)sides * sizeof(int));
        for (int i = 0; i < sides; i++) g->v[i] = k * sides + i;
        if (rs[k].role == RING_JOINT) {
            Joint *J = &m->joints[rs[k].owner];
            J->name = arm_strdup(joint_names[rs[k].owner]);
            J->ring = k;
            J->parent_ring = k - 1; J->parent_part = rs[k - 1].owner;
            J->child_ring = k + 1;  J->child_part = rs[k + 1].owner;
            J->pivot[0] = rs[k].x;
            J->coefficient = 0.5;
            J->muscle_scale = 1;
            m->parts[rs[k + 1].owner].joint = rs[k].owner;
        }
    }
    free(seq);
}

/* The test arm: upper (plates at x = 0, 4, 8, control 12, connection 16), the elbow ring at
 * 20, forearm (connection 24, control 28, plates 32, 36, 40); hexagons of radius r. */
static void arm_make(Model *m, double r)
{
    enum { P = RING_PLATE, C = RING_CONTROL, N = RING_CONNECTION, J = RING_JOINT };
    const RingSpec rs[] = {
        {0, r, 0, P}, {4, r, 0, P}, {8, r, 0, P}, {12, r, 0, C}, {16, r, 0, N},
        {20, r, 0, J},
        {24, r, 1, N}, {28, r, 1, C}, {32, r, 1, P}, {36, r, 1, P}, {40, r, 1, P},
    };
    static const char *const parts[] = {"upper", "forearm"};
    static const char *const joints[] = {"elbow"};
    arm_build(m, rs, 11, 6, parts, 2, joints, 1);
}

#endif
