// SPDX-License-Identifier: MIT
// fixshade/stream.hpp — a frame streamed to a display band by band, through a ping-pong pair
// of colour bands: band k+1 is drawn into one buffer while a sink ships band k (SPI, DMA) from
// the other.
//
// A thin layer over render.hpp: for each band, top to bottom, the colour band is cleared to a
// colour and the depth band to kDepthClear, every draw is rasterised into it in order
// (raster(), or prepare() + raster()), the finished band is put in the wire's byte order, and
// handed to the sink. The bands are bit-identical to the rows of a full-frame render of the same
// draws (render.hpp: a triangle's setup never depends on the band).
//
// Memory: the caller's. Two colour bands and one depth band of width × band_rows pixels each
// (6 bytes per pixel of band; StreamStorage holds them), or one colour band (4 bytes per pixel)
// when RAM is tighter than the time the transfer takes. Nothing is allocated.
//
// Sink protocol (at most one band in flight, so a single SPI bus or DMA channel is enough):
//   for each band k:  [wait() if band k−1 is in the buffer band k is drawn into]
//                     draw band k;  [wait() if band k−1 is still in flight];  ship(band k)
//   after the last:   wait()
// ship() may start an asynchronous transfer and return at once; the band's pixels stay
// untouched until the following wait() returns. So with two buffers drawing band k overlaps
// the transfer of band k−1; with one buffer, stream waits before drawing. On every return
// (success or error) no shipped band is still in flight unless wait() itself failed.
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include <cstdint>

#include "fixshade/config.hpp"
#include "fixshade/render.hpp"
#include "fixshade/status.hpp"

namespace fixshade {

// Byte order of the pixels a sink receives.
enum class PixelOrder : uint8_t {
  kNative,     // uint16 RGB565 in the CPU's byte order (little-endian on Cortex-M): memory
               // framebuffers, parallel RGB / LTDC panels, 16-bit SPI frames
  kBigEndian,  // high byte first in memory: SPI panels (ST7789, ILI9341) fed 8-bit frames in
               // address order, which take the red/green byte first
};

// Rewrites count RGB565 pixels from native order into big-endian byte order in place (on a
// little-endian CPU: swaps the two bytes of each pixel; on a big-endian one: nothing). Exact
// (a permutation of the bits), for every value and every count; count 0 does nothing.
void store_big_endian(uint16_t* pixels, uint32_t count);

// One finished band, as the sink receives it.
struct Band {
  const uint16_t* pixels = nullptr;  // rows × width pixels, row after row (stride = width), in `order`
  int32_t width = 0;                 // the frame width
  int32_t y = 0;                     // frame row of the band's first row
  int32_t rows = 0;                  // ≤ band_rows: the last band of a frame may be shorter
  uint32_t index = 0;                // 0 for the top band
  PixelOrder order = PixelOrder::kNative;

  // The pixels as bytes, in the order they go on the wire.
  const uint8_t* bytes() const { return reinterpret_cast<const uint8_t*>(pixels); }
  uint32_t size_bytes() const { return static_cast<uint32_t>(width) * static_cast<uint32_t>(rows) * 2u; }
  bool last(int32_t frame_height) const { return y + rows == frame_height; }
};

// Where finished bands go (a display driver). Both calls return kOk, or kSinkFailed (or another
// Status of the sink's choice), which ends the frame with that status.
class BandSink {
 public:
  // Sends band; may return before the transfer ends (DMA). Its pixels stay valid and untouched
  // until the next wait() returns. Called with bands in order, index 0, 1, 2, …
  [[nodiscard]] virtual Status ship(const Band& band) = 0;
  // Returns when the band last shipped has been sent and its buffer may be reused. A
  // synchronous sink returns kOk at once.
  [[nodiscard]] virtual Status wait() = 0;

 protected:
  ~BandSink() = default;
};

// Caller memory: colour bands and the depth band, each frame-width × band_rows pixels.
// color[1] may be null (or equal color[0]): one colour band, shipped before the next is drawn.
struct StreamBuffers {
  uint16_t* color[2] = {nullptr, nullptr};
  uint16_t* depth = nullptr;
  int32_t band_rows = 0;
};

// Fixed storage for a stream of a frame Width pixels wide in bands of Rows rows:
// 6 · Width · Rows bytes.
template <int32_t Width, int32_t Rows>
struct StreamStorage {
  static_assert(Width >= 1 && Rows >= 1 && Width <= kMaxBufferDim && Rows <= kMaxBufferDim);
  uint16_t color[2][Width * Rows];
  uint16_t depth[Width * Rows];
  StreamBuffers buffers() { return {{color[0], color[1]}, depth, Rows}; }
};

// The frame being streamed.
struct StreamFrame {
  int32_t width = 0;         // pixels; the size the draws were (or are) prepared for
  int32_t height = 0;        // pixels
  uint16_t clear_color = 0;  // RGB565, native order: every band is cleared to it before drawing
  PixelOrder order = PixelOrder::kNative;
};

// Streams draws[0 .. draw_count), each already prepare()d for frame.width × frame.height, drawn
// in order into every band. draw_count 0 streams bands of the clear colour.
// Statuses: kBadBuffer (null or empty buffers, band_rows < 1, frame size outside
// [1, kMaxBufferDim], draws null with draw_count > 0), kBufferMismatch (a draw prepared for
// another frame size), the sink's statuses. stats, if given, sums every raster() call's
// DrawStats (so triangles_in counts each triangle once per band).
[[nodiscard]] Status stream_frame(const StreamFrame& frame, const Prepared* draws, uint32_t draw_count,
                                  const StreamBuffers& buffers, BandSink& sink, DrawStats* stats = nullptr);

// Streams calls[0 .. call_count), prepared anew for every band into one shared scratch and one
// Prepared: scratch for the largest mesh instead of for all of them at once, and no Prepared per
// draw, at the cost of prepare() once per band and draw. Same pixels as stream_frame().
// Statuses: those of stream_frame() and of prepare() (kScratchTooSmall when scratch_count is
// below a mesh's vertex_count, …); work null: kBadBuffer.
[[nodiscard]] Status stream_draws(const StreamFrame& frame, const DrawCall* calls, uint32_t call_count,
                                  PreparedVertex* scratch, uint32_t scratch_count, Prepared* work,
                                  const StreamBuffers& buffers, BandSink& sink, DrawStats* stats = nullptr);

}  // namespace fixshade
