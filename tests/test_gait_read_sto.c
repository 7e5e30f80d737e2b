/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gd_gait_read_sto: OpenSim/OpenSense .sto gyroscope recordings.
 *
 * - The synthetic walker's 3-axis gyroscopes (arbitrary mounts, out-of-plane
 *   wobble) written by this test as a CSV (deg/s) and as an OpenSense IMU
 *   angular-velocity .sto (DataType=Vec3, rad/s, with a pelvis IMU the reader
 *   must ignore) holding the same numbers: the two readings agree bit for bit,
 *   so the events and stride lengths of the pipeline are identical; the stride
 *   length matches the walker's exact one.
 * - A scalar .sto with the CSV column names equals the CSV reading.
 * - IMU names (femur/tibia/thigh/shank, r/l/right/left, with or without _imu,
 *   any case) and their values; inDegrees=yes; a DataRate the time stamps
 *   contradict is noted.
 * - Refusals, each naming the file and the line (and column): Quaternion and
 *   other DataTypes, an accelerations file, a malformed triple, a long NaN run,
 *   time going back, no shank IMU, an IMU given twice, a truncated file, an
 *   empty file; the header probe and the dispatch by extension. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/gyro/spatial.h"
#include "gaitdyn/gyro/synth.h"
#include "test.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static char path_buf[2048];

static const char* tmp_path(const char* name) {
  snprintf(path_buf, sizeof path_buf, "%s/%s", GD_TEST_TMPDIR, name);
  return path_buf;
}

/* write text to GD_TEST_TMPDIR/name; returns the path */
static const char* put(const char* name, const char* text) {
  FILE* f = fopen(tmp_path(name), "w");
  if (!f) return path_buf;
  fputs(text, f);
  fclose(f);
  return path_buf;
}

/* ------------------------------------------------------------------------ */
/* the walker through CSV and .sto */

/* the pipeline and the stride lengths of a recording */
static int run(const gdGaitRecording* rec, const gdSynthTrial* tr, gdGaitResult* r, gdSpatial* sp, size_t cap) {
  memset(r, 0, sizeof *r);
  if (gd_gait_analyze(r, &rec->in, NULL) != GD_OK || r->nst > cap) return 0;
  gdSpatialInput si;
  memset(&si, 0, sizeof si);
  for (int s = 0; s < 2; s++) {
    si.thigh_rate[s] = r->w[s][GD_THIGH];
    si.shank_rate[s] = r->w[s][GD_SHANK];
    si.thigh_length[s] = tr->thigh_length;
    si.shank_length[s] = tr->shank_length;
  }
  si.n = r->n, si.t0 = r->t0, si.rate_hz = r->rate_hz;
  return gd_spatial_compute(sp, r->st, r->nst, &si, NULL) == GD_OK;
}

static void test_walker(void) {
  gdSynthSettings ss = gd_synth_default_settings;
  ss.n_strides = 12;
  ss.mount_thigh[0] = 0.9, ss.mount_thigh[1] = -1.7, ss.mount_thigh[2] = 0.4;
  ss.mount_shank[0] = -2.1, ss.mount_shank[1] = 0.6, ss.mount_shank[2] = 1.2;
  ss.out_of_plane = 0.3;
  gdSynthTrial tr;
  GD_CHECK(gd_synth_walk(&tr, &ss) == GD_OK);

  /* the CSV (deg/s, 6 decimals) and the .sto with the very numbers the CSV
   * reader makes of it: strtod of the CSV text times pi/180, printed with 17
   * digits (exact round trip) */
  static const char* const seg_csv[4] = {"left_thigh", "left_shank", "right_thigh", "right_shank"};
  static const char* const imu[4] = {"femur_l_imu", "tibia_l_imu", "femur_r_imu", "tibia_r_imu"};
  char csv_path[2048], sto_path[2048];
  snprintf(csv_path, sizeof csv_path, "%s", tmp_path("walker3.csv"));
  snprintf(sto_path, sizeof sto_path, "%s", tmp_path("walker3_angular_velocity.sto"));
  FILE* fc = fopen(csv_path, "w");
  FILE* fs = fopen(sto_path, "w");
  GD_CHECK(fc && fs);
  if (!fc || !fs) return;
  fputs("time_s", fc);
  for (int k = 0; k < 4; k++)
    fprintf(fc, ",%s_gyr_x_dps,%s_gyr_y_dps,%s_gyr_z_dps", seg_csv[k], seg_csv[k], seg_csv[k]);
  fputc('\n', fc);
  /* the OpenSim 4.x header (DelimFileAdapter::extendWrite), labels tab separated */
  fprintf(fs, "DataRate=%.6f\nDataType=Vec3\nversion=3\nOpenSimVersion=4.5\nendheader\ntime\tpelvis_imu", tr.rate_hz);
  for (int k = 0; k < 4; k++) fprintf(fs, "\t%s", imu[k]);
  fputc('\n', fs);
  double k_deg = 180.0 / M_PI;
  for (size_t i = 0; i < tr.n; i++) {
    fprintf(fc, "%.4f", tr.t[i]);
    fprintf(fs, "%.4f\t0.1,-0.2,0.3", tr.t[i]);
    for (int k = 0; k < 4; k++) {
      const gdSynthSegment* S = k % 2 ? &tr.leg[k / 2].shank : &tr.leg[k / 2].thigh;
      fputc('\t', fs);
      for (int c = 0; c < 3; c++) {
        char txt[64];
        snprintf(txt, sizeof txt, "%.6f", k_deg * S->gyro3[3 * i + (size_t)c]);
        fprintf(fc, ",%s", txt);
        fprintf(fs, "%s%.17g", c ? "," : "", strtod(txt, NULL) * (M_PI / 180.0));
      }
    }
    fputc('\n', fc);
    fputc('\n', fs);
  }
  fclose(fc);
  fclose(fs);

  gdGaitRecording a, b;
  char err[512] = "";
  GD_CHECK(gd_gait_read_csv(&a, csv_path, NULL, err, sizeof err) == GD_OK);
  GD_CHECK_MSG(gd_gait_read_sto(&b, sto_path, NULL, err, sizeof err) == GD_OK, "%s", err);
  GD_CHECK(a.in.n == tr.n && b.in.n == a.in.n && b.rows == a.rows);
  GD_CHECK(b.in.rate_hz == a.in.rate_hz && b.in.t0 == a.in.t0 && !b.resampled);
  GD_CHECK_MSG(strstr(b.note, "ignored 1 IMU column on no thigh, shank or foot: pelvis_imu") != NULL, "%s", b.note);
  GD_CHECK(a.note[0] == 0);
  size_t diff = 0;
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < 2; g++) {
      GD_CHECK(a.gyro[s][g] && b.gyro[s][g] && b.in.naxes[s][g] == 3);
      if (a.gyro[s][g] && b.gyro[s][g])
        for (size_t i = 0; i < 3 * a.in.n; i++) diff += a.gyro[s][g][i] != b.gyro[s][g][i];
    }
  GD_CHECK_MSG(diff == 0, "%zu samples differ between the CSV and the .sto reading", diff);

  /* the same events and stride lengths */
  gdGaitResult ra, rb;
  gdSpatial spa[64], spb[64];
  GD_CHECK(run(&a, &tr, &ra, spa, 64) && run(&b, &tr, &rb, spb, 64));
  GD_CHECK(ra.nev == rb.nev && ra.nst == rb.nst && ra.nst >= 20);
  size_t evdiff = 0, sldiff = 0, m = 0;
  double sum = 0;
  for (size_t j = 0; j < ra.nev && j < rb.nev; j++)
    evdiff += ra.ev[j].time != rb.ev[j].time || ra.ev[j].type != rb.ev[j].type || ra.ev[j].side != rb.ev[j].side;
  for (size_t j = 0; j < ra.nst && j < rb.nst; j++) {
    int fa = isfinite(spa[j].stride_length), fb = isfinite(spb[j].stride_length);
    sldiff += fa != fb || (fa && spa[j].stride_length != spb[j].stride_length);
    if (fb) sum += spb[j].stride_length, m++;
  }
  GD_CHECK_MSG(evdiff == 0, "%zu events differ", evdiff);
  GD_CHECK_MSG(sldiff == 0, "%zu stride lengths differ", sldiff);
  /* and they are the walker's: its exact S = v T */
  double rel = m ? fabs(sum / (double)m - tr.stride_length) / tr.stride_length : 1;
  printf("walker via .sto: %zu events, %zu strides, mean stride length %.4f m, truth %.4f m (%.2f %%)\n", rb.nev,
         m, m ? sum / (double)m : NAN, tr.stride_length, 100 * rel);
  GD_CHECK_MSG(m >= 20 && rel < 0.01, "mean stride length %.2f %% off the walker's truth", 100 * rel);
  gd_gait_free(&ra);
  gd_gait_free(&rb);
  gd_gait_recording_free(&a);
  gd_gait_recording_free(&b);
  gd_synth_free(&tr);
}

/* ------------------------------------------------------------------------ */
/* small files */

/* a .sto: header lines, the label line, n rows at hz; cell k (0-based after
 * time) row i holds (a_k + 0.001 i, 0.5 a_k, -a_k) with a_k = 0.1 (k + 1);
 * vec = 0: scalar cells of value a_k + 0.001 i */
static const char* make_sto(const char* name, const char* header, const char* labels, int ncells, size_t n,
                            double hz, int vec) {
  FILE* f = fopen(tmp_path(name), "w");
  if (!f) return path_buf;
  fprintf(f, "%sendheader\n%s\n", header, labels);
  for (size_t i = 0; i < n; i++) {
    fprintf(f, "%.6f", (double)i / hz);
    for (int k = 0; k < ncells; k++) {
      double a = 0.1 * (k + 1);
      if (vec) fprintf(f, "\t%.6f,%.6f,%.6f", a + 0.001 * (double)i, 0.5 * a, -a);
      else fprintf(f, "\t%.6f", a + 0.001 * (double)i);
    }
    fputc('\n', f);
  }
  fclose(f);
  return path_buf;
}

static void test_names_and_units(void) {
  gdGaitRecording r;
  char err[512] = "";
  /* every accepted spelling; a torso IMU ignored */
  const char* p = make_sto("names.sto", "DataType=Vec3\nversion=3\n",
                           "time\tTHIGH_R_IMU\tright_shank\ttorso_imu\tl_femur\tTibia_L_imu", 5, 300, 100, 1);
  GD_CHECK_MSG(gd_gait_read_sto(&r, p, NULL, err, sizeof err) == GD_OK, "%s", err);
  GD_CHECK(r.gyro[1][GD_THIGH] && r.gyro[1][GD_SHANK] && r.gyro[0][GD_THIGH] && r.gyro[0][GD_SHANK]);
  GD_CHECK(r.in.n == 300 && r.rows == 300 && !r.resampled);
  GD_CHECK_NEAR(r.in.rate_hz, 100.0, 1e-9);
  if (r.gyro[0][GD_SHANK]) {
    /* Tibia_L_imu is cell 4: a = 0.5, rad/s as written */
    GD_CHECK_NEAR(r.gyro[0][GD_SHANK][3 * 100 + 0], 0.5 + 0.1, 1e-12);
    GD_CHECK_NEAR(r.gyro[0][GD_SHANK][3 * 100 + 1], 0.25, 1e-12);
    GD_CHECK_NEAR(r.gyro[0][GD_SHANK][3 * 100 + 2], -0.5, 1e-12);
    GD_CHECK_NEAR(r.gyro[1][GD_SHANK][3 * 7 + 0], 0.2 + 0.007, 1e-12); /* right_shank: cell 1 */
  }
  GD_CHECK_MSG(strstr(r.note, "ignored 1 IMU column on no thigh, shank or foot: torso_imu") != NULL, "%s", r.note);
  gd_gait_recording_free(&r);

  /* foot IMUs: OpenSense's calcn_r_imu (the calcaneus body), foot_l; a toes IMU is ignored */
  p = make_sto("feet.sto", "DataType=Vec3\nversion=3\n", "time\tcalcn_r_imu\tfoot_l\ttoes_r_imu", 3, 300, 100, 1);
  GD_CHECK_MSG(gd_gait_read_sto(&r, p, NULL, err, sizeof err) == GD_OK, "%s", err);
  GD_CHECK(r.gyro[1][GD_FOOT] && r.gyro[0][GD_FOOT] && !r.gyro[0][GD_SHANK] && !r.gyro[1][GD_SHANK]);
  GD_CHECK(r.in.naxes[1][GD_FOOT] == 3 && r.in.gyro[0][GD_FOOT] == r.gyro[0][GD_FOOT]);
  if (r.gyro[0][GD_FOOT]) GD_CHECK_NEAR(r.gyro[0][GD_FOOT][3 * 100 + 1], 0.1, 1e-12); /* foot_l: cell 2 */
  GD_CHECK_MSG(strstr(r.note, "toes_r_imu") != NULL, "%s", r.note);
  gd_gait_recording_free(&r);

  /* inDegrees=yes: deg/s; a DataRate the time stamps contradict is noted, the stamps win */
  p = make_sto("deg.sto", "DataRate=60.000000\nDataType=Vec3\ninDegrees=yes\n", "time\ttibia_r_imu", 1, 300, 100, 1);
  GD_CHECK_MSG(gd_gait_read_sto(&r, p, NULL, err, sizeof err) == GD_OK, "%s", err);
  if (r.gyro[1][GD_SHANK]) GD_CHECK_NEAR(r.gyro[1][GD_SHANK][3 * 10], (0.1 + 0.01) * M_PI / 180.0, 1e-14);
  GD_CHECK_NEAR(r.in.rate_hz, 100.0, 1e-9);
  GD_CHECK_MSG(strstr(r.note, "DataRate=60 Hz disagrees with the time stamps (100 Hz)") != NULL, "%s", r.note);
  gd_gait_recording_free(&r);

  /* a scalar .sto (version 1 Storage) with the CSV column names reads as the CSV */
  p = make_sto("scalar.sto", "gyro\nversion=1\ninDegrees=no\n", "time\tright_shank_gyr_x_dps\tright_shank_gyr_y_rad_s",
               2, 300, 100, 0);
  GD_CHECK_MSG(gd_gait_read_sto(&r, p, NULL, err, sizeof err) == GD_OK, "%s", err);
  gdGaitRecording c;
  char q[2048];
  snprintf(q, sizeof q, "%s", tmp_path("scalar.csv"));
  FILE* f = fopen(q, "w");
  if (f) {
    fputs("time_s,right_shank_gyr_x_dps,right_shank_gyr_y_rad_s\n", f);
    for (size_t i = 0; i < 300; i++)
      fprintf(f, "%.6f,%.6f,%.6f\n", (double)i / 100, 0.1 + 0.001 * (double)i, 0.2 + 0.001 * (double)i);
    fclose(f);
  }
  GD_CHECK(gd_gait_read_csv(&c, q, NULL, err, sizeof err) == GD_OK);
  GD_CHECK(r.in.n == c.in.n && r.in.naxes[1][GD_SHANK] == 2 && c.in.naxes[1][GD_SHANK] == 2);
  size_t diff = 0;
  if (r.gyro[1][GD_SHANK] && c.gyro[1][GD_SHANK])
    for (size_t i = 0; i < 3 * c.in.n; i++) diff += r.gyro[1][GD_SHANK][i] != c.gyro[1][GD_SHANK][i];
  GD_CHECK_MSG(diff == 0, "scalar .sto and CSV differ in %zu values", diff);
  if (r.gyro[1][GD_SHANK]) GD_CHECK_NEAR(r.gyro[1][GD_SHANK][3 * 50], (0.1 + 0.05) * M_PI / 180.0, 1e-15);
  gd_gait_recording_free(&r);
  gd_gait_recording_free(&c);

  /* dispatch by extension: .sto and .mot by the .sto reader, the rest as CSV */
  p = make_sto("dispatch.mot", "DataType=Vec3\n", "time\ttibia_l_imu", 1, 300, 100, 1);
  GD_CHECK(gd_gait_read(&r, p, NULL, err, sizeof err) == GD_OK && r.gyro[0][GD_SHANK]);
  gd_gait_recording_free(&r);
  GD_CHECK(gd_gait_read(&r, q, NULL, err, sizeof err) == GD_OK && r.gyro[1][GD_SHANK]);
  gd_gait_recording_free(&r);
}

/* a failing read: status, the message has every expected piece, the recording is empty */
static void refused(const char* p, gdStatus want, const char* a, const char* b) {
  gdGaitRecording r;
  char err[1024] = "";
  gdStatus st = gd_gait_read_sto(&r, p, NULL, err, sizeof err);
  GD_CHECK_MSG(st == want, "%s: status %s, expected %s (%s)", p, gd_status_str(st), gd_status_str(want), err);
  GD_CHECK_MSG(strstr(err, a) != NULL, "message '%s' lacks '%s'", err, a);
  if (b) GD_CHECK_MSG(strstr(err, b) != NULL, "message '%s' lacks '%s'", err, b);
  GD_CHECK(r.in.n == 0 && !r.gyro[1][GD_SHANK] && !r.gyro[0][GD_SHANK]);
}

static void test_errors(void) {
  /* orientations: DataType=Quaternion on line 2 */
  refused(put("quat.sto", "DataRate=100.000000\nDataType=Quaternion\nversion=3\nendheader\n"
                          "time\ttibia_r_imu\n0\t1,0,0,0\n0.01\t1,0,0,0\n"),
          GD_ERR_UNSUPPORTED, "quat.sto:2: DataType=Quaternion holds IMU orientations, not angular velocities",
          "expected DataType=Vec3");
  refused(put("vec6.sto", "DataType=SpatialVec\nendheader\ntime\tx\n0\t~[1,2,3],[4,5,6]\n"), GD_ERR_UNSUPPORTED,
          "vec6.sto:1: DataType=SpatialVec is not an angular-velocity table", NULL);
  /* the accelerations file of OpenSense has the same layout */
  refused(make_sto("walk_linear_accelerations.sto", "DataType=Vec3\n", "time\ttibia_r_imu", 1, 300, 100, 1),
          GD_ERR_FORMAT, "walk_linear_accelerations.sto: the file name says accelerations", NULL);
  /* malformed triples: the file's line and column */
  refused(put("pair.sto", "DataType=Vec3\nendheader\ntime\tpelvis_imu\ttibia_r_imu\n0\t1,2,3\t1,2,3\n"
                          "0.01\t1,2,3\t1,2\n"),
          GD_ERR_FORMAT, "pair.sto:5:3 'tibia_r_imu_x': Vec3 cell has 2 components, expected 3", NULL);
  refused(put("word.sto", "DataType=Vec3\nendheader\ntime\tpelvis_imu\ttibia_r_imu\n0\t1,2,3\t1,two,3\n"),
          GD_ERR_FORMAT, "word.sto:4:3 'tibia_r_imu_y': expected a number, got 'two'", NULL);
  refused(put("inf.sto", "DataType=Vec3\nendheader\ntime\ttibia_r_imu\n0\t1,2,inf\n"), GD_ERR_NONFINITE,
          "inf.sto:4:2 'tibia_r_imu_z': expected a finite number", NULL);
  /* truncated: the last row cut inside a cell, or before its last cell */
  refused(put("cut.sto", "DataType=Vec3\nendheader\ntime\ttibia_r_imu\ttibia_l_imu\n0\t1,2,3\t1,2,3\n0.01\t1,2,3\t1,"),
          GD_ERR_FORMAT, "cut.sto:5:3 'tibia_l_imu_x': Vec3 cell has 1 component, expected 3", NULL);
  refused(put("cut2.sto", "DataType=Vec3\nendheader\ntime\ttibia_r_imu\ttibia_l_imu\n0\t1,2,3\t1,2,3\n0.01\t1,2,3"),
          GD_ERR_FORMAT, "cut2.sto:5: row has 2 cells, the labels line 3 has 3 (truncated line?)", NULL);
  refused(put("empty.sto", ""), GD_ERR_NODATA, "empty.sto: empty file", NULL);
  refused(put("norows.sto", "DataType=Vec3\nendheader\ntime\ttibia_r_imu\n"), GD_ERR_NODATA, "norows.sto: no data rows",
          NULL);
  refused(put("noend.sto", "DataType=Vec3\ntime\ttibia_r_imu\n0\t1,2,3\n"), GD_ERR_FORMAT,
          "noend.sto:3: no 'endheader'", NULL);

  /* NaN: a run longer than 0.1 s named by line, column and component */
  FILE* f = fopen(tmp_path("nan.sto"), "w");
  if (f) {
    fputs("DataType=Vec3\nversion=3\nendheader\ntime\tfemur_r_imu\ttibia_r_imu\n", f);
    for (int i = 0; i < 300; i++)
      fprintf(f, "%.2f\t0.1,0.2,0.3\t%s,0.2,0.3\n", i / 100.0, i >= 100 && i < 120 ? "nan" : "0.1");
    fclose(f);
  }
  refused(path_buf, GD_ERR_NONFINITE,
          "nan.sto:105:3: column 'tibia_r_imu' component x: 20 missing (NaN) samples from here, longer than the 0.1 s",
          NULL);
  /* time going back */
  f = fopen(tmp_path("back.sto"), "w");
  if (f) {
    fputs("DataType=Vec3\nendheader\ntime\ttibia_r_imu\n", f);
    for (int i = 0; i < 300; i++) fprintf(f, "%.2f\t0.1,0.2,0.3\n", i == 150 ? 1.0 : i / 100.0);
    fclose(f);
  }
  refused(path_buf, GD_ERR_FORMAT, "back.sto:154:1 'time': time 1 is not after 1.49 (goes back)", NULL);

  /* no shank or foot IMU: the labels the file has are listed */
  refused(make_sto("noshank.sto", "DataType=Vec3\n", "time\tpelvis_imu\tfemur_r_imu\ttoes_r_imu", 3, 300, 100, 1),
          GD_ERR_NODATA,
          "noshank.sto:3: no shank or foot IMU (expected a column tibia_r_imu, tibia_l_imu, calcn_r_imu or "
          "calcn_l_imu",
          "the file has pelvis_imu, femur_r_imu, toes_r_imu");
  /* one segment twice */
  refused(make_sto("twice.sto", "DataType=Vec3\n", "time\ttibia_l_imu\tshank_l", 2, 300, 100, 1), GD_ERR_FORMAT,
          "twice.sto:3:3: column 'shank_l': a second left shank IMU (the first is column 2 'tibia_l_imu')", NULL);
  /* a scalar .sto without gyroscope columns (an IK file) */
  refused(make_sto("ik.sto", "ik\nversion=1\ninDegrees=yes\n", "time\thip_flexion_r\tknee_angle_r", 2, 300, 100, 0),
          GD_ERR_NODATA, "ik.sto:5: no shank or foot gyroscope column", "tibia_r_imu");
  /* too short */
  refused(make_sto("short.sto", "DataType=Vec3\n", "time\ttibia_r_imu", 1, 100, 100, 1), GD_ERR_NODATA,
          "short.sto: 1.00 s of data; at least 2 s are needed", NULL);
  /* no such file */
  refused(tmp_path("no_such.sto"), GD_ERR_IO, "no_such.sto: cannot open", NULL);
}

static void test_probe(void) {
  int found = -1;
  const char* p = make_sto("p1.sto", "DataType=Vec3\n", "time\tpelvis_imu\ttibia_r_imu", 2, 3, 100, 1);
  GD_CHECK(gd_gait_sto_has_gyro(p, &found, NULL, 0) == GD_OK && found == 1);
  /* IMU orientations are IMU data too: the reader then names what is wrong */
  p = put("p2.sto", "DataType=Quaternion\nendheader\ntime\tpelvis_imu\n0\t1,0,0,0\n");
  GD_CHECK(gd_gait_sto_has_gyro(p, &found, NULL, 0) == GD_OK && found == 1);
  /* an IK file */
  p = make_sto("p3.sto", "ik\nversion=1\n", "time\thip_flexion_r\tknee_angle_r", 2, 3, 100, 0);
  GD_CHECK(gd_gait_sto_has_gyro(p, &found, NULL, 0) == GD_OK && found == 0);
  /* CSV-style scalar names, labels split at blanks */
  p = make_sto("p4.sto", "x\nversion=1\n", "time  left_shank_gyr_z_dps", 1, 3, 100, 0);
  GD_CHECK(gd_gait_sto_has_gyro(p, &found, NULL, 0) == GD_OK && found == 1);
  /* no endheader: not an OpenSim file */
  p = put("p5.sto", "time\ttibia_r_imu\n0\t1,2,3\n");
  GD_CHECK(gd_gait_sto_has_gyro(p, &found, NULL, 0) == GD_OK && found == 0);
  char err[256] = "";
  GD_CHECK(gd_gait_sto_has_gyro(tmp_path("no_such_probe.sto"), &found, err, sizeof err) == GD_ERR_IO);
  GD_CHECK(strstr(err, "no_such_probe.sto") != NULL);
}

int main(void) {
  test_walker();
  test_names_and_units();
  test_errors();
  test_probe();
  return gd_test_result();
}
