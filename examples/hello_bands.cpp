// SPDX-License-Identifier: MIT
// examples/hello_bands.cpp — the README's banded example: the benchmark frame (320×240) streamed
// to a display in bands of 16 rows, so no full frame is ever in RAM; then checked against a
// full-frame render. Built and run by ctest (examples/CMakeLists.txt); the README quotes it.
#include <cstdio>
#include <cstring>

#include "fixshade/render.hpp"
#include "fixshade/shapes.hpp"
#include "fixshade/stream.hpp"

using namespace fixshade;

constexpr int32_t kWidth = 320, kHeight = 240, kBandRows = 16;

// The benchmark's sphere (r = 1, 32 × 16: 482 vertices, 960 triangles), made at compile time,
// so a firmware keeps it in flash.
constexpr SphereShape kShape{Q16_16::one(), 32, 16};
constexpr ShapeCounts kCounts = shape_counts(kShape);
constexpr auto kSphere = make_shape_data<kCounts.vertices, kCounts.indices>(kShape);
static_assert(kSphere.status == Status::kOk);

// Receives each finished band. A display driver starts the band's SPI or DMA transfer in ship()
// and waits for it in wait(), while stream_frame() draws the next band into the other buffer;
// this one copies the band into `received`, so that main() can compare the frame.
class CopySink : public BandSink {
 public:
  explicit CopySink(uint16_t* received) : received_(received) {}
  Status ship(const Band& band) override {
    std::memcpy(received_ + band.y * band.width, band.pixels, band.size_bytes());
    ++bands;
    return Status::kOk;
  }
  Status wait() override { return Status::kOk; }  // synchronous: nothing is in flight
  int bands = 0;

 private:
  uint16_t* received_;
};

int main() {
  Material material;
  material.ambient = rgb_ratio(85, 55, 25, 100);      // C = (0.85, 0.55, 0.25)
  material.diffuse = rgb_ratio(595, 385, 175, 1000);  // 0.7·C
  material.specular = rgb_ratio(1, 1, 1, 2);
  material.shininess = 32;
  const Mesh mesh = kSphere.mesh(material);

  Camera camera;
  if (look_at(raw3(0, 0, 2 << 16), raw3(0, 0, 0), raw3(0, 1 << 16, 0), &camera.view) != Status::kOk ||
      perspective(Angle::degrees(90), kWidth, kHeight, Q16_16::from_ratio(1, 10), Q16_16::from_int(10),
                  &camera.projection) != Status::kOk)
    return 1;
  Light sun;  // directional, towards (−1, 1, 1)/√3 in eye space
  sun.direction = raw3u(-9459, 9459, 9459);
  sun.diffuse = rgb_ratio(1, 1, 1, 1);
  sun.specular = rgb_ratio(1, 1, 1, 1);

  DrawCall call;
  call.mesh = &mesh;
  call.camera = &camera;
  call.lighting.global_ambient = rgb_ratio(1, 1, 1, 10);
  call.lighting.lights = &sun;
  call.lighting.light_count = 1;

  // Once per frame: transform the vertices (16 bytes of scratch each) for the whole frame.
  static PreparedVertex scratch[kCounts.vertices];
  static Prepared prepared;
  if (prepare(call, kWidth, kHeight, scratch, kCounts.vertices, &prepared) != Status::kOk) return 1;

  // Two colour bands (one drawn while the other is sent) and one depth band: 30 KiB instead of
  // the 300 KiB of a full colour and depth frame.
  static StreamStorage<kWidth, kBandRows> bands;
  static uint16_t received[kWidth * kHeight];  // the display's memory
  CopySink sink(received);
  const StreamFrame frame{kWidth, kHeight, /*clear_color*/ 0x0000, PixelOrder::kNative};
  DrawStats stats;
  const Status s = stream_frame(frame, &prepared, 1, bands.buffers(), sink, &stats);

  // The check: the same prepared draw into a full frame gives the same pixels.
  static ColorBuffer<kWidth, kHeight> color;
  static DepthBuffer<kWidth, kHeight> depth;
  const Target full{color.view(), depth.view(), kWidth, kHeight, 0};
  full.color.fill(frame.clear_color);
  full.depth.fill(kDepthClear);
  if (s != Status::kOk || raster(prepared, full) != Status::kOk) return 1;
  const bool same = std::memcmp(received, color.pixels, sizeof received) == 0;
  std::printf("%d bands of %d rows, %u pixels covered; the frame %s the full-frame render\n", sink.bands, kBandRows,
              stats.pixels_covered, same ? "equals" : "DIFFERS FROM");
  return same && stats.pixels_covered > 0 ? 0 : 1;
}
