/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: whole-trial inverse dynamics: zero-lag low-pass of the angles,
 * finite-difference rates, per-sample gd_inverse (include/gaitdyn/trial/trial.h).
 * Analysis layer: allocates through gdi_malloc. */
#include <math.h>
#include <string.h>

#include "gaitdyn/core/dynamics.h"
#include "gaitdyn/core/filter.h"
#include "gaitdyn/gyro/filter_zerolag.h"
#include "gaitdyn/core/kinematics.h"
#include "gaitdyn/trial/trial.h"
#include "core/internal.h"

const gdTrialSettings gd_trial_default_settings = {
    .cutoff_hz = 6.0, /* Hz */
    .order = 2,       /* per pass */
    .uniform_tol = 0.05,
};

#define NARRAYS 13

void gd_trial_free(gdTrial* t) {
  if (!t) return;
  double** a[NARRAYS] = {&t->time,      &t->qt,       &t->qs,       &t->knee,     &t->qdt,
                         &t->qds,       &t->qddt,     &t->qdds,     &t->tau_hip,  &t->tau_knee,
                         &t->tau_damper, &t->hip_acc_x, &t->hip_acc_y};
  for (int i = 0; i < NARRAYS; i++) gdi_free(*a[i]);
  memset(t, 0, sizeof *t);
  gdi_warnings_clear(t->warning);
}

/* allocate the n-sample arrays of t */
static gdStatus alloc_trial(gdTrial* t, size_t n) {
  double** a[NARRAYS] = {&t->time,      &t->qt,       &t->qs,       &t->knee,     &t->qdt,
                         &t->qds,       &t->qddt,     &t->qdds,     &t->tau_hip,  &t->tau_knee,
                         &t->tau_damper, &t->hip_acc_x, &t->hip_acc_y};
  for (int i = 0; i < NARRAYS; i++) {
    *a[i] = gdi_calloc(n, sizeof(double));
    if (!*a[i]) return GD_ERR_NOMEM;
  }
  t->n = n;
  return GD_OK;
}

/* inputs finite, time strictly increasing, sampling uniform enough */
static gdStatus check_inputs(const gdTrialSettings* s, size_t n, const double* time,
                             const double* qt, const double* qs, const gdTrialInputs* in,
                             const char* what, double* rate, char* err, size_t err_sz) {
  for (size_t i = 0; i < n; i++) {
    GD_RETURN_IF(!isfinite(time[i]), GD_ERR_NONFINITE, err, err_sz,
                 "sample %zu: time is not a finite number", i);
    GD_RETURN_IF(!isfinite(qt[i]) || !isfinite(qs[i]), GD_ERR_NONFINITE, err, err_sz,
                 "sample %zu (t = %g s): %s is not a finite number", i, time[i], what);
    GD_RETURN_IF(i > 0 && !(time[i] > time[i - 1]), GD_ERR_DOMAIN, err, err_sz,
                 "sample %zu: time %g s does not increase (previous %g s)", i, time[i],
                 time[i - 1]);
    /* a finite but absurd angle (1e308) would overflow the filter and the
     * differences into Inf at every sample; name the sample where it is */
    GD_RETURN_IF(fabs(qt[i]) > GD_TRIAL_ANGLE_MAX || fabs(qs[i]) > GD_TRIAL_ANGLE_MAX,
                 GD_ERR_DOMAIN, err, err_sz,
                 "sample %zu (t = %g s): %s of %g rad is beyond +-%g rad (not a leg angle)", i,
                 time[i], what, fabs(qt[i]) > fabs(qs[i]) ? qt[i] : qs[i],
                 GD_TRIAL_ANGLE_MAX);
    if (in) {
      GD_RETURN_IF((in->hip_acc_x && !isfinite(in->hip_acc_x[i])) ||
                       (in->hip_acc_y && !isfinite(in->hip_acc_y[i])) ||
                       (in->valve && !isfinite(in->valve[i])),
                   GD_ERR_NONFINITE, err, err_sz,
                   "sample %zu (t = %g s): hip acceleration or valve is not a finite number", i,
                   time[i]);
    }
  }
  const double dt = (time[n - 1] - time[0]) / (double)(n - 1);
  *rate = 1.0 / dt;
  if (s->cutoff_hz > 0.0) {
    /* the Butterworth design assumes one sampling rate */
    for (size_t i = 1; i < n; i++) {
      const double dev = fabs((time[i] - time[i - 1]) - dt) / dt;
      GD_RETURN_IF(dev > s->uniform_tol, GD_ERR_DOMAIN, err, err_sz,
                   "sample %zu (t = %g s): sampling interval %g s differs from the mean %g s by "
                   "%.0f %%; filtering needs uniform sampling (resample, or use cut-off 0)",
                   i, time[i], time[i] - time[i - 1], dt, 100.0 * dev);
    }
    GD_RETURN_IF(s->cutoff_hz >= 0.5 * *rate, GD_ERR_DOMAIN, err, err_sz,
                 "cut-off %g Hz is not below half the sampling rate (%g Hz)", s->cutoff_hz,
                 0.5 * *rate);
  }
  return GD_OK;
}

/* least-squares quadratic through the first sample: y ≈ y0 + c1 u + c2 u²
   over y[0..m-1] at u = 0..m-1 (coef = {y0, c1, c2}) */
static void quad_fit(double coef[3], const double* y, size_t m) {
  double s2 = 0, s3 = 0, s4 = 0, b1 = 0, b2 = 0;
  for (size_t i = 1; i < m; i++) {
    const double u = (double)i, u2 = u * u, r = y[i] - y[0];
    s2 += u2; s3 += u2 * u; s4 += u2 * u2;
    b1 += u * r; b2 += u2 * r;
  }
  const double det = s2 * s4 - s3 * s3;
  coef[0] = y[0];
  coef[1] = (b1 * s4 - b2 * s3) / det;
  coef[2] = (s2 * b2 - s3 * b1) / det;
}

static double quad_at(const double c[3], double u) { return c[0] + c[1] * u + c[2] * u * u; }

/* one angle: ends continued by pad samples, zero-lag low-pass of the whole,
   derivatives on the extended grid (central differences also at the data's
   first and last samples), and the data part copied out into y, yd, ydd.
   The continuation is an odd reflection about the least-squares quadratic p
   through the fit samples nearest the end: x(−k) = p(−k) − (x(k) − p(k)).
   It keeps value, slope and curvature at the end and is exact for a cubic
   (a plain odd reflection flips the curvature and biases accelerations at
   the ends). pad = 0: no filter, one-sided differences at the ends. work
   holds 4 (n + 2 pad) doubles; pad < n. */
static gdStatus smooth(double* y, double* yd, double* ydd, const double* t, const double* x,
                       size_t n, const gdTrialSettings* s, double rate, size_t pad, size_t fit,
                       double* work) {
  const size_t ne = n + 2 * pad;
  double *e = work, *te = work + ne, *ed = work + 2 * ne, *edd = work + 3 * ne;
  const double dt = 1.0 / rate;
  /* extended time and signal */
  memcpy(e + pad, x, n * sizeof(double));
  memcpy(te + pad, t, n * sizeof(double));
  if (pad > 0) {
    double ch[3], ct[3], rev[64] = {0}; /* fit <= 64 (end_fit) */
    quad_fit(ch, x, fit); /* u = i: forward in time from the first sample */
    for (size_t i = 0; i < fit; i++) rev[i] = x[n - 1 - i];
    quad_fit(ct, rev, fit); /* u = i: backward in time from the last sample */
    for (size_t k = 1; k <= pad; k++) {
      const double dk = (double)k;
      e[pad - k] = quad_at(ch, -dk) - (x[k] - quad_at(ch, dk));
      e[pad + n - 1 + k] = quad_at(ct, -dk) - (x[n - 1 - k] - quad_at(ct, dk));
      te[pad - k] = t[0] - dk * dt;
      te[pad + n - 1 + k] = t[n - 1] + dk * dt;
    }
    GD_TRY(gd_filter_zerolag(e, e, ne, GD_LOWPASS, s->order, s->cutoff_hz, rate));
  }
  /* first and second derivative */
  GD_TRY(gd_filter_derivative(ed, te, e, ne));
  GD_TRY(gd_filter_derivative(edd, te, ed, ne));
  memcpy(y, e + pad, n * sizeof(double));
  memcpy(yd, ed + pad, n * sizeof(double));
  memcpy(ydd, edd + pad, n * sizeof(double));
  return GD_OK;
}

/* edge continuation: one cut-off period of padding, fitted over a quarter
   period (at least 5, at most 64 samples); none without a filter */
static void padding(const gdTrialSettings* s, double rate, size_t n, size_t* pad, size_t* fit) {
  *pad = *fit = 0;
  if (!(s->cutoff_hz > 0.0)) return;
  const double per = rate / s->cutoff_hz; /* samples per cut-off period */
  *pad = (size_t)ceil(per);
  if (*pad > n - 1) *pad = n - 1;
  *fit = (size_t)ceil(0.25 * per);
  if (*fit < 5) *fit = 5;
  if (*fit > 64) *fit = 64;
  if (*fit > n) *fit = n;
}

gdStatus gd_trial_inverse(gdTrial* res, const gdModel* m, const gdTrialSettings* s, size_t n,
                          const double* time, const double* qt, const double* qs,
                          const gdTrialInputs* in, char* err, size_t err_sz) {
  GD_RETURN_IF(!res, GD_ERR_ARG, err, err_sz, "trial: NULL result");
  memset(res, 0, sizeof *res);
  gdi_warnings_clear(res->warning);
  GD_RETURN_IF(!m || !time || !qt || !qs, GD_ERR_ARG, err, err_sz, "trial: NULL argument");
  if (!s) s = &gd_trial_default_settings;
  GD_RETURN_IF(!isfinite(s->cutoff_hz) || s->cutoff_hz < 0.0, GD_ERR_ARG, err, err_sz,
               "cut-off %g Hz: must be >= 0 (0 = no filter)", s->cutoff_hz);
  GD_RETURN_IF(s->order < 1 || s->order > GD_FILTER_MAX_ORDER, GD_ERR_ARG, err, err_sz,
               "filter order %d: must be 1..%d", s->order, GD_FILTER_MAX_ORDER);
  GD_RETURN_IF(n < 5, GD_ERR_NODATA, err, err_sz, "%zu samples: need at least 5", n);
  double rate = 0.0;
  GD_TRY(check_inputs(s, n, time, qt, qs, in, "angle", &rate, err, err_sz));

  gdStatus st = alloc_trial(res, n);
  if (st != GD_OK) {
    gd_trial_free(res);
    return gdi_errf(err, err_sz, st, "trial: out of memory");
  }
  res->rate_hz = rate;
  memcpy(res->time, time, n * sizeof(double));

  /* zero-lag low-pass of the angles with the ends continued about a local
     quadratic (one cut-off period of padding, fitted over a quarter period, at least
     5 samples; on a 1.3 Hz test motion at 100 Hz this halves the error of
     the first and last accelerations against a plain odd reflection),
     then the rates and accelerations by finite differences */
  size_t pad = 0, fit = 0;
  padding(s, rate, n, &pad, &fit);
  double* work = gdi_malloc(4 * (n + 2 * pad) * sizeof(double));
  st = work ? GD_OK : GD_ERR_NOMEM;
  if (st == GD_OK)
    st = smooth(res->qt, res->qdt, res->qddt, time, qt, n, s, rate, pad, fit, work);
  if (st == GD_OK)
    st = smooth(res->qs, res->qds, res->qdds, time, qs, n, s, rate, pad, fit, work);
  gdi_free(work);
  /* the hip acceleration used (0 for a fixed hip) */
  if (in && in->hip_acc_x) memcpy(res->hip_acc_x, in->hip_acc_x, n * sizeof(double));
  if (in && in->hip_acc_y) memcpy(res->hip_acc_y, in->hip_acc_y, n * sizeof(double));
  if (st != GD_OK) {
    gd_trial_free(res);
    return gdi_errf(err, err_sz, st, "filter/derivative (%g Hz at %g Hz): %s", s->cutoff_hz,
                    rate, gd_status_str(st));
  }

  /* inverse dynamics per sample */
  gdData d;
  gd_data_init(&d);
  for (size_t i = 0; i < n; i++) {
    d.index = (long)i;
    d.time = time[i];
    d.q[0] = res->qt[i];
    d.q[1] = res->qs[i];
    d.qd[0] = res->qdt[i];
    d.qd[1] = res->qds[i];
    d.qdd[0] = res->qddt[i];
    d.qdd[1] = res->qdds[i];
    d.hip_acc[0] = res->hip_acc_x[i];
    d.hip_acc[1] = res->hip_acc_y[i];
    d.valve = in && in->valve ? in->valve[i] : 1.0;
    st = gd_inverse(m, &d);
    if (st != GD_OK) {
      gd_trial_free(res);
      return gdi_errf(err, err_sz, st, "sample %zu (t = %g s): inverse dynamics: %s", i, time[i],
                      gd_status_str(st));
    }
    res->knee[i] = res->qt[i] + res->qs[i];
    res->tau_hip[i] = d.tau_hip;
    res->tau_knee[i] = d.tau_knee;
    res->tau_damper[i] = d.tau_damper;
    /* knee range and edge warnings */
    if (res->knee[i] < m->knee_min || res->knee[i] > m->knee_max)
      gdi_warning(res->warning, GD_WARN_KNEE_RANGE, (long)i);
    if (res->knee[i] < 0.0) gdi_warning(res->warning, GD_WARN_HYPEREXTENSION, (long)i);
    if (i < 2 || i + 2 >= n) gdi_warning(res->warning, GD_WARN_EDGE, (long)i);
  }
  /* warnings of the dynamics (valve clamping, ...) */
  for (int w = 0; w < GD_NWARNING; w++)
    gdi_warning_add(res->warning, (gdWarning)w, d.warning[w].count, d.warning[w].last_index);
  return GD_OK;
}

gdStatus gd_trial_inverse_joints(gdTrial* res, const gdModel* m, const gdTrialSettings* s,
                                 size_t n, const double* time, const double* hip_flexion,
                                 const double* knee_flexion, const double* pelvis_tilt,
                                 const gdTrialInputs* in, char* err, size_t err_sz) {
  GD_RETURN_IF(!res, GD_ERR_ARG, err, err_sz, "trial: NULL result");
  memset(res, 0, sizeof *res);
  GD_RETURN_IF(!hip_flexion || !knee_flexion, GD_ERR_ARG, err, err_sz, "trial: NULL argument");
  GD_RETURN_IF(n < 5, GD_ERR_NODATA, err, err_sz, "%zu samples: need at least 5", n);
  /* joint angles -> θt, θs */
  double* qt = gdi_malloc(2 * n * sizeof(double));
  GD_RETURN_IF(!qt, GD_ERR_NOMEM, err, err_sz, "trial: out of memory");
  double* qs = qt + n;
  for (size_t i = 0; i < n; i++) {
    double q[2];
    gd_kinematics_from_joints(q, hip_flexion[i], knee_flexion[i],
                              pelvis_tilt ? pelvis_tilt[i] : 0.0);
    qt[i] = q[0];
    qs[i] = q[1];
  }
  gdStatus st = gd_trial_inverse(res, m, s, n, time, qt, qs, in, err, err_sz);
  gdi_free(qt);
  return st;
}

gdStatus gd_trial_hip_acc(double* res, const gdTrialSettings* s, size_t n, const double* time,
                          const double* x, char* err, size_t err_sz) {
  GD_RETURN_IF(!res || !time || !x, GD_ERR_ARG, err, err_sz, "hip acceleration: NULL argument");
  if (!s) s = &gd_trial_default_settings;
  GD_RETURN_IF(!isfinite(s->cutoff_hz) || s->cutoff_hz < 0.0, GD_ERR_ARG, err, err_sz,
               "cut-off %g Hz: must be >= 0 (0 = no filter)", s->cutoff_hz);
  GD_RETURN_IF(s->order < 1 || s->order > GD_FILTER_MAX_ORDER, GD_ERR_ARG, err, err_sz,
               "filter order %d: must be 1..%d", s->order, GD_FILTER_MAX_ORDER);
  GD_RETURN_IF(n < 5, GD_ERR_NODATA, err, err_sz, "%zu samples: need at least 5", n);
  double rate = 0.0;
  /* the same checks as for the angles (x stands in for both) */
  GD_TRY(check_inputs(s, n, time, x, x, NULL, "hip position", &rate, err, err_sz));
  size_t pad, fit;
  padding(s, rate, n, &pad, &fit);
  double* work = gdi_malloc((4 * (n + 2 * pad) + 2 * n) * sizeof(double));
  GD_RETURN_IF(!work, GD_ERR_NOMEM, err, err_sz, "hip acceleration: out of memory");
  double *y = work + 4 * (n + 2 * pad), *yd = y + n;
  gdStatus st = smooth(y, yd, res, time, x, n, s, rate, pad, fit, work);
  gdi_free(work);
  GD_RETURN_IF(st != GD_OK, st, err, err_sz, "hip acceleration: %s", gd_status_str(st));
  return GD_OK;
}
