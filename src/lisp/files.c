/* files.c — file and string streams for scripts: open/close (with-open-file's output written
 * to a temporary renamed over the file at close, so an error mid-write leaves the old file),
 * read-line/read-char/read from any input stream, probe-file, delete-file, and the macros
 * with-open-file and with-input-from-string. */
#define _XOPEN_SOURCE 700   /* realpath */
#include "lisp/files.h"
#include "lisp/core.h"
#include "reader.h"
#include "geom/filereplace.h"
#include "geom/mesh.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>


/* ---- output files written atomically ------------------------------------------------ */

/* WITH-OPEN-FILE's output streams, written through the kernel's atomic replace (a symbolic
 * link written through, the old file's mode and owner kept, data on the disk before the
 * rename, the temporary removed on failure, SIGINT and SIGTERM) */
typedef struct { Stream *stream; AtomicFile af; } Pending;
static Pending *pending;
static size_t npending, cap_pending;

static Pending *find_pending(Stream *s)
{
    for (size_t i = 0; i < npending; i++)
        if (pending[i].stream == s && pending[i].af.f == s->fp) return &pending[i];
    return NULL;
}

static void drop_pending(Pending *p) { *p = pending[--npending]; }

_Noreturn static void file_error(const char *fn, const char *path, const char *what)
{
    lisp_error("FILE-ERROR", "%s: %s %s: %s", fn, what, path, strerror(errno));
}

static const char *path_arg(const char *fn, V p)
{
    if (!IS_STRING(p)) lisp_type_error(fn, "PATHNAME", p, "STRING");
    /* the C library would stop at a NUL and open another file than the one named */
    if (strlen(STR(p)->data) != STR(p)->len)
        lisp_error("FILE-ERROR", "%s: the pathname holds a NUL character", fn);
    return STR(p)->data;
}

static int file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* output onto a name ending in / or naming a directory: say so, not "No such file" */
static void refuse_directory(const char *fn, const char *path)
{
    size_t n = strlen(path);
    struct stat st;
    if (n && path[n - 1] == '/')
        lisp_error("FILE-ERROR", "%s: cannot write %s: the name ends in / (a folder's name, not "
                   "a file's)", fn, path);
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        errno = EISDIR;
        file_error(fn, path, "cannot write");
    }
}

static int kw_is(V v, const char *name)
{
    return IS_SYMBOL(v) && (SYM(v)->h.flags & SYM_KEYWORD) && strcmp(STR(SYM(v)->name)->data, name) == 0;
}

static const char *kw_name(V v) { return IS_SYMBOL(v) ? STR(SYM(v)->name)->data : "?"; }

/* OPEN of a file that does not exist, by its :if-does-not-exist DNE: 1 when OPEN returns NIL,
 * 0 for :CREATE; :ERROR and any other value signal. */
static int open_missing(const char *path, V dne)
{
    if (NILP(dne)) return 1;
    if (kw_is(dne, "ERROR")) { errno = ENOENT; file_error("OPEN", path, "cannot open"); }
    if (!kw_is(dne, "CREATE"))
        lisp_error("PROGRAM-ERROR", "OPEN: bad :IF-DOES-NOT-EXIST %s", kw_name(dne));
    return 0;
}

/* OPEN writes straight to the file, as SBCL does; WITH-OPEN-FILE opens through
 * %OPEN-ATOMIC, whose output goes to a temporary that replaces the file at close. Both take
 * OPEN's keywords and report errors as OPEN. */
static struct BuiltinSpec spec_open;
static V open_file(int argc, V *argv, int atomic)
{
    V k[5];
    lisp_keys(&spec_open, argc, argv, 1, k);
    const char *path = path_arg("OPEN", argv[0]);
    V dir = k[0] == UNBOUND ? lisp_keyword("INPUT") : k[0];
    int exists = file_exists(path);
    if (kw_is(dir, "INPUT")) {
        V dne = k[2] == UNBOUND ? lisp_keyword("ERROR") : k[2];
        if (!exists) {
            if (open_missing(path, dne)) return NIL;
            FILE *c = fopen(path, "a");
            if (!c) file_error("OPEN", path, "cannot create");
            fclose(c);
        }
        FILE *fp = fopen(path, "r");
        if (!fp) file_error("OPEN", path, "cannot open");
        return stream_make(ST_FILE_IN, fp, argv[0], 1);
    }
    if (!kw_is(dir, "OUTPUT"))
        lisp_error("PROGRAM-ERROR", "OPEN: :DIRECTION %s is not supported (use :INPUT or :OUTPUT)",
                   kw_name(dir));
    refuse_directory("OPEN", path);
    V ie = k[1] == UNBOUND ? lisp_keyword("ERROR") : k[1];
    V dne = k[2] == UNBOUND ? lisp_keyword("CREATE") : k[2];
    if (!exists) {
        if (open_missing(path, dne)) return NIL;
    } else {
        if (NILP(ie)) return NIL;
        if (kw_is(ie, "ERROR")) { errno = EEXIST; file_error("OPEN", path, "cannot open"); }
        if (kw_is(ie, "APPEND") || kw_is(ie, "OVERWRITE")) {
            FILE *fp = fopen(path, kw_is(ie, "APPEND") ? "a" : "r+");
            if (!fp) file_error("OPEN", path, "cannot open");
            return stream_make(ST_FILE_OUT, fp, argv[0], 1);
        }
        if (!(kw_is(ie, "SUPERSEDE") || kw_is(ie, "NEW-VERSION") || kw_is(ie, "RENAME") ||
              kw_is(ie, "RENAME-AND-DELETE")))
            lisp_error("PROGRAM-ERROR", "OPEN: bad :IF-EXISTS %s", kw_name(ie));
    }
    if (!atomic) {
        FILE *fp = fopen(path, "w");
        if (!fp) file_error("OPEN", path, "cannot write");
        return stream_make(ST_FILE_OUT, fp, argv[0], 1);
    }
    if (npending == cap_pending) pending = lisp_grow(pending, &cap_pending, sizeof *pending, 8);
    AtomicFile af;
    if (atomic_open(&af, path)) lisp_error("FILE-ERROR", "OPEN: %s", geom_error_message());
    /* CLOSE hands the FILE back to atomic_commit or atomic_abort; a stream collected
     * unclosed is aborted (files_stream_freed) */
    V s = stream_make(ST_FILE_OUT, af.f, argv[0], 1);
    pending[npending++] = (Pending){ STREAM(s), af };
    return s;
}

/* the collector frees an output stream never closed: its temporary goes, the file stays */
void files_stream_freed(Stream *s)
{
    Pending *p = find_pending(s);
    if (!p) return;
    AtomicFile af = p->af;
    drop_pending(p);
    s->fp = NULL;
    atomic_abort(&af);
}

DEFUN("OPEN", open, 1, -1,
      "(filename &key direction if-exists if-does-not-exist element-type external-format)",
      "Open the file FILENAME for :INPUT (the default) or :OUTPUT (:IF-EXISTS :ERROR, "
      ":SUPERSEDE, :APPEND, :OVERWRITE or NIL) and return a stream.")
{ return open_file(argc, argv, 0); }

DEFUN("%OPEN-ATOMIC", open_atomic, 1, -1,
      "(filename &key direction if-exists if-does-not-exist element-type external-format)",
      "OPEN for WITH-OPEN-FILE: new output goes to a temporary beside the file, which "
      "replaces it when the stream is closed (and is deleted if the body exits abnormally).")
{ return open_file(argc, argv, 1); }

static V input_stream(const char *fn, V d)
{
    if (d == UNBOUND || NILP(d) || d == T) d = SYM(lisp_intern("*STANDARD-INPUT*"))->value;
    if (!IS_STREAM(d) || (OBJ(d)->flags != ST_FILE_IN && OBJ(d)->flags != ST_STRING_IN))
        lisp_type_error(fn, "STREAM", d, "INPUT-STREAM");
    if (OBJ(d)->flags == ST_FILE_IN && !STREAM(d)->fp)
        lisp_error("STREAM-ERROR", "%s: the stream is closed", fn);
    return d;
}

DEFUN("CLOSE", close, 1, -1, "(stream &key abort)",
      "Close STREAM. An output file takes its new contents now, unless ABORT, which leaves the "
      "file as it was. Returns T.")
{
    V k[1];
    lisp_keys(self, argc, argv, 1, k);
    if (!IS_STREAM(argv[0])) lisp_type_error(self->name, "STREAM", argv[0], "STREAM");
    Stream *s = STREAM(argv[0]);
    int abort = k[0] != UNBOUND && !NILP(k[0]);
    if (!s->fp || (s->h.flags != ST_FILE_OUT && s->h.flags != ST_FILE_IN)) return T;
    if (s->fp == stdout || s->fp == stderr || s->fp == stdin) return T;
    Pending *p = find_pending(s);
    int output = s->h.flags == ST_FILE_OUT;
    if (p) {
        AtomicFile af = p->af;
        drop_pending(p);
        s->fp = NULL;
        s->owns_fp = 0;
        if (abort) atomic_abort(&af);
        else if (atomic_commit(&af)) lisp_error("FILE-ERROR", "CLOSE: %s", geom_error_message());
        return T;
    }
    /* a plain output file: the data still buffered goes now, and a failure to write it (a
     * full disk) is an error naming the system's reason */
    int err = 0;
    if (output && (fflush(s->fp) != 0 || ferror(s->fp))) err = errno ? errno : EIO;
    if (fclose(s->fp) != 0 && !err && output) err = errno;
    s->fp = NULL;
    s->owns_fp = 0;
    if (err && !abort) {
        errno = err;
        file_error(self->name, IS_STRING(s->name) ? STR(s->name)->data : "the file", "cannot write");
    }
    return T;
}

/* ---- reading ------------------------------------------------------------------------ */

static int stream_getc(Stream *s)
{
    if (s->h.flags == ST_STRING_IN) return s->pos < s->buf.len ? (unsigned char)s->buf.data[s->pos++] : EOF;
    return getc(s->fp);
}

static void stream_ungetc(Stream *s, int c)
{
    if (c == EOF) return;
    if (s->h.flags == ST_STRING_IN) { if (s->pos > 0) s->pos--; }
    else ungetc(c, s->fp);
}

static V eof_result(const char *fn, V stream, int argc, V *argv, int eof_at)
{
    int error_p = argc <= eof_at || !NILP(argv[eof_at]);
    (void)stream;
    if (error_p) lisp_error("END-OF-FILE", "%s: end of file on the stream", fn);
    return argc > eof_at + 1 ? argv[eof_at + 1] : NIL;
}

DEFUN_MV("READ-LINE", read_line, 0, 4, "(&optional stream eof-error-p eof-value recursive-p)",
         "Read a line from STREAM; the line without its newline, and true if the file ended "
         "before a newline.")
{
    V st = input_stream(self->name, argc > 0 ? argv[0] : UNBOUND);
    Stream *s = STREAM(st);
    StrBuf *b = lisp_cleanup_strbuf(self->name);   /* freed on return or error */
    int c, any = 0;
    size_t polls = 0;
    while ((c = stream_getc(s)) != EOF && c != '\n') {
        sb_putc(b, (char)c);
        any = 1;
        if ((++polls & 0xffff) == 0 && lisp_interrupted) lisp_check_interrupt();
    }
    if (c == EOF && !any) {
        V r = eof_result(self->name, st, argc, argv, 1);
        V vals[2] = { r, T };
        return lisp_values(2, vals);
    }
    V line = lisp_make_string(b->data ? b->data : "", b->len);
    V vals[2] = { line, BOOL(c == EOF) };
    return lisp_values(2, vals);
}

DEFUN("READ-CHAR", read_char, 0, 4, "(&optional stream eof-error-p eof-value recursive-p)",
      "Read one character from STREAM.")
{
    V st = input_stream(self->name, argc > 0 ? argv[0] : UNBOUND);
    int c = stream_getc(STREAM(st));
    if (c == EOF) return eof_result(self->name, st, argc, argv, 1);
    return MAKE_CHAR(c);
}

DEFUN("PEEK-CHAR", peek_char, 0, 5, "(&optional peek-type stream eof-error-p eof-value recursive-p)",
      "The next character of STREAM, left unread; with PEEK-TYPE T, after skipping whitespace.")
{
    V st = input_stream(self->name, argc > 1 ? argv[1] : UNBOUND);
    Stream *s = STREAM(st);
    int skip = argc > 0 && argv[0] == T;
    int c;
    do c = stream_getc(s); while (skip && (c == ' ' || c == '\t' || c == '\n' || c == '\r'));
    if (c == EOF) return eof_result(self->name, st, argc, argv, 2);
    stream_ungetc(s, c);
    return MAKE_CHAR(c);
}

DEFUN("UNREAD-CHAR", unread_char, 1, 2, "(character &optional stream)",
      "Put CHARACTER, the last one read, back on STREAM.")
{
    if (!IS_CHAR(argv[0])) lisp_type_error(self->name, "CHARACTER", argv[0], "CHARACTER");
    V st = input_stream(self->name, argc > 1 ? argv[1] : UNBOUND);
    stream_ungetc(STREAM(st), CHAR_VAL(argv[0]));
    return NIL;
}

DEFUN("READ", read, 0, 4, "(&optional stream eof-error-p eof-value recursive-p)",
      "Read the next form from STREAM.")
{
    V st = input_stream(self->name, argc > 0 ? argv[0] : UNBOUND);
    Stream *s = STREAM(st);
    ReadSource src;
    const char *name = IS_STRING(s->name) ? STR(s->name)->data : "stream";
    V out = NIL;
    int r;
    if (s->h.flags == ST_STRING_IN) {
        reader_source_text(&src, name, s->buf.data ? s->buf.data : "", s->buf.len, s->pos);
        r = reader_read(&src, 0, &out);
        s->pos = src.pos;
    } else {
        reader_source_file(&src, name, s->fp);
        r = reader_read(&src, 0, &out);
    }
    if (r != READ_FORM) return eof_result(self->name, st, argc, argv, 1);
    return out;
}

DEFUN("MAKE-STRING-INPUT-STREAM", make_string_input_stream, 1, 3,
      "(string &optional start end)", "A stream reading the characters of STRING.")
{
    const char *text = lisp_check_string(self->name, "STRING", argv[0]);
    size_t len = STR(argv[0])->len, start = 0, end = len;
    if (argc > 1 && !NILP(argv[1])) {
        intptr_t v = lisp_check_fixnum(self->name, "START", argv[1]);
        if (v < 0 || (size_t)v > len) lisp_type_error(self->name, "START", argv[1], "INDEX");
        start = (size_t)v;
    }
    if (argc > 2 && !NILP(argv[2])) {
        intptr_t v = lisp_check_fixnum(self->name, "END", argv[2]);
        if (v < (intptr_t)start || (size_t)v > len) lisp_type_error(self->name, "END", argv[2], "INDEX");
        end = (size_t)v;
    }
    V s = stream_make(ST_STRING_IN, NULL, NIL, 0);
    text = STR(argv[0])->data;
    sb_write(&STREAM(s)->buf, text + start, end - start);
    return s;
}

/* ---- files -------------------------------------------------------------------------- */

DEFUN("PROBE-FILE", probe_file, 1, 1, "(pathname)",
      "The absolute name of the file PATHNAME if it exists, else NIL.")
{
    (void)argc;
    const char *path = path_arg(self->name, argv[0]);
    if (!file_exists(path)) return NIL;
    char *real = realpath(path, NULL);
    if (!real) return NIL;
    return lisp_make_cstring(lisp_cleanup_push(free, real));
}

DEFUN("DELETE-FILE", delete_file, 1, 1, "(pathname)", "Delete the file PATHNAME; return T.")
{
    (void)argc;
    const char *path = path_arg(self->name, argv[0]);
    if (unlink(path) != 0) file_error(self->name, path, "cannot delete");
    return T;
}

DEFUN("FILE-LENGTH", file_length, 1, 1, "(stream)", "The length in bytes of a file stream's file.")
{
    (void)argc;
    if (!IS_STREAM(argv[0]) || !STREAM(argv[0])->fp)
        lisp_type_error(self->name, "STREAM", argv[0], "FILE-STREAM");
    struct stat st;
    fflush(STREAM(argv[0])->fp);
    if (fstat(fileno(STREAM(argv[0])->fp), &st) != 0) return NIL;
    return MAKE_FIXNUM(st.st_size);
}

/* ---- macros ------------------------------------------------------------------------- */

/* The expansions cons a little; each piece is rooted on `hold` until the whole is built. */
static V hold;
static V H(V x) { GC_PROTECT(x); hold = lisp_cons(x, hold); GC_UNPROTECT(1); return x; }
static V hcons(V a, V b) { return H(lisp_cons(a, b)); }
static V hl2(V a, V b) { return hcons(a, hcons(b, NIL)); }
static V hl3(V a, V b, V c) { return hcons(a, hl2(b, c)); }
static V sy(const char *n) { return lisp_intern(n); }

/* leading (declare ...) forms of a body go into the LET */
static void split_body(V body, V *decls, V *forms)
{
    V d = NIL;
    while (IS_CONS(body) && IS_CONS(CAR(body)) && CAR(CAR(body)) == sy("DECLARE")) {
        d = hcons(CAR(body), d);
        body = CDR(body);
    }
    V r = NIL;
    for (; IS_CONS(d); d = CDR(d)) r = hcons(CAR(d), r);
    *decls = r;
    *forms = body;
}

static V with_spec(const char *fn, V form, V *var, V *rest, V *body)
{
    if (lisp_list_length(form) < 2 || !IS_CONS(CAR(CDR(form))) || !IS_SYMBOL(CAR(CAR(CDR(form)))))
        lisp_error("PROGRAM-ERROR", "%s: the form must start (%s (VAR ...) ...)", fn, fn);
    V spec = CAR(CDR(form));
    *var = CAR(spec);
    *rest = CDR(spec);
    *body = CDR(CDR(form));
    return spec;
}

static V append2(V decls, V tail)
{
    if (!IS_CONS(decls)) return tail;
    return hcons(CAR(decls), append2(CDR(decls), tail));
}

/* (let ((var (%open-atomic ...)) (abort t)) decls
 *   (unwind-protect (multiple-value-prog1 (progn body) (setq abort nil))
 *     (when var (close var :abort abort)))) */
static V expand_with_open_file(V form)
{
    V var, rest, body, decls, forms;
    with_spec("WITH-OPEN-FILE", form, &var, &rest, &body);
    if (!IS_CONS(rest)) lisp_error("PROGRAM-ERROR", "WITH-OPEN-FILE: the file name is missing");
    split_body(body, &decls, &forms);
    V abort = H(lisp_funcall(sy("GENSYM"), 0, NULL));
    V binds = hl2(hl2(var, hcons(sy("%OPEN-ATOMIC"), rest)), hl2(abort, T));
    V protected_form = hl3(sy("MULTIPLE-VALUE-PROG1"), hcons(sy("PROGN"), forms),
                           hl3(sy("SETQ"), abort, NIL));
    V cleanup = hl3(sy("WHEN"), var,
                    hcons(sy("CLOSE"), hcons(var, hl2(lisp_keyword("ABORT"), abort))));
    V up = hl3(sy("UNWIND-PROTECT"), protected_form, cleanup);
    return hcons(sy("LET"), hcons(binds, append2(decls, hcons(up, NIL))));
}

/* (let ((var (make-string-input-stream string start end))) decls body) */
static V expand_with_input_from_string(V form)
{
    V var, rest, body, decls, forms;
    with_spec("WITH-INPUT-FROM-STRING", form, &var, &rest, &body);
    if (!IS_CONS(rest)) lisp_error("PROGRAM-ERROR", "WITH-INPUT-FROM-STRING: the string is missing");
    split_body(body, &decls, &forms);
    V start = NIL, end = NIL;
    for (V l = CDR(rest); IS_CONS(l) && IS_CONS(CDR(l)); l = CDR(CDR(l))) {
        if (kw_is(CAR(l), "START")) start = CAR(CDR(l));
        else if (kw_is(CAR(l), "END")) end = CAR(CDR(l));
        else lisp_error("PROGRAM-ERROR", "WITH-INPUT-FROM-STRING: unsupported option %s",
                        kw_name(CAR(l)));
    }
    V mk = hcons(sy("MAKE-STRING-INPUT-STREAM"), hl3(CAR(rest), start, end));
    V binds = hcons(hl2(var, mk), NIL);
    return hcons(sy("LET"), hcons(binds, append2(decls, forms)));
}

/* the expansions run no Lisp code, so `hold` needs no saving; an error leaves it to be
 * reset by the next expansion */
static V run_expander(V (*fn)(V), V form)
{
    hold = NIL;
    GC_PROTECT(hold);
    V r = fn(form);
    GC_UNPROTECT(1);
    hold = NIL;
    return r;
}

static V expand_open_file_macro(int argc, V *argv)
{ (void)argc; return run_expander(expand_with_open_file, argv[0]); }

static V expand_input_string_macro(int argc, V *argv)
{ (void)argc; return run_expander(expand_with_input_from_string, argv[0]); }

void init_files(void)
{
    hold = NIL;
    REGISTER(open); REGISTER(open_atomic); REGISTER(close); REGISTER(read_line); REGISTER(read_char);
    REGISTER(peek_char); REGISTER(unread_char); REGISTER(read);
    REGISTER(make_string_input_stream); REGISTER(probe_file); REGISTER(delete_file);
    REGISTER(file_length);
    lisp_define_macro("WITH-OPEN-FILE", expand_open_file_macro,
                      "((stream filename &rest options) &body body)",
                      "Run BODY with STREAM open on FILENAME (OPEN's options), closing it "
                      "afterwards; an output file keeps its old contents if BODY exits abnormally.");
    lisp_define_macro("WITH-INPUT-FROM-STRING", expand_input_string_macro,
                      "((var string &key start end) &body body)",
                      "Run BODY with VAR bound to a stream reading STRING.");
}
