/* svg.c — line drawings: the unique edges of a mesh projected with render's camera, split
 * into visible and hidden runs by a depth test against the mesh's own z-buffer, written as
 * SVG with fixed two-decimal coordinates (no locale, no floating-point printf). */
#include "geom/svg.h"
#include "geom/filereplace.h"
#include "geom/raster.h"
#include "base/interrupt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the z-buffer's resolution over the picture's: finer for better visibility near
 * silhouettes, but not for pictures so large that the buffer would not fit (16 M pixels) */
static int depth_scale(int w, int h) { return (long long)w * h <= (1LL << 22) ? 2 : 1; }

typedef struct { float x0, y0, x1, y1; } Seg;

typedef struct {
    Seg *s;
    size_t n, cap;
} SegList;

static int seg_push(SegList *l, double x0, double y0, double x1, double y1)
{
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 1024;
        Seg *p = realloc(l->s, cap * sizeof *p);
        if (!p) return GEOM_ENOMEM;
        l->s = p;
        l->cap = cap;
    }
    l->s[l->n++] = (Seg){(float)x0, (float)y0, (float)x1, (float)y1};
    return 0;
}

static int edge_cmp(const void *a, const void *b)
{
    const int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return x < y ? -1 : x > y;
}

/* hundredths, rounded half away from zero, printed without printf's float formatting */
static int put_num(char *buf, double v)
{
    if (!(fabs(v) < 1e12)) v = v < 0 ? -1e12 : 1e12;   /* far off the page either way */
    long long h = (long long)(v < 0 ? -floor(-v * 100 + 0.5) : floor(v * 100 + 0.5));
    int n = 0;
    if (h < 0) { buf[n++] = '-'; h = -h; }
    n += sprintf(buf + n, "%lld", h / 100);
    int frac = (int)(h % 100);
    if (frac) {
        buf[n++] = '.';
        buf[n++] = (char)('0' + frac / 10);
        if (frac % 10) buf[n++] = (char)('0' + frac % 10);
    }
    buf[n] = 0;
    return n;
}

static void hex_color(char *buf, const double *c)
{
    int r = (int)floor(c[0] * 255 + 0.5), g = (int)floor(c[1] * 255 + 0.5), b = (int)floor(c[2] * 255 + 0.5);
    sprintf(buf, "#%02x%02x%02x", r, g, b);
}

/* the visible test of pick: some pixel around is not nearer than the point */
static int visible_at(const float *depth, int w, int h, double x, double y, double d, double bias)
{
    int i = (int)floor(x), j = (int)floor(y);
    if (i < 0 || i >= w || j < 0 || j >= h) return 1;
    for (int dj = -1; dj <= 1; dj++)
        for (int di = -1; di <= 1; di++) {
            int a = i + di, b = j + dj;
            if (a < 0 || a >= w || b < 0 || b >= h) continue;
            float z = depth[(size_t)b * w + a];
            if (z == HUGE_VALF || d <= z + bias) return 1;
        }
    return 0;
}

static int write_group(AtomicFile *af, const SegList *l, const char *head)
{
    int e = atomic_write(af, head, strlen(head));
    char line[200], a[32], b[32], c[32], d[32];
    for (size_t i = 0; i < l->n && !e; i++) {
        if ((i & 0xfff) == 0 && interrupt_pending()) { e = geom_fail(GEOM_EINTR, "interrupted"); break; }
        put_num(a, l->s[i].x0); put_num(b, l->s[i].y0);
        put_num(c, l->s[i].x1); put_num(d, l->s[i].y1);
        int n = snprintf(line, sizeof line, "<line x1=\"%s\" y1=\"%s\" x2=\"%s\" y2=\"%s\"/>\n", a, b, c, d);
        e = atomic_write(af, line, (size_t)n);
    }
    if (!e) e = atomic_write(af, "</g>\n", 5);
    return e;
}

int svg_write(const Mesh *m, const RenderOptions *o, const char *path)
{
    int e = render_check(m, o);
    if (e) return e;
    Camera cam, dcam;
    camera_fit(&cam, m, o);
    dcam = cam;
    const int DS = depth_scale(o->width, o->height);
    dcam.width *= DS;
    dcam.height *= DS;
    dcam.focal *= DS;
    dcam.cx *= DS;
    dcam.cy *= DS;
    float *depth;
    if ((e = render_depth_map(m, &dcam, &depth))) return e;
    double bias = render_depth_bias(&cam);

    /* each undirected edge once, in a fixed order */
    size_t ne = 0, cap = (size_t)(m->nf ? m->fstart[m->nf] : 0);
    int64_t *edges = malloc((cap + 1) * sizeof *edges);
    SegList vis = {0}, hid = {0};
    if (!edges) { free(depth); return geom_fail(GEOM_ENOMEM, "out of memory"); }
    for (int f = 0; f < m->nf; f++) {
        const int *fv = MESH_FACE(m, f);
        int n = MESH_DEGREE(m, f);
        for (int i = 0; i < n; i++) {
            int64_t a = fv[i], b = fv[(i + 1) % n];
            if (a == b) continue;
            edges[ne++] = a < b ? a << 32 | b : b << 32 | a;
        }
    }
    qsort(edges, ne, sizeof *edges, edge_cmp);
    int W = o->width, H = o->height, DW = dcam.width, DH = dcam.height;
    for (size_t k = 0; k < ne && !e; k++) {
        if ((k & 0xfff) == 0 && interrupt_pending()) { e = GEOM_EINTR; break; }   /* Ctrl-C */
        if (k && edges[k] == edges[k - 1]) continue;
        double va[3], vb[3];
        camera_to_view(&cam, m->xyz + 3 * (edges[k] >> 32), va);
        camera_to_view(&cam, m->xyz + 3 * (edges[k] & 0xFFFFFFFF), vb);
        if (!cam.ortho) {
            double nr = cam.near;
            if (va[2] < nr && vb[2] < nr) continue;
            if (va[2] < nr || vb[2] < nr) {
                double t = (nr - va[2]) / (vb[2] - va[2]), c[3];
                for (int q = 0; q < 3; q++) c[q] = va[q] + t * (vb[q] - va[q]);
                memcpy(va[2] < nr ? va : vb, c, sizeof c);
            }
        }
        double p[3], x0, y0, x1, y1;
        /* project from camera space: put the point back in the world first */
        double wa[3], wb[3];
        for (int q = 0; q < 3; q++) {
            wa[q] = cam.eye[q] + va[0] * cam.right[q] + va[1] * cam.up[q] - va[2] * cam.back[q];
            wb[q] = cam.eye[q] + vb[0] * cam.right[q] + vb[1] * cam.up[q] - vb[2] * cam.back[q];
        }
        camera_project(&cam, wa, &x0, &y0, NULL);
        camera_project(&cam, wb, &x1, &y1, NULL);
        double len = hypot(x1 - x0, y1 - y0);
        /* skip edges wholly outside the picture */
        if ((x0 < -len && x1 < -len) || (y0 < -len && y1 < -len) ||
            (x0 > W + len && x1 > W + len) || (y0 > H + len && y1 > H + len))
            continue;
        int pieces = (int)ceil(len / 3);
        if (pieces < 1) pieces = 1;
        if (pieces > 64) pieces = 64;
        int run_vis = -1;
        double rx = x0, ry = y0;
        for (int i = 0; i <= pieces && !e; i++) {
            int v = -1;
            double ex, ey;
            if (i < pieces) {
                double t = (i + 0.5) / pieces;
                for (int q = 0; q < 3; q++) p[q] = wa[q] + t * (wb[q] - wa[q]);
                double px, py, d;
                camera_project(&cam, p, &px, &py, &d);
                v = visible_at(depth, DW, DH, px * DS, py * DS, d, bias);
            }
            if (i == pieces || (run_vis >= 0 && v != run_vis)) {
                double t = (double)i / pieces;
                for (int q = 0; q < 3; q++) p[q] = wa[q] + t * (wb[q] - wa[q]);
                camera_project(&cam, p, &ex, &ey, NULL);
                if (run_vis == 1) e = seg_push(&vis, rx, ry, ex, ey);
                else if (run_vis == 0 && o->hidden) e = seg_push(&hid, rx, ry, ex, ey);
                rx = ex; ry = ey;
            }
            run_vis = v;
        }
    }
    free(edges);
    free(depth);
    if (e) {
        free(vis.s); free(hid.s);
        return geom_fail(e, e == GEOM_EINTR ? "interrupted" : "out of memory");
    }

    AtomicFile af;
    if ((e = atomic_open(&af, path))) { free(vis.s); free(hid.s); return e; }
    char buf[512], bg[8], lc[8], hc[8], lw[32], hw[32];
    double hcol[3];
    for (int q = 0; q < 3; q++) hcol[q] = 0.45 * o->line_color[q] + 0.55 * o->background[q];
    hex_color(bg, o->background);
    hex_color(lc, o->line_color);
    hex_color(hc, hcol);
    double width = o->line_width > 0 ? o->line_width : 1;
    put_num(lw, width);
    put_num(hw, width * 0.75);
    int n = snprintf(buf, sizeof buf,
                     "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                     "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                     "viewBox=\"0 0 %d %d\">\n"
                     "<rect width=\"%d\" height=\"%d\" fill=\"%s\"/>\n", W, H, W, H, W, H, bg);
    e = atomic_write(&af, buf, (size_t)n);
    if (!e && o->hidden) {
        char dash1[32], dash2[32];
        put_num(dash1, 4 * width);
        put_num(dash2, 3 * width);
        snprintf(buf, sizeof buf, "<g fill=\"none\" stroke=\"%s\" stroke-width=\"%s\" "
                 "stroke-dasharray=\"%s %s\" stroke-linecap=\"round\">\n", hc, hw, dash1, dash2);
        e = write_group(&af, &hid, buf);
    }
    if (!e) {
        snprintf(buf, sizeof buf, "<g fill=\"none\" stroke=\"%s\" stroke-width=\"%s\" "
                 "stroke-linecap=\"round\">\n", lc, lw);
        e = write_group(&af, &vis, buf);
    }
    if (!e) e = atomic_write(&af, "</svg>\n", 7);
    free(vis.s);
    free(hid.s);
    if (e) { atomic_abort(&af); return e; }
    return atomic_commit(&af);
}
