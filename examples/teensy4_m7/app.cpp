// SPDX-License-Identifier: MIT
// examples/teensy4_m7 — a Teensy-4-class board (i.MX RT1062): Cortex-M7 at 600 MHz, 1 MiB of
// SRAM (512 KiB tightly coupled), a 320×240 ILI9341 module in landscape on LPSPI4 at 30 MHz or
// more, fed by eDMA.
//
// RAM is plenty: bands of 320 × 60 rows, two colour + one depth (112.5 KiB: four bands per
// frame), so the panel's transfer, not the renderer, sets the frame rate. With the M7's data
// cache, clean the colour band (SCB_CleanDCache_by_Addr) in the HAL's dma_start before the
// transfer, or keep the bands in DTCM, which the cache does not cover.
#include <cstdint>

#include "board.hpp"
#include "demo_loop.hpp"
#include "fixshade/render.hpp"
#include "fixshade/stream.hpp"
#include "st7789.hpp"

namespace {

constexpr uint32_t kCoreHz = 600'000'000;
constexpr display::PanelConfig kPanel = {
    display::Controller::kIli9341, 320, 240, 0, 0, display::kMadctlMv | display::kMadctlBgr, /*invert*/ false};
fixshade::StreamStorage<320, 60> g_bands;
fixshade::PreparedVertex g_scratch[demo::kVertices];
fixshade::Prepared g_prepared;

}  // namespace

int example_main() {
  board::report("core clock Hz", kCoreHz);
  return demo::run_frames(kPanel, g_bands, g_scratch, &g_prepared, 2);
}
