// SPDX-License-Identifier: MIT
// MPS2 boards under QEMU (mps2-an385: Cortex-M3, also running the Cortex-M0+ build;
// mps2-an386: M4F; mps2-an500: M7): the instruction counter on CMSDK APB timer 0.
#include <cstdint>

#include "fw.hpp"

namespace {

// CMSDK APB timer 0: 25 MHz, counts down from RELOAD.
constexpr uintptr_t kTimer0 = 0x40000000;
constexpr uintptr_t kTimerCtrl = kTimer0 + 0x0;
constexpr uintptr_t kTimerValue = kTimer0 + 0x4;
constexpr uintptr_t kTimerReload = kTimer0 + 0x8;

volatile uint32_t& reg(uintptr_t address) {
  return *reinterpret_cast<volatile uint32_t*>(address);
}

}  // namespace

extern "C" void fw_board_init() {
  reg(kTimerCtrl) = 0;
  reg(kTimerReload) = 0xFFFFFFFFu;
  reg(kTimerValue) = 0xFFFFFFFFu;
  reg(kTimerCtrl) = 1;  // enable, no interrupt
}

// Under -icount shift=7 an instruction takes 128 ns of virtual time: 3.2 ticks at 25 MHz.
extern "C" uint32_t fw_icount() {
  const uint32_t ticks = 0xFFFFFFFFu - reg(kTimerValue);
  return (ticks >> 4) * 5 + (((ticks & 15) * 5) >> 4);  // ticks / 3.2 without a 64-bit multiply
}
