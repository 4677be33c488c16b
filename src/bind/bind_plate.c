/* bind_plate — the plate builtins (README "Modelling") (plate, regular-plate, the plate-* readers,
 * resample-plate) and the rigid transforms translate/scale/rotate shared with solids. */
#include "bind/bind_types.h"
#include "bind/bind_init.h"
#include "geom/measure.h"

#include <stdlib.h>
#include <string.h>

DEFUN("PLATE", plate, 1, -1, "(points &key center control)",
      "Return a plate through POINTS, a list of at least three points (x y z), in order.\n"
      "Its centroid is the mean of the points unless CENTER is given; CONTROL true makes\n"
      "it a deformation-control plate. Repeated consecutive points, collinear points and\n"
      "non-finite coordinates are a geometry-error.")
{
    V kv[2];
    lisp_keys(self, argc, argv, 1, kv);
    double c[3], *cp = NULL;
    if (kv[0] != UNBOUND && !NILP(kv[0])) { bind_point(self->name, "CENTER", kv[0], c); cp = c; }
    int control = bind_boolean(self->name, "CONTROL", kv[1], 0);
    int n;
    double *xyz = bind_points(self->name, "POINTS", argv[0], &n);
    if (n < 3) {
        free(xyz);
        lisp_error("GEOMETRY-ERROR", "%s: POINTS has %d points; a plate needs at least 3", self->name, n);
    }
    Plate p;
    int rc = plate_check_points(NULL, xyz, n);
    if (rc == 0) rc = plate_make(xyz, n, cp, control, &p);
    free(xyz);
    if (rc) bind_geom_error(self->name, rc);
    return bind_wrap_plate(&p);
}

DEFUN("REGULAR-PLATE", regular_plate, 2, -1,
      "(n radius &key center normal radius-y start-angle control)",
      "Return a regular N-gon plate of RADIUS (an ellipse of semi-axes RADIUS and RADIUS-Y)\n"
      "in the plane through CENTER (default (0 0 0)) perpendicular to NORMAL (default\n"
      "(0 0 1)), its points counter-clockwise seen from the side NORMAL points to, the first\n"
      "at START-ANGLE degrees (default 0) from the plane's u axis: the world x axis projected\n"
      "into the plane (the world y axis when the normal is near x).")
{
    V kv[5];
    lisp_keys(self, argc, argv, 2, kv);
    int n = bind_count(self->name, "N", argv[0], PLATE_MAX_POINTS);
    if (n < 3) lisp_error("GEOMETRY-ERROR", "%s: N is %d; a plate needs at least 3 points", self->name, n);
    double r = bind_real(self->name, "RADIUS", argv[1]);
    if (!(r > 0)) lisp_error("GEOMETRY-ERROR", "%s: RADIUS must be positive", self->name);
    double c[3] = { 0, 0, 0 }, nrm[3] = { 0, 0, 1 };
    if (kv[0] != UNBOUND) bind_point(self->name, "CENTER", kv[0], c);
    if (kv[1] != UNBOUND) bind_point(self->name, "NORMAL", kv[1], nrm);
    double ry = 0, start = 0;
    if (kv[2] != UNBOUND && !NILP(kv[2])) {
        ry = bind_real(self->name, "RADIUS-Y", kv[2]);
        if (!(ry > 0)) lisp_error("GEOMETRY-ERROR", "%s: RADIUS-Y must be positive", self->name);
    }
    if (kv[3] != UNBOUND) start = bind_real(self->name, "START-ANGLE", kv[3]);
    Plate p;
    int rc = plate_regular(n, r, ry, c, nrm, start, bind_boolean(self->name, "CONTROL", kv[4], 0), &p);
    if (rc) bind_geom_error(self->name, rc);
    return bind_wrap_plate(&p);
}

DEFUN("PLATE-POINTS", plate_points, 1, 1, "(plate)",
      "Return the list of PLATE's points (x y z), in order.")
{
    const Plate *p = bind_plate_arg(self->name, "PLATE", argv[0]);
    return bind_point_list(p->xyz, p->n);
}

DEFUN("PLATE-CENTER", plate_center, 1, 1, "(plate)", "Return PLATE's centroid (x y z).")
{
    return bind_make_point(bind_plate_arg(self->name, "PLATE", argv[0])->center);
}

DEFUN("PLATE-SIZE", plate_size_, 1, 1, "(plate)", "Return the number of PLATE's points.")
{
    return MAKE_FIXNUM(bind_plate_arg(self->name, "PLATE", argv[0])->n);
}

DEFUN("PLATE-NORMAL", plate_normal_, 1, 1, "(plate)",
      "Return PLATE's unit Newell normal (x y z): its points run counter-clockwise seen from\n"
      "the side it points to.")
{
    double nrm[3];
    plate_normal(bind_plate_arg(self->name, "PLATE", argv[0]), nrm);
    return bind_make_point(nrm);
}

DEFUN("PLATE-CONTROL-P", plate_control_p, 1, 1, "(plate)",
      "Return T if PLATE is a deformation-control plate, else NIL.")
{
    return BOOL(bind_plate_arg(self->name, "PLATE", argv[0])->control);
}

DEFUN("RESAMPLE-PLATE", resample_plate, 2, 2, "(plate n)",
      "Return a plate with the same outline as PLATE and N points: new points go on the\n"
      "longest edges first, or points are removed at the shortest edges first, as the paper\n"
      "matches connection faces of different vertex counts.")
{
    const Plate *p = bind_plate_arg(self->name, "PLATE", argv[0]);
    int n = bind_count(self->name, "N", argv[1], PLATE_MAX_POINTS);
    if (n < 3) lisp_error("GEOMETRY-ERROR", "%s: N is %d; a plate needs at least 3 points", self->name, n);
    Plate q;
    BIND_CHECK(self->name, plate_resample(p, n, &q));
    return bind_wrap_plate(&q);
}

/* ----- rigid transforms of plates and solids ---------------------------------------------- */

/* A fresh copy of a plate or solid argument, for a transform to change. */
static V copy_object(const char *fn, V x)
{
    if (IS_OPAQUE_OF(x, &plate_type)) {
        Plate q;
        BIND_CHECK(fn, plate_copy(OPAQUE_DATA(x), &q));
        return bind_wrap_plate(&q);
    }
    if (IS_OPAQUE_OF(x, &solid_type)) {
        const SolidObj *s = OPAQUE_DATA(x);
        Model m;
        BIND_CHECK(fn, model_copy(&s->m, &m));
        return bind_wrap_solid_like(&m, s);
    }
    lisp_type_error(fn, "X", x, "PLATE or SOLID");
}

DEFUN("TRANSLATE", translate, 4, 4, "(x dx dy dz)",
      "Return a new plate or solid: X moved by (DX DY DZ). X is unchanged.")
{
    double d[3];
    for (int i = 0; i < 3; i++) d[i] = bind_real(self->name, i == 0 ? "DX" : i == 1 ? "DY" : "DZ", argv[1 + i]);
    V r = copy_object(self->name, argv[0]);
    if (IS_OPAQUE_OF(r, &plate_type)) BIND_CHECK(self->name, plate_translate(OPAQUE_DATA(r), d));
    else BIND_CHECK(self->name, model_translate(&((SolidObj *)OPAQUE_DATA(r))->m, d));
    return r;
}

DEFUN("SCALE", scale, 2, -1, "(x s &key center)",
      "Return a new plate or solid: X scaled by S about CENTER (default X's centroid).\n"
      "S must be non-zero; a negative S mirrors X. X is unchanged.")
{
    V kv[1];
    lisp_keys(self, argc, argv, 2, kv);
    double s = bind_real(self->name, "S", argv[1]);
    if (s == 0) lisp_error("GEOMETRY-ERROR", "%s: S must be non-zero", self->name);
    double c[3];
    int have_c = kv[0] != UNBOUND && !NILP(kv[0]);
    if (have_c) bind_point(self->name, "CENTER", kv[0], c);
    V r = copy_object(self->name, argv[0]);
    if (IS_OPAQUE_OF(r, &plate_type)) {
        Plate *p = OPAQUE_DATA(r);
        BIND_CHECK(self->name, plate_scale(p, s, have_c ? c : p->center));
    } else {
        Model *m = &((SolidObj *)OPAQUE_DATA(r))->m;
        if (!have_c) mesh_centroid(&m->mesh, c);
        BIND_CHECK(self->name, model_scale(m, s, c));
    }
    return r;
}

DEFUN("ROTATE", rotate, 3, -1, "(x axis degrees &key center)",
      "Return a new plate or solid: X turned by DEGREES about AXIS (:x, :y, :z or a direction\n"
      "(x y z)) through CENTER (default X's centroid), counter-clockwise seen from the\n"
      "positive end of the axis. X is unchanged.")
{
    V kv[1];
    lisp_keys(self, argc, argv, 3, kv);
    double axis[3], c[3];
    bind_axis(self->name, "AXIS", argv[1], axis);
    double deg = bind_real(self->name, "DEGREES", argv[2]);
    int have_c = kv[0] != UNBOUND && !NILP(kv[0]);
    if (have_c) bind_point(self->name, "CENTER", kv[0], c);
    V r = copy_object(self->name, argv[0]);
    if (IS_OPAQUE_OF(r, &plate_type)) {
        Plate *p = OPAQUE_DATA(r);
        BIND_CHECK(self->name, plate_rotate(p, axis, deg, have_c ? c : p->center));
    } else {
        Model *m = &((SolidObj *)OPAQUE_DATA(r))->m;
        if (!have_c) mesh_centroid(&m->mesh, c);
        BIND_CHECK(self->name, model_rotate(m, axis, deg, c));
    }
    return r;
}

void init_bind_plate(void)
{
    REGISTER(plate);
    REGISTER(regular_plate);
    REGISTER(plate_points);
    REGISTER(plate_center);
    REGISTER(plate_size_);
    REGISTER(plate_normal_);
    REGISTER(plate_control_p);
    REGISTER(resample_plate);
    REGISTER(translate);
    REGISTER(scale);
    REGISTER(rotate);
}
