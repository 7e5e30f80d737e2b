# SPDX-License-Identifier: GPL-3.0-or-later
# io: file formats, recording readers and the JSON serialisers (libcsv, cJSON)
gd_layer(io SOURCES
  alloc.c
  atomic.c
  c3d.c
  csv.c
  grf.c
  io.c
  lines.c
  opensim.c
  table.c
  trc.c
  unit.c
  json/controller_json.c
  json/model_json.c
  DEPS PkgConfig::CJSON)
target_include_directories(gdo_io PRIVATE ${CSV_INCLUDE_DIR})
