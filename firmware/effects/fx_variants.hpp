// SPDX-License-Identifier: MIT
// The benchmark scene (../programs/bench_scene.hpp) and two variants of it, as the effect-set
// programs use them when no generated scene header is given:
//   kBench    ambient + Lambert + Blinn specular, one directional light (the benchmark)
//   kDiffuse  the same without the specular term (scenes/fx/diffuse.json)
//   kAmbient  no light, global ambient 0.6: one colour everywhere (scenes/fx/ambient.json)
#pragma once

#include "bench_scene.hpp"
#include "fixshade/render.hpp"

namespace fx {

enum class Variant { kBench, kDiffuse, kAmbient };

inline constexpr fixshade::Light kDiffuseLight = [] {
  fixshade::Light l = bench::kLight;
  l.specular = {};
  return l;
}();

inline constexpr fixshade::Mesh kMatteMesh = [] {
  fixshade::Mesh m = bench::kMesh;
  m.material.specular = {};
  return m;
}();

// The benchmark's draw call, changed per variant.
inline fixshade::Status make_call(Variant v, fixshade::Camera* camera, fixshade::DrawCall* call) {
  const fixshade::Status s = bench::make_call(camera, call);
  if (s != fixshade::Status::kOk) return s;
  if (v == Variant::kDiffuse) {
    call->mesh = &kMatteMesh;
    call->lighting.lights = &kDiffuseLight;
  } else if (v == Variant::kAmbient) {
    call->mesh = &kMatteMesh;
    call->lighting.lights = nullptr;
    call->lighting.light_count = 0;
    call->lighting.global_ambient = fixshade::rgb_ratio(6, 6, 6, 10);
  }
  return fixshade::Status::kOk;
}

}  // namespace fx
