/* printer.c — the text of values under prin1 (escape) and princ, matching SBCL with
 * *print-pretty* off in the forms a program of the subset can observe: symbols with |..|
 * where the reader needs it, 'X and #'F, dotted lists, vectors, characters by name, doubles
 * through numfmt, and #<...> for what cannot be read back. */
#include "lisp/printer.h"

#include <string.h>

#include "lisp/core.h"
#include "lisp/numbers.h"
#include "lisp/pprint.h"
#include "lisp/reader.h"
#include "lisp/structs.h"

/* Whether prin1 must write a symbol name between bars: it holds a character the reader
 * would not take as it is (lower case, whitespace, macro characters, ':', '#', bytes beyond
 * ASCII), or it could be read as a number -- a "potential number" of CLHS 2.3.1.1, which
 * includes names like 1A and 1.5E3X that are no actual number. The states follow SBCL's
 * printer so that the same names get bars. */
enum { A_DIGIT = 1, A_UPPER = 2, A_LOWER = 4, A_SIGN = 8, A_EXT = 16, A_DOT = 32,
       A_SLASH = 64, A_OTHER = 128, A_FUNNY = 256 };

static int char_attribute(unsigned char c)
{
    if (c >= '0' && c <= '9') return A_DIGIT;
    if (c >= 'A' && c <= 'Z') return A_UPPER;
    if (c >= 'a' && c <= 'z') return A_LOWER;
    if (c == '+' || c == '-') return A_SIGN;
    if (c == '^' || c == '_') return A_EXT;
    if (c == '.') return A_DOT;
    if (c == '/') return A_SLASH;
    if (c && strchr("!@$%&*=~[]{}?<>", c)) return A_OTHER;
    return A_FUNNY;
}

static int needs_bars(const char *name, size_t n)
{
    const unsigned char *s = (const unsigned char *)name;
    size_t i = 0;
    int a = 0;
    /* take the next character into a and go to STATE; at the end of the name, the answer is
     * "bars unless the last character is a sign" when AT_END, else "no bars" */
#define NEXT(state, at_end) do { \
        if (i == n) return (at_end) ? !(a & A_SIGN) : 0; \
        a = char_attribute(s[i++]); \
        goto state; \
    } while (0)
    NEXT(start, 1);
start:
    if (a & A_DIGIT) NEXT(digit, 1);
    if (a & (A_UPPER | A_OTHER | A_SLASH)) NEXT(other, 0);
    if (a & A_DOT) NEXT(dot_found, 1);
    if (a & (A_SIGN | A_EXT)) NEXT(start_stuff, 0);
    return 1;
other:   /* no number: only characters the reader would change or stop at need bars */
    for (size_t k = i - 1; k < n; k++)
        if (char_attribute(s[k]) & (A_LOWER | A_FUNNY)) return 1;
    return 0;
dot_found:   /* leading dots */
    if (a & A_UPPER) NEXT(start_dot_marker, 0);
    if (a & A_DIGIT) NEXT(dot_digit, 1);
    if (a & A_OTHER) NEXT(other, 0);
    if (a & (A_EXT | A_SLASH | A_SIGN)) NEXT(start_dot_stuff, 0);
    if (a & A_DOT) NEXT(dot_found, 1);
    return 1;
start_stuff:   /* signs and extension characters before any digit or dot */
    if (a & A_DIGIT) NEXT(digit, 1);
    if (a & A_OTHER) NEXT(other, 0);
    if (a & A_UPPER) NEXT(start_marker, 0);
    if (a & A_DOT) NEXT(start_dot_stuff, 0);
    if (a & (A_SIGN | A_EXT | A_SLASH)) NEXT(start_stuff, 0);
    return 1;
start_marker:   /* a letter there: a second one ends any number */
    if (a & A_UPPER) NEXT(other, 0);
    goto start_stuff;
start_dot_stuff:   /* leading stuff with a dot and no digit yet */
    if (a & A_UPPER) NEXT(start_dot_stuff, 0);
    if (a & A_DIGIT) NEXT(dot_digit, 1);
    if (a & (A_SIGN | A_EXT | A_DOT | A_SLASH)) NEXT(start_dot_stuff, 0);
    if (a & A_OTHER) NEXT(other, 0);
    return 1;
start_dot_marker:
    if (a & A_UPPER) NEXT(other, 0);
    goto start_dot_stuff;
dot_digit:   /* digits with a dot somewhere */
    if (a & A_UPPER) NEXT(dot_marker, 1);
    if (a & A_DIGIT) NEXT(dot_digit, 1);
    if (a & A_OTHER) NEXT(other, 0);
    if (a & (A_SIGN | A_EXT | A_DOT | A_SLASH)) NEXT(dot_digit, 1);
    return 1;
dot_marker:
    if (a & A_UPPER) NEXT(other, 0);
    goto dot_digit;
digit:   /* digits, no dot */
    if (a & A_DIGIT) NEXT(digit, 1);
    if (a & A_OTHER) NEXT(other, 0);
    if (a & A_UPPER) NEXT(marker, 1);
    if (a & (A_EXT | A_SLASH | A_SIGN)) NEXT(digit, 1);
    if (a & A_DOT) NEXT(dot_digit, 1);
    return 1;
marker:   /* a letter after digits: an exponent marker, unless another letter follows */
    if (a & A_UPPER) NEXT(other, 0);
    goto digit;
#undef NEXT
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

void print_compound(StrBuf *out, V v, PrintElement elt, int arg, int depth)
{
    if (IS_VECTOR(v)) {
        Vector *vec = VEC(v);
        sb_puts(out, "#(");
        for (size_t i = 0; i < vec->len; i++) {
            if (i) sb_putc(out, ' ');
            elt(out, vec->items[i], arg, depth + 1);
        }
        sb_putc(out, ')');
        return;
    }
    V head = CAR(v), rest = CDR(v);
    if ((head == S_QUOTE || head == S_FUNCTION) && IS_CONS(rest) && NILP(CDR(rest))) {
        sb_puts(out, head == S_QUOTE ? "'" : "#'");
        elt(out, CAR(rest), arg, depth + 1);
        return;
    }
    sb_putc(out, '(');
    for (;;) {
        elt(out, CAR(v), arg, depth + 1);
        v = CDR(v);
        if (NILP(v)) break;
        if (!IS_CONS(v)) {
            sb_puts(out, " . ");
            elt(out, v, arg, depth + 1);
            break;
        }
        sb_putc(out, ' ');
        lisp_check_interrupt();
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
    case OT_CONS: case OT_VECTOR: print_compound(out, v, print_obj, escape, depth); break;
    case OT_SYMBOL: print_symbol(out, v, escape); break;
    case OT_STRING: print_string(out, v, escape); break;
    case OT_DOUBLE: case OT_RATIO: num_print(out, v); break;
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
        V sname, names;
        const V *slots;
        int ns;
        if (struct_view(v, &sname, &names, &slots, &ns)) {
            /* #S(NAME :SLOT value ...), the values under this print's escaping */
            sb_puts(out, "#S(");
            print_obj(out, sname, 1, depth + 1);
            for (int i = 0; i < ns; i++, names = IS_CONS(names) ? CDR(names) : NIL) {
                sb_putc(out, ' ');
                if (IS_CONS(names)) print_obj(out, lisp_keyword(STR(SYM(CAR(names))->name)->data), 1, depth + 1);
                sb_putc(out, ' ');
                print_obj(out, slots[i], escape, depth + 1);
            }
            sb_putc(out, ')');
        } else if (o->type && o->type->print) o->type->print(v, out);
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
    return sb_take_string(&b);
}

void init_printer(void)
{
    init_pprint();
}
