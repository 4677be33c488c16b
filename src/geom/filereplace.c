/* filereplace.c — atomic file replacement, the one way dessin replaces a file: write a
 * temporary in the target's folder (so rename stays on one file system and is atomic), flush
 * it to the disk, rename it over the target when complete, then flush the folder; remove the
 * temporary on failure.
 * Conventions:
 *  - a symbolic link is written through: the file replaced is the link's final target, and
 *    the link stays a link;
 *  - the new file keeps the replaced file's permission bits and, where the system allows
 *    it, its owner and group; a new file gets 0666 less the umask, as any file the user
 *    creates;
 *  - a name ending in "/" or naming a directory is refused as a directory; a device or a
 *    pipe (/dev/null) is written to in place, never replaced;
 *  - the temporaries alive at any moment are removed by SIGINT and SIGTERM (when those
 *    signals would otherwise end the process) and at exit. */
#include "geom/filereplace.h"
#include "geom/mesh.h"
#include "base/interrupt.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- the temporaries alive now, for the signal handler and atexit ---- */
#define MAX_LIVE 64
static char *volatile live[MAX_LIVE];

static void remove_live(void)
{
    for (int i = 0; i < MAX_LIVE; i++) {
        char *p = live[i];
        if (p) unlink(p);
    }
}

void atomic_remove_temporaries(void) { remove_live(); }

static void on_fatal_signal(int sig)
{
    remove_live();                    /* unlink is async-signal-safe */
    signal(sig, SIG_DFL);
    raise(sig);                       /* end as the signal would have ended us */
}

static void watch_signals(void)
{
    static int done;
    if (done) return;
    done = 1;
    atexit(remove_live);
    static const int sigs[] = { SIGINT, SIGTERM };
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        struct sigaction old;
        /* only where the signal would end the process: a handler someone installed (the
         * REPL's Ctrl-C) or an ignored signal stays as it is */
        if (sigaction(sigs[i], NULL, &old) != 0 || old.sa_handler != SIG_DFL) continue;
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_fatal_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(sigs[i], &sa, NULL);
    }
}

static void live_add(char *tmp)
{
    for (int i = 0; i < MAX_LIVE; i++)
        if (!live[i]) { live[i] = tmp; return; }
}

static void live_drop(const char *tmp)
{
    if (!tmp) return;
    for (int i = 0; i < MAX_LIVE; i++)
        if (live[i] == tmp) live[i] = NULL;
}

/* ---- the target ---- */

/* PATH with its symbolic links followed to the file they name (which may not exist yet);
 * NULL with errno set (ELOOP, ENOMEM) on failure. */
static char *resolve_links(const char *path)
{
    char *cur = malloc(strlen(path) + 1);
    if (!cur) { errno = ENOMEM; return NULL; }
    strcpy(cur, path);
    for (int hops = 0; hops < 40; hops++) {
        struct stat st;
        if (lstat(cur, &st) != 0 || !S_ISLNK(st.st_mode)) return cur;
        char link[4096];
        ssize_t k = readlink(cur, link, sizeof link - 1);
        if (k < 0) return cur;
        link[k] = 0;
        const char *slash = strrchr(cur, '/');
        size_t dl = link[0] == '/' || !slash ? 0 : (size_t)(slash - cur) + 1;
        char *next = malloc(dl + (size_t)k + 1);
        if (!next) { free(cur); errno = ENOMEM; return NULL; }
        memcpy(next, cur, dl);
        memcpy(next + dl, link, (size_t)k + 1);
        free(cur);
        cur = next;
    }
    free(cur);
    errno = ELOOP;
    return NULL;
}

int atomic_open(AtomicFile *af, const char *path)
{
    static unsigned counter;
    memset(af, 0, sizeof *af);
    size_t n = strlen(path);
    if (n == 0)
        return geom_fail(GEOM_EIO, "empty file name");
    if (path[n - 1] == '/')
        return geom_fail(GEOM_EIO, "cannot write %s: the name ends in / (a folder's name, "
                         "not a file's)", path);
    char *target = resolve_links(path);
    if (!target)
        return geom_fail(GEOM_EIO, "cannot write %s: %s", path, strerror(errno));
    struct stat old;
    int have_old = stat(target, &old) == 0;
    if (have_old && S_ISDIR(old.st_mode)) {
        free(target);
        return geom_fail(GEOM_EIO, "cannot write %s: %s", path, strerror(EISDIR));
    }
    af->path = target;
    if (have_old && !S_ISREG(old.st_mode)) {
        /* a device or a pipe (/dev/null, /dev/stdout) is written to, not replaced */
        af->f = fopen(target, "wb");
        if (!af->f) {
            int code = geom_fail(GEOM_EIO, "cannot write %s: %s", path, strerror(errno));
            free(af->path);
            memset(af, 0, sizeof *af);
            return code;
        }
        return 0;
    }
    size_t tn = strlen(target);
    af->tmp = malloc(tn + 48);
    if (!af->tmp) {
        free(af->path);
        memset(af, 0, sizeof *af);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    watch_signals();
    /* O_EXCL with a fresh name each try: never clobbers someone else's temporary; the mode
     * 0666 lets the umask decide, as for any file the user creates. */
    int fd = -1, err = 0;
    for (int tries = 0; tries < 100 && fd < 0; tries++) {
        snprintf(af->tmp, tn + 48, "%s.tmp%ld.%u", target, (long)getpid(), counter++);
        fd = open(af->tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
        err = errno;
        if (fd < 0 && err != EEXIST) break;
    }
    if (fd >= 0) {
        live_add(af->tmp);
        if (have_old && S_ISREG(old.st_mode)) {
            /* the replaced file's owner where allowed (else at least its group), then its
             * permissions (after chown, which may clear set-id bits) */
            if ((old.st_uid != geteuid() || old.st_gid != getegid())
                && fchown(fd, old.st_uid, old.st_gid) != 0 && fchown(fd, (uid_t)-1, old.st_gid) != 0) {
                /* not allowed: the file is ours, as a file we create */
            }
            fchmod(fd, old.st_mode & 07777);
        }
        af->f = fdopen(fd, "wb");
    }
    if (!af->f) {
        if (fd >= 0) { err = errno; close(fd); unlink(af->tmp); live_drop(af->tmp); }
        int code = geom_fail(GEOM_EIO, "cannot create %s: %s", path, strerror(err));
        free(af->path); free(af->tmp);
        memset(af, 0, sizeof *af);
        return code;
    }
    return 0;
}

int atomic_write(AtomicFile *af, const void *p, size_t n)
{
    if (af->failed) return GEOM_EIO;
    if (interrupt_pending()) {   /* Ctrl-C: every writer then drops its temporary */
        af->failed = 1;
        return geom_fail(GEOM_EINTR, "interrupted");
    }
    if (n && fwrite(p, 1, n, af->f) != n) {
        af->failed = errno ? errno : EIO;
        return geom_fail(GEOM_EIO, "cannot write %s: %s", af->path, strerror(af->failed));
    }
    return 0;
}

static void release(AtomicFile *af)
{
    live_drop(af->tmp);
    free(af->path);
    free(af->tmp);
    memset(af, 0, sizeof *af);
}

/* flush the folder holding PATH, so the rename itself reaches the disk (best effort: some
 * file systems cannot sync a folder) */
static void sync_folder(const char *path)
{
    const char *slash = strrchr(path, '/');
    char dir[4096];
    if (!slash) strcpy(dir, ".");
    else if (slash == path) strcpy(dir, "/");
    else {
        size_t k = (size_t)(slash - path);
        if (k >= sizeof dir) return;
        memcpy(dir, path, k);
        dir[k] = 0;
    }
    int fd = open(dir, O_RDONLY);
    if (fd < 0) return;
    (void)fsync(fd);
    close(fd);
}

int atomic_commit(AtomicFile *af)
{
    int code = 0;
    if (af->failed) {
        code = geom_fail(GEOM_EIO, "cannot write %s: %s", af->path, strerror(af->failed));
        fclose(af->f);
    } else if (fflush(af->f) != 0 || ferror(af->f)) {
        code = geom_fail(GEOM_EIO, "cannot write %s: %s", af->path, strerror(errno));
        fclose(af->f);
    } else if (!af->tmp) {
        /* written in place (a device or a pipe) */
        if (fclose(af->f) != 0)
            code = geom_fail(GEOM_EIO, "cannot write %s: %s", af->path, strerror(errno));
        release(af);
        return code;
    } else if (fsync(fileno(af->f)) != 0 && errno != EINVAL && errno != EROFS) {
        /* the data must be on the disk before the rename makes it the file */
        code = geom_fail(GEOM_EIO, "cannot write %s: %s", af->path, strerror(errno));
        fclose(af->f);
    } else if (fclose(af->f) != 0) {
        code = geom_fail(GEOM_EIO, "cannot write %s: %s", af->path, strerror(errno));
    } else if (rename(af->tmp, af->path) != 0) {
        code = geom_fail(GEOM_EIO, "cannot replace %s: %s", af->path, strerror(errno));
    } else {
        sync_folder(af->path);
    }
    if (code && af->tmp) unlink(af->tmp);
    release(af);
    return code;
}

void atomic_abort(AtomicFile *af)
{
    if (af->f) {
        fclose(af->f);
        if (af->tmp) unlink(af->tmp);
    }
    release(af);
}
