// SPDX-License-Identifier: MIT
// fixshade/shadow.hpp — shadow maps: depth seen from a light, in caller memory (feature shadow).
//
// A frame with shadows: for each shadowed light, once per frame and before any band,
//   fit_shadow_map(world_light, scene centre, radius, &map)   the light's view and projection
//   clear_shadow_map(map); render_shadow_map(map, mesh, model) for every caster
//   bind_shadow_camera(&map, camera.view)                      eye space → light space
// then point the eye-space light at it (Light::shadow = &map) and draw as usual. shade()
// (internal/lighting.hpp) multiplies that light's diffuse and specular terms by the map's
// visibility at the point: Gouraud and flat per vertex (centroid), Phong per pixel.
//
// Texels hold linear depth along the light's view axis: 0 at `near`, 65535 at `far` (and
// clear), d = round(65535·(w − near)/(far − near)) with w the distance along −z in light space.
// Orthographic maps (directional lights) and perspective maps (spot and area lights, from the
// light's position along its axis) store the same quantity, so bias and blocker distances are
// in scene units for both. The map is rasterised with the library's own set-up (exact top-left
// fill rule, texel centres), both faces, nearest depth wins; no texel outside the view is written.
//
// The lookup at an eye-space point p with normal n and light direction l (lighting.hpp):
//   p is moved to light space (eye_to_light), projected to texel coordinates (tx, ty) and its
//   depth w; outside the map's view (tx, ty outside [0, width) × [0, height), w < near or
//   w > far) the point is lit. Bias (scene units):  b = bias_constant + bias_slope·τ·min(tanθ, 16)·(1 + R)
//   with θ the angle between n and l, τ one texel's width at depth w, R the filter radius in
//   texels; a tap is lit when its texel's depth ≥ the receiver's depth − b.
//   PCF: (2k+1)² taps on a square grid of radius R texels (k = filter), each the nearest texel
//   to its position, a tap outside the map lit; visibility = lit taps / taps.
//   Fixed filter (light_size = 0): R = k (taps one texel apart). Area lights (light_size > 0,
//   PCSS): a blocker search over the same grid with the radius the light subtends at the near
//   plane seen from the receiver, R_s = L·(w − near)/(w·τ_near); no blocker → lit; else, with the
//   blockers' mean depth w_b, the penumbra R = L·(w − w_b)/(w_b·τ) / 2, both clamped to
//   [k, kMaxShadowRadius] texels (k ≥ 1 for PCSS).
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include <cstdint>

#include "fixshade/buffer.hpp"
#include "fixshade/config.hpp"
#include "fixshade/light.hpp"
#include "fixshade/mat.hpp"
#include "fixshade/mesh.hpp"
#include "fixshade/status.hpp"

namespace fixshade {

inline constexpr int kMaxShadowRadius = 16;  // texels: the largest PCF / PCSS radius

struct ShadowMap {
  DepthView depth;  // caller-owned texels, any size from 1×1 to kMaxBufferDim²
  // Set by fit_shadow_map (or by hand):
  Mat4 view = Mat4::identity();        // world → light space (the light at the origin, looking down −z)
  Mat4 projection = Mat4::identity();  // light space → clip (orthographic or perspective, camera.hpp)
  bool perspective = false;
  Q16_16 near = Q16_16::one(), far = Q16_16::from_int(2);  // depth range along −z, 0 < near < far
  // The lookup (see above); fit_shadow_map sets light_size for area lights and keeps the rest.
  Q16_16 bias_constant = Q16_16::from_ratio(1, 64);  // scene units
  Q16_16 bias_slope = Q16_16::from_ratio(3, 2);      // texel widths per unit of tanθ
  uint8_t filter = 1;                                // k ≤ kMaxShadowFilter: (2k+1)² taps
  Q16_16 light_size{};                               // > 0: PCSS with this light width (scene units)
  // Set by bind_shadow_camera:
  Mat4 eye_to_light = Mat4::identity();  // camera eye space → light space
  bool bound = false;
};

// kOk-able map: a valid depth view, near/far range, filter ≤ kMaxShadowFilter, non-negative bias
// and light size, and bound to a camera.
bool shadow_map_valid(const ShadowMap& map);

// The light's view and projection for a scene inside the sphere (centre, radius) (world space):
//   kDirectional  orthographic, looking along −direction from 2·radius beyond the centre, the
//                 sphere's square as the view, near = radius/2, far = 3.5·radius;
//   kSpot         perspective from the light along spot_direction, field of view twice the cut-off
//                 (at least 10°, at most 160°);
//   kRectangle, kDisc  perspective from the light's centre along its emitting normal, half the
//                 field of view atan2(b + radius, max(a, radius/4)) for the sphere's centre a ahead
//                 of the light and b off its axis (in [5°, 80°]); light_size = |edge_u| + |edge_v|,
//                 resp. 2·radius.
// near/far bracket the sphere's distances (near ≥ radius/256). kBadLight for a point light or an
// invalid light, kOutOfRange for a sphere the formats cannot hold.
[[nodiscard]] Status fit_shadow_map(const Light& world_light, Vec3q centre, Q16_16 radius, ShadowMap* map);

// Every texel to the far value (65535).
void clear_shadow_map(const ShadowMap& map);

struct ShadowStats {
  uint32_t triangles_drawn = 0;  // after clipping
  uint32_t texels_covered = 0;   // texel centres covered (before the depth test)
};

// Rasterises the mesh (model → world by `model`) into the map's depth: both faces, clipped to the
// light's near and far planes and the view. kBadMesh, kBadBuffer, kFeatureNotCompiled (no shadow
// feature in this build).
[[nodiscard]] Status render_shadow_map(const ShadowMap& map, const Mesh& mesh, const Mat4& model,
                                       ShadowStats* stats = nullptr);

// eye_to_light = view · camera_view⁻¹ for a rigid camera_view (look_at); kDegenerateCamera if
// camera_view is not a rotation and translation.
[[nodiscard]] Status bind_shadow_camera(ShadowMap* map, const Mat4& camera_view);

}  // namespace fixshade
