/* printer.c — the text of values under prin1 (escape) and princ, matching SBCL with
 * *print-pretty* off in the forms a program of the subset can observe: symbols with |..|
 * where the reader needs it, 'X and #'F, dotted lists, vectors, characters by name, doubles
 * through numfmt, and #<...> for what cannot be read back. */
#include "lisp/printer.h"

#include <string.h>

#include "lisp/core.h"
#include "lisp/numbers.h"
#include "lisp/reader.h"

static int is_letter(int c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
static int is_digit(int c) { return c >= '0' && c <= '9'; }

/* CLHS 2.3.1.1 potential numbers (upper-case names only reach here): such a name must be
 * escaped even when it is not an actual number, e.g. |1A| and |1.5E3X|. */
static int potential_number(const char *s, size_t n)
{
    if (n == 0) return 0;
    int digit = 0;
    for (size_t i = 0; i < n; i++) {
        int c = (unsigned char)s[i];
        if (is_digit(c)) digit = 1;
        else if (is_letter(c)) {
            if (i + 1 < n && is_letter((unsigned char)s[i + 1])) return 0;
        } else if (!strchr("+-/.^_", c)) return 0;
    }
    if (!digit) return 0;
    int first = (unsigned char)s[0];
    if (!(is_digit(first) || strchr("+-.^_", first))) return 0;
    return s[n - 1] != '+' && s[n - 1] != '-';
}

static int needs_bars(const char *s, size_t n)
{
    if (n == 0) return 1;
    int dots = 1;
    for (size_t i = 0; i < n; i++) {
        int c = (unsigned char)s[i];
        if (c != '.') dots = 0;
        if (c <= ' ' || c >= 127 || (c >= 'a' && c <= 'z') || strchr("()'\";`,|\\:#", c))
            return 1;
    }
    if (dots) return 1;
    return reader_token_is_number(s, n) || potential_number(s, n);
}

void print_symbol_name(StrBuf *out, const char *name, size_t len, int escape)
{
    if (!escape || !needs_bars(name, len)) {
        sb_write(out, name, len);
        return;
    }
    sb_putc(out, '|');
    for (size_t i = 0; i < len; i++) {
        if (name[i] == '|' || name[i] == '\\') sb_putc(out, '\\');
        sb_putc(out, name[i]);
    }
    sb_putc(out, '|');
}

static void print_symbol(StrBuf *out, V sym, int escape)
{
    String *name = STR(SYM(sym)->name);
    if (escape && (SYM(sym)->h.flags & SYM_KEYWORD)) sb_putc(out, ':');
    else if (escape && (SYM(sym)->h.flags & SYM_UNINTERNED)) sb_puts(out, "#:");
    print_symbol_name(out, name->data, name->len, escape);
}

static void print_string(StrBuf *out, V s, int escape)
{
    String *str = STR(s);
    if (!escape) { sb_write(out, str->data, str->len); return; }
    sb_putc(out, '"');
    for (size_t i = 0; i < str->len; i++) {
        char c = str->data[i];
        if (c == '"' || c == '\\') sb_putc(out, '\\');
        sb_putc(out, c);
    }
    sb_putc(out, '"');
}

static void print_char(StrBuf *out, int code, int escape)
{
    if (!escape) { sb_putc(out, (char)code); return; }
    sb_puts(out, "#\\");
    const char *name = code == ' ' ? NULL : reader_char_name(code);
    if (name) sb_puts(out, name);
    else sb_putc(out, (char)code);
}

static const char *symbol_cname(V v)
{
    return IS_SYMBOL(v) ? STR(SYM(v)->name)->data : NULL;
}

static void print_function(StrBuf *out, V v)
{
    if (OBJ(v)->type == OT_BUILTIN) {
        sb_printf(out, "#<FUNCTION %s>", ((Builtin *)v)->name);
        return;
    }
    V name = CLO(v)->name;
    int macro = (OBJ(v)->flags & CLO_MACRO) != 0;
    sb_puts(out, macro ? "#<FUNCTION (MACRO-FUNCTION " : "#<FUNCTION ");
    if (IS_SYMBOL(name) && !NILP(name)) print_symbol(out, name, 1);
    else if (IS_CONS(name)) lisp_print_to(out, name, 1);
    else sb_puts(out, "(LAMBDA)");
    sb_puts(out, macro ? ")>" : ">");
}

static void print_condition(StrBuf *out, V v, int escape)
{
    Condition *c = COND(v);
    const char *type = symbol_cname(c->type);
    if (!escape) {
        if (IS_STRING(c->message)) print_string(out, c->message, 0);
        else sb_printf(out, "Condition of type %s was signalled.", type ? type : "CONDITION");
        return;
    }
    sb_printf(out, "#<%s", type ? type : "CONDITION");
    if (IS_STRING(c->message)) { sb_putc(out, ' '); print_string(out, c->message, 1); }
    sb_putc(out, '>');
}

static void print_stream(StrBuf *out, V v)
{
    Stream *s = STREAM(v);
    switch (OBJ(v)->flags) {
    case ST_FILE_OUT: case ST_FILE_IN:
        sb_puts(out, "#<FILE-STREAM");
        if (IS_STRING(s->name)) { sb_putc(out, ' '); print_string(out, s->name, 1); }
        sb_putc(out, '>');
        break;
    case ST_STRING_OUT: case ST_STRING_IN:
        sb_puts(out, "#<STRING-STREAM>");
        break;
    default:
        sb_puts(out, "#<STREAM>");
    }
}

static void print_obj(StrBuf *out, V v, int escape, int depth);

static void print_list(StrBuf *out, V v, int escape, int depth)
{
    V head = CAR(v), rest = CDR(v);
    if ((head == S_QUOTE || head == S_FUNCTION) && IS_CONS(rest) && NILP(CDR(rest))) {
        sb_puts(out, head == S_QUOTE ? "'" : "#'");
        print_obj(out, CAR(rest), escape, depth + 1);
        return;
    }
    sb_putc(out, '(');
    for (;;) {
        print_obj(out, CAR(v), escape, depth + 1);
        v = CDR(v);
        if (NILP(v)) break;
        if (!IS_CONS(v)) {
            sb_puts(out, " . ");
            print_obj(out, v, escape, depth + 1);
            break;
        }
        sb_putc(out, ' ');
    }
    sb_putc(out, ')');
}

static void print_obj(StrBuf *out, V v, int escape, int depth)
{
    if (IS_FIXNUM(v)) { num_print(out, v); return; }
    if (IS_CHAR(v)) { print_char(out, CHAR_VAL(v), escape); return; }
    if (!IS_PTR(v) || v == 0) { sb_puts(out, v == UNBOUND ? "#<UNBOUND>" : "#<?>"); return; }
    if (depth > PRINT_DEPTH_LIMIT) { sb_puts(out, "..."); return; }
    CHECK_CSTACK();
    switch (OBJ(v)->type) {
    case OT_CONS: print_list(out, v, escape, depth); break;
    case OT_SYMBOL: print_symbol(out, v, escape); break;
    case OT_STRING: print_string(out, v, escape); break;
    case OT_DOUBLE: case OT_RATIO: num_print(out, v); break;
    case OT_VECTOR: {
        Vector *vec = VEC(v);
        sb_puts(out, "#(");
        for (size_t i = 0; i < vec->len; i++) {
            if (i) sb_putc(out, ' ');
            print_obj(out, vec->items[i], escape, depth + 1);
        }
        sb_putc(out, ')');
        break;
    }
    case OT_BUILTIN: case OT_CLOSURE: print_function(out, v); break;
    case OT_HASHTABLE: {
        static const char *const tests[] = { "EQ", "EQL", "EQUAL", "EQUALP" };
        HashTable *h = (HashTable *)v;
        sb_printf(out, "#<HASH-TABLE :TEST %s :COUNT %zu>",
                  h->test >= 0 && h->test <= 3 ? tests[h->test] : "EQL", h->count);
        break;
    }
    case OT_STREAM: print_stream(out, v); break;
    case OT_CONDITION: print_condition(out, v, escape); break;
    case OT_OPAQUE: {
        Opaque *o = (Opaque *)v;
        if (o->type && o->type->print) o->type->print(v, out);
        else sb_printf(out, "#<%s>", o->type && o->type->name ? o->type->name : "OBJECT");
        break;
    }
    default: sb_puts(out, "#<INTERNAL>");
    }
}

void lisp_print_to(StrBuf *out, V v, int escape)
{
    print_obj(out, v, escape, 0);
}

V lisp_print_to_string(V v, int escape)
{
    StrBuf b;
    sb_init(&b);
    print_obj(&b, v, escape, 0);
    V s = lisp_make_string(b.data ? b.data : "", b.len);
    sb_free(&b);
    return s;
}

void init_printer(void)
{
}
