/* skin.h — skinning: the paper's cylinder-like solid through a sequence of plates. */
#ifndef DESSIN_SKIN_H
#define DESSIN_SKIN_H

#include "geom/mesh.h"
#include "geom/plate.h"

/* The solid through plates[0 .. nplates-1] in order (nplates >= 2), one part named NAME.
 *
 * Vertices: plate i's points in the plate's own order, plate after plate, so vertex
 * base_i + j is point j of plate i (base_i = the sizes of the plates before it). Every plate
 * leaves a Ring (RING_PLATE, or RING_CONTROL for a control plate; owner 0, seq i) listing its
 * vertices in that same plate order.
 *
 * Faces: consecutive plates of equal size are joined by quads, of different sizes by a band
 * of quads and triangles matched by arc length: both loops are walked from their starting
 * vertices by arc-length fraction, a quad where the two next fractions agree (within 1e-9),
 * else a triangle advancing the loop whose next fraction is smaller. The band faces come
 * first, plate gap by plate gap.
 *
 * align: each plate that winds clockwise seen along the skin direction there (the direction
 * from the previous plate's centroid to the next one's) is walked in reverse, and each plate
 * after the first starts at the vertex that minimises twist -- the summed squared difference
 * of centroid-relative positions to the previous plate's matching points (equal sizes: the
 * vertex of the same rank; else the point at the same arc-length fraction). Without align
 * the plates are walked as given from their point 0, and the solid is turned outward as a
 * whole by the first plate's winding.
 *
 * caps: the first and last plates close the ends as the faces named "start" and "end" (the
 * last two faces, start then end), and the solid is closed with positive signed volume.
 * Without caps the solid is an open tube with two boundary loops and no named faces; it can
 * be measured and rendered, but subdivision and glue reject it. */
int skin(const Plate *const *plates, int nplates, const char *name, int caps, int align, Model *out);

#endif
