// host_sim/ref_lighting.hpp — the lighting model of light.hpp in double precision.
//
// The same equation as the library (GL 1.x fixed function, numerics.md §1) with exact
// std::pow and no quantisation, and the same edge conventions as lighting.hpp:
//   - a light exactly at the point (l = 0): no diffuse or specular, a spot's −l·s is 0;
//   - att = 1/(kc + kl·d + kq·d²); a zero denominator gives att = 1e30 (the fixed path
//     saturates at 65536, so any non-zero product reaches the clamp in both);
//   - Blinn with l + v = 0: cos(n, h) = 0; local viewer at the eye: v = (0, 0, 1);
//   - 0^0 = 1 (n_shiny or spot exponent 0); spot cone only for kSpot with cutoff < 180°.
// Lights are in eye space (LightD::view_space is not consulted).
#pragma once

#include <vector>

#include "scene.hpp"

namespace fixshade::host {

struct RefLighting {
  MaterialD material{};
  std::vector<LightD> lights;  // eye space
  V3 global_ambient{};
  bool blinn = true;
  bool local_viewer = false;
};

// Each channel clamped to [0, 1].
V3 ref_shade(const RefLighting& lighting, V3 p_eye, V3 n_unit);
// The sum before the clamp (for tests of single terms).
V3 ref_shade_unclamped(const RefLighting& lighting, V3 p_eye, V3 n_unit);
// Convenience form for the reference renderer: global ambient, Blinn and viewer flags
// from the scene, lights already moved to eye space.
V3 ref_shade(const SceneD& scene, const std::vector<LightD>& eye_lights, const MaterialD& m, V3 p_eye, V3 n_unit);

}  // namespace fixshade::host
