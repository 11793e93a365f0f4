# SPDX-License-Identifier: MIT
# "Pay only for what you ship": cmake -DNM=… -DSIZE=… -DELF=restricted.elf
#   -DDEFAULT_ELF=default.elf -P check_sets.cmake
# ELF was linked against a library built with the diffuse-only Gouraud set alone. Fails if
# any effect-set instantiation in it (shade<M>, raster_impl<M>, Pipeline<M>::…) has the
# specular bit (effect::kSpecular = 4) or is the general path (effect::kGeneral = 32768), if it
# holds none at all (the check would be vacuous), or if its text + data is not smaller than
# DEFAULT_ELF's (the same program linked against the default table).
cmake_minimum_required(VERSION 3.20)
execute_process(COMMAND ${NM} -C ${ELF} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "${NM} ${ELF} failed")
endif()
string(REGEX MATCHALL "fixshade::[A-Za-z_:]*(shade|raster_impl|Pipeline)<[0-9]+u?l?>" insts "${syms}")
list(REMOVE_DUPLICATES insts)
list(LENGTH insts n)
if(n EQUAL 0)
  message(FATAL_ERROR "no effect-set instantiation found in ${ELF}: the check sees nothing")
endif()
set(bad "")
foreach(s IN LISTS insts)
  string(REGEX REPLACE ".*<([0-9]+)u?l?>" "\\1" mask "${s}")
  math(EXPR spec "${mask} & 4")
  math(EXPR gen "${mask} & 32768")
  if(NOT spec EQUAL 0 OR NOT gen EQUAL 0)
    list(APPEND bad "${s}")
  endif()
  message("instantiation: ${s}")
endforeach()
if(bad)
  message(FATAL_ERROR "specular or general-path code in ${ELF}:\n${bad}")
endif()

function(text_data elf out)
  execute_process(COMMAND ${SIZE} ${elf} OUTPUT_VARIABLE o RESULT_VARIABLE rc)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "${SIZE} ${elf} failed")
  endif()
  string(REGEX MATCH "\n *([0-9]+)[ \t]+([0-9]+)" m "${o}")
  math(EXPR v "${CMAKE_MATCH_1} + ${CMAKE_MATCH_2}")
  set(${out} ${v} PARENT_SCOPE)
endfunction()
text_data(${ELF} restricted)
text_data(${DEFAULT_ELF} full)
message("flash (text + data): ${restricted} B restricted, ${full} B with the default table")
if(NOT restricted LESS full)
  message(FATAL_ERROR "the restricted ELF (${restricted} B) is not smaller than the default one (${full} B)")
endif()
