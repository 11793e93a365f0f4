// SPDX-License-Identifier: MIT
// Band streaming (fixshade/stream.hpp): the band loop and the sink protocol, over the public
// prepare()/raster() API only.
#include "fixshade/stream.hpp"

#include <cstdint>

namespace fixshade {

void store_big_endian(uint16_t* pixels, uint32_t count) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  (void)pixels;
  (void)count;
#else
  // GCC and Clang turn the shift pair into one rev16 (Cortex-M) or rol (x86) per pixel.
  for (uint32_t i = 0; i < count; ++i) {
    const uint32_t v = pixels[i];
    pixels[i] = static_cast<uint16_t>((v >> 8) | (v << 8));
  }
#endif
}

namespace {

void add(DrawStats* total, const DrawStats& s) {
  total->triangles_in += s.triangles_in;
  total->triangles_culled += s.triangles_culled;
  total->triangles_clipped += s.triangles_clipped;
  total->triangles_drawn += s.triangles_drawn;
  total->pixels_covered += s.pixels_covered;
}

Status check(const StreamFrame& frame, const StreamBuffers& buffers) {
  if (frame.width < 1 || frame.height < 1 || frame.width > kMaxBufferDim || frame.height > kMaxBufferDim)
    return Status::kBadBuffer;
  if (buffers.color[0] == nullptr || buffers.depth == nullptr || buffers.band_rows < 1 ||
      buffers.band_rows > kMaxBufferDim)
    return Status::kBadBuffer;
  return Status::kOk;
}

// What a band draws: prepared draws (calls == nullptr), or draw calls prepared in turn into work.
struct Draws {
  const Prepared* prepared;
  const DrawCall* calls;
  uint32_t count;
  PreparedVertex* scratch;
  uint32_t scratch_count;
  Prepared* work;
};

// Rasterises every draw into the cleared band.
Status draw_band(const StreamFrame& frame, const Draws& d, const Target& target, DrawStats* total) {
  for (uint32_t i = 0; i < d.count; ++i) {
    const Prepared* p = d.work;
    if (d.calls == nullptr)
      p = &d.prepared[i];
    else if (const Status s = prepare(d.calls[i], frame.width, frame.height, d.scratch, d.scratch_count, d.work);
             s != Status::kOk)
      return s;
    DrawStats s;
    if (const Status r = raster(*p, target, &s); r != Status::kOk) return r;
    if (total != nullptr) add(total, s);
  }
  return Status::kOk;
}

// The band loop, one copy for both entry points. Armv6-M: out of line, so that the entry points
// do not each inline its checks (the parts with the least flash).
FIXSHADE_V6M_OUTLINE Status run(const StreamFrame& frame, const StreamBuffers& buffers, BandSink& sink,
                                DrawStats* stats, const Draws& d) {
  if (const Status s = check(frame, buffers); s != Status::kOk) return s;
  if (stats != nullptr) *stats = DrawStats{};
  const bool two = buffers.color[1] != nullptr && buffers.color[1] != buffers.color[0];
  const int32_t band_rows = buffers.band_rows < frame.height ? buffers.band_rows : frame.height;
  bool in_flight = false;  // a shipped band not yet waited for
  int in_flight_buffer = 0;
  // Ends the band in flight; err is the status the frame ends with unless waiting fails first.
  auto finish = [&](Status err) {
    if (!in_flight) return err;
    in_flight = false;
    const Status w = sink.wait();
    return err != Status::kOk ? err : w;
  };
  uint32_t index = 0;
  for (int32_t y = 0; y < frame.height; y += band_rows, ++index) {
    const int b = two ? static_cast<int>(index & 1u) : 0;
    if (in_flight && in_flight_buffer == b)
      if (const Status s = finish(Status::kOk); s != Status::kOk) return s;
    const int32_t rows = frame.height - y < band_rows ? frame.height - y : band_rows;
    Target target;
    target.color = {buffers.color[b], frame.width, rows, frame.width};
    target.depth = {buffers.depth, frame.width, rows, frame.width};
    target.frame_width = frame.width;
    target.frame_height = frame.height;
    target.band_y = y;
    const uint32_t pixels = static_cast<uint32_t>(frame.width) * static_cast<uint32_t>(rows);
    if constexpr (kCompactCode) {
      // Armv6-M (the parts with the least flash): the band's rows are contiguous (stride =
      // width), so each buffer clears in one loop, depth by bytes (kDepthClear is all ones).
      static_assert(kDepthClear == 0xFFFF);
      uint16_t* const c = buffers.color[b];
      const uint16_t clear = frame.clear_color;  // a local: the stores cannot change it
      for (uint32_t i = 0; i < pixels; ++i) c[i] = clear;
      __builtin_memset(buffers.depth, 0xFF, pixels * sizeof(uint16_t));
    } else {
      target.color.fill(frame.clear_color);
      target.depth.fill(kDepthClear);
    }
    if (const Status s = draw_band(frame, d, target, stats); s != Status::kOk) return finish(s);
    if (frame.order == PixelOrder::kBigEndian) store_big_endian(buffers.color[b], pixels);
    if (const Status s = finish(Status::kOk); s != Status::kOk) return s;
    Band band;
    band.pixels = buffers.color[b];
    band.width = frame.width;
    band.y = y;
    band.rows = rows;
    band.index = index;
    band.order = frame.order;
    if (const Status s = sink.ship(band); s != Status::kOk) return s;  // nothing in flight: not started
    in_flight = true;
    in_flight_buffer = b;
  }
  return finish(Status::kOk);
}

}  // namespace

Status stream_frame(const StreamFrame& frame, const Prepared* draws, uint32_t draw_count, const StreamBuffers& buffers,
                    BandSink& sink, DrawStats* stats) {
  if (draws == nullptr && draw_count > 0) return Status::kBadBuffer;
  return run(frame, buffers, sink, stats, Draws{draws, nullptr, draw_count, nullptr, 0, nullptr});
}

Status stream_draws(const StreamFrame& frame, const DrawCall* calls, uint32_t call_count, PreparedVertex* scratch,
                    uint32_t scratch_count, Prepared* work, const StreamBuffers& buffers, BandSink& sink,
                    DrawStats* stats) {
  if ((calls == nullptr && call_count > 0) || work == nullptr) return Status::kBadBuffer;
  return run(frame, buffers, sink, stats, Draws{nullptr, calls, call_count, scratch, scratch_count, work});
}

}  // namespace fixshade
