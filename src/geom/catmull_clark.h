/* catmull_clark.h — the Catmull–Clark scheme, for comparison with Doo–Sabin. Its entry in the
 * scheme table is subdiv_scheme_catmull_clark (subdiv.h).
 *
 * Output layout: vertex points (V), edge points (E, in edge order), face points (F), and one
 * quad per input corner, face by face (F' = C). A face point takes the part of its face's
 * first vertex, an edge point the part of its edge's first endpoint (ev[2e]). The step does
 * not derive the tables of its output: mesh_subdivide builds them. */
#ifndef DESSIN_CATMULL_CLARK_H
#define DESSIN_CATMULL_CLARK_H

#include "geom/mesh.h"
#include "geom/topology.h"

/* One step; t needs the full tables (topology_build). */
int catmull_clark_step(const Mesh *in, const Topology *t, Mesh *out);

#endif
