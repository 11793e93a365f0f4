# SPDX-License-Identifier: MIT
# The compile-time limit of the effect sets (FIXSHADE_EFFECT_SETS, docs/effects.md), as one
# ctest (m0plus.effects, firmware/CMakeLists.txt):
#   cmake -DSOURCE_DIR=<fixshade> -DWORK=<dir> -DTOOLCHAIN=… -DCPU=… -DDEFAULT_ARCHIVE=<libfixshade.a>
#         -P effects_test.cmake
# configures firmware/effects with FIXSHADE_EFFECT_SETS = the diffuse-only Gouraud set alone
# (FX_RESTRICTED), builds it and runs its tests: the draws outside that set get
# kEffectNotCompiled and leave the target untouched (fx_status under QEMU), and the ELF holds
# no specular or general-path instantiation and is smaller than with the default table
# (check_sets.cmake).
cmake_minimum_required(VERSION 3.20)
set(sets "kShadeGouraud|kDepthTest|kCullBack|kAmbient|kDiffuse|kVaryingColor")
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "effects: ${what} failed (${rc}):\n${out}")
  endif()
  message("effects: ${what}: ok\n${out}")
endfunction()
if(NOT EXISTS ${WORK}/build.ninja)
  step("configure firmware/effects with FIXSHADE_EFFECT_SETS=${sets}"
       ${CMAKE_COMMAND} -S ${SOURCE_DIR}/firmware/effects -B ${WORK} -G Ninja -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN}
       -DFIXSHADE_FW_CPU=${CPU} -DFIXSHADE_WERROR=ON -DFX_RESTRICTED=ON "-DFIXSHADE_EFFECT_SETS=${sets}"
       -DFX_DEFAULT_ARCHIVE=${DEFAULT_ARCHIVE})
endif()
step("build" ${CMAKE_COMMAND} --build ${WORK})
step("tests" ${CMAKE_CTEST_COMMAND} --test-dir ${WORK} --output-on-failure -V)
