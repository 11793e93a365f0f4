// SPDX-License-Identifier: MIT
// Every bundled scene, in all three shading modes, against the double reference of the
// same algorithm: max error ≤ 1 LSB per channel (flat, Gouraud) or ≤ 2 LSB (Phong) on every
// well-conditioned pixel, no coverage mismatch, no pixel written by only one renderer.
// Ill-conditioned pixels (a depth test decided within 2 depth units, or lighting evaluated
// within 1/1024 of a discontinuity of the model: the specular switch at n·l = 0 or a spot
// cone's edge) are where the exact result jumps; they are counted and must stay under 5 %.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "render_host.hpp"
#include "scene_files.hpp"
#include "scene_load.hpp"

namespace fs = std::filesystem;
using namespace fixshade::host;

namespace {

using fixshade::test::bundled_scenes;
using fixshade::test::scenes_dir;

}  // namespace

TEST_CASE("scenes: every bundled scene in every shading mode stays within the error bounds of the double reference") {
  const std::vector<fs::path> scenes = bundled_scenes();
  REQUIRE_MESSAGE(!scenes.empty(), "no scenes in " << scenes_dir().string());
  for (const fs::path& path : scenes) {
    SceneD scene;
    std::string err;
    REQUIRE_MESSAGE(load_scene(path.string(), &scene, &err), err);
    for (Shading mode : {Shading::kFlat, Shading::kGouraud, Shading::kPhong}) {
      SceneD s = scene;
      s.shading = mode;
      SceneRun run;
      REQUIRE_MESSAGE(run_scene(s, RunOptions{}, &run, &err), err);
      INFO(path.filename().string() << " " << std::string(shading_name(mode)) << ": max "
                                    << run.error.channel[0].max_abs << "/" << run.error.channel[1].max_abs << "/"
                                    << run.error.channel[2].max_abs << " LSB, coverage mismatches "
                                    << run.coverage_mismatches << ", written mismatches " << run.written_mismatches
                                    << ", ill-conditioned " << run.ill_conditioned_pixels << " of "
                                    << run.error_all.pixels_compared);
      CHECK(run.ref.triangles > 0);
      CHECK(run.error.max_abs <= error_bound_lsb(run));
      // Measured: Phong also stays within 1 LSB; say so (without failing) if that slips.
      WARN(run.error.max_abs <= 1);
      CHECK(run.coverage_mismatches == 0);
      CHECK(run.written_mismatches == 0);
      // Depth ties and lighting discontinuities are left out of the bound; they must stay rare.
      CHECK(run.ill_conditioned_pixels * 20 <= run.error_all.pixels_compared);
    }
  }
}

TEST_CASE("scenes: triangles clipped at the near plane and the guard band stay within the bounds too") {
  // A large floor running under and behind the camera (near-plane clipping) and far out to
  // the sides (guard band), a sphere half behind the near plane; every mode.
  const std::string text = R"({
    "size": [160, 120],
    "camera": { "eye": [0, 0.4, 2], "target": [0, 0.2, 0], "up": [0, 1, 0], "fov_x_deg": 100, "near": 0.3, "far": 40 },
    "ambient": 0.1,
    "viewer": "local",
    "lights": [ { "type": "point", "space": "world", "position": [0.5, 1, 1], "diffuse": [1, 0.9, 0.8],
                  "specular": 0.7, "kc": 0.5, "kl": 0.1, "kq": 0.02 },
                { "type": "directional", "space": "world", "direction": [-0.3, 1, 0.5], "diffuse": 0.4 } ],
    "meshes": [
      { "name": "floor", "primitive": "plane", "size": 200, "subdivisions": 3,
        "material": { "diffuse": [0.6, 0.7, 0.8], "specular": 0.3, "shininess": 10 } },
      { "name": "ball", "primitive": "sphere", "radius": 0.6, "slices": 24, "stacks": 12,
        "transform": { "translate": [0.35, 0.3, 1.25] },
        "material": { "diffuse": [0.9, 0.4, 0.2], "specular": 0.6, "shininess": 40 } }
    ]
  })";
  SceneD scene;
  std::string err;
  REQUIRE_MESSAGE(load_scene_text(text, "clip_test.json", &scene, &err), err);
  for (Shading mode : {Shading::kFlat, Shading::kGouraud, Shading::kPhong}) {
    SceneD s = scene;
    s.shading = mode;
    SceneRun run;
    REQUIRE_MESSAGE(run_scene(s, RunOptions{}, &run, &err), err);
    INFO(std::string(shading_name(mode)) << ": max " << run.error.channel[0].max_abs << "/"
                                         << run.error.channel[1].max_abs << "/" << run.error.channel[2].max_abs
                                         << " LSB, coverage mismatches " << run.coverage_mismatches << ", clipped "
                                         << run.fixed.total.triangles_clipped << ", ill-conditioned "
                                         << run.ill_conditioned_pixels << " of " << run.error_all.pixels_compared);
    CHECK(run.fixed.total.triangles_clipped > 0);
    CHECK(run.error.max_abs <= error_bound_lsb(run));
    CHECK(run.coverage_mismatches == 0);
    CHECK(run.written_mismatches == 0);
    CHECK(run.ill_conditioned_pixels * 20 <= run.error_all.pixels_compared);
    CHECK(run.ref.max_geometry_error_subpx < fixshade::scanline::kSubpixel / 8.0);  // 1/8 px
  }
}

// A textured floor run from a tiny near plane to the horizon: `eye_y`, `near`, `far` and the
// texture's repeat and filter vary.
std::string textured_floor(double eye_y, double near_, double far_, int repeat, const char* filter) {
  char b[1200];
  std::snprintf(b, sizeof b, R"({
      "size": [160, 120],
      "camera": { "eye": [0.3, %g, 0], "target": [0, 0.04, -10], "up": [0, 1, 0], "fov_x_deg": 90, "near": %g, "far": %g },
      "ambient": 0.3,
      "lights": [ { "type": "directional", "space": "world", "direction": [0.3, 1, 0.2], "diffuse": 0.8 } ],
      "meshes": [
        { "name": "floor", "primitive": "plane", "size": 200, "subdivisions": 2,
          "texture": { "checker": { "size": 16, "squares": 4 }, "repeat": %d, %s },
          "material": { "ambient": 1, "diffuse": 1 } } ]
    })",
                eye_y, near_, far_, repeat, filter);
  return b;
}

TEST_CASE("scenes: a textured floor clipped at the near plane (w near 0), repeated far from the origin, minified") {
  // The camera 25 cm above a 200-unit floor, near plane at 0.2: the floor's triangles are cut
  // where w is small, their texture coordinates (repeat 20: s, t up to 20) interpolated
  // perspective-correctly from there to the far plane, where many texels fall into one pixel
  // (nearest without mipmaps: aliasing, within the bound all the same, since the reference
  // samples the same texel), and a mipmapped bilinear copy.
  for (const char* filter : {R"("filter": "nearest")", R"("filter": "bilinear", "mipmap": true)"}) {
    SceneD scene;
    std::string err;
    REQUIRE_MESSAGE(load_scene_text(textured_floor(0.25, 0.2, 20, 20, filter), "textured_clip_test.json", &scene, &err),
                    err);
    for (Shading mode : {Shading::kFlat, Shading::kGouraud, Shading::kPhong}) {
      SceneD s = scene;
      s.shading = mode;
      SceneRun run;
      REQUIRE_MESSAGE(run_scene(s, RunOptions{}, &run, &err), err);
      INFO(std::string(filter) << " " << std::string(shading_name(mode)) << ": max " << run.error.max_abs
                               << " LSB, clipped " << run.fixed.total.triangles_clipped << ", ill-conditioned "
                               << run.ill_conditioned_pixels << " of " << run.error_all.pixels_compared
                               << ", texture model error max " << run.texture_model_error.max_abs);
      CHECK(run.fixed.total.triangles_clipped > 0);
      CHECK(run.error.max_abs <= error_bound_lsb(run));
      CHECK(run.coverage_mismatches == 0);
      CHECK(run.written_mismatches == 0);
      CHECK(run.ill_conditioned_pixels * 20 <= run.error_all.pixels_compared);
      CHECK(run.has_texture_ideal);
    }
  }
}

TEST_CASE("scenes: textured triangles whose w varies 10^4-fold stay within the bound") {
  // The camera 5 cm above the floor, near 0.01 and far 150 (a w ratio of 15000 inside one
  // clipped triangle), and near 0.1, far 30, nearest sampling (every texel error shows): the
  // coordinates are premultiplied by q/2^shift with the shift chosen per triangle, so the far
  // end keeps its bits (with a fixed shift of 25 these floors were 63 LSB off on up to 0.8 % of
  // their pixels).
  const double cases[2][3] = {{0.05, 0.01, 150}, {0.25, 0.1, 30}};
  for (const auto& c : cases)
    for (Shading mode : {Shading::kGouraud, Shading::kPhong}) {
      SceneD s;
      std::string err;
      REQUIRE_MESSAGE(
          load_scene_text(textured_floor(c[0], c[1], c[2], 20, R"("filter": "nearest")"), "deep.json", &s, &err), err);
      s.shading = mode;
      SceneRun run;
      REQUIRE_MESSAGE(run_scene(s, RunOptions{}, &run, &err), err);
      INFO(std::string(shading_name(mode)) << ", near " << c[1] << ", far " << c[2] << ": max " << run.error.max_abs
                                           << " LSB, share over 1 LSB " << run.error.share_over1);
      CHECK(run.fixed.total.triangles_clipped > 0);
      CHECK(run.error.max_abs <= error_bound_lsb(run));
      CHECK(run.coverage_mismatches == 0);
      CHECK(run.ill_conditioned_pixels * 20 <= run.error_all.pixels_compared);
    }
}
