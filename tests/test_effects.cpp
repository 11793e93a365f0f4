// SPDX-License-Identifier: MIT
// Effect sets (docs/effects.md): every bundled scene, in every shading mode, renders bit-identically
// (colour and depth) through the instantiation its derived effect set dispatches to and
// through the general path; the dispatch picks the derived set itself whenever it is
// compiled, and otherwise the general path of the draw's shading mode; the derived set is
// minimal (no bit a draw cannot use). The restricted-build half (a draw whose set is not
// compiled gets kEffectNotCompiled; no specular code in a diffuse-only firmware) is the
// firmware ctest m0plus.effects (firmware/effects/).
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "fixed_scene.hpp"
#include "fixshade/effects.hpp"
#include "render_host.hpp"
#include "scene_files.hpp"
#include "scene_load.hpp"

namespace fsys = std::filesystem;
using namespace fixshade;
using namespace fixshade::host;

namespace {

using fixshade::test::all_scenes;
using fixshade::test::scenes_dir;

// The general path's table entry a fallback or force_general lands on.
EffectMask general_entry(EffectMask derived) {
  return general_mask(derived) & (effect::kShadingBits | effect::kGeneral);
}

struct Rendered {
  FixedFrame frame;
  bool ok = false;
  std::string error;
};

Rendered render(const FixedScene& fs, bool general) {
  std::vector<DrawCall> calls = fs.draws;
  for (DrawCall& c : calls) c.options.force_general = general;
  Rendered r;
  const HostRenderOptions opt{false, false};
  r.ok = render_fixed(calls, fs.width, fs.height, fs.clear_color, opt, &r.frame, &r.error);
  return r;
}

size_t count_diff(const std::vector<uint16_t>& a, const std::vector<uint16_t>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) n += a[i] != b[i];
  return n + (a.size() > b.size() ? a.size() - b.size() : b.size() - a.size());
}

// The bits a draw can use, from the inputs alone (independent of lighting_effects): what the
// derived set may contain at most.
EffectMask possible_bits(const SceneD& s, const MeshD& m) {
  using namespace effect;
  const auto nz = [](V3 a) { return a.x != 0 || a.y != 0 || a.z != 0; };
  const auto mul_nz = [](V3 a, V3 b) { return a.x * b.x != 0 || a.y * b.y != 0 || a.z * b.z != 0; };
  EffectMask e = 0;
  if (nz(m.material.emission) || mul_nz(m.material.ambient, s.global_ambient)) e |= kAmbient;
  for (const LightD& l : s.lights) {
    const bool positional = l.kind != LightKind::kDirectional;
    if (mul_nz(m.material.ambient, l.ambient)) e |= kAmbient;
    if (mul_nz(m.material.diffuse, l.diffuse)) e |= kDiffuse;
    if (mul_nz(m.material.specular, l.specular)) e |= kSpecular;
    if (positional) e |= kPositional;
    if (positional && (l.kc != 1 || l.kl != 0 || l.kq != 0)) e |= kAttenuation;
    if (l.kind == LightKind::kSpot && l.spot_cutoff_deg < 180) e |= kSpot;
  }
  if (e & kSpecular) {
    if (s.blinn) e |= kBlinn;
    if (s.local_viewer) e |= kLocalViewer;
  }
  e |= kDepthTest;  // every scene draws with the depth test
  if (s.dither) e |= kDither;
  if (s.cull_back) e |= kCullBack;
  if (s.shading != Shading::kFlat && (e & (kDiffuse | kSpecular | kPositional))) e |= kVaryingColor;
  e |= s.shading == Shading::kFlat ? kShadeFlat : s.shading == Shading::kGouraud ? kShadeGouraud : kShadePhong;
  return e;
}

}  // namespace

TEST_CASE(
    "effects: every bundled scene in every shading mode is bit-identical through its effect set and the general path") {
  const std::vector<fsys::path> scenes = all_scenes();
  REQUIRE_MESSAGE(scenes.size() >= 8, "scenes in " << scenes_dir().string());
  int specialised_draws = 0, fallback_draws = 0;
  for (const fsys::path& path : scenes) {
    SceneD scene;
    std::string err;
    REQUIRE_MESSAGE(load_scene(path.string(), &scene, &err), err);
    for (Shading mode : {Shading::kFlat, Shading::kGouraud, Shading::kPhong}) {
      SceneD s = scene;
      s.shading = mode;
      FixedScene fs;
      REQUIRE_MESSAGE(make_fixed_scene(s, &fs, &err), err);
      const Rendered spec = render(fs, false);
      const Rendered gen = render(fs, true);
      REQUIRE_MESSAGE(spec.ok, spec.error);
      REQUIRE_MESSAGE(gen.ok, gen.error);
      INFO(path.filename().string() << " " << shading_name(mode));
      CHECK(count_diff(spec.frame.color, gen.frame.color) == 0);
      CHECK(count_diff(spec.frame.depth, gen.frame.depth) == 0);
      CHECK(spec.frame.total.pixels_covered > 0);
      CHECK(spec.frame.total.pixels_covered == gen.frame.total.pixels_covered);
      CHECK(spec.frame.total.triangles_drawn == gen.frame.total.triangles_drawn);
      for (size_t i = 0; i < fs.draws.size(); ++i) {
        const EffectMask derived = spec.frame.derived_effects[i];
        INFO("mesh " << scene.meshes[i].name << ": derived " << effect_names(derived) << ", dispatched "
                     << effect_names(spec.frame.effects[i]));
        // The derived set is the same whichever path is forced.
        CHECK(gen.frame.derived_effects[i] == derived);
        CHECK(gen.frame.effects[i] == general_entry(derived));
        // Dispatch: the derived set itself, or else the general path of the same mode.
        const bool exact = spec.frame.effects[i] == derived;
        CHECK((exact || spec.frame.effects[i] == general_entry(derived)));
        (exact ? specialised_draws : fallback_draws)++;
        // Minimal: no bit the inputs cannot call for.
        const EffectMask possible = possible_bits(s, scene.meshes[i]);
        CHECK_MESSAGE((derived & ~possible) == 0, "extra bits " << effect_names(derived & ~possible));
        CHECK((derived & effect::kShadingBits) == (possible & effect::kShadingBits));
      }
    }
  }
  MESSAGE("draws dispatched to their derived set: " << specialised_draws
                                                    << ", to the general path: " << fallback_draws);
}

TEST_CASE(
    "effects: each bundled scene in its own shading mode dispatches to its derived set (the default table covers it)") {
  for (const fsys::path& path : all_scenes()) {
    SceneD scene;
    std::string err;
    REQUIRE_MESSAGE(load_scene(path.string(), &scene, &err), err);
    FixedScene fs;
    REQUIRE_MESSAGE(make_fixed_scene(scene, &fs, &err), err);
    const Rendered spec = render(fs, false);
    REQUIRE_MESSAGE(spec.ok, spec.error);
    for (size_t i = 0; i < fs.draws.size(); ++i) {
      INFO(path.filename().string() << " mesh " << scene.meshes[i].name << ": derived "
                                    << effect_names(spec.frame.derived_effects[i]));
      CHECK(spec.frame.effects[i] == spec.frame.derived_effects[i]);
    }
  }
}

TEST_CASE(
    "effects: the benchmark's derived set is exactly ambient, diffuse, Blinn specular, Gouraud, depth, cull, varying "
    "colour") {
  SceneD scene;
  std::string err;
  REQUIRE_MESSAGE(load_scene((scenes_dir() / "benchmark.json").string(), &scene, &err), err);
  FixedScene fs;
  REQUIRE_MESSAGE(make_fixed_scene(scene, &fs, &err), err);
  const Rendered spec = render(fs, false);
  REQUIRE(spec.ok);
  using namespace effect;
  CHECK(spec.frame.derived_effects[0] ==
        (kAmbient | kDiffuse | kSpecular | kBlinn | kShadeGouraud | kDepthTest | kCullBack | kVaryingColor));
}

TEST_CASE("effects: a black light, a black material channel or an unlit scene drops exactly the terms it zeroes") {
  // One sphere; vary which products are zero and check the derived set loses exactly those bits.
  const std::string base = R"({
    "size": [64, 48], "camera": { "eye": [0, 0, 3], "target": [0, 0, 0], "fov_x_deg": 60 },
    "ambient": AMB, "viewer": "VIEWER", "specular": "SPEC",
    "lights": [ LIGHTS ],
    "meshes": [ { "name": "s", "primitive": "sphere", "radius": 1, "slices": 12, "stacks": 8,
                  "material": { "ambient": 0.5, "diffuse": DIF, "specular": SPE, "emission": EMI, "shininess": 20 } } ] })";
  struct Case {
    const char *amb, *viewer, *spec, *lights, *dif, *spe, *emi;
    EffectMask want;  // lighting bits
  };
  using namespace effect;
  const char* dir = R"({ "type": "directional", "direction": [0, 1, 1], "diffuse": 1, "specular": 1 })";
  const char* dir_nospec = R"({ "type": "directional", "direction": [0, 1, 1], "diffuse": 1, "specular": 0 })";
  const char* pt = R"({ "type": "point", "position": [0, 1, 2], "diffuse": 1, "specular": 0 })";
  const char* pt_att = R"({ "type": "point", "position": [0, 1, 2], "diffuse": 1, "specular": 0, "kl": 0.2 })";
  const char* spot =
      R"({ "type": "spot", "position": [0, 0, 3], "spot_direction": [0, 0, -1], "cutoff_deg": 30, "diffuse": 1, "specular": 0 })";
  const Case cases[] = {
      {"0.2", "infinite", "blinn", "", "0.5", "0", "0", kAmbient},
      {"0", "infinite", "blinn", "", "0.5", "0", "0", 0},
      {"0", "infinite", "blinn", "", "0.5", "0", "0.3", kAmbient},
      {"0.2", "infinite", "blinn", dir_nospec, "0.5", "0.5", "0", kAmbient | kDiffuse},
      {"0.2", "infinite", "blinn", dir, "0.5", "0", "0", kAmbient | kDiffuse},
      {"0.2", "infinite", "blinn", dir, "0", "0.5", "0", kAmbient | kSpecular | kBlinn},
      {"0.2", "local", "phong", dir, "0.5", "0.5", "0", kAmbient | kDiffuse | kSpecular | kLocalViewer},
      {"0.2", "local", "phong", dir_nospec, "0.5", "0.5", "0", kAmbient | kDiffuse},
      {"0", "infinite", "blinn", pt, "0.5", "0", "0", kDiffuse | kPositional},
      {"0", "infinite", "blinn", pt_att, "0.5", "0", "0", kDiffuse | kPositional | kAttenuation},
      {"0", "infinite", "blinn", spot, "0.5", "0", "0", kDiffuse | kPositional | kSpot},
  };
  for (const Case& c : cases) {
    std::string t = base;
    const auto sub = [&t](const std::string& k, const std::string& v) { t.replace(t.find(k), k.size(), v); };
    sub("AMB", c.amb);
    sub("VIEWER", c.viewer);
    sub("SPEC", c.spec);
    sub("LIGHTS", c.lights);
    sub("DIF", c.dif);
    sub("SPE", c.spe);
    sub("EMI", c.emi);
    SceneD scene;
    std::string err;
    REQUIRE_MESSAGE(load_scene_text(t, "case.json", &scene, &err), err);
    for (Shading mode : {Shading::kFlat, Shading::kGouraud, Shading::kPhong}) {
      scene.shading = mode;
      FixedScene fs;
      REQUIRE_MESSAGE(make_fixed_scene(scene, &fs, &err), err);
      const Rendered spec = render(fs, false);
      const Rendered gen = render(fs, true);
      REQUIRE_MESSAGE(spec.ok, spec.error);
      REQUIRE(gen.ok);
      const EffectMask d = spec.frame.derived_effects[0];
      INFO(c.lights << " amb " << c.amb << " dif " << c.dif << " spe " << c.spe << " " << shading_name(mode) << ": "
                    << effect_names(d));
      CHECK((d & kLightingBits) == c.want);
      const bool varying = mode != Shading::kFlat && (c.want & (kDiffuse | kSpecular | kPositional)) != 0;
      CHECK(((d & kVaryingColor) != 0) == varying);
      CHECK(count_diff(spec.frame.color, gen.frame.color) == 0);
      CHECK(count_diff(spec.frame.depth, gen.frame.depth) == 0);
    }
  }
}
