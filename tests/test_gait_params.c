/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests for src/gyro/gait_params.c: the stride parameters by number and their
 * per-side statistics, on the synthetic walker whose stride time is known
 * exactly, and against the strides of the result field by field */
#include <math.h>
#include <string.h>

#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_params.h"
#include "gaitdyn/gyro/synth.h"
#include "test.h"

int main(void) {
  gdSynthSettings s = gd_synth_default_settings;
  s.n_strides = 10;
  gdSynthTrial tr;
  GD_CHECK_EQ_INT(gd_synth_walk(&tr, &s), GD_OK);
  gdGaitInput in;
  memset(&in, 0, sizeof in);
  for (int side = 0; side < 2; side++) {
    in.gyro[side][GD_THIGH] = tr.leg[side].thigh.gyro3, in.naxes[side][GD_THIGH] = 3;
    in.gyro[side][GD_SHANK] = tr.leg[side].shank.gyro3, in.naxes[side][GD_SHANK] = 3;
  }
  in.n = tr.n, in.t0 = 0.0, in.rate_hz = tr.rate_hz;
  gdGaitResult r;
  GD_CHECK_EQ_INT(gd_gait_analyze(&r, &in, NULL), GD_OK);
  GD_CHECK(r.nst >= 12);

  /* names: the summary's keys, in order; none past the last */
  GD_CHECK(!strcmp(gd_gait_param_name(0), "stride_time_s") && !strcmp(gd_gait_param_name(10), "velocity_m_s"));
  GD_CHECK(gd_gait_param_name(-1) == NULL && gd_gait_param_name(GD_GAIT_NPARAM) == NULL);

  /* values: the stride's own temporal fields; spatial ones NaN without sp, sp's with it */
  gdSpatial sp[64];
  GD_CHECK(r.nst <= 64);
  for (size_t j = 0; j < r.nst && j < 64; j++) {
    memset(&sp[j], 0, sizeof sp[j]);
    sp[j].stride_length = 1.0 + 0.01 * (double)j, sp[j].velocity = 2.0;
  }
  GD_CHECK_NEAR(gd_gait_param_value(&r, NULL, 3, 0), r.tp[3].stride_time, 0.0);
  GD_CHECK_NEAR(gd_gait_param_value(&r, NULL, 3, 3), r.tp[3].stance_pct, 0.0);
  GD_CHECK(isnan(gd_gait_param_value(&r, NULL, 3, 9)) && isnan(gd_gait_param_value(&r, sp, 3, 11)));
  GD_CHECK_NEAR(gd_gait_param_value(&r, sp, 3, 9), 1.03, 0.0);

  /* statistics: every walking stride of the side, and the walker's exact stride time */
  for (int side = 0; side < 2; side++) {
    size_t n = 0;
    double sum = 0;
    for (size_t j = 0; j < r.nst; j++)
      if (r.st[j].side == side && !(r.st[j].flags & (GD_STRIDE_TURN | GD_STRIDE_TERMINAL)))
        n++, sum += r.tp[j].stride_time;
    gdStat st;
    GD_CHECK_EQ_INT(gd_gait_param_stat(&st, &r, NULL, 0, side), GD_OK);
    GD_CHECK(st.n == n && n >= 6);
    GD_CHECK_NEAR(st.mean, sum / (double)n, 1e-12);
    GD_CHECK_NEAR(st.mean, tr.stride_time, 0.01); /* s, detected against the walker's */
    GD_CHECK_EQ_INT(gd_gait_param_stat(&st, &r, NULL, 9, side), GD_OK);
    GD_CHECK(st.n == 0 || isnan(st.mean)); /* no stride lengths given: nothing finite */
    GD_CHECK_EQ_INT(gd_gait_param_stat(&st, &r, sp, 10, side), GD_OK);
    GD_CHECK_NEAR(st.mean, 2.0, 0.0);
    GD_CHECK_NEAR(st.sd, 0.0, 0.0);
  }
  gdStat st;
  GD_CHECK_EQ_INT(gd_gait_param_stat(&st, &r, NULL, GD_GAIT_NPARAM, 0), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_gait_param_stat(NULL, &r, NULL, 0, 0), GD_ERR_ARG);
  gd_gait_free(&r);
  gd_synth_free(&tr);
  return gd_test_result();
}
