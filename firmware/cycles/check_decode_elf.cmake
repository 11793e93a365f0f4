# SPDX-License-Identifier: MIT
# The cycle plugin's decoder against binutils on whole firmware binaries:
#   cmake -DOBJDUMP=arm-none-eabi-objdump "-DFILES=frame.elf;libfixshade.a" -DTEST=test_thumb_decode
#         -DWORK=dir -P check_decode_elf.cmake
# Disassembles each file and runs `TEST --objdump` on the listing: every instruction's class,
# register count and registers must agree with the disassembler's mnemonic and operands.
cmake_minimum_required(VERSION 3.20)
file(MAKE_DIRECTORY "${WORK}")
set(failed "")
foreach(f IN LISTS FILES)
  get_filename_component(name "${f}" NAME)
  set(listing "${WORK}/${name}.dis")
  execute_process(COMMAND "${OBJDUMP}" -d "${f}" OUTPUT_FILE "${listing}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${OBJDUMP} -d ${f} failed (${rc})")
  endif()
  execute_process(COMMAND "${TEST}" --objdump "${listing}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    list(APPEND failed "${f} (listing: ${listing})")
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "the decoder disagrees with ${OBJDUMP} on: ${failed}")
endif()
