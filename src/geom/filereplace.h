/* filereplace.h — atomic file replacement for every writer (pictures, meshes, models,
 * WITH-OPEN-FILE): the data goes to a temporary file in the target's folder, flushed to the
 * disk and renamed over the target only when complete, so a failed write leaves the old
 * file untouched and no temporary behind (not even after SIGINT or SIGTERM). A symbolic
 * link is written through to its target; the new file keeps the old one's permissions and,
 * where allowed, its owner. */
#ifndef DESSIN_FILEREPLACE_H
#define DESSIN_FILEREPLACE_H

#include <stdio.h>

typedef struct AtomicFile {
    FILE *f;            /* write here */
    char *path;         /* the target, its symbolic links followed */
    char *tmp;          /* the temporary beside it */
    int failed;         /* the errno of a failed atomic_write, else 0 */
} AtomicFile;

/* Creates the temporary. 0 or GEOM_EIO (also for a name ending in "/" or naming a
 * directory); messages name no function (mesh.h). */
int  atomic_open(AtomicFile *af, const char *path);
/* fwrite that remembers failure; returns 0 or GEOM_EIO (message set). */
int  atomic_write(AtomicFile *af, const void *p, size_t n);
/* Flushes (fsync), closes and renames over the target, then flushes its folder; on any
 * failure removes the temporary and returns GEOM_EIO with the system's reason ("No space
 * left on device"). Either way af is released. */
int  atomic_commit(AtomicFile *af);
/* Closes and removes the temporary; the target is untouched. */
void atomic_abort(AtomicFile *af);
/* Removes every temporary being written now (async-signal-safe: for a signal handler that
 * is about to end the process, such as a second Ctrl-C). */
void atomic_remove_temporaries(void);

#endif
