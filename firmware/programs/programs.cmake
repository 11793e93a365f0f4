# SPDX-License-Identifier: MIT
# The test programs, shared by the firmware build (firmware/CMakeLists.txt) and the host
# reference build (firmware/host/CMakeLists.txt), which define fw_program() each their way.
# OUTPUTS are files the program writes; the firmware's must equal the host's byte for byte.
# BOARDS (default mps2) are the boards a program is written for: the MPS2 boards run the M0+,
# M3, M4F and M7 builds, the micro:bit (a real Cortex-M0 with 16 KiB of RAM) the M0 build,
# the LM3S6965EVB (Cortex-M3 with an OLED) programs for its display.
fw_program(smoke SOURCES smoke.cpp OUTPUTS smoke.bin BOARDS mps2 microbit)
# The fault path works: a trap (the library's default assert hook) and, on ARMv6-M, an
# unaligned load must end the program with the fault exit code 3, not hang or pass.
fw_program(fault_trap SOURCES fault.cpp EXPECT_EXIT 3 FIRMWARE_ONLY DEFINITIONS FAULT_KIND=1 BOARDS mps2 microbit)
fw_program(fault_unaligned SOURCES fault.cpp EXPECT_EXIT 3 FIRMWARE_ONLY DEFINITIONS FAULT_KIND=2
           BOARDS mps2 microbit)
# The benchmark frame, full frame (4 MiB RAM board) and in 320×16 bands inside 64 KiB of RAM
# (8 KiB stack); the banded frame must equal the host's full frame.
fw_program(frame SOURCES frame.cpp OUTPUTS frame.rgb565)
fw_program(band SOURCES band.cpp OUTPUTS frame.rgb565 REFERENCE frame RAM_SIZE 0x10000 STACK_SIZE 8192
           FIRMWARE_ONLY)
# A 2,048-vertex mesh (the library's torus, 4,096 triangles) at 320×240 with everything in 64 KiB
# of RAM: vertex scratch, Prepared, colour and depth band, stack and runtime; streamed in bands
# on the cores, it must equal the host's full-frame render of the same draw.
fw_program(mesh_2k SOURCES mesh_2k.cpp OUTPUTS frame.rgb565 RAM_SIZE 0x10000 STACK_SIZE 6144)
# The benchmark scene at 320×240 in 16 KiB of RAM, streamed in bands (stream.hpp): with the
# sphere at 16×8 (114 vertices) it fits and must equal the host's; on the MPS2 boards the same
# 16 KiB budget is enforced by the link. The 32×16 benchmark sphere itself (482 vertices) does
# not fit yet: band_16k reports what it needs and is skipped until it does, then must equal the
# host's full frame.
fw_program(band_16k_small SOURCES band_16k.cpp OUTPUTS frame.rgb565 BOARDS microbit mps2 RAM_SIZE 0x4000
           STACK_SIZE 4608 DEFINITIONS BAND_SLICES=16 BAND_STACKS=8)
fw_program(band_16k SOURCES band_16k.cpp OUTPUTS frame.rgb565 REFERENCE frame BOARDS microbit RAM_SIZE 0x4000
           STACK_SIZE 4608 DEFINITIONS BAND_SLICES=32 BAND_STACKS=16 FIRMWARE_ONLY)
# An area light with soft shadows (a 64×64 shadow map, PCSS) over a floor and two spheres,
# 320×240 in 320×16 bands inside a linker-enforced 64 KiB of RAM: must equal the host's.
fw_program(area SOURCES area.cpp OUTPUTS frame.rgb565 RAM_SIZE 0x10000 STACK_SIZE 8192)
# Marginal instructions per pixel of the Gouraud + depth span loop (two quads, same rows).
fw_program(span SOURCES span.cpp OUTPUTS span.rgb565)
# The same for the textured span loops (nearest, bilinear; the fast and the general loop).
fw_program(tex_span SOURCES tex_span.cpp OUTPUTS tex_span.rgb565)
# The bundled scenes (scenes/*.json) from tools/scene2header headers, in three shading modes.
include(${CMAKE_CURRENT_LIST_DIR}/scenes.cmake)
# A display that runs: a bundled scene, streamed in bands to the LM3S6965EVB's SSD0323 OLED
# (128×64, 4-bit grey) over SSI0; the test's screendump through the QEMU monitor must equal the
# host's render of the same scene converted the same way (oled.ppm).
fw_program(oled SOURCES oled.cpp BOARDS lm3s6965evb SCREENDUMP oled.ppm SCENE point_lights)
# The board examples (examples/<board>/app.cpp with the ST7789/ILI9341 driver), each on its own
# core, its RAM limited to the board's: the panel's SPI traffic, recorded by the QEMU board
# (example_board.cpp), must equal the host's; the host tests decode that record with a model of
# the panel (examples/st7789/test_st7789.cpp).
set(fw_examples ${CMAKE_CURRENT_LIST_DIR}/../../examples)
set(fw_example_sources ${fw_examples}/st7789/st7789.cpp ${fw_examples}/st7789/spi_capture.cpp example_board.cpp)
set(fw_example_includes ${fw_examples}/common ${fw_examples}/st7789)
fw_program(example_rp2040_m0plus SOURCES ${fw_examples}/rp2040_m0plus/app.cpp ${fw_example_sources}
           INCLUDES ${fw_example_includes} OUTPUTS panel.spi CPUS cortex-m0plus RAM_SIZE 0x42000)
fw_program(example_stm32f4_m4f SOURCES ${fw_examples}/stm32f4_m4f/app.cpp ${fw_example_sources}
           INCLUDES ${fw_example_includes} OUTPUTS panel.spi CPUS cortex-m4 RAM_SIZE 0x20000)
fw_program(example_teensy4_m7 SOURCES ${fw_examples}/teensy4_m7/app.cpp ${fw_example_sources}
           INCLUDES ${fw_example_includes} OUTPUTS panel.spi CPUS cortex-m7 RAM_SIZE 0x80000)
