/* svg.h — `write-svg`: a mesh's edges as a vector line drawing, seen with the same camera
 * as `render`. */
#ifndef DESSIN_SVG_H
#define DESSIN_SVG_H

#include "geom/camera.h"

/* Writes every edge of M once, as seen from the options' view at width x height: the
 * visible parts solid in line_color, and with o->hidden the hidden parts dashed and
 * lighter (otherwise left out). An edge is cut into pieces of a few pixels and each piece
 * is visible when its middle is not behind the surface, tested against a z-buffer of M
 * drawn at twice the picture's resolution (the same resolution above 4 M pixels); neighbouring pieces alike are merged, so an
 * edge that goes behind the surface changes style where it does. Lines are
 * line_width wide (0: 1 pixel). Bad options: GEOM_EINVAL, nothing written; the file is
 * written atomically, coordinates with two decimals. */
int svg_write(const Mesh *m, const RenderOptions *o, const char *path);

#endif
