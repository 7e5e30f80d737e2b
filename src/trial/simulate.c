/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: offline forward simulation with GSL's adaptive integrators
 * (include/gaitdyn/trial/simulate.h). */
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "gaitdyn/trial/simulate.h"
#include "core/internal.h"

const gdSimSettings gd_simulate_default_settings = {
    .duration = 1.0,    /* s */
    .rate = 1000.0,     /* Hz */
    .method = GD_SIM_RK8PD,
    .abs_tol = 1e-10,   /* rad, rad/s */
    .rel_tol = 1e-10,   /* - */
    .h_init = 1e-4,     /* s */
    .max_steps = 100000,
    .input = NULL,
    .stop = NULL,
    .user = NULL,
};

/* what the right-hand side needs */
typedef struct simctx {
  const gdModel* m;
  const gdSimSettings* s;
  gdData d;          /* scratch evaluation; its warnings are the run's */
  gdSimInputs in;    /* last inputs (the callback starts from them) */
  gdStatus failure;  /* status that stopped the integrator */
} simctx;

/* inputs at (t, y) into c->in, then accelerations into c->d; *retry is set
 * when the failure lies in the trial state (not in the caller's inputs), so a
 * smaller step may avoid it */
static gdStatus eval(simctx* c, double t, const double y[4], int* retry) {
  *retry = 0;
  c->d.time = t;
  c->d.q[0] = y[0], c->d.q[1] = y[1], c->d.qd[0] = y[2], c->d.qd[1] = y[3];
  if (c->s->input) {
    const gdStatus st = c->s->input(t, c->d.q, c->d.qd, &c->in, c->s->user);
    if (st != GD_OK) return st;
  }
  c->d.tau_hip = c->in.tau_hip;
  c->d.tau_knee = c->in.tau_knee;
  c->d.valve = c->in.valve;
  const int inputs_ok = isfinite(c->in.tau_hip) && isfinite(c->in.tau_knee);
  const gdStatus st = gd_forward(c->m, &c->d);
  *retry = st != GD_OK && inputs_ok;
  return st;
}

/* GSL right-hand side: y = (θt, θs, θ̇t, θ̇s), y' = (θ̇t, θ̇s, θ̈t, θ̈s). A
 * failure in a trial state returns GSL_FAILURE, on which GSL halves the step
 * and tries again (its warning is not kept); any other failure aborts with
 * GSL_EBADFUNC */
static int rhs(double t, const double y[], double dydt[], void* params) {
  simctx* c = params;
  gdWarningStat saved[GD_NWARNING];
  memcpy(saved, c->d.warning, sizeof saved);
  int retry;
  const gdStatus st = eval(c, t, y, &retry);
  if (st != GD_OK) {
    c->failure = st;
    if (retry) {
      memcpy(c->d.warning, saved, sizeof saved);
      return GSL_FAILURE;
    }
    return GSL_EBADFUNC;
  }
  dydt[0] = y[2];
  dydt[1] = y[3];
  dydt[2] = c->d.qdd[0];
  dydt[3] = c->d.qdd[1];
  return GSL_SUCCESS;
}

/* the sample at the current state of c (after eval) */
static void record(const simctx* c, gdSimSample* o) {
  o->time = c->d.time;
  o->q[0] = c->d.q[0], o->q[1] = c->d.q[1];
  o->qd[0] = c->d.qd[0], o->qd[1] = c->d.qd[1];
  o->qdd[0] = c->d.qdd[0], o->qdd[1] = c->d.qdd[1];
  o->tau_hip = c->in.tau_hip;
  o->tau_knee = c->in.tau_knee;
  o->tau_damper = c->d.tau_damper;
  o->valve = c->in.valve;
  gd_energy(c->m, &c->d, o->energy);
}

/*---------------------------------------------------------------- samples */

size_t gd_simulate_samples(const gdSimSettings* s) {
  if (!s || !(s->duration > 0) || !(s->rate > 0) || !isfinite(s->duration) || !isfinite(s->rate))
    return 0;
  const double k = floor(s->duration * s->rate + 1e-9);
  if (!(k < 1e12)) return 0;
  return (size_t)k + 1;
}

/* settings usable? */
static int bad_settings(const gdSimSettings* s) {
  return gd_simulate_samples(s) == 0 || !(s->abs_tol > 0) || !(s->rel_tol >= 0) ||
         !isfinite(s->abs_tol) || !isfinite(s->rel_tol) || !(s->h_init > 0) ||
         !isfinite(s->h_init) || s->max_steps <= 0 || s->method < 0 || s->method >= GD_NSIMMETHOD;
}

/*-------------------------------------------------------------------- run */

/* drive GSL from output time to output time, recording each sample */
static gdStatus run(simctx* c, gsl_odeiv2_driver* drv, gdData* d, gdSimSample* out, size_t ns,
                    size_t* n) {
  const double t0 = d->time;
  double y[4] = {d->q[0], d->q[1], d->qd[0], d->qd[1]};
  double t = t0;

  /* the initial sample */
  int retry;
  gdStatus st = eval(c, t, y, &retry);
  if (st != GD_OK) return st;
  record(c, &out[0]);
  *n = 1;
  if (c->s->stop && c->s->stop(t, c->d.q, c->d.qd, c->s->user)) return GD_OK;

  for (size_t k = 1; k < ns; k++) {
    c->d.index = (long)k;
    const double tk = t0 + (double)k / c->s->rate;
    c->failure = GD_OK;
    const int rc = gsl_odeiv2_driver_apply(drv, &t, tk, y);
    if (rc != GSL_SUCCESS) {
      /* the caller's input failed, or every smaller trial step failed too */
      if (c->failure != GD_OK) {
        if (rc != GSL_EBADFUNC) {
          const gdWarning w = c->failure == GD_ERR_SINGULAR ? GD_WARN_SINGULAR : GD_WARN_NONFINITE;
          gdi_warning(c->d.warning, w, (long)k);
        }
        return c->failure;
      }
      return GD_ERR_DOMAIN; /* GSL_EMAXITER, GSL_ENOPROG, ... */
    }
    /* non-finite states never enter the output */
    if (!isfinite(y[0]) || !isfinite(y[1]) || !isfinite(y[2]) || !isfinite(y[3])) {
      gdi_warning(c->d.warning, GD_WARN_NONFINITE, (long)k);
      return GD_ERR_NONFINITE;
    }
    /* the sample: inputs and accelerations at the exact output time */
    if ((st = eval(c, tk, y, &retry)) != GD_OK) return st;
    record(c, &out[k]);
    *n = k + 1;
    if (c->s->stop && c->s->stop(tk, c->d.q, c->d.qd, c->s->user)) break;
  }
  return GD_OK;
}

gdStatus gd_simulate_run(const gdModel* m, gdData* d, const gdSimSettings* s, gdSimSample* out,
                         size_t cap, size_t* n) {
  if (n) *n = 0;
  if (!m || !d || !s || !out || !n || bad_settings(s)) return GD_ERR_ARG;
  const size_t ns = gd_simulate_samples(s);
  if (cap < ns) return GD_ERR_ARG;

  /* the scratch data carries the held hip acceleration and the warnings */
  simctx c;
  memset(&c, 0, sizeof c);
  c.m = m;
  c.s = s;
  c.d = *d;
  c.in.valve = 1.0;
  c.failure = GD_OK;

  gsl_odeiv2_system sys = {rhs, NULL, 4, &c};
  const gsl_odeiv2_step_type* type =
      s->method == GD_SIM_RKF45 ? gsl_odeiv2_step_rkf45 : gsl_odeiv2_step_rk8pd;

  /* GSL must report, never abort */
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  gsl_odeiv2_driver* drv = gsl_odeiv2_driver_alloc_y_new(&sys, type, s->h_init, s->abs_tol,
                                                         s->rel_tol);
  gdStatus st = GD_ERR_NOMEM;
  if (drv) {
    gsl_odeiv2_driver_set_nmax(drv, (unsigned long)s->max_steps);
    st = run(&c, drv, d, out, ns, n);
    gsl_odeiv2_driver_free(drv);
  }
  gsl_set_error_handler(old);

  /* hand back the last recorded state and the warnings */
  if (*n > 0) {
    const gdSimSample* last = &out[*n - 1];
    d->time = last->time;
    d->q[0] = last->q[0], d->q[1] = last->q[1];
    d->qd[0] = last->qd[0], d->qd[1] = last->qd[1];
    d->qdd[0] = last->qdd[0], d->qdd[1] = last->qdd[1];
    d->tau_hip = last->tau_hip, d->tau_knee = last->tau_knee;
    d->tau_damper = last->tau_damper, d->valve = last->valve;
  }
  memcpy(d->warning, c.d.warning, sizeof d->warning);
  return st;
}

gdStatus gd_simulate_alloc(const gdModel* m, gdData* d, const gdSimSettings* s, gdSimSample** out,
                           size_t* n) {
  if (out) *out = NULL;
  if (n) *n = 0;
  if (!out || !n || !s || bad_settings(s)) return GD_ERR_ARG;
  const size_t ns = gd_simulate_samples(s);
  gdSimSample* buf = gdi_malloc(ns * sizeof *buf);
  if (!buf) return GD_ERR_NOMEM;
  *out = buf;
  return gd_simulate_run(m, d, s, buf, ns, n);
}

void gd_simulate_free(gdSimSample* samples) { gdi_free(samples); }
