# SPDX-License-Identifier: MIT
# fixshade on Cortex-M under QEMU: the real library built for one core, test programs linked
# with firmware/runtime (vector table, semihosting, no heap), and ctest tests that run them
# under qemu-system-arm and fail by exit code.
#
#   cmake -S firmware/host -B build/firmware-host -G Ninja && cmake --build build/firmware-host
#   cmake -S firmware -B build/fw-m4f -G Ninja -DFIXSHADE_FW_CPU=cortex-m4 \
#         -DFIXSHADE_FW_HOST_DIR=build/firmware-host
#   cmake --build build/fw-m4f && (cd build/fw-m4f && ctest --output-on-failure)
# tools/firmware-test does this for all four cores. The host build produces the reference
# output files the firmware's are compared with byte for byte.
cmake_minimum_required(VERSION 3.20)
if(NOT CMAKE_TOOLCHAIN_FILE)
  set(CMAKE_TOOLCHAIN_FILE ${CMAKE_CURRENT_LIST_DIR}/cmake/arm-none-eabi.cmake)
endif()
project(fixshade_firmware LANGUAGES C CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(FIXSHADE_FW_HOST_DIR "" CACHE PATH "Build directory of firmware/host: the reference outputs")
find_program(FIXSHADE_QEMU qemu-system-arm REQUIRED)
set(FIXSHADE_FW_QEMU_TIMEOUT 120 CACHE STRING "Seconds before a QEMU run counts as hung")

if(FIXSHADE_FW_CPU STREQUAL "cortex-m0plus")
  set(fw_machine mps2-an385)
  set(fw_target m0plus)
elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m3")
  set(fw_machine mps2-an385)
  set(fw_target m3)
elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m4")
  set(fw_machine mps2-an386)
  set(fw_target m4f)
elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m7")
  set(fw_machine mps2-an500)
  set(fw_target m7)
endif()
set(FIXSHADE_FW_MACHINE ${fw_machine} CACHE INTERNAL "")
set(FIXSHADE_FW_TARGET ${fw_target} CACHE INTERNAL "")

enable_testing()

# The library, as a firmware project consumes it: the top-level project by add_subdirectory
# (it turns FIXSHADE_BUILD_HOST off when cross-compiling). -fstack-usage writes each library
# function's frame size next to its object (.su), for tools/firmware-report.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. fixshade)
target_compile_options(fixshade PRIVATE -fstack-usage)
get_directory_property(fixshade_VERSION DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/.. DEFINITION fixshade_VERSION)

add_library(fw_runtime OBJECT runtime/startup.cpp runtime/semihost.cpp)
target_include_directories(fw_runtime PUBLIC runtime)
target_link_libraries(fw_runtime PRIVATE fixshade_warnings)

set(fw_run_script ${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_qemu.cmake)
set(fw_check_script ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_binary.cmake)

# fw_program(NAME SOURCES src... [OUTPUTS file...] [RAM_SIZE bytes] [STACK_SIZE bytes]
#            [EXPECT_EXIT code] [REFERENCE host_program] [FIRMWARE_ONLY])
# Builds NAME.elf and adds the test <target>.NAME: run under QEMU, pass when the exit code is
# EXPECT_EXIT (default 0) and every OUTPUTS file equals the file of the same name written by
# the host build of REFERENCE (default: NAME itself). FIRMWARE_ONLY: no host build of NAME.
function(fw_program name)
  cmake_parse_arguments(P "FIRMWARE_ONLY" "RAM_SIZE;STACK_SIZE;EXPECT_EXIT;REFERENCE" "SOURCES;OUTPUTS;DEFINITIONS" ${ARGN})
  if(NOT P_REFERENCE)
    set(P_REFERENCE ${name})
  endif()
  if(NOT P_EXPECT_EXIT)
    set(P_EXPECT_EXIT 0)
  endif()
  if(NOT P_RAM_SIZE)
    set(P_RAM_SIZE 0x400000)
  endif()
  if(NOT P_STACK_SIZE)
    set(P_STACK_SIZE 16384)
  endif()
  set(FW_FLASH_SIZE 0x400000)
  set(FW_RAM_SIZE ${P_RAM_SIZE})
  set(FW_STACK_SIZE ${P_STACK_SIZE})
  set(ld ${CMAKE_BINARY_DIR}/ld/${name}.ld)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/runtime/mps2.ld.in ${ld} @ONLY)

  list(TRANSFORM P_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/programs/)
  add_executable(${name} ${P_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS ${ld})
  target_compile_definitions(${name} PRIVATE ${P_DEFINITIONS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/programs)
  target_link_libraries(${name} PRIVATE fw_runtime fixshade fixshade_warnings)
  target_link_options(${name} PRIVATE -T${ld} -Wl,-Map=${CMAKE_BINARY_DIR}/${name}.map)

  set(expected "")
  if(P_OUTPUTS)
    if(NOT FIXSHADE_FW_HOST_DIR)
      message(FATAL_ERROR "fw_program(${name}) compares with the host build: set -DFIXSHADE_FW_HOST_DIR "
                          "to a build of firmware/host (tools/firmware-test does)")
    endif()
    set(expected ${FIXSHADE_FW_HOST_DIR}/out/${P_REFERENCE})
  endif()
  add_test(NAME ${FIXSHADE_FW_TARGET}.${name}
           COMMAND ${CMAKE_COMMAND} -DQEMU=${FIXSHADE_QEMU} -DMACHINE=${FIXSHADE_FW_MACHINE}
                   -DELF=$<TARGET_FILE:${name}> -DWORKDIR=${CMAKE_BINARY_DIR}/run/${name}
                   -DEXPECTED_DIR=${expected} "-DOUTPUTS=${P_OUTPUTS}" -DEXPECT_EXIT=${P_EXPECT_EXIT}
                   -DTIMEOUT=${FIXSHADE_FW_QEMU_TIMEOUT} -P ${fw_run_script})
  set_tests_properties(${FIXSHADE_FW_TARGET}.${name} PROPERTIES LABELS "firmware;qemu")
  set_property(GLOBAL APPEND PROPERTY fw_programs ${name})
endfunction()

include(programs/programs.cmake)

# Checks on the library archive and every ELF (docs/firmware.md, "The checks").
get_property(fw_programs GLOBAL PROPERTY fw_programs)
set(FIXSHADE_FW_ELVES "")
foreach(p ${fw_programs})
  list(APPEND FIXSHADE_FW_ELVES $<TARGET_FILE:${p}>)
endforeach()
add_test(NAME ${FIXSHADE_FW_TARGET}.check.no_heap
         COMMAND ${CMAKE_COMMAND} -DCHECK=no_heap -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
                 -DARCHIVE=$<TARGET_FILE:fixshade> "-DELVES=${FIXSHADE_FW_ELVES}" -P ${fw_check_script})
if(FIXSHADE_FW_CPU STREQUAL "cortex-m0plus" OR FIXSHADE_FW_CPU STREQUAL "cortex-m3")
  add_test(NAME ${FIXSHADE_FW_TARGET}.check.no_soft_float
           COMMAND ${CMAKE_COMMAND} -DCHECK=no_soft_float -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
                   -DARCHIVE=$<TARGET_FILE:fixshade> "-DELVES=${FIXSHADE_FW_ELVES}" -P ${fw_check_script})
else()
  add_test(NAME ${FIXSHADE_FW_TARGET}.check.no_vfp_in_library
           COMMAND ${CMAKE_COMMAND} -DCHECK=no_vfp -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
                   -DARCHIVE=$<TARGET_FILE:fixshade> -P ${fw_check_script})
endif()
set_tests_properties(${FIXSHADE_FW_TARGET}.check.no_heap PROPERTIES LABELS "firmware;check")

# The checks are not vacuous: each must fail on an archive that breaks its rule.
add_library(fw_check_canary STATIC programs/check_canary.cpp)
if(FIXSHADE_FW_CPU STREQUAL "cortex-m0plus" OR FIXSHADE_FW_CPU STREQUAL "cortex-m3")
  set(fw_float_check no_soft_float)
else()
  set(fw_float_check no_vfp)
endif()
foreach(check no_heap ${fw_float_check})
  add_test(NAME ${FIXSHADE_FW_TARGET}.check.catches_${check}
           COMMAND ${CMAKE_COMMAND} -DCHECK=${check} -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
                   -DARCHIVE=$<TARGET_FILE:fw_check_canary> -P ${fw_check_script})
  set_tests_properties(${FIXSHADE_FW_TARGET}.check.catches_${check} PROPERTIES WILL_FAIL TRUE LABELS "firmware;check")
endforeach()

# Using fixshade from a firmware project, once, on the M0+ build: the CMake package and
# add_subdirectory (consumer_test.cmake), and the Arduino release zip (arduino_layout_test.cmake,
# which also has Debian's arduino-builder refuse it for an AVR board with fixshade's #error).
if(FIXSHADE_FW_CPU STREQUAL "cortex-m0plus")
  find_program(FIXSHADE_ARDUINO_BUILDER arduino-builder)
  add_test(NAME ${FIXSHADE_FW_TARGET}.consumer
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/..
                   -DWORK=${CMAKE_BINARY_DIR}/consumer -DTOOLCHAIN=${CMAKE_CURRENT_SOURCE_DIR}/cmake/arm-none-eabi.cmake
                   -DCPU=${FIXSHADE_FW_CPU} -DQEMU=${FIXSHADE_QEMU} -DMACHINE=${FIXSHADE_FW_MACHINE}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/consumer_test.cmake)
  add_test(NAME ${FIXSHADE_FW_TARGET}.arduino_zip
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/.. -DWORK=${CMAKE_BINARY_DIR}/arduino
                   -DCXX=${CMAKE_CXX_COMPILER} "-DFLAGS=${CMAKE_CXX_FLAGS}" -DARDUINO_BUILDER=${FIXSHADE_ARDUINO_BUILDER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/arduino_layout_test.cmake)
  set_tests_properties(${FIXSHADE_FW_TARGET}.consumer ${FIXSHADE_FW_TARGET}.arduino_zip
                       PROPERTIES LABELS "firmware;consumer")
endif()

# Effect sets limited at compile time (docs/effects.md), once, on the M0+ build: firmware/effects
# built with the diffuse-only set alone refuses other draws and carries no specular code.
if(FIXSHADE_FW_CPU STREQUAL "cortex-m0plus" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/effects/effects_test.cmake)
  add_test(NAME ${FIXSHADE_FW_TARGET}.effects
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/.. -DWORK=${CMAKE_BINARY_DIR}/effects
                   -DTOOLCHAIN=${CMAKE_CURRENT_SOURCE_DIR}/cmake/arm-none-eabi.cmake -DCPU=${FIXSHADE_FW_CPU}
                   -DDEFAULT_ARCHIVE=$<TARGET_FILE:fixshade> -P ${CMAKE_CURRENT_SOURCE_DIR}/effects/effects_test.cmake)
  set_tests_properties(${FIXSHADE_FW_TARGET}.effects PROPERTIES LABELS "firmware;effects")
endif()
