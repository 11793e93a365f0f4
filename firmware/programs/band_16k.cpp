// SPDX-License-Identifier: MIT
// The benchmark scene at 320×240 inside 16 KiB of RAM (a micro:bit's nRF51822; the linker
// enforces RAM_SIZE): one prepare(), then fixshade::stream_frame() draws the frame band by band
// into one colour band and one depth band and ships each band to frame.rgb565 (semihosting; on
// a device, the display). BAND_SLICES × BAND_STACKS is the sphere's tessellation; the band
// height is the largest the RAM left over allows (at most 16 rows).
//
// What must fit: the vertex scratch (sizeof(PreparedVertex) per mesh vertex), the Prepared,
// and 320 × rows × 4 bytes of band, next to the stack. When it does not (the 32×16 benchmark
// sphere needs more scratch than the part has RAM), the program prints what it needs and the
// largest mesh that would fit, and exits with kDoesNotFit (77), which ctest reports as skipped.
#include <cstdint>
#include <type_traits>

#include "bench_scene.hpp"
#include "fixshade/render.hpp"
#include "fixshade/stream.hpp"
#include "fw.hpp"

namespace fs = fixshade;

namespace {

constexpr int kDoesNotFit = 77;
using Sphere = bench::SphereData<BAND_SLICES, BAND_STACKS>;
constexpr int32_t kW = bench::kWidth;
constexpr int32_t kH = bench::kHeight;
constexpr uint32_t kVertices = Sphere::kVertices;
constexpr uint32_t kScratchBytes = kVertices * sizeof(fs::PreparedVertex);
constexpr uint32_t kBytesPerRow = kW * 4;  // one colour band, one depth band
#if defined(FW_RAM_SIZE)
// RAM for static data: the board's (or the program's) RAM less the stack and 256 bytes for the
// runtime's own data.
constexpr uint32_t kStaticBudget = FW_RAM_SIZE - FW_STACK_SIZE - 256;
#else
constexpr uint32_t kStaticBudget = UINT32_MAX;  // host: no limit
#endif
constexpr uint32_t kFixedBytes = kScratchBytes + sizeof(fs::Prepared);
constexpr bool kFits = kFixedBytes + kBytesPerRow <= kStaticBudget;
constexpr int32_t kRowsLeft = kFits ? static_cast<int32_t>((kStaticBudget - kFixedBytes) / kBytesPerRow) : 1;
constexpr int32_t kRows = kRowsLeft < 16 ? kRowsLeft : 16;

inline constexpr Sphere kSphere = bench::detail::make_sphere<BAND_SLICES, BAND_STACKS>();
inline constexpr fs::Mesh kMesh = bench::mesh_of(kSphere);

// Allocated only when everything fits, so the program links on the 16 KiB part either way.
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

[[maybe_unused]] int report_does_not_fit() {
  fw::print("band_16k: the frame does not fit this part's RAM\n");
  fw::print_value("mesh vertices", kVertices);
  fw::print_value("vertex scratch bytes", kScratchBytes);
  fw::print_value("Prepared bytes", sizeof(fs::Prepared));
  fw::print_value("one band row bytes", kBytesPerRow);
  fw::print_value("static RAM available bytes", kStaticBudget);
  const uint32_t largest =
      kStaticBudget > sizeof(fs::Prepared) + kBytesPerRow
          ? (kStaticBudget - sizeof(fs::Prepared) - kBytesPerRow) / static_cast<uint32_t>(sizeof(fs::PreparedVertex))
          : 0;
  fw::print_value("largest mesh that fits with one-row bands, vertices", largest);
  fw::print("band_16k: the vertex scratch grows with the mesh; this frame needs scratch bounded independently of it\n");
  return kDoesNotFit;
}

[[maybe_unused]] int render(Memory& m) {
  fs::Camera camera;
  fs::DrawCall call;
  if (bench::make_call(&camera, &call, &kMesh) != fs::Status::kOk) return 1;
  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  fs::Status s = fs::prepare(call, kW, kH, m.scratch, kVertices, &m.prepared);
  FW_PIN(s);
  const uint32_t prepare_i = fw_icount() - t0;
  if (s != fs::Status::kOk) {
    fw::print("band_16k: prepare failed: ");
    fw::print(fs::to_string(s));
    fw::print("\n");
    return 1;
  }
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
  fs::DrawStats stats;
  t0 = fw_icount();
  FW_PIN(t0);
  s = fs::stream_frame(frame, &m.prepared, 1, buffers, sink, &stats);
  FW_PIN(s);
  const uint32_t stream_i = fw_icount() - t0;
  fw::close(out);
  if (s != fs::Status::kOk) {
    fw::print("band_16k: stream_frame failed: ");
    fw::print(fs::to_string(s));
    fw::print("\n");
    return 1;
  }
  fw::print_value("mesh vertices", kVertices);
  fw::print_value("mesh triangles", Sphere::kTriangles);
  fw::print_value("band rows", kRows);
  fw::print_value("bands", sink.bands);
  fw::print_value("icount prepare", prepare_i);
  fw::print_value("icount stream (raster of every band, clears, semihosting writes)", stream_i);
  fw::print_value("pixels_covered", stats.pixels_covered);
  fw::print_value("static RAM bytes", static_cast<uint32_t>(sizeof(Memory)));
  fw::print_value("stack used", fw::stack_used());
  fw::print_value("stack size", fw::stack_size());
  return 0;
}

}  // namespace

// One of the two is used, depending on kFits.
[[maybe_unused]] int run(Memory& m) {
  return render(m);
}
[[maybe_unused]] int run(NoMemory&) {
  return report_does_not_fit();
}

int fw_main() {
  return run(g_mem);
}
