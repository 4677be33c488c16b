/* defun.c — what DEFUN and REGISTER need at run time (lisp.h "Builtin definition"):
 * registration, which checks a builtin's arglist against its argument counts and derives
 * its keyword names from the &key part; keyword parsing by those names; and the cleanup
 * stack, through which C memory held by a builtin is freed on return and when a non-local
 * exit passes it. */
#include "core.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* ---- arglists ------------------------------------------------------------------------- */

/* A cursor over an arglist string: atoms, "(" and ")". */
typedef struct { const char *s; } Lex;

static void skip_space(Lex *lx) { while (isspace((unsigned char)*lx->s)) lx->s++; }

/* The next atom's extent, or 0 at "(", ")" or the end. */
static size_t atom_len(const Lex *lx)
{
    size_t n = 0;
    while (lx->s[n] && !isspace((unsigned char)lx->s[n]) && lx->s[n] != '(' && lx->s[n] != ')')
        n++;
    return n;
}

/* Skips one element (an atom or a balanced list); 0 when there is none or it is unbalanced. */
static int skip_element(Lex *lx)
{
    skip_space(lx);
    if (*lx->s == '(') {
        lx->s++;
        for (;;) {
            skip_space(lx);
            if (*lx->s == ')') { lx->s++; return 1; }
            if (!skip_element(lx)) return 0;
        }
    }
    size_t n = atom_len(lx);
    lx->s += n;
    return n > 0;
}

/* The name an &key element declares: name, (name default [svar]) or ((:kw var) default):
 * sets *at and *len to it (without a keyword's colon); 0 when the element is malformed. */
static int key_name(Lex *lx, const char **at, size_t *len)
{
    skip_space(lx);
    if (*lx->s != '(') {
        *at = lx->s;
        *len = atom_len(lx);
        lx->s += *len;
        return *len > 0;
    }
    const char *open = lx->s;
    lx->s++;
    skip_space(lx);
    if (*lx->s == '(') {                     /* ((:kw var) ...) */
        lx->s++;
        skip_space(lx);
        *at = lx->s;
        *len = atom_len(lx);
        if (*len == 0) return 0;
        if (**at == ':') (*at)++, (*len)--;
    } else {                                 /* (name ...) */
        *at = lx->s;
        *len = atom_len(lx);
    }
    lx->s = open;
    return *len > 0 && skip_element(lx);
}

static int is_word(const char *at, size_t len, const char *word)
{
    return strlen(word) == len && strncmp(at, word, len) == 0;
}

int lisp_arglist_parse(const char *arglist, int *min, int *max, int *nkeys,
                       const char ***keys, const char **why)
{
    enum { REQ, OPT, REST, KEY, AUX } mode = REQ;
    int req = 0, opt = 0, rest = 0, nk = -1, after_rest = 0;
    const char *names[64];
    size_t lens[64];
    *keys = NULL;
    *nkeys = -1;
    Lex lx = { arglist ? arglist : "" };
    skip_space(&lx);
    if (*lx.s != '(') { *why = "it is not a list"; return -1; }
    lx.s++;
    for (;;) {
        skip_space(&lx);
        if (*lx.s == ')') { lx.s++; break; }
        if (!*lx.s) { *why = "a parenthesis is missing"; return -1; }
        size_t n = *lx.s == '(' ? 0 : atom_len(&lx);
        const char *w = lx.s;
        if (n > 0 && *w == '&') {
            lx.s += n;
            if (is_word(w, n, "&optional") && mode == REQ) mode = OPT;
            else if ((is_word(w, n, "&rest") || is_word(w, n, "&body")) && mode < REST)
                mode = REST, rest = 1, after_rest = 0;
            else if (is_word(w, n, "&key") && mode < KEY) mode = KEY, rest = 1, nk = 0;
            else if (is_word(w, n, "&aux") && mode < AUX) mode = AUX;
            else { *why = "a lambda-list keyword is unknown or out of place"; return -1; }
            continue;
        }
        if (mode == KEY) {
            const char *at;
            size_t len;
            if (!key_name(&lx, &at, &len)) { *why = "a &key parameter is malformed"; return -1; }
            if (nk == 64) { *why = "it has more than 64 keywords"; return -1; }
            for (int i = 0; i < nk; i++)
                if (lens[i] == len && strncasecmp(names[i], at, len) == 0) {
                    *why = "a keyword is named twice";
                    return -1;
                }
            names[nk] = at;
            lens[nk++] = len;
            continue;
        }
        int optional = n > 1 && *w == '[' && w[n - 1] == ']';   /* "(key table [default] v)" */
        if (n > 0) lx.s += n;
        else if (!skip_element(&lx)) { *why = "a parameter is malformed"; return -1; }
        if (mode == REST && ++after_rest > 1) { *why = "&rest names more than one variable"; return -1; }
        if (mode == REQ && !optional) req++;
        else if (mode == REQ || mode == OPT) opt++;
    }
    skip_space(&lx);
    if (*lx.s) { *why = "text follows the list"; return -1; }
    *min = req;
    *max = rest ? -1 : req + opt;
    if (nk < 0) return 0;
    size_t bytes = sizeof(char *) * (size_t)(nk + 1);
    for (int i = 0; i < nk; i++) bytes += lens[i] + 1;
    char *block = malloc(bytes);
    if (!block) { *why = "out of memory"; return -1; }
    const char **k = (const char **)(void *)block;
    char *at = block + sizeof(char *) * (size_t)(nk + 1);
    for (int i = 0; i < nk; i++) {
        for (size_t j = 0; j < lens[i]; j++) at[j] = (char)toupper((unsigned char)names[i][j]);
        at[lens[i]] = 0;
        k[i] = at;
        at += lens[i] + 1;
    }
    k[nk] = NULL;
    *keys = k;
    *nkeys = nk;
    return 0;
}

_Noreturn void lisp_builtin_defect(const char *name, const char *what, const char *why)
{
    fprintf(stderr, "dessin: internal error: the builtin %s %s: %s\n", name, what, why);
    fflush(stderr);
    abort();
}

void lisp_register(struct BuiltinSpec *spec)
{
    if (!spec->keys && spec->nkeys < 0) {   /* the first registration of this spec */
        int min, max, nkeys;
        const char **keys, *why = NULL;
        if (lisp_arglist_parse(spec->arglist, &min, &max, &nkeys, &keys, &why) != 0)
            lisp_builtin_defect(spec->name, "has an arglist that cannot be parsed", why);
        if (min != spec->min || max != spec->max) {
            char msg[160];
            snprintf(msg, sizeof msg, "the arglist takes %d to %d arguments, the definition %d to %d",
                     min, max, spec->min, spec->max);
            free(keys);
            lisp_builtin_defect(spec->name, "disagrees with its arglist", msg);
        }
        spec->nkeys = nkeys;
        spec->keys = keys;
    }
    V sym = lisp_intern(spec->name);
    GC_PROTECT(sym);
    V fn = lisp_make_builtin(spec->name, spec->fn, spec->min, spec->max, spec->arglist,
                             spec->doc, spec->flags);
    SYM(sym)->function = fn;
    SYM(sym)->h.flags &= (uint16_t)~SYM_MACRO;
    GC_UNPROTECT(1);
}

/* ---- keyword arguments ---------------------------------------------------------------- */

static void match_keys(const char *fn, int argc, V *argv, int start, const char *const *names,
                       int n, V *out)
{
    for (int j = 0; j < n; j++) out[j] = UNBOUND;
    if ((argc - start) % 2 != 0)
        lisp_error("PROGRAM-ERROR", "%s: odd number of keyword arguments", fn);
    for (int i = start; i < argc; i += 2) {
        V k = argv[i];
        int found = 0;
        if (IS_SYMBOL(k) && (SYM(k)->h.flags & SYM_KEYWORD)) {
            const char *kn = STR(SYM(k)->name)->data;
            for (int j = 0; j < n; j++)
                if (strcmp(kn, names[j]) == 0) {
                    if (out[j] == UNBOUND) out[j] = argv[i + 1];
                    found = 1;
                    break;
                }
        }
        if (!found) {
            V s = lisp_print_to_string(k, 1);
            lisp_error("PROGRAM-ERROR", "%s: unknown keyword argument %s", fn, STR(s)->data);
        }
    }
}

void lisp_keys_n(const struct BuiltinSpec *self, int argc, V *argv, int start, V *out,
                 size_t nout)
{
    if (self->nkeys < 0)
        lisp_builtin_defect(self->name, "parses keyword arguments", "its arglist has no &key");
    if (nout != (size_t)self->nkeys) {
        char msg[120];
        snprintf(msg, sizeof msg, "%zu slots for the %d keywords of its arglist", nout, self->nkeys);
        lisp_builtin_defect(self->name, "parses keyword arguments", msg);
    }
    match_keys(self->name, argc, argv, start, self->keys, self->nkeys, out);
}

/* ---- the cleanup stack ---------------------------------------------------------------- */

typedef struct { CleanupFn fn; void *data; } Cleanup;
static Cleanup *cleanups;
static size_t cleanup_cap;
size_t lisp_cleanup_top;
unsigned long lisp_cleanups_run;

void *lisp_cleanup_push(CleanupFn fn, void *data)
{
    if (lisp_cleanup_top == cleanup_cap) {
        size_t cap = cleanup_cap ? cleanup_cap * 2 : 64;
        Cleanup *c = realloc(cleanups, cap * sizeof *c);
        if (!c) {
            fn(data);
            lisp_error("STORAGE-CONDITION", "out of memory");
        }
        cleanups = c;
        cleanup_cap = cap;
    }
    cleanups[lisp_cleanup_top++] = (Cleanup){ fn, data };
    return data;
}

static void free_block(void *p) { free(p); }

void *lisp_cleanup_alloc(size_t bytes, const char *fn)
{
    void *p = calloc(1, bytes ? bytes : 1);
    if (!p) lisp_error("STORAGE-CONDITION", "%s: out of memory", fn);
    return lisp_cleanup_push(free_block, p);
}

/* Drops the emptied entries at the top (an entry released out of order stays as a hole, so
 * the depths the exit frames saved keep meaning the same entries). */
static void trim(void)
{
    while (lisp_cleanup_top > 0 && !cleanups[lisp_cleanup_top - 1].fn) lisp_cleanup_top--;
}

static Cleanup *find(void *data)
{
    for (size_t i = lisp_cleanup_top; i-- > 0;)
        if (cleanups[i].fn && cleanups[i].data == data) return &cleanups[i];
    return NULL;
}

static void strbuf_release(void *p)
{
    sb_free(p);
    free(p);
}

StrBuf *lisp_cleanup_strbuf(const char *fn)
{
    StrBuf *b = malloc(sizeof *b);
    if (!b) lisp_error("STORAGE-CONDITION", "%s: out of memory", fn);
    sb_init(b);
    return lisp_cleanup_push(strbuf_release, b);
}

void *lisp_cleanup_realloc(void *data, size_t bytes, const char *fn)
{
    Cleanup *c = data ? find(data) : NULL;
    void *p = realloc(data, bytes ? bytes : 1);
    if (!p) lisp_error("STORAGE-CONDITION", "%s: out of memory", fn);
    if (c) c->data = p;
    else lisp_cleanup_push(free_block, p);
    return p;
}

void lisp_cleanup_done(void *data)
{
    Cleanup *c = find(data);
    if (!c) return;
    Cleanup run = *c;
    c->fn = NULL;
    trim();
    run.fn(run.data);
    lisp_cleanups_run++;
}

void *lisp_cleanup_keep(void *data)
{
    Cleanup *c = find(data);
    if (c) { c->fn = NULL; trim(); }
    return data;
}

void lisp_cleanup_unwind(size_t depth)
{
    while (lisp_cleanup_top > depth) {
        Cleanup c = cleanups[--lisp_cleanup_top];
        if (c.fn) { c.fn(c.data); lisp_cleanups_run++; }
    }
}
