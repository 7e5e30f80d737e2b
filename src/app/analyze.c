/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the main job (analysis layer). See include/gaitdyn/app/analyze.h.
 *
 * One "leg analysis" turns time + thigh/shank angles of one leg into
 * torques (trial.h), capacity percentages (capacity.h), actuator demand
 * (actuator.h) and 101-point cycle curves; the synthetic trial additionally
 * runs its simulated gyroscopes through the event detector and the stride
 * length estimate and compares them with the walker's exact truth
 * (analyze_gyro.c). The inputs are read by analyze_input.c (kinematics) and
 * analyze_gyro.c (gyroscope recordings); analyze_write.c writes the results
 * directory (docs/results.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analyze_internal.h"
#include "gaitdyn/core/filter.h"
#include "gaitdyn/gaitdyn.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/io/io.h"
#include "core/internal.h"



const gdAnalyzeSettings gd_analyze_default_settings = {
    .trial = {.cutoff_hz = 6.0, .order = 2, .uniform_tol = 0.05},
    .subject = {.sex = GD_MVT_MALE, .age = GD_MVT_AGE_18_25, .mass = 75.0, .height = 1.75},
    .n_speeds = 3,
    .speeds = {0.8, 1.2, 1.6}, /* m/s */
    .n_strides = 12,
    .motor = NULL,
    .window = GD_WINDOW_SWING,
    .progress = NULL,
    .progress_user = NULL,
    .grf_path = NULL,  /* the input's own forces */
    .body_mass_kg = 0, /* the file's, else subject.mass */
    .normative_path = NULL, /* $GAITDYN_NORMATIVE, else the installed Schwartz 2008 data */
    .map_path = NULL,  /* inputs recognised by their columns */
    .hs_impact = 0,    /* heel strikes from the gyroscopes alone */
    .threads = 0,      /* CSV parsing threads: one per CPU */
    .events_from = 0,  /* a leg with a shank and a foot: events from the shank */
    .toe_offs = 0,     /* toe-offs: the knee's with a thigh, the foot's with a foot, their mean with both */
};
/* --------------------------------------------------------- one leg */

/* copy of n doubles, NULL when out of memory */
double* gdi_dup_array(const double* v, size_t n) {
  double* r = gdi_malloc((n ? n : 1) * sizeof *r);
  if (r && n) memcpy(r, v, n * sizeof *r);
  return r;
}



static void leg_free(gdiLegRes* L) {
  gd_trial_free(&L->tr);
  gdi_free(L->knee_net);
  gdi_free(L->knee_vel);
  gdi_free(L->hip_angle);
  gdi_free(L->knee_power);
  gdi_free(L->ankle);
  gdi_free(L->hs);
  gdi_free(L->to);
  for (int k = 0; k < 2; k++) {
    gd_capacity_free(L->cap[k]);
    gd_actuator_free(L->act[k]);
    gdi_free(L->tau3[k]);
  }
  gdi_kin_leg_free(&L->kin);
  memset(L, 0, sizeof *L);
}

/* heel strikes and toe-offs of one leg from its shank angular velocity
 * (forward +: −dθs/dt), by the offline gyroscope detector */
static gdStatus detect_events(gdiLegRes* L, int side) {
  const gdTrial* tr = &L->tr;
  size_t n = tr->n;
  double* w = gdi_malloc(n * sizeof *w);
  if (!w) return GD_ERR_NOMEM;
  for (size_t i = 0; i < n; i++) w[i] = -tr->qds[i];
  size_t cap = gd_events_capacity(n, tr->rate_hz, NULL), nev = 0;
  gdEvent* ev = gdi_malloc((cap ? cap : 1) * sizeof *ev);
  L->hs = gdi_malloc((cap ? cap : 1) * sizeof *L->hs);
  L->to = gdi_malloc((cap ? cap : 1) * sizeof *L->to);
  gdStatus st = !ev || !L->hs || !L->to ? GD_ERR_NOMEM
                                        : gd_events_detect(ev, cap, &nev, w, n, tr->time[0], tr->rate_hz, side, NULL);
  if (st == GD_ERR_NODATA) st = GD_OK, nev = 0; /* no swing in the record: no events */
  for (size_t i = 0; st == GD_OK && i < nev; i++) {
    if (ev[i].type == GD_EVENT_HS) L->hs[L->nhs++] = ev[i].time;
    if (ev[i].type == GD_EVENT_TO) L->to[L->nto++] = ev[i].time;
  }
  L->events_detected = 1;
  L->events_source = "detected from the shank angular velocity";
  gdi_free(ev);
  gdi_free(w);
  return st;
}

/* mean and sample SD of the quantities over the strides HS -> next HS that
 * contain a toe-off (whole cycle: over the run of clean strides) */
static gdStatus cycle_curves(gdiLegRes* L) {
  const gdTrial* tr = &L->tr;
  const double* src[NQ] = {L->hip_angle, tr->knee, L->ankle, tr->tau_hip, L->knee_net, L->knee_power,
                           L->cap[0] ? L->cap[0]->percent : NULL, L->cap[1] ? L->cap[1]->percent : NULL};
  if (L->whole_cycle) {
    /* the three-segment moments replace the free leg's torques; its knee power is in the kinetics curves */
    src[Q_HIP_TAU] = L->tau3[0];
    src[Q_KNEE_TAU] = L->tau3[1];
    src[Q_KNEE_POW] = NULL;
  }
  size_t ncap = L->cap[0] ? L->cap[0]->n : 0;
  double scale[NQ] = {180.0 / GD_PI, 180.0 / GD_PI, 180.0 / GD_PI, 1, 1, 1, 1, 1};
  double sum[NQ][NCYCLE] = {{0}}, sum2[NQ][NCYCLE] = {{0}}, buf[NCYCLE];
  int ns = 0;
  size_t nk = L->whole_cycle ? L->kin.run_count : (L->nhs ? L->nhs - 1 : 0);
  for (size_t k = 0; k < nk; k++) {
    double t0, t1;
    if (L->whole_cycle) {
      t0 = L->kin.stride[L->kin.run_first + k].hs;
      t1 = L->kin.stride[L->kin.run_first + k].next_hs;
    } else {
      t0 = L->hs[k], t1 = L->hs[k + 1];
      if (t0 < tr->time[0] || t1 > tr->time[tr->n - 1] || t1 - t0 > 2.5) continue;
    }
    for (int q = 0; q < NQ; q++) {
      if (!src[q]) continue;
      int on_cap = q >= Q_HIP_CAP; /* capacity arrays start at cap_i0 */
      GD_TRY(gd_capacity_normalize(buf, NCYCLE, tr->time + (on_cap ? L->cap_i0 : 0), src[q],
                                   on_cap ? ncap : tr->n, t0, t1));
      for (int i = 0; i < NCYCLE; i++) {
        double v = buf[i] * scale[q];
        sum[q][i] += v;
        sum2[q][i] += v * v;
      }
    }
    ns++;
  }
  L->n_cycle_strides = ns;
  for (int q = 0; q < NQ; q++)
    for (int i = 0; i < NCYCLE; i++) {
      double m = ns ? sum[q][i] / ns : NAN;
      double var = ns > 1 ? (sum2[q][i] - ns * m * m) / (ns - 1) : 0.0;
      L->cycle_mean[q][i] = src[q] ? m : NAN;
      L->cycle_sd[q][i] = src[q] && ns ? sqrt(fmax(var, 0.0)) : NAN;
    }
  return GD_OK;
}

/* the events of a leg with forces: stance from the plates merged with the
 * given or detected ones (analyze_kinetics.c); with clean strides, the
 * three-segment hip and knee moments on the trial's clock */
static gdStatus leg_kinetics(gdiLegRes* L, const gdiKinInput* kin, const gdAnalyzeSettings* s, int side,
                             double mass, char* err, size_t err_sz) {
  GD_TRY(gdi_kin_leg(&L->kin, kin, side, mass, s->trial.cutoff_hz, L->hs, L->nhs, L->to, L->nto, err, err_sz));
  if (L->kin.nhs) {
    gdi_free(L->hs);
    gdi_free(L->to);
    L->hs = gdi_dup_array(L->kin.hs, L->kin.nhs);
    L->to = gdi_dup_array(L->kin.to, L->kin.nto);
    if (!L->hs || !L->to) return GD_ERR_NOMEM;
    L->nhs = L->kin.nhs;
    L->nto = L->kin.nto;
    L->events_detected = 0;
    L->events_source = "from the ground reaction force where the foot was on a plate, else as given or detected";
  }
  if (!L->kin.present || !L->kin.run_count) return GD_OK;
  const gdTrial* tr = &L->tr;
  const gdKinetics* k = &L->kin.k;
  const int joint[2] = {GD_HIP_FLEXION, GD_KNEE_FLEXION};
  for (int j = 0; j < 2; j++) {
    L->tau3[j] = gdi_malloc(tr->n * sizeof(double));
    if (!L->tau3[j]) return GD_ERR_NOMEM;
    for (size_t i = 0; i < tr->n; i++) L->tau3[j][i] = gdi_kin_at(&L->kin, k->moment_Nm[joint[j]], tr->time[i]);
  }
  L->whole_cycle = 1;
  return GD_OK;
}

/* percent of capacity and actuator demand at the hip and the knee over
 * samples [i0, i0 + n) with torques tau and the events hs/to */
static gdStatus leg_strength(gdiLegRes* L, const gdModel* m, const gdAnalyzeSettings* s, int side, const char* label,
                             double speed, size_t i0, size_t n, const double* const tau[2], const double* hs,
                             size_t nhs, const double* to, size_t nto, gdActuatorWindow window, char* err,
                             size_t err_sz) {
  const gdTrial* tr = &L->tr;
  L->cap_i0 = i0;
  const double* ang[2] = {L->hip_angle + i0, tr->knee + i0};
  const double* vel[2] = {tr->qdt + i0, L->knee_vel + i0};
  for (int j = 0; j < 2; j++) {
    gdCapacityInput ci = {j ? GD_MVT_KNEE : GD_MVT_HIP, n, tr->time + i0, ang[j], vel[j], tau[j] + i0,
                          hs, nhs, to, nto};
    GD_TRY(gd_capacity_run(&s->subject, &ci, NULL, &L->cap[j], err, err_sz));
  }
  for (int j = 0; j < 2; j++) {
    gdActuatorInput ai;
    memset(&ai, 0, sizeof ai);
    snprintf(ai.label, sizeof ai.label, "%s %s %s", label, gdi_side_name[side], j ? "knee" : "hip");
    ai.speed = speed;
    ai.n = n;
    ai.time = tr->time + i0;
    ai.velocity = vel[j];
    ai.torque = tau[j] + i0;
    ai.damper_torque = j && !L->whole_cycle && m->damper.law != GD_DAMPER_NONE ? tr->tau_damper : NULL;
    ai.heel_strike = hs;
    ai.n_heel_strike = nhs;
    ai.toe_off = to;
    ai.n_toe_off = nto;
    ai.window = nto ? window : GD_WINDOW_ALL;
    gdStatus st = gd_actuator_run(&ai, j ? s->motor : NULL, &L->act[j], err, err_sz);
    if (st == GD_ERR_NODATA) {
      /* no complete window: the whole record as one */
      ai.window = GD_WINDOW_ALL;
      st = gd_actuator_run(&ai, j ? s->motor : NULL, &L->act[j], err, err_sz);
    }
    GD_TRY(st);
  }
  return GD_OK;
}

/* the trial's samples [*i0, *i0 + *n) inside the run of clean strides;
 * 0 when the three-segment moments do not cover it on the trial's clock */
static int clean_range(const gdiLegRes* L, size_t* i0, size_t* n) {
  const gdTrial* tr = &L->tr;
  const gdiKinLeg* K = &L->kin;
  const gdiKinStride* first = &K->stride[K->run_first];
  const gdiKinStride* last = &K->stride[K->run_first + K->run_count - 1];
  size_t a = 0, b = tr->n;
  while (a < tr->n && tr->time[a] < first->hs) a++;
  while (b > a && tr->time[b - 1] > last->next_hs) b--;
  /* one sample beyond each end, so the events lie inside the samples */
  if (a > 0 && isfinite(L->tau3[0][a - 1]) && isfinite(L->tau3[1][a - 1])) a--;
  if (b < tr->n && isfinite(L->tau3[0][b]) && isfinite(L->tau3[1][b])) b++;
  for (size_t i = a; i < b; i++)
    if (!isfinite(L->tau3[0][i]) || !isfinite(L->tau3[1][i])) return 0;
  *i0 = a;
  *n = b - a;
  return b - a >= 5;
}

/* strength and demand over the run of clean strides [i0, i0 + n), from
 * the three-segment moments and the run's events, the whole stride each */
static gdStatus leg_strength_whole(gdiLegRes* L, const gdModel* m, const gdAnalyzeSettings* s, int side,
                                   const char* label, double speed, size_t i0, size_t n, char* err,
                                   size_t err_sz) {
  const gdiKinLeg* K = &L->kin;
  const gdiKinStride* first = &K->stride[K->run_first];
  const gdiKinStride* last = &K->stride[K->run_first + K->run_count - 1];
  size_t ns = K->run_count;
  double* hs = gdi_malloc((ns + 1) * sizeof *hs);
  double* to = gdi_malloc(ns * sizeof *to);
  gdStatus st = !hs || !to ? GD_ERR_NOMEM : GD_OK;
  for (size_t k = 0; st == GD_OK && k < ns; k++) {
    hs[k] = first[k].hs;
    to[k] = first[k].to;
  }
  if (st == GD_OK) {
    hs[ns] = last->next_hs;
    const double* tau[2] = {L->tau3[0], L->tau3[1]};
    st = leg_strength(L, m, s, side, label, speed, i0, n, tau, hs, ns + 1, to, ns, GD_WINDOW_STRIDE, err, err_sz);
  }
  gdi_free(hs);
  gdi_free(to);
  return st;
}

/* the whole analysis of one leg from time + θt + θs but its cycle curves
 * (cycle_curves, once the caller has added what else the input has); hs/to
 * (nullable) are known events, otherwise they are detected; kin (nullable)
 * the input's forces and markers for the whole-cycle kinetics */
static gdStatus analyze_leg(gdiLegRes* L, const gdModel* m, const gdAnalyzeSettings* s, int side,
                            const char* label, double speed, size_t n, const double* t,
                            const double* qt, const double* qs, const gdTrialInputs* tin,
                            const double* hs, size_t nhs, const double* to, size_t nto,
                            const gdiKinInput* kin, double mass, char* err, size_t err_sz) {
  memset(L, 0, sizeof *L);
  L->present = 1;
  GD_TRY(gd_trial_inverse(&L->tr, m, &s->trial, n, t, qt, qs, tin, err, err_sz));
  const gdTrial* tr = &L->tr;

  /* joint angles, rates, net torque and power in the strength model's terms */
  L->knee_net = gdi_malloc(n * sizeof(double));
  L->knee_vel = gdi_malloc(n * sizeof(double));
  L->hip_angle = gdi_malloc(n * sizeof(double));
  L->knee_power = gdi_malloc(n * sizeof(double));
  if (!L->knee_net || !L->knee_vel || !L->hip_angle || !L->knee_power) return GD_ERR_NOMEM;
  for (size_t i = 0; i < n; i++) {
    L->knee_net[i] = tr->tau_knee[i] + tr->tau_damper[i];
    L->knee_vel[i] = tr->qdt[i] + tr->qds[i];
    gd_mvt_angles_from_segments(&L->hip_angle[i], NULL, tr->qt[i], tr->qs[i], 0.0);
    L->knee_power[i] = L->knee_net[i] * L->knee_vel[i];
  }

  /* events: given or from the shank angular velocity */
  if (hs && nhs) {
    L->hs = gdi_malloc(nhs * sizeof(double));
    L->to = gdi_malloc((nto ? nto : 1) * sizeof(double));
    if (!L->hs || !L->to) return GD_ERR_NOMEM;
    memcpy(L->hs, hs, nhs * sizeof(double));
    if (nto) memcpy(L->to, to, nto * sizeof(double));
    L->nhs = nhs;
    L->nto = nto;
    L->events_source = "given";
  } else {
    GD_TRY(detect_events(L, side));
  }
  if (kin && kin->have_grf) GD_TRY(leg_kinetics(L, kin, s, side, mass, err, err_sz));

  /* percent of capacity and actuator demand at the hip and the knee: over
   * the clean strides from the three-segment moments, else over the record
   * from the two-link torques (actuator window as set: swing by default) */
  size_t i0 = 0, nc = 0;
  if (L->whole_cycle && !clean_range(L, &i0, &nc)) L->whole_cycle = 0;
  if (L->whole_cycle) {
    GD_TRY(leg_strength_whole(L, m, s, side, label, speed, i0, nc, err, err_sz));
  } else {
    const double* tau[2] = {tr->tau_hip, L->knee_net};
    GD_TRY(leg_strength(L, m, s, side, label, speed, 0, n, tau, L->hs, L->nhs, L->to, L->nto, s->window, err,
                        err_sz));
  }
  return GD_OK;
}
/* ------------------------------------------------------------- main job */

static void progress(const gdAnalyzeSettings* s, double f, const char* stage) {
  if (s->progress) s->progress(s->progress_user, f, stage);
}

/* the stem of a path's file name, for sub-directories */
static void file_stem(char* res, size_t size, const char* path) {
  const char* b = strrchr(path, '/');
  b = b ? b + 1 : path;
  snprintf(res, size, "%s", b);
  char* dot = strrchr(res, '.');
  if (dot && dot != res) *dot = 0;
}


/* one leg of the walker (its exact events) through the leg analysis */
static gdStatus synth_leg(gdiLegRes* l, const gdModel* m, const gdAnalyzeSettings* s, const gdSynthTrial* tr,
                          int side, const char* label, const gdTrialInputs* tin, char* err, size_t err_sz) {
  const gdSynthLeg* leg = &tr->leg[side];
  double* hs = gdi_malloc((leg->n_events + 1) * sizeof *hs);
  double* to = gdi_malloc((leg->n_events + 1) * sizeof *to);
  size_t nhs = 0, nto = 0;
  gdStatus st = !hs || !to ? GD_ERR_NOMEM : GD_OK;
  for (size_t i = 0; st == GD_OK && i < leg->n_events; i++) {
    if (leg->events[i].type == GD_EVENT_HS) hs[nhs++] = leg->events[i].time;
    if (leg->events[i].type == GD_EVENT_TO) to[nto++] = leg->events[i].time;
  }
  if (st == GD_OK)
    st = analyze_leg(l, m, s, side, label, tr->speed, tr->n, tr->t, leg->thigh.angle, leg->shank.angle, tin, hs,
                     nhs, to, nto, NULL, 0.0, err, err_sz);
  /* the walker's own ankle (exact, as it walks: no sensor gives it) */
  if (st == GD_OK && leg->ankle && !(l->ankle = gdi_dup_array(leg->ankle, tr->n))) st = GD_ERR_NOMEM;
  if (st == GD_OK) st = cycle_curves(l);
  gdi_free(hs);
  gdi_free(to);
  return st;
}

/* the walker at one speed: both legs L[2] with the walker's hip acceleration
 * (the swing leg hangs from a moving hip), and its actuator.csv row */
static gdStatus synth_speed(gdiLegRes* L, gdiActRow* row, const gdModel* m, const gdAnalyzeSettings* s,
                            const gdSynthTrial* tr, char* err, size_t err_sz) {
  char label[64];
  snprintf(label, sizeof label, "synthetic %.2f m/s", tr->speed);
  double* hax = gdi_malloc(tr->n * sizeof *hax);
  double* hay = gdi_malloc(tr->n * sizeof *hay);
  gdStatus st = !hax || !hay ? GD_ERR_NOMEM : GD_OK;
  if (st == GD_OK) st = gd_filter_derivative(hax, tr->t, tr->hip_vx, tr->n);
  if (st == GD_OK) st = gd_filter_derivative(hay, tr->t, tr->hip_vy, tr->n);
  gdTrialInputs tin = {hax, hay, NULL};
  for (int side = 0; side < 2 && st == GD_OK; side++) st = synth_leg(&L[side], m, s, tr, side, label, &tin, err, err_sz);
  gdi_free(hax);
  gdi_free(hay);
  if (st == GD_OK) {
    snprintf(row->label, sizeof row->label, "%s", label);
    row->speed = tr->speed;
    row->knee = L[1].act[1];
    row->hip = L[1].act[0];
  }
  return st;
}

/* the built-in synthetic trial at several speeds */
static gdStatus run_synthetic(const gdModel* m, const char* outdir, const gdAnalyzeSettings* s,
                              const gdNormative* norm, gdAnalyzeSummary* sum, char* err, size_t err_sz) {
  int ns = s->n_speeds > 0 && s->n_speeds <= GD_ANALYZE_MAX_SPEEDS ? s->n_speeds : 1;
  gdSynthTrial* tr = gdi_calloc((size_t)ns, sizeof *tr);
  gdiLegRes* L = gdi_calloc(2 * (size_t)ns, sizeof *L);
  gdiActRow* rows = gdi_calloc((size_t)ns, sizeof *rows);
  gdiGyroRes g;
  memset(&g, 0, sizeof g);
  cJSON* root = cJSON_CreateObject();
  gdStatus st = !tr || !L || !rows || !root ? GD_ERR_NOMEM : GD_OK;
  int main_k = ns / 2;

  /* the human-like walker (roll-over foot, normative knee) with the model's
   * segment lengths and realistic sensor errors */
  gdSynthSettings ss = gd_synth_human_settings;
  ss.thigh_length = m->thigh.length;
  ss.shank_length = m->shank.length;
  ss.n_strides = s->n_strides > 0 ? s->n_strides : 12;
  ss.noise.seed = 2026;
  ss.noise.gyro_noise = 0.01;
  ss.noise.gyro_bias = 0.03;
  ss.noise.gyro_drift = 0.001;
  ss.noise.gyro_scale = 0.01;
  progress(s, 0.05, "synthetic walker");
  if (st == GD_OK) st = gd_synth_walk_speeds(tr, s->speeds, (size_t)ns, &ss);
  if (st != GD_OK && st != GD_ERR_NOMEM)
    gdi_errf(err, err_sz, st, "synthetic walker: cannot walk at the requested speeds with thigh %.3f m, shank %.3f m",
             m->thigh.length, m->shank.length);

  /* kinematics -> torques, capacity, demand per speed */
  for (int k = 0; k < ns && st == GD_OK; k++) {
    st = synth_speed(&L[2 * k], &rows[k], m, s, &tr[k], err, err_sz);
    if (st == GD_OK && rows[k].knee->peak_torque.mean > sum->knee_peak_torque)
      sum->knee_peak_torque = rows[k].knee->peak_torque.mean;
    progress(s, 0.1 + 0.6 * (k + 1) / ns, "inverse dynamics, capacity and actuator demand");
  }

  /* gyroscopes of the main trial -> events, strides, stride length vs truth */
  if (st == GD_OK) st = gdi_gyro_synthetic(&g, &tr[main_k]);
  progress(s, 0.8, "gyroscope events and stride length");

  if (st == GD_OK) {
    cJSON_AddStringToObject(root, "gaitdyn_version", GD_VERSION_STRING);
    cJSON_AddStringToObject(root, "input", "built-in synthetic walking trial (gaitdyn's own kinematic walker; no file given)");
    cJSON* tj = cJSON_AddObjectToObject(root, "synthetic_truth");
    gdi_json_num(tj, "speed_m_s", tr[main_k].speed);
    gdi_json_num(tj, "stride_length_m", tr[main_k].stride_length);
    gdi_json_num(tj, "stride_time_s", tr[main_k].stride_time);
    gdi_json_num(tj, "cadence_steps_min", tr[main_k].cadence);
    gdi_json_num(tj, "stance_fraction", tr[main_k].stance_fraction);
    cJSON* sp = cJSON_AddArrayToObject(root, "speeds_m_s");
    for (int k = 0; k < ns; k++) cJSON_AddItemToArray(sp, cJSON_CreateNumber(tr[k].speed));
    gdi_json_model(root, m, s);
    gdiSpeed speed;
    gdi_speed_set(&speed, tr[main_k].speed, "the synthetic walker's own speed");
    st = gdi_results_trial(outdir, &L[2 * main_k], &g, NULL, m, norm, &speed, root, sum, err, err_sz);
  }
  if (st == GD_OK) st = gdi_results_actuator(outdir, rows, (size_t)ns, err, err_sz);
  if (st == GD_OK) st = gdi_results_summary(outdir, root, err, err_sz);
  progress(s, 1.0, "done");
  sum->synthetic = 1;

  gdi_gyro_free(&g);
  for (int k = 0; tr && k < ns; k++) gd_synth_free(&tr[k]);
  for (int k = 0; L && k < 2 * ns; k++) leg_free(&L[k]);
  gdi_free(tr);
  gdi_free(L);
  gdi_free(rows);
  cJSON_Delete(root);
  return st;
}

/* the walking speed of a recorded trial: from the markers (overground or
 * treadmill), else from the IK's pelvis_tx; per leg, then combined */
static gdStatus file_speed(gdiSpeed* speed, const gdiLegInput* in, const gdiKinInput* kin, const gdiLegRes* L) {
  gdiSpeed leg_speed[2];
  for (int side = 0; side < 2; side++) {
    gdi_speed_set(&leg_speed[side], NAN, "unknown: no leg");
    if (!L[side].present) continue;
    if (in->pelvis_x)
      gdi_speed_progression(&leg_speed[side], in->t, in->pelvis_x, in->n, L[side].hs, L[side].nhs, "pelvis_tx");
    else
      GD_TRY(gdi_speed_markers(&leg_speed[side], kin->markers, side, L[side].hs, L[side].nhs, L[side].to,
                               L[side].nto));
  }
  gdi_speed_combine(speed, leg_speed);
  return GD_OK;
}

/* one recorded input file into dir */
static gdStatus run_file(const gdModel* m, const char* path, const char* dir, const gdAnalyzeSettings* s,
                         const gdNormative* norm, const gdiInputSlice* q, gdAnalyzeSummary* sum, gdiActRow* row, gdiLegRes* L,
                         char* err, size_t err_sz) {
  gdiLegInput in;
  memset(&in, 0, sizeof in);
  gdFormat fmt = gd_io_format_from_path(path);
  gdStatus st;
  /* a CSV with gyroscope columns or a .sto of IMU rates: events and strides, no torques */
  if (s->map_path || fmt == GD_FORMAT_CSV || fmt == GD_FORMAT_MOT) {
    int gyro = s->map_path != NULL; /* a sensor map reads gyroscopes */
    if (!gyro)
      GD_TRY(fmt == GD_FORMAT_CSV ? gd_gait_csv_has_gyro(path, &gyro, err, err_sz)
                                  : gd_gait_sto_has_gyro(path, &gyro, err, err_sz));
    if (gyro) {
      row->label[0] = 0;
      row->speed = NAN;
      return gdi_gyro_run_file(m, path, dir, q, norm, sum, err, err_sz);
    }
  }
  if (s->hs_impact)
    snprintf(sum->hs_impact_note, sizeof sum->hs_impact_note, "%.120s: not a gyroscope recording", path);
  st = gdi_kinematics_read(&in, path, fmt, err, err_sz);
  /* ground reaction forces of the input (or of --grf) with its markers */
  gdiKinInput kin;
  memset(&kin, 0, sizeof kin);
  if (st == GD_OK) st = gdi_kin_input_read(&kin, path, fmt, s->grf_path, err, err_sz);
  double mass = s->body_mass_kg > 0 ? s->body_mass_kg : isfinite(kin.file_mass_kg) ? kin.file_mass_kg : s->subject.mass;
  char label[96];
  file_stem(label, sizeof label, path);
  for (int side = 0; side < 2 && st == GD_OK; side++) {
    if (!in.qt[side]) continue;
    size_t n = in.ts[side] ? in.ns[side] : in.n;
    const double* t = in.ts[side] ? in.ts[side] : in.t;
    st = analyze_leg(&L[side], m, s, side, label, NAN, n, t, in.qt[side], in.qs[side], NULL, in.hs[side],
                     in.nhs[side], in.to[side], in.nto[side], &kin, mass, err, err_sz);
    if (st == GD_OK) st = cycle_curves(&L[side]);
    if (st != GD_OK && err) {
      /* name the file in messages of the pipeline */
      char tmp[1024];
      snprintf(tmp, sizeof tmp, "%s", err);
      gdi_errf(err, err_sz, st, "%s: %s", path, tmp);
    }
  }
  gdiSpeed speed = {NAN, "unknown"};
  if (st == GD_OK) st = file_speed(&speed, &in, &kin, L);
  cJSON* root = cJSON_CreateObject();
  if (st == GD_OK && !root) st = GD_ERR_NOMEM;
  if (st == GD_OK) {
    cJSON_AddStringToObject(root, "gaitdyn_version", GD_VERSION_STRING);
    cJSON_AddStringToObject(root, "input", path);
    gdi_json_model(root, m, s);
    gdi_json_trial(root, L, &speed);
    st = gdi_results_trial(dir, L, NULL, &kin, m, norm, &speed, root, sum, err, err_sz);
  }
  if (st == GD_OK) {
    int side = L[1].present ? 1 : 0;
    snprintf(row->label, sizeof row->label, "%s %s", label, gdi_side_name[side]);
    row->speed = NAN;
    row->knee = L[side].act[1];
    row->hip = L[side].act[0];
    st = gdi_results_actuator(dir, row, 1, err, err_sz);
    if (row->knee->peak_torque.mean > sum->knee_peak_torque) sum->knee_peak_torque = row->knee->peak_torque.mean;
  }
  if (st == GD_OK) st = gdi_results_summary(dir, root, err, err_sz);
  cJSON_Delete(root);
  gdi_kinematics_free(&in);
  gdi_kin_input_free(&kin);
  return st;
}

gdStatus gd_analyze(const gdModel* m, const char* const* inputs, size_t ninputs, const char* outdir,
                    const gdAnalyzeSettings* s, gdAnalyzeSummary* summary, char* err, size_t err_sz) {
  GD_RETURN_IF(!m || !outdir || (ninputs && !inputs), GD_ERR_ARG, err, err_sz, "analyze: no model or output directory");
  if (!s) s = &gd_analyze_default_settings;
  /* the gyroscope settings are checked before anything is written (several inputs: the results
   * directory), not when the first gyroscope recording comes */
  GD_RETURN_IF(s->toe_offs < GD_TOE_OFFS_AUTO || s->toe_offs > GD_TOE_OFFS_FOOT, GD_ERR_ARG, err, err_sz,
               "analyze: toe_offs %d: expected a gdToeOffs (0-3)", s->toe_offs);
  GD_RETURN_IF(s->events_from != 0 && s->events_from != GD_SHANK && s->events_from != GD_FOOT, GD_ERR_ARG, err,
               err_sz, "analyze: events_from %d: expected 0, GD_SHANK or GD_FOOT", s->events_from);
  gdAnalyzeSummary local;
  gdAnalyzeSummary* sum = summary ? summary : &local;
  memset(sum, 0, sizeof *sum);
  /* the normative data first: a malformed file stops the job before anything is written */
  const char* npath = s->normative_path ? s->normative_path : gd_normative_default_path();
  gdNormative* norm = NULL;
  if (npath) GD_TRY(gd_normative_read(npath, &norm, err, err_sz));
  gdStatus st = GD_OK;
  if (ninputs == 0) {
    if (s->hs_impact)
      snprintf(sum->hs_impact_note, sizeof sum->hs_impact_note,
               "the built-in synthetic walker: its heel strikes are its exact contacts");
    st = run_synthetic(m, outdir, s, norm, sum, err, err_sz);
    gd_normative_free(norm);
    return st;
  }

  /* recorded inputs: one directory each when there are several */
  gdiActRow* rows = gdi_calloc(ninputs, sizeof *rows);
  gdiLegRes* L = gdi_calloc(2 * ninputs, sizeof *L);
  if (!rows || !L) st = GD_ERR_NOMEM;
  if (st == GD_OK && ninputs > 1) st = gdi_results_dir(outdir, err, err_sz);
  for (size_t i = 0; i < ninputs && st == GD_OK; i++) {
    char dir[4096], stem[256];
    file_stem(stem, sizeof stem, inputs[i]);
    if (ninputs == 1) snprintf(dir, sizeof dir, "%s", outdir);
    else snprintf(dir, sizeof dir, "%s/%s", outdir, stem);
    progress(s, (double)i / ninputs, inputs[i]);
    gdiInputSlice q = {s, (double)i / ninputs, 0.9 / ninputs, inputs[i]}; /* reading: 90 % of its share */
    st = run_file(m, inputs[i], dir, s, norm, &q, sum, &rows[i], &L[2 * i], err, err_sz);
    sum->n_inputs++;
  }
  /* the combined demand table, when some input has torques */
  if (st == GD_OK && ninputs > 1 && sum->n_gyro_inputs < (int)ninputs)
    st = gdi_results_actuator(outdir, rows, ninputs, err, err_sz);
  progress(s, 1.0, "done");
  for (size_t k = 0; L && k < 2 * ninputs; k++) leg_free(&L[k]);
  gdi_free(L);
  gdi_free(rows);
  gd_normative_free(norm);
  return st;
}

