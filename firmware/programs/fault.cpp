// SPDX-License-Identifier: MIT
// Must fault: FAULT_KIND 1 traps (udf, what FIXSHADE_ASSERT's default hook does); FAULT_KIND 2
// loads a word from an odd address, which faults on ARMv6-M (a real M0 always traps it;
// the M0+ build on the M3 model sets CCR.UNALIGN_TRP) and, on ARMv7-M where unaligned loads are legal, falls back to a
// trap. The runtime's fault handler then exits with fw::kFaultExitCode; returning is a failure.
#include <cstdint>

#include "fw.hpp"

namespace {
volatile uintptr_t g_odd_address = 0x20000001;  // inside RAM on every board, not word aligned
}

int fw_main() {
#if FAULT_KIND == 2
  const uint32_t* p = reinterpret_cast<const uint32_t*>(g_odd_address);
  uint32_t v;
  asm volatile("ldr %0, [%1]" : "=r"(v) : "r"(p) : "memory");
  fw::print_value("unaligned load returned", v);
#if __ARM_ARCH_6M__
  return 1;
#endif
#endif
  __builtin_trap();
}
