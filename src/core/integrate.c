/* SPDX-License-Identifier: MIT */
/* gaitdyn: fixed-step integrators of the per-sample core: classical RK4 and
 * semi-implicit Euler, with non-finite detection counted in the data. */
#include <math.h>

#include "gaitdyn/core/damper.h"
#include "gaitdyn/core/dynamics.h"
#include "dynamics_internal.h"
#include "internal.h"

/* the new state's knee against the model's valid range (numerical health is
 * data: counted, never an error) */
static void knee_check(const gdModel* m, gdData* d) {
  const double k = d->q[0] + d->q[1];
  if (k < m->knee_min || k > m->knee_max) gdi_warning(d->warning, GD_WARN_KNEE_RANGE, d->index);
  if (k < 0.0) gdi_warning(d->warning, GD_WARN_HYPEREXTENSION, d->index);
}

/* validate the step length */
static int bad_dt(double dt) { return !(dt > 0.0) || !isfinite(dt); }

/*-------------------------------------------------------------------- RK4 */

/* The four stages evaluate gd_forward (gd_lagrange, gd_passive, the 2x2
 * solve) fused: the same equations, with what the inputs held over the step
 * fix computed once per step (damper force coefficient, clamped valve,
 * sin/cos β) and the trigonometry shared: sin/cos of θt and θs per stage,
 * θk = θt + θs and the damper angle γ = β + θk by the angle-addition
 * formulas. Stages 2-4 sit at q0 + δ with |δ| <= dt·|θ̇| (about 0.01 rad):
 * their sines and cosines rotate those of the stage 1 by δ (Taylor series of
 * sin δ and 1 − cos δ, below 1e-19 truncation for |δ| <= 1/32; beyond, the
 * kernel of trig_internal.h). */

/* what the held inputs fix for one step */
typedef struct rk4Const {
  double d11, d22, h, g1, g2; /* the model's derived constants */
  double det_min;             /* 1e-12 · |d11 d22| (gd_forward's singularity test) */
  double tau_hip, tau_knee;
  int hip_moving;            /* hip_acc != 0 */
  double mom1, mom2, gy, ax; /* hip pseudo-forces (hip_moving) */
  int law;                   /* damper law (GD_DAMPER_NONE: no damper) */
  int valve_clamped;         /* the valve opening was clamped (counted per stage) */
  double cb, sb;             /* cos β, sin β */
  double s2b2, sb2, sbp;     /* s² + b², 2 s b, s b */
  double kf;                 /* N/(m/s) (viscous) or N/(m/s)² (orifice) */
  double fric;               /* N, seal friction (0 = off) */
} rk4Const;

/* finite test of four values: x − x is 0 for every finite x, NaN for NaN and ±Inf */
#define FINITE4(a, b, c, e) (((a) - (a)) + ((b) - (b)) + ((c) - (c)) + ((e) - (e)) == 0.0)

/* one stage at (q, qd) with sc = sin/cos of q: the body of gd_forward.
 * Writes the accelerations into qdd; with out (stage 1, whose state the
 * step has tested finite) also M, c, g, tau_damper and qdd of out. Stages
 * 2-4 skip gd_forward's test of a finite state: a NaN or Inf there makes det
 * or the accelerations non-finite, which returns the same GD_ERR_NONFINITE
 * with the same single warning; only the valve warning, counted by
 * gd_passive after that test, needs it. */
static GDI_ALWAYS_INLINE gdStatus stage(const rk4Const* k, gdData* d, const double q[2],
                                        const double qd[2], const double sc[4], double qdd[2],
                                        gdData* out) {
  const double st = sc[0], ct = sc[1], ss = sc[2], cs = sc[3];
  /* θk = θt + θs */
  const double sk = st * cs + ct * ss, ck = ct * cs - st * ss;

  /* gd_lagrange */
  const double m12 = -k->h * ck;
  const double c0 = k->h * sk * qd[1] * qd[1];
  const double c1 = k->h * sk * qd[0] * qd[0];
  double g0, g1;
  if (!k->hip_moving) {
    g0 = k->g1 * st;
    g1 = k->g2 * ss;
  } else {
    g0 = k->mom1 * (k->gy * st + k->ax * ct);
    g1 = k->mom2 * (k->gy * ss - k->ax * cs);
  }

  /* gd_passive: τd = F(r θ̇k) r, r = s b sin γ / ℓ, ℓ² = s² + b² − 2 s b cos γ */
  double td = 0.0;
  if (k->law != GD_DAMPER_NONE) {
    if (k->valve_clamped && (out || FINITE4(q[0], q[1], qd[0], qd[1])))
      gdi_warning(d->warning, GD_WARN_VALVE, d->index);
    const double cg = k->cb * ck - k->sb * sk, sg = k->sb * ck + k->cb * sk;
    const double l2 = k->s2b2 - k->sb2 * cg;
    const double l = l2 > 0.0 ? sqrt(l2) : 0.0;
    const double r = l > 0.0 ? k->sbp * sg / l : 0.0;
    const double xdot = r * (qd[0] + qd[1]);
    double f = 0.0;
    if (k->law == GD_DAMPER_VISCOUS)
      f = -k->kf * xdot;
    else if (k->law == GD_DAMPER_ORIFICE)
      f = -k->kf * xdot * fabs(xdot);
    if (k->law == GD_DAMPER_VISCOUS || k->law == GD_DAMPER_ORIFICE) {
      if (k->fric > 0.0) {
        /* tanh rounds to ±1 beyond |v| = 19.1 (libm returns ±1 there too) */
        const double v = xdot / GD_DAMPER_FRICTION_SPEED;
        f -= k->fric * (fabs(v) >= 22.0 ? copysign(1.0, v) : tanh(v));
      }
      td = f * r + 0.0; /* no -0 at rest */
    }
  }

  /* Γ − c − g and Cramer's rule (gd_forward) */
  const double tk = k->tau_knee + td;
  const double r0 = k->tau_hip + tk - c0 - g0;
  const double r1 = tk - c1 - g1;
  const double det = k->d11 * k->d22 - m12 * m12;
  if (out) {
    out->M[0] = k->d11, out->M[1] = m12, out->M[2] = m12, out->M[3] = k->d22;
    out->c[0] = c0, out->c[1] = c1;
    out->g[0] = g0, out->g[1] = g1;
    out->tau_damper = td;
  }
  if (!(det > k->det_min)) {
    gdi_warning(d->warning, isfinite(det) ? GD_WARN_SINGULAR : GD_WARN_NONFINITE, d->index);
    return isfinite(det) ? GD_ERR_SINGULAR : GD_ERR_NONFINITE;
  }
  const double a0 = (k->d22 * r0 - m12 * r1) / det;
  const double a1 = (k->d11 * r1 - m12 * r0) / det;
  if (!(a0 - a0 + (a1 - a1) == 0.0)) { /* NaN or Inf */
    gdi_warning(d->warning, GD_WARN_NONFINITE, d->index);
    return GD_ERR_NONFINITE;
  }
  qdd[0] = a0, qdd[1] = a1;
  if (out) out->qdd[0] = a0, out->qdd[1] = a1;
  return GD_OK;
}

/* sin/cos of q0 + δ from those of q0 (s0, c0) */
static GDI_ALWAYS_INLINE void rotate(double s0, double c0, double dl, double* s, double* c) {
  const double z = dl * dl;
  /* sin δ and ε = 1 − cos δ */
  const double sd = dl + dl * z * (-0x1.5555555555555p-3 +
                                   z * (0x1.1111111111111p-7 + z * -0x1.a01a01a01a01ap-13));
  const double e = z * (0.5 - z * (0x1.5555555555555p-5 +
                                   z * (-0x1.6c16c16c16c17p-10 + z * 0x1.a01a01a01a01ap-16)));
  *s = s0 + (c0 * sd - s0 * e);
  *c = c0 - (s0 * sd + c0 * e);
}

/* sin/cos of the stage's q = q0 + δ */
static GDI_ALWAYS_INLINE void stage_trig(const double sc0[4], const double q0[2], const double q[2],
                              double sc[4]) {
  const double d0 = q[0] - q0[0], d1 = q[1] - q0[1];
  if (fabs(d0) <= 0x1p-5 && fabs(d1) <= 0x1p-5) {
    rotate(sc0[0], sc0[1], d0, &sc[0], &sc[1]);
    rotate(sc0[2], sc0[3], d1, &sc[2], &sc[3]);
  } else {
    gdi_sincos_q(q, sc);
  }
}

gdStatus gdi_integrate_rk4_sc(const gdModel* m, gdData* d, double dt, const double sc0[4],
                              double sc_end[4], const double beta_sc[2], int sc_end_rotate) {
  if (bad_dt(dt)) return GD_ERR_ARG;
  /* the held inputs must be finite (gd_forward's test, once) */
  if (!FINITE4(d->tau_hip, d->tau_knee, d->hip_acc[0], d->hip_acc[1]) ||
      !FINITE4(d->q[0], d->q[1], d->qd[0], d->qd[1])) {
    gdi_warning(d->warning, GD_WARN_NONFINITE, d->index);
    return GD_ERR_NONFINITE;
  }

  /* constants of the step */
  rk4Const k;
  k.d11 = m->d11, k.d22 = m->d22, k.h = m->h, k.g1 = m->g1, k.g2 = m->g2;
  k.det_min = 1e-12 * fabs(m->d11 * m->d22);
  k.tau_hip = d->tau_hip, k.tau_knee = d->tau_knee;
  k.hip_moving = !(d->hip_acc[0] == 0.0 && d->hip_acc[1] == 0.0);
  k.mom1 = m->thigh.mass * m->thigh.com + m->shank.mass * m->thigh.length;
  k.mom2 = m->shank.mass * m->shank.com;
  k.gy = m->gravity + d->hip_acc[1], k.ax = d->hip_acc[0];
  const gdDamper* dp = &m->damper;
  k.law = dp->law;
  k.valve_clamped = 0;
  k.kf = k.fric = 0.0;
  k.cb = k.sb = k.s2b2 = k.sb2 = k.sbp = 0.0;
  if (dp->law != GD_DAMPER_NONE) {
    /* the valve opening clamped to [min_opening, 1] (damper.c) */
    const double lo = dp->min_opening > 0.0 && dp->min_opening <= 1.0 ? dp->min_opening : 1e-3;
    const double u = !(d->valve >= lo) ? lo : d->valve > 1.0 ? 1.0 : d->valve;
    k.valve_clamped = u != d->valve;
    if (beta_sc)
      k.sb = beta_sc[0], k.cb = beta_sc[1];
    else
      gdi_sincos(dp->beta, &k.sb, &k.cb);
    k.s2b2 = dp->s * dp->s + dp->b * dp->b;
    k.sb2 = 2.0 * dp->s * dp->b;
    k.sbp = dp->s * dp->b;
    if (dp->law == GD_DAMPER_VISCOUS) {
      k.kf = dp->viscous / u;
    } else if (dp->law == GD_DAMPER_ORIFICE) {
      const double a = u * dp->orifice_area;
      k.kf = dp->density * dp->piston_area * dp->piston_area * dp->piston_area /
             (2.0 * dp->discharge * dp->discharge * a * a);
    }
    k.fric = dp->friction;
  }

  /* stage 1 at the start of the step also fills d's derived fields */
  const double q0[2] = {d->q[0], d->q[1]}, v0[2] = {d->qd[0], d->qd[1]};
  double k1a[2], k2a[2], k3a[2], k4a[2], q[2], sc[4];
  gdStatus st = stage(&k, d, q0, v0, sc0, k1a, d);
  if (st != GD_OK) return st;

  /* stage 2 at the midpoint along k1 */
  const double h2 = 0.5 * dt;
  double k2v[2], k3v[2], k4v[2];
  for (int i = 0; i < 2; i++) q[i] = q0[i] + h2 * v0[i], k2v[i] = v0[i] + h2 * k1a[i];
  stage_trig(sc0, q0, q, sc);
  if ((st = stage(&k, d, q, k2v, sc, k2a, NULL)) != GD_OK) return st;

  /* stage 3 at the midpoint along k2 */
  for (int i = 0; i < 2; i++) q[i] = q0[i] + h2 * k2v[i], k3v[i] = v0[i] + h2 * k2a[i];
  stage_trig(sc0, q0, q, sc);
  if ((st = stage(&k, d, q, k3v, sc, k3a, NULL)) != GD_OK) return st;

  /* stage 4 at the end along k3 */
  for (int i = 0; i < 2; i++) q[i] = q0[i] + dt * k3v[i], k4v[i] = v0[i] + dt * k3a[i];
  stage_trig(sc0, q0, q, sc);
  if ((st = stage(&k, d, q, k4v, sc, k4a, NULL)) != GD_OK) return st;

  /* weighted sum; commit only a finite result */
  const double h6 = dt / 6.0;
  double qn[2], vn[2];
  for (int i = 0; i < 2; i++) {
    qn[i] = q0[i] + h6 * (v0[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
    vn[i] = v0[i] + h6 * (k1a[i] + 2.0 * k2a[i] + 2.0 * k3a[i] + k4a[i]);
  }
  if (!FINITE4(qn[0], qn[1], vn[0], vn[1])) {
    gdi_warning(d->warning, GD_WARN_NONFINITE, d->index);
    return GD_ERR_NONFINITE;
  }
  d->q[0] = qn[0], d->q[1] = qn[1];
  d->qd[0] = vn[0], d->qd[1] = vn[1];
  d->time += dt;
  d->index++;
  knee_check(m, d);
  if (sc_end) {
    if (sc_end_rotate)
      stage_trig(sc0, q0, d->q, sc_end);
    else
      gdi_sincos_q(d->q, sc_end);
  }
  return GD_OK;
}

/* classical Runge-Kutta on y = (q, qd), y' = (qd, f(q, qd)) */
gdStatus gd_integrate_rk4(const gdModel* m, gdData* d, double dt) {
  if (bad_dt(dt)) return GD_ERR_ARG;
  double sc[4];
  gdi_sincos_q(d->q, sc);
  return gdi_integrate_rk4_sc(m, d, dt, sc, NULL, NULL, 0);
}

/*------------------------------------------------------ semi-implicit Euler */

/* velocity first, then position with the new velocity (symplectic Euler) */
gdStatus gd_integrate_euler(const gdModel* m, gdData* d, double dt) {
  if (bad_dt(dt)) return GD_ERR_ARG;
  const gdStatus st = gd_forward(m, d);
  if (st != GD_OK) return st;
  const double v0 = d->qd[0] + dt * d->qdd[0], v1 = d->qd[1] + dt * d->qdd[1];
  const double p0 = d->q[0] + dt * v0, p1 = d->q[1] + dt * v1;
  if (!isfinite(v0) || !isfinite(v1) || !isfinite(p0) || !isfinite(p1)) {
    gdi_warning(d->warning, GD_WARN_NONFINITE, d->index);
    return GD_ERR_NONFINITE;
  }
  d->qd[0] = v0, d->qd[1] = v1;
  d->q[0] = p0, d->q[1] = p1;
  d->time += dt;
  d->index++;
  knee_check(m, d);
  return GD_OK;
}
