/* Pictures keep their pixels while the rasterizer is made faster: scenes of the kernel's own
 * shapes drawn by render_pixels, each compared with the FNV-1a hash of its pixels recorded
 * before the speed work (kept buffers, shared bands, faces binned once), under bands of
 * every height and any number of threads. With DESSIN_PRINT_HASHES set the hashes are printed instead of checked. */
#include "check.h"
#include "shapes.h"
#include "geom/camera.h"
#include "geom/raster.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint64_t fnv(const unsigned char *p, size_t n)
{
    uint64_t h = 1469598103934665603ull;
    for (size_t i = 0; i < n; i++) { h ^= p[i]; h *= 1099511628211ull; }
    return h;
}

typedef struct Scene { const char *name; uint64_t hash; } Scene;

static uint64_t picture_hash(const Mesh *m, const RenderOptions *o)
{
    unsigned char *rgb;
    if (render_pixels(m, o, &rgb)) return 0;
    uint64_t h = fnv(rgb, (size_t)o->width * o->height * 3);
    free(rgb);
    return h;
}

int main(void)
{
    int print = getenv("DESSIN_PRINT_HASHES") != NULL;
    Mesh torus = shape_torus(90, 60, 30, 10), trunk = shape_trunk(22, 7);
    Mesh cube = shape_cube(1), anti = shape_antiprism(9);
    torus.vpart = calloc((size_t)torus.nv, sizeof(int));
    for (int v = 0; v < torus.nv; v++) torus.vpart[v] = v * 5 / torus.nv;
    RenderOptions o[8];
    const Mesh *mesh[8];
    const char *name[8] = {"torus palette 3/4 view", "torus flat wireframe 1 sample",
                           "trunk overlay torus, perspective 70", "trunk orthographic 3x3 top",
                           "cube close enough to clip", "antiprism 4x4 samples from below",
                           "torus wide picture, part colours", "trunk tall picture, background"};
    static const double pc[5 * 3] = {0.9, 0.1, 0.1, 0.1, 0.9, 0.1, 0.1, 0.1, 0.9, 1, 1, 0, 0, 1, 1};
    static const uint64_t want[8] = {
        0xd228b081788ec54full, 0x762170f5c1c60d46ull, 0x02e50557f917b7ceull, 0xa95f19b0a7bf324cull,
        0x6fddd0b554367ea0ull, 0xf2e8c2d0c9b37dd6ull, 0x3b357ab2c4b23553ull, 0x5e8d6ce1a639076eull};
    for (int i = 0; i < 8; i++) { render_options_default(&o[i]); o[i].width = 160; o[i].height = 120; }
    mesh[0] = &torus; o[0].palette = 1; view_angles(VIEW_THREE_QUARTER, &o[0].azimuth, &o[0].elevation);
    mesh[1] = &torus; o[1].flat = 1; o[1].wireframe = 1; o[1].samples = 1; o[1].elevation = 50;
    mesh[2] = &trunk; o[2].overlay = &torus; o[2].fov = 70; o[2].azimuth = 40;
    mesh[3] = &trunk; o[3].fov = 0; o[3].samples = 3; o[3].elevation = 90;
    mesh[4] = &cube; o[4].distance = 0.9; o[4].azimuth = 25; o[4].elevation = 20;
    mesh[5] = &anti; o[5].samples = 4; o[5].elevation = -40; o[5].width = 90; o[5].height = 70;
    mesh[6] = &torus; o[6].part_colors = pc; o[6].npart_colors = 5; o[6].width = 300; o[6].height = 64;
    mesh[7] = &trunk; o[7].width = 50; o[7].height = 200; o[7].background[0] = 0.1;
    o[7].background[1] = 0.2; o[7].background[2] = 0.3; o[7].wireframe = 1;
    static const long limits[] = {0, 1, 7 * 160, 100000};
    static const int threads[] = {1, 8, 3, 2};
    for (int i = 0; i < 8; i++) {
        for (int l = 0; l < 4; l++) {
            render_set_band_limit(limits[l]);
            render_set_threads(threads[l]);
            uint64_t h = picture_hash(mesh[i], &o[i]);
            if (print) { if (l == 0) printf("0x%016llxull, /* %s */\n", (unsigned long long)h, name[i]); continue; }
            char what[160];
            snprintf(what, sizeof what, "%s: pixels as recorded, band limit %ld, %d threads", name[i],
                     limits[l], threads[l]);
            CHECK(what, h == want[i]);
        }
    }
    /* every thread count from 1 to 8 on bands of a few rows (so that every thread has some),
     * and pictures made again on kept buffers after a larger and a smaller one */
    render_set_band_limit(2000);
    for (int t = 1; t <= 8; t++) {
        render_set_threads(t);
        int same = 1;
        for (int i = 0; i < 8; i++) same &= picture_hash(mesh[i], &o[i]) == want[i];
        char what[80];
        snprintf(what, sizeof what, "every scene as recorded with %d threads", t);
        if (!print) CHECK(what, same);
    }
    /* a mesh large enough that its vertices and face normals are shared between threads too */
    {
        Mesh big = shape_torus(300, 250, 30, 10);
        RenderOptions bo;
        render_options_default(&bo);
        bo.width = 200; bo.height = 150; bo.elevation = 35;
        render_set_band_limit(0);
        render_set_threads(1);
        uint64_t one = picture_hash(&big, &bo);
        int same = one != 0;
        for (int t = 2; t <= 4; t++) { render_set_threads(t); same &= picture_hash(&big, &bo) == one; }
        if (!print) CHECK("75,000 faces: the same pixels with 1, 2, 3 and 4 threads", same);
        mesh_free(&big);
    }
    render_set_threads(2);
    render_set_band_limit(0);
    render_release();
    if (!print) CHECK("pictures as recorded after the kept buffers are released",
                      picture_hash(mesh[0], &o[0]) == want[0] && picture_hash(mesh[7], &o[7]) == want[7]);
    mesh_free(&torus); mesh_free(&trunk); mesh_free(&cube); mesh_free(&anti);
    return check_status();
}
