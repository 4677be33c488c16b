/* waitio: the awaited descriptor, the timeout, and the extra source run on the waiting thread. */
#include "check.h"
#include "base/waitio.h"
#include <unistd.h>

static int runs;
static void drain(void *ctx)
{
    int fd = *(int *)ctx;
    char c;
    if (read(fd, &c, 1) == 1) runs++;
}

int main(void)
{
    int a[2], s[2];
    if (pipe(a) || pipe(s)) return 1;
    CHECK_INT("waitio: timeout with nothing to read", 0, waitio_readable(a[0], 10));
    if (write(a[1], "x", 1) != 1) return 1;
    CHECK_INT("waitio: readable descriptor", 1, waitio_readable(a[0], 1000));
    waitio_set_source(s[0], drain, &s[0]);
    if (write(s[1], "yy", 2) != 2) return 1;
    /* a stays readable, but the source runs first when both are ready */
    CHECK_INT("waitio: readable with a source", 1, waitio_readable(a[0], 1000));
    CHECK("waitio: the source ran on the waiting thread", runs >= 1);
    char c;
    if (read(a[0], &c, 1) != 1) return 1;
    CHECK_INT("waitio: timeout after the source drained", 0, waitio_readable(a[0], 50));
    CHECK_INT("waitio: the source ran once per byte", 2, runs);
    waitio_set_source(-1, drain, &s[0]);
    if (write(s[1], "z", 1) != 1) return 1;
    CHECK_INT("waitio: a removed source is not polled", 0, waitio_readable(-1, 20));
    CHECK_INT("waitio: removed source did not run", 2, runs);
    return check_status();
}
