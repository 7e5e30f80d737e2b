/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn analyze: the main job. Everything the input supports in one run,
 * results as CSV and JSON in a directory, plus the HTML report. With no
 * input it analyses the example recordings shipped with gaitdyn; synth[:SPEEDS]
 * is the built-in synthetic walking trial. */
#define _POSIX_C_SOURCE 200809L /* readlink */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "args.h"
#include "cli.h"
#include "gaitdyn/trial/actuator.h"
#include "gaitdyn/app/analyze.h"
#include "gaitdyn/app/normative.h"
#include "gaitdyn/app/report.h"
#include "model_args.h"
#include "progress.h"

static void help(FILE* f) {
  fprintf(f,
          "usage: gaitdyn analyze [INPUT...] [-o DIR] [model] [options]\n"
          "\n"
          "The main job: joint torques (two-link inverse dynamics), gait events and\n"
          "strides, percent of strength capacity, actuator demand, 101-point gait-cycle\n"
          "curves, and an HTML report, in one run. With no INPUT it analyses the two\n"
          "recordings shipped with gaitdyn (data/examples/NOTICE.md), each into DIR/<name>/\n"
          "with its report: gtk-subject7 (treadmill walking, markers and a force plate, 67.2 kg:\n"
          "whole-cycle moments and powers) and gaitmap-5047 (foot IMUs, 2 x 20 m: events,\n"
          "strides, stride length). INPUT synth[:SPEEDS] is the built-in synthetic walker\n"
          "(gaitdyn's own, exact truth known; synth alone: 0.8, 1.2 and 1.6 m/s, synth:1.2 one\n"
          "speed), its simulated gyroscopes checked against that truth.\n"
          "\n"
          "INPUT: markers (.c3d with its EVENT group for the strides, .trc); thigh/shank\n"
          "gyroscopes as CSV ({left,right}_{thigh,shank}_gyr_{x,y,z}_{dps|rad_s} with time_s)\n"
          "or as an OpenSim/OpenSense .sto of IMU angular velocities (DataType=Vec3, IMUs\n"
          "femur_r|l_imu, tibia_r|l_imu; see gaitdyn gyro --help): events, strides, stride\n"
          "length and velocity, no torques; or kinematics as\n"
          "CSV with units in the column names (time_s and\n"
          "[left_|right_]thigh_angle_deg|_rad + shank_angle_deg|_rad, or hip_flexion_* +\n"
          "knee_flexion_*), or an OpenSim .mot/.sto IK file (hip_flexion_l|r, knee_angle_l|r,\n"
          "pelvis_tilt; inDegrees honoured). Several inputs: one sub-directory each.\n"
          "With --map MAP.json every INPUT is a gyroscope recording read through that sensor\n"
          "map (docs/gyro.md section 4.1, examples/maps/): a CSV with its own column names,\n"
          "or, with an Xsens map, a directory of MT Manager exports (one file per sensor).\n"
          "\n");
  fprintf(f,
          "Ground reaction forces (C3D force platforms, the FP<k> columns of a GTK marker\n"
          "table such as rawdata.txt, or --grf FILE) are used without being asked: hip, knee\n"
          "and ankle net internal moments (N·m/kg) and powers (W/kg) over the whole gait\n"
          "cycle from a three-segment model (foot, shank, thigh; markers and forces low-pass\n"
          "filtered at the same --cutoff), stance and swing from the forces, averaged over\n"
          "the clean strides (the whole stance on one plate, that foot alone; the report\n"
          "lists the others and why); capacity and actuator demand then cover whole clean\n"
          "strides. An IK file with --grf gets its strides from the forces (the moments over\n"
          "the whole cycle need the markers).\n"
          "\n"
          "  -o, --output DIR     results directory (default gaitdyn-results)\n"
          "  --normative FILE     normative curves to compare with, in the layout of\n"
          "                       data/normative/schwartz2008.csv (docs/report.md §1); default\n"
          "                       $GAITDYN_NORMATIVE, else the installed Schwartz et al. 2008 data\n"
          "  --grf FILE           ground reaction forces for the input: OpenSim ExternalLoads\n"
          "                       .xml (with its .mot), a *_grf.mot, or a CSV (see gaitdyn inverse)\n"
          "  --map MAP.json       read every input as a gyroscope recording through this sensor\n"
          "                       map (as gaitdyn gyro --map)\n"
          "  --hs-impact          gyroscope recordings: time the heel strikes of a leg whose\n"
          "                       events come from its shank by the impact in that shank's\n"
          "                       accelerometer (as gaitdyn gyro --hs-impact: docs/gyro.md 4.2,\n"
          "                       stride time 13.6 -> 10.1 ms mean |error| on 19 real walks);\n"
          "                       a note says when no input had a shank accelerometer\n"
          "  --events-from S      gyroscope recordings, a leg with both a shank and a foot\n"
          "                       gyroscope: its events from the shank (default) or the foot\n"
          "                       (as gaitdyn gyro --events-from)\n"
          "  --toe-offs M         gyroscope recordings: what times a leg's toe-offs, auto\n"
          "                       (default), shank, knee or foot (as gaitdyn gyro --toe-offs)\n"
          "  --threads N          threads that parse a gyroscope CSV (default one per CPU, at\n"
          "                       most 4; 1: this one only); the results are the same\n"
          "  --cutoff HZ          zero-lag low-pass of the angles (and of markers and forces for\n"
          "                       the whole-cycle kinetics), 0 = off (default 6)\n"
          "  --age-group G        strength table age group: 18-25 (default), 55-65, 65+\n"
          "                       (sex, mass and height come from the model options)\n"
          "  --motor FILE.json    check the knee demand against a motor + gearbox\n"
          "  --speeds A,B,C       synth speeds, m/s (default 0.8,1.2,1.6; same as synth:A,B,C;\n"
          "                       without an INPUT it means synth)\n"
          "  --strides N          synth strides per speed (default 12; without an INPUT: synth)\n"
          "  --no-report          do not write DIR/report.html\n"
          "  -q, --quiet          no progress bar\n"
          "\n"
          "model:\n%s\n"
          "Results (docs/results.md): summary.json, timeseries.csv, cycle.csv, events.csv,\n"
          "strides.csv, actuator.csv, kinetics.csv (with forces), figures/, report.html.\n"
          "\n"
          "examples:\n"
          "  gaitdyn analyze                                  the shipped example recordings\n"
          "  gaitdyn analyze synth:1.2 -o walker              the synthetic walker at 1.2 m/s\n"
          "  gaitdyn analyze walk_ik.mot --mass 72.6 --height 1.80 -o out\n"
          "  gaitdyn analyze gait-pig.c3d -o pig          force plates: whole-cycle moments\n"
          "  gaitdyn analyze walk.trc --grf walk_grf.xml --mass 72.6 --height 1.80 -o out\n",
          gd_cli_model_help);
}

/* the recordings analysed when no input is given (data/examples/NOTICE.md) */
typedef struct exampleTrial {
  const char* name;  /* results sub-directory */
  const char* file;  /* under the examples folder */
  const char* map;   /* sensor map under the maps folder, NULL: none */
  double mass_kg;    /* body mass (the model's and the kinetics'), 0: the model options' */
  const char* what;
} exampleTrial;

static const exampleTrial examples[] = {
    {"gtk-subject7", "gtk-subject7/rawdata.txt", NULL, 67.2,
     "GaitAnalysisToolKit subject 7: treadmill walking, markers and a force plate"},
    {"gaitmap-5047", "gaitmap-5047/imu_sample.csv", "gaitmap.json", 0,
     "gaitmap subject 5047: foot IMUs, 2 x 20 m"},
};

/* path of rel in the shared folder kind ("examples" or "maps"): beside the
 * binary's prefix (<bin>/../share/gaitdyn/<kind>), the configured install
 * prefix, else the source tree (data/examples, examples/maps); 0 when none
 * is readable */
static int share_file(char* out, size_t sz, const char* kind, const char* rel) {
  char dirs[3][PATH_MAX + 64];
  int nd = 0;
  char exe[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = 0;
    char* slash = strrchr(exe, '/');
    if (slash) *slash = 0;
    snprintf(dirs[nd++], sizeof dirs[0], "%s/../%s/%s", exe, GD_SHARE_RELATIVE_DIR, kind);
  }
  snprintf(dirs[nd++], sizeof dirs[0], "%s/%s", GD_SHARE_INSTALL_DIR, kind);
  snprintf(dirs[nd++], sizeof dirs[0], "%s/%s", GD_SOURCE_DIR, !strcmp(kind, "maps") ? "examples/maps" : "data/examples");
  for (int k = 0; k < nd; k++) {
    int w = snprintf(out, sz, "%s/%s", dirs[k], rel);
    if (w > 0 && (size_t)w < sz && access(out, R_OK) == 0) return 1;
  }
  return 0;
}

/* gd_analyze on inputs[ninputs] (0: the synthetic walker) into outdir, the
 * summary lines and the report (one input or the walker); an exit code */
static int analyze_one(const gdModel* m, const char* const* inputs, size_t ninputs, const char* outdir,
                       const gdAnalyzeSettings* s, int report) {
  char err[2048] = "";
  gdAnalyzeSummary sum;
  gdStatus st = gd_analyze(m, inputs, ninputs, outdir, s, &sum, err, sizeof err);
  if (st != GD_OK) {
    fprintf(stderr, "gaitdyn analyze: %s\n", err[0] ? err : gd_status_str(st));
    return GD_EXIT_FAIL;
  }
  if (s->hs_impact && sum.hs_impact_note[0])
    fprintf(stderr, "gaitdyn analyze: note: --hs-impact had no effect on %d of %d input%s (%s)\n",
            (sum.synthetic ? 1 : sum.n_inputs) - sum.n_hs_impact_inputs, sum.synthetic ? 1 : sum.n_inputs,
            sum.synthetic || sum.n_inputs == 1 ? "" : "s", sum.hs_impact_note);
  char desc[256];
  gd_cli_model_describe(desc, sizeof desc, m);
  printf("model: %s\n", desc);
  int all_gyro = !sum.synthetic && sum.n_inputs > 0 && sum.n_gyro_inputs == sum.n_inputs;
  if (all_gyro) {
    printf("strides: left %d, right %d (gyroscope recording: events and strides, no torques)\n", sum.n_strides[0],
           sum.n_strides[1]);
    printf("results: %s/ (summary.json, events.csv, strides.csv)\n", outdir);
  } else {
    printf("strides: left %d, right %d; largest mean peak knee actuator torque %.1f N·m\n", sum.n_strides[0],
           sum.n_strides[1], sum.knee_peak_torque);
    if (sum.n_kinetics)
      printf("whole-cycle kinetics: clean force-plate strides left %d, right %d\n", sum.n_clean_strides[0],
             sum.n_clean_strides[1]);
    printf("results: %s/ (summary.json, timeseries.csv, cycle.csv, events.csv, strides.csv, actuator.csv%s)\n",
           outdir, sum.n_kinetics ? ", kinetics.csv" : "");
  }
  if (sum.n_hs_impact_inputs)
    printf("heel strikes: refined by the shank accelerometer's impact (%d of %d input%s)\n", sum.n_hs_impact_inputs,
           sum.n_inputs, sum.n_inputs == 1 ? "" : "s");
  if (report && (sum.synthetic || sum.n_inputs == 1)) {
    char html[4096];
    snprintf(html, sizeof html, "%s/report.html", outdir);
    int nfig = 0;
    st = gd_report_html(outdir, html, NULL, &nfig, err, sizeof err);
    if (st != GD_OK) {
      fprintf(stderr, "gaitdyn analyze: report: %s\n", err[0] ? err : gd_status_str(st));
      return GD_EXIT_FAIL;
    }
    printf("report: %s (%d figure%s)\n", html, nfig, nfig == 1 ? "" : "s");
  }
  return GD_EXIT_OK;
}

/* no input: the example recordings, each into outdir/<name>/; the model
 * options, when given, apply to every one, else each has its subject's mass */
static int analyze_examples(const gdModel* m, int model_given, const char* outdir, const gdAnalyzeSettings* s,
                            int report) {
  /* every file first: a missing one stops before anything is written */
  char path[sizeof examples / sizeof examples[0]][PATH_MAX + 128], map[sizeof path / sizeof path[0]][PATH_MAX + 128];
  size_t nex = sizeof examples / sizeof examples[0];
  for (size_t k = 0; k < nex; k++) {
    if (!share_file(path[k], sizeof path[k], "examples", examples[k].file) ||
        (examples[k].map && !share_file(map[k], sizeof map[k], "maps", examples[k].map))) {
      fprintf(stderr, "gaitdyn analyze: no input given and the example recording %s (or its map) is not installed "
                      "(looked in %s/examples and %s/data/examples); give an INPUT or synth\n",
              examples[k].file, GD_SHARE_INSTALL_DIR, GD_SOURCE_DIR);
      return GD_EXIT_FAIL;
    }
  }
  /* and the normative data: a malformed file leaves no results folder behind */
  const char* npath = s->normative_path ? s->normative_path : gd_normative_default_path();
  gdNormative* norm = NULL;
  char err[2048] = "";
  if (npath && gd_normative_read(npath, &norm, err, sizeof err) != GD_OK) {
    fprintf(stderr, "gaitdyn analyze: %s\n", err);
    return GD_EXIT_FAIL;
  }
  gd_normative_free(norm);
  if (mkdir(outdir, 0777) != 0 && errno != EEXIST) {
    fprintf(stderr, "gaitdyn analyze: %s: cannot create the results directory (%s)\n", outdir, strerror(errno));
    return GD_EXIT_FAIL;
  }
  for (size_t k = 0; k < nex; k++) {
    printf("example %s: %s\n  %s\n", examples[k].name, examples[k].what, path[k]);
    gdAnalyzeSettings es = *s;
    gdModel em = *m;
    if (!model_given && examples[k].mass_kg > 0) {
      char a0[] = "analyze", a1[] = "--mass", mass[32], a3[] = "--height", a4[] = "1.75";
      char* margv[] = {a0, a1, mass, a3, a4, NULL};
      int margc = 5;
      snprintf(mass, sizeof mass, "%g", examples[k].mass_kg);
      if (gd_cli_model_parse(&margc, margv, "analyze", &em)) return GD_EXIT_FAIL;
      es.subject.mass = es.body_mass_kg = examples[k].mass_kg;
    }
    if (examples[k].map) es.map_path = map[k];
    char dir[PATH_MAX + 64];
    snprintf(dir, sizeof dir, "%s/%s", outdir, examples[k].name);
    const char* in = path[k];
    int rc = analyze_one(&em, &in, 1, dir, &es, report);
    if (rc) return rc;
  }
  return GD_EXIT_OK;
}

int gd_cmd_analyze(int argc, char** argv) {
  if (gd_args_help(argc, argv)) {
    help(stdout);
    return GD_EXIT_OK;
  }

  /* the strength subject shares sex, mass and height with the model options */
  gdAnalyzeSettings s = gd_analyze_default_settings;
  for (int i = 1; i < argc; i++) {
    const char* v;
    int j = i;
    /* a bad mass or height is reported by gd_cli_model_parse below */
    if ((v = gd_args_value(argc, argv, &j, "--mass", NULL))) {
      (void)gd_args_number(v, &s.subject.mass);
      s.body_mass_kg = s.subject.mass; /* the kinetics' mass too, over the file's */
    }
    else if ((v = gd_args_value(argc, argv, &j, "--height", NULL))) (void)gd_args_number(v, &s.subject.height);
    else if ((v = gd_args_value(argc, argv, &j, "--sex", NULL)))
      s.subject.sex = (v[0] == 'f' || v[0] == 'F') ? GD_MVT_FEMALE : GD_MVT_MALE;
  }
  gdModel m;
  int argc0 = argc;
  int rc = gd_cli_model_parse(&argc, argv, "analyze", &m);
  if (rc) return rc;
  int model_given = argc != argc0;

  const char* outdir = "gaitdyn-results";
  const char* motor_path = NULL;
  int report = 1, quiet = 0, synth = 0;
  const char** inputs = calloc((size_t)argc + 1, sizeof *inputs);
  size_t ninputs = 0;
  if (!inputs) return GD_EXIT_FAIL;
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    const char* v;
    int miss = 0; /* a value option last, without its value */
    if (!strcmp(a, "-o") || !strcmp(a, "--output") || !strncmp(a, "--output=", 9)) {
      v = !strncmp(a, "--output=", 9) ? a + 9 : i + 1 < argc ? argv[++i] : NULL;
      if (!v) goto missing;
      outdir = v;
    } else if ((v = gd_args_value(argc, argv, &i, "--grf", &miss))) {
      s.grf_path = v;
    } else if ((v = gd_args_value(argc, argv, &i, "--map", &miss))) {
      s.map_path = v;
    } else if ((v = gd_args_value(argc, argv, &i, "--normative", &miss))) {
      s.normative_path = v;
    } else if ((v = gd_args_value(argc, argv, &i, "--cutoff", &miss))) {
      if (!gd_args_real(v, 0, INFINITY, GD_ARGS_CLOSED, &s.trial.cutoff_hz)) {
        free(inputs);
        return gd_args_usage("gaitdyn analyze: --cutoff '%s': expected a cut-off in Hz >= 0\n", v);
      }
    } else if ((v = gd_args_value(argc, argv, &i, "--age-group", &miss))) {
      if (gd_mvt_age_parse(v, &s.subject.age) != GD_OK) {
        fprintf(stderr, "gaitdyn analyze: --age-group '%s': expected 18-25, 55-65 or 65+\n", v);
        free(inputs);
        return GD_EXIT_USAGE;
      }
    } else if ((v = gd_args_value(argc, argv, &i, "--motor", &miss))) {
      motor_path = v;
    } else if ((v = gd_args_value(argc, argv, &i, "--speeds", &miss)) ||
               (!strncmp(a, "synth:", 6) && (v = a + 6))) {
      size_t n;
      synth |= a[0] != '-' ? 1 : 2; /* 2: a walker option without synth */
      if (!gd_args_reals(v, 0.2, 3.0, GD_ARGS_OPEN_LO | GD_ARGS_OPEN_HI, s.speeds, GD_ANALYZE_MAX_SPEEDS,
                         &n)) {
        free(inputs);
        return gd_args_usage("gaitdyn analyze: %s '%s': expected up to %d speeds in m/s between 0.2 and 3, comma separated\n",
                             a[0] == '-' ? "--speeds" : "synth:", v, GD_ANALYZE_MAX_SPEEDS);
      }
      s.n_speeds = (int)n;
      if (!s.n_speeds) goto missing;
    } else if (!strcmp(a, "synth")) {
      synth |= 1;
    } else if ((v = gd_args_value(argc, argv, &i, "--strides", &miss))) {
      long n;
      if (!gd_args_whole(v, 2, 1000, &n)) {
        free(inputs);
        return gd_args_usage("gaitdyn analyze: --strides '%s': expected a whole number from 2 to 1000\n", v);
      }
      s.n_strides = (int)n;
      synth |= 2;
    } else if (!strcmp(a, "--hs-impact")) {
      s.hs_impact = 1;
    } else if ((v = gd_args_value(argc, argv, &i, "--events-from", &miss))) {
      if (strcmp(v, "shank") && strcmp(v, "foot")) {
        free(inputs);
        return gd_args_usage("gaitdyn analyze: --events-from '%s': expected shank or foot\n", v);
      }
      s.events_from = strcmp(v, "foot") ? GD_SHANK : GD_FOOT;
    } else if ((v = gd_args_value(argc, argv, &i, "--toe-offs", &miss))) {
      if ((s.toe_offs = gd_gait_toe_offs_parse(v)) < 0) {
        free(inputs);
        return gd_args_usage("gaitdyn analyze: --toe-offs '%s': expected auto, shank, knee or foot\n", v);
      }
    } else if ((v = gd_args_value(argc, argv, &i, "--threads", &miss))) {
      long n;
      if (!gd_args_whole(v, 1, 64, &n)) {
        free(inputs);
        return gd_args_usage("gaitdyn analyze: --threads '%s': expected a whole number from 1 to 64\n", v);
      }
      s.threads = (int)n;
    } else if (!strcmp(a, "--no-report")) {
      report = 0;
    } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
      quiet = 1;
    } else if (miss) {
      fprintf(stderr, "gaitdyn analyze: %s needs a value (try gaitdyn analyze --help)\n", a);
      free(inputs);
      return GD_EXIT_USAGE;
    } else if (a[0] == '-' && a[1]) {
      fprintf(stderr, "gaitdyn analyze: unknown option '%s' (try gaitdyn analyze --help)\n", a);
      free(inputs);
      return GD_EXIT_USAGE;
    } else {
      inputs[ninputs++] = a;
    }
  }
  if ((synth & 1) && ninputs) {
    free(inputs);
    return gd_args_usage("gaitdyn analyze: synth is the built-in walker: give it alone, without recorded inputs\n");
  }
  if (ninputs) synth = 0; /* --speeds/--strides do nothing to recordings */

  /* the motor to check against */
  gdMotor motor;
  char err[2048] = "";
  if (motor_path) {
    if (gd_motor_json_load(&motor, motor_path, err, sizeof err) != GD_OK) {
      fprintf(stderr, "gaitdyn analyze: %s\n", err);
      free(inputs);
      return GD_EXIT_FAIL;
    }
    s.motor = &motor;
  }
  if (gd_cli_progress_wanted(quiet)) s.progress = gd_cli_progress_bar;

  if (synth) {
    printf("gaitdyn analyze: the built-in synthetic walking trial\n");
    rc = analyze_one(&m, NULL, 0, outdir, &s, report);
  } else if (ninputs) {
    rc = analyze_one(&m, inputs, ninputs, outdir, &s, report);
  } else {
    printf("gaitdyn analyze: no input given: analysing the example recordings shipped with gaitdyn\n");
    rc = analyze_examples(&m, model_given, outdir, &s, report);
  }
  free(inputs);
  return rc;

missing:
  fprintf(stderr, "gaitdyn analyze: an option needs a value (try gaitdyn analyze --help)\n");
  free(inputs);
  return GD_EXIT_USAGE;
}
