// SPDX-License-Identifier: MIT
// The span inner loop's cost per pixel for Gouraud shading with the depth test: two quads
// facing the camera over the same 160 rows, one 80 and one 240 pixels wide, with per-vertex
// normals tilted apart so the colour varies across them. Per-row and per-triangle work is the
// same for both, so (instructions_wide − instructions_narrow) / (pixels_wide − pixels_narrow)
// is the marginal instructions per pixel. Writes both frames to span.rgb565 (compared with the
// host's) and prints the figures.
#include <cstdint>

#include "bench_scene.hpp"
#include "fixshade/render.hpp"
#include "fw.hpp"

namespace fs = fixshade;

namespace {

// Normals tilted ±0.3 in x and y: (±0.3, ±0.3, 0.905) in Q2.14 (|n| = 1 within 2^-13).
constexpr int16_t kT = 4915, kZ = 14830;
constexpr fs::Vec3u kNormals[4] = {fs::raw3u(-kT, -kT, kZ), fs::raw3u(kT, -kT, kZ), fs::raw3u(kT, kT, kZ),
                                   fs::raw3u(-kT, kT, kZ)};
constexpr uint16_t kIndices[6] = {0, 1, 2, 0, 2, 3};
// z = 0 plane, 2 units in front of the eye: x ∈ [−2, 2] spans the 320 columns (80 px/unit).
constexpr fs::Vec3q kNarrow[4] = {fs::raw3(-32768, -65536, 0), fs::raw3(32768, -65536, 0), fs::raw3(32768, 65536, 0),
                                  fs::raw3(-32768, 65536, 0)};
constexpr fs::Vec3q kWide[4] = {fs::raw3(-98304, -65536, 0), fs::raw3(98304, -65536, 0), fs::raw3(98304, 65536, 0),
                                fs::raw3(-98304, 65536, 0)};

fs::ColorBuffer<bench::kWidth, bench::kHeight> g_color;
fs::DepthBuffer<bench::kWidth, bench::kHeight> g_depth;
fs::PreparedVertex g_scratch[4];
fs::Prepared g_prepared;

struct Cost {
  uint32_t instructions;
  uint32_t pixels;
};

bool render(const fs::Vec3q* positions, fs::DrawCall call, const fs::Target& target, fw::File out, Cost* cost) {
  const fs::Mesh mesh = {positions, kNormals, kIndices, 4, 2, bench::kMaterial};
  call.mesh = &mesh;
  target.color.fill(0);
  target.depth.fill(fs::kDepthClear);
  if (fs::prepare(call, bench::kWidth, bench::kHeight, g_scratch, 4, &g_prepared) != fs::Status::kOk) return false;
  fs::DrawStats stats;
  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  fs::Status s = fs::raster(g_prepared, target, &stats);
  FW_PIN(s);
  cost->instructions = fw_icount() - t0;
  cost->pixels = stats.pixels_covered;
  return s == fs::Status::kOk && fw::write(out, target.color.data, sizeof g_color.pixels);
}

}  // namespace

int fw_main() {
  fs::Camera camera;
  fs::DrawCall call;
  if (bench::make_call(&camera, &call) != fs::Status::kOk) return 1;
  fs::Target target;
  target.color = g_color.view();
  target.depth = g_depth.view();
  target.frame_width = bench::kWidth;
  target.frame_height = bench::kHeight;
  const fw::File out = fw::open_write("span.rgb565");
  Cost narrow{}, wide{};
  if (!render(kNarrow, call, target, out, &narrow) || !render(kWide, call, target, out, &wide)) {
    fw::print("span: draw failed\n");
    return 1;
  }
  fw::close(out);
  fw::print_value("span narrow instructions", narrow.instructions);
  fw::print_value("span narrow pixels", narrow.pixels);
  fw::print_value("span wide instructions", wide.instructions);
  fw::print_value("span wide pixels", wide.pixels);
  if (wide.pixels <= narrow.pixels) return 1;
  fw::print_value("span instructions per pixel x100",
                  (wide.instructions - narrow.instructions) * 100 / (wide.pixels - narrow.pixels));
  return 0;
}
