/* dqs.c — unit dual quaternions: from and to rigid motions, dual linear blending, applying
 * to points (see dqs.h). */
#include "geom/dqs.h"

#include <math.h>
#include <string.h>

static void quat_normalise(double q[4])
{
    double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (n > 0)
        for (int i = 0; i < 4; i++) q[i] /= n;
}

void quat_from_matrix(const double r[9], double q[4])
{
    double m00 = r[0], m11 = r[4], m22 = r[8], tr = m00 + m11 + m22;
    if (tr >= m00 && tr >= m11 && tr >= m22) {
        double s = 2 * sqrt(1 + tr);                 /* 4 w */
        q[0] = s / 4;
        q[1] = (r[7] - r[5]) / s;
        q[2] = (r[2] - r[6]) / s;
        q[3] = (r[3] - r[1]) / s;
    } else if (m00 >= m11 && m00 >= m22) {
        double s = 2 * sqrt(1 + m00 - m11 - m22);    /* 4 x */
        q[0] = (r[7] - r[5]) / s;
        q[1] = s / 4;
        q[2] = (r[1] + r[3]) / s;
        q[3] = (r[2] + r[6]) / s;
    } else if (m11 >= m22) {
        double s = 2 * sqrt(1 - m00 + m11 - m22);    /* 4 y */
        q[0] = (r[2] - r[6]) / s;
        q[1] = (r[1] + r[3]) / s;
        q[2] = s / 4;
        q[3] = (r[5] + r[7]) / s;
    } else {
        double s = 2 * sqrt(1 - m00 - m11 + m22);    /* 4 z */
        q[0] = (r[3] - r[1]) / s;
        q[1] = (r[2] + r[6]) / s;
        q[2] = (r[5] + r[7]) / s;
        q[3] = s / 4;
    }
    if (q[0] < 0)
        for (int i = 0; i < 4; i++) q[i] = -q[i];
    quat_normalise(q);
}

void quat_to_matrix(const double q0[4], double r[9])
{
    double q[4] = {q0[0], q0[1], q0[2], q0[3]};
    if (q[0] == 0 && q[1] == 0 && q[2] == 0 && q[3] == 0) q[0] = 1;
    quat_normalise(q);
    double w = q[0], x = q[1], y = q[2], z = q[3];
    r[0] = 1 - 2 * (y * y + z * z); r[1] = 2 * (x * y - w * z);     r[2] = 2 * (x * z + w * y);
    r[3] = 2 * (x * y + w * z);     r[4] = 1 - 2 * (x * x + z * z); r[5] = 2 * (y * z - w * x);
    r[6] = 2 * (x * z - w * y);     r[7] = 2 * (y * z + w * x);     r[8] = 1 - 2 * (x * x + y * y);
}

void dq_from_rigid(const double r[9], const double t[3], DualQuat *out)
{
    double *q = out->r, *d = out->d;
    quat_from_matrix(r, q);
    /* d = 1/2 (0, t) q: scalar -t.v, vector s t + t x v */
    d[0] = -0.5 * (t[0] * q[1] + t[1] * q[2] + t[2] * q[3]);
    d[1] = 0.5 * (q[0] * t[0] + t[1] * q[3] - t[2] * q[2]);
    d[2] = 0.5 * (q[0] * t[1] + t[2] * q[1] - t[0] * q[3]);
    d[3] = 0.5 * (q[0] * t[2] + t[0] * q[2] - t[1] * q[1]);
}

/* 2 (s v_d - s_d v + v x v_d): the translation of a dual quaternion with unit real part */
static void dq_translation(const DualQuat *q, double t[3])
{
    const double *a = q->r, *b = q->d;
    t[0] = 2 * (a[0] * b[1] - b[0] * a[1] + a[2] * b[3] - a[3] * b[2]);
    t[1] = 2 * (a[0] * b[2] - b[0] * a[2] + a[3] * b[1] - a[1] * b[3]);
    t[2] = 2 * (a[0] * b[3] - b[0] * a[3] + a[1] * b[2] - a[2] * b[1]);
}

void dq_to_rigid(const DualQuat *q, double r[9], double t[3])
{
    DualQuat c = *q;
    double n2 = c.r[0] * c.r[0] + c.r[1] * c.r[1] + c.r[2] * c.r[2] + c.r[3] * c.r[3];
    if (n2 > 0 && n2 != 1) {
        double n = sqrt(n2);
        for (int i = 0; i < 4; i++) { c.r[i] /= n; c.d[i] /= n; }
    }
    quat_to_matrix(c.r, r);
    dq_translation(&c, t);
}

int dq_blend(int n, const DualQuat *q, const double *w, DualQuat *out)
{
    if (n < 1) return -1;
    DualQuat b;
    memset(&b, 0, sizeof b);
    const double *q0 = q[0].r;
    for (int i = 0; i < n; i++) {
        const double *qi = q[i].r;
        double dot = q0[0] * qi[0] + q0[1] * qi[1] + q0[2] * qi[2] + q0[3] * qi[3];
        double s = dot < 0 ? -w[i] : w[i];
        for (int k = 0; k < 4; k++) {
            b.r[k] += s * q[i].r[k];
            b.d[k] += s * q[i].d[k];
        }
    }
    double len = sqrt(b.r[0] * b.r[0] + b.r[1] * b.r[1] + b.r[2] * b.r[2] + b.r[3] * b.r[3]);
    if (!(len > 0) || !isfinite(len)) return -1;
    for (int k = 0; k < 4; k++) {
        b.r[k] /= len;
        b.d[k] /= len;
        if (!isfinite(b.d[k])) return -1;
    }
    *out = b;
    return 0;
}

void dq_apply(const DualQuat *q, const double p[3], double out[3])
{
    const double s = q->r[0], *v = q->r + 1;
    double t[3], c[3], e[3];
    dq_translation(q, t);
    /* c = v x p + s p, e = v x c */
    c[0] = v[1] * p[2] - v[2] * p[1] + s * p[0];
    c[1] = v[2] * p[0] - v[0] * p[2] + s * p[1];
    c[2] = v[0] * p[1] - v[1] * p[0] + s * p[2];
    e[0] = v[1] * c[2] - v[2] * c[1];
    e[1] = v[2] * c[0] - v[0] * c[2];
    e[2] = v[0] * c[1] - v[1] * c[0];
    for (int k = 0; k < 3; k++) out[k] = p[k] + 2 * e[k] + t[k];
}
