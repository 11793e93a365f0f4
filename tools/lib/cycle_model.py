# SPDX-License-Identifier: MIT
"""Cycle models of the Cortex-M cores fixshade runs on, from the instruction timings their
technical reference manuals document, applied to the event counts of the QEMU plugin
(firmware/cycles/cycle_plugin.cpp; classes in firmware/cycles/thumb_decode.hpp).

An estimate is three numbers: nominal, low and high. Where a manual gives a range (a pipeline
refill P of 1-3 cycles, a divide of 2-12, a long multiply of 3-5 on the M3) the nominal value is
the one explained below and low/high take every such term at its least and its most. None of
the three models flash wait states, caches, the bus matrix, DMA or interrupt contention: they
are the core's cycles with zero-wait-state memory (on the boards named, code and data in
tightly coupled or zero-wait RAM).

The rules, per core (N = registers transferred by LDM/STM/PUSH/POP, the PC not counted):

Cortex-M0+ (TRM "Instruction set summary"): ALU 1; MOV/ADD to PC 2; LDR/STR (any form) 2;
LDM/STM/PUSH/POP 1+N; POP with PC 3+N; B 2; BL 3; BX/BLX 2; B<cond> 2 taken, 1 not; MULS 1
(the single-cycle multiplier option, which the RP2040 has; the small multiplier takes 32);
MRS/MSR/DMB/DSB/ISB 3; NOP, CPS, hints 1.
Cortex-M0 (TRM, same table): as the M0+ except MOV/ADD to PC 3, POP with PC 4+N, B 3, BL 4,
BX/BLX 3, B<cond> 3 taken, MRS/MSR/barriers 4; MULS 1 (single-cycle multiplier assumed, as for
the M0+).
Cortex-M3 (TRM "Cortex-M3 instruction set summary"): ALU 1; LDR/STR 2, but 1 when pipelined
(a single load or store right after a single LDR whose result it does not use as an address,
M4 TRM "Load/store timings"); LDRD/STRD 1+N = 3; LDM/STM 1+N, with PC 1+N+P; branches 1+P
(B<cond> not taken 1); TBB/TBH 3+P (two cycles of load, one of add, the refill); LDR to PC
2+P; MOV/ADD to PC 1+P; MUL 1, MLA/MLS 2, UMULL/SMULL 3-5 (nominal 4), UMLAL/SMLAL 4-7
(nominal 5.5), UDIV/SDIV 2-12 (nominal 7, the manuals' early termination depends on the
operands, which the plugin cannot see); IT 1 (it can be folded into the previous instruction:
low 0); MRS/MSR/barriers 1-4 (nominal 2).
P, the pipeline refill, is 1-3 (the TRM: "depending on the alignment and width of the target
instruction, and whether the processor manages to speculate the address early"). Nominal: 1 for
a direct branch (B, BL, B<cond>, CBZ/CBNZ: the target is known at decode), 2 for a branch to a
register (BX, BLX, MOV/ADD PC), 3 for a target loaded from memory (LDR PC, POP/LDM with PC,
TBB/TBH, as the M4 TRM counts for LDR PC: "two cycles for the load, and three cycles for the
pipeline reload"), plus 1 when the target is a 32-bit instruction at an address that is not a
multiple of 4, at most 3.
Cortex-M4 (TRM "Cortex-M4 instruction set summary"): as the M3 except MLA/MLS, UMULL/SMULL,
UMLAL/SMLAL/UMAAL and the DSP multiplies 1; FPU instructions 1 (VDIV/VSQRT 14; the library
uses none).
Cortex-M7: Arm publishes no cycle table. The model is the M4's with single loads and stores at
1 cycle (the M7's load/store unit issues one per cycle) and one cycle less for every
instruction that dual-issues with the one before it by the rule of thumb_decode.hpp (ALU, single
load/store, 32-bit multiply, a branch as the second of a pair; at most one memory access and
one multiply per pair; no register dependency). It is crude: the real rules also depend on the
shifter and flag use, on which register-file ports the pair needs and on the branch predictor
(a predicted branch can cost no cycle, a mispredicted one about eight); loads have a two-cycle
result latency the model ignores; LDM/STM move 64 bits per cycle on the M7, the model 32.
Its low bound takes every pair and P = 1, its high bound no pairing and the M4's loads.
"""

# Classes the plugin reports (thumb_decode.hpp: class_name()).
CLASSES = ["alu", "alu_pc", "load", "load_pc", "store", "load_double", "store_double", "load_multiple",
           "load_multiple_pc", "store_multiple", "branch", "branch_link", "branch_indirect", "branch_cond",
           "table_branch", "mul", "mla", "mul_long", "mla_long", "dsp_mul", "div", "it", "hint", "system", "trap",
           "fpu", "unknown"]
FIELDS = ["n", "regs", "taken", "unaligned", "pipelined", "dual"]

# The boards the estimate names: target → (core, board, clock in Hz).
BOARDS = {
    "m0": ("Cortex-M0", "nRF51822 (BBC micro:bit)", 16_000_000),
    "m0plus": ("Cortex-M0+", "RP2040", 133_000_000),
    "m3": ("Cortex-M3", "STM32F103", 72_000_000),
    "m4f": ("Cortex-M4F", "STM32F407", 168_000_000),
    "m7": ("Cortex-M7", "i.MX RT1062 (Teensy 4)", 600_000_000),
}

# Pipeline refill P by how the branch target is obtained (M3/M4/M7).
_DIRECT = ("branch", "branch_link", "branch_cond")
_REGISTER = ("branch_indirect", "alu_pc")
_LOADED = ("load_pc", "load_multiple_pc", "table_branch")


def _refill(cls, c, bound):
    """Cycles of pipeline refill for the taken branches of class cls (counts c)."""
    taken, unaligned = c["taken"], c["unaligned"]
    if bound == "low":
        return taken * 1
    if bound == "high":
        return taken * 3
    base = 1 if cls in _DIRECT else 2 if cls in _REGISTER else 3
    return taken * base + (unaligned if base < 3 else 0)


def _armv6m(cls, c, bound, m0):
    """Cortex-M0 (m0=True) and M0+ cycles of class cls."""
    n, regs, taken = c["n"], c["regs"], c["taken"]
    slow = 1 if m0 else 0  # the M0's taken branches take one cycle more (3-stage pipeline)
    if cls in ("alu", "hint", "trap", "unknown"):
        return n
    if cls == "alu_pc":
        return n * (2 + slow)
    if cls in ("load", "store"):
        return 2 * n
    if cls in ("load_multiple", "store_multiple"):
        return n + regs
    if cls == "load_multiple_pc":
        return (3 + slow) * n + regs
    if cls == "branch":
        return (2 + slow) * n
    if cls == "branch_link":
        return (3 + slow) * n
    if cls == "branch_indirect":
        return (2 + slow) * n
    if cls == "branch_cond":
        return (2 + slow) * taken + (n - taken)
    if cls == "mul":
        return n
    if cls == "system":
        return (3 + slow) * n
    raise ValueError("class %s does not exist on ARMv6-M" % cls)


def _armv7m(cls, c, bound, core):
    """Cortex-M3, M4 and M7 cycles of class cls."""
    n, regs, taken, pipelined, dual = c["n"], c["regs"], c["taken"], c["pipelined"], c["dual"]
    m3 = core == "m3"
    m7 = core == "m7"
    not_taken = n - taken
    if cls in ("alu", "hint", "trap", "unknown", "fpu"):
        cycles = n
    elif cls == "it":
        cycles = 0 if bound == "low" else n
    elif cls in ("load", "store"):
        if m7 and bound != "high":
            cycles = n
        else:
            cycles = 2 * n - pipelined
    elif cls in ("load_double", "store_double"):
        cycles = 3 * n
    elif cls in ("load_multiple", "store_multiple"):
        cycles = n + regs
    elif cls == "load_multiple_pc":
        cycles = n + regs + _refill(cls, c, bound)
    elif cls == "load_pc":
        cycles = 2 * taken + _refill(cls, c, bound) + not_taken
    elif cls in ("branch", "branch_link", "branch_indirect", "branch_cond", "alu_pc"):
        cycles = taken + _refill(cls, c, bound) + not_taken
    elif cls == "table_branch":
        cycles = 3 * taken + _refill(cls, c, bound) + not_taken
    elif cls == "mul":
        cycles = n
    elif cls == "mla":
        cycles = 2 * n if m3 else n
    elif cls == "mul_long":
        cycles = {"low": 3, "nominal": 4, "high": 5}[bound] * n if m3 else n
    elif cls == "mla_long":
        cycles = {"low": 4, "nominal": 5.5, "high": 7}[bound] * n if m3 else n
    elif cls == "dsp_mul":
        if m3:
            raise ValueError("class dsp_mul does not exist on ARMv7-M (Cortex-M3)")
        cycles = n
    elif cls == "div":
        cycles = {"low": 2, "nominal": 7, "high": 12}[bound] * n
    elif cls == "system":
        cycles = {"low": 1, "nominal": 2, "high": 4}[bound] * n
    else:
        raise ValueError("unknown class %s" % cls)
    if m7 and bound != "high":
        cycles -= dual
    return cycles


def class_cycles(core, cls, c, bound="nominal"):
    """Cycles of one class's counts c (a dict of FIELDS) on core ("m0", "m0plus", "m3", "m4f",
    "m7"); bound is "nominal", "low" or "high"."""
    if core in ("m0", "m0plus"):
        return _armv6m(cls, c, bound, core == "m0")
    if core in ("m3", "m4f", "m7"):
        return _armv7m(cls, c, bound, core)
    raise ValueError("unknown core %s" % core)


def estimate(core, counts):
    """counts: {class: {field: value}}. Returns {"nominal", "low", "high": cycles, "by_class":
    {class: nominal cycles}, "instructions": executed instructions}."""
    out = {"by_class": {}, "instructions": sum(c["n"] for c in counts.values())}
    for bound in ("nominal", "low", "high"):
        total = 0
        for cls, c in counts.items():
            cyc = class_cycles(core, cls, c, bound)
            total += cyc
            if bound == "nominal":
                out["by_class"][cls] = cyc
        out[bound] = total
    return out


def rules_table():
    """The cycles per class as Markdown, one column per core: a single instruction of each
    class (N registers, P refill), taken where it branches."""
    rows = [
        ("ALU, MOV, shifts, extends", "1", "1", "1", "1", "1 (pairs: 0.5)"),
        ("MOV/ADD to PC", "3", "2", "1+P", "1+P", "1+P"),
        ("LDR, STR (single)", "2", "2", "2, pipelined 1", "2, pipelined 1", "1 (pairs: 0.5)"),
        ("LDRD, STRD", "–", "–", "3", "3", "3"),
        ("LDM, STM, PUSH, POP", "1+N", "1+N", "1+N", "1+N", "1+N"),
        ("POP/LDM with PC", "4+N", "3+N", "1+N+P", "1+N+P", "1+N+P"),
        ("LDR to PC", "–", "–", "2+P", "2+P", "2+P"),
        ("B, BL", "3, 4", "2, 3", "1+P", "1+P", "1+P"),
        ("BX, BLX", "3", "2", "1+P", "1+P", "1+P"),
        ("B<cond>, CBZ: taken / not", "3 / 1", "2 / 1", "1+P / 1", "1+P / 1", "1+P / 1"),
        ("TBB, TBH", "–", "–", "3+P", "3+P", "3+P"),
        ("MUL", "1", "1", "1", "1", "1"),
        ("MLA, MLS", "–", "–", "2", "1", "1"),
        ("UMULL, SMULL", "–", "–", "3–5 (4)", "1", "1"),
        ("UMLAL, SMLAL", "–", "–", "4–7 (5.5)", "1", "1"),
        ("DSP multiplies", "–", "–", "–", "1", "1"),
        ("UDIV, SDIV", "–", "–", "2–12 (7)", "2–12 (7)", "2–12 (7)"),
        ("IT", "–", "–", "0–1 (1)", "0–1 (1)", "0–1 (1)"),
        ("MRS, MSR, barriers", "4", "3", "1–4 (2)", "1–4 (2)", "1–4 (2)"),
    ]
    head = "| instruction | Cortex-M0 | Cortex-M0+ | Cortex-M3 | Cortex-M4 | Cortex-M7 (crude) |\n|---|---|---|---|---|---|"
    return head + "\n" + "\n".join("| " + " | ".join(r) + " |" for r in rows)
