// SPDX-License-Identifier: MIT
// Draws that need features a build has or has not compiled in (features.hpp). Each case is a
// draw call of ft_calls.hpp and the features it needs, stated here; for every case the program
// checks, against the library it is linked with,
//   - required_features(call) is exactly the stated set;
//   - missing_features(call) is exactly the stated set less kCompiledFeatures;
//   - prepare() and draw() return kOk when nothing is missing, else kFeatureNotCompiled, and a
//     refused draw leaves the target untouched while an accepted one draws;
// and that an invalid spot light is refused with kBadLight where point and spot lights are
// compiled, with kFeatureNotCompiled naming them where they are not.
// The frames of the cases that the restricted build (kRestricted: gouraud_shading alone) can
// draw are written to compiled.rgb565 in every build, so the restricted firmware's frames are
// compared byte for byte with the full-feature host build's. FT_RESTRICTED: the program is
// built against that restricted library (it fails to compile otherwise). Exit 0 when every check
// holds.
#include <cstdint>

#include "fixshade/render.hpp"
#include "fixshade/shadow.hpp"
#include "ft_calls.hpp"
#include "fw.hpp"

namespace fs = fixshade;
namespace feat = fixshade::feature;

namespace {

// The feature set firmware/features/features_test.cmake builds the restricted library with.
constexpr fs::FeatureMask kRestricted = feat::kGouraudShading;
#if defined(FT_RESTRICTED)
static_assert(fs::kCompiledFeatures == kRestricted,
              "FT_RESTRICTED: the library must be built with gouraud_shading alone");
#endif

constexpr uint16_t kUntouched = 0x1234;

fs::ColorBuffer<bench::kWidth, bench::kHeight> g_color;
fs::DepthBuffer<bench::kWidth, bench::kHeight> g_depth;
fs::PreparedVertex g_scratch[bench::kVertices];
fs::Prepared g_prepared;
// An 8×8 shadow map that occludes nothing (every texel at the far plane), bound by hand, and the
// benchmark's directional light casting it (set up by apply()).
fs::DepthBuffer<8, 8> g_shadow_texels;
fs::ShadowMap g_shadow;
fs::Light g_shadowed_sun;
// The host tools' instrumentation (the diagnostics feature): a sink counting traced triangles
// and a coverage counter per pixel.
struct TriangleCounter final : fs::TriangleSink {
  uint32_t n = 0;
  void triangle(const fs::TracedTriangle&) override { ++n; }
};
TriangleCounter g_traced;
uint8_t g_coverage[bench::kWidth * bench::kHeight];

enum class Change {
  kNone,
  kPhongModelLocalViewer,  // Phong r·v specular model and a local viewer
  kPhongModel,             // Phong r·v specular model
  kLocalViewer,
  kSpot,             // the spot light instead of the directional one
  kAttenuatedPoint,  // the attenuated point light instead
  kPhongShading,
  kFlatShading,
  kDither,
  kNoDepthTest,
  kAreaLight,   // the rectangle light instead
  kShadowed,    // the directional light with a shadow map
  kTrace,       // every rasterised triangle to a TriangleSink
  kCoverage,    // coverage counts per pixel
  kEverything,  // flat, no depth test, dither, Phong model, local viewer, attenuated spot
};

struct Case {
  const char* name;
  ft::Base base;
  Change change;
  fs::FeatureMask required;  // what the draw needs, by the rules of features.hpp
};

constexpr fs::FeatureMask G = feat::kGouraudShading;
const Case kCases[] = {
    {"matte sphere, a light with specular colour", ft::Base::kMatte, Change::kNone, G},
    {"ambient only", ft::Base::kAmbient, Change::kNone, G},
    {"matte sphere, Phong specular model, local viewer", ft::Base::kMatte, Change::kPhongModelLocalViewer, G},
    {"benchmark (Blinn-Phong specular)", ft::Base::kBench, Change::kNone, G | feat::kSpecular},
    {"Phong specular model", ft::Base::kBench, Change::kPhongModel, G | feat::kSpecular | feat::kPhongSpecular},
    {"local viewer", ft::Base::kBench, Change::kLocalViewer, G | feat::kSpecular | feat::kLocalViewer},
    {"spot light, matte", ft::Base::kMatte, Change::kSpot, G | feat::kPointLight | feat::kSpotLight},
    {"attenuated point light, matte", ft::Base::kMatte, Change::kAttenuatedPoint,
     G | feat::kPointLight | feat::kAttenuation},
    {"Phong shading, matte", ft::Base::kMatte, Change::kPhongShading, feat::kPhongShading},
    {"flat shading, matte", ft::Base::kMatte, Change::kFlatShading, feat::kFlatShading},
    {"dither, matte", ft::Base::kMatte, Change::kDither, G | feat::kDither},
    {"depth test off, matte", ft::Base::kMatte, Change::kNoDepthTest, G | feat::kNoDepthTest},
    {"rectangle light, matte", ft::Base::kMatte, Change::kAreaLight, G | feat::kAreaLight},
    {"shadowed directional light, matte", ft::Base::kMatte, Change::kShadowed, G | feat::kShadow},
    {"benchmark, triangles traced", ft::Base::kBench, Change::kTrace, G | feat::kSpecular | feat::kDiagnostics},
    {"matte sphere, coverage counted", ft::Base::kMatte, Change::kCoverage, G | feat::kDiagnostics},
    {"everything at once", ft::Base::kBench, Change::kEverything,
     feat::kFlatShading | feat::kNoDepthTest | feat::kDither | feat::kSpecular | feat::kPhongSpecular |
         feat::kLocalViewer | feat::kPointLight | feat::kSpotLight | feat::kAttenuation},
};

void apply(Change c, fs::DrawCall* call) {
  switch (c) {
    case Change::kNone:
      break;
    case Change::kPhongModelLocalViewer:
      call->lighting.specular = fs::SpecularModel::kPhong;
      call->lighting.viewer = fs::Viewer::kLocal;
      break;
    case Change::kPhongModel:
      call->lighting.specular = fs::SpecularModel::kPhong;
      break;
    case Change::kLocalViewer:
      call->lighting.viewer = fs::Viewer::kLocal;
      break;
    case Change::kSpot:
      call->lighting.lights = &ft::kSpotLight;
      break;
    case Change::kAttenuatedPoint:
      call->lighting.lights = &ft::kAttenuatedPoint;
      break;
    case Change::kPhongShading:
      call->options.shading = fs::ShadingMode::kPhong;
      break;
    case Change::kFlatShading:
      call->options.shading = fs::ShadingMode::kFlat;
      break;
    case Change::kDither:
      call->options.dither = true;
      break;
    case Change::kNoDepthTest:
      call->options.depth_test = false;
      break;
    case Change::kAreaLight:
      call->lighting.lights = &ft::kPanel;
      break;
    case Change::kShadowed:
      g_shadow_texels.view().fill(fs::kDepthClear);
      g_shadow = fs::ShadowMap{};
      g_shadow.depth = g_shadow_texels.view();
      g_shadow.bound = true;
      g_shadowed_sun = call->lighting.lights[0];
      g_shadowed_sun.shadow = &g_shadow;
      call->lighting.lights = &g_shadowed_sun;
      break;
    case Change::kTrace:
      call->options.trace = &g_traced;
      break;
    case Change::kCoverage:
      call->options.coverage_counts = g_coverage;
      break;
    case Change::kEverything:
      call->options.shading = fs::ShadingMode::kFlat;
      call->options.depth_test = false;
      call->options.dither = true;
      call->lighting.specular = fs::SpecularModel::kPhong;
      call->lighting.viewer = fs::Viewer::kLocal;
      call->lighting.lights = &ft::kAttenuatedSpot;
      break;
  }
}

// "gouraud_shading+specular" (features.hpp order), "none" for 0.
void print_features(const char* label, fs::FeatureMask m) {
  fw::print(label);
  fw::print(" ");
  if (m == 0) fw::print("none");
  bool first = true;
  for (int b = 0; b < feat::kCount; ++b) {
    const fs::FeatureMask f = fs::FeatureMask{1} << b;
    if ((m & f) == 0) continue;
    if (!first) fw::print("+");
    fw::print(fs::feature_name(f));
    first = false;
  }
  fw::print("\n");
}

bool untouched() {
  for (uint16_t p : g_color.pixels)
    if (p != kUntouched) return false;
  return true;
}

}  // namespace

int fw_main() {
  print_features("compiled", fs::kCompiledFeatures);
  fs::Target target;
  target.color = g_color.view();
  target.depth = g_depth.view();
  target.frame_width = bench::kWidth;
  target.frame_height = bench::kHeight;
  const fw::File frames = fw::open_write("compiled.rgb565");
  if (!frames.ok()) {
    fw::print("ft_status: cannot open compiled.rgb565\n");
    return 1;
  }
  int failures = 0, drawn = 0, refused = 0;
  for (const Case& c : kCases) {
    fs::Camera camera;
    fs::DrawCall call;
    if (ft::make_call(c.base, &camera, &call) != fs::Status::kOk) return 1;
    apply(c.change, &call);
    const fs::FeatureMask required = fs::required_features(call);
    const fs::FeatureMask missing = fs::missing_features(call);
    const fs::FeatureMask want_missing = c.required & ~fs::kCompiledFeatures;
    const fs::Status want = want_missing == 0 ? fs::Status::kOk : fs::Status::kFeatureNotCompiled;

    target.color.fill(kUntouched);
    target.depth.fill(fs::kDepthClear);
    g_traced.n = 0;
    for (uint8_t& n : g_coverage) n = 0;
    const fs::Status prepared =
        fs::prepare(call, bench::kWidth, bench::kHeight, g_scratch, bench::kVertices, &g_prepared);
    const fs::Status s = fs::draw(call, target, g_scratch, bench::kVertices, nullptr);
    const bool frame_ok = s == fs::Status::kOk ? !untouched() : untouched();
    const bool prepared_ok = prepared != fs::Status::kOk || g_prepared.features == c.required;
    // An accepted instrumented draw reports what it drew; a refused one (or any other) nothing.
    bool counted = false;
    for (uint8_t n : g_coverage) counted = counted || n != 0;
    const bool drew = s == fs::Status::kOk;
    const bool diagnostics_ok =
        (g_traced.n != 0) == (drew && c.change == Change::kTrace) && counted == (drew && c.change == Change::kCoverage);
    const bool ok = required == c.required && missing == want_missing && prepared == want && s == want && frame_ok &&
                    prepared_ok && diagnostics_ok;
    fw::print(ok ? "ok   " : "FAIL ");
    fw::print(c.name);
    fw::print(": ");
    fw::print(fs::to_string(s));
    fw::print("\n");
    print_features("  required", required);
    print_features("  missing", missing);
    if (!ok) {
      print_features("  expected required", c.required);
      print_features("  expected missing", want_missing);
      if (!frame_ok)
        fw::print(s == fs::Status::kOk ? "  nothing was drawn\n" : "  a refused draw changed the target\n");
      if (!prepared_ok) print_features("  Prepared::features", g_prepared.features);
      if (!diagnostics_ok) fw::print("  the trace or coverage counts do not match the draw\n");
    }
    failures += ok ? 0 : 1;
    (s == fs::Status::kOk ? drawn : refused) += 1;
    if ((c.required & ~kRestricted) == 0 && !fw::write(frames, g_color.pixels, sizeof g_color.pixels)) {
      fw::print("ft_status: cannot write compiled.rgb565\n");
      return 1;
    }
  }
  fw::close(frames);
  {
    // A spot light whose cone is out of range (cos_cutoff > 1): kBadLight where point and spot
    // lights are compiled; where they are not, its checks are not linked and the draw is refused
    // naming them, as any draw with such a light.
    fs::Camera camera;
    fs::DrawCall call;
    if (ft::make_call(ft::Base::kMatte, &camera, &call) != fs::Status::kOk) return 1;
    fs::Light bad_spot = ft::kSpotLight;
    bad_spot.cos_cutoff = fs::Q2_14::from_raw(16385);
    call.lighting.lights = &bad_spot;
    constexpr fs::FeatureMask kNeeds = feat::kPointLight | feat::kSpotLight;
    constexpr bool kChecked = fs::compiled(kNeeds);
    const fs::Status want = kChecked ? fs::Status::kBadLight : fs::Status::kFeatureNotCompiled;
    const fs::FeatureMask want_missing = kChecked ? 0 : kNeeds & ~fs::kCompiledFeatures;
    const fs::Status prepared =
        fs::prepare(call, bench::kWidth, bench::kHeight, g_scratch, bench::kVertices, &g_prepared);
    const fs::FeatureMask missing = fs::missing_features(call);
    const bool ok = prepared == want && missing == want_missing;
    fw::print(ok ? "ok   " : "FAIL ");
    fw::print("spot light with cos_cutoff > 1, matte: ");
    fw::print(fs::to_string(prepared));
    fw::print("\n");
    print_features("  missing", missing);
    failures += ok ? 0 : 1;
  }
  fw::print_value("drawn", static_cast<uint32_t>(drawn));
  fw::print_value("refused", static_cast<uint32_t>(refused));
  fw::print_value("failures", static_cast<uint32_t>(failures));
  return failures == 0 ? 0 : 1;
}
