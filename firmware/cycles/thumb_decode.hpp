// SPDX-License-Identifier: MIT
// firmware/cycles/thumb_decode.hpp — Thumb and Thumb-2 (ARMv6-M, ARMv7-M, ARMv7E-M) instruction
// classes for the cycle estimate: which timing row of the Cortex-M technical reference manuals
// an instruction falls in, the registers it transfers, reads and writes, and the two pairing
// rules the models use (tools/lib/cycle_model.py has the cycles per class).
//
// Host code (the QEMU plugin and its tests), not part of the library.
#pragma once

#include <cstdint>

namespace cycles {

// Timing classes. The names are the plugin's output and the model's keys (cycle_model.py).
enum class InsnClass : uint8_t {
  kAlu,             // data processing, moves, shifts, extends, bit fields, ADR, CLZ, REV, saturation
  kAluPc,           // MOV/ADD with the PC as destination (a branch through the register file)
  kLoad,            // LDR/LDRB/LDRH/LDRSB/LDRSH/LDREX*, any addressing mode, not to the PC
  kLoadPc,          // LDR to the PC
  kStore,           // STR/STRB/STRH/STREX*
  kLoadDouble,      // LDRD
  kStoreDouble,     // STRD
  kLoadMultiple,    // LDM, POP without the PC (regs = registers loaded)
  kLoadMultiplePc,  // LDM, POP with the PC (regs = registers loaded besides the PC)
  kStoreMultiple,   // STM, PUSH (regs = registers stored)
  kBranch,          // B (unconditional, direct)
  kBranchLink,      // BL
  kBranchIndirect,  // BX, BLX (register)
  kBranchCond,      // B<cond>, CBZ, CBNZ
  kTableBranch,     // TBB, TBH
  kMul,             // MUL/MULS (32-bit result)
  kMla,             // MLA, MLS
  kMulLong,         // UMULL, SMULL
  kMlaLong,         // UMLAL, SMLAL, UMAAL, SMLAL<x><y>, SMLALD, SMLSLD
  kDspMul,          // SMUL<x><y>, SMLA<x><y>, SMULW, SMLAW, SMUAD, SMLAD, SMUSD, SMLSD, SMMUL, SMMLA, SMMLS
  kDiv,             // UDIV, SDIV
  kIt,              // IT
  kHint,            // NOP, YIELD, WFE, WFI, SEV, CPSID/CPSIE, PLD/PLI
  kSystem,          // MRS, MSR, DMB, DSB, ISB, CLREX
  kTrap,            // SVC, BKPT (semihosting calls), UDF
  kFpu,             // coprocessor / floating-point (VFP) instructions
  kUnknown,         // an encoding this decoder does not know
  kCount,
};

inline constexpr uint8_t kNoReg = 0xFF;
inline constexpr uint8_t kPc = 15;
inline constexpr uint8_t kSp = 13;
inline constexpr uint8_t kLr = 14;
// Register masks: bit r for r0 … r15.
inline constexpr uint16_t kAllRegs = 0xFFFF;

struct Decoded {
  uint8_t size = 2;  // bytes: 2 or 4
  InsnClass cls = InsnClass::kUnknown;
  uint8_t regs = 0;       // registers transferred by LDM/STM/PUSH/POP (PC not counted)
  uint8_t rt = kNoReg;    // single load/store: the transferred register
  uint8_t rn = kNoReg;    // single load/store: the base register
  uint8_t rm = kNoReg;    // single load/store: the offset register, if any
  uint8_t rd = kNoReg;    // ALU, multiply, divide: the (low) destination register
  uint16_t reads = 0;     // registers read (kAllRegs where not decoded in detail)
  uint16_t writes = 0;    // registers written (kAllRegs likewise)
  uint8_t it_length = 0;  // IT: instructions in the IT block (1 … 4)
};

// True when the halfword hw1 is the first of a 32-bit Thumb-2 instruction.
constexpr bool is_32bit(uint16_t hw1) {
  return (hw1 & 0xF800) >= 0xE800;
}

// Decodes the instruction whose first halfword is hw1 (hw2: the second halfword; ignored for
// a 16-bit instruction). Never fails: an encoding it does not know is kUnknown, with every
// register read and written.
Decoded decode(uint16_t hw1, uint16_t hw2);

// Instructions inside an IT block are conditional, which their encoding does not show: an
// unconditional B there is a B<cond>. Feed it every instruction in program order.
class ItBlock {
 public:
  // d as it executes in the current IT context (the context then moves on past it).
  Decoded next(Decoded d) {
    if (remaining_ > 0) {
      --remaining_;
      if (d.cls == InsnClass::kBranch) d.cls = InsnClass::kBranchCond;
    }
    if (d.cls == InsnClass::kIt) remaining_ = d.it_length;
    return d;
  }
  void reset() { remaining_ = 0; }

 private:
  uint8_t remaining_ = 0;
};

// The class's name in the plugin's output (e.g. "load_multiple_pc").
const char* class_name(InsnClass c);

// True when the class may write the PC (the instruction ends a QEMU translation block and may
// branch): the branch classes, kAluPc, kLoadPc, kLoadMultiplePc.
bool writes_pc(InsnClass c);

// Cortex-M3/M4 load pipelining (M4 TRM, "Load/store timings"): a single load or store right
// after a single LDR, whose address registers the LDR does not load, takes one cycle less.
bool pipelines_after(const Decoded& previous, const Decoded& next);

// The crude Cortex-M7 dual-issue rule (docs/firmware.md, "Cycle estimate"): two adjacent
// instructions issue together when both are single-issue-cycle classes (ALU, single load or
// store, 32-bit multiply, a branch as the second), at most one accesses memory, at most one
// multiplies, the first does not write the PC, and the second neither reads nor writes a
// register the first writes.
bool dual_issues(const Decoded& first, const Decoded& second);

}  // namespace cycles
