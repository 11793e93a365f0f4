# SPDX-License-Identifier: MIT
# The cycle estimate's host parts, built with the host compiler by firmware/host (the same
# build that makes the reference outputs): the Thumb decoder, the QEMU plugin that counts
# executed instructions by class (libfixshade_cycles.so, loaded by qemu-system-arm -plugin) and
# the decoder's test. tools/cycle-estimate runs the plugin; the firmware builds' ctest runs the
# tests (firmware/CMakeLists.txt, <target>.cycles.*).
add_library(fixshade_thumb_decode STATIC thumb_decode.cpp)
set_target_properties(fixshade_thumb_decode PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)
target_include_directories(fixshade_thumb_decode PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fixshade_thumb_decode PRIVATE fixshade_warnings)

# The plugin exports only qemu_plugin_install and qemu_plugin_version; the qemu_plugin_*
# functions it calls are resolved against the qemu-system-arm that loads it.
add_library(fixshade_cycles MODULE cycle_plugin.cpp)
set_target_properties(fixshade_cycles PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                                 PREFIX lib)
target_link_libraries(fixshade_cycles PRIVATE fixshade_thumb_decode fixshade_warnings)

add_executable(test_thumb_decode test_thumb_decode.cpp)
target_link_libraries(test_thumb_decode PRIVATE fixshade_thumb_decode fixshade_warnings)
