/* reader.c — the Lisp reader of the subset: numbers, strings, characters, symbols, lists,
 * vectors, quote forms and backquote (expanded here into LIST, LIST*, APPEND and QUOTE
 * calls), comments. It keeps the file, line and column of each cons of the latest top-level
 * form in a side table, and survives any byte sequence: a value or a READER-ERROR. */
#include "lisp/reader.h"

#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "lisp/numbers.h"
#include "lisp/symbols.h"

/* Deeper nesting than this is an error rather than a risk to the C stack. */
#define READ_DEPTH_LIMIT 2000

static V s_quote, s_function, s_list, s_list_star, s_append, s_apply, s_vector;
static V s_comma, s_comma_at;   /* markers of , and ,@ inside a backquote, never seen outside */
static V loc_form_root;         /* keeps the tracked form alive: a registered GC root */

typedef struct Reader {
    ReadSource *src;
    int flags;
    int depth;
    int bq_depth;
    jmp_buf incomplete;
} Reader;

/* ---------------------------------------------------------------------------------------
 * The location table: cons -> line, column, for the latest tracked top-level form. The form
 * itself is kept alive through loc_form_root, so no entry can name a freed cons. Reading
 * only appends to an array; the hash index over it is built when a lookup needs it, so a
 * large data form costs no hashing unless something asks where its inner conses were.
 * ------------------------------------------------------------------------------------- */

typedef struct { V cons; int line, col; } Location;
static Location *loc_entries;
static size_t loc_count, loc_entries_cap;
static size_t *loc_index;            /* entry number + 1, or 0 for an empty slot */
static size_t loc_index_cap, loc_indexed;
static int loc_index_bits;
static V loc_top_form;               /* the tracked form itself, answered without the index */
static int loc_top_line, loc_top_col;
static char *loc_file;

static void loc_clear(void)
{
    loc_count = 0;
    loc_indexed = 0;
    loc_top_form = 0;
    loc_form_root = 0;
}

static void loc_record(V cons, int line, int col)
{
    if (loc_count == loc_entries_cap) {
        size_t ncap = loc_entries_cap ? 2 * loc_entries_cap : 1024;
        Location *n = realloc(loc_entries, ncap * sizeof *n);
        if (!n) return;   /* locations are a convenience: lose them rather than fail */
        loc_entries = n;
        loc_entries_cap = ncap;
    }
    loc_entries[loc_count++] = (Location){ cons, line, col };
}

/* Fibonacci hashing: the top bits of the product, which every bit of the address feeds. */
static size_t loc_slot(V cons)
{
    return (size_t)(((uint64_t)cons * 0x9E3779B97F4A7C15ull) >> (64 - loc_index_bits));
}

static int loc_index_update(void)
{
    if (loc_indexed == loc_count) return 1;
    if (loc_indexed == 0 || 2 * loc_count > loc_index_cap) {
        int bits = 10;
        while (((size_t)1 << bits) < 2 * loc_count) bits++;
        size_t cap = (size_t)1 << bits;
        if (cap != loc_index_cap) {
            free(loc_index);
            loc_index = calloc(cap, sizeof *loc_index);
            if (!loc_index) { loc_index_cap = 0; return 0; }
            loc_index_cap = cap;
            loc_index_bits = bits;
        } else {
            memset(loc_index, 0, cap * sizeof *loc_index);
        }
        loc_indexed = 0;
    }
    for (; loc_indexed < loc_count; loc_indexed++) {
        size_t i = loc_slot(loc_entries[loc_indexed].cons);
        while (loc_index[i] != 0) i = (i + 1) & (loc_index_cap - 1);
        loc_index[i] = loc_indexed + 1;
    }
    return 1;
}

int reader_location(V form, const char **file, int *line, int *col)
{
    if (!IS_CONS(form) || loc_count == 0) return 0;
    int l, c;
    if (form == loc_top_form) {
        l = loc_top_line;
        c = loc_top_col;
    } else {
        if (!loc_index_update()) return 0;
        size_t i = loc_slot(form), k;
        while ((k = loc_index[i]) != 0 && loc_entries[k - 1].cons != form)
            i = (i + 1) & (loc_index_cap - 1);
        if (k == 0) return 0;
        l = loc_entries[k - 1].line;
        c = loc_entries[k - 1].col;
    }
    if (file) *file = loc_file ? loc_file : "";
    if (line) *line = l;
    if (col) *col = c;
    return 1;
}

/* ---------------------------------------------------------------------------------------
 * Characters
 * ------------------------------------------------------------------------------------- */

void reader_source_text(ReadSource *s, const char *file, const char *text, size_t len, size_t pos)
{
    memset(s, 0, sizeof *s);
    s->text = text;
    s->len = len;
    s->pos = pos;
    s->peeked = -2;
    s->file = file ? file : "string";
    s->line = 1;
    s->col = 1;
    for (size_t i = 0; i < pos && i < len; i++) {
        if (text[i] == '\n') { s->line++; s->col = 1; }
        else s->col++;
    }
}

void reader_source_file(ReadSource *s, const char *file, FILE *fp)
{
    memset(s, 0, sizeof *s);
    s->fp = fp;
    s->peeked = -2;
    s->file = file ? file : "stream";
    s->line = 1;
    s->col = 1;
}

static int peekc(Reader *r)
{
    ReadSource *s = r->src;
    if (s->text) return s->pos < s->len ? (unsigned char)s->text[s->pos] : EOF;
    if (s->peeked == -2) s->peeked = s->fp ? getc_unlocked(s->fp) : EOF;   /* one reader per FILE */
    return s->peeked;
}

static int getch(Reader *r)
{
    int c = peekc(r);
    if (c == EOF) return EOF;
    ReadSource *s = r->src;
    if (s->text) s->pos++;
    else s->peeked = -2;
    if (c == '\n') { s->line++; s->col = 1; }
    else s->col++;
    return c;
}

static int is_whitespace(int c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

static int is_terminating(int c)
{
    return c == '(' || c == ')' || c == '\'' || c == '"' || c == ';' || c == '`' || c == ',';
}

static int is_delimiter(int c)
{
    return c == EOF || is_whitespace(c) || is_terminating(c);
}

/* ---------------------------------------------------------------------------------------
 * Errors
 * ------------------------------------------------------------------------------------- */

_Noreturn static void read_error_at(Reader *r, int line, int col, const char *fmt, ...)
{
    char msg[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (r->flags & READ_TRACK) loc_clear();
    lisp_error("READER-ERROR", "%s:%d:%d: %s", r->src->file, line, col, msg);
}

/* End of input inside a form: the REPL asks for more, everyone else gets an error. */
_Noreturn static void read_eof_in(Reader *r, int line, int col, const char *what)
{
    if (r->flags & READ_ALLOW_INCOMPLETE) longjmp(r->incomplete, 1);
    if (r->flags & READ_TRACK) loc_clear();
    lisp_error("END-OF-FILE", "%s:%d:%d: end of file inside %s", r->src->file, line, col, what);
}

/* ---------------------------------------------------------------------------------------
 * Tokens. The text of a token is kept in a static buffer (no leak when an error jumps out),
 * upcased except where escaped.
 * ------------------------------------------------------------------------------------- */

static char *tok;
static size_t tok_len, tok_cap;

static void tok_put(char c)
{
    if (tok_len + 2 > tok_cap) {
        size_t ncap = tok_cap ? 2 * tok_cap : 256;
        char *n = realloc(tok, ncap);
        if (!n) lisp_error("STORAGE-CONDITION", "out of memory reading a token");
        tok = n;
        tok_cap = ncap;
    }
    tok[tok_len++] = c;
    tok[tok_len] = 0;
}

/* The characters up to the closing delim onto the token, a backslash escaping the next one
 * (|...| in a symbol, "..." a string); the end of the input inside is an error about WHAT. */
static void read_delimited(Reader *r, int line, int col, int delim, const char *what)
{
    for (;;) {
        int c = getch(r);
        if (c == EOF) read_eof_in(r, line, col, what);
        if (c == delim) break;
        if (c == '\\') {
            c = getch(r);
            if (c == EOF) read_eof_in(r, line, col, what);
        }
        tok_put((char)c);
    }
}

typedef struct {
    int escaped;        /* some character was escaped: never a number */
    int colon;          /* index of the first unescaped ':' or -1 */
    int colons;         /* how many unescaped ':' */
    int only_dots;      /* every character an unescaped '.' */
    int name_after_colon;   /* something (even ||) follows the last unescaped ':' */
} TokenInfo;

/* Read the rest of a token whose first character c has been taken. */
static void read_token(Reader *r, int c, int line, int col, TokenInfo *ti)
{
    tok_len = 0;
    tok_put(0);
    tok_len = 0;
    ti->escaped = 0;
    ti->colon = -1;
    ti->colons = 0;
    ti->only_dots = 1;
    ti->name_after_colon = 0;
    for (;;) {
        ti->name_after_colon = 1;
        if (c == '\\') {
            int e = getch(r);
            if (e == EOF) read_eof_in(r, line, col, "a symbol");
            tok_put((char)e);
            ti->escaped = 1;
            ti->only_dots = 0;
        } else if (c == '|') {
            ti->escaped = 1;
            ti->only_dots = 0;
            read_delimited(r, line, col, '|', "a |...| symbol");
        } else {
            if (c == ':') {
                if (ti->colon < 0) ti->colon = (int)tok_len;
                ti->colons++;
                ti->name_after_colon = 0;
            }
            if (c != '.') ti->only_dots = 0;
            tok_put((char)(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c));
        }
        c = peekc(r);
        if (is_delimiter(c)) break;
        getch(r);
    }
}

/* ---------------------------------------------------------------------------------------
 * Numbers
 * ------------------------------------------------------------------------------------- */

static int digit_value(int c, int radix)
{
    int d;
    if (c >= '0' && c <= '9') d = c - '0';
    else if (c >= 'A' && c <= 'Z') d = c - 'A' + 10;
    else if (c >= 'a' && c <= 'z') d = c - 'a' + 10;
    else return -1;
    return d < radix ? d : -1;
}

static int is_exponent_marker(int c)
{
    return c == 'E' || c == 'S' || c == 'F' || c == 'D' || c == 'L'
        || c == 'e' || c == 's' || c == 'f' || c == 'd' || c == 'l';
}

enum { NUM_NONE, NUM_INTEGER, NUM_RATIO, NUM_FLOAT };

/* Classify s[0..n) by CL's number syntax (radix 10 for floats). */
static int number_syntax(const char *s, size_t n, int radix)
{
    size_t i = 0;
    if (i < n && (s[i] == '+' || s[i] == '-')) i++;
    size_t d0 = i;
    while (i < n && digit_value((unsigned char)s[i], radix) >= 0) i++;
    size_t ndig = i - d0;
    if (i == n) return ndig ? NUM_INTEGER : NUM_NONE;
    if (s[i] == '/') {
        if (!ndig) return NUM_NONE;
        size_t j = i + 1;
        while (j < n && digit_value((unsigned char)s[j], radix) >= 0) j++;
        return j == n && j > i + 1 ? NUM_RATIO : NUM_NONE;
    }
    if (radix != 10) return NUM_NONE;
    /* decimal digits only from here on */
    for (size_t k = d0; k < i; k++) if (s[k] < '0' || s[k] > '9') return NUM_NONE;
    size_t frac = 0;
    if (s[i] == '.') {
        i++;
        size_t f0 = i;
        while (i < n && s[i] >= '0' && s[i] <= '9') i++;
        frac = i - f0;
        if (i == n) return frac ? NUM_FLOAT : (ndig ? NUM_INTEGER : NUM_NONE);   /* "12." */
    }
    if (!ndig && !frac) return NUM_NONE;
    if (!is_exponent_marker((unsigned char)s[i])) return NUM_NONE;
    i++;
    if (i < n && (s[i] == '+' || s[i] == '-')) i++;
    size_t e0 = i;
    while (i < n && s[i] >= '0' && s[i] <= '9') i++;
    return i == n && i > e0 ? NUM_FLOAT : NUM_NONE;
}

/* Parse digits s[0..n) (optionally signed) in radix; 0 on overflow of the fixnum range. */
static int parse_fixnum(const char *s, size_t n, int radix, intptr_t *out)
{
    size_t i = 0;
    int neg = 0;
    if (i < n && (s[i] == '+' || s[i] == '-')) { neg = s[i] == '-'; i++; }
    __int128 v = 0;
    for (; i < n; i++) {
        int d = digit_value((unsigned char)s[i], radix);
        if (d < 0) break;
        v = v * radix + d;
        if (v > (__int128)FIXNUM_MAX + 1) return 0;
    }
    if (neg) v = -v;
    if (v > FIXNUM_MAX || v < FIXNUM_MIN) return 0;
    *out = (intptr_t)v;
    return 1;
}

static V make_number(Reader *r, const char *s, size_t n, int kind, int radix, int line, int col)
{
    if (kind == NUM_INTEGER) {
        size_t m = n;
        if (m > 0 && s[m - 1] == '.') m--;
        intptr_t v;
        if (!parse_fixnum(s, m, radix, &v))
            read_error_at(r, line, col, "integer %s is too large (bignums are not supported)", s);
        return MAKE_FIXNUM(v);
    }
    if (kind == NUM_RATIO) {
        const char *slash = memchr(s, '/', n);
        intptr_t num, den;
        if (!parse_fixnum(s, (size_t)(slash - s), radix, &num)
            || !parse_fixnum(slash + 1, n - (size_t)(slash - s) - 1, radix, &den))
            read_error_at(r, line, col, "ratio %s is too large (bignums are not supported)", s);
        if (den == 0) read_error_at(r, line, col, "division by zero in ratio %s", s);
        return lisp_make_ratio(num, den);
    }
    char buf[512];
    if (n >= sizeof buf) read_error_at(r, line, col, "float syntax too long");
    for (size_t i = 0; i < n; i++) buf[i] = is_exponent_marker((unsigned char)s[i]) ? 'e' : s[i];
    buf[n] = 0;
    errno = 0;
    double d = strtod(buf, NULL);
    if (isinf(d) || isnan(d))
        read_error_at(r, line, col, "float %s is too large for a double", s);
    return lisp_make_double(d);
}

/* ---------------------------------------------------------------------------------------
 * Symbols
 * ------------------------------------------------------------------------------------- */

static V make_symbol_token(Reader *r, TokenInfo *ti, int line, int col)
{
    if (ti->colons == 0) return lisp_intern(tok);
    /* "foo:" at the end of the input: the name after the package marker is still to come */
    if (!ti->name_after_colon && peekc(r) == EOF
        && (ti->colon == (int)tok_len - 1 || (ti->colon == (int)tok_len - 2 && ti->colons == 2)))
        read_eof_in(r, line, col, "a symbol");
    if (ti->colon == 0) {
        const char *name = tok + 1;
        if (*name == ':') name++;
        if (strchr(name, ':') || (!*name && !ti->escaped))
            read_error_at(r, line, col, "bad keyword syntax %s", tok);
        return lisp_keyword(name);
    }
    const char *name = tok + ti->colon + 1;
    if (*name == ':') name++;
    if (!*name || strchr(name, ':')) read_error_at(r, line, col, "bad symbol syntax %s", tok);
    tok[ti->colon] = 0;
    const char *pkg = tok;
    if (strcmp(pkg, "KEYWORD") == 0) return lisp_keyword(name);
    if (strcmp(pkg, "CL") && strcmp(pkg, "COMMON-LISP") && strcmp(pkg, "CL-USER")
        && strcmp(pkg, "COMMON-LISP-USER"))
        read_error_at(r, line, col, "package %s does not exist", pkg);
    return lisp_intern(name);
}

/* ---------------------------------------------------------------------------------------
 * Characters #\x
 * ------------------------------------------------------------------------------------- */

static const char *const char_names[33] = {
    "Nul", "Soh", "Stx", "Etx", "Eot", "Enq", "Ack", "Bel", "Backspace", "Tab", "Newline",
    "Vt", "Page", "Return", "So", "Si", "Dle", "Dc1", "Dc2", "Dc3", "Dc4", "Nak", "Syn",
    "Etb", "Can", "Em", "Sub", "Esc", "Fs", "Gs", "Rs", "Us", "Space"
};

static const struct { const char *name; int code; } char_aliases[] = {
    { "Linefeed", 10 }, { "Rubout", 127 }, { "Del", 127 }, { "Delete", 127 }, { "Null", 0 },
    { "Escape", 27 }, { "Bell", 7 }, { "Altmode", 27 }, { "Formfeed", 12 }, { "Nl", 10 },
};

const char *reader_char_name(int code)
{
    if (code >= 0 && code <= 32) return char_names[code];
    if (code == 127) return "Rubout";
    return NULL;
}

static int char_code_of_name(const char *name)
{
    for (int i = 0; i <= 32; i++) if (strcasecmp(name, char_names[i]) == 0) return i;
    for (size_t i = 0; i < sizeof char_aliases / sizeof *char_aliases; i++)
        if (strcasecmp(name, char_aliases[i].name) == 0) return char_aliases[i].code;
    return -1;
}

static V read_character(Reader *r, int line, int col)
{
    int c = getch(r);
    if (c == EOF) read_eof_in(r, line, col, "a character");
    if (is_delimiter(peekc(r))) return MAKE_CHAR(c);
    char name[32];
    size_t n = 0;
    name[n++] = (char)c;
    while (!is_delimiter(peekc(r))) {
        int d = getch(r);
        if (n < sizeof name - 1) name[n++] = (char)d;
        else n = sizeof name;   /* too long for any name */
    }
    if (n >= sizeof name) read_error_at(r, line, col, "unrecognized character name");
    name[n] = 0;
    int code = char_code_of_name(name);
    if (code < 0) read_error_at(r, line, col, "unrecognized character name #\\%s", name);
    return MAKE_CHAR(code);
}

/* ---------------------------------------------------------------------------------------
 * Forms
 * ------------------------------------------------------------------------------------- */

enum { R_OBJ, R_NONE, R_CLOSE, R_DOT, R_EOF };

static int read_item(Reader *r, V *out);

static void record(Reader *r, V cons, int line, int col)
{
    if (r->flags & READ_TRACK) loc_record(cons, line, col);
}

/* One object, in a context where ) and . are errors and end of input is `what`. */
static V read_object(Reader *r, int line, int col, const char *what)
{
    V v = NIL;
    for (;;) {
        int k = read_item(r, &v);
        if (k == R_OBJ) return v;
        if (k == R_NONE) continue;
        ReadSource *s = r->src;
        if (k == R_EOF) read_eof_in(r, line, col, what);
        if (k == R_CLOSE) read_error_at(r, s->line, s->col - 1, "unmatched close parenthesis");
        read_error_at(r, s->line, s->col - 1, "dot context error");
    }
}

static void skip_whitespace_and_comments(Reader *r)
{
    for (;;) {
        int c = peekc(r);
        if (is_whitespace(c)) { getch(r); continue; }
        if (c == ';') {
            while (c != EOF && c != '\n') { getch(r); c = peekc(r); }
            continue;
        }
        return;
    }
}

static void skip_block_comment(Reader *r, int line, int col)
{
    int level = 1, prev = 0;
    while (level > 0) {
        int c = getch(r);
        if (c == EOF) read_eof_in(r, line, col, "a #| comment");
        if (prev == '|' && c == '#') { level--; c = 0; }
        else if (prev == '#' && c == '|') { level++; c = 0; }
        prev = c;
    }
}

/* The next item after a list's dot (items that read as nothing skipped, as a comment), with
 * where it starts in *tl, *tc; the end of the input is an error about the list begun at
 * line, col. */
static int read_after_dot(Reader *r, int line, int col, V *item, int *tl, int *tc)
{
    for (;;) {
        skip_whitespace_and_comments(r);
        *tl = r->src->line;
        *tc = r->src->col;
        int k = read_item(r, item);
        if (k == R_NONE) continue;
        if (k == R_EOF) read_eof_in(r, line, col, "a list");
        return k;
    }
}

/* Elements up to ')' after '(' (or "#("); dotted tails only when dots_ok. */
static V read_list_body(Reader *r, int line, int col, int dots_ok)
{
    V head = NIL, tail = NIL, item = NIL;
    GC_PROTECT3(head, tail, item);
    for (;;) {
        skip_whitespace_and_comments(r);
        int il = r->src->line, ic = r->src->col;
        int k = read_item(r, &item);
        if (k == R_NONE) continue;
        if (k == R_EOF) read_eof_in(r, line, col, "a list");
        if (k == R_CLOSE) break;
        if (k == R_DOT) {
            if (!dots_ok || NILP(head)) read_error_at(r, il, ic, "dot context error");
            int tl, tc;
            int k1 = read_after_dot(r, line, col, &item, &tl, &tc);
            if (k1 != R_OBJ)
                read_error_at(r, tl, tc, k1 == R_CLOSE ? "nothing after the dot in a list"
                                                       : "two dots in a list");
            CDR(tail) = item;
            V extra = NIL;
            if (read_after_dot(r, line, col, &extra, &tl, &tc) != R_CLOSE)
                read_error_at(r, tl, tc, "more than one object after dot in a list");
            break;
        }
        V cell = lisp_cons(item, NIL);
        if (NILP(head)) { head = cell; record(r, cell, line, col); }
        else { CDR(tail) = cell; record(r, cell, il, ic); }
        tail = cell;
    }
    GC_UNPROTECT(3);
    return head;
}

static V read_string(Reader *r, int line, int col)
{
    tok_len = 0;
    tok_put(0);
    tok_len = 0;
    read_delimited(r, line, col, '"', "a string");
    return lisp_make_string(tok, tok_len);
}

/* (SYMBOL form) with both conses located at the prefix character. */
static V wrap(Reader *r, V sym, V form, int line, int col)
{
    GC_PROTECT(form);
    V inner = lisp_cons(form, NIL);
    GC_PROTECT(inner);
    V outer = lisp_cons(sym, inner);
    record(r, outer, line, col);
    record(r, inner, line, col);
    GC_UNPROTECT(2);
    return outer;
}

/* ---------------------------------------------------------------------------------------
 * Backquote: `x becomes a form that builds x, with ,y evaluated and ,@y spliced.
 * ------------------------------------------------------------------------------------- */

static int is_marker(V x, V marker)
{
    return IS_CONS(x) && CAR(x) == marker && IS_CONS(CDR(x)) && NILP(CDR(CDR(x)));
}

static int has_comma(V x)
{
    while (IS_CONS(x)) {
        if (CAR(x) == s_comma || CAR(x) == s_comma_at) return 1;
        if (has_comma(CAR(x))) return 1;
        x = CDR(x);
    }
    if (IS_VECTOR(x)) {
        for (size_t i = 0; i < VEC(x)->len; i++) if (has_comma(VEC(x)->items[i])) return 1;
    }
    return 0;
}

static int self_evaluating(V x)
{
    if (IS_CONS(x)) return 0;
    if (IS_SYMBOL(x)) return x == NIL || x == T || (SYM(x)->h.flags & SYM_KEYWORD);
    return 1;
}

/* Append `item` to the list rooted at *head, *tail its last cons. */
static void push_end(V *head, V *tail, V item)
{
    V cell = lisp_cons(item, NIL);
    if (NILP(*head)) *head = cell;
    else CDR(*tail) = cell;
    *tail = cell;
}

static V bq_expand(Reader *r, V x, int line, int col);

static V bq_list(Reader *r, V x, int line, int col)
{
    V pieces = NIL, ptail = NIL, group = NIL, gtail = NIL, item = NIL, rest = x;
    GC_PROTECT4(pieces, ptail, group, gtail);
    GC_PROTECT2(item, rest);
    V tailform = UNBOUND;
    int spliced = 0;
    while (IS_CONS(rest)) {
        if (CAR(rest) == s_comma && is_marker(rest, s_comma)) {   /* (a . ,b) */
            tailform = CAR(CDR(rest));
            break;
        }
        if (CAR(rest) == s_comma_at) read_error_at(r, line, col, ",@ after a dot in a backquote");
        item = CAR(rest);
        if (is_marker(item, s_comma_at)) {
            if (!NILP(group)) {
                item = lisp_cons(s_list, group);
                push_end(&pieces, &ptail, item);
                group = gtail = NIL;
                item = CAR(rest);
            }
            push_end(&pieces, &ptail, CAR(CDR(item)));
            spliced = 1;
        } else {
            item = bq_expand(r, item, line, col);
            push_end(&group, &gtail, item);
        }
        rest = CDR(rest);
    }
    if (tailform == UNBOUND && !NILP(rest)) tailform = bq_expand(r, rest, line, col);
    item = tailform == UNBOUND ? NIL : tailform;   /* keep it rooted */
    if (!NILP(group)) {
        if (tailform != UNBOUND) {
            push_end(&group, &gtail, item);
            item = lisp_cons(s_list_star, group);
        } else {
            item = lisp_cons(s_list, group);
        }
        push_end(&pieces, &ptail, item);
    } else if (tailform != UNBOUND) {
        push_end(&pieces, &ptail, item);
    }
    V result = NILP(CDR(pieces)) && !spliced ? CAR(pieces) : lisp_cons(s_append, pieces);
    GC_UNPROTECT(6);
    return result;
}

static V bq_expand(Reader *r, V x, int line, int col)
{
    if (is_marker(x, s_comma)) return CAR(CDR(x));
    if (is_marker(x, s_comma_at)) read_error_at(r, line, col, ",@ right after a backquote");
    if (!has_comma(x)) {
        if (self_evaluating(x)) return x;
        V q = NIL;
        GC_PROTECT(x);
        q = lisp_cons(x, NIL);
        q = lisp_cons(s_quote, q);
        GC_UNPROTECT(1);
        return q;
    }
    if (IS_VECTOR(x)) {   /* `#(a ,b) => (apply #'vector `(a ,b)) */
        V list = NIL, tail = NIL, form = NIL;
        GC_PROTECT4(x, list, tail, form);
        for (size_t i = 0; i < VEC(x)->len; i++) push_end(&list, &tail, VEC(x)->items[i]);
        form = bq_list(r, list, line, col);
        form = lisp_cons(form, NIL);
        list = lisp_list(2, s_function, s_vector);
        form = lisp_cons(list, form);
        form = lisp_cons(s_apply, form);
        GC_UNPROTECT(4);
        return form;
    }
    GC_PROTECT(x);
    V v = bq_list(r, x, line, col);
    GC_UNPROTECT(1);
    return v;
}

/* ---------------------------------------------------------------------------------------
 * Dispatch on the first character
 * ------------------------------------------------------------------------------------- */

static V read_vector(Reader *r, int line, int col)
{
    V list = read_list_body(r, line, col, 1);   /* #(a . (b)) is #(A B), as in SBCL */
    GC_PROTECT(list);
    intptr_t n = lisp_list_length(list);
    if (n < 0) read_error_at(r, line, col, "a dotted list cannot be a vector");
    V vec = lisp_make_vector((size_t)n, NIL);
    size_t i = 0;
    for (V p = list; IS_CONS(p); p = CDR(p)) VEC(vec)->items[i++] = CAR(p);
    GC_UNPROTECT(1);
    return vec;
}

static V read_radix(Reader *r, int radix, int line, int col)
{
    int c = getch(r);
    if (c == EOF) read_eof_in(r, line, col, "a number");
    TokenInfo ti;
    read_token(r, c, line, col, &ti);
    int kind = ti.escaped ? NUM_NONE : number_syntax(tok, tok_len, radix);
    if (kind != NUM_INTEGER && kind != NUM_RATIO)
        read_error_at(r, line, col, "%s is not a number in radix %d", tok, radix);
    if (kind == NUM_INTEGER && tok[tok_len - 1] == '.')
        read_error_at(r, line, col, "%s is not a number in radix %d", tok, radix);
    return make_number(r, tok, tok_len, kind, radix, line, col);
}

static int read_dispatch(Reader *r, V *out, int line, int col)
{
    int c = getch(r);
    int numarg = -1;   /* the decimal argument of #NNr (ignored, as SBCL does, by #' #| #x) */
    while (c >= '0' && c <= '9') {
        numarg = (numarg < 0 ? 0 : numarg) * 10 + (c - '0');
        if (numarg > 1000) numarg = 1000;
        c = getch(r);
    }
    if (c == EOF) read_eof_in(r, line, col, "a # form");
    if (c == 'r' || c == 'R') {
        if (numarg < 2 || numarg > 36) read_error_at(r, line, col, "#r needs a radix from 2 to 36");
        *out = read_radix(r, numarg, line, col);
        return R_OBJ;
    }
    if (numarg >= 0 && !strchr("'|xXoObB", c))
        read_error_at(r, line, col, "a numeric argument to #%c is not supported", c > ' ' && c < 127 ? c : '?');
    switch (c) {
    case '\'': {
        V f = read_object(r, line, col, "a #' form");
        *out = wrap(r, s_function, f, line, col);
        return R_OBJ;
    }
    case '(':
        *out = read_vector(r, line, col);
        return R_OBJ;
    case '\\':
        *out = read_character(r, line, col);
        return R_OBJ;
    case '|':
        skip_block_comment(r, line, col);
        return R_NONE;
    case ':': {   /* #:NAME, an uninterned symbol, as the printer writes gensyms */
        int c2 = getch(r);
        if (c2 == EOF) read_eof_in(r, line, col, "a #: symbol");
        TokenInfo ti;
        read_token(r, c2, line, col, &ti);
        if (ti.colons) read_error_at(r, line, col, "a #: symbol cannot have a package prefix");
        if (!ti.escaped && number_syntax(tok, tok_len, 10) != NUM_NONE)
            read_error_at(r, line, col, "#:%s: a number cannot be a symbol name", tok);
        V name = lisp_make_string(tok, tok_len);
        V sym = lisp_make_symbol(name);
        SYM(sym)->h.flags |= SYM_UNINTERNED;
        *out = sym;
        return R_OBJ;
    }
    case 'x': case 'X': *out = read_radix(r, 16, line, col); return R_OBJ;
    case 'o': case 'O': *out = read_radix(r, 8, line, col); return R_OBJ;
    case 'b': case 'B': *out = read_radix(r, 2, line, col); return R_OBJ;
    default:
        if (c > ' ' && c < 127) read_error_at(r, line, col, "unsupported reader syntax #%c", c);
        read_error_at(r, line, col, "unsupported reader syntax # followed by byte %d", c);
    }
}

static int read_item(Reader *r, V *out)
{
    skip_whitespace_and_comments(r);
    int line = r->src->line, col = r->src->col;
    int c = getch(r);
    if (c == EOF) return R_EOF;
    if (c == ')') return R_CLOSE;
    if (++r->depth > READ_DEPTH_LIMIT)
        read_error_at(r, line, col, "forms nested more than %d deep", READ_DEPTH_LIMIT);
    int kind = R_OBJ;
    switch (c) {
    case '(':
        *out = read_list_body(r, line, col, 1);
        break;
    case '\'':
        *out = wrap(r, s_quote, read_object(r, line, col, "a quoted form"), line, col);
        break;
    case '"':
        *out = read_string(r, line, col);
        break;
    case '#':
        kind = read_dispatch(r, out, line, col);
        break;
    case '`': {
        r->bq_depth++;
        V f = read_object(r, line, col, "a backquoted form");
        GC_PROTECT(f);
        r->bq_depth--;
        *out = bq_expand(r, f, line, col);
        GC_UNPROTECT(1);
        if (IS_CONS(*out)) record(r, *out, line, col);
        break;
    }
    case ',': {
        if (r->bq_depth == 0) read_error_at(r, line, col, "comma not inside a backquote");
        V marker = s_comma;
        int n = peekc(r);
        if (n == '@' || n == '.') { getch(r); marker = s_comma_at; }
        r->bq_depth--;
        V f = read_object(r, line, col, "a comma form");
        r->bq_depth++;
        *out = wrap(r, marker, f, line, col);
        break;
    }
    default: {
        TokenInfo ti;
        read_token(r, c, line, col, &ti);
        if (!ti.escaped) {
            if (ti.only_dots) {
                if (tok_len == 1) { kind = R_DOT; break; }
                read_error_at(r, line, col, "too many dots");
            }
            int num = number_syntax(tok, tok_len, 10);
            if (num != NUM_NONE) {
                *out = make_number(r, tok, tok_len, num, 10, line, col);
                break;
            }
        }
        *out = make_symbol_token(r, &ti, line, col);
    }
    }
    r->depth--;
    return kind;
}

/* ---------------------------------------------------------------------------------------
 * Entry
 * ------------------------------------------------------------------------------------- */

int reader_read(ReadSource *s, int flags, V *out)
{
    Reader r;
    r.src = s;
    r.flags = flags;
    r.depth = 0;
    r.bq_depth = 0;
    ReadSource saved = *s;
    volatile long fpos = -1;
    size_t root_top = gc_root_top;
    if (flags & READ_TRACK) {
        loc_clear();
        free(loc_file);
        loc_file = strdup(s->file ? s->file : "");
    }
    if (flags & READ_ALLOW_INCOMPLETE) {
        if (s->fp) fpos = ftell(s->fp);
        if (setjmp(r.incomplete)) {
            gc_root_top = root_top;
            if (flags & READ_TRACK) loc_clear();
            *s = saved;
            if (s->fp && fpos >= 0) fseek(s->fp, fpos, SEEK_SET);
            return READ_INCOMPLETE;
        }
    }
    V v = NIL;
    int result, top_line = s->line, top_col = s->col;
    for (;;) {
        skip_whitespace_and_comments(&r);
        top_line = s->line;
        top_col = s->col;
        int k = read_item(&r, &v);
        if (k == R_NONE) continue;
        if (k == R_EOF) { result = READ_EOF; break; }
        if (k == R_CLOSE) read_error_at(&r, s->line, s->col - 1, "unmatched close parenthesis");
        if (k == R_DOT) read_error_at(&r, s->line, s->col - 1, "dot context error");
        result = READ_FORM;
        break;
    }
    if (result == READ_FORM && !(flags & READ_PRESERVE_WHITESPACE) && is_whitespace(peekc(&r)))
        getch(&r);
    if (s->fp && s->peeked >= 0) { ungetc(s->peeked, s->fp); s->peeked = -2; }
    if (result == READ_FORM) {
        *out = v;
        if ((flags & READ_TRACK) && IS_CONS(v)) {
            loc_form_root = v;
            loc_top_form = v;
            loc_top_line = top_line;
            loc_top_col = top_col;
        }
    }
    return result;
}

/* ---------------------------------------------------------------------------------------
 * read-from-string
 * ------------------------------------------------------------------------------------- */

static size_t index_arg(V v, size_t dflt, size_t max, const char *name)
{
    if (v == UNBOUND || NILP(v)) return dflt;
    if (!IS_FIXNUM(v) || FIXNUM_VAL(v) < 0 || (size_t)FIXNUM_VAL(v) > max)
        lisp_type_error("READ-FROM-STRING", name, v, "(INTEGER 0 length)");
    return (size_t)FIXNUM_VAL(v);
}

DEFUN_MV("READ-FROM-STRING", read_from_string, 1, -1,
         "(string &optional (eof-error-p t) eof-value &key (start 0) end preserve-whitespace)",
         "Read one object from STRING between START and END. Return it and the index of the "
         "first character not read. At the end of the text, signal an error, or return "
         "EOF-VALUE when EOF-ERROR-P is NIL.")
{
    V kv[3] = { UNBOUND, UNBOUND, UNBOUND };
    if (!IS_STRING(argv[0])) lisp_type_error(self->name, "STRING", argv[0], "STRING");
    int eof_error = argc < 2 || !NILP(argv[1]);
    V eof_value = argc >= 3 ? argv[2] : NIL;
    if (argc > 3) lisp_keys(self, argc, argv, 3, kv);
    String *str = STR(argv[0]);
    size_t end = index_arg(kv[1], str->len, str->len, "END");
    size_t start = index_arg(kv[0], 0, end, "START");
    int flags = (kv[2] != UNBOUND && !NILP(kv[2])) ? READ_PRESERVE_WHITESPACE : 0;
    ReadSource src;
    reader_source_text(&src, "string", str->data, end, start);
    V form = NIL;
    int k = reader_read(&src, flags, &form);
    V vals[2];
    if (k == READ_EOF) {
        if (eof_error)
            lisp_error("END-OF-FILE", "%s: end of file at index %zu", self->name, src.pos);
        vals[0] = eof_value;
    } else {
        vals[0] = form;
    }
    vals[1] = MAKE_FIXNUM((intptr_t)src.pos);
    return lisp_values(2, vals);
}

void init_reader(void)
{
    s_quote = lisp_intern("QUOTE");
    s_function = lisp_intern("FUNCTION");
    s_list = lisp_intern("LIST");
    s_list_star = lisp_intern("LIST*");
    s_append = lisp_intern("APPEND");
    s_apply = lisp_intern("APPLY");
    s_vector = lisp_intern("VECTOR");
    s_comma = lisp_intern(",");
    s_comma_at = lisp_intern(",@");
    gc_add_root(&loc_form_root);
    REGISTER(read_from_string);
}
