/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Every gdStatus and gdWarning has a non-empty, unique message. */
#include "gaitdyn/core/types.h"
#include "test.h"

int main(void) {
  for (int i = 0; i < GD_NSTATUS; i++) {
    const char* s = gd_status_str((gdStatus)i);
    GD_CHECK(s && *s && strcmp(s, "unknown status") != 0);
    for (int j = 0; j < i; j++) GD_CHECK(strcmp(s, gd_status_str((gdStatus)j)) != 0);
  }
  for (int i = 0; i < GD_NWARNING; i++) {
    const char* s = gd_warning_str((gdWarning)i);
    GD_CHECK(s && *s && strcmp(s, "unknown warning") != 0);
    for (int j = 0; j < i; j++) GD_CHECK(strcmp(s, gd_warning_str((gdWarning)j)) != 0);
  }
  GD_CHECK(strcmp(gd_status_str(GD_NSTATUS), "unknown status") == 0);
  GD_CHECK(strcmp(gd_status_str((gdStatus)-1), "unknown status") == 0);
  GD_CHECK(strcmp(gd_warning_str(GD_NWARNING), "unknown warning") == 0);
  return gd_test_result();
}
