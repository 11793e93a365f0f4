// SPDX-License-Identifier: MIT
// host_sim/metrics.hpp — error metrics between the fixed pipeline's frame and the reference's.
//
// Errors are in native RGB565 LSBs per channel (R and B: 1/31, G: 1/63 of full scale) and,
// for PSNR, also after expanding both images to 8 bits by bit replication (image.hpp).
// Statistics are over the compared pixels: those written by either renderer (background
// pixels both leave untouched would only dilute the means); see docs/report-format.md.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "image.hpp"

namespace fixshade::host {

struct ChannelError {
  int max_abs = 0;         // max |fixed − ref| in native LSBs
  double mean_abs = 0;     // mean |fixed − ref|, native LSBs
  double share_over1 = 0;  // share of compared pixels with |fixed − ref| > 1 LSB
  double share_eq1 = 0;    // share with exactly 1 LSB
  double rmse = 0;         // native LSBs
  double psnr_native_db = std::numeric_limits<double>::infinity();  // MAX = 31 or 63
  double psnr_8bit_db = std::numeric_limits<double>::infinity();    // MAX = 255, bit replication
  // Against the exact (unrounded, undithered) reference value v·MAX: max and mean of
  // |fixed − v·MAX| in LSBs. A correctly rounded undithered result has max ≤ 0.5.
  double max_vs_exact = 0;
  double mean_vs_exact = 0;
};

struct ImageError {
  int64_t pixels = 0;                     // frame pixels
  int64_t pixels_compared = 0;            // written by either renderer
  std::array<ChannelError, 3> channel{};  // r, g, b
  int max_abs = 0;                        // max over channels, native LSBs
  double share_over1 = 0;                 // share of compared pixels with any channel > 1 LSB off
  double share_eq1 = 0;                   // share whose worst channel is exactly 1 LSB off
  double psnr_native_db = std::numeric_limits<double>::infinity();  // mean of MSE/MAX² over channels
  double psnr_8bit_db = std::numeric_limits<double>::infinity();
};

// Compares two RGB565 frames of w × h pixels (stride w) over the pixels where mask != 0
// (mask null: every pixel). exact (optional, 3 doubles per pixel in [0, 1]) adds the
// max/mean_vs_exact figures.
ImageError compare_rgb565(const uint16_t* fixed, const uint16_t* ref, const uint8_t* mask, int w, int h,
                          const double* exact = nullptr);

// PSNR in dB for a mean squared error mse and peak value max_value; +inf when mse == 0.
double psnr_db(double mse, double max_value);

// Number of positions where (a[i] != 0) != (b[i] != 0).
int64_t mask_mismatches(const uint8_t* a, const uint8_t* b, size_t n);
// Number of positions where a[i] != b[i].
int64_t count_mismatches(const uint8_t* a, const uint8_t* b, size_t n);
// Number of entries > 1.
int64_t count_over_one(const uint8_t* counts, size_t n);

// Heatmap colour for a per-pixel error of e native LSBs (the worst channel):
// 0 black-ish (the reference dimmed shows through), 1 blue, 2 cyan, 3 green, 4–7 yellow,
// ≥ 8 red. Coverage mismatches are magenta.
Rgb8 heat_colour(int e);
inline constexpr Rgb8 kMismatchColour{255, 0, 255};

// Diff image: each pixel the heat colour of its worst-channel error; where the error is 0
// the reference pixel at 25 % brightness (for orientation); where mismatch[i] != 0, magenta.
Image8 diff_heatmap(const uint16_t* fixed, const uint16_t* ref, const uint8_t* mismatch, int w, int h);

// Overdraw image from per-pixel counts: 0 black, 1 grey, 2 yellow, ≥ 3 red.
Image8 overdraw_image(const uint8_t* counts, int w, int h);

}  // namespace fixshade::host
