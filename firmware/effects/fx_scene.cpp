// SPDX-License-Identifier: MIT
// One scene rendered twice, full frame: through the effect sets its draws dispatch to and
// through the general path (DrawOptions::force_general). The two frames (colour and depth)
// must be bit-identical, else the program fails. Prints per draw the derived and the
// dispatched effect mask, and the instructions of all draw calls (prepare + raster, clears
// excluded) of each path; tools/effects-report reads them.
//
// FX_ALL_MODES: the same in all three shading modes, the scene's own first.
// The scene: FX_SCENE names a tools/scene2header header (FX_SCENE.hpp, namespace FX_SCENE),
// or FX_VARIANT picks one of fx_variants.hpp (0 benchmark, 1 diffuse, 2 ambient).
#include <cstdint>

#include "fixshade/render.hpp"
#include "fw.hpp"

namespace fs = fixshade;

#if defined(FX_SCENE)
#define FX_STR2(x) #x
#define FX_STR(x) FX_STR2(x)
#include FX_STR(FX_SCENE.hpp)
namespace sc {
using namespace FX_SCENE;
inline constexpr uint32_t kDraws_n = kDrawCount;
inline bool make_draws(fs::Camera*, fs::DrawCall* out) {
  for (uint32_t i = 0; i < kDrawCount; ++i) out[i] = kDraws[i];
  return true;
}
}  // namespace sc
#else
#include "fx_variants.hpp"
namespace sc {
inline constexpr const char* kName = FX_VARIANT == 0 ? "benchmark" : FX_VARIANT == 1 ? "fx_diffuse" : "fx_ambient";
inline constexpr int32_t kWidth = bench::kWidth, kHeight = bench::kHeight;
inline constexpr uint16_t kClearColor = 0;
inline constexpr uint32_t kDraws_n = 1, kMaxVertices = bench::kVertices;
inline bool make_draws(fs::Camera* camera, fs::DrawCall* out) {
  return fx::make_call(static_cast<fx::Variant>(FX_VARIANT), camera, out) == fs::Status::kOk;
}
}  // namespace sc
#endif

namespace {
fs::ColorBuffer<sc::kWidth, sc::kHeight> g_color[2];
fs::DepthBuffer<sc::kWidth, sc::kHeight> g_depth[2];
fs::PreparedVertex g_scratch[sc::kMaxVertices];
fs::Prepared g_prepared;
fs::DrawCall g_draws[sc::kDraws_n];
fs::Camera g_camera;

// Renders every draw into buffer k; *icount: the draw calls' instructions.
bool render(int k, bool general, uint32_t overhead, uint32_t* icount, uint32_t* pixels) {
  fs::Target target;
  target.color = g_color[k].view();
  target.depth = g_depth[k].view();
  target.frame_width = sc::kWidth;
  target.frame_height = sc::kHeight;
  target.color.fill(sc::kClearColor);
  target.depth.fill(fs::kDepthClear);
  *icount = 0;
  *pixels = 0;
  for (uint32_t i = 0; i < sc::kDraws_n; ++i) {
    fs::DrawCall call = g_draws[i];
    call.options.force_general = general;
    fs::DrawStats stats;
    uint32_t t0 = fw_icount();
    FW_PIN(t0);
    fs::Status s = fs::prepare(call, sc::kWidth, sc::kHeight, g_scratch, sc::kMaxVertices, &g_prepared);
    FW_PIN(s);
    if (s == fs::Status::kOk) s = fs::raster(g_prepared, target, &stats);
    FW_PIN(s);
    const uint32_t t1 = fw_icount();
    *icount += t1 - t0 - overhead;
    if (s != fs::Status::kOk) {
      fw::print("fx_scene: draw failed: ");
      fw::print(fs::to_string(s));
      fw::print("\n");
      return false;
    }
    *pixels += stats.pixels_covered;
    fw::print_value(general ? "general draw mask" : "draw derived", g_prepared.derived_mask);
    fw::print_value(general ? "general draw dispatched" : "draw dispatched", g_prepared.mask);
  }
  return true;
}

const char* mode_name(fs::ShadingMode m) {
  return m == fs::ShadingMode::kFlat ? "flat" : m == fs::ShadingMode::kGouraud ? "gouraud" : "phong";
}

}  // namespace

int fw_main() {
  fw::print("scene ");
  fw::print(sc::kName);
  fw::print("\n");
  if (!sc::make_draws(&g_camera, g_draws)) return 1;
  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  uint32_t t1 = fw_icount();
  FW_PIN(t1);
  const uint32_t overhead = t1 - t0;
  // The scene's own shading mode; with FX_ALL_MODES the other two after it.
  const fs::ShadingMode own = g_draws[0].options.shading;
  fs::ShadingMode modes[3] = {own, fs::ShadingMode::kFlat, fs::ShadingMode::kGouraud};
  if (own == fs::ShadingMode::kFlat) modes[1] = fs::ShadingMode::kPhong;
  if (own == fs::ShadingMode::kGouraud) modes[2] = fs::ShadingMode::kPhong;
#if defined(FX_ALL_MODES)
  const int n_modes = 3;
#else
  const int n_modes = 1;
#endif
  for (int k = 0; k < n_modes; ++k) {
    for (uint32_t i = 0; i < sc::kDraws_n; ++i) g_draws[i].options.shading = modes[k];
    fw::print("mode ");
    fw::print(mode_name(modes[k]));
    fw::print("\n");
    uint32_t spec = 0, gen = 0, px_spec = 0, px_gen = 0;
    if (!render(0, false, overhead, &spec, &px_spec) || !render(1, true, overhead, &gen, &px_gen)) return 1;
    uint32_t diff = 0;
    for (int32_t i = 0; i < sc::kWidth * sc::kHeight; ++i)
      diff += static_cast<uint32_t>(g_color[0].pixels[i] != g_color[1].pixels[i]) +
              static_cast<uint32_t>(g_depth[0].depth[i] != g_depth[1].depth[i]);
    fw::print_value("icount specialised", spec);
    fw::print_value("icount general", gen);
    fw::print_value("pixels_covered", px_spec);
    fw::print_value("differing values", diff);
    if (diff != 0 || px_spec != px_gen) {
      fw::print("fx_scene: the general path's frame differs from the specialised one\n");
      return 1;
    }
  }
  return 0;
}
