/* atomic.c — the one way the kernel replaces a file: write a temporary in the same folder
 * (so rename stays on one file system and is atomic), rename it over the target when
 * complete, remove it on failure. */
#include "geom/atomic.h"
#include "geom/mesh.h"
#include "base/interrupt.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int atomic_open(AtomicFile *af, const char *path, const char *who)
{
    static unsigned counter;
    memset(af, 0, sizeof *af);
    size_t n = strlen(path);
    if (n == 0)
        return geom_fail(GEOM_EIO, "%s: empty file name", who);
    af->path = malloc(n + 1);
    af->tmp = malloc(n + 48);
    if (!af->path || !af->tmp) {
        free(af->path); free(af->tmp);
        memset(af, 0, sizeof *af);
        return geom_fail(GEOM_ENOMEM, "%s: out of memory", who);
    }
    memcpy(af->path, path, n + 1);
    /* O_EXCL with a fresh name each try: never clobbers someone else's temporary; the mode
     * 0666 lets the umask decide, as for any file the user creates. */
    int fd = -1, err = 0;
    for (int tries = 0; tries < 100 && fd < 0; tries++) {
        snprintf(af->tmp, n + 48, "%s.tmp%ld.%u", path, (long)getpid(), counter++);
        fd = open(af->tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
        err = errno;
        if (fd < 0 && err != EEXIST) break;
    }
    if (fd >= 0) af->f = fdopen(fd, "wb");
    if (!af->f) {
        if (fd >= 0) { err = errno; close(fd); unlink(af->tmp); }
        int code = geom_fail(GEOM_EIO, "%s: cannot create %s: %s", who, path, strerror(err));
        free(af->path); free(af->tmp);
        memset(af, 0, sizeof *af);
        return code;
    }
    return 0;
}

int atomic_write(AtomicFile *af, const void *p, size_t n, const char *who)
{
    if (af->failed) return GEOM_EIO;
    if (interrupt_pending()) {   /* Ctrl-C: every writer then drops its temporary */
        af->failed = 1;
        return geom_fail(GEOM_EINTR, "%s: interrupted", who);
    }
    if (n && fwrite(p, 1, n, af->f) != n) {
        af->failed = 1;
        return geom_fail(GEOM_EIO, "%s: cannot write %s: %s", who, af->path, strerror(errno));
    }
    return 0;
}

static void release(AtomicFile *af)
{
    free(af->path);
    free(af->tmp);
    memset(af, 0, sizeof *af);
}

int atomic_commit(AtomicFile *af, const char *who)
{
    int code = 0;
    if (af->failed) {
        code = geom_fail(GEOM_EIO, "%s: cannot write %s", who, af->path);
        fclose(af->f);
    } else if (fflush(af->f) != 0 || ferror(af->f)) {
        code = geom_fail(GEOM_EIO, "%s: cannot write %s: %s", who, af->path, strerror(errno));
        fclose(af->f);
    } else if (fclose(af->f) != 0) {
        code = geom_fail(GEOM_EIO, "%s: cannot write %s: %s", who, af->path, strerror(errno));
    } else if (rename(af->tmp, af->path) != 0) {
        code = geom_fail(GEOM_EIO, "%s: cannot replace %s: %s", who, af->path, strerror(errno));
    }
    if (code) unlink(af->tmp);
    release(af);
    return code;
}

void atomic_abort(AtomicFile *af)
{
    if (af->f) {
        fclose(af->f);
        unlink(af->tmp);
    }
    release(af);
}
