/* lisp.h — the interpreter's embedding API: what a host program (src/main.c) and the builtin
 * layer (src/bind, src/view) use. Values and their constructors, rooting, builtin definition,
 * errors, calling, text, start-up. Every file of src/lisp, src/bind and src/view is written
 * against this header; the geometry kernel never includes it.
 *
 * The interpreter's own subsystems have a header each, which opens with what it owns:
 * core.h (the evaluator's data and the umbrella of the shared runtime headers gc.h,
 * control.h, symbols.h, streams.h), numbers.h, lists.h, sequences.h, strings.h, hash.h,
 * structs.h, files.h, reader.h, printer.h, pprint.h, format.h, fmtfloat.h, loop.h,
 * random.h, builtins.h, toplevel.h, boot.h, help.h; linit.c starts them in order. A
 * header's functions carry its prefix (seq_, stream_, format_, toplevel_, symbols_, ...) and
 * a library's start function is init_NAME; the evaluator's long-standing entry points keep
 * their lisp_ names (core.h, control.h) until eval.c is split.
 * value.c implements the constructors, checks and equality declared here. */
#ifndef DESSIN_LISP_H
#define DESSIN_LISP_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* ---------------------------------------------------------------------------------------
 * Values: one tagged machine word.
 *   ...xxx1  fixnum, 63-bit signed, value = (intptr_t)v >> 1
 *   ...x010  character, code = v >> 3
 *   ...x000  pointer to a heap object (8-aligned), which starts with an ObjHeader
 * NIL and T are symbols (heap objects); compare with ==.
 * ------------------------------------------------------------------------------------- */
typedef uintptr_t V;

#define FIXNUM_BITS 63
#define FIXNUM_MAX ((intptr_t)(((uintptr_t)1 << 61) - 1) * 2 + 1)   /* 2^62 - 1 */
#define FIXNUM_MIN (-FIXNUM_MAX - 1)

#define IS_FIXNUM(v)    (((v) & 1) != 0)
#define FIXNUM_VAL(v)   ((intptr_t)(v) >> 1)
#define MAKE_FIXNUM(n)  ((V)(((uintptr_t)(intptr_t)(n) << 1) | 1))
#define IS_CHAR(v)      (((v) & 7) == 2)
#define CHAR_VAL(v)     ((int)((v) >> 3))
#define MAKE_CHAR(c)    ((V)(((uintptr_t)(unsigned)(c) << 3) | 2))
#define IS_PTR(v)       (((v) & 7) == 0)

/* Heap object types. OT_OPAQUE objects carry a type descriptor (plates, solids, ...). */
typedef enum {
    OT_CONS = 1, OT_SYMBOL, OT_STRING, OT_DOUBLE, OT_RATIO, OT_VECTOR,
    OT_BUILTIN, OT_CLOSURE, OT_HASHTABLE, OT_STREAM, OT_CONDITION, OT_OPAQUE,
    OT_INTERNAL  /* evaluator-private objects (compiled code, environments, ...) */
} ObjType;

typedef struct ObjHeader {
    uint8_t type;      /* ObjType */
    uint8_t mark;      /* GC mark bit */
    uint16_t flags;    /* per-type flags */
    uint32_t aux;      /* per-type small field */
} ObjHeader;

typedef struct { ObjHeader h; V car, cdr; } Cons;
typedef struct { ObjHeader h; double d; } Double;
typedef struct { ObjHeader h; intptr_t num, den; } Ratio;   /* den > 1, gcd(num,den) = 1 */
typedef struct { ObjHeader h; size_t len, cap; char *data; } String;   /* bytes; data NUL-ended */
typedef struct { ObjHeader h; size_t len; V *items; } Vector;

enum { SYM_SPECIAL = 1, SYM_CONSTANT = 2, SYM_KEYWORD = 4, SYM_MACRO = 8,
       SYM_UNINTERNED = 16 /* made by gensym/make-symbol: prints as #:NAME */,
       SYM_STANDARD = 32   /* there before the user's code: INTERN calls it :INHERITED */ };
typedef struct Symbol {
    ObjHeader h;       /* flags: SYM_* */
    V name;            /* a String */
    V value;           /* global (special) value, or UNBOUND */
    V function;        /* global function (builtin, closure or macro closure), or UNBOUND */
    V plist;
    V doc_var;         /* docstring of the variable, or NIL */
} Symbol;

/* A builtin function. fn receives its arguments in argv[0..argc-1], which the caller keeps
 * rooted for the duration of the call. min/max count positional arguments; max = -1 means
 * &rest (or &key, parsed by the builtin with lisp_keys). */
typedef V (*BuiltinFn)(int argc, V *argv);
enum { BF_MULTIPLE_VALUES = 1 };   /* the builtin sets the values itself with lisp_values() */
typedef struct {
    ObjHeader h;       /* flags: BF_* */
    BuiltinFn fn;
    int min, max;
    const char *name;      /* Lisp name, upper case, e.g. "SOLID-VOLUME" */
    const char *arglist;   /* as printed by (help 'f), e.g. "(solid &key level)" */
    const char *doc;
} Builtin;

struct StrBuf;

/* Opaque objects: the hook through which the binding layer adds plates, solids, ...
 * The descriptor is a static struct; data is owned by the object and freed by free_data
 * when the object is collected. mark is called during GC to mark any Lisp values the data
 * holds (may be NULL). */
typedef struct OpaqueType {
    const char *name;                          /* type name, e.g. "PLATE" (for type-of, typecase) */
    void (*print)(V obj, struct StrBuf *out);  /* writes e.g. "#<plate 6 ...>" */
    void (*mark)(void *data);                  /* call lisp_mark on held values */
    void (*free_data)(void *data);
} OpaqueType;
typedef struct { ObjHeader h; const OpaqueType *type; void *data; size_t bytes; } Opaque;

/* Hash tables (open addressing; keys[i] == UNBOUND marks an empty slot, TOMBSTONE a deleted). */
enum { HT_EQ, HT_EQL, HT_EQUAL, HT_EQUALP };
typedef struct { ObjHeader h; int test; size_t count, used, cap; V *keys, *vals; } HashTable;

/* Distinguished immediates that are never Lisp-visible values. */
#define UNBOUND   ((V)0x06)   /* tag 110: not a fixnum, char or pointer */
#define TOMBSTONE ((V)0x0e)

#define OBJ(v)        ((ObjHeader *)(v))
#define OBJ_TYPE(v)   (IS_PTR(v) ? OBJ(v)->type : 0)
#define IS_CONS(v)    (IS_PTR(v) && OBJ(v)->type == OT_CONS)
#define IS_SYMBOL(v)  (IS_PTR(v) && OBJ(v)->type == OT_SYMBOL)
#define IS_STRING(v)  (IS_PTR(v) && OBJ(v)->type == OT_STRING)
#define IS_DOUBLE(v)  (IS_PTR(v) && OBJ(v)->type == OT_DOUBLE)
#define IS_RATIO(v)   (IS_PTR(v) && OBJ(v)->type == OT_RATIO)
#define IS_VECTOR(v)  (IS_PTR(v) && OBJ(v)->type == OT_VECTOR)
#define IS_HASHTABLE(v) (IS_PTR(v) && OBJ(v)->type == OT_HASHTABLE)
#define IS_OPAQUE(v)  (IS_PTR(v) && OBJ(v)->type == OT_OPAQUE)
#define IS_OPAQUE_OF(v, t) (IS_OPAQUE(v) && ((Opaque *)(v))->type == (t))
#define IS_FUNCTION(v) (IS_PTR(v) && (OBJ(v)->type == OT_BUILTIN || OBJ(v)->type == OT_CLOSURE))

#define CAR(v)  (((Cons *)(v))->car)
#define CDR(v)  (((Cons *)(v))->cdr)
#define SYM(v)  ((Symbol *)(v))
#define STR(v)  ((String *)(v))
#define VEC(v)  ((Vector *)(v))
#define DBL(v)  (((Double *)(v))->d)
#define OPAQUE_DATA(v) (((Opaque *)(v))->data)

extern V NIL, T;
#define NILP(v) ((v) == NIL)
#define BOOL(c) ((c) ? T : NIL)

/* ---------------------------------------------------------------------------------------
 * Allocation. Any allocation may collect garbage. A C function that holds a heap value in a
 * local across an allocation must root it first:
 *     V list = NIL, item = NIL;
 *     GC_PROTECT2(list, item);
 *     ...
 *     GC_UNPROTECT(2);
 * (roots are pointers to the C variables; the collector does not move objects).
 * Builtin arguments (argv) are already rooted by the caller.
 * ------------------------------------------------------------------------------------- */
extern V **gc_root_stack;
extern size_t gc_root_top, gc_root_cap;
void gc_root_grow(void);
#define GC_PROTECT(a) do { if (gc_root_top + 1 > gc_root_cap) gc_root_grow(); \
        gc_root_stack[gc_root_top++] = &(a); } while (0)
#define GC_PROTECT2(a, b) do { GC_PROTECT(a); GC_PROTECT(b); } while (0)
#define GC_PROTECT3(a, b, c) do { GC_PROTECT2(a, b); GC_PROTECT(c); } while (0)
#define GC_PROTECT4(a, b, c, d) do { GC_PROTECT2(a, b); GC_PROTECT2(c, d); } while (0)
#define GC_UNPROTECT(n) (gc_root_top -= (n))
/* Non-local exits (lisp errors) restore gc_root_top to the value saved by the handler. */

/* The root registry, for a C variable that holds a heap value across calls (a cache, a value
 * kept for a later call): the collector marks *slot until the slot is removed. */
void gc_add_root(V *slot);
void gc_remove_root(V *slot);

V lisp_cons(V car, V cdr);
V lisp_make_double(double d);          /* signals floating-point-overflow on inf, error on NaN */
V lisp_make_integer(intptr_t n);       /* fixnum, or "integer overflow" arithmetic-error */
V lisp_make_ratio(intptr_t num, intptr_t den);   /* normalised: may return a fixnum */
V lisp_make_string(const char *s, size_t len);
V lisp_make_cstring(const char *s);
V lisp_make_vector(size_t len, V fill);
V lisp_make_hashtable(int test, size_t cap);
V lisp_make_opaque(const OpaqueType *type, void *data);   /* owns data: freed by type->free_data
                                                          if the object cannot be made */
/* The bytes of C memory an opaque object's data holds, counted toward the next collection
 * and into the live size while the object lives (see gc.h). */
void lisp_opaque_bytes(V obj, size_t bytes);
/* The bytes opaque objects declared (lisp_opaque_bytes) since the last collection. */
size_t lisp_opaque_bytes_since_gc(void);
V lisp_intern(const char *name);       /* in CL-USER; name is used as given (pass upper case) */
V lisp_keyword(const char *name);      /* :NAME */
V lisp_list(int n, ...);               /* (list a b c) */
V lisp_make_builtin(const char *name, BuiltinFn fn, int min, int max,
                    const char *arglist, const char *doc, int flags);
void lisp_mark(V v);                   /* for OpaqueType.mark and evaluator internals */
void lisp_gc(void);

/* ---------------------------------------------------------------------------------------
 * Builtin definition. Adding a builtin takes one file and one line:
 *  1. In a .c file, the definition; the arglist string is what (describe 'f) shows, and its
 *     &key part is also where the keyword names come from:
 *         DEFUN("SKIN", skin, 1, -1, "(plates &key name (caps t) (align t))", "Docstring.")
 *         {
 *             V kv[3];                          // one slot per &key, in arglist order
 *             lisp_keys(self, argc, argv, 1, kv);   // UNBOUND where absent
 *             if (...) lisp_error("GEOMETRY-ERROR", "%s: ...", self->name);
 *             ... argv[0] ...
 *         }
 *     The body sees its own spec as `self` (self->name is "SKIN": never type it again).
 *  2. REGISTER(skin) in that file's init function, which a start-up table calls once: a
 *     new file of the core adds its init to src/lisp/linit.c's table (its prototype in the
 *     library's header), a new file of src/bind to src/bind/bind_init.c's (and its
 *     prototype to bind_init.h).
 * min/max count positional arguments (max -1: &rest or &key). At registration the arglist
 * is checked against min/max and its keywords derived; a malformed arglist, or lisp_keys
 * in a builtin whose arglist has no &key (or an out[] of another size), stops the program
 * with a message naming the builtin. C memory a builtin holds across calls that may signal
 * goes on the cleanup stack below (lisp_cleanup_alloc): it is freed when the builtin
 * returns or when an error passes it.
 * ------------------------------------------------------------------------------------- */
#if defined(__GNUC__)
#define LISP_UNUSED __attribute__((unused))
#else
#define LISP_UNUSED
#endif
struct BuiltinSpec {
    const char *name; BuiltinFn fn; int min, max; const char *arglist, *doc; int flags;
    int nkeys;                   /* set at registration: the &key names, or -1 without &key */
    const char *const *keys;     /* upper case, without the colon, in arglist order */
};
/* The function cell gets fn, which calls the body with the spec and then frees what the
 * body left on the cleanup stack. */
#define DEFUN_FLAGS_(lname, cname, min, max, arglist, doc, flags) \
    static V body_##cname(const struct BuiltinSpec *self, int argc, V *argv); \
    static V bi_##cname(int argc, V *argv); \
    static struct BuiltinSpec spec_##cname = { lname, bi_##cname, min, max, arglist, doc, flags, -1, 0 }; \
    static V bi_##cname(int argc, V *argv) \
    { \
        size_t cleanups_ = lisp_cleanup_top; \
        V r_ = body_##cname(&spec_##cname, argc, argv); \
        if (lisp_cleanup_top != cleanups_) lisp_cleanup_unwind(cleanups_); \
        return r_; \
    } \
    static inline V body_##cname(LISP_UNUSED const struct BuiltinSpec *self, \
                                      LISP_UNUSED int argc, LISP_UNUSED V *argv)
#define DEFUN(lname, cname, min, max, arglist, doc) \
    DEFUN_FLAGS_(lname, cname, min, max, arglist, doc, 0)
#define DEFUN_MV(lname, cname, min, max, arglist, doc) \
    DEFUN_FLAGS_(lname, cname, min, max, arglist, doc, BF_MULTIPLE_VALUES)
#define REGISTER(cname) lisp_register(&spec_##cname)
/* Sets the symbol's function cell; checks the arglist and derives the keywords first. */
void lisp_register(struct BuiltinSpec *spec);
/* The &key names of ARGLIST (name, (name default), ((:keyword var) default)), upper case,
 * into a NULL-terminated array malloc'd in one block in *keys (NULL and *nkeys -1 without
 * &key), with the positional counts in *min and *max (-1 with &rest or &key; "[x]" counts as
 * optional). 0, or -1 with *why saying what is malformed. */
int lisp_arglist_parse(const char *arglist, int *min, int *max, int *nkeys,
                       const char ***keys, const char **why);

/* Parse keyword arguments argv[start..argc-1] by the names derived from self's arglist.
 * out (an array of exactly self->nkeys values) gets the values in arglist order, UNBOUND
 * when absent. An odd count or an unknown keyword is a program-error naming the builtin. */
#define lisp_keys(self, argc, argv, start, out) \
    lisp_keys_n((self), (argc), (argv), (start), (out), sizeof(out) / sizeof((out)[0]))
void lisp_keys_n(const struct BuiltinSpec *self, int argc, V *argv, int start, V *out,
                 size_t nout);
/* A defect in a builtin's definition: prints "the builtin NAME WHAT: WHY" and aborts. */
_Noreturn void lisp_builtin_defect(const char *name, const char *what, const char *why);

/* ---------------------------------------------------------------------------------------
 * C memory across non-local exits: one stack of cleanups. Each exit frame saves its depth
 * and a jump to the frame runs the cleanups pushed since (newest first); a builtin's
 * cleanups run when it returns. So C memory that a signal may strand is registered here
 * instead of freed by hand on each error path:
 *     char *buf = lisp_cleanup_alloc(n, self->name);   // zeroed; freed on return or error
 *     Model *m = lisp_cleanup_push(release_model, m);   // any release function
 *     lisp_cleanup_done(buf);   // release now;   lisp_cleanup_keep(buf);   // caller owns it
 * Code outside a builtin that pushes must release (done or keep) before it returns.
 * ------------------------------------------------------------------------------------- */
typedef void (*CleanupFn)(void *data);
extern size_t lisp_cleanup_top;
void *lisp_cleanup_push(CleanupFn fn, void *data);   /* data; on failure runs fn and signals */
void *lisp_cleanup_alloc(size_t bytes, const char *fn);   /* calloc'd, freed by cleanup */
/* realloc of lisp_cleanup_alloc'd memory (or NULL: a new block), kept on the stack */
void *lisp_cleanup_realloc(void *data, size_t bytes, const char *fn);
/* A full growing array (elements of elem bytes, *cap of them) reallocated with twice the
 * capacity (first, when it had none), out of memory being a STORAGE-CONDITION: the caller
 * checks for room, `if (n == cap) items = lisp_grow(items, &cap, sizeof *items, 64);`. */
void *lisp_grow(void *items, size_t *cap, size_t elem, size_t first);
struct StrBuf *lisp_cleanup_strbuf(const char *fn);   /* an empty StrBuf, sb_free'd and freed */
void lisp_cleanup_done(void *data);    /* runs data's cleanup now */
void *lisp_cleanup_keep(void *data);   /* forgets data's cleanup; returns data */
void lisp_cleanup_unwind(size_t depth);   /* runs the cleanups above depth */
extern unsigned long lisp_cleanups_run;   /* count of cleanups run (for tests) */

/* Multiple values: return lisp_values(n, vals) from a DEFUN_MV builtin. */
V lisp_values(int n, const V *vals);
#define MV_LIMIT 64
extern int mv_count;
extern V mv_values[MV_LIMIT];

/* ---------------------------------------------------------------------------------------
 * Errors: non-local exits by longjmp through the handler chain. All of these are noreturn.
 * Condition types are symbols (ERROR, TYPE-ERROR, PROGRAM-ERROR, ARITHMETIC-ERROR,
 * DIVISION-BY-ZERO, FLOATING-POINT-OVERFLOW, UNBOUND-VARIABLE, UNDEFINED-FUNCTION,
 * FILE-ERROR, READER-ERROR, GEOMETRY-ERROR, STORAGE-CONDITION, SIMPLE-ERROR, CELL-ERROR).
 * ------------------------------------------------------------------------------------- */
_Noreturn void lisp_error(const char *ctype, const char *fmt, ...);   /* ctype: "FILE-ERROR" etc. */
_Noreturn void lisp_type_error(const char *fn, const char *arg, V got, const char *expected);
/* lisp_error whose condition also has the initarg :KEY VALUE (e.g. "NAME" for a cell-error). */
_Noreturn void lisp_error_with(const char *ctype, const char *key, V value, const char *fmt, ...);
/* e.g. lisp_type_error("SOLID-VOLUME", "SOLID", argv[0], "SOLID") gives
 * "SOLID-VOLUME: argument SOLID: the value 5 is not of type SOLID" */
_Noreturn void lisp_signal_condition(V condition);
V lisp_make_condition(const char *ctype, V message_string);
V lisp_condition_message(V condition);   /* a string: what (format nil "~a" c) prints */

/* ---------------------------------------------------------------------------------------
 * Checked argument access for builtins (signal type-error naming fn and arg).
 * ------------------------------------------------------------------------------------- */
intptr_t lisp_check_fixnum(const char *fn, const char *arg, V v);
double   lisp_check_real(const char *fn, const char *arg, V v);     /* any real -> double */
const char *lisp_check_string(const char *fn, const char *arg, V v); /* string contents */
int      lisp_is_real(V v);
double   lisp_to_double(V v);             /* v a real */
const char *lisp_designator_name(V v);    /* string or symbol name, else NULL */

/* ---------------------------------------------------------------------------------------
 * Evaluation and calling.
 * ------------------------------------------------------------------------------------- */
V lisp_eval(V form);
V lisp_funcall(V fn, int argc, V *argv);   /* fn: function object or symbol */
V lisp_funcall1(V fn, V a);
V lisp_funcall2(V fn, V a, V b);
/* lisp_funcall that catches any error: returns 0 with the value in *result, or 1 with the
 * condition in *condition (the stacks restored as they were). For C code that must add
 * context to an error raised by user code it calls (e.g. the joint of a muscle function). */
int lisp_funcall_catching(V fn, int argc, V *argv, V *result, V *condition);
/* The name of a condition's type, e.g. "TYPE-ERROR". */
const char *lisp_condition_type_name(V condition);
int lisp_eql(V a, V b);
int lisp_equal(V a, V b);
int lisp_equalp(V a, V b);
intptr_t lisp_list_length(V list);         /* -1 if not a proper list */

/* ---------------------------------------------------------------------------------------
 * Text: a growable byte buffer, the printer, and output streams.
 * ------------------------------------------------------------------------------------- */
typedef struct StrBuf { char *data; size_t len, cap; } StrBuf;
void sb_init(StrBuf *b);
void sb_free(StrBuf *b);
void sb_putc(StrBuf *b, char c);
void sb_puts(StrBuf *b, const char *s);
void sb_write(StrBuf *b, const char *s, size_t n);
void sb_printf(StrBuf *b, const char *fmt, ...);
V sb_take_string(StrBuf *b);   /* b's text as a new Lisp string; b is freed (empty again) */

void lisp_print_to(StrBuf *out, V v, int escape);   /* escape=1: prin1, 0: princ */
V lisp_print_to_string(V v, int escape);

V lisp_stdout(void);                                /* current *standard-output* stream */
void lisp_stream_write(V stream, const char *s, size_t n);
int lisp_stream_column(V stream);                   /* the column output is at, from 0 */

/* A macro whose expander is C: expander(1, &form) returns the expansion of the whole form. */
void lisp_define_macro(const char *name, BuiltinFn expander, const char *arglist, const char *doc);

/* ---------------------------------------------------------------------------------------
 * Start-up. The libraries start from one explicit table each (linit.c for the Lisp core,
 * bind_init.c for the geometry builtins): a library whose init function is missing is a
 * link error, never a silent gap.
 *
 * lisp_start starts the Lisp core and then each library of host_libs (NULL-ended, may be
 * NULL): this is all a program linking only src/lisp (with src/base and src/geom) needs.
 * lisp_init is the dessin program's start-up, lisp_start with the geometry builtins; it is
 * defined by the builtin layer (src/bind/bind_init.c), so a program that calls it links the
 * builtin layer too. Both run once; later calls do nothing.
 * ------------------------------------------------------------------------------------- */
typedef struct LispLib {
    const char *name;      /* for a reader of the table, e.g. "sequences" */
    void (*init)(void);    /* registers the library's builtins and variables */
} LispLib;
void lisp_start(int argc, char **argv, const LispLib *host_libs);
void lisp_init(int argc, char **argv);
void lisp_set_library_dir(const char *dir);   /* before start-up: the default library folder */
const char *lisp_library_dir(void);     /* the folder of the Lisp library ($DESSIN_LISPDIR first) */
/* The evaluator thread announces its C stack (top and size) so that deep recursion is an
 * error before the stack's end. */
void lisp_set_cstack(char *top, size_t size);

/* ---------------------------------------------------------------------------------------
 * Running code: files, scripts and strings, as the command line and the viewer do.
 * The run functions report an error on stderr (with the form's location) and return 1.
 * ------------------------------------------------------------------------------------- */
int lisp_load_file(const char *path);   /* 0 ok; errors propagate as Lisp errors */
/* One form, under a top-level frame: 0 with its value in *result (may be NULL), or 1 with
 * the condition in last_condition (control.h), not yet reported. */
int lisp_run_toplevel_form(V form, V *result);
int lisp_run_script(FILE *fp, const char *name);
/* Each form of text; print_values: prin1 each value as -e does; *last gets the last value. */
int lisp_run_string(const char *text, const char *name, int print_values, V *last);
int lisp_run_eval_option(const char *text);   /* --eval: an error ends the program as SBCL's */
void lisp_report_error(V condition);          /* the message, location and backtrace on stderr */
void lisp_set_location(const char *file, int line, int col);   /* of the form being run */

#endif
