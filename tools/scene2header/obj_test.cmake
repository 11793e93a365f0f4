# SPDX-License-Identifier: MIT
# cmake -DTOOL=scene2header -DRENDER=scene2header_obj_render -DINPUT=x.obj -DWORK=dir -P obj_test.cmake
# RENDER (firmware/programs/scene.cpp with the header of INPUT) writes flat/gouraud/phong.rgb565;
# each must equal `scene2header --shading MODE --frame` of INPUT (host_sim's render_fixed).
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${RENDER}" WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "${RENDER} exited with ${rc}")
endif()
foreach(mode flat gouraud phong)
  execute_process(COMMAND "${TOOL}" --size 160x120 --shading ${mode} --frame "${WORK}/ref_${mode}.rgb565" "${INPUT}"
                  RESULT_VARIABLE rc)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "scene2header --frame exited with ${rc}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/${mode}.rgb565" "${WORK}/ref_${mode}.rgb565"
                  RESULT_VARIABLE same)
  if(NOT same STREQUAL "0")
    message(FATAL_ERROR "${mode}: the header's frame differs from host_sim's")
  endif()
  message("${mode}: identical")
endforeach()
