// SPDX-License-Identifier: MIT
// Every bundled scene, in all three shading modes, against the double reference of the
// same algorithm: max error ≤ 1 LSB per channel (flat, Gouraud) or ≤ 2 LSB (Phong) on every
// well-conditioned pixel, no coverage mismatch, no pixel written by only one renderer.
// Ill-conditioned pixels (a depth test decided within 2 depth units, or lighting evaluated
// within 1/1024 of a discontinuity of the model: the specular switch at n·l = 0 or a spot
// cone's edge) are where the exact result jumps; they are counted and must stay under 5 %.
#include <doctest/doctest.h>

#include <algorithm>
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
