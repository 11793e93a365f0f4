# SPDX-License-Identifier: MIT
# fixshade_gl_conformance: fixshade's frames against Mesa's software OpenGL (OSMesa,
# fixed-function pipeline) on scenes/conformance/ (docs/conformance.md). Built only when
# OSMesa is found (Debian libosmesa6-dev, installed by tools/lib/common.sh).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(NOT OSMESA_FOUND)
  message(STATUS "OSMesa not found (Debian: libosmesa6-dev): tools/gl_conformance is not built")
  return()
endif()

add_executable(fixshade_gl_conformance gl_conformance.cpp mesa_render.cpp)
target_link_libraries(fixshade_gl_conformance PRIVATE fixshade_host PkgConfig::OSMESA fixshade_warnings)

file(GLOB fixshade_conformance_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/conformance/*.json)
# The bound held: ≤ 1 LSB per channel on interior pixels, every scene, flat and Gouraud,
# infinite and local viewer (exit 3 otherwise) — as a GL program renders (llvmpipe, 8-bit
# colour rounded to RGB565 here) and with Mesa rounding to RGB565 itself (softpipe).
add_test(NAME gl_conformance.llvmpipe_rgba8_within_1_lsb
         COMMAND fixshade_gl_conformance --check --bound 1 --driver llvmpipe --mesa-format rgba8
                 ${fixshade_conformance_scenes})
add_test(NAME gl_conformance.softpipe_rgb565_within_1_lsb
         COMMAND fixshade_gl_conformance --check --bound 1 --driver softpipe --mesa-format rgb565
                 ${fixshade_conformance_scenes})
# The check is live: with bound 0 it must fail (pixels exactly 1 LSB off remain).
add_test(NAME gl_conformance.bound_0_fails COMMAND fixshade_gl_conformance --check --bound 0
                                                   ${fixshade_conformance_scenes})
set_tests_properties(gl_conformance.bound_0_fails PROPERTIES PASS_REGULAR_EXPRESSION "bound: [^\n]*: BROKEN")
# A scene GL 1.x cannot draw as fixshade does is refused, naming why (a perspective camera).
add_test(NAME gl_conformance.refuses_perspective COMMAND fixshade_gl_conformance ${PROJECT_SOURCE_DIR}/scenes/benchmark.json)
set_tests_properties(gl_conformance.refuses_perspective PROPERTIES PASS_REGULAR_EXPRESSION "camera: perspective")
set_tests_properties(gl_conformance.llvmpipe_rgba8_within_1_lsb gl_conformance.softpipe_rgb565_within_1_lsb
                     gl_conformance.bound_0_fails gl_conformance.refuses_perspective
                     PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
# Every tool answers --help (tests/check_tool_help.cmake).
add_test(NAME help.fixshade_gl_conformance COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:fixshade_gl_conformance>
                                                   -P ${PROJECT_SOURCE_DIR}/tests/check_tool_help.cmake)
