# SPDX-License-Identifier: MIT
# Effect sets on Cortex-M under QEMU (docs/effects.md): the library as a firmware project configures
# it (FIXSHADE_EFFECT_SETS from the cache), the programs of this directory, and ctest tests.
#
#   cmake -S firmware/effects -B build/fx-m0plus -G Ninja -DFIXSHADE_FW_CPU=cortex-m0plus \
#         [-DFIXSHADE_EFFECT_SETS=<masks>] [-DFX_RESTRICTED=ON] [-DFX_SCENE_HEADERS=a.hpp;b.hpp]
#         [-DFX_SIZE_SETS=<mask>;<mask>;...]
#
# Programs (each also a test <target>.fx.<name> that must exit 0 under QEMU):
#   fx_status         draws that are and are not compiled in get kOk / kEffectNotCompiled
#                     (FX_RESTRICTED: the library was built with the diffuse-only set alone)
#   fx_bench, fx_diffuse, fx_ambient
#                     the benchmark and its two variants (fx_variants.hpp), specialised and
#                     general path: identical frames, instruction counts of both
#   fx_fill           ambient-only spans against a plain depth-tested fill
#   fx_scene_<id>     each FX_SCENE_HEADERS header (tools/scene2header) like fx_bench; those
#                     named scene_fx_* (scenes/fx/) in all three shading modes
#   fx_size_<i>       (not run) the draw call linked against the library compiled with the
#                     i-th FX_SIZE_SETS mask alone; fx_size_default with the default table
# With FX_RESTRICTED (only fx_status is built), the test <target>.fx.no_specular_code checks with nm that fx_status.elf
# holds no instantiation with the specular bit or of the general path, and that it is
# smaller than fx_status_default.elf (same program, default table: FX_DEFAULT_ARCHIVE or a
# library compiled here).
# tools/effects-report builds this for M0+ and M4F; firmware/CMakeLists.txt's test
# m0plus.effects builds it restricted (firmware/effects/effects_test.cmake).
cmake_minimum_required(VERSION 3.20)
if(NOT CMAKE_TOOLCHAIN_FILE)
  set(CMAKE_TOOLCHAIN_FILE ${CMAKE_CURRENT_LIST_DIR}/../cmake/arm-none-eabi.cmake)
endif()
project(fixshade_effects LANGUAGES C CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(FX_RESTRICTED "The library is built with the diffuse-only Gouraud set alone" OFF)
set(FX_SCENE_HEADERS "" CACHE STRING "tools/scene2header headers to render both ways (scene_<id>.hpp)")
set(FX_SIZE_SETS "" CACHE STRING "Effect masks to link one at a time (flash per effect set)")
set(FX_DEFAULT_ARCHIVE "" CACHE FILEPATH "FX_RESTRICTED: a default-table libfixshade.a for this core to compare with")
find_program(FX_QEMU qemu-system-arm REQUIRED)

if(FIXSHADE_FW_CPU STREQUAL "cortex-m0plus" OR FIXSHADE_FW_CPU STREQUAL "cortex-m3")
  set(fx_machine mps2-an385)
elseif(FIXSHADE_FW_CPU STREQUAL "cortex-m4")
  set(fx_machine mps2-an386)
else()
  set(fx_machine mps2-an500)
endif()
string(REPLACE "cortex-" "" fx_target "${FIXSHADE_FW_CPU}")
string(REPLACE "m4" "m4f" fx_target "${fx_target}")

enable_testing()
set(fw_dir ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_subdirectory(${fw_dir}/.. fixshade)

add_library(fx_runtime OBJECT ${fw_dir}/runtime/startup.cpp ${fw_dir}/runtime/semihost.cpp ${fw_dir}/runtime/board_mps2.cpp)
target_include_directories(fx_runtime PUBLIC ${fw_dir}/runtime)
target_link_libraries(fx_runtime PRIVATE fixshade_warnings)

set(FW_FLASH_SIZE 0x400000)
set(FW_RAM_SIZE 0x400000)
set(FW_STACK_SIZE 16384)
set(FW_BOARD mps2)
set(fx_ld ${CMAKE_BINARY_DIR}/fx.ld)
configure_file(${fw_dir}/runtime/cortex-m.ld.in ${fx_ld} @ONLY)

# fx_program(NAME SOURCE LIB [RUN] [DEFINITIONS ...] [INCLUDES ...])
function(fx_program name source lib)
  cmake_parse_arguments(P "RUN" "" "DEFINITIONS;INCLUDES" ${ARGN})
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS ${fx_ld})
  target_compile_definitions(${name} PRIVATE ${P_DEFINITIONS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${fw_dir}/programs ${P_INCLUDES})
  target_link_libraries(${name} PRIVATE fx_runtime ${lib} fixshade_warnings)
  target_link_options(${name} PRIVATE -T${fx_ld} -Wl,-Map=${CMAKE_BINARY_DIR}/${name}.map)
  if(P_RUN)
    add_test(NAME ${fx_target}.fx.${name}
             COMMAND ${CMAKE_COMMAND} -DQEMU=${FX_QEMU} -DMACHINE=${fx_machine} -DELF=$<TARGET_FILE:${name}>
                     -DWORKDIR=${CMAKE_BINARY_DIR}/run/${name} -DTIMEOUT=300 -P ${fw_dir}/cmake/run_qemu.cmake)
  endif()
endfunction()

# The library compiled once more, effect_sets.cpp per effect set: fx_lib(NAME [MASK]) is the
# archive of every library source with FIXSHADE_EFFECT_SETS=MASK on effect_sets.cpp (none:
# the default table). The other sources do not read the macro, so they are shared.
file(GLOB fx_lib_sources CONFIGURE_DEPENDS ${fw_dir}/../lib/src/*.cpp)
set(fx_sets_source ${fw_dir}/../lib/src/effect_sets.cpp)
list(REMOVE_ITEM fx_lib_sources ${fx_sets_source})
add_library(fx_lib_common OBJECT ${fx_lib_sources})
function(fx_lib_settings t)
  target_include_directories(${t} PUBLIC ${fw_dir}/../lib/include)
  target_compile_options(${t} PRIVATE -fno-exceptions -fno-rtti)
  target_link_libraries(${t} PRIVATE fixshade_warnings)
endfunction()
fx_lib_settings(fx_lib_common)
function(fx_lib name)
  add_library(${name} STATIC $<TARGET_OBJECTS:fx_lib_common> ${fx_sets_source})
  fx_lib_settings(${name})
  if(ARGC GREATER 1)
    target_compile_definitions(${name} PRIVATE "FIXSHADE_EFFECT_SETS=${ARGV1}")
  endif()
endfunction()

if(FX_RESTRICTED)
  fx_program(fx_status fx_status.cpp fixshade RUN DEFINITIONS FX_RESTRICTED=1)
  if(FX_DEFAULT_ARCHIVE)
    # A libfixshade.a with the default table, already built for this core (the firmware build's).
    add_library(fx_lib_default STATIC IMPORTED)
    set_target_properties(fx_lib_default PROPERTIES IMPORTED_LOCATION ${FX_DEFAULT_ARCHIVE}
                          INTERFACE_INCLUDE_DIRECTORIES ${fw_dir}/../lib/include)
  else()
    fx_lib(fx_lib_default)
  endif()
  fx_program(fx_status_default fx_status.cpp fx_lib_default)
  add_test(NAME ${fx_target}.fx.no_specular_code
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DSIZE=${CMAKE_SIZE} -DELF=$<TARGET_FILE:fx_status>
                   -DDEFAULT_ELF=$<TARGET_FILE:fx_status_default> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sets.cmake)
  return()
endif()

fx_program(fx_status fx_status.cpp fixshade RUN)
fx_program(fx_bench fx_scene.cpp fixshade RUN DEFINITIONS FX_VARIANT=0)
fx_program(fx_diffuse fx_scene.cpp fixshade RUN DEFINITIONS FX_VARIANT=1 FX_ALL_MODES=1)
fx_program(fx_ambient fx_scene.cpp fixshade RUN DEFINITIONS FX_VARIANT=2 FX_ALL_MODES=1)
fx_program(fx_fill fx_fill.cpp fixshade RUN)
foreach(hdr IN LISTS FX_SCENE_HEADERS)
  if(hdr STREQUAL "")
    continue()
  endif()
  get_filename_component(hdr ${hdr} ABSOLUTE BASE_DIR ${CMAKE_BINARY_DIR})
  get_filename_component(ns ${hdr} NAME_WE)
  get_filename_component(dir ${hdr} DIRECTORY)
  set(all_modes "")
  if(ns MATCHES "^scene_fx_")
    set(all_modes FX_ALL_MODES=1)
  endif()
  fx_program(fx_${ns} fx_scene.cpp fixshade RUN DEFINITIONS FX_SCENE=${ns} ${all_modes} INCLUDES ${dir})
endforeach()

if(FX_SIZE_SETS)
  fx_lib(fx_lib_default)
  fx_program(fx_size_default fx_size.cpp fx_lib_default)
  set(i 0)
  foreach(mask IN LISTS FX_SIZE_SETS)
    fx_lib(fx_lib_${i} "${mask}")
    fx_program(fx_size_${i} fx_size.cpp fx_lib_${i})
    math(EXPR i "${i} + 1")
  endforeach()
endif()
