/* selfcross.h — where a surface passes through itself: pairs of its triangles that share no
 * vertex and cross, found with exact orientation predicates over a uniform grid.
 *
 * The triangles. Face f of degree n is fanned about its centroid c (the mean of its
 * vertices, rounded to doubles once) into n triangles (c, v_i, v_i+1); triangle t of face f
 * is fstart[f] + i, so faces keep their index order. The centroid counts as a vertex of
 * face f alone, so the triangles of one face always share a vertex and are never tested.
 *
 * What counts as a crossing. Two triangles that share no vertex cross when
 *   - each has a vertex strictly on each side of the other's plane, and
 *   - the two segments in which they meet the line common to both planes overlap in more
 *     than one point.
 * Then the two surfaces pass through each other along a segment interior to both. So these
 * never count: coplanar triangles (overlapping or not), degenerate triangles (no plane),
 * triangles that meet in one point (a vertex on the other, two edges crossing), and
 * triangles that touch along a segment lying in one of their boundaries (an edge or a
 * vertex lying in the other's plane, the triangle staying on one side of it): touching, not
 * passing through. Every decision is the exact sign of a 3x3 determinant of the input
 * coordinates (a floating-point filter, then exact expansion arithmetic when the filter
 * cannot decide), so the answer depends neither on rounding nor on the grid; it is exact for
 * coordinates whose products neither overflow nor underflow (magnitudes within 1e-70 to
 * 1e70 of each other, say). */
#ifndef DESSIN_SELFCROSS_H
#define DESSIN_SELFCROSS_H

#include "geom/mesh.h"

/* The sign (-1, 0, 1) of det(b - a, c - a, d - a), exactly: positive when d lies on the side
 * of the plane a, b, c toward which (b - a) x (c - a) points. */
int orient3d_exact(const double a[3], const double b[3], const double c[3], const double d[3]);

/* 1 if the triangles (p0, p1, p2) and (q0, q1, q2) cross by the rule above, else 0. (It does
 * not look at shared vertices: two triangles with a common vertex may cross too.) */
int triangles_cross(const double *p0, const double *p1, const double *p2,
                    const double *q0, const double *q1, const double *q2);

/* The crossing pairs of m's triangles (the fan above) that share no vertex.
 * *count receives their number. When pairs is not NULL it receives the distinct pairs of
 * faces (fa < fb) those triangles belong to, ascending (by fa, then fb), at most max_pairs of
 * them (the first ones in that order), as 2 * *npairs ints; *npairs their number. */
int mesh_self_crossings(const Mesh *m, long long *count, int *pairs, int max_pairs, int *npairs);

/* The same crossings counted by the parts of their two faces: counts[a * nparts + b]
 * (a <= b; the others 0) for nparts * nparts entries. A face's part is the part of most of
 * its vertices (ties: the lower id; vertex parts outside 0 .. nparts-1 are not counted, a
 * mesh without parts is all part 0). *count receives the total. */
int mesh_self_crossing_parts(const Mesh *m, int nparts, long long *counts, long long *count);

#endif
