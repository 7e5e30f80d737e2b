/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn control: run a controller (include/gaitdyn/core/control.h) over
 * recorded sensor data at the controller's own rate, writing its commands. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "gaitdyn/core/control.h"
#include "gaitdyn/io/controller_json.h"
#include "gaitdyn/core/filter.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/core/model.h"
#include "model_args.h"

#define CMD "gaitdyn control"
#define DEG 0.017453292519943295
#define MAX_SAMPLES 50000000L

static void help(FILE* f) {
  fprintf(f,
          "usage: gaitdyn control [model] --controller FILE.json SENSORS.csv -o commands.csv\n"
          "\n"
          "Runs a controller over recorded sensor data at the controller's own rate\n"
          "(sample_rate_hz in FILE.json, default 1000 Hz): the sensor columns are linearly\n"
          "interpolated to the controller's sample times (no anti-alias filter when the\n"
          "recording is faster), each sample goes through gd_ctrl_step, and the commands are\n"
          "written at the controller rate. The leg lengths come from the model unless the\n"
          "JSON file sets thigh_length_m / shank_length_m.\n"
          "\n"
          "SENSORS.csv columns (units from the name suffix; degrees or radians):\n"
          "  time_s                                   required, increasing\n"
          "  knee_flexion_deg|_rad (or knee_angle_*)  required, flexion +\n"
          "  thigh_angle_deg|_rad                     paper, geyer: thigh from the vertical, forward +\n"
          "  knee_velocity_rad_s|_deg_s, thigh_velocity_rad_s|_deg_s\n"
          "                                           optional (else differentiated)\n"
          "  ankle_angle_deg|_rad, ankle_velocity_*   impedance (dorsiflexion +; else 0)\n"
          "  load_N                                   axial load: contact and toe-off (else 0 N,\n"
          "                                           i.e. always unloaded: swing)\n"
          "  knee_reference_deg|_rad                  pd: the tracked knee angle\n"
          "options:\n"
          "  --controller FILE.json   controller settings (required; keys in docs/controller.md)\n"
          "  -o, --output FILE        commands CSV ('-' = stdout), written atomically\n"
          "\n"
          "%s"
          "\n"
          "output columns: time_s, knee_torque_Nm (flexion +, after the torque/rate limiter),\n"
          "hip_torque_Nm (geyer), ankle_torque_Nm (impedance), controller_state (numbers as in\n"
          "gaitdyn swing --help), leg_angle_deg, leg_length_m, saturated (1 torque, 2 rate limit).\n"
          "\n"
          "example: gaitdyn control --preset winter75 --controller paper.json swing.csv -o cmd.csv\n",
          gd_cli_model_help);
}

/* a column by stem (after conversion to SI), -1 if absent */
static long column(const gdTable* t, const char* stem1, const char* stem2) {
  const char* names[] = {stem1, stem2, NULL};
  if (!stem2) names[1] = NULL;
  return gd_table_find_any(t, names);
}

/* linear interpolation of column c at time x (cursor i moves forward) */
static double interp(const double* t, const double* v, size_t n, size_t* i, double x) {
  while (*i + 2 < n && t[*i + 1] <= x) (*i)++;
  const double w = (x - t[*i]) / (t[*i + 1] - t[*i]);
  return v[*i] + (w < 0 ? 0 : w > 1 ? 1 : w) * (v[*i + 1] - v[*i]);
}

/* the angle column must have an angle unit */
static int check_angle(const gdTable* t, long c, const char* path) {
  if (c >= 0 && t->col[c].unit != GD_UNIT_RAD) {
    fprintf(stderr, CMD ": %s:1: column '%s': expected an angle in deg or rad (name ending _deg or _rad)\n",
            path, t->col[c].name);
    return GD_EXIT_FAIL;
  }
  /* a finite but absurd angle (1e308 deg) is a broken file, not a leg angle */
  for (size_t i = 0; c >= 0 && i < t->nrows; i++)
    if (fabs(t->col[c].v[i]) > 1000.0) {
      fprintf(stderr, CMD ": %s:%ld:%ld '%s': %g rad is not a joint angle (expected |angle| <= 1000 rad)\n",
              path, t->line ? t->line[i] : (long)i + 2, c + 1, t->col[c].name, t->col[c].v[i]);
      return GD_EXIT_FAIL;
    }
  return 0;
}

int gd_cmd_control(int argc, char** argv) {
  for (int i = 1; i < argc; i++)
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      help(stdout);
      return GD_EXIT_OK;
    }
  gdModel model;
  int rc = gd_cli_model_parse(&argc, argv, "control", &model);
  if (rc) return rc;
  const char *ctrl_path = NULL, *in_path = NULL, *out_path = NULL;
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    if (!strcmp(a, "--controller") || !strcmp(a, "-o") || !strcmp(a, "--output")) {
      if (i + 1 >= argc) {
        fprintf(stderr, CMD ": %s needs a value\n", a);
        return GD_EXIT_USAGE;
      }
      if (!strcmp(a, "--controller")) ctrl_path = argv[++i];
      else out_path = argv[++i];
    } else if (a[0] == '-' && a[1]) {
      fprintf(stderr, CMD ": unknown option '%s' (try gaitdyn control --help)\n", a);
      return GD_EXIT_USAGE;
    } else if (!in_path) {
      in_path = a;
    } else {
      fprintf(stderr, CMD ": more than one input file ('%s', '%s')\n", in_path, a);
      return GD_EXIT_USAGE;
    }
  }
  if (!ctrl_path || !in_path || !out_path) {
    fprintf(stderr, CMD ": %s (usage: gaitdyn control [model] --controller FILE.json SENSORS.csv -o OUT)\n",
            !ctrl_path ? "no controller (--controller FILE.json)"
            : !in_path ? "no sensor file" : "no output file (-o OUT)");
    return GD_EXIT_USAGE;
  }

  /* settings: defaults with the model's lengths, then the file */
  static gdCtrlSettings cs;
  cs = gd_ctrl_default_settings;
  cs.thigh_length = (gdReal)model.thigh.length;
  cs.shank_length = (gdReal)model.shank.length;
  char err[512];
  if (gd_ctrl_load_json(&cs, ctrl_path, err, sizeof err) != GD_OK) {
    fprintf(stderr, CMD ": %s\n", err);
    return GD_EXIT_FAIL;
  }

  /* sensors, in SI */
  gdTable* t = NULL;
  gdTable* out = NULL;
  double* deriv = NULL;
  rc = GD_EXIT_FAIL;
  if (gd_csv_read(in_path, NULL, &t, err, sizeof err) != GD_OK) {
    fprintf(stderr, CMD ": %s\n", err);
    goto done;
  }
  if (gd_table_to_si(t) != GD_OK) {
    fprintf(stderr, CMD ": %s: a column has a unit that cannot be converted to SI\n", in_path);
    goto done;
  }
  long ct = gd_table_find(t, "time_s");
  long ck = column(t, "knee_flexion", "knee_angle"), cth = column(t, "thigh_angle", NULL);
  long ckd = column(t, "knee_velocity", NULL), ctd = column(t, "thigh_velocity", NULL);
  long ca = column(t, "ankle_angle", NULL), cad = column(t, "ankle_velocity", NULL);
  long cl = column(t, "load", NULL), cr = column(t, "knee_reference", NULL);
  if (ct < 0 || ck < 0) {
    fprintf(stderr, CMD ": %s:1: missing column '%s' (see gaitdyn control --help)\n", in_path,
            ct < 0 ? "time_s" : "knee_flexion_deg");
    goto done;
  }
  const int swing_type = cs.type == GD_CTRL_PAPER || cs.type == GD_CTRL_GEYER;
  if (swing_type && cth < 0) {
    fprintf(stderr, CMD ": %s:1: missing column 'thigh_angle_deg' (the %s controller needs the thigh angle)\n",
            in_path, gd_ctrl_type_str(cs.type));
    goto done;
  }
  if (cs.type == GD_CTRL_PD && cr < 0) {
    fprintf(stderr, CMD ": %s:1: missing column 'knee_reference_deg' (the pd controller tracks it)\n",
            in_path);
    goto done;
  }
  if (check_angle(t, ck, in_path) || check_angle(t, cth, in_path) || check_angle(t, ca, in_path) ||
      check_angle(t, cr, in_path))
    goto done;
  if (cl >= 0 && t->col[cl].unit != GD_UNIT_N) {
    fprintf(stderr, CMD ": %s:1: column '%s': expected a load in N (load_N)\n", in_path, t->col[cl].name);
    goto done;
  }
  if (t->nrows < 2) {
    fprintf(stderr, CMD ": %s: %zu data rows, expected at least 2\n", in_path, t->nrows);
    goto done;
  }
  if (gd_table_check_time(t, (size_t)ct, err, sizeof err) != GD_OK ||
      gd_table_check_finite(t, NULL, 0, err, sizeof err) != GD_OK) {
    fprintf(stderr, CMD ": %s\n", err);
    goto done;
  }
  const size_t n = t->nrows;
  const double* time = t->col[ct].v;
  /* rates: given, or differentiated from the angles */
  deriv = calloc(4 * n, sizeof *deriv);
  if (!deriv) {
    fprintf(stderr, CMD ": out of memory\n");
    goto done;
  }
  const double* zeros = deriv + 3 * n;
  const double* kd = ckd >= 0 ? t->col[ckd].v : NULL;
  const double* td = ctd >= 0 ? t->col[ctd].v : NULL;
  const double* ad = cad >= 0 ? t->col[cad].v : NULL;
  if (!kd && gd_filter_derivative(deriv, time, t->col[ck].v, n) == GD_OK) kd = deriv;
  if (!td && cth >= 0 && gd_filter_derivative(deriv + n, time, t->col[cth].v, n) == GD_OK) td = deriv + n;
  if (!ad && ca >= 0 && gd_filter_derivative(deriv + 2 * n, time, t->col[ca].v, n) == GD_OK) ad = deriv + 2 * n;
  const double* sig[8] = {cth >= 0 ? t->col[cth].v : zeros, td ? td : zeros, t->col[ck].v,
                          kd ? kd : zeros, ca >= 0 ? t->col[ca].v : zeros, ad ? ad : zeros,
                          cl >= 0 ? t->col[cl].v : zeros, cr >= 0 ? t->col[cr].v : zeros};

  /* the controller over its own sample times */
  gdController c;
  if (gd_ctrl_init(&c, &cs) != GD_OK) {
    fprintf(stderr, CMD ": %s: invalid settings\n", ctrl_path);
    goto done;
  }
  const double dt = 1.0 / (double)cs.sample_rate, t0 = time[0], t1 = time[n - 1];
  const long steps = (long)floor((t1 - t0) / dt + 1e-9) + 1;
  if (steps > MAX_SAMPLES) {
    fprintf(stderr, CMD ": %s: %.1f s at %g Hz is more than %ld samples\n", in_path, t1 - t0,
            (double)cs.sample_rate, MAX_SAMPLES);
    goto done;
  }
  static const char* const names[] = {"time_s", "knee_torque_Nm", "hip_torque_Nm", "ankle_torque_Nm",
                                      "controller_state", "leg_angle_deg", "leg_length_m", "saturated"};
  if (gd_table_create(&out) != GD_OK) goto nomem;
  for (int j = 0; j < 8; j++)
    if (gd_table_add_column(out, names[j], NULL) != GD_OK) goto nomem;
  size_t cur[8] = {0};
  long transitions = 0, saturated = 0, in_state[GD_NCTRLSTATE] = {0};
  double peak = 0;
  for (long k = 0; k < steps; k++) {
    const double x = t0 + k * dt;
    double v[8];
    for (int j = 0; j < 8; j++) v[j] = interp(time, sig[j], n, &cur[j], x);
    gdCtrlSample s;
    memset(&s, 0, sizeof s);
    s.thigh_angle = (gdReal)v[0];
    s.thigh_rate = (gdReal)v[1];
    s.knee_angle = (gdReal)v[2];
    s.knee_rate = (gdReal)v[3];
    s.ankle_angle = (gdReal)v[4];
    s.ankle_rate = (gdReal)v[5];
    s.load = (gdReal)v[6];
    s.knee_ref = (gdReal)v[7];
    gdCtrlCommand o;
    if (gd_ctrl_step(&c, &s, &o) != GD_OK) {
      fprintf(stderr, CMD ": %s: non-finite input at t = %.6f s\n", in_path, x);
      goto done;
    }
    transitions += k > 0 && o.changed;
    saturated += o.saturated != 0;
    if (o.state >= 0 && o.state < GD_NCTRLSTATE) in_state[o.state]++;
    if (fabs((double)o.knee_torque) > peak) peak = fabs((double)o.knee_torque);
    const double row[8] = {x, o.knee_torque, o.hip_torque, o.ankle_torque, (double)o.state,
                           (double)o.leg_angle / DEG, o.leg_length, (double)o.saturated};
    if (gd_table_append_row(out, row, 0) != GD_OK) goto nomem;
  }
  gd_table_set_meta(out, "controller", gd_ctrl_type_str(cs.type));
  gd_table_set_meta(out, "controller_file", ctrl_path);
  gd_table_set_meta(out, "input", in_path);
  if (gd_csv_write(out, out_path, NULL, err, sizeof err) != GD_OK) {
    fprintf(stderr, CMD ": %s\n", err);
    goto done;
  }
  /* summary */
  printf("controller: %s from %s at %g Hz\n", gd_ctrl_type_str(cs.type), ctrl_path,
         (double)cs.sample_rate);
  printf("input: %s, %zu rows, %.3f s; %ld controller samples\n", in_path, n, t1 - t0, steps);
  printf("transitions: %ld\n", transitions);
  for (int j = 0; j < GD_NCTRLSTATE; j++)
    if (in_state[j]) printf("time_in_%s_s: %.3f\n", gd_ctrl_state_str(j), in_state[j] * dt);
  printf("peak_knee_torque_Nm: %.2f\n", peak);
  printf("saturated_samples: %ld\n", saturated);
  if (cl < 0 && cs.type != GD_CTRL_PD && cs.type != GD_CTRL_PASSIVE)
    printf("note: no load_N column: the foot is taken as unloaded throughout\n");
  rc = GD_EXIT_OK;
  goto done;
nomem:
  fprintf(stderr, CMD ": out of memory\n");
done:
  free(deriv);
  gd_table_free(out);
  gd_table_free(t);
  return rc;
}
