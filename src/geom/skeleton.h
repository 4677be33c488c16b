/* skeleton.h — what posing and the joint regions share about a model's joint tree: the
 * model checked once per call, the rigid transform of every part and joint ring trunk
 * outward (Frames), and each part's rings ordered along it with the joint each control plate
 * serves (Layout). Posing (pose.c) and the volume-holding regions (region.c) build on it;
 * pose.h is the public interface, this header the kernel's inside.
 *
 * Conventions: transforms are x' = r x + t with r row-major; a part's transform carries its
 * rest positions to its posed ones; angles are degrees (pose.h). Functions that can fail
 * return 0 or a GEOM_* code with a message (mesh.h); the outputs are then freed. */
#ifndef DESSIN_SKELETON_H
#define DESSIN_SKELETON_H

#include "geom/mesh.h"

/* x' = r x + t, r row-major. */
typedef struct Xform { double r[9], t[3]; } Xform;

typedef struct Frames {
    Xform *part;     /* nparts: where each part's rest positions go */
    Xform *child;    /* njoints: the child side of each joint (parent's motion, then R_J) */
    Xform *ring;     /* njoints: the joint ring (parent's motion, then R(coefficient angles)) */
    int *order;      /* njoints: joints from the trunk outward */
} Frames;

typedef struct Layout {
    int *pstart, *plist;   /* per part, its non-joint rings sorted by seq (CSR) */
    int *pos;              /* nrings: position of a part ring in its part's list, -1 else */
    double *center;        /* 3*nrings: rest centroids */
    int *serves;           /* nrings: the joint a control plate serves, or -1 */
} Layout;

extern const Xform xform_identity;
void xform_point(const Xform *x, const double p[3], double out[3]);

/* A joint's name for messages ("(unnamed)" for none). */
const char *joint_label(const Model *m, int j);
/* The model's parts, rings and joints are consistent (indices in range, one joint ring per
 * joint, finite pivots and angles, volume levels in range). */
int check_model(const Model *m);

/* The frames of every part and joint for the joints' current angles; a cycle in the joint
 * tree is GEOM_EINVAL. */
int  frames_compute(const Model *m, Frames *f);
/* The same with the joint rings turned by coefficients[3 j + axis] times each angle instead
 * of their joints' coefficient (NULL: the joints' own), as a pose's muscle effect gives. */
int  frames_compute_turns(const Model *m, const double *coefficients, Frames *f);
void frames_free(Frames *f);
/* The transform of vertex v: its part's, or its joint ring's. */
const Xform *vertex_xform(const Model *m, const Frames *f, int v);

int  layout_build(const Model *m, Layout *L);
void layout_free(Layout *L);
/* The number of ordered rings of part p. */
static inline int part_count(const Layout *L, int p) { return L->pstart[p + 1] - L->pstart[p]; }
/* An end ring: the first or last of a part's ordered rings (seq >= 0; glue and connection
 * give a side face seq -1), the part having at least two. */
int  is_end_ring(const Model *m, const Layout *L, int r);
void ring_centroid(const Ring *g, const double *xyz, double c[3]);
/* The unit direction in which a connection ring of part p moves "toward joint j": along the
 * part's axis for an end ring, toward the joint ring's centroid for a side ring. 0 when there
 * is no such direction. */
int  toward_joint(const Model *m, const Layout *L, int r, int j, double d[3]);

#endif
