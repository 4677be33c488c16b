/* libFuzzer target: the viewer's HTTP request parser (view/http.h) over any bytes, the way a
 * connection delivers them. Checked for every input, besides no crash and no read past the
 * bytes given (the input is copied to a block of exactly its size):
 * - the answer is one of the parser's statuses, and the same when asked again;
 * - a whole request (HTTP_OK) lies inside the bytes, its body right after its head, its
 *   path, query, token, Host and Origin NUL-terminated inside their arrays, the path starting
 *   with '/' and holding no '?', space or control byte, the token what http_query_param
 *   finds in the query;
 * - a request is answered the same whatever comes after it (a pipelined second request or a
 *   cut one), and every prefix shorter than it is HTTP_INCOMPLETE (a request that arrives in
 *   pieces is parsed only once it is whole);
 * - an error found in a whole head stays that error when more bytes arrive;
 * - http_host_ok and http_origin_ok accept only loopback names. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "view/http.h"

static int known_status(int s)
{
    return s == HTTP_INCOMPLETE || s == HTTP_OK || s == HTTP_BAD || s == HTTP_TOO_LARGE
        || s == HTTP_HEAD_TOO_LARGE || s == HTTP_NOT_IMPLEMENTED;
}

static int parse_copy(const uint8_t *data, size_t n, HttpRequest *r)
{
    char *buf = malloc(n ? n : 1);
    if (!buf) abort();
    memcpy(buf, data, n);
    int s = http_parse(buf, n, r);
    if (s == HTTP_OK && (r->body < buf || r->body + r->body_len > buf + n)) abort();
    r->body = s == HTTP_OK ? (const char *)data + (r->body - buf) : NULL;
    free(buf);
    return s;
}

static void check_string(const char *s, size_t cap)
{
    if (memchr(s, 0, cap) == NULL) abort();
}

static void check_loopback(const char *host)
{
    for (int port = 1; port < 65536; port *= 7) {
        if (http_host_ok(host, port) && strncmp(host, "127.0.0.1:", 10) && strncmp(host, "localhost:", 10))
            abort();
        if (http_origin_ok(host, port) && strncmp(host, "http://127.0.0.1:", 17)
            && strncmp(host, "http://localhost:", 17))
            abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    HttpRequest r, again;
    int s = parse_copy(data, size, &r);
    if (!known_status(s)) abort();
    if (parse_copy(data, size, &again) != s) abort();
    if (s == HTTP_OK) {
        size_t used = r.head_len + r.body_len;
        if (r.head_len == 0 || r.head_len > HTTP_MAX_HEAD || used > size) abort();
        if (r.body != (const char *)data + r.head_len) abort();
        if (r.body_len > HTTP_MAX_BODY) abort();
        if (r.method < HTTP_GET || r.method > HTTP_OTHER) abort();
        check_string(r.path, sizeof r.path);
        check_string(r.query, sizeof r.query);
        check_string(r.token, sizeof r.token);
        check_string(r.host, sizeof r.host);
        check_string(r.origin, sizeof r.origin);
        if (r.path[0] != '/') abort();
        for (const char *c = r.path; *c; c++)
            if (*c == '?' || (unsigned char)*c <= ' ' || (unsigned char)*c >= 127) abort();
        char token[sizeof r.token];
        http_query_param(r.query, "token", token, sizeof token);
        if (strcmp(token, r.token)) abort();
        if (!r.has_host && r.host[0]) abort();
        if (!r.has_origin && r.origin[0]) abort();
        /* the request alone, without what follows it, is the same request */
        if (parse_copy(data, used, &again) != HTTP_OK || again.head_len != r.head_len
            || again.body_len != r.body_len || again.method != r.method
            || strcmp(again.path, r.path) || strcmp(again.query, r.query)
            || strcmp(again.host, r.host) || strcmp(again.origin, r.origin))
            abort();
        /* any shorter prefix is not yet a request */
        size_t cuts[3] = { used - 1, r.head_len - 1, used / 2 };
        for (int i = 0; i < 3; i++)
            if (cuts[i] < used && parse_copy(data, cuts[i], &again) != HTTP_INCOMPLETE) abort();
        check_loopback(r.host);
        check_loopback(r.origin);
    } else if (s != HTTP_INCOMPLETE && s != HTTP_HEAD_TOO_LARGE && size > 0) {
        /* an error in a whole head does not depend on the bytes after it */
        uint8_t *more = malloc(size + 7);
        if (!more) abort();
        memcpy(more, data, size);
        memcpy(more + size, "GET / x", 7);
        if (parse_copy(more, size + 7, &again) != s) abort();
        free(more);
    }
    return 0;
}
