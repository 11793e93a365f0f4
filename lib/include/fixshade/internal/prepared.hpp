// SPDX-License-Identifier: MIT
// fixshade/internal/prepared.hpp — the state prepare() leaves for raster().
// Included by render.hpp; the layout is not part of the API, only sizeof(PreparedVertex)
// (the scratch a draw needs per vertex) and sizeof(Prepared) are.
#pragma once

#include <cstdint>

#include "fixshade/features.hpp"
#include "fixshade/internal/lighting.hpp"
#include "fixshade/internal/texture.hpp"
#include "fixshade/internal/vertex.hpp"
#include "fixshade/mesh.hpp"

namespace fixshade {

struct DrawStats;
struct Target;
struct Prepared;
enum class ShadingMode : uint8_t;

// One mesh vertex as the rasteriser needs it, 16 bytes.
struct PreparedVertex {
  int32_t sx, sy;  // screen position in subpixels; sy ≤ kOutside marks a vertex outside the clip
                   // volume, with its outcode in the low bits
  uint32_t z;      // depth·2^F + 2^(F−1) (vertex.hpp ScreenVertex)
  uint32_t color;  // Gouraud: the lit colour, kUnlit until a triangle that survives culling first
                   // needs it: a packed word (internal/raster.hpp), or for textured draws three
                   // 10-bit channels c·1023 (r in bits 20..29, g 10..19, b 0..9)
};
static_assert(sizeof(PreparedVertex) == 16, "PreparedVertex is 16 bytes");

namespace internal {
inline constexpr int32_t kOutside = INT32_MIN;   // sy of an outside vertex: kOutside | outcode
inline constexpr uint32_t kUnlit = 0xFFFFFFFFu;  // never a packed colour (its green field is 63.97)
}  // namespace internal

struct Prepared {
  const Mesh* mesh = nullptr;
  PreparedVertex* vertices = nullptr;  // the caller's scratch
  internal::VertexTransform transform{};
  LightingSetup lighting{};
  bool textured = false;
  internal::TextureSetup texture{};  // when textured
  int32_t frame_width = 0;
  int32_t frame_height = 0;
  ShadingMode shading{};
  bool depth_test = true;
  bool dither = false;
  bool cull_back = true;
  FeatureMask features = 0;     // what this draw uses (required_features)
  const void* trace = nullptr;  // TriangleSink*
  uint8_t* coverage_counts = nullptr;
  bool ready = false;  // prepare() succeeded: raster() may draw it
};

}  // namespace fixshade
