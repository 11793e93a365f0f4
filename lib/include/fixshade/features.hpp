// SPDX-License-Identifier: MIT
// fixshade/features.hpp — the feature set: whole features a build compiles in or leaves out.
//
// A firmware that never uses a feature removes it from the build, and with it the feature's
// code and tables (that is where the flash saving is); a draw is otherwise free to use every
// compiled feature, and pays at run time only for what its lighting and options call for
// (a prepared draw skips every term that is exactly zero, per light, see render.hpp).
//
// The set is one mask, FIXSHADE_FEATURES (config.hpp; the CMake cache variable of the same
// name takes a list of the names below). Default: every feature. A draw that needs a feature
// the build left out is refused by prepare() with Status::kFeatureNotCompiled;
// missing_features(call) (render.hpp) names which, and feature_name() spells each.
//
//   kFlatShading, kGouraudShading, kPhongShading  the shading modes (ShadingMode)
//   kNoDepthTest        drawing with DrawOptions::depth_test = false (its own span loops)
//   kDither             4×4 ordered dither before RGB565 rounding (the per-pixel colour path)
//   kSpecular           specular terms (Blinn-Phong n·h; any light with s_m·s_i ≠ 0)
//   kPhongSpecular      the Phong r·v specular model (SpecularModel::kPhong)
//   kLocalViewer        Viewer::kLocal (v towards the eye instead of (0, 0, 1))
//   kPointLight         point and spot lights (positional: l per point)
//   kSpotLight          spot cones and exponents
//   kAttenuation        1/(kc + kl·d + kq·d²) for positional lights with (kc, kl, kq) ≠ (1, 0, 0)
//   kTexture            textured draws (texture.hpp): RGB565 texels, nearest filtering, any size
//                       and wrap, modulate and replace
//   kTextureBilinear    bilinear filtering (TextureFilter::kBilinear)
//   kTextureFormats     the kIndexed8 and kGrey4 texel formats
//   kMipmap             textures with more than one level
//   kAreaLight          rectangle and disc lights (LightType::kRectangle, kDisc; light.hpp)
//   kShadow             shadow-map lookups (Light::shadow; shadow.hpp) and rendering shadow maps
//   kDiagnostics        the host tools' instrumentation of a draw: DrawOptions::trace (every
//                       rasterised triangle to a TriangleSink) and DrawOptions::coverage_counts
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include <cstdint>

#include "fixshade/config.hpp"

namespace fixshade {

using FeatureMask = uint32_t;

namespace feature {
inline constexpr FeatureMask kFlatShading = 1u << 0;
inline constexpr FeatureMask kGouraudShading = 1u << 1;
inline constexpr FeatureMask kPhongShading = 1u << 2;
inline constexpr FeatureMask kNoDepthTest = 1u << 3;
inline constexpr FeatureMask kDither = 1u << 4;
inline constexpr FeatureMask kSpecular = 1u << 5;
inline constexpr FeatureMask kPhongSpecular = 1u << 6;
inline constexpr FeatureMask kLocalViewer = 1u << 7;
inline constexpr FeatureMask kPointLight = 1u << 8;
inline constexpr FeatureMask kSpotLight = 1u << 9;
inline constexpr FeatureMask kAttenuation = 1u << 10;
inline constexpr FeatureMask kTexture = 1u << 11;
inline constexpr FeatureMask kTextureBilinear = 1u << 12;
inline constexpr FeatureMask kTextureFormats = 1u << 13;
inline constexpr FeatureMask kMipmap = 1u << 14;
inline constexpr FeatureMask kAreaLight = 1u << 15;
inline constexpr FeatureMask kShadow = 1u << 16;
inline constexpr FeatureMask kDiagnostics = 1u << 17;
inline constexpr int kCount = 18;
inline constexpr FeatureMask kAll = (1u << kCount) - 1;
}  // namespace feature

#ifndef FIXSHADE_FEATURES
#define FIXSHADE_FEATURES ::fixshade::feature::kAll
#endif

// The features this build compiled in.
inline constexpr FeatureMask kCompiledFeatures = FIXSHADE_FEATURES;
static_assert((kCompiledFeatures & ~feature::kAll) == 0, "FIXSHADE_FEATURES names an unknown feature bit");
static_assert((kCompiledFeatures & (feature::kFlatShading | feature::kGouraudShading | feature::kPhongShading)) != 0,
              "FIXSHADE_FEATURES must keep at least one shading mode");

// True when every feature in f is compiled in (for `if constexpr`).
constexpr bool compiled(FeatureMask f) {
  return (kCompiledFeatures & f) == f;
}

// The name of one feature bit ("phong_shading", "spot_light", …); "unknown" for anything else.
constexpr const char* feature_name(FeatureMask single) {
  switch (single) {
    case feature::kFlatShading:
      return "flat_shading";
    case feature::kGouraudShading:
      return "gouraud_shading";
    case feature::kPhongShading:
      return "phong_shading";
    case feature::kNoDepthTest:
      return "no_depth_test";
    case feature::kDither:
      return "dither";
    case feature::kSpecular:
      return "specular";
    case feature::kPhongSpecular:
      return "phong_specular";
    case feature::kLocalViewer:
      return "local_viewer";
    case feature::kPointLight:
      return "point_light";
    case feature::kSpotLight:
      return "spot_light";
    case feature::kAttenuation:
      return "attenuation";
    case feature::kTexture:
      return "texture";
    case feature::kTextureBilinear:
      return "texture_bilinear";
    case feature::kTextureFormats:
      return "texture_formats";
    case feature::kMipmap:
      return "mipmap";
    case feature::kAreaLight:
      return "area_light";
    case feature::kShadow:
      return "shadow";
    case feature::kDiagnostics:
      return "diagnostics";
    default:
      return "unknown";
  }
}

}  // namespace fixshade
