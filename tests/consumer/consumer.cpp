// SPDX-License-Identifier: MIT
// A firmware application using fixshade through its public headers and fixshade::fixshade.
// Sets up a camera, draws a lit triangle and checks the statuses and a pixel; exit code 0 on
// success (QEMU semihosting on bare metal, the process exit code on the host).
#include <cstdint>
#include <fixshade/render.hpp>

namespace {

namespace fs = fixshade;

// One triangle facing the viewer, lit head-on by a white directional light with the benchmark's
// lighting (ambient, Lambert diffuse, Blinn-Phong specular, Gouraud): the features
// gouraud_shading and specular, which the consumer test's installed package has alone.
constexpr fs::Vec3q kPositions[] = {fs::raw3(-65536, -65536, 0), fs::raw3(65536, -65536, 0), fs::raw3(0, 65536, 0)};
constexpr fs::Vec3u kNormals[] = {fs::raw3u(0, 0, 16384), fs::raw3u(0, 0, 16384), fs::raw3u(0, 0, 16384)};
constexpr uint16_t kIndices[] = {0, 1, 2};

int run() {
  fs::Camera camera;
  if (fs::look_at(fs::raw3(0, 0, 2 << 16), fs::raw3(0, 0, 0), fs::raw3(0, 1 << 16, 0), &camera.view) != fs::Status::kOk)
    return 1;
  if (fs::perspective(fs::Angle::degrees(90), 32, 32, fs::Q16_16::from_ratio(1, 10), fs::Q16_16::from_int(10),
                      &camera.projection) != fs::Status::kOk)
    return 2;
  // The origin is 2 units in front of the eye: w = 2.
  const fs::Vec4q p = fs::transform_point(camera.projection * camera.view, fs::raw3(0, 0, 0));
  if (p.w != fs::Q16_16::from_int(2)) return 3;

  static fs::ColorBuffer<32, 32> color;
  static fs::DepthBuffer<32, 32> depth;
  static fs::PreparedVertex scratch[3];
  fs::Mesh mesh;
  mesh.positions = kPositions;
  mesh.normals = kNormals;
  mesh.indices = kIndices;
  mesh.vertex_count = 3;
  mesh.triangle_count = 1;
  mesh.material.ambient = fs::rgb_ratio(1, 1, 1, 10);
  mesh.material.diffuse = fs::rgb_ratio(7, 7, 7, 10);
  mesh.material.specular = fs::rgb_ratio(1, 1, 1, 2);
  mesh.material.shininess = 32;
  fs::Light light;
  light.direction = fs::raw3u(0, 0, 16384);
  light.diffuse = fs::rgb_ratio(1, 1, 1, 1);
  light.specular = fs::rgb_ratio(1, 1, 1, 1);
  fs::DrawCall call;
  call.mesh = &mesh;
  call.camera = &camera;
  call.lighting.global_ambient = fs::rgb_ratio(1, 1, 1, 1);
  call.lighting.lights = &light;
  call.lighting.light_count = 1;
  fs::Target target{color.view(), depth.view(), 32, 32, 0};
  target.color.fill(0);
  target.depth.fill(fs::kDepthClear);
  fs::DrawStats stats;
  if (fs::draw(call, target, scratch, 3, &stats) != fs::Status::kOk || stats.pixels_covered == 0) return 4;
  // Lit head-on: ambient 0.1 + diffuse 0.7 + specular 0.5 saturates, the triangle's centre is white.
  return color.pixels[16 * 32 + 16] == 0xFFFF ? 0 : 5;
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
  semihost_exit(9);
}

using Handler = void (*)();
extern "C" __attribute__((section(".vectors"), used))
const Handler vectors[4] = {reinterpret_cast<Handler>(stack_top), reset, fault, fault};
#else
int main() {
  return run();
}
#endif
