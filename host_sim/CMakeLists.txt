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
# libtinyobjloader-dev): tinyobj.cpp defines TINYOBJLOADER_IMPLEMENTATION, so the parser is
# compiled with our flags and sanitizers rather than taken from the shared library, and with
# -fwrapv: its exponent parsing overflows an int for exponents of 2^31 and more, which then
# wraps instead of being undefined (tinyobj.cpp).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/tinyobj.cpp PROPERTIES COMPILE_OPTIONS -fwrapv)
target_link_libraries(fixshade_host PUBLIC fixshade nlohmann_json::nlohmann_json
                      PRIVATE fixshade_warnings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_executable(fixshade_sim main.cpp)
  target_link_libraries(fixshade_sim PRIVATE fixshade_host fixshade_warnings)
  target_compile_definitions(fixshade_sim PRIVATE FIXSHADE_VERSION="${PROJECT_VERSION}")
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

  # The command line as a user meets it, checked by cli_expect.cmake (exit status, output,
  # report keys). sim_expect(NAME ARGS... [EXPECT_RC n] [EXPECT re] [REJECT re] [JSON file keys
  # equal]) runs fixshade_sim with ARGS ("|"-separated for the script).
  set(sim_out ${CMAKE_CURRENT_BINARY_DIR}/sim-cli)
  set(scenes ${PROJECT_SOURCE_DIR}/scenes)
  function(sim_expect name)
    cmake_parse_arguments(E "" "EXPECT_RC;EXPECT;REJECT;JSON_FILE;JSON_KEYS;JSON_EQUAL" "ARGS" ${ARGN})
    list(JOIN E_ARGS "|" args)
    set(defs -DCOMMAND=$<TARGET_FILE:fixshade_sim>|${args})
    foreach(v EXPECT_RC EXPECT REJECT JSON_FILE JSON_KEYS JSON_EQUAL)
      if(DEFINED E_${v})
        list(APPEND defs "-D${v}=${E_${v}}")
      endif()
    endforeach()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_expect.cmake)
  endfunction()
  sim_expect(sim.version_is_the_project_version ARGS --version EXPECT_RC 0
             EXPECT "^fixshade_sim \\(fixshade ${PROJECT_VERSION}\\)\n$")
  sim_expect(sim.an_obj_file_renders_as_a_framed_scene
             ARGS --check --no-images --out ${sim_out}/obj ${scenes}/vase.obj EXPECT_RC 0 EXPECT "\nvase +gouraud .* ok\n")
  sim_expect(sim.two_scenes_with_one_stem_are_refused
             ARGS --no-images --out ${sim_out}/stem ${PROJECT_SOURCE_DIR}/tests/data/stem/one/cube.json
                  ${PROJECT_SOURCE_DIR}/tests/data/stem/two/cube.json
             EXPECT_RC 1 EXPECT "same file stem 'cube'" REJECT "\ncube +gouraud")
  sim_expect(sim.report_has_the_version_and_the_run_time
             ARGS --no-images --out ${sim_out}/report --report ${sim_out}/report/all.json ${scenes}/benchmark.json
             EXPECT_RC 0 JSON_FILE ${sim_out}/report/benchmark.json JSON_KEYS "run.seconds|run.date"
             JSON_EQUAL "fixshade_version=${PROJECT_VERSION}")
  sim_expect(sim.report_set_has_the_version_and_the_run_time
             ARGS --no-images --out ${sim_out}/report2 --report ${sim_out}/report2/all.json ${scenes}/benchmark.json
             EXPECT_RC 0 JSON_FILE ${sim_out}/report2/all.json JSON_KEYS "seconds|date|runs.0.run.seconds"
             JSON_EQUAL "fixshade_version=${PROJECT_VERSION}")
  sim_expect(sim.over_the_work_budget_names_the_option
             ARGS --no-images --max-fragments 1000 --out ${sim_out}/budget ${scenes}/benchmark.json
             EXPECT_RC 2 EXPECT "work budget of 1000 \\(raise it with --max-fragments N\\)" REJECT "\nbenchmark +gouraud")
  sim_expect(sim.progress_goes_to_stderr
             ARGS --progress --no-images --out ${sim_out}/progress ${scenes}/benchmark.json
             EXPECT_RC 0 EXPECT "fixshade_sim: \\[1/1\\] benchmark gouraud: 1 draws, 960 triangles")
  sim_expect(sim.quiet_prints_no_progress
             ARGS --quiet --progress --no-images --out ${sim_out}/quiet ${scenes}/benchmark.json
             EXPECT_RC 0 REJECT ".")
endif()
