# SPDX-License-Identifier: MIT
# One doctest executable per module: tests/test_<module>.cpp. Each is a ctest test.
find_package(doctest REQUIRED)

add_library(fixshade_test_main OBJECT test_main.cpp)
target_link_libraries(fixshade_test_main PUBLIC doctest::doctest)

file(GLOB fixshade_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM fixshade_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp)
foreach(src ${fixshade_test_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fixshade fixshade_test_main fixshade_warnings
                        $<TARGET_NAME_IF_EXISTS:fixshade_host>)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
endforeach()
# On x86 the library's packed Gouraud spans are SSE2 blocks; test_raster.portable runs the
# raster tests against the portable C loop, raster.cpp compiled with FIXSHADE_NO_SIMD and linked
# ahead of the library (whose raster.o is then never pulled in).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i[3-6]86")
  add_library(fixshade_raster_portable OBJECT ${PROJECT_SOURCE_DIR}/lib/src/raster.cpp)
  target_compile_definitions(fixshade_raster_portable PRIVATE FIXSHADE_NO_SIMD)
  target_compile_options(fixshade_raster_portable PRIVATE -fno-exceptions -fno-rtti)
  target_link_libraries(fixshade_raster_portable PRIVATE fixshade fixshade_warnings)
  add_executable(test_raster_portable test_raster.cpp $<TARGET_OBJECTS:fixshade_raster_portable>)
  target_link_libraries(test_raster_portable PRIVATE fixshade fixshade_test_main fixshade_warnings)
  target_include_directories(test_raster_portable PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME test_raster.portable COMMAND test_raster_portable)
endif()
# The area-light scenes against the ideal reference (skipped in test_scenes' default run).
add_test(NAME test_scenes.model_error COMMAND test_scenes --no-skip
         "--test-case=scenes: the area-light scenes' model error against the ideal reference")
set_tests_properties(test_scenes.model_error PROPERTIES LABELS slow)

# Every C++ source follows the root .clang-format (clang-format 14, Debian's clang-format).
find_program(FIXSHADE_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(FIXSHADE_CLANG_FORMAT)
  add_test(NAME format.clang_format
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${FIXSHADE_CLANG_FORMAT} -DROOT=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
endif()

# Packaging and hygiene: what a user of the library or of the repository meets first. They
# do not depend on the build's flags, so a sanitizer build does not run them again.
if(FIXSHADE_SANITIZE)
  return()
endif()
add_test(NAME packaging.requirements
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DINCLUDE=${PROJECT_SOURCE_DIR}/lib/include
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/requirements -P ${CMAKE_CURRENT_SOURCE_DIR}/check_requirements.cmake)
add_test(NAME packaging.manifests
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
                 -P ${PROJECT_SOURCE_DIR}/firmware/cmake/check_manifests.cmake)

# Every tool answers --help (and refuses an unknown option): each script under tools/ and
# firmware/tools/ (a file starting with #!), and the programs built from tools/ and host_sim/.
file(GLOB fixshade_tool_candidates ${PROJECT_SOURCE_DIR}/tools/* ${PROJECT_SOURCE_DIR}/firmware/tools/*)
set(fixshade_tools "")
foreach(f ${fixshade_tool_candidates})
  if(NOT IS_DIRECTORY ${f})
    file(STRINGS ${f} first LIMIT_COUNT 1)
    if(first MATCHES "^#!")
      list(APPEND fixshade_tools ${f})
    endif()
  endif()
endforeach()
foreach(tool ${fixshade_tools})
  file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR} ${tool})
  add_test(NAME help.${name} COMMAND ${CMAKE_COMMAND} -DTOOL=${tool} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_tool_help.cmake)
endforeach()
foreach(program scene2header fixshade_sim)
  add_test(NAME help.${program} COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:${program}>
                                        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_tool_help.cmake)
endforeach()

# The repository stands alone: no reference into the issue tracker, course material or the
# workplace's shared folder, no Markdown link that leaves the repository or goes nowhere.
add_test(NAME packaging.references COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                                           -P ${CMAKE_CURRENT_SOURCE_DIR}/check_references.cmake)
