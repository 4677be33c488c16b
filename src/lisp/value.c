/* value.c — the object constructors of lisp.h: strings, vectors, hash tables, lists,
 * builtins, multiple values, checked argument access, equality
 * (eq/eql/equal/equalp) and the byte buffer StrBuf. Symbols and interning are in symbols.c. */
#include "lisp/symbols.h"
#include "lisp/core.h"
#include "lisp/structs.h"
#include "lisp/numbers.h"
#include <stdlib.h>
#include <string.h>
#include <math.h>

V NIL, T;
int mv_count = 1;
V mv_values[MV_LIMIT];

/* ---- StrBuf ---- */
void sb_init(StrBuf *b) { b->data = NULL; b->len = b->cap = 0; }
void sb_free(StrBuf *b) { free(b->data); sb_init(b); }
static void sb_reserve(StrBuf *b, size_t extra)
{
    if (b->len + extra + 1 <= b->cap) return;
    size_t cap = b->cap ? b->cap * 2 : 64;
    while (cap < b->len + extra + 1) cap *= 2;
    char *d = realloc(b->data, cap);
    if (!d) lisp_error("STORAGE-CONDITION", "out of memory");
    b->data = d;
    b->cap = cap;
}

V sb_take_string(StrBuf *b)
{
    V s = lisp_make_string(b->data ? b->data : "", b->len);
    sb_free(b);
    return s;
}

void *lisp_grow(void *items, size_t *cap, size_t elem, size_t first)
{
    size_t c = *cap ? *cap * 2 : first;
    void *g = realloc(items, c * elem);
    if (!g) lisp_error("STORAGE-CONDITION", "out of memory");
    *cap = c;
    return g;
}

void sb_write(StrBuf *b, const char *s, size_t n)
{
    sb_reserve(b, n);
    memcpy(b->data + b->len, s, n);
    b->len += n;
    b->data[b->len] = 0;
}
void sb_putc(StrBuf *b, char c) { sb_write(b, &c, 1); }
void sb_puts(StrBuf *b, const char *s) { sb_write(b, s, strlen(s)); }
void sb_printf(StrBuf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char tmp[256];
    int n = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    if (n < 0) return;
    if ((size_t)n < sizeof tmp) { sb_write(b, tmp, (size_t)n); return; }
    sb_reserve(b, (size_t)n);
    va_start(ap, fmt);
    vsnprintf(b->data + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
}

/* ---- strings and vectors ---- */
V lisp_make_string(const char *s, size_t len)
{
    char *data = lisp_alloc_raw(len + 1);
    if (len) memcpy(data, s, len);
    data[len] = 0;
    String *str;
    /* data is not a Lisp value, so an allocation here cannot lose it; free it if we fail */
    str = (String *)lisp_alloc_object(OT_STRING, sizeof(String));
    str->data = data;
    str->len = len;
    str->cap = len + 1;
    return (V)str;
}
V lisp_make_cstring(const char *s) { return lisp_make_string(s, strlen(s)); }

V lisp_make_vector(size_t len, V fill)
{
    /* len * sizeof(V) must not wrap around to a small allocation */
    if (len > lisp_memory_limit() / sizeof(V))
        lisp_error("STORAGE-CONDITION", "out of memory making a vector of %zu elements", len);
    GC_PROTECT(fill);
    V *items = lisp_alloc_raw((len ? len : 1) * sizeof(V));
    for (size_t i = 0; i < len; i++) items[i] = fill;
    Vector *v = (Vector *)lisp_alloc_object(OT_VECTOR, sizeof(Vector));
    v->items = items;
    v->len = len;
    GC_UNPROTECT(1);
    return (V)v;
}

V lisp_make_hashtable(int test, size_t cap)
{
    if (cap < 8) cap = 8;
    V *keys = lisp_alloc_raw(cap * sizeof(V));
    V *vals = lisp_alloc_raw(cap * sizeof(V));
    for (size_t i = 0; i < cap; i++) { keys[i] = UNBOUND; vals[i] = NIL; }
    HashTable *t = (HashTable *)lisp_alloc_object(OT_HASHTABLE, sizeof(HashTable));
    t->test = test;
    t->cap = cap;
    t->keys = keys;
    t->vals = vals;
    return (V)t;
}

V lisp_list(int n, ...)
{
    V items[64];
    va_list ap;
    va_start(ap, n);
    for (int i = 0; i < n && i < 64; i++) items[i] = va_arg(ap, V);
    va_end(ap);
    V r = NIL;
    for (int i = 0; i < n; i++) GC_PROTECT(items[i]);
    GC_PROTECT(r);
    for (int i = n; i-- > 0;) r = lisp_cons(items[i], r);
    GC_UNPROTECT(n + 1);
    return r;
}

/* ---- builtins ---- */
V lisp_make_builtin(const char *name, BuiltinFn fn, int min, int max,
                    const char *arglist, const char *doc, int flags)
{
    Builtin *b = (Builtin *)lisp_alloc_object(OT_BUILTIN, sizeof(Builtin));
    b->h.flags = (uint16_t)flags;
    b->fn = fn;
    b->min = min;
    b->max = max;
    b->name = name;
    b->arglist = arglist;
    b->doc = doc;
    return (V)b;
}

V lisp_values(int n, const V *vals)
{
    if (n > MV_LIMIT) n = MV_LIMIT;
    for (int i = 0; i < n; i++) mv_values[i] = vals[i];
    mv_count = n;
    return n ? vals[0] : NIL;
}

const char *lisp_designator_name(V v)
{
    if (IS_STRING(v)) return STR(v)->data;
    if (IS_SYMBOL(v)) return STR(SYM(v)->name)->data;
    return NULL;
}

/* ---- checked access ---- */
intptr_t lisp_check_fixnum(const char *fn, const char *arg, V v)
{
    if (!IS_FIXNUM(v)) lisp_type_error(fn, arg, v, "FIXNUM");
    return FIXNUM_VAL(v);
}
int lisp_is_real(V v) { return IS_FIXNUM(v) || IS_DOUBLE(v) || IS_RATIO(v); }
double lisp_to_double(V v)
{
    if (IS_FIXNUM(v)) return (double)FIXNUM_VAL(v);
    if (IS_DOUBLE(v)) return DBL(v);
    if (IS_RATIO(v)) return (double)((Ratio *)v)->num / (double)((Ratio *)v)->den;
    return 0.0;
}
double lisp_check_real(const char *fn, const char *arg, V v)
{
    if (!lisp_is_real(v)) lisp_type_error(fn, arg, v, "REAL");
    return lisp_to_double(v);
}
const char *lisp_check_string(const char *fn, const char *arg, V v)
{
    if (!IS_STRING(v)) lisp_type_error(fn, arg, v, "STRING");
    return STR(v)->data;
}

/* ---- equality ---- */
int lisp_eql(V a, V b)
{
    if (a == b) return 1;
    if (!IS_PTR(a) || !IS_PTR(b)) return 0;
    if (OBJ(a)->type != OBJ(b)->type) return 0;
    if (OBJ(a)->type == OT_DOUBLE || OBJ(a)->type == OT_RATIO) return num_eql(a, b);
    return 0;
}

int lisp_equal(V a, V b)
{
    for (;;) {
        if (lisp_eql(a, b)) return 1;
        if (IS_CONS(a) && IS_CONS(b)) {
            CHECK_CSTACK();
            if (!lisp_equal(CAR(a), CAR(b))) return 0;
            a = CDR(a);
            b = CDR(b);
            continue;
        }
        if (IS_STRING(a) && IS_STRING(b))
            return STR(a)->len == STR(b)->len && memcmp(STR(a)->data, STR(b)->data, STR(a)->len) == 0;
        return 0;
    }
}

static int char_fold(int c) { return (c >= 'a' && c <= 'z') ? c - 32 : c; }

int lisp_equalp(V a, V b)
{
    if (a == b) return 1;
    if (IS_NUMBER(a) && IS_NUMBER(b)) return num_equal(a, b);   /* = : exact across types */
    if (IS_CHAR(a) && IS_CHAR(b)) return char_fold(CHAR_VAL(a)) == char_fold(CHAR_VAL(b));
    if (IS_CONS(a) && IS_CONS(b)) {
        CHECK_CSTACK();
        while (IS_CONS(a) && IS_CONS(b)) {
            if (!lisp_equalp(CAR(a), CAR(b))) return 0;
            a = CDR(a);
            b = CDR(b);
        }
        return lisp_equalp(a, b);
    }
    if (IS_STRING(a) && IS_STRING(b)) {
        if (STR(a)->len != STR(b)->len) return 0;
        for (size_t i = 0; i < STR(a)->len; i++)
            if (char_fold((unsigned char)STR(a)->data[i]) != char_fold((unsigned char)STR(b)->data[i]))
                return 0;
        return 1;
    }
    if (IS_VECTOR(a) && IS_VECTOR(b)) {
        if (VEC(a)->len != VEC(b)->len) return 0;
        CHECK_CSTACK();
        for (size_t i = 0; i < VEC(a)->len; i++)
            if (!lisp_equalp(VEC(a)->items[i], VEC(b)->items[i])) return 0;
        return 1;
    }
    V ta, tb, na, nb;
    const V *sa, *sb;
    int ka, kb;
    if (struct_view(a, &ta, &na, &sa, &ka) && struct_view(b, &tb, &nb, &sb, &kb)) {
        if (ta != tb || ka != kb) return 0;
        CHECK_CSTACK();
        for (int i = 0; i < ka; i++)
            if (!lisp_equalp(sa[i], sb[i])) return 0;
        return 1;
    }
    if (IS_HASHTABLE(a) && IS_HASHTABLE(b)) {
        HashTable *x = (HashTable *)a, *y = (HashTable *)b;
        if (x->count != y->count || x->test != y->test) return 0;
        for (size_t i = 0; i < x->cap; i++) {
            V k = x->keys[i];
            if (k == UNBOUND || k == TOMBSTONE) continue;
            int found = 0;
            for (size_t j = 0; j < y->cap; j++) {
                V k2 = y->keys[j];
                if (k2 == UNBOUND || k2 == TOMBSTONE) continue;
                if (lisp_equalp(k, k2)) {
                    if (!lisp_equalp(x->vals[i], y->vals[j])) return 0;
                    found = 1;
                    break;
                }
            }
            if (!found) return 0;
        }
        return 1;
    }
    return 0;
}

intptr_t lisp_list_length(V list)
{
    intptr_t n = 0;
    V slow = list;
    while (IS_CONS(list)) {
        n++;
        list = CDR(list);
        if (!(n & 1)) { slow = CDR(slow); if (slow == list && IS_CONS(list)) return -1; }
    }
    return NILP(list) ? n : -1;
}
