# SPDX-License-Identifier: MIT
# Host simulator: scene loading (JSON, OBJ/MTL, primitives), quantisation into the
# library's types, the double reference and the reports. Everything but main.cpp goes
# into fixshade_host, which the tests and tools link; main.cpp is the fixshade_sim CLI.
find_package(nlohmann_json REQUIRED)

file(GLOB fixshade_host_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM fixshade_host_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

add_library(fixshade_host STATIC ${fixshade_host_sources})
target_include_directories(fixshade_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# tinyobjloader is used header-only (/usr/include/tiny_obj_loader.h, Debian
# libtinyobjloader-dev): obj_load.cpp defines TINYOBJLOADER_IMPLEMENTATION, so the parser is
# compiled with our flags and sanitizers rather than taken from the shared library.
target_link_libraries(fixshade_host PUBLIC fixshade nlohmann_json::nlohmann_json
                      PRIVATE fixshade_warnings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_executable(fixshade_sim main.cpp)
  target_link_libraries(fixshade_sim PRIVATE fixshade_host fixshade_warnings)
endif()

if(TARGET fixshade_sim)
  # The CLI as a user runs it: every bundled scene in every mode within the bounds (--check
  # exits 3 otherwise), the effect lines name what the reference skipped, bad usage exits 1.
  file(GLOB fixshade_sim_scenes ${PROJECT_SOURCE_DIR}/scenes/*.json)
  add_test(NAME sim.check_all_scenes_all_modes
           COMMAND fixshade_sim --check --no-images --shading all --out ${CMAKE_CURRENT_BINARY_DIR}/sim-check
                   ${fixshade_sim_scenes})
  add_test(NAME sim.features_name_what_the_reference_skipped
           COMMAND fixshade_sim --features --no-images --out ${CMAKE_CURRENT_BINARY_DIR}/sim-features
                   ${PROJECT_SOURCE_DIR}/scenes/fx/ambient.json)
  set_tests_properties(sim.features_name_what_the_reference_skipped PROPERTIES PASS_REGULAR_EXPRESSION
                       "library: gouraud_shading\n  reference: none; normals skipped, positions skipped")
  add_test(NAME sim.unknown_option_is_a_usage_error COMMAND fixshade_sim --no-such-option x.json)
  set_tests_properties(sim.unknown_option_is_a_usage_error PROPERTIES WILL_FAIL TRUE)
endif()
