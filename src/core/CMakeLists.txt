# SPDX-License-Identifier: MIT
# core: libm only; no GSL, cJSON, libcsv or file I/O; no heap in anything per sample
gd_layer(core SOURCES
  anthro.c
  controller.c
  damper.c
  data.c
  events_stream.c
  filter.c
  forward.c
  integrate.c
  inverse.c
  inverse_batch.c
  kinematics.c
  knee_step.c
  lagrange.c
  model.c
  mvt.c
  newton_euler.c
  pdtrack.c
  preset.c
  status.c
  DEPS ${M_LIBRARY})
# the batch inverse-dynamics kernel alone gets fast-math, for glibc's vector sin/cos
set_source_files_properties(inverse_batch.c PROPERTIES COMPILE_OPTIONS "-O3;-ffast-math;-fopenmp-simd")
