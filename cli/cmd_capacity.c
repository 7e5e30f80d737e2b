/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn capacity: maximum voluntary joint torque (Anderson et al. 2007) and
 * the percent of it that walking needs, per sample, per stride and over the
 * 101-point gait cycle. Two forms:
 *   query: --joint J --direction D --angle-deg A --velocity-rad-s W -> N·m
 *   file:  IN (inverse-dynamics output, or angles to run inverse dynamics on)
 *          -o OUT.csv [--cycle CYCLE.csv] [--hs T,..] [--to T,..] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cli.h"
#include "gaitdyn/trial/capacity.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/mvt.h"
#include "model_args.h"
#include "strength_input.h"

#define CMD "gaitdyn capacity"
#define MAX_EVENTS 4096
#define PI 3.14159265358979323846

static void usage(FILE* f) {
  fprintf(f,
          "usage: gaitdyn capacity [subject] --joint hip|knee|ankle --direction flexion|extension\n"
          "                        --angle-deg A --velocity-rad-s W\n"
          "       gaitdyn capacity [subject] [model] IN -o OUT.csv [--cycle CYCLE.csv]\n"
          "                        [--hs T1,T2,... --to T1,T2,... | --grf FILE:COLUMN] [--thresholds 25,50,75]\n\n"
          "Maximum voluntary joint torque of Anderson, Madigan & Nussbaum 2007 (J Biomech 40:3105,\n"
          "Table 3, 36 rows) and the percent of it that a trial's joint torques need.\n\n"
          "subject (default: m, 18-25, 75 kg, 1.75 m):\n"
          "  --sex f|m                 sex row of the table\n"
          "  --age-group 18-25|55-65|65+\n"
          "  --mass KG --height M      body mass (kg) and height (m): torque scales with m·g·h\n"
          "  --eccentric mirrored|floor|signed  eccentric branch (default mirrored; docs/strength.md)\n\n"
          "query form (prints the maximum torque in N·m, then its parts):\n"
          "  --joint hip|knee|ankle    (ankle: extension = plantarflexion, flexion = dorsiflexion)\n"
          "  --direction flexion|extension\n"
          "  --angle-deg A             joint angle in degrees, Anderson's convention: hip flexion +,\n"
          "                            knee flexion + (0 = straight), ankle dorsiflexion +\n"
          "  --velocity-rad-s W        joint angular velocity in rad/s, + = concentric (moving in the\n"
          "                            direction of the torque), - = eccentric\n\n"
          "file form:\n"
          "  IN                        CSV or OpenSim .mot/.sto with time_s and, per joint, an angle\n"
          "                            (hip_flexion_rad|deg or thigh_angle_rad; knee_angle_rad,\n"
          "                            knee_flexion_rad|deg or thigh+shank_angle_rad), optionally a\n"
          "                            velocity (*_velocity_rad_s, *_angvel_rad_s; else differentiated)\n"
          "                            and a torque (hip_torque_Nm, knee_torque_Nm [+ damper_torque_Nm],\n"
          "                            *_moment_Nm, or *_moment_Nm_per_kg x --mass), flexion +, as\n"
          "                            written by `gaitdyn inverse`. Without torque columns, inverse\n"
          "                            dynamics runs on the angles with the [model] options below.\n"
          "  -o, --output OUT.csv      per-sample table (written atomically)\n"
          "  --cycle CYCLE.csv         101-point gait-cycle curves, mean and SD over strides\n"
          "  --strides STRIDES.csv     one row per stride: stride, t_start_s, t_end_s, t_toe_off_s and\n"
          "                            per joint J_peak_pct, J_peak_stance_pct, J_peak_swing_pct,\n"
          "                            J_time_above_<P>_pct_s for each threshold P\n"
          "  --hs T1,T2,...            heel-strike times of this leg, s (strides = HS to next HS)\n"
          "  --to T1,T2,...            toe-off times, s (stance/swing split)\n"
          "  --thresholds P1,P2,...    percent levels for the time-above figures (default 25,50,75)\n"
          "%s\n"
          "%s\n"
          "output columns (OUT.csv): time_s, phase (0 unknown, 1 stance, 2 swing), and per joint\n"
          "J = hip, knee: J_angle_rad, J_velocity_rad_s, J_torque_Nm (flexion +), J_direction\n"
          "(+1 flexion, -1 extension: the direction of the torque), J_capacity_Nm (maximum\n"
          "voluntary torque in that direction at that angle and velocity), J_capacity_pct\n"
          "(100·|torque|/capacity). CYCLE.csv: gait_cycle_pct, J_capacity_mean_pct, J_capacity_sd_pct.\n"
          "stdout: peak percent per joint overall, in stance and in swing, and per stride with the\n"
          "time at or above each threshold.\n\n"
          "examples:\n"
          "  gaitdyn capacity --joint knee --direction extension --angle-deg 64.9 --velocity-rad-s 0\n"
          "  gaitdyn capacity --mass 67.2 --height 1.72 refresults.csv --hs 7.20,8.40,9.59 \\\n"
          "      --to 7.99,9.17 -o capacity.csv --cycle capacity_cycle.csv\n",
          gd_cli_grf_help, gd_cli_model_help);
}


/* the options of this command (subject, query, output) */
typedef struct opts {
  gdMvtSubject subj;
  gdMvtSettings mvt;
  const char *joint, *direction, *angle, *velocity;
  const char *out, *cycle, *strides;
  double hs[MAX_EVENTS], to[MAX_EVENTS], thr[GD_CAPACITY_MAX_THRESHOLDS];
  const char* grf;
  double grf_threshold;
  size_t nhs, nto, nthr;
  int help;
  const char* unknown; /* first argument that is neither ours nor shared */
} opts;

/* take this command's options out of argv (subject mass/height/sex are read
 * but left for the model options, which share them) */
static int parse_opts(int* argc, char** argv, opts* o) {
  int w = 1;
  const char *mass_v = NULL, *height_v = NULL;
  for (int i = 1; i < *argc; i++) {
    int missing = 0, keep = 0;
    const char* v;
    const char* a = argv[i];
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      o->help = 1;
      continue;
    }
#define OPT(name) ((v = gd_args_value(*argc, argv, &i, name, &missing)) != NULL)
    if (OPT("--joint")) o->joint = v;
    else if (OPT("--direction")) o->direction = v;
    else if (OPT("--angle-deg")) o->angle = v;
    else if (OPT("--velocity-rad-s")) o->velocity = v;
    else if (OPT("--output") || OPT("-o")) o->out = v;
    else if (OPT("--cycle")) o->cycle = v;
    else if (OPT("--strides")) o->strides = v;
    else if (OPT("--grf-threshold")) {
      if (!gd_args_number(v, &o->grf_threshold))
        return gd_args_usage(CMD ": --grf-threshold '%s': expected a number (N)\n", v);
    } else if (OPT("--grf")) o->grf = v;
    else if (OPT("--age-group")) {
      if (gd_mvt_age_parse(v, &o->subj.age) != GD_OK) {
        fprintf(stderr, CMD ": --age-group '%s': expected 18-25, 55-65 or 65+\n", v);
        return GD_EXIT_USAGE;
      }
    } else if (OPT("--eccentric")) {
      static const char* const names[] = {"mirrored", "floor", "signed"};
      int k = 0;
      while (k < 3 && strcmp(v, names[k])) k++;
      if (k == 3) {
        fprintf(stderr, CMD ": --eccentric '%s': expected mirrored, floor or signed\n", v);
        return GD_EXIT_USAGE;
      }
      o->mvt.eccentric = (gdMvtEccentric)k;
    } else if (OPT("--hs") || OPT("--to") || OPT("--thresholds")) {
      int is_hs = !strncmp(a, "--hs", 4), is_to = !strncmp(a, "--to", 4);
      double* dst = is_hs ? o->hs : is_to ? o->to : o->thr;
      size_t cap = is_hs || is_to ? MAX_EVENTS : GD_CAPACITY_MAX_THRESHOLDS;
      size_t* n = is_hs ? &o->nhs : is_to ? &o->nto : &o->nthr;
      if (!gd_args_reals(v, -INFINITY, INFINITY, GD_ARGS_CLOSED, dst, cap, n) || !*n)
        return gd_args_usage(CMD ": %s '%s': expected up to %zu comma-separated numbers\n",
                             is_hs ? "--hs" : is_to ? "--to" : "--thresholds", v, cap);
    } else if (OPT("--sex")) {
      keep = 2;
      if (gd_mvt_sex_parse(v, &o->subj.sex) != GD_OK) {
        fprintf(stderr, CMD ": --sex '%s': expected m or f\n", v);
        return GD_EXIT_USAGE;
      }
    } else if (OPT("--mass") || OPT("--height")) {
      double x;
      int is_mass = !strncmp(a, "--mass", 6);
      if (!gd_args_real(v, 0, INFINITY, GD_ARGS_OPEN_LO, &x))
        return gd_args_usage(CMD ": %s '%s': expected a positive number (%s)\n",
                             is_mass ? "--mass" : "--height", v, is_mass ? "kg" : "m");
      if (is_mass) {
        o->subj.mass = x;
        mass_v = v;
      } else {
        o->subj.height = x;
        height_v = v;
      }
    } else {
      keep = 1;
    }
#undef OPT
    if (missing) {
      fprintf(stderr, CMD ": %s needs a value\n", a);
      return GD_EXIT_USAGE;
    }
    /* keep unknown arguments (and the shared subject/model options) for later */
    if (keep == 1) {
      if (!o->unknown) o->unknown = argv[i];
      argv[w++] = argv[i];
    }
    if (keep == 2) {
      argv[w++] = (char*)a;
      if (strchr(a, '=') == NULL) argv[w++] = argv[i];
    }
  }
  /* body mass and height go to the model options together (anthropometry of
   * the same subject); one alone scales only the strength model */
  if (mass_v && height_v) {
    static char m_opt[] = "--mass", h_opt[] = "--height";
    argv[w++] = m_opt;
    argv[w++] = (char*)mass_v;
    argv[w++] = h_opt;
    argv[w++] = (char*)height_v;
  }
  *argc = w;
  argv[w] = NULL;
  return GD_EXIT_OK;
}

/* ------------------------------------------------------------------ query */

static int run_query(const opts* o) {
  gdMvtJoint j;
  gdMvtDirection d;
  double deg, w;
  if (!o->direction || !o->angle || !o->velocity) {
    fprintf(stderr, CMD ": the query form needs --joint, --direction, --angle-deg and --velocity-rad-s\n");
    return GD_EXIT_USAGE;
  }
  if (gd_mvt_joint_parse(o->joint, &j) != GD_OK) {
    fprintf(stderr, CMD ": --joint '%s': expected hip, knee or ankle\n", o->joint);
    return GD_EXIT_USAGE;
  }
  if (gd_mvt_direction_parse(o->direction, &d) != GD_OK) {
    fprintf(stderr, CMD ": --direction '%s': expected flexion or extension\n", o->direction);
    return GD_EXIT_USAGE;
  }
  if (!gd_args_number(o->angle, &deg))
    return gd_args_usage(CMD ": --angle-deg '%s': expected a number of degrees\n", o->angle);
  if (!gd_args_number(o->velocity, &w))
    return gd_args_usage(CMD ": --velocity-rad-s '%s': expected a number (rad/s, + = concentric)\n", o->velocity);
  gdMvtResult r;
  gdStatus s = gd_mvt_torque(&o->subj, j, d, deg * PI / 180.0, w, &o->mvt, &r);
  if (s != GD_OK) {
    fprintf(stderr, CMD ": %s\n", gd_status_str(s));
    return GD_EXIT_FAIL;
  }
  printf("%.2f N·m\n", r.total);
  printf("  %s %s, sex %s, age %s, %.1f kg, %.2f m, angle %.1f deg, velocity %.3f rad/s (%s)\n",
         gd_mvt_joint_str(j), gd_mvt_direction_str(d), gd_mvt_sex_str(o->subj.sex), gd_mvt_age_str(o->subj.age),
         o->subj.mass, o->subj.height, deg, w, w > 0 ? "concentric" : w < 0 ? "eccentric" : "isometric");
  printf("  active %.2f N·m (peak isometric %.2f N·m x angle factor %.3f x velocity factor %.3f)"
         " + passive %.2f N·m\n", r.active, r.t0, r.f_angle, r.f_vel, r.passive);
  const gdMvtParams* p = gd_mvt_params(j, d, o->subj.sex, o->subj.age);
  double wmax = gd_mvt_omega_max(p);
  if (isinf(wmax))
    printf("  note: this row never reaches zero torque at high concentric speed (3 C4 < C5)\n");
  else
    printf("  zero-torque concentric speed %.2f rad/s\n", wmax);
  if (r.flags & GD_MVT_FLAG_COS_CLAMPED) printf("  note: angle outside the torque-angle curve: active part 0\n");
  if (r.flags & GD_MVT_FLAG_BEYOND_OMEGA) printf("  note: |velocity| at or beyond the zero-torque speed: active part 0\n");
  if (r.flags & GD_MVT_FLAG_ECC_BELOW_ISO) printf("  note: eccentric factor below 1 (artefact of the mirrored branch)\n");
  if (r.flags & GD_MVT_FLAG_NEGATIVE) printf("  note: passive torque opposes more than the active part gives\n");
  if (r.flags & GD_MVT_FLAG_PASSIVE_LARGE)
    printf("  note: passive part larger than the peak isometric torque: angle far outside the measured range\n");
  return GD_EXIT_OK;
}

/* ------------------------------------------------------------------- file */

static int add_col(gdTable* t, const char* name) { return gd_table_add_column(t, name, NULL) == GD_OK; }

/* one row per stride: times, and per joint the peaks and the time above each threshold */
static int write_strides(const opts* o, gdCapacityResult* const* R, const char* subj, const gdWriteOptions* wo) {
  static const char* const jn[2] = {"hip", "knee"};
  char err[1024] = "";
  gdTable* t = NULL;
  int nthr = R[0]->n_thresholds;
  int ok = gd_table_create(&t) == GD_OK && add_col(t, "stride") && add_col(t, "t_start_s") && add_col(t, "t_end_s") &&
           add_col(t, "t_toe_off_s");
  for (int j = 0; j < 2 && ok; j++) {
    char name[96];
    static const char* const pk[3] = {"peak_pct", "peak_stance_pct", "peak_swing_pct"};
    for (int k = 0; k < 3 && ok; k++) {
      snprintf(name, sizeof name, "%s_%s", jn[j], pk[k]);
      ok = add_col(t, name);
    }
    for (int q = 0; q < nthr && ok; q++) {
      snprintf(name, sizeof name, "%s_time_above_%g_pct_s", jn[j], R[j]->thresholds[q]);
      ok = add_col(t, name);
    }
  }
  double row[4 + 2 * (3 + GD_CAPACITY_MAX_THRESHOLDS)];
  for (size_t k = 0; k < R[0]->n_strides && ok; k++) {
    const gdCapacityStride* a = &R[0]->stride[k];
    int c = 0;
    row[c++] = (double)(k + 1);
    row[c++] = a->t_start;
    row[c++] = a->t_end;
    row[c++] = a->t_toe_off;
    for (int j = 0; j < 2; j++) {
      const gdCapacityStride* b = &R[j]->stride[k];
      row[c++] = b->peak;
      row[c++] = b->peak_stance;
      row[c++] = b->peak_swing;
      for (int q = 0; q < nthr; q++) row[c++] = b->time_above[q];
    }
    ok = gd_table_append_row(t, row, 0) == GD_OK;
  }
  if (ok) ok = gd_table_set_meta(t, "strength_model", subj) == GD_OK;
  if (!ok || gd_csv_write(t, o->strides, wo, err, sizeof err) != GD_OK) {
    fprintf(stderr, CMD ": %s\n", ok ? err : "out of memory");
    gd_table_free(t);
    return GD_EXIT_FAIL;
  }
  gd_table_free(t);
  return GD_EXIT_OK;
}

static int write_outputs(const opts* o, const gdCliJoints* J, gdCapacityResult* const* R, const char* path) {
  const size_t n = J->n;
  /* the per-stride outputs need strides: check before writing anything */
  if ((o->cycle || o->strides) && (!R[0]->n_strides || !R[1]->n_strides)) {
    fprintf(stderr, CMD ": %s: no complete stride (give at least two heel strikes inside the data: --hs or --grf)\n",
            o->cycle ? "--cycle" : "--strides");
    return GD_EXIT_FAIL;
  }
  const char* model_desc = J->inverse_ran ? J->model_desc : NULL;
  char err[1024] = "";
  gdTable* t = NULL;
  static const char* const jn[2] = {"hip", "knee"};
  int ok = gd_table_create(&t) == GD_OK && add_col(t, "time_s") && add_col(t, "phase");
  for (int j = 0; j < 2 && ok; j++) {
    static const char* const suffix[6] = {"angle_rad", "velocity_rad_s", "torque_Nm", "direction", "capacity_Nm",
                                          "capacity_pct"};
    for (int k = 0; k < 6 && ok; k++) {
      char name[64];
      snprintf(name, sizeof name, "%s_%s", jn[j], suffix[k]);
      ok = add_col(t, name);
    }
  }
  double row[14];
  for (size_t i = 0; i < n && ok; i++) {
    row[0] = J->time[i];
    row[1] = R[1]->phase[i];
    for (int j = 0; j < 2; j++) {
      double* r = row + 2 + 6 * j;
      r[0] = J->angle[j][i];
      r[1] = J->vel[j][i];
      r[2] = J->tau[j][i];
      r[3] = R[j]->direction[i] == GD_MVT_FLEXION ? 1.0 : -1.0;
      r[4] = R[j]->capacity[i];
      r[5] = R[j]->percent[i];
    }
    ok = gd_table_append_row(t, row, 0) == GD_OK;
  }
  char subj[160];
  snprintf(subj, sizeof subj, "Anderson 2007 Table 3, sex %s, age %s, %.1f kg, %.3f m", gd_mvt_sex_str(o->subj.sex),
           gd_mvt_age_str(o->subj.age), o->subj.mass, o->subj.height);
  ok = ok && gd_table_set_meta(t, "strength_model", subj) == GD_OK;
  ok = ok && gd_table_set_meta(t, "source", J->source) == GD_OK;
  if (model_desc) {
    ok = ok && gd_table_set_meta(t, "inverse_dynamics_model", model_desc) == GD_OK;
    ok = ok && gd_table_set_meta(t, "note", "two-link model without ground reaction: torques hold in swing; "
                                            "stance values are those of a free leg") == GD_OK;
  }
  gdWriteOptions wo = gd_write_default_options;
  wo.precision = 9;
  if (!ok) {
    gd_table_free(t);
    fprintf(stderr, CMD ": out of memory\n");
    return GD_EXIT_FAIL;
  }
  if (gd_csv_write(t, path, &wo, err, sizeof err) != GD_OK) {
    fprintf(stderr, CMD ": %s\n", err);
    gd_table_free(t);
    return GD_EXIT_FAIL;
  }
  gd_table_free(t);
  if (o->strides && write_strides(o, R, subj, &wo) != GD_EXIT_OK) return GD_EXIT_FAIL;
  if (!o->cycle) return GD_EXIT_OK;
  /* the 101-point curves */
  ok = gd_table_create(&t) == GD_OK && add_col(t, "gait_cycle_pct") && add_col(t, "hip_capacity_mean_pct") &&
       add_col(t, "hip_capacity_sd_pct") && add_col(t, "knee_capacity_mean_pct") && add_col(t, "knee_capacity_sd_pct");
  for (int p = 0; p < R[0]->n_points && ok; p++) {
    double c[5] = {100.0 * p / (R[0]->n_points - 1), R[0]->cycle_mean[p], R[0]->cycle_sd[p], R[1]->cycle_mean[p],
                   R[1]->cycle_sd[p]};
    ok = gd_table_append_row(t, c, 0) == GD_OK;
  }
  if (ok) ok = gd_table_set_meta(t, "strength_model", subj) == GD_OK;
  if (!ok || gd_csv_write(t, o->cycle, &wo, err, sizeof err) != GD_OK) {
    fprintf(stderr, CMD ": %s\n", ok ? err : "out of memory");
    gd_table_free(t);
    return GD_EXIT_FAIL;
  }
  gd_table_free(t);
  return GD_EXIT_OK;
}

static void print_summary(const opts* o, const char* path, gdCapacityResult* const* R, int inverse_ran) {
  static const char* const jn[2] = {"hip", "knee"};
  printf("%s: percent of maximum voluntary torque (Anderson 2007; %s, %s, %.1f kg, %.2f m)\n", path,
         gd_mvt_sex_str(o->subj.sex), gd_mvt_age_str(o->subj.age), o->subj.mass, o->subj.height);
  if (inverse_ran)
    printf("  torques from gaitdyn's two-link inverse dynamics without ground reaction: they hold in\n"
           "  swing; stance values are those of a free leg\n");
  for (int j = 0; j < 2; j++) {
    const gdCapacityResult* r = R[j];
    printf("  %-4s peak %.1f %% at %.3f s", jn[j], r->peak, r->t_peak);
    if (!isnan(r->peak_stance)) printf("; stance %.1f %%", r->peak_stance);
    if (!isnan(r->peak_swing)) printf("; swing %.1f %%", r->peak_swing);
    if (r->n_exhausted) printf("; %ld samples beyond the model's capacity (divided by 1 N·m)", r->n_exhausted);
    printf("\n");
    for (size_t k = 0; k < r->n_strides; k++) {
      const gdCapacityStride* s = &r->stride[k];
      printf("    stride %zu (%.3f-%.3f s): peak %.1f %%", k + 1, s->t_start, s->t_end, s->peak);
      if (!isnan(s->peak_stance)) printf(", stance %.1f %%, swing %.1f %%", s->peak_stance, s->peak_swing);
      for (int q = 0; q < r->n_thresholds; q++)
        printf(", >=%g %% for %.3f s", r->thresholds[q], s->time_above[q]);
      printf("\n");
    }
  }
}

static int run_file(opts* o, int argc, char** argv) {
  /* the model options (used when inverse dynamics must run), then IN alone */
  gdModel m;
  int mrc = gd_cli_model_parse(&argc, argv, "capacity", &m);
  if (mrc != GD_EXIT_OK) return mrc;
  const char* path = NULL;
  for (int i = 1; i < argc; i++) {
    if (argv[i][0] == '-' && argv[i][1] != '\0') {
      fprintf(stderr, CMD ": unknown option '%s' (see --help)\n", argv[i]);
      return GD_EXIT_USAGE;
    }
    if (path) {
      fprintf(stderr, CMD ": one input file expected, got '%s' and '%s'\n", path, argv[i]);
      return GD_EXIT_USAGE;
    }
    path = argv[i];
  }
  if (!path) {
    fprintf(stderr, CMD ": no input (give IN -o OUT.csv, or the query options; see --help)\n");
    return GD_EXIT_USAGE;
  }
  if (!o->out) {
    fprintf(stderr, CMD ": -o OUT.csv is required with an input file\n");
    return GD_EXIT_USAGE;
  }
  /* events from a ground-reaction force column */
  if (o->grf) {
    if (o->nhs || o->nto) {
      fprintf(stderr, CMD ": give either --grf or --hs/--to\n");
      return GD_EXIT_USAGE;
    }
    int erc = gd_cli_grf_events("capacity", o->grf, o->grf_threshold, o->hs, MAX_EVENTS, &o->nhs, o->to, &o->nto);
    if (erc != GD_EXIT_OK) return erc;
  }

  char err[1024] = "";
  gdCliJoints J;
  int rc = gd_cli_joints_file(&J, "capacity", path, o->subj.mass, &m);
  gdCapacityResult* R[2] = {NULL, NULL};
  if (rc == GD_EXIT_OK) {
    gdCapacitySettings cs = gd_capacity_default_settings;
    cs.mvt = o->mvt;
    if (o->nthr) {
      cs.n_thresholds = (int)o->nthr;
      memcpy(cs.thresholds, o->thr, o->nthr * sizeof(double));
    }
    for (int j = 0; j < 2 && rc == GD_EXIT_OK; j++) {
      gdCapacityInput in = {j ? GD_MVT_KNEE : GD_MVT_HIP, J.n, J.time, J.angle[j], J.vel[j], J.tau[j],
                            o->hs, o->nhs, o->to, o->nto};
      gdStatus s = gd_capacity_run(&o->subj, &in, &cs, &R[j], err, sizeof err);
      if (s != GD_OK) {
        fprintf(stderr, CMD ": %s: %s\n", path, err);
        rc = GD_EXIT_FAIL;
      }
    }
  }
  if (rc == GD_EXIT_OK) rc = write_outputs(o, &J, R, o->out);
  if (rc == GD_EXIT_OK) print_summary(o, path, R, J.inverse_ran);
  gd_capacity_free(R[0]);
  gd_capacity_free(R[1]);
  gd_cli_joints_free(&J);
  return rc;
}

int gd_cmd_capacity(int argc, char** argv) {
  opts* o = calloc(1, sizeof *o);
  if (!o) return GD_EXIT_FAIL;
  o->subj = (gdMvtSubject){GD_MVT_MALE, GD_MVT_AGE_18_25, 75.0, 1.75};
  o->mvt = gd_mvt_default_settings;
  o->grf_threshold = 20.0;
  int rc = parse_opts(&argc, argv, o);
  if (rc == GD_EXIT_OK && o->help) usage(stdout);
  else if (rc == GD_EXIT_OK && o->joint) {
    if (o->unknown) {
      fprintf(stderr, CMD ": unexpected argument '%s' in the query form\n", o->unknown);
      rc = GD_EXIT_USAGE;
    } else {
      rc = run_query(o);
    }
  }
  else if (rc == GD_EXIT_OK) rc = run_file(o, argc, argv);
  free(o);
  return rc;
}
