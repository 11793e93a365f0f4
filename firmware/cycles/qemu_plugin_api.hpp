// SPDX-License-Identifier: MIT
// firmware/cycles/qemu_plugin_api.hpp — the part of QEMU's TCG plugin API (API version 1, as
// QEMU 4.2 … 7.2 implement it) that the cycle plugin uses, declared here because Debian
// ships no qemu-plugin.h. The functions are defined by the qemu-system-arm binary, which
// exports them to the plugin it loads (dlopen); the plugin defines the two symbols QEMU looks
// up: qemu_plugin_version and qemu_plugin_install.
//
// Semantics relied on (QEMU's plugin documentation, docs/devel/tcg-plugins.rst):
// - the translation callback runs once per translated block; instrumentation registered on
//   its instructions then runs every time the block executes, before each instruction;
// - an inline ADD_U64 adds imm to *ptr with no call; an exec callback calls a function;
// - an instruction re-executed after an I/O recompile (icount) is instrumented once;
// - the atexit callback runs when the guest ends (semihosting exit included).
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" {

typedef uint64_t qemu_plugin_id_t;

#define QEMU_PLUGIN_EXPORT __attribute__((visibility("default")))

// The version of the API this plugin is written against; QEMU refuses plugins whose version
// is outside its [min, cur] range (7.2: 0 … 1).
inline constexpr int kQemuPluginApiVersion = 1;

struct qemu_info_t {
  const char* target_name;
  struct {
    int min;
    int cur;
  } version;
  bool system_emulation;
  union {
    struct {
      int smp_vcpus;
      int max_vcpus;
    } system;
  };
};

struct qemu_plugin_tb;
struct qemu_plugin_insn;

enum qemu_plugin_cb_flags {
  QEMU_PLUGIN_CB_NO_REGS,
  QEMU_PLUGIN_CB_R_REGS,
  QEMU_PLUGIN_CB_RW_REGS,
};

enum qemu_plugin_op {
  QEMU_PLUGIN_INLINE_ADD_U64,
};

typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void* userdata);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void* userdata);
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb* tb);

void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb* tb);
struct qemu_plugin_insn* qemu_plugin_tb_get_insn(const struct qemu_plugin_tb* tb, size_t idx);
// The instruction's bytes as the guest holds them (little-endian halfwords on Cortex-M).
const void* qemu_plugin_insn_data(const struct qemu_plugin_insn* insn);
size_t qemu_plugin_insn_size(const struct qemu_plugin_insn* insn);
uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn* insn);
void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn* insn, qemu_plugin_vcpu_udata_cb_t cb,
                                            enum qemu_plugin_cb_flags flags, void* userdata);
void qemu_plugin_register_vcpu_insn_exec_inline(struct qemu_plugin_insn* insn, enum qemu_plugin_op op, void* ptr,
                                                uint64_t imm);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void* userdata);
void qemu_plugin_outs(const char* string);

QEMU_PLUGIN_EXPORT extern int qemu_plugin_version;
QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* info, int argc, char** argv);

}  // extern "C"
