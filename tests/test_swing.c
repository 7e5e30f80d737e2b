/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests of src/trial/swing.c: foot geometry, the energy balance of the closed
 * loop, scraping without enough passive flexion and its prevention by the
 * paper's controller, clearance growing with the flexion gain, replay of a
 * recorded hip torque, step-size convergence, determinism and bad settings;
 * the sines and cosines the loop shares between its RK4 steps and its
 * figures against libm at every state. */
#include <math.h>
#include <string.h>

#include "gaitdyn/core/kinematics.h"
#include "gaitdyn/trial/swing.h"
#include "gaitdyn/core/preset.h"
#include "test.h"

#define DEG 0.017453292519943295
#define NTRAJ 2000

static gdModel model;
static gdSwingSample traj[NTRAJ], traj2[NTRAJ];

/* a swing with the default damper and the given controller type */
static gdSwingResult run(int type, double knee_rate0, double k_flex, gdSwingSample* tr, size_t* n) {
  gdSwingSettings s = gd_swing_default_settings;
  s.add_damper = 1;
  s.knee_rate0 = knee_rate0;
  gdCtrlSettings c = gd_ctrl_default_settings;
  c.type = type;
  c.k_flex = (gdReal)k_flex;
  if (type == GD_CTRL_GEYER) s.hip = GD_HIP_CONTROLLER;
  gdSwingResult r;
  char err[256] = "";
  gdStatus st = gd_swing_run(&model, &s, &c, &r, tr, tr ? NTRAJ : 0, n, err, sizeof err);
  GD_CHECK_MSG(st == GD_OK, "%s", err);
  return r;
}

/* clearance geometry against the kinematics of the model */
static void test_geometry(void) {
  const gdFoot f = {0.08, 0.15, 0.05};
  const double lt = model.thigh.length, ls = model.shank.length, ground = lt + ls + 0.08;
  /* standing straight: the sole lies on the ground */
  const double q0[2] = {0, 0};
  GD_CHECK_NEAR(gd_swing_clearance(lt, ls, &f, ground, q0), 0, 1e-12);
  /* flexed knee, leg line vertical (θt = φ): toe lower than heel when θs > 0 */
  double phi, L;
  gd_kinematics_triangle(&L, &phi, lt, ls, 40 * DEG);
  const double q[2] = {phi, 40 * DEG - phi};
  gdLeg leg;
  GD_CHECK_EQ_INT(gd_kinematics_leg(&leg, &model, q, NULL), GD_OK);
  GD_CHECK_NEAR(leg.ankle[0], 0, 1e-12);
  /* toe: ankle − h cos θs − toe sin θs (θs > 0 tips the toe down) */
  const double toe = leg.ankle[1] - 0.08 * cos(q[1]) - 0.15 * sin(q[1]);
  GD_CHECK_NEAR(gd_swing_clearance(lt, ls, &f, ground, q), toe + ground, 1e-12);
  /* 40° knee flexion under the hip clears by about 1 cm */
  GD_CHECK(toe + ground > 0.0 && toe + ground < 0.02);
}

/* the closed loop conserves energy: ΔE = W_hip + W_knee + W_stop − E_damper */
static void test_energy_balance(void) {
  for (int type = 0; type < GD_NCTRLTYPE; type++) {
    if (type == GD_CTRL_PD) continue;
    gdSwingResult r = run(type, 4.0, 13.0, NULL, NULL);
    const double bal = r.hip_work + r.knee_work + r.stop_work - r.damper_energy - r.energy_change;
    const double scale = fabs(r.hip_work) + fabs(r.knee_work) + fabs(r.stop_work) + r.damper_energy;
    GD_CHECK_MSG(fabs(bal) < 1e-4 * scale + 1e-5, "%s: balance %.3g J of %.3g J",
                 gd_ctrl_type_str(type), bal, scale);
    GD_CHECK(r.damper_energy > 0);
    GD_CHECK_EQ_INT(r.end, GD_SWING_HEEL_STRIKE);
    GD_CHECK(r.swing_time > 0.2 && r.swing_time < 0.7);
    printf("  %-9s T %.3f s, MTC %5.1f mm, α_HS %.1f°, θk_HS %5.1f°, peak τk %5.1f N·m, "
           "peak P %6.1f W, damper %.2f J, balance %.1e J\n",
           gd_ctrl_type_str(type), r.swing_time, r.min_clearance * 1e3, r.leg_angle_hs / DEG,
           r.knee_angle_hs / DEG, r.peak_knee_torque, r.peak_knee_power, r.damper_energy, bal);
  }
}

/* a stiff toe-off (knee flexing at only 1 rad/s) scrapes the ground with the
 * passive knee; the paper's controller adds flexion and clears it */
static void test_scrape_prevented(void) {
  gdSwingResult p = run(GD_CTRL_PASSIVE, 1.0, 0, NULL, NULL);
  gdSwingResult c = run(GD_CTRL_PAPER, 1.0, 13.0, NULL, NULL);
  printf("  stiff toe-off: passive MTC %.1f mm, paper (k = 13) MTC %.1f mm\n",
         p.min_clearance * 1e3, c.min_clearance * 1e3);
  GD_CHECK(p.scraped && p.min_clearance < 0);
  GD_CHECK(!c.scraped && c.min_clearance > 0.01);
  GD_CHECK(c.knee_max > p.knee_max + 5 * DEG);
  /* with enough passive flexion the paper controller stays out of the way:
   * the clearance is the passive one */
  gdSwingResult p4 = run(GD_CTRL_PASSIVE, 4.0, 0, NULL, NULL);
  gdSwingResult c4 = run(GD_CTRL_PAPER, 4.0, 13.0, NULL, NULL);
  GD_CHECK_NEAR(c4.min_clearance, p4.min_clearance, 1e-3);
}

/* minimum toe clearance does not fall as the flexion gain grows, and rises
 * clearly over the range */
static void test_gain_monotonic(void) {
  const double k[] = {0, 2.5, 5, 10, 20, 40};
  double prev = -1;
  double mtc[6];
  for (int i = 0; i < 6; i++) {
    gdSwingResult r = run(GD_CTRL_PAPER, 1.0, k[i], NULL, NULL);
    mtc[i] = r.min_clearance;
    GD_CHECK_MSG(r.min_clearance >= prev - 1e-4, "k = %g: MTC %.4f m below %.4f m", k[i],
                 r.min_clearance, prev);
    prev = r.min_clearance;
  }
  printf("  MTC vs k_flex (0, 2.5, 5, 10, 20, 40 N·m·s/rad): %.1f %.1f %.1f %.1f %.1f %.1f mm\n",
         mtc[0] * 1e3, mtc[1] * 1e3, mtc[2] * 1e3, mtc[3] * 1e3, mtc[4] * 1e3, mtc[5] * 1e3);
  GD_CHECK(mtc[4] - mtc[0] > 0.02);
}

/* heel strike is the leg's most forward point, past the vertical */
static void test_heel_strike(void) {
  size_t n = 0;
  gdSwingResult r = run(GD_CTRL_PAPER, 4.0, 13.0, traj, &n);
  GD_CHECK(n > 100 && n < NTRAJ);
  GD_CHECK_NEAR(traj[n - 1].time, r.swing_time, 1e-12);
  GD_CHECK_NEAR(traj[n - 1].leg_angle, r.leg_angle_hs, 1e-12);
  GD_CHECK(r.leg_angle_hs < 90 * DEG);
  /* α fell until the last-but-one sample and rose at the last */
  GD_CHECK(traj[n - 1].leg_angle > traj[n - 2].leg_angle);
  GD_CHECK(traj[n - 2].leg_angle <= traj[n - 3].leg_angle);
  /* the trajectory is sampled at the controller rate */
  GD_CHECK_NEAR(traj[1].time - traj[0].time, 1e-3, 1e-12);
  /* the controller went through its three phases */
  int seen[GD_NCTRLSTATE] = {0};
  for (size_t i = 0; i < n; i++) seen[traj[i].state] = 1;
  GD_CHECK(seen[GD_CS_PASSIVE] && seen[GD_CS_EXTEND]);
}

/* replaying the hip torque of a PD swing as a recording gives the same swing */
static void test_recorded_hip(void) {
  size_t n = 0, n2 = 0;
  gdSwingResult r = run(GD_CTRL_PAPER, 4.0, 13.0, traj, &n);
  static double t[NTRAJ], tau[NTRAJ];
  for (size_t i = 0; i < n; i++) t[i] = traj[i].time, tau[i] = traj[i].hip_torque;
  /* extend the recording a little so the end is the heel strike */
  t[n] = t[n - 1] + 0.1;
  tau[n] = tau[n - 1];
  gdSwingSettings s = gd_swing_default_settings;
  s.add_damper = 1;
  s.hip = GD_HIP_RECORDED;
  s.hip_time = t;
  s.hip_torque = tau;
  s.hip_n = n + 1;
  gdCtrlSettings c = gd_ctrl_default_settings;
  gdSwingResult r2;
  GD_CHECK_EQ_INT(gd_swing_run(&model, &s, &c, &r2, traj2, NTRAJ, &n2, NULL, 0), GD_OK);
  GD_CHECK_EQ_INT(r2.end, GD_SWING_HEEL_STRIKE);
  GD_CHECK_NEAR(r2.swing_time, r.swing_time, 1e-9);
  GD_CHECK_NEAR(r2.knee_angle_hs, r.knee_angle_hs, 1e-9);
  GD_CHECK_NEAR(r2.min_clearance, r.min_clearance, 1e-9);
  /* a recording that ends early ends the swing */
  s.hip_n = n / 2;
  GD_CHECK_EQ_INT(gd_swing_run(&model, &s, &c, &r2, NULL, 0, NULL, NULL, 0), GD_OK);
  GD_CHECK_EQ_INT(r2.end, GD_SWING_INPUT_END);
  GD_CHECK(r2.swing_time <= t[n / 2 - 1] + 2e-3);
}

/* finer plant steps change the figures little (the loop runs at 1 kHz) */
static void test_convergence(void) {
  gdSwingSettings s = gd_swing_default_settings;
  s.add_damper = 1;
  gdCtrlSettings c = gd_ctrl_default_settings;
  gdSwingResult a, b;
  GD_CHECK_EQ_INT(gd_swing_run(&model, &s, &c, &a, NULL, 0, NULL, NULL, 0), GD_OK);
  s.substeps = 8;
  GD_CHECK_EQ_INT(gd_swing_run(&model, &s, &c, &b, NULL, 0, NULL, NULL, 0), GD_OK);
  GD_CHECK_NEAR(a.min_clearance, b.min_clearance, 5e-4);
  GD_CHECK_NEAR(a.knee_angle_hs, b.knee_angle_hs, 0.5 * DEG);
  GD_CHECK_NEAR(a.swing_time, b.swing_time, 2e-3);
}

/* the same inputs give bit-identical results */
static void test_deterministic(void) {
  gdSwingResult a = run(GD_CTRL_GEYER, 4.0, 13.0, NULL, NULL);
  gdSwingResult b = run(GD_CTRL_GEYER, 4.0, 13.0, NULL, NULL);
  GD_CHECK(memcmp(&a, &b, sizeof a) == 0);
  GD_CHECK(a.end == GD_SWING_HEEL_STRIKE || a.end == GD_SWING_TIMEOUT);
}

/* bad settings are rejected with the field named */
static void test_reject(void) {
  char err[256] = "";
  gdSwingResult r;
  gdSwingSettings s = gd_swing_default_settings;
  gdCtrlSettings c = gd_ctrl_default_settings;
  s.valve = 0;
  GD_CHECK_EQ_INT(gd_swing_run(&model, &s, &c, &r, NULL, 0, NULL, err, sizeof err), GD_ERR_ARG);
  GD_CHECK_MSG(strstr(err, "valve") != NULL, "%s", err);
  s = gd_swing_default_settings;
  s.hip = GD_HIP_CONTROLLER; /* paper controller has no hip output */
  GD_CHECK_EQ_INT(gd_swing_run(&model, &s, &c, &r, NULL, 0, NULL, err, sizeof err), GD_ERR_ARG);
  GD_CHECK(strstr(err, "geyer") != NULL);
  s = gd_swing_default_settings;
  s.hip = GD_HIP_RECORDED;
  GD_CHECK_EQ_INT(gd_swing_run(&model, &s, &c, &r, NULL, 0, NULL, err, sizeof err), GD_ERR_ARG);
  GD_CHECK(strstr(err, "hip recording") != NULL);
  s = gd_swing_default_settings;
  c.k_flex = -2;
  GD_CHECK_EQ_INT(gd_swing_run(&model, &s, &c, &r, NULL, 0, NULL, err, sizeof err), GD_ERR_ARG);
  GD_CHECK(strstr(err, "k_flex") != NULL);
  GD_CHECK(!strcmp(gd_swing_end_str(GD_SWING_HEEL_STRIKE), "heel strike"));
}

/* the loop's shared sin/cos of θt, θs (rotated along the steps, recomputed
 * every 8th) stay within a few ulp of libm's at every state, and each
 * sample's leg geometry and clearance equal the public functions' */
static void test_shared_trig(void) {
  for (int sub = 1; sub <= 4; sub += 3) {
    gdSwingSettings s = gd_swing_default_settings;
    s.add_damper = 1;
    s.substeps = sub;
    gdCtrlSettings c = gd_ctrl_default_settings;
    static gdSwingSim sim;
    GD_CHECK_EQ_INT(gd_swing_init(&sim, &model, &s, &c, NULL, 0), GD_OK);
    double worst = 0, worst_leg = 0;
    while (!sim.done) {
      GD_CHECK_EQ_INT(gd_swing_step(&sim), GD_OK);
      const double ex[4] = {sin(sim.d.q[0]), cos(sim.d.q[0]), sin(sim.d.q[1]), cos(sim.d.q[1])};
      for (int i = 0; i < 4; i++) worst = fmax(worst, fabs(sim.sc[i] - ex[i]));
      gdLeg leg;
      GD_CHECK_EQ_INT(gd_kinematics_leg(&leg, &sim.model, sim.d.q, sim.d.qd), GD_OK);
      worst_leg = fmax(worst_leg, fabs(sim.last.leg_angle - leg.alpha));
      worst_leg = fmax(worst_leg, fabs(sim.last.leg_length - leg.length));
      worst_leg = fmax(worst_leg, 1e-2 * fabs(sim.last.leg_rate - leg.alpha_rate));
      GD_CHECK_NEAR(sim.last.clearance,
                    gd_swing_clearance(sim.model.thigh.length, sim.model.shank.length, &s.foot,
                                       -sim.ground_y, sim.d.q),
                    1e-15);
    }
    printf("swing, %d substep(s): shared sin/cos within %.2g of libm, leg geometry within %.2g\n",
           sub, worst, worst_leg);
    GD_CHECK(worst <= 2e-15);
    GD_CHECK(worst_leg <= 1e-14);
  }
}

int main(void) {
  if (gd_model_preset(&model, "winter75", NULL, 0) != GD_OK) {
    printf("winter75 preset unavailable\n");
    return 1;
  }
  test_geometry();
  test_energy_balance();
  test_scrape_prevented();
  test_gain_monotonic();
  test_heel_strike();
  test_recorded_hip();
  test_convergence();
  test_deterministic();
  test_reject();
  test_shared_trig();
  return gd_test_result();
}
