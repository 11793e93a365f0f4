// SPDX-License-Identifier: MIT
// The benchmark frame rendered in bands inside a linker-enforced 64 KiB of RAM (RAM_SIZE in
// programs.cmake): one prepare(), then raster() into a 320×16 colour + depth band per step,
// each finished band streamed out (here to frame.rgb565 through semihosting, on a device to
// the display over SPI/DMA) before the next is drawn. ctest compares the file with the host's
// full-frame render (program `frame`): banded output must be bit-identical.
#include <cstdint>

#include "bench_scene.hpp"
#include "fixshade/render.hpp"
#include "fw.hpp"

namespace fs = fixshade;

namespace {
constexpr int32_t kBandRows = 16;
static_assert(bench::kHeight % kBandRows == 0, "the last band would be short");
fs::ColorBuffer<bench::kWidth, kBandRows> g_color;
fs::DepthBuffer<bench::kWidth, kBandRows> g_depth;
fs::PreparedVertex g_scratch[bench::kVertices];
fs::Prepared g_prepared;
}  // namespace

int fw_main() {
  fs::Camera camera;
  fs::DrawCall call;
  if (bench::make_call(&camera, &call) != fs::Status::kOk) return 1;

  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  const fs::Status s = fs::prepare(call, bench::kWidth, bench::kHeight, g_scratch, bench::kVertices, &g_prepared);
  if (s != fs::Status::kOk) {
    fw::print("band: prepare failed: ");
    fw::print(fs::to_string(s));
    fw::print("\n");
    return 1;
  }
  uint32_t raster_i = 0;
  uint32_t covered = 0;
  uint32_t passes = 0;
  uint32_t triangles_walked = 0;  // the mesh's triangle list, once per raster() pass
  const fw::File out = fw::open_write("frame.rgb565");
  if (!out.ok()) return 1;
  const uint32_t prepare_i = fw_icount() - t0;
  for (int32_t y = 0; y < bench::kHeight; y += kBandRows) {
    fs::Target band;
    band.color = g_color.view();
    band.depth = g_depth.view();
    band.frame_width = bench::kWidth;
    band.frame_height = bench::kHeight;
    band.band_y = y;
    band.color.fill(0);
    band.depth.fill(fs::kDepthClear);
    fs::DrawStats stats;
    t0 = fw_icount();
    FW_PIN(t0);
    fs::Status r = fs::raster(g_prepared, band, &stats);
    FW_PIN(r);
    raster_i += fw_icount() - t0;
    if (r != fs::Status::kOk) {
      fw::print("band: raster failed: ");
      fw::print(fs::to_string(r));
      fw::print("\n");
      return 1;
    }
    covered += stats.pixels_covered;
    triangles_walked += stats.triangles_in;
    ++passes;
    if (!fw::write(out, g_color.pixels, sizeof g_color.pixels)) return 1;
  }
  fw::close(out);
  fw::print_value("band rows", kBandRows);
  fw::print_value("icount prepare", prepare_i);
  fw::print_value("raster passes", passes);
  fw::print_value("triangles walked", triangles_walked);
  fw::print_value("icount raster all bands", raster_i);
  fw::print_value("icount frame", prepare_i + raster_i);
  fw::print_value("pixels_covered", covered);
  fw::print_value("stack used", fw::stack_used());
  fw::print_value("static RAM bytes",
                  static_cast<uint32_t>(sizeof g_color + sizeof g_depth + sizeof g_scratch + sizeof g_prepared));
  return 0;
}
