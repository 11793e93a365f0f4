// SPDX-License-Identifier: MIT
// A bundled scene from a tools/scene2header header (FW_SCENE names it: the header
// FW_SCENE.hpp and its namespace; programs/scenes.cmake generates one per scenes/*.json),
// rendered full-frame in each of the three shading modes, the scene's own first: clear,
// then fixshade::draw() of every draw call in order. Each frame is written (little-endian
// RGB565, rows top to bottom) to flat.rgb565, gouraud.rgb565 and phong.rgb565, which ctest
// compares with the host build's; the host build's frames are in turn checked against
// host_sim's render of the scene file (scenes.cmake). Prints per mode the instructions of
// the frame's draw calls (clears excluded) and the covered pixels. On the firmware the
// scene data must be in flash: the program fails if any of it was placed in RAM.
#include <cstdint>

#include "fixshade/render.hpp"
#include "fw.hpp"

#define FW_STR2(x) #x
#define FW_STR(x) FW_STR2(x)
#include FW_STR(FW_SCENE.hpp)

namespace fs = fixshade;
namespace sc = FW_SCENE;

namespace {
fs::ColorBuffer<sc::kWidth, sc::kHeight> g_color;
fs::DepthBuffer<sc::kWidth, sc::kHeight> g_depth;
fs::PreparedVertex g_scratch[sc::kMaxVertices];

const char* mode_name(fs::ShadingMode m) {
  switch (m) {
    case fs::ShadingMode::kFlat:
      return "flat";
    case fs::ShadingMode::kGouraud:
      return "gouraud";
    case fs::ShadingMode::kPhong:
      return "phong";
  }
  return "?";
}

// RAM starts at 0x20000000 on the MPS2 boards (runtime/mps2.ld.in); flash is below it.
bool in_flash(const void* p) {
#if defined(__arm__)
  return reinterpret_cast<uintptr_t>(p) < 0x20000000u;
#else
  (void)p;
  return true;
#endif
}

bool data_in_flash() {
  bool ok = in_flash(sc::kDraws) && in_flash(&sc::kCamera);
  for (uint32_t i = 0; i < sc::kDrawCount; ++i) {
    const fs::Mesh* m = sc::kDraws[i].mesh;
    ok = ok && in_flash(m) && in_flash(m->positions) && in_flash(m->normals) && in_flash(m->indices);
    ok = ok && (sc::kDraws[i].lighting.lights == nullptr || in_flash(sc::kDraws[i].lighting.lights));
    ok = ok && (m->texcoords == nullptr || in_flash(m->texcoords));
    if (const fs::Texture* t = sc::kDraws[i].texture.texture; t != nullptr) {
      ok = ok && in_flash(t) && in_flash(t->levels) && (t->palette == nullptr || in_flash(t->palette));
      for (uint32_t k = 0; k < t->level_count; ++k) ok = ok && in_flash(t->levels[k].texels);
    }
  }
  return ok;
}

// Renders the scene in mode into g_color; false on a library error (printed).
bool render(fs::ShadingMode mode, uint32_t overhead) {
  fs::Target target;
  target.color = g_color.view();
  target.depth = g_depth.view();
  target.frame_width = sc::kWidth;
  target.frame_height = sc::kHeight;
  target.color.fill(sc::kClearColor);
  target.depth.fill(fs::kDepthClear);
  uint32_t icount = 0;
  fs::DrawStats total;
  for (uint32_t i = 0; i < sc::kDrawCount; ++i) {
    fs::DrawCall call = sc::kDraws[i];
    call.options.shading = mode;
    fs::DrawStats stats;
    uint32_t t0 = fw_icount();
    FW_PIN(t0);
    fs::Status s = fs::draw(call, target, g_scratch, sc::kMaxVertices, &stats);
    FW_PIN(s);
    const uint32_t t1 = fw_icount();
    icount += t1 - t0 - overhead;
    if (s != fs::Status::kOk) {
      fw::print("scene: draw call failed: ");
      fw::print(fs::to_string(s));
      fw::print("\n");
      return false;
    }
    total.triangles_drawn += stats.triangles_drawn;
    total.pixels_covered += stats.pixels_covered;
  }
  fw::print("mode ");
  fw::print(mode_name(mode));
  fw::print(mode == sc::kShading ? " (the scene's own)\n" : "\n");
  fw::print_value("icount frame", icount);
  fw::print_value("pixels_covered", total.pixels_covered);
  fw::print_value("triangles_drawn", total.triangles_drawn);
  return true;
}

}  // namespace

int fw_main() {
  fw::print("scene ");
  fw::print(sc::kName);
  fw::print("\n");
  fw::print_value("draw calls", sc::kDrawCount);
  fw::print_value("triangles", sc::kTriangles);
  if (!data_in_flash()) {
    fw::print("scene: the scene data is not in flash\n");
    return 1;
  }
  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  uint32_t t1 = fw_icount();
  FW_PIN(t1);
  const uint32_t overhead = t1 - t0;

  const fs::ShadingMode modes[3] = {fs::ShadingMode::kFlat, fs::ShadingMode::kGouraud, fs::ShadingMode::kPhong};
  const char* files[3] = {"flat.rgb565", "gouraud.rgb565", "phong.rgb565"};
  // The scene's own mode first, so its figures come first in the console.
  int order[3] = {0, 1, 2};
  for (int k = 0; k < 3; ++k)
    if (modes[k] == sc::kShading) {
      order[k] = 0;
      order[0] = k;
    }
  for (int k : order) {
    if (!render(modes[k], overhead)) return 1;
    if (!fw::write_file(files[k], g_color.pixels, sizeof g_color.pixels)) {
      fw::print("scene: cannot write ");
      fw::print(files[k]);
      fw::print("\n");
      return 1;
    }
  }
  fw::print_value("stack used", fw::stack_used());
  return 0;
}
