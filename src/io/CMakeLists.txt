# SPDX-License-Identifier: GPL-3.0-or-later
# io: file formats, recording readers and the JSON serialisers (libcsv, cJSON;
# libexpat for the OpenSim ExternalLoads XML, GLOBAL so the libraries link it)
pkg_check_modules(EXPAT REQUIRED GLOBAL IMPORTED_TARGET expat)
gd_layer(io SOURCES
  alloc.c
  atomic.c
  c3d.c
  c3d_grf.c
  csv.c
  file.c
  grf.c
  grf_build.c
  grf_opensim.c
  grf_read.c
  grf_table.c
  io.c
  lines.c
  opensim.c
  table.c
  trc.c
  unit.c
  json/controller_json.c
  json/model_json.c
  json/sensor_map_json.c
  DEPS PkgConfig::CJSON PkgConfig::EXPAT)
target_include_directories(gdo_io PRIVATE ${CSV_INCLUDE_DIR})
