// SPDX-License-Identifier: MIT
// fixshade/config.hpp — the whole-build choices, in one place.
//
// Everything else is a template parameter or an argument. Define these before including
// any fixshade header (or on the compiler command line).
//
//   FIXSHADE_ASSERT_HOOK(file, line, expr)
//       Called when an internal invariant breaks (never for bad input, which gets a
//       Status). Default: __builtin_trap(). A firmware project may route it to its own
//       fault handler; host tests route it to a failing check.
//   FIXSHADE_ENABLE_ASSERTS
//       1 to evaluate invariant checks (default: 1 unless NDEBUG is defined).
//   FIXSHADE_PRECISION
//       The precision preset type (fixshade::precision::*) the renderer is instantiated
//       with by default; the accuracy sweep rebuilds with others. Default: precision::Default.
//   FIXSHADE_FEATURES
//       The feature set compiled into this build, a mask of fixshade::feature bits
//       (features.hpp); draws needing another feature return Status::kFeatureNotCompiled.
//       Default: every feature. CMake: -DFIXSHADE_FEATURES="gouraud_shading;specular".
//   FIXSHADE_NO_SIMD
//       Defined: x86 builds compile the portable C loop for packed Gouraud spans instead of
//       SSE2 blocks of 8 pixels (the frames are the same; only lib/src/raster.cpp reads it).
//       Armv6-M and Armv7-M have their own span loops in Thumb assembly at -O1 and above
//       (Armv6-M: not at -Os, where GCC reserves the high registers they need).
#pragma once

// clang-format off
#include "fixshade/requirements.hpp"  // first: C++17 and a 32-bit target, or one clear #error
// clang-format on

#include <cstdint>

#ifndef FIXSHADE_ENABLE_ASSERTS
#ifdef NDEBUG
#define FIXSHADE_ENABLE_ASSERTS 0
#else
#define FIXSHADE_ENABLE_ASSERTS 1
#endif
#endif

#ifndef FIXSHADE_ASSERT_HOOK
#define FIXSHADE_ASSERT_HOOK(file, line, expr) __builtin_trap()
#endif

#if FIXSHADE_ENABLE_ASSERTS
#define FIXSHADE_ASSERT(expr) \
  ((expr) ? static_cast<void>(0) : static_cast<void>(FIXSHADE_ASSERT_HOOK(__FILE__, __LINE__, #expr)))
#else
#define FIXSHADE_ASSERT(expr) static_cast<void>(0)
#endif

// Internal: marks a helper that Armv6-M builds (Cortex-M0, M0+: the parts with the least flash)
// keep out of line, one copy instead of one per call site; other cores inline it. Used where
// the copy saves flash at no cost to the benchmark frame (a 64-bit product or division, set-up
// arithmetic, an edge's start, a matrix product).
//
// FIXSHADE_V6M_COLD marks a function that runs once per draw, per frame or per mesh (set-up,
// validation, fitting a shadow map, estimating normals), never per vertex, triangle or pixel.
// Armv6-M builds give it GCC's cold attribute: compiled for size, and calls to it are laid out as
// the unlikely path. Other cores compile it as before.
#if (defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)) && defined(__OPTIMIZE__)
#define FIXSHADE_V6M_OUTLINE __attribute__((noinline))
#define FIXSHADE_V6M_COLD __attribute__((cold))
#define FIXSHADE_COMPACT_CODE 1
#else
#define FIXSHADE_V6M_OUTLINE
#define FIXSHADE_V6M_COLD
#define FIXSHADE_COMPACT_CODE 0
#endif

namespace fixshade {

// Internal: true where code outside the benchmark's path (area lights, shadows, textures, the
// general lighting forms) takes its smaller form, at some cost in speed on that core: Armv6-M,
// whose parts have the least flash. Both forms compute the same results, bit for bit; other cores
// keep the faster form.
inline constexpr bool kCompactCode = FIXSHADE_COMPACT_CODE != 0;

inline constexpr int kMaxLights = 8;             // lights per draw
inline constexpr int kMaxShininess = 2048;       // n_shiny range is [0, kMaxShininess]
inline constexpr int kMaxSpotExponent = 128;     // spot exponent range [0, 128]
inline constexpr int kMaxAreaLights = 4;         // area lights plus shadowed lights per draw (within kMaxLights)
inline constexpr int kMaxAreaSamples = 8;        // sampled area lights: up to 8² = 64 points
inline constexpr int kDiscSides = 12;            // the exact form draws a disc light as this regular polygon
inline constexpr int kMaxShadowFilter = 3;       // PCF radius: up to (2·3 + 1)² = 49 taps
inline constexpr int kMaxBufferDim = 4096;       // width and height of a colour/depth view
inline constexpr uint32_t kMaxVertices = 65535;  // uint16 indices

// Internal: true in a build optimised for size (-Os and -Oz define __OPTIMIZE_SIZE__ in GCC and
// Clang). Set-up code with a fast path beside a general one of the same result keeps only the
// general one there.
#if defined(__OPTIMIZE_SIZE__)
inline constexpr bool kOptimizeSize = true;
#else
inline constexpr bool kOptimizeSize = false;
#endif

}  // namespace fixshade
