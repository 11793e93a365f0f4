// SPDX-License-Identifier: MIT
// The draw calls of the feature-set programs: the benchmark sphere (../programs/bench_scene.hpp)
// under lighting and options that each call for a known set of features (features.hpp).
//   kBench    the benchmark: ambient + Lambert + Blinn-Phong specular, one directional light
//   kMatte    the same light on a material without specular (scenes/fx/diffuse.json): the
//             light's specular colour meets a zero material specular, so no specular is needed
//   kAmbient  no light, global ambient 0.6: one colour everywhere (scenes/fx/ambient.json)
// and the lights the programs add to them (a spot light, an attenuated point light).
#pragma once

#include "bench_scene.hpp"
#include "fixshade/render.hpp"

namespace ft {

enum class Base { kBench, kMatte, kAmbient };

inline constexpr fixshade::Mesh kMatteMesh = [] {
  fixshade::Mesh m = bench::kMesh;
  m.material.specular = {};
  return m;
}();

// A spot light at the eye, shining down −z onto the sphere: cutoff cos = 15396/16384 ≈ 0.94
// (about 20°), exponent 8, no attenuation (kc = 1, kl = kq = 0).
inline constexpr fixshade::Light kSpotLight = [] {
  fixshade::Light l{};
  l.type = fixshade::LightType::kSpot;
  l.position = fixshade::raw3(0, 0, 0);
  l.spot_direction = fixshade::raw3u(0, 0, -16384);
  l.diffuse = fixshade::rgb_ratio(1, 1, 1, 1);
  l.specular = fixshade::rgb_ratio(1, 1, 1, 1);
  l.cos_cutoff = fixshade::Q2_14::from_raw(15396);
  l.spot_exponent = 8;
  return l;
}();

// The same spot light attenuated: kl = 0.5.
inline constexpr fixshade::Light kAttenuatedSpot = [] {
  fixshade::Light l = kSpotLight;
  l.kl = fixshade::Q16_16::from_ratio(1, 2);
  return l;
}();

// A point light up and to the right of the sphere (eye space (1, 1, 0)), kl = 0.5.
inline constexpr fixshade::Light kAttenuatedPoint = [] {
  fixshade::Light l{};
  l.type = fixshade::LightType::kPoint;
  l.position = fixshade::raw3(65536, 65536, 0);
  l.diffuse = fixshade::rgb_ratio(1, 1, 1, 1);
  l.specular = fixshade::rgb_ratio(1, 1, 1, 1);
  l.kl = fixshade::Q16_16::from_ratio(1, 2);
  return l;
}();

// The area light's state (RAM: prepare() fills it; light.hpp AreaLightState).
inline fixshade::AreaLightState g_panel_state;
// A 0.5 × 0.5 rectangle light above the sphere (eye space centre (0, 2, 0)), emitting downwards
// (edge_u × edge_v = x × z = −y).
inline constexpr fixshade::Light kPanel = [] {
  fixshade::Light l{};
  l.type = fixshade::LightType::kRectangle;
  l.position = fixshade::raw3(0, 131072, 0);
  l.edge_u = fixshade::raw3(16384, 0, 0);
  l.edge_v = fixshade::raw3(0, 0, 16384);
  l.diffuse = fixshade::rgb_ratio(4, 4, 4, 1);
  l.area_state = &g_panel_state;
  return l;
}();

// The benchmark's draw call, changed to base.
inline fixshade::Status make_call(Base base, fixshade::Camera* camera, fixshade::DrawCall* call) {
  const fixshade::Status s = bench::make_call(camera, call);
  if (s != fixshade::Status::kOk) return s;
  if (base == Base::kMatte) {
    call->mesh = &kMatteMesh;
  } else if (base == Base::kAmbient) {
    call->mesh = &kMatteMesh;
    call->lighting.lights = nullptr;
    call->lighting.light_count = 0;
    call->lighting.global_ambient = fixshade::rgb_ratio(6, 6, 6, 10);
  }
  return fixshade::Status::kOk;
}

inline const char* mode_name(fixshade::ShadingMode m) {
  return m == fixshade::ShadingMode::kFlat ? "flat" : m == fixshade::ShadingMode::kGouraud ? "gouraud" : "phong";
}

}  // namespace ft
