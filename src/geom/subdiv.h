/* subdiv.h — subdivision of closed oriented manifold meshes, one scheme per entry of a table:
 * Doo–Sabin (the paper's scheme, README "Subdivision"; doosabin.h) and Catmull–Clark (for
 * comparison; catmull_clark.h).
 *
 * The split follows OpenSubdiv's Level and Refinement: the topology of one level (which
 * corners, edges, faces and fans a mesh has) is topology.h's, built from any mesh and known
 * to nothing about schemes; a scheme is the rule that makes level k+1 from level k -- the
 * counts it gives, and its step, which writes the new mesh and, when it can, the tables of
 * the new level in its own layout, so that no edge is searched for again. mesh_subdivide
 * (subdiv.c) drives any scheme through its entry and knows none of them.
 *
 * Adding a scheme touches two files:
 *   1. its own src/geom/NAME.c, which defines the entry
 *        const SubdivScheme subdiv_scheme_NAME = { "name", NAME_counts, NAME_step };
 *      counts gives the exact counts of the next level from those of this one (mesh_subdivide
 *      refuses by them what would pass max_faces, before allocating); step makes out from in and in's tables (every table of topology.h when the
 *      level was built from a mesh, or what the scheme's own previous step left in tout) and,
 *      when tout is not NULL, either fills tout with the new level's tables or leaves it
 *      zeroed so that mesh_subdivide builds them (topology_build). The step allocates its
 *      output with subdiv_alloc_mesh and keeps vpart (a new vertex takes the part of an old
 *      one it comes from), fails with a GEOM_* code and leaves nothing allocated, and polls
 *      interrupt_pending() in long loops (GEOM_EINTR). A header of its own is needed only for
 *      functions it offers beyond its entry;
 *   2. subdiv_schemes.c, the table: one extern line and one entry. Its index there is the
 *      `scheme` argument below, and its name finds it (subdiv_scheme_find), which is how
 *      SUBDIVIDE's :scheme keyword reaches it from Lisp (:NAME in upper case).
 * tests/unit/test_geom_subdiv.c runs every entry of the table through the same checks. */
#ifndef DESSIN_SUBDIV_H
#define DESSIN_SUBDIV_H

#include "geom/mesh.h"
#include "geom/topology.h"
#include "geom/doosabin.h"
#include "geom/catmull_clark.h"

/* The counts of one level: vertices, undirected edges, faces, corners (= fstart[nf]), and
 * the vertices of valence 2 (only two faces share them), which Doo–Sabin treats apart. */
typedef struct SubdivCounts { long long nv, ne, nf, nc, nv2; } SubdivCounts;

typedef struct SubdivScheme {
    const char *name;      /* lower case, words joined by '-': "doo-sabin" */
    SubdivCounts (*counts)(SubdivCounts level);   /* the counts one step makes */
    int (*step)(const Mesh *in, const Topology *t, Mesh *out, Topology *tout);
} SubdivScheme;

/* The table (subdiv_schemes.c), in index order; the indices of the two first are fixed. */
enum { SUBDIV_DOO_SABIN, SUBDIV_CATMULL_CLARK };
extern const SubdivScheme *const subdiv_schemes[];
extern const int subdiv_nschemes;
const SubdivScheme *subdiv_scheme(int index);        /* NULL for an index outside the table */
int subdiv_scheme_find(const char *name);            /* its index, or -1 */

/* levels >= 0 steps of the scheme of index `scheme` applied to in (a closed oriented
 * manifold: anything else is GEOM_EINVAL naming the defects and their counts). The face
 * count of every level is computed first; if one exceeds max_faces the call returns
 * GEOM_ETOOBIG before allocating. out receives a new mesh (vpart too when in has one), its
 * arrays ordinary malloc blocks, the large ones taken from the blocks earlier meshes left
 * (recycle.h). A scheme's own header tells its output layout (doosabin.h: two-sided faces
 * left out). */
int mesh_subdivide(const Mesh *in, int levels, int scheme, long long max_faces, Mesh *out);

/* The number of faces after `levels` steps by the scheme's counts, or -1 if the count passes
 * `cap` (so no overflow) or there is no such scheme. */
long long subdivide_face_count(const Mesh *in, const Topology *t, int levels, int scheme,
                               long long cap);

/* For a step: the arrays of its output mesh (nv vertices, nf faces, nc corners, vpart when
 * parts), from the kept blocks where possible (recycle.h); sets nv and nf, the contents are
 * undefined. reused[0..3] (if not NULL) says which of xyz, fstart, fv, vpart were kept ones
 * (their pages are mapped already). GEOM_ETOOBIG past the int index range, GEOM_ENOMEM. */
int subdiv_alloc_mesh(Mesh *m, long long nv, long long nf, long long nc, int parts, int reused[4]);

/* How many threads one large Doo–Sabin step may use, 1 to 8 (default 2). The result does
 * not depend on it: each output value is written by exactly one input corner. */
void subdivide_set_threads(int n);

/* Bytes of arrays held at once at the peak of the last mesh_subdivide call in this thread
 * (input excluded): what the benchmark reports as the kernel's memory per face. */
long long subdivide_peak_bytes(void);

#endif
