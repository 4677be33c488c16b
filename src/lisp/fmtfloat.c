/* fmtfloat — digits and field layout for format's ~F ~E ~G, matching SBCL character for
 * character: exact digit generation (Burger & Dybvig, with the "position" extension that
 * rounds at a fixed decimal place) over small bignums, then CMUCL's flonum-to-string. */
#include "lisp/fmtfloat.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- unsigned bignums, little-endian 32-bit words -------------------------------------- */

typedef struct { uint32_t *w; int n, cap; } Big;

static void big_reserve(Big *b, int n)
{
    if (n <= b->cap) return;
    int cap = b->cap ? b->cap : 8;
    while (cap < n) cap *= 2;
    b->w = realloc(b->w, (size_t)cap * sizeof *b->w);
    if (!b->w) lisp_error("STORAGE-CONDITION", "FORMAT: out of memory");
    b->cap = cap;
}

static void big_trim(Big *b) { while (b->n > 0 && b->w[b->n - 1] == 0) b->n--; }

static void big_set(Big *b, uint64_t v)
{
    big_reserve(b, 2);
    b->w[0] = (uint32_t)v;
    b->w[1] = (uint32_t)(v >> 32);
    b->n = 2;
    big_trim(b);
}

static void big_copy(Big *dst, const Big *src)
{
    big_reserve(dst, src->n);
    memcpy(dst->w, src->w, (size_t)src->n * sizeof *src->w);
    dst->n = src->n;
}

static void big_shl(Big *b, int bits)
{
    if (b->n == 0 || bits == 0) return;
    int words = bits / 32, sh = bits % 32;
    big_reserve(b, b->n + words + 1);
    b->w[b->n + words] = 0;
    for (int i = b->n - 1; i >= 0; i--) {
        uint64_t v = (uint64_t)b->w[i] << sh;
        b->w[i + words + 1] |= (uint32_t)(v >> 32);
        b->w[i + words] = (uint32_t)v;
    }
    for (int i = 0; i < words; i++) b->w[i] = 0;
    b->n += words + 1;
    big_trim(b);
}

static void big_mul_small(Big *b, uint32_t m)
{
    uint64_t carry = 0;
    for (int i = 0; i < b->n; i++) {
        uint64_t v = (uint64_t)b->w[i] * m + carry;
        b->w[i] = (uint32_t)v;
        carry = v >> 32;
    }
    if (carry) {
        big_reserve(b, b->n + 1);
        b->w[b->n++] = (uint32_t)carry;
    }
}

static void big_mul_pow10(Big *b, int k)
{
    for (; k >= 9; k -= 9) big_mul_small(b, 1000000000u);
    static const uint32_t p10[9] = { 1, 10, 100, 1000, 10000, 100000, 1000000, 10000000,
                                     100000000 };
    if (k > 0) big_mul_small(b, p10[k]);
}

static int big_cmp(const Big *a, const Big *b)
{
    if (a->n != b->n) return a->n < b->n ? -1 : 1;
    for (int i = a->n - 1; i >= 0; i--)
        if (a->w[i] != b->w[i]) return a->w[i] < b->w[i] ? -1 : 1;
    return 0;
}

/* dst = a + b; dst may be a or b. */
static void big_add(Big *dst, const Big *a, const Big *b)
{
    int n = a->n > b->n ? a->n : b->n;
    big_reserve(dst, n + 1);
    uint64_t carry = 0;
    for (int i = 0; i < n; i++) {
        uint64_t v = carry + (i < a->n ? a->w[i] : 0) + (i < b->n ? b->w[i] : 0);
        dst->w[i] = (uint32_t)v;
        carry = v >> 32;
    }
    dst->w[n] = (uint32_t)carry;
    dst->n = n + 1;
    big_trim(dst);
}

/* a -= b, with a >= b. */
static void big_sub(Big *a, const Big *b)
{
    int64_t borrow = 0;
    for (int i = 0; i < a->n; i++) {
        int64_t v = (int64_t)a->w[i] - (i < b->n ? b->w[i] : 0) - borrow;
        borrow = v < 0;
        a->w[i] = (uint32_t)(v + (borrow ? ((int64_t)1 << 32) : 0));
    }
    big_trim(a);
}

/* ---- digit generation ------------------------------------------------------------------ */

typedef struct {
    Big r, s, mp, mm, t;   /* t: scratch */
    int low_ok, high_ok;
} Dragon;

static void dragon_free(Dragon *g)
{
    free(g->r.w); free(g->s.w); free(g->mp.w); free(g->mm.w); free(g->t.w);
}

/* compare r + m+ with s */
static int sum_cmp(Dragon *g, const Big *a, const Big *b, const Big *c)
{
    big_add(&g->t, a, b);
    return big_cmp(&g->t, c);
}

/* Emits digits of r/s into buf until the rounding interval (m-, m+) is reached. */
static void dragon_generate(Dragon *g, StrBuf *digits)
{
    for (;;) {
        big_mul_small(&g->r, 10);
        int d = 0;
        while (big_cmp(&g->r, &g->s) >= 0) { big_sub(&g->r, &g->s); d++; }
        big_mul_small(&g->mp, 10);
        big_mul_small(&g->mm, 10);
        int c1 = big_cmp(&g->r, &g->mm);
        int tc1 = c1 < 0 || (g->low_ok && c1 == 0);
        int c2 = sum_cmp(g, &g->r, &g->mp, &g->s);
        int tc2 = c2 > 0 || (g->high_ok && c2 == 0);
        if (!tc1 && !tc2) { sb_putc(digits, (char)('0' + d)); continue; }
        if (!tc1 && tc2) d++;
        else if (tc1 && tc2) {
            big_copy(&g->t, &g->r);
            big_shl(&g->t, 1);
            if (big_cmp(&g->t, &g->s) >= 0) d++;
        }
        sb_putc(digits, (char)('0' + d));
        return;
    }
}

/* SBCL's flonum-to-digits: digits of x > 0 (or "0" for zero) and k such that
 * x ~ 0.DIGITS * 10^k. Without a position the digits are the shortest that read back;
 * with one they stop at that decimal place (relative: that many significant digits). */
static int flonum_to_digits(double x, int single, int has_pos, int position, int relativep,
                            StrBuf *digits)
{
    digits->len = 0;
    if (x == 0) { sb_putc(digits, '0'); return 0; }
    uint64_t f;
    int e, p, min_e;
    if (single) {
        float fx = (float)x;
        uint32_t bits;
        memcpy(&bits, &fx, sizeof bits);
        int be = (int)((bits >> 23) & 0xff);
        f = bits & 0x7fffff;
        p = 24; min_e = -148;
        if (be) { f |= 1u << 23; e = be - 150; } else e = -149;
    } else {
        uint64_t bits;
        memcpy(&bits, &x, sizeof bits);
        int be = (int)((bits >> 52) & 0x7ff);
        f = bits & 0xfffffffffffffULL;
        p = 53; min_e = -1073;
        if (be) { f |= 1ULL << 52; e = be - 1075; } else e = -1074;
    }
    int flen = 0;
    for (uint64_t t = f; t; t >>= 1) flen++;
    if (flen < p) { f <<= (p - flen); e -= p - flen; }

    Dragon g;
    memset(&g, 0, sizeof g);
    g.low_ok = g.high_ok = (f % 2 == 0);
    uint64_t hidden = 1ULL << (p - 1);
    if (e >= 0) {
        big_set(&g.mm, 1); big_shl(&g.mm, e);
        if (f != hidden) {
            big_set(&g.r, f); big_shl(&g.r, e + 1);
            big_set(&g.s, 2);
            big_copy(&g.mp, &g.mm);
        } else {
            big_set(&g.mp, 1); big_shl(&g.mp, e + 1);
            big_set(&g.r, f); big_shl(&g.r, e + 2);
            big_set(&g.s, 4);
        }
    } else if (e == min_e || f != hidden) {
        big_set(&g.r, f * 2);
        big_set(&g.s, 1); big_shl(&g.s, 1 - e);
        big_set(&g.mp, 1); big_set(&g.mm, 1);
    } else {
        big_set(&g.r, f); big_shl(&g.r, 2);
        big_set(&g.s, 1); big_shl(&g.s, 2 - e);
        big_set(&g.mp, 2); big_set(&g.mm, 1);
    }

    int k;
    if (!has_pos) {
        int est = (int)ceil((double)(e + p - 1) * 0.30102999566398114 - 1.0e-10);
        if (est >= 0) big_mul_pow10(&g.s, est);
        else {
            big_mul_pow10(&g.r, -est); big_mul_pow10(&g.mp, -est); big_mul_pow10(&g.mm, -est);
        }
        k = est;
        int c = sum_cmp(&g, &g.r, &g.mp, &g.s);
        if (g.high_ok ? c >= 0 : c > 0) { k++; big_mul_small(&g.s, 10); }
        dragon_generate(&g, digits);
        dragon_free(&g);
        return k;
    }

    if (relativep) {
        /* k^: the least k >= 0 with s*10^k >= r + m+ */
        Big l = {0}, lhs = {0};
        int kh = 0;
        big_copy(&l, &g.s);
        big_add(&lhs, &g.r, &g.mp);
        while (big_cmp(&l, &lhs) < 0) { big_mul_small(&l, 10); kh++; }
        /* r + s*10^(kh-position)/2 < s*10^kh, both sides times 2*10^a */
        int a = position - kh > 0 ? position - kh : 0;
        big_copy(&lhs, &g.r); big_shl(&lhs, 1); big_mul_pow10(&lhs, a);
        big_copy(&g.t, &g.s); big_mul_pow10(&g.t, kh - position + a);
        big_add(&lhs, &lhs, &g.t);
        big_copy(&l, &g.s); big_mul_pow10(&l, kh + a); big_shl(&l, 1);
        position = big_cmp(&lhs, &l) < 0 ? kh - position : kh - position - 1;
        free(l.w); free(lhs.w);
    }
    /* Widen the interval to half a unit at the position. Everything is scaled by
     * F = 2*10^max(0,-position) so that half-unit, s*10^position/2, is an integer. */
    {
        int neg = position < 0 ? -position : 0;
        Big half = {0};
        big_copy(&half, &g.s);
        big_mul_pow10(&half, position > 0 ? position : 0);
        Big *all[4] = { &g.r, &g.s, &g.mp, &g.mm };
        for (int i = 0; i < 4; i++) { big_mul_pow10(all[i], neg); big_shl(all[i], 1); }
        if (big_cmp(&g.mm, &half) < 0) big_copy(&g.mm, &half);
        if (big_cmp(&g.mp, &half) < 0) big_copy(&g.mp, &half);
        g.low_ok = g.high_ok = 1;
        free(half.w);
    }
    k = 0;
    for (;;) {
        int c = sum_cmp(&g, &g.r, &g.mp, &g.s);
        if (!(c > 0 || (g.high_ok && c == 0))) break;
        big_mul_small(&g.s, 10);
        k++;
    }
    for (;;) {
        if (big_cmp(&g.r, &g.mm) <= 0) break;
        big_add(&g.t, &g.r, &g.mp);
        big_mul_small(&g.t, 10);
        int c = big_cmp(&g.t, &g.s);
        if (!(c < 0 || (!g.high_ok && c == 0))) break;
        k--;
        big_mul_small(&g.r, 10); big_mul_small(&g.mp, 10); big_mul_small(&g.mm, 10);
    }
    dragon_generate(&g, digits);
    dragon_free(&g);
    return k;
}

/* ---- flonum-to-string ------------------------------------------------------------------ */

typedef struct { StrBuf s; int lpoint, tpoint; } FlonumText;

static void put_n(StrBuf *b, char c, int n) { for (int i = 0; i < n; i++) sb_putc(b, c); }

/* x >= 0. width, fdigits FMT_NONE when absent; scale and fmin 0 when absent. */
static void flonum_to_string(FlonumText *out, double x, int single, int width, int fdigits,
                             int scale, int fmin)
{
    StrBuf dg;
    sb_init(&dg);
    int e;
    if (fdigits != FMT_NONE) {
        int a = -(fdigits + scale), b = -fmin;
        e = flonum_to_digits(x, single, 1, a < b ? a : b, 0, &dg);
    } else if (width != FMT_NONE && width > 1) {
        StrBuf f;
        sb_init(&f);
        int pw = width - 1 + (scale < 0 ? scale : 0);
        int ew = flonum_to_digits(x, single, 1, pw > 1 ? pw : 1, 1, &dg);
        int ef = flonum_to_digits(x, single, 1, -(fmin + scale), 0, &f);
        if (dg.len >= f.len) e = ew;
        else { StrBuf t = dg; dg = f; f = t; e = ef; }
        sb_free(&f);
    } else {
        e = flonum_to_digits(x, single, 0, 0, 0, &dg);
    }
    if (x != 0) e += scale;
    int len = (int)dg.len;
    StrBuf *s = &out->s;
    sb_init(s);
    if (e > 0) {
        int m = len < e ? len : e;
        sb_write(s, dg.data, (size_t)m);
        put_n(s, '0', e - len);
        sb_putc(s, '.');
        sb_write(s, dg.data + m, (size_t)(len - m));
        if (fdigits != FMT_NONE) put_n(s, '0', fdigits - (len - m));
    } else {
        sb_putc(s, '.');
        put_n(s, '0', -e);
        int m = len;
        if (fdigits != FMT_NONE) {
            int lim = fdigits + e > fmin ? fdigits + e : fmin;
            if (lim < m) m = lim;
        }
        if (m > 0) sb_write(s, dg.data, (size_t)m);
        if (fdigits != FMT_NONE) put_n(s, '0', fdigits + e - len);
    }
    sb_free(&dg);
    out->lpoint = s->data[0] == '.';
    out->tpoint = s->data[s->len - 1] == '.';
}

/* ---- SBCL's scale-exponent, in double arithmetic as SBCL does it (its expt of a double
 * base is libm's pow), so that ~E shows the same last digits ---------------------------- */

/* x >= 0: z in [0.1, 1) and ex with x ~ z * 10^ex. */
static double scale_exponent(double x, int single, int *ex_out)
{
    if (x == 0) { *ex_out = 1; return 0.0; }
    int exponent;
    frexp(x, &exponent);
    double ex_d = nearbyint((double)exponent * 0.30102999566398114);   /* round to even */
    int ex = (int)ex_d;
    if (ex < 0) {
        if (x < 2.2250738585072014e-308) x = x * 1.0e16 * pow(10.0, -ex - 16);
        else x = x * 10.0 * pow(10.0, -ex - 1);
    } else {
        x = x / 10.0 / pow(10.0, ex - 1);
    }
    double d = 10.0, y = x;
    while (!(y < 1.0)) { y = x / d; d = d * 10.0; ex++; }
    double m = 10.0, z = y;
    while (!(z >= 0.1)) { z = y * m; m = m * 10.0; ex--; }
    *ex_out = ex;
    return single ? (double)(float)z : z;
}

/* With a width w: takes the digits from the room left, and the zero before the point and the
 * one after it where there is room for them (the one before is kept for the one after);
 * returns the room left. */
static int fit_zeros(FlonumText *ft, int w, int spaceleft)
{
    if (w == FMT_NONE) return spaceleft;
    spaceleft -= (int)ft->s.len;
    if (ft->lpoint) {
        if (spaceleft > 0 || ft->tpoint) spaceleft--;
        else ft->lpoint = 0;
    }
    if (ft->tpoint) {
        if (spaceleft > 0) spaceleft--;
        else ft->tpoint = 0;
    }
    return spaceleft;
}

/* The padding up to the width, the sign, then the digits with their zeros. */
static void put_digits(StrBuf *out, const FlonumText *ft, int w, int spaceleft, int pad,
                       int neg, int atsign)
{
    if (w != FMT_NONE) put_n(out, (char)pad, spaceleft);
    if (neg) sb_putc(out, '-');
    else if (atsign) sb_putc(out, '+');
    if (ft->lpoint) sb_putc(out, '0');
    sb_write(out, ft->s.data, ft->s.len);
    if (ft->tpoint) sb_putc(out, '0');
}

/* ---- the directives -------------------------------------------------------------------- */

int fmtfloat_fixed(StrBuf *out, double x, int single, int w, int d, int k, int ovf, int pad,
                   int atsign)
{
    int neg = signbit(x) != 0;
    int spaceleft = w;
    if (w != FMT_NONE && (atsign || neg)) spaceleft--;
    FlonumText ft;
    flonum_to_string(&ft, fabs(x), single, spaceleft, d, k == FMT_NONE ? 0 : k, 0);
    if (d == 0) ft.tpoint = 0;
    spaceleft = fit_zeros(&ft, w, spaceleft);
    int overflow = 0;
    if (w != FMT_NONE && spaceleft < 0 && ovf >= 0) {
        put_n(out, (char)ovf, w);
        overflow = 1;
    } else put_digits(out, &ft, w, spaceleft, pad, neg, atsign);
    sb_free(&ft.s);
    return overflow;
}

void fmtfloat_exp(StrBuf *out, double x, int single, int w, int d, int e, int k, int ovf,
                  int pad, int marker, int atsign)
{
    int neg = signbit(x) != 0;
    int expt;
    double num = scale_exponent(fabs(x), single, &expt);
    if (num == 1.0) k--;
    expt -= k;
    char estr[16];
    int elen0 = snprintf(estr, sizeof estr, "%d", expt < 0 ? -expt : expt);
    int elen = (e != FMT_NONE && e > elen0) ? e : elen0;
    int spaceleft = FMT_NONE;
    if (w != FMT_NONE) {
        spaceleft = w - 2 - elen;
        if (atsign || neg) spaceleft--;
    }
    if (w != FMT_NONE && ovf >= 0 && e != FMT_NONE && elen > e) {
        put_n(out, (char)ovf, w);
        return;
    }
    int fdig = d != FMT_NONE ? (k > 0 ? d - k + 1 : d) : FMT_NONE;
    int fmin = k < 0 ? 1 : fdig;
    FlonumText ft;
    flonum_to_string(&ft, num, single, spaceleft, fdig, k, fmin == FMT_NONE ? 0 : fmin);
    if (fdig == 0) ft.tpoint = 0;
    spaceleft = fit_zeros(&ft, w, spaceleft);
    if (w != FMT_NONE && spaceleft < 0 && ovf >= 0) {
        put_n(out, (char)ovf, w);
    } else {
        put_digits(out, &ft, w, spaceleft, pad, neg, atsign);
        sb_putc(out, (char)(marker >= 0 ? marker : single ? 'f' : 'e'));
        sb_putc(out, expt < 0 ? '-' : '+');
        if (e != FMT_NONE) put_n(out, '0', e - elen0);
        sb_puts(out, estr);
    }
    sb_free(&ft.s);
}

void fmtfloat_general(StrBuf *out, double x, int single, int w, int d, int e, int k, int ovf,
                      int pad, int marker, int atsign)
{
    int n;
    scale_exponent(fabs(x), single, &n);
    if (d == FMT_NONE) {
        FlonumText ft;
        flonum_to_string(&ft, fabs(x), single, FMT_NONE, FMT_NONE, 0, 0);
        int len = (int)ft.s.len;
        sb_free(&ft.s);
        int q = len == 1 ? 1 : len - 1;
        int m = n < 7 ? n : 7;
        d = q > m ? q : m;
    }
    int ee = e != FMT_NONE ? e + 2 : 4;
    int ww = w != FMT_NONE ? w - ee : FMT_NONE;
    int dd = d - n;
    if (0 <= dd && dd <= d) {
        int over = fmtfloat_fixed(out, x, single, ww, dd, FMT_NONE, ovf, pad, atsign);
        put_n(out, over ? (char)ovf : ' ', ee);
    } else {
        fmtfloat_exp(out, x, single, w, d, e, k != FMT_NONE ? k : 1, ovf, pad, marker, atsign);
    }
}
