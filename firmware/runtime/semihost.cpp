// SPDX-License-Identifier: MIT
// Arm semihosting (bkpt 0xAB): text, files and the exit code, for QEMU with
// -semihosting-config enable=on,target=native. Paths are relative to QEMU's working directory.
#include <cstdint>

#include "fw.hpp"

namespace {

enum Op : int {
  kSysOpen = 0x01,
  kSysClose = 0x02,
  kSysWrite0 = 0x04,
  kSysWrite = 0x05,
  kSysExitExtended = 0x20,
};
constexpr uint32_t kAdpStoppedApplicationExit = 0x20026;
constexpr int kModeWriteBinary = 5;  // fopen mode "wb"

int semihost(int op, const void* arg) {
  register int r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

uint32_t length(const char* s) {
  uint32_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}

}  // namespace

namespace fw {

void print(const char* s) {
  semihost(kSysWrite0, s);
}

void print_value(const char* label, uint32_t value) {
  char buf[96];
  uint32_t n = 0;
  for (; label[n] != '\0' && n < 80; ++n) buf[n] = label[n];
  buf[n++] = ' ';
  char digits[10];
  int d = 0;
  do {
    digits[d++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  while (d > 0) buf[n++] = digits[--d];
  buf[n++] = '\n';
  buf[n] = '\0';
  print(buf);
}

File open_write(const char* path) {
  const uint32_t args[3] = {reinterpret_cast<uint32_t>(path), kModeWriteBinary, length(path)};
  return File{semihost(kSysOpen, args)};
}

bool write(File f, const void* data, uint32_t size) {
  if (!f.ok()) return false;
  const uint32_t args[3] = {static_cast<uint32_t>(f.handle), reinterpret_cast<uint32_t>(data), size};
  return semihost(kSysWrite, args) == 0;  // returns the number of bytes NOT written
}

void close(File f) {
  if (!f.ok()) return;
  const uint32_t args[1] = {static_cast<uint32_t>(f.handle)};
  semihost(kSysClose, args);
}

bool write_file(const char* path, const void* data, uint32_t size) {
  const File f = open_write(path);
  const bool ok = write(f, data, size);
  close(f);
  return ok && f.ok();
}

void exit(int code) {
  const uint32_t args[2] = {kAdpStoppedApplicationExit, static_cast<uint32_t>(code)};
  for (;;) semihost(kSysExitExtended, args);
}

}  // namespace fw
