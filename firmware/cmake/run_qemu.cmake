# SPDX-License-Identifier: MIT
# Runs one firmware ELF under QEMU and checks it: cmake -DQEMU=… -DMACHINE=… -DELF=…
#   -DWORKDIR=… [-DEXPECTED_DIR=… -DOUTPUTS=a;b] [-DEXPECT_EXIT=n] [-DTIMEOUT=s] -P run_qemu.cmake
# Fails (non-zero exit) when QEMU's exit code — the program's, via SYS_EXIT_EXTENDED — is not
# EXPECT_EXIT (default 0), or when an output file differs from EXPECTED_DIR's. The console goes to WORKDIR/console.txt.
# Exit code 77 is a program's "does not fit this board" (it printed why): the script prints
# "FW-SKIP:", which the test's SKIP_REGULAR_EXPRESSION turns into a skipped test, and succeeds.
cmake_minimum_required(VERSION 3.20)
if(NOT EXPECT_EXIT)
  set(EXPECT_EXIT 0)
endif()
if(NOT TIMEOUT)
  set(TIMEOUT 120)
endif()
file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
set(cmd "${QEMU}" -machine ${MACHINE} -display none -monitor none -serial none
        -semihosting-config enable=on,target=native -icount shift=7 -kernel "${ELF}")
string(REPLACE ";" " " cmd_text "${cmd}")
message("run: (cd ${WORKDIR} && ${cmd_text})")
execute_process(COMMAND ${cmd} WORKING_DIRECTORY "${WORKDIR}" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE out TIMEOUT ${TIMEOUT})
file(WRITE "${WORKDIR}/console.txt" "${out}")
message("${out}")
if(rc STREQUAL "77" AND NOT EXPECT_EXIT STREQUAL "77")
  message("FW-SKIP: ${ELF} does not fit this board (exit code 77; its reasons above)")
  return()
endif()
if(NOT rc STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "${ELF}: exit code ${rc}, expected ${EXPECT_EXIT} (3 = fault, 134 = QEMU lockup)")
endif()
set(failed "")
foreach(f IN LISTS OUTPUTS)
  if(NOT EXISTS "${WORKDIR}/${f}")
    list(APPEND failed "${f} (not written)")
    continue()
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORKDIR}/${f}" "${EXPECTED_DIR}/${f}"
                  RESULT_VARIABLE same)
  if(same STREQUAL "0")
    file(SIZE "${WORKDIR}/${f}" bytes)
    message("${f}: ${bytes} bytes, identical to the host's")
  else()
    execute_process(COMMAND cmp -l "${WORKDIR}/${f}" "${EXPECTED_DIR}/${f}" OUTPUT_VARIABLE diff
                    ERROR_VARIABLE diff)
    string(REGEX MATCHALL "\n" lines "${diff}")
    list(LENGTH lines ndiff)
    string(SUBSTRING "${diff}" 0 400 head)
    list(APPEND failed "${f} (${ndiff} bytes differ from ${EXPECTED_DIR}/${f}; offset firmware host, octal:\n${head})")
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "outputs differ from the host's: ${failed}")
endif()
