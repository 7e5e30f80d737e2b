/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: a swing with the thigh prescribed from a recording
 * (include/gaitdyn/trial/tune.h §1, docs/tune.md §1): the recorded swing made
 * ready (thigh at the half steps, target knee, the torque the knee would
 * need) and its simulation with the knee alone (gd_knee_step_rk4). */
#include <math.h>
#include <string.h>

#include "gaitdyn/core/damper.h"
#include "gaitdyn/core/knee_step.h"
#include "gaitdyn/trial/tune.h"
#include "core/internal.h"

#define DEG 0.017453292519943295

const gdTuneSettings gd_tune_default_settings = {
    .schedule = GD_TUNE_SINGLE,
    .npoints = 4,
    .rate_hz = 1000.0,
    .stop_k = 300.0,
    .stop_b = 5.0,
    .tol = 1e-5,
    .max_evals = 20000,
    .foot = {0.08, 0.15, 0.05},
    .ground = 0.0,
    .end_at_extension = 0,
};

static const char* const schedule_names[] = {"single", "flexion-extension", "points"};

const char* gd_tune_schedule_str(int schedule) {
  return schedule >= 0 && schedule <= GD_TUNE_POINTS ? schedule_names[schedule] : "unknown";
}

void gd_tune_swing_free(gdTuneSwing* sw) {
  if (!sw) return;
  gdi_free(sw->thigh);
  gdi_free(sw->thigh_rate);
  gdi_free(sw->thigh_acc);
  gdi_free(sw->target);
  gdi_free(sw->target_rate);
  gdi_free(sw->need_torque);
  memset(sw, 0, sizeof *sw);
}

/* index of the sample nearest to t */
static size_t nearest(const double* time, size_t n, double t) {
  size_t best = 0;
  for (size_t i = 1; i < n; i++)
    if (fabs(time[i] - t) < fabs(time[best] - t)) best = i;
  return best;
}

/* cubic Hermite value and slope at fraction w of an interval of length h
 * with end values y0, y1 and slopes d0, d1 */
static void hermite(double y0, double y1, double d0, double d1, double h, double w, double* y,
                    double* dy) {
  const double w2 = w * w, w3 = w2 * w;
  *y = (2 * w3 - 3 * w2 + 1) * y0 + (w3 - 2 * w2 + w) * h * d0 + (-2 * w3 + 3 * w2) * y1 +
       (w3 - w2) * h * d1;
  *dy = ((6 * w2 - 6 * w) * y0 + (3 * w2 - 4 * w + 1) * h * d0 + (-6 * w2 + 6 * w) * y1 +
         (3 * w2 - 2 * w) * h * d1) / h;
}

static gdStatus check_settings(const gdTuneSettings* s, char* err, size_t err_sz) {
  GD_RETURN_IF(!(s->rate_hz >= 10 && s->rate_hz <= 1e6), GD_ERR_ARG, err, err_sz,
               "tune: rate_hz: expected 10..1e6 Hz");
  GD_RETURN_IF(!(s->stop_k >= 0) || !(s->stop_b >= 0) || !isfinite(s->stop_k + s->stop_b),
               GD_ERR_ARG, err, err_sz, "tune: extension stop: expected stop_k, stop_b >= 0");
  GD_RETURN_IF(s->schedule < 0 || s->schedule > GD_TUNE_POINTS, GD_ERR_ARG, err, err_sz,
               "tune: schedule: expected single, flexion-extension or points");
  GD_RETURN_IF(s->schedule == GD_TUNE_POINTS && (s->npoints < 2 || s->npoints > GD_TUNE_MAX_POINTS),
               GD_ERR_ARG, err, err_sz, "tune: npoints: expected 2..%d", GD_TUNE_MAX_POINTS);
  GD_RETURN_IF(!(s->tol > 0 && s->tol < 0.1) || s->max_evals < 10, GD_ERR_ARG, err, err_sz,
               "tune: expected a tolerance in (0, 0.1) and max_evals >= 10");
  return GD_OK;
}

/* the thigh at the 2 nsteps + 1 half steps: Hermite through the samples */
static void fill_thigh(gdTuneSwing* sw, const gdTrial* tr, size_t i0) {
  const size_t per = 2 * (size_t)sw->sub;
  for (size_t j = 0; j <= 2 * sw->nsteps; j++) {
    size_t i = i0 + j / per;
    double w = (double)(j % per) / (double)per;
    if (i + 1 >= tr->n) i = tr->n - 2, w = 1.0; /* the last half step: the last sample */
    const double h = tr->time[i + 1] - tr->time[i];
    double y, dy, v, dv;
    hermite(tr->qt[i], tr->qt[i + 1], tr->qdt[i], tr->qdt[i + 1], h, w, &y, &dy);
    hermite(tr->qdt[i], tr->qdt[i + 1], tr->qddt[i], tr->qddt[i + 1], h, w, &v, &dv);
    (void)dv;
    sw->thigh[j] = y;
    sw->thigh_rate[j] = dy;
    sw->thigh_acc[j] = tr->qddt[i] + w * (tr->qddt[i + 1] - tr->qddt[i]);
  }
}

/* the recorded knee, the torque that follows it and its work */
static void fill_target(gdTuneSwing* sw, const gdTrial* tr, const gdModel* m, size_t i0) {
  double p_prev = 0;
  sw->target_peak = -INFINITY;
  for (size_t k = 0; k < sw->ntarget; k++) {
    const size_t i = i0 + k;
    const double kn = tr->qt[i] + tr->qs[i];
    const double kr = tr->qdt[i] + tr->qds[i], ka = tr->qddt[i] + tr->qdds[i];
    sw->target[k] = kn;
    sw->target_rate[k] = kr;
    /* knee row: d22 θ̈s − h cos θk θ̈t + h sin θk θ̇t² + g2 sin θs = τ */
    const double tau = m->d22 * (ka - tr->qddt[i]) - m->h * cos(kn) * tr->qddt[i] +
                       m->h * sin(kn) * tr->qdt[i] * tr->qdt[i] + m->g2 * sin(tr->qs[i]);
    sw->need_torque[k] = tau;
    const double p = tau * kr;
    if (k > 0) {
      const double h = tr->time[i] - tr->time[i - 1];
      sw->positive_work += 0.5 * (fmax(p, 0) + fmax(p_prev, 0)) * h;
      sw->negative_work += 0.5 * (fmin(p, 0) + fmin(p_prev, 0)) * h;
    }
    p_prev = p;
    if (kn > sw->target_peak) {
      sw->target_peak = kn;
      sw->t_target_peak = tr->time[i] - tr->time[i0];
    }
  }
}

/* the first sample after the knee's peak in [i0, i1] where it stops
 * extending (θ̇k >= 0), else i1 */
static size_t extension_end(const gdTrial* tr, size_t i0, size_t i1) {
  size_t ipk = i0;
  for (size_t i = i0; i <= i1; i++)
    if (tr->qt[i] + tr->qs[i] > tr->qt[ipk] + tr->qs[ipk]) ipk = i;
  for (size_t i = ipk + 1; i <= i1; i++)
    if (tr->qdt[i] + tr->qds[i] >= 0.0) return i;
  return i1;
}

gdStatus gd_tune_swing_prepare(gdTuneSwing* sw, const gdTrial* tr, const gdModel* m,
                               double t_to, double t_hs, const gdTuneSettings* s, char* err,
                               size_t err_sz) {
  GD_RETURN_IF(!sw, GD_ERR_ARG, err, err_sz, "tune: NULL swing");
  memset(sw, 0, sizeof *sw);
  GD_RETURN_IF(!tr || !m, GD_ERR_ARG, err, err_sz, "tune: NULL argument");
  if (!s) s = &gd_tune_default_settings;
  GD_TRY(check_settings(s, err, err_sz));
  GD_RETURN_IF(tr->n < 5 || !tr->time || !tr->qt || !tr->qs || !tr->qdt || !tr->qds ||
                   !tr->qddt || !tr->qdds,
               GD_ERR_NODATA, err, err_sz, "tune: the recording has fewer than 5 samples");
  GD_RETURN_IF(!isfinite(t_to) || !isfinite(t_hs) || !(t_hs > t_to), GD_ERR_ARG, err, err_sz,
               "tune: swing %.3f..%.3f s: expected toe-off before heel strike", t_to, t_hs);
  GD_RETURN_IF(t_to < tr->time[0] - 1e-9 || t_hs > tr->time[tr->n - 1] + 1e-9, GD_ERR_DOMAIN,
               err, err_sz, "tune: swing %.3f..%.3f s is not inside the recording (%.3f..%.3f s)",
               t_to, t_hs, tr->time[0], tr->time[tr->n - 1]);
  const size_t i0 = nearest(tr->time, tr->n, t_to);
  size_t i1 = nearest(tr->time, tr->n, t_hs);
  if (s->end_at_extension) i1 = extension_end(tr, i0, i1);
  GD_RETURN_IF(i1 < i0 + 4, GD_ERR_NODATA, err, err_sz,
               "tune: swing %.3f..%.3f s holds %zu samples, expected at least 5", t_to, t_hs,
               i1 >= i0 ? i1 - i0 + 1 : 0);
  for (size_t i = i0; i <= i1; i++)
    GD_RETURN_IF(!isfinite(tr->qt[i] + tr->qs[i] + tr->qdt[i] + tr->qds[i] + tr->qddt[i] +
                           tr->qdds[i]),
                 GD_ERR_NONFINITE, err, err_sz, "tune: the kinematics at %.4f s are not finite",
                 tr->time[i]);
  const double rec_dt = (tr->time[i1] - tr->time[i0]) / (double)(i1 - i0);
  sw->sub = (int)ceil(rec_dt * s->rate_hz - 1e-9);
  if (sw->sub < 1) sw->sub = 1;
  sw->dt = rec_dt / sw->sub;
  sw->t_to = tr->time[i0];
  sw->t_hs = tr->time[i1];
  sw->ntarget = i1 - i0 + 1;
  sw->nsteps = (i1 - i0) * (size_t)sw->sub;
  const size_t nh = 2 * sw->nsteps + 1;
  sw->thigh = gdi_malloc(nh * sizeof(double));
  sw->thigh_rate = gdi_malloc(nh * sizeof(double));
  sw->thigh_acc = gdi_malloc(nh * sizeof(double));
  sw->target = gdi_malloc(sw->ntarget * sizeof(double));
  sw->target_rate = gdi_malloc(sw->ntarget * sizeof(double));
  sw->need_torque = gdi_malloc(sw->ntarget * sizeof(double));
  if (!sw->thigh || !sw->thigh_rate || !sw->thigh_acc || !sw->target || !sw->target_rate ||
      !sw->need_torque) {
    gd_tune_swing_free(sw);
    return gdi_errf(err, err_sz, GD_ERR_NOMEM, "tune: out of memory");
  }
  fill_thigh(sw, tr, i0);
  fill_target(sw, tr, m, i0);
  sw->knee0 = sw->target[0];
  sw->knee_rate0 = sw->target_rate[0];
  double lo = INFINITY;
  for (size_t k = 0; k < sw->ntarget; k++) lo = fmin(lo, sw->target[k]);
  if (sw->target_peak < 15 * DEG || sw->target_peak - lo < 5 * DEG) {
    const double peak = sw->target_peak, range = sw->target_peak - lo;
    gd_tune_swing_free(sw);
    return gdi_errf(err, err_sz, GD_ERR_DOMAIN,
                    "tune: swing %.3f..%.3f s: the knee never flexes (peak %.1f deg, range "
                    "%.1f deg; expected a peak >= 15 deg and a range >= 5 deg)",
                    tr->time[i0], tr->time[i1], peak / DEG, range / DEG);
  }
  return GD_OK;
}

/* the opening of the schedule at step time t with knee rate kr */
static double opening_at(const gdTuneSettings* s, const gdTuneSwing* sw, const double* u,
                         double t, double kr) {
  if (s->schedule == GD_TUNE_SINGLE) return u[0];
  if (s->schedule == GD_TUNE_FLEX_EXT) return kr > 0 ? u[0] : u[1];
  const double T = (double)sw->nsteps * sw->dt;
  double x = t / T * (s->npoints - 1);
  if (x < 0) x = 0;
  int k = (int)x;
  if (k >= s->npoints - 1) return u[s->npoints - 1];
  const double w = x - k;
  return u[k] + w * (u[k + 1] - u[k]);
}

/* minimum toe clearance from the first fall on (the rule of gd_swing_step) */
typedef struct mtcTrack {
  double prev, min, at_start;
  int window;
} mtcTrack;

static void mtc_update(mtcTrack* c, double clear, int first) {
  if (first) {
    c->prev = c->at_start = clear;
    c->min = INFINITY;
    c->window = 0;
    return;
  }
  if (clear < c->prev) c->window = 1;
  if (c->window && clear < c->min) c->min = clear;
  c->prev = clear;
}

gdStatus gd_tune_simulate(const gdModel* m, const gdTuneSwing* sw, const gdTuneSettings* s,
                          const double* u, gdTuneFigures* fig, double* knee, char* err,
                          size_t err_sz) {
  GD_RETURN_IF(!m || !sw || !u || !fig || !sw->thigh, GD_ERR_ARG, err, err_sz,
               "tune: NULL argument");
  if (!s) s = &gd_tune_default_settings;
  const double lt = m->thigh.length, ls = m->shank.length;
  const double ground = s->ground > 0 ? s->ground : lt + ls + s->foot.ankle_height;
  gdKneeInput in = {.tau_knee = 0.0, .stop_k = s->stop_k, .stop_b = s->stop_b};
  double x[2] = {sw->knee0, sw->knee_rate0};
  double sse = 0.0, p_prev = NAN;
  memset(fig, 0, sizeof *fig);
  fig->peak = x[0];
  if (knee) knee[0] = x[0];
  mtcTrack mtc;
  double q[2] = {sw->thigh[0], x[0] - sw->thigh[0]};
  mtc_update(&mtc, gd_swing_clearance(lt, ls, &s->foot, ground, q), 1);
  for (size_t j = 0; j < sw->nsteps; j++) {
    const double t = (double)j * sw->dt;
    in.valve = opening_at(s, sw, u, t, x[1]);
    for (int k = 0; k < 3; k++) {
      in.thigh[k] = sw->thigh[2 * j + (size_t)k];
      in.thigh_rate[k] = sw->thigh_rate[2 * j + (size_t)k];
      in.thigh_acc[k] = sw->thigh_acc[2 * j + (size_t)k];
    }
    /* damper power at the step's start, trapezoid over the steps */
    const double p = gd_damper_torque(&m->damper, x[0], x[1], in.valve) * x[1];
    if (isfinite(p_prev)) fig->damper_energy -= 0.5 * (p + p_prev) * sw->dt;
    p_prev = p;
    gdStatus st = gd_knee_step_rk4(m, &in, x, sw->dt);
    if (st != GD_OK)
      return gdi_errf(err, err_sz, st, "tune: the knee dynamics failed at %.4f s after toe-off",
                      t);
    if (x[0] > fig->peak) fig->peak = x[0], fig->t_peak = t + sw->dt;
    q[0] = sw->thigh[2 * j + 2], q[1] = x[0] - q[0];
    mtc_update(&mtc, gd_swing_clearance(lt, ls, &s->foot, ground, q), 0);
    if ((j + 1) % (size_t)sw->sub == 0) {
      const size_t k = (j + 1) / (size_t)sw->sub;
      const double e = x[0] - sw->target[k];
      sse += e * e;
      if (knee) knee[k] = x[0];
    }
  }
  fig->rms = sqrt(sse / (double)sw->ntarget);
  fig->peak_error = fig->peak - sw->target_peak;
  fig->t_peak_error = fig->t_peak - sw->t_target_peak;
  fig->knee_end = x[0];
  fig->min_clearance = mtc.window ? mtc.min : mtc.at_start;
  return GD_OK;
}
