/* Animated PNG (render_apng, write-apng) and the PNG compression levels: the APNG's chunks
 * in order (IHDR, acTL, then per frame fcTL and its IDAT or fdAT chunks, IEND), sequence
 * numbers 0, 1, 2 ... across fcTL and fdAT, every CRC, the frame count, size and delay, and
 * each frame decoding (by the tests' own inflate) to the very pixels render_pixels draws
 * with the same camera; bad input refused with no file written; every compression level
 * decoding to the same pixels, smaller files at higher levels, and the same bytes twice. */
#include "check.h"
#include "shapes.h"
#include "inflate.h"
#include "files.h"
#include "geom/imagefile.h"
#include "geom/raster.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static void put32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v >> 24); p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8); p[3] = (unsigned char)v;
}

/* appends a chunk with its CRC to buf */
static size_t chunk(unsigned char *buf, size_t at, const char *type, const unsigned char *d, size_t n)
{
    put32(buf + at, (uint32_t)n);
    memcpy(buf + at + 4, type, 4);
    if (n) memcpy(buf + at + 8, d, n);
    put32(buf + at + 8 + n, inf_crc(buf + at + 4, n + 4));
    return at + 12 + n;
}

/* decodes one frame's zlib stream Z as a still PNG of W x H: *rgb, 0 or a reason */
static int decode_frame(const unsigned char *z, size_t zn, int w, int h, unsigned char **rgb)
{
    unsigned char *f = malloc(zn + 128);
    static const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    unsigned char ihdr[13] = {0};
    put32(ihdr, (uint32_t)w); put32(ihdr + 4, (uint32_t)h);
    ihdr[8] = 8; ihdr[9] = 2;
    memcpy(f, sig, 8);
    size_t at = chunk(f, 8, "IHDR", ihdr, 13);
    at = chunk(f, at, "IDAT", z, zn);
    at = chunk(f, at, "IEND", NULL, 0);
    int bad = 0, pw = 0, ph = 0;
    int e = png_read(f, at, &pw, &ph, rgb, &bad, NULL);
    free(f);
    return e ? e : bad ? 1 : (pw != w || ph != h) ? 2 : 0;
}

typedef struct Parsed {
    int ok, frames, plays, delay_num, delay_den, w, h, nframes_seen;
    unsigned char *zs[8];
    size_t zn[8];
    char why[128];
} Parsed;

static void parse_apng(const unsigned char *f, size_t n, Parsed *p)
{
    memset(p, 0, sizeof *p);
    static const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    if (n < 8 || memcmp(f, sig, 8)) { snprintf(p->why, sizeof p->why, "no signature"); return; }
    size_t pos = 8;
    uint32_t seq = 0;
    int index = 0, cur = -1, iend = 0;
    while (pos + 12 <= n && !iend) {
        uint32_t len = be32(f + pos);
        const unsigned char *type = f + pos + 4, *d = f + pos + 8;
        if (pos + 12 + len > n) { snprintf(p->why, sizeof p->why, "chunk past the end"); return; }
        if (inf_crc(type, len + 4) != be32(d + len)) { snprintf(p->why, sizeof p->why, "bad CRC in chunk %d", index); return; }
        char t[5] = {0};
        memcpy(t, type, 4);
        int want_ihdr = index == 0, want_actl = index == 1;
        if (want_ihdr != !strcmp(t, "IHDR") || want_actl != !strcmp(t, "acTL")) {
            snprintf(p->why, sizeof p->why, "chunk %d is %s", index, t); return;
        }
        if (!strcmp(t, "IHDR")) { p->w = (int)be32(d); p->h = (int)be32(d + 4); }
        else if (!strcmp(t, "acTL")) { p->frames = (int)be32(d); p->plays = (int)be32(d + 4); }
        else if (!strcmp(t, "fcTL")) {
            if (len != 26 || be32(d) != seq++) { snprintf(p->why, sizeof p->why, "fcTL %d: sequence", cur + 1); return; }
            if ((int)be32(d + 4) != p->w || (int)be32(d + 8) != p->h || be32(d + 12) || be32(d + 16) || d[24] || d[25]) {
                snprintf(p->why, sizeof p->why, "fcTL %d: not the whole picture", cur + 1); return;
            }
            p->delay_num = d[20] << 8 | d[21];
            p->delay_den = d[22] << 8 | d[23];
            if (++cur >= 8) { snprintf(p->why, sizeof p->why, "too many frames"); return; }
        } else if (!strcmp(t, "IDAT") || !strcmp(t, "fdAT")) {
            int fd = !strcmp(t, "fdAT");
            if (cur < 0 || (cur == 0) == fd) { snprintf(p->why, sizeof p->why, "%s in frame %d", t, cur); return; }
            if (fd && be32(d) != seq++) { snprintf(p->why, sizeof p->why, "fdAT: sequence"); return; }
            size_t k = fd ? 4 : 0;
            p->zs[cur] = realloc(p->zs[cur], p->zn[cur] + len - k + 1);
            memcpy(p->zs[cur] + p->zn[cur], d + k, len - k);
            p->zn[cur] += len - k;
        } else if (!strcmp(t, "IEND")) iend = 1;
        else { snprintf(p->why, sizeof p->why, "unexpected chunk %s", t); return; }
        pos += 12 + len;
        index++;
    }
    if (!iend || pos != n) { snprintf(p->why, sizeof p->why, "no IEND at the end"); return; }
    p->nframes_seen = cur + 1;
    p->ok = 1;
}

static uint64_t fnv(const unsigned char *p, size_t n)
{
    uint64_t h = 1469598103934665603ull;
    for (size_t i = 0; i < n; i++) { h ^= p[i]; h *= 1099511628211ull; }
    return h;
}

int main(void)
{
    char dir[256], path[300];
    snprintf(dir, sizeof dir, "%s/dessin-apng-%ld", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp", (long)getpid());
    mkdir(dir, 0700);
    snprintf(path, sizeof path, "%s/a.png", dir);

    /* three frames: a torus swelling and turning */
    Mesh t[3];
    const Mesh *frames[3];
    for (int i = 0; i < 3; i++) {
        t[i] = shape_torus(40, 24, 30 + 4 * i, 10);
        for (int v = 0; v < t[i].nv; v++) t[i].xyz[3 * v + 2] += 0.2 * i * t[i].xyz[3 * v];
        frames[i] = &t[i];
    }
    RenderOptions o;
    render_options_default(&o);
    o.width = 96; o.height = 72; o.palette = 1; o.elevation = 30;
    CHECK_INT("write an APNG of three frames", 0, render_apng(frames, 3, &o, 0.125, path));
    size_t n = 0;
    unsigned char *f = slurp(path, &n);
    Parsed p;
    parse_apng(f, n, &p);
    if (!p.ok) printf("FAIL APNG structure: %s\n", p.why);
    else printf("PASS APNG chunks in order, sequence numbers and CRCs\n");
    CHECK_INT("acTL: three frames", 3, p.frames);
    CHECK_INT("acTL: played in a loop", 0, p.plays);
    CHECK_INT("three frames found", 3, p.nframes_seen);
    CHECK("fcTL: the delay is 125/1000 s", p.delay_num == 125 && p.delay_den == 1000);
    CHECK("IHDR: the picture's size", p.w == 96 && p.h == 72);
    /* one camera: the box of every frame's vertices */
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int i = 0; i < 3; i++)
        for (int v = 0; v < t[i].nv; v++)
            for (int k = 0; k < 3; k++) {
                double x = t[i].xyz[3 * v + k];
                if (x < lo[k]) lo[k] = x;
                if (x > hi[k]) hi[k] = x;
            }
    RenderOptions fo = o;
    fo.has_frame = 1;
    memcpy(fo.frame, lo, sizeof lo);
    memcpy(fo.frame + 3, hi, sizeof hi);
    uint64_t frame_hash[3] = {0, 0, 0};
    for (int i = 0; i < 3 && p.ok; i++) {
        unsigned char *got = NULL, *want = NULL;
        int e = decode_frame(p.zs[i], p.zn[i], 96, 72, &got);
        render_pixels(&t[i], &fo, &want);
        char what[80];
        snprintf(what, sizeof what, "frame %d decodes to the pixels render draws with that camera", i);
        CHECK(what, e == 0 && got && want && memcmp(got, want, 96 * 72 * 3) == 0);
        if (got) frame_hash[i] = fnv(got, 96 * 72 * 3);
        free(got); free(want);
    }
    CHECK("the frames differ from each other", frame_hash[0] != frame_hash[1] && frame_hash[1] != frame_hash[2]);
    for (int i = 0; i < 8; i++) free(p.zs[i]);
    /* the same input gives the same bytes, with any number of threads */
    int old = render_set_threads(1);
    char path2[300];
    snprintf(path2, sizeof path2, "%s/b.png", dir);
    render_apng(frames, 3, &o, 0.125, path2);
    render_set_threads(old);
    size_t n2 = 0;
    unsigned char *f2 = slurp(path2, &n2);
    CHECK("the same frames give the same bytes (1 thread against 2)", f2 && n2 == n && memcmp(f, f2, n) == 0);
    free(f2);
    /* with a frame box given, each frame is render's picture with that box */
    RenderOptions bo = o;
    bo.has_frame = 1;
    double box[6] = {-60, -60, -30, 60, 60, 30};
    memcpy(bo.frame, box, sizeof box);
    CHECK_INT("an APNG of one frame with a frame box", 0, render_apng(frames + 1, 1, &bo, 0, path2));
    f2 = slurp(path2, &n2);
    parse_apng(f2, n2, &p);
    {
        unsigned char *got = NULL, *want = NULL;
        int e = p.ok ? decode_frame(p.zs[0], p.zn[0], 96, 72, &got) : -1;
        render_pixels(&t[1], &bo, &want);
        CHECK("one frame, framed: structure and pixels", p.ok && p.frames == 1 && p.nframes_seen == 1 &&
              e == 0 && got && want && memcmp(got, want, 96 * 72 * 3) == 0);
        free(got); free(want);
        free(p.zs[0]);
    }
    free(f2);
    /* bad input: refused, nothing written */
    unlink(path2);
    CHECK("no frames: refused", render_apng(frames, 0, &o, 0.1, path2) == GEOM_EINVAL);
    CHECK("a negative delay: refused", render_apng(frames, 3, &o, -1, path2) == GEOM_EINVAL);
    CHECK("a delay over 65.535 s: refused", render_apng(frames, 3, &o, 70, path2) == GEOM_EINVAL);
    RenderOptions bad = o;
    bad.width = 0;
    CHECK("a bad size: refused", render_apng(frames, 3, &bad, 0.1, path2) == GEOM_EINVAL);
    CHECK("nothing written for bad input", access(path2, F_OK) != 0);
    free(f);

    /* compression levels: the same pixels at every level, the same bytes twice */
    unsigned char *rgb = NULL;
    render_pixels(&t[2], &o, &rgb);
    long size[PNG_MAX_LEVEL + 1];
    int same_pixels = 1, same_bytes = 1;
    for (int level = 0; level <= PNG_MAX_LEVEL; level++) {
        int was = png_set_level(level);
        image_write(path, 96, 72, rgb);
        image_write(path2, 96, 72, rgb);
        png_set_level(was);
        unsigned char *a = slurp(path, &n), *b = slurp(path2, &n2), *img = NULL;
        int w = 0, h = 0, bc = 0;
        same_bytes &= a && b && n == n2 && memcmp(a, b, n) == 0;
        same_pixels &= png_read(a, n, &w, &h, &img, &bc, NULL) == 0 && bc == 0 && w == 96 && h == 72 &&
                       memcmp(img, rgb, 96 * 72 * 3) == 0;
        size[level] = (long)n;
        free(a); free(b); free(img);
    }
    CHECK("every compression level decodes to the picture's pixels", same_pixels);
    CHECK("every compression level gives the same bytes twice", same_bytes);
    CHECK("level 0 stores (the largest file), level 1 compresses", size[0] > 96 * 72 * 3 && size[1] < size[0] / 2);
    CHECK("the top level's file is the smallest", size[PNG_MAX_LEVEL] <= size[1]);
    CHECK_INT("png_set_level with a negative level only asks", PNG_DEFAULT_LEVEL, png_set_level(-1));
    free(rgb);
    unlink(path); unlink(path2); rmdir(dir);
    for (int i = 0; i < 3; i++) mesh_free(&t[i]);
    return check_status();
}
