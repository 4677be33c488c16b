/* bind_util — argument conversion for the geometry builtins and the one place where kernel
 * error codes become Lisp conditions. */
#include "bind/bind_types.h"
#include "base/numfmt.h"
#include "base/interrupt.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static double finite_real(const char *fn, const char *arg, V v)
{
    if (!lisp_is_real(v)) lisp_type_error(fn, arg, v, "REAL");
    double d = lisp_to_double(v);
    if (!isfinite(d)) lisp_error("GEOMETRY-ERROR", "%s: %s is not finite", fn, arg);
    return d;
}

double bind_real(const char *fn, const char *arg, V v)
{
    return finite_real(fn, arg, v);
}

void bind_point(const char *fn, const char *arg, V v, double out[3])
{
    if (IS_VECTOR(v)) {
        if (VEC(v)->len != 3) lisp_type_error(fn, arg, v, "POINT (x y z)");
        for (int i = 0; i < 3; i++) out[i] = finite_real(fn, arg, VEC(v)->items[i]);
        return;
    }
    V p = v;
    for (int i = 0; i < 3; i++) {
        if (!IS_CONS(p)) lisp_type_error(fn, arg, v, "POINT (x y z)");
        out[i] = finite_real(fn, arg, CAR(p));
        p = CDR(p);
    }
    if (!NILP(p)) lisp_type_error(fn, arg, v, "POINT (x y z)");
}

void bind_put_double(StrBuf *out, double d)
{
    char buf[NUMFMT_BUFSIZE];
    sb_write(out, buf, numfmt_lisp(d, buf));
}

void bind_put_point(StrBuf *out, const double p[3])
{
    sb_putc(out, '(');
    for (int i = 0; i < 3; i++) {
        if (i) sb_putc(out, ' ');
        bind_put_double(out, p[i]);
    }
    sb_putc(out, ')');
}

V bind_make_point(const double p[3])
{
    V x = lisp_make_double(p[0]), y = NIL, z = NIL;
    GC_PROTECT3(x, y, z);
    y = lisp_make_double(p[1]);
    z = lisp_make_double(p[2]);
    V r = lisp_list(3, x, y, z);
    GC_UNPROTECT(3);
    return r;
}

V bind_list(int n, V (*item)(const void *ctx, int i), const void *ctx)
{
    V list = NIL, x = NIL;
    GC_PROTECT2(list, x);
    for (int i = n - 1; i >= 0; i--) {
        x = item(ctx, i);
        list = lisp_cons(x, list);
    }
    GC_UNPROTECT(2);
    return list;
}

static V point_item(const void *xyz, int i) { return bind_make_point((const double *)xyz + 3 * i); }

V bind_point_list(const double *xyz, int n)
{
    return bind_list(n, point_item, xyz);
}

V bind_index_list(const int *v, int n)
{
    V list = NIL;
    GC_PROTECT(list);
    for (int i = n - 1; i >= 0; i--) list = lisp_cons(MAKE_FIXNUM(v[i]), list);
    GC_UNPROTECT(1);
    return list;
}

double *bind_points(const char *fn, const char *arg, V list, int *n)
{
    intptr_t len = lisp_list_length(list);
    if (len < 0) lisp_type_error(fn, arg, list, "LIST of points");
    /* the array is on the cleanup stack until every point has been read, so that a bad
     * point signals without leaking it */
    double *xyz = lisp_cleanup_alloc(sizeof(double) * 3 * (size_t)len, fn);
    int i = 0;
    for (V p = list; IS_CONS(p); p = CDR(p), i++) bind_point(fn, arg, CAR(p), xyz + 3 * i);
    *n = (int)len;
    return lisp_cleanup_keep(xyz);
}

/* The kernel takes names and paths as C strings: a NUL inside would cut them short, so that
 * "a<NUL>b.obj" wrote the file "a" and the part "a<NUL>b" became "a". */
static const char *no_nul(const char *fn, const char *arg, V str)
{
    if (strlen(STR(str)->data) != STR(str)->len)
        lisp_error("TYPE-ERROR", "%s: argument %s: the string holds a NUL character", fn, arg);
    return STR(str)->data;
}

const char *bind_path(const char *fn, V v)
{
    const char *p = lisp_check_string(fn, "PATH", v);
    no_nul(fn, "PATH", v);
    if (!*p) lisp_error("FILE-ERROR", "%s: PATH is empty", fn);
    return p;
}

const char *bind_name_text(const char *fn, const char *arg, V v)
{
    if (IS_STRING(v)) return no_nul(fn, arg, v);
    if (IS_SYMBOL(v) && !NILP(v)) return no_nul(fn, arg, SYM(v)->name);
    lisp_type_error(fn, arg, v, "STRING or SYMBOL");
}

char *bind_name(const char *fn, const char *arg, V v)
{
    char *copy = strdup(bind_name_text(fn, arg, v));
    if (!copy) lisp_error("STORAGE-CONDITION", "%s: out of memory", fn);
    if (IS_SYMBOL(v))
        for (char *c = copy; *c; c++) *c = (char)tolower((unsigned char)*c);
    return copy;
}

int bind_count(const char *fn, const char *arg, V v, int max)
{
    if (!IS_FIXNUM(v)) lisp_type_error(fn, arg, v, "INTEGER");
    intptr_t n = FIXNUM_VAL(v);
    if (n < 0 || n > max)
        lisp_error("TYPE-ERROR", "%s: %s must be an integer from 0 to %d, not %ld", fn, arg, max, (long)n);
    return (int)n;
}

int bind_axis_keyword(V v)
{
    static const char *const names[3] = { "X", "Y", "Z" };
    for (int i = 0; i < 3; i++)
        if (v == lisp_keyword(names[i])) return i;
    return -1;
}

int bind_axis(const char *fn, const char *arg, V v, double dir[3])
{
    if (IS_SYMBOL(v)) {
        int i = bind_axis_keyword(v);
        if (i < 0) lisp_type_error(fn, arg, v, "axis :X, :Y, :Z or a direction (x y z)");
        dir[0] = dir[1] = dir[2] = 0;
        dir[i] = 1;
        return i;
    }
    bind_point(fn, arg, v, dir);
    double len = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    if (!(len > 1e-300)) lisp_error("GEOMETRY-ERROR", "%s: %s is a zero direction", fn, arg);
    for (int i = 0; i < 3; i++) dir[i] /= len;
    return -1;
}

long long bind_max_faces(const char *fn)
{
    V mf = bind_special("*MAX-FACES*");
    if (IS_FIXNUM(mf) && FIXNUM_VAL(mf) > 0) return (long long)FIXNUM_VAL(mf);
    /* checked when used, as *volume-level* is when posing */
    if (mf != UNBOUND && !NILP(mf)) lisp_error("TYPE-ERROR", "%s: *MAX-FACES* must be a positive integer", fn);
    return GEOM_MAX_FACES;
}

int bind_flag(V v, int dflt)
{
    if (v == UNBOUND) return dflt;
    return !NILP(v);
}

int bind_boolean(const char *fn, const char *arg, V v, int dflt)
{
    if (v == UNBOUND) return dflt;
    if (NILP(v)) return 0;
    if (v == T) return 1;
    lisp_type_error(fn, arg, v, "T or NIL");
}

void bind_geom_error(const char *fn, int code)
{
    /* kernel messages name no function: the Lisp name goes in front, once */
    const char *msg = geom_error_message();
    /* a Ctrl-C that stopped the kernel (or came while it failed otherwise) is the error */
    if (code == GEOM_EINTR || interrupt_pending()) {
        interrupt_clear();
        lisp_error("INTERACTIVE-INTERRUPT", "interrupted");
    }
    switch (code) {
    case GEOM_ENOMEM:
    case GEOM_ETOOBIG: lisp_error("STORAGE-CONDITION", "%s: %s", fn, msg);
    case GEOM_EIO:
    case GEOM_EFORMAT: lisp_error("FILE-ERROR", "%s: %s", fn, msg);
    default:           lisp_error("GEOMETRY-ERROR", "%s: %s", fn, msg);
    }
}
