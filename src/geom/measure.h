/* measure.h — measures of meshes and solids: signed volume, area, centroid, bounds, Euler
 * characteristic, proximity queries, and the joint region between two rings that posing
 * holds at its rest volume (README "Posing"). */
#ifndef DESSIN_MEASURE_H
#define DESSIN_MEASURE_H

#include "geom/mesh.h"

/* Face f's centroid: the mean of its vertices. */
void face_centroid(const Mesh *m, int f, double c[3]);

/* The Newell normal of the polygon of n corners xyz + 3 * corner[i] (xyz + 3 * i when corner
 * is NULL), every coordinate first multiplied by scale: twice the vector area, not
 * normalised. The one face normal of the kernel -- plates, glued faces, the rasterizer's
 * shading. A scale bringing coordinates near 1 keeps the products from overflowing or
 * underflowing; 1 leaves them exact. */
void polygon_newell(const double *xyz, const int *corner, int n, double scale, double nrm[3]);

/* Signed volume, face by face from each face's centroid c:
 *   sum over faces, over edges (v_i, v_i+1) of det(c, v_i, v_i+1) / 6.
 * Positive for a closed mesh whose faces run counter-clockwise seen from outside; exact for
 * planar faces; independent of where a face's loop starts. Meaningful for closed meshes. */
double mesh_volume(const Mesh *m);

/* Area: sum over faces, over edges of |(v_i - c) x (v_i+1 - c)| / 2. */
double mesh_area(const Mesh *m);

/* The mean of the vertices (0 for an empty mesh). */
void mesh_vertex_mean(const Mesh *m, double c[3]);

/* The volume centroid -- the centroid of the solid region, from the same tetrahedra as
 * mesh_volume, taken about the vertex mean to keep rounding small. When the volume is
 * negligible (a null solid, an open mesh, |V| <= 1e-12 of its bounding box's volume) it is
 * the vertex mean instead. This is what solid-centroid returns. */
void mesh_centroid(const Mesh *m, double c[3]);

/* Bounding box corners (all 0 for an empty mesh). */
void mesh_bounds(const Mesh *m, double lo[3], double hi[3]);

/* Euler characteristic V - E + F, E counting each undirected edge once (mesh_check's). */
int mesh_euler(const Mesh *m, int *euler);

/* Distance from p to face f (the polygon fanned into triangles about its centroid). */
double face_distance(const Mesh *m, int f, const double p[3]);

/* The faces within distance r of p (any point of the face), ascending; *faces is malloc'd
 * (NULL when none). r must be finite and >= 0. */
int mesh_faces_near(const Mesh *m, const double p[3], double r, int **faces, int *count);

/* The vertex nearest p (ties: the lowest index); -1 for an empty mesh. */
int mesh_nearest_vertex(const Mesh *m, const double p[3]);

/* ----- the region between two rings -------------------------------------------------------
 * The region of model m between rings ring_a and ring_b: the faces lying between the two
 * loops -- cutting the surface along both loops, the one piece that borders both -- closed by
 * a flat cap on each loop (one polygon on the ring's vertices, oriented outward). On a skinned
 * chain these are exactly the faces whose vertices all belong to the rings from ring_a to
 * ring_b. The result is a standalone closed oriented Mesh with positions from m->mesh.xyz
 * (posed) and vpart copied, its vertices the used model vertices in increasing order; its last
 * two faces are the caps, ring_a's then ring_b's. If vmap is not NULL it receives a malloc'd
 * array of region->nv model vertex indices, so a caller that moves vertices (posing's volume
 * solve) can refresh region->xyz from the model without rebuilding the region:
 *     for k < region.nv: region.xyz[3k..3k+2] = m->mesh.xyz[3 vmap[k] ..]
 * Rings that are not edge loops of the mesh, that share a vertex, or that do not bound one
 * region between them are GEOM_EINVAL. */
int model_region(const Model *m, int ring_a, int ring_b, Mesh *region, int **vmap);

/* mesh_volume of model_region (posed positions). */
int model_region_volume(const Model *m, int ring_a, int ring_b, double *volume);

/* ----- the surface and its sections --------------------------------------------------------
 * The level-K surface of a solid: m's posed polyhedron after `level` Doo-Sabin steps
 * (level 0: a copy), vpart kept, the vertices of joint rings (part -1 - j) given to the
 * joint's child part (its parent part when it has none, else part 0), as SUBDIVIDE does. A
 * result over max_faces faces is GEOM_ETOOBIG before anything is allocated. */
int model_surface(const Model *m, int level, long long max_faces, Mesh *out);

/* The section of a surface by the plane x[axis] = at (axis 0, 1, 2 for x, y, z), as a tape
 * measures it: the convex hull, in that plane, of the points where the surface meets it.
 * Faces are fanned about their centroids as self-crossings fans them (selfcross.h), and the
 * points are the crossings of the triangles' edges (interpolated where an edge's ends lie
 * strictly on both sides) and their vertices lying in the plane. When use_part is not NULL
 * only faces whose vertices all have use_part[vpart[v]] != 0 (part ids 0 .. nparts-1)
 * count, so one thigh is measured apart from the other. The plane's coordinates u, v are the
 * two other axes in order: (y, z) for x, (x, z) for y, (x, y) for z. */
typedef struct Section {
    int npoints;            /* points found (0: the plane misses those faces) */
    int nhull;              /* corners of their convex hull */
    double girth;           /* the hull's perimeter (0 when npoints is 0; twice the length
                               of a hull that is a segment) */
    double lo[2], hi[2];    /* the points' extents along u and v (0 when npoints is 0) */
} Section;

int mesh_section(const Mesh *m, int axis, double at, const unsigned char *use_part, int nparts,
                 Section *out);

#endif
