/* bind_pose — posing from Lisp (README "Posing"): rotate-joint, pose, joint-angle, reset-pose,
 * joint-region-volume, move-vertex, skin-weights and the :lbs and :dqs methods. The muscle functions
 * are Lisp: they are all called first, so an error in one leaves the solid as it was. */
#include "bind/bind_types.h"
#include "bind/bind_init.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const axis_names[3] = { "X", "Y", "Z" };

static int axis_arg(const char *fn, V v)
{
    int axis = bind_axis_keyword(v);
    if (axis < 0) lisp_type_error(fn, "AXIS", v, "(MEMBER :X :Y :Z)");
    return axis;
}

/* Reads one muscle function's answer for axis (0-2), a property list, into e; fn and joint
 * name it. */
static void read_muscle_plist(const char *fn, const char *joint, int axis, V plist, MuscleEffect *e)
{
    static const char *const keys[] = { "PARENT-SHIFT", "CHILD-SHIFT", "PARENT-SCALE", "CHILD-SCALE",
                                        "PIVOT-SHIFT", "COEFFICIENT" };
    *e = muscle_effect_none();
    intptr_t len = lisp_list_length(plist);
    if (len < 0 || len % 2)
        lisp_error("GEOMETRY-ERROR", "%s: the muscle function of joint %s returned a value that is not a property list", fn, joint);
    for (V p = plist; IS_CONS(p); p = CDR(CDR(p))) {
        V key = CAR(p), val = CAR(CDR(p));
        int k = -1;
        for (int i = 0; i < 6; i++)
            if (key == lisp_keyword(keys[i])) k = i;
        if (k < 0)
            lisp_error("GEOMETRY-ERROR", "%s: the muscle function of joint %s returned an unknown key (expected :parent-shift :child-shift :parent-scale :child-scale :pivot-shift :coefficient)", fn, joint);
        if (k == 4) {
            int ok = lisp_list_length(val) == 3;
            V q = val;
            for (int i = 0; ok && i < 3; i++, q = CDR(q)) {
                ok = lisp_is_real(CAR(q)) && isfinite(lisp_to_double(CAR(q)));
                if (ok) e->pivot_shift[i] = lisp_to_double(CAR(q));
            }
            if (!ok)
                lisp_error("GEOMETRY-ERROR", "%s: the muscle function of joint %s returned a PIVOT-SHIFT that is not a list (dx dy dz) of finite reals", fn, joint);
            continue;
        }
        if (!lisp_is_real(val) || !isfinite(lisp_to_double(val)))
            lisp_error("GEOMETRY-ERROR", "%s: the muscle function of joint %s returned a %s that is not a finite real", fn, joint, keys[k]);
        double d = lisp_to_double(val);
        if ((k == 2 || k == 3) && !(d > 0))
            lisp_error("GEOMETRY-ERROR", "%s: the muscle function of joint %s returned a %s that is not positive", fn, joint, keys[k]);
        switch (k) {
        case 0: e->parent_shift = d; break;
        case 1: e->child_shift = d; break;
        case 2: e->parent_scale = d; break;
        case 3: e->child_scale = d; break;
        default: e->coefficient[axis] = d; e->coefficient_axes |= 1 << axis; break;
        }
    }
}

/* The summed muscle effect of every joint for the angles `angles` (3 per joint). Calls Lisp;
 * returns a malloc'd array the caller frees, NULL when the solid has no joints. */
static MuscleEffect *muscle_effects(const char *fn, SolidObj *s, const double *angles)
{
    int nj = s->m.njoints;
    if (nj == 0) return NULL;
    MuscleEffect *eff = lisp_cleanup_alloc(sizeof(MuscleEffect) * (size_t)nj, fn);
    for (int j = 0; j < nj; j++) {
        eff[j] = muscle_effect_none();
        V muscle = VEC(s->muscles)->items[j];
        if (NILP(muscle)) continue;
        for (int a = 0; a < 3; a++) {
            double deg = angles[3 * j + a];
            if (deg == 0) continue;
            V args[2] = { lisp_keyword(axis_names[a]), NIL };
            GC_PROTECT2(args[0], args[1]);
            args[1] = lisp_make_double(deg);
            V plist = NIL, cond = NIL;
            GC_PROTECT(plist);
            if (lisp_funcall_catching(muscle, 2, args, &plist, &cond)) {
                GC_PROTECT(cond);
                V msg = lisp_condition_message(cond);
                lisp_error(lisp_condition_type_name(cond), "%s: the muscle function of joint %s: %s",
                           fn, s->m.joints[j].name, STR(msg)->data);
            }
            MuscleEffect one;
            read_muscle_plist(fn, s->m.joints[j].name, a, plist, &one);
            GC_UNPROTECT(3);
            muscle_effect_add(&eff[j], &one);
        }
    }
    return lisp_cleanup_keep(eff);
}

/* Before posing: joints without their own :volume-level follow *volume-level*. */
static void apply_volume_level_default(const char *fn, SolidObj *s)
{
    V vl = bind_special("*VOLUME-LEVEL*");
    int level = 0;
    if (IS_FIXNUM(vl) && FIXNUM_VAL(vl) >= 0 && FIXNUM_VAL(vl) <= POSE_MAX_VOLUME_LEVEL) level = (int)FIXNUM_VAL(vl);
    else if (vl != UNBOUND && !NILP(vl))
        lisp_error("TYPE-ERROR", "%s: *VOLUME-LEVEL* must be an integer from 0 to %d", fn, POSE_MAX_VOLUME_LEVEL);
    BIND_CHECK(fn, pose_default_volume_level(&s->m, level));
}

static int method_arg(const char *fn, V v)
{
    if (v == UNBOUND || v == lisp_keyword("PLATES")) return POSE_PLATES;
    if (v == lisp_keyword("LBS")) return POSE_LBS;
    if (v == lisp_keyword("DQS")) return POSE_DQS;
    lisp_type_error(fn, "METHOD", v, "(MEMBER :PLATES :LBS :DQS)");
}

/* Poses s for the angles `angles` (3 per joint) by the method (PoseMethod; lbs is that
 * number); on failure the solid keeps its angles and pose (pose_set). */
static void repose(const char *fn, SolidObj *s, const double *angles, int lbs)
{
    /* a bad *volume-level* signals before the muscle effects are allocated; the muscle
     * functions may signal too: call them all before the pose of the solid changes */
    if (!lbs) apply_volume_level_default(fn, s);
    MuscleEffect *eff = lbs ? NULL : muscle_effects(fn, s, angles);
    int rc = pose_set(&s->m, angles, lbs, eff, &s->lbs);
    free(eff);
    if (rc) bind_geom_error(fn, rc);
    s->lbs_posed = lbs;
}

/* The solid's current angles, copied (3 per joint) into scratch memory. */
static double *current_angles(const char *fn, const SolidObj *s)
{
    int nj = s->m.njoints;
    double *a = lisp_cleanup_alloc(sizeof(double) * 3 * (size_t)nj, fn);
    for (int j = 0; j < nj; j++) memcpy(a + 3 * j, s->m.joints[j].angle, sizeof(double) * 3);
    return a;
}

void bind_repose(const char *fn, SolidObj *s, int lbs)
{
    double *angles = current_angles(fn, s);
    repose(fn, s, angles, lbs);
    lisp_cleanup_done(angles);
}

/* Checks an angle against the joint's axes and limits (pose_set_angle's rule) on a scratch
 * copy of the angles. */
static void check_angle(const char *fn, SolidObj *s, int j, int axis, double deg, double *angles)
{
    int rc = pose_check_angle(&s->m, j, axis, deg);
    if (rc) bind_geom_error(fn, rc);
    angles[3 * j + axis] = deg;
}

/* Sets one joint angle from (solid joint axis degrees) in argv and reposes: the work of
 * ROTATE-JOINT and of (setf joint-angle). */
static void set_joint_angle(const char *fn, V *argv, int lbs)
{
    SolidObj *s = bind_solid_arg(fn, "SOLID", argv[0]);
    int j = bind_joint_arg(fn, s, argv[1]);
    int axis = axis_arg(fn, argv[2]);
    double deg = bind_real(fn, "DEGREES", argv[3]);
    double *angles = current_angles(fn, s);
    check_angle(fn, s, j, axis, deg, angles);
    repose(fn, s, angles, lbs);
    lisp_cleanup_done(angles);
    bind_count_solid(argv[0]);   /* posing by :lbs or :dqs may have made the weights */
}

DEFUN("ROTATE-JOINT", rotate_joint, 4, -1, "(solid joint axis degrees &key (method :plates))",
      "Set JOINT's angle about AXIS (:x :y :z of the joint frame, which moves with the parent\n"
      "part) to DEGREES from the rest pose, and repose SOLID from its rest positions, joints\n"
      "from the trunk outward: the child parts turn about the pivot, the joint ring by the\n"
      "coefficient times the angle, the muscle function shifts and scales the connection\n"
      "plates, and the control plates scale to keep each joint region's rest volume.\n"
      "METHOD :lbs poses by linear blend skinning instead, for comparison, and :dqs by\n"
      "dual-quaternion skinning (the same weights, the two rigid motions blended as unit dual\n"
      "quaternions: no collapse at a twist, no volume holding). Returns SOLID.")
{
    V kv[1];
    lisp_keys(self, argc, argv, 4, kv);
    set_joint_angle(self->name, argv, method_arg(self->name, kv[0]));
    return argv[0];
}

DEFUN("POSE", pose, 2, -1, "(solid settings &key (method :plates))",
      "Set several joint angles at once -- SETTINGS is a list of (joint axis degrees) -- and\n"
      "repose SOLID once, by METHOD as for ROTATE-JOINT. Returns SOLID.")
{
    V kv[1];
    lisp_keys(self, argc, argv, 2, kv);
    SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    int lbs = method_arg(self->name, kv[0]);
    if (lisp_list_length(argv[1]) < 0) lisp_type_error(self->name, "SETTINGS", argv[1], "LIST of (joint axis degrees)");
    for (V l = argv[1]; IS_CONS(l); l = CDR(l))
        if (lisp_list_length(CAR(l)) != 3) lisp_type_error(self->name, "SETTINGS", CAR(l), "(joint axis degrees)");
    double *angles = current_angles(self->name, s);
    for (V l = argv[1]; IS_CONS(l); l = CDR(l)) {
        V e = CAR(l);
        int j = bind_joint_arg(self->name, s, CAR(e));
        int axis = axis_arg(self->name, CAR(CDR(e)));
        double deg = bind_real(self->name, "DEGREES", CAR(CDR(CDR(e))));
        check_angle(self->name, s, j, axis, deg, angles);
    }
    repose(self->name, s, angles, lbs);
    bind_count_solid(argv[0]);
    return argv[0];
}

DEFUN("JOINT-ANGLE", joint_angle, 3, 3, "(solid joint axis)",
      "Return JOINT's current angle about AXIS in degrees, from the rest pose.")
{
    SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    int j = bind_joint_arg(self->name, s, argv[1]);
    int axis = axis_arg(self->name, argv[2]);
    double a = s->m.joints[j].angle[axis];
    if (a == floor(a) && fabs(a) < 1e15) return MAKE_FIXNUM((intptr_t)a);
    return lisp_make_double(a);
}

DEFUN("%SET-JOINT-ANGLE", setf_joint_angle, 4, 4, "(solid joint axis degrees)",
      "The setf expander of JOINT-ANGLE: (setf (joint-angle S J AXIS) DEG) is\n"
      "(rotate-joint S J AXIS DEG) by the plate method, and returns DEG.")
{
    set_joint_angle("(SETF JOINT-ANGLE)", argv, 0);
    return argv[3];
}

DEFUN("RESET-POSE", reset_pose, 1, 1, "(solid)",
      "Set every joint angle of SOLID to 0 and its posed positions to the rest positions.\n"
      "Returns SOLID.")
{
    SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    pose_reset(&s->m);
    s->lbs_posed = 0;
    return argv[0];
}

DEFUN("JOINT-REGION-VOLUME", joint_region_volume_, 2, -1, "(solid joint &key level rest)",
      "Return the volume posing holds for JOINT, as posed now (REST true: at rest), at\n"
      "subdivision level LEVEL (default the joint's volume level). At level 0, that of its\n"
      "region: the closed polyhedron of the rings from just beyond the parent part's control\n"
      "plate to just beyond the child part's, capped flat. At level K > 0, that of its zone of\n"
      "the level-K surface, closed by caps that cancel between neighbouring zones, so that the\n"
      "zones' volumes sum to the whole level-K surface's.")
{
    V kv[2];
    lisp_keys(self, argc, argv, 2, kv);
    SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    int j = bind_joint_arg(self->name, s, argv[1]);
    int level = -1;
    if (kv[0] != UNBOUND && !NILP(kv[0])) level = bind_count(self->name, "LEVEL", kv[0], POSE_MAX_VOLUME_LEVEL);
    else apply_volume_level_default(self->name, s);
    double vol;
    BIND_CHECK(self->name,
               joint_region_volume(&s->m, j, level, bind_flag(kv[1], 0) ? s->m.rest : NULL, &vol));
    return lisp_make_double(vol);
}

DEFUN("MOVE-VERTEX", move_vertex, 5, 5, "(solid index dx dy dz)",
      "Move the rest position of SOLID's vertex INDEX by (DX DY DZ) and repose: the paper\n"
      "fixes odd faces by picking a vertex and moving it. Returns SOLID.")
{
    SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    if (!IS_FIXNUM(argv[1]) || FIXNUM_VAL(argv[1]) < 0 || FIXNUM_VAL(argv[1]) >= s->m.mesh.nv)
        lisp_type_error(self->name, "INDEX", argv[1], "vertex index of the solid");
    double d[3];
    d[0] = bind_real(self->name, "DX", argv[2]);
    d[1] = bind_real(self->name, "DY", argv[3]);
    d[2] = bind_real(self->name, "DZ", argv[4]);
    double *angles = current_angles(self->name, s);
    if (!s->lbs_posed) apply_volume_level_default(self->name, s);
    MuscleEffect *eff = s->lbs_posed ? NULL : muscle_effects(self->name, s, angles);
    int rc = pose_move_vertex(&s->m, (int)FIXNUM_VAL(argv[1]), d, eff);
    free(eff);
    if (rc == 0 && s->lbs_posed) {
        lbs_weights_free(&s->lbs);
        rc = pose_skin(&s->m, s->lbs_posed, &s->lbs);
    }
    if (rc) bind_geom_error(self->name, rc);
    bind_count_solid(argv[0]);
    return argv[0];
}

DEFUN("SKIN-WEIGHTS", skin_weights, 1, -1, "(solid &key falloff)",
      "Compute SOLID's skinning weights, used by (rotate-joint ... :method :lbs) and :dqs:\n"
      "each vertex follows its part's nearest joint with weight w = smoothstep(t/FALLOFF + 1/2)\n"
      "for the child's transform, t its distance from the joint ring along the child part's\n"
      "axis. FALLOFF (default: per joint, the distance between its two connection rings) is\n"
      "the width of the blend band. Returns a vector of the weights, one per vertex.")
{
    V kv[1];
    lisp_keys(self, argc, argv, 1, kv);
    SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    double falloff = 0;
    if (kv[0] != UNBOUND && !NILP(kv[0])) {
        falloff = bind_real(self->name, "FALLOFF", kv[0]);
        if (!(falloff > 0)) lisp_error("GEOMETRY-ERROR", "%s: FALLOFF must be positive", self->name);
    }
    LbsWeights w;
    BIND_CHECK(self->name, lbs_weights(&s->m, falloff, &w));
    lbs_weights_free(&s->lbs);
    s->lbs = w;
    bind_count_solid(argv[0]);
    V vec = lisp_make_vector((size_t)w.nv, NIL);
    GC_PROTECT(vec);
    for (int i = 0; i < w.nv; i++) {
        V d = lisp_make_double(w.w[i]);
        VEC(vec)->items[i] = d;
    }
    GC_UNPROTECT(1);
    return vec;
}

DEFUN("JOINT-PIVOT", joint_pivot, 2, 2, "(solid joint)",
      "Return the pivot (x y z) of SOLID's JOINT (a name, without regard to case) as posed\n"
      "now: its rest pivot carried by the parent part's motion (the joint's own angles turn\n"
      "the child about it and do not move it).")
{
    SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    int j = bind_joint_arg(self->name, s, argv[1]);
    double p[3];
    BIND_CHECK(self->name, pose_joint_frame(&s->m, j, NULL, p));
    return bind_make_point(p);
}

void init_bind_pose(void)
{
    REGISTER(rotate_joint);
    REGISTER(pose);
    REGISTER(joint_angle);
    REGISTER(setf_joint_angle);
    REGISTER(reset_pose);
    REGISTER(joint_region_volume_);
    REGISTER(move_vertex);
    REGISTER(skin_weights);
    REGISTER(joint_pivot);
    bind_define_special("*VOLUME-LEVEL*", MAKE_FIXNUM(0),
                        "The subdivision level whose joint-region volume posing holds, for joints\n"
                        "made without :volume-level. 0, the default, is the paper's rule.");
}
