# SPDX-License-Identifier: MIT
# The consumer test (ctest m0plus.consumer): cmake -DSOURCE_DIR=<fixshade> -DWORK=<scratch dir>
#   -DTOOLCHAIN=<toolchain file> -DCPU=<core> -DQEMU=… -DMACHINE=… -P consumer_test.cmake
# 1. configures fixshade on its own for the core with no build type, as docs/firmware.md says
#    to, checks that it defaults to Release, builds it and `cmake --install`s it into
#    WORK/prefix (headers, archive, package files, LICENSE);
# 2. builds tests/consumer with find_package(fixshade 0.1) against that prefix (which also
#    checks the package's licence), -O2 -Wall -Wextra -Werror, and runs it;
# 3. checks that find_package(fixshade 99) is refused by the version file;
# 4. checks that a project built for Cortex-M4F (hard-float ABI) is refused the M0+ package at
#    configure time, with both targets named;
# 5. builds tests/consumer with add_subdirectory(<fixshade>), so the library is compiled with
#    the consumer's flags and every feature, at -O2 and at -O3 with -Wall -Wextra,
#    and runs both. -O2 must be
#    free of warnings (-Werror); at -O3 every warning is listed and the test fails on any from
#    a file outside the tolerated list below.
# Any failing step fails the test (non-zero exit).
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
# -O3 warnings tolerated for now, by file: internal/pipeline.hpp is being rewritten, and
# GCC 12's -Wmaybe-uninitialized reports from its inlined span code at -O3 only. Empty this
# list once that lands; then -O3 is held to no warning at all, as -O2 is.
set(tolerated_o3 "fixshade/internal/pipeline.hpp")

# The installed package has the benchmark's features only (those consumer.cpp draws with), as a
# product limiting its build would (FIXSHADE_FEATURES, features.hpp: the package exports the
# set to its consumers); the add_subdirectory builds compile every feature, so that the warning
# checks see all of the pipeline's code. The list goes in a cache preload file (-C): on a command
# line passed through step() its semicolon would split it.
file(WRITE ${WORK}/features.cmake "set(FIXSHADE_FEATURES \"gouraud_shading;specular\" CACHE STRING \"\")\n")
set(sets -C ${WORK}/features.cmake)
set(common -G Ninja -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN} -DFIXSHADE_FW_CPU=${CPU})
set(strict_o2 -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG -Wall -Wextra -Werror")
set(warn_o3 -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O3 -DNDEBUG -Wall -Wextra")

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "consumer: ${what} failed (${rc}):\n${out}")
  endif()
  message("consumer: ${what}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

function(run_elf what elf)
  step("${what}" ${QEMU} -machine ${MACHINE} -display none -monitor none -serial none
       -semihosting-config enable=on,target=native -kernel ${elf})
endfunction()

# 1. The library alone, no build type given.
step("configure fixshade alone, no build type" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK}/lib ${common} ${sets})
file(STRINGS ${WORK}/lib/CMakeCache.txt build_type REGEX "^CMAKE_BUILD_TYPE:")
if(NOT build_type MATCHES ":STRING=Release$")
  message(FATAL_ERROR "consumer: fixshade configured without a build type is not Release: ${build_type}")
endif()
message("consumer: the build type defaults to Release: ok")
step("build fixshade" ${CMAKE_COMMAND} --build ${WORK}/lib)
step("install fixshade" ${CMAKE_COMMAND} --install ${WORK}/lib --prefix ${WORK}/prefix)
foreach(f include/fixshade/fixed.hpp include/fixshade/requirements.hpp lib/cmake/fixshade/fixshadeConfig.cmake
          lib/cmake/fixshade/fixshadeConfigVersion.cmake lib/cmake/fixshade/fixshadeVersionRule.cmake
          lib/cmake/fixshade/fixshadeTarget.cmake lib/cmake/fixshade/fixshadeTargets.cmake
          lib/libfixshade.a share/doc/fixshade/LICENSE)
  if(NOT EXISTS ${WORK}/prefix/${f})
    message(FATAL_ERROR "consumer: install did not produce ${f}")
  endif()
endforeach()

# 2. find_package, -O2, warnings are errors.
step("configure consumer (find_package, -O2 -Werror)" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK}/pkg
     ${common} ${strict_o2} -DFIXSHADE_CONSUMER_MODE=package -DCMAKE_PREFIX_PATH=${WORK}/prefix)
step("build consumer (find_package, -O2 -Werror)" ${CMAKE_COMMAND} --build ${WORK}/pkg)
run_elf("run consumer (find_package)" ${WORK}/pkg/consumer.elf)

# 3. Another major.minor is refused.
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK}/pkg99 ${common}
                        -DFIXSHADE_CONSUMER_MODE=package -DCMAKE_PREFIX_PATH=${WORK}/prefix
                        -DFIXSHADE_CONSUMER_VERSION=99
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc STREQUAL "0" OR NOT out MATCHES "compatible with requested version")
  message(FATAL_ERROR "consumer: find_package(fixshade 99) was not refused by the version file:\n${out}")
endif()
message("consumer: find_package(fixshade 99) refused: ok")

# 4. Another CPU and float ABI is refused at configure time, naming both.
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK}/pkg-m4f -G Ninja
                        -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN} -DFIXSHADE_FW_CPU=cortex-m4
                        -DFIXSHADE_CONSUMER_MODE=package -DCMAKE_PREFIX_PATH=${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REGEX REPLACE "[ \n]+" " " flat "${out}")
if(rc STREQUAL "0" OR NOT flat MATCHES "built for ARMv6-M, no FPU, soft-float ABI, 32-bit pointers: this project builds for ARMv7E-M, single-precision FPU, hard-float ABI, 32-bit pointers")
  message(FATAL_ERROR "consumer: the ${CPU} package was not refused, naming both targets, to a Cortex-M4F project:\n${out}")
endif()
message("consumer: the ${CPU} package refused to a Cortex-M4F (hard-float) project at configure time: ok")

# 5. add_subdirectory: the library compiled with the consumer's flags.
step("configure consumer (add_subdirectory, -O2 -Werror)" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer
     -B ${WORK}/sub-O2 ${common} ${strict_o2} -DFIXSHADE_CONSUMER_MODE=subdirectory -DFIXSHADE_SOURCE_DIR=${SOURCE_DIR})
step("build consumer (add_subdirectory, -O2 -Werror)" ${CMAKE_COMMAND} --build ${WORK}/sub-O2)
run_elf("run consumer (add_subdirectory, -O2)" ${WORK}/sub-O2/consumer.elf)

step("configure consumer (add_subdirectory, -O3)" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer
     -B ${WORK}/sub-O3 ${common} ${warn_o3} -DFIXSHADE_CONSUMER_MODE=subdirectory -DFIXSHADE_SOURCE_DIR=${SOURCE_DIR})
step("build consumer (add_subdirectory, -O3 -Wall -Wextra)" ${CMAKE_COMMAND} --build ${WORK}/sub-O3)
string(REPLACE ";" "," log "${step_output}")
string(REGEX MATCHALL "[^\n]*: warning: [^\n]*" warnings "${log}")
set(tolerated "")
set(failing "")
foreach(w IN LISTS warnings)
  set(allowed FALSE)
  foreach(file IN LISTS tolerated_o3)
    if(w MATCHES "^[^:]*${file}:")
      set(allowed TRUE)
    endif()
  endforeach()
  if(allowed)
    list(APPEND tolerated "${w}")
  else()
    list(APPEND failing "${w}")
  endif()
endforeach()
list(LENGTH tolerated n_tolerated)
list(REMOVE_DUPLICATES tolerated)
if(tolerated)
  string(REPLACE ";" "\n  " shown "${tolerated}")
  message("consumer: -O3: ${n_tolerated} warnings from tolerated files (${tolerated_o3}), distinct:\n  ${shown}")
endif()
if(failing)
  string(REPLACE ";" "\n  " shown "${failing}")
  message(FATAL_ERROR "consumer: -O3 -Wall -Wextra warns outside ${tolerated_o3}:\n  ${shown}")
endif()
message("consumer: -O3 -Wall -Wextra: no warning outside the tolerated files: ok")
run_elf("run consumer (add_subdirectory, -O3)" ${WORK}/sub-O3/consumer.elf)
