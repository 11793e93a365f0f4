// SPDX-License-Identifier: MIT
// fixshade/color.hpp: rgb565() for every Q16.16 channel value from −2 to 2 against exact
// rounding, the saturation, and the renderer's own packing (its colour path and a flat draw of
// emission only); rgb565_from_rgb8() for all 2^24 inputs against the nearest level.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstdlib>

#include "fixshade/buffer.hpp"
#include "fixshade/camera.hpp"
#include "fixshade/color.hpp"
#include "fixshade/internal/raster.hpp"
#include "fixshade/render.hpp"
#include "fixshade/shapes.hpp"

using namespace fixshade;

static_assert(rgb565({Q16_16::one(), Q16_16::one(), Q16_16::one()}) == 0xFFFF);
static_assert(rgb565({Q16_16::zero(), Q16_16::zero(), Q16_16::zero()}) == 0x0000);
static_assert(rgb565(rgb_ratio(1, 0, 0, 1)) == 0xF800 && rgb565(rgb_ratio(0, 1, 0, 1)) == 0x07E0);
static_assert(rgb565_from_rgb8(255, 255, 255) == 0xFFFF && rgb565_from_rgb8(0, 255, 0) == 0x07E0);

namespace {

// The nearest level n of k to raw/65536 clamped to [0, 1], ties up, in exact integers:
// the n with 2·|k·raw − n·65536| ≤ 65536, the larger on a tie.
uint32_t nearest_level(int64_t raw, int64_t k) {
  const int64_t c = raw < 0 ? 0 : raw > 65536 ? 65536 : raw;
  for (int64_t n = k; n >= 0; --n)
    if (2 * std::llabs(k * c - n * 65536) <= 65536) return static_cast<uint32_t>(n);
  return 0xFFFFFFFFu;
}

}  // namespace

TEST_CASE("color: rgb565(Rgb) rounds each channel to nearest (ties up) and saturates, every raw value in [−2, 2]") {
  int bad = 0;
  for (int32_t raw = -131072; raw <= 131072; ++raw) {
    const Q16_16 v = Q16_16::from_raw(raw), z = Q16_16::zero();
    bad += rgb565({v, z, z}) != nearest_level(raw, 31) << 11;
    bad += rgb565({z, v, z}) != nearest_level(raw, 63) << 5;
    bad += rgb565({z, z, v}) != nearest_level(raw, 31);
  }
  CHECK(bad == 0);
  const Q16_16 lo = Q16_16::min(), hi = Q16_16::max();
  CHECK(rgb565({lo, lo, lo}) == 0);
  CHECK(rgb565({hi, hi, hi}) == 0xFFFF);
  CHECK(rgb565({hi, lo, hi}) == 0xF81F);
}

TEST_CASE("color: rgb565(Rgb) is the renderer's packing of a colour in [0, 1]") {
  int bad = 0;
  for (int32_t raw = 0; raw <= 65536; ++raw) {
    const Q16_16 v = Q16_16::from_raw(raw), w = Q16_16::from_raw(65536 - raw), h = Q16_16::from_raw(raw / 2);
    const Rgb c{v, w, h};
    bad += rgb565(c) != internal::pack565(internal::to_units(c));
  }
  CHECK(bad == 0);
}

TEST_CASE("color: a flat draw of emission only writes rgb565(emission)") {
  // A cube in front of the camera, lit by its emission alone: every covered pixel is that colour.
  constexpr CubeShape kCube{Q16_16::one()};
  constexpr ShapeCounts kCounts = shape_counts(kCube);
  static constexpr auto kData = make_shape_data<kCounts.vertices, kCounts.indices>(kCube);
  static_assert(kData.status == Status::kOk);
  static ColorBuffer<32, 32> color;
  static DepthBuffer<32, 32> depth;
  static PreparedVertex scratch[kCounts.vertices];
  Camera camera;
  REQUIRE(look_at(raw3(98304, 65536, 131072), raw3(0, 0, 0), raw3(0, 1 << 16, 0), &camera.view) == Status::kOk);
  REQUIRE(perspective(Angle::degrees(60), 32, 32, Q16_16::from_ratio(1, 10), Q16_16::from_int(20),
                      &camera.projection) == Status::kOk);
  const Rgb emissions[] = {rgb_ratio(1, 1, 1, 3),
                           rgb_ratio(85, 55, 25, 100),
                           rgb_ratio(1, 0, 1, 2),
                           {Q16_16::from_raw(2047), Q16_16::from_raw(1040), Q16_16::from_raw(65535)}};
  for (const Rgb& e : emissions) {
    Material m{};
    m.emission = e;
    const Mesh mesh = kData.mesh(m);
    DrawCall call;
    call.mesh = &mesh;
    call.camera = &camera;
    call.options.shading = ShadingMode::kFlat;
    const Target target{color.view(), depth.view(), 32, 32, 0};
    target.color.fill(0x1234);
    target.depth.fill(kDepthClear);
    DrawStats stats;
    REQUIRE(draw(call, target, scratch, kCounts.vertices, &stats) == Status::kOk);
    CHECK(stats.pixels_covered > 100);
    int other = 0, drawn = 0;
    for (uint16_t p : color.pixels) {
      if (p == 0x1234) continue;
      ++drawn;
      other += p != rgb565(e);
    }
    CHECK(drawn == static_cast<int>(stats.pixels_covered));
    CHECK(other == 0);
  }
}

TEST_CASE("color: rgb565_from_rgb8 gives the nearest level of each channel, never a tie, all 2^24 inputs") {
  // Each channel independently: the nearest level n of k to v/255 (strictly: 2·|k·v − 255·n| < 255).
  auto nearest = [](int v, int k) {
    for (int n = 0; n <= k; ++n)
      if (2 * std::abs(k * v - 255 * n) < 255) return n;
    return -1;
  };
  int lut5[256], lut6[256];
  for (int v = 0; v < 256; ++v) lut5[v] = nearest(v, 31), lut6[v] = nearest(v, 63);
  for (int v = 0; v < 256; ++v) REQUIRE((lut5[v] >= 0 && lut6[v] >= 0));
  uint64_t bad = 0;
  for (int r = 0; r < 256; ++r)
    for (int g = 0; g < 256; ++g)
      for (int b = 0; b < 256; ++b) {
        const uint16_t want = static_cast<uint16_t>((lut5[r] << 11) | (lut6[g] << 5) | lut5[b]);
        bad += rgb565_from_rgb8(static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b)) != want;
      }
  CHECK(bad == 0);
}
