# SPDX-License-Identifier: GPL-3.0-or-later
# trial: whole-trial analyses on top of core and gyro (GSL: ODE solver, interpolation, statistics)
gd_layer(trial SOURCES
  actuator.c
  capacity.c
  constrain.c
  grf.c
  markers.c
  simulate.c
  swing.c
  trial.c
  DEPS PkgConfig::GSL)
