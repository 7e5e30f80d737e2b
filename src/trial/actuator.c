/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Actuator demand of a powered knee/hip per stride (peak and RMS torque, peak
 * power, positive and negative work, damper share, torque-speed operating
 * points) and its check against a motor + gearbox (paper section VII). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_statistics_double.h>

#include "gaitdyn/trial/actuator.h"
#include "gaitdyn/trial/capacity.h"
#include "core/internal.h"

/* ------------------------------------------------------------ utilities -- */

const char* gd_actuator_window_str(gdActuatorWindow w) {
  static const char* const names[] = {"stride", "swing", "stance", "all"};
  return (unsigned)w < GD_NWINDOW ? names[w] : "?";
}

gdStatus gd_actuator_window_parse(const char* text, gdActuatorWindow* out) {
  if (!text || !out) return GD_ERR_ARG;
  for (int w = 0; w < GD_NWINDOW; w++)
    if (!strcmp(text, gd_actuator_window_str((gdActuatorWindow)w))) {
      *out = (gdActuatorWindow)w;
      return GD_OK;
    }
  return GD_ERR_ARG;
}

gdStatus gd_actuator_motor_check(const gdMotor* m, char* err, size_t err_sz) {
  GD_RETURN_IF(!m, GD_ERR_ARG, err, err_sz, "motor: NULL");
#define GD_POSITIVE(field)                                                                \
  GD_RETURN_IF(!(m->field > 0) || !isfinite(m->field), GD_ERR_ARG, err, err_sz,           \
               "motor: " #field " must be a positive finite number (got %g)", m->field)
  GD_POSITIVE(continuous_torque);
  GD_POSITIVE(peak_torque);
  GD_POSITIVE(no_load_speed);
  GD_POSITIVE(ratio);
  GD_POSITIVE(efficiency);
#undef GD_POSITIVE
  GD_RETURN_IF(m->efficiency > 1.0, GD_ERR_ARG, err, err_sz,
               "motor: efficiency must be in (0, 1] (got %g)", m->efficiency);
  GD_RETURN_IF(m->peak_torque < m->continuous_torque, GD_ERR_ARG, err, err_sz,
               "motor: peak torque %g N·m below the continuous torque %g N·m", m->peak_torque,
               m->continuous_torque);
  GD_RETURN_IF(!(m->stall_torque >= 0) || !isfinite(m->stall_torque), GD_ERR_ARG, err, err_sz,
               "motor: stall torque must be >= 0 (0 = peak torque), got %g", m->stall_torque);
  return GD_OK;
}

double gd_actuator_work(const double* time, const double* power, size_t n, double t0, double t1,
                        double* pos, double* neg) {
  double wp = 0.0, wn = 0.0;
  if (time && power && n >= 2) {
    if (t0 < time[0]) t0 = time[0];
    if (t1 > time[n - 1]) t1 = time[n - 1];
    for (size_t i = 0; i + 1 < n; i++) {
      /* segment clipped to [t0, t1], P linear on it */
      double ta = time[i] > t0 ? time[i] : t0;
      double tb = time[i + 1] < t1 ? time[i + 1] : t1;
      if (!(tb > ta)) continue;
      double h = time[i + 1] - time[i];
      double a = power[i] + (power[i + 1] - power[i]) * (ta - time[i]) / h;
      double b = power[i] + (power[i + 1] - power[i]) * (tb - time[i]) / h;
      double dt = tb - ta;
      if (a >= 0 && b >= 0) {
        wp += 0.5 * (a + b) * dt;
      } else if (a <= 0 && b <= 0) {
        wn += 0.5 * (a + b) * dt;
      } else {
        /* split at the zero crossing: two triangles */
        double tz = dt * a / (a - b);
        if (a > 0) {
          wp += 0.5 * a * tz;
          wn += 0.5 * b * (dt - tz);
        } else {
          wn += 0.5 * a * tz;
          wp += 0.5 * b * (dt - tz);
        }
      }
    }
  }
  if (pos) *pos = wp;
  if (neg) *neg = wn;
  return wp + wn;
}

/* ∫x² dt of piecewise-linear x: exact per segment, h (a² + ab + b²)/3 */
static double integral_sq(const double* t, const double* x, size_t n) {
  double s = 0.0;
  for (size_t i = 0; i + 1 < n; i++)
    s += (t[i + 1] - t[i]) * (x[i] * x[i] + x[i] * x[i + 1] + x[i + 1] * x[i + 1]) / 3.0;
  return s;
}

/* linear interpolation inside the data (time strictly increasing) */
static double lerp_at(const double* t, const double* x, size_t n, double at) {
  size_t lo = 0, hi = n - 1;
  if (at <= t[0]) return x[0];
  if (at >= t[n - 1]) return x[n - 1];
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (t[mid] <= at) lo = mid; else hi = mid;
  }
  return x[lo] + (x[hi] - x[lo]) * (at - t[lo]) / (t[hi] - t[lo]);
}

/* --------------------------------------------------------------- windows -- */

typedef struct window {
  double t0, t1;
} window;

static int inside(const gdActuatorInput* in, double t) {
  return t >= in->time[0] && t <= in->time[in->n - 1];
}

/* the windows of the trial: pairs of events inside the data */
static size_t find_windows(const gdActuatorInput* in, window* w, size_t cap) {
  size_t k = 0;
  if (in->window == GD_WINDOW_ALL) {
    if (cap) w[k++] = (window){in->time[0], in->time[in->n - 1]};
    return k;
  }
  if (in->window == GD_WINDOW_SWING) {
    /* each toe-off to the first heel strike after it */
    for (size_t j = 0; j < in->n_toe_off && k < cap; j++) {
      double to = in->toe_off[j];
      for (size_t i = 0; i < in->n_heel_strike; i++)
        if (in->heel_strike[i] > to) {
          if (inside(in, to) && inside(in, in->heel_strike[i])) w[k++] = (window){to, in->heel_strike[i]};
          break;
        }
    }
    return k;
  }
  for (size_t i = 0; i < in->n_heel_strike && k < cap; i++) {
    double hs = in->heel_strike[i];
    double next = i + 1 < in->n_heel_strike ? in->heel_strike[i + 1] : INFINITY;
    if (in->window == GD_WINDOW_STRIDE) {
      if (isfinite(next) && inside(in, hs) && inside(in, next)) w[k++] = (window){hs, next};
      continue;
    }
    /* stance: this heel strike to the toe-off before the next heel strike */
    for (size_t j = 0; j < in->n_toe_off; j++)
      if (in->toe_off[j] > hs && in->toe_off[j] < next) {
        if (inside(in, hs) && inside(in, in->toe_off[j])) w[k++] = (window){hs, in->toe_off[j]};
        break;
      }
  }
  return k;
}

/* scratch of one window: interpolated edges plus the samples inside */
typedef struct segment {
  size_t n;
  double *t, *ta, *w, *td, *tn, *p, *pn, *pd;
} segment;

static void extract(const gdActuatorInput* in, window win, segment* s) {
  size_t k = 0;
  /* the window's first instant, the samples strictly inside, its last instant */
  double edges[2] = {win.t0, win.t1};
  for (int e = 0; e < 2; e++) {
    if (e == 1) {
      for (size_t i = 0; i < in->n; i++)
        if (in->time[i] > win.t0 && in->time[i] < win.t1) {
          s->t[k] = in->time[i];
          s->w[k] = in->velocity[i];
          s->tn[k] = in->torque[i];
          s->td[k] = in->damper_torque ? in->damper_torque[i] : 0.0;
          k++;
        }
    }
    double at = edges[e];
    s->t[k] = at;
    s->w[k] = lerp_at(in->time, in->velocity, in->n, at);
    s->tn[k] = lerp_at(in->time, in->torque, in->n, at);
    s->td[k] = in->damper_torque ? lerp_at(in->time, in->damper_torque, in->n, at) : 0.0;
    k++;
  }
  s->n = k;
  /* actuator torque τa = τ − τd and the powers */
  for (size_t i = 0; i < k; i++) {
    s->ta[i] = s->tn[i] - s->td[i];
    s->p[i] = s->ta[i] * s->w[i];
    s->pn[i] = s->tn[i] * s->w[i];
    s->pd[i] = s->td[i] * s->w[i];
  }
}

static void stride_figures(const segment* s, int has_damper, gdActuatorStride* o) {
  o->t0 = s->t[0];
  o->t1 = s->t[s->n - 1];
  double T = o->t1 - o->t0;
  o->peak_torque = o->peak_power_pos = o->peak_power_neg = o->peak_speed = o->damper_peak = 0.0;
  for (size_t i = 0; i < s->n; i++) {
    o->peak_torque = fmax(o->peak_torque, fabs(s->ta[i]));
    o->peak_power_pos = fmax(o->peak_power_pos, s->p[i]);
    o->peak_power_neg = fmin(o->peak_power_neg, s->p[i]);
    o->peak_speed = fmax(o->peak_speed, fabs(s->w[i]));
    o->damper_peak = fmax(o->damper_peak, fabs(s->td[i]));
  }
  o->rms_torque = sqrt(integral_sq(s->t, s->ta, s->n) / T);
  o->work = gd_actuator_work(s->t, s->p, s->n, o->t0, o->t1, &o->work_pos, &o->work_neg);
  o->damper_work = gd_actuator_work(s->t, s->pd, s->n, o->t0, o->t1, NULL, NULL);
  gd_actuator_work(s->t, s->pn, s->n, o->t0, o->t1, NULL, &o->net_work_neg);
  o->damper_share = has_damper && o->net_work_neg < 0 ? o->damper_work / o->net_work_neg : NAN;
}

/* mean, sample SD, max of a field over the windows */
static gdActuatorStat stat_of(const gdActuatorStride* w, size_t n, size_t offset) {
  gdActuatorStat st = {NAN, NAN, NAN};
  const double* base = (const double*)((const char*)w + offset);
  size_t step = sizeof *w / sizeof(double);
  if (n == 0) return st;
  st.mean = gsl_stats_mean(base, step, n);
  st.sd = n > 1 ? gsl_stats_sd_m(base, step, n, st.mean) : 0.0;
  st.max = gsl_stats_max(base, step, n);
  return st;
}

/* ---------------------------------------------------------------- run -- */

void gd_actuator_free(gdActuatorResult* r) {
  if (!r) return;
  gdi_free(r->win);
  gdi_free(r->op_speed);
  gdi_free(r->op_torque);
  gdi_free(r->op_power);
  gdi_free(r->cycle_torque);
  gdi_free(r->cycle_torque_sd);
  gdi_free(r->cycle_speed);
  gdi_free(r);
}

static gdStatus check_input(const gdActuatorInput* in, const gdMotor* motor, char* err,
                            size_t err_sz) {
  GD_RETURN_IF(!in, GD_ERR_ARG, err, err_sz, "actuator: NULL input");
  GD_RETURN_IF(in->n < 2 || !in->time || !in->velocity || !in->torque, GD_ERR_ARG, err, err_sz,
               "actuator: need at least 2 samples of time, velocity and torque");
  GD_RETURN_IF((unsigned)in->window >= GD_NWINDOW, GD_ERR_ARG, err, err_sz,
               "actuator: unknown window %d", (int)in->window);
  GD_RETURN_IF((in->n_heel_strike && !in->heel_strike) || (in->n_toe_off && !in->toe_off),
               GD_ERR_ARG, err, err_sz, "actuator: NULL event array with a non-zero count");
  GD_RETURN_IF((in->window == GD_WINDOW_SWING || in->window == GD_WINDOW_STANCE) &&
                   in->n_toe_off == 0,
               GD_ERR_ARG, err, err_sz, "actuator: the %s window needs toe-off times",
               gd_actuator_window_str(in->window));
  for (size_t i = 0; i < in->n; i++) {
    GD_RETURN_IF(!isfinite(in->time[i]) || !isfinite(in->velocity[i]) || !isfinite(in->torque[i]) ||
                     (in->damper_torque && !isfinite(in->damper_torque[i])),
                 GD_ERR_NONFINITE, err, err_sz, "actuator: %s: sample %zu (t = %g s) is not finite",
                 in->label, i, in->time[i]);
    GD_RETURN_IF(i > 0 && !(in->time[i] > in->time[i - 1]), GD_ERR_ARG, err, err_sz,
                 "actuator: %s: time not strictly increasing at sample %zu", in->label, i);
  }
  for (size_t i = 1; i < in->n_heel_strike; i++)
    GD_RETURN_IF(!(in->heel_strike[i] > in->heel_strike[i - 1]), GD_ERR_ARG, err, err_sz,
                 "actuator: heel strikes must be strictly increasing");
  for (size_t i = 1; i < in->n_toe_off; i++)
    GD_RETURN_IF(!(in->toe_off[i] > in->toe_off[i - 1]), GD_ERR_ARG, err, err_sz,
                 "actuator: toe-offs must be strictly increasing");
  if (motor) GD_TRY(gd_actuator_motor_check(motor, err, err_sz));
  return GD_OK;
}

/* motor-side figures of one window, accumulated into c */
static void motor_window(const segment* s, const gdMotor* m, gdActuatorCheck* c, double* sq,
                         double* dur) {
  double tstall = m->stall_torque > 0 ? m->stall_torque : m->peak_torque;
  double* tm = s->tn; /* reuse the net-torque scratch: not needed any more */
  for (size_t i = 0; i < s->n; i++) {
    /* gear losses: divide by η when driving, multiply when back-driven */
    double f = s->p[i] >= 0 ? 1.0 / (m->ratio * m->efficiency) : m->efficiency / m->ratio;
    tm[i] = s->ta[i] * f;
    double wm = fabs(s->w[i]) * m->ratio;
    c->motor_peak_torque = fmax(c->motor_peak_torque, fabs(tm[i]));
    c->motor_peak_speed = fmax(c->motor_peak_speed, wm);
    double env = fmin(m->peak_torque, tstall * (1.0 - wm / m->no_load_speed));
    double margin = (env - fabs(tm[i])) / m->peak_torque;
    if (margin < c->envelope_margin) {
      c->envelope_margin = margin;
      c->t_worst = s->t[i];
    }
  }
  *sq += integral_sq(s->t, tm, s->n);
  *dur += s->t[s->n - 1] - s->t[0];
}

gdStatus gd_actuator_run(const gdActuatorInput* in, const gdMotor* motor, gdActuatorResult** out,
                         char* err, size_t err_sz) {
  GD_RETURN_IF(!out, GD_ERR_ARG, err, err_sz, "actuator: NULL output");
  *out = NULL;
  GD_TRY(check_input(in, motor, err, err_sz));

  /* the windows */
  size_t cap = in->window == GD_WINDOW_ALL ? 1 : in->window == GD_WINDOW_SWING ? in->n_toe_off : in->n_heel_strike;
  window* wins = cap ? gdi_malloc(cap * sizeof *wins) : NULL;
  if (cap && !wins) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "actuator: out of memory");
  size_t nw = find_windows(in, wins, cap);
  if (nw == 0) {
    gdi_free(wins);
    return gdi_errf(err, err_sz, GD_ERR_NODATA,
                    "actuator: %s: no complete %s window (heel strike%s) inside %g..%g s", in->label,
                    gd_actuator_window_str(in->window), in->n_toe_off ? "/toe-off" : "",
                    in->time[0], in->time[in->n - 1]);
  }

  /* result and scratch (8 arrays of n + 2 per window) */
  gdActuatorResult* r = gdi_calloc(1, sizeof *r);
  double* scratch = gdi_malloc(8 * (in->n + 2) * sizeof(double));
  double* curves = gdi_malloc(2 * nw * 101 * sizeof(double));
  if (r) {
    r->win = gdi_calloc(nw, sizeof *r->win);
    r->op_speed = gdi_malloc((in->n + 2 * nw) * sizeof(double));
    r->op_torque = gdi_malloc((in->n + 2 * nw) * sizeof(double));
    r->op_power = gdi_malloc((in->n + 2 * nw) * sizeof(double));
    r->cycle_torque = gdi_malloc(101 * sizeof(double));
    r->cycle_torque_sd = gdi_malloc(101 * sizeof(double));
    r->cycle_speed = gdi_malloc(101 * sizeof(double));
  }
  if (!r || !scratch || !curves || !r->win || !r->op_speed || !r->op_torque || !r->op_power ||
      !r->cycle_torque || !r->cycle_torque_sd || !r->cycle_speed) {
    gdi_free(wins);
    gdi_free(scratch);
    gdi_free(curves);
    gd_actuator_free(r);
    return gdi_errf(err, err_sz, GD_ERR_NOMEM, "actuator: out of memory");
  }
  snprintf(r->label, sizeof r->label, "%s", in->label);
  r->speed = in->speed;
  r->window = in->window;
  r->has_damper = in->damper_torque != NULL;
  r->n_windows = nw;
  r->n_cycle = 101;
  segment s;
  size_t m = in->n + 2;
  s.t = scratch; s.ta = scratch + m; s.w = scratch + 2 * m; s.td = scratch + 3 * m;
  s.tn = scratch + 4 * m; s.p = scratch + 5 * m; s.pn = scratch + 6 * m; s.pd = scratch + 7 * m;

  gdActuatorCheck c;
  memset(&c, 0, sizeof c);
  c.envelope_margin = INFINITY;
  double sq = 0.0, dur = 0.0;
  for (size_t k = 0; k < nw; k++) {
    /* window figures, operating points and the window on 101 cycle points */
    extract(in, wins[k], &s);
    stride_figures(&s, r->has_damper, &r->win[k]);
    for (size_t i = 0; i < s.n; i++) {
      r->op_speed[r->n_points] = s.w[i];
      r->op_torque[r->n_points] = s.ta[i];
      r->op_power[r->n_points] = s.p[i];
      r->n_points++;
    }
    gd_capacity_normalize(curves + k * 101, 101, s.t, s.ta, s.n, s.t[0], s.t[s.n - 1]);
    gd_capacity_normalize(curves + (nw + k) * 101, 101, s.t, s.w, s.n, s.t[0], s.t[s.n - 1]);
    if (motor) motor_window(&s, motor, &c, &sq, &dur);
  }
  /* across windows: the cycle curves and the summary statistics */
  for (int p = 0; p < 101; p++) {
    r->cycle_torque[p] = gsl_stats_mean(curves + p, 101, nw);
    r->cycle_torque_sd[p] = nw > 1 ? gsl_stats_sd_m(curves + p, 101, nw, r->cycle_torque[p]) : 0.0;
    r->cycle_speed[p] = gsl_stats_mean(curves + nw * 101 + p, 101, nw);
  }
#define GD_STAT(f) r->f = stat_of(r->win, nw, offsetof(gdActuatorStride, f))
  GD_STAT(peak_torque);
  GD_STAT(rms_torque);
  GD_STAT(peak_power_pos);
  GD_STAT(peak_power_neg);
  GD_STAT(work_pos);
  GD_STAT(work_neg);
  GD_STAT(work);
  GD_STAT(peak_speed);
  GD_STAT(damper_share);
#undef GD_STAT
  /* the motor check: joint-side limits, motor-side margins */
  if (motor) {
    c.joint_peak_torque = motor->peak_torque * motor->ratio * motor->efficiency;
    c.joint_cont_torque = motor->continuous_torque * motor->ratio * motor->efficiency;
    c.joint_max_speed = motor->no_load_speed / motor->ratio;
    c.motor_rms_torque = sqrt(sq / dur);
    c.torque_margin = 1.0 - c.motor_peak_torque / motor->peak_torque;
    c.speed_margin = 1.0 - c.motor_peak_speed / motor->no_load_speed;
    c.rms_margin = 1.0 - c.motor_rms_torque / motor->continuous_torque;
    c.pass = c.torque_margin >= 0 && c.speed_margin >= 0 && c.rms_margin >= 0 &&
             c.envelope_margin >= 0;
    r->check = c;
    r->has_check = 1;
  }
  gdi_free(wins);
  gdi_free(scratch);
  gdi_free(curves);
  *out = r;
  return GD_OK;
}
