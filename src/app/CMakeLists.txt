# SPDX-License-Identifier: GPL-3.0-or-later
# app: the main job (analyze), its HTML report and figures (PLplot, cJSON)
gd_layer(app SOURCES
  analyze.c
  analyze_gyro.c
  analyze_input.c
  analyze_kinetics.c
  analyze_speed.c
  analyze_write.c
  gait_summary.c
  normative.c
  plot.c
  report.c
  report_pdf.c
  DEPS PkgConfig::PLPLOT PkgConfig::CJSON PkgConfig::PANGOCAIRO)
# normative gait data (CC BY-SA 4.0, data/normative/NOTICE.md): found installed, else in the source tree
target_compile_definitions(gdo_app PRIVATE
  GD_NORMATIVE_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/gaitdyn/normative"
  GD_NORMATIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}/data/normative")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/normative/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitdyn/normative)
