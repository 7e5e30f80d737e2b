# SPDX-License-Identifier: GPL-3.0-or-later
# app: the main job (analyze), its HTML report and figures (PLplot, cJSON)
gd_layer(app SOURCES
  analyze.c
  analyze_kinetics.c
  plot.c
  report.c
  DEPS PkgConfig::PLPLOT PkgConfig::CJSON)
