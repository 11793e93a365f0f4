# SPDX-License-Identifier: MIT
# The accuracy sweep's per-configuration driver (tools/sweep builds it once per
# FIXSHADE_PRECISION and runs it over the bundled scenes).
#
# FIXSHADE_SWEEP_COMMON: the libfixshade_host.a of another build (the sweep passes the
# default configuration's). Its members that include no fixshade header (scene and OBJ
# loading, images, metrics, primitives, ref_lighting — they do not depend on the precision
# configuration) are then reused, and only the precision-dependent host sources are compiled
# here, which halves the sweep's build time per configuration.
set(FIXSHADE_SWEEP_COMMON "" CACHE FILEPATH "libfixshade_host.a whose precision-independent objects the sweep driver reuses")
if(FIXSHADE_SWEEP_COMMON)
  find_package(nlohmann_json REQUIRED)
  set(hs ${PROJECT_SOURCE_DIR}/host_sim)
  add_executable(fixshade_sweep_run sweep_run.cpp ${hs}/render_host.cpp ${hs}/reference.cpp ${hs}/fixed_scene.cpp)
  target_include_directories(fixshade_sweep_run PRIVATE ${hs})
  target_link_libraries(fixshade_sweep_run PRIVATE fixshade ${FIXSHADE_SWEEP_COMMON} nlohmann_json::nlohmann_json
                        fixshade_warnings)
else()
  add_executable(fixshade_sweep_run sweep_run.cpp)
  target_link_libraries(fixshade_sweep_run PRIVATE fixshade_host fixshade_warnings)
endif()
