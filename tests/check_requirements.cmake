# SPDX-License-Identifier: MIT
# A compiler in C++14 mode gets one clear #error from fixshade/requirements.hpp, not dozens of
# errors from the headers: cmake -DCXX=<c++ compiler> -DINCLUDE=<lib/include> -DWORK=<dir>
#   -P check_requirements.cmake
# Each public header is compiled alone with -std=gnu++14: it must either compile (a header that
# uses nothing of C++17) or fail with exactly the C++17 #error and the stop after it, nothing
# else. Then -std=gnu++17 must compile every header without a diagnostic, so the check is not
# a blanket refusal. Offenders are listed by header.
cmake_minimum_required(VERSION 3.20)
file(MAKE_DIRECTORY ${WORK})
file(GLOB headers RELATIVE ${INCLUDE} ${INCLUDE}/fixshade/*.hpp)
set(offenders "")
set(refusing 0)
foreach(h IN LISTS headers)
  string(MAKE_C_IDENTIFIER ${h} id)
  file(WRITE ${WORK}/${id}.cpp "#include <${h}>\n")
  execute_process(COMMAND ${CXX} -std=gnu++14 -fsyntax-only -I${INCLUDE} ${WORK}/${id}.cpp
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  string(REPLACE ";" "," out "${out}")
  string(REGEX MATCHALL "[^\n]*: (fatal )?error: [^\n]*" errors "${out}")
  list(LENGTH errors n)
  if(n GREATER 0)
    list(GET errors 0 first)
    if(n EQUAL 2 AND first MATCHES "requirements.hpp:[0-9]+:[0-9]+: error: #?error:? \"?fixshade needs C\\+\\+17"
       AND out MATCHES "fatal error: .?fixshade: stopped after the #error above")
      math(EXPR refusing "${refusing} + 1")
    else()
      list(SUBLIST errors 0 3 errors)
      string(REPLACE ";" "\n      " shown "${errors}")
      list(APPEND offenders "${h} (-std=gnu++14: ${n} errors, not the one #error, the first):\n      ${shown}")
    endif()
  endif()
  execute_process(COMMAND ${CXX} -std=gnu++17 -fsyntax-only -Wall -Wextra -I${INCLUDE} ${WORK}/${id}.cpp
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc STREQUAL "0" OR NOT out STREQUAL "")
    list(APPEND offenders "${h} (-std=gnu++17: does not compile cleanly):\n${out}")
  endif()
endforeach()
if(offenders)
  string(REPLACE ";" "\n  " shown "${offenders}")
  message(FATAL_ERROR "requirements:\n  ${shown}")
endif()
list(LENGTH headers total)
message("requirements: ${refusing} of ${total} public headers refuse C++14 with fixshade's one #error, the rest compile in C++14; all compile in C++17")
