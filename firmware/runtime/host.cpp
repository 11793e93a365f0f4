// SPDX-License-Identifier: MIT
// Host implementation of fw.hpp: the same test programs, with stdio, so their output files
// are the reference for the firmware builds.
#include <cstdio>
#include <cstdlib>

#include "fw.hpp"

namespace fw {

void print(const char* s) {
  std::fputs(s, stderr);
}

void print_value(const char* label, uint32_t value) {
  std::fprintf(stderr, "%s %lu\n", label, static_cast<unsigned long>(value));
}

namespace {
constexpr int kMaxFiles = 8;
std::FILE* files[kMaxFiles];
}  // namespace

File open_write(const char* path) {
  for (int i = 0; i < kMaxFiles; ++i)
    if (files[i] == nullptr) {
      files[i] = std::fopen(path, "wb");
      return File{files[i] != nullptr ? i : -1};
    }
  return File{};
}

bool write(File f, const void* data, uint32_t size) {
  return f.ok() && std::fwrite(data, 1, size, files[f.handle]) == size;
}

void close(File f) {
  if (!f.ok()) return;
  std::fclose(files[f.handle]);
  files[f.handle] = nullptr;
}

bool write_file(const char* path, const void* data, uint32_t size) {
  const File f = open_write(path);
  const bool ok = write(f, data, size);
  close(f);
  return ok;
}

void exit(int code) {
  std::exit(code);
}
uint32_t stack_used() {
  return 0;
}
uint32_t stack_size() {
  return 0;
}

}  // namespace fw

extern "C" uint32_t fw_icount() {
  return 0;
}

int main() {
  return fw_main();
}
