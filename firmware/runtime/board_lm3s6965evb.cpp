// SPDX-License-Identifier: MIT
// Stellaris LM3S6965EVB under QEMU (Cortex-M3, 256 KiB flash, 64 KiB RAM, an SSD0323 OLED on
// SSI0). QEMU's model of its general-purpose timers cannot be read back, so this board has no
// instruction counter: fw_icount() is not defined here and a program using it does not link.
// Its programs check pixels; instruction counts come from the MPS2 Cortex-M3 build.
#include "fw.hpp"

extern "C" void fw_board_init() {}
