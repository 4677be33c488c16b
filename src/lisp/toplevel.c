/* toplevel.c — evaluation of top-level forms as scripts, load and the REPL need it: read one
 * form at a time (so output comes before a later reader error), remember where each form
 * started, catch any error at the top and report it as FILE:LINE:COL: error: MESSAGE. */
#include "lisp/core.h"
#include "lisp/eval.h"
#include "lisp/toplevel.h"
#include "lisp/help.h"
#include "lisp/pprint.h"
#if __has_include("lisp/reader.h")
#include "lisp/reader.h"
#define HAVE_READER 1
#endif
#include <stdlib.h>
#include <string.h>


/* the start of the top-level form being evaluated, for error messages */
typedef struct { char file[512]; int line, col; } Location;
static Location cur_loc = { "", 0, 0 };

void lisp_set_location(const char *file, int line, int col)
{
    snprintf(cur_loc.file, sizeof cur_loc.file, "%s", file ? file : "");
    cur_loc.line = line;
    cur_loc.col = col;
}

/* "FILE:LINE:COL: error: MESSAGE" and the backtrace, on stderr */
void lisp_report_error(V condition)
{
    fflush(stdout);
    V m = lisp_condition_message(condition);
    const char *msg = STR(m)->data;
    /* reader errors carry their own location at the front: FILE:LINE:COL: text */
    const char *q = strstr(msg, ": ");
    if (q) {
        const char *p = q;
        int digits = 0, colons = 0;
        while (p > msg && colons < 2) {
            p--;
            if (*p >= '0' && *p <= '9') digits++;
            else if (*p == ':' && digits) { colons++; digits = 0; }
            else break;
        }
        if (colons == 2) {
            fprintf(stderr, "%.*s: error: %s\n", (int)(q - msg), msg, q + 2);
            goto trace;
        }
    }
    const char *ef;
    int el, ec;
    if (eval_error_location(&ef, &el, &ec)) fprintf(stderr, "%s:%d:%d: error: %s\n", ef, el, ec, msg);
    else if (cur_loc.line > 0) fprintf(stderr, "%s:%d:%d: error: %s\n", cur_loc.file, cur_loc.line, cur_loc.col, msg);
    else fprintf(stderr, "%s: error: %s\n", cur_loc.file[0] ? cur_loc.file : "dessin", msg);
trace:
    if (condition_backtrace()[0]) fprintf(stderr, "  backtrace: %s\n", condition_backtrace());
    fflush(stderr);
}

/* The values of the form just evaluated (R and mv_values), each printed with prin1 on a line
 * of its own, as the REPL and -e show results. */
void toplevel_print_values(V r)
{
    int n = mv_count;
    V out = lisp_stdout();
    for (int i = 0; i < n; i++) {
        V v = i == 0 ? r : mv_values[i];
        if (STREAM(out)->column) lisp_stream_write(out, "\n", 1);
        StrBuf b;
        sb_init(&b);
        pp_print_at(&b, v, 1, 0);
        sb_putc(&b, '\n');
        lisp_stream_write(out, b.data, b.len);
        sb_free(&b);
    }
}

/* Evaluate FORM with a top-level catch. Returns 0, or 1 after an error (last_condition). */
int lisp_run_toplevel_form(V form, V *result)
{
    ExitFrame f;
    GC_PROTECT(form);
    frame_push(&f, FR_TOPLEVEL, NIL);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        GC_UNPROTECT(1);
        return 1;
    }
    eval_begin_toplevel();
    V r = lisp_eval(form);
    frame_pop(&f);
    GC_UNPROTECT(1);
    if (result) *result = r;
    return 0;
}

#ifdef HAVE_READER
static void note_form_location(V form, ReadSource *src, int line, int col)
{
    const char *f;
    int l, c;
    if (IS_CONS(form) && reader_location(form, &f, &l, &c)) lisp_set_location(f, l, c);
    else lisp_set_location(src->file, line, col);
}

/* Read and evaluate a stream of forms. Errors propagate; the file is closed and the
 * location restored on the way out. */
int toplevel_load_stream(FILE *fp, const char *name)
{
    Location saved = cur_loc;
    ReadSource src;
    reader_source_file(&src, name, fp);
    ExitFrame f;
    size_t depth = special_top;
    special_bind(S_LOAD_PATHNAME, lisp_make_cstring(name));
    special_bind(lisp_intern("*LOAD-TRUENAME*"), SYM(S_LOAD_PATHNAME)->value);
    frame_push(&f, FR_UNWIND, NIL);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        fclose(fp);
        unwind_to(f.target, f.result);
    }
    for (;;) {
        V form = NIL;
        int line = src.line, col = src.col;
        int k = reader_read(&src, READ_TRACK, &form);
        if (k != READ_FORM) break;
        note_form_location(form, &src, line, col);
        GC_PROTECT(form);
        eval_begin_toplevel();
        lisp_eval(form);
        GC_UNPROTECT(1);
    }
    frame_pop(&f);
    special_unbind_to(depth);
    fclose(fp);
    cur_loc = saved;
    return 0;
}

int lisp_load_file(const char *path)
{
    FILE *fp = fopen(path, "r");
    if (!fp) lisp_error("FILE-ERROR", "LOAD: cannot open %s", path);
    return toplevel_load_stream(fp, path);
}

/* A script: each form at the top level; the first error ends it. Returns the exit status. */
/* "#!/usr/bin/env dessin" as the first line of an executable script is skipped */
static void skip_shebang(FILE *fp, ReadSource *src)
{
    int c1 = getc(fp);
    if (c1 == '#') {
        int c2 = getc(fp);
        if (c2 == '!') {
            int c;
            while ((c = getc(fp)) != EOF && c != '\n') {}
            src->line = 2;
            return;
        }
        if (c2 != EOF) ungetc(c2, fp);
        /* two characters of push-back are not portable: keep the '#' for the reader */
        src->peeked = '#';
        return;
    }
    if (c1 != EOF) ungetc(c1, fp);
}

/* The next form of a script or string, read under a top-level frame (begin: as a new
 * top-level form for the evaluator): READ_FORM with *form set and its location noted,
 * READ_EOF, or -1 after reporting a reader error. */
static int read_toplevel_form(ReadSource *src, V *form, int begin)
{
    int line = src->line, col = src->col;
    ExitFrame f;
    frame_push(&f, FR_TOPLEVEL, NIL);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        lisp_report_error(last_condition);
        return -1;
    }
    if (begin) eval_begin_toplevel();
    int k = reader_read(src, READ_TRACK, form);
    frame_pop(&f);
    if (k == READ_FORM) note_form_location(*form, src, line, col);
    return k;
}

int lisp_run_script(FILE *fp, const char *name)
{
    ReadSource src;
    reader_source_file(&src, name, fp);
    skip_shebang(fp, &src);
    special_bind(S_LOAD_PATHNAME, lisp_make_cstring(name));
    for (;;) {
        V form = NIL;
        int k = read_toplevel_form(&src, &form, 1);
        if (k < 0) return 1;
        if (k != READ_FORM) break;
        if (lisp_run_toplevel_form(form, NULL)) {
            lisp_report_error(last_condition);
            return 1;
        }
    }
    fflush(stdout);
    return 0;
}

/* Forms from a string (-e). print_values: print each form's values with prin1. */
int lisp_run_string(const char *text, const char *name, int print_values, V *last)
{
    ReadSource src;
    reader_source_text(&src, name, text, strlen(text), 0);
    for (;;) {
        V form = NIL;
        int k = read_toplevel_form(&src, &form, 0);
        if (k < 0) return 1;
        if (k != READ_FORM) break;
        V r = NIL;
        if (lisp_run_toplevel_form(form, &r)) {
            lisp_report_error(last_condition);
            return 1;
        }
        if (last) *last = r;
        if (print_values) toplevel_print_values(r);
    }
    return 0;
}

/* An --eval option, as SBCL takes it: exactly one form, evaluated. Returns 0, or 1 after an
 * error (reported): none, more than one, a reader error or the form's own. */
int lisp_run_eval_option(const char *text)
{
    ReadSource src;
    reader_source_text(&src, "--eval", text, strlen(text), 0);
    V form = NIL, more = NIL;
    GC_PROTECT(form);
    GC_PROTECT(more);
    ExitFrame f;
    frame_push(&f, FR_TOPLEVEL, NIL);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        GC_UNPROTECT(2);
        lisp_set_location("--eval", 0, 0);
        lisp_report_error(last_condition);
        return 1;
    }
    int k = reader_read(&src, READ_TRACK, &form);
    if (k != READ_FORM) lisp_error("END-OF-FILE", "no expression in --eval option: \"%s\"", text);
    if (reader_read(&src, 0, &more) == READ_FORM)
        lisp_error("ERROR", "multiple expressions in --eval option: \"%s\"", text);
    frame_pop(&f);
    note_form_location(form, &src, 1, 1);
    int rc = lisp_run_toplevel_form(form, NULL);
    GC_UNPROTECT(2);
    if (rc) lisp_report_error(last_condition);
    return rc;
}

#else
int lisp_run_eval_option(const char *text)
{
    (void)text;
    fputs("--eval: error: this build has no reader\n", stderr);
    return 1;
}
int toplevel_load_stream(FILE *fp, const char *name)
{
    fclose(fp);
    lisp_error("ERROR", "LOAD: %s: this build has no reader", name);
}
int lisp_load_file(const char *path) { lisp_error("ERROR", "LOAD: %s: this build has no reader", path); }
int lisp_run_script(FILE *fp, const char *name)
{
    (void)fp;
    fprintf(stderr, "%s: error: this build has no reader\n", name);
    return 1;
}
int lisp_run_string(const char *text, const char *name, int print_values, V *last)
{
    (void)text; (void)print_values; (void)last;
    fprintf(stderr, "%s: error: this build has no reader\n", name);
    return 1;
}
#endif

DEFUN("%FORM-LOCATION", form_location, 1, 1, "(form)",
      "Where FORM was read, as \"FILE:LINE\", if it is part of the form being loaded; else NIL.")
{
#ifdef HAVE_READER
    const char *f;
    int l, c;
    if (IS_CONS(argv[0]) && reader_location(argv[0], &f, &l, &c)) {
        char buf[600];
        snprintf(buf, sizeof buf, "%s:%d", f, l);
        return lisp_make_cstring(buf);
    }
#endif
    return NIL;
}

void init_toplevel(void)
{
    REGISTER(form_location);
    init_help();
}
