/* camera.c — picture options, the named views, the checks every picture makes before it
 * touches a file, and the fitted camera (perspective or orthographic) that render, write-svg
 * and pick all share, so a pixel means the same point in each. */
#include "geom/camera.h"
#include "geom/vec3.h"

#include <ctype.h>
#include <math.h>
#include <string.h>

#define DEG (GEOM_PI / 180.0)
#define MARGIN 0.05

void render_options_default(RenderOptions *o)
{
    memset(o, 0, sizeof *o);
    o->width = o->height = 800;
    view_angles(VIEW_FRONT, &o->azimuth, &o->elevation);
    o->fov = 30;
    o->color[0] = 0.82; o->color[1] = 0.70; o->color[2] = 0.60;
    o->background[0] = o->background[1] = o->background[2] = 1.0;
    o->samples = 2;
    o->line_color[0] = o->line_color[1] = o->line_color[2] = 0.12;
    o->overlay_color[0] = 0.10; o->overlay_color[1] = 0.16; o->overlay_color[2] = 0.45;
}

int view_angles(int view, double *az, double *el)
{
    switch (view) {
    case VIEW_FRONT: *az = 0; *el = 0; return 0;
    case VIEW_BACK: *az = 180; *el = 0; return 0;
    case VIEW_LEFT: *az = 90; *el = 0; return 0;      /* the eye on the figure's left, -x */
    case VIEW_RIGHT: *az = -90; *el = 0; return 0;    /* the eye on the figure's right, +x */
    case VIEW_TOP: *az = 0; *el = 90; return 0;       /* looking down, the front at the bottom */
    case VIEW_THREE_QUARTER: *az = 30; *el = 15; return 0;   /* front, a little left, above */
    }
    return geom_fail(GEOM_EINVAL, "unknown view %d", view);
}

int view_named(const char *name, double *az, double *el)
{
    static const char *names[] = {"front", "back", "left", "right", "top", "three-quarter"};
    const char *given = name[0] == ':' ? name + 1 : name;     /* a keyword's printed name */
    for (int v = 0; v < 6; v++) {
        const char *a = names[v], *b = given;
        while (*a && tolower((unsigned char)*b) == *a) { a++; b++; }
        if (!*a && !*b) return view_angles(v, az, el);
    }
    return geom_fail(GEOM_EINVAL, "unknown view %s (front, back, left, right, top or "
                     "three-quarter)", name);
}

static int check_color(const double *c, const char *what)
{
    for (int k = 0; k < 3; k++)
        if (!(c[k] >= 0 && c[k] <= 1))
            return geom_fail(GEOM_EINVAL, "%s component %d is not in 0..1", what, k);
    return 0;
}

static int check_mesh(const Mesh *m, const char *what)
{
    if (m->nv < 0 || m->nf < 0 || (m->nv && !m->xyz) || (m->nf && (!m->fstart || !m->fv)))
        return geom_fail(GEOM_EINVAL, "%s is not a mesh", what);
    for (int i = 0; i < 3 * m->nv; i++)
        if (!isfinite(m->xyz[i]))
            return geom_fail(GEOM_EINVAL, "%s vertex %d is not finite", what, i / 3);
    if (m->nf && m->fstart[0] != 0)
        return geom_fail(GEOM_EINVAL, "%s face table does not start at 0", what);
    for (int f = 0; f < m->nf; f++) {
        if (MESH_DEGREE(m, f) < 3)
            return geom_fail(GEOM_EINVAL, "%s face %d has fewer than 3 vertices", what, f);
        const int *fv = MESH_FACE(m, f);
        for (int k = 0; k < MESH_DEGREE(m, f); k++)
            if (fv[k] < 0 || fv[k] >= m->nv)
                return geom_fail(GEOM_EINVAL, "%s face %d refers to vertex %d of %d",
                                 what, f, fv[k], m->nv);
    }
    return 0;
}

int render_check(const Mesh *m, const RenderOptions *o)
{
    if (o->width < 1 || o->width > 16384)
        return geom_fail(GEOM_EINVAL, "width %d is not in 1..16384", o->width);
    if (o->height < 1 || o->height > 16384)
        return geom_fail(GEOM_EINVAL, "height %d is not in 1..16384", o->height);
    if (o->samples < 1 || o->samples > 4)
        return geom_fail(GEOM_EINVAL, "samples %d is not in 1..4", o->samples);
    if (!isfinite(o->azimuth))
        return geom_fail(GEOM_EINVAL, "azimuth is not finite");
    if (!(o->elevation >= -90 && o->elevation <= 90))
        return geom_fail(GEOM_EINVAL, "elevation %g is not in -90..90", o->elevation);
    if (!(o->distance >= 0) || !isfinite(o->distance))
        return geom_fail(GEOM_EINVAL, "distance %g is not a positive number", o->distance);
    if (!(o->fov >= 0 && o->fov <= 170))
        return geom_fail(GEOM_EINVAL, "fov %g is not in 0..170", o->fov);
    if (!(o->line_width >= 0 && o->line_width <= 64))
        return geom_fail(GEOM_EINVAL, "line width %g is not in 0..64", o->line_width);
    if (o->has_frame)
        for (int k = 0; k < 3; k++)
            if (!isfinite(o->frame[k]) || !isfinite(o->frame[k + 3]) || o->frame[k] > o->frame[k + 3])
                return geom_fail(GEOM_EINVAL, "the frame box needs finite corners, low <= high");
    if (o->npart_colors < 0 || (o->npart_colors > 0 && !o->part_colors))
        return geom_fail(GEOM_EINVAL, "bad part colour table");
    int e;
    if ((e = check_color(o->color, "color")) || (e = check_color(o->background, "background")) ||
        (e = check_color(o->line_color, "line colour")) ||
        (e = check_color(o->overlay_color, "overlay colour")))
        return e;
    for (int p = 0; p < o->npart_colors; p++)
        if ((e = check_color(o->part_colors + 3 * p, "part colour"))) return e;
    if ((e = check_mesh(m, "solid"))) return e;
    if (o->overlay && (e = check_mesh(o->overlay, "overlay"))) return e;
    return 0;
}

void camera_to_view(const Camera *c, const double p[3], double v[3])
{
    double d[3];
    v3_sub(d, p, c->eye);
    v[0] = v3_dot(d, c->right);
    v[1] = v3_dot(d, c->up);
    v[2] = -v3_dot(d, c->back);
}

int camera_project(const Camera *c, const double p[3], double *px, double *py, double *depth)
{
    double v[3];
    camera_to_view(c, p, v);
    if (depth) *depth = v[2];
    if (c->ortho) {
        *px = c->cx + c->focal * v[0];
        *py = c->cy - c->focal * v[1];
        return 1;
    }
    if (!(v[2] > 0)) return 0;
    *px = c->cx + c->focal * v[0] / v[2];
    *py = c->cy - c->focal * v[1] / v[2];
    return 1;
}

/* Runs the statements after P over the vertices of the mesh and of the overlay. */
#define EACH_VERTEX(m, o, P, ...) do { \
    if ((o)->has_frame) { \
        for (int ci_ = 0; ci_ < 8; ci_++) { \
            const double P##_[3] = { (o)->frame[ci_ & 1 ? 3 : 0], (o)->frame[ci_ & 2 ? 4 : 1], \
                                     (o)->frame[ci_ & 4 ? 5 : 2] }; \
            const double *P = P##_; __VA_ARGS__ \
        } \
        break; \
    } \
    const Mesh *ms_[2] = {(o)->fit ? (o)->fit : (m), (o)->fit ? NULL : (o)->overlay}; \
    for (int mi_ = 0; mi_ < 2; mi_++) { \
        if (!ms_[mi_]) continue; \
        for (int vi_ = 0; vi_ < ms_[mi_]->nv; vi_++) { const double *P = ms_[mi_]->xyz + 3 * vi_; __VA_ARGS__ } \
    } \
} while (0)

void camera_fit(Camera *c, const Mesh *m, const RenderOptions *o)
{
    memset(c, 0, sizeof *c);
    c->width = o->width;
    c->height = o->height;
    c->ortho = o->fov == 0;
    double az = o->azimuth * DEG, el = o->elevation * DEG;
    double ca = cos(az), sa = sin(az), ce = cos(el), se = sin(el);
    /* azimuth 0 puts the eye on +y; the up vector is d(back)/d(elevation), so looking
     * straight down still has a well-defined up (toward the figure's back). */
    c->back[0] = -sa * ce; c->back[1] = ca * ce; c->back[2] = se;
    c->up[0] = sa * se;    c->up[1] = -ca * se;  c->up[2] = ce;
    v3_cross(c->right, c->up, c->back);

    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    int any = 0;
    EACH_VERTEX(m, o, p, {
        for (int k = 0; k < 3; k++) { if (p[k] < lo[k]) lo[k] = p[k]; if (p[k] > hi[k]) hi[k] = p[k]; }
        any = 1;
    });
    if (!any) { lo[0] = lo[1] = lo[2] = -1; hi[0] = hi[1] = hi[2] = 1; }
    double centre[3];
    for (int k = 0; k < 3; k++) centre[k] = 0.5 * lo[k] + 0.5 * hi[k];
    /* hypot: no overflow or underflow for coordinates near the ends of the double range */
    double radius = 0.5 * hypot(hypot(hi[0] - lo[0], hi[1] - lo[1]), hi[2] - lo[2]);
    if (!(radius > 0)) radius = 1;
    if (!isfinite(radius)) radius = 1e300;   /* extents past the double range: draw something */
    c->scale = 2 * radius;
    double W = o->width, H = o->height;
    double inner = 1 - 2 * MARGIN;

    if (c->ortho) {
        /* centre the extents across the view; the eye sits outside everything along back */
        double amin = HUGE_VAL, amax = -HUGE_VAL, bmin = HUGE_VAL, bmax = -HUGE_VAL;
        EACH_VERTEX(m, o, p, {
            double d[3];
            v3_sub(d, p, centre);
            double a = v3_dot(d, c->right), b = v3_dot(d, c->up);
            if (a < amin) amin = a; if (a > amax) amax = a;
            if (b < bmin) bmin = b; if (b > bmax) bmax = b;
        });
        if (!any) { amin = bmin = -1; amax = bmax = 1; }
        double wa = amax - amin, hb = bmax - bmin;
        double s = HUGE_VAL;
        if (wa > 0) s = W * inner / wa;
        if (hb > 0 && H * inner / hb < s) s = H * inner / hb;
        if (s == HUGE_VAL) s = fmin(W, H) * inner / (2 * radius);
        c->focal = s;
        double am = 0.5 * (amin + amax), bm = 0.5 * (bmin + bmax);
        for (int k = 0; k < 3; k++)
            c->eye[k] = centre[k] + am * c->right[k] + bm * c->up[k] + 4 * radius * c->back[k];
        c->cx = W / 2;
        c->cy = H / 2;
        c->near = -HUGE_VAL;
        return;
    }

    double ty = tan(o->fov * DEG / 2), tx = ty * W / H;
    double d = o->distance;
    if (d == 0) {
        /* the nearest eye along back from which every vertex lies inside the inner frame:
         * depth = d - c must be at least |a|/tan on both axes */
        double need = 0;
        EACH_VERTEX(m, o, p, {
            double q[3];
            v3_sub(q, p, centre);
            double a = fabs(v3_dot(q, c->right)), b = fabs(v3_dot(q, c->up)), cb = v3_dot(q, c->back);
            double n1 = cb + a / (tx * inner), n2 = cb + b / (ty * inner);
            if (n1 > need) need = n1;
            if (n2 > need) need = n2;
            if (cb + 0.05 * radius > need) need = cb + 0.05 * radius;
        });
        d = need > 0 ? need : radius / sin(o->fov * DEG / 2);
    }
    for (int k = 0; k < 3; k++) c->eye[k] = centre[k] + d * c->back[k];
    c->focal = (H / 2) / ty;
    c->cx = W / 2;
    c->cy = H / 2;
    c->near = 1e-3 * d;
    if (c->near > 1e-2 * radius) c->near = 1e-2 * radius;
    if (o->distance > 0 || !any) return;
    /* The eye's distance sets the perspective; now centre what it sees and zoom until it
     * fills the inner frame, as orthographic framing does. */
    double umin = HUGE_VAL, umax = -HUGE_VAL, vmin = HUGE_VAL, vmax = -HUGE_VAL;
    EACH_VERTEX(m, o, p, {
        double v[3];
        camera_to_view(c, p, v);
        if (v[2] > 0) {
            double u = v[0] / v[2], w = v[1] / v[2];
            if (u < umin) umin = u; if (u > umax) umax = u;
            if (w < vmin) vmin = w; if (w > vmax) vmax = w;
        }
    });
    if (!(umax >= umin && vmax >= vmin)) return;
    double f = HUGE_VAL;
    if (umax > umin) f = W * inner / (umax - umin);
    if (vmax > vmin && H * inner / (vmax - vmin) < f) f = H * inner / (vmax - vmin);
    if (f == HUGE_VAL) return;
    c->focal = f;
    c->cx = W / 2 - f * 0.5 * (umin + umax);
    c->cy = H / 2 + f * 0.5 * (vmin + vmax);
}
