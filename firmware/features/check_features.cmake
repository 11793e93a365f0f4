# SPDX-License-Identifier: MIT
# What compiling features out removes from an ELF: cmake -DCHECK=<check> -DNM=… -DSIZE=…
#   -DELF=<restricted.elf> -DFULL_ELF=<full.elf> -P check_features.cmake
# ELF was linked against a library built with FIXSHADE_FEATURES=gouraud_shading alone, FULL_ELF
# is the same program linked against the full library. Checks (each fails with the message
# "features: <check> fails: …", which the canary tests, run on the full ELF, look for):
#   no_pow_tables         no symbol of pow_detail's tables kG and kE (the specular and spot
#                         exponent's pow; pow.hpp)
#   no_other_modes        no lighting or span pass of the flat or Phong mode (raster.cpp
#                         compiles one per compiled mode), and the Gouraud lighting is there
#                         (else the check would see nothing)
#   no_positional_lights  no attenuation code (lighting_detail::attenuation), which point and
#                         spot lights with attenuation need
#   no_area_shadow        no area-light or shadow-map code (lighting_detail::area_terms, the
#                         polygon irradiance, lighting_detail::shadow_visibility): their flash
#                         comes only with the features area_light and shadow compiled in
#   no_diagnostics        no triangle trace or coverage counting (raster.cpp's trace and
#                         count_coverage, kept out of line so that they have symbols)
#   smaller               ELF's flash (text + data) is smaller than FULL_ELF's
cmake_minimum_required(VERSION 3.20)
function(symbols elf out)
  execute_process(COMMAND ${NM} -C ${elf} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "${NM} ${elf} failed")
  endif()
  set(${out} "${syms}" PARENT_SCOPE)
endfunction()
function(flash elf out)
  execute_process(COMMAND ${SIZE} ${elf} OUTPUT_VARIABLE o RESULT_VARIABLE rc)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "${SIZE} ${elf} failed")
  endif()
  if(NOT o MATCHES "\n *([0-9]+)[ \t]+([0-9]+)")
    message(FATAL_ERROR "cannot read ${SIZE}'s output for ${elf}:\n${o}")
  endif()
  math(EXPR v "${CMAKE_MATCH_1} + ${CMAKE_MATCH_2}")
  set(${out} ${v} PARENT_SCOPE)
endfunction()
# fail_if_found(SYMS REGEX WHAT): the check's failure, naming every line of nm's output that
# matches REGEX (which must match up to the line's end: CMake's $ is the end of the input).
function(fail_if_found syms regex what)
  string(REGEX MATCHALL "[^\n]*${regex}\n" hits "${syms}")
  if(hits)
    list(JOIN hits "  " hits)
    message(FATAL_ERROR "features: ${CHECK} fails: ${what} in ${ELF}:\n  ${hits}")
  endif()
endfunction()

if(CHECK STREQUAL "smaller")
  flash(${ELF} restricted)
  flash(${FULL_ELF} full)
  message("flash (text + data): ${restricted} B (${ELF}), ${full} B (${FULL_ELF})")
  if(NOT restricted LESS full)
    message(FATAL_ERROR "features: smaller fails: ${ELF} (${restricted} B) is not smaller than ${FULL_ELF} (${full} B)")
  endif()
  return()
endif()

symbols(${ELF} syms)
if(CHECK STREQUAL "no_pow_tables")
  fail_if_found("${syms}" " fixshade::pow_detail::k[GE]" "pow tables")
  message("no pow table (fixshade::pow_detail::kG, kE) in ${ELF}")
elseif(CHECK STREQUAL "no_other_modes")
  # raster.cpp: each mode's lighting of a source triangle (light_flat, light_gouraud, light_phong)
  # and the span passes only Phong draws (draw_untextured<true>, walk_textured_phong).
  if(NOT syms MATCHES "light_gouraud\\(")
    message(FATAL_ERROR "no Gouraud pipeline (light_gouraud) in ${ELF}: the check sees nothing")
  endif()
  fail_if_found("${syms}"
                "(light_flat|flat_rgb|light_phong|walk_textured_phong|draw_untextured<true>)\\([^\n]*"
                "flat or Phong pipelines")
  message("only the Gouraud pipeline in ${ELF}")
elseif(CHECK STREQUAL "no_positional_lights")
  fail_if_found("${syms}" "fixshade::lighting_detail::attenuation\\([^\n]*" "attenuation code")
  message("no attenuation code in ${ELF}")
elseif(CHECK STREQUAL "no_area_shadow")
  fail_if_found("${syms}"
                "fixshade::(lighting_detail::area_terms|internal::polygon_irradiance|lighting_detail::shadow_visibility)\\([^\n]*"
                "area-light or shadow code")
  message("no area-light or shadow code in ${ELF}")
elseif(CHECK STREQUAL "no_diagnostics")
  fail_if_found("${syms}" "fixshade::internal::\\(anonymous namespace\\)::(trace|count_coverage)\\([^\n]*"
                "diagnostics code")
  message("no diagnostics code (trace, count_coverage) in ${ELF}")
else()
  message(FATAL_ERROR "unknown CHECK '${CHECK}'")
endif()
