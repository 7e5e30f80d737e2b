/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Real sensor noise: the event detector on real FOOT-mounted gyroscopes
 * (gaitmap example, subject 5047, 2×20 m with a turn, 204.8 Hz, deg/s)
 * against motion-capture initial/terminal contact (stride_events_sample.csv,
 * IMU sample indices). The axis and sign are found blind (PCA + skewness)
 * from the rotated 3-axis data.
 *
 * A foot is not a shank: in stance it is flat (rate ≈ 0), it plantarflexes
 * fast before toe-off and the contact ends when its pitch rate turns from
 * that valley back through zero (Rampp et al. 2015: TC = zero crossing). So
 * the foot variant takes TO at the upward zero crossing after the TO valley
 * (to_zero_crossing = 1); HS stays the first valley after mid-swing. Both
 * variants are reported. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/events_stream.h"
#include "gaitdyn/gyro/events.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/imu.h"
#include "gaitdyn/io/io.h"
#include "test.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define FS 204.8

typedef struct score {
  int truth, matched, extra;
  double sum_abs, sum_signed, max_abs;
} score;

/* score detected times (s) of one type against truth sample indices;
 * extras counted only inside [lo, hi] (s), the span the truth covers */
static void score_events(score* sc, const gdEvent* ev, size_t nev, gdEventType type,
                         const double* truth, int ntruth, double lo, double hi) {
  int used[1024] = {0};
  for (int i = 0; i < ntruth; i++) {
    double tt = truth[i] / FS;
    long best = -1;
    for (size_t j = 0; j < nev && j < 1024; j++) {
      if (ev[j].type != type || used[j] || fabs(ev[j].time - tt) > 0.15) continue;
      if (best < 0 || fabs(ev[j].time - tt) < fabs(ev[best].time - tt)) best = (long)j;
    }
    sc->truth++;
    if (best < 0) continue;
    used[best] = 1;
    double e = ev[best].time - tt;
    sc->matched++;
    sc->sum_abs += fabs(e), sc->sum_signed += e;
    if (fabs(e) > sc->max_abs) sc->max_abs = fabs(e);
  }
  for (size_t j = 0; j < nev && j < 1024; j++)
    if (ev[j].type == type && !used[j] && ev[j].time >= lo && ev[j].time <= hi) sc->extra++;
}

static void print_score(const char* lab, const score* s) {
  printf("%-28s truth %3d detected %3d (%.1f %%) extra %d  mean|e| %5.1f ms  mean e %+6.1f ms  max|e| %5.1f ms\n",
         lab, s->truth, s->matched, 100.0 * s->matched / (s->truth ? s->truth : 1), s->extra,
         s->matched ? 1e3 * s->sum_abs / s->matched : NAN, s->matched ? 1e3 * s->sum_signed / s->matched : NAN,
         1e3 * s->max_abs);
}

/* the whole pipeline (gd_gait_analyze) on the foot IMUs as a user gives
 * them: 3-axis rates in the file's frame (the gaitmap foot frame, or the
 * sensors' own axes), feet only, axis and sign found blind, the foot rules
 * for the events. Checked: the events come from the feet, the sign agrees
 * with the data set's documented gyr_ml (r > 0.8), and the contacts against
 * motion capture. */
static void pipeline(const char* file, const char* const names[2][3], const double* gyr_ml[2],
                     const double (*ic)[64], const int* nic, const double (*tc)[64], const int* ntc,
                     const double* lo, const double* hi) {
  char path[4096], err[512] = "";
  snprintf(path, sizeof path, "%s", gd_test_path(file));
  gdCsvOptions co = gd_csv_default_options;
  co.header_rows = 2;
  gdTable* t = NULL;
  GD_CHECK_EQ_INT(gd_csv_read(path, &co, &t, err, sizeof err), GD_OK);
  if (!t) return;
  size_t n = t->nrows;
  static double xyz[2][3 * 8192];
  gdGaitInput in;
  memset(&in, 0, sizeof in);
  for (int s = 0; s < 2; s++) {
    for (int k = 0; k < 3; k++) {
      const double* g = gd_table_column(t, names[s][k]);
      GD_CHECK(g != NULL);
      for (size_t i = 0; i < n && g; i++) xyz[s][3 * i + k] = g[i] * M_PI / 180.0;
    }
    in.gyro[s][GD_FOOT] = xyz[s];
    in.naxes[s][GD_FOOT] = 3;
  }
  in.n = n, in.t0 = 0.0, in.rate_hz = FS;
  gdGaitResult r;
  GD_CHECK_EQ_INT(gd_gait_analyze(&r, &in, NULL), GD_OK);
  score tot[2];
  memset(tot, 0, sizeof tot);
  for (int s = 0; s < 2 && r.n; s++) {
    GD_CHECK_EQ_INT(r.event_segment[s], GD_FOOT);
    GD_CHECK_EQ_INT(r.sensor[s][GD_FOOT].axis.sign_method, GD_SIGN_SKEW_FOOT);
    /* the sign: correlation with the documented medio-lateral rate */
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (size_t i = 0; i < n; i++) {
      double x = r.w[s][GD_FOOT][i], y = -gyr_ml[s][i] * M_PI / 180.0;
      sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
    }
    double c = (sxy - sx * sy / n) / sqrt((sxx - sx * sx / n) * (syy - sy * sy / n));
    printf("%s, %s foot: axis (%+.3f %+.3f %+.3f) by %s, sign by %s (skew %.2f); r with gyr_ml %+.3f\n", file,
           s ? "right" : "left", r.sensor[s][GD_FOOT].axis.axis[0], r.sensor[s][GD_FOOT].axis.axis[1],
           r.sensor[s][GD_FOOT].axis.axis[2], gd_imu_axis_method_str(r.sensor[s][GD_FOOT].axis.method),
           gd_imu_sign_method_str(r.sensor[s][GD_FOOT].axis.sign_method), r.sensor[s][GD_FOOT].sign_score, c);
    GD_CHECK_MSG(c > 0.8, "%s foot: r = %.3f", s ? "right" : "left", c);
    /* this side's events (score_events matches by type only) */
    static gdEvent mine[1024];
    size_t nm = 0;
    for (size_t j = 0; j < r.nev && nm < 1024; j++)
      if (r.ev[j].side == s) mine[nm++] = r.ev[j];
    score hs = {0}, to = {0};
    score_events(&hs, mine, nm, GD_EVENT_HS, ic[s], nic[s], lo[s], hi[s]);
    score_events(&to, mine, nm, GD_EVENT_TO, tc[s], ntc[s], lo[s], hi[s]);
    tot[0].truth += hs.truth, tot[0].matched += hs.matched, tot[0].extra += hs.extra;
    tot[0].sum_abs += hs.sum_abs, tot[0].sum_signed += hs.sum_signed, tot[0].max_abs = fmax(tot[0].max_abs, hs.max_abs);
    tot[1].truth += to.truth, tot[1].matched += to.matched, tot[1].extra += to.extra;
    tot[1].sum_abs += to.sum_abs, tot[1].sum_signed += to.sum_signed, tot[1].max_abs = fmax(tot[1].max_abs, to.max_abs);
  }
  char lab[96];
  snprintf(lab, sizeof lab, "pipeline IC (%s)", file + strlen("gaitmap-foot-imu-mocap-5047/"));
  print_score(lab, &tot[0]);
  snprintf(lab, sizeof lab, "pipeline TC (%s)", file + strlen("gaitmap-foot-imu-mocap-5047/"));
  print_score(lab, &tot[1]);
  GD_CHECK(tot[0].matched >= tot[0].truth - 2 && tot[1].matched >= tot[1].truth - 2);
  GD_CHECK(tot[0].extra <= 2 && tot[1].extra <= 2);
  GD_CHECK_MSG(tot[0].sum_abs / tot[0].matched < 0.010, "IC %.1f ms", 1e3 * tot[0].sum_abs / tot[0].matched);
  GD_CHECK_MSG(tot[1].sum_abs / tot[1].matched < 0.012, "TC %.1f ms", 1e3 * tot[1].sum_abs / tot[1].matched);
  GD_CHECK(r.nst >= 50);
  gd_gait_free(&r);
  gd_table_free(t);
}

int main(void) {
  GD_REQUIRE_DATA();
  char path[4096];
  snprintf(path, sizeof path, "%s", gd_test_path("gaitmap-foot-imu-mocap-5047/imu_sample.csv"));
  gdCsvOptions co = gd_csv_default_options;
  co.header_rows = 2;
  gdTable* imu = NULL;
  char err[512];
  GD_CHECK_EQ_INT(gd_csv_read(path, &co, &imu, err, sizeof err), GD_OK);
  if (!imu) {
    printf("%s\n", err);
    return 1;
  }
  snprintf(path, sizeof path, "%s", gd_test_path("gaitmap-foot-imu-mocap-5047/stride_events_sample.csv"));
  FILE* f = fopen(path, "r");
  GD_CHECK(f != NULL);
  if (!f) return 1;
  static double ic[2][64], tc[2][64], lo[2] = {1e9, 1e9}, hi[2] = {0, 0};
  int nic[2] = {0, 0}, ntc[2] = {0, 0};
  char line[512];
  fgets(line, sizeof line, f);
  while (fgets(line, sizeof line, f)) {
    int id;
    char foot[16];
    double st, en, a, b, mv, pre;
    if (sscanf(line, "%d,%15[^,],%lf,%lf,%lf,%lf,%lf,%lf", &id, foot, &st, &en, &a, &b, &mv, &pre) != 8) continue;
    int s = !strcmp(foot, "right");
    ic[s][nic[s]++] = a;
    tc[s][ntc[s]++] = b;
    lo[s] = fmin(lo[s], st / FS), hi[s] = fmax(hi[s], en / FS);
  }
  fclose(f);
  GD_CHECK_EQ_INT(nic[0] + nic[1], 57);

  score total[3][2]; /* [variant][HS/TO] */
  score stot[2];     /* the streaming detector with the foot rules [HS/TO] */
  double worst_latency[2] = {0, 0}, bound[2] = {0, 0};
  memset(stot, 0, sizeof stot);
  static const char* vname[3] = {"valley HS, valley TO", "zero-x HS, valley TO", "zero-x HS, zero-x TO"};
  memset(total, 0, sizeof total);
  size_t n = imu->nrows;
  static double xyz[3 * 8192], w[8192];
  for (int s = 0; s < 2; s++) {
    const char* side = s ? "right_sensor" : "left_sensor";
    const double* g[3];
    for (int k = 0; k < 3; k++) {
      char nm[64];
      snprintf(nm, sizeof nm, "%s_gyr_%c", side, 'x' + k);
      g[k] = gd_table_column(imu, nm);
      GD_CHECK(g[k] != NULL);
      if (!g[k]) return 1;
    }
    for (size_t i = 0; i < n; i++)
      for (int k = 0; k < 3; k++) xyz[3 * i + k] = g[k][i] * M_PI / 180.0;

    /* blind axis; the sign by the shank's skewness rule comes out WRONG on
     * a foot (its pre-swing plantarflexion peak is taller and shorter than
     * its swing rotation), so the sign follows the data set's documentation:
     * gyr_ml = −gyr_y, swing positive */
    gdImuAxis ax;
    GD_CHECK_EQ_INT(gd_imu_axis_pca(&ax, xyz, n, FS, NULL), GD_OK);
    GD_CHECK_EQ_INT(gd_imu_axis_sign_shank(&ax, xyz, n, FS, NULL), GD_OK);
    double off = acos(fabs(ax.axis[1])) * 180 / M_PI;
    printf("%s foot axis (%+.3f %+.3f %+.3f), explained %.3f, %.1f deg from the documented y; skew sign %s\n",
           side, ax.axis[0], ax.axis[1], ax.axis[2], ax.explained, off,
           ax.axis[1] < 0 ? "right" : "wrong (expected for a foot)");
    GD_CHECK(off < 30.0);
    GD_CHECK(ax.axis[1] > 0); /* the shank rule flips a foot: the reason for the documented sign */
    if (ax.axis[1] > 0)
      for (int k = 0; k < 3; k++) ax.axis[k] = -ax.axis[k];
    double b[3];
    gdStatus bs = gd_imu_bias_stationary(b, NULL, xyz, n, FS, NULL);
    GD_CHECK_EQ_INT(bs, GD_OK);
    gd_imu_project(w, xyz, n, ax.axis, bs == GD_OK ? b : NULL);

    for (int v = 0; v < 3; v++) {
      gdEventSettings es = gd_events_default_settings;
      es.hs_zero_crossing = v >= 1;
      es.to_zero_crossing = v == 2;
      static gdEvent ev[1024];
      size_t nev = 0;
      GD_CHECK_EQ_INT(gd_events_detect(ev, 1024, &nev, w, n, 0.0, FS, s, &es), GD_OK);
      score hs = {0}, to = {0};
      score_events(&hs, ev, nev, GD_EVENT_HS, ic[s], nic[s], lo[s], hi[s]);
      score_events(&to, ev, nev, GD_EVENT_TO, tc[s], ntc[s], lo[s], hi[s]);
      char lab[64];
      snprintf(lab, sizeof lab, "%s %s IC", s ? "right" : "left", vname[v]);
      print_score(lab, &hs);
      snprintf(lab, sizeof lab, "%s %s TC", s ? "right" : "left", vname[v]);
      print_score(lab, &to);
      score* T[2] = {&total[v][0], &total[v][1]};
      score* S[2] = {&hs, &to};
      for (int e = 0; e < 2; e++) {
        T[e]->truth += S[e]->truth, T[e]->matched += S[e]->matched, T[e]->extra += S[e]->extra;
        T[e]->sum_abs += S[e]->sum_abs, T[e]->sum_signed += S[e]->sum_signed;
        T[e]->max_abs = fmax(T[e]->max_abs, S[e]->max_abs);
      }
    }

    /* the streaming detector (per-sample core) with the foot rules, sample by sample */
    gdEventStreamSettings ss = gd_events_stream_foot_settings;
    ss.rate_hz = FS;
    gdEventStream d;
    GD_CHECK_EQ_INT(gd_events_stream_init(&d, &ss), GD_OK);
    static gdEvent sev[1024];
    size_t ns = 0;
    for (size_t i = 0; i < n; i++) {
      gdEvent out[3];
      int m = gd_events_stream_step(&d, w[i], out);
      for (int q = 0; q < m && ns < 1024; q++) {
        int ty = out[q].type == GD_EVENT_HS ? 0 : out[q].type == GD_EVENT_TO ? 1 : -1;
        if (ty >= 0) {
          worst_latency[ty] = fmax(worst_latency[ty], (double)i / FS - out[q].time);
          bound[ty] = gd_events_stream_max_delay(&d, out[q].type);
        }
        sev[ns] = out[q];
        sev[ns++].side = s;
      }
    }
    score hs = {0}, to = {0};
    score_events(&hs, sev, ns, GD_EVENT_HS, ic[s], nic[s], lo[s], hi[s]);
    score_events(&to, sev, ns, GD_EVENT_TO, tc[s], ntc[s], lo[s], hi[s]);
    score* S2[2] = {&hs, &to};
    for (int e = 0; e < 2; e++) {
      stot[e].truth += S2[e]->truth, stot[e].matched += S2[e]->matched, stot[e].extra += S2[e]->extra;
      stot[e].sum_abs += S2[e]->sum_abs, stot[e].sum_signed += S2[e]->sum_signed;
      stot[e].max_abs = fmax(stot[e].max_abs, S2[e]->max_abs);
    }
  }
  print_score("ALL streaming, foot rules IC", &stot[0]);
  print_score("ALL streaming, foot rules TC", &stot[1]);
  printf("streaming latency: HS worst %.1f ms (bound %.1f ms), TO worst %.1f ms (bound %.1f ms)\n",
         1e3 * worst_latency[0], 1e3 * bound[0], 1e3 * worst_latency[1], 1e3 * bound[1]);
  for (int v = 0; v < 3; v++) {
    char lab[64];
    snprintf(lab, sizeof lab, "ALL %s IC", vname[v]);
    print_score(lab, &total[v][0]);
    snprintf(lab, sizeof lab, "ALL %s TC", vname[v]);
    print_score(lab, &total[v][1]);
  }

  /* real-data checks: nearly every contact found (57 strides, one turn);
   * on a foot, IC is the downward zero crossing (the valley after it is the
   * foot slap, ~50 ms late) and TC the pre-swing valley (the zero crossing
   * after it is ~17 ms late) */
  for (int v = 0; v < 3; v++) {
    GD_CHECK(total[v][0].matched >= total[v][0].truth - 2);
    GD_CHECK(total[v][1].matched >= total[v][1].truth - 2);
  }
  double ic0 = total[0][0].sum_abs / total[0][0].matched, ic1 = total[1][0].sum_abs / total[1][0].matched;
  double tc1 = total[1][1].sum_abs / total[1][1].matched, tc2 = total[2][1].sum_abs / total[2][1].matched;
  GD_CHECK(ic1 < ic0);
  GD_CHECK(tc1 < tc2);
  GD_CHECK(ic1 < 0.010);
  GD_CHECK(tc1 < 0.012);
  /* streaming, foot rules: the same contacts, HS within 10 ms, latency inside its bound */
  GD_CHECK(stot[0].matched >= stot[0].truth - 2 && stot[1].matched >= stot[1].truth - 2);
  GD_CHECK_MSG(stot[0].sum_abs / stot[0].matched < 0.010, "stream IC %.1f ms", 1e3 * stot[0].sum_abs / stot[0].matched);
  GD_CHECK_MSG(stot[1].sum_abs / stot[1].matched < 0.015, "stream TC %.1f ms", 1e3 * stot[1].sum_abs / stot[1].matched);
  GD_CHECK(worst_latency[0] <= bound[0] + 1e-9 && worst_latency[1] <= bound[1] + 1e-9);

  /* the same through the whole pipeline, blind, in both frames of the data set */
  const double* ml[2] = {gd_table_column(imu, "left_sensor_gyr_y"), gd_table_column(imu, "right_sensor_gyr_y")};
  static const char* const rotated[2][3] = {{"left_sensor_gyr_x", "left_sensor_gyr_y", "left_sensor_gyr_z"},
                                            {"right_sensor_gyr_x", "right_sensor_gyr_y", "right_sensor_gyr_z"}};
  if (ml[0] && ml[1]) {
    pipeline("gaitmap-foot-imu-mocap-5047/imu_sample.csv", rotated, ml, (const double(*)[64])ic, nic,
             (const double(*)[64])tc, ntc, lo, hi);
    pipeline("gaitmap-foot-imu-mocap-5047/imu_sample_not_rotated.csv", rotated, ml, (const double(*)[64])ic, nic,
             (const double(*)[64])tc, ntc, lo, hi);
  }
  gd_table_free(imu);
  return gd_test_result();
}
