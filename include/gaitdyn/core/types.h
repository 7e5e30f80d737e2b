/* SPDX-License-Identifier: MIT */
/* gaitdyn: scalar type, status codes, warnings and the export macro.
 *
 * Every function of the library that can fail returns a gdStatus. GD_OK is 0;
 * gd_status_str() gives static text for every code. The library never exits
 * and never prints; numerical trouble is counted in gdWarningStat records
 * that live in the caller's data. */
#ifndef GAITDYN_TYPES_H
#define GAITDYN_TYPES_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32) && defined(GD_SHARED_BUILD)
#define GD_API __declspec(dllexport)
#elif defined(__GNUC__)
#define GD_API __attribute__((visibility("default")))
#else
#define GD_API
#endif

/* Scalar of the real-time controller path. Double by default; define
 * GD_USE_SINGLE for a float build of the controller (microcontrollers with a
 * single-precision FPU). Dynamics and analysis always use double. */
#ifdef GD_USE_SINGLE
typedef float gdReal;
#else
typedef double gdReal;
#endif

/* π and the radians of a degree (double constants; C11 has no M_PI). The
 * whole library spells them so: GD_DEG is the double nearest π/180. */
#define GD_PI 3.14159265358979323846
#define GD_DEG (GD_PI / 180.0)

/* Result codes. Small, stable, with static message text. */
typedef enum gdStatus {
  GD_OK = 0,          /* success */
  GD_ERR_ARG,         /* invalid argument: NULL, out of range, inconsistent */
  GD_ERR_MODEL,       /* model parameters failed validation */
  GD_ERR_NONFINITE,   /* NaN or Inf in input, state or result */
  GD_ERR_SINGULAR,    /* mass matrix (or another system) not invertible */
  GD_ERR_WORKSPACE,   /* caller buffer too small or misaligned */
  GD_ERR_NOMEM,       /* allocation failed (offline paths only) */
  GD_ERR_IO,          /* file could not be opened, read or written */
  GD_ERR_FORMAT,      /* file content malformed or truncated */
  GD_ERR_UNITS,       /* missing or unknown units */
  GD_ERR_DOMAIN,      /* value outside the domain where the method holds */
  GD_ERR_NODATA,      /* input empty, or nothing of the requested kind found */
  GD_ERR_UNSUPPORTED, /* valid input using a feature not implemented */
  GD_NSTATUS
} gdStatus;

/* Static, non-NULL text for a status (also for out-of-range values). */
GD_API const char* gd_status_str(gdStatus s);

/* Numerical-health warnings, counted in the caller's data, never printed. */
typedef enum gdWarning {
  GD_WARN_NONFINITE = 0, /* non-finite state or torque produced */
  GD_WARN_SINGULAR,      /* mass matrix near singular */
  GD_WARN_KNEE_RANGE,    /* knee angle outside the model's valid range */
  GD_WARN_HYPEREXTENSION,/* knee flexion below zero (hyperextended) */
  GD_WARN_VALVE,         /* damper valve opening clamped to its range */
  GD_WARN_SATURATION,    /* actuator command clamped to its torque/rate limit */
  GD_WARN_EDGE,          /* filter or derivative edge effects near trial ends */
  GD_WARN_GAP,           /* missing samples interpolated */
  GD_NWARNING
} gdWarning;

/* Static, non-NULL text for a warning. */
GD_API const char* gd_warning_str(gdWarning w);

/* Count of a warning and the index (sample or step) where it last occurred. */
typedef struct gdWarningStat {
  long count;       /* number of occurrences */
  long last_index;  /* sample/step index of the last occurrence, -1 if none */
} gdWarningStat;

/* Free a buffer the library returned: strings (gd_model_to_json,
 * gd_actuator_json) and sample or signal arrays (gd_simulate_alloc,
 * gd_imu_resample). NULL is accepted. Structures that own arrays have their
 * own *_free (gd_table_free, gd_trial_free, ...), which free what they own.
 * The older per-buffer names (gd_model_json_free, gd_actuator_json_free,
 * gd_simulate_free, gd_imu_free) remain as thin wrappers of it. Provided by
 * libgaitdyn (the io layer, where allocation lives), not by gaitdyn::core,
 * which returns no buffers. */
GD_API void gd_free(void* p);

/* Progress report of long work: fraction done in [0, 1] (non-decreasing, 1 at
 * the end) and the stage being worked on. Called from the library's thread;
 * it must not call back into the call that reports. */
typedef void (*gdProgressFn)(void* user, double fraction, const char* stage);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_TYPES_H */
