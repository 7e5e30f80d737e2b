/* SPDX-License-Identifier: MIT */
/* gaitdyn: sagittal Newton-Euler of one segment and of the foot-shank-thigh
 * chain (include/gaitdyn/core/newton_euler.h, docs/kinetics.md). */
#include <math.h>
#include <stddef.h>

#include "gaitdyn/core/newton_euler.h"

/* z component of a × b in the plane */
static double cross2(const double a[2], const double b[2]) { return a[0] * b[1] - a[1] * b[0]; }

double gd_ne_joint_sign(gdNeJointId j) { return j == GD_HIP_FLEXION ? 1.0 : -1.0; }

gdStatus gd_ne_segment(const gdNeSegment* seg, const gdNeLoad* load, double gravity, gdNeJoint* out) {
  if (!seg || !out) return GD_ERR_ARG;
  const double zero[2] = {0.0, 0.0};
  const double* F = load ? load->force : zero;
  const double* P = load ? load->point : seg->com;
  const double Mf = load ? load->moment : 0.0;
  /* m a = Fp + F + m g_vec */
  const double Fp[2] = {seg->mass * seg->com_acc[0] - F[0],
                        seg->mass * (seg->com_acc[1] + gravity) - F[1]};
  /* I α = Mp + Mf + (p − c) × Fp + (P − c) × F */
  const double rp[2] = {seg->prox[0] - seg->com[0], seg->prox[1] - seg->com[1]};
  const double rd[2] = {P[0] - seg->com[0], P[1] - seg->com[1]};
  const double Mp = seg->inertia * seg->ang_acc - Mf - cross2(rp, Fp) - cross2(rd, F);
  out->force[0] = Fp[0];
  out->force[1] = Fp[1];
  out->moment = Mp;
  if (!isfinite(Fp[0]) || !isfinite(Fp[1]) || !isfinite(Mp)) {
    out->force[0] = out->force[1] = out->moment = NAN;
    return GD_ERR_NONFINITE;
  }
  return GD_OK;
}

gdStatus gd_ne_chain(const gdNeSegment seg[GD_NE_NSEG], const gdNeLoad* grf, double gravity,
                     const double joint_vel[GD_NE_NJOINT], gdNeChainResult* out) {
  if (!seg || !out) return GD_ERR_ARG;
  gdStatus st = GD_OK;
  gdNeLoad load;
  const gdNeLoad* l = grf;
  for (int k = GD_NE_FOOT; k < GD_NE_NSEG; k++) {
    gdStatus sk = gd_ne_segment(&seg[k], l, gravity, &out->raw[k]);
    if (sk != GD_OK) st = sk;
    /* the reaction on the next segment up, at its distal joint */
    if (k + 1 < GD_NE_NSEG) {
      load.force[0] = -out->raw[k].force[0];
      load.force[1] = -out->raw[k].force[1];
      load.moment = -out->raw[k].moment;
      load.point[0] = seg[k + 1].dist[0];
      load.point[1] = seg[k + 1].dist[1];
      l = &load;
    }
  }
  /* segment k's proximal joint is joint k */
  for (int j = 0; j < GD_NE_NJOINT; j++) {
    out->moment[j] = gd_ne_joint_sign((gdNeJointId)j) * out->raw[j].moment;
    out->force[j][0] = out->raw[j].force[0];
    out->force[j][1] = out->raw[j].force[1];
    out->power[j] = joint_vel ? out->moment[j] * joint_vel[j] : 0.0;
  }
  return st;
}
