/* The REPL at a terminal: dessin runs on a pseudo-terminal driven from here (a small pty
 * driver: posix_openpt, keys written to the master, the screen's bytes read back). Line
 * editing, escape sequences dropped, history across sessions, Up/Down, Ctrl-R, Tab
 * completion (one name, several, the library's before loading), multi-line forms, Ctrl-C
 * at the prompt, Ctrl-C during a long render (back at the prompt within 0.5 s, no file),
 * TERM=dumb reading plain lines. The binary is $DESSIN (default ./dessin). */
#define _XOPEN_SOURCE 700
#define _DEFAULT_SOURCE 1
#include "check.h"
#include "pty.h"
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>
#include <dirent.h>

static const char *dessin;
static char home[256];

static const char *run_arg;
static void run_dessin(void *ctx)
{
    (void)ctx;
    setenv("HOME", home, 1);
    if (run_arg) execl(dessin, dessin, run_arg, (char *)NULL);
    else execl(dessin, dessin, (char *)NULL);
}
static int pty_start(Pty *p, const char *term, const char *arg)
{
    run_arg = arg;
    return pty_fork(p, term, run_dessin, NULL);
}

static int file_exists(const char *path) { struct stat st; return stat(path, &st) == 0; }

static int dir_entries(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d))) if (e->d_name[0] != '.') n++;
    closedir(d);
    return n;
}

int main(void)
{
    dessin = getenv("DESSIN") ? getenv("DESSIN") : "./dessin";
    if (strstr(dessin, "-san") || strstr(dessin, "-stress")) slow = 10;
    char abs[1024];
    if (dessin[0] != '/' && getcwd(abs, sizeof abs)) {
        size_t k = strlen(abs);
        snprintf(abs + k, sizeof abs - k, "/%s", dessin);
        dessin = abs;
    }
    snprintf(home, sizeof home, "%s/dessin-pty.%d", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp", (int)getpid());
    mkdir(home, 0700);
    char hist[512];
    snprintf(hist, sizeof hist, "%s/.dessin_history", home);

    Pty p;
    if (pty_start(&p, "xterm", NULL)) { printf("FAIL pty: cannot start a pseudo-terminal\n"); return 1; }
    CHECK("pty: the banner", expect(&p, "a Common Lisp subset", 10));
    CHECK("pty: the prompt", expect(&p, "dessin> ", 10));

    /* editing in the middle: Left twice, insert */
    send(&p, "(list 1 3)");
    send(&p, "\x1b[D\x1b[D");
    send(&p, "2 \r");
    CHECK("pty: Left arrows and an insert give (1 2 3)", expect(&p, "(1 2 3)", 5));
    CHECK("pty: the prompt again", expect(&p, "dessin> ", 5));

    /* Ctrl-A to the start, then Ctrl-E to the end */
    send(&p, "+ 1 2");
    send(&p, "\x01(\x05)\r");
    CHECK("pty: Ctrl-A and Ctrl-E", expect(&p, "\r\n3\r\n", 5));

    /* Home and End in their several spellings */
    send(&p, "* 2 3");
    send(&p, "\x1b[H(\x1b[F)\r");
    CHECK("pty: Home and End", expect(&p, "\r\n6\r\n", 5));

    send(&p, "- 9 2");
    send(&p, "\x1b[1~(\x1b[4~)\r");
    CHECK("pty: Home and End as ESC [1~ and ESC [4~", expect(&p, "\r\n7\r\n", 5));
    send(&p, "- 9 3");
    send(&p, "\x1bOH(\x1bOF)\r");
    CHECK("pty: Home and End as ESC O H and ESC O F", expect(&p, "\r\n6\r\n", 5));

    /* Ctrl-L clears the screen and draws the line again */
    send(&p, "(+ 1 1)\x0c");
    CHECK("pty: Ctrl-L clears the screen", expect(&p, "\x1b[H\x1b[2J", 5) && expect(&p, "dessin> (+ 1 1)", 5));
    send(&p, "\r");
    CHECK("pty: the line survives Ctrl-L", expect(&p, "\r\n2\r\n", 5));

    /* Alt-B back over a word, Ctrl-K kills to the end */
    send(&p, "(* 6 7) junk");
    send(&p, "\x1b" "b\x0b\r");
    CHECK("pty: Alt-B and Ctrl-K", expect(&p, "\r\n42\r\n", 5));

    /* Ctrl-W kills the word before; Ctrl-Y yanks it back in another place */
    send(&p, "(+ 10 20) (car 5)");
    send(&p, "\x17\x17\r");
    CHECK("pty: Ctrl-W twice", expect(&p, "\r\n30\r\n", 5));
    size_t before = p.mark;
    expect(&p, "dessin> ", 5);
    CHECK("pty: the killed (car 5) was not evaluated", !seen_since(&p, before, "error"));

    /* Ctrl-U kills to the start, Ctrl-Y yanks */
    send(&p, "(- 50 8)");
    send(&p, "\x15(list 0)\x02\x19\r");
    CHECK("pty: Ctrl-U then Ctrl-Y", expect(&p, "(0 42)", 5));

    /* Ctrl-B, Ctrl-F, Ctrl-D, Delete, Backspace */
    send(&p, "(+ 1 9x9)");
    send(&p, "\x02\x02\x02\x04\x06\x7f" "0\r");
    CHECK("pty: Ctrl-B, Ctrl-D, Ctrl-F, Backspace", expect(&p, "\r\n91\r\n", 5));
    send(&p, "(+ 2 ab2)");
    send(&p, "\x1b[D\x1b[D\x1b[D\x1b[D\x1b[3~\x1b[3~\r");
    CHECK("pty: Delete", expect(&p, "\r\n4\r\n", 5));

    /* Ctrl-T transposes, Alt-F forward a word */
    send(&p, "(1+ 41");
    send(&p, "\x14)\r");
    CHECK("pty: Ctrl-T", expect(&p, "\r\n15\r\n", 5));
    send(&p, "(+ 100 5)");
    send(&p, "\x01\x1b" "f\x1b" "f\x06" "2\r");
    CHECK("pty: Alt-F twice then Ctrl-F", expect(&p, "\r\n125\r\n", 5));

    /* escape sequences are never read as Lisp: F5, Shift-F1, a mouse report, paste marks */
    before = p.mark;
    send(&p, "\x1b[15~\x1b[1;2P\x1b[?25h\x1b[200~(+ 2 2)\x1b[201~\x1bOQ\r");
    CHECK("pty: escape sequences dropped whole", expect(&p, "\r\n4\r\n", 5));
    expect(&p, "dessin> ", 5);
    CHECK("pty: no escape sequence read as a symbol", !seen_since(&p, before, "unbound") && !seen_since(&p, before, "error"));

    /* the paren flash: the cursor goes back to the "(" (a cursor move is drawn) */
    send(&p, "(+ 3 4)");
    /* the line drawn whole with the cursor at column 8, on the "(" after "dessin> " */
    CHECK("pty: ) flashes its (", expect(&p, "(+ 3 4)\x1b[0K\r\x1b[8C", 5));
    send(&p, "\r");
    CHECK("pty: the flashed form evaluates", expect(&p, "\r\n7\r\n", 5));

    /* multi-line forms under ...> */
    send(&p, "(+ 1\r");
    CHECK("pty: ...> while a form is open", expect(&p, "...> ", 5));
    send(&p, "2)\r");
    CHECK("pty: the form ends on the second line", expect(&p, "\r\n3\r\n", 5));
    send(&p, "\x1b[A");
    CHECK("pty: Up brings the two-line form back as one line", expect(&p, "dessin> (+ 1 2)", 5));
    send(&p, "\r");
    CHECK("pty: the recalled form evaluates", expect(&p, "\r\n3\r\n", 5));
    /* a string running on to the next line: the lines stay as typed */
    send(&p, "(length \"a\r");
    expect(&p, "...> ", 5);
    send(&p, "b\")\r");
    CHECK("pty: a string over two lines", expect(&p, "\r\n3\r\n", 5));
    send(&p, "\x1b[A\x1b[A");
    CHECK("pty: its lines are history entries of their own", expect(&p, "dessin> (length \"a", 5));
    send(&p, "\x15\r");

    /* a ")" whose "(" is on an earlier line of the form: the cursor goes up to it */
    send(&p, "(vector 1\r");
    expect(&p, "...> ", 5);
    send(&p, "2 (+ 3\r");
    expect(&p, "...> ", 5);
    send(&p, "4)");
    CHECK("pty: ) flashes its ( one row up", expect(&p, "\x1b[1A\r\x1b[7C", 5));
    send(&p, ")");
    CHECK("pty: ) flashes its ( two rows up", expect(&p, "\x1b[2A\r\x1b[8C", 5));
    send(&p, "\r");
    CHECK("pty: the three-line form evaluates", expect(&p, "#(1 2 7)", 5));

    /* ... but not when a result was printed between the rows */
    send(&p, "(+ 1 1) (cons 5\r");
    CHECK("pty: a form ends, another stays open", expect(&p, "\r\n2\r\n", 5) && expect(&p, "...> ", 5));
    before = p.n;
    send(&p, "6)\r");
    CHECK("pty: the open form ends", expect(&p, "(5 . 6)", 5));
    CHECK("pty: no flash into rows with output between", !seen_since(&p, before, "\x1b[1A"));

    /* Ctrl-C at the prompt drops the open form */
    send(&p, "(foo\r");
    expect(&p, "...> ", 5);
    send(&p, "bar\x03");
    CHECK("pty: Ctrl-C at the prompt", expect(&p, "^C", 5) && expect(&p, "dessin> ", 5));
    send(&p, "(+ 5 5)\r");
    CHECK("pty: the dropped form is forgotten", expect(&p, "\r\n10\r\n", 5));

    /* history: Up recalls, Up Up goes further, Down comes back */
    send(&p, "\x1b[A\r");
    CHECK("pty: Up recalls the last line", expect(&p, "\r\n10\r\n", 5));
    send(&p, "(* 3 3)\r");
    expect(&p, "\r\n9\r\n", 5);
    send(&p, "\x1b[A\x1b[A\x1b[A\x1b[B\r");   /* (* 3 3), (+ 5 5), (foo, back to (+ 5 5) */
    CHECK("pty: Up three times, Down once", expect(&p, "\r\n10\r\n", 5));

    /* Ctrl-R: incremental search back, Ctrl-R again for the older match */
    send(&p, "\x12" "list");
    CHECK("pty: Ctrl-R shows the search", expect(&p, "(reverse-i-search)`list': (list 0(- 50 8))", 5));
    send(&p, "\x12");
    CHECK("pty: Ctrl-R again finds the older match", expect(&p, "(reverse-i-search)`list': (list 1 2 3)", 5));
    send(&p, "\r");
    CHECK("pty: Enter runs the match", expect(&p, "(1 2 3)", 5));
    send(&p, "\x12zzzz-none");
    CHECK("pty: a search that fails says so", expect(&p, "(failed reverse-i-search)`zzzz-none'", 5));
    send(&p, "\x07(+ 8 8)\r");
    CHECK("pty: Ctrl-G leaves the search", expect(&p, "\r\n16\r\n", 5));

    /* Tab: one name completes, several list, the library's before loading */
    send(&p, "(defun zq-unique-fn (x) (* x 3))\r");
    expect(&p, "ZQ-UNIQUE-FN", 5);
    send(&p, "(zq-uni\t 5)\r");
    CHECK("pty: Tab completes the user's function", expect(&p, "(zq-unique-fn 5)", 5) && expect(&p, "\r\n15\r\n", 5));
    send(&p, "(defvar *zq-alpha* 1)\r(defvar *zq-beta* 2)\r");
    expect(&p, "*ZQ-BETA*", 5);
    send(&p, "*zq-\t");
    CHECK("pty: Tab lists the names when several match",
          expect(&p, "*zq-alpha*", 5) && expect(&p, "*zq-beta*", 5));
    send(&p, "b\t\r");
    CHECK("pty: then completes the one", expect(&p, "\r\n2\r\n", 5));
    send(&p, "(fboundp 'make-bo\t)\r");
    CHECK("pty: Tab knows the library's make-body before it is loaded",
          expect(&p, "make-body)", 5) && expect(&p, "\r\nNIL\r\n", 5));
    send(&p, "(MAKE-BOD\t\x15\r");
    CHECK("pty: Tab keeps the upper case typed", expect(&p, "(MAKE-BODY", 5));

    /* Ctrl-C during a long render: back at the prompt within 0.5 s, no file */
    char outdir[300], png[400];
    snprintf(outdir, sizeof outdir, "%s/out", home);
    mkdir(outdir, 0700);
    snprintf(png, sizeof png, "%s/big.png", outdir);
    char cmd[2400];
    /* dessin is ./dessin of the build folder: examples/ is beside it */
    char root[1024];
    snprintf(root, sizeof root, "%s", dessin);
    char *slash = strrchr(root, '/');
    if (slash) *slash = 0;
    snprintf(cmd, sizeof cmd,
             "(progn (render (read-off \"%s/examples/frame.off\") \"%s\" :width 8000 :height 8000 :samples 4) :finished)\r",
             root, png);
    expect(&p, "dessin> ", 2);
    send(&p, cmd);
    usleep(slow > 1 ? 2000000 : 1000000);   /* the render is under way */
    before = p.mark;
    double t0 = now();
    send_now(&p, "\x03");
    int stopped = expect(&p, "interrupted", 10);
    int back = stopped && expect(&p, "dessin> ", 5);
    double dt = now() - t0;
    CHECK("pty: Ctrl-C during render reports interrupted", stopped);
    CHECK("pty: the render did not finish", !seen_since(&p, before, ":FINISHED"));
    double bound = 0.5 * slow;
    printf("%s pty: back at the prompt %.3f s after Ctrl-C (at most %.1f s)\n", back && dt <= bound ? "PASS" : "FAIL", dt, bound);
    if (!(back && dt <= bound)) check_failures++;
    CHECK("pty: no picture and no temporary left", !file_exists(png) && dir_entries(outdir) == 0);
    send(&p, "(+ 20 1)\r");
    CHECK("pty: the REPL goes on after the interrupted render", expect(&p, "\r\n21\r\n", 5));

    /* Ctrl-D leaves; the history was kept in ~/.dessin_history */
    send(&p, "\x04");
    CHECK_INT("pty: Ctrl-D leaves with status 0", 0, pty_end(&p));
    FILE *h = fopen(hist, "r");
    char text[65536] = "";
    if (h) { size_t k = fread(text, 1, sizeof text - 1, h); text[k] = 0; fclose(h); }
    CHECK("pty: the history file holds the lines", strstr(text, "(+ 20 1)\n") && strstr(text, "(list 1 2 3)\n"));

    /* a second session: Up brings the last line of the first */
    if (pty_start(&p, "xterm", NULL) == 0) {
        expect(&p, "dessin> ", 10);
        send(&p, "\x1b[A\r");
        CHECK("pty: history across sessions", expect(&p, "\r\n21\r\n", 5));
        send(&p, "\x12" "list 1\r");
        CHECK("pty: Ctrl-R finds a line of the first session", expect(&p, "(1 2 3)", 5));
        send(&p, "\x04");
        pty_end(&p);
    }

    /* TERM=dumb: plain lines, as under Emacs */
    if (pty_start(&p, "dumb", NULL) == 0) {
        CHECK("pty: TERM=dumb prompt", expect(&p, "dessin> ", 10));
        before = p.n;
        send_now(&p, "(+ 1\r");
        CHECK("pty: TERM=dumb ...> for an open form", expect(&p, "...> ", 5));
        send_now(&p, "41)\r");
        CHECK("pty: TERM=dumb reads plain lines", expect(&p, "\r\n42\r\n", 5));
        CHECK("pty: TERM=dumb draws no escape sequences", !seen_since(&p, before, "\x1b["));
        send_now(&p, "\x04");
        CHECK_INT("pty: TERM=dumb Ctrl-D leaves", 0, pty_end(&p));
    }

    /* --noinform: no banner */
    if (pty_start(&p, "xterm", "--noinform") == 0) {
        CHECK("pty: --noinform prompt", expect(&p, "dessin> ", 10));
        CHECK("pty: --noinform prints no banner", !seen_since(&p, 0, "Common Lisp subset"));
        send(&p, "\x04");
        pty_end(&p);
    }

    unlink(hist);
    rmdir(outdir);
    rmdir(home);
    return check_status();
}
