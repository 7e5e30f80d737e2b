/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: closed-loop swing simulation (include/gaitdyn/trial/swing.h).
 *
 * Forward dynamics with the damper (gd_integrate_rk4) + a controller
 * sampled at its own rate (gd_ctrl_step, zero-order hold) + a hip input,
 * from toe-off to heel strike, with the figures a knee engineer tunes by.
 * No allocation in init or step. */
#include <math.h>
#include <string.h>

#include "gaitdyn/core/damper.h"
#include "gaitdyn/trial/swing.h"
#include "core/control_internal.h"
#include "core/dynamics_internal.h"
#include "core/internal.h"


const gdSwingSettings gd_swing_default_settings = {
    .thigh0 = -10.0 * GD_DEG,     /* rad */
    .knee0 = 40.0 * GD_DEG,       /* rad */
    .thigh_rate0 = 2.5,        /* rad/s */
    .knee_rate0 = 4.0,         /* rad/s */
    .valve = 1.0,              /* - */
    .add_damper = 0,
    .substeps = 1,
    .stop_k = 300.0,           /* N·m/rad */
    .stop_b = 5.0,             /* N·m·s/rad */
    .t_max = 0.8,              /* s */
    .hip = GD_HIP_PD,
    .hip_target = 70.0 * GD_DEG,  /* rad */
    .hip_kp = 40.0,            /* N·m/rad */
    .hip_kd = 5.0,             /* N·m·s/rad */
    .hip_max = 50.0,           /* N·m */
    .speed = 1.3,              /* m/s */
    .hip_time = NULL,
    .hip_torque = NULL,
    .hip_n = 0,
    .foot = {0.08, 0.15, 0.05}, /* m */
    .ground = 0.0,             /* m: lt + ls + ankle_height */
};

static const char* const end_names[] = {"running", "heel strike", "end of the hip recording",
                                        "timeout", "dynamics failed"};

const char* gd_swing_end_str(int end) {
  return (end >= 0 && end <= GD_SWING_FAILED) ? end_names[end] : "unknown";
}

/* ------------------------------------------------------------------------ */
/* geometry                                                                 */

/* the clearance from sc = [sin θt, cos θt, sin θs, cos θs] */
static double clearance_sc(double lt, double ls, const gdFoot* f, double ground,
                           const double sc[4]) {
  /* ankle from the segment angles; shank down-axis u and forward axis n */
  const double ct = sc[1], ss = sc[2], cs = sc[3];
  const double ay = -lt * ct - ls * cs;
  const double uy = -cs, ny = -ss;
  /* sole points: toe and heel, ankle_height below the ankle along u */
  const double toe = ay + f->ankle_height * uy + f->toe * ny;
  const double heel = ay + f->ankle_height * uy - f->heel * ny;
  const double low = toe < heel ? toe : heel;
  return low + ground;
}

double gd_swing_clearance(double lt, double ls, const gdFoot* f, double ground,
                          const double q[2]) {
  double sc[4];
  gdi_sincos_q(q, sc);
  return clearance_sc(lt, ls, f, ground, sc);
}

/* ------------------------------------------------------------------------ */
/* settings                                                                 */

gdStatus gd_swing_check(const gdSwingSettings* s, char* err, size_t err_sz) {
  GD_RETURN_IF(!s, GD_ERR_ARG, err, err_sz, "swing settings: NULL");
  GD_RETURN_IF(!isfinite(s->thigh0) || !isfinite(s->knee0) || !isfinite(s->thigh_rate0) ||
                   !isfinite(s->knee_rate0),
               GD_ERR_ARG, err, err_sz, "toe-off state: expected finite angles and rates");
  GD_RETURN_IF(!(s->valve > 0 && s->valve <= 1), GD_ERR_ARG, err, err_sz,
               "valve: expected an opening in (0, 1]");
  GD_RETURN_IF(s->substeps < 1 || s->substeps > 1000, GD_ERR_ARG, err, err_sz,
               "substeps: expected 1..1000");
  GD_RETURN_IF(!(s->stop_k >= 0) || !(s->stop_b >= 0) || !isfinite(s->stop_k + s->stop_b),
               GD_ERR_ARG, err, err_sz, "extension stop: expected stop_k, stop_b >= 0");
  GD_RETURN_IF(!(s->t_max > 0 && s->t_max <= 10), GD_ERR_ARG, err, err_sz,
               "t_max: expected (0, 10] s");
  GD_RETURN_IF(s->hip < 0 || s->hip >= GD_NHIPINPUT, GD_ERR_ARG, err, err_sz,
               "hip: expected pd, recorded or controller");
  GD_RETURN_IF(!isfinite(s->hip_target) || !(s->hip_kp >= 0) || !(s->hip_kd >= 0) ||
                   !(s->hip_max >= 0) || !isfinite(s->hip_kp) || !isfinite(s->hip_kd) ||
                   !isfinite(s->hip_max),
               GD_ERR_ARG, err, err_sz,
               "hip PD: expected a finite target and finite gains and limit >= 0");
  if (s->hip == GD_HIP_RECORDED) {
    GD_RETURN_IF(!s->hip_time || !s->hip_torque || s->hip_n < 2, GD_ERR_ARG, err, err_sz,
                 "hip recording: expected at least 2 samples");
    for (size_t i = 0; i < s->hip_n; i++) {
      GD_RETURN_IF(!isfinite(s->hip_time[i]) || !isfinite(s->hip_torque[i]), GD_ERR_ARG, err,
                   err_sz, "hip recording: sample %zu is not finite", i + 1);
      GD_RETURN_IF(i > 0 && !(s->hip_time[i] > s->hip_time[i - 1]), GD_ERR_ARG, err, err_sz,
                   "hip recording: time not increasing at sample %zu", i + 1);
    }
  }
  GD_RETURN_IF(!(s->speed >= 0 && s->speed < 10), GD_ERR_ARG, err, err_sz,
               "speed: expected [0, 10) m/s");
  GD_RETURN_IF(!(s->foot.ankle_height >= 0) || !(s->foot.toe >= 0) || !(s->foot.heel >= 0) ||
                   !isfinite(s->foot.ankle_height + s->foot.toe + s->foot.heel),
               GD_ERR_ARG, err, err_sz, "foot: expected ankle height, toe and heel >= 0 m");
  GD_RETURN_IF(!(s->ground >= 0) || !isfinite(s->ground), GD_ERR_ARG, err, err_sz,
               "ground: expected >= 0 m (0 = standing leg length)");
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* loop                                                                     */

/* leg angle, its rate and the leg length of the current state: the
 * controller's geometry (control.h, control_internal.h; the library's gdReal
 * is double) on the sines and cosines of the state shared with the RK4 step
 * (sin/cos θk by the angle-addition formulas); tests/test_controller.c and
 * tests/test_swing.c check it against gd_ctrl_leg and gd_kinematics_leg */
static void leg_of(const gdSwingSim* sim, double* alpha, double* alpha_rate, double* length) {
  const double lt = sim->model.thigh.length, ls = sim->model.shank.length;
  const double* sc = sim->sc;
  const double sk = sc[0] * sc[3] + sc[1] * sc[2], ck = sc[1] * sc[3] - sc[0] * sc[2];
  const double kt = sim->d.q[0] + sim->d.q[1], kr = sim->d.qd[0] + sim->d.qd[1];
  const double L2 = lt * lt + ls * ls + 2.0 * lt * ls * ck;
  *length = sqrt(L2);
  *alpha = GDI_PI_2 - sim->d.q[0] + gdi_leg_phi(lt, ls, kt, sk, ck);
  *alpha_rate = -sim->d.qd[0] + ls * (ls + lt * ck) / L2 * kr;
}

/* hip torque of the recording at time t (linear, cursor moves forward) */
static double hip_recorded(gdSwingSim* sim, double t) {
  const gdSwingSettings* s = &sim->s;
  while (sim->hip_i + 2 < s->hip_n && s->hip_time[sim->hip_i + 1] <= t) sim->hip_i++;
  const size_t i = sim->hip_i;
  const double t0 = s->hip_time[i], t1 = s->hip_time[i + 1];
  double w = (t - t0) / (t1 - t0);
  if (w < 0) w = 0;
  if (w > 1) w = 1;
  return s->hip_torque[i] + w * (s->hip_torque[i + 1] - s->hip_torque[i]);
}

/* the sample and the figures of the current state */
static void observe(gdSwingSim* sim) {
  const gdModel* m = &sim->model;
  gdSwingSample* o = &sim->last;
  double alpha, alpha_rate, L;
  leg_of(sim, &alpha, &alpha_rate, &L);
  o->time = sim->d.time;
  o->thigh = sim->d.q[0];
  o->knee = sim->d.q[0] + sim->d.q[1];
  o->thigh_rate = sim->d.qd[0];
  o->knee_rate = sim->d.qd[0] + sim->d.qd[1];
  o->leg_angle = alpha;
  o->leg_rate = alpha_rate;
  o->leg_length = L;
  o->clearance = clearance_sc(m->thigh.length, m->shank.length, &sim->s.foot, -sim->ground_y,
                              sim->sc);
  o->damper_torque = NAN; /* filled from the next RK4 step's first stage (or at the end) */
  o->state = sim->ctrl.state;
  /* running figures */
  gdSwingResult* r = &sim->r;
  /* minimum toe clearance: from the first fall of the clearance on */
  if (r->steps > 0 && o->clearance < sim->clear_prev) sim->mtc_window = 1;
  if (sim->mtc_window && o->clearance < r->min_clearance) {
    r->min_clearance = o->clearance;
    r->t_min_clearance = o->time;
  }
  sim->clear_prev = o->clearance;
  if (o->knee > r->knee_max) r->knee_max = o->knee;
}

gdStatus gd_swing_init(gdSwingSim* sim, const gdModel* m, const gdSwingSettings* s,
                       const gdCtrlSettings* cs, char* err, size_t err_sz) {
  GD_RETURN_IF(!sim || !m || !s || !cs, GD_ERR_ARG, err, err_sz, "swing: NULL argument");
  GD_TRY(gd_swing_check(s, err, err_sz));
  memset(sim, 0, sizeof *sim);
  sim->model = *m;
  sim->s = *s;
  /* the default damper when asked for and the model has none */
  if (s->add_damper && sim->model.damper.law == GD_DAMPER_NONE) {
    sim->model.damper = gd_damper_default;
    /* the damper geometry needs β + θk > 0 over the knee range: narrow the
     * hyperextension end of the range to −β/2 when it reaches −β */
    if (sim->model.damper.beta + sim->model.knee_min <= 0)
      sim->model.knee_min = -0.5 * sim->model.damper.beta;
  }
  GD_TRY(gd_model_finalize(&sim->model, err, err_sz));
  /* controller with the model's segment lengths */
  sim->cs = *cs;
  sim->cs.thigh_length = (gdReal)sim->model.thigh.length;
  sim->cs.shank_length = (gdReal)sim->model.shank.length;
  gdStatus st = gd_ctrl_check(&sim->cs, err, err_sz);
  if (st != GD_OK) return st;
  GD_TRY(gd_ctrl_init(&sim->ctrl, &sim->cs));
  gd_ctrl_start_swing(&sim->ctrl);
  GD_RETURN_IF(s->hip == GD_HIP_CONTROLLER && cs->type != GD_CTRL_GEYER, GD_ERR_ARG, err, err_sz,
               "hip: 'controller' needs the geyer controller (the only one with a hip output)");
  sim->dt = 1.0 / (double)sim->cs.sample_rate;
  /* ground: hip height minus the standing leg length */
  const double depth = s->ground > 0 ? s->ground
                                     : sim->model.thigh.length + sim->model.shank.length +
                                           s->foot.ankle_height;
  sim->ground_y = -depth;
  /* toe-off state */
  gd_data_init(&sim->d);
  sim->d.q[0] = s->thigh0;
  sim->d.q[1] = s->knee0 - s->thigh0;
  sim->d.qd[0] = s->thigh_rate0;
  sim->d.qd[1] = s->knee_rate0 - s->thigh_rate0;
  sim->d.valve = s->valve;
  gdi_sincos_q(sim->d.q, sim->sc);
  gdi_sincos(sim->model.damper.beta, &sim->beta_sc[0], &sim->beta_sc[1]);
  double e[2];
  gd_energy(&sim->model, &sim->d, e);
  sim->e0 = e[0] + e[1];
  sim->r.min_clearance = INFINITY;
  sim->r.knee_max = -INFINITY;
  sim->r.end = GD_SWING_RUNNING;
  observe(sim);
  sim->r.toe_off_clearance = sim->last.clearance;
  sim->p_damper = NAN; /* power at the start of the previous interval: none yet */
  sim->alpha_prev = sim->last.leg_angle;
  sim->passed_vertical = sim->last.leg_angle < (GD_PI / 2);
  return GD_OK;
}

/* close the swing: figures at the final state */
static void finish(gdSwingSim* sim, int end) {
  gdSwingResult* r = &sim->r;
  /* damper at the final state closes the trapezoid of the last interval */
  sim->last.damper_torque =
      gd_damper_torque(&sim->model.damper, sim->last.knee, sim->last.knee_rate, sim->d.valve);
  if (isfinite(sim->p_damper))
    r->damper_energy += 0.5 * (sim->p_damper - sim->last.damper_torque * sim->last.knee_rate) * sim->dt;
  double e[2];
  gd_energy(&sim->model, &sim->d, e);
  r->end = end;
  r->swing_time = sim->d.time;
  r->leg_angle_hs = sim->last.leg_angle;
  r->knee_angle_hs = sim->last.knee;
  r->energy_change = e[0] + e[1] - sim->e0;
  if (!sim->mtc_window) {
    /* the clearance never fell: its minimum is at toe-off */
    r->min_clearance = r->toe_off_clearance;
    r->t_min_clearance = 0;
  }
  r->scraped = r->min_clearance < 0;
  sim->done = 1;
}

gdStatus gd_swing_step(gdSwingSim* sim) {
  if (!sim) return GD_ERR_ARG;
  if (sim->done) return GD_OK;
  gdSwingResult* r = &sim->r;
  /* the sample of the interval's start state, with its commands below */
  sim->applied = sim->last;
  const gdSwingSample* const prev = &sim->applied;

  /* sensors -> controller (zero-order hold over the interval) */
  gdCtrlSample in;
  memset(&in, 0, sizeof in);
  in.thigh_angle = (gdReal)prev->thigh;
  in.thigh_rate = (gdReal)prev->thigh_rate;
  in.knee_angle = (gdReal)prev->knee;
  in.knee_rate = (gdReal)prev->knee_rate;
  in.load = 0; /* swing: foot unloaded */
  in.hip_speed = (gdReal)sim->s.speed;
  gdCtrlCommand cmd;
  const gdReal leg[3] = {(gdReal)prev->leg_length, (gdReal)prev->leg_angle,
                         (gdReal)prev->leg_rate};
  gdStatus st = gdi_ctrl_step_leg(&sim->ctrl, &in, &cmd, leg);
  if (st != GD_OK) {
    finish(sim, GD_SWING_FAILED);
    return st;
  }
  sim->tau_knee = cmd.knee_torque;

  /* hip input */
  double hip = 0;
  if (sim->s.hip == GD_HIP_RECORDED) {
    if (prev->time > sim->s.hip_time[sim->s.hip_n - 1]) {
      finish(sim, GD_SWING_INPUT_END);
      return GD_OK;
    }
    hip = hip_recorded(sim, prev->time);
  } else if (sim->s.hip == GD_HIP_CONTROLLER) {
    hip = cmd.hip_torque;
  } else {
    /* pd toward the target leg angle: flexion + moves the leg forward (α falls) */
    hip = sim->s.hip_kp * (prev->leg_angle - sim->s.hip_target) + sim->s.hip_kd * prev->leg_rate;
    if (sim->s.hip_max > 0 && hip > sim->s.hip_max) hip = sim->s.hip_max;
    if (sim->s.hip_max > 0 && hip < -sim->s.hip_max) hip = -sim->s.hip_max;
  }
  sim->tau_hip = hip;
  sim->applied.knee_torque = sim->tau_knee;
  sim->applied.hip_torque = hip;
  sim->applied.state = cmd.state;

  /* plant: RK4 substeps with the inputs held; the extension stop is
   * re-evaluated at each substep */
  sim->d.tau_hip = hip;
  const double h = sim->dt / sim->s.substeps;
  const double q0 = sim->d.q[0], k0 = sim->d.q[0] + sim->d.q[1];
  for (int i = 0; i < sim->s.substeps; i++) {
    const double kb = sim->d.q[0] + sim->d.q[1], kbd = sim->d.qd[0] + sim->d.qd[1];
    const double stop = kb < 0 ? -sim->s.stop_k * kb - sim->s.stop_b * kbd : 0.0;
    sim->d.tau_knee = sim->tau_knee + stop;
    /* the new state's sines and cosines: rotated from this step's (a
     * fraction of an ulp each), recomputed every 8th step so at most 7
     * rotations chain */
    st = gdi_integrate_rk4_sc(&sim->model, &sim->d, h, sim->sc, sim->sc, sim->beta_sc,
                              (sim->d.index & 7) != 7);
    if (st != GD_OK) {
      finish(sim, GD_SWING_FAILED);
      return st;
    }
    r->stop_work += stop * (sim->d.q[0] + sim->d.q[1] - kb);
  }
  r->steps++;
  /* the first RK4 stage evaluated the damper at the interval's start state:
   * the damper energy by the trapezoid rule over the previous interval */
  sim->applied.damper_torque = sim->d.tau_damper;
  const double p0 = -sim->d.tau_damper * prev->knee_rate;
  if (isfinite(sim->p_damper)) r->damper_energy += 0.5 * (sim->p_damper + p0) * sim->dt;
  sim->p_damper = p0;

  /* work of the held inputs over the interval is exact: τ·Δθ */
  const double dk = sim->d.q[0] + sim->d.q[1] - k0, dt_ = sim->d.q[0] - q0;
  r->knee_work += sim->tau_knee * dk;
  r->hip_work += hip * dt_;
  /* peaks at the start of the interval (torque held, power at that state) */
  if (fabs(sim->tau_knee) > r->peak_knee_torque) r->peak_knee_torque = fabs(sim->tau_knee);
  if (fabs(sim->tau_knee * prev->knee_rate) > r->peak_knee_power)
    r->peak_knee_power = fabs(sim->tau_knee * prev->knee_rate);
  if (fabs(hip) > r->peak_hip_torque) r->peak_hip_torque = fabs(hip);

  /* new state: figures, damper energy by the trapezoid rule */
  observe(sim);
  sim->last.knee_torque = sim->tau_knee;
  sim->last.hip_torque = hip;

  /* heel strike: after the vertical, the leg stops moving forward */
  const double a = sim->last.leg_angle;
  if (!isfinite(a)) {
    finish(sim, GD_SWING_FAILED);
    return GD_ERR_NONFINITE;
  }
  if (a < (GD_PI / 2)) sim->passed_vertical = 1;
  if (sim->passed_vertical && a > sim->alpha_prev) {
    finish(sim, GD_SWING_HEEL_STRIKE);
  } else if (sim->d.time >= sim->s.t_max - 1e-12) {
    finish(sim, GD_SWING_TIMEOUT);
  }
  sim->alpha_prev = a;
  return GD_OK;
}

gdStatus gd_swing_run(const gdModel* m, const gdSwingSettings* s, const gdCtrlSettings* cs,
                      gdSwingResult* res, gdSwingSample* traj, size_t cap, size_t* n, char* err,
                      size_t err_sz) {
  /* the simulation state is large (a model, a gdData): static storage is
   * not reentrant, so it lives on the stack of this call */
  gdSwingSim sim;
  size_t k = 0;
  if (n) *n = 0;
  GD_RETURN_IF(!res, GD_ERR_ARG, err, err_sz, "swing: NULL result");
  GD_TRY(gd_swing_init(&sim, m, s, cs, err, err_sz));
  gdStatus st = GD_OK;
  while (!sim.done) {
    const long before = sim.r.steps;
    st = gd_swing_step(&sim);
    if (st != GD_OK) break;
    /* each sample: the state at the start of an interval with its commands */
    if (sim.r.steps > before && traj && k < cap) traj[k] = sim.applied;
    if (sim.r.steps > before) k++;
  }
  /* the final state closes the trajectory */
  if (st == GD_OK && traj && k < cap) traj[k] = sim.last;
  if (st == GD_OK) k++;
  *res = sim.r;
  if (n) *n = k < cap ? k : cap;
  if (st != GD_OK)
    return gdi_errf(err, err_sz, st, "swing: the dynamics failed at t = %.4f s (%s)", sim.d.time,
                    gd_status_str(st));
  return GD_OK;
}
