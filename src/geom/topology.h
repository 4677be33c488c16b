/* topology.h — the topology of one level: adjacency of a Mesh as flat integer tables (no
 * half-edge structs), built once per mesh, and the validity check that reports every kind of
 * defect with its count. No scheme here: how a subdivision step makes the next level, and
 * the compact tables it can give that level, are the scheme's (subdiv.h, doosabin.h).
 *
 * Corners: corner c is position c of mesh->fv, i.e. vertex fv[c] inside its face; it starts
 * the directed edge fv[c] -> fv[next(c)] of that face. An undirected edge has two corners
 * (sides 0 and 1; topology_build makes side 0 the lower corner index); the vertex fan of v
 * lists the corners at v in the order c -> twin(prev(c)), which is the loop of the
 * Doo–Sabin V-face of v. */
#ifndef DESSIN_TOPOLOGY_H
#define DESSIN_TOPOLOGY_H

#include "geom/mesh.h"

typedef struct Topology {
    int nv, nf, nc, ne;  /* vertices, faces, corners (= fstart[nf]), undirected edges */
    /* The tables every refinement step needs: */
    int *cedge;      /* 2*e + side: corner c is side `side` of edge e */
    int *fanpos;     /* nc: index of corner c in the concatenated vertex fans */
    int *vstart;     /* nv+1: v's fan is positions vstart[v] .. vstart[v+1]-1; valence = length */
    /* The full tables, made by topology_build (NULL in a table set made by a step): */
    int *vfan;       /* nc: the corners of every fan, fan of v at vstart[v] */
    int *ev;         /* 2*ne: edge endpoints, ev[2e] -> ev[2e+1] is side 0's direction */
    int *ef;         /* 2*ne: the face of side 0 and of side 1 */
    int *efi;        /* 2*ne: the edge's position in each face (it starts at that corner) */
    /* A step that knows its output's tables gives them in its own compact layout instead:
     * refined = 1, and rf_* are the counts of the level it refined. Only that scheme reads
     * such tables (Doo–Sabin's: doosabin.h); anything else wants topology_build's. */
    int refined, rf_nf, rf_ne, rf_nc;
} Topology;

/* The valence of v: its fan's length (4 for every vertex in Doo–Sabin's compact tables). */
#define TOPO_VALENCE(t, v) ((t)->vstart ? (t)->vstart[(v) + 1] - (t)->vstart[(v)] : 4)

/* Counts of everything mesh_check looks at. The manifold-vertex and unused-vertex counts are
 * only computed when every edge is manifold and consistently oriented (else they are 0). */
typedef struct MeshCheck {
    int nv, nf, ne;             /* ne: distinct undirected edges */
    long long euler;            /* nv - ne + nf */
    int bad_index_faces;        /* faces naming a vertex outside 0 .. nv-1 (edges not analysed) */
    int small_faces;            /* faces of degree < 3 */
    int repeated_vertex_faces;  /* faces using one vertex twice */
    int nonfinite_vertices;     /* vertices with a NaN or infinite coordinate */
    int boundary_edges;         /* edges used by one face */
    int nonmanifold_edges;      /* edges used by more than two faces */
    int misoriented_edges;      /* edges used twice in the same direction */
    int nonmanifold_vertices;   /* vertices whose faces form more than one fan */
    int unused_vertices;        /* vertices in no face */
} MeshCheck;

/* Fills *r; returns GEOM_OK whatever defects it finds (GEOM_EINVAL for a malformed fstart,
 * GEOM_ENOMEM). mesh_check_ok says whether r describes a closed oriented manifold. */
int  mesh_check(const Mesh *m, MeshCheck *r);
int  mesh_check_ok(const MeshCheck *r);
/* "2 boundary edges, 1 non-manifold edge" (or "no defects"); returns the length. */
int  mesh_check_describe(const MeshCheck *r, char *buf, size_t size);

/* All tables of a closed oriented manifold mesh; otherwise GEOM_EINVAL naming the defects
 * with their counts ("topology_build: 4 boundary edges"). */
int  topology_build(const Mesh *m, Topology *t);
void topology_free(Topology *t);

/* ----- directed edges ---------------------------------------------------------------------
 * Every face's edges as (from a, to b, face f) records sorted by (a, b, f): enough for finding
 * the face across an edge, and unlike the tables above they tolerate the open or
 * non-manifold meshes whose defects region building reports. */
typedef struct DirEdge { int a, b, f; } DirEdge;
/* All fstart[nf] directed edges of m, sorted; their number in *count (if count is not NULL).
 * NULL when memory runs out; the caller frees the array. */
DirEdge *dir_edges_build(const Mesh *m, int *count);
/* The index of the first record of edge a -> b (the others follow it), or -1. */
int dir_edge_find(const DirEdge *e, int ne, int a, int b);
/* The face of the first record of edge a -> b (the lowest such face), or -1. */
int dir_edge_face(const DirEdge *e, int ne, int a, int b);

/* The corner on the other side of corner c's edge, using the full tables. */
static inline int topology_twin(const Mesh *m, const Topology *t, int c)
{
    int s = t->cedge[c] ^ 1;
    return m->fstart[t->ef[s]] + t->efi[s];
}

#endif
