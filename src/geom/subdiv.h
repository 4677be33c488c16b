/* subdiv.h — subdivision of closed oriented manifold meshes: Doo–Sabin (the paper's scheme,
 * README "Subdivision") and Catmull–Clark (for comparison).
 *
 * Doo–Sabin output layout (one step of a mesh with V vertices, E edges, F faces, C corners):
 *   vertex c of the output is the new point of input corner c (so V' = C = 2E);
 *   faces are the F-faces (face f keeps index f and its degree), then one E-face (a quad)
 *   per edge in edge order, then one V-face per vertex (degree = valence) in vertex order.
 * Catmull–Clark output layout: vertex points (V), edge points (E, in edge order), face points
 * (F), and one quad per input corner, face by face (F' = C). A face point takes the part of
 * its face's first vertex, an edge point the part of its edge's first endpoint (ev[2e]). */
#ifndef DESSIN_SUBDIV_H
#define DESSIN_SUBDIV_H

#include "geom/mesh.h"
#include "geom/topology.h"

enum { SUBDIV_DOO_SABIN, SUBDIV_CATMULL_CLARK };

/* levels >= 0 steps of `scheme` applied to in (a closed oriented manifold: anything else is
 * GEOM_EINVAL naming the defects and their counts). The face count of every level is
 * computed first; if one exceeds max_faces the call returns GEOM_ETOOBIG before allocating.
 * out receives a new mesh (vpart too when in has one), its arrays ordinary malloc blocks,
 * the large ones taken from the blocks earlier meshes left (recycle.h). Doo–Sabin makes a two-sided V-face
 * for a vertex of valence 2; mesh_subdivide leaves those out (the neighbours then share the
 * edge), so its result has fewer faces than the layout above when in has such vertices. */
int mesh_subdivide(const Mesh *in, int levels, int scheme, long long max_faces, Mesh *out);

/* The number of faces after `levels` steps, or -1 if the count passes `cap` (so no overflow). */
long long subdivide_face_count(const Mesh *in, const Topology *t, int levels, int scheme,
                               long long cap);

/* The Doo–Sabin stencil (README "Subdivision"): w[k] = W_ij for (i - j) mod n = k, k = 0 .. n-1;
 * w[0] = (n+5)/4n, w[k] = (3 + 2 cos(2 pi k / n)) / 4n. Exact zeros and halves of the cosine
 * (at quarter and sixth turns) are snapped so that dyadic meshes give exact points. */
void doosabin_weights(int n, double *w);

/* One Doo–Sabin step of in with its tables t (from topology_build or from a previous
 * doosabin_refine). doosabin_refine also makes the tables of the output (tout), which are
 * known from the construction, so a multi-level refinement never searches for edges again;
 * tout may be NULL. */
int doosabin_step(const Mesh *in, const Topology *t, Mesh *out);
int doosabin_refine(const Mesh *in, const Topology *t, Mesh *out, Topology *tout);

/* One Catmull–Clark step; t needs the full tables (topology_build). */
int catmull_clark_step(const Mesh *in, const Topology *t, Mesh *out);

/* How many threads one large Doo–Sabin step may use, 1 to 8 (default 2). The result does
 * not depend on it: each output value is written by exactly one input corner. */
void subdivide_set_threads(int n);

/* Bytes of arrays held at once at the peak of the last mesh_subdivide call in this thread
 * (input excluded): what the benchmark reports as the kernel's memory per face. */
long long subdivide_peak_bytes(void);

#endif
