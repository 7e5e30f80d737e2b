/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of the whole-cycle three-segment inverse dynamics beside the
 * two-link model in the same run (figures only, no assertions): a synthetic
 * 100 Hz walking trial (five markers) with a 1000 Hz GRF through
 * gd_kinetics_compute (marker finding, filtering of markers and forces,
 * derivatives, Newton-Euler per frame); the Newton-Euler chain alone
 * (gd_ne_chain per frame); the two-link whole trial (gd_trial_inverse) and the
 * two-link batch kernel (gd_inverse_batch) on the same frames. Single thread,
 * thread CPU time, best of N. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_clock.h"
#include "gaitdyn/core/anthro.h"
#include "gaitdyn/core/dynamics.h"
#include "gaitdyn/core/newton_euler.h"
#include "gaitdyn/io/grf.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/trial/kinetics.h"
#include "gaitdyn/trial/trial.h"

static const double PI = 3.14159265358979323846;

/* segment angles about +z (foot, shank, thigh) and the hip of a walk at time t */
static void walk(double t, double hip[2], double phi[3]) {
  const double W = 2 * PI / 1.1;
  hip[0] = 1.2 * t + 0.03 * sin(W * t), hip[1] = 0.92 + 0.025 * cos(2 * W * t);
  static const double A[3] = {0.3, 0.5, 0.25}, B[3] = {-0.1, -PI / 2 - 0.2, -PI / 2 + 0.1}, P[3] = {0.0, 1.3, 0.4};
  for (int k = 0; k < 3; k++) phi[k] = B[k] + A[k] * sin(W * t + P[k]);
}

/* n frames at 100 Hz: time_s + RHJC, RKJC, RAJC, RHEE, RTOE _x_m/_y_m */
static gdTable* markers(size_t n) {
  static const char* const pt[5] = {"RHJC", "RKJC", "RAJC", "RHEE", "RTOE"};
  gdTable* t = NULL;
  if (gd_table_create(&t) != GD_OK) return NULL;
  gd_table_add_column(t, "time_s", NULL);
  for (int k = 0; k < 5; k++)
    for (int a = 0; a < 2; a++) {
      char nm[32];
      snprintf(nm, sizeof nm, "%s_%c_m", pt[k], a ? 'y' : 'x');
      gd_table_add_column(t, nm, NULL);
    }
  for (size_t i = 0; i < n; i++) {
    const double tt = 0.01 * (double)i;
    double hip[2], phi[3], row[11];
    walk(tt, hip, phi);
    const double knee[2] = {hip[0] + 0.44 * cos(phi[2]), hip[1] + 0.44 * sin(phi[2])};
    const double ank[2] = {knee[0] + 0.43 * cos(phi[1]), knee[1] + 0.43 * sin(phi[1])};
    const double heel[2] = {ank[0] - 0.05 * cos(phi[0]), ank[1] - 0.05 * sin(phi[0])};
    const double toe[2] = {heel[0] + 0.2 * cos(phi[0]), heel[1] + 0.2 * sin(phi[0])};
    const double* p[5] = {hip, knee, ank, heel, toe};
    row[0] = tt;
    for (int k = 0; k < 5; k++) row[1 + 2 * k] = p[k][0], row[2 + 2 * k] = p[k][1];
    gd_table_append_row(t, row, 0);
  }
  return t;
}

/* a GRF at 1000 Hz: stance 60 % of each 1.1 s cycle, COP rolling forward */
static void grf(gdGrf* g, size_t n) {
  memset(g, 0, sizeof *g);
  g->n = n;
  g->rate_hz = 1000.0;
  g->force = calloc(3 * n, sizeof(double));
  g->cop = calloc(3 * n, sizeof(double));
  g->up_axis = 1;
  for (size_t i = 0; i < n; i++) {
    const double ph = fmod(0.001 * (double)i, 1.1) / 1.1;
    double* F = g->force + 3 * i;
    double* c = g->cop + 3 * i;
    if (ph < 0.6) {
      F[1] = 750.0 * sin(PI * ph / 0.6) + 150.0 * sin(3 * PI * ph / 0.6);
      F[0] = -80.0 * sin(2 * PI * ph / 0.6);
      c[0] = 1.32 * (0.001 * (double)i - ph * 1.1) + 0.25 * ph / 0.6, c[1] = 0.0, c[2] = 0.0;
    } else {
      c[0] = c[1] = c[2] = NAN;
    }
  }
}

int main(void) {
  const size_t n = 1000; /* 10 s at 100 Hz */
  gdTable* t = markers(n);
  gdGrf g;
  grf(&g, 10 * n);
  if (!t || !g.force || !g.cop) return 1;
  gdKineticsSettings s = gd_kinetics_default_settings;
  s.body_mass = 75.0;
  gdKinetics k;
  char err[256];
  double sec, sink = 0;
  if (gd_kinetics_compute(&k, t, &g, &s, err, sizeof err) != GD_OK) {
    fprintf(stderr, "%s\n", err);
    return 1;
  }
  BENCH_BEST_OF(20, sec, {
    gd_kinetics_free(&k);
    gd_kinetics_compute(&k, t, &g, &s, err, sizeof err);
    sink += k.moment_Nm[GD_KNEE_FLEXION][n / 2];
  });
  const double sps_kin = (double)n / sec;
  printf("gd_kinetics_compute (10 s trial, 100 Hz markers, 1 kHz GRF): %8.3f ms, %8.3f M frames/s\n", 1e3 * sec,
         sps_kin / 1e6);

  /* the Newton-Euler chain alone, on the frames of the same motion */
  gdNeSegment seg[GD_NE_NSEG];
  for (int q = 0; q < GD_NE_NSEG; q++) {
    seg[q].mass = k.seg[q].mass, seg[q].inertia = k.seg[q].inertia;
    seg[q].com[0] = 0.1 * q, seg[q].com[1] = 0.3 * q, seg[q].com_acc[0] = 1, seg[q].com_acc[1] = -2;
    seg[q].ang_acc = 10, seg[q].prox[0] = 0.05 * q, seg[q].prox[1] = 0.4 * q + 0.1;
    seg[q].dist[0] = 0.05 * q - 0.05, seg[q].dist[1] = 0.4 * q - 0.3;
  }
  const size_t nchain = 4u << 20;
  BENCH_BEST_OF(5, sec, {
    gdNeLoad l = {{20, 700}, {0.1, 0}, 0};
    const double jv[3] = {1, -2, 0.5};
    gdNeChainResult r;
    for (size_t i = 0; i < nchain; i++) {
      l.force[1] = 700.0 + (double)(i & 63);
      gd_ne_chain(seg, &l, 9.81, jv, &r);
      sink += r.moment[GD_HIP_FLEXION];
    }
  });
  const double sps_chain = (double)nchain / sec;
  printf("gd_ne_chain (per frame, 3 segments + powers):              %8.1f M frames/s (%.1f ns/frame)\n",
         sps_chain / 1e6, 1e9 / sps_chain);

  /* the two-link model on the same frames: whole trial and batch */
  gdModel m;
  gd_model_init(&m);
  gd_anthro_model(&m, &gd_anthro_default_input, err, sizeof err);
  double *tm = malloc(n * sizeof(double)), *qt = malloc(n * sizeof(double)), *qs = malloc(n * sizeof(double));
  for (size_t i = 0; i < n; i++) {
    double hip[2], phi[3];
    tm[i] = 0.01 * (double)i;
    walk(tm[i], hip, phi);
    qt[i] = phi[2] + PI / 2, qs[i] = -PI / 2 - phi[1];
  }
  gdTrial tr;
  memset(&tr, 0, sizeof tr);
  BENCH_BEST_OF(20, sec, {
    gd_trial_free(&tr);
    gd_trial_inverse(&tr, &m, NULL, n, tm, qt, qs, NULL, err, sizeof err);
    sink += tr.n ? tr.tau_knee[n / 2] : 0;
  });
  const double sps_trial = (double)n / sec;
  printf("gd_trial_inverse (two-link, same 10 s trial):               %8.3f ms, %8.3f M frames/s\n", 1e3 * sec,
         sps_trial / 1e6);
  const size_t nb = 1u << 20;
  double* buf = malloc(8 * nb * sizeof(double));
  for (size_t i = 0; i < nb; i++) {
    const size_t j = i % n;
    buf[i] = tr.qt[j], buf[nb + i] = tr.qs[j], buf[2 * nb + i] = tr.qdt[j], buf[3 * nb + i] = tr.qds[j];
    buf[4 * nb + i] = tr.qddt[j], buf[5 * nb + i] = tr.qdds[j];
  }
  BENCH_BEST_OF(5, sec, gd_inverse_batch(&m, nb, buf, buf + nb, buf + 2 * nb, buf + 3 * nb, buf + 4 * nb,
                                        buf + 5 * nb, NULL, buf + 6 * nb, buf + 7 * nb));
  sink += buf[7 * nb + 5];
  const double sps_batch = (double)nb / sec;
  printf("gd_inverse_batch (two-link kernel, 1 M frames):             %8.1f M frames/s\n", sps_batch / 1e6);
  printf("ratios: whole trial two-link / three-segment %.2fx; kernel batch two-link / gd_ne_chain %.2fx; "
         "gd_ne_chain / whole-trial three-segment %.0fx\n",
         sps_trial / sps_kin, sps_batch / sps_chain, sps_chain / sps_kin);
  gd_trial_free(&tr);
  gd_kinetics_free(&k);
  gd_grf_free(&g);
  gd_table_free(t);
  free(tm), free(qt), free(qs), free(buf);
  return sink == 12345.678 ? 2 : 0;
}
