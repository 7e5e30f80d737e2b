/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Smallest program against an installed gaitdyn: low-pass a noisy signal
 * with the zero-lag Butterworth and report the residual. Exit 0 on success. */
#include <gaitdyn/gaitdyn.h>
#include <gaitdyn/gyro/filter_zerolag.h>
#include <math.h>
#include <stdio.h>

int main(void) {
  enum { N = 500 };
  double x[N], y[N];
  /* a 1 Hz sine at 100 Hz with a 25 Hz disturbance */
  for (int i = 0; i < N; i++) x[i] = sin(2 * 3.141592653589793 * i / 100.0) + 0.2 * sin(2 * 3.141592653589793 * 25.0 * i / 100.0);
  gdStatus s = gd_filter_zerolag(y, x, N, GD_LOWPASS, 2, 6.0, 100.0);
  if (s != GD_OK) {
    fprintf(stderr, "consumer: %s\n", gd_status_str(s));
    return 1;
  }
  double worst = 0;
  for (int i = 50; i < N - 50; i++) worst = fmax(worst, fabs(y[i] - sin(2 * 3.141592653589793 * i / 100.0)));
  printf("gaitdyn %s: residual after 6 Hz zero-lag low-pass %.4f\n", GD_VERSION_STRING, worst);
  return worst < 0.05 ? 0 : 1;
}
