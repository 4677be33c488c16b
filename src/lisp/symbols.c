/* symbols.c — the symbol tables (symbols.h): one for CL-USER and one for keywords, open
 * addressing on the name's FNV-1a hash; symbols are never removed. */
#include "lisp/symbols.h"
#include "lisp/gc.h"

#include <stdlib.h>
#include <string.h>

/* ---- symbols: one table for CL-USER and one for keywords ---- */
typedef struct { V *slots; size_t count, cap; } SymTable;
static SymTable symtab, kwtab;

static uint64_t hash_bytes(const char *s, size_t n)
{
    uint64_t h = 1469598103934665603ull;
    for (size_t i = 0; i < n; i++) { h ^= (unsigned char)s[i]; h *= 1099511628211ull; }
    return h;
}

static void table_insert(SymTable *t, V sym)
{
    String *nm = STR(SYM(sym)->name);
    size_t i = hash_bytes(nm->data, nm->len) & (t->cap - 1);
    while (t->slots[i]) i = (i + 1) & (t->cap - 1);
    t->slots[i] = sym;
    t->count++;
}

static void table_grow(SymTable *t)
{
    SymTable old = *t;
    t->cap = old.cap ? old.cap * 2 : 4096;
    t->slots = calloc(t->cap, sizeof(V));
    if (!t->slots) { fputs("dessin: out of memory (symbols)\n", stderr); abort(); }
    t->count = 0;
    for (size_t i = 0; i < old.cap; i++) if (old.slots[i]) table_insert(t, old.slots[i]);
    free(old.slots);
}

V lisp_make_symbol(V name)
{
    GC_PROTECT(name);
    Symbol *s = (Symbol *)lisp_alloc_object(OT_SYMBOL, sizeof(Symbol));
    s->name = name;
    s->value = UNBOUND;
    s->function = UNBOUND;
    s->plist = NIL ? NIL : 0;
    s->doc_var = NIL ? NIL : 0;
    GC_UNPROTECT(1);
    return (V)s;
}

static V intern_in(SymTable *t, const char *name, size_t n, int keyword)
{
    if ((t->count + 1) * 2 > t->cap) table_grow(t);
    size_t i = hash_bytes(name, n) & (t->cap - 1);
    while (t->slots[i]) {
        String *nm = STR(SYM(t->slots[i])->name);
        if (nm->len == n && memcmp(nm->data, name, n) == 0) return t->slots[i];
        i = (i + 1) & (t->cap - 1);
    }
    gc_inhibit++;
    V sym = lisp_make_symbol(lisp_make_string(name, n));
    gc_inhibit--;
    if (keyword) {
        SYM(sym)->h.flags |= SYM_KEYWORD | SYM_CONSTANT;
        SYM(sym)->value = sym;
    }
    t->slots[i] = sym;
    t->count++;
    return sym;
}

V symbols_intern_n(const char *name, size_t n) { return intern_in(&symtab, name, n, 0); }
size_t symbols_count(int keywords) { return keywords ? kwtab.count : symtab.count; }
V lisp_intern(const char *name) { return intern_in(&symtab, name, strlen(name), 0); }
V symbols_keyword_n(const char *name, size_t n) { return intern_in(&kwtab, name, n, 1); }
V lisp_keyword(const char *name) { return intern_in(&kwtab, name, strlen(name), 1); }

void symbols_mark(void)
{
    for (size_t i = 0; i < symtab.cap; i++) if (symtab.slots[i]) lisp_mark(symtab.slots[i]);
    for (size_t i = 0; i < kwtab.cap; i++) if (kwtab.slots[i]) lisp_mark(kwtab.slots[i]);
}

void symbols_each(void (*fn)(V sym, void *ctx), void *ctx)
{
    for (size_t i = 0; i < symtab.cap; i++) if (symtab.slots[i]) fn(symtab.slots[i], ctx);
}

/* NIL must exist before any symbol gets NIL as its plist */
void symbols_init(void)
{
    NIL = lisp_intern("NIL");
    SYM(NIL)->plist = NIL;
    SYM(NIL)->doc_var = NIL;
    SYM(NIL)->value = NIL;
    SYM(NIL)->h.flags |= SYM_CONSTANT | SYM_SPECIAL;
    T = lisp_intern("T");
    SYM(T)->plist = NIL;
    SYM(T)->doc_var = NIL;
    SYM(T)->value = T;
    SYM(T)->h.flags |= SYM_CONSTANT | SYM_SPECIAL;
}
