# SPDX-License-Identifier: MIT
# The core for a microcontroller: gaitdyn's core layer (src/core, libm only)
# cross-compiled for a Cortex-M4F, and examples/embedded_ctrl.c linked into a
# bare-metal image for the MPS2 AN386 board (QEMU: -M mps2-an386).
#   cmake -S embedded -B build-m4 -DCMAKE_TOOLCHAIN_FILE=embedded/arm-none-eabi.cmake
#   cmake --build build-m4
# A project of its own (the main build needs GSL, PLplot, ... which a
# firmware does not): docs/embedded.md, run by ctest as embedded_m4.
cmake_minimum_required(VERSION 3.20)
project(gaitdyn_m4 LANGUAGES C)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE MinSizeRel CACHE STRING "Build type (MinSizeRel: -Os)" FORCE)
endif()
get_filename_component(GD_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)

# the project's warnings as errors, less -Wtype-limits: arm-none-eabi uses
# short enums (-fshort-enums is its ABI), so the core's defensive
# `(int)e < 0` checks on enums are always false there and gcc says so
set(GD_M4_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes
    -Wdouble-promotion -Wno-type-limits -Werror)

# the core: every src/core/*.c, the controller in single precision
# (GD_USE_SINGLE: gdReal is float, the FPU's type); -fopenmp-simd honours
# inverse_batch.c's `omp simd` loops (no OpenMP runtime); -fno-math-errno
# lets sqrtf be the FPU's vsqrt.f32 (the core never reads errno);
# -fcallgraph-info=su writes each object's call graph with its frames (.ci)
file(GLOB GD_CORE_SOURCES CONFIGURE_DEPENDS ${GD_ROOT}/src/core/*.c)
add_library(gaitdyn_core_m4 STATIC ${GD_CORE_SOURCES})
target_include_directories(gaitdyn_core_m4 PUBLIC ${GD_ROOT}/include PRIVATE ${GD_ROOT}/src ${GD_ROOT}/src/core)
target_compile_definitions(gaitdyn_core_m4 PUBLIC GD_USE_SINGLE)
target_compile_options(gaitdyn_core_m4 PRIVATE ${GD_M4_WARNINGS} -fopenmp-simd -fno-math-errno -fcallgraph-info=su)
target_link_libraries(gaitdyn_core_m4 PUBLIC m)
set_target_properties(gaitdyn_core_m4 PROPERTIES OUTPUT_NAME gaitdyn-core-m4)

# the image: the example, the board's startup and semihosting console. No
# syscall library (nosys, rdimon) is linked, so anything needing the heap
# (_sbrk) or a file descriptor (_write, ...) fails the link. The core formats
# its error messages with vsnprintf/snprintf, whose newlib-nano versions link
# malloc (format.h): the heap-free ones of format.c take their place.
add_executable(embedded_ctrl.elf ${GD_ROOT}/examples/embedded_ctrl.c startup.c semihost.c format.c)
target_include_directories(embedded_ctrl.elf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(embedded_ctrl.elf PRIVATE GD_BARE_METAL)
target_compile_options(embedded_ctrl.elf PRIVATE ${GD_M4_WARNINGS} -fcallgraph-info=su)
target_link_libraries(embedded_ctrl.elf PRIVATE gaitdyn_core_m4)
target_link_options(embedded_ctrl.elf PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2-an386.ld
  -Wl,--wrap=vsnprintf,--wrap=snprintf
  -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/embedded_ctrl.map -Wl,--print-memory-usage)
set_target_properties(embedded_ctrl.elf PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2-an386.ld)
