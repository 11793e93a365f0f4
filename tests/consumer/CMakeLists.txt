# SPDX-License-Identifier: MIT
# A tiny firmware project that uses fixshade the two ways a user would:
#   -DFIXSHADE_CONSUMER_MODE=package       find_package(fixshade) after `cmake --install`
#                                          (-DCMAKE_PREFIX_PATH=<install prefix>)
#   -DFIXSHADE_CONSUMER_MODE=subdirectory  add_subdirectory(<fixshade source>) with
#                                          -DFIXSHADE_SOURCE_DIR=<fixshade source>
# Built with firmware/cmake/arm-none-eabi.cmake it links a bare-metal ELF (its own vector
# table and linker script, as a real board's would be) that QEMU can run: exit code 0 when
# the library calls succeeded. Built for the host it is an ordinary program.
# firmware/cmake/consumer_test.cmake drives both modes (the ctest test m0plus.consumer).
cmake_minimum_required(VERSION 3.20)
project(fixshade_consumer LANGUAGES CXX)

set(FIXSHADE_CONSUMER_MODE "package" CACHE STRING "package or subdirectory")
set(FIXSHADE_CONSUMER_VERSION "0.1" CACHE STRING "Version asked of find_package")
if(FIXSHADE_CONSUMER_MODE STREQUAL "subdirectory")
  add_subdirectory(${FIXSHADE_SOURCE_DIR} fixshade)
else()
  find_package(fixshade ${FIXSHADE_CONSUMER_VERSION} REQUIRED CONFIG)
  # The licence travels with the package: the variable, the file and the target's property.
  get_target_property(license fixshade::fixshade SPDX_LICENSE)
  if(NOT fixshade_LICENSE STREQUAL "MIT" OR NOT license STREQUAL "MIT" OR NOT EXISTS "${fixshade_LICENSE_FILE}")
    message(FATAL_ERROR "fixshade package: licence '${fixshade_LICENSE}', SPDX_LICENSE '${license}', "
                        "file '${fixshade_LICENSE_FILE}' (want MIT and the installed LICENSE)")
  endif()
endif()

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE fixshade::fixshade)
target_compile_features(consumer PRIVATE cxx_std_17)
if(CMAKE_CROSSCOMPILING)
  target_compile_definitions(consumer PRIVATE CONSUMER_BARE_METAL=1)
  set_target_properties(consumer PROPERTIES SUFFIX .elf LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/consumer.ld)
  target_link_options(consumer PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/consumer.ld)
endif()
