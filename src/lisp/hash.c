/* hash.c — hash tables with eq, eql, equal and equalp tests: the entries in insertion order
 * (keys/vals of HashTable, as SBCL keeps its pairs, so maphash visits them in SBCL's order,
 * freed slots reused last-freed-first) and an open-addressing index over them. */
#include "lisp/hash.h"
#include "lisp/gc.h"
#include "lisp/structs.h"
#include "lisp/lisp.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The index lives in the same block as vals, after vals[cap]: vals stays a plain V array
 * for the collector, and freeing vals frees the index too. A table made elsewhere (by
 * lisp_make_hashtable) gets its index on first use. */
enum { HTF_INDEXED = 1 };
#define IDX_EMPTY 0u
#define IDX_DELETED 0xffffffffu

typedef struct {
    uint32_t icap;      /* index slots, a power of two >= 2 * cap */
    uint32_t ndeleted;  /* IDX_DELETED marks in the index */
    uint32_t data[];    /* hashes[cap], then index[icap] */
} HIndex;

static HIndex *hidx(HashTable *h) { return (HIndex *)(h->vals + h->cap); }
static uint32_t *hashes_of(HashTable *h) { return hidx(h)->data; }
static uint32_t *index_of(HashTable *h) { return hidx(h)->data + h->cap; }

/* free list of reusable entry slots: head in h.aux (slot + 1), links in vals as fixnums */

/* ---- hashing ------------------------------------------------------------------------ */

static uint32_t mix64(uint64_t x)
{
    x ^= x >> 33; x *= 0xff51afd7ed558ccdULL;
    x ^= x >> 33; x *= 0xc4ceb9fe1a85ec53ULL;
    x ^= x >> 33;
    return (uint32_t)x;
}

static uint32_t hash_bytes(const char *s, size_t n, int fold)
{
    uint64_t h = 1469598103934665603ULL;
    for (size_t i = 0; i < n; i++) {
        int c = (unsigned char)s[i];
        if (fold && c >= 'a' && c <= 'z') c -= 32;
        h = (h ^ (uint64_t)c) * 1099511628211ULL;
    }
    return mix64(h);
}

static uint32_t hash_double(double d)
{
    if (d == 0.0) d = 0.0;   /* -0.0 and 0.0 are = */
    uint64_t bits;
    memcpy(&bits, &d, sizeof bits);
    return mix64(bits);
}

static uint32_t hash_eq(V v) { return mix64((uint64_t)v); }

static uint32_t hash_eql(V v)
{
    if (IS_DOUBLE(v)) {
        uint64_t bits;
        memcpy(&bits, &DBL(v), sizeof bits);
        return mix64(bits ^ 0x5bd1e995);
    }
    if (IS_RATIO(v)) return mix64((uint64_t)((Ratio *)v)->num * 31 + (uint64_t)((Ratio *)v)->den);
    return hash_eq(v);
}

/* A list's hash from seed and the hashes (by elt) of its first 16 elements, of those 4 deep at
 * most, and of a dotted tail. */
static uint32_t hash_list(V v, int depth, uint32_t seed, uint32_t (*elt)(V v, int depth))
{
    uint32_t h = seed;
    int n = 0;
    for (; IS_CONS(v) && n < 16; v = CDR(v), n++)
        h = h * 31 + (depth < 4 ? elt(CAR(v), depth + 1) : 7);
    if (!IS_CONS(v) && !NILP(v)) h = h * 31 + elt(v, depth + 1);
    return mix64(h);
}

static uint32_t hash_equal(V v, int depth)
{
    if (IS_STRING(v)) return hash_bytes(STR(v)->data, STR(v)->len, 0);
    if (IS_CONS(v)) return hash_list(v, depth, 17, hash_equal);
    return hash_eql(v);
}

/* equalp: numbers by value, characters and strings without case, vectors by elements,
 * structures by type and slots */
static uint32_t hash_equalp(V v, int depth)
{
    if (lisp_is_real(v)) return hash_double(lisp_to_double(v));
    if (IS_CHAR(v)) {
        int c = CHAR_VAL(v);
        if (c >= 'a' && c <= 'z') c -= 32;
        return mix64((uint64_t)c * 2654435761u + 3);
    }
    if (IS_STRING(v)) {
        /* the same as a vector of the same characters */
        uint32_t h = (uint32_t)STR(v)->len;
        for (size_t i = 0; i < STR(v)->len && i < 16; i++)
            h = h * 31 + hash_equalp(MAKE_CHAR((unsigned char)STR(v)->data[i]), depth + 1);
        return mix64(h);
    }
    if (IS_VECTOR(v)) {
        uint32_t h = (uint32_t)VEC(v)->len;
        for (size_t i = 0; i < VEC(v)->len && i < 16; i++)
            h = h * 31 + (depth < 4 ? hash_equalp(VEC(v)->items[i], depth + 1) : 7);
        return mix64(h);
    }
    if (IS_CONS(v)) return hash_list(v, depth, 19, hash_equalp);
    if (IS_HASHTABLE(v)) return mix64(((HashTable *)v)->count + 101);
    /* a structure: its type and its slots, as equalp compares them */
    V type, names;
    const V *slots;
    int nslots;
    if (struct_view(v, &type, &names, &slots, &nslots)) {
        uint32_t h = hash_eq(type) + (uint32_t)nslots;
        for (int i = 0; i < nslots && i < 16; i++)
            h = h * 31 + (depth < 4 ? hash_equalp(slots[i], depth + 1) : 7);
        return mix64(h);
    }
    return hash_eq(v);
}

static uint32_t hash_of(HashTable *h, V key)
{
    switch (h->test) {
    case HT_EQ: return hash_eq(key);
    case HT_EQL: return hash_eql(key);
    case HT_EQUAL: return hash_equal(key, 0);
    default: return hash_equalp(key, 0);
    }
}

static int same_key(HashTable *h, V a, V b)
{
    switch (h->test) {
    case HT_EQ: return a == b;
    case HT_EQL: return lisp_eql(a, b);
    case HT_EQUAL: return lisp_equal(a, b);
    default: return lisp_equalp(a, b);
    }
}

/* ---- the index ---------------------------------------------------------------------- */

static uint32_t icap_for(size_t cap)
{
    uint32_t n = 16;
    while (n < 2 * cap) n *= 2;
    return n;
}

static void index_insert(HashTable *h, size_t slot)
{
    HIndex *x = hidx(h);
    uint32_t *ix = index_of(h), mask = x->icap - 1;
    for (uint32_t i = hashes_of(h)[slot] & mask;; i = (i + 1) & mask) {
        if (ix[i] == IDX_EMPTY || ix[i] == IDX_DELETED) {
            if (ix[i] == IDX_DELETED) x->ndeleted--;
            ix[i] = (uint32_t)slot + 1;
            return;
        }
    }
}

/* Reallocates keys and vals for `cap` entries (keeping slot positions) with a fresh index. */
static void rebuild(HashTable *h, size_t cap, int rehash)
{
    uint32_t icap = icap_for(cap);
    size_t vbytes = cap * sizeof(V) + sizeof(HIndex) + (cap + icap) * sizeof(uint32_t);
    V *keys = cap == h->cap ? h->keys : lisp_alloc_raw(cap * sizeof(V));
    V *vals = lisp_alloc_raw(vbytes);
    HIndex *x = (HIndex *)(vals + cap);
    uint32_t *hs = x->data, *ix = x->data + cap;
    int had_index = (h->h.flags & HTF_INDEXED) != 0;
    uint32_t *old_hs = had_index ? hashes_of(h) : NULL;
    size_t n = h->used < cap ? h->used : cap;
    for (size_t i = 0; i < cap; i++) {
        if (i < n) {
            keys[i] = h->keys[i];
            vals[i] = h->vals[i];
            hs[i] = (old_hs && !rehash) ? old_hs[i] : 0;
        } else {
            keys[i] = UNBOUND;
            vals[i] = NIL;
            hs[i] = 0;
        }
    }
    x->icap = icap;
    x->ndeleted = 0;
    memset(ix, 0, icap * sizeof(uint32_t));
    if (keys != h->keys) free(h->keys);
    free(h->vals);
    h->keys = keys;
    h->vals = vals;
    h->cap = cap;
    h->h.flags |= HTF_INDEXED;
    for (size_t i = 0; i < n; i++) {
        if (keys[i] == UNBOUND || keys[i] == TOMBSTONE) continue;
        if (!old_hs || rehash) hs[i] = hash_of(h, keys[i]);
        index_insert(h, i);
    }
}

/* A table made without an index (or whose entries were written directly) gets one. */
static void ensure_index(HashTable *h)
{
    if (h->h.flags & HTF_INDEXED) return;
    /* count the live entries and find the high-water mark */
    size_t used = 0, count = 0;
    for (size_t i = 0; i < h->cap; i++)
        if (h->keys[i] != UNBOUND) {
            used = i + 1;
            if (h->keys[i] != TOMBSTONE) count++;
        }
    h->used = used;
    h->count = count;
    h->h.aux = 0;
    for (size_t i = used; i > 0; i--)
        if (h->keys[i - 1] == TOMBSTONE) { h->vals[i - 1] = MAKE_FIXNUM(h->h.aux); h->h.aux = (uint32_t)i; }
    rebuild(h, h->cap, 1);
}

/* the entry slot of key, or -1 */
static intptr_t find_slot(HashTable *h, V key, uint32_t hv)
{
    uint32_t *ix = index_of(h), *hs = hashes_of(h), mask = hidx(h)->icap - 1;
    for (uint32_t i = hv & mask;; i = (i + 1) & mask) {
        uint32_t e = ix[i];
        if (e == IDX_EMPTY) return -1;
        if (e != IDX_DELETED && hs[e - 1] == hv && same_key(h, h->keys[e - 1], key))
            return (intptr_t)e - 1;
    }
}

static void index_delete(HashTable *h, size_t slot)
{
    uint32_t *ix = index_of(h), mask = hidx(h)->icap - 1;
    for (uint32_t i = hashes_of(h)[slot] & mask;; i = (i + 1) & mask) {
        if (ix[i] == IDX_EMPTY) return;
        if (ix[i] == slot + 1) { ix[i] = IDX_DELETED; hidx(h)->ndeleted++; return; }
    }
}

static HashTable *check_table(const char *fn, V t)
{
    if (!IS_HASHTABLE(t)) lisp_type_error(fn, "HASH-TABLE", t, "HASH-TABLE");
    HashTable *h = (HashTable *)t;
    ensure_index(h);
    return h;
}

/* ---- the C interface ---------------------------------------------------------------- */

static V hash_get(V table, V key, int *found)
{
    HashTable *h = check_table("GETHASH", table);
    intptr_t s = find_slot(h, key, hash_of(h, key));
    *found = s >= 0;
    return s >= 0 ? h->vals[s] : NIL;
}

static void hash_put(V table, V key, V val)
{
    HashTable *h = check_table("GETHASH", table);
    uint32_t hv = hash_of(h, key);
    intptr_t s = find_slot(h, key, hv);
    if (s >= 0) { h->vals[s] = val; return; }
    if (hidx(h)->ndeleted > hidx(h)->icap / 4) rebuild(h, h->cap, 0);
    size_t slot;
    if (h->h.aux) {
        slot = h->h.aux - 1;
        h->h.aux = (uint32_t)FIXNUM_VAL(h->vals[slot]);
    } else {
        if (h->used == h->cap) rebuild(h, h->cap * 2, 0);
        slot = h->used++;
    }
    h->keys[slot] = key;
    h->vals[slot] = val;
    hashes_of(h)[slot] = hv;
    h->count++;
    index_insert(h, slot);
}

static int hash_remove(V table, V key)
{
    HashTable *h = check_table("REMHASH", table);
    intptr_t s = find_slot(h, key, hash_of(h, key));
    if (s < 0) return 0;
    index_delete(h, (size_t)s);
    h->keys[s] = TOMBSTONE;
    h->vals[s] = MAKE_FIXNUM(h->h.aux);
    h->h.aux = (uint32_t)s + 1;
    h->count--;
    return 1;
}

/* ---- the Lisp functions ------------------------------------------------------------- */

static int test_of(V t)
{
    static const char *const names[] = { "EQ", "EQL", "EQUAL", "EQUALP" };
    for (int i = 0; i < 4; i++) {
        V sym = lisp_intern(names[i]);
        if (t == sym || t == SYM(sym)->function) return i;
    }
    return -1;
}

DEFUN("MAKE-HASH-TABLE", make_hash_table, 0, -1,
      "(&key test size rehash-size rehash-threshold weakness synchronized)",
      "Return a new hash table comparing keys with TEST: EQ, EQL (the default), EQUAL or "
      "EQUALP, given as a symbol or a function.")
{
    V k[6];
    lisp_keys(self, argc, argv, 0, k);
    int test = HT_EQL;
    if (k[0] != UNBOUND) {
        int t = test_of(k[0]);
        if (t < 0) lisp_type_error(self->name, "TEST", k[0], "(MEMBER EQ EQL EQUAL EQUALP)");
        test = t == 0 ? HT_EQ : t == 1 ? HT_EQL : t == 2 ? HT_EQUAL : HT_EQUALP;
    }
    size_t size = 14;
    if (k[1] != UNBOUND) {
        if (!IS_FIXNUM(k[1]) || FIXNUM_VAL(k[1]) < 0)
            lisp_type_error(self->name, "SIZE", k[1], "(INTEGER 0)");
        size = (size_t)FIXNUM_VAL(k[1]);
        if (size > ((size_t)1 << 28))
            lisp_error("STORAGE-CONDITION", "%s: size %lu is too large", self->name,
                       (unsigned long)size);
    }
    if (size < 8) size = 8;
    V t = lisp_make_hashtable(test, size);
    GC_PROTECT(t);
    ensure_index((HashTable *)t);   /* allocates: the new table must be rooted */
    GC_UNPROTECT(1);
    return t;
}

DEFUN_MV("GETHASH", gethash, 2, 3, "(key hash-table &optional default)",
         "The value of KEY in HASH-TABLE (or DEFAULT) and whether it was present.")
{
    int found;
    V v = hash_get(argv[1], argv[0], &found);
    V vals[2] = { found ? v : (argc > 2 ? argv[2] : NIL), BOOL(found) };
    return lisp_values(2, vals);
}

DEFUN("%SET-GETHASH", set_gethash, 3, 4, "(key hash-table [default] value)",
      "Set the value of KEY in HASH-TABLE; the expansion of (setf (gethash ...) value).")
{
    V val = argv[argc - 1];
    hash_put(argv[1], argv[0], val);
    return val;
}

DEFUN("REMHASH", remhash, 2, 2, "(key hash-table)",
      "Remove KEY from HASH-TABLE; true if it was there.")
{ (void)argc; return BOOL(hash_remove(argv[1], argv[0])); }

DEFUN("MAPHASH", maphash, 2, 2, "(function hash-table)",
      "Call FUNCTION with each key and value of HASH-TABLE, in insertion order; return NIL.")
{
    (void)argc;
    HashTable *h = check_table(self->name, argv[1]);
    V k = NIL, v = NIL;
    GC_PROTECT2(k, v);
    /* re-read the arrays each time: FUNCTION may change the table */
    for (size_t i = 0; i < h->used; i++) {
        k = h->keys[i];
        if (k == UNBOUND || k == TOMBSTONE) continue;
        v = h->vals[i];
        lisp_funcall2(argv[0], k, v);
    }
    GC_UNPROTECT(2);
    return NIL;
}

DEFUN("CLRHASH", clrhash, 1, 1, "(hash-table)", "Remove every entry of HASH-TABLE; return it.")
{
    (void)argc;
    HashTable *h = check_table(self->name, argv[0]);
    for (size_t i = 0; i < h->cap; i++) { h->keys[i] = UNBOUND; h->vals[i] = NIL; }
    memset(index_of(h), 0, hidx(h)->icap * sizeof(uint32_t));
    hidx(h)->ndeleted = 0;
    h->count = h->used = 0;
    h->h.aux = 0;
    return argv[0];
}

DEFUN("HASH-TABLE-COUNT", hash_table_count, 1, 1, "(hash-table)",
      "The number of entries in HASH-TABLE.")
{ (void)argc; return MAKE_FIXNUM(check_table(self->name, argv[0])->count); }

DEFUN("HASH-TABLE-SIZE", hash_table_size, 1, 1, "(hash-table)",
      "The number of entries HASH-TABLE holds before it grows.")
{ (void)argc; return MAKE_FIXNUM(check_table(self->name, argv[0])->cap); }

DEFUN("HASH-TABLE-P", hash_table_p, 1, 1, "(object)", "True if OBJECT is a hash table.")
{ (void)argc; return BOOL(IS_HASHTABLE(argv[0])); }

DEFUN("HASH-TABLE-TEST", hash_table_test, 1, 1, "(hash-table)",
      "The test of HASH-TABLE as a symbol: EQ, EQL, EQUAL or EQUALP.")
{
    (void)argc;
    static const char *const names[] = { "EQ", "EQL", "EQUAL", "EQUALP" };
    HashTable *h = check_table(self->name, argv[0]);
    return lisp_intern(names[h->test]);
}

DEFUN("%HASH-TABLE-PAIRS", hash_table_pairs, 1, 1, "(hash-table)",
      "A fresh list of (key . value) for each entry, in MAPHASH's order (for LOOP).")
{
    (void)argc;
    HashTable *h = check_table("LOOP", argv[0]);
    V head = NIL, tail = NIL, pair = NIL;
    GC_PROTECT2(head, pair);
    for (size_t i = 0; i < h->used; i++) {
        if (h->keys[i] == UNBOUND || h->keys[i] == TOMBSTONE) continue;
        pair = lisp_cons(h->keys[i], h->vals[i]);
        V c = lisp_cons(pair, NIL);
        if (NILP(head)) head = c; else CDR(tail) = c;
        tail = c;
    }
    GC_UNPROTECT(2);
    return head;
}

DEFUN("SXHASH", sxhash, 1, 1, "(object)",
      "A non-negative hash of OBJECT such that EQUAL objects hash alike.")
{ (void)argc; return MAKE_FIXNUM(hash_equal(argv[0], 0) & 0x3fffffff); }

void init_hash(void)
{
    REGISTER(make_hash_table); REGISTER(gethash); REGISTER(set_gethash); REGISTER(remhash);
    REGISTER(maphash); REGISTER(clrhash); REGISTER(hash_table_count); REGISTER(hash_table_size);
    REGISTER(hash_table_p); REGISTER(hash_table_test); REGISTER(hash_table_pairs);
    REGISTER(sxhash);
}
