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
#include "scene_load.hpp"

namespace fs = std::filesystem;
using namespace fixshade::host;

namespace {

fs::path scenes_dir() {
  if (const char* env = std::getenv("FIXSHADE_SCENES")) return env;
  return fs::path(__FILE__).parent_path().parent_path() / "scenes";
}

std::vector<fs::path> bundled_scenes() {
  std::vector<fs::path> v;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(scenes_dir(), ec))
    if (e.path().extension() == ".json") v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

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
      INFO(path.filename().string() << " " << std::string(shading_name(mode)) << ": max " << run.error.channel[0].max_abs << "/"
                                    << run.error.channel[1].max_abs << "/" << run.error.channel[2].max_abs
                                    << " LSB, coverage mismatches " << run.coverage_mismatches << ", written mismatches "
                                    << run.written_mismatches << ", ill-conditioned " << run.ill_conditioned_pixels
                                    << " of " << run.error_all.pixels_compared);
      CHECK(run.ref.triangles > 0);
      CHECK(run.error.max_abs <= error_bound_lsb(mode));
      CHECK(run.coverage_mismatches == 0);
      CHECK(run.written_mismatches == 0);
      // Depth ties and lighting discontinuities are left out of the bound; they must stay rare.
      CHECK(run.ill_conditioned_pixels * 20 <= run.error_all.pixels_compared);
    }
  }
}
