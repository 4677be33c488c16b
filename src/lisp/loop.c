/* loop.c — the LOOP macro, expanded in C into block, let* and tagbody with the shape SBCL's loop
 * has: a prologue of first-iteration tests, the body, then the stepping of each FOR clause
 * in order, so variables hold the values SBCL gives them (also in FINALLY). */
#include "lisp/loop.h"
#include "lisp/core.h"

#include <string.h>

/* Everything the expander conses is pushed on `keep` (rooted while expanding), so partial
 * forms survive any collection without rooting each C local. */
static V keep;

static V K(V x)
{
    GC_PROTECT(x);
    keep = lisp_cons(x, keep);
    GC_UNPROTECT(1);
    return x;
}
static V kcons(V a, V b) { return K(lisp_cons(a, b)); }
static V L1(V a) { return kcons(a, NIL); }
static V L2(V a, V b) { return kcons(a, L1(b)); }
static V L3(V a, V b, V c) { return kcons(a, L2(b, c)); }
static V L4(V a, V b, V c, V d) { return kcons(a, L3(b, c, d)); }
static V S(const char *name) { return lisp_intern(name); }
static V gensym(void) { return K(lisp_funcall(S("GENSYM"), 0, NULL)); }

static V nreverse(V l)
{
    V r = NIL;
    while (IS_CONS(l)) { V n = CDR(l); CDR(l) = r; r = l; l = n; }
    return r;
}

/* a list of forms pushed in reverse, spliced in order */
static V append_rev(V rev_forms, V tail)
{
    for (V l = rev_forms; IS_CONS(l); l = CDR(l)) tail = kcons(CAR(l), tail);
    return tail;
}

/* ---- the state of one expansion ----------------------------------------------------- */

enum { ACC_LIST, ACC_SUM, ACC_COUNT, ACC_MAX, ACC_MIN };

typedef struct {
    V name;              /* block name */
    V bindings;          /* reversed ((var init) ...) for let* */
    V prologue;          /* reversed: initially forms */
    V pre;               /* reversed: first-iteration tests and assignments */
    V body;              /* reversed: main clauses */
    V step;              /* reversed: later-iteration stepping, tests and assignments */
    V finally;           /* reversed: finally forms */
    V accs;              /* list of accumulators: #(var kind head tail flag) */
    V result;            /* the default result form, or NIL */
    int has_result;
    V end_tag;
    V clauses;           /* the cursor over the remaining clauses */
    V whole;
} Loop;

static Loop *cur;

_Noreturn static void loop_error(const char *what, V near)
{
    V s = lisp_print_to_string(near, 1);
    lisp_error("PROGRAM-ERROR", "LOOP: %s near %s", what, STR(s)->data);
}

static int is_kw(V x, const char *name)
{
    return IS_SYMBOL(x) && strcmp(STR(SYM(x)->name)->data, name) == 0;
}

static int peek_kw(const char *name) { return IS_CONS(cur->clauses) && is_kw(CAR(cur->clauses), name); }
static int at_end(void) { return !IS_CONS(cur->clauses); }
static V next(void)
{
    if (!IS_CONS(cur->clauses)) loop_error("a clause ends too early", cur->whole);
    V x = CAR(cur->clauses);
    cur->clauses = CDR(cur->clauses);
    return x;
}
static V next_form(const char *after)
{
    if (!IS_CONS(cur->clauses)) {
        V s = lisp_print_to_string(cur->whole, 1);
        lisp_error("PROGRAM-ERROR", "LOOP: a form is missing after %s in %s", after, STR(s)->data);
    }
    return next();
}

/* A variable the user named may be bound once: SBCL's LOOP refuses "for x ... for x",
 * "with a ... with a" and a destructuring pattern naming x twice. */
static void bind(V var, V init)
{
    if (IS_SYMBOL(var) && !NILP(var) && !(SYM(var)->h.flags & SYM_UNINTERNED))
        for (V b = cur->bindings; IS_CONS(b); b = CDR(b))
            if (CAR(CAR(b)) == var) loop_error("duplicated variable", var);
    cur->bindings = kcons(L2(var, init), cur->bindings);
}
static void push_pre(V f) { cur->pre = kcons(f, cur->pre); }
static void push_step(V f) { cur->step = kcons(f, cur->step); }
static void push_body(V f) { cur->body = kcons(f, cur->body); }

static V go_end(void) { return L2(S("GO"), cur->end_tag); }
static V when_end(V test) { return L3(S("WHEN"), test, go_end()); }
static V setq(V var, V val) { return L3(S("SETQ"), var, val); }

/* skip an optional type spec after a variable */
static void skip_type(void)
{
    static const char *const types[] = { "FIXNUM", "INTEGER", "FLOAT", "DOUBLE-FLOAT",
        "SINGLE-FLOAT", "NUMBER", "REAL", "RATIONAL", "T", "STRING", "SYMBOL", "LIST", NULL };
    if (peek_kw("OF-TYPE")) { next(); next(); return; }
    if (!IS_CONS(cur->clauses)) return;
    V x = CAR(cur->clauses);
    for (int i = 0; types[i]; i++) if (is_kw(x, types[i]) && !IS_CONS(x)) { next(); return; }
}

/* ---- destructuring ------------------------------------------------------------------ */

static void bind_pattern(V pat)
{
    if (NILP(pat)) return;
    if (IS_SYMBOL(pat)) { bind(pat, NIL); return; }
    if (IS_CONS(pat)) { bind_pattern(CAR(pat)); bind_pattern(CDR(pat)); return; }
    loop_error("a variable must be a symbol or a list of them", pat);
}

/* forms assigning the parts of `src` (a variable) to the pattern, pushed reversed on *acc */
static void assign_pattern(V pat, V src, V *acc)
{
    if (NILP(pat)) return;
    if (IS_SYMBOL(pat)) { *acc = kcons(setq(pat, src), *acc); return; }
    assign_pattern(CAR(pat), L2(S("CAR"), src), acc);
    assign_pattern(CDR(pat), L2(S("CDR"), src), acc);
}

/* one form setting the pattern from `val` */
static V set_pattern(V pat, V val)
{
    if (IS_SYMBOL(pat)) return setq(pat, val);
    V tmp = gensym(), forms = NIL;
    assign_pattern(pat, tmp, &forms);
    return kcons(S("LET"), kcons(L1(L2(tmp, val)), append_rev(forms, NIL)));
}

/* ---- FOR clauses -------------------------------------------------------------------- */

/* a value evaluated once: a constant as is, anything else into a fresh variable */
static V once(V form)
{
    if (IS_FIXNUM(form) || IS_DOUBLE(form) || IS_RATIO(form) || NILP(form) || form == T)
        return form;
    V g = gensym();
    bind(g, form);
    return g;
}

/* BY must be a positive number, as in SBCL: a step of 0 (or below) would loop forever, and
 * with COLLECT cons until memory gives out. A positive constant needs no check. */
static V positive_step(V by)
{
    if ((IS_FIXNUM(by) && FIXNUM_VAL(by) > 0) || (IS_DOUBLE(by) && DBL(by) > 0) ||
        (IS_RATIO(by) && ((Ratio *)by)->num > 0))
        return by;
    V s = gensym();
    V bad = kcons(S("ERROR"), kcons(L2(S("QUOTE"), S("TYPE-ERROR")),
                  kcons(lisp_keyword("DATUM"), kcons(s, L2(lisp_keyword("EXPECTED-TYPE"),
                        L2(S("QUOTE"), L2(S("REAL"), L1(MAKE_FIXNUM(0)))))))));
    V ok = L3(S("AND"), L2(S("REALP"), s), L2(S("PLUSP"), s));
    return L3(S("LET"), L1(L2(s, by)), L4(S("IF"), ok, s, bad));
}

/* A group of FOR clauses joined by AND steps in parallel, as SBCL's LOOP does: each clause
 * gives, for the first iteration and for the later ones, end tests made before the steps,
 * steps (variable, form) done in parallel, end tests made after them and pseudo-steps done
 * in order. The group runs all its clauses' tests, then all their steps at once, ... so a
 * step sees the values the other variables had before it (for x in L and y = 0 then x). */
typedef struct { V tests1, steps, tests2, pseudo; } Phase;   /* each reversed */
static Phase *gfirst, *glater;

static void ph_test1(Phase *ph, V test) { ph->tests1 = kcons(test, ph->tests1); }
static void ph_step(Phase *ph, V var, V form) { ph->steps = kcons(L2(var, form), ph->steps); }
static void ph_test2(Phase *ph, V test) { ph->tests2 = kcons(test, ph->tests2); }
static void ph_pseudo(Phase *ph, V form) { ph->pseudo = kcons(form, ph->pseudo); }

/* the forms of one phase, in order, pushed by push (push_pre or push_step) */
static void ph_emit(Phase *ph, void (*push)(V))
{
    for (V l = append_rev(ph->tests1, NIL); IS_CONS(l); l = CDR(l)) push(when_end(CAR(l)));
    V steps = append_rev(ph->steps, NIL);
    if (IS_CONS(steps) && !IS_CONS(CDR(steps))) {
        push(set_pattern(CAR(CAR(steps)), CAR(CDR(CAR(steps)))));
    } else if (IS_CONS(steps)) {
        /* (let ((g1 form1) ...) (setq var1 g1) ...) */
        V binds = NIL, sets = NIL;
        for (V l = steps; IS_CONS(l); l = CDR(l)) {
            V g = gensym();
            binds = kcons(L2(g, CAR(CDR(CAR(l)))), binds);
            sets = kcons(set_pattern(CAR(CAR(l)), g), sets);
        }
        push(kcons(S("LET"), kcons(append_rev(binds, NIL), append_rev(sets, NIL))));
    }
    for (V l = append_rev(ph->tests2, NIL); IS_CONS(l); l = CDR(l)) push(when_end(CAR(l)));
    for (V l = append_rev(ph->pseudo, NIL); IS_CONS(l); l = CDR(l)) push(CAR(l));
}

static void for_arith(V var)
{
    V from = MAKE_FIXNUM(0), limit = UNBOUND, by = MAKE_FIXNUM(1);
    int down = 0, inclusive = 1;
    while (IS_CONS(cur->clauses)) {
        V k = CAR(cur->clauses);
        if (is_kw(k, "FROM") || is_kw(k, "UPFROM") || is_kw(k, "DOWNFROM")) {
            if (is_kw(k, "DOWNFROM")) down = 1;
            next();
            from = next_form("FROM");
        } else if (is_kw(k, "TO") || is_kw(k, "UPTO") || is_kw(k, "BELOW") || is_kw(k, "DOWNTO")
                   || is_kw(k, "ABOVE")) {
            if (is_kw(k, "DOWNTO") || is_kw(k, "ABOVE")) down = 1;
            inclusive = !(is_kw(k, "BELOW") || is_kw(k, "ABOVE"));
            next();
            limit = next_form("TO");
        } else if (is_kw(k, "BY")) {
            next();
            by = positive_step(next_form("BY"));
        } else {
            break;
        }
    }
    bind(var, from);
    V lim = limit == UNBOUND ? UNBOUND : once(limit);
    V step = once(by);
    ph_step(glater, var, L3(S(down ? "-" : "+"), var, step));
    if (lim != UNBOUND) {
        const char *op = down ? (inclusive ? "<" : "<=") : (inclusive ? ">" : ">=");
        V test = L3(S(op), var, lim);
        ph_test2(gfirst, test);
        ph_test2(glater, test);
    }
}

/* in: the hidden list runs one ahead of the variable; on: a symbol is itself the list */
static void for_list(V pat, int on)
{
    V init = next_form(on ? "ON" : "IN");
    V by = NIL;
    int simple_on = on && IS_SYMBOL(pat) && !NILP(pat);
    V lst = simple_on ? pat : gensym();
    bind(lst, init);
    if (!simple_on) bind_pattern(pat);
    if (peek_kw("BY")) { next(); by = once(next_form("BY")); }
    V adv = NILP(by) ? L2(S("CDR"), lst) : L3(S("FUNCALL"), by, lst);
    if (simple_on) {
        V test = L2(S("ATOM"), pat);
        ph_test2(gfirst, test);
        ph_step(glater, pat, adv);
        ph_test2(glater, test);
        return;
    }
    V endp = on ? L2(S("ATOM"), lst) : L2(S("ENDP"), lst);
    V val = on ? lst : L2(S("CAR"), lst);
    for (int i = 0; i < 2; i++) {
        Phase *ph = i ? glater : gfirst;
        ph_test1(ph, endp);
        ph_step(ph, pat, val);
        ph_pseudo(ph, setq(lst, adv));
    }
}

static void for_across(V pat)
{
    V vec = gensym(), idx = gensym();
    bind(vec, next_form("ACROSS"));
    bind(idx, MAKE_FIXNUM(0));
    bind_pattern(pat);
    /* as IN: the index runs one ahead of the variable */
    V test = L3(S(">="), idx, L2(S("LENGTH"), vec));
    for (int i = 0; i < 2; i++) {
        Phase *ph = i ? glater : gfirst;
        ph_test1(ph, test);
        ph_step(ph, pat, L3(S("AREF"), vec, idx));
        ph_pseudo(ph, setq(idx, L2(S("1+"), idx)));
    }
}

/* for x being the hash-keys of table [using (hash-value v)], and the hash-values form */
static void for_being(V var)
{
    next();                                    /* being */
    if (peek_kw("THE") || peek_kw("EACH")) next();
    V what = next();
    int keys;
    if (is_kw(what, "HASH-KEY") || is_kw(what, "HASH-KEYS")) keys = 1;
    else if (is_kw(what, "HASH-VALUE") || is_kw(what, "HASH-VALUES")) keys = 0;
    else loop_error("only BEING THE HASH-KEYS / HASH-VALUES are supported", what);
    if (!(peek_kw("OF") || peek_kw("IN"))) loop_error("OF expected", cur->clauses);
    next();
    V table = next_form("OF");
    V other = NIL;
    if (peek_kw("USING")) {
        next();
        V u = next();
        if (!IS_CONS(u) || !IS_CONS(CDR(u))) loop_error("bad USING clause", u);
        other = CAR(CDR(u));
    }
    V lst = gensym();
    bind(lst, L2(S("%HASH-TABLE-PAIRS"), table));
    bind_pattern(var);
    if (!NILP(other)) bind_pattern(other);
    /* the next pair is taken after the parallel steps, as SBCL's iterator does */
    V endp = L2(S("ENDP"), lst);
    V pair = L2(S("CAR"), lst);
    V setv = set_pattern(var, L2(S(keys ? "CAR" : "CDR"), pair));
    V seto = NILP(other) ? NIL : set_pattern(other, L2(S(keys ? "CDR" : "CAR"), pair));
    for (int i = 0; i < 2; i++) {
        Phase *ph = i ? glater : gfirst;
        ph_test2(ph, endp);
        ph_pseudo(ph, setv);
        if (!NILP(seto)) ph_pseudo(ph, seto);
        ph_pseudo(ph, setq(lst, L2(S("CDR"), lst)));
    }
}

static void for_clause(void)
{
    Phase first = { NIL, NIL, NIL, NIL }, later = { NIL, NIL, NIL, NIL };
    gfirst = &first;
    glater = &later;
    for (;;) {
        V var = next();
        skip_type();
        if (at_end()) loop_error("FOR without an iteration", var);
        V k = CAR(cur->clauses);
        if (is_kw(k, "IN")) { next(); for_list(var, 0); }
        else if (is_kw(k, "ON")) { next(); for_list(var, 1); }
        else if (is_kw(k, "ACROSS")) { next(); for_across(var); }
        else if (is_kw(k, "BEING")) for_being(var);
        else if (is_kw(k, "=")) {
            next();
            V init = next_form("=");
            bind_pattern(var);
            ph_step(gfirst, var, init);
            if (peek_kw("THEN")) {
                next();
                ph_step(glater, var, next_form("THEN"));
            } else {
                ph_step(glater, var, init);
            }
        } else if (is_kw(k, "FROM") || is_kw(k, "UPFROM") || is_kw(k, "DOWNFROM") ||
                   is_kw(k, "TO") || is_kw(k, "UPTO") || is_kw(k, "BELOW") ||
                   is_kw(k, "DOWNTO") || is_kw(k, "ABOVE") || is_kw(k, "BY")) {
            if (!IS_SYMBOL(var)) loop_error("an arithmetic FOR needs a symbol", var);
            for_arith(var);
        } else {
            loop_error("unknown FOR iteration", k);
        }
        if (peek_kw("AND")) { next(); continue; }
        break;
    }
    ph_emit(&first, push_pre);
    ph_emit(&later, push_step);
    gfirst = glater = NULL;
}

/* ---- accumulation ------------------------------------------------------------------- */

/* an accumulator: #(var kind head tail flag) as a list */
static V find_acc(V var)
{
    for (V l = cur->accs; IS_CONS(l); l = CDR(l))
        if (CAR(CAR(l)) == var) return CAR(l);
    return NIL;
}

static V get_acc(V into, int kind)
{
    int is_default = NILP(into);
    V existing = is_default ? NIL : find_acc(into);
    if (is_default) {
        for (V l = cur->accs; IS_CONS(l); l = CDR(l))
            if (NILP(CAR(CDR(CDR(CDR(CDR(CDR(CAR(l))))))))) existing = CAR(l);
    }
    if (!NILP(existing)) return existing;
    V var = is_default ? gensym() : into;
    V head = NIL, tail = NIL, flag = NIL;
    if (kind == ACC_LIST) {
        head = gensym();
        tail = gensym();
        bind(head, L2(S("LIST"), NIL));
        bind(tail, head);
        if (!is_default) bind(var, NIL);
    } else {
        bind(var, MAKE_FIXNUM(0));
        if (kind == ACC_MAX || kind == ACC_MIN) { flag = gensym(); bind(flag, T); }
    }
    /* (var kind head tail flag into) */
    V acc = kcons(var, kcons(MAKE_FIXNUM(kind), L4(head, tail, flag, into)));
    cur->accs = kcons(acc, cur->accs);
    if (is_default) {
        if (cur->has_result) loop_error("two accumulations without INTO", cur->whole);
        cur->has_result = 1;
        cur->result = kind == ACC_LIST ? L2(S("CDR"), head) : var;
    }
    return acc;
}

/* the form of an accumulation clause whose keyword was just read */
static V accumulate(V kw, V form, V it)
{
    const char *k = STR(SYM(kw)->name)->data;
    if (it != UNBOUND && is_kw(form, "IT")) form = it;
    V into = NIL;
    if (peek_kw("INTO")) { next(); into = next(); if (!IS_SYMBOL(into)) loop_error("INTO needs a symbol", into); }
    skip_type();
    int kind;
    const char *how = NULL;
    if (!strncmp(k, "COLLECT", 7)) { kind = ACC_LIST; how = "COLLECT"; }
    else if (!strncmp(k, "APPEND", 6)) { kind = ACC_LIST; how = "APPEND"; }
    else if (!strncmp(k, "NCONC", 5)) { kind = ACC_LIST; how = "NCONC"; }
    else if (!strncmp(k, "SUM", 3)) kind = ACC_SUM;
    else if (!strncmp(k, "COUNT", 5)) kind = ACC_COUNT;
    else if (!strncmp(k, "MAXIMIZE", 8)) kind = ACC_MAX;
    else kind = ACC_MIN;
    V acc = get_acc(into, kind);
    V var = CAR(acc), head = CAR(CDR(CDR(acc))), tail = CAR(CDR(CDR(CDR(acc))));
    V flag = CAR(CDR(CDR(CDR(CDR(acc)))));
    switch (kind) {
    case ACC_LIST: {
        V attach;
        if (!strcmp(how, "COLLECT"))
            attach = setq(tail, L3(S("SETF"), L2(S("CDR"), tail), L2(S("LIST"), form)));
        else
            attach = setq(tail, L3(S(!strcmp(how, "APPEND") ? "%LOOP-APPEND-TAIL" : "%LOOP-NCONC-TAIL"),
                                   tail, form));
        if (NILP(into)) return attach;
        return L3(S("PROGN"), attach, setq(var, L2(S("CDR"), head)));
    }
    case ACC_SUM: return setq(var, L3(S("+"), var, form));
    case ACC_COUNT: return L3(S("WHEN"), form, setq(var, L2(S("1+"), var)));
    default: {
        V g = gensym();
        V better = L3(S(kind == ACC_MAX ? ">" : "<"), g, var);
        return L3(S("LET"), L1(L2(g, form)),
                  L3(S("WHEN"), L3(S("OR"), flag, better),
                     kcons(S("SETQ"), kcons(var, kcons(g, L2(flag, NIL))))));
    }
    }
}

static int is_accumulate_kw(V x)
{
    static const char *const names[] = { "COLLECT", "COLLECTING", "APPEND", "APPENDING", "NCONC",
        "NCONCING", "SUM", "SUMMING", "COUNT", "COUNTING", "MAXIMIZE", "MAXIMIZING", "MINIMIZE",
        "MINIMIZING", NULL };
    for (int i = 0; names[i]; i++) if (is_kw(x, names[i])) return 1;
    return 0;
}

/* ---- main clauses ------------------------------------------------------------------- */

static V compound_forms(void)
{
    V forms = NIL;
    while (IS_CONS(cur->clauses) && IS_CONS(CAR(cur->clauses))) forms = kcons(next(), forms);
    return forms;   /* reversed */
}

static V selectable_clause(V it);

/* clause {and clause}* as one form */
static V clause_group(V it)
{
    V forms = L1(selectable_clause(it));
    while (peek_kw("AND")) { next(); forms = kcons(selectable_clause(it), forms); }
    return kcons(S("PROGN"), append_rev(forms, NIL));
}

static V conditional(V kw)
{
    V test = next_form(STR(SYM(kw)->name)->data);
    if (is_kw(kw, "UNLESS")) test = L2(S("NOT"), test);
    V it = gensym();
    V then = clause_group(it), otherwise = NIL;
    if (peek_kw("ELSE")) { next(); otherwise = clause_group(it); }
    if (peek_kw("END")) next();
    return L3(S("LET"), L1(L2(it, test)), L4(S("IF"), it, then, otherwise));
}

static V selectable_clause(V it)
{
    V kw = next();
    if (is_accumulate_kw(kw)) return accumulate(kw, next_form(STR(SYM(kw)->name)->data), it);
    if (is_kw(kw, "DO") || is_kw(kw, "DOING")) {
        V forms = compound_forms();
        if (NILP(forms)) loop_error("DO needs a compound form", cur->clauses);
        return kcons(S("PROGN"), append_rev(forms, NIL));
    }
    if (is_kw(kw, "RETURN")) {
        V f = next_form("RETURN");
        if (it != UNBOUND && is_kw(f, "IT")) f = it;
        return L3(S("RETURN-FROM"), cur->name, f);
    }
    if (is_kw(kw, "WHEN") || is_kw(kw, "IF") || is_kw(kw, "UNLESS")) return conditional(kw);
    loop_error("unknown clause", kw);
}

static void main_clause(V kw)
{
    if (is_kw(kw, "WHILE") || is_kw(kw, "UNTIL")) {
        next();
        V f = next_form("WHILE");
        push_body(L3(S(is_kw(kw, "WHILE") ? "UNLESS" : "WHEN"), f, go_end()));
    } else if (is_kw(kw, "ALWAYS") || is_kw(kw, "NEVER")) {
        next();
        V f = next_form("ALWAYS");
        push_body(L3(S(is_kw(kw, "ALWAYS") ? "UNLESS" : "WHEN"), f,
                     L3(S("RETURN-FROM"), cur->name, NIL)));
        if (!cur->has_result) { cur->has_result = 1; cur->result = T; }
    } else if (is_kw(kw, "THEREIS")) {
        next();
        V g = gensym();
        V f = next_form("THEREIS");
        push_body(L3(S("LET"), L1(L2(g, f)), L3(S("WHEN"), g, L3(S("RETURN-FROM"), cur->name, g))));
    } else if (is_kw(kw, "INITIALLY")) {
        next();
        V forms = nreverse(compound_forms());
        for (V l = forms; IS_CONS(l); l = CDR(l)) cur->prologue = kcons(CAR(l), cur->prologue);
    } else if (is_kw(kw, "FINALLY")) {
        next();
        V forms = nreverse(compound_forms());
        for (V l = forms; IS_CONS(l); l = CDR(l)) cur->finally = kcons(CAR(l), cur->finally);
    } else {
        push_body(selectable_clause(UNBOUND));
    }
}

static void with_clause(void)
{
    for (;;) {
        V var = next();
        skip_type();
        V init = NIL;
        if (peek_kw("=")) { next(); init = next_form("="); }
        if (IS_SYMBOL(var)) {
            bind(var, init);
        } else if (IS_CONS(var)) {
            V g = gensym(), forms = NIL;
            bind(g, init);
            assign_pattern(var, g, &forms);
            /* bind each part in order: (a (car g)) ... */
            for (V l = nreverse(forms); IS_CONS(l); l = CDR(l)) {
                V f = CAR(l);   /* (setq var path) */
                bind(CAR(CDR(f)), CAR(CDR(CDR(f))));
            }
        } else {
            loop_error("WITH needs a variable", var);
        }
        if (peek_kw("AND")) { next(); continue; }
        break;
    }
}

static V expand(V form)
{
    Loop st;
    memset(&st, 0, sizeof st);
    st.name = NIL; st.bindings = NIL; st.prologue = NIL; st.pre = NIL; st.body = NIL;
    st.step = NIL; st.finally = NIL; st.accs = NIL; st.result = NIL; st.whole = form;
    st.clauses = CDR(form);
    cur = &st;
    if (lisp_list_length(form) < 0) loop_error("the form is not a proper list", form);
    /* the simple loop: only compound forms */
    if (IS_CONS(st.clauses) && IS_CONS(CAR(st.clauses))) {
        for (V l = st.clauses; IS_CONS(l); l = CDR(l))
            if (!IS_CONS(CAR(l))) loop_error("a simple LOOP takes only compound forms", CAR(l));
        V top = gensym();
        V body = append_rev(append_rev(st.clauses, NIL), L1(L2(S("GO"), top)));
        return L3(S("BLOCK"), NIL, kcons(S("TAGBODY"), kcons(top, body)));
    }
    st.end_tag = S("%LOOP-END");
    if (peek_kw("NAMED")) { next(); st.name = next(); }
    while (!at_end()) {
        V kw = CAR(st.clauses);
        if (!IS_SYMBOL(kw)) loop_error("a clause must start with a loop keyword", kw);
        if (is_kw(kw, "FOR") || is_kw(kw, "AS")) { next(); for_clause(); }
        else if (is_kw(kw, "WITH")) { next(); with_clause(); }
        else if (is_kw(kw, "REPEAT")) {
            next();
            V n = gensym();
            bind(n, next_form("REPEAT"));
            V f = L4(S("IF"), L3(S("<="), n, MAKE_FIXNUM(0)), go_end(), setq(n, L2(S("1-"), n)));
            push_pre(f);
            push_step(f);
        } else {
            main_clause(kw);
        }
    }
    V next_tag = gensym();
    /* (tagbody prologue... pre... next body... step... (go next) end finally...
     *          (return-from name result)) */
    V tail = L1(L3(S("RETURN-FROM"), st.name, st.result));
    tail = append_rev(st.finally, tail);
    tail = kcons(st.end_tag, tail);
    tail = kcons(L2(S("GO"), next_tag), tail);
    tail = append_rev(st.step, tail);
    tail = append_rev(st.body, tail);
    tail = kcons(next_tag, tail);
    tail = append_rev(st.pre, tail);
    tail = append_rev(st.prologue, tail);
    V tb = kcons(S("TAGBODY"), tail);
    V binds = append_rev(st.bindings, NIL);
    return L3(S("BLOCK"), st.name, L3(S("LET*"), binds, tb));
}

/* An expansion never runs Lisp code that could expand another LOOP, so `keep` and `cur`
 * need no saving; after an error they are simply reset by the next expansion. */
static V expand_loop_macro(int argc, V *argv)
{
    (void)argc;
    keep = NIL;
    GC_PROTECT(keep);
    V r = expand(argv[0]);
    GC_UNPROTECT(1);
    keep = NIL;
    cur = NULL;
    return r;
}

static V expand_loop_finish(int argc, V *argv)
{
    (void)argc; (void)argv;
    return lisp_list(2, S("GO"), S("%LOOP-END"));
}

/* for append: copy LIST onto TAIL's cdr; the new last cell */
DEFUN("%LOOP-APPEND-TAIL", loop_append_tail, 2, 2, "(tail list)",
      "LOOP's APPEND: attach a copy of LIST after the cell TAIL and return the new last cell.")
{
    (void)argc;
    V tail = argv[0];
    size_t polls = 0;
    for (V l = argv[1]; IS_CONS(l); l = CDR(l)) {
        if ((++polls & 0xffff) == 0 && lisp_interrupted) lisp_check_interrupt();
        V c = lisp_cons(CAR(l), NIL);
        CDR(tail) = c;
        tail = c;
    }
    if (!NILP(argv[1]) && !IS_CONS(argv[1])) lisp_type_error("LOOP", "APPEND", argv[1], "LIST");
    return tail;
}

DEFUN("%LOOP-NCONC-TAIL", loop_nconc_tail, 2, 2, "(tail list)",
      "LOOP's NCONC: attach LIST itself after the cell TAIL and return the new last cell.")
{
    (void)argc;
    V tail = argv[0];
    if (NILP(argv[1])) return tail;
    if (!IS_CONS(argv[1])) lisp_type_error("LOOP", "NCONC", argv[1], "LIST");
    CDR(tail) = argv[1];
    V l = argv[1];
    size_t polls = 0;
    while (IS_CONS(CDR(l))) {
        l = CDR(l);
        if ((++polls & 0xffff) == 0 && lisp_interrupted) lisp_check_interrupt();
    }
    return l;
}

void init_loop(void)
{
    keep = NIL;
    lisp_define_macro("LOOP", expand_loop_macro, "(&rest clauses)",
                      "Iterate: the simple loop of compound forms, or the extended loop of FOR, "
                      "WITH, REPEAT, WHILE, UNTIL, collecting, summing, conditional, INITIALLY, "
                      "FINALLY and RETURN clauses.");
    lisp_define_macro("LOOP-FINISH", expand_loop_finish, "()",
                      "Inside a LOOP, end the iteration now: run the FINALLY clauses and return "
                      "the result.");
    REGISTER(loop_append_tail);
    REGISTER(loop_nconc_tail);
}
