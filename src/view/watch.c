/* watch.c — `dessin --watch FILE [ARG...]`: runs FILE, then again each time FILE or a file
 * it loaded or required changes (modification times polled four times a second), with a
 * one-line header per run. An error is reported with its location as a script's is, and
 * shown as a banner on the open viewer pages, which keep the last good model; a good run
 * takes the banner away. The page's requests are served while the watch waits. Ctrl-C
 * ends the watch. Also `--port N`, the viewer's first port. */
#include "view/view.h"
#include "lisp/core.h"
#include "lisp/eval.h"
#include "base/interrupt.h"
#include "base/waitio.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>


int view_cli_options(int *argc, char ***argv)
{
    char **av = *argv;
    if (*argc < 2 || strcmp(av[1], "--port")) return 0;
    char *end = NULL;
    long p = *argc >= 3 ? strtol(av[2], &end, 10) : 0;
    if (*argc < 3 || !*av[2] || *end || p < 1 || p > 65535) {
        fprintf(stderr, "dessin: --port needs a port number from 1 to 65535\n");
        return 2;
    }
    view_set_port((int)p);
    av[2] = av[0];
    *argv = av + 2;
    *argc -= 2;
    return 0;
}

/* ----- the files a run read ---------------------------------------------------------------- */

typedef struct Watched {
    char *path;
    int ok;                      /* it existed when last looked at */
    struct timespec mtime;
    off_t size;
    ino_t ino;
} Watched;

static Watched *files;
static int nfiles, capfiles;

static void look(Watched *w)
{
    struct stat st;
    w->ok = stat(w->path, &st) == 0;
    if (!w->ok) return;
    w->mtime = st.st_mtim;
    w->size = st.st_size;
    w->ino = st.st_ino;
}

static int changed(const Watched *w)
{
    struct stat st;
    int ok = stat(w->path, &st) == 0;
    if (ok != w->ok) return 1;
    if (!ok) return 0;
    return st.st_mtim.tv_sec != w->mtime.tv_sec || st.st_mtim.tv_nsec != w->mtime.tv_nsec
        || st.st_size != w->size || st.st_ino != w->ino;
}

static void watch_file(const char *path)
{
    for (int i = 0; i < nfiles; i++)
        if (!strcmp(files[i].path, path)) return;
    Watched *grown = view_grow(files, &capfiles, nfiles, sizeof *grown, 16);
    if (!grown) return;
    files = grown;
    Watched *w = &files[nfiles];
    w->path = strdup(path);
    if (!w->path) return;
    look(w);
    nfiles++;
}

static void forget_files(void)
{
    for (int i = 0; i < nfiles; i++) free(files[i].path);
    nfiles = 0;
}

/* LOAD and REQUIRE, wrapped while watching: each notes the file it reads, then does what
 * the original does. The originals are kept as values of internal symbols (so rooted). */
static V orig_load, orig_require, modules0;   /* registered GC roots */

DEFUN("LOAD", watch_load, 1, -1, "(filespec &key verbose print if-does-not-exist)",
      "Read and evaluate the forms of the file FILESPEC one at a time; return T. (Under\n"
      "--watch, the file is watched too.)")
{
    if (IS_STRING(argv[0])) watch_file(STR(argv[0])->data);
    return lisp_funcall(orig_load, argc, argv);
}

DEFUN("REQUIRE", watch_require, 1, 2, "(module &optional pathname)",
      "Load the library file MODULE.lisp from the library folder, unless it was already\n"
      "required. (Under --watch, the file is watched too.)")
{
    const char *nm = lisp_designator_name(argv[0]);
    if (argc > 1 && IS_STRING(argv[1])) watch_file(STR(argv[1])->data);
    else if (nm && strlen(nm) < 200) {
        char path[4096], low[256];
        size_t n = strlen(nm);
        for (size_t i = 0; i <= n; i++) low[i] = (char)((nm[i] >= 'A' && nm[i] <= 'Z') ? nm[i] + 32 : nm[i]);
        snprintf(path, sizeof path, "%s/%s.lisp", lisp_library_dir(), low);
        watch_file(path);
    }
    return lisp_funcall(orig_require, argc, argv);
}

static volatile sig_atomic_t stop_watch;

static void on_sigint(int sig)
{
    (void)sig;
    stop_watch = 1;
    lisp_interrupted = 1;
    interrupt_raise();
}

static void banner_for(const char *file)
{
    V m = lisp_condition_message(last_condition);
    const char *ef;
    int el, ec;
    StrBuf b;
    sb_init(&b);
    if (eval_error_location(&ef, &el, &ec)) sb_printf(&b, "%s:%d:%d: error: %s", ef, el, ec, STR(m)->data);
    else sb_printf(&b, "%s: error: %s", file, STR(m)->data);
    sb_puts(&b, "\n(the page keeps the last good model)");
    view_set_banner(b.data);
    sb_free(&b);
}

int view_watch_main(int argc, char **argv, int first)
{
    if (first >= argc) {
        fputs("dessin: --watch needs a FILE\n", stderr);
        return 2;
    }
    const char *file = argv[first];
    V args = NIL;
    GC_PROTECT(args);
    for (int i = argc; i-- > first + 1;) args = lisp_cons(lisp_make_cstring(argv[i]), args);
    SYM(S_ARGS)->value = args;
    GC_UNPROTECT(1);
    gc_add_root(&orig_load);
    gc_add_root(&orig_require);
    gc_add_root(&modules0);
    orig_load = SYM(lisp_intern("LOAD"))->function;
    orig_require = SYM(lisp_intern("REQUIRE"))->function;
    REGISTER(watch_load);
    REGISTER(watch_require);
    V modules = lisp_intern("*MODULES*");
    modules0 = SYM(modules)->value;

    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);

    int status = 0;
    for (int run = 1; !stop_watch; run++) {
        /* every run requires its library files afresh, so a changed one is read again */
        SYM(modules)->value = modules0;
        forget_files();
        watch_file(file);
        time_t now = time(NULL);
        struct tm tm;
        localtime_r(&now, &tm);
        printf(";; --watch run %d of %s at %02d:%02d:%02d\n", run, file, tm.tm_hour, tm.tm_min, tm.tm_sec);
        fflush(stdout);
        FILE *fp = fopen(file, "r");
        if (!fp) {
            fprintf(stderr, "dessin: cannot open %s\n", file);
            status = 1;
        } else {
            status = lisp_run_script(fp, file);
            fclose(fp);
            if (status) banner_for(file);
            else view_set_banner(NULL);
        }
        fflush(stdout);
        fflush(stderr);
        /* the files as they were read (a file edited during the run counts as changed) */
        for (;;) {
            if (stop_watch) break;
            waitio_readable(-1, 250);
            if (stop_watch) break;
            int any = 0;
            for (int i = 0; i < nfiles && !any; i++) any = changed(&files[i]);
            if (!any) continue;
            /* an editor's save may take several writes: wait until the files hold still */
            for (int settled = 0; !settled && !stop_watch;) {
                for (int i = 0; i < nfiles; i++) look(&files[i]);
                waitio_readable(-1, 120);
                settled = 1;
                for (int i = 0; i < nfiles && settled; i++) settled = !changed(&files[i]);
            }
            break;
        }
    }
    lisp_interrupted = 0;
    interrupt_clear();
    fputs(";; --watch ended\n", stdout);
    fflush(stdout);
    forget_files();
    free(files);
    return status;
}
