/* lineedit.c — the line editor (see lineedit.h). One line is edited at a time in raw mode
 * (no echo, no canonical input, no signals: Ctrl-C arrives as a byte); the terminal is put
 * back as it was before the line is returned, so a running evaluation gets Ctrl-C as
 * SIGINT. The line is drawn on one terminal row, scrolled sideways when longer than the
 * row. Widths count UTF-8 characters, one column each. */
#define _DEFAULT_SOURCE 1   /* TIOCGWINSZ */
#include "base/lineedit.h"
#include "base/waitio.h"
#include "base/interrupt.h"
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#define ESC_WAIT_MS 100      /* the rest of an escape sequence comes within this */
#define FLASH_MS 350         /* how long a ")" shows its "(" */

/* ---- growing byte buffers ---- */
typedef struct { char *p; size_t n, cap; } Buf;

static int buf_reserve(Buf *b, size_t extra)
{
    if (b->n + extra + 1 <= b->cap) return 0;
    size_t cap = b->cap ? b->cap : 128;
    while (cap < b->n + extra + 1) cap *= 2;
    char *p = realloc(b->p, cap);
    if (!p) return -1;
    b->p = p;
    b->cap = cap;
    return 0;
}
static void buf_add(Buf *b, const char *s, size_t n)
{
    if (buf_reserve(b, n)) return;
    memcpy(b->p + b->n, s, n);
    b->n += n;
    b->p[b->n] = 0;
}
static void buf_str(Buf *b, const char *s) { buf_add(b, s, strlen(s)); }

static void write_all(const char *s, size_t n)
{
    while (n > 0) {
        ssize_t k = write(1, s, n);
        if (k < 0) { if (errno == EINTR) continue; return; }
        s += k;
        n -= (size_t)k;
    }
}

/* ---- terminal ---- */
static struct termios saved_tio;
static int raw_on, atexit_set;

static void raw_off(void)
{
    if (raw_on) {
        tcsetattr(0, TCSANOW, &saved_tio);
        raw_on = 0;
    }
}

static int raw_begin(void)
{
    if (tcgetattr(0, &saved_tio) < 0) return -1;
    if (!atexit_set) { atexit(raw_off); atexit_set = 1; }
    struct termios t = saved_tio;
    t.c_iflag &= (tcflag_t)~(BRKINT | ICRNL | INPCK | ISTRIP | IXON);
    t.c_cflag |= CS8;
    t.c_lflag &= (tcflag_t)~(ECHO | ICANON | IEXTEN | ISIG);
    t.c_cc[VMIN] = 1;
    t.c_cc[VTIME] = 0;
    if (tcsetattr(0, TCSANOW, &t) < 0) return -1;
    raw_on = 1;
    return 0;
}

static int columns(void)
{
    struct winsize ws;
    if (ioctl(1, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
    const char *c = getenv("COLUMNS");
    int n = c ? atoi(c) : 0;
    return n > 0 ? n : 80;
}

int lineedit_usable(void)
{
    const char *term = getenv("TERM");
    return isatty(0) && isatty(1) && term && term[0] && strcmp(term, "dumb") != 0;
}

/* ---- keys ---- */
enum {
    K_EOF = -1, K_ERROR = -2, K_INTR = -3, K_TIMEOUT = -4,
    K_UP = 1000, K_DOWN, K_LEFT, K_RIGHT, K_HOME, K_END, K_DELETE, K_WORD_LEFT, K_WORD_RIGHT,
    K_KILL_WORD, K_KILL_WORD_BACK, K_IGNORED
};

/* One byte; K_TIMEOUT after timeout_ms (< 0: none), K_INTR on SIGINT, K_EOF, K_ERROR. */
static int get_byte(int timeout_ms)
{
    for (;;) {
        int r = waitio_readable(0, timeout_ms);
        if (r == 0) return K_TIMEOUT;
        if (r < 0) {
            if (errno == EINTR) {
                if (interrupt_pending()) return K_INTR;
                continue;
            }
            return K_ERROR;
        }
        unsigned char c;
        ssize_t n = read(0, &c, 1);
        if (n == 1) return c;
        if (n == 0) return K_EOF;
        if (errno == EINTR) { if (interrupt_pending()) return K_INTR; continue; }
        if (errno == EAGAIN) continue;
        return K_ERROR;
    }
}

/* After ESC: the rest of the sequence, read whole. */
static int escape_key(void)
{
    int c = get_byte(ESC_WAIT_MS);
    if (c < 0) return c == K_TIMEOUT ? K_IGNORED : c;
    if (c == '[') {
        /* CSI: parameter bytes 0x30-0x3F, intermediates 0x20-0x2F, one final 0x40-0x7E */
        char par[32];
        size_t n = 0;
        for (;;) {
            int b = get_byte(ESC_WAIT_MS);
            if (b < 0) return b == K_TIMEOUT ? K_IGNORED : b;
            if (b >= 0x40 && b <= 0x7e) {
                par[n] = 0;
                int mod = strstr(par, ";5") || strstr(par, ";3");   /* Ctrl- or Alt- */
                switch (b) {
                case 'A': return K_UP;
                case 'B': return K_DOWN;
                case 'C': return mod ? K_WORD_RIGHT : K_RIGHT;
                case 'D': return mod ? K_WORD_LEFT : K_LEFT;
                case 'H': return K_HOME;
                case 'F': return K_END;
                case '~':
                    if (!strcmp(par, "1") || !strcmp(par, "7")) return K_HOME;
                    if (!strcmp(par, "4") || !strcmp(par, "8")) return K_END;
                    if (!strcmp(par, "3")) return K_DELETE;
                    return K_IGNORED;
                default: return K_IGNORED;
                }
            }
            if (b < 0x20 || b > 0x3f) {
                if (b == 0x1b || b < 0x20) return K_IGNORED;   /* a broken sequence: dropped */
            }
            if (n + 1 < sizeof par) par[n++] = (char)b;
        }
    }
    if (c == 'O') {
        int b = get_byte(ESC_WAIT_MS);
        if (b < 0) return b == K_TIMEOUT ? K_IGNORED : b;
        switch (b) {
        case 'A': return K_UP;
        case 'B': return K_DOWN;
        case 'C': return K_RIGHT;
        case 'D': return K_LEFT;
        case 'H': return K_HOME;
        case 'F': return K_END;
        default: return K_IGNORED;
        }
    }
    switch (c) {
    case 'b': case 'B': return K_WORD_LEFT;
    case 'f': case 'F': return K_WORD_RIGHT;
    case 'd': case 'D': return K_KILL_WORD;
    case 127: case 8: return K_KILL_WORD_BACK;
    default: return K_IGNORED;   /* Alt- and any other key: nothing */
    }
}

static int read_key(void)
{
    int c = get_byte(-1);
    if (c == 0x1b) return escape_key();
    return c;
}

/* ---- history ---- */
static char **hist;
static int hist_n;
static char *hist_path;

static void hist_push(const char *line)
{
    char *d = strdup(line);
    if (!d) return;
    if (hist_n == LINEEDIT_HISTORY_MAX) {
        free(hist[0]);
        memmove(hist, hist + 1, (size_t)(hist_n - 1) * sizeof *hist);
        hist_n--;
    }
    if (!hist) {
        hist = calloc(LINEEDIT_HISTORY_MAX, sizeof *hist);
        if (!hist) { free(d); return; }
    }
    hist[hist_n++] = d;
}

void lineedit_history_load(const char *path)
{
    free(hist_path);
    hist_path = path ? strdup(path) : NULL;
    if (!path) return;
    FILE *f = fopen(path, "r");
    if (!f) return;
    char line[4096];
    int lines = 0;
    while (fgets(line, sizeof line, f)) {
        size_t n = strlen(line);
        while (n && (line[n - 1] == '\n' || line[n - 1] == '\r')) line[--n] = 0;
        if (n) { hist_push(line); lines++; }
    }
    fclose(f);
    /* the file keeps growing by appends; past twice the limit it is cut to the limit */
    if (lines > 2 * LINEEDIT_HISTORY_MAX) {
        Buf tmp = {0};
        buf_str(&tmp, path);
        buf_str(&tmp, ".tmp");
        FILE *w = tmp.p ? fopen(tmp.p, "w") : NULL;
        int ok = w != NULL;
        for (int i = 0; ok && i < hist_n; i++) ok = fprintf(w, "%s\n", hist[i]) >= 0;
        if (w && fclose(w) != 0) ok = 0;
        if (ok) rename(tmp.p, path);
        else if (tmp.p) remove(tmp.p);
        free(tmp.p);
    }
}

void lineedit_history_add(const char *line)
{
    const char *s = line;
    while (*s == ' ' || *s == '\t') s++;
    if (!*s || strchr(line, '\n')) return;
    if (hist_n && !strcmp(hist[hist_n - 1], line)) return;
    hist_push(line);
    if (hist_path) {
        FILE *f = fopen(hist_path, "a");
        if (f) {
            fprintf(f, "%s\n", line);
            fclose(f);
        }
    }
}

/* ---- the line ---- */
typedef struct {
    const char *prompt;
    Buf b;            /* the text */
    size_t pos;       /* the cursor, a byte offset at a character's start */
    int hidx;         /* the history entry shown; hist_n: the line being written */
    char *fresh;      /* the line being written, while history is shown */
} Line;

static Buf killbuf;
static LineeditComplete complete_fn;

void lineedit_set_completion(LineeditComplete fn) { complete_fn = fn; }

static int cont(char c) { return ((unsigned char)c & 0xc0) == 0x80; }
static size_t width(const char *s, size_t n)
{
    size_t w = 0;
    for (size_t i = 0; i < n; i++) if (!cont(s[i])) w++;
    return w;
}
static size_t prev_char(const Line *l, size_t i) { if (i == 0) return 0; do i--; while (i > 0 && cont(l->b.p[i])); return i; }
static size_t next_char(const Line *l, size_t i) { if (i >= l->b.n) return l->b.n; do i++; while (i < l->b.n && cont(l->b.p[i])); return i; }

/* Draws the prompt and the line with the cursor at byte CUR; the prompt stands for
 * itself unless SHOWN gives another head (the search's). */
static void draw(const Line *l, const char *head, size_t cur)
{
    const char *text = l->b.p ? l->b.p : "";
    size_t n = l->b.n;
    int cols = columns();
    size_t hw = width(head, strlen(head));
    size_t avail = cols > (int)hw + 1 ? (size_t)cols - hw - 1 : 1;
    size_t start = 0;
    while (width(text + start, cur - start) >= avail && start < cur) {
        start++;
        while (start < cur && cont(text[start])) start++;
    }
    size_t end = start;
    while (end < n) {
        size_t e2 = end + 1;
        while (e2 < n && cont(text[e2])) e2++;
        if (width(text + start, e2 - start) > avail) break;
        end = e2;
    }
    Buf o = {0};
    buf_str(&o, "\r");
    buf_str(&o, head);
    buf_add(&o, text + start, end - start);
    buf_str(&o, "\x1b[0K\r");
    size_t col = hw + width(text + start, cur - start);
    if (col > 0) {
        char mv[32];
        snprintf(mv, sizeof mv, "\x1b[%zuC", col);
        buf_str(&o, mv);
    }
    write_all(o.p ? o.p : "", o.n);
    free(o.p);
}

static void refresh(const Line *l) { draw(l, l->prompt, l->pos); }

static void insert(Line *l, const char *s, size_t n)
{
    if (buf_reserve(&l->b, n)) return;
    memmove(l->b.p + l->pos + n, l->b.p + l->pos, l->b.n - l->pos);
    memcpy(l->b.p + l->pos, s, n);
    l->b.n += n;
    l->b.p[l->b.n] = 0;
    l->pos += n;
}

/* Removes [a, b); KILL: into the kill buffer. */
static void cut(Line *l, size_t a, size_t b, int kill)
{
    if (b <= a) return;
    if (kill) {
        killbuf.n = 0;
        buf_add(&killbuf, l->b.p + a, b - a);
    }
    memmove(l->b.p + a, l->b.p + b, l->b.n - b);
    l->b.n -= b - a;
    l->b.p[l->b.n] = 0;
    if (l->pos > b) l->pos -= b - a;
    else if (l->pos > a) l->pos = a;
}

static void set_text(Line *l, const char *s)
{
    l->b.n = 0;
    buf_str(&l->b, s);
    if (!l->b.p) buf_reserve(&l->b, 1), l->b.p[0] = 0;
    l->pos = l->b.n;
}

/* Lisp symbol characters: a word for Alt-B/F, a name for Tab */
static int word_char(char c)
{
    return !(c == ' ' || c == '\t' || c == '(' || c == ')' || c == '\'' || c == '`' || c == ',' ||
             c == '"' || c == ';' || c == '\0');
}

static size_t word_left(const Line *l, size_t i)
{
    while (i > 0 && !word_char(l->b.p[i - 1])) i--;
    while (i > 0 && word_char(l->b.p[i - 1])) i--;
    return i;
}
static size_t word_right(const Line *l, size_t i)
{
    while (i < l->b.n && !word_char(l->b.p[i])) i++;
    while (i < l->b.n && word_char(l->b.p[i])) i++;
    return i;
}

/* The rows shown above the line, prompts included, that a ")" may match into (see
 * lineedit_set_above). */
static Buf above;

void lineedit_set_above(const char *rows)
{
    above.n = 0;
    if (rows) buf_str(&above, rows);
}

/* The "(" that the ")" at byte AT of S closes, skipping strings, character names and
 * comments; -1 when it is not in S. */
static long matching_open(const char *s, size_t at)
{
    size_t *stack = malloc((at + 1) * sizeof *stack);
    if (!stack) return -1;
    size_t depth = 0;
    long found = -1;
    for (size_t i = 0; i <= at; i++) {
        char c = s[i];
        if (c == '"') {
            for (i++; i < at && s[i] != '"'; i++) if (s[i] == '\\') i++;
            continue;
        }
        if (c == ';') { while (i < at && s[i] != '\n') i++; continue; }
        if (c == '#' && i + 1 < at && s[i + 1] == '\\') { i += 2; continue; }
        if (c == '\\') { i++; continue; }
        if (c == '(') stack[depth++] = i;
        else if (c == ')') {
            if (i == at) { found = depth ? (long)stack[depth - 1] : -1; break; }
            if (depth) depth--;
        }
    }
    free(stack);
    return found;
}

/* Shows the "(" of the ")" just typed for a moment: on this line by drawing the cursor
 * there; on a row above (an earlier line of the form) by moving the cursor up to it, when
 * every row from there down fits the terminal, so that rows and columns are as shown. */
static void flash(Line *l)
{
    size_t na = above.n;
    Buf all = {0};
    if (na) buf_add(&all, above.p, na);
    buf_add(&all, l->b.p, l->b.n);
    if (!all.p) return;
    long m = matching_open(all.p, na + l->pos - 1);
    if (m >= 0 && (size_t)m >= na) {
        draw(l, l->prompt, (size_t)m - na);
        waitio_readable(0, FLASH_MS);     /* a key typed meanwhile ends the flash */
        refresh(l);
    } else if (m >= 0) {
        size_t cols = (size_t)columns(), rs = (size_t)m, up = 0;
        while (rs > 0 && all.p[rs - 1] != '\n') rs--;
        int fits = 1;
        for (size_t i = rs, w = 0; i < na; i++) {
            if (all.p[i] == '\n') { up += i > (size_t)m; w = 0; continue; }
            if (!cont(all.p[i]) && ++w >= cols) fits = 0;
        }
        if (width(l->prompt, strlen(l->prompt)) + width(l->b.p, l->b.n) >= cols) fits = 0;
        if (fits) {
            char mv[64];
            size_t col = width(all.p + rs, (size_t)m - rs);
            int k = col ? snprintf(mv, sizeof mv, "\x1b[%zuA\r\x1b[%zuC", up, col)
                        : snprintf(mv, sizeof mv, "\x1b[%zuA\r", up);
            write_all(mv, (size_t)k);
            waitio_readable(0, FLASH_MS);
            k = snprintf(mv, sizeof mv, "\x1b[%zuB", up);
            write_all(mv, (size_t)k);
            refresh(l);
        }
    }
    free(all.p);
}

static void history_show(Line *l, int to)
{
    if (to < 0 || to > hist_n || to == l->hidx) return;
    if (l->hidx == hist_n) { free(l->fresh); l->fresh = strdup(l->b.p ? l->b.p : ""); }
    l->hidx = to;
    set_text(l, to == hist_n ? (l->fresh ? l->fresh : "") : hist[to]);
    refresh(l);
}

/* ---- completion ---- */
typedef struct { char **v; int n, cap; } Names;

static void add_name(void *ctx, const char *name)
{
    Names *c = ctx;
    if (c->n == c->cap) {
        int cap = c->cap ? c->cap * 2 : 64;
        char **v = realloc(c->v, (size_t)cap * sizeof *v);
        if (!v) return;
        c->v = v;
        c->cap = cap;
    }
    char *d = strdup(name);
    if (d) c->v[c->n++] = d;
}

static int cmp_names(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

static void complete(Line *l, int *listed)
{
    if (!complete_fn) return;
    size_t start = l->pos;
    while (start > 0 && word_char(l->b.p[start - 1])) start--;
    if (start == l->pos) return;
    size_t plen = l->pos - start;
    Names c = {0};
    complete_fn(l->b.p + start, plen, add_name, &c);
    if (c.n == 0) { free(c.v); return; }
    qsort(c.v, (size_t)c.n, sizeof *c.v, cmp_names);
    int u = 0;
    for (int i = 0; i < c.n; i++) {
        if (u && !strcmp(c.v[u - 1], c.v[i])) { free(c.v[i]); continue; }
        c.v[u++] = c.v[i];
    }
    c.n = u;
    /* the case typed: lower case unless the prefix holds an upper-case letter */
    int upper = 0;
    for (size_t i = start; i < l->pos; i++) if (l->b.p[i] >= 'A' && l->b.p[i] <= 'Z') upper = 1;
    size_t common = strlen(c.v[0]);
    for (int i = 1; i < c.n; i++) {
        size_t k = 0;
        while (k < common && c.v[i][k] == c.v[0][k]) k++;
        common = k;
    }
    if (common > plen || (c.n == 1 && common >= plen)) {
        Buf t = {0};
        for (size_t i = 0; i < common; i++) {
            char ch = c.v[0][i];
            if (!upper && ch >= 'A' && ch <= 'Z') ch = (char)(ch + 32);
            buf_add(&t, &ch, 1);
        }
        cut(l, start, l->pos, 0);
        if (t.p) insert(l, t.p, t.n);
        free(t.p);
        refresh(l);
    } else if (c.n > 1 && !*listed) {
        /* the names in columns under the line, then the line again */
        size_t w = 0;
        for (int i = 0; i < c.n; i++) if (strlen(c.v[i]) > w) w = strlen(c.v[i]);
        w += 2;
        int cols = columns();
        int per = (size_t)cols > w ? (int)((size_t)cols / w) : 1;
        int shown = c.n > 200 ? 200 : c.n;
        Buf o = {0};
        buf_str(&o, "\r\n");
        for (int i = 0; i < shown; i++) {
            size_t k = strlen(c.v[i]);
            for (size_t j = 0; j < k; j++) {
                char ch = c.v[i][j];
                if (!upper && ch >= 'A' && ch <= 'Z') ch = (char)(ch + 32);
                buf_add(&o, &ch, 1);
            }
            if ((i + 1) % per == 0 || i + 1 == shown) buf_str(&o, "\r\n");
            else for (size_t j = k; j < w; j++) buf_add(&o, " ", 1);
        }
        if (shown < c.n) {
            char more[64];
            snprintf(more, sizeof more, "... and %d more\r\n", c.n - shown);
            buf_str(&o, more);
        }
        write_all(o.p ? o.p : "", o.n);
        free(o.p);
        *listed = 1;
        refresh(l);
    }
    for (int i = 0; i < c.n; i++) free(c.v[i]);
    free(c.v);
}

/* ---- Ctrl-R ---- */
static const char *find_in(const char *hay, const char *needle) { return needle[0] ? strstr(hay, needle) : hay; }

/* The incremental search. Returns the key that ended it for the main loop to act on, or
 * 0 when it was cancelled or ended by itself; *accept is set when Enter took the match. */
static int search(Line *l, int *accept)
{
    Buf q = {0};
    buf_reserve(&q, 1);
    q.p[0] = 0;
    char *orig = strdup(l->b.p ? l->b.p : "");
    int idx = hist_n;          /* the entry matched; hist_n: none yet */
    int failed = 0;
    int result = 0;
    size_t mpos = 0;
    for (;;) {
        Buf head = {0};
        buf_str(&head, failed ? "(failed reverse-i-search)`" : "(reverse-i-search)`");
        buf_str(&head, q.p);
        buf_str(&head, "': ");
        draw(l, head.p, idx < hist_n ? mpos : l->pos);
        free(head.p);
        int k = read_key();
        int from = -1;
        if (k == 18) from = idx - 1;                               /* Ctrl-R: older */
        else if (k == 127 || k == 8) {
            if (q.n) { q.n--; while (q.n && cont(q.p[q.n])) q.n--; q.p[q.n] = 0; }
            from = hist_n - 1;
        } else if (k >= 32 && k < 256 && k != 127) {
            char ch = (char)k;
            buf_add(&q, &ch, 1);
            from = idx < hist_n ? idx : hist_n - 1;
        } else if (k == 7 || k == 3) {                             /* Ctrl-G, Ctrl-C: cancel */
            set_text(l, orig);
            break;
        } else if (k == K_EOF || k == K_ERROR || k == K_INTR) {
            set_text(l, orig);
            result = k;
            break;
        } else {
            if (k == '\r' || k == '\n') *accept = 1;
            else result = k;
            if (idx < hist_n) { set_text(l, hist[idx]); l->pos = mpos; }
            break;
        }
        if (from >= 0) {
            int i = from;
            const char *hit = NULL;
            for (; i >= 0; i--) if ((hit = find_in(hist[i], q.p))) break;
            if (hit) {
                idx = i;
                mpos = (size_t)(hit - hist[i]);
                failed = 0;
                /* the line shown is the match, the cursor at its start */
                set_text(l, hist[idx]);
                l->pos = mpos;
            } else {
                failed = 1;
            }
        } else if (k == 18) {
            failed = 1;
        }
    }
    l->hidx = hist_n;
    free(q.p);
    free(orig);
    refresh(l);
    return result;
}

/* ---- output from elsewhere ---- */
static Line *active;   /* the line being edited, while lineedit_read runs */

void lineedit_print_above(const char *text)
{
    if (!active || !raw_on) {
        fputs(text, stdout);
        fflush(stdout);
        return;
    }
    write_all("\r\x1b[0K", 5);
    write_all(text, strlen(text));     /* the terminal still turns \n into \r\n */
    size_t n = strlen(text);
    if (n && text[n - 1] != '\n') write_all("\n", 1);
    refresh(active);
}

/* ---- the loop ---- */
int lineedit_read(const char *prompt, char **out)
{
    *out = NULL;
    fflush(stdout);
    if (raw_begin() < 0) return LE_ERROR;
    Line l = { prompt, {0}, 0, hist_n, NULL };
    set_text(&l, "");
    refresh(&l);
    active = &l;
    int status = LE_LINE, listed = 0, pending = 0;
    for (;;) {
        int k = pending ? pending : read_key();
        pending = 0;
        if (k != 9) listed = 0;
        if (k == K_EOF) { status = l.b.n ? LE_LINE : LE_EOF; break; }
        if (k == K_ERROR) { status = LE_ERROR; break; }
        if (k == K_INTR || k == 3) {
            l.pos = l.b.n;
            refresh(&l);
            write_all("^C\r\n", 4);
            interrupt_clear();
            status = LE_INTERRUPT;
            break;
        }
        if (k == '\r' || k == '\n') {
            l.pos = l.b.n;
            refresh(&l);
            write_all("\r\n", 2);
            break;
        }
        switch (k) {
        case 1: case K_HOME: l.pos = 0; refresh(&l); break;                       /* Ctrl-A */
        case 5: case K_END: l.pos = l.b.n; refresh(&l); break;                    /* Ctrl-E */
        case 2: case K_LEFT: l.pos = prev_char(&l, l.pos); refresh(&l); break;    /* Ctrl-B */
        case 6: case K_RIGHT: l.pos = next_char(&l, l.pos); refresh(&l); break;   /* Ctrl-F */
        case K_WORD_LEFT: l.pos = word_left(&l, l.pos); refresh(&l); break;
        case K_WORD_RIGHT: l.pos = word_right(&l, l.pos); refresh(&l); break;
        case 4:                                                                   /* Ctrl-D */
            if (l.b.n == 0) { write_all("\r\n", 2); status = LE_EOF; goto done; }
            /* fall through */
        case K_DELETE: cut(&l, l.pos, next_char(&l, l.pos), 0); refresh(&l); break;
        case 127: case 8: { size_t a = prev_char(&l, l.pos); cut(&l, a, l.pos, 0); refresh(&l); break; }
        case 11: cut(&l, l.pos, l.b.n, 1); refresh(&l); break;                    /* Ctrl-K */
        case 21: cut(&l, 0, l.pos, 1); refresh(&l); break;                        /* Ctrl-U */
        case 23: {                                                                /* Ctrl-W */
            size_t a = l.pos;
            while (a > 0 && (l.b.p[a - 1] == ' ' || l.b.p[a - 1] == '\t')) a--;
            while (a > 0 && !(l.b.p[a - 1] == ' ' || l.b.p[a - 1] == '\t')) a--;
            cut(&l, a, l.pos, 1);
            refresh(&l);
            break;
        }
        case K_KILL_WORD_BACK: cut(&l, word_left(&l, l.pos), l.pos, 1); refresh(&l); break;
        case K_KILL_WORD: cut(&l, l.pos, word_right(&l, l.pos), 1); refresh(&l); break;
        case 25: if (killbuf.n) insert(&l, killbuf.p, killbuf.n); refresh(&l); break;   /* Ctrl-Y */
        case 20: {                                                                /* Ctrl-T */
            if (l.b.n < 2 || l.pos == 0) break;
            if (l.pos == l.b.n) l.pos = prev_char(&l, l.pos);
            size_t a = prev_char(&l, l.pos), b = l.pos, c = next_char(&l, l.pos);
            char tmp[8];
            size_t n1 = b - a, n2 = c - b;
            if (n1 + n2 <= sizeof tmp) {
                memcpy(tmp, l.b.p + b, n2);
                memcpy(tmp + n2, l.b.p + a, n1);
                memcpy(l.b.p + a, tmp, n1 + n2);
            }
            l.pos = c;
            refresh(&l);
            break;
        }
        case 12: write_all("\x1b[H\x1b[2J", 7); refresh(&l); break;              /* Ctrl-L */
        case 16: case K_UP: history_show(&l, l.hidx - 1); break;                  /* Ctrl-P */
        case 14: case K_DOWN: history_show(&l, l.hidx + 1); break;                /* Ctrl-N */
        case 18: {                                                                /* Ctrl-R */
            int accept = 0;
            pending = search(&l, &accept);
            if (accept) pending = '\r';
            break;
        }
        case 9: complete(&l, &listed); break;                                     /* Tab */
        default:
            if (k >= 32 && k < 256 && k != 127) {
                char ch = (char)k;
                insert(&l, &ch, 1);
                refresh(&l);
                if (ch == ')') flash(&l);
            }
            /* other control keys and unbound sequences: nothing */
            break;
        }
    }
done:
    active = NULL;
    raw_off();
    free(l.fresh);
    if (status == LE_LINE) *out = l.b.p ? l.b.p : strdup("");
    else free(l.b.p);
    if (status == LE_LINE && !*out) return LE_ERROR;
    return status;
}
