/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn actuator: torque, power and energy demand of a powered knee (or
 * hip) per stride, across walking speeds, from recorded trials or the
 * synthetic walker, checked against a motor + gearbox (paper section VII). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cli.h"
#include "gaitdyn/trial/actuator.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/core/model.h"
#include "model_args.h"
#include "strength_input.h"

#define CMD "gaitdyn actuator"
#define MAX_IN 64
#define MAX_EVENTS 4096

static void usage(FILE* f) {
  fprintf(f,
          "usage: gaitdyn actuator [model] [--motor FILE.json] [--joint knee|hip] [--window W]\n"
          "                        [--hs T,..] [--to T,..] [--speeds V,..] [--mass KG] IN... -o demand.json\n\n"
          "Actuator demand of a powered knee (or hip) per stride: peak and RMS torque (N·m), peak\n"
          "positive and negative power (W), positive and negative work per stride (J), the damper's\n"
          "share of the negative work, the torque-speed operating points and the 101-point cycle;\n"
          "one trial per IN (e.g. one per walking speed), checked against a motor + gearbox.\n\n"
          "inputs:\n"
          "  IN                  a table (CSV, .mot/.sto) of one leg, see below, or synth:SPEED = the\n"
          "                      synthetic walker at SPEED m/s (model segment lengths, exact kinematics,\n"
          "                      12 strides, inverse dynamics with the hip's acceleration, right leg)\n"
          "%s"
          "  --hs T1,T2,...      heel strikes of the leg in the tables (s); with none the whole record\n"
          "                      is one window\n"
          "  --to T1,T2,...      toe-offs (s)\n"
          "%s"
          "  --speeds V1,V2,...  walking speed of each table IN, in order (m/s, for the report)\n"
          "  --mass KG           body mass for *_moment_Nm_per_kg columns (with --height also the\n"
          "                      model's anthropometry)\n\n"
          "options:\n"
          "  --joint knee|hip    joint (default knee)\n"
          "  --window W          stride (HS to HS) | swing (TO to HS) | stance | all; default: swing for\n"
          "                      synth:SPEED (the two-link model has no ground reaction), stride for\n"
          "                      tables with --hs, all without\n"
          "  --motor FILE.json   motor + gearbox: {\"name\", \"continuous_torque_Nm\", \"peak_torque_Nm\",\n"
          "                      [\"stall_torque_Nm\"], \"no_load_speed_rpm\" | \"no_load_speed_rad_s\",\n"
          "                      \"gear_ratio\", \"efficiency\"} (motor-shaft values)\n"
          "  -o, --output FILE   demand JSON (written atomically)\n\n"
          "%s\n"
          "Motor check (per IN): joint torque limit = T_peak·N·η, speed limit = ω_nl/N; motor torque\n"
          "τ/(N·η) when driving, τ·η/N when back-driven; margins torque 1 − max|τm|/T_peak, speed\n"
          "1 − max|ωm|/ω_nl, RMS 1 − RMS τm/T_cont, envelope min(T_env(ωm) − |τm|)/T_peak with\n"
          "T_env = min(T_peak, T_stall(1 − |ωm|/ω_nl)); PASS when all are >= 0.\n\n"
          "stdout: one line per IN and figure (mean ± SD over the windows, max), then the check.\n\n"
          "examples:\n"
          "  gaitdyn actuator --preset paper synth:0.8 synth:1.2 synth:1.6 --motor motor.json -o demand.json\n"
          "  gaitdyn actuator --mass 67.2 refresults.csv --hs 7.2003,8.4036,9.5917 -o gtk_demand.json\n",
          gd_cli_joints_help, gd_cli_grf_help, gd_cli_model_help);
}


typedef struct opts {
  const char *motor, *out, *joint, *window;
  double hs[MAX_EVENTS], to[MAX_EVENTS], speeds[MAX_IN];
  const char* grf;
  double grf_threshold;
  size_t nhs, nto, nspeeds;
  double mass;
  const char* in[MAX_IN];
  int nin, help;
} opts;

/* this command's options out of argv; --mass/--height are passed on to the model when both are given */
static int parse_opts(int* argc, char** argv, opts* o) {
  int w = 1;
  const char *mass_v = NULL, *height_v = NULL;
  for (int i = 1; i < *argc; i++) {
    int missing = 0;
    const char* v;
    const char* a = argv[i];
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      o->help = 1;
      continue;
    }
#define OPT(name) ((v = gd_args_value(*argc, argv, &i, name, &missing)) != NULL)
    if (OPT("--motor")) o->motor = v;
    else if (OPT("--output") || OPT("-o")) o->out = v;
    else if (OPT("--joint")) o->joint = v;
    else if (OPT("--window")) o->window = v;
    else if (OPT("--grf-threshold")) {
      if (!gd_args_number(v, &o->grf_threshold))
        return gd_args_usage(CMD ": --grf-threshold '%s': expected a number (N)\n", v);
    } else if (OPT("--grf")) o->grf = v;
    else if (OPT("--hs") || OPT("--to") || OPT("--speeds")) {
      int is_hs = !strncmp(a, "--hs", 4), is_to = !strncmp(a, "--to", 4);
      double* dst = is_hs ? o->hs : is_to ? o->to : o->speeds;
      size_t cap = is_hs || is_to ? MAX_EVENTS : MAX_IN;
      size_t* n = is_hs ? &o->nhs : is_to ? &o->nto : &o->nspeeds;
      if (!gd_args_reals(v, -INFINITY, INFINITY, GD_ARGS_CLOSED, dst, cap, n) || !*n)
        return gd_args_usage(CMD ": %s '%s': expected up to %zu comma-separated numbers\n",
                             is_hs ? "--hs" : is_to ? "--to" : "--speeds", v, cap);
    } else if (OPT("--mass")) {
      if (!gd_args_real(v, 0, INFINITY, GD_ARGS_OPEN_LO, &o->mass))
        return gd_args_usage(CMD ": --mass '%s': expected a positive number (kg)\n", v);
      mass_v = v;
    } else if (OPT("--height")) {
      height_v = v;
    } else if (!missing) {
      argv[w++] = argv[i];
    }
#undef OPT
    if (missing) {
      fprintf(stderr, CMD ": %s needs a value\n", a);
      return GD_EXIT_USAGE;
    }
  }
  /* body mass and height go to the model together (anthropometry); a mass
   * alone only scales the N·m/kg columns */
  if (height_v && !mass_v) {
    fprintf(stderr, CMD ": --height needs --mass (body mass kg, height m)\n");
    return GD_EXIT_USAGE;
  }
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

static void print_stat(const char* name, const char* unit, gdActuatorStat s) {
  printf("    %-22s %9.3f ± %-8.3f (max %.3f) %s\n", name, s.mean, s.sd, s.max, unit);
}

static void print_result(const gdActuatorResult* r, const char* joint) {
  printf("%s: %s, %s window, %zu windows%s\n", r->label, joint, gd_actuator_window_str(r->window), r->n_windows,
         isfinite(r->speed) ? "" : " (speed unknown)");
  if (isfinite(r->speed)) printf("    walking speed          %9.2f m/s\n", r->speed);
  print_stat("peak torque", "N·m", r->peak_torque);
  print_stat("RMS torque", "N·m", r->rms_torque);
  print_stat("peak positive power", "W", r->peak_power_pos);
  print_stat("peak negative power", "W", r->peak_power_neg);
  print_stat("positive work", "J", r->work_pos);
  print_stat("negative work", "J", r->work_neg);
  print_stat("net work", "J", r->work);
  print_stat("peak speed", "rad/s", r->peak_speed);
  if (r->has_damper) print_stat("damper share (neg. W)", "-", r->damper_share);
  if (r->has_check) {
    const gdActuatorCheck* c = &r->check;
    printf("    motor check: %s  torque margin %+.1f %%, speed margin %+.1f %%, RMS margin %+.1f %%, "
           "envelope margin %+.1f %% (worst at %.3f s)\n",
           c->pass ? "PASS" : "FAIL", 100 * c->torque_margin, 100 * c->speed_margin, 100 * c->rms_margin,
           100 * c->envelope_margin, c->t_worst);
    printf("    joint limits: peak %.1f N·m, continuous %.1f N·m, speed %.2f rad/s; motor: peak %.3f N·m, "
           "RMS %.3f N·m, speed %.0f rad/s\n",
           c->joint_peak_torque, c->joint_cont_torque, c->joint_max_speed, c->motor_peak_torque, c->motor_rms_torque,
           c->motor_peak_speed);
  }
}

int gd_cmd_actuator(int argc, char** argv) {
  opts* o = calloc(1, sizeof *o);
  if (!o) return GD_EXIT_FAIL;
  o->mass = 75.0;
  o->grf_threshold = 20.0;
  int rc = parse_opts(&argc, argv, o);
  if (rc != GD_EXIT_OK || o->help) {
    if (o->help) usage(stdout);
    free(o);
    return rc;
  }
  /* the model (segment parameters for inverse dynamics and the walker) */
  gdModel m;
  rc = gd_cli_model_parse(&argc, argv, "actuator", &m);
  for (int i = 1; i < argc && rc == GD_EXIT_OK; i++) {
    if (argv[i][0] == '-' && argv[i][1] != '\0') {
      fprintf(stderr, CMD ": unknown option '%s' (see --help)\n", argv[i]);
      rc = GD_EXIT_USAGE;
    } else if (o->nin >= MAX_IN) {
      fprintf(stderr, CMD ": at most %d inputs\n", MAX_IN);
      rc = GD_EXIT_USAGE;
    } else {
      o->in[o->nin++] = argv[i];
    }
  }
  int joint = 1; /* knee */
  gdActuatorWindow win = GD_WINDOW_STRIDE;
  int win_given = 0;
  if (rc == GD_EXIT_OK && o->joint) {
    if (!strcmp(o->joint, "knee")) joint = 1;
    else if (!strcmp(o->joint, "hip")) joint = 0;
    else {
      fprintf(stderr, CMD ": --joint '%s': expected knee or hip\n", o->joint);
      rc = GD_EXIT_USAGE;
    }
  }
  if (rc == GD_EXIT_OK && o->window) {
    if (gd_actuator_window_parse(o->window, &win) != GD_OK) {
      fprintf(stderr, CMD ": --window '%s': expected stride, swing, stance or all\n", o->window);
      rc = GD_EXIT_USAGE;
    }
    win_given = 1;
  }
  if (rc == GD_EXIT_OK && o->nin == 0) {
    fprintf(stderr, CMD ": no input (give IN... or synth:SPEED; see --help)\n");
    rc = GD_EXIT_USAGE;
  }
  if (rc == GD_EXIT_OK && !o->out) {
    fprintf(stderr, CMD ": -o demand.json is required\n");
    rc = GD_EXIT_USAGE;
  }
  /* events from a ground-reaction force column */
  if (rc == GD_EXIT_OK && o->grf) {
    if (o->nhs || o->nto) {
      fprintf(stderr, CMD ": give either --grf or --hs/--to\n");
      rc = GD_EXIT_USAGE;
    } else {
      rc = gd_cli_grf_events("actuator", o->grf, o->grf_threshold, o->hs, MAX_EVENTS, &o->nhs, o->to, &o->nto);
    }
  }
  /* the motor */
  gdMotor motor;
  char err[1024] = "";
  if (rc == GD_EXIT_OK && o->motor && gd_motor_json_load(&motor, o->motor, err, sizeof err) != GD_OK) {
    fprintf(stderr, CMD ": %s\n", err);
    rc = GD_EXIT_FAIL;
  }
  /* every input: joint series -> demand */
  gdActuatorResult* res[MAX_IN] = {NULL};
  int nres = 0, nfile = 0;
  const char* jname = joint ? "knee" : "hip";
  for (int k = 0; k < o->nin && rc == GD_EXIT_OK; k++) {
    gdCliJoints J;
    const char* in = o->in[k];
    int synth = !strncmp(in, "synth:", 6);
    if (synth) {
      double v;
      if (!gd_args_real(in + 6, 0, INFINITY, GD_ARGS_OPEN_LO, &v)) {
        fprintf(stderr, CMD ": '%s': expected synth:SPEED with SPEED in m/s > 0\n", in);
        rc = GD_EXIT_USAGE;
        break;
      }
      rc = gd_cli_joints_synth(&J, "actuator", v, 12, &m);
    } else {
      rc = gd_cli_joints_file(&J, "actuator", in, o->mass, &m);
      if (rc == GD_EXIT_OK && (size_t)nfile < o->nspeeds) J.speed = o->speeds[nfile];
      nfile++;
    }
    if (rc != GD_EXIT_OK) {
      gd_cli_joints_free(&J);
      break;
    }
    gdActuatorInput ai;
    memset(&ai, 0, sizeof ai);
    {
      /* label: the file name (last 100 characters) or the walker */
      const char* lab = synth ? J.source : in;
      size_t len = strlen(lab);
      snprintf(ai.label, sizeof ai.label, "%.100s", len > 100 ? lab + len - 100 : lab);
    }
    ai.speed = J.speed;
    ai.n = J.n;
    ai.time = J.time;
    ai.velocity = J.vel[joint];
    ai.torque = J.tau[joint];
    ai.damper_torque = joint ? J.damper : NULL;
    ai.heel_strike = synth ? J.hs : o->hs;
    ai.n_heel_strike = synth ? J.nhs : o->nhs;
    ai.toe_off = synth ? J.to : o->to;
    ai.n_toe_off = synth ? J.nto : o->nto;
    ai.window = win_given ? win : synth ? GD_WINDOW_SWING : o->nhs ? GD_WINDOW_STRIDE : GD_WINDOW_ALL;
    gdStatus s = gd_actuator_run(&ai, o->motor ? &motor : NULL, &res[nres], err, sizeof err);
    if (s != GD_OK) {
      fprintf(stderr, CMD ": %s\n", err);
      rc = GD_EXIT_FAIL;
    } else {
      if (J.inverse_ran && !synth)
        printf("note: %s: torques from two-link inverse dynamics without ground reaction (%s)\n", in, J.model_desc);
      print_result(res[nres], jname);
      nres++;
    }
    gd_cli_joints_free(&J);
  }
  /* the JSON, atomically */
  if (rc == GD_EXIT_OK) {
    char* text = NULL;
    gdAtomicFile* af = NULL;
    gdStatus s = gd_actuator_json(&text, jname, (const gdActuatorResult* const*)res, (size_t)nres,
                                  o->motor ? &motor : NULL, err, sizeof err);
    if (s == GD_OK) s = gd_atomic_open(&af, o->out, err, sizeof err);
    if (s == GD_OK) {
      if (fputs(text, gd_atomic_stream(af)) < 0 || fputc('\n', gd_atomic_stream(af)) < 0) {
        gd_atomic_abort(af);
        snprintf(err, sizeof err, "%s: write error", o->out);
        s = GD_ERR_IO;
      } else {
        s = gd_atomic_commit(af, err, sizeof err);
      }
    }
    gd_free(text);
    if (s != GD_OK) {
      fprintf(stderr, CMD ": %s\n", err[0] ? err : gd_status_str(s));
      rc = GD_EXIT_FAIL;
    }
  }
  for (int k = 0; k < nres; k++) gd_actuator_free(res[k]);
  free(o);
  return rc;
}
