/* random.c — random, make-random-state, random-state-p and *random-state*, drawing the
 * numbers SBCL draws: the Mersenne Twister MT19937 started from its standard seed 5489,
 * integers by masking 32-bit (or 64-bit) chunks and rejecting those too large, doubles
 * from 52 random significand bits. A fresh program so prints the same "random" numbers
 * as a fresh SBCL. */
#include "lisp/random.h"
#include "lisp/lisp.h"

#include <fcntl.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

enum { MT_N = 624, MT_M = 397 };

typedef struct RandomState {
    uint32_t mt[MT_N];
    int index;            /* next word of mt to temper; MT_N: regenerate first */
} RandomState;

static void rs_print(V obj, StrBuf *out)
{
    (void)obj;
    sb_puts(out, "#<RANDOM-STATE>");
}

static void rs_free(void *data) { free(data); }

static const OpaqueType random_state_type = { "RANDOM-STATE", rs_print, NULL, rs_free };

static void seed_word(RandomState *s, uint32_t seed)
{
    s->mt[0] = seed;
    for (int i = 1; i < MT_N; i++)
        s->mt[i] = 1812433253u * (s->mt[i - 1] ^ (s->mt[i - 1] >> 30)) + (uint32_t)i;
    s->index = MT_N;
}

/* The reference mixing of a key of words into a state seeded with 19650218. */
static void seed_words(RandomState *s, const uint32_t *key, int n)
{
    seed_word(s, 19650218u);
    int i = 1, j = 0;
    for (int k = MT_N > n ? MT_N : n; k > 0; k--) {
        s->mt[i] = (s->mt[i] ^ ((s->mt[i - 1] ^ (s->mt[i - 1] >> 30)) * 1664525u)) + key[j] + (uint32_t)j;
        if (++i >= MT_N) { s->mt[0] = s->mt[MT_N - 1]; i = 1; }
        if (++j >= n) j = 0;
    }
    for (int k = MT_N - 1; k > 0; k--) {
        s->mt[i] = (s->mt[i] ^ ((s->mt[i - 1] ^ (s->mt[i - 1] >> 30)) * 1566083941u)) - (uint32_t)i;
        if (++i >= MT_N) { s->mt[0] = s->mt[MT_N - 1]; i = 1; }
    }
    s->mt[0] = 0x80000000u;
}

static void regenerate(RandomState *s)
{
    for (int k = 0; k < MT_N; k++) {
        uint32_t y = (s->mt[k] & 0x80000000u) | (s->mt[(k + 1) % MT_N] & 0x7fffffffu);
        s->mt[k] = s->mt[(k + MT_M) % MT_N] ^ (y >> 1) ^ (y & 1 ? 0x9908b0dfu : 0);
    }
    s->index = 0;
}

static uint32_t chunk(RandomState *s)
{
    if (s->index >= MT_N) regenerate(s);
    uint32_t y = s->mt[s->index++];
    y ^= y >> 11;
    y ^= (y << 7) & 0x9d2c5680u;
    y ^= (y << 15) & 0xefc60000u;
    y ^= y >> 18;
    return y;
}

static V make_state(const RandomState *from)
{
    RandomState *s = malloc(sizeof *s);
    if (!s) lisp_error("STORAGE-CONDITION", "out of memory for a random state");
    *s = *from;
    V obj = lisp_make_opaque(&random_state_type, s);
    lisp_opaque_bytes(obj, sizeof *s);
    return obj;
}

static V random_state_symbol(void) { return lisp_intern("*RANDOM-STATE*"); }

static RandomState *state_arg(const char *fn, const char *arg, V v)
{
    if (!IS_OPAQUE_OF(v, &random_state_type)) lisp_type_error(fn, arg, v, "RANDOM-STATE");
    return OPAQUE_DATA(v);
}

DEFUN("RANDOM", random, 1, 2, "(limit &optional (state *random-state*))",
      "Return a pseudo-random number from 0 below LIMIT, a positive integer or float, of\n"
      "LIMIT's type, drawn from STATE (which it advances). The numbers are those SBCL\n"
      "draws from the same state, so a fresh program prints SBCL's sequence.")
{
    V lim = argv[0];
    RandomState *s = state_arg(self->name, "STATE",
                               argc > 1 ? argv[1] : SYM(random_state_symbol())->value);
    if (IS_FIXNUM(lim) && FIXNUM_VAL(lim) > 0) {
        uint64_t n = (uint64_t)FIXNUM_VAL(lim);
        if (n == 1) return MAKE_FIXNUM(0);
        int bits = 64 - __builtin_clzll(n - 1);
        uint64_t mask = bits == 64 ? ~0ULL : (1ULL << bits) - 1;
        for (;;) {
            uint64_t r = bits <= 32 ? chunk(s) : ((uint64_t)chunk(s) << 32) | chunk(s);
            r &= mask;
            if (r < n) return MAKE_FIXNUM((intptr_t)r);
        }
    }
    if (IS_DOUBLE(lim) && DBL(lim) > 0) {
        /* 1.0's bit pattern with 52 random significand bits, minus 1.0 */
        uint32_t hi = chunk(s), lo = chunk(s);
        uint64_t bits = ((uint64_t)(0x3ff00000u | ((hi >> 11) & 0xfffffu)) << 32) | lo;
        double d;
        memcpy(&d, &bits, sizeof d);
        return lisp_make_double(DBL(lim) * (d - 1.0));
    }
    lisp_type_error(self->name, "LIMIT", lim, "(OR (INTEGER 1) (FLOAT (0.0)))");
}

/* A seed from the operating system, else from the clock and the process id. */
static void seed_from_system(RandomState *s)
{
    uint32_t key[8];
    int fd = open("/dev/urandom", O_RDONLY);
    ssize_t got = fd >= 0 ? read(fd, key, sizeof key) : -1;
    if (fd >= 0) close(fd);
    if (got != (ssize_t)sizeof key) {
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        memset(key, 0, sizeof key);
        key[0] = (uint32_t)ts.tv_nsec;
        key[1] = (uint32_t)ts.tv_sec;
        key[2] = (uint32_t)getpid();
    }
    seed_words(s, key, 8);
}

DEFUN("MAKE-RANDOM-STATE", make_random_state, 0, 1, "(&optional state)",
      "Return a new random state: a copy of *RANDOM-STATE* when STATE is NIL or absent, a\n"
      "copy of STATE when it is a random state, or one seeded from the operating system\n"
      "when STATE is T.")
{
    V st = argc > 0 ? argv[0] : NIL;
    RandomState s;
    if (NILP(st)) s = *state_arg(self->name, "*RANDOM-STATE*", SYM(random_state_symbol())->value);
    else if (st == T) seed_from_system(&s);
    else if (IS_OPAQUE_OF(st, &random_state_type)) s = *(RandomState *)OPAQUE_DATA(st);
    else lisp_type_error(self->name, "STATE", st, "(OR RANDOM-STATE BOOLEAN)");
    return make_state(&s);
}

DEFUN("RANDOM-STATE-P", random_state_p, 1, 1, "(object)",
      "Return T if OBJECT is a random state, else NIL.")
{
    return IS_OPAQUE_OF(argv[0], &random_state_type) ? T : NIL;
}

void init_random(void)
{
    REGISTER(random);
    REGISTER(make_random_state);
    REGISTER(random_state_p);
    RandomState s;
    seed_word(&s, 5489u);
    V sym = random_state_symbol();
    SYM(sym)->h.flags |= SYM_SPECIAL;
    V v = make_state(&s);
    SYM(sym)->value = v;
    SYM(sym)->doc_var = lisp_make_cstring("The random state RANDOM draws from by default; at start-up the Mersenne\n"
                                          "Twister's standard seed 5489, as in SBCL.");
}
