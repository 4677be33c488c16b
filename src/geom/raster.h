/* raster.h — pictures of meshes: a z-buffered triangle rasterizer with interpolated
 * (smooth) or per-face (flat) normals, key and fill lights with a soft specular term,
 * supersampling, wireframe and overlay lines, and vertex picking with the same camera.
 * Options are in camera.h (RenderOptions, render_options_default). */
#ifndef DESSIN_RASTER_H
#define DESSIN_RASTER_H

#include "geom/camera.h"

/* From Lisp (README "Pictures"): (render S PATH &key width height view azimuth elevation distance
 * fov shading color background wireframe overlay samples) fills a RenderOptions from
 * render_options_default: view through view_named (then azimuth / elevation override its
 * pair), shading :flat sets flat, color either one colour (color) or per part
 * (part_colors indexed by part id, vpart), overlay another solid's mesh; then
 * render_file(&solid->mesh, &opts, path). write-svg and pick take the same struct. Every
 * check is made here, once: the caller passes what the user gave. */

/* `render`: the picture of M as a PNG file, or a binary PPM when PATH ends in ".ppm".
 * Checks everything first (bad options: GEOM_EINVAL and no file touched); writes
 * atomically. The same mesh and options always give the same bytes. */
int render_file(const Mesh *m, const RenderOptions *o, const char *path);

/* `write-apng`: the pictures of the N meshes as the frames of one animated PNG (APNG, played
 * in a loop), each shown DELAY seconds (0 to 65.535, kept to the millisecond), all seen by
 * one camera: O's frame box if it has one, else the box holding every mesh (and the
 * overlay). Each frame's pixels are those render_file draws with that frame box. Checks
 * everything first; writes atomically; the same input gives the same bytes. */
int render_apng(const Mesh *const *meshes, int n, const RenderOptions *o, double delay,
                const char *path);

/* The same picture in memory: *RGB gets width*height*3 bytes (rows top to bottom) that the
 * caller frees. */
int render_pixels(const Mesh *m, const RenderOptions *o, unsigned char **rgb);

/* `pick`: the vertex of M drawn nearest to the centre of pixel (X, Y) -- the point
 * (X + 0.5, Y + 0.5) in the coordinates of camera.h -- in the picture render_file would draw,
 * among the vertices that are in the picture and not hidden by the surface. *VERTEX is -1
 * when no vertex is visible. Ties go to the nearer vertex, then the lower index. */
int render_pick(const Mesh *m, const RenderOptions *o, double x, double y, int *vertex);

/* The depth (distance along the view axis) of the surface at each pixel centre of the
 * picture the camera sees, +infinity where there is no surface: width*height floats in
 * *DEPTH, rows top to bottom, freed by the caller. Used for visibility by pick and SVG. */
int render_depth_map(const Mesh *m, const Camera *c, float **depth);

/* How far behind the surface a point on it may seem to be and still count as visible:
 * interpolation across a pixel moves the depth a little near edges and silhouettes. */
double render_depth_bias(const Camera *c);

/* The picture is made in bands of rows holding about this many samples at a time (about 21
 * bytes each; default 4,194,304); less memory means more passes over the faces. The
 * picture does not depend on it. Returns the previous limit; 0 restores the default. */
long render_set_band_limit(long samples);

/* Pictures are drawn by up to this many threads sharing the bands (default 2, at most
 * RENDER_MAX_THREADS); the picture does not depend on it. Returns the previous number. */
#define RENDER_MAX_THREADS 8
int render_set_threads(int n);

/* The buffers kept from one picture to the next (per-sample bands, per-vertex arrays, about
 * 3 MB per thread plus some 60 bytes per vertex of the largest mesh drawn) freed now. */
void render_release(void);

#endif
