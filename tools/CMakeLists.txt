# SPDX-License-Identifier: MIT
# Host tools: the instruction-count benchmark driver.
add_executable(fixshade_bench bench_frame.cpp)
target_link_libraries(fixshade_bench PRIVATE fixshade_host fixshade_warnings)
add_subdirectory(scene2header)
add_subdirectory(sweep_driver)
# The double reference alone, for callgrind (docs/features.md "Host side").
add_executable(fixshade_ref_bench ref_bench.cpp)
target_link_libraries(fixshade_ref_bench PRIVATE fixshade_host fixshade_warnings)
# Against Mesa's OpenGL (only when OSMesa is found).
add_subdirectory(gl_conformance)
