// SPDX-License-Identifier: MIT
// fuzz/fuzz_input.hpp — reads typed values from a libFuzzer input; past the end every read
// gives zero, so any byte string is a valid input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace fixshade::fuzz {

class Input {
 public:
  Input(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  template <typename T>
  T get() {
    T v{};
    uint8_t buf[sizeof(T)] = {};
    for (size_t i = 0; i < sizeof(T) && pos_ < size_; ++i) buf[i] = data_[pos_++];
    std::memcpy(&v, buf, sizeof(T));
    return v;
  }
  uint8_t byte() { return get<uint8_t>(); }
  // Uniform-ish integer in [lo, hi] (hi − lo < 2^32).
  int64_t range(int64_t lo, int64_t hi) {
    const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
    return lo + static_cast<int64_t>(get<uint32_t>() % span);
  }
  bool flag() { return (byte() & 1) != 0; }
  size_t remaining() const { return size_ - pos_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

// A failed property: print what and abort, so libFuzzer records the input as a crash.
[[noreturn]] inline void fail(const char* what, long a = 0, long b = 0) {
  std::fprintf(stderr, "fuzz property failed: %s (%ld, %ld)\n", what, a, b);
  std::abort();
}

}  // namespace fixshade::fuzz
