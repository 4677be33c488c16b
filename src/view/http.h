/* http.h — the viewer's HTTP/1.x request parser: one request head (and its body, when it
 * has a Content-Length) out of the bytes a connection has sent so far. Plain C over a
 * buffer; no sockets here, so the unit tests feed it whatever bytes they like.
 *
 * Limits: the head (request line and headers) at most HTTP_MAX_HEAD bytes, a body at most
 * HTTP_MAX_BODY bytes; no chunked bodies. Lines end in CRLF or a bare LF. */
#ifndef DESSIN_VIEW_HTTP_H
#define DESSIN_VIEW_HTTP_H

#include <stddef.h>

#define HTTP_MAX_HEAD 16384
#define HTTP_MAX_BODY 65536

enum {
    HTTP_INCOMPLETE = 0,   /* need more bytes */
    HTTP_OK = 200,         /* a whole request: see HttpRequest */
    HTTP_BAD = 400,        /* malformed: answer 400 and close */
    HTTP_TOO_LARGE = 413,  /* a body over the limit */
    HTTP_HEAD_TOO_LARGE = 431,
    HTTP_NOT_IMPLEMENTED = 501   /* Transfer-Encoding */
};

enum { HTTP_GET = 1, HTTP_HEAD, HTTP_POST, HTTP_OTHER };

typedef struct HttpRequest {
    int method;                 /* HTTP_GET ... */
    char path[256];             /* the target's path, without the query, undecoded */
    char token[80];             /* the query's token=... value, "" when absent */
    char query[512];            /* the whole query (after '?'), "" when absent */
    char host[256];             /* the Host header, "" when absent */
    char origin[256];           /* the Origin header, "" when absent */
    int has_host, has_origin;
    size_t head_len;            /* bytes of the head, up to and including the blank line */
    size_t body_len;            /* Content-Length (0 when absent) */
    const char *body;           /* into the buffer, body_len bytes */
} HttpRequest;

/* Parses the request at the start of buf[0..len). Returns HTTP_INCOMPLETE, HTTP_OK (the
 * request is in *r; head_len + body_len bytes are used), or an error status. */
int http_parse(const char *buf, size_t len, HttpRequest *r);

/* The value of query parameter NAME (undecoded) copied into out (at most n-1 bytes);
 * returns 1 when present. */
int http_query_param(const char *query, const char *name, char *out, size_t n);

/* 1 when HOST is 127.0.0.1:PORT or localhost:PORT (as the address bar sends them). */
int http_host_ok(const char *host, int port);
/* 1 when ORIGIN is http://127.0.0.1:PORT or http://localhost:PORT. */
int http_origin_ok(const char *origin, int port);

/* The reason phrase of a status code. */
const char *http_reason(int status);

#endif
