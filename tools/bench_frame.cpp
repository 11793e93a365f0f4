// SPDX-License-Identifier: MIT
// fixshade_bench — renders one frame of a scene with the library, so that callgrind can
// count the instructions of the draw calls alone (tools/bench toggles collection on
// fixshade::draw). Prints the covered-pixel count and the spans (covered pixel rows), which
// the per-pixel and per-span figures divide by.
//
//   fixshade_bench SCENE.json [--size W H] [--frames N]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fixed_scene.hpp"
#include "fixshade/internal/scanline.hpp"
#include "fixshade/render.hpp"
#include "render_host.hpp"
#include "scene_load.hpp"

namespace {

// Spans a full-frame render of the traced triangles walks (rows with at least one covered pixel).
class SpanCounter final : public fixshade::TriangleSink {
 public:
  SpanCounter(int w, int h) : w_(w), h_(h) {}
  void triangle(const fixshade::TracedTriangle& t) override {
    fixshade::scanline::for_each_span(t.x, t.y, w_, 0, h_, [this](int32_t, int32_t, int32_t) { ++spans; });
  }
  long spans = 0;

 private:
  int w_, h_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    std::printf(
        "usage: fixshade_bench SCENE.json [--size W H] [--frames N]\n"
        "  Renders the scene's draw calls into a full frame. --size renders it at W x H pixels\n"
        "  instead of the scene's size (same field of view); --frames repeats the frame N times\n"
        "  (default 1). Prints covered pixels, drawn triangles and spans.\n");
    return argc < 2 ? 2 : 0;
  }
  int frames = 1, width = 0, height = 0;
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
      frames = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--size") == 0 && i + 2 < argc) {
      width = std::atoi(argv[++i]);
      height = std::atoi(argv[++i]);
      if (width < 1 || height < 1) {
        std::fprintf(stderr, "fixshade_bench: bad --size\n");
        return 2;
      }
    } else {
      std::fprintf(stderr, "fixshade_bench: unknown option %s (try --help)\n", argv[i]);
      return 2;
    }
  }
  fixshade::host::SceneD scene;
  std::string error;
  if (!fixshade::host::load_scene(argv[1], &scene, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (width > 0) scene.width = width, scene.height = height;
  fixshade::host::FixedScene fs;
  if (!fixshade::host::make_fixed_scene(scene, &fs, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const int w = fs.width, h = fs.height;
  std::vector<uint16_t> color(static_cast<size_t>(w) * static_cast<size_t>(h)), depth(color.size());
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
    for (const fixshade::DrawCall& call : fs.draws) {
      const fixshade::Status s = fixshade::draw(call, t, scratch.data(), static_cast<uint32_t>(scratch.size()), &st);
      if (s != fixshade::Status::kOk) {
        std::fprintf(stderr, "draw failed: %s\n", fixshade::to_string(s));
        return 1;
      }
    }
  }
  // The spans, counted outside the measured draw calls (callgrind collects only fixshade::draw,
  // so this pass goes through prepare() and raster()).
  SpanCounter spans(w, h);
  for (fixshade::DrawCall call : fs.draws) {
    call.options.trace = &spans;
    fixshade::Prepared prepared;
    t.depth.fill(fixshade::kDepthClear);
    if (fixshade::prepare(call, w, h, scratch.data(), static_cast<uint32_t>(scratch.size()), &prepared) !=
            fixshade::Status::kOk ||
        fixshade::raster(prepared, t) != fixshade::Status::kOk)
      return 1;
  }
  std::printf("pixels_covered %u triangles_drawn %u spans %ld\n", st.pixels_covered, st.triangles_drawn, spans.spans);
  return 0;
}
