# SPDX-License-Identifier: MIT
# The test programs, shared by the firmware build (firmware/CMakeLists.txt) and the host
# reference build (firmware/host/CMakeLists.txt), which define fw_program() each their way.
# OUTPUTS are files the program writes; the firmware's must equal the host's byte for byte.
fw_program(smoke SOURCES smoke.cpp OUTPUTS smoke.bin)
# The fault path works: a trap (the library's default assert hook) and, on the M0+ build, an
# unaligned load must end the program with the fault exit code 3, not hang or pass.
fw_program(fault_trap SOURCES fault.cpp EXPECT_EXIT 3 FIRMWARE_ONLY DEFINITIONS FAULT_KIND=1)
fw_program(fault_unaligned SOURCES fault.cpp EXPECT_EXIT 3 FIRMWARE_ONLY DEFINITIONS FAULT_KIND=2)
# The benchmark frame, full frame (4 MiB RAM board) and in 320×16 bands inside 64 KiB of RAM
# (8 KiB stack); the banded frame must equal the host's full frame.
fw_program(frame SOURCES frame.cpp OUTPUTS frame.rgb565)
fw_program(band SOURCES band.cpp OUTPUTS frame.rgb565 REFERENCE frame RAM_SIZE 0x10000 STACK_SIZE 8192
           FIRMWARE_ONLY)
# Marginal instructions per pixel of the Gouraud + depth span loop (two quads, same rows).
fw_program(span SOURCES span.cpp OUTPUTS span.rgb565)
# The bundled scenes (scenes/*.json) from tools/scene2header headers, in three shading modes.
include(${CMAKE_CURRENT_LIST_DIR}/scenes.cmake)
