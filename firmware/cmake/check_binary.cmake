# SPDX-License-Identifier: MIT
# Static checks on the library archive and the firmware ELFs (docs/firmware.md, "The checks"):
#   cmake -DCHECK=no_heap|no_soft_float|no_vfp -DNM=… -DOBJDUMP=… -DARCHIVE=libfixshade.a
#         [-DELVES=a.elf;b.elf] -P check_binary.cmake
# no_heap        neither the archive nor any ELF references or defines malloc, calloc,
#                realloc, free, _sbrk (or their newlib _r forms) or operator new.
# no_soft_float  no soft-float helper (__aeabi_f*, __aeabi_d*, __aeabi_[u]i2f/d, __aeabi_[u]l2f/d,
#                and libgcc's generic __addsf3 … names): for the M0+ and M3 builds.
# no_vfp         no VFP/FPU instruction (mnemonics v…) in the library's code: for M4F and M7,
#                where hard-float code needs no helper symbol and nm cannot see it.
# Symbols come from `nm -C` (undefined U references and definitions alike), so a helper that
# was linked into an ELF is caught as well as one an object file asks for.
cmake_minimum_required(VERSION 3.20)
set(bad "")

function(symbols file out)
  execute_process(COMMAND ${NM} -C "${file}" OUTPUT_VARIABLE text RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "${NM} ${file} failed: ${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

function(scan file regex what)
  symbols("${file}" text)
  # A symbol line: type letter, the name, then (C++) its parameter list, to the end of the line.
  string(REGEX MATCHALL "[ \t][A-Za-z] ${regex}([^A-Za-z0-9_\n][^\n]*)?\n" hits "${text}")
  if(hits)
    string(REPLACE "\n" "" hits "${hits}")
    list(REMOVE_DUPLICATES hits)
    string(REPLACE ";" "\n   " shown "${hits}")
    set(bad "${bad}\n${file}: ${what}:\n   ${shown}" PARENT_SCOPE)
  endif()
endfunction()

if(CHECK STREQUAL "no_heap")
  set(re "(malloc|calloc|realloc|free|_sbrk|_sbrk_r|_malloc_r|_calloc_r|_realloc_r|_free_r|memalign|_memalign_r|operator new)")
  foreach(f "${ARCHIVE}" ${ELVES})
    scan("${f}" "${re}" "heap")
  endforeach()
  set(n_files 0)
  list(LENGTH ELVES n_files)
  set(ok_text "no heap symbol in the archive and ${n_files} ELF(s)")
elseif(CHECK STREQUAL "no_soft_float")
  set(re "(__aeabi_(f|d|i2f|i2d|ui2f|ui2d|l2f|l2d|ul2f|ul2d)[a-z0-9_]*|__(add|sub|mul|div|neg)[sd]f3|__float(un)?[sdt]i[sd]f|__fix(uns)?[sd]f[sdt]i|__extendsfdf2|__truncdfsf2|__(eq|ne|lt|le|gt|ge|unord|cmp)[sd]f2)")
  foreach(f "${ARCHIVE}" ${ELVES})
    scan("${f}" "${re}" "soft-float helper")
  endforeach()
  set(ok_text "no soft-float helper in the archive and the ELFs")
elseif(CHECK STREQUAL "no_vfp")
  execute_process(COMMAND ${OBJDUMP} -d --no-show-raw-insn "${ARCHIVE}" OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "${OBJDUMP} -d ${ARCHIVE} failed")
  endif()
  string(REGEX MATCHALL "\n[^\n]*:\tv[a-z0-9.]+[ \t][^\n]*" hits "${text}")
  if(hits)
    list(LENGTH hits n)
    # Name the functions: walk the listing once (only on failure).
    string(REPLACE "\n" ";" lines "${text}")
    set(fn "")
    set(where "")
    foreach(line IN LISTS lines)
      if(line MATCHES "^[0-9a-f]+ <(.*)>:$")
        set(fn "${CMAKE_MATCH_1}")
      elseif(line MATCHES ":\tv[a-z0-9.]+[ \t]")
        list(APPEND where "${fn}")
      endif()
    endforeach()
    list(REMOVE_DUPLICATES where)
    string(REPLACE ";" "\n   " shown "${where}")
    set(bad "${ARCHIVE}: ${n} VFP instruction(s) in:\n   ${shown}")
  endif()
  set(ok_text "no VFP instruction in ${ARCHIVE}")
else()
  message(FATAL_ERROR "unknown CHECK='${CHECK}'")
endif()

if(bad)
  message(FATAL_ERROR "${CHECK} failed:${bad}")
endif()
message("${CHECK}: ${ok_text}")
