/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: a sensor map for gyroscope recordings (include/gaitdyn/gyro/gait_map.h):
 * the JSON is parsed in io (sensor_map.h); here every sensor must name a leg
 * segment, once. */
#include <stdio.h>

#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_map.h"
#include "core/internal.h"

gdStatus gd_gait_map_read(const char* path, gdSensorMap* m, char* err, size_t err_sz) {
  GD_TRY(gd_sensor_map_read(path, m, err, err_sz));
  int seen[2][GD_NSEG] = {{0}};
  for (size_t k = 0; k < m->nsensors; k++) {
    int side, seg;
    const char* nm = m->sensor[k].sensor;
    gdStatus st = GD_OK;
    if (!gd_gait_map_segment(nm, &side, &seg))
      st = gdi_errf(err, err_sz, GD_ERR_FORMAT,
                    "%s: sensors.%s: not a leg segment (expected {left,right}_{thigh,shank,foot})", path, nm);
    else if (seen[side][seg]++)
      st = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: sensors.%s: that segment is given twice", path, nm);
    if (st != GD_OK) {
      *m = (gdSensorMap){0};
      return st;
    }
  }
  return GD_OK;
}
