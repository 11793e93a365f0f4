// SPDX-License-Identifier: MIT
// firmware/cycles/cycle_plugin.cpp — a QEMU TCG plugin (API version 1, qemu-system-arm 7.2)
// that counts executed Thumb instructions by timing class (thumb_decode.hpp), for the cycle
// estimate of tools/cycle-estimate. It knows nothing of cycles: it counts events, and
// tools/lib/cycle_model.py weights them per core.
//
//   qemu-system-arm … -icount shift=7 -plugin libfixshade_cycles.so,mark=0x1234,out=events.txt
//
// mark=ADDR (the address of fw_icount(), the instruction counter the firmware programs read at
// the ends of every measured window) splits the run into windows: a snapshot of every counter
// is taken each time the instruction at ADDR is about to execute, so window k holds what ran
// from the k-th call's entry to the (k+1)-th call's entry — the same instructions, one
// counter read to the next, as the program's own difference of fw_icount() values.
// out=FILE receives the report (default: QEMU's log, stderr).
//
// Per class and window it reports:
//   n          instructions executed
//   regs       registers transferred (LDM/STM/PUSH/POP)
//   taken      executions that branched (the next instruction is not the next in memory)
//   unaligned  taken branches whose target is a 32-bit instruction at an address ≡ 2 mod 4
//   pipelined  single loads/stores right after a single LDR they do not depend on (M3/M4 rule)
//   dual       instructions issued with the one before (the crude M7 rule)
// pipelined and dual are decided within a translation block: instructions adjacent in memory
// with no branch between them, which is when they are adjacent in execution too.
//
// Exactness: inline counters and callbacks run before each instruction and once per executed
// instruction, also when icount re-executes an I/O instruction in a block of its own, so the
// counts are those of QEMU's -icount. Branch outcomes are read from where execution goes next
// (the plugin API of QEMU 7.2 cannot read registers); an exception between two instructions
// would be attributed to the branch before it (the measured windows take none).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

#include "qemu_plugin_api.hpp"
#include "thumb_decode.hpp"

QEMU_PLUGIN_EXPORT int qemu_plugin_version = kQemuPluginApiVersion;

namespace {

using cycles::Decoded;
using cycles::InsnClass;

constexpr size_t kClasses = static_cast<size_t>(InsnClass::kCount);

struct ClassCounts {
  uint64_t n = 0, regs = 0, taken = 0, unaligned = 0, pipelined = 0, dual = 0;
};
struct Counters {
  ClassCounts by_class[kClasses];
};

// What the plugin needs of one translated instruction when it executes.
struct InsnInfo {
  uint64_t vaddr = 0;
  Decoded decoded;
  bool pipelined = false;
  bool dual = false;
  bool first_in_block = false;
  bool is_mark = false;
};

// The plugin's state: QEMU runs the Cortex-M guest on one vCPU thread, so callbacks never run
// concurrently.
struct State {
  Counters counters;
  std::vector<Counters> marks;        // counters at each execution of the mark instruction
  std::deque<InsnInfo> infos;         // stable addresses: callbacks keep pointers into it
  const InsnInfo* pending = nullptr;  // the PC-writing instruction that ended the last block
  uint64_t mark = ~uint64_t{0};
  std::string out;
};
State* g_state = nullptr;

ClassCounts& counts_of(const Decoded& d) {
  return g_state->counters.by_class[static_cast<size_t>(d.cls)];
}

void add_static(const InsnInfo& info) {
  ClassCounts& c = counts_of(info.decoded);
  c.n += 1;
  c.regs += info.decoded.regs;
  c.pipelined += info.pipelined ? 1 : 0;
  c.dual += info.dual ? 1 : 0;
}

// Runs before the first instruction of every executed block: resolves the branch that ended
// the previous block, takes a snapshot at the mark, then counts the instruction itself.
void on_block_start(unsigned int, void* userdata) {
  const InsnInfo& info = *static_cast<const InsnInfo*>(userdata);
  if (const InsnInfo* b = g_state->pending) {
    if (info.vaddr != b->vaddr + b->decoded.size) {
      ClassCounts& c = counts_of(b->decoded);
      c.taken += 1;
      if (info.decoded.size == 4 && (info.vaddr & 3) == 2) c.unaligned += 1;
    }
    g_state->pending = nullptr;
  }
  if (info.is_mark) g_state->marks.push_back(g_state->counters);
  add_static(info);
  if (cycles::writes_pc(info.decoded.cls)) g_state->pending = &info;
}

// Runs before a PC-writing instruction that is not first in its block.
void on_branch(unsigned int, void* userdata) {
  g_state->pending = static_cast<const InsnInfo*>(userdata);
}

// A mark that is not the first instruction of a block (fall-through into it).
void on_mark(unsigned int, void* userdata) {
  g_state->marks.push_back(g_state->counters);
  add_static(*static_cast<const InsnInfo*>(userdata));
}

void on_translate(qemu_plugin_id_t, struct qemu_plugin_tb* tb) {
  const size_t n = qemu_plugin_tb_n_insns(tb);
  const InsnInfo* previous = nullptr;
  bool previous_paired = false;
  cycles::ItBlock it_block;  // a block starting inside an IT block (after an exception) is not tracked
  for (size_t i = 0; i < n; ++i) {
    struct qemu_plugin_insn* insn = qemu_plugin_tb_get_insn(tb, i);
    const size_t size = qemu_plugin_insn_size(insn);
    uint8_t bytes[4] = {0, 0, 0, 0};
    std::memcpy(bytes, qemu_plugin_insn_data(insn), size < 4 ? size : 4);
    const auto hw1 = static_cast<uint16_t>(bytes[0] | (bytes[1] << 8));
    const auto hw2 = static_cast<uint16_t>(bytes[2] | (bytes[3] << 8));
    g_state->infos.emplace_back();
    InsnInfo& info = g_state->infos.back();
    info.vaddr = qemu_plugin_insn_vaddr(insn);
    info.decoded = it_block.next(cycles::decode(hw1, hw2));
    // The length is the encoding's (hw1 says whether it is 32-bit). QEMU 7.2 may report 4 bytes
    // for a 16-bit instruction in the last word of a 1 KiB page: the Thumb translator reads the
    // next halfword to see whether the next instruction crosses the page, and the plugin
    // layer appends what it reads to the current instruction.
    if (info.decoded.size > size) info.decoded = Decoded{};  // fewer bytes than the encoding needs
    info.first_in_block = i == 0;
    info.is_mark = info.vaddr == g_state->mark;
    if (previous != nullptr) {
      info.pipelined = cycles::pipelines_after(previous->decoded, info.decoded);
      // Greedy pairing in program order: an instruction paired with the one before cannot
      // also pair with the one after.
      info.dual = !previous_paired && cycles::dual_issues(previous->decoded, info.decoded);
    }
    previous_paired = info.dual;
    previous = &info;

    if (info.first_in_block) {
      qemu_plugin_register_vcpu_insn_exec_cb(insn, on_block_start, QEMU_PLUGIN_CB_NO_REGS, &info);
      continue;
    }
    if (info.is_mark) {
      qemu_plugin_register_vcpu_insn_exec_cb(insn, on_mark, QEMU_PLUGIN_CB_NO_REGS, &info);
    } else {
      ClassCounts& c = counts_of(info.decoded);
      qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &c.n, 1);
      if (info.decoded.regs != 0)
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &c.regs, info.decoded.regs);
      if (info.pipelined) qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &c.pipelined, 1);
      if (info.dual) qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &c.dual, 1);
    }
    if (cycles::writes_pc(info.decoded.cls))
      qemu_plugin_register_vcpu_insn_exec_cb(insn, on_branch, QEMU_PLUGIN_CB_NO_REGS, &info);
  }
}

void print_counters(std::string* text, const char* label, size_t index, const Counters& c) {
  char line[256];
  for (size_t k = 0; k < kClasses; ++k) {
    const ClassCounts& cc = c.by_class[k];
    if (cc.n == 0) continue;
    std::snprintf(line, sizeof line, "%s %zu %s %llu %llu %llu %llu %llu %llu\n", label, index,
                  cycles::class_name(static_cast<InsnClass>(k)), static_cast<unsigned long long>(cc.n),
                  static_cast<unsigned long long>(cc.regs), static_cast<unsigned long long>(cc.taken),
                  static_cast<unsigned long long>(cc.unaligned), static_cast<unsigned long long>(cc.pipelined),
                  static_cast<unsigned long long>(cc.dual));
    *text += line;
  }
}

void on_exit(qemu_plugin_id_t, void*) {
  std::string text = "# fixshade cycle plugin: cumulative counters at each mark and at exit\n";
  text += "# snapshot INDEX CLASS n regs taken unaligned pipelined dual\n";
  char line[96];
  std::snprintf(line, sizeof line, "marks %zu\n", g_state->marks.size());
  text += line;
  for (size_t k = 0; k < g_state->marks.size(); ++k) print_counters(&text, "snapshot", k, g_state->marks[k]);
  print_counters(&text, "exit", 0, g_state->counters);
  if (g_state->out.empty()) {
    qemu_plugin_outs(text.c_str());
  } else if (FILE* f = std::fopen(g_state->out.c_str(), "w")) {
    std::fputs(text.c_str(), f);
    std::fclose(f);
  } else {
    std::fprintf(stderr, "fixshade cycle plugin: cannot write %s\n", g_state->out.c_str());
  }
}

}  // namespace

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* info, int argc, char** argv) {
  if (info == nullptr || std::strcmp(info->target_name, "arm") != 0) {
    std::fprintf(stderr, "fixshade cycle plugin: for qemu-system-arm (Thumb), not %s\n",
                 info != nullptr ? info->target_name : "?");
    return 1;
  }
  g_state = new State;
  for (int i = 0; i < argc; ++i) {
    const char* a = argv[i];
    if (std::strncmp(a, "mark=", 5) == 0) {
      char* end = nullptr;
      g_state->mark = std::strtoull(a + 5, &end, 0) & ~uint64_t{1};  // a Thumb symbol's bit 0
      if (end == a + 5 || *end != '\0') {
        std::fprintf(stderr, "fixshade cycle plugin: bad address in '%s'\n", a);
        return 1;
      }
    } else if (std::strncmp(a, "out=", 4) == 0) {
      g_state->out = a + 4;
    } else {
      std::fprintf(stderr, "fixshade cycle plugin: unknown argument '%s' (mark=ADDR, out=FILE)\n", a);
      return 1;
    }
  }
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
  qemu_plugin_register_atexit_cb(id, on_exit, nullptr);
  return 0;
}
