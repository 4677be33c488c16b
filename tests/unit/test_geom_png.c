/* PNG, PPM and deflate: the writer's output read back by the tests' own decoder
 * (inflate.h), checksums against published values, exact bytes of a one-pixel PNG, and
 * atomic replacement of files. */
#include "check.h"
#include "files.h"
#include "inflate.h"
#include "geom/filereplace.h"
#include "geom/mesh.h"
#include "geom/imagefile.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[256];

static uint32_t rng = 12345;
static unsigned next_rand(void) { rng = rng * 1103515245u + 12345u; return rng >> 16; }

/* compresses, inflates with the tests' decoder, compares; returns block types seen */
static int roundtrip(const char *name, const unsigned char *in, size_t n, int types[3], size_t *zsize)
{
    unsigned char *z;
    size_t zn;
    char label[128];
    int e = zlib_compress(in, n, &z, &zn);
    snprintf(label, sizeof label, "zlib %s compresses", name);
    CHECK_INT(label, 0, e);
    if (e) return 0;
    Inflate s;
    int ie = inf_zlib(&s, z, zn);
    snprintf(label, sizeof label, "zlib %s inflates with Adler-32 right", name);
    CHECK_INT(label, 0, ie);
    snprintf(label, sizeof label, "zlib %s round trip", name);
    CHECK(label, !ie && s.outn == n && (n == 0 || memcmp(s.out, in, n) == 0));
    if (types) memcpy(types, s.types, sizeof s.types);
    if (zsize) *zsize = zn;
    free(s.out);
    free(z);
    return 1;
}

static void test_checksums(void)
{
    CHECK_INT("crc32 of 123456789", 0xCBF43926u, crc32_update(0, "123456789", 9));
    CHECK_INT("crc32 in two pieces", 0xCBF43926u, crc32_update(crc32_update(0, "1234", 4), "56789", 5));
    CHECK_INT("adler32 of Wikipedia", 0x11E60398u, adler32_update(1, "Wikipedia", 9));
    unsigned char *big = malloc(100000);
    for (int i = 0; i < 100000; i++) big[i] = 255;
    CHECK_INT("adler32 of 100000 x 0xFF", inf_adler(big, 100000), adler32_update(1, big, 100000));
    free(big);
}

static void test_deflate(void)
{
    int types[3];
    size_t zn;
    roundtrip("empty", (const unsigned char *)"", 0, types, NULL);
    const char *txt = "the quick brown fox jumps over the lazy dog; the quick brown fox again";
    roundtrip("text", (const unsigned char *)txt, strlen(txt), types, NULL);
    CHECK("zlib short text uses a fixed block", types[1] == 1 && types[0] == 0 && types[2] == 0);

    size_t n = 1 << 20;
    unsigned char *buf = malloc(n);
    for (size_t i = 0; i < n; i++) buf[i] = (unsigned char)("abcabdabeabf"[i % 12] + (i / 5000) % 3);
    roundtrip("1 MiB repetitive", buf, n, types, &zn);
    CHECK("zlib repetitive uses dynamic blocks", types[2] > 0);
    CHECK("zlib repetitive compresses over 50x", zn * 50 < n);

    for (size_t i = 0; i < 300000; i++) buf[i] = (unsigned char)next_rand();
    roundtrip("random 300 kB", buf, 300000, types, &zn);
    CHECK("zlib random uses stored blocks", types[0] > 0);
    CHECK("zlib random grows by under 0.1%", zn < 300000 + 300);

    /* skewed literals without repeats: Huffman helps, LZ77 hardly */
    for (size_t i = 0; i < 200000; i++) {
        unsigned r = next_rand() % 100;
        buf[i] = (unsigned char)(r < 60 ? 'e' + next_rand() % 3 : r < 90 ? 'a' + next_rand() % 20 : next_rand());
    }
    roundtrip("skewed 200 kB", buf, 200000, types, &zn);
    CHECK("zlib skewed uses dynamic blocks", types[2] > 0);
    CHECK("zlib skewed compresses below 75%", zn < 150000);

    /* matches at the largest distance and of the longest length across pass boundaries */
    for (size_t i = 0; i < 32768; i++) buf[i] = (unsigned char)next_rand();
    for (size_t i = 32768; i < 600000; i++) buf[i] = buf[i - 32768];
    roundtrip("period 32768", buf, 600000, types, &zn);
    CHECK("zlib period 32768 finds the far matches", zn < 60000);
    /* input ending exactly where a pass ends: the final block is an empty one */
    for (size_t i = 0; i < 600000; i++) buf[i] = (unsigned char)(i % 251 ^ (i >> 9));
    roundtrip("exactly one pass (163840 bytes)", buf, 163840, types, NULL);
    roundtrip("exactly two passes (294912 bytes)", buf, 163840 + 131072, types, NULL);
    roundtrip("one byte past a pass", buf, 163841, types, NULL);
    memset(buf, 7, 131072 * 2);
    roundtrip("two passes of one byte", buf, 131072 * 2, types, &zn);
    CHECK("zlib constant input is tiny", zn < 1200);
    free(buf);
}

static void test_png_exact(void)
{
    /* One red pixel at level 4, where each row's filter is chosen. The heuristic keeps filter 0 (all five tie), the four bytes
     * 00 FF 00 00 have no repeats, so one fixed block carries them: BFINAL 1, BTYPE 01, the
     * 8-bit code of 0, the 9-bit code of 255, 0, 0 and the 7-bit end code. CRCs and
     * Adler-32 are the standard ones over the bytes shown. */
    static const unsigned char expect[69] = {
        0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a,
        0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00,
        0x00, 0x01, 0x08, 0x02, 0x00, 0x00, 0x00, 0x90, 0x77, 0x53, 0xde,
        0x00, 0x00, 0x00, 0x0c, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xcf, 0xc0,
        0x00, 0x00, 0x03, 0x01, 0x01, 0x00, 0xc9, 0xfe, 0x92, 0xef,
        0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
    char path[300];
    snprintf(path, sizeof path, "%s/red.png", dir);
    const unsigned char red[3] = {255, 0, 0};
    int level = png_set_level(4);
    CHECK_INT("png 1x1 writes", 0, image_write(path, 1, 1, red));
    png_set_level(level);
    size_t n = 0;
    unsigned char *f = slurp(path, &n);
    CHECK_INT("png 1x1 is 69 bytes", 69, n);
    CHECK("png 1x1 exact bytes", f && n == 69 && memcmp(f, expect, 69) == 0);
    free(f);
    unlink(path);
}

static void test_png_readback(void)
{
    /* a picture with gradients, flat runs and noise: every filter has something to do */
    int w = 257, h = 131;
    unsigned char *img = malloc((size_t)w * h * 3);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            unsigned char *p = img + 3 * ((size_t)y * w + x);
            if (y < 40) { p[0] = (unsigned char)x; p[1] = (unsigned char)y; p[2] = (unsigned char)(x + y); }
            else if (y < 80) { p[0] = 200; p[1] = 100; p[2] = (unsigned char)(x / 32 * 30); }
            else { p[0] = (unsigned char)next_rand(); p[1] = (unsigned char)(x * y); p[2] = (unsigned char)(next_rand() & 7); }
        }
    char path[300];
    snprintf(path, sizeof path, "%s/pic.png", dir);
    CHECK_INT("png 257x131 writes", 0, image_write(path, w, h, img));
    size_t n = 0;
    unsigned char *f = slurp(path, &n), *rgb = NULL;
    int rw = 0, rh = 0, bad = -1, types[3] = {0};
    int e = f ? png_read(f, n, &rw, &rh, &rgb, &bad, types) : -1;
    CHECK_INT("png read back", 0, e);
    CHECK_INT("png every chunk CRC right", 0, bad);
    CHECK_INT("png IHDR width", w, rw);
    CHECK_INT("png IHDR height", h, rh);
    CHECK("png pixels identical", rgb && memcmp(rgb, img, (size_t)w * h * 3) == 0);
    free(f); free(rgb);

    /* a tall image: several IDAT chunks and deflate passes */
    int tw = 300, th = 700;
    unsigned char *tall = malloc((size_t)tw * th * 3);
    for (size_t i = 0; i < (size_t)tw * th * 3; i++) tall[i] = (unsigned char)((i * 7 + i / 900) ^ (next_rand() & 1));
    CHECK_INT("png 300x700 writes", 0, image_write(path, tw, th, tall));
    f = slurp(path, &n);
    e = f ? png_read(f, n, &rw, &rh, &rgb, &bad, types) : -1;
    CHECK_INT("png 300x700 read back", 0, e);
    CHECK_INT("png 300x700 CRCs", 0, bad);
    CHECK("png 300x700 pixels identical", !e && rw == tw && rh == th && memcmp(rgb, tall, (size_t)tw * th * 3) == 0);
    free(f); free(rgb); free(tall);

    /* PPM by extension */
    char ppm[300];
    snprintf(ppm, sizeof ppm, "%s/pic.PPM", dir);
    CHECK_INT("ppm writes", 0, image_write(ppm, w, h, img));
    f = slurp(ppm, &n);
    const char *head = "P6\n257 131\n255\n";
    CHECK("ppm header", f && n > 15 && memcmp(f, head, 15) == 0);
    CHECK("ppm size and pixels", f && n == 15 + (size_t)w * h * 3 && memcmp(f + 15, img, (size_t)w * h * 3) == 0);
    free(f);
    unlink(ppm);
    unlink(path);
    free(img);
}

static void test_atomic(void)
{
    char path[300];
    snprintf(path, sizeof path, "%s/keep.png", dir);
    FILE *f = fopen(path, "wb");
    fputs("old contents", f);
    fclose(f);
    int before = count_files(dir);

    /* a stream given up halfway leaves the old file */
    ImageFile *im;
    unsigned char row[30] = {1, 2, 3};
    CHECK_INT("image_begin", 0, image_begin(&im, path, 10, 2));
    CHECK_INT("image_row", 0, image_row(im, row));
    CHECK_INT("image_end with a row missing fails", GEOM_EINVAL, image_end(im));
    size_t n;
    unsigned char *c = slurp(path, &n);
    CHECK("old file kept after a failed write", c && n == 12 && memcmp(c, "old contents", 12) == 0);
    free(c);
    CHECK_INT("no temporary left behind", before, count_files(dir));

    /* a target that cannot be replaced: a directory of that name */
    char sub[300];
    snprintf(sub, sizeof sub, "%s/adir.png", dir);
    mkdir(sub, 0755);
    before = count_files(dir);
    const unsigned char px[3] = {0, 0, 0};
    CHECK_INT("writing over a directory is a file error", GEOM_EIO, image_write(sub, 1, 1, px));
    CHECK("the message does not name its caller", strstr(geom_error_message(), "test") == NULL);
    struct stat st;
    CHECK("the directory is still there", stat(sub, &st) == 0 && S_ISDIR(st.st_mode));
    CHECK_INT("no temporary left after a failed rename", before, count_files(dir));
    rmdir(sub);

    char missing[300];
    snprintf(missing, sizeof missing, "%s/no/such/dir/x.png", dir);
    CHECK_INT("a missing folder is a file error", GEOM_EIO, image_write(missing, 1, 1, px));
    CHECK("the message names the path", strstr(geom_error_message(), "no/such/dir") != NULL);
    CHECK_INT("bad size refused", GEOM_EINVAL, image_write(path, 0, 5, px));
    c = slurp(path, &n);
    CHECK("old file kept after a refused size", c && n == 12);
    free(c);
    unlink(path);
}

int main(void)
{
    snprintf(dir, sizeof dir, "%s/dessin-png-%ld", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp", (long)getpid());
    mkdir(dir, 0755);
    test_checksums();
    test_deflate();
    test_png_exact();
    test_png_readback();
    test_atomic();
    rmdir(dir);
    return check_status();
}
