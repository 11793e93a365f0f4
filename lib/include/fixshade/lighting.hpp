// fixshade/lighting.hpp — evaluation of the lighting model of light.hpp.
// (Interface fixed here; implementation being written — see tests/test_lighting.cpp.)
#pragma once

#include "fixshade/effects.hpp"
#include "fixshade/light.hpp"

namespace fixshade {

// Per-draw precomputed lighting state: products of material and light colours, the
// lights' eye-space data and the pow tables chosen for the shininess and spot exponents.
struct LightingSetup {
  LightingParams params{};
  Material material{};
};

// Validates params and material and fills *out. kTooManyLights, kBadLight, kBadMaterial.
[[nodiscard]] Status prepare_lighting(const LightingParams& params, const Material& material,
                                      LightingSetup* out);

// The minimal lighting bits (effect::kLightingBits) this setup needs.
EffectMask lighting_effects(const LightingSetup& setup);

// The lit colour at eye-space point p with unit normal n (Q2.14, |n| within 2^-12 of 1),
// each channel clamped to [0, 1] (Q16.16, 0 .. 65536).
template <EffectMask M>
Rgb shade(const LightingSetup& setup, Vec3q p, Vec3u n);

}  // namespace fixshade
