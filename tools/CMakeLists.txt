# Host tools: the instruction-count benchmark driver.
add_executable(fixshade_bench bench_frame.cpp)
target_link_libraries(fixshade_bench PRIVATE fixshade_host fixshade_warnings)
add_subdirectory(scene2header)
add_subdirectory(sweep_driver)
