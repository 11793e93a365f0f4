// SPDX-License-Identifier: MIT
// The smallest program that draws: links what a product using the library's draw call
// pulls in for the effect sets it was built with (tools/effects-report measures the library
// sections in its map, one build per effect set).
#include <cstdint>

#include "fixshade/render.hpp"
#include "fw.hpp"
#include "fx_variants.hpp"

namespace fs = fixshade;

namespace {
fs::ColorBuffer<bench::kWidth, 16> g_color;
fs::DepthBuffer<bench::kWidth, 16> g_depth;
fs::PreparedVertex g_scratch[bench::kVertices];
}  // namespace

int fw_main() {
  fs::Camera camera;
  fs::DrawCall call;
  if (fx::make_call(fx::Variant::kBench, &camera, &call) != fs::Status::kOk) return 1;
  fs::Target target;
  target.color = g_color.view();
  target.depth = g_depth.view();
  target.frame_width = bench::kWidth;
  target.frame_height = bench::kHeight;
  target.band_y = 112;
  return fs::draw(call, target, g_scratch, bench::kVertices, nullptr) == fs::Status::kOk ? 0 : 2;
}
