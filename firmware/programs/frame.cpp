// SPDX-License-Identifier: MIT
// The benchmark frame, full-frame: renders bench_scene.hpp into a 320×240 RGB565 colour
// buffer and 16-bit depth buffer, writes the frame (little-endian RGB565, rows top to bottom)
// to frame.rgb565, which ctest compares with the host build's. Prints the instruction counts
// of prepare() and raster() (the draw call, clears excluded) and the covered pixels.
#include <cstdint>

#include "bench_scene.hpp"
#include "fixshade/render.hpp"
#include "fw.hpp"

namespace fs = fixshade;

namespace {
fs::ColorBuffer<bench::kWidth, bench::kHeight> g_color;
fs::DepthBuffer<bench::kWidth, bench::kHeight> g_depth;
fs::PreparedVertex g_scratch[bench::kVertices];
fs::Prepared g_prepared;
}  // namespace

int fw_main() {
  fs::Camera camera;
  fs::DrawCall call;
  if (bench::make_call(&camera, &call) != fs::Status::kOk) {
    fw::print("frame: camera setup failed\n");
    return 1;
  }
  fs::Target target;
  target.color = g_color.view();
  target.depth = g_depth.view();
  target.frame_width = bench::kWidth;
  target.frame_height = bench::kHeight;
  target.color.fill(0);
  target.depth.fill(fs::kDepthClear);

  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  uint32_t t1 = fw_icount();
  FW_PIN(t1);
  const uint32_t overhead = t1 - t0;

  fs::DrawStats stats;
  t0 = fw_icount();
  FW_PIN(t0);
  fs::Status s = fs::prepare(call, bench::kWidth, bench::kHeight, g_scratch, bench::kVertices, &g_prepared);
  FW_PIN(s);
  t1 = fw_icount();
  FW_PIN(t1);
  if (s != fs::Status::kOk) {
    fw::print("frame: prepare failed: ");
    fw::print(fs::to_string(s));
    fw::print("\n");
    return 1;
  }
  s = fs::raster(g_prepared, target, &stats);
  FW_PIN(s);
  const uint32_t t2 = fw_icount();
  if (s != fs::Status::kOk) {
    fw::print("frame: raster failed: ");
    fw::print(fs::to_string(s));
    fw::print("\n");
    return 1;
  }
  const uint32_t prepare_i = t1 - t0 - overhead;
  const uint32_t raster_i = t2 - t1 - overhead;
  fw::print_value("icount prepare", prepare_i);
  fw::print_value("icount raster", raster_i);
  fw::print_value("icount frame", prepare_i + raster_i);
  fw::print_value("pixels_covered", stats.pixels_covered);
  fw::print_value("triangles_drawn", stats.triangles_drawn);
  if (stats.pixels_covered != 0)
    fw::print_value("icount per covered pixel x100",
                    static_cast<uint32_t>((uint64_t{prepare_i + raster_i} * 100) / stats.pixels_covered));
  fw::print_value("stack used", fw::stack_used());
  if (!fw::write_file("frame.rgb565", g_color.pixels, sizeof g_color.pixels)) {
    fw::print("frame: cannot write frame.rgb565\n");
    return 1;
  }
  return 0;
}
