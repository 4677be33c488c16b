/* exec.c — the executor: runs the Nodes the compiler (compile.c) builds against a frame of
 * the value stack. It owns the value stack and the call stack, calling (builtins, closures,
 * lambda-list binding), every node's exec function, the open-coded primitives, and the
 * location of the call running when an error is signalled. */
#include "lisp/node.h"
#include "lisp/numbers.h"
#include <stdlib.h>
#include <string.h>

#define VSTACK_SLOTS (8u << 20)
#define MAX_DEPTH 250000

V *vs_base, *vs_sp, *vs_limit;
V *eval_call_stack;

static intptr_t unique_counter;   /* identities of block and tagbody entries */

/* ---- the location of the call running: its node's last two slots (node.h) ---- */
/* The call or primitive node most recently started in this activation. A primitive does
 * not put back the one before it, so this may name code already done with (an inner eval's):
 * it is a root, so that its slots stay readable. */
static Node *cur_call;

void eval_mark_roots(void)
{
    for (int i = 0; i < call_depth && i < MAX_DEPTH; i++) lisp_mark(eval_call_stack[i]);
    if (cur_call) lisp_mark((V)cur_call);
    compile_mark_roots();
}

/* a new top-level form: no call of an earlier one may be blamed for its errors */
void eval_begin_toplevel(void) { cur_call = NULL; }

/* the location of the innermost located call at the last error, kept until the next */
static int err_file = -1, err_line, err_col;
void eval_snapshot_location(void)
{
    err_file = -1;
    if (!cur_call) return;
    V *loc = &cur_call->a[cur_call->h.aux - CALL_LOC_SLOTS];
    if (!IS_FIXNUM(loc[0])) return;
    err_file = (int)FIXNUM_VAL(loc[0]);
    err_line = (int)(FIXNUM_VAL(loc[1]) >> 31);
    err_col = (int)(FIXNUM_VAL(loc[1]) & 0x7fffffff);
}
int eval_error_location(const char **file, int *line, int *col)
{
    if (err_file < 0) return 0;
    *file = compile_file_name(err_file);
    *line = err_line;
    *col = err_col;
    return 1;
}

/* ======================================================================================
 * Calling
 * ==================================================================================== */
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
                           eval_function_name_cstr(fn) ? eval_function_name_cstr(fn) : "?");
            }
            return exec_apply_closure(fn, argc, args);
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

const char *eval_function_name_cstr(V fn)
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
    const char *nm = eval_function_name_cstr(clo);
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

/* an optional or keyword parameter: VALUE when supplied, else its init form's value */
static void bind_default(V *fp, Node *r, int supplied, V value)
{
    if (!supplied) value = NILP(r->a[PR_INIT]) ? NIL : EXEC(r->a[PR_INIT], fp);
    bind_one(fp, r, value);
    bind_svar(fp, r, supplied);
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
            if (pos < argc) bind_default(fp, r, 1, tmp[pos++]);
            else bind_default(fp, r, 0, NIL);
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
                            const char *nm = NILP(clo) ? NULL : eval_function_name_cstr(clo);
                            lisp_error("PROGRAM-ERROR", "%s: unknown keyword argument %s",
                                       nm ? nm : "LAMBDA", STR(s)->data);
                        }
                    }
                }
            }
            int found = -1;
            for (int i = pos; i + 1 < argc; i += 2)
                if (tmp[i] == r->a[PR_KEYSYM]) { found = i + 1; break; }
            bind_default(fp, r, found >= 0, found >= 0 ? tmp[found] : NIL);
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

V exec_apply_closure(V clo, int argc, V *args)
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
        if (fp + nslots + 8 >= vs_limit) lisp_stack_overflow();
        for (int i = argc; i < nslots; i++) fp[i] = NIL;
        vs_sp = fp + nslots;
        for (V b = L->boxed; !NILP(b); b = CDR(b)) {
            int s = (int)FIXNUM_VAL(CAR(b));
            fp[s] = make_box(fp[s]);
        }
    } else {
        int top = nslots > argc ? nslots : argc;
        if (fp + top + 8 >= vs_limit) lisp_stack_overflow();
        vs_sp = fp + top;
        /* slots not holding arguments must be valid values before anything allocates */
        for (int i = argc; i < top; i++) fp[i] = NIL;
        eval_call_stack[call_depth++] = clo;
        bind_params(clo, L->params, fp, args, argc, L->h.flags, NIL, NIL);
        call_depth--;
        vs_sp = fp + nslots;
    }
    eval_call_stack[call_depth++] = clo;
    V r = EXEC(L->body, fp);
    call_depth--;
    if (special_top != spec_depth) special_unbind_to(spec_depth);
    return r;
}

/* ======================================================================================
 * Exec functions
 * ==================================================================================== */
V exec_const(Node *n, V *fp) { (void)fp; return n->a[0]; }
V exec_data(Node *n, V *fp) { (void)fp; return (V)n; }
V exec_lref(Node *n, V *fp) { return fp[n->h.flags >> 1]; }
V exec_bref(Node *n, V *fp) { return CAR(fp[n->h.flags >> 1]); }
V exec_fref(Node *n, V *fp) { return CAR(VEC(CLO(fp[-1])->env)->items[n->h.flags >> 1]); }

/* Variable references and constants are the commonest operands: read them in place rather
 * than through an indirect call. */
static inline V EVAL(V node, V *fp)
{
    Node *n = NODE(node);
    if (n->exec == exec_lref) return fp[n->h.flags >> 1];
    if (n->exec == exec_const) return n->a[0];
    return n->exec(n, fp);
}

_Noreturn static void unbound_variable(V sym)
{
    lisp_error_with("UNBOUND-VARIABLE", "NAME", sym, "the variable %s is unbound", STR(SYM(sym)->name)->data);
}
V exec_gref(Node *n, V *fp)
{
    (void)fp;
    V v = SYM(n->a[0])->value;
    if (v == UNBOUND) unbound_variable(n->a[0]);
    return v;
}
V exec_lset(Node *n, V *fp) { return fp[n->h.flags >> 1] = EVAL(n->a[0], fp); }
V exec_bset(Node *n, V *fp) { V v = EXEC(n->a[0], fp); CAR(fp[n->h.flags >> 1]) = v; return v; }
V exec_fset(Node *n, V *fp)
{
    V v = EXEC(n->a[0], fp);
    CAR(VEC(CLO(fp[-1])->env)->items[n->h.flags >> 1]) = v;
    return v;
}
V exec_gset(Node *n, V *fp)
{
    V v = EXEC(n->a[1], fp);
    V sym = n->a[0];
    if (SYM(sym)->h.flags & SYM_CONSTANT)
        lisp_error("ERROR", "SETQ: %s is a constant and cannot be set", STR(SYM(sym)->name)->data);
    SYM(sym)->value = v;
    return v;
}
V exec_sv(Node *n, V *fp) { V v = EXEC(n->a[0], fp); mv_count = 1; return v; }

V exec_if(Node *n, V *fp)
{
    return NILP(EVAL(n->a[0], fp)) ? EXEC(n->a[2], fp) : EXEC(n->a[1], fp);
}
V exec_progn(Node *n, V *fp)
{
    uint32_t k = n->h.aux - 1;
    for (uint32_t i = 0; i < k; i++) EXEC(n->a[i], fp);
    return EXEC(n->a[k], fp);
}
V exec_and(Node *n, V *fp)
{
    uint32_t k = n->h.aux - 1;
    for (uint32_t i = 0; i < k; i++) if (NILP(EXEC(n->a[i], fp))) { mv_count = 1; return NIL; }
    return EXEC(n->a[k], fp);
}
V exec_or(Node *n, V *fp)
{
    uint32_t k = n->h.aux - 1;
    for (uint32_t i = 0; i < k; i++) { V v = EXEC(n->a[i], fp); if (!NILP(v)) { mv_count = 1; return v; } }
    return EXEC(n->a[k], fp);
}

/* let: a[0] body, then triples (init, slot-or-symbol, mode); mode 0 plain, 1 boxed, 2 special */
V exec_let(Node *n, V *fp)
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
V exec_letstar(Node *n, V *fp)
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

V exec_closure(Node *n, V *fp)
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

/* calls: a[0] function symbol (global) or function node (computed), a[1..] arguments, then
 * the location slots */
V exec_callg(Node *n, V *fp)
{
    int argc = (int)n->h.aux - 1 - CALL_LOC_SLOTS;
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
V exec_callf(Node *n, V *fp)
{
    int argc = (int)n->h.aux - 1 - CALL_LOC_SLOTS;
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
OPEN2(exec_add2, num_add_fast(a, b))
OPEN2(exec_sub2, num_sub_fast(a, b))
OPEN2(exec_mul2, num_mul_fast(a, b))
OPEN2(exec_lt2, BOOL(num_lt_fast(a, b)))
OPEN2(exec_gt2, BOOL(num_lt_fast(b, a)))
OPEN2(exec_le2, BOOL(!num_lt_fast(b, a)))
OPEN2(exec_ge2, BOOL(!num_lt_fast(a, b)))
OPEN2(exec_numeq2, BOOL(num_eq_fast(a, b)))
OPEN2(exec_eq2, BOOL(a == b))
OPEN2(exec_eql2, BOOL(lisp_eql(a, b)))
OPEN2(exec_cons2, lisp_cons(a, b))
OPEN1(exec_add1, num_inc_fast(a))
OPEN1(exec_sub1, num_dec_fast(a))
OPEN1(exec_car, car_checked(a))
OPEN1(exec_cdr, cdr_checked(a))
OPEN1(exec_null, BOOL(NILP(a)))
OPEN1(exec_endp, endp_checked(a))
OPEN1(exec_zerop, IS_FIXNUM(a) ? BOOL(a == MAKE_FIXNUM(0)) : fallback_call(n, 1, &a))

typedef struct { const char *name; int argc; ExecFn fn; } OpenCoded;
static const OpenCoded open_coded[] = {
    { "+", 2, exec_add2 }, { "-", 2, exec_sub2 }, { "*", 2, exec_mul2 }, { "<", 2, exec_lt2 },
    { ">", 2, exec_gt2 }, { "<=", 2, exec_le2 }, { ">=", 2, exec_ge2 }, { "=", 2, exec_numeq2 },
    { "EQ", 2, exec_eq2 }, { "EQL", 2, exec_eql2 }, { "CONS", 2, exec_cons2 },
    { "1+", 1, exec_add1 }, { "1-", 1, exec_sub1 }, { "CAR", 1, exec_car }, { "CDR", 1, exec_cdr },
    { "FIRST", 1, exec_car }, { "REST", 1, exec_cdr }, { "NULL", 1, exec_null }, { "NOT", 1, exec_null },
    { "ENDP", 1, exec_endp }, { "ZEROP", 1, exec_zerop },
};

/* The exec function open-coding the builtin NAME called with ARGC arguments, or NULL. Its
 * node: a[0] the symbol, a[1..argc] the arguments, a[argc+1] the builtin the symbol named
 * when compiled (a redefinition falls back to a real call), then the location slots. */
ExecFn exec_open_coded(const char *name, int argc)
{
    for (size_t i = 0; i < sizeof open_coded / sizeof open_coded[0]; i++)
        if (open_coded[i].argc == argc && !strcmp(open_coded[i].name, name)) return open_coded[i].fn;
    return NULL;
}

/* (function name) for a global function */
V exec_gfunction(Node *n, V *fp)
{
    (void)fp;
    V f = SYM(n->a[0])->function;
    if (f == UNBOUND || (SYM(n->a[0])->h.flags & SYM_MACRO)) undefined_function(n->a[0]);
    return f;
}

static V new_unique(void) { return MAKE_FIXNUM(++unique_counter); }

/* BODY run under an exit frame of KIND and TAG: its value, or the value a jump brought */
static V run_caught(FrameKind kind, V tag, V body, V *fp)
{
    ExitFrame f;
    frame_push(&f, kind, tag);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        return f.result;
    }
    V r = EXEC(body, fp);
    frame_pop(&f);
    return r;
}

/* block: a[0] body; flags>>1 slot of the identity; flags&1 boxed */
V exec_block(Node *n, V *fp)
{
    V id = new_unique();
    int slot = n->h.flags >> 1;
    fp[slot] = (n->h.flags & 1) ? make_box(id) : id;
    return run_caught(FR_BLOCK, id, n->a[0], fp);
}
/* return-from: a[0] node giving the identity, a[1] value, a[2] block name */
V exec_return_from(Node *n, V *fp)
{
    V id = EXEC(n->a[0], fp);
    V v = EXEC(n->a[1], fp);
    for (ExitFrame *f = exit_top; f; f = f->prev)
        if (f->kind == FR_BLOCK && f->tag == id) unwind_to(f, v);
    lisp_error("CONTROL-ERROR", "RETURN-FROM: the block %s has already been exited",
               STR(SYM(n->a[2])->name)->data);
}

/* tagbody: a[0] vector of statement nodes; flags as for block */
V exec_tagbody(Node *n, V *fp)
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
V exec_go(Node *n, V *fp)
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

V exec_catch(Node *n, V *fp)
{
    V tag = EXEC(n->a[0], fp);
    return run_caught(FR_CATCH, tag, n->a[1], fp);
}
V exec_throw(Node *n, V *fp)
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

V exec_unwind_protect(Node *n, V *fp)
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
V exec_handler_case(Node *n, V *fp)
{
    ExitFrame f;
    frame_push(&f, FR_HANDLER, n->a[1]);
    if (setjmp(f.jb)) {
        frame_restore(&f);
        handler_condition = f.result;   /* read by %HANDLER-CONDITION (control.c) */
        V r = EXEC(n->a[2 + f.index], fp);
        return r;
    }
    V r = EXEC(n->a[0], fp);
    frame_pop(&f);
    return r;
}

/* multiple values */
V exec_mvlist(Node *n, V *fp)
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
V exec_mvcall(Node *n, V *fp)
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
V exec_mvprog1(Node *n, V *fp)
{
    V v = EXEC(n->a[0], fp);
    V *base = vs_sp;
    int nv = save_values(v);
    EXEC(n->a[1], fp);
    return restore_values(base, nv);
}
/* multiple-value-bind: a[0] form, a[1] body, then pairs (slot-or-symbol, mode) */
V exec_mvbind(Node *n, V *fp)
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
V exec_loop(Node *n, V *fp)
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
V exec_defun(Node *n, V *fp)
{
    V clo = EXEC(n->a[1], fp);
    V sym = n->a[0];
    SYM(sym)->function = clo;
    SYM(sym)->h.flags &= (uint16_t)~SYM_MACRO;
    mv_count = 1;
    return sym;
}
V exec_defmacro(Node *n, V *fp)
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
V exec_defvar(Node *n, V *fp)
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

V exec_destructure(Node *n, V *fp)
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

void eval_init(void)
{
    vs_base = malloc(VSTACK_SLOTS * sizeof(V));
    eval_call_stack = malloc(MAX_DEPTH * sizeof(V));
    if (!vs_base || !eval_call_stack) { fputs("dessin: cannot allocate the stacks\n", stderr); exit(1); }
    vs_sp = vs_base;
    vs_limit = vs_base + VSTACK_SLOTS - 64;
    compile_init();
}

/* The lambda list a closure was defined with (a macro's as written in defmacro), for the
 * pretty printer's layout of macro calls and for help; and its docstring, or NIL. */
V eval_closure_lambda_list(V clo) { return LN(CLO(clo)->lambda)->arglist; }
V eval_closure_doc(V clo) { return LN(CLO(clo)->lambda)->doc; }
