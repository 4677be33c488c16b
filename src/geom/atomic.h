/* atomic.h — atomic file writes for every kernel writer (pictures, meshes, models): the data
 * goes to a temporary file in the target's folder, renamed over the target only when
 * complete, so a failed write leaves the old file untouched and no temporary behind. */
#ifndef DESSIN_ATOMIC_H
#define DESSIN_ATOMIC_H

#include <stdio.h>

typedef struct AtomicFile {
    FILE *f;            /* write here */
    char *path;         /* the target */
    char *tmp;          /* the temporary beside it */
    int failed;         /* set by atomic_write on a short write */
} AtomicFile;

/* Creates the temporary. WHO names the calling function in the error message. 0 or GEOM_EIO. */
int  atomic_open(AtomicFile *af, const char *path, const char *who);
/* fwrite that remembers failure; returns 0 or GEOM_EIO (message set). */
int  atomic_write(AtomicFile *af, const void *p, size_t n, const char *who);
/* Flushes, closes and renames over the target; on any failure removes the temporary and
 * returns GEOM_EIO. Either way af is released. */
int  atomic_commit(AtomicFile *af, const char *who);
/* Closes and removes the temporary; the target is untouched. */
void atomic_abort(AtomicFile *af);

#endif
