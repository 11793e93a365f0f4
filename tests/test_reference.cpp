// SPDX-License-Identifier: MIT
// The double reference's own rasteriser: the top-left rule on hand-made cases, exact
// barycentrics, and the 565 quantisation with and without dither.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "reference.hpp"

using fixshade::host::bayer4;
using fixshade::host::covers_exact;
using fixshade::host::quantize_channel;
using fixshade::host::quantize_channel_dither;
using fixshade::host::rasterize_exact;

namespace {

constexpr int kW = 16, kH = 16;

// Adds the coverage of triangle (x, y) (subpixels) to counts[kW·kH].
void accumulate(std::vector<int>& counts, std::initializer_list<int64_t> xy) {
  const int64_t* p = xy.begin();
  const int64_t x[3] = {p[0], p[2], p[4]}, y[3] = {p[1], p[3], p[5]};
  rasterize_exact(x, y, kW, kH, [&](int px, int py, const double*) { ++counts[static_cast<size_t>(py * kW + px)]; });
}

constexpr int64_t kS = fixshade::scanline::kSubpixel, kHalf = fixshade::scanline::kHalf;
int64_t sub(int px) {
  return kS * px + kHalf;
}  // pixel centre in subpixels

}  // namespace

TEST_CASE("reference raster: a square split along a diagonal through pixel centres covers each pixel once") {
  // Square [0.5, 8.5)² in pixels: its corners and its diagonal lie on pixel centres.
  std::vector<int> c(kW * kH, 0);
  accumulate(c, {sub(0), sub(0), sub(8), sub(0), sub(8), sub(8)});
  accumulate(c, {sub(0), sub(0), sub(8), sub(8), sub(0), sub(8)});
  for (int py = 0; py < kH; ++py)
    for (int px = 0; px < kW; ++px) {
      // Left and top edges (x = 0.5, y = 0.5) are in, right and bottom (8.5) out.
      const int want = (px < 8 && py < 8) ? 1 : 0;
      CHECK_MESSAGE(c[static_cast<size_t>(py * kW + px)] == want, "pixel " << px << "," << py);
    }
}

TEST_CASE("reference raster: the same split in the other winding gives the same coverage") {
  std::vector<int> a(kW * kH, 0), b(kW * kH, 0);
  accumulate(a, {sub(0), sub(0), sub(8), sub(0), sub(8), sub(8)});
  accumulate(a, {sub(0), sub(0), sub(8), sub(8), sub(0), sub(8)});
  accumulate(b, {sub(0), sub(0), sub(8), sub(8), sub(8), sub(0)});
  accumulate(b, {sub(0), sub(0), sub(0), sub(8), sub(8), sub(8)});
  CHECK(a == b);
}

TEST_CASE("reference raster: a fan around a vertex on a pixel centre covers every pixel exactly once") {
  // Eight triangles around (sub(6), sub(6)) tiling the square with corners on pixel centres
  // (1,1)–(11,11); the centre pixel (6,6) and the spokes through pixel centres are shared.
  const int64_t cx = sub(6), cy = sub(6);
  const int64_t ring[8][2] = {{sub(1), sub(1)},   {sub(6), sub(1)},  {sub(11), sub(1)}, {sub(11), sub(6)},
                              {sub(11), sub(11)}, {sub(6), sub(11)}, {sub(1), sub(11)}, {sub(1), sub(6)}};
  std::vector<int> c(kW * kH, 0);
  for (int i = 0; i < 8; ++i) {
    const int j = (i + 1) % 8;
    accumulate(c, {cx, cy, ring[i][0], ring[i][1], ring[j][0], ring[j][1]});
  }
  for (int py = 0; py < kH; ++py)
    for (int px = 0; px < kW; ++px) {
      const int want = (px >= 1 && px < 11 && py >= 1 && py < 11) ? 1 : 0;
      CHECK_MESSAGE(c[static_cast<size_t>(py * kW + px)] == want, "pixel " << px << "," << py);
    }
}

TEST_CASE("reference raster: off-centre shared edges at odd slopes leave no hole and no double hit") {
  // A 2×2 grid of quads with an interior vertex off the subpixel-centre lattice, each quad
  // split along the diagonal from its corner nearest the origin.
  const int64_t gx[3] = {3, 77, 203}, gy[3] = {5, 101, 250};
  int64_t vx[3][3], vy[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      vx[i][j] = gx[j] + (i == 1 && j == 1 ? 13 : 0);
      vy[i][j] = gy[i] + (i == 1 && j == 1 ? -7 : 0);
    }
  std::vector<int> c(kW * kH, 0);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      accumulate(c, {vx[i][j], vy[i][j], vx[i][j + 1], vy[i][j + 1], vx[i + 1][j + 1], vy[i + 1][j + 1]});
      accumulate(c, {vx[i][j], vy[i][j], vx[i + 1][j + 1], vy[i + 1][j + 1], vx[i + 1][j], vy[i + 1][j]});
    }
  // The union is the quadrilateral of the outer corners (axis-aligned here): a rectangle.
  for (int py = 0; py < kH; ++py)
    for (int px = 0; px < kW; ++px) {
      const int64_t x = sub(px), y = sub(py);
      const int want = (x >= 3 && x < 203 && y >= 5 && y < 250) ? 1 : 0;
      CHECK_MESSAGE(c[static_cast<size_t>(py * kW + px)] == want, "pixel " << px << "," << py);
    }
}

TEST_CASE("reference raster: centres on a right or bottom edge are excluded, on a top or left edge included") {
  const int64_t x[3] = {sub(2), sub(5), sub(2)}, y[3] = {sub(2), sub(2), sub(5)};
  CHECK(covers_exact(x, y, sub(2), sub(2)));        // top-left vertex
  CHECK(covers_exact(x, y, sub(4), sub(2)));        // on the top edge
  CHECK(covers_exact(x, y, sub(2), sub(4)));        // on the left edge
  CHECK_FALSE(covers_exact(x, y, sub(5), sub(2)));  // top-right vertex: on the hypotenuse
  CHECK_FALSE(covers_exact(x, y, sub(2), sub(5)));  // bottom vertex
  CHECK_FALSE(covers_exact(x, y, sub(3), sub(4)));  // on the hypotenuse (right edge)
  CHECK(covers_exact(x, y, sub(3), sub(3)));        // strictly inside
}

TEST_CASE("reference raster: zero-area triangles cover nothing") {
  const int64_t x[3] = {sub(1), sub(4), sub(7)}, y[3] = {sub(1), sub(4), sub(7)};
  int n = 0;
  rasterize_exact(x, y, kW, kH, [&](int, int, const double*) { ++n; });
  CHECK(n == 0);
  CHECK_FALSE(covers_exact(x, y, sub(4), sub(4)));
}

TEST_CASE("reference raster: rasterize_exact agrees with covers_exact and its weights reproduce the centre") {
  const int64_t x[3] = {-37 * kS / 16, 250 * kS / 16, 91 * kS / 16},
                y[3] = {12 * kS / 16, 60 * kS / 16, 270 * kS / 16};  // partly off-frame
  const double xd[3] = {double(x[0]), double(x[1]), double(x[2])}, yd[3] = {double(y[0]), double(y[1]), double(y[2])};
  std::vector<int> c(kW * kH, 0);
  rasterize_exact(x, y, kW, kH, [&](int px, int py, const double* l) {
    ++c[static_cast<size_t>(py * kW + px)];
    CHECK(l[0] >= 0);
    CHECK(l[1] >= 0);
    CHECK(l[2] >= 0);
    CHECK(std::fabs(l[0] + l[1] + l[2] - 1) < 1e-12);
    CHECK(std::fabs(l[0] * xd[0] + l[1] * xd[1] + l[2] * xd[2] - (double(kS) * px + double(kHalf))) < 1e-9);
    CHECK(std::fabs(l[0] * yd[0] + l[1] * yd[1] + l[2] * yd[2] - (double(kS) * py + double(kHalf))) < 1e-9);
  });
  for (int py = 0; py < kH; ++py)
    for (int px = 0; px < kW; ++px)
      CHECK(c[static_cast<size_t>(py * kW + px)] == (covers_exact(x, y, sub(px), sub(py)) ? 1 : 0));
}

TEST_CASE("reference 565: round to nearest, clamped, and the dither thresholds of the Bayer matrix") {
  CHECK(quantize_channel(0.0, 31) == 0);
  CHECK(quantize_channel(1.0, 31) == 31);
  CHECK(quantize_channel(1.5, 63) == 63);
  CHECK(quantize_channel(-0.2, 63) == 0);
  CHECK(quantize_channel(0.5 / 31 - 1e-9, 31) == 0);
  CHECK(quantize_channel(0.5 / 31 + 1e-9, 31) == 1);
  CHECK(quantize_channel(10.49 / 63, 63) == 10);
  // Dither: threshold (b + ½)/16; the mean over the 16 cells of a flat 10.25 LSB is 10.25.
  double sum = 0;
  for (int py = 0; py < 4; ++py)
    for (int px = 0; px < 4; ++px) sum += quantize_channel_dither(10.25 / 31, 31, bayer4(px, py));
  CHECK(sum / 16 == doctest::Approx(10.25));
  CHECK(quantize_channel_dither(1.0, 31, 15) == 31);  // never above full scale
  CHECK(bayer4(0, 0) == 0);
  CHECK(bayer4(1, 0) == 8);
  CHECK(bayer4(0, 1) == 12);
  CHECK(bayer4(7, 7) == 5);
}
