# scene2header: a host_sim scene or an OBJ file into a header of constexpr data for firmware
# (flash). Needs host_sim's loader (fixshade_host). firmware/programs/scenes.cmake runs it on
# every scenes/*.json in the firmware host build.
add_executable(scene2header scene2header.cpp)
target_link_libraries(scene2header PRIVATE fixshade_host fixshade_warnings)
