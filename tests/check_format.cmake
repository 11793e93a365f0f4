# SPDX-License-Identifier: MIT
# Fails when a tracked C++ source differs from what clang-format makes of it (root .clang-format).
# Usage: cmake -DCLANG_FORMAT=clang-format -DROOT=<repo> -P check_format.cmake
file(GLOB_RECURSE sources RELATIVE ${ROOT} ${ROOT}/lib/*.hpp ${ROOT}/lib/*.cpp ${ROOT}/host_sim/*.hpp
     ${ROOT}/host_sim/*.cpp ${ROOT}/tests/*.hpp ${ROOT}/tests/*.cpp ${ROOT}/tools/*.hpp ${ROOT}/tools/*.cpp
     ${ROOT}/firmware/*.hpp ${ROOT}/firmware/*.cpp ${ROOT}/fuzz/*.hpp ${ROOT}/fuzz/*.cpp ${ROOT}/examples/*.hpp
     ${ROOT}/examples/*.cpp)
list(FILTER sources EXCLUDE REGEX "(^|/)build/")
set(bad "")
foreach(f ${sources})
  execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror --style=file ${f} WORKING_DIRECTORY ${ROOT}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    list(APPEND bad ${f})
  endif()
endforeach()
if(bad)
  string(REPLACE ";" "\n  " bad "${bad}")
  message(FATAL_ERROR "not clang-formatted (run clang-format -i on them):\n  ${bad}")
endif()
list(LENGTH sources n)
message(STATUS "${n} sources clang-formatted")
