# SPDX-License-Identifier: MIT
# Host reference for the firmware tests: the same programs (firmware/programs) and the same
# library sources, built for the host and run at build time. Their output files, in
# <build>/out/<program>/, are what each firmware build's files must equal byte for byte.
#   cmake -S firmware/host -B build/firmware-host -G Ninja && cmake --build build/firmware-host
cmake_minimum_required(VERSION 3.20)
project(fixshade_firmware_host LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(fw_dir ${CMAKE_CURRENT_SOURCE_DIR}/..)

add_subdirectory(${fw_dir}/.. fixshade)

# fw_program() as in firmware/CMakeLists.txt; here every program not FIRMWARE_ONLY is built
# for the host whatever its BOARDS, and run at build time when it has OUTPUTS or a SCREENDUMP
# (the screendump's reference is a file the host program writes).
function(fw_program name)
  cmake_parse_arguments(P "FIRMWARE_ONLY" "RAM_SIZE;STACK_SIZE;EXPECT_EXIT;REFERENCE;SCREENDUMP;SCENE"
                        "SOURCES;OUTPUTS;DEFINITIONS;BOARDS;CPUS;INCLUDES" ${ARGN})
  if(P_FIRMWARE_ONLY)
    return()
  endif()
  set(sources "")
  foreach(src ${P_SOURCES})
    if(NOT IS_ABSOLUTE ${src})
      set(src ${fw_dir}/programs/${src})
    endif()
    list(APPEND sources ${src})
  endforeach()
  add_executable(host_${name} ${sources} ${fw_dir}/runtime/host.cpp)
  target_compile_definitions(host_${name} PRIVATE ${P_DEFINITIONS})
  target_include_directories(host_${name} PRIVATE ${fw_dir}/runtime ${fw_dir}/programs ${P_INCLUDES})
  target_link_libraries(host_${name} PRIVATE fixshade fixshade_warnings)
  if(P_SCENE)
    target_compile_definitions(host_${name} PRIVATE FW_SCENE=scene_${P_SCENE})
    target_include_directories(host_${name} PRIVATE ${CMAKE_BINARY_DIR}/scenes)
    add_dependencies(host_${name} check_scene_${P_SCENE})  # the header exists and is checked
  endif()
  list(APPEND P_OUTPUTS ${P_SCREENDUMP})
  if(P_OUTPUTS)
    set(dir ${CMAKE_BINARY_DIR}/out/${name})
    file(MAKE_DIRECTORY ${dir})
    list(TRANSFORM P_OUTPUTS PREPEND ${dir}/ OUTPUT_VARIABLE outputs)
    add_custom_command(OUTPUT ${outputs}
                       COMMAND host_${name}
                       WORKING_DIRECTORY ${dir}
                       DEPENDS host_${name}
                       COMMENT "Reference output of ${name} on the host")
    add_custom_target(ref_${name} ALL DEPENDS ${outputs})
  endif()
endfunction()

include(${fw_dir}/programs/programs.cmake)

# The cycle estimate's decoder, QEMU plugin and decoder test (firmware/cycles).
add_subdirectory(${fw_dir}/cycles cycles)

# Compares a QEMU screendump with the host program's image (tools/qemu-screendump runs it).
add_executable(ppm_compare ${fw_dir}/tools/ppm_compare.cpp)
target_link_libraries(ppm_compare PRIVATE fixshade_warnings)
