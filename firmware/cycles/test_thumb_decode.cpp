// SPDX-License-Identifier: MIT
// firmware/cycles/test_thumb_decode.cpp — checks the Thumb decoder of the cycle plugin.
//
//   test_thumb_decode                 the table below: encodings assembled by GNU as, each with
//                                     the class, transfer count and registers the Cortex-M
//                                     timing tables give its mnemonic
//   test_thumb_decode --objdump FILE  every instruction of `arm-none-eabi-objdump -d` output
//                                     (a firmware ELF): the decoder's class, register count
//                                     and registers against binutils' disassembly of the same
//                                     bytes, classified here from the mnemonic and operands
// Exit 0 when every instruction agrees, 1 otherwise (each disagreement printed), 2 on usage.
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "thumb_decode.hpp"

using cycles::Decoded;
using cycles::InsnClass;
using cycles::kNoReg;

namespace {

struct Row {
  uint16_t hw1, hw2;
  uint8_t size;
  const char* text;
  InsnClass cls;
  uint8_t regs, rt, rn, rm, rd, it_length;
};

// Assembled with arm-none-eabi-as -mcpu=cortex-m4 (ARMv7E-M, which includes ARMv6-M's 16-bit
// set); expected values from the mnemonic: regs counts the registers besides the PC.
const Row kTable[] = {
    {0x2005, 0x0000, 2, "movs r0, #5", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0x18d1, 0x0000, 2, "adds r1, r2, r3", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 1, 0},
    {0x1eec, 0x0000, 2, "subs r4, r5, #3", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 4, 0},
    {0x013a, 0x0000, 2, "lsls r2, r7, #4", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 2, 0},
    {0x2b0a, 0x0000, 2, "cmp r3, #10", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0x4588, 0x0000, 2, "cmp r8, r1", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0x46c8, 0x0000, 2, "mov r8, r9", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 8, 0},
    {0x449a, 0x0000, 2, "add r10, r3", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 10, 0},
    {0x46f7, 0x0000, 2, "mov pc, lr", InsnClass::kAluPc, 0, kNoReg, kNoReg, kNoReg, 15, 0},
    {0x449f, 0x0000, 2, "add pc, r3", InsnClass::kAluPc, 0, kNoReg, kNoReg, kNoReg, 15, 0},
    {0x435a, 0x0000, 2, "muls r2, r3, r2", InsnClass::kMul, 0, kNoReg, kNoReg, kNoReg, 2, 0},
    {0x4011, 0x0000, 2, "ands r1, r2", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 1, 0},
    {0x4211, 0x0000, 2, "tst r1, r2", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0x4248, 0x0000, 2, "rsbs r0, r1, #0", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0x6843, 0x0000, 2, "ldr r3, [r0, #4]", InsnClass::kLoad, 0, 3, 0, kNoReg, kNoReg, 0},
    {0x4902, 0x0000, 2, "ldr r1, [pc, #8]", InsnClass::kLoad, 0, 1, 15, kNoReg, kNoReg, 0},
    {0x9a03, 0x0000, 2, "ldr r2, [sp, #12]", InsnClass::kLoad, 0, 2, 13, kNoReg, kNoReg, 0},
    {0x5dac, 0x0000, 2, "ldrb r4, [r5, r6]", InsnClass::kLoad, 0, 4, 5, 6, kNoReg, 0},
    {0x5e88, 0x0000, 2, "ldrsh r0, [r1, r2]", InsnClass::kLoad, 0, 0, 1, 2, kNoReg, 0},
    {0x8877, 0x0000, 2, "ldrh r7, [r6, #2]", InsnClass::kLoad, 0, 7, 6, kNoReg, kNoReg, 0},
    {0x9301, 0x0000, 2, "str r3, [sp, #4]", InsnClass::kStore, 0, 3, 13, kNoReg, kNoReg, 0},
    {0x7051, 0x0000, 2, "strb r1, [r2, #1]", InsnClass::kStore, 0, 1, 2, kNoReg, kNoReg, 0},
    {0x52d1, 0x0000, 2, "strh r1, [r2, r3]", InsnClass::kStore, 0, 1, 2, 3, kNoReg, 0},
    {0xb570, 0x0000, 2, "push {r4, r5, r6, lr}", InsnClass::kStoreMultiple, 4, kNoReg, 13, kNoReg, kNoReg, 0},
    {0xbd70, 0x0000, 2, "pop {r4, r5, r6, pc}", InsnClass::kLoadMultiplePc, 3, kNoReg, 13, kNoReg, kNoReg, 0},
    {0xbc03, 0x0000, 2, "pop {r0, r1}", InsnClass::kLoadMultiple, 2, kNoReg, 13, kNoReg, kNoReg, 0},
    {0xc00e, 0x0000, 2, "stmia r0!, {r1, r2, r3}", InsnClass::kStoreMultiple, 3, kNoReg, 0, kNoReg, kNoReg, 0},
    {0xcc03, 0x0000, 2, "ldmia r4!, {r0, r1}", InsnClass::kLoadMultiple, 2, kNoReg, 4, kNoReg, kNoReg, 0},
    {0xcc11, 0x0000, 2, "ldmia r4, {r0, r4}", InsnClass::kLoadMultiple, 2, kNoReg, 4, kNoReg, kNoReg, 0},
    {0xd000, 0x0000, 2, "beq 1f", InsnClass::kBranchCond, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xe7ff, 0x0000, 2, "b 1f", InsnClass::kBranch, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0x4770, 0x0000, 2, "bx lr", InsnClass::kBranchIndirect, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0x4798, 0x0000, 2, "blx r3", InsnClass::kBranchIndirect, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xf7ff, 0xfffc, 4, "bl 1b", InsnClass::kBranchLink, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xb108, 0x0000, 2, "cbz r0, 2f", InsnClass::kBranchCond, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xb907, 0x0000, 2, "cbnz r7, 2f", InsnClass::kBranchCond, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xbf00, 0x0000, 2, "nop", InsnClass::kHint, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xb208, 0x0000, 2, "sxth r0, r1", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xb2da, 0x0000, 2, "uxtb r2, r3", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 2, 0},
    {0xba2c, 0x0000, 2, "rev r4, r5", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 4, 0},
    {0xb004, 0x0000, 2, "add sp, #16", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 13, 0},
    {0xb082, 0x0000, 2, "sub sp, #8", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 13, 0},
    {0xa802, 0x0000, 2, "add r0, sp, #8", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xa109, 0x0000, 2, "adr r1, 3f", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 1, 0},
    {0xbf00, 0x0000, 2, "nop", InsnClass::kHint, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xb672, 0x0000, 2, "cpsid i", InsnClass::kHint, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xbeab, 0x0000, 2, "bkpt 0xab", InsnClass::kTrap, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xdf00, 0x0000, 2, "svc 0", InsnClass::kTrap, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xde01, 0x0000, 2, "udf #1", InsnClass::kTrap, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xbf06, 0x0000, 2, "itte eq", InsnClass::kIt, 0, kNoReg, kNoReg, kNoReg, kNoReg, 3},
    {0x4608, 0x0000, 2, "moveq r0, r1", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0x4611, 0x0000, 2, "moveq r1, r2", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 1, 0},
    {0x461a, 0x0000, 2, "movne r2, r3", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 2, 0},
    {0xf3bf, 0x8f5f, 4, "dmb sy", InsnClass::kSystem, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xf3bf, 0x8f4f, 4, "dsb sy", InsnClass::kSystem, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xf3bf, 0x8f6f, 4, "isb sy", InsnClass::kSystem, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xf3ef, 0x8010, 4, "mrs r0, primask", InsnClass::kSystem, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xf380, 0x8810, 4, "msr primask, r0", InsnClass::kSystem, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xf8d0, 0x3004, 4, "ldr.w r3, [r0, #4]", InsnClass::kLoad, 0, 3, 0, kNoReg, kNoReg, 0},
    {0xf852, 0x3c04, 4, "ldr.w r3, [r2, #-4]", InsnClass::kLoad, 0, 3, 2, kNoReg, kNoReg, 0},
    {0xf852, 0x3b04, 4, "ldr r3, [r2], #4", InsnClass::kLoad, 0, 3, 2, kNoReg, kNoReg, 0},
    {0xf852, 0x3f04, 4, "ldr r3, [r2, #4]!", InsnClass::kLoad, 0, 3, 2, kNoReg, kNoReg, 0},
    {0xf852, 0x1023, 4, "ldr.w r1, [r2, r3, lsl #2]", InsnClass::kLoad, 0, 1, 2, 3, kNoReg, 0},
    {0xf992, 0x1001, 4, "ldrsb.w r1, [r2, #1]", InsnClass::kLoad, 0, 1, 2, kNoReg, kNoReg, 0},
    {0xf932, 0x1c02, 4, "ldrsh.w r1, [r2, #-2]", InsnClass::kLoad, 0, 1, 2, kNoReg, kNoReg, 0},
    {0xf85f, 0x5008, 4, "ldr.w r5, [pc, #-8]", InsnClass::kLoad, 0, 5, 15, kNoReg, kNoReg, 0},
    {0xf85d, 0xfb04, 4, "ldr pc, [sp], #4", InsnClass::kLoadPc, 0, 15, 13, kNoReg, kNoReg, 0},
    {0xf8c0, 0x3190, 4, "str.w r3, [r0, #400]", InsnClass::kStore, 0, 3, 0, kNoReg, kNoReg, 0},
    {0xf84d, 0x3d04, 4, "str r3, [sp, #-4]!", InsnClass::kStore, 0, 3, 13, kNoReg, kNoReg, 0},
    {0xf802, 0x3b01, 4, "strb.w r3, [r2], #1", InsnClass::kStore, 0, 3, 2, kNoReg, kNoReg, 0},
    {0xf825, 0x4016, 4, "strh.w r4, [r5, r6, lsl #1]", InsnClass::kStore, 0, 4, 5, 6, kNoReg, 0},
    {0xe9d0, 0x2302, 4, "ldrd r2, r3, [r0, #8]", InsnClass::kLoadDouble, 0, 2, 0, kNoReg, kNoReg, 0},
    {0xe96d, 0x2302, 4, "strd r2, r3, [sp, #-8]!", InsnClass::kStoreDouble, 0, 2, 13, kNoReg, kNoReg, 0},
    {0xe850, 0x1f00, 4, "ldrex r1, [r0]", InsnClass::kLoad, 0, 1, 0, kNoReg, kNoReg, 0},
    {0xe840, 0x1200, 4, "strex r2, r1, [r0]", InsnClass::kStore, 0, 1, 0, kNoReg, kNoReg, 0},
    {0xe8d0, 0x1f4f, 4, "ldrexb r1, [r0]", InsnClass::kLoad, 0, 1, 0, kNoReg, kNoReg, 0},
    {0xe8c0, 0x1f52, 4, "strexh r2, r1, [r0]", InsnClass::kStore, 0, 1, 0, kNoReg, kNoReg, 0},
    {0xe92d, 0x41f0, 4, "push.w {r4, r5, r6, r7, r8, lr}", InsnClass::kStoreMultiple, 6, kNoReg, 13, kNoReg, kNoReg, 0},
    {0xe8bd, 0x81f0, 4, "pop.w {r4, r5, r6, r7, r8, pc}", InsnClass::kLoadMultiplePc, 5, kNoReg, 13, kNoReg, kNoReg, 0},
    {0xe8b0, 0x001e, 4, "ldmia.w r0!, {r1, r2, r3, r4}", InsnClass::kLoadMultiple, 4, kNoReg, 0, kNoReg, kNoReg, 0},
    {0xe920, 0x003e, 4, "stmdb r0!, {r1, r2, r3, r4, r5}", InsnClass::kStoreMultiple, 5, kNoReg, 0, kNoReg, kNoReg, 0},
    {0xe910, 0x0006, 4, "ldmdb r0, {r1, r2}", InsnClass::kLoadMultiple, 2, kNoReg, 0, kNoReg, kNoReg, 0},
    {0xe8df, 0xf003, 4, "tbb [pc, r3]", InsnClass::kTableBranch, 0, kNoReg, 15, 3, kNoReg, 0},
    {0xe8df, 0xf013, 4, "tbh [pc, r3, lsl #1]", InsnClass::kTableBranch, 0, kNoReg, 15, 3, kNoReg, 0},
    {0xeb01, 0x00c2, 4, "add.w r0, r1, r2, lsl #3", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xf511, 0x7080, 4, "adds.w r0, r1, #0x100", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xf001, 0x20ff, 4, "and r0, r1, #0xff00ff00", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xf5b0, 0x7f7a, 4, "cmp.w r0, #1000", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xebb0, 0x0f81, 4, "cmp.w r0, r1, lsl #2", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xf010, 0x0f01, 4, "tst.w r0, #1", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xea90, 0x0f01, 4, "teq r0, r1", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xeb10, 0x0f01, 4, "cmn.w r0, r1", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xea4f, 0x00d1, 4, "mov.w r0, r1, lsr #3", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xf06f, 0x0007, 4, "mvn r0, #7", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xea61, 0x0002, 4, "orn r0, r1, r2", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xf241, 0x2034, 4, "movw r0, #0x1234", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xf2c5, 0x6078, 4, "movt r0, #0x5678", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xf602, 0x71ff, 4, "addw r1, r2, #0xfff", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 1, 0},
    {0xf2ad, 0x0110, 4, "subw r1, sp, #0x10", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 1, 0},
    {0xf3c1, 0x00c4, 4, "ubfx r0, r1, #3, #5", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xf341, 0x00c4, 4, "sbfx r0, r1, #3, #5", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xf361, 0x100b, 4, "bfi r0, r1, #4, #8", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xf36f, 0x100b, 4, "bfc r0, #4, #8", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xf301, 0x000f, 4, "ssat r0, #16, r1", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xf381, 0x0008, 4, "usat r0, #8, r1", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfa01, 0xf002, 4, "lsl.w r0, r1, r2", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfa51, 0xf002, 4, "asrs.w r0, r1, r2", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfa01, 0xf082, 4, "sxtah r0, r1, r2", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfa1f, 0xf081, 4, "uxth.w r0, r1", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfab1, 0xf081, 4, "clz r0, r1", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfa91, 0xf0a1, 4, "rbit r0, r1", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfa91, 0xf091, 4, "rev16.w r0, r1", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfa82, 0xf081, 4, "qadd r0, r1, r2", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfa81, 0xf042, 4, "uadd8 r0, r1, r2", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfaa1, 0xf082, 4, "sel r0, r1, r2", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfb71, 0xf002, 4, "usad8 r0, r1, r2", InsnClass::kAlu, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfb01, 0xf002, 4, "mul r0, r1, r2", InsnClass::kMul, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfb01, 0x3002, 4, "mla r0, r1, r2, r3", InsnClass::kMla, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfb01, 0x3012, 4, "mls r0, r1, r2, r3", InsnClass::kMla, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfb11, 0xf002, 4, "smulbb r0, r1, r2", InsnClass::kDspMul, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfb11, 0x3012, 4, "smlabt r0, r1, r2, r3", InsnClass::kDspMul, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfb31, 0xf002, 4, "smulwb r0, r1, r2", InsnClass::kDspMul, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfb21, 0xf002, 4, "smuad r0, r1, r2", InsnClass::kDspMul, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfb21, 0x3002, 4, "smlad r0, r1, r2, r3", InsnClass::kDspMul, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfb51, 0xf002, 4, "smmul r0, r1, r2", InsnClass::kDspMul, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfb51, 0x3002, 4, "smmla r0, r1, r2, r3", InsnClass::kDspMul, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfb82, 0x0103, 4, "smull r0, r1, r2, r3", InsnClass::kMulLong, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfba6, 0x4507, 4, "umull r4, r5, r6, r7", InsnClass::kMulLong, 0, kNoReg, kNoReg, kNoReg, 4, 0},
    {0xfbc2, 0x0103, 4, "smlal r0, r1, r2, r3", InsnClass::kMlaLong, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfbe2, 0x0103, 4, "umlal r0, r1, r2, r3", InsnClass::kMlaLong, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfbe2, 0x0163, 4, "umaal r0, r1, r2, r3", InsnClass::kMlaLong, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfbc2, 0x0183, 4, "smlalbb r0, r1, r2, r3", InsnClass::kMlaLong, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfbc2, 0x01c3, 4, "smlald r0, r1, r2, r3", InsnClass::kMlaLong, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfb91, 0xf0f2, 4, "sdiv r0, r1, r2", InsnClass::kDiv, 0, kNoReg, kNoReg, kNoReg, 0, 0},
    {0xfbb4, 0xf3f5, 4, "udiv r3, r4, r5", InsnClass::kDiv, 0, kNoReg, kNoReg, kNoReg, 3, 0},
    {0xf000, 0x8002, 4, "beq.w 4f", InsnClass::kBranchCond, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xf000, 0xb800, 4, "b.w 4f", InsnClass::kBranch, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xf7ff, 0xfffe, 4, "bl 4b", InsnClass::kBranchLink, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xf3af, 0x8000, 4, "nop.w", InsnClass::kHint, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xf890, 0xf004, 4, "pld [r0, #4]", InsnClass::kHint, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xf3bf, 0x8f2f, 4, "clrex", InsnClass::kSystem, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xee30, 0x0a81, 4, "vadd.f32 s0, s1, s2", InsnClass::kFpu, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xed90, 0x0a00, 4, "vldr s0, [r0]", InsnClass::kFpu, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xee10, 0x0a10, 4, "vmov r0, s0", InsnClass::kFpu, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
    {0xf7f0, 0xa002, 4, "udf.w #2", InsnClass::kTrap, 0, kNoReg, kNoReg, kNoReg, kNoReg, 0},
};

int check_table() {
  int failures = 0;
  for (const Row& r : kTable) {
    const Decoded d = cycles::decode(r.hw1, r.hw2);
    const bool ok = d.size == r.size && d.cls == r.cls && d.regs == r.regs && d.rt == r.rt && d.rn == r.rn &&
                    d.rm == r.rm && d.rd == r.rd && d.it_length == r.it_length;
    if (!ok) {
      ++failures;
      std::printf(
          "FAIL %04x %04x %-32s expected %s size %u regs %u rt %u rn %u rm %u rd %u it %u, decoded %s size %u regs %u "
          "rt %u rn %u rm %u rd %u it %u\n",
          r.hw1, r.hw2, r.text, cycles::class_name(r.cls), r.size, r.regs, r.rt, r.rn, r.rm, r.rd, r.it_length,
          cycles::class_name(d.cls), d.size, d.regs, d.rt, d.rn, d.rm, d.rd, d.it_length);
    }
  }
  // The pairing rules, on the examples of the Cortex-M4 TRM ("Load/store timings") and on
  // register dependencies.
  auto dec = [](uint16_t hw1, uint16_t hw2 = 0) { return cycles::decode(hw1, hw2); };
  struct Pair {
    const char* text;
    Decoded first, second;
    bool pipelined, dual;
  };
  const Pair pairs[] = {
      {"ldr r0, [r1]; ldr r1, [r2]", dec(0x6808), dec(0x6811), true, false},
      {"ldr r0, [r1, r2]; str r0, [r3, #20]", dec(0x5888), dec(0x6158), true, false},
      {"ldr r0, [r1]; ldr r2, [r0]: address from the load", dec(0x6808), dec(0x6802), false, false},
      {"str r0, [r1]; ldr r2, [r3]: nothing pipelines after a store", dec(0x6008), dec(0x681a), false, false},
      {"adds r0, #1; adds r2, #1", dec(0x3001), dec(0x3201), false, true},
      {"adds r0, #1; adds r0, #1: dependent", dec(0x3001), dec(0x3001), false, false},
      {"adds r0, #1; ldr r2, [r3]", dec(0x3001), dec(0x681a), false, true},
      {"adds r3, #1; ldr r2, [r3]: the address is the sum", dec(0x3301), dec(0x681a), false, false},
      {"muls r2, r3; muls r0, r1: one multiplier", dec(0x435a), dec(0x4348), false, false},
      {"adds r0, #1; bne: a branch second", dec(0x3001), dec(0xd1fe), false, true},
      {"bx lr; adds r0, #1: a branch first", dec(0x4770), dec(0x3001), false, false},
  };
  for (const Pair& p : pairs) {
    const bool pipelined = cycles::pipelines_after(p.first, p.second);
    const bool dual = cycles::dual_issues(p.first, p.second);
    if (pipelined != p.pipelined || dual != p.dual) {
      ++failures;
      std::printf("FAIL %s: pipelined %d (expected %d), dual issue %d (expected %d)\n", p.text, pipelined, p.pipelined,
                  dual, p.dual);
    }
  }
  const size_t n = sizeof kTable / sizeof kTable[0];
  std::printf("%zu encodings and %zu pairs: %d disagreements\n", n, sizeof pairs / sizeof pairs[0], failures);
  return failures == 0 ? 0 : 1;
}

// ---- the objdump oracle --------------------------------------------------------------------

uint8_t register_number(std::string r) {
  static const std::map<std::string, uint8_t> names = {{"sb", 9},  {"sl", 10}, {"fp", 11}, {"ip", 12},
                                                       {"sp", 13}, {"lr", 14}, {"pc", 15}};
  while (!r.empty() && (r.back() == '!' || r.back() == ',' || r.back() == ']' || r.back() == '}')) r.pop_back();
  while (!r.empty() && (r.front() == '[' || r.front() == '{')) r.erase(r.begin());
  if (auto it = names.find(r); it != names.end()) return it->second;
  if (r.size() >= 2 && r[0] == 'r' && std::isdigit(static_cast<unsigned char>(r[1]))) {
    const int v = std::atoi(r.c_str() + 1);
    if (v >= 0 && v <= 15) return static_cast<uint8_t>(v);
  }
  return kNoReg;
}

// Operands split at top-level commas (a register list or an address stays one operand).
std::vector<std::string> split_operands(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char c : s) {
    if (c == '@' || c == ';') break;  // objdump's comment
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    if (!(cur.empty() && c == ' ')) cur += c;
  }
  while (!cur.empty() && cur.back() == ' ') cur.pop_back();
  if (!cur.empty()) out.push_back(cur);
  return out;
}

// Registers named in a list operand "{r4, r5, lr}" (ranges "r4-r7" too), the PC not counted;
// *pc tells whether it was there.
unsigned count_list(const std::string& list, bool* pc) {
  unsigned n = 0;
  *pc = false;
  std::string inner = list.substr(list.find('{') + 1);
  inner = inner.substr(0, inner.find('}'));
  for (const std::string& item : split_operands(inner)) {
    const size_t dash = item.find('-');
    if (dash != std::string::npos) {
      const uint8_t a = register_number(item.substr(0, dash)), b = register_number(item.substr(dash + 1));
      for (unsigned r = a; r <= b; ++r) {
        if (r == 15) {
          *pc = true;
        } else {
          ++n;
        }
      }
    } else if (register_number(item) == 15) {
      *pc = true;
    } else {
      ++n;
    }
  }
  return n;
}

const std::set<std::string> kConditions = {"eq", "ne", "cs", "hs", "cc", "lo", "mi", "pl", "vs",
                                           "vc", "hi", "ls", "ge", "lt", "gt", "le", "al"};

// The timing class of a base mnemonic (no condition, no flag-setting s, no .w/.n), or kCount
// for a mnemonic this oracle does not know.
InsnClass base_class(const std::string& m) {
  static const std::set<std::string> alu = {
      "mov",    "mvn",    "add",    "adc",    "sub",     "sbc",     "rsb",     "neg",     "and",   "orr",    "orn",
      "eor",    "bic",    "lsl",    "lsr",    "asr",     "ror",     "rrx",     "cmp",     "cmn",   "tst",    "teq",
      "adr",    "addw",   "subw",   "movw",   "movt",    "sxtb",    "sxth",    "uxtb",    "uxth",  "sxtab",  "sxtah",
      "uxtab",  "uxtah",  "sxtb16", "uxtb16", "sxtab16", "uxtab16", "rev",     "rev16",   "revsh", "rbit",   "clz",
      "bfi",    "bfc",    "ubfx",   "sbfx",   "ssat",    "usat",    "ssat16",  "usat16",  "sel",   "qadd",   "qsub",
      "qdadd",  "qdsub",  "usad8",  "usada8", "pkhbt",   "pkhtb",   "sadd8",   "uadd8",   "qadd8", "uqadd8", "shadd8",
      "uhadd8", "sadd16", "uadd16", "qadd16", "uqadd16", "shadd16", "uhadd16", "ssub8",   "usub8", "qsub8",  "uqsub8",
      "shsub8", "uhsub8", "ssub16", "usub16", "qsub16",  "uqsub16", "shsub16", "uhsub16", "sasx",  "uasx",   "qasx",
      "uqasx",  "shasx",  "uhasx",  "ssax",   "usax",    "qsax",    "uqsax",   "shsax",   "uhsax"};
  static const std::set<std::string> load = {"ldr",    "ldrb", "ldrh",  "ldrsb", "ldrsh",  "ldrex", "ldrexb",
                                             "ldrexh", "ldrt", "ldrbt", "ldrht", "ldrsbt", "ldrsht"};
  static const std::set<std::string> store = {"str",    "strb", "strh",  "strex", "strexb",
                                              "strexh", "strt", "strbt", "strht"};
  static const std::set<std::string> dsp = {"smulbb", "smulbt", "smultb", "smultt", "smlabb", "smlabt", "smlatb",
                                            "smlatt", "smulwb", "smulwt", "smlawb", "smlawt", "smuad",  "smuadx",
                                            "smlad",  "smladx", "smusd",  "smusdx", "smlsd",  "smlsdx", "smmul",
                                            "smmulr", "smmla",  "smmlar", "smmls",  "smmlsr"};
  static const std::set<std::string> mla_long = {"umlal",   "smlal",  "umaal",   "smlalbb", "smlalbt", "smlaltb",
                                                 "smlaltt", "smlald", "smlaldx", "smlsld",  "smlsldx"};
  if (alu.count(m)) return InsnClass::kAlu;
  if (load.count(m)) return InsnClass::kLoad;
  if (store.count(m)) return InsnClass::kStore;
  if (dsp.count(m)) return InsnClass::kDspMul;
  if (mla_long.count(m)) return InsnClass::kMlaLong;
  if (m == "ldrd") return InsnClass::kLoadDouble;
  if (m == "strd") return InsnClass::kStoreDouble;
  if (m == "ldm" || m == "ldmia" || m == "ldmfd" || m == "ldmdb" || m == "ldmea" || m == "pop")
    return InsnClass::kLoadMultiple;
  if (m == "stm" || m == "stmia" || m == "stmea" || m == "stmdb" || m == "stmfd" || m == "push")
    return InsnClass::kStoreMultiple;
  if (m == "b") return InsnClass::kBranch;
  if (m == "bl") return InsnClass::kBranchLink;
  if (m == "bx" || m == "blx") return InsnClass::kBranchIndirect;
  if (m == "cbz" || m == "cbnz") return InsnClass::kBranchCond;
  if (m == "tbb" || m == "tbh") return InsnClass::kTableBranch;
  if (m == "mul") return InsnClass::kMul;
  if (m == "mla" || m == "mls") return InsnClass::kMla;
  if (m == "umull" || m == "smull") return InsnClass::kMulLong;
  if (m == "udiv" || m == "sdiv") return InsnClass::kDiv;
  if (m == "nop" || m == "yield" || m == "wfe" || m == "wfi" || m == "sev" || m == "cpsid" || m == "cpsie" ||
      m == "pld" || m == "pli")
    return InsnClass::kHint;
  if (m == "mrs" || m == "msr" || m == "dmb" || m == "dsb" || m == "isb" || m == "clrex") return InsnClass::kSystem;
  if (m == "svc" || m == "bkpt" || m == "udf") return InsnClass::kTrap;
  if (m.size() >= 2 && m[0] == 'i' && m[1] == 't' && m.find_first_not_of("te", 1) == std::string::npos)
    return InsnClass::kIt;
  return InsnClass::kCount;
}

// The class of a full mnemonic: tries it as it is, without a condition suffix (b<cond> is a
// conditional branch), without a trailing s, and without both.
InsnClass mnemonic_class(std::string m) {
  const size_t dot = m.find('.');
  if (dot != std::string::npos) m = m.substr(0, dot);
  if (!m.empty() && m[0] == 'v') return InsnClass::kFpu;
  if (InsnClass c = base_class(m); c != InsnClass::kCount) return c;
  auto strip_condition = [](const std::string& s, std::string* base) {
    if (s.size() > 2 && kConditions.count(s.substr(s.size() - 2))) {
      *base = s.substr(0, s.size() - 2);
      return true;
    }
    return false;
  };
  std::string base;
  if (strip_condition(m, &base)) {
    if (base == "b") return InsnClass::kBranchCond;
    if (InsnClass c = base_class(base); c != InsnClass::kCount) return c;
  }
  if (m.size() > 1 && m.back() == 's') {
    const std::string no_s = m.substr(0, m.size() - 1);
    if (InsnClass c = base_class(no_s); c != InsnClass::kCount) return c;
    if (strip_condition(no_s, &base))
      if (InsnClass c = base_class(base); c != InsnClass::kCount) return c;
  }
  if (strip_condition(m, &base) && base.size() > 1 && base.back() == 's')
    if (InsnClass c = base_class(base.substr(0, base.size() - 1)); c != InsnClass::kCount) return c;
  return InsnClass::kCount;
}

struct Expected {
  InsnClass cls = InsnClass::kCount;
  int regs = -1, rt = -1, rn = -1, rm = -1, rd = -1, it_length = -1;  // -1: not checked
};

Expected from_objdump(const std::string& mnemonic, const std::string& operand_text) {
  Expected e;
  if (mnemonic == "nop" && operand_text.find("(mov r8, r8)") != std::string::npos) {
    e.cls = InsnClass::kAlu;  // the ARMv6-M padding, a move
    e.rd = 8;
    return e;
  }
  e.cls = mnemonic_class(mnemonic);
  const std::vector<std::string> ops = split_operands(operand_text);
  auto op_reg = [&](size_t i) { return i < ops.size() ? register_number(ops[i]) : kNoReg; };
  const std::string base = mnemonic.substr(0, mnemonic.find('.'));
  switch (e.cls) {
    case InsnClass::kAlu:
      if (base.rfind("cmp", 0) == 0 || base.rfind("cmn", 0) == 0 || base.rfind("tst", 0) == 0 ||
          base.rfind("teq", 0) == 0) {
        e.rd = kNoReg;
      } else {
        e.rd = op_reg(0);
      }
      if (e.rd == 15) e.cls = InsnClass::kAluPc;
      break;
    case InsnClass::kMul:
    case InsnClass::kMla:
    case InsnClass::kMulLong:
    case InsnClass::kMlaLong:
    case InsnClass::kDspMul:
    case InsnClass::kDiv:
      e.rd = op_reg(0);
      break;
    case InsnClass::kLoad:
    case InsnClass::kStore: {
      const bool exclusive_store = base.rfind("strex", 0) == 0;
      const size_t t = exclusive_store ? 1 : 0;  // STREX Rd, Rt, [Rn]
      e.rt = op_reg(t);
      const std::vector<std::string> addr = t + 1 < ops.size() ? split_operands(ops[t + 1].substr(1)) : ops;
      e.rn = addr.empty() ? kNoReg : register_number(addr[0]);
      e.rm = addr.size() > 1 && addr[1].find('#') == std::string::npos ? register_number(addr[1]) : kNoReg;
      if (e.cls == InsnClass::kLoad && e.rt == 15) e.cls = InsnClass::kLoadPc;
      break;
    }
    case InsnClass::kLoadDouble:
    case InsnClass::kStoreDouble:
      e.rt = op_reg(0);
      e.rn = ops.size() > 2 ? register_number(split_operands(ops[2].substr(1))[0]) : kNoReg;
      break;
    case InsnClass::kLoadMultiple:
    case InsnClass::kStoreMultiple: {
      bool pc = false;
      e.regs = static_cast<int>(count_list(ops.empty() ? std::string() : ops.back(), &pc));
      if (pc && e.cls == InsnClass::kLoadMultiple) e.cls = InsnClass::kLoadMultiplePc;
      break;
    }
    case InsnClass::kIt:
      e.it_length = static_cast<int>(base.size()) - 1;
      break;
    default:
      break;
  }
  return e;
}

int check_objdump(std::istream& in, const char* name) {
  std::string line;
  size_t checked = 0, data = 0;
  int failures = 0;
  std::map<std::string, size_t> per_class;
  cycles::ItBlock it_block;
  while (std::getline(in, line)) {
    // "   1c:\t6843      \tldr\tr3, [r0, #4]"
    const size_t c1 = line.find(":\t");
    if (c1 == std::string::npos || line.empty() || line[0] != ' ') continue;
    const size_t t2 = line.find('\t', c1 + 2);
    if (t2 == std::string::npos) continue;
    std::string hex = line.substr(c1 + 2, t2 - c1 - 2);
    while (!hex.empty() && hex.back() == ' ') hex.pop_back();
    std::string rest = line.substr(t2 + 1);
    const size_t t3 = rest.find('\t');
    const std::string mnemonic = rest.substr(0, t3);
    const std::string operands = t3 == std::string::npos ? std::string() : rest.substr(t3 + 1);
    if (mnemonic.empty() || mnemonic[0] == '.' || !(hex.size() == 4 || hex.size() == 9)) {
      ++data;  // .word, .short: literal pools
      it_block.reset();
      continue;
    }
    const auto hw1 = static_cast<uint16_t>(std::strtoul(hex.substr(0, 4).c_str(), nullptr, 16));
    const auto hw2 = static_cast<uint16_t>(hex.size() == 9 ? std::strtoul(hex.substr(5, 4).c_str(), nullptr, 16) : 0);
    const Decoded d = it_block.next(cycles::decode(hw1, hw2));
    const Expected e = from_objdump(mnemonic, operands);
    ++checked;
    ++per_class[cycles::class_name(d.cls)];
    std::string why;
    if (e.cls == InsnClass::kCount) why += " (this oracle does not know the mnemonic)";
    if (d.size != (hex.size() == 9 ? 4 : 2)) why += " size";
    if (e.cls != d.cls) why += " class";
    if (e.regs >= 0 && e.regs != d.regs) why += " regs";
    if (e.rt >= 0 && e.rt != d.rt) why += " rt";
    if (e.rn >= 0 && e.rn != d.rn) why += " rn";
    if (e.rm >= 0 && e.rm != d.rm) why += " rm";
    if (e.rd >= 0 && e.rd != d.rd) why += " rd";
    if (e.it_length >= 0 && e.it_length != d.it_length) why += " it";
    if (!why.empty()) {
      ++failures;
      if (failures <= 40)
        std::printf("FAIL %s\t%s %s: decoded %s (regs %u rt %u rn %u rm %u rd %u); differs in%s\n", hex.c_str(),
                    mnemonic.c_str(), operands.c_str(), cycles::class_name(d.cls), d.regs, d.rt, d.rn, d.rm, d.rd,
                    why.c_str());
    }
  }
  std::printf("%s: %zu instructions checked against objdump (%zu data words skipped), %d disagreements\n", name,
              checked, data, failures);
  for (const auto& [cls, n] : per_class) std::printf("  %-18s %zu\n", cls.c_str(), n);
  if (checked == 0) {
    std::printf("no instructions in %s: not an objdump -d listing\n", name);
    return 1;
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::printf(
        "Usage: test_thumb_decode [--objdump FILE]\n"
        "Without arguments: checks the decoder on a table of known encodings. With --objdump FILE\n"
        "(the output of arm-none-eabi-objdump -d, '-' for stdin): checks every instruction in it\n"
        "against binutils' mnemonic and operands. Exit 0 when all agree, 1 otherwise.\n");
    return 0;
  }
  if (argc == 1) return check_table();
  if (argc == 3 && std::strcmp(argv[1], "--objdump") == 0) {
    if (std::strcmp(argv[2], "-") == 0) return check_objdump(std::cin, "stdin");
    std::ifstream f(argv[2]);
    if (!f) {
      std::fprintf(stderr, "test_thumb_decode: cannot read %s\n", argv[2]);
      return 2;
    }
    return check_objdump(f, argv[2]);
  }
  std::fprintf(stderr, "test_thumb_decode: unknown arguments (try --help)\n");
  return 2;
}
