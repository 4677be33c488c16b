/* pprint.c — the pretty printer used while *print-pretty* is true: an object becomes a flat
 * text with logical blocks, conditional newlines and indentations marked in it (following
 * SBCL's standard pprint-dispatch layouts), then one pass feeds it through a model of SBCL's
 * pretty stream (its XP queue and its buffer) for a right margin and a starting column. */
#include "lisp/pprint.h"

#include <stdlib.h>
#include <string.h>

#include "lisp/format.h"
#include "lisp/core.h"
#include "lisp/eval.h"
#include "lisp/printer.h"
#include "lisp/structs.h"


/* ---- the marked text ---- */

enum { OP_START, OP_END, OP_NL, OP_INDENT };
enum { NL_LINEAR, NL_FILL, NL_MISER, NL_MANDATORY, NL_LITERAL };
enum { IND_BLOCK, IND_CURRENT };

typedef struct {
    size_t pos;        /* byte offset in the text where the operation sits */
    size_t match;      /* START: index of its END */
    size_t end;        /* START, NL: index of the newline ending its section, or the count */
    int kind, sub, depth, amount;
} Op;

typedef struct {
    StrBuf text;
    Op *ops;
    size_t n, cap;
    int depth;         /* blocks open while building */
    int escape;
    int nosugar;       /* inside DECLARE: (QUOTE X) and (FUNCTION F) keep their long form */
    int level;         /* nesting of objects, against runaway depth */
    int forced;        /* mandatory or literal newlines made */
    int dry;           /* a first pass that only checks the form fits flat: no operations */
    size_t *wends;     /* where each write of text ends, WRITE_CHAR set for a single char */
    size_t nw, wcap;
    size_t limit;      /* in that pass, the text that fits */
} PP;

static V S_PRINT_PRETTY, S_RIGHT_MARGIN, S_MISER_WIDTH, K_IN, K_FORMAT_CONTROL, K_FORMAT_ARGUMENTS;

int pp_enabled(void)
{
    V v = SYM(S_PRINT_PRETTY)->value;
    return v != UNBOUND && !NILP(v);
}

/* In the first pass: the form is known not to print flat (too long, or a forced newline). */
static int gave_up(const PP *p) { return p->dry && (p->forced || p->text.len > p->limit); }

static void add_op(PP *p, int kind, int sub, int amount)
{
    if (p->dry) return;
    if (p->n == p->cap) p->ops = lisp_grow(p->ops, &p->cap, sizeof *p->ops, 64);
    Op *o = &p->ops[p->n++];
    o->pos = p->text.len;
    o->kind = kind;
    o->sub = sub;
    o->depth = p->depth;
    o->amount = amount;
    o->match = 0;
}

#define WRITE_CHAR ((size_t)1 << (sizeof(size_t) * 8 - 1))

static void mark_write(PP *p)
{
    if (p->nw == p->wcap) p->wends = lisp_grow(p->wends, &p->wcap, sizeof *p->wends, 64);
    p->wends[p->nw++] = p->text.len;
}

/* inline, so that the length of a literal is known when compiling */
static inline void text(PP *p, const char *s)
{
    size_t n = strlen(s);
    StrBuf *t = &p->text;
    if (n == 1 && t->len + 2 <= t->cap) {   /* the common one character, without a call */
        t->data[t->len++] = s[0];
        t->data[t->len] = 0;
    } else sb_write(t, s, n);
    if (!p->dry && n) {
        mark_write(p);
        if (n == 1 && s[0] == ' ') p->wends[p->nw - 1] |= WRITE_CHAR;
    }
}
static void nl(PP *p, int kind)
{
    add_op(p, OP_NL, kind, 0);
    if (kind == NL_MANDATORY || kind == NL_LITERAL) p->forced = 1;
}
static void indent(PP *p, int kind, int n) { add_op(p, OP_INDENT, kind, n); }

static inline void begin(PP *p, const char *prefix)
{
    text(p, prefix);
    add_op(p, OP_START, 0, 0);
    p->depth++;
}

static inline void end(PP *p, const char *suffix)
{
    p->depth--;
    add_op(p, OP_END, 0, 0);
    text(p, suffix);
}

/* An atom as printer.c writes it; a newline inside it (a string's) is a literal newline. */
static void atom(PP *p, V v)
{
    size_t start = p->text.len;
    lisp_print_to(&p->text, v, p->escape);
    size_t k = start;
    if (!IS_FIXNUM(v) && !(IS_PTR(v) && (OBJ(v)->type == OT_DOUBLE || OBJ(v)->type == OT_RATIO)))
        while (k < p->text.len && p->text.data[k] != '\n') k++;
    else k = p->text.len;
    if (k == p->text.len) {
        if (k > start && !p->dry) mark_write(p);
        return;
    }
    size_t len = p->text.len - start;
    char *copy = malloc(len);
    if (!copy) lisp_error("STORAGE-CONDITION", "out of memory");
    memcpy(copy, p->text.data + start, len);
    p->text.len = start;
    size_t a = 0;
    for (size_t i = 0; i < len; i++) {
        if (copy[i] != '\n') continue;
        sb_write(&p->text, copy + a, i - a);
        if (i > a && !p->dry) mark_write(p);
        nl(p, NL_LITERAL);
        a = i + 1;
    }
    sb_write(&p->text, copy + a, len - a);
    if (len > a && !p->dry) mark_write(p);
    free(copy);
}

/* ---- layouts ---- */

static void object(PP *p, V v);

/* The next element of the list being printed in a block (CL's pprint-pop): 0 at the end, where
 * a dotted tail has been written as ". X". */
static int next(PP *p, V *l, V *out)
{
    if (NILP(*l) || gave_up(p)) return 0;
    if (!IS_CONS(*l)) {
        text(p, ". ");
        object(p, *l);
        *l = NIL;
        return 0;
    }
    *out = CAR(*l);
    *l = CDR(*l);
    return 1;
}

/* In a layout: POP(x) takes the next element or ends the block, OUT prints the next one,
 * DONE_IF_END ends the block when the list is exhausted (format's ~^). */
#define POP(x) do { if (!next(p, &l, &(x))) goto done; } while (0)
#define OUT() do { V e_; POP(e_); object(p, e_); } while (0)
#define DONE_IF_END() do { if (NILP(l)) goto done; } while (0)

/* A block over list l: a non-list is printed as it is (CL's pprint-logical-block). */
#define LIST_BLOCK(v) if (!IS_CONS(v) && !NILP(v)) { object(p, v); return; } \
    V l = (v); begin(p, "(")

typedef void (*Layout)(PP *p, V list);

/* ---- layouts as programs ----
 * Most of SBCL's layouts are FORMAT strings (~:<...~:>) over the form's elements; here each is
 * a string of steps of the same kind, run by run_layout inside a block "(...)":
 *   o        the next element (~W); the block ends when there is none
 *   ^        the block ends when the list is exhausted (~^)
 *   ' '      a space
 *   f l m M  a fill, linear, miser or mandatory newline (~:_ ~_ ~@_ ~:@_)
 *   1 3 c    indent the block by 1 or 3, or to the current column (~1I ~3I ~0:I)
 *   { }      the steps between, again and again until the block ends (~@{ ~})
 *   T        the rest as TAGBODY's: tags at the block's indentation, forms one further,
 *            each after a space and a linear newline
 * and steps that print the next element with a layout of its own:
 *   F N      filled or linear (pprint-fill, pprint-linear)
 *   L        a lambda list
 *   D        DOLIST's (var form result)
 *   Q        a part of a LOOP: a clause's keyword after a mandatory newline
 *   K I      a clause of CASE (keys filled) or of TYPECASE (as linear_items)
 *   b g v    LET's bindings, FLET's definitions, DO's variables: a list of its own whose
 *            items are one a line when they do not fit */
static void run_layout(PP *p, V list, const char *prog);

static void lay_fill(PP *p, V list) { run_layout(p, list, "^{o^ f}"); }
static void lay_linear(PP *p, V list) { run_layout(p, list, "^{o^ l}"); }

/* a function call: arguments filled (or each on a line) after the operator, aligned */
static void lay_call(PP *p, V list) { run_layout(p, list, "^o^ fc{o^ f}"); }
static void lay_spread(PP *p, V list) { run_layout(p, list, "^o^ fc{o^ M}"); }

/* (block name . body), (when test . body), (defvar name value doc), ... */
static void lay_block(PP *p, V list) { run_layout(p, list, "^o^3 fo1{^ lo}"); }
static void lay_lambda(PP *p, V list) { run_layout(p, list, "^o^3 fL1{^ lo}"); }
static void lay_defun(PP *p, V list) { run_layout(p, list, "^o^ mco^ fL1{^ lo}"); }

/* a list whose elements are separated by linear newlines, as LET's bindings are; and one
 * whose first element is filled, as a CASE clause's keys or an &key parameter's (var key) */
static void linear_items(PP *p, V v) { run_layout(p, v, "^o{^ lo}"); }
static void fill_head_items(PP *p, V v) { run_layout(p, v, "^F{^ lo}"); }

/* (OP head (item ...) . body), as SBCL lays out LET and FLET: the items one a line when
 * they do not fit, then the body on lines of its own (~1I~^~:@_~@{~W~^ ~_~}) */
static void lay_let(PP *p, V list) { run_layout(p, list, "^o^ mb1^M{o^ l}"); }

/* one definition of FLET or LABELS: (name lambda-list . body) */
static void flet_def(PP *p, V v) { run_layout(p, v, "^o^3 fL1M{^o^ l}"); }

/* FLET without a body (or a name like (FLET F :IN G)): the elements without breaks */
static void flet_plain(PP *p, V list) { run_layout(p, list, "^o{^ o}"); }

static void lay_flet(PP *p, V list)
{
    V r = CDR(list);
    if (!IS_CONS(r) || !IS_CONS(CDR(r)) || CAR(CDR(r)) == K_IN) {
        flet_plain(p, list);
        return;
    }
    run_layout(p, list, "^o^ mg1^M{o^ l}");
}

static void lay_if(PP *p, V list) { run_layout(p, list, "^o^ co^ M{o^ M}"); }

static void lay_quote(PP *p, V list)
{
    V rest = CDR(list);
    if (IS_CONS(rest) && NILP(CDR(rest)) && !p->nosugar) {
        text(p, CAR(list) == S_FUNCTION ? "#'" : "'");
        object(p, CAR(rest));
        return;
    }
    lay_fill(p, list);
}

static void lay_declare(PP *p, V list)
{
    int saved = p->nosugar;
    p->nosugar = 1;
    lay_spread(p, list);
    p->nosugar = saved;
}

/* (setq a 1 b 2): each pair on a line of its own, the value indented when it must move */
static void lay_setq(PP *p, V list)
{
    LIST_BLOCK(list);
    DONE_IF_END();
    OUT();
    DONE_IF_END();
    text(p, " ");
    if (!IS_CONS(l)) text(p, ". ");
    nl(p, NL_MISER);
    if (!IS_CONS(l)) { object(p, l); goto done; }
    begin(p, "");
    for (int value = 0;; value = !value) {   /* a place, then its value */
        V x;
        indent(p, IND_BLOCK, value ? 0 : 2);
        if (!next(p, &l, &x)) break;
        object(p, x);
        if (NILP(l)) break;
        text(p, " ");
        nl(p, value ? NL_MANDATORY : NL_FILL);
    }
    end(p, "");
done:
    end(p, ")");
}

static void lay_tagbody(PP *p, V list) { run_layout(p, list, "^oT"); }

static void lay_case(PP *p, V list) { run_layout(p, list, "^o^ 3fo1{^ lK}"); }
static void lay_typecase(PP *p, V list) { run_layout(p, list, "^o^ 3fo1{^ lI}"); }

static void lay_dbind(PP *p, V list) { run_layout(p, list, "^o^3 lL^ lo^1{^ lo}"); }

/* one variable of DO: (var init step) */
static void do_var(PP *p, V v) { run_layout(p, v, "^o^ mco{^ lo}"); }
static void lay_do(PP *p, V list) { run_layout(p, list, "^o^ cv^ lNT"); }

/* DOLIST's and DOTIMES's (var form result) */
static void dolist_spec(PP *p, V v) { run_layout(p, v, "^o^ fco{^ lo}"); }
static void lay_dolist(PP *p, V list) { run_layout(p, list, "^o^3 fDT"); }

static const char *const loop_clauses[] = {
    "AND", "WITH", "FOR", "INITIALLY", "FINALLY", "DO", "DOING", "COLLECT", "COLLECTING",
    "APPEND", "APPENDING", "NCONC", "NCONCING", "COUNT", "COUNTING", "SUM", "SUMMING",
    "MAXIMIZE", "MAXIMIZING", "MINIMIZE", "MINIMIZING", "IF", "WHEN", "UNLESS", "END",
    "WHILE", "UNTIL", "REPEAT", "ALWAYS", "NEVER", "THEREIS", NULL
};

static int loop_clause_p(V x)
{
    if (!IS_SYMBOL(x)) return 0;
    const char *nm = STR(SYM(x)->name)->data;
    for (int i = 0; loop_clauses[i]; i++)
        if (!strcmp(nm, loop_clauses[i])) return 1;
    return 0;
}

static void lay_loop(PP *p, V list)
{
    V clauses = CDR(list);
    if (!IS_CONS(clauses) || IS_CONS(CAR(clauses))) { lay_spread(p, list); return; }
    run_layout(p, list, "o^ co^ {Q^ }");
}

static void lay_prog2(PP *p, V list) { run_layout(p, list, "^o^3 fo^ lo^1{^ lo}"); }
static void lay_progv(PP *p, V list) { run_layout(p, list, "^o^3 lo^ lo^1{^ lo}"); }
static void lay_prog(PP *p, V list) { run_layout(p, list, "^o^ mFT"); }

/* a call of a macro with &body after n other parameters: those on lines of their own
 * indented 3 after the first, the body on lines of its own indented 1 */
static void call_form(PP *p, V list, int n)
{
    LIST_BLOCK(list);
    OUT();
    DONE_IF_END();
    text(p, " ");
    for (int i = 0; i < n; i++) {
        if (i > 0) {
            indent(p, IND_BLOCK, 3);
            nl(p, NL_MANDATORY);
        }
        OUT();
        DONE_IF_END();
    }
    indent(p, IND_BLOCK, 1);
    nl(p, NL_MANDATORY);
    for (;;) {
        OUT();
        DONE_IF_END();
        nl(p, NL_MANDATORY);
    }
done:
    end(p, ")");
}

static void lay_define_condition(PP *p, V list) { call_form(p, list, 3); }

/* A lambda list: its parameters are printed with linear newlines, after &key their (var key)
 * filled as well. */
static void lambda_list(PP *p, V ll)
{
    LIST_BLOCK(ll);
    int key = 0, first = 1;
    for (;;) {
        DONE_IF_END();
        if (!first) text(p, " ");
        V arg;
        POP(arg);
        if (arg == S_AND_OPTIONAL || arg == S_AND_AUX || arg == S_AND_REST || arg == S_AND_BODY) {
            key = 0;
            nl(p, NL_LINEAR);
        } else if (arg == S_AND_KEY) {
            key = 1;
            nl(p, NL_LINEAR);
        } else nl(p, NL_FILL);
        if (key) fill_head_items(p, arg);
        else linear_items(p, arg);
        first = 0;
    }
done:
    end(p, ")");
}

/* The elements of list v in a block of their own, each printed by ITEM, with a space (when
 * SPACE) and a newline of KIND between two: LET's bindings, FLET's definitions, DO's
 * variables. A non-list is printed as it is. */
static void item_list(PP *p, V v, Layout item, int space, int kind)
{
    if (!IS_CONS(v) && !NILP(v)) {
        object(p, v);
        return;
    }
    begin(p, "(");
    for (;;) {
        if (NILP(v)) break;
        if (!IS_CONS(v)) { text(p, ". "); object(p, v); break; }
        V it = CAR(v);
        v = CDR(v);
        item(p, it);
        if (NILP(v)) break;
        if (space) text(p, " ");
        nl(p, kind);
    }
    end(p, ")");
}

/* Runs a layout program (above) over list. */
static void run_layout(PP *p, V list, const char *prog)
{
    LIST_BLOCK(list);
    const char *loop = prog;
    for (const char *s = prog;; s++) {
        V x;
        switch (*s) {
        case 0: goto done;
        case 'o': OUT(); break;
        case '^': DONE_IF_END(); break;
        case ' ': text(p, " "); break;
        case 'f': nl(p, NL_FILL); break;
        case 'l': nl(p, NL_LINEAR); break;
        case 'm': nl(p, NL_MISER); break;
        case 'M': nl(p, NL_MANDATORY); break;
        case '1': indent(p, IND_BLOCK, 1); break;
        case '3': indent(p, IND_BLOCK, 3); break;
        case 'c': indent(p, IND_CURRENT, 0); break;
        case '{': loop = s; break;
        case '}': s = loop; break;
        case 'T':
            for (;;) {
                DONE_IF_END();
                text(p, " ");
                POP(x);
                indent(p, IND_BLOCK, IS_CONS(x) ? 1 : 0);
                nl(p, NL_LINEAR);
                object(p, x);
            }
        case 'F': POP(x); lay_fill(p, x); break;
        case 'N': POP(x); lay_linear(p, x); break;
        case 'L': POP(x); lambda_list(p, x); break;
        case 'D': POP(x); dolist_spec(p, x); break;
        case 'K': POP(x); fill_head_items(p, x); break;
        case 'I': POP(x); linear_items(p, x); break;
        case 'Q':
            POP(x);
            if (loop_clause_p(x)) nl(p, NL_MANDATORY);
            object(p, x);
            break;
        case 'b': POP(x); item_list(p, x, linear_items, 1, NL_LINEAR); break;
        case 'g': POP(x); item_list(p, x, flet_def, 1, NL_LINEAR); break;
        case 'v': POP(x); item_list(p, x, do_var, 0, NL_MANDATORY); break;
        default: lisp_error("PROGRAM-ERROR", "pprint: no layout step '%c'", *s);
        }
    }
done:
    end(p, ")");
}

static void vector(PP *p, V v)
{
    Vector *vec = VEC(v);
    begin(p, "#(");
    for (size_t i = 0; i < vec->len && !gave_up(p); i++) {
        if (i) {
            text(p, " ");
            if (!p->dry) p->wends[p->nw - 1] &= ~WRITE_CHAR;   /* SBCL writes it with FORMAT */
            nl(p, NL_FILL);
        }
        object(p, vec->items[i]);
    }
    end(p, ")");
}

/* ---- the dispatch table: SBCL's layouts of the standard operators ---- */

static const struct { const char *names; Layout fn; } table_spec[] = {
    { "LAMBDA", lay_lambda },
    { "DECLARE DECLAIM", lay_declare },
    { "BLOCK CATCH RETURN-FROM THROW EVAL-WHEN MULTIPLE-VALUE-CALL MULTIPLE-VALUE-PROG1 "
      "UNWIND-PROTECT", lay_block },
    { "FLET LABELS MACROLET", lay_flet },
    { "FUNCTION QUOTE", lay_quote },
    { "IF", lay_if },
    { "LET LET* SYMBOL-MACROLET", lay_let },
    { "LOCALLY PROGN", lay_linear },
    { "PROGV", lay_progv },
    { "SETQ PSETQ SETF PSETF", lay_setq },
    { "TAGBODY", lay_tagbody },
    { "CASE CCASE ECASE", lay_case },
    { "CTYPECASE ETYPECASE TYPECASE", lay_typecase },
    { "DEFCONSTANT DEFPARAMETER DEFSTRUCT DEFVAR", lay_block },
    { "DEFINE-MODIFY-MACRO DEFINE-SETF-EXPANDER DEFMACRO DEFSETF DEFTYPE DEFUN", lay_defun },
    { "DESTRUCTURING-BIND", lay_dbind },
    { "DO DO*", lay_do },
    { "DO-ALL-SYMBOLS DO-EXTERNAL-SYMBOLS DO-SYMBOLS DOLIST DOTIMES", lay_dolist },
    { "LOOP", lay_loop },
    { "MULTIPLE-VALUE-BIND PROG2", lay_prog2 },
    { "MULTIPLE-VALUE-SETQ PROG1 PPRINT-LOGICAL-BLOCK PRINT-UNREADABLE-OBJECT", lay_block },
    { "PROG PROG*", lay_prog },
    { "STEP TIME WITH-STANDARD-IO-SYNTAX", lay_linear },
    { "UNLESS WHEN", lay_block },
    { "WITH-COMPILATION-UNIT WITH-SIMPLE-RESTART WITH-HASH-TABLE-ITERATOR "
      "WITH-PACKAGE-ITERATOR WITH-INPUT-FROM-STRING WITH-OUTPUT-TO-STRING WITH-OPEN-FILE "
      "WITH-OPEN-STREAM", lay_block },
    /* standard macros SBCL defines without &body, which the library may define with it */
    { "AND OR COND ASSERT CHECK-TYPE INCF DECF PUSH POP PUSHNEW RETURN IGNORE-ERRORS "
      "HANDLER-CASE NTH-VALUE MULTIPLE-VALUE-LIST", lay_call },
    { "DEFINE-CONDITION", lay_define_condition },
};

#define TABLE_SIZE 256   /* a power of two above the number of names */
static struct { V sym; Layout fn; } table[TABLE_SIZE];

static unsigned slot_of(V sym)
{
    return (unsigned)(((uintptr_t)sym >> 4) * 2654435761u) & (TABLE_SIZE - 1);
}

static Layout table_get(V sym)
{
    for (unsigned i = slot_of(sym);; i = (i + 1) & (TABLE_SIZE - 1)) {
        if (table[i].sym == sym) return table[i].fn;
        if (!table[i].sym) return NULL;
    }
}

static void table_put(V sym, Layout fn)
{
    unsigned i = slot_of(sym);
    while (table[i].sym && table[i].sym != sym) i = (i + 1) & (TABLE_SIZE - 1);
    table[i].sym = sym;
    table[i].fn = fn;
}

/* For a macro defined with defmacro: the number of parameters before &body (a dotted lambda
 * list counts as &body), or -1 when there is none: SBCL lays out such calls by it. */
static int macro_body_position(V fn)
{
    if (!IS_PTR(fn) || OBJ(fn)->type != OT_CLOSURE || !(OBJ(fn)->flags & CLO_MACRO)) return -1;
    V ll = eval_closure_lambda_list(fn);
    int n = 0;
    for (; IS_CONS(ll); ll = CDR(ll)) {
        V a = CAR(ll);
        if (a == S_AND_BODY) return n;
        if (a == S_AND_ENVIRONMENT) { if (IS_CONS(CDR(ll))) ll = CDR(ll); continue; }
        if (a != S_AND_OPTIONAL) n++;
    }
    return NILP(ll) ? -1 : n;
}

static void list_object(PP *p, V v)
{
    V head = CAR(v);
    if (IS_SYMBOL(head)) {
        Layout fn = table_get(head);
        if (fn) { fn(p, v); return; }
        V f = SYM(head)->function;
        int n = macro_body_position(f);
        if (n >= 0) { call_form(p, v, n); return; }
        if (f != UNBOUND || eval_special_form_p(head)) { lay_call(p, v); return; }
    }
    lay_fill(p, v);
}

/* a structure, as SBCL's default structure printer lays it out: a slot a line when the
 * whole does not fit, the value beside its key unless in miser mode */
static void structure(PP *p, V name, V names, const V *slots, int n)
{
    begin(p, "#S(");
    object(p, name);
    for (int i = 0; i < n && !gave_up(p); i++, names = IS_CONS(names) ? CDR(names) : NIL) {
        text(p, " ");
        nl(p, NL_LINEAR);
        if (IS_CONS(names)) {   /* the key keeps its colon under princ too */
            text(p, ":");
            text(p, STR(SYM(CAR(names))->name)->data);
        }
        text(p, " ");
        nl(p, NL_MISER);
        object(p, slots[i]);
    }
    end(p, ")");
}

static void object(PP *p, V v)
{
    V sname, snames;
    const V *sslots;
    int ns;
    if (IS_PTR(v) && v != 0 && struct_view(v, &sname, &snames, &sslots, &ns)) {
        if (p->level > PRINT_DEPTH_LIMIT) { text(p, "..."); return; }
        if (gave_up(p)) return;
        CHECK_CSTACK();
        p->level++;
        structure(p, sname, snames, sslots, ns);
        p->level--;
        return;
    }
    if (!IS_PTR(v) || v == 0 || (!IS_CONS(v) && !IS_VECTOR(v))) { atom(p, v); return; }
    if (p->level > PRINT_DEPTH_LIMIT) { text(p, "..."); return; }
    if (gave_up(p)) return;
    CHECK_CSTACK();
    p->level++;
    if (IS_CONS(v)) list_object(p, v);
    else vector(p, v);
    p->level--;
}

/* ---- layout ---- */

/* Each START's END, and where each section ends: at the next newline at the same depth or
 * outside (SBCL's section-end). */
static void find_sections(PP *p)
{
    size_t n = p->n;
    size_t *stack = malloc((n + 1) * sizeof *stack);
    if (!stack) lisp_error("STORAGE-CONDITION", "out of memory");
    size_t sp = 0;
    for (size_t i = 0; i < n; i++) {
        Op *o = &p->ops[i];
        if (o->kind == OP_START) stack[sp++] = i;
        else if (o->kind == OP_END && sp) p->ops[stack[--sp]].match = i;
    }
    /* backwards: the newlines after i that no earlier one hides, depths rising to the top */
    sp = 0;
    for (size_t i = n; i-- > 0;) {
        Op *o = &p->ops[i];
        if (o->kind != OP_START && o->kind != OP_NL) continue;
        size_t lo = 0, hi = sp;   /* the topmost entry with depth <= o->depth */
        while (lo < hi) {
            size_t mid = (lo + hi) / 2;
            if (p->ops[stack[mid]].depth <= o->depth) lo = mid + 1; else hi = mid;
        }
        o->end = lo ? stack[lo - 1] : n;
        if (o->kind == OP_NL) {
            while (sp && p->ops[stack[sp - 1]].depth >= o->depth) sp--;
            stack[sp++] = i;
        }
    }
    free(stack);
}

typedef struct { int start, indent, line; } Block;   /* a logical block being laid out */

/* ---- layout, as SBCL's pretty stream does it while the text arrives ----
 * A conditional newline or a block waits in a queue until it can be decided: a block fits if
 * the text up to the end of its section fits on the line; a fill newline breaks if its section
 * does not fit or the section before it took more than one line; linear ones break inside a
 * block that did not fit; a mandatory or literal newline decides everything still waiting as
 * "does not fit". Only the decisions are needed for the text, except at one place: SBCL's
 * buffer (128 characters to start with) is written out as it stands when it fills on a line
 * already past the margin, and a blank written out that way stays at the end of its line when
 * the line then breaks just after it. Which blanks go in one by one (WRITE-CHAR) and which as
 * strings decides when that happens, so the text records each write. */

typedef struct {
    PP *p;
    StrBuf *out;
    char *buf;
    size_t cap, fill;
    long offset;           /* character position = buffer index + offset */
    long start_col;        /* the column of buf[0] */
    int line, width, miser;
    Block *bl;
    int bt;
    size_t qh, enq;        /* the queue: operations qh .. enq-1 */
} Pretty;

static long st_column(const Pretty *s, long posn) { return s->start_col + (posn - s->offset); }

static int st_misering(const Pretty *s)
{
    return s->miser >= 0 && s->width - s->bl[s->bt].start <= s->miser;
}

/* SBCL's fits-on-line-p: 1 fits, 0 does not, -1 not known yet */
static int st_fits(const Pretty *s, const Op *o, int force)
{
    if (o->end < s->enq) return st_column(s, (long)s->p->ops[o->end].pos) <= s->width;
    if (force) return 0;
    if (s->start_col + (long)s->fill > s->width) return 0;
    return -1;
}

static void st_grow(Pretty *s, size_t want)
{
    if (want <= s->cap) return;
    char *b = realloc(s->buf, want);
    if (!b) lisp_error("STORAGE-CONDITION", "out of memory");
    s->buf = b;
    s->cap = want;
}

static void st_output_line(Pretty *s, const Op *o)
{
    int literal = o->sub == NL_LITERAL;
    size_t consume = (size_t)((long)o->pos - s->offset), print = consume;
    if (!literal) while (print > 0 && s->buf[print - 1] == ' ') print--;
    sb_write(s->out, s->buf, print);
    sb_putc(s->out, '\n');
    s->line++;
    s->start_col = 0;
    size_t prefix = literal ? 0 : (size_t)s->bl[s->bt].indent;
    long shift = (long)consume - (long)prefix;
    size_t nfill = (size_t)((long)s->fill - shift);
    if (nfill > s->cap) {
        size_t c2 = s->cap * 2, c3 = s->cap + (nfill - s->cap) * 5 / 4;
        st_grow(s, c2 > c3 ? c2 : c3);
    }
    memmove(s->buf + prefix, s->buf + consume, s->fill - consume);
    memset(s->buf, ' ', prefix);
    s->fill = nfill;
    s->offset += shift;
    if (!literal) s->bl[s->bt].line = s->line;
}

static int st_maybe_output(Pretty *s, int force)
{
    int any = 0;
    Op *ops = s->p->ops;
    while (s->qh < s->enq) {
        Op *o = &ops[s->qh];
        switch (o->kind) {
        case OP_NL: {
            int brk = 1;
            if (o->sub == NL_MISER) brk = st_misering(s);
            else if (o->sub == NL_FILL && !st_misering(s) && s->line <= s->bl[s->bt].line) {
                int f = st_fits(s, o, force);
                if (f < 0) return any;
                brk = !f;
            }
            if (brk) { any = 1; st_output_line(s, o); }
            break;
        }
        case OP_INDENT:
            if (!st_misering(s)) {
                long c = (o->sub == IND_BLOCK ? s->bl[s->bt].start : st_column(s, (long)o->pos)) +
                         o->amount;
                s->bl[s->bt].indent = c < 0 ? 0 : (int)c;
            }
            break;
        case OP_START: {
            int f = st_fits(s, o, force);
            if (f < 0) return any;
            if (f) { s->qh = o->match + 1; continue; }   /* the whole block as it is */
            long col = st_column(s, (long)o->pos);
            s->bt++;
            s->bl[s->bt] = (Block){ (int)col, (int)col, s->line };
            break;
        }
        case OP_END:
            if (s->bt) s->bt--;
            break;
        }
        s->qh++;
    }
    return any;
}

static size_t st_ensure_space(Pretty *s, size_t want)
{
    for (;;) {
        if (s->cap > s->fill) return s->cap - s->fill;
        if ((long)s->fill > s->width) {
            if (!st_maybe_output(s, 0)) {   /* write out the partial line */
                size_t count = s->qh < s->enq ? (size_t)((long)s->p->ops[s->qh].pos - s->offset)
                                              : s->fill;
                sb_write(s->out, s->buf, count);
                s->start_col += (long)count;
                memmove(s->buf, s->buf + count, s->fill - count);
                s->fill -= count;
                s->offset += (long)count;
            }
            continue;
        }
        size_t c2 = s->cap * 2, c3 = s->cap + want * 5 / 4;
        st_grow(s, c2 > c3 ? c2 : c3);
    }
}

/* A string write makes room again once it has filled the buffer; a character write only
 * before it goes in. */
static void st_write(Pretty *s, const char *t, size_t n, int by_char)
{
    if (by_char) {
        st_ensure_space(s, 1);
        s->buf[s->fill++] = *t;
        return;
    }
    for (;;) {
        size_t avail = st_ensure_space(s, n), count = avail < n ? avail : n;
        memcpy(s->buf + s->fill, t, count);
        s->fill += count;
        t += count;
        n -= count;
        if (!count) break;
    }
}

static void layout(PP *p, StrBuf *out, int col, int width, int miser)
{
    find_sections(p);
    Pretty s = { .p = p, .out = out, .start_col = col, .width = width, .miser = miser };
    st_grow(&s, 128);
    s.bl = malloc(((size_t)p->n + 2) * sizeof *s.bl);
    if (!s.bl) lisp_error("STORAGE-CONDITION", "out of memory");
    s.bl[0] = (Block){ 0, 0, 0 };
    size_t tpos = 0, w = 0;
    for (size_t i = 0; i <= p->n; i++) {
        size_t upto = i < p->n ? p->ops[i].pos : p->text.len;
        while (tpos < upto) {   /* the writes before this operation, one by one */
            while (w < p->nw && (p->wends[w] & ~WRITE_CHAR) <= tpos) w++;
            size_t e = upto;
            int by_char = 0;
            if (w < p->nw && (p->wends[w] & ~WRITE_CHAR) <= upto) {
                e = p->wends[w] & ~WRITE_CHAR;
                by_char = (p->wends[w] & WRITE_CHAR) != 0 && e == tpos + 1;
            }
            st_write(&s, p->text.data + tpos, e - tpos, by_char);
            tpos = e;
        }
        if (i == p->n) break;
        s.enq = i + 1;
        Op *o = &p->ops[i];
        if (o->kind == OP_NL) st_maybe_output(&s, o->sub == NL_LITERAL || o->sub == NL_MANDATORY);
    }
    st_maybe_output(&s, 0);
    sb_write(out, s.buf, s.fill);
    free(s.buf);
    free(s.bl);
}

/* Buffers kept from one call to the next, so that printing a short form allocates nothing; a
 * call that finds them taken (printing inside printing) or that grew them large uses its own. */
#define SPARE_MAX 4096
static struct { int held; StrBuf text; Op *ops; size_t cap, *wends, wcap; } spare;

static int int_setting(V sym, int def)
{
    V v = SYM(sym)->value;
    if (IS_FIXNUM(v) && FIXNUM_VAL(v) >= 0 && FIXNUM_VAL(v) < 1000000) return (int)FIXNUM_VAL(v);
    return def;
}

/* princ of a condition made with a format control writes its report again, as CL does, so
 * that a list in it is laid out for the column and the printer settings of now. A type with
 * a :report of its own (define-condition) has its message written by that instead, and
 * arguments made circular since keep the message they gave when the condition was made. */
static int report_condition(StrBuf *out, V v, int column)
{
    V ctl = UNBOUND, args = NIL;
    for (V l = COND(v)->initargs; IS_CONS(l) && IS_CONS(CDR(l)); l = CDR(CDR(l))) {
        if (CAR(l) == K_FORMAT_CONTROL && ctl == UNBOUND) ctl = CAR(CDR(l));
        else if (CAR(l) == K_FORMAT_ARGUMENTS) args = CAR(CDR(l));
    }
    if (!IS_STRING(ctl)) return 0;
    V rep = condition_report(COND(v)->type);
    if (rep != UNBOUND && !NILP(rep)) return 0;
    int n = 0;
    for (V l = args, slow = args; IS_CONS(l); l = CDR(l))
        if (++n % 2 == 0 && (slow = CDR(slow)) == CDR(l)) return 0;
    /* the arguments stay reachable from v, which the caller holds */
    V *argv = malloc((size_t)(n ? n : 1) * sizeof *argv);
    if (!argv) lisp_error("STORAGE-CONDITION", "out of memory");
    n = 0;
    for (V l = args; IS_CONS(l); l = CDR(l)) argv[n++] = CAR(l);
    StrBuf b;
    sb_init(&b);
    format_at(&b, column, STR(ctl)->data, STR(ctl)->len, n, argv);
    free(argv);
    sb_write(out, b.data ? b.data : "", b.len);
    sb_free(&b);
    return 1;
}

void pp_print_mode(StrBuf *out, V v, int escape, int column, int pretty)
{
    if (!escape && IS_PTR(v) && v != 0 && OBJ(v)->type == OT_CONDITION &&
        report_condition(out, v, column))
        return;
    V sn_, sl_;
    const V *ss_;
    int n_;
    if (!pretty || !IS_PTR(v) || v == 0 ||
        (!IS_CONS(v) && !IS_VECTOR(v) && !struct_view(v, &sn_, &sl_, &ss_, &n_))) {
        lisp_print_to(out, v, escape);
        return;
    }
    PP p = { .escape = escape };
    if (spare.held) {   /* the buffers of the last call, when no other call holds them */
        p.text = spare.text;
        p.text.len = 0;
        p.ops = spare.ops;
        p.cap = spare.cap;
        p.wends = spare.wends;
        p.wcap = spare.wcap;
        spare.held = 0;
    } else sb_init(&p.text);
    int width = int_setting(S_RIGHT_MARGIN, 80);
    int flat = 0;
    if (column <= width) {   /* first, whether it all fits on the line */
        p.dry = 1;
        p.limit = (size_t)(width - column);
        object(&p, v);
        flat = !gave_up(&p);
        if (!flat) {
            p.text.len = 0;
            p.nw = 0;
            p.dry = p.forced = p.depth = p.level = 0;
        }
    }
    if (flat) sb_write(out, p.text.data ? p.text.data : "", p.text.len);
    else {
        object(&p, v);
        V mw = SYM(S_MISER_WIDTH)->value;
        layout(&p, out, column, width, NILP(mw) ? -1 : int_setting(S_MISER_WIDTH, 40));
    }
    if (!spare.held && p.cap <= SPARE_MAX && p.wcap <= SPARE_MAX && p.text.cap <= SPARE_MAX * 8) {
        spare.held = 1;
        spare.text = p.text;
        spare.ops = p.ops;
        spare.cap = p.cap;
        spare.wends = p.wends;
        spare.wcap = p.wcap;
    } else {
        sb_free(&p.text);
        free(p.ops);
        free(p.wends);
    }
}

int pp_needs_column(V v)
{
    V sn, sl;
    const V *ss;
    int n;
    return IS_PTR(v) && v != 0 && (IS_CONS(v) || IS_VECTOR(v) || OBJ(v)->type == OT_CONDITION ||
                                   struct_view(v, &sn, &sl, &ss, &n));
}

void pp_print_at(StrBuf *out, V v, int escape, int column)
{
    pp_print_mode(out, v, escape, column, pp_enabled());
}

static V defvar(const char *name, V value)
{
    V s = lisp_intern(name);
    SYM(s)->h.flags |= SYM_SPECIAL;
    if (SYM(s)->value == UNBOUND) SYM(s)->value = value;
    return s;
}

void init_pprint(void)
{
    S_PRINT_PRETTY = defvar("*PRINT-PRETTY*", T);
    S_RIGHT_MARGIN = defvar("*PRINT-RIGHT-MARGIN*", NIL);
    K_IN = lisp_keyword("IN");
    K_FORMAT_CONTROL = lisp_keyword("FORMAT-CONTROL");
    K_FORMAT_ARGUMENTS = lisp_keyword("FORMAT-ARGUMENTS");
    S_MISER_WIDTH = defvar("*PRINT-MISER-WIDTH*", NIL);   /* SBCL's default: no miser mode */
    for (size_t i = 0; i < sizeof table_spec / sizeof table_spec[0]; i++) {
        const char *s = table_spec[i].names;
        while (*s) {
            const char *e = strchr(s, ' ');
            size_t len = e ? (size_t)(e - s) : strlen(s);
            char name[64];
            memcpy(name, s, len);
            name[len] = 0;
            table_put(lisp_intern(name), table_spec[i].fn);
            s += len;
            while (*s == ' ') s++;
        }
    }
}
