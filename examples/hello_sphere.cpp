// SPDX-License-Identifier: MIT
// examples/hello_sphere.cpp — the README's example: a lit octahedron into caller memory.
// Built and run by ctest (examples/CMakeLists.txt); the README quotes this file verbatim.
#include <cstdio>

#include "fixshade/render.hpp"

using namespace fixshade;

// Mesh data as const arrays: in firmware they stay in flash.
constexpr Vec3q kPositions[] = {raw3(65536, 0, 0),  raw3(-65536, 0, 0), raw3(0, 65536, 0),
                                raw3(0, -65536, 0), raw3(0, 0, 65536),  raw3(0, 0, -65536)};
constexpr Vec3u kNormals[] = {raw3u(16384, 0, 0),  raw3u(-16384, 0, 0), raw3u(0, 16384, 0),
                              raw3u(0, -16384, 0), raw3u(0, 0, 16384),  raw3u(0, 0, -16384)};
constexpr uint16_t kIndices[] = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};

int main() {
  // Caller-owned memory: a 64×48 frame, its depth buffer, and per-vertex scratch.
  static ColorBuffer<64, 48> color;
  static DepthBuffer<64, 48> depth;
  static PreparedVertex scratch[6];

  Mesh mesh;
  mesh.positions = kPositions;
  mesh.normals = kNormals;
  mesh.indices = kIndices;
  mesh.vertex_count = 6;
  mesh.triangle_count = 8;
  mesh.material.ambient = rgb_ratio(85, 55, 25, 100);  // (0.85, 0.55, 0.25)
  mesh.material.diffuse = rgb_ratio(60, 39, 18, 100);
  mesh.material.specular = rgb_ratio(1, 1, 1, 2);
  mesh.material.shininess = 32;

  Camera camera;
  if (look_at(raw3(0, 0, 3 << 16), raw3(0, 0, 0), raw3(0, 65536, 0), &camera.view) != Status::kOk ||
      perspective(Angle::degrees(60), 64, 48, Q16_16::from_ratio(1, 10), Q16_16::from_int(10), &camera.projection) !=
          Status::kOk)
    return 1;

  Light sun;  // directional, towards (−1, 1, 1)/√3 in eye space
  sun.direction = raw3u(-9459, 9459, 9459);
  sun.diffuse = rgb_ratio(1, 1, 1, 1);
  sun.specular = rgb_ratio(1, 1, 1, 1);

  DrawCall call;
  call.mesh = &mesh;
  call.camera = &camera;
  call.model = rotate(Axis::kY, Angle::degrees(30));
  call.lighting.global_ambient = rgb_ratio(1, 1, 1, 10);
  call.lighting.lights = &sun;
  call.lighting.light_count = 1;
  call.options.shading = ShadingMode::kPhong;

  Target target{color.view(), depth.view(), 64, 48, 0};
  target.color.fill(0);
  target.depth.fill(kDepthClear);
  DrawStats stats;
  const Status s = draw(call, target, scratch, 6, &stats);
  std::printf("%s: %u pixels covered, centre pixel 0x%04x\n", to_string(s), stats.pixels_covered,
              color.pixels[24 * 64 + 32]);
  return s == Status::kOk && stats.pixels_covered > 0 ? 0 : 1;
}
