# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzzing (issue 7): one libFuzzer target per parser. The same sources build
# replay tests (tests/data/fuzz/<target>/: crashers found and fixed, kept as
# regression inputs) that run in ctest with any compiler.
set(GD_FUZZ_TARGETS fuzz_csv fuzz_opensim fuzz_trc fuzz_model_json fuzz_c3d fuzz_c3d_grf fuzz_ctrl_json fuzz_motor_json
    fuzz_gyro_csv fuzz_gyro_sto fuzz_gyro_analyze fuzz_grf_xml fuzz_grf_mot fuzz_sensor_map fuzz_gyro_map fuzz_xsens fuzz_csv_blocks)

if(GD_BUILD_TESTS AND NOT GD_BUILD_FUZZ)
  foreach(t ${GD_FUZZ_TARGETS})
    add_executable(${t}_replay ${t}.c replay_main.c)
    target_include_directories(${t}_replay PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${t}_replay PRIVATE gaitdyn_static)
    gd_target_flags(${t}_replay)
    add_test(NAME ${t}_replay COMMAND ${t}_replay ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${t})
    set_tests_properties(${t}_replay PROPERTIES LABELS "unit;fuzz")
  endforeach()
endif()

if(GD_BUILD_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GD_BUILD_FUZZ needs clang (configure with CC=clang)")
  endif()
  # the library gets coverage instrumentation plus ASan/UBSan; targets link libFuzzer
  set(GD_FUZZ_SAN -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  foreach(l core gyro trial io app)
    target_compile_options(gdo_${l} PRIVATE -fsanitize=fuzzer-no-link ${GD_FUZZ_SAN})
  endforeach()
  foreach(t ${GD_FUZZ_TARGETS})
    add_executable(${t} ${t}.c)
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer ${GD_FUZZ_SAN})
    target_link_options(${t} PRIVATE -fsanitize=fuzzer ${GD_FUZZ_SAN})
    target_link_libraries(${t} PRIVATE gaitdyn_static)
  endforeach()
  # `cmake --build B --target fuzz`: each target for FUZZ_SECONDS (default 60),
  # seeded at run time from the shared data and the regression inputs
  add_custom_target(fuzz
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${CMAKE_CURRENT_BINARY_DIR} ${GD_SHARED_DATA_DIR}
            ${PROJECT_SOURCE_DIR}/tests/data/fuzz ${GD_FUZZ_TARGETS}
    DEPENDS ${GD_FUZZ_TARGETS}
    USES_TERMINAL)
endif()
