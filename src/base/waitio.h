/* waitio — waiting for input while other work goes on. The REPL and --watch wait for a line or
 * a file change; meanwhile one extra source may have work for the waiting thread: a file
 * descriptor, and a function run on the waiting thread each time that descriptor is readable.
 * The viewer registers its request pipe this way, so a pose from a page's slider runs on the
 * interpreter's own thread while the REPL waits, and never while a form is being evaluated.
 * There is one source at a time; registering another replaces it. */
#ifndef DESSIN_WAITIO_H
#define DESSIN_WAITIO_H

typedef void (*WaitioFn)(void *ctx);

/* Make fd (>= 0) and fn the extra source; fd < 0 removes it. */
void waitio_set_source(int fd, WaitioFn fn, void *ctx);

/* Block until fd is readable (or at end of file) or timeout_ms milliseconds pass (< 0: no
 * limit), running the source's function whenever its descriptor is readable. fd < 0 waits
 * on the source and the timeout alone. Returns 1 when fd is readable, 0 on timeout, -1 with
 * errno set otherwise (EINTR when a signal arrived: the caller checks interrupt_pending). */
int waitio_readable(int fd, int timeout_ms);

#endif
