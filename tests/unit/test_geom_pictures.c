/* Pictures of real solids: a glued arm of hexagonal plates, bent at the elbow and
 * subdivided, and a subdivided cube (extraordinary points), rendered and checked for holes
 * (background that cannot be reached from the border), speckles (a pixel unlike all four of
 * its neighbours) and determinism. With DESSIN_PICTURES=FOLDER set, 800x800 pictures are
 * written there to look at. */
#include "check.h"
#include "plates.h"
#include "geom/glue.h"
#include "geom/plate.h"
#include "geom/pose.h"
#include "geom/raster.h"
#include "geom/skin.h"
#include "geom/subdiv.h"
#include "geom/svg.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double XN[3] = {1, 0, 0};

/* upper arm along +x from the shoulder, elbow at x 20, forearm to the wrist */
static int bent_arm(Model *arm, double degrees)
{
    static const double up[] = {0, 4, 8, 12, 16}, ur[] = {2.6, 2.5, 2.3, 2.1, 2.0};
    static const double fo[] = {24, 28, 32, 36, 40}, fr[] = {1.9, 2.0, 1.8, 1.5, 1.3};
    Model u, e, f;
    Plate p;
    double c[3] = {20, 0, 0};
    if (tube("upper", up, ur, 5, 3, &u) || tube("forearm", fo, fr, 5, 1, &f)) return 1;
    if (plate_regular(6, 1.95, 0, c, XN, 0, 0, &p)) return 1;
    JointSpec s;
    null_solid_defaults(&s);
    s.name = "elbow";
    int rc = null_solid(&p, &s, &e);
    plate_free(&p);
    if (rc) return rc;
    const Model *parts[3] = {&u, &e, &f};
    rc = glue(parts, 3, NULL, arm);
    model_free(&u); model_free(&e); model_free(&f);
    if (rc) return rc;
    arm->joints[0].angle[1] = degrees;
    MuscleEffect eff = {-0.5 * degrees / 90.0, 1.0 * degrees / 90.0, 1, 1, {0, 0, 0}, 0, {0, 0, 0}};
    return pose_apply(arm, &eff);
}

static int unreachable_background(const unsigned char *img, int w, int h, const unsigned char *bg)
{
    unsigned char *seen = calloc((size_t)w * h, 1);
    int *stack = malloc(sizeof(int) * (size_t)w * h);
    int top = 0, bgcount = 0, reached = 0;
#define IS_BG(i) (memcmp(img + 3 * (size_t)(i), bg, 3) == 0)
    for (int i = 0; i < w * h; i++) {
        if (IS_BG(i)) bgcount++;
        int x = i % w, y = i / w;
        if ((x == 0 || y == 0 || x == w - 1 || y == h - 1) && IS_BG(i)) { seen[i] = 1; stack[top++] = i; }
    }
    while (top) {
        int i = stack[--top], x = i % w, y = i / w;
        reached++;
        int nb[4] = {x > 0 ? i - 1 : -1, x < w - 1 ? i + 1 : -1, y > 0 ? i - w : -1, y < h - 1 ? i + w : -1};
        for (int k = 0; k < 4; k++)
            if (nb[k] >= 0 && !seen[nb[k]] && IS_BG(nb[k])) { seen[nb[k]] = 1; stack[top++] = nb[k]; }
    }
#undef IS_BG
    free(seen);
    free(stack);
    return bgcount - reached;
}

/* pixels of the surface (not background, not next to it) brighter or darker in some
 * channel than all four neighbours by more than TOL: dots, not gradients */
static int speckles(const unsigned char *img, int w, int h, const unsigned char *bg, int tol)
{
    int n = 0;
    for (int y = 1; y < h - 1; y++)
        for (int x = 1; x < w - 1; x++) {
            const unsigned char *p = img + 3 * ((size_t)y * w + x);
            const unsigned char *q[4] = {p - 3, p + 3, p - 3 * (size_t)w, p + 3 * (size_t)w};
            int near_bg = memcmp(p, bg, 3) == 0, odd = 0;
            for (int k = 0; k < 4; k++) if (memcmp(q[k], bg, 3) == 0) near_bg = 1;
            for (int c = 0; c < 3 && !near_bg; c++) {
                int lo = 255, hi = 0;
                for (int k = 0; k < 4; k++) { if (q[k][c] < lo) lo = q[k][c]; if (q[k][c] > hi) hi = q[k][c]; }
                if (p[c] > hi + tol || p[c] < lo - tol) odd = 1;
            }
            n += odd;
        }
    return n;
}

static void check_picture(const char *label, const Mesh *m, const RenderOptions *o, int lines)
{
    unsigned char *img, *again;
    char name[200];
    snprintf(name, sizeof name, "%s renders", label);
    CHECK_INT(name, 0, render_pixels(m, o, &img));
    const unsigned char white[3] = {255, 255, 255};
    int surface = 0;
    for (int i = 0; i < o->width * o->height; i++) surface += memcmp(img + 3 * i, white, 3) != 0;
    snprintf(name, sizeof name, "%s covers a good part of the picture", label);
    CHECK(name, surface > o->width * o->height / 30);
    if (!lines) {    /* lines may close off background: only surfaces must not */
        snprintf(name, sizeof name, "%s: no holes or cracks (background cut off from the border)", label);
        CHECK_INT(name, 0, unreachable_background(img, o->width, o->height, white));
    }
    if (!lines) {    /* a thin anti-aliased line is darker than all its neighbours */
        snprintf(name, sizeof name, "%s: no speckles", label);
        CHECK_INT(name, 0, speckles(img, o->width, o->height, white, 12));
    }
    render_pixels(m, o, &again);
    snprintf(name, sizeof name, "%s: the same pixels twice", label);
    CHECK(name, memcmp(img, again, (size_t)o->width * o->height * 3) == 0);
    free(img);
    free(again);
}

int main(void)
{
    Model arm;
    CHECK_INT("arm built and bent 65 degrees", 0, bent_arm(&arm, 65));
    Mesh s3;
    CHECK_INT("arm subdivided 3 times", 0, mesh_subdivide(&arm.mesh, 3, SUBDIV_DOO_SABIN, 20000000LL, &s3));
    RenderOptions o;
    render_options_default(&o);
    o.width = o.height = 300;
    view_angles(VIEW_THREE_QUARTER, &o.azimuth, &o.elevation);
    check_picture("level-3 arm, three-quarter", &s3, &o, 0);
    view_angles(VIEW_TOP, &o.azimuth, &o.elevation);
    o.palette = 1;
    check_picture("level-3 arm, top, parts coloured", &s3, &o, 0);
    view_angles(VIEW_FRONT, &o.azimuth, &o.elevation);
    o.fov = 0;
    o.samples = 1;
    check_picture("level-3 arm, front, orthographic, one sample", &s3, &o, 0);

    /* pick on the control solid sees the picture of its surface drawn over by it */
    render_options_default(&o);
    view_angles(VIEW_THREE_QUARTER, &o.azimuth, &o.elevation);
    Camera with, alone;
    o.overlay = &arm.mesh;
    camera_fit(&with, &s3, &o);
    o.overlay = NULL;
    camera_fit(&alone, &arm.mesh, &o);
    CHECK("surface with its control overlay frames exactly as the control alone",
          memcmp(&with, &alone, sizeof with) == 0);
    int ix, iy, v;
    double fx, fy;
    camera_project(&with, arm.mesh.xyz + 3 * 7, &fx, &fy, NULL);
    ix = (int)fx; iy = (int)fy;
    render_pick(&arm.mesh, &o, ix, iy, &v);
    CHECK_INT("pick at a control vertex drawn in the overlaid picture finds it", 7, v);

    Mesh cube;
    memset(&cube, 0, sizeof cube);
    static const int faces[24] = {0, 4, 6, 2, 1, 3, 7, 5, 0, 1, 5, 4, 2, 6, 7, 3, 0, 2, 3, 1, 4, 5, 7, 6};
    double xyz[24];
    int fstart[7], fv[24];
    for (int i = 0; i < 8; i++) {
        xyz[3 * i] = i & 1 ? 1 : -1; xyz[3 * i + 1] = i & 2 ? 1 : -1; xyz[3 * i + 2] = i & 4 ? 1 : -1;
    }
    for (int f = 0; f <= 6; f++) fstart[f] = 4 * f;
    memcpy(fv, faces, sizeof faces);
    cube.nv = 8; cube.nf = 6; cube.xyz = xyz; cube.fstart = fstart; cube.fv = fv;
    Mesh ball;
    CHECK_INT("cube subdivided 5 times", 0, mesh_subdivide(&cube, 5, SUBDIV_DOO_SABIN, 20000000LL, &ball));
    render_options_default(&o);
    o.width = o.height = 300;
    view_angles(VIEW_THREE_QUARTER, &o.azimuth, &o.elevation);
    check_picture("level-5 cube, three-quarter", &ball, &o, 0);
    o.overlay = &cube;
    check_picture("level-5 cube under its control cube", &ball, &o, 1);

    const char *out = getenv("DESSIN_PICTURES");
    if (out) {
        char p[512];
        render_options_default(&o);
        view_angles(VIEW_THREE_QUARTER, &o.azimuth, &o.elevation);
        o.overlay = &arm.mesh;
        snprintf(p, sizeof p, "%s/arm.png", out);
        render_file(&s3, &o, p);
        o.overlay = NULL;
        o.palette = 1;
        view_angles(VIEW_TOP, &o.azimuth, &o.elevation);
        snprintf(p, sizeof p, "%s/arm-top.png", out);
        render_file(&s3, &o, p);
        o.palette = 0;
        view_angles(VIEW_THREE_QUARTER, &o.azimuth, &o.elevation);
        o.overlay = &cube;
        snprintf(p, sizeof p, "%s/ball.png", out);
        render_file(&ball, &o, p);
        o.overlay = NULL;
        o.hidden = 1;
        snprintf(p, sizeof p, "%s/arm.svg", out);
        svg_write(&arm.mesh, &o, p);
        o.wireframe = 1;
        o.flat = 1;
        Mesh s1;
        mesh_subdivide(&arm.mesh, 1, SUBDIV_DOO_SABIN, 20000000LL, &s1);
        snprintf(p, sizeof p, "%s/arm-flat-wire.png", out);
        render_file(&s1, &o, p);
        mesh_free(&s1);
    }
    mesh_free(&ball);
    mesh_free(&s3);
    model_free(&arm);
    return check_status();
}
