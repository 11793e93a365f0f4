// SPDX-License-Identifier: MIT
// A 2,048-vertex mesh at 320×240 inside 64 KiB of RAM: the library's torus (shapes.hpp,
// 64 segments × 32 sides, 4,096 triangles), generated at compile time into flash, tilted 60°
// towards the viewer and lit as the benchmark scene (bench_scene.hpp: its material and light,
// Gouraud, depth test, back faces culled).
//
// Firmware (FW_RAM_SIZE defined; the linker enforces RAM_SIZE, programs.cmake): one prepare(),
// then stream_frame() draws the frame band by band into one colour band and one depth band and
// writes each band to frame.rgb565 (semihosting; on a device, the display). Everything the
// frame needs is in the RAM budget: the vertex scratch (sizeof(PreparedVertex) per vertex), the
// Prepared, the two bands, the stack and the runtime's own data. The band height is the largest
// the RAM left over allows. Host: the same draw rendered as one full 320×240 frame (prepare()
// and one raster() over the whole frame): its frame.rgb565 is what the firmware's banded frame
// must equal byte for byte.
//
// When the frame does not fit the budget the program prints what it needs and fails (exit 1):
// this program is the proof that it fits.
#include <cstdint>
#include <type_traits>

#include "bench_scene.hpp"
#include "fixshade/render.hpp"
#include "fixshade/shapes.hpp"
#include "fixshade/stream.hpp"
#include "fw.hpp"

namespace fs = fixshade;

namespace {

constexpr fs::TorusShape kShape{fs::Q16_16::one(), fs::Q16_16::from_ratio(2, 5), 64, 32, fs::Seam::kShared};
constexpr fs::ShapeCounts kCounts = fs::shape_counts(kShape);
static_assert(kCounts.status == fs::Status::kOk && kCounts.vertices >= 2000, "the proof needs ≥ 2,000 vertices");
// In flash (.rodata): positions, normals and indices, 61,440 bytes.
constexpr auto kTorus = fs::make_shape_data<kCounts.vertices, kCounts.indices>(kShape);
static_assert(kTorus.status == fs::Status::kOk);
const fs::Mesh kMesh = kTorus.mesh(bench::kMaterial);

constexpr int32_t kW = bench::kWidth;
constexpr int32_t kH = bench::kHeight;
constexpr uint32_t kVertices = kCounts.vertices;
constexpr uint32_t kScratchBytes = kVertices * sizeof(fs::PreparedVertex);
constexpr uint32_t kBytesPerRow = kW * 4;  // one colour row, one depth row
#if defined(FW_RAM_SIZE)
// RAM for static data: the program's RAM less the stack and 256 bytes for the runtime's own data.
constexpr uint32_t kStaticBudget = FW_RAM_SIZE - FW_STACK_SIZE - 256;
constexpr uint32_t kFixedBytes = kScratchBytes + sizeof(fs::Prepared);
constexpr bool kFits = kFixedBytes + kBytesPerRow <= kStaticBudget;
constexpr uint32_t kRowsLeft = kFits ? (kStaticBudget - kFixedBytes) / kBytesPerRow : 1;
constexpr int32_t kRows = kRowsLeft < static_cast<uint32_t>(kH) ? static_cast<int32_t>(kRowsLeft) : kH;
#else
constexpr uint32_t kStaticBudget = UINT32_MAX;  // host: no limit
constexpr bool kFits = true;
constexpr int32_t kRows = kH;  // the full frame
#endif

// Allocated only when everything fits, so the program links either way and says what is missing.
struct Memory {
  fs::PreparedVertex scratch[kVertices];
  fs::Prepared prepared;
  uint16_t color[kW * kRows];
  uint16_t depth[kW * kRows];
};
struct NoMemory {};
using RamUse = std::conditional_t<kFits, Memory, NoMemory>;
RamUse g_mem;

class FileSink : public fs::BandSink {
 public:
  explicit FileSink(fw::File f) : file_(f) {}
  fs::Status ship(const fs::Band& band) override {
    ++bands;
    return fw::write(file_, band.bytes(), band.size_bytes()) ? fs::Status::kOk : fs::Status::kSinkFailed;
  }
  fs::Status wait() override { return fs::Status::kOk; }  // semihosting writes are synchronous
  uint32_t bands = 0;

 private:
  fw::File file_;
};

fs::Status make_call(fs::Camera* camera, fs::DrawCall* call) {
  fs::Status s = bench::make_call(camera, call, &kMesh);  // the benchmark's camera, lighting and options
  if (s != fs::Status::kOk) return s;
  // The torus (outer radius 1.4) tilted 60° towards the viewer and seen from 2.25 away, its hole
  // visible.
  call->model = fs::rotate(fs::Axis::kX, fs::Angle::degrees(60));
  return fs::look_at(fs::raw3(0, 0, 9 << 14), fs::raw3(0, 0, 0), fs::raw3(0, 1 << 16, 0), &camera->view);
}

void print_status(const char* what, fs::Status s) {
  fw::print("mesh_2k: ");
  fw::print(what);
  fw::print(" failed: ");
  fw::print(fs::to_string(s));
  fw::print("\n");
}

void print_sizes() {
  fw::print_value("mesh vertices", kVertices);
  fw::print_value("mesh triangles", kCounts.triangles());
  fw::print_value("scratch bytes per vertex", static_cast<uint32_t>(sizeof(fs::PreparedVertex)));
  fw::print_value("vertex scratch bytes", kScratchBytes);
  fw::print_value("Prepared bytes", static_cast<uint32_t>(sizeof(fs::Prepared)));
  fw::print_value("band row bytes (colour + depth)", kBytesPerRow);
}

[[maybe_unused]] int report_does_not_fit() {
  fw::print("mesh_2k: the frame does not fit the RAM budget\n");
  print_sizes();
  fw::print_value("static RAM available bytes", kStaticBudget);
  return 1;
}

[[maybe_unused]] int render(Memory& m) {
  fs::Camera camera;
  fs::DrawCall call;
  fs::Status s = make_call(&camera, &call);
  if (s != fs::Status::kOk) {
    print_status("make_call", s);
    return 1;
  }
  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  s = fs::prepare(call, kW, kH, m.scratch, kVertices, &m.prepared);
  FW_PIN(s);
  const uint32_t prepare_i = fw_icount() - t0;
  if (s != fs::Status::kOk) {
    print_status("prepare", s);
    return 1;
  }
  fs::DrawStats stats;
#if defined(FW_RAM_SIZE)
  const fw::File out = fw::open_write("frame.rgb565");
  if (!out.ok()) return 1;
  FileSink sink(out);
  fs::StreamFrame frame;
  frame.width = kW;
  frame.height = kH;
  fs::StreamBuffers buffers;
  buffers.color[0] = m.color;  // one colour band: the sink is synchronous
  buffers.depth = m.depth;
  buffers.band_rows = kRows;
  t0 = fw_icount();
  FW_PIN(t0);
  s = fs::stream_frame(frame, &m.prepared, 1, buffers, sink, &stats);
  FW_PIN(s);
  const uint32_t stream_i = fw_icount() - t0;
  fw::close(out);
  if (s != fs::Status::kOk) {
    print_status("stream_frame", s);
    return 1;
  }
  const uint32_t bands = sink.bands;
#else
  fs::Target target;
  target.color = fs::ColorView{m.color, kW, kH, kW};
  target.depth = fs::DepthView{m.depth, kW, kH, kW};
  target.frame_width = kW;
  target.frame_height = kH;
  target.color.fill(0);
  target.depth.fill(fs::kDepthClear);
  s = fs::raster(m.prepared, target, &stats);
  if (s != fs::Status::kOk) {
    print_status("raster", s);
    return 1;
  }
  if (!fw::write_file("frame.rgb565", m.color, sizeof m.color)) return 1;
  const uint32_t stream_i = 0;
  const uint32_t bands = 1;
#endif
  print_sizes();
  fw::print_value("band rows", kRows);
  fw::print_value("bands", bands);
  fw::print_value("band bytes (colour + depth)", kBytesPerRow * kRows);
  fw::print_value("icount prepare", prepare_i);
  fw::print_value("icount stream (raster of every band, clears, semihosting writes)", stream_i);
  fw::print_value("pixels_covered", stats.pixels_covered);
  fw::print_value("static RAM bytes", static_cast<uint32_t>(sizeof(Memory)));
  fw::print_value("stack used", fw::stack_used());
  fw::print_value("stack size", fw::stack_size());
  return 0;
}

// One of the two is used, depending on kFits.
[[maybe_unused]] int run(Memory& m) {
  return render(m);
}
[[maybe_unused]] int run(NoMemory&) {
  return report_does_not_fit();
}

}  // namespace

int fw_main() {
  return run(g_mem);
}
