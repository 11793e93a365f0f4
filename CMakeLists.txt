# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.20)
project(fixshade VERSION 0.1.0 DESCRIPTION "No-heap fixed-point renderer for RGB565" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

get_directory_property(fixshade_has_parent PARENT_DIRECTORY)
if(CMAKE_CROSSCOMPILING OR fixshade_has_parent)
  set(fixshade_host_default OFF)
else()
  set(fixshade_host_default ON)
endif()
# Configured on its own without a build type (the documented `cmake -S . -B build` before
# `cmake --install`), fixshade builds optimised, not at CMake's empty default (no -O at all:
# about 1.6 times the code). A parent project's choice, or an explicit one, is left alone.
get_property(fixshade_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(NOT fixshade_has_parent AND NOT fixshade_multi_config AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type: Release (default), RelWithDebInfo, MinSizeRel or Debug" FORCE)
endif()
option(FIXSHADE_BUILD_HOST "Build the host simulator, tests and tools" ${fixshade_host_default})
option(FIXSHADE_WERROR "Treat warnings as errors" OFF)
set(FIXSHADE_SANITIZE "" CACHE STRING "Sanitizers for host builds, e.g. address,undefined")

# Warnings for fixshade's own targets (not forced on consumers).
add_library(fixshade_warnings INTERFACE)
target_compile_options(fixshade_warnings INTERFACE -Wall -Wextra -Wconversion -Wshadow
                       $<$<BOOL:${FIXSHADE_WERROR}>:-Werror>)

if(FIXSHADE_SANITIZE)
  add_compile_options(-fsanitize=${FIXSHADE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${FIXSHADE_SANITIZE})
endif()

add_subdirectory(lib)

if(FIXSHADE_BUILD_HOST)
  enable_testing()
  add_subdirectory(host_sim)
  add_subdirectory(tests)
  add_subdirectory(examples)
  option(FIXSHADE_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only; see tools/fuzz)" OFF)
  if(FIXSHADE_FUZZ AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_subdirectory(fuzz)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
    add_subdirectory(tools)
  endif()
endif()
