/* test_geom_recycle — the kept blocks of recycle.h: which blocks are kept, best fit, the
 * limit and its order, trimming, kept blocks used as ordinary malloc blocks, and the
 * subdivision reusing the memory of a mesh it made before with an identical result. */
#include "geom/recycle.h"
#include "geom/subdiv.h"
#include "check.h"
#include "shapes.h"

#include <stdlib.h>

#define MIB ((size_t)1 << 20)

static void *filled(size_t bytes, int byte)
{
    unsigned char *p = recycle_alloc(bytes, NULL);
    if (p) memset(p, byte, bytes);
    return p;
}

#if defined(__GLIBC__)
static void keeping(void)
{
    recycle_trim();
    CHECK_INT("nothing kept after a trim", 0, recycle_kept());
    void *small = filled(100000, 1);
    recycle_free(small);
    CHECK_INT("a 100 kB block is freed, not kept", 0, recycle_kept());

    void *a = filled(2 * MIB, 2);
    recycle_free(a);
    size_t k = recycle_kept();
    CHECK("a 2 MiB block is kept (its whole usable size)", k >= 2 * MIB && k < 2 * MIB + 65536);
    int reused = -1;
    void *b = recycle_alloc(5 * MIB, &reused);
    CHECK("a 5 MiB request does not get the 2 MiB block", b != a && reused == 0);
    void *c = recycle_alloc(MIB + MIB / 2, &reused);
    CHECK("a 1.5 MiB request gets the kept 2 MiB block", c == a && reused == 1);
    CHECK_INT("and it is no longer kept", 0, recycle_kept());
    /* a block from recycle_alloc is an ordinary malloc block */
    c = realloc(c, 3 * MIB);
    CHECK("a kept block can be realloc'd", c != NULL);
    free(c);
    recycle_free(b);
    void *d = recycle_alloc(2 * MIB, &reused);
    CHECK("a 2 MiB request does not take a block more than twice its size", reused == 0 && d != b);
    recycle_free(d);

    /* best fit: the smaller of two that fit */
    recycle_trim();
    void *big = filled(8 * MIB, 3), *mid = filled(3 * MIB, 4);
    recycle_free(big);
    recycle_free(mid);
    void *e = recycle_alloc(3 * MIB, &reused);
    CHECK("best fit: a 3 MiB request gets the 3 MiB block, not the 8 MiB one", e == mid && reused);
    void *f = recycle_alloc(5 * MIB, &reused);
    CHECK("a 5 MiB request gets the 8 MiB block", f == big && reused);
    free(e);
    free(f);

    /* the limit: the oldest go first; 0 keeps nothing */
    recycle_trim();
    recycle_set_limit(5 * MIB);
    void *x = filled(2 * MIB, 5), *y = filled(2 * MIB, 6), *z = filled(2 * MIB, 7);
    recycle_free(x);
    recycle_free(y);
    recycle_free(z);
    CHECK("at a 5 MiB limit two 2 MiB blocks are kept", recycle_kept() >= 4 * MIB && recycle_kept() <= 5 * MIB);
    void *g = recycle_alloc(2 * MIB, NULL), *h = recycle_alloc(2 * MIB, NULL), *i = recycle_alloc(2 * MIB, &reused);
    CHECK("the oldest of three went first: the newer two come back", (g == y || g == z) && (h == y || h == z) && g != h && !reused);
    free(g);
    free(h);
    free(i);
    recycle_set_limit(0);
    void *j = filled(2 * MIB, 8);
    recycle_free(j);
    CHECK_INT("a limit of 0 keeps nothing", 0, recycle_kept());
    recycle_set_limit((size_t)1 << 30);
    recycle_free(NULL);
    CHECK_INT("freeing NULL is fine", 0, recycle_kept());
}
#endif

/* A mesh made again after the first one was freed is the same to the bit, whether its
 * arrays are kept blocks (full of the old mesh's values) or new ones. */
static void subdivision_reuses(void)
{
    Mesh tor = shape_torus(125, 160, 30, 10), a, b, c;
    tor.vpart = malloc((size_t)tor.nv * sizeof(int));
    for (int v = 0; v < tor.nv; v++) tor.vpart[v] = v % 5;
    recycle_trim();
    CHECK_INT("torus 20000 to level 2", GEOM_OK, mesh_subdivide(&tor, 2, SUBDIV_DOO_SABIN, 100000000, &a));
    CHECK_INT("torus 20000 level 2: 320000 faces", 320000, a.nf);
    size_t held = recycle_kept();
    Mesh copy;
    mesh_copy(&a, &copy);
    const double *axyz = a.xyz;
    mesh_free(&a);
#if defined(__GLIBC__)
    CHECK("the level-1 blocks are kept during the call", held > 0);
    CHECK("freeing the level-2 mesh keeps its blocks", recycle_kept() > held + 7 * MIB);
#else
    (void)held;
#endif
    /* a level-1 mesh in between leaves different values in what it reuses */
    CHECK_INT("torus 20000 to level 1", GEOM_OK, mesh_subdivide(&tor, 1, SUBDIV_DOO_SABIN, 100000000, &c));
    mesh_free(&c);
    CHECK_INT("torus 20000 to level 2 again", GEOM_OK, mesh_subdivide(&tor, 2, SUBDIV_DOO_SABIN, 100000000, &b));
#if defined(__GLIBC__)
    CHECK("the second call writes its points into the first call's block", b.xyz == axyz);
#endif
    CHECK("the second call gives the same mesh to the bit",
          b.nv == copy.nv && b.nf == copy.nf &&
          memcmp(b.xyz, copy.xyz, 3 * (size_t)b.nv * sizeof(double)) == 0 &&
          memcmp(b.fstart, copy.fstart, ((size_t)b.nf + 1) * sizeof(int)) == 0 &&
          memcmp(b.fv, copy.fv, (size_t)b.fstart[b.nf] * sizeof(int)) == 0 &&
          memcmp(b.vpart, copy.vpart, (size_t)b.nv * sizeof(int)) == 0);
    mesh_free(&b);
    mesh_free(&copy);
    mesh_free(&tor);
    recycle_trim();
    CHECK_INT("a trim gives everything back", 0, recycle_kept());
}

/* recycle_prefault maps a block's pages and leaves its contents as they were */
static void prefaulting(void)
{
    size_t n = (size_t)3 << 20;
    unsigned char *p = malloc(n);
    CHECK("a 3 MB block", p != NULL);
    if (!p) return;
    for (size_t i = 0; i < n; i += 4093) p[i] = (unsigned char)(i * 7);
    p[n - 1] = 0xA5;
    recycle_prefault(p, n);
    int same = p[n - 1] == 0xA5;
    for (size_t i = 0; i < n; i += 4093) same &= p[i] == (unsigned char)(i * 7);
    CHECK("recycle_prefault keeps the block's contents", same);
    recycle_prefault(NULL, n);
    unsigned char small[64] = {1, 2, 3};
    recycle_prefault(small, sizeof small);
    CHECK("recycle_prefault leaves NULL and small blocks alone", small[0] == 1 && small[2] == 3);
    free(p);
}

int main(void)
{
    prefaulting();
#if defined(__GLIBC__)
    keeping();
#endif
    subdivision_reuses();
    return check_status();
}
