/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn CLI: joint series for `capacity` and `actuator` (strength_input.h). */
#include "strength_input.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "gaitdyn/trial/capacity.h"
#include "gaitdyn/gyro/events.h"
#include "gaitdyn/core/filter.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/core/mvt.h"
#include "gaitdyn/gyro/synth.h"
#include "gaitdyn/trial/trial.h"
#include "model_args.h"

const char gd_cli_joints_help[] =
    "  IN columns: time_s and, per joint, an angle (hip_flexion_rad|deg or thigh_angle_rad;\n"
    "  knee_angle_rad, knee_flexion_rad|deg or thigh_angle_rad + shank_angle_rad), optionally a\n"
    "  velocity (hip|knee_velocity_rad_s, *_angvel_rad_s; else differentiated) and a torque\n"
    "  (hip_torque_Nm, knee_torque_Nm [+ damper_torque_Nm = net knee torque], *_moment_Nm, or\n"
    "  *_moment_Nm_per_kg x --mass), flexion +, as `gaitdyn inverse` writes them. Without torque\n"
    "  columns, inverse dynamics runs on the angles with the [model] options (two-link model\n"
    "  without ground reaction: valid in swing).\n";

/* first existing column of names, or NULL */
static const double* col_any(const gdTable* t, const char* const* names) {
  long k = gd_table_find_any(t, names);
  return k < 0 ? NULL : t->col[k].v;
}

void gd_cli_joints_free(gdCliJoints* J) {
  if (!J) return;
  free(J->time);
  for (int j = 0; j < 2; j++) {
    free(J->angle[j]);
    free(J->vel[j]);
    free(J->tau[j]);
  }
  free(J->damper);
  free(J->hs);
  free(J->to);
  memset(J, 0, sizeof *J);
}

static int alloc(gdCliJoints* J, const char* cmd, size_t n, int with_damper) {
  J->n = n;
  J->time = malloc(n * sizeof(double));
  int ok = J->time != NULL;
  for (int j = 0; j < 2; j++) {
    J->angle[j] = malloc(n * sizeof(double));
    J->vel[j] = malloc(n * sizeof(double));
    J->tau[j] = malloc(n * sizeof(double));
    ok = ok && J->angle[j] && J->vel[j] && J->tau[j];
  }
  if (with_damper) ok = ok && (J->damper = malloc(n * sizeof(double))) != NULL;
  if (!ok) fprintf(stderr, "gaitdyn %s: out of memory\n", cmd);
  return ok ? GD_EXIT_OK : GD_EXIT_FAIL;
}

int gd_cli_joints_file(gdCliJoints* J, const char* cmd, const char* path, double mass, const gdModel* m) {
  memset(J, 0, sizeof *J);
  J->speed = NAN;
  snprintf(J->source, sizeof J->source, "%s", path);
  char err[1024] = "";
  gdTable* t = NULL;
  gdStatus s = gd_io_read(path, GD_FORMAT_AUTO, NULL, &t, err, sizeof err);
  if (s == GD_OK) s = gd_table_to_si(t);
  if (s != GD_OK) {
    fprintf(stderr, "gaitdyn %s: %s\n", cmd, err[0] ? err : gd_status_str(s));
    gd_table_free(t);
    return GD_EXIT_FAIL;
  }
  static const char* const timeN[] = {"time_s", "time", "TimeStamp", NULL};
  static const char* const hipA[] = {"hip_flexion_rad", "hip_angle_rad", "hip_flexion_deg", "hip_angle_deg", NULL};
  static const char* const kneeA[] = {"knee_angle_rad", "knee_flexion_rad", "knee_flexion_deg", "knee_angle_deg", NULL};
  static const char* const thighA[] = {"thigh_angle_rad", "thigh_angle_deg", NULL};
  static const char* const shankA[] = {"shank_angle_rad", "shank_angle_deg", NULL};
  static const char* const pelvisA[] = {"pelvis_tilt_rad", "pelvis_tilt_deg", NULL};
  static const char* const hipV[] = {"hip_velocity_rad_s", "hip_angvel_rad_s", "hip_flexion_velocity_rad_s", NULL};
  static const char* const kneeV[] = {"knee_velocity_rad_s", "knee_angvel_rad_s", "knee_flexion_velocity_rad_s", NULL};
  static const char* const hipT[] = {"hip_torque_Nm", "hip_moment_Nm", NULL};
  static const char* const kneeT[] = {"knee_torque_Nm", "knee_moment_Nm", NULL};
  static const char* const hipTk[] = {"hip_moment_Nm_per_kg", "hip_torque_Nm_per_kg", NULL};
  static const char* const kneeTk[] = {"knee_moment_Nm_per_kg", "knee_torque_Nm_per_kg", NULL};
  static const char* const damperT[] = {"damper_torque_Nm", "knee_damper_torque_Nm", NULL};
  const double* time = col_any(t, timeN);
  const size_t n = t->nrows;
  if (!time || n < 3) {
    fprintf(stderr, "gaitdyn %s: %s:1: expected a time column (time_s) and at least 3 rows\n", cmd, path);
    gd_table_free(t);
    return GD_EXIT_FAIL;
  }
  /* time and values checked here, where the file's lines and columns are known */
  long tcol = gd_table_find_any(t, timeN);
  s = gd_table_check_time(t, (size_t)tcol, err, sizeof err);
  if (s == GD_OK) s = gd_table_check_finite(t, NULL, 0, err, sizeof err);
  if (s != GD_OK) {
    fprintf(stderr, "gaitdyn %s: %s\n", cmd, err[0] ? err : gd_status_str(s));
    gd_table_free(t);
    return GD_EXIT_FAIL;
  }
  const double *thigh = col_any(t, thighA), *shank = col_any(t, shankA), *pelvis = col_any(t, pelvisA);
  const double *ha = col_any(t, hipA), *ka = col_any(t, kneeA);
  const double *ht = col_any(t, hipT), *kt = col_any(t, kneeT), *htk = col_any(t, hipTk), *ktk = col_any(t, kneeTk);
  const double *dt = col_any(t, damperT), *hv = col_any(t, hipV), *kv = col_any(t, kneeV);
  static const char* const thighV[] = {"thigh_velocity_rad_s", NULL};
  static const char* const shankV[] = {"shank_velocity_rad_s", NULL};
  const double *tv = col_any(t, thighV), *sv = col_any(t, shankV);
  int rc = GD_EXIT_OK;
  if (!(ha || thigh) || !(ka || (thigh && shank))) {
    fprintf(stderr,
            "gaitdyn %s: %s:1: expected joint angle columns: hip_flexion_rad|deg (or thigh_angle_rad) and "
            "knee_angle_rad|knee_flexion_deg (or thigh_angle_rad + shank_angle_rad)\n",
            cmd, path);
    rc = GD_EXIT_FAIL;
  } else if ((ht || htk || kt || ktk) && !((ht || htk) && (kt || ktk))) {
    fprintf(stderr, "gaitdyn %s: %s:1: found a torque column for only one of hip and knee; need both "
                    "(hip_torque_Nm and knee_torque_Nm, or *_moment_Nm_per_kg)\n", cmd, path);
    rc = GD_EXIT_FAIL;
  } else {
    rc = alloc(J, cmd, n, dt && kt);
  }
  if (rc != GD_EXIT_OK) {
    gd_table_free(t);
    return rc;
  }
  memcpy(J->time, time, n * sizeof(double));
  /* joint angles: direct columns, else from the segment angles */
  for (size_t i = 0; i < n; i++) {
    double p = pelvis ? pelvis[i] : 0.0;
    if (ha) J->angle[0][i] = ha[i];
    else if (shank) gd_mvt_angles_from_segments(&J->angle[0][i], NULL, thigh[i], shank[i], p);
    else J->angle[0][i] = thigh[i] - p;
    J->angle[1][i] = ka ? ka[i] : thigh[i] + shank[i];
  }
  if (ht || htk) {
    /* torques: N·m, or N·m/kg × mass; the net knee torque includes the damper */
    for (size_t i = 0; i < n; i++) {
      J->tau[0][i] = ht ? ht[i] : htk[i] * mass;
      J->tau[1][i] = (kt ? kt[i] : ktk[i] * mass) + (J->damper ? dt[i] : 0.0);
      if (J->damper) J->damper[i] = dt[i];
    }
    /* velocities: joint columns, segment rates (θ̇t; θ̇t + θ̇s), else the derivative of the angles */
    for (int j = 0; j < 2 && rc == GD_EXIT_OK; j++) {
      const double* v = j ? kv : hv;
      if (v) {
        memcpy(J->vel[j], v, n * sizeof(double));
      } else if (tv && (j == 0 ? !ha && !pelvis : !ka || sv)) {
        for (size_t i = 0; i < n; i++) J->vel[j][i] = j == 0 ? tv[i] : tv[i] + sv[i];
      } else if (gd_filter_derivative(J->vel[j], J->time, J->angle[j], n) != GD_OK) {
        fprintf(stderr, "gaitdyn %s: %s: cannot differentiate the %s angle (time must increase)\n", cmd, path,
                j ? "knee" : "hip");
        rc = GD_EXIT_FAIL;
      }
    }
    gd_table_free(t);
    return rc;
  }
  /* no torques: inverse dynamics of the angles with the model */
  gdTrial tr;
  memset(&tr, 0, sizeof tr);
  s = gd_trial_inverse_joints(&tr, m, NULL, n, J->time, J->angle[0], J->angle[1], pelvis, NULL, err, sizeof err);
  if (s != GD_OK) {
    fprintf(stderr, "gaitdyn %s: %s: inverse dynamics: %s\n", cmd, path, err[0] ? err : gd_status_str(s));
    gd_trial_free(&tr);
    gd_table_free(t);
    return GD_EXIT_FAIL;
  }
  if (m->damper.law != GD_DAMPER_NONE && !(J->damper = malloc(n * sizeof(double)))) rc = GD_EXIT_FAIL;
  for (size_t i = 0; i < n && rc == GD_EXIT_OK; i++) {
    gd_mvt_angles_from_segments(&J->angle[0][i], &J->angle[1][i], tr.qt[i], tr.qs[i], pelvis ? pelvis[i] : 0.0);
    J->vel[0][i] = tr.qdt[i];
    J->vel[1][i] = tr.qdt[i] + tr.qds[i];
    J->tau[0][i] = tr.tau_hip[i];
    J->tau[1][i] = tr.tau_knee[i] + tr.tau_damper[i];
    if (J->damper) J->damper[i] = tr.tau_damper[i];
  }
  J->inverse_ran = 1;
  gd_cli_model_describe(J->model_desc, sizeof J->model_desc, m);
  gd_trial_free(&tr);
  gd_table_free(t);
  return rc;
}

int gd_cli_joints_synth(gdCliJoints* J, const char* cmd, double speed, int n_strides, const gdModel* m) {
  memset(J, 0, sizeof *J);
  J->speed = speed;
  snprintf(J->source, sizeof J->source, "synthetic walker %.2f m/s", speed);
  /* the walker with the model's segment lengths, exact kinematics at 200 Hz */
  gdSynthSettings ss = gd_synth_default_settings;
  ss.speed = speed;
  ss.thigh_length = m->thigh.length;
  ss.shank_length = m->shank.length;
  ss.n_strides = n_strides;
  ss.rate_hz = 200.0;
  gdSynthTrial tr;
  memset(&tr, 0, sizeof tr);
  gdStatus s = gd_synth_walk(&tr, &ss);
  if (s != GD_OK) {
    fprintf(stderr, "gaitdyn %s: synthetic walker at %.2f m/s with thigh %.3f m, shank %.3f m: %s\n", cmd, speed,
            m->thigh.length, m->shank.length, gd_status_str(s));
    gd_synth_free(&tr);
    return GD_EXIT_FAIL;
  }
  const size_t n = tr.n;
  const gdSynthLeg* leg = &tr.leg[GD_RIGHT];
  double* ax = malloc(n * sizeof(double));
  double* ay = malloc(n * sizeof(double));
  int rc = ax && ay ? alloc(J, cmd, n, m->damper.law != GD_DAMPER_NONE) : GD_EXIT_FAIL;
  J->hs = malloc((leg->n_events + 1) * sizeof(double));
  J->to = malloc((leg->n_events + 1) * sizeof(double));
  if (!J->hs || !J->to) rc = GD_EXIT_FAIL;
  /* the hip's linear acceleration from its exact velocity */
  if (rc == GD_EXIT_OK && (gd_filter_derivative(ax, tr.t, tr.hip_vx, n) != GD_OK ||
                           gd_filter_derivative(ay, tr.t, tr.hip_vy, n) != GD_OK))
    rc = GD_EXIT_FAIL;
  /* inverse dynamics of the walker's angles processed like recorded ones (6 Hz
   * zero-lag low-pass, finite differences; trial.h) with the hip's acceleration:
   * the exact accelerations spike where the walker's knee nears full extension
   * in late swing (two-link inverse-kinematics singularity, docs/strength.md) */
  gdTrial T;
  memset(&T, 0, sizeof T);
  if (rc == GD_EXIT_OK) {
    char err[512] = "";
    gdTrialInputs ti = {ax, ay, NULL};
    gdStatus st = gd_trial_inverse(&T, m, NULL, n, tr.t, leg->thigh.angle, leg->shank.angle, &ti, err, sizeof err);
    if (st != GD_OK) {
      fprintf(stderr, "gaitdyn %s: synthetic walker: inverse dynamics: %s\n", cmd, err[0] ? err : gd_status_str(st));
      rc = GD_EXIT_FAIL;
    }
  }
  for (size_t i = 0; i < n && rc == GD_EXIT_OK; i++) {
    J->time[i] = tr.t[i];
    gd_mvt_angles_from_segments(&J->angle[0][i], &J->angle[1][i], T.qt[i], T.qs[i], 0.0);
    J->vel[0][i] = T.qdt[i];
    J->vel[1][i] = T.qdt[i] + T.qds[i];
    J->tau[0][i] = T.tau_hip[i];
    J->tau[1][i] = T.tau_knee[i] + T.tau_damper[i];
    if (J->damper) J->damper[i] = T.tau_damper[i];
  }
  gd_trial_free(&T);
  /* the leg's exact events */
  for (size_t k = 0; k < leg->n_events && rc == GD_EXIT_OK; k++) {
    if (leg->events[k].type == GD_EVENT_HS) J->hs[J->nhs++] = leg->events[k].time;
    if (leg->events[k].type == GD_EVENT_TO) J->to[J->nto++] = leg->events[k].time;
  }
  J->inverse_ran = 1;
  gd_cli_model_describe(J->model_desc, sizeof J->model_desc, m);
  if (rc != GD_EXIT_OK && !ax) fprintf(stderr, "gaitdyn %s: out of memory\n", cmd);
  free(ax);
  free(ay);
  gd_synth_free(&tr);
  return rc;
}

const char gd_cli_grf_help[] =
    "  --grf FILE:COLUMN   heel strikes and toe-offs where the vertical ground-reaction force\n"
    "                      COLUMN of FILE (N; CSV or .mot/.sto) crosses the threshold (instead of\n"
    "                      --hs/--to), e.g. rawdata.txt:FP2.ForY, subject01_walk1_grf.mot:1_ground_force_vy\n"
    "  --grf-threshold N   contact threshold (default 20 N)\n";

int gd_cli_grf_events(const char* cmd, const char* spec, double threshold, double* hs, size_t cap, size_t* nhs,
                      double* to, size_t* nto) {
  char path[4096];
  const char* colon = strrchr(spec, ':');
  if (!colon || colon == spec || !colon[1] || (size_t)(colon - spec) >= sizeof path) {
    fprintf(stderr, "gaitdyn %s: --grf '%s': expected FILE:COLUMN\n", cmd, spec);
    return GD_EXIT_USAGE;
  }
  memcpy(path, spec, (size_t)(colon - spec));
  path[colon - spec] = '\0';
  const char* col = colon + 1;
  /* gaps (NaN) in other columns, e.g. marker drop-outs, are allowed */
  gdCsvOptions co = gd_csv_default_options;
  co.allow_nonfinite = 1;
  char err[1024] = "";
  gdTable* t = NULL;
  gdStatus s = gd_io_read(path, GD_FORMAT_AUTO, &co, &t, err, sizeof err);
  if (s != GD_OK) {
    fprintf(stderr, "gaitdyn %s: %s\n", cmd, err[0] ? err : gd_status_str(s));
    gd_table_free(t);
    return GD_EXIT_FAIL;
  }
  static const char* const timeN[] = {"time_s", "time", "TimeStamp", NULL};
  const double* time = col_any(t, timeN);
  const double* fy = gd_table_column(t, col);
  int rc = GD_EXIT_OK;
  if (!time || !fy) {
    fprintf(stderr, "gaitdyn %s: %s:1: expected a time column and a force column '%s'\n", cmd, path, col);
    rc = GD_EXIT_FAIL;
  } else {
    gd_capacity_contact_events(time, fy, t->nrows, threshold, hs, cap, nhs, to, cap, nto);
    if (*nhs == 0) {
      fprintf(stderr, "gaitdyn %s: %s: column '%s' never rises through %g N: no heel strike\n", cmd, path, col,
              threshold);
      rc = GD_EXIT_FAIL;
    }
  }
  gd_table_free(t);
  return rc;
}
