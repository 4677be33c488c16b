/* doosabin.h — the Doo–Sabin scheme (README "Subdivision"): the stencil, one step, and the
 * layout of what a step makes, mesh and tables. Its entry in the scheme table is
 * subdiv_scheme_doo_sabin (subdiv.h); mesh_subdivide is the way to run several levels.
 *
 * Output layout (one step of a mesh with V vertices, E edges, F faces, C corners):
 *   vertex c of the output is the new point of input corner c (so V' = C = 2E);
 *   faces are the F-faces (face f keeps index f and its degree), then one E-face (a quad)
 *   per edge in edge order, then one V-face per vertex (degree = valence) in vertex order.
 * A vertex of valence 2 (the ring of a null solid alone, a pillow read from a file) makes a
 * two-sided V-face. It bounds nothing: without it the two E-faces beside it share the edge it
 * stood on, the mesh stays a closed oriented manifold with the same Euler characteristic (one
 * edge and one face fewer) and every face keeps 3 corners or more. mesh_subdivide leaves
 * those faces out (at every level, so that two steps give what one step twice gives), so its
 * result has fewer faces than the layout above when in has such vertices; doosabin_step and
 * doosabin_refine keep them.
 *
 * The tables of the next level (the Refinement's side of the split in subdiv.h): a step knows
 * them from the construction, and gives them in a compact form, a Topology with refined = 1
 * that holds only what does not follow from the layout: fanpos and vstart are NULL (every
 * vertex has valence 4, its fan at 4v .. 4v+3), and cedge lists the F-face corners
 * [0, rf_nc) then the V-face corners (shifted down by 4 rf_ne); an E-face corner's edge is its
 * own index among the E-face corners, side 0. rf_* are the counts of the mesh that step
 * refined: faces [0, rf_nf) are F-faces, the next rf_ne E-faces, the rest V-faces. Read them
 * through doosabin_level_cedge and doosabin_level_fanpos, which read built tables too. */
#ifndef DESSIN_DOOSABIN_H
#define DESSIN_DOOSABIN_H

#include "geom/mesh.h"
#include "geom/topology.h"

/* The stencil: w[k] = W_ij for (i - j) mod n = k, k = 0 .. n-1; w[0] = (n+5)/4n,
 * w[k] = (3 + 2 cos(2 pi k / n)) / 4n. Exact zeros and halves of the cosine (at quarter and
 * sixth turns) are snapped so that dyadic meshes give exact points. */
void doosabin_weights(int n, double *w);

/* The new points of one face of degree n >= 3, v'_i = sum_j W_ij v_j (the n weights w from
 * doosabin_weights), into out (3n doubles, point i at 3i): a quad spelled out, any other
 * degree by the sum, as the step writes them for the degrees up to 16, to the bit. face holds
 * the n vertex indices into xyz. */
void doosabin_face_points(const double *w, int n, const double *xyz, const int *face,
                          double *out);

/* One step of in with its tables t (from topology_build or from a previous doosabin_refine).
 * doosabin_refine also makes the tables of the output (tout), which are known from the
 * construction, so a multi-level refinement never searches for edges again; tout may be
 * NULL. Large steps share their faces between threads (subdivide_set_threads). */
int doosabin_step(const Mesh *in, const Topology *t, Mesh *out);
int doosabin_refine(const Mesh *in, const Topology *t, Mesh *out, Topology *tout);

/* Corner c (position i in face f) of either kind of table set: its 2*edge + side, and its
 * place in the fans (the fan of v starts at vstart[v], or 4v). */
static inline int doosabin_level_cedge(const Topology *t, int f, int c, int i)
{
    if (!t->refined || f < t->rf_nf) return t->cedge[c];
    if (f < t->rf_nf + t->rf_ne) return 2 * (4 * (f - t->rf_nf) + i);
    return t->cedge[c - 4 * t->rf_ne];
}

static inline int doosabin_level_fanpos(const Topology *t, const int *fv, int f, int c, int i)
{
    if (!t->refined) return t->fanpos[c];
    int slot = f < t->rf_nf ? 0 : f < t->rf_nf + t->rf_ne ? (i & 1 ? 3 : 1) : 2;
    return 4 * fv[c] + slot;
}

#endif
