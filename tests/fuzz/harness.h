/* harness.h — what the libFuzzer targets over the interpreter share: start dessin once in a
 * scratch folder (stdout and stdin on /dev/null, QUIT, EXIT and SLEEP taken away), then run
 * a text form by form, each form with a CPU budget enforced through the interrupt flag
 * (lisp_interrupted, as Ctrl-C sets it). After each text the standard definitions are put
 * back and the interpreter's stacks must be where they were; any error must be a condition
 * with a type and a message. A broken invariant aborts, which libFuzzer reports as a crash. */
#ifndef DESSIN_FUZZ_HARNESS_H
#define DESSIN_FUZZ_HARNESS_H

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>
#include <unistd.h>

#include "lisp/core.h"
#include "lisp/eval.h"
#include "lisp/reader.h"

#ifndef FUZZ_FORM_BUDGET_MS
#define FUZZ_FORM_BUDGET_MS 250       /* CPU time one form may take before it is interrupted */
#endif

void symbols_each(void (*fn)(V sym, void *ctx), void *ctx);

static V fz_saved;
static size_t fz_nsaved;

static void fz_count(V sym, void *ctx) { (void)sym; (*(size_t *)ctx)++; }
static void fz_save(V sym, void *ctx)
{
    size_t *i = ctx;
    if (*i + 4 > VEC(fz_saved)->len) return;
    /* the exits and the waits are no use to a fuzzer: they end or stall the process */
    const char *nm = STR(SYM(sym)->name)->data;
    if (!strcmp(nm, "QUIT") || !strcmp(nm, "EXIT") || !strcmp(nm, "SLEEP")) SYM(sym)->function = UNBOUND;
    VEC(fz_saved)->items[(*i)++] = sym;
    VEC(fz_saved)->items[(*i)++] = SYM(sym)->function;
    VEC(fz_saved)->items[(*i)++] = SYM(sym)->value;
    VEC(fz_saved)->items[(*i)++] = MAKE_FIXNUM(SYM(sym)->h.flags);
}
static void fz_restore(void)
{
    V *it = VEC(fz_saved)->items;
    for (size_t i = 0; i < fz_nsaved; i += 4) {
        Symbol *s = SYM(it[i]);
        s->function = it[i + 1];
        s->value = it[i + 2];
        s->h.flags = (uint16_t)FIXNUM_VAL(it[i + 3]);
    }
}

static void fz_on_prof(int sig) { (void)sig; lisp_interrupted = 1; }
static void fz_arm(int ms)
{
    /* (installed at every arming: the fuzzing engine sets its own handlers after start-up) */
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = fz_on_prof;
    sa.sa_flags = SA_RESTART;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGPROF, &sa, NULL);
    struct itimerval it = { { 0, 0 }, { ms / 1000, (ms % 1000) * 1000 } };
    lisp_interrupted = 0;
    setitimer(ITIMER_PROF, &it, NULL);
}
static void fz_disarm(void)
{
    struct itimerval it = { { 0, 0 }, { 0, 0 } };
    setitimer(ITIMER_PROF, &it, NULL);
    lisp_interrupted = 0;
}

static void fz_run_text(const char *text, size_t len);

/* The scratch folder goes when the process ends (fork mode starts many). */
static char fz_dir[256];
static void fz_remove_dir(void)
{
    char cmd[300];
    if (!fz_dir[0] || strchr(fz_dir, '\'')) return;
    if (chdir("/") != 0) return;
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", fz_dir);
    if (system(cmd) != 0) fprintf(stderr, "fuzz: %s left behind\n", fz_dir);
}

/* Start-up; setup (or NULL), Lisp text run before the definitions are saved, so that what it
 * defines is put back after each input too. */
static void fz_init_with(const char *setup)
{
    static char *argv[] = { "dessin-fuzz", NULL };
    char dir[256];
    const char *tmp = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/dessin-fuzz-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(dir) || chdir(dir) != 0) { perror("fuzz: scratch folder"); abort(); }
    snprintf(fz_dir, sizeof fz_dir, "%s", dir);
    atexit(fz_remove_dir);
    if (!freopen("/dev/null", "r", stdin) || !freopen("/dev/null", "w", stdout)) abort();
    lisp_init(1, argv);
    if (setup) {
        ReadSource src;
        reader_source_text(&src, "setup", setup, strlen(setup), 0);
        for (;;) {
            V form = NIL;
            ExitFrame f;
            frame_push(&f, FR_TOPLEVEL, NIL);
            if (setjmp(f.jb)) { frame_restore(&f); fprintf(stderr, "fuzz: the setup failed\n"); abort(); }
            int k = reader_read(&src, 0, &form);
            frame_pop(&f);
            if (k != READ_FORM) break;
            if (lisp_run_toplevel_form(form, NULL)) { fprintf(stderr, "fuzz: the setup failed\n"); abort(); }
        }
    }
    size_t n = 0;
    symbols_each(fz_count, &n);
    fz_saved = lisp_make_vector(4 * n + 64, NIL);
    GC_PROTECT(fz_saved);
    symbols_each(fz_save, &fz_nsaved);
}

static inline void fz_init(void) { fz_init_with(NULL); }

static void fz_check_condition(V c)
{
    const char *ty = lisp_condition_type_name(c);
    V m = lisp_condition_message(c);
    if (!ty || !*ty || !IS_STRING(m)) {
        fprintf(stderr, "fuzz: a condition without a type or a message\n");
        abort();
    }
}

/* Read and evaluate TEXT form by form; the first reader error ends it. */
static void fz_run_text(const char *text, size_t len)
{
    size_t roots = gc_root_top, specials = special_top;
    V *sp = vs_sp;
    int depth = call_depth;
    ExitFrame *top = exit_top;
    ReadSource src;
    reader_source_text(&src, "fuzz", text, len, 0);
    for (int forms = 0; forms < 64; forms++) {
        V form = NIL;
        ExitFrame f;
        fz_arm(FUZZ_FORM_BUDGET_MS);
        frame_push(&f, FR_TOPLEVEL, NIL);
        if (setjmp(f.jb)) {
            frame_restore(&f);
            fz_disarm();
            fz_check_condition(last_condition);
            break;
        }
        int k = reader_read(&src, 0, &form);
        frame_pop(&f);
        if (k != READ_FORM) { fz_disarm(); break; }
        GC_PROTECT(form);
        V r = NIL;
        int failed = lisp_run_toplevel_form(form, &r);
        fz_disarm();
        if (failed) fz_check_condition(last_condition);
        else {
            StrBuf b;
            sb_init(&b);
            lisp_print_to(&b, r, 1);
            sb_free(&b);
        }
        GC_UNPROTECT(1);
    }
    fz_restore();
    if (gc_root_top != roots || special_top != specials || vs_sp != sp || call_depth != depth
        || exit_top != top) {
        fprintf(stderr, "fuzz: the interpreter's stacks were not restored\n");
        abort();
    }
}

#endif
