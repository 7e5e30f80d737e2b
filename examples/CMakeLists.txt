# SPDX-License-Identifier: GPL-3.0-or-later
# Examples: small complete programs against the public API.

# the per-sample dynamics core: a damped passive swing with RK4
add_executable(simulate_swing simulate_swing.c)
target_link_libraries(simulate_swing PRIVATE gaitdyn_static)
gd_target_flags(simulate_swing)

# the knee controller in static memory (firmware style), double against the
# library and float (GD_USE_SINGLE) from the controller sources alone
add_executable(embedded_ctrl embedded_ctrl.c)
target_link_libraries(embedded_ctrl PRIVATE gaitdyn_static)
gd_target_flags(embedded_ctrl)
add_executable(embedded_ctrl_float embedded_ctrl.c ../src/core/controller.c ../src/core/pdtrack.c ../src/core/status.c)
target_include_directories(embedded_ctrl_float PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(embedded_ctrl_float PRIVATE GD_USE_SINGLE)
target_link_libraries(embedded_ctrl_float PRIVATE ${M_LIBRARY})
gd_target_flags(embedded_ctrl_float)
# whole-trial inverse dynamics: a model from anthropometry (or a JSON file) and the trial pipeline
add_executable(inverse_trial inverse_trial.c)
target_link_libraries(inverse_trial PRIVATE gaitdyn_static)
gd_target_flags(inverse_trial)

# stride length and velocity from thigh/shank gyroscopes on the synthetic walker
add_executable(stride_length stride_length.c)
target_link_libraries(stride_length PRIVATE gaitdyn_static)
gd_target_flags(stride_length)
