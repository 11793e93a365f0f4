// SPDX-License-Identifier: MIT
// examples/rp2040_m0plus — an RP2040-class board: Cortex-M0+ at 133 MHz, 264 KiB of SRAM, a
// 240×240 ST7789 IPS module on SPI at up to 62.5 MHz, fed by DMA.
//
// RAM: bands of 240 × 40 rows, two colour + one depth (56.3 KiB: six bands per frame), vertex
// scratch for the sphere's 482 vertices (28.2 KiB), one Prepared (~1 KiB). The frame itself
// (112.5 KiB of colour, as much again of depth) never exists in RAM.
#include <cstdint>

#include "board.hpp"
#include "demo_loop.hpp"
#include "fixshade/render.hpp"
#include "fixshade/stream.hpp"
#include "st7789.hpp"

namespace {

constexpr uint32_t kCoreHz = 133'000'000;
constexpr display::PanelConfig kPanel = {display::Controller::kSt7789, 240, 240, 0, 0, 0, /*invert*/ true};
fixshade::StreamStorage<240, 40> g_bands;
fixshade::PreparedVertex g_scratch[demo::kVertices];
fixshade::Prepared g_prepared;

}  // namespace

int example_main() {
  board::report("core clock Hz", kCoreHz);
  return demo::run_frames(kPanel, g_bands, g_scratch, &g_prepared, 2);
}
