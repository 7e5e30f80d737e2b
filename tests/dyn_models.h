/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Models and random states shared by the dynamics tests (tests only).
 * The derived constants are filled here from the segment values with the
 * formulas of docs/conventions.md §3, independently of gd_model_finalize(). */
#ifndef GAITDYN_TEST_DYN_MODELS_H
#define GAITDYN_TEST_DYN_MODELS_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "gaitdyn/core/damper.h"
#include "gaitdyn/core/dynamics.h"
#include "gaitdyn/core/model.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* derived constants of docs/conventions.md §3 */
static inline void dyn_fill_derived(gdModel* m) {
  const gdSegment *t = &m->thigh, *s = &m->shank;
  m->d11 = t->mass * t->com * t->com + t->inertia + s->mass * t->length * t->length;
  m->d22 = s->mass * s->com * s->com + s->inertia;
  m->h = s->mass * t->length * s->com;
  m->g1 = (t->mass * t->com + s->mass * t->length) * m->gravity;
  m->g2 = s->mass * s->com * m->gravity;
}

/* an adult leg (Winter-like values for about 75 kg, 1.75 m), no damper */
static inline gdModel dyn_leg_model(void) {
  gdModel m;
  memset(&m, 0, sizeof m);
  strcpy(m.name, "test-leg");
  strcpy(m.source, "test");
  m.gravity = 9.81;
  m.thigh = (gdSegment){7.5, 0.429, 0.186, 0.1285};
  m.shank = (gdSegment){4.575, 0.43, 0.2545, 0.0633};
  m.damper = gd_damper_default;
  m.damper.law = GD_DAMPER_NONE;
  m.knee_min = -0.17453292519943295;
  m.knee_max = 2.4434609527920612;
  dyn_fill_derived(&m);
  return m;
}

/* deterministic uniform random numbers in [lo, hi) (xorshift64*) */
static uint64_t dyn_rng_state = 0x9E3779B97F4A7C15ull;
static inline double dyn_uniform(double lo, double hi) {
  dyn_rng_state ^= dyn_rng_state >> 12;
  dyn_rng_state ^= dyn_rng_state << 25;
  dyn_rng_state ^= dyn_rng_state >> 27;
  const uint64_t r = dyn_rng_state * 2685821657736338717ull;
  return lo + (hi - lo) * ((double)(r >> 11) * (1.0 / 9007199254740992.0));
}

/* a random state in the gait domain (angles within ±π, rates within ±15 rad/s,
 * accelerations within ±200 rad/s²) */
static inline void dyn_random_state(gdData* d) {
  d->q[0] = dyn_uniform(-M_PI, M_PI);
  d->q[1] = dyn_uniform(-M_PI, M_PI);
  d->qd[0] = dyn_uniform(-15, 15);
  d->qd[1] = dyn_uniform(-15, 15);
  d->qdd[0] = dyn_uniform(-200, 200);
  d->qdd[1] = dyn_uniform(-200, 200);
}

#endif
