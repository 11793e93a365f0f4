// SPDX-License-Identifier: MIT
// Which effect sets are compiled in, and the dispatch from a draw's minimal set to one.
//
// FIXSHADE_EFFECT_SETS (config.hpp) may name a list of masks (comma-separated EffectMask
// constant expressions) to restrict the build; by default the general path of each shading
// mode plus the specialised sets listed in kDefaultSets are compiled.
#include "fixshade/internal/pipeline.hpp"

namespace fixshade::internal {
namespace {

using namespace effect;

struct Entry {
  EffectMask mask;
  RasterFn fn;
};

template <EffectMask... Ms>
constexpr auto make_table() {
  struct Table {
    Entry e[sizeof...(Ms)];
  };
  return Table{{Entry{Ms, &raster_impl<Ms>}...}};
}

#ifdef FIXSHADE_EFFECT_SETS
constexpr auto kTable = make_table<FIXSHADE_EFFECT_SETS>();
#else
// Specialised sets for the common cases, each with depth test and back-face culling, then
// the general path of every shading mode (any raster options, any lighting).
constexpr EffectMask kDC = kDepthTest | kCullBack;
constexpr auto kTable = make_table<
    // Gouraud: ambient only; + one or more directional diffuse; + Blinn specular
    kShadeGouraud | kDC | kAmbient, kShadeGouraud | kDC | kAmbient | kDiffuse | kVaryingColor,
    kShadeGouraud | kDC | kAmbient | kDiffuse | kSpecular | kBlinn | kVaryingColor,
    kShadeGouraud | kDC | kAmbient | kDiffuse | kSpecular | kVaryingColor,
    // Flat
    kShadeFlat | kDC | kAmbient, kShadeFlat | kDC | kAmbient | kDiffuse,
    kShadeFlat | kDC | kAmbient | kDiffuse | kSpecular | kBlinn,
    // Phong: the same four as Gouraud
    kShadePhong | kDC | kAmbient, kShadePhong | kDC | kAmbient | kDiffuse | kVaryingColor,
    kShadePhong | kDC | kAmbient | kDiffuse | kSpecular | kBlinn | kVaryingColor,
    kShadePhong | kDC | kAmbient | kDiffuse | kSpecular | kVaryingColor,
#if !defined(__arm__)
    // The other bundled scenes' own sets (scenes/*.json; docs/effects.md), so that each
    // renders through its derived set on the host: phong_highlight (Phong r·v, local viewer),
    // spot_plane (spot, Blinn, local viewer), eight_lights (everything but Phong r·v),
    // obj_vase (attenuated point + directional), obj_mushroom (spot, local viewer),
    // point_lights (flat, dithered, attenuated points, Phong r·v). Left out of Arm builds by
    // default: each instantiation costs several KiB of flash on M0+ (docs/effects.md), and a
    // product names the sets it renders in FIXSHADE_EFFECT_SETS instead.
    kShadePhong | kDC | kAmbient | kDiffuse | kSpecular | kLocalViewer | kVaryingColor,
    kShadePhong | kDC | kAmbient | kDiffuse | kSpecular | kBlinn | kPositional | kSpot | kLocalViewer | kVaryingColor,
    kShadePhong | kDC | kAmbient | kDiffuse | kSpecular | kBlinn | kPositional | kAttenuation | kSpot | kLocalViewer |
        kVaryingColor,
    kShadeGouraud | kDC | kAmbient | kDiffuse | kSpecular | kBlinn | kPositional | kAttenuation | kVaryingColor,
    kShadeGouraud | kDC | kAmbient | kDiffuse | kSpecular | kBlinn | kPositional | kSpot | kLocalViewer | kVaryingColor,
    kShadeFlat | kDC | kDither | kAmbient | kDiffuse | kSpecular | kPositional | kAttenuation,
#endif
    // General paths
    kShadeFlat | kGeneral, kShadeGouraud | kGeneral, kShadePhong | kGeneral>();
#endif

}  // namespace

EffectMask derive_mask(const Prepared& p, const DrawOptions& o) {
  EffectMask m = lighting_effects(p.lighting);
  switch (o.shading) {
    case ShadingMode::kFlat:
      m |= kShadeFlat;
      break;
    case ShadingMode::kGouraud:
      m |= kShadeGouraud;
      break;
    case ShadingMode::kPhong:
      m |= kShadePhong;
      break;
  }
  if (o.depth_test) m |= kDepthTest;
  if (o.dither) m |= kDither;
  if (o.cull_back) m |= kCullBack;
  // Colour varies across a triangle when anything depends on position or orientation.
  if (o.shading != ShadingMode::kFlat && (m & (kDiffuse | kSpecular | kPositional)) != 0) m |= kVaryingColor;
  return m;
}

RasterFn find_instantiation(EffectMask want, EffectMask* chosen) {
  for (const Entry& e : kTable.e)
    if (e.mask == want) {
      *chosen = e.mask;
      return e.fn;
    }
  // Fall back to the general path of the same shading mode: bit-identical output.
  const EffectMask g = general_mask(want) & (kShadingBits | kGeneral);
  for (const Entry& e : kTable.e)
    if (e.mask == g) {
      *chosen = e.mask;
      return e.fn;
    }
  return nullptr;
}

}  // namespace fixshade::internal
