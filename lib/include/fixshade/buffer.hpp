// SPDX-License-Identifier: MIT
// fixshade/buffer.hpp — non-owning views over caller memory, and owning wrappers.
//
// A view borrows a pointer, a width, a height and a stride (in pixels, ≥ width). Rows are
// top to bottom; pixel (x, y) is data[y·stride + x]. Hot code takes views, so it is compiled
// once for every buffer size. Owning wrappers (ColorBuffer<W,H>, DepthBuffer<W,H>) add
// fixed storage and hand out views; they never allocate. The library writes only inside the
// views it is given; that a view's pointer, width, height and stride describe memory the
// caller owns is the caller's promise, which no view can check.
//
// RGB565: bits 15..11 red, 10..5 green, 4..0 blue (the order of most SPI displays), in the
// CPU's byte order; stream.hpp writes big-endian bytes for panels fed 8 bits at a time. Depth: uint16, 0 nearest, 65535
// farthest; clear to 65535.
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include <cstdint>

#include "fixshade/config.hpp"
#include "fixshade/status.hpp"

namespace fixshade {

template <typename Pixel>
struct View {
  Pixel* data = nullptr;
  int32_t width = 0;
  int32_t height = 0;
  int32_t stride = 0;  // pixels between the starts of two rows

  constexpr Pixel* row(int32_t y) const { return data + static_cast<intptr_t>(y) * stride; }
  // kOk when the view can be drawn into: non-null, 1 ≤ width, height ≤ kMaxBufferDim,
  // stride ≥ width.
  [[nodiscard]] constexpr Status validate() const {
    if (data == nullptr || width < 1 || height < 1 || width > kMaxBufferDim || height > kMaxBufferDim || stride < width)
      return Status::kBadBuffer;
    return Status::kOk;
  }
  // Fill every pixel of the view (not the stride padding) with v.
  void fill(Pixel v) const {
    for (int32_t y = 0; y < height; ++y) {
      Pixel* r = row(y);
      for (int32_t x = 0; x < width; ++x) r[x] = v;
    }
  }
};

using ColorView = View<uint16_t>;  // RGB565
using DepthView = View<uint16_t>;  // 16-bit depth

inline constexpr uint16_t kDepthClear = 0xFFFF;

template <int32_t W, int32_t H>
struct ColorBuffer {
  static_assert(W >= 1 && H >= 1 && W <= kMaxBufferDim && H <= kMaxBufferDim);
  uint16_t pixels[W * H];
  ColorView view() { return {pixels, W, H, W}; }
};

template <int32_t W, int32_t H>
struct DepthBuffer {
  static_assert(W >= 1 && H >= 1 && W <= kMaxBufferDim && H <= kMaxBufferDim);
  uint16_t depth[W * H];
  DepthView view() { return {depth, W, H, W}; }
};

// Where a draw lands: a colour view and a depth view of the same size, holding rows
// [band_y, band_y + height) of a frame of frame_width × frame_height pixels. A full-frame
// render uses band_y = 0 and the frame's size; banded rendering (render.hpp) moves band_y.
struct Target {
  ColorView color;
  DepthView depth;
  int32_t frame_width = 0;
  int32_t frame_height = 0;
  int32_t band_y = 0;

  // kOk when both views are valid, equal in size, as wide as the frame, and the band lies
  // inside the frame: 0 ≤ band_y ≤ frame_height − height, for every int32 band_y (the
  // heights are checked first, so the difference cannot overflow).
  [[nodiscard]] constexpr Status validate() const {
    if (color.validate() != Status::kOk || depth.validate() != Status::kOk) return Status::kBadBuffer;
    if (color.width != depth.width || color.height != depth.height) return Status::kBufferMismatch;
    if (frame_width != color.width || frame_height < 1 || frame_height > kMaxBufferDim || band_y < 0 ||
        band_y > frame_height - color.height)
      return Status::kBufferMismatch;
    return Status::kOk;
  }
};

}  // namespace fixshade
