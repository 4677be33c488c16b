/* gc.c — heap allocation and the precise, non-moving mark-sweep collector (gc.h). Small
 * objects live in size-class chunks with free lists; large ones are malloc'd one by one.
 * Roots are the value stack, the C root stack and the root registry of lisp.h, interned
 * symbols, the exit frames and the evaluator's state. */
#include "lisp/gc.h"
#include "lisp/files.h"
#include "lisp/core.h"
#include "lisp/node.h"
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define CLASS_STEP 8
#define MAX_SMALL 256
#define NCLASSES (MAX_SMALL / CLASS_STEP + 1)
/* A collection sweeps every chunk, so under STRESS_GC (a collection at every allocation)
 * small chunks keep the heap, and each sweep, near the live size. */
#ifdef STRESS_GC
#define CHUNK_BYTES (8 * 1024)
#else
#define CHUNK_BYTES (128 * 1024)
#endif

typedef struct Chunk { struct Chunk *next; size_t objsize, count; char *data; } Chunk;
typedef struct FreeObj { ObjHeader h; struct FreeObj *next; } FreeObj;

static Chunk *chunks[NCLASSES];
static FreeObj *freelist[NCLASSES];
typedef struct { ObjHeader *h; size_t size; } Big;   /* a large object and its allocated size */
static Big *bigs;
static size_t nbigs, capbigs;
static size_t collections;   /* how many times lisp_gc ran */

static size_t bytes_since_gc, gc_threshold = 8u << 20, live_bytes;
static size_t opaque_since_gc;     /* the C bytes opaque objects declared since the last one */
#ifdef STRESS_GC
static size_t traced_live;   /* of live_bytes, what the last collection traced */
#define COUNT_TRACED(n) (traced += (n))
#else
#define COUNT_TRACED(n) ((void)0)  /* only the stress build paces its collections by it */
#endif
int gc_inhibit;
int gc_record;   /* record each new object as a compile-time root (compile.c) */

V **gc_root_stack;
size_t gc_root_top, gc_root_cap;

void gc_root_grow(void)
{
    size_t cap = gc_root_cap ? gc_root_cap * 2 : 1024;
    V **s = realloc(gc_root_stack, cap * sizeof *s);
    if (!s) { fputs("dessin: out of memory (root stack)\n", stderr); abort(); }
    gc_root_stack = s;
    gc_root_cap = cap;
}

static void out_of_memory(void) { lisp_error("STORAGE-CONDITION", "out of memory"); }

/* The root registry: slots of C variables that hold a heap value across calls (a cache, a
 * value kept for a later call). Removed by the slot's address, the last one added first. */
static V **reg_slots;
static size_t reg_count, reg_cap;

void gc_add_root(V *slot)
{
    if (reg_count == reg_cap) {
        size_t cap = reg_cap ? reg_cap * 2 : 64;
        V **s = realloc(reg_slots, cap * sizeof *s);
        if (!s) { fputs("dessin: out of memory (root registry)\n", stderr); abort(); }
        reg_slots = s;
        reg_cap = cap;
    }
    reg_slots[reg_count++] = slot;
}

void gc_remove_root(V *slot)
{
    for (size_t i = reg_count; i-- > 0;)
        if (reg_slots[i] == slot) {
            memmove(reg_slots + i, reg_slots + i + 1, (reg_count - i - 1) * sizeof *reg_slots);
            reg_count--;
            return;
        }
}

/* The C data of an opaque object being made is on the cleanup stack until the object
 * holds it: if the object cannot be allocated, the error releases the data. */
V lisp_make_opaque(const OpaqueType *type, void *data)
{
    if (type->free_data) lisp_cleanup_push(type->free_data, data);
    Opaque *o = (Opaque *)lisp_alloc_object(OT_OPAQUE, sizeof(Opaque));
    if (type->free_data) lisp_cleanup_keep(data);
    o->type = type;
    o->data = data;
    return (V)o;
}

void lisp_opaque_bytes(V obj, size_t bytes)
{
    Opaque *o = (Opaque *)obj;
    size_t more = bytes > o->bytes ? bytes - o->bytes : 0;
    bytes_since_gc += more;
    opaque_since_gc += more;
    o->bytes = bytes;
}

size_t lisp_opaque_bytes_since_gc(void)
{
    return opaque_since_gc;
}

static void refill(int cls)
{
    size_t size = (size_t)cls * CLASS_STEP;
    Chunk *c = malloc(sizeof *c);
    char *data = malloc(CHUNK_BYTES);
    if (!c || !data) { free(c); free(data); out_of_memory(); }
    c->objsize = size;
    c->count = CHUNK_BYTES / size;
    c->data = data;
    c->next = chunks[cls];
    chunks[cls] = c;
    for (size_t i = c->count; i-- > 0;) {
        FreeObj *f = (FreeObj *)(data + i * size);
        f->h.type = 0;
        f->next = freelist[cls];
        freelist[cls] = f;
    }
}

#ifdef STRESS_GC
/* A collection at every allocation while the live heap a collection walks (cells, vector
 * items, hash slots) is under STRESS_LIVE bytes (every program at start-up, and most
 * geometry: the whole library and a figure hold about 0.5 MB), then at every
 * (walked / STRESS_LIVE + 1)-th, so that one collection's marking stays near
 * STRESS_LIVE and a program that holds a large list (the 37,000 points of a level-2 body)
 * costs in proportion to its allocations, not to their square. While compiling (whose
 * allocations are all rooted, and many) at every 64th, so a suite that compiles much still
 * ends in time. */
#define STRESS_LIVE (1u << 20)
static inline int stress_due(void)
{
    static unsigned long tick;
    if (gc_record) return (++tick & 63) == 0;
    size_t every = traced_live / STRESS_LIVE + 1;
    return every == 1 || ++tick % every == 0;
}
#endif

static inline void maybe_collect(size_t size)
{
#ifdef STRESS_GC
    (void)size;
    if (!gc_inhibit && stress_due()) lisp_gc();
#else
    bytes_since_gc += size;
    if (bytes_since_gc > gc_threshold && !gc_inhibit) lisp_gc();
#endif
}

ObjHeader *lisp_alloc_object(ObjType type, size_t size)
{
    size = (size + 7) & ~(size_t)7;
    maybe_collect(size);
    ObjHeader *h;
    if (size <= MAX_SMALL) {
        int cls = (int)(size / CLASS_STEP);
        if (!freelist[cls]) refill(cls);
        FreeObj *f = freelist[cls];
        freelist[cls] = f->next;
        h = (ObjHeader *)f;
        memset(h, 0, size);
    } else {
        if (nbigs == capbigs) {
            size_t cap = capbigs ? capbigs * 2 : 256;
            Big *nb = realloc(bigs, cap * sizeof *nb);
            if (!nb) out_of_memory();
            bigs = nb;
            capbigs = cap;
        }
        h = calloc(1, size);
        if (!h) out_of_memory();
        bigs[nbigs++] = (Big){ h, size };
    }
    h->type = (uint8_t)type;
    if (gc_record) eval_record_alloc((V)h);
    return h;
}

V lisp_cons(V car, V cdr)
{
#ifdef STRESS_GC
    if (!gc_inhibit && stress_due()) {
#else
    bytes_since_gc += sizeof(Cons);
    if (bytes_since_gc > gc_threshold && !gc_inhibit) {
#endif
        GC_PROTECT2(car, cdr);
        lisp_gc();
        GC_UNPROTECT(2);
    }
    int cls = sizeof(Cons) / CLASS_STEP;
    if (!freelist[cls]) refill(cls);
    FreeObj *f = freelist[cls];
    freelist[cls] = f->next;
    Cons *c = (Cons *)f;
    c->h = (ObjHeader){ .type = OT_CONS };
    c->car = car;
    c->cdr = cdr;
    if (gc_record) eval_record_alloc((V)c);
    return (V)c;
}

/* The machine's memory: a request beyond it is refused at once as a storage-condition,
 * before malloc (which may grant it lazily and let the system kill the process later). */
size_t lisp_memory_limit(void)
{
    static size_t limit;
    if (!limit) {
        long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
        limit = pages > 0 && page > 0 && (size_t)pages <= SIZE_MAX / (size_t)page
                    ? (size_t)pages * (size_t)page : (size_t)1 << 40;
    }
    return limit;
}

/* Raw memory only counts toward the next collection, which happens at the next object
 * allocation: callers fill the data of objects they are still building and need not root
 * them across this call. */
void *lisp_alloc_raw(size_t bytes)
{
    if (bytes > lisp_memory_limit()) out_of_memory();
    bytes_since_gc += bytes;
    void *p = malloc(bytes ? bytes : 1);
    if (!p) out_of_memory();
    return p;
}

/* ---- marking, with an explicit gray stack so long lists do not recurse ---- */
static V *gray;
static size_t ngray, capgray;

static void gray_push(V v)
{
    if (ngray == capgray) {
        size_t cap = capgray ? capgray * 2 : 4096;
        V *g = realloc(gray, cap * sizeof *g);
        if (!g) { fputs("dessin: out of memory while collecting\n", stderr); abort(); }
        gray = g;
        capgray = cap;
    }
    gray[ngray++] = v;
}

void lisp_mark(V v)
{
    if (!IS_PTR(v) || v == 0) return;
    ObjHeader *h = OBJ(v);
    if (h->mark) return;
    h->mark = 1;
    gray_push(v);
}

static void trace(V v)
{
    ObjHeader *h = OBJ(v);
    switch (h->type) {
    case OT_CONS:
        lisp_mark(CAR(v));
        lisp_mark(CDR(v));
        break;
    case OT_SYMBOL: {
        Symbol *s = SYM(v);
        lisp_mark(s->name); lisp_mark(s->value); lisp_mark(s->function);
        lisp_mark(s->plist); lisp_mark(s->doc_var);
        break;
    }
    case OT_VECTOR:
        for (size_t i = 0; i < VEC(v)->len; i++) lisp_mark(VEC(v)->items[i]);
        break;
    case OT_CLOSURE:
        lisp_mark(CLO(v)->lambda); lisp_mark(CLO(v)->env); lisp_mark(CLO(v)->name);
        break;
    case OT_HASHTABLE: {
        HashTable *t = (HashTable *)v;
        for (size_t i = 0; i < t->cap; i++) {
            if (t->keys) lisp_mark(t->keys[i]);
            if (t->vals) lisp_mark(t->vals[i]);
        }
        break;
    }
    case OT_STREAM:
        lisp_mark(STREAM(v)->name);
        break;
    case OT_CONDITION:
        lisp_mark(COND(v)->type); lisp_mark(COND(v)->message); lisp_mark(COND(v)->initargs);
        break;
    case OT_OPAQUE: {
        Opaque *o = (Opaque *)v;
        if (o->type && o->type->mark && o->data) o->type->mark(o->data);
        break;
    }
    case OT_INTERNAL: {
        Node *n = NODE(v);
        for (uint32_t i = 0; i < h->aux; i++) lisp_mark(n->a[i]);
        break;
    }
    default:
        break;
    }
}

/* What a live object costs beyond its cell: the malloc'd data it owns. Counted into the
 * live size, so that the next collection waits for as many new bytes as are in use. The
 * sweep asks only for the types in OWNS_DATA (a test it predicts well: most cells are
 * conses), not through the switch for every cell. */
#define OWNS_DATA ((1u << OT_STRING) | (1u << OT_VECTOR) | (1u << OT_HASHTABLE) \
                   | (1u << OT_OPAQUE) | (1u << OT_STREAM))
static inline size_t data_bytes(ObjHeader *h)
{
    if (!((1u << h->type) & OWNS_DATA)) return 0;
    switch (h->type) {
    case OT_STRING: return ((String *)h)->cap;
    case OT_VECTOR: return VEC(h)->len * sizeof(V);
    case OT_HASHTABLE: return ((HashTable *)h)->cap * 2 * sizeof(V);
    case OT_OPAQUE: return ((Opaque *)h)->bytes;
    case OT_STREAM: return STREAM(h)->buf.cap;
    default: return 0;
    }
}

/* What marking a live object costs beyond its cell: the slots it traces (a vector's items,
 * a hash table's keys and values), not the bytes it only owns (a string's, a solid's). */
static inline size_t traced_bytes(ObjHeader *h)
{
    switch (h->type) {
    case OT_VECTOR: return VEC(h)->len * sizeof(V);
    case OT_HASHTABLE: return ((HashTable *)h)->cap * 2 * sizeof(V);
    default: return 0;
    }
}

size_t gc_collections(void) { return collections; }
size_t gc_live_bytes(void) { return live_bytes; }

static void finalize(ObjHeader *h)
{
    switch (h->type) {
    case OT_STRING: free(((String *)h)->data); break;
    case OT_VECTOR: free(((Vector *)h)->items); break;
    case OT_HASHTABLE: free(((HashTable *)h)->keys); free(((HashTable *)h)->vals); break;
    case OT_OPAQUE: {
        Opaque *o = (Opaque *)h;
        if (o->type && o->type->free_data && o->data) o->type->free_data(o->data);
        break;
    }
    case OT_STREAM: {
        Stream *s = (Stream *)h;
        if (s->h.flags == ST_FILE_OUT && s->fp) files_stream_freed(s);
        if (s->owns_fp && s->fp) fclose(s->fp);
        sb_free(&s->buf);
        break;
    }
    default: break;
    }
}

void lisp_gc(void)
{
    collections++;
    ngray = 0;
    for (V *p = vs_base; p < vs_sp; p++) lisp_mark(*p);
    for (size_t i = 0; i < gc_root_top; i++) lisp_mark(*gc_root_stack[i]);
    for (size_t i = 0; i < reg_count; i++) lisp_mark(*reg_slots[i]);
    for (int i = 0; i < MV_LIMIT; i++) lisp_mark(mv_values[i]);
    symbols_mark();
    gc_mark_frames();
    eval_mark_roots();
    while (ngray) trace(gray[--ngray]);

    size_t live = 0, traced = 0;
    for (int cls = 1; cls < NCLASSES; cls++) {
        FreeObj *fl = NULL;
        for (Chunk *c = chunks[cls]; c; c = c->next) {
            for (size_t i = 0; i < c->count; i++) {
                ObjHeader *h = (ObjHeader *)(c->data + i * c->objsize);
                if (h->type && h->mark) {
                    h->mark = 0;
                    live += c->objsize + data_bytes(h);
                    COUNT_TRACED(c->objsize + traced_bytes(h));
                    continue;
                }
                if (h->type) { finalize(h); h->type = 0; }
                ((FreeObj *)h)->next = fl;
                fl = (FreeObj *)h;
            }
        }
        freelist[cls] = fl;
    }
    size_t j = 0;
    for (size_t i = 0; i < nbigs; i++) {
        ObjHeader *h = bigs[i].h;
        if (h->mark) {
            h->mark = 0;
            live += bigs[i].size + data_bytes(h);
            COUNT_TRACED(bigs[i].size + traced_bytes(h));
            bigs[j++] = bigs[i];
        }
        else { finalize(h); free(h); }
    }
    nbigs = j;
    live_bytes = live;
#ifdef STRESS_GC
    traced_live = traced;
#else
    (void)traced;
#endif
    bytes_since_gc = 0;
    opaque_since_gc = 0;
    gc_threshold = live * 2 > (8u << 20) ? live * 2 : (8u << 20);
}
