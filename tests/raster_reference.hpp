// SPDX-License-Identifier: MIT
// tests/raster_reference.hpp — the top-left rule written as exact 64-bit edge functions,
// independently of the scanline code, for tests to compare against pixel for pixel.
#pragma once

#include <cstdint>

#include "fixshade/internal/scanline.hpp"

namespace fixshade::testing {

// True when the centre of pixel (px, py) is covered by the triangle (subpixel vertices, any
// winding) under the top-left rule of raster.hpp.
inline bool covers(const int32_t x[3], const int32_t y[3], int32_t px, int32_t py) {
  int64_t X[3] = {x[0], x[1], x[2]}, Y[3] = {y[0], y[1], y[2]};
  const int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area == 0) return false;
  if (area < 0) {  // orient so that the interior has E ≥ 0 (see docs/conventions)
    int64_t t = X[1];
    X[1] = X[2];
    X[2] = t;
    t = Y[1];
    Y[1] = Y[2];
    Y[2] = t;
  }
  const int64_t cx = int64_t{px} * scanline::kSubpixel + scanline::kHalf;
  const int64_t cy = int64_t{py} * scanline::kSubpixel + scanline::kHalf;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const int64_t dx = X[j] - X[i], dy = Y[j] - Y[i];
    const int64_t e = dx * (cy - Y[i]) - dy * (cx - X[i]);
    if (e > 0) continue;
    if (e == 0 && (dy < 0 || (dy == 0 && dx > 0))) continue;
    return false;
  }
  return true;
}

}  // namespace fixshade::testing
