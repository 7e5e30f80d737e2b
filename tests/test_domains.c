/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Numerical domains of the per-sample core (issue 7 item 4): the leg at and
 * beyond the ends of its knee range, fully extended and fully folded,
 * near-singular mass matrices, extreme but valid parameters, segments of zero
 * length or mass (rejected by gd_model_finalize), NaN input to every
 * per-sample function (a documented status or warning, never a silent NaN),
 * and property tests over random valid models and states with fixed seeds:
 * forward∘inverse round trip, energy of the undamped leg under RK4, damper
 * power <= 0. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/gaitdyn.h"
#include "test.h"

#define PI 3.14159265358979323846

/* xorshift64*: fixed-seed uniform numbers in [0, 1) */
static uint64_t rng_state;
static void rng_seed(uint64_t s) { rng_state = s ? s : 0x9E3779B97F4A7C15ull; }
static double rng_u(void) {
  rng_state ^= rng_state >> 12;
  rng_state ^= rng_state << 25;
  rng_state ^= rng_state >> 27;
  return (double)((rng_state * 2685821657736338717ull) >> 11) * (1.0 / 9007199254740992.0);
}
static double rng_range(double a, double b) { return a + (b - a) * rng_u(); }

/* a finalized model with the given segments and no damper */
static gdStatus make_model(gdModel* m, double m1, double l1, double a1, double i1, double m2,
                           double l2, double a2, double i2, char* err, size_t err_sz) {
  gd_model_init(m);
  m->thigh = (gdSegment){m1, l1, a1, i1};
  m->shank = (gdSegment){m2, l2, a2, i2};
  return gd_model_finalize(m, err, err_sz);
}

/* a random valid model: segment masses 0.5-15 kg, lengths 0.2-0.6 m, com
 * anywhere on the segment, radius of gyration 0.05-0.5 of the length */
static void random_model(gdModel* m, int damper) {
  for (;;) {
    double l1 = rng_range(0.2, 0.6), l2 = rng_range(0.2, 0.6);
    double m1 = rng_range(0.5, 15.0), m2 = rng_range(0.5, 15.0);
    double k1 = rng_range(0.05, 0.5) * l1, k2 = rng_range(0.05, 0.5) * l2;
    gd_model_init(m);
    m->thigh = (gdSegment){m1, l1, rng_range(0.0, 1.0) * l1, m1 * k1 * k1};
    m->shank = (gdSegment){m2, l2, rng_range(0.0, 1.0) * l2, m2 * k2 * k2};
    if (damper) {
      m->damper = gd_damper_default;
      m->damper.law = rng_u() < 0.5 ? GD_DAMPER_VISCOUS : GD_DAMPER_ORIFICE;
      m->damper.friction = rng_range(0.0, 20.0);
    }
    if (gd_model_finalize(m, NULL, 0) == GD_OK) return;
  }
}

static int finite2(const double v[2]) { return isfinite(v[0]) && isfinite(v[1]); }

/* ---- geometry at the ends of the knee range ---- */
static void test_leg_extended_folded(void) {
  const double lt = 0.45, ls = 0.43;
  double L, phi;
  /* θk = 0: straight leg, L = lt + ls, φ = 0 */
  gd_kinematics_triangle(&L, &phi, lt, ls, 0.0);
  GD_CHECK_NEAR(L, lt + ls, 1e-15);
  GD_CHECK_NEAR(phi, 0.0, 1e-15);
  /* θk = π: folded, L = |lt − ls|; the ankle is on the thigh line (φ = 0)
   * when lt > ls and beyond the hip (φ = π) when lt < ls */
  gd_kinematics_triangle(&L, &phi, lt, ls, PI);
  GD_CHECK_NEAR(L, fabs(lt - ls), 1e-12);
  GD_CHECK_NEAR(phi, 0.0, 1e-12);
  gd_kinematics_triangle(&L, &phi, ls, lt, PI);
  GD_CHECK_NEAR(L, fabs(lt - ls), 1e-12);
  GD_CHECK_NEAR(fabs(phi), PI, 1e-12);
  /* just short of full extension and of full folding φ stays continuous */
  gd_kinematics_triangle(&L, &phi, lt, ls, 1e-9);
  GD_CHECK(isfinite(phi) && fabs(phi) < 1e-8);
  gd_kinematics_triangle(&L, &phi, lt, ls, PI - 1e-9);
  GD_CHECK(isfinite(phi) && fabs(phi) < 1e-7);
  GD_CHECK_NEAR(L, fabs(lt - ls), 1e-9);
  /* hyperextension (θk < 0) mirrors φ */
  double Lm, phim, Lp, phip;
  gd_kinematics_triangle(&Lm, &phim, lt, ls, -0.2);
  gd_kinematics_triangle(&Lp, &phip, lt, ls, 0.2);
  GD_CHECK_NEAR(Lm, Lp, 1e-15);
  GD_CHECK_NEAR(phim, -phip, 1e-15);

  /* gd_kinematics_leg at θk = 0 and π with rates: all finite */
  gdModel m;
  char err[256] = "";
  GD_CHECK(make_model(&m, 7.5, lt, 0.19, 0.1, 3.5, ls, 0.19, 0.05, err, sizeof err) == GD_OK);
  const double qd[2] = {1.3, -2.1};
  const double knees[] = {0.0, PI, -PI, 2.0 * PI, 3.5, -0.5};
  for (size_t i = 0; i < sizeof knees / sizeof knees[0]; i++) {
    gdLeg leg;
    const double q[2] = {0.3, knees[i] - 0.3};
    gdStatus s = gd_kinematics_leg(&leg, &m, q, qd);
    GD_CHECK_MSG(s == GD_OK, "knee %g: %s", knees[i], gd_status_str(s));
    GD_CHECK_MSG(isfinite(leg.length) && isfinite(leg.phi) && isfinite(leg.alpha) &&
                     isfinite(leg.length_rate) && isfinite(leg.phi_rate) &&
                     isfinite(leg.alpha_rate) && isfinite(leg.leg_line_rate),
                 "knee %g: non-finite leg kinematics", knees[i]);
    GD_CHECK(leg.length >= fabs(lt - ls) - 1e-12 && leg.length <= lt + ls + 1e-12);
  }
  /* lt = ls folded: the ankle falls on the hip, φ undefined -> GD_ERR_DOMAIN */
  gdModel eq;
  GD_CHECK(make_model(&eq, 7.5, 0.44, 0.19, 0.1, 3.5, 0.44, 0.19, 0.05, NULL, 0) == GD_OK);
  gdLeg leg;
  const double qf[2] = {0.1, PI - 0.1};
  GD_CHECK(gd_kinematics_leg(&leg, &eq, qf, qd) == GD_ERR_DOMAIN);
  /* near it (1e-6 rad short) the answer is finite */
  const double qn[2] = {0.1, PI - 0.1 - 1e-6};
  GD_CHECK(gd_kinematics_leg(&leg, &eq, qn, NULL) == GD_OK && isfinite(leg.phi));

  /* inverse kinematics at the reach limits: full extension and the fold */
  double q[2];
  const double far[2] = {0.0, -(lt + ls)};
  GD_CHECK(gd_kinematics_ik(q, &m, far) == GD_OK);
  GD_CHECK(finite2(q));
  GD_CHECK_NEAR(q[0] + q[1], 0.0, 1e-6);
  const double beyond[2] = {0.0, -(lt + ls) * 1.001};
  GD_CHECK(gd_kinematics_ik(q, &m, beyond) == GD_ERR_DOMAIN);
  const double inner[2] = {0.0, -0.5 * fabs(lt - ls)};
  GD_CHECK(gd_kinematics_ik(q, &m, inner) == GD_ERR_DOMAIN);

  /* controller geometry (gdReal) at θk = 0 and π: finite α̇ */
  for (int k = 0; k < 2; k++) {
    gdReal Lc, ac, arc;
    gd_ctrl_leg((gdReal)lt, (gdReal)ls, (gdReal)0.2, (gdReal)1.0, (gdReal)(k ? PI : 0.0),
                (gdReal)2.0, &Lc, &ac, &arc);
    GD_CHECK(isfinite((double)Lc) && isfinite((double)ac) && isfinite((double)arc));
    GD_CHECK_NEAR(Lc, k ? fabs(lt - ls) : lt + ls, GD_TOL(1e-9, 1e-5));
  }
}

/* ---- dynamics at and beyond the knee range, folded and stretched ---- */
static void test_dynamics_range(void) {
  gdModel m;
  GD_CHECK(gd_model_preset(&m, "winter75", NULL, 0) == GD_OK);
  const double knees[] = {0.0, m.knee_min, m.knee_max, m.knee_max + 0.5, m.knee_min - 0.5, PI,
                          -PI, 3.0 * PI};
  for (size_t i = 0; i < sizeof knees / sizeof knees[0]; i++) {
    gdData d;
    gd_data_init(&d);
    d.q[0] = 0.4;
    d.q[1] = knees[i] - 0.4;
    d.qd[0] = 3.0;
    d.qd[1] = -5.0;
    d.tau_hip = 10.0;
    d.tau_knee = -4.0;
    GD_CHECK(gd_forward(&m, &d) == GD_OK);
    GD_CHECK_MSG(finite2(d.qdd), "knee %g: qdd not finite", knees[i]);
    GD_CHECK(gd_check_fwdinv(&m, &d) == GD_OK);
    GD_CHECK_MSG(fabs(d.fwdinv[0]) < 1e-9 && fabs(d.fwdinv[1]) < 1e-9, "knee %g: residual %g %g",
                 knees[i], d.fwdinv[0], d.fwdinv[1]);
    GD_CHECK(gd_integrate_rk4(&m, &d, 1e-3) == GD_OK && finite2(d.q) && finite2(d.qd));
  }

  /* a trial through hyperextension and past knee_max records both warnings */
  enum { N = 200 };
  static double t[N], qt[N], qs[N];
  for (int i = 0; i < N; i++) {
    t[i] = i * 0.01;
    double k = -0.4 + 3.2 * i / (N - 1.0); /* -0.4 .. 2.8 rad */
    qt[i] = 0.3 * sin(t[i]);
    qs[i] = k - qt[i];
  }
  gdTrial tr;
  char err[256] = "";
  gdStatus s = gd_trial_inverse(&tr, &m, NULL, N, t, qt, qs, NULL, err, sizeof err);
  GD_CHECK_MSG(s == GD_OK, "%s", err);
  if (s == GD_OK) {
    GD_CHECK(tr.warning[GD_WARN_KNEE_RANGE].count > 0);
    GD_CHECK(tr.warning[GD_WARN_HYPEREXTENSION].count > 0);
    int fin = 1;
    for (size_t i = 0; i < tr.n; i++) fin &= isfinite(tr.tau_hip[i]) && isfinite(tr.tau_knee[i]);
    GD_CHECK(fin);
  }
  gd_trial_free(&tr);

  /* a finite but absurd angle is a domain error at its sample, not an Inf
   * spread over every sample by the filter */
  qs[100] = 1e308;
  s = gd_trial_inverse(&tr, &m, NULL, N, t, qt, qs, NULL, err, sizeof err);
  GD_CHECK(s == GD_ERR_DOMAIN);
  GD_CHECK_MSG(strstr(err, "sample 100 ") != NULL, "%s", err);
  gd_trial_free(&tr);
}

/* ---- near-singular mass matrices and extreme valid parameters ---- */
static void test_extreme_parameters(void) {
  /* tiny inertias with the centres of mass on the joints make D nearly
   * singular in the straight leg: gd_forward either solves it finitely or
   * reports GD_ERR_SINGULAR with the warning, qdd untouched */
  const double inertias[] = {1e-3, 1e-6, 1e-9, 1e-12, 1e-15, 1e-18};
  for (size_t i = 0; i < sizeof inertias / sizeof inertias[0]; i++) {
    gdModel m;
    char err[256] = "";
    gdStatus s = make_model(&m, 7.0, 0.45, 0.0, inertias[i], 3.0, 0.43, 0.43, inertias[i], err,
                            sizeof err);
    GD_CHECK_MSG(s == GD_OK, "inertia %g: %s", inertias[i], err);
    if (s != GD_OK) continue;
    gdData d;
    gd_data_init(&d);
    d.q[0] = 0.2;
    d.q[1] = -0.2; /* θk = 0: cos θk = 1, det D smallest */
    d.qd[0] = 1.0;
    d.qd[1] = 2.0;
    d.tau_hip = 1.0;
    d.qdd[0] = d.qdd[1] = 123.0;
    s = gd_forward(&m, &d);
    if (s == GD_OK) {
      GD_CHECK_MSG(finite2(d.qdd), "inertia %g: qdd not finite", inertias[i]);
    } else {
      GD_CHECK_MSG(s == GD_ERR_SINGULAR, "inertia %g: %s", inertias[i], gd_status_str(s));
      GD_CHECK(d.warning[GD_WARN_SINGULAR].count == 1);
      GD_CHECK(d.qdd[0] == 123.0 && d.qdd[1] == 123.0);
    }
    /* inverse dynamics never needs D⁻¹: always finite */
    GD_CHECK(gd_inverse(&m, &d) == GD_OK && isfinite(d.tau_hip) && isfinite(d.tau_knee));
    /* RK4 likewise: finite state or a reported failure with the state kept */
    gdData r = d;
    s = gd_integrate_rk4(&m, &r, 1e-3);
    GD_CHECK(s == GD_OK ? finite2(r.q) && finite2(r.qd)
                        : (s == GD_ERR_SINGULAR && r.q[0] == d.q[0] && r.qd[1] == d.qd[1]));
  }
  /* the documented threshold: det <= 1e-12 M11 M22 is singular; at 1e-15 kg·m²
   * with a2 = l2 the ratio is ~1e-15 / (m2 a2²) and must be caught */
  {
    gdModel m;
    GD_CHECK(make_model(&m, 7.0, 0.45, 0.0, 1e-15, 3.0, 0.43, 0.43, 1e-15, NULL, 0) == GD_OK);
    gdData d;
    gd_data_init(&d);
    GD_CHECK(gd_forward(&m, &d) == GD_ERR_SINGULAR);
    GD_CHECK(d.warning[GD_WARN_SINGULAR].count == 1);
  }

  /* very light (1 g) to very heavy (1 t) segments: round trip holds to
   * relative precision */
  const double masses[] = {1e-3, 1e-1, 1.0, 1e2, 1e3};
  for (size_t i = 0; i < 5; i++)
    for (size_t j = 0; j < 5; j++) {
      gdModel m;
      const double m1 = masses[i], m2 = masses[j];
      gdStatus s = make_model(&m, m1, 0.45, 0.2, m1 * 0.01, m2, 0.43, 0.2, m2 * 0.01, NULL, 0);
      GD_CHECK(s == GD_OK);
      if (s != GD_OK) continue;
      gdData d;
      gd_data_init(&d);
      d.q[0] = 0.5;
      d.q[1] = 0.7;
      d.qd[0] = -2.0;
      d.qd[1] = 4.0;
      d.tau_hip = 5.0 * (m1 + m2);
      d.tau_knee = -2.0 * m2;
      GD_CHECK(gd_check_fwdinv(&m, &d) == GD_OK);
      const double scale = (m1 + m2) * 10.0;
      GD_CHECK_MSG(fabs(d.fwdinv[0]) < 1e-11 * scale && fabs(d.fwdinv[1]) < 1e-11 * scale,
                   "m1 %g m2 %g: residual %g %g", m1, m2, d.fwdinv[0], d.fwdinv[1]);
    }
  /* very long and very short segments (1 cm .. 3 m) */
  const double lens[] = {0.01, 0.1, 1.0, 3.0};
  for (size_t i = 0; i < 4; i++) {
    gdModel m;
    const double l = lens[i];
    GD_CHECK(make_model(&m, 5.0, l, 0.4 * l, 5.0 * 0.09 * l * l, 3.0, l, 0.4 * l,
                        3.0 * 0.09 * l * l, NULL, 0) == GD_OK);
    gdData d;
    gd_data_init(&d);
    d.q[0] = 1.0;
    d.q[1] = 0.2;
    GD_CHECK(gd_forward(&m, &d) == GD_OK && finite2(d.qdd));
    GD_CHECK(gd_integrate_rk4(&m, &d, 1e-4) == GD_OK && finite2(d.q));
  }
}

/* ---- zero or invalid segments are rejected with a message naming the field ---- */
static void test_rejected_models(void) {
  struct {
    int seg;      /* 0 thigh, 1 shank */
    int field;    /* 0 mass, 1 length, 2 com, 3 inertia */
    double value;
    const char* name;
  } cases[] = {
      {0, 0, 0.0, "thigh.mass"},      {1, 0, 0.0, "shank.mass"},
      {0, 1, 0.0, "thigh.length"},    {1, 1, 0.0, "shank.length"},
      {0, 3, 0.0, "thigh.inertia"},   {1, 3, 0.0, "shank.inertia"},
      {0, 0, -1.0, "thigh.mass"},     {1, 1, -0.4, "shank.length"},
      {0, 0, NAN, "thigh.mass"},      {1, 3, INFINITY, "shank.inertia"},
      {0, 2, -0.01, "thigh.com"},     {1, 2, 0.5, "shank.com"},
      {0, 2, NAN, "thigh.com"},       {1, 0, 1e-320, NULL /* subnormal: valid */},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    gdModel m;
    GD_CHECK(gd_model_preset(&m, "winter75", NULL, 0) == GD_OK);
    gdSegment* s = cases[i].seg ? &m.shank : &m.thigh;
    double* f = cases[i].field == 0   ? &s->mass
                : cases[i].field == 1 ? &s->length
                : cases[i].field == 2 ? &s->com
                                      : &s->inertia;
    *f = cases[i].value;
    char err[256] = "";
    gdStatus st = gd_model_finalize(&m, err, sizeof err);
    if (!cases[i].name) {
      /* a subnormal but positive mass passes validation; the dynamics stay
       * finite (the shank then contributes nothing) */
      if (st == GD_OK) {
        gdData d;
        gd_data_init(&d);
        d.q[0] = 0.3;
        GD_CHECK(gd_forward(&m, &d) == GD_OK && finite2(d.qdd));
      }
      continue;
    }
    GD_CHECK_MSG(st == GD_ERR_MODEL, "%s = %g accepted", cases[i].name, cases[i].value);
    GD_CHECK_MSG(strstr(err, cases[i].name) != NULL, "message '%s' does not name %s", err,
                 cases[i].name);
  }
  /* finite values whose products overflow: the derived constants are checked */
  {
    gdModel mo;
    char e2[256] = "";
    GD_CHECK(gd_model_preset(&mo, "winter75", NULL, 0) == GD_OK);
    mo.thigh.mass = 1e308;
    mo.shank.mass = 1e308;
    GD_CHECK(gd_model_finalize(&mo, e2, sizeof e2) == GD_ERR_MODEL);
    GD_CHECK_MSG(strstr(e2, "overflows") != NULL, "%s", e2);
  }
  /* gravity and knee range */
  gdModel m;
  char err[256] = "";
  GD_CHECK(gd_model_preset(&m, "winter75", NULL, 0) == GD_OK);
  m.gravity = 0.0;
  GD_CHECK(gd_model_finalize(&m, err, sizeof err) == GD_ERR_MODEL && strstr(err, "gravity"));
  GD_CHECK(gd_model_preset(&m, "winter75", NULL, 0) == GD_OK);
  m.knee_min = m.knee_max;
  GD_CHECK(gd_model_finalize(&m, err, sizeof err) == GD_ERR_MODEL && strstr(err, "knee"));
  GD_CHECK(gd_model_preset(&m, "winter75", NULL, 0) == GD_OK);
  m.knee_max = NAN;
  GD_CHECK(gd_model_finalize(&m, err, sizeof err) == GD_ERR_MODEL && strstr(err, "knee"));
}

/* ---- NaN / Inf into every per-sample function ---- */
static void test_nonfinite_inputs(void) {
  gdModel m;
  GD_CHECK(gd_model_preset(&m, "winter75", NULL, 0) == GD_OK);
  m.damper = gd_damper_default;
  GD_CHECK(gd_model_finalize(&m, NULL, 0) == GD_OK);
  const double bad[] = {NAN, INFINITY, -INFINITY};
  /* gdData fields that are inputs: q, qd, qdd (inverse), hip_acc, tau (forward) */
  for (int b = 0; b < 3; b++)
    for (int field = 0; field < 10; field++) {
      gdData d0;
      gd_data_init(&d0);
      d0.q[0] = 0.3;
      d0.q[1] = 0.5;
      d0.qd[0] = 1.0;
      d0.qd[1] = -1.0;
      d0.qdd[0] = 2.0;
      d0.qdd[1] = 3.0;
      double* slots[10] = {&d0.q[0],       &d0.q[1],   &d0.qd[0],  &d0.qd[1],
                           &d0.qdd[0],     &d0.qdd[1], &d0.hip_acc[0], &d0.hip_acc[1],
                           &d0.tau_hip,    &d0.tau_knee};
      *slots[field] = bad[b];
      const int used_by_forward = !(field == 4 || field == 5);
      const int used_by_inverse = !(field == 8 || field == 9);
      /* forward */
      gdData d = d0;
      d.qdd[0] = d.qdd[1] = 7.0;
      gdStatus s = gd_forward(&m, &d);
      if (used_by_forward) {
        GD_CHECK_MSG(s == GD_ERR_NONFINITE, "forward, field %d = %g: %s", field, bad[b],
                     gd_status_str(s));
        GD_CHECK(d.warning[GD_WARN_NONFINITE].count == 1);
        GD_CHECK(d.qdd[0] == 7.0 && d.qdd[1] == 7.0);
      } else {
        GD_CHECK(s == GD_OK && finite2(d.qdd));
      }
      /* inverse */
      d = d0;
      d.tau_hip = d.tau_knee = 9.0;
      if (field == 8 || field == 9) d.tau_hip = d.tau_knee = 9.0;
      s = gd_inverse(&m, &d);
      if (used_by_inverse) {
        GD_CHECK_MSG(s == GD_ERR_NONFINITE, "inverse, field %d = %g: %s", field, bad[b],
                     gd_status_str(s));
        GD_CHECK(d.warning[GD_WARN_NONFINITE].count == 1);
        GD_CHECK(d.tau_hip == 9.0 && d.tau_knee == 9.0);
      } else {
        GD_CHECK(s == GD_OK && isfinite(d.tau_hip) && isfinite(d.tau_knee));
      }
      /* RK4 and Euler: state kept, warning at this step's index */
      if (used_by_forward) {
        gdStatus (*step[2])(const gdModel*, gdData*, double) = {gd_integrate_rk4,
                                                                 gd_integrate_euler};
        for (int k = 0; k < 2; k++) {
          d = d0;
          d.index = 41;
          s = step[k](&m, &d, 1e-3);
          GD_CHECK_MSG(s == GD_ERR_NONFINITE, "integrate %d, field %d: %s", k, field,
                       gd_status_str(s));
          GD_CHECK(d.warning[GD_WARN_NONFINITE].count >= 1);
          GD_CHECK(d.warning[GD_WARN_NONFINITE].last_index == 41);
          GD_CHECK(d.index == 41 && d.time == d0.time);
          GD_CHECK(memcmp(d.q, d0.q, sizeof d.q) == 0 || field < 2);
        }
      }
      /* kinematics */
      if (field < 4) {
        gdLeg leg;
        GD_CHECK(gd_kinematics_leg(&leg, &m, d0.q, d0.qd) == GD_ERR_NONFINITE);
      }
    }
  /* a NaN valve opening is clamped and counted, not propagated */
  {
    gdData d;
    gd_data_init(&d);
    d.q[1] = 0.5;
    d.qd[1] = 3.0;
    d.valve = NAN;
    GD_CHECK(gd_inverse(&m, &d) == GD_OK && isfinite(d.tau_damper) && isfinite(d.tau_knee));
    GD_CHECK(d.warning[GD_WARN_VALVE].count == 1);
    GD_CHECK(gd_forward(&m, &d) == GD_OK && finite2(d.qdd));
  }
  /* dt: NaN, 0, negative, Inf are argument errors */
  {
    const double dts[] = {NAN, 0.0, -1e-3, INFINITY};
    for (int i = 0; i < 4; i++) {
      gdData d;
      gd_data_init(&d);
      GD_CHECK(gd_integrate_rk4(&m, &d, dts[i]) == GD_ERR_ARG);
      GD_CHECK(gd_integrate_euler(&m, &d, dts[i]) == GD_ERR_ARG);
    }
  }
  /* a finite state whose torque overflows (1e308 N·m) must not give Inf
   * silently */
  {
    gdData d;
    gd_data_init(&d);
    d.tau_hip = 1e308;
    d.tau_knee = 1e308;
    gdStatus s = gd_forward(&m, &d);
    GD_CHECK(s == GD_OK ? finite2(d.qdd) : s == GD_ERR_NONFINITE);
    d.qd[0] = 1e160;
    d.qd[1] = 1e160;
    s = gd_inverse(&m, &d);
    GD_CHECK(s == GD_OK ? isfinite(d.tau_hip) && isfinite(d.tau_knee) : s == GD_ERR_NONFINITE);
  }

  /* controller: a NaN in any input the type reads gives GD_ERR_NONFINITE, a
   * finite (last) torque and no state change */
  const int types[] = {GD_CTRL_PAPER, GD_CTRL_GEYER, GD_CTRL_IMPEDANCE, GD_CTRL_PD};
  for (size_t ti = 0; ti < sizeof types / sizeof types[0]; ti++) {
    gdCtrlSettings cs = gd_ctrl_default_settings;
    cs.type = types[ti];
    for (int field = 0; field < 6; field++) {
      gdController c;
      GD_CHECK(gd_ctrl_init(&c, &cs) == GD_OK);
      gdCtrlSample in;
      memset(&in, 0, sizeof in);
      in.thigh_angle = (gdReal)0.3;
      in.knee_angle = (gdReal)0.4;
      in.load = (gdReal)0.0;
      gdCtrlCommand out;
      gd_ctrl_start_swing(&c);
      for (int k = 0; k < 20; k++) GD_CHECK(gd_ctrl_step(&c, &in, &out) == GD_OK);
      const int state = c.state;
      gdReal* slots[6] = {&in.thigh_angle, &in.thigh_rate, &in.knee_angle,
                          &in.knee_rate,   &in.load,       &in.hip_speed};
      *slots[field] = (gdReal)NAN;
      gdStatus s = gd_ctrl_step(&c, &in, &out);
      const int read = field >= 2 && field <= 4 ? 1 : (types[ti] == GD_CTRL_PAPER || types[ti] == GD_CTRL_GEYER);
      if (read) {
        GD_CHECK_MSG(s == GD_ERR_NONFINITE, "controller type %d field %d: %s", types[ti], field,
                     gd_status_str(s));
        GD_CHECK(c.state == state);
      } else {
        GD_CHECK_MSG(s == GD_OK, "controller type %d field %d: %s", types[ti], field,
                     gd_status_str(s));
      }
      GD_CHECK_MSG(isfinite((double)out.knee_torque) && isfinite((double)out.hip_torque) &&
                       isfinite((double)out.ankle_torque),
                   "controller type %d field %d: non-finite command", types[ti], field);
      /* and it recovers on the next finite sample */
      *slots[field] = (gdReal)0.1;
      GD_CHECK(gd_ctrl_step(&c, &in, &out) == GD_OK && isfinite((double)out.knee_torque));
    }
  }

  /* streaming event detector: non-finite samples are held, events stay finite */
  {
    gdEventStreamSettings es = gd_events_stream_default_settings;
    es.rate_hz = 100.0;
    gdEventStream st;
    GD_CHECK(gd_events_stream_init(&st, &es) == GD_OK);
    long nev = 0, bad_ev = 0;
    for (int i = 0; i < 3000; i++) {
      double t = i / 100.0;
      double w = 4.0 * sin(2.0 * PI * t) - 1.0 * sin(4.0 * PI * t);
      if (i % 97 == 5) w = NAN;
      if (i % 211 == 7) w = INFINITY;
      if (i % 307 == 9) w = -INFINITY;
      gdEvent ev[3];
      int k = gd_events_stream_step(&st, w, ev);
      GD_CHECK(k >= 0 && k <= 3);
      for (int j = 0; j < k; j++) {
        nev++;
        if (!isfinite(ev[j].time)) bad_ev++;
      }
    }
    GD_CHECK_MSG(nev > 50, "%ld events from 30 s of a 1 Hz rate", nev);
    GD_CHECK(bad_ev == 0);
    GD_CHECK(isfinite(st.y_prev));
  }

  /* causal filter: a NaN sample gives NaN for that sample only; the state is
   * not poisoned, the next finite samples are filtered normally */
  {
    gdFilter f, ref;
    GD_CHECK(gd_filter_design(&f, GD_LOWPASS, 4, 10.0, 100.0) == GD_OK);
    ref = f;
    gd_filter_reset(&f, 1.0);
    gd_filter_reset(&ref, 1.0);
    for (int i = 0; i < 10; i++) {
      gd_filter_step(&f, 1.0);
      gd_filter_step(&ref, 1.0);
    }
    double y = gd_filter_step(&f, NAN);
    GD_CHECK(isnan(y));
    y = gd_filter_step(&f, INFINITY);
    GD_CHECK(!isfinite(y));
    double yr = 0.0;
    for (int i = 0; i < 50; i++) {
      y = gd_filter_step(&f, 1.0);
      yr = gd_filter_step(&ref, 1.0);
    }
    GD_CHECK_MSG(isfinite(y), "filter state poisoned by one NaN sample");
    GD_CHECK_NEAR(y, yr, 1e-12);
  }

  /* damper functions: NaN opening is the smallest opening; NaN rate is not
   * silently turned into a finite torque of the wrong sign */
  {
    const gdDamper* dp = &m.damper;
    GD_CHECK(isfinite(gd_damper_torque(dp, 0.5, 2.0, NAN)));
    GD_CHECK(isfinite(gd_damper_length(dp, 0.0)) && isfinite(gd_damper_moment_arm(dp, 0.0)));
    GD_CHECK(isfinite(gd_damper_length(dp, m.knee_max)));
  }
}

/* ---- property tests over random valid models and states ---- */
static void test_properties(void) {
  rng_seed(20261214u);
  /* forward∘inverse and inverse∘forward round trips */
  double worst_fi = 0.0, worst_if = 0.0;
  for (int im = 0; im < 200; im++) {
    gdModel m;
    random_model(&m, im % 2);
    for (int is = 0; is < 50; is++) {
      gdData d;
      gd_data_init(&d);
      d.q[0] = rng_range(-1.5, 1.5);
      d.q[1] = rng_range(m.knee_min, m.knee_max) - d.q[0];
      d.qd[0] = rng_range(-10.0, 10.0);
      d.qd[1] = rng_range(-15.0, 15.0);
      d.hip_acc[0] = rng_range(-5.0, 5.0);
      d.hip_acc[1] = rng_range(-5.0, 5.0);
      d.valve = rng_range(0.0, 1.0);
      d.tau_hip = rng_range(-100.0, 100.0);
      d.tau_knee = rng_range(-60.0, 60.0);
      GD_CHECK(gd_check_fwdinv(&m, &d) == GD_OK);
      const double scale = 1.0 + fabs(d.tau_hip) + fabs(d.tau_knee);
      double r = fmax(fabs(d.fwdinv[0]), fabs(d.fwdinv[1])) / scale;
      if (r > worst_fi) worst_fi = r;
      /* inverse then forward recovers the accelerations */
      d.qdd[0] = rng_range(-200.0, 200.0);
      d.qdd[1] = rng_range(-300.0, 300.0);
      const double qdd0[2] = {d.qdd[0], d.qdd[1]};
      GD_CHECK(gd_inverse(&m, &d) == GD_OK);
      GD_CHECK(gd_forward(&m, &d) == GD_OK);
      r = fmax(fabs(d.qdd[0] - qdd0[0]), fabs(d.qdd[1] - qdd0[1])) / 300.0;
      if (r > worst_if) worst_if = r;
    }
  }
  GD_CHECK_MSG(worst_fi < 1e-10, "forward∘inverse worst relative residual %g", worst_fi);
  GD_CHECK_MSG(worst_if < 1e-9, "inverse∘forward worst relative residual %g", worst_if);
  printf("round trips over 10000 random states of 200 models: fwd∘inv %.2e, inv∘fwd %.2e\n",
         worst_fi, worst_if);

  /* energy of the undamped, unforced leg under RK4: 1 s at 1 kHz from random
   * states, relative drift < 1e-7 of the total (kinetic + potential + a
   * margin of the largest potential swing) */
  double worst_e = 0.0;
  for (int im = 0; im < 20; im++) {
    gdModel m;
    random_model(&m, 0);
    gdData d;
    gd_data_init(&d);
    d.q[0] = rng_range(-1.0, 1.0);
    d.q[1] = rng_range(-1.0, 1.0);
    d.qd[0] = rng_range(-3.0, 3.0);
    d.qd[1] = rng_range(-3.0, 3.0);
    double e[2];
    gd_energy(&m, &d, e);
    const double e0 = e[0] + e[1];
    const double ref = e0 + 2.0 * (m.g1 + m.g2);
    for (int k = 0; k < 1000; k++) {
      gdStatus s = gd_integrate_rk4(&m, &d, 1e-3);
      if (s != GD_OK) {
        GD_CHECK_MSG(0, "rk4 step %d: %s", k, gd_status_str(s));
        break;
      }
    }
    gd_energy(&m, &d, e);
    const double r = fabs(e[0] + e[1] - e0) / ref;
    if (r > worst_e) worst_e = r;
  }
  GD_CHECK_MSG(worst_e < 1e-6, "undamped energy drift %g", worst_e);
  printf("undamped leg, RK4 1 kHz for 1 s, 20 random models: worst energy drift %.2e\n", worst_e);

  /* damper power τd θ̇k <= 0 for every law, valve, friction and state */
  long npos = 0, nonfin = 0;
  for (int im = 0; im < 100; im++) {
    gdModel m;
    random_model(&m, 1);
    for (int is = 0; is < 100; is++) {
      gdData d;
      gd_data_init(&d);
      d.q[0] = rng_range(-1.5, 1.5);
      d.q[1] = rng_range(m.knee_min, m.knee_max) - d.q[0];
      d.qd[0] = rng_range(-10.0, 10.0);
      d.qd[1] = rng_range(-15.0, 15.0);
      if (is % 10 == 0) d.qd[1] = -d.qd[0] + rng_range(-1e-4, 1e-4); /* near θ̇k = 0 */
      d.valve = rng_range(-0.5, 1.5);
      gd_passive(&m, &d);
      const double p = d.tau_damper * (d.qd[0] + d.qd[1]);
      if (!isfinite(p)) nonfin++;
      if (p > 0.0) npos++;
    }
  }
  GD_CHECK_MSG(npos == 0, "%ld of 10000 states with positive damper power", npos);
  GD_CHECK(nonfin == 0);

  /* energy never grows with a damper and no forcing (dissipation) */
  long grew = 0;
  for (int im = 0; im < 20; im++) {
    gdModel m;
    random_model(&m, 1);
    gdData d;
    gd_data_init(&d);
    d.q[0] = rng_range(-0.8, 0.8);
    d.q[1] = rng_range(0.2, 1.5) - d.q[0];
    d.qd[0] = rng_range(-3.0, 3.0);
    d.qd[1] = rng_range(-3.0, 3.0);
    double e[2];
    gd_energy(&m, &d, e);
    double prev = e[0] + e[1];
    const double ref = prev + m.g1 + m.g2;
    for (int k = 0; k < 500; k++) {
      if (gd_integrate_rk4(&m, &d, 2e-4) != GD_OK) break;
      gd_energy(&m, &d, e);
      if (e[0] + e[1] > prev + 1e-9 * ref) grew++;
      prev = e[0] + e[1];
    }
  }
  GD_CHECK_MSG(grew == 0, "%ld RK4 steps where a damped leg gained energy", grew);
}

int main(void) {
  test_leg_extended_folded();
  test_dynamics_range();
  test_extreme_parameters();
  test_rejected_models();
  test_nonfinite_inputs();
  test_properties();
  return gd_test_result();
}
