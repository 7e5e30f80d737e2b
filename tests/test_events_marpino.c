/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Gait events from shank (and thigh) gyroscopes on 19 real walks against a
 * contact reference from the foot pressure (Marpino Walking-dataset, Young
 * group, ../shared/data/marpino-walking-young; docs/gyro.md §4).
 *
 * Each file is read as it is through examples/maps/marpino.json
 * (gd_gait_read_csv_map: vendor column names, deg/s × 100, g × 10000, time
 * of day in ms; the 50 Hz left-foot IMU detected and interpolated). The
 * reference per foot, from the heel (Ext2) and toe (Ext1) pressure:
 *  - swings: runs of at least 0.2 s where both sensors are within 15 % of
 *    their range above their running minimum over ±1 s (each foot's own,
 *    drifting swing floor) and the foot IMU turns faster than 100 deg/s (a
 *    foot flat on its midfoot also reads near the swing floor, but does not
 *    rotate); the first swing's start is the lift-off from standing, the
 *    last swing's end the final landing; these two are not scored
 *    (initiation and termination contacts: the first heel strike detected
 *    in the final swing is the termination contact's, a second one is
 *    extra; marpino_ref.h score_hs), and a detected toe-off before
 *    the first swing's end is the initiation step's, not an extra one (the
 *    pressure can read "unloaded" up to 1.3 s before that toe leaves, while
 *    the weight shifts to the other foot);
 *  - heel strike after a swing: the start of the heel's rise, the last
 *    sample before its 10 %-of-rise crossing within 3 noise SDs (or 3 % of
 *    the rise) of the local minimum, interpolated; a rise under 4 noise SDs
 *    is not timed (weak heel sensors);
 *  - toe-off before a swing: the toe's fall after its push-off peak through
 *    10 % of (peak − swing floor), interpolated; the threshold's effect is
 *    printed for 5, 20 and 30 %.
 * Events: gd_gait_analyze on the sensors' raw axes (axis and sign found
 * blind) with thigh + shank, with the shank alone, with the shank alone and
 * its heel strikes refined by the shank accelerometer's impact
 * (gd_events_refine_hs_impact), for comparison from the foot IMUs with the
 * foot rules, with shank + foot (toe-offs from the foot) and with every
 * sensor (the shipped map: toe-offs the mean of the knee's and the foot's).
 * Printed per variant: HS and TO mean |error|, bias,
 * SD, missed, extra, stride-time error; and per foot how far the shank
 * gyroscope's heel strikes sit from the heel pressure and from the shank
 * accelerometer's impact (the spread of those offsets across the feet); and
 * the toe-off markers of to_markers.h (thigh + shank, shank only) against the
 * toe release at 10/20/30 % and against the foot IMU's toe-offs at the same
 * contacts, with each marker's own SD by a three-cornered hat; and the heel
 * strikes' three-cornered hats (shank gyroscope, heel pressure onset, and the
 * shank accelerometer's impact peak or the foot IMU's heel strike): each
 * timing's own scatter. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/gyro/filter_zerolag.h"
#include "gaitdyn/gyro/gait.h"
#include "marpino_data.h"
#include "marpino_ref.h"
#include "test.h"
#include "to_markers.h"


#define MAXST 256 /* strides kept per variant (104 in the 19 walks) */
#define NVAR 6 /* thigh + shank, shank only, shank refined by its accelerometer, the foot IMUs, shank + foot,
                 every sensor */
/* the impact window around the gyroscope's heel strike (events.h) */
#define IMPACT_BEFORE GD_HS_IMPACT_BEFORE_S
#define IMPACT_AFTER GD_HS_IMPACT_AFTER_S

/* SD across values x[0..n) */
/* the same heel strikes and mid-swings (time, type, side), in the same order */
static int same_hs_ms(const gdGaitResult* a, const gdGaitResult* b) {
  size_t i = 0, j = 0;
  for (;;) {
    while (i < a->nev && a->ev[i].type == GD_EVENT_TO) i++;
    while (j < b->nev && b->ev[j].type == GD_EVENT_TO) j++;
    if (i == a->nev || j == b->nev) return i == a->nev && j == b->nev;
    if (a->ev[i].time != b->ev[j].time || a->ev[i].type != b->ev[j].type || a->ev[i].side != b->ev[j].side) return 0;
    i++, j++;
  }
}

static double sd_of(const double* x, int n) {
  double m = 0, q = 0;
  for (int i = 0; i < n; i++) m += x[i] / n;
  for (int i = 0; i < n; i++) q += (x[i] - m) * (x[i] - m);
  return n > 1 ? sqrt(q / (n - 1)) : NAN;
}

/* lag (s) of the largest shank |acc| within the impact window after a heel strike at time t */
static double impact_peak_lag(const double* acc, size_t n, double t0, double rate, double t) {
  double c = (t - t0) * rate;
  size_t lo = (size_t)fmax(0.0, ceil(c - IMPACT_BEFORE * rate)), hi = (size_t)fmin((double)n - 1, floor(c + IMPACT_AFTER * rate));
  size_t best = lo;
  for (size_t i = lo; i <= hi; i++)
    if (hypot(hypot(acc[3 * i], acc[3 * i + 1]), acc[3 * i + 2]) >
        hypot(hypot(acc[3 * best], acc[3 * best + 1]), acc[3 * best + 2]))
      best = i;
  return t0 + (double)best / rate - t;
}

/* the markers of to_markers.h at each contact's toe-off of variant v (0 thigh + shank, 1 shank only)
 * of one foot: mto[k] the toe-off matched to contact k (NaN: none), out[k] its markers */
static void foot_markers(double (*out)[TOM_N], const gdGaitResult* r, int s, int v, const double* mto, int nto) {
  size_t n = r->n;
  double* w = malloc(2 * n * sizeof *w);
  double* wt = w + n;
  GD_CHECK(gd_filter_zerolag(w, r->w[s][GD_SHANK], n, GD_LOWPASS, 2, 30.0, r->rate_hz) == GD_OK);
  if (v == 0) GD_CHECK(gd_filter_zerolag(wt, r->w[s][GD_THIGH], n, GD_LOWPASS, 2, 30.0, r->rate_hz) == GD_OK);
  for (int k = 0; k < nto; k++) {
    double t_ms = NAN;
    for (size_t e = 0; e < r->nev && isnan(t_ms); e++)
      if (r->ev[e].side == s && r->ev[e].type == GD_EVENT_MS && r->ev[e].time > mto[k]) t_ms = r->ev[e].time;
    for (int m = 0; m < TOM_N; m++) out[k][m] = NAN;
    if (!isnan(mto[k]) && !isnan(t_ms)) tom_markers(out[k], w, v == 0 ? wt : NULL, n, r->t0, r->rate_hz, mto[k], t_ms);
  }
  free(w);
}

/* three-cornered hat: three series A, B, C with independent errors give each one's own SD from the
 * SDs of their differences A − B, A − C, B − C (or C − B): own[j][0..2] for all contacts (j 0) and
 * within a foot (j 1), s */
static void hat3(double own[2][3], const tomSummary* ab, const tomSummary* ac, const tomSummary* bc) {
  for (int j = 0; j < 2; j++) {
    double x = j ? ab->within : ab->sd, y = j ? ac->within : ac->sd, z = j ? bc->within : bc->sd;
    own[j][0] = sqrt(fmax(0.0, 0.5 * (x * x + y * y - z * z)));
    own[j][1] = sqrt(fmax(0.0, 0.5 * (x * x + z * z - y * y)));
    own[j][2] = sqrt(fmax(0.0, 0.5 * (y * y + z * z - x * x)));
  }
}

/* the three-cornered hat's differences of heel strikes a (gyroscope), b (pressure), c (a third
 * timing) of one foot's contacts, and of the stride times between consecutive contacts */
static void hat_add(tomStats ev[3], tomStats stride[3], int foot, const double* a, const double* b, const double* c,
                    int n) {
  for (int k = 0; k < n; k++) {
    if (isnan(a[k]) || isnan(b[k]) || isnan(c[k])) continue;
    tom_add(&ev[0], foot, a[k] - b[k]), tom_add(&ev[1], foot, a[k] - c[k]), tom_add(&ev[2], foot, b[k] - c[k]);
    if (k + 1 == n || isnan(a[k + 1]) || isnan(b[k + 1]) || isnan(c[k + 1])) continue;
    double ta = a[k + 1] - a[k], tb = b[k + 1] - b[k], tc = c[k + 1] - c[k];
    tom_add(&stride[0], foot, ta - tb), tom_add(&stride[1], foot, ta - tc), tom_add(&stride[2], foot, tb - tc);
  }
}


int main(void) {
  if (!gd_test_data()) return GD_TEST_SKIP;
  char err[512] = "";
  gdSensorMap map;
  if (!marpino_map_checked(&map)) return gd_test_result();
  gdStatus st = GD_OK;

  stats hs[NVAR], to[NVAR][NTHR], stt[NVAR];
  memset(hs, 0, sizeof hs), memset(to, 0, sizeof to), memset(stt, 0, sizeof stt);
  int nref_hs = 0, nref_to = 0, untimed = 0, nstride_ref = 0;
  double shift_sum[NTHR] = {0}, shift_max[NTHR] = {0};
  int shift_n[NTHR] = {0};
  double foot_lo[NVAR], foot_hi[NVAR];
  for (int v = 0; v < NVAR; v++) foot_lo[v] = INFINITY, foot_hi[v] = -INFINITY;
  double within_ss[NVAR] = {0};
  int within_df[NVAR] = {0};
  /* per foot: the mean offset of the shank gyroscope's HS from the heel pressure and from the shank
   * accelerometer's impact peak (two sensors on the shank against the sensor under the heel) */
  double off_pr[2 * MARPINO_NTRIAL], off_acc[2 * MARPINO_NTRIAL];
  int nfoot = 0;
  stats to_vs_foot = {0}; /* shank-only TO minus the foot rules' TO of the same contact */
  /* heel strikes by three sensors at the same contacts, grouped by foot: [the shank accelerometer's
   * impact peak, the foot IMU's heel strike][gyroscope − pressure, gyroscope − third, pressure − third] */
  static tomStats hs_hat[2][3], st_hat[2][3]; /* the same for the stride times between them */
  /* the heel's rise timed at its onset [0] and at hs_q [1..NHSQ]: the shank gyroscope's heel strikes
   * against each, and the hat with the foot IMU third */
  static tomStats lvl[NHSQ + 1], lvl_hat[NHSQ + 1][3], lvl_st[NHSQ + 1][3];
  static tomStats term_hs[NVAR]; /* the termination contact's heel strike from the final landing */
  /* toe-off markers (to_markers.h) of thigh + shank [0] and shank only [1] against the toe release at
   * each threshold [0..NTHR) and the foot IMU's toe-off [NTHR], grouped by foot */
  static tomStats tom_st[2][TOM_N][NTHR + 1];
  static double mk[2][2][MAXREF][TOM_N]; /* [variant][side][contact]: this trial's markers */
  static tomStats foot_p[NTHR];          /* the foot IMU's toe-off against the toe release, by foot */
  static double st_err[NVAR][MAXST];     /* |stride-time error| of each stride, s */
  static int st_first[NVAR][MAXST], nst_err[NVAR]; /* a foot's first stride */
  int full_same = 0, full_foot = 0; /* walks whose full recording gives the thigh + shank events; the foot's */
  double floor_sum = 0; /* sum over feet of n·|mean offset|: the error left with no scatter within a foot */
  int floor_n = 0;
  for (size_t tr = 0; tr < MARPINO_NTRIAL; tr++) {
    gdGaitRecording rec;
    gdTable* t = NULL; /* the file's own columns: the pressure is not a sensor of the map */
    st = marpino_read(&map, marpino_trials[tr], &rec, &t, err, sizeof err);
    GD_CHECK_MSG(st == GD_OK, "%s", err);
    if (st != GD_OK) continue;
    /* the 50 Hz left foot is found and named, and only there */
    int slow = marpino_slow_left_foot(marpino_trials[tr]);
    int noted = strstr(rec.note, "left_foot: ") && strstr(rec.note, "true rate ~50 Hz");
    GD_CHECK_MSG(noted == slow, "%s: note '%s'", marpino_trials[tr], rec.note);
    GD_CHECK_NEAR(rec.in.rate_hz, 100.0, 1e-6);
    GD_CHECK_EQ_INT(rec.in.n, rec.rows);
    size_t n = t->nrows - 1; /* sensor 1's last row repeats the one before */
    const char* cols[2][2] = {{"Ext2_6", "Ext1_6"}, {"Ext2_1", "Ext1_1"}}; /* [side][heel, toe] */
    footRef ref[2];
    double shank_to[2][MAXREF], shank_hs[2][MAXREF];
    for (int k = 0; k < 2 * MAXREF; k++) shank_to[k / MAXREF][k % MAXREF] = shank_hs[k / MAXREF][k % MAXREF] = NAN;
    for (int s = 0; s < 2; s++) {
      long ch = gd_table_find(t, cols[s][0]), cp = gd_table_find(t, cols[s][1]);
      GD_CHECK(ch >= 0 && cp >= 0);
      if (ch < 0 || cp < 0) break;
      foot_reference(&ref[s], t->col[ch].v, t->col[cp].v, rec.gyro[s][GD_FOOT], n, rec.in.rate_hz, rec.in.t0);
      if (getenv("GD_MARPINO_VERBOSE"))
        printf("%s %s: %d swings, walk %.2f-%.2f s\n", marpino_trials[tr], s ? "right" : "left", ref[s].nsw,
               ref[s].lift - rec.in.t0, ref[s].land - rec.in.t0);
      nref_hs += ref[s].nhs - ref[s].untimed_hs, nref_to += ref[s].nto, untimed += ref[s].untimed_hs;
      for (int k = 0; k < ref[s].nto; k++)
        for (int q = 1; q < NTHR; q++) {
          double d = ref[s].to[q][k] - ref[s].to[0][k];
          if (isnan(d)) continue;
          shift_sum[q] += d, shift_n[q]++;
          shift_max[q] = fmax(shift_max[q], fabs(d));
        }
    }
    /* the two variants: thigh + shank, shank alone (raw axes, found blind) */
    for (int v = 0; v < NVAR; v++) {
      gdGaitInput in = rec.in;
      for (int s = 0; s < 2; s++) {
        if (v < 3) in.gyro[s][GD_FOOT] = NULL, in.naxes[s][GD_FOOT] = 0;
        if (v >= 1 && v != 5) in.gyro[s][GD_THIGH] = NULL, in.naxes[s][GD_THIGH] = 0;
        if (v == 3) in.gyro[s][GD_SHANK] = NULL, in.naxes[s][GD_SHANK] = 0;
      }
      gdGaitResult r;
      gdGaitAcc acc = {{{NULL}}};
      for (int s = 0; s < 2; s++) acc.acc[s][GD_SHANK] = rec.acc[s][GD_SHANK];
      st = v == 2 ? gd_gait_analyze_acc(&r, &in, &acc, NULL) : gd_gait_analyze(&r, &in, NULL);
      GD_CHECK_MSG(st == GD_OK, "%s variant %d: %s", marpino_trials[tr], v, gd_status_str(st));
      if (st != GD_OK) continue;
      if (v == 0) { /* every sensor as read (the shipped map: feet too): the events come from the shanks */
        gdGaitResult rf;
        gdGaitSettings gf = gd_gait_default_settings;
        GD_CHECK_EQ_INT(gd_gait_analyze(&rf, &rec.in, NULL), GD_OK);
        full_same += same_hs_ms(&rf, &r);
        gd_gait_free(&rf);
        gf.events_from = GD_FOOT; /* on request from the feet: the foot IMUs' row below */
        GD_CHECK_EQ_INT(gd_gait_analyze(&rf, &rec.in, &gf), GD_OK);
        full_foot += rf.event_segment[0] == GD_FOOT && rf.event_segment[1] == GD_FOOT;
        gd_gait_free(&rf);
      }
      /* the toe-off markers are points after the shank's pre-swing valley: with a thigh the
       * detector's toe-off is the knee marker, so the valleys come from a run without it */
      gdGaitResult rv;
      gdGaitSettings gv = gd_gait_default_settings;
      gv.to_knee = 0;
      st = v == 0 ? gd_gait_analyze(&rv, &in, &gv) : GD_OK;
      GD_CHECK_MSG(st == GD_OK, "%s without the knee toe-off: %s", marpino_trials[tr], gd_status_str(st));
      if (st != GD_OK) {
        gd_gait_free(&r);
        continue;
      }
      /* the strides are assembled from the events as returned (refined or not) */
      for (size_t j = 0; j < r.nst; j++) {
        int found = 0;
        for (size_t e = 0; e < r.nev; e++)
          found |= r.ev[e].type == GD_EVENT_HS && r.ev[e].side == r.st[j].side && r.ev[e].time == r.st[j].hs_time;
        GD_CHECK(found);
      }
      for (int s = 0; s < 2; s++) {
        const footRef* R = &ref[s];
        if (R->nsw < 2) continue;
        double mhs[MAXREF], mto[MAXREF];
        stats f = {0}; /* this foot's heel strikes: its own offset and the scatter about it */
        double term;
        score_hs(&f, &r, s, R, 0.05, 0.15, 0.2, mhs, &term);
        tom_add(&term_hs[v], 0, term - R->land);
        merge(&hs[v], &f);
        int foot = (int)tr * 2 + s;
        for (int k = 0; k < R->nhs && v == 1; k++) shank_hs[s][k] = mhs[k];
        if (v == 3) hat_add(hs_hat[1], st_hat[1], foot, shank_hs[s], R->hs, mhs, R->nhs); /* the foot IMU third */
        for (int q = 0; q <= NHSQ; q++) {
          const double* at = q ? R->hs_at[q - 1] : R->hs;
          for (int k = 0; k < R->nhs && v == 1; k++) tom_add(&lvl[q], foot, isnan(at[k]) ? NAN : mhs[k] - at[k]);
          if (v == 3) hat_add(lvl_hat[q], lvl_st[q], foot, shank_hs[s], at, mhs, R->nhs);
        }
        if (v == 1 && f.n) {
          double lag = 0, imp[MAXREF];
          int nl = 0;
          for (int k = 0; k < R->nhs; k++) {
            imp[k] = NAN;
            if (isnan(mhs[k]) || isnan(R->hs[k])) continue;
            double l = impact_peak_lag(rec.acc[s][GD_SHANK], r.n, r.t0, r.rate_hz, mhs[k]);
            lag += l, nl++, imp[k] = mhs[k] + l;
          }
          hat_add(hs_hat[0], st_hat[0], foot, mhs, R->hs, imp, R->nhs); /* the shank accelerometer third */
          off_pr[nfoot] = f.sum / f.n, off_acc[nfoot] = lag / nl, nfoot++;
          floor_sum += fabs(f.sum), floor_n += f.n;
        }
        if (f.n) {
          double m = f.sum / f.n;
          foot_lo[v] = fmin(foot_lo[v], m), foot_hi[v] = fmax(foot_hi[v], m);
          within_ss[v] += f.sum2 - f.n * m * m, within_df[v] += f.n - 1;
        }
        score(&to[v][0], &r, s, GD_EVENT_TO, R->to[0], R->nto, R->first_land, R->land, 0.3, mto);
        if (v <= 1) {
          /* the valley run's toe-offs, matched to the reference as the main run's are */
          double vto[MAXREF];
          stats dummy = {0};
          if (v == 0) score(&dummy, &rv, s, GD_EVENT_TO, R->to[0], R->nto, R->first_land, R->land, 0.3, vto);
          foot_markers(mk[v][s], v == 0 ? &rv : &r, s, v, v == 0 ? vto : mto, R->nto);
          for (int k = 0; k < R->nto; k++)
            for (int m = 0; m < TOM_N; m++)
              for (int q = 0; q < NTHR; q++) tom_add(&tom_st[v][m][q], foot, mk[v][s][k][m] - R->to[q][k]);
        }
        for (int k = 0; k < R->nto && v == 3; k++)
          for (int u = 0; u < 2; u++)
            for (int m = 0; m < TOM_N; m++) tom_add(&tom_st[u][m][NTHR], foot, mk[u][s][k][m] - mto[k]);
        /* the shank's toe-offs against the foot IMU's (foot rules) at the same contacts */
        for (int k = 0; k < R->nto; k++) {
          if (v == 1) shank_to[s][k] = mto[k];
          if (v == 3 && !isnan(mto[k]) && !isnan(shank_to[s][k])) add_err(&to_vs_foot, shank_to[s][k] - mto[k]);
        }
        for (int q = 1; q < NTHR; q++) {
          stats other = {0};
          score(&other, &r, s, GD_EVENT_TO, R->to[q], R->nto, R->first_land, R->land, 0.3, mto);
          merge(&to[v][q], &other);
          for (int k = 0; k < R->nto && v == 3; k++) tom_add(&foot_p[q], foot, mto[k] - R->to[q][k]);
        }
        for (int k = 0; k + 1 < R->nhs; k++) {
          if (v == 0 && !isnan(R->hs[k]) && !isnan(R->hs[k + 1])) nstride_ref++;
          if (isnan(mhs[k]) || isnan(mhs[k + 1])) continue;
          double e = (mhs[k + 1] - mhs[k]) - (R->hs[k + 1] - R->hs[k]);
          stt[v].st_abs += fabs(e), stt[v].st_n++;
          if (nst_err[v] < MAXST) st_err[v][nst_err[v]] = fabs(e), st_first[v][nst_err[v]++] = k == 0;
        }
      }
      gd_gait_free(&r);
      if (v == 0) gd_gait_free(&rv);
    }
    gd_table_free(t);
    gd_gait_recording_free(&rec);
  }

  printf("Marpino young, %zu walks: reference %d heel strikes (%d contacts too weak to time), %d toe-offs, "
         "%d strides\n", MARPINO_NTRIAL, nref_hs, untimed, nref_to, nstride_ref);
  for (int q = 1; q < NTHR; q++)
    printf("  toe-off reference at %.0f %% instead of 10 %%: mean shift %+.1f ms, largest %.1f ms\n",
           100 * to_thr[q], 1e3 * shift_sum[q] / (shift_n[q] ? shift_n[q] : 1), 1e3 * shift_max[q]);
  static const char* const vname[NVAR] = {"thigh + shank", "shank only",
                                          "shank only, heel strikes refined by the shank accelerometer's impact",
                                          "foot IMUs, foot rules (the pressure's own sensor; not a shank result)",
                                          "shank + foot, no thigh (events from the shank, toe-offs from the foot)",
                                          "every sensor (the shipped map): toe-offs the knee's and the foot's mean"};
  for (int v = 0; v < NVAR; v++) {
    printf("%s:\n", vname[v]);
    print_stats("  ", "HS", &hs[v]);
    printf("  HS per foot: mean error %+.1f to %+.1f ms over the 38 feet, SD within a foot %.1f ms\n",
           1e3 * foot_lo[v], 1e3 * foot_hi[v], 1e3 * sqrt(within_ss[v] / (within_df[v] ? within_df[v] : 1)));
    print_stats("  ", "TO (10 % release)", &to[v][0]);
    for (int q = 1; q < NTHR; q++) {
      char what[64];
      snprintf(what, sizeof what, "TO (%.0f %% release)", 100 * to_thr[q]);
      print_stats("  ", what, &to[v][q]);
    }
    /* where the stride-time error sits: each foot's first stride (from the first contact after the
     * initiation step) against the others */
    double later = 0;
    int nlater = 0;
    for (int j = 0; j < nst_err[v]; j++)
      if (!st_first[v][j]) later += st_err[v][j], nlater++;
    printf("  stride time: n %d, mean |error| %.1f ms, median %.1f ms, p90 %.1f ms; without each foot's first "
           "stride: n %d, mean |error| %.1f ms\n", stt[v].st_n, 1e3 * stt[v].st_abs / (stt[v].st_n ? stt[v].st_n : 1),
           1e3 * quantile(st_err[v], (size_t)nst_err[v], 0.5), 1e3 * quantile(st_err[v], (size_t)nst_err[v], 0.9),
           nlater, 1e3 * later / (nlater ? nlater : 1));
    GD_CHECK(nst_err[v] == stt[v].st_n && nst_err[v] > 0);
    tomSummary tm = tom_summary(&term_hs[v]);
    printf("  termination contacts (the final landings, not scored): a heel strike on %d of the 38 feet, from the "
           "final swing's end in the pressure %+.0f ms (%+.0f to %+.0f)\n", tm.n, 1e3 * tm.bias, 1e3 * term_hs[v].emin,
           1e3 * term_hs[v].emax);
  }
  printf("every sensor as read (feet too): heel strikes and mid-swings identical to thigh + shank on %d of %zu walks; "
         "with events_from = GD_FOOT from the feet on %d\n", full_same, MARPINO_NTRIAL, full_foot);
  GD_CHECK_EQ_INT(full_same, (int)MARPINO_NTRIAL);
  GD_CHECK_EQ_INT(full_foot, (int)MARPINO_NTRIAL);
  /* the heel strike's per-foot offset is no artefact of where the rise is timed */
  printf("the heel pressure's rise timed otherwise, shank only (bias / SD within a foot / SD of the feet's means, ms; "
         "own SD of the pressure's timing in the hat with the foot IMU, all and within a foot):\n");
  for (int q = 0; q <= NHSQ; q++) {
    tomSummary t = tom_summary(&lvl[q]);
    tomSummary ab = tom_summary(&lvl_hat[q][0]), ac = tom_summary(&lvl_hat[q][1]), bc = tom_summary(&lvl_hat[q][2]);
    double x[2][3];
    hat3(x, &ab, &ac, &bc);
    char name[32];
    snprintf(name, sizeof name, q ? "%.0f %% of the rise" : "onset (the reference)", q ? 100 * hs_q[q - 1] : 0.0);
    printf("  %-22s n %3d: %+6.1f / %4.1f / %4.1f; hat %4.1f (%4.1f)\n", name, t.n, 1e3 * t.bias, 1e3 * t.within,
           1e3 * t.across, 1e3 * x[0][1], 1e3 * x[1][1]);
    GD_CHECK_MSG(t.n >= 140 && t.across > 0.018 && x[0][1] > 0.015, "%s: feet's means %.1f ms, hat %.1f ms", name,
                 1e3 * t.across, 1e3 * x[0][1]);
  }
  printf("per foot (%d feet), SD across feet of the mean offset of the shank gyroscope's heel strike: from the heel "
         "pressure %.1f ms, from the shank accelerometer's impact peak %.1f ms\n",
         nfoot, 1e3 * sd_of(off_pr, nfoot), 1e3 * sd_of(off_acc, nfoot));
  printf("shank-only toe-offs against the foot IMU's (foot rules, docs/gyro.md §3.2) at the same %d contacts: "
         "bias %+.1f ms, SD %.1f ms\n", to_vs_foot.n, 1e3 * bias(&to_vs_foot), 1e3 * sd(&to_vs_foot));
  printf("  shank only with each foot's mean offset and no scatter within a foot: HS mean |error| %.1f ms\n",
         1e3 * floor_sum / (floor_n ? floor_n : 1));
  /* the toe-off markers: bias / SD (SD within a foot / SD of the feet's means), ms */
  tomSummary ts[2][TOM_N][NTHR + 1];
  static const int qs[4] = {0, 2, 3, NTHR};
  printf("toe-off markers, bias / SD (SD within a foot / across the feet's means), ms, against the toe release at "
         "10 %%, 20 %%, 30 %% and the foot IMU's toe-off (foot rules):\n");
  for (int u = 0; u < 2; u++) {
    printf("  %s:\n", vname[u]);
    for (int m = 0; m < TOM_N; m++) {
      for (int q = 0; q <= NTHR; q++) ts[u][m][q] = tom_summary(&tom_st[u][m][q]);
      if (!ts[u][m][0].n) continue;
      printf("    %-23s n %3d", tom_name[m], ts[u][m][0].n);
      for (int j = 0; j < 4; j++) {
        const tomSummary* x = &ts[u][m][qs[j]];
        printf(" | %+6.1f / %4.1f (%4.1f / %4.1f)", 1e3 * x->bias, 1e3 * x->sd, 1e3 * x->within, 1e3 * x->across);
      }
      printf("\n");
    }
  }
  /* three-cornered hat: three time series with independent errors give each one's own variance from
   * their pairwise differences (marker - 30 % release, marker - foot rule, foot rule - 30 % release) */
  tomSummary fp30 = tom_summary(&foot_p[3]);
  printf("  foot IMU's toe-off (foot rules) against the 30 %% release: n %d, %+.1f / %.1f ms (%.1f / %.1f)\n", fp30.n,
         1e3 * fp30.bias, 1e3 * fp30.sd, 1e3 * fp30.within, 1e3 * fp30.across);
  double own[2][TOM_N][2]; /* [variant][marker][all, within a foot], s */
  printf("three-cornered hat (marker, 30 %% toe release, foot IMU's toe-off; independent errors assumed), ms: "
         "own SD of the marker, of the release, of the foot rule (within a foot in brackets):\n");
  for (int u = 0; u < 2; u++)
    for (int m = 0; m < TOM_N; m++) {
      if (!ts[u][m][3].n) continue;
      double x[2][3]; /* [all, within][marker, release, foot] SDs */
      hat3(x, &ts[u][m][3], &ts[u][m][NTHR], &fp30);
      for (int j = 0; j < 2; j++) own[u][m][j] = x[j][0];
      printf("  %-13s %-23s %5.1f (%4.1f) | %5.1f (%4.1f) | %5.1f (%4.1f)\n", u ? "shank only" : "thigh + shank",
             tom_name[m], 1e3 * x[0][0], 1e3 * x[1][0], 1e3 * x[0][1], 1e3 * x[1][1], 1e3 * x[0][2], 1e3 * x[1][2]);
    }
  /* the same for the heel strikes: where the scatter against the heel pressure comes from */
  printf("three-cornered hat of the heel strikes (independent errors assumed), ms: own SD (within a foot):\n");
  static const char* const hat_name[2] = {"shank accelerometer's impact peak", "foot IMU's heel strike (foot rules)"};
  for (int h = 0; h < 2; h++) {
    tomSummary ab = tom_summary(&hs_hat[h][0]), ac = tom_summary(&hs_hat[h][1]), bc = tom_summary(&hs_hat[h][2]);
    double x[2][3], y[2][3];
    hat3(x, &ab, &ac, &bc);
    printf("  shank gyroscope (shank only) %5.1f (%4.1f) | heel pressure onset %5.1f (%4.1f) | %s %5.1f (%4.1f); "
           "n %d\n", 1e3 * x[0][0], 1e3 * x[1][0], 1e3 * x[0][1], 1e3 * x[1][1], hat_name[h], 1e3 * x[0][2],
           1e3 * x[1][2], ab.n);
    tomSummary sab = tom_summary(&st_hat[h][0]), sac = tom_summary(&st_hat[h][1]), sbc = tom_summary(&st_hat[h][2]);
    hat3(y, &sab, &sac, &sbc);
    printf("    their stride times: own SD %5.1f (%4.1f) | %5.1f (%4.1f) | %5.1f (%4.1f); n %d\n", 1e3 * y[0][0],
           1e3 * y[1][0], 1e3 * y[0][1], 1e3 * y[1][1], 1e3 * y[0][2], 1e3 * y[1][2], sab.n);
    /* today: the pressure's stride times scatter 21.7 / 17.3 ms, the gyroscope's 11.5 / 2.7 ms */
    GD_CHECK_MSG(sab.n >= 95 && y[0][1] > 1.5 * y[0][0] && y[0][1] > 0.015,
                 "stride-time hat with the %s: gyroscope %.1f ms, pressure %.1f ms", hat_name[h], 1e3 * y[0][0],
                 1e3 * y[0][1]);
    /* today: the gyroscope's own SD 9.6 / 11.3 ms, the pressure's 26.8 / 20.0 ms */
    GD_CHECK_MSG(ab.n >= 130 && x[0][0] < 0.0135 && x[0][1] > 1.5 * x[0][0],
                 "heel-strike hat with the %s: gyroscope %.1f ms, pressure %.1f ms", hat_name[h], 1e3 * x[0][0],
                 1e3 * x[0][1]);
  }
  /* the reference itself: at most the 144 contacts PROVENANCE counts in the walks, most of them */
  GD_CHECK(nref_hs + untimed >= 140 && nref_hs + untimed <= 144);
  GD_CHECK(nstride_ref >= 100);
  /* what holds today (docs/gyro.md §4.2), as regression bounds; the goals (HS <= 10 ms,
   * |bias| <= 5 ms, stride time <= 5 ms, TO SD <= 20 ms) are not met: the per-foot offsets between
   * the shank and the heel pressure alone give ~17 ms mean |error| (§4.2) */
  for (int v = 0; v < 3; v++) {
    GD_CHECK(hs[v].missed == 0 && to[v][0].missed == 0 && to[v][0].extra == 0);
    GD_CHECK(fabs(bias(&hs[v])) < 0.0065);
    GD_CHECK(stt[v].st_n >= 100);
    GD_CHECK(sd(&to[v][0]) < 0.053);
  }
  /* no extra heel strike (with thigh + shank, 20180713_3's termination contact, a slow toe-first
   * final landing, is found 381 ms before the final swing ends in the pressure: the final swing's
   * first heel strike, not an extra one) */
  GD_CHECK(hs[0].extra == 0 && hs[1].extra == 0 && hs[2].extra == 0);
  GD_CHECK(mean_abs(&hs[0]) < 0.021 && mean_abs(&hs[1]) < 0.020);
  GD_CHECK(stt[0].st_abs / stt[0].st_n < 0.0145 && stt[1].st_abs / stt[1].st_n < 0.014);
  /* the accelerometer's impact: closer heel strikes, steadier stride times than the gyroscope alone */
  GD_CHECK(mean_abs(&hs[2]) < 0.0195 && mean_abs(&hs[2]) < mean_abs(&hs[1]));
  GD_CHECK(stt[2].st_abs / stt[2].st_n < 0.0105);
  /* shank + foot without a thigh: the shank's heel strikes exactly, the foot's toe-offs (today
   * +6.3 / 25.4 ms against the 30 % release, the shank's valley -18.9 / 35.0 ms), none missed or
   * extra from 10 to 30 % */
  GD_CHECK(hs[4].n == hs[1].n && hs[4].sum == hs[1].sum && hs[4].missed == 0 && hs[4].extra == 0);
  for (int q = 0; q < NTHR; q++)
    if (to_thr[q] >= 0.10) GD_CHECK(to[4][q].missed == 0 && to[4][q].extra == 0);
  GD_CHECK(fabs(bias(&to[4][3])) < 0.010 && sd(&to[4][3]) < sd(&to[1][3]) - 0.007);
  /* every sensor: the thigh + shank heel strikes exactly, the toe-offs the mean of the knee's marker and
   * the foot's toe-off (today +6.5 / 20.0 ms against the 30 % release, the knee's alone +5.4 / 22.5 ms),
   * none missed or extra from 10 to 30 % */
  GD_CHECK(hs[5].n == hs[0].n && hs[5].sum == hs[0].sum && hs[5].missed == 0 && hs[5].extra == 0);
  for (int q = 0; q < NTHR; q++)
    if (to_thr[q] >= 0.10) GD_CHECK(to[5][q].missed == 0 && to[5][q].extra == 0);
  GD_CHECK_MSG(fabs(bias(&to[5][3])) < 0.010 && sd(&to[5][3]) < 0.0215 && sd(&to[5][3]) < sd(&to[0][3]) - 0.0015,
               "every sensor, TO at 30 %%: %+.1f / %.1f ms", 1e3 * bias(&to[5][3]), 1e3 * sd(&to[5][3]));
  /* the two shank sensors agree foot by foot far better than either agrees with the heel pressure */
  GD_CHECK(nfoot == 38 && sd_of(off_acc, nfoot) < 0.5 * sd_of(off_pr, nfoot));
  /* toe-off markers (docs/gyro.md §4.2): every one found at every contact; the valley is the detector's
   * toe-off; regression bounds on the measured values */
  for (int u = 0; u < 2; u++)
    for (int m = 0; m < TOM_N - (u == 1); m++)
      GD_CHECK_MSG(ts[u][m][0].n == to[u][0].n && ts[u][m][NTHR].n == to_vs_foot.n, "%s: %d", tom_name[m], ts[u][m][0].n);
  GD_CHECK(fabs(ts[1][TOM_VALLEY][0].bias - bias(&to[1][0])) < 1e-9 && fabs(ts[1][TOM_VALLEY][0].sd - sd(&to[1][0])) < 1e-9);
  /* with a thigh the detector's toe-off is the knee marker (gdGaitSettings.to_knee) */
  GD_CHECK(fabs(ts[0][TOM_KNEE][0].bias - bias(&to[0][0])) < 1e-9 && fabs(ts[0][TOM_KNEE][0].sd - sd(&to[0][0])) < 1e-9);
  /* thigh + shank, the knee's flexion-rate peak: near zero offset from the 30 % release and from the
   * foot IMU's toe-off, with a smaller SD than the valley's against both */
  const tomSummary *k30 = &ts[0][TOM_KNEE][3], *kf = &ts[0][TOM_KNEE][NTHR];
  GD_CHECK(fabs(k30->bias) < 0.010 && k30->sd < 0.024 && k30->within < 0.013);
  GD_CHECK(k30->sd < ts[0][TOM_VALLEY][3].sd - 0.008 && ts[0][TOM_KNEE][0].sd < ts[0][TOM_VALLEY][0].sd - 0.006);
  GD_CHECK(fabs(kf->bias) < 0.006 && kf->sd < 0.030 && kf->sd < ts[0][TOM_VALLEY][NTHR].sd - 0.008);
  GD_CHECK(own[0][TOM_KNEE][0] < 0.020 && own[0][TOM_KNEE][0] < own[1][TOM_VALLEY][0] - 0.010);
  /* shank only: the zero crossing is the steadiest shank marker, ~0.1 s after the 30 % release */
  const tomSummary* z30 = &ts[1][TOM_ZC][3];
  GD_CHECK(z30->sd < 0.027 && z30->within < 0.014 && z30->bias > 0.090);
  for (int m = 0; m < TOM_N - 1; m++) GD_CHECK_MSG(ts[1][m][3].sd > 0.025, "%s: SD %.4f s", tom_name[m], ts[1][m][3].sd);
  return gd_test_result();
}
