/* SPDX-License-Identifier: MIT */
/* gaitdyn: status and warning text, and the error-buffer helper. */
#include <stdarg.h>
#include <stdio.h>

#include "internal.h"

static const char* const status_text[GD_NSTATUS] = {
  [GD_OK] = "success",
  [GD_ERR_ARG] = "invalid argument",
  [GD_ERR_MODEL] = "model parameters failed validation",
  [GD_ERR_NONFINITE] = "non-finite value (NaN or Inf)",
  [GD_ERR_SINGULAR] = "singular system",
  [GD_ERR_WORKSPACE] = "workspace too small or misaligned",
  [GD_ERR_NOMEM] = "out of memory",
  [GD_ERR_IO] = "file could not be opened, read or written",
  [GD_ERR_FORMAT] = "malformed or truncated file content",
  [GD_ERR_UNITS] = "missing or unknown units",
  [GD_ERR_DOMAIN] = "value outside the method's domain",
  [GD_ERR_NODATA] = "no usable data",
  [GD_ERR_UNSUPPORTED] = "unsupported feature",
};

static const char* const warning_text[GD_NWARNING] = {
  [GD_WARN_NONFINITE] = "non-finite state or torque",
  [GD_WARN_SINGULAR] = "mass matrix near singular",
  [GD_WARN_KNEE_RANGE] = "knee angle outside the model's valid range",
  [GD_WARN_HYPEREXTENSION] = "knee hyperextended (flexion below zero)",
  [GD_WARN_VALVE] = "damper valve opening clamped",
  [GD_WARN_SATURATION] = "actuator command saturated",
  [GD_WARN_EDGE] = "filter or derivative edge effects",
  [GD_WARN_GAP] = "missing samples interpolated",
};

const char* gd_status_str(gdStatus s) {
  if ((int)s < 0 || s >= GD_NSTATUS || !status_text[s]) return "unknown status";
  return status_text[s];
}

const char* gd_warning_str(gdWarning w) {
  if ((int)w < 0 || w >= GD_NWARNING || !warning_text[w]) return "unknown warning";
  return warning_text[w];
}

gdStatus gdi_errf(char* err, size_t err_sz, gdStatus s, const char* fmt, ...) {
  if (err && err_sz) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, err_sz, fmt, ap);
    va_end(ap);
  }
  return s;
}
