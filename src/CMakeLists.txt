# The library, one folder per layer; each layer sees only the layers below it
# (tests/layers/layers.sh checks the includes and the symbols):
#   core   model, dynamics, controllers, causal filters, streaming detector,
#          strength model. libm only, no heap per sample, builds for a
#          microcontroller: libgaitdyn-core, gaitdyn::core.
#   io     the data the analyses take and the files they come from: tables,
#          units, CSV, .mot/.sto, .trc, C3D, ground reaction forces, model
#          and controller JSON.
#   gyro   gyroscope gait analysis: recordings, axes, events, temporal and
#          spatial parameters, ZUPT.
#   trial  whole trials: inverse dynamics, markers -> angles, simulation,
#          capacity, actuator demand (with the motor/actuator JSON).
#   app    the main job: analyze, report, plot (PLplot, HTML, directories):
#          libgaitdyn-report, gaitdyn::report, linked by the CLI.
# core..trial make libgaitdyn (gaitdyn::gaitdyn shared, gaitdyn::static).

# gd_layer(name SOURCES ... [DEPS lower layers and packages]): the layer's
# objects, compiled once and shared by its static archive and the libraries
function(gd_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS" ${ARGN})
  add_library(gdo_${name} OBJECT ${L_SOURCES})
  target_include_directories(gdo_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(gdo_${name} PRIVATE ${L_DEPS})
  set_target_properties(gdo_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
  gd_target_flags(gdo_${name})
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(gyro)
add_subdirectory(trial)
add_subdirectory(app)

# gaitdyn::core: the core alone, static, libm only (firmware links this)
add_library(gaitdyn_core STATIC $<TARGET_OBJECTS:gdo_core>)
target_include_directories(gaitdyn_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gaitdyn_core PUBLIC ${M_LIBRARY})
set_target_properties(gaitdyn_core PROPERTIES OUTPUT_NAME gaitdyn-core EXPORT_NAME core)
add_library(gaitdyn::core ALIAS gaitdyn_core)

# libgaitdyn: core, io, gyro and trial, static and shared
set(GD_LIB_OBJECTS $<TARGET_OBJECTS:gdo_core> $<TARGET_OBJECTS:gdo_io>
    $<TARGET_OBJECTS:gdo_gyro> $<TARGET_OBJECTS:gdo_trial>)
# third-party libraries: imported targets inside the build, plain names for
# consumers of the installed static library (the headers expose none of them)
set(GD_DEP_NAMES gsl gslcblas cjson expat csv m pthread)
set(GD_LIB_DEPS PkgConfig::GSL PkgConfig::CJSON PkgConfig::EXPAT ${CSV_LIBRARY} ${M_LIBRARY} Threads::Threads)
add_library(gaitdyn_static STATIC ${GD_LIB_OBJECTS})
add_library(gaitdyn_shared SHARED ${GD_LIB_OBJECTS})
target_link_libraries(gaitdyn_static INTERFACE
  "$<BUILD_INTERFACE:${GD_LIB_DEPS}>" "$<INSTALL_INTERFACE:${GD_DEP_NAMES}>")
target_link_libraries(gaitdyn_shared PRIVATE ${GD_LIB_DEPS})
set_target_properties(gaitdyn_static PROPERTIES OUTPUT_NAME gaitdyn EXPORT_NAME static)
set_target_properties(gaitdyn_shared PROPERTIES OUTPUT_NAME gaitdyn EXPORT_NAME gaitdyn
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# libgaitdyn-report: the app layer on top of libgaitdyn
add_library(gaitdyn_report_static STATIC $<TARGET_OBJECTS:gdo_app>)
# the shared one carries a hidden copy of core..trial for the internal
# helpers the app uses, and exports only the app's API (cmake/gaitdyn-report.map)
add_library(gaitdyn_report SHARED $<TARGET_OBJECTS:gdo_app> ${GD_LIB_OBJECTS})
target_link_libraries(gaitdyn_report_static PUBLIC gaitdyn_static INTERFACE
  "$<BUILD_INTERFACE:PkgConfig::PLPLOT;PkgConfig::CJSON;PkgConfig::PANGOCAIRO>"
  "$<INSTALL_INTERFACE:plplot;cjson;pangocairo-1.0;pango-1.0;gobject-2.0;glib-2.0;cairo>")
target_link_libraries(gaitdyn_report PUBLIC gaitdyn_shared PRIVATE PkgConfig::PLPLOT PkgConfig::PANGOCAIRO ${GD_LIB_DEPS})
target_link_options(gaitdyn_report PRIVATE "LINKER:--version-script=${PROJECT_SOURCE_DIR}/cmake/gaitdyn-report.map")
set_target_properties(gaitdyn_report PROPERTIES LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/gaitdyn-report.map)
set_target_properties(gaitdyn_report_static PROPERTIES OUTPUT_NAME gaitdyn-report EXPORT_NAME report_static)
set_target_properties(gaitdyn_report PROPERTIES OUTPUT_NAME gaitdyn-report EXPORT_NAME report
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

foreach(t gaitdyn_static gaitdyn_shared gaitdyn_report_static gaitdyn_report)
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(GD_SANITIZE)
    target_link_options(${t} INTERFACE ${GD_SANITIZE_FLAGS})
  endif()
endforeach()
add_library(gaitdyn::gaitdyn ALIAS gaitdyn_shared)
add_library(gaitdyn::static ALIAS gaitdyn_static)
add_library(gaitdyn::report ALIAS gaitdyn_report)

# installation: headers, the libraries, an exported CMake package, pkg-config
install(TARGETS gaitdyn_core gaitdyn_static gaitdyn_shared gaitdyn_report_static gaitdyn_report
  EXPORT gaitdynTargets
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
# the .pc files find their prefix relative to themselves, so any --prefix works
file(RELATIVE_PATH GD_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
foreach(pc gaitdyn gaitdyn-core gaitdyn-report)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/${pc}.pc.in ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
