/* server.c — the viewer's HTTP server (see server.h): a thread running one poll loop. */
#include "view/server.h"
#include "view/http.h"
#include "view/assets.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#define MAX_CONNS 512
#define READ_LIMIT_MS 10000      /* a whole request must arrive within this */
#define WRITE_STALL_MS 60000     /* a response with no progress for this long is dropped */
#define PING_MS 15000            /* a comment line keeps event streams alive */
#define SSE_BACKLOG (8u << 20)   /* an event stream this far behind is dropped */
#define QUEUE_MAX 1024

struct ViewBlob {
    pthread_mutex_t lock;
    int refs;
    size_t len;
    unsigned char data[];
};

ViewBlob *view_blob_new(size_t len)
{
    ViewBlob *b = malloc(sizeof *b + (len ? len : 1));
    if (!b) return NULL;
    pthread_mutex_init(&b->lock, NULL);
    b->refs = 1;
    b->len = len;
    return b;
}
unsigned char *view_blob_data(ViewBlob *b) { return b->data; }
size_t view_blob_len(const ViewBlob *b) { return b->len; }
static ViewBlob *blob_ref(ViewBlob *b)
{
    if (!b) return NULL;
    pthread_mutex_lock(&b->lock);
    b->refs++;
    pthread_mutex_unlock(&b->lock);
    return b;
}
void view_blob_unref(ViewBlob *b)
{
    if (!b) return;
    pthread_mutex_lock(&b->lock);
    int left = --b->refs;
    pthread_mutex_unlock(&b->lock);
    if (left == 0) {
        pthread_mutex_destroy(&b->lock);
        free(b);
    }
}

enum { C_READ, C_WRITE, C_SSE, C_DRAIN };
#define DRAIN_MS 2000           /* after a response, what the client still sends is read and dropped */

typedef struct Conn {
    int fd, state;
    char *in;
    size_t inlen, incap;
    char *out;                   /* headers, or queued events */
    size_t outlen, outpos, outcap;
    ViewBlob *blob;              /* the body after out, or NULL */
    size_t blobpos, bloblen;
    const unsigned char *body;   /* a static body (an asset), or NULL */
    size_t bodypos, bodylen;
    long long deadline;          /* READ: end of the time for the request; WRITE: of a stall */
    long long next_ping;
} Conn;

typedef struct Event { struct Event *next; char *text; } Event;

static struct {
    pthread_mutex_t lock;
    int running, port, listen_fd;
    int wake[2];                 /* the publisher wakes the loop */
    int reqpipe[2];              /* the loop tells the interpreter a request waits */
    char token[33];
    char url[96];
    ViewBlob *full, *pose;
    char *slots[VIEW_NSLOTS];
    Event *events, **events_tail;
    ViewRequest queue[QUEUE_MAX];
    int qhead, qlen;
    ViewBlob *index;             /* the page with its token */
    long accepted, answered;
} S = { .lock = PTHREAD_MUTEX_INITIALIZER, .listen_fd = -1, .wake = {-1, -1}, .reqpipe = {-1, -1} };

static Conn *conns[MAX_CONNS];
static int nconns;

static long long now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (long long)t.tv_sec * 1000 + t.tv_nsec / 1000000;
}

static void set_nonblock(int fd)
{
    int fl = fcntl(fd, F_GETFL, 0);
    if (fl >= 0) fcntl(fd, F_SETFL, fl | O_NONBLOCK);
    fcntl(fd, F_SETFD, FD_CLOEXEC);
}

static void conn_close(int i)
{
    Conn *c = conns[i];
    close(c->fd);
    free(c->in);
    free(c->out);
    view_blob_unref(c->blob);
    free(c);
    conns[i] = conns[--nconns];
}

static int out_reserve(Conn *c, size_t more)
{
    if (c->outpos && c->outpos == c->outlen) c->outpos = c->outlen = 0;
    if (c->outlen + more <= c->outcap) return 1;
    if (c->outpos) {
        memmove(c->out, c->out + c->outpos, c->outlen - c->outpos);
        c->outlen -= c->outpos;
        c->outpos = 0;
        if (c->outlen + more <= c->outcap) return 1;
    }
    size_t cap = c->outcap ? c->outcap : 1024;
    while (cap < c->outlen + more) cap *= 2;
    char *n = realloc(c->out, cap);
    if (!n) return 0;
    c->out = n;
    c->outcap = cap;
    return 1;
}

static void out_put(Conn *c, const char *s, size_t n)
{
    if (!out_reserve(c, n)) return;
    memcpy(c->out + c->outlen, s, n);
    c->outlen += n;
}

static void out_puts(Conn *c, const char *s) { out_put(c, s, strlen(s)); }

static void start_response(Conn *c, int status, const char *type, size_t len, const char *extra)
{
    char head[768];
    int n = snprintf(head, sizeof head,
                     "HTTP/1.1 %d %s\r\nContent-Type: %s\r\nContent-Length: %zu\r\n"
                     "Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\n"
                     "Referrer-Policy: no-referrer\r\n%sConnection: close\r\n\r\n",
                     status, http_reason(status), type, len, extra ? extra : "");
    out_put(c, head, (size_t)n);
    c->state = C_WRITE;
    c->deadline = now_ms() + WRITE_STALL_MS;
    S.answered++;
}

static void respond_text(Conn *c, int status, const char *text)
{
    start_response(c, status, "text/plain; charset=utf-8", strlen(text) + 1, NULL);
    out_puts(c, text);
    out_puts(c, "\n");
}

static int token_ok(const char *t)
{
    if (strlen(t) != 32) return 0;
    unsigned diff = 0;
    for (int i = 0; i < 32; i++) diff |= (unsigned)(t[i] ^ S.token[i]);
    return diff == 0;
}

static void respond_blob(Conn *c, int head_only, ViewBlob *b)
{
    if (!b) { respond_text(c, 404, "nothing shown yet"); return; }
    start_response(c, 200, "application/octet-stream", b->len, NULL);
    if (!head_only) { c->blob = b; c->blobpos = 0; c->bloblen = b->len; }
    else view_blob_unref(b);
}

static void enqueue(Conn *c, int kind, const HttpRequest *r)
{
    int ok = 0;
    pthread_mutex_lock(&S.lock);
    if (S.qlen < QUEUE_MAX && r->body_len < sizeof S.queue[0].body) {
        ViewRequest *q = &S.queue[(S.qhead + S.qlen) % QUEUE_MAX];
        q->kind = kind;
        memcpy(q->body, r->body, r->body_len);
        q->body[r->body_len] = 0;
        S.qlen++;
        ok = 1;
    }
    pthread_mutex_unlock(&S.lock);
    if (!ok) { respond_text(c, r->body_len >= sizeof S.queue[0].body ? 413 : 503, "request refused"); return; }
    char one = 1;
    if (write(S.reqpipe[1], &one, 1) < 0) { /* full: the interpreter has a byte to wake on */ }
    start_response(c, 204, "text/plain", 0, NULL);
}

static const char *sse_head =
    "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-store\r\n"
    "X-Content-Type-Options: nosniff\r\nConnection: keep-alive\r\n\r\nretry: 1000\n\n";

static void sse_put(Conn *c, const char *text)
{
    out_puts(c, "data: ");
    out_puts(c, text);
    out_puts(c, "\n\n");
}

static void handle(Conn *c, const HttpRequest *r)
{
    if (!r->has_host || !http_host_ok(r->host, S.port)) { respond_text(c, 403, "forbidden: the Host must be 127.0.0.1 or localhost with the viewer's port"); return; }
    if (r->has_origin && !http_origin_ok(r->origin, S.port)) { respond_text(c, 403, "forbidden: another origin"); return; }
    if (!token_ok(r->token)) { respond_text(c, 403, "forbidden: the address needs the viewer's token"); return; }
    int get = r->method == HTTP_GET || r->method == HTTP_HEAD, head_only = r->method == HTTP_HEAD;
    const char *p = r->path;
    if (r->method == HTTP_POST) {
        if (!strcmp(p, "/pick")) { enqueue(c, VIEW_REQ_PICK, r); return; }
        if (!strcmp(p, "/pose")) { enqueue(c, VIEW_REQ_POSE, r); return; }
    }
    if (!strcmp(p, "/pick") || !strcmp(p, "/pose")) { respond_text(c, 405, "POST only"); return; }
    if (!get) {
        if (r->method == HTTP_OTHER || r->method == HTTP_POST) {
            int known = !strcmp(p, "/") || !strcmp(p, "/events") || !strcmp(p, "/data") || !strcmp(p, "/pos");
            for (int i = 0; i < view_nassets && !known; i++)
                if (p[0] == '/' && !strcmp(p + 1, view_assets[i].name)) known = 1;
            respond_text(c, known ? 405 : 404, known ? "method not allowed" : "not found");
            return;
        }
    }
    if (!strcmp(p, "/") || !strcmp(p, "/index.html")) {
        ViewBlob *b = blob_ref(S.index);
        start_response(c, 200, "text/html; charset=utf-8", b->len,
                       "Content-Security-Policy: default-src 'self'; style-src 'self' 'unsafe-inline'; frame-ancestors 'none'\r\n");
        if (!head_only) { c->blob = b; c->bloblen = b->len; } else view_blob_unref(b);
        return;
    }
    if (!strcmp(p, "/favicon.ico")) { start_response(c, 204, "image/x-icon", 0, NULL); return; }
    if (!strcmp(p, "/events")) {
        out_puts(c, sse_head);
        c->state = C_SSE;
        c->next_ping = now_ms() + PING_MS;
        S.answered++;
        pthread_mutex_lock(&S.lock);
        for (int k = 0; k < VIEW_NSLOTS; k++)
            if (S.slots[k]) sse_put(c, S.slots[k]);
        pthread_mutex_unlock(&S.lock);
        return;
    }
    if (!strcmp(p, "/data") || !strcmp(p, "/pos")) {
        pthread_mutex_lock(&S.lock);
        ViewBlob *b = blob_ref(p[1] == 'd' ? S.full : S.pose);
        pthread_mutex_unlock(&S.lock);
        respond_blob(c, head_only, b);
        return;
    }
    for (int i = 0; i < view_nassets; i++)
        if (!strcmp(p + 1, view_assets[i].name) && strcmp(view_assets[i].name, "index.html")) {
            start_response(c, 200, view_assets[i].type, view_assets[i].len, NULL);
            if (!head_only) { c->body = view_assets[i].data; c->bodylen = view_assets[i].len; }
            return;
        }
    respond_text(c, 404, "not found");
}

/* Reads what the client sent; answers once a request is whole. 0 keeps the connection. */
static int conn_read(Conn *c)
{
    int eof = 0;
    for (;;) {
        if (c->incap - c->inlen < 4096) {
            size_t cap = c->incap ? c->incap * 2 : 8192;
            if (cap > HTTP_MAX_HEAD + HTTP_MAX_BODY + 8192) cap = HTTP_MAX_HEAD + HTTP_MAX_BODY + 8192;
            if (cap <= c->inlen) break;
            char *n = realloc(c->in, cap);
            if (!n) return -1;
            c->in = n;
            c->incap = cap;
        }
        ssize_t k = recv(c->fd, c->in + c->inlen, c->incap - c->inlen, 0);
        if (k == 0) { eof = 1; break; }
        if (k < 0) {
            if (errno == EAGAIN || errno == EWOULDBLOCK) break;
            if (errno == EINTR) continue;
            return -1;
        }
        c->inlen += (size_t)k;
        if (c->inlen >= c->incap) break;
    }
    HttpRequest r;
    int st = http_parse(c->in, c->inlen, &r);
    if (st == HTTP_INCOMPLETE) {
        if (eof) return -1;
        if (c->inlen >= c->incap && c->incap >= HTTP_MAX_HEAD + HTTP_MAX_BODY + 8192) respond_text(c, 400, "bad request");
        return 0;
    }
    if (st != HTTP_OK) { respond_text(c, st, st == 431 ? "request header fields too large" : "bad request"); return 0; }
    handle(c, &r);
    return 0;
}

/* Sends what is pending: 1 when all is sent, -1 when broken (close), 0 to continue. */
static int conn_write(Conn *c)
{
    for (;;) {
        const void *p;
        size_t n;
        int which;
        if (c->outpos < c->outlen) { p = c->out + c->outpos; n = c->outlen - c->outpos; which = 0; }
        else if (c->blob && c->blobpos < c->bloblen) { p = c->blob->data + c->blobpos; n = c->bloblen - c->blobpos; which = 1; }
        else if (c->body && c->bodypos < c->bodylen) { p = c->body + c->bodypos; n = c->bodylen - c->bodypos; which = 2; }
        else return c->state == C_SSE ? 0 : 1;
        if (n > (1u << 20)) n = 1u << 20;
        ssize_t k = send(c->fd, p, n, MSG_NOSIGNAL);
        if (k < 0) {
            if (errno == EAGAIN || errno == EWOULDBLOCK) return 0;
            if (errno == EINTR) continue;
            return -1;
        }
        if (which == 0) c->outpos += (size_t)k;
        else if (which == 1) c->blobpos += (size_t)k;
        else c->bodypos += (size_t)k;
        if (c->state == C_WRITE) c->deadline = now_ms() + WRITE_STALL_MS;
    }
}

static void accept_all(void)
{
    for (;;) {
        int fd = accept(S.listen_fd, NULL, NULL);
        if (fd < 0) return;
        if (nconns >= MAX_CONNS) { close(fd); continue; }
        set_nonblock(fd);
        Conn *c = calloc(1, sizeof *c);
        if (!c) { close(fd); continue; }
        c->fd = fd;
        c->state = C_READ;
        c->deadline = now_ms() + READ_LIMIT_MS;
        conns[nconns++] = c;
        S.accepted++;
    }
}

static void deliver_events(void)
{
    pthread_mutex_lock(&S.lock);
    Event *e = S.events;
    S.events = NULL;
    S.events_tail = &S.events;
    pthread_mutex_unlock(&S.lock);
    while (e) {
        for (int i = 0; i < nconns; i++)
            if (conns[i]->state == C_SSE) sse_put(conns[i], e->text);
        Event *next = e->next;
        free(e->text);
        free(e);
        e = next;
    }
}

static void *server_main(void *arg)
{
    (void)arg;
    struct pollfd *pf = malloc(sizeof *pf * (MAX_CONNS + 2));
    if (!pf) return NULL;
    for (;;) {
        int n = 0;
        pf[n].fd = S.wake[0]; pf[n].events = POLLIN; n++;
        pf[n].fd = nconns < MAX_CONNS ? S.listen_fd : -1; pf[n].events = POLLIN; n++;
        long long now = now_ms(), wait = 1000;
        for (int i = 0; i < nconns; i++) {
            Conn *c = conns[i];
            pf[n].fd = c->fd;
            pf[n].events = c->state == C_READ || c->state == C_DRAIN ? POLLIN
                         : c->state == C_SSE ? (short)(POLLIN | (c->outpos < c->outlen ? POLLOUT : 0)) : POLLOUT;
            n++;
            long long due = c->state == C_SSE ? c->next_ping : c->deadline;
            if (due - now < wait) wait = due - now;
        }
        if (wait < 0) wait = 0;
        int k = poll(pf, (nfds_t)n, (int)wait);
        if (k < 0 && errno != EINTR) break;
        now = now_ms();
        if (k > 0 && (pf[0].revents & POLLIN)) {
            char buf[256];
            while (read(S.wake[0], buf, sizeof buf) > 0) {}
            deliver_events();
        }
        /* connections first (their slots in pf are 2..), from the end so closing is safe */
        int count = nconns;
        for (int i = count - 1; i >= 0; i--) {
            Conn *c = conns[i];
            short re = k > 0 ? pf[2 + i].revents : 0;
            int drop = 0;
            int w = 0;
            if (c->state == C_READ) {
                if (re & (POLLIN | POLLHUP | POLLERR)) drop = conn_read(c) < 0;
                else if (now >= c->deadline) { respond_text(c, 408, "request timeout"); }
                if (!drop && c->state == C_WRITE) { w = conn_write(c); drop = w < 0; }
            } else if (c->state == C_WRITE) {
                if (re & (POLLERR | POLLNVAL)) drop = 1;
                else if (re & (POLLOUT | POLLHUP)) { w = conn_write(c); drop = w < 0; }
                else if (now >= c->deadline) drop = 1;
            } else if (c->state == C_DRAIN) {
                if (re & (POLLIN | POLLHUP | POLLERR)) {
                    char buf[4096];
                    ssize_t r = recv(c->fd, buf, sizeof buf, 0);
                    if (r == 0 || (r < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) drop = 1;
                }
                if (now >= c->deadline) drop = 1;
            } else {
                if (re & (POLLERR | POLLHUP | POLLNVAL)) drop = 1;
                else if (re & POLLIN) {
                    char buf[512];
                    ssize_t r = recv(c->fd, buf, sizeof buf, 0);
                    if (r == 0 || (r < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) drop = 1;
                }
                if (!drop && now >= c->next_ping) { out_puts(c, ": ping\n\n"); c->next_ping = now + PING_MS; }
                if (!drop && c->outlen - c->outpos > SSE_BACKLOG) drop = 1;
                if (!drop && c->outpos < c->outlen) drop = conn_write(c) < 0;
            }
            if (!drop && w == 1 && c->state == C_WRITE) {
                /* all sent: close our side, and read what the client still sends until it
                 * closes too, so that closing never resets a response it has not read */
                shutdown(c->fd, SHUT_WR);
                c->state = C_DRAIN;
                c->deadline = now + DRAIN_MS;
            }
            if (drop) conn_close(i);
        }
        if (k > 0 && (pf[1].revents & POLLIN)) accept_all();
    }
    free(pf);
    return NULL;
}

static ViewBlob *make_index(void)
{
    const ViewAsset *a = NULL;
    for (int i = 0; i < view_nassets; i++)
        if (!strcmp(view_assets[i].name, "index.html")) a = &view_assets[i];
    if (!a) return NULL;
    /* every @TOKEN@ becomes the token */
    size_t n = 0;
    const char *mark = "@TOKEN@";
    for (size_t i = 0; i + 7 <= a->len; i++) if (!memcmp(a->data + i, mark, 7)) n++;
    ViewBlob *b = view_blob_new(a->len + n * (32 - 7));
    if (!b) return NULL;
    size_t o = 0;
    for (size_t i = 0; i < a->len;) {
        if (i + 7 <= a->len && !memcmp(a->data + i, mark, 7)) { memcpy(b->data + o, S.token, 32); o += 32; i += 7; }
        else b->data[o++] = a->data[i++];
    }
    return b;
}

static int make_token(char *err, size_t errlen)
{
    unsigned char raw[16];
    int fd = open("/dev/urandom", O_RDONLY | O_CLOEXEC);
    if (fd < 0 || read(fd, raw, sizeof raw) != (ssize_t)sizeof raw) {
        if (fd >= 0) close(fd);
        snprintf(err, errlen, "cannot read /dev/urandom for the viewer's token");
        return -1;
    }
    close(fd);
    for (int i = 0; i < 16; i++) snprintf(S.token + 2 * i, 3, "%02x", raw[i]);
    return 0;
}

int view_server_start(int port, char *err, size_t errlen)
{
    if (S.running) return 0;
    if (port < 1 || port > 65535) { snprintf(err, errlen, "port %d is not in 1..65535", port); return -1; }
    if (make_token(err, errlen)) return -1;
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0) { snprintf(err, errlen, "socket: %s", strerror(errno)); return -1; }
    int one = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    int bound = -1;
    for (int p = port; p < port + 100 && p <= 65535; p++) {
        struct sockaddr_in a;
        memset(&a, 0, sizeof a);
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = htons((unsigned short)p);
        if (bind(fd, (struct sockaddr *)&a, sizeof a) == 0) { bound = p; break; }
        if (errno != EADDRINUSE && errno != EACCES) break;
    }
    if (bound < 0 || listen(fd, 128) < 0) {
        snprintf(err, errlen, "no free port on 127.0.0.1 from %d: %s", port, strerror(errno));
        close(fd);
        return -1;
    }
    set_nonblock(fd);
    if (pipe(S.wake) || pipe(S.reqpipe)) {
        snprintf(err, errlen, "pipe: %s", strerror(errno));
        close(fd);
        return -1;
    }
    set_nonblock(S.wake[0]); set_nonblock(S.wake[1]);
    set_nonblock(S.reqpipe[0]); set_nonblock(S.reqpipe[1]);
    S.listen_fd = fd;
    S.port = bound;
    S.events_tail = &S.events;
    S.index = make_index();
    if (!S.index) { snprintf(err, errlen, "the page is missing from this build"); return -1; }
    snprintf(S.url, sizeof S.url, "http://127.0.0.1:%d/?token=%s", bound, S.token);
    /* the server thread takes no signal: Ctrl-C belongs to the interpreter */
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, &old);
    pthread_t th;
    pthread_attr_t at;
    pthread_attr_init(&at);
    pthread_attr_setdetachstate(&at, PTHREAD_CREATE_DETACHED);
    pthread_attr_setstacksize(&at, 1u << 20);
    pthread_mutex_lock(&S.lock);
    S.running = 1;
    pthread_mutex_unlock(&S.lock);
    int rc = pthread_create(&th, &at, server_main, NULL);
    pthread_attr_destroy(&at);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (rc) {
        pthread_mutex_lock(&S.lock);
        S.running = 0;
        pthread_mutex_unlock(&S.lock);
        snprintf(err, errlen, "cannot start the server thread");
        return -1;
    }
    return 0;
}

int view_server_running(void) { return S.running; }
int view_server_port(void) { return S.port; }
const char *view_server_url(void) { return S.url; }

static void wake(void)
{
    char one = 1;
    if (S.wake[1] >= 0 && write(S.wake[1], &one, 1) < 0) { /* full: a wake is pending */ }
}

/* Puts blob in *slot under the lock and lets the one it replaces go. */
static void set_blob(ViewBlob **slot, ViewBlob *blob)
{
    pthread_mutex_lock(&S.lock);
    ViewBlob *old = *slot;
    *slot = blob;
    pthread_mutex_unlock(&S.lock);
    view_blob_unref(old);
}

void view_server_set_full(ViewBlob *full) { set_blob(&S.full, full); }

void view_server_set_pose(ViewBlob *pose) { set_blob(&S.pose, pose); }

void view_server_event(int slot, const char *data)
{
    Event *e = malloc(sizeof *e);
    char *t = strdup(data);
    char *keep = slot >= 0 && slot < VIEW_NSLOTS ? strdup(data) : NULL;
    if (!e || !t) { free(e); free(t); free(keep); return; }
    e->text = t;
    e->next = NULL;
    pthread_mutex_lock(&S.lock);
    if (keep) { free(S.slots[slot]); S.slots[slot] = keep; }
    int queue = S.running;   /* before the server runs only the slots matter */
    if (queue) {
        if (!S.events_tail) S.events_tail = &S.events;
        *S.events_tail = e;
        S.events_tail = &e->next;
    }
    pthread_mutex_unlock(&S.lock);
    if (!queue) { free(e->text); free(e); return; }
    wake();
}

int view_server_request_fd(void) { return S.running ? S.reqpipe[0] : -1; }

int view_server_take(ViewRequest *r)
{
    int got = 0;
    pthread_mutex_lock(&S.lock);
    if (S.qlen) {
        *r = S.queue[S.qhead];
        S.qhead = (S.qhead + 1) % QUEUE_MAX;
        S.qlen--;
        got = 1;
    }
    int empty = S.qlen == 0;
    pthread_mutex_unlock(&S.lock);
    if (empty && S.reqpipe[0] >= 0) {
        char buf[256];
        while (read(S.reqpipe[0], buf, sizeof buf) > 0) {}
        /* a request queued between the check and the drain wrote after it, or is seen next time */
        pthread_mutex_lock(&S.lock);
        if (S.qlen) { char one = 1; if (write(S.reqpipe[1], &one, 1) < 0) {} }
        pthread_mutex_unlock(&S.lock);
    }
    return got;
}

void view_server_stats(long *accepted, long *answered)
{
    if (accepted) *accepted = S.accepted;
    if (answered) *answered = S.answered;
}
