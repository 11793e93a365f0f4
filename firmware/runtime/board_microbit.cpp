// SPDX-License-Identifier: MIT
// BBC micro:bit under QEMU (nRF51822: a real Cortex-M0 model, 256 KiB flash at 0, 16 KiB RAM
// at 0x20000000): the instruction counter on the nRF51 TIMER0, free-running at 16 MHz in
// 32-bit mode, read through its CAPTURE[0] task into CC[0] (the nRF51 timer has no readable
// counter register).
#include <cstdint>

#include "fw.hpp"

namespace {

constexpr uintptr_t kTimer0 = 0x40008000;
constexpr uintptr_t kTasksStart = kTimer0 + 0x000;
constexpr uintptr_t kTasksStop = kTimer0 + 0x004;
constexpr uintptr_t kTasksClear = kTimer0 + 0x00C;
constexpr uintptr_t kTasksCapture0 = kTimer0 + 0x040;
constexpr uintptr_t kMode = kTimer0 + 0x504;       // 0 = timer
constexpr uintptr_t kBitMode = kTimer0 + 0x508;    // 3 = 32 bit
constexpr uintptr_t kPrescaler = kTimer0 + 0x510;  // f = 16 MHz / 2^prescaler
constexpr uintptr_t kCc0 = kTimer0 + 0x540;

volatile uint32_t& reg(uintptr_t address) {
  return *reinterpret_cast<volatile uint32_t*>(address);
}

}  // namespace

extern "C" void fw_board_init() {
  reg(kTasksStop) = 1;
  reg(kMode) = 0;
  reg(kBitMode) = 3;
  reg(kPrescaler) = 0;
  reg(kTasksClear) = 1;
  reg(kTasksStart) = 1;
}

// Under -icount shift=7 an instruction takes 128 ns of virtual time: 2.048 ticks at 16 MHz,
// so instructions = ticks · 125/256 (resolution 0.49 instruction, truncated; the 32-bit
// counter covers 2.1e9 instructions).
extern "C" uint32_t fw_icount() {
  reg(kTasksCapture0) = 1;
  const uint32_t ticks = reg(kCc0);
  return (ticks >> 8) * 125 + (((ticks & 255) * 125) >> 8);
}
