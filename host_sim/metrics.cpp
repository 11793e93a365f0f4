// SPDX-License-Identifier: MIT
// host_sim/metrics.cpp — see metrics.hpp.
#include "metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace fixshade::host {

double psnr_db(double mse, double max_value) {
  if (mse <= 0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(max_value * max_value / mse);
}

ImageError compare_rgb565(const uint16_t* fixed, const uint16_t* ref, const uint8_t* mask, int w, int h,
                          const double* exact) {
  ImageError out;
  out.pixels = int64_t{w} * h;
  const int maxv[3] = {31, 63, 31};
  int64_t sum_abs[3] = {}, sum_sq[3] = {}, over1[3] = {}, eq1[3] = {};
  double sum_sq8[3] = {}, sum_exact[3] = {};
  int64_t any_over1 = 0, worst_eq1 = 0;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  for (size_t i = 0; i < n; ++i) {
    if (mask != nullptr && mask[i] == 0) continue;
    ++out.pixels_compared;
    const uint16_t f = fixed[i], r = ref[i];
    const int fv[3] = {static_cast<int>(r5_of(f)), static_cast<int>(g6_of(f)), static_cast<int>(b5_of(f))};
    const int rv[3] = {static_cast<int>(r5_of(r)), static_cast<int>(g6_of(r)), static_cast<int>(b5_of(r))};
    const Rgb8 f8 = rgb565_to_rgb8(f), r8 = rgb565_to_rgb8(r);
    const int d8[3] = {f8.r - r8.r, f8.g - r8.g, f8.b - r8.b};
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int e = std::abs(fv[c] - rv[c]);
      worst = std::max(worst, e);
      ChannelError& ce = out.channel[static_cast<size_t>(c)];
      ce.max_abs = std::max(ce.max_abs, e);
      sum_abs[c] += e;
      sum_sq[c] += int64_t{e} * e;
      if (e > 1) ++over1[c];
      if (e == 1) ++eq1[c];
      sum_sq8[c] += double(d8[c]) * d8[c];
      if (exact != nullptr) {
        const double ee = std::fabs(fv[c] - exact[3 * i + static_cast<size_t>(c)] * maxv[c]);
        ce.max_vs_exact = std::max(ce.max_vs_exact, ee);
        sum_exact[c] += ee;
      }
    }
    out.max_abs = std::max(out.max_abs, worst);
    if (worst > 1) ++any_over1;
    if (worst == 1) ++worst_eq1;
  }
  if (out.pixels_compared == 0) return out;
  const double np = static_cast<double>(out.pixels_compared);
  double norm_mse = 0, mse8 = 0;
  for (int c = 0; c < 3; ++c) {
    ChannelError& ce = out.channel[static_cast<size_t>(c)];
    ce.mean_abs = static_cast<double>(sum_abs[c]) / np;
    ce.share_over1 = static_cast<double>(over1[c]) / np;
    ce.share_eq1 = static_cast<double>(eq1[c]) / np;
    const double mse = static_cast<double>(sum_sq[c]) / np;
    ce.rmse = std::sqrt(mse);
    ce.psnr_native_db = psnr_db(mse, maxv[c]);
    ce.psnr_8bit_db = psnr_db(sum_sq8[c] / np, 255.0);
    ce.mean_vs_exact = sum_exact[c] / np;
    norm_mse += mse / (double(maxv[c]) * maxv[c]) / 3.0;
    mse8 += sum_sq8[c] / np / 3.0;
  }
  out.share_over1 = static_cast<double>(any_over1) / np;
  out.share_eq1 = static_cast<double>(worst_eq1) / np;
  out.psnr_native_db = psnr_db(norm_mse, 1.0);
  out.psnr_8bit_db = psnr_db(mse8, 255.0);
  return out;
}

int64_t mask_mismatches(const uint8_t* a, const uint8_t* b, size_t n) {
  int64_t k = 0;
  for (size_t i = 0; i < n; ++i) k += ((a[i] != 0) != (b[i] != 0)) ? 1 : 0;
  return k;
}

int64_t count_mismatches(const uint8_t* a, const uint8_t* b, size_t n) {
  int64_t k = 0;
  for (size_t i = 0; i < n; ++i) k += (a[i] != b[i]) ? 1 : 0;
  return k;
}

int64_t count_over_one(const uint8_t* counts, size_t n) {
  int64_t k = 0;
  for (size_t i = 0; i < n; ++i) k += counts[i] > 1 ? 1 : 0;
  return k;
}

Rgb8 heat_colour(int e) {
  if (e <= 0) return {0, 0, 0};
  if (e == 1) return {40, 80, 255};
  if (e == 2) return {0, 220, 220};
  if (e == 3) return {0, 200, 0};
  if (e < 8) return {255, 230, 0};
  return {255, 0, 0};
}

Image8 diff_heatmap(const uint16_t* fixed, const uint16_t* ref, const uint8_t* mismatch, int w, int h) {
  Image8 img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
      if (mismatch != nullptr && mismatch[i] != 0) {
        img.set(x, y, kMismatchColour);
        continue;
      }
      const uint16_t f = fixed[i], r = ref[i];
      const int e = std::max({std::abs(int(r5_of(f)) - int(r5_of(r))), std::abs(int(g6_of(f)) - int(g6_of(r))),
                              std::abs(int(b5_of(f)) - int(b5_of(r)))});
      if (e == 0) {
        const Rgb8 c = rgb565_to_rgb8(r);
        img.set(x, y, {static_cast<uint8_t>(c.r / 4), static_cast<uint8_t>(c.g / 4), static_cast<uint8_t>(c.b / 4)});
      } else {
        img.set(x, y, heat_colour(e));
      }
    }
  return img;
}

Image8 overdraw_image(const uint8_t* counts, int w, int h) {
  Image8 img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const uint8_t c = counts[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)];
      img.set(x, y, c == 0 ? Rgb8{0, 0, 0} : c == 1 ? Rgb8{90, 90, 90} : c == 2 ? Rgb8{255, 220, 0} : Rgb8{255, 0, 0});
    }
  return img;
}

}  // namespace fixshade::host
