// SPDX-License-Identifier: MIT
// fixshade/internal/prepared.hpp — the state prepare() leaves for raster().
// Included by render.hpp; the layout is not part of the API, only sizeof(PreparedVertex)
// (the scratch a draw needs per vertex) is.
#pragma once

#include <cstdint>

#include "fixshade/effects.hpp"
#include "fixshade/lighting.hpp"
#include "fixshade/mat.hpp"
#include "fixshade/mesh.hpp"
#include "fixshade/vec.hpp"

namespace fixshade {

struct DrawOptions;
struct DrawStats;
struct Target;
struct Prepared;

struct PreparedVertex {
  int32_t clip[4];  // clip coordinates x, y, z, w (Q16.16)
  int32_t sx, sy;   // screen position in subpixels (valid when outcode == 0)
  int32_t depth;    // depth·2^14 + 2^13 (valid when outcode == 0), see raster.hpp
  Vec3q eye;        // eye-space position (valid when state & kHasEye)
  Vec3u normal;     // eye-space unit normal, zero when the mesh has none (kHasEye)
  uint8_t outcode;  // bit per clip plane the vertex is outside of
  uint8_t state;    // kHasEye | kLit: eye data and colour are computed on first use,
                    // so vertices of culled triangles never pay for them
  Rgb color;        // lit colour, [0,1] per channel (Gouraud)
};

using RasterFn = Status (*)(const Prepared&, const Target&, DrawStats*);

inline constexpr uint8_t kHasEye = 1, kLit = 2;

struct Prepared {
  const Mesh* mesh = nullptr;
  Mat4 model_view{};
  NormalMatrix normal_matrix{};
  PreparedVertex* vertices = nullptr;
  LightingSetup lighting{};
  EffectMask mask = 0;          // the effect set this draw was dispatched to
  EffectMask derived_mask = 0;  // the minimal effect set the draw needs
  int32_t frame_width = 0;
  int32_t frame_height = 0;
  int32_t guard = 1;  // guard band: |x|, |y| ≤ guard·w in clip space
  bool depth_test = true;
  bool dither = false;
  bool cull_back = true;
  const void* trace = nullptr;  // TriangleSink*
  uint8_t* coverage_counts = nullptr;
  RasterFn fn = nullptr;
};

}  // namespace fixshade
