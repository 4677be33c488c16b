/* format.c — FORMAT: the control-string parser and the directive interpreter (~A ~S ~D ~B ~O
 * ~X ~F ~E ~G ~C ~P ~% ~& ~| ~~ ~T ~* ~? ~[ ~] ~{ ~} ~( ~) ~^ ~newline), and format_to,
 * the C entry the rest of the interpreter uses for messages built from a control string. */
#include "lisp/format.h"
#include "lisp/core.h"
#include "lisp/fmtfloat.h"
#include "lisp/pprint.h"
#include "lisp/printer.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

/* ---- scratch memory that survives a non-local exit ---------------------------------------
 * A Lisp error inside a directive longjmps past our frees: every buffer is on the cleanup
 * stack (lisp.h), which the exit frame the error reaches unwinds. */
static StrBuf *scratch_strbuf(void) { return lisp_cleanup_strbuf("FORMAT"); }

/* ---- the control string, tokenised -------------------------------------------------------- */

enum { PK_NONE, PK_INT, PK_CHAR, PK_ARG, PK_COUNT };
typedef struct { int kind; intptr_t n; } Param;

#define MAX_PARAMS 8
typedef struct {
    char ch;               /* directive character (upper case), 0 for literal text */
    int colon, at;
    int np;
    Param p[MAX_PARAMS];
    const char *text;      /* literal text */
    size_t len;
    size_t pos;            /* offset of the directive in the control string */
    int close;             /* [ { ( : index of the matching close; ; : next ; or ] */
    int next;              /* [ : index of its first ~; or the ~] */
} Tok;

typedef struct {
    const char *ctl;
    size_t ctl_len;
    Tok *toks;
    int n, cap;
} Control;

static _Noreturn void ctl_error(const Control *c, size_t pos, const char *what)
{
    lisp_error("ERROR", "FORMAT: %s at position %zu of \"%.*s\"", what, pos,
               (int)(c->ctl_len > 200 ? 200 : c->ctl_len), c->ctl);
}

static Tok *tok_new(Control *c)
{
    if (c->n == c->cap) {
        int cap = c->cap ? c->cap * 2 : 16;
        Tok *nt = lisp_cleanup_realloc(c->toks, (size_t)cap * sizeof *nt, "FORMAT");
        c->toks = nt; c->cap = cap;
    }
    Tok *t = &c->toks[c->n++];
    memset(t, 0, sizeof *t);
    t->close = t->next = -1;
    return t;
}

static void add_text(Control *c, const char *s, size_t n, size_t pos)
{
    if (n == 0) return;
    Tok *t = tok_new(c);
    t->text = s; t->len = n; t->pos = pos;
}

static int is_supported(char ch)
{
    return ch && strchr("ASDBOXFEGCP%&|~T*?[];{}()^", ch) != NULL;
}

/* Parses ctl into tokens and matches the brackets; errors name the offending directive. */
static void parse_control(Control *c, const char *ctl, size_t len)
{
    c->ctl = ctl; c->ctl_len = len;
    c->toks = NULL; c->n = c->cap = 0;
    int stack[64], sp = 0;
    size_t i = 0, lit = 0;
    while (i < len) {
        if (ctl[i] != '~') { i++; continue; }
        add_text(c, ctl + lit, i - lit, lit);
        size_t start = i++;
        Tok t;
        memset(&t, 0, sizeof t);
        t.close = t.next = -1;
        t.pos = start;
        for (;;) {     /* parameters */
            Param p = { PK_NONE, 0 };
            if (i < len && (isdigit((unsigned char)ctl[i]) ||
                            ((ctl[i] == '-' || ctl[i] == '+') && i + 1 < len &&
                             isdigit((unsigned char)ctl[i + 1])))) {
                int neg = ctl[i] == '-';
                if (ctl[i] == '-' || ctl[i] == '+') i++;
                intptr_t v = 0;
                while (i < len && isdigit((unsigned char)ctl[i])) {
                    if (v < ((intptr_t)1 << 40)) v = v * 10 + (ctl[i] - '0');
                    i++;
                }
                p.kind = PK_INT; p.n = neg ? -v : v;
            } else if (i < len && ctl[i] == '\'') {
                if (i + 1 >= len) ctl_error(c, start, "a character parameter is missing its character");
                p.kind = PK_CHAR; p.n = (unsigned char)ctl[i + 1];
                i += 2;
            } else if (i < len && (ctl[i] == 'v' || ctl[i] == 'V')) {
                p.kind = PK_ARG; i++;
            } else if (i < len && ctl[i] == '#') {
                p.kind = PK_COUNT; i++;
            }
            if (i < len && ctl[i] == ',') {
                if (t.np == MAX_PARAMS) ctl_error(c, start, "too many parameters");
                t.p[t.np++] = p;
                i++;
                continue;
            }
            if (p.kind != PK_NONE || t.np > 0) {
                if (t.np == MAX_PARAMS) ctl_error(c, start, "too many parameters");
                t.p[t.np++] = p;
            }
            break;
        }
        while (i < len && (ctl[i] == ':' || ctl[i] == '@')) {
            if (ctl[i] == ':') t.colon = 1; else t.at = 1;
            i++;
        }
        if (i >= len) ctl_error(c, start, "the string ends inside a directive");
        char ch = (char)toupper((unsigned char)ctl[i]);
        i++;
        if (ch == '\n') {          /* ~newline: skip the newline and the indentation after it */
            if (t.at) add_text(c, "\n", 1, start);
            if (!t.colon)
                while (i < len && (ctl[i] == ' ' || ctl[i] == '\t')) i++;
            lit = i;
            continue;
        }
        if (!is_supported(ch)) {
            if (ch >= ' ' && ch < 127)
                lisp_error("ERROR", "FORMAT: unsupported format directive ~%c", ch);
            lisp_error("ERROR", "FORMAT: unsupported format directive (character code %d)",
                       (unsigned char)ch);
        }
        t.ch = ch;
        Tok *nt = tok_new(c);
        *nt = t;
        int idx = c->n - 1;
        if (ch == '[' || ch == '{' || ch == '(') {
            if (sp == 64) ctl_error(c, start, "directives nested too deeply");
            stack[sp++] = idx;
        } else if (ch == ';') {
            if (sp == 0 || c->toks[stack[sp - 1]].ch != '[')
                ctl_error(c, start, "~; outside ~[...~]");
            /* chain: the previous separator (or the ~[ itself) points here */
            int o = stack[sp - 1];
            int prev = o;
            while ((prev == o ? c->toks[prev].next : c->toks[prev].close) >= 0)
                prev = prev == o ? c->toks[prev].next : c->toks[prev].close;
            if (prev == o) c->toks[o].next = idx; else c->toks[prev].close = idx;
        } else if (ch == ']' || ch == '}' || ch == ')') {
            char open = ch == ']' ? '[' : ch == '}' ? '{' : '(';
            if (sp == 0 || c->toks[stack[sp - 1]].ch != open) {
                char msg[40];
                snprintf(msg, sizeof msg, "~%c without a matching ~%c", ch, open);
                ctl_error(c, start, msg);
            }
            int o = stack[--sp];
            c->toks[o].close = idx;
            if (ch == ']') {
                int prev = o;
                while ((prev == o ? c->toks[prev].next : c->toks[prev].close) >= 0)
                    prev = prev == o ? c->toks[prev].next : c->toks[prev].close;
                if (prev == o) c->toks[o].next = idx; else c->toks[prev].close = idx;
            }
        }
        lit = i;
    }
    add_text(c, ctl + lit, len - lit, lit);
    if (sp > 0) {
        char msg[40];
        snprintf(msg, sizeof msg, "~%c is never closed", c->toks[stack[sp - 1]].ch);
        ctl_error(c, c->toks[stack[sp - 1]].pos, msg);
    }
}

/* ---- interpretation ------------------------------------------------------------------------ */

typedef struct {
    V *v;          /* the arguments of this level */
    int n, pos;
    V tail;        /* a dotted list's last cdr, met after v[n-1]; NIL normally */
} Args;

typedef struct { size_t len; int col; } Seen;   /* out's column once it held len bytes */

typedef struct {
    StrBuf *out;
    int base_col;         /* the destination's column when this buffer started */
    const Control *c;
    Seen *seen;           /* so that asking for the column again reads only the new text */
} Out;

enum { GO_ON = 0, UP_AND_OUT = 1, UP_AND_OUT_ALL = 2 };

static int out_column(const Out *o)
{
    size_t len = o->out->len, from = o->seen->len <= len ? o->seen->len : 0;
    int col = from ? o->seen->col : o->base_col;
    for (size_t i = from; i < len; i++) col = o->out->data[i] == '\n' ? 0 : col + 1;
    o->seen->len = len;
    o->seen->col = col;
    return col;
}

static void put_n(StrBuf *b, char ch, intptr_t n) { for (intptr_t i = 0; i < n; i++) sb_putc(b, ch); }

/* A directive's argument of the wrong kind: CL signals a format error, not a type-error. */
static _Noreturn void arg_error(const Out *o, const Tok *t, V v, const char *what)
{
    V s = lisp_print_to_string(v, 1);
    char msg[160];
    snprintf(msg, sizeof msg, "the argument of ~%c %.100s %s", t->ch, STR(s)->data, what);
    ctl_error(o->c, t->pos, msg);
}

/* Running into a tail that is not NIL is a type-error, as CL's pop would make it. */
static void check_tail(const Args *a)
{
    if (!NILP(a->tail)) lisp_type_error("FORMAT", "of ~{", a->tail, "LIST");
}

static V next_arg(const Out *o, const Tok *t, Args *a)
{
    if (a->pos >= a->n) { check_tail(a); ctl_error(o->c, t->pos, "no more arguments"); }
    return a->v[a->pos++];
}

/* Counts and widths beyond this are refused rather than filling memory. */
#define PARAM_LIMIT 100000000

static intptr_t param_checked(const Out *o, const Tok *t, intptr_t v)
{
    if (v > PARAM_LIMIT || v < -PARAM_LIMIT) ctl_error(o->c, t->pos, "a parameter is too large");
    return v;
}

/* Parameter i of t as an integer (def when absent). */
static intptr_t param_int(const Out *o, const Tok *t, Args *a, int i, intptr_t def)
{
    if (i >= t->np) return def;
    const Param *p = &t->p[i];
    switch (p->kind) {
    case PK_INT: return param_checked(o, t, p->n);
    case PK_CHAR: ctl_error(o->c, t->pos, "a character where the directive needs an integer parameter");
    case PK_COUNT: return a->n - a->pos;
    case PK_ARG: {
        V v = next_arg(o, t, a);
        if (NILP(v)) return def;
        if (IS_FIXNUM(v)) return param_checked(o, t, FIXNUM_VAL(v));
        lisp_type_error("FORMAT", "V parameter", v, "INTEGER");
    }
    default: return def;
    }
}

static int param_given(const Tok *t, int i) { return i < t->np && t->p[i].kind != PK_NONE; }

/* Parameter i as an integer, or FMT_NONE when absent (a V parameter whose argument is NIL
 * counts as absent). */
static intptr_t param_opt(const Out *o, const Tok *t, Args *a, int i)
{
    if (!param_given(t, i)) return FMT_NONE;
    if (t->p[i].kind == PK_ARG) {
        V v = next_arg(o, t, a);
        if (NILP(v)) return FMT_NONE;
        if (IS_FIXNUM(v)) return param_checked(o, t, FIXNUM_VAL(v));
        lisp_type_error("FORMAT", "V parameter", v, "INTEGER");
    }
    return param_int(o, t, a, i, 0);
}

static int param_char(const Out *o, const Tok *t, Args *a, int i, int def)
{
    if (i >= t->np) return def;
    const Param *p = &t->p[i];
    if (p->kind == PK_ARG) {
        V v = next_arg(o, t, a);
        if (NILP(v)) return def;
        if (IS_CHAR(v)) return CHAR_VAL(v);
        lisp_type_error("FORMAT", "V parameter", v, "CHARACTER");
    }
    if (p->kind == PK_CHAR) return (int)p->n;
    if (p->kind == PK_INT || p->kind == PK_COUNT)
        ctl_error(o->c, t->pos, "an integer where the directive needs a character parameter");
    return def;
}

/* CL's format-write-field: text padded to mincol in steps of colinc, minpad at least. */
static void write_field(StrBuf *out, const char *s, size_t len, intptr_t mincol,
                        intptr_t colinc, intptr_t minpad, int padchar, int padleft)
{
    if (colinc < 1) lisp_error("ERROR", "FORMAT: colinc must be positive, not %ld", (long)colinc);
    if (!padleft) sb_write(out, s, len);
    put_n(out, (char)padchar, minpad);
    intptr_t chars = (intptr_t)len + (minpad > 0 ? minpad : 0);
    while (chars < mincol) { put_n(out, (char)padchar, colinc); chars += colinc; }
    if (padleft) sb_write(out, s, len);
}

static void dir_print(const Out *o, const Tok *t, Args *a, int escape)
{
    intptr_t mincol = param_int(o, t, a, 0, 0);
    intptr_t colinc = param_int(o, t, a, 1, 1);
    intptr_t minpad = param_int(o, t, a, 2, 0);
    int padchar = param_char(o, t, a, 3, ' ');
    V v = next_arg(o, t, a);
    if (mincol == 0 && minpad == 0) {
        if (t->colon && NILP(v)) sb_puts(o->out, "()");
        else pp_print_at(o->out, v, escape, pp_needs_column(v) ? out_column(o) : 0);
        return;
    }
    StrBuf *tmp = scratch_strbuf();
    if (t->colon && NILP(v)) sb_puts(tmp, "()");
    else pp_print_at(tmp, v, escape, 0);   /* CL pads the text princ-to-string makes */
    write_field(o->out, tmp->data, tmp->len, mincol, colinc, minpad, padchar, t->at);
    lisp_cleanup_done(tmp);
}

/* The digits of |n| in radix, least significant first; returns their count. */
static int radix_digits(intptr_t n, int radix, char *digits)
{
    uintptr_t m = n < 0 ? (uintptr_t)0 - (uintptr_t)n : (uintptr_t)n;
    int nd = 0;
    do {
        int d = (int)(m % (uintptr_t)radix);
        digits[nd++] = (char)(d < 10 ? '0' + d : 'A' + d - 10);
        m /= (uintptr_t)radix;
    } while (m);
    return nd;
}

static void put_radix(StrBuf *out, intptr_t n, int radix)
{
    char digits[80];
    int nd = radix_digits(n, radix, digits);
    if (n < 0) sb_putc(out, '-');
    while (nd > 0) sb_putc(out, digits[--nd]);
}

/* PRINC text of v with its integers and ratios in radix (CL binds *print-base* for ~B ~O
 * ~X), following the printer's layout of lists and vectors. */
static void print_in_radix(StrBuf *out, V v, int radix, int depth)
{
    if (IS_FIXNUM(v)) { put_radix(out, FIXNUM_VAL(v), radix); return; }
    if (IS_RATIO(v)) {
        put_radix(out, ((Ratio *)v)->num, radix);
        sb_putc(out, '/');
        put_radix(out, ((Ratio *)v)->den, radix);
        return;
    }
    if (radix == 10 || (!IS_CONS(v) && !IS_VECTOR(v))) { lisp_print_to(out, v, 0); return; }
    if (depth > 10000) { sb_puts(out, "..."); return; }
    CHECK_CSTACK();
    print_compound(out, v, print_in_radix, radix, depth);
}

static void dir_integer(const Out *o, const Tok *t, Args *a, int radix)
{
    intptr_t mincol = param_int(o, t, a, 0, 0);
    int padchar = param_char(o, t, a, 1, ' ');
    int commachar = param_char(o, t, a, 2, ',');
    intptr_t interval = param_int(o, t, a, 3, 3);
    V v = next_arg(o, t, a);
    if (!IS_FIXNUM(v)) {       /* CL prints a non-integer as ~A would in the radix, unpadded */
        print_in_radix(o->out, v, radix, 0);
        return;
    }
    intptr_t n = FIXNUM_VAL(v);
    char digits[80];
    int nd = radix_digits(n, radix, digits);
    char text[200];
    int len = 0;
    if (n < 0) text[len++] = '-';
    else if (t->at) text[len++] = '+';
    if (interval < 1) interval = 1;
    for (int i = nd - 1; i >= 0; i--) {
        text[len++] = digits[i];
        if (t->colon && i > 0 && i % interval == 0) text[len++] = (char)commachar;
    }
    write_field(o->out, text, (size_t)len, mincol, 1, 0, padchar, 1);
}

/* A real argument for ~F ~E ~G: doubles as they are, rationals as CL's single-float. */
static int float_arg(V v, double *x, int *single)
{
    if (IS_DOUBLE(v)) { *x = DBL(v); *single = 0; return 1; }
    if (IS_FIXNUM(v) || IS_RATIO(v)) { *x = (double)(float)lisp_to_double(v); *single = 1; return 1; }
    return 0;
}

static void dir_float(const Out *o, const Tok *t, Args *a)
{
    int ch = t->ch;
    intptr_t w = param_opt(o, t, a, 0);
    intptr_t d = param_opt(o, t, a, 1);
    intptr_t e = FMT_NONE, k, ovf, pad, mark;
    int pi = 2;
    if (ch != 'F') { e = param_opt(o, t, a, 2); pi = 3; }
    k = param_opt(o, t, a, pi);
    if (ch == 'E' && k == FMT_NONE) k = 1;
    ovf = param_char(o, t, a, pi + 1, -1);
    pad = param_char(o, t, a, pi + 2, ' ');
    mark = ch != 'F' ? param_char(o, t, a, pi + 3, -1) : -1;
    if (w != FMT_NONE && w < 0) w = FMT_NONE;
    if (d != FMT_NONE && d < 0) ctl_error(o->c, t->pos, "the digit count must not be negative");
    /* the digits come from exact arithmetic whose size grows with these */
    if ((d != FMT_NONE && d > 10000) || (e != FMT_NONE && e > 10000) ||
        (k != FMT_NONE && (k > 10000 || k < -10000)))
        ctl_error(o->c, t->pos, "too many digits asked for");
    V v = next_arg(o, t, a);
    double x;
    int single;
    if (!float_arg(v, &x, &single)) {   /* not a real: printed as ~wA */
        StrBuf *tmp = scratch_strbuf();
        lisp_print_to(tmp, v, 0);
        write_field(o->out, tmp->data, tmp->len, w == FMT_NONE ? 0 : w, 1, 0, (int)pad, 0);
        lisp_cleanup_done(tmp);
        return;
    }
    if (ch == 'F') fmtfloat_fixed(o->out, x, single, (int)w, (int)d, (int)k, (int)ovf, (int)pad, t->at);
    else if (ch == 'E')
        fmtfloat_exp(o->out, x, single, (int)w, (int)d, (int)e, (int)k, (int)ovf, (int)pad,
                     (int)mark, t->at);
    else
        fmtfloat_general(o->out, x, single, (int)w, (int)d, (int)e, (int)k, (int)ovf, (int)pad,
                         (int)mark, t->at);
}

static const char *char_name(int c)
{
    switch (c) {
    case ' ': return "Space";
    case '\n': return "Newline";
    case '\t': return "Tab";
    case '\r': return "Return";
    case 8: return "Backspace";
    case 12: return "Page";
    case 127: return "Rubout";
    case 0: return "Nul";
    case 27: return "Esc";
    case 7: return "Bel";
    default: return NULL;
    }
}

static void dir_char(const Out *o, const Tok *t, Args *a)
{
    V v = next_arg(o, t, a);
    if (!IS_CHAR(v)) arg_error(o, t, v, "is not a character");
    int c = CHAR_VAL(v);
    if (t->at) { lisp_print_to(o->out, v, 1); return; }
    const char *nm = t->colon && (c <= ' ' || c == 127) ? char_name(c) : NULL;
    if (nm) sb_puts(o->out, nm);
    else lisp_print_to(o->out, v, 0);
}

static void case_convert(StrBuf *b, size_t from, int colon, int at)
{
    char *s = b->data + from;
    size_t n = b->len - from;
    if (!colon && !at) {
        for (size_t i = 0; i < n; i++) s[i] = (char)tolower((unsigned char)s[i]);
    } else if (colon && at) {
        for (size_t i = 0; i < n; i++) s[i] = (char)toupper((unsigned char)s[i]);
    } else if (colon) {
        int prev_alnum = 0;
        for (size_t i = 0; i < n; i++) {
            int al = isalnum((unsigned char)s[i]);
            if (al) s[i] = (char)(prev_alnum ? tolower((unsigned char)s[i]) : toupper((unsigned char)s[i]));
            prev_alnum = al;
        }
    } else {
        int seen = 0;
        for (size_t i = 0; i < n; i++) {
            if (!seen && isalnum((unsigned char)s[i])) {
                seen = 1;
                s[i] = (char)toupper((unsigned char)s[i]);
            } else {
                s[i] = (char)tolower((unsigned char)s[i]);
            }
        }
    }
}

/* The ~( regions being written, so that an error inside one still converts what it wrote
 * (CL converts as the characters go out). Entries carry the root depth of their call, so
 * those of abandoned calls are dropped. */
#define CASE_NEST 64
static struct { StrBuf *buf; size_t start, level; int colon, at; } case_stack[CASE_NEST];
static int case_top, case_lost;

static void case_push(StrBuf *buf, size_t start, int colon, int at)
{
    if (case_top == CASE_NEST) { case_lost++; return; }
    case_stack[case_top].buf = buf;
    case_stack[case_top].start = start;
    case_stack[case_top].level = gc_root_top;
    case_stack[case_top].colon = colon;
    case_stack[case_top].at = at;
    case_top++;
}

static void case_pop(void) { if (case_lost) case_lost--; else case_top--; }

/* Drops the regions of abandoned calls; with buf, first converts those written into it. */
static void case_unwind(StrBuf *buf)
{
    while (case_top > 0 && case_stack[case_top - 1].level >= gc_root_top) {
        case_top--;
        if (buf && case_stack[case_top].buf == buf)
            case_convert(buf, case_stack[case_top].start, case_stack[case_top].colon,
                         case_stack[case_top].at);
    }
    case_lost = 0;
}

static int interpret(const Out *o, int from, int to, Args *a, Args *outer);

/* Turns a list argument into an argument vector (the list stays reachable from the caller's
 * arguments, so its elements need no extra rooting). Whatever ends it other than NIL (the
 * whole argument, when it is not a list) is kept as the tail, an error only when reached. */
static void list_args(const Out *o, const Tok *t, V list, Args *res)
{
    (void)o; (void)t;
    intptr_t n = 0;
    V l = list;
    for (; IS_CONS(l); l = CDR(l)) n++;
    res->v = n ? lisp_cleanup_alloc((size_t)n * sizeof(V), "FORMAT") : NULL;
    res->n = (int)n;
    res->pos = 0;
    res->tail = l;
    l = list;
    for (intptr_t i = 0; i < n; i++, l = CDR(l)) res->v[i] = CAR(l);
}

static int dir_iterate(const Out *o, int ti, Args *a)
{
    const Tok *t = &o->c->toks[ti];
    int close = t->close;
    const Tok *ct = &o->c->toks[close];
    intptr_t maxn = param_opt(o, t, a, 0);
    if (maxn == FMT_NONE) maxn = -1;
    Control sub;
    Out so = *o;
    int from = ti + 1, to = close;
    int sub_used = 0;
    if (from == to) {         /* ~{~}: the body is the next argument */
        V s = next_arg(o, t, a);
        if (!IS_STRING(s)) lisp_type_error("FORMAT", "~{~} control", s, "STRING");
        parse_control(&sub, STR(s)->data, STR(s)->len);
        so.c = &sub;
        from = 0; to = sub.n;
        sub_used = 1;
    }
    Args mine, *it;
    if (t->at) it = a;
    else {
        list_args(o, t, next_arg(o, t, a), &mine);
        it = &mine;
    }
    int force_once = ct->colon;
    for (intptr_t count = 0;; count++) {
        if (maxn >= 0 && count >= maxn) break;
        if (it->pos >= it->n && NILP(it->tail) && !(count == 0 && force_once)) break;
        if (t->colon) {
            Args one;
            /* CL finds a sublist that is not a list only when the body takes from it */
            list_args(o, t, next_arg(o, t, it), &one);
            int r = interpret(&so, from, to, &one, it);
            if (one.v) lisp_cleanup_done(one.v);
            if (r == UP_AND_OUT_ALL) break;
        } else {
            int before = it->pos;
            int r = interpret(&so, from, to, it, NULL);
            if (r != GO_ON) break;
            /* CL would loop forever here; dessin never hangs */
            if (it->pos == before && maxn < 0 && (it->pos < it->n || !NILP(it->tail)))
                ctl_error(o->c, t->pos, "the body of ~{ uses no arguments, so it would never end");
        }
    }
    if (!t->at && mine.v) lisp_cleanup_done(mine.v);
    if (sub_used && sub.toks) lisp_cleanup_done(sub.toks);
    return GO_ON;
}

static int dir_conditional(const Out *o, int ti, Args *a, Args *outer)
{
    const Tok *toks = o->c->toks;
    const Tok *t = &toks[ti];
    /* clause i runs from (start after separator i-1) to separator i */
    int seps[256], ns = 0;
    int default_clause = -1;
    for (int s = t->next; s >= 0; s = toks[s].ch == ';' ? toks[s].close : -1) {
        if (ns == 256) ctl_error(o->c, t->pos, "too many ~[ clauses");
        seps[ns++] = s;
        if (toks[s].ch == ';' && toks[s].colon) default_clause = ns;
        if (toks[s].ch == ']') break;
    }
    int nclauses = ns;
    int chosen;
    if (t->colon) {
        if (nclauses != 2) ctl_error(o->c, t->pos, "~:[ needs exactly two clauses");
        V v = next_arg(o, t, a);
        chosen = NILP(v) ? 0 : 1;
    } else if (t->at) {
        if (nclauses != 1) ctl_error(o->c, t->pos, "~@[ needs exactly one clause");
        if (a->pos >= a->n) ctl_error(o->c, t->pos, "no more arguments");
        if (NILP(a->v[a->pos])) { a->pos++; return GO_ON; }
        chosen = 0;
    } else {
        intptr_t n = param_opt(o, t, a, 0);
        if (n == FMT_NONE) {
            V v = next_arg(o, t, a);
            if (!IS_FIXNUM(v)) arg_error(o, t, v, "is not an integer");
            n = FIXNUM_VAL(v);
        }
        if (n >= 0 && n < nclauses && !(default_clause >= 0 && n >= default_clause))
            chosen = (int)n;
        else if (default_clause >= 0) chosen = default_clause;
        else return GO_ON;
    }
    int from = chosen == 0 ? ti + 1 : seps[chosen - 1] + 1;
    int to = seps[chosen];
    return interpret(o, from, to, a, outer);
}

/* Does ~^ (with its parameters) say to stop here? */
/* ~^ compares its parameters with EQL, so they may be characters too: a character is
 * kept apart from every integer by a bit above the parameter limit. */
static intptr_t escape_param(const Out *o, const Tok *t, Args *a, int i)
{
    const intptr_t char_bit = (intptr_t)1 << 40;
    if (t->p[i].kind == PK_CHAR) return char_bit | t->p[i].n;
    if (t->p[i].kind == PK_ARG) {
        V v = next_arg(o, t, a);
        if (IS_CHAR(v)) return char_bit | CHAR_VAL(v);
        if (IS_FIXNUM(v)) return param_checked(o, t, FIXNUM_VAL(v));
        lisp_type_error("FORMAT", "V parameter", v, "INTEGER or CHARACTER");
    }
    return param_int(o, t, a, i, 0);
}

static int escape_now(const Out *o, const Tok *t, Args *a, Args *outer)
{
    if (t->np == 0 || (t->np >= 1 && !param_given(t, 0))) {
        const Args *w = t->colon && outer ? outer : a;
        return w->pos >= w->n && NILP(w->tail);
    }
    intptr_t p1 = escape_param(o, t, a, 0);
    if (!param_given(t, 1)) return p1 == 0;
    intptr_t p2 = escape_param(o, t, a, 1);
    if (!param_given(t, 2)) return p1 == p2;
    intptr_t p3 = escape_param(o, t, a, 2);
    return p1 <= p2 && p2 <= p3;
}

static int interpret(const Out *o, int from, int to, Args *a, Args *outer)
{
    const Tok *toks = o->c->toks;
    for (int i = from; i < to; i++) {
        const Tok *t = &toks[i];
        if (!t->ch) { sb_write(o->out, t->text, t->len); continue; }
        switch (t->ch) {
        case 'A': dir_print(o, t, a, 0); break;
        case 'S': dir_print(o, t, a, 1); break;
        case 'D': dir_integer(o, t, a, 10); break;
        case 'B': dir_integer(o, t, a, 2); break;
        case 'O': dir_integer(o, t, a, 8); break;
        case 'X': dir_integer(o, t, a, 16); break;
        case 'F': case 'E': case 'G': dir_float(o, t, a); break;
        case 'C': dir_char(o, t, a); break;
        case 'P': {
            V v;
            if (t->colon) {
                if (a->pos == 0) ctl_error(o->c, t->pos, "no previous argument");
                v = a->v[a->pos - 1];
            } else v = next_arg(o, t, a);
            int one = IS_FIXNUM(v) && FIXNUM_VAL(v) == 1;
            if (t->at) sb_puts(o->out, one ? "y" : "ies");
            else if (!one) sb_putc(o->out, 's');
            break;
        }
        case '%': put_n(o->out, '\n', param_int(o, t, a, 0, 1)); break;
        case '&': {
            intptr_t n = param_int(o, t, a, 0, 1);
            if (n > 0) {
                if (out_column(o) != 0) sb_putc(o->out, '\n');
                put_n(o->out, '\n', n - 1);
            }
            break;
        }
        case '|': put_n(o->out, '\f', param_int(o, t, a, 0, 1)); break;
        case '~': put_n(o->out, '~', param_int(o, t, a, 0, 1)); break;
        case 'T': {
            intptr_t cur = out_column(o);
            if (t->at) {
                intptr_t colrel = param_int(o, t, a, 0, 1), colinc = param_int(o, t, a, 1, 1);
                intptr_t spaces = colrel;
                if (colinc > 0) {
                    intptr_t target = cur + colrel;
                    target = ((target + colinc - 1) / colinc) * colinc;
                    spaces = target - cur;
                }
                put_n(o->out, ' ', spaces);
            } else {
                intptr_t colnum = param_int(o, t, a, 0, 1), colinc = param_int(o, t, a, 1, 1);
                if (cur < colnum) put_n(o->out, ' ', colnum - cur);
                else if (colinc > 0) put_n(o->out, ' ', colinc - (cur - colnum) % colinc);
            }
            break;
        }
        case '*': {
            if (t->at) {
                intptr_t n = param_int(o, t, a, 0, 0);
                if (n < 0 || n > a->n) ctl_error(o->c, t->pos, "~@* goes outside the arguments");
                a->pos = (int)n;
            } else {
                intptr_t n = param_int(o, t, a, 0, 1);
                intptr_t np = t->colon ? a->pos - n : a->pos + n;
                if (np < 0 || np > a->n)
                    ctl_error(o->c, t->pos, t->colon ? "no previous argument" : "no more arguments");
                a->pos = (int)np;
            }
            break;
        }
        case '?': {
            V s = next_arg(o, t, a);
            if (!IS_STRING(s)) lisp_type_error("FORMAT", "~? control", s, "STRING");
            Control sub;
            parse_control(&sub, STR(s)->data, STR(s)->len);
            Out so = *o;
            so.c = &sub;
            if (t->at) {
                interpret(&so, 0, sub.n, a, NULL);
            } else {
                Args sa;
                list_args(o, t, next_arg(o, t, a), &sa);
                interpret(&so, 0, sub.n, &sa, NULL);
                if (sa.v) lisp_cleanup_done(sa.v);
            }
            if (sub.toks) lisp_cleanup_done(sub.toks);
            break;
        }
        case '[': {
            int r = dir_conditional(o, i, a, outer);
            if (r != GO_ON) return r;
            i = t->close;
            break;
        }
        case '{': dir_iterate(o, i, a); i = t->close; break;
        case '(': {
            size_t start = o->out->len;
            case_push(o->out, start, t->colon, t->at);
            int r = interpret(o, i + 1, t->close, a, outer);
            case_pop();
            case_convert(o->out, start, t->colon, t->at);
            if (r != GO_ON) return r;
            i = t->close;
            break;
        }
        case '^':
            if (escape_now(o, t, a, outer)) return t->colon ? UP_AND_OUT_ALL : UP_AND_OUT;
            break;
        case ';': case ']': case '}': case ')':
            /* reached only when a clause ends: the caller's range stops before these */
            return GO_ON;
        default:
            lisp_error("ERROR", "FORMAT: unsupported format directive ~%c", t->ch);
        }
    }
    return GO_ON;
}

/* SBCL's compiler counts the arguments a (literal) control string needs before any output,
 * as far as the directives let it: a call with fewer writes nothing and fails. The same
 * count here, with its rules: ~{ ~? ~* take a fixed number and go on; ~:[ takes one, plus
 * its clauses' count when both need the same, else it ends the count (*exact becomes 0) as
 * ~^, ~[, ~@[, ~@{, ~@?, ~n* and # parameters do; ~:* or ~@* among these arguments means
 * no count. */
static int count_arguments(const Control *c, int from, int to, int *exact)
{
    int need = 0;
    *exact = 1;
    for (int i = from; i < to; i++) {
        const Tok *t = &c->toks[i];
        if (!t->ch) continue;
        int stop = 0;
        for (int j = 0; j < t->np; j++) {
            if (t->p[j].kind == PK_ARG) need++;
            if (t->p[j].kind == PK_COUNT) stop = 1;
        }
        if (stop) { *exact = 0; break; }
        char ch = t->ch;
        if (strchr("ASDBOXFEGC", ch) || (ch == 'P' && !t->colon)) need++;
        else if (ch == '*') {
            if (t->colon || t->at) return -1;
            if (param_given(t, 0)) { *exact = 0; break; }
            need++;
        } else if (ch == '?') {
            need += t->at ? 1 : 2;
            if (t->at) { *exact = 0; break; }
        } else if (ch == '{') {
            if (t->at) { *exact = 0; break; }
            need++;
            i = t->close;
        } else if (ch == '[' && t->colon) {
            int sep = t->next, ea, eb;
            int na = count_arguments(c, i + 1, sep, &ea);
            int nb = c->toks[sep].ch == ';' ? count_arguments(c, sep + 1, c->toks[sep].close, &eb) : -1;
            need++;
            if (na < 0 || nb < 0) return -1;
            if (na != nb) { *exact = 0; break; }
            need += na;
            if (!ea || !eb) { *exact = 0; break; }
            i = c->toks[sep].ch == ';' ? c->toks[sep].close : sep;
        } else if (ch == '[') {
            if (t->at) need++;
            *exact = 0;
            break;
        } else if (ch == '^') { *exact = 0; break; }
    }
    return need;
}

static void check_argument_count(const Control *c, int argc)
{
    for (int i = 0; i < c->n; i++) {      /* a jump among these arguments: no count */
        const Tok *t = &c->toks[i];
        if (t->ch == '{' && !t->at) i = t->close;     /* its body has arguments of its own */
        else if (t->ch == '*' && (t->colon || t->at)) return;
    }
    int exact;
    int need = count_arguments(c, 0, c->n, &exact);
    if (need >= 0 && argc < need) ctl_error(c, c->ctl_len, "no more arguments");
}

/* Formats into out; base_col is the destination's current column (for ~& and ~T). */
static void format_into(StrBuf *out, int base_col, const char *ctl, size_t len, int argc, V *argv)
{
    Control c;
    parse_control(&c, ctl, len);
    check_argument_count(&c, argc);
    V guard = NIL;        /* rooted so that nested calls sit strictly above our ~( regions */
    GC_PROTECT(guard);
    Seen seen = { 0, base_col };
    Out o = { out, base_col, &c, &seen };
    Args a = { argv, argc, 0, NIL };
    interpret(&o, 0, c.n, &a, NULL);
    GC_UNPROTECT(1);
    if (c.toks) lisp_cleanup_done(c.toks);
}

void format_to(StrBuf *out, const char *control, int argc, V *argv)
{
    format_into(out, 0, control, strlen(control), argc, argv);
}

void format_at(StrBuf *out, int column, const char *control, size_t len, int argc, V *argv)
{
    format_into(out, column, control, len, argc, argv);
}

DEFUN("FORMAT", format, 2, -1, "(destination control-string &rest args)",
      "Write ARGS as CONTROL-STRING directs to DESTINATION: NIL returns a string, T writes "
      "to *standard-output*, a stream writes to it. Directives: ~A ~S (mincol,colinc,minpad,"
      "padchar; ~@A pads on the left), ~D ~B ~O ~X (mincol,padchar,commachar,interval; ~:D "
      "groups digits, ~@D shows the sign), ~F (w,d,k,overflowchar,padchar), ~E and ~G "
      "(w,d,e,k,overflowchar,padchar), ~C ~P ~% ~& ~| ~~ ~T ~* ~? ~[ ~; ~] ~{ ~} ~( ~) ~^, "
      "and ~ at the end of a line. Parameters may be V (from the arguments) or # (the count "
      "of remaining arguments).")
{
    V dest = argv[0], ctl = argv[1];
    if (!IS_STRING(ctl)) lisp_type_error(self->name, "CONTROL-STRING", ctl, "STRING");
    V stream = NIL;
    if (dest == T) stream = lisp_stdout();
    else if (!NILP(dest)) {
        if (!IS_STREAM(dest)) lisp_type_error(self->name, "DESTINATION", dest, "(OR BOOLEAN STREAM)");
        stream = stream_output(self->name, dest);
    }
    case_unwind(NULL);
    StrBuf *buf = scratch_strbuf();
    V guard = NIL;
    GC_PROTECT(guard);
    V result = NIL;
    if (NILP(stream)) {
        format_into(buf, 0, STR(ctl)->data, STR(ctl)->len, argc - 2, argv + 2);
        result = lisp_make_string(buf->data ? buf->data : "", buf->len);
    } else {
        /* CL writes as it goes: what came before an error stays written */
        ExitFrame f;
        frame_push(&f, FR_UNWIND, NIL);
        if (setjmp(f.jb)) {
            frame_restore(&f);
            ExitFrame *target = f.target;
            V carried = f.result;
            GC_PROTECT(carried);
            case_unwind(buf);
            if (buf->len) lisp_stream_write(stream, buf->data, buf->len);
            lisp_cleanup_done(buf);
            unwind_to(target, carried);
        }
        format_into(buf, STREAM(stream)->column, STR(ctl)->data, STR(ctl)->len, argc - 2, argv + 2);
        frame_pop(&f);
        if (buf->len) lisp_stream_write(stream, buf->data, buf->len);
    }
    GC_UNPROTECT(1);
    lisp_cleanup_done(buf);
    return result;
}

void init_format(void)
{
    REGISTER(format);
}
