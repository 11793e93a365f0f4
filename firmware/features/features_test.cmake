# SPDX-License-Identifier: MIT
# Features compiled out (FIXSHADE_FEATURES, docs/features.md), as one ctest (m0plus.features,
# firmware/CMakeLists.txt):
#   cmake -DSOURCE_DIR=<fixshade> -DWORK=<dir> -DTOOLCHAIN=… -DCPU=… [-DFULL_ARCHIVE=<libfixshade.a>]
#         -P features_test.cmake
# builds firmware/features for the host with every feature (WORK/host: the reference frames),
# then for CPU with FIXSHADE_FEATURES=gouraud_shading and FT_RESTRICTED (WORK/target), and runs
# the latter's tests: draws that need only Gouraud shading render the host's frames, every other
# draw is refused naming exactly what is missing (ft_status under QEMU), and the ELF holds no pow
# tables, no flat or Phong pipeline and no attenuation code and is smaller than the same program
# linked against the full library (FULL_ARCHIVE, or compiled there) — each of these checks also
# run on the full ELF, where it must fail (check_features.cmake).
cmake_minimum_required(VERSION 3.20)
set(features gouraud_shading)
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "features: ${what} failed (${rc}):\n${out}")
  endif()
  message("features: ${what}: ok\n${out}")
endfunction()
if(NOT EXISTS ${WORK}/host/build.ninja)
  step("configure the host reference (every feature)" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/firmware/features
       -B ${WORK}/host -G Ninja -DFT_HOST=ON -DFIXSHADE_WERROR=ON)
endif()
step("build the host reference" ${CMAKE_COMMAND} --build ${WORK}/host)
if(NOT EXISTS ${WORK}/target/build.ninja)
  step("configure firmware/features with FIXSHADE_FEATURES=${features}"
       ${CMAKE_COMMAND} -S ${SOURCE_DIR}/firmware/features -B ${WORK}/target -G Ninja
       -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN} -DFIXSHADE_FW_CPU=${CPU} -DFIXSHADE_WERROR=ON
       "-DFIXSHADE_FEATURES=${features}" -DFT_RESTRICTED=ON -DFT_HOST_DIR=${WORK}/host
       -DFT_FULL_ARCHIVE=${FULL_ARCHIVE})
endif()
step("build" ${CMAKE_COMMAND} --build ${WORK}/target)
step("tests" ${CMAKE_CTEST_COMMAND} --test-dir ${WORK}/target --output-on-failure -V)
