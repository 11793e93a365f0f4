// SPDX-License-Identifier: MIT
// The double reference specialised by effect set (docs/effects.md, "Host side"): its
// host-derived lighting bits equal the library's for every bundled scene and mode; the
// specialised shading and discontinuity test equal the general form's bit for bit on random
// setups and every bundled scene; and the reference frames of both forms are identical.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "fixed_scene.hpp"
#include "fixshade/effects.hpp"
#include "ref_lighting.hpp"
#include "reference.hpp"
#include "render_host.hpp"
#include "scene_files.hpp"
#include "scene_load.hpp"

namespace fsys = std::filesystem;
using namespace fixshade;
using namespace fixshade::host;

namespace {

using fixshade::test::all_scenes;
using fixshade::test::scenes_dir;

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
bool same_bits(V3 a, V3 b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

// The library's frame (with traces) and the scene it drew, for one scene file and mode.
struct Drawn {
  SceneD scene;
  FixedScene fs;
  FixedFrame frame;
};

void draw(const fsys::path& path, Shading mode, Drawn* d) {
  std::string err;
  REQUIRE_MESSAGE(load_scene(path.string(), &d->scene, &err), err);
  d->scene.shading = mode;
  REQUIRE_MESSAGE(make_fixed_scene(d->scene, &d->fs, &err), err);
  REQUIRE_MESSAGE(render_fixed(d->fs, HostRenderOptions{true, true}, &d->frame, &err), err);
}

// Random colour with each channel zero a third of the time, and the whole vector zero a
// quarter of the time (so that products vanish and terms drop out).
V3 random_colour(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  if (u(rng) < 0.25) return {};
  const auto ch = [&] { return u(rng) < 1.0 / 3 ? 0.0 : u(rng); };
  return {ch(), ch(), ch()};
}

V3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  for (;;) {
    const V3 v{g(rng), g(rng), g(rng)};
    const double l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (l > 1e-3) return {v.x / l, v.y / l, v.z / l};
  }
}

RefLighting random_lighting(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> count(0, 4), kind(0, 2);
  RefLighting r;
  r.material.emission = u(rng) < 0.7 ? V3{} : random_colour(rng);
  r.material.ambient = random_colour(rng);
  r.material.diffuse = random_colour(rng);
  r.material.specular = random_colour(rng);
  r.material.shininess = u(rng) < 0.1 ? 0.0 : std::floor(u(rng) * 200);
  r.global_ambient = random_colour(rng);
  r.blinn = u(rng) < 0.5;
  r.local_viewer = u(rng) < 0.5;
  const int n = count(rng);
  for (int i = 0; i < n; ++i) {
    LightD l;
    l.view_space = true;
    l.kind = static_cast<LightKind>(kind(rng));
    l.ambient = random_colour(rng);
    l.diffuse = random_colour(rng);
    l.specular = random_colour(rng);
    l.direction = random_unit(rng);
    l.position = {4 * u(rng) - 2, 4 * u(rng) - 2, 4 * u(rng) - 2};
    l.spot_direction = random_unit(rng);
    if (u(rng) < 0.5) {  // attenuated, sometimes with kc = 0
      l.kc = u(rng) < 0.2 ? 0.0 : u(rng) * 2;
      l.kl = u(rng) < 0.5 ? 0.0 : u(rng);
      l.kq = u(rng) < 0.5 ? 0.0 : u(rng);
    }
    l.spot_cutoff_deg = l.kind == LightKind::kSpot ? (u(rng) < 0.1 ? 180.0 : 90 * u(rng)) : 180.0;
    l.spot_exponent = std::floor(u(rng) * 64);
    r.lights.push_back(l);
  }
  return r;
}

}  // namespace

TEST_CASE(
    "reference lighting: the host-derived effect set equals the library's derived lighting bits for every bundled "
    "scene and mode") {
  const std::vector<fsys::path> scenes = all_scenes();
  REQUIRE(scenes.size() >= 8);
  for (const fsys::path& path : scenes)
    for (Shading mode : {Shading::kFlat, Shading::kGouraud, Shading::kPhong}) {
      Drawn d;
      draw(path, mode, &d);
      const SceneD& s = d.fs.snapped;  // lights in eye space, values as the library sees them
      REQUIRE(d.frame.derived_effects.size() == s.meshes.size());
      for (size_t i = 0; i < s.meshes.size(); ++i) {
        const EffectMask lib = d.frame.derived_effects[i] & effect::kLightingBits;
        const EffectMask host = ref_lighting_effects(ref_lighting(s, s.lights, s.meshes[i].material));
        INFO(path.filename().string() << " " << shading_name(mode) << " mesh " << s.meshes[i].name << ": library "
                                      << effect_names(lib) << ", host " << effect_names(host));
        CHECK(host == lib);
        // The reference's varying-colour bit is the library's too.
        const EffectMask ref = reference_effects(host, s, false);
        CHECK((ref & effect::kVaryingColor) == (d.frame.derived_effects[i] & effect::kVaryingColor));
      }
    }
}

TEST_CASE("reference lighting: effect-specialised shading == general shading, bit for bit, on 20,000 random setups") {
  std::mt19937_64 rng(0x5eed4);
  std::uniform_real_distribution<double> u(0, 1);
  int constant = 0, specular = 0, edges_found = 0;
  for (int setup = 0; setup < 20000; ++setup) {
    const RefLighting lit = random_lighting(rng);
    const RefShader sh(lit);
    constant += sh.constant() ? 1 : 0;
    specular += (sh.effects() & effect::kSpecular) ? 1 : 0;
    for (int k = 0; k < 8; ++k) {
      V3 p{2 * u(rng) - 1, 2 * u(rng) - 1, -3 * u(rng)};
      // Now and then exactly at a light (l = 0, d = 0) or at the eye (local viewer).
      if (k == 0 && !lit.lights.empty()) p = lit.lights[0].position;
      if (k == 1) p = {};
      V3 n = random_unit(rng);
      // Grazing and exactly-opposite configurations for the discontinuity test.
      if (k == 2 && !lit.lights.empty() && lit.lights[0].kind == LightKind::kDirectional) {
        const V3 l = lit.lights[0].direction;
        n = {l.y, -l.x, 0};
        const double len = std::sqrt(n.x * n.x + n.y * n.y);
        n = len > 0 ? V3{n.x / len, n.y / len, 0} : V3{1, 0, 0};
      }
      INFO("setup " << setup << " sample " << k << " effects " << effect_names(sh.effects()));
      REQUIRE(same_bits(sh.shade_unclamped(p, n), ref_shade_unclamped(lit, p, n)));
      REQUIRE(same_bits(sh.shade(p, n), ref_shade(lit, p, n)));
      for (double tol : {1.0 / 1024, 0.25}) {
        const bool want = ref_near_lighting_edge(lit, p, n, tol);
        edges_found += want ? 1 : 0;
        REQUIRE(sh.near_lighting_edge(p, n, tol) == want);
      }
      // The normal does not matter without diffuse and specular; the point not without
      // positional lights and the local viewer.
      if (!sh.needs_normals()) REQUIRE(same_bits(sh.shade_unclamped(p, {}), ref_shade_unclamped(lit, p, n)));
      if (!sh.needs_position()) REQUIRE(same_bits(sh.shade_unclamped({}, n), ref_shade_unclamped(lit, p, n)));
    }
  }
  // The random setups reach every kind of case.
  CHECK(constant > 500);
  CHECK(specular > 5000);
  CHECK(edges_found > 1000);
}

TEST_CASE("reference: effect-specialised shading == general shading, bit for bit, for every bundled scene") {
  int constant_meshes = 0, meshes = 0;
  for (const fsys::path& path : all_scenes())
    for (Shading mode : {Shading::kFlat, Shading::kGouraud, Shading::kPhong}) {
      Drawn d;
      draw(path, mode, &d);
      ReferenceFrame spec, gen;
      std::string err;
      ReferenceOptions o;
      REQUIRE_MESSAGE(render_reference(d.fs.snapped, d.frame.traces, &spec, &err, o), err);
      o.specialise = false;
      REQUIRE_MESSAGE(render_reference(d.fs.snapped, d.frame.traces, &gen, &err, o), err);
      INFO(path.filename().string() << " " << shading_name(mode));
      CHECK(spec.color == gen.color);
      CHECK(spec.color_undithered == gen.color_undithered);
      CHECK(spec.depth == gen.depth);
      CHECK(spec.written == gen.written);
      CHECK(spec.coverage == gen.coverage);
      CHECK(spec.ill_conditioned == gen.ill_conditioned);
      CHECK(spec.lighting_edge_pixels == gen.lighting_edge_pixels);
      CHECK(spec.depth_tie_pixels == gen.depth_tie_pixels);
      CHECK(same_bits(spec.max_geometry_error_subpx, gen.max_geometry_error_subpx));
      // Exact colours: bit for bit, except where the general form interpolates a colour
      // that is the same at every vertex (Gouraud without kVaryingColor): there it carries
      // the interpolation's rounding (a few ulp) and the specialised form the one colour.
      bool interpolated_constant = false;
      for (size_t m = 0; m < spec.effects.size(); ++m) {
        ++meshes;
        const bool constant = (spec.effects[m] & (effect::kDiffuse | effect::kSpecular | effect::kPositional)) == 0;
        constant_meshes += constant ? 1 : 0;
        interpolated_constant = interpolated_constant || (constant && mode == Shading::kGouraud);
        CHECK((gen.effects[m] & effect::kGeneral) != 0);
      }
      size_t differ = 0;
      double worst = 0;
      for (size_t i = 0; i < spec.exact.size(); ++i)
        if (!same_bits(spec.exact[i], gen.exact[i])) {
          ++differ;
          worst = std::max(worst, std::fabs(spec.exact[i] - gen.exact[i]));
        }
      if (interpolated_constant) {
        CHECK(worst <= 1e-14);
      } else {
        CHECK(differ == 0);
      }
    }
  CHECK(meshes > 30);
  CHECK(constant_meshes >= 3);  // fx_ambient in three modes at least
}

TEST_CASE(
    "reference: an ambient-only draw skips every light term and its normals; a specular spot draw skips only "
    "attenuation") {
  Drawn amb, spot;
  draw(scenes_dir() / "fx" / "ambient.json", Shading::kGouraud, &amb);
  draw(scenes_dir() / "spot_plane.json", Shading::kPhong, &spot);
  std::string err;
  ReferenceFrame a, s;
  REQUIRE(render_reference(amb.fs.snapped, amb.frame.traces, &a, &err));
  REQUIRE(render_reference(spot.fs.snapped, spot.frame.traces, &s, &err));
  using namespace effect;
  REQUIRE(a.effects.size() == 1);
  CHECK(a.effects[0] == (kAmbient | kShadeGouraud | kDepthTest));
  CHECK(reference_skipped(a.effects[0]) ==
        (kDiffuse | kSpecular | kPositional | kAttenuation | kSpot | kLocalViewer | kVaryingColor));
  for (EffectMask m : s.effects) {
    CHECK((m & (kSpecular | kSpot | kPositional | kLocalViewer | kVaryingColor)) ==
          (kSpecular | kSpot | kPositional | kLocalViewer | kVaryingColor));
    CHECK((reference_skipped(m) & kAttenuation) != 0);
  }
  CHECK(reference_skipped(kGeneral | kShadePhong) == 0);
}

TEST_CASE(
    "reference: the sweep's ideal (unquantised scene, Phong, perspective-correct) is the same bit for bit specialised "
    "or not") {
  for (const fsys::path& path : all_scenes()) {
    Drawn d;
    draw(path, Shading::kGouraud, &d);
    SceneD phong = d.scene;  // as loaded: world-space lights, unquantised values
    phong.shading = Shading::kPhong;
    ReferenceFrame spec, gen;
    std::string err;
    ReferenceOptions o;
    o.perspective_correct = true;
    REQUIRE_MESSAGE(render_reference(phong, d.frame.traces, &spec, &err, o), err);
    o.specialise = false;
    REQUIRE_MESSAGE(render_reference(phong, d.frame.traces, &gen, &err, o), err);
    INFO(path.filename().string());
    CHECK(spec.color == gen.color);
    CHECK(spec.ill_conditioned == gen.ill_conditioned);
    size_t differ = 0;
    for (size_t i = 0; i < spec.exact.size(); ++i) differ += same_bits(spec.exact[i], gen.exact[i]) ? 0 : 1;
    CHECK(differ == 0);
  }
}
