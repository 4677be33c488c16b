/* server.h — the viewer's HTTP server: one thread, one poll(2) loop over non-blocking
 * sockets on 127.0.0.1 only, serving the embedded page, the published model and a stream of
 * Server-Sent Events. It never touches a Lisp value: the interpreter thread publishes
 * byte buffers (ViewBlob) under a mutex and takes the page's requests (picks, slider moves)
 * from a queue whose pipe it polls (waitio), so all Lisp work stays on its own thread.
 *
 * Security: every request needs the random token of the URL printed at start (403 without
 * it), a Host of 127.0.0.1:PORT or localhost:PORT (against DNS rebinding), and, when it
 * has an Origin, the same origin; state changes only by POST. Limits: heads of 16 KiB (431),
 * bodies of 64 KiB, 10 s to send a request, 512 connections; every socket is non-blocking,
 * so a slow or vanished client never holds up another. */
#ifndef DESSIN_VIEW_SERVER_H
#define DESSIN_VIEW_SERVER_H

#include <stddef.h>

/* An immutable reference-counted byte buffer shared by the publisher and the connections
 * sending it. */
typedef struct ViewBlob ViewBlob;
ViewBlob *view_blob_new(size_t len);          /* one reference; NULL when out of memory */
unsigned char *view_blob_data(ViewBlob *b);
size_t view_blob_len(const ViewBlob *b);
void view_blob_unref(ViewBlob *b);            /* NULL is ignored */

/* Starts the server on PORT or the next free one of the 100 after it. Returns 0 (the port
 * and the URL with its token then known), or -1 with a message in err. */
int view_server_start(int port, char *err, size_t errlen);
int view_server_running(void);
int view_server_port(void);
const char *view_server_url(void);           /* http://127.0.0.1:PORT/?token=... */

/* Replaces what /data (the whole model) and /pos (positions after a pose) serve; takes the
 * references (NULL: nothing there). */
void view_server_set_full(ViewBlob *full);
void view_server_set_pose(ViewBlob *pose);

/* Sends the Server-Sent Event DATA (one line of JSON) to every open page. A SLOT >= 0 keeps
 * it as the latest of its kind, sent to pages that connect later (VIEW_SLOT_SCENE: the
 * model's version, VIEW_SLOT_BANNER: the error banner). */
enum { VIEW_SLOT_NONE = -1, VIEW_SLOT_SCENE, VIEW_SLOT_BANNER, VIEW_NSLOTS };
void view_server_event(int slot, const char *data);

/* The page's requests for the interpreter. */
enum { VIEW_REQ_PICK = 1, VIEW_REQ_POSE };
typedef struct ViewRequest {
    int kind;
    char body[512];     /* the POST body, NUL-terminated */
} ViewRequest;
/* The descriptor that is readable while requests wait (for waitio_set_source), or -1. */
int view_server_request_fd(void);
/* Takes the oldest request: 1, or 0 when there is none (and the pipe is drained). */
int view_server_take(ViewRequest *r);

/* Counters for tests: connections accepted, requests answered. */
void view_server_stats(long *accepted, long *answered);

#endif
