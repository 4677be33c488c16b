/* compile.c — the pre-pass compiler: a form becomes a tree of Nodes (node.h) once. Macros
 * are expanded here, lexical variables become frame slots (boxed only when a closure
 * captures them), closures capture flat vectors of boxes, and each special form has its
 * entry in one table. */
#include "lisp/node.h"
#include "lisp/reader.h"
#include <stdlib.h>
#include <string.h>

static V *compile_roots;
static size_t compile_nroots;

void compile_mark_roots(void)
{
    for (size_t i = 0; i < compile_nroots; i++) lisp_mark(compile_roots[i]);
}

/* ======================================================================================
 * Nodes
 * ==================================================================================== */
static Node *new_node(ExecFn fn, int nslots)
{
    Node *n = (Node *)lisp_alloc_object(OT_INTERNAL, sizeof(Node) + (size_t)nslots * sizeof(V));
    n->h.aux = (uint32_t)nslots;
    n->exec = fn;
    for (int i = 0; i < nslots; i++) n->a[i] = NIL;
    return n;
}

/* ---- where call nodes came from: the reader's location of their form, kept in the node ---- */
static char **loc_files;   /* the files' names, by number */
static int nloc_files;

const char *compile_file_name(int id) { return loc_files[id]; }

/* a call node of NARGS slots before its location slots, located where FORM was read */
static Node *new_call_node(ExecFn fn, int nargs, V form)
{
    Node *n = new_node(fn, nargs + CALL_LOC_SLOTS);
    const char *file;
    int line, col;
    if (!IS_CONS(form) || !reader_location(form, &file, &line, &col)) return n;
    int id = -1;
    for (int i = 0; i < nloc_files; i++) if (!strcmp(loc_files[i], file)) { id = i; break; }
    if (id < 0) {
        char **nf = realloc(loc_files, (size_t)(nloc_files + 1) * sizeof *nf);
        if (!nf) return n;   /* a location is only for messages */
        loc_files = nf;
        char *copy = malloc(strlen(file) + 1);
        if (!copy) return n;
        strcpy(copy, file);
        id = nloc_files++;
        loc_files[id] = copy;
    }
    n->a[nargs] = MAKE_FIXNUM(id);
    n->a[nargs + 1] = MAKE_FIXNUM(((intptr_t)line << 31) | col);
    return n;
}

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

/* the open-coded node for (op args...) read as FORM, or 0 */
static V open_code(V op, int argc, V form)
{
    V fn = SYM(op)->function;
    if (!IS_PTR(fn) || OBJ(fn)->type != OT_BUILTIN) return 0;
    const char *nm = STR(SYM(op)->name)->data;
    ExecFn run = exec_open_coded(nm, argc);
    /* only while the symbol still names the builtin of that name */
    if (!run || strcmp(((Builtin *)fn)->name, nm)) return 0;
    Node *n = new_call_node(run, 2 + argc, form);
    n->a[0] = op;
    n->a[1 + argc] = fn;
    return (V)n;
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
static V compile_lambda(V name, V lambda_list, V body, Env *env, V block_name);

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
                if (r->exec == exec_lref) r->exec = exec_bref;
                else if (r->exec == exec_lset) r->exec = exec_bset;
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
        if (value_node) { n = new_node(exec_lset, 1); n->a[0] = value_node; }
        else n = new_node(exec_lref, 0);
        n->h.flags = (uint16_t)(v->slot << 1);
        add_ref(v, n);
    } else {
        v->captured = 1;
        int idx = free_index(env->fn, v);
        if (value_node) { n = new_node(exec_fset, 1); n->a[0] = value_node; }
        else n = new_node(exec_fref, 0);
        n->h.flags = (uint16_t)(idx << 1);
    }
    return (V)n;
}

static V const_node(V v)
{
    Node *n = new_node(exec_const, 1);
    n->a[0] = v;
    return (V)n;
}

static V wrap_sv(V node, int mv)
{
    if (!mv) return node;
    Node *n = new_node(exec_sv, 1);
    n->a[0] = node;
    return (V)n;
}

static const char *sym_name(V s) { return STR(SYM(s)->name)->data; }

_Noreturn static void syntax_error(const char *op, const char *why, V form)
{
    V s = lisp_print_to_string(form, 1);
    lisp_error("PROGRAM-ERROR", "%s: %s in %s", op, why, STR(s)->data);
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
    Node *n = new_node(exec_gref, 1);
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
    Node *n = new_node(exec_gset, 2);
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
    return make_seq(nodes, count, exec_progn);
}

static V compile_let(V form, Env *env, int mv, int star)
{
    if (!IS_CONS(CDR(form))) syntax_error(star ? "LET*" : "LET", "missing bindings", form);
    V bindings = CAR(CDR(form));
    intptr_t nb = lisp_list_length(bindings);
    if (nb < 0) syntax_error(star ? "LET*" : "LET", "malformed bindings", form);
    int save_slots = env->fn->nslots;
    Node *n = new_node(star ? exec_letstar : exec_let, (int)(1 + 3 * nb));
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
    }
    p->items[p->n++] = (PendingRec){ rec, var, svar };
}

static Node *new_rec(int kind)
{
    Node *r = new_node(exec_data, PR_N);
    r->a[PR_KIND] = MAKE_FIXNUM(kind);
    r->a[PR_SLOT] = MAKE_FIXNUM(0);
    r->a[PR_SVAR] = MAKE_FIXNUM(-1);
    r->a[PR_LFLAGS] = MAKE_FIXNUM(0);
    return r;
}

static void bind_var_rec(Node *r, V sym, Env *env, VarInfo **out)
{
    if (!IS_SYMBOL(sym) || NILP(sym) || sym == T || (SYM(sym)->h.flags & SYM_CONSTANT))
        syntax_error("LAMBDA", "bad parameter name", sym);
    VarInfo *v = new_var(env, sym, VK_VAR);
    r->a[PR_SLOT] = MAKE_FIXNUM(v->slot);
    if (SYM(sym)->h.flags & SYM_SPECIAL) r->a[PR_SPECIAL] = sym;
    *out = v;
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
    bind_var_rec(r, pat, env, out);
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
        if (x == S_AND_KEY) { state = S_KEY; simple = 0; continue; }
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
                bind_var_rec(r, svar, env, &sv);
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
            bind_var_rec(r, var, env, &v);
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
        bind_var_rec(r, l, env, &v);
        pending_add(p, r, v, NULL);
        recs = lisp_cons((V)r, recs);
        simple = 0;
    }
    if (simple) *lflags |= LF_SIMPLE;
    return list_reverse_in_place(recs);
}

static V compile_lambda(V name, V lambda_list, V body, Env *env, V block_name)
{
    FnScope fs = { .parent = env->fn };
    Env inner = { &fs, env->chain };
    PendingList p = { 0 };
    int lflags = 0, nreq = 0;
    if (lisp_list_length(lambda_list) < 0 && !IS_CONS(lambda_list) && !NILP(lambda_list) && !IS_SYMBOL(lambda_list))
        syntax_error("LAMBDA", "malformed lambda list", lambda_list);
    V recs = parse_lambda_list(lambda_list, &inner, &p, &lflags, &nreq, 0);
    V doc = NIL;
    V forms = skip_decls(body, &doc);
    V bodynode;
    if (!NILP(block_name)) {
        V blk = lisp_cons(lisp_intern("BLOCK"), lisp_cons(block_name, forms));
        bodynode = compile(blk, &inner, 1);
    } else bodynode = compile_body(forms, &inner, 1);

    LambdaNode *L = (LambdaNode *)new_node(exec_data, LAMBDA_FIELDS);
    L->h.flags = (uint16_t)lflags;
    L->body = bodynode;
    L->name = name;
    L->doc = doc;
    L->arglist = lambda_list;
    L->params = (lflags & LF_SIMPLE) ? NIL : recs;
    L->nreq = MAKE_FIXNUM(nreq);
    L->nslots = MAKE_FIXNUM(fs.maxslots);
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
    Node *n = new_node(exec_closure, 1);
    n->a[0] = (V)L;
    return (V)n;
}

static V compile_function(V form, Env *env, int mv, int variant)
{
    (void)variant;
    V arg = IS_CONS(CDR(form)) ? CAR(CDR(form)) : NIL;
    if (IS_SYMBOL(arg) && !NILP(arg)) {
        VarInfo *v = lookup(env, arg, VK_FUNC);
        if (v) return wrap_sv(var_access(env, v, 0), mv);
        Node *n = new_node(exec_gfunction, 1);
        n->a[0] = arg;
        return wrap_sv((V)n, mv);
    }
    if (IS_CONS(arg) && CAR(arg) == S_LAMBDA && IS_CONS(CDR(arg)))
        return wrap_sv(compile_lambda(NIL, CAR(CDR(arg)), CDR(CDR(arg)), env, NIL), mv);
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
    Node *n = new_node(labels ? exec_letstar : exec_let, (int)(1 + 3 * nd));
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
        n->a[1 + 3 * i] = compile_lambda(CAR(d), CAR(CDR(d)), CDR(CDR(d)), labels ? &inner : env, CAR(d));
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
            Node *pre = new_node(exec_letstar, (int)(1 + 3 * nd));
            Node *sets = new_node(exec_progn, (int)nd + 1);
            for (i = 0; i < nd; i++) {
                pre->a[1 + 3 * i] = const_node(NIL);
                pre->a[2 + 3 * i] = n->a[2 + 3 * i];
                pre->a[3 + 3 * i] = n->a[3 + 3 * i];
                Node *s = new_node(vars[i]->captured ? exec_bset : exec_lset, 1);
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

static V compile_block(V form, Env *env, int mv, int variant)
{
    (void)variant;
    if (!IS_CONS(CDR(form)) || !IS_SYMBOL(CAR(CDR(form)))) syntax_error("BLOCK", "missing name", form);
    V name = CAR(CDR(form));
    int save_slots = env->fn->nslots;
    Env inner = *env;
    VarInfo *v = new_var(&inner, name, VK_BLOCK);
    V body = compile_body(CDR(CDR(form)), &inner, mv);
    V result;
    if (!v->used) result = body;
    else {
        Node *n = new_node(exec_block, 1);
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
    Node *n = new_node(exec_return_from, 3);
    n->a[0] = var_access(env, v, 0);
    n->a[1] = compile(valform, env, 1);
    n->a[2] = name;
    return (V)n;
}

static V compile_tagbody(V form, Env *env, int mv, int variant)
{
    (void)variant;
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
        return wrap_sv(make_seq(nodes, c + 1, exec_progn), mv);
    }
    V stmts = lisp_make_vector((size_t)nst, NIL);
    int i = 0;
    for (V l = CDR(form); IS_CONS(l); l = CDR(l))
        if (IS_CONS(CAR(l))) VEC(stmts)->items[i++] = compile(CAR(l), &inner, 0);
    Node *n = new_node(exec_tagbody, 1);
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
    Node *n = new_node(exec_go, 3);
    n->a[0] = var_access(env, t->tagbody, 0);
    n->a[1] = MAKE_FIXNUM(t->slot);
    n->a[2] = tag;
    return (V)n;
}

static V compile_handler_case(V form, Env *env, int mv, int variant)
{
    (void)variant;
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
    Node *n = new_node(exec_handler_case, (int)(2 + nc));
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

static V compile_mvbind(V form, Env *env, int mv, int variant)
{
    (void)variant;
    if (!IS_CONS(CDR(form)) || !IS_CONS(CDR(CDR(form))))
        syntax_error("MULTIPLE-VALUE-BIND", "malformed", form);
    V vars = CAR(CDR(form));
    intptr_t nv = lisp_list_length(vars);
    if (nv < 0) syntax_error("MULTIPLE-VALUE-BIND", "malformed variables", form);
    int save_slots = env->fn->nslots;
    Node *n = new_node(exec_mvbind, (int)(2 + 2 * nv));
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
    skip_decls(body, &doc);   /* only the docstring: the body keeps its declarations */
    V inner = lisp_cons(lisp_intern("BLOCK"), lisp_cons(name, body));
    V binds = NIL;
    if (!NILP(whole)) binds = lisp_cons(lisp_list(2, whole, formv), binds);
    if (!NILP(envvar)) binds = lisp_cons(lisp_list(2, envvar, envv), binds);
    V db = lisp_list(4, lisp_intern("DESTRUCTURING-BIND"), cleaned,
                     lisp_list(2, lisp_intern("CDR"), formv), inner);
    V lbody = NILP(binds) ? db : lisp_list(3, lisp_intern("LET"), binds, db);
    V lam = compile_lambda(name, lisp_list(2, formv, envv),
                           NILP(doc) ? lisp_list(1, lbody) : lisp_list(2, doc, lbody), env, NIL);
    LN(NODE(lam)->a[0])->arglist = ll;
    Node *n = new_node(exec_defmacro, 2);
    n->a[0] = name;
    n->a[1] = lam;
    return (V)n;
}

static V compile_destructuring_bind(V form, Env *env, int mv, int variant)
{
    (void)variant;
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
    Node *n = new_node(exec_destructure, 4);
    n->a[0] = valnode;
    n->a[1] = (V)top;
    n->a[2] = bodynode;
    n->a[3] = MAKE_FIXNUM(lflags);
    return (V)n;
}

V eval_macroexpand_1(V form, int *expanded)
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
    V r = exec_apply_closure(fn, 2, args);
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

/* ---- the special forms whose compilers are short ---- */
static V compile_quote(V form, Env *env, int mv, int variant)
{
    (void)env; (void)variant;
    return wrap_sv(const_node(CAR(CDR(form))), mv);
}
static V compile_if(V form, Env *env, int mv, int variant)
{
    (void)variant;
    Node *n = new_node(exec_if, 3);
    n->a[0] = compile(CAR(CDR(form)), env, 0);
    n->a[1] = compile(CAR(CDR(CDR(form))), env, mv);
    V e = CDR(CDR(CDR(form)));
    n->a[2] = compile(IS_CONS(e) ? CAR(e) : NIL, env, mv);
    return (V)n;
}
/* progn and locally (variant 0) run their forms; eval-when (1) those after its situations */
static V compile_progn(V form, Env *env, int mv, int variant)
{
    V body = CDR(form);
    if (variant) body = IS_CONS(body) ? CDR(body) : NIL;
    return compile_body(body, env, mv);
}
static V compile_setq(V form, Env *env, int mv, int variant)
{
    (void)variant;
    intptr_t len = lisp_list_length(CDR(form));
    if (len % 2) syntax_error("SETQ", "odd number of arguments", form);
    if (len == 0) return wrap_sv(const_node(NIL), mv);
    V nodes = NIL;
    int c = 0;
    for (V l = CDR(form); IS_CONS(l); l = CDR(CDR(l)), c++)
        nodes = lisp_cons(compile_setq_pair(CAR(l), CAR(CDR(l)), env), nodes);
    return wrap_sv(c == 1 ? CAR(nodes) : make_seq(nodes, c, exec_progn), mv);
}
static V compile_lambda_form(V form, Env *env, int mv, int variant)
{
    (void)variant;
    return wrap_sv(compile_lambda(NIL, CAR(CDR(form)), CDR(CDR(form)), env, NIL), mv);
}
static V compile_return_from_form(V form, Env *env, int mv, int variant)
{
    (void)mv; (void)variant;
    return compile_return_from(CAR(CDR(form)), IS_CONS(CDR(CDR(form))) ? CAR(CDR(CDR(form))) : NIL, env);
}
/* catch (variant 0), unwind-protect (1), multiple-value-prog1 (2): a node of two slots,
 * the first form and then the rest as a body, each wanting all its values or one */
static V compile_form_and_body(V form, Env *env, int mv, int variant)
{
    static const struct { ExecFn fn; int mv_first, mv_rest; } kinds[] = {
        { exec_catch, 0, 1 }, { exec_unwind_protect, 1, 0 }, { exec_mvprog1, 1, 0 },
    };
    (void)mv;
    Node *n = new_node(kinds[variant].fn, 2);
    n->a[0] = compile(CAR(CDR(form)), env, kinds[variant].mv_first);
    n->a[1] = compile_body(CDR(CDR(form)), env, kinds[variant].mv_rest);
    return (V)n;
}
static V compile_throw(V form, Env *env, int mv, int variant)
{
    (void)mv; (void)variant;
    Node *n = new_node(exec_throw, 2);
    n->a[0] = compile(CAR(CDR(form)), env, 0);
    n->a[1] = compile(CAR(CDR(CDR(form))), env, 1);
    return (V)n;
}
static V compile_go_form(V form, Env *env, int mv, int variant)
{
    (void)mv; (void)variant;
    return compile_go(CAR(CDR(form)), env);
}
static V compile_defun(V form, Env *env, int mv, int variant)
{
    (void)variant;
    if (!IS_SYMBOL(CAR(CDR(form)))) syntax_error("DEFUN", "malformed definition", form);
    V name = CAR(CDR(form));
    Node *n = new_node(exec_defun, 2);
    n->a[0] = name;
    n->a[1] = compile_lambda(name, CAR(CDR(CDR(form))), CDR(CDR(CDR(form))), env, name);
    return wrap_sv((V)n, mv);
}
static V compile_defmacro_form(V form, Env *env, int mv, int variant)
{
    (void)variant;
    return wrap_sv(compile_defmacro(form, env), mv);
}
/* defvar (variant 0), defparameter (1), defconstant (2) */
static V compile_defvar(V form, Env *env, int mv, int variant)
{
    (void)mv;
    static const char *const names[] = { "DEFVAR", "DEFPARAMETER", "DEFCONSTANT" };
    const char *nm = names[variant];
    if (!IS_SYMBOL(CAR(CDR(form))) || NILP(CAR(CDR(form)))) syntax_error(nm, "malformed definition", form);
    if (variant != 0 && !arity_at_least(form, 2)) syntax_error(nm, "missing value", form);
    V sym = CAR(CDR(form));
    SYM(sym)->h.flags |= SYM_SPECIAL;
    Node *n = new_node(exec_defvar, 3);
    n->h.flags = (uint16_t)variant;
    n->a[0] = sym;
    V r = CDR(CDR(form));
    n->a[1] = IS_CONS(r) ? compile(CAR(r), env, 0) : NIL;
    n->a[2] = IS_CONS(r) && IS_CONS(CDR(r)) && IS_STRING(CAR(CDR(r))) ? CAR(CDR(r)) : NIL;
    return (V)n;
}
/* and (variant 1), or (0) */
static V compile_and_or(V form, Env *env, int mv, int variant)
{
    V args = CDR(form);
    if (NILP(args)) return wrap_sv(const_node(variant ? T : NIL), mv);
    if (!IS_CONS(CDR(args))) return compile(CAR(args), env, mv);
    V nodes = NIL;
    int c = 0;
    for (V l = args; IS_CONS(l); l = CDR(l), c++)
        nodes = lisp_cons(compile(CAR(l), env, IS_CONS(CDR(l)) ? 0 : mv), nodes);
    return make_seq(nodes, c, variant ? exec_and : exec_or);
}
static V compile_mvlist(V form, Env *env, int mv, int variant)
{
    (void)mv; (void)variant;
    Node *n = new_node(exec_mvlist, 1);
    n->a[0] = compile(CAR(CDR(form)), env, 1);
    return (V)n;
}
static V compile_mvcall(V form, Env *env, int mv, int variant)
{
    (void)mv; (void)variant;
    int c = (int)lisp_list_length(CDR(CDR(form)));
    Node *n = new_node(exec_mvcall, 1 + c);
    n->a[0] = compile(CAR(CDR(form)), env, 0);
    int i = 1;
    for (V l = CDR(CDR(form)); IS_CONS(l); l = CDR(l)) n->a[i++] = compile(CAR(l), env, 1);
    return (V)n;
}
static V compile_the(V form, Env *env, int mv, int variant)
{
    (void)variant;
    return compile(CAR(CDR(CDR(form))), env, mv);
}
static V compile_declare(V form, Env *env, int mv, int variant)
{
    (void)form; (void)env; (void)variant;
    return wrap_sv(const_node(NIL), mv);
}
static V compile_loop(V form, Env *env, int mv, int variant)
{
    (void)variant;
    Node *n = new_node(exec_loop, 3);
    n->a[0] = compile(CAR(CDR(form)), env, 0);
    n->a[1] = compile(CAR(CDR(CDR(form))), env, 0);
    n->a[2] = compile_body(CDR(CDR(CDR(form))), env, 0);
    return wrap_sv((V)n, mv);
}

/* ---- the special forms: a symbol naming one holds its entry's number + 1 in h.aux ----
 * A form with fewer than min_args arguments is refused with `too_few` before its compiler
 * runs; variant tells a compiler serving several forms which one it has. A new special form
 * is a compiler and a row here, plus an exec function (exec.c, node.h) if no node kind fits. */
typedef V (*CompileFn)(V form, Env *env, int mv, int variant);
typedef struct {
    const char *name;
    CompileFn compile;
    int variant;
    int min_args;
    const char *too_few;
} SpecialForm;
static const SpecialForm special_forms[] = {
    { "QUOTE", .compile = compile_quote, .min_args = 1, .too_few = "missing argument" },
    { "FUNCTION", .compile = compile_function },
    { "IF", .compile = compile_if, .min_args = 2, .too_few = "too few arguments" },
    { "PROGN", .compile = compile_progn },
    { "LET", .compile = compile_let },
    { "LET*", .compile = compile_let, .variant = 1 },
    { "SETQ", .compile = compile_setq },
    { "LAMBDA", .compile = compile_lambda_form, .min_args = 1, .too_few = "missing lambda list" },
    { "FLET", .compile = compile_flet },
    { "LABELS", .compile = compile_flet, .variant = 1 },
    { "BLOCK", .compile = compile_block },
    { "RETURN-FROM", .compile = compile_return_from_form, .min_args = 1, .too_few = "missing block name" },
    { "CATCH", .compile = compile_form_and_body, .min_args = 1, .too_few = "missing tag" },
    { "THROW", .compile = compile_throw, .min_args = 2, .too_few = "too few arguments" },
    { "UNWIND-PROTECT", .compile = compile_form_and_body, .variant = 1, .min_args = 1, .too_few = "missing form" },
    { "TAGBODY", .compile = compile_tagbody },
    { "GO", .compile = compile_go_form, .min_args = 1, .too_few = "missing tag" },
    { "DEFUN", .compile = compile_defun, .min_args = 2, .too_few = "malformed definition" },
    { "DEFMACRO", .compile = compile_defmacro_form },
    { "DEFVAR", .compile = compile_defvar, .min_args = 1, .too_few = "malformed definition" },
    { "DEFPARAMETER", .compile = compile_defvar, .variant = 1, .min_args = 1, .too_few = "malformed definition" },
    { "DEFCONSTANT", .compile = compile_defvar, .variant = 2, .min_args = 1, .too_few = "malformed definition" },
    { "AND", .compile = compile_and_or, .variant = 1 },
    { "OR", .compile = compile_and_or },
    { "MULTIPLE-VALUE-BIND", .compile = compile_mvbind },
    { "MULTIPLE-VALUE-LIST", .compile = compile_mvlist, .min_args = 1, .too_few = "missing form" },
    { "MULTIPLE-VALUE-CALL", .compile = compile_mvcall, .min_args = 1, .too_few = "missing function" },
    { "MULTIPLE-VALUE-PROG1", .compile = compile_form_and_body, .variant = 2, .min_args = 1, .too_few = "missing form" },
    { "THE", .compile = compile_the, .min_args = 2, .too_few = "too few arguments" },
    { "DECLARE", .compile = compile_declare },
    { "%LOOP", .compile = compile_loop, .min_args = 3, .too_few = "too few arguments" },
    { "HANDLER-CASE", .compile = compile_handler_case },
    { "DESTRUCTURING-BIND", .compile = compile_destructuring_bind },
    { "LOCALLY", .compile = compile_progn },
    { "EVAL-WHEN", .compile = compile_progn, .variant = 1 },
};

void compile_init(void)
{
    for (size_t i = 0; i < sizeof special_forms / sizeof special_forms[0]; i++)
        SYM(lisp_intern(special_forms[i].name))->h.aux = (uint32_t)i + 1;
}

int eval_special_form_p(V sym) { return IS_SYMBOL(sym) && SYM(sym)->h.aux != 0; }

static V compile(V form, Env *env, int mv)
{
    CHECK_CSTACK();
    if (IS_SYMBOL(form)) return compile_symbol(form, env, mv);
    if (!IS_CONS(form)) return wrap_sv(const_node(form), mv);
    V op = CAR(form);
    if (lisp_list_length(form) < 0) syntax_error("EVAL", "not a proper list", form);
    if (IS_SYMBOL(op)) {
        uint32_t sf = SYM(op)->h.aux;
        if (sf && !lookup(env, op, VK_FUNC)) {
            const SpecialForm *e = &special_forms[sf - 1];
            if (!arity_at_least(form, e->min_args)) syntax_error(e->name, e->too_few, form);
            return e->compile(form, env, mv, e->variant);
        }
        VarInfo *lf = lookup(env, op, VK_FUNC);
        int argc = (int)lisp_list_length(CDR(form));
        if (lf) {
            Node *n = new_call_node(exec_callf, 1 + argc, form);
            n->a[0] = var_access(env, lf, 0);
            return compile_args(n, 1, CDR(form), env);
        }
        if (SYM(op)->h.flags & SYM_MACRO) {
            int ex;
            V expansion = eval_macroexpand_1(form, &ex);
            return compile(expansion, env, mv);
        }
        if (SYM(op)->function == UNBOUND) outside_subset_check(op);
        V oc = argc <= 2 ? open_code(op, argc, form) : 0;
        if (oc) return compile_args(NODE(oc), 1, CDR(form), env);
        Node *n = new_call_node(exec_callg, 1 + argc, form);
        n->a[0] = op;
        return compile_args(n, 1, CDR(form), env);
    }
    if (IS_CONS(op) && CAR(op) == S_LAMBDA) {
        int argc = (int)lisp_list_length(CDR(form));
        Node *n = new_call_node(exec_callf, 1 + argc, NIL);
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
V compile_toplevel(V form, int *nslots)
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

