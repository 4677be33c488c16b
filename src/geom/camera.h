/* camera.h — how a picture looks at a mesh: the options of a picture (one struct shared by
 * render, write-svg and pick), the named views, auto-framing, and the projection of world
 * points to pixels. World coordinates: x toward the figure's right, y toward its front, z up. */
#ifndef DESSIN_CAMERA_H
#define DESSIN_CAMERA_H

#include "geom/mesh.h"

enum View { VIEW_FRONT, VIEW_BACK, VIEW_LEFT, VIEW_RIGHT, VIEW_TOP, VIEW_THREE_QUARTER };

/* Everything a picture depends on. render_options_default() fills the defaults; a caller
 * changes what the user gave. Colours are sRGB components in 0..1. */
typedef struct RenderOptions {
    int width, height;          /* pixels, 1..16384; default 800 x 800 */
    /* The eye turns about the framed centre: azimuth counter-clockwise seen from above
     * (right-hand rule about z), 0 = in front of the figure (on +y); elevation up from the
     * horizontal, -90..90. view_angles() gives a named view's pair. Default :front. */
    double azimuth, elevation;  /* degrees */
    double distance;            /* eye to the framed centre; 0 = fit the mesh (default) */
    double fov;                 /* vertical field of view in degrees, 0 = orthographic; 30 */
    int flat;                   /* 1: one normal per face instead of interpolated normals */
    double color[3];            /* the surface colour of every part without its own */
    const double *part_colors;  /* 3 per part id 0..npart_colors-1, or NULL */
    int npart_colors;
    int palette;                /* no part_colors: 1 colours the parts from a built-in palette */
    double background[3];
    int samples;                /* supersampling per axis, 1..4; default 2 */
    int wireframe;              /* draw the mesh's own edges */
    const Mesh *overlay;        /* another mesh drawn as lines over the surface, or NULL */
    const Mesh *fit;            /* when not NULL, the camera frames this mesh's vertices
                                 * instead of the drawn ones (a pick on a control polyhedron
                                 * under a picture framed on its surface alone) */
    double line_color[3];       /* wireframe lines */
    double overlay_color[3];    /* overlay lines */
    double line_width;          /* in pixels; 0 = about 1/600 of the picture, at least 1 */
    int hidden;                 /* write-svg: 1 draws hidden edges dashed (default 0) */
    /* has_frame: fit the box frame[0..2] (low corner) .. frame[3..5] (high corner) instead of
     * the meshes, so that pictures of a moving solid share one camera (animation frames) */
    int has_frame;
    double frame[6];
} RenderOptions;

void render_options_default(RenderOptions *o);

/* The azimuth and elevation of a named view; NAME is "front", "back", "left", "right",
 * "top" or "three-quarter", without regard to case, with or without a leading colon.
 * 0, or GEOM_EINVAL (messages name no function: mesh.h). */
int view_angles(int view, double *azimuth, double *elevation);
int view_named(const char *name, double *azimuth, double *elevation);

/* Checks the options (sizes, samples, angles, colours, finiteness) and both meshes (face
 * indices in range, finite coordinates). 0, or GEOM_EINVAL. */
int render_check(const Mesh *m, const RenderOptions *o);

/* A camera fitted to a mesh. Image coordinates: x right, y down, pixel (i, j) covers
 * [i, i+1) x [j, j+1), so its centre is (i + 0.5, j + 0.5). */
typedef struct Camera {
    int width, height;
    int ortho;
    double eye[3];              /* perspective: the eye; orthographic: a point on the axis */
    double right[3], up[3], back[3];   /* orthonormal; back points from the scene to the eye */
    double focal;               /* perspective: pixels per unit of x/depth; ortho: per unit */
    double cx, cy;              /* the image of the view axis, in pixels */
    double near;                /* perspective: nearest depth drawn */
    double scale;               /* size of what is framed: bias lengths are fractions of it */
} Camera;

/* Frames the vertices of M and of O->overlay (when given) -- or those of o->fit, or the
 * corners of o->frame, when one is set -- from the options' direction,
 * with a margin of 5 % of the picture on every side. Framing uses the vertices' extents
 * along the view, so a subdivided surface drawn with its control polyhedron over it frames
 * exactly as the control polyhedron alone (the surface lies in its convex hull). */
void camera_fit(Camera *c, const Mesh *m, const RenderOptions *o);

/* Camera-space coordinates of a world point: along right, along up, and depth (distance in
 * front of the eye along the view axis). */
void camera_to_view(const Camera *c, const double p[3], double v[3]);

/* The pixel position of a world point; returns 1 when it is in front of the eye (always 1
 * for orthographic), 0 otherwise (px, py then undefined). *depth may be NULL. */
int camera_project(const Camera *c, const double p[3], double *px, double *py, double *depth);

#endif
