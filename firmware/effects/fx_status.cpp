// SPDX-License-Identifier: MIT
// Draws whose effect set is or is not compiled in. Built against the library as configured
// (FIXSHADE_EFFECT_SETS); with FX_RESTRICTED the library holds the diffuse-only Gouraud set
// alone (no general path), so only the diffuse draw may render and every other one must be
// refused with Status::kEffectNotCompiled before anything is drawn; without it (the default
// table) every draw renders. Exit 0 when each status is the expected one.
#include <cstdint>

#include "fixshade/render.hpp"
#include "fw.hpp"
#include "fx_variants.hpp"

namespace fs = fixshade;

namespace {
fs::ColorBuffer<bench::kWidth, bench::kHeight> g_color;
fs::DepthBuffer<bench::kWidth, bench::kHeight> g_depth;
fs::PreparedVertex g_scratch[bench::kVertices];

#if defined(FX_RESTRICTED)
constexpr bool kRestricted = true;
#else
constexpr bool kRestricted = false;
#endif

struct Case {
  const char* name;
  fx::Variant variant;
  fs::ShadingMode mode;
  bool general;
  bool compiled;  // expected to render in the restricted build
};

}  // namespace

int fw_main() {
  using fs::ShadingMode;
  const Case cases[] = {
      {"diffuse gouraud", fx::Variant::kDiffuse, ShadingMode::kGouraud, false, true},
      {"diffuse gouraud, general path", fx::Variant::kDiffuse, ShadingMode::kGouraud, true, false},
      {"diffuse flat", fx::Variant::kDiffuse, ShadingMode::kFlat, false, false},
      {"diffuse phong", fx::Variant::kDiffuse, ShadingMode::kPhong, false, false},
      {"benchmark (specular) gouraud", fx::Variant::kBench, ShadingMode::kGouraud, false, false},
      {"ambient gouraud", fx::Variant::kAmbient, ShadingMode::kGouraud, false, false},
  };
  fs::Target target;
  target.color = g_color.view();
  target.depth = g_depth.view();
  target.frame_width = bench::kWidth;
  target.frame_height = bench::kHeight;
  int failures = 0;
  for (const Case& c : cases) {
    fs::Camera camera;
    fs::DrawCall call;
    if (fx::make_call(c.variant, &camera, &call) != fs::Status::kOk) return 1;
    call.options.shading = c.mode;
    call.options.force_general = c.general;
    target.color.fill(0x1234);
    target.depth.fill(fs::kDepthClear);
    const fs::Status s = fs::draw(call, target, g_scratch, bench::kVertices, nullptr);
    const bool should_render = !kRestricted || c.compiled;
    const fs::Status want = should_render ? fs::Status::kOk : fs::Status::kEffectNotCompiled;
    // A refused draw leaves the target untouched.
    bool untouched = true;
    for (uint16_t p : g_color.pixels) untouched = untouched && p == 0x1234;
    const bool ok = s == want && (should_render ? !untouched : untouched);
    fw::print(ok ? "ok   " : "FAIL ");
    fw::print(c.name);
    fw::print(": ");
    fw::print(fs::to_string(s));
    fw::print("\n");
    failures += ok ? 0 : 1;
  }
  return failures == 0 ? 0 : 1;
}
