/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: umbrella header. Lower-limb gait dynamics: a two-link thigh/shank
 * sagittal model with a hydraulic knee damper, inverse and forward dynamics,
 * leg geometry, swing control, gyroscope gait analysis, strength capacity
 * and actuator demand. See README.md and docs/.
 *
 * Every module header of the library, layer by layer from the bottom (a
 * layer uses only the layers above it in this list), each in pipeline order.
 * Firmware that links gaitdyn::core alone includes only core/ headers. */
#ifndef GAITDYN_GAITDYN_H
#define GAITDYN_GAITDYN_H

/* Library version (semantic versioning; the shared libraries' SOVERSION is
 * the major number). */
#define GD_VERSION_MAJOR 0
#define GD_VERSION_MINOR 1
#define GD_VERSION_PATCH 0
#define GD_VERSION_STRING "0.1.0"

/* ---- core: libgaitdyn-core (gaitdyn::core), MIT, libm only, no heap per sample */
#include "gaitdyn/core/types.h"         /* gdReal, gdStatus, warnings, GD_API */
#include "gaitdyn/core/model.h"         /* gdModel: segments, damper, validation, lumping, prosthesis */
#include "gaitdyn/core/preset.h"        /* named models: "paper", "winter75" */
#include "gaitdyn/core/anthro.h"        /* segment parameters from mass and height (Winter, de Leva) */
#include "gaitdyn/core/kinematics.h"    /* leg geometry: joints, foot, leg length and angle */
#include "gaitdyn/core/dynamics.h"      /* Lagrangian terms, forward and inverse dynamics, integrators */
#include "gaitdyn/core/damper.h"        /* hydraulic knee damper: length, force, torque */
#include "gaitdyn/core/newton_euler.h"  /* Newton-Euler inverse dynamics of one segment */
#include "gaitdyn/core/knee_step.h"     /* the knee alone with the thigh prescribed */
#include "gaitdyn/core/control.h"       /* knee (hip, ankle) controllers, PD tracker */
#include "gaitdyn/core/filter.h"        /* causal Butterworth filters, derivative */
#include "gaitdyn/core/events_stream.h" /* gait events, streaming event detector */
#include "gaitdyn/core/mvt.h"           /* maximum voluntary joint torque */

/* ---- io: the data the analyses take and the files they come from */
#include "gaitdyn/io/unit.h"            /* units from column-name suffixes */
#include "gaitdyn/io/table.h"           /* gdTable: named time series, metadata */
#include "gaitdyn/io/atomic.h"          /* atomic output files */
#include "gaitdyn/io/csv.h"             /* CSV tables (whole and row by row) */
#include "gaitdyn/io/opensim.h"         /* OpenSim .mot/.sto tables */
#include "gaitdyn/io/trc.h"             /* .trc marker trajectories */
#include "gaitdyn/io/c3d.h"             /* C3D motion-capture files */
#include "gaitdyn/io/io.h"              /* any table format by file name */
#include "gaitdyn/io/grf.h"             /* gdGrf: one foot's ground reaction force */
#include "gaitdyn/io/grf_table.h"       /* ground reaction forces from table columns */
#include "gaitdyn/io/grf_opensim.h"     /* OpenSim ExternalLoads ground reaction forces */
#include "gaitdyn/io/grf_read.h"        /* ground reaction forces from a file, both feet */
#include "gaitdyn/io/c3d_grf.h"         /* ground reaction forces from C3D force platforms */
#include "gaitdyn/io/model_json.h"      /* models as JSON files */
#include "gaitdyn/io/controller_json.h" /* controller settings from JSON */
#include "gaitdyn/io/sensor_map.h"      /* sensor maps (JSON): which columns hold which sensor */

/* ---- gyro: gyroscope gait analysis */
#include "gaitdyn/gyro/imu.h"           /* resampling, sagittal axis and sign, bias */
#include "gaitdyn/gyro/filter_zerolag.h"/* zero-lag Butterworth filter of a recording */
#include "gaitdyn/gyro/events.h"        /* offline event detector, strides */
#include "gaitdyn/gyro/temporal.h"      /* temporal parameters, bouts, turns */
#include "gaitdyn/gyro/gait_read.h"     /* gyroscope recordings from CSV and .sto */
#include "gaitdyn/gyro/gait_map.h"      /* gyroscope recordings through a sensor map */
#include "gaitdyn/gyro/xsens.h"         /* Xsens MT Manager exports, one file per sensor */
#include "gaitdyn/gyro/gait.h"          /* the whole gyroscope pipeline of a recording */
#include "gaitdyn/gyro/gait_acc.h"      /* accelerometers of a recording for the heel-strike impact */
#include "gaitdyn/gyro/gait_params.h"   /* stride parameters by number, per-side statistics */
#include "gaitdyn/gyro/spatial.h"       /* stride length and velocity from thigh and shank */
#include "gaitdyn/gyro/zupt.h"          /* stride length from a foot IMU (zero-velocity updates) */
#include "gaitdyn/gyro/anchor.h"        /* absolute segment angles from an accelerometer */
#include "gaitdyn/gyro/virtual_imu.h"   /* virtual gyroscopes from segment motion */
#include "gaitdyn/gyro/synth.h"         /* synthetic walker with known truth */

/* ---- trial: whole trials */
#include "gaitdyn/trial/markers.h"      /* thigh and shank angles from markers */
#include "gaitdyn/trial/trial.h"        /* whole-trial inverse dynamics (two-link) */
#include "gaitdyn/trial/kinetics.h"     /* whole-trial foot-shank-thigh kinetics with GRF */
#include "gaitdyn/trial/constrain.h"    /* constrained kinematics (paper §IV) */
#include "gaitdyn/trial/simulate.h"     /* forward simulation (GSL) */
#include "gaitdyn/trial/control_run.h"  /* a controller run over a whole recording */
#include "gaitdyn/trial/swing.h"        /* closed-loop swing, toe-off to heel strike */
#include "gaitdyn/trial/tune.h"         /* tuning a prosthetic knee's damper */
#include "gaitdyn/trial/capacity.h"     /* percent of strength capacity */
#include "gaitdyn/trial/actuator.h"     /* actuator demand, motor check, motor JSON */

/* ---- app: libgaitdyn-report (gaitdyn::report), not included here: link
 * libgaitdyn-report and include them yourself.
 *   gaitdyn/app/analyze.h   the main job: everything an input supports
 *   gaitdyn/app/report.h    reports of a results directory
 *   gaitdyn/app/gait_summary.h  the JSON summary of a gyroscope analysis
 *   gaitdyn/app/plot.h      figures through PLplot */

#endif /* GAITDYN_GAITDYN_H */
