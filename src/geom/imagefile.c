/* imagefile.c — the image file writers: PNG and APNG (signature, chunks with their CRC-32, the
 * row filters, one zlib stream per frame from deflate.c) and binary PPM (a header, then the
 * rows as they are), behind one streaming interface that picks the format by the file's name.
 * Every file is written through filereplace.h, so a failure leaves the target as it was. */
#include "geom/imagefile.h"
#include "geom/filereplace.h"
#include "geom/mesh.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

/* The one filter of every row per level (-1: each row's own, the one of least residues,
 * which costs a pass of its own): none when stored, Sub (the left neighbour) at the fast
 * levels, each row's choice at the top one (the encoder's only level before levels were
 * added). */
static const signed char level_filter[PNG_MAX_LEVEL + 1] = { 0, 1, 1, 1, -1 };

int png_set_level(int level)
{
    return deflate_set_level(level);
}

/* ----- image files ---------------------------------------------------------------------- */

struct ImageFile {
    AtomicFile af;
    int ppm, width, height, rows;
    Deflate *z;
    unsigned char *prior, *cand;   /* previous row; 5 candidate filtered rows */
    int error;
    /* an animation (APNG): frames of HEIGHT rows each, one zlib stream per frame, the first
     * in IDAT chunks and the others in fdAT chunks; seq numbers fcTL and fdAT chunks */
    int frames, frame, delay_num, delay_den;
    uint32_t seq;
    int filter;                    /* the filter of every row, or -1 for the least residues */
};

static void put32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v >> 24); p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8); p[3] = (unsigned char)v;
}

/* A chunk: its length, its type, then PRE (npre <= 4 bytes, fdAT's sequence number) and
 * DATA as its contents, then the CRC-32 of type and contents. */
static int write_chunk_after(ImageFile *im, const char *type, const unsigned char *pre, size_t npre,
                             const unsigned char *data, size_t n)
{
    unsigned char h[12];
    put32(h, (uint32_t)(npre + n));
    memcpy(h + 4, type, 4);
    if (npre) memcpy(h + 8, pre, npre);
    uint32_t crc = crc32_update(0, h + 4, 4 + npre);
    crc = crc32_update(crc, data, n);
    unsigned char t[4];
    put32(t, crc);
    int e = atomic_write(&im->af, h, 8 + npre);
    if (!e) e = atomic_write(&im->af, data, n);
    if (!e) e = atomic_write(&im->af, t, 4);
    return e;
}

static int write_chunk(ImageFile *im, const char *type, const unsigned char *data, size_t n)
{
    return write_chunk_after(im, type, NULL, 0, data, n);
}

static int idat_emit(void *ctx, const unsigned char *p, size_t n)
{
    ImageFile *im = ctx;
    if (im->frame == 0) return write_chunk(im, "IDAT", p, n);
    /* fdAT: the sequence number, then the data; written in one chunk */
    unsigned char seq[4];
    put32(seq, im->seq++);
    return write_chunk_after(im, "fdAT", seq, 4, p, n);
}

/* the frame control chunk before each frame: the whole picture, shown DELAY, then left
 * as it is (dispose none) and the next frame drawn over it in full (blend source) */
static int write_fctl(ImageFile *im)
{
    unsigned char c[26];
    put32(c, im->seq++);
    put32(c + 4, (uint32_t)im->width);
    put32(c + 8, (uint32_t)im->height);
    put32(c + 12, 0);
    put32(c + 16, 0);
    c[20] = (unsigned char)(im->delay_num >> 8); c[21] = (unsigned char)im->delay_num;
    c[22] = (unsigned char)(im->delay_den >> 8); c[23] = (unsigned char)im->delay_den;
    c[24] = 0;      /* APNG_DISPOSE_OP_NONE */
    c[25] = 0;      /* APNG_BLEND_OP_SOURCE */
    return write_chunk(im, "fcTL", c, 26);
}

int image_is_ppm(const char *path)
{
    size_t n = strlen(path);
    if (n < 4) return 0;
    const char *e = path + n - 4;
    return e[0] == '.' && tolower((unsigned char)e[1]) == 'p' &&
           tolower((unsigned char)e[2]) == 'p' && tolower((unsigned char)e[3]) == 'm';
}

void image_abort(ImageFile *im)
{
    if (!im) return;
    atomic_abort(&im->af);
    deflate_free(im->z);
    free(im->prior);
    free(im->cand);
    free(im);
}

static int begin(ImageFile **out, const char *path, int width, int height, int frames,
                 int delay_num, int delay_den)
{
    *out = NULL;
    if (width < 1 || height < 1 || width > 65535 || height > 65535)
        return geom_fail(GEOM_EINVAL, "image size %dx%d out of range", width, height);
    ImageFile *im = calloc(1, sizeof *im);
    if (!im) return geom_fail(GEOM_ENOMEM, "out of memory");
    im->ppm = frames ? 0 : image_is_ppm(path);
    im->frames = frames;
    im->filter = level_filter[deflate_set_level(-1)];
    im->delay_num = delay_num;
    im->delay_den = delay_den;
    im->width = width;
    im->height = height;
    if (!im->ppm) {
        size_t rb = (size_t)width * 3 + 1;
        im->prior = calloc(rb, 1);
        im->cand = calloc(rb * 5, 1);
        im->z = deflate_new(idat_emit, im);
        if (!im->prior || !im->cand || !im->z) {
            deflate_free(im->z); free(im->prior); free(im->cand); free(im);
            return geom_fail(GEOM_ENOMEM, "out of memory");
        }
    }
    int e = atomic_open(&im->af, path);
    if (e) {
        deflate_free(im->z); free(im->prior); free(im->cand); free(im);
        return e;
    }
    if (im->ppm) {
        char h[64];
        int n = snprintf(h, sizeof h, "P6\n%d %d\n255\n", width, height);
        e = atomic_write(&im->af, h, (size_t)n);
    } else {
        static const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
        unsigned char ihdr[13];
        put32(ihdr, (uint32_t)width);
        put32(ihdr + 4, (uint32_t)height);
        ihdr[8] = 8;      /* bits per sample */
        ihdr[9] = 2;      /* RGB */
        ihdr[10] = ihdr[11] = ihdr[12] = 0;   /* deflate, adaptive filters, no interlace */
        e = atomic_write(&im->af, sig, 8);
        if (!e) e = write_chunk(im, "IHDR", ihdr, 13);
        if (!e && frames) {
            unsigned char actl[8];
            put32(actl, (uint32_t)frames);
            put32(actl + 4, 0);     /* played over and over */
            e = write_chunk(im, "acTL", actl, 8);
        }
    }
    if (e) { image_abort(im); return e; }
    *out = im;
    return 0;
}

int image_begin(ImageFile **out, const char *path, int width, int height)
{
    return begin(out, path, width, height, 0, 0, 0);
}

int image_begin_apng(ImageFile **out, const char *path, int width, int height, int frames,
                     int delay_num, int delay_den)
{
    if (frames < 1)
        return geom_fail(GEOM_EINVAL, "an animation needs a frame at least");
    if (delay_num < 0 || delay_num > 65535 || delay_den < 0 || delay_den > 65535)
        return geom_fail(GEOM_EINVAL, "frame delay %d/%d out of range", delay_num, delay_den);
    return begin(out, path, width, height, frames, delay_num, delay_den);
}

static inline int paeth(int a, int b, int c)
{
    int pa = abs(b - c), pb = abs(a - c), pc = abs(a + b - 2 * c);   /* |p - a|, |p - b|, |p - c| */
    int ab = pb < pa ? b : a, m = pb < pa ? pb : pa;
    return pc < m ? c : ab;
}

static inline unsigned absres(unsigned char o) { return o < 128 ? o : 256u - o; }

/* Filters the row five ways and keeps the one with the least sum of |byte as signed|, the
 * usual heuristic: small residues compress best. One pass sums the five, a second writes the
 * one kept (the first of the least, in filter order). */
static const unsigned char *filter_row(ImageFile *im, const unsigned char *row)
{
    size_t n = (size_t)im->width * 3;
    const unsigned char *up = im->prior + 1;
    unsigned long sum[5] = {0, 0, 0, 0, 0};
    size_t i = 0;
    int best = im->filter;
    if (best >= 0) goto write;
    for (; i < 3 && i < n; i++) {           /* no left neighbour: a = c = 0 */
        unsigned char x = row[i], b = up[i];
        sum[0] += absres(x);
        sum[1] += absres(x);
        sum[2] += absres((unsigned char)(x - b));
        sum[3] += absres((unsigned char)(x - (b >> 1)));
        sum[4] += absres((unsigned char)(x - b));
    }
    for (; i < n; i++) {
        unsigned char x = row[i];
        int a = row[i - 3], b = up[i], c = up[i - 3];
        sum[0] += absres(x);
        sum[1] += absres((unsigned char)(x - a));
        sum[2] += absres((unsigned char)(x - b));
        sum[3] += absres((unsigned char)(x - ((a + b) >> 1)));
        sum[4] += absres((unsigned char)(x - paeth(a, b, c)));
    }
    best = 0;
    for (int t = 1; t < 5; t++) if (sum[t] < sum[best]) best = t;
write:;
    unsigned char *o = im->cand;
    o[0] = (unsigned char)best;
    o++;
    i = 0;
    switch (best) {
    case 0: memcpy(o, row, n); break;
    case 1:
        for (; i < 3 && i < n; i++) o[i] = row[i];
        for (; i < n; i++) o[i] = (unsigned char)(row[i] - row[i - 3]);
        break;
    case 2:
        for (; i < n; i++) o[i] = (unsigned char)(row[i] - up[i]);
        break;
    case 3:
        for (; i < 3 && i < n; i++) o[i] = (unsigned char)(row[i] - (up[i] >> 1));
        for (; i < n; i++) o[i] = (unsigned char)(row[i] - ((row[i - 3] + up[i]) >> 1));
        break;
    default:
        for (; i < 3 && i < n; i++) o[i] = (unsigned char)(row[i] - up[i]);   /* paeth(0, b, 0) = b */
        for (; i < n; i++) o[i] = (unsigned char)(row[i] - paeth(row[i - 3], up[i], up[i - 3]));
        break;
    }
    return im->cand;
}

int image_row(ImageFile *im, const unsigned char *rgb)
{
    if (im->error) return im->error;
    int frames = im->frames ? im->frames : 1;
    if (im->rows >= im->height * frames)
        return im->error = geom_fail(GEOM_EINVAL, "more rows than the height");
    size_t n = (size_t)im->width * 3;
    int e = 0;
    if (im->ppm) {
        e = atomic_write(&im->af, rgb, n);
    } else {
        int in_frame = im->rows % im->height;
        if (im->frames && in_frame == 0) {      /* a frame begins: its control, a new stream */
            im->frame = im->rows / im->height;
            e = write_fctl(im);
            if (!e && im->frame > 0) {
                memset(im->prior, 0, n + 1);
                im->z = deflate_new(idat_emit, im);
                if (!im->z) e = geom_fail(GEOM_ENOMEM, "out of memory");
            }
        }
        if (!e) {
            const unsigned char *f = filter_row(im, rgb);
            e = deflate_feed(im->z, f, n + 1);
            if (e == GEOM_ENOMEM) geom_fail(e, "out of memory");
            memcpy(im->prior + 1, rgb, n);
        }
        if (!e && im->frames && in_frame == im->height - 1 && im->frame < im->frames - 1) {
            e = deflate_finish(im->z);          /* the last frame's ends in image_end */
            if (e == GEOM_ENOMEM) geom_fail(e, "out of memory");
            deflate_free(im->z);
            im->z = NULL;
        }
    }
    im->rows++;
    return im->error = e;
}

int image_end(ImageFile *im)
{
    int e = im->error;
    int total = im->height * (im->frames ? im->frames : 1);
    if (!e && im->rows != total)
        e = geom_fail(GEOM_EINVAL, "%d rows written of %d", im->rows, total);
    if (!e && !im->ppm) {
        e = deflate_finish(im->z);
        if (e == GEOM_ENOMEM) geom_fail(e, "out of memory");
        if (!e) e = write_chunk(im, "IEND", NULL, 0);
    }
    if (e) { image_abort(im); return e; }
    e = atomic_commit(&im->af);
    deflate_free(im->z);
    free(im->prior);
    free(im->cand);
    free(im);
    return e;
}

int image_write(const char *path, int width, int height, const unsigned char *rgb)
{
    ImageFile *im;
    int e = image_begin(&im, path, width, height);
    if (e) return e;
    for (int y = 0; y < height && !e; y++)
        e = image_row(im, rgb + (size_t)y * (size_t)width * 3);
    if (e) { image_abort(im); return e; }
    return image_end(im);
}
