// SPDX-License-Identifier: MIT
// One bundled scene in its own shading mode, full frame, for the feature report: FT_SCENE
// names a tools/scene2header header (FT_SCENE.hpp, namespace FT_SCENE). Clears, then
// prepare() + raster() of every draw call in order; writes the frame (little-endian RGB565,
// rows top to bottom) to frame.rgb565 and prints the instructions of the draw calls (clears
// excluded), the covered pixels and the union of the features the draws used. Built once
// against the full library and once against a library compiled with exactly the scene's
// features (tools/features-report compares the two frames and the two counts).
#include <cstdint>

#include "fixshade/render.hpp"
#include "fw.hpp"

#define FT_STR2(x) #x
#define FT_STR(x) FT_STR2(x)
#include FT_STR(FT_SCENE.hpp)

namespace fs = fixshade;
namespace sc = FT_SCENE;

namespace {
fs::ColorBuffer<sc::kWidth, sc::kHeight> g_color;
fs::DepthBuffer<sc::kWidth, sc::kHeight> g_depth;
fs::PreparedVertex g_scratch[sc::kMaxVertices];
fs::Prepared g_prepared;
}  // namespace

int fw_main() {
  fw::print("scene ");
  fw::print(sc::kName);
  fw::print("\n");
  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  uint32_t t1 = fw_icount();
  FW_PIN(t1);
  const uint32_t overhead = t1 - t0;

  fs::Target target;
  target.color = g_color.view();
  target.depth = g_depth.view();
  target.frame_width = sc::kWidth;
  target.frame_height = sc::kHeight;
  target.color.fill(sc::kClearColor);
  target.depth.fill(fs::kDepthClear);
  uint32_t icount = 0, pixels = 0;
  fs::FeatureMask used = 0;
  for (uint32_t i = 0; i < sc::kDrawCount; ++i) {
    const fs::DrawCall& call = sc::kDraws[i];
    fs::DrawStats stats;
    t0 = fw_icount();
    FW_PIN(t0);
    fs::Status s = fs::prepare(call, sc::kWidth, sc::kHeight, g_scratch, sc::kMaxVertices, &g_prepared);
    FW_PIN(s);
    if (s == fs::Status::kOk) s = fs::raster(g_prepared, target, &stats);
    FW_PIN(s);
    t1 = fw_icount();
    icount += t1 - t0 - overhead;
    if (s != fs::Status::kOk) {
      fw::print("ft_scene: draw call failed: ");
      fw::print(fs::to_string(s));
      fw::print("\n");
      fw::print_value("missing features", fs::missing_features(call));
      return 1;
    }
    used |= g_prepared.features;
    pixels += stats.pixels_covered;
  }
  fw::print_value("features", used);
  fw::print_value("compiled features", fs::kCompiledFeatures);
  fw::print_value("icount frame", icount);
  fw::print_value("pixels_covered", pixels);
  if (!fw::write_file("frame.rgb565", g_color.pixels, sizeof g_color.pixels)) {
    fw::print("ft_scene: cannot write frame.rgb565\n");
    return 1;
  }
  return 0;
}
