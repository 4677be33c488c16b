/* select.h — choosing faces of a solid by its rings, not by coordinates: the faces of a part
 * that lie between two of its rings, optionally within a run of positions along the rings
 * (a strip of a skinned solid, as a connection face is made from). */
#ifndef DESSIN_SELECT_H
#define DESSIN_SELECT_H

#include "geom/mesh.h"

/* Which vertices a selection takes: those of the rings of part `part` (any role but
 * RING_JOINT) whose seq runs from `first` to `last` (0 <= first <= last; both must be rings
 * of the part), at the positions of each ring from `from` to `to` in the ring's own order,
 * running cyclically (to < from wraps past the ring's end: from 6 to 0 on a heptagon takes
 * positions 6 and 0). A negative position counts from the ring's end (-1 is its last), so
 * that "the last and the first" stays true of a ring that lost a vertex to a connection
 * face. all_positions takes every vertex of each ring and ignores from and to. */
typedef struct RingSpan {
    int part;
    int first, last;
    int from, to;
    int all_positions;
} RingSpan;

/* The faces of m all of whose vertices the span takes, ascending; *faces is malloc'd (NULL
 * when none). On a skinned solid the faces between rings first and last are the bands of the
 * plate gaps between them, and a cap when its ring is first or last; restricted to positions
 * from..to, the strip of those bands between the two runs. GEOM_EINVAL (part out of range,
 * first or last not a ring of the part, first > last, a position a ring of the span lacks)
 * names the part, never a caller. */
int model_faces_between_rings(const Model *m, const RingSpan *span, int **faces, int *count);

#endif
