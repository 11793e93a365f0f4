# SPDX-License-Identifier: MIT
# The feature set (lib/include/fixshade/features.hpp, docs/features.md) on Cortex-M under QEMU:
# programs built against the library as a firmware project configures it (FIXSHADE_FEATURES
# from the cache) and against libraries compiled here with other feature sets, and ctest tests.
#
#   cmake -S firmware/features -B build/ft-m0plus -G Ninja -DFIXSHADE_FW_CPU=cortex-m0plus \
#         [-DFIXSHADE_FEATURES=<names>] [-DFT_RESTRICTED=ON -DFT_HOST_DIR=<host build>]
#         [-DFT_FILL=ON] [-DFT_SCENES=<header>=<names>;...] [-DFT_SIZES=<names>]
#   cmake -S firmware/features -B build/ft-host -G Ninja -DFT_HOST=ON   (host reference outputs)
#
# A library here is every lib/src/*.cpp compiled with FIXSHADE_FEATURES = a list of feature
# names (comma-separated in FT_SCENES and FT_SIZES) and -O2 or -Os; "all" is the full library.
# Programs and tests (a test <target>.ft.<name> runs a program under QEMU and must exit 0):
#   FT_RESTRICTED  the library is built with FIXSHADE_FEATURES=gouraud_shading (the test
#                  m0plus.features, features_test.cmake, configures it so):
#                  ft_status       draws that need only compiled features get kOk, the others
#                                  kFeatureNotCompiled with exactly the missing features named;
#                                  its compiled.rgb565 must equal the full-feature host build's
#                                  (FT_HOST_DIR: a build of this directory with FT_HOST=ON)
#                  ft_status_full  the same program against the full library (FT_FULL_ARCHIVE,
#                                  or a library compiled here): every draw gets kOk
#                  ft_fill         the constant-colour spans (as FT_FILL, Gouraud only)
#                  checks (check_features.cmake, with nm and size): ft_status.elf holds no pow
#                  tables, no raster pipeline of the flat or Phong mode, no positional-light
#                  code, no area-light or shadow code, and is smaller than ft_status_full.elf; each check is also run on
#                  ft_status_full.elf, where it must fail for the reason it names
#   FT_FILL        ft_fill: ambient-only spans against a plain depth-tested fill (not compared)
#   FT_SCENES      per entry HEADER=NAMES, a tools/scene2header header and the scene's features:
#                  ft_scene_<id>_full (full library) and ft_scene_<id>_own (the scene's features
#                  alone), run by tools/features-report, which compares their frames and counts
#   FT_SIZES       the benchmark program (../programs/frame.cpp) against a library with exactly
#                  the features NAMES at -O2 (ft_frame_o2) and at -Os (ft_frame_os), and against
#                  the full library (ft_frame_full); the full library's archive ft_lib_full
#                  (tools/lib/feature-sizes reads their sizes and runs them)
# FT_HOST builds ft_status for the host against the full library and runs it at build time:
# out/ft_status/compiled.rgb565 is the reference of the FT_RESTRICTED builds.
cmake_minimum_required(VERSION 3.20)
option(FT_HOST "Build the reference programs for the host (full library), not for a Cortex-M core" OFF)
if(NOT FT_HOST AND NOT CMAKE_TOOLCHAIN_FILE)
  set(CMAKE_TOOLCHAIN_FILE ${CMAKE_CURRENT_LIST_DIR}/../cmake/arm-none-eabi.cmake)
endif()
if(FT_HOST)
  project(fixshade_features_host LANGUAGES CXX)
else()
  project(fixshade_features LANGUAGES C CXX)
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(FT_RESTRICTED "The library (FIXSHADE_FEATURES) is gouraud_shading alone: the status, flash and symbol tests" OFF)
set(FT_HOST_DIR "" CACHE PATH "FT_RESTRICTED: a build of this directory with FT_HOST=ON (reference outputs)")
set(FT_FULL_ARCHIVE "" CACHE FILEPATH "FT_RESTRICTED: a full-feature libfixshade.a for this core (else compiled here)")
option(FT_FILL "Build ft_fill against the library (constant-colour spans against a plain fill)" OFF)
set(FT_SCENES "" CACHE STRING "HEADER=feature,names;...: bundled scenes to render with the full library and with their own features")
set(FT_SIZES "" CACHE STRING "Feature names (comma-separated): the benchmark program against a library with exactly these, -O2 and -Os")

set(fw_dir ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(ft_root ${fw_dir}/..)
enable_testing()
add_subdirectory(${ft_root} fixshade EXCLUDE_FROM_ALL)

# ---- libraries -------------------------------------------------------------------------------
file(GLOB ft_lib_sources CONFIGURE_DEPENDS ${ft_root}/lib/src/*.cpp)
# ft_feature_definition(OUT NAMES): FIXSHADE_FEATURES=(…) for the comma- or semicolon-separated
# feature names (features.hpp: "spot_light" is ::fixshade::feature::kSpotLight; an unknown name
# fails to compile), or nothing for "all".
function(ft_feature_definition out names)
  string(REPLACE "," ";" names "${names}")
  if(names STREQUAL "all")
    set(${out} "" PARENT_SCOPE)
    return()
  endif()
  set(expr "")
  foreach(f IN LISTS names)
    string(REPLACE "_" ";" words ${f})
    set(camel "")
    foreach(w IN LISTS words)
      string(SUBSTRING ${w} 0 1 w0)
      string(TOUPPER ${w0} w0)
      string(SUBSTRING ${w} 1 -1 w1)
      string(APPEND camel "${w0}${w1}")
    endforeach()
    if(expr)
      string(APPEND expr "|")
    endif()
    string(APPEND expr "::fixshade::feature::k${camel}")
  endforeach()
  set(${out} "FIXSHADE_FEATURES=(${expr})" PARENT_SCOPE)
endfunction()
# ft_lib(NAME NAMES OPT): every library source with that feature set, at -O2 or -Os.
function(ft_lib name names opt)
  if(TARGET ${name})
    return()
  endif()
  add_library(${name} STATIC ${ft_lib_sources})
  target_include_directories(${name} PUBLIC ${ft_root}/lib/include)
  target_compile_options(${name} PRIVATE -fno-exceptions -fno-rtti ${opt})
  target_link_libraries(${name} PRIVATE fixshade_warnings)
  ft_feature_definition(def "${names}")
  if(def)
    target_compile_definitions(${name} PUBLIC "${def}")
  endif()
endfunction()

# ---- programs --------------------------------------------------------------------------------
if(FT_HOST)
  set(ft_runtime_sources ${fw_dir}/runtime/host.cpp)
else()
  if(FIXSHADE_FW_CPU STREQUAL "cortex-m0plus" OR FIXSHADE_FW_CPU STREQUAL "cortex-m3")
    set(ft_machine mps2-an385)
  elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m4")
    set(ft_machine mps2-an386)
  elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m7")
    set(ft_machine mps2-an500)
  else()
    message(FATAL_ERROR "firmware/features runs on the MPS2 boards: FIXSHADE_FW_CPU cortex-m0plus, m3, m4 or m7")
  endif()
  string(REPLACE "cortex-" "" ft_target "${FIXSHADE_FW_CPU}")
  string(REPLACE "m4" "m4f" ft_target "${ft_target}")
  find_program(FT_QEMU qemu-system-arm REQUIRED)
  set(ft_runtime_sources ${fw_dir}/runtime/startup.cpp ${fw_dir}/runtime/semihost.cpp ${fw_dir}/runtime/board_mps2.cpp)
  set(FW_FLASH_SIZE 0x400000)
  set(FW_RAM_SIZE 0x400000)
  set(FW_STACK_SIZE 16384)
  set(FW_BOARD mps2)
  set(ft_ld ${CMAKE_BINARY_DIR}/ft.ld)
  configure_file(${fw_dir}/runtime/cortex-m.ld.in ${ft_ld} @ONLY)
endif()
# The runtime once per optimisation level (its objects are linked into every program).
foreach(level O2 Os)
  add_library(ft_runtime_${level} OBJECT ${ft_runtime_sources})
  target_include_directories(ft_runtime_${level} PUBLIC ${fw_dir}/runtime)
  target_compile_options(ft_runtime_${level} PRIVATE -${level})
  target_link_libraries(ft_runtime_${level} PRIVATE fixshade_warnings)
endforeach()

# ft_program(NAME SOURCE LIB [OS] [RUN] [OUTPUTS file...] [DEFINITIONS ...] [INCLUDES ...]):
# NAME.elf from SOURCE (relative to this directory or absolute) linked against LIB; OS compiles
# it at -Os. RUN adds the test <target>.ft.NAME (under QEMU, exit 0, every OUTPUTS file equal
# to FT_HOST_DIR/out/NAME's). On the host (FT_HOST) a program with OUTPUTS is run at build time
# in out/NAME.
function(ft_program name source lib)
  cmake_parse_arguments(P "OS;RUN" "REFERENCE" "OUTPUTS;DEFINITIONS;INCLUDES" ${ARGN})
  if(NOT IS_ABSOLUTE ${source})
    set(source ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  endif()
  set(level O2)
  if(P_OS)
    set(level Os)
  endif()
  if(NOT P_REFERENCE)
    set(P_REFERENCE ${name})
  endif()
  add_executable(${name} ${source})
  target_compile_definitions(${name} PRIVATE ${P_DEFINITIONS})
  target_compile_options(${name} PRIVATE -${level})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${fw_dir}/programs ${P_INCLUDES})
  target_link_libraries(${name} PRIVATE ft_runtime_${level} ${lib} fixshade_warnings)
  if(FT_HOST)
    if(P_OUTPUTS)
      set(dir ${CMAKE_BINARY_DIR}/out/${name})
      file(MAKE_DIRECTORY ${dir})
      list(TRANSFORM P_OUTPUTS PREPEND ${dir}/ OUTPUT_VARIABLE outputs)
      add_custom_command(OUTPUT ${outputs} COMMAND ${name} WORKING_DIRECTORY ${dir} DEPENDS ${name}
                         COMMENT "Reference output of ${name} on the host")
      add_custom_target(ref_${name} ALL DEPENDS ${outputs})
    endif()
    return()
  endif()
  set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS ${ft_ld})
  target_link_options(${name} PRIVATE -T${ft_ld} -Wl,-Map=${CMAKE_BINARY_DIR}/${name}.map)
  if(P_RUN)
    set(expected "")
    if(P_OUTPUTS)
      if(NOT FT_HOST_DIR)
        message(FATAL_ERROR "ft_program(${name}) compares with the host build: set FT_HOST_DIR")
      endif()
      set(expected ${FT_HOST_DIR}/out/${P_REFERENCE})
    endif()
    add_test(NAME ${ft_target}.ft.${name}
             COMMAND ${CMAKE_COMMAND} -DQEMU=${FT_QEMU} -DMACHINE=${ft_machine} -DELF=$<TARGET_FILE:${name}>
                     -DWORKDIR=${CMAKE_BINARY_DIR}/run/${name} -DEXPECTED_DIR=${expected} "-DOUTPUTS=${P_OUTPUTS}"
                     -DTIMEOUT=300 -P ${fw_dir}/cmake/run_qemu.cmake)
  endif()
endfunction()

# The full library (every feature), for the programs that compare with it.
function(ft_full_library out)
  if(FT_FULL_ARCHIVE)
    if(NOT TARGET ft_lib_full)
      # A libfixshade.a with every feature, already built for this core (the firmware build's).
      add_library(ft_lib_full STATIC IMPORTED)
      set_target_properties(ft_lib_full PROPERTIES IMPORTED_LOCATION ${FT_FULL_ARCHIVE}
                                                   INTERFACE_INCLUDE_DIRECTORIES ${ft_root}/lib/include)
    endif()
  else()
    ft_lib(ft_lib_full all "")
  endif()
  set(${out} ft_lib_full PARENT_SCOPE)
endfunction()

if(FT_HOST)
  ft_program(ft_status ft_status.cpp fixshade OUTPUTS compiled.rgb565)
  return()
endif()

if(FT_RESTRICTED)
  set(checks ${CMAKE_CURRENT_SOURCE_DIR}/check_features.cmake)
  ft_program(ft_status ft_status.cpp fixshade RUN OUTPUTS compiled.rgb565 DEFINITIONS FT_RESTRICTED=1)
  ft_full_library(full)
  ft_program(ft_status_full ft_status.cpp ${full} RUN OUTPUTS compiled.rgb565 REFERENCE ft_status)
  ft_program(ft_fill_restricted ft_fill.cpp fixshade RUN)
  # Each check on the restricted ELF, then on the full one, where it must fail naming what it found.
  foreach(check no_pow_tables no_other_modes no_positional_lights no_area_shadow no_diagnostics smaller)
    add_test(NAME ${ft_target}.ft.${check}
             COMMAND ${CMAKE_COMMAND} -DCHECK=${check} -DNM=${CMAKE_NM} -DSIZE=${CMAKE_SIZE}
                     -DELF=$<TARGET_FILE:ft_status> -DFULL_ELF=$<TARGET_FILE:ft_status_full> -P ${checks})
    add_test(NAME ${ft_target}.ft.catches_${check}
             COMMAND ${CMAKE_COMMAND} -DCHECK=${check} -DNM=${CMAKE_NM} -DSIZE=${CMAKE_SIZE}
                     -DELF=$<TARGET_FILE:ft_status_full> -DFULL_ELF=$<TARGET_FILE:ft_status> -P ${checks})
    set_tests_properties(${ft_target}.ft.catches_${check} PROPERTIES PASS_REGULAR_EXPRESSION "features: ${check} fails:")
  endforeach()
endif()

if(FT_FILL)
  ft_program(ft_fill ft_fill.cpp fixshade RUN)
endif()

foreach(entry IN LISTS FT_SCENES)
  if(entry STREQUAL "")
    continue()
  endif()
  if(NOT entry MATCHES "^([^=]+)=([a-z_,]+)$")
    message(FATAL_ERROR "FT_SCENES: '${entry}' is not HEADER=feature,names")
  endif()
  set(hdr ${CMAKE_MATCH_1})
  set(names ${CMAKE_MATCH_2})
  get_filename_component(hdr ${hdr} ABSOLUTE BASE_DIR ${CMAKE_BINARY_DIR})
  get_filename_component(ns ${hdr} NAME_WE)
  get_filename_component(dir ${hdr} DIRECTORY)
  string(REGEX REPLACE "^scene_" "" id ${ns})
  string(REPLACE "," "_" lib_suffix ${names})
  ft_full_library(full)
  ft_lib(ft_lib_${lib_suffix} ${names} "")
  ft_program(ft_scene_${id}_full ft_scene.cpp ${full} DEFINITIONS FT_SCENE=${ns} INCLUDES ${dir})
  ft_program(ft_scene_${id}_own ft_scene.cpp ft_lib_${lib_suffix} DEFINITIONS FT_SCENE=${ns} INCLUDES ${dir})
endforeach()

if(FT_SIZES)
  ft_lib(ft_lib_full all "")
  string(REPLACE "," "_" lib_suffix ${FT_SIZES})
  ft_lib(ft_lib_sizes_o2 ${FT_SIZES} -O2)
  ft_lib(ft_lib_sizes_os ${FT_SIZES} -Os)
  ft_program(ft_frame_full ${fw_dir}/programs/frame.cpp ft_lib_full)
  ft_program(ft_frame_o2 ${fw_dir}/programs/frame.cpp ft_lib_sizes_o2)
  ft_program(ft_frame_os ${fw_dir}/programs/frame.cpp ft_lib_sizes_os OS)
endif()
