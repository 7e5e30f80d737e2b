/* SPDX-License-Identifier: MIT */
/* gaitdyn: sagittal (2-D) Newton-Euler inverse dynamics of one rigid segment
 * and of the three-segment leg (foot, shank, thigh), solved from the distal
 * load (the ground reaction force on the foot) up to the hip.
 *
 * Frame: the sagittal plane of docs/conventions.md, x forward, y up, gravity
 * −g along y. Rotations and moments are about z = x × y (positive turns +x
 * towards +y, i.e. a hanging segment swings forward); angular accelerations
 * of the segments are given in this sense. Everything is in the lab frame
 * (the hip may move), SI units.
 *
 * One segment, with the proximal joint force Fp and moment Mp acting on it
 * (from the segment above) and a distal load (F at point P, free moment Mf):
 *     Fp = m a − F − m g_vec                         g_vec = (0, −g)
 *     Mp = I α − Mf − (p − c) × Fp − (P − c) × F     a × b = ax by − ay bx
 * with c the centre of mass, a its acceleration, α the angular acceleration,
 * p the proximal joint. The chain applies it to the foot with the GRF at the
 * COP, then to the shank with −(ankle force, ankle moment) of the foot at the
 * ankle, then to the thigh with −(knee force, knee moment) at the knee.
 *
 * Net INTERNAL joint moments, sign in the name (docs/conventions.md §4):
 *     hip_flexion_moment           =  Mp(thigh)  moment on the thigh from the
 *                                    pelvis, flexion + (= T1 of the two-link
 *                                    model, gdData.tau_hip)
 *     knee_flexion_moment          = −Mp(shank)  moment on the shank from the
 *                                    thigh, flexion + (= τk, gdData.tau_knee
 *                                    without a damper)
 *     ankle_plantarflexion_moment  = −Mp(foot)   moment on the foot from the
 *                                    shank, plantarflexion (toe down) +
 * The two-link model (dynamics.h) with the foot lumped into its shank, zero
 * GRF and the same hip acceleration gives the same hip and knee values
 * (tests/test_newton_euler.c). Joint forces are the proximal forces ON the
 * distal segment (ankle: on the foot from the shank), lab x/y.
 *
 * Joint power = net moment × joint angular velocity of the same sign
 * (hip flexion, knee flexion, ankle plantarflexion rates, rad/s), in W.
 * Core layer: libm only, no allocation, no I/O. */
#ifndef GAITDYN_NEWTON_EULER_H
#define GAITDYN_NEWTON_EULER_H

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Segments of the chain, distal first. */
typedef enum gdNeSegmentId { GD_NE_FOOT = 0, GD_NE_SHANK, GD_NE_THIGH, GD_NE_NSEG } gdNeSegmentId;

/* Joints, in the order of the arrays below: each joint is the proximal joint
 * of the segment with the same index. Names carry the positive sense. */
typedef enum gdNeJointId {
  GD_ANKLE_PLANTARFLEXION = 0, /* proximal joint of the foot */
  GD_KNEE_FLEXION,             /* proximal joint of the shank */
  GD_HIP_FLEXION,              /* proximal joint of the thigh */
  GD_NE_NJOINT
} gdNeJointId;

/* One rigid segment at one instant (lab frame). */
typedef struct gdNeSegment {
  double mass;       /* kg, >= 0 */
  double inertia;    /* kg·m², about the centre of mass (sagittal axis), >= 0 */
  double com[2];     /* m, centre of mass (x forward, y up) */
  double com_acc[2]; /* m/s², linear acceleration of the centre of mass */
  double ang_acc;    /* rad/s², angular acceleration about +z (x towards y) */
  double prox[2];    /* m, proximal joint (foot: ankle, shank: knee, thigh: hip) */
  double dist[2];    /* m, distal joint (shank: ankle, thigh: knee; foot: unused) */
} gdNeSegment;

/* A load acting ON a segment: force at a point plus a free moment. */
typedef struct gdNeLoad {
  double force[2]; /* N, lab x/y (GRF: force of the ground on the foot) */
  double point[2]; /* m, point of application (GRF: centre of pressure) */
  double moment;   /* N·m, free moment about +z (sagittal component; 0 for a flat 2-D plate) */
} gdNeLoad;

/* Proximal joint reaction of one segment, acting ON it. */
typedef struct gdNeJoint {
  double force[2]; /* N, lab x/y */
  double moment;   /* N·m, about +z (not yet the anatomical sign) */
} gdNeJoint;

/* Result of the chain: anatomical signs, indexed by gdNeJointId. */
typedef struct gdNeChainResult {
  double moment[GD_NE_NJOINT]; /* N·m, net internal: ankle plantarflexion, knee flexion, hip flexion + */
  double force[GD_NE_NJOINT][2]; /* N, proximal joint force on the distal segment, lab x/y */
  double power[GD_NE_NJOINT];  /* W, moment × joint angular velocity (0 when not given) */
  gdNeJoint raw[GD_NE_NSEG];   /* the per-segment solutions, +z moments */
} gdNeChainResult;

/* The sign that turns a +z proximal moment of segment j into the anatomical
 * moment of joint j: +1 hip, −1 knee, −1 ankle. */
GD_API double gd_ne_joint_sign(gdNeJointId j);

/* Newton-Euler of one segment: the proximal joint reaction out from the
 * segment state seg, the distal load (NULL = none) and gravity g (m/s², the
 * magnitude, acting along −y). GD_ERR_ARG (NULL seg/out), GD_ERR_NONFINITE
 * (a non-finite input or result; out then holds NaN). */
GD_API gdStatus gd_ne_segment(const gdNeSegment* seg, const gdNeLoad* load, double gravity,
                              gdNeJoint* out);

/* The three-segment chain seg[GD_NE_FOOT..GD_NE_THIGH] from the ground load
 * grf on the foot (NULL = foot in the air) up. The shank's distal point is
 * where the foot's ankle reaction is applied (normally seg[FOOT].prox), the
 * thigh's distal point where the knee reaction is applied. joint_vel
 * (nullable) holds the joint angular velocities in the anatomical sense
 * (rad/s, indexed by gdNeJointId) for the powers. Errors as gd_ne_segment. */
GD_API gdStatus gd_ne_chain(const gdNeSegment seg[GD_NE_NSEG], const gdNeLoad* grf,
                            double gravity, const double joint_vel[GD_NE_NJOINT],
                            gdNeChainResult* out);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_NEWTON_EULER_H */
