/* help.c — self-help: help, describe, apropos, apropos-list, lisp-implementation-type and
 * -version, the reference of `dessin --doc`, and the names the REPL completes.
 *
 * The library's functions are known before their file is loaded: the first time a name is
 * wanted, every .lisp file of the library folder is scanned as text (not read by the
 * Lisp reader, so nothing is interned and nothing runs) for its top-level defun, defmacro,
 * defvar, defparameter and defconstant forms, keeping each name, argument list and
 * docstring. The scan follows the files as they are now, so it never falls out of date. */
#include "lisp/core.h"
#include "lisp/eval.h"
#include "lisp/builtins.h"
#include "lisp/help.h"
#include <ctype.h>
#include <dirent.h>
#include <stdlib.h>
#include <string.h>

#ifndef DESSIN_VERSION
#define DESSIN_VERSION "0.1"
#endif


/* ---- the library's index ---- */
typedef struct {
    char *name;       /* upper case, as the symbol's name */
    char *kind;       /* "function", "macro", "variable" */
    char *arglist;    /* "(x &key y)" in lower case; "" for a variable */
    char *doc;        /* NULL when none */
    char *file;       /* "body" for body.lisp */
} Entry;
static Entry *entries;
static int nentries, entries_cap, scanned;

static char *dup_n(const char *s, size_t n)
{
    char *d = malloc(n + 1);
    if (!d) return NULL;
    memcpy(d, s, n);
    d[n] = 0;
    return d;
}

/* Skips blanks and comments from p; returns where the next token starts. */
static const char *skip_blank(const char *p, const char *e)
{
    for (;;) {
        while (p < e && isspace((unsigned char)*p)) p++;
        if (p < e && *p == ';') { while (p < e && *p != '\n') p++; continue; }
        if (p + 1 < e && p[0] == '#' && p[1] == '|') {
            p += 2;
            while (p + 1 < e && !(p[0] == '|' && p[1] == '#')) p++;
            p = p + 2 < e ? p + 2 : e;
            continue;
        }
        return p;
    }
}

/* Skips one string starting at its opening quote. */
static const char *skip_string(const char *p, const char *e)
{
    for (p++; p < e && *p != '"'; p++)
        if (*p == '\\' && p + 1 < e) p++;
    return p < e ? p + 1 : e;
}

static int delimiter(char c) { return isspace((unsigned char)c) || c == '(' || c == ')' || c == '"' || c == ';'; }

/* Skips one expression (a list, string, character, symbol or number) from p. */
static const char *skip_sexp(const char *p, const char *e)
{
    p = skip_blank(p, e);
    if (p >= e) return e;
    if (*p == '\'' || *p == '`' || *p == ',') {
        p++;
        if (p < e && *p == '@') p++;
        return skip_sexp(p, e);
    }
    if (*p == '"') return skip_string(p, e);
    if (*p == '(') {
        int depth = 0;
        while (p < e) {
            char c = *p;
            if (c == '"') { p = skip_string(p, e); continue; }
            if (c == ';' || (c == '#' && p + 1 < e && p[1] == '|')) { p = skip_blank(p, e); continue; }
            if (c == '#' && p + 2 < e && p[1] == '\\') { p += 3; while (p < e && !delimiter(*p)) p++; continue; }
            if (c == '|') { for (p++; p < e && *p != '|'; p++) {} p = p < e ? p + 1 : e; continue; }
            p++;
            if (c == '(') depth++;
            else if (c == ')' && --depth == 0) return p;
        }
        return e;
    }
    if (*p == ')') return p + 1;
    if (*p == '#' && p + 2 < e && p[1] == '\\') { p += 3; while (p < e && !delimiter(*p)) p++; return p; }
    if (*p == '#' && p + 1 < e && (p[1] == '\'' || p[1] == '(')) return skip_sexp(p + 1, e);
    while (p < e && !delimiter(*p)) p++;
    return p;
}

/* The text of a docstring, its escapes undone. */
static char *string_text(const char *p, const char *e)
{
    const char *end = skip_string(p, e);
    char *d = malloc((size_t)(end - p) + 1);
    if (!d) return NULL;
    size_t n = 0;
    for (const char *q = p + 1; q < end - 1; q++) {
        if (*q == '\\' && q + 1 < end - 1) q++;
        d[n++] = *q;
    }
    d[n] = 0;
    return d;
}

/* An argument list on one line, in lower case, its blanks squeezed. */
static char *arglist_text(const char *p, const char *e)
{
    char *d = malloc((size_t)(e - p) + 1);
    if (!d) return NULL;
    size_t n = 0;
    int blank = 0;
    for (const char *q = p; q < e; q++) {
        if (isspace((unsigned char)*q)) { blank = 1; continue; }
        if (blank && n && d[n - 1] != '(' && *q != ')') d[n++] = ' ';
        blank = 0;
        d[n++] = (char)tolower((unsigned char)*q);
    }
    d[n] = 0;
    return d;
}

static void add_entry(const char *name, size_t nlen, const char *kind, char *arglist, char *doc, const char *file)
{
    if (nentries == entries_cap) {
        int cap = entries_cap ? entries_cap * 2 : 128;
        Entry *n = realloc(entries, (size_t)cap * sizeof *n);
        if (!n) { free(arglist); free(doc); return; }
        entries = n;
        entries_cap = cap;
    }
    char *nm = dup_n(name, nlen);
    char *fl = dup_n(file, strlen(file));
    if (!nm || !fl) { free(nm); free(fl); free(arglist); free(doc); return; }
    for (char *c = nm; *c; c++) *c = (char)toupper((unsigned char)*c);
    entries[nentries++] = (Entry){ nm, (char *)kind, arglist ? arglist : dup_n("", 0), doc, fl };
}

static int word_is(const char *p, const char *e, const char *w)
{
    size_t n = strlen(w);
    if ((size_t)(e - p) <= n) return 0;
    for (size_t i = 0; i < n; i++)
        if (tolower((unsigned char)p[i]) != w[i]) return 0;
    return delimiter(p[n]);
}

static void scan_text(const char *text, size_t len, const char *file)
{
    const char *p = text, *e = text + len;
    for (;;) {
        p = skip_blank(p, e);
        if (p >= e) return;
        if (*p != '(') { p = skip_sexp(p, e); continue; }
        const char *form_end = skip_sexp(p, e);
        const char *q = skip_blank(p + 1, form_end);
        const char *kind = NULL;
        int fn = 0;
        if (word_is(q, form_end, "defun")) { kind = "function"; fn = 1; q += 5; }
        else if (word_is(q, form_end, "defmacro")) { kind = "macro"; fn = 1; q += 8; }
        else if (word_is(q, form_end, "defvar")) { kind = "variable"; q += 6; }
        else if (word_is(q, form_end, "defparameter")) { kind = "variable"; q += 12; }
        else if (word_is(q, form_end, "defconstant")) { kind = "variable"; q += 11; }
        if (kind) {
            const char *n0 = skip_blank(q, form_end), *n1 = n0;
            while (n1 < form_end && !delimiter(*n1)) n1++;
            q = n1;
            char *args = NULL, *doc = NULL;
            if (fn) {
                const char *a0 = skip_blank(q, form_end), *a1 = skip_sexp(a0, form_end);
                args = arglist_text(a0, a1);
                q = a1;
            } else {
                q = skip_sexp(q, form_end);     /* the initial value */
            }
            const char *d = skip_blank(q, form_end);
            /* a function's docstring is a string followed by more body; a variable's the
             * third element */
            if (d < form_end && *d == '"') {
                const char *after = skip_blank(skip_string(d, form_end), form_end);
                if (!fn || (after < form_end && *after != ')')) doc = string_text(d, form_end);
            }
            if (n1 > n0) add_entry(n0, (size_t)(n1 - n0), kind, args, doc, file);
            else { free(args); free(doc); }
        }
        p = form_end;
    }
}

static int cmp_cstr(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

static void scan_library(void)
{
    if (scanned) return;
    scanned = 1;
    const char *dir = lisp_library_dir();
    DIR *d = dir ? opendir(dir) : NULL;
    if (!d) return;
    /* in name order, so that a name defined twice is found in the same file each time */
    char **names = NULL;
    int n = 0, cap = 0;
    struct dirent *de;
    while ((de = readdir(d))) {
        size_t k = strlen(de->d_name);
        if (k < 6 || strcmp(de->d_name + k - 5, ".lisp")) continue;
        if (n == cap) {
            cap = cap ? cap * 2 : 16;
            char **nn = realloc(names, (size_t)cap * sizeof *nn);
            if (!nn) break;
            names = nn;
        }
        if (!(names[n] = dup_n(de->d_name, k))) break;
        n++;
    }
    closedir(d);
    if (n) qsort(names, (size_t)n, sizeof *names, cmp_cstr);
    for (int i = 0; i < n; i++) {
        StrBuf path;
        sb_init(&path);
        sb_printf(&path, "%s/%s", dir, names[i]);
        FILE *f = fopen(path.data, "rb");
        sb_free(&path);
        if (f) {
            StrBuf text;
            sb_init(&text);
            char buf[8192];
            size_t k;
            while ((k = fread(buf, 1, sizeof buf, f)) > 0) sb_write(&text, buf, k);
            fclose(f);
            names[i][strlen(names[i]) - 5] = 0;
            scan_text(text.data ? text.data : "", text.len, names[i]);
            sb_free(&text);
        }
        free(names[i]);
    }
    free(names);
}

static const Entry *index_find(const char *upname)
{
    scan_library();
    for (int i = 0; i < nentries; i++)
        if (!strcmp(entries[i].name, upname)) return &entries[i];
    return NULL;
}

/* ---- names ---- */
typedef struct { const char *name; size_t len; V found; } FindCtx;
static void find_one(V sym, void *ctx)
{
    FindCtx *f = ctx;
    String *s = STR(SYM(sym)->name);
    if (s->len == f->len && !memcmp(s->data, f->name, f->len)) f->found = sym;
}

/* The interned symbol named NAME (upper case), or NIL when there is none; nothing is interned. */
static V find_symbol(const char *name)
{
    FindCtx f = { name, strlen(name), NIL };
    symbols_each(find_one, &f);
    return f.found;
}

static int is_documented(V sym)
{
    return SYM(sym)->function != UNBOUND || SYM(sym)->value != UNBOUND || eval_special_form_p(sym);
}


typedef struct { const char *prefix; size_t n; void (*add)(void *, const char *); void *ctx; } CompCtx;
static int prefix_of(const char *prefix, size_t n, const char *name)
{
    for (size_t i = 0; i < n; i++)
        if (!name[i] || toupper((unsigned char)prefix[i]) != (unsigned char)name[i]) return 0;
    return 1;
}
static void complete_one(V sym, void *ctx)
{
    CompCtx *c = ctx;
    const char *nm = STR(SYM(sym)->name)->data;
    if (nm[0] == '%' && !(c->n && c->prefix[0] == '%')) return;
    if (!is_documented(sym) || !prefix_of(c->prefix, c->n, nm)) return;
    c->add(c->ctx, nm);
}

/* Calls ADD with the upper-case name of every symbol that starts with PREFIX (any case) and
 * names a function, macro, special operator or variable, the library's not yet loaded too.
 * A name may come twice (loaded and in the index); the caller merges. Names starting with
 * % (internals) only when the prefix does. */
void help_complete(const char *prefix, size_t n, void (*add)(void *ctx, const char *name), void *ctx)
{
    CompCtx c = { prefix, n, add, ctx };
    symbols_each(complete_one, &c);
    scan_library();
    for (int i = 0; i < nentries; i++)
        if (prefix_of(prefix, n, entries[i].name) && (entries[i].name[0] != '%' || (n && prefix[0] == '%')))
            add(ctx, entries[i].name);
}

/* ---- help ---- */
static void out_str(V out, const char *s) { lisp_stream_write(out, s, strlen(s)); }

static void describe_entry(StrBuf *b, const Entry *e)
{
    if (e->arglist[0]) {
        sb_putc(b, '(');
        for (const char *p = e->name; *p; p++) sb_putc(b, (char)tolower((unsigned char)*p));
        if (e->arglist[0] == '(' && e->arglist[1] != ')') { sb_putc(b, ' '); sb_puts(b, e->arglist + 1); }
        else sb_putc(b, ')');
        if (!strcmp(e->kind, "macro")) sb_puts(b, "   [macro]");
    } else {
        sb_puts(b, e->name);
        sb_puts(b, "   [variable]");
    }
    sb_putc(b, '\n');
    if (e->doc) { sb_puts(b, "  "); sb_puts(b, e->doc); sb_putc(b, '\n'); }
    else sb_puts(b, "  (no documentation)\n");
    sb_printf(b, "  in the library's %s.lisp, not loaded yet: (require \"%s\") loads it\n", e->file, e->file);
}

/* Prints what is known of NAME (upper case) to OUT; 0 when nothing is. */
static int help_name(V out, V sym, const char *name)
{
    int told = 0;
    StrBuf b;
    sb_init(&b);
    if (!NILP(sym) && SYM(sym)->function != UNBOUND) {
        builtins_describe_function(out, sym);
        told = 1;
    } else if (!NILP(sym) && eval_special_form_p(sym)) {
        sb_printf(&b, "%s is a special operator.\n", name);
        told = 1;
    } else {
        const Entry *e = index_find(name);
        if (e && strcmp(e->kind, "variable")) { describe_entry(&b, e); told = 1; }
    }
    if (!NILP(sym) && SYM(sym)->value != UNBOUND && (SYM(sym)->h.flags & SYM_SPECIAL)) {
        if (IS_STRING(SYM(sym)->doc_var)) sb_printf(&b, "%s is a variable:\n  %s\n", name, STR(SYM(sym)->doc_var)->data);
        else sb_printf(&b, "%s is a variable.\n", name);
        told = 1;
    } else if (NILP(sym) || SYM(sym)->value == UNBOUND) {
        const Entry *e = index_find(name);
        if (e && !strcmp(e->kind, "variable")) { describe_entry(&b, e); told = 1; }
    }
    if (b.len) lisp_stream_write(out, b.data, b.len);
    sb_free(&b);
    return told;
}

static void upcase_into(StrBuf *b, const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++) sb_putc(b, (char)toupper((unsigned char)s[i]));
}

int help_doc_names(int n, char **names)
{
    int status = 0;
    V out = lisp_stdout();
    for (int i = 0; i < n; i++) {
        StrBuf up;
        sb_init(&up);
        upcase_into(&up, names[i], strlen(names[i]));
        if (!up.data) sb_putc(&up, 0), up.len = 0;
        V sym = find_symbol(up.data);
        if (!help_name(out, sym, up.data)) {
            fprintf(stderr, "dessin: --doc: no function, macro or variable named %s\n", names[i]);
            status = 1;
        } else if (i + 1 < n) {
            out_str(out, "\n");
        }
        sb_free(&up);
    }
    fflush(stdout);
    return status;
}

DEFUN("HELP", help, 1, 1, "(name)",
      "Print the argument list and docstring of the function, macro or variable NAME, a symbol "
      "or a string (any case); the library's functions (make-body, deftest ...) are known "
      "before their file is loaded.")
{
    V out = lisp_stdout();
    V x = argv[0];
    StrBuf up;
    sb_init(&up);
    V sym;
    if (IS_SYMBOL(x)) {
        sb_puts(&up, STR(SYM(x)->name)->data);
        sym = x;
    } else if (IS_STRING(x)) {
        upcase_into(&up, STR(x)->data, STR(x)->len);
        sb_putc(&up, 0);
        up.len--;
        sym = find_symbol(up.data);
    } else {
        sb_free(&up);
        lisp_type_error(self->name, "NAME", x, "(OR SYMBOL STRING)");
    }
    if (!help_name(out, sym, up.data)) {
        StrBuf b;
        sb_init(&b);
        sb_printf(&b, "%s has no function definition.\n", up.data);
        lisp_stream_write(out, b.data, b.len);
        sb_free(&b);
    }
    sb_free(&up);
    return T;
}

/* ---- describe ---- */
static void put_upper(StrBuf *b, const char *s)
{
    for (; *s; s++) sb_putc(b, (char)toupper((unsigned char)*s));
}

static void doc_block(StrBuf *b, V doc)
{
    if (!IS_STRING(doc)) return;
    sb_puts(b, "  Documentation:\n    ");
    for (const char *p = STR(doc)->data; *p; p++) {
        sb_putc(b, *p);
        if (*p == '\n') sb_puts(b, "    ");
    }
    sb_putc(b, '\n');
}

DEFUN_MV("DESCRIBE", describe, 1, 2, "(object &optional stream)",
         "Print what OBJECT is to STREAM (default *standard-output*): its printed form and type; "
         "for a symbol its value, its function's argument list and docstrings, as SBCL lays "
         "them out. Returns no values.")
{
    V x = argv[0];
    V out = stream_output(self->name, argc > 1 ? argv[1] : NIL);
    StrBuf b;
    sb_init(&b);
    V pr = lisp_print_to_string(x, 1);
    sb_puts(&b, STR(pr)->data);
    sb_puts(&b, "\n  [");
    if (IS_FIXNUM(x)) sb_puts(&b, "fixnum");          /* SBCL's names for these two */
    else if (IS_STRING(x)) sb_puts(&b, "simple-string");
    else {
        V ty = builtins_type_of(x);
        V tys = lisp_print_to_string(IS_CONS(ty) ? CAR(ty) : ty, 0);
        for (const char *p = STR(tys)->data; *p; p++) sb_putc(&b, (char)tolower((unsigned char)*p));
    }
    sb_puts(&b, "]\n");
    if (IS_STRING(x)) sb_printf(&b, "\nElement-type: CHARACTER\nLength: %zu\n", STR(x)->len);
    if (IS_SYMBOL(x)) {
        const char *nm = STR(SYM(x)->name)->data;
        if (SYM(x)->value != UNBOUND && !(SYM(x)->h.flags & SYM_KEYWORD)) {
            const char *what = (SYM(x)->h.flags & SYM_CONSTANT) ? "constant" :
                               (SYM(x)->h.flags & SYM_SPECIAL) ? "special variable" : "variable";
            sb_printf(&b, "\n%s names a %s:\n  Value: ", nm, what);
            V v = lisp_print_to_string(SYM(x)->value, 1);
            sb_puts(&b, STR(v)->data);
            sb_putc(&b, '\n');
            doc_block(&b, SYM(x)->doc_var);
        }
        if (SYM(x)->function != UNBOUND) {
            V fn = SYM(x)->function;
            int macro = (SYM(x)->h.flags & SYM_MACRO) != 0;
            sb_printf(&b, "\n%s names a %s:\n  Lambda-list: ", nm,
                      macro ? "macro" : (IS_PTR(fn) && OBJ(fn)->type == OT_BUILTIN) ? "compiled function" : "function");
            V al = builtins_function_arglist(fn);
            put_upper(&b, STR(al)->data);
            sb_putc(&b, '\n');
            doc_block(&b, builtins_function_doc(fn));
        } else if (eval_special_form_p(x)) {
            sb_printf(&b, "\n%s names a special operator.\n", nm);
        } else {
            const Entry *e = index_find(nm);
            if (e && strcmp(e->kind, "variable")) {
                sb_printf(&b, "\n%s names a %s of the library's %s.lisp, not loaded yet:\n  Lambda-list: ",
                          nm, e->kind, e->file);
                put_upper(&b, e->arglist);
                sb_putc(&b, '\n');
                if (e->doc) {
                    V d = lisp_make_cstring(e->doc);
                    doc_block(&b, d);
                }
            }
        }
    }
    lisp_stream_write(out, b.data, b.len);
    sb_free(&b);
    return lisp_values(0, NULL);
}

/* ---- apropos ---- */
typedef struct { const char *needle; size_t n; V *items; size_t count, cap; } AproposCtx;

static int contains_ci(const char *hay, const char *needle, size_t n)
{
    if (n == 0) return 1;
    for (const char *h = hay; *h; h++) {
        size_t i = 0;
        while (i < n && h[i] && toupper((unsigned char)h[i]) == toupper((unsigned char)needle[i])) i++;
        if (i == n) return 1;
    }
    return 0;
}

static void apropos_one(V sym, void *ctx)
{
    AproposCtx *a = ctx;
    if (!contains_ci(STR(SYM(sym)->name)->data, a->needle, a->n)) return;
    if (a->count == a->cap) {
        size_t cap = a->cap ? a->cap * 2 : 64;
        V *n = realloc(a->items, cap * sizeof *n);
        if (!n) return;
        a->items = n;
        a->cap = cap;
    }
    a->items[a->count++] = sym;
}

static int cmp_syms(const void *x, const void *y)
{
    return strcmp(STR(SYM(*(const V *)x)->name)->data, STR(SYM(*(const V *)y)->name)->data);
}

static void apropos_collect(const char *fn, V designator, AproposCtx *a)
{
    const char *s = lisp_designator_name(designator);
    if (!s) lisp_type_error(fn, "STRING-DESIGNATOR", designator, "(OR STRING SYMBOL CHARACTER)");
    a->needle = s;
    a->n = IS_STRING(designator) ? STR(designator)->len : strlen(s);
    gc_inhibit++;   /* the symbols are held only in the C array */
    symbols_each(apropos_one, a);
    if (a->count) qsort(a->items, a->count, sizeof(V), cmp_syms);
}

DEFUN_MV("APROPOS", apropos, 1, 3, "(string &optional package external-only)",
         "Print every symbol whose name contains STRING (any case), one a line, with (fbound) "
         "and (bound) as SBCL marks them; the library's functions not yet loaded follow, "
         "marked with their file. Returns no values.")
{
    V out = lisp_stdout();
    AproposCtx a = { 0 };
    apropos_collect(self->name, argv[0], &a);
    StrBuf b;
    sb_init(&b);
    for (size_t i = 0; i < a.count; i++) {
        V s = a.items[i];
        /* a name only read so far, which the library defines, is listed with its file below */
        if (!is_documented(s) && index_find(STR(SYM(s)->name)->data)) continue;
        sb_puts(&b, STR(SYM(s)->name)->data);
        if (SYM(s)->function != UNBOUND) sb_puts(&b, " (fbound)");
        if (SYM(s)->value != UNBOUND) sb_puts(&b, " (bound)");
        sb_putc(&b, '\n');
    }
    scan_library();
    for (int i = 0; i < nentries; i++) {
        if (!contains_ci(entries[i].name, a.needle, a.n)) continue;
        V s = find_symbol(entries[i].name);
        if (!NILP(s) && is_documented(s)) continue;
        sb_printf(&b, "%s (in the library's %s.lisp, not loaded)\n", entries[i].name, entries[i].file);
    }
    gc_inhibit--;
    free(a.items);
    lisp_stream_write(out, b.data ? b.data : "", b.len);
    sb_free(&b);
    return lisp_values(0, NULL);
}

DEFUN("APROPOS-LIST", apropos_list, 1, 3, "(string &optional package external-only)",
      "The symbols whose names contain STRING (any case), in alphabetical order.")
{
    AproposCtx a = { 0 };
    apropos_collect(self->name, argv[0], &a);
    V l = NIL;
    for (size_t i = a.count; i-- > 0;) l = lisp_cons(a.items[i], l);
    gc_inhibit--;
    free(a.items);
    return l;
}

DEFUN("LISP-IMPLEMENTATION-TYPE", lisp_implementation_type, 0, 0, "()",
      "The name of this Lisp: \"dessin\".")
{
    return lisp_make_cstring("dessin");
}

DEFUN("LISP-IMPLEMENTATION-VERSION", lisp_implementation_version, 0, 0, "()",
      "The version of this Lisp, as `dessin --version` prints it.")
{
    return lisp_make_cstring(DESSIN_VERSION);
}

const char *help_version(void) { return DESSIN_VERSION; }

void init_help(void)
{
    REGISTER(help); REGISTER(describe); REGISTER(apropos); REGISTER(apropos_list);
    REGISTER(lisp_implementation_type); REGISTER(lisp_implementation_version);
}
