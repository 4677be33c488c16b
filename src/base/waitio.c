/* waitio.c — poll(2) over the awaited descriptor and the one extra source (see waitio.h). */
#include "base/waitio.h"
#include <errno.h>
#include <poll.h>
#include <time.h>

static int source_fd = -1;
static WaitioFn source_fn;
static void *source_ctx;

void waitio_set_source(int fd, WaitioFn fn, void *ctx)
{
    source_fd = fd >= 0 && fn ? fd : -1;
    source_fn = source_fd >= 0 ? fn : 0;
    source_ctx = source_fd >= 0 ? ctx : 0;
}

static long long now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (long long)t.tv_sec * 1000 + t.tv_nsec / 1000000;
}

int waitio_readable(int fd, int timeout_ms)
{
    long long end = timeout_ms >= 0 ? now_ms() + timeout_ms : -1;
    for (;;) {
        struct pollfd p[2];
        int n = 0, at_fd = -1, at_src = -1;
        if (fd >= 0) { p[n].fd = fd; p[n].events = POLLIN; p[n].revents = 0; at_fd = n++; }
        if (source_fd >= 0) { p[n].fd = source_fd; p[n].events = POLLIN; p[n].revents = 0; at_src = n++; }
        int wait = -1;
        if (end >= 0) {
            long long left = end - now_ms();
            wait = left > 0 ? (int)(left < 1000000000 ? left : 1000000000) : 0;
        }
        int k = poll(p, (nfds_t)n, wait);
        if (k < 0) return -1;
        if (k == 0) return 0;
        if (at_src >= 0 && p[at_src].revents) source_fn(source_ctx);
        if (at_fd >= 0 && p[at_fd].revents) return 1;
    }
}
