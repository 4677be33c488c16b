/* main.c — the dessin command: scripts with *args*, -e, -i, --test, --doc, --help,
 * --version, and the REPL. The interpreter runs on a thread with a large stack so that deep
 * recursion reaches the evaluator's own depth limit, never the C stack's end. */
#include "lisp/core.h"
#include "view/view.h"
#if __has_include("lisp/reader.h")
#include "lisp/reader.h"
#define HAVE_READER 1
#endif
#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <dirent.h>

#ifndef DESSIN_LISPDIR
#define DESSIN_LISPDIR "lisp"
#endif
#define DESSIN_VERSION "0.1"
#define EVAL_STACK_BYTES ((size_t)1 << 30)

void lisp_set_library_dir(const char *dir);
void lisp_set_cstack(char *top, size_t size);
int lisp_run_script(FILE *fp, const char *name);
int lisp_run_string(const char *text, const char *name, int print_values, V *last);
void lisp_report_error(V condition);
void lisp_set_location(const char *file, int line, int col);
void lisp_describe_function(V out, V sym);
void symbols_each(void (*fn)(V sym, void *ctx), void *ctx);

static int g_argc;
static char **g_argv;
static size_t g_stack_size;

static const char usage[] =
    "usage: dessin                      start the REPL\n"
    "       dessin FILE [ARG...]        run a script; ARGs are in *args*\n"
    "       dessin -e EXPR [-e EXPR]    evaluate expressions, printing each value\n"
    "       dessin -i FILE              load FILE, then start the REPL\n"
    "       dessin --test FILE...       run test suites; exit 0 only if all pass\n"
    "       dessin --doc                print the reference of every function\n"
    "       dessin --help | --version\n";

/* ---- REPL ---- */
LISP_UNUSED static void sigint_handler(int sig) { (void)sig; lisp_interrupted = 1; }

LISP_UNUSED static void print_results(V r)
{
    lisp_print_values(r);
    fflush(stdout);
}

LISP_UNUSED static void remember_result(V r)
{
    SYM(S_STAR3)->value = SYM(S_STAR2)->value;
    SYM(S_STAR2)->value = SYM(S_STAR1)->value;
    SYM(S_STAR1)->value = r;
}

static int repl(void)
{
#ifndef HAVE_READER
    fputs("dessin: this build has no reader\n", stderr);
    return 1;
#else
    int tty = isatty(0);
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = sigint_handler;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);   /* no SA_RESTART: a Ctrl-C at the prompt ends the read */
    if (tty) {
        printf("dessin %s — a Common Lisp subset. (help 'name) documents a function; Ctrl-D leaves.\n", DESSIN_VERSION);
    }
    StrBuf buf;
    sb_init(&buf);
    int line_no = 0;   /* lines read so far, for locations */
    int form_line = 1;
    for (;;) {
        if (tty) {
            fputs(buf.len ? "...> " : "dessin> ", stdout);
            fflush(stdout);
        }
        char line[4096];
        errno = 0;
        lisp_interrupted = 0;
        if (!fgets(line, sizeof line, stdin)) {
            if (errno == EINTR) {
                clearerr(stdin);
                buf.len = 0;
                if (tty) fputs("\n", stdout);
                continue;
            }
            if (buf.len && !tty) {
                /* an unfinished form at the end of piped input */
                sb_puts(&buf, "");
            } else {
                if (tty) fputs("\n", stdout);
                break;
            }
        } else {
            line_no++;
            if (!buf.len) form_line = line_no;
            sb_puts(&buf, line);
            if (!strchr(line, '\n') && !feof(stdin)) continue;
        }
        int at_eof = feof(stdin);
        /* read and evaluate every complete form in the buffer */
        ReadSource src;
        reader_source_text(&src, "stdin", buf.data, buf.len, 0);
        src.line = form_line;
        volatile size_t consumed = 0;
        for (;;) {
            V form = NIL;
            int k;
            int fl = src.line, fc = src.col;
            ExitFrame f;
            frame_push(&f, FR_TOPLEVEL, NIL);
            if (setjmp(f.jb)) {
                frame_restore(&f);
                lisp_report_error(last_condition);
                consumed = buf.len;   /* a reader error drops the rest of the input line */
                break;
            }
            k = reader_read(&src, READ_TRACK | (at_eof ? 0 : READ_ALLOW_INCOMPLETE), &form);
            frame_pop(&f);
            if (k == READ_INCOMPLETE || k == READ_EOF) {
                if (k == READ_EOF) consumed = buf.len;
                break;
            }
            consumed = src.pos;
            lisp_set_location("stdin", fl, fc);
            {
                const char *ff; int ll, cc;
                if (IS_CONS(form) && reader_location(form, &ff, &ll, &cc)) lisp_set_location(ff, ll, cc);
            }
            V r = NIL;
            if (lisp_run_toplevel_form(form, &r) == 0) {
                remember_result(r);
                print_results(r);
            } else {
                lisp_report_error(last_condition);
            }
        }
        if (consumed >= buf.len) buf.len = 0;
        else {
            memmove(buf.data, buf.data + consumed, buf.len - consumed);
            buf.len -= consumed;
            buf.data[buf.len] = 0;
            /* what is left holds only an open form; its first line is where it started */
            form_line = src.line;
        }
        if (at_eof) break;
    }
    sb_free(&buf);
    fflush(stdout);
    return 0;
#endif
}

/* ---- --doc ---- */
typedef struct { V *items; size_t n, cap; } SymList;
static void collect_fbound(V sym, void *ctx)
{
    SymList *l = ctx;
    if (SYM(sym)->function == UNBOUND) return;
    const char *nm = STR(SYM(sym)->name)->data;
    if (nm[0] == '%') return;
    if (l->n == l->cap) {
        l->cap = l->cap ? l->cap * 2 : 512;
        l->items = realloc(l->items, l->cap * sizeof(V));
        if (!l->items) exit(1);
    }
    l->items[l->n++] = sym;
}
static int cmp_sym(const void *a, const void *b)
{
    return strcmp(STR(SYM(*(const V *)a)->name)->data, STR(SYM(*(const V *)b)->name)->data);
}
static int print_doc(void)
{
    /* the library's functions too: require every file of the library folder */
    DIR *dir = opendir(lisp_library_dir());
    if (dir) {
        struct dirent *e;
        while ((e = readdir(dir))) {
            size_t n = strlen(e->d_name);
            if (n < 6 || strcmp(e->d_name + n - 5, ".lisp") || n > 200) continue;
            char expr[300];
            snprintf(expr, sizeof expr, "(require \"%.*s\")", (int)(n - 5), e->d_name);
            V out = SYM(S_STDOUT_VAR)->value;
            /* loading prints nothing of its own into the reference */
            SYM(S_STDOUT_VAR)->value = lisp_make_stream(ST_STRING_OUT, NULL, NIL, 0);
            lisp_run_string(expr, "--doc", 0, NULL);
            SYM(S_STDOUT_VAR)->value = out;
        }
        closedir(dir);
    }
    SymList l = { 0 };
    symbols_each(collect_fbound, &l);
    qsort(l.items, l.n, sizeof(V), cmp_sym);
    V out = lisp_stdout();
    for (size_t i = 0; i < l.n; i++) {
        lisp_describe_function(out, l.items[i]);
        lisp_stream_write(out, "\n", 1);
    }
    free(l.items);
    fflush(stdout);
    return 0;
}

/* ---- --test ---- */
static int run_tests(int argc, char **argv, int first)
{
    char expr[256];
    snprintf(expr, sizeof expr, "(require \"test\")");
    if (lisp_run_string(expr, "--test", 0, NULL)) return 1;
    int status = 0;
    for (int i = first; i < argc; i++) {
        FILE *fp = fopen(argv[i], "r");
        if (!fp) { fprintf(stderr, "dessin: cannot open %s\n", argv[i]); status = 1; continue; }
        if (lisp_run_script(fp, argv[i])) status = 1;
        fclose(fp);
    }
    V r = NIL;
    if (lisp_run_string("(%run-tests)", "--test", 0, &r)) return 1;
    fflush(stdout);
    return (status == 0 && !NILP(r)) ? 0 : 1;
}

static V args_after(int argc, char **argv, int from)
{
    V l = NIL;
    GC_PROTECT(l);
    for (int i = argc; i-- > from;) l = lisp_cons(lisp_make_cstring(argv[i]), l);
    GC_UNPROTECT(1);
    return l;
}

static int real_main(int argc, char **argv)
{
    int view_rc = view_cli_options(&argc, &argv);   /* --port N, the viewer's port */
    if (view_rc) return view_rc;
    lisp_set_library_dir(DESSIN_LISPDIR);
    lisp_init(argc, argv);
    if (argc < 2) return repl();
    const char *a = argv[1];
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) { fputs(usage, stdout); return 0; }
    if (!strcmp(a, "--version")) { printf("dessin %s\n", DESSIN_VERSION); return 0; }
    if (!strcmp(a, "--doc")) return print_doc();
    if (!strcmp(a, "--watch")) return view_watch_main(argc, argv, 2);
    if (!strcmp(a, "--test")) {
        if (argc < 3) { fputs("dessin: --test needs at least one FILE\n", stderr); fputs(usage, stderr); return 2; }
        return run_tests(argc, argv, 2);
    }
    if (!strcmp(a, "-e")) {
        for (int i = 1; i < argc; i += 2) {
            if (strcmp(argv[i], "-e") || i + 1 >= argc) {
                fprintf(stderr, "dessin: expected -e EXPR, got %s\n", argv[i]);
                fputs(usage, stderr);
                return 2;
            }
        }
        for (int i = 1; i < argc; i += 2)
            if (lisp_run_string(argv[i + 1], "-e", 1, NULL)) return 1;
        fflush(stdout);
        return 0;
    }
    if (!strcmp(a, "-i")) {
        if (argc < 3) { fputs("dessin: -i needs a FILE\n", stderr); fputs(usage, stderr); return 2; }
        FILE *fp = fopen(argv[2], "r");
        if (!fp) { fprintf(stderr, "dessin: cannot open %s\n", argv[2]); return 2; }
        SYM(S_ARGS)->value = args_after(argc, argv, 3);
        lisp_run_script(fp, argv[2]);
        fclose(fp);
        return repl();
    }
    if (a[0] == '-' && a[1]) {
        fprintf(stderr, "dessin: unknown option %s\n", a);
        fputs(usage, stderr);
        return 2;
    }
    FILE *fp = strcmp(a, "-") ? fopen(a, "r") : stdin;
    if (!fp) { fprintf(stderr, "dessin: cannot open %s\n", a); return 2; }
    SYM(S_ARGS)->value = args_after(argc, argv, 2);
    int st = lisp_run_script(fp, a);
    if (fp != stdin) fclose(fp);
    fflush(stdout);
    return st;
}

static int thread_status;
static void *eval_thread(void *arg)
{
    (void)arg;
    char top;
    lisp_set_cstack(&top, g_stack_size);
    thread_status = real_main(g_argc, g_argv);
    fflush(stdout);
    fflush(stderr);
    return NULL;
}

int main(int argc, char **argv)
{
    g_argc = argc;
    g_argv = argv;
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    g_stack_size = EVAL_STACK_BYTES;
    pthread_t th;
    if (pthread_attr_setstacksize(&attr, g_stack_size) != 0 || pthread_create(&th, &attr, eval_thread, NULL) != 0) {
        /* no big thread: run here with the stack we have */
        g_stack_size = 8u << 20;
        char top;
        lisp_set_cstack(&top, g_stack_size - (512u << 10));
        return real_main(argc, argv);
    }
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    pthread_sigmask(SIG_BLOCK, &set, NULL);
    pthread_join(th, NULL);
    return thread_status;
}
