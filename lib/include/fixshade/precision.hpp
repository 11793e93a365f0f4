// SPDX-License-Identifier: MIT
// fixshade/precision.hpp — the precision knobs, as one compile-time configuration type.
//
// A build of the library uses one configuration, fixshade::BuildPrecision: precision::Default
// unless FIXSHADE_PRECISION names another type (config.hpp). A configuration is a struct that
// derives from precision::Default and overrides the members it changes, by name:
//
//   struct CoarsePow : fixshade::precision::Default {
//     static constexpr int pow_entries = 16;
//     static constexpr bool pow_lerp = false;
//   };
//
// Each knob is a constant read with `if constexpr`, so the cost the accuracy sweep measures
// (tools/sweep, docs/accuracy.md) is the real cost of that configuration, not a branch.
// precision::check<P>() states every range; the library static_asserts it for its build.
//
//   pow_method, pow_entries, pow_lerp   specular pow: the shared tables indexed by t = 1 − cos
//                                       (kTIndexed, also used for spot exponents), or a table of
//                                       cosⁿ per exponent indexed uniformly by cos (kUniform,
//                                       built per draw); 16..1024 entries, a power of two; linear
//                                       interpolation or the nearest entry
//   color_packed, color_chunk           Gouraud colour stepping: one packed 32-bit word for the
//                                       three channels, restarted from the wide values every
//                                       color_chunk pixels (1..16), or three wide accumulators
//   color_frac_bits                     fraction bits of the wide colour interpolants (4..16)
//   depth_frac_bits                     fraction bits of the depth interpolant (4..14)
//   unit_frac_bits                      fraction bits kept in unit vectors (normals, light and
//                                       half vectors): 14 = Q2.14, 7 = the values of Q1.7; the
//                                       container (and so the multiply cost) stays Q2.14
//   rsqrt_entries, rsqrt_newton         rsqrt first-guess table (24, 48, 96, 192, 384 or 768
//                                       entries) and correction steps (0..3), used by every
//                                       normalisation
//   subpixel_bits                       vertex snapping precision (0..8)
//   perspective, perspective_span       attribute interpolation: affine (screen-linear, as GL
//                                       allows), exact perspective-correct per pixel, or corrected
//                                       every perspective_span pixels (2..64), for colours and
//                                       Phong's normals and eye positions
//   texture_perspective,                the same choice for texture coordinates: exact, every N
//   texture_perspective_span            pixels (N a power of two, 2..64; linear in between) or
//                                       affine (a textured draw's colours, normals and eye
//                                       positions follow `perspective`)
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include <cstdint>

#include "fixshade/config.hpp"

namespace fixshade::precision {

enum class PowMethod : uint8_t { kUniform, kTIndexed };
enum class Perspective : uint8_t { kAffine, kExact, kEveryN };

// The shipped default. docs/accuracy.md measures it against every other configuration and says
// why each knob is where it is.
struct Default {
  static constexpr PowMethod pow_method = PowMethod::kTIndexed;
  static constexpr int pow_entries = 32;
  static constexpr bool pow_lerp = true;
  static constexpr bool color_packed = true;
  static constexpr int color_chunk = 16;
  static constexpr int color_frac_bits = 16;
  static constexpr int depth_frac_bits = 14;
  static constexpr int unit_frac_bits = 14;
  static constexpr int rsqrt_entries = 192;
  static constexpr int rsqrt_newton = 1;
  static constexpr int subpixel_bits = 8;
  static constexpr Perspective perspective = Perspective::kAffine;
  static constexpr int perspective_span = 16;
  static constexpr Perspective texture_perspective = Perspective::kEveryN;
  static constexpr int texture_perspective_span = 16;
};

constexpr bool is_pow2(int n) {
  return n > 0 && (n & (n - 1)) == 0;
}

// Every knob inside its range, and the combinations the pipeline supports.
template <typename P>
constexpr bool check() {
  static_assert(is_pow2(P::pow_entries) && P::pow_entries >= 16 && P::pow_entries <= 1024,
                "pow_entries: a power of two in [16, 1024]");
  static_assert(P::color_chunk >= 1 && P::color_chunk <= 16, "color_chunk in [1, 16] keeps packed drift < ½ LSB");
  static_assert(P::color_frac_bits >= 4 && P::color_frac_bits <= 16, "color_frac_bits in [4, 16]");
  static_assert(!P::color_packed || P::color_frac_bits == 16,
                "the packed colour word is derived from 16-bit fractions");
  static_assert(P::depth_frac_bits >= 4 && P::depth_frac_bits <= 14,
                "depth_frac_bits in [4, 14] (depth differences stay in int32)");
  static_assert(P::unit_frac_bits >= 6 && P::unit_frac_bits <= 14, "unit_frac_bits in [6, 14]");
  static_assert(P::rsqrt_entries == 24 || P::rsqrt_entries == 48 || P::rsqrt_entries == 96 || P::rsqrt_entries == 192 ||
                    P::rsqrt_entries == 384 || P::rsqrt_entries == 768,
                "rsqrt_entries: 3·2^k for k in 3..8 (24 .. 768)");
  static_assert(P::rsqrt_newton >= 0 && P::rsqrt_newton <= 3, "rsqrt_newton in [0, 3]");
  static_assert(P::subpixel_bits >= 0 && P::subpixel_bits <= 8,
                "subpixel_bits in [0, 8] (edge set-up stays in 32 bits up to 8)");
  static_assert(P::perspective_span >= 2 && P::perspective_span <= 64, "perspective_span in [2, 64]");
  static_assert(
      is_pow2(P::texture_perspective_span) && P::texture_perspective_span >= 2 && P::texture_perspective_span <= 64,
      "texture_perspective_span: a power of two in [2, 64]");
  static_assert(!(P::color_packed && P::perspective != Perspective::kAffine),
                "perspective-correct colour needs the wide colour path (color_packed = false)");
  return true;
}

}  // namespace fixshade::precision

#ifdef FIXSHADE_PRECISION_HEADER
#include FIXSHADE_PRECISION_HEADER  // defines the type FIXSHADE_PRECISION names (tools/sweep)
#endif
#ifndef FIXSHADE_PRECISION
#define FIXSHADE_PRECISION ::fixshade::precision::Default
#endif

namespace fixshade {
using BuildPrecision = FIXSHADE_PRECISION;
static_assert(precision::check<BuildPrecision>());
}  // namespace fixshade
