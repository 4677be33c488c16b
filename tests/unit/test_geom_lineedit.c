/* The line editor alone (base/lineedit.h, no interpreter) on a pseudo-terminal: a line
 * typed with edits comes back as its text; the waitio source runs while the editor waits,
 * and what it prints with lineedit_print_above appears above the line, which is drawn
 * again; Ctrl-C and Ctrl-D give their statuses; an unknown escape sequence inserts nothing. */
#define _XOPEN_SOURCE 700
#define _DEFAULT_SOURCE 1
#include "check.h"
#include "pty.h"
#include "base/lineedit.h"
#include "base/waitio.h"
#include <strings.h>

static int source_r, source_w;

static void on_source(void *ctx)
{
    (void)ctx;
    char c;
    if (read(source_r, &c, 1) == 1) {
        char msg[64];
        snprintf(msg, sizeof msg, "picked: %c\n", c);
        lineedit_print_above(msg);
    }
}

static void complete(const char *prefix, size_t n, LineeditAdd add, void *ctx)
{
    static const char *names[] = { "SOLID-VOLUME", "SOLID-AREA", "SUBDIVIDE", NULL };
    for (int i = 0; names[i]; i++)
        if (strncasecmp(names[i], prefix, n) == 0) add(ctx, names[i]);
}

static void editor(void *ctx)
{
    (void)ctx;
    waitio_set_source(source_r, on_source, NULL);
    lineedit_set_completion(complete);
    lineedit_history_load(NULL);
    for (int i = 0; i < 20; i++) {
        char *line = NULL;
        int st = lineedit_read("p> ", &line);
        printf("GOT%d[%s]\n", st, st == LE_LINE ? line : "");
        fflush(stdout);
        if (st == LE_LINE) lineedit_history_add(line);
        free(line);
        if (st == LE_EOF) break;
    }
    _exit(0);
}

/* A line the editor returned, and then its next prompt: only once the prompt is drawn is the
 * terminal raw again. Keys sent before that meet the cooked terminal, whose line discipline
 * would take DEL as its own erase and Enter as the end of its own line. */
static int got(Pty *p, const char *want)
{
    return expect(p, want, 5) && expect(p, "p> ", 5);
}

int main(void)
{
    if (getenv("DESSIN") && (strstr(getenv("DESSIN"), "-san") || strstr(getenv("DESSIN"), "-stress"))) slow = 10;
    int fds[2];
    if (pipe(fds)) return 1;
    source_r = fds[0];
    source_w = fds[1];
    Pty p;
    if (pty_fork(&p, "xterm", editor, NULL)) { printf("FAIL lineedit: no pseudo-terminal\n"); return 1; }
    CHECK("lineedit: the prompt", expect(&p, "p> ", 5));
    send(&p, "ab");
    CHECK("lineedit: typed text shown", expect(&p, "p> ab", 5));
    if (write(source_w, "x", 1) != 1) return 1;
    CHECK("lineedit: the waitio source ran while the editor waited, printing above the line",
          expect(&p, "picked: x\r\n", 5));
    CHECK("lineedit: the line drawn again under it", expect(&p, "p> ab", 5));
    send(&p, "\x1b[24~\x1b[1;5Ac\r");   /* F12 and Ctrl-Up: nothing */
    CHECK("lineedit: the line comes back whole, no escape inserted", got(&p, "GOT0[abc]"));
    send(&p, "sol\t");
    CHECK("lineedit: Tab adds the common part", expect(&p, "p> solid-", 5));
    send(&p, "v\t\r");
    CHECK("lineedit: Tab completes the one name", got(&p, "GOT0[solid-volume]"));
    send(&p, "half\x03");
    CHECK("lineedit: Ctrl-C gives LE_INTERRUPT", got(&p, "GOT2[]"));
    send(&p, "\x10\r");
    CHECK("lineedit: Ctrl-P recalls the history", got(&p, "GOT0[solid-volume]"));
    /* a line longer than the terminal's 100 columns scrolls sideways and comes back whole */
    char longl[260], want[300];
    memset(longl, 'a', 250);
    longl[250] = 0;
    send(&p, longl);
    send(&p, "\x01" "b" "\x05" "c\r");
    snprintf(want, sizeof want, "GOT0[b%sc]", longl);
    CHECK("lineedit: a line longer than the terminal", got(&p, want));

    /* UTF-8: a character of two bytes moves and deletes as one */
    send(&p, "x\xc3\xa9y\x02\x7f\x7f\r");   /* "xéy", back over y, delete é and x */
    CHECK("lineedit: UTF-8 characters move and delete whole", got(&p, "GOT0[y]"));

    /* random keys (no Enter, Ctrl-C or Ctrl-D), then leave any search, kill the line and
     * type a known one: the editor survives and returns just that */
    unsigned seed = 12345;
    int ok = 1;
    for (int round = 0; round < 4 && ok; round++) {
        char junk[801];
        int n = 0;
        while (n < 800) {
            seed = seed * 1103515245u + 12345u;
            int c = (int)((seed >> 16) & 0xff);
            if (c == '\r' || c == '\n' || c == 3 || c == 4 || c == 0) continue;
            junk[n++] = (char)c;
        }
        junk[n] = 0;
        send(&p, junk);
        send(&p, "\x07\x07\x05\x15");
        char want[32];
        snprintf(want, sizeof want, "GOT0[end%d]", round);
        char keys[32];
        snprintf(keys, sizeof keys, "end%d\r", round);
        send(&p, keys);
        ok = got(&p, want);
    }
    CHECK("lineedit: random keys, then a clean line", ok);
    send(&p, "\x04");
    CHECK("lineedit: Ctrl-D on an empty line gives LE_EOF", expect(&p, "GOT1[]", 5));
    CHECK_INT("lineedit: the editor's process ends", 0, pty_end(&p));   /* killed after 5 s */
    return check_status();
}
