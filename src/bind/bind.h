/* bind.h — what the builtins over the geometry kernel share: the plate and solid object
 * types, argument conversion (points, names, axes) and the mapping of kernel error codes to
 * Lisp conditions. Checks happen here, once; the kernel may assume valid input. */
#ifndef DESSIN_BIND_H
#define DESSIN_BIND_H

#include "lisp/lisp.h"
#include "geom/mesh.h"

/* A point argument: a list (x y z) or a vector #(x y z) of finite reals. */
void bind_point(const char *fn, const char *arg, V v, double out[3]);
V    bind_make_point(const double p[3]);
/* The list (item(ctx, 0) ... item(ctx, n - 1)), made from the back; item may allocate. */
V    bind_list(int n, V (*item)(const void *ctx, int i), const void *ctx);
/* The list of the n points xyz[0..3n-1]; xyz must stay put (owned by a rooted object). */
V    bind_point_list(const double *xyz, int n);
/* The list of the n integers v[0..n-1] (face or vertex indices). */
V    bind_index_list(const int *v, int n);
/* A double, and a point (x y z), written as the printer writes them, without allocating
 * (for print functions and files written as Lisp forms). */
void bind_put_double(StrBuf *out, double d);
void bind_put_point(StrBuf *out, const double p[3]);
/* A list of points (rooted by the caller): returns a malloc'd array of 3*n doubles, n in *n. */
double *bind_points(const char *fn, const char *arg, V list, int *n);
/* A name: a string or a symbol other than NIL (symbols give their name in lower case).
 * bind_name returns a malloc'd copy; bind_name_text checks the same and returns the text as
 * it is, borrowed from V, for a look-up without regard to case that must not allocate. */
char *bind_name(const char *fn, const char *arg, V v);
const char *bind_name_text(const char *fn, const char *arg, V v);
/* A file name argument PATH: a non-empty string (its contents, owned by V). */
const char *bind_path(const char *fn, V v);
/* A finite real. */
double bind_real(const char *fn, const char *arg, V v);
/* A non-negative fixnum no greater than max. */
int bind_count(const char *fn, const char *arg, V v, int max);
/* The index 0..2 of the keyword :x, :y or :z; -1 for anything else. */
int bind_axis_keyword(V v);
/* An axis: :x :y :z or a direction (x y z); the unit direction in dir. Returns the axis index
 * 0..2 for :x :y :z, or -1 for a general direction. */
int bind_axis(const char *fn, const char *arg, V v, double dir[3]);
/* The face limit *max-faces* names (NIL or unbound: GEOM_MAX_FACES); anything but a positive
 * integer is a type-error naming fn. */
long long bind_max_faces(const char *fn);
/* A generalised boolean from an optional keyword value (UNBOUND gives dflt). */
int bind_flag(V v, int dflt);
/* A keyword value that must be T or NIL (UNBOUND gives dflt); anything else is a type-error. */
int bind_boolean(const char *fn, const char *arg, V v, int dflt);
/* Turn a kernel error code into the Lisp condition of its kind, "FN: message": the kernel's
 * message names no function, so FN (the Lisp name) stands in it once. */
_Noreturn void bind_geom_error(const char *fn, int code);
#define BIND_CHECK(fn, call) do { int rc_ = (call); if (rc_) bind_geom_error(fn, rc_); } while (0)

#endif
