# SPDX-License-Identifier: MIT
# fixshade on Cortex-M under QEMU: the real library built for one core, test programs linked
# with firmware/runtime (vector table, semihosting, no heap), and ctest tests that run them
# under qemu-system-arm and fail by exit code.
#
#   cmake -S firmware/host -B build/firmware-host -G Ninja && cmake --build build/firmware-host
#   cmake -S firmware -B build/fw-m4f -G Ninja -DFIXSHADE_FW_CPU=cortex-m4 \
#         -DFIXSHADE_FW_HOST_DIR=build/firmware-host
#   cmake --build build/fw-m4f && (cd build/fw-m4f && ctest --output-on-failure)
# tools/firmware-test does this for all five cores. The host build produces the reference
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

# The boards, as QEMU 7.2 models them. A board runs some cores; a program names the boards
# it is written for (fw_program BOARDS, default mps2) and is built for the one that runs this
# build's core, if any.
#   mps2         mps2-an385 (Cortex-M3; also runs the ARMv6-M build as "M0+"), mps2-an386 (M4F),
#                mps2-an500 (M7): 4 MiB of flash, 4 MiB of RAM; CMSDK timer for fw_icount()
#   microbit     BBC micro:bit, nRF51822: a real Cortex-M0, 256 KiB flash, 16 KiB RAM; nRF51
#                TIMER0 for fw_icount()
#   lm3s6965evb  Stellaris LM3S6965EVB: Cortex-M3, 256 KiB flash, 64 KiB RAM, SSD0323 OLED on
#                SSI0; no instruction counter
set(fw_board_mps2_cpus cortex-m0plus cortex-m3 cortex-m4 cortex-m7)
set(fw_board_mps2_flash 0x400000)
set(fw_board_mps2_ram 0x400000)
set(fw_board_mps2_stack 16384)
set(fw_board_microbit_cpus cortex-m0)
set(fw_board_microbit_machine microbit)
set(fw_board_microbit_flash 0x40000)
set(fw_board_microbit_ram 0x4000)
set(fw_board_microbit_stack 4096)
set(fw_board_lm3s6965evb_cpus cortex-m3)
set(fw_board_lm3s6965evb_machine lm3s6965evb)
set(fw_board_lm3s6965evb_flash 0x40000)
set(fw_board_lm3s6965evb_ram 0x10000)
set(fw_board_lm3s6965evb_stack 8192)

if(FIXSHADE_FW_CPU STREQUAL "cortex-m0")
  set(fw_target m0)
elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m0plus")
  set(fw_board_mps2_machine mps2-an385)
  set(fw_target m0plus)
elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m3")
  set(fw_board_mps2_machine mps2-an385)
  set(fw_target m3)
elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m4")
  set(fw_board_mps2_machine mps2-an386)
  set(fw_target m4f)
elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m7")
  set(fw_board_mps2_machine mps2-an500)
  set(fw_target m7)
endif()
set(FIXSHADE_FW_TARGET ${fw_target} CACHE INTERNAL "")
# The board this core's general programs run on (the first that runs it).
foreach(b mps2 microbit)
  if(FIXSHADE_FW_CPU IN_LIST fw_board_${b}_cpus)
    set(FIXSHADE_FW_MACHINE ${fw_board_${b}_machine} CACHE INTERNAL "")
    set(FIXSHADE_FW_BOARD ${b} CACHE INTERNAL "")
    break()
  endif()
endforeach()

enable_testing()

# The library, as a firmware project consumes it: the top-level project by add_subdirectory
# (it turns FIXSHADE_BUILD_HOST off when cross-compiling). -fstack-usage writes each library
# function's frame size next to its object (.su), for tools/firmware-report.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. fixshade)
target_compile_options(fixshade PRIVATE -fstack-usage)
get_directory_property(fixshade_VERSION DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/.. DEFINITION fixshade_VERSION)

# One runtime per board that runs this core: common startup and semihosting, the board's counter.
foreach(b mps2 microbit lm3s6965evb)
  if(FIXSHADE_FW_CPU IN_LIST fw_board_${b}_cpus)
    add_library(fw_runtime_${b} OBJECT runtime/startup.cpp runtime/semihost.cpp runtime/board_${b}.cpp)
    target_include_directories(fw_runtime_${b} PUBLIC runtime)
    target_link_libraries(fw_runtime_${b} PRIVATE fixshade_warnings)
  endif()
endforeach()

set(fw_run_script ${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_qemu.cmake)
set(fw_check_script ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_binary.cmake)
set(fw_screendump_script ${CMAKE_CURRENT_SOURCE_DIR}/tools/qemu-screendump)

# fw_program(NAME SOURCES src... [BOARDS board...] [OUTPUTS file...] [RAM_SIZE bytes]
#            [STACK_SIZE bytes] [EXPECT_EXIT code] [REFERENCE host_program] [FIRMWARE_ONLY]
#            [SCREENDUMP file] [SCENE id] [DEFINITIONS def...] [CPUS cpu...] [INCLUDES dir...])
# Builds NAME.elf for the first of BOARDS (default: mps2) that runs this build's core (none:
# not built) and adds the test <target>.NAME: run under QEMU, pass when the exit code is
# EXPECT_EXIT (default 0) and every OUTPUTS file equals the file of the same name written by
# the host build of REFERENCE (default: NAME itself). Exit code 77 means "does not fit this
# board" (the program prints why): the test is reported as skipped. SOURCES are relative to
# programs/ unless absolute. RAM_SIZE limits the RAM below the board's. SCREENDUMP: the test
# takes a screendump through the QEMU monitor once the program prints "fw: frame sent" and
# compares it with the host's file of that name (tools/qemu-screendump). SCENE: the program
# includes the bundled scene header scene_<id>.hpp (programs/scenes.cmake). CPUS: built only
# for these cores (FIXSHADE_FW_CPU values). INCLUDES: more include directories.
# FIRMWARE_ONLY: no host build of NAME.
function(fw_program name)
  cmake_parse_arguments(P "FIRMWARE_ONLY" "RAM_SIZE;STACK_SIZE;EXPECT_EXIT;REFERENCE;SCREENDUMP;SCENE"
                        "SOURCES;OUTPUTS;DEFINITIONS;BOARDS;CPUS;INCLUDES" ${ARGN})
  if(NOT P_BOARDS)
    set(P_BOARDS mps2)
  endif()
  set(board "")
  foreach(b ${P_BOARDS})
    if(FIXSHADE_FW_CPU IN_LIST fw_board_${b}_cpus)
      set(board ${b})
      break()
    endif()
  endforeach()
  if(NOT board OR (P_CPUS AND NOT FIXSHADE_FW_CPU IN_LIST P_CPUS))
    return()
  endif()
  if(NOT P_REFERENCE)
    set(P_REFERENCE ${name})
  endif()
  if(NOT P_EXPECT_EXIT)
    set(P_EXPECT_EXIT 0)
  endif()
  if(NOT P_RAM_SIZE)
    set(P_RAM_SIZE ${fw_board_${board}_ram})
  elseif(P_RAM_SIZE GREATER fw_board_${board}_ram)
    message(FATAL_ERROR "fw_program(${name}): RAM_SIZE ${P_RAM_SIZE} exceeds ${board}'s RAM")
  endif()
  if(NOT P_STACK_SIZE)
    set(P_STACK_SIZE ${fw_board_${board}_stack})
  endif()
  set(FW_BOARD ${board})
  set(FW_FLASH_SIZE ${fw_board_${board}_flash})
  set(FW_RAM_SIZE ${P_RAM_SIZE})
  set(FW_STACK_SIZE ${P_STACK_SIZE})
  set(ld ${CMAKE_BINARY_DIR}/ld/${name}.ld)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/runtime/cortex-m.ld.in ${ld} @ONLY)

  set(sources "")
  foreach(src ${P_SOURCES})
    if(NOT IS_ABSOLUTE ${src})
      set(src ${CMAKE_CURRENT_SOURCE_DIR}/programs/${src})
    endif()
    list(APPEND sources ${src})
  endforeach()
  add_executable(${name} ${sources})
  set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS ${ld})
  target_compile_definitions(${name} PRIVATE ${P_DEFINITIONS} FW_RAM_SIZE=${P_RAM_SIZE}
                                             FW_STACK_SIZE=${P_STACK_SIZE})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/programs ${P_INCLUDES})
  target_link_libraries(${name} PRIVATE fw_runtime_${board} fixshade fixshade_warnings)
  target_link_options(${name} PRIVATE -T${ld} -Wl,-Map=${CMAKE_BINARY_DIR}/${name}.map)
  if(P_SCENE)
    target_compile_definitions(${name} PRIVATE FW_SCENE=scene_${P_SCENE})
    target_include_directories(${name} PRIVATE ${FIXSHADE_FW_HOST_DIR}/scenes)
  endif()

  set(expected "")
  if(P_OUTPUTS OR P_SCREENDUMP)
    if(NOT FIXSHADE_FW_HOST_DIR)
      message(FATAL_ERROR "fw_program(${name}) compares with the host build: set -DFIXSHADE_FW_HOST_DIR "
                          "to a build of firmware/host (tools/firmware-test does)")
    endif()
    set(expected ${FIXSHADE_FW_HOST_DIR}/out/${P_REFERENCE})
  endif()
  set(test ${FIXSHADE_FW_TARGET}.${name})
  if(P_SCREENDUMP)
    add_test(NAME ${test}
             COMMAND ${fw_screendump_script} --qemu ${FIXSHADE_QEMU} --machine ${fw_board_${board}_machine}
                     --elf $<TARGET_FILE:${name}> --workdir ${CMAKE_BINARY_DIR}/run/${name}
                     --expected ${expected}/${P_SCREENDUMP} --compare ${FIXSHADE_FW_HOST_DIR}/ppm_compare
                     --timeout ${FIXSHADE_FW_QEMU_TIMEOUT})
  else()
    add_test(NAME ${test}
             COMMAND ${CMAKE_COMMAND} -DQEMU=${FIXSHADE_QEMU} -DMACHINE=${fw_board_${board}_machine}
                     -DELF=$<TARGET_FILE:${name}> -DWORKDIR=${CMAKE_BINARY_DIR}/run/${name}
                     -DEXPECTED_DIR=${expected} "-DOUTPUTS=${P_OUTPUTS}" -DEXPECT_EXIT=${P_EXPECT_EXIT}
                     -DTIMEOUT=${FIXSHADE_FW_QEMU_TIMEOUT} -P ${fw_run_script})
  endif()
  set_tests_properties(${test} PROPERTIES LABELS "firmware;qemu;${board}" SKIP_REGULAR_EXPRESSION "FW-SKIP:")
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
if(FIXSHADE_FW_CPU MATCHES "^cortex-m(0|0plus|3)$")
  add_test(NAME ${FIXSHADE_FW_TARGET}.check.no_soft_float
           COMMAND ${CMAKE_COMMAND} -DCHECK=no_soft_float -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
                   -DARCHIVE=$<TARGET_FILE:fixshade> "-DELVES=${FIXSHADE_FW_ELVES}" -P ${fw_check_script})
else()
  add_test(NAME ${FIXSHADE_FW_TARGET}.check.no_vfp_in_library
           COMMAND ${CMAKE_COMMAND} -DCHECK=no_vfp -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
                   -DARCHIVE=$<TARGET_FILE:fixshade> -P ${fw_check_script})
endif()
set_tests_properties(${FIXSHADE_FW_TARGET}.check.no_heap PROPERTIES LABELS "firmware;check")

# The cycle estimate (firmware/cycles, built by the host build): the plugin's count of the
# benchmark frame's windows must equal the program's own -icount measurement, with no
# instruction of unknown class (tools/cycle-estimate checks both); the decoder must agree with
# binutils on every instruction of the ELF, and (once) with its table of known encodings.
if(FIXSHADE_FW_HOST_DIR)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  if(FIXSHADE_FW_BOARD STREQUAL "microbit")
    set(fw_cycles_program band_16k_small)
  else()
    set(fw_cycles_program frame)
  endif()
  add_test(NAME ${FIXSHADE_FW_TARGET}.cycles.plugin_count
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/../tools/cycle-estimate --no-build
                   --build-dir ${CMAKE_BINARY_DIR} --host-dir ${FIXSHADE_FW_HOST_DIR} --program ${fw_cycles_program}
                   ${FIXSHADE_FW_TARGET})
  add_test(NAME ${FIXSHADE_FW_TARGET}.cycles.decode_binaries
           COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP} "-DFILES=$<TARGET_FILE:${fw_cycles_program}>;$<TARGET_FILE:fixshade>"
                   -DTEST=${FIXSHADE_FW_HOST_DIR}/cycles/test_thumb_decode -DWORK=${CMAKE_BINARY_DIR}/cycles
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cycles/check_decode_elf.cmake)
  set_tests_properties(${FIXSHADE_FW_TARGET}.cycles.plugin_count ${FIXSHADE_FW_TARGET}.cycles.decode_binaries
                       PROPERTIES LABELS "firmware;cycles")
  if(FIXSHADE_FW_CPU STREQUAL "cortex-m0plus")
    add_test(NAME ${FIXSHADE_FW_TARGET}.cycles.decode_table COMMAND ${FIXSHADE_FW_HOST_DIR}/cycles/test_thumb_decode)
    set_tests_properties(${FIXSHADE_FW_TARGET}.cycles.decode_table PROPERTIES LABELS "firmware;cycles")
  endif()
endif()

# The checks are not vacuous: each must fail on an archive that breaks its rule.
add_library(fw_check_canary STATIC programs/check_canary.cpp)
if(FIXSHADE_FW_CPU MATCHES "^cortex-m(0|0plus|3)$")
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

# Features compiled out (FIXSHADE_FEATURES, docs/features.md), once, on the M0+ build:
# firmware/features built with gouraud_shading alone renders what it has compiled as the host's
# full build does, refuses every other draw naming the missing features, and carries no pow
# tables, other shading modes or attenuation code (firmware/features/features_test.cmake).
# This build's archive is the full library it compares with, unless it was itself restricted.
if(FIXSHADE_FW_CPU STREQUAL "cortex-m0plus")
  set(fw_full_archive "")
  if(NOT FIXSHADE_FEATURES)
    set(fw_full_archive -DFULL_ARCHIVE=$<TARGET_FILE:fixshade>)
  endif()
  add_test(NAME ${FIXSHADE_FW_TARGET}.features
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/.. -DWORK=${CMAKE_BINARY_DIR}/features
                   -DTOOLCHAIN=${CMAKE_CURRENT_SOURCE_DIR}/cmake/arm-none-eabi.cmake -DCPU=${FIXSHADE_FW_CPU}
                   ${fw_full_archive} -P ${CMAKE_CURRENT_SOURCE_DIR}/features/features_test.cmake)
  set_tests_properties(${FIXSHADE_FW_TARGET}.features PROPERTIES LABELS "firmware;features")
endif()
