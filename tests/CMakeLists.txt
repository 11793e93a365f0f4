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

# Every C++ source follows the root .clang-format (clang-format 14, Debian's clang-format).
find_program(FIXSHADE_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(FIXSHADE_CLANG_FORMAT)
  add_test(NAME format.clang_format
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${FIXSHADE_CLANG_FORMAT} -DROOT=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
endif()

# Packaging and hygiene: what a user of the library or of the repository meets first.
add_test(NAME packaging.requirements
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DINCLUDE=${PROJECT_SOURCE_DIR}/lib/include
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/requirements -P ${CMAKE_CURRENT_SOURCE_DIR}/check_requirements.cmake)
add_test(NAME packaging.manifests
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
                 -P ${PROJECT_SOURCE_DIR}/firmware/cmake/check_manifests.cmake)
