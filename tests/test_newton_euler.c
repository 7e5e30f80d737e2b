/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Three-segment Newton-Euler (include/gaitdyn/core/newton_euler.h):
 *   - a foot standing still on a plate: ankle moment = GRF x lever arm (+ the
 *     foot's weight), exactly;
 *   - a free leg (zero GRF) with the foot lumped into the shank gives the
 *     two-link gd_inverse hip and knee torques, moving hip, to round-off;
 *   - energy: the integral of the joint powers plus the work of the hip
 *     force and of the GRF equals the change of the segments' mechanical
 *     energy, on an analytic three-segment motion with a moving COP;
 *   - signs: each joint's moment in a posture whose answer is anatomical. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/dynamics.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/newton_euler.h"
#include "test.h"

static const double G = 9.81;
static const double PI = 3.14159265358979323846;

/* ------------------------------------------------------------ analytic chain */

/* a point at distance r along a segment of angle phi (about +z) from base */
typedef struct kin {
  double p[2], v[2], a[2];
} kin;

static kin along(const kin* base, double r, double phi, double w, double al) {
  kin k;
  const double c = cos(phi), s = sin(phi);
  k.p[0] = base->p[0] + r * c;
  k.p[1] = base->p[1] + r * s;
  k.v[0] = base->v[0] - r * s * w;
  k.v[1] = base->v[1] + r * c * w;
  k.a[0] = base->a[0] - r * (s * al + c * w * w);
  k.a[1] = base->a[1] + r * (c * al - s * w * w);
  return k;
}

/* segment geometry: lengths, com distances (foot: from the ankle along the
 * foot angle), masses, inertias */
typedef struct leg3 {
  double l[3], c[3], m[3], I[3];
} leg3;

static const leg3 LEG = {{0.0, 0.43, 0.44}, {0.06, 0.19, 0.19}, {1.1, 3.5, 7.5}, {0.004, 0.05, 0.13}};

/* state of the three segments at one instant: hip kinematics and segment
 * angles phi (about +z) with their rates */
typedef struct state {
  kin hip;
  double phi[3], w[3], al[3];
} state;

/* fill the chain's segments; returns the points ankle, knee */
static void build(const state* st, const leg3* L, gdNeSegment seg[3], kin* knee, kin* ankle, kin com[3]) {
  *knee = along(&st->hip, L->l[GD_NE_THIGH], st->phi[GD_NE_THIGH], st->w[GD_NE_THIGH], st->al[GD_NE_THIGH]);
  *ankle = along(knee, L->l[GD_NE_SHANK], st->phi[GD_NE_SHANK], st->w[GD_NE_SHANK], st->al[GD_NE_SHANK]);
  com[GD_NE_THIGH] = along(&st->hip, L->c[GD_NE_THIGH], st->phi[GD_NE_THIGH], st->w[GD_NE_THIGH], st->al[GD_NE_THIGH]);
  com[GD_NE_SHANK] = along(knee, L->c[GD_NE_SHANK], st->phi[GD_NE_SHANK], st->w[GD_NE_SHANK], st->al[GD_NE_SHANK]);
  com[GD_NE_FOOT] = along(ankle, L->c[GD_NE_FOOT], st->phi[GD_NE_FOOT], st->w[GD_NE_FOOT], st->al[GD_NE_FOOT]);
  const kin* prox[3] = {ankle, knee, &st->hip};
  const kin* dist[3] = {ankle, ankle, knee};
  for (int k = 0; k < 3; k++) {
    seg[k].mass = L->m[k];
    seg[k].inertia = L->I[k];
    memcpy(seg[k].com, com[k].p, sizeof seg[k].com);
    memcpy(seg[k].com_acc, com[k].a, sizeof seg[k].com_acc);
    seg[k].ang_acc = st->al[k];
    memcpy(seg[k].prox, prox[k]->p, sizeof seg[k].prox);
    memcpy(seg[k].dist, dist[k]->p, sizeof seg[k].dist);
  }
}

/* ---------------------------------------------------------------- static foot */

static void test_static_foot(void) {
  /* a foot at rest, ankle 8 cm above the plate, GRF ahead of the ankle */
  gdNeSegment f = {0};
  f.mass = 1.05;
  f.inertia = 0.004;
  f.prox[0] = 0.31, f.prox[1] = 0.08;
  f.com[0] = 0.37, f.com[1] = 0.05;
  const gdNeLoad grf = {{35.0, 712.0}, {0.42, 0.0}, 0.0};
  gdNeJoint j;
  GD_CHECK_EQ_INT(gd_ne_segment(&f, &grf, G, &j), GD_OK);
  /* ankle force balances GRF and weight */
  GD_CHECK_NEAR(j.force[0], -35.0, 1e-12);
  GD_CHECK_NEAR(j.force[1], -712.0 + f.mass * G, 1e-12);
  /* plantarflexion = (COP - ankle) x GRF + (com - ankle) x weight */
  const double lever = (0.42 - 0.31) * 712.0 - (0.0 - 0.08) * 35.0;
  const double weight = -(0.37 - 0.31) * f.mass * G;
  GD_CHECK_NEAR(gd_ne_joint_sign(GD_ANKLE_PLANTARFLEXION) * j.moment, lever + weight, 1e-12);
  /* massless foot: exactly the lever arm, through the chain as well */
  f.mass = 0.0;
  f.inertia = 0.0;
  gdNeSegment seg[3] = {f, f, f};
  seg[GD_NE_SHANK].prox[0] = 0.30, seg[GD_NE_SHANK].prox[1] = 0.52;
  seg[GD_NE_SHANK].dist[0] = f.prox[0], seg[GD_NE_SHANK].dist[1] = f.prox[1];
  seg[GD_NE_THIGH].prox[0] = 0.22, seg[GD_NE_THIGH].prox[1] = 0.95;
  seg[GD_NE_THIGH].dist[0] = 0.30, seg[GD_NE_THIGH].dist[1] = 0.52;
  gdNeChainResult r;
  GD_CHECK_EQ_INT(gd_ne_chain(seg, &grf, G, NULL, &r), GD_OK);
  GD_CHECK_NEAR(r.moment[GD_ANKLE_PLANTARFLEXION], lever, 1e-12);
  /* every joint of a massless static chain carries (J - COP) x GRF */
  const double knee = (0.30 - 0.42) * 712.0 - (0.52 - 0.0) * 35.0;
  const double hip = (0.22 - 0.42) * 712.0 - (0.95 - 0.0) * 35.0;
  GD_CHECK_NEAR(r.moment[GD_KNEE_FLEXION], -knee, 1e-11);
  GD_CHECK_NEAR(r.moment[GD_HIP_FLEXION], hip, 1e-11);
  GD_CHECK_EQ_INT(r.power[GD_HIP_FLEXION] == 0.0, 1);
}

/* ------------------------------------------------------------ two-link equal */

static void test_two_link(void) {
  /* a foot on the shank axis d below the ankle, lumped into the shank */
  const double d = 0.045;
  leg3 L = LEG;
  L.c[GD_NE_FOOT] = d;
  gdModel m;
  gd_model_init(&m);
  m.thigh = (gdSegment){L.m[GD_NE_THIGH], L.l[GD_NE_THIGH], L.c[GD_NE_THIGH], L.I[GD_NE_THIGH]};
  gdSegment shank = {L.m[GD_NE_SHANK], L.l[GD_NE_SHANK], L.c[GD_NE_SHANK], L.I[GD_NE_SHANK]};
  GD_CHECK_EQ_INT(gd_model_lump(&m.shank, &shank, L.m[GD_NE_FOOT], L.l[GD_NE_SHANK] + d, L.I[GD_NE_FOOT]), GD_OK);
  char err[256];
  GD_CHECK_EQ_INT(gd_model_finalize(&m, err, sizeof err), GD_OK);
  double worst = 0.0, scale = 0.0;
  for (int k = 0; k < 200; k++) {
    const double u = 0.0371 * k;
    gdData dd;
    gd_data_init(&dd);
    dd.q[0] = 0.5 * sin(u), dd.q[1] = 0.3 + 0.6 * sin(1.7 * u + 0.4);
    dd.qd[0] = 3.0 * cos(2.3 * u), dd.qd[1] = -4.0 * sin(u + 1.0);
    dd.qdd[0] = 20.0 * sin(3.1 * u), dd.qdd[1] = 35.0 * cos(0.7 * u);
    dd.hip_acc[0] = 2.0 * sin(5.0 * u), dd.hip_acc[1] = -3.0 * cos(4.0 * u);
    GD_CHECK_EQ_INT(gd_inverse(&m, &dd), GD_OK);
    /* the same motion as segment angles about +z: thigh θt − π/2, shank −π/2 − θs */
    state st = {{{0.1, 0.9}, {0.3, -0.2}, {dd.hip_acc[0], dd.hip_acc[1]}}, {0}, {0}, {0}};
    st.phi[GD_NE_THIGH] = dd.q[0] - PI / 2, st.w[GD_NE_THIGH] = dd.qd[0], st.al[GD_NE_THIGH] = dd.qdd[0];
    st.phi[GD_NE_SHANK] = -PI / 2 - dd.q[1], st.w[GD_NE_SHANK] = -dd.qd[1], st.al[GD_NE_SHANK] = -dd.qdd[1];
    st.phi[GD_NE_FOOT] = st.phi[GD_NE_SHANK], st.w[GD_NE_FOOT] = st.w[GD_NE_SHANK];
    st.al[GD_NE_FOOT] = st.al[GD_NE_SHANK]; /* rigid on the shank, on its axis */
    gdNeSegment seg[3];
    kin knee, ankle, com[3];
    build(&st, &L, seg, &knee, &ankle, com);
    gdNeChainResult r;
    GD_CHECK_EQ_INT(gd_ne_chain(seg, NULL, m.gravity, NULL, &r), GD_OK);
    worst = fmax(worst, fabs(r.moment[GD_HIP_FLEXION] - dd.tau_hip));
    worst = fmax(worst, fabs(r.moment[GD_KNEE_FLEXION] - dd.tau_knee));
    scale = fmax(scale, fmax(fabs(dd.tau_hip), fabs(dd.tau_knee)));
  }
  printf("free leg vs two-link: worst |difference| %.3g N·m over torques up to %.1f N·m\n", worst, scale);
  GD_CHECK(scale > 10.0);
  GD_CHECK_MSG(worst < 1e-11 * scale, "worst %.3g", worst);
}

/* ---------------------------------------------------------------- energy */

/* analytic motion: hip path, segment angles; GRF on a COP rolling along the foot */
static void motion(double t, state* st, double cop_s[3]) {
  const double W = 2 * PI / 1.1;
  st->hip.p[0] = 1.2 * t + 0.03 * sin(W * t), st->hip.p[1] = 0.92 + 0.025 * cos(2 * W * t);
  st->hip.v[0] = 1.2 + 0.03 * W * cos(W * t), st->hip.v[1] = -0.05 * W * sin(2 * W * t);
  st->hip.a[0] = -0.03 * W * W * sin(W * t), st->hip.a[1] = -0.1 * W * W * cos(2 * W * t);
  static const double A[3] = {0.25, 0.5, 0.3}, B[3] = {0.0, -PI / 2 - 0.2, -PI / 2 + 0.1}, P[3] = {0.4, 1.3, 0.0};
  static const double base[3] = {-0.1, 0, 0};
  for (int k = 0; k < 3; k++) {
    const double c = k == GD_NE_FOOT ? base[0] : B[k];
    st->phi[k] = c + A[k] * sin(W * t + P[k]);
    st->w[k] = A[k] * W * cos(W * t + P[k]);
    st->al[k] = -A[k] * W * W * sin(W * t + P[k]);
  }
  /* COP position along the foot (from the ankle) and its rate (unused: a
   * moving COP does no work; the foot's material point under it does) */
  cop_s[0] = 0.15 * sin(0.5 * W * t);
  cop_s[1] = 0.0;
  cop_s[2] = 0.0;
}

/* segment energy and the instantaneous power of joints + hip force + GRF */
static void energy_power(double t, double* E, double* P) {
  state st;
  double cs[3];
  motion(t, &st, cs);
  gdNeSegment seg[3];
  kin knee, ankle, com[3];
  build(&st, &LEG, seg, &knee, &ankle, com);
  /* GRF at the foot's material point cs[0] along the foot from the ankle */
  const kin cp = along(&ankle, cs[0], st.phi[GD_NE_FOOT], st.w[GD_NE_FOOT], st.al[GD_NE_FOOT]);
  const gdNeLoad grf = {{60.0 * sin(3.0 * t) + 20.0, 500.0 + 150.0 * cos(2.0 * t)}, {cp.p[0], cp.p[1]},
                        4.0 * sin(t)};
  const double jv[3] = {st.w[GD_NE_SHANK] - st.w[GD_NE_FOOT], st.w[GD_NE_THIGH] - st.w[GD_NE_SHANK],
                        st.w[GD_NE_THIGH]};
  gdNeChainResult r;
  gd_ne_chain(seg, &grf, G, jv, &r);
  *E = 0;
  for (int k = 0; k < 3; k++)
    *E += 0.5 * LEG.m[k] * (com[k].v[0] * com[k].v[0] + com[k].v[1] * com[k].v[1]) +
          0.5 * LEG.I[k] * st.w[k] * st.w[k] + LEG.m[k] * G * com[k].p[1];
  const double hipF = r.force[GD_HIP_FLEXION][0] * st.hip.v[0] + r.force[GD_HIP_FLEXION][1] * st.hip.v[1];
  const double grfP = grf.force[0] * cp.v[0] + grf.force[1] * cp.v[1] + grf.moment * st.w[GD_NE_FOOT];
  *P = r.power[0] + r.power[1] + r.power[2] + hipF + grfP;
}

static void test_energy(void) {
  const double T = 1.1;
  const int n = 4000; /* Simpson, even */
  const double h = T / n;
  double E0, P, E1, sum = 0, absum = 0;
  energy_power(0, &E0, &P);
  for (int i = 0; i <= n; i++) {
    double E, p;
    energy_power(i * h, &E, &p);
    sum += (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) * p;
    absum += fabs(p) * h;
  }
  sum *= h / 3;
  energy_power(T * 0.6, &E1, &P); /* not a period: the energy changes */
  /* over [0, 0.6 T] as well */
  double sum2 = 0;
  const int n2 = 2400;
  const double h2 = 0.6 * T / n2;
  for (int i = 0; i <= n2; i++) {
    double E, p;
    energy_power(i * h2, &E, &p);
    sum2 += (i == 0 || i == n2 ? 1 : i % 2 ? 4 : 2) * p;
  }
  sum2 *= h2 / 3;
  double Eend;
  energy_power(T, &Eend, &P);
  printf("energy: over one period dE %.9f J, work %.9f J; over 0.6 T dE %.9f J, work %.9f J (|P| integral %.1f J)\n",
         Eend - E0, sum, E1 - E0, sum2, absum);
  GD_CHECK_NEAR(sum, Eend - E0, 1e-9 * absum);
  GD_CHECK_NEAR(sum2, E1 - E0, 1e-9 * absum);
  GD_CHECK(fabs(E1 - E0) > 1.0); /* a real change of energy is checked */
}

/* ---------------------------------------------------------------- signs */

static void test_signs(void) {
  /* gravity only, at rest: the leg held out horizontally forward needs a
   * hip flexor and a knee extensor; a horizontal foot a dorsiflexor */
  state st = {{{0, 1}, {0, 0}, {0, 0}}, {0, 0, 0}, {0}, {0}};
  gdNeSegment seg[3];
  kin knee, ankle, com[3];
  build(&st, &LEG, seg, &knee, &ankle, com);
  gdNeChainResult r;
  GD_CHECK_EQ_INT(gd_ne_chain(seg, NULL, G, NULL, &r), GD_OK);
  GD_CHECK(r.moment[GD_HIP_FLEXION] > 0);
  GD_CHECK(r.moment[GD_KNEE_FLEXION] < 0);
  GD_CHECK(r.moment[GD_ANKLE_PLANTARFLEXION] < 0);
  /* standing, massless, GRF straight up ahead of the ankle, behind the knee
   * (crouch) and behind the hip: plantarflexor, knee extensor, hip flexor */
  leg3 L = LEG;
  for (int k = 0; k < 3; k++) L.m[k] = L.I[k] = 0;
  state s2 = {{{0.1, 0.85}, {0, 0}, {0, 0}}, {-0.3, -PI / 2 - 0.7, -PI / 2 + 0.3}, {0}, {0}}; /* foot, shank, thigh */
  build(&s2, &L, seg, &knee, &ankle, com);
  const gdNeLoad grf = {{0, 700}, {ankle.p[0] + 0.05, 0}, 0};
  GD_CHECK(grf.point[0] < knee.p[0] && grf.point[0] < s2.hip.p[0]);
  GD_CHECK_EQ_INT(gd_ne_chain(seg, &grf, G, NULL, &r), GD_OK);
  GD_CHECK(r.moment[GD_ANKLE_PLANTARFLEXION] > 0);
  GD_CHECK(r.moment[GD_KNEE_FLEXION] < 0);
  GD_CHECK(r.moment[GD_HIP_FLEXION] > 0);
  /* powers carry the sign of moment x joint velocity */
  const double jv[3] = {-1.0, 2.0, 0.5};
  GD_CHECK_EQ_INT(gd_ne_chain(seg, &grf, G, jv, &r), GD_OK);
  for (int j = 0; j < 3; j++) GD_CHECK_NEAR(r.power[j], r.moment[j] * jv[j], 1e-12);
  /* bad input */
  GD_CHECK_EQ_INT(gd_ne_chain(NULL, &grf, G, NULL, &r), GD_ERR_ARG);
  seg[GD_NE_SHANK].com[0] = NAN;
  GD_CHECK_EQ_INT(gd_ne_chain(seg, &grf, G, NULL, &r), GD_ERR_NONFINITE);
  GD_CHECK(isnan(r.moment[GD_KNEE_FLEXION]));
}

int main(void) {
  test_static_foot();
  test_two_link();
  test_energy();
  test_signs();
  return gd_test_result();
}
