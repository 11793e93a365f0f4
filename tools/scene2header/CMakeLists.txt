# SPDX-License-Identifier: MIT
# scene2header: a host_sim scene or an OBJ file into a header of constexpr data for firmware
# (flash). Needs host_sim's loader (fixshade_host). firmware/programs/scenes.cmake runs it on
# every scenes/*.json in the firmware host build.
add_executable(scene2header scene2header.cpp)
target_link_libraries(scene2header PRIVATE fixshade_host fixshade_warnings)

# The OBJ path end to end: a header from scenes/vase.obj (normals estimated), rendered by the
# firmware scene program built for the host, must give host_sim's frames of the same OBJ
# scene in all three modes. (The scene files' path is checked by the firmware host build.)
set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
add_custom_command(OUTPUT ${gen}/scene_vase_obj.hpp
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
                   COMMAND scene2header --size 160x120 --namespace scene_vase_obj ${root}/scenes/vase.obj ${gen}/scene_vase_obj.hpp
                   DEPENDS scene2header ${root}/scenes/vase.obj
                   COMMENT "scene2header scenes/vase.obj")
add_executable(scene2header_obj_render ${root}/firmware/programs/scene.cpp ${root}/firmware/runtime/host.cpp
                                       ${gen}/scene_vase_obj.hpp)
target_compile_definitions(scene2header_obj_render PRIVATE FW_SCENE=scene_vase_obj)
target_include_directories(scene2header_obj_render PRIVATE ${gen} ${root}/firmware/runtime)
target_link_libraries(scene2header_obj_render PRIVATE fixshade fixshade_warnings)
add_test(NAME scene2header.obj_header_renders_as_host_sim
         COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:scene2header> -DRENDER=$<TARGET_FILE:scene2header_obj_render>
                 -DINPUT=${root}/scenes/vase.obj -DWORK=${CMAKE_CURRENT_BINARY_DIR}/obj_test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/obj_test.cmake)
add_test(NAME scene2header.help_exits_0 COMMAND scene2header --help)
add_test(NAME scene2header.missing_input_fails COMMAND scene2header ${root}/scenes/no_such_scene.json out.hpp)
add_test(NAME scene2header.unknown_extension_fails COMMAND scene2header ${root}/scenes/make_objs.py out.hpp)
add_test(NAME scene2header.unknown_option_fails COMMAND scene2header --bogus ${root}/scenes/benchmark.json out.hpp)
add_test(NAME scene2header.nothing_to_write_fails COMMAND scene2header ${root}/scenes/benchmark.json)
set_tests_properties(scene2header.missing_input_fails scene2header.unknown_extension_fails
                     scene2header.unknown_option_fails scene2header.nothing_to_write_fails PROPERTIES WILL_FAIL TRUE)
