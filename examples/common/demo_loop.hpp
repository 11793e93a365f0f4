// SPDX-License-Identifier: MIT
// examples/common/demo_loop.hpp — the examples' frame loop: prepare the turning sphere, stream
// it band by band to the panel (fixshade::stream_frame, ping-pong bands: band k+1 is drawn
// while band k goes out by DMA), report the counter's cycles (instructions under QEMU) per
// frame. Each example instantiates it with its board's panel and band size.
#pragma once

#include <cstdint>

#include "board.hpp"
#include "demo_scene.hpp"
#include "fixshade/render.hpp"
#include "fixshade/stream.hpp"
#include "st7789.hpp"

namespace demo {

// bands: the board's StreamStorage for the panel width; scratch: kVertices PreparedVertex.
template <typename Storage>
int run_frames(const display::PanelConfig& config, Storage& bands, fixshade::PreparedVertex* scratch,
               fixshade::Prepared* prepared, uint32_t frames) {
  namespace fs = fixshade;
  display::SpiPanel panel(board::display_hal(), config);
  if (fs::Status s = panel.init(); s != fs::Status::kOk) {
    board::report("panel init failed, status", static_cast<uint32_t>(s));
    return 1;
  }
  board::report("panel width", static_cast<uint32_t>(config.width));
  board::report("panel height", static_cast<uint32_t>(config.height));
  board::report("band rows", static_cast<uint32_t>(bands.buffers().band_rows));
  board::report("band RAM bytes", static_cast<uint32_t>(sizeof bands));
  for (uint32_t f = 0; f < frames; ++f) {
    fs::Camera camera;
    fs::DrawCall call;
    const uint32_t t0 = board::counter();
    fs::Status s = make_call(config.width, config.height, f, &camera, &call);
    if (s == fs::Status::kOk) s = fs::prepare(call, config.width, config.height, scratch, kVertices, prepared);
    const uint32_t t1 = board::counter();
    fs::DrawStats stats;
    if (s == fs::Status::kOk)
      s = fs::stream_frame(panel.frame(kBackground), prepared, 1, bands.buffers(), panel, &stats);
    const uint32_t t2 = board::counter();
    if (s != fs::Status::kOk) {
      board::report("frame failed, status", static_cast<uint32_t>(s));
      return 1;
    }
    board::report("frame", f);
    board::report("counter prepare", t1 - t0);
    board::report("counter stream", t2 - t1);
    board::report("counter frame", t2 - t0);
    board::report("pixels_covered", stats.pixels_covered);
  }
  return 0;
}

}  // namespace demo
