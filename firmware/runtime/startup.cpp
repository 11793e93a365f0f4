// SPDX-License-Identifier: MIT
// Vector table, reset handler and fault handlers, common to the boards under QEMU (MPS2
// mps2-an385/an386/an500, BBC micro:bit, Stellaris LM3S6965EVB); what differs per board (the
// instruction counter) is in board_<board>.cpp.
//
// Reset: enable the FPU when the build uses it, set the configuration traps (UNALIGN_TRP on
// ARMv6-M so unaligned accesses fault on the M3 model running the M0+ build as on a real
// ARMv6-M core, where the bit reads as one anyway; DIV_0_TRP on ARMv7-M so a division by zero
// faults instead of yielding 0), copy .data, zero .bss, paint the free stack for
// fw::stack_used(), start the board (fw_board_init: the instruction counter), run static
// constructors, call fw_main() and exit with its result. There is no heap.
#include <cstdint>

#include "fw.hpp"

extern "C" {
extern uint32_t __stack_bottom[], __stack_top[];
extern uint32_t __data_start[], __data_end[], __data_load[];
extern uint32_t __bss_start[], __bss_end[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
// board_<board>.cpp: starts what the board needs before fw_main() (the instruction counter).
void fw_board_init();
}

namespace {

constexpr uint32_t kStackPaint = 0x5AFEC0DEu;

template <typename T = uint32_t>
volatile T& reg(uintptr_t address) {
  return *reinterpret_cast<volatile T*>(address);
}

constexpr uintptr_t kScbCcr = 0xE000ED14;
constexpr uintptr_t kScbCpacr = 0xE000ED88;
constexpr uintptr_t kScbCfsr = 0xE000ED28;
constexpr uintptr_t kScbHfsr = 0xE000ED2C;
constexpr uintptr_t kScbBfar = 0xE000ED38;
constexpr uint32_t kCcrUnalignTrp = 1u << 3;
constexpr uint32_t kCcrDiv0Trp = 1u << 4;

void append(char* buf, uint32_t& n, const char* s) {
  while (*s != '\0' && n < 190) buf[n++] = *s++;
}
void append_hex(char* buf, uint32_t& n, uint32_t v) {
  append(buf, n, "0x");
  for (int shift = 28; shift >= 0; shift -= 4) {
    const uint32_t d = (v >> shift) & 0xF;
    buf[n++] = static_cast<char>(d < 10 ? '0' + d : 'a' + d - 10);
  }
}

}  // namespace

extern "C" [[noreturn]] void fw_fault_report(const uint32_t* frame, uint32_t ipsr) {
  const uint32_t exception = ipsr & 0x1FF;
  const char* name = exception == 2   ? "NMI"
                     : exception == 3 ? "HardFault"
                     : exception == 4 ? "MemManage"
                     : exception == 5 ? "BusFault"
                     : exception == 6 ? "UsageFault"
                                      : "unexpected exception";
  char buf[200];
  uint32_t n = 0;
  append(buf, n, "FAULT: ");
  append(buf, n, name);
  append(buf, n, " pc=");
  append_hex(buf, n, frame[6]);
  append(buf, n, " lr=");
  append_hex(buf, n, frame[5]);
#if __ARM_ARCH_7M__ || __ARM_ARCH_7EM__
  append(buf, n, " cfsr=");
  append_hex(buf, n, reg(kScbCfsr));
  append(buf, n, " hfsr=");
  append_hex(buf, n, reg(kScbHfsr));
  append(buf, n, " bfar=");
  append_hex(buf, n, reg(kScbBfar));
#else
  (void)kScbCfsr;
  (void)kScbHfsr;
  (void)kScbBfar;
#endif
  append(buf, n, " exception=");
  append_hex(buf, n, exception);
  buf[n++] = '\n';
  buf[n] = '\0';
  fw::print(buf);
  fw::exit(fw::kFaultExitCode);
}

// Every fault lands here with the stacked frame (MSP: no RTOS, no PSP) and the exception
// number; the handler reports through semihosting, which QEMU serves in handler mode too.
extern "C" __attribute__((naked)) void fw_fault_entry() {
  asm volatile(
      "mrs r0, msp\n"
      "mrs r1, ipsr\n"
      "ldr r2, =fw_fault_report\n"
      "bx r2\n"
      ".ltorg\n");
}

extern "C" [[noreturn]] void Reset_Handler() {
#if defined(__ARM_FP)
  reg(kScbCpacr) = reg(kScbCpacr) | (0xFu << 20);  // CP10, CP11 full access
  asm volatile("dsb\n isb" ::: "memory");
#endif
#if __ARM_ARCH_6M__
  reg(kScbCcr) = reg(kScbCcr) | kCcrUnalignTrp;
#else
  reg(kScbCcr) = reg(kScbCcr) | kCcrDiv0Trp;
#endif
  for (uint32_t *src = __data_load, *dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0;
  {
    uint32_t* sp;
    asm volatile("mov %0, sp" : "=r"(sp));
    for (uint32_t* p = __stack_bottom; p < sp - 32; ++p) *p = kStackPaint;
  }
  fw_board_init();
  for (void (**f)() = __init_array_start; f < __init_array_end; ++f) (*f)();
  fw::exit(fw_main());
}

namespace fw {

uint32_t stack_used() {
  const uint32_t* p = __stack_bottom;
  while (p < __stack_top && *p == kStackPaint) ++p;
  return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(__stack_top) - reinterpret_cast<uintptr_t>(p));
}

uint32_t stack_size() {
  return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(__stack_top) - reinterpret_cast<uintptr_t>(__stack_bottom));
}

}  // namespace fw

// A pure virtual call is a library bug: fault like any other broken invariant.
extern "C" void __cxa_pure_virtual() {
  __builtin_trap();
}

// Cortex-M vector table: initial stack pointer, then the system exceptions. No interrupt is
// enabled, so the external IRQ entries are not needed.
using Handler = void (*)();
extern "C" __attribute__((section(".vectors"), used)) const Handler fw_vectors[16] = {
    reinterpret_cast<Handler>(__stack_top),
    Reset_Handler,
    fw_fault_entry,  // NMI
    fw_fault_entry,  // HardFault
    fw_fault_entry,  // MemManage
    fw_fault_entry,  // BusFault
    fw_fault_entry,  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    fw_fault_entry,  // SVCall
    fw_fault_entry,  // DebugMonitor
    nullptr,
    fw_fault_entry,  // PendSV
    fw_fault_entry,  // SysTick
};
