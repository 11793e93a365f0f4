# SPDX-License-Identifier: MIT
# The Arduino release artefact, built and checked as a user would install it:
#   cmake -DSOURCE_DIR=<fixshade> -DWORK=<dir> -DCXX=<arm-none-eabi-g++> "-DFLAGS=<cpu flags>"
#         -DARDUINO_BUILDER=<Debian's arduino-builder> -P arduino_layout_test.cmake
# 1. firmware/tools/arduino-layout makes fixshade-VERSION.zip; it is unpacked into a libraries
#    folder and must hold library.properties, LICENSE and src/fixshade.h under fixshade/;
# 2. every src/*.cpp of the unpacked library and a sketch that includes <fixshade.h> compile for
#    the Cortex-M target with only src/ on the include path (warnings as errors; -O0: the layout
#    is what is tested, the optimised build is the other tests' job);
# 3. Debian's arduino-builder builds that sketch for an Arduino Uno (arduino-core-avr: AVR, 16-bit
#    int, avr-gcc in C++11 mode). It must fail with fixshade's own #error naming both missing
#    requirements (C++17, a 32-bit target) and with no other error.
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/libraries" "${WORK}/sketch/probe" "${WORK}/avr-build")
execute_process(COMMAND ${SOURCE_DIR}/firmware/tools/arduino-layout ${WORK}/staging RESULT_VARIABLE rc
                OUTPUT_VARIABLE zip OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc STREQUAL "0" OR NOT EXISTS "${zip}")
  message(FATAL_ERROR "arduino-layout failed or made no zip (${zip})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E tar xf ${zip} WORKING_DIRECTORY ${WORK}/libraries RESULT_VARIABLE rc)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "Arduino zip ${zip} does not unpack")
endif()
set(lib ${WORK}/libraries/fixshade)
foreach(f library.properties LICENSE src/fixshade.h src/fixshade/requirements.hpp)
  if(NOT EXISTS ${lib}/${f})
    message(FATAL_ERROR "Arduino zip: no fixshade/${f}")
  endif()
endforeach()

set(sketch ${WORK}/sketch/probe/probe.ino)
file(WRITE ${sketch} "#include <fixshade.h>\nint sketch_uses_fixshade() { fixshade::Mat4 m = fixshade::Mat4::identity(); return m.m[0][0].raw(); }\nvoid setup() {}\nvoid loop() {}\n")
configure_file(${sketch} ${WORK}/sketch.cpp COPYONLY)
file(GLOB sources ${lib}/src/*.cpp)
separate_arguments(flags UNIX_COMMAND "${FLAGS}")
foreach(src ${sources} ${WORK}/sketch.cpp)
  get_filename_component(name ${src} NAME_WE)
  execute_process(COMMAND ${CXX} ${flags} -std=gnu++17 -O0 -fno-exceptions -fno-rtti -Wall -Wextra -Werror
                          -I${lib}/src -c ${src} -o ${WORK}/${name}.o
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "Arduino zip: ${src} does not compile:\n${out}")
  endif()
endforeach()
list(LENGTH sources n)
message("Arduino zip ${zip}: ${n} library sources and a sketch including <fixshade.h> compile for Cortex-M")

# Debian's layout: the builder and avr-gcc in bin/, the AVR core in share/arduino/hardware, the
# builder's own platform additions (ctags) in share/arduino-builder.
get_filename_component(bin "${ARDUINO_BUILDER}" DIRECTORY)
get_filename_component(share "${bin}/../share" ABSOLUTE)
if(NOT EXISTS "${ARDUINO_BUILDER}" OR NOT IS_DIRECTORY "${share}/arduino/hardware/arduino/avr")
  message(FATAL_ERROR "the AVR check needs Debian's arduino-builder and arduino-core-avr (tools/firmware-test installs them)")
endif()
execute_process(COMMAND ${ARDUINO_BUILDER} -compile -hardware ${share}/arduino/hardware -hardware ${share}/arduino-builder
                        -tools ${bin} -libraries ${WORK}/libraries -fqbn arduino:avr:uno
                        -build-path ${WORK}/avr-build ${sketch}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
# Diagnostics only (the compiler also echoes the source line of each); ";" would split the list.
string(REPLACE ";" "," out "${out}")
string(REGEX MATCHALL "[^\n]*: (fatal )?error: [^\n]*" errors "${out}")
set(unexpected "")
foreach(e IN LISTS errors)
  if(NOT e MATCHES "requirements.hpp:[0-9]+:[0-9]+: (error: #error \"fixshade needs (C\\+\\+17,|a 32-bit target:)|fatal error: fixshade: stopped after the #error above)")
    list(APPEND unexpected "${e}")
  endif()
endforeach()
if(rc STREQUAL "0" OR unexpected OR NOT out MATCHES "fixshade needs C\\+\\+17" OR NOT out MATCHES "fixshade needs a 32-bit target")
  message(FATAL_ERROR "arduino-builder for arduino:avr:uno: expected fixshade's two #errors (C++17, 32-bit) and nothing else; got (exit ${rc}):\n${out}")
endif()
message("arduino-builder, arduino:avr:uno: refused with fixshade's #error for C++17 and for a 32-bit target, no other error")
