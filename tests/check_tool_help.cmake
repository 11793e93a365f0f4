# SPDX-License-Identifier: MIT
# Every tool answers --help: cmake -DTOOL=<program> -P check_tool_help.cmake
#   TOOL --help            exits 0 and prints a usage line ("usage: …" or "Usage: …");
#   TOOL --no-such-option  exits non-zero (and so does no work).
# Each run is bounded by TIMEOUT seconds (default 60): a tool that takes --help for an input
# and starts working fails by the timeout instead of running on.
cmake_minimum_required(VERSION 3.20)
if(NOT TIMEOUT)
  set(TIMEOUT 60)
endif()
execute_process(COMMAND ${TOOL} --help RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT ${TIMEOUT})
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "${TOOL} --help: exit ${rc}, not 0\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(NOT out MATCHES "(^|\n) *[Uu]sage: ")
  message(FATAL_ERROR "${TOOL} --help: no usage line on stdout\nstdout:\n${out}\nstderr:\n${err}")
endif()
execute_process(COMMAND ${TOOL} --no-such-option RESULT_VARIABLE rc OUTPUT_VARIABLE out2 ERROR_VARIABLE err2
                TIMEOUT ${TIMEOUT})
if(rc STREQUAL "0")
  message(FATAL_ERROR "${TOOL} --no-such-option: exit 0, an unknown option must fail\nstdout:\n${out2}\nstderr:\n${err2}")
endif()
string(REGEX MATCH "[Uu]sage: [^\n]*" usage "${out}")
message("${TOOL}: --help exits 0 (${usage}), an unknown option exits ${rc}")
