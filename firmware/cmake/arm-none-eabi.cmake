# SPDX-License-Identifier: MIT
# CMake toolchain file for bare-metal Cortex-M with Debian's gcc-arm-none-eabi and newlib.
#
#   cmake -S firmware -B build/fw-m4f -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=firmware/cmake/arm-none-eabi.cmake -DFIXSHADE_FW_CPU=cortex-m4
#
# FIXSHADE_FW_CPU selects the core and its floating-point unit:
#   cortex-m0      ARMv6-M, no FPU               -mcpu=cortex-m0 -mfloat-abi=soft
#   cortex-m0plus  ARMv6-M, no FPU               -mcpu=cortex-m0plus -mfloat-abi=soft
#   cortex-m3      ARMv7-M, no FPU               -mcpu=cortex-m3 -mfloat-abi=soft
#   cortex-m4      ARMv7E-M + FPv4-SP (M4F)      -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard
#   cortex-m7      ARMv7E-M + FPv5 (DP)          -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard
# fixshade itself uses no float, so the FPU only matters for the ABI it must link with.
#
# Code generation: -O2 (Release), -ffunction-sections -fdata-sections with --gc-sections, no
# exceptions, no RTTI, no thread-safe statics (no RTOS guard functions), newlib-nano. Startup
# files are not linked (-nostartfiles): a firmware project brings its own vector table and
# reset handler (firmware/runtime/ is an example). nosys.specs is deliberately NOT used, so a
# stray malloc (which needs _sbrk) fails the link instead of linking a heap in.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(FIXSHADE_FW_CPU "cortex-m0plus" CACHE STRING "Target core: cortex-m0, cortex-m0plus, cortex-m3, cortex-m4 or cortex-m7")
set_property(CACHE FIXSHADE_FW_CPU PROPERTY STRINGS cortex-m0 cortex-m0plus cortex-m3 cortex-m4 cortex-m7)
# try_compile projects re-read this file; hand them the CPU.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES FIXSHADE_FW_CPU)

if(FIXSHADE_FW_CPU STREQUAL "cortex-m0")
  set(fixshade_fw_arch_flags "-mcpu=cortex-m0 -mthumb -mfloat-abi=soft")
elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m0plus")
  set(fixshade_fw_arch_flags "-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft")
elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m3")
  set(fixshade_fw_arch_flags "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m4")
  set(fixshade_fw_arch_flags "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m7")
  set(fixshade_fw_arch_flags "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
else()
  message(FATAL_ERROR "FIXSHADE_FW_CPU='${FIXSHADE_FW_CPU}': use cortex-m0, cortex-m0plus, cortex-m3, cortex-m4 or cortex-m7")
endif()

find_program(FIXSHADE_ARM_GCC arm-none-eabi-gcc REQUIRED)
get_filename_component(fixshade_arm_bin "${FIXSHADE_ARM_GCC}" DIRECTORY)
set(CMAKE_C_COMPILER "${fixshade_arm_bin}/arm-none-eabi-gcc")
set(CMAKE_CXX_COMPILER "${fixshade_arm_bin}/arm-none-eabi-g++")
set(CMAKE_ASM_COMPILER "${fixshade_arm_bin}/arm-none-eabi-gcc")
set(CMAKE_AR "${fixshade_arm_bin}/arm-none-eabi-ar" CACHE FILEPATH "")
set(CMAKE_RANLIB "${fixshade_arm_bin}/arm-none-eabi-ranlib" CACHE FILEPATH "")
set(CMAKE_OBJCOPY "${fixshade_arm_bin}/arm-none-eabi-objcopy" CACHE FILEPATH "")
set(CMAKE_OBJDUMP "${fixshade_arm_bin}/arm-none-eabi-objdump" CACHE FILEPATH "")
set(CMAKE_NM "${fixshade_arm_bin}/arm-none-eabi-nm" CACHE FILEPATH "")
set(CMAKE_SIZE "${fixshade_arm_bin}/arm-none-eabi-size" CACHE FILEPATH "")
# Compiler checks cannot link a bare-metal executable without a linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(fixshade_fw_common "${fixshade_fw_arch_flags} -ffunction-sections -fdata-sections")
set(CMAKE_C_FLAGS_INIT "${fixshade_fw_common}")
set(CMAKE_CXX_FLAGS_INIT "${fixshade_fw_common} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${fixshade_fw_arch_flags}")
# CMake's Generic platform would append -O3 to *_RELEASE_INIT; the cache entry wins over it.
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags for Release builds")
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags for Release builds")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${fixshade_fw_arch_flags} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

# Find libraries and headers for the target, programs (cmake, qemu) on the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
