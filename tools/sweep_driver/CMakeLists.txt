# The accuracy sweep's per-configuration driver (tools/sweep builds it once per
# FIXSHADE_PRECISION and runs it over the bundled scenes).
add_executable(fixshade_sweep_run sweep_run.cpp)
target_link_libraries(fixshade_sweep_run PRIVATE fixshade_host fixshade_warnings)
