// SPDX-License-Identifier: MIT
// firmware/cycles/thumb_decode.cpp — see thumb_decode.hpp. The encodings follow the ARMv7-M
// Architecture Reference Manual, "Thumb instruction set encoding" (16-bit: A5.2, 32-bit: A5.3);
// ARMv6-M's are the 16-bit subset plus BL, MSR, MRS, DMB, DSB and ISB.
#include "thumb_decode.hpp"

namespace cycles {
namespace {

constexpr uint16_t bit(unsigned r) {
  return r < 16 ? static_cast<uint16_t>(1u << r) : uint16_t{0};
}

constexpr uint8_t reg(unsigned value) {
  return static_cast<uint8_t>(value & 0xFu);
}

unsigned popcount(unsigned v) {
  unsigned n = 0;
  for (; v != 0; v &= v - 1) ++n;
  return n;
}

Decoded unknown(uint8_t size) {
  Decoded d;
  d.size = size;
  d.cls = InsnClass::kUnknown;
  d.reads = kAllRegs;
  d.writes = kAllRegs;
  return d;
}

Decoded make(uint8_t size, InsnClass cls, uint16_t reads, uint16_t writes) {
  Decoded d;
  d.size = size;
  d.cls = cls;
  d.reads = reads;
  d.writes = writes;
  return d;
}

// A data-processing instruction writing rd (kNoReg: a compare) from the registers in reads.
Decoded alu(uint8_t size, uint8_t rd, uint16_t reads) {
  Decoded d = make(size, InsnClass::kAlu, reads, bit(rd));
  d.rd = rd;
  if (rd == kPc) d.cls = InsnClass::kAluPc;
  return d;
}

// A single load or store. writeback: the base register is updated.
Decoded single(uint8_t size, bool load, uint8_t rt, uint8_t rn, uint8_t rm, bool writeback) {
  Decoded d;
  d.size = size;
  d.rt = rt;
  d.rn = rn;
  d.rm = rm;
  d.reads = static_cast<uint16_t>(bit(rn) | bit(rm) | (load ? 0 : bit(rt)));
  d.writes = static_cast<uint16_t>((load ? bit(rt) : 0) | (writeback ? bit(rn) : 0));
  d.cls = load ? (rt == kPc ? InsnClass::kLoadPc : InsnClass::kLoad) : InsnClass::kStore;
  return d;
}

// LDM/STM/PUSH/POP: list is the register mask (PC and LR bits included).
Decoded multiple(uint8_t size, bool load, uint8_t rn, uint16_t list, bool writeback) {
  Decoded d;
  d.size = size;
  d.rn = rn;
  d.regs = static_cast<uint8_t>(popcount(list & 0x7FFFu));
  if (load) {
    d.cls = (list & bit(kPc)) != 0 ? InsnClass::kLoadMultiplePc : InsnClass::kLoadMultiple;
    d.reads = bit(rn);
    d.writes = static_cast<uint16_t>(list | (writeback ? bit(rn) : 0));
  } else {
    d.cls = InsnClass::kStoreMultiple;
    d.reads = static_cast<uint16_t>(list | bit(rn));
    d.writes = writeback ? bit(rn) : 0;
  }
  return d;
}

Decoded branch(uint8_t size, InsnClass cls, uint16_t reads, uint16_t writes) {
  return make(size, cls, reads, static_cast<uint16_t>(writes | bit(kPc)));
}

// ---- 16-bit encodings -------------------------------------------------------------------

Decoded decode_misc16(uint16_t h) {
  const uint8_t r0 = reg(h & 7), r3 = reg((h >> 3) & 7);
  if ((h & 0xFF00) == 0xB000) return alu(2, kSp, bit(kSp));                          // ADD/SUB SP, SP, #imm7
  if ((h & 0xF500) == 0xB100) return branch(2, InsnClass::kBranchCond, bit(r0), 0);  // CBZ, CBNZ
  if ((h & 0xFF00) == 0xB200) return alu(2, r0, bit(r3));                            // SXTH, SXTB, UXTH, UXTB
  if ((h & 0xFE00) == 0xB400)                                                        // PUSH {list, LR}
    return multiple(2, false, kSp, static_cast<uint16_t>((h & 0xFF) | ((h & 0x100) != 0 ? bit(kLr) : 0)), true);
  if ((h & 0xFFE8) == 0xB660) return make(2, InsnClass::kHint, 0, 0);  // CPSIE, CPSID
  if ((h & 0xFF00) == 0xBA00) {                                        // REV, REV16, REVSH
    if (((h >> 6) & 3) == 2) return unknown(2);
    return alu(2, r0, bit(r3));
  }
  if ((h & 0xFE00) == 0xBC00)  // POP {list, PC}
    return multiple(2, true, kSp, static_cast<uint16_t>((h & 0xFF) | ((h & 0x100) != 0 ? bit(kPc) : 0)), true);
  if ((h & 0xFF00) == 0xBE00) return make(2, InsnClass::kTrap, kAllRegs, kAllRegs);  // BKPT
  if ((h & 0xFF00) == 0xBF00) {
    const unsigned mask = h & 0xF;
    if (mask == 0) return make(2, InsnClass::kHint, 0, 0);  // NOP, YIELD, WFE, WFI, SEV
    Decoded d = make(2, InsnClass::kIt, 0, 0);
    unsigned trailing = 0;
    while (((mask >> trailing) & 1) == 0) ++trailing;
    d.it_length = static_cast<uint8_t>(4 - trailing);
    return d;
  }
  return unknown(2);
}

Decoded decode16(uint16_t h) {
  const uint8_t r0 = reg(h & 7), r3 = reg((h >> 3) & 7), r6 = reg((h >> 6) & 7), r8 = reg((h >> 8) & 7);
  switch (h >> 12) {
    case 0x0:
    case 0x1:
      if ((h & 0x1800) != 0x1800) return alu(2, r0, bit(r3));       // LSL, LSR, ASR #imm5
      if ((h & 0x0400) != 0) return alu(2, r0, bit(r3));            // ADD, SUB #imm3
      return alu(2, r0, static_cast<uint16_t>(bit(r3) | bit(r6)));  // ADD, SUB register
    case 0x2:
    case 0x3:
      switch ((h >> 11) & 3) {
        case 0:
          return alu(2, r8, 0);  // MOV #imm8
        case 1:
          return alu(2, kNoReg, bit(r8));  // CMP #imm8
        default:
          return alu(2, r8, bit(r8));  // ADD, SUB #imm8
      }
    case 0x4:
      if ((h & 0x0800) != 0) return single(2, true, r8, kPc, kNoReg, false);  // LDR literal
      if ((h & 0x0400) == 0) {                                                // data processing
        const unsigned op = (h >> 6) & 0xF;
        if (op == 0xD) {  // MULS
          Decoded d = make(2, InsnClass::kMul, static_cast<uint16_t>(bit(r0) | bit(r3)), bit(r0));
          d.rd = r0;
          return d;
        }
        if (op == 0x8 || op == 0xA || op == 0xB) return alu(2, kNoReg, static_cast<uint16_t>(bit(r0) | bit(r3)));
        if (op == 0x9 || op == 0xF) return alu(2, r0, bit(r3));  // RSBS #0 (NEG), MVNS
        return alu(2, r0, static_cast<uint16_t>(bit(r0) | bit(r3)));
      } else {  // special data processing, branch and exchange
        const uint8_t rm = reg((h >> 3) & 0xF);
        const uint8_t rdn = reg(((h >> 4) & 8) | (h & 7));
        switch ((h >> 8) & 3) {
          case 0:
            return alu(2, rdn, static_cast<uint16_t>(bit(rdn) | bit(rm)));  // ADD (high registers)
          case 1:
            return alu(2, kNoReg, static_cast<uint16_t>(bit(rdn) | bit(rm)));  // CMP (high registers)
          case 2:
            return alu(2, rdn, bit(rm));  // MOV (high registers)
          default:
            if ((h & 0x80) == 0) return branch(2, InsnClass::kBranchIndirect, bit(rm), 0);  // BX
            return branch(2, InsnClass::kBranchIndirect, bit(rm), bit(kLr));                // BLX
        }
      }
    case 0x5: {  // load/store, register offset
      const unsigned op = (h >> 9) & 7;
      return single(2, op >= 3, r0, r3, r6, false);
    }
    case 0x6:
    case 0x7:  // STR, LDR, STRB, LDRB #imm5
      return single(2, (h & 0x0800) != 0, r0, r3, kNoReg, false);
    case 0x8:  // STRH, LDRH #imm5
      return single(2, (h & 0x0800) != 0, r0, r3, kNoReg, false);
    case 0x9:  // STR, LDR [SP, #imm8]
      return single(2, (h & 0x0800) != 0, r8, kSp, kNoReg, false);
    case 0xA:  // ADR, ADD Rd, SP, #imm8
      return alu(2, r8, (h & 0x0800) != 0 ? bit(kSp) : bit(kPc));
    case 0xB:
      return decode_misc16(h);
    case 0xC: {  // STMIA, LDMIA: writeback unless a load's base is in the list
      const bool load = (h & 0x0800) != 0;
      const uint16_t list = h & 0xFF;
      return multiple(2, load, r8, list, !load || (list & bit(r8)) == 0);
    }
    case 0xD: {
      const unsigned cond = (h >> 8) & 0xF;
      if (cond >= 0xE) return make(2, InsnClass::kTrap, kAllRegs, kAllRegs);  // UDF, SVC
      return branch(2, InsnClass::kBranchCond, 0, 0);
    }
    case 0xE:
      if ((h & 0x0800) == 0) return branch(2, InsnClass::kBranch, 0, 0);
      return unknown(2);  // the first halfword of a 32-bit instruction: not reached
    default:
      return unknown(2);
  }
}

// ---- 32-bit encodings -------------------------------------------------------------------

// AND→TST, EOR→TEQ, ADD→CMN, SUB→CMP when Rd is the PC and flags are set: no destination.
bool is_compare(unsigned op, bool s, uint8_t rd) {
  return s && rd == kPc && (op == 0x0 || op == 0x4 || op == 0x8 || op == 0xD);
}

Decoded decode_data_processing32(uint16_t hw1, uint16_t hw2, bool immediate) {
  const unsigned op = (hw1 >> 5) & 0xF;
  const bool s = (hw1 & 0x10) != 0;
  const uint8_t rn = reg(hw1), rd = reg(hw2 >> 8), rm = reg(hw2);
  const uint16_t operand = immediate ? uint16_t{0} : bit(rm);
  if (is_compare(op, s, rd)) return alu(4, kNoReg, static_cast<uint16_t>(bit(rn) | operand));
  const bool no_rn = (op == 0x2 || op == 0x3) && rn == kPc;  // MOV, MVN (ORR, ORN with Rn = PC)
  return alu(4, rd, static_cast<uint16_t>((no_rn ? 0 : bit(rn)) | operand));
}

Decoded decode_plain_immediate32(uint16_t hw1, uint16_t hw2) {
  const unsigned op = (hw1 >> 4) & 0x1F;
  const uint8_t rn = reg(hw1), rd = reg(hw2 >> 8);
  switch (op) {
    case 0x04:
      return alu(4, rd, 0);  // MOVW
    case 0x0C:
      return alu(4, rd, bit(rd));  // MOVT
    case 0x16:
      return alu(4, rd, static_cast<uint16_t>(bit(rd) | (rn == kPc ? 0 : bit(rn))));  // BFI, BFC
    default:
      return alu(4, rd, rn == kPc ? bit(kPc) : bit(rn));  // ADDW, SUBW, ADR, SSAT, USAT, SBFX, UBFX
  }
}

Decoded decode_branch_misc32(uint16_t hw1, uint16_t hw2) {
  const unsigned op1 = (hw2 >> 12) & 7;
  if ((op1 & 5) == 1) return branch(4, InsnClass::kBranch, 0, 0);             // B.W
  if ((op1 & 5) == 5) return branch(4, InsnClass::kBranchLink, 0, bit(kLr));  // BL
  if ((op1 & 5) == 4) return unknown(4);                                      // BLX #imm: not on M-profile
  if (((hw1 >> 7) & 7) != 7) return branch(4, InsnClass::kBranchCond, 0, 0);  // B<cond>.W
  const unsigned op = (hw1 >> 4) & 0x7F;
  if (op == 0x7F && op1 == 2) return make(4, InsnClass::kTrap, kAllRegs, kAllRegs);  // UDF.W
  if (op1 != 0) return unknown(4);
  if (op == 0x38 || op == 0x39) return make(4, InsnClass::kSystem, bit(reg(hw1)), 0);  // MSR
  if (op == 0x3A) return make(4, InsnClass::kHint, 0, 0);                              // NOP.W and other hints
  if (op == 0x3B) {                                                                    // CLREX, DSB, DMB, ISB
    const unsigned opc = (hw2 >> 4) & 0xF;
    if (opc == 2 || opc == 4 || opc == 5 || opc == 6) return make(4, InsnClass::kSystem, 0, 0);
    return unknown(4);
  }
  if (op == 0x3E || op == 0x3F) {  // MRS
    Decoded d = make(4, InsnClass::kSystem, 0, bit(reg(hw2 >> 8)));
    d.rd = reg(hw2 >> 8);
    return d;
  }
  return unknown(4);
}

// LDM/STM (.W), LDRD/STRD, LDREX/STREX, TBB/TBH: hw1 = 1110 100x xxxx xxxx.
Decoded decode_multiple_dual32(uint16_t hw1, uint16_t hw2) {
  const uint8_t rn = reg(hw1);
  const bool load = (hw1 & 0x10) != 0;
  const bool writeback = (hw1 & 0x20) != 0;
  if ((hw1 & 0x40) == 0) {
    const unsigned op = (hw1 >> 7) & 3;
    if (op == 0 || op == 3) return unknown(4);  // SRS, RFE: not on M-profile
    return multiple(4, load, rn, hw2, writeback);
  }
  const unsigned op1 = (hw1 >> 7) & 3, op2 = (hw1 >> 4) & 3, op3 = (hw2 >> 4) & 0xF;
  const uint8_t rt = reg(hw2 >> 12), rt2 = reg(hw2 >> 8), rm = reg(hw2);
  if (op1 == 0 && op2 == 0) {  // STREX Rd, Rt, [Rn, #imm]
    Decoded d = single(4, false, rt, rn, kNoReg, false);
    d.writes = bit(rt2);
    return d;
  }
  if (op1 == 0 && op2 == 1) return single(4, true, rt, rn, kNoReg, false);  // LDREX
  if (op1 == 1 && op2 == 0) {                                               // STREXB, STREXH
    if (op3 != 4 && op3 != 5) return unknown(4);
    Decoded d = single(4, false, rt, rn, kNoReg, false);
    d.writes = bit(rm);
    return d;
  }
  if (op1 == 1 && op2 == 1) {
    if (op3 == 0 || op3 == 1) {  // TBB, TBH
      Decoded d = branch(4, InsnClass::kTableBranch, static_cast<uint16_t>(bit(rn) | bit(rm)), 0);
      d.rn = rn;
      d.rm = rm;
      return d;
    }
    if (op3 == 4 || op3 == 5) return single(4, true, rt, rn, kNoReg, false);  // LDREXB, LDREXH
    return unknown(4);
  }
  Decoded d;
  d.size = 4;
  d.rt = rt;
  d.rn = rn;
  const uint16_t pair = static_cast<uint16_t>(bit(rt) | bit(rt2));
  if ((op2 & 1) != 0) {  // LDRD
    d.cls = InsnClass::kLoadDouble;
    d.reads = bit(rn);
    d.writes = static_cast<uint16_t>(pair | (writeback ? bit(rn) : 0));
  } else {  // STRD
    d.cls = InsnClass::kStoreDouble;
    d.reads = static_cast<uint16_t>(pair | bit(rn));
    d.writes = writeback ? bit(rn) : 0;
  }
  return d;
}

// Single loads and stores: hw1 = 1111 100x xxxx xxxx.
Decoded decode_single32(uint16_t hw1, uint16_t hw2) {
  const bool load = (hw1 & 0x10) != 0;
  const unsigned size = (hw1 >> 5) & 3;
  const bool is_signed = (hw1 & 0x100) != 0;
  const uint8_t rn = reg(hw1), rt = reg(hw2 >> 12);
  if (size == 3 || (!load && is_signed)) return unknown(4);
  uint8_t rm = kNoReg;
  bool writeback = false;
  if ((hw1 & 0x80) != 0 || rn == kPc) {
    // imm12, or a literal
  } else if ((hw2 & 0x0800) != 0) {  // imm8: P U W
    writeback = (hw2 & 0x0100) != 0;
  } else if ((hw2 & 0x0FC0) == 0) {  // register, LSL #imm2
    rm = reg(hw2);
  } else {
    return unknown(4);
  }
  if (load && rt == kPc && size != 2) {  // PLD, PLI
    Decoded d = make(4, InsnClass::kHint, static_cast<uint16_t>(bit(rn) | bit(rm)), 0);
    return d;
  }
  return single(4, load, rt, rn, rm, writeback);
}

Decoded decode_multiply32(uint16_t hw1, uint16_t hw2) {
  const unsigned op1 = (hw1 >> 4) & 7, op2 = (hw2 >> 4) & 3;
  const uint8_t rn = reg(hw1), ra = reg(hw2 >> 12), rd = reg(hw2 >> 8), rm = reg(hw2);
  const uint16_t sources = static_cast<uint16_t>(bit(rn) | bit(rm) | (ra == kPc ? 0 : bit(ra)));
  InsnClass cls;
  if (op1 == 0) {
    if (op2 == 0) {
      cls = ra == kPc ? InsnClass::kMul : InsnClass::kMla;  // MUL, MLA
    } else if (op2 == 1) {
      cls = InsnClass::kMla;  // MLS
    } else {
      return unknown(4);
    }
  } else if (op1 == 7) {
    if (op2 != 0) return unknown(4);
    cls = InsnClass::kAlu;  // USAD8, USADA8
  } else {
    cls = InsnClass::kDspMul;
  }
  Decoded d = make(4, cls, sources, bit(rd));
  d.rd = rd;
  return d;
}

Decoded decode_long_multiply32(uint16_t hw1, uint16_t hw2) {
  const unsigned op1 = (hw1 >> 4) & 7, op2 = (hw2 >> 4) & 0xF;
  const uint8_t rn = reg(hw1), lo = reg(hw2 >> 12), hi = reg(hw2 >> 8), rm = reg(hw2);
  const uint16_t sources = static_cast<uint16_t>(bit(rn) | bit(rm));
  const uint16_t pair = static_cast<uint16_t>(bit(lo) | bit(hi));
  Decoded d;
  if ((op1 == 0 || op1 == 2) && op2 == 0) {  // SMULL, UMULL
    d = make(4, InsnClass::kMulLong, sources, pair);
    d.rd = lo;
  } else if ((op1 == 1 || op1 == 3) && op2 == 0xF) {  // SDIV, UDIV
    d = make(4, InsnClass::kDiv, sources, bit(hi));
    d.rd = hi;
  } else if ((op1 == 4 && (op2 == 0 || (op2 & 0xC) == 0x8 || (op2 & 0xE) == 0xC)) || (op1 == 5 && (op2 & 0xE) == 0xC) ||
             (op1 == 6 && (op2 == 0 || op2 == 6))) {  // SMLAL, SMLAL<x><y>, SMLALD, SMLSLD, UMLAL, UMAAL
    d = make(4, InsnClass::kMlaLong, static_cast<uint16_t>(sources | pair), pair);
    d.rd = lo;
  } else {
    return unknown(4);
  }
  return d;
}

Decoded decode32(uint16_t hw1, uint16_t hw2) {
  const unsigned op1 = (hw1 >> 11) & 3;
  if (op1 == 1) {
    if ((hw1 & 0x0400) != 0) return make(4, InsnClass::kFpu, kAllRegs, kAllRegs);  // coprocessor
    if ((hw1 & 0x0200) == 0) return decode_multiple_dual32(hw1, hw2);
    return decode_data_processing32(hw1, hw2, false);  // shifted register
  }
  if (op1 == 2) {
    if ((hw2 & 0x8000) != 0) return decode_branch_misc32(hw1, hw2);
    if ((hw1 & 0x0200) == 0) return decode_data_processing32(hw1, hw2, true);  // modified immediate
    return decode_plain_immediate32(hw1, hw2);
  }
  // op1 == 3
  if ((hw1 & 0x0400) != 0) return make(4, InsnClass::kFpu, kAllRegs, kAllRegs);  // coprocessor
  switch ((hw1 >> 8) & 7) {
    case 0:
    case 1:
      return decode_single32(hw1, hw2);
    case 2: {  // data processing (register): shifts by register, extends, SIMD add/sub, REV, CLZ, …
      const uint8_t rn = reg(hw1), rd = reg(hw2 >> 8), rm = reg(hw2);
      return alu(4, rd, static_cast<uint16_t>((rn == kPc ? 0 : bit(rn)) | bit(rm)));
    }
    case 3:
      if ((hw1 & 0x80) == 0) return decode_multiply32(hw1, hw2);
      return decode_long_multiply32(hw1, hw2);
    default:
      return unknown(4);
  }
}

}  // namespace

Decoded decode(uint16_t hw1, uint16_t hw2) {
  return is_32bit(hw1) ? decode32(hw1, hw2) : decode16(hw1);
}

const char* class_name(InsnClass c) {
  switch (c) {
    case InsnClass::kAlu:
      return "alu";
    case InsnClass::kAluPc:
      return "alu_pc";
    case InsnClass::kLoad:
      return "load";
    case InsnClass::kLoadPc:
      return "load_pc";
    case InsnClass::kStore:
      return "store";
    case InsnClass::kLoadDouble:
      return "load_double";
    case InsnClass::kStoreDouble:
      return "store_double";
    case InsnClass::kLoadMultiple:
      return "load_multiple";
    case InsnClass::kLoadMultiplePc:
      return "load_multiple_pc";
    case InsnClass::kStoreMultiple:
      return "store_multiple";
    case InsnClass::kBranch:
      return "branch";
    case InsnClass::kBranchLink:
      return "branch_link";
    case InsnClass::kBranchIndirect:
      return "branch_indirect";
    case InsnClass::kBranchCond:
      return "branch_cond";
    case InsnClass::kTableBranch:
      return "table_branch";
    case InsnClass::kMul:
      return "mul";
    case InsnClass::kMla:
      return "mla";
    case InsnClass::kMulLong:
      return "mul_long";
    case InsnClass::kMlaLong:
      return "mla_long";
    case InsnClass::kDspMul:
      return "dsp_mul";
    case InsnClass::kDiv:
      return "div";
    case InsnClass::kIt:
      return "it";
    case InsnClass::kHint:
      return "hint";
    case InsnClass::kSystem:
      return "system";
    case InsnClass::kTrap:
      return "trap";
    case InsnClass::kFpu:
      return "fpu";
    case InsnClass::kUnknown:
      return "unknown";
    case InsnClass::kCount:
      break;
  }
  return "?";
}

bool writes_pc(InsnClass c) {
  switch (c) {
    case InsnClass::kAluPc:
    case InsnClass::kLoadPc:
    case InsnClass::kLoadMultiplePc:
    case InsnClass::kBranch:
    case InsnClass::kBranchLink:
    case InsnClass::kBranchIndirect:
    case InsnClass::kBranchCond:
    case InsnClass::kTableBranch:
      return true;
    default:
      return false;
  }
}

bool pipelines_after(const Decoded& previous, const Decoded& next) {
  if (previous.cls != InsnClass::kLoad) return false;
  if (next.cls != InsnClass::kLoad && next.cls != InsnClass::kStore) return false;
  return next.rn != previous.rt && next.rm != previous.rt;
}

bool dual_issues(const Decoded& first, const Decoded& second) {
  auto memory = [](InsnClass c) { return c == InsnClass::kLoad || c == InsnClass::kStore; };
  auto multiplies = [](InsnClass c) { return c == InsnClass::kMul || c == InsnClass::kMla || c == InsnClass::kDspMul; };
  auto single_cycle = [&](InsnClass c) { return c == InsnClass::kAlu || memory(c) || multiplies(c); };
  const bool second_ok = single_cycle(second.cls) || second.cls == InsnClass::kBranch ||
                         second.cls == InsnClass::kBranchCond || second.cls == InsnClass::kBranchLink;
  if (!single_cycle(first.cls) || !second_ok) return false;
  if (memory(first.cls) && memory(second.cls)) return false;
  if (multiplies(first.cls) && multiplies(second.cls)) return false;
  if ((first.writes & bit(kPc)) != 0) return false;
  return (first.writes & (second.reads | second.writes)) == 0;
}

}  // namespace cycles
