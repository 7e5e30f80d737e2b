# SPDX-License-Identifier: GPL-3.0-or-later
# Examples: small complete programs against the public API.

# the per-sample dynamics core: a damped passive swing with RK4
add_executable(simulate_swing simulate_swing.c)
target_link_libraries(simulate_swing PRIVATE gaitdyn_static)
gd_target_flags(simulate_swing)

# the knee controller in static memory (firmware style), double against the
# library and float against the core built with GD_USE_SINGLE
add_executable(embedded_ctrl embedded_ctrl.c)
target_link_libraries(embedded_ctrl PRIVATE gaitdyn_static)
gd_target_flags(embedded_ctrl)
# gaitdyn_core_float: the core's sources (those of gdo_core) with the
# controller in single precision, as firmware builds it (embedded/)
get_target_property(GD_CORE_SOURCES gdo_core SOURCES)
get_target_property(GD_CORE_DIR gdo_core SOURCE_DIR)
list(TRANSFORM GD_CORE_SOURCES PREPEND ${GD_CORE_DIR}/)
foreach(src ${GD_CORE_SOURCES}) # with src/core's per-file options (inverse_batch.c)
  get_source_file_property(opts ${src} DIRECTORY ${GD_CORE_DIR} COMPILE_OPTIONS)
  if(opts)
    set_source_files_properties(${src} PROPERTIES COMPILE_OPTIONS "${opts}")
  endif()
endforeach()
add_library(gaitdyn_core_float STATIC ${GD_CORE_SOURCES})
target_include_directories(gaitdyn_core_float PUBLIC ${PROJECT_SOURCE_DIR}/include
                           PRIVATE ${PROJECT_SOURCE_DIR}/src ${GD_CORE_DIR})
target_compile_definitions(gaitdyn_core_float PUBLIC GD_USE_SINGLE)
target_link_libraries(gaitdyn_core_float PUBLIC ${M_LIBRARY})
gd_target_flags(gaitdyn_core_float)
add_executable(embedded_ctrl_float embedded_ctrl.c)
target_link_libraries(embedded_ctrl_float PRIVATE gaitdyn_core_float)
gd_target_flags(embedded_ctrl_float)
# the same example cross-built for a Cortex-M4F, run in QEMU and compared
# with embedded_ctrl_float (embedded/check.sh; skips without the toolchain)
if(GD_BUILD_TESTS)
  add_test(NAME embedded_m4 COMMAND bash ${PROJECT_SOURCE_DIR}/embedded/check.sh
           ${CMAKE_CURRENT_BINARY_DIR}/embedded-m4 $<TARGET_FILE:embedded_ctrl_float>)
  set_tests_properties(embedded_m4 PROPERTIES SKIP_RETURN_CODE 77 LABELS "embedded" TIMEOUT 300)
endif()
# whole-trial inverse dynamics: a model from anthropometry (or a JSON file) and the trial pipeline
add_executable(inverse_trial inverse_trial.c)
target_link_libraries(inverse_trial PRIVATE gaitdyn_static)
gd_target_flags(inverse_trial)

# stride length and velocity from thigh/shank gyroscopes on the synthetic walker
add_executable(stride_length stride_length.c)
target_link_libraries(stride_length PRIVATE gaitdyn_static)
gd_target_flags(stride_length)
