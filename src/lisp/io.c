/* io.c — streams (the standard streams, string output streams, file streams for files.c)
 * with column tracking for fresh-line, and the printing functions print/prin1/princ/
 * write-string/write-line/terpri/fresh-line. A minimal FORMAT (~a ~s ~d ~% ~& ~~) stands
 * in until format.c, whose init runs later and replaces it. */
#include "lisp/streams.h"
#include "lisp/core.h"
#include "lisp/pprint.h"
#include <errno.h>
#include <string.h>

V S_STDOUT_VAR, S_STDERR_VAR, S_STANDARD_INPUT;

V stream_make(int kind, FILE *fp, V name, int owns_fp)
{
    GC_PROTECT(name);
    Stream *s = (Stream *)lisp_alloc_object(OT_STREAM, sizeof(Stream));
    s->h.flags = (uint16_t)kind;
    s->fp = fp;
    sb_init(&s->buf);
    s->owns_fp = owns_fp;
    s->name = name;
    GC_UNPROTECT(1);
    return (V)s;
}

V lisp_stdout(void)
{
    V s = SYM(S_STDOUT_VAR)->value;
    if (!IS_STREAM(s)) lisp_error("TYPE-ERROR", "*STANDARD-OUTPUT* is not a stream");
    return s;
}

void lisp_stream_write(V stream, const char *s, size_t n)
{
    Stream *st = STREAM(stream);
    if (n == 0) return;
    switch (st->h.flags) {
    case ST_FILE_OUT:
        if (!st->fp) lisp_error("STREAM-ERROR", "write to a closed stream");
        errno = 0;
        if (fwrite(s, 1, n, st->fp) != n && st->fp != stdout && st->fp != stderr) {
            /* a file that cannot take the data (a full disk): an error with the reason */
            int e = errno ? errno : EIO;
            clearerr(st->fp);
            lisp_error("FILE-ERROR", "cannot write %s: %s",
                       IS_STRING(st->name) ? STR(st->name)->data : "the file", strerror(e));
        }
        break;
    case ST_STRING_OUT:
        sb_write(&st->buf, s, n);
        break;
    default:
        lisp_error("STREAM-ERROR", "the stream is not an output stream");
    }
    const char *nl = NULL;
    for (size_t i = n; i-- > 0;) if (s[i] == '\n') { nl = s + i; break; }
    st->column = nl ? (int)(s + n - nl - 1) : st->column + (int)n;
}

int lisp_stream_column(V stream) { return STREAM(stream)->column; }

/* stream designators: NIL and T mean *standard-output* */
V stream_output(const char *fn, V d)
{
    if (NILP(d) || d == T || d == UNBOUND) return lisp_stdout();
    if (!IS_STREAM(d) || (OBJ(d)->flags != ST_FILE_OUT && OBJ(d)->flags != ST_STRING_OUT))
        lisp_type_error(fn, "STREAM", d, "STREAM");
    return d;
}

static void write_obj(V stream, V obj, int escape, int pretty)
{
    StrBuf b;
    sb_init(&b);
    pp_print_mode(&b, obj, escape, STREAM(stream)->column, pretty);
    lisp_stream_write(stream, b.data ? b.data : "", b.len);
    sb_free(&b);
}

DEFUN("PRIN1", prin1, 1, 2, "(object &optional stream)",
      "Print OBJECT readably (strings quoted, characters as #\\c) to STREAM; return OBJECT.")
{
    write_obj(stream_output(self->name, argc > 1 ? argv[1] : NIL), argv[0], 1, pp_enabled());
    return argv[0];
}
DEFUN("PRINC", princ, 1, 2, "(object &optional stream)",
      "Print OBJECT for people (strings and characters bare) to STREAM; return OBJECT.")
{
    write_obj(stream_output(self->name, argc > 1 ? argv[1] : NIL), argv[0], 0, pp_enabled());
    return argv[0];
}
DEFUN("PRINT", print, 1, 2, "(object &optional stream)",
      "Write a newline, then OBJECT as PRIN1 does, then a space, to STREAM; return OBJECT.")
{
    V s = stream_output(self->name, argc > 1 ? argv[1] : NIL);
    lisp_stream_write(s, "\n", 1);
    write_obj(s, argv[0], 1, pp_enabled());
    lisp_stream_write(s, " ", 1);
    return argv[0];
}
DEFUN_MV("PPRINT", pprint, 1, 2, "(object &optional stream)",
      "Write a newline, then OBJECT as PRIN1 does with *print-pretty* true, to STREAM; "
      "return no values.")
{
    V s = stream_output(self->name, argc > 1 ? argv[1] : NIL);
    lisp_stream_write(s, "\n", 1);
    write_obj(s, argv[0], 1, 1);
    return lisp_values(0, NULL);
}
DEFUN("WRITE", write, 1, -1, "(object &key stream escape readably pretty)",
      "Print OBJECT to STREAM, readably unless ESCAPE is NIL, broken across lines as the pretty "
      "printer does unless PRETTY (default *print-pretty*) is NIL; return OBJECT.")
{
    V kv[4];
    lisp_keys(self, argc, argv, 1, kv);
    V s = stream_output(self->name, kv[0] == UNBOUND ? NIL : kv[0]);
    write_obj(s, argv[0], kv[1] == UNBOUND || !NILP(kv[1]),
              kv[3] == UNBOUND ? pp_enabled() : !NILP(kv[3]));
    return argv[0];
}

static void substring_args(const struct BuiltinSpec *self, int argc, V *argv, size_t len,
                           size_t *start, size_t *end)
{
    const char *fn = self->name;
    V kv[2];
    *start = 0;
    *end = len;
    if (argc <= 2) return;
    lisp_keys(self, argc, argv, 2, kv);
    if (kv[0] != UNBOUND) {
        if (!IS_FIXNUM(kv[0]) || FIXNUM_VAL(kv[0]) < 0 || (size_t)FIXNUM_VAL(kv[0]) > len)
            lisp_type_error(fn, "START", kv[0], "(INTEGER 0 length)");
        *start = (size_t)FIXNUM_VAL(kv[0]);
    }
    if (kv[1] != UNBOUND && !NILP(kv[1])) {
        if (!IS_FIXNUM(kv[1]) || FIXNUM_VAL(kv[1]) < (intptr_t)*start || (size_t)FIXNUM_VAL(kv[1]) > len)
            lisp_type_error(fn, "END", kv[1], "(INTEGER start length)");
        *end = (size_t)FIXNUM_VAL(kv[1]);
    }
}

/* write-string and write-line (newline: 1): STRING's characters start..end, then a newline */
static V write_substring(const struct BuiltinSpec *self, int argc, V *argv, int newline)
{
    lisp_check_string(self->name, "STRING", argv[0]);
    V s = stream_output(self->name, argc > 1 ? argv[1] : NIL);
    size_t a, e;
    substring_args(self, argc, argv, STR(argv[0])->len, &a, &e);
    lisp_stream_write(s, STR(argv[0])->data + a, e - a);
    if (newline) lisp_stream_write(s, "\n", 1);
    return argv[0];
}
DEFUN("WRITE-STRING", write_string, 1, -1, "(string &optional stream &key start end)",
      "Write the characters of STRING to STREAM; return STRING.")
{ return write_substring(self, argc, argv, 0); }
DEFUN("WRITE-LINE", write_line, 1, -1, "(string &optional stream &key start end)",
      "Write STRING and a newline to STREAM; return STRING.")
{ return write_substring(self, argc, argv, 1); }
DEFUN("WRITE-CHAR", write_char, 1, 2, "(character &optional stream)",
      "Write CHARACTER to STREAM; return it.")
{
    if (!IS_CHAR(argv[0])) lisp_type_error(self->name, "CHARACTER", argv[0], "CHARACTER");
    V s = stream_output(self->name, argc > 1 ? argv[1] : NIL);
    char c = (char)CHAR_VAL(argv[0]);
    lisp_stream_write(s, &c, 1);
    return argv[0];
}
DEFUN("TERPRI", terpri, 0, 1, "(&optional stream)", "Write a newline to STREAM; return NIL.")
{
    lisp_stream_write(stream_output(self->name, argc ? argv[0] : NIL), "\n", 1);
    return NIL;
}
DEFUN("FRESH-LINE", fresh_line, 0, 1, "(&optional stream)",
      "Write a newline to STREAM unless it is at the start of a line; true if it wrote one.")
{
    V s = stream_output(self->name, argc ? argv[0] : NIL);
    if (STREAM(s)->column == 0) return NIL;
    lisp_stream_write(s, "\n", 1);
    return T;
}
DEFUN("FINISH-OUTPUT", finish_output, 0, 1, "(&optional stream)", "Flush STREAM's buffered output; return NIL.")
{
    V s = stream_output(self->name, argc ? argv[0] : NIL);
    if (STREAM(s)->fp) fflush(STREAM(s)->fp);
    return NIL;
}
DEFUN("FORCE-OUTPUT", force_output, 0, 1, "(&optional stream)", "Flush STREAM's buffered output; return NIL.")
{
    V s = stream_output(self->name, argc ? argv[0] : NIL);
    if (STREAM(s)->fp) fflush(STREAM(s)->fp);
    return NIL;
}
DEFUN("MAKE-STRING-OUTPUT-STREAM", make_string_output_stream, 0, 0, "()",
      "Return a stream that collects what is written to it, for GET-OUTPUT-STREAM-STRING.")
{ return stream_make(ST_STRING_OUT, NULL, NIL, 0); }
DEFUN("GET-OUTPUT-STREAM-STRING", get_output_stream_string, 1, 1, "(stream)",
      "Return what was written to the string output STREAM since the last call, and clear it.")
{
    V s = argv[0];
    if (!IS_STREAM(s) || OBJ(s)->flags != ST_STRING_OUT)
        lisp_type_error(self->name, "STREAM", s, "STRING-OUTPUT-STREAM");
    V r = lisp_make_string(STREAM(s)->buf.data ? STREAM(s)->buf.data : "", STREAM(s)->buf.len);
    STREAM(s)->buf.len = 0;
    STREAM(s)->column = 0;
    return r;
}
DEFUN("STREAMP", streamp, 1, 1, "(object)", "True if OBJECT is a stream.") { return BOOL(IS_STREAM(argv[0])); }

/* a string stream starts at column 0 */
static V print_string_at0(V v, int escape)
{
    StrBuf b;
    sb_init(&b);
    pp_print_at(&b, v, escape, 0);
    return sb_take_string(&b);
}

DEFUN("PRIN1-TO-STRING", prin1_to_string, 1, 1, "(object)", "Return the text PRIN1 would print for OBJECT.")
{ return print_string_at0(argv[0], 1); }
DEFUN("PRINC-TO-STRING", princ_to_string, 1, 1, "(object)", "Return the text PRINC would print for OBJECT.")
{ return print_string_at0(argv[0], 0); }

/* ---- the stand-in FORMAT ---- */
static void lisp_format_minimal(StrBuf *out, int column, const char *ctl, V args)
{
    for (const char *p = ctl; *p; p++) {
        if (*p != '~') { sb_putc(out, *p); continue; }
        p++;
        while (*p == ':' || *p == '@' || (*p >= '0' && *p <= '9') || *p == ',') p++;
        char d = *p;
        if (d >= 'a' && d <= 'z') d = (char)(d - 32);
        switch (d) {
        case 'A': case 'S': case 'D': {
            if (!IS_CONS(args)) lisp_error("ERROR", "FORMAT: not enough arguments for \"%s\"", ctl);
            lisp_print_to(out, CAR(args), d == 'S');
            args = CDR(args);
            break;
        }
        case '%': sb_putc(out, '\n'); break;
        case '&': {
            int col = column;
            for (size_t i = 0; i < out->len; i++) col = out->data[i] == '\n' ? 0 : col + 1;
            if (col) sb_putc(out, '\n');
            break;
        }
        case '~': sb_putc(out, '~'); break;
        case 0: return;
        default:
            lisp_error("ERROR", "FORMAT: unsupported format directive ~%c", *p);
        }
    }
}

DEFUN("FORMAT", format, 2, -1, "(destination control-string &rest arguments)",
      "Write CONTROL-STRING with its directives filled from ARGUMENTS to DESTINATION "
      "(T: standard output, NIL: return a string, or a stream).")
{
    const char *ctl = lisp_check_string(self->name, "CONTROL-STRING", argv[1]);
    V args = NIL;
    GC_PROTECT(args);
    for (int i = argc; i-- > 2;) args = lisp_cons(argv[i], args);
    V dest = argv[0];
    V stream = NILP(dest) ? NIL : stream_output(self->name, dest);
    StrBuf b;
    sb_init(&b);
    lisp_format_minimal(&b, NILP(stream) ? 0 : STREAM(stream)->column, ctl, args);
    GC_UNPROTECT(1);
    V r = NIL;
    if (NILP(stream)) r = lisp_make_string(b.data ? b.data : "", b.len);
    else lisp_stream_write(stream, b.data ? b.data : "", b.len);
    sb_free(&b);
    return r;
}

void stream_init(void)
{
    S_STDOUT_VAR = lisp_intern("*STANDARD-OUTPUT*");
    S_STDERR_VAR = lisp_intern("*ERROR-OUTPUT*");
    S_STANDARD_INPUT = lisp_intern("*STANDARD-INPUT*");
    SYM(S_STDOUT_VAR)->h.flags |= SYM_SPECIAL;
    SYM(S_STDERR_VAR)->h.flags |= SYM_SPECIAL;
    SYM(S_STANDARD_INPUT)->h.flags |= SYM_SPECIAL;
    SYM(S_STDOUT_VAR)->value = stream_make(ST_FILE_OUT, stdout, lisp_make_cstring("stdout"), 0);
    SYM(S_STDERR_VAR)->value = stream_make(ST_FILE_OUT, stderr, lisp_make_cstring("stderr"), 0);
    SYM(S_STANDARD_INPUT)->value = stream_make(ST_FILE_IN, stdin, lisp_make_cstring("stdin"), 0);
    V tout = lisp_intern("*TERMINAL-IO*");
    SYM(tout)->h.flags |= SYM_SPECIAL;
    SYM(tout)->value = SYM(S_STDOUT_VAR)->value;
    REGISTER(prin1); REGISTER(princ); REGISTER(print); REGISTER(pprint); REGISTER(write);
    REGISTER(write_string); REGISTER(write_line); REGISTER(write_char); REGISTER(terpri);
    REGISTER(fresh_line); REGISTER(finish_output); REGISTER(force_output);
    REGISTER(make_string_output_stream); REGISTER(get_output_stream_string); REGISTER(streamp);
    REGISTER(prin1_to_string); REGISTER(princ_to_string); REGISTER(format);
}

#if !__has_include("lisp/printer.h")
/* Until the printer is built in: enough text to report values and errors. */
void lisp_print_to(StrBuf *out, V v, int escape)
{
    if (IS_FIXNUM(v)) sb_printf(out, "%ld", (long)FIXNUM_VAL(v));
    else if (IS_SYMBOL(v)) sb_puts(out, STR(SYM(v)->name)->data);
    else if (IS_STRING(v)) sb_printf(out, escape ? "\"%s\"" : "%s", STR(v)->data);
    else sb_puts(out, "#<object>");
}
V lisp_print_to_string(V v, int escape)
{
    StrBuf b;
    sb_init(&b);
    lisp_print_to(&b, v, escape);
    return sb_take_string(&b);
}
#endif
