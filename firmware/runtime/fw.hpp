// SPDX-License-Identifier: MIT
// firmware/runtime/fw.hpp — what a fixshade test program may use besides the library.
//
// The same program source builds for a Cortex-M target under QEMU (runtime/startup.cpp,
// runtime/semihost.cpp: output and files through Arm semihosting, exit code through
// SYS_EXIT_EXTENDED) and for the host (runtime/host.cpp: stdio), so the host's output files are
// the reference the firmware's files are compared with byte for byte.
//
// A program defines `int fw_main()`; its return value is the process exit code (0 = pass).
// A fault (HardFault, MemManage, BusFault, UsageFault — including __builtin_trap from the
// library's assert hook and unaligned accesses on the M0+ build) prints the fault and exits
// with code kFaultExitCode.
#pragma once

#include <cstdint>

int fw_main();

namespace fw {

inline constexpr int kFaultExitCode = 3;

// Text to the host's stderr (semihosting SYS_WRITE0; host: stderr). s is NUL-terminated.
void print(const char* s);
// Prints "<label> <value>\n" with value in decimal.
void print_value(const char* label, uint32_t value);

// A file in QEMU's working directory (host: the current directory), opened for writing ("wb").
struct File {
  int handle = -1;
  bool ok() const { return handle >= 0; }
};
File open_write(const char* path);
// Appends size bytes; false on a short write or a closed file.
bool write(File f, const void* data, uint32_t size);
void close(File f);
// open_write + write + close.
bool write_file(const char* path, const void* data, uint32_t size);

// Ends the program with the exit code (QEMU exits with it).
[[noreturn]] void exit(int code);

// Bytes of stack used so far: the deepest point reached since reset, found by scanning the
// stack region the reset handler painted (0 on the host). Reset handler and startup included.
uint32_t stack_used();
// Size of the stack region (linker script), bytes (0 on the host).
uint32_t stack_size();

}  // namespace fw

// Deterministic instruction counter: guest instructions executed since reset, under
// `qemu-system-arm -icount shift=7`, where every instruction takes 128 ns of virtual time.
// MPS2 boards (board_mps2.cpp): CMSDK APB timer 0 at 25 MHz, 3.2 ticks per instruction, so
// instructions = ticks · 5/16 (resolution 0.3125 instruction, truncated; valid for the first
// 1.34e9 instructions). micro:bit (board_microbit.cpp): nRF51 TIMER0 at 16 MHz, 2.048 ticks
// per instruction (resolution 0.49; 2.1e9 instructions). LM3S6965EVB: none (not defined).
// Without -icount the timers follow host time and the value means nothing. Host builds
// return 0.
//
// A call costs a fixed few instructions; measure it (two calls back to back) and subtract.
// GCC may move pure computations across the call, so pin the operands and the result:
//   uint32_t t0 = fw_icount(); FW_PIN(t0);
//   r = f(x);                  FW_PIN(r);
//   uint32_t t1 = fw_icount();
extern "C" uint32_t fw_icount();

#define FW_PIN(x) asm volatile("" : "+r"(x) : : "memory")
