# SPDX-License-Identifier: MIT
# The Arduino layout compiles as the Arduino IDE would build it: cmake -DSOURCE_DIR=<fixshade>
#   -DWORK=<dir> -DCXX=<arm-none-eabi-g++> "-DFLAGS=<cpu flags>" -P arduino_layout_test.cmake
# Runs firmware/tools/arduino-layout, then compiles every src/*.cpp and a sketch that includes
# <fixshade.h> with only src/ on the include path (warnings as errors; -O0: the layout is what
# is tested, the optimised build is the other tests' job).
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND ${SOURCE_DIR}/firmware/tools/arduino-layout ${WORK} RESULT_VARIABLE rc)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "arduino-layout failed")
endif()
set(lib ${WORK}/fixshade)
file(WRITE ${WORK}/sketch.cpp "#include <fixshade.h>\nint sketch_uses_fixshade() { fixshade::Mat4 m = fixshade::Mat4::identity(); return m.m[0][0].raw(); }\n")
file(GLOB sources ${lib}/src/*.cpp)
separate_arguments(flags UNIX_COMMAND "${FLAGS}")
foreach(src ${sources} ${WORK}/sketch.cpp)
  get_filename_component(name ${src} NAME_WE)
  execute_process(COMMAND ${CXX} ${flags} -std=gnu++17 -O0 -fno-exceptions -fno-rtti -Wall -Wextra -Werror
                          -I${lib}/src -c ${src} -o ${WORK}/${name}.o
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "Arduino layout: ${src} does not compile:\n${out}")
  endif()
endforeach()
list(LENGTH sources n)
message("Arduino layout: ${n} library sources and a sketch including <fixshade.h> compile")
