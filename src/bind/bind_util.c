/* bind_util — argument conversion for the geometry builtins and the one place where kernel
 * error codes become Lisp conditions. */
#include "bind/bind.h"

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

double *bind_points(const char *fn, const char *arg, V list, int *n)
{
    intptr_t len = lisp_list_length(list);
    if (len < 0) lisp_type_error(fn, arg, list, "LIST of points");
    double *xyz = malloc(sizeof(double) * 3 * (len ? (size_t)len : 1));
    if (!xyz) lisp_error("STORAGE-CONDITION", "%s: out of memory", fn);
    int i = 0;
    for (V p = list; IS_CONS(p); p = CDR(p), i++) {
        /* bind_point may signal: free first by converting into a local, then copying */
        double q[3];
        int ok = 1;
        V pt = CAR(p);
        if (IS_VECTOR(pt) ? VEC(pt)->len != 3 : lisp_list_length(pt) != 3) ok = 0;
        if (!ok) { free(xyz); lisp_type_error(fn, arg, pt, "POINT (x y z)"); }
        for (int k = 0; k < 3; k++) {
            V c = IS_VECTOR(pt) ? VEC(pt)->items[k] : CAR(pt);
            if (!IS_VECTOR(pt)) pt = CDR(pt);
            if (!lisp_is_real(c)) { free(xyz); lisp_type_error(fn, arg, c, "REAL"); }
            q[k] = lisp_to_double(c);
            if (!isfinite(q[k])) { free(xyz); lisp_error("GEOMETRY-ERROR", "%s: %s has a coordinate that is not finite", fn, arg); }
        }
        memcpy(xyz + 3 * i, q, sizeof q);
    }
    *n = (int)len;
    return xyz;
}

char *bind_name(const char *fn, const char *arg, V v)
{
    const char *s;
    int from_symbol = 0;
    if (IS_STRING(v)) s = STR(v)->data;
    else if (IS_SYMBOL(v) && !NILP(v)) { s = STR(SYM(v)->name)->data; from_symbol = 1; }
    else lisp_type_error(fn, arg, v, "STRING or SYMBOL");
    char *copy = strdup(s);
    if (!copy) lisp_error("STORAGE-CONDITION", "%s: out of memory", fn);
    if (from_symbol)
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

int bind_axis(const char *fn, const char *arg, V v, double dir[3])
{
    static const char *names[3] = { "X", "Y", "Z" };
    if (IS_SYMBOL(v)) {
        for (int i = 0; i < 3; i++)
            if (v == lisp_keyword(names[i])) {
                dir[0] = dir[1] = dir[2] = 0;
                dir[i] = 1;
                return i;
            }
        lisp_type_error(fn, arg, v, "axis :X, :Y, :Z or a direction (x y z)");
    }
    bind_point(fn, arg, v, dir);
    double len = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    if (!(len > 1e-300)) lisp_error("GEOMETRY-ERROR", "%s: %s is a zero direction", fn, arg);
    for (int i = 0; i < 3; i++) dir[i] /= len;
    return -1;
}

int bind_flag(V v, int dflt)
{
    if (v == UNBOUND) return dflt;
    return !NILP(v);
}

void bind_geom_error(const char *fn, int code)
{
    const char *msg = geom_error_message();
    switch (code) {
    case GEOM_ENOMEM:
    case GEOM_ETOOBIG: lisp_error("STORAGE-CONDITION", "%s: %s", fn, msg);
    case GEOM_EIO:
    case GEOM_EFORMAT: lisp_error("FILE-ERROR", "%s: %s", fn, msg);
    default:           lisp_error("GEOMETRY-ERROR", "%s: %s", fn, msg);
    }
}
