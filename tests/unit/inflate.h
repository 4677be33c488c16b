/* inflate.h — the tests' own zlib/PNG reader, written from RFC 1950/1951 and the PNG
 * specification and independent of src/geom/deflate.c: it decodes stored, fixed and dynamic
 * blocks, checks the Adler-32, and counts the block types it met. */
#ifndef DESSIN_TEST_INFLATE_H
#define DESSIN_TEST_INFLATE_H
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const unsigned char *in; size_t n, pos;
    uint32_t bitbuf; int bitcnt;
    unsigned char *out; size_t outn, cap;
    int err;             /* 0 ok, else why it stopped */
    int types[3];        /* blocks seen: stored, fixed, dynamic */
} Inflate;

typedef struct { short count[16]; short symbol[320]; } Huff;

static int inf_bits(Inflate *s, int need)
{
    uint32_t val = s->bitbuf;
    while (s->bitcnt < need) {
        if (s->pos >= s->n) { s->err = 2; return 0; }
        val |= (uint32_t)s->in[s->pos++] << s->bitcnt;
        s->bitcnt += 8;
    }
    s->bitbuf = need == 32 ? 0 : val >> need;
    s->bitcnt -= need;
    return (int)(val & ((1u << need) - 1));
}

static void inf_put(Inflate *s, unsigned char b)
{
    if (s->outn == s->cap) {
        s->cap = s->cap ? 2 * s->cap : 4096;
        s->out = realloc(s->out, s->cap);
    }
    s->out[s->outn++] = b;
}

/* canonical code from lengths; returns 0 complete, >0 incomplete, <0 over-subscribed */
static int inf_construct(Huff *h, const short *len, int n)
{
    short offs[16];
    memset(h->count, 0, sizeof h->count);
    for (int s = 0; s < n; s++) h->count[len[s]]++;
    if (h->count[0] == n) return 0;
    int left = 1;
    for (int l = 1; l < 16; l++) {
        left <<= 1;
        left -= h->count[l];
        if (left < 0) return left;
    }
    offs[1] = 0;
    for (int l = 1; l < 15; l++) offs[l + 1] = offs[l] + h->count[l];
    for (int s = 0; s < n; s++) if (len[s]) h->symbol[offs[len[s]]++] = (short)s;
    return left;
}

static int inf_decode(Inflate *s, const Huff *h)
{
    int code = 0, first = 0, index = 0;
    for (int l = 1; l < 16; l++) {
        code |= inf_bits(s, 1);
        if (s->err) return -1;
        int count = h->count[l];
        if (code - count < first) return h->symbol[index + (code - first)];
        index += count;
        first += count;
        first <<= 1;
        code <<= 1;
    }
    s->err = 3;
    return -1;
}

static const short inf_lbase[29] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31,
    35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
static const short inf_lext[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3,
    4, 4, 4, 4, 5, 5, 5, 5, 0};
static const short inf_dbase[30] = {1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193,
    257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
static const short inf_dext[30] = {0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8,
    9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

static void inf_codes(Inflate *s, const Huff *lc, const Huff *dc)
{
    for (;;) {
        int sym = inf_decode(s, lc);
        if (s->err) return;
        if (sym < 256) { inf_put(s, (unsigned char)sym); continue; }
        if (sym == 256) return;
        sym -= 257;
        if (sym >= 29) { s->err = 4; return; }
        int len = inf_lbase[sym] + inf_bits(s, inf_lext[sym]);
        int ds = inf_decode(s, dc);
        if (s->err) return;
        if (ds >= 30) { s->err = 5; return; }
        size_t dist = (size_t)(inf_dbase[ds] + inf_bits(s, inf_dext[ds]));
        if (dist > s->outn) { s->err = 6; return; }
        while (len--) inf_put(s, s->out[s->outn - dist]);
    }
}

/* raw deflate data from s->pos */
static void inf_deflate(Inflate *s)
{
    static const short order[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
    int last;
    do {
        last = inf_bits(s, 1);
        int type = inf_bits(s, 2);
        if (s->err) return;
        if (type == 0) {
            s->bitbuf = 0; s->bitcnt = 0;
            if (s->pos + 4 > s->n) { s->err = 7; return; }
            unsigned len = s->in[s->pos] | s->in[s->pos + 1] << 8;
            unsigned nlen = s->in[s->pos + 2] | s->in[s->pos + 3] << 8;
            s->pos += 4;
            if (len != (~nlen & 0xFFFF) || s->pos + len > s->n) { s->err = 8; return; }
            for (unsigned i = 0; i < len; i++) inf_put(s, s->in[s->pos + i]);
            s->pos += len;
            s->types[0]++;
        } else if (type == 1) {
            short len[288];
            Huff lc, dc;
            for (int i = 0; i < 288; i++) len[i] = i < 144 ? 8 : i < 256 ? 9 : i < 280 ? 7 : 8;
            inf_construct(&lc, len, 288);
            for (int i = 0; i < 30; i++) len[i] = 5;
            inf_construct(&dc, len, 30);
            inf_codes(s, &lc, &dc);
            s->types[1]++;
        } else if (type == 2) {
            int nlen = inf_bits(s, 5) + 257, ndist = inf_bits(s, 5) + 1, ncode = inf_bits(s, 4) + 4;
            short len[320];
            Huff lc, dc;
            if (nlen > 286 || ndist > 30) { s->err = 9; return; }
            memset(len, 0, sizeof len);
            for (int i = 0; i < ncode; i++) len[order[i]] = (short)inf_bits(s, 3);
            if (inf_construct(&lc, len, 19) != 0) { s->err = 10; return; }
            for (int i = 0; i < nlen + ndist;) {
                int sym = inf_decode(s, &lc);
                if (s->err) return;
                if (sym < 16) { len[i++] = (short)sym; continue; }
                int rep, v = 0;
                if (sym == 16) { if (i == 0) { s->err = 11; return; } v = len[i - 1]; rep = 3 + inf_bits(s, 2); }
                else if (sym == 17) rep = 3 + inf_bits(s, 3);
                else rep = 11 + inf_bits(s, 7);
                if (i + rep > nlen + ndist) { s->err = 12; return; }
                while (rep--) len[i++] = (short)v;
            }
            if (len[256] == 0) { s->err = 13; return; }
            /* this writer promises complete codes */
            if (inf_construct(&lc, len, nlen) != 0) { s->err = 14; return; }
            if (inf_construct(&dc, len + nlen, ndist) != 0) { s->err = 15; return; }
            inf_codes(s, &lc, &dc);
            s->types[2]++;
        } else { s->err = 16; return; }
        if (s->err) return;
    } while (!last);
}

static uint32_t inf_adler(const unsigned char *p, size_t n)
{
    uint32_t a = 1, b = 0;
    for (size_t i = 0; i < n; i++) { a = (a + p[i]) % 65521; b = (b + a) % 65521; }
    return b << 16 | a;
}

/* A zlib stream: header check, inflate, Adler-32 check, nothing after. */
static int inf_zlib(Inflate *s, const unsigned char *in, size_t n)
{
    memset(s, 0, sizeof *s);
    s->in = in; s->n = n;
    if (n < 6 || (in[0] & 15) != 8 || ((in[0] << 8) | in[1]) % 31 != 0 || (in[1] & 32)) return s->err = 1;
    s->pos = 2;
    inf_deflate(s);
    if (s->err) return s->err;
    if (s->pos + 4 != n) return s->err = 17;
    uint32_t want = (uint32_t)in[s->pos] << 24 | (uint32_t)in[s->pos + 1] << 16 | (uint32_t)in[s->pos + 2] << 8 | in[s->pos + 3];
    if (want != inf_adler(s->out, s->outn)) return s->err = 18;
    return 0;
}

static uint32_t inf_crc(const unsigned char *p, size_t n)
{
    uint32_t c = 0xFFFFFFFFu;
    for (size_t i = 0; i < n; i++) {
        c ^= p[i];
        for (int k = 0; k < 8; k++) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1)));
    }
    return ~c;
}

static uint32_t be32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* Reads a PNG in memory: signature, chunk CRCs, IHDR (8-bit RGB only), IDAT inflated and
 * unfiltered into *RGB. Returns 0 or a reason number; *BAD_CRC counts chunks that failed. */
static int png_read(const unsigned char *f, size_t n, int *w, int *h, unsigned char **rgb,
                    int *bad_crc, int types[3])
{
    static const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    *rgb = NULL; *bad_crc = 0;
    if (n < 8 || memcmp(f, sig, 8)) return 100;
    size_t pos = 8, zn = 0;
    unsigned char *z = NULL;
    int seen_ihdr = 0, seen_iend = 0;
    while (pos + 12 <= n && !seen_iend) {
        uint32_t len = be32(f + pos);
        if (pos + 12 + len > n) { free(z); return 101; }
        const unsigned char *type = f + pos + 4, *data = f + pos + 8;
        if (inf_crc(type, len + 4) != be32(data + len)) (*bad_crc)++;
        if (!memcmp(type, "IHDR", 4)) {
            if (len != 13 || data[8] != 8 || data[9] != 2 || data[10] || data[11] || data[12]) { free(z); return 102; }
            *w = (int)be32(data); *h = (int)be32(data + 4);
            seen_ihdr = 1;
        } else if (!memcmp(type, "IDAT", 4)) {
            z = realloc(z, zn + len + 1);
            memcpy(z + zn, data, len);
            zn += len;
        } else if (!memcmp(type, "IEND", 4)) seen_iend = 1;
        pos += 12 + len;
    }
    if (!seen_ihdr || !seen_iend || pos != n) { free(z); return 103; }
    Inflate s;
    int e = inf_zlib(&s, z, zn);
    free(z);
    if (types) memcpy(types, s.types, sizeof s.types);
    if (e) { free(s.out); return 200 + e; }
    size_t stride = (size_t)*w * 3;
    if (s.outn != (stride + 1) * (size_t)*h) { free(s.out); return 104; }
    unsigned char *img = calloc(stride * (size_t)*h + 1, 1);
    for (int y = 0; y < *h; y++) {
        const unsigned char *src = s.out + (stride + 1) * (size_t)y;
        unsigned char *dst = img + stride * (size_t)y, *up = y ? dst - stride : NULL;
        for (size_t i = 0; i < stride; i++) {
            int a = i >= 3 ? dst[i - 3] : 0, b = up ? up[i] : 0, c = (up && i >= 3) ? up[i - 3] : 0, p;
            switch (src[0]) {
            case 0: p = 0; break;
            case 1: p = a; break;
            case 2: p = b; break;
            case 3: p = (a + b) / 2; break;
            case 4: {
                int pp = a + b - c, pa = abs(pp - a), pb = abs(pp - b), pc = abs(pp - c);
                p = (pa <= pb && pa <= pc) ? a : (pb <= pc) ? b : c;
                break;
            }
            default: free(s.out); free(img); return 105;
            }
            dst[i] = (unsigned char)(src[1 + i] + p);
        }
    }
    free(s.out);
    *rgb = img;
    return 0;
}

#endif
