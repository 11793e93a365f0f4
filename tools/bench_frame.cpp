// SPDX-License-Identifier: MIT
// fixshade_bench — renders one frame of a scene with the library, so that callgrind can
// count the instructions of the draw calls alone (tools/bench toggles collection on
// fixshade::draw). Prints the covered-pixel count, which the per-pixel figures divide by.
//
//   fixshade_bench SCENE.json [--general] [--frames N]
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "fixed_scene.hpp"
#include "fixshade/render.hpp"
#include "render_host.hpp"
#include "scene_load.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0) {
    std::printf(
        "usage: fixshade_bench SCENE.json [--general] [--frames N]\n"
        "  Renders the scene's draw calls into a full frame; --general forces the general\n"
        "  (unspecialised) path; --frames repeats the frame N times (default 1).\n");
    return argc < 2 ? 2 : 0;
  }
  bool general = false;
  int frames = 1;
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--general") == 0) {
      general = true;
    } else if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
      frames = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "fixshade_bench: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  fixshade::host::SceneD scene;
  std::string error;
  if (!fixshade::host::load_scene(argv[1], &scene, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  fixshade::host::FixedScene fs;
  if (!fixshade::host::make_fixed_scene(scene, &fs, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const int w = fs.width, h = fs.height;
  std::vector<uint16_t> color(static_cast<size_t>(w * h)), depth(static_cast<size_t>(w * h));
  fixshade::Target t;
  t.color = {color.data(), w, h, w};
  t.depth = {depth.data(), w, h, w};
  t.frame_width = w;
  t.frame_height = h;
  size_t max_vertices = 0;
  for (const auto& m : fs.meshes) max_vertices = m.positions.size() > max_vertices ? m.positions.size() : max_vertices;
  std::vector<fixshade::PreparedVertex> scratch(max_vertices);
  fixshade::DrawStats st;
  for (int f = 0; f < frames; ++f) {
    t.color.fill(fs.clear_color);
    t.depth.fill(fixshade::kDepthClear);
    st = {};
    for (fixshade::DrawCall call : fs.draws) {
      call.options.force_general = general;
      const fixshade::Status s = fixshade::draw(call, t, scratch.data(), static_cast<uint32_t>(scratch.size()), &st);
      if (s != fixshade::Status::kOk) {
        std::fprintf(stderr, "draw failed: %s\n", fixshade::to_string(s));
        return 1;
      }
    }
  }
  std::printf("pixels_covered %u triangles_drawn %u\n", st.pixels_covered, st.triangles_drawn);
  return 0;
}
