// SPDX-License-Identifier: MIT
// The benchmark scene (scenes/benchmark.json), as const data that stays in flash: a UV sphere r = 1,
// 32 slices × 16 stacks (482 vertices, 960 triangles), generated at compile time with the
// library's integer sin/cos (no float); eye (0,0,2) looking at the origin, 90° horizontal
// field of view, 320×240; one directional light towards (−1,1,1)/√3 in view space; ambient
// 0.1·C + Lambert 0.7·C + Blinn-Phong 0.5·(n·h)^32 per vertex, Gouraud, C = (0.85, 0.55, 0.25).
//
// Same topology and ring order as host_sim's sphere primitive; vertex positions differ from the
// host_sim quantisation in the last bits (integer sin/cos here), which does not matter for the
// firmware-versus-host comparison: both sides render this very data. make_sphere<S, T>() makes
// the same sphere with other tessellations (band_16k: the scene on a 16 KiB part).
#pragma once

#include <cstdint>

#include "fixshade/camera.hpp"
#include "fixshade/light.hpp"
#include "fixshade/mesh.hpp"
#include "fixshade/render.hpp"

namespace bench {

inline constexpr int kSlices = 32;
inline constexpr int kStacks = 16;
inline constexpr int kVertices = kSlices * (kStacks - 1) + 2;
inline constexpr int kTriangles = 2 * kSlices * (kStacks - 1);
inline constexpr int32_t kWidth = 320;
inline constexpr int32_t kHeight = 240;

template <int Slices, int Stacks>
struct SphereData {
  static constexpr int kVertices = Slices * (Stacks - 1) + 2;
  static constexpr int kTriangles = 2 * Slices * (Stacks - 1);
  fixshade::Vec3q positions[kVertices];
  fixshade::Vec3u normals[kVertices];
  uint16_t indices[kTriangles * 3];
};

namespace detail {

// Product of two Q2.30 values rounded to F fraction bits.
constexpr int64_t mul30(int64_t a, int64_t b, int f) {
  return fixshade::detail::shift_round(a * b, 60 - f);
}

template <int Slices, int Stacks>
constexpr SphereData<Slices, Stacks> make_sphere() {
  SphereData<Slices, Stacks> d{};
  int v = 0;
  auto add = [&](int64_t x30, int64_t y30, int64_t z30) {
    // Unit direction in Q2.30 → position (r = 1) in Q16.16 and normal in Q2.14.
    d.positions[v] = fixshade::raw3(static_cast<int32_t>(fixshade::detail::shift_round(x30, 14)),
                                    static_cast<int32_t>(fixshade::detail::shift_round(y30, 14)),
                                    static_cast<int32_t>(fixshade::detail::shift_round(z30, 14)));
    d.normals[v] = fixshade::raw3u(static_cast<int16_t>(fixshade::detail::shift_round(x30, 16)),
                                   static_cast<int16_t>(fixshade::detail::shift_round(y30, 16)),
                                   static_cast<int16_t>(fixshade::detail::shift_round(z30, 16)));
    ++v;
  };
  constexpr int64_t one30 = int64_t{1} << 30;
  add(0, one30, 0);
  for (int i = 1; i < Stacks; ++i) {
    const auto t = fixshade::internal::sincos_binary(static_cast<uint16_t>(32768 * i / Stacks));
    for (int j = 0; j < Slices; ++j) {
      const auto p = fixshade::internal::sincos_binary(static_cast<uint16_t>(65536 * j / Slices));
      add(mul30(t.sin_q30, p.cos_q30, 30), t.cos_q30, -mul30(t.sin_q30, p.sin_q30, 30));
    }
  }
  add(0, -one30, 0);

  int n = 0;
  auto tri = [&](int a, int b, int c) {
    // Counter-clockwise seen from outside: flip when the face normal points inwards.
    const auto& pa = d.positions[a];
    const auto& pb = d.positions[b];
    const auto& pc = d.positions[c];
    const int64_t ux = pb.x.raw() - pa.x.raw(), uy = pb.y.raw() - pa.y.raw(), uz = pb.z.raw() - pa.z.raw();
    const int64_t wx = pc.x.raw() - pa.x.raw(), wy = pc.y.raw() - pa.y.raw(), wz = pc.z.raw() - pa.z.raw();
    const int64_t nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    const int64_t cx = pa.x.raw() + pb.x.raw() + pc.x.raw(), cy = pa.y.raw() + pb.y.raw() + pc.y.raw(),
                  cz = pa.z.raw() + pb.z.raw() + pc.z.raw();
    const bool outward = (nx >> 16) * cx + (ny >> 16) * cy + (nz >> 16) * cz > 0;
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

}  // namespace detail

// In flash (.rodata): constexpr data with static storage.
inline constexpr SphereData<kSlices, kStacks> kSphere = detail::make_sphere<kSlices, kStacks>();

inline constexpr fixshade::Rgb kColor = fixshade::rgb_ratio(85, 55, 25, 100);

inline constexpr fixshade::Material kMaterial = {
    /*emission*/ {},
    /*ambient*/ kColor,
    /*diffuse*/ fixshade::rgb_ratio(595, 385, 175, 1000),
    /*specular*/ fixshade::rgb_ratio(1, 1, 1, 2),
    /*shininess*/ 32,
};

template <int Slices, int Stacks>
constexpr fixshade::Mesh mesh_of(const SphereData<Slices, Stacks>& d) {
  return {d.positions,
          d.normals,
          d.indices,
          static_cast<uint16_t>(SphereData<Slices, Stacks>::kVertices),
          static_cast<uint16_t>(SphereData<Slices, Stacks>::kTriangles),
          kMaterial};
}

inline constexpr fixshade::Mesh kMesh = mesh_of(kSphere);

// Light towards (−1, 1, 1)/√3 in view space: 16384/√3 = 9459.2 → 9459 (|v| = 1 − 2.2e-5).
inline constexpr fixshade::Light kLight = [] {
  fixshade::Light l{};
  l.type = fixshade::LightType::kDirectional;
  l.direction = fixshade::raw3u(-9459, 9459, 9459);
  l.diffuse = fixshade::rgb_ratio(1, 1, 1, 1);
  l.specular = fixshade::rgb_ratio(1, 1, 1, 1);
  return l;
}();

// The camera and the draw call of mesh (the camera is computed by the library at run time).
inline fixshade::Status make_call(fixshade::Camera* camera, fixshade::DrawCall* call,
                                  const fixshade::Mesh* mesh = &kMesh) {
  namespace fs = fixshade;
  fs::Status s = fs::look_at(fs::raw3(0, 0, 2 << 16), fs::raw3(0, 0, 0), fs::raw3(0, 1 << 16, 0), &camera->view);
  if (s != fs::Status::kOk) return s;
  s = fs::perspective(fs::Angle::degrees(90), kWidth, kHeight, fs::Q16_16::from_ratio(1, 10), fs::Q16_16::from_int(10),
                      &camera->projection);
  if (s != fs::Status::kOk) return s;
  call->mesh = mesh;
  call->model = fs::Mat4::identity();
  call->camera = camera;
  call->lighting.global_ambient = fs::rgb_ratio(1, 1, 1, 10);
  call->lighting.lights = &kLight;
  call->lighting.light_count = 1;
  call->lighting.specular = fs::SpecularModel::kBlinnPhong;
  call->lighting.viewer = fs::Viewer::kInfinite;
  call->options.shading = fs::ShadingMode::kGouraud;
  call->options.cull_back = true;
  call->options.depth_test = true;
  return fs::Status::kOk;
}

}  // namespace bench
