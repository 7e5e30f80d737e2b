# Layer 1, core: libm only, no heap in anything per-sample. Builds on its own.
set(GD_CORE_SOURCES
  controller.c
  pdtrack.c
  mvt.c
  data.c
  lagrange.c
  damper.c
  forward.c
  inverse.c
  inverse_batch.c
  integrate.c
  status.c
  filter.c
  model.c
  anthro.c
  kinematics.c
  events_stream.c
)

# Layers 2-4, analysis, io and report: may allocate through gdi_malloc.
set(GD_LIB_SOURCES
  constrain.c
  io/controller_json.c
  swing.c
  simulate.c
  imu.c
  gait.c
  gait_read.c
  events.c
  temporal.c
  virtual_imu.c
  io/lines.c
  io/unit.c
  io/table.c
  io/atomic.c
  io/csv.c
  io/opensim.c
  io/trc.c
  io/io.c
  capacity.c
  actuator.c
  io/motor_json.c
  io/actuator_json.c
  alloc.c
  io/c3d.c
  markers.c
  filter_zerolag.c
  plot.c
  report.c
  analyze.c
  io/model_json.c
  trial.c
  synth.c
  spatial.c
  anchor_acc.c
  zupt.c
)

# the batch inverse-dynamics kernel alone gets fast-math, for glibc's vector sin/cos
set_source_files_properties(inverse_batch.c PROPERTIES COMPILE_OPTIONS "-O3;-ffast-math;-fopenmp-simd")

add_library(gaitdyn_core STATIC ${GD_CORE_SOURCES})
target_include_directories(gaitdyn_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitdyn_core PUBLIC ${M_LIBRARY})
set_target_properties(gaitdyn_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
gd_target_flags(gaitdyn_core)

# the full library: object files shared by the static and the shared build
add_library(gaitdyn_objs OBJECT ${GD_CORE_SOURCES} ${GD_LIB_SOURCES})
target_include_directories(gaitdyn_objs PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CSV_INCLUDE_DIR})
target_link_libraries(gaitdyn_objs PRIVATE PkgConfig::GSL PkgConfig::CJSON PkgConfig::PLPLOT)
set_target_properties(gaitdyn_objs PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
gd_target_flags(gaitdyn_objs)

# third-party libraries: imported targets inside the build, plain names for
# consumers of the installed static library (the headers expose none of them)
set(GD_DEP_NAMES gsl gslcblas cjson csv plplot m)
set(GD_LIB_DEPS PkgConfig::GSL PkgConfig::CJSON PkgConfig::PLPLOT ${CSV_LIBRARY} ${M_LIBRARY})

add_library(gaitdyn_static STATIC $<TARGET_OBJECTS:gaitdyn_objs>)
add_library(gaitdyn_shared SHARED $<TARGET_OBJECTS:gaitdyn_objs>)
foreach(t gaitdyn_static gaitdyn_shared)
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${t} PROPERTIES OUTPUT_NAME gaitdyn EXPORT_NAME ${t})
  if(GD_SANITIZE)
    target_link_options(${t} INTERFACE ${GD_SANITIZE_FLAGS})
  endif()
endforeach()
target_link_libraries(gaitdyn_static INTERFACE
  "$<BUILD_INTERFACE:${GD_LIB_DEPS}>" "$<INSTALL_INTERFACE:${GD_DEP_NAMES}>")
target_link_libraries(gaitdyn_shared PRIVATE ${GD_LIB_DEPS})
set_target_properties(gaitdyn_shared PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
set_target_properties(gaitdyn_static PROPERTIES EXPORT_NAME static)
set_target_properties(gaitdyn_shared PROPERTIES EXPORT_NAME gaitdyn)
add_library(gaitdyn::gaitdyn ALIAS gaitdyn_shared)
add_library(gaitdyn::static ALIAS gaitdyn_static)

# installation: headers, both libraries, an exported CMake package, pkg-config
install(TARGETS gaitdyn_static gaitdyn_shared EXPORT gaitdynTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/gaitdyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gaitdynTargets NAMESPACE gaitdyn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gaitdyn)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gaitdynConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/gaitdynConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gaitdyn)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gaitdynConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gaitdynConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/gaitdynConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gaitdyn)
# the .pc file finds its prefix relative to itself, so any --prefix works
file(RELATIVE_PATH GD_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(${PROJECT_SOURCE_DIR}/cmake/gaitdyn.pc.in ${CMAKE_CURRENT_BINARY_DIR}/gaitdyn.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gaitdyn.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
