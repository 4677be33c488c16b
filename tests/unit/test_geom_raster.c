/* Pictures: views and framing, shading of a known scene, overlay and wireframe lines,
 * determinism, pick, bad options, and a tessellated sphere checked for cracks and
 * speckles. With DESSIN_PICTURES=FOLDER set, the pictures are also written there to look at. */
#include "check.h"
#include "shapes.h"
#include "files.h"
#include "inflate.h"
#include "geom/camera.h"
#include "geom/mesh.h"
#include "geom/raster.h"
#include "geom/vec3.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[256];

/* a UV sphere of NU x NV quads, triangles at the poles, faces turned outward */
static void make_sphere(Mesh *m, int nu, int nv, double r)
{
    memset(m, 0, sizeof *m);
    m->nv = 2 + nu * (nv - 1);
    m->nf = nu * nv;
    m->xyz = malloc(sizeof(double) * 3 * (size_t)m->nv);
    m->fstart = malloc(sizeof(int) * (size_t)(m->nf + 1));
    m->fv = malloc(sizeof(int) * 4 * (size_t)m->nf);
    double *p = m->xyz;
    p[0] = 0; p[1] = 0; p[2] = r;
    for (int i = 1; i < nv; i++)
        for (int j = 0; j < nu; j++) {
            double th = GEOM_PI * i / nv, ph = 2 * GEOM_PI * j / nu;
            double *q = p + 3 * (1 + (i - 1) * nu + j);
            q[0] = r * sin(th) * cos(ph); q[1] = r * sin(th) * sin(ph); q[2] = r * cos(th);
        }
    int last = m->nv - 1;
    p[3 * last] = 0; p[3 * last + 1] = 0; p[3 * last + 2] = -r;
    int nfv = 0, f = 0;
#define RING(i, j) (1 + ((i) - 1) * nu + ((j) % nu))
    for (int i = 0; i < nv; i++)
        for (int j = 0; j < nu; j++) {
            m->fstart[f++] = nfv;
            if (i == 0) { m->fv[nfv++] = 0; m->fv[nfv++] = RING(1, j); m->fv[nfv++] = RING(1, j + 1); }
            else if (i == nv - 1) { m->fv[nfv++] = RING(i, j); m->fv[nfv++] = last; m->fv[nfv++] = RING(i, j + 1); }
            else { m->fv[nfv++] = RING(i, j); m->fv[nfv++] = RING(i + 1, j); m->fv[nfv++] = RING(i + 1, j + 1); m->fv[nfv++] = RING(i, j + 1); }
        }
    m->fstart[f] = nfv;
#undef RING
    /* turn any face whose normal points inward */
    for (f = 0; f < m->nf; f++) {
        int *fv = MESH_FACE(m, f), n = MESH_DEGREE(m, f);
        double *a = p + 3 * fv[0], *b = p + 3 * fv[1], *c = p + 3 * fv[2];
        double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        double nn[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
        if (nn[0] * a[0] + nn[1] * a[1] + nn[2] * a[2] < 0)
            for (int k = 0; k < n / 2; k++) { int t = fv[k]; fv[k] = fv[n - 1 - k]; fv[n - 1 - k] = t; }
    }
}

static const unsigned char *px(const unsigned char *img, int w, int x, int y)
{
    return img + 3 * ((size_t)y * w + x);
}

static int lum(const unsigned char *p) { return p[0] + p[1] + p[2]; }

static void proj(const Mesh *m, const RenderOptions *o, double x, double y, double z, int *ix, int *iy)
{
    Camera c;
    camera_fit(&c, m, o);
    double p[3] = {x, y, z}, fx, fy;
    camera_project(&c, p, &fx, &fy, NULL);
    *ix = (int)floor(fx);
    *iy = (int)floor(fy);
}

static void test_views(void)
{
    Mesh cube = shape_centred_cube(1);
    RenderOptions o;
    render_options_default(&o);
    o.width = o.height = 100;
    Camera c;
    double p[3], x, y, d, x2, y2, d2;

    camera_fit(&c, &cube, &o);
    p[0] = 1; p[1] = 0; p[2] = 0;
    camera_project(&c, p, &x, &y, NULL);
    CHECK("front view: the figure's right (+x) is on the image's left", x < 50);
    p[0] = 0; p[2] = 1;
    camera_project(&c, p, &x, &y, NULL);
    CHECK("front view: z is up (top of the image)", y < 50);
    p[0] = 0; p[1] = 1; p[2] = 0;
    camera_project(&c, p, &x, &y, &d);
    p[1] = -1;
    camera_project(&c, p, &x2, &y2, &d2);
    CHECK("front view looks from +y", d < d2);

    CHECK_INT("view :top", 0, view_named("TOP", &o.azimuth, &o.elevation));
    camera_fit(&c, &cube, &o);
    p[0] = 0; p[1] = 1; p[2] = 0;
    camera_project(&c, p, &x, &y, NULL);
    CHECK("top view: the front is at the bottom", y > 50 && fabs(x - 50) < 1e-9);
    p[0] = 1; p[1] = 0;
    camera_project(&c, p, &x, &y, NULL);
    CHECK("top view: the figure's right is on the left, as in front", x < 50);

    view_named("right", &o.azimuth, &o.elevation);
    camera_fit(&c, &cube, &o);
    p[0] = 1; p[1] = 0; p[2] = 0;
    camera_project(&c, p, &x, &y, &d);
    p[0] = -1;
    camera_project(&c, p, &x, &y, &d2);
    CHECK("right view looks from +x", d < d2);
    view_named("left", &o.azimuth, &o.elevation);
    camera_fit(&c, &cube, &o);
    camera_project(&c, p, &x, &y, &d2);
    p[0] = 1;
    camera_project(&c, p, &x, &y, &d);
    CHECK("left view looks from -x", d2 < d);
    view_named("back", &o.azimuth, &o.elevation);
    camera_fit(&c, &cube, &o);
    p[0] = 1; p[1] = 0;
    camera_project(&c, p, &x, &y, NULL);
    CHECK("back view: the figure's right is on the image's right", x > 50);
    double az2, el2;
    CHECK("view names with a colon and in any case",
          view_named(":Three-Quarter", &az2, &el2) == 0 && az2 == 30 && el2 == 15);
    CHECK_INT("unknown view refused", GEOM_EINVAL, view_named("side", &o.azimuth, &o.elevation));
    CHECK_STR("unknown view message names it", "unknown view side (front, back, left, right, top or three-quarter)", geom_error_message());

    /* framing: every corner inside the picture, with the margin, and one of them touching it */
    const char *names[] = {"front", "back", "left", "right", "top", "three-quarter"};
    int all_in = 1, touches = 1;
    for (int v = 0; v < 6; v++)
        for (int pr = 0; pr < 2; pr++) {
            view_named(names[v], &o.azimuth, &o.elevation);
            o.fov = pr ? 0 : 30;
            camera_fit(&c, &cube, &o);
            double lo = 1e9, hi = -1e9;
            for (int i = 0; i < 8; i++) {
                camera_project(&c, cube.xyz + 3 * i, &x, &y, NULL);
                if (x < 5 - 1e-6 || x > 95 + 1e-6 || y < 5 - 1e-6 || y > 95 + 1e-6) all_in = 0;
                lo = fmin(lo, fmin(x, y));
                hi = fmax(hi, fmax(x, y));
            }
            if (!(fabs(lo - 5) < 1e-6 || fabs(hi - 95) < 1e-6)) touches = 0;
        }
    CHECK("framing keeps the mesh inside a 5% margin in every view", all_in);
    CHECK("framing fills the picture up to the margin", touches);
    mesh_free(&cube);
}

static void test_cube_shading(void)
{
    Mesh cube = shape_centred_cube(1);
    RenderOptions o;
    render_options_default(&o);
    o.width = o.height = 120;
    view_named("three-quarter", &o.azimuth, &o.elevation);
    unsigned char *img;
    CHECK_INT("render cube three-quarter", 0, render_pixels(&cube, &o, &img));
    const int corners[4][2] = {{0, 0}, {119, 0}, {0, 119}, {119, 119}};
    int bg = 1;
    for (int i = 0; i < 4; i++) {
        const unsigned char *q = px(img, 120, corners[i][0], corners[i][1]);
        if (q[0] != 255 || q[1] != 255 || q[2] != 255) bg = 0;
    }
    CHECK("background at the four corners", bg);
    int fx, fy, sx, sy, tx, ty;
    proj(&cube, &o, 0, 1, 0, &fx, &fy);     /* front face centre */
    proj(&cube, &o, -1, 0, 0, &sx, &sy);    /* left side face centre, seen at three-quarter */
    proj(&cube, &o, 0, 0, 1, &tx, &ty);     /* top */
    const unsigned char *front = px(img, 120, fx, fy), *side = px(img, 120, sx, sy);
    CHECK("front face centre is surface, not background", lum(front) < 3 * 255 - 30);
    CHECK("side face centre is surface, not background", lum(side) < 3 * 255 - 30);
    CHECK("lit front face brighter than the side face", lum(front) > lum(side) + 40);
    CHECK("front face is the surface colour (red over blue)", front[0] > front[2] + 30);
    /* flat: a face is one colour; the cube's faces are planar, so smooth = flat at the
     * centre only up to the normal averaging at corners: compare two points of one face */
    o.flat = 1;
    unsigned char *flat;
    render_pixels(&cube, &o, &flat);
    int ax, ay, bx, by;
    proj(&cube, &o, 0.5, 1, 0.5, &ax, &ay);
    proj(&cube, &o, -0.5, 1, -0.5, &bx, &by);
    CHECK("flat shading: one face, one colour", abs(lum(px(flat, 120, ax, ay)) - lum(px(flat, 120, bx, by))) <= 3);
    CHECK("smooth shading: normals vary across a face",
          abs(lum(px(img, 120, ax, ay)) - lum(px(img, 120, bx, by))) > 6);
    free(flat);
    free(img);

    /* colour per part: +x half red, -x half blue; seen from the front +x is on the left */
    for (int i = 0; i < 8; i++) cube.vpart[i] = i & 1 ? 0 : 1;
    double cols[6] = {0.9, 0.1, 0.1, 0.1, 0.1, 0.9};
    render_options_default(&o);
    o.width = o.height = 100;
    o.part_colors = cols;
    o.npart_colors = 2;
    render_pixels(&cube, &o, &img);
    const unsigned char *l = px(img, 100, 20, 50), *r = px(img, 100, 80, 50);
    CHECK("part colours: the figure's right part (red) on the image's left", l[0] > l[2] + 60);
    CHECK("part colours: the left part (blue) on the image's right", r[2] > r[0] + 60);
    free(img);
    /* a joint ring vertex takes its neighbours' colour */
    for (int i = 0; i < 8; i++) cube.vpart[i] = 1;
    cube.vpart[7] = -1;
    render_pixels(&cube, &o, &img);
    int jx, jy;
    proj(&cube, &o, 0.9, 1, 0.9, &jx, &jy);
    const unsigned char *c = px(img, 100, jx, jy);
    CHECK("joint ring vertices take the colour of their part neighbours", c[2] > c[0] + 60);
    free(img);
    mesh_free(&cube);
}

/* a flat-shaded cube face-on, rotated in the picture so its edges are slanted: one sample
 * per pixel gives two colours only, 4x4 samples give blends along the edges */
static void test_antialiasing(void)
{
    Mesh cube = shape_centred_cube(1);
    RenderOptions o;
    render_options_default(&o);
    o.width = o.height = 64;
    o.fov = 0;
    o.flat = 1;
    o.azimuth = 0;
    o.elevation = 0;
    /* turn the cube 20 degrees about y, the view axis: its front face becomes a slanted square */
    Mesh t = cube;
    double xyz[24];
    for (int i = 0; i < 8; i++) {
        double x = cube.xyz[3 * i], z = cube.xyz[3 * i + 2], a = 20 * GEOM_PI / 180;
        xyz[3 * i] = x * cos(a) - z * sin(a);
        xyz[3 * i + 1] = cube.xyz[3 * i + 1];
        xyz[3 * i + 2] = x * sin(a) + z * cos(a);
    }
    t.xyz = xyz;
    unsigned char *one, *many;
    o.samples = 1;
    render_pixels(&t, &o, &one);
    o.samples = 4;
    render_pixels(&t, &o, &many);
    unsigned char face[3];
    memcpy(face, px(one, 64, 32, 32), 3);
    int others = 0, blends = 0, inside_same = 1;
    for (int i = 0; i < 64 * 64; i++) {
        const unsigned char *p = one + 3 * i, *q = many + 3 * i;
        int bg = p[0] == 255 && p[1] == 255 && p[2] == 255;
        if (!bg && memcmp(p, face, 3) != 0) others++;
        int qbg = q[0] == 255 && q[1] == 255 && q[2] == 255;
        if (!qbg && memcmp(q, face, 3) != 0) blends++;
    }
    for (int y = 24; y < 40; y++)
        for (int x = 24; x < 40; x++)
            if (memcmp(px(many, 64, x, y), face, 3) != 0) inside_same = 0;
    CHECK_INT("one sample: every pixel is the face or the background", 0, others);
    CHECK("4x4 samples: edge pixels are blends", blends > 40);
    CHECK("4x4 samples: inside the face the colour is unchanged", inside_same);
    free(one);
    free(many);
    mesh_free(&cube);
}

/* a U-shaped face: a fan from its first corner would cover the notch between the prongs */
static void test_concave_face(void)
{
    double xyz[] = {0, 0, 0, 3, 0, 0, 3, 0, 2, 2, 0, 2, 2, 0, 1, 1, 0, 1, 1, 0, 2, 0, 0, 2};
    int fstart[2] = {0, 8}, fv[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    Mesh u = {8, 1, xyz, fstart, fv, NULL};
    RenderOptions o;
    render_options_default(&o);
    o.width = 90; o.height = 60;
    o.fov = 0;
    for (int rev = 0; rev < 2; rev++) {
        if (rev) for (int i = 0; i < 4; i++) { int t = fv[i]; fv[i] = fv[7 - i]; fv[7 - i] = t; }
        unsigned char *img;
        render_pixels(&u, &o, &img);
        int nx, ny, lx, ly, rx, ry, bx, by;
        proj(&u, &o, 1.5, 0, 1.6, &nx, &ny);    /* the notch */
        proj(&u, &o, 0.5, 0, 1.5, &lx, &ly);    /* a prong */
        proj(&u, &o, 2.5, 0, 1.5, &rx, &ry);    /* the other prong */
        proj(&u, &o, 1.5, 0, 0.5, &bx, &by);    /* the base */
        const unsigned char *n = px(img, 90, nx, ny);
        char name[100];
        snprintf(name, sizeof name, "concave face%s: the notch stays background", rev ? " (reversed)" : "");
        CHECK(name, n[0] == 255 && n[1] == 255 && n[2] == 255);
        snprintf(name, sizeof name, "concave face%s: prongs and base drawn", rev ? " (reversed)" : "");
        CHECK(name, lum(px(img, 90, lx, ly)) < 700 && lum(px(img, 90, rx, ry)) < 700 && lum(px(img, 90, bx, by)) < 700);
        free(img);
    }
    /* a concave quad (a dart) whose reflex corner is not on the fan's diagonal */
    double dq[] = {0, 0, 0, 2, 0, 1, 0, 0, 3, 0.8, 0, 1};
    int qs[2] = {0, 4}, qv[4] = {0, 1, 2, 3};
    Mesh q = {4, 1, dq, qs, qv, NULL};
    unsigned char *img;
    render_pixels(&q, &o, &img);
    int ox, oy, ix, iy;
    proj(&q, &o, 0.4, 0, 1, &ox, &oy);          /* in the dart's notch, outside the quad */
    proj(&q, &o, 1.2, 0, 1, &ix, &iy);          /* inside */
    CHECK("concave quad: the notch stays background", lum(px(img, 90, ox, oy)) == 765);
    CHECK("concave quad: its inside drawn", lum(px(img, 90, ix, iy)) < 700);
    free(img);
}

static void test_lines(void)
{
    Mesh cube = shape_centred_cube(1);
    RenderOptions o;
    render_options_default(&o);
    o.width = o.height = 160;
    o.line_width = 3;
    view_named("three-quarter", &o.azimuth, &o.elevation);
    unsigned char *plain, *over, *wire;
    render_pixels(&cube, &o, &plain);
    o.overlay = &cube;
    CHECK_INT("render with overlay", 0, render_pixels(&cube, &o, &over));
    o.overlay = NULL;
    o.wireframe = 1;
    CHECK_INT("render with wireframe", 0, render_pixels(&cube, &o, &wire));
    int vx, vy, hx, hy, mx, my;
    proj(&cube, &o, 0, 1, 1, &vx, &vy);      /* visible edge 6-7: front top */
    proj(&cube, &o, 1, -1, 0, &hx, &hy);     /* hidden edge 1-5: back right, behind the cube */
    proj(&cube, &o, -0.5, 0.5, 1, &mx, &my); /* middle of the top face: no edge */
    const unsigned char *ov = px(over, 160, vx, vy);
    CHECK("overlay line drawn in its colour on a visible edge",
          abs(ov[0] - 26) < 20 && abs(ov[1] - 41) < 20 && abs(ov[2] - 115) < 20);
    const unsigned char *wv = px(wire, 160, vx, vy);
    CHECK("wireframe line drawn on a visible edge", abs(wv[0] - 31) < 25 && abs(wv[1] - 31) < 25 && abs(wv[2] - 31) < 25);
    int dh = lum(px(plain, 160, hx, hy)) - lum(px(over, 160, hx, hy));
    int dv = lum(px(plain, 160, vx, vy)) - lum(px(over, 160, vx, vy));
    CHECK("hidden overlay edge drawn dimmed", dh > 20 && dh < dv / 2);
    CHECK("away from edges the overlay changes nothing",
          memcmp(px(plain, 160, mx, my), px(over, 160, mx, my), 3) == 0);
    CHECK("overlay leaves the corners background", memcmp(px(over, 160, 0, 0), "\xff\xff\xff", 3) == 0);
    free(plain); free(over); free(wire);
    mesh_free(&cube);
}

static void test_determinism(void)
{
    Mesh s;
    make_sphere(&s, 48, 24, 1);
    RenderOptions o;
    render_options_default(&o);
    o.width = 150; o.height = 110;
    o.samples = 3;
    o.wireframe = 1;
    view_named("three-quarter", &o.azimuth, &o.elevation);
    char a[300], b[300];
    snprintf(a, sizeof a, "%s/a.png", dir);
    snprintf(b, sizeof b, "%s/b.png", dir);
    CHECK_INT("render to png", 0, render_file(&s, &o, a));
    CHECK_INT("render again", 0, render_file(&s, &o, b));
    size_t na, nb;
    unsigned char *fa = slurp(a, &na), *fb = slurp(b, &nb);
    CHECK("the same render twice gives identical bytes", fa && fb && na == nb && memcmp(fa, fb, na) == 0);
    int w = 0, h = 0, bad = 0, types[3];
    unsigned char *rgb;
    CHECK_INT("the render reads back as PNG", 0, png_read(fa, na, &w, &h, &rgb, &bad, types));
    CHECK("the render's size and CRCs", w == 150 && h == 110 && bad == 0);
    unsigned char *mem;
    render_pixels(&s, &o, &mem);
    CHECK("the file holds the pixels render_pixels gives", memcmp(mem, rgb, 150 * 110 * 3) == 0);
    free(fa); free(fb); free(rgb); free(mem);
    unlink(b);

    snprintf(b, sizeof b, "%s/b.ppm", dir);
    CHECK_INT("render to ppm", 0, render_file(&s, &o, b));
    fb = slurp(b, &nb);
    CHECK("ppm by extension", fb && nb == 15 + 150 * 110 * 3 && memcmp(fb, "P6\n150 110\n255\n", 15) == 0);
    free(fb);
    unlink(b);

    /* bad options: refused, nothing written, the old file kept */
    RenderOptions bo;
    int refused = 0, total = 0;
#define TRY(stmt) do { bo = o; stmt; total++; \
        if (render_file(&s, &bo, a) == GEOM_EINVAL && !strstr(geom_error_message(), "render")) refused++; \
        else printf("not refused: %s\n", #stmt); } while (0)
    TRY(bo.width = 0);
    TRY(bo.width = 16385);
    TRY(bo.height = -3);
    TRY(bo.samples = 0);
    TRY(bo.samples = 5);
    TRY(bo.fov = 171);
    TRY(bo.fov = -1);
    TRY(bo.elevation = 91);
    TRY(bo.azimuth = NAN);
    TRY(bo.distance = -1);
    TRY(bo.background[1] = 1.5);
    TRY(bo.line_width = -1);
#undef TRY
    CHECK_INT("bad options refused with a message that does not name render", total, refused);
    size_t nc;
    unsigned char *fc = slurp(a, &nc);
    CHECK("bad options leave the old file untouched", fc && nc == na);
    free(fc);
    s.fv[5] = 99999;
    CHECK_INT("a face index out of range is refused", GEOM_EINVAL, render_file(&s, &o, a));
    s.fv[5] = 0;
    s.xyz[7] = NAN;
    CHECK_INT("a non-finite vertex is refused", GEOM_EINVAL, render_file(&s, &o, a));
    s.xyz[7] = 0;
    char nodir[300];
    snprintf(nodir, sizeof nodir, "%s/missing/x.png", dir);
    CHECK_INT("an unwritable path is a file error", GEOM_EIO, render_file(&s, &o, nodir));
    char sub[300];
    snprintf(sub, sizeof sub, "%s/adir.png", dir);
    mkdir(sub, 0755);
    CHECK_INT("rendering over a directory is a file error", GEOM_EIO, render_file(&s, &o, sub));
    struct stat st;
    CHECK("the directory is left as it was", stat(sub, &st) == 0 && S_ISDIR(st.st_mode));
    rmdir(sub);
    CHECK_INT("no temporary left behind: only the old picture in the folder", 1, count_files(dir));
    fc = slurp(a, &nc);
    CHECK("the old file is still intact", fc && nc == na);
    free(fc);
    unlink(a);
    mesh_free(&s);
}

static void test_pick(void)
{
    Mesh cube = shape_centred_cube(1);
    RenderOptions o;
    render_options_default(&o);
    o.width = o.height = 200;
    int x, y, v;
    proj(&cube, &o, 1, 1, 1, &x, &y);
    CHECK_INT("pick at a front corner's pixel", 0, render_pick(&cube, &o, x, y, &v));
    CHECK_INT("pick returns that front vertex", 7, v);
    CHECK_INT("pick a few pixels off still finds it", 7, (render_pick(&cube, &o, x + 3, y - 2, &v), v));
    proj(&cube, &o, 1, -1, 1, &x, &y);      /* vertex 5, behind the front face */
    render_pick(&cube, &o, x, y, &v);
    CHECK("pick never returns a hidden vertex", v != 5 && v != 1 && v != 0 && v != 4);
    CHECK_INT("pick at a hidden vertex gives the visible one drawn nearest", 7, v);
    view_named("three-quarter", &o.azimuth, &o.elevation);
    proj(&cube, &o, 1, -1, -1, &x, &y);     /* vertex 1: the far corner */
    render_pick(&cube, &o, x, y, &v);
    CHECK("pick at three-quarter skips the far corner", v >= 0 && v != 1);
    /* the nearest visible vertex by a direct computation */
    Camera c;
    camera_fit(&c, &cube, &o);
    int want = -1;
    double best = 1e300;
    for (int i = 0; i < 8; i++) {
        if (i == 1) continue;
        double fx, fy;
        camera_project(&c, cube.xyz + 3 * i, &fx, &fy, NULL);
        double d = (fx - x - 0.5) * (fx - x - 0.5) + (fy - y - 0.5) * (fy - y - 0.5);
        if (d < best) { best = d; want = i; }
    }
    CHECK_INT("pick at three-quarter finds the nearest of the visible seven", want, v);
    int own = 0;
    for (int i = 0; i < 8; i++) {
        int ix, iy;
        proj(&cube, &o, cube.xyz[3 * i], cube.xyz[3 * i + 1], cube.xyz[3 * i + 2], &ix, &iy);
        render_pick(&cube, &o, ix, iy, &v);
        own += i != 1 && v == i;
    }
    CHECK_INT("pick at each visible corner's pixel gives that corner", 7, own);
    o.width = 0;
    CHECK_INT("pick with a bad size is refused", GEOM_EINVAL, render_pick(&cube, &o, 1, 1, &v));
    CHECK_STR("pick's message names the width, not pick", "width 0 is not in 1..16384", geom_error_message());
    mesh_free(&cube);
}

static void test_sphere(void)
{
    Mesh s;
    make_sphere(&s, 96, 48, 1);
    RenderOptions o;
    render_options_default(&o);
    o.width = o.height = 400;
    o.fov = 0;
    o.samples = 1;
    unsigned char *img;
    CHECK_INT("render sphere", 0, render_pixels(&s, &o, &img));
    Camera c;
    camera_fit(&c, &s, &o);
    double R = c.focal * 1.0;
    int holes = 0, inside = 0, maxstep = 0;
    for (int y = 0; y < 400; y++)
        for (int x = 0; x < 400; x++) {
            double r = hypot(x + 0.5 - c.cx, y + 0.5 - c.cy);
            const unsigned char *q = px(img, 400, x, y);
            if (r < 0.98 * R) {
                inside++;
                if (q[0] == 255 && q[1] == 255 && q[2] == 255) holes++;
                if (x > 0 && hypot(x - 0.5 - c.cx, y + 0.5 - c.cy) < 0.9 * R)
                    for (int k = 0; k < 3; k++) {
                        int d = abs(q[k] - px(img, 400, x - 1, y)[k]);
                        if (d > maxstep) maxstep = d;
                    }
            }
        }
    CHECK("sphere covers its disc", inside > 90000);
    CHECK_INT("no cracks or holes inside the sphere's disc", 0, holes);
    printf("sphere: largest step between neighbour pixels %d\n", maxstep);
    CHECK("smooth shading: no speckles (neighbour pixels differ by at most 6)", maxstep <= 6);
    free(img);

    /* the eye inside the mesh, and a face filling far more than the picture: clipped */
    o.fov = 90;
    o.distance = 0.3;
    CHECK_INT("eye inside the sphere renders", 0, render_pixels(&s, &o, &img));
    int bgc = 0;
    for (int i = 0; i < 400 * 400; i++) bgc += img[3 * i] == 255 && img[3 * i + 1] == 255 && img[3 * i + 2] == 255;
    CHECK_INT("seen from inside, the sphere fills the picture", 0, bgc);
    free(img);
    o.fov = 170;
    o.distance = 1.0001;
    CHECK_INT("eye at the surface renders", 0, render_pixels(&s, &o, &img));
    free(img);

    const char *out = getenv("DESSIN_PICTURES");
    if (out) {
        char p[512];
        Mesh big, ctl;
        make_sphere(&big, 256, 128, 1);
        make_sphere(&ctl, 8, 4, 1.15);
        render_options_default(&o);
        view_named("three-quarter", &o.azimuth, &o.elevation);
        snprintf(p, sizeof p, "%s/sphere.png", out);
        render_file(&big, &o, p);
        o.overlay = &ctl;
        snprintf(p, sizeof p, "%s/sphere-overlay.png", out);
        render_file(&big, &o, p);
        o.overlay = NULL;
        o.flat = 1;
        snprintf(p, sizeof p, "%s/sphere-flat.png", out);
        render_file(&s, &o, p);
        o.flat = 0;
        o.wireframe = 1;
        snprintf(p, sizeof p, "%s/sphere-wire.png", out);
        render_file(&s, &o, p);
        mesh_free(&big);
        mesh_free(&ctl);
    }
    mesh_free(&s);
}

static void test_bands_and_sizes(void)
{
    Mesh s, ctl;
    make_sphere(&s, 40, 20, 1);
    make_sphere(&ctl, 6, 3, 1.2);
    RenderOptions o;
    render_options_default(&o);
    o.width = 200; o.height = 150;
    o.samples = 3;
    o.wireframe = 1;
    o.overlay = &ctl;
    view_named("three-quarter", &o.azimuth, &o.elevation);
    unsigned char *whole, *thin, *odd;
    render_pixels(&s, &o, &whole);
    render_set_band_limit(600 * 3);       /* one picture row per band */
    render_pixels(&s, &o, &thin);
    render_set_band_limit(600 * 7);       /* two rows (6 sample rows) per band */
    render_pixels(&s, &o, &odd);
    int v1, v2;
    render_pick(&s, &o, 90, 70, &v2);
    render_set_band_limit(0);
    render_pick(&s, &o, 90, 70, &v1);
    CHECK("bands of one row give the same picture", memcmp(whole, thin, 200 * 150 * 3) == 0);
    CHECK("bands of two rows give the same picture", memcmp(whole, odd, 200 * 150 * 3) == 0);
    CHECK("pick does not depend on bands", v1 == v2 && v1 >= 0);
    free(whole); free(thin); free(odd);

    unsigned char *img;
    o.width = 16384; o.height = 1; o.samples = 4;
    CHECK_INT("a 16384x1 picture at 4x4 samples", 0, render_pixels(&s, &o, &img));
    free(img);
    o.width = 1; o.height = 16384;
    CHECK_INT("a 1x16384 picture", 0, render_pixels(&s, &o, &img));
    free(img);
    o.width = o.height = 1; o.samples = 1;
    CHECK_INT("a 1x1 picture", 0, render_pixels(&s, &o, &img));
    CHECK("a 1x1 picture of a sphere is surface", img && !(img[0] == 255 && img[1] == 255 && img[2] == 255));
    free(img);
    Mesh empty;
    memset(&empty, 0, sizeof empty);
    o.width = 8; o.height = 4; o.overlay = NULL;
    CHECK_INT("an empty mesh renders", 0, render_pixels(&empty, &o, &img));
    int allbg = 1;
    for (int i = 0; i < 8 * 4 * 3; i++) allbg &= img[i] == 255;
    CHECK("an empty mesh gives only background", allbg);
    free(img);
    int v;
    CHECK_INT("pick on an empty mesh", 0, render_pick(&empty, &o, 1, 1, &v));
    CHECK_INT("pick on an empty mesh finds nothing", -1, v);
    o.background[0] = 0; o.background[1] = 0.5; o.background[2] = 1;
    render_pixels(&empty, &o, &img);
    CHECK("background colour as given (sRGB)", img[0] == 0 && abs(img[1] - 128) <= 1 && img[2] == 255);
    free(img);
    mesh_free(&s);
    mesh_free(&ctl);

    /* the same cube at 2^-900, 1 and 2^900: every step scales exactly, so the pictures must
     * be the same bytes, and nothing may overflow or underflow on the way */
    int same = 1, ok = 1;
    unsigned char *ref[2] = {NULL, NULL};
    for (int e2 = -900; e2 <= 900; e2 += 900)
        for (int pr = 0; pr < 2; pr++) {
            Mesh c = shape_centred_cube(ldexp(1, e2));
            render_options_default(&o);
            o.width = o.height = 64;
            o.fov = pr ? 30 : 0;
            o.wireframe = 1;
            view_named("three-quarter", &o.azimuth, &o.elevation);
            unsigned char *im;
            if (render_pixels(&c, &o, &im)) { ok = 0; mesh_free(&c); continue; }
            if (e2 == -900) { ref[pr] = im; mesh_free(&c); continue; }
            if (!ref[pr] || memcmp(im, ref[pr], 64 * 64 * 3) != 0) same = 0;
            free(im);
            mesh_free(&c);
        }
    free(ref[0]);
    free(ref[1]);
    CHECK("tiny and huge coordinates render", ok);
    CHECK("a cube at 2^-900, 1 and 2^900 gives the same picture, orthographic and perspective", same);
}

/* :frame -- a box framed instead of the mesh, so pictures of a moving solid share a camera */
static void test_frame(void)
{
    Mesh cube = shape_centred_cube(1), moved = shape_centred_cube(0.5);
    RenderOptions o;
    render_options_default(&o);
    o.width = o.height = 100;
    o.fov = 0;
    Camera a, b;
    camera_fit(&a, &cube, &o);
    o.has_frame = 1;
    const double box[6] = {-1, -1, -1, 1, 1, 1};
    memcpy(o.frame, box, sizeof box);
    camera_fit(&b, &cube, &o);
    CHECK("a frame equal to the cube's box gives the cube's own camera", memcmp(&a, &b, sizeof a) == 0);

    /* a box 4 wide and 2 high, front view, orthographic: 90 % of 100 pixels over 4 units */
    const double wide[6] = {-1, -1, -1, 3, 1, 1};
    memcpy(o.frame, wide, sizeof wide);
    camera_fit(&a, &cube, &o);
    camera_fit(&b, &moved, &o);
    CHECK("two meshes framed by one box share the camera", memcmp(&a, &b, sizeof a) == 0);
    CHECK_NEAR("the wide box: 22.5 pixels a unit", 22.5, a.focal, 1e-12);
    double p[3] = {-1, 0, 0}, x, y;
    camera_project(&a, p, &x, &y, NULL);
    CHECK_NEAR("x = -1 (the box's left end, the figure's left) at pixel 95", 95, x, 1e-9);
    CHECK_NEAR("z = 0 at the middle row", 50, y, 1e-9);
    p[0] = 3;
    camera_project(&a, p, &x, &y, NULL);
    CHECK_NEAR("x = 3 at pixel 5", 5, x, 1e-9);

    /* perspective: the same box, the same camera for both meshes */
    o.fov = 30;
    camera_fit(&a, &cube, &o);
    camera_fit(&b, &moved, &o);
    CHECK("perspective: one box, one camera", memcmp(&a, &b, sizeof a) == 0);

    o.frame[0] = 5;
    CHECK_INT("a box whose low corner is above its high one is refused", GEOM_EINVAL, render_check(&cube, &o));
    o.frame[0] = NAN;
    CHECK_INT("a box with a NaN corner is refused", GEOM_EINVAL, render_check(&cube, &o));
    mesh_free(&cube);
    mesh_free(&moved);
}

int main(void)
{
    snprintf(dir, sizeof dir, "%s/dessin-raster-%ld", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp", (long)getpid());
    mkdir(dir, 0755);
    test_views();
    test_cube_shading();
    test_antialiasing();
    test_concave_face();
    test_lines();
    test_determinism();
    test_pick();
    test_bands_and_sizes();
    test_sphere();
    test_frame();
    rmdir(dir);
    return check_status();
}
