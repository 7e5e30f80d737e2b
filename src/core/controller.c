/* SPDX-License-Identifier: MIT */
/* gaitdyn: knee controllers of the per-sample core (include/gaitdyn/core/control.h).
 *
 * - PAPER: the three-phase swing controller of paper §III, implemented from
 *   its definition (docs/paper-errata.md §5), not from eq. 2.18: passive flexion,
 *   active flexion τ = −k·min(α̇, 0) while the leg is too long for the foot
 *   to clear the ground, then stop and extension before heel strike.
 * - GEYER: the swing-leg logic the paper's controller comes from (Desai &
 *   Geyer; Thatte & Geyer 2016; docs/methods.md §5.1): flexion, hold, stop,
 *   extend, plus the swing hip PD toward the SIMBICON-style target angle.
 * - IMPEDANCE: a four-state finite-state impedance controller (Sup, Bohara,
 *   Goldfarb 2008), τ = −k (θ − θe) − b θ̇ (+ cubic), parameter sets A and B
 *   of docs/methods.md §5.2 (docs/controller.md §2-§4).
 * - PD: knee tracking of a reference through the low-level PD tracker.
 * Every type sends its knee torque through the torque / rate limiter.
 * libm only, no heap, no I/O, no loops in the step. */
#include <stddef.h>

#include "gaitdyn/core/control.h"
#include "control_internal.h"
#include "internal.h"

/* N·m/deg -> N·m/rad and N·m/deg³ -> N·m/rad³ (set A is given per degree) */
#define PER_DEG (180.0 / GD_PI)
#define PER_DEG3 (PER_DEG * PER_DEG * PER_DEG)

/* ------------------------------------------------------------------------ */
/* parameter sets and defaults                                              */

/* helpers for the tables: joint with linear spring/damper only, and guards */
#define JOINT(k_, b_, te_deg) \
  { GDI_R(k_), GDI_R(b_), GDI_R((te_deg)*GD_DEG), GDI_R(0.0), GDI_R(0.0), 0, GD_IMP_ALWAYS }
#define COND(sig, above_, thr) \
  { sig, above_, GDI_R(thr) }
#define NOCOND \
  { GD_SIG_NONE, 0, GDI_R(0.0) }

/* set A: Thatte & Geyer 2016 "Vanderbilt prosthetic control" (docs/methods.md §5.2) */
#define IMP_SET_A {{ \
    /* stance 1: knee k 3.7 N·m/deg, θe 8°; ankle k 5 N·m/deg, θe 5°, plus \
     * 0.5 N·m/deg³ on (θa + 2°)³ only while θa < −2°; \
     * exit: ankle < −2° and ankle rate > 0 */ \
    {JOINT(3.7 * PER_DEG, 0.0, 8.0), \
     {GDI_R(5.0 * PER_DEG), GDI_R(0.0), GDI_R(5.0 * GD_DEG), GDI_R(0.5 * PER_DEG3), GDI_R(-2.0 * GD_DEG), \
      1, GD_IMP_ALWAYS}, \
     {COND(GD_SIG_ANKLE_ANGLE, 0, -2.0 * GD_DEG), COND(GD_SIG_ANKLE_RATE, 1, 0.0)}, \
     0}, \
    /* stance 2: knee 2.53 N·m/deg + 7e-4 N·m/deg³ cubic about θe 16°; ankle \
     * k 5 N·m/deg, θe 10°; exit: foot unloaded (load < 0.05 BW) */ \
    {{GDI_R(2.53 * PER_DEG), GDI_R(0.0), GDI_R(16.0 * GD_DEG), GDI_R(7e-4 * PER_DEG3), \
      GDI_R(16.0 * GD_DEG), 0, GD_IMP_ALWAYS}, \
     JOINT(5.0 * PER_DEG, 0.0, 10.0), \
     {COND(GD_SIG_LOAD, 0, 0.05), NOCOND}, \
     0}, \
    /* swing 1: knee k 0.05 N·m/deg, b 0.005 N·m·s/deg, θe 16.5°; ankle \
     * k 0.5 N·m/deg, θe 0; exit: knee starts extending (θ̇k < 0) */ \
    {JOINT(0.05 * PER_DEG, 0.005 * PER_DEG, 16.5), \
     JOINT(0.5 * PER_DEG, 0.0, 0.0), \
     {COND(GD_SIG_KNEE_RATE, 0, 0.0), NOCOND}, \
     0}, \
    /* swing 2: knee b 0.012 N·m·s/deg, spring 2.3 N·m/deg about 10° only \
     * while θk < 10°; ankle k 0.75 N·m/deg; exit: contact (load > 0.10 BW) */ \
    {{GDI_R(2.3 * PER_DEG), GDI_R(0.012 * PER_DEG), GDI_R(10.0 * GD_DEG), GDI_R(0.0), GDI_R(0.0), 0, \
      GDI_R(10.0 * GD_DEG)}, \
     JOINT(0.75 * PER_DEG, 0.0, 0.0), \
     {COND(GD_SIG_LOAD, 1, 0.10), NOCOND}, \
     0}, \
}}
const gdImpSettings gd_imp_set_a = IMP_SET_A;

/* set B: Open-Source Leg example FSM (docs/methods.md §5.2), gains in N·m/rad */
const gdImpSettings gd_imp_set_b = {{
    /* early stance; exit: load > 0.25 BW and ankle > 6° */
    {JOINT(99.372, 3.180, 5.0),
     JOINT(19.874, 0.0, -2.0),
     {COND(GD_SIG_LOAD, 1, 0.25), COND(GD_SIG_ANKLE_ANGLE, 1, 6.0 * GD_DEG)},
     0},
    /* late stance; exit: load < 0.15 BW */
    {JOINT(99.372, 1.272, 8.0),
     JOINT(79.498, 0.063, -20.0),
     {COND(GD_SIG_LOAD, 0, 0.15), NOCOND},
     0},
    /* early swing; exit: knee > 50° and knee rate < 3 rad/s (as the source runs) */
    {JOINT(39.749, 0.063, 60.0),
     JOINT(7.949, 0.0, 25.0),
     {COND(GD_SIG_KNEE_ANGLE, 1, 50.0 * GD_DEG), COND(GD_SIG_KNEE_RATE, 0, 3.0)},
     0},
    /* late swing; exit: load > 0.40 BW or knee < 30° */
    {JOINT(15.899, 3.816, 5.0),
     JOINT(7.949, 0.0, 15.0),
     {COND(GD_SIG_LOAD, 1, 0.40), COND(GD_SIG_KNEE_ANGLE, 0, 30.0 * GD_DEG)},
     1},
}};

const gdCtrlSettings gd_ctrl_default_settings = {
    .type = GD_CTRL_PAPER,
    .sample_rate = GDI_R(1000.0),    /* Hz */
    .thigh_length = GDI_R(0.45),     /* m */
    .shank_length = GDI_R(0.43),     /* m */
    .body_weight = GDI_R(735.75),    /* N, 75 kg */
    .contact_load = GDI_R(0.10),     /* BW */
    .unload_load = GDI_R(0.05),      /* BW */
    .rate_filter = GDI_R(0.0),       /* 1/s, off */
    .alpha0 = GDI_R(85.0 * GD_DEG),     /* rad */
    .c_d = GDI_R(5.0 * GD_DEG),         /* rad/m */
    .c_v = GDI_R(5.0 * GD_DEG),         /* rad·s/m */
    .dalpha_thr = GDI_R(8.0 * GD_DEG),  /* rad */
    .clearance_ratio = GDI_R(0.9),   /* - */
    .k_flex = GDI_R(13.0),           /* N·m·s/rad */
    .passive_time = GDI_R(0.1),      /* s */
    .passive_rate_min = GDI_R(0.5),  /* rad/s */
    .alpha_extend = GDI_R(80.0 * GD_DEG),/* rad */
    .k_extend = GDI_R(30.0),         /* N·m/rad */
    .b_extend = GDI_R(1.5),          /* N·m·s/rad */
    .theta_extend = GDI_R(5.0 * GD_DEG),/* rad */
    .rate_delay = GDI_R(0.1),        /* s */
    .k_h1 = GDI_R(5.5),              /* N·m·s/rad */
    .k_h2 = GDI_R(5.5),              /* N·m·s³/rad³ */
    .k_stop = GDI_R(250.0),          /* N·m/rad */
    .dalpha_max = GDI_R(10.0),       /* rad/s */
    .k_ext = GDI_R(200.0),           /* N·m/m */
    .hip_kp = GDI_R(110.0),          /* N·m/rad */
    .hip_kd = GDI_R(8.5),            /* N·m·s/rad */
    .imp = IMP_SET_A,                /* impedance set A */
    .pd = {GDI_R(100.0), GDI_R(2.0), GDI_R(100.0), GDI_R(20000.0), GDI_R(1000.0)},
};

/* ------------------------------------------------------------------------ */
/* names                                                                    */

static const char* const state_names[GD_NCTRLSTATE] = {
    "stance", "passive", "active", "extend", "flexion", "hold", "stop", "stop_extend",
    "imp_0",  "imp_1",   "imp_2",  "imp_3",  "track"};
static const char* const type_names[GD_NCTRLTYPE] = {"passive", "paper", "geyer", "impedance",
                                                     "pd"};

const char* gd_ctrl_state_str(int state) {
  return (state >= 0 && state < GD_NCTRLSTATE) ? state_names[state] : "unknown";
}

const char* gd_ctrl_type_str(int type) {
  return (type >= 0 && type < GD_NCTRLTYPE) ? type_names[type] : "unknown";
}

/* ------------------------------------------------------------------------ */
/* geometry                                                                 */

void gd_ctrl_leg(gdReal lt, gdReal ls, gdReal theta_t, gdReal rate_t, gdReal theta_k,
                 gdReal rate_k, gdReal* length, gdReal* alpha, gdReal* alpha_rate) {
  /* the formulas of control.h (control_internal.h, shared with the step) */
  gdReal L, a, ad;
  gdi_ctrl_leg(lt, ls, theta_t, rate_t, theta_k, rate_k, &L, &a, &ad);
  if (length) *length = L;
  if (alpha) *alpha = a;
  if (alpha_rate) *alpha_rate = ad;
}

/* ------------------------------------------------------------------------ */
/* settings check                                                           */

#define CHECK(cond, field, what)                                                      \
  do {                                                                               \
    if (!(GDI_FINITE(s->field)) || !(cond))                                          \
      return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: expected %s", #field, what);     \
  } while (0)

/* one impedance joint: gains >= 0, finite angles */
static gdStatus check_joint(const gdImpJoint* j, int st, const char* name, char* err,
                            size_t err_sz) {
  if (!GDI_FINITE(j->k) || j->k < 0 || !GDI_FINITE(j->b) || j->b < 0 || !GDI_FINITE(j->k3) ||
      j->k3 < 0)
    return gdi_errf(err, err_sz, GD_ERR_ARG,
                    "imp.state[%d].%s: expected stiffness k, k3 and damping b finite and >= 0",
                    st, name);
  if (!GDI_FINITE(j->theta_e) || !GDI_FINITE(j->theta_c) || !(j->spring_below == j->spring_below))
    return gdi_errf(err, err_sz, GD_ERR_ARG, "imp.state[%d].%s: expected finite angles", st,
                    name);
  return GD_OK;
}

gdStatus gd_ctrl_check(const gdCtrlSettings* s, char* err, size_t err_sz) {
  if (!s) return gdi_errf(err, err_sz, GD_ERR_ARG, "settings: NULL");
  if (s->type < 0 || s->type >= GD_NCTRLTYPE)
    return gdi_errf(err, err_sz, GD_ERR_ARG,
                    "type: expected one of passive, paper, geyer, impedance, pd");
  /* common fields */
  CHECK(s->sample_rate > 0, sample_rate, "> 0 Hz");
  CHECK(s->thigh_length > 0, thigh_length, "> 0 m");
  CHECK(s->shank_length > 0, shank_length, "> 0 m");
  CHECK(s->body_weight > 0, body_weight, "> 0 N");
  CHECK(s->contact_load >= 0, contact_load, ">= 0 (fraction of body weight)");
  CHECK(s->unload_load >= 0 && s->unload_load <= s->contact_load, unload_load,
        "in [0, contact_load] (fraction of body weight)");
  CHECK(s->rate_filter >= 0, rate_filter, ">= 0 1/s (0 = off)");
  /* swing target and guards */
  CHECK(s->alpha0 > 0 && s->alpha0 < GDI_R(GD_PI), alpha0, "in (0, 180) deg");
  CHECK(1, c_d, "a finite number");
  CHECK(1, c_v, "a finite number");
  CHECK(s->dalpha_thr >= 0, dalpha_thr, ">= 0");
  CHECK(s->clearance_ratio > 0 && s->clearance_ratio <= 1, clearance_ratio, "in (0, 1]");
  /* paper controller */
  CHECK(s->k_flex >= 0, k_flex, ">= 0 N·m·s/rad");
  CHECK(s->passive_time >= 0, passive_time, ">= 0 s");
  CHECK(1, passive_rate_min, "a finite number (rad/s)");
  CHECK(s->alpha_extend > 0 && s->alpha_extend < GDI_R(GD_PI), alpha_extend,
        "in (0, 180) deg");
  CHECK(s->k_extend >= 0, k_extend, ">= 0 N·m/rad");
  CHECK(s->b_extend >= 0, b_extend, ">= 0 N·m·s/rad");
  CHECK(s->theta_extend > GDI_R(-0.5) && s->theta_extend < GDI_R(2.5), theta_extend,
        "in (-28.6, 143) deg");
  /* geyer logic */
  CHECK(s->rate_delay >= 0, rate_delay, ">= 0 s");
  CHECK(s->k_h1 >= 0, k_h1, ">= 0");
  CHECK(s->k_h2 >= 0, k_h2, ">= 0");
  CHECK(s->k_stop >= 0, k_stop, ">= 0 N·m/rad");
  CHECK(s->dalpha_max > 0, dalpha_max, "> 0 rad/s");
  CHECK(s->k_ext >= 0, k_ext, ">= 0 N·m/m");
  CHECK(s->hip_kp >= 0, hip_kp, ">= 0 N·m/rad");
  CHECK(s->hip_kd >= 0, hip_kd, ">= 0 N·m·s/rad");
  /* pd / limiter */
  CHECK(s->pd.kp >= 0, pd.kp, ">= 0 N·m/rad");
  CHECK(s->pd.kd >= 0, pd.kd, ">= 0 N·m·s/rad");
  CHECK(s->pd.torque_max >= 0, pd.torque_max, ">= 0 N·m (0 = no limit)");
  CHECK(s->pd.rate_max >= 0, pd.rate_max, ">= 0 N·m/s (0 = no limit)");
  /* impedance states */
  for (int i = 0; i < 4; i++) {
    const gdImpState* st = &s->imp.state[i];
    GD_TRY(check_joint(&st->knee, i, "knee", err, err_sz));
    GD_TRY(check_joint(&st->ankle, i, "ankle", err, err_sz));
    int used = 0;
    for (int j = 0; j < 2; j++) {
      const gdCtrlCond* c = &st->cond[j];
      if (c->signal < 0 || c->signal >= GD_NSIGNAL || !GDI_FINITE(c->threshold))
        return gdi_errf(err, err_sz, GD_ERR_ARG,
                        "imp.state[%d].cond[%d]: expected a known signal and a finite threshold",
                        i, j);
      used += c->signal != GD_SIG_NONE;
    }
    if (s->type == GD_CTRL_IMPEDANCE && used == 0)
      return gdi_errf(err, err_sz, GD_ERR_ARG,
                      "imp.state[%d]: expected at least one exit condition", i);
  }
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* init                                                                     */

/* enter a state: reset its clock */
static void enter(gdController* c, int state) {
  c->state = state;
  c->t_state = GDI_R(0.0);
}

gdStatus gd_ctrl_init(gdController* c, const gdCtrlSettings* s) {
  if (!c || !s) return GD_ERR_ARG;
  GD_TRY(gd_ctrl_check(s, NULL, 0));
  /* derived coefficients, once */
  gdPdTrackSettings pd = s->pd;
  pd.sample_rate = s->sample_rate;
  GD_TRY(gd_pdtrack_init(&c->pd, &pd));
  c->s = s;
  c->dt = GDI_R(1.0) / s->sample_rate;
  c->inv_bw = GDI_R(1.0) / s->body_weight;
  c->leg_full = s->thigh_length + s->shank_length;
  c->leg_clr = s->clearance_ratio * c->leg_full;
  /* backward-Euler first-order low-pass: y += a (x − y), a = ω dt / (1 + ω dt) */
  c->rate_a = s->rate_filter > 0 ? s->rate_filter * c->dt / (GDI_R(1.0) + s->rate_filter * c->dt)
                                 : GDI_R(1.0);
  c->dalpha = GDI_R(0.0);
  c->filter_started = 0;
  c->peak_seen = 0;
  c->t_swing = GDI_R(0.0);
  c->steps = 0;
  switch (s->type) {
    case GD_CTRL_IMPEDANCE: enter(c, GD_CS_IMP_0); break;
    case GD_CTRL_PD: enter(c, GD_CS_TRACK); break;
    default: enter(c, GD_CS_STANCE); break;
  }
  return GD_OK;
}

void gd_ctrl_start_swing(gdController* c) {
  if (!c || !c->s) return;
  switch (c->s->type) {
    case GD_CTRL_PAPER: enter(c, GD_CS_PASSIVE); break;
    case GD_CTRL_GEYER: enter(c, GD_CS_FLEXION); break;
    case GD_CTRL_IMPEDANCE: enter(c, GD_CS_IMP_2); break;
    default: break;
  }
  /* the next sample is the toe-off sample: its clocks read 0, as after a
   * toe-off detected by the guards */
  c->peak_seen = 0;
  c->t_swing = -c->dt;
  c->t_state = -c->dt;
}

/* ------------------------------------------------------------------------ */
/* per-type laws                                                            */

/* impedance torque of one joint (docs/methods.md §5.2) */
static gdReal imp_torque(const gdImpJoint* j, gdReal th, gdReal rate) {
  gdReal tau = -j->b * rate;
  if (th < j->spring_below) tau -= j->k * (th - j->theta_e);
  gdReal d = th - j->theta_c;
  if (!j->cubic_below || th < j->theta_c) tau -= j->k3 * d * d * d;
  return tau;
}

/* value of a guard signal */
static GDI_ALWAYS_INLINE gdReal signal_value(const gdController* c, const gdCtrlSample* in, int sig) {
  switch (sig) {
    case GD_SIG_KNEE_ANGLE: return in->knee_angle;
    case GD_SIG_KNEE_RATE: return in->knee_rate;
    case GD_SIG_ANKLE_ANGLE: return in->ankle_angle;
    case GD_SIG_ANKLE_RATE: return in->ankle_rate;
    case GD_SIG_LOAD: return in->load * c->inv_bw;
    case GD_SIG_TIME: return c->t_state;
    default: return GDI_R(0.0);
  }
}

/* exit guard of an impedance state: AND (any = 0) or OR (any = 1) of the
 * used conditions; a state with no used condition never exits */
static GDI_ALWAYS_INLINE int imp_guard(const gdController* c, const gdCtrlSample* in, const gdImpState* st) {
  int used = 0, hits = 0;
  for (int j = 0; j < 2; j++) {
    const gdCtrlCond* cd = &st->cond[j];
    if (cd->signal == GD_SIG_NONE) continue;
    gdReal v = signal_value(c, in, cd->signal);
    used++;
    hits += cd->above ? (v > cd->threshold) : (v < cd->threshold);
  }
  if (!used) return 0;
  return st->any ? hits > 0 : hits == used;
}

/* paper §III: guards of the three phases, then the phase torque */
static GDI_ALWAYS_INLINE gdReal paper_step(gdController* c, const gdCtrlSample* in, gdReal L, gdReal alpha,
                         gdReal dalpha, int contact, int unloaded) {
  const gdCtrlSettings* s = c->s;
  int st = c->state;
  /* guards, at most one transition per sample */
  if (st == GD_CS_STANCE) {
    if (unloaded) {
      enter(c, GD_CS_PASSIVE);
      c->t_swing = GDI_R(0.0);
      c->peak_seen = 0;
    }
  } else if (contact) {
    enter(c, GD_CS_STANCE);
  } else if (st == GD_CS_PASSIVE || st == GD_CS_ACTIVE) {
    /* the passive flexion peak: the knee stops flexing for the first time */
    const int peak = st == GD_CS_PASSIVE && !c->peak_seen && in->knee_rate < s->passive_rate_min;
    if (peak) c->peak_seen = 1;
    /* foot past the hip: stop and extend before heel strike */
    if (alpha < s->alpha_extend)
      enter(c, GD_CS_EXTEND);
    /* passive flexion insufficient: the leg is still too long at the passive
     * flexion peak, or when the passive window ends before the peak */
    else if (st == GD_CS_PASSIVE && L > c->leg_clr &&
             (peak || (!c->peak_seen && c->t_swing >= s->passive_time)))
      enter(c, GD_CS_ACTIVE);
  }
  /* phase torque */
  switch (c->state) {
    case GD_CS_ACTIVE:
      /* τ = −k·min(α̇, 0), only while flexion is insufficient (L > Lclr) */
      return (L > c->leg_clr && dalpha < 0) ? -s->k_flex * dalpha : GDI_R(0.0);
    case GD_CS_EXTEND:
      /* stop and extend: spring toward θe, damping brakes the knee */
      return -s->k_extend * (in->knee_angle - s->theta_extend) - s->b_extend * in->knee_rate;
    default: return GDI_R(0.0);
  }
}

/* docs/methods.md §5.1: flexion, hold, stop, extend (torques of active states summed) */
static GDI_ALWAYS_INLINE gdReal geyer_step(gdController* c, const gdCtrlSample* in, gdReal L, gdReal alpha,
                         gdReal dalpha, gdReal alpha_tgt, gdReal alpha_stop, int contact,
                         int unloaded) {
  const gdCtrlSettings* s = c->s;
  int st = c->state;
  /* guards, at most one transition per sample */
  if (st == GD_CS_STANCE) {
    if (unloaded) {
      enter(c, GD_CS_FLEXION);
      c->t_swing = GDI_R(0.0);
    }
  } else if (contact) {
    enter(c, GD_CS_STANCE);
  } else if (st == GD_CS_FLEXION) {
    /* flexion ends at the clearance length; reaching the stop angle while
     * still flexing goes straight to stop (our addition: the chart assumes
     * the clearance length is always reached first) */
    if (alpha < alpha_stop)
      enter(c, GD_CS_STOP);
    else if (L < c->leg_clr)
      enter(c, GD_CS_HOLD);
  } else if (st == GD_CS_HOLD) {
    if (alpha < alpha_stop) enter(c, GD_CS_STOP);
  } else if (st == GD_CS_STOP) {
    /* the leg starts to retract */
    if (dalpha >= 0) enter(c, GD_CS_STOP_EXTEND);
  }
  gdReal wk = in->knee_rate, tau = GDI_R(0.0);
  st = c->state;
  if (st == GD_CS_FLEXION) tau += dalpha < 0 ? -s->k_flex * dalpha : GDI_R(0.0);
  if (st == GD_CS_HOLD || st == GD_CS_STOP || st == GD_CS_STOP_EXTEND) {
    /* hold: damp further flexion; resist extension faster than the leg */
    if (wk >= 0) tau -= s->k_h1 * wk;
    if (wk < 0 && wk < dalpha) {
      gdReal h = -s->k_h2 * wk * (alpha - alpha_tgt) * (dalpha - wk);
      if (h > 0) tau += h;
    }
  }
  if ((st == GD_CS_STOP || st == GD_CS_STOP_EXTEND) && alpha < alpha_stop &&
      dalpha < s->dalpha_max)
    /* stop: flexion torque that brakes the forward swing near the target */
    tau += s->k_stop * (alpha_stop - alpha) * (GDI_R(1.0) - dalpha / s->dalpha_max);
  if (st == GD_CS_STOP_EXTEND)
    /* extend: extension torque on the leg-length deficit (sign chosen so that
     * it extends; the transcript's N·m/rad is N·m/m here) */
    tau -= s->k_ext * (c->leg_full - L);
  return tau;
}

/* ------------------------------------------------------------------------ */
/* step                                                                     */

/* the step; leg = [L, α, α̇] of the sample when the caller has them (the
 * swing simulation), NULL: computed here (inlined into both entries, the
 * NULL test folds away) */
static GDI_ALWAYS_INLINE gdStatus step(gdController* c, const gdCtrlSample* in,
                                       gdCtrlCommand* out, const gdReal* leg) {
  if (!c || !c->s || !in || !out) return GD_ERR_ARG;
  const gdCtrlSettings* s = c->s;
  int prev = c->state;
  gdReal tau = GDI_R(0.0), hip = GDI_R(0.0), ankle = GDI_R(0.0);
  gdReal L = GDI_R(0.0), alpha = GDI_R(0.0), dalpha = GDI_R(0.0), alpha_tgt = GDI_R(0.0);

  /* the inputs the type reads must be finite: one test on their sum (a NaN
   * or an infinity anywhere makes it non-finite) */
  const int swing = s->type == GD_CTRL_PAPER || s->type == GD_CTRL_GEYER;
  gdReal sum = in->knee_angle + in->knee_rate + in->load;
  if (swing) sum += in->thigh_angle + in->thigh_rate + in->hip_speed + in->stance_offset;
  if (!GDI_FINITE(sum)) {
    out->knee_torque = c->pd.tau;
    out->hip_torque = out->ankle_torque = GDI_R(0.0);
    out->state = c->state;
    out->changed = 0;
    out->saturated = 0u;
    return GD_ERR_NONFINITE;
  }
  /* clocks advance by one sample */
  c->t_state += c->dt;
  c->t_swing += c->dt;
  c->steps++;

  if (swing) {
    /* leg geometry and the filtered leg-angle rate */
    gdReal raw;
    if (leg)
      L = leg[0], alpha = leg[1], raw = leg[2];
    else
      gdi_ctrl_leg(s->thigh_length, s->shank_length, in->thigh_angle, in->thigh_rate,
                   in->knee_angle, in->knee_rate, &L, &alpha, &raw);
    if (c->filter_started)
      c->dalpha += c->rate_a * (raw - c->dalpha);
    else
      c->dalpha = raw;
    c->filter_started = 1;
    dalpha = c->dalpha;
    /* contact and unloading from the load */
    gdReal lf = in->load * c->inv_bw;
    int contact = lf > s->contact_load, unloaded = lf < s->unload_load;
    /* target leg angle (SIMBICON style) and the stop angle */
    alpha_tgt = s->alpha0 - s->c_d * in->stance_offset - s->c_v * in->hip_speed;
    gdReal alpha_stop = alpha_tgt + s->dalpha_thr;
    if (s->type == GD_CTRL_PAPER) {
      tau = paper_step(c, in, L, alpha, dalpha, contact, unloaded);
    } else {
      /* α̇ is enabled rate_delay after toe-off */
      if (c->state == GD_CS_STANCE || c->t_swing < s->rate_delay) dalpha = GDI_R(0.0);
      tau = geyer_step(c, in, L, alpha, dalpha, alpha_tgt, alpha_stop, contact, unloaded);
      /* swing hip PD toward α_tgt (flexion + swings the leg forward: α falls) */
      if (c->state != GD_CS_STANCE)
        hip = s->hip_kp * (alpha - alpha_tgt) + s->hip_kd * dalpha;
    }
  } else if (s->type == GD_CTRL_IMPEDANCE) {
    /* guard of the current state, then the impedance of the new state */
    int i = c->state - GD_CS_IMP_0;
    if (i < 0 || i > 3) i = 0;
    if (imp_guard(c, in, &s->imp.state[i])) {
      i = (i + 1) & 3;
      enter(c, GD_CS_IMP_0 + i);
    }
    const gdImpState* st = &s->imp.state[i];
    tau = imp_torque(&st->knee, in->knee_angle, in->knee_rate);
    ankle = GDI_FINITE(in->ankle_angle) && GDI_FINITE(in->ankle_rate)
                ? imp_torque(&st->ankle, in->ankle_angle, in->ankle_rate)
                : GDI_R(0.0);
  } else if (s->type == GD_CTRL_PD) {
    /* pd law toward the sample's reference (the limiter follows below) */
    tau = c->pd.kp * (in->knee_ref - in->knee_angle) + c->pd.kd * (in->knee_rate_ref - in->knee_rate) +
          in->knee_torque_ff;
  }

  /* every knee command goes through the torque / rate limiter */
  out->knee_torque = gdi_pdtrack_limit(&c->pd, tau);
  out->saturated = c->pd.saturated;
  out->hip_torque = hip;
  out->ankle_torque = ankle;
  out->leg_angle = alpha;
  out->leg_rate = dalpha;
  out->leg_length = L;
  out->alpha_target = alpha_tgt;
  out->state = c->state;
  out->changed = c->state != prev;
  return GD_OK;
}

gdStatus gd_ctrl_step(gdController* c, const gdCtrlSample* in, gdCtrlCommand* out) {
  return step(c, in, out, NULL);
}

gdStatus gdi_ctrl_step_leg(gdController* c, const gdCtrlSample* in, gdCtrlCommand* out,
                           const gdReal leg[3]) {
  return step(c, in, out, leg);
}
