// SPDX-License-Identifier: MIT
// A firmware application using fixshade through its public headers and fixshade::fixshade.
// Sets up a camera and checks the statuses; exit code 0 on success (QEMU semihosting on bare
// metal, the process exit code on the host).
#include <cstdint>
#include <fixshade/camera.hpp>
#include <fixshade/mat.hpp>

namespace {

int run() {
  namespace fs = fixshade;
  fs::Camera camera;
  if (fs::look_at(fs::raw3(0, 0, 2 << 16), fs::raw3(0, 0, 0), fs::raw3(0, 1 << 16, 0), &camera.view) != fs::Status::kOk)
    return 1;
  if (fs::perspective(fs::Angle::degrees(90), 320, 240, fs::Q16_16::from_ratio(1, 10), fs::Q16_16::from_int(10),
                      &camera.projection) != fs::Status::kOk)
    return 2;
  const fs::Vec4q p = fs::transform_point(camera.projection * camera.view, fs::raw3(0, 0, 0));
  // The origin is 2 units in front of the eye: w = 2.
  return p.w == fs::Q16_16::from_int(2) ? 0 : 3;
}

}  // namespace

#if CONSUMER_BARE_METAL
extern "C" {
extern uint32_t data_start[], data_end[], data_load[], bss_start[], bss_end[], stack_top[];
}

[[noreturn]] void semihost_exit(int code) {
  const uint32_t args[2] = {0x20026, static_cast<uint32_t>(code)};  // ADP_Stopped_ApplicationExit
  for (;;) {
    register uint32_t r0 asm("r0") = 0x20;  // SYS_EXIT_EXTENDED
    register const uint32_t* r1 asm("r1") = args;
    asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  }
}

extern "C" [[noreturn]] void reset() {
  for (uint32_t *s = data_load, *d = data_start; d < data_end;) *d++ = *s++;
  for (uint32_t* d = bss_start; d < bss_end;) *d++ = 0;
  semihost_exit(run());
}
extern "C" [[noreturn]] void fault() {
  semihost_exit(4);
}

using Handler = void (*)();
extern "C" __attribute__((section(".vectors"), used))
const Handler vectors[4] = {reinterpret_cast<Handler>(stack_top), reset, fault, fault};
#else
int main() {
  return run();
}
#endif
