// SPDX-License-Identifier: MIT
// Error metrics: arithmetic on hand-made frames.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "image.hpp"
#include "metrics.hpp"

using namespace fixshade::host;

TEST_CASE("metrics: identical frames have zero error and infinite PSNR") {
  std::vector<uint16_t> a(12, pack565(3, 40, 17));
  const ImageError e = compare_rgb565(a.data(), a.data(), nullptr, 4, 3);
  CHECK(e.pixels == 12);
  CHECK(e.pixels_compared == 12);
  CHECK(e.max_abs == 0);
  CHECK(e.share_over1 == 0);
  CHECK(std::isinf(e.psnr_native_db));
  CHECK(std::isinf(e.channel[1].psnr_8bit_db));
}

TEST_CASE("metrics: per-channel max, mean, shares, RMSE and PSNR of a known difference") {
  // 4 pixels; red differs by 0, 1, 2, 3 LSB; green by 1 everywhere; blue equal.
  std::vector<uint16_t> f = {pack565(10, 20, 5), pack565(11, 21, 5), pack565(12, 21, 5), pack565(13, 19, 5)};
  std::vector<uint16_t> r(4, pack565(10, 20, 5));
  const ImageError e = compare_rgb565(f.data(), r.data(), nullptr, 2, 2);
  CHECK(e.channel[0].max_abs == 3);
  CHECK(e.channel[0].mean_abs == doctest::Approx(1.5));
  CHECK(e.channel[0].share_over1 == doctest::Approx(0.5));
  CHECK(e.channel[0].share_eq1 == doctest::Approx(0.25));
  CHECK(e.channel[0].rmse == doctest::Approx(std::sqrt(14.0 / 4)));
  CHECK(e.channel[0].psnr_native_db == doctest::Approx(10 * std::log10(31.0 * 31.0 / 3.5)));
  CHECK(e.channel[1].max_abs == 1);
  CHECK(e.channel[1].share_over1 == 0);
  CHECK(e.channel[1].share_eq1 == doctest::Approx(0.75));
  CHECK(e.channel[1].psnr_native_db == doctest::Approx(10 * std::log10(63.0 * 63.0 / 0.75)));
  CHECK(e.channel[2].max_abs == 0);
  CHECK(e.max_abs == 3);
  CHECK(e.share_over1 == doctest::Approx(0.5));  // pixels 2 and 3 (red)
  CHECK(e.share_eq1 == doctest::Approx(0.25));   // pixel 1 only (pixel 0 is exact)
}

TEST_CASE("metrics: 8-bit PSNR uses the bit-replication expansion") {
  CHECK(expand5(0) == 0);
  CHECK(expand5(31) == 255);
  CHECK(expand6(63) == 255);
  CHECK(expand5(16) == 132);
  CHECK(expand6(32) == 130);
  for (unsigned v = 0; v < 32; ++v) CHECK(std::abs(expand5(v) - v * 255.0 / 31) <= 4.2);
  std::vector<uint16_t> f = {pack565(16, 0, 0)}, r = {pack565(15, 0, 0)};
  const ImageError e = compare_rgb565(f.data(), r.data(), nullptr, 1, 1);
  const double d8 = expand5(16) - expand5(15);
  CHECK(e.channel[0].psnr_8bit_db == doctest::Approx(10 * std::log10(255.0 * 255.0 / (d8 * d8))));
  CHECK(e.psnr_8bit_db == doctest::Approx(10 * std::log10(255.0 * 255.0 / (d8 * d8 / 3))));
}

TEST_CASE("metrics: the mask limits the compared pixels and exact values give the error against the real colour") {
  std::vector<uint16_t> f = {pack565(10, 0, 0), pack565(31, 0, 0)}, r = {pack565(10, 0, 0), pack565(0, 0, 0)};
  std::vector<uint8_t> mask = {1, 0};
  const double exact[6] = {10.4 / 31, 0, 0, 0, 0, 0};
  const ImageError e = compare_rgb565(f.data(), r.data(), mask.data(), 2, 1, exact);
  CHECK(e.pixels_compared == 1);
  CHECK(e.max_abs == 0);
  CHECK(e.channel[0].max_vs_exact == doctest::Approx(0.4));
  CHECK(e.channel[0].mean_vs_exact == doctest::Approx(0.4));
}

TEST_CASE("metrics: mask and count mismatches, overdraw counts") {
  const uint8_t a[5] = {0, 1, 2, 0, 3}, b[5] = {0, 2, 0, 1, 3};
  CHECK(mask_mismatches(a, b, 5) == 2);
  CHECK(count_mismatches(a, b, 5) == 3);
  CHECK(count_over_one(a, 5) == 2);
}

TEST_CASE("metrics: the heatmap marks coverage mismatches magenta and errors by the ramp") {
  std::vector<uint16_t> f = {pack565(1, 0, 0), pack565(5, 0, 0), pack565(0, 0, 0)};
  std::vector<uint16_t> r = {pack565(0, 0, 0), pack565(5, 0, 0), pack565(0, 0, 0)};
  const uint8_t mm[3] = {0, 0, 1};
  const Image8 img = diff_heatmap(f.data(), r.data(), mm, 3, 1);
  CHECK(img.get(0, 0).b == heat_colour(1).b);
  CHECK(img.get(1, 0).r == expand5(5) / 4);
  CHECK(img.get(2, 0).r == 255);
  CHECK(img.get(2, 0).g == 0);
  CHECK(img.get(2, 0).b == 255);
}
