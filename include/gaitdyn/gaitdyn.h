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

#include "types.h"
#include "model.h"
#include "anthro.h"
#include "kinematics.h"
#include "trial.h"
#include "dynamics.h"
#include "damper.h"
#include "simulate.h"
#include "control.h"
#include "swing.h"
#include "constrain.h"
#include "io.h"
#include "c3d.h"
#include "markers.h"
#include "imu.h"
#include "events.h"
#include "temporal.h"
#include "gait.h"
#include "virtual_imu.h"
#include "synth.h"
#include "spatial.h"
#include "anchor.h"
#include "zupt.h"
#include "mvt.h"
#include "capacity.h"
#include "actuator.h"

#endif /* GAITDYN_GAITDYN_H */
