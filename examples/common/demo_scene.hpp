// SPDX-License-Identifier: MIT
// examples/common/demo_scene.hpp — the examples' scene: the benchmark's lit sphere (r = 1,
// 32 slices × 16 stacks: 482 vertices, 960 triangles, in flash), turning about y by 6° per
// frame; eye at (0, 0, 2), 90° horizontal field of view; one directional light; ambient,
// Lambert and Blinn-Phong (n_shiny 32) per vertex, Gouraud. Built with the public API only.
#pragma once

#include <cstdint>

#include "fixshade/camera.hpp"
#include "fixshade/light.hpp"
#include "fixshade/mat.hpp"
#include "fixshade/mesh.hpp"
#include "fixshade/render.hpp"

namespace demo {

template <int Slices, int Stacks>
struct Sphere {
  static constexpr int kVertices = Slices * (Stacks - 1) + 2;
  static constexpr int kTriangles = 2 * Slices * (Stacks - 1);
  fixshade::Vec3q positions[kVertices];
  fixshade::Vec3u normals[kVertices];
  uint16_t indices[kTriangles * 3];
};

// Unit sphere at compile time: ring i at polar angle 180°·i/Stacks, vertex j at azimuth
// 360°·j/Slices, by rotating the north pole (fixshade::rotate: entries within 2^-17);
// normals are the positions in Q2.14. Triangles counter-clockwise seen from outside.
template <int Slices, int Stacks>
constexpr Sphere<Slices, Stacks> make_sphere() {
  namespace fs = fixshade;
  Sphere<Slices, Stacks> d{};
  int v = 0;
  auto add = [&](fs::Vec3q p) {
    d.positions[v] = p;
    d.normals[v] = {fs::saturate<fs::Q2_14>(p.x), fs::saturate<fs::Q2_14>(p.y), fs::saturate<fs::Q2_14>(p.z)};
    ++v;
  };
  const fs::Vec3q north = fs::raw3(0, 65536, 0);
  add(north);
  for (int i = 1; i < Stacks; ++i) {
    const fs::Mat4 tilt = fs::rotate(fs::Axis::kZ, fs::Angle{static_cast<uint16_t>(32768 * i / Stacks)});
    for (int j = 0; j < Slices; ++j) {
      const fs::Mat4 turn = fs::rotate(fs::Axis::kY, fs::Angle{static_cast<uint16_t>(65536 * j / Slices)});
      add(fs::transform_dir(turn, fs::transform_dir(tilt, north)));
    }
  }
  add(fs::raw3(0, -65536, 0));
  int n = 0;
  auto tri = [&](int a, int b, int c) {
    // Keep the winding whose face normal points away from the centre.
    const fs::Vec3q &pa = d.positions[a], &pb = d.positions[b], &pc = d.positions[c];
    const int64_t ux = pb.x.raw() - pa.x.raw(), uy = pb.y.raw() - pa.y.raw(), uz = pb.z.raw() - pa.z.raw();
    const int64_t wx = pc.x.raw() - pa.x.raw(), wy = pc.y.raw() - pa.y.raw(), wz = pc.z.raw() - pa.z.raw();
    const int64_t nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    const bool outward = (nx >> 16) * (pa.x.raw() + pb.x.raw() + pc.x.raw()) +
                             (ny >> 16) * (pa.y.raw() + pb.y.raw() + pc.y.raw()) +
                             (nz >> 16) * (pa.z.raw() + pb.z.raw() + pc.z.raw()) >
                         0;
    d.indices[n++] = static_cast<uint16_t>(a);
    d.indices[n++] = static_cast<uint16_t>(outward ? b : c);
    d.indices[n++] = static_cast<uint16_t>(outward ? c : b);
  };
  const int south = Slices * (Stacks - 1) + 1;
  auto ring = [](int i, int j) { return 1 + (i - 1) * Slices + (j % Slices); };
  for (int j = 0; j < Slices; ++j) tri(0, ring(1, j), ring(1, j + 1));
  for (int i = 1; i + 1 < Stacks; ++i)
    for (int j = 0; j < Slices; ++j) {
      tri(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
      tri(ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
    }
  for (int j = 0; j < Slices; ++j) tri(south, ring(Stacks - 1, j + 1), ring(Stacks - 1, j));
  return d;
}

using DemoSphere = Sphere<32, 16>;
inline constexpr DemoSphere kSphere = make_sphere<32, 16>();
inline constexpr uint32_t kVertices = DemoSphere::kVertices;

inline constexpr fixshade::Rgb kColor = fixshade::rgb_ratio(85, 55, 25, 100);
inline constexpr fixshade::Material kMaterial = {
    /*emission*/ {},
    /*ambient*/ kColor,
    /*diffuse*/ fixshade::rgb_ratio(595, 385, 175, 1000),
    /*specular*/ fixshade::rgb_ratio(1, 1, 1, 2),
    /*shininess*/ 32,
};
inline constexpr fixshade::Mesh kMesh = {kSphere.positions,
                                         kSphere.normals,
                                         kSphere.indices,
                                         static_cast<uint16_t>(DemoSphere::kVertices),
                                         static_cast<uint16_t>(DemoSphere::kTriangles),
                                         kMaterial};

// Light towards (−1, 1, 1)/√3 in view space (Q2.14: 16384/√3 = 9459.2).
inline constexpr fixshade::Light kLight = [] {
  fixshade::Light l{};
  l.type = fixshade::LightType::kDirectional;
  l.direction = fixshade::raw3u(-9459, 9459, 9459);
  l.diffuse = fixshade::rgb_ratio(1, 1, 1, 1);
  l.specular = fixshade::rgb_ratio(1, 1, 1, 1);
  return l;
}();

// Dark blue background, RGB565.
inline constexpr uint16_t kBackground = 0x0843;

// The camera for a width × height frame and the draw call of frame number `frame`.
inline fixshade::Status make_call(int32_t width, int32_t height, uint32_t frame, fixshade::Camera* camera,
                                  fixshade::DrawCall* call) {
  namespace fs = fixshade;
  fs::Status s = fs::look_at(fs::raw3(0, 0, 2 << 16), fs::raw3(0, 0, 0), fs::raw3(0, 1 << 16, 0), &camera->view);
  if (s != fs::Status::kOk) return s;
  s = fs::perspective(fs::Angle::degrees(90), width, height, fs::Q16_16::from_ratio(1, 10), fs::Q16_16::from_int(10),
                      &camera->projection);
  if (s != fs::Status::kOk) return s;
  *call = fs::DrawCall{};
  call->mesh = &kMesh;
  call->model = fs::rotate(fs::Axis::kY, fs::Angle::degrees(6 * static_cast<int64_t>(frame)));
  call->camera = camera;
  call->lighting.global_ambient = fs::rgb_ratio(1, 1, 1, 10);
  call->lighting.lights = &kLight;
  call->lighting.light_count = 1;
  call->lighting.specular = fs::SpecularModel::kBlinnPhong;
  call->lighting.viewer = fs::Viewer::kInfinite;
  call->options.shading = fs::ShadingMode::kGouraud;
  return fs::Status::kOk;
}

}  // namespace demo
