/* main.c — the dessin command: scripts with *args*, SBCL's options (--script, --eval,
 * --load, --non-interactive, --noinform, --quit), -e, -i, --test, --doc, --help, --version,
 * and the REPL (with the line editor of base/lineedit.h at a terminal). The interpreter runs
 * on a thread with a large stack so that deep recursion reaches the evaluator's own depth
 * limit, never the C stack's end. */
#include "lisp/core.h"
#include "lisp/help.h"
#include "lisp/builtins.h"
#include "lisp/toplevel.h"
#include "base/lineedit.h"
#include "base/waitio.h"
#include "view/view.h"
#include "geom/filereplace.h"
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
#define DESSIN_VERSION help_version()
#define EVAL_STACK_BYTES ((size_t)1 << 30)


static int g_argc;
static char **g_argv;
static size_t g_stack_size;

static const char usage[] =
    "usage: dessin                      start the REPL\n"
    "       dessin FILE [ARG...]        run a script; ARGs are in *args*\n"
    "       dessin --script FILE [ARG...]  the same (no FILE: standard input)\n"
    "       dessin [OPTION...]          as SBCL, in any order:\n"
    "         --eval EXPR                 evaluate EXPR\n"
    "         --load FILE                 load FILE\n"
    "         --non-interactive           leave after the options; an error exits 1\n"
    "         --quit                      leave after the options\n"
    "         --noinform                  no banner\n"
    "         --end-toplevel-options ARG...  the ARGs are *args*\n"
    "       then the REPL\n"
    "       dessin -e EXPR [-e EXPR]    evaluate expressions, printing each value\n"
    "       dessin -i FILE [ARG...]     load FILE, then start the REPL\n"
    "       dessin --test FILE...       run test suites; exit 0 only if all pass\n"
    "       dessin --doc [NAME...]      print the reference of every function, or of NAMEs\n"
    "       dessin --watch FILE [ARG...]  run FILE, and again whenever it or a file it loaded changes\n"
    "       dessin --port N ...         first of all: the live viewer's port (default 7345)\n"
    "       dessin --help | --version\n";

/* ---- REPL ---- */
/* Ctrl-C raises the flag that evaluation and the kernel poll. A second Ctrl-C while the
 * first is still unnoticed (something that does not poll is stuck) ends the program as an
 * unhandled SIGINT would, removing the temporaries of the files being written. */
static void sigint_handler(int sig)
{
    if (interrupt_pending()) {
        atomic_remove_temporaries();   /* no half-written file stays behind */
        struct sigaction dfl;
        memset(&dfl, 0, sizeof dfl);
        dfl.sa_handler = SIG_DFL;
        sigemptyset(&dfl.sa_mask);
        sigaction(sig, &dfl, NULL);
        raise(sig);
        return;
    }
    interrupt_raise();
}

LISP_UNUSED static void print_results(V r)
{
    toplevel_print_values(r);
    fflush(stdout);
}

/* As SBCL's REPL: - the form being evaluated; + ++ +++ the last three forms; * ** *** the
 * last three primary values; / // /// the last three lists of values. An evaluation that
 * ends in an error changes none of them. */
static V sym_minus, sym_plus[3], sym_slash[3];
static void repl_vars_init(void)
{
    static const char *plus[3] = { "+", "++", "+++" }, *slash[3] = { "/", "//", "///" };
    sym_minus = lisp_intern("-");
    for (int i = 0; i < 3; i++) {
        sym_plus[i] = lisp_intern(plus[i]);
        sym_slash[i] = lisp_intern(slash[i]);
    }
    V all[7] = { sym_minus, sym_plus[0], sym_plus[1], sym_plus[2], sym_slash[0], sym_slash[1], sym_slash[2] };
    for (int i = 0; i < 7; i++) {
        SYM(all[i])->h.flags |= SYM_SPECIAL;
        if (SYM(all[i])->value == UNBOUND) SYM(all[i])->value = NIL;
    }
}
static void shift3(V *syms, V v)
{
    SYM(syms[2])->value = SYM(syms[1])->value;
    SYM(syms[1])->value = SYM(syms[0])->value;
    SYM(syms[0])->value = v;
}
LISP_UNUSED static void remember_result(V form, V r)
{
    V vals = NIL;
    GC_PROTECT(form);
    GC_PROTECT(r);
    GC_PROTECT(vals);
    for (int i = mv_count; i-- > 0;) vals = lisp_cons(i == 0 ? r : mv_values[i], vals);
    V stars[3] = { S_STAR1, S_STAR2, S_STAR3 };
    shift3(stars, r);
    shift3(sym_plus, form);
    shift3(sym_slash, vals);
    GC_UNPROTECT(3);
}

/* Completion for the line editor: the interpreter's names and the library's */
static void complete_names(const char *prefix, size_t n, LineeditAdd add, void *ctx)
{
    help_complete(prefix, n, add, ctx);
}

/* History: the lines of one form (or of the forms that end together) become one entry,
 * joined by spaces, so that Up brings the whole form back on one line. Lines that cannot be
 * joined without changing what they read as -- a string or |name| running on to the next
 * line, a ; comment -- stay entries of their own, as typed. */
static StrBuf hist_entry;   /* the lines typed since the last complete form, each + '\n' */

/* 1 when the lines of TEXT read the same joined into one line: no ; comment, and no string,
 * |...| name or #|...|# comment open at the end of a line. */
static int history_joinable(const char *text)
{
    int in = 0;   /* the closing delimiter awaited: '"' or '|', 0 outside */
    for (const char *c = text; *c; c++) {
        if (*c == '\n') { if (in) return 0; continue; }
        if (in) {
            if (*c == '\\' && c[1] && c[1] != '\n') c++;
            else if (*c == in) in = 0;
            continue;
        }
        if (*c == '#' && c[1] == '\\' && c[2] && c[2] != '\n') { c += 2; continue; }
        if (*c == ';' || (*c == '#' && c[1] == '|')) return 0;
        if (*c == '"' || *c == '|') in = *c;
    }
    return 1;
}

static void history_flush(void)
{
    if (!hist_entry.len) return;
    StrBuf one;
    sb_init(&one);
    int join = history_joinable(hist_entry.data);
    for (char *line = hist_entry.data, *nl; *line; line = nl + 1) {
        nl = strchr(line, '\n');
        *nl = 0;
        if (!join) { lineedit_history_add(line); continue; }
        while (one.len && (*line == ' ' || *line == '\t')) line++;
        size_t n = strlen(line);
        while (n && (line[n - 1] == ' ' || line[n - 1] == '\t')) n--;
        if (!n) continue;
        if (one.len) sb_putc(&one, ' ');
        sb_write(&one, line, n);
    }
    if (join && one.len) lineedit_history_add(one.data);
    sb_free(&one);
    hist_entry.len = 0;
}

/* One line of input into BUF (with its newline when it had one). 1: a line; 0: end of
 * input; -1: Ctrl-C at the prompt. Every wait for input goes through waitio_readable, so
 * the viewer's requests are served while the REPL waits. */
static int repl_read_line(int *edit, int tty, const char *prompt, StrBuf *buf)
{
    if (*edit) {
        char *line;
        int st = lineedit_read(prompt, &line);
        if (st == LE_LINE) {
            sb_puts(&hist_entry, line);
            sb_putc(&hist_entry, '\n');
            sb_puts(buf, line);
            sb_putc(buf, '\n');
            free(line);
            return 1;
        }
        if (st == LE_INTERRUPT) return -1;
        if (st == LE_EOF) return 0;
        *edit = 0;   /* the terminal failed: plain reading from here */
    }
    if (tty) {
        fputs(prompt, stdout);
        fflush(stdout);
    }
    fflush(stdout);
    for (;;) {
        if (waitio_readable(0, -1) < 0) {
            if (errno == EINTR && interrupt_pending()) { interrupt_clear(); return -1; }
            if (errno == EINTR) continue;
            /* not pollable: read blocking */
        }
        char line[4096];
        errno = 0;
        if (!fgets(line, sizeof line, stdin)) {
            if (errno == EINTR) { clearerr(stdin); if (interrupt_pending()) { interrupt_clear(); return -1; } continue; }
            return 0;
        }
        sb_puts(buf, line);
        size_t n = strlen(line);
        if (n && line[n - 1] == '\n') return 1;
        if (feof(stdin)) return 1;
        /* a line longer than the buffer: its rest follows at once */
    }
}

static int repl(int noinform)
{
#ifndef HAVE_READER
    (void)noinform;
    fputs("dessin: this build has no reader\n", stderr);
    return 1;
#else
    int tty = isatty(0);
    int edit = lineedit_usable();
    if (tty && !noinform) {
        printf("dessin %s — a Common Lisp subset. (help 'name) documents a function; Ctrl-D leaves.\n", DESSIN_VERSION);
    }
    if (edit) {
        const char *home = getenv("HOME");
        if (home && home[0]) {
            StrBuf path;
            sb_init(&path);
            sb_printf(&path, "%s/.dessin_history", home);
            lineedit_history_load(path.data);
            sb_free(&path);
        }
        lineedit_set_completion(complete_names);
    } else {
        /* no reading ahead: what the REPL has not read stays for the program's (read-line) */
        setvbuf(stdin, NULL, _IONBF, 0);
    }
    StrBuf buf;
    sb_init(&buf);
    int line_no = 0;   /* lines read so far, for locations */
    int form_line = 1;
    /* the rows on the screen above the prompt that belong to the open form, prompts
     * included, for the line editor's paren flash; none once a result was printed
     * between them */
    StrBuf above, row;
    sb_init(&above);
    sb_init(&row);
    int above_ok = 1;
    for (;;) {
        lisp_interrupted = 0;
        if (tty) {
            /* the prompt on a line of its own after output that did not end one */
            V out = lisp_stdout();
            if (lisp_stream_column(out) > 0) lisp_stream_write(out, "\n", 1);
            fflush(stdout);
        }
        size_t before = buf.len;
        const char *prompt = buf.len ? "...> " : "dessin> ";
        if (edit) lineedit_set_above(above_ok && above.len ? above.data : NULL);
        int got = repl_read_line(&edit, tty, prompt, &buf);
        if (got < 0) {
            /* Ctrl-C at the prompt drops what was typed of the form (the history keeps it) */
            history_flush();
            buf.len = 0;
            if (buf.data) buf.data[0] = 0;
            above.len = 0;
            above_ok = 1;
            if (tty && !edit) fputs("\n", stdout);
            continue;
        }
        if (got == 0) {
            if (buf.len && !tty) {
                /* an unfinished form at the end of piped input */
                sb_puts(&buf, "");
            } else {
                if (tty && !edit) fputs("\n", stdout);
                history_flush();   /* an open form left with Ctrl-D stays in the history */
                break;
            }
        } else {
            line_no++;
            if (!before) form_line = line_no;
            row.len = 0;
            sb_puts(&row, prompt);
            sb_write(&row, buf.data + before, buf.len - before);
        }
        volatile int at_eof = got == 0;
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
            GC_PROTECT(form);
            SYM(sym_minus)->value = form;
            if (lisp_run_toplevel_form(form, &r) == 0) {
                GC_PROTECT(r);
                remember_result(form, r);   /* conses only: the values stay for printing */
                print_results(r);
                GC_UNPROTECT(1);
            } else {
                lisp_report_error(last_condition);
            }
            GC_UNPROTECT(1);
        }
        if (consumed >= buf.len) { buf.len = 0; above.len = 0; above_ok = 1; history_flush(); }
        else if (consumed > 0) { above.len = 0; above_ok = 0; }
        else if (above_ok && row.len) sb_write(&above, row.data, row.len);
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
    sb_free(&above);
    sb_free(&row);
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
static int print_doc(int argc, char **argv, int from)
{
    if (from < argc) return help_doc_names(argc - from, argv + from);   /* --doc NAME... */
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
            SYM(S_STDOUT_VAR)->value = stream_make(ST_STRING_OUT, NULL, NIL, 0);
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
        builtins_describe_function(out, l.items[i]);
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

/* ---- the command line ----
 * Options are read left to right into Opts; --eval, --load, -e and -i are kept as actions,
 * run in the order given once every option is read, as SBCL runs them. An option that
 * takes a value names it in takes_value below; a new option is one more branch in
 * parse_options and, when it runs something, one more Act kind. */
enum { ACT_EVAL, ACT_PRINT, ACT_LOAD, ACT_INCLUDE };   /* --eval, -e, --load, -i */
typedef struct { int kind; const char *arg; } Act;
typedef struct {
    Act *acts; int nacts;
    int noinform, noninteractive, quit, repl;
    int printing;              /* some -e: print values, no REPL unless -i */
    const char *script;        /* --script FILE or FILE: run it and leave */
    int args_from;             /* argv index of the first of *args* (0: none) */
    int test_from, doc_from;   /* --test FILE..., --doc NAME...: the first of their words */
    int watch_from;            /* --watch FILE [ARG...]: the index of FILE */
} Opts;

static int usage_error(const char *fmt, const char *arg)
{
    fputs("dessin: ", stderr);
    fprintf(stderr, fmt, arg);
    fputc('\n', stderr);
    fputs(usage, stderr);
    return 2;
}

static int takes_value(const char *a)
{
    return !strcmp(a, "--eval") || !strcmp(a, "--load") || !strcmp(a, "-e") || !strcmp(a, "-i");
}

/* 0, 2 after a usage error, or -1 when --help or --version has been answered */
static int parse_options(int argc, char **argv, Opts *o)
{
    memset(o, 0, sizeof *o);
    o->acts = calloc((size_t)argc, sizeof(Act));
    if (!o->acts) return 2;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (takes_value(a)) {
            if (i + 1 >= argc) return usage_error("%s needs an argument", a);
            int kind = !strcmp(a, "--eval") ? ACT_EVAL : !strcmp(a, "-e") ? ACT_PRINT
                     : !strcmp(a, "--load") ? ACT_LOAD : ACT_INCLUDE;
            o->acts[o->nacts++] = (Act){ kind, argv[++i] };
            if (kind == ACT_PRINT) o->printing = 1;
            if (kind == ACT_INCLUDE) {   /* -i FILE [ARG...]: the rest are *args* */
                o->repl = 1;
                if (i + 1 < argc) o->args_from = i + 1;
                return 0;
            }
        } else if (!strcmp(a, "--noinform")) o->noinform = 1;
        else if (!strcmp(a, "--non-interactive")) o->noninteractive = 1;
        else if (!strcmp(a, "--quit")) o->quit = 1;
        else if (!strcmp(a, "--help") || !strcmp(a, "-h")) { fputs(usage, stdout); return -1; }
        else if (!strcmp(a, "--version")) { printf("dessin %s\n", DESSIN_VERSION); return -1; }
        else if (!strcmp(a, "--test")) {
            if (i + 1 >= argc) return usage_error("%s needs at least one FILE", a);
            o->test_from = i + 1;
            return 0;
        } else if (!strcmp(a, "--watch")) {
            o->watch_from = i + 1;
            return 0;
        } else if (!strcmp(a, "--doc")) {
            o->doc_from = i + 1;
            return 0;
        } else if (!strcmp(a, "--script")) {
            /* as SBCL: the file (standard input without one), then the user's words */
            o->script = i + 1 < argc ? argv[i + 1] : "-";
            if (i + 2 < argc) o->args_from = i + 2;
            return 0;
        } else if (!strcmp(a, "--end-toplevel-options")) {
            if (i + 1 < argc) o->args_from = i + 1;
            return 0;
        } else if (a[0] == '-' && a[1]) {
            return usage_error("unknown option %s", a);
        } else {
            o->script = a;            /* FILE [ARG...] */
            if (i + 1 < argc) o->args_from = i + 1;
            return 0;
        }
    }
    return 0;
}

static int run_script_file(const char *path)
{
    FILE *fp = strcmp(path, "-") ? fopen(path, "r") : stdin;
    if (!fp) { fprintf(stderr, "dessin: cannot open %s\n", path); return 2; }
    int st = lisp_run_script(fp, path);
    if (fp != stdin) fclose(fp);
    fflush(stdout);
    return st;
}

/* Runs one --eval, -e, --load or -i; 0, or 1 after an error (reported). */
static int run_action(const Act *a)
{
    if (a->kind == ACT_EVAL) return lisp_run_eval_option(a->arg);
    if (a->kind == ACT_PRINT) return lisp_run_string(a->arg, "-e", 1, NULL);
    FILE *fp = fopen(a->arg, "r");
    if (!fp) {
        fprintf(stderr, "dessin: cannot open %s\n", a->arg);
        return a->kind == ACT_INCLUDE ? 2 : 1;   /* -i FILE: a usage error, as before */
    }
    size_t depth = special_top;   /* *load-pathname* is the file's only while it loads */
    int st = lisp_run_script(fp, a->arg);
    special_unbind_to(depth);
    fclose(fp);
    return st;
}

static void install_sigint(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = sigint_handler;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);   /* no SA_RESTART: a Ctrl-C at the prompt ends the wait */
}

static int real_main(int argc, char **argv)
{
    int view_rc = view_cli_options(&argc, &argv);   /* --port N, the viewer's port */
    if (view_rc) return view_rc;
    lisp_set_library_dir(DESSIN_LISPDIR);
    lisp_init(argc, argv);
    /* Ctrl-C stops C work and evaluation alike with the error "interrupted": the REPL goes
     * back to its prompt, a script ends; a file being written is never left half-made */
    install_sigint();
    repl_vars_init();
    Opts o;
    int rc = parse_options(argc, argv, &o);
    if (rc) { free(o.acts); return rc < 0 ? 0 : rc; }
    if (o.test_from) { free(o.acts); return run_tests(argc, argv, o.test_from); }
    if (o.doc_from) { free(o.acts); return print_doc(argc, argv, o.doc_from); }
    if (o.watch_from) { free(o.acts); return view_watch_main(argc, argv, o.watch_from); }
    if (o.args_from) SYM(S_ARGS)->value = args_after(argc, argv, o.args_from);
    for (int i = 0; i < o.nacts; i++) {
        int st = run_action(&o.acts[i]);
        if (!st) continue;
        if (st == 2) { free(o.acts); return 2; }
        /* an unhandled error: -e, --non-interactive and a script leave with 1; otherwise
         * the REPL starts, where SBCL's debugger would, skipping the options after it */
        if (o.acts[i].kind == ACT_INCLUDE) break;   /* -i: the REPL follows anyway */
        if (o.printing || o.noninteractive || o.quit || o.script) { free(o.acts); return 1; }
        break;
    }
    int printing = o.printing, include = o.repl, leave = o.noninteractive || o.quit;
    const char *script = o.script;
    free(o.acts);
    fflush(stdout);
    if (script) return run_script_file(script);
    if (leave || (printing && !include)) return 0;
    return repl(o.noinform);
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
