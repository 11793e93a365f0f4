// SPDX-License-Identifier: MIT
// fixshade/precision.hpp — the precision knobs, as a compile-time configuration type.
//
// A build of the library uses one configuration: fixshade::BuildPrecision, which is
// precision::Default unless FIXSHADE_PRECISION names another type (config.hpp). Each knob
// is a constant read with `if constexpr`, so the cost the accuracy sweep measures
// (tools/sweep) is the real cost of that configuration, not a branch. Knobs:
//
//   pow_method, pow_entries, pow_lerp   specular pow: a table of cosⁿ per exponent indexed
//                                       uniformly by cos (kUniform, built per draw), or the
//                                       shared tables indexed by t = 1 − cos (kTIndexed,
//                                       also used for spot exponents) (pow.hpp); 16..1024
//                                       entries, a power of two; linear interpolation or
//                                       the nearest entry
//   color_packed, color_chunk           Gouraud colour stepping: the packed 32-bit word
//                                       restarted every color_chunk pixels, or three wide
//                                       accumulators with color_frac_bits fraction bits
//   color_frac_bits                     fraction bits of the wide colour interpolants (4..16)
//   depth_frac_bits                     fraction bits of the depth interpolant (4..14)
//   unit_frac_bits                      fraction bits kept in unit vectors (normals, light
//                                       and half vectors): 14 = Q2.14, 7 = the values of
//                                       Q1.7 (math.hpp quantize_unit; the container and so
//                                       the multiply cost stay Q2.14)
//   rsqrt_entries, rsqrt_newton         rsqrt first-guess table (24, 48, 96, 192, 384 or 768
//                                       entries) and correction steps 0..3 (math.hpp); used
//                                       by every normalisation, so Phong shading feels it most
//   subpixel_bits                       vertex snapping precision (0..6)
//   perspective, perspective_span       attribute interpolation: affine (screen-linear, as
//                                       GL allows), exact perspective-correct per pixel, or
//                                       corrected every perspective_span pixels
#pragma once

#include <cstdint>

namespace fixshade::precision {

enum class PowMethod : uint8_t { kUniform, kTIndexed };
enum class Perspective : uint8_t { kAffine, kExact, kEveryN };

template <PowMethod PowM = PowMethod::kTIndexed, int PowEntries = 64, bool PowLerp = true, bool ColorPacked = true,
          int ColorChunk = 8, int ColorFracBits = 16, int DepthFracBits = 14, int UnitFracBits = 14,
          int RsqrtEntries = 192, int RsqrtNewton = 1, int SubpixelBits = 4, Perspective Persp = Perspective::kAffine,
          int PerspSpan = 16>
struct Config {
  static constexpr PowMethod pow_method = PowM;
  static constexpr int pow_entries = PowEntries;
  static constexpr bool pow_lerp = PowLerp;
  static constexpr bool color_packed = ColorPacked;
  static constexpr int color_chunk = ColorChunk;
  static constexpr int color_frac_bits = ColorFracBits;
  static constexpr int depth_frac_bits = DepthFracBits;
  static constexpr int unit_frac_bits = UnitFracBits;
  static constexpr int rsqrt_entries = RsqrtEntries;
  static constexpr int rsqrt_newton = RsqrtNewton;
  static constexpr int subpixel_bits = SubpixelBits;
  static constexpr Perspective perspective = Persp;
  static constexpr int perspective_span = PerspSpan;

  static_assert(PowEntries >= 16 && PowEntries <= 1024, "pow_entries in [16, 1024]");
  static_assert(ColorChunk >= 1 && ColorChunk <= 16, "color_chunk in [1, 16] keeps packed drift < ½ LSB");
  static_assert(ColorFracBits >= 4 && ColorFracBits <= 16, "color_frac_bits in [4, 16]");
  static_assert(DepthFracBits >= 4 && DepthFracBits <= 14, "depth_frac_bits in [4, 14]");
  static_assert(UnitFracBits >= 6 && UnitFracBits <= 14, "unit_frac_bits in [6, 14]");
  static_assert(RsqrtEntries == 24 || RsqrtEntries == 48 || RsqrtEntries == 96 || RsqrtEntries == 192 ||
                    RsqrtEntries == 384 || RsqrtEntries == 768,
                "rsqrt_entries: 3·2^k for k in 3..8 (24 .. 768)");
  static_assert(RsqrtNewton >= 0 && RsqrtNewton <= 3, "rsqrt_newton in [0, 3]");
  static_assert(SubpixelBits >= 0 && SubpixelBits <= 6, "subpixel_bits in [0, 6]");
  static_assert(PerspSpan >= 2 && PerspSpan <= 64, "perspective_span in [2, 64]");
};

// The shipped default: the configuration on the accuracy-versus-cost Pareto front chosen in
// docs/accuracy.md.
using Default = Config<>;

}  // namespace fixshade::precision

#ifndef FIXSHADE_PRECISION
#define FIXSHADE_PRECISION ::fixshade::precision::Default
#endif

namespace fixshade {
using BuildPrecision = FIXSHADE_PRECISION;
}  // namespace fixshade
