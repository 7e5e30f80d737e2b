/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: umbrella header. Lower-limb gait dynamics: a two-link thigh/shank
 * sagittal model with a hydraulic knee damper, inverse and forward dynamics,
 * leg geometry, swing control, gyroscope gait analysis, strength capacity
 * and actuator demand. See README.md and docs/. */
#ifndef GAITDYN_GAITDYN_H
#define GAITDYN_GAITDYN_H

#define GD_VERSION_MAJOR 0
#define GD_VERSION_MINOR 1
#define GD_VERSION_PATCH 0
#define GD_VERSION_STRING "0.1.0"

#include "gaitdyn/core/types.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/preset.h"
#include "gaitdyn/core/anthro.h"
#include "gaitdyn/core/kinematics.h"
#include "gaitdyn/trial/trial.h"
#include "gaitdyn/core/dynamics.h"
#include "gaitdyn/core/damper.h"
#include "gaitdyn/trial/simulate.h"
#include "gaitdyn/core/control.h"
#include "gaitdyn/trial/swing.h"
#include "gaitdyn/trial/constrain.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/io/model_json.h"
#include "gaitdyn/io/controller_json.h"
#include "gaitdyn/io/c3d.h"
#include "gaitdyn/trial/markers.h"
#include "gaitdyn/gyro/imu.h"
#include "gaitdyn/gyro/events.h"
#include "gaitdyn/gyro/temporal.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/gyro/virtual_imu.h"
#include "gaitdyn/gyro/synth.h"
#include "gaitdyn/gyro/spatial.h"
#include "gaitdyn/gyro/anchor.h"
#include "gaitdyn/gyro/zupt.h"
#include "gaitdyn/core/mvt.h"
#include "gaitdyn/trial/capacity.h"
#include "gaitdyn/trial/actuator.h"

#endif /* GAITDYN_GAITDYN_H */
