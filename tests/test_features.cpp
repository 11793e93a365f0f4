// SPDX-License-Identifier: MIT
// features.hpp and required_features (render.hpp): the features each bundled scene's draws use
// are exactly those its inputs call for — the shading mode, no_depth_test and dither from the
// options, and per contributing light the lighting features — as derived independently in double
// by the reference (ref_lighting_features); a term that is exactly zero calls for nothing; and
// feature_name spells every bit. The restricted-build half (a draw needing an uncompiled feature
// gets kFeatureNotCompiled and missing_features names it; compiled-out features carry no code) is
// the firmware test m0plus.features (firmware/features/).
#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "fixed_scene.hpp"
#include "fixshade/features.hpp"
#include "fixshade/render.hpp"
#include "ref_lighting.hpp"
#include "ref_texture.hpp"
#include "render_host.hpp"
#include "scene_files.hpp"
#include "scene_load.hpp"

namespace fsys = std::filesystem;
using namespace fixshade;
using namespace fixshade::host;

namespace {

FeatureMask mode_feature(Shading s) {
  return s == Shading::kFlat      ? feature::kFlatShading
         : s == Shading::kGouraud ? feature::kGouraudShading
                                  : feature::kPhongShading;
}

}  // namespace

TEST_CASE("features: every bit has a name, and the names are distinct") {
  std::vector<std::string> names;
  for (int b = 0; b < feature::kCount; ++b) {
    const std::string n = feature_name(1u << b);
    CHECK(n != "unknown");
    for (const std::string& m : names) CHECK(n != m);
    names.push_back(n);
  }
  CHECK(std::strcmp(feature_name(1u << feature::kCount), "unknown") == 0);
  CHECK(std::strcmp(feature_name(feature::kFlatShading | feature::kDither), "unknown") == 0);
  CHECK(kCompiledFeatures == feature::kAll);  // the host build compiles everything
}

TEST_CASE("features: each bundled scene's draws use what its inputs call for, as the reference derives it in double") {
  const std::vector<fsys::path> scenes = test::all_scenes();
  REQUIRE(scenes.size() >= 8);
  for (const fsys::path& path : scenes)
    for (Shading mode : {Shading::kFlat, Shading::kGouraud, Shading::kPhong}) {
      SceneD scene;
      std::string error;
      REQUIRE_MESSAGE(load_scene(path.string(), &scene, &error), error);
      scene.shading = mode;
      FixedScene fs;
      REQUIRE_MESSAGE(make_fixed_scene(scene, &fs, &error), error);
      FixedFrame frame;
      REQUIRE_MESSAGE(render_fixed(fs, HostRenderOptions{false, false}, &frame, &error), error);
      const SceneD& s = fs.snapped;  // lights in eye space, values as the library sees them
      REQUIRE(frame.features.size() == s.meshes.size());
      for (size_t i = 0; i < s.meshes.size(); ++i) {
        FeatureMask want =
            mode_feature(mode) |
            ref_draw_features(s, s.meshes[i], ref_lighting_features(ref_lighting(s, s.lights, s.meshes[i].material)));
        if (s.dither) want |= feature::kDither;
        INFO(path.filename().string() << " " << shading_name(mode) << " mesh " << s.meshes[i].name << ": library "
                                      << feature_names(frame.features[i]) << ", reference " << feature_names(want));
        CHECK(frame.features[i] == want);
        CHECK(required_features(fs.draws[i]) == want);
        CHECK(missing_features(fs.draws[i]) == 0);
      }
    }
}

TEST_CASE("features: zero terms call for nothing, the options for their own features") {
  Mesh mesh;
  static constexpr Vec3q kPos[] = {raw3(0, 0, 0), raw3(65536, 0, 0), raw3(0, 65536, 0)};
  static constexpr uint16_t kIdx[] = {0, 1, 2};
  mesh.positions = kPos;
  mesh.indices = kIdx;
  mesh.vertex_count = 3;
  mesh.triangle_count = 1;
  mesh.material.diffuse = rgb_ratio(1, 1, 1, 1);
  mesh.material.specular = rgb_ratio(1, 1, 1, 1);
  Camera cam;
  DrawCall call;
  call.mesh = &mesh;
  call.camera = &cam;
  Light l[2];
  l[0].type = LightType::kSpot;
  l[0].spot_direction = raw3u(0, 0, -16384);
  l[0].diffuse = rgb_ratio(1, 1, 1, 1);  // specular black: no specular from this light
  l[0].kc = Q16_16::from_int(2);
  l[1].type = LightType::kDirectional;
  l[1].direction = raw3u(0, 0, 16384);  // all black: dropped
  call.lighting.lights = l;
  call.lighting.light_count = 2;
  CHECK(required_features(call) ==
        (feature::kGouraudShading | feature::kPointLight | feature::kSpotLight | feature::kAttenuation));
  l[1].specular = rgb_ratio(1, 2, 1, 4);
  call.lighting.viewer = Viewer::kLocal;
  call.lighting.specular = SpecularModel::kPhong;
  CHECK(required_features(call) ==
        (feature::kGouraudShading | feature::kPointLight | feature::kSpotLight | feature::kAttenuation |
         feature::kSpecular | feature::kPhongSpecular | feature::kLocalViewer));
  mesh.material.specular = {};  // the material has no specular: neither light's specular counts
  CHECK((required_features(call) & (feature::kSpecular | feature::kPhongSpecular | feature::kLocalViewer)) == 0);
  call.options.shading = ShadingMode::kPhong;
  call.options.depth_test = false;
  call.options.dither = true;
  CHECK((required_features(call) & (feature::kPhongShading | feature::kNoDepthTest | feature::kDither)) ==
        (feature::kPhongShading | feature::kNoDepthTest | feature::kDither));
  // The host tools' instrumentation is a feature of its own: either option calls for it.
  CHECK((required_features(call) & feature::kDiagnostics) == 0);
  uint8_t counts[4] = {};
  call.options.coverage_counts = counts;
  CHECK((required_features(call) & feature::kDiagnostics) == feature::kDiagnostics);
  call.options.coverage_counts = nullptr;
  struct Sink final : TriangleSink {
    void triangle(const TracedTriangle&) override {}
  } sink;
  call.options.trace = &sink;
  CHECK((required_features(call) & feature::kDiagnostics) == feature::kDiagnostics);
  call.camera = nullptr;
  CHECK(required_features(call) == 0);
}
