/* pty.h — a small pseudo-terminal driver for the tests: a child runs on the slave side,
 * the test writes keys to the master and reads back what the terminal shows. */
#ifndef DESSIN_TEST_PTY_H
#define DESSIN_TEST_PTY_H
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

/* the instrumented builds (make sanitize, make stress) run many times slower: waits are
 * stretched by this */
static double slow = 1;

typedef struct {
    int fd;
    pid_t pid;
    char *out;        /* everything the terminal showed */
    size_t n, cap;
    size_t mark;      /* expect() looks from here */
} Pty;

static inline double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + t.tv_nsec * 1e-9;
}

/* Starts CHILD(ctx) on a new pseudo-terminal of 24 rows and 100 columns, TERM set to term,
 * as the session leader with the terminal as its controlling one. */
static inline int pty_fork(Pty *p, const char *term, void (*child)(void *), void *ctx)
{
    memset(p, 0, sizeof *p);
    int m = posix_openpt(O_RDWR | O_NOCTTY);
    if (m < 0 || grantpt(m) || unlockpt(m)) return -1;
    const char *sname = ptsname(m);
    if (!sname) return -1;
    char slave[128];
    snprintf(slave, sizeof slave, "%s", sname);
    pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        setsid();
        int s = open(slave, O_RDWR);
        if (s < 0) _exit(127);
        struct winsize ws = { 24, 100, 0, 0 };
        ioctl(s, TIOCSWINSZ, &ws);
#ifdef TIOCSCTTY
        ioctl(s, TIOCSCTTY, 0);
#endif
        dup2(s, 0); dup2(s, 1); dup2(s, 2);
        if (s > 2) close(s);
        close(m);
        setenv("TERM", term, 1);
        child(ctx);
        _exit(127);
    }
    p->fd = m;
    p->pid = pid;
    return 0;
}

/* Reads what the terminal shows for up to secs seconds, or until want appears after the mark;
 * returns 1 when it did (the mark then moves past it). */
static inline int expect(Pty *p, const char *want, double secs)
{
    double end = now() + secs * slow;
    for (;;) {
        if (p->out) {
            p->out[p->n] = 0;
            char *hit = strstr(p->out + p->mark, want);
            if (hit) { p->mark = (size_t)(hit - p->out) + strlen(want); return 1; }
        }
        double left = end - now();
        if (left <= 0) return 0;
        struct pollfd q = { p->fd, POLLIN, 0 };
        int k = poll(&q, 1, (int)(left * 1000) + 1);
        if (k <= 0) continue;
        if (p->n + 4096 + 1 > p->cap) {
            size_t cap = p->cap ? p->cap * 2 : 65536;
            char *o = realloc(p->out, cap);
            if (!o) return 0;
            p->out = o;
            p->cap = cap;
        }
        ssize_t r = read(p->fd, p->out + p->n, 4096);
        if (r <= 0) { if (r < 0 && errno == EINTR) continue; usleep(10000); if (now() > end) return 0; continue; }
        p->n += (size_t)r;
    }
}

/* Whether text appears after the mark, with no more reading. */
static inline int seen_since(Pty *p, size_t from, const char *text)
{
    if (!p->out) return 0;
    p->out[p->n] = 0;
    return strstr(p->out + from, text) != NULL;
}

/* Writes keys at once, whatever mode the terminal is in (a Ctrl-C meant for a running
 * evaluation, or a TERM=dumb session that never leaves the cooked mode). */
static inline void send_now(Pty *p, const char *keys)
{
    size_t n = strlen(keys);
    while (n) {
        ssize_t k = write(p->fd, keys, n);
        if (k <= 0) { if (errno == EINTR) continue; return; }
        keys += k;
        n -= (size_t)k;
    }
    usleep(30000);   /* let the editor draw before the next keys */
}

/* Writes keys once the line editor has the terminal raw again (waiting up to 5 s): keys that
 * arrive while it is still cooked -- between the end of one line and the next prompt -- meet
 * the line discipline, which would take DEL as its own erase and Enter as its own end of line.
 * On Linux the master reports the slave's modes. */
static inline void send(Pty *p, const char *keys)
{
    double end = now() + 5 * slow;
    struct termios t;
    while (tcgetattr(p->fd, &t) == 0 && (t.c_lflag & ICANON) && now() < end) usleep(2000);
    send_now(p, keys);
}

static inline int pty_end(Pty *p)
{
    int status = -1;
    for (int i = 0; i < 100; i++) {
        if (waitpid(p->pid, &status, WNOHANG) == p->pid) break;
        expect(p, "\x01never", 0.05);
        if (i == 99) { kill(p->pid, SIGKILL); waitpid(p->pid, &status, 0); }
    }
    close(p->fd);
    free(p->out);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

#endif
