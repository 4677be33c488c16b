/* http.c — the request parser of http.h. A request is accepted only when every line of its
 * head is well formed: method and target of visible ASCII, HTTP/1.0 or HTTP/1.1, header names
 * of token characters, no control characters in values. */
#include "view/http.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int lower(int c) { return c >= 'A' && c <= 'Z' ? c + 32 : c; }

static int name_is(const char *a, size_t n, const char *b)
{
    size_t k = strlen(b);
    if (n != k) return 0;
    for (size_t i = 0; i < n; i++)
        if (lower((unsigned char)a[i]) != lower((unsigned char)b[i])) return 0;
    return 1;
}

static int tchar(int c)
{
    if (c >= '0' && c <= '9') return 1;
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) return 1;
    return c && strchr("!#$%&'*+-.^_`|~", c) != NULL;
}

/* Copies value v[0..n) (trimmed of spaces and tabs) into out; 0 when too long. */
static int copy_value(const char *v, size_t n, char *out, size_t cap)
{
    while (n && (*v == ' ' || *v == '\t')) { v++; n--; }
    while (n && (v[n - 1] == ' ' || v[n - 1] == '\t')) n--;
    if (n >= cap) return 0;
    memcpy(out, v, n);
    out[n] = 0;
    return 1;
}

int http_query_param(const char *query, const char *name, char *out, size_t n)
{
    size_t k = strlen(name);
    const char *p = query;
    while (p && *p) {
        const char *end = strchr(p, '&');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        if (len > k && !strncmp(p, name, k) && p[k] == '=') {
            size_t vl = len - k - 1;
            if (vl >= n) vl = n - 1;
            memcpy(out, p + k + 1, vl);
            out[vl] = 0;
            return 1;
        }
        p = end ? end + 1 : NULL;
    }
    if (n) out[0] = 0;
    return 0;
}

int http_parse(const char *buf, size_t len, HttpRequest *r)
{
    memset(r, 0, sizeof *r);
    /* the end of the head: an empty line */
    size_t end = 0;
    int found = 0;
    for (size_t i = 0; i < len && i < HTTP_MAX_HEAD; i++) {
        if (buf[i] == 0) return HTTP_BAD;
        if (buf[i] == '\n' && ((i >= 1 && buf[i - 1] == '\n') || (i >= 2 && buf[i - 1] == '\r' && buf[i - 2] == '\n'))) {
            end = i + 1;
            found = 1;
            break;
        }
    }
    if (!found) return len >= HTTP_MAX_HEAD ? HTTP_HEAD_TOO_LARGE : HTTP_INCOMPLETE;
    r->head_len = end;
    /* the request line */
    const char *p = buf, *lim = buf + end;
    const char *eol = memchr(p, '\n', (size_t)(lim - p));
    size_t ll = (size_t)(eol - p);
    if (ll && p[ll - 1] == '\r') ll--;
    const char *sp1 = memchr(p, ' ', ll);
    if (!sp1 || sp1 == p) return HTTP_BAD;
    const char *sp2 = memchr(sp1 + 1, ' ', ll - (size_t)(sp1 + 1 - p));
    if (!sp2 || sp2 == sp1 + 1) return HTTP_BAD;
    size_t ml = (size_t)(sp1 - p), tl = (size_t)(sp2 - sp1 - 1), vl = ll - (size_t)(sp2 + 1 - p);
    for (size_t i = 0; i < ml; i++) if (!(p[i] >= 'A' && p[i] <= 'Z')) return HTTP_BAD;
    if (!(vl == 8 && (!memcmp(sp2 + 1, "HTTP/1.1", 8) || !memcmp(sp2 + 1, "HTTP/1.0", 8)))) return HTTP_BAD;
    const char *t = sp1 + 1;
    for (size_t i = 0; i < tl; i++) if ((unsigned char)t[i] <= ' ' || (unsigned char)t[i] >= 127) return HTTP_BAD;
    if (t[0] != '/') return HTTP_BAD;
    if (ml == 3 && !memcmp(p, "GET", 3)) r->method = HTTP_GET;
    else if (ml == 4 && !memcmp(p, "HEAD", 4)) r->method = HTTP_HEAD;
    else if (ml == 4 && !memcmp(p, "POST", 4)) r->method = HTTP_POST;
    else r->method = HTTP_OTHER;
    const char *q = memchr(t, '?', tl);
    size_t pl = q ? (size_t)(q - t) : tl;
    if (pl >= sizeof r->path) return HTTP_BAD;
    memcpy(r->path, t, pl);
    r->path[pl] = 0;
    if (q) {
        size_t ql = tl - pl - 1;
        if (ql >= sizeof r->query) return HTTP_BAD;
        memcpy(r->query, q + 1, ql);
        r->query[ql] = 0;
        http_query_param(r->query, "token", r->token, sizeof r->token);
    }
    /* headers */
    int has_length = 0;
    p = eol + 1;
    while (p < lim) {
        eol = memchr(p, '\n', (size_t)(lim - p));
        ll = (size_t)(eol - p);
        if (ll && p[ll - 1] == '\r') ll--;
        if (ll == 0) break;                     /* the blank line */
        const char *colon = memchr(p, ':', ll);
        if (!colon || colon == p) return HTTP_BAD;
        size_t nl = (size_t)(colon - p);
        for (size_t i = 0; i < nl; i++) if (!tchar((unsigned char)p[i])) return HTTP_BAD;
        const char *v = colon + 1;
        size_t vn = ll - nl - 1;
        for (size_t i = 0; i < vn; i++)
            if (((unsigned char)v[i] < ' ' && v[i] != '\t') || v[i] == 127) return HTTP_BAD;
        if (name_is(p, nl, "host")) {
            if (r->has_host) return HTTP_BAD;   /* two Host headers */
            if (!copy_value(v, vn, r->host, sizeof r->host)) return HTTP_BAD;
            r->has_host = 1;
        } else if (name_is(p, nl, "origin")) {
            if (!copy_value(v, vn, r->origin, sizeof r->origin)) return HTTP_BAD;
            r->has_origin = 1;
        } else if (name_is(p, nl, "content-length")) {
            char num[32];
            if (has_length || !copy_value(v, vn, num, sizeof num) || !num[0]) return HTTP_BAD;
            size_t n = 0;
            for (char *c = num; *c; c++) {
                if (*c < '0' || *c > '9') return HTTP_BAD;
                if (n > HTTP_MAX_BODY) return HTTP_TOO_LARGE;
                n = n * 10 + (size_t)(*c - '0');
            }
            if (n > HTTP_MAX_BODY) return HTTP_TOO_LARGE;
            r->body_len = n;
            has_length = 1;
        } else if (name_is(p, nl, "transfer-encoding")) {
            return HTTP_NOT_IMPLEMENTED;
        }
        p = eol + 1;
    }
    if (!r->has_host && !memcmp(sp2 + 1, "HTTP/1.1", 8)) return HTTP_BAD;   /* RFC 9112: 1.1 needs Host */
    if (len - end < r->body_len) return HTTP_INCOMPLETE;
    r->body = buf + end;
    return HTTP_OK;
}

static int host_port_ok(const char *s, int port)
{
    char want[16];
    snprintf(want, sizeof want, "%d", port);
    return !strcmp(s, want);
}

int http_host_ok(const char *host, int port)
{
    if (!strncmp(host, "127.0.0.1:", 10)) return host_port_ok(host + 10, port);
    if (!strncmp(host, "localhost:", 10)) return host_port_ok(host + 10, port);
    return 0;
}

int http_origin_ok(const char *origin, int port)
{
    if (strncmp(origin, "http://", 7)) return 0;
    return http_host_ok(origin + 7, port);
}

const char *http_reason(int status)
{
    switch (status) {
    case 200: return "OK";
    case 204: return "No Content";
    case 400: return "Bad Request";
    case 403: return "Forbidden";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 408: return "Request Timeout";
    case 413: return "Content Too Large";
    case 431: return "Request Header Fields Too Large";
    case 501: return "Not Implemented";
    case 503: return "Service Unavailable";
    }
    return "Error";
}
