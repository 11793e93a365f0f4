# SPDX-License-Identifier: MIT
# The consumer test (issue 6 §6): cmake -DSOURCE_DIR=<fixshade> -DWORK=<scratch dir>
#   -DTOOLCHAIN=<toolchain file> -DCPU=<core> -DQEMU=… -DMACHINE=… -P consumer_test.cmake
# 1. builds fixshade on its own for the core and `cmake --install`s it into WORK/prefix;
# 2. builds tests/consumer with find_package(fixshade 0.1) against that prefix, runs it;
# 3. checks that find_package(fixshade 99) is refused by the version file;
# 4. builds tests/consumer with add_subdirectory(<fixshade>), runs it.
# Any failing step fails the test (non-zero exit).
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
# One effect set only (the benchmark's), as a product limiting its build would; it also keeps
# the three library builds of this test short.
set(common -G Ninja -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN} -DFIXSHADE_FW_CPU=${CPU} -DCMAKE_BUILD_TYPE=Release
    "-DFIXSHADE_EFFECT_SETS=kShadeGouraud|kDepthTest|kCullBack|kAmbient|kDiffuse|kSpecular|kBlinn|kVaryingColor")

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "consumer: ${what} failed (${rc}):\n${out}")
  endif()
  message("consumer: ${what}: ok")
endfunction()

function(run_elf what elf)
  step("${what}" ${QEMU} -machine ${MACHINE} -display none -monitor none -serial none
       -semihosting-config enable=on,target=native -kernel ${elf})
endfunction()

step("configure fixshade alone" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK}/lib ${common})
step("build fixshade" ${CMAKE_COMMAND} --build ${WORK}/lib)
step("install fixshade" ${CMAKE_COMMAND} --install ${WORK}/lib --prefix ${WORK}/prefix)
foreach(f include/fixshade/fixed.hpp lib/cmake/fixshade/fixshadeConfig.cmake
          lib/cmake/fixshade/fixshadeConfigVersion.cmake lib/cmake/fixshade/fixshadeTargets.cmake
          lib/libfixshade.a)
  if(NOT EXISTS ${WORK}/prefix/${f})
    message(FATAL_ERROR "consumer: install did not produce ${f}")
  endif()
endforeach()

step("configure consumer (find_package)" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK}/pkg
     ${common} -DFIXSHADE_CONSUMER_MODE=package -DCMAKE_PREFIX_PATH=${WORK}/prefix)
step("build consumer (find_package)" ${CMAKE_COMMAND} --build ${WORK}/pkg)
run_elf("run consumer (find_package)" ${WORK}/pkg/consumer.elf)

execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK}/pkg99 ${common}
                        -DFIXSHADE_CONSUMER_MODE=package -DCMAKE_PREFIX_PATH=${WORK}/prefix
                        -DFIXSHADE_CONSUMER_VERSION=99
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc STREQUAL "0" OR NOT out MATCHES "compatible with requested version")
  message(FATAL_ERROR "consumer: find_package(fixshade 99) was not refused by the version file:\n${out}")
endif()
message("consumer: find_package(fixshade 99) refused: ok")

step("configure consumer (add_subdirectory)" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK}/sub
     ${common} -DFIXSHADE_CONSUMER_MODE=subdirectory -DFIXSHADE_SOURCE_DIR=${SOURCE_DIR})
step("build consumer (add_subdirectory)" ${CMAKE_COMMAND} --build ${WORK}/sub)
run_elf("run consumer (add_subdirectory)" ${WORK}/sub/consumer.elf)
