// SPDX-License-Identifier: MIT
// The benchmark scene (scenes/benchmark.json), as const data that stays in flash: a UV sphere r = 1,
// 32 slices × 16 stacks (482 vertices, 960 triangles), generated at compile time by the
// library's fixshade::make_shape (shapes.hpp: integer sin/cos, no float); eye (0,0,2) looking
// at the origin, 90° horizontal field of view, 320×240; one directional light towards
// (−1,1,1)/√3 in view space; ambient 0.1·C + Lambert 0.7·C + Blinn-Phong 0.5·(n·h)^32 per
// vertex, Gouraud, C = (0.85, 0.55, 0.25).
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
#include "fixshade/shapes.hpp"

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

// The sphere from the library's generator (fixshade/shapes.hpp, Seam::kShared), into this
// layout (no texture coordinates: they would add 8 bytes of flash per vertex).
template <int Slices, int Stacks>
constexpr SphereData<Slices, Stacks> make_sphere() {
  constexpr fixshade::SphereShape kShape{fixshade::Q16_16::one(), Slices, Stacks, fixshade::Seam::kShared};
  constexpr fixshade::ShapeCounts kCounts = fixshade::shape_counts(kShape);
  static_assert(kCounts.status == fixshade::Status::kOk && kCounts.vertices == SphereData<Slices, Stacks>::kVertices &&
                kCounts.triangles() == SphereData<Slices, Stacks>::kTriangles);
  SphereData<Slices, Stacks> d{};
  const fixshade::Status s =
      fixshade::make_shape(kShape, {d.positions, d.normals, nullptr, d.indices, kCounts.vertices, kCounts.indices});
  FIXSHADE_ASSERT(s == fixshade::Status::kOk);  // sized from kCounts: cannot fail
  static_cast<void>(s);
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
