# SPDX-License-Identifier: MIT
# The bundled scenes (scenes/*.json) as firmware programs, included by programs.cmake in both
# the host reference build (firmware/host) and each firmware build (firmware/).
#
# The host build compiles host_sim and tools/scene2header and generates, per scene <id>,
#   scenes/scene_<id>.hpp                      the scene as constexpr data (flash)
#   scenes/ref_<id>/{flat,gouraud,phong}.rgb565 host_sim's library frame of the scene file
# then builds programs/scene.cpp with the header as host_scene_<id> (its output frames are
# the firmware's reference) and checks at build time that those frames equal host_sim's:
# the header carries the scene exactly. A firmware build includes the headers from
# FIXSHADE_FW_HOST_DIR/scenes (so the host build comes first, as tools/firmware-test does) and
# adds the test <target>.scene_<id>: the three frames must equal the host's byte for byte.
set(fw_root ${CMAKE_CURRENT_LIST_DIR}/../..)
file(GLOB fw_scene_files CONFIGURE_DEPENDS ${fw_root}/scenes/*.json)
file(GLOB fw_scene_assets CONFIGURE_DEPENDS ${fw_root}/scenes/*.obj ${fw_root}/scenes/*.mtl
     ${fw_root}/scenes/*.png)
set(fw_scene_modes flat gouraud phong)
set(fw_scene_frames flat.rgb565 gouraud.rgb565 phong.rgb565)

if(NOT CMAKE_CROSSCOMPILING)
  if(NOT TARGET scene2header)
    add_subdirectory(${fw_root}/host_sim ${CMAKE_BINARY_DIR}/host_sim EXCLUDE_FROM_ALL)
    add_subdirectory(${fw_root}/tools/scene2header ${CMAKE_BINARY_DIR}/scene2header EXCLUDE_FROM_ALL)
    # Only the loader runs here, on small files: compiled unoptimised and without debug
    # information it builds in about a third of the time (the library, which renders the
    # reference frames, keeps the build's flags; the loader's double arithmetic is IEEE either way).
    target_compile_options(fixshade_host PRIVATE -O0 -g0)
    target_compile_options(scene2header PRIVATE -O0 -g0)
  endif()
  set(fw_scene_dir ${CMAKE_BINARY_DIR}/scenes)
  file(MAKE_DIRECTORY ${fw_scene_dir})
else()
  set(fw_scene_dir ${FIXSHADE_FW_HOST_DIR}/scenes)
endif()

set(fw_scene_ids "")
foreach(json ${fw_scene_files})
  get_filename_component(stem ${json} NAME_WE)
  string(MAKE_C_IDENTIFIER ${stem} id)
  list(APPEND fw_scene_ids ${id})
  set(prog scene_${id})
  fw_program(${prog} SOURCES scene.cpp OUTPUTS ${fw_scene_frames} DEFINITIONS FW_SCENE=${prog})
  if(NOT CMAKE_CROSSCOMPILING)
    set(hdr ${fw_scene_dir}/${prog}.hpp)
    set(ref ${fw_scene_dir}/ref_${id})
    set(cmds COMMAND scene2header --namespace ${prog} ${json} ${hdr})
    set(refs "")
    foreach(mode ${fw_scene_modes})
      list(APPEND cmds COMMAND scene2header --shading ${mode} --frame ${ref}/${mode}.rgb565 ${json})
      list(APPEND refs ${ref}/${mode}.rgb565)
    endforeach()
    add_custom_command(OUTPUT ${hdr} ${refs}
                       COMMAND ${CMAKE_COMMAND} -E make_directory ${ref} ${cmds}
                       DEPENDS scene2header ${json} ${fw_scene_assets}
                       COMMENT "scene2header ${stem}.json: header and host_sim's frames")
    target_sources(host_${prog} PRIVATE ${hdr})
    target_include_directories(host_${prog} PRIVATE ${fw_scene_dir})
    # The host program's frames from the header must equal host_sim's frames of the file.
    set(checks "")
    foreach(f ${fw_scene_frames})
      list(APPEND checks COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_BINARY_DIR}/out/${prog}/${f} ${ref}/${f})
    endforeach()
    add_custom_command(OUTPUT ${ref}/header_matches.stamp ${checks}
                       COMMAND ${CMAKE_COMMAND} -E touch ${ref}/header_matches.stamp
                       DEPENDS ref_${prog} ${CMAKE_BINARY_DIR}/out/${prog}/flat.rgb565 ${refs}
                       COMMENT "${stem}: frames rendered from scene_${id}.hpp equal host_sim's render of ${stem}.json")
    add_custom_target(check_${prog} ALL DEPENDS ${ref}/header_matches.stamp)
  elseif(TARGET ${prog})  # built when this core runs on the scene programs' board
    target_include_directories(${prog} PRIVATE ${fw_scene_dir})
  endif()
endforeach()
set(FIXSHADE_FW_SCENES ${fw_scene_ids} CACHE INTERNAL "The bundled scenes' program ids (scene_<id>)")
