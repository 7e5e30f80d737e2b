/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests of src/core/controller.c and src/core/pdtrack.c: leg geometry against the
 * segment positions, the state transitions of every controller on synthetic
 * inputs, the torque laws, the limiter, rejection of bad settings and
 * determinism; the hip angle φ by the tangent rule against its atan2 form. */
#include <math.h>
#include <string.h>

#include "gaitdyn/core/control.h"
#include "gaitdyn/core/kinematics.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/preset.h"
#include "core/control_internal.h"
#include "test.h"

#define DEG 0.017453292519943295

/* a sample with the given thigh/knee state and load */
static gdCtrlSample sample(double tt, double rt, double tk, double rk, double load) {
  gdCtrlSample x;
  memset(&x, 0, sizeof x);
  x.thigh_angle = (gdReal)tt;
  x.thigh_rate = (gdReal)rt;
  x.knee_angle = (gdReal)tk;
  x.knee_rate = (gdReal)rk;
  x.load = (gdReal)load;
  return x;
}

/* leg length, leg angle and its rate against the hip-ankle vector of the
 * segment positions (x forward, y up) and a central difference */
static void test_leg_geometry(void) {
  const double lt = 0.45, ls = 0.43;
  for (int i = 0; i < 40; i++) {
    double tt = -0.5 + 0.03 * i, tk = 0.05 * i, rt = 2.0 - 0.1 * i, rk = 3.0 - 0.2 * i;
    double ts = tk - tt;
    /* ankle from the segment angles (docs/conventions.md §1) */
    double ax = lt * sin(tt) - ls * sin(ts), ay = -lt * cos(tt) - ls * cos(ts);
    double L_ref = sqrt(ax * ax + ay * ay);
    /* leg angle from the horizontal, forward side: the angle of the vector
     * hip->ankle below +x (90° vertical, < 90° with the foot in front) */
    double alpha_ref = atan2(-ay, ax);
    gdReal L, a, ad;
    gd_ctrl_leg((gdReal)lt, (gdReal)ls, (gdReal)tt, (gdReal)rt, (gdReal)tk, (gdReal)rk, &L, &a, &ad);
    GD_CHECK_NEAR(L, L_ref, GD_TOL(1e-12, 1e-6));
    GD_CHECK_NEAR(a, alpha_ref, GD_TOL(1e-12, 1e-6));
    /* rate by central difference along the motion */
    double h = 1e-6;
    gdReal ap, am;
    gd_ctrl_leg((gdReal)lt, (gdReal)ls, (gdReal)(tt + h * rt), 0, (gdReal)(tk + h * rk), 0, NULL, &ap, NULL);
    gd_ctrl_leg((gdReal)lt, (gdReal)ls, (gdReal)(tt - h * rt), 0, (gdReal)(tk - h * rk), 0, NULL, &am, NULL);
    GD_CHECK_NEAR(ad, (ap - am) / (2 * h), 1e-6);
  }
  /* the same as the library's double kinematics (kinematics.h) */
  gdModel m;
  GD_CHECK_EQ_INT(gd_model_preset(&m, "winter75", NULL, 0), GD_OK);
  for (int i = 0; i < 20; i++) {
    const double q[2] = {-0.4 + 0.05 * i, 0.1 * i}, qd[2] = {2.0 - 0.2 * i, 1.0 + 0.3 * i};
    gdLeg leg;
    GD_CHECK_EQ_INT(gd_kinematics_leg(&leg, &m, q, qd), GD_OK);
    gdReal L, a, ad;
    gd_ctrl_leg((gdReal)m.thigh.length, (gdReal)m.shank.length, (gdReal)q[0], (gdReal)qd[0],
                (gdReal)(q[0] + q[1]), (gdReal)(qd[0] + qd[1]), &L, &a, &ad);
    GD_CHECK_NEAR(L, leg.length, GD_TOL(1e-12, 1e-6));
    GD_CHECK_NEAR(a, leg.alpha, GD_TOL(1e-12, 1e-6));
    GD_CHECK_NEAR(ad, leg.alpha_rate, GD_TOL(1e-12, 1e-5));
  }
  /* straight vertical leg: α = 90°, L = lt + ls */
  gdReal L, a;
  gd_ctrl_leg(0.45, 0.43, 0, 0, 0, 0, &L, &a, NULL);
  GD_CHECK_NEAR(a, 1.5707963267948966, 1e-12);
  GD_CHECK_NEAR(L, 0.88, 1e-12);
}

/* φ = θk/2 + atan(κ tan(θk/2)) (gdi_leg_phi) equals atan2(ls sin θk, lt + ls cos θk)
 * to rounding for every knee angle in (−π, π) and leg proportions from
 * equal to 2:1 (the series path and the atan2 fallback) */
static void test_leg_phi(void) {
  static const double lens[][2] = {{0.45, 0.43}, {0.42875, 0.4305}, {0.4, 0.4}, {0.5, 0.3},
                                   {0.3, 0.6}};
  double worst = 0;
  for (int j = 0; j < 5; j++) {
    const double lt = lens[j][0], ls = lens[j][1];
    for (int i = -3140; i <= 3140; i++) {
      const double k = 1e-3 * i + 1e-7;
      const gdReal tk = (gdReal)k, sk = (gdReal)sin(k), ck = (gdReal)cos(k);
      const double ref = atan2(ls * (double)sk, lt + ls * (double)ck);
      const double e = fabs((double)gdi_leg_phi((gdReal)lt, (gdReal)ls, tk, sk, ck) - ref);
      if (e > worst) worst = e;
    }
  }
  printf("leg hip angle by the tangent rule against atan2: worst %.3g rad\n", worst);
  GD_CHECK(worst <= GD_TOL(1e-15, 1e-6));
}

/* paper §III controller: every transition and phase torque */
static void test_paper_fsm(void) {
  gdCtrlSettings s = gd_ctrl_default_settings;
  s.pd.rate_max = 0; /* synthetic steps: the limiter is tested on its own */
  gdController c;
  gdCtrlCommand o;
  GD_CHECK_EQ_INT(gd_ctrl_init(&c, &s), GD_OK);
  GD_CHECK_EQ_INT(c.state, GD_CS_STANCE);
  double bw = s.body_weight;

  /* loaded foot: stance, no torque */
  gdCtrlSample x = sample(-0.2, 2.0, 0.6, 4.0, bw);
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_STANCE);
  GD_CHECK_EQ_INT(o.changed, 0);
  GD_CHECK(o.knee_torque == 0);

  /* toe-off: load below 0.05 BW -> passive, no torque while the knee flexes */
  x.load = 0.04 * bw;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_PASSIVE);
  GD_CHECK_EQ_INT(o.changed, 1);
  GD_CHECK(o.knee_torque == 0);
  for (int i = 0; i < 50; i++) gd_ctrl_step(&c, &x, &o); /* 51 ms < passive_time */
  GD_CHECK_EQ_INT(o.state, GD_CS_PASSIVE);
  GD_CHECK(o.knee_torque == 0);
  /* leg length at θk = 0.6 rad is above 0.9 (lt + ls): flexion insufficient
   * but the knee still flexes on its own: passive */
  GD_CHECK(o.leg_length > 0.9 * 0.88);

  /* the knee stalls (θ̇k below 0.5 rad/s) with the leg still long -> active */
  x = sample(0.0, 3.0, 0.6, 0.2, 0);
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_ACTIVE);
  gdReal L, a, ad;
  gd_ctrl_leg(s.thigh_length, s.shank_length, x.thigh_angle, x.thigh_rate, x.knee_angle, x.knee_rate,
              &L, &a, &ad);
  GD_CHECK(ad < 0);
  /* τ = −k·min(α̇, 0) */
  GD_CHECK_NEAR(o.knee_torque, -s.k_flex * ad, 1e-9);
  GD_CHECK(o.knee_torque > 0);
  /* leg retracting (α̇ > 0): no torque */
  x = sample(0.0, -3.0, 0.6, 0.2, 0);
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_ACTIVE);
  GD_CHECK(o.knee_torque == 0);
  /* flexion sufficient (L < 0.9 (lt + ls) at θk = 1.2 rad): no torque */
  x = sample(0.0, 3.0, 1.2, 0.0, 0);
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK(o.leg_length < 0.9 * 0.88);
  GD_CHECK_EQ_INT(o.state, GD_CS_ACTIVE);
  GD_CHECK(o.knee_torque == 0);

  /* leg forward past alpha_extend = 80°: extend, τ = −ke (θk − θe) − be θ̇k;
   * just above 80° it stays active */
  x = sample(0.6, 2.0, 0.95, -3.0, 0);
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK(o.leg_angle > 80 * DEG);
  GD_CHECK_EQ_INT(o.state, GD_CS_ACTIVE);
  x = sample(0.6, 2.0, 0.5, -3.0, 0);
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK(o.leg_angle < 80 * DEG);
  GD_CHECK_EQ_INT(o.state, GD_CS_EXTEND);
  GD_CHECK_NEAR(o.knee_torque, -30.0 * (0.5 - 5 * DEG) - 1.5 * (-3.0), 1e-9);

  /* heel strike (load > 0.10 BW) -> stance */
  x.load = 0.2 * bw;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_STANCE);
  GD_CHECK(o.knee_torque == 0);

  /* sufficient passive flexion: passive until the stop angle, never active */
  gd_ctrl_init(&c, &s);
  x = sample(-0.2, 2.0, 1.3, 3.0, 0);
  int was_active = 0;
  for (int i = 0; i < 300; i++) {
    x.thigh_angle = (gdReal)(-0.2 + 0.004 * i); /* swings forward, knee held at 1.3 rad */
    x.knee_rate = 0.0;
    gd_ctrl_step(&c, &x, &o);
    was_active |= o.state == GD_CS_ACTIVE;
  }
  GD_CHECK(!was_active);
  GD_CHECK_EQ_INT(o.state, GD_CS_EXTEND);

  /* a sufficient passive peak (L < Lclr when the knee stops flexing), then the
   * normal extension lengthens the leg behind the hip: stays passive */
  gd_ctrl_init(&c, &s);
  x = sample(-0.1, 2.0, 1.2, 3.0, 0);
  gd_ctrl_step(&c, &x, &o); /* toe-off */
  x.knee_rate = 0.0;        /* the peak, at 1.2 rad: sufficient */
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_PASSIVE);
  x = sample(0.0, 2.0, 0.5, -3.0, 0); /* extending, L > Lclr, α > 80° */
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK(o.leg_length > 0.9 * 0.88 && o.leg_angle > 80 * DEG);
  GD_CHECK_EQ_INT(o.state, GD_CS_PASSIVE);
  GD_CHECK(o.knee_torque == 0);

  /* passive window expires with the knee still flexing: active at 100 ms */
  gd_ctrl_init(&c, &s);
  x = sample(-0.2, 1.0, 0.4, 2.0, 0);
  int t_active = -1;
  for (int i = 0; i < 200 && t_active < 0; i++) {
    gd_ctrl_step(&c, &x, &o);
    if (o.state == GD_CS_ACTIVE) t_active = i;
  }
  /* toe-off at step 0 resets the swing clock; 100 steps later the window ends */
  GD_CHECK_EQ_INT(t_active, 100);
}

/* docs/methods.md §5.1 logic: flexion, hold, stop, extend, and the hip PD */
static void test_geyer_fsm(void) {
  gdCtrlSettings s = gd_ctrl_default_settings;
  s.type = GD_CTRL_GEYER;
  s.pd.rate_max = 0;
  s.pd.torque_max = 0;
  gdController c;
  gdCtrlCommand o;
  GD_CHECK_EQ_INT(gd_ctrl_init(&c, &s), GD_OK);
  gdCtrlSample x = sample(-0.2, 3.0, 0.6, 2.0, 0);
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_FLEXION);
  /* α̇ reads 0 during the first 100 ms: no flexion torque, hip PD only */
  GD_CHECK(o.knee_torque == 0);
  GD_CHECK(o.leg_angle > o.alpha_target);
  GD_CHECK_NEAR(o.hip_torque, s.hip_kp * (o.leg_angle - o.alpha_target), 1e-9);
  GD_CHECK(o.hip_torque > 0); /* leg behind the target: hip flexion */
  for (int i = 0; i < 100; i++) gd_ctrl_step(&c, &x, &o);
  gdReal ad;
  gd_ctrl_leg(s.thigh_length, s.shank_length, x.thigh_angle, x.thigh_rate, x.knee_angle, x.knee_rate,
              NULL, NULL, &ad);
  GD_CHECK_EQ_INT(o.state, GD_CS_FLEXION);
  GD_CHECK_NEAR(o.knee_torque, -13.0 * ad, 1e-9);
  GD_CHECK_NEAR(o.hip_torque, s.hip_kp * (o.leg_angle - o.alpha_target) + s.hip_kd * ad, 1e-9);
  /* clearance length reached -> hold: damping of further flexion */
  x = sample(-0.1, 3.0, 1.2, 1.0, 0);
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_HOLD);
  GD_CHECK_NEAR(o.knee_torque, -5.5 * 1.0, 1e-9);
  /* past α_tgt + 8° -> stop: flexion torque braking the forward swing */
  x = sample(0.7, 2.0, 0.6, 0.0, 0);
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_STOP);
  GD_CHECK(o.leg_rate < 0);
  double stop = 250.0 * (o.alpha_target + 8 * DEG - o.leg_angle) * (1 - o.leg_rate / 10.0);
  GD_CHECK_NEAR(o.knee_torque, stop, 1e-9);
  GD_CHECK(o.knee_torque > 0);
  /* leg retracts (α̇ >= 0) -> stop + extend; extend term is an extension torque */
  x = sample(0.7, -1.0, 0.6, 0.0, 0);
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_STOP_EXTEND);
  gdReal L;
  gd_ctrl_leg(s.thigh_length, s.shank_length, x.thigh_angle, x.thigh_rate, x.knee_angle, x.knee_rate,
              &L, NULL, NULL);
  double stop2 = 250.0 * (o.alpha_target + 8 * DEG - o.leg_angle) * (1 - o.leg_rate / 10.0);
  GD_CHECK_NEAR(o.knee_torque, stop2 - 200.0 * (0.88 - L), 1e-9);
  /* contact -> stance, no torques */
  x.load = s.body_weight;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_STANCE);
  GD_CHECK(o.knee_torque == 0 && o.hip_torque == 0);
  /* the target leg angle moves with speed and stance offset */
  gd_ctrl_init(&c, &s);
  x = sample(0, 0, 0.3, 0, 0);
  x.hip_speed = 1.3;
  x.stance_offset = 0.2;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_NEAR(o.alpha_target, (85 - 5 * 0.2 - 5 * 1.3) * DEG, 1e-9);
}

/* impedance set A: the four states in order and their torques */
static void test_impedance_a(void) {
  gdCtrlSettings s = gd_ctrl_default_settings;
  s.type = GD_CTRL_IMPEDANCE;
  s.imp = gd_imp_set_a;
  s.pd.rate_max = 0;
  gdController c;
  gdCtrlCommand o;
  GD_CHECK_EQ_INT(gd_ctrl_init(&c, &s), GD_OK);
  double bw = s.body_weight;
  gdCtrlSample x = sample(0, 0, 10 * DEG, 0, bw);
  x.ankle_angle = 0;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_0);
  /* stance 1 knee: k = 3.7 N·m/deg about 8° */
  GD_CHECK_NEAR(o.knee_torque, -3.7 * (10 - 8), 1e-9);
  /* ankle: 5 N·m/deg about 5° (no cubic above −2°) */
  GD_CHECK_NEAR(o.ankle_torque, -5.0 * (0 - 5), 1e-9);
  /* ankle at −3° (cubic on): −5 (−3 − 5) − 0.5 (−3 + 2)³, still moving down */
  x.ankle_angle = -3 * DEG;
  x.ankle_rate = -0.1;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_0);
  GD_CHECK_NEAR(o.ankle_torque, -5.0 * (-3 - 5) - 0.5 * (-1.0) * (-1.0) * (-1.0), 1e-6);
  /* ankle < −2° and rising -> stance 2 */
  x.ankle_rate = 0.1;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_1);
  /* stance 2 knee: 2.53 N·m/deg + 7e-4 N·m/deg³ about 16° (at 26°: Δ = 10°) */
  x.knee_angle = 26 * DEG;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_NEAR(o.knee_torque, -2.53 * 10 - 7e-4 * 1000, 1e-6);
  /* unloading -> swing 1 */
  x.load = 0.01 * bw;
  x.knee_rate = 2.0;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_2);
  GD_CHECK_NEAR(o.knee_torque, -0.05 * (26 - 16.5) - 0.005 * 2.0 / DEG, 1e-6);
  /* still flexing: stays; starts extending -> swing 2 */
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_2);
  x.knee_rate = -1.0;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_3);
  /* swing 2 above 10°: damping only; below 10°: the spring switches on */
  GD_CHECK_NEAR(o.knee_torque, -0.012 * (-1.0) / DEG, 1e-6);
  x.knee_angle = 6 * DEG;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_NEAR(o.knee_torque, -2.3 * (6 - 10) - 0.012 * (-1.0) / DEG, 1e-6);
  /* contact -> stance 1 */
  x.load = 0.5 * bw;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_0);
}

/* impedance set B: AND / OR guards and the rad/s knee-rate threshold */
static void test_impedance_b(void) {
  gdCtrlSettings s = gd_ctrl_default_settings;
  s.type = GD_CTRL_IMPEDANCE;
  s.imp = gd_imp_set_b;
  s.pd.rate_max = 0;
  gdController c;
  gdCtrlCommand o;
  GD_CHECK_EQ_INT(gd_ctrl_init(&c, &s), GD_OK);
  double bw = s.body_weight;
  /* early stance: load alone does not exit (AND with ankle > 6°) */
  gdCtrlSample x = sample(0, 0, 5 * DEG, 0, 0.5 * bw);
  x.ankle_angle = 3 * DEG;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_0);
  GD_CHECK_NEAR(o.knee_torque, 0, 1e-9);
  GD_CHECK_NEAR(o.ankle_torque, -19.874 * (3 + 2) * DEG, 1e-6);
  x.ankle_angle = 7 * DEG;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_1);
  /* late stance -> early swing below 0.15 BW */
  x.load = 0.1 * bw;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_2);
  /* early swing: knee 55° flexing at 2 rad/s (115°/s) exits, because the
   * source compares θ̇k in rad/s with 3 */
  x.knee_angle = 55 * DEG;
  x.knee_rate = 4.0;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_2);
  GD_CHECK_NEAR(o.knee_torque, -39.749 * (55 - 60) * DEG - 0.063 * 4.0, 1e-6);
  x.knee_rate = 2.0;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_3);
  /* late swing: OR guard, knee below 30° with no load -> early stance */
  x.knee_angle = 40 * DEG;
  x.load = 0;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_3);
  x.knee_angle = 29 * DEG;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_EQ_INT(o.state, GD_CS_IMP_0);
}

/* PD tracker: law, torque limit, rate limit, flags */
static void test_pdtrack(void) {
  gdPdTrackSettings ps = gd_pdtrack_default_settings; /* 100, 2, 100 N·m, 20000 N·m/s, 1 kHz */
  gdPdTrack p;
  GD_CHECK_EQ_INT(gd_pdtrack_init(&p, &ps), GD_OK);
  /* first output is free of the rate limit */
  gdReal t = gd_pdtrack_step(&p, 0.1, 0, 0, 0, 0);
  GD_CHECK_NEAR(t, 10.0, 1e-9);
  GD_CHECK_EQ_INT(p.saturated, 0);
  /* a step to 2 rad: wants 200 N·m, limited to +20 N·m per ms and 100 N·m */
  t = gd_pdtrack_step(&p, 2.0, 0, 0, 0, 0);
  GD_CHECK_NEAR(t, 30.0, 1e-9);
  GD_CHECK_EQ_INT(p.saturated, GD_SAT_TORQUE | GD_SAT_RATE);
  for (int i = 0; i < 10; i++) t = gd_pdtrack_step(&p, 2.0, 0, 0, 0, 0);
  GD_CHECK_NEAR(t, 100.0, 1e-9);
  GD_CHECK_EQ_INT(p.saturated, GD_SAT_TORQUE);
  /* damping term and feed-forward */
  gd_pdtrack_init(&p, &ps);
  t = gd_pdtrack_step(&p, 0, 1.0, 0, 0.5, 3.0);
  GD_CHECK_NEAR(t, 2.0 * 0.5 + 3.0, 1e-9);
  /* non-finite request holds the output */
  t = gd_pdtrack_limit(&p, NAN);
  GD_CHECK_NEAR(t, 4.0, 1e-9);
  /* bad settings */
  ps.kp = -1;
  GD_CHECK_EQ_INT(gd_pdtrack_init(&p, &ps), GD_ERR_ARG);

  /* the PD controller type applies the same limiter */
  gdCtrlSettings s = gd_ctrl_default_settings;
  s.type = GD_CTRL_PD;
  s.pd.torque_max = 50;
  gdController c;
  gdCtrlCommand o;
  GD_CHECK_EQ_INT(gd_ctrl_init(&c, &s), GD_OK);
  GD_CHECK_EQ_INT(c.state, GD_CS_TRACK);
  gdCtrlSample x = sample(0, 0, 0.2, 0.1, 0);
  x.knee_ref = 0.3;
  gd_ctrl_step(&c, &x, &o);
  GD_CHECK_NEAR(o.knee_torque, 100 * 0.1 - 2 * 0.1, 1e-9);
  x.knee_ref = 2.0;
  for (int i = 0; i < 20; i++) gd_ctrl_step(&c, &x, &o);
  GD_CHECK_NEAR(o.knee_torque, 50.0, 1e-9);
  GD_CHECK(o.saturated & GD_SAT_TORQUE);
}

/* invalid settings are rejected with the field named */
static void test_reject(void) {
  char err[256];
  gdCtrlSettings s = gd_ctrl_default_settings;
  gdController c;
  GD_CHECK_EQ_INT(gd_ctrl_check(&s, err, sizeof err), GD_OK);
  s.k_flex = -1;
  GD_CHECK_EQ_INT(gd_ctrl_check(&s, err, sizeof err), GD_ERR_ARG);
  GD_CHECK_MSG(strstr(err, "k_flex") != NULL, "%s", err);
  GD_CHECK_EQ_INT(gd_ctrl_init(&c, &s), GD_ERR_ARG);
  s = gd_ctrl_default_settings;
  s.sample_rate = 0;
  GD_CHECK_EQ_INT(gd_ctrl_check(&s, err, sizeof err), GD_ERR_ARG);
  GD_CHECK(strstr(err, "sample_rate") != NULL);
  s = gd_ctrl_default_settings;
  s.thigh_length = NAN;
  GD_CHECK_EQ_INT(gd_ctrl_check(&s, err, sizeof err), GD_ERR_ARG);
  GD_CHECK(strstr(err, "thigh_length") != NULL);
  s = gd_ctrl_default_settings;
  s.unload_load = 0.5; /* above contact_load */
  GD_CHECK_EQ_INT(gd_ctrl_check(&s, err, sizeof err), GD_ERR_ARG);
  GD_CHECK(strstr(err, "unload_load") != NULL);
  s = gd_ctrl_default_settings;
  s.type = GD_CTRL_IMPEDANCE;
  s.imp.state[2].knee.b = -0.1;
  GD_CHECK_EQ_INT(gd_ctrl_check(&s, err, sizeof err), GD_ERR_ARG);
  GD_CHECK_MSG(strstr(err, "imp.state[2].knee") != NULL, "%s", err);
  s = gd_ctrl_default_settings;
  s.type = 99;
  GD_CHECK_EQ_INT(gd_ctrl_check(&s, err, sizeof err), GD_ERR_ARG);
  GD_CHECK(gd_ctrl_init(NULL, &s) == GD_ERR_ARG);
  /* names */
  GD_CHECK(!strcmp(gd_ctrl_state_str(GD_CS_ACTIVE), "active"));
  GD_CHECK(!strcmp(gd_ctrl_type_str(GD_CTRL_GEYER), "geyer"));
  GD_CHECK(!strcmp(gd_ctrl_state_str(-3), "unknown"));
}

/* non-finite inputs: error, state and output held */
static void test_nonfinite(void) {
  gdCtrlSettings s = gd_ctrl_default_settings;
  gdController c;
  gdCtrlCommand o;
  gd_ctrl_init(&c, &s);
  gdCtrlSample x = sample(0, 0, 0.5, 0, 0);
  gd_ctrl_step(&c, &x, &o);
  int st = c.state;
  x.thigh_rate = NAN;
  GD_CHECK_EQ_INT(gd_ctrl_step(&c, &x, &o), GD_ERR_NONFINITE);
  GD_CHECK_EQ_INT(c.state, st);
  GD_CHECK(o.knee_torque == c.pd.tau);
  GD_CHECK_EQ_INT(gd_ctrl_step(&c, NULL, &o), GD_ERR_ARG);
}

/* the same input sequence gives bit-identical commands */
static void run_sequence(int type, double* out, int n) {
  gdCtrlSettings s = gd_ctrl_default_settings;
  s.type = type;
  gdController c;
  gdCtrlCommand o;
  gd_ctrl_init(&c, &s);
  for (int i = 0; i < n; i++) {
    double t = i * 1e-3;
    gdCtrlSample x = sample(-0.3 + 1.2 * t, 1.2, 0.6 + 0.8 * sin(6 * t), 4.8 * cos(6 * t),
                            i < 20 ? 700 : (i > 450 ? 400 : 0));
    x.ankle_angle = 0.1 * sin(10 * t);
    x.ankle_rate = cos(10 * t);
    gd_ctrl_step(&c, &x, &o);
    out[i] = o.knee_torque + 1e3 * o.state + o.hip_torque;
  }
}

static void test_deterministic(void) {
  static double a[500], b[500];
  for (int type = 0; type < GD_NCTRLTYPE; type++) {
    run_sequence(type, a, 500);
    run_sequence(type, b, 500);
    GD_CHECK(memcmp(a, b, sizeof a) == 0);
  }
}

int main(void) {
  test_leg_geometry();
  test_leg_phi();
  test_paper_fsm();
  test_geyer_fsm();
  test_impedance_a();
  test_impedance_b();
  test_pdtrack();
  test_reject();
  test_nonfinite();
  test_deterministic();
  printf("sizeof(gdController) = %zu bytes\n", sizeof(gdController));
  GD_CHECK(sizeof(gdController) <= 256);
  return gd_test_result();
}
