# SPDX-License-Identifier: MIT
# The library: C++17, no heap, no float, no exceptions or RTTI. Consumers link
# fixshade::fixshade (add_subdirectory or find_package after cmake --install).
file(GLOB fixshade_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fixshade STATIC ${fixshade_sources})
add_library(fixshade::fixshade ALIAS fixshade)
target_include_directories(fixshade PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:include>)
target_compile_features(fixshade PUBLIC cxx_std_17)
target_compile_options(fixshade PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(fixshade PRIVATE $<BUILD_INTERFACE:fixshade_warnings>)

# Whole-build choices (lib/include/fixshade/config.hpp documents both).
set(FIXSHADE_PRECISION "" CACHE STRING
    "Precision configuration type (precision.hpp), derived from fixshade::precision::Default; empty: Default")
set(FIXSHADE_PRECISION_HEADER "" CACHE FILEPATH "Header that defines the FIXSHADE_PRECISION type (if not the library's)")
if(FIXSHADE_PRECISION)
  # PUBLIC: every translation unit that includes fixshade headers must see the same type.
  target_compile_definitions(fixshade PUBLIC "FIXSHADE_PRECISION=${FIXSHADE_PRECISION}")
endif()
if(FIXSHADE_PRECISION_HEADER)
  target_compile_definitions(fixshade PUBLIC "FIXSHADE_PRECISION_HEADER=\"${FIXSHADE_PRECISION_HEADER}\"")
endif()
set(FIXSHADE_FEATURES "" CACHE STRING
    "Features to compile (features.hpp names without the k, e.g. gouraud_shading;specular); empty: all")
if(FIXSHADE_FEATURES)
  set(fixshade_feature_names flat_shading gouraud_shading phong_shading no_depth_test dither specular
      phong_specular local_viewer point_light spot_light attenuation texture texture_bilinear texture_formats mipmap
      area_light shadow diagnostics)
  set(fixshade_feature_expr "")
  foreach(f ${FIXSHADE_FEATURES})
    list(FIND fixshade_feature_names ${f} fixshade_feature_index)
    if(fixshade_feature_index LESS 0)
      message(FATAL_ERROR "FIXSHADE_FEATURES: unknown feature '${f}' (known: ${fixshade_feature_names})")
    endif()
    string(REPLACE "_" ";" fixshade_words ${f})
    set(fixshade_camel "")
    foreach(w ${fixshade_words})
      string(SUBSTRING ${w} 0 1 w0)
      string(TOUPPER ${w0} w0)
      string(SUBSTRING ${w} 1 -1 w1)
      string(APPEND fixshade_camel "${w0}${w1}")
    endforeach()
    if(fixshade_feature_expr)
      string(APPEND fixshade_feature_expr "|")
    endif()
    string(APPEND fixshade_feature_expr "::fixshade::feature::k${fixshade_camel}")
  endforeach()
  # PUBLIC: the feature set is part of every translation unit that includes fixshade headers.
  target_compile_definitions(fixshade PUBLIC "FIXSHADE_FEATURES=(${fixshade_feature_expr})")
endif()

# Install and export (cmake --install): headers, the archive, the licence, and a package config
# so that find_package(fixshade) gives the imported target fixshade::fixshade. Its version file
# accepts requests for the same major.minor (0.x releases may change the API) and refuses a
# project that builds for another architecture, FPU or float ABI than this archive
# (cmake/fixshadeConfigVersion.cmake.in).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/fixshadeTarget.cmake)
# The licence travels with the archive: the file, and the imported target's SPDX_LICENSE.
set_target_properties(fixshade PROPERTIES SPDX_LICENSE MIT EXPORT_PROPERTIES SPDX_LICENSE)
set(fixshade_doc_dir ${CMAKE_INSTALL_DATAROOTDIR}/doc/fixshade)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/../LICENSE DESTINATION ${fixshade_doc_dir})
install(TARGETS fixshade EXPORT fixshadeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION include)
install(DIRECTORY include/fixshade DESTINATION include)
set(fixshade_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/fixshade)
install(EXPORT fixshadeTargets NAMESPACE fixshade:: DESTINATION ${fixshade_cmake_dir})
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/fixshadeConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/fixshadeConfig.cmake
                              INSTALL_DESTINATION ${fixshade_cmake_dir} PATH_VARS fixshade_doc_dir)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fixshadeVersionRule.cmake
                                 VERSION ${fixshade_VERSION} COMPATIBILITY SameMinorVersion)
fixshade_target_description(fixshade_target)
message(STATUS "fixshade: the package is built for ${fixshade_target}")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/fixshadeConfigVersion.cmake.in
               ${CMAKE_CURRENT_BINARY_DIR}/fixshadeConfigVersion.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fixshadeConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/fixshadeConfigVersion.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/fixshadeVersionRule.cmake
              ${CMAKE_CURRENT_SOURCE_DIR}/../cmake/fixshadeTarget.cmake
        DESTINATION ${fixshade_cmake_dir})
