/* The viewer's request parser (view/http.h): whole requests, requests in pieces, bodies,
 * every kind of malformed head, the size limits, the Host and Origin rules. */
#include "check.h"
#include "view/http.h"
#include <stdlib.h>

static int parse(const char *s, HttpRequest *r) { return http_parse(s, strlen(s), r); }

int main(void)
{
    HttpRequest r;
    const char *get = "GET /data?v=3&token=abc HTTP/1.1\r\nHost: 127.0.0.1:7345\r\nOrigin: http://localhost:7345\r\n\r\n";
    CHECK_INT("http: a whole GET", HTTP_OK, parse(get, &r));
    CHECK_INT("http: GET method", HTTP_GET, r.method);
    CHECK_STR("http: the path without the query", "/data", r.path);
    CHECK_STR("http: the token", "abc", r.token);
    CHECK_STR("http: the query", "v=3&token=abc", r.query);
    CHECK_STR("http: the Host", "127.0.0.1:7345", r.host);
    CHECK_STR("http: the Origin", "http://localhost:7345", r.origin);
    CHECK_INT("http: the head's length", (long long)strlen(get), (long long)r.head_len);
    /* every prefix is incomplete */
    int inc = 1;
    for (size_t n = 0; n < strlen(get); n++)
        if (http_parse(get, n, &r) != HTTP_INCOMPLETE) inc = 0;
    CHECK("http: every prefix of a request is incomplete", inc);
    CHECK_INT("http: bare LF lines", HTTP_OK, parse("GET / HTTP/1.0\nHost: a\n\n", &r));
    CHECK_INT("http: HTTP/1.0 without Host", HTTP_OK, parse("GET / HTTP/1.0\r\n\r\n", &r));
    CHECK_INT("http: HTTP/1.1 needs Host", HTTP_BAD, parse("GET / HTTP/1.1\r\n\r\n", &r));
    CHECK_INT("http: two Hosts", HTTP_BAD, parse("GET / HTTP/1.1\r\nHost: a\r\nHost: b\r\n\r\n", &r));

    const char *post = "POST /pose?token=t HTTP/1.1\r\nHost: h\r\nContent-Length: 7\r\n\r\n0 1 2 3";
    CHECK_INT("http: a POST with its body", HTTP_OK, parse(post, &r));
    CHECK_INT("http: POST method", HTTP_POST, r.method);
    CHECK_INT("http: body length", 7, (long long)r.body_len);
    CHECK("http: the body", r.body && !memcmp(r.body, "0 1 2 3", 7));
    CHECK_INT("http: a body not all there", HTTP_INCOMPLETE, http_parse(post, strlen(post) - 1, &r));
    CHECK_INT("http: a body over the limit", HTTP_TOO_LARGE, parse("POST / HTTP/1.1\r\nHost: h\r\nContent-Length: 999999\r\n\r\n", &r));
    CHECK_INT("http: a huge Content-Length", HTTP_TOO_LARGE, parse("POST / HTTP/1.1\r\nHost: h\r\nContent-Length: 99999999999999999999999\r\n\r\n", &r));
    CHECK_INT("http: a bad Content-Length", HTTP_BAD, parse("POST / HTTP/1.1\r\nHost: h\r\nContent-Length: 1x\r\n\r\n", &r));
    CHECK_INT("http: two Content-Lengths", HTTP_BAD, parse("POST / HTTP/1.1\r\nHost: h\r\nContent-Length: 1\r\nContent-Length: 1\r\n\r\nx", &r));
    CHECK_INT("http: chunked is not implemented", HTTP_NOT_IMPLEMENTED, parse("POST / HTTP/1.1\r\nHost: h\r\nTransfer-Encoding: chunked\r\n\r\n", &r));

    static const char *const bad[] = {
        "\r\n\r\n", "GET\r\n\r\n", "GET /\r\n\r\n", "GET / HTTP/2.0\r\n\r\n", "get / HTTP/1.0\r\n\r\n",
        "GET  / HTTP/1.0\r\n\r\n", "GET x HTTP/1.0\r\n\r\n", "GET /\x7f HTTP/1.0\r\n\r\n",
        "GET / HTTP/1.0\r\nNoColon\r\n\r\n", "GET / HTTP/1.0\r\n: empty\r\n\r\n",
        "GET / HTTP/1.0\r\nBad Name: x\r\n\r\n", "GET / HTTP/1.0\r\nX: a\001b\r\n\r\n",
    };
    int allbad = 1;
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        if (parse(bad[i], &r) != HTTP_BAD) { allbad = 0; printf("# not refused: case %zu\n", i); }
    CHECK("http: malformed heads are 400", allbad);
    CHECK_INT("http: a NUL byte", HTTP_BAD, http_parse("GET /\0 HTTP/1.0\r\n\r\n", 20, &r));
    CHECK_INT("http: another method is parsed", HTTP_OK, parse("DELETE / HTTP/1.0\r\n\r\n", &r));
    CHECK_INT("http: ... as OTHER", HTTP_OTHER, r.method);

    /* the size limit of the head */
    size_t n = HTTP_MAX_HEAD + 100;
    char *big = malloc(n + 1);
    memcpy(big, "GET / HTTP/1.1\r\nHost: h\r\nX: ", 28);
    memset(big + 28, 'a', n - 28);
    big[n] = 0;
    CHECK_INT("http: a head past 16 KiB", HTTP_HEAD_TOO_LARGE, http_parse(big, n, &r));
    CHECK_INT("http: a long head still coming", HTTP_INCOMPLETE, http_parse(big, 9000, &r));
    free(big);

    char v[16];
    CHECK("http: a query parameter", http_query_param("a=1&bb=22&c", "bb", v, sizeof v) && !strcmp(v, "22"));
    CHECK("http: a missing parameter", !http_query_param("a=1&bb=22", "b", v, sizeof v) && !v[0]);

    CHECK("http: Host 127.0.0.1:PORT", http_host_ok("127.0.0.1:7345", 7345));
    CHECK("http: Host localhost:PORT", http_host_ok("localhost:7345", 7345));
    CHECK("http: Host of another port", !http_host_ok("127.0.0.1:7346", 7345));
    CHECK("http: Host without port", !http_host_ok("127.0.0.1", 7345));
    CHECK("http: Host of a rebinding name", !http_host_ok("evil.example:7345", 7345));
    CHECK("http: Host with a trailing part", !http_host_ok("localhost:7345.evil", 7345));
    CHECK("http: Host as a suffix", !http_host_ok("127.0.0.1:73450", 7345));
    CHECK("http: Origin of the page", http_origin_ok("http://127.0.0.1:7345", 7345));
    CHECK("http: another Origin", !http_origin_ok("http://evil.example", 7345));
    CHECK("http: https Origin", !http_origin_ok("https://127.0.0.1:7345", 7345));
    CHECK_STR("http: reason of 431", "Request Header Fields Too Large", http_reason(431));
    return check_status();
}
