# SPDX-License-Identifier: MIT
# CMake toolchain file: bare-metal Arm Cortex-M4F with arm-none-eabi-gcc and
# newlib-nano (Debian gcc-arm-none-eabi, libnewlib-arm-none-eabi).
#   cmake -S embedded -B build-m4 -DCMAKE_TOOLCHAIN_FILE=embedded/arm-none-eabi.cmake
# The same flags suit any Cortex-M4F part (STM32F4, nRF52, SAM4, ...).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
# no OS to link a test program against: try_compile builds a static library
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Cortex-M4 with its single-precision FPU, hard-float calling convention
set(GD_M4F_FLAGS "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb")
# every function and object in its own section, so --gc-sections keeps only
# what the firmware calls; -fstack-usage writes each object's frames (.su)
set(CMAKE_C_FLAGS_INIT "${GD_M4F_FLAGS} -ffunction-sections -fdata-sections -fstack-usage")
# newlib-nano, our own startup (no crt0), unused sections dropped
set(CMAKE_EXE_LINKER_FLAGS_INIT "${GD_M4F_FLAGS} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

# headers and libraries from the cross toolchain only
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
