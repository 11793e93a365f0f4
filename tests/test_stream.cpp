// SPDX-License-Identifier: MIT
// fixshade/stream.hpp: streamed bands equal a full-frame render, the byte swap, the sink
// protocol (order of ship/wait, no buffer reused while in flight), and errors as Status.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "fixshade/mat.hpp"
#include "fixshade/render.hpp"
#include "fixshade/stream.hpp"
#include "test_meshes.hpp"

using namespace fixshade;
using fixshade::testing::q14;
using fixshade::testing::q16;

namespace {

constexpr int32_t kW = 96;
constexpr int32_t kH = 61;  // prime: most band heights leave a short last band
constexpr uint16_t kClear = 0x18E3;

// Two overlapping spheres (the second drawn after and partly behind the first), so the
// bands depend on draw order and on the depth test across draws.
struct Scene {
  testing::OwnedMesh big_owned = testing::uv_sphere(1.0, 24, 12);
  testing::OwnedMesh small_owned = testing::uv_sphere(0.6, 12, 6);
  Mesh big, small;
  Camera cam;
  Light light;
  DrawCall calls[2];

  explicit Scene(ShadingMode mode) {
    big = big_owned.mesh();
    small = small_owned.mesh();
    for (Mesh* m : {&big, &small}) {
      m->material.ambient = rgb_ratio(2, 1, 1, 10);
      m->material.diffuse = rgb_ratio(6, 5, 3, 10);
      m->material.specular = rgb_ratio(1, 1, 1, 2);
      m->material.shininess = 20;
    }
    REQUIRE(look_at({q16(0), q16(0), q16(3)}, {}, {q16(0), q16(1), q16(0)}, &cam.view) == Status::kOk);
    REQUIRE(perspective(Angle::degrees(70), kW, kH, q16(0.1), q16(10), &cam.projection) == Status::kOk);
    light.type = LightType::kDirectional;
    light.direction = {q14(-0.57735), q14(0.57735), q14(0.57735)};
    light.diffuse = rgb_ratio(1, 1, 1, 1);
    light.specular = rgb_ratio(1, 1, 1, 1);
    for (DrawCall& c : calls) {
      c.camera = &cam;
      c.lighting.global_ambient = rgb_ratio(1, 1, 1, 5);
      c.lighting.lights = &light;
      c.lighting.light_count = 1;
      c.options.shading = mode;
    }
    calls[0].mesh = &big;
    calls[0].model = translate({q16(-0.4), q16(0.1), q16(0)});
    calls[1].mesh = &small;
    calls[1].model = translate({q16(0.7), q16(-0.2), q16(0.3)});
  }

  // The reference: both draws into one full frame.
  std::vector<uint16_t> full_frame(DrawStats* total = nullptr) {
    std::vector<uint16_t> color(kW * kH, kClear), depth(kW * kH, kDepthClear);
    Target t;
    t.color = {color.data(), kW, kH, kW};
    t.depth = {depth.data(), kW, kH, kW};
    t.frame_width = kW;
    t.frame_height = kH;
    std::vector<PreparedVertex> scratch(big.vertex_count);
    for (const DrawCall& c : calls) {
      DrawStats s;
      REQUIRE(draw(c, t, scratch.data(), static_cast<uint32_t>(scratch.size()), &s) == Status::kOk);
      if (total != nullptr) total->pixels_covered += s.pixels_covered;
    }
    return color;
  }
};

// Both draws prepared once, each into its own scratch.
struct PreparedScene {
  std::vector<PreparedVertex> scratch_big, scratch_small;
  Prepared prepared[2];
  explicit PreparedScene(const Scene& s) : scratch_big(s.big.vertex_count), scratch_small(s.small.vertex_count) {
    REQUIRE(prepare(s.calls[0], kW, kH, scratch_big.data(), s.big.vertex_count, &prepared[0]) == Status::kOk);
    REQUIRE(prepare(s.calls[1], kW, kH, scratch_small.data(), s.small.vertex_count, &prepared[1]) == Status::kOk);
  }
};

struct Buffers {
  std::vector<uint16_t> color0, color1, depth;
  StreamBuffers sb;
  Buffers(int32_t rows, bool two)
      : color0(static_cast<size_t>(kW * rows)),
        color1(static_cast<size_t>(kW * rows)),
        depth(static_cast<size_t>(kW * rows)) {
    sb.color[0] = color0.data();
    sb.color[1] = two ? color1.data() : nullptr;
    sb.depth = depth.data();
    sb.band_rows = rows;
  }
};

// Records the protocol, and assembles the frame from the shipped bands either at once (a
// synchronous sink) or only when wait() is called (a DMA transfer that reads the buffer while
// the next band is drawn: a buffer reused too early shows as wrong pixels).
class RecordingSink : public BandSink {
 public:
  enum class Mode { kCopyOnShip, kCopyOnWait };
  explicit RecordingSink(Mode mode = Mode::kCopyOnShip) : frame(kW * kH * 2, 0), mode_(mode) {}

  Status ship(const Band& band) override {
    events += "s" + std::to_string(band.index) + " ";
    bands.push_back(band);
    ++ships;
    if (ships == fail_ship_at) return Status::kSinkFailed;
    CHECK(!in_flight_);
    in_flight_ = true;
    pending_ = band;
    if (mode_ == Mode::kCopyOnShip) copy(band);
    return Status::kOk;
  }
  Status wait() override {
    events += "w ";
    ++waits;
    if (waits == fail_wait_at) return Status::kSinkFailed;
    if (in_flight_ && mode_ == Mode::kCopyOnWait) copy(pending_);
    in_flight_ = false;
    return Status::kOk;
  }
  bool in_flight() const { return in_flight_; }

  std::string events;
  std::vector<Band> bands;
  std::vector<uint8_t> frame;  // the bytes shipped, at their place in the frame
  int ships = 0, waits = 0;
  int fail_ship_at = -1, fail_wait_at = -1;

 private:
  void copy(const Band& b) { std::memcpy(frame.data() + static_cast<size_t>(b.y) * kW * 2, b.bytes(), b.size_bytes()); }
  Mode mode_;
  bool in_flight_ = false;
  Band pending_;
};

std::vector<uint8_t> native_bytes(const std::vector<uint16_t>& px) {
  std::vector<uint8_t> b(px.size() * 2);
  std::memcpy(b.data(), px.data(), b.size());
  return b;
}
std::vector<uint8_t> big_endian_bytes(const std::vector<uint16_t>& px) {
  std::vector<uint8_t> b;
  for (const uint16_t p : px) {
    b.push_back(static_cast<uint8_t>(p >> 8));
    b.push_back(static_cast<uint8_t>(p & 0xFF));
  }
  return b;
}

std::string expected_events(int bands) {
  std::string e;
  for (int k = 0; k < bands; ++k) e += "s" + std::to_string(k) + " w ";
  return e;
}

StreamFrame frame_format(PixelOrder order = PixelOrder::kNative) {
  StreamFrame f;
  f.width = kW;
  f.height = kH;
  f.clear_color = kClear;
  f.order = order;
  return f;
}

}  // namespace

TEST_CASE("store_big_endian: every RGB565 value becomes its high byte then its low byte") {
  std::vector<uint16_t> px(65536);
  for (uint32_t v = 0; v < 65536; ++v) px[v] = static_cast<uint16_t>(v);
  store_big_endian(px.data(), static_cast<uint32_t>(px.size()));
  const auto* bytes = reinterpret_cast<const uint8_t*>(px.data());
  for (uint32_t v = 0; v < 65536; ++v) {
    REQUIRE(bytes[2 * v] == (v >> 8));
    REQUIRE(bytes[2 * v + 1] == (v & 0xFF));
  }
  // On this (little-endian) host it is a swap, so applying it twice restores every value.
  store_big_endian(px.data(), static_cast<uint32_t>(px.size()));
  for (uint32_t v = 0; v < 65536; ++v) REQUIRE(px[v] == v);
  store_big_endian(nullptr, 0);  // count 0 touches nothing
}

TEST_CASE("stream_frame: bands equal the full frame for every band height, with one or two buffers") {
  for (const ShadingMode mode : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong}) {
    Scene scene(mode);
    DrawStats full_stats;
    const std::vector<uint8_t> expected = native_bytes(scene.full_frame(&full_stats));
    for (const int32_t rows : {1, 2, 7, 16, 60, kH, kH + 5}) {
      for (const bool two : {true, false}) {
        CAPTURE(static_cast<int>(mode));
        CAPTURE(rows);
        CAPTURE(two);
        PreparedScene p(scene);
        Buffers buf(rows, two);
        RecordingSink sink;
        DrawStats stats;
        REQUIRE(stream_frame(frame_format(), p.prepared, 2, buf.sb, sink, &stats) == Status::kOk);
        CHECK(sink.frame == expected);
        const int32_t used = rows < kH ? rows : kH;
        const int bands = (kH + used - 1) / used;
        CHECK(sink.events == expected_events(bands));
        CHECK(stats.pixels_covered == full_stats.pixels_covered);
        CHECK(stats.triangles_in ==
              static_cast<uint32_t>(bands) * (scene.big.triangle_count + scene.small.triangle_count));
      }
    }
  }
}

TEST_CASE("stream_frame: a transfer still reading band k while band k+1 is drawn sees intact pixels") {
  Scene scene(ShadingMode::kGouraud);
  const std::vector<uint8_t> expected = native_bytes(scene.full_frame());
  for (const bool two : {true, false}) {
    CAPTURE(two);
    PreparedScene p(scene);
    Buffers buf(8, two);
    RecordingSink sink(RecordingSink::Mode::kCopyOnWait);
    REQUIRE(stream_frame(frame_format(), p.prepared, 2, buf.sb, sink) == Status::kOk);
    CHECK(sink.frame == expected);
    CHECK(!sink.in_flight());
    // Two buffers alternate; one buffer is reused for every band.
    for (size_t k = 0; k < sink.bands.size(); ++k)
      CHECK(sink.bands[k].pixels == (two && k % 2 == 1 ? buf.color1.data() : buf.color0.data()));
  }
}

TEST_CASE("stream_frame: bands arrive in order, contiguous, the last one short") {
  Scene scene(ShadingMode::kFlat);
  PreparedScene p(scene);
  Buffers buf(16, true);
  RecordingSink sink;
  REQUIRE(stream_frame(frame_format(), p.prepared, 2, buf.sb, sink) == Status::kOk);
  REQUIRE(sink.bands.size() == 4);  // 61 rows: 16 + 16 + 16 + 13
  int32_t y = 0;
  for (size_t k = 0; k < sink.bands.size(); ++k) {
    const Band& b = sink.bands[k];
    CHECK(b.index == k);
    CHECK(b.y == y);
    CHECK(b.width == kW);
    CHECK(b.rows == (k < 3 ? 16 : 13));
    CHECK(b.size_bytes() == static_cast<uint32_t>(kW * b.rows * 2));
    CHECK(b.last(kH) == (k == 3));
    CHECK(b.order == PixelOrder::kNative);
    y += b.rows;
  }
  CHECK(y == kH);
}

TEST_CASE("stream_frame: big-endian order ships each pixel high byte first") {
  Scene scene(ShadingMode::kPhong);
  const std::vector<uint16_t> full = scene.full_frame();
  PreparedScene p(scene);
  Buffers buf(5, true);
  RecordingSink sink(RecordingSink::Mode::kCopyOnWait);
  REQUIRE(stream_frame(frame_format(PixelOrder::kBigEndian), p.prepared, 2, buf.sb, sink) == Status::kOk);
  CHECK(sink.frame == big_endian_bytes(full));
  CHECK(sink.frame != native_bytes(full));
  for (const Band& b : sink.bands) CHECK(b.order == PixelOrder::kBigEndian);
}

TEST_CASE("stream_frame: no draws streams the clear colour") {
  Buffers buf(10, true);
  RecordingSink sink;
  REQUIRE(stream_frame(frame_format(), nullptr, 0, buf.sb, sink) == Status::kOk);
  CHECK(sink.frame == native_bytes(std::vector<uint16_t>(kW * kH, kClear)));
  CHECK(sink.events == expected_events(7));
}

TEST_CASE("stream_draws: one shared scratch, prepared per band, gives the same pixels") {
  for (const ShadingMode mode : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong}) {
    CAPTURE(static_cast<int>(mode));
    Scene scene(mode);
    const std::vector<uint8_t> expected = big_endian_bytes(scene.full_frame());
    std::vector<PreparedVertex> scratch(scene.big.vertex_count);  // the larger mesh only
    Prepared work;
    Buffers buf(9, true);
    RecordingSink sink(RecordingSink::Mode::kCopyOnWait);
    DrawStats stats;
    REQUIRE(stream_draws(frame_format(PixelOrder::kBigEndian), scene.calls, 2, scratch.data(),
                         static_cast<uint32_t>(scratch.size()), &work, buf.sb, sink, &stats) == Status::kOk);
    CHECK(sink.frame == expected);
    CHECK(sink.events == expected_events(7));
    CHECK(stats.triangles_in == 7u * (scene.big.triangle_count + scene.small.triangle_count));
  }
}

TEST_CASE("stream errors: bad buffers and frames are refused before any band is drawn or shipped") {
  Scene scene(ShadingMode::kGouraud);
  PreparedScene p(scene);
  auto refused = [&](StreamFrame f, StreamBuffers sb, Status want) {
    RecordingSink sink;
    CHECK(stream_frame(f, p.prepared, 2, sb, sink) == want);
    CHECK(sink.events.empty());
  };
  Buffers buf(8, true);
  StreamBuffers sb = buf.sb;
  sb.color[0] = nullptr;
  refused(frame_format(), sb, Status::kBadBuffer);
  sb = buf.sb;
  sb.depth = nullptr;
  refused(frame_format(), sb, Status::kBadBuffer);
  sb = buf.sb;
  sb.band_rows = 0;
  refused(frame_format(), sb, Status::kBadBuffer);
  StreamFrame f = frame_format();
  f.width = 0;
  refused(f, buf.sb, Status::kBadBuffer);
  f = frame_format();
  f.height = kMaxBufferDim + 1;
  refused(f, buf.sb, Status::kBadBuffer);
  // Draws prepared for another frame size: the first band's raster() refuses it.
  f = frame_format();
  f.height = kH - 1;
  refused(f, buf.sb, Status::kBufferMismatch);

  RecordingSink sink;
  CHECK(stream_frame(frame_format(), nullptr, 2, buf.sb, sink) == Status::kBadBuffer);
  std::vector<PreparedVertex> scratch(scene.big.vertex_count);
  CHECK(stream_draws(frame_format(), scene.calls, 2, scratch.data(), 10, nullptr, buf.sb, sink) == Status::kBadBuffer);
  Prepared work;
  CHECK(stream_draws(frame_format(), scene.calls, 2, scratch.data(), scene.small.vertex_count, &work, buf.sb, sink) ==
        Status::kScratchTooSmall);
  CHECK(sink.events.empty());
}

TEST_CASE("stream errors: a failing sink ends the frame with its status and nothing left in flight") {
  Scene scene(ShadingMode::kGouraud);
  PreparedScene p(scene);
  Buffers buf(8, true);
  {
    RecordingSink sink;
    sink.fail_ship_at = 3;  // the third band cannot be sent
    CHECK(stream_frame(frame_format(), p.prepared, 2, buf.sb, sink) == Status::kSinkFailed);
    CHECK(sink.events == "s0 w s1 w s2 ");
    CHECK(!sink.in_flight());
  }
  {
    RecordingSink sink;
    sink.fail_wait_at = 2;  // the second transfer fails
    CHECK(stream_frame(frame_format(), p.prepared, 2, buf.sb, sink) == Status::kSinkFailed);
    CHECK(sink.events == "s0 w s1 w ");
  }
  {
    // A draw prepared for another frame size after a good one: refused on the first band,
    // before anything is shipped.
    Prepared mixed[2] = {p.prepared[0], p.prepared[1]};
    std::vector<PreparedVertex> other(scene.small.vertex_count);
    REQUIRE(prepare(scene.calls[1], kW, kH + 3, other.data(), scene.small.vertex_count, &mixed[1]) == Status::kOk);
    StreamFrame f = frame_format();
    RecordingSink sink;
    CHECK(stream_frame(f, mixed, 2, buf.sb, sink) == Status::kBufferMismatch);
    CHECK(sink.events.empty());  // refused on the first band, before anything was shipped
  }
}

TEST_CASE("to_string: the sink status is named") {
  CHECK(std::string(to_string(Status::kSinkFailed)) == "the band sink could not send a band");
}
