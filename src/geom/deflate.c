/* deflate.c — the zlib stream under PNG (RFC 1950/1951), and the checksums PNG and zlib use
 * (CRC-32, Adler-32): LZ77 over a 32 KiB window with hash chains and one-step lazy matching,
 * then per block whichever of stored, fixed-Huffman or dynamic-Huffman coding is smallest.
 * No clocks, no unset bytes: the same input always gives the same stream. */
#include "geom/deflate.h"
#include "geom/mesh.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

/* ----- checksums ------------------------------------------------------------------------ */

static uint32_t crc_table[4][256];
static pthread_once_t crc_once = PTHREAD_ONCE_INIT;

/* table k gives the CRC of a byte followed by k zero bytes, so four bytes go in one step */
static void make_crc_tables(void)
{
    for (uint32_t i = 0; i < 256; i++) {
        uint32_t c = i;
        for (int k = 0; k < 8; k++) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        crc_table[0][i] = c;
    }
    for (uint32_t i = 0; i < 256; i++)
        for (int k = 1; k < 4; k++)
            crc_table[k][i] = crc_table[0][crc_table[k - 1][i] & 0xFF] ^ (crc_table[k - 1][i] >> 8);
}

uint32_t crc32_update(uint32_t crc, const void *p, size_t n)
{
    pthread_once(&crc_once, make_crc_tables);
    const unsigned char *b = p;
    crc = ~crc;
    for (; n >= 4; n -= 4, b += 4) {
        crc ^= (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
        crc = crc_table[3][crc & 0xFF] ^ crc_table[2][(crc >> 8) & 0xFF] ^
              crc_table[1][(crc >> 16) & 0xFF] ^ crc_table[0][crc >> 24];
    }
    while (n--) crc = crc_table[0][(crc ^ *b++) & 0xFF] ^ (crc >> 8);
    return ~crc;
}

uint32_t adler32_update(uint32_t adler, const void *p, size_t n)
{
    const unsigned char *b = p;
    uint32_t s1 = adler & 0xFFFF, s2 = adler >> 16;
    while (n) {
        size_t k = n < 5552 ? n : 5552;   /* the longest run that cannot overflow 32 bits */
        n -= k;
        while (k--) { s1 += *b++; s2 += s1; }
        s1 %= 65521; s2 %= 65521;
    }
    return s2 << 16 | s1;
}

/* ----- deflate -------------------------------------------------------------------------- */

enum {
    WSIZE = 32768,              /* deflate's window */
    CHUNK = 131072,             /* new bytes matched per pass */
    BUFCAP = WSIZE + CHUNK,
    HASH_BITS = 15,
    BLOCK_SYMS = 16384,
    MIN_MATCH = 3, MAX_MATCH = 258
};

static const unsigned short len_base[29] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27,
    31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
static const unsigned char len_extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3,
    3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
static const unsigned short dist_base[30] = {1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97,
    129, 193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
static const unsigned char dist_extra[30] = {0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7,
    7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
static const unsigned char cl_order[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13,
    2, 14, 1, 15};

/* How hard the matcher looks, per level: how many earlier places it tries (a quarter as
 * many with a match of GOOD bytes in hand), the match length it takes without looking
 * further, the lengths worth trying again one byte on (0: no lazy look), and up to what
 * length every position inside a match joins the hash chains (longer matches join only at
 * their start), and the length of a run of one byte taken at once, without a search (0: runs are searched like anything else; a picture's background
 * is such runs). Level 0 writes stored blocks. */
typedef struct Effort { int chain, good, nice, lazy, insert, runs; } Effort;
static const Effort efforts[DEFLATE_MAX_LEVEL + 1] = {
    {0, 0, 0, 0, 0, 0},                    /* stored */
    {2, 8, 32, 0, 8, 16},
    {8, 16, 96, 16, MAX_MATCH, 0},
    {16, 16, 96, 16, MAX_MATCH, 0},
    {16, 16, 96, 16, MAX_MATCH, 0},        /* the encoder's only level before levels were added */
};
static int deflate_level = DEFLATE_DEFAULT_LEVEL;

int deflate_set_level(int level)
{
    int old = deflate_level;
    if (level >= 0) deflate_level = level > DEFLATE_MAX_LEVEL ? DEFLATE_MAX_LEVEL : level;
    return old;
}

/* distance -> code: by table, from d - 1 below 256 and from (d - 1) >> 7 above */
static unsigned char dcode_lo[256], dcode_hi[256];

static int dist_code_slow(int d)
{
    int v = d - 1;
    if (v < 4) return v;
    int nb = 31;
    while (!(v >> nb)) nb--;
    return 2 * nb + ((v >> (nb - 1)) & 1);
}

static inline int dist_code(int d)
{
    int v = d - 1;
    return v < 256 ? dcode_lo[v] : dcode_hi[v >> 7];
}

static unsigned char len_code[MAX_MATCH + 1];   /* match length -> code - 257 */
static int tables_ready;

static void init_tables(void)
{
    if (tables_ready) return;
    for (int c = 0; c < 29; c++) {
        int top = c == 28 ? 258 : len_base[c] + (1 << len_extra[c]) - 1;
        for (int l = len_base[c]; l <= top; l++) len_code[l] = (unsigned char)c;
    }
    len_code[258] = 28;    /* 258 has its own code, not 227 + 31 */
    for (int v = 0; v < 256; v++) {
        dcode_lo[v] = (unsigned char)dist_code_slow(v + 1);
        dcode_hi[v] = (unsigned char)dist_code_slow((v << 7) + 1);   /* codes >= 16 span 128s */
    }
    tables_ready = 1;
}

struct Deflate {
    DeflateEmit emit;
    void *ctx;
    int error;
    uint32_t adler;
    int started, finished;
    Effort effort;
    /* window and matcher */
    unsigned char *buf;        /* BUFCAP bytes: history then new data */
    int len, start;            /* bytes held; where the unmatched bytes begin */
    int *head, *prev;
    /* symbols of the block being gathered: literal (dist 0) or match (length, dist) */
    unsigned short *sym_len, *sym_dist;
    int nsym;
    /* bits out */
    uint64_t bits;
    int nbits;
    unsigned char *out;
    size_t nout, capout;
};

static void out_byte(Deflate *d, unsigned char b)
{
    if (d->nout == d->capout) {
        size_t cap = d->capout ? 2 * d->capout : 65536 + 1024;
        unsigned char *p = realloc(d->out, cap);
        if (!p) { if (!d->error) d->error = GEOM_ENOMEM; d->nout = 0; return; }
        d->out = p; d->capout = cap;
    }
    d->out[d->nout++] = b;
}

static void put_bits(Deflate *d, uint32_t v, int n)
{
    d->bits |= (uint64_t)v << d->nbits;
    d->nbits += n;
    while (d->nbits >= 8) {
        out_byte(d, (unsigned char)d->bits);
        d->bits >>= 8;
        d->nbits -= 8;
    }
}

/* Room for BYTES more output bytes, so that put_bits_fast needs no checks; 0 or an error. */
static int reserve(Deflate *d, size_t bytes)
{
    if (d->error) return d->error;
    if (d->nout + bytes <= d->capout) return 0;
    size_t cap = d->capout ? d->capout : 65536 + 1024;
    while (cap < d->nout + bytes) cap *= 2;
    unsigned char *p = realloc(d->out, cap);
    if (!p) { d->error = GEOM_ENOMEM; d->nout = 0; return d->error; }
    d->out = p; d->capout = cap;
    return 0;
}

/* put_bits within reserved room: up to 32 bits at a time, whole bytes out once 32 are held */
static inline void put_bits_fast(Deflate *d, uint32_t v, int n)
{
    d->bits |= (uint64_t)v << d->nbits;
    d->nbits += n;
    if (d->nbits >= 32) {
        unsigned char *o = d->out + d->nout;
        o[0] = (unsigned char)d->bits; o[1] = (unsigned char)(d->bits >> 8);
        o[2] = (unsigned char)(d->bits >> 16); o[3] = (unsigned char)(d->bits >> 24);
        d->nout += 4;
        d->bits >>= 32;
        d->nbits -= 32;
    }
}

static void align_byte(Deflate *d)
{
    if (d->nbits > 0) put_bits(d, 0, 8 - d->nbits);
}

static void flush_out(Deflate *d, int all)
{
    if (d->error) { d->nout = 0; return; }
    if (d->nout && (all || d->nout >= 65536)) {
        int e = d->emit(d->ctx, d->out, d->nout);
        if (e) d->error = e;
        d->nout = 0;
    }
}

/* Code lengths of a Huffman code for FREQ, none over LIMIT bits: build it, and while it is
 * too deep halve the counts (keeping every used symbol used) and build again. Ties break by
 * symbol number, so the code depends on the counts alone. */
typedef struct { uint32_t f; int s; } Leaf;

static int leaf_cmp(const void *a, const void *b)
{
    const Leaf *x = a, *y = b;
    if (x->f != y->f) return x->f < y->f ? -1 : 1;
    return x->s - y->s;
}

static void huff_lengths(const uint32_t *freq, int n, int limit, unsigned char *len)
{
    Leaf leaf[288];
    uint32_t w[2 * 288];
    int parent[2 * 288];
    uint32_t f[288];
    int nl = 0;
    memset(len, 0, (size_t)n);
    for (int i = 0; i < n; i++) { f[i] = freq[i]; if (f[i]) nl++; }
    if (nl == 0) return;
    if (nl == 1) {
        for (int i = 0; i < n; i++) if (f[i]) len[i] = 1;
        return;
    }
    for (;;) {
        nl = 0;
        for (int i = 0; i < n; i++) if (f[i]) { leaf[nl].f = f[i]; leaf[nl].s = i; nl++; }
        qsort(leaf, (size_t)nl, sizeof leaf[0], leaf_cmp);
        /* two queues: sorted leaves 0..nl-1, internal nodes nl.. in the order made */
        for (int i = 0; i < nl; i++) w[i] = leaf[i].f;
        int li = 0, ii = nl, ni = nl;
        for (int k = 0; k < nl - 1; k++) {
            int pick[2];
            for (int t = 0; t < 2; t++) {
                if (li < nl && (ii >= ni || w[li] <= w[ii])) pick[t] = li++;
                else pick[t] = ii++;
            }
            w[ni] = w[pick[0]] + w[pick[1]];
            parent[pick[0]] = parent[pick[1]] = ni;
            ni++;
        }
        int root = ni - 1, maxd = 0;
        int depth[2 * 288];
        depth[root] = 0;
        for (int i = root - 1; i >= 0; i--) {      /* parents come after their children */
            depth[i] = depth[parent[i]] + 1;
            if (i < nl && depth[i] > maxd) maxd = depth[i];
        }
        if (maxd <= limit) {
            for (int i = 0; i < nl; i++) len[leaf[i].s] = (unsigned char)depth[i];
            return;
        }
        for (int i = 0; i < n; i++) if (f[i]) f[i] = (f[i] >> 1) | 1;
    }
}

/* A complete code needs two symbols at least; decoders may refuse a lone one-bit code. */
static void make_complete(unsigned char *len, int n)
{
    int used = 0;
    for (int i = 0; i < n; i++) used += len[i] != 0;
    if (used == 0) { len[0] = len[1] = 1; }
    else if (used == 1) { if (len[0]) len[1] = 1; else len[0] = 1; }
}

static void canonical_codes(const unsigned char *len, int n, uint16_t *code)
{
    int count[16] = {0}, next[16];
    for (int i = 0; i < n; i++) count[len[i]]++;
    count[0] = 0;
    int c = 0;
    for (int b = 1; b < 16; b++) { c = (c + count[b - 1]) << 1; next[b] = c; }
    for (int i = 0; i < n; i++) {
        if (!len[i]) { code[i] = 0; continue; }
        int v = next[len[i]]++, r = 0;
        for (int k = 0; k < len[i]; k++) { r = (r << 1) | (v & 1); v >>= 1; }
        code[i] = (uint16_t)r;     /* deflate sends Huffman codes first bit first */
    }
}

static void fixed_lengths(unsigned char *ll, unsigned char *dl)
{
    for (int i = 0; i < 288; i++) ll[i] = i < 144 ? 8 : i < 256 ? 9 : i < 280 ? 7 : 8;
    for (int i = 0; i < 30; i++) dl[i] = 5;
}

static void put_symbols(Deflate *d, int s0, int s1, const unsigned char *ll_len,
                        const unsigned char *d_len)
{
    uint16_t llc[288], dc[30];
    canonical_codes(ll_len, 288, llc);
    canonical_codes(d_len, 30, dc);
    /* at most 48 bits a symbol; the bits go out in the same order as put_bits would */
    if (reserve(d, (size_t)(s1 - s0) * 6 + 16)) return;
    for (int i = s0; i < s1; i++) {
        int dist = d->sym_dist[i], l = d->sym_len[i];
        if (!dist) { put_bits_fast(d, llc[l], ll_len[l]); continue; }
        int lc = len_code[l];
        put_bits_fast(d, llc[257 + lc], ll_len[257 + lc]);
        if (len_extra[lc]) put_bits_fast(d, (uint32_t)(l - len_base[lc]), len_extra[lc]);
        int dcode = dist_code(dist);
        put_bits_fast(d, dc[dcode], d_len[dcode]);
        if (dist_extra[dcode]) put_bits_fast(d, (uint32_t)(dist - dist_base[dcode]), dist_extra[dcode]);
    }
    put_bits_fast(d, llc[256], ll_len[256]);
    while (d->nbits >= 8) {        /* whole bytes out: the others write less than a byte held */
        d->out[d->nout++] = (unsigned char)d->bits;
        d->bits >>= 8;
        d->nbits -= 8;
    }
}

/* Raw bytes buf[r0..r1) as stored blocks of at most 65,535 bytes. */
static void write_stored(Deflate *d, int r0, int r1, int final)
{
    int nraw = r1 - r0, pieces = nraw ? (nraw + 65534) / 65535 : 1, at = r0;
    for (int p = 0; p < pieces; p++) {
        int n = r1 - at > 65535 ? 65535 : r1 - at;
        put_bits(d, (uint32_t)(final && p == pieces - 1), 1);
        put_bits(d, 0, 2);
        align_byte(d);
        put_bits(d, (uint32_t)n, 16);
        put_bits(d, (uint32_t)(~n & 0xFFFF), 16);
        if (d->nout + (size_t)n > d->capout) {
            size_t cap = d->capout ? d->capout : 65536 + 1024;
            while (cap < d->nout + (size_t)n) cap *= 2;
            unsigned char *q = realloc(d->out, cap);
            if (!q) { if (!d->error) d->error = GEOM_ENOMEM; d->nout = 0; return; }
            d->out = q; d->capout = cap;
        }
        memcpy(d->out + d->nout, d->buf + at, (size_t)n);
        d->nout += (size_t)n;
        at += n;
    }
    flush_out(d, 0);
}

/* One block: symbols s0..s1 standing for raw bytes buf[r0..r1). */
static void write_block(Deflate *d, int s0, int s1, int r0, int r1, int final)
{
    uint32_t llf[288] = {0}, df[30] = {0};
    uint64_t extra = 0;
    for (int i = s0; i < s1; i++) {
        if (!d->sym_dist[i]) { llf[d->sym_len[i]]++; continue; }
        int lc = len_code[d->sym_len[i]], dcode = dist_code(d->sym_dist[i]);
        llf[257 + lc]++;
        df[dcode]++;
        extra += len_extra[lc] + dist_extra[dcode];
    }
    llf[256] = 1;

    unsigned char ll_len[288], d_len[30];
    huff_lengths(llf, 286, 15, ll_len);
    ll_len[286] = ll_len[287] = 0;
    make_complete(ll_len, 286);
    huff_lengths(df, 30, 15, d_len);
    make_complete(d_len, 30);
    int hlit = 286, hdist = 30;
    while (hlit > 257 && !ll_len[hlit - 1]) hlit--;
    while (hdist > 1 && !d_len[hdist - 1]) hdist--;

    /* the code lengths, run-length coded with 16 (repeat), 17 and 18 (zeros) */
    unsigned char all[286 + 30], cl_sym[286 + 30], cl_ext[286 + 30];
    int nall = 0, ncl = 0;
    for (int i = 0; i < hlit; i++) all[nall++] = ll_len[i];
    for (int i = 0; i < hdist; i++) all[nall++] = d_len[i];
    for (int i = 0; i < nall;) {
        int v = all[i], run = 1;
        while (i + run < nall && all[i + run] == v) run++;
        if (v == 0 && run >= 3) {
            int r = run > 138 ? 138 : run;
            if (r >= 11) { cl_sym[ncl] = 18; cl_ext[ncl++] = (unsigned char)(r - 11); }
            else { cl_sym[ncl] = 17; cl_ext[ncl++] = (unsigned char)(r - 3); }
            i += r;
        } else if (v != 0 && run >= 4) {
            cl_sym[ncl] = (unsigned char)v; cl_ext[ncl++] = 0;
            int r = run - 1 > 6 ? 6 : run - 1;
            cl_sym[ncl] = 16; cl_ext[ncl++] = (unsigned char)(r - 3);
            i += 1 + r;
        } else {
            cl_sym[ncl] = (unsigned char)v; cl_ext[ncl++] = 0;
            i++;
        }
    }
    uint32_t clf[19] = {0};
    for (int i = 0; i < ncl; i++) clf[cl_sym[i]]++;
    unsigned char cl_len[19];
    huff_lengths(clf, 19, 7, cl_len);
    make_complete(cl_len, 19);
    int hclen = 19;
    while (hclen > 4 && !cl_len[cl_order[hclen - 1]]) hclen--;

    uint64_t dyn = 3 + 14 + 3 * (uint64_t)hclen + extra;
    for (int i = 0; i < ncl; i++)
        dyn += cl_len[cl_sym[i]] + (cl_sym[i] == 16 ? 2 : cl_sym[i] == 17 ? 3 : cl_sym[i] == 18 ? 7 : 0);
    for (int i = 0; i < 286; i++) dyn += (uint64_t)llf[i] * ll_len[i];
    for (int i = 0; i < 30; i++) dyn += (uint64_t)df[i] * d_len[i];

    unsigned char fl[288], fd[30];
    fixed_lengths(fl, fd);
    uint64_t fix = 3 + extra;
    for (int i = 0; i < 286; i++) fix += (uint64_t)llf[i] * fl[i];
    for (int i = 0; i < 30; i++) fix += (uint64_t)df[i] * 5;

    int nraw = r1 - r0, pieces = nraw ? (nraw + 65534) / 65535 : 1;
    uint64_t sto = (uint64_t)pieces * (3 + 7 + 32) + 8 * (uint64_t)nraw;

    if (sto < fix && sto < dyn) {
        write_stored(d, r0, r1, final);
        return;
    } else if (fix <= dyn) {
        put_bits(d, (uint32_t)final, 1);
        put_bits(d, 1, 2);
        put_symbols(d, s0, s1, fl, fd);
    } else {
        put_bits(d, (uint32_t)final, 1);
        put_bits(d, 2, 2);
        put_bits(d, (uint32_t)(hlit - 257), 5);
        put_bits(d, (uint32_t)(hdist - 1), 5);
        put_bits(d, (uint32_t)(hclen - 4), 4);
        for (int i = 0; i < hclen; i++) put_bits(d, cl_len[cl_order[i]], 3);
        uint16_t clc[19];
        canonical_codes(cl_len, 19, clc);
        for (int i = 0; i < ncl; i++) {
            int s = cl_sym[i];
            put_bits(d, clc[s], cl_len[s]);
            if (s == 16) put_bits(d, cl_ext[i], 2);
            else if (s == 17) put_bits(d, cl_ext[i], 3);
            else if (s == 18) put_bits(d, cl_ext[i], 7);
        }
        memset(ll_len + 286, 0, 2);
        put_symbols(d, s0, s1, ll_len, d_len);
    }
    flush_out(d, 0);
}

static inline unsigned hash3(const unsigned char *p)
{
    return ((unsigned)p[0] << 10 ^ (unsigned)p[1] << 5 ^ p[2]) & ((1u << HASH_BITS) - 1);
}

static inline void insert(Deflate *d, int p)
{
    if (p + MIN_MATCH > d->len) return;
    unsigned h = hash3(d->buf + p);
    d->prev[p] = d->head[h];
    d->head[h] = p;
}

/* The longest earlier match for buf[p..] within the window; HAVE is the length of a match
 * already found (for the lazy look one byte on), which shortens the search. */
static int longest_match(Deflate *d, int p, int have, int *dist)
{
    if (p + MIN_MATCH > d->len) return 0;
    const unsigned char *b = d->buf;
    int maxlen = d->len - p < MAX_MATCH ? d->len - p : MAX_MATCH;
    int best = have > MIN_MATCH - 1 ? have : MIN_MATCH - 1;
    const int max_chain = d->effort.chain, good = d->effort.good, nice = d->effort.nice;
    int chain = have >= good ? max_chain / 4 : max_chain;
    int found = 0;
    for (int c = d->head[hash3(b + p)]; c >= 0 && p - c <= WSIZE && chain--; c = d->prev[c]) {
        if (best >= maxlen) break;
        if (b[c + best] != b[p + best] || b[c] != b[p] || b[c + 1] != b[p + 1]) continue;
        int l = 2;
        while (l + 8 <= maxlen) {
            uint64_t x, y;
            memcpy(&x, b + c + l, 8);
            memcpy(&y, b + p + l, 8);
            if (x != y) break;
            l += 8;
        }
        while (l < maxlen && b[c + l] == b[p + l]) l++;
        if (l > best) {
            best = l;
            *dist = p - c;
            found = 1;
            if (l >= maxlen || l >= nice) break;
            if (l >= good && chain > max_chain / 4) chain = max_chain / 4;
        }
    }
    return found && best >= MIN_MATCH ? best : 0;
}

/* How many bytes from p repeat the byte before it (a match at distance 1), up to MAX_MATCH. */
static int run_length(const Deflate *d, int p)
{
    const unsigned char *b = d->buf;
    int maxlen = d->len - p < MAX_MATCH ? d->len - p : MAX_MATCH, l = 0;
    uint64_t rep = 0x0101010101010101ull * b[p - 1];
    while (l + 8 <= maxlen) {
        uint64_t x;
        memcpy(&x, b + p + l, 8);
        if (x != rep) break;
        l += 8;
    }
    while (l < maxlen && b[p + l] == b[p - 1]) l++;
    return l;
}

static void add_sym(Deflate *d, int len, int dist)
{
    d->sym_len[d->nsym] = (unsigned short)len;
    d->sym_dist[d->nsym] = (unsigned short)dist;
    d->nsym++;
}

/* Matches the new bytes buf[start..len) against everything held, writes their blocks, then
 * keeps the last WSIZE bytes as the next pass's history. */
static void compress_pass(Deflate *d, int final)
{
    for (int i = 0; i < 1 << HASH_BITS; i++) d->head[i] = -1;
    if (d->effort.chain)
        for (int p = 0; p < d->start; p++) insert(d, p);
    d->nsym = 0;
    int p = d->start, block_raw = d->start;
    int cached_at = -1, cached_len = 0, cached_dist = 0;
    int wrote_final = 0;
    const int lazy = d->effort.lazy, insert_all = d->effort.insert, stored = d->effort.chain == 0;
    const int runs = d->effort.runs;
    while (p < d->len) {
        int dist = 0, l;
        if (stored) l = 0;
        else if (cached_at == p) { l = cached_len; dist = cached_dist; }
        else if (runs && p > 0 && (l = run_length(d, p)) >= runs) dist = 1;
        else l = longest_match(d, p, 0, &dist);
        if (stored) {               /* stored blocks: the bytes as they are, no symbols */
            int n = d->len - p < BLOCK_SYMS * 4 ? d->len - p : BLOCK_SYMS * 4;
            int last = final && p + n >= d->len;
            write_stored(d, p, p + n, last);
            wrote_final |= last;
            p += n;
            block_raw = p;
            continue;
        }
        insert(d, p);
        if (l && l < lazy && p + 1 < d->len) {
            int d2 = 0, l2 = longest_match(d, p + 1, l, &d2);
            cached_at = p + 1; cached_len = l2; cached_dist = d2;
            if (l2 > l) l = 0;
        }
        if (l) {
            add_sym(d, l, dist);
            if (l <= insert_all)
                for (int k = 1; k < l; k++) insert(d, p + k);
            p += l;
        } else {
            add_sym(d, d->buf[p], 0);
            p++;
        }
        if (d->nsym >= BLOCK_SYMS) {
            int last = final && p >= d->len;
            write_block(d, 0, d->nsym, block_raw, p, last);
            wrote_final |= last;
            d->nsym = 0; block_raw = p;
        }
    }
    if (d->nsym > 0) {
        write_block(d, 0, d->nsym, block_raw, p, final);
        d->nsym = 0;
        wrote_final |= final;
    }
    if (final && !wrote_final) {          /* nothing left to carry the final bit */
        put_bits(d, 1, 1);
        put_bits(d, 1, 2);
        put_bits(d, 0, 7);                /* end of block, fixed code 0000000 */
    }
    int keep = d->len < WSIZE ? d->len : WSIZE;
    memmove(d->buf, d->buf + d->len - keep, (size_t)keep);
    d->len = d->start = keep;
}

Deflate *deflate_new(DeflateEmit emit, void *ctx)
{
    init_tables();
    Deflate *d = calloc(1, sizeof *d);
    if (!d) return NULL;
    d->emit = emit;
    d->ctx = ctx;
    d->adler = 1;
    d->effort = efforts[deflate_level];
    d->buf = calloc(BUFCAP, 1);
    d->head = malloc(sizeof(int) << HASH_BITS);
    d->prev = malloc(sizeof(int) * BUFCAP);
    d->sym_len = malloc(sizeof(unsigned short) * BLOCK_SYMS);
    d->sym_dist = malloc(sizeof(unsigned short) * BLOCK_SYMS);
    if (!d->buf || !d->head || !d->prev || !d->sym_len || !d->sym_dist) {
        deflate_free(d);
        return NULL;
    }
    return d;
}

void deflate_free(Deflate *d)
{
    if (!d) return;
    free(d->buf); free(d->head); free(d->prev);
    free(d->sym_len); free(d->sym_dist); free(d->out);
    free(d);
}

static void start_stream(Deflate *d)
{
    if (d->started) return;
    d->started = 1;
    out_byte(d, 0x78);      /* deflate, 32 KiB window */
    out_byte(d, 0x9C);      /* default level; (0x789C % 31) == 0 */
}

int deflate_feed(Deflate *d, const unsigned char *p, size_t n)
{
    start_stream(d);
    d->adler = adler32_update(d->adler, p, n);
    while (n && !d->error) {
        size_t room = (size_t)(BUFCAP - d->len);
        size_t k = n < room ? n : room;
        memcpy(d->buf + d->len, p, k);
        d->len += (int)k;
        p += k; n -= k;
        if (d->len == BUFCAP) compress_pass(d, 0);
    }
    return d->error;
}

int deflate_finish(Deflate *d)
{
    start_stream(d);
    if (d->finished) return d->error;
    d->finished = 1;
    compress_pass(d, 1);
    align_byte(d);
    for (int s = 24; s >= 0; s -= 8) out_byte(d, (unsigned char)(d->adler >> s));
    flush_out(d, 1);
    return d->error;
}

typedef struct { unsigned char *p; size_t n, cap; } MemOut;

static int mem_emit(void *ctx, const unsigned char *p, size_t n)
{
    MemOut *m = ctx;
    if (m->n + n > m->cap) {
        size_t cap = m->cap ? m->cap : 1024;
        while (cap < m->n + n) cap *= 2;
        unsigned char *q = realloc(m->p, cap);
        if (!q) return GEOM_ENOMEM;
        m->p = q; m->cap = cap;
    }
    memcpy(m->p + m->n, p, n);
    m->n += n;
    return 0;
}

int zlib_compress(const unsigned char *in, size_t n, unsigned char **out, size_t *outn)
{
    MemOut m = {0};
    Deflate *d = deflate_new(mem_emit, &m);
    if (!d) return geom_fail(GEOM_ENOMEM, "out of memory");
    int e = deflate_feed(d, in, n);
    if (!e) e = deflate_finish(d);
    deflate_free(d);
    if (e) { free(m.p); return geom_fail(e, "out of memory"); }
    *out = m.p;
    *outn = m.n;
    return 0;
}
