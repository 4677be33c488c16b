/* recycle.c — the kept blocks: a short list in release order (oldest first), searched for
 * the best fit. A mutex guards it, since a kernel may be used from more than one thread. */
#define _DEFAULT_SOURCE 1   /* madvise: mapping a fresh block at once (recycle_prefault) */
#include "geom/recycle.h"

#include <pthread.h>
#include <stdint.h>
#include <sys/mman.h>
#include <unistd.h>
#include <stdlib.h>
#include <string.h>
/* glibc's C library tells a block's usable size; its declaration is written here rather
 * than taken from <malloc.h>, so the sources include standard and POSIX headers only. */
#if defined(__GLIBC__)
size_t malloc_usable_size(void *ptr);
#define BLOCK_SIZE(p) malloc_usable_size(p)
#endif

#define RECYCLE_MIN ((size_t)1 << 20)
#define RECYCLE_SLOTS 64

typedef struct Kept { void *p; size_t size; } Kept;

static Kept kept[RECYCLE_SLOTS];
static int nkept;
static size_t kept_bytes, limit = (size_t)1 << 30;
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;

/* removes entry i, keeping the order; the caller holds the lock */
static void *take(int i)
{
    void *p = kept[i].p;
    kept_bytes -= kept[i].size;
    memmove(kept + i, kept + i + 1, sizeof kept[0] * (size_t)(nkept - i - 1));
    nkept--;
    return p;
}

void *recycle_alloc(size_t bytes, int *reused)
{
    if (reused) *reused = 0;
    if (bytes >= RECYCLE_MIN) {
        pthread_mutex_lock(&lock);
        int best = -1;
        for (int i = 0; i < nkept; i++)
            if (kept[i].size >= bytes && kept[i].size / 2 <= bytes &&
                (best < 0 || kept[i].size < kept[best].size))
                best = i;
        void *p = best >= 0 ? take(best) : NULL;
        pthread_mutex_unlock(&lock);
        if (p) {
            if (reused) *reused = 1;
            return p;
        }
    }
    return malloc(bytes ? bytes : 1);
}

void recycle_free(void *p)
{
    if (!p) return;
#ifdef BLOCK_SIZE
    size_t size = BLOCK_SIZE(p);
    if (size >= RECYCLE_MIN) {
        void *out[RECYCLE_SLOTS + 1];
        int nout = 0;
        pthread_mutex_lock(&lock);
        if (size <= limit) {
            while (nkept > 0 && (nkept == RECYCLE_SLOTS || kept_bytes + size > limit))
                out[nout++] = take(0);
            kept[nkept++] = (Kept){ p, size };
            kept_bytes += size;
            p = NULL;
        }
        pthread_mutex_unlock(&lock);
        for (int i = 0; i < nout; i++) free(out[i]);
    }
#endif
    free(p);
}

size_t recycle_kept(void)
{
    pthread_mutex_lock(&lock);
    size_t n = kept_bytes;
    pthread_mutex_unlock(&lock);
    return n;
}

void recycle_set_limit(size_t bytes)
{
    void *out[RECYCLE_SLOTS];
    int nout = 0;
    pthread_mutex_lock(&lock);
    limit = bytes;
    while (nkept > 0 && kept_bytes > limit) out[nout++] = take(0);
    pthread_mutex_unlock(&lock);
    for (int i = 0; i < nout; i++) free(out[i]);
}

void recycle_trim(void)
{
    void *out[RECYCLE_SLOTS];
    int nout = 0;
    pthread_mutex_lock(&lock);
    while (nkept > 0) out[nout++] = take(0);
    pthread_mutex_unlock(&lock);
    for (int i = 0; i < nout; i++) free(out[i]);
}

void recycle_prefault(void *p, size_t bytes)
{
    if (!p || bytes < RECYCLE_MIN) return;
    long ps = sysconf(_SC_PAGESIZE);
    uintptr_t page = ps > 0 ? (uintptr_t)ps : 4096, mask = page - 1;
    uintptr_t lo = ((uintptr_t)p + mask) & ~mask, hi = ((uintptr_t)p + bytes) & ~mask;
    if (hi <= lo) return;
#ifdef MADV_POPULATE_WRITE
    if (madvise((void *)lo, hi - lo, MADV_POPULATE_WRITE) == 0) return;
#endif
    /* contents are not promised: but keep them, reading each page before writing it back */
    for (uintptr_t q = lo; q < hi; q += page) {
        volatile char *c = (volatile char *)q;
        *c = *c;
    }
}
