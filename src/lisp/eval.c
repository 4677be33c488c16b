/* eval.c — the evaluator in two steps. compile() is a pre-pass over a form: macros are
 * expanded once, lexical variables become frame slots (boxed only when a closure captures
 * them), closures capture flat vectors of boxes. The result is a tree of Nodes, each with
 * its own exec function, run against a frame of the value stack. */
#include "core.h"
#include "lisp/numbers.h"
#include "lisp/reader.h"
#include <stdlib.h>
#include <string.h>

#define VSTACK_SLOTS (8u << 20)
#define MAX_DEPTH 250000

V *vs_base, *vs_sp, *vs_limit;
V *call_stack;

static V handler_condition;   /* the condition a handler-case clause is running for */
static V block_counter_v;     /* unique identities for block and tagbody entries */
static intptr_t unique_counter;

static V *compile_roots;
static size_t compile_nroots;
void eval_mark_roots(void)
{
    for (int i = 0; i < call_depth && i < MAX_DEPTH; i++) lisp_mark(call_stack[i]);
    lisp_mark(handler_condition);
    lisp_mark(block_counter_v);
    for (size_t i = 0; i < compile_nroots; i++) lisp_mark(compile_roots[i]);
}

_Noreturn static void vstack_overflow(void) { lisp_stack_overflow(); }
#define VS_NEED(n) do { if (vs_sp + (n) >= vs_limit) vstack_overflow(); } while (0)

/* ======================================================================================
 * Nodes
 * ==================================================================================== */
static Node *new_node(ExecFn fn, int nslots)
{
    Node *n = (Node *)lisp_alloc_object(OT_INTERNAL, sizeof(Node) + (size_t)nslots * sizeof(V));
    n->h.flags = IK_NODE;
    n->h.aux = (uint32_t)nslots;
    n->exec = fn;
    for (int i = 0; i < nslots; i++) n->a[i] = NIL;
    return n;
}
/* ---- where call nodes came from: node address -> file, line, column (for messages) ---- */
static Node *cur_call;   /* the call or primitive node most recently started in this activation */
typedef struct { uintptr_t key; int file, line, col; } LocEntry;
#define LOC_EMPTY 0
#define LOC_GONE 1
static LocEntry *loctab;
static size_t loccap, locused;
static char **loc_files;
static int nloc_files;

static size_t loc_hash(uintptr_t k) { return (size_t)((k >> 3) * 0x9E3779B97F4A7C15ull); }

static void loc_insert(uintptr_t key, int file, int line, int col)
{
    if ((locused + 1) * 2 > loccap) {
        LocEntry *old = loctab;
        size_t oldcap = loccap;
        size_t cap = loccap ? loccap * 2 : 4096;
        LocEntry *t = calloc(cap, sizeof *t);
        if (!t) return;   /* a location is only for messages */
        loctab = t;
        loccap = cap;
        locused = 0;
        for (size_t i = 0; i < oldcap; i++)
            if (old[i].key > LOC_GONE) loc_insert(old[i].key, old[i].file, old[i].line, old[i].col);
        free(old);
    }
    size_t i = loc_hash(key) & (loccap - 1);
    while (loctab[i].key > LOC_GONE) i = (i + 1) & (loccap - 1);
    if (loctab[i].key == LOC_EMPTY) locused++;
    loctab[i] = (LocEntry){ key, file, line, col };
}

static LocEntry *loc_find(uintptr_t key)
{
    if (!loccap) return NULL;
    for (size_t i = loc_hash(key) & (loccap - 1);; i = (i + 1) & (loccap - 1)) {
        if (loctab[i].key == key) return &loctab[i];
        if (loctab[i].key == LOC_EMPTY) return NULL;
    }
}

/* called by the collector for a node with a recorded location */
void eval_forget_location(void *node)
{
    LocEntry *e = loc_find((uintptr_t)node);
    if (e) e->key = LOC_GONE;
}

static void note_location(Node *n, V form)
{
    const char *file;
    int line, col;
    if (!IS_CONS(form) || !reader_location(form, &file, &line, &col)) return;
    int id = -1;
    for (int i = 0; i < nloc_files; i++) if (!strcmp(loc_files[i], file)) { id = i; break; }
    if (id < 0) {
        char **nf = realloc(loc_files, (size_t)(nloc_files + 1) * sizeof *nf);
        if (!nf) return;
        loc_files = nf;
        char *copy = malloc(strlen(file) + 1);
        if (!copy) return;
        strcpy(copy, file);
        id = nloc_files++;
        loc_files[id] = copy;
    }
    loc_insert((uintptr_t)n, id, line, col);
    n->h.flags |= IK_HASLOC;
}

/* a new top-level form: no call of an earlier one may be blamed for its errors */
void eval_begin_toplevel(void) { cur_call = NULL; }

/* the location of the innermost located call at the last error, kept until the next */
static int err_file = -1, err_line, err_col;
void eval_snapshot_location(void)
{
    LocEntry *e = cur_call ? loc_find((uintptr_t)cur_call) : NULL;
    err_file = e ? e->file : -1;
    if (e) { err_line = e->line; err_col = e->col; }
}
int lisp_error_location(const char **file, int *line, int *col)
{
    if (err_file < 0) return 0;
    *file = loc_files[err_file];
    *line = err_line;
    *col = err_col;
    return 1;
}

/* small integers of a node live in its a[] as fixnums; this is the accessor */
#define NI(n, i) FIXNUM_VAL((n)->a[i])

typedef struct {
    ObjHeader h; ExecFn exec;
    V body, name, doc, arglist, params, boxed, freesrc, specials, nreq, nslots, block;
} LambdaNode;
#define LAMBDA_FIELDS 11
enum { LF_SIMPLE = 1, LF_ALLOW_OTHER = 2, LF_HAS_KEYS = 4 };
#define LN(v) ((LambdaNode *)(v))

enum { P_REQ, P_OPT, P_REST, P_KEY, P_AUX, P_WHOLE };
/* parameter record: kind slot init svar key boxed svarboxed sub special-symbol */
/* PR_LFLAGS: the lambda-list flags of a sub-pattern (PR_SUB), e.g. LF_ALLOW_OTHER */
enum { PR_KIND, PR_SLOT, PR_INIT, PR_SVAR, PR_KEYSYM, PR_BOXED, PR_SVBOXED, PR_SUB, PR_SPECIAL,
       PR_LFLAGS, PR_N };

/* ======================================================================================
 * Calling
 * ==================================================================================== */
static V apply_closure(V clo, int argc, V *args);

/* Common Lisp's operators that lie outside dessin's subset. Their arguments are often not
 * forms (slot lists, bindings), so evaluating them first, as an unknown function's arguments
 * are, would report some unbound variable instead; they are named as they are compiled. */
static void outside_subset_check(V op)
{
    static const char *const names[] = {
        "DEFCLASS", "DEFGENERIC", "DEFMETHOD", "DEFINE-METHOD-COMBINATION",
        "MAKE-INSTANCE", "WITH-SLOTS", "WITH-ACCESSORS", "MACROLET", "SYMBOL-MACROLET",
        "DEFINE-SYMBOL-MACRO", "PROGV", "HANDLER-BIND", "RESTART-CASE", "RESTART-BIND",
        "WITH-SIMPLE-RESTART", "DEFPACKAGE", "IN-PACKAGE", "DEFTYPE", "DEFINE-SETF-EXPANDER",
        "DEFSETF", "DEFINE-MODIFY-MACRO", "DEFINE-COMPILER-MACRO", "WITH-COMPILATION-UNIT",
        "PRINT-UNREADABLE-OBJECT", "PPRINT-LOGICAL-BLOCK", "FORMATTER", "LOAD-TIME-VALUE",
        "WITH-PACKAGE-ITERATOR", "DO-SYMBOLS", "DO-EXTERNAL-SYMBOLS", "DO-ALL-SYMBOLS",
        "WITH-HASH-TABLE-ITERATOR", "WITH-STANDARD-IO-SYNTAX", "STEP", "TRACE", "UNTRACE", NULL };
    const String *nm = STR(SYM(op)->name);
    for (int i = 0; names[i]; i++)
        if (!strcmp(nm->data, names[i]))
            lisp_error_with("UNDEFINED-FUNCTION", "NAME", op,
                            "%s is outside the subset of Common Lisp that dessin implements", nm->data);
}

_Noreturn static void undefined_function(V name)
{
    V s = lisp_print_to_string(name, 1);
    lisp_error_with("UNDEFINED-FUNCTION", "NAME", name, "undefined function %s", STR(s)->data);
}

_Noreturn static void builtin_count_error(Builtin *b, int argc)
{
    char want[64];
    if (b->max == b->min) snprintf(want, sizeof want, "%d", b->min);
    else if (b->max < 0) snprintf(want, sizeof want, "at least %d", b->min);
    else snprintf(want, sizeof want, "%d to %d", b->min, b->max);
    lisp_error("PROGRAM-ERROR", "%s: wrong number of arguments: %d (wants %s)", b->name, argc, want);
}

static inline V call_builtin(Builtin *b, int argc, V *args)
{
    if (argc < b->min || (b->max >= 0 && argc > b->max)) builtin_count_error(b, argc);
    V r = b->fn(argc, args);
    if (!(b->h.flags & BF_MULTIPLE_VALUES)) mv_count = 1;
    return r;
}

/* args must be on the value stack with args[-1] free for the callee's use */
static inline V call_on_stack(V fn, int argc, V *args)
{
    if (IS_PTR(fn)) {
        uint8_t t = OBJ(fn)->type;
        if (t == OT_CLOSURE) {
            if (OBJ(fn)->flags & CLO_MACRO) {
                lisp_error("UNDEFINED-FUNCTION", "%s is a macro, not a function",
                           lisp_func_name_cstr(fn) ? lisp_func_name_cstr(fn) : "?");
            }
            return apply_closure(fn, argc, args);
        }
        if (t == OT_BUILTIN) return call_builtin((Builtin *)fn, argc, args);
        if (t == OT_SYMBOL) {
            V f = SYM(fn)->function;
            if (f == UNBOUND || (SYM(fn)->h.flags & SYM_MACRO)) undefined_function(fn);
            return call_on_stack(f, argc, args);
        }
    }
    V s = lisp_print_to_string(fn, 1);
    lisp_error("TYPE-ERROR", "FUNCALL: the value %s is not a function", STR(s)->data);
}

V lisp_funcall(V fn, int argc, V *argv)
{
    V *base = vs_sp;
    VS_NEED(argc + 2);
    *vs_sp++ = fn;
    V *args = vs_sp;
    for (int i = 0; i < argc; i++) *vs_sp++ = argv[i];
    V r = call_on_stack(fn, argc, args);
    vs_sp = base;
    return r;
}
V lisp_funcall1(V fn, V a) { return lisp_funcall(fn, 1, &a); }
V lisp_funcall2(V fn, V a, V b) { V v[2] = { a, b }; return lisp_funcall(fn, 2, v); }

V lisp_apply_list(V fn, V list)
{
    V *base = vs_sp;
    *vs_sp++ = fn;
    V *args = vs_sp;
    int argc = 0;
    for (; IS_CONS(list); list = CDR(list)) {
        VS_NEED(2);
        *vs_sp++ = CAR(list);
        argc++;
    }
    V r = call_on_stack(fn, argc, args);
    vs_sp = base;
    return r;
}

const char *lisp_func_name_cstr(V fn)
{
    if (IS_PTR(fn) && OBJ(fn)->type == OT_CLOSURE && IS_SYMBOL(CLO(fn)->name))
        return STR(SYM(CLO(fn)->name)->name)->data;
    if (IS_PTR(fn) && OBJ(fn)->type == OT_BUILTIN) return ((Builtin *)fn)->name;
    return NULL;
}

V lisp_function_name(V fn)
{
    if (IS_PTR(fn) && OBJ(fn)->type == OT_CLOSURE) return CLO(fn)->name;
    if (IS_PTR(fn) && OBJ(fn)->type == OT_BUILTIN) return lisp_intern(((Builtin *)fn)->name);
    return NIL;
}

static inline V make_box(V v) { return lisp_cons(v, NIL); }

_Noreturn static void arg_count_error(V clo, int argc)
{
    const char *nm = lisp_func_name_cstr(clo);
    V ll = LN(CLO(clo)->lambda)->arglist;
    V s = lisp_print_to_string(ll, 1);
    lisp_error("PROGRAM-ERROR", "%s: wrong number of arguments: %d for lambda list %s",
               nm ? nm : "(LAMBDA)", argc, STR(s)->data);
}

static void bind_params(V clo, V recs, V *fp, V *args, int argc, int flags, V whole, V tail);

/* push the elements of LIST on the value stack; the tail after them (NIL for a proper list,
 * else the atom ending a dotted list, or LIST itself when it is an atom) */
static V list_to_stack(V list, int *n)
{
    int c = 0;
    for (; IS_CONS(list); list = CDR(list)) { VS_NEED(1); *vs_sp++ = CAR(list); c++; }
    *n = c;
    return list;
}

static void bind_one(V *fp, Node *r, V value)
{
    int slot = (int)NI(r, PR_SLOT);
    if (!NILP(r->a[PR_SUB])) {
        /* destructuring: the value is itself matched against a nested lambda list; a dotted
         * tail is what a dotted pattern or &rest receives */
        V *base = vs_sp;
        int n;
        V tail = list_to_stack(value, &n);
        bind_params(NIL, r->a[PR_SUB], fp, base, n, (int)NI(r, PR_LFLAGS), value, tail);
        vs_sp = base;
        return;
    }
    fp[slot] = NILP(r->a[PR_BOXED]) ? value : make_box(value);
    if (!NILP(r->a[PR_SPECIAL])) special_bind(r->a[PR_SPECIAL], value);
}

static void bind_svar(V *fp, Node *r, int supplied)
{
    if (NI(r, PR_SVAR) < 0) return;
    V v = BOOL(supplied);
    fp[NI(r, PR_SVAR)] = NILP(r->a[PR_SVBOXED]) ? v : make_box(v);
}

_Noreturn static void destructure_error(V clo, int argc, const char *why)
{
    if (!NILP(clo)) arg_count_error(clo, argc);
    lisp_error("PROGRAM-ERROR", "DESTRUCTURING-BIND: %s", why);
}

/* General lambda-list binding; args are copied above the frame first since the frame's
 * slots overlap them. WHOLE is the list destructured (for &whole) and TAIL the atom ending
 * it when it is dotted (for a dotted pattern or &rest); both NIL for a function call. */
static void bind_params(V clo, V recs, V *fp, V *args, int argc, int lflags, V whole, V tail)
{
    V *tmp = vs_sp;
    VS_NEED(argc + 3);
    for (int i = 0; i < argc; i++) tmp[i] = args[i];
    tmp[argc] = tail;        /* kept on the value stack, so the collector sees them */
    tmp[argc + 1] = whole;
    vs_sp = tmp + argc + 2;
    int pos = 0;
    int have_rest = 0, have_keys = 0, allow_other = (lflags & LF_ALLOW_OTHER) != 0;
    for (V l = recs; IS_CONS(l); l = CDR(l)) {
        Node *r = NODE(CAR(l));
        int kind = (int)NI(r, PR_KIND);
        if (kind == P_REST || kind == P_KEY) have_rest |= kind == P_REST, have_keys |= kind == P_KEY;
    }
    if (!NILP(tail) && !have_rest) destructure_error(clo, argc, "not a proper list");
    int keys_checked = 0;
    for (V l = recs; IS_CONS(l); l = CDR(l)) {
        Node *r = NODE(CAR(l));
        switch ((int)NI(r, PR_KIND)) {
        case P_WHOLE:
            bind_one(fp, r, tmp[argc + 1]);
            break;
        case P_REQ:
            if (pos >= argc) destructure_error(clo, argc, "too few elements");
            bind_one(fp, r, tmp[pos++]);
            break;
        case P_OPT:
            if (pos < argc) { bind_one(fp, r, tmp[pos++]); bind_svar(fp, r, 1); }
            else {
                V v = NILP(r->a[PR_INIT]) ? NIL : EXEC(r->a[PR_INIT], fp);
                bind_one(fp, r, v);
                bind_svar(fp, r, 0);
            }
            break;
        case P_REST: {
            V lst = tmp[argc];   /* the dotted tail, or NIL */
            GC_PROTECT(lst);
            for (int i = argc; i-- > pos;) lst = lisp_cons(tmp[i], lst);
            bind_one(fp, r, lst);
            GC_UNPROTECT(1);
            break;
        }
        case P_KEY: {
            if (!keys_checked) {
                keys_checked = 1;
                if ((argc - pos) % 2) destructure_error(clo, argc, "odd number of keyword arguments");
                V aok = lisp_keyword("ALLOW-OTHER-KEYS");
                for (int i = pos; i + 1 < argc; i += 2)
                    if (tmp[i] == aok && !NILP(tmp[i + 1])) allow_other = 1;
                if (!allow_other) {
                    for (int i = pos; i + 1 < argc; i += 2) {
                        int ok = tmp[i] == aok;
                        for (V m = recs; IS_CONS(m) && !ok; m = CDR(m)) {
                            Node *q = NODE(CAR(m));
                            if (NI(q, PR_KIND) == P_KEY && q->a[PR_KEYSYM] == tmp[i]) ok = 1;
                        }
                        if (!ok) {
                            V s = lisp_print_to_string(tmp[i], 1);
                            const char *nm = NILP(clo) ? NULL : lisp_func_name_cstr(clo);
                            lisp_error("PROGRAM-ERROR", "%s: unknown keyword argument %s",
                                       nm ? nm : "LAMBDA", STR(s)->data);
                        }
                    }
                }
            }
            int found = -1;
            for (int i = pos; i + 1 < argc; i += 2)
                if (tmp[i] == r->a[PR_KEYSYM]) { found = i + 1; break; }
            if (found >= 0) { bind_one(fp, r, tmp[found]); bind_svar(fp, r, 1); }
            else {
                V v = NILP(r->a[PR_INIT]) ? NIL : EXEC(r->a[PR_INIT], fp);
                bind_one(fp, r, v);
                bind_svar(fp, r, 0);
            }
            break;
        }
        case P_AUX: {
            V v = NILP(r->a[PR_INIT]) ? NIL : EXEC(r->a[PR_INIT], fp);
            bind_one(fp, r, v);
            break;
        }
        }
    }
    if (pos < argc && !have_rest && !have_keys) destructure_error(clo, argc, "too many elements");
    vs_sp = tmp;
}

static V apply_closure(V clo, int argc, V *args)
{
    LambdaNode *L = LN(CLO(clo)->lambda);
    int nslots = (int)FIXNUM_VAL(L->nslots);
    V *fp = args;
    if (call_depth >= MAX_DEPTH) lisp_stack_overflow();
    CHECK_CSTACK();
    if (lisp_interrupted) lisp_check_interrupt();
    fp[-1] = clo;
    size_t spec_depth = special_top;
    if (L->h.flags & LF_SIMPLE) {
        if (argc != FIXNUM_VAL(L->nreq)) arg_count_error(clo, argc);
        if (fp + nslots + 8 >= vs_limit) vstack_overflow();
        for (int i = argc; i < nslots; i++) fp[i] = NIL;
        vs_sp = fp + nslots;
        for (V b = L->boxed; !NILP(b); b = CDR(b)) {
            int s = (int)FIXNUM_VAL(CAR(b));
            fp[s] = make_box(fp[s]);
        }
    } else {
        int top = nslots > argc ? nslots : argc;
        if (fp + top + 8 >= vs_limit) vstack_overflow();
        vs_sp = fp + top;
        /* slots not holding arguments must be valid values before anything allocates */
        for (int i = argc; i < top; i++) fp[i] = NIL;
        call_stack[call_depth++] = clo;
        bind_params(clo, L->params, fp, args, argc, L->h.flags, NIL, NIL);
        call_depth--;
        for (int i = 0; i < nslots; i++) (void)0;
        vs_sp = fp + nslots;
    }
    call_stack[call_depth++] = clo;
    V r = EXEC(L->body, fp);
    call_depth--;
    if (special_top != spec_depth) special_unbind_to(spec_depth);
    return r;
}

/* ======================================================================================
 * Exec functions
 * ==================================================================================== */
static V x_const(Node *n, V *fp) { (void)fp; return n->a[0]; }
static V x_lref(Node *n, V *fp) { return fp[n->h.flags >> 1]; }
static V x_bref(Node *n, V *fp) { return CAR(fp[n->h.flags >> 1]); }
static V x_fref(Node *n, V *fp) { return CAR(VEC(CLO(fp[-1])->env)->items[n->h.flags >> 1]); }

/* Variable references and constants are the commonest operands: read them in place rather
 * than through an indirect call. */
static inline V EVAL(V node, V *fp)
{
    Node *n = NODE(node);
    if (n->exec == x_lref) return fp[n->h.flags >> 1];
    if (n->exec == x_const) return n->a[0];
    return n->exec(n, fp);
}

_Noreturn static void unbound_variable(V sym)
{
    lisp_error_with("UNBOUND-VARIABLE", "NAME", sym, "the variable %s is unbound", STR(SYM(sym)->name)->data);
}
static V x_gref(Node *n, V *fp)
{
    (void)fp;
    V v = SYM(n->a[0])->value;
    if (v == UNBOUND) unbound_variable(n->a[0]);
    return v;
}
static V x_lset(Node *n, V *fp) { return fp[n->h.flags >> 1] = EVAL(n->a[0], fp); }
static V x_bset(Node *n, V *fp) { V v = EXEC(n->a[0], fp); CAR(fp[n->h.flags >> 1]) = v; return v; }
static V x_fset(Node *n, V *fp)
{
    V v = EXEC(n->a[0], fp);
    CAR(VEC(CLO(fp[-1])->env)->items[n->h.flags >> 1]) = v;
    return v;
}
static V x_gset(Node *n, V *fp)
{
    V v = EXEC(n->a[1], fp);
    V sym = n->a[0];
    if (SYM(sym)->h.flags & SYM_CONSTANT)
        lisp_error("ERROR", "SETQ: %s is a constant and cannot be set", STR(SYM(sym)->name)->data);
    SYM(sym)->value = v;
    return v;
}
static V x_sv(Node *n, V *fp) { V v = EXEC(n->a[0], fp); mv_count = 1; return v; }

static V x_if(Node *n, V *fp)
{
    return NILP(EVAL(n->a[0], fp)) ? EXEC(n->a[2], fp) : EXEC(n->a[1], fp);
}
static V x_progn(Node *n, V *fp)
{
    uint32_t k = n->h.aux - 1;
    for (uint32_t i = 0; i < k; i++) EXEC(n->a[i], fp);
    return EXEC(n->a[k], fp);
}
static V x_and(Node *n, V *fp)
{
    uint32_t k = n->h.aux - 1;
    for (uint32_t i = 0; i < k; i++) if (NILP(EXEC(n->a[i], fp))) { mv_count = 1; return NIL; }
    return EXEC(n->a[k], fp);
}
static V x_or(Node *n, V *fp)
{
    uint32_t k = n->h.aux - 1;
    for (uint32_t i = 0; i < k; i++) { V v = EXEC(n->a[i], fp); if (!NILP(v)) { mv_count = 1; return v; } }
    return EXEC(n->a[k], fp);
}

/* let: a[0] body, then triples (init, slot-or-symbol, mode); mode 0 plain, 1 boxed, 2 special */
static V x_let(Node *n, V *fp)
{
    int nb = (int)((n->h.aux - 1) / 3);
    size_t depth = special_top;
    if (n->h.flags & 2) {
        /* a special among the bindings: all inits are evaluated before any binding */
        V *tmp = vs_sp;
        VS_NEED(nb + 1);
        for (int i = 0; i < nb; i++) { V v = EXEC(n->a[1 + 3 * i], fp); *vs_sp++ = v; }
        for (int i = 0; i < nb; i++) {
            V *b = &n->a[1 + 3 * i];
            intptr_t mode = FIXNUM_VAL(b[2]);
            if (mode == 2) special_bind(b[1], tmp[i]);
            else if (mode == 1) fp[FIXNUM_VAL(b[1])] = make_box(tmp[i]);
            else fp[FIXNUM_VAL(b[1])] = tmp[i];
        }
        vs_sp = tmp;
    } else {
        for (int i = 0; i < nb; i++) {
            V *b = &n->a[1 + 3 * i];
            V v = EXEC(b[0], fp);
            if (b[2] == MAKE_FIXNUM(1)) v = make_box(v);
            fp[FIXNUM_VAL(b[1])] = v;
        }
    }
    V r = EXEC(n->a[0], fp);
    if (special_top != depth) special_unbind_to(depth);
    return r;
}
/* let*: the same triples, bound one after the other */
static V x_letstar(Node *n, V *fp)
{
    int nb = (int)((n->h.aux - 1) / 3);
    size_t depth = special_top;
    for (int i = 0; i < nb; i++) {
        V *b = &n->a[1 + 3 * i];
        V v = EXEC(b[0], fp);
        intptr_t mode = FIXNUM_VAL(b[2]);
        if (mode == 2) special_bind(b[1], v);
        else fp[FIXNUM_VAL(b[1])] = mode == 1 ? make_box(v) : v;
    }
    V r = EXEC(n->a[0], fp);
    if (special_top != depth) special_unbind_to(depth);
    return r;
}

static V x_closure(Node *n, V *fp)
{
    LambdaNode *L = LN(n->a[0]);
    V env = NIL, clo;
    if (!NILP(L->freesrc)) {
        Vector *src = VEC(L->freesrc);
        env = lisp_make_vector(src->len, NIL);
        for (size_t i = 0; i < src->len; i++) {
            intptr_t d = FIXNUM_VAL(src->items[i]);
            VEC(env)->items[i] = (d & 1) ? VEC(CLO(fp[-1])->env)->items[d >> 1] : fp[d >> 1];
        }
    }
    GC_PROTECT(env);
    clo = (V)lisp_alloc_object(OT_CLOSURE, sizeof(Closure));
    CLO(clo)->lambda = n->a[0];
    CLO(clo)->env = env;
    CLO(clo)->name = L->name;
    GC_UNPROTECT(1);
    return clo;
}

/* calls: a[0] function symbol (global) or function node (computed), a[1..] arguments */
static V x_callg(Node *n, V *fp)
{
    int argc = (int)n->h.aux - 1;
    V *base = vs_sp;
    VS_NEED(argc + 2);
    *vs_sp++ = NIL;
    V *args = vs_sp;
    for (int i = 0; i < argc; i++) { V v = EVAL(n->a[1 + i], fp); *vs_sp++ = v; }
    V fn = SYM(n->a[0])->function;
    Node *saved = cur_call;
    cur_call = n;
    if (fn == UNBOUND || (SYM(n->a[0])->h.flags & SYM_MACRO)) undefined_function(n->a[0]);
    V r = call_on_stack(fn, argc, args);
    cur_call = saved;
    vs_sp = base;
    return r;
}
static V x_callf(Node *n, V *fp)
{
    int argc = (int)n->h.aux - 1;
    V *base = vs_sp;
    VS_NEED(argc + 2);
    V fn = EXEC(n->a[0], fp);
    *vs_sp++ = fn;
    V *args = vs_sp;
    for (int i = 0; i < argc; i++) { V v = EVAL(n->a[1 + i], fp); *vs_sp++ = v; }
    Node *saved = cur_call;
    cur_call = n;
    V r = call_on_stack(*base, argc, args);
    cur_call = saved;
    vs_sp = base;
    return r;
}

/* ---- open-coded calls of a few primitives: a[0] symbol, a[1..] arguments, a[last] the
 * builtin the symbol named at compile time; a redefinition falls back to a real call ---- */
static V fallback_call(Node *n, int argc, V *vals)
{
    V *base = vs_sp;
    VS_NEED(argc + 2);
    *vs_sp++ = NIL;
    V *args = vs_sp;
    for (int i = 0; i < argc; i++) *vs_sp++ = vals[i];
    V fn = SYM(n->a[0])->function;
    if (fn == UNBOUND || (SYM(n->a[0])->h.flags & SYM_MACRO)) undefined_function(n->a[0]);
    V r = call_on_stack(fn, argc, args);
    vs_sp = base;
    return r;
}

#define OPEN2(cname, expr) \
    static V cname(Node *n, V *fp) \
    { \
        V a = EVAL(n->a[1], fp); \
        *vs_sp++ = a; \
        V b = EVAL(n->a[2], fp); \
        vs_sp--; \
        mv_count = 1; \
        cur_call = n; \
        if (SYM(n->a[0])->function != n->a[3]) { V v[2] = { a, b }; return fallback_call(n, 2, v); } \
        return (expr); \
    }
#define OPEN1(cname, expr) \
    static V cname(Node *n, V *fp) \
    { \
        V a = EVAL(n->a[1], fp); \
        mv_count = 1; \
        cur_call = n; \
        if (SYM(n->a[0])->function != n->a[2]) return fallback_call(n, 1, &a); \
        return (expr); \
    }
static inline V car_checked(V a)
{
    if (IS_CONS(a)) return CAR(a);
    if (NILP(a)) return NIL;
    lisp_type_error("CAR", "LIST", a, "LIST");
}
static inline V cdr_checked(V a)
{
    if (IS_CONS(a)) return CDR(a);
    if (NILP(a)) return NIL;
    lisp_type_error("CDR", "LIST", a, "LIST");
}
static inline V endp_checked(V a)
{
    if (IS_CONS(a)) return NIL;
    if (NILP(a)) return T;
    lisp_type_error("ENDP", "LIST", a, "LIST");
}
OPEN2(x_add2, num_add_fast(a, b))
OPEN2(x_sub2, num_sub_fast(a, b))
OPEN2(x_mul2, num_mul_fast(a, b))
OPEN2(x_lt2, BOOL(num_lt_fast(a, b)))
OPEN2(x_gt2, BOOL(num_lt_fast(b, a)))
OPEN2(x_le2, BOOL(!num_lt_fast(b, a)))
OPEN2(x_ge2, BOOL(!num_lt_fast(a, b)))
OPEN2(x_numeq2, BOOL(num_eq_fast(a, b)))
OPEN2(x_eq2, BOOL(a == b))
OPEN2(x_eql2, BOOL(lisp_eql(a, b)))
OPEN2(x_cons2, lisp_cons(a, b))
OPEN1(x_add1, num_inc_fast(a))
OPEN1(x_sub1, num_dec_fast(a))
OPEN1(x_car, car_checked(a))
OPEN1(x_cdr, cdr_checked(a))
OPEN1(x_null, BOOL(NILP(a)))
OPEN1(x_endp, endp_checked(a))
OPEN1(x_zerop, IS_FIXNUM(a) ? BOOL(a == MAKE_FIXNUM(0)) : fallback_call(n, 1, &a))

typedef struct { const char *name; int argc; ExecFn fn; } OpenCoded;
static const OpenCoded open_coded[] = {
    { "+", 2, x_add2 }, { "-", 2, x_sub2 }, { "*", 2, x_mul2 }, { "<", 2, x_lt2 },
    { ">", 2, x_gt2 }, { "<=", 2, x_le2 }, { ">=", 2, x_ge2 }, { "=", 2, x_numeq2 },
    { "EQ", 2, x_eq2 }, { "EQL", 2, x_eql2 }, { "CONS", 2, x_cons2 },
    { "1+", 1, x_add1 }, { "1-", 1, x_sub1 }, { "CAR", 1, x_car }, { "CDR", 1, x_cdr },
    { "FIRST", 1, x_car }, { "REST", 1, x_cdr }, { "NULL", 1, x_null }, { "NOT", 1, x_null },
    { "ENDP", 1, x_endp }, { "ZEROP", 1, x_zerop },
};

/* the open-coded node for (op args...), or 0 */
static V open_code(V op, int argc)
{
    V fn = SYM(op)->function;
    if (!IS_PTR(fn) || OBJ(fn)->type != OT_BUILTIN) return 0;
    const char *nm = STR(SYM(op)->name)->data;
    for (size_t i = 0; i < sizeof open_coded / sizeof open_coded[0]; i++) {
        if (open_coded[i].argc != argc || strcmp(open_coded[i].name, nm)) continue;
        /* only while the symbol still names the builtin of that name */
        if (strcmp(((Builtin *)fn)->name, nm)) return 0;
        Node *n = new_node(open_coded[i].fn, 2 + argc);
        n->a[0] = op;
        n->a[1 + argc] = fn;
        return (V)n;
    }
    return 0;
}

/* (function name) for a global function */
static V x_gfunction(Node *n, V *fp)
{
    (void)fp;
    V f = SYM(n->a[0])->function;
    if (f == UNBOUND || (SYM(n->a[0])->h.flags & SYM_MACRO)) undefined_function(n->a[0]);
    return f;
}

static V new_unique(void) { return MAKE_FIXNUM(++unique_counter); }

/* block: a[0] body; flags>>1 slot of the identity; flags&1 boxed */
static V x_block(Node *n, V *fp)
{
    V id = new_unique();
    int slot = n->h.flags >> 1;
    fp[slot] = (n->h.flags & 1) ? make_box(id) : id;
    ExitFrame f;
    frame_push(&f, FR_BLOCK, id);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        return f.result;
    }
    V r = EXEC(n->a[0], fp);
    frame_pop(&f);
    return r;
}
/* return-from: a[0] node giving the identity, a[1] value, a[2] block name */
static V x_return_from(Node *n, V *fp)
{
    V id = EXEC(n->a[0], fp);
    V v = EXEC(n->a[1], fp);
    for (ExitFrame *f = exit_top; f; f = f->prev)
        if (f->kind == FR_BLOCK && f->tag == id) unwind_to(f, v);
    lisp_error("CONTROL-ERROR", "RETURN-FROM: the block %s has already been exited",
               STR(SYM(n->a[2])->name)->data);
}

/* tagbody: a[0] vector of statement nodes; flags as for block */
static V x_tagbody(Node *n, V *fp)
{
    V id = new_unique();
    int slot = n->h.flags >> 1;
    fp[slot] = (n->h.flags & 1) ? make_box(id) : id;
    Vector *stmts = VEC(n->a[0]);
    ExitFrame f;
    volatile size_t i = 0;
    frame_push(&f, FR_TAGBODY, id);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        i = (size_t)f.index;
        frame_push(&f, FR_TAGBODY, id);
    }
    for (; i < stmts->len; i++) {
        if (lisp_interrupted) lisp_check_interrupt();
        EXEC(stmts->items[i], fp);
    }
    frame_pop(&f);
    mv_count = 1;
    return NIL;
}
/* go: a[0] identity node, a[1] statement index, a[2] tag */
static V x_go(Node *n, V *fp)
{
    V id = EXEC(n->a[0], fp);
    for (ExitFrame *f = exit_top; f; f = f->prev)
        if (f->kind == FR_TAGBODY && f->tag == id) {
            f->index = (int)NI(n, 1);
            unwind_to(f, NIL);
        }
    V s = lisp_print_to_string(n->a[2], 1);
    lisp_error("CONTROL-ERROR", "GO: the tagbody of tag %s has already been exited", STR(s)->data);
}

static V x_catch(Node *n, V *fp)
{
    V tag = EXEC(n->a[0], fp);
    ExitFrame f;
    frame_push(&f, FR_CATCH, tag);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        return f.result;
    }
    V r = EXEC(n->a[1], fp);
    frame_pop(&f);
    return r;
}
static V x_throw(Node *n, V *fp)
{
    V tag = EXEC(n->a[0], fp);
    V *base = vs_sp;
    *vs_sp++ = tag;
    V v = EXEC(n->a[1], fp);
    vs_sp = base;
    for (ExitFrame *f = exit_top; f; f = f->prev)
        if (f->kind == FR_CATCH && f->tag == tag) unwind_to(f, v);
    V s = lisp_print_to_string(tag, 1);
    lisp_error("CONTROL-ERROR", "THROW: there is no catch for tag %s", STR(s)->data);
}

/* the values of the last evaluation, kept on the value stack while cleanup forms run */
static int save_values(V primary)
{
    int n = mv_count;
    VS_NEED(n + 2);
    *vs_sp++ = primary;
    for (int i = 1; i < n; i++) *vs_sp++ = mv_values[i];
    return n;
}
static V restore_values(V *base, int n)
{
    for (int i = 1; i < n; i++) mv_values[i] = base[i];
    mv_count = n;
    V r = base[0];
    vs_sp = base;
    return r;
}

static V x_unwind_protect(Node *n, V *fp)
{
    ExitFrame f;
    frame_push(&f, FR_UNWIND, NIL);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        ExitFrame *target = f.target;
        V *base = vs_sp;
        int nv = save_values(f.result);
        EXEC(n->a[1], fp);
        V r = restore_values(base, nv);
        unwind_to(target, r);
    }
    V r = EXEC(n->a[0], fp);
    frame_pop(&f);
    V *base = vs_sp;
    int nv = save_values(r);
    EXEC(n->a[1], fp);
    return restore_values(base, nv);
}

/* handler-case: a[0] body, a[1] list of type specs, a[2..] clause nodes */
static V x_handler_case(Node *n, V *fp)
{
    ExitFrame f;
    frame_push(&f, FR_HANDLER, n->a[1]);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        handler_condition = f.result;
        V r = EXEC(n->a[2 + f.index], fp);
        return r;
    }
    V r = EXEC(n->a[0], fp);
    frame_pop(&f);
    return r;
}

DEFUN("%HANDLER-CONDITION", handler_cond, 0, 0, "()", "The condition being handled.")
{
    (void)argc; (void)argv;
    return handler_condition;
}

/* multiple values */
static V x_mvlist(Node *n, V *fp)
{
    V v = EXEC(n->a[0], fp);
    int c = mv_count;
    V r = NIL;
    GC_PROTECT2(v, r);
    for (int i = c; i-- > 1;) r = lisp_cons(mv_values[i], r);
    if (c >= 1) r = lisp_cons(v, r);
    GC_UNPROTECT(2);
    mv_count = 1;
    return r;
}
/* multiple-value-call: a[0] function node, a[1..] forms */
static V x_mvcall(Node *n, V *fp)
{
    V *base = vs_sp;
    VS_NEED(2);
    V fn = EXEC(n->a[0], fp);
    *vs_sp++ = fn;
    V *args = vs_sp;
    for (uint32_t k = 1; k < n->h.aux; k++) {
        V v = EXEC(n->a[k], fp);
        int c = mv_count;
        VS_NEED(c + 1);
        if (c >= 1) *vs_sp++ = v;
        for (int i = 1; i < c; i++) *vs_sp++ = mv_values[i];
    }
    V r = call_on_stack(*base, (int)(vs_sp - args), args);
    vs_sp = base;
    return r;
}
static V x_mvprog1(Node *n, V *fp)
{
    V v = EXEC(n->a[0], fp);
    V *base = vs_sp;
    int nv = save_values(v);
    EXEC(n->a[1], fp);
    return restore_values(base, nv);
}
/* multiple-value-bind: a[0] form, a[1] body, then pairs (slot-or-symbol, mode) */
static V x_mvbind(Node *n, V *fp)
{
    V v = EXEC(n->a[0], fp);
    int c = mv_count;
    int nb = (int)(n->h.aux - 2) / 2;
    size_t depth = special_top;
    V *base = vs_sp;
    VS_NEED(nb + 1);
    for (int i = 0; i < nb; i++) *vs_sp++ = i == 0 ? (c >= 1 ? v : NIL) : (i < c ? mv_values[i] : NIL);
    for (int i = 0; i < nb; i++) {
        V *b = &n->a[2 + 2 * i];
        intptr_t mode = FIXNUM_VAL(b[1]);
        if (mode == 2) special_bind(b[0], base[i]);
        else fp[FIXNUM_VAL(b[0])] = mode == 1 ? make_box(base[i]) : base[i];
    }
    vs_sp = base;
    V r = EXEC(n->a[1], fp);
    if (special_top != depth) special_unbind_to(depth);
    return r;
}

/* (%loop test step body): while test is false, run body then step */
static V x_loop(Node *n, V *fp)
{
    for (;;) {
        if (!NILP(EXEC(n->a[0], fp))) break;
        EXEC(n->a[2], fp);
        if (lisp_interrupted) lisp_check_interrupt();
        EXEC(n->a[1], fp);
    }
    mv_count = 1;
    return NIL;
}

/* defun: a[0] name, a[1] closure-making node */
static V x_defun(Node *n, V *fp)
{
    V clo = EXEC(n->a[1], fp);
    V sym = n->a[0];
    SYM(sym)->function = clo;
    SYM(sym)->h.flags &= (uint16_t)~SYM_MACRO;
    mv_count = 1;
    return sym;
}
static V x_defmacro(Node *n, V *fp)
{
    V clo = EXEC(n->a[1], fp);
    OBJ(clo)->flags |= CLO_MACRO;
    V sym = n->a[0];
    SYM(sym)->function = clo;
    SYM(sym)->h.flags |= SYM_MACRO;
    mv_count = 1;
    return sym;
}
/* defvar/defparameter/defconstant: a[0] sym, a[1] init node or NIL, a[2] doc, flags kind */
static V x_defvar(Node *n, V *fp)
{
    V sym = n->a[0];
    int kind = n->h.flags;   /* 0 defvar, 1 defparameter, 2 defconstant */
    SYM(sym)->h.flags |= SYM_SPECIAL;
    if (!NILP(n->a[1]) && (kind != 0 || SYM(sym)->value == UNBOUND)) {
        V v = EXEC(n->a[1], fp);
        if (kind == 2 && SYM(sym)->value != UNBOUND && (SYM(sym)->h.flags & SYM_CONSTANT)
            && !lisp_equal(v, SYM(sym)->value))
            lisp_error("ERROR", "DEFCONSTANT: %s is already a constant with another value",
                       STR(SYM(sym)->name)->data);
        SYM(sym)->value = v;
    }
    if (kind == 2) SYM(sym)->h.flags |= SYM_CONSTANT;
    if (!NILP(n->a[2])) SYM(sym)->doc_var = n->a[2];
    mv_count = 1;
    return sym;
}

/* ======================================================================================
 * The pre-pass
 * ==================================================================================== */
/* ---- what the compiler holds while it runs ----
 * Memory: the pre-pass's own blocks (variables, reference lists, ...) are tracked by the
 * nesting level of the compile that made them, so that an error thrown out of a compile
 * frees them (eval_compile_unwind, called as an exit frame is restored).
 * Values: everything allocated while the compiler itself runs (nodes, lists, macro
 * expansions) is recorded in compile_roots and so survives a collection; a macro's
 * expander runs unrecorded, so the garbage it makes is collected as the garbage of any
 * function is. */
typedef struct CBlock { struct CBlock *prev, *next; long level, pad; } CBlock;
static CBlock *cblocks;
static int compile_level;
static size_t compile_caproots;

static void cb_link(CBlock *b)
{
    b->prev = NULL;
    b->next = cblocks;
    if (cblocks) cblocks->prev = b;
    cblocks = b;
}
static void cb_unlink(CBlock *b)
{
    if (b->prev) b->prev->next = b->next; else cblocks = b->next;
    if (b->next) b->next->prev = b->prev;
}
static void *cm_realloc(void *p, size_t n)
{
    CBlock *b = p ? (CBlock *)p - 1 : NULL;
    if (b) cb_unlink(b);
    CBlock *nb = realloc(b, sizeof *nb + n);
    if (!nb) {
        if (b) cb_link(b);
        lisp_error("STORAGE-CONDITION", "out of memory");
    }
    if (!b) nb->level = compile_level;
    cb_link(nb);
    return nb + 1;
}
static void *cm_calloc(size_t count, size_t size)
{
    void *p = cm_realloc(NULL, count * size);
    memset(p, 0, count * size);
    return p;
}
static void cm_free(void *p)
{
    if (!p) return;
    CBlock *b = (CBlock *)p - 1;
    cb_unlink(b);
    free(b);
}

void eval_record_alloc(V obj)
{
    if (compile_nroots == compile_caproots) {
        size_t cap = compile_caproots ? compile_caproots * 2 : 4096;
        V *nr = realloc(compile_roots, cap * sizeof *nr);
        if (!nr) { fputs("dessin: out of memory\n", stderr); exit(70); }
        compile_roots = nr;
        compile_caproots = cap;
    }
    compile_roots[compile_nroots++] = obj;
}

void eval_compile_state(int *level, size_t *nroots, int *record)
{
    *level = compile_level;
    *nroots = compile_nroots;
    *record = gc_record;
}

/* an exit frame is restored: the compiles begun since it was pushed were abandoned */
void eval_compile_unwind(int level, size_t nroots, int record)
{
    if (compile_level > level) {
        for (CBlock *b = cblocks, *next; b; b = next) {
            next = b->next;
            if (b->level > level) { cb_unlink(b); free(b); }
        }
        compile_level = level;
    }
    if (compile_nroots > nroots) compile_nroots = nroots;
    gc_record = record;
}

enum { VK_VAR, VK_FUNC, VK_BLOCK, VK_TAG };
typedef struct FnScope FnScope;
typedef struct VarInfo {
    struct VarInfo *next;
    V sym;
    int kind;
    FnScope *fn;
    int slot;           /* VK_TAG: statement index */
    int captured, used;
    struct VarInfo *tagbody;   /* VK_TAG: the identity variable of its tagbody */
    Node **refs;
    int nrefs, caprefs;
} VarInfo;
struct FnScope {
    FnScope *parent;
    int nslots, maxslots;
    VarInfo **free;
    intptr_t *freesrc;
    int nfree, capfree;
};
typedef struct { FnScope *fn; VarInfo *chain; } Env;

static V compile(V form, Env *env, int mv);
static V compile_body(V body, Env *env, int mv);
static V compile_lambda(V name, V lambda_list, V body, Env *env, V block_name, int is_macro);

static int alloc_slot(FnScope *fn)
{
    int s = fn->nslots++;
    if (fn->nslots > fn->maxslots) fn->maxslots = fn->nslots;
    if (s > 30000) lisp_error("PROGRAM-ERROR", "too many local variables in one function");
    return s;
}

static VarInfo *new_var(Env *env, V sym, int kind)
{
    VarInfo *v = cm_calloc(1, sizeof *v);
    if (!v) lisp_error("STORAGE-CONDITION", "out of memory");
    v->sym = sym;
    v->kind = kind;
    v->fn = env->fn;
    v->slot = kind == VK_TAG ? 0 : alloc_slot(env->fn);
    v->next = env->chain;
    env->chain = v;
    return v;
}

static void add_ref(VarInfo *v, Node *n)
{
    if (v->nrefs == v->caprefs) {
        v->caprefs = v->caprefs ? v->caprefs * 2 : 4;
        v->refs = cm_realloc(v->refs, (size_t)v->caprefs * sizeof *v->refs);
        if (!v->refs) lisp_error("STORAGE-CONDITION", "out of memory");
    }
    v->refs[v->nrefs++] = n;
}

/* scope end: turn the references of captured variables into box accesses */
static void close_vars(VarInfo *from, VarInfo *to)
{
    while (from != to) {
        VarInfo *next = from->next;
        if (from->captured)
            for (int i = 0; i < from->nrefs; i++) {
                Node *r = from->refs[i];
                if (r->exec == x_lref) r->exec = x_bref;
                else if (r->exec == x_lset) r->exec = x_bset;
            }
        cm_free(from->refs);
        cm_free(from);
        from = next;
    }
}

static VarInfo *lookup(Env *env, V sym, int kind)
{
    for (VarInfo *v = env->chain; v; v = v->next)
        if (v->sym == sym && v->kind == kind) return v;
    return NULL;
}

static int free_index(FnScope *f, VarInfo *v)
{
    for (int i = 0; i < f->nfree; i++) if (f->free[i] == v) return i;
    intptr_t src;
    if (v->fn == f->parent) src = (intptr_t)v->slot << 1;
    else src = ((intptr_t)free_index(f->parent, v) << 1) | 1;
    if (f->nfree == f->capfree) {
        f->capfree = f->capfree ? f->capfree * 2 : 8;
        f->free = cm_realloc(f->free, (size_t)f->capfree * sizeof *f->free);
        f->freesrc = cm_realloc(f->freesrc, (size_t)f->capfree * sizeof *f->freesrc);
        if (!f->free || !f->freesrc) lisp_error("STORAGE-CONDITION", "out of memory");
    }
    f->free[f->nfree] = v;
    f->freesrc[f->nfree] = src;
    return f->nfree++;
}

/* a reading (or with value, a writing) node for a lexical variable */
static V var_access(Env *env, VarInfo *v, V value_node)
{
    Node *n;
    v->used = 1;
    if (v->fn == env->fn) {
        if (value_node) { n = new_node(x_lset, 1); n->a[0] = value_node; }
        else n = new_node(x_lref, 0);
        n->h.flags = (uint16_t)(v->slot << 1);
        add_ref(v, n);
    } else {
        v->captured = 1;
        int idx = free_index(env->fn, v);
        if (value_node) { n = new_node(x_fset, 1); n->a[0] = value_node; }
        else n = new_node(x_fref, 0);
        n->h.flags = (uint16_t)(idx << 1);
    }
    return (V)n;
}

static V const_node(V v)
{
    Node *n = new_node(x_const, 1);
    n->a[0] = v;
    return (V)n;
}

static V wrap_sv(V node, int mv)
{
    if (!mv) return node;
    Node *n = new_node(x_sv, 1);
    n->a[0] = node;
    return (V)n;
}

static const char *sym_name(V s) { return STR(SYM(s)->name)->data; }

_Noreturn static void syntax_error(const char *op, const char *why, V form)
{
    V s = lisp_print_to_string(form, 1);
    lisp_error("PROGRAM-ERROR", "%s: %s in %s", op, why, STR(s)->data);
}

static int is_self_evaluating(V form)
{
    return !IS_PTR(form) || (!IS_SYMBOL(form) && !IS_CONS(form)) || NILP(form) || form == T
           || (IS_SYMBOL(form) && (SYM(form)->h.flags & SYM_KEYWORD));
}

static V compile_symbol(V sym, Env *env, int mv)
{
    if (NILP(sym) || sym == T || (SYM(sym)->h.flags & SYM_KEYWORD)) return wrap_sv(const_node(sym), mv);
    if (!(SYM(sym)->h.flags & SYM_SPECIAL)) {
        VarInfo *v = lookup(env, sym, VK_VAR);
        if (v) return wrap_sv(var_access(env, v, 0), mv);
    }
    if ((SYM(sym)->h.flags & SYM_CONSTANT) && SYM(sym)->value != UNBOUND)
        return wrap_sv(const_node(SYM(sym)->value), mv);
    Node *n = new_node(x_gref, 1);
    n->a[0] = sym;
    return wrap_sv((V)n, mv);
}

static V compile_setq_pair(V sym, V valform, Env *env)
{
    if (!IS_SYMBOL(sym) || NILP(sym) || sym == T)
        syntax_error("SETQ", "not a variable name", sym);
    V val = compile(valform, env, 0);
    if (!(SYM(sym)->h.flags & SYM_SPECIAL)) {
        VarInfo *v = lookup(env, sym, VK_VAR);
        if (v) return var_access(env, v, val);
    }
    Node *n = new_node(x_gset, 2);
    n->a[0] = sym;
    n->a[1] = val;
    return (V)n;
}

static V make_seq(V nodes_rev, int count, ExecFn fn)
{
    Node *n = new_node(fn, count);
    for (int i = count; i-- > 0; nodes_rev = CDR(nodes_rev)) n->a[i] = CAR(nodes_rev);
    return (V)n;
}

/* skip declarations (and, when doc is non-NULL, a leading docstring) at the start of a body */
static V skip_decls(V body, V *doc)
{
    for (;;) {
        if (!IS_CONS(body)) return body;
        V f = CAR(body);
        if (IS_CONS(f) && CAR(f) == S_DECLARE) { body = CDR(body); continue; }
        if (doc && IS_STRING(f) && IS_CONS(CDR(body)) && NILP(*doc)) { *doc = f; body = CDR(body); continue; }
        return body;
    }
}

static V compile_body(V body, Env *env, int mv)
{
    body = skip_decls(body, NULL);
    if (NILP(body)) return wrap_sv(const_node(NIL), mv);
    if (!IS_CONS(CDR(body))) return compile(CAR(body), env, mv);
    V nodes = NIL;
    int count = 0;
    for (V l = body; IS_CONS(l); l = CDR(l), count++) {
        int last = !IS_CONS(CDR(l));
        nodes = lisp_cons(compile(CAR(l), env, last ? mv : 0), nodes);
    }
    return make_seq(nodes, count, x_progn);
}

static V compile_let(V form, Env *env, int mv, int star)
{
    if (!IS_CONS(CDR(form))) syntax_error(star ? "LET*" : "LET", "missing bindings", form);
    V bindings = CAR(CDR(form));
    intptr_t nb = lisp_list_length(bindings);
    if (nb < 0) syntax_error(star ? "LET*" : "LET", "malformed bindings", form);
    int save_slots = env->fn->nslots;
    Node *n = new_node(star ? x_letstar : x_let, (int)(1 + 3 * nb));
    Env inner = *env;
    VarInfo **vars = cm_calloc((size_t)nb + 1, sizeof *vars);
    int has_special = 0;
    int i = 0;
    for (V l = bindings; IS_CONS(l); l = CDR(l), i++) {
        V b = CAR(l), sym, init = NIL;
        if (IS_SYMBOL(b)) sym = b;
        else if (IS_CONS(b) && IS_SYMBOL(CAR(b))) {
            sym = CAR(b);
            if (IS_CONS(CDR(b))) init = CAR(CDR(b));
        } else { cm_free(vars); syntax_error(star ? "LET*" : "LET", "malformed binding", b); }
        if (NILP(sym) || sym == T || (SYM(sym)->h.flags & SYM_CONSTANT)) {
            cm_free(vars);
            syntax_error(star ? "LET*" : "LET", "cannot bind a constant", sym);
        }
        n->a[1 + 3 * i] = compile(init, star ? &inner : env, 0);
        if (SYM(sym)->h.flags & SYM_SPECIAL) {
            n->a[2 + 3 * i] = sym;
            n->a[3 + 3 * i] = MAKE_FIXNUM(2);
            has_special = 1;
            vars[i] = NULL;
        } else {
            VarInfo *v = new_var(&inner, sym, VK_VAR);
            vars[i] = v;
            n->a[2 + 3 * i] = MAKE_FIXNUM(v->slot);
            n->a[3 + 3 * i] = MAKE_FIXNUM(0);
        }
    }
    n->a[0] = compile_body(CDR(CDR(form)), &inner, mv);
    for (i = 0; i < nb; i++)
        if (vars[i] && vars[i]->captured) n->a[3 + 3 * i] = MAKE_FIXNUM(1);
    cm_free(vars);
    if (has_special) n->h.flags |= 2;
    close_vars(inner.chain, env->chain);
    env->fn->nslots = save_slots;
    return (V)n;
}

/* ---- lambda lists ---- */

typedef struct { Node *rec; VarInfo *var, *svar; } PendingRec;
typedef struct { PendingRec *items; int n, cap; } PendingList;

static void pending_add(PendingList *p, Node *rec, VarInfo *var, VarInfo *svar)
{
    if (p->n == p->cap) {
        p->cap = p->cap ? p->cap * 2 : 8;
        p->items = cm_realloc(p->items, (size_t)p->cap * sizeof *p->items);
        if (!p->items) lisp_error("STORAGE-CONDITION", "out of memory");
    }
    p->items[p->n++] = (PendingRec){ rec, var, svar };
}

static Node *new_rec(int kind)
{
    Node *r = new_node(x_const, PR_N);
    r->a[PR_KIND] = MAKE_FIXNUM(kind);
    r->a[PR_SLOT] = MAKE_FIXNUM(0);
    r->a[PR_SVAR] = MAKE_FIXNUM(-1);
    r->a[PR_LFLAGS] = MAKE_FIXNUM(0);
    return r;
}

static void bind_var_rec(Node *r, V sym, Env *env, PendingList *p, VarInfo **out)
{
    if (!IS_SYMBOL(sym) || NILP(sym) || sym == T || (SYM(sym)->h.flags & SYM_CONSTANT))
        syntax_error("LAMBDA", "bad parameter name", sym);
    VarInfo *v = new_var(env, sym, VK_VAR);
    r->a[PR_SLOT] = MAKE_FIXNUM(v->slot);
    if (SYM(sym)->h.flags & SYM_SPECIAL) r->a[PR_SPECIAL] = sym;
    *out = v;
    (void)p;
}

static V parse_lambda_list(V ll, Env *env, PendingList *p, int *lflags, int *nreq, int destructuring);

/* a pattern position: a symbol, or with destructuring a nested lambda list */
static void param_target(Node *r, V pat, Env *env, PendingList *p, VarInfo **out, int destructuring)
{
    if (IS_CONS(pat) && destructuring) {
        int fl = 0, nr = 0;
        r->a[PR_SLOT] = MAKE_FIXNUM(alloc_slot(env->fn));
        r->a[PR_SUB] = parse_lambda_list(pat, env, p, &fl, &nr, 1);
        r->a[PR_LFLAGS] = MAKE_FIXNUM(fl);
        *out = NULL;
        return;
    }
    bind_var_rec(r, pat, env, p, out);
}

static V parse_lambda_list(V ll, Env *env, PendingList *p, int *lflags, int *nreq, int destructuring)
{
    enum { S_REQ, S_OPT, S_REST, S_KEY, S_AUX, S_DONE } state = S_REQ;
    V recs = NIL;
    int simple = 1;
    *nreq = 0;
    V l = ll;
    for (; IS_CONS(l); l = CDR(l)) {
        V x = CAR(l);
        if (x == S_AND_OPTIONAL) { state = S_OPT; simple = 0; continue; }
        if (x == S_AND_REST || x == S_AND_BODY) { state = S_REST; simple = 0; continue; }
        if (x == S_AND_KEY) { state = S_KEY; simple = 0; *lflags |= LF_HAS_KEYS; continue; }
        if (x == S_AND_AUX) { state = S_AUX; simple = 0; continue; }
        if (x == S_AND_ALLOW) { *lflags |= LF_ALLOW_OTHER; continue; }
        if (x == S_AND_WHOLE && destructuring && l == ll && IS_CONS(CDR(l))) {
            /* a destructuring pattern's &whole: the whole list it matches */
            l = CDR(l);
            Node *r = new_rec(P_WHOLE);
            VarInfo *v = NULL;
            param_target(r, CAR(l), env, p, &v, destructuring);
            simple = 0;
            pending_add(p, r, v, NULL);
            recs = lisp_cons((V)r, recs);
            continue;
        }
        if (x == S_AND_WHOLE || x == S_AND_ENVIRONMENT) { l = CDR(l); continue; }
        Node *r;
        VarInfo *v = NULL, *sv = NULL;
        switch (state) {
        case S_REQ:
            r = new_rec(P_REQ);
            if (IS_CONS(x)) simple = 0;
            param_target(r, x, env, p, &v, destructuring);
            (*nreq)++;
            break;
        case S_OPT: case S_KEY: {
            r = new_rec(state == S_OPT ? P_OPT : P_KEY);
            V var = x, init = NIL, svar = NIL, key = NIL;
            if (IS_CONS(x)) {
                var = CAR(x);
                if (IS_CONS(CDR(x))) {
                    init = CAR(CDR(x));
                    if (IS_CONS(CDR(CDR(x)))) svar = CAR(CDR(CDR(x)));
                }
            }
            if (state == S_KEY) {
                if (IS_CONS(var)) { key = CAR(var); var = IS_CONS(CDR(var)) ? CAR(CDR(var)) : NIL; }
                else if (IS_SYMBOL(var)) key = lisp_keyword(sym_name(var));
                r->a[PR_KEYSYM] = key;
            }
            if (!NILP(init)) r->a[PR_INIT] = compile(init, env, 0);
            param_target(r, var, env, p, &v, destructuring);
            if (!NILP(svar)) {
                bind_var_rec(r, svar, env, p, &sv);
                r->a[PR_SVAR] = MAKE_FIXNUM(sv->slot);
                r->a[PR_SLOT] = MAKE_FIXNUM(v ? v->slot : FIXNUM_VAL(r->a[PR_SLOT]));
            }
            break;
        }
        case S_REST:
            r = new_rec(P_REST);
            param_target(r, x, env, p, &v, destructuring);
            state = S_DONE;
            break;
        case S_AUX: {
            r = new_rec(P_AUX);
            V var = IS_CONS(x) ? CAR(x) : x;
            V init = IS_CONS(x) && IS_CONS(CDR(x)) ? CAR(CDR(x)) : NIL;
            if (!NILP(init)) r->a[PR_INIT] = compile(init, env, 0);
            bind_var_rec(r, var, env, p, &v);
            break;
        }
        default:
            syntax_error("LAMBDA", "misplaced parameter after &rest", ll);
        }
        if (!NILP(r->a[PR_SPECIAL])) simple = 0;
        pending_add(p, r, v, sv);
        recs = lisp_cons((V)r, recs);
    }
    if (!NILP(l)) {
        /* dotted lambda list: (a b . rest) */
        if (!IS_SYMBOL(l)) syntax_error("LAMBDA", "malformed lambda list", ll);
        Node *r = new_rec(P_REST);
        VarInfo *v;
        bind_var_rec(r, l, env, p, &v);
        pending_add(p, r, v, NULL);
        recs = lisp_cons((V)r, recs);
        simple = 0;
    }
    if (simple) *lflags |= LF_SIMPLE;
    return list_reverse_in_place(recs);
}

static V compile_lambda(V name, V lambda_list, V body, Env *env, V block_name, int is_macro)
{
    (void)is_macro;
    FnScope fs = { .parent = env->fn };
    Env inner = { &fs, env->chain };
    PendingList p = { 0 };
    int lflags = 0, nreq = 0;
    if (lisp_list_length(lambda_list) < 0 && !IS_CONS(lambda_list) && !NILP(lambda_list) && !IS_SYMBOL(lambda_list))
        syntax_error("LAMBDA", "malformed lambda list", lambda_list);
    V recs = parse_lambda_list(lambda_list, &inner, &p, &lflags, &nreq, is_macro);
    V doc = NIL;
    V forms = skip_decls(body, &doc);
    V bodynode;
    if (!NILP(block_name)) {
        V blk = lisp_cons(lisp_intern("BLOCK"), lisp_cons(block_name, forms));
        bodynode = compile(blk, &inner, 1);
    } else bodynode = compile_body(forms, &inner, 1);

    LambdaNode *L = (LambdaNode *)new_node(x_const, LAMBDA_FIELDS);
    L->h.flags = (uint16_t)lflags;
    L->body = bodynode;
    L->name = name;
    L->doc = doc;
    L->arglist = lambda_list;
    L->params = (lflags & LF_SIMPLE) ? NIL : recs;
    L->nreq = MAKE_FIXNUM(nreq);
    L->nslots = MAKE_FIXNUM(fs.maxslots);
    L->block = block_name;
    V boxed = NIL;
    for (int i = 0; i < p.n; i++) {
        PendingRec *pr = &p.items[i];
        if (pr->var && pr->var->captured) {
            pr->rec->a[PR_BOXED] = T;
            boxed = lisp_cons(MAKE_FIXNUM(pr->var->slot), boxed);
        }
        if (pr->svar && pr->svar->captured) pr->rec->a[PR_SVBOXED] = T;
    }
    L->boxed = boxed;
    cm_free(p.items);
    if (fs.nfree) {
        V src = lisp_make_vector((size_t)fs.nfree, NIL);
        for (int i = 0; i < fs.nfree; i++) VEC(src)->items[i] = MAKE_FIXNUM(fs.freesrc[i]);
        L->freesrc = src;
    }
    close_vars(inner.chain, env->chain);
    cm_free(fs.free);
    cm_free(fs.freesrc);
    Node *n = new_node(x_closure, 1);
    n->a[0] = (V)L;
    return (V)n;
}

static V compile_function(V form, Env *env, int mv)
{
    V arg = IS_CONS(CDR(form)) ? CAR(CDR(form)) : NIL;
    if (IS_SYMBOL(arg) && !NILP(arg)) {
        VarInfo *v = lookup(env, arg, VK_FUNC);
        if (v) return wrap_sv(var_access(env, v, 0), mv);
        Node *n = new_node(x_gfunction, 1);
        n->a[0] = arg;
        return wrap_sv((V)n, mv);
    }
    if (IS_CONS(arg) && CAR(arg) == S_LAMBDA && IS_CONS(CDR(arg)))
        return wrap_sv(compile_lambda(NIL, CAR(CDR(arg)), CDR(CDR(arg)), env, NIL, 0), mv);
    syntax_error("FUNCTION", "not a function name", arg);
}

static V compile_args(Node *n, int first, V args, Env *env)
{
    int i = first;
    for (V l = args; IS_CONS(l); l = CDR(l)) n->a[i++] = compile(CAR(l), env, 0);
    return (V)n;
}

static V compile_flet(V form, Env *env, int mv, int labels)
{
    const char *op = labels ? "LABELS" : "FLET";
    if (!IS_CONS(CDR(form))) syntax_error(op, "missing definitions", form);
    V defs = CAR(CDR(form));
    intptr_t nd = lisp_list_length(defs);
    if (nd < 0) syntax_error(op, "malformed definitions", form);
    int save_slots = env->fn->nslots;
    Env inner = *env;
    VarInfo **vars = cm_calloc((size_t)nd + 1, sizeof *vars);
    Node *n = new_node(labels ? x_letstar : x_let, (int)(1 + 3 * nd));
    int i = 0;
    if (labels)
        for (V l = defs; IS_CONS(l); l = CDR(l), i++) {
            V d = CAR(l);
            if (!IS_CONS(d) || !IS_SYMBOL(CAR(d)) || !IS_CONS(CDR(d))) { cm_free(vars); syntax_error(op, "malformed definition", d); }
            vars[i] = new_var(&inner, CAR(d), VK_FUNC);
        }
    i = 0;
    for (V l = defs; IS_CONS(l); l = CDR(l), i++) {
        V d = CAR(l);
        if (!IS_CONS(d) || !IS_SYMBOL(CAR(d)) || !IS_CONS(CDR(d))) { cm_free(vars); syntax_error(op, "malformed definition", d); }
        n->a[1 + 3 * i] = compile_lambda(CAR(d), CAR(CDR(d)), CDR(CDR(d)), labels ? &inner : env, CAR(d), 0);
    }
    if (!labels) {
        i = 0;
        for (V l = defs; IS_CONS(l); l = CDR(l), i++) vars[i] = new_var(&inner, CAR(CAR(l)), VK_FUNC);
    }
    for (i = 0; i < nd; i++) { n->a[2 + 3 * i] = MAKE_FIXNUM(vars[i]->slot); n->a[3 + 3 * i] = MAKE_FIXNUM(0); }
    n->a[0] = compile_body(CDR(CDR(form)), &inner, mv);
    if (labels) {
        /* mutually recursive closures capture each other's boxes: box first, then fill */
        int anycap = 0;
        for (i = 0; i < nd; i++) if (vars[i]->captured) anycap = 1;
        if (anycap) {
            /* (let* ((f <box nil>)...) (setq f closure)...) expressed with boxes */
            for (i = 0; i < nd; i++) {
                if (!vars[i]->captured) continue;
                n->a[3 + 3 * i] = MAKE_FIXNUM(1);
            }
            /* bind all names to NIL boxes first so each closure captures a live box */
            Node *pre = new_node(x_letstar, (int)(1 + 3 * nd));
            Node *sets = new_node(x_progn, (int)nd + 1);
            for (i = 0; i < nd; i++) {
                pre->a[1 + 3 * i] = const_node(NIL);
                pre->a[2 + 3 * i] = n->a[2 + 3 * i];
                pre->a[3 + 3 * i] = n->a[3 + 3 * i];
                Node *s = new_node(vars[i]->captured ? x_bset : x_lset, 1);
                s->a[0] = n->a[1 + 3 * i];
                s->h.flags = (uint16_t)(vars[i]->slot << 1);
                sets->a[i] = (V)s;
            }
            sets->a[nd] = n->a[0];
            pre->a[0] = (V)sets;
            cm_free(vars);
            close_vars(inner.chain, env->chain);
            env->fn->nslots = save_slots;
            return (V)pre;
        }
    } else {
        for (i = 0; i < nd; i++) if (vars[i]->captured) n->a[3 + 3 * i] = MAKE_FIXNUM(1);
    }
    cm_free(vars);
    close_vars(inner.chain, env->chain);
    env->fn->nslots = save_slots;
    return (V)n;
}

static V compile_block(V form, Env *env, int mv)
{
    if (!IS_CONS(CDR(form)) || !IS_SYMBOL(CAR(CDR(form)))) syntax_error("BLOCK", "missing name", form);
    V name = CAR(CDR(form));
    int save_slots = env->fn->nslots;
    Env inner = *env;
    VarInfo *v = new_var(&inner, name, VK_BLOCK);
    V body = compile_body(CDR(CDR(form)), &inner, mv);
    V result;
    if (!v->used) result = body;
    else {
        Node *n = new_node(x_block, 1);
        n->a[0] = body;
        n->h.flags = (uint16_t)((v->slot << 1) | (v->captured ? 1 : 0));
        result = (V)n;
    }
    close_vars(inner.chain, env->chain);
    env->fn->nslots = save_slots;
    return result;
}

static V compile_return_from(V name, V valform, Env *env)
{
    VarInfo *v = lookup(env, name, VK_BLOCK);
    if (!v) {
        V s = lisp_print_to_string(name, 1);
        lisp_error("PROGRAM-ERROR", "RETURN-FROM: no block named %s is visible", STR(s)->data);
    }
    Node *n = new_node(x_return_from, 3);
    n->a[0] = var_access(env, v, 0);
    n->a[1] = compile(valform, env, 1);
    n->a[2] = name;
    return (V)n;
}

static V compile_tagbody(V form, Env *env, int mv)
{
    int save_slots = env->fn->nslots;
    Env inner = *env;
    VarInfo *id = new_var(&inner, NIL, VK_BLOCK);
    id->sym = UNBOUND;   /* never found by name */
    int nst = 0, ntags = 0;
    for (V l = CDR(form); IS_CONS(l); l = CDR(l)) {
        V x = CAR(l);
        if (IS_CONS(x)) nst++;
        else {
            VarInfo *t = new_var(&inner, x, VK_TAG);
            t->slot = nst;
            t->tagbody = id;
            ntags++;
        }
    }
    if (ntags == 0) {
        close_vars(inner.chain, env->chain);
        env->fn->nslots = save_slots;
        V nodes = NIL;
        int c = 0;
        for (V l = CDR(form); IS_CONS(l); l = CDR(l), c++) nodes = lisp_cons(compile(CAR(l), env, 0), nodes);
        nodes = lisp_cons(const_node(NIL), nodes);
        return wrap_sv(make_seq(nodes, c + 1, x_progn), mv);
    }
    V stmts = lisp_make_vector((size_t)nst, NIL);
    int i = 0;
    for (V l = CDR(form); IS_CONS(l); l = CDR(l))
        if (IS_CONS(CAR(l))) VEC(stmts)->items[i++] = compile(CAR(l), &inner, 0);
    Node *n = new_node(x_tagbody, 1);
    n->a[0] = stmts;
    n->h.flags = (uint16_t)((id->slot << 1) | (id->captured ? 1 : 0));
    close_vars(inner.chain, env->chain);
    env->fn->nslots = save_slots;
    return (V)n;
}

static V compile_go(V tag, Env *env)
{
    VarInfo *t = lookup(env, tag, VK_TAG);
    if (!t) {
        V s = lisp_print_to_string(tag, 1);
        lisp_error("PROGRAM-ERROR", "GO: no tag %s is visible", STR(s)->data);
    }
    Node *n = new_node(x_go, 3);
    n->a[0] = var_access(env, t->tagbody, 0);
    n->a[1] = MAKE_FIXNUM(t->slot);
    n->a[2] = tag;
    return (V)n;
}

static V compile_handler_case(V form, Env *env, int mv)
{
    if (!IS_CONS(CDR(form))) syntax_error("HANDLER-CASE", "missing form", form);
    V clauses = CDR(CDR(form));
    intptr_t nc = lisp_list_length(clauses);
    if (nc < 0) syntax_error("HANDLER-CASE", "malformed clauses", form);
    /* a :no-error clause receives the form's values when nothing was signalled (CLHS) */
    V noerr = NIL, others = NIL;
    for (V l = clauses; IS_CONS(l); l = CDR(l)) {
        V c = CAR(l);
        if (IS_CONS(c) && CAR(c) == lisp_keyword("NO-ERROR") && NILP(noerr)) noerr = c;
        else others = lisp_cons(c, others);
    }
    if (!NILP(noerr)) {
        if (!IS_CONS(CDR(noerr))) syntax_error("HANDLER-CASE", "malformed :no-error clause", noerr);
        V err_block = lisp_make_symbol(lisp_make_cstring("ERROR-RETURN"));
        V normal_block = lisp_make_symbol(lisp_make_cstring("NORMAL-RETURN"));
        V inner = lisp_cons(lisp_intern("HANDLER-CASE"),
                            lisp_cons(lisp_list(3, lisp_intern("RETURN-FROM"), normal_block, CAR(CDR(form))),
                                      list_reverse_in_place(others)));
        V lam = lisp_cons(S_LAMBDA, CDR(noerr));
        V expansion = lisp_list(3, lisp_intern("BLOCK"), err_block,
            lisp_list(3, lisp_intern("MULTIPLE-VALUE-CALL"), lisp_list(2, S_FUNCTION, lam),
                lisp_list(3, lisp_intern("BLOCK"), normal_block,
                    lisp_list(3, lisp_intern("RETURN-FROM"), err_block, inner))));
        return compile(expansion, env, mv);
    }
    Node *n = new_node(x_handler_case, (int)(2 + nc));
    n->a[0] = compile(CAR(CDR(form)), env, mv);
    V types = NIL;
    int i = 0;
    for (V l = clauses; IS_CONS(l); l = CDR(l), i++) {
        V c = CAR(l);
        if (!IS_CONS(c) || !IS_CONS(CDR(c)) || lisp_list_length(CAR(CDR(c))) < 0)
            syntax_error("HANDLER-CASE", "malformed clause", c);
        types = lisp_cons(CAR(c), types);
        V var = CAR(CDR(c));
        V body = CDR(CDR(c));
        V clause;
        if (IS_CONS(var)) {
            V binding = lisp_list(2, CAR(var), lisp_list(1, lisp_intern("%HANDLER-CONDITION")));
            clause = lisp_cons(lisp_intern("LET"), lisp_cons(lisp_list(1, binding), body));
        } else clause = lisp_cons(lisp_intern("PROGN"), body);
        n->a[2 + i] = compile(clause, env, mv);
    }
    n->a[1] = list_reverse_in_place(types);
    return (V)n;
}

static V compile_mvbind(V form, Env *env, int mv)
{
    if (!IS_CONS(CDR(form)) || !IS_CONS(CDR(CDR(form))))
        syntax_error("MULTIPLE-VALUE-BIND", "malformed", form);
    V vars = CAR(CDR(form));
    intptr_t nv = lisp_list_length(vars);
    if (nv < 0) syntax_error("MULTIPLE-VALUE-BIND", "malformed variables", form);
    int save_slots = env->fn->nslots;
    Node *n = new_node(x_mvbind, (int)(2 + 2 * nv));
    n->a[0] = compile(CAR(CDR(CDR(form))), env, 1);
    Env inner = *env;
    VarInfo **vi = cm_calloc((size_t)nv + 1, sizeof *vi);
    int i = 0;
    for (V l = vars; IS_CONS(l); l = CDR(l), i++) {
        V s = CAR(l);
        if (!IS_SYMBOL(s) || NILP(s)) { cm_free(vi); syntax_error("MULTIPLE-VALUE-BIND", "bad variable", s); }
        if (SYM(s)->h.flags & SYM_SPECIAL) { n->a[2 + 2 * i] = s; n->a[3 + 2 * i] = MAKE_FIXNUM(2); }
        else {
            vi[i] = new_var(&inner, s, VK_VAR);
            n->a[2 + 2 * i] = MAKE_FIXNUM(vi[i]->slot);
            n->a[3 + 2 * i] = MAKE_FIXNUM(0);
        }
    }
    n->a[1] = compile_body(CDR(CDR(CDR(form))), &inner, mv);
    for (i = 0; i < nv; i++) if (vi[i] && vi[i]->captured) n->a[3 + 2 * i] = MAKE_FIXNUM(1);
    cm_free(vi);
    close_vars(inner.chain, env->chain);
    env->fn->nslots = save_slots;
    return (V)n;
}

static V compile_defmacro(V form, Env *env)
{
    V rest = CDR(form);
    if (!IS_CONS(rest) || !IS_SYMBOL(CAR(rest)) || !IS_CONS(CDR(rest)))
        syntax_error("DEFMACRO", "malformed", form);
    V name = CAR(rest), ll = CAR(CDR(rest)), body = CDR(CDR(rest));
    /* the expander takes (form env): &whole and &environment are bound from those */
    V formv = lisp_intern("%MACRO-FORM"), envv = lisp_intern("%MACRO-ENV");
    V whole = NIL, envvar = NIL, cleaned = NIL, tail = NIL;
    V l = ll;
    for (; IS_CONS(l); l = CDR(l)) {
        if (CAR(l) == S_AND_WHOLE && IS_CONS(CDR(l))) { whole = CAR(CDR(l)); l = CDR(l); continue; }
        if (CAR(l) == S_AND_ENVIRONMENT && IS_CONS(CDR(l))) { envvar = CAR(CDR(l)); l = CDR(l); continue; }
        V cell = lisp_cons(CAR(l), NIL);
        if (NILP(cleaned)) cleaned = cell; else CDR(tail) = cell;
        tail = cell;
    }
    if (!NILP(l)) { if (NILP(cleaned)) cleaned = l; else CDR(tail) = l; }
    V doc = NIL;
    V forms = skip_decls(body, &doc);
    (void)forms;
    V inner = lisp_cons(lisp_intern("BLOCK"), lisp_cons(name, body));
    V binds = NIL;
    if (!NILP(whole)) binds = lisp_cons(lisp_list(2, whole, formv), binds);
    if (!NILP(envvar)) binds = lisp_cons(lisp_list(2, envvar, envv), binds);
    V db = lisp_list(4, lisp_intern("DESTRUCTURING-BIND"), cleaned,
                     lisp_list(2, lisp_intern("CDR"), formv), inner);
    V lbody = NILP(binds) ? db : lisp_list(3, lisp_intern("LET"), binds, db);
    V lam = compile_lambda(name, lisp_list(2, formv, envv),
                           NILP(doc) ? lisp_list(1, lbody) : lisp_list(2, doc, lbody), env, NIL, 0);
    LN(NODE(lam)->a[0])->arglist = ll;
    Node *n = new_node(x_defmacro, 2);
    n->a[0] = name;
    n->a[1] = lam;
    return (V)n;
}

static V compile_destructuring_bind(V form, Env *env, int mv)
{
    if (!IS_CONS(CDR(form)) || !IS_CONS(CDR(CDR(form))))
        syntax_error("DESTRUCTURING-BIND", "malformed", form);
    V ll = CAR(CDR(form)), expr = CAR(CDR(CDR(form))), body = CDR(CDR(CDR(form)));
    /* bound in the current frame: (%destructure value) with records parsed in place */
    int save_slots = env->fn->nslots;
    Env inner = *env;
    PendingList p = { 0 };
    int lflags = 0, nreq = 0;
    V valnode = compile(expr, env, 0);
    V recs;
    if (IS_SYMBOL(ll) && !NILP(ll)) {
        V wrapped = lisp_list(2, S_AND_REST, ll);
        recs = parse_lambda_list(wrapped, &inner, &p, &lflags, &nreq, 1);
    } else recs = parse_lambda_list(ll, &inner, &p, &lflags, &nreq, 1);
    V bodynode = compile_body(body, &inner, mv);
    for (int i = 0; i < p.n; i++) {
        PendingRec *pr = &p.items[i];
        if (pr->var && pr->var->captured) pr->rec->a[PR_BOXED] = T;
        if (pr->svar && pr->svar->captured) pr->rec->a[PR_SVBOXED] = T;
    }
    cm_free(p.items);
    close_vars(inner.chain, env->chain);
    env->fn->nslots = save_slots;
    /* one record for the whole value: a required parameter with a sub-pattern */
    Node *top = new_rec(P_REQ);
    top->a[PR_SUB] = recs;
    top->a[PR_SLOT] = MAKE_FIXNUM(0);
    Node *n = new_node(NULL, 4);
    n->a[0] = valnode;
    n->a[1] = (V)top;
    n->a[2] = bodynode;
    n->a[3] = MAKE_FIXNUM(lflags);
    return (V)n;
}

static V x_destructure(Node *n, V *fp)
{
    V v = EXEC(n->a[0], fp);
    size_t depth = special_top;
    V *base = vs_sp;
    VS_NEED(2);
    *vs_sp++ = v;
    int nargs;
    V tail = list_to_stack(v, &nargs);
    Node *top = NODE(n->a[1]);
    bind_params(NIL, top->a[PR_SUB], fp, base + 1, nargs, (int)NI(n, 3), v, tail);
    vs_sp = base;
    V r = EXEC(n->a[2], fp);
    if (special_top != depth) special_unbind_to(depth);
    return r;
}

/* ---- special form dispatch: the symbol's h.aux holds its special-form number ---- */
enum {
    SF_NONE, SF_QUOTE, SF_FUNCTION, SF_IF, SF_PROGN, SF_LET, SF_LETSTAR, SF_SETQ, SF_LAMBDA,
    SF_FLET, SF_LABELS, SF_BLOCK, SF_RETURN_FROM, SF_CATCH, SF_THROW, SF_UNWIND_PROTECT,
    SF_TAGBODY, SF_GO, SF_DEFUN, SF_DEFMACRO, SF_DEFVAR, SF_DEFPARAMETER, SF_DEFCONSTANT,
    SF_AND, SF_OR, SF_MVB, SF_MVLIST, SF_MVCALL, SF_MVPROG1, SF_THE, SF_DECLARE, SF_LOOP,
    SF_HANDLER_CASE, SF_DESTRUCTURING_BIND, SF_LOCALLY, SF_EVAL_WHEN, SF_COUNT
};
static const char *const sf_names[SF_COUNT] = {
    NULL, "QUOTE", "FUNCTION", "IF", "PROGN", "LET", "LET*", "SETQ", "LAMBDA", "FLET", "LABELS",
    "BLOCK", "RETURN-FROM", "CATCH", "THROW", "UNWIND-PROTECT", "TAGBODY", "GO", "DEFUN",
    "DEFMACRO", "DEFVAR", "DEFPARAMETER", "DEFCONSTANT", "AND", "OR", "MULTIPLE-VALUE-BIND",
    "MULTIPLE-VALUE-LIST", "MULTIPLE-VALUE-CALL", "MULTIPLE-VALUE-PROG1", "THE", "DECLARE",
    "%LOOP", "HANDLER-CASE", "DESTRUCTURING-BIND", "LOCALLY", "EVAL-WHEN",
};

int lisp_special_form_p(V sym) { return IS_SYMBOL(sym) && SYM(sym)->h.aux != 0; }

V lisp_macroexpand_1(V form, int *expanded)
{
    *expanded = 0;
    if (!IS_CONS(form) || !IS_SYMBOL(CAR(form))) return form;
    V op = CAR(form);
    if (!(SYM(op)->h.flags & SYM_MACRO)) return form;
    V fn = SYM(op)->function;
    *expanded = 1;
    if (IS_PTR(fn) && OBJ(fn)->type == OT_BUILTIN)
        return ((Builtin *)fn)->fn(1, &form);
    V *base = vs_sp;
    VS_NEED(4);
    *vs_sp++ = fn;
    V *args = vs_sp;
    *vs_sp++ = form;
    *vs_sp++ = NIL;
    /* the expander is Lisp code: its garbage is collected; only its result is recorded */
    int record = gc_record;
    gc_record = 0;
    V r = apply_closure(fn, 2, args);
    gc_record = record;
    if (record) eval_record_alloc(r);
    vs_sp = base;
    return r;
}

static int arity_at_least(V form, int n)
{
    V l = CDR(form);
    for (int i = 0; i < n; i++, l = CDR(l)) if (!IS_CONS(l)) return 0;
    return 1;
}

static V compile(V form, Env *env, int mv)
{
    CHECK_CSTACK();
    if (IS_SYMBOL(form)) return compile_symbol(form, env, mv);
    if (!IS_CONS(form)) return wrap_sv(const_node(form), mv);
    V op = CAR(form);
    if (lisp_list_length(form) < 0) syntax_error("EVAL", "not a proper list", form);
    if (IS_SYMBOL(op)) {
        int sf = (int)SYM(op)->h.aux;
        if (sf && !lookup(env, op, VK_FUNC)) {
            switch (sf) {
            case SF_QUOTE:
                if (!arity_at_least(form, 1)) syntax_error("QUOTE", "missing argument", form);
                return wrap_sv(const_node(CAR(CDR(form))), mv);
            case SF_FUNCTION: return compile_function(form, env, mv);
            case SF_IF: {
                if (!arity_at_least(form, 2)) syntax_error("IF", "too few arguments", form);
                Node *n = new_node(x_if, 3);
                n->a[0] = compile(CAR(CDR(form)), env, 0);
                n->a[1] = compile(CAR(CDR(CDR(form))), env, mv);
                V e = CDR(CDR(CDR(form)));
                n->a[2] = compile(IS_CONS(e) ? CAR(e) : NIL, env, mv);
                return (V)n;
            }
            case SF_PROGN: case SF_LOCALLY: return compile_body(CDR(form), env, mv);
            case SF_EVAL_WHEN: return compile_body(IS_CONS(CDR(form)) ? CDR(CDR(form)) : NIL, env, mv);
            case SF_LET: return compile_let(form, env, mv, 0);
            case SF_LETSTAR: return compile_let(form, env, mv, 1);
            case SF_SETQ: {
                intptr_t len = lisp_list_length(CDR(form));
                if (len % 2) syntax_error("SETQ", "odd number of arguments", form);
                if (len == 0) return wrap_sv(const_node(NIL), mv);
                V nodes = NIL;
                int c = 0;
                for (V l = CDR(form); IS_CONS(l); l = CDR(CDR(l)), c++)
                    nodes = lisp_cons(compile_setq_pair(CAR(l), CAR(CDR(l)), env), nodes);
                return wrap_sv(c == 1 ? CAR(nodes) : make_seq(nodes, c, x_progn), mv);
            }
            case SF_LAMBDA:
                if (!arity_at_least(form, 1)) syntax_error("LAMBDA", "missing lambda list", form);
                return wrap_sv(compile_lambda(NIL, CAR(CDR(form)), CDR(CDR(form)), env, NIL, 0), mv);
            case SF_FLET: return compile_flet(form, env, mv, 0);
            case SF_LABELS: return compile_flet(form, env, mv, 1);
            case SF_BLOCK: return compile_block(form, env, mv);
            case SF_RETURN_FROM:
                if (!arity_at_least(form, 1)) syntax_error("RETURN-FROM", "missing block name", form);
                return compile_return_from(CAR(CDR(form)), IS_CONS(CDR(CDR(form))) ? CAR(CDR(CDR(form))) : NIL, env);
            case SF_CATCH: {
                if (!arity_at_least(form, 1)) syntax_error("CATCH", "missing tag", form);
                Node *n = new_node(x_catch, 2);
                n->a[0] = compile(CAR(CDR(form)), env, 0);
                n->a[1] = compile_body(CDR(CDR(form)), env, 1);
                return (V)n;
            }
            case SF_THROW: {
                if (!arity_at_least(form, 2)) syntax_error("THROW", "too few arguments", form);
                Node *n = new_node(x_throw, 2);
                n->a[0] = compile(CAR(CDR(form)), env, 0);
                n->a[1] = compile(CAR(CDR(CDR(form))), env, 1);
                return (V)n;
            }
            case SF_UNWIND_PROTECT: {
                if (!arity_at_least(form, 1)) syntax_error("UNWIND-PROTECT", "missing form", form);
                Node *n = new_node(x_unwind_protect, 2);
                n->a[0] = compile(CAR(CDR(form)), env, 1);
                n->a[1] = compile_body(CDR(CDR(form)), env, 0);
                return (V)n;
            }
            case SF_TAGBODY: return compile_tagbody(form, env, mv);
            case SF_GO:
                if (!arity_at_least(form, 1)) syntax_error("GO", "missing tag", form);
                return compile_go(CAR(CDR(form)), env);
            case SF_DEFUN: {
                if (!arity_at_least(form, 2) || !IS_SYMBOL(CAR(CDR(form))))
                    syntax_error("DEFUN", "malformed definition", form);
                V name = CAR(CDR(form));
                Node *n = new_node(x_defun, 2);
                n->a[0] = name;
                n->a[1] = compile_lambda(name, CAR(CDR(CDR(form))), CDR(CDR(CDR(form))), env, name, 0);
                return wrap_sv((V)n, mv);
            }
            case SF_DEFMACRO: return wrap_sv(compile_defmacro(form, env), mv);
            case SF_DEFVAR: case SF_DEFPARAMETER: case SF_DEFCONSTANT: {
                const char *nm = sf_names[sf];
                if (!arity_at_least(form, 1) || !IS_SYMBOL(CAR(CDR(form))) || NILP(CAR(CDR(form))))
                    syntax_error(nm, "malformed definition", form);
                if (sf != SF_DEFVAR && !arity_at_least(form, 2)) syntax_error(nm, "missing value", form);
                V sym = CAR(CDR(form));
                SYM(sym)->h.flags |= SYM_SPECIAL;
                Node *n = new_node(x_defvar, 3);
                n->h.flags = (uint16_t)(sf == SF_DEFVAR ? 0 : sf == SF_DEFPARAMETER ? 1 : 2);
                n->a[0] = sym;
                V r = CDR(CDR(form));
                n->a[1] = IS_CONS(r) ? compile(CAR(r), env, 0) : NIL;
                n->a[2] = IS_CONS(r) && IS_CONS(CDR(r)) && IS_STRING(CAR(CDR(r))) ? CAR(CDR(r)) : NIL;
                return (V)n;
            }
            case SF_AND: case SF_OR: {
                V args = CDR(form);
                if (NILP(args)) return wrap_sv(const_node(sf == SF_AND ? T : NIL), mv);
                if (!IS_CONS(CDR(args))) return compile(CAR(args), env, mv);
                V nodes = NIL;
                int c = 0;
                for (V l = args; IS_CONS(l); l = CDR(l), c++)
                    nodes = lisp_cons(compile(CAR(l), env, IS_CONS(CDR(l)) ? 0 : mv), nodes);
                return make_seq(nodes, c, sf == SF_AND ? x_and : x_or);
            }
            case SF_MVB: return compile_mvbind(form, env, mv);
            case SF_MVLIST: {
                if (!arity_at_least(form, 1)) syntax_error("MULTIPLE-VALUE-LIST", "missing form", form);
                Node *n = new_node(x_mvlist, 1);
                n->a[0] = compile(CAR(CDR(form)), env, 1);
                return (V)n;
            }
            case SF_MVCALL: {
                if (!arity_at_least(form, 1)) syntax_error("MULTIPLE-VALUE-CALL", "missing function", form);
                int c = (int)lisp_list_length(CDR(CDR(form)));
                Node *n = new_node(x_mvcall, 1 + c);
                n->a[0] = compile(CAR(CDR(form)), env, 0);
                int i = 1;
                for (V l = CDR(CDR(form)); IS_CONS(l); l = CDR(l)) n->a[i++] = compile(CAR(l), env, 1);
                return (V)n;
            }
            case SF_MVPROG1: {
                if (!arity_at_least(form, 1)) syntax_error("MULTIPLE-VALUE-PROG1", "missing form", form);
                Node *n = new_node(x_mvprog1, 2);
                n->a[0] = compile(CAR(CDR(form)), env, 1);
                n->a[1] = compile_body(CDR(CDR(form)), env, 0);
                return (V)n;
            }
            case SF_THE:
                if (!arity_at_least(form, 2)) syntax_error("THE", "too few arguments", form);
                return compile(CAR(CDR(CDR(form))), env, mv);
            case SF_DECLARE: return wrap_sv(const_node(NIL), mv);
            case SF_LOOP: {
                if (!arity_at_least(form, 3)) syntax_error("%LOOP", "too few arguments", form);
                Node *n = new_node(x_loop, 3);
                n->a[0] = compile(CAR(CDR(form)), env, 0);
                n->a[1] = compile(CAR(CDR(CDR(form))), env, 0);
                n->a[2] = compile_body(CDR(CDR(CDR(form))), env, 0);
                return wrap_sv((V)n, mv);
            }
            case SF_HANDLER_CASE: return compile_handler_case(form, env, mv);
            case SF_DESTRUCTURING_BIND: {
                V n = compile_destructuring_bind(form, env, mv);
                NODE(n)->exec = x_destructure;
                return n;
            }
            }
        }
        VarInfo *lf = lookup(env, op, VK_FUNC);
        if (lf) {
            int argc = (int)lisp_list_length(CDR(form));
            Node *n = new_node(x_callf, 1 + argc);
            n->a[0] = var_access(env, lf, 0);
            note_location(n, form);
            return compile_args(n, 1, CDR(form), env);
        }
        if (SYM(op)->h.flags & SYM_MACRO) {
            int ex;
            V expansion = lisp_macroexpand_1(form, &ex);
            return compile(expansion, env, mv);
        }
        if (SYM(op)->function == UNBOUND) outside_subset_check(op);
        int argc = (int)lisp_list_length(CDR(form));
        V oc = argc <= 2 ? open_code(op, argc) : 0;
        if (oc) {
            note_location(NODE(oc), form);
            return compile_args(NODE(oc), 1, CDR(form), env);
        }
        Node *n = new_node(x_callg, 1 + argc);
        n->a[0] = op;
        note_location(n, form);
        return compile_args(n, 1, CDR(form), env);
    }
    if (IS_CONS(op) && CAR(op) == S_LAMBDA) {
        int argc = (int)lisp_list_length(CDR(form));
        Node *n = new_node(x_callf, 1 + argc);
        n->a[0] = compile(op, env, 0);
        return compile_args(n, 1, CDR(form), env);
    }
    syntax_error("EVAL", "illegal function call", form);
}

/* ======================================================================================
 * Entry points
 * ==================================================================================== */
/* The pre-pass holds many fresh values in C locals: all it allocates is recorded (so a
 * collection keeps it) until the code is complete; the caller roots the result. */
static V compile_toplevel(V form, int *nslots)
{
    FnScope fs = { 0 };
    Env env = { &fs, NULL };
    size_t mark = compile_nroots;
    int record = gc_record;
    compile_level++;
    gc_record = 1;
    V node = compile(form, &env, 1);
    gc_record = record;
    compile_nroots = mark;
    cm_free(fs.free);
    cm_free(fs.freesrc);
    compile_level--;
    *nslots = fs.maxslots;
    return node;
}

V lisp_eval(V form)
{
    GC_PROTECT(form);
    int nslots;
    V node = compile_toplevel(form, &nslots);
    GC_PROTECT(node);
    V *base = vs_sp;
    VS_NEED(nslots + 2);
    *vs_sp++ = node;   /* keeps the code alive while it runs */
    V *fp = vs_sp;
    for (int i = 0; i < nslots; i++) *vs_sp++ = NIL;
    V r = EXEC(node, fp);
    vs_sp = base;
    GC_UNPROTECT(2);
    return r;
}

static int is_self_eval_unused(V f) { return is_self_evaluating(f); }

void eval_init(void)
{
    vs_base = malloc(VSTACK_SLOTS * sizeof(V));
    call_stack = malloc(MAX_DEPTH * sizeof(V));
    if (!vs_base || !call_stack) { fputs("dessin: cannot allocate the stacks\n", stderr); exit(1); }
    vs_sp = vs_base;
    vs_limit = vs_base + VSTACK_SLOTS - 64;
    handler_condition = NIL;
    block_counter_v = NIL;
    for (int i = 1; i < SF_COUNT; i++) SYM(lisp_intern(sf_names[i]))->h.aux = (uint32_t)i;
    REGISTER(handler_cond);
    (void)is_self_eval_unused;
}

/* The lambda list a closure was defined with (a macro's as written in defmacro), for the
 * pretty printer's layout of macro calls. */
V lisp_closure_lambda_list(V clo) { return LN(CLO(clo)->lambda)->arglist; }
