/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn gyro: gait events, temporal and spatial parameters from thigh and
 * shank gyroscopes (CSV or OpenSim .sto in; strides, events and a summary out). A thin
 * client of gait.h (reading the recording, pipeline), spatial.h (stride
 * length) and io.h (atomic output). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cli.h"
#include "gaitdyn/app/gait_summary.h"
#include "gaitdyn/gyro/events.h"
#include "gaitdyn/gyro/gait_params.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_acc.h"
#include "gaitdyn/gyro/gait_map.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/gyro/imu.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/gyro/spatial.h"
#include "gaitdyn/gyro/temporal.h"
#include "gaitdyn/gyro/zupt.h"
#include "progress.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define CMD "gaitdyn gyro"
#define MAX_GAP_S 0.1 /* s, longest NaN run that is interpolated */

static const char* side_name[2] = {"left", "right"};
static const char* seg_name[GD_NSEG] = {"thigh", "shank", "foot"};

static void help(FILE* f) {
  fprintf(f,
          "usage: gaitdyn gyro IN.csv -o STRIDES.csv [--events EVENTS.csv] [--json SUMMARY.json]\n"
          "                    [--thigh-length M --shank-length M | --height M]\n"
          "                    [--axis x|y|z [--flip]] [--rate HZ] [--map MAP.json] [--hs-impact]\n"
          "                    [--events-from shank|foot] [--toe-offs auto|shank|knee|foot]\n"
          "                    [--threads N] [-q]\n"
          "       gaitdyn gyro --map XSENS.json DIR|FILE... -o STRIDES.csv [options]\n\n"
          "Gait events (heel strike HS, toe-off TO, mid-swing MS), temporal parameters and\n"
          "stride length/velocity from shank (and thigh) gyroscopes of one or both legs;\n"
          "events also from foot gyroscopes (on the shoe or instep).\n"
          "IN is a CSV, or an OpenSim/OpenSense .sto (or .mot) of IMU angular velocities.\n\n"
          "input columns (CSV, units in the names):\n"
          "  time_s                                  sample times, s (uneven: resampled);\n"
          "                                          or give --rate HZ for evenly spaced rows\n"
          "  {left,right}_{thigh,shank,foot}_gyr_{x,y,z}_{dps|rad_s}\n"
          "                                          angular rate, deg/s or rad/s; one or both\n"
          "                                          legs; a shank or a foot required; thigh and\n"
          "                                          shank give stride length; 1-3 axes per sensor\n"
          "                                          (a leg with a foot and no shank: events from\n"
          "                                          the foot, docs/gyro.md 3.2; with both: see\n"
          "                                          --events-from)\n"
          "  {left,right}_{thigh,shank,foot}_acc_{x,y,z}_m_s2   a 3-axis foot accelerometer gives\n"
          "                                          the stride length of a leg without a thigh\n"
          "                                          (zero-velocity updates); a shank one times the\n"
          "                                          heel strikes with --hs-impact; others are unused\n"
          "  NaN runs up to %.1f s are interpolated; longer ones are an error.\n\n"
          "input as OpenSim .sto (.mot):\n"
          "  DataType=Vec3 (OpenSense IMU angular velocities, e.g. <base>_angular_velocity.sto):\n"
          "    time, then one x,y,z cell per IMU, rad/s; IMUs femur_r|l_imu -> thigh,\n"
          "    tibia_r|l_imu -> shank, calcn_r|l_imu -> foot (also thigh_*, shank_*, foot_*,\n"
          "    right_*/left_*, with or without _imu, any case); other IMUs are ignored\n"
          "    (noted on stderr)\n"
          "  scalar columns: time, then the CSV column names above\n"
          "  DataType=Quaternion (orientations) and accelerations files are refused.\n\n",
          MAX_GAP_S);
  fprintf(f,
          "options:\n"
          "  -o, --output FILE     strides, one row per stride (required)\n"
          "  --events FILE         events: time_s, side, event (HS/TO/MS)\n"
          "  --json FILE           summary as JSON (also printed as a table on stdout)\n"
          "  --thigh-length M      hip-to-knee length, m   } for stride length and velocity\n"
          "  --shank-length M      knee-to-ankle length, m }\n"
          "  --height M            body height, m: thigh 0.245 H, shank 0.246 H (Winter 2009)\n"
          "  --axis x|y|z          sagittal axis of every sensor (default: detected, see docs/gyro.md)\n"
          "  --flip                with --axis: the axis points the other way (shank mid-swing < 0)\n"
          "  --rate HZ             sample rate when there is no time_s column (or resample to it)\n"
          "  --map MAP.json        read a CSV with its own column names, scales and units: the map\n"
          "                        names each sensor's columns (docs/gyro.md §4; examples/maps/);\n"
          "                        with \"format\": \"xsens\", Xsens MT Manager exports, one file per\n"
          "                        sensor (a directory of them, or the files), each sensor found by\n"
          "                        its \"file\" or \"device_id\", aligned on SampleTimeFine or\n"
          "                        PacketCounter (examples/maps/xsens.json)\n"
          "  --hs-impact           time each heel strike of a leg whose events come from its\n"
          "                        shank by the impact in that shank's accelerometer: the peak\n"
          "                        of |acc| within -30..+60 ms of the gyroscope's heel strike,\n"
          "                        less the leg's median lag of those peaks (docs/gyro.md 4.2;\n"
          "                        on 19 real walks against the heel pressure: stride time\n"
          "                        13.6 -> 10.1 ms, heel strike 19.5 -> 18.9 ms mean |error|).\n"
          "                        Off by default: shown on young walkers only. Legs whose events\n"
          "                        come from a foot gyroscope or that have no shank accelerometer\n"
          "                        are unchanged (a note on stderr says so when no leg is)\n"
          "  --events-from S       a leg with both a shank and a foot gyroscope: its events from\n"
          "                        the shank (default) or the foot (foot rules). On 19 real walks\n"
          "                        with both, against the heel and toe pressure (docs/gyro.md 4.2):\n"
          "                        heel strike 20.3 ms mean |error| from the shank (with the thigh),\n"
          "                        71.5 ms and 6 missed / 5 extra from the foot. A leg with only one\n"
          "                        of them uses that one\n"
          "  --toe-offs M          what times the toe-offs of a leg whose events come from its\n"
          "                        shank: auto (default) the knee's flexion-rate peak with a thigh,\n"
          "                        the foot's toe-off with a foot, their mean with both; shank: the\n"
          "                        shank's pre-swing valley; knee: the knee's where there is a\n"
          "                        thigh; foot: the foot's where there is a foot (else the valley).\n"
          "                        Against the 30 %% toe-pressure release on 19 real walks\n"
          "                        (docs/gyro.md 4.2), bias / SD: valley -18.9 / 35.0 ms, knee\n"
          "                        +5.4 / 22.5, foot +6.3 / 25.4, mean of both +6.5 / 20.0\n"
          "  --threads N           threads that parse a CSV (default: one per CPU, at most 4;\n"
          "                        1: this one only); the results are the same\n"
          "  -q, --quiet           no progress bar (drawn on stderr, when it is a terminal,\n"
          "                        while a CSV is read: 24 h at 100 Hz take about 3 s on 2 CPUs)\n\n"
          "output columns (STRIDES.csv):\n"
          "  side, hs_s, to_s, next_hs_s, stride_time_s, stance_s, swing_s, stance_pct, swing_pct,\n"
          "  cadence_steps_min, step_time_s, double_support_s, double_support_pct, stride_length_m,\n"
          "  velocity_m_s, thigh_rot_swing_deg, shank_rot_swing_deg, bout, turn, terminal\n"
          "  (NaN where a value is not defined: step/double support need both legs, stride\n"
          "  length needs the thigh and segment lengths; terminal = 1: into or out of\n"
          "  standing; turn and terminal strides are left out of the means)\n\n"
          "example:\n"
          "  gaitdyn gyro walk.csv -o strides.csv --events events.csv --json summary.json --height 1.75\n");
}

/* ------------------------------------------------------------------------ */
/* outputs */

static int write_strides(const char* path, const gdGaitResult* r, const gdSpatial* sp) {
  char err[512];
  gdAtomicFile* a = NULL;
  if (gd_atomic_open(&a, path, err, sizeof err) != GD_OK) {
    fprintf(stderr, "%s: %s\n", CMD, err);
    return 1;
  }
  FILE* f = gd_atomic_stream(a);
  fprintf(f, "side,hs_s,to_s,next_hs_s,stride_time_s,stance_s,swing_s,stance_pct,swing_pct,"
             "cadence_steps_min,step_time_s,double_support_s,double_support_pct,stride_length_m,"
             "velocity_m_s,thigh_rot_swing_deg,shank_rot_swing_deg,bout,turn,terminal\n");
  for (size_t j = 0; j < r->nst; j++) {
    const gdStride* s = &r->st[j];
    const gdTemporal* t = &r->tp[j];
    double sl = sp ? sp[j].stride_length : NAN, v = sp ? sp[j].velocity : NAN;
    double trs = sp ? sp[j].thigh_rot_swing * 180 / M_PI : NAN;
    double srs = sp ? sp[j].shank_rot_swing * 180 / M_PI : NAN;
    fprintf(f, "%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.2f,%.2f,%.4f,%.4f,%.2f,%.4f,%.4f,%.2f,%.2f,%d,%d,%d\n",
            side_name[s->side], s->hs_time, s->to_time, s->next_hs_time, t->stride_time, t->stance,
            t->swing, t->stance_pct, t->swing_pct, t->cadence, t->step_time, t->double_support,
            t->double_support_pct, sl, v, trs, srs, s->bout, (s->flags & GD_STRIDE_TURN) ? 1 : 0,
            (s->flags & GD_STRIDE_TERMINAL) ? 1 : 0);
  }
  if (gd_atomic_commit(a, err, sizeof err) != GD_OK) {
    fprintf(stderr, "%s: %s\n", CMD, err);
    return 1;
  }
  return 0;
}

static int write_events(const char* path, const gdGaitResult* r) {
  char err[512];
  gdAtomicFile* a = NULL;
  if (gd_atomic_open(&a, path, err, sizeof err) != GD_OK) {
    fprintf(stderr, "%s: %s\n", CMD, err);
    return 1;
  }
  FILE* f = gd_atomic_stream(a);
  fprintf(f, "time_s,side,event\n");
  for (size_t j = 0; j < r->nev; j++)
    fprintf(f, "%.4f,%s,%s\n", r->ev[j].time, side_name[r->ev[j].side], gd_events_type_str(r->ev[j].type));
  if (gd_atomic_commit(a, err, sizeof err) != GD_OK) {
    fprintf(stderr, "%s: %s\n", CMD, err);
    return 1;
  }
  return 0;
}

static void print_summary(const gdGaitResult* r, const gdSpatial* sp, const char* sl_note) {
  printf("sensors:\n");
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      const gdGaitSensor* S = &r->sensor[s][g];
      if (!S->present || !r->w[s][g]) continue;
      printf("  %-5s %-5s axis (%+.3f %+.3f %+.3f) by %s, sign by %s, bias (%+.2f %+.2f %+.2f) deg/s by %s\n",
             side_name[s], seg_name[g], S->axis.axis[0], S->axis.axis[1], S->axis.axis[2],
             gd_imu_axis_method_str(S->axis.method), gd_imu_sign_method_str(S->axis.sign_method),
             S->bias[0] * 180 / M_PI, S->bias[1] * 180 / M_PI, S->bias[2] * 180 / M_PI,
             gd_imu_bias_method_str(S->bias_method));
    }
  for (int s = 0; s < 2; s++)
    if (r->event_segment[s] == GD_FOOT) printf("  %-5s events from the foot (foot rules)\n", side_name[s]);
    else if (r->sensor[s][GD_FOOT].present)
      printf("  %-5s events from the shank, not the foot; toe-offs at %s\n", side_name[s],
             gd_gait_toe_off_marker_str(r->toe_off_marker[s]));
  printf("strides: %zu (bouts %d, turn strides %zu, terminal strides %zu, still %.1f s)\n", r->nst, r->nbout,
         r->n_turn, r->n_terminal, r->still_s);
  if (sl_note) printf("stride length: %s\n", sl_note);
  printf("%-20s %-6s %10s %10s %8s %5s\n", "parameter", "side", "mean", "SD", "CV_%", "n");
  for (int p = 0; p < GD_GAIT_NPARAM; p++) {
    double mean[2] = {NAN, NAN};
    for (int s = 0; s < 2; s++) {
      gdStat st;
      if (gd_gait_param_stat(&st, r, sp, p, s) != GD_OK || st.n == 0) continue;
      mean[s] = st.mean;
      printf("%-20s %-6s %10.4f %10.4f %8.2f %5zu\n", gd_gait_param_name(p), side_name[s], st.mean, st.sd,
             st.cv, st.n);
    }
    double asym = gd_temporal_asymmetry(mean[0], mean[1]);
    if (isfinite(asym)) printf("%-20s %-6s %10.2f %%\n", gd_gait_param_name(p), "asym", asym);
  }
}

/* ------------------------------------------------------------------------ */

int gd_cmd_gyro(int argc, char** argv) {
  const char *in = NULL, *out = NULL, *evout = NULL, *jsout = NULL, *mapin = NULL;
  const char* ins[GD_MAP_MAX_SENSORS + 1]; /* the inputs: one file, or an Xsens map's exports */
  size_t nin = 0;
  double lt = NAN, ls = NAN, height = NAN, rate = NAN;
  int axis = -1, flip = 0, quiet = 0, hs_impact = 0;
  gdGaitSettings gs = gd_gait_default_settings;
  long threads = 0;

  /* arguments */
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
#define NEED_VALUE()                                                  \
  do {                                                                \
    if (!v) {                                                         \
      fprintf(stderr, "%s: %s needs a value (try --help)\n", CMD, a); \
      return GD_EXIT_USAGE;                                           \
    }                                                                 \
    i++;                                                              \
  } while (0)
#define NEED_NUMBER(dst, what)                                                           \
  do {                                                                                   \
    NEED_VALUE();                                                                        \
    if (!gd_args_real(v, 0, INFINITY, GD_ARGS_OPEN_LO, &(dst)))                          \
      return gd_args_usage("%s: %s: expected a positive number (%s), got '%s'\n", CMD, a, what, v); \
  } while (0)
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      help(stdout);
      return GD_EXIT_OK;
    } else if (!strcmp(a, "-o") || !strcmp(a, "--output")) {
      NEED_VALUE();
      out = v;
    } else if (!strcmp(a, "--events")) {
      NEED_VALUE();
      evout = v;
    } else if (!strcmp(a, "--json")) {
      NEED_VALUE();
      jsout = v;
    } else if (!strcmp(a, "--thigh-length")) {
      NEED_NUMBER(lt, "m");
    } else if (!strcmp(a, "--shank-length")) {
      NEED_NUMBER(ls, "m");
    } else if (!strcmp(a, "--height")) {
      NEED_NUMBER(height, "m");
    } else if (!strcmp(a, "--map")) {
      NEED_VALUE();
      mapin = v;
    } else if (!strcmp(a, "--rate")) {
      NEED_NUMBER(rate, "Hz");
    } else if (!strcmp(a, "--axis")) {
      NEED_VALUE();
      if (strlen(v) != 1 || v[0] < 'x' || v[0] > 'z') {
        fprintf(stderr, "%s: --axis: expected x, y or z, got '%s'\n", CMD, v);
        return GD_EXIT_USAGE;
      }
      axis = v[0] - 'x';
    } else if (!strcmp(a, "--flip")) {
      flip = 1;
    } else if (!strcmp(a, "--threads")) {
      NEED_VALUE();
      if (!gd_args_whole(v, 1, 64, &threads))
        return gd_args_usage("%s: --threads: expected a whole number from 1 to 64, got '%s'\n", CMD, v);
    } else if (!strcmp(a, "--hs-impact")) {
      hs_impact = 1;
    } else if (!strcmp(a, "--events-from")) {
      NEED_VALUE();
      if (strcmp(v, "shank") && strcmp(v, "foot"))
        return gd_args_usage("%s: --events-from: expected shank or foot, got '%s'\n", CMD, v);
      gs.events_from = strcmp(v, "foot") ? GD_SHANK : GD_FOOT;
    } else if (!strcmp(a, "--toe-offs")) {
      NEED_VALUE();
      if (gd_gait_set_toe_offs(&gs, gd_gait_toe_offs_parse(v)) != GD_OK)
        return gd_args_usage("%s: --toe-offs: expected auto, shank, knee or foot, got '%s'\n", CMD, v);
    } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
      quiet = 1;
    } else if (a[0] == '-' && a[1]) {
      fprintf(stderr, "%s: unknown option '%s' (try --help)\n", CMD, a);
      return GD_EXIT_USAGE;
    } else if (nin <= GD_MAP_MAX_SENSORS) {
      ins[nin++] = a;
      in = ins[0];
    } else {
      fprintf(stderr, "%s: more than %d input files\n", CMD, GD_MAP_MAX_SENSORS + 1);
      return GD_EXIT_USAGE;
    }
  }
  if (!in || !out) {
    fprintf(stderr, "%s: need an input file and -o STRIDES.csv (try --help)\n", CMD);
    return GD_EXIT_USAGE;
  }
  if (flip && axis < 0) {
    fprintf(stderr, "%s: --flip needs --axis\n", CMD);
    return GD_EXIT_USAGE;
  }
  if (isfinite(height) && (isfinite(lt) || isfinite(ls))) {
    fprintf(stderr, "%s: give either --height or --thigh-length/--shank-length, not both\n", CMD);
    return GD_EXIT_USAGE;
  }
  if (isfinite(lt) != isfinite(ls)) {
    fprintf(stderr, "%s: --thigh-length and --shank-length go together\n", CMD);
    return GD_EXIT_USAGE;
  }
  if (isfinite(height)) lt = 0.245 * height, ls = 0.246 * height;

  /* the recording (gait.h: columns, units, gaps, time base, resampling) */
  char err[1024] = "";
  gdGaitReadOptions ro = gd_gait_read_default_options;
  ro.rate_hz = isfinite(rate) ? rate : 0.0;
  ro.axis = axis;
  ro.flip = flip;
  ro.max_gap_s = MAX_GAP_S;
  ro.threads = (int)threads;
  if (gd_cli_progress_wanted(quiet)) ro.progress = gd_cli_progress_bar;
  gdGaitRecording rec;
  gdSensorMap map;
  gdStatus st = mapin ? gd_gait_map_read(mapin, &map, err, sizeof err) : GD_OK;
  if (st == GD_OK && nin > 1 && (!mapin || map.format != GD_MAP_FORMAT_XSENS)) {
    fprintf(stderr, "%s: more than one input file ('%s', '%s'; several are for an Xsens map)\n", CMD, ins[0], ins[1]);
    return GD_EXIT_USAGE;
  }
  /* a plain CSV without --hs-impact: read and analysed in one (a long one in little memory, gait_read.h) */
  gdGaitResult r;
  memset(&r, 0, sizeof r);
  int together = !mapin && !hs_impact && gd_io_format_from_path(in) != GD_FORMAT_MOT, analysed = 0;
  gdStatus done = GD_OK;
  if (st == GD_OK && together) st = gd_gait_read_analyze_csv(&r, &rec, in, NULL, &ro, &gs, &analysed, err, sizeof err);
  else if (st == GD_OK)
    st = mapin ? gd_gait_read_map(&rec, ins, nin, &map, &ro, err, sizeof err) : gd_gait_read(&rec, in, &ro, err, sizeof err);
  if (analysed) done = st, st = GD_OK;
  if (st != GD_OK) {
    fprintf(stderr, "%s: %s\n", CMD, err[0] ? err : gd_status_str(st));
    return st == GD_ERR_ARG ? GD_EXIT_USAGE : GD_EXIT_FAIL;
  }
  if (rec.note[0]) fprintf(stderr, "%s: %s: note: %s\n", CMD, in, rec.note);
  int rc = GD_EXIT_FAIL;
  int resampled = rec.resampled;
  const gdGaitInput* gi = &rec.in;
  gdSpatial* sp = NULL;

  /* the pipeline; with --hs-impact the shank accelerometers time the heel strikes */
  gdGaitAcc acc;
  gd_gait_acc_of_recording(&acc, &rec);
  st = analysed ? done : gd_gait_analyze_acc(&r, gi, hs_impact ? &acc : NULL, &gs);
  if (st == GD_ERR_NODATA) {
    fprintf(stderr,
            "%s: %s: no walking found: no mid-swing peak of the shank or foot rate above 25 deg/s "
            "(standing still, or the sensor is not on the shank or foot?)\n",
            CMD, in);
    goto done;
  }
  if (st != GD_OK) {
    fprintf(stderr, "%s: %s: gait analysis failed: %s\n", CMD, in, gd_status_str(st));
    goto done;
  }
  if (r.nst == 0) {
    fprintf(stderr, "%s: %s: no walking found: %zu events but no complete stride (HS, TO, MS, next HS)\n",
            CMD, in, r.nev);
    goto done;
  }

  unsigned impact_legs = 0;
  if (hs_impact) {
    char why[256];
    impact_legs = gd_gait_hs_impact_legs(&r, &acc, why, sizeof why);
    if (!impact_legs) fprintf(stderr, "%s: %s: note: --hs-impact had no effect (%s)\n", CMD, in, why);
  }

  /* stride length and velocity (spatial.h) */
  const char* sl_note = NULL;
  int any_thigh = gi->naxes[0][0] || gi->naxes[1][0];
  if (!isfinite(lt)) sl_note = "not computed: give --height or --thigh-length/--shank-length";
  else if (!any_thigh) sl_note = "not computed: no thigh gyroscope";
  else {
    gdSpatialInput si;
    memset(&si, 0, sizeof si);
    for (int s = 0; s < 2; s++) {
      si.thigh_rate[s] = r.w[s][0];
      si.shank_rate[s] = r.w[s][1];
      si.thigh_length[s] = lt, si.shank_length[s] = ls;
    }
    si.n = r.n, si.t0 = r.t0, si.rate_hz = r.rate_hz;
    sp = calloc(r.nst + 1, sizeof *sp);
    if (!sp) goto done;
    /* human recordings: the foot roll-over rocker (spatial.h) */
    st = gd_spatial_compute(sp, r.st, r.nst, &si, &gd_spatial_human_settings);
    if (st != GD_OK) {
      fprintf(stderr, "%s: %s: stride length failed: %s\n", CMD, in, gd_status_str(st));
      goto done;
    }
  }

  /* legs with a 3-axis foot gyroscope and accelerometer but no thigh and
   * shank pair: stride length from the foot IMU by zero-velocity updates
   * (zupt.h) */
  size_t nzupt = 0;
  if (!sp) {
    sp = calloc(r.nst + 1, sizeof *sp);
    if (!sp) goto done;
    gd_spatial_init(sp, r.st, r.nst);
  }
  st = gd_zupt_gait(sp, &nzupt, &r, &rec, NULL);
  if (st != GD_OK) {
    fprintf(stderr, "%s: %s: foot stride length failed: %s\n", CMD, in, gd_status_str(st));
    goto done;
  }
  if (nzupt && (!r.w[0][GD_THIGH] && !r.w[1][GD_THIGH]))
    sl_note = NULL; /* every measured leg is a foot: its lengths are there */
  if (nzupt) printf("stride length of the legs without a thigh: foot IMU, zero-velocity updates (%zu strides)\n", nzupt);

  /* outputs: strides, events, JSON, summary */
  if (write_strides(out, &r, sp)) goto done;
  if (evout && write_events(evout, &r)) goto done;
  err[0] = 0;
  if (jsout && gd_gait_summary_write(jsout, in, rec.note, &r, sp, sl_note, resampled, err, sizeof err) != GD_OK) {
    fprintf(stderr, "%s: %s\n", CMD, err[0] ? err : "out of memory");
    goto done;
  }
  if (impact_legs)
    printf("heel strikes: refined by the shank accelerometer's impact (%s)\n",
           impact_legs == 3 ? "left and right" : side_name[impact_legs == 2]);
  print_summary(&r, sp, sl_note);
  rc = GD_EXIT_OK;

done:
  free(sp);
  gd_gait_free(&r);
  gd_gait_recording_free(&rec);
  return rc;
}
